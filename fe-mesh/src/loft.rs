//! The lofted blade: a blade whose section (airfoil, chord, shell thickness, reference axis,
//! core split) and twist are given at span stations, meshed with ONE section topology at every
//! node plane.
//!
//! # The lofting rule
//!
//! 1. **One topology.** Each distinct station section is meshed by [`mesh_section_with`] with
//!    the same divisions and the root station's sharing of the side edges between the cores and
//!    the trailing-edge wedge ([`ColumnCounts`], the one geometry-dependent part of the section
//!    mesher's topology), so every station's quads and materials equal the root's by
//!    construction (an invariant asserted in debug builds). Every quad must keep a positive
//!    Jacobian at its corners with the root's sharing, else [`MeshError::StationTopology`] ("a
//!    Selig file that cannot be resampled to the mesh topology"); no pair of extreme stations
//!    tried (thickness 6-24 %, core split 8-70 % chord, shell 0.5-3 mm, three trailing-edge
//!    cuts) reached it, so a folded quad is tested directly. A station whose
//!    section cannot be meshed gives the mesher's error at that station
//!    ([`MeshError::AtStation`]): the mesher's fallible steps do not depend on the sharing.
//! 2. **Node planes.** The span planes are the graded planes of [`span_stations`] with each
//!    interior station pinned on the nearest plane (kept in order, one element per interval at
//!    least) and the planes between two pins moved affinely with them, so the user's stations
//!    are node planes and the grading's shape is kept; with the two stations 0 and 1 the planes
//!    are exactly [`span_stations`].
//! 3. **Between stations** a node's section coordinates (y, z) are interpolated linearly in the
//!    span fraction s between its positions in the two station meshes,
//!    p(s) = (1 − t) p_k + t p_{k+1}, t = (s − s_k)/(s_{k+1} − s_k), and the plane is turned
//!    by the twist interpolated the same way, θ(s) = θ_k + t (θ_{k+1} − θ_k). Chosen over
//!    meshing the interpolated geometry at each plane because it keeps the topology by
//!    construction (no plane can change its edge sharing), costs one section mesh per
//!    distinct station instead of one per plane, and makes each element a ruled solid between
//!    two planes, whose Jacobian is x_ζ · det J₂D(t), positive whenever the interpolated quads
//!    are (a tapered or twisted but similar section can never invert an element). Chord, shell
//!    thickness and axis position then vary linearly to within the section mesh's own
//!    resolution; the airfoil is blended at matched mesh parameter rather than at matched x/c.
//!    Where two neighbouring stations have the same section the node coordinates are copied,
//!    so a uniform blade given as two identical stations is today's swept mesh.
//! 4. **Elements** between planes p and p + 1 record the station interval k with
//!    s_k ≤ s_p < s_{k+1} ([`BladeMesh::element_interval`]); the shell frame's normal is the
//!    two stations' normals interpolated at the element's mid-plane and normalized, turned by
//!    the mid-plane twist (axis 1 stays +X: the taper's tilt of the surface is not followed).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::blade::{BladeMesh, BladeMeshSpec, span_stations};
use crate::error::{MeshError, Result};
use crate::mesh::Mesh;
use crate::quality::{aspect_ratio, element_coordinates};
use crate::section_geometry::SectionGeometry;
use crate::section_mesh::{
    ColumnCounts, MATERIAL_NAMES, SectionMesh, SectionSpec, mesh_section, mesh_section_with,
};

/// One station of a lofted blade: its span position and the section geometry there.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoftStation {
    /// Span position as a fraction of the length l: 0 at the root, 1 at the tip.
    pub span_fraction: f64,
    /// The section geometry at the station.
    #[serde(flatten)]
    pub section: SectionGeometry,
    /// Absolute twist, degrees, nose-up positive about +X.
    pub twist_deg: f64,
}

impl LoftStation {
    /// The station's section with the blade's section divisions.
    pub fn section_spec(&self, spec: &BladeMeshSpec) -> SectionSpec {
        self.section.with_divisions(&spec.divisions)
    }

    /// Whether `other` has the same section (everything but the span position and the twist).
    pub fn same_section(&self, other: &LoftStation) -> bool {
        self.section == other.section
    }
}

/// The stations of `spec`: its own [`BladeMeshSpec::stations`], or for the uniform blade two
/// stations at 0 and 1 with the spec's section and twist 0 and `twist_deg`.
pub fn stations_of(spec: &BladeMeshSpec) -> Vec<LoftStation> {
    if !spec.stations.is_empty() {
        return spec.stations.clone();
    }
    let at = |span_fraction: f64, twist_deg: f64| LoftStation {
        span_fraction,
        section: spec.section.clone(),
        twist_deg,
    };
    vec![at(0.0, 0.0), at(1.0, spec.twist_deg)]
}

fn station_error(station: usize, field: &'static str, value: f64, expected: &str) -> MeshError {
    MeshError::InvalidStation {
        station,
        field,
        value: value.to_string(),
        expected: expected.to_string(),
    }
}

/// Checks the stations: at least two, the first at span fraction 0 and the last at 1,
/// strictly increasing, twists finite within ±90°.
pub fn validate_stations(stations: &[LoftStation]) -> Result<()> {
    if stations.len() < 2 {
        return Err(MeshError::invalid(
            "stations",
            format!("{} stations", stations.len()),
            "at least two, the first at span fraction 0 and the last at 1",
        ));
    }
    let last = stations.len() - 1;
    for (k, st) in stations.iter().enumerate() {
        let s = st.span_fraction;
        if k == 0 && s != 0.0 {
            return Err(station_error(k, "span_fraction", s, "0 (the root)"));
        }
        if k == last && s != 1.0 {
            return Err(station_error(k, "span_fraction", s, "1 (the tip)"));
        }
        if k > 0 && (s.is_nan() || s <= stations[k - 1].span_fraction) {
            return Err(station_error(
                k,
                "span_fraction",
                s,
                &format!(
                    "more than the previous station's {}",
                    stations[k - 1].span_fraction
                ),
            ));
        }
        if !(st.twist_deg.is_finite() && st.twist_deg.abs() <= 90.0) {
            return Err(station_error(
                k,
                "twist_deg",
                st.twist_deg,
                "a finite twist within ±90°",
            ));
        }
    }
    Ok(())
}

/// The node planes X₀ < … < X_n of a blade with stations at span fractions `fractions` and the
/// plane index of each station (lofting rule 2). Error naming `divisions.span` when n is less
/// than the number of station intervals.
pub fn span_planes(
    root_offset: f64,
    length: f64,
    n: usize,
    grading: f64,
    fractions: &[f64],
) -> Result<(Vec<f64>, Vec<usize>)> {
    let graded = span_stations(root_offset, length, n, grading);
    let intervals = fractions.len().saturating_sub(1);
    if n < intervals {
        return Err(MeshError::invalid(
            "divisions.span",
            n,
            format!("at least one element per station interval ({intervals})"),
        ));
    }
    let mut pins = vec![0usize];
    for (k, &f) in fractions.iter().enumerate().take(intervals).skip(1) {
        let x = root_offset + length * f;
        let nearest = (0..=n)
            .min_by(|&a, &b| (graded[a] - x).abs().total_cmp(&(graded[b] - x).abs()))
            .unwrap_or(0);
        let lowest = pins[k - 1] + 1;
        pins.push(nearest.clamp(lowest, n - (intervals - k)));
    }
    pins.push(n);
    if intervals == 1 {
        return Ok((graded, pins));
    }
    let target = |k: usize| {
        if k == intervals {
            root_offset + length
        } else {
            root_offset + length * fractions[k]
        }
    };
    let mut xs = graded.clone();
    for k in 0..intervals {
        let (a, b) = (pins[k], pins[k + 1]);
        let (xa, xb) = (target(k), target(k + 1));
        for i in a..=b {
            xs[i] = if i == a {
                xa
            } else if i == b {
                xb
            } else {
                xa + (graded[i] - graded[a]) / (graded[b] - graded[a]) * (xb - xa)
            };
        }
    }
    Ok((xs, pins))
}

/// The quad corners' Jacobian sign check of a section: the smallest corner cross product
/// over the quads, with the quad index.
fn min_corner_jacobian(section: &SectionMesh) -> (f64, usize) {
    let mut worst = (f64::INFINITY, 0);
    for (q, quad) in section.quads.iter().enumerate() {
        for k in 0..4 {
            let (p, a, b) = (
                section.nodes[quad[k]],
                section.nodes[quad[(k + 1) % 4]],
                section.nodes[quad[(k + 3) % 4]],
            );
            let j = (a[0] - p[0]) * (b[1] - p[1]) - (a[1] - p[1]) * (b[0] - p[0]);
            if j < worst.0 {
                worst = (j, q);
            }
        }
    }
    worst
}

/// Checks station `k`'s section meshed with the root's column counts `counts` (lofting rule
/// 1). Its topology equals the root's by construction: the section mesher's topology is the
/// divisions' and the counts' alone ([`ColumnCounts`]), which is asserted in debug builds. What
/// the counts can still do is fold a quad of a station whose proportions differ much from the
/// root's: every quad corner must keep a positive Jacobian, else
/// [`MeshError::StationTopology`] names the quad and its material.
fn check_station_mesh(
    k: usize,
    span_fraction: f64,
    root: &SectionMesh,
    mapped: &SectionMesh,
    counts: ColumnCounts,
) -> Result<()> {
    debug_assert!(
        mapped.nodes.len() == root.nodes.len()
            && mapped.quads == root.quads
            && mapped.material == root.material,
        "station {k}: the root's column counts {counts:?} gave another topology"
    );
    let (j, q) = min_corner_jacobian(mapped);
    if j.is_nan() || j <= 0.0 {
        return Err(MeshError::StationTopology {
            station: k,
            span_fraction,
            detail: format!(
                "quad {q} (material {}) is inverted with the root's sharing of the side edges {counts:?} (corner Jacobian {j:.3e} m²)",
                MATERIAL_NAMES[mapped.material[q]]
            ),
        });
    }
    Ok(())
}

/// Meshes every station's section with the root's topology (lofting rule 1); station k's
/// entry is the index of its mesh in the returned list (neighbours with the same section
/// share one).
fn station_sections(
    spec: &BladeMeshSpec,
    stations: &[LoftStation],
) -> Result<(Vec<SectionMesh>, Vec<usize>)> {
    let root = mesh_section(&stations[0].section_spec(spec)).map_err(|e| MeshError::AtStation {
        station: 0,
        span_fraction: 0.0,
        source: Box::new(e),
    })?;
    let counts: ColumnCounts = root.layout.column_counts();
    let mut meshes = vec![root];
    let mut index = vec![0usize];
    for (k, st) in stations.iter().enumerate().skip(1) {
        if st.same_section(&stations[k - 1]) {
            index.push(index[k - 1]);
            continue;
        }
        let section = st.section_spec(spec);
        // Every fallible step of the section mesher depends on the profile and the nose
        // column only, never on the column counts (which are the root's: at least 1 each and
        // summing to the side edges of the same divisions), so a station that fails with the
        // root's counts fails on its own: its own geometry is at fault.
        let mapped = mesh_section_with(&section, Some(counts)).map_err(|e| {
            debug_assert!(mesh_section(&section).is_err(), "{e}");
            MeshError::AtStation {
                station: k,
                span_fraction: st.span_fraction,
                source: Box::new(e),
            }
        })?;
        check_station_mesh(k, st.span_fraction, &meshes[0], &mapped, counts)?;
        meshes.push(mapped);
        index.push(meshes.len() - 1);
    }
    Ok((meshes, index))
}

/// Meshes a blade by the lofting rule (module docs); the uniform blade (no stations, or two
/// identical ones) gives exactly the swept mesh of [`crate::blade::mesh_blade`]'s section.
/// The spec's planform and divisions must already have been checked (as
/// [`crate::blade::mesh_blade`] does).
pub fn mesh_loft(spec: &BladeMeshSpec) -> Result<BladeMesh> {
    let stations = stations_of(spec);
    validate_stations(&stations)?;
    let d = spec.divisions;
    let fractions: Vec<f64> = stations.iter().map(|s| s.span_fraction).collect();
    let (xs, planes) = span_planes(
        spec.root_offset,
        spec.length,
        d.span,
        d.span_grading,
        &fractions,
    )?;
    let (sections, index) = station_sections(spec, &stations)?;
    let twist: Vec<f64> = stations.iter().map(|s| s.twist_deg.to_radians()).collect();
    // interval of each element layer and the interpolation factor of each plane
    let layer_interval: Vec<usize> = (0..d.span)
        .map(|p| planes.partition_point(|&q| q <= p) - 1)
        .collect();
    let factor = |s: f64, k: usize| (s - fractions[k]) / (fractions[k + 1] - fractions[k]);
    let section = sections[0].clone();
    let n2 = section.nodes.len();
    let nq = section.quads.len();

    let mut nodes = Vec::with_capacity(n2 * xs.len());
    let mut plane_twist_rad = Vec::with_capacity(xs.len());
    for (p, &x) in xs.iter().enumerate() {
        let k = if p == d.span {
            stations.len() - 2
        } else {
            layer_interval[p]
        };
        let t = factor((x - spec.root_offset) / spec.length, k);
        let angle = twist[k] + t * (twist[k + 1] - twist[k]);
        plane_twist_rad.push(angle);
        let (s, c) = angle.sin_cos();
        let (a, b) = (&sections[index[k]], &sections[index[k + 1]]);
        let same = index[k] == index[k + 1];
        for i in 0..n2 {
            let q = if same {
                a.nodes[i]
            } else {
                let (pa, pb) = (a.nodes[i], b.nodes[i]);
                [(1.0 - t) * pa[0] + t * pb[0], (1.0 - t) * pa[1] + t * pb[1]]
            };
            nodes.push([x, q[0] * c - q[1] * s, q[0] * s + q[1] * c]);
        }
    }
    let ne = nq * d.span;
    let mut elements = Vec::with_capacity(ne);
    let mut element_material = Vec::with_capacity(ne);
    let mut element_frames = Vec::with_capacity(ne);
    let mut element_interval = Vec::with_capacity(ne);
    const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for p in 0..d.span {
        let k = layer_interval[p];
        let t = factor(
            (0.5 * (xs[p] + xs[p + 1]) - spec.root_offset) / spec.length,
            k,
        );
        let (s, c) = (twist[k] + t * (twist[k + 1] - twist[k])).sin_cos();
        let (sa, sb) = (&sections[index[k]], &sections[index[k + 1]]);
        let same = index[k] == index[k + 1];
        let (a, b) = (p * n2, (p + 1) * n2);
        for (q, quad) in section.quads.iter().enumerate() {
            elements.push([
                a + quad[0],
                a + quad[1],
                a + quad[2],
                a + quad[3],
                b + quad[0],
                b + quad[1],
                b + quad[2],
                b + quad[3],
            ]);
            element_material.push(section.material[q]);
            element_interval.push(k);
            let normal = match (sa.shell_normal[q], sb.shell_normal[q]) {
                (Some(n), _) if same => Some(n),
                (Some(na), Some(nb)) => {
                    let m = [(1.0 - t) * na[0] + t * nb[0], (1.0 - t) * na[1] + t * nb[1]];
                    let r = m[0].hypot(m[1]);
                    Some([m[0] / r, m[1] / r])
                }
                _ => None,
            };
            element_frames.push(match normal {
                Some(n) => {
                    let (ny, nz) = (n[0] * c - n[1] * s, n[0] * s + n[1] * c);
                    [[1.0, 0.0, 0.0], [0.0, nz, -ny], [0.0, ny, nz]]
                }
                None => IDENTITY,
            });
        }
    }
    let mut element_sets = BTreeMap::new();
    for (m, name) in MATERIAL_NAMES.iter().enumerate() {
        let set: Vec<usize> = (0..ne).filter(|&e| element_material[e] == m).collect();
        element_sets.insert(name.to_string(), set);
    }
    let mut node_sets = BTreeMap::new();
    node_sets.insert("root".to_string(), (0..n2).collect());
    node_sets.insert(
        "tip".to_string(),
        (d.span * n2..(d.span + 1) * n2).collect(),
    );
    let mesh = Mesh {
        nodes,
        elements,
        element_material,
        material_names: MATERIAL_NAMES.iter().map(|s| s.to_string()).collect(),
        element_frames,
        node_sets,
        element_sets,
    };
    let quality = mesh.validate()?;
    let mut max_aspect_ratio_by_material = vec![0.0f64; MATERIAL_NAMES.len()];
    for e in 0..mesh.n_elements() {
        let ar = aspect_ratio(&element_coordinates(&mesh, e));
        let m = mesh.element_material[e];
        max_aspect_ratio_by_material[m] = max_aspect_ratio_by_material[m].max(ar);
    }
    Ok(BladeMesh {
        mesh,
        section,
        span_stations: xs,
        plane_twist_rad,
        station_planes: planes,
        element_interval,
        quality,
        max_aspect_ratio_by_material,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blade::test_specs::{bo105, divs};

    /// A station section whose quad folds with the root's sharing of the side edges: the root's
    /// own section with one interior corner of quad 0 moved across its opposite diagonal
    /// (the fold the check exists for) is refused as `StationTopology` naming station 2 and an
    /// inverted quad; the unmoved section passes.
    #[test]
    fn a_folded_quad_is_a_station_topology_error() {
        let spec = bo105(true, divs(40, 3, 8));
        let root = mesh_section(&spec.section_spec()).unwrap();
        let counts = root.layout.column_counts();
        assert!(check_station_mesh(2, 0.5, &root, &root, counts).is_ok());
        let mut folded = root.clone();
        let q = folded.quads[0];
        let (a, c) = (folded.nodes[q[0]], folded.nodes[q[2]]);
        // corner 1 reflected through the midpoint of corner 0 and corner 2: the quad folds
        let b = folded.nodes[q[1]];
        folded.nodes[q[1]] = [a[0] + c[0] - b[0], a[1] + c[1] - b[1]];
        let e = check_station_mesh(2, 0.5, &root, &folded, counts).unwrap_err();
        assert!(
            matches!(e, MeshError::StationTopology { station: 2, .. }),
            "{e}"
        );
        assert!(e.to_string().contains("is inverted"), "{e}");
    }
}
