//! The blade configuration (TOML): the embedded Bo 105 default and user files.
//!
//! Every table is `deny_unknown_fields`, so a misspelt key is an error that names it.

pub mod stations;
mod validate;

pub(crate) use stations::station_error;
pub use stations::{CoreInput, Materials, PlyInput, PointMassInput, StationInput};

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::StudyError;

/// The embedded default: the Bo 105 blade with every input the paper gives (Tables 1-3) and
/// every assumption of docs/design.md §4, each commented with its source.
pub const BO105_TOML: &str = include_str!("../../config/bo105.toml");

/// Blade planform and operating point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BladeSpec {
    /// Blade length l from root to tip, m.
    pub length_m: f64,
    /// Distance e1 from the rotor axis to the blade root, m.
    pub root_offset_m: f64,
    /// Nominal rotor speed Ω, rad/s.
    pub rotor_speed_rad_s: f64,
    /// Number of blades (sets the blade-passing harmonic).
    pub blade_count: u32,
    /// Linear pretwist from root to tip, degrees.
    pub pretwist_deg: f64,
    /// Which length is flexible: `blade` (l = `length_m`, clamped at e1; the default) or
    /// `radius` (the paper's convention: l = R = e1 + `length_m`, clamped at e1).
    #[serde(default)]
    pub flexible_length: FlexibleLength,
    /// The blade described by stations, `[[blade.stations]]` ([`stations`]); empty (the
    /// default): the uniform blade of `[section]` with `pretwist_deg`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stations: Vec<StationInput>,
    /// Concentrated masses, `[[blade.point_masses]]` (span fraction, mass, chordwise offset from
    /// the reference axis toward the leading edge, rotary inertia).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub point_masses: Vec<PointMassInput>,
}

/// The flexible length of the blade beam (docs/design.md §4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FlexibleLength {
    /// Table 3's blade length l, from the root at e1 to the tip (the default).
    #[default]
    Blade,
    /// The rotor radius R = e1 + l (the paper's Table 6 is that of a cantilever of length R).
    Radius,
}

impl BladeSpec {
    /// The length of the flexible beam, m: `length_m`, or e1 + `length_m` for
    /// [`FlexibleLength::Radius`].
    pub fn flexible_length_m(&self) -> f64 {
        match self.flexible_length {
            FlexibleLength::Blade => self.length_m,
            FlexibleLength::Radius => self.length_m + self.root_offset_m,
        }
    }
}

/// Modified Galerkin solver settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GalerkinSpec {
    /// Uncoupled basis functions per family (w, v, θ).
    pub basis_per_family: usize,
    /// Span stations on which mode shapes are sampled.
    pub span_points: usize,
    /// Coupled modes reported.
    pub modes: usize,
    /// Which section analysis feeds the beam: `exact` or `paper`.
    pub section_method: SectionMethod,
    /// Beam equations: `hodges_dowell` (eq. 21-23 with the tension-centre, trapeze and normal
    /// mass-offset terms; the default) or `paper_as_written` (eq. 21-23 as printed).
    #[serde(default)]
    pub equations: galerkin::BeamEquations,
    /// Section analyses per station interval of a blade described by stations, besides the
    /// stations themselves (`crate::spanwise`); default [`DEFAULT_SAMPLES_PER_INTERVAL`].
    #[serde(default = "default_samples_per_interval")]
    pub samples_per_interval: usize,
}

/// Interior section analyses per station interval by default: on the tapered example blade
/// (examples/blades/tapered_composite.toml) the first ten Galerkin frequencies at rest and at the
/// rotor speed move by less than 0.1 % from this count to twice as many (docs/design.md).
pub const DEFAULT_SAMPLES_PER_INTERVAL: usize = 3;

fn default_samples_per_interval() -> usize {
    DEFAULT_SAMPLES_PER_INTERVAL
}

/// Which section analysis feeds the beam model (docs/design.md §4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SectionMethod {
    /// Exact integration over the 2D geometry with the St-Venant warping FE (the default).
    #[default]
    Exact,
    /// The paper's eq. 1-20 as written.
    Paper,
}

impl SectionMethod {
    /// The name used in the configuration and the report.
    pub fn name(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Paper => "paper",
        }
    }
}

/// How the vibratory load enters the state space (docs/design.md §4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InputConvention {
    /// B (actuator) separate from G (disturbance) (the default).
    #[default]
    Physical,
    /// The paper's eq. 76: the load amplitude in B.
    Paper,
}

impl InputConvention {
    /// The name used in the configuration, JSON and the report.
    pub fn name(self) -> &'static str {
        match self {
            Self::Physical => "physical",
            Self::Paper => "paper",
        }
    }

    /// Whether this is the paper's eq. 76 form.
    pub fn is_paper(self) -> bool {
        self == Self::Paper
    }
}

/// Strip-theory aerodynamics (paper §2.4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroSpec {
    /// Air density ρ_a, kg/m³.
    pub air_density_kg_m3: f64,
    /// Lift-curve slope a, 1/rad.
    pub lift_slope_per_rad: f64,
    /// Drag polynomial c_d = d0 + d1 α + d2 α².
    pub drag_d0: f64,
    /// Linear drag coefficient d1, 1/rad.
    pub drag_d1: f64,
    /// Quadratic drag coefficient d2, 1/rad².
    pub drag_d2: f64,
    /// Pitching-moment coefficient about the aerodynamic centre.
    pub moment_cm0: f64,
    /// Hover angle of attack, degrees.
    pub hover_angle_of_attack_deg: f64,
    /// Forward-flight advance ratio μ = V/(ΩR).
    pub advance_ratio: f64,
    /// Vibratory part of the load as a fraction of it.
    pub vibratory_fraction: f64,
}

/// LQR settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlSpec {
    /// R = r I.
    pub r: f64,
    /// Q = q I.
    pub q: f64,
    /// `physical` (B separate from G) or `paper` (eq. 76).
    pub input: InputConvention,
    /// Lowest q of the sweep.
    pub sweep_q_min: f64,
    /// Highest q of the sweep.
    pub sweep_q_max: f64,
    /// Number of log-spaced q values.
    pub sweep_points: usize,
    /// LQR state weight: `states` (Q = q I, the default) or `outputs` (Q = q CᵀC at the tip,
    /// paper eq. 93).
    #[serde(default)]
    pub weighting: control::kind::WeightingKind,
    /// LQG estimator settings (`[control.lqg]`; absent: [`LqgSpec::default`]).
    #[serde(default)]
    pub lqg: LqgSpec,
    /// Forward-flight load additions (`[control.forward_flight]`; absent: none).
    #[serde(default)]
    pub forward_flight: ForwardFlightLoadSpec,
    /// The actuator of the controlled time simulation (`[control.actuator]`; absent: ideal).
    #[serde(default)]
    pub actuator: ActuatorSpec,
}

/// The actuator of the controlled time simulation, `[control.actuator]`
/// (`control::actuator`): each key optional, absent meaning ideal.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ActuatorSpec {
    /// First-order bandwidth ω_a, rad/s (u̇_a = ω_a (u_cmd − u_a)); > 0.
    pub bandwidth_rad_s: Option<f64>,
    /// Input limit |u_j| ≤ limit on every control input (their units); > 0. The controller
    /// then runs sampled at the response step with the input clipped and held.
    pub limit: Option<f64>,
}

impl ActuatorSpec {
    /// The library's actuator.
    pub fn actuator(&self) -> control::actuator::Actuator {
        control::actuator::Actuator {
            bandwidth_rad_s: self.bandwidth_rad_s,
            limit: self.limit,
        }
    }
}

/// Additions to the forward-flight load, `[control.forward_flight]`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ForwardFlightLoadSpec {
    /// A blade-passing (N_bP) vibratory load added to the strip-theory harmonics: ε × the
    /// azimuth-mean strip-theory load (lift, drag, moment with their spanwise distribution)
    /// as sin(N_b Ω t) (`control::blade_passing`); 0 (the default) for none. Strip theory
    /// with uniform inflow alone carries only 1P and 2P.
    pub blade_passing_load: f64,
}

/// LQG estimator settings, `[control.lqg]` (see `control::lqg::LqgSettings`). Each key defaults
/// to `LqgSettings::default()`: W = 1 on every modal acceleration (a white generalized force of
/// unit intensity), V = 1e-8 on the sensors (tip displacements of order 1e-3 m measured to
/// ~1e-4 m), displacement sensors, no loop-transfer recovery.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LqgSpec {
    /// Process-noise intensity w (W = w I on the modal accelerations), ≥ 0; 0 only with a
    /// recovery weight > 0 (W = 0 alone gives a zero Kalman gain and no control).
    pub process_noise: f64,
    /// Measurement-noise intensity v (V = v I on the sensors), > 0.
    pub measurement_noise: f64,
    /// `displacement`, `velocity` or `both`.
    pub sensors: control::lqg::SensorSet,
    /// Loop-transfer recovery weight ρ (W += ρ B Bᵀ), ≥ 0; 0 = none.
    pub recovery: f64,
}

impl Default for LqgSpec {
    fn default() -> Self {
        let d = control::lqg::LqgSettings::default();
        Self {
            process_noise: d.process_noise,
            measurement_noise: d.measurement_noise,
            sensors: control::lqg::SensorSet::default(),
            recovery: d.recovery,
        }
    }
}

impl LqgSpec {
    /// The library's settings.
    pub fn settings(&self) -> control::lqg::LqgSettings {
        control::lqg::LqgSettings {
            process_noise: self.process_noise,
            measurement_noise: self.measurement_noise,
            sensors: self.sensors,
            recovery: self.recovery,
        }
    }

    /// Checks the intensities; `name` maps a key (`process_noise`, ...) to the name the message
    /// should give (a config key or a command-line flag).
    pub fn validate(&self, name: impl Fn(&str) -> String) -> Result<(), StudyError> {
        for (key, v, strict) in [
            ("process_noise", self.process_noise, false),
            ("measurement_noise", self.measurement_noise, true),
            ("recovery", self.recovery, false),
        ] {
            let ok = v.is_finite() && if strict { v > 0.0 } else { v >= 0.0 };
            if !ok {
                return Err(StudyError::Argument {
                    name: name(key),
                    message: format!(
                        "{v}: expected a finite number {}",
                        if strict { "> 0" } else { ">= 0" }
                    ),
                });
            }
        }
        if self.process_noise == 0.0 && self.recovery == 0.0 {
            // W = 0 makes the Riccati solution of the filter 0 for the stable modal plant,
            // so L = 0: the estimate stays at 0 whatever the sensors read and u = −K x̂ = 0.
            return Err(StudyError::Argument {
                name: name("process_noise"),
                message: format!(
                    "0 with {} = 0: the Kalman gain is then zero (the filter trusts its model and never reads the sensors), so the LQG applies no control at all; expected a process-noise intensity > 0, or a recovery weight > 0",
                    name("recovery")
                ),
            });
        }
        Ok(())
    }
}

/// The most Galerkin basis functions per family (the galerkin crate's limit: beyond 60 the
/// polynomial basis loses orthogonality in double precision).
pub const MAX_BASIS_PER_FAMILY: usize = 60;

/// Checks an LQR state weight `q` (named `name`) against the input weight `r`: q = 0 (no
/// control) or [`crate::limits::MIN_WEIGHT_RATIO`] ≤ q/r ≤ [`crate::limits::MAX_WEIGHT_RATIO`].
pub fn check_weight(name: &str, q: f64, r: f64) -> Result<(), StudyError> {
    let min = crate::limits::MIN_WEIGHT_RATIO * r;
    let max = crate::limits::MAX_WEIGHT_RATIO * r;
    if q.is_finite() && (q == 0.0 || (q >= min && q <= max)) {
        Ok(())
    } else {
        Err(crate::limits::refuse(
            name,
            crate::limits::show(q),
            &format!(
                "0 (no control) or a weight from {} to {} (1e-12 to 1e12 × control.r = {}); \
                 below it the gain vanishes (K ∝ q/r) and the Riccati equation loses its \
                 precision, beyond it the equation cannot be solved in double precision",
                crate::limits::show(min),
                crate::limits::show(max),
                crate::limits::show(r)
            ),
        ))
    }
}

/// Resolves `file` (the key `key`) against `base` when relative; the file must exist.
fn resolve_file(
    file: &mut std::path::PathBuf,
    base: Option<&Path>,
    key: &str,
) -> Result<(), StudyError> {
    let written = file.clone();
    if let Some(base) = base.filter(|_| file.is_relative()) {
        *file = base.join(&written);
    }
    if !file.is_file() {
        return Err(StudyError::Config(format!(
            "{key} = \"{}\": no file at {} (a relative path is read from the directory of the \
             configuration file, or from the working directory for a configuration given as text)",
            written.display(),
            file.display()
        )));
    }
    Ok(())
}

/// The whole configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BladeConfig {
    /// Planform and operating point.
    pub blade: BladeSpec,
    /// Cross-section geometry and materials; with `[[blade.stations]]` the defaults of what a
    /// station leaves out (absent: the Bo 105 section).
    #[serde(default)]
    pub section: section::SectionSpec,
    /// Ply materials by name, `[materials.NAME]` (e1, e2, g12, nu12, density), for the stations'
    /// plies.
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub materials: Materials,
    /// Galerkin solver settings.
    pub galerkin: GalerkinSpec,
    /// FE model settings.
    pub fe: fe_blade::FeSettings,
    /// Damping ratio by mode kind.
    pub damping: modal::DampingByKind,
    /// Aerodynamics.
    pub aero: AeroSpec,
    /// Controller.
    pub control: ControlSpec,
}

impl BladeConfig {
    /// The embedded Bo 105 default.
    pub fn bo105() -> Self {
        // The embedded file is part of the build and covered by a test; parsing cannot fail.
        Self::from_toml(BO105_TOML).unwrap_or_else(|e| panic!("embedded Bo 105 configuration: {e}"))
    }

    /// Parses and validates a configuration from TOML text; a relative path inside it
    /// (`section.airfoil.selig_file`) is read from the working directory.
    pub fn from_toml(text: &str) -> Result<Self, StudyError> {
        Self::from_toml_in(text, None)
    }

    /// Parses and validates a configuration from TOML text whose relative paths are relative
    /// to `base` (the configuration file's directory; `None`: the working directory). Every
    /// path field is resolved and must name an existing file: the error names the field, the
    /// path as written and the path looked at.
    pub fn from_toml_in(text: &str, base: Option<&Path>) -> Result<Self, StudyError> {
        let mut cfg: BladeConfig =
            toml::from_str(text).map_err(|e| StudyError::Config(e.to_string()))?;
        cfg.resolve_paths(base)?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// Resolves the path fields against `base` (`section.airfoil.selig_file` and the stations'
    /// `airfoil.selig_file`).
    fn resolve_paths(&mut self, base: Option<&Path>) -> Result<(), StudyError> {
        if let section::spec::AirfoilSource::SeligFile(file) = &mut self.section.airfoil {
            resolve_file(file, base, "section.airfoil.selig_file")?;
        }
        self.resolve_station_paths(base)
    }

    /// Reads a file, or the embedded default when `path` is `None`. Relative paths inside the
    /// file are relative to its directory ([`Self::from_toml_in`]).
    pub fn load(path: Option<&Path>) -> Result<Self, StudyError> {
        match path {
            None => Ok(Self::bo105()),
            Some(p) if p.is_dir() => Err(StudyError::Config(format!(
                "{}: a directory; expected a configuration TOML file",
                p.display()
            ))),
            Some(p) => {
                let text = std::fs::read_to_string(p).map_err(|e| StudyError::Io {
                    path: p.to_path_buf(),
                    source: e,
                })?;
                let base = match p.parent() {
                    Some(d) if !d.as_os_str().is_empty() => d,
                    _ => Path::new("."),
                };
                Self::from_toml_in(&text, Some(base)).map_err(|e| match e {
                    StudyError::Config(m) => StudyError::Config(format!("{}: {m}", p.display())),
                    other => StudyError::Config(format!("{}: {other}", p.display())),
                })
            }
        }
    }

    /// The section at the blade root: `[section]` without stations, else the first station's.
    pub fn root_section(&self) -> Result<section::SectionSpec, StudyError> {
        if self.blade.stations.is_empty() {
            return Ok(self.section.clone());
        }
        Ok(self.blade_stations()?.stations[0].section.clone())
    }

    /// The FE model specification of the `[fe]` table.
    pub fn fe_spec(&self) -> fe_blade::FeSpec {
        self.fe.spec
    }

    /// The blade the FE model is built from: this configuration's section and planform, the
    /// beam reading about the shear centre of `reference` (the section properties that feed
    /// the beam model), and the configured damping.
    pub fn blade_description(
        &self,
        reference: &section::SectionProperties,
    ) -> fe_blade::BladeDescription {
        // The stations were validated when the configuration was read; a configuration built
        // in code whose stations do not validate falls back to its `[section]` (the FE build
        // refuses it first: `pipeline::check_fe_blade`).
        let stations = self.blade_stations().unwrap_or_else(|_| {
            section::BladeStations::uniform(self.section.clone(), self.blade.pretwist_deg)
        });
        fe_blade::BladeDescription {
            stations,
            length_m: self.blade.flexible_length_m(),
            root_offset_m: self.blade.root_offset_m,
            reference: fe_blade::BeamReference::from(reference),
            damping: self.damping,
        }
    }

    /// Degrees of freedom of the Galerkin model: 3 families × `galerkin.basis_per_family`.
    pub fn galerkin_dofs(&self) -> usize {
        3 * self.galerkin.basis_per_family
    }
}
