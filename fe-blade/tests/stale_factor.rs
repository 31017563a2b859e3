//! The prestress of a slow speed frozen on the factor of a much faster one, on the Bo 105
//! blade (coarse mesh), through fe-core's low-level pieces as a sweep would hand them over.

mod common;

use fe_blade::{BladeFeModel, FeSpec, MeshChoice};
use fe_core::{CentrifugalTerms, PrestressOptions, PrestressStart, RotatingState, SpinAxis};

/// Frozen on the K_Ω factor of 44.5 rad/s, the prestress at 4 rad/s ((Ω/Ω_f)² = 0.008: the
/// stale factor is about 100 times too stiff in the flap direction, so its updates shrink by
/// about 0.99 and understate the error a hundredfold) must refactor when the updates stop
/// shrinking and then converge; the first update on the fresh factor is larger than the
/// stale ones and is no sign of divergence (fe-core compares update norms on one factor
/// only). Reference: the cold iteration at 4 rad/s; both stop at a relative change of 1e-7
/// (the sweep's tolerance, with its refactorization ratio 0.9), so the tip displacements
/// agree to 1e-5 relative.
#[test]
fn a_prestress_frozen_on_a_much_faster_speeds_factor_refactors_and_converges() {
    let spec = FeSpec {
        mesh: "40x3x16".parse::<MeshChoice>().expect("divisions"),
        ..FeSpec::default()
    };
    let model = BladeFeModel::build(&common::blade(), &spec).expect("model");
    let asm = model.assembler();
    let terms = CentrifugalTerms::assemble(asm, SpinAxis::default()).expect("terms");
    let options = PrestressOptions {
        tolerance: 1e-7,
        refactor_ratio: 0.9,
        ..Default::default()
    };
    let cold = PrestressStart {
        symbolic: Some(model.symbolic()),
        ..Default::default()
    };
    let solve = |omega: f64, start: &PrestressStart<'_>| {
        RotatingState::stress_stiffened_on(asm, model.stiffness(), &terms, omega, &options, start)
    };
    let fast = solve(44.5, &cold).expect("44.5 rad/s");
    let k_fast = fast.rotating_stiffness(model.stiffness()).expect("K_Omega");
    let pencil =
        fe_eigen::SymmetricPencil::from_matrices(k_fast, model.mass().clone()).expect("pencil");
    let f_fast = model
        .symbolic()
        .factorize(&pencil, 0.0)
        .expect("LDLᵀ of K_Omega");
    let slow = 4.0;
    let scaled: Vec<f64> = fast
        .displacement
        .iter()
        .map(|u| u * (slow / 44.5_f64).powi(2))
        .collect();
    let frozen = PrestressStart {
        symbolic: Some(model.symbolic()),
        displacement: Some(&scaled),
        factor: Some(&f_fast),
    };
    let warm = solve(slow, &frozen).expect("frozen on the 44.5 rad/s factor");
    let reference = solve(slow, &cold).expect("cold");
    let tip = |s: &RotatingState| {
        s.mean_displacement(&model.mesh().mesh.node_sets["tip"])
            .expect("tip")
    };
    let (a, b) = (tip(&warm), tip(&reference));
    let d = (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt();
    let n = b.iter().map(|v| v * v).sum::<f64>().sqrt();
    println!(
        "frozen: {} updates, {} factorizations; tip {a:?} against {b:?}",
        warm.prestress_iterations, warm.prestress_factorizations
    );
    assert!(
        warm.prestress_factorizations >= 1,
        "the stale factor was kept"
    );
    assert!(d <= 1e-5 * n, "tip {a:?} against {b:?}");
}
