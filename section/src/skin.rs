//! The two skins of the shell: a lower-skin lay-up of its own ([`SkinLayup`]) and where the
//! upper skin ends and the lower begins ([`Skin::of_point`]).
//!
//! # Bending-twist (CAS) lay-ups
//!
//! A ply angle is measured from the span axis x toward the contour tangent s traversed
//! counter-clockwise in the section frame (y to the leading edge, z up; `section::anisotropic`).
//! Going counter-clockwise the tangent points to the leading edge (+y) on the lower skin and
//! to the trailing edge (−y) on the upper skin, so a ply at +θ on the upper skin and one at −θ
//! on the lower skin are the same fibre direction seen from above: mirrored angles in the
//! contour frame make the circumferentially asymmetric stiffness (CAS) that couples flap
//! bending with twist (Chandra, Stemple & Chopra, J. Aircraft 27(7), 1990). The same angle all
//! round the contour is the CUS lay-up (extension-twist).
//!
//! # The split
//!
//! A point of the shell belongs to the **upper skin** when its nearest point on the outer
//! profile lies on the upper surface, and to the **lower skin** when it lies on the lower
//! surface; a tie (the bisector at the nose, at the trailing edge) is upper. The upper and
//! lower surfaces are the airfoil's, split at its leading edge, the foremost point of the
//! profile (smallest x/c; the first point of both `SectionLayout::outer_upper` and
//! `outer_lower`) and at the trailing edge. So the skins meet on the bisector of the nose at
//! the leading edge and on the bisector of the solid trailing-edge wedge at the trailing edge.
//! Every model applies it to the centroid of its shell elements (section triangles, 3D
//! bricks through their section quads) and the thin-walled closed form to the midpoint of each
//! edge of the shell's mid-line.

use crate::error::SectionError;
use crate::geometry::Point;
use crate::laminate::{Laminate, Ply, PlyMaterial};
use crate::layout::SectionLayout;
use crate::spec::SectionSpec;
use serde::{Deserialize, Serialize};

/// The lay-up of one skin: ply angles (inner → outer, equal thicknesses summing to the
/// shell's) and, optionally, one material per ply.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SkinLayup {
    /// Ply angles from the span axis toward the counter-clockwise contour tangent, degrees,
    /// inner → outer (module docs: mirrored angles on the two skins are a CAS lay-up).
    pub plies_deg: Vec<f64>,
    /// One material per entry of `plies_deg`; empty (the default): every ply is the shell's
    /// `material`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub ply_materials: Vec<PlyMaterial>,
}

/// Which skin of the shell (module docs for the split).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Skin {
    /// From the leading edge over the upper surface to the trailing edge.
    Upper,
    /// From the leading edge under the lower surface to the trailing edge.
    Lower,
}

/// Squared distance from `q` to the polyline `curve`.
fn distance2_to_polyline(q: Point, curve: &[Point]) -> f64 {
    let mut best = f64::INFINITY;
    for w in curve.windows(2) {
        let (a, b) = (w[0], w[1]);
        let d = [b[0] - a[0], b[1] - a[1]];
        let l2 = d[0] * d[0] + d[1] * d[1];
        let t = if l2 > 0.0 {
            (((q[0] - a[0]) * d[0] + (q[1] - a[1]) * d[1]) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let p = [a[0] + t * d[0], a[1] + t * d[1]];
        best = best.min((q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2));
    }
    if curve.len() == 1 {
        best = (q[0] - curve[0][0]).powi(2) + (q[1] - curve[0][1]).powi(2);
    }
    best
}

impl Skin {
    /// The skin of the shell point `q` (module docs): `Upper` when `q` is at least as near to
    /// the outer upper surface `upper` as to the outer lower surface `lower` (both polylines
    /// from the leading edge to the trailing edge), else `Lower`.
    pub fn of_point(q: Point, upper: &[Point], lower: &[Point]) -> Skin {
        if distance2_to_polyline(q, upper) <= distance2_to_polyline(q, lower) {
            Skin::Upper
        } else {
            Skin::Lower
        }
    }

    /// The skin's name in meshes and decks (`upper`, `lower`).
    pub const fn name(self) -> &'static str {
        match self {
            Skin::Upper => "upper",
            Skin::Lower => "lower",
        }
    }
}

/// A laminate of equal plies of total thickness `thickness`: all of `material`, or of
/// `ply_materials` ply by ply; errors name `{prefix}.plies_deg[k]`, `{prefix}.ply_materials`.
pub(crate) fn build_laminate(
    prefix: &str,
    material: PlyMaterial,
    thickness: f64,
    plies_deg: &[f64],
    ply_materials: &[PlyMaterial],
) -> Result<Laminate, SectionError> {
    if plies_deg.is_empty() {
        return Err(SectionError::invalid(
            &format!("{prefix}.plies_deg"),
            "[]",
            "at least one ply angle",
        ));
    }
    for (k, a) in plies_deg.iter().enumerate() {
        if !a.is_finite() {
            return Err(SectionError::invalid(
                &format!("{prefix}.plies_deg[{k}]"),
                a,
                "a finite angle in degrees",
            ));
        }
    }
    if ply_materials.is_empty() {
        return Laminate::uniform(material, thickness, plies_deg);
    }
    let n = plies_deg.len();
    if ply_materials.len() != n {
        return Err(SectionError::invalid(
            &format!("{prefix}.ply_materials"),
            format!("{} materials", ply_materials.len()),
            &format!("one material per ply angle ({n})"),
        ));
    }
    for (k, m) in ply_materials.iter().enumerate() {
        m.validate(&format!("{prefix}.ply_materials[{k}]"))?;
    }
    let t = thickness / n as f64;
    Laminate::new(
        (0..n)
            .map(|k| Ply {
                material: ply_materials[k],
                thickness: t,
                angle_deg: plies_deg[k],
            })
            .collect(),
    )
}

impl SectionSpec {
    /// The lower skin's laminate: [`crate::spec::ShellSpec::lower`] with the shell's thickness
    /// and material, or the shell's laminate when no lower lay-up is given. Errors name
    /// `shell.lower.plies_deg[k]`, `shell.lower.ply_materials[k]`.
    pub fn lower_laminate(&self) -> Result<Laminate, SectionError> {
        match &self.shell.lower {
            None => self.laminate(),
            Some(l) => {
                self.laminate()?;
                build_laminate(
                    "shell.lower",
                    self.shell.material,
                    self.shell.thickness,
                    &l.plies_deg,
                    &l.ply_materials,
                )
            }
        }
    }

    /// Whether the lower skin has a lay-up of its own that differs from the upper skin's
    /// (plies or ply materials); `false` for a shell of one lay-up, as the Bo 105's.
    pub fn has_lower_skin(&self) -> bool {
        match &self.shell.lower {
            None => false,
            Some(l) => {
                let n = l.plies_deg.len();
                let same_material = (0..n.max(self.shell.plies_deg.len()))
                    .all(|k| self.lower_ply_material(k) == self.shell.ply_material(k));
                l.plies_deg != self.shell.plies_deg || !same_material
            }
        }
    }

    /// The laminate of `skin` ([`Self::laminate`] or [`Self::lower_laminate`]).
    pub fn skin_laminate(&self, skin: Skin) -> Result<Laminate, SectionError> {
        match skin {
            Skin::Upper => self.laminate(),
            Skin::Lower => self.lower_laminate(),
        }
    }

    /// The wall laminates of the closed mid-line `midline` of `layout`'s shell (edge k from
    /// point k to point k + 1, the last edge closing the loop), as the thin-walled closed form
    /// `crate::anisotropic::thin_walled::thin_walled_stiffness` takes them: one laminate for
    /// the whole wall when the shell has no lower skin of its own, else one per edge, the
    /// laminate of the skin of the edge's midpoint (module docs: the split).
    pub fn midline_laminates(
        &self,
        layout: &SectionLayout,
        midline: &[Point],
    ) -> Result<Vec<Laminate>, SectionError> {
        let upper = self.laminate()?;
        if !self.has_lower_skin() {
            return Ok(vec![upper]);
        }
        let lower = self.lower_laminate()?;
        let n = midline.len();
        Ok((0..n)
            .map(|k| {
                let (a, b) = (midline[k], midline[(k + 1) % n]);
                let mid = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
                match Skin::of_point(mid, &layout.outer_upper, &layout.outer_lower) {
                    Skin::Upper => upper.clone(),
                    Skin::Lower => lower.clone(),
                }
            })
            .collect())
    }

    /// The material of ply `k` of the lower skin.
    fn lower_ply_material(&self, k: usize) -> PlyMaterial {
        match &self.shell.lower {
            None => self.shell.ply_material(k),
            Some(l) => l
                .ply_materials
                .get(k)
                .copied()
                .unwrap_or(self.shell.material),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The split at the nose and the trailing edge of a symmetric profile: points above the
    /// chord are upper, below lower, on it (the bisector) upper.
    #[test]
    fn split_by_the_nearest_surface() {
        let upper = [[0.0, 0.0], [-0.5, 0.05], [-1.0, 0.0]];
        let lower = [[0.0, 0.0], [-0.5, -0.05], [-1.0, 0.0]];
        assert_eq!(Skin::of_point([-0.5, 0.04], &upper, &lower), Skin::Upper);
        assert_eq!(Skin::of_point([-0.5, -0.04], &upper, &lower), Skin::Lower);
        assert_eq!(Skin::of_point([-0.01, -0.001], &upper, &lower), Skin::Lower);
        assert_eq!(Skin::of_point([-0.5, 0.0], &upper, &lower), Skin::Upper);
    }

    /// No lower lay-up (the Bo 105): the lower laminate is the shell's, bit for bit; a
    /// mirrored one is a lower skin of its own; bad lower plies are named.
    #[test]
    fn lower_lay_up_defaults_to_the_shell_and_is_validated() {
        let mut s = SectionSpec::default();
        assert!(!s.has_lower_skin());
        assert_eq!(s.lower_laminate().unwrap(), s.laminate().unwrap());
        s.shell.lower = Some(SkinLayup {
            plies_deg: s.shell.plies_deg.clone(),
            ply_materials: Vec::new(),
        });
        assert!(!s.has_lower_skin());
        s.shell.plies_deg = vec![20.0; 4];
        s.shell.lower = Some(SkinLayup {
            plies_deg: vec![-20.0; 4],
            ply_materials: Vec::new(),
        });
        assert!(s.has_lower_skin());
        s.validate().unwrap();
        let a = s.lower_laminate().unwrap().abd().a;
        assert!(a[0][2] < 0.0 && s.laminate().unwrap().abd().a[0][2] > 0.0);
        s.shell.lower.as_mut().unwrap().plies_deg[2] = f64::NAN;
        let e = s.validate().unwrap_err().to_string();
        assert!(e.contains("shell.lower.plies_deg[2]"), "{e}");
        s.shell.lower.as_mut().unwrap().plies_deg = vec![-20.0; 4];
        s.shell.lower.as_mut().unwrap().ply_materials = vec![s.shell.material];
        let e = s.validate().unwrap_err().to_string();
        assert!(e.contains("shell.lower.ply_materials"), "{e}");
    }
}
