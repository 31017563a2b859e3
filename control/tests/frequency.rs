//! Bode data against the time simulation, the Q sweep's root-found crossings against
//! a brute-force fine grid, and the forward-flight harmonic content against its closed form.

use control::aero::{
    self, AirfoilCoefficients, ExcitationFrequency, ForwardFlight, HoverTrim, RotorGeometry,
    VibratoryLoad, Waveform,
};
use control::case::{
    CaseSpec, Controller, Flight, forward_flight_disturbance, run_case, run_case_with,
};
use control::lqg::LqgSettings;
use control::lqr::{LqrWeights, design_lqr};
use control::metrics::reduction_pct;
use control::response::{ClosedLoop, HarmonicComponent, steady_state_harmonic};
use control::state_space::{InputConvention, ModalStateSpace, StateSpaceOptions};
use control::sweep::{SweepOptions, q_sweep};
use modal::ModeKind;
use modal::uniform_blade::paper_plant;

/// The per-output magnitude of the Bode data at the excitation frequency reproduces the
/// settled peak of the simulated history (window 25-30 s, Δt = 0.2 ms: sampled peak within
/// (ΩΔt)²/8 = 1e-5 of the amplitude, transient e^{-ζωt} ≈ 1e-6 by 25 s), open and closed loop,
/// for LQR and LQG: tolerance 1e-4 relative (the acceptance test). With one load
/// channel the largest singular value is the 2-norm of the output magnitudes (1e-12).
#[test]
fn bode_at_excitation_reproduces_simulated_amplitude() {
    let model = paper_plant(6.5, 0.07).unwrap();
    for controller in [Controller::Lqr, Controller::LqgWith(LqgSettings::default())] {
        let spec = CaseSpec {
            controller,
            ..CaseSpec::paper_hover(800.0)
        };
        let out = run_case(&model, &spec).unwrap();
        let f = &out.frequency_response;
        let k = f.omega_rad_s.iter().position(|w| *w == 44.5).unwrap();
        assert!(f.magnitude_for_load);
        let r = &out.result;
        for (i, o) in [&r.flap, &r.lag, &r.torsion].into_iter().enumerate() {
            let open = f.open_loop.magnitude[i][k];
            let closed = f.closed_loop.magnitude[i][k];
            assert!(
                (open - o.uncontrolled_peak).abs() < 1e-4 * o.uncontrolled_peak,
                "{controller:?} {i}: open {open} vs {}",
                o.uncontrolled_peak
            );
            assert!(
                (closed - o.controlled_peak).abs() < 1e-4 * o.controlled_peak,
                "{controller:?} {i}: closed {closed} vs {}",
                o.controlled_peak
            );
        }
        for lr in [&f.open_loop, &f.closed_loop] {
            for (j, sv) in lr.singular_values.iter().enumerate() {
                let norm = (0..3)
                    .map(|i| lr.magnitude[i][j].powi(2))
                    .sum::<f64>()
                    .sqrt();
                assert!((sv[0] - norm).abs() <= 1e-12 * norm);
            }
        }
        // Grid: 0.1× the lowest to 10× the highest mode, 1P..4P marked and on the grid.
        let ss = r.state_space.as_ref().unwrap();
        let wmin = ss
            .modes
            .iter()
            .map(|m| m.omega_rad_s)
            .fold(f64::INFINITY, f64::min);
        let wmax = ss.modes.iter().map(|m| m.omega_rad_s).fold(0.0, f64::max);
        assert!((f.omega_rad_s[0] - 0.1 * wmin).abs() < 1e-12 * wmin);
        assert!((f.omega_rad_s.last().unwrap() - 10.0 * wmax).abs() < 1e-9 * wmax);
        assert_eq!(f.per_rev.len(), 4);
        for p in &f.per_rev {
            assert_eq!(p.omega_rad_s, p.harmonic as f64 * 44.5);
            assert!(f.omega_rad_s.contains(&p.omega_rad_s));
        }
    }
}

fn hover_plant(convention: InputConvention, per_rev: u32) -> (ModalStateSpace, HarmonicComponent) {
    let model = paper_plant(6.5, 0.07).unwrap();
    let h = aero::hover_loads(
        &RotorGeometry::bo105(0.0),
        &AirfoilCoefficients::naca23012(),
        HoverTrim::AngleOfAttack(4f64.to_radians()),
        &model.span_m,
    )
    .unwrap();
    let steady = aero::generalized_forces(&model, &h.loads).unwrap();
    let vib = aero::vibratory_disturbance(
        &model,
        &steady,
        &VibratoryLoad {
            fraction: 0.02,
            waveform: Waveform::Harmonic(ExcitationFrequency::PerRev(per_rev)),
        },
    )
    .unwrap();
    let plant = ModalStateSpace::new(
        &model,
        &StateSpaceOptions {
            convention,
            ..Default::default()
        },
        &vib.channels,
    )
    .unwrap();
    (plant, HarmonicComponent::sine(per_rev as f64 * 44.5, 1))
}

/// Exact steady reduction of every output at q, computed here from design_lqr and the
/// frequency response (the brute-force reference).
fn reductions(plant: &ModalStateSpace, load: &HarmonicComponent, q: f64) -> Vec<f64> {
    let open = steady_state_harmonic(&ClosedLoop::open_loop(plant), load).unwrap();
    let d = design_lqr(plant, &LqrWeights::paper(q)).unwrap();
    let c =
        steady_state_harmonic(&ClosedLoop::state_feedback(plant, &d.gain).unwrap(), load).unwrap();
    open.output_amplitude
        .iter()
        .zip(&c.output_amplitude)
        .map(|(u, c)| reduction_pct(*u, *c))
        .collect()
}

/// The sweep's 60 % / 90 % crossings and its monotone / negative flags against a brute-force
/// log grid of 2001 points over the same range: each root-found crossing lies in the fine grid's
/// first bracket of the level (widened by 1e-9 decades) and reproduces the level to 1e-6
/// percentage points; an output flagged non-monotone falls on the fine grid, a monotone one
/// never does (1e-9 points); `negative_at_q` lies in the fine grid's first bracket of 0.
/// Cases: hover 1P physical and hover 4P in the eq. 76 form (both monotone), and a coupled
/// fixture whose tip lag sees the flap mode too (the flap mode given the lag mode's tip lag
/// value, unit forces, excitation 45 rad/s between the two modes): there the open-loop
/// contributions partly cancel, light control breaks the cancellation and the lag reduction
/// falls below zero before it rises to 60 % (non-monotone, negative from the smallest q).
#[test]
fn sweep_crossings_match_a_brute_force_fine_grid() {
    let (q_min, q_max) = (1e-2, 1e6);
    let coupled = {
        let mut model = paper_plant(6.5, 0.07).unwrap();
        let lag = model
            .modes
            .iter()
            .position(|m| m.kind == ModeKind::Lag)
            .unwrap();
        let flap = model
            .modes
            .iter()
            .position(|m| m.kind == ModeKind::Flap)
            .unwrap();
        model.modes[flap].tip.lag = model.modes[lag].tip.lag;
        let plant = ModalStateSpace::new(&model, &Default::default(), &[vec![1.0; 3]]).unwrap();
        (plant, HarmonicComponent::sine(45.0, 1))
    };
    let cases = [
        ("physical 1P", hover_plant(InputConvention::Physical, 1)),
        ("eq. 76 4P", hover_plant(InputConvention::PaperEq76, 4)),
        ("coupled", coupled),
    ];
    let mut saw_non_monotone = false;
    for (name, (plant, load)) in cases {
        let s = q_sweep(
            &plant,
            &load,
            &SweepOptions {
                q_min,
                q_max,
                points: 17,
                ..Default::default()
            },
        )
        .unwrap();
        let n = 2001;
        let qs: Vec<f64> = (0..n)
            .map(|k| q_min * (q_max / q_min).powf(k as f64 / (n - 1) as f64))
            .collect();
        let red: Vec<Vec<f64>> = qs.iter().map(|q| reductions(&plant, &load, *q)).collect();
        for i in 0..3 {
            let r: Vec<f64> = red.iter().map(|v| v[i]).collect();
            for (level, got) in [(60.0, s.q_at_60pct[i]), (90.0, s.q_at_90pct[i])] {
                let first = r.iter().position(|v| *v >= level);
                match (first, got) {
                    (Some(j), Some(q)) if j > 0 => {
                        let slack = 10f64.powf(1e-9);
                        assert!(
                            qs[j - 1] / slack <= q && q <= qs[j] * slack,
                            "{name} output {i} level {level}: {q} not in [{}, {}]",
                            qs[j - 1],
                            qs[j]
                        );
                        let at = reductions(&plant, &load, q)[i];
                        assert!((at - level).abs() < 1e-6, "{at}");
                    }
                    (Some(0), Some(q)) => assert_eq!(q, q_min),
                    (None, None) => {}
                    // The coarse sweep can miss a crossing that the fine grid sees only when
                    // the curve re-crosses within one coarse interval; not on these cases.
                    other => panic!("{name} output {i} level {level}: {other:?}"),
                }
            }
            let falls = (1..n).any(|k| r[k] < r[k - 1] - 1e-9);
            assert_eq!(!s.monotone[i], falls, "{name} output {i}");
            assert_eq!(s.falls_at_q[i].is_some(), falls);
            saw_non_monotone |= falls;
            let neg = (1..n).find(|&k| r[k - 1] >= 0.0 && r[k] < 0.0);
            match (neg, s.negative_at_q[i]) {
                _ if r[0] < 0.0 => assert_eq!(s.negative_at_q[i], Some(q_min)),
                (Some(k), Some(q)) => {
                    assert!(qs[k - 1] * 0.999 <= q && q <= qs[k] * 1.001, "{q}");
                    assert!(reductions(&plant, &load, q)[i].abs() < 1e-6);
                }
                (None, None) => {}
                other => panic!("{name} output {i} negative: {other:?}"),
            }
            println!(
                "{name} {}: q60 {:?} q90 {:?} monotone {} falls at {:?} negative at {:?} min {:.1}%",
                s.outputs[i],
                s.q_at_60pct[i],
                s.q_at_90pct[i],
                s.monotone[i],
                s.falls_at_q[i],
                s.negative_at_q[i],
                s.min_reduction_pct[i]
            );
        }
    }
    assert!(
        saw_non_monotone,
        "the coupled fixture must exercise the flags"
    );
}

/// Forward flight with a constant angle of attack: every strip load is proportional to u_t²
/// with u_t = Ωr + V sin ψ, so each generalized force is F(ψ) = Ω²I₂ + 2ΩV I₁ sin ψ + V² I₀ sin²ψ
/// with Iₖ = ∫ κ(x) rᵏ dx, κ = ½ρc(c_l W + (−c_d) V + (c c_m + c_l e) Θ) (eq. 78-87). Hence
/// 1P = 2ΩV I₁ (sin), 2P = −V² I₀/2 (cos), 3P = 4P = 0, mean Ω² I₂ + V² I₀/2. The Iₖ are
/// integrated here with the trapezoid rule on the model's grid (the rule of the crate, so the
/// comparison is exact up to round-off: 1e-10 relative, 1e-10 of the 1P amplitude for the zeros).
/// The default forward-flight case then runs with 2 channels per harmonic.
#[test]
fn forward_flight_harmonics_match_the_closed_form() {
    let model = paper_plant(6.5, 0.07).unwrap();
    let geom = RotorGeometry::bo105(-0.02);
    let co = AirfoilCoefficients::naca23012();
    let ff = ForwardFlight::default();
    let loads = aero::forward_flight_loads(&geom, &co, &ff, &model.span_m, 72).unwrap();
    let ex = aero::forward_flight_excitation(&model, &loads, 4, geom.rotor_speed_rad_s).unwrap();
    let om = geom.rotor_speed_rad_s;
    let v = ff.advance_ratio * om * geom.radius_m();
    let al = ff.angle_of_attack_rad;
    let (cl, cd) = (
        co.lift_slope_per_rad * al,
        co.d0 + co.d1 * al + co.d2 * al * al,
    );
    let c = geom.chord_m;
    let half_rho_c = 0.5 * geom.air_density_kg_m3 * c;
    let trap = |f: &[f64]| -> f64 {
        model
            .span_m
            .windows(2)
            .zip(f.windows(2))
            .map(|(x, y)| 0.5 * (x[1] - x[0]) * (y[0] + y[1]))
            .sum()
    };
    for (n, m) in model.modes.iter().enumerate() {
        let kappa: Vec<f64> = (0..model.span_m.len())
            .map(|j| {
                half_rho_c
                    * (cl * m.shape.w[j] - cd * m.shape.v[j]
                        + (c * co.cm + cl * geom.lift_arm_m) * m.shape.theta[j])
            })
            .collect();
        let ik = |k: i32| -> f64 {
            let f: Vec<f64> = kappa
                .iter()
                .zip(&model.span_m)
                .map(|(kv, x)| kv * (geom.root_offset_m + x).powi(k))
                .collect();
            trap(&f)
        };
        let (i0, i1, i2) = (ik(0), ik(1), ik(2));
        let one = 2.0 * om * v * i1;
        let two = -v * v * i0 / 2.0;
        let mean = om * om * i2 + v * v * i0 / 2.0;
        let h = &ex.harmonics;
        assert!((h[0].sin[n] - one).abs() < 1e-10 * one.abs(), "{n}");
        assert!(h[0].cos[n].abs() < 1e-10 * one.abs());
        assert!((h[1].cos[n] - two).abs() < 1e-10 * two.abs());
        assert!(h[1].sin[n].abs() < 1e-10 * one.abs());
        assert!((h[0].amplitude[n] - one.abs()).abs() < 1e-10 * one.abs());
        for k in [2, 3] {
            assert!(h[k].amplitude[n] < 1e-10 * one.abs(), "{}P", k + 1);
        }
        assert!((ex.mean[n] - mean).abs() < 1e-10 * mean.abs());
    }
    let spec = CaseSpec {
        geometry: geom,
        flight: Flight::Forward(ff),
        t_end_s: 3.0,
        window_start_s: 2.0,
        ..CaseSpec::paper_hover(800.0)
    };
    let fd = forward_flight_disturbance(&model, &spec).unwrap();
    assert_eq!(fd.disturbance.channels.len(), 8);
    let out = run_case_with(&model, &spec, &fd.disturbance).unwrap();
    let s = out.result.settings.as_ref().unwrap();
    assert_eq!(s.excitation_frequency_rad_s, [44.5, 89.0, 133.5, 178.0]);
    assert!(s.load.contains("1P..4P"), "{}", s.load);
    // The harmonics act at their full strip-theory amplitude: no load fraction is reported
    // (it was the spec's unused 2 % before).
    assert_eq!(s.load_fraction, None);
    assert_eq!(
        out.result.state_space.as_ref().unwrap().disturbances[0],
        "w_1p_cos"
    );
    assert!(out.result.flap.reduction_pct > 0.0);
    // The strip-theory 4P harmonic is zero with a constant angle of attack: a named error.
    let e = run_case(
        &model,
        &CaseSpec {
            load: control::case::LoadModel::AzimuthHarmonic(4),
            ..spec.clone()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("4P"), "{e}");
    // The scaled-hover form stays available and is labelled.
    let scaled = run_case(
        &model,
        &CaseSpec {
            load: control::case::LoadModel::Fraction(VibratoryLoad::default()),
            ..spec
        },
    )
    .unwrap();
    let scaled = scaled.result.settings.unwrap();
    assert!(scaled.load.contains("scaled-hover"));
    assert_eq!(
        scaled.load_fraction,
        Some(VibratoryLoad::default().fraction)
    );
}
