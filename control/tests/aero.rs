//! Strip-theory loads and generalized forces against hand integrals and closed forms.

use control::ControlError;
use control::aero::{
    self, AirfoilCoefficients, ExcitationFrequency, ForwardFlight, HoverTrim, RotorGeometry,
    SpanLoads, VibratoryLoad, Waveform, azimuth_harmonic, generalized_forces,
};
use control::response::Disturbance;
use modal::ModeKind;
use modal::uniform_blade::{UniformBlade, UniformMode, cantilever_beta, uniform_blade_model};

fn blade(stations: usize) -> modal::ModalModel {
    let b = UniformBlade {
        length_m: bo105::BLADE_LENGTH_M,
        mass_per_length_kg_m: 6.5,
        polar_radius_of_gyration_m: 0.07,
        rotor_speed_rad_s: bo105::ROTOR_SPEED_RAD_S,
        stations,
    };
    let m = |kind, f| UniformMode {
        kind,
        order: 1,
        frequency_hz: f,
        damping_ratio: 0.02,
    };
    uniform_blade_model(
        &b,
        &[
            m(ModeKind::Flap, 7.76),
            m(ModeKind::Lag, 5.65),
            m(ModeKind::Torsion, 29.37),
        ],
    )
    .unwrap()
}

/// Generalized force of a uniform load on known shapes, against the hand integrals
/// (unit generalized mass: W = φ/√(m l), ∫₀¹φ² dξ = 1 for the clamped-free modes, Blevins
/// Table 8-1; Θ = sin(πξ/2)/√(m κ² l/2)):
///   ∫ p W dx = p √(l/m) · (sinh β − sin β − σ(cosh β + cos β − 2))/β,
///   ∫ t Θ dx = t l (2/π) / √(m κ² l/2).
/// Trapezoid rule on 401 stations: tolerance 1e-4 relative.
#[test]
fn uniform_load_generalized_force_matches_hand_integral() {
    let model = blade(401);
    let n = model.span_m.len();
    let (p, t) = (100.0, 7.0);
    let loads = SpanLoads {
        span_m: model.span_m.clone(),
        f_z: vec![p; n],
        f_y: vec![-p; n],
        m_x: vec![t; n],
    };
    let f = generalized_forces(&model, &loads).unwrap();
    let (l, m, k) = (bo105::BLADE_LENGTH_M, 6.5f64, 0.07f64);
    let b = cantilever_beta(1);
    let sigma = (b.cosh() + b.cos()) / (b.sinh() + b.sin());
    let int_phi = (b.sinh() - b.sin() - sigma * (b.cosh() + b.cos() - 2.0)) / b;
    let bending = p * (l / m).sqrt() * int_phi;
    let torsion = t * l * (2.0 / std::f64::consts::PI) / (m * k * k * l / 2.0).sqrt();
    for (mode, fi) in model.modes.iter().zip(&f) {
        let expected = match mode.kind {
            ModeKind::Flap => bending,
            ModeKind::Lag => -bending,
            _ => torsion,
        };
        assert!(
            (fi - expected).abs() / expected.abs() < 1e-4,
            "{}: {fi} vs {expected}",
            mode.kind
        );
    }
}

/// Prescribed-α hover with e₁ = 0: C_T = σ a α / 6 (blade-element closed form, ∫₀^R r² dr = R³/3),
/// and the strip loads follow eq. 78-80/85-87 with the DESIGN §3 signs. Tolerance 1e-6 (trapezoid
/// rule, 2001 stations).
#[test]
fn hover_prescribed_alpha_thrust_and_signs() {
    let mut g = RotorGeometry::bo105(-0.03);
    g.root_offset_m = 0.0;
    let c = AirfoilCoefficients::naca23012();
    let span: Vec<f64> = (0..2001)
        .map(|i| g.blade_length_m * i as f64 / 2000.0)
        .collect();
    let alpha = 4f64.to_radians();
    let h = aero::hover_loads(&g, &c, HoverTrim::AngleOfAttack(alpha), &span).unwrap();
    let r = g.radius_m();
    let sigma = g.blade_count as f64 * g.chord_m / (std::f64::consts::PI * r);
    let ct = sigma * c.lift_slope_per_rad * alpha / 6.0;
    assert!(
        (h.thrust_coefficient - ct).abs() / ct < 1e-6,
        "{} vs {ct}",
        h.thrust_coefficient
    );
    let q_tip = 0.5 * g.air_density_kg_m3 * (g.rotor_speed_rad_s * r).powi(2) * g.chord_m;
    let lift = q_tip * 5.7 * alpha;
    let drag = q_tip * (0.0087 - 0.012 * alpha + 0.4 * alpha * alpha);
    let mac = q_tip * g.chord_m * -0.008;
    let last = span.len() - 1;
    assert!((h.loads.f_z[last] - lift).abs() < 1e-9 * lift);
    assert!(
        (h.loads.f_y[last] + drag).abs() < 1e-9 * drag,
        "drag acts toward −Y (lag)"
    );
    assert!((h.loads.m_x[last] - (mac + lift * -0.03)).abs() < 1e-9 * lift);
}

/// Collective-pitch hover with uniform inflow: for small angles the blade-element-momentum
/// closed form (untwisted, e₁ = 0; e.g. Leishman, *Principles of Helicopter Aerodynamics*,
/// eq. 3.60) is λ = (σa/16)(√(1 + 64θ₀/(3σa)) − 1), C_T = 2λ². Our strips use
/// α = θ₀ − atan(λR/r) instead of θ₀ − λR/r; the difference is O(φ³) and concentrated at the
/// root where the load vanishes: tolerance 0.5% on λ.
#[test]
fn hover_collective_matches_bemt_closed_form() {
    let mut g = RotorGeometry::bo105(0.0);
    g.root_offset_m = 0.0;
    let c = AirfoilCoefficients::naca23012();
    let span: Vec<f64> = (0..801)
        .map(|i| g.blade_length_m * i as f64 / 800.0)
        .collect();
    let theta0 = 8f64.to_radians();
    let h = aero::hover_loads(&g, &c, HoverTrim::CollectivePitch(theta0), &span).unwrap();
    let sigma = g.blade_count as f64 * g.chord_m / (std::f64::consts::PI * g.radius_m());
    let sa = sigma * c.lift_slope_per_rad;
    let lam = sa / 16.0 * ((1.0 + 64.0 * theta0 / (3.0 * sa)).sqrt() - 1.0);
    assert!(
        (h.inflow_ratio - lam).abs() / lam < 5e-3,
        "{} vs {lam}",
        h.inflow_ratio
    );
    // Self-consistency of the converged trim: λ = √(C_T/2) to the bisection tolerance.
    assert!((h.inflow_ratio - (h.thrust_coefficient / 2.0).sqrt()).abs() < 1e-12);
}

/// Forward flight: L ∝ (Ωr + V sin ψ)² = Ω²r² + V²/2 + 2ΩrV sin ψ − (V²/2) cos 2ψ, so the
/// discrete Fourier series of the tip lift must give exactly these mean, 1/rev sine and 2/rev
/// cosine amplitudes (exact for ≥ 5 azimuths; tolerance 1e-10 relative).
#[test]
fn forward_flight_harmonics_match_expansion() {
    let g = RotorGeometry::bo105(0.0);
    let c = AirfoilCoefficients::naca23012();
    let span = vec![0.0, g.blade_length_m];
    let ff = ForwardFlight::default();
    let az = aero::forward_flight_loads(&g, &c, &ff, &span, 24).unwrap();
    let tip: Vec<f64> = az.loads.iter().map(|l| l.f_z[1]).collect();
    let k = 0.5 * g.air_density_kg_m3 * g.chord_m * c.lift_slope_per_rad * ff.angle_of_attack_rad;
    let (om, r) = (g.rotor_speed_rad_s, g.radius_m());
    let v = ff.advance_ratio * om * r;
    let (a0, _) = azimuth_harmonic(&tip, 0);
    let (a1, b1) = azimuth_harmonic(&tip, 1);
    let (a2, b2) = azimuth_harmonic(&tip, 2);
    let mean = k * (om * om * r * r + v * v / 2.0);
    assert!((a0 - mean).abs() < 1e-10 * mean);
    assert!((b1 - k * 2.0 * om * r * v).abs() < 1e-10 * mean && a1.abs() < 1e-10 * mean);
    assert!((a2 + k * v * v / 2.0).abs() < 1e-10 * mean && b2.abs() < 1e-10 * mean);
}

/// Vibratory loads: fraction × steady force, in the requested signal; bad inputs are named.
#[test]
fn vibratory_disturbance_and_errors() {
    let model = blade(47);
    let f = vec![10.0, -2.0, 0.5];
    let v = aero::vibratory_disturbance(
        &model,
        &f,
        &VibratoryLoad {
            fraction: 0.05,
            waveform: Waveform::Step,
        },
    )
    .unwrap();
    assert_eq!(v.channels, vec![vec![0.5, -0.1, 0.025]]);
    assert_eq!(v.signal, Disturbance::Step(vec![1.0]));
    let v = aero::vibratory_disturbance(
        &model,
        &f,
        &VibratoryLoad {
            fraction: 0.02,
            waveform: Waveform::Harmonic(ExcitationFrequency::PerRev(4)),
        },
    )
    .unwrap();
    match v.signal {
        Disturbance::Harmonics(h) => assert!((h[0].omega_rad_s - 4.0 * 44.5).abs() < 1e-12),
        other => panic!("{other:?}"),
    }
    let e = aero::vibratory_disturbance(
        &model,
        &f,
        &VibratoryLoad {
            fraction: -0.1,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("vibratory fraction"), "{e}");
    let g = RotorGeometry {
        chord_m: -1.0,
        ..RotorGeometry::bo105(0.0)
    };
    let e = aero::hover_loads(
        &g,
        &AirfoilCoefficients::naca23012(),
        HoverTrim::AngleOfAttack(0.07),
        &model.span_m,
    )
    .unwrap_err();
    assert!(
        matches!(&e, ControlError::InvalidInput { field, .. } if field == "chord_m"),
        "{e}"
    );
    let loads = SpanLoads {
        span_m: vec![0.0, 1.0],
        f_z: vec![0.0; 2],
        f_y: vec![0.0; 2],
        m_x: vec![0.0; 2],
    };
    assert!(
        generalized_forces(&model, &loads)
            .unwrap_err()
            .to_string()
            .contains("loads.span_m")
    );
}
