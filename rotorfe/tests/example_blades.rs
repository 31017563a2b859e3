//! The shipped example blades (examples/blades/*.toml) through the command line: `run` writes the
//! whole study (section along the span, Galerkin and the lofted FE model, control), and the
//! section analysis along the span with its plots and the Galerkin modes with the point masses
//! give finite, ordered results.
//!
//! Reference: the configuration's own station values (the `stations` array holds every station
//! at its span fraction and r = span fraction × 4.61 m, to 1e-12) and the physics of the blades:
//! the root doubler's 0° carbon plies make it stiffer in flap than the section after it, the flap frequency at
//! 44.5 rad/s is above the rotor speed (centrifugal stiffening).

use std::path::{Path, PathBuf};
use std::process::Command;

fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/blades")
        .join(name)
}

fn rotorfe(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rotorfe"))
        .args(args)
        .arg("--quiet")
        .output()
        .expect("run rotorfe");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn check_blade(name: &str, station_fractions: &[f64]) -> serde_json::Value {
    check_blade_and_results(name, station_fractions).0
}

/// [`check_blade`]'s `section --json` document and the run's results.json.
fn check_blade_and_results(
    name: &str,
    station_fractions: &[f64],
) -> (serde_json::Value, serde_json::Value) {
    let cfg = example(name);
    let cfg = cfg.to_str().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let run_dir = dir.path().join("run");
    let (code, _, err) = rotorfe(&["run", "--config", cfg, "--out", run_dir.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{name}: {err}");
    assert!(
        run_dir.join("report.md").is_file(),
        "{name}: run wrote no report"
    );
    let plots = dir.path().join("plots");
    let (code, out, err) = rotorfe(&[
        "section",
        "--config",
        cfg,
        "--json",
        "--out",
        plots.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{name}: {err}");
    for stem in ["spanwise_stiffness", "spanwise_mass", "spanwise_offsets"] {
        assert!(
            plots.join(format!("{stem}.svg")).is_file(),
            "{name}: {stem}.svg"
        );
    }
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    let stations = doc["stations"].as_array().unwrap();
    for &s in station_fractions {
        let hit = stations
            .iter()
            .find(|p| (p["span_fraction"].as_f64().unwrap() - s).abs() < 1e-12)
            .unwrap_or_else(|| panic!("{name}: no sample at {s}"));
        assert!((hit["r_m"].as_f64().unwrap() - s * 4.61).abs() < 1e-12);
        for method in ["paper", "exact"] {
            let ei = hit[method]["ei_flap"].as_f64().unwrap();
            assert!(ei.is_finite() && ei > 0.0, "{name} {method} at {s}: {ei}");
        }
    }
    let (code, out, err) = rotorfe(&[
        "modes", "--solver", "galerkin", "--config", cfg, "--omega", "44.5", "--json",
    ]);
    assert_eq!(code, Some(0), "{name}: {err}");
    let modes: serde_json::Value = serde_json::from_str(&out).unwrap();
    let hz: Vec<f64> = modes["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(hz.windows(2).all(|w| w[0] <= w[1]) && hz[0] > 44.5 / (2.0 * std::f64::consts::PI));
    let results = std::fs::read_to_string(run_dir.join("results.json")).unwrap();
    let report = std::fs::read_to_string(run_dir.join("report.md")).unwrap();
    assert!(report.contains("## Elastic couplings"), "{name}: report");
    let by_stations = std::fs::read_to_string(cfg)
        .unwrap()
        .contains("[[blade.stations]]");
    assert_eq!(
        report.contains("Along the span"),
        by_stations,
        "{name}: per-station couplings"
    );
    (doc, serde_json::from_str(&results).unwrap())
}

#[test]
fn tapered_composite_blade_runs() {
    let doc = check_blade("tapered_composite.toml", &[0.0, 0.15, 0.7, 1.0]);
    // Both limits of the doubler's end at 15 % span: the eight-ply root side heavier and stiffer.
    let at: Vec<&serde_json::Value> = doc["stations"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| (p["span_fraction"].as_f64().unwrap() - 0.15).abs() < 1e-12)
        .collect();
    assert_eq!(at.len(), 2);
    assert_eq!(at[0]["side"], "left");
    // The doubler's four 0° carbon plies: more than twice the flap stiffness of the ±45° glass.
    let ei = |p: &serde_json::Value| p["exact"]["ei_flap"].as_f64().unwrap();
    assert!(
        ei(at[0]) > 2.0 * ei(at[1]),
        "{} vs {}",
        ei(at[0]),
        ei(at[1])
    );
}

#[test]
fn airfoil_blend_blade_runs() {
    let doc = check_blade("airfoil_blend.toml", &[0.0, 0.3, 1.0]);
    // The thicker root airfoil (15 % against 12 %, larger chord): stiffer in flap at the root.
    let st = doc["stations"].as_array().unwrap();
    let root = st[0]["exact"]["ei_flap"].as_f64().unwrap();
    let tip = st[st.len() - 1]["exact"]["ei_flap"].as_f64().unwrap();
    assert!(root > 1.3 * tip, "{root} vs {tip}");
}

/// `rotorfe export --format inp` of example `name` into `deck`.
fn export_deck(name: &str, deck: &Path) -> (Option<i32>, String, String) {
    let cfg = example(name);
    rotorfe(&[
        "export",
        "--config",
        cfg.to_str().unwrap(),
        "--format",
        "inp",
        "--out",
        deck.to_str().unwrap(),
    ])
}

/// The CalculiX deck of a blade described by stations carries the FE model's own materials
/// (the lofted blend writes one material set and an ELSET per material), and the tapered
/// blade's tip mass is in its deck as a `TYPE=MASS` carrier node with its mass from the
/// configuration (0.5 kg) and three `*EQUATION`s tying it to its brick, plus the rotation
/// carrier of its rotary inertia (1e-3 kg m², one more `*EQUATION`; fe_mesh::inp_point_mass;
/// CalculiX on such a deck: tests/calculix_decks.rs).
#[test]
fn the_deck_of_a_stations_blade_carries_its_materials_and_point_masses() {
    let dir = tempfile::tempdir().unwrap();
    let deck = dir.path().join("blend.inp");
    let (code, _, err) = export_deck("airfoil_blend.toml", &deck);
    assert_eq!(code, Some(0), "{err}");
    let text = std::fs::read_to_string(&deck).unwrap();
    assert!(
        text.contains("*MATERIAL, NAME=shell"),
        "shell material in the deck"
    );
    assert!(!text.contains("TYPE=MASS"), "the blend has no point mass");
    let tip_mass = dir.path().join("tapered.inp");
    let (code, _, err) = export_deck("tapered_composite.toml", &tip_mass);
    assert_eq!(code, Some(0), "{err}");
    let text = std::fs::read_to_string(&tip_mass).unwrap();
    assert!(
        text.contains("*MASS, ELSET=POINT_MASS_0\n5.000000000000e-1\n"),
        "tip mass in the deck"
    );
    assert_eq!(
        text.matches("*EQUATION").count(),
        4,
        "three translations and θ_x"
    );
    assert!(
        text.contains("*MASS, ELSET=POINT_ROTARY_0\n1.000000000000e-3\n"),
        "the rotary inertia's carrier"
    );
}

/// The bending-twist coupled (CAS) example: `run` succeeds and writes its files (through
/// `check_blade_and_results`) with each station's flap-twist coupling by both analyses, and its deck carries the lower skin's own material and element set
/// (`shell_lower`), the upper skin's `shell`.
#[test]
fn cas_bending_twist_blade_runs_and_its_deck_has_both_skins() {
    let (_, results) = check_blade_and_results("cas_bending_twist.toml", &[0.0, 1.0]);
    // Each station's K_ft by both analyses; the thin-walled closed form, given each wall its
    // own skin, within 12 % of the warping FE (the tolerance and the measured −9.5 % of
    // study::couplings' CAS unit test, the same section).
    let stations = results["elastic_couplings"]["stations"].as_array().unwrap();
    assert_eq!(stations.len(), 2, "{stations:?}");
    for st in stations {
        let k = |a: &str| st["couplings"][a]["k_flap_torsion"].as_f64().unwrap();
        let (fe, tw) = (k("finite_element"), k("thin_walled"));
        assert!(fe.abs() > 1e3 && (tw / fe - 1.0).abs() < 0.12, "{st}");
    }
    let dir = tempfile::tempdir().unwrap();
    let deck = dir.path().join("cas.inp");
    let (code, _, err) = export_deck("cas_bending_twist.toml", &deck);
    assert_eq!(code, Some(0), "{err}");
    let text = std::fs::read_to_string(&deck).unwrap();
    assert!(
        text.contains("*MATERIAL, NAME=shell\n") || text.contains("*MATERIAL, NAME=shell\r\n"),
        "upper skin"
    );
    assert!(
        text.contains("*MATERIAL, NAME=shell_lower"),
        "lower skin material in the deck"
    );
    assert!(
        text.contains("ELSET=shell_lower"),
        "lower skin element set in the deck"
    );
}

/// The extension-twist coupled (CUS [20]₄) example blade: `run` writes the study, whose
/// `elastic_couplings` carry a real K_et (above 5 % of √(EA GJ), the coupling of a [20]₄ wall
/// the section crate checks against the thin-walled closed form in section/tests/anisotropic.rs)
/// and a first torsion frequency below the same beam's without couplings (the condensed
/// GJ − K_et²/EA); `section --json` writes the same root terms.
#[test]
fn cus_extension_twist_blade_runs() {
    let (doc, results) = check_blade_and_results("cus_extension_twist.toml", &[0.0, 1.0]);
    let fe = &doc["couplings"]["finite_element"];
    let k_et = fe["k_extension_torsion"].as_f64().unwrap();
    let exact = &doc["exact"];
    let scale = (exact["ea"].as_f64().unwrap() * exact["gj"].as_f64().unwrap()).sqrt();
    assert!(k_et.abs() > 0.05 * scale, "K_et {k_et} against {scale}");
    assert_eq!(
        doc["stations"][0]["beam"]["k_extension_torsion"].as_f64(),
        Some(k_et)
    );
    // The run's results.json: the same terms and the torsion shift.
    let c = &results["elastic_couplings"];
    assert_eq!(
        c["root_section"]["finite_element"]["k_extension_torsion"].as_f64(),
        Some(k_et)
    );
    let torsion: Vec<&serde_json::Value> = c["shifts"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["kind"] == "torsion")
        .collect();
    assert_eq!(torsion.len(), 2, "{c}");
    for s in torsion {
        assert!(s["relative_shift"].as_f64().unwrap() < 0.0, "{s}");
    }
}
