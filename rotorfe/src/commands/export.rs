//! `rotorfe export`: the FE model as `.vtu`, a CalculiX/Abaqus `.inp` deck, or the assembled
//! K, M (and G when rotating) as MatrixMarket or PETSc binary files.

use std::path::{Path, PathBuf};

use crate::cli::{ExportFormat, MeshOptions};
use crate::error::RotorfeError;
use crate::output::{produce_atomic, write_atomic};
use study::config::BladeConfig;
use study::pipeline;

use super::{check_nmodes, check_omega, fe_spec};

/// The files `export` writes for `format` to `out`: the file itself for `vtk` and `inp`; the
/// `OUT_K`, `OUT_M` (and, when `rotating`, `OUT_G`) matrices for `mtx` and `petsc`, and the
/// `OUT.json` DOF map for `petsc`.
pub fn destinations(format: ExportFormat, out: &Path, rotating: bool) -> Vec<PathBuf> {
    let stem = out.to_string_lossy().into_owned();
    let matrices = |ext: &str| {
        let tags: &[&str] = if rotating {
            &["K", "M", "G"]
        } else {
            &["K", "M"]
        };
        tags.iter()
            .map(|t| PathBuf::from(format!("{stem}_{t}.{ext}")))
            .collect::<Vec<_>>()
    };
    match format {
        ExportFormat::Vtk | ExportFormat::Inp => vec![out.to_path_buf()],
        ExportFormat::Mtx => matrices("mtx"),
        ExportFormat::Petsc => {
            let mut v = matrices("petsc");
            v.push(PathBuf::from(format!("{stem}.json")));
            v
        }
    }
}

/// The note an `.inp` deck of C3D8R with rotorfe's physical hourglass control carries (as
/// `**` comment lines) and prints on stderr: the deck names a plain `C3D8R`, which CalculiX
/// and Abaqus solve with their own stiffness-form hourglass control, not the physical one.
pub const PHYSICAL_HOURGLASS_NOTE: &str = "the deck's C3D8R elements are solved by CalculiX \
     and Abaqus with their own stiffness-form hourglass control, not the physical hourglass \
     control rotorfe solves this model with (--hourglass physical); their frequencies compare with \
     rotorfe's --element c3d8r --hourglass stiffness";

/// `text` as `**` comment lines of at most 80 characters (input decks read 132 per line).
fn comment_lines(text: &str) -> String {
    let mut out = String::new();
    let mut line = String::from("**");
    for word in text.split_whitespace() {
        if line.len() + 1 + word.len() > 80 && line.len() > 2 {
            out.push_str(&line);
            out.push('\n');
            line = String::from("**");
        }
        line.push(' ');
        line.push_str(word);
    }
    out.push_str(&line);
    out.push('\n');
    out
}

/// Writes the configured blade's FE model in `format` to `out`.
pub fn export(
    config: Option<&Path>,
    format: ExportFormat,
    out: &Path,
    mesh: &MeshOptions,
    omega: f64,
    nmodes: usize,
) -> Result<(), RotorfeError> {
    check_omega(omega)?;
    check_nmodes(nmodes)?;
    let cfg = BladeConfig::load(config)?;
    let spec = fe_spec(&cfg, mesh)?;
    let a = pipeline::section_analysis(&cfg)?;
    pipeline::check_speed(&cfg, pipeline::beam_section(&cfg, &a), "--omega", omega)?;
    let blade = cfg.blade_description(pipeline::beam_section(&cfg, &a));
    let mesh_spec = blade.mesh_spec(spec.mesh).map_err(RotorfeError::from)?;
    let (elements, divisions) = match format {
        ExportFormat::Vtk | ExportFormat::Inp => {
            // Only the mesh is built: its size from the divisions must fit the limit.
            let mut estimate = fe_blade::MemoryEstimate::from_divisions(&mesh_spec.divisions);
            estimate.total_bytes = estimate.mesh_bytes;
            estimate.check(
                spec.memory_limit(),
                &format!("the FE mesh {} (the mesh alone)", spec.mesh),
            )?;
            let mut mesh = fe_mesh::mesh_blade(&mesh_spec)?;
            if format == ExportFormat::Vtk {
                produce_atomic(out, |tmp| {
                    Ok(fe_mesh::vtk::write_vtu(
                        tmp,
                        &mesh.mesh,
                        &fe_mesh::vtk::VtuFields::default(),
                    )?)
                })?;
            } else {
                // The interval lay-ups and non-structural masses of a blade described by
                // stations, as the FE model takes them (fe_blade::lofted); the uniform blade's
                // three materials otherwise.
                let materials = fe_blade::lofted::lofted_materials(&blade, &mut mesh)
                    .map_err(RotorfeError::from)?;
                // Three DOFs per node (the clamped root's fewer): no deck asks for more modes.
                study::limits::check_modes(
                    "--nmodes",
                    nmodes,
                    3 * mesh.mesh.n_nodes(),
                    "three per node of the mesh",
                )?;
                let options = fe_mesh::inp::InpOptions {
                    heading: format!("rotorfe Bo 105 blade, {} elements", mesh.mesh.n_elements()),
                    element_type: spec.element.inp_type(),
                    clamped_node_set: "root".into(),
                    n_modes: nmodes,
                };
                // Point masses as carrier nodes tied to their brick by the FE model's rigid
                // map (fe_mesh::inp_point_mass): the deck's M is the FE model's.
                let masses: Vec<_> = fe_blade::point_mass::couple_point_masses(&blade, &mesh)?
                    .iter()
                    .map(|c| c.inp_point_mass())
                    .collect();
                let mut text = fe_mesh::inp_point_mass::inp_string_with_point_masses(
                    &mesh.mesh, &materials, &options, &masses,
                )?;
                if spec.element == fe_blade::ElementChoice::C3d8r
                    && spec.hourglass == fe_blade::HourglassChoice::Physical
                {
                    text.insert_str(
                        0,
                        &comment_lines(&format!("note: {PHYSICAL_HOURGLASS_NOTE}")),
                    );
                    eprintln!("note: {PHYSICAL_HOURGLASS_NOTE}");
                }
                write_atomic(out, text.as_bytes())?;
            }
            (mesh.mesh.n_elements(), mesh_spec.divisions)
        }
        ExportFormat::Mtx | ExportFormat::Petsc => {
            let model = fe_blade::BladeFeModel::build(&blade, &spec)?;
            // Rotating: K is K + K_sigma - Omega^2 M_Omega and the skew-symmetric Coriolis
            // matrix G is written beside it (it does not enter the real-mode problem).
            let (k, g) = if omega > 0.0 {
                let state = model.prestress(omega)?;
                (
                    Some(model.rotating_stiffness(&state)?),
                    Some(model.coriolis(omega)?),
                )
            } else {
                (None, None)
            };
            let stem = out.to_string_lossy().into_owned();
            let k = k.as_ref().unwrap_or(model.stiffness());
            let mut outputs = vec![("K", k, true), ("M", model.mass(), true)];
            if let Some(g) = &g {
                outputs.push(("G", g, false));
            }
            for (tag, a, symmetric) in outputs {
                let (sym, values) = (a.symbolic(), a.val());
                let csc = fe_mesh::mtx::CscRef {
                    nrows: a.nrows(),
                    ncols: a.ncols(),
                    col_ptr: sym.col_ptr(),
                    row_idx: sym.row_idx(),
                    values,
                };
                if format == ExportFormat::Mtx {
                    let symmetry = if symmetric {
                        fe_mesh::mtx::MtxSymmetry::SymmetricLower
                    } else {
                        fe_mesh::mtx::MtxSymmetry::General
                    };
                    let path = PathBuf::from(format!("{stem}_{tag}.mtx"));
                    produce_atomic(&path, |tmp| {
                        Ok(fe_mesh::mtx::write_mtx(tmp, csc, symmetry)?)
                    })?;
                } else {
                    let symmetry = if symmetric {
                        fe_mesh::petsc::PetscSymmetry::Symmetric
                    } else {
                        fe_mesh::petsc::PetscSymmetry::General
                    };
                    // The PETSc writer streams into a temporary file beside the target and
                    // renames it, refusing a symlink, device or directory at the target.
                    fe_mesh::petsc::write_petsc_mat(format!("{stem}_{tag}.petsc"), csc, symmetry)?;
                }
            }
            if format == ExportFormat::Petsc {
                let dofs = model.dofs();
                let dof_map: Vec<[usize; 2]> = (0..dofs.n_equations())
                    .map(|eq| {
                        let (node, direction) = dofs.node_dof(eq);
                        [node, direction]
                    })
                    .collect();
                let doc = serde_json::json!({
                    "format": "PETSc binary Mat (AIJ, full symmetric storage for K and M, big-endian, 32-bit indices)",
                    "matrices": if g.is_some() { vec!["K", "M", "G"] } else { vec!["K", "M"] },
                    "stiffness": if omega > 0.0 { "K + K_sigma - Omega^2 M_Omega" } else { "K" },
                    "omega_rad_s": omega,
                    "units": {"length": "m", "mass": "kg", "time": "s", "eigenvalue": "(rad/s)^2"},
                    "dofs": dofs.n_equations(),
                    "nodes": model.mesh().mesh.n_nodes(),
                    "elements": model.mesh().mesh.n_elements(),
                    "element_type": spec.element.name(),
                    "divisions": mesh_spec.divisions,
                    "clamped_node_set": "root",
                    "dof_map": {
                        "columns": ["node", "direction (0 = x, 1 = y, 2 = z)"],
                        "rows": dof_map,
                    },
                });
                crate::output::write_json(&PathBuf::from(format!("{stem}.json")), &doc)?;
            }
            (model.mesh().mesh.n_elements(), mesh_spec.divisions)
        }
    };
    let d = divisions;
    eprintln!(
        "wrote {} ({} elements; divisions: contour {}, core {}, span {}, shell layers {})",
        out.display(),
        elements,
        d.contour,
        d.core_thickness,
        d.span,
        d.shell_layers
    );
    Ok(())
}
