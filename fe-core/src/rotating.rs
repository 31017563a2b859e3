//! Rotating-structure matrices and the centrifugal prestress, as in the
//! perturbation frequency steps of Abaqus and CalculiX.
//!
//! For a spin axis through p with unit direction n and speed Ω, with the projector
//! P = I − n nᵀ onto the plane of rotation:
//! * centrifugal body load f = Ω² ∫ ρ Nᵀ P (x − p) dV, evaluated exactly for the isoparametric
//!   geometry as f_a = Ω² Σ_b m_ab P (x_b − p) with the consistent scalar mass m_ab;
//! * spin-softening matrix M_Ω = ∫ ρ Nᵀ P N dV = m ⊗ P, so that the static problem is
//!   (K − Ω² M_Ω) u₀ = f;
//! * stresses σ₀ at the integration points (C3D8R: its one point; C3D8, C3D8I: the 8 Gauss
//!   points, C3D8I including its condensed incompatible modes);
//! * stress (geometric) stiffness K_σ = ∫ Gᵀ S(σ₀) G dV, S = σ₀ ⊗ I₃, i.e.
//!   K_σ,ab = (∫ ∇N_aᵀ σ₀ ∇N_b dV) I₃, symmetric;
//! * Coriolis matrix G = 2Ω ∫ ρ Nᵀ [n×] N dV = 2Ω m ⊗ [n×], skew-symmetric (for
//!   M ü + G u̇ + K_Ω u = 0; not part of the real-mode problem);
//! * the real-mode stiffness K_Ω = K + K_σ − Ω² M_Ω.

use faer::Side;
use faer::linalg::solvers::Solve;
use std::sync::Arc;

use faer::sparse::SparseColMat;
use fe_eigen::{PencilSymbolic, ShiftedFactor};
use nalgebra::{Matrix3, SVector, Vector3};

use crate::assembly::{Assembler, mat_vec};
use crate::element::mass::consistent_scalar_mass;
use crate::error::FeError;
use crate::hex8::{ElementMatrix, ScalarElementMatrix, expand_scalar};
use crate::stress_stiffness::element_displacements;
pub use crate::stress_stiffness::{
    assemble_stress_stiffness, element_stress_stiffness, element_stresses,
};

/// A spin axis: a point p on it and its unit direction n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpinAxis {
    /// A point on the axis, m.
    pub point: [f64; 3],
    /// Unit direction (normalized on construction).
    pub direction: [f64; 3],
}

impl Default for SpinAxis {
    /// The rotor axis of docs/design.md §3: +Z through the origin.
    fn default() -> Self {
        Self {
            point: [0.0; 3],
            direction: [0.0, 0.0, 1.0],
        }
    }
}

impl SpinAxis {
    /// An axis through `point` along `direction` (normalized; zero or non-finite is an error).
    pub fn new(point: [f64; 3], direction: [f64; 3]) -> Result<Self, FeError> {
        let d = Vector3::from(direction);
        let norm = d.norm();
        if !(norm.is_finite() && norm > 0.0) || point.iter().any(|c| !c.is_finite()) {
            return Err(FeError::InvalidParameter {
                field: "spin_axis.direction",
                value: norm,
                expected: "a finite non-zero direction and a finite point",
            });
        }
        Ok(Self {
            point,
            direction: (d / norm).into(),
        })
    }

    /// The projector P = I − n nᵀ onto the plane of rotation.
    pub fn projector(&self) -> Matrix3<f64> {
        let n = Vector3::from(self.direction);
        Matrix3::identity() - n * n.transpose()
    }

    /// The cross-product matrix [n×] (so [n×] v = n × v).
    pub fn cross_matrix(&self) -> Matrix3<f64> {
        let [a, b, c] = self.direction;
        Matrix3::new(0.0, -c, b, c, 0.0, -a, -b, a, 0.0)
    }
}

fn check_omega(omega: f64) -> Result<(), FeError> {
    if omega.is_finite() && omega >= 0.0 {
        Ok(())
    } else {
        Err(FeError::InvalidParameter {
            field: "omega",
            value: omega,
            expected: "a finite spin speed >= 0 rad/s",
        })
    }
}

fn scalar_mass_of(asm: &Assembler<'_>, e: usize) -> Result<ScalarElementMatrix, FeError> {
    consistent_scalar_mass(e, &asm.element_coords(e), asm.element_material(e).density)
}

/// The centrifugal body load f = Ω² ∫ ρ Nᵀ P (x − p) dV on the free equations, N: Ω² times
/// the load per unit Ω² of [`unit_centrifugal_load`] (so a sweep that scales one unit load
/// gets the same bits as this function).
pub fn centrifugal_load(
    asm: &Assembler<'_>,
    axis: &SpinAxis,
    omega: f64,
) -> Result<Vec<f64>, FeError> {
    check_omega(omega)?;
    let mut f = unit_centrifugal_load(asm, axis)?;
    scale_by_omega_squared(&mut f, omega);
    Ok(f)
}

fn scale_by_omega_squared(f: &mut [f64], omega: f64) {
    let s = omega * omega;
    for v in f {
        *v *= s;
    }
}

/// The centrifugal load per unit Ω², ∫ ρ Nᵀ P (x − p) dV = Σ_b m_ab P (x_b − p) (kg·m), on
/// the free equations.
pub fn unit_centrifugal_load(asm: &Assembler<'_>, axis: &SpinAxis) -> Result<Vec<f64>, FeError> {
    let p = axis.projector();
    let origin = Vector3::from(axis.point);
    asm.assemble_vector(|e| {
        let m = scalar_mass_of(asm, e)?;
        let coords = asm.element_coords(e);
        let r: [Vector3<f64>; 8] = std::array::from_fn(|b| p * (Vector3::from(coords[b]) - origin));
        let mut f = SVector::<f64, 24>::zeros();
        for a in 0..8 {
            let mut fa = Vector3::zeros();
            for b in 0..8 {
                fa += r[b] * m[(a, b)];
            }
            for i in 0..3 {
                f[3 * a + i] = fa[i];
            }
        }
        Ok(f)
    })
}

/// The parts of the centrifugal problem that depend on the speed only through the factor Ω²:
/// the load per unit Ω² and the spin-softening matrix M_Ω, about one spin axis. A speed sweep
/// assembles them once ([`Self::assemble`]) and hands them to every speed
/// ([`RotatingState::stress_stiffened_on`]); the state of each speed shares M_Ω.
#[derive(Debug, Clone)]
pub struct CentrifugalTerms {
    /// The spin axis.
    pub axis: SpinAxis,
    /// ∫ ρ Nᵀ P (x − p) dV on the free equations (f = Ω² times this), kg·m.
    pub unit_load: Vec<f64>,
    /// M_Ω = ∫ ρ Nᵀ P N dV (without Ω²), on the assembler's pattern.
    pub spin_softening: Arc<SparseColMat<usize, f64>>,
}

impl CentrifugalTerms {
    /// Assembles the unit load ([`unit_centrifugal_load`]) and M_Ω
    /// ([`assemble_spin_softening`]) about `axis`.
    pub fn assemble(asm: &Assembler<'_>, axis: SpinAxis) -> Result<Self, FeError> {
        Ok(Self {
            axis,
            unit_load: unit_centrifugal_load(asm, &axis)?,
            spin_softening: Arc::new(assemble_spin_softening(asm, &axis)?),
        })
    }

    /// The load f = Ω² × [`Self::unit_load`] at speed `omega` (rad/s, finite, ≥ 0).
    pub fn load(&self, omega: f64) -> Result<Vec<f64>, FeError> {
        check_omega(omega)?;
        let mut f = self.unit_load.clone();
        scale_by_omega_squared(&mut f, omega);
        Ok(f)
    }
}

/// The spin-softening matrix M_Ω = ∫ ρ Nᵀ (I − n nᵀ) N dV (without the factor Ω²).
pub fn assemble_spin_softening(
    asm: &Assembler<'_>,
    axis: &SpinAxis,
) -> Result<SparseColMat<usize, f64>, FeError> {
    let p = axis.projector();
    asm.assemble(|e| Ok(expand_scalar(&scalar_mass_of(asm, e)?, &p)))
}

/// The Coriolis matrix G = 2Ω ∫ ρ Nᵀ [n×] N dV (skew-symmetric).
pub fn assemble_coriolis(
    asm: &Assembler<'_>,
    axis: &SpinAxis,
    omega: f64,
) -> Result<SparseColMat<usize, f64>, FeError> {
    check_omega(omega)?;
    let s = axis.cross_matrix() * (2.0 * omega);
    asm.assemble(|e| Ok(expand_scalar(&scalar_mass_of(asm, e)?, &s)))
}

/// Σ c_i A_i for matrices that share one pattern (the assembler's).
pub fn combine(
    terms: &[(f64, &SparseColMat<usize, f64>)],
) -> Result<SparseColMat<usize, f64>, FeError> {
    let Some((_, first)) = terms.first() else {
        return Err(FeError::LengthMismatch {
            field: "terms",
            found: 0,
            expected: 1,
        });
    };
    let (sym0, v0) = first.parts();
    let mut values = vec![0.0; v0.len()];
    for (c, a) in terms {
        check_same_pattern(first, a)?;
        let v = a.val();
        for (x, y) in values.iter_mut().zip(v) {
            *x += c * y;
        }
    }
    Ok(SparseColMat::new(
        sym0.to_owned().map_err(|_| FeError::InvalidMesh {
            field: "sparsity pattern",
            found: "allocation failure".into(),
            expected: "memory".into(),
        })?,
        values,
    ))
}

/// Matrices that are added value by value must share one pattern (the assembler's).
fn check_same_pattern(
    a: &SparseColMat<usize, f64>,
    b: &SparseColMat<usize, f64>,
) -> Result<(), FeError> {
    let (sa, sb) = (a.symbolic(), b.symbolic());
    if sa.col_ptr() != sb.col_ptr() || sa.row_idx() != sb.row_idx() {
        return Err(FeError::InvalidMesh {
            field: "sparsity pattern",
            found: "matrices with different patterns".into(),
            expected: "matrices assembled by the same Assembler".into(),
        });
    }
    Ok(())
}

/// Solves A x = b for a symmetric positive-definite sparse A (faer sparse Cholesky with its
/// fill-reducing ordering); `name` names A in the error if it is not positive definite.
pub fn solve_spd(
    a: &SparseColMat<usize, f64>,
    b: &[f64],
    name: &'static str,
) -> Result<Vec<f64>, FeError> {
    if b.len() != a.nrows() {
        return Err(FeError::LengthMismatch {
            field: "right-hand side",
            found: b.len(),
            expected: a.nrows(),
        });
    }
    let llt = a
        .sp_cholesky(Side::Lower)
        .map_err(|e| FeError::NotPositiveDefinite {
            matrix: name,
            reason: format!("{e:?}"),
        })?;
    Ok(apply_llt(&llt, b))
}

/// x = A⁻¹ b with a computed sparse Cholesky factor of A.
fn apply_llt(llt: &faer::sparse::linalg::solvers::Llt<usize, f64>, b: &[f64]) -> Vec<f64> {
    let mut x = faer::Mat::<f64>::zeros(b.len(), 1);
    for (i, v) in b.iter().enumerate() {
        x[(i, 0)] = *v;
    }
    llt.solve_in_place(x.as_mut());
    (0..b.len()).map(|i| x[(i, 0)]).collect()
}

pub use crate::prestress::{PRESTRESS_TOLERANCE, PrestressOptions, PrestressStart};

/// The centrifugal prestress state and the rotating matrices of one spin speed.
#[derive(Debug, Clone)]
pub struct RotatingState {
    /// Spin speed Ω, rad/s.
    pub omega: f64,
    /// The spin axis.
    pub axis: SpinAxis,
    /// Static displacement u₀ on the equations.
    pub displacement: Vec<f64>,
    /// Static displacement per node `[ux, uy, uz]` (clamped nodes 0), m.
    pub nodal_displacement: Vec<[f64; 3]>,
    /// Prestress σ₀ at the integration points of each element, Pa.
    pub stresses: Vec<Vec<[f64; 6]>>,
    /// The force the clamp exerts on the structure (sum over clamped nodes), N. In
    /// equilibrium it equals −Ω² ∫ ρ P (x + u₀ − p) dV; its negative along the span is the
    /// root axial force, to compare with ∫ m Ω² r dr.
    pub root_reaction: [f64; 3],
    /// Stress stiffness K_σ(σ₀).
    pub stress_stiffness: SparseColMat<usize, f64>,
    /// Spin-softening matrix M_Ω (without Ω²), shared with the [`CentrifugalTerms`] it came
    /// from.
    pub spin_softening: Arc<SparseColMat<usize, f64>>,
    /// Modified Newton updates of the stress-stiffened prestress (0 for the linear prestress
    /// of [`RotatingState::new`] and at Ω = 0).
    pub prestress_iterations: usize,
    /// Numeric factorizations the prestress needed (1 for the linear prestress and at Ω = 0;
    /// K and A(u₀), plus any refactorization, for the stress-stiffened one).
    pub prestress_factorizations: usize,
    /// ‖Δu‖/‖u‖ of the last prestress update (0 for the linear prestress and at Ω = 0).
    pub prestress_relative_change: f64,
}

impl RotatingState {
    /// The centrifugal prestress at speed `omega`: f, M_Ω, the static solve
    /// (K − Ω² M_Ω) u₀ = f (error if not positive definite), σ₀, K_σ and the root reaction.
    /// `stiffness` is K from [`Assembler::assemble_stiffness`].
    pub fn new(
        asm: &Assembler<'_>,
        stiffness: &SparseColMat<usize, f64>,
        axis: SpinAxis,
        omega: f64,
    ) -> Result<Self, FeError> {
        check_omega(omega)?;
        let terms = CentrifugalTerms::assemble(asm, axis)?;
        let f = terms.load(omega)?;
        let m_omega = terms.spin_softening;
        let k_static = combine(&[(1.0, stiffness), (-omega * omega, &m_omega)])?;
        let u = solve_spd(&k_static, &f, "K - Omega^2 M_Omega (static prestress)")?;
        Self::finish(asm, axis, omega, u, m_omega, false)
    }

    /// The centrifugal prestress with stress stiffening in the static step,
    /// (K + K_σ(σ₀) − Ω² M_Ω) u₀ = f with σ₀ the stresses of u₀ (the linearized equivalent
    /// of a geometrically nonlinear static step), with the default [`PrestressOptions`]
    /// (relative change 1e-6, at most 50 updates, METIS-ordered LDLᵀ): see
    /// [`Self::stress_stiffened_with`].
    pub fn stress_stiffened(
        asm: &Assembler<'_>,
        stiffness: &SparseColMat<usize, f64>,
        axis: SpinAxis,
        omega: f64,
    ) -> Result<Self, FeError> {
        Self::stress_stiffened_with(asm, stiffness, axis, omega, &PrestressOptions::default())
    }

    /// The stress-stiffened centrifugal prestress (see [`Self::stress_stiffened`]) by the
    /// modified Newton iteration of [`crate::prestress`]: u = K⁻¹ f, then
    /// u ← u + F⁻¹ (f − (K + K_σ(u) − Ω² M_Ω) u) with F the frozen LDLᵀ of the stiffened
    /// matrix at the start, refactored only when the contraction is poor. Needed when
    /// K − Ω² M_Ω alone is indefinite, i.e. when Ω exceeds the lowest non-rotating in-plane
    /// frequency (a uniform blade at λ = Ω √(m L⁴/EI) > 3.516): without the centrifugal
    /// stiffening the in-plane direction has no static stiffness left.
    ///
    /// `stiffness` is K from [`Assembler::assemble_stiffness`] of the same assembler.
    /// Errors: bad Ω or options ([`FeError::InvalidParameter`]); K or a stiffened matrix
    /// not positive definite ([`FeError::NotPositiveDefinite`]); no convergence within
    /// `options.max_iterations`, or stagnation ([`FeError::NotConverged`]).
    pub fn stress_stiffened_with(
        asm: &Assembler<'_>,
        stiffness: &SparseColMat<usize, f64>,
        axis: SpinAxis,
        omega: f64,
        options: &PrestressOptions,
    ) -> Result<Self, FeError> {
        Self::stress_stiffened_from(
            asm,
            stiffness,
            axis,
            omega,
            options,
            &PrestressStart::default(),
        )
    }

    /// The stress-stiffened prestress of [`Self::stress_stiffened_with`], started from
    /// `start`: a reused symbolic analysis and/or a start displacement (a speed sweep starts
    /// each speed from the previous speed's state scaled by (Ω/Ω_prev)², which saves the
    /// factorization of K and usually some updates). The fixed point is the same as from the
    /// default start.
    pub fn stress_stiffened_from(
        asm: &Assembler<'_>,
        stiffness: &SparseColMat<usize, f64>,
        axis: SpinAxis,
        omega: f64,
        options: &PrestressOptions,
        start: &PrestressStart<'_>,
    ) -> Result<Self, FeError> {
        check_omega(omega)?;
        options.validate()?;
        let terms = CentrifugalTerms::assemble(asm, axis)?;
        Self::stress_stiffened_on(asm, stiffness, &terms, omega, options, start)
    }

    /// [`Self::stress_stiffened_from`] on centrifugal terms assembled beforehand (a speed
    /// sweep assembles the unit load and M_Ω once, [`CentrifugalTerms::assemble`]); the
    /// state shares `terms`' M_Ω. The result is bit for bit the one of
    /// [`Self::stress_stiffened_from`] about `terms.axis`.
    pub fn stress_stiffened_on(
        asm: &Assembler<'_>,
        stiffness: &SparseColMat<usize, f64>,
        terms: &CentrifugalTerms,
        omega: f64,
        options: &PrestressOptions,
        start: &PrestressStart<'_>,
    ) -> Result<Self, FeError> {
        check_omega(omega)?;
        options.validate()?;
        let f = terms.load(omega)?;
        let m_omega = Arc::clone(&terms.spin_softening);
        let solution = crate::prestress::solve_stress_stiffened(
            asm, stiffness, &m_omega, omega, &f, options, start,
        )?;
        Self::from_prestress(asm, terms.axis, omega, solution, m_omega)
    }

    /// [`Self::stress_stiffened_on`] on the symbolic analysis `symbolic` (`start.symbolic` is
    /// not looked at), handing back the iteration's own last frozen factor: the LDLᵀ of
    /// A(u_s) = K + K_σ(u_s) − Ω² M_Ω at the iterate u_s where it was made (`None` when the
    /// iteration used `start.factor` throughout). It is the converged K_Ω up to the stress
    /// stiffness of u − u_s, so an eigen solve can use it as a preconditioner instead of
    /// factorizing K_Ω ([`fe_eigen::solve_preconditioned`]). The state is the same as
    /// [`Self::stress_stiffened_on`]'s.
    pub fn stress_stiffened_keeping_factor<'s>(
        asm: &Assembler<'_>,
        stiffness: &SparseColMat<usize, f64>,
        terms: &CentrifugalTerms,
        omega: f64,
        options: &PrestressOptions,
        start: &PrestressStart<'_>,
        symbolic: &'s PencilSymbolic,
    ) -> Result<(Self, Option<ShiftedFactor<'s>>), FeError> {
        check_omega(omega)?;
        let f = terms.load(omega)?;
        let m_omega = Arc::clone(&terms.spin_softening);
        let (solution, factor) = crate::prestress::solve_stress_stiffened_keeping(
            asm, stiffness, &m_omega, omega, &f, options, start, symbolic,
        )?;
        Ok((
            Self::from_prestress(asm, terms.axis, omega, solution, m_omega)?,
            factor,
        ))
    }

    /// The state of a converged stress-stiffened prestress, with its iteration figures.
    fn from_prestress(
        asm: &Assembler<'_>,
        axis: SpinAxis,
        omega: f64,
        solution: crate::prestress::PrestressSolution,
        m_omega: Arc<SparseColMat<usize, f64>>,
    ) -> Result<Self, FeError> {
        let mut state = Self::finish(asm, axis, omega, solution.displacement, m_omega, true)?;
        state.prestress_iterations = solution.iterations;
        state.prestress_factorizations = solution.factorizations;
        state.prestress_relative_change = solution.relative_change;
        Ok(state)
    }

    fn finish(
        asm: &Assembler<'_>,
        axis: SpinAxis,
        omega: f64,
        u: Vec<f64>,
        m_omega: Arc<SparseColMat<usize, f64>>,
        stress_stiffened: bool,
    ) -> Result<Self, FeError> {
        let nodal = asm.dofs().expand(&u)?;
        let stresses = element_stresses(asm, &nodal)?;
        let k_sigma = assemble_stress_stiffness(asm, &stresses)?;
        let root_reaction = root_reaction(
            asm,
            &axis,
            omega,
            &nodal,
            stress_stiffened.then_some(&stresses[..]),
        )?;
        Ok(Self {
            omega,
            axis,
            displacement: u,
            nodal_displacement: nodal,
            stresses,
            root_reaction,
            stress_stiffness: k_sigma,
            spin_softening: m_omega,
            prestress_iterations: 0,
            prestress_factorizations: 1,
            prestress_relative_change: 0.0,
        })
    }

    /// The real-mode stiffness K_Ω = K + K_σ − Ω² M_Ω.
    pub fn rotating_stiffness(
        &self,
        stiffness: &SparseColMat<usize, f64>,
    ) -> Result<SparseColMat<usize, f64>, FeError> {
        combine(&[
            (1.0, stiffness),
            (1.0, &self.stress_stiffness),
            (-self.omega * self.omega, &self.spin_softening),
        ])
    }

    /// K_Ω = K + K_σ − Ω² M_Ω (as [`Self::rotating_stiffness`], bit for bit) built in the
    /// storage of this state's K_σ, which the state gives up: no new matrix, so K_σ and K_Ω
    /// never coexist (at the paper's mesh each is about 1 GB). The rest of the state is
    /// dropped; read what is needed of it first.
    pub fn into_rotating_stiffness(
        self,
        stiffness: &SparseColMat<usize, f64>,
    ) -> Result<SparseColMat<usize, f64>, FeError> {
        let mut k_omega = self.stress_stiffness;
        for other in [stiffness, &*self.spin_softening] {
            check_same_pattern(&k_omega, other)?;
        }
        let c = -self.omega * self.omega;
        for ((v, k), m) in k_omega
            .val_mut()
            .iter_mut()
            .zip(stiffness.val())
            .zip(self.spin_softening.val())
        {
            // The order of `combine`: ((0 + K) + K_σ) + (−Ω²) M_Ω.
            *v = (*k + *v) + c * m;
        }
        Ok(k_omega)
    }

    /// The root axial force along the unit span direction `span` (for the blade, +X): the
    /// tension the clamp transmits, −root_reaction · span, N; to compare with ∫ m Ω² r dr.
    pub fn root_axial_force(&self, span: [f64; 3]) -> Result<f64, FeError> {
        let s = Vector3::from(span);
        let n = s.norm();
        if !(n.is_finite() && n > 0.0) {
            return Err(FeError::InvalidParameter {
                field: "span",
                value: n,
                expected: "a finite non-zero direction",
            });
        }
        Ok(-Vector3::from(self.root_reaction).dot(&s) / n)
    }

    /// Mean static displacement of a set of nodes (for example the tip face), m.
    pub fn mean_displacement(&self, nodes: &[usize]) -> Result<[f64; 3], FeError> {
        if nodes.is_empty() {
            return Err(FeError::LengthMismatch {
                field: "nodes",
                found: 0,
                expected: 1,
            });
        }
        let mut s = [0.0; 3];
        for &n in nodes {
            let u = self
                .nodal_displacement
                .get(n)
                .ok_or(FeError::LengthMismatch {
                    field: "node index",
                    found: n,
                    expected: self.nodal_displacement.len(),
                })?;
            for c in 0..3 {
                s[c] += u[c] / nodes.len() as f64;
            }
        }
        Ok(s)
    }
}

/// The reaction of the clamp: Σ over clamped DOFs of (K_e [+ K_σ,e] − Ω² M_Ω,e) u_e − f_e,
/// the force the clamp exerts on the structure (K_σ when the static step included it).
fn root_reaction(
    asm: &Assembler<'_>,
    axis: &SpinAxis,
    omega: f64,
    u: &[[f64; 3]],
    stresses: Option<&[Vec<[f64; 6]>]>,
) -> Result<[f64; 3], FeError> {
    let p = axis.projector();
    let origin = Vector3::from(axis.point);
    let mut total = [0.0; 3];
    let mesh = asm.mesh();
    for e in 0..mesh.n_elements() {
        let el = &mesh.elements[e];
        if !el.iter().any(|&n| asm.dofs().is_clamped(n)) {
            continue;
        }
        let ke: ElementMatrix = asm.element_stiffness(e)?;
        let m = scalar_mass_of(asm, e)?;
        let mut k_eff = ke - expand_scalar(&m, &p) * (omega * omega);
        if let Some(st) = stresses {
            k_eff += element_stress_stiffness(asm, e, &st[e])?;
        }
        let ue = element_displacements(asm, e, u);
        let internal = k_eff * ue;
        let coords = asm.element_coords(e);
        for (a, &node) in el.iter().enumerate() {
            if !asm.dofs().is_clamped(node) {
                continue;
            }
            let mut fa = Vector3::zeros();
            for b in 0..8 {
                fa += p * (Vector3::from(coords[b]) - origin) * m[(a, b)];
            }
            for c in 0..3 {
                // internal force needed = load + reaction  ⇒  reaction = internal − load
                total[c] += internal[3 * a + c] - omega * omega * fa[c];
            }
        }
    }
    Ok(total)
}

/// uᵀ A v for matrices over the equations (helper for energy checks).
pub fn bilinear(a: &SparseColMat<usize, f64>, u: &[f64], v: &[f64]) -> Result<f64, FeError> {
    let av = mat_vec(a, v)?;
    if u.len() != av.len() {
        return Err(FeError::LengthMismatch {
            field: "u",
            found: u.len(),
            expected: av.len(),
        });
    }
    Ok(u.iter().zip(&av).map(|(x, y)| x * y).sum())
}
