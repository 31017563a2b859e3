//! The crate's error type: every failure names the field, the value and what was expected.
//!
//! The variants hold plain data only (numbers and strings, no solver results), so this file
//! depends on nothing else in the crate. A caller who wants the incomplete solution of a failed
//! Sturm check sets [`LanczosOptions::require_sturm`](crate::lanczos::LanczosOptions::require_sturm)
//! to false: the solution then comes back as `Ok`, with its check in `solution.sturm`, and
//! [`SturmCheck::ensure_passed`](crate::sturm::SturmCheck::ensure_passed) turns that check into
//! this error when wanted.

/// Everything that can go wrong in `fe-eigen`.
///
/// Bad input is reported here, never by a panic, and never by a silently wrong answer.
#[derive(Debug, thiserror::Error)]
pub enum EigenError {
    /// Two sizes that must agree do not (e.g. M is not the size of K).
    #[error("{field} is {found}, expected {expected}")]
    DimensionMismatch {
        /// What was measured, e.g. "M.nrows()".
        field: &'static str,
        /// The size required.
        expected: usize,
        /// The size given.
        found: usize,
    },
    /// A matrix entry or a parameter is NaN or infinite.
    #[error("{field} = {value} is not finite, expected a finite number")]
    NonFinite {
        /// Which value, e.g. "K[3, 4]" or "shift".
        field: String,
        /// The offending value.
        value: f64,
    },
    /// A matrix that must be symmetric (with its full pattern stored) is not.
    #[error(
        "{matrix} is not symmetric: entry ({row}, {col}) = {value} but ({col}, {row}) = {transpose}; \
         expected both triangles stored with equal values"
    )]
    NotSymmetric {
        /// "K" or "M".
        matrix: &'static str,
        /// Row of the entry.
        row: usize,
        /// Column of the entry.
        col: usize,
        /// Value at (row, col).
        value: f64,
        /// Value at (col, row) (0 when not stored).
        transpose: f64,
    },
    /// An option is out of its valid range.
    #[error("option {field} = {value} is invalid: expected {expected}")]
    InvalidOption {
        /// Name of the option field.
        field: &'static str,
        /// The value given, formatted.
        value: String,
        /// What is accepted.
        expected: String,
    },
    /// New matrix values were given on a pattern other than the one analysed.
    #[error("{matrix} has a different sparsity pattern from the one analysed: {detail}")]
    PatternMismatch {
        /// "K" or "M".
        matrix: &'static str,
        /// Where the patterns first differ.
        detail: String,
    },
    /// A sparsity pattern given for analysis is not canonical compressed-column form.
    #[error(
        "{matrix}'s sparsity pattern is not canonical in column {col}: {detail}; expected row \
         indices strictly increasing within each column and below the size"
    )]
    NotCanonical {
        /// "K" or "M".
        matrix: &'static str,
        /// The first offending column.
        col: usize,
        /// What is wrong there.
        detail: String,
    },
    /// K − σM is singular to working precision: σ is (numerically) an eigenvalue.
    #[error(
        "K - sigma*M with sigma = {shift} is singular to working precision: the LDL^T pivot of \
         unknown {index} is {pivot} (|pivot| <= {threshold}); sigma is numerically an \
         eigenvalue, move the shift"
    )]
    SingularShift {
        /// The shift σ.
        shift: f64,
        /// Original (unpermuted) index of the unknown whose pivot vanished.
        index: usize,
        /// The pivot value (0 when exactly zero or not finite).
        pivot: f64,
        /// The threshold |pivot| had to exceed.
        threshold: f64,
    },
    /// A matrix that must be symmetric positive definite is not.
    #[error("{matrix} is not positive definite: {detail}")]
    NotPositiveDefinite {
        /// Which matrix, e.g. "M".
        matrix: &'static str,
        /// What was observed.
        detail: String,
    },
    /// The fill-reducing ordering could not be computed.
    #[error("fill-reducing ordering failed: {0}")]
    Ordering(String),
    /// faer reported a failure in symbolic or numeric factorization (e.g. out of memory).
    #[error("factorization failed: {0}")]
    Factorization(String),
    /// Lanczos used its whole restart budget.
    #[error(
        "Lanczos did not converge within {restarts} restarts: {converged} of {wanted} wanted \
         eigenpairs reached the relative residual tolerance {tolerance:e}; the best \
         unconverged residual was {best_residual:e}"
    )]
    NotConverged {
        /// Restarts used (= `max_restarts`).
        restarts: usize,
        /// Wanted pairs that converged.
        converged: usize,
        /// Wanted pairs.
        wanted: usize,
        /// The tolerance asked for.
        tolerance: f64,
        /// Smallest true relative residual among the wanted, unconverged Ritz pairs.
        best_residual: f64,
    },
    /// The Sturm-sequence count shows that eigenvalues were missed: the counts of the failed
    /// [`SturmCheck`](crate::sturm::SturmCheck). (The incomplete solution is not attached; see
    /// the module documentation for how to get it.)
    #[error(
        "Sturm check failed: K - sigma*M at sigma = {shift} has {count_below} eigenvalues below \
         it, but only {found_below} are accounted for ({count_below_lower} below the lower shift \
         {lower_shift} plus the computed ones); expected the two counts equal (eigenvalues were \
         missed)"
    )]
    MissedEigenvalues {
        /// Lower end of the checked band.
        lower_shift: f64,
        /// Eigenvalues below `lower_shift`.
        count_below_lower: usize,
        /// The check shift σ_top.
        shift: f64,
        /// Eigenvalues below `shift` (negative pivots of K − σ_top M).
        count_below: usize,
        /// Eigenvalues below `shift` accounted for.
        found_below: usize,
    },
    /// faer's dense symmetric eigensolver did not converge.
    #[error("the dense self-adjoint eigensolver did not converge")]
    DenseNoConvergence,
}
