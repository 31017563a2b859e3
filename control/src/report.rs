//! JSON-ready results of a control case (the output contract of docs/design.md §6): the gain
//! (rows = inputs), the closed-loop poles as [re, im] pairs, and per output `flap`, `lag`,
//! `torsion` the uncontrolled / controlled peak and RMS and the % reduction, plus the control
//! effort; for a case run by [`crate::case::run_case`] also the plant (A, B, C, D, G with
//! labels), the weights, the run settings, the estimator (LQG), the compensator and the
//! robustness measures.

use crate::error::{Result, invalid};
use crate::metrics::{Comparison, ControlEffort, OutputComparison};
use crate::robustness::Robustness;
use nalgebra::DMatrix;
use serde::Serialize;

/// Measures of one physical output.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DofResult {
    /// Peak |y| without control (m or rad).
    pub uncontrolled_peak: f64,
    /// Peak |y| with control.
    pub controlled_peak: f64,
    /// RMS without control.
    pub uncontrolled_rms: f64,
    /// RMS with control.
    pub controlled_rms: f64,
    /// 100 (1 − controlled_peak / uncontrolled_peak).
    pub reduction_pct: f64,
}

impl From<&OutputComparison> for DofResult {
    fn from(o: &OutputComparison) -> Self {
        Self {
            uncontrolled_peak: o.uncontrolled_peak,
            controlled_peak: o.controlled_peak,
            uncontrolled_rms: o.uncontrolled_rms,
            controlled_rms: o.controlled_rms,
            reduction_pct: o.reduction_pct,
        }
    }
}

/// The result of one controller on one load case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ControlResult {
    /// Controller name (`lqr`, `lqg`, `rejection`).
    pub controller: String,
    /// Gain matrix, one row per input.
    pub gain: Vec<Vec<f64>>,
    /// Closed-loop poles, [re, im].
    pub closed_loop_poles: Vec<[f64; 2]>,
    /// Tip flap.
    pub flap: DofResult,
    /// Tip lag.
    pub lag: DofResult,
    /// Tip twist.
    pub torsion: DofResult,
    /// RMS and peak of each control input.
    pub control_effort: ControlEffort,
    /// Labels of the gain's columns (the plant states; for the rejection controller followed
    /// by the internal-model states).
    pub gain_columns: Vec<String>,
    /// The closed-loop poles with the part of the design they belong to (the same poles as
    /// `closed_loop_poles`, in the same order).
    pub labelled_poles: Vec<LabelledPole>,
    /// The plant actually used (A, B, C, D, G with labels).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub state_space: Option<StateSpaceData>,
    /// The full Q and R actually used.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub weights: Option<WeightsData>,
    /// Excitation, load fraction, time step, simulated time and metric window.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub settings: Option<CaseSettings>,
    /// LQG only: the Kalman filter (noise intensities, sensors, gain).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub estimator: Option<EstimatorData>,
    /// The controller as a compensator u = C_k z + D_k m, ż = A_k z + B_k m, m = M x.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub compensator: Option<CompensatorData>,
    /// Return difference, guaranteed margins and sensitivity peaks at the plant input.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub robustness: Option<Robustness>,
    /// The actuator of the controlled simulation when it is not ideal: bandwidth, limit, peak
    /// applied input against the limit ([`crate::actuator::ActuatorData`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub actuator: Option<crate::actuator::ActuatorData>,
}

/// Which part of a design a closed-loop pole belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PolePart {
    /// eig(A − B K) (LQR, and the regulator half of LQG).
    Regulator,
    /// eig(A − L C_s) (the Kalman filter half of LQG).
    Estimator,
    /// Poles of the augmented plant + internal-model loop (rejection).
    Augmented,
}

/// A closed-loop pole with its damping ratio and natural frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LabelledPole {
    /// Real part, 1/s.
    pub re: f64,
    /// Imaginary part, rad/s.
    pub im: f64,
    /// Its part of the design.
    pub part: PolePart,
    /// Damping ratio ζ = −Re λ / |λ| ([`damping_ratio`]); `null` for a pole at the origin.
    pub damping_ratio: Option<f64>,
    /// Natural frequency ω_n = |λ|, rad/s.
    pub natural_frequency_rad_s: f64,
    /// Natural frequency ω_n / 2π, Hz.
    pub natural_frequency_hz: f64,
}

impl LabelledPole {
    /// The pole λ = re + j im of `part`, with ζ and ω_n.
    pub fn new(re: f64, im: f64, part: PolePart) -> Self {
        let wn = re.hypot(im);
        Self {
            re,
            im,
            part,
            damping_ratio: damping_ratio(re, im),
            natural_frequency_rad_s: wn,
            natural_frequency_hz: wn / std::f64::consts::TAU,
        }
    }
}

/// The damping ratio of a pole λ = re + j im: ζ = −Re λ / |λ| (the pole of
/// s² + 2ζω_n s + ω_n² for |ζ| ≤ 1; ζ = 1 for a stable real pole, −1 for an unstable one);
/// `None` at λ = 0, where it is undefined.
pub fn damping_ratio(re: f64, im: f64) -> Option<f64> {
    let m = re.hypot(im);
    (m > 0.0).then(|| -re / m)
}

/// The modal state space of a case, row-major, with labels (the issue-14 `state_space` block).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StateSpaceData {
    /// A (states × states).
    pub a: Vec<Vec<f64>>,
    /// B (states × inputs).
    pub b: Vec<Vec<f64>>,
    /// C (outputs × states).
    pub c: Vec<Vec<f64>>,
    /// D = 0 (outputs × inputs).
    pub d: Vec<Vec<f64>>,
    /// G (states × disturbance channels).
    pub g: Vec<Vec<f64>>,
    /// State labels (`q_flap1`, `qdot_flap1`, ...).
    pub states: Vec<String>,
    /// Input labels (`u_flap1`, ...).
    pub inputs: Vec<String>,
    /// Output labels (`tip_flap_m`, `tip_lag_m`, `tip_torsion_rad`).
    pub outputs: Vec<String>,
    /// Disturbance channel labels.
    pub disturbances: Vec<String>,
    /// The input convention of B.
    pub convention: crate::state_space::InputConvention,
    /// The modes, in state order.
    pub modes: Vec<crate::state_space::SelectedMode>,
    /// The zero-order-hold discrete plant at the response time step
    /// ([`crate::discrete::zero_order_hold`]): A_d, B_d, G_d and Δt.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub zero_order_hold: Option<crate::discrete::DiscretePlantData>,
}

impl StateSpaceData {
    /// From a plant; `disturbances` labels the columns of G (`w1`, `w2`, ... when empty).
    pub fn from_plant(
        plant: &crate::state_space::ModalStateSpace,
        disturbances: &[String],
    ) -> Self {
        let disturbances = if disturbances.len() == plant.g.ncols() {
            disturbances.to_vec()
        } else {
            (1..=plant.g.ncols()).map(|j| format!("w{j}")).collect()
        };
        Self {
            a: matrix_rows(&plant.a),
            b: matrix_rows(&plant.b),
            c: matrix_rows(&plant.c),
            d: matrix_rows(&plant.d()),
            g: matrix_rows(&plant.g),
            states: plant.state_labels(),
            inputs: plant.input_labels(),
            outputs: plant.output_labels.clone(),
            disturbances,
            convention: plant.convention,
            modes: plant.modes.clone(),
            zero_order_hold: None,
        }
    }
}

/// The weights actually used.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WeightsData {
    /// Q (full, rows = columns = the gain's columns).
    pub q: Vec<Vec<f64>>,
    /// R (inputs × inputs).
    pub r: Vec<Vec<f64>>,
}

/// The run settings of a case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseSettings {
    /// Excitation frequencies of the load, rad/s (empty for a step or sampled load).
    pub excitation_frequency_rad_s: Vec<f64>,
    /// Fraction of the steady load (fractional loads only).
    pub load_fraction: Option<f64>,
    /// What the load is (e.g. `2% of the steady hover load, sin 1P`).
    pub load: String,
    /// Time step, s.
    pub dt_s: f64,
    /// Simulated time, s.
    pub t_end_s: f64,
    /// Metric window start, s.
    pub window_start_s: f64,
    /// Metric window end, s (= the simulated time).
    pub window_end_s: f64,
}

/// The Kalman filter of an LQG design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EstimatorData {
    /// The settings (w, v, sensors, recovery).
    pub settings: crate::lqg::LqgSettings,
    /// Γ W Γᵀ + ρ² B Bᵀ (states × states).
    pub process_noise: Vec<Vec<f64>>,
    /// V (sensors × sensors).
    pub measurement_noise: Vec<Vec<f64>>,
    /// L (states × sensors).
    pub kalman_gain: Vec<Vec<f64>>,
    /// Sensor labels.
    pub sensors: Vec<String>,
    /// C_s (sensors × states).
    pub sensor_matrix: Vec<Vec<f64>>,
}

impl EstimatorData {
    /// From a Kalman design and its settings.
    pub fn new(k: &crate::lqg::KalmanDesign, settings: &crate::lqg::LqgSettings) -> Self {
        Self {
            settings: *settings,
            process_noise: matrix_rows(&k.process_noise),
            measurement_noise: matrix_rows(&k.measurement_noise),
            kalman_gain: matrix_rows(&k.gain),
            sensors: k.sensor_labels.clone(),
            sensor_matrix: matrix_rows(&k.sensors),
        }
    }
}

/// A compensator, row-major ([`crate::robustness::Compensator`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompensatorData {
    /// A_k.
    pub a: Vec<Vec<f64>>,
    /// B_k.
    pub b: Vec<Vec<f64>>,
    /// C_k.
    pub c: Vec<Vec<f64>>,
    /// D_k.
    pub d: Vec<Vec<f64>>,
    /// M (measurements = M x).
    pub measurement: Vec<Vec<f64>>,
    /// Compensator state labels.
    pub states: Vec<String>,
    /// Measurement labels.
    pub measurements: Vec<String>,
}

impl From<&crate::robustness::Compensator> for CompensatorData {
    fn from(c: &crate::robustness::Compensator) -> Self {
        Self {
            a: matrix_rows(&c.a),
            b: matrix_rows(&c.b),
            c: matrix_rows(&c.c),
            d: matrix_rows(&c.d),
            measurement: matrix_rows(&c.measurement),
            states: c.state_labels.clone(),
            measurements: c.measurement_labels.clone(),
        }
    }
}

/// Rows of a matrix as nested vectors.
pub fn matrix_rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

impl ControlResult {
    /// Assembles the result; the comparison must have the physical outputs `flap`, `lag`,
    /// `torsion` (in any order).
    pub fn new(
        controller: &str,
        gain: &DMatrix<f64>,
        poles: &[(f64, f64)],
        comparison: &Comparison,
    ) -> Result<Self> {
        let get = |name: &str| -> Result<DofResult> {
            comparison
                .outputs
                .iter()
                .find(|o| o.name == name)
                .map(DofResult::from)
                .ok_or_else(|| {
                    invalid(
                        "outputs",
                        comparison
                            .outputs
                            .iter()
                            .map(|o| o.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", "),
                        "the physical outputs flap, lag and torsion",
                    )
                })
        };
        Ok(Self {
            controller: controller.into(),
            gain: matrix_rows(gain),
            closed_loop_poles: poles.iter().map(|p| [p.0, p.1]).collect(),
            flap: get("flap")?,
            lag: get("lag")?,
            torsion: get("torsion")?,
            control_effort: comparison.control_effort.clone(),
            gain_columns: vec![],
            labelled_poles: poles
                .iter()
                .map(|p| {
                    let part = match controller {
                        "rejection" => PolePart::Augmented,
                        _ => PolePart::Regulator,
                    };
                    LabelledPole::new(p.0, p.1, part)
                })
                .collect(),
            state_space: None,
            weights: None,
            settings: None,
            estimator: None,
            compensator: None,
            robustness: None,
            actuator: None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The poles of s² + 2ζω s + ω² are −ζω ± jω√(1 − ζ²): ζ and ω_n come back exactly
    /// (to 1e-15 relative); a real stable pole has ζ = 1, the origin none.
    #[test]
    fn damping_and_natural_frequency_of_a_known_pole() {
        let (z, w) = (0.356, 2.0 * std::f64::consts::PI * 3.5);
        let p = LabelledPole::new(-z * w, w * (1.0 - z * z).sqrt(), PolePart::Regulator);
        assert!((p.damping_ratio.unwrap() - z).abs() < 1e-15);
        assert!((p.natural_frequency_rad_s - w).abs() < 1e-15 * w);
        assert!((p.natural_frequency_hz - 3.5).abs() < 1e-14);
        assert_eq!(damping_ratio(-4.0, 0.0), Some(1.0));
        assert_eq!(damping_ratio(4.0, 0.0), Some(-1.0));
        assert_eq!(damping_ratio(0.0, 0.0), None);
    }
}
