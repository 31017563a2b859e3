//! Airfoil contours: the analytic NACA 4- and 5-digit generators and the Selig / Lednicer `.dat`
//! readers of the UIUC Airfoil Coordinates Database.
//!
//! An [`Airfoil`] stores chord-normalized coordinates (x/c, z/c) in Selig order: from the trailing
//! edge over the upper surface to the leading edge and back along the lower surface to the
//! trailing edge. The leading edge is the point of minimum x/c.
//!
//! The NACA formulas are those of Abbott & von Doenhoff, *Theory of Wing Sections* (1959),
//! §6.4 (thickness), §6.5-6.6 (4-digit and 5-digit mean lines):
//! y_t = 5t (0.2969√x − 0.1260x − 0.3516x² + 0.2843x³ + a₄x⁴) with a₄ = −0.1015 (standard, open
//! trailing edge of thickness 0.0021·10t) or −0.1036 (closed trailing edge); the surfaces are
//! offset normal to the mean line: x_u = x − y_t sin θ, z_u = y_c + y_t cos θ,
//! x_l = x + y_t sin θ, z_l = y_c − y_t cos θ with tan θ = dy_c/dx.
//!
//! The NACA generators are in `naca` ([`Airfoil::naca`], [`TrailingEdge`]), the `.dat`
//! reading and writing in `selig` ([`Airfoil::from_selig`], [`Airfoil::to_selig`]).

use crate::error::SectionError;
use serde::{Deserialize, Serialize};

mod naca;
mod selig;

pub use naca::TrailingEdge;

/// Minimum number of contour points accepted.
pub const MIN_POINTS: usize = 5;
/// Distance from x/c = 1 within which the first and last contour points must lie.
pub const CLOSURE_TOLERANCE: f64 = 0.02;

/// A chord-normalized airfoil contour in Selig order (TE → upper → LE → lower → TE).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Airfoil {
    name: String,
    points: Vec<[f64; 2]>,
}

impl Airfoil {
    /// Builds an airfoil from Selig-ordered points after validating them (see [`Airfoil::validate`]).
    pub fn from_points(name: &str, points: Vec<[f64; 2]>) -> Result<Self, SectionError> {
        let a = Airfoil {
            name: name.to_string(),
            points,
        };
        a.validate()?;
        Ok(a)
    }

    /// Checks the contour: at least [`MIN_POINTS`] points, all finite, both ends within
    /// [`CLOSURE_TOLERANCE`] of x/c = 1, no two non-adjacent segments of the closed polygon
    /// (the trailing-edge gap closes it) crossing, and counter-clockwise (Selig order: a
    /// positive shoelace area). Errors name the offending point or segments.
    pub fn validate(&self) -> Result<(), SectionError> {
        let p = &self.points;
        if p.len() < MIN_POINTS {
            return Err(SectionError::TooFewPoints {
                name: self.name.clone(),
                count: p.len(),
                min: MIN_POINTS,
            });
        }
        for (index, q) in p.iter().enumerate() {
            if !(q[0].is_finite() && q[1].is_finite()) {
                return Err(SectionError::NonFinitePoint {
                    name: self.name.clone(),
                    index,
                    x: q[0],
                    z: q[1],
                });
            }
        }
        for index in [0, p.len() - 1] {
            if (p[index][0] - 1.0).abs() > CLOSURE_TOLERANCE {
                return Err(SectionError::NotClosed {
                    name: self.name.clone(),
                    index,
                    x: p[index][0],
                    tolerance: CLOSURE_TOLERANCE,
                });
            }
        }
        if let Some((i, j, x)) = crate::geometry::first_self_intersection(p) {
            return Err(SectionError::SelfIntersecting {
                name: self.name.clone(),
                first: i,
                first_end: (i + 1) % p.len(),
                second: j,
                x: x[0],
                z: x[1],
            });
        }
        // Shoelace area: positive for Selig's counter-clockwise order.
        let signed_area = 0.5
            * (0..p.len())
                .map(|i| {
                    let (a, b) = (p[i], p[(i + 1) % p.len()]);
                    a[0] * b[1] - b[0] * a[1]
                })
                .sum::<f64>();
        if signed_area < 0.0 {
            return Err(SectionError::Clockwise {
                name: self.name.clone(),
                signed_area,
            });
        }
        Ok(())
    }

    /// The airfoil's name (first line of a `.dat` file, or `NACA dddd[d]`).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// All points in Selig order.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.points
    }

    /// Index of the leading-edge point (minimum x/c; the first one on ties).
    pub fn leading_edge_index(&self) -> usize {
        let mut best = 0;
        for (i, q) in self.points.iter().enumerate() {
            if q[0] < self.points[best][0] {
                best = i;
            }
        }
        best
    }

    /// Upper surface from the leading edge to the trailing edge, (x/c, z/c).
    pub fn upper(&self) -> Vec<[f64; 2]> {
        let le = self.leading_edge_index();
        self.points[..=le].iter().rev().copied().collect()
    }

    /// Lower surface from the leading edge to the trailing edge, (x/c, z/c).
    pub fn lower(&self) -> Vec<[f64; 2]> {
        self.points[self.leading_edge_index()..].to_vec()
    }

    /// Maximum thickness (z_upper − z_lower at equal x/c, measured normal to the chord) and its
    /// chord station, as (x/c, t/c). Evaluated at every upper-surface point, the lower surface
    /// interpolated linearly.
    pub fn max_thickness(&self) -> (f64, f64) {
        let lower = self.lower();
        let mut best = (0.0, 0.0);
        for q in self.upper() {
            if let Some(zl) = interpolate(&lower, q[0]) {
                let t = q[1] - zl;
                if t > best.1 {
                    best = (q[0], t);
                }
            }
        }
        best
    }

    /// Maximum thickness ratio t/c (see [`Airfoil::max_thickness`]).
    pub fn thickness_ratio(&self) -> f64 {
        self.max_thickness().1
    }

    /// Maximum camber of the mid-line (z_upper + z_lower)/2 at equal x/c and its station, as
    /// (x/c, camber/c). (This vertical mid-line approximates the NACA mean line, which lies
    /// midway normal to itself; the two differ by O(t·θ²).)
    pub fn max_camber(&self) -> (f64, f64) {
        let lower = self.lower();
        let mut best = (0.0, f64::NEG_INFINITY);
        for q in self.upper() {
            if let Some(zl) = interpolate(&lower, q[0]) {
                let c = 0.5 * (q[1] + zl);
                if c > best.1 {
                    best = (q[0], c);
                }
            }
        }
        best
    }
}

/// Linear interpolation of z at `x` on a polyline whose x increases monotonically; `None` outside.
pub fn interpolate(curve: &[[f64; 2]], x: f64) -> Option<f64> {
    for w in curve.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (lo, hi) = if a[0] <= b[0] { (a, b) } else { (b, a) };
        if x >= lo[0] && x <= hi[0] {
            if hi[0] == lo[0] {
                return Some(0.5 * (lo[1] + hi[1]));
            }
            let s = (x - lo[0]) / (hi[0] - lo[0]);
            return Some(lo[1] + s * (hi[1] - lo[1]));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation_errors_name_the_point() {
        let e = Airfoil::from_points("x", vec![[1.0, 0.0], [0.0, 0.0], [1.0, 0.0]]).unwrap_err();
        assert!(
            matches!(e, SectionError::TooFewPoints { count: 3, .. }),
            "{e}"
        );
        let pts = vec![
            [1.0, 0.0],
            [0.5, 0.1],
            [0.0, f64::NAN],
            [0.5, -0.1],
            [1.0, 0.0],
        ];
        let e = Airfoil::from_points("x", pts).unwrap_err();
        assert!(
            matches!(e, SectionError::NonFinitePoint { index: 2, .. }),
            "{e}"
        );
        let pts = vec![[1.0, 0.0], [0.5, 0.1], [0.0, 0.0], [0.5, -0.1], [0.6, 0.0]];
        let e = Airfoil::from_points("x", pts).unwrap_err();
        assert!(matches!(e, SectionError::NotClosed { index: 4, .. }), "{e}");
        // Upper and lower swapped halfway: a bow tie.
        let pts = vec![
            [1.0, 0.0],
            [0.5, -0.1],
            [0.25, 0.1],
            [0.0, 0.0],
            [0.25, -0.1],
            [0.5, 0.1],
            [1.0, 0.0],
        ];
        let e = Airfoil::from_points("x", pts).unwrap_err();
        assert!(matches!(e, SectionError::SelfIntersecting { .. }), "{e}");
        let e = Airfoil::from_selig("name\n1.0 0.0\n0.5 abc\n").unwrap_err();
        assert!(matches!(e, SectionError::Parse { line: 3, .. }), "{e}");
        let e = Airfoil::from_selig_file("/nonexistent/foil.dat").unwrap_err();
        assert!(e.to_string().contains("/nonexistent/foil.dat"));
        // Lower surface first: clockwise, named as such (and the line of its first point).
        let cw = "cw\n1.0 0.0\n0.5 -0.1\n0.0 0.0\n0.5 0.1\n1.0 0.0\n";
        let e = Airfoil::from_selig(cw).unwrap_err().to_string();
        assert!(e.contains("clockwise") && e.contains("line 2"), "{e}");
        // A point that is not closed is named by its line in the file.
        let open = "o\n\n1.0 0.0\n0.5 0.1\n0.0 0.0\n0.5 -0.1\n0.6 0.0\n";
        let e = Airfoil::from_selig(open).unwrap_err().to_string();
        assert!(e.contains("line 7") && e.contains("0.6"), "{e}");
    }
}
