//! The Sturm count from an f32 LDLᵀ: counts against closed-form spectra, the contraction
//! estimate against the dense operator it estimates, the automatic f64 fallback when the
//! shift sits almost on an eigenvalue, and the Lanczos run with the gap-placed shift.
mod common;
use common::*;

use faer::Mat;
use fe_eigen::factor::{FactorOptions, PencilSymbolic};
use fe_eigen::lanczos::{LanczosOptions, solve_pencil};
use fe_eigen::pencil::SymmetricPencil;
use fe_eigen::sturm::{
    SturmCountOptions, SturmFallback, SturmPrecision, certified_count, check_band_certified,
    contraction_estimate, count_below,
};

fn closed_form_count(eigs: &[f64], shift: f64) -> usize {
    eigs.iter().filter(|&&l| l < shift).count()
}

// Midpoints between consecutive distinct values of an ascending list, with the relative gap.
fn gaps(eigs: &[f64], upto: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for w in eigs[..upto.min(eigs.len())].windows(2) {
        if w[1] > w[0] * (1.0 + 1e-9) {
            out.push((0.5 * (w[0] + w[1]), (w[1] - w[0]) / w[0]));
        }
    }
    out
}

// Reference: the closed-form spectrum of the 3D Dirichlet grid Laplacian (14 × 11 × 9,
// n = 1386, M = 2.5e-3·I; `laplace_grid_eigs`), counted exactly at the middle of every gap
// between its lowest 40 eigenvalues. Tolerance: exact integer equality of the f32 count, of
// the f64 count and of the closed form; the f32 count must be accepted there (q ≤ 0.25: the
// relative gaps are ≥ 1e-2 and κ(K) ≈ 50, so ‖A⁻¹E‖ ≈ 6e-8·κ/gap ≪ 1).
#[test]
fn single_counts_match_closed_form_in_gaps_3d() {
    let (nx, ny, nz, mass) = (14, 11, 9, 2.5e-3);
    let (k, m) = laplace_grid(nx, ny, nz, mass);
    let eigs = laplace_grid_eigs(nx, ny, nz, mass);
    let pencil = SymmetricPencil::new(k.as_ref(), m.as_ref()).expect("pencil");
    let sym = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analyze");
    let options = SturmCountOptions {
        precision: SturmPrecision::Single,
        ..Default::default()
    };
    let cases = gaps(&eigs, 40);
    assert!(cases.len() > 10);
    for (shift, gap) in cases {
        let exact = closed_form_count(&eigs, shift);
        let (count, report) = certified_count(&sym, &pencil, shift, &options).expect("count");
        let double = count_below(&sym, &pencil, shift).expect("f64 count");
        assert_eq!(double, exact, "f64 at σ = {shift}");
        assert_eq!(
            count, exact,
            "f32 at σ = {shift} (gap {gap:.2e}): {report:?}"
        );
        assert_eq!(report.precision, SturmPrecision::Single, "{report:?}");
        let q = report.contraction.expect("estimated");
        assert!(q <= options.max_contraction, "q = {q} at gap {gap:.2e}");
    }
}

// Reference: the closed-form spectrum of the 1D fixed-fixed Laplacian (n = 400,
// κ(K) ≈ 6.5e4), at the middle of the gaps between its lowest 30 eigenvalues. Tolerance:
// exact equality of the reported count with the closed form, whichever precision the
// certificate chose; and whenever f32 was accepted, its count also equals the f64 count.
#[test]
fn single_counts_match_closed_form_in_gaps_1d() {
    let n = 400;
    let (k, m, _) = laplace_1d(n);
    let eigs = laplace_1d_eigs(n);
    let pencil = SymmetricPencil::new(k.as_ref(), m.as_ref()).expect("pencil");
    let sym = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analyze");
    let options = SturmCountOptions {
        precision: SturmPrecision::Single,
        ..Default::default()
    };
    let mut singles = 0;
    for (shift, _) in gaps(&eigs, 30) {
        let exact = closed_form_count(&eigs, shift);
        let (count, report) = certified_count(&sym, &pencil, shift, &options).expect("count");
        assert_eq!(count, exact, "σ = {shift}: {report:?}");
        if report.precision == SturmPrecision::Single {
            singles += 1;
            assert_eq!(count, count_below(&sym, &pencil, shift).expect("f64"));
        }
    }
    // the low gaps are wide (relative gap (2k+1)/k²): at least the first ones go single
    assert!(singles >= 3, "only {singles} single-precision counts");
}

// Reference: the dense matrix G = F⁻¹A − I built column by column from the same f32 factor
// (n = 300 1D Laplacian, shift in the middle of the gap λ₂..λ₃ and at 1e-4 relative above
// λ₃), its 2-norm from faer's dense SVD and its spectral radius from faer's dense
// eigenvalues. Tolerance: the estimate is at most 4·‖G‖₂ (each power step rounds A x to f32
// before the solve, a perturbation of the same size as the rounding of A's entries inside
// F, so the estimate may exceed ‖G‖₂ by a factor of order 2, on the safe side) and, after 4
// steps, at least 0.5·ρ(G) (the room the 0.25 threshold leaves below 1/2).
#[test]
fn contraction_estimate_against_dense_operator() {
    let n = 300;
    let (k, m, _) = laplace_1d(n);
    let eigs = laplace_1d_eigs(n);
    let pencil = SymmetricPencil::new(k.as_ref(), m.as_ref()).expect("pencil");
    let sym = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analyze");
    for shift in [0.5 * (eigs[1] + eigs[2]), eigs[2] * (1.0 + 1e-4)] {
        let f = sym.factorize_as::<f32>(&pencil, shift).expect("f32 factor");
        let a = k.to_dense() - m.to_dense() * faer::Scale(shift);
        let mut g = Mat::<f64>::zeros(n, n);
        for j in 0..n {
            let mut col = Mat::<f32>::from_fn(n, 1, |i, _| a[(i, j)] as f32);
            f.solve_in_place(col.as_mut()).expect("solve");
            for i in 0..n {
                g[(i, j)] = f64::from(col[(i, 0)]) - if i == j { 1.0 } else { 0.0 };
            }
        }
        let norm2 = g.singular_values().expect("svd")[0];
        let rho = g
            .eigenvalues()
            .expect("eig")
            .iter()
            .map(|z| z.norm())
            .fold(0.0, f64::max);
        let est = contraction_estimate(&f, &pencil, 4, 2, 99).expect("estimate");
        let q = est.max;
        assert!(est.radius <= est.max);
        println!("σ = {shift}: q = {q}, ‖G‖₂ = {norm2}, ρ(G) = {rho}");
        assert!(q <= 4.0 * norm2, "σ = {shift}: q = {q}, ‖G‖ = {norm2}");
        assert!(q >= 0.5 * rho, "σ = {shift}: q = {q}, ρ(G) = {rho}");
    }
}

// Reference: closed-form 1D Laplacian eigenvalues (n = 400). A shift 1e-6 relative above the
// simple eigenvalue λ₄ is far inside the f32 backward error (≈ 6e-8·‖K‖ ≈ 4e-2 against a
// distance λ₄·1e-6 ≈ 1.6e-4), so the estimate must exceed the threshold and the count must
// come from the f64 factorization — and still equal the closed form (4) exactly.
#[test]
fn shift_almost_on_an_eigenvalue_falls_back_to_double() {
    let n = 400;
    let (k, m, _) = laplace_1d(n);
    let eigs = laplace_1d_eigs(n);
    let pencil = SymmetricPencil::new(k.as_ref(), m.as_ref()).expect("pencil");
    let sym = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analyze");
    let options = SturmCountOptions {
        precision: SturmPrecision::Single,
        ..Default::default()
    };
    let shift = eigs[3] * (1.0 + 1e-6);
    let (count, report) = certified_count(&sym, &pencil, shift, &options).expect("count");
    assert_eq!(count, closed_form_count(&eigs, shift));
    assert_eq!(count, 4);
    assert_eq!(report.precision, SturmPrecision::Double, "{report:?}");
    assert!(
        matches!(
            report.fallback,
            Some(SturmFallback::Contraction | SturmFallback::SingularSingle)
        ),
        "{report:?}"
    );
    if let Some(q) = report.contraction {
        assert!(q > options.max_contraction, "q = {q}");
    }
    assert!(report.double_seconds > 0.0 && report.single_seconds > 0.0);

    // The band check with no estimate above (margin rule, 1e-6) lands there too and the
    // check still passes with the f64 count.
    let (check, report) = check_band_certified(
        &sym,
        &pencil,
        0.0,
        0,
        eigs[3],
        &eigs[..4],
        &[],
        0.0,
        1e-6,
        &options,
    )
    .expect("check");
    assert!(check.passed, "{check:?} {report:?}");
    assert_eq!(report.precision, SturmPrecision::Double);
    assert_eq!(report.next_estimate, None);

    // Double (the default): no f32 factor, no estimate.
    let double = SturmCountOptions::default();
    assert_eq!(double.precision, SturmPrecision::Double);
    let (count, report) = certified_count(&sym, &pencil, shift, &double).expect("count");
    assert_eq!(count, 4);
    assert_eq!(report.contraction, None);
    assert_eq!(report.single_seconds, 0.0);
}

// Reference: the closed-form spectrum of the 3D grid Laplacian (12 × 10 × 7, n = 840). The
// f32-count Lanczos run and the default (f64-count) run return the same 12 eigenvalues (to
// 1e-12 relative: only the Sturm count differs) equal to the closed form to 1e-9; the count
// shift lies strictly between λ₁₂ and the next distinct closed-form eigenvalue; the next
// Ritz value that placed it is at or above that eigenvalue (Rayleigh-Ritz upper bound, to
// 1e-9 relative); the count equals the closed-form count at that shift exactly.
#[test]
fn lanczos_count_in_the_gap_single_and_double() {
    let (nx, ny, nz, mass) = (12, 10, 7, 1.0);
    let (k, m) = laplace_grid(nx, ny, nz, mass);
    let eigs = laplace_grid_eigs(nx, ny, nz, mass);
    let pencil = SymmetricPencil::new(k.as_ref(), m.as_ref()).expect("pencil");
    let sym = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analyze");
    let nev = 12;
    let single = solve_pencil(
        &pencil,
        &sym,
        &LanczosOptions {
            n_wanted: nev,
            sturm_count: SturmCountOptions {
                precision: SturmPrecision::Single,
                ..Default::default()
            },
            ..Default::default()
        },
    )
    .expect("single");
    // the default is the f64 count
    let double = solve_pencil(
        &pencil,
        &sym,
        &LanczosOptions {
            n_wanted: nev,
            ..Default::default()
        },
    )
    .expect("double");
    for ((s, d), e) in single.values.iter().zip(&double.values).zip(&eigs[..nev]) {
        assert!((s - d).abs() <= 1e-12 * e);
        assert!((s - e).abs() <= 1e-9 * e);
    }
    let top = eigs[nev - 1];
    let next = eigs
        .iter()
        .copied()
        .find(|&l| l > top * (1.0 + 1e-9))
        .expect("next");
    for sol in [&single, &double] {
        let c = sol.stats.sturm_count;
        assert!(sol.sturm.passed);
        assert!(
            sol.sturm.shift > top && sol.sturm.shift < next,
            "{:?}",
            sol.sturm
        );
        assert_eq!(
            sol.sturm.count_below,
            closed_form_count(&eigs, sol.sturm.shift)
        );
        let estimate = c.next_estimate.expect("gap placement");
        assert!(estimate >= next * (1.0 - 1e-9), "{estimate} < {next}");
        assert!(c.relative_gap.expect("gap") > 0.0);
    }
    assert_eq!(
        single.stats.sturm_count.precision,
        SturmPrecision::Single,
        "{:?}",
        single.stats.sturm_count
    );
    assert_eq!(double.stats.sturm_count.precision, SturmPrecision::Double);
    assert_eq!(double.stats.sturm_count.contraction, None);
    assert!(single.stats.sturm_count.mid_gap && !double.stats.sturm_count.mid_gap);
    // the f64 count keeps the 1e-6 margin rule: σ_top = λ₁₂ (1 + 1e-6)
    let expected = double.values[nev - 1] * (1.0 + 1e-6);
    assert!((double.sturm.shift - expected).abs() <= 1e-12 * expected);
}

// Reference: the 3D grid Laplacian's closed form (10 × 9 × 8): the f32 factor's inertia at a
// mid-gap shift equals the closed-form count, its factor takes half the f64 factor's bytes
// (exactly: same symbolic structure, 4 against 8 bytes per value), and the f32 estimate of
// the factorization's bytes equals the f64 one with half the factor.
#[test]
fn single_factor_bytes_and_inertia() {
    let (k, m) = laplace_grid(10, 9, 8, 1.0);
    let eigs = laplace_grid_eigs(10, 9, 8, 1.0);
    let pencil = SymmetricPencil::new(k.as_ref(), m.as_ref()).expect("pencil");
    let sym = PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analyze");
    let shift = gaps(&eigs, 20)[5].0;
    let f32f = sym.factorize_as::<f32>(&pencil, shift).expect("f32");
    let f64f = sym.factorize(&pencil, shift).expect("f64");
    assert_eq!(f32f.inertia(), f64f.inertia());
    assert_eq!(f32f.inertia().negative, closed_form_count(&eigs, shift));
    assert_eq!(2 * f32f.factor_bytes(), f64f.factor_bytes());
    let b32 = sym.factorization_bytes_as::<f32>();
    let b64 = sym.factorization_bytes();
    assert_eq!(b64.factor, sym.stats().factor_bytes);
    assert_eq!(2 * b32.factor, b64.factor);
    assert!(b32.peak() < b64.peak());
}
