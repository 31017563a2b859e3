//! The analytic NACA 4- and 5-digit sections of Abbott & von Doenhoff, *Theory of Wing
//! Sections* (1959), §6.4-6.6: the thickness polynomial with its open or closed trailing
//! edge, the 4-digit and the non-reflex 5-digit mean lines, and the surfaces offset normal to
//! the mean line at cosine-spaced chord stations.

use super::Airfoil;
use crate::error::SectionError;
use serde::{Deserialize, Serialize};

/// Which quartic coefficient of the NACA thickness distribution to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrailingEdge {
    /// Standard NACA thickness (a₄ = −0.1015): a finite trailing edge of 0.252 % chord for a
    /// 12 % section, as in the UIUC `naca23012.dat` file.
    #[default]
    Open,
    /// Modified thickness with a₄ = −0.1036, closing the trailing edge to a point.
    Closed,
}

impl TrailingEdge {
    /// The x⁴ coefficient a₄ of the NACA thickness polynomial.
    pub fn quartic_coefficient(self) -> f64 {
        match self {
            TrailingEdge::Open => -0.1015,
            TrailingEdge::Closed => -0.1036,
        }
    }
}

/// A parsed NACA designation's mean line.
#[derive(Debug, Clone, Copy)]
enum MeanLine {
    /// 4-digit: maximum camber m at chord station p (Abbott & von Doenhoff eq. 6.6).
    FourDigit { m: f64, p: f64 },
    /// 5-digit non-reflex 2x0 mean line: parameter r (named m in the literature) and k1 already
    /// scaled to the design lift coefficient (Abbott & von Doenhoff §6.6).
    FiveDigit { r: f64, k1: f64 },
}

impl MeanLine {
    /// Mean-line ordinate y_c and slope dy_c/dx at chord station x ∈ [0, 1].
    fn eval(self, x: f64) -> (f64, f64) {
        match self {
            MeanLine::FourDigit { m, p } => {
                if m == 0.0 {
                    (0.0, 0.0)
                } else if x < p {
                    (
                        m / (p * p) * (2.0 * p * x - x * x),
                        2.0 * m / (p * p) * (p - x),
                    )
                } else {
                    let q = (1.0 - p) * (1.0 - p);
                    (
                        m / q * ((1.0 - 2.0 * p) + 2.0 * p * x - x * x),
                        2.0 * m / q * (p - x),
                    )
                }
            }
            MeanLine::FiveDigit { r, k1 } => {
                if x < r {
                    (
                        k1 / 6.0 * (x.powi(3) - 3.0 * r * x * x + r * r * (3.0 - r) * x),
                        k1 / 6.0 * (3.0 * x * x - 6.0 * r * x + r * r * (3.0 - r)),
                    )
                } else {
                    (k1 * r.powi(3) / 6.0 * (1.0 - x), -k1 * r.powi(3) / 6.0)
                }
            }
        }
    }
}

/// Standard non-reflex 5-digit mean-line constants for design c_l = 0.3: (position of maximum
/// camber p, r, k1), Abbott & von Doenhoff (1959) §6.6 table.
const FIVE_DIGIT_TABLE: [(f64, f64, f64); 5] = [
    (0.05, 0.0580, 361.4),
    (0.10, 0.1260, 51.640),
    (0.15, 0.2025, 15.957),
    (0.20, 0.2900, 6.643),
    (0.25, 0.3910, 3.230),
];

fn digits_of(designation: &str) -> Result<Vec<u32>, SectionError> {
    let trimmed = designation.trim();
    let body = if trimmed.len() >= 4 && trimmed[..4].eq_ignore_ascii_case("naca") {
        trimmed[4..].trim_start_matches([' ', '-', '_'])
    } else {
        trimmed
    };
    let bad = |reason: &str| SectionError::NacaDesignation {
        designation: designation.to_string(),
        reason: reason.to_string(),
    };
    if body.is_empty() || !body.chars().all(|c| c.is_ascii_digit()) {
        return Err(bad("expected 4 or 5 digits, optionally prefixed by NACA"));
    }
    Ok(body.chars().filter_map(|c| c.to_digit(10)).collect())
}

fn parse_designation(designation: &str) -> Result<(MeanLine, f64), SectionError> {
    let d = digits_of(designation)?;
    let bad = |reason: String| SectionError::NacaDesignation {
        designation: designation.to_string(),
        reason,
    };
    match d.len() {
        4 => {
            let m = d[0] as f64 / 100.0;
            let p = d[1] as f64 / 10.0;
            let t = (d[2] * 10 + d[3]) as f64 / 100.0;
            if m > 0.0 && p == 0.0 {
                return Err(bad(format!(
                    "camber {m} with position digit 0: expected a camber position 1..9"
                )));
            }
            if t == 0.0 {
                return Err(bad("thickness 00: expected 01..99 % chord".into()));
            }
            Ok((MeanLine::FourDigit { m, p }, t))
        }
        5 => {
            let cl = 0.15 * d[0] as f64;
            let pos = d[1] as f64 / 20.0;
            let t = (d[3] * 10 + d[4]) as f64 / 100.0;
            if d[2] != 0 {
                return Err(bad(format!(
                    "reflex digit {}: only the non-reflex (0) 5-digit mean lines are supported",
                    d[2]
                )));
            }
            if t == 0.0 {
                return Err(bad("thickness 00: expected 01..99 % chord".into()));
            }
            let Some(&(_, r, k1)) = FIVE_DIGIT_TABLE.iter().find(|e| (e.0 - pos).abs() < 1e-9)
            else {
                return Err(bad(format!(
                    "camber position digit {} (p = {pos}): expected 1..5 (p = 0.05..0.25)",
                    d[1]
                )));
            };
            Ok((
                MeanLine::FiveDigit {
                    r,
                    k1: k1 * cl / 0.3,
                },
                t,
            ))
        }
        n => Err(bad(format!("{n} digits: expected 4 or 5"))),
    }
}

impl Airfoil {
    /// Generates a NACA 4-digit (`"0012"`, `"2412"`) or non-reflex 5-digit (`"23012"`) section
    /// analytically (module docs), with `points_per_side` points on each surface from the leading
    /// edge to the trailing edge (shared leading edge: 2·n − 1 points in all) placed by cosine
    /// spacing x = (1 − cos β)/2.
    pub fn naca(
        designation: &str,
        points_per_side: usize,
        trailing_edge: TrailingEdge,
    ) -> Result<Self, SectionError> {
        if points_per_side < 3 {
            return Err(SectionError::invalid(
                "points_per_side",
                points_per_side,
                "at least 3",
            ));
        }
        let (mean, t) = parse_designation(designation)?;
        let a4 = trailing_edge.quartic_coefficient();
        let n = points_per_side;
        let mut upper = Vec::with_capacity(n);
        let mut lower = Vec::with_capacity(n);
        for i in 0..n {
            let beta = std::f64::consts::PI * i as f64 / (n - 1) as f64;
            let x = 0.5 * (1.0 - beta.cos());
            let yt = 5.0
                * t
                * (0.2969 * x.sqrt() - 0.1260 * x - 0.3516 * x * x
                    + 0.2843 * x.powi(3)
                    + a4 * x.powi(4));
            let (yc, slope) = mean.eval(x);
            let (s, c) = slope.atan().sin_cos();
            upper.push([x - yt * s, yc + yt * c]);
            lower.push([x + yt * s, yc - yt * c]);
        }
        if trailing_edge == TrailingEdge::Closed {
            // y_t(1) = 0 up to round-off: make the two trailing-edge points identical.
            let te = [
                0.5 * (upper[n - 1][0] + lower[n - 1][0]),
                0.5 * (upper[n - 1][1] + lower[n - 1][1]),
            ];
            upper[n - 1] = te;
            lower[n - 1] = te;
        }
        let mut points: Vec<[f64; 2]> = upper.into_iter().rev().collect();
        points.extend(lower.into_iter().skip(1));
        let digits: String = digits_of(designation)?
            .iter()
            .map(|d| char::from_digit(*d, 10).unwrap_or('?'))
            .collect();
        Airfoil::from_points(&format!("NACA {digits}"), points)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::airfoil::interpolate;

    /// Closed form: NACA 0012 is symmetric (z_l = −z_u at equal index) and its thickness
    /// polynomial peaks at x/c ≈ 0.2998 with t/c = 0.12 (Abbott & von Doenhoff §6.4: "maximum
    /// thickness at 30 % chord"). Tolerances: symmetry to 1e-15; t/c to 2e-4 (linear
    /// interpolation between 121 cosine-spaced points); location within one point spacing (0.02).
    #[test]
    fn naca0012_symmetric_twelve_percent_at_thirty_percent() {
        let a = Airfoil::naca("0012", 121, TrailingEdge::Open).unwrap();
        let (u, l) = (a.upper(), a.lower());
        assert_eq!(u.len(), 121);
        assert_eq!(l.len(), 121);
        for (p, q) in u.iter().zip(&l) {
            assert!((p[0] - q[0]).abs() < 1e-15 && (p[1] + q[1]).abs() < 1e-15);
        }
        let (x, t) = a.max_thickness();
        assert!((t - 0.12).abs() < 2e-4, "t/c = {t}");
        assert!((x - 0.30).abs() < 0.02, "x/c = {x}");
        assert_eq!(a.name(), "NACA 0012");
    }

    /// Closed form: open TE thickness 2·5t·(0.2969 − 0.1260 − 0.3516 + 0.2843 − 0.1015)
    /// = 0.00252 for t = 0.12; closed TE: zero. Tolerance 1e-12.
    #[test]
    fn trailing_edge_variants() {
        let open = Airfoil::naca("0012", 41, TrailingEdge::Open).unwrap();
        let p = open.points();
        assert!((p[0][1] - p[p.len() - 1][1] - 0.00252).abs() < 1e-12);
        let closed = Airfoil::naca("0012", 41, TrailingEdge::Closed).unwrap();
        let p = closed.points();
        assert!((p[0][1] - p[p.len() - 1][1]).abs() < 1e-12);
    }

    /// Published ordinates: UIUC Airfoil Coordinates Database file `naca23012.dat` (the standard
    /// open-TE NACA 23012, 5-decimal data). Points taken from it: upper (0.03730, 0.04324),
    /// (0.12732, 0.06915), (0.29796, 0.07554), (0.50117, 0.06397), (0.90482, 0.01602);
    /// lower (0.01557, −0.01401), (0.12954, −0.03282), (0.29531, −0.04446), (0.49883, −0.04188).
    /// Tolerance 6e-5 chord: the file's rounding (5e-6) plus linear interpolation on our
    /// 201-point-per-side cosine grid (< 3e-5 where curvature is highest).
    #[test]
    fn naca23012_matches_uiuc_ordinates() {
        let a = Airfoil::naca("23012", 201, TrailingEdge::Open).unwrap();
        let (u, l) = (a.upper(), a.lower());
        for (x, z) in [
            (0.03730, 0.04324),
            (0.12732, 0.06915),
            (0.29796, 0.07554),
            (0.50117, 0.06397),
            (0.90482, 0.01602),
        ] {
            let got = interpolate(&u, x).unwrap();
            assert!((got - z).abs() < 6e-5, "upper x={x}: {got} vs {z}");
        }
        for (x, z) in [
            (0.01557, -0.01401),
            (0.12954, -0.03282),
            (0.29531, -0.04446),
            (0.49883, -0.04188),
        ] {
            let got = interpolate(&l, x).unwrap();
            assert!((got - z).abs() < 6e-5, "lower x={x}: {got} vs {z}");
        }
        // The file's first point is (1.00003, 0.00126): our open TE.
        let te = a.points()[0];
        assert!((te[0] - 1.00003).abs() < 1e-5 && (te[1] - 0.00126).abs() < 1e-5);
    }

    /// Closed form: the 230 mean line has its maximum at x = r(1 − √(r/3)) = 0.1499 with
    /// y_c = 0.0184 (r = 0.2025, k1 = 15.957; Abbott & von Doenhoff §6.6: "maximum camber at 15 %
    /// chord"); thickness 12 %. Tolerances: location 0.01 (grid spacing and the vertical-mid-line
    /// approximation), camber 3e-4, thickness 1e-3.
    #[test]
    fn naca23012_camber_and_thickness() {
        let a = Airfoil::naca("NACA 23012", 161, TrailingEdge::Open).unwrap();
        let (xc, c) = a.max_camber();
        assert!((xc - 0.15).abs() < 0.01, "x of max camber {xc}");
        let r: f64 = 0.2025;
        let k1 = 15.957;
        let xm = r * (1.0 - (r / 3.0).sqrt());
        let ym = k1 / 6.0 * (xm.powi(3) - 3.0 * r * xm * xm + r * r * (3.0 - r) * xm);
        assert!((c - ym).abs() < 3e-4, "camber {c} vs {ym}");
        assert!((a.thickness_ratio() - 0.12).abs() < 1e-3);
    }

    /// Closed form: the 4-digit mean line of NACA 2412 has its maximum m = 0.02 at p = 0.40
    /// (Abbott & von Doenhoff eq. 6.6); thickness 12 %. Tolerances: location 0.01 (grid),
    /// camber 2e-4 (vertical mid-line vs mean line), thickness 1e-3.
    #[test]
    fn naca2412_camber() {
        let a = Airfoil::naca("2412", 161, TrailingEdge::Closed).unwrap();
        let (x, c) = a.max_camber();
        assert!((x - 0.40).abs() < 0.01, "{x}");
        assert!((c - 0.02).abs() < 2e-4, "{c}");
        assert!((a.thickness_ratio() - 0.12).abs() < 1e-3);
    }

    #[test]
    fn bad_designations() {
        for d in [
            "",
            "12",
            "001",
            "23112",
            "26012",
            "0000",
            "NACA 2012x",
            "230120",
        ] {
            let r = Airfoil::naca(d, 21, TrailingEdge::Open);
            assert!(r.is_err(), "{d} accepted");
        }
        let e = Airfoil::naca("0012", 2, TrailingEdge::Open).unwrap_err();
        assert!(e.to_string().contains("points_per_side"));
    }
}
