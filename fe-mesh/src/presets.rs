//! Size presets of the blade mesh and balanced divisions for a target element count.

use serde::{Deserialize, Serialize};

use crate::blade::{BladeMeshSpec, MeshDivisions};
use crate::error::{MeshError, Result};
use crate::section_mesh::mesh_section;

/// Size presets of the blade mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MeshPreset {
    /// About 3,000 elements.
    Coarse,
    /// About 15,000 elements.
    Medium,
    /// About 60,000 elements.
    Fine,
    /// About 252,000 elements, the paper's converged C3D8R mesh (§2.2.4).
    Paper,
}

impl std::str::FromStr for MeshPreset {
    type Err = MeshError;
    /// Parses `coarse`, `medium`, `fine` or `paper` (case-insensitive).
    fn from_str(s: &str) -> Result<Self> {
        match s.to_ascii_lowercase().as_str() {
            "coarse" => Ok(MeshPreset::Coarse),
            "medium" => Ok(MeshPreset::Medium),
            "fine" => Ok(MeshPreset::Fine),
            "paper" => Ok(MeshPreset::Paper),
            _ => Err(MeshError::invalid(
                "mesh preset",
                s,
                "one of coarse, medium, fine, paper",
            )),
        }
    }
}

impl MeshPreset {
    /// Target element count of the preset.
    pub fn target_elements(self) -> usize {
        match self {
            MeshPreset::Coarse => 3_000,
            MeshPreset::Medium => 15_000,
            MeshPreset::Fine => 60_000,
            MeshPreset::Paper => 252_000,
        }
    }

    /// Divisions for this preset on the given blade ([`divisions_for_target`]).
    pub fn divisions(self, spec: &BladeMeshSpec) -> Result<MeshDivisions> {
        divisions_for_target(spec, self.target_elements())
    }
}

/// Fewest contour edges [`divisions_for_target`] uses (below this the polygonal section
/// misrepresents the profile area by more than about 1%); for small targets the span
/// elements get longer instead.
pub const MIN_CONTOUR_EDGES: usize = 20;

/// Largest span element length over shell layer thickness aimed at by [`divisions_for_target`].
pub const MAX_SHELL_SPAN_ASPECT: f64 = 18.0;

/// Balanced divisions for about `n_elements` bricks on the blade of `spec` (its `divisions`
/// are ignored except `shell_layers`, default 1 if 0).
///
/// For an in-plane element size Δ: n_c = perimeter/Δ (equal sizes around the contour),
/// n_z = max(3, core height/Δ), span element length min(3Δ, 18·h/n_t) (shell aspect ratio along the
/// span ≤ 18). Δ is found by bisection on the exact section quad count, then n_s is set so that
/// (quads per section)·n_s is closest to the target. For small targets the span length may
/// exceed 18·h/n_t.
pub fn divisions_for_target(spec: &BladeMeshSpec, n_elements: usize) -> Result<MeshDivisions> {
    if n_elements < 100 {
        return Err(MeshError::invalid("n_elements", n_elements, "at least 100"));
    }
    let nt = spec.divisions.shell_layers.max(1);
    let c = spec.section.chord;
    let h = spec.section.shell_thickness;
    if !(c.is_finite()
        && c > 0.0
        && h.is_finite()
        && h > 0.0
        && spec.length.is_finite()
        && spec.length > 0.0)
    {
        return Err(MeshError::invalid(
            "chord / shell_thickness / length",
            format!("{c} / {h} / {}", spec.length),
            "finite and > 0",
        ));
    }
    let mut perimeter = 0.0;
    for poly in [&spec.section.upper, &spec.section.lower] {
        for w in poly.windows(2) {
            perimeter += c * ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
        }
    }
    // thickest profile (vertical distance), by linear interpolation of the lower polyline
    let lower_z = |x: f64| -> Option<f64> {
        spec.section
            .lower
            .windows(2)
            .find(|w| (w[0][0] - x) * (w[1][0] - x) <= 0.0 && w[0][0] != w[1][0])
            .map(|w| {
                let t = (x - w[0][0]) / (w[1][0] - w[0][0]);
                w[0][1] + t * (w[1][1] - w[0][1])
            })
    };
    let thick = spec
        .section
        .upper
        .iter()
        .filter_map(|p| lower_z(p[0]).map(|zl| (p[1] - zl) * c))
        .fold(0.0, f64::max);
    let core_h = (thick - 2.0 * h).max(h);
    let divisions_at = |delta: f64| -> Result<(MeshDivisions, usize)> {
        let nz = ((core_h / delta).round() as usize).max(3);
        let nr = ((nz + 2) / 6).max(1);
        let nzc = nz - 2 * nr;
        let n_arc = 2 * nzc.div_ceil(2).max(1) + nzc;
        let nc = ((perimeter / delta).round() as usize).max(n_arc + 6);
        let span_len = (3.0 * delta).min(MAX_SHELL_SPAN_ASPECT * h / nt as f64);
        let ns = ((spec.length / span_len).ceil() as usize).max(1);
        let d = MeshDivisions {
            shell_layers: nt,
            contour: nc,
            core_thickness: nz,
            span: ns,
            span_grading: 1.0,
        };
        let mut s = spec.clone();
        s.divisions = d;
        let quads = mesh_section(&s.section_spec())?.quads.len();
        Ok((d, quads))
    };
    let count = |delta: f64| -> Result<usize> {
        let (d, q) = divisions_at(delta)?;
        Ok(q * d.span)
    };
    let (mut lo, mut hi) = (
        (perimeter / 4000.0).ln(),
        (perimeter / MIN_CONTOUR_EDGES as f64).ln(),
    );
    if count(hi.exp())? < n_elements {
        for _ in 0..22 {
            let mid = 0.5 * (lo + hi);
            if count(mid.exp())? > n_elements {
                lo = mid;
            } else {
                hi = mid;
            }
        }
    }
    // pick the better of the two brackets
    let (d_lo, q_lo) = divisions_at(lo.exp())?;
    let (d_hi, q_hi) = divisions_at(hi.exp())?;
    let err = |d: &MeshDivisions, q: usize| (d.span * q).abs_diff(n_elements);
    let (mut d, q) = if err(&d_lo, q_lo) < err(&d_hi, q_hi) {
        (d_lo, q_lo)
    } else {
        (d_hi, q_hi)
    };
    d.span = ((n_elements as f64 / q as f64).round() as usize).max(1);
    Ok(d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blade::mesh_blade;
    use crate::blade::test_specs::{bo105, divs};
    use crate::topology::face_census;

    /// Preset element counts: reference = the preset's target (252,000 for Paper, the paper's
    /// §2.2.4 count); tolerance 2% (the count is (quads per section)·n_s, n_s rounded).
    /// Quality of every preset's section, swept over one span element of the preset's span
    /// length: positive scaled Jacobian (required), ≥ 0.3 (a bound on the mesher's
    /// nose/wedge design, measured 0.58–0.75), both NACA 0012 and 23012.
    #[test]
    fn presets_counts_and_section_quality() {
        for cambered in [false, true] {
            let s = bo105(cambered, divs(60, 6, 10));
            for p in [
                MeshPreset::Coarse,
                MeshPreset::Medium,
                MeshPreset::Fine,
                MeshPreset::Paper,
            ] {
                let d = p.divisions(&s).unwrap();
                let mut one = s.clone();
                one.divisions = d;
                one.divisions.span = 1;
                one.length = s.length / d.span as f64;
                let b = mesh_blade(&one).unwrap();
                let total = b.section.quads.len() * d.span;
                let target = p.target_elements();
                assert!(
                    total.abs_diff(target) as f64 <= 0.02 * target as f64,
                    "{p:?}: {total} vs {target}"
                );
                if p != MeshPreset::Coarse {
                    // shell aspect along the span: span length over the 2 mm shell ≤ 18 (+ rounding)
                    assert!(
                        s.length / d.span as f64 <= 18.5 * s.section.shell_thickness,
                        "{p:?}: {d:?}"
                    );
                }
                // balanced contour: no shell-band edge along the outer profile longer than 2.5×
                // the mean (perimeter / n_c)
                let outer = &b.section.outer_boundary;
                let edges: Vec<f64> = outer
                    .windows(2)
                    .map(|w| {
                        let (a, c) = (b.section.nodes[w[0]], b.section.nodes[w[1]]);
                        ((a[0] - c[0]).powi(2) + (a[1] - c[1]).powi(2)).sqrt()
                    })
                    .collect();
                let n_profile = b.section.layout.contour_edges;
                let mean = edges[..n_profile].iter().sum::<f64>() / n_profile as f64;
                let longest = edges[..n_profile].iter().cloned().fold(0.0, f64::max);
                assert!(
                    longest <= 2.5 * mean,
                    "{p:?}: longest contour edge {longest} vs mean {mean}"
                );
                assert!(
                    b.quality.min_scaled_jacobian >= 0.3,
                    "{p:?}: {:?}",
                    b.quality
                );
                eprintln!(
                    "{p:?} cambered={cambered}: {d:?}, {} quads/section, {total} elements, {:?}, max AR by material {:?}",
                    b.section.quads.len(),
                    b.quality,
                    b.max_aspect_ratio_by_material
                );
            }
        }
    }

    /// Every preset meshed in full on both airfoils, timed (run with `--ignored`; about 10 s):
    /// element count within 2% of the target, conforming (no face in more than two elements).
    #[test]
    #[ignore]
    fn presets_full_mesh_timed() {
        for cambered in [true, false] {
            for p in [
                MeshPreset::Coarse,
                MeshPreset::Medium,
                MeshPreset::Fine,
                MeshPreset::Paper,
            ] {
                let s = bo105(cambered, divs(40, 4, 8));
                let t0 = std::time::Instant::now();
                let d = p.divisions(&s).unwrap();
                let t1 = std::time::Instant::now();
                let b = mesh_blade(&BladeMeshSpec { divisions: d, ..s }).unwrap();
                let t2 = std::time::Instant::now();
                let census = face_census(&b.mesh);
                assert_eq!(census.over_shared, 0);
                let target = p.target_elements();
                assert!(b.mesh.n_elements().abs_diff(target) as f64 <= 0.02 * target as f64);
                eprintln!(
                    "{p:?} cambered={cambered}: {d:?} elements {} nodes {} divisions {:?} mesh+validate {:?} min SJ {:.3} max AR {:.1} mean AR {:.1} max AR by material {:?}",
                    b.mesh.n_elements(),
                    b.mesh.n_nodes(),
                    t1 - t0,
                    t2 - t1,
                    b.quality.min_scaled_jacobian,
                    b.quality.max_aspect_ratio,
                    b.quality.mean_aspect_ratio,
                    b.max_aspect_ratio_by_material
                );
            }
        }
    }
}
