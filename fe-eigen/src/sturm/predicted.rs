//! The Sturm count of a band made from a factorization at a predicted shift, started on a
//! thread of its own before the band is known ([`crate::LanczosStart::count_shift`]), so that
//! it overlaps a solver's iterations: the thread, and the count of the band by that factor
//! when it certifies the band, else by [`check_band_certified`]. Shared by the Lanczos and
//! the Davidson.

use std::time::Instant;

use super::{
    PredictedCount, SturmCheck, SturmCount, SturmCountOptions, check_band_certified,
    check_band_with_factor, next_beyond, sturm_margin,
};
use crate::error::EigenError;
use crate::factor::{PencilSymbolic, ShiftedFactor};
use crate::pencil::SymmetricPencil;

/// A predicted Sturm count's factorization running on its own thread: (shift, factor, seconds).
pub(crate) type PendingCount<'scope, 's> =
    std::thread::ScopedJoinHandle<'scope, (f64, Result<ShiftedFactor<'s>, EigenError>, f64)>;

/// Whether a predicted count ([`crate::LanczosStart::count_shift`]) may be factorized on a
/// thread of its own: a finite shift, never from inside the rayon pool (a blocked worker
/// could be the one the factorization needs) nor with one rayon thread.
pub(crate) fn predicted_shift(shift: Option<f64>) -> Option<f64> {
    shift.filter(|s| {
        s.is_finite() && rayon::current_thread_index().is_none() && rayon::current_num_threads() > 1
    })
}

/// Starts the factorization of K − `shift`·M on a thread of `scope`.
pub(crate) fn spawn_predicted_count<'scope, 's: 'scope>(
    scope: &'scope std::thread::Scope<'scope, '_>,
    symbolic: &'s PencilSymbolic,
    pencil: &'scope SymmetricPencil,
    shift: f64,
) -> PendingCount<'scope, 's> {
    scope.spawn(move || {
        let t = Instant::now();
        let factor = symbolic.factorize(pencil, shift);
        (shift, factor, t.elapsed().as_secs_f64())
    })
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
    let (shift, factor, seconds) = match handle.join() {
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
