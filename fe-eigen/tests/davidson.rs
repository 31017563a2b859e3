//! The block generalized Davidson solver (`fe_eigen::davidson`) preconditioned by the LDLᵀ of
//! a matrix other than the pencil's own K, as a rotating blade's prestress factor is.
//!
//! References: the dense generalized eigensolver of this crate (`dense::solve_sparse`,
//! Cholesky of M then a symmetric QR iteration: no Krylov or Davidson code shared) and the
//! closed-form spectrum of the 3D grid Laplacian (triple eigenvalues). Tolerances as in
//! tests/start_block.rs: eigenvalues 1e-9 relative, residuals ≤ 1e-10 (the solver's
//! tolerance), XᵀMX = I to 1e-10.

mod common;
use common::*;

use fe_eigen::error::EigenError;
use fe_eigen::lanczos::{LanczosOptions, LanczosStart, Wanted, solve_pencil_from};
use fe_eigen::{
    FactorOptions, PencilSymbolic, SymmetricPencil, dense, solve_preconditioned,
    solve_preconditioned_by,
};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn check(reference: &[f64], sol: &fe_eigen::EigenSolution, m: &Sp) {
    assert!(sol.sturm.passed, "{:?}", sol.sturm);
    for (i, v) in sol.values.iter().enumerate() {
        let e = rel(*v, reference[i]);
        assert!(e < 1e-9, "λ_{i}: {v} vs {} (rel {e:e})", reference[i]);
        assert!(sol.residuals[i] <= 1e-10, "residual {}", sol.residuals[i]);
    }
    let orth = m_orthonormality_error(m, sol.vectors.as_ref());
    assert!(orth < 1e-10, "XᵀMX − I = {orth:e}");
}

/// (K₂, M) preconditioned by the LDLᵀ of K₁ (same random pattern, diagonal surplus 0.5 vs
/// 0.6 to 1.0 instead of 0.6 to 1.6: a different matrix whose eigenvectors differ): the
/// dense reference's eigenvalues, certified, with no factorization at σ; and with K₂'s own
/// factor as preconditioner the same modes. Printed: the block solves of each and of the
/// shift-invert Lanczos.
#[test]
fn a_nearby_factor_as_preconditioner_gives_the_pencils_own_modes() {
    for (n, seed, nev, p) in [(300usize, 7u64, 12usize, 4usize), (240, 8, 8, 8)] {
        let k1 = random_spd(n, 3, 0.5, &mut rng(seed));
        let k2 = random_spd(n, 3, 1.0, &mut rng(seed));
        let m = random_spd(n, 2, 1.0, &mut rng(seed + 100));
        let reference = dense::solve_sparse(k2.as_ref(), m.as_ref()).expect("dense");
        let options = LanczosOptions {
            n_wanted: nev,
            block_size: p,
            ..Default::default()
        };
        let p1 = SymmetricPencil::new(k1.as_ref(), m.as_ref()).expect("pencil 1");
        let p2 = SymmetricPencil::new(k2.as_ref(), m.as_ref()).expect("pencil 2");
        let symbolic = PencilSymbolic::analyze(&p2, &FactorOptions::default()).expect("analysis");
        let near = symbolic.factorize(&p1, 0.0).expect("LDLᵀ of K₁");
        let sol = solve_preconditioned(&p2, &symbolic, near, &options, None).expect("Davidson");
        check(&reference.values, &sol, &m);
        assert_eq!(sol.stats.factor_seconds, 0.0);
        assert_eq!(sol.count_below_shift, 0);
        assert_eq!(sol.sturm.count_below, sol.sturm.found_below);
        let own = symbolic.factorize(&p2, 0.0).expect("LDLᵀ of K₂");
        let exact = solve_preconditioned(&p2, &symbolic, own, &options, None).expect("exact");
        check(&reference.values, &exact, &m);
        let (lanczos, _) =
            solve_pencil_from(&p2, &symbolic, &options, &LanczosStart::default()).expect("Lanczos");
        println!(
            "n = {n}, {nev} modes, p = {p}: block solves {} (K₁ preconditioner), {} (K₂'s \
             own factor), {} (shift-invert Lanczos)",
            sol.stats.block_solves, exact.stats.block_solves, lanczos.stats.block_solves
        );
    }
}

/// The 8×8×8 grid Laplacian has triple eigenvalues (3, 2, 1 permutations); preconditioned by
/// the LDLᵀ of K + 0.3 M (a shifted matrix: the correction is no exact shift-invert), with
/// block size 4 ≥ the multiplicity, every copy is found and the Sturm count agrees.
#[test]
fn multiple_eigenvalues_are_found_with_a_shifted_preconditioner() {
    let (k, m) = laplace_grid(8, 8, 8, 2.0);
    let exact = laplace_grid_eigs(8, 8, 8, 2.0);
    let pencil = SymmetricPencil::new(k.as_ref(), m.as_ref()).expect("pencil");
    let symbolic = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analysis");
    let preconditioner = symbolic
        .factorize(&pencil, -0.3)
        .expect("LDLᵀ of K + 0.3 M");
    let options = LanczosOptions {
        n_wanted: 10,
        block_size: 4,
        ..Default::default()
    };
    let sol =
        solve_preconditioned(&pencil, &symbolic, preconditioner, &options, None).expect("Davidson");
    check(&exact, &sol, &m);
    // λ₂ = λ₃ = λ₄ (a triple eigenvalue) are all there
    assert!(rel(sol.values[1], sol.values[3]) < 1e-9);
}

/// Started from the exact eigenvectors, the first Rayleigh-Ritz step is converged: no block
/// solve at all, and still the Sturm certificate; the borrowing form makes exactly one, its
/// eigenvalue test's, and no correction after it.
#[test]
fn an_exact_start_needs_no_block_solve() {
    let k = random_spd(200, 3, 0.5, &mut rng(9));
    let m = random_spd(200, 2, 1.0, &mut rng(109));
    let pencil = SymmetricPencil::new(k.as_ref(), m.as_ref()).expect("pencil");
    let symbolic = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analysis");
    let options = LanczosOptions {
        n_wanted: 6,
        block_size: 4,
        ..Default::default()
    };
    let (first, _) =
        solve_pencil_from(&pencil, &symbolic, &options, &LanczosStart::default()).expect("Lanczos");
    let factor = symbolic.factorize(&pencil, 0.0).expect("factor");
    let sol = solve_preconditioned(
        &pencil,
        &symbolic,
        factor,
        &options,
        Some(first.vectors.as_ref()),
    )
    .expect("Davidson");
    assert_eq!(sol.stats.block_solves, 0);
    let reference = dense::solve_sparse(k.as_ref(), m.as_ref()).expect("dense");
    check(&reference.values, &sol, &m);
    // the borrowing form adds the eigenvalue test: one block solve, and nothing to correct
    let factor = symbolic.factorize(&pencil, 0.0).expect("factor");
    let start = LanczosStart {
        vectors: Some(first.vectors.as_ref()),
        ..Default::default()
    };
    let warm =
        solve_preconditioned_by(&pencil, &symbolic, &factor, &options, &start).expect("Davidson");
    assert_eq!(warm.stats.block_solves, 1);
    assert_eq!(warm.stats.solves, options.n_wanted);
    check(&reference.values, &warm, &m);
}

/// Bad input: the nearest-to-σ selection, a preconditioner of another size, a non-finite
/// start, each a named error.
#[test]
fn bad_input_is_a_named_error() {
    let (k, m, _) = laplace_1d(50);
    let pencil = SymmetricPencil::new(k.as_ref(), m.as_ref()).expect("pencil");
    let symbolic = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analysis");
    let options = LanczosOptions {
        n_wanted: 4,
        block_size: 2,
        ..Default::default()
    };
    let nearest = LanczosOptions {
        wanted: Wanted::Nearest,
        ..options.clone()
    };
    let f = symbolic.factorize(&pencil, 0.0).expect("factor");
    match solve_preconditioned(&pencil, &symbolic, f, &nearest, None) {
        Err(EigenError::InvalidOption { field, .. }) => assert_eq!(field, "LanczosOptions::wanted"),
        other => panic!("expected InvalidOption, got {other:?}"),
    }
    let (k_small, m_small, _) = laplace_1d(40);
    let small = SymmetricPencil::new(k_small.as_ref(), m_small.as_ref()).expect("pencil");
    let small_symbolic =
        PencilSymbolic::analyze(&small, &FactorOptions::default()).expect("analysis");
    let wrong = small_symbolic.factorize(&small, 0.0).expect("factor");
    match solve_preconditioned(&pencil, &small_symbolic, wrong, &options, None) {
        Err(EigenError::InvalidOption { field, .. }) => assert_eq!(field, "preconditioner"),
        other => panic!("expected InvalidOption, got {other:?}"),
    }
    let mut bad = faer::Mat::<f64>::zeros(50, 2);
    bad[(3, 1)] = f64::NAN;
    let f = symbolic.factorize(&pencil, 0.0).expect("factor");
    match solve_preconditioned(&pencil, &symbolic, f, &options, Some(bad.as_ref())) {
        Err(EigenError::NonFinite { .. }) => {}
        other => panic!("expected NonFinite, got {other:?}"),
    }
}

/// A tolerance below the residuals' round-off floor (1e-20 relative: double precision gives
/// about 1e-16) cannot be met: the band's residual stops falling and, after
/// `DAVIDSON_STALL_LIMIT` steps without progress, the solver says so (`NotConverged`, with
/// the pairs it did converge to 1e-20: none) long before the restart budget, instead of
/// passing over the factor hundreds of times.
#[test]
fn an_unreachable_tolerance_stalls_into_a_named_error() {
    let (k, m) = laplace_grid(10, 10, 1, 1.0);
    let pencil = SymmetricPencil::new(k.as_ref(), m.as_ref()).expect("pencil");
    let symbolic = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analysis");
    let options = LanczosOptions {
        n_wanted: 4,
        block_size: 2,
        tolerance: 1e-20,
        ..Default::default()
    };
    let f = symbolic.factorize(&pencil, 0.0).expect("factor");
    match solve_preconditioned(&pencil, &symbolic, f, &options, None) {
        Err(EigenError::NotConverged {
            restarts, wanted, ..
        }) => {
            assert_eq!(wanted, 4);
            assert!(restarts < options.max_restarts, "{restarts} restarts");
        }
        other => panic!("expected NotConverged, got {other:?}"),
    }
}

/// The borrowing form (`solve_preconditioned_by`, what a sweep uses to precondition several
/// pencils with one factor) gives the consuming form's modes for two pencils in turn with
/// the same factor, which the caller still holds; with a predicted count shift in the gap
/// above the band (the dense reference's (λ_nev + λ_nev+1)/2) that count is the certificate
/// on a pool of two threads or more (`predicted.used`); with a shift inside the band it is not, and the
/// usual count certifies instead (with one rayon thread no prediction is made). Reference:
/// the dense solver; tolerances as `check`.
#[test]
fn a_borrowed_preconditioner_serves_several_pencils_and_a_predicted_count() {
    let (n, seed, nev, p) = (300usize, 11u64, 10usize, 4usize);
    let k0 = random_spd(n, 3, 0.5, &mut rng(seed));
    let m = random_spd(n, 2, 1.0, &mut rng(seed + 100));
    let options = LanczosOptions {
        n_wanted: nev,
        block_size: p,
        ..Default::default()
    };
    let p0 = SymmetricPencil::new(k0.as_ref(), m.as_ref()).expect("pencil 0");
    let symbolic = PencilSymbolic::analyze(&p0, &FactorOptions::default()).expect("analysis");
    let shared = symbolic.factorize(&p0, 0.0).expect("LDLᵀ of K₀");
    for surplus in [0.8, 1.1] {
        let k = random_spd(n, 3, surplus, &mut rng(seed));
        let reference = dense::solve_sparse(k.as_ref(), m.as_ref()).expect("dense");
        let pencil = SymmetricPencil::new(k.as_ref(), m.as_ref()).expect("pencil");
        let gap = 0.5 * (reference.values[nev - 1] + reference.values[nev]);
        let inside = 0.5 * (reference.values[nev - 3] + reference.values[nev - 2]);
        for (shift, certifies) in [(gap, true), (inside, false)] {
            let start = LanczosStart {
                count_shift: Some(shift),
                ..Default::default()
            };
            let sol = solve_preconditioned_by(&pencil, &symbolic, &shared, &options, &start)
                .expect("Davidson");
            check(&reference.values, &sol, &m);
            // the count's thread is only spawned beside a pool of two threads or more
            if rayon::current_num_threads() < 2 {
                assert!(sol.stats.sturm_count.predicted.is_none());
                continue;
            }
            let predicted = sol.stats.sturm_count.predicted.expect("a prediction");
            assert_eq!(predicted.shift, shift);
            assert_eq!(predicted.used, certifies, "shift {shift} (gap {gap})");
            if certifies {
                assert_eq!(sol.sturm.shift, shift);
            }
        }
        let own = symbolic.factorize(&p0, 0.0).expect("LDLᵀ of K₀ again");
        let consumed =
            solve_preconditioned(&pencil, &symbolic, own, &options, None).expect("consuming");
        check(&reference.values, &consumed, &m);
    }
    // the caller's factor is intact: it still solves K₀ x = b
    let b: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
    let x = shared.solve(&b).expect("solve");
    let kx = k0.as_ref() * faer::Col::from_fn(n, |i| x[i]);
    let err = (0..n).map(|i| (kx[i] - b[i]).abs()).fold(0.0, f64::max);
    assert!(err < 1e-8, "K₀ x − b = {err:e}");
}
