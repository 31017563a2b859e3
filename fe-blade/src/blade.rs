//! The blade the FE model is built from: its stations (section, twist and non-structural mass
//! at span fractions, point masses; `section::BladeStations`), the planform (length, root
//! offset), the reference for reading FE modes as beam modes, and the damping assigned to each
//! mode family.

use fe_mesh::{BladeMeshSpec, LoftStation, MeshDivisions, SectionGeometry};
use modal::DampingByKind;
use section::{BladeStations, SectionProperties, SectionSpec};

use crate::error::{BladeFeError, Result};
use crate::spec::MeshChoice;

/// The section properties the beam reading of FE modes needs (docs/design.md §3): the reference
/// point of w and v (the shear centre), and the mass per length and radius of gyration that
/// weigh the kinetic-energy participation of each family; with the axial stiffness, they
/// also give the centrifugal strain that bounds the rotor speed
/// ([`BladeDescription::max_rotor_speed_rad_s`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamReference {
    /// Reference point (y, z) of the flap and lag displacements in the section frame, m.
    pub point: [f64; 2],
    /// Mass per unit length m, kg/m.
    pub mass_per_length: f64,
    /// Mass radius of gyration κ_m about the reference, m (twist is weighed by m κ_m²).
    pub radius_of_gyration: f64,
    /// Axial stiffness EA of the section, N.
    pub axial_stiffness: f64,
}

impl From<&SectionProperties> for BeamReference {
    /// The shear centre, m and κ_m = √(k_m1² + k_m2²) of a section analysis.
    fn from(p: &SectionProperties) -> Self {
        Self {
            point: [p.shear_center_y, p.shear_center_z],
            mass_per_length: p.mass_per_length,
            radius_of_gyration: p.k_m(),
            axial_stiffness: p.ea,
        }
    }
}

/// A blade to model in 3D: the same inputs as the beam model, before any meshing.
#[derive(Debug, Clone, PartialEq)]
pub struct BladeDescription {
    /// The blade's stations: the cross-section (airfoil, laminate shell, Rohacell and
    /// honeycomb), absolute twist and non-structural mass at span fractions, and the point
    /// masses; the FE mesh is lofted through them (`fe_mesh::loft`).
    pub stations: BladeStations,
    /// Blade length l from root to tip, m.
    pub length_m: f64,
    /// Distance e₁ from the rotor axis to the blade root, m.
    pub root_offset_m: f64,
    /// The reference of the beam reading of FE modes (of the root station on a varying
    /// blade: the reading takes the flap and lag of this point in every section).
    pub reference: BeamReference,
    /// Damping ratio given to each mode by its kind (for the modal model).
    pub damping: DampingByKind,
}

impl BladeDescription {
    /// The uniform blade of one section and a linear pretwist from 0 at the root to
    /// `pretwist_deg` at the tip ([`BladeStations::uniform`]).
    pub fn uniform(
        section: SectionSpec,
        pretwist_deg: f64,
        length_m: f64,
        root_offset_m: f64,
        reference: BeamReference,
        damping: DampingByKind,
    ) -> Self {
        Self {
            stations: BladeStations::uniform(section, pretwist_deg),
            length_m,
            root_offset_m,
            reference,
            damping,
        }
    }

    /// The Bo 105 blade of the reference paper, untwisted: l = 4.61 m and e₁ = 0.30 m of
    /// Table 3 ([`bo105::BLADE_LENGTH_M`], [`bo105::ROOT_OFFSET_M`]), the default section
    /// (NACA 23012, the [±45]s glass-epoxy shell of Table 1, the Rohacell and honeycomb core of
    /// Table 2: [`SectionSpec::default`]), the beam reading about the shear centre of its
    /// exact section analysis, and the damping ratios of §2.3.1
    /// ([`DampingByKind::default`]). Every number is read from the `bo105` crate.
    ///
    /// Fails only if the section analysis fails ([`BladeFeError::Section`]).
    pub fn bo105() -> Result<Self> {
        let section = SectionSpec::default();
        let props = section::analyze(&section)?.exact;
        Ok(Self::uniform(
            section,
            0.0,
            bo105::BLADE_LENGTH_M,
            bo105::ROOT_OFFSET_M,
            BeamReference::from(&props),
            DampingByKind::default(),
        ))
    }

    /// The root station's section (the whole blade's when it is uniform).
    pub fn root_section(&self) -> &SectionSpec {
        &self.stations.stations[0].section
    }

    /// Checks the planform values and the stations (each section checks its own).
    pub fn validate(&self) -> Result<()> {
        let positive = |field: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(BladeFeError::invalid(field, v, "a positive finite number"))
            }
        };
        positive("blade.length_m", self.length_m)?;
        if !(self.root_offset_m.is_finite() && self.root_offset_m >= 0.0) {
            return Err(BladeFeError::invalid(
                "blade.root_offset_m",
                self.root_offset_m,
                "a finite distance >= 0 m",
            ));
        }
        positive("reference mass per length", self.reference.mass_per_length)?;
        positive("reference axial stiffness", self.reference.axial_stiffness)?;
        self.stations.validate()?;
        // The FE model's own bound on the shell (the beam solvers need only the ply's), named
        // under the configuration's `[section]` table (a uniform blade) or its station.
        let uniform = self.stations.has_uniform_section();
        for (k, st) in self.stations.stations.iter().enumerate() {
            st.section.check_fe_shell_solid().map_err(|e| match e {
                section::SectionError::InvalidValue {
                    field,
                    value,
                    expected,
                } if uniform => BladeFeError::invalid(format!("section.{field}"), value, expected),
                section::SectionError::InvalidValue {
                    field,
                    value,
                    expected,
                } => {
                    BladeFeError::invalid(format!("stations[{k}].section.{field}"), value, expected)
                }
                other => other.into(),
            })?;
        }
        Ok(())
    }

    /// Whether this is the uniform blade of one section with a linear twist from 0 at the
    /// root (two stations): then it is meshed exactly as before stations existed.
    fn is_uniform_linear(&self) -> bool {
        let st = &self.stations.stations;
        st.len() == 2 && st[0].twist_deg == 0.0 && self.stations.has_uniform_section()
    }

    /// The blade mesh specification for `choice` (profiles from the stations' airfoils; the
    /// size presets are computed on the root section).
    pub fn mesh_spec(&self, choice: MeshChoice) -> Result<BladeMeshSpec> {
        let uniform = self.is_uniform_linear();
        let stations = if uniform {
            Vec::new()
        } else {
            self.stations
                .stations
                .iter()
                .map(|st| {
                    Ok(LoftStation {
                        span_fraction: st.span_fraction,
                        section: mesh_geometry(&st.section)?,
                        twist_deg: st.twist_deg,
                    })
                })
                .collect::<Result<Vec<_>>>()?
        };
        let mut spec = BladeMeshSpec {
            section: mesh_geometry(self.root_section())?,
            length: self.length_m,
            root_offset: self.root_offset_m,
            twist_deg: if uniform {
                self.stations.stations[1].twist_deg
            } else {
                0.0
            },
            divisions: PLACEHOLDER_DIVISIONS,
            stations,
        };
        spec.divisions = match choice {
            MeshChoice::Preset(p) => p.divisions(&spec),
            MeshChoice::Elements(n) => fe_mesh::blade::divisions_for_target(&spec, n),
            MeshChoice::Divisions(d) => Ok(d),
        }
        .map_err(|e| mesh_error(e, choice))?;
        Ok(spec)
    }

    /// The beam estimate of the root tension, ∫ m Ω² r dr over the blade = m Ω² (l e₁ + l²/2),
    /// N: the check of the FE prestress's root reaction.
    pub fn root_tension_beam_estimate(&self, omega: f64) -> f64 {
        let (l, e1) = (self.length_m, self.root_offset_m);
        self.reference.mass_per_length * omega * omega * (l * e1 + 0.5 * l * l)
    }
}

/// The largest centrifugal axial strain a solve accepts (the laminate's,
/// [`section::laminate::MAX_CENTRIFUGAL_STRAIN`]), the same as the beam model's.
pub use section::laminate::MAX_CENTRIFUGAL_STRAIN;

impl BladeDescription {
    /// The largest centrifugal axial strain per Ω² of the blade, s²: at the root of the
    /// uniform blade, T(0)/(EA Ω²) = m (l e₁ + l²/2) / EA (the root tension of
    /// [`Self::root_tension_beam_estimate`] over the axial stiffness).
    pub fn centrifugal_strain_per_omega_sq(&self) -> f64 {
        self.root_tension_beam_estimate(1.0) / self.reference.axial_stiffness
    }

    /// The highest rotor speed a solve accepts, rad/s: the speed at which the centrifugal
    /// strain reaches [`MAX_CENTRIFUGAL_STRAIN`], Ω_max = √(ε_max / (T(0)/(EA Ω²))). On the
    /// Bo 105 blade this is several times the nominal 44.5 rad/s.
    pub fn max_rotor_speed_rad_s(&self) -> f64 {
        (MAX_CENTRIFUGAL_STRAIN / self.centrifugal_strain_per_omega_sq()).sqrt()
    }

    /// Checks each rotor speed of a solve against [`Self::max_rotor_speed_rad_s`]
    /// ([`BladeFeError::RotorSpeedAboveLimit`] for the first beyond it).
    pub fn check_rotor_speeds(&self, speeds: &[f64]) -> Result<()> {
        let limit = self.max_rotor_speed_rad_s();
        match speeds.iter().find(|&&w| w > limit) {
            Some(&speed) => Err(BladeFeError::RotorSpeedAboveLimit {
                speed_rad_s: speed,
                limit_rad_s: limit,
                strain_limit: MAX_CENTRIFUGAL_STRAIN,
            }),
            None => Ok(()),
        }
    }
}

/// The mesher's geometry of a section: its airfoil's upper and lower surfaces, chord,
/// reference axis, shell thickness and core split, with the mesher's own trailing-edge cut.
fn mesh_geometry(section: &SectionSpec) -> Result<SectionGeometry> {
    let foil = section.airfoil()?;
    Ok(SectionGeometry {
        upper: foil.upper(),
        lower: foil.lower(),
        chord: section.chord,
        reference_chord_fraction: section.reference_chord_fraction,
        shell_thickness: section.shell.thickness,
        core_split_chord_fraction: section.core.split_chord_fraction,
        trailing_edge_cut_thickness: None,
    })
}

/// Divisions the specification carries until the choice's own replace them (the presets and
/// element targets are computed from a specification, shell layers included).
const PLACEHOLDER_DIVISIONS: MeshDivisions = MeshDivisions {
    shell_layers: 1,
    contour: 40,
    core_thickness: 3,
    span: 40,
    span_grading: 1.0,
};

/// A mesher error in the user's words: the divisions' internal names (`contour`,
/// `core_thickness`, `n_elements`, `n_arc`) become the parts of `--divisions NC,NZ,NS` /
/// `--elements N` (and `fe.mesh`) they are; other errors pass unchanged.
pub fn mesh_error(e: fe_mesh::MeshError, choice: MeshChoice) -> BladeFeError {
    match e {
        // A division count is wrong at every station alike: named as the mesh option it is.
        fe_mesh::MeshError::AtStation { source, .. }
            if matches!(
                *source,
                fe_mesh::MeshError::InvalidInput {
                    field: "contour" | "core_thickness" | "span" | "n_elements",
                    ..
                }
            ) =>
        {
            mesh_error(*source, choice)
        }
        fe_mesh::MeshError::InvalidInput {
            field,
            value,
            expected,
        } => {
            let name = match field {
                "contour" => "contour divisions NC (the first of --divisions NC,NZ,NS)",
                "core_thickness" => "core divisions NZ (the second of --divisions NC,NZ,NS)",
                "span" => "span divisions NS (the third of --divisions NC,NZ,NS)",
                "n_elements" => "element count (--elements N, fe.mesh)",
                other => other,
            };
            let expected = expected
                .replace("n_arc + 6", "the nose's edges + 6")
                .replace("n_arc = ", "")
                .replace("core_thickness", "NZ");
            BladeFeError::invalid(format!("mesh {choice}: {name}"), value, expected)
        }
        other => other.into(),
    }
}
