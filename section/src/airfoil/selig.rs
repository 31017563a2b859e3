//! The UIUC Airfoil Coordinates Database's `.dat` formats: Selig (a name line, then the contour
//! from the trailing edge over the upper surface and back along the lower) and Lednicer (the
//! two point counts, then each surface from the leading edge), read into an [`Airfoil`], and
//! Selig text written from one.

use std::path::Path;

use super::Airfoil;
use crate::error::SectionError;

impl Airfoil {
    /// Reads a UIUC `.dat` text: a name line (optional: a first line of two numbers is a point,
    /// and the file's stem names the airfoil), then coordinate pairs in Selig order; the Lednicer
    /// variant (a line with the two point counts, then the upper and the lower surface each from
    /// the leading edge) is recognised and converted. Blank lines are skipped.
    pub fn from_selig(text: &str) -> Result<Self, SectionError> {
        Self::parse(text, "<text>")
    }

    /// Reads a UIUC `.dat` file (see [`Airfoil::from_selig`]).
    pub fn from_selig_file(path: impl AsRef<Path>) -> Result<Self, SectionError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| SectionError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::parse(&text, &path.display().to_string())
    }

    fn parse(text: &str, source_name: &str) -> Result<Self, SectionError> {
        let parse_error = |line: usize, text: &str| SectionError::Parse {
            source_name: source_name.to_string(),
            line,
            text: text.to_string(),
        };
        let numbers = |line: &str| -> Option<Vec<f64>> {
            line.split([' ', '\t', ','])
                .filter(|s| !s.is_empty())
                .map(|s| s.parse::<f64>().ok())
                .collect()
        };
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
            .peekable();
        // The name line is optional: a first line that reads as two numbers is a point (a file
        // without a header must not lose its first point).
        let name = match lines.peek() {
            Some((_, l)) if numbers(l).is_some_and(|n| n.len() == 2) => {
                std::path::Path::new(source_name)
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_else(|| "unnamed".into())
            }
            Some((_, l)) => {
                let n = l.trim().to_string();
                lines.next();
                n
            }
            None => String::new(),
        };
        let mut pairs = Vec::new();
        let mut line_of = Vec::new();
        for (i, line) in lines {
            match numbers(line) {
                Some(n) if n.len() == 2 => {
                    pairs.push([n[0], n[1]]);
                    line_of.push(i + 1);
                }
                _ => return Err(parse_error(i + 1, line)),
            }
        }
        // Lednicer: first pair holds the point counts of the two surfaces.
        if let Some(&[nu, nl]) = pairs.first()
            && nu >= 2.0
            && nl >= 2.0
            && nu.fract() == 0.0
            && nl.fract() == 0.0
        {
            let (nu, nl) = (nu as usize, nl as usize);
            if nu.checked_add(nl).and_then(|s| s.checked_add(1)) != Some(pairs.len()) {
                return Err(SectionError::AtLine {
                    source_name: source_name.to_string(),
                    line: line_of[0],
                    message: format!(
                        "Lednicer point counts {nu} + {nl}: expected counts matching the {} \
                         pairs that follow",
                        pairs.len() - 1
                    ),
                });
            }
            let upper = &pairs[1..1 + nu];
            let lower = &pairs[1 + nu..];
            let mut pts: Vec<[f64; 2]> = upper.iter().rev().copied().collect();
            let skip = usize::from(lower.first() == upper.first());
            pts.extend(lower.iter().skip(skip).copied());
            return Airfoil::from_points(&name, pts);
        }
        // Selig order: a point's index is its place in the file; errors name its line.
        Airfoil::from_points(&name, pairs).map_err(|e| {
            let index = match &e {
                SectionError::NonFinitePoint { index, .. }
                | SectionError::NotClosed { index, .. } => Some(*index),
                SectionError::SelfIntersecting { first, .. } => Some(*first),
                SectionError::Clockwise { .. } => Some(0),
                _ => None,
            };
            match index.and_then(|i| line_of.get(i)) {
                Some(&line) => SectionError::AtLine {
                    source_name: source_name.to_string(),
                    line,
                    message: e.to_string(),
                },
                None => e,
            }
        })
    }

    /// Selig `.dat` text of this airfoil (name line, then one `x z` pair per line).
    pub fn to_selig(&self) -> String {
        let mut s = format!("{}\n", self.name);
        for q in &self.points {
            s.push_str(&format!("{:.8} {:.8}\n", q[0], q[1]));
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::airfoil::TrailingEdge;

    /// Round trip: Selig text written and read back gives the same points (to the 1e-8 printed
    /// precision); the Lednicer layout of the same contour gives the same points too.
    #[test]
    fn selig_and_lednicer_round_trip() {
        let a = Airfoil::naca("2412", 31, TrailingEdge::Open).unwrap();
        let b = Airfoil::from_selig(&a.to_selig()).unwrap();
        assert_eq!(b.name(), "NACA 2412");
        for (p, q) in a.points().iter().zip(b.points()) {
            assert!((p[0] - q[0]).abs() < 1e-8 && (p[1] - q[1]).abs() < 1e-8);
        }
        let (u, l) = (a.upper(), a.lower());
        let mut led = format!("NACA 2412 lednicer\n{}. {}.\n\n", u.len(), l.len());
        for q in u.iter().chain(&l) {
            led.push_str(&format!("{:.8} {:.8}\n", q[0], q[1]));
        }
        let c = Airfoil::from_selig(&led).unwrap();
        assert_eq!(c.points().len(), a.points().len());
        for (p, q) in a.points().iter().zip(c.points()) {
            assert!((p[0] - q[0]).abs() < 1e-8 && (p[1] - q[1]).abs() < 1e-8);
        }
    }

    /// A file without a name line keeps its first point: the same contour as with a header.
    #[test]
    fn headerless_selig_keeps_its_first_point() {
        let body = "1.0 0.0\n0.5 0.06\n0.0 0.0\n0.5 -0.06\n1.0 0.0\n";
        let with = Airfoil::from_selig(&format!("named\n{body}")).unwrap();
        let without = Airfoil::from_selig(body).unwrap();
        assert_eq!(without.points(), with.points());
        assert_eq!(without.points().len(), 5);
    }
}
