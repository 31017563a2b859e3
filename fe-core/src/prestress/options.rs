//! What the prestress iteration is asked for: its stopping rule, refactorization policy and
//! Anderson depth ([`PrestressOptions`]), and the start a caller may give
//! ([`PrestressStart`]: displacement, frozen factor, symbolic analysis).

use fe_eigen::{FactorOptions, Ordering, PencilSymbolic, ShiftedFactor};

use crate::error::FeError;

/// Relative change ‖Δu‖/‖u‖ at which the stress-stiffened prestress iteration stops by
/// default ([`PrestressOptions::default`]).
///
/// 1e-6 (it was 1e-7 with the Picard iteration): measured on the medium Bo 105 mesh
/// (55,296 DOFs, Ω = 44.5 rad/s), 1e-6 instead of 1e-7 changes the first 10 rotating
/// frequencies by at most 4.5e-9 relative (and by 7e-10 on the λ = 12 test beam, see
/// tests/prestress.rs), while it stays ten times further from the round-off floor of the
/// residual (≈ 1e-9 relative change at the medium mesh, growing with refinement).
pub const PRESTRESS_TOLERANCE: f64 = 1e-6;

/// The largest [`PrestressOptions::acceleration_depth`].
const MAX_ACCELERATION_DEPTH: usize = 8;

/// Options of the stress-stiffened prestress iteration (see the module documentation).
#[derive(Debug, Clone)]
pub struct PrestressOptions {
    /// Stop when the relative change of an update ‖Δu‖/‖u‖, times max(1, q/(1 − q)) with q
    /// the contraction ratio of the last two updates (module documentation), is at most this
    /// (default [`PRESTRESS_TOLERANCE`] = 1e-6). Finite and > 0.
    pub tolerance: f64,
    /// Error ([`FeError::NotConverged`]) after this many updates without convergence (the
    /// start u₀ = K⁻¹ f is not counted; default 50). At least 1.
    pub max_iterations: usize,
    /// Refactor A(u) at the current iterate when ‖Δu_{k+1}‖ > `refactor_ratio` · ‖Δu_k‖
    /// (poor contraction of the frozen factor; default 0.5). Finite and > 0.
    pub refactor_ratio: f64,
    /// At most this many numeric factorizations in all (the start K included; default 6):
    /// beyond it the last factor is kept frozen whatever the contraction. Bounds the cost
    /// when the tolerance is below the round-off floor of the residual (≈ 1e-11 relative
    /// change on the test blades), where the update ratios are noise. At least 2.
    pub max_factorizations: usize,
    /// The sparse LDLᵀ of fe-eigen (default: METIS nested dissection, otherwise fe-eigen's
    /// defaults).
    pub factor: FactorOptions,
    /// Anderson acceleration depth m (Walker & Ni 2011, "Anderson acceleration for
    /// fixed-point iterations", SIAM J. Numer. Anal. 49(4)): 0 (default) is plain modified
    /// Newton; m ≥ 1 mixes the last m + 1 updates g_j = F⁻¹ r(u_j): with ΔG, ΔU the
    /// differences of successive updates and iterates, γ = argmin ‖g_k − ΔG γ‖₂ and
    /// u_{k+1} = u_k + g_k − (ΔU + ΔG) γ. The history restarts at every refactorization.
    /// The fixed point and the stopping test (on ‖g_k‖) are unchanged. At most 8.
    pub acceleration_depth: usize,
}

/// Where the stress-stiffened prestress iteration starts and what it may reuse (the default
/// starts from u₀ = K⁻¹ f with its own symbolic analysis).
#[derive(Debug, Clone, Copy, Default)]
pub struct PrestressStart<'a> {
    /// A symbolic analysis of the assembler's pattern to reuse instead of computing one (for
    /// example the one the eigen solve of the same model uses; at the paper's mesh the METIS
    /// ordering and symbolic factorization take about 5 s).
    pub symbolic: Option<&'a PencilSymbolic>,
    /// A start displacement on the equations instead of u₀ = K⁻¹ f, saving the factorization
    /// of K: in a speed sweep, the converged state of the previous speed Ω_p scaled by
    /// (Ω/Ω_p)² (the centrifugal load grows as Ω²). Must be finite, one value per equation.
    pub displacement: Option<&'a [f64]>,
    /// A factor to use as the frozen operator F of the modified Newton iteration instead of
    /// factoring A(u₀): in a speed sweep, the eigen solve's LDLᵀ of the previous speed's
    /// K_Ω = K + K_σ(u_p) − Ω_p² M_Ω at σ = 0, which is A(u_p) at Ω_p, near A(u₀) at Ω. Any
    /// symmetric positive definite F gives the same fixed point (every update corrects with
    /// the true residual); how close it is decides the contraction, and the iteration
    /// refactors at the current iterate as soon as the contraction is poor
    /// ([`PrestressOptions::refactor_ratio`]). With `displacement` `None`, u₀ = F⁻¹ f. Must
    /// be a factor of the assembler's pattern with no negative pivot.
    pub factor: Option<&'a ShiftedFactor<'a>>,
}

impl Default for PrestressOptions {
    fn default() -> Self {
        Self {
            tolerance: PRESTRESS_TOLERANCE,
            max_iterations: 50,
            refactor_ratio: 0.5,
            max_factorizations: 6,
            factor: FactorOptions {
                ordering: Ordering::Metis,
                ..Default::default()
            },
            acceleration_depth: 0,
        }
    }
}

impl PrestressOptions {
    /// Checks the ranges documented on each field.
    pub fn validate(&self) -> Result<(), FeError> {
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(FeError::InvalidParameter {
                field: "PrestressOptions::tolerance",
                value: self.tolerance,
                expected: "a finite relative change > 0",
            });
        }
        if self.max_iterations == 0 {
            return Err(FeError::InvalidParameter {
                field: "PrestressOptions::max_iterations",
                value: 0.0,
                expected: "at least 1 iteration",
            });
        }
        if !(self.refactor_ratio.is_finite() && self.refactor_ratio > 0.0) {
            return Err(FeError::InvalidParameter {
                field: "PrestressOptions::refactor_ratio",
                value: self.refactor_ratio,
                expected: "a finite ratio of successive update norms > 0",
            });
        }
        if self.max_factorizations < 2 {
            return Err(FeError::InvalidParameter {
                field: "PrestressOptions::max_factorizations",
                value: self.max_factorizations as f64,
                expected: "at least 2 (K and the stiffened matrix)",
            });
        }
        if self.acceleration_depth > MAX_ACCELERATION_DEPTH {
            return Err(FeError::InvalidParameter {
                field: "PrestressOptions::acceleration_depth",
                value: self.acceleration_depth as f64,
                expected: "0 (off) to 8 earlier updates",
            });
        }
        Ok(())
    }
}
