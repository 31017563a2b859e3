//! Block generalized Davidson for the lowest eigenpairs of K x = λ M x, preconditioned by the
//! LDLᵀ of a nearby matrix F ≈ K − σM instead of a factorization of the pencil itself.
//!
//! The use: a rotating blade's prestress has just factored F = K + K_σ(u_s) − Ω² M_Ω at a
//! start state u_s (the frozen operator of its modified Newton iteration), and the eigen
//! pencil is K_Ω = K + K_σ(u) − Ω² M_Ω at the converged u, which differs from F by the stress
//! stiffness of u − u_s. A shift-invert Lanczos needs the LDLᵀ of K_Ω itself (a second
//! factorization, the costliest step at the paper's mesh); this solver uses F as it is.
//!
//! The method (Davidson 1975; the block form of Crouzeix, Philippe & Sadkane 1994, also
//! called block generalized Davidson): an M-orthonormal basis V with W = KV and Z = MV kept
//! beside it (as the Lanczos keeps V and Z), and at each step
//!
//! 1. the Rayleigh-Ritz pairs (θ, s) of H = VᵀKV, ascending; Ritz vectors x = Vs;
//! 2. their residuals r = Kx − θMx = (W − θZ)s, relative as in the Lanczos,
//!    ‖r‖₂ / (‖K‖_∞ ‖x‖₂);
//! 3. the correction block T = F⁻¹ (r₁ … r_q) of the q ≤ p lowest Ritz pairs not yet
//!    converged (the next ones above the band when fewer than p are left), M-orthogonalized
//!    against V and appended, with KT and MT;
//! 4. a thick restart to the lowest Ritz vectors when the basis is full.
//!
//! With F = K − σM exactly, F⁻¹r = x − (θ − σ)(K − σM)⁻¹Mx: the basis grows by the
//! shift-invert operator applied to the Ritz vectors, as in a block Krylov method. With
//! F ≠ K − σM the correction also carries F⁻¹(K − σM − F)x, which is what moves the vectors
//! from F's eigenvectors to the pencil's: every step corrects with the TRUE residual, so the
//! result is as accurate as with an exact factor, and only the rate depends on how near F is
//! (the same reason the prestress's modified Newton iteration converges to the true fixed
//! point on a frozen factor).
//!
//! Certification is the Lanczos's: the returned pairs have true residuals (recomputed with K
//! at the end) below the tolerance (the iteration aims at [`DAVIDSON_RESIDUAL_MARGIN`] times
//! it, for the Lanczos's eigenvalue accuracy), and a Sturm count at the top of the band proves no
//! eigenvalue below it is missing. The count is made from −∞: this solver finds the lowest
//! eigenvalues of the pencil, whatever their sign, so none is assumed below a shift. The
//! preconditioner's factor is dropped before the count factorizes (one factor at a time).
//! A failed count is an error ([`EigenError::MissedEigenvalues`]) with `require_sturm`, or a
//! solution with `sturm.passed == false` without it; there is no recovery here (the caller
//! may fall back to [`crate::lanczos::solve_pencil_from`], which recovers by locking).

use std::time::Instant;

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Par, Side};

use crate::basis::{MBasis, dot, relative_residual};
use crate::error::EigenError;
use crate::factor::{PencilSymbolic, ShiftedFactor};
use crate::lanczos::{
    EigenSolution, LanczosOptions, LanczosStart, LanczosStats, Wanted, basis_par,
    checked_basis_size, validate, validate_start,
};
use crate::pencil::SymmetricPencil;
use crate::sturm::{Band, PendingCount, count_band, predicted_shift, spawn_predicted_count};

/// The Davidson iterates to [`DAVIDSON_RESIDUAL_MARGIN`] × the tolerance before it returns.
///
/// The tolerance bounds ‖Kx − λMx‖ / (‖K‖_∞ ‖x‖₂), which for the lowest modes of a slender
/// structure (λ far below ‖K‖/‖M‖) leaves an eigenvalue error of order (residual)² that a
/// shift-invert Lanczos never shows, because its Krylov space converges the lowest modes
/// well past the tolerance: on the medium Bo 105 mesh at 44.5 rad/s its 20 modes had
/// residuals of 1e-12 against a tolerance of 1e-10. A Davidson stops as soon as the
/// tolerance is met: with the prestress's factor as preconditioner the frequencies then
/// differed from a Lanczos at 1e-13 by 3.4e-8 (medium) and 1.8e-7 (paper mesh). With the
/// margin 0.1, measured on the medium mesh: the same eigenvalue agreement as the Lanczos's
/// own (a few 1e-9), for about one block solve more.
pub const DAVIDSON_RESIDUAL_MARGIN: f64 = 0.1;

/// Iterations without a smaller largest band residual after which a band already within
/// the tolerance (but not the margin) is accepted: the residuals' round-off floor.
const STAGNATION_STEPS: usize = 3;

/// Iterations without a smaller largest band residual after which a band still above the
/// tolerance is [`EigenError::NotConverged`]: a tolerance below the round-off floor, or a
/// preconditioner too far from the pencil. (`max_restarts` alone would allow about three
/// block solves per restart, hundreds of passes over the factor, before saying so.)
pub const DAVIDSON_STALL_LIMIT: usize = 20;

/// The lowest `options.n_wanted` eigenpairs of the pencil by block generalized Davidson
/// preconditioned with `preconditioner`, the LDLᵀ of a symmetric matrix near K − σM on the
/// pencil's pattern (module documentation), started from `start` (n × q, the columns are put
/// in the basis) or from a random block.
///
/// Options used: `n_wanted`, `tolerance`, `max_restarts`, `krylov_dim`, `block_size` (see
/// [`crate::lanczos::basis_size`]), `seed`, the Sturm fields and `require_sturm`; `wanted` must be
/// [`Wanted::LowestAbove`] (the lowest eigenvalues: σ enters only the Sturm margin). The
/// preconditioner is consumed and freed before the Sturm count. The solution's
/// `count_below_shift` is the number of returned eigenvalues below σ (the count certifies
/// there are no others), and its `stats.factor_seconds` is 0 (no factorization at σ).
///
/// Errors: invalid options or start, a wrong-size preconditioner, a non-finite residual (a
/// preconditioner that is singular in practice), [`EigenError::NotConverged`] when the
/// restart budget runs out or the band's residual stops falling above the tolerance
/// ([`DAVIDSON_STALL_LIMIT`]), and with `require_sturm` a failed count.
pub fn solve_preconditioned<'s>(
    pencil: &SymmetricPencil,
    symbolic: &'s PencilSymbolic,
    preconditioner: ShiftedFactor<'s>,
    options: &LanczosOptions,
    start: Option<MatRef<'_, f64>>,
) -> Result<EigenSolution, EigenError> {
    let t_total = Instant::now();
    let (converged, stats) = run(pencil, symbolic, &preconditioner, options, start, false)?;
    // the preconditioner is released, its storage lent to the count's factorization
    symbolic.reusing(preconditioner, || {
        certify(pencil, symbolic, converged, stats, options, t_total, None)
    })
}

/// [`solve_preconditioned`] with a borrowed preconditioner, which the caller keeps (a sweep
/// over rotor speeds preconditions several speeds with one factor), started from
/// `start.vectors`; with `start.count_shift` (a shift predicted above the band) K − shift·M
/// is factorized on a thread of its own while the Davidson iterates, and its inertia is the
/// Sturm count when it certifies the band ([`crate::sturm::check_band_with_factor`]),
/// otherwise the usual count is made (beside the caller's factor: two factors at the peak).
/// `start.keep_factor` is ignored (there is no factor at σ to hand back). The prediction
/// only decides whether the count overlaps the iterations; the certificate is the same.
///
/// A second stopping test, for the warm starts this form is for. Started from vectors
/// already near the pencil's (a neighbouring speed's modes), the residual test of
/// [`solve_preconditioned`] is met after 2-3 block solves, before the lowest eigenvalues are
/// as accurate as a shift-invert Lanczos's: in a medium-mesh Bo 105 sweep preconditioned
/// this way the first lag at 7.6 rad/s was 9.2e-6 above the Lanczos's (fine mesh: the first
/// flap 2.9e-4). So a returned pair (λ, x) also has η² = rᵀF⁻¹r / xᵀKx ≤ the tolerance,
/// r = Kx − λMx. With F = K, η is the relative residual of the shift-invert operator K⁻¹M in
/// the K inner product, and the relative error of the Rayleigh quotient λ is at most about
/// η²/δ, δ the relative gap to the nearest other eigenvalue (the quadratic residual bound
/// of a Rayleigh quotient, for K⁻¹M); with F ≠ K it is off by at most the spread of F⁻¹K's
/// spectrum. The corrections F⁻¹r it needs are the next block when it fails. With it (in
/// place of the residual margin, in a scratch build) the same sweeps agreed with the
/// Lanczos's to 5.1e-8 (medium) and 1.0e-8 (fine); it costs a
/// block solve of `n_wanted` columns, and one correction block or two (on the fine mesh,
/// cold at 44.5 rad/s: 14 block solves against 12, which is why [`solve_preconditioned`],
/// whose cold starts were measured as accurate without it, does not make it).
pub fn solve_preconditioned_by(
    pencil: &SymmetricPencil,
    symbolic: &PencilSymbolic,
    preconditioner: &ShiftedFactor<'_>,
    options: &LanczosOptions,
    start: &LanczosStart<'_>,
) -> Result<EigenSolution, EigenError> {
    let t_total = Instant::now();
    let predicted = predicted_shift(start.count_shift);
    std::thread::scope(|scope| {
        let pending =
            predicted.map(|shift| spawn_predicted_count(scope, symbolic, pencil, shift, false));
        let run = run(
            pencil,
            symbolic,
            preconditioner,
            options,
            start.vectors,
            true,
        );
        let (converged, stats) = run?;
        certify(
            pencil, symbolic, converged, stats, options, t_total, pending,
        )
    })
}

/// The checks and the iterations of both entry points: the converged pairs and the counters;
/// with `eigenvalue_test`, the returned pairs pass [`energy_residuals`]' test too.
fn run(
    pencil: &SymmetricPencil,
    symbolic: &PencilSymbolic,
    preconditioner: &ShiftedFactor<'_>,
    options: &LanczosOptions,
    start: Option<MatRef<'_, f64>>,
    eigenvalue_test: bool,
) -> Result<(Converged, LanczosStats), EigenError> {
    let n = pencil.n();
    validate(options, n)?;
    if options.wanted != Wanted::LowestAbove {
        return Err(EigenError::InvalidOption {
            field: "LanczosOptions::wanted",
            value: format!("{:?}", options.wanted),
            expected: "LowestAbove (the Davidson solver finds the lowest eigenvalues)".into(),
        });
    }
    if preconditioner.n() != n {
        return Err(EigenError::InvalidOption {
            field: "preconditioner",
            value: format!("a factor of size {}", preconditioner.n()),
            expected: format!("a factor of the pencil's size {n}"),
        });
    }
    if let Some(x) = start {
        validate_start(x, n)?;
    }
    let (p, ncv) = checked_basis_size(n, options)?;
    let par = basis_par(symbolic);
    let mut dv = Davidson {
        pencil,
        basis: MBasis::new(pencil.m(), pencil.m_norm(), ncv, options.seed, par),
        w: Mat::zeros(n, ncv),
        h: Mat::zeros(ncv, ncv),
        m: 0,
        par,
        stats: LanczosStats::start(ncv, p, 0.0),
    };
    dv.start(start, p)?;
    let converged = dv.iterate(preconditioner, options, p, eigenvalue_test)?;
    dv.stats.matvecs += std::mem::take(&mut dv.basis.matvecs);
    Ok((converged, dv.stats))
}

/// The Sturm count of the converged band, from −∞ to its top: by the predicted factor in
/// `pending` when it certifies the band, else a count of its own; then the solution.
fn certify(
    pencil: &SymmetricPencil,
    symbolic: &PencilSymbolic,
    converged: Converged,
    mut stats: LanczosStats,
    options: &LanczosOptions,
    t_total: Instant,
    pending: Option<PendingCount<'_, '_>>,
) -> Result<EigenSolution, EigenError> {
    let ts = Instant::now();
    let top = converged
        .values
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let band = Band {
        lower_shift: f64::NEG_INFINITY,
        count_below_lower: 0,
        top,
        known: &converged.values,
        estimates: &converged.estimates,
        sigma: options.shift,
        relative_margin: options.sturm_relative_margin,
    };
    let (sturm, count) = count_band(pending, symbolic, pencil, &band, &options.sturm_count)?;
    stats.sturm_count = count;
    stats.sturm_seconds = ts.elapsed().as_secs_f64();
    stats.total_seconds = t_total.elapsed().as_secs_f64();
    let count_below_shift = converged
        .values
        .iter()
        .filter(|&&v| v < options.shift)
        .count();
    let solution = EigenSolution {
        values: converged.values,
        vectors: converged.vectors,
        residuals: converged.residuals,
        shift: options.shift,
        count_below_shift,
        sturm,
        stats,
        factor_stats: symbolic.stats().clone(),
    };
    if options.require_sturm {
        sturm.ensure_passed()?;
    }
    Ok(solution)
}

/// The converged pairs (ascending, true residuals) and every Ritz value of the last
/// Rayleigh-Ritz step (where the Sturm count places its shift).
struct Converged {
    values: Vec<f64>,
    vectors: Mat<f64>,
    residuals: Vec<f64>,
    estimates: Vec<f64>,
}

struct Davidson<'p> {
    pencil: &'p SymmetricPencil,
    basis: MBasis<'p>,
    /// W = K V.
    w: Mat<f64>,
    /// H = VᵀKV (the leading m × m block).
    h: Mat<f64>,
    /// Columns in use.
    m: usize,
    par: Par,
    stats: LanczosStats,
}

impl Davidson<'_> {
    // The start: the given directions (all of them, up to the basis less two blocks), or p
    // random vectors; then W and H.
    fn start(&mut self, guess: Option<MatRef<'_, f64>>, p: usize) -> Result<(), EigenError> {
        let n = self.basis.n;
        let w = match guess {
            Some(x) => {
                let q = x.ncols().min(self.basis.ncv - 2 * p).max(1);
                Mat::from_fn(n, q, |i, j| x[(i, j)])
            }
            None => Mat::from_fn(n, p, |_, _| self.basis.rng.next_f64()),
        };
        let (_, before) = self.basis.m_norms(&w)?;
        let q = w.ncols();
        self.basis.qr_into(w, 0, &before)?;
        self.extend(0, q);
        Ok(())
    }

    // W and H for the new columns [m, m + q) of V.
    fn extend(&mut self, m: usize, q: usize) {
        let n = self.basis.n;
        let vq = Mat::from_fn(n, q, |i, j| self.basis.v[(i, m + j)]);
        let mut kq = Mat::<f64>::zeros(n, q);
        self.pencil.k().mul_mat_unchecked(vq.as_ref(), kq.as_mut());
        self.stats.matvecs += q;
        let mut hq = Mat::<f64>::zeros(m + q, q);
        matmul(
            hq.as_mut(),
            Accum::Replace,
            self.basis.v.as_ref().subcols(0, m + q).transpose(),
            kq.as_ref(),
            1.0,
            self.par,
        );
        for j in 0..q {
            self.w
                .col_as_slice_mut(m + j)
                .copy_from_slice(kq.col_as_slice(j));
            for i in 0..m + q {
                self.h[(i, m + j)] = hq[(i, j)];
                self.h[(m + j, i)] = hq[(i, j)];
            }
        }
        // the new diagonal block, symmetrized
        for i in 0..q {
            for j in 0..i {
                let s = 0.5 * (hq[(m + i, j)] + hq[(m + j, i)]);
                self.h[(m + i, m + j)] = s;
                self.h[(m + j, m + i)] = s;
            }
        }
        self.m = m + q;
    }

    // Appends the block t (n × q) M-orthogonalized against the basis (two Gram-Schmidt
    // passes, then CholQR2 with the M-norms before projection by Pythagoras, as the
    // Lanczos's step does: one product with M for the block).
    fn append(&mut self, mut t: Mat<f64>) -> Result<(), EigenError> {
        let (m, q) = (self.m, t.ncols());
        let (_, mt, before) = self.basis.project_block(m, &mut t)?;
        self.basis.orthonormalize_into(t, mt, m, &before)?;
        self.extend(m, q);
        Ok(())
    }

    // Keeps the lowest k Ritz vectors: V ← V S_k, Z, W likewise, H = diag(θ_k).
    fn restart(&mut self, s: &Mat<f64>, theta: &[f64], k: usize) {
        let m = self.m;
        let sk = Mat::from_fn(m, k, |i, j| s[(i, j)]);
        self.basis.rotate(m, &sk);
        crate::basis::rotate_in_place(&mut self.w, m, &sk);
        self.h.fill(0.0);
        for (j, t) in theta.iter().take(k).enumerate() {
            self.h[(j, j)] = *t;
        }
        self.m = k;
        self.stats.restarts += 1;
    }

    // The Davidson steps until the lowest nev Ritz pairs have true residuals ≤ tolerance.
    fn iterate(
        &mut self,
        preconditioner: &ShiftedFactor<'_>,
        options: &LanczosOptions,
        p: usize,
        eigenvalue_test: bool,
    ) -> Result<Converged, EigenError> {
        let nev = options.n_wanted;
        let ncv = self.basis.ncv;
        let n = self.basis.n;
        let knorm = self.pencil.k_norm().max(f64::MIN_POSITIVE);
        let target = options.tolerance * DAVIDSON_RESIDUAL_MARGIN;
        let mut best_band = f64::INFINITY;
        let mut stalled = 0;
        // corrections already solved by the eigenvalue test, to append next, and how many
        // pairs failed it
        let mut energy_block: Option<Mat<f64>> = None;
        let mut energy_failed = 0;
        loop {
            let m = self.m;
            let hs = Mat::from_fn(m, m, |i, j| 0.5 * (self.h[(i, j)] + self.h[(j, i)]));
            let evd = hs
                .self_adjoint_eigen(Side::Lower)
                .map_err(|_| EigenError::DenseNoConvergence)?;
            let mut order: Vec<usize> = (0..m).collect();
            order.sort_by(|&a, &b| evd.S()[a].total_cmp(&evd.S()[b]));
            let theta: Vec<f64> = order.iter().map(|&i| evd.S()[i]).collect();
            let s = Mat::from_fn(m, m, |i, j| evd.U()[(i, order[j])]);
            // residuals of the lowest t Ritz pairs, from W and Z
            let t = m.min(nev + p);
            let st = Mat::from_fn(m, t, |i, j| s[(i, j)]);
            let x = self.combine(&self.basis.v, &st);
            let kx = self.combine(&self.w, &st);
            let mx = self.combine(&self.basis.z, &st);
            let residuals: Vec<f64> = (0..t)
                .map(|j| {
                    relative_residual(
                        x.col_as_slice(j),
                        kx.col_as_slice(j),
                        mx.col_as_slice(j),
                        theta[j],
                        knorm,
                    )
                })
                .collect();
            if let Some(bad) = residuals.iter().position(|r| !r.is_finite()) {
                return Err(EigenError::NonFinite {
                    field: format!("Davidson residual of Ritz pair {bad}"),
                    value: residuals[bad],
                });
            }
            // the band's largest residual, and whether it still falls
            let band = residuals.iter().take(nev).copied().fold(0.0, f64::max);
            if t >= nev && band < best_band {
                best_band = band;
                stalled = 0;
            } else {
                stalled += 1;
            }
            let floor = t >= nev && band <= options.tolerance && stalled >= STAGNATION_STEPS;
            let threshold = if floor { options.tolerance } else { target };
            let unconverged: Vec<usize> = (0..t.min(nev))
                .filter(|&j| residuals[j] > threshold)
                .collect();
            if unconverged.is_empty() && t >= nev {
                // the true residuals, with K applied to the Ritz vectors themselves
                let xs = Mat::from_fn(n, nev, |i, j| x[(i, j)]);
                let mut kxs = Mat::<f64>::zeros(n, nev);
                self.pencil.k().mul_mat_unchecked(xs.as_ref(), kxs.as_mut());
                self.stats.matvecs += nev;
                let mut values = Vec::with_capacity(nev);
                let mut true_res = Vec::with_capacity(nev);
                for j in 0..nev {
                    let (xj, kxj, mxj) =
                        (xs.col_as_slice(j), kxs.col_as_slice(j), mx.col_as_slice(j));
                    let lambda = dot(xj, kxj) / dot(xj, mxj);
                    values.push(lambda);
                    true_res.push(relative_residual(xj, kxj, mxj, lambda, knorm));
                }
                if true_res.iter().all(|r| *r <= options.tolerance) {
                    let bad = if eigenvalue_test {
                        let (eta2, corrections) =
                            energy_residuals(self, preconditioner, &xs, &kxs, &mx, &values)?;
                        let bad: Vec<usize> =
                            (0..nev).filter(|&j| eta2[j] > options.tolerance).collect();
                        energy_failed = bad.len();
                        // the corrections of the pairs that fail it are the next block
                        energy_block = (!bad.is_empty()).then(|| {
                            Mat::from_fn(n, bad.len().min(p), |i, c| corrections[(i, bad[c])])
                        });
                        bad.len()
                    } else {
                        0
                    };
                    if bad == 0 {
                        return Ok(Converged {
                            values,
                            vectors: xs,
                            residuals: true_res,
                            estimates: theta,
                        });
                    }
                }
            }
            if self.stats.restarts >= options.max_restarts || stalled >= DAVIDSON_STALL_LIMIT {
                // (pairs that passed the residual test but not this step's eigenvalue test
                // are not converged either)
                let failed_eigenvalue_test = energy_block.as_ref().map_or(0, |_| energy_failed);
                let converged =
                    (nev.min(t) - unconverged.len()).saturating_sub(failed_eigenvalue_test);
                return Err(EigenError::NotConverged {
                    restarts: self.stats.restarts,
                    converged,
                    wanted: nev,
                    tolerance: options.tolerance,
                    best_residual: unconverged
                        .iter()
                        .map(|&j| residuals[j])
                        .fold(f64::INFINITY, f64::min),
                });
            }
            let block = match energy_block.take() {
                // the eigenvalue test's corrections, solved already
                Some(block) => block,
                None => {
                    // the correction block: the lowest pairs not within the margin, then
                    // those above the band
                    let mut sel: Vec<usize> = unconverged.iter().copied().take(p).collect();
                    sel.extend(
                        (nev.min(t)..t)
                            .filter(|&j| residuals[j] > target)
                            .take(p - sel.len()),
                    );
                    if sel.is_empty() {
                        // converged on W but not on K applied afresh (drift): correct the band
                        sel = (0..nev.min(p)).collect();
                    }
                    let mut block = Mat::from_fn(n, sel.len(), |i, c| {
                        let j = sel[c];
                        kx[(i, j)] - theta[j] * mx[(i, j)]
                    });
                    let ts = Instant::now();
                    preconditioner.solve_in_place(block.as_mut())?;
                    self.stats.solve_seconds += ts.elapsed().as_secs_f64();
                    self.stats.block_solves += 1;
                    self.stats.solves += sel.len();
                    block
                }
            };
            if self.m + block.ncols() > ncv {
                let k = ((ncv + nev) / 2)
                    .max(nev + p)
                    .min(ncv - block.ncols())
                    .min(self.m);
                self.restart(&s, &theta, k);
            }
            self.append(block)?;
        }
    }

    // a[:, 0..m) · s for the basis-sized matrix a (V, W or Z).
    fn combine(&self, a: &Mat<f64>, s: &Mat<f64>) -> Mat<f64> {
        let mut out = Mat::<f64>::zeros(self.basis.n, s.ncols());
        matmul(
            out.as_mut(),
            Accum::Replace,
            a.as_ref().subcols(0, s.nrows()),
            s.as_ref(),
            1.0,
            self.par,
        );
        out
    }
}

/// The eigenvalue test of [`solve_preconditioned_by`] for the Ritz pairs (λ_j, x_j) with
/// K x_j in `kx` and M x_j in `mx`: η_j² = r_jᵀ F⁻¹ r_j / x_jᵀ K x_j, r_j = K x_j − λ_j M x_j,
/// and the corrections F⁻¹ r_j (one block solve, counted in `dv`'s statistics).
fn energy_residuals(
    dv: &mut Davidson<'_>,
    preconditioner: &ShiftedFactor<'_>,
    x: &Mat<f64>,
    kx: &Mat<f64>,
    mx: &Mat<f64>,
    values: &[f64],
) -> Result<(Vec<f64>, Mat<f64>), EigenError> {
    let (n, q) = (x.nrows(), x.ncols());
    let r = Mat::from_fn(n, q, |i, j| kx[(i, j)] - values[j] * mx[(i, j)]);
    let mut t = r.clone();
    let ts = Instant::now();
    preconditioner.solve_in_place(t.as_mut())?;
    dv.stats.solve_seconds += ts.elapsed().as_secs_f64();
    dv.stats.block_solves += 1;
    dv.stats.solves += q;
    let mut eta2 = Vec::with_capacity(q);
    for j in 0..q {
        let e =
            dot(r.col_as_slice(j), t.col_as_slice(j)) / dot(x.col_as_slice(j), kx.col_as_slice(j));
        if !e.is_finite() {
            return Err(EigenError::NonFinite {
                field: format!("Davidson energy residual of Ritz pair {j}"),
                value: e,
            });
        }
        eta2.push(e.abs());
    }
    Ok((eta2, t))
}
