//! Steps 1–4, the profile: the outer contour in the section frame ([`outer_contour`]), the
//! curvature check of its inward offset ([`check_curvature`]), the trailing-edge range
//! ([`trailing_edge_range`], a closed edge cut back to h/10) and the inner leading edge
//! ([`inner_leading_edge`]); [`offset_profile`] runs the four and gives the [`Profile`].

use super::geom::{bisect, dist};
use super::spec::CheckedSpec;
use crate::contour::Contour;
use crate::error::{MeshError, Result};

/// Samples along the contour for the curvature check and the inner-leading-edge search.
const N_SAMPLES: usize = 4000;

/// The outer contour r(s) and its inner offset r(s) − h·n(s), split at the inner leading edge
/// into a lower branch s ∈ [`s_te_l`, `s_ile`] and an upper branch s ∈ [`s_ile`, `s_te_u`].
///
/// [`s_te_l`]: Profile::s_te_l
/// [`s_ile`]: Profile::s_ile
/// [`s_te_u`]: Profile::s_te_u
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Profile {
    /// The outer profile, counter-clockwise from the lower trailing edge (section frame, m).
    pub contour: Contour,
    /// The shell thickness h (offset distance), m.
    pub h: f64,
    /// Parameter of the lower end of the profile used (the lower trailing edge, or the lower
    /// point of the cut when the trailing edge was truncated).
    pub s_te_l: f64,
    /// Parameter of the upper end of the profile used.
    pub s_te_u: f64,
    /// Parameter of the inner leading edge (largest y of the inner offset).
    pub s_ile: f64,
    /// Whether a closed trailing edge was cut back to thickness h/10.
    pub truncated: bool,
}

impl Profile {
    /// The inner offset point r(s) − h·n(s).
    pub fn inner(&self, s: f64) -> [f64; 2] {
        self.contour.offset(s, self.h)
    }
    /// Parameter on the lower inner branch where the inner curve has abscissa y.
    pub fn lower_at(&self, y: f64) -> Option<f64> {
        bisect(self.s_te_l, self.s_ile, |s| self.inner(s)[0] - y)
    }
    /// Parameter on the upper inner branch where the inner curve has abscissa y.
    pub fn upper_at(&self, y: f64) -> Option<f64> {
        bisect(self.s_ile, self.s_te_u, |s| self.inner(s)[0] - y)
    }
    /// Core height (inner upper z − inner lower z) at abscissa y.
    pub fn core_height(&self, y: f64) -> Option<f64> {
        Some(self.inner(self.upper_at(y)?)[1] - self.inner(self.lower_at(y)?)[1])
    }
}

/// The outer profile in the section frame, y = (x_ref/c − x/c)·c, z = (z/c)·c, as one spline
/// [`Contour`] from the lower trailing edge around the leading edge to the upper trailing edge;
/// also gives the parameter of the leading edge (the knot of the shared first point). Error
/// (naming `upper / lower`) when that traversal is not counter-clockwise.
pub fn outer_contour(spec: &CheckedSpec<'_>) -> Result<(Contour, f64)> {
    let spec = spec.spec();
    let c = spec.geometry.chord;
    let rf = spec.geometry.reference_chord_fraction;
    let to_yz = |p: &[f64; 2]| [(rf - p[0]) * c, p[1] * c];
    let mut pts: Vec<[f64; 2]> = spec.geometry.lower.iter().rev().map(to_yz).collect();
    pts.extend(spec.geometry.upper.iter().skip(1).map(to_yz));
    // orientation: counter-clockwise in (y, z) means positive shoelace area
    let mut area2 = 0.0;
    for k in 0..pts.len() {
        let (p, q) = (pts[k], pts[(k + 1) % pts.len()]);
        area2 += p[0] * q[1] - q[0] * p[1];
    }
    if area2 <= 0.0 {
        return Err(MeshError::invalid(
            "upper / lower",
            format!("signed profile area {:.3e} m²", 0.5 * area2),
            "the upper polyline above the lower one (positive area)",
        ));
    }
    let contour = Contour::through(&pts)?;
    let s_le = contour.knot(spec.geometry.lower.len() - 1);
    Ok((contour, s_le))
}

/// Checks that the inward offset at distance h does not fold: h·κ < 0.9 at 4001 stations
/// (κ the curvature); a [`MeshError::Geometry`] naming the radius of curvature and its x/c
/// otherwise.
pub fn check_curvature(contour: &Contour, spec: &CheckedSpec<'_>) -> Result<()> {
    let spec = spec.spec();
    let (c, h, rf) = (
        spec.geometry.chord,
        spec.geometry.shell_thickness,
        spec.geometry.reference_chord_fraction,
    );
    let s_end = contour.length();
    for k in 0..=N_SAMPLES {
        let s = s_end * k as f64 / N_SAMPLES as f64;
        let kappa = contour.curvature(s);
        if kappa * h >= 0.9 {
            let p = contour.point(s);
            return Err(MeshError::Geometry {
                what: "shell thickness vs. profile curvature",
                detail: format!(
                    "radius of curvature {:.4e} m at x/c = {:.4} is not larger than the shell thickness h = {h} m (need h·κ < 0.9)",
                    1.0 / kappa,
                    rf - p[0] / c
                ),
            });
        }
    }
    Ok(())
}

/// The parameter range (s_te_l, s_te_u) of the outer profile that is meshed, and whether it was
/// truncated: the whole contour when its trailing edge is at least h/10 thick, else the range
/// between the lower and upper points of the station where the profile is h/10 thick.
pub fn trailing_edge_range(
    contour: &Contour,
    s_le: f64,
    spec: &CheckedSpec<'_>,
) -> Result<(f64, f64, bool)> {
    let spec = spec.spec();
    let (c, h) = (spec.geometry.chord, spec.geometry.shell_thickness);
    let s_end = contour.length();
    let te_min = 0.1 * h;
    let (mut s_te_l, mut s_te_u) = (0.0, s_end);
    let mut truncated = false;
    if dist(contour.point(0.0), contour.point(s_end)) < te_min {
        truncated = true;
        let lower_at = |y: f64| bisect(0.0, s_le, |s| contour.point(s)[0] - y);
        let upper_at = |y: f64| bisect(s_le, s_end, |s| contour.point(s)[0] - y);
        let y_te = contour.point(0.0)[0].max(contour.point(s_end)[0]);
        let thick = |y: f64| -> f64 {
            match (upper_at(y), lower_at(y)) {
                (Some(su), Some(sl)) => contour.point(su)[1] - contour.point(sl)[1] - te_min,
                _ => f64::NAN,
            }
        };
        let y_cut = bisect(y_te + 1e-9 * c, y_te + 0.2 * c, thick).ok_or(MeshError::Geometry {
            what: "closed trailing edge",
            detail: "could not find the station where the profile is h/10 thick".into(),
        })?;
        s_te_l = lower_at(y_cut).unwrap_or(0.0);
        s_te_u = upper_at(y_cut).unwrap_or(s_end);
    }
    Ok((s_te_l, s_te_u, truncated))
}

/// The parameter of the inner leading edge: the largest y of the inner offset at distance `h`
/// over 4001 stations of [s_te_l, s_te_u] (`s_le`, the outer leading edge, if none is larger
/// than f64::MIN).
pub fn inner_leading_edge(contour: &Contour, h: f64, s_le: f64, s_te_l: f64, s_te_u: f64) -> f64 {
    let mut s_ile = s_le;
    let mut best = f64::MIN;
    for k in 0..=N_SAMPLES {
        let s = s_te_l + (s_te_u - s_te_l) * k as f64 / N_SAMPLES as f64;
        let y = contour.offset(s, h)[0];
        if y > best {
            best = y;
            s_ile = s;
        }
    }
    s_ile
}

/// Steps 1–4 in order: the [`Profile`] (outer contour, inner offset at the shell thickness,
/// trailing-edge range and inner leading edge) of a checked spec.
pub fn offset_profile(spec: &CheckedSpec<'_>) -> Result<Profile> {
    let h = spec.spec().geometry.shell_thickness;
    let (contour, s_le) = outer_contour(spec)?;
    check_curvature(&contour, spec)?;
    let (s_te_l, s_te_u, truncated) = trailing_edge_range(&contour, s_le, spec)?;
    let s_ile = inner_leading_edge(&contour, h, s_le, s_te_l, s_te_u);
    Ok(Profile {
        contour,
        h,
        s_te_l,
        s_te_u,
        s_ile,
        truncated,
    })
}
