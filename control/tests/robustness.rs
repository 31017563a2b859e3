//! Robustness: the return difference at the plant input, the guaranteed multiloop
//! margins and the sensitivity peaks, against hand derivations and Kalman's inequality.

use control::lqg::{LqgSettings, design_lqg_with};
use control::lqr::{LqrWeights, design_lqr};
use control::robustness::{
    Compensator, RobustnessOptions, guaranteed_margins, loop_point, robustness,
};
use control::state_space::{InputConvention, ModalStateSpace, SelectedMode};
use modal::ModeKind;
use modal::uniform_blade::paper_plant;
use nalgebra::DMatrix;

/// One mode q̈ + 2ζq̇ + q = u (ω = 1), y = q, written out by hand.
fn one_mode(zeta: f64) -> ModalStateSpace {
    ModalStateSpace {
        a: DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, -2.0 * zeta]),
        b: DMatrix::from_row_slice(2, 1, &[0.0, 1.0]),
        g: DMatrix::zeros(2, 0),
        c: DMatrix::from_row_slice(1, 2, &[1.0, 0.0]),
        modes: vec![SelectedMode {
            model_index: 0,
            kind: ModeKind::Flap,
            order: 1,
            omega_rad_s: 1.0,
            damping_ratio: zeta,
            actuated: true,
        }],
        output_names: vec!["flap".into()],
        convention: InputConvention::Physical,
        output_labels: vec!["tip_flap_m".into()],
    }
}

/// SISO loop L(s) = k / (s² + 2ζs + 1) (state feedback u = −k q), derived by hand:
/// |1 + L|² = N/D with x = ω², N = (a − x)² + c x, D = (1 − x)² + c x, a = 1 + k, c = 4ζ².
/// d(N/D)/dx = 0 gives (a − 1)[2(a − x)(1 − x) − c(a + 1)] = 0, so the minimum sits at
/// x* = [(a + 1) + √((a − 1)² + 2c(a + 1))]/2 and s = √(N(x*)/D(x*)) (checked below to be
/// below the limits 1 at x → ∞ and a at x = 0). ‖S‖∞ = 1/s; |T| = k/|a − x + j2ζ√x| peaks at
/// x = a − 2ζ² with ‖T‖∞ = k/(2ζ√(a − ζ²)). Guaranteed margins [1/(1+s), 1/(1−s)] and
/// 2 asin(s/2) must lie inside the loop's true ones: gain g is stable for g > −1/k (the
/// characteristic polynomial s² + 2ζs + 1 + gk), and the true phase margin is 180° + ∠L at
/// |L| = 1: x_c = (1 − 2ζ²) + √((1 − 2ζ²)² − 1 + k²). Tolerances: 1e-9 relative on s and the
/// peaks (golden-section refinement to 1e-10 in ω).
#[test]
fn siso_margins_match_hand_derivation() {
    for (zeta, k) in [(0.1, 3.0), (0.05, 0.8), (0.3, 10.0)] {
        let plant = one_mode(zeta);
        let gain = DMatrix::from_row_slice(1, 2, &[k, 0.0]);
        let comp = Compensator::state_feedback(&plant, &gain).unwrap();
        let r = robustness(&plant, &comp, &RobustnessOptions::default()).unwrap();
        let a = 1.0 + k;
        let c = 4.0 * zeta * zeta;
        let xs = ((a + 1.0) + ((a - 1.0).powi(2) + 2.0 * c * (a + 1.0)).sqrt()) / 2.0;
        let nd = |x: f64| ((a - x).powi(2) + c * x) / ((1.0 - x).powi(2) + c * x);
        let s = nd(xs).sqrt();
        assert!(s < 1.0 && s < a, "the interior minimum is the global one");
        assert!(
            (r.min_return_difference - s).abs() < 1e-9 * s,
            "ζ={zeta} k={k}: {} vs {s}",
            r.min_return_difference
        );
        assert!((r.min_return_difference_omega_rad_s - xs.sqrt()).abs() < 1e-4 * xs.sqrt());
        assert!((r.peak_sensitivity - 1.0 / s).abs() < 1e-9 / s);
        let tpk = k / (2.0 * zeta * (a - zeta * zeta).sqrt());
        assert!(
            (r.peak_complementary_sensitivity - tpk).abs() < 1e-9 * tpk,
            "{} vs {tpk}",
            r.peak_complementary_sensitivity
        );
        // The guarantees.
        assert!((r.gain_margin_lower - 1.0 / (1.0 + s)).abs() < 1e-9);
        assert!((r.gain_margin_upper.unwrap() - 1.0 / (1.0 - s)).abs() < 1e-8 / (1.0 - s));
        let pm = 2.0 * (s / 2.0).asin();
        assert!((r.phase_margin_deg - pm.to_degrees()).abs() < 1e-7);
        // ... hold for the true loop: stable for every g > −1/k.
        assert!(r.gain_margin_lower > -1.0 / k);
        let b = 1.0 - 2.0 * zeta * zeta;
        let xc = b + (b * b - 1.0 + k * k).sqrt();
        let phase = -(2.0 * zeta * xc.sqrt()).atan2(1.0 - xc);
        let true_pm = std::f64::consts::PI + phase;
        assert!(true_pm >= pm - 1e-12, "{true_pm} < {pm}");
        assert!(r.closed_loop_stable);
        // One frequency by hand: |1 + L(j·0.5)|.
        let p = loop_point(&plant, &comp, 0.5).unwrap();
        assert!((p.sigma_min_return_difference - nd(0.25).sqrt()).abs() < 1e-12);
    }
    assert_eq!(guaranteed_margins(1.5).1, None);
    assert!((guaranteed_margins(1.0).2 - 60.0).abs() < 1e-12);
}

/// Kalman's inequality (Safonov & Athans 1977): with R = r·I, the LQR return difference at the
/// plant input has σ_min(I + L(jω)) ≥ 1 at every ω, hence gain margin [1/2, ∞) and phase
/// margin ≥ 60°, on the paper's 3-mode plant for several q (1e-9 tolerance). LQG with the
/// default noise and the same regulator only has to be stable; its measured margin is printed.
#[test]
fn lqr_meets_kalmans_inequality_and_lqg_is_reported() {
    let model = paper_plant(6.5, 0.07).unwrap();
    let plant = ModalStateSpace::new(&model, &Default::default(), &[]).unwrap();
    for q in [1.0, 800.0, 1e5] {
        for r in [1.0, 0.01] {
            let w = LqrWeights {
                q: control::lqr::StateWeight::Identity(q),
                r: control::lqr::InputWeight::Identity(r),
            };
            let d = design_lqr(&plant, &w).unwrap();
            let comp = Compensator::state_feedback(&plant, &d.gain).unwrap();
            let rb = robustness(&plant, &comp, &RobustnessOptions::default()).unwrap();
            assert!(
                rb.min_return_difference >= 1.0 - 1e-9,
                "q={q} r={r}: {rb:?}"
            );
            assert!(rb.gain_margin_lower <= 0.5 + 1e-9 && rb.gain_margin_upper.is_none());
            assert!(rb.phase_margin_deg >= 60.0 - 1e-6);
            assert!(rb.peak_sensitivity <= 1.0 + 1e-9);
        }
    }
    let d = design_lqg_with(&plant, &LqrWeights::paper(800.0), &LqgSettings::default()).unwrap();
    let comp = Compensator::lqg(&plant, &d);
    let rb = robustness(&plant, &comp, &RobustnessOptions::default()).unwrap();
    assert!(rb.closed_loop_stable);
    assert!(rb.min_return_difference > 0.0 && rb.min_return_difference.is_finite());
    println!("LQG (default noise) at Q = 800I: {rb:?}");
}

/// The robustness block says what it means (loop broken at the plant input, S, T, σ, the disk
/// margins and what `gain_margin_upper: null` means) and warns exactly when the guaranteed
/// margins fall below the classical 6 dB / 30° requirement (control::margins): never for the
/// LQR (Kalman's inequality gives α ≥ 1), and for the paper-form LQG at Q = 800 I (default
/// noise W = I, V = 1e-6 I: α well below 0.5 — an independent python-control rebuild of the
/// Galerkin-model case gave α = 0.083, phase margin 4.8°).
#[test]
fn robustness_states_definitions_and_warns_on_poor_margins() {
    use control::case::{CaseSpec, Controller, run_case};
    let model = paper_plant(6.5, 0.07).unwrap();
    let lqr = run_case(&model, &CaseSpec::paper_hover(800.0)).unwrap();
    let rb = lqr.result.robustness.as_ref().unwrap();
    assert!(rb.warnings.is_empty(), "{:?}", rb.warnings);
    let json = serde_json::to_value(rb).unwrap();
    let defs = &json["definitions"];
    assert!(
        defs["loop_broken_at"]
            .as_str()
            .unwrap()
            .contains("plant input")
    );
    assert!(
        defs["gain_margin"]
            .as_str()
            .unwrap()
            .contains("null means unbounded")
    );
    assert!(
        defs["peak_sensitivity"]
            .as_str()
            .unwrap()
            .contains("S = (I + L)^-1")
    );
    assert!(
        defs["peak_complementary_sensitivity"]
            .as_str()
            .unwrap()
            .contains("T = L (I + L)^-1")
    );
    assert!(json["gain_margin_upper"].is_null());
    let spec = CaseSpec {
        convention: control::state_space::InputConvention::PaperEq76,
        controller: Controller::LqgWith(LqgSettings::default()),
        t_end_s: 1.0,
        window_start_s: 0.5,
        ..CaseSpec::paper_hover(800.0)
    };
    let lqg = run_case(&model, &spec).unwrap();
    let rb = lqg.result.robustness.as_ref().unwrap();
    println!(
        "paper-form LQG: alpha = {:.4}, PM = {:.2} deg, GM up {:?}",
        rb.min_return_difference, rb.phase_margin_deg, rb.gain_margin_upper
    );
    let poor = rb.gain_margin_upper.is_some_and(|g| g < 2.0) || rb.phase_margin_deg < 30.0;
    assert!(poor, "{rb:?}");
    assert_eq!(rb.warnings.len(), 1, "{:?}", rb.warnings);
    assert!(rb.warnings[0].contains(&format!("{:.3}", rb.min_return_difference)));
}
