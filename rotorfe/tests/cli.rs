//! End-to-end tests of the `rotorfe` binary: output contracts (DESIGN.md §6) and bad-input
//! errors (non-zero exit, a message naming the field).

use std::process::Command;

fn rotorfe(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rotorfe"))
        .args(args)
        .output()
        .expect("run rotorfe")
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = rotorfe(args);
    assert!(
        out.status.success(),
        "rotorfe {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("valid JSON on stdout")
}

fn fails_naming(args: &[&str], needle: &str) {
    let out = rotorfe(args);
    assert!(!out.status.success(), "rotorfe {args:?} should fail");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(needle),
        "error for {args:?} should name {needle:?}, got: {err}"
    );
}

fn write_config(dir: &std::path::Path, from: &str, to: &str) -> String {
    let text = rotorfe::config::BO105_TOML.replacen(from, to, 1);
    assert_ne!(
        text,
        rotorfe::config::BO105_TOML,
        "replacement {from:?} not applied"
    );
    let p = dir.join("cfg.toml");
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn section_json_has_both_methods_with_contract_fields() {
    let v = json(&["section", "--json"]);
    for method in ["paper", "exact"] {
        for field in [
            "mass_per_length",
            "ea",
            "ei_flap",
            "ei_lag",
            "ei_product",
            "gj",
            "e",
            "k_m1",
            "k_m2",
            "tension_center_y",
            "mass_center_y",
            "shear_center_y",
            "e_shell",
            "g_shell",
        ] {
            assert!(v[method][field].is_number(), "{method}.{field} missing");
        }
    }
    // Both methods integrate the same areas and densities (paper eq. 20): equal mass.
    let (p, e) = (
        v["paper"]["mass_per_length"].as_f64().unwrap(),
        v["exact"]["mass_per_length"].as_f64().unwrap(),
    );
    assert!((p - e).abs() < 1e-9 * e);
}

#[test]
fn galerkin_modes_json_follows_the_contract() {
    let v = json(&[
        "modes", "--solver", "galerkin", "--omega", "44.5", "--nmodes", "6", "--json",
    ]);
    assert_eq!(v["solver"], "galerkin");
    assert_eq!(v["omega_rad_s"], 44.5);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 6);
    let mut last = 0.0;
    for (i, m) in modes.iter().enumerate() {
        assert_eq!(m["index"], i + 1);
        let f = m["frequency_hz"].as_f64().unwrap();
        assert!(f >= last);
        last = f;
        let kind = m["kind"].as_str().unwrap();
        assert!(["flap", "lag", "torsion", "axial", "other"].contains(&kind));
        assert!(m["order"].as_u64().unwrap() >= 1);
        let p = &m["participation"];
        let sum: f64 = ["flap", "lag", "torsion", "axial"]
            .iter()
            .map(|k| p[k].as_f64().unwrap())
            .sum();
        assert!((sum - 1.0).abs() < 1e-9);
    }
    // Exactly the documented keys (DESIGN.md §6) for the Galerkin document.
    let keys: Vec<_> = v.as_object().unwrap().keys().cloned().collect();
    assert_eq!(keys, ["modes", "omega_rad_s", "solver"]);
}

#[test]
fn beam_file_input_gives_the_closed_form_cantilever() {
    // Uniform non-rotating beam: omega_1 = 1.875104^2 sqrt(EI/(m l^4)) (cantilever_roots.json);
    // the Galerkin basis contains the exact mode, so agreement is to round-off (1e-9 here).
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("beam.toml");
    std::fs::write(
        &p,
        "length_m = 2.0\nroot_offset_m = 0.0\n[uniform]\nmass_per_length = 1.5\nei_flap = 100.0\n\
         ei_lag = 900.0\ngj = 50.0\nea = 1e7\ne = 0.0\nk_m1 = 0.01\nk_m2 = 0.05\n",
    )
    .unwrap();
    let v = json(&["modes", "--beam", p.to_str().unwrap(), "--json"]);
    let f1 = v["modes"][0]["frequency_hz"].as_f64().unwrap();
    let exact = 1.875104068711961f64.powi(2) * (100.0f64 / (1.5 * 16.0)).sqrt()
        / (2.0 * std::f64::consts::PI);
    assert!((f1 - exact).abs() < 1e-9 * exact, "{f1} vs {exact}");
    assert_eq!(v["modes"][0]["kind"], "flap");
}

#[test]
fn init_writes_the_default_and_refuses_to_overwrite() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("blade.toml");
    let ps = p.to_str().unwrap();
    assert!(rotorfe(&["init", "--out", ps]).status.success());
    assert_eq!(
        std::fs::read_to_string(&p).unwrap(),
        rotorfe::config::BO105_TOML
    );
    fails_naming(&["init", "--out", ps], "--force");
    // The written file is a valid configuration.
    assert!(rotorfe(&["section", "--config", ps]).status.success());
}

#[test]
fn bad_inputs_fail_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let c = write_config(dir.path(), "thickness = 0.002", "thickness = -0.002");
    fails_naming(&["section", "--config", &c], "thickness");
    let c = write_config(dir.path(), "thickness = 0.002", "thickness = 0.02");
    fails_naming(&["section", "--config", &c], "thickness");
    let c = write_config(dir.path(), "length_m = 4.61", "length_m = 0.0");
    fails_naming(&["modes", "--config", &c], "blade.length_m");
    let c = write_config(dir.path(), "[blade]", "[blade]\nspan_m = 3.0");
    fails_naming(&["modes", "--config", &c], "span_m");
    let c = write_config(dir.path(), "e1 = 45.0e9", "e1 = -45.0e9");
    fails_naming(&["section", "--config", &c], "e1");
    fails_naming(&["modes", "--nmodes", "0"], "--nmodes");
    fails_naming(&["modes", "--omega", "-1"], "--omega");
    fails_naming(&["control", "--q", "-5"], "--q");
}

#[test]
fn control_json_reports_gain_poles_and_reductions() {
    let v = json(&[
        "control",
        "--flight",
        "hover",
        "--excitation",
        "1p",
        "--q",
        "800",
        "--json",
    ]);
    let r = &v;
    assert!(r["control_effort"].is_object());
    assert_eq!(
        r["gain"].as_array().unwrap().len(),
        3,
        "one gain row per modal actuator"
    );
    assert_eq!(r["closed_loop_poles"].as_array().unwrap().len(), 6);
    for pole in r["closed_loop_poles"].as_array().unwrap() {
        assert!(
            pole[0].as_f64().unwrap() < 0.0,
            "closed loop must be stable"
        );
    }
    for dof in ["flap", "lag", "torsion"] {
        let d = &r[dof];
        let (u, c) = (
            d["uncontrolled_peak"].as_f64().unwrap(),
            d["controlled_peak"].as_f64().unwrap(),
        );
        assert!(u > 0.0 && c > 0.0, "{dof}: {u} -> {c}");
        // Flap and lag respond near resonance at 1/rev and the control must reduce them. The
        // tip twist is not bound to fall: torsion 1 (36 Hz) responds quasi-statically to the
        // 7 Hz load, Q barely changes it, and with the Hodges-Dowell couplings part of the twist
        // rides on the controlled flap modes (measured −1.7% at Q = 800).
        if dof != "torsion" {
            assert!(c <= u * (1.0 + 1e-9), "{dof}: {u} -> {c}");
        }
        let red = d["reduction_pct"].as_f64().unwrap();
        assert!((red - 100.0 * (1.0 - c / u)).abs() < 1e-6);
    }
}

#[test]
fn fe_modes_json_has_mesh_timings_sturm_and_shapes_and_writes_vtu() {
    let dir = tempfile::tempdir().unwrap();
    let vtu = dir.path().join("modes.vtu");
    let v = json(&[
        "modes",
        "--solver",
        "fe",
        "--mesh",
        "coarse",
        "--nmodes",
        "6",
        "--vtk",
        vtu.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["solver"], "fe");
    assert_eq!(v["modes"].as_array().unwrap().len(), 6);
    for key in ["elements", "nodes", "dofs"] {
        assert!(v["mesh"][key].as_u64().unwrap() > 0, "mesh.{key}");
    }
    assert_eq!(v["mesh"]["element_type"], "c3d8i");
    for key in [
        "mesh",
        "assembly",
        "prestress",
        "factorization",
        "eigen",
        "total",
    ] {
        assert!(
            v["timings_s"][key].as_f64().unwrap() >= 0.0,
            "timings_s.{key}"
        );
    }
    assert_eq!(v["sturm"]["solver"]["sturm_passed"], true);
    let shapes = &v["shapes"];
    let n_st = shapes["x_from_root_m"].as_array().unwrap().len();
    assert!(n_st > 10);
    assert_eq!(shapes["modes"][0]["w"].as_array().unwrap().len(), n_st);
    // The first mode of a cantilever blade is the first flap mode.
    assert_eq!(v["modes"][0]["kind"], "flap");
    let text = std::fs::read_to_string(&vtu).unwrap();
    assert!(
        text.contains("mode_01_"),
        "the .vtu carries the mode fields"
    );
}

#[test]
fn fe_and_galerkin_agree_on_the_bo105_fundamentals_on_a_coarse_mesh() {
    // Cross-solver check (issue 4 target: within 3% flap/lag, 6% torsion at fine meshes).
    // On the coarse C3D8I mesh the two independent solvers already agree within 1% on the
    // first flap, lag and torsion modes, non-rotating; 3% is the asserted tolerance here.
    let v = json(&["compare", "--mesh", "coarse", "--omega", "0", "--json"]);
    let modes = v[0]["modes"].as_array().unwrap();
    for (kind, tol) in [("flap", 3.0), ("lag", 3.0), ("torsion", 3.0)] {
        let m = modes
            .iter()
            .find(|m| m["kind"] == kind && m["order"] == 1)
            .expect(kind);
        let d = m["difference_pct"].as_f64().unwrap();
        assert!(d.abs() < tol, "{kind} 1 differs by {d}%");
        assert!(m["mac"].as_f64().unwrap() > 0.9, "{kind} 1 MAC");
    }
}

#[test]
fn run_writes_every_promised_file_and_replaces_results() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("study");
    let o = out.to_str().unwrap();
    for _ in 0..2 {
        // The second run replaces the first atomically.
        let r = rotorfe(&["run", "--mesh", "coarse", "--out", o, "--quiet"]);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    }
    for f in [
        "report.md",
        "results.json",
        "section.json",
        "modes_galerkin_rest.json",
        "modes_fe_rotating.json",
        "modes_fe_rest.vtu",
        "modes.pvd",
        "compare_rotating.json",
        "control_hover_1p.json",
        "qsweep.json",
        "qsweep.png",
        "qsweep.svg",
        "shape_rotating_flap1.png",
        "campbell_galerkin.json",
        "campbell_galerkin.png",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let results: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    assert_eq!(results["speeds"].as_array().unwrap().len(), 2);
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    for heading in ["Tables 6-7", "Tables 8-9", "Table 4", "Table 5", "Q sweep"] {
        assert!(report.contains(heading), "report.md lacks {heading}");
    }
    // No staging directories are left next to the output.
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with('.'))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn control_runs_on_a_modal_file_with_generalized_forces() {
    // Tip-only modal data from elsewhere (the paper's Table 8 MGM frequencies): the controller
    // needs no shapes when the file gives the generalized-force amplitudes.
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("modal.toml");
    std::fs::write(
        &p,
        "[[mode]]\nkind = \"flap\"\nfrequency_hz = 7.76\ndamping_ratio = 0.2\ntip = { flap = 0.6, lag = 0.0, torsion = 0.0 }\ngeneralized_force = 2.0\n\n\
         [[mode]]\nkind = \"lag\"\nfrequency_hz = 5.65\ndamping_ratio = 0.02\ntip = { flap = 0.0, lag = 0.6, torsion = 0.0 }\ngeneralized_force = 0.2\n\n\
         [[mode]]\nkind = \"torsion\"\nfrequency_hz = 29.37\ndamping_ratio = 0.02\ntip = { flap = 0.0, lag = 0.0, torsion = 4.0 }\ngeneralized_force = 0.05\n",
    )
    .unwrap();
    let v = json(&[
        "control",
        "--modal",
        p.to_str().unwrap(),
        "--q",
        "800",
        "--json",
    ]);
    assert_eq!(v["modal_source"], "file");
    assert!(v["flap"]["reduction_pct"].as_f64().unwrap() > 0.0);
    // A mode without a force and without shapes is an error that names it.
    let bad = std::fs::read_to_string(&p)
        .unwrap()
        .replacen("generalized_force = 0.2\n", "", 1);
    std::fs::write(&p, bad).unwrap();
    fails_naming(
        &["control", "--modal", p.to_str().unwrap()],
        "generalized_force",
    );
}

#[test]
fn forward_flight_azimuth_harmonic_is_much_larger_than_a_two_percent_fraction() {
    // The 1/rev part of (Omega r + V sin psi)^2 is 2 mu (Omega r) V / (Omega r)^2 of the mean,
    // of order 2 mu = 0.6 near the tip, against the 2% vibratory fraction: the strip-theory
    // harmonic must drive the tip flap at least ten times harder.
    let frac = json(&["control", "--flight", "forward", "--json"]);
    let harm = json(&[
        "control",
        "--flight",
        "forward",
        "--azimuth-harmonic",
        "--json",
    ]);
    let (a, b) = (
        frac["flap"]["uncontrolled_peak"].as_f64().unwrap(),
        harm["flap"]["uncontrolled_peak"].as_f64().unwrap(),
    );
    assert!(b > 10.0 * a, "{b} vs {a}");
    fails_naming(
        &["control", "--flight", "hover", "--azimuth-harmonic"],
        "--azimuth-harmonic",
    );
}

#[test]
fn campbell_tracks_modes_for_both_solvers_and_finds_the_lag_1p_crossing() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    let g = json(&[
        "campbell", "--solver", "galerkin", "--steps", "6", "--nmodes", "6", "--out", d, "--json",
    ]);
    assert_eq!(g["rotor_speeds_rad_s"].as_array().unwrap().len(), 7);
    let curves = g["curves"].as_array().unwrap();
    assert_eq!(curves.len(), 6);
    // MAC values are in [0, 1]; over the first small speed step every curve keeps its shape.
    // (Further on, near-coincident modes veer — flap 1 / lag 1 near 6-7 Hz, flap 3 / torsion 1
    // near 33-36 Hz — and the MAC with the previous step drops: that is physics, not a fault.)
    for c in curves {
        let mac: Vec<f64> = c["mac_with_previous"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| m.as_f64().unwrap())
            .collect();
        assert!(mac.iter().all(|m| (0.0..=1.0 + 1e-12).contains(m)), "{c}");
        assert!(mac[1] > 0.9, "{c}");
    }
    // The first flap frequency rises monotonically with rotor speed (centrifugal stiffening).
    let flap = curves
        .iter()
        .find(|c| c["kind"] == "flap" && c["order"] == 1)
        .unwrap();
    let f: Vec<f64> = flap["frequency_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(f.windows(2).all(|w| w[1] > w[0]));
    assert!(dir.path().join("campbell_galerkin.png").is_file());
    let fe = json(&[
        "campbell", "--solver", "fe", "--mesh", "coarse", "--steps", "2", "--nmodes", "3", "--json",
    ]);
    let fe_flap = &fe["curves"][0]["frequency_hz"];
    let g3 = json(&[
        "campbell", "--solver", "galerkin", "--steps", "2", "--nmodes", "3", "--json",
    ]);
    // Same speeds, two solvers: first curve within 3% at every speed.
    for i in 0..3 {
        let (a, b) = (
            fe_flap[i].as_f64().unwrap(),
            g3["curves"][0]["frequency_hz"][i].as_f64().unwrap(),
        );
        assert!(
            (a - b).abs() < 0.03 * b,
            "speed {i}: fe {a} vs galerkin {b}"
        );
    }
}

#[test]
fn convergence_reports_levels_and_extrapolates() {
    let v = json(&["convergence", "--levels", "1500,3000,6000", "--json"]);
    let levels = v["levels"].as_array().unwrap();
    assert_eq!(levels.len(), 6, "three levels, non-rotating and rotating");
    let rest: Vec<&serde_json::Value> = levels.iter().filter(|l| l["omega_rad_s"] == 0.0).collect();
    let dofs: Vec<u64> = rest.iter().map(|l| l["dofs"].as_u64().unwrap()).collect();
    assert!(dofs.windows(2).all(|w| w[1] > w[0]));
    // C3D8I converges from above in bending here: the first flap frequency decreases with
    // refinement and the extrapolated value lies below the finest level.
    let flap: Vec<f64> = rest
        .iter()
        .map(|l| l["first_flap_hz"].as_f64().unwrap())
        .collect();
    assert!(flap.windows(2).all(|w| w[1] < w[0]), "{flap:?}");
    let ext = v["extrapolations"].as_array().unwrap();
    let e = ext
        .iter()
        .find(|e| e["omega_rad_s"] == 0.0 && e["mode"] == "flap 1")
        .unwrap();
    let f_ext = e["extrapolated_hz"].as_f64().unwrap();
    assert!(f_ext < flap[2] && f_ext > 0.95 * flap[2]);
    fails_naming(&["convergence", "--levels", "huge"], "--levels");
}
