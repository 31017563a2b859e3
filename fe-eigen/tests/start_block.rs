//! Lanczos started from given directions (`LanczosStart::vectors`, a sweep's previous
//! eigenvectors) and the factor handed back (`LanczosStart::keep_factor`).
//!
//! Reference: the dense generalized eigensolver of this crate (`dense::solve_sparse`,
//! Cholesky of M then a symmetric QR iteration: no Krylov code shared), and for the handed-back
//! factor the matrix K − σM itself (a product, not a solve).

mod common;
use common::*;

use faer::Mat;
use fe_eigen::error::EigenError;
use fe_eigen::lanczos::{LanczosOptions, LanczosStart, solve_pencil_from};
use fe_eigen::{FactorOptions, PencilSymbolic, SymmetricPencil, dense};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// K₁ and K₂ = K₁ + 0.1 I (same random pattern and values, diagonal surplus 0.5 vs 0.6) with
/// one random M ≠ I: the eigenvectors of (K₂, M) differ from those of (K₁, M), as a sweep's
/// next speed's do.
fn pencils(n: usize, seed: u64) -> (Sp, Sp, Sp) {
    let k1 = random_spd(n, 3, 0.5, &mut rng(seed));
    let k2 = random_spd(n, 3, 0.6, &mut rng(seed));
    let m = random_spd(n, 2, 1.0, &mut rng(seed + 100));
    (k1, k2, m)
}

/// Eigenvalues against the dense reference, tolerance 1e-9 relative (as the random-pencil
/// test of tests/lanczos.rs: the Lanczos residual tolerance 1e-10 bounds the eigenvalue
/// error far below it), residuals ≤ 1e-10, M-orthonormal vectors to 1e-10, Sturm passed.
fn check_against_dense(k: &Sp, m: &Sp, values: &[f64], sol: &fe_eigen::EigenSolution) {
    let reference = dense::solve_sparse(k.as_ref(), m.as_ref()).expect("dense");
    assert!(sol.sturm.passed, "{:?}", sol.sturm);
    for (i, v) in values.iter().enumerate() {
        let e = rel(*v, reference.values[i]);
        assert!(
            e < 1e-9,
            "λ_{i}: {v} vs {} (rel {e:e})",
            reference.values[i]
        );
        assert!(sol.residuals[i] <= 1e-10);
    }
    let orth = m_orthonormality_error(m, sol.vectors.as_ref());
    assert!(orth < 1e-10, "XᵀMX − I = {orth:e}");
}

/// Started from the eigenvectors of the neighbouring pencil (K₁, M), the solve of (K₂, M)
/// finds the dense reference's eigenvalues, certified by the Sturm count, with no more block
/// solves than from the random start (printed: the work saved).
#[test]
fn previous_eigenvectors_as_start_give_the_same_modes() {
    for (n, seed, nev, p) in [(300usize, 7u64, 12usize, 4usize), (240, 8, 8, 8)] {
        let (k1, k2, m) = pencils(n, seed);
        let options = LanczosOptions {
            n_wanted: nev,
            block_size: p,
            ..Default::default()
        };
        let p1 = SymmetricPencil::new(k1.as_ref(), m.as_ref()).expect("pencil");
        let symbolic = PencilSymbolic::analyze(&p1, &FactorOptions::default()).expect("analysis");
        let (first, _) =
            solve_pencil_from(&p1, &symbolic, &options, &LanczosStart::default()).expect("K1");
        let p2 = SymmetricPencil::new(k2.as_ref(), m.as_ref()).expect("pencil");
        let (cold, none) =
            solve_pencil_from(&p2, &symbolic, &options, &LanczosStart::default()).expect("cold");
        assert!(none.is_none());
        let start = LanczosStart {
            vectors: Some(first.vectors.as_ref()),
            keep_factor: false,
            count_shift: None,
            early_count: false,
        };
        let (warm, _) = solve_pencil_from(&p2, &symbolic, &options, &start).expect("warm");
        println!(
            "n = {n}, {nev} modes, p = {p}: block solves {} (random start) vs {} (previous \
             eigenvectors), restarts {} vs {}",
            cold.stats.block_solves,
            warm.stats.block_solves,
            cold.stats.restarts,
            warm.stats.restarts
        );
        check_against_dense(&k2, &m, &warm.values, &warm);
        check_against_dense(&k2, &m, &cold.values, &cold);
        assert!(warm.stats.block_solves <= cold.stats.block_solves);
    }
}

/// The degenerate start: the pencil's own eigenvectors span an invariant subspace, so the
/// Krylov space breaks down after one block and must continue from random vectors; the modes
/// must still be the dense reference's and the Sturm count complete. Fewer start directions
/// than the block size (3 < 4) too.
#[test]
fn an_invariant_start_block_deflates_and_still_finds_every_mode() {
    let (k1, _, m) = pencils(200, 9);
    let options = LanczosOptions {
        n_wanted: 10,
        block_size: 4,
        ..Default::default()
    };
    let pencil = SymmetricPencil::new(k1.as_ref(), m.as_ref()).expect("pencil");
    let symbolic = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analysis");
    let (first, _) =
        solve_pencil_from(&pencil, &symbolic, &options, &LanczosStart::default()).expect("cold");
    for q in [10usize, 3] {
        let x = first.vectors.as_ref().subcols(0, q);
        let start = LanczosStart {
            vectors: Some(x),
            keep_factor: false,
            count_shift: None,
            early_count: false,
        };
        let (again, _) = solve_pencil_from(&pencil, &symbolic, &options, &start).expect("warm");
        check_against_dense(&k1, &m, &again.values, &again);
    }
}

/// The handed-back factor is the LDLᵀ of K − σM: (K − σM) F⁻¹ b = b to 1e-10 relative
/// (a sparse product with the assembled matrices, independent of the factor), with the
/// inertia the solve reported (no eigenvalue below σ = 0 of an SPD pencil).
#[test]
fn the_kept_factor_solves_k_minus_sigma_m() {
    let (k1, _, m) = pencils(150, 10);
    let options = LanczosOptions {
        n_wanted: 6,
        shift: -0.05,
        ..Default::default()
    };
    let pencil = SymmetricPencil::new(k1.as_ref(), m.as_ref()).expect("pencil");
    let symbolic = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analysis");
    let start = LanczosStart {
        vectors: None,
        keep_factor: true,
        count_shift: None,
        early_count: false,
    };
    let (sol, factor) = solve_pencil_from(&pencil, &symbolic, &options, &start).expect("solve");
    let factor = factor.expect("kept factor");
    assert_eq!(factor.shift(), -0.05);
    assert_eq!(factor.inertia().negative, sol.count_below_shift);
    assert_eq!(sol.count_below_shift, 0);
    let b: Vec<f64> = (0..150).map(|i| ((i * 37 % 11) as f64) - 5.0).collect();
    let x = factor.solve(&b).expect("solve");
    let (kd, md) = (k1.to_dense(), m.to_dense());
    let xm = Mat::from_fn(150, 1, |i, _| x[i]);
    let ax = &kd * &xm + 0.05 * (&md * &xm);
    let err: f64 = (0..150)
        .map(|i| (ax[(i, 0)] - b[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    let bn: f64 = b.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!(err / bn < 1e-10, "{:e}", err / bn);
    check_against_dense(&k1, &m, &sol.values, &sol);
}

/// A start block of the wrong height or with a NaN is a typed error naming the field.
#[test]
fn bad_start_blocks_are_named_errors() {
    let (k1, _, m) = pencils(80, 11);
    let options = LanczosOptions {
        n_wanted: 4,
        ..Default::default()
    };
    let pencil = SymmetricPencil::new(k1.as_ref(), m.as_ref()).expect("pencil");
    let symbolic = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analysis");
    let short = Mat::<f64>::zeros(79, 2);
    let e = solve_pencil_from(
        &pencil,
        &symbolic,
        &options,
        &LanczosStart {
            vectors: Some(short.as_ref()),
            keep_factor: false,
            count_shift: None,
            early_count: false,
        },
    )
    .unwrap_err();
    assert!(matches!(
        e,
        EigenError::InvalidOption {
            field: "LanczosStart::vectors",
            ..
        }
    ));
    assert!(e.to_string().contains("80 rows"), "{e}");
    let mut bad = Mat::<f64>::zeros(80, 2);
    bad[(5, 1)] = f64::NAN;
    let e = solve_pencil_from(
        &pencil,
        &symbolic,
        &options,
        &LanczosStart {
            vectors: Some(bad.as_ref()),
            keep_factor: false,
            count_shift: None,
            early_count: false,
        },
    )
    .unwrap_err();
    assert!(matches!(e, EigenError::NonFinite { .. }), "{e}");
    assert!(
        e.to_string().contains("LanczosStart::vectors[(5, 1)]"),
        "{e}"
    );
}

/// The pencil of the two count tests: K₁ and M of [`pencils`] (n = 240, seed 21), 8 modes,
/// block 4, METIS, with its dense reference and its symbolic analysis.
struct GapCase {
    nev: usize,
    k: Sp,
    m: Sp,
    reference: dense::DenseEigen,
    options: LanczosOptions,
    pencil: SymmetricPencil,
    sym: PencilSymbolic,
}

fn gap_case() -> GapCase {
    let (n, nev) = (240usize, 8usize);
    let (k, _, m) = pencils(n, 21);
    let reference = dense::solve_sparse(k.as_ref(), m.as_ref()).expect("dense");
    let options = LanczosOptions {
        n_wanted: nev,
        block_size: 4,
        factor: FactorOptions {
            ordering: fe_eigen::Ordering::Metis,
            ..Default::default()
        },
        ..Default::default()
    };
    let pencil = SymmetricPencil::new(k.as_ref(), m.as_ref()).expect("pencil");
    let sym = PencilSymbolic::analyze(&pencil, &options.factor).expect("analyze");
    GapCase {
        nev,
        k,
        m,
        reference,
        options,
        pencil,
        sym,
    }
}

/// A predicted Sturm shift (`LanczosStart::count_shift`) factorized beside the iterations:
/// placed in the gap above the band (the dense reference's midpoint of λ_n and λ_{n+1}) its
/// inertia is the certificate (`predicted.used`); placed below the band's top, or above
/// λ_{n+1} (an eigenvalue between the band and the shift), it is not used and the usual
/// count decides. Every variant gives the same eigenvalues as the solve without a
/// prediction (the same iterations: bit for bit) and a passed check; against the dense
/// reference as `check_against_dense`.
#[test]
fn a_predicted_count_certifies_only_from_the_gap_above_the_band() {
    let GapCase {
        nev,
        k,
        m,
        reference,
        options,
        pencil,
        sym,
    } = gap_case();
    let keep = LanczosStart {
        keep_factor: true,
        ..Default::default()
    };
    let (plain, _) = solve_pencil_from(&pencil, &sym, &options, &keep).expect("plain");
    assert!(plain.stats.sturm_count.predicted.is_none());
    let (top, next) = (reference.values[nev - 1], reference.values[nev]);
    let concurrent = rayon::current_num_threads() > 1;
    for (shift, certifies) in [
        (0.5 * (top + next), true),
        (0.5 * (reference.values[nev - 2] + top), false),
        (0.5 * (next + reference.values[nev + 1]), false),
    ] {
        let start = LanczosStart {
            count_shift: Some(shift),
            ..keep
        };
        let (sol, kept) = solve_pencil_from(&pencil, &sym, &options, &start).expect("solve");
        assert!(kept.is_some());
        check_against_dense(&k, &m, &sol.values, &sol);
        assert_eq!(sol.values, plain.values, "shift {shift}");
        let predicted = sol.stats.sturm_count.predicted;
        if concurrent {
            let p = predicted.expect("a prediction was factorized");
            assert_eq!(p.shift, shift);
            assert_eq!(p.used, certifies, "shift {shift}: {:?}", sol.sturm);
            if certifies {
                assert_eq!(sol.sturm.shift, shift);
                assert_eq!(sol.sturm.count_below, nev);
            } else {
                assert!(sol.sturm.shift < next, "the usual count: {:?}", sol.sturm);
            }
        } else {
            assert!(predicted.is_none(), "one thread: no concurrent count");
        }
    }
    // Without keep_factor the prediction is ignored (one factor at the check).
    let start = LanczosStart {
        count_shift: Some(0.5 * (top + next)),
        ..Default::default()
    };
    let (sol, _) = solve_pencil_from(&pencil, &sym, &options, &start).expect("solve");
    assert!(sol.stats.sturm_count.predicted.is_none());
}

/// The iteration's own count shift (`LanczosStart::early_count`): on a pool of more than one
/// thread the count is factorized beside the iterations at the shift the Lanczos placed once
/// the error intervals of λ_n and λ_{n+1} separated, which lies in the dense reference's gap
/// (λ_n, λ_{n+1}), and its inertia is the certificate; the eigenvalues are those of the
/// solve without it, bit for bit (the count does not touch the iterations), and against the
/// dense reference as `check_against_dense`. Without or with keep_factor alike; a caller's
/// `count_shift` takes precedence (its record says not early); one thread makes none.
#[test]
fn the_lanczos_places_its_own_count_in_the_gap_above_the_band() {
    let GapCase {
        nev,
        k,
        m,
        reference,
        options,
        pencil,
        sym,
    } = gap_case();
    let (plain, _) =
        solve_pencil_from(&pencil, &sym, &options, &LanczosStart::default()).expect("plain");
    assert!(plain.stats.sturm_count.predicted.is_none());
    let (top, next) = (reference.values[nev - 1], reference.values[nev]);
    let concurrent = rayon::current_num_threads() > 1;
    for keep_factor in [false, true] {
        let start = LanczosStart {
            early_count: true,
            keep_factor,
            ..Default::default()
        };
        let (sol, kept) = solve_pencil_from(&pencil, &sym, &options, &start).expect("solve");
        assert_eq!(kept.is_some(), keep_factor);
        check_against_dense(&k, &m, &sol.values, &sol);
        assert_eq!(sol.values, plain.values, "keep_factor {keep_factor}");
        let predicted = sol.stats.sturm_count.predicted;
        if concurrent {
            let p = predicted.expect("the iteration placed a count");
            assert!(p.early && p.used, "{p:?}");
            assert!(
                top < p.shift && p.shift < next,
                "{top} < {} < {next}",
                p.shift
            );
            assert_eq!(sol.sturm.shift, p.shift);
            assert_eq!(sol.sturm.count_below, nev);
        } else {
            assert!(predicted.is_none(), "one thread: no concurrent count");
        }
    }
    let given = 0.5 * (top + next);
    let start = LanczosStart {
        early_count: true,
        keep_factor: true,
        count_shift: Some(given),
        ..Default::default()
    };
    let (sol, _) = solve_pencil_from(&pencil, &sym, &options, &start).expect("solve");
    if concurrent {
        let p = sol.stats.sturm_count.predicted.expect("the caller's count");
        assert!(!p.early && p.used && p.shift == given, "{p:?}");
    }
}
