//! Step 0, the input and output types and the checks of the spec on its own: [`SectionSpec`],
//! [`validate_spec`] (every field in range, before any geometry), [`divisions`] (the derived
//! element counts), and the result types [`SectionLayout`] and [`SectionMesh`].

use serde::{Deserialize, Serialize};

use super::geom::dist;
use crate::error::{MeshError, Result};
use crate::section_geometry::SectionGeometry;

/// Geometry and divisions of one blade cross-section, in SI units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SectionSpec {
    /// The section's geometry: profile, chord, reference axis, shell thickness, core split and
    /// trailing-edge cut (the fields of [`SectionGeometry`], flattened in the serialized form).
    #[serde(flatten)]
    pub geometry: SectionGeometry,
    /// Shell layers through the thickness n_t (≥ 1).
    pub shell_layers: usize,
    /// Element edges around the outer contour n_c (excluding the trailing-edge base). The nose
    /// takes n_arc of them (set by `core_thickness`, see [`SectionLayout::nose_arc`]); the rest
    /// are split evenly between upper and lower side (one is added if the rest is odd).
    pub contour: usize,
    /// Divisions n_z across the core thickness (≥ 3).
    pub core_thickness: usize,
}

/// How the section was divided (derived counts and stations), for reports and tests.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SectionLayout {
    /// Chord fraction x/c of the first core column (the aft end of the nose cap).
    pub nose_column_chord_fraction: f64,
    /// Chord fraction x/c of the core cut (start of the solid trailing-edge wedge).
    pub cut_chord_fraction: f64,
    /// Core thickness at the cut τ, m.
    pub cut_thickness: f64,
    /// Whether the trailing edge was closed (thinner than h/10) and was cut back to that thickness.
    pub trailing_edge_truncated: bool,
    /// Element edges along the inner nose curve (= shell band edges around the nose).
    pub nose_arc: usize,
    /// Ring layers of the nose O-grid.
    pub nose_ring_layers: usize,
    /// Core columns intervals from the nose column to the split (Rohacell).
    pub front_core_intervals: usize,
    /// Core column intervals from the split to the cut (honeycomb).
    pub aft_core_intervals: usize,
    /// Element edges along each outer surface across the trailing-edge wedge.
    pub wedge_intervals: usize,
    /// Actual element edges around the outer contour (excluding the trailing-edge base).
    pub contour_edges: usize,
    /// Number of quadrilaterals.
    pub quads: usize,
    /// Number of nodes.
    pub nodes: usize,
}

impl SectionLayout {
    /// The sharing of the side edges this section was meshed with (its topology's one
    /// geometry-dependent part, [`super::ColumnCounts`]).
    pub fn column_counts(&self) -> super::ColumnCounts {
        super::ColumnCounts {
            front: self.front_core_intervals,
            aft: self.aft_core_intervals,
            wedge: self.wedge_intervals,
        }
    }
}

/// The 2D section mesh, coordinates (y, z) in m in the section frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SectionMesh {
    /// Node coordinates (y, z), m.
    pub nodes: Vec<[f64; 2]>,
    /// Quadrilaterals, counter-clockwise in (y, z) (so the swept brick has a positive Jacobian).
    pub quads: Vec<[usize; 4]>,
    /// Material of each quad: [`SHELL`](super::SHELL), [`ROHACELL`](super::ROHACELL) or
    /// [`HONEYCOMB`](super::HONEYCOMB).
    pub material: Vec<usize>,
    /// Outward shell normal (y, z) of each shell quad (the nearer outer surface's normal for the
    /// trailing-edge wedge); `None` for core quads.
    pub shell_normal: Vec<Option<[f64; 2]>>,
    /// Outer boundary node indices, counter-clockwise, starting at the lower trailing edge.
    pub outer_boundary: Vec<usize>,
    /// The derived layout.
    pub layout: SectionLayout,
}

impl SectionMesh {
    /// Area of each quad (shoelace formula), m².
    pub fn quad_areas(&self) -> Vec<f64> {
        self.quads
            .iter()
            .map(|q| {
                let mut a = 0.0;
                for k in 0..4 {
                    let p = self.nodes[q[k]];
                    let r = self.nodes[q[(k + 1) % 4]];
                    a += p[0] * r[1] - r[0] * p[1];
                }
                0.5 * a
            })
            .collect()
    }

    /// Total area of the quads of material `m`, m².
    pub fn material_area(&self, m: usize) -> f64 {
        self.quad_areas()
            .iter()
            .zip(&self.material)
            .filter(|(_, mm)| **mm == m)
            .map(|(a, _)| a)
            .sum()
    }

    /// The skin of each quad: `Some` for the shell quads (the band and the trailing-edge
    /// wedge), `None` for the cores. A shell quad is on the upper skin when the outward normal
    /// of the outer surface it lies under ([`Self::shell_normal`]) points up, n_z ≥ 0, and on
    /// the lower skin when it points down: for surfaces that are graphs z(x/c), the upper
    /// surface's normal has n_z > 0 and the lower's n_z < 0, so the skins meet at the leading
    /// edge where the contour's tangent is vertical (its foremost point) and, in the wedge, on
    /// the bisector where the nearer outer surface changes (the split of
    /// `section::skin`, there by the nearest point of the outer profile).
    pub fn shell_sides(&self) -> Vec<Option<ShellSide>> {
        self.shell_normal
            .iter()
            .map(|n| {
                n.map(|n| {
                    if n[1] >= 0.0 {
                        ShellSide::Upper
                    } else {
                        ShellSide::Lower
                    }
                })
            })
            .collect()
    }
}

/// The skin of a shell element ([`SectionMesh::shell_sides`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ShellSide {
    /// Over the upper surface, from the leading edge to the trailing edge.
    Upper,
    /// Under the lower surface, from the leading edge to the trailing edge.
    Lower,
}

/// A [`SectionSpec`] whose fields passed [`validate_spec`], with the resolved cut thickness τ.
/// The geometric steps take this, so they never see an unchecked spec.
#[derive(Debug, Clone, Copy)]
pub struct CheckedSpec<'a> {
    spec: &'a SectionSpec,
    tau: f64,
}

impl<'a> CheckedSpec<'a> {
    /// The spec.
    pub fn spec(&self) -> &'a SectionSpec {
        self.spec
    }
    /// The core thickness τ at the trailing-edge cut, m (`trailing_edge_cut_thickness`, or h/2).
    pub fn cut_thickness(&self) -> f64 {
        self.tau
    }
}

fn check_finite_positive(field: &'static str, v: f64) -> Result<()> {
    if !(v.is_finite() && v > 0.0) {
        return Err(MeshError::invalid(field, v, "a finite value > 0"));
    }
    Ok(())
}

/// Checks every field of `spec` on its own (before any geometry is built): chord and shell
/// thickness finite and > 0, h < 5% of the chord, the split chord fraction in (0, 1), n_t ≥ 1,
/// n_z ≥ 3, τ finite and > 0, both polylines of ≥ 3 finite points starting at one leading-edge
/// point. Produces the [`CheckedSpec`] with τ resolved (`None` → h/2); errors are
/// [`MeshError::InvalidInput`] naming the field, the value and what was expected.
pub fn validate_spec(spec: &SectionSpec) -> Result<CheckedSpec<'_>> {
    check_finite_positive("chord", spec.geometry.chord)?;
    check_finite_positive("shell_thickness", spec.geometry.shell_thickness)?;
    if !spec.geometry.reference_chord_fraction.is_finite() {
        return Err(MeshError::invalid(
            "reference_chord_fraction",
            spec.geometry.reference_chord_fraction,
            "a finite number",
        ));
    }
    let split = spec.geometry.core_split_chord_fraction;
    if !(split.is_finite() && split > 0.0 && split < 1.0) {
        return Err(MeshError::invalid(
            "core_split_chord_fraction",
            split,
            "a chord fraction in (0, 1)",
        ));
    }
    if spec.shell_layers < 1 {
        return Err(MeshError::invalid(
            "shell_layers",
            spec.shell_layers,
            "at least 1",
        ));
    }
    if spec.core_thickness < 3 {
        return Err(MeshError::invalid(
            "core_thickness",
            spec.core_thickness,
            "at least 3 divisions",
        ));
    }
    let c = spec.geometry.chord;
    let h = spec.geometry.shell_thickness;
    if h >= 0.05 * c {
        return Err(MeshError::invalid(
            "shell_thickness",
            h,
            format!("less than 5% of the chord ({} m)", 0.05 * c),
        ));
    }
    let tau = spec.geometry.trailing_edge_cut_thickness.unwrap_or(0.5 * h);
    check_finite_positive("trailing_edge_cut_thickness", tau)?;
    for (field, poly) in [
        ("upper", &spec.geometry.upper),
        ("lower", &spec.geometry.lower),
    ] {
        if poly.len() < 3 {
            return Err(MeshError::invalid(
                field,
                format!("{} points", poly.len()),
                "at least 3 points, leading edge to trailing edge",
            ));
        }
        if let Some(p) = poly
            .iter()
            .find(|p| !(p[0].is_finite() && p[1].is_finite()))
        {
            return Err(MeshError::invalid(
                field,
                format!("point {p:?}"),
                "finite (x/c, z/c)",
            ));
        }
    }
    let (u0, l0) = (spec.geometry.upper[0], spec.geometry.lower[0]);
    if dist(u0, l0) > 1e-6 {
        return Err(MeshError::invalid(
            "upper[0] / lower[0]",
            format!("{u0:?} / {l0:?}"),
            "both polylines to start at the same leading-edge point",
        ));
    }
    Ok(CheckedSpec { spec, tau })
}

/// Element counts derived from the spec's divisions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub struct Divisions {
    /// Shell layers n_t.
    pub shell_layers: usize,
    /// Divisions across the core n_z.
    pub core_thickness: usize,
    /// Ring layers of the nose O-grid n_r = max(⌊(n_z + 2)/6⌋, 1).
    pub nose_ring_layers: usize,
    /// Divisions across the nose O-grid's central block n_zc = n_z − 2 n_r.
    pub nose_block_height: usize,
    /// Divisions of the central block toward the nose n_d = max(⌈n_zc/2⌉, 1).
    pub nose_block_depth: usize,
    /// Edges along the inner nose curve n_arc = 2 n_d + n_zc.
    pub nose_arc: usize,
    /// Edges along each of the upper and lower side, aft of the nose: ⌈(n_c − n_arc)/2⌉.
    pub side: usize,
}

/// Derives the element counts ([`Divisions`]) from n_t, n_z and n_c; error (naming `contour`)
/// when n_c < n_arc + 6, too few edges for the nose and both sides.
pub fn divisions(spec: &CheckedSpec<'_>) -> Result<Divisions> {
    let spec = spec.spec();
    let nt = spec.shell_layers;
    let nz = spec.core_thickness;
    let nr = ((nz + 2) / 6).max(1);
    let nzc = nz - 2 * nr;
    let nd = nzc.div_ceil(2).max(1);
    let n_arc = 2 * nd + nzc;
    if spec.contour < n_arc + 6 {
        return Err(MeshError::invalid(
            "contour",
            spec.contour,
            format!(
                "at least n_arc + 6 = {} edges (the nose takes n_arc = {n_arc} with core_thickness = {nz})",
                n_arc + 6
            ),
        ));
    }
    let n_side = (spec.contour - n_arc).div_ceil(2);
    Ok(Divisions {
        shell_layers: nt,
        core_thickness: nz,
        nose_ring_layers: nr,
        nose_block_height: nzc,
        nose_block_depth: nd,
        nose_arc: n_arc,
        side: n_side,
    })
}
