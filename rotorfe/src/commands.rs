//! The command implementations behind the CLI.

use std::path::{Path, PathBuf};

use section::SectionProperties;

use crate::cli::{Cli, Command, ControlOptions, SolverArg};
use crate::config::{BO105_TOML, BladeConfig};
use crate::control_study::{self, ControlChoice, ControllerKind};
use crate::error::RotorfeError;
use crate::modes_json::ModesDocument;
use crate::output::{write_atomic, write_json};
use crate::progress::Progress;
use crate::{fe_study, study};

/// Writes a line to stdout; a closed pipe (`rotorfe ... | head`) ends the output quietly
/// instead of panicking.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

/// Like [`say!`] without the newline.
macro_rules! say_raw {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stdout(), $($arg)*);
    }};
}

/// Prints a value as pretty JSON on stdout.
fn print_json<T: serde::Serialize>(value: &T) -> Result<(), RotorfeError> {
    let text =
        serde_json::to_string_pretty(value).map_err(|e| RotorfeError::Output(e.to_string()))?;
    say!("{text}");
    Ok(())
}

/// Prints `value` as JSON with `--json`, otherwise the human-readable `table`.
fn emit<T: serde::Serialize>(
    json: bool,
    value: &T,
    table: impl FnOnce() -> String,
) -> Result<(), RotorfeError> {
    if json {
        print_json(value)
    } else {
        say_raw!("{}", table());
        Ok(())
    }
}

/// Runs one parsed command line.
pub fn run(cli: Cli) -> Result<(), RotorfeError> {
    let progress = Progress::new(cli.quiet);
    match cli.command {
        Command::Init { out, force } => init(&out, force),
        Command::Section { config, json } => section(config.config.as_deref(), json),
        Command::Modes {
            solver,
            config,
            beam,
            omega,
            nmodes,
            mesh,
            vtk,
            json,
        } => match solver {
            SolverArg::Galerkin => {
                if vtk.is_some() {
                    return Err(RotorfeError::Argument {
                        name: "--vtk".into(),
                        message: "VTK output needs the FE solver (--solver fe)".into(),
                    });
                }
                modes_galerkin(config.config.as_deref(), beam, omega, nmodes, json)
            }
            SolverArg::Fe => {
                if beam.is_some() {
                    return Err(RotorfeError::Argument {
                            name: "--beam".into(),
                            message: "beam properties feed the Galerkin solver only; the FE model is built from the section".into(),
                        });
                }
                modes_fe(
                    config.config.as_deref(),
                    &mesh,
                    omega,
                    nmodes,
                    vtk.as_deref(),
                    json,
                    &progress,
                )
            }
        },
        Command::Run { config, out, mesh } => {
            let cfg = BladeConfig::load(config.config.as_deref())?;
            let (choice, _, element) = fe_choice(&cfg, &mesh)?;
            let files = crate::run::run(
                &cfg,
                &crate::run::RunOptions {
                    out: out.clone(),
                    mesh: choice,
                    element,
                },
                &progress,
            )?;
            eprintln!(
                "wrote {} files into {} (see report.md)",
                files.len(),
                out.display()
            );
            Ok(())
        }
        Command::Campbell {
            solver,
            config,
            omega_max,
            steps,
            nmodes,
            mesh,
            out,
            json,
        } => campbell_command(
            solver,
            config.config.as_deref(),
            omega_max,
            steps,
            nmodes,
            &mesh,
            out.as_deref(),
            json,
            &progress,
        ),
        Command::Convergence {
            config,
            levels,
            element,
            out,
            json,
        } => convergence_command(
            config.config.as_deref(),
            &levels,
            element,
            out.as_deref(),
            json,
            &progress,
        ),
        Command::Export {
            config,
            format,
            out,
            mesh,
            omega,
            nmodes,
        } => export_command(config.config.as_deref(), format, &out, &mesh, omega, nmodes),
        Command::Compare {
            config,
            omega,
            mesh,
            json,
        } => compare_command(config.config.as_deref(), omega, &mesh, json, &progress),
        Command::Control {
            options,
            q,
            controller,
        } => control_command(&options, q, controller),
        Command::Qsweep {
            options,
            q_min,
            q_max,
            points,
        } => qsweep_command(&options, q_min, q_max, points),
    }
}

/// The modal model a control study runs on: a `--modal` file (with its generalized forces), or
/// the Galerkin modes of the configured blade at its rotor speed. Also returns the lift arm
/// about the elastic axis for eq. 87.
pub fn control_model(
    cfg: &BladeConfig,
    options: &ControlOptions,
) -> Result<(control::ModalModel, Option<Vec<f64>>, f64), RotorfeError> {
    if let Some(path) = &options.modal {
        let mut file = control::modal_file::read_modal_file(path)?;
        if file.model.rotor_speed_rad_s == 0.0 {
            // Per-rev excitations need the rotor speed: a file that does not give one runs at
            // the configured speed.
            file.model.rotor_speed_rad_s = cfg.blade.rotor_speed_rad_s;
        }
        let forces = file.all_generalized_forces();
        if forces.is_none() && file.model.span_m.is_empty() {
            // Without shapes the loads cannot come from strip theory: say which mode lacks a force.
            file.disturbance_channel()?;
        }
        return Ok((file.model, forces, 0.0));
    }
    let a = study::section_analysis(cfg)?;
    let beam = study::blade_beam(cfg, &a)?;
    let (_, model) =
        study::galerkin_modes(cfg, &beam, cfg.blade.rotor_speed_rad_s, cfg.galerkin.modes)?;
    let arm = control_study::lift_arm_m(study::beam_section(cfg, &a).shear_center_y);
    Ok((model, None, arm))
}

/// `rotorfe control`.
pub fn control_command(
    options: &ControlOptions,
    q: Option<f64>,
    controller: ControllerKind,
) -> Result<(), RotorfeError> {
    let cfg = BladeConfig::load(options.config.config.as_deref())?;
    let (model, forces, arm) = control_model(&cfg, options)?;
    let choice = ControlChoice {
        flight: options.flight,
        excitation: options.excitation,
        controller,
        q: q.unwrap_or(cfg.control.q),
        paper_form: options.paper_form || cfg.control.input == "paper",
        azimuth_harmonic: options.azimuth_harmonic,
    };
    let spec = control_study::case_spec(&cfg, &choice, arm)?;
    let outcome = control_study::run_case(&model, &spec, forces.as_deref())?;
    // The result's fields (gain, closed_loop_poles, flap, lag, torsion, control_effort) at the
    // top level, with the case description beside them.
    let mut doc =
        serde_json::to_value(&outcome.result).map_err(|e| RotorfeError::Output(e.to_string()))?;
    if let Some(obj) = doc.as_object_mut() {
        obj.insert("flight".into(), serde_json::json!(choice.flight));
        obj.insert("excitation".into(), serde_json::json!(choice.excitation));
        obj.insert("q".into(), serde_json::json!(choice.q));
        obj.insert("r".into(), serde_json::json!(cfg.control.r));
        obj.insert(
            "input_convention".into(),
            serde_json::json!(if choice.paper_form {
                "paper"
            } else {
                "physical"
            }),
        );
        obj.insert("modal_source".into(), serde_json::json!(model.source));
    }
    if let Some(dir) = &options.out {
        write_json(&dir.join("control.json"), &doc)?;
        let stem = format!(
            "control_{}_{}_{}",
            choice.flight.name(),
            choice.excitation.name(),
            outcome.result.controller
        );
        let title = format!(
            "{} {}, {}, Q = {} I",
            choice.flight.name(),
            choice.excitation.name(),
            outcome.result.controller,
            choice.q
        );
        control_study::plot_case(
            dir,
            &stem,
            &title,
            &outcome.uncontrolled,
            &outcome.controlled,
            choice.excitation.plot_window_s(),
        )?;
    }
    if options.json {
        print_json(&doc)?;
    } else {
        let r = &outcome.result;
        say!(
            "{} in {} flight, {} excitation, Q = {} I, R = {} I",
            r.controller,
            choice.flight.name(),
            choice.excitation.name(),
            choice.q,
            cfg.control.r
        );
        say!(
            "{:<8} {:>14} {:>14} {:>10}",
            "output",
            "uncontrolled",
            "controlled",
            "reduction"
        );
        for (name, d) in [("flap", &r.flap), ("lag", &r.lag), ("torsion", &r.torsion)] {
            say!(
                "{name:<8} {:>14.4e} {:>14.4e} {:>9.1}%",
                d.uncontrolled_peak,
                d.controlled_peak,
                d.reduction_pct
            );
        }
    }
    Ok(())
}

/// `rotorfe qsweep`.
pub fn qsweep_command(
    options: &ControlOptions,
    q_min: Option<f64>,
    q_max: Option<f64>,
    points: Option<usize>,
) -> Result<(), RotorfeError> {
    let cfg = BladeConfig::load(options.config.config.as_deref())?;
    let (model, forces, arm) = control_model(&cfg, options)?;
    let choice = ControlChoice {
        flight: options.flight,
        excitation: options.excitation,
        controller: ControllerKind::Lqr,
        q: cfg.control.q,
        paper_form: options.paper_form || cfg.control.input == "paper",
        azimuth_harmonic: options.azimuth_harmonic,
    };
    let spec = control_study::case_spec(&cfg, &choice, arm)?;
    let sweep = control_study::q_sweep(
        &model,
        &spec,
        forces.as_deref(),
        q_min.unwrap_or(cfg.control.sweep_q_min),
        q_max.unwrap_or(cfg.control.sweep_q_max),
        points.unwrap_or(cfg.control.sweep_points),
        cfg.control.r,
    )?;
    if let Some(dir) = &options.out {
        write_json(&dir.join("qsweep.json"), &sweep)?;
        control_study::plot_sweep(dir, "qsweep", &sweep)?;
    }
    if options.json {
        print_json(&sweep)?;
    } else {
        say!("Q sweep, excitation at {:.3} rad/s", sweep.omega_rad_s);
        say!(
            "{:<10} {:>12} {:>12} {:>12}",
            "output",
            "q at 60%",
            "q at 90%",
            "saturation"
        );
        let f = |v: Option<f64>| v.map(|x| format!("{x:.3e}")).unwrap_or_else(|| "-".into());
        for (i, name) in sweep.outputs.iter().enumerate() {
            say!(
                "{name:<10} {:>12} {:>12} {:>12}",
                f(sweep.q_at_60pct[i]),
                f(sweep.q_at_90pct[i]),
                f(sweep.saturation_q[i])
            );
        }
    }
    Ok(())
}

/// `rotorfe init`: writes the embedded Bo 105 configuration for editing.
pub fn init(out: &Path, force: bool) -> Result<(), RotorfeError> {
    if out.exists() && !force {
        return Err(RotorfeError::Argument {
            name: "--out".into(),
            message: format!("{} exists; pass --force to overwrite it", out.display()),
        });
    }
    write_atomic(out, BO105_TOML.as_bytes())?;
    eprintln!("wrote {}", out.display());
    Ok(())
}

/// `rotorfe section`: both section analyses as JSON or a side-by-side table.
pub fn section(config: Option<&Path>, json: bool) -> Result<(), RotorfeError> {
    let cfg = BladeConfig::load(config)?;
    let a = study::section_analysis(&cfg)?;
    if json {
        let doc = serde_json::json!({ "paper": a.paper, "exact": a.exact });
        print_json(&doc)?;
    } else {
        say_raw!("{}", section_table(&a.paper, &a.exact));
    }
    Ok(())
}

/// A side-by-side table of two property sets (paper method, exact method).
pub fn section_table(paper: &SectionProperties, exact: &SectionProperties) -> String {
    let rows: [(&str, &str, f64, f64); 17] = [
        (
            "mass_per_length",
            "kg/m",
            paper.mass_per_length,
            exact.mass_per_length,
        ),
        ("ea", "N", paper.ea, exact.ea),
        ("ei_flap", "N m^2", paper.ei_flap, exact.ei_flap),
        ("ei_lag", "N m^2", paper.ei_lag, exact.ei_lag),
        ("ei_product", "N m^2", paper.ei_product, exact.ei_product),
        ("gj", "N m^2", paper.gj, exact.gj),
        ("e", "m", paper.e, exact.e),
        ("k_m1", "m", paper.k_m1, exact.k_m1),
        ("k_m2", "m", paper.k_m2, exact.k_m2),
        (
            "tension_center_y",
            "m",
            paper.tension_center_y,
            exact.tension_center_y,
        ),
        (
            "tension_center_z",
            "m",
            paper.tension_center_z,
            exact.tension_center_z,
        ),
        (
            "mass_center_y",
            "m",
            paper.mass_center_y,
            exact.mass_center_y,
        ),
        (
            "mass_center_z",
            "m",
            paper.mass_center_z,
            exact.mass_center_z,
        ),
        (
            "shear_center_y",
            "m",
            paper.shear_center_y,
            exact.shear_center_y,
        ),
        (
            "shear_center_z",
            "m",
            paper.shear_center_z,
            exact.shear_center_z,
        ),
        ("e_shell", "Pa", paper.e_shell, exact.e_shell),
        ("g_shell", "Pa", paper.g_shell, exact.g_shell),
    ];
    let mut s = format!(
        "{:<18} {:>6} {:>14} {:>14} {:>9}\n",
        "property", "unit", "paper", "exact", "diff %"
    );
    for (name, unit, p, e) in rows {
        let diff = if e.abs() > 1e-12 * p.abs().max(1e-300) {
            100.0 * (p - e) / e.abs()
        } else {
            f64::NAN
        };
        s.push_str(&format!(
            "{name:<18} {unit:>6} {p:>14.6e} {e:>14.6e} {diff:>9.2}\n"
        ));
    }
    s
}

/// `rotorfe modes --solver galerkin`.
pub fn modes_galerkin(
    config: Option<&Path>,
    beam_file: Option<PathBuf>,
    omega: f64,
    nmodes: Option<usize>,
    json: bool,
) -> Result<(), RotorfeError> {
    check_omega(omega)?;
    let cfg = BladeConfig::load(config)?;
    let n = check_nmodes(nmodes.unwrap_or(cfg.galerkin.modes))?;
    let beam = match beam_file {
        Some(p) => galerkin::Beam::from_toml_file(&p)
            .map_err(|e| RotorfeError::Config(format!("{}: {e}", p.display())))?,
        None => {
            let a = study::section_analysis(&cfg)?;
            study::blade_beam(&cfg, &a)?
        }
    };
    let (_, model) = study::galerkin_modes(&cfg, &beam, omega, n)?;
    let doc = ModesDocument::from_modal("galerkin", &model);
    emit(json, &doc, || doc.table())?;
    Ok(())
}

/// The FE mesh choice and element from the command line, falling back to the configuration.
pub fn fe_choice(
    cfg: &BladeConfig,
    mesh: &crate::cli::MeshOptions,
) -> Result<(fe_study::MeshChoice, fe_core::element::ElementKind, String), RotorfeError> {
    use crate::cli::{ElementArg, MeshArg};
    let choice = match (&mesh.divisions, mesh.elements, mesh.mesh) {
        (Some(d), _, _) => fe_study::MeshChoice::Divisions(fe_study::parse_divisions(d)?),
        (None, Some(n), _) => fe_study::MeshChoice::Elements(n),
        (None, None, Some(p)) => fe_study::MeshChoice::Preset(match p {
            MeshArg::Coarse => fe_mesh::MeshPreset::Coarse,
            MeshArg::Medium => fe_mesh::MeshPreset::Medium,
            MeshArg::Fine => fe_mesh::MeshPreset::Fine,
            MeshArg::Paper => fe_mesh::MeshPreset::Paper,
        }),
        (None, None, None) => fe_study::MeshChoice::from_name(&cfg.fe.mesh)?,
    };
    let name = match mesh.element {
        Some(ElementArg::C3d8r) => "c3d8r",
        Some(ElementArg::C3d8i) => "c3d8i",
        Some(ElementArg::C3d8) => "c3d8",
        None => cfg.fe.element.as_str(),
    }
    .to_string();
    let kind = fe_study::element_kind(&name, cfg.fe.hourglass_scaling)?;
    Ok((choice, kind, name))
}

/// The `modes --json` document of an FE solution (DESIGN.md §6 plus mesh, timings, the Sturm
/// check, the prestress and the spanwise shapes).
pub fn fe_document(sol: &fe_study::FeSolution) -> ModesDocument {
    let mut doc = ModesDocument::from_modal("fe", &sol.modal);
    doc.mesh = Some(crate::modes_json::MeshInfo {
        elements: sol.blade.mesh.n_elements(),
        nodes: sol.blade.mesh.n_nodes(),
        dofs: sol.dofs,
        element_type: sol.element_type.clone(),
        divisions: Some(sol.divisions),
    });
    doc.timings_s = Some(sol.timings);
    doc.sturm = Some(serde_json::json!({
        "solver": sol.solver,
        "prestress": sol.prestress,
    }));
    doc.shapes = Some(serde_json::json!({
        "x_from_root_m": sol.modal.span_m,
        "modes": sol.modal.modes.iter().map(|m| serde_json::json!({
            "w": m.shape.w, "v": m.shape.v, "theta": m.shape.theta,
        })).collect::<Vec<_>>(),
    }));
    doc
}

/// Writes every FE mode as a nodal vector field of one `.vtu` file (atomically).
pub fn write_modes_vtu(path: &Path, sol: &fe_study::FeSolution) -> Result<(), RotorfeError> {
    let fields = fe_mesh::vtk::VtuFields {
        point_vectors: sol
            .modal
            .modes
            .iter()
            .zip(&sol.shapes)
            .enumerate()
            .map(|(i, (m, s))| {
                (
                    fe_mesh::vtk::mode_field_name(i + 1, m.frequency_hz()),
                    s.clone(),
                )
            })
            .collect(),
        point_scalars: Vec::new(),
        cell_scalars: Vec::new(),
    };
    crate::output::produce_atomic(path, |tmp| {
        Ok(fe_mesh::vtk::write_vtu(tmp, &sol.blade.mesh, &fields)?)
    })
}

/// `rotorfe campbell`.
#[allow(clippy::too_many_arguments)]
pub fn campbell_command(
    solver: SolverArg,
    config: Option<&Path>,
    omega_max: Option<f64>,
    steps: usize,
    nmodes: usize,
    mesh: &crate::cli::MeshOptions,
    out: Option<&Path>,
    json: bool,
    progress: &Progress,
) -> Result<(), RotorfeError> {
    let cfg = BladeConfig::load(config)?;
    let w_max = omega_max.unwrap_or(1.2 * cfg.blade.rotor_speed_rad_s);
    if !(w_max.is_finite() && w_max > 0.0) {
        return Err(RotorfeError::Argument {
            name: "--omega-max".into(),
            message: format!("{w_max}: expected a rotor speed > 0 rad/s"),
        });
    }
    if steps == 0 {
        return Err(RotorfeError::Argument {
            name: "--steps".into(),
            message: "0: expected at least 1 interval".into(),
        });
    }
    let n = check_nmodes(nmodes)?;
    let speeds: Vec<f64> = (0..=steps)
        .map(|i| w_max * i as f64 / steps as f64)
        .collect();
    // Solve for more modes than are tracked, so that a curve rising past others stays in view.
    let n_solve = n + (n / 2).max(4);
    let a = study::section_analysis(&cfg)?;
    let props = *study::beam_section(&cfg, &a);
    let models: Vec<control::ModalModel> = match solver {
        SolverArg::Galerkin => {
            let beam = study::blade_beam(&cfg, &a)?;
            speeds
                .iter()
                .map(|&w| study::galerkin_modes(&cfg, &beam, w, n_solve).map(|(_, m)| m))
                .collect::<Result<_, _>>()?
        }
        SolverArg::Fe => {
            let (choice, kind, name) = fe_choice(&cfg, mesh)?;
            let request = fe_study::FeRequest {
                mesh: choice,
                element: kind,
                element_name: &name,
                omega: 0.0,
                n_modes: n,
            };
            fe_study::fe_sweep(&cfg, &request, &speeds, &props, progress)?
                .into_iter()
                .map(|s| s.modal)
                .collect()
        }
    };
    let solver_name = if solver == SolverArg::Fe {
        "fe"
    } else {
        "galerkin"
    };
    let diagram = crate::campbell::track(solver_name, &models, n, cfg.section.chord)?;
    if let Some(dir) = out {
        write_json(&dir.join(format!("campbell_{solver_name}.json")), &diagram)?;
        diagram.plot(dir, &format!("campbell_{solver_name}"))?;
    }
    emit(json, &diagram, || diagram.table())?;
    Ok(())
}

/// `rotorfe convergence`.
pub fn convergence_command(
    config: Option<&Path>,
    levels: &[String],
    element: Option<crate::cli::ElementArg>,
    out: Option<&Path>,
    json: bool,
    progress: &Progress,
) -> Result<(), RotorfeError> {
    let cfg = BladeConfig::load(config)?;
    let mut parsed = Vec::new();
    for l in levels {
        let choice = match l.parse::<usize>() {
            Ok(n) => fe_study::MeshChoice::Elements(n),
            Err(_) if l.contains('x') => {
                fe_study::MeshChoice::Divisions(fe_study::parse_divisions(&l.replace('x', ","))?)
            }
            Err(_) => fe_study::MeshChoice::from_name(l).map_err(|_| RotorfeError::Argument {
                name: "--levels".into(),
                message: format!(
                    "\"{l}\": expected coarse, medium, fine, paper, an element count or \
                     divisions CONTOURxCORExSPAN"
                ),
            })?,
        };
        parsed.push((l.clone(), choice));
    }
    let mesh = crate::cli::MeshOptions {
        mesh: None,
        elements: None,
        divisions: None,
        element,
    };
    let (_, kind, name) = fe_choice(&cfg, &mesh)?;
    let a = study::section_analysis(&cfg)?;
    let conv = crate::convergence::run(
        &cfg,
        &parsed,
        kind,
        &name,
        study::beam_section(&cfg, &a),
        progress,
    )?;
    if let Some(dir) = out {
        write_json(&dir.join("convergence.json"), &conv)?;
        conv.plot(dir)?;
    }
    emit(json, &conv, || conv.table())?;
    Ok(())
}

/// `rotorfe export`.
pub fn export_command(
    config: Option<&Path>,
    format: crate::cli::ExportFormat,
    out: &Path,
    mesh: &crate::cli::MeshOptions,
    omega: f64,
    nmodes: usize,
) -> Result<(), RotorfeError> {
    use crate::cli::ExportFormat;
    check_omega(omega)?;
    check_nmodes(nmodes)?;
    let cfg = BladeConfig::load(config)?;
    let (choice, kind, name) = fe_choice(&cfg, mesh)?;
    let spec = fe_study::blade_mesh_spec(&cfg, choice)?;
    let blade = fe_mesh::mesh_blade(&spec)?;
    match format {
        ExportFormat::Vtk => {
            crate::output::produce_atomic(out, |tmp| {
                Ok(fe_mesh::vtk::write_vtu(
                    tmp,
                    &blade.mesh,
                    &fe_mesh::vtk::VtuFields::default(),
                )?)
            })?;
        }
        ExportFormat::Inp => {
            let materials = fe_study::material_constants(&cfg, &blade.mesh.material_names)?;
            let options = fe_mesh::inp::InpOptions {
                heading: format!("rotorfe Bo 105 blade, {} elements", blade.mesh.n_elements()),
                element_type: match name.as_str() {
                    "c3d8i" => fe_mesh::inp::InpElementType::C3D8I,
                    "c3d8" => fe_mesh::inp::InpElementType::C3D8,
                    _ => fe_mesh::inp::InpElementType::C3D8R,
                },
                clamped_node_set: "root".into(),
                n_modes: nmodes,
            };
            let text = fe_mesh::inp::inp_string(&blade.mesh, &materials, &options)?;
            write_atomic(out, text.as_bytes())?;
        }
        ExportFormat::Mtx => {
            let mats = fe_study::materials(&cfg, &blade.mesh.material_names)?;
            let dofs = fe_core::dofs::DofMap::from_mesh(&blade.mesh, &["root"])?;
            let asm = fe_core::assembly::Assembler::new(&blade.mesh, &mats, kind, dofs)?;
            let mut k = asm.assemble_stiffness()?;
            let m = asm.assemble_mass(fe_core::element::MassKind::Consistent)?;
            // Rotating: K is K + K_sigma - Omega^2 M_Omega and the skew-symmetric Coriolis
            // matrix G is written beside it (it does not enter the real-mode problem).
            let mut coriolis = None;
            if omega > 0.0 {
                let axis = fe_core::rotating::SpinAxis::default();
                let state =
                    fe_core::rotating::RotatingState::stress_stiffened(&asm, &k, axis, omega)?;
                k = state.rotating_stiffness(&k)?;
                coriolis = Some(fe_core::rotating::assemble_coriolis(&asm, &axis, omega)?);
            }
            let stem = out.to_string_lossy().into_owned();
            let mut outputs = vec![
                ("K", &k, fe_mesh::mtx::MtxSymmetry::SymmetricLower),
                ("M", &m, fe_mesh::mtx::MtxSymmetry::SymmetricLower),
            ];
            if let Some(g) = &coriolis {
                outputs.push(("G", g, fe_mesh::mtx::MtxSymmetry::General));
            }
            for (tag, a, symmetry) in outputs {
                let path = PathBuf::from(format!("{stem}_{tag}.mtx"));
                let (sym, values) = (a.symbolic(), a.val());
                let csc = fe_mesh::mtx::CscRef {
                    nrows: a.nrows(),
                    ncols: a.ncols(),
                    col_ptr: sym.col_ptr(),
                    row_idx: sym.row_idx(),
                    values,
                };
                crate::output::produce_atomic(&path, |tmp| {
                    Ok(fe_mesh::mtx::write_mtx(tmp, csc, symmetry)?)
                })?;
            }
        }
    }
    let d = &spec.divisions;
    eprintln!(
        "wrote {} ({} elements; divisions: contour {}, core {}, span {}, shell layers {})",
        out.display(),
        blade.mesh.n_elements(),
        d.contour,
        d.core_thickness,
        d.span,
        d.shell_layers
    );
    Ok(())
}

/// `rotorfe compare`.
pub fn compare_command(
    config: Option<&Path>,
    omega: Option<f64>,
    mesh: &crate::cli::MeshOptions,
    json: bool,
    progress: &Progress,
) -> Result<(), RotorfeError> {
    let cfg = BladeConfig::load(config)?;
    let speeds = match omega {
        Some(w) => {
            check_omega(w)?;
            vec![w]
        }
        None => vec![0.0, cfg.blade.rotor_speed_rad_s],
    };
    let (choice, kind, name) = fe_choice(&cfg, mesh)?;
    let a = study::section_analysis(&cfg)?;
    let props = *study::beam_section(&cfg, &a);
    let beam = study::blade_beam(&cfg, &a)?;
    let mut out = Vec::new();
    for w in speeds {
        let (gsol, gmodel) = study::galerkin_modes(&cfg, &beam, w, cfg.galerkin.modes)?;
        let request = fe_study::FeRequest {
            mesh: choice,
            element: kind,
            element_name: &name,
            omega: w,
            n_modes: cfg.fe.modes,
        };
        let fe = fe_study::fe_modes(&cfg, &request, &props, progress)?;
        out.push(crate::compare::compare(
            &fe.modal,
            &gsol,
            &gmodel,
            cfg.section.chord,
        ));
    }
    if json {
        print_json(&out)?;
    } else {
        for c in &out {
            say!("{}", c.table());
        }
    }
    Ok(())
}

/// `rotorfe modes --solver fe`.
pub fn modes_fe(
    config: Option<&Path>,
    mesh: &crate::cli::MeshOptions,
    omega: f64,
    nmodes: Option<usize>,
    vtk: Option<&Path>,
    json: bool,
    progress: &Progress,
) -> Result<(), RotorfeError> {
    check_omega(omega)?;
    let cfg = BladeConfig::load(config)?;
    let n = check_nmodes(nmodes.unwrap_or(cfg.fe.modes))?;
    let (choice, kind, name) = fe_choice(&cfg, mesh)?;
    let a = study::section_analysis(&cfg)?;
    let request = fe_study::FeRequest {
        mesh: choice,
        element: kind,
        element_name: &name,
        omega,
        n_modes: n,
    };
    let sol = fe_study::fe_modes(&cfg, &request, study::beam_section(&cfg, &a), progress)?;
    if let Some(p) = vtk {
        write_modes_vtu(p, &sol)?;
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

fn check_omega(omega: f64) -> Result<(), RotorfeError> {
    if omega.is_finite() && omega >= 0.0 {
        Ok(())
    } else {
        Err(RotorfeError::Argument {
            name: "--omega".into(),
            message: format!("{omega}: expected a rotor speed >= 0 rad/s"),
        })
    }
}

fn check_nmodes(n: usize) -> Result<usize, RotorfeError> {
    if n >= 1 {
        Ok(n)
    } else {
        Err(RotorfeError::Argument {
            name: "--nmodes".into(),
            message: "0: expected at least 1 mode".into(),
        })
    }
}
