//! The materials of a lofted blade's elements: the lay-up of each station interval and the
//! non-structural mass as added density (docs/design.md, "The lofted FE blade").
//!
//! # Materials per interval
//!
//! An element between stations k and k + 1 ([`fe_mesh::BladeMesh::element_interval`]) takes the
//! shell laminate, core materials and Poisson ratio of station k (piecewise constant, as
//! `section::stations` rules), homogenized as [`crate::materials`] does; stations whose
//! materials equal an earlier station's share its materials. The materials of the root
//! station keep the names `shell`, `rohacell`, `honeycomb`; those of station k are named
//! `shell_s{k}`, `rohacell_s{k}`, `honeycomb_s{k}`, so a uniform blade's mesh and deck are
//! unchanged. (The homogenized solid does not depend on the shell thickness, h A⁻¹ being
//! independent of h for plies of h/n each, so the interval's thickness taper is carried by the
//! geometry alone.)
//!
//! # The lower skin
//!
//! When an interval's section has a lower-skin lay-up of its own
//! (`section::SectionSpec::has_lower_skin`, a bending-twist coupled blade), the shell elements
//! on the lower skin ([`fe_mesh::SectionMesh::shell_sides`], by their section quad, the same
//! at every node plane of the lofted topology) take that laminate homogenized
//! ([`crate::materials::lower_shell_constants`]), named `shell_lower` (`shell_lower_s{k}` for
//! station k > 0); the element set `shell` holds both skins, `shell_lower` the lower one.
//!
//! # Non-structural mass
//!
//! A non-structural mass m′ (kg/m) at chord fraction x_n/c over interval k is added as density
//! to the elements of each span layer p of that interval whose chordwise extent contains its
//! position y_n = (x_ref/c − x_n/c)·c (section frame, chord and reference axis of the layer's
//! mid-plane): the full-thickness strip of shell and core elements under it (min y ≤ y_n ≤ max y
//! of the element's 8 nodes in the section frame). Their density is raised by
//! ρ_n,p = m′ L_p / V_p, with L_p the layer's length and V_p the strip's volume (the 2×2×2 Gauss
//! volume of the trilinear bricks, exact for them and the same rule as the consistent mass), so
//! the added mass of every layer, and hence its mass per length, is exactly m′ L_p. Each
//! (layer, material) pair with added mass is a material of its own, named
//! `{base}_nsm{p}`.

use fe_mesh::inp::InpMaterial;
use fe_mesh::quality::{element_coordinates, jacobian_columns};
use fe_mesh::{BladeMesh, MaterialRegion};

use crate::blade::BladeDescription;
use crate::error::{BladeFeError, Result};
use crate::material_id::{ElementRegion, MaterialId};
use crate::materials::{lower_shell_constants, material_constants};

/// The volume of brick `e`, m³: ∫ det J over the 2×2×2 Gauss points.
pub fn element_volume(mesh: &fe_mesh::Mesh, e: usize) -> f64 {
    let x = element_coordinates(mesh, e);
    let g = 1.0 / 3f64.sqrt();
    let mut v = 0.0;
    for a in [-g, g] {
        for b in [-g, g] {
            for c in [-g, g] {
                let [c0, c1, c2] = jacobian_columns(&x, [a, b, c]);
                v += c0[0] * (c1[1] * c2[2] - c1[2] * c2[1])
                    + c0[1] * (c1[2] * c2[0] - c1[0] * c2[2])
                    + c0[2] * (c1[0] * c2[1] - c1[1] * c2[0]);
            }
        }
    }
    v
}

/// Relabels the mesh's materials by interval lay-up and non-structural mass (module docs) and
/// gives the constants of every material, in the order of the new `material_names`, each
/// named by its [`MaterialId`].
pub fn lofted_materials(
    blade: &BladeDescription,
    mesh: &mut BladeMesh,
) -> Result<Vec<InpMaterial>> {
    let stations = &blade.stations.stations;
    // the material group of each station: the first station with the same materials
    let group: Vec<usize> = (0..stations.len())
        .map(|k| {
            (0..=k)
                .find(|&j| stations[j].section.same_materials(&stations[k].section))
                .unwrap_or(k)
        })
        .collect();
    let mut materials = Materials::default();
    let mut base_of = vec![[usize::MAX; 3]; stations.len()];
    for &g in &group[..stations.len() - 1] {
        if base_of[g][0] == usize::MAX {
            let mats = material_constants(&stations[g].section, &MaterialRegion::ALL)?;
            for (region, m) in MaterialRegion::ALL.into_iter().zip(mats) {
                let id = MaterialId {
                    station: g,
                    ..MaterialId::root(region.into())
                };
                base_of[g][region.index()] = materials.push(id, m);
            }
        }
    }
    // the lower skin's material of each group that has one
    let mut lower_of = vec![None; stations.len()];
    for &g in &group[..stations.len() - 1] {
        if lower_of[g].is_none() && stations[g].section.has_lower_skin() {
            let id = MaterialId {
                station: g,
                ..MaterialId::root(ElementRegion::LowerSkin)
            };
            let m = lower_shell_constants(&stations[g].section)?;
            lower_of[g] = Some(materials.push(id, m));
        }
    }
    let sides = mesh.section.shell_sides();
    let nq = mesh.section.quads.len();
    let m = &mut mesh.mesh;
    for e in 0..m.elements.len() {
        let g = group[mesh.element_interval[e]];
        let region = m.element_material[e];
        m.element_material[e] = match (lower_of[g], sides[e % nq]) {
            (Some(id), Some(fe_mesh::ShellSide::Lower))
                if region == MaterialRegion::Shell.index() =>
            {
                id
            }
            _ => base_of[g][region],
        };
    }
    add_nonstructural_mass(blade, mesh, &mut materials)?;
    let m = &mut mesh.mesh;
    m.material_names = materials.constants.iter().map(|c| c.name.clone()).collect();
    // element sets: one per region (all intervals), as the uniform mesh has, and the lower
    // skin's when there is one
    let has_lower = lower_of.iter().any(Option::is_some);
    for set in ElementRegion::ALL {
        if set == ElementRegion::LowerSkin && !has_lower {
            continue;
        }
        let members: Vec<usize> = (0..m.elements.len())
            .filter(|&e| materials.ids[m.element_material[e]].region.is_in(set))
            .collect();
        m.element_sets.insert(set.set_name().to_string(), members);
    }
    Ok(materials.constants)
}

/// The materials of a lofted blade as they are made: each one's id and constants (named by
/// the id), in material-index order.
#[derive(Default)]
struct Materials {
    ids: Vec<MaterialId>,
    constants: Vec<InpMaterial>,
}

impl Materials {
    /// Adds material `id` with the constants `m` (renamed by `id`); returns its index.
    fn push(&mut self, id: MaterialId, mut m: InpMaterial) -> usize {
        m.name = id.name();
        self.ids.push(id);
        self.constants.push(m);
        self.constants.len() - 1
    }
}

/// Raises the density of the strip of elements under each non-structural mass, layer by layer
/// (module docs).
fn add_nonstructural_mass(
    blade: &BladeDescription,
    mesh: &mut BladeMesh,
    materials: &mut Materials,
) -> Result<()> {
    let st = &blade.stations;
    let nq = mesh.section.quads.len();
    let layers = mesh.span_stations.len() - 1;
    let l = blade.length_m;
    for p in 0..layers {
        let k = mesh.element_interval[p * nq];
        let Some(nsm) = st.stations[k].nonstructural_mass else {
            continue;
        };
        if nsm.mass_per_length_kg_m == 0.0 {
            continue;
        }
        let (xa, xb) = (mesh.span_stations[p], mesh.span_stations[p + 1]);
        let s_mid = (0.5 * (xa + xb) - blade.root_offset_m) / l;
        let sec = st.section_at(s_mid)?;
        let y_n = (sec.reference_chord_fraction - nsm.chord_fraction) * sec.chord;
        let strip: Vec<usize> = (p * nq..(p + 1) * nq)
            .filter(|&e| {
                let ys = mesh.mesh.elements[e].map(|i| mesh.section_coordinates(i)[0]);
                let lo = ys.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = ys.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                lo <= y_n && y_n <= hi
            })
            .collect();
        let volume: f64 = strip.iter().map(|&e| element_volume(&mesh.mesh, e)).sum();
        if strip.is_empty() || volume.is_nan() || volume <= 0.0 {
            return Err(BladeFeError::invalid(
                format!("stations[{k}].nonstructural_mass.chord_fraction"),
                nsm.chord_fraction,
                format!(
                    "a chord position inside the section meshed at x = {:.4} m",
                    0.5 * (xa + xb)
                ),
            ));
        }
        let added = nsm.mass_per_length_kg_m * (xb - xa) / volume;
        let mut copy_of: Vec<(usize, usize)> = Vec::new();
        for e in strip {
            let base = mesh.mesh.element_material[e];
            let id = match copy_of.iter().find(|(b, _)| *b == base) {
                Some(&(_, id)) => id,
                None => {
                    let mut m = materials.constants[base].clone();
                    m.density += added;
                    let id = MaterialId {
                        nonstructural_layer: Some(p),
                        ..materials.ids[base]
                    };
                    let id = materials.push(id, m);
                    copy_of.push((base, id));
                    id
                }
            };
            mesh.mesh.element_material[e] = id;
        }
    }
    Ok(())
}
