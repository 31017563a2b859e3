//! The FE blade built once and solved at any rotor speed (the two layers of STYLE.md's faer
//! habit).
//!
//! High level: [`BladeFeModel::build`] meshes the blade, builds the materials, the DOF map,
//! K and M and the symbolic analysis of the pencil once; [`BladeFeModel::modes_at`] and
//! [`BladeFeModel::sweep`] solve at any rotor speed, each returning an [`FeSolution`] that
//! shares the mesh. A sweep solves its rest speeds first and then its rotating speeds from the
//! highest down ([`crate::sweep::solve_order`]; the results come in the caller's order), and
//! reuses from each speed what the next can use:
//!
//! * the prestress start: the last two converged rotating states extrapolated in Ω² (after a
//!   rest speed, u₀ = K⁻¹ f by its kept factor of K);
//! * the eigen solve's factor: at σ = 0 it is the LDLᵀ of the speed's K_Ω = K + K_σ(u) −
//!   Ω² M_Ω, the next prestress's frozen operator (with Anderson mixing of depth
//!   [`SWEEP_ANDERSON_DEPTH`]; the iteration refactors when it contracts poorly), which saves
//!   a factorization per speed; kept only when the estimate with it fits the memory limit
//!   ([`MemoryEstimate::with_sweep_reuse`]);
//! * the eigenvectors: the next Lanczos starts from combinations of them
//!   ([`fe_eigen::LanczosStart`]), which saves block solves and restarts;
//! * the Sturm count: its shift predicted from the last two bands and factorized beside the
//!   eigen solve, the certificate only when it counts exactly the eigenvalues found;
//!
//! ([`crate::sweep`] holds what is carried and the constants)
//! and the symbolic analysis serves the prestress and the eigen solve alike.
//!
//! A single rotating solve ([`BladeFeModel::modes_at`], [`BladeFeModel::into_modes_at`], a
//! sweep of one speed) factorizes once before the Sturm count: the prestress's last frozen
//! factor, the LDLᵀ of A(u_s) = K + K_σ(u_s) − Ω² M_Ω at its start state u_s, preconditions
//! a block Davidson on the pencil (K_Ω, M) ([`fe_eigen::solve_preconditioned`]) instead of
//! a shift-invert Lanczos on a new LDLᵀ of K_Ω. Every Davidson step corrects with the true
//! residual of K_Ω, so the modes are K_Ω's to the same tolerance, with the same Sturm
//! certificate ([`SolverReport::method`] says `davidson`); should the count find a missed
//! eigenvalue, the Lanczos takes over from the Davidson's modes. A sweep keeps the Lanczos:
//! its eigen factor of K_Ω is the next speed's frozen prestress operator. Every speed is
//! still certified on its own (true residuals, Sturm count) and its frequencies equal a
//! single-speed solve's ([`BladeFeModel::modes_at`]) to 1e-7 relative (tests/model.rs).
//!
//! Low level: the pieces for users who solve their own way: [`BladeFeModel::stiffness`],
//! [`BladeFeModel::mass`], [`BladeFeModel::prestress`] (the centrifugal prestress state at Ω),
//! [`BladeFeModel::rotating_stiffness`] (K + K_σ − Ω² M_Ω), [`BladeFeModel::coriolis`] (G),
//! [`BladeFeModel::pencil_at`], and [`crate::sparse`] to hand any of them out as
//! `nalgebra_sparse::CscMatrix` or `sprs::CsMat`.

use std::sync::Arc;
use std::time::Instant;

use faer::Mat;
use faer::sparse::{SparseColMat, SymbolicSparseColMatRef};
use fe_core::assembly::Assembler;
use fe_core::dofs::DofMap;
use fe_core::element::MassKind;
use fe_core::rotating::{
    CentrifugalTerms, PrestressOptions, PrestressStart, RotatingState, SpinAxis,
};
use fe_eigen::{
    EigenSolution, FactorOptions, LanczosOptions, LanczosStart, Ordering, PencilSymbolic,
    SharedMass, ShiftedFactor, SymmetricPencil,
};
use fe_mesh::{BladeMesh, BladeMeshSpec};

use crate::beam_reading::{SpanStations, read_modes};
use crate::blade::BladeDescription;
use crate::error::{BladeFeError, Result};
use crate::materials::materials;
use crate::memory::{MemoryEstimate, SolveKind};
use crate::progress::Progress;
use crate::solution::{
    BackendReport, FeSolution, MemoryReport, PrestressReport, SolverReport, Timings,
};
use crate::spec::{EigenSolverChoice, FeSpec};
pub use crate::sweep::{
    SWEEP_ANDERSON_DEPTH, SWEEP_FROZEN_MAX_RATIO, SWEEP_PRESTRESS_TOLERANCE, SWEEP_REFACTOR_RATIO,
};
use crate::sweep::{SpeedBand, SpeedState, SweepMemo, solve_order};
use crate::twin::{TwinStart, twin_start};

/// The FE model of one blade: mesh, materials, DOFs, K, M and the symbolic analysis, built
/// once.
#[derive(Debug)]
pub struct BladeFeModel {
    blade: BladeDescription,
    spec: FeSpec,
    mesh_spec: BladeMeshSpec,
    mesh: Arc<BladeMesh>,
    assembler: Assembler<'static>,
    stiffness: SparseColMat<usize, f64>,
    mass: SparseColMat<usize, f64>,
    stations: SpanStations,
    symbolic: Arc<PencilSymbolic>,
    mesh_seconds: f64,
    assembly_seconds: f64,
    analysis_seconds: f64,
    // The part of the assembly and the analysis that ran at the same time.
    build_overlap_seconds: f64,
    baseline_resident_bytes: Option<u64>,
}

impl BladeFeModel {
    /// Meshes `blade` as `spec` says, assembles K and the consistent M with the root clamped,
    /// and computes the symbolic analysis (METIS ordering, elimination tree) of K − σM that
    /// every later solve reuses.
    ///
    /// Before meshing, the mesh, K and M estimated from the divisions
    /// ([`MemoryEstimate::from_divisions`]) must fit the memory limit
    /// ([`FeSpec::memory_limit_bytes`]), else [`BladeFeError::TooBig`]. The build resets the
    /// process's peak resident size (Linux VmHWM) and records the resident size, so that the
    /// solutions report the peak of this model's work ([`crate::solution::MemoryReport`]).
    pub fn build(blade: &BladeDescription, spec: &FeSpec) -> Result<Self> {
        Self::build_with(blade, spec, &())
    }

    /// [`Self::build`] with progress messages.
    pub fn build_with(
        blade: &BladeDescription,
        spec: &FeSpec,
        progress: &dyn Progress,
    ) -> Result<Self> {
        crate::memory::reset_peak_memory();
        let baseline_resident_bytes = crate::memory::resident_bytes();
        let mut model = Self::build_unmeasured(blade, spec, progress)?;
        model.baseline_resident_bytes = baseline_resident_bytes;
        Ok(model)
    }

    /// [`Self::build_with`] without resetting the peak resident size or recording a baseline
    /// (for a model built inside another's solve: the span-coarsened twin).
    pub(crate) fn build_unmeasured(
        blade: &BladeDescription,
        spec: &FeSpec,
        progress: &dyn Progress,
    ) -> Result<Self> {
        blade.validate()?;
        spec.validate()?;
        let mesh_spec = blade.mesh_spec(spec.mesh)?;
        MemoryEstimate::from_divisions(&mesh_spec.divisions).check(
            spec.memory_limit_bytes(),
            &format!("the FE mesh {} (mesh, K and M alone)", spec.mesh),
        )?;
        progress.stage("meshing the blade");
        let t = Instant::now();
        let mesh = Arc::new(fe_mesh::mesh_blade(&mesh_spec)?);
        let mesh_seconds = t.elapsed().as_secs_f64();
        progress.stage(&format!(
            "assembling K and M ({} elements), ordering and symbolic analysis beside",
            mesh.mesh.n_elements()
        ));
        let t = Instant::now();
        let mats = materials(&blade.section, &mesh.mesh.material_names)?;
        let dofs = DofMap::from_mesh(&mesh.mesh, &["root"])?;
        let shared: Arc<dyn AsRef<fe_mesh::Mesh> + Send + Sync> = mesh.clone();
        let assembler = Assembler::shared(shared, &mats, spec.element_kind(), dofs)?;
        let setup_seconds = t.elapsed().as_secs_f64();
        let (matrices, assembly_seconds, analysis, build_overlap_seconds) =
            assemble_beside_analysis(&assembler, &factor_options(spec));
        let (stiffness, mass) = matrices?;
        let (symbolic, analysis_seconds) = analysis?;
        let assembly_seconds = setup_seconds + assembly_seconds;
        let stations = SpanStations::from_mesh(&mesh.mesh, blade.root_offset_m);
        Ok(Self {
            blade: blade.clone(),
            spec: *spec,
            mesh_spec,
            mesh,
            assembler,
            stiffness,
            mass,
            stations,
            symbolic: Arc::new(symbolic),
            mesh_seconds,
            assembly_seconds,
            analysis_seconds,
            build_overlap_seconds,
            baseline_resident_bytes: None,
        })
    }

    /// The resident size of the process when this model's build began, bytes (`None` where
    /// /proc is unavailable).
    pub fn baseline_resident_bytes(&self) -> Option<u64> {
        self.baseline_resident_bytes
    }

    /// The memory estimate of solving `n_modes` modes at the speeds `omegas` on this model
    /// ([`MemoryEstimate::from_model`]; `kind` says whether the model is consumed).
    pub fn memory_estimate(
        &self,
        omegas: &[f64],
        n_modes: usize,
        kind: SolveKind,
    ) -> MemoryEstimate {
        let estimate = MemoryEstimate::from_model(
            &self.mesh_spec.divisions,
            &self.symbolic,
            n_modes,
            self.spec.block_size,
            omegas.iter().any(|&w| w > 0.0),
            kind,
        );
        match omegas {
            // one rotating speed: the eigen solve is preconditioned by the prestress's factor
            [w] if *w > 0.0 && self.spec.eigen_solver == EigenSolverChoice::Auto => {
                estimate.with_preconditioned_eigen(n_modes, self.spec.block_size)
            }
            _ => estimate,
        }
    }

    /// Checks the memory estimate of a solve against the specification's limit before any
    /// numeric factorization; the report the solutions carry.
    fn check_memory(
        &self,
        omegas: &[f64],
        n_modes: usize,
        kind: SolveKind,
    ) -> Result<MemoryReport> {
        self.check_modes(n_modes)?;
        let estimate = self.memory_estimate(omegas, n_modes, kind);
        let limit = self.spec.memory_limit_bytes();
        estimate.check(
            limit,
            &format!("solving {n_modes} modes on the FE mesh {}", self.spec.mesh),
        )?;
        Ok(MemoryReport {
            memory_estimate_bytes: Some(estimate.total_bytes),
            measured_peak_bytes: None,
            baseline_resident_bytes: self.baseline_resident_bytes,
            limit_bytes: limit,
            estimate: Some(estimate),
        })
    }

    /// The blade modelled.
    pub fn blade(&self) -> &BladeDescription {
        &self.blade
    }

    /// The specification it was built with.
    pub fn spec(&self) -> &FeSpec {
        &self.spec
    }

    /// The mesh specification (profile, divisions).
    pub fn mesh_spec(&self) -> &BladeMeshSpec {
        &self.mesh_spec
    }

    /// The mesh, shared with every solution.
    pub fn mesh(&self) -> &Arc<BladeMesh> {
        &self.mesh
    }

    /// The assembler (materials, element, DOF map, pattern), for further matrices.
    pub fn assembler(&self) -> &Assembler<'static> {
        &self.assembler
    }

    /// The DOF map (root clamped).
    pub fn dofs(&self) -> &DofMap {
        self.assembler.dofs()
    }

    /// Free DOFs.
    pub fn n_dofs(&self) -> usize {
        self.assembler.dofs().n_equations()
    }

    /// The elastic stiffness K (full symmetric pattern, on the free DOFs).
    pub fn stiffness(&self) -> &SparseColMat<usize, f64> {
        &self.stiffness
    }

    /// The consistent mass M (K's pattern).
    pub fn mass(&self) -> &SparseColMat<usize, f64> {
        &self.mass
    }

    /// The symbolic analysis shared by the prestress and every eigen solve.
    pub fn symbolic(&self) -> &PencilSymbolic {
        &self.symbolic
    }

    /// The span stations of the beam reading.
    pub fn stations(&self) -> &SpanStations {
        &self.stations
    }

    /// The centrifugal prestress at Ω (rad/s, > 0) about the rotor axis (+Z through the
    /// origin, DESIGN.md §3): stress-stiffened static state, K_σ, M_Ω and the root reaction
    /// (fe-core's [`RotatingState::stress_stiffened_from`] with this model's symbolic analysis).
    ///
    /// On a large model the iteration starts from the prestress of its span-coarsened twin
    /// ([`crate::twin`]), which saves the factorization of K; the state is the same to the
    /// iteration's tolerance.
    pub fn prestress(&self, omega: f64) -> Result<RotatingState> {
        Ok(self
            .prestress_from(omega, &SweepMemo::default(), &(), None)?
            .0)
    }

    /// The prestress at Ω started from `memo` (a sweep's earlier speeds) or, cold, from the
    /// twin when the model has one; with the twin's span divisions and seconds when it did,
    /// and, with `keep_factor`, the iteration's own last frozen factor (the eigen solve's
    /// preconditioner).
    fn prestress_from<'s>(
        &self,
        omega: f64,
        memo: &SweepMemo<'_>,
        progress: &dyn Progress,
        keep_factor: Option<&'s PencilSymbolic>,
    ) -> Result<(RotatingState, Option<TwinStart>, Option<ShiftedFactor<'s>>)> {
        check_omega(omega)?;
        let assembled;
        let terms = match &memo.centrifugal {
            Some(terms) => terms,
            None => {
                assembled = CentrifugalTerms::assemble(&self.assembler, SpinAxis::default())?;
                &assembled
            }
        };
        let mut start_u = memo.start_displacement(omega);
        if start_u.is_none()
            && let Some(k) = memo.rest_factor()
        {
            // u₀ = K⁻¹ f, the cold start, without factorizing K again
            start_u = Some(k.solve(&terms.load(omega)?)?);
        }
        let mut twin = None;
        if start_u.is_none() && memo.frozen_factor(omega).is_none() {
            // Cold: the twin's state instead of K⁻¹ f (a twin that fails, say indefinite at
            // this Ω, reports what the model itself would hit).
            if let Some((u, record)) = twin_start(self, omega, progress)? {
                start_u = Some(u);
                twin = Some(record);
            }
        }
        let defaults = PrestressOptions::default();
        let start = PrestressStart {
            symbolic: Some(&*self.symbolic),
            displacement: start_u.as_deref(),
            factor: memo.frozen_factor(omega),
        };
        let options = PrestressOptions {
            factor: factor_options(&self.spec),
            acceleration_depth: if memo.sweep {
                SWEEP_ANDERSON_DEPTH
            } else {
                defaults.acceleration_depth
            },
            tolerance: if memo.sweep {
                SWEEP_PRESTRESS_TOLERANCE
            } else {
                defaults.tolerance
            },
            refactor_ratio: if memo.sweep {
                SWEEP_REFACTOR_RATIO
            } else {
                defaults.refactor_ratio
            },
            ..defaults
        };
        if let Some(symbolic) = keep_factor {
            let (state, factor) = RotatingState::stress_stiffened_keeping_factor(
                &self.assembler,
                &self.stiffness,
                terms,
                omega,
                &options,
                &start,
                symbolic,
            )?;
            return Ok((state, twin, factor));
        }
        let state = RotatingState::stress_stiffened_on(
            &self.assembler,
            &self.stiffness,
            terms,
            omega,
            &options,
            &start,
        )?;
        Ok((state, twin, None))
    }

    /// The real-mode rotating stiffness K_Ω = K + K_σ − Ω² M_Ω of a prestress state.
    pub fn rotating_stiffness(&self, state: &RotatingState) -> Result<SparseColMat<usize, f64>> {
        Ok(state.rotating_stiffness(&self.stiffness)?)
    }

    /// The skew-symmetric Coriolis matrix G(Ω) = 2Ω ∫ ρ Nᵀ S N dV (it does not enter the
    /// real-mode problem; for complex modes or time integration).
    pub fn coriolis(&self, omega: f64) -> Result<SparseColMat<usize, f64>> {
        check_omega(omega)?;
        Ok(fe_core::rotating::assemble_coriolis(
            &self.assembler,
            &SpinAxis::default(),
            omega,
        )?)
    }

    /// The real-mode pencil at Ω: (K, M) at rest, (K_Ω, M) rotating, with the prestress state.
    pub fn pencil_at(&self, omega: f64) -> Result<(SymmetricPencil, Option<RotatingState>)> {
        check_omega(omega)?;
        if omega == 0.0 {
            let p = SymmetricPencil::from_matrices(self.stiffness.clone(), self.mass.clone())?;
            return Ok((p, None));
        }
        let state = self.prestress(omega)?;
        let k = self.rotating_stiffness(&state)?;
        Ok((
            SymmetricPencil::from_matrices(k, self.mass.clone())?,
            Some(state),
        ))
    }

    /// The lowest `n_modes` modes at rotor speed Ω (rad/s, ≥ 0), read as beam modes, with the
    /// Sturm check.
    pub fn modes_at(&self, omega: f64, n_modes: usize) -> Result<FeSolution> {
        self.modes_at_with(omega, n_modes, &())
    }

    /// [`Self::modes_at`] with progress messages.
    pub fn modes_at_with(
        &self,
        omega: f64,
        n_modes: usize,
        progress: &dyn Progress,
    ) -> Result<FeSolution> {
        let memory = self.check_memory(&[omega], n_modes, SolveKind::Shared)?;
        let mut sol = self.solve_speed(omega, n_modes, &mut SweepMemo::default(), progress)?;
        sol.memory = measured(memory);
        Ok(sol)
    }

    /// [`Self::modes_at`] consuming the model: K and M move into the eigen pencil instead of
    /// being copied (at the paper's mesh each is about 1 GB). The form for one-shot solves.
    pub fn into_modes_at(
        self,
        omega: f64,
        n_modes: usize,
        progress: &dyn Progress,
    ) -> Result<FeSolution> {
        let mut all = self.into_sweep(&[omega], n_modes, progress)?;
        all.pop()
            .ok_or_else(|| BladeFeError::invalid("rotor speeds", "none", "at least one speed"))
    }

    /// The lowest `n_modes` modes at each rotor speed of `omegas` (rad/s, each ≥ 0; the
    /// results in the order given), on this one model, each speed reusing the states, eigen
    /// factor and eigenvectors of the speeds solved before it: the rest speeds first, then
    /// the rotating ones from the highest down (module documentation).
    pub fn sweep(&self, omegas: &[f64], n_modes: usize) -> Result<Vec<FeSolution>> {
        self.sweep_with(omegas, n_modes, &())
    }

    /// [`Self::sweep`] with progress messages.
    pub fn sweep_with(
        &self,
        omegas: &[f64],
        n_modes: usize,
        progress: &dyn Progress,
    ) -> Result<Vec<FeSolution>> {
        check_speeds(omegas)?;
        let (memory, keep) = self.check_sweep_memory(omegas, n_modes, SolveKind::Shared)?;
        // One speed is a single solve, with the single solve's options (as `into_sweep`).
        let mut memo = if omegas.len() == 1 {
            SweepMemo::default()
        } else {
            SweepMemo::sweep(keep)
        };
        let mut slots: Vec<Option<FeSolution>> = omegas.iter().map(|_| None).collect();
        let order = solve_order(omegas);
        self.solve_speeds(omegas, &order, n_modes, &mut memo, progress, &mut slots)?;
        in_callers_order(slots, &memory)
    }

    /// The memory check of a sweep, and whether each speed's eigen factor may be kept for
    /// the next prestress: with more than one speed, when the estimate with the kept factor
    /// ([`MemoryEstimate::with_kept_factor`]) fits the limit too.
    fn check_sweep_memory(
        &self,
        omegas: &[f64],
        n_modes: usize,
        kind: SolveKind,
    ) -> Result<(MemoryReport, bool)> {
        let mut memory = self.check_memory(omegas, n_modes, kind)?;
        if omegas.len() < 2 {
            return Ok((memory, false));
        }
        let Some(base) = memory.estimate.clone() else {
            return Ok((memory, false));
        };
        // The last two states and the Anderson history (2 m + 2 vectors).
        let kept = base.with_sweep_reuse(n_modes, 2 + 2 * SWEEP_ANDERSON_DEPTH + 2);
        if memory.limit_bytes.is_some_and(|l| kept.total_bytes > l) {
            return Ok((memory, false));
        }
        memory.memory_estimate_bytes = Some(kept.total_bytes);
        memory.estimate = Some(kept);
        Ok((memory, true))
    }

    /// The speeds `omegas[i]` for i in `order` on the shared matrices, each carrying what the
    /// next may reuse in `memo` (the rotating states, the eigen factor, the eigenvectors),
    /// into `slots[i]`.
    fn solve_speeds<'m>(
        &'m self,
        omegas: &[f64],
        order: &[usize],
        n_modes: usize,
        memo: &mut SweepMemo<'m>,
        progress: &dyn Progress,
        slots: &mut [Option<FeSolution>],
    ) -> Result<()> {
        for &i in order {
            slots[i] = Some(self.solve_speed(omegas[i], n_modes, memo, progress)?);
        }
        Ok(())
    }

    /// [`Self::sweep_with`] consuming the model: the last speed's pencil takes K and M
    /// without a copy (at rest K itself; rotating, K is freed once K_Ω is formed).
    pub fn into_sweep(
        mut self,
        omegas: &[f64],
        n_modes: usize,
        progress: &dyn Progress,
    ) -> Result<Vec<FeSolution>> {
        check_speeds(omegas)?;
        let order = solve_order(omegas);
        let (&last_index, rest) = order
            .split_last()
            .ok_or_else(|| BladeFeError::invalid("rotor speeds", "none", "at least one speed"))?;
        let last = omegas[last_index];
        let kind = if rest.is_empty() {
            SolveKind::Consuming
        } else {
            SolveKind::Shared
        };
        let (memory, keep) = self.check_sweep_memory(omegas, n_modes, kind)?;
        // One speed (`into_modes_at`) is a single solve, with the single solve's options.
        let mut memo = if rest.is_empty() {
            SweepMemo::default()
        } else {
            SweepMemo::sweep(keep)
        };
        let mut slots: Vec<Option<FeSolution>> = omegas.iter().map(|_| None).collect();
        self.solve_speeds(omegas, rest, n_modes, &mut memo, progress, &mut slots)?;
        self.check_modes(n_modes)?;
        // A single cold rotating solve lets the eigen solve precondition with the
        // prestress's factor instead of factorizing K_Ω.
        let symbolic = Arc::clone(&self.symbolic);
        let preconditioned = rest.is_empty() && self.spec.eigen_solver == EigenSolverChoice::Auto;
        let rotating = self.rotating_part(
            last,
            &mut memo,
            progress,
            preconditioned.then_some(&*symbolic),
        )?;
        let start_vectors = memo.vectors.take();
        drop(memo);
        let m = std::mem::replace(&mut self.mass, empty_matrix()?);
        let k_elastic = std::mem::replace(&mut self.stiffness, empty_matrix()?);
        let k = match rotating.stiffness {
            Some(k_rot) => {
                drop(k_elastic);
                k_rot
            }
            None => k_elastic,
        };
        let mut memo = SweepMemo::default();
        slots[last_index] = Some(self.eigen_part(
            last,
            n_modes,
            EigenInput {
                k,
                preconditioner: rotating.preconditioner,
                m: PencilMass::Owned(m),
                prestress: rotating.report,
                timings: rotating.timings,
                start: start_vectors.as_ref(),
            },
            &mut memo,
            progress,
        )?);
        in_callers_order(slots, &memory)
    }

    pub(crate) fn check_modes(&self, n_modes: usize) -> Result<()> {
        let n_dofs = self.n_dofs();
        if n_modes == 0 || n_modes >= n_dofs {
            return Err(BladeFeError::invalid(
                "number of modes",
                n_modes,
                format!(
                    "1 to {} (fewer than the model's {n_dofs} DOFs)",
                    n_dofs.saturating_sub(1)
                ),
            ));
        }
        Ok(())
    }

    /// One speed on a shared model: prestress (warm-started from `memo`), copies of the
    /// matrices into the pencil, the eigen solve (started from `memo`'s eigenvectors) and
    /// the beam reading; `memo` then holds what the next speed may reuse.
    fn solve_speed<'m>(
        &'m self,
        omega: f64,
        n_modes: usize,
        memo: &mut SweepMemo<'m>,
        progress: &dyn Progress,
    ) -> Result<FeSolution> {
        self.check_modes(n_modes)?;
        let preconditioned = (!memo.sweep && self.spec.eigen_solver == EigenSolverChoice::Auto)
            .then_some(&*self.symbolic);
        let rotating = self.rotating_part(omega, memo, progress, preconditioned)?;
        let k = match rotating.stiffness {
            Some(k) => k,
            None => self.stiffness.clone(),
        };
        let start = memo.vectors.take();
        let m = match &memo.mass {
            Some(shared) => PencilMass::Shared(shared.clone()),
            None => PencilMass::Owned(self.mass.clone()),
        };
        self.eigen_part(
            omega,
            n_modes,
            EigenInput {
                k,
                preconditioner: rotating.preconditioner,
                m,
                prestress: rotating.report,
                timings: rotating.timings,
                start: start.as_ref(),
            },
            memo,
            progress,
        )
    }

    /// The rotating part of one speed: at Ω > 0 the prestress (started from `memo`'s last
    /// states and frozen on its factor, which is released here, before the eigen solve
    /// factorizes) and K_Ω; at rest nothing. With `preconditioned` (the model's symbolic
    /// analysis), the prestress's own last frozen factor is handed on as the eigen solve's
    /// preconditioner instead of being freed.
    pub(crate) fn rotating_part<'s>(
        &self,
        omega: f64,
        memo: &mut SweepMemo<'_>,
        progress: &dyn Progress,
        preconditioned: Option<&'s PencilSymbolic>,
    ) -> Result<RotatingPart<'s>> {
        check_omega(omega)?;
        let mut timings = Timings {
            mesh: self.mesh_seconds,
            assembly: self.assembly_seconds,
            analysis: self.analysis_seconds,
            build_overlap: self.build_overlap_seconds,
            ..Timings::default()
        };
        if omega == 0.0 {
            memo.factor = None;
            return Ok(RotatingPart {
                stiffness: None,
                report: None,
                timings,
                preconditioner: None,
            });
        }
        progress.stage(&format!("centrifugal prestress, Omega = {omega:.2} rad/s"));
        let t = Instant::now();
        let warm_start = memo.states.last().is_some_and(|p| p.omega > 0.0);
        if memo.keep_factor && memo.centrifugal.is_none() {
            memo.centrifugal = Some(CentrifugalTerms::assemble(
                &self.assembler,
                SpinAxis::default(),
            )?);
        }
        let (mut state, twin, preconditioner) =
            self.prestress_from(omega, memo, progress, preconditioned)?;
        memo.factor = None;
        let tip = state.mean_displacement(&self.mesh.mesh.node_sets["tip"])?;
        let force = state.root_axial_force([1.0, 0.0, 0.0])?;
        let report = PrestressReport {
            omega_rad_s: omega,
            tip_displacement_m: tip,
            root_axial_force_n: force,
            root_axial_force_beam_n: self.blade.root_tension_beam_estimate(omega),
            iterations: state.prestress_iterations,
            factorizations: state.prestress_factorizations,
            relative_change: state.prestress_relative_change,
            warm_start,
            twin_span_divisions: twin.map(|t| t.span_divisions),
            twin_seconds: twin.map_or(0.0, |t| t.seconds),
        };
        if memo.sweep {
            memo.push(SpeedState {
                omega,
                displacement: std::mem::take(&mut state.displacement),
            });
        }
        let k_rot = state.into_rotating_stiffness(&self.stiffness)?;
        timings.prestress = t.elapsed().as_secs_f64();
        Ok(RotatingPart {
            stiffness: Some(k_rot),
            report: Some(report),
            timings,
            preconditioner,
        })
    }

    /// The eigen solve of the pencil (k, m) with the shared symbolic analysis (started from
    /// `input.start` when given), and the beam reading of its modes; in a sweep, `memo`
    /// receives the factor (when it keeps factors) and the eigenvectors.
    fn eigen_part<'m>(
        &'m self,
        omega: f64,
        n_modes: usize,
        input: EigenInput<'_, '_>,
        memo: &mut SweepMemo<'m>,
        progress: &dyn Progress,
    ) -> Result<FeSolution> {
        let EigenInput {
            k,
            preconditioner,
            m,
            prestress,
            mut timings,
            start,
        } = input;
        let n_dofs = self.n_dofs();
        progress.stage(&format!(
            "shift-invert Lanczos ({n_dofs} DOFs, {n_modes} modes, Omega = {omega:.2} rad/s)"
        ));
        let t = Instant::now();
        let pencil = match m {
            PencilMass::Owned(m) => SymmetricPencil::from_matrices(k, m)?,
            PencilMass::Shared(m) => SymmetricPencil::with_shared_mass(k, &m)?,
        };
        if memo.keep_factor && memo.mass.is_none() {
            memo.mass = Some(pencil.shared_mass());
        }
        let options = LanczosOptions {
            n_wanted: n_modes,
            block_size: self.spec.block_size,
            factor: factor_options(&self.spec),
            ..Default::default()
        };
        let lanczos_start = LanczosStart {
            vectors: start.map(|x| x.as_ref()),
            keep_factor: memo.keep_factor,
            count_shift: memo.count_shift(omega),
            // Where no shift is predicted (the rest speed, the first rotating one), the
            // Lanczos places its own; the kept factor's budget holds the second factor.
            early_count: memo.keep_factor,
        };
        let (mut sol, factor, method) = match preconditioner {
            Some(f) => {
                let davidson = LanczosOptions {
                    require_sturm: false,
                    ..options.clone()
                };
                match fe_eigen::solve_preconditioned(
                    &pencil,
                    &self.symbolic,
                    f,
                    &davidson,
                    lanczos_start.vectors,
                ) {
                    Ok(sol) if sol.sturm.passed => (sol, None, "davidson"),
                    // The Lanczos recovers missed copies by locking: start it from the
                    // Davidson's modes (it factorizes K_Ω after all).
                    Ok(sol) => {
                        let retry = LanczosStart {
                            vectors: Some(sol.vectors.as_ref()),
                            ..lanczos_start
                        };
                        let (sol, factor) =
                            fe_eigen::solve_pencil_from(&pencil, &self.symbolic, &options, &retry)?;
                        (sol, factor, "lanczos")
                    }
                    // A preconditioner too far from K_Ω to converge: the Lanczos on K_Ω's
                    // own factor.
                    Err(fe_eigen::EigenError::NotConverged { .. }) => {
                        let (sol, factor) = fe_eigen::solve_pencil_from(
                            &pencil,
                            &self.symbolic,
                            &options,
                            &lanczos_start,
                        )?;
                        (sol, factor, "lanczos")
                    }
                    Err(e) => return Err(e.into()),
                }
            }
            None => {
                let (sol, factor) =
                    fe_eigen::solve_pencil_from(&pencil, &self.symbolic, &options, &lanczos_start)?;
                (sol, factor, "lanczos")
            }
        };
        drop(pencil);
        if memo.sweep {
            let top = sol.values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            if let Some(next) = sol.stats.sturm_count.next_estimate {
                memo.push_band(SpeedBand { omega, top, next });
            }
        }
        memo.factor = factor;
        memo.factor_omega = omega;
        let eigen_seconds = t.elapsed().as_secs_f64();
        timings.factorization = sol.stats.factor_seconds + sol.stats.sturm_seconds;
        timings.eigen = (eigen_seconds - timings.factorization).max(0.0);
        let read = read_modes(
            &self.mesh.mesh,
            self.assembler.dofs(),
            &self.stations,
            &self.blade.reference,
            self.blade.section.chord,
            &self.blade.damping,
            omega,
            &sol.values,
            sol.vectors.as_ref(),
        )?;
        let solver = solver_report(&sol, method);
        if memo.sweep {
            memo.vectors = Some(std::mem::replace(&mut sol.vectors, Mat::zeros(0, 0)));
        }
        timings.total = timings.prestress
            + eigen_seconds
            + self.mesh_seconds
            + self.assembly_seconds
            + self.analysis_seconds
            - self.build_overlap_seconds;
        Ok(FeSolution {
            blade: Arc::clone(&self.mesh),
            element_type: self.spec.element.name().to_string(),
            divisions: self.mesh_spec.divisions,
            dofs: n_dofs,
            modal: read.modal,
            shapes: read.shapes,
            motions: read.motions,
            prestress,
            solver,
            timings,
            backend: BackendReport {
                name: "native".into(),
                ranks: 1,
                versions: Default::default(),
                wall_seconds: 0.0,
            },
            memory: MemoryReport::default(),
        })
    }
}

/// What the rotating part of one speed produced.
pub(crate) struct RotatingPart<'m> {
    /// K_Ω (None at rest).
    pub(crate) stiffness: Option<SparseColMat<usize, f64>>,
    /// The prestress's own last frozen factor, when asked for: the eigen solve's
    /// preconditioner.
    pub(crate) preconditioner: Option<ShiftedFactor<'m>>,
    pub(crate) report: Option<PrestressReport>,
    pub(crate) timings: Timings,
}

/// What the eigen solve of one speed takes: the pencil's matrices, the prestress report and
/// timings so far, the start directions.
struct EigenInput<'a, 's> {
    k: SparseColMat<usize, f64>,
    /// The prestress's frozen factor: with it the modes come from the preconditioned
    /// Davidson solver instead of a factorization of K_Ω.
    preconditioner: Option<ShiftedFactor<'s>>,
    m: PencilMass,
    prestress: Option<PrestressReport>,
    timings: Timings,
    /// Start directions of the Lanczos (the previous speed's eigenvectors).
    start: Option<&'a Mat<f64>>,
}

/// The M of one speed's eigen pencil: a copy of the model's, or (in a sweep, after the first
/// speed) the one validated at the first speed.
enum PencilMass {
    Owned(SparseColMat<usize, f64>),
    Shared(SharedMass),
}

/// A sweep's solutions in the caller's order, each with the memory report measured now.
fn in_callers_order(
    slots: Vec<Option<FeSolution>>,
    memory: &MemoryReport,
) -> Result<Vec<FeSolution>> {
    slots
        .into_iter()
        .map(|s| {
            let mut sol = s.ok_or_else(|| {
                BladeFeError::invalid(
                    "rotor speeds",
                    "a speed left unsolved",
                    "every speed solved",
                )
            })?;
            sol.memory = measured(memory.clone());
            Ok(sol)
        })
        .collect()
}

/// The report with the peak resident size measured now.
fn measured(mut report: MemoryReport) -> MemoryReport {
    report.measured_peak_bytes = crate::memory::peak_resident_bytes();
    report
}

/// A 0 × 0 matrix, left behind where a consumed model's K or M moved out.
fn empty_matrix() -> Result<SparseColMat<usize, f64>> {
    SparseColMat::try_new_from_triplets(0, 0, &[])
        .map_err(|e| BladeFeError::invalid("empty matrix", format!("{e:?}"), "a 0x0 matrix"))
}

/// K and M assembled (on the rayon pool) while the ordering and the symbolic analysis of
/// their pattern run on a thread of their own: METIS and faer's symbolic Cholesky are
/// sequential, and both need only the assembler's pattern (K and the consistent M share it).
/// Returns the matrices, the assembly's seconds, the analysis with its seconds, and the
/// seconds the two ran at the same time.
#[allow(clippy::type_complexity)]
fn assemble_beside_analysis(
    assembler: &Assembler<'static>,
    options: &FactorOptions,
) -> (
    Result<(SparseColMat<usize, f64>, SparseColMat<usize, f64>)>,
    f64,
    Result<(PencilSymbolic, f64)>,
    f64,
) {
    let pattern = assembler.pattern();
    let n = pattern.dim();
    let t = Instant::now();
    std::thread::scope(|scope| {
        let analysis = scope.spawn(|| {
            let t = Instant::now();
            let rows = pattern.to_row_idx();
            let pattern =
                SymbolicSparseColMatRef::new_checked(n, n, pattern.col_ptr(), None, &rows);
            let symbolic = PencilSymbolic::analyze_patterns(pattern, pattern, options)?;
            Ok((symbolic, t.elapsed().as_secs_f64()))
        });
        let matrices = assembler.assemble_stiffness().and_then(|k| {
            let m = assembler.assemble_mass(MassKind::Consistent)?;
            Ok((k, m))
        });
        let assembly_seconds = t.elapsed().as_secs_f64();
        let analysis = match analysis.join() {
            Ok(result) => result,
            Err(panic) => std::panic::resume_unwind(panic),
        };
        let wall = t.elapsed().as_secs_f64();
        let analysis_seconds = analysis.as_ref().map_or(0.0, |(_, s)| *s);
        let overlap = (assembly_seconds + analysis_seconds - wall).max(0.0);
        (
            matrices.map_err(Into::into),
            assembly_seconds,
            analysis,
            overlap,
        )
    })
}

/// The LDLᵀ options of every factorization of the model: METIS nested dissection.
fn factor_options(spec: &FeSpec) -> FactorOptions {
    FactorOptions {
        ordering: Ordering::Metis,
        parallel_solve: spec.parallel_solve,
        ..Default::default()
    }
}

fn solver_report(sol: &EigenSolution, method: &str) -> SolverReport {
    SolverReport {
        method: method.into(),
        sturm_passed: sol.sturm.passed,
        sturm_count_below: sol.sturm.count_below,
        sturm_found_below: sol.sturm.found_below,
        sturm_shift: sol.sturm.shift,
        max_residual: sol.residuals.iter().copied().fold(0.0, f64::max),
        factor_nnz: sol.factor_stats.nnz_l,
        ordering: sol.factor_stats.ordering.to_string(),
        restarts: sol.stats.restarts,
        block_size: sol.stats.block_size,
        krylov_dim: sol.stats.krylov_dim,
        block_solves: sol.stats.block_solves,
        solve_seconds: sol.stats.solve_seconds,
        factor_seconds: sol.stats.factor_seconds,
        sturm_seconds: sol.stats.sturm_seconds,
        sturm_precision: sol.stats.sturm_count.precision.name().into(),
        sturm_contraction: sol.stats.sturm_count.contraction,
        sturm_relative_gap: sol.stats.sturm_count.relative_gap,
        sturm_fallback: sol.stats.sturm_count.fallback.map(|f| f.name().into()),
        sturm_radius: sol.stats.sturm_count.radius,
        sturm_single_seconds: sol.stats.sturm_count.single_seconds,
        sturm_estimate_seconds: sol.stats.sturm_count.estimate_seconds,
        sturm_double_seconds: sol.stats.sturm_count.double_seconds,
        sturm_predicted_shift: sol.stats.sturm_count.predicted.map(|p| p.shift),
        sturm_predicted_early: sol.stats.sturm_count.predicted.is_some_and(|p| p.early),
        sturm_predicted_used: sol.stats.sturm_count.predicted.is_some_and(|p| p.used),
        sturm_predicted_seconds: sol
            .stats
            .sturm_count
            .predicted
            .map_or(0.0, |p| p.factor_seconds),
        factor_flops: sol.factor_stats.flops,
        factor_bytes: sol.factor_stats.factor_bytes,
        ordering_seconds: sol.factor_stats.ordering_seconds,
        symbolic_seconds: sol.factor_stats.symbolic_seconds,
    }
}

fn check_omega(omega: f64) -> Result<()> {
    if omega.is_finite() && omega >= 0.0 {
        Ok(())
    } else {
        Err(BladeFeError::invalid(
            "rotor speed",
            omega,
            "a finite rotor speed >= 0 rad/s",
        ))
    }
}

pub(crate) fn check_speeds(omegas: &[f64]) -> Result<()> {
    if omegas.is_empty() {
        return Err(BladeFeError::invalid(
            "rotor speeds",
            "none",
            "at least one speed",
        ));
    }
    omegas.iter().try_for_each(|&w| check_omega(w))
}
