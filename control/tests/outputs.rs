//! Output stations, discretization paths, sweep helpers, JSON contract and the uniform blade.

use control::lqr::{LqrWeights, design_lqr};
use control::metrics::evaluate_controller;
use control::report::ControlResult;
use control::response::{ClosedLoop, Disturbance, discretize_zoh, simulate};
use control::state_space::{ModalStateSpace, OutputSelection, StateSpaceOptions};
use control::sweep::{crossing, saturation};
use modal::uniform_blade::paper_plant;
use nalgebra::DMatrix;

fn plant_with(outputs: OutputSelection) -> control::Result<ModalStateSpace> {
    let model = paper_plant(6.5, 0.07)?;
    let forces = vec![vec![-30.0, 1200.0, -90.0]];
    ModalStateSpace::new(
        &model,
        &StateSpaceOptions {
            outputs,
            ..Default::default()
        },
        &forces,
    )
}

/// A station at the tip reproduces the tip outputs; a grid station reproduces the sampled shape
/// exactly; half-way between two stations gives their mean (linear interpolation); outside the
/// blade is an error naming the station.
#[test]
fn span_station_outputs_interpolate_shapes() {
    let model = paper_plant(6.5, 0.07).unwrap();
    let tip = plant_with(OutputSelection::Tip).unwrap();
    let tip_station = *model.span_m.last().unwrap();
    let at_tip = plant_with(OutputSelection::Station(tip_station)).unwrap();
    assert!((&tip.c - &at_tip.c).amax() < 1e-12);
    let k = 20;
    let x = model.span_m[k];
    let mid = 0.5 * (model.span_m[k] + model.span_m[k + 1]);
    let p = plant_with(OutputSelection::Station(x)).unwrap();
    let pm = plant_with(OutputSelection::Station(mid)).unwrap();
    for (j, m) in p.modes.iter().enumerate() {
        let s = &model.modes[m.model_index].shape;
        assert_eq!(p.c[(0, 2 * j)], s.w[k]);
        assert!((pm.c[(1, 2 * j)] - 0.5 * (s.v[k] + s.v[k + 1])).abs() < 1e-15);
        assert!((pm.c[(2, 2 * j)] - 0.5 * (s.theta[k] + s.theta[k + 1])).abs() < 1e-15);
    }
    let e = plant_with(OutputSelection::Station(5.0)).unwrap_err();
    assert!(e.to_string().contains("output station = 5"), "{e}");
    let q = plant_with(OutputSelection::ModalCoordinates).unwrap();
    assert_eq!(q.c.nrows(), 3);
    assert_eq!(
        q.output_names[0], "q1 (flap 1)",
        "state order of eq. 70-75: flap, lag, torsion"
    );
}

/// Two discretization routes must agree: a sampled constant load (zero-order hold with Van
/// Loan's [Φ, Γ]) and the exact step (constant exosystem), to 1e-12 relative. And Van Loan's Γ
/// for ẋ = −a x + u is (1 − e^{−aΔt})/a (closed form).
#[test]
fn zoh_and_exosystem_routes_agree() {
    let plant = plant_with(OutputSelection::Tip).unwrap();
    let d = design_lqr(&plant, &LqrWeights::paper(100.0)).unwrap();
    let cl = ClosedLoop::state_feedback(&plant, &d.gain).unwrap();
    let dt = 1e-3;
    let step = simulate(&cl, &Disturbance::Step(vec![1.0]), None, 2.0, dt).unwrap();
    let sampled = simulate(
        &cl,
        &Disturbance::Sampled {
            dt_s: dt,
            samples: vec![vec![1.0]; 2001],
        },
        None,
        2.0,
        dt,
    )
    .unwrap();
    for i in 0..3 {
        let scale = step.y[i].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (a, b) in step.y[i].iter().zip(&sampled.y[i]) {
            assert!((a - b).abs() <= 1e-12 * scale);
        }
    }
    let (phi, gamma) = discretize_zoh(
        &DMatrix::from_element(1, 1, -2.0),
        &DMatrix::from_element(1, 1, 1.0),
        0.1,
    )
    .unwrap();
    assert!((phi[(0, 0)] - (-0.2f64).exp()).abs() < 1e-15);
    assert!((gamma[(0, 0)] - (1.0 - (-0.2f64).exp()) / 2.0).abs() < 1e-15);
}

/// Sweep helpers on curves with known answers: r(q) = 20 log₁₀ q + 40 crosses 60 at q = 10 and
/// 90 at q = 10^2.5 (exact in log-linear interpolation); a curve rising 30 points per decade up to
/// q = 10³ and flat after saturates at 10³.
#[test]
fn crossing_and_saturation_on_known_curves() {
    let q: Vec<f64> = (0..9).map(|k| 10f64.powi(k - 2)).collect();
    let r: Vec<f64> = q.iter().map(|v| 20.0 * v.log10() + 40.0).collect();
    assert!((crossing(&q, &r, 60.0).unwrap() - 10.0).abs() < 1e-12);
    assert!((crossing(&q, &r, 90.0).unwrap() - 10f64.powf(2.5)).abs() < 1e-9);
    assert_eq!(crossing(&q, &r, 200.0), None);
    let s: Vec<f64> = q
        .iter()
        .map(|v| 30.0 * (v.log10().min(3.0) + 2.0))
        .collect();
    assert_eq!(saturation(&q, &s, 1.0), Some(1e3));
    assert_eq!(saturation(&q, &r, 1.0), None, "still paying at the end");
}

/// The JSON document carries the contract's field names (DESIGN §6 / task item 8).
#[test]
fn control_result_json_fields() {
    let plant = plant_with(OutputSelection::Tip).unwrap();
    let d = design_lqr(&plant, &LqrWeights::paper(800.0)).unwrap();
    let cl = ClosedLoop::state_feedback(&plant, &d.gain).unwrap();
    let sig = Disturbance::Harmonics(vec![control::response::HarmonicComponent::sine(44.5, 1)]);
    let cmp = evaluate_controller(&plant, &cl, &sig, 3.0, 1e-3, 2.0).unwrap();
    let r = ControlResult::new("lqr", &d.gain, &d.closed_loop_poles, &cmp).unwrap();
    let v: serde_json::Value = serde_json::to_value(&r).unwrap();
    assert_eq!(v["gain"].as_array().unwrap().len(), 3);
    assert_eq!(v["gain"][0].as_array().unwrap().len(), 6);
    assert_eq!(v["closed_loop_poles"].as_array().unwrap().len(), 6);
    assert_eq!(v["closed_loop_poles"][0].as_array().unwrap().len(), 2);
    for dof in ["flap", "lag", "torsion"] {
        for key in [
            "uncontrolled_peak",
            "controlled_peak",
            "uncontrolled_rms",
            "controlled_rms",
            "reduction_pct",
        ] {
            assert!(v[dof][key].is_number(), "{dof}.{key}");
        }
    }
    assert!(v["control_effort"]["rms"].is_array() && v["control_effort"]["peak"].is_array());
    // Modal-coordinate outputs are not the physical contract: a named error.
    let q = plant_with(OutputSelection::ModalCoordinates).unwrap();
    let clq = ClosedLoop::state_feedback(&q, &d.gain).unwrap();
    let cmpq = evaluate_controller(&q, &clq, &sig, 1.0, 1e-3, 0.5).unwrap();
    assert!(ControlResult::new("lqr", &d.gain, &[], &cmpq).is_err());
}

/// The uniform-blade shapes have unit generalized mass on their grid (∫ m W² dx = 1, trapezoid)
/// and the clamped-free tip value φ(1) = 2 (Blevins Table 8-1) scaled by 1/√(m l) to within the
/// grid's quadrature error (1e-3 on 47 stations).
#[test]
fn uniform_blade_normalization() {
    let model = paper_plant(6.5, 0.07).unwrap();
    for m in &model.modes {
        let s = &m.shape;
        let integrand: Vec<f64> = (0..model.span_m.len())
            .map(|k| 6.5 * (s.w[k].powi(2) + s.v[k].powi(2) + 0.07f64.powi(2) * s.theta[k].powi(2)))
            .collect();
        let total: f64 = model
            .span_m
            .windows(2)
            .zip(integrand.windows(2))
            .map(|(x, f)| 0.5 * (x[1] - x[0]) * (f[0] + f[1]))
            .sum();
        assert!((total - 1.0).abs() < 1e-12, "{}", m.kind);
    }
    let flap = model
        .modes
        .iter()
        .find(|m| m.kind == modal::ModeKind::Flap)
        .unwrap();
    let expected = 2.0 / (6.5f64 * bo105::BLADE_LENGTH_M).sqrt();
    assert!(
        (flap.tip.flap - expected).abs() / expected < 1e-3,
        "{} vs {expected}",
        flap.tip.flap
    );
}
