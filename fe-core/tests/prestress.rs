//! The stress-stiffened prestress by modified Newton with a frozen METIS-ordered LDLᵀ
//! (`fe_core::prestress`, `RotatingState::stress_stiffened[_with]`) against the Picard
//! iteration it replaced (a private copy of the old algorithm below, built only from public
//! functions and faer's sparse Cholesky), against the equation it solves, and its error paths.

mod common;

use common::beam;
use faer::sparse::SparseColMat;
use fe_core::assembly::{Assembler, mat_vec};
use fe_core::dofs::DofMap;
use fe_core::element::ElementKind;
use fe_core::error::FeError;
use fe_core::material::{Isotropic, Material};
use fe_core::prestress::{PrestressOptions, PrestressStart};
use fe_core::rotating::{self, RotatingState, SpinAxis};

const E: f64 = 70e9;
const RHO: f64 = 2700.0;
const L: f64 = 1.0;
const A: f64 = 0.02;

fn iso() -> Material {
    Material::Isotropic(Isotropic::new(E, 0.3, RHO).unwrap())
}

/// The spin speed of nondimensional speed λ = Ω √(m L⁴ / EI) of the uniform beam.
fn omega_of(lambda: f64) -> f64 {
    let m = RHO * A * A;
    let ei = E * A.powi(4) / 12.0;
    lambda / (m * L.powi(4) / ei).sqrt()
}

fn rel_diff(a: &[f64], b: &[f64]) -> f64 {
    let d: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    let n: f64 = b.iter().map(|y| y * y).sum();
    (d / n).sqrt()
}

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// The Picard iteration the crate used before (kept here as the reference):
/// u₀ = K⁻¹ f, u_{k+1} = (K + K_σ(u_k) − Ω² M_Ω)⁻¹ f with a new sparse Cholesky each step,
/// run to its round-off floor (until the relative change stops decreasing, at most 100
/// steps). Returns u and the last relative change.
fn picard(asm: &Assembler<'_>, k: &SparseColMat<usize, f64>, omega: f64) -> (Vec<f64>, f64) {
    let axis = SpinAxis::default();
    let f = rotating::centrifugal_load(asm, &axis, omega).unwrap();
    let m = rotating::assemble_spin_softening(asm, &axis).unwrap();
    let mut u = rotating::solve_spd(k, &f, "K").unwrap();
    let mut best = f64::INFINITY;
    for _ in 0..100 {
        let nodal = asm.dofs().expand(&u).unwrap();
        let stresses = rotating::element_stresses(asm, &nodal).unwrap();
        let ks = rotating::assemble_stress_stiffness(asm, &stresses).unwrap();
        let a = rotating::combine(&[(1.0, k), (1.0, &ks), (-omega * omega, &m)]).unwrap();
        let next = rotating::solve_spd(&a, &f, "A").unwrap();
        let change = rel_diff(&next, &u);
        u = next;
        if change >= best || change < 1e-15 {
            return (u, change.min(best));
        }
        best = change;
    }
    (u, best)
}

/// ‖f − (K + K_σ(u) − Ω² M_Ω) u‖ / ‖f‖ with K_σ assembled from the state's own stresses by
/// the public functions (the equation the prestress must satisfy).
fn equation_residual(
    state: &RotatingState,
    asm: &Assembler<'_>,
    k: &SparseColMat<usize, f64>,
) -> f64 {
    let f = rotating::centrifugal_load(asm, &state.axis, state.omega).unwrap();
    let k_omega = state.rotating_stiffness(k).unwrap();
    let ku = mat_vec(&k_omega, &state.displacement).unwrap();
    let r: Vec<f64> = f.iter().zip(&ku).map(|(a, b)| a - b).collect();
    norm(&r) / norm(&f)
}

fn blade(n: usize, kind: ElementKind, root: f64) -> (fe_mesh::Mesh, ElementKind) {
    (beam::cantilever(root, L, A, A, [n, 2, 2]), kind)
}

/// Agreement with Picard, on a blade whose K − Ω² M_Ω is indefinite.
///
/// Case: uniform cantilever, C3D8I 20×2×2, hub radius 0, λ = 12 > 3.516 (the first
/// non-rotating in-plane frequency: the beam's lag mode has no static stiffness left without
/// K_σ). Indefiniteness is shown by the inertia of the LDLᵀ of K − Ω² M_Ω (fe-eigen; its
/// negative pivots count the eigenvalues of K x = μ M_Ω x below Ω², Sylvester).
///
/// References and tolerances:
/// * Picard (the old algorithm, above) run to its round-off floor vs modified Newton at
///   tolerance 1e-10: 1e-9 relative in u (the brief's requirement; both solve A(u) u = f);
/// * the default options (tolerance 1e-6): within 2e-6 of the Picard solution (the error of
///   a contraction with ratio ≤ 0.5 is below the last update, ≤ 1e-6 ‖u‖; 2× margin);
/// * the equation itself, ‖f − K_Ω(u) u‖/‖f‖ ≤ 1e-9 with K_Ω assembled by the public
///   functions from the returned stresses;
/// * cost: the start K and the frozen A(u₀) are the only factorizations (2).
#[test]
fn modified_newton_agrees_with_picard_on_indefinite_blade() {
    let (mesh, kind) = blade(20, ElementKind::C3D8I, 0.0);
    let dofs = DofMap::from_mesh(&mesh, &["x_min"]).unwrap();
    let asm = Assembler::new(&mesh, &[iso()], kind, dofs).unwrap();
    let k = asm.assemble_stiffness().unwrap();
    let omega = omega_of(12.0);
    let axis = SpinAxis::default();

    // K − Ω² M_Ω is indefinite
    let m_omega = rotating::assemble_spin_softening(&asm, &axis).unwrap();
    let pencil = fe_eigen::SymmetricPencil::from_matrices(k.clone(), m_omega).unwrap();
    let symbolic =
        fe_eigen::PencilSymbolic::analyze(&pencil, &fe_eigen::FactorOptions::default()).unwrap();
    let negative = symbolic
        .factorize(&pencil, omega * omega)
        .unwrap()
        .inertia()
        .negative;
    println!("K - Omega^2 M_Omega: {negative} negative pivots");
    assert!(negative >= 1);

    let (reference, floor) = picard(&asm, &k, omega);
    println!("Picard round-off floor: relative change {floor:.3e}");
    assert!(floor < 1e-10, "Picard reference not converged: {floor:e}");

    let tight = PrestressOptions {
        tolerance: 1e-10,
        ..PrestressOptions::default()
    };
    let state = RotatingState::stress_stiffened_with(&asm, &k, axis, omega, &tight).unwrap();
    let d_tight = rel_diff(&state.displacement, &reference);
    let res = equation_residual(&state, &asm, &k);
    println!(
        "tolerance 1e-10: {} iterations, {} factorizations, |u - u_Picard|/|u_Picard| = {d_tight:.3e}, residual {res:.3e}",
        state.prestress_iterations, state.prestress_factorizations
    );
    assert!(d_tight < 1e-9, "{d_tight:e}");
    assert!(res < 1e-9, "{res:e}");
    assert_eq!(state.prestress_factorizations, 2);

    let default = RotatingState::stress_stiffened(&asm, &k, axis, omega).unwrap();
    let d_default = rel_diff(&default.displacement, &reference);
    println!(
        "default ({:e}): {} iterations, {} factorizations, last change {:.3e}, |u - u_Picard|/|u_Picard| = {d_default:.3e}",
        fe_core::prestress::PRESTRESS_TOLERANCE,
        default.prestress_iterations,
        default.prestress_factorizations,
        default.prestress_relative_change
    );
    assert!(
        d_default < 2.0 * fe_core::prestress::PRESTRESS_TOLERANCE,
        "{d_default:e}"
    );
    assert!(default.prestress_relative_change <= fe_core::prestress::PRESTRESS_TOLERANCE);
    assert_eq!(default.prestress_factorizations, 2);
}

/// The other element formulations and a hub offset (C3D8R and C3D8, 10×2×2, hub radius L,
/// λ = 6): the same Picard reference and 1e-9 tolerance as above. And the refactorization
/// branch: with `refactor_ratio` 1e-9 every second update refactors, which must change the
/// cost (more factorizations) but not the answer (1e-9 of Picard).
#[test]
fn other_elements_and_forced_refactorization_agree_with_picard() {
    let omega = omega_of(6.0);
    for kind in [ElementKind::c3d8r(), ElementKind::C3D8] {
        let (mesh, kind) = blade(10, kind, L);
        let dofs = DofMap::from_mesh(&mesh, &["x_min"]).unwrap();
        let asm = Assembler::new(&mesh, &[iso()], kind, dofs).unwrap();
        let k = asm.assemble_stiffness().unwrap();
        let (reference, floor) = picard(&asm, &k, omega);
        assert!(floor < 1e-10, "{}: {floor:e}", kind.name());
        for refactor_ratio in [0.5, 1e-9] {
            let options = PrestressOptions {
                tolerance: 1e-10,
                refactor_ratio,
                ..PrestressOptions::default()
            };
            let state = RotatingState::stress_stiffened_with(
                &asm,
                &k,
                SpinAxis::default(),
                omega,
                &options,
            )
            .unwrap();
            let d = rel_diff(&state.displacement, &reference);
            println!(
                "{} refactor_ratio {refactor_ratio:e}: {} iterations, {} factorizations, diff {d:.3e}",
                kind.name(),
                state.prestress_iterations,
                state.prestress_factorizations
            );
            assert!(d < 1e-9, "{}: {d:e}", kind.name());
            if refactor_ratio < 1e-6 {
                assert!(state.prestress_factorizations > 2);
            } else {
                assert_eq!(state.prestress_factorizations, 2);
            }
        }
    }
}

/// Ω = 0: no load, so the prestress is K u = 0 exactly: u = 0 bit for bit, one factorization
/// (K), no update, and K_Ω = K bit for bit (reference: the closed form u = 0).
#[test]
fn zero_speed_reduces_to_k() {
    let (mesh, kind) = blade(8, ElementKind::C3D8I, 0.0);
    let dofs = DofMap::from_mesh(&mesh, &["x_min"]).unwrap();
    let asm = Assembler::new(&mesh, &[iso()], kind, dofs).unwrap();
    let k = asm.assemble_stiffness().unwrap();
    let state = RotatingState::stress_stiffened(&asm, &k, SpinAxis::default(), 0.0).unwrap();
    assert!(state.displacement.iter().all(|&u| u == 0.0));
    assert_eq!(state.prestress_iterations, 0);
    assert_eq!(state.prestress_factorizations, 1);
    let k0 = state.rotating_stiffness(&k).unwrap();
    assert!(
        k0.parts()
            .1
            .iter()
            .zip(k.parts().1)
            .all(|(a, b)| a.to_bits() == b.to_bits())
    );
}

/// No convergence within the budget is a typed error naming the matrix and the iteration
/// count: one update cannot reach a relative change of 1e-15 on the λ = 12 blade. Bad
/// options and a K of another assembler are typed errors naming the field.
#[test]
fn budget_and_bad_input_errors() {
    let (mesh, kind) = blade(10, ElementKind::C3D8I, 0.0);
    let dofs = DofMap::from_mesh(&mesh, &["x_min"]).unwrap();
    let asm = Assembler::new(&mesh, &[iso()], kind, dofs).unwrap();
    let k = asm.assemble_stiffness().unwrap();
    let omega = omega_of(12.0);
    let axis = SpinAxis::default();
    let options = PrestressOptions {
        tolerance: 1e-15,
        max_iterations: 1,
        ..PrestressOptions::default()
    };
    let e = RotatingState::stress_stiffened_with(&asm, &k, axis, omega, &options).unwrap_err();
    let FeError::NotConverged {
        matrix,
        reason,
        iterations,
        change,
        tolerance,
    } = &e
    else {
        panic!("expected NotConverged, got {e}");
    };
    assert!(matrix.contains("K + K_sigma - Omega^2 M_Omega"), "{e}");
    assert_eq!((*iterations, *tolerance), (1, 1e-15));
    assert!(*change > 1e-15);
    assert!(reason.contains("budget"), "{e}");
    let text = e.to_string();
    assert!(
        text.contains("in 1 iterations") && text.contains("K + K_sigma"),
        "{text}"
    );

    // A tolerance below the round-off floor of the residual (≈ 1e-11 relative change here)
    // cannot be met: a typed error, not a hang or a panic, and before the budget of 50 when
    // a fresh factor stops shrinking the updates (printed).
    let below_floor = PrestressOptions {
        tolerance: 1e-16,
        ..PrestressOptions::default()
    };
    let e = RotatingState::stress_stiffened_with(&asm, &k, axis, omega, &below_floor).unwrap_err();
    println!("tolerance 1e-16: {e}");
    assert!(matches!(e, FeError::NotConverged { .. }), "{e}");

    for (options, field) in [
        (
            PrestressOptions {
                tolerance: 0.0,
                ..Default::default()
            },
            "tolerance",
        ),
        (
            PrestressOptions {
                tolerance: f64::NAN,
                ..Default::default()
            },
            "tolerance",
        ),
        (
            PrestressOptions {
                max_iterations: 0,
                ..Default::default()
            },
            "max_iterations",
        ),
        (
            PrestressOptions {
                refactor_ratio: -1.0,
                ..Default::default()
            },
            "refactor_ratio",
        ),
        (
            PrestressOptions {
                max_factorizations: 1,
                ..Default::default()
            },
            "max_factorizations",
        ),
    ] {
        let e = RotatingState::stress_stiffened_with(&asm, &k, axis, omega, &options).unwrap_err();
        assert!(
            matches!(e, FeError::InvalidParameter { .. }) && e.to_string().contains(field),
            "{e}"
        );
    }

    // K of another mesh (another pattern)
    let (other, _) = blade(12, ElementKind::C3D8I, 0.0);
    let other_asm = Assembler::new(
        &other,
        &[iso()],
        ElementKind::C3D8I,
        DofMap::from_mesh(&other, &["x_min"]).unwrap(),
    )
    .unwrap();
    let k_other = other_asm.assemble_stiffness().unwrap();
    let e = RotatingState::stress_stiffened(&asm, &k_other, axis, omega).unwrap_err();
    assert!(
        matches!(
            e,
            FeError::InvalidMesh {
                field: "stiffness",
                ..
            }
        ),
        "{e}"
    );
}

/// The tolerance's effect on what the prestress is for, the rotating frequencies: the first
/// 10 frequencies of K_Ω x = ω² M x (dense generalized eigensolver of tests/common, consistent
/// mass) with the prestress at tolerance 1e-6 (the default) and at 1e-7 (the old default),
/// against tolerance 1e-10 (the reference), on the λ = 12 blade (C3D8I 20×2×2). Required:
/// relative change below 1e-6 (the criterion for a looser default). Measured (printed): 1e-9
/// to 1e-8 for both, i.e. at the round-off of the dense eigensolver for the lowest modes (the prestress
/// error itself is ≈ 1e-9 relative in u at 1e-6, the contraction ratio of the frozen factor
/// being ≈ 2.5e-3 per update).
#[test]
fn tolerance_effect_on_rotating_frequencies() {
    let (mesh, kind) = blade(20, ElementKind::C3D8I, 0.0);
    let dofs = DofMap::from_mesh(&mesh, &["x_min"]).unwrap();
    let asm = Assembler::new(&mesh, &[iso()], kind, dofs).unwrap();
    let k = asm.assemble_stiffness().unwrap();
    let m = common::dense(
        &asm.assemble_mass(fe_core::element::MassKind::Consistent)
            .unwrap(),
    );
    let omega = omega_of(12.0);
    let frequencies = |tolerance: f64| -> (Vec<f64>, usize) {
        let options = PrestressOptions {
            tolerance,
            ..PrestressOptions::default()
        };
        let state =
            RotatingState::stress_stiffened_with(&asm, &k, SpinAxis::default(), omega, &options)
                .unwrap();
        let k_omega = common::dense(&state.rotating_stiffness(&k).unwrap());
        let lam = common::dense_generalized_eigenvalues(&k_omega, &m);
        (
            lam.iter().take(10).map(|l| l.sqrt()).collect(),
            state.prestress_iterations,
        )
    };
    let (reference, _) = frequencies(1e-10);
    for tolerance in [1e-6, 1e-7] {
        let (f, iterations) = frequencies(tolerance);
        let worst = f
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a / b - 1.0).abs())
            .fold(0.0, f64::max);
        println!(
            "tolerance {tolerance:e}: {iterations} iterations, max relative change of the first 10 frequencies {worst:.3e}"
        );
        assert!(worst < 1e-6, "{worst:e}");
    }
}

/// A sweep's frozen operator: the LDLᵀ of the previous speed's K_Ω = K + K_σ(u_p) − Ω_p² M_Ω
/// (`PrestressStart::factor`, what fe-blade hands over from the eigen solve at σ = 0), with
/// the start u_p (Ω/Ω_p)², must reach the same state as the Picard reference above.
///
/// Case: the λ = 12 blade of the first test (K − Ω² M_Ω indefinite), previous speed λ = 6
/// ((Ω/Ω_p)² = 4, the largest speed ratio of a 7-step Campbell sweep). References and
/// tolerances: Picard to its round-off floor, 1e-9 relative in u at prestress tolerance 1e-10
/// (as the first test); plain modified Newton and Anderson mixing of depth 3 both, Anderson in
/// no more updates than plain (the mixing minimizes the update over the history's span, so on
/// this near-linear fixed-point map it cannot lose to the plain step it contains).
#[test]
fn a_borrowed_factor_and_anderson_mixing_reach_the_picard_state() {
    let (mesh, kind) = blade(20, ElementKind::C3D8I, 0.0);
    let dofs = DofMap::from_mesh(&mesh, &["x_min"]).unwrap();
    let asm = Assembler::new(&mesh, &[iso()], kind, dofs).unwrap();
    let k = asm.assemble_stiffness().unwrap();
    let axis = SpinAxis::default();
    let (omega_p, omega) = (omega_of(6.0), omega_of(12.0));
    let previous = RotatingState::stress_stiffened(&asm, &k, axis, omega_p).unwrap();
    let k_omega_p = previous.rotating_stiffness(&k).unwrap();
    let pencil = fe_eigen::SymmetricPencil::from_matrices(k_omega_p, k.clone()).unwrap();
    let symbolic =
        fe_eigen::PencilSymbolic::analyze(&pencil, &fe_eigen::FactorOptions::default()).unwrap();
    let factor = symbolic.factorize(&pencil, 0.0).unwrap();
    let scale = (omega / omega_p).powi(2);
    let u0: Vec<f64> = previous.displacement.iter().map(|u| scale * u).collect();
    let (reference, floor) = picard(&asm, &k, omega);
    assert!(floor < 1e-10, "{floor:e}");
    let mut plain_iterations = 0;
    for depth in [0usize, 3] {
        let options = PrestressOptions {
            tolerance: 1e-10,
            acceleration_depth: depth,
            ..PrestressOptions::default()
        };
        let start = PrestressStart {
            symbolic: Some(&symbolic),
            displacement: Some(&u0),
            factor: Some(&factor),
        };
        let state =
            RotatingState::stress_stiffened_from(&asm, &k, axis, omega, &options, &start).unwrap();
        let d = rel_diff(&state.displacement, &reference);
        println!(
            "borrowed factor, Anderson depth {depth}: {} iterations, {} factorizations, diff {d:.3e}",
            state.prestress_iterations, state.prestress_factorizations
        );
        assert!(d < 1e-9, "depth {depth}: {d:e}");
        assert!(equation_residual(&state, &asm, &k) < 1e-9);
        if depth == 0 {
            plain_iterations = state.prestress_iterations;
        } else {
            assert!(state.prestress_iterations <= plain_iterations);
        }
    }
    // Without a start displacement the borrowed factor also gives u₀ = F⁻¹ f.
    let start = PrestressStart {
        symbolic: Some(&symbolic),
        displacement: None,
        factor: Some(&factor),
    };
    let options = PrestressOptions {
        tolerance: 1e-10,
        ..PrestressOptions::default()
    };
    let state =
        RotatingState::stress_stiffened_from(&asm, &k, axis, omega, &options, &start).unwrap();
    assert!(rel_diff(&state.displacement, &reference) < 1e-9);
}

/// A borrowed factor of another size or with negative pivots, and an Anderson depth above 8,
/// are typed errors naming the field.
#[test]
fn bad_borrowed_factors_are_named_errors() {
    let (mesh, kind) = blade(10, ElementKind::C3D8I, 0.0);
    let dofs = DofMap::from_mesh(&mesh, &["x_min"]).unwrap();
    let asm = Assembler::new(&mesh, &[iso()], kind, dofs).unwrap();
    let k = asm.assemble_stiffness().unwrap();
    let axis = SpinAxis::default();
    let omega = omega_of(12.0);
    let m_omega = rotating::assemble_spin_softening(&asm, &axis).unwrap();
    let pencil = fe_eigen::SymmetricPencil::from_matrices(k.clone(), m_omega).unwrap();
    let symbolic =
        fe_eigen::PencilSymbolic::analyze(&pencil, &fe_eigen::FactorOptions::default()).unwrap();
    // K − Ω² M_Ω at λ = 12 is indefinite (first test).
    let indefinite = symbolic.factorize(&pencil, omega * omega).unwrap();
    assert!(indefinite.inertia().negative > 0);
    let run = |start: &PrestressStart<'_>, options: &PrestressOptions| {
        RotatingState::stress_stiffened_from(&asm, &k, axis, omega, options, start)
            .unwrap_err()
            .to_string()
    };
    let e = run(
        &PrestressStart {
            symbolic: Some(&symbolic),
            displacement: None,
            factor: Some(&indefinite),
        },
        &PrestressOptions::default(),
    );
    assert!(
        e.contains("prestress start factor") && e.contains("negative pivots"),
        "{e}"
    );
    let (small_mesh, _) = blade(4, ElementKind::C3D8I, 0.0);
    let small_dofs = DofMap::from_mesh(&small_mesh, &["x_min"]).unwrap();
    let small = Assembler::new(&small_mesh, &[iso()], kind, small_dofs).unwrap();
    let ks = small.assemble_stiffness().unwrap();
    let small_pencil = fe_eigen::SymmetricPencil::from_matrices(ks.clone(), ks).unwrap();
    let small_symbolic =
        fe_eigen::PencilSymbolic::analyze(&small_pencil, &fe_eigen::FactorOptions::default())
            .unwrap();
    let other = small_symbolic.factorize(&small_pencil, 0.0).unwrap();
    let e = run(
        &PrestressStart {
            symbolic: Some(&symbolic),
            displacement: None,
            factor: Some(&other),
        },
        &PrestressOptions::default(),
    );
    assert!(e.contains("prestress start factor"), "{e}");
    let e = run(
        &PrestressStart::default(),
        &PrestressOptions {
            acceleration_depth: 9,
            ..PrestressOptions::default()
        },
    );
    assert!(e.contains("PrestressOptions::acceleration_depth"), "{e}");
}
