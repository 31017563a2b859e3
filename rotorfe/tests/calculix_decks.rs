//! The deck `rotorfe export --format inp` writes for a blade described by stations, solved by
//! CalculiX (`ccx`, a second, independent FE code) against `rotorfe modes --solver fe` on the
//! same mesh and element. Each test passes without comparing when `ccx` is not on the PATH (it
//! says so on stderr); any other failure to run it fails the test.
//!
//! Two checks:
//!
//! * **Point masses, exact.** The tapered composite example blade with its tip mass (0.5 kg,
//!   20 mm ahead of the axis) with and without its rotary inertia (1e-3 kg m²), on full
//!   integration C3D8 bricks (the one formulation both codes implement alike). The deck holds the
//!   FE model's point-mass coupling exactly (`fe_mesh::inp_point_mass`: a `TYPE=MASS` carrier
//!   tied by `*EQUATION`s to the rigid map of its brick, the rotary inertia on a second carrier
//!   tied to the rotation about the span), so the two eigenproblems are one problem written
//!   twice: the tolerance, 1e-5 relative on the first six frequencies, is the 7 significant
//!   digits of ccx's `.dat` table and the deck's 13, not a discretization gap.
//! * **The example blades on C3D8I.** `examples/blades/{tapered_composite,airfoil_blend}.toml`
//!   on the 16x3x96 mesh, first six frequencies within 0.5 %. The two codes' C3D8I differ by an
//!   O(h²) term in the span element length (the same gap as on the CUS blade,
//!   fe-blade/tests/calculix_cus.rs). Measured on the tapered blade (CalculiX 2.20): largest
//!   difference +1.06 % on 20x3x58 and +0.38 % on 16x3x96, which falls as (58/96)² = 0.37
//!   does (the airfoil blend: +0.34 % on 16x3x96, every gap positive). The lofted materials,
//!   the non-structural mass and the tip mass are in both models; the tip mass alone moves the
//!   first flap frequency by 8 % (the first test), far above the tolerance.

use std::path::{Path, PathBuf};
use std::process::Command;

fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/blades")
        .join(name)
}

fn rotorfe(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_rotorfe"))
        .args(args)
        .arg("--quiet")
        .output()
        .expect("run rotorfe");
    assert_eq!(
        out.status.code(),
        Some(0),
        "rotorfe {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The frequencies (Hz) of the first "E I G E N V A L U E   O U T P U T" table of a ccx `.dat`
/// file, ω/2π of the rows `validation::cases::calculix::parse_dat_eigenvalues` reads; none
/// when the file has no such table.
fn dat_frequencies(text: &str) -> Vec<f64> {
    validation::cases::calculix::parse_dat_eigenvalues(text)
        .map(|rows| {
            rows.iter()
                .map(|&(_, _, w)| w / std::f64::consts::TAU)
                .collect()
        })
        .unwrap_or_default()
}

/// The deck of `config` exported on `mesh` with `element` (first `n` modes) and solved by ccx in
/// `dir`: its frequencies, `None` when ccx is not installed. The deck's text is returned too.
fn ccx_frequencies(
    config: &Path,
    mesh: &str,
    element: &str,
    n: usize,
    dir: &Path,
) -> (String, Option<Vec<f64>>) {
    let deck = dir.join("job.inp");
    let n_text = n.to_string();
    rotorfe(&[
        "export",
        "--config",
        config.to_str().unwrap(),
        "--format",
        "inp",
        "--mesh",
        mesh,
        "--element",
        element,
        "--nmodes",
        &n_text,
        "--out",
        deck.to_str().unwrap(),
        "--force",
    ]);
    let text = std::fs::read_to_string(&deck).expect("deck");
    let run = match Command::new("ccx")
        .args(["-i", "job"])
        .current_dir(dir)
        .env("OMP_NUM_THREADS", "2")
        .output()
    {
        Ok(r) => r,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            eprintln!("ccx (CalculiX) is not on the PATH: comparison skipped");
            return (text, None);
        }
        Err(e) => panic!("ccx: {e}"),
    };
    let ccx = dat_frequencies(&std::fs::read_to_string(dir.join("job.dat")).unwrap_or_default());
    assert!(
        ccx.len() >= n,
        "ccx gave {} of {n} frequencies; stdout tail: {}",
        ccx.len(),
        String::from_utf8_lossy(&run.stdout)
            .lines()
            .rev()
            .take(15)
            .collect::<Vec<_>>()
            .join("\n")
    );
    (text, Some(ccx))
}

/// rotorfe's FE modes of `config` at rest on `mesh` with `element`: (frequency Hz, kind).
fn fe_modes(config: &Path, mesh: &str, element: &str, n: usize) -> Vec<(f64, String)> {
    let out = rotorfe(&[
        "modes",
        "--solver",
        "fe",
        "--config",
        config.to_str().unwrap(),
        "--mesh",
        mesh,
        "--element",
        element,
        "--nmodes",
        &n.to_string(),
        "--json",
    ]);
    let doc: serde_json::Value = serde_json::from_str(&out).expect("modes --json");
    doc["modes"]
        .as_array()
        .expect("modes")
        .iter()
        .map(|m| {
            (
                m["frequency_hz"].as_f64().expect("frequency_hz"),
                m["kind"].as_str().expect("kind").to_string(),
            )
        })
        .collect()
}

/// The largest |rotorfe / ccx − 1| over the first `n` modes, printed mode by mode.
fn largest_gap(what: &str, ours: &[(f64, String)], ccx: &[f64], n: usize) -> f64 {
    let mut worst = 0.0f64;
    for (i, ((a, kind), c)) in ours.iter().zip(ccx).take(n).enumerate() {
        let gap = a / c - 1.0;
        eprintln!(
            "{what} mode {} ({kind}): rotorfe {a:.7} Hz, ccx {c:.7} Hz ({gap:+.2e})",
            i + 1
        );
        worst = worst.max(gap.abs());
    }
    worst
}

/// The first frequency of `kind` among `modes`.
fn first(modes: &[(f64, String)], kind: &str) -> f64 {
    modes
        .iter()
        .find(|(_, k)| k == kind)
        .unwrap_or_else(|| panic!("no {kind} mode in {modes:?}"))
        .0
}

/// Reference: CalculiX on the deck (module docs); tolerance 1e-5 on the first six frequencies
/// at rest, 40x3x16 C3D8, with the tip mass's rotary inertia (1e-3 kg m², as shipped) and
/// without it (0). The masses are shown to matter at this tolerance on rotorfe's side: the
/// rotary inertia moves the first torsion frequency, and the tip mass the first flap frequency,
/// by far more than 1e-5 (bounds 1e-3 and 1e-2, measured 1.8e-2 and 8.0e-2), so a coupling
/// that the deck dropped or wrote wrong would fail the comparison. Measured (CalculiX 2.20):
/// largest gap 1.7e-7 with J and 1.4e-7 without.
#[test]
fn calculix_agrees_on_the_deck_with_a_tip_mass_to_1e5() {
    const N: usize = 6;
    let (mesh, element) = ("40x3x16", "c3d8");
    let shipped = std::fs::read_to_string(example("tapered_composite.toml")).unwrap();
    let j_line = "rotary_inertia_kg_m2 = 0.001";
    assert!(shipped.contains(j_line), "the example's tip mass");
    let dir = tempfile::tempdir().unwrap();
    let mut by_j = Vec::new();
    for (tag, text) in [
        ("with J", shipped.clone()),
        (
            "without J",
            shipped.replace(j_line, "rotary_inertia_kg_m2 = 0.0"),
        ),
    ] {
        let case = dir.path().join(tag.replace(' ', "_"));
        std::fs::create_dir(&case).unwrap();
        let config = case.join("blade.toml");
        std::fs::write(&config, &text).unwrap();
        let (deck, ccx) = ccx_frequencies(&config, mesh, element, N, &case);
        assert!(deck.contains("*MASS, ELSET=POINT_MASS_0\n5.000000000000e-1\n"));
        assert_eq!(deck.contains("POINT_ROTARY_0"), tag == "with J", "{tag}");
        let ours = fe_modes(&config, mesh, element, N);
        if let Some(ccx) = ccx {
            let gap = largest_gap(tag, &ours, &ccx, N);
            assert!(gap < 1e-5, "{tag}: largest gap {gap:.2e}");
        }
        by_j.push(ours);
    }
    // The point mass matters at this tolerance.
    let torsion_shift = first(&by_j[1], "torsion") / first(&by_j[0], "torsion") - 1.0;
    let bare_config = dir.path().join("bare.toml");
    let at = shipped.find("[[blade.point_masses]]").unwrap();
    let end = at + shipped[at..].find("\n\n").unwrap();
    std::fs::write(
        &bare_config,
        format!("{}{}", &shipped[..at], &shipped[end..]),
    )
    .unwrap();
    let bare = fe_modes(&bare_config, mesh, element, N);
    let flap_shift = first(&bare, "flap") / first(&by_j[0], "flap") - 1.0;
    eprintln!(
        "rotary inertia: torsion-1 shift {torsion_shift:+.3e}; tip mass: flap-1 shift {flap_shift:+.3e}"
    );
    assert!(
        torsion_shift > 1e-3 && flap_shift > 1e-2,
        "{torsion_shift} {flap_shift}"
    );
}

/// One example blade's exported lofted deck on 16x3x96 C3D8I against rotorfe's FE of the same
/// mesh and element: the first six frequencies at rest within 0.5 % (module docs).
fn example_blade_on_c3d8i(name: &str) {
    const N: usize = 6;
    let (mesh, element) = ("16x3x96", "c3d8i");
    let config = example(name);
    let dir = tempfile::tempdir().unwrap();
    let (deck, ccx) = ccx_frequencies(&config, mesh, element, N, dir.path());
    assert!(deck.contains("TYPE=C3D8I"));
    let Some(ccx) = ccx else { return };
    let ours = fe_modes(&config, mesh, element, N);
    let gap = largest_gap(name, &ours, &ccx, N);
    assert!(gap < 5e-3, "{name}: largest gap {gap:.2e}");
}

/// Reference: CalculiX C3D8I on the same deck, 0.5 % (module docs): the tapered composite blade
/// (root doubler, balance mass, tip mass with rotary inertia).
#[test]
fn calculix_c3d8i_agrees_on_the_tapered_composite_blade() {
    example_blade_on_c3d8i("tapered_composite.toml");
}

/// Reference: CalculiX C3D8I on the same deck, 0.5 % (module docs): the NACA 23015 → 23012
/// airfoil blend.
#[test]
fn calculix_c3d8i_agrees_on_the_airfoil_blend_blade() {
    example_blade_on_c3d8i("airfoil_blend.toml");
}
