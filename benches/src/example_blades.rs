//! The shipped example blades (`examples/blades/*.toml`) on a given mesh: the lofted FE model
//! against the Galerkin beam of the section analyses along the span (first flap, lag and
//! torsion at rest and at the configured rotor speed, frequency gap and MAC, as
//! `study::compare` gives them), and rotorfe's FE against CalculiX on the exported lofted deck
//! of the same mesh (the materials of every interval, the non-structural mass as added density
//! and the point masses as carrier nodes tied by `*EQUATION`s, `fe_mesh::inp_point_mass`).
//!
//! The tolerances the checks are read against (the tests benches/tests/example_blades.rs and
//! rotorfe/tests/calculix_decks.rs): FE against Galerkin 2 % in bending and 4 % in torsion with
//! MAC ≥ 0.95; rotorfe against CalculiX 0.5 % on C3D8I (the two codes' C3D8I differ by an O(h²)
//! term in the span element length: 0.5 % needs about 90 span elements) and 1e-5 on C3D8.

use std::path::Path;
use std::time::Instant;

use fe_blade::{BladeFeModel, ElementChoice, MeshChoice, SolveOptions};
use modal::ModeKind;
use serde::Serialize;
use study::config::BladeConfig;
use study::pipeline;

use crate::calculix::run_ccx;
use crate::error::BenchError;

/// One mode kind compared between the FE model and the Galerkin beam at one rotor speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeGap {
    /// Rotor speed, rad/s.
    pub omega_rad_s: f64,
    /// Flap, lag or torsion (order 1).
    pub kind: ModeKind,
    /// FE frequency, Hz.
    pub fe_hz: f64,
    /// Galerkin frequency, Hz.
    pub galerkin_hz: f64,
    /// FE / Galerkin − 1.
    pub gap: f64,
    /// MAC of the two spanwise shapes (flap, lag and twist together).
    pub mac: f64,
}

/// FE against Galerkin on one example blade.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SolverCheck {
    /// Mesh option as given.
    pub mesh: String,
    /// Free DOFs of the FE model.
    pub n_dofs: usize,
    /// Wall time of the FE model's build (mesh, assembly), s.
    pub build_seconds: f64,
    /// Wall time of the FE solve at both speeds, s.
    pub solve_seconds: f64,
    /// First flap, lag and torsion at rest and at the rotor speed.
    pub modes: Vec<ModeGap>,
}

/// The example blade at `config` on `mesh` with `element`: FE (first `n_modes` modes) against
/// Galerkin at 0 and `blade.rotor_speed_rad_s`.
pub fn solver_check(
    config: &Path,
    mesh: &str,
    element: ElementChoice,
    n_modes: usize,
) -> Result<SolverCheck, BenchError> {
    let cfg = BladeConfig::load(Some(config))?;
    let speeds = [0.0, cfg.blade.rotor_speed_rad_s];
    let a = pipeline::section_analysis(&cfg)?;
    let props = *pipeline::beam_section(&cfg, &a);
    let beam = pipeline::blade_beam(&cfg, &a)?;
    let galerkin = pipeline::galerkin_sweep(&cfg, &beam, &speeds, cfg.galerkin.modes)?;
    let spec = fe_blade::FeSpec {
        mesh: mesh.parse::<MeshChoice>()?,
        element,
        ..cfg.fe_spec()
    };
    let t = Instant::now();
    let model = pipeline::fe_model(&cfg, &props, &spec, &())?;
    let build_seconds = t.elapsed().as_secs_f64();
    let n_dofs = model.n_dofs();
    let t = Instant::now();
    let fe = BladeFeModel::solve(&model, &SolveOptions::sweep(&speeds, n_modes))?;
    let solve_seconds = t.elapsed().as_secs_f64();
    let mut modes = Vec::new();
    for (f, (gsol, gmodel)) in fe.iter().zip(&galerkin) {
        let cmp = study::compare::compare(&f.modal, gsol, gmodel, cfg.section.chord);
        for kind in [ModeKind::Flap, ModeKind::Lag, ModeKind::Torsion] {
            let m = cmp
                .modes
                .iter()
                .find(|m| m.kind == kind && m.order == 1)
                .ok_or_else(|| {
                    BenchError::invalid(
                        "--nmodes",
                        n_modes,
                        format!("enough FE modes to hold the first {kind:?} mode"),
                    )
                })?;
            modes.push(ModeGap {
                omega_rad_s: cmp.omega_rad_s,
                kind,
                fe_hz: m.fe_hz,
                galerkin_hz: m.galerkin_hz,
                gap: m.fe_hz / m.galerkin_hz - 1.0,
                mac: m.mac,
            });
        }
    }
    Ok(SolverCheck {
        mesh: mesh.into(),
        n_dofs,
        build_seconds,
        solve_seconds,
        modes,
    })
}

/// rotorfe against CalculiX on one example blade's deck.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DeckCheck {
    /// Mesh option as given.
    pub mesh: String,
    /// Point masses written into the deck.
    pub point_masses: usize,
    /// rotorfe's frequencies at rest, Hz.
    pub rotorfe_hz: Vec<f64>,
    /// CalculiX's, Hz.
    pub ccx_hz: Vec<f64>,
    /// Largest |rotorfe / ccx − 1| over the modes.
    pub max_gap: f64,
}

/// The example blade at `config` exported on `mesh` with `element` (the deck `rotorfe export
/// --format inp` writes) and solved by CalculiX for `n_modes` modes at rest, against rotorfe's
/// FE model of the same mesh. `Ok(None)` when ccx is not on the PATH.
pub fn deck_check(
    config: &Path,
    mesh: &str,
    element: ElementChoice,
    n_modes: usize,
) -> Result<Option<DeckCheck>, BenchError> {
    let cfg = BladeConfig::load(Some(config))?;
    let a = pipeline::section_analysis(&cfg)?;
    let props = *pipeline::beam_section(&cfg, &a);
    let spec = fe_blade::FeSpec {
        mesh: mesh.parse::<MeshChoice>()?,
        element,
        ..cfg.fe_spec()
    };
    let model = pipeline::fe_model(&cfg, &props, &spec, &())?;
    let masses: Vec<_> = model
        .point_masses()
        .iter()
        .map(|c| c.inp_point_mass())
        .collect();
    let deck = fe_mesh::inp_point_mass::inp_string_with_point_masses(
        &model.mesh().mesh,
        model.material_constants(),
        &fe_mesh::inp::InpOptions {
            heading: format!("{}, {mesh}", config.display()),
            element_type: element.inp_type(),
            clamped_node_set: "root".into(),
            n_modes,
        },
        &masses,
    )?;
    let dir = tempfile::tempdir().map_err(BenchError::io("temporary directory"))?;
    std::fs::write(dir.path().join("job.inp"), deck).map_err(BenchError::io("job.inp"))?;
    let Some(run) = run_ccx(dir.path(), 2)? else {
        return Ok(None);
    };
    if let Some(why) = run.failure {
        return Err(BenchError::External {
            program: "ccx".into(),
            detail: why,
        });
    }
    let ccx_hz: Vec<f64> = run.eigenvalues.iter().map(|e| e.frequency_hz).collect();
    let rest = BladeFeModel::solve(model, &SolveOptions::sweep(&[0.0], n_modes))?;
    let rotorfe_hz = rest[0].frequencies_hz();
    if ccx_hz.len() < rotorfe_hz.len() {
        return Err(BenchError::Parse {
            what: "ccx .dat file".into(),
            detail: format!("{} of {} eigenvalues", ccx_hz.len(), rotorfe_hz.len()),
        });
    }
    let max_gap = rotorfe_hz
        .iter()
        .zip(&ccx_hz)
        .map(|(a, c)| (a / c - 1.0).abs())
        .fold(0.0, f64::max);
    Ok(Some(DeckCheck {
        mesh: mesh.into(),
        point_masses: masses.len(),
        rotorfe_hz,
        ccx_hz,
        max_gap,
    }))
}
