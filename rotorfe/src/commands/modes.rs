//! `rotorfe modes`: natural frequencies and mode shapes by either solver.

use std::path::{Path, PathBuf};

use fe_blade::EigenBackend;

use crate::cli::{BackendOptions, MeshOptions};
use crate::error::RotorfeError;
use crate::modes_json::ModesDocument;
use crate::output::write_atomic;
use crate::progress::Progress;
use crate::render::{emit, fe_document, print_json, say, say_raw, write_modes_vtu};
use study::config::BladeConfig;
use study::pipeline;

use super::{check_nmodes, check_omega, eigen_backend, fe_spec};

/// The files `rotorfe modes --solver galerkin` may write besides its table.
pub struct GalerkinOutputs<'a> {
    /// `--modal-out`: the modes as a modal file.
    pub modal_out: Option<&'a Path>,
    /// `--write-elastodyn`: the beam as an ElastoDyn blade file.
    pub elastodyn: Option<&'a Path>,
}

/// `rotorfe modes --solver galerkin`.
pub fn galerkin(
    config: Option<&Path>,
    beam_file: Option<PathBuf>,
    omega: f64,
    nmodes: Option<usize>,
    outputs: GalerkinOutputs<'_>,
    json: bool,
) -> Result<(), RotorfeError> {
    check_omega(omega)?;
    let cfg = BladeConfig::load(config)?;
    let n = check_nmodes(nmodes.unwrap_or(cfg.galerkin.modes))?;
    study::limits::check_modes(
        if nmodes.is_some() {
            "--nmodes"
        } else {
            "galerkin.modes"
        },
        n,
        cfg.galerkin_dofs(),
        "the degrees of freedom of the Galerkin model, 3 × galerkin.basis_per_family",
    )?;
    let beam =
        match beam_file {
            Some(p) => {
                let beam = galerkin::read_beam(&p, &galerkin::ElastoDynOptions::default())
                    .map_err(|e| study::StudyError::Argument {
                        name: "--beam".into(),
                        message: e.to_string(),
                    })?;
                study::limits::check_beam(&p.display().to_string(), &beam)?;
                beam
            }
            None => {
                let a = pipeline::section_analysis(&cfg)?;
                pipeline::blade_beam(&cfg, &a)?
            }
        };
    study::limits::check_rotor_speed("--omega", omega, &beam)?;
    let (solution, model) = pipeline::galerkin_modes(&cfg, &beam, omega, n)?;
    if let Some(p) = outputs.modal_out {
        write_modal_file(p, &model)?;
    }
    if let Some(p) = outputs.elastodyn {
        write_elastodyn(p, &beam, &solution, omega)?;
    }
    let doc = ModesDocument::from_modal("galerkin", &model);
    emit(json, &doc, || doc.table())?;
    Ok(())
}

/// Writes `beam` as an ElastoDyn blade file with mode shapes fitted to `solution`
/// (`galerkin::elastodyn`); the title line gives the ElastoDyn main-file geometry.
fn write_elastodyn(
    path: &Path,
    beam: &galerkin::Beam,
    solution: &galerkin::GalerkinSolution,
    omega: f64,
) -> Result<(), RotorfeError> {
    let shapes = galerkin::ModeShapeCoefficients::from_solution(solution)
        .map_err(|e| study::StudyError::Config(format!("--write-elastodyn: {e}")))?;
    let title = format!(
        "Written by rotorfe: HubRad = {} m, TipRad = {} m; mode shapes at {omega} rad/s; GJ, EA, offsets and couplings are not in this format",
        beam.root_offset_m(),
        beam.root_offset_m() + beam.length_m()
    );
    let text = galerkin::ElastoDynBlade::from_beam(beam, &title, shapes).to_text();
    write_atomic(path, text.as_bytes())
}

/// The arguments of `rotorfe modes --solver fe`.
pub struct FeArgs<'a> {
    pub config: Option<&'a Path>,
    pub mesh: &'a MeshOptions,
    pub omega: f64,
    pub nmodes: Option<usize>,
    pub vtk: Option<&'a Path>,
    pub modal_out: Option<&'a Path>,
    pub backend: &'a BackendOptions,
    pub json: bool,
}

/// `rotorfe modes --solver fe`.
pub fn fe(args: &FeArgs<'_>, progress: &Progress) -> Result<(), RotorfeError> {
    let FeArgs {
        config,
        mesh,
        omega,
        nmodes,
        vtk,
        modal_out,
        backend,
        json,
    } = *args;
    check_omega(omega)?;
    let (backend, _work) = eigen_backend(backend)?;
    let cfg = BladeConfig::load(config)?;
    let n = check_nmodes(nmodes.unwrap_or(cfg.fe.modes))?;
    let a = pipeline::section_analysis(&cfg)?;
    pipeline::check_speed(&cfg, pipeline::beam_section(&cfg, &a), "--omega", omega)?;
    let spinner = progress.stages("building the FE model");
    let model = pipeline::fe_model(
        &cfg,
        pipeline::beam_section(&cfg, &a),
        &fe_spec(&cfg, mesh)?,
        &spinner,
    )?;
    // Checked here, before the solve, against the model's degrees of freedom.
    study::limits::check_modes(
        if nmodes.is_some() {
            "--nmodes"
        } else {
            "fe.modes"
        },
        n,
        study::limits::max_fe_modes(model.dofs().n_equations()),
        &format!(
            "the FE model has {} DOFs; its Lanczos solve returns at most {} modes",
            model.dofs().n_equations(),
            study::limits::MAX_FE_MODES
        ),
    )?;
    let sol = match &backend {
        EigenBackend::Native => {
            spinner.note(&crate::render::memory_estimate_line(
                &model,
                &[omega],
                n,
                fe_blade::memory::SolveKind::Consuming,
            ));
            let options = fe_blade::SolveOptions::at(omega, n).with_progress(&spinner);
            fe_blade::solve::single(fe_blade::BladeFeModel::solve(model, &options)?)?
        }
        EigenBackend::Slepc { .. } => {
            spinner_stage(&spinner, "SLEPc Krylov-Schur with MUMPS");
            let options = fe_blade::SolveOptions::at(omega, n)
                .on(backend.clone())
                .with_progress(&spinner);
            fe_blade::solve::single(fe_blade::BladeFeModel::solve(&model, &options)?)?
        }
    };
    spinner.finish();
    crate::render::warn_mesh(&sol);
    if let Some(p) = vtk {
        write_modes_vtu(p, &sol)?;
    }
    if let Some(p) = modal_out {
        write_modal_file(p, &sol.modal)?;
    }
    let doc = fe_document(&sol);
    if json {
        print_json(&doc)?;
    } else {
        say_raw!("{}", doc.table());
        let t = sol.timings;
        say!(
            "mesh: {} elements, {} nodes, {} DOFs ({}); Sturm check {} ({} below {:.4e}); max residual {:.1e}",
            sol.blade.mesh.n_elements(),
            sol.blade.mesh.n_nodes(),
            sol.dofs,
            sol.element_type,
            if sol.solver.sturm_passed {
                "passed"
            } else {
                "FAILED"
            },
            sol.solver.sturm_count_below,
            sol.solver.sturm_shift,
            sol.solver.max_residual
        );
        say!(
            "time (s): mesh {:.2}, assembly {:.2}, prestress {:.2}, factorization {:.2}, eigen {:.2}, total {:.2}",
            t.mesh,
            t.assembly,
            t.prestress,
            t.factorization,
            t.eigen,
            t.total
        );
        if let Some(line) = memory_summary(&sol.memory) {
            say!("{line}");
        }
        if let Some(p) = sol.prestress {
            say!(
                "prestress: tip displacement ({:.4e}, {:.4e}, {:.4e}) m; root tension {:.1} N (beam estimate {:.1} N)",
                p.tip_displacement_m[0],
                p.tip_displacement_m[1],
                p.tip_displacement_m[2],
                p.root_axial_force_n,
                p.root_axial_force_beam_n
            );
        }
    }
    Ok(())
}

/// Writes `model` as a `--modal` file (atomically).
fn write_modal_file(path: &Path, model: &modal::ModalModel) -> Result<(), RotorfeError> {
    let text = modal::file::to_modal_toml(model, None)?;
    write_atomic(path, text.as_bytes())
}

fn spinner_stage(spinner: &crate::progress::Stages, message: &str) {
    fe_blade::Progress::stage(spinner, message);
}

/// The memory figures of a solution in one line: the estimate made before the factorization
/// and the measured peak, both over the resident size at the model's build (the estimate's
/// basis), when known.
fn memory_summary(m: &fe_blade::solution::MemoryReport) -> Option<String> {
    let gib = |b: u64| format!("{:.2} GiB", b as f64 / crate::render::GIB);
    let above = match (m.measured_peak_bytes, m.baseline_resident_bytes) {
        (Some(p), Some(b)) => Some(p.saturating_sub(b)),
        _ => None,
    };
    match (m.memory_estimate_bytes, above) {
        (None, None) => None,
        (e, a) => Some(format!(
            "memory: estimated {}, measured {} (peak over the resident size at build)",
            e.map_or_else(|| "-".into(), gib),
            a.map_or_else(|| "-".into(), gib)
        )),
    }
}
