//! rotorfe's side of the peer run: the non-rotating Bo 105 blade solved in-process by
//! [`fe_blade::BladeFeModel`] (mesh, assembly of K and M, METIS-ordered shift-invert block
//! Lanczos with its Sturm check, beam reading of each mode), timed by phase, with the
//! process's peak resident memory; and, in a separate process so as not to disturb those
//! figures, the kernel rates of the same matrices: one numeric LDLᵀ of K (its flop count from the symbolic
//! analysis, Σ_j [η_j(η_j + 1) + η_j]) and triangular solves with 1 and 4 right-hand sides
//! (the bytes of the factor read twice per solve, forward and backward).

use std::time::Instant;

use faer::Mat;
use fe_blade::{BladeFeModel, ElementChoice, MeshChoice, Timings};
use fe_core::assembly::Assembler;
use fe_core::dofs::DofMap;
use fe_core::element::MassKind;
use fe_eigen::{FactorOptions, Ordering, PencilSymbolic, SymmetricPencil};
use serde::{Deserialize, Serialize};
use study::BladeConfig;

use crate::child::own_peak_rss_bytes;
use crate::error::BenchError;

/// The mesh of a peer run: a preset name or a target element count.
pub fn mesh_choice(
    preset: Option<&str>,
    elements: Option<usize>,
) -> Result<MeshChoice, BenchError> {
    match (preset, elements) {
        (Some(name), None) => Ok(name.parse::<MeshChoice>()?),
        (None, Some(n)) if n > 0 => Ok(MeshChoice::Elements(n)),
        (None, Some(n)) => Err(BenchError::invalid("--elements", n, "at least 1")),
        (None, None) => Ok(MeshChoice::Preset(fe_mesh::MeshPreset::Coarse)),
        (Some(name), Some(n)) => Err(BenchError::invalid(
            "--mesh / --elements",
            format!("{name} and {n}"),
            "one of the two",
        )),
    }
}

/// Figures of one numeric factorization and its solves (kernel rates).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct KernelRates {
    /// Entries of L.
    pub nnz_l: usize,
    /// Floating-point operations of one numeric LDLᵀ (fe-eigen's count).
    pub flops: f64,
    /// Bytes of the numeric factor.
    pub factor_bytes: usize,
    /// Supernodes (0: simplicial kernel).
    pub supernodes: usize,
    /// Seconds of the METIS ordering.
    pub ordering_seconds: f64,
    /// Seconds of the symbolic analysis (including the ordering).
    pub symbolic_seconds: f64,
    /// Seconds of one numeric LDLᵀ of K (σ = 0).
    pub numeric_seconds: f64,
    /// Seconds of one solve with 1 right-hand side.
    pub solve_1_seconds: f64,
    /// Seconds of one block solve with 4 right-hand sides (the Lanczos block size).
    pub solve_4_seconds: f64,
}

impl KernelRates {
    /// Factorization rate, GFLOP/s.
    pub fn factor_gflops(&self) -> f64 {
        self.flops / self.numeric_seconds / 1e9
    }

    /// Factor traffic of a solve (2 × factor bytes: forward and backward pass), GB/s, for the
    /// 1- and the 4-right-hand-side solve.
    pub fn solve_gb_s(&self) -> (f64, f64) {
        let bytes = 2.0 * self.factor_bytes as f64;
        (
            bytes / self.solve_1_seconds / 1e9,
            bytes / self.solve_4_seconds / 1e9,
        )
    }
}

/// Everything the rotorfe child process reports.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RotorfeRun {
    /// Element formulation name.
    pub element: String,
    /// Elements.
    pub elements: usize,
    /// Nodes.
    pub nodes: usize,
    /// Free DOFs.
    pub dofs: usize,
    /// Modes requested.
    pub n_modes: usize,
    /// rotorfe's phase timings (mesh, assembly, factorization incl. Sturm check, eigen, total).
    pub timings: Timings,
    /// Wall time of the whole `fe_modes` call, s.
    pub fe_modes_seconds: f64,
    /// Wall time of the section analysis that precedes it, s.
    pub section_seconds: f64,
    /// Peak RSS of the process at the end of the solve (`VmHWM`), bytes.
    pub peak_rss_bytes: Option<u64>,
    /// Frequencies f = ω/2π, Hz, in solver order (ascending).
    pub frequencies_hz: Vec<f64>,
    /// Beam reading of each mode (`Flap 1`, `Lag 1`, …).
    pub mode_labels: Vec<String>,
    /// The Sturm check passed.
    pub sturm_passed: bool,
    /// Entries of L.
    pub factor_nnz: usize,
}

/// The Bo 105 blade and FE specification every peer run solves: the embedded configuration's
/// section analysis, `choice` and `element`, and for C3D8R the stiffness-form hourglass
/// control, the form CalculiX's C3D8R has.
pub fn peer_blade(
    choice: MeshChoice,
    element: &str,
) -> Result<(fe_blade::BladeDescription, fe_blade::FeSpec), BenchError> {
    let cfg = BladeConfig::bo105();
    let element: ElementChoice = element.parse()?;
    let analysis = study::pipeline::section_analysis(&cfg)?;
    let spec = fe_blade::FeSpec {
        mesh: choice,
        element,
        hourglass: fe_blade::HourglassChoice::Stiffness,
        ..cfg.fe_spec()
    };
    Ok((
        cfg.blade_description(study::pipeline::beam_section(&cfg, &analysis)),
        spec,
    ))
}

/// Solves the non-rotating Bo 105 blade with rotorfe (`element` = `c3d8i`, `c3d8r` or `c3d8`,
/// C3D8R with the configuration's hourglass scaling); the peak RSS is read right after the
/// solve.
pub fn run_rotorfe(
    choice: MeshChoice,
    element: &str,
    n_modes: usize,
) -> Result<RotorfeRun, BenchError> {
    if n_modes == 0 {
        return Err(BenchError::invalid("--nmodes", n_modes, "at least 1"));
    }
    let t = Instant::now();
    let (blade, spec) = peer_blade(choice, element)?;
    let section_seconds = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let model = BladeFeModel::build(&blade, &spec)?;
    let sol = fe_blade::solve::single(BladeFeModel::solve(
        model,
        &fe_blade::SolveOptions::at(0.0, n_modes),
    )?)?;
    let fe_modes_seconds = t.elapsed().as_secs_f64();
    let peak_rss_bytes = own_peak_rss_bytes();
    let run = RotorfeRun {
        element: element.to_string(),
        elements: sol.blade.mesh.n_elements(),
        nodes: sol.blade.mesh.n_nodes(),
        dofs: sol.dofs,
        n_modes,
        timings: sol.timings,
        fe_modes_seconds,
        section_seconds,
        peak_rss_bytes,
        frequencies_hz: sol
            .modal
            .modes
            .iter()
            .map(|m| m.omega_rad_s / std::f64::consts::TAU)
            .collect(),
        mode_labels: sol
            .modal
            .modes
            .iter()
            .map(|m| format!("{:?} {}", m.kind, m.order))
            .collect(),
        sturm_passed: sol.solver.sturm_passed,
        factor_nnz: sol.solver.factor_nnz,
    };
    Ok(run)
}

/// The blade's assembled pencil (K, consistent M; root clamped) on `choice` with element
/// `kind`, as [`kernel_rates`] and the ordering measurement take it.
pub fn assembled_pencil(
    cfg: &BladeConfig,
    choice: MeshChoice,
    kind: fe_core::element::ElementKind,
) -> Result<SymmetricPencil, BenchError> {
    let analysis = study::pipeline::section_analysis(cfg)?;
    let description = cfg.blade_description(study::pipeline::beam_section(cfg, &analysis));
    let spec = description.mesh_spec(choice)?;
    let blade = fe_mesh::mesh_blade(&spec)?;
    let mats = fe_blade::materials::materials(&cfg.section, &fe_mesh::MaterialRegion::ALL)?;
    let dofs = DofMap::from_mesh(&blade.mesh, &["root"])?;
    let asm = Assembler::new(&blade.mesh, &mats, kind, dofs)?;
    let k = asm.assemble_stiffness()?;
    let m = asm.assemble_mass(MassKind::Consistent)?;
    Ok(SymmetricPencil::new(k.as_ref(), m.as_ref())?)
}

/// One factorization of K (σ = 0, METIS, fe-eigen's default kernel and parallelism as in
/// `fe_blade`) and solves with 1 and 4 right-hand sides, on the same mesh and element.
pub fn kernel_rates(
    cfg: &BladeConfig,
    choice: MeshChoice,
    kind: fe_core::element::ElementKind,
) -> Result<KernelRates, BenchError> {
    let pencil = assembled_pencil(cfg, choice, kind)?;
    let options = FactorOptions {
        ordering: Ordering::Metis,
        ..Default::default()
    };
    let symbolic = PencilSymbolic::analyze(&pencil, &options)?;
    let factor = symbolic.factorize(&pencil, 0.0)?;
    let n = pencil.n();
    let time_solve = |p: usize| -> Result<f64, BenchError> {
        let mut rhs = Mat::<f64>::from_fn(n, p, |i, j| 1.0 + ((i + 3 * j) % 7) as f64);
        let t = Instant::now();
        factor.solve_in_place(rhs.as_mut())?;
        Ok(t.elapsed().as_secs_f64())
    };
    let solve_1_seconds = time_solve(1)?;
    let solve_4_seconds = time_solve(4)?;
    let stats = symbolic.stats();
    Ok(KernelRates {
        nnz_l: stats.nnz_l,
        flops: stats.flops,
        factor_bytes: stats.factor_bytes,
        supernodes: stats.supernodes,
        ordering_seconds: stats.ordering_seconds,
        symbolic_seconds: stats.symbolic_seconds,
        numeric_seconds: factor.numeric_seconds(),
        solve_1_seconds,
        solve_4_seconds,
    })
}
