//! The 3D finite-element blade model (paper §2.2.4): mesh from the section geometry, materials
//! from the laminate, assembly, the rotating prestress, shift-invert Lanczos, and the beam-like
//! reading of each mode (DESIGN.md §3, §5).

use std::time::Instant;

use control::{ModalModel, Mode, Participation, ShapeValues, SpanwiseShape};
use fe_core::assembly::Assembler;
use fe_core::dofs::DofMap;
use fe_core::element::ElementKind;
use fe_core::element::c3d8r::HourglassControl;
use fe_core::element::mass::MassKind;
use fe_core::material::{Isotropic, Material, Orthotropic};
use fe_core::rotating::{RotatingState, SpinAxis};
use fe_eigen::{LanczosOptions, Ordering};
use fe_mesh::inp::{Elastic, InpMaterial};
use fe_mesh::{BladeMesh, BladeMeshSpec, MeshDivisions, MeshPreset};
use section::SectionProperties;
use serde::Serialize;

use std::sync::Arc;

use crate::config::BladeConfig;
use crate::error::RotorfeError;
use crate::modes_json::Timings;
use crate::progress::Progress;
use crate::spanwise::{BeamMotion, SpanStations, beam_motion};

/// Mesh size: a preset or a target element count.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MeshChoice {
    /// One of the presets (`coarse`, `medium`, `fine`, `paper`).
    Preset(MeshPreset),
    /// About this many elements, with balanced divisions.
    Elements(usize),
    /// Explicit divisions.
    Divisions(MeshDivisions),
}

/// Parses `CONTOUR,CORE,SPAN` (e.g. `120,6,300`) into divisions with one shell layer and a
/// uniform span; the mesher validates the values themselves.
pub fn parse_divisions(text: &str) -> Result<MeshDivisions, RotorfeError> {
    let bad = || RotorfeError::Argument {
        name: "--divisions".into(),
        message: format!(
            "got \"{text}\"; expected three positive integers CONTOUR,CORE,SPAN, e.g. 120,6,300"
        ),
    };
    let parts: Vec<usize> = text
        .split(',')
        .map(|p| p.trim().parse::<usize>().map_err(|_| bad()))
        .collect::<Result<_, _>>()?;
    match parts[..] {
        [contour, core_thickness, span] if contour > 0 && core_thickness > 0 && span > 0 => {
            Ok(MeshDivisions {
                shell_layers: 1,
                contour,
                core_thickness,
                span,
                span_grading: 1.0,
            })
        }
        _ => Err(bad()),
    }
}

impl MeshChoice {
    /// From the configuration's `fe.mesh` name.
    pub fn from_name(name: &str) -> Result<Self, RotorfeError> {
        let preset = match name {
            "coarse" => MeshPreset::Coarse,
            "medium" => MeshPreset::Medium,
            "fine" => MeshPreset::Fine,
            "paper" => MeshPreset::Paper,
            other => {
                return Err(RotorfeError::Config(format!(
                    "fe.mesh = \"{other}\": expected coarse, medium, fine or paper"
                )));
            }
        };
        Ok(Self::Preset(preset))
    }
}

/// The element formulation from its name (`c3d8r`, `c3d8i`, `c3d8`) and the C3D8R hourglass
/// scaling (stiffness form, k = s·G·Σb²/V, the Abaqus default s = 0.005).
pub fn element_kind(name: &str, hourglass_scaling: f64) -> Result<ElementKind, RotorfeError> {
    match name {
        "c3d8r" => Ok(ElementKind::C3D8R(HourglassControl {
            scaling: hourglass_scaling,
            ..HourglassControl::default()
        })),
        "c3d8i" => Ok(ElementKind::C3D8I),
        "c3d8" => Ok(ElementKind::C3D8),
        other => Err(RotorfeError::Config(format!(
            "element \"{other}\": expected c3d8r, c3d8i or c3d8"
        ))),
    }
}

/// The blade mesh specification from the configuration (profile from the section's airfoil).
pub fn blade_mesh_spec(
    cfg: &BladeConfig,
    choice: MeshChoice,
) -> Result<BladeMeshSpec, RotorfeError> {
    let foil = cfg.section.airfoil()?;
    let mut spec = BladeMeshSpec {
        upper: foil.upper(),
        lower: foil.lower(),
        chord: cfg.section.chord,
        reference_chord_fraction: cfg.section.reference_chord_fraction,
        shell_thickness: cfg.section.shell.thickness,
        length: cfg.blade.length_m,
        root_offset: cfg.blade.root_offset_m,
        twist_deg: cfg.blade.pretwist_deg,
        core_split_chord_fraction: cfg.section.core.split_chord_fraction,
        trailing_edge_cut_thickness: None,
        divisions: MeshDivisions {
            shell_layers: 1,
            contour: 40,
            core_thickness: 3,
            span: 40,
            span_grading: 1.0,
        },
    };
    spec.divisions = match choice {
        MeshChoice::Preset(p) => p.divisions(&spec)?,
        MeshChoice::Elements(n) => fe_mesh::blade::divisions_for_target(&spec, n)?,
        MeshChoice::Divisions(d) => d,
    };
    Ok(spec)
}

/// The material constants of each mesh material (`shell`, `rohacell`, `honeycomb`), in the
/// form the `.inp` writer takes and from which the FE materials are built, so that the exported
/// model and rotorfe's own are the same.
///
/// The shell is the laminate homogenized (DESIGN.md §4, issue 3): in-plane constants from the
/// laminate's A matrix (1 = span, 2 = contour tangent), transverse E3 = ply E2,
/// G13 = G23 = ply G12, ν13 = ν23 = ply ν12. The cores are isotropic with the configured
/// Poisson ratio.
pub fn material_constants(
    cfg: &BladeConfig,
    names: &[String],
) -> Result<Vec<InpMaterial>, RotorfeError> {
    let lam = cfg.section.laminate()?;
    let c = lam.in_plane_constants();
    let ply = cfg.section.shell.material;
    let core = &cfg.section.core;
    names
        .iter()
        .map(|name| {
            let (density, elastic) = match name.as_str() {
                "shell" => (
                    lam.density(),
                    Elastic::EngineeringConstants {
                        e1: c.ex,
                        e2: c.ey,
                        e3: ply.e2,
                        nu12: c.nu_xy,
                        nu13: ply.nu12,
                        nu23: ply.nu12,
                        g12: c.gxy,
                        g13: ply.g12,
                        g23: ply.g12,
                    },
                ),
                "rohacell" => (
                    core.rohacell.density,
                    Elastic::Isotropic {
                        e: core.rohacell.modulus,
                        nu: core.poisson,
                    },
                ),
                "honeycomb" => (
                    core.honeycomb.density,
                    Elastic::Isotropic {
                        e: core.honeycomb.modulus,
                        nu: core.poisson,
                    },
                ),
                other => {
                    return Err(RotorfeError::Config(format!(
                        "mesh material \"{other}\": expected shell, rohacell or honeycomb"
                    )));
                }
            };
            Ok(InpMaterial {
                name: name.clone(),
                density,
                elastic,
            })
        })
        .collect()
}

/// The FE materials, in the mesh's material order, from [`material_constants`].
pub fn materials(cfg: &BladeConfig, names: &[String]) -> Result<Vec<Material>, RotorfeError> {
    material_constants(cfg, names)?
        .into_iter()
        .map(|m| {
            Ok(match m.elastic {
                Elastic::Isotropic { e, nu } => {
                    Material::Isotropic(Isotropic::new(e, nu, m.density)?)
                }
                Elastic::EngineeringConstants {
                    e1,
                    e2,
                    e3,
                    nu12,
                    nu13,
                    nu23,
                    g12,
                    g13,
                    g23,
                } => Material::Orthotropic(Orthotropic::new(
                    e1, e2, e3, nu12, nu13, nu23, g12, g13, g23, m.density,
                )?),
            })
        })
        .collect()
}

/// The static state of the spinning blade, reported so that the prestress can be checked by
/// hand.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PrestressReport {
    /// Rotor speed, rad/s.
    pub omega_rad_s: f64,
    /// Mean displacement of the tip section (x, y, z), m.
    pub tip_displacement_m: [f64; 3],
    /// Root tension from the FE reaction, N.
    pub root_axial_force_n: f64,
    /// The beam estimate ∫ m Ω² r dr over the blade, N.
    pub root_axial_force_beam_n: f64,
    /// Modified-Newton updates of the stress-stiffened prestress.
    pub iterations: usize,
    /// Sparse factorizations the prestress needed.
    pub factorizations: usize,
    /// Relative change of the last update, ‖Δu‖/‖u‖.
    pub relative_change: f64,
}

/// The Sturm-sequence check and solver figures, for the JSON document.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SolverReport {
    /// Sturm check passed: no eigenvalue below the top of the band was missed.
    pub sturm_passed: bool,
    /// Eigenvalues below the check shift (negative pivots).
    pub sturm_count_below: usize,
    /// Eigenvalues found below it.
    pub sturm_found_below: usize,
    /// The check shift, (rad/s)².
    pub sturm_shift: f64,
    /// Largest true relative residual.
    pub max_residual: f64,
    /// Entries of the factor L.
    pub factor_nnz: usize,
    /// Fill-reducing ordering.
    pub ordering: String,
    /// Thick restarts.
    pub restarts: usize,
    /// Lanczos block size (right-hand sides per solve).
    pub block_size: usize,
    /// Krylov basis dimension.
    pub krylov_dim: usize,
    /// Block triangular solves with the factor.
    pub block_solves: usize,
    /// Seconds spent in those solves.
    pub solve_seconds: f64,
    /// Seconds of the numeric factorization at the Lanczos shift.
    pub factor_seconds: f64,
    /// Seconds of the Sturm-check factorization.
    pub sturm_seconds: f64,
    /// Floating-point operations of one numeric factorization.
    pub factor_flops: f64,
    /// Bytes of the numeric factor.
    pub factor_bytes: usize,
    /// Seconds of the fill-reducing ordering.
    pub ordering_seconds: f64,
    /// Seconds of the symbolic analysis (including the ordering).
    pub symbolic_seconds: f64,
}

/// Everything an FE modal solve produces.
#[derive(Debug, Clone)]
pub struct FeSolution {
    /// The mesh and its section, shared by every speed of a sweep.
    pub blade: Arc<BladeMesh>,
    /// Element formulation name.
    pub element_type: String,
    /// The divisions the mesh was built with.
    pub divisions: MeshDivisions,
    /// Free DOFs.
    pub dofs: usize,
    /// The modes as a modal model (FE modes mass-normalized, φᵀMφ = 1).
    pub modal: ModalModel,
    /// Nodal displacement of each mode (3 per node, clamped nodes zero).
    pub shapes: Vec<Vec<[f64; 3]>>,
    /// Beam-like motion of each mode along the span.
    pub motions: Vec<BeamMotion>,
    /// Prestress figures when rotating.
    pub prestress: Option<PrestressReport>,
    /// Solver figures.
    pub solver: SolverReport,
    /// Phase timings.
    pub timings: Timings,
}

/// What to solve: mesh, element, rotor speed and number of modes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FeRequest<'a> {
    /// Mesh size.
    pub mesh: MeshChoice,
    /// Element formulation.
    pub element: ElementKind,
    /// Its name (`c3d8r`, `c3d8i`, `c3d8`), for reports.
    pub element_name: &'a str,
    /// Rotor speed Ω, rad/s (0: non-rotating).
    pub omega: f64,
    /// Number of modes.
    pub n_modes: usize,
}

/// Solves the blade's FE modes for `request`.
///
/// `section` supplies the reference point for the beam reading (its shear centre), and the
/// mass per length and radii of gyration used to weigh the kinetic-energy participation.
pub fn fe_modes(
    cfg: &BladeConfig,
    request: &FeRequest<'_>,
    section: &SectionProperties,
    progress: &Progress,
) -> Result<FeSolution, RotorfeError> {
    let mut all = fe_sweep(cfg, request, &[request.omega], section, progress)?;
    all.pop()
        .ok_or_else(|| RotorfeError::Output("FE sweep returned no solution".into()))
}

/// Solves the blade's FE modes at each of `speeds` (rad/s; `request.omega` is not used): the
/// mesh, materials, K and M are built once and the symbolic factorization is reused for every
/// speed (Campbell sweeps).
pub fn fe_sweep(
    cfg: &BladeConfig,
    request: &FeRequest<'_>,
    speeds: &[f64],
    section: &SectionProperties,
    progress: &Progress,
) -> Result<Vec<FeSolution>, RotorfeError> {
    let FeRequest {
        mesh: choice,
        element,
        element_name,
        n_modes,
        ..
    } = *request;

    let pb = progress.spinner("meshing the blade");
    let t = Instant::now();
    let spec = blade_mesh_spec(cfg, choice)?;
    let blade = Arc::new(fe_mesh::mesh_blade(&spec)?);
    let mesh_seconds = t.elapsed().as_secs_f64();

    pb.set_message(format!(
        "assembling K and M ({} elements)",
        blade.mesh.n_elements()
    ));
    let t = Instant::now();
    let mats = materials(cfg, &blade.mesh.material_names)?;
    let dofs = DofMap::from_mesh(&blade.mesh, &["root"])?;
    let n_dofs = dofs.n_equations();
    let asm = Assembler::new(&blade.mesh, &mats, element, dofs)?;
    let k = asm.assemble_stiffness()?;
    let m = asm.assemble_mass(MassKind::Consistent)?;
    let assembly_seconds = t.elapsed().as_secs_f64();

    let mut out = Vec::with_capacity(speeds.len());
    let mut symbolic: Option<fe_eigen::PencilSymbolic> = None;
    let options = LanczosOptions {
        n_wanted: n_modes,
        block_size: cfg.fe.block_size,
        factor: fe_eigen::FactorOptions {
            ordering: Ordering::Metis,
            parallel_solve: cfg.fe.parallel_solve,
            ..Default::default()
        },
        ..Default::default()
    };
    // K and M move into the last speed's pencil instead of being copied (at the paper's mesh
    // each is about 1 GB); earlier speeds get copies.
    let mut k_store = Some(k);
    let mut m_store = Some(m);
    for (speed_index, &omega) in speeds.iter().enumerate() {
        let last_speed = speed_index + 1 == speeds.len();
        let released =
            || RotorfeError::Output("internal: K and M were released before the last speed".into());
        let t_speed = Instant::now();
        let mut timings = Timings {
            mesh: mesh_seconds,
            assembly: assembly_seconds,
            ..Timings::default()
        };
        // The rotating stiffness is a new matrix; at rest K itself is used (no copy: at the
        // paper's mesh K alone is about 1 GB).
        let (k_rot, prestress) = if omega > 0.0 {
            let k = k_store.as_ref().ok_or_else(released)?;
            pb.set_message(format!("centrifugal prestress, Omega = {omega:.2} rad/s"));
            let t = Instant::now();
            let state = RotatingState::stress_stiffened(&asm, k, SpinAxis::default(), omega)?;
            let k_rot = state.rotating_stiffness(k)?;
            let tip = state.mean_displacement(&blade.mesh.node_sets["tip"])?;
            let force = state.root_axial_force([1.0, 0.0, 0.0])?;
            let l = cfg.blade.length_m;
            let e1 = cfg.blade.root_offset_m;
            let beam_force = section.mass_per_length * omega * omega * (l * e1 + 0.5 * l * l);
            timings.prestress = t.elapsed().as_secs_f64();
            (
                Some(k_rot),
                Some(PrestressReport {
                    omega_rad_s: omega,
                    tip_displacement_m: tip,
                    root_axial_force_n: force,
                    root_axial_force_beam_n: beam_force,
                    iterations: state.prestress_iterations,
                    factorizations: state.prestress_factorizations,
                    relative_change: state.prestress_relative_change,
                }),
            )
        } else {
            (None, None)
        };
        pb.set_message(format!(
            "shift-invert Lanczos ({n_dofs} DOFs, {n_modes} modes, Omega = {omega:.2} rad/s)"
        ));
        let t = Instant::now();
        let (k_pencil, m_pencil) = if last_speed {
            let pair = (k_rot.or_else(|| k_store.take()), m_store.take());
            k_store = None;
            pair
        } else {
            (k_rot.or_else(|| k_store.clone()), m_store.clone())
        };
        let (Some(k_pencil), Some(m_pencil)) = (k_pencil, m_pencil) else {
            return Err(released());
        };
        let pencil = fe_eigen::SymmetricPencil::from_matrices(k_pencil, m_pencil)?;
        // The symbolic analysis (ordering and elimination tree) is computed once and reused for
        // every rotor speed: K + K_sigma - Omega^2 M_Omega shares the pattern of K.
        let reused = symbolic
            .as_ref()
            .map(|sym| fe_eigen::solve_pencil(&pencil, sym, &options));
        let sol = match reused {
            Some(Err(fe_eigen::EigenError::PatternMismatch { .. })) | None => {
                let sym = fe_eigen::PencilSymbolic::analyze(&pencil, &options.factor)?;
                let sol = fe_eigen::solve_pencil(&pencil, &sym, &options)?;
                symbolic = Some(sym);
                sol
            }
            Some(result) => result?,
        };
        let eigen_seconds = t.elapsed().as_secs_f64();
        timings.factorization = sol.stats.factor_seconds + sol.stats.sturm_seconds;
        timings.eigen = (eigen_seconds - timings.factorization).max(0.0);
        let stations = SpanStations::from_mesh(&blade.mesh, cfg.blade.root_offset_m);
        let reference = [section.shear_center_y, section.shear_center_z];
        let k_m2 = section.k_m() * section.k_m();
        let mut shapes = Vec::with_capacity(sol.values.len());
        let mut motions = Vec::with_capacity(sol.values.len());
        let mut modes = Vec::with_capacity(sol.values.len());
        for (j, &lambda) in sol.values.iter().enumerate() {
            let x: Vec<f64> = (0..sol.vectors.nrows())
                .map(|i| sol.vectors[(i, j)])
                .collect();
            let nodal = asm.dofs().expand(&x)?;
            let flat: Vec<f64> = nodal.iter().flat_map(|p| p.iter().copied()).collect();
            let mut motion = beam_motion(&blade.mesh, &stations, &flat, reference);
            // Sign convention: the largest tip component positive.
            let last = stations.x_from_root.len() - 1;
            let tip = [
                motion.w[last],
                motion.v[last],
                motion.theta[last] * cfg.section.chord,
                motion.u[last],
            ];
            let big = tip
                .iter()
                .copied()
                .fold(0.0f64, |a, b| if b.abs() > a.abs() { b } else { a });
            let sign = if big < 0.0 { -1.0 } else { 1.0 };
            if sign < 0.0 {
                for v in [
                    &mut motion.u,
                    &mut motion.v,
                    &mut motion.w,
                    &mut motion.theta,
                ] {
                    v.iter_mut().for_each(|a| *a = -*a);
                }
            }
            let energy = |f: &dyn Fn(usize) -> f64| trapezoid(&stations.x_from_root, f);
            let m_l = section.mass_per_length;
            let participation = Participation::from_energies(
                energy(&|i| m_l * motion.w[i] * motion.w[i]),
                energy(&|i| m_l * motion.v[i] * motion.v[i]),
                energy(&|i| m_l * k_m2 * motion.theta[i] * motion.theta[i]),
                energy(&|i| m_l * motion.u[i] * motion.u[i]),
            );
            let kind = participation.dominant_kind(0.5);
            modes.push(Mode {
                omega_rad_s: lambda.max(0.0).sqrt(),
                damping_ratio: cfg.damping.for_kind(kind),
                kind,
                order: 0,
                participation,
                tip: ShapeValues {
                    flap: motion.w[last],
                    lag: motion.v[last],
                    torsion: motion.theta[last],
                },
                shape: SpanwiseShape {
                    w: motion.w.clone(),
                    v: motion.v.clone(),
                    theta: motion.theta.clone(),
                },
            });
            shapes.push(nodal.iter().map(|p| p.map(|c| sign * c)).collect());
            motions.push(motion);
        }
        let mut modal = ModalModel {
            source: "fe".into(),
            rotor_speed_rad_s: omega,
            span_m: stations.x_from_root.clone(),
            modes,
        };
        modal.assign_orders();
        timings.total = t_speed.elapsed().as_secs_f64() + mesh_seconds + assembly_seconds;
        let solver = SolverReport {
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
            factor_flops: sol.factor_stats.flops,
            factor_bytes: sol.factor_stats.factor_bytes,
            ordering_seconds: sol.factor_stats.ordering_seconds,
            symbolic_seconds: sol.factor_stats.symbolic_seconds,
        };
        out.push(FeSolution {
            blade: Arc::clone(&blade),
            element_type: element_name.to_string(),
            divisions: spec.divisions,
            dofs: n_dofs,
            modal,
            shapes,
            motions,
            prestress,
            solver,
            timings,
        });
    }
    pb.finish_and_clear();
    Ok(out)
}

/// Trapezoidal rule of f(i) over the stations x.
fn trapezoid(x: &[f64], f: &dyn Fn(usize) -> f64) -> f64 {
    (1..x.len())
        .map(|i| 0.5 * (x[i] - x[i - 1]) * (f(i) + f(i - 1)))
        .sum()
}
