//! The FE blade as a library: build the Bo 105 blade's 3D model once (coarse mesh, C3D8I),
//! sweep five rotor speeds on it (each prestress warm-started from the previous speed's), print
//! the first flap, lag and torsion frequency at each speed with the solver's certificate, and
//! feed the rotating modes to an LQR from `control`.
//!
//! `cargo run --release -p fe-blade --example campbell_sweep [-- MESH]` (MESH as `--mesh`
//! takes it, default `coarse`).

use std::time::Instant;

use control::lqr::{LqrWeights, design_lqr};
use control::state_space::{ModalStateSpace, StateSpaceOptions};
use fe_blade::{BladeDescription, BladeFeModel, FeSpec, MeshChoice, SolveOptions};
use modal::ModeKind;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mesh: MeshChoice = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "coarse".into())
        .parse()?;
    // The Bo 105 blade of the paper: NACA 23012, [±45]s glass-epoxy shell, Rohacell and
    // honeycomb core, l = 4.61 m, e1 = 0.30 m, untwisted.
    let blade = BladeDescription::bo105()?;
    let spec = FeSpec {
        mesh,
        ..FeSpec::default()
    };
    let t = Instant::now();
    let model = BladeFeModel::build(&blade, &spec)?;
    println!(
        "built once: {} elements, {} DOFs ({}), {:.2} s",
        model.mesh().mesh.n_elements(),
        model.n_dofs(),
        spec.element,
        t.elapsed().as_secs_f64()
    );

    let omega_nominal = 44.5;
    let speeds: Vec<f64> = (0..5).map(|i| 0.3 * i as f64 * omega_nominal).collect();
    let t = Instant::now();
    let sweep = BladeFeModel::solve(&model, &SolveOptions::sweep(&speeds, 10))?;
    println!(
        "{:>10} {:>10} {:>10} {:>12} {:>6} {:>9} {:>11}",
        "Omega", "flap 1 Hz", "lag 1 Hz", "torsion 1 Hz", "Sturm", "residual", "prestress"
    );
    let first = |s: &fe_blade::FeSolution, k| {
        s.modal
            .find(k, 1)
            .map(|m| format!("{:.4}", m.frequency_hz()))
            .unwrap_or_else(|| "-".into())
    };
    for s in &sweep {
        println!(
            "{:>10.2} {:>10} {:>10} {:>12} {:>6} {:>9.1e} {:>11}",
            s.modal.rotor_speed_rad_s,
            first(s, ModeKind::Flap),
            first(s, ModeKind::Lag),
            first(s, ModeKind::Torsion),
            if s.solver.sturm_passed { "ok" } else { "FAIL" },
            s.solver.max_residual,
            s.prestress
                .map(|p| format!(
                    "{} it{}",
                    p.iterations,
                    if p.warm_start { ", warm" } else { "" }
                ))
                .unwrap_or_else(|| "-".into())
        );
    }
    println!(
        "sweep of {} speeds: {:.2} s",
        speeds.len(),
        t.elapsed().as_secs_f64()
    );

    // The rotating modes at the last speed drive a controller: LQR with Q = 800 I, R = I on
    // the first flap, lag and torsion modes.
    let rotating = sweep.last().ok_or("empty sweep")?.to_modal_model();
    let forces = vec![
        rotating
            .modes
            .iter()
            .map(|m| m.tip.flap)
            .collect::<Vec<_>>(),
    ];
    let plant = ModalStateSpace::new(&rotating, &StateSpaceOptions::default(), &forces)?;
    let lqr = design_lqr(&plant, &LqrWeights::paper(800.0))?;
    let slowest = lqr
        .closed_loop_poles
        .iter()
        .map(|p| p.0)
        .fold(f64::NEG_INFINITY, f64::max);
    println!(
        "LQR on the FE modes at {:.2} rad/s: {} states, slowest closed-loop pole Re = {:.3} 1/s",
        rotating.rotor_speed_rad_s,
        plant.n_states(),
        slowest
    );
    Ok(())
}
