//! The modified Newton iteration with a frozen factor for A(u) u = f (the module documentation
//! of [`crate::prestress`]): residuals without assembly, the positive definite LDLᵀ factors of
//! the stiffened matrix, the stopping rule and the refactorizations.

use faer::sparse::SparseColMat;
use fe_eigen::{EigenError, PencilSymbolic, ShiftedFactor, SymmetricPencil};
use nalgebra::{Matrix3, SVector};
use rayon::prelude::*;

use super::anderson::Anderson;
use super::options::{PrestressOptions, PrestressStart};
use crate::assembly::Assembler;
use crate::error::FeError;
use crate::hex8::{ElementMatrix, expand_scalar};
use crate::stress_stiffness::element_stress_stiffness_of;

/// Name of the stress-stiffened static matrix in errors.
pub(crate) const STIFFENED_MATRIX: &str =
    "K + K_sigma - Omega^2 M_Omega (stress-stiffened prestress)";

/// The converged prestress displacement and the cost of getting it.
#[derive(Debug, Clone)]
pub(crate) struct PrestressSolution {
    /// u on the equations.
    pub displacement: Vec<f64>,
    /// Modified Newton updates (0 at Ω = 0).
    pub iterations: usize,
    /// Numeric LDLᵀ factorizations (K, then A(u₀), plus refactorizations).
    pub factorizations: usize,
    /// ‖Δu‖/‖u‖ of the last update (0 at Ω = 0).
    pub relative_change: f64,
}

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// y = A x for a structurally and numerically symmetric CSC matrix with both triangles
/// stored: row i equals column i, so y_i is a gather over column i, computed in parallel.
pub(crate) fn symmetric_mat_vec(a: &SparseColMat<usize, f64>, x: &[f64], y: &mut [f64]) {
    let (sym, val) = a.parts();
    let (cp, ri) = (sym.col_ptr(), sym.row_idx());
    const CHUNK: usize = 4096;
    y.par_chunks_mut(CHUNK).enumerate().for_each(|(c, ys)| {
        for (k, yi) in ys.iter_mut().enumerate() {
            let i = c * CHUNK + k;
            let mut s = 0.0;
            for p in cp[i]..cp[i + 1] {
                s += val[p] * x[ri[p]];
            }
            *yi = s;
        }
    });
}

/// K_σ(u) u by an element loop (nothing assembled).
fn stress_stiffness_times(asm: &Assembler<'_>, u: &[f64]) -> Result<Vec<f64>, FeError> {
    let nodal = asm.dofs().expand(u)?;
    asm.assemble_vector(|e| {
        let (k, ue) = element_stress_stiffness_of(asm, e, &nodal)?;
        let mut out = SVector::<f64, 24>::zeros();
        for a in 0..8 {
            for b in 0..8 {
                let kab = k[(a, b)];
                for c in 0..3 {
                    out[3 * a + c] += kab * ue[3 * b + c];
                }
            }
        }
        Ok(out)
    })
}

/// The residual f − (K + K_σ(u) − Ω² M_Ω) u.
/// `stiffened_u` is (K + K_σ(u)) u when already known (from the pencil just factored at u),
/// otherwise it is computed as K u (sparse product) + K_σ(u) u (element loop).
fn residual(
    asm: &Assembler<'_>,
    k: &SparseColMat<usize, f64>,
    m_omega: &SparseColMat<usize, f64>,
    omega: f64,
    f: &[f64],
    u: &[f64],
    stiffened_u: Option<Vec<f64>>,
) -> Result<Vec<f64>, FeError> {
    let ku = match stiffened_u {
        Some(v) => v,
        None => {
            let mut ku = vec![0.0; u.len()];
            symmetric_mat_vec(k, u, &mut ku);
            let ksu = stress_stiffness_times(asm, u)?;
            for (a, b) in ku.iter_mut().zip(&ksu) {
                *a += b;
            }
            ku
        }
    };
    let mut mu = vec![0.0; u.len()];
    symmetric_mat_vec(m_omega, u, &mut mu);
    let w = omega * omega;
    Ok((0..u.len()).map(|i| f[i] - ku[i] + w * mu[i]).collect())
}

fn solver_error(matrix: &'static str) -> impl Fn(EigenError) -> FeError {
    move |e| match e {
        EigenError::SingularShift { .. } => FeError::NotPositiveDefinite {
            matrix,
            reason: e.to_string(),
        },
        other => FeError::SparseSolver {
            matrix,
            reason: other.to_string(),
        },
    }
}

/// The LDLᵀ of K_slot − σ M_Ω, required positive definite (no negative pivot).
fn factorize_positive<'s>(
    symbolic: &'s PencilSymbolic,
    pencil: &SymmetricPencil,
    sigma: f64,
    matrix: &'static str,
) -> Result<ShiftedFactor<'s>, FeError> {
    let factor = symbolic
        .factorize(pencil, sigma)
        .map_err(solver_error(matrix))?;
    let negative = factor.inertia().negative;
    if negative > 0 {
        return Err(FeError::NotPositiveDefinite {
            matrix,
            reason: format!(
                "its LDL^T has {negative} negative pivots (of {}); expected none",
                factor.n()
            ),
        });
    }
    Ok(factor)
}

/// Checks that `a` has the assembler's pattern (every matrix of the iteration must, so that
/// one symbolic analysis serves them all).
fn check_pattern(
    asm: &Assembler<'_>,
    a: &SparseColMat<usize, f64>,
    name: &'static str,
) -> Result<(), FeError> {
    let p = asm.pattern();
    if !p.matches(a.symbolic()) {
        return Err(FeError::InvalidMesh {
            field: name,
            found: format!(
                "a {}x{} matrix with another sparsity pattern",
                a.nrows(),
                a.ncols()
            ),
            expected: format!(
                "the assembler's {n}x{n} pattern (assemble it with the same Assembler)",
                n = p.dim()
            ),
        });
    }
    Ok(())
}

/// The pencil (K + K_σ(u), M_Ω); its factorization at σ = Ω² is A(u). `u = None` gives
/// (K, M_Ω). K + K_σ(u) is assembled straight into a new value array of the shared pattern
/// (K_σ alone is never stored); the pencil gets a copy of M_Ω's values (the caller keeps
/// M_Ω for the residual and the final state) and shares one pattern between its two slots.
fn stiffened_pencil(
    asm: &Assembler<'_>,
    k: &SparseColMat<usize, f64>,
    m_omega: &SparseColMat<usize, f64>,
    u: Option<&[f64]>,
    matrix: &'static str,
) -> Result<SymmetricPencil, FeError> {
    let k_slot = match u {
        None => k.clone(),
        Some(u) => {
            let nodal = asm.dofs().expand(u)?;
            let mut values = asm.assemble_values(|e| -> Result<ElementMatrix, FeError> {
                let (ks, _) = element_stress_stiffness_of(asm, e, &nodal)?;
                Ok(expand_scalar(&ks, &Matrix3::identity()))
            })?;
            for (v, kv) in values.iter_mut().zip(k.parts().1) {
                *v += kv;
            }
            asm.pattern().to_sparse(values)?
        }
    };
    SymmetricPencil::from_matrices(k_slot, m_omega.clone()).map_err(solver_error(matrix))
}

/// The factor of A(u) = K + K_σ(u) − Ω² M_Ω (the pencil (K + K_σ(u), M_Ω) at σ = Ω²),
/// required positive definite, and (K + K_σ(u)) u from the assembled matrix (it saves the
/// element loop of the next residual); the pencil is freed once factored.
fn stiffened_factor<'s>(
    symbolic: &'s PencilSymbolic,
    asm: &Assembler<'_>,
    k: &SparseColMat<usize, f64>,
    m_omega: &SparseColMat<usize, f64>,
    omega: f64,
    u: &[f64],
) -> Result<(ShiftedFactor<'s>, Vec<f64>), FeError> {
    let pencil = stiffened_pencil(asm, k, m_omega, Some(u), STIFFENED_MATRIX)?;
    let mut stiffened_u = vec![0.0; u.len()];
    pencil
        .k()
        .mul_slice(u, &mut stiffened_u)
        .map_err(solver_error(STIFFENED_MATRIX))?;
    let factor = factorize_positive(symbolic, &pencil, omega * omega, STIFFENED_MATRIX)?;
    Ok((factor, stiffened_u))
}

/// Solves A(u) u = f by the modified Newton iteration of the module documentation.
/// `k` is K and `m_omega` is M_Ω, both with the assembler's pattern.
pub(crate) fn solve_stress_stiffened(
    asm: &Assembler<'_>,
    k: &SparseColMat<usize, f64>,
    m_omega: &SparseColMat<usize, f64>,
    omega: f64,
    f: &[f64],
    options: &PrestressOptions,
    start: &PrestressStart<'_>,
) -> Result<PrestressSolution, FeError> {
    check_inputs(asm, k, m_omega, f, options, start)?;
    const START: &str = "K (prestress start)";
    // The one symbolic analysis of the iteration: the caller's, or computed here (every
    // matrix of the iteration has the assembler's pattern).
    match start.symbolic {
        Some(symbolic) => {
            iterate_stress_stiffened(asm, k, m_omega, omega, f, options, start, symbolic)
                .map(|(solution, _)| solution)
        }
        None => {
            let pencil = stiffened_pencil(asm, k, m_omega, None, START)?;
            let symbolic =
                PencilSymbolic::analyze(&pencil, &options.factor).map_err(solver_error(START))?;
            drop(pencil);
            iterate_stress_stiffened(asm, k, m_omega, omega, f, options, start, &symbolic)
                .map(|(solution, _)| solution)
        }
    }
}

/// [`solve_stress_stiffened`] on `symbolic` (`start.symbolic` is not looked at), handing
/// back the iteration's own last frozen factor (`None` when it used the caller's
/// `start.factor` throughout, or at Ω = 0): the LDLᵀ of A(u_s) = K + K_σ(u_s) − Ω² M_Ω at the
/// iterate u_s it was made at, near the converged K_Ω, which an eigen solve can use as its
/// preconditioner.
#[allow(clippy::too_many_arguments)]
pub(crate) fn solve_stress_stiffened_keeping<'s>(
    asm: &Assembler<'_>,
    k: &SparseColMat<usize, f64>,
    m_omega: &SparseColMat<usize, f64>,
    omega: f64,
    f: &[f64],
    options: &PrestressOptions,
    start: &PrestressStart<'_>,
    symbolic: &'s PencilSymbolic,
) -> Result<(PrestressSolution, Option<ShiftedFactor<'s>>), FeError> {
    check_inputs(asm, k, m_omega, f, options, start)?;
    iterate_stress_stiffened(asm, k, m_omega, omega, f, options, start, symbolic)
}

fn check_inputs(
    asm: &Assembler<'_>,
    k: &SparseColMat<usize, f64>,
    m_omega: &SparseColMat<usize, f64>,
    f: &[f64],
    options: &PrestressOptions,
    start: &PrestressStart<'_>,
) -> Result<(), FeError> {
    options.validate()?;
    check_pattern(asm, k, "stiffness")?;
    check_pattern(asm, m_omega, "spin softening")?;
    if f.len() != k.nrows() {
        return Err(FeError::LengthMismatch {
            field: "centrifugal load",
            found: f.len(),
            expected: k.nrows(),
        });
    }
    if let Some(u0) = start.displacement {
        if u0.len() != k.nrows() {
            return Err(FeError::LengthMismatch {
                field: "prestress start displacement",
                found: u0.len(),
                expected: k.nrows(),
            });
        }
        if let Some(v) = u0.iter().find(|v| !v.is_finite()) {
            return Err(FeError::InvalidParameter {
                field: "prestress start displacement",
                value: *v,
                expected: "finite values",
            });
        }
    }
    Ok(())
}

/// The modified Newton iteration itself (inputs checked), with its last own frozen factor.
#[allow(clippy::too_many_arguments)]
fn iterate_stress_stiffened<'s>(
    asm: &Assembler<'_>,
    k: &SparseColMat<usize, f64>,
    m_omega: &SparseColMat<usize, f64>,
    omega: f64,
    f: &[f64],
    options: &PrestressOptions,
    start: &PrestressStart<'_>,
    symbolic: &'s PencilSymbolic,
) -> Result<(PrestressSolution, Option<ShiftedFactor<'s>>), FeError> {
    const START: &str = "K (prestress start)";
    // Start: the caller's u₀, F⁻¹ f with the caller's factor F, or u₀ = K⁻¹ f.
    if let Some(f0) = start.factor {
        check_start_factor(f0, k.nrows())?;
    }
    let (mut u, mut factorizations) = match (start.displacement, start.factor) {
        (Some(u0), _) => (u0.to_vec(), 0),
        (None, Some(f0)) => (f0.solve(f).map_err(solver_error(START))?, 0),
        (None, None) => {
            let pencil = stiffened_pencil(asm, k, m_omega, None, START)?;
            let u = factorize_positive(symbolic, &pencil, 0.0, START)?
                .solve(f)
                .map_err(solver_error(START))?;
            (u, 1)
        }
    };
    if omega == 0.0 {
        return Ok((
            PrestressSolution {
                displacement: u,
                iterations: 0,
                factorizations,
                relative_change: 0.0,
            },
            None,
        ));
    }
    let factor_at = |u: &[f64]| stiffened_factor(symbolic, asm, k, m_omega, omega, u);
    // The frozen factor: the caller's (`borrowed`) until the first refactorization, else
    // the iteration's own.
    let mut borrowed = start.factor;
    let mut owned: Option<ShiftedFactor<'s>> = None;
    let mut stiffened_u = None;
    if borrowed.is_none() {
        let (f0, su) = factor_at(&u)?;
        owned = Some(f0);
        stiffened_u = Some(su);
        factorizations += 1;
    }
    let mut history = Anderson::new(options.acceleration_depth);
    // The last update's norm, on the factor in use (None right after a refactorization: a
    // stale factor's updates understate the error by up to 1/(1 − q), so the first fresh
    // update may well be larger than the last stale one without any divergence).
    let mut previous_update: Option<f64> = None;
    // Whether the next measured ratio is the first on a factor made at the iterate its
    // first update started from (after a refactorization).
    let mut judge_fresh = false;
    let mut change = f64::INFINITY;
    let mut iterations = 0;
    let mut reason = "the iteration budget was used up";
    for iteration in 1..=options.max_iterations {
        iterations = iteration;
        let r = residual(asm, k, m_omega, omega, f, &u, stiffened_u.take())?;
        let factor = owned
            .as_ref()
            .or(borrowed)
            .ok_or_else(|| FeError::SparseSolver {
                matrix: STIFFENED_MATRIX,
                reason: "no frozen factor".into(),
            })?;
        let du = factor.solve(&r).map_err(solver_error(STIFFENED_MATRIX))?;
        let du_norm = norm(&du);
        let u_norm = u
            .iter()
            .zip(&du)
            .map(|(x, d)| (x + d) * (x + d))
            .sum::<f64>()
            .sqrt();
        change = if u_norm > 0.0 { du_norm / u_norm } else { 0.0 };
        if !(du_norm.is_finite() && u_norm.is_finite()) {
            reason = "the updates stopped being finite";
            break;
        }
        let ratio = previous_update.map(|p| du_norm / p);
        // A linear contraction with ratio q leaves an error of at most q/(1 − q) times the
        // last update: with q > 1/2 (a stale frozen factor) the update understates the error.
        let error_factor = ratio
            .filter(|q| *q < 1.0)
            .map_or(1.0, |q| (q / (1.0 - q)).max(1.0));
        if du_norm * error_factor <= options.tolerance * u_norm {
            for (x, d) in u.iter_mut().zip(&du) {
                *x += d;
            }
            return Ok((
                PrestressSolution {
                    displacement: u,
                    iterations: iteration,
                    factorizations,
                    relative_change: change,
                },
                owned,
            ));
        }
        let step = history.increment(&u, du);
        for (x, d) in u.iter_mut().zip(&step) {
            *x += d;
        }
        if judge_fresh && ratio.is_some_and(|q| q >= 1.0) {
            // The second update on a factor computed at the iterate of the first (a Picard
            // step) did not shrink: the residual is at its round-off floor, or the
            // iteration diverges.
            reason = "an update with a fresh factor did not shrink: round-off floor of the \
                      residual above the tolerance, or divergence";
            break;
        }
        if ratio.is_some() {
            judge_fresh = false;
        }
        if ratio.is_some_and(|q| q > options.refactor_ratio)
            && factorizations < options.max_factorizations
        {
            // The old factor's storage serves the new one (the factor is the largest object
            // of the iteration, never two at once; a borrowed one stays with its owner).
            borrowed = None;
            let (new_factor, new_stiffened_u) = match owned.take() {
                Some(old) => symbolic.reusing(old, || factor_at(&u))?,
                None => factor_at(&u)?,
            };
            owned = Some(new_factor);
            stiffened_u = Some(new_stiffened_u);
            factorizations += 1;
            // The mixing history and the update norms belong to the old operator.
            history.reset();
            previous_update = None;
            judge_fresh = true;
        } else {
            previous_update = Some(du_norm);
        }
    }
    Err(FeError::NotConverged {
        matrix: STIFFENED_MATRIX,
        reason,
        iterations,
        change,
        tolerance: options.tolerance,
    })
}

/// A caller's frozen factor must be of the iteration's size and positive definite.
fn check_start_factor(f0: &ShiftedFactor<'_>, n: usize) -> Result<(), FeError> {
    if f0.n() != n {
        return Err(FeError::LengthMismatch {
            field: "prestress start factor",
            found: f0.n(),
            expected: n,
        });
    }
    let negative = f0.inertia().negative;
    if negative > 0 {
        return Err(FeError::NotPositiveDefinite {
            matrix: "prestress start factor",
            reason: format!("its LDL^T has {negative} negative pivots (of {n}); expected none"),
        });
    }
    Ok(())
}
