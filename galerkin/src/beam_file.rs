//! The beam file (TOML): beam properties given directly, for users whose section properties come
//! from elsewhere (docs/design.md §6, `--beam FILE`).
//!
//! ```toml
//! length_m = 4.61
//! root_offset_m = 0.30
//! twist_deg = -8.0      # optional: linear pretwist, tip minus root (default 0)
//! pitch_deg = 0.0       # optional: collective pitch at the root (default 0)
//!
//! [uniform]             # either this table ...
//! mass_per_length = 3.5
//! ei_flap = 2.0e4
//! ei_lag = 4.0e5
//! ei_product = 0.0      # optional (default 0)
//! gj = 2.0e4
//! ea = 1.0e8
//! e = -0.03
//! k_m1 = 0.01
//! k_m2 = 0.07
//! mass_offset_z = 0.0        # optional: mass centre − elastic axis, normal to the chord, m (default 0)
//! tension_offset_y = -0.01   # optional: tension centre − elastic axis, chordwise, m (default 0)
//! tension_offset_z = 0.0     # optional: the same, normal to the chord, m (default 0)
//! tension_radius_sq = 0.006  # optional: k_A² = ∫E(y²+z²)dA/EA about the elastic axis, m²
//!                            # (default 0; must be ≥ tension_offset_y² + tension_offset_z²)
//! k_extension_torsion = 0.0  # optional elastic couplings of a tailored composite section
//! k_flap_torsion = 0.0       # (N m, N m², N m²; default 0; signs and energy terms in
//! k_lag_torsion = 0.0        # galerkin::coupling; the section stiffness must be positive definite)
//!
//! # ... or [[station]] rows with `r_m` (from the root, 0 to length_m) and the same fields.
//! ```
//!
//! Unknown fields are rejected; every value is validated by [`Beam::new`].

use crate::beam::{Beam, BeamStation, Twist};
use crate::error::{GalerkinError, Result};
use serde::Deserialize;

/// The schema of a beam file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeamFile {
    /// Blade length l, m.
    pub length_m: f64,
    /// Root offset e1, m.
    pub root_offset_m: f64,
    /// Linear pretwist, tip minus root, degrees (default 0).
    #[serde(default)]
    pub twist_deg: f64,
    /// Collective pitch at the root, degrees (default 0).
    #[serde(default)]
    pub pitch_deg: f64,
    /// Uniform properties: a station's fields without `r_m` (exclusive with `station`).
    #[serde(default)]
    pub uniform: Option<BeamStation>,
    /// Spanwise table (exclusive with `uniform`).
    #[serde(default)]
    pub station: Option<Vec<BeamStation>>,
}

impl BeamFile {
    /// Builds and validates the beam.
    pub fn into_beam(self) -> Result<Beam> {
        let beam = match (self.uniform, self.station) {
            (Some(_), Some(_)) => {
                return Err(GalerkinError::PropertySource(
                    "both `[uniform]` and `[[station]]` are given (expected exactly one)".into(),
                ));
            }
            (None, None) => {
                return Err(GalerkinError::PropertySource(
                    "neither `[uniform]` nor `[[station]]` is given (expected exactly one)".into(),
                ));
            }
            (Some(u), None) => {
                if !u.r_m.is_nan() {
                    return Err(crate::error::invalid(
                        "uniform.r_m",
                        u.r_m,
                        "no r_m in [uniform] (a uniform section has no span position)",
                    ));
                }
                Beam::uniform_station(self.length_m, self.root_offset_m, u)?
            }
            (None, Some(rows)) => {
                if let Some(k) = rows.iter().position(|r| r.r_m.is_nan()) {
                    return Err(GalerkinError::PropertySource(format!(
                        "`station[{k}].r_m` is missing (expected the distance from the blade \
                         root, m)"
                    )));
                }
                Beam::new(self.length_m, self.root_offset_m, rows)?
            }
        };
        if !(self.twist_deg.is_finite() && self.twist_deg.abs() <= crate::beam::MAX_PRETWIST_DEG) {
            return Err(crate::error::invalid(
                "twist_deg",
                self.twist_deg,
                "a pretwist between -90 and 90 degrees",
            ));
        }
        if !self.pitch_deg.is_finite() {
            return Err(crate::error::invalid(
                "pitch_deg",
                self.pitch_deg,
                "a finite angle in degrees",
            ));
        }
        beam.with_twist(Twist {
            pretwist_rad: self.twist_deg.to_radians(),
            pitch_rad: self.pitch_deg.to_radians(),
        })
    }
}

impl Beam {
    /// Parses and validates a beam file (TOML text, schema [`BeamFile`]).
    pub fn from_toml_str(text: &str) -> Result<Self> {
        let file: BeamFile =
            toml::from_str(text).map_err(|e| GalerkinError::Parse(e.to_string()))?;
        file.into_beam()
    }

    /// Reads, parses and validates a beam file.
    pub fn from_toml_file(path: impl AsRef<std::path::Path>) -> Result<Self> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| GalerkinError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_toml_str(&text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const UNIFORM: &str = r#"
length_m = 4.61
root_offset_m = 0.30
twist_deg = -8.0
[uniform]
mass_per_length = 3.5
ei_flap = 2.0e4
ei_lag = 4.0e5
gj = 2.0e4
ea = 1.0e8
e = -0.03
k_m1 = 0.01
k_m2 = 0.07
"#;

    const TABLE: &str = r#"
length_m = 2.0
root_offset_m = 0.0
[[station]]
r_m = 0.0
mass_per_length = 2.0
ei_flap = 10.0
ei_lag = 20.0
gj = 5.0
ea = 1.0e6
e = 0.0
k_m1 = 0.01
k_m2 = 0.05
[[station]]
r_m = 2.0
mass_per_length = 1.0
ei_flap = 5.0
ei_lag = 10.0
gj = 2.5
ea = 1.0e6
e = 0.0
k_m1 = 0.01
k_m2 = 0.04
"#;

    // Reference: the values written in the file above (read back exactly; tolerance 0).
    #[test]
    fn uniform_file_is_read() {
        let b = Beam::from_toml_str(UNIFORM).unwrap();
        assert_eq!(b.length_m(), 4.61);
        assert_eq!(b.root_offset_m(), 0.30);
        assert_eq!(b.stations().len(), 2);
        assert_eq!(b.stations()[1].ei_lag, 4.0e5);
        assert_eq!(b.stations()[0].ei_product, 0.0);
        assert!((b.twist().pretwist_rad - (-8.0f64).to_radians()).abs() < 1e-15);
        // α(l) = −8° at the tip, α(0) = 0 at the root.
        assert!((b.twist_at(4.61) - (-8.0f64).to_radians()).abs() < 1e-15);
        assert_eq!(b.twist_at(0.0), 0.0);
    }

    // Reference: the file's stations; interpolation at mid-span gives the mean (1.5 kg/m).
    #[test]
    fn station_file_is_read() {
        let b = Beam::from_toml_str(TABLE).unwrap();
        assert_eq!(b.stations().len(), 2);
        assert!((b.properties_at(1.0).mass_per_length - 1.5).abs() < 1e-15);
    }

    fn message(text: &str) -> String {
        Beam::from_toml_str(text).unwrap_err().to_string()
    }

    // `[uniform]` and `[[station]]` are one type (`BeamStation`): a uniform table refuses a
    // span position, a station row needs one; both are named.
    #[test]
    fn uniform_has_no_position_and_a_station_needs_one() {
        let m = message(&UNIFORM.replace("[uniform]\n", "[uniform]\nr_m = 1.0\n"));
        assert!(
            m.contains("uniform.r_m") && m.contains("no span position"),
            "{m}"
        );
        let m = message(&TABLE.replacen("r_m = 2.0\n", "", 1));
        assert!(m.contains("station[1].r_m") && m.contains("missing"), "{m}");
        let m = message(&UNIFORM.replace("[uniform]\n", "[uniform]\nspan = 1.0\n"));
        assert!(m.contains("unknown field `span`"), "{m}");
    }

    // Every error names the field and the value (message contents are the reference).
    #[test]
    fn bad_files_name_the_field() {
        let m = message(&UNIFORM.replace("gj = 2.0e4", "gj = -2.0"));
        assert!(m.contains("uniform.gj") && m.contains("-2"), "{m}");
        let m = message(&UNIFORM.replace("mass_per_length = 3.5", "mass_per_length = 0.0"));
        assert!(
            m.contains("uniform.mass_per_length") && m.contains('0'),
            "{m}"
        );
        let m = message(&UNIFORM.replace("ei_flap = 2.0e4", "ei_flap = -1.0"));
        assert!(m.contains("uniform.ei_flap") && m.contains("-1"), "{m}");
        let m = message(&UNIFORM.replace("ei_lag = 4.0e5", "ei_lag = 0.0"));
        assert!(m.contains("uniform.ei_lag"), "{m}");
        let m = message(&UNIFORM.replace("ea = 1.0e8", "ea = -5.0"));
        assert!(m.contains("uniform.ea") && m.contains("-5"), "{m}");
        let m = message(&UNIFORM.replace("k_m1 = 0.01", "k_m1 = -0.01"));
        assert!(m.contains("uniform.k_m1") && m.contains("-0.01"), "{m}");
        let m = message(&UNIFORM.replace("e = -0.03", "e = 0.5"));
        assert!(m.contains("uniform.e") && m.contains("0.5"), "{m}");
        let m = message(&UNIFORM.replace("length_m = 4.61", "length_m = -4.61"));
        assert!(m.contains("length_m") && m.contains("-4.61"), "{m}");
        let m = message(&UNIFORM.replace("root_offset_m = 0.30", "root_offset_m = -0.3"));
        assert!(m.contains("root_offset_m") && m.contains("-0.3"), "{m}");
        let m = message(&UNIFORM.replace("k_m2 = 0.07", "k_m2 = 0.07\nei_product = 1.0e6"));
        assert!(m.contains("uniform.ei_product") && m.contains("1e6"), "{m}");
        let m = message(&UNIFORM.replace("gj = 2.0e4", "gj = 2.0e4\ncolour = 1.0"));
        assert!(m.contains("colour"), "{m}");
        let m = message(&UNIFORM.replace("twist_deg", "twist_degrees"));
        assert!(m.contains("twist_degrees"), "{m}");
    }

    #[test]
    fn bad_tables_name_the_station() {
        let m = message(&TABLE.replacen("r_m = 2.0", "r_m = 1.5", 1));
        assert!(m.contains("station[1].r_m") && m.contains("1.5"), "{m}");
        let m = message(&TABLE.replacen("r_m = 0.0", "r_m = 0.2", 1));
        assert!(m.contains("station[0].r_m") && m.contains("0.2"), "{m}");
        let m = message(&TABLE.replacen("r_m = 2.0", "r_m = 0.0", 1));
        assert!(
            m.contains("station[1].r_m") && m.contains("ascending"),
            "{m}"
        );
        let m = message(&TABLE.replacen("gj = 2.5", "gj = -2.5", 1));
        assert!(m.contains("station[1].gj") && m.contains("-2.5"), "{m}");
        let both = format!(
            "{TABLE}\n[uniform]\nmass_per_length = 1.0\nei_flap = 1.0\nei_lag = 1.0\ngj = 1.0\nea = 1.0\ne = 0.0\nk_m1 = 0.1\nk_m2 = 0.1\n"
        );
        let m = message(&both);
        assert!(
            m.contains("uniform") && m.contains("station") && m.contains("both"),
            "{m}"
        );
        let m = message("length_m = 1.0\nroot_offset_m = 0.0\n");
        assert!(m.contains("neither"), "{m}");
        let m = message(&TABLE.replacen("e = 0.0", "e = 0.0\nmass = 3.0", 1));
        assert!(m.contains("mass"), "{m}");
    }

    // Reference: the optional offset fields written below, read back exactly (tolerance 0);
    // omitted they default to 0; an inconsistent k_A² is rejected naming the field.
    #[test]
    fn offset_fields_are_optional() {
        let b = Beam::from_toml_str(UNIFORM).unwrap();
        let s = b.stations()[0];
        assert_eq!(
            (
                s.mass_offset_z,
                s.tension_offset_y,
                s.tension_offset_z,
                s.tension_radius_sq
            ),
            (0.0, 0.0, 0.0, 0.0)
        );
        let text = UNIFORM.replace(
            "k_m2 = 0.07",
            "k_m2 = 0.07\nmass_offset_z = 0.001\ntension_offset_y = -0.02\ntension_offset_z = 0.003\ntension_radius_sq = 0.006",
        );
        let s = Beam::from_toml_str(&text).unwrap().stations()[1];
        assert_eq!(s.mass_offset_z, 0.001);
        assert_eq!(s.tension_offset_y, -0.02);
        assert_eq!(s.tension_offset_z, 0.003);
        assert_eq!(s.tension_radius_sq, 0.006);
        let m = message(&text.replace("tension_radius_sq = 0.006", "tension_radius_sq = 0.0001"));
        assert!(
            m.contains("uniform.tension_radius_sq") && m.contains("0.0001"),
            "{m}"
        );
        let m = message(&TABLE.replacen("e = 0.0", "e = 0.0\ntension_offset_y = nan", 1));
        assert!(
            m.contains("station[0].tension_offset_y") && m.contains("NaN"),
            "{m}"
        );
    }

    // Reference: the coupling keys and `ei_product` written below, read back exactly
    // (tolerance 0) in both `[uniform]` and `[[station]]` form; omitted they are 0; a coupling
    // beyond the positive-definite bound, or not finite, is refused naming the key and station.
    #[test]
    fn coupling_keys_are_read() {
        let s = Beam::from_toml_str(UNIFORM).unwrap().stations()[0];
        assert_eq!(
            (s.k_extension_torsion, s.k_flap_torsion, s.k_lag_torsion),
            (0.0, 0.0, 0.0)
        );
        let text = UNIFORM.replace(
            "k_m2 = 0.07",
            "k_m2 = 0.07\nei_product = 1.0e4\nk_extension_torsion = 2.0e5\nk_flap_torsion = -5.0e3\nk_lag_torsion = 3.0e4",
        );
        let s = Beam::from_toml_str(&text).unwrap().stations()[1];
        assert_eq!(s.ei_product, 1.0e4);
        assert_eq!(s.k_extension_torsion, 2.0e5);
        assert_eq!(s.k_flap_torsion, -5.0e3);
        assert_eq!(s.k_lag_torsion, 3.0e4);
        // EI_flap GJ = 4e8: |K_ft| < 2e4.
        let m = message(&text.replace("k_flap_torsion = -5.0e3", "k_flap_torsion = -2.0e4"));
        assert!(
            m.contains("uniform.k_flap_torsion")
                && m.contains("-20000")
                && m.contains("= 20000 N m²"),
            "{m}"
        );
        let table = TABLE.replacen(
            "e = 0.0",
            "e = 0.0\nk_flap_torsion = 3.0\nei_product = 1.0",
            2,
        );
        let b = Beam::from_toml_str(&table).unwrap();
        assert_eq!(b.stations()[1].k_flap_torsion, 3.0);
        assert_eq!(b.stations()[0].ei_product, 1.0);
        let m = message(&TABLE.replacen("e = 0.0", "e = 0.0\nk_lag_torsion = inf", 2));
        assert!(
            m.contains("station[0].k_lag_torsion") && m.contains("inf"),
            "{m}"
        );
    }

    #[test]
    fn missing_file_names_the_path() {
        let e = Beam::from_toml_file("/nonexistent/beam.toml").unwrap_err();
        assert!(e.to_string().contains("/nonexistent/beam.toml"));
    }
}
