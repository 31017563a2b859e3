//! The shipped example blades (examples/blades/*.toml) on the medium mesh: the lofted FE model
//! against the Galerkin beam of the section analyses along the span. The fine-mesh figures and
//! the CalculiX check of the exported deck are run by hand
//! (`cargo run --release -p benches --bin example_blades -- --mesh fine --ccx-mesh 16x3x96`,
//! benches/results/example-blades-2026-12-25.md); rotorfe against CalculiX on the decks is
//! tested in rotorfe/tests/calculix_decks.rs.

use std::path::PathBuf;

use benches::example_blades::solver_check;
use fe_blade::ElementChoice;
use modal::ModeKind;

fn blade(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/blades")
        .join(name)
}

const BLADES: [&str; 2] = ["tapered_composite.toml", "airfoil_blend.toml"];

/// Reference: the Galerkin beam of the section analyses along the span (a second solver of
/// ours, checked against a published tapered-beam table and an exact rotating solution in
/// galerkin/tests/tapered_rotating.rs). On the medium C3D8I mesh (14,986 elements), first flap
/// and lag within 2 % and first torsion within 4 % of it, MAC ≥ 0.95 for each, at rest and at
/// the rotor speed of 44.5 rad/s, on both example blades (the tapered composite blade with its
/// root doubler, balance mass and tip mass; the NACA 23015 → 23012 blend): the tolerances
/// asked of the fine mesh, met already on the medium one. Measured: largest gaps −1.47 % (lag,
/// tapered, 44.5 rad/s) in bending and −3.11 % (torsion, tapered, 44.5 rad/s), smallest MAC
/// 0.986; 24 s in release on the 2-core machine lightly loaded, 57 s at load average 6, so the
/// fine mesh is left to the bench binary.
#[test]
fn example_blades_fe_matches_galerkin_on_the_medium_mesh() {
    for name in BLADES {
        let c = solver_check(&blade(name), "medium", ElementChoice::C3d8i, 12).unwrap();
        for m in &c.modes {
            let tol = if m.kind == ModeKind::Torsion {
                0.04
            } else {
                0.02
            };
            eprintln!(
                "{name} Ω {}: {:?} 1 FE {:.4} Hz, Galerkin {:.4} Hz ({:+.2} %), MAC {:.4}",
                m.omega_rad_s,
                m.kind,
                m.fe_hz,
                m.galerkin_hz,
                100.0 * m.gap,
                m.mac
            );
            assert!(
                m.gap.abs() < tol && m.mac >= 0.95,
                "{name}: {m:?} (tolerance {tol}, MAC ≥ 0.95)"
            );
        }
    }
}
