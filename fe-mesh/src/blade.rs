//! The blade mesher: the cross-section mesh of [`crate::section_mesh`] swept along the span
//! (docs/design.md §3: X along the span from the root x = e₁ to the tip x = e₁ + l), with optional
//! span grading and linear twist about the reference axis, the paper's C3D8R model of §2.2.4
//! (Fig. 6: 252,000 bricks); a blade given at stations is lofted ([`crate::loft`]).

use serde::{Deserialize, Serialize};

use crate::error::{MeshError, Result};
pub use crate::loft::LoftStation;
use crate::mesh::Mesh;
pub use crate::presets::{
    MAX_SHELL_SPAN_ASPECT, MIN_CONTOUR_EDGES, MeshPreset, divisions_for_target,
};
use crate::quality::MeshQuality;
use crate::section_geometry::SectionGeometry;
use crate::section_mesh::{SectionMesh, SectionSpec};

/// Mesh divisions of the blade.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeshDivisions {
    /// Shell layers through the thickness n_t (default 1: the 2 mm shell carries membrane stress).
    pub shell_layers: usize,
    /// Element edges around the outer contour n_c (see [`SectionSpec::contour`]).
    pub contour: usize,
    /// Divisions across the core thickness n_z (≥ 3).
    pub core_thickness: usize,
    /// Divisions along the span n_s (≥ 1).
    pub span: usize,
    /// Span grading: length of the tip element over that of the root element (geometric
    /// progression; 1 = uniform, < 1 refines toward the tip, > 1 toward the root).
    #[serde(default = "uniform_grading")]
    pub span_grading: f64,
}

fn uniform_grading() -> f64 {
    1.0
}

/// Everything needed to mesh a blade. Lengths in m, angles in degrees where the name says so.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BladeMeshSpec {
    /// The section geometry of the uniform blade (outer profile, chord, reference axis, shell
    /// thickness, core split, trailing-edge cut).
    #[serde(flatten)]
    pub section: SectionGeometry,
    /// Blade length l, m (4.61).
    pub length: f64,
    /// Root offset e₁, m (0.30): the root section is at X = e₁.
    pub root_offset: f64,
    /// Linear twist from root to tip, degrees, nose-up positive about +X (0 = untwisted).
    #[serde(default)]
    pub twist_deg: f64,
    /// Divisions.
    pub divisions: MeshDivisions,
    /// The blade's stations, root to tip, when its section changes along the span ([`crate::loft`]);
    /// empty for the uniform blade of the fields above. With stations, the section fields above
    /// are only the reference the size presets are computed on ([`crate::presets`]).
    #[serde(default)]
    pub stations: Vec<LoftStation>,
}

impl BladeMeshSpec {
    /// The Bo 105 blade of the paper (Table 3 and §2.1.2: c = 0.27 m, h = 0.002 m, l = 4.61 m,
    /// e₁ = 0.30 m, split at 25% chord, reference axis at the quarter chord, untwisted) with the
    /// given profile polylines and divisions.
    pub fn bo105(upper: Vec<[f64; 2]>, lower: Vec<[f64; 2]>, divisions: MeshDivisions) -> Self {
        BladeMeshSpec {
            section: SectionGeometry {
                upper,
                lower,
                chord: bo105::CHORD_M,
                reference_chord_fraction: bo105::REFERENCE_CHORD_FRACTION,
                shell_thickness: bo105::SHELL_THICKNESS_M,
                core_split_chord_fraction: bo105::CORE_SPLIT_CHORD_FRACTION,
                trailing_edge_cut_thickness: None,
            },
            length: bo105::BLADE_LENGTH_M,
            root_offset: bo105::ROOT_OFFSET_M,
            twist_deg: 0.0,
            divisions,
            stations: Vec::new(),
        }
    }

    /// The cross-section part of the spec.
    pub fn section_spec(&self) -> SectionSpec {
        self.section.with_divisions(&self.divisions)
    }
}

/// A meshed blade with its cross-section and quality.
#[derive(Debug, Clone)]
pub struct BladeMesh {
    /// The 3D mesh: element sets `shell`, `rohacell`, `honeycomb`; node sets `root`, `tip`;
    /// nodes numbered section by section from root to tip.
    pub mesh: Mesh,
    /// The 2D section that was swept (of a lofted blade: the root station's; every node plane
    /// has its topology).
    pub section: SectionMesh,
    /// Span stations X (m) of the node planes, root to tip.
    pub span_stations: Vec<f64>,
    /// Twist of each node plane, rad (nose-up about +X; interpolated linearly between the
    /// blade's stations).
    pub plane_twist_rad: Vec<f64>,
    /// Node-plane index of each of the blade's stations (the first 0, the last n_s).
    pub station_planes: Vec<usize>,
    /// Station interval of each element: k when the element lies between the blade's stations
    /// k and k + 1 (all 0 on a blade of two stations).
    pub element_interval: Vec<usize>,
    /// Quality of the 3D mesh.
    pub quality: MeshQuality,
    /// Largest aspect ratio among the elements of each material (index as in
    /// `mesh.material_names`; the shell's includes the thin trailing-edge wedge).
    pub max_aspect_ratio_by_material: Vec<f64>,
}

impl BladeMesh {
    /// The section coordinates (y, z) of node `i`: its global (Y, Z) turned back by its
    /// plane's twist (the frame of [`crate::section_mesh`], before the twist).
    pub fn section_coordinates(&self, i: usize) -> [f64; 2] {
        let n2 = self.section.nodes.len();
        let (s, c) = self.plane_twist_rad[i / n2].sin_cos();
        let p = self.mesh.nodes[i];
        [p[1] * c + p[2] * s, -p[1] * s + p[2] * c]
    }
}

/// Span stations X₀ = e₁ < … < X_n = e₁ + l with element lengths in geometric progression of
/// ratio g^(1/(n−1)) (g = tip/root element length).
pub fn span_stations(root_offset: f64, length: f64, n: usize, grading: f64) -> Vec<f64> {
    let q = if n > 1 {
        grading.powf(1.0 / (n - 1) as f64)
    } else {
        1.0
    };
    let lens: Vec<f64> = (0..n).map(|i| q.powi(i as i32)).collect();
    let total: f64 = lens.iter().sum();
    let mut x = vec![root_offset];
    let mut acc = 0.0;
    for (i, l) in lens.iter().enumerate() {
        acc += l;
        x.push(if i + 1 == n {
            root_offset + length
        } else {
            root_offset + length * acc / total
        });
    }
    x
}

/// Meshes the blade: section mesh(es), sweep, sets, frames, quality (an inverted element is an
/// error naming it). A blade with [`BladeMeshSpec::stations`] is lofted ([`crate::loft`]); one
/// without is the uniform blade of the spec's own section and linear twist (the same as two
/// identical stations at 0 and 1 with twist 0 and `twist_deg`).
///
/// Frames (rows): 1 = +X (span); for shell elements 2 = contour tangent n × X and
/// 3 = outward shell normal n, rotated with the section's twist; core elements get the identity.
pub fn mesh_blade(spec: &BladeMeshSpec) -> Result<BladeMesh> {
    for (field, v) in [("length", spec.length), ("chord", spec.section.chord)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(MeshError::invalid(field, v, "a finite length > 0 (m)"));
        }
    }
    if !(spec.root_offset.is_finite() && spec.root_offset >= 0.0) {
        return Err(MeshError::invalid(
            "root_offset",
            spec.root_offset,
            "a finite offset ≥ 0 (m)",
        ));
    }
    if !(spec.twist_deg.is_finite() && spec.twist_deg.abs() <= 90.0) {
        return Err(MeshError::invalid(
            "twist_deg",
            spec.twist_deg,
            "a finite twist within ±90°",
        ));
    }
    let d = spec.divisions;
    if d.span < 1 {
        return Err(MeshError::invalid("divisions.span", d.span, "at least 1"));
    }
    let g = d.span_grading;
    if !(g.is_finite() && g > 0.0) {
        return Err(MeshError::invalid(
            "divisions.span_grading",
            g,
            "a finite ratio > 0 (1 = uniform)",
        ));
    }
    crate::loft::mesh_loft(spec)
}

impl AsRef<Mesh> for BladeMesh {
    /// The 3D mesh (so that an `Arc<BladeMesh>` can be shared with an assembler).
    fn as_ref(&self) -> &Mesh {
        &self.mesh
    }
}

/// Blade specs the unit tests of the mesher and its presets share.
#[cfg(test)]
pub(crate) mod test_specs {
    use super::{BladeMeshSpec, MeshDivisions};
    use crate::test_airfoils::naca;

    /// Uniform divisions of one shell layer: n_c, n_z, n_s.
    pub fn divs(contour: usize, core: usize, span: usize) -> MeshDivisions {
        MeshDivisions {
            shell_layers: 1,
            contour,
            core_thickness: core,
            span,
            span_grading: 1.0,
        }
    }

    /// The Bo 105 blade spec with the test NACA 0012 or 23012 profile (120 points per side).
    pub fn bo105(cambered: bool, d: MeshDivisions) -> BladeMeshSpec {
        let (u, l) = naca(120, cambered, false);
        BladeMeshSpec::bo105(u, l, d)
    }
}

#[cfg(test)]
mod tests {
    use super::test_specs::{bo105, divs};
    use super::*;
    use crate::section_mesh::{HONEYCOMB, ROHACELL, SHELL};
    use crate::topology::{coincident_nodes, face_census};

    /// A full swept NACA 23012 blade (n_c = 40, n_z = 4, n_s = 12, graded 1:2): conformity —
    /// every face in one or two elements, never more; the boundary faces are exactly the root
    /// and tip sections (2 × quads per section) plus the outer skin (n_s × outer boundary edges),
    /// counted by hand from the construction; no two nodes closer than 1e-9 m; node numbering
    /// section by section; sets partition the elements; shell frames orthonormal, right-handed
    /// (row1 × row2 = row3) with row1 = +X; span grading: last/first element length = 0.5
    /// (tolerance 1e-12).
    #[test]
    fn swept_blade_is_conforming() {
        let mut d = divs(40, 4, 12);
        d.span_grading = 0.5;
        let b = mesh_blade(&bo105(true, d)).unwrap();
        let m = &b.mesh;
        let nq = b.section.quads.len();
        let n2 = b.section.nodes.len();
        assert_eq!(m.n_elements(), nq * 12);
        assert_eq!(m.n_nodes(), n2 * 13);
        let census = face_census(m);
        assert_eq!(census.over_shared, 0);
        let nb = b.section.outer_boundary.len();
        assert_eq!(census.boundary.len(), 2 * nq + 12 * nb);
        let outer: std::collections::HashSet<usize> =
            b.section.outer_boundary.iter().copied().collect();
        for f in &census.boundary {
            let on_root = f.iter().all(|&n| n < n2);
            let on_tip = f.iter().all(|&n| n >= 12 * n2);
            let on_skin = f.iter().all(|&n| outer.contains(&(n % n2)));
            assert!(on_root || on_tip || on_skin, "stray boundary face {f:?}");
        }
        assert!(coincident_nodes(m, 1e-9).is_empty());
        for (i, p) in m.nodes.iter().enumerate() {
            assert!((p[0] - b.span_stations[i / n2]).abs() < 1e-12);
        }
        assert!(
            m.node_sets["root"]
                .iter()
                .all(|&n| (m.nodes[n][0] - 0.30).abs() < 1e-12)
        );
        assert!(
            m.node_sets["tip"]
                .iter()
                .all(|&n| (m.nodes[n][0] - 4.91).abs() < 1e-12)
        );
        let total: usize = ["shell", "rohacell", "honeycomb"]
            .iter()
            .map(|s| m.element_sets[*s].len())
            .sum();
        assert_eq!(total, m.n_elements());
        for (e, f) in m.element_frames.iter().enumerate() {
            let cr = [
                f[0][1] * f[1][2] - f[0][2] * f[1][1],
                f[0][2] * f[1][0] - f[0][0] * f[1][2],
                f[0][0] * f[1][1] - f[0][1] * f[1][0],
            ];
            assert!(
                (0..3).all(|k| (cr[k] - f[2][k]).abs() < 1e-12),
                "element {e}"
            );
            assert_eq!(f[0], [1.0, 0.0, 0.0]);
            assert!((f[1].iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-12);
        }
        let x = &b.span_stations;
        assert!(((x[12] - x[11]) / (x[1] - x[0]) - 0.5).abs() < 1e-12);
        assert!(b.quality.min_scaled_jacobian > 0.3);
        // outward normal: shell elements on the upper surface near mid-chord have row 3 ≈ +Z
        for (e, conn) in m.elements.iter().enumerate() {
            if m.element_material[e] == SHELL {
                let c: Vec<f64> = (0..3)
                    .map(|k| conn.iter().map(|&n| m.nodes[n][k]).sum::<f64>() / 8.0)
                    .collect();
                if c[1].abs() < 0.02 {
                    let sign = if c[2] > 0.0 { 1.0 } else { -1.0 };
                    assert!(
                        sign * m.element_frames[e][2][2] > 0.95,
                        "element {e} normal {:?}",
                        m.element_frames[e][2]
                    );
                }
            }
        }
        assert!(
            m.element_sets["rohacell"]
                .iter()
                .all(|&e| m.element_material[e] == ROHACELL)
        );
        assert!(
            m.element_sets["honeycomb"]
                .iter()
                .all(|&e| m.element_material[e] == HONEYCOMB)
        );
    }

    /// Linear twist 10° root to tip: the tip section is the root section rotated by 10° about
    /// the X axis (reference axis): (y, z) → (y cos θ − z sin θ, y sin θ + z cos θ), nose up;
    /// checked on every node (tolerance 1e-12 m); all Jacobians stay positive.
    #[test]
    fn twist_rotates_sections() {
        let mut s = bo105(false, divs(40, 4, 8));
        s.twist_deg = 10.0;
        let b = mesh_blade(&s).unwrap();
        let n2 = b.section.nodes.len();
        let (sn, cs) = 10f64.to_radians().sin_cos();
        for i in 0..n2 {
            let (r, t) = (b.mesh.nodes[i], b.mesh.nodes[8 * n2 + i]);
            assert!(
                (t[1] - (r[1] * cs - r[2] * sn)).abs() < 1e-12
                    && (t[2] - (r[1] * sn + r[2] * cs)).abs() < 1e-12
            );
        }
        let le = (0..n2)
            .max_by(|&a, &c| b.mesh.nodes[a][1].total_cmp(&b.mesh.nodes[c][1]))
            .unwrap();
        assert!(
            b.mesh.nodes[8 * n2 + le][2] > b.mesh.nodes[le][2],
            "nose up"
        );
        assert!(b.quality.min_scaled_jacobian > 0.0);
    }

    /// Bad blade input: typed errors naming the field.
    #[test]
    fn bad_blade_input() {
        let mut s = bo105(false, divs(40, 4, 0));
        assert!(
            mesh_blade(&s)
                .unwrap_err()
                .to_string()
                .contains("divisions.span")
        );
        s.divisions.span = 4;
        s.length = f64::NAN;
        assert!(mesh_blade(&s).unwrap_err().to_string().contains("length"));
        s.length = bo105::BLADE_LENGTH_M;
        s.twist_deg = 400.0;
        assert!(
            mesh_blade(&s)
                .unwrap_err()
                .to_string()
                .contains("twist_deg")
        );
        assert!(
            divisions_for_target(&s, 10)
                .unwrap_err()
                .to_string()
                .contains("n_elements")
        );
    }
}
