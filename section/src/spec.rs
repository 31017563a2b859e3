//! The input of a section analysis, [`SectionSpec`]: airfoil, chord, shell laminate, core
//! materials and mesh size, with the Bo 105 values of the paper as defaults.

use crate::airfoil::{Airfoil, TrailingEdge};
use crate::error::SectionError;
use crate::laminate::{Laminate, PlyMaterial};
use crate::layout::SectionLayout;
pub use crate::skin::SkinLayup;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The thinnest profile accepted, as a fraction of chord: 1 % (rotor and wind-turbine airfoils
/// are 6 % and more; below this the contour is flat or collapsed, not an airfoil).
pub const MIN_THICKNESS_RATIO: f64 = 0.01;
/// Where the outer profile comes from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum AirfoilSource {
    /// A NACA 4-digit or non-reflex 5-digit designation, generated analytically
    /// (e.g. `{ naca = "23012" }`; the Bo 105 section resembles the NACA 23012, paper §2.1.2).
    Naca(String),
    /// A UIUC Selig or Lednicer `.dat` file (e.g. `{ selig_file = "naca23012.dat" }`).
    SeligFile(PathBuf),
    /// A chord-normalized contour given as points in Selig order (trailing edge, upper surface,
    /// leading edge, lower surface, trailing edge), e.g. the blend of two stations' profiles
    /// ([`crate::stations`]).
    Points {
        /// The profile's name.
        name: String,
        /// (x/c, z/c) points in Selig order.
        points: Vec<[f64; 2]>,
    },
}

/// An isotropic core material (paper Table 2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoreMaterial {
    /// Young's modulus E, Pa.
    pub modulus: f64,
    /// Density ρ, kg/m³.
    pub density: f64,
}

/// The composite shell (paper §2.1.2, Table 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ShellSpec {
    /// Ply material: E1 45 GPa, E2 12 GPa, G12 5.5 GPa, ν12 0.28, ρ 2100 kg/m³ (Table 1).
    pub material: PlyMaterial,
    /// Total laminate thickness h_shell, m (Table 1: 0.002 m).
    pub thickness: f64,
    /// Ply angles from the span axis, degrees, inner → outer, equal ply thicknesses. The paper
    /// gives no lay-up for the blade; the default [45, −45, −45, 45] is its own validation
    /// lay-up (§2.1.2; docs/design.md §4).
    pub plies_deg: Vec<f64>,
    /// One material per entry of `plies_deg` (inner → outer) when the plies differ (a glass
    /// shell with carbon plies, a doubler of another cloth); empty (the default): every ply is
    /// `material`.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub ply_materials: Vec<PlyMaterial>,
    /// The lower skin's lay-up when it differs from the upper skin's (a bending-twist coupled,
    /// CAS, blade has mirrored angles on the two skins); `None` (the default): the whole shell
    /// is `plies_deg`. Where the upper skin ends and the lower begins: [`crate::skin`]. The
    /// thickness is the shell's on both skins.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower: Option<SkinLayup>,
}

impl Default for ShellSpec {
    fn default() -> Self {
        ShellSpec {
            material: PlyMaterial::bo105_glass_epoxy(),
            thickness: bo105::SHELL_THICKNESS_M,
            plies_deg: bo105::SHELL_PLIES_DEG.to_vec(),
            ply_materials: Vec::new(),
            lower: None,
        }
    }
}

impl ShellSpec {
    /// The material of ply `k` (inner → outer): `ply_materials[k]` when given, else `material`.
    pub fn ply_material(&self, k: usize) -> PlyMaterial {
        self.ply_materials.get(k).copied().unwrap_or(self.material)
    }

    /// Whether every ply is of the same material.
    pub fn is_single_material(&self) -> bool {
        self.ply_materials.iter().all(|m| *m == self.material)
    }
}

/// The core inside the shell (paper §2.1.2, Table 2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CoreSpec {
    /// Rohacell PMI foam, leading-edge side: E 105 MPa, ρ 75 kg/m³ (Table 2).
    pub rohacell: CoreMaterial,
    /// Honeycomb, aft side: E 128 MPa, ρ 48 kg/m³ (Table 2).
    pub honeycomb: CoreMaterial,
    /// Chord fraction (from the leading edge) of the Rohacell / honeycomb interface; not given by
    /// the paper, default 0.25 (docs/design.md §4).
    pub split_chord_fraction: f64,
    /// Poisson ratio ν of both core materials (paper eq. 18; value not given, default 0.3,
    /// docs/design.md §4).
    pub poisson: f64,
}

impl Default for CoreSpec {
    fn default() -> Self {
        CoreSpec {
            rohacell: CoreMaterial {
                modulus: bo105::rohacell::MODULUS_PA,
                density: bo105::rohacell::DENSITY_KG_M3,
            },
            honeycomb: CoreMaterial {
                modulus: bo105::honeycomb::MODULUS_PA,
                density: bo105::honeycomb::DENSITY_KG_M3,
            },
            split_chord_fraction: bo105::CORE_SPLIT_CHORD_FRACTION,
            poisson: bo105::CORE_POISSON,
        }
    }
}

/// Size of the triangle mesh used by the exact (finite-element) analysis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SectionMeshSpec {
    /// Target triangle edge length inside the regions, m: the refinement keeps every triangle's
    /// area below that of an equilateral triangle of this edge. (In the shell the triangles span
    /// its thickness between boundary points; the boundary resolution is set by
    /// `points_per_side`.)
    pub element_edge: f64,
}

impl Default for SectionMeshSpec {
    fn default() -> Self {
        SectionMeshSpec {
            element_edge: 0.004,
        }
    }
}

/// Everything needed to analyse one blade cross-section. `Default` is the Bo 105 section of the
/// paper (§2.1, Tables 1-3) with the choices of docs/design.md §4 where the paper is silent.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SectionSpec {
    /// Outer profile (default NACA 23012, paper §2.1.2).
    pub airfoil: AirfoilSource,
    /// Points per surface for a generated NACA profile (cosine spacing), dimensionless count.
    /// This is also the boundary resolution of the exact analysis' mesh (boundary edges are kept
    /// as given); default 241 (GJ within ~0.2 % of its converged value, see the tests).
    pub points_per_side: usize,
    /// Trailing-edge form of a generated NACA profile (default the standard open edge,
    /// docs/design.md §4).
    pub trailing_edge: TrailingEdge,
    /// Chord c, m (Table 3: 0.27 m).
    pub chord: f64,
    /// Chord fraction, from the leading edge, of the reference axis (section-frame origin,
    /// docs/design.md §3), default 0.25.
    pub reference_chord_fraction: f64,
    /// Composite shell.
    pub shell: ShellSpec,
    /// Foam / honeycomb core.
    pub core: CoreSpec,
    /// Mesh of the exact analysis.
    pub mesh: SectionMeshSpec,
}

impl Default for SectionSpec {
    fn default() -> Self {
        SectionSpec {
            airfoil: AirfoilSource::Naca(bo105::AIRFOIL_NACA.to_string()),
            points_per_side: 241,
            trailing_edge: TrailingEdge::Open,
            chord: bo105::CHORD_M,
            reference_chord_fraction: bo105::REFERENCE_CHORD_FRACTION,
            shell: ShellSpec::default(),
            core: CoreSpec::default(),
            mesh: SectionMeshSpec::default(),
        }
    }
}

/// The range of densities accepted, kg/m³: from the lightest structural foams (a few kg/m³;
/// the Bo 105 core is 48-75 kg/m³) to beyond the densest metals (osmium, 22 590 kg/m³).
pub const DENSITY_RANGE_KG_M3: (f64, f64) = (1.0, 30_000.0);

/// The range of elastic moduli accepted (Young's and shear), Pa: from soft elastomer foams
/// (about 1 kPa) to beyond diamond (about 1.2e12 Pa).
pub const MODULUS_RANGE_PA: (f64, f64) = (1.0e3, 1.0e13);

/// The largest chord accepted, m: twice the root chord of the largest wind-turbine blades
/// (about 5 m); a helicopter blade's chord is 0.2-0.8 m.
pub const MAX_CHORD_M: f64 = 10.0;

fn in_range(field: &str, v: f64, (lo, hi): (f64, f64), what: &str) -> Result<(), SectionError> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(SectionError::invalid(
            field,
            crate::error::show(v),
            &format!("{what} between {lo:e} and {hi:e}"),
        ))
    }
}

/// Checks a modulus against [`MODULUS_RANGE_PA`].
pub fn check_modulus(field: &str, v: f64) -> Result<(), SectionError> {
    in_range(field, v, MODULUS_RANGE_PA, "a modulus in Pa")
}

/// Checks a density against [`DENSITY_RANGE_KG_M3`].
pub fn check_density(field: &str, v: f64) -> Result<(), SectionError> {
    in_range(field, v, DENSITY_RANGE_KG_M3, "a density in kg/m^3")
}

fn positive(field: &str, v: f64, unit: &str) -> Result<(), SectionError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(SectionError::invalid(
            field,
            crate::error::show(v),
            &format!("a finite value > 0 {unit}"),
        ))
    }
}

impl SectionSpec {
    /// Whether `self` and `other` are made of the same materials: the shell's plies and their
    /// materials (both skins) and the core materials and Poisson ratio, the parts a span
    /// interval takes from the station at or below it (`crate::stations`); the geometry
    /// (airfoil, chord, thickness, split) may differ.
    pub fn same_materials(&self, other: &SectionSpec) -> bool {
        let (a, b) = (&self.shell, &other.shell);
        a.material == b.material
            && a.plies_deg == b.plies_deg
            && a.ply_materials == b.ply_materials
            && a.lower == b.lower
            && self.core.rohacell == other.core.rohacell
            && self.core.honeycomb == other.core.honeycomb
            && self.core.poisson == other.core.poisson
    }

    /// The outer profile (generated or read from the file).
    pub fn airfoil(&self) -> Result<Airfoil, SectionError> {
        match &self.airfoil {
            AirfoilSource::Naca(d) => Airfoil::naca(d, self.points_per_side, self.trailing_edge),
            AirfoilSource::SeligFile(p) => Airfoil::from_selig_file(p),
            AirfoilSource::Points { name, points } => Airfoil::from_points(name, points.clone()),
        }
    }

    /// Validates the spec and builds what every analysis of it starts from: the section layout
    /// (shell offset curves and core regions, eq. 1-3) and the shell laminate.
    pub fn layout_and_laminate(&self) -> Result<(SectionLayout, Laminate), SectionError> {
        self.validate()?;
        let foil = self.airfoil()?;
        let laminate = self.laminate()?;
        let layout_at = |h: f64| {
            SectionLayout::new(
                &foil,
                self.chord,
                self.reference_chord_fraction,
                h,
                self.core.split_chord_fraction,
            )
        };
        let layout = layout_at(self.shell.thickness).map_err(|e| match e {
            SectionError::Geometry(reason) => self.shell_too_thick(&foil, &reason, layout_at),
            other => other,
        })?;
        Ok((layout, laminate))
    }

    /// The error of a shell whose offset curves `foil` cannot carry (`reason`, the geometry's
    /// words): the largest shell thickness the airfoil allows, by bisection (40 halvings) on
    /// whether `layout_at(h)` builds, named under `shell.thickness` with the airfoil; when not
    /// even a shell of 1e-6 chord fits, the airfoil itself is named as the problem.
    fn shell_too_thick(
        &self,
        foil: &Airfoil,
        reason: &str,
        layout_at: impl Fn(f64) -> Result<SectionLayout, SectionError>,
    ) -> SectionError {
        let (x_t, max_t) = foil.max_thickness();
        let describe = format!(
            "airfoil \"{}\" ({:.1} % thick at {:.0} % chord)",
            foil.name(),
            100.0 * max_t,
            100.0 * x_t
        );
        let mut lo = 1e-6 * self.chord;
        if layout_at(lo).is_err() {
            return SectionError::invalid(
                "airfoil",
                format!("\"{}\"", foil.name()),
                &format!(
                    "a profile a shell can follow: {describe} cannot carry even a {lo:.1e} m \
                     shell ({reason})"
                ),
            );
        }
        let mut hi = self.shell.thickness;
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            if layout_at(mid).is_ok() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        SectionError::invalid(
            "shell.thickness",
            self.shell.thickness,
            &format!(
                "at most {lo:.6} m, the thickest shell {describe} at chord {} m allows ({reason})",
                self.chord
            ),
        )
    }

    /// The shell laminate (of the upper skin when [`ShellSpec::lower`] is given): equal plies
    /// of `shell.material`, or of `shell.ply_materials` ply by ply.
    pub fn laminate(&self) -> Result<Laminate, SectionError> {
        positive("shell.thickness", self.shell.thickness, "m")?;
        self.shell.material.validate("shell.material")?;
        crate::skin::build_laminate(
            "shell",
            self.shell.material,
            self.shell.thickness,
            &self.shell.plies_deg,
            &self.shell.ply_materials,
        )
    }

    /// Checks every field; the error names the first offending field, its value and the
    /// admissible range. Also loads the airfoil and checks that the shell is thinner than half
    /// the profile's maximum thickness.
    pub fn validate(&self) -> Result<(), SectionError> {
        positive("chord", self.chord, "m")?;
        if self.chord > MAX_CHORD_M {
            return Err(SectionError::invalid(
                "chord",
                crate::error::show(self.chord),
                &format!("a chord of at most {MAX_CHORD_M} m"),
            ));
        }
        let f = self.reference_chord_fraction;
        if !(f.is_finite() && (0.0..=1.0).contains(&f)) {
            return Err(SectionError::invalid(
                "reference_chord_fraction",
                f,
                "a chord fraction in [0, 1]",
            ));
        }
        if !(3..=5000).contains(&self.points_per_side) {
            return Err(SectionError::invalid(
                "points_per_side",
                self.points_per_side,
                "between 3 and 5000",
            ));
        }
        self.laminate()?;
        self.lower_laminate()?;
        for (name, m) in [
            ("core.rohacell", self.core.rohacell),
            ("core.honeycomb", self.core.honeycomb),
        ] {
            check_modulus(&format!("{name}.modulus"), m.modulus)?;
            check_density(&format!("{name}.density"), m.density)?;
        }
        let s = self.core.split_chord_fraction;
        if !(s.is_finite() && s > 0.0 && s < 1.0) {
            return Err(SectionError::invalid(
                "core.split_chord_fraction",
                s,
                "a chord fraction strictly between 0 and 1",
            ));
        }
        let nu = self.core.poisson;
        if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
            return Err(SectionError::invalid(
                "core.poisson",
                nu,
                "an isotropic Poisson ratio in (-1, 0.5)",
            ));
        }
        positive("mesh.element_edge", self.mesh.element_edge, "m")?;
        let foil = self.airfoil()?;
        let ratio = foil.thickness_ratio();
        if ratio.is_nan() || ratio < MIN_THICKNESS_RATIO {
            return Err(SectionError::invalid(
                "airfoil",
                format!(
                    "{} (maximum thickness {:.4} % of chord)",
                    foil.name(),
                    100.0 * ratio
                ),
                &format!(
                    "a profile at least {} % of chord thick (a flat or collapsed contour has no \
                     section to analyse)",
                    100.0 * MIN_THICKNESS_RATIO
                ),
            ));
        }
        let max_t = foil.thickness_ratio() * self.chord;
        if self.shell.thickness >= 0.5 * max_t {
            return Err(SectionError::invalid(
                "shell.thickness",
                self.shell.thickness,
                &format!(
                    "less than half the profile's maximum thickness ({:.6} m)",
                    0.5 * max_t
                ),
            ));
        }
        let min_edge = self.chord / 2000.0;
        if self.mesh.element_edge < min_edge {
            return Err(SectionError::invalid(
                "mesh.element_edge",
                self.mesh.element_edge,
                &format!("at least chord / 2000 = {min_edge:.3e} m (mesh size limit)"),
            ));
        }
        Ok(())
    }
}

impl SectionSpec {
    /// Checks that the shell, as the 3D solid the FE model builds from it, is positive definite
    /// (fe-blade: the laminate's in-plane constants Ex, Ey, νxy in the surface, the ply's E2
    /// through the thickness and ν13 = ν23 = ν12). The beam analyses need only the ply's plane
    /// stress bound |ν12| < √(E1/E2) ([`PlyMaterial::validate`]); this stricter bound is the FE
    /// model's, checked when it is built. The test is the leading principal minors of the normal
    /// compliance block S = [[1/Ex, −νxy/Ex, −ν/Ex], [−νxy/Ex, 1/Ey, −ν/Ey], [−ν/Ex, −ν/Ey, 1/E2]]
    /// (Jones §2.4); the message gives the largest |ν12| that passes ([`Self::max_fe_shell_nu12`]).
    pub fn check_fe_shell_solid(&self) -> Result<(), SectionError> {
        let ply = self.shell.material;
        if shell_solid_is_positive_definite(&self.laminate()?, &ply) {
            return Ok(());
        }
        let max = self.max_fe_shell_nu12()?;
        let c = self.laminate()?.in_plane_constants();
        Err(SectionError::invalid(
            "shell.material.nu12",
            ply.nu12,
            &format!(
                "|nu12| < {max:.4} for the FE model's 3D shell (this lay-up homogenized: in-plane \
                 Ex = {:.4e} Pa, Ey = {:.4e} Pa, nu_xy = {:.4}, through the thickness E2 = \
                 {:.4e} Pa and nu13 = nu23 = nu12; beyond it its compliance is not positive \
                 definite). The ply alone allows |nu12| < sqrt(E1/E2) = {:.4}: the Galerkin \
                 solver accepts this value",
                c.ex,
                c.ey,
                c.nu_xy,
                ply.e2,
                (ply.e1 / ply.e2).sqrt()
            ),
        ))
    }

    /// The largest |ν12| for which the FE model's shell solid is positive definite with this
    /// lay-up and these ply moduli, by bisection (60 halvings) on [0, √(E1/E2)) of the test of
    /// [`Self::check_fe_shell_solid`] (ν12 = 0 always passes: the minors are then products of
    /// positive compliances and 1 − νxy² > 0).
    pub fn max_fe_shell_nu12(&self) -> Result<f64, SectionError> {
        let passes = |nu: f64| -> Result<bool, SectionError> {
            let mut s = self.clone();
            s.shell.material.nu12 = nu;
            Ok(shell_solid_is_positive_definite(
                &s.laminate()?,
                &s.shell.material,
            ))
        };
        let ply = self.shell.material;
        let (mut lo, mut hi) = (0.0, (ply.e1 / ply.e2).sqrt() * (1.0 - 1e-12));
        if passes(hi)? {
            return Ok(hi);
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if passes(mid)? {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Ok(lo)
    }
}

/// Whether the homogenized shell solid of `laminate` (through-thickness E2 and ν13 = ν23 = ν12
/// of `ply`) has a positive-definite normal compliance (leading principal minors > 0).
fn shell_solid_is_positive_definite(laminate: &Laminate, ply: &PlyMaterial) -> bool {
    let c = laminate.in_plane_constants();
    let nu = ply.nu12;
    let s = [
        [1.0 / c.ex, -c.nu_xy / c.ex, -nu / c.ex],
        [-c.nu_xy / c.ex, 1.0 / c.ey, -nu / c.ey],
        [-nu / c.ex, -nu / c.ey, 1.0 / ply.e2],
    ];
    let m2 = s[0][0] * s[1][1] - s[0][1] * s[1][0];
    let m3 = s[0][0] * (s[1][1] * s[2][2] - s[1][2] * s[2][1])
        - s[0][1] * (s[1][0] * s[2][2] - s[1][2] * s[2][0])
        + s[0][2] * (s[1][0] * s[2][1] - s[1][1] * s[2][0]);
    m2 > 0.0 && m3 > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The defaults are the paper's Table 1-3 values; a default spec validates.
    #[test]
    fn default_is_bo105_and_valid() {
        let s = SectionSpec::default();
        s.validate().unwrap();
        assert_eq!(s.chord, 0.27);
        assert_eq!(s.shell.material.e1, 45.0e9);
        assert_eq!(s.core.rohacell.modulus, 105.0e6);
        assert_eq!(s.core.honeycomb.density, 48.0);
    }

    #[test]
    fn errors_name_the_field() {
        type Edit = Box<dyn Fn(&mut SectionSpec)>;
        let cases: Vec<(Edit, &str)> = vec![
            (Box::new(|s| s.chord = 0.0), "chord"),
            (Box::new(|s| s.shell.thickness = -0.001), "shell.thickness"),
            (Box::new(|s| s.shell.thickness = 0.02), "shell.thickness"),
            (
                Box::new(|s| s.shell.material.g12 = 0.0),
                "shell.material.g12",
            ),
            (Box::new(|s| s.shell.plies_deg.clear()), "shell.plies_deg"),
            (
                Box::new(|s| s.core.rohacell.density = -75.0),
                "core.rohacell.density",
            ),
            (
                Box::new(|s| s.core.honeycomb.modulus = f64::NAN),
                "core.honeycomb.modulus",
            ),
            (
                Box::new(|s| s.core.split_chord_fraction = 1.0),
                "core.split_chord_fraction",
            ),
            (Box::new(|s| s.core.poisson = 0.5), "core.poisson"),
            (
                Box::new(|s| s.reference_chord_fraction = 1.5),
                "reference_chord_fraction",
            ),
            (Box::new(|s| s.mesh.element_edge = 0.0), "mesh.element_edge"),
            // Physical ranges: a huge chord names the chord, not the mesh size.
            (Box::new(|s| s.chord = 1e300), "chord = 1e300"),
            (
                Box::new(|s| s.shell.material.density = 1e300),
                "shell.material.density = 1e300",
            ),
            (
                Box::new(|s| s.core.rohacell.modulus = 1.0),
                "core.rohacell.modulus = 1",
            ),
            (
                Box::new(|s| s.shell.material.e1 = 1e14),
                "shell.material.e1",
            ),
            // Beyond the ply's plane-stress bound sqrt(E1/E2) = 1.9365.
            (
                Box::new(|s| s.shell.material.nu12 = 2.0),
                "shell.material.nu12 = 2",
            ),
            (
                Box::new(|s| s.airfoil = AirfoilSource::Naca("9x".into())),
                "9x",
            ),
        ];
        for (edit, field) in cases {
            let mut s = SectionSpec::default();
            edit(&mut s);
            let e = s.validate().unwrap_err().to_string();
            assert!(e.contains(field), "{field}: {e}");
        }
    }

    /// serde: unknown fields are rejected, partial documents fill in defaults.
    #[test]
    fn serde_contract() {
        let s: SectionSpec =
            serde_json::from_str(r#"{"chord": 0.3, "airfoil": {"naca": "0012"}}"#).unwrap();
        assert_eq!(s.chord, 0.3);
        assert_eq!(s.airfoil, AirfoilSource::Naca("0012".into()));
        assert_eq!(s.shell, ShellSpec::default());
        assert!(serde_json::from_str::<SectionSpec>(r#"{"chrod": 0.3}"#).is_err());
        let back: SectionSpec =
            serde_json::from_str(&serde_json::to_string(&SectionSpec::default()).unwrap()).unwrap();
        assert_eq!(back, SectionSpec::default());
    }

    /// ν12 = 0.6 on the Bo 105 [±45]s glass-epoxy shell (E1 = 45, E2 = 12 GPa): the ply is
    /// admissible (|ν12| < √(E1/E2) = 1.9365, Jones eq. 2.47), so the section validates for the
    /// beam solvers; the FE model's shell solid (ν13 = ν23 = ν12 through the thickness) is not
    /// (its compliance determinant is −2.9e-32 Pa⁻³ at 0.6, computed independently with numpy),
    /// and the message gives the largest admissible ν12, at which the determinant changes sign
    /// (bisection to 1e-12).
    #[test]
    fn nu12_bound_is_the_ply_one_for_beams_and_the_solid_one_for_fe() {
        let mut s = SectionSpec::default();
        s.shell.material.nu12 = 0.6;
        s.validate().unwrap();
        let max = s.max_fe_shell_nu12().unwrap();
        assert!(max > 0.28 && max < 0.6, "{max}");
        let e = s.check_fe_shell_solid().unwrap_err().to_string();
        assert!(
            e.contains("shell.material.nu12") && e.contains(&format!("{max:.4}")),
            "{e}"
        );
        assert!(e.contains("1.9365"), "{e}");
        let mut ok = SectionSpec::default();
        ok.shell.material.nu12 = max - 1e-6;
        ok.check_fe_shell_solid().unwrap();
        ok.shell.material.nu12 = max + 1e-6;
        assert!(ok.check_fe_shell_solid().is_err());
        SectionSpec::default().check_fe_shell_solid().unwrap();
    }
}
