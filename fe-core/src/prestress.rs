//! The stress-stiffened centrifugal prestress: the solution u of
//!
//!   A(u) u = f,   A(u) = K + K_σ(σ(u)) − Ω² M_Ω,
//!
//! (the linearized equivalent of the geometrically nonlinear static step of Abaqus and
//! CalculiX, σ(u) = D B̂ u the stresses of u) by modified Newton iteration with a frozen factor:
//!
//! * start u₀ = K⁻¹ f;
//! * F = P L D Lᵀ Pᵀ, the LDLᵀ factor of A(u₀) (fe-eigen, METIS nested dissection; the
//!   symbolic analysis is done once and reused for every matrix, all of which share the
//!   assembler's pattern);
//! * u_{k+1} = u_k + F⁻¹ (f − A(u_k) u_k), where A(u_k) u_k is evaluated without assembling
//!   anything: K u and M_Ω u are sparse products and K_σ(u) u is an element loop;
//! * F is refactored at the current iterate only when the contraction is poor,
//!   ‖Δu_{k+1}‖ > [`PrestressOptions::refactor_ratio`] · ‖Δu_k‖ (at most
//!   [`PrestressOptions::max_factorizations`] factorizations in all);
//! * stop when max(1, q/(1 − q)) ‖Δu‖ ≤ [`PrestressOptions::tolerance`] · ‖u‖, q < 1 the
//!   ratio of the last two update norms (a linear contraction with ratio q leaves an error of
//!   at most q/(1 − q) ‖Δu‖, so a slowly contracting iteration — a stale frozen factor — stops
//!   no less converged than a fast one; with q ≤ 1/2 this is ‖Δu‖ ≤ tolerance · ‖u‖);
//!   error ([`FeError::NotConverged`](crate::FeError::NotConverged)) after
//!   [`PrestressOptions::max_iterations`] updates, or as
//!   soon as, after a refactorization, the second update on the new factor is not smaller
//!   than the first (the residual's round-off floor is above the tolerance — about 1e-9
//!   relative change on the medium Bo 105 mesh — or the iteration diverges). Ratios are only
//!   taken between updates on one factor: the last update on a stale factor understates the
//!   error by up to 1/(1 − q), so the first update on the fresh one may be larger without any
//!   divergence (on the medium Bo 105 mesh, a 7.6 rad/s prestress frozen on the 53.4 rad/s
//!   factor was stopped that way).
//!
//! A caller may give the start u₀ and the frozen factor F instead
//! ([`PrestressStart::displacement`], [`PrestressStart::factor`]: in a speed sweep the
//! previous speed's extrapolated state and the eigen solve's LDLᵀ of its K_Ω), and may mix the
//! updates by Anderson acceleration ([`PrestressOptions::acceleration_depth`]), which restores
//! a fast contraction when F is a stale operator; neither changes the fixed point.
//!
//! Its fixed points are those of the Picard iteration u_{k+1} = A(u_k)⁻¹ f (both are
//! A(u) u = f), but each step costs a residual and a triangular solve instead of a
//! factorization; and because every step corrects with the true residual, the result is
//! refined to the accuracy of the residual rather than of the factorization.
//!
//! ```
//! use fe_core::prestress::PrestressOptions;
//! use fe_core::{Assembler, DofMap, ElementKind, Isotropic, Material, RotatingState, SpinAxis};
//! use fe_mesh::Mesh;
//!
//! // A 1 m aluminium cantilever (2 cm square) spinning about +Z at λ = Ω √(m L⁴/EI) = 12,
//! // above its first in-plane frequency (3.516): K − Ω² M_Ω alone is indefinite.
//! let mesh = Mesh::block([0.0, -0.01, -0.01], [1.0, 0.02, 0.02], [20, 1, 1], "al");
//! let al = Material::Isotropic(Isotropic::new(70e9, 0.3, 2700.0)?);
//! let asm = Assembler::new(&mesh, &[al], ElementKind::C3D8I, DofMap::from_mesh(&mesh, &["x_min"])?)?;
//! let k = asm.assemble_stiffness()?;
//! let omega = 12.0 / (2700.0 * 1.0 / (70e9 * 0.02f64.powi(2) / 12.0)).sqrt();
//! let options = PrestressOptions { tolerance: 1e-9, ..Default::default() };
//! let state = RotatingState::stress_stiffened_with(&asm, &k, SpinAxis::default(), omega, &options)?;
//! assert!(state.prestress_relative_change <= 1e-9);
//! assert_eq!(state.prestress_factorizations, 2); // K, then the frozen A(u₀)
//! // The clamp holds about Ω² ∫ ρ x dV = Ω² ρ A L²/2 (the stretch adds ≈ 0.1%).
//! let expected = -omega * omega * 2700.0 * 4e-4 * 0.5;
//! assert!((state.root_reaction[0] / expected - 1.0).abs() < 5e-3);
//! # Ok::<(), fe_core::FeError>(())
//! ```
//!
//! The options are in `options` ([`PrestressOptions`], [`PrestressStart`]), the modified
//! Newton iteration in `iteration`, the Anderson mixing of its updates in `anderson`.

mod anderson;
mod iteration;
mod options;

pub(crate) use iteration::{
    PrestressSolution, solve_stress_stiffened, solve_stress_stiffened_keeping,
};
pub use options::{PRESTRESS_TOLERANCE, PrestressOptions, PrestressStart};
