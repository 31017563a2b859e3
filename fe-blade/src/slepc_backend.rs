//! The SLEPc/PETSc backend (docs/design.md §6a): the same model and beam reading, with the
//! eigenproblem solved by SLEPc's Krylov-Schur shift-and-invert with a MUMPS Cholesky over MPI
//! (`fe-eigen/scripts/slepc_modes.py` through [`fe_eigen::slepc::solve_slepc`]) instead of fe-eigen's
//! Lanczos; the pencil goes to the driver as PETSc binary files ([`fe_mesh::petsc`]). The Sturm
//! count comes from the MUMPS inertia, so the result is certified as the native one is.
//!
//! Memory: before launching, the solve's memory is estimated
//! ([`BladeFeModel::slepc_memory_estimate`]) and refused above the limit as the native
//! solve's is, and everything of the speed that the beam reading does not need (K_Ω, the
//! prestress's factor) is released once the pencil is written, so that the rotorfe process
//! holds only the model while the ranks solve.

use std::path::Path;
use std::time::Instant;

use faer::sparse::SparseColMat;
use fe_eigen::slepc::{SlepcOptions, solve_slepc};
use fe_mesh::mtx::CscRef;
use fe_mesh::petsc::{PetscSymmetry, write_petsc_mat};

use crate::beam_reading::read_modes;
use crate::error::Result;
use crate::memory::{MemoryEstimate, SolveKind};
use crate::model::BladeFeModel;
use crate::solution::{
    BackendKind, BackendReport, FactorOrdering, FeSolution, SolveMethod, SolverReport,
};

fn write_matrix(path: &Path, a: &SparseColMat<usize, f64>) -> Result<()> {
    let (sym, values) = (a.symbolic(), a.val());
    let csc = CscRef {
        nrows: a.nrows(),
        ncols: a.ncols(),
        col_ptr: sym.col_ptr(),
        row_idx: sym.row_idx(),
        values,
    };
    write_petsc_mat(path, csc, PetscSymmetry::Symmetric)?;
    Ok(())
}

/// Writes `STEM_K.petsc` and `STEM_M.petsc` (PETSc binary AIJ, full symmetric storage).
fn write_pencil(
    stem: &Path,
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
) -> Result<()> {
    let with = |tag: &str| {
        let mut name = stem.as_os_str().to_owned();
        name.push(format!("_{tag}.petsc"));
        std::path::PathBuf::from(name)
    };
    write_matrix(&with("K"), k)?;
    write_matrix(&with("M"), m)
}

impl BladeFeModel {
    /// The speeds solved by SLEPc, each on its own (the prestress from K⁻¹f) in
    /// `work_dir/speed-I`: the path of [`BladeFeModel::solve`] on
    /// [`crate::EigenBackend::Slepc`] (the speeds already checked).
    pub(crate) fn solve_slepc(
        &self,
        omegas: &[f64],
        n_modes: usize,
        options: &SlepcOptions,
        work_dir: &Path,
        progress: &dyn crate::Progress,
    ) -> Result<Vec<FeSolution>> {
        omegas
            .iter()
            .enumerate()
            .map(|(i, &omega)| {
                let dir = work_dir.join(format!("speed-{i}"));
                std::fs::create_dir_all(&dir).map_err(|source| fe_eigen::SlepcError::Io {
                    path: dir.clone(),
                    source,
                })?;
                progress.stage(&format!("SLEPc + MUMPS at {omega} rad/s"));
                self.slepc_speed(omega, n_modes, options, &dir)
            })
            .collect()
    }

    /// Writes the pencil at Ω — K (at rest) or the stress-stiffened, spin-softened K_Ω, and M —
    /// as `STEM_K.petsc` and `STEM_M.petsc`, the input of `fe-eigen/scripts/slepc_modes.py` and of
    /// [`fe_eigen::slepc::solve_slepc`] (the path of [`Self::solve`] on the SLEPc backend, for
    /// benchmarks that time the peer's solve on its own). Returns the number of equations.
    pub fn write_pencil_petsc(&self, omega: f64, stem: &Path) -> Result<usize> {
        let rotating = self.rotating_part(omega, &mut Default::default(), &(), None)?;
        let k = rotating.stiffness.as_ref().unwrap_or(self.stiffness());
        write_pencil(stem, k, self.mass())?;
        Ok(k.nrows())
    }

    /// The memory of solving `n_modes` modes at Ω with SLEPc + MUMPS, all processes: the
    /// model rotorfe keeps while the ranks solve (mesh, K, M, symbolic analysis), plus the
    /// larger of the prestress phase at Ω > 0 (the stiffened pencil and its factorization, as
    /// [`MemoryEstimate::from_model`] counts them) and the ranks' share: the LDLᵀ factor at
    /// the size of rotorfe's own METIS analysis (MUMPS orders the same graph; on the fine
    /// mesh its factor was the larger, 1.14 against 0.82 GiB,
    /// benches/results/peer-fine-c3d8i-slepc.md), K and M as PETSc AIJ (8-byte values,
    /// 4-byte indices) and the shifted copy K − bM of the inertia factorizations, the
    /// Krylov-Schur basis (ncv = max(2 nev, nev + 15) vectors, SLEPc's default) and the
    /// eigenvectors read back. The ranks' interpreter and libraries are not counted, so this
    /// is a lower bound: refusing on it never refuses a solve that would fit.
    pub fn slepc_memory_estimate(&self, omega: f64, n_modes: usize) -> MemoryEstimate {
        let mut e = self.memory_estimate(&[omega], n_modes, SolveKind::Shared);
        let n = self.n_dofs() as u64;
        let entries = e.matrix_entries;
        let aij = |nnz: u64| nnz.saturating_mul(12).saturating_add((n + 1) * 4);
        let petsc = aij(entries).saturating_mul(3);
        let ncv = (2 * n_modes).max(n_modes + 15) as u64;
        let vectors = n.saturating_mul(ncv + n_modes as u64).saturating_mul(8);
        let model = e
            .mesh_bytes
            .saturating_add(e.matrices_bytes)
            .saturating_add(e.analysis_bytes);
        let prestress = if omega > 0.0 {
            e.prestress_bytes
                .saturating_add(e.factor_bytes)
                .saturating_add(e.factorization_workspace_bytes)
        } else {
            0
        };
        let ranks = e.factor_bytes.saturating_add(petsc).saturating_add(vectors);
        e.basis = "symbolic analysis (SLEPc: the factor at rotorfe's METIS size)";
        e.factorization_workspace_bytes = petsc;
        e.lanczos_bytes = vectors;
        e.kept_factor_bytes = 0;
        e.total_bytes = model.saturating_add(prestress.max(ranks));
        e
    }

    /// The lowest `n_modes` modes at Ω solved by SLEPc: the pencil (K or K_Ω, M) is written to
    /// `work_dir` as `pencil_K.petsc` / `pencil_M.petsc`, the driver runs under
    /// `options.launcher` (e.g. `mpiexec -n 2`), and its eigenpairs are read as beam modes
    /// exactly as the native solve's are. `options.n_wanted` is set to `n_modes`.
    fn slepc_speed(
        &self,
        omega: f64,
        n_modes: usize,
        options: &SlepcOptions,
        work_dir: &Path,
    ) -> Result<FeSolution> {
        self.check_modes(n_modes)?;
        let estimate = self.slepc_memory_estimate(omega, n_modes);
        estimate.check(
            self.spec().memory_limit(),
            &format!(
                "solving {n_modes} modes with SLEPc + MUMPS on the FE mesh {}",
                self.spec().mesh
            ),
        )?;
        let rotating = self.rotating_part(omega, &mut Default::default(), &(), None)?;
        let (mut timings, prestress) = (rotating.timings, rotating.report);
        let t = Instant::now();
        let stem = work_dir.join("pencil");
        let k = rotating.stiffness.as_ref().unwrap_or(self.stiffness());
        write_pencil(&stem, k, self.mass())?;
        // Only the model stays while the ranks solve: K_Ω and the prestress's factor go.
        drop(rotating.stiffness);
        drop(rotating.preconditioner);
        let options = SlepcOptions {
            n_wanted: n_modes,
            out_stem: Some(work_dir.join("modes")),
            ..options.clone()
        };
        let sol = solve_slepc(&stem, &options)?;
        let wall = t.elapsed().as_secs_f64();
        timings.factorization = sol.times.setup + sol.times.sturm;
        timings.eigen = (wall - timings.factorization).max(0.0);
        timings.total = timings.mesh + timings.assembly + timings.analysis - timings.build_overlap
            + timings.prestress
            + wall;
        let read = read_modes(
            &self.mesh().mesh,
            self.dofs(),
            self.stations(),
            &self.blade().reference,
            self.blade().root_section().chord,
            &self.blade().damping,
            omega,
            &sol.values,
            sol.vectors.as_ref(),
        )?;
        let sturm = sol.sturm.as_ref();
        let mut versions = std::collections::BTreeMap::new();
        versions.insert("petsc".to_string(), sol.versions.petsc.clone());
        versions.insert("slepc".to_string(), sol.versions.slepc.clone());
        versions.insert("python".to_string(), sol.versions.python.clone());
        if let Some(m) = &sol.versions.mumps {
            versions.insert("mumps".to_string(), m.clone());
        }
        Ok(FeSolution {
            blade: std::sync::Arc::clone(self.mesh()),
            element_type: self.spec().element,
            divisions: self.mesh_spec().divisions,
            dofs: self.n_dofs(),
            shapes: read.shapes,
            motions: read.motions,
            prestress,
            solver: SolverReport {
                method: SolveMethod::Slepc,
                sturm_passed: sturm.is_some_and(|s| s.passed),
                sturm_count_below: sturm.map_or(0, |s| s.count_below),
                sturm_found_below: sturm.map_or(0, |s| s.found_below),
                sturm_shift: sturm.map_or(0.0, |s| s.shift),
                max_residual: sol.residuals.iter().copied().fold(0.0, f64::max),
                factor_nnz: sol.factor.map_or(0, |f| f.entries as usize),
                ordering: FactorOrdering::Mumps,
                restarts: 0,
                block_size: 1,
                krylov_dim: 0,
                block_solves: sol.iterations,
                solve_seconds: sol.times.solve,
                factor_seconds: sol.times.setup,
                sturm_seconds: sol.times.sturm,
                // MUMPS's inertia, in double precision
                sturm_precision: fe_eigen::SturmPrecision::Double,
                sturm_contraction: None,
                sturm_relative_gap: None,
                sturm_fallback: None,
                sturm_radius: None,
                sturm_single_seconds: 0.0,
                sturm_estimate_seconds: 0.0,
                sturm_double_seconds: sol.times.sturm,
                sturm_predicted_shift: None,
                sturm_predicted_early: false,
                sturm_predicted_used: false,
                sturm_predicted_seconds: 0.0,
                factor_flops: 0.0,
                factor_bytes: sol.factor.map_or(0, |f| (f.total_mb * 1e6) as usize),
                ordering_seconds: 0.0,
                symbolic_seconds: 0.0,
            },
            timings,
            backend: BackendReport {
                name: BackendKind::Slepc,
                ranks: sol.ranks,
                versions,
                wall_seconds: wall,
            },
            // The external solver's memory is its own (reported by MUMPS as factor_bytes).
            memory: crate::solution::MemoryReport {
                memory_estimate_bytes: Some(estimate.total_bytes),
                limit_bytes: self.spec().memory_limit_bytes(),
                estimate: Some(estimate),
                baseline_resident_bytes: self.baseline_resident_bytes(),
                measured_peak_bytes: crate::memory::peak_resident_bytes(),
            },
            mesh_warnings: crate::mesh_adequacy::assess(
                self.mesh_spec(),
                self.spec().element,
                &read.modal,
            ),
            modal: read.modal,
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::memory::MemoryEstimate;
    use crate::solve::{EigenBackend, SolveOptions};
    use crate::{BladeDescription, BladeFeError, BladeFeModel, FeSpec, MeshChoice};

    /// The SLEPc solve's estimate counts the ranks' factor (at least rotorfe's own L) and
    /// their matrices on top of the model, and a limit below it refuses the solve with
    /// `TooBig` before the pencil is written or any launcher runs (the launcher named here
    /// does not exist: reaching it would be another error).
    #[test]
    fn a_slepc_solve_over_the_limit_is_refused_before_launching() {
        let blade = BladeDescription::bo105().expect("the Bo 105 section analyses");
        let spec = FeSpec {
            mesh: MeshChoice::Elements(300),
            ..FeSpec::default()
        };
        let model = BladeFeModel::build(&blade, &spec).expect("model");
        let estimate = model.slepc_memory_estimate(0.0, 6);
        let build = MemoryEstimate::from_divisions(&model.mesh_spec().divisions);
        let factor = model.symbolic().factorization_bytes().values as u64;
        assert!(estimate.factor_bytes >= factor, "{estimate:?}");
        assert!(
            estimate.total_bytes >= build.total_bytes + factor + estimate.lanczos_bytes,
            "{estimate:?}"
        );
        let tight = FeSpec {
            max_memory_bytes: Some(estimate.total_bytes - 1),
            ..spec
        };
        let model = BladeFeModel::build(&blade, &tight).expect("the build fits");
        let work = tempfile::tempdir().expect("tempdir");
        let options = SolveOptions {
            backend: EigenBackend::Slepc {
                options: Box::new(fe_eigen::slepc::SlepcOptions {
                    launcher: vec!["no-such-launcher-here".into()],
                    ..Default::default()
                }),
                work_dir: work.path().to_path_buf(),
            },
            ..SolveOptions::at(0.0, 6)
        };
        let refused = BladeFeModel::solve(&model, &options);
        match refused {
            Err(BladeFeError::TooBig { what, .. }) => assert!(what.contains("SLEPc"), "{what}"),
            other => panic!("expected TooBig, got {other:?}"),
        }
        assert!(!work.path().join("speed-0").join("pencil_K.petsc").exists());
    }
}
