//! One span station of the beam: the section properties (the coefficients of the paper's
//! eq. 21-23) at a distance r from the blade root, and their linear interpolation.

use crate::error::{Result, invalid};
use section::SectionProperties;
use serde::{Deserialize, Serialize};

/// The value of an `r_m` a file does not give (NaN, refused where a position is needed).
fn absent_r() -> f64 {
    f64::NAN
}

/// Section properties at one span station (the coefficients of eq. 21-23), SI units.
///
/// `Default` is all zeros: not a station by itself (a beam refuses zero mass and stiffness),
/// but the base of struct update for the optional terms, which are zero unless given
/// (`BeamStation { r_m, mass_per_length, ei_flap, .., ..BeamStation::default() }`).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeamStation {
    /// Distance from the blade root r, m. In a beam file's `[[station]]` rows it is required;
    /// its `[uniform]` table is the same type without it (read as absent, NaN, which
    /// [`crate::beam_file::BeamFile`] checks both ways).
    #[serde(default = "absent_r")]
    pub r_m: f64,
    /// Mass per unit length m, kg/m.
    pub mass_per_length: f64,
    /// Flap bending stiffness D_by about the chordwise axis (section frame), N m².
    pub ei_flap: f64,
    /// Lead-lag bending stiffness D_bz about the axis normal to the chord (section frame), N m².
    pub ei_lag: f64,
    /// Product bending stiffness D_bzy = ∫E y z dA (section frame), N m²: the strain energy per
    /// unit length is ½ (… + 2 EI_fl κ_f κ_l + …) with the flap and lag curvatures κ_f = w″,
    /// κ_l = v″ of [`Self::k_flap_torsion`] and [`Self::k_lag_torsion`]. In the VABS ordering of
    /// `section::anisotropic` it is −K34.
    #[serde(default)]
    pub ei_product: f64,
    /// Torsional stiffness D_t = GJ, N m².
    pub gj: f64,
    /// Axial stiffness EA, N (the paper's model is inextensible; EA is carried, not used in
    /// eq. 21-23).
    pub ea: f64,
    /// Mass-centre offset from the elastic axis e, m, positive toward the leading edge.
    pub e: f64,
    /// Mass radius of gyration κ_m1 (about the chordwise axis through the mass centre, as in
    /// `section::properties`), m.
    pub k_m1: f64,
    /// Mass radius of gyration κ_m2 (about the axis normal to the chord), m.
    pub k_m2: f64,
    /// Normal (flapwise) offset of the mass centre from the elastic axis z_m, m (section frame,
    /// positive toward +z). Absent from the paper's eq. 21-23; used only by
    /// [`crate::BeamEquations::HodgesDowell`]; default 0.
    #[serde(default)]
    pub mass_offset_z: f64,
    /// Chordwise offset of the tension (modulus-weighted) centre from the elastic axis e_A, m,
    /// positive toward the leading edge (section frame). Used only by
    /// [`crate::BeamEquations::HodgesDowell`]; default 0.
    #[serde(default)]
    pub tension_offset_y: f64,
    /// Normal (flapwise) offset of the tension centre from the elastic axis z_A, m (section
    /// frame); default 0.
    #[serde(default)]
    pub tension_offset_z: f64,
    /// Modulus-weighted polar radius of gyration squared about the elastic axis,
    /// k_A² = ∫E(y² + z²)dA / EA (y, z from the elastic axis), m²; the coefficient of the
    /// trapeze term T k_A² θ'². Equal to (EI_flap + EI_lag)/EA + e_A² + z_A² when the bending
    /// stiffnesses are about the tension centre; default 0.
    #[serde(default)]
    pub tension_radius_sq: f64,
    /// Extension-twist coupling K_et, N m: the section's axial force is N = EA u′ + K_et φ′ and
    /// its torque Q = K_et u′ + GJ φ′, so the strain energy per unit length carries
    /// ½ (EA u′² + 2 K_et u′φ′ + GJ φ′²), with u′ the axial strain (positive in extension) and φ′
    /// the twist rate, positive right-handed about the span axis +X (nose up increasing toward
    /// the tip). It is K12 of `section::anisotropic::stiffness::ClassicalStiffness`. The beam is
    /// inextensible: the axial strain is condensed out at the known axial force
    /// ([`crate::coupling`]), leaving the torsional stiffness GJ − K_et²/EA and a steady
    /// centrifugal twist. Default 0.
    #[serde(default)]
    pub k_extension_torsion: f64,
    /// Flap-twist (bending-twist) coupling K_ft, N m²: the strain energy per unit length carries
    /// ½ (EI_flap κ_f² + 2 K_ft κ_f φ′ + GJ φ′²) with κ_f = w″ the flap curvature in the
    /// section frame (positive when the beam bends concave toward +z, the flap direction: the
    /// axial strain of a fibre at height z is −z κ_f) and φ′ the twist rate as for
    /// [`Self::k_extension_torsion`]; the flap moment is EI_flap w″ + K_ft φ′ and the torque
    /// K_ft w″ + GJ φ′. In the VABS ordering of `section::anisotropic` (flap curvature
    /// κ2 = −w″) it is −K23. Default 0.
    #[serde(default)]
    pub k_flap_torsion: f64,
    /// Lag-twist coupling K_lt, N m²: the strain energy per unit length carries
    /// ½ (EI_lag κ_l² + 2 K_lt κ_l φ′ + GJ φ′²) with κ_l = v″ the lag curvature in the section
    /// frame (positive when the beam bends concave toward +y, the leading edge: the axial strain
    /// of a fibre at chordwise position y is −y κ_l) and φ′ the twist rate as above. In the VABS
    /// ordering of `section::anisotropic` (κ3 = v″) it is K24. Default 0.
    #[serde(default)]
    pub k_lag_torsion: f64,
}

impl BeamStation {
    /// The station at `r_m` with the beam properties of a cross-section. The mass-centre normal
    /// offset is z_m = z_mc − z_sc, the tension-centre offsets are e_A = y_tc − y_sc and
    /// z_A = z_tc − z_sc, and
    /// k_A² = (EI_flap + EI_lag)/EA + e_A² + z_A² (parallel-axis theorem: the section's bending
    /// stiffnesses are about the tension centre, `section::properties`). `SectionProperties` carries no elastic couplings (the anisotropic
    /// section analysis reports them apart), so the three coupling fields are 0.
    pub fn from_section(r_m: f64, p: &SectionProperties) -> Self {
        let tension_offset_y = p.tension_center_y - p.shear_center_y;
        let tension_offset_z = p.tension_center_z - p.shear_center_z;
        let offset_sq = tension_offset_y * tension_offset_y + tension_offset_z * tension_offset_z;
        Self {
            mass_offset_z: p.mass_center_z - p.shear_center_z,
            tension_offset_y,
            tension_offset_z,
            tension_radius_sq: (p.ei_flap + p.ei_lag) / p.ea + offset_sq,
            r_m,
            mass_per_length: p.mass_per_length,
            ei_flap: p.ei_flap,
            ei_lag: p.ei_lag,
            ei_product: p.ei_product,
            gj: p.gj,
            ea: p.ea,
            e: p.e,
            k_m1: p.k_m1,
            k_m2: p.k_m2,
            k_extension_torsion: 0.0,
            k_flap_torsion: 0.0,
            k_lag_torsion: 0.0,
        }
    }

    /// Polar mass radius of gyration squared about the elastic axis, κ_m² = κ_m1² + κ_m2²
    /// (paper eq. 23), m².
    pub fn k_m_squared(&self) -> f64 {
        self.k_m1 * self.k_m1 + self.k_m2 * self.k_m2
    }

    /// Polar mass radius of gyration squared about the elastic axis including the normal
    /// mass-centre offset, κ_m1² + κ_m2² + z_m² (κ_m1 is about the chordwise axis through the
    /// mass centre, κ_m2 about the normal axis through the elastic axis, as in
    /// `section::properties`), m².
    pub fn polar_mass_radius_sq(&self) -> f64 {
        self.k_m_squared() + self.mass_offset_z * self.mass_offset_z
    }

    /// Squared distance of the tension centre from the elastic axis, e_A² + z_A², m².
    pub fn tension_offset_sq(&self) -> f64 {
        self.tension_offset_y * self.tension_offset_y
            + self.tension_offset_z * self.tension_offset_z
    }

    /// Checks every field; `prefix` names the station in messages (e.g. `station[2]`).
    pub(crate) fn validate(&self, prefix: &str) -> Result<()> {
        let positive = [
            (
                "mass_per_length",
                self.mass_per_length,
                "a positive finite mass per length in kg/m",
            ),
            (
                "ei_flap",
                self.ei_flap,
                "a positive finite flap stiffness in N m²",
            ),
            (
                "ei_lag",
                self.ei_lag,
                "a positive finite lag stiffness in N m²",
            ),
            (
                "gj",
                self.gj,
                "a positive finite torsional stiffness in N m²",
            ),
            ("ea", self.ea, "a positive finite axial stiffness in N"),
        ];
        for (name, v, what) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(invalid(format!("{prefix}.{name}"), v, what));
            }
        }
        for (name, v) in [("k_m1", self.k_m1), ("k_m2", self.k_m2)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(invalid(
                    format!("{prefix}.{name}"),
                    v,
                    "a non-negative finite radius of gyration in m",
                ));
            }
        }
        if !self.e.is_finite() {
            return Err(invalid(
                format!("{prefix}.e"),
                self.e,
                "a finite offset in m",
            ));
        }
        if !self.ei_product.is_finite()
            || self.ei_product * self.ei_product >= self.ei_flap * self.ei_lag
        {
            return Err(invalid(
                format!("{prefix}.ei_product"),
                self.ei_product,
                &format!(
                    "|ei_product| < sqrt(ei_flap * ei_lag) = {} N m² (positive-definite bending stiffness)",
                    (self.ei_flap * self.ei_lag).sqrt()
                ),
            ));
        }
        for (name, v) in [
            ("mass_offset_z", self.mass_offset_z),
            ("tension_offset_y", self.tension_offset_y),
            ("tension_offset_z", self.tension_offset_z),
        ] {
            if !v.is_finite() {
                return Err(invalid(
                    format!("{prefix}.{name}"),
                    v,
                    "a finite offset in m",
                ));
            }
        }
        let offset_sq = self.tension_offset_sq();
        if !(self.tension_radius_sq.is_finite() && self.tension_radius_sq >= offset_sq) {
            return Err(invalid(
                format!("{prefix}.tension_radius_sq"),
                self.tension_radius_sq,
                &format!(
                    "a finite k_A² ≥ tension_offset_y² + tension_offset_z² = {offset_sq} m² (k_A² = ∫E(y²+z²)dA/EA about the elastic axis includes the tension-centre offset)"
                ),
            ));
        }
        let k2 = self.k_m_squared();
        if self.e * self.e >= k2 {
            return Err(invalid(
                format!("{prefix}.e"),
                self.e,
                &format!(
                    "|e| < sqrt(k_m1² + k_m2²) = {} m (the polar radius of gyration about the elastic axis must exceed the mass-centre offset, or the section inertia is not positive definite)",
                    k2.sqrt()
                ),
            ));
        }
        self.validate_couplings(prefix)
    }

    /// The station at `r_m` a fraction `t` of the way from `a` to `b`, every property
    /// interpolated linearly.
    pub(super) fn lerp(a: &Self, b: &Self, t: f64, r_m: f64) -> Self {
        let f = |x: f64, y: f64| x + t * (y - x);
        Self {
            r_m,
            mass_per_length: f(a.mass_per_length, b.mass_per_length),
            ei_flap: f(a.ei_flap, b.ei_flap),
            ei_lag: f(a.ei_lag, b.ei_lag),
            ei_product: f(a.ei_product, b.ei_product),
            gj: f(a.gj, b.gj),
            ea: f(a.ea, b.ea),
            e: f(a.e, b.e),
            k_m1: f(a.k_m1, b.k_m1),
            k_m2: f(a.k_m2, b.k_m2),
            mass_offset_z: f(a.mass_offset_z, b.mass_offset_z),
            tension_offset_y: f(a.tension_offset_y, b.tension_offset_y),
            tension_offset_z: f(a.tension_offset_z, b.tension_offset_z),
            tension_radius_sq: f(a.tension_radius_sq, b.tension_radius_sq),
            k_extension_torsion: f(a.k_extension_torsion, b.k_extension_torsion),
            k_flap_torsion: f(a.k_flap_torsion, b.k_flap_torsion),
            k_lag_torsion: f(a.k_lag_torsion, b.k_lag_torsion),
        }
    }
}
