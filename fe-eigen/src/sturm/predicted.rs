//! The Sturm count of a band made from a factorization at a predicted shift, started on a
//! thread of its own before the band is known ([`crate::LanczosStart::count_shift`]), so that
//! it overlaps a solver's iterations: the thread, and the count of the band by that factor
//! when it certifies the band, else by [`check_band_certified`]. Shared by the Lanczos and
//! the Davidson. The shift is the caller's (a sweep extrapolates it from its previous speeds)
//! or the iteration's own ([`separating_shift`], [`crate::LanczosStart::early_count`]).

use std::time::Instant;

use super::{
    PredictedCount, SturmCheck, SturmCount, SturmCountOptions, check_band_certified,
    check_band_with_factor, next_beyond, sturm_margin,
};
use crate::error::EigenError;
use crate::factor::{PencilSymbolic, ShiftedFactor};
use crate::pencil::SymmetricPencil;

/// A predicted Sturm count's factorization running on its own thread.
pub(crate) type PendingCount<'scope, 's> = std::thread::ScopedJoinHandle<'scope, Factorized<'s>>;

/// What a predicted count's thread hands back.
pub(crate) struct Factorized<'s> {
    shift: f64,
    /// Whether the iteration placed the shift ([`separating_shift`]) rather than the caller.
    early: bool,
    factor: Result<ShiftedFactor<'s>, EigenError>,
    seconds: f64,
}

/// Whether a Sturm count may be factorized on a thread of its own beside a solver's
/// iterations when called from here ([`crate::LanczosStart::count_shift`],
/// [`crate::LanczosStart::early_count`]): never from inside the rayon pool (a blocked worker
/// could be the one the factorization needs) nor with one rayon thread.
pub(crate) fn counts_beside_iterations() -> bool {
    rayon::current_thread_index().is_none() && rayon::current_num_threads() > 1
}

/// A predicted count's shift when it may be factorized on a thread of its own: a finite
/// shift, and [`counts_beside_iterations`].
pub(crate) fn predicted_shift(shift: Option<f64>) -> Option<f64> {
    shift.filter(|s| s.is_finite() && counts_beside_iterations())
}

/// Starts the factorization of K − `shift`·M on a thread of `scope`; `early` when the
/// iteration placed the shift ([`separating_shift`]).
pub(crate) fn spawn_predicted_count<'scope, 's: 'scope>(
    scope: &'scope std::thread::Scope<'scope, '_>,
    symbolic: &'s PencilSymbolic,
    pencil: &'scope SymmetricPencil,
    shift: f64,
    early: bool,
) -> PendingCount<'scope, 's> {
    scope.spawn(move || {
        let t = Instant::now();
        let factor = symbolic.factorize(pencil, shift);
        Factorized {
            shift,
            early,
            factor,
            seconds: t.elapsed().as_secs_f64(),
        }
    })
}

/// A Ritz value θ of the shift-invert operator (K − σM)⁻¹M and its residual bound β: the
/// operator, self-adjoint in the M-inner product, has an eigenvalue in [θ − β, θ + β]
/// (β = ‖Op y − θ y‖_M for the M-unit Ritz vector y: the Krylov–Weinstein residual bound,
/// Parlett, *The Symmetric Eigenvalue Problem*, ch. 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RitzBound {
    pub(crate) theta: f64,
    pub(crate) beta: f64,
}

/// A Sturm shift placed by the iteration itself: the middle of the gap between the
/// estimates λ = σ + 1/θ of the band's top (the n-th Ritz value) and of the next one above
/// it, when their error intervals lie on either side of it — the top's
/// [σ + 1/(θ + β), σ + 1/(θ − β)] below, the next one's lower end σ + 1/(θ + β) above.
/// `None` while they do not (or θ ≤ β for the top: its interval reaches past infinity).
///
/// The intervals bound where an eigenvalue lies, not that no other one lies between them, so
/// the shift is a prediction: its count is used only when it certifies the band
/// ([`check_band_with_factor`]); a missed eigenvalue below it makes the usual count decide.
pub(crate) fn separating_shift(sigma: f64, top: RitzBound, next: RitzBound) -> Option<f64> {
    let finite = [top.theta, top.beta, next.theta, next.beta]
        .iter()
        .all(|v| v.is_finite());
    if !finite || top.theta <= top.beta || next.theta <= 0.0 || top.theta <= next.theta {
        return None;
    }
    let top_estimate = sigma + 1.0 / top.theta;
    let top_upper = sigma + 1.0 / (top.theta - top.beta);
    let next_lower = sigma + 1.0 / (next.theta + next.beta);
    let shift = 0.5 * (top_estimate + (sigma + 1.0 / next.theta));
    (top_upper < shift && shift < next_lower).then_some(shift)
}

/// A band to certify by a Sturm count, as [`check_band_certified`] takes it: no eigenvalue in
/// [`lower_shift`, top + margin) missing, `count_below_lower` of them below `lower_shift`,
/// `known` the converged eigenvalues, `estimates` every Ritz value (where the next one above
/// lies), σ the solver's shift.
pub(crate) struct Band<'a> {
    pub(crate) lower_shift: f64,
    pub(crate) count_below_lower: usize,
    pub(crate) top: f64,
    pub(crate) known: &'a [f64],
    pub(crate) estimates: &'a [f64],
    pub(crate) sigma: f64,
    pub(crate) relative_margin: f64,
}

/// The Sturm count of `band`: by the predicted factor of `pending` when its inertia
/// certifies the band ([`check_band_with_factor`]; that factor is freed first either way),
/// else [`check_band_certified`] in `options`' precision. The count's record says which, and
/// what the prediction was ([`SturmCount::predicted`]).
pub(crate) fn count_band(
    pending: Option<PendingCount<'_, '_>>,
    symbolic: &PencilSymbolic,
    pencil: &SymmetricPencil,
    band: &Band<'_>,
    options: &SturmCountOptions,
) -> Result<(SturmCheck, SturmCount), EigenError> {
    let (ready, record) = match pending {
        Some(handle) => {
            let (ready, record) = join_predicted_count(handle, pencil, band);
            (ready, Some(record))
        }
        None => (None, None),
    };
    let (check, mut count) = match ready {
        Some(ready) => ready,
        None => check_band_certified(
            symbolic,
            pencil,
            band.lower_shift,
            band.count_below_lower,
            band.top,
            band.known,
            band.estimates,
            band.sigma,
            band.relative_margin,
            options,
        )?,
    };
    count.predicted = record;
    Ok((check, count))
}

/// Joins a predicted count and checks `band` with it: the check and its count record when
/// the prediction certifies the band, else `None`; and the prediction's record.
fn join_predicted_count(
    handle: PendingCount<'_, '_>,
    pencil: &SymmetricPencil,
    band: &Band<'_>,
) -> (Option<(SturmCheck, SturmCount)>, PredictedCount) {
    let Factorized {
        shift,
        early,
        factor,
        seconds,
    } = match handle.join() {
        Ok(r) => r,
        Err(panic) => std::panic::resume_unwind(panic),
    };
    let check = factor.as_ref().ok().and_then(|f| {
        check_band_with_factor(
            f,
            pencil,
            band.lower_shift,
            band.count_below_lower,
            band.top,
            band.known,
            band.sigma,
            band.relative_margin,
        )
    });
    drop(factor);
    let record = PredictedCount {
        shift,
        early,
        factor_seconds: seconds,
        used: check.is_some(),
    };
    let ready = check.map(|check| {
        let mut count = SturmCount::double();
        count.double_seconds = seconds;
        let margin = sturm_margin(band.top, band.sigma, band.relative_margin, pencil);
        (count.next_estimate, count.relative_gap) =
            next_beyond(band.top, 1.0, band.estimates, margin, band.relative_margin);
        (check, count)
    });
    (ready, record)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bound(theta: f64, beta: f64) -> RitzBound {
        RitzBound { theta, beta }
    }

    /// The eigenvalues 1 and 2 above σ = 0 (θ = 1 and 0.5): with small bounds the shift is the
    /// middle, 1.5; a top bound reaching past the middle, or the next one's reaching below
    /// it, gives none.
    #[test]
    fn the_shift_lies_between_separated_error_intervals() {
        assert_eq!(
            separating_shift(0.0, bound(1.0, 1e-3), bound(0.5, 1e-3)),
            Some(1.5)
        );
        // the top's interval [1/1.4, 1/0.6 = 1.67] reaches past 1.5
        assert_eq!(
            separating_shift(0.0, bound(1.0, 0.4), bound(0.5, 1e-3)),
            None
        );
        // the next one's lower end 1/(0.5 + 0.2) = 1.43 lies below 1.5
        assert_eq!(
            separating_shift(0.0, bound(1.0, 1e-3), bound(0.5, 0.2)),
            None
        );
        // θ ≤ β: the top may be any eigenvalue above 1/(2θ)
        assert_eq!(
            separating_shift(0.0, bound(1.0, 1.0), bound(0.5, 1e-3)),
            None
        );
        // not ordered, or not finite
        assert_eq!(
            separating_shift(0.0, bound(0.5, 1e-3), bound(1.0, 1e-3)),
            None
        );
        assert_eq!(
            separating_shift(0.0, bound(f64::NAN, 1e-3), bound(0.5, 1e-3)),
            None
        );
        // a shifted problem: σ = 10 moves everything by 10
        assert_eq!(
            separating_shift(10.0, bound(1.0, 1e-3), bound(0.5, 1e-3)),
            Some(11.5)
        );
    }
}
