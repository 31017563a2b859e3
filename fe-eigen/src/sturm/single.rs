//! The Sturm count in single precision: the f32 LDLᵀ, the power-iteration estimate of the
//! contraction q of F⁻¹A − I that decides whether its inertia is taken, and the f64 fallback
//! (the argument and the measurements are in [`crate::sturm`]'s documentation).

use std::time::Instant;

use faer::Mat;

use super::{SturmCount, SturmCountOptions, SturmFallback, SturmPrecision, count_below};
use crate::error::EigenError;
use crate::factor::{FactorScalar, PencilSymbolic, ShiftedFactor};
use crate::pencil::SymmetricPencil;

// xorshift64* uniform numbers in [-1, 1) for the start vectors.
struct Xorshift(u64);
impl Xorshift {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let z = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

/// What [`contraction_estimate`] measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contraction {
    /// The largest column growth ‖x_{k+1}‖₂/‖x_k‖₂ over all steps: the estimate q that
    /// decides (it is at least as large as `radius`).
    pub max: f64,
    /// The largest column growth of the last step: the power iteration's estimate of the
    /// spectral radius itself (for reports; smaller than `max` when the iteration's transient
    /// peaks, as on non-normal F⁻¹A − I).
    pub radius: f64,
}

/// An estimate of the spectral radius q of F⁻¹A − I, A = K − σM with σ = `factor.shift()`
/// and F the matrix `factor` factorizes exactly: `steps` steps of the block power iteration
/// X ← F⁻¹(A X) − X from `vectors` random columns (solves in the factor's scalar, products
/// with A in f64), returning the largest column growth ‖x_{k+1}‖₂/‖x_k‖₂ seen and that of the
/// last step.
///
/// An a-posteriori **estimate**, not a bound: in exact arithmetic each ratio is a lower
/// bound of ‖F⁻¹A − I‖₂ (which bounds the spectral radius from above); in floating point
/// each step also rounds A x to the factor's scalar before the solve, which adds a term of
/// the size of the rounding of A's entries and so errs on the high side (by up to about 2×
/// on the tests' 1D Laplacian). See the [module documentation](crate::sturm) for why it serves and
/// what happens when it is large.
pub fn contraction_estimate<T: FactorScalar>(
    factor: &ShiftedFactor<'_, T>,
    pencil: &SymmetricPencil,
    steps: usize,
    vectors: usize,
    seed: u64,
) -> Result<Contraction, EigenError> {
    let n = pencil.n();
    let sigma = factor.shift();
    let b = vectors.max(1);
    let mut rng = Xorshift(seed | 1);
    let mut x = Mat::<f64>::from_fn(n, b, |_, _| rng.next());
    let normalize = |x: &mut Mat<f64>| {
        for j in 0..x.ncols() {
            let c = x.col_as_slice_mut(j);
            let norm = c.iter().map(|v| v * v).sum::<f64>().sqrt();
            if norm > 0.0 {
                c.iter_mut().for_each(|v| *v /= norm);
            }
        }
    };
    normalize(&mut x);
    let mut kx = Mat::<f64>::zeros(n, b);
    let mut mx = Mat::<f64>::zeros(n, b);
    let mut out = Contraction {
        max: 0.0,
        radius: 0.0,
    };
    for _ in 0..steps.max(1) {
        pencil.k().mul_mat(&x, &mut kx)?;
        pencil.m().mul_mat(&x, &mut mx)?;
        let mut r = Mat::<T>::from_fn(n, b, |i, j| T::from_f64(kx[(i, j)] - sigma * mx[(i, j)]));
        factor.solve_in_place(r.as_mut())?;
        out.radius = 0.0;
        for j in 0..b {
            let xc = x.col_as_slice_mut(j);
            let mut norm2 = 0.0;
            for (i, xi) in xc.iter_mut().enumerate() {
                let y = r[(i, j)].to_f64() - *xi;
                norm2 += y * y;
                *xi = y;
            }
            // x_k had unit norm
            let ratio = norm2.sqrt();
            if !ratio.is_finite() {
                return Ok(Contraction {
                    max: f64::INFINITY,
                    radius: f64::INFINITY,
                });
            }
            out.max = out.max.max(ratio);
            out.radius = out.radius.max(ratio);
        }
        normalize(&mut x);
    }
    Ok(out)
}

/// Number of eigenvalues of the pencil below `shift` in the precision of `options`, with the
/// automatic f64 fallback of the [module documentation](crate::sturm): returns the count and how it
/// was made.
pub fn certified_count(
    symbolic: &PencilSymbolic,
    pencil: &SymmetricPencil,
    shift: f64,
    options: &SturmCountOptions,
) -> Result<(usize, SturmCount), EigenError> {
    options.validate()?;
    let mut report = SturmCount::new(options.precision);
    if options.precision == SturmPrecision::Single {
        let t = Instant::now();
        let single = symbolic.factorize_as::<f32>(pencil, shift);
        report.single_seconds += t.elapsed().as_secs_f64();
        match single {
            Ok(f) => {
                let t = Instant::now();
                let q = contraction_estimate(
                    &f,
                    pencil,
                    options.power_steps,
                    options.power_vectors,
                    options.seed,
                )?;
                report.estimate_seconds += t.elapsed().as_secs_f64();
                report.contraction = Some(q.max);
                report.radius = Some(q.radius);
                if q.max <= options.max_contraction {
                    return Ok((f.inertia().negative, report));
                }
                report.fallback = Some(SturmFallback::Contraction);
            }
            Err(EigenError::SingularShift { .. }) => {
                report.fallback = Some(SturmFallback::SingularSingle);
            }
            Err(e) => return Err(e),
        }
        // the f32 factor is dropped here, before the f64 one is made
    }
    report.precision = SturmPrecision::Double;
    let t = Instant::now();
    let count = count_below(symbolic, pencil, shift)?;
    report.double_seconds += t.elapsed().as_secs_f64();
    Ok((count, report))
}
