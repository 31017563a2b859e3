//! The plant out: the state space, weights, settings and estimator in the case
//! result, the `.npz` export, K rebuilt from the exported plant, q = 0, output weighting at
//! stations, the eq. 76 sign with several load channels, and degenerate models.

use control::ControlError;
use control::aero::{self, ExcitationFrequency, HoverTrim, VibratoryLoad, Waveform};
use control::case::{CaseSpec, Controller, run_case};
use control::lqg::{LqgSettings, SensorSet, design_lqg_with};
use control::lqr::{LqrWeights, Weighting, design_lqr};
use control::state_space::{
    InputConvention, ModalStateSpace, ModeSelection, OutputSelection, StateSpaceOptions,
};
use modal::uniform_blade::paper_plant;
use modal::{ModalModel, ModeKind};
use nalgebra::DMatrix;

fn mat(rows: &[Vec<f64>]) -> DMatrix<f64> {
    let c = rows.first().map_or(0, |r| r.len());
    DMatrix::from_row_iterator(rows.len(), c, rows.iter().flatten().copied())
}

/// Solves Aᵀ X + X A + W = 0 through the Kronecker form (I ⊗ Aᵀ + Aᵀ ⊗ I) vec X = −vec W
/// (column-major vec), by dense LU: an implementation independent of the crate's solvers.
fn lyap_kron(a: &DMatrix<f64>, w: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    let at = a.transpose();
    let mut big = DMatrix::zeros(n * n, n * n);
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                // (I ⊗ Aᵀ): block (j, j) = Aᵀ; (Aᵀ ⊗ I): block (j, k) = Aᵀ[j,k] I.
                big[(j * n + i, j * n + k)] += at[(i, k)];
                big[(j * n + i, k * n + i)] += at[(j, k)];
            }
        }
    }
    let rhs = DMatrix::from_column_slice(n * n, 1, (-w).as_slice());
    let x = big.lu().solve(&rhs).unwrap();
    let x = DMatrix::from_column_slice(n, n, x.as_slice());
    (&x + x.transpose()) * 0.5
}

/// The CARE Aᵀ P + P A − P B R⁻¹ Bᵀ P + Q = 0 by Kleinman's Newton iteration from K₀ = 0
/// (valid for a stable A), each step a Kronecker Lyapunov solve (Kleinman 1968).
fn care_kleinman(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> DMatrix<f64> {
    let rinv = r.clone().try_inverse().unwrap();
    let mut k = DMatrix::zeros(b.ncols(), a.nrows());
    let mut p = DMatrix::zeros(a.nrows(), a.nrows());
    for _ in 0..100 {
        let ak = a - b * &k;
        let next = lyap_kron(&ak, &(q + k.transpose() * r * &k));
        let done = (&next - &p).amax() <= 1e-15 * next.amax();
        p = next;
        k = &rinv * b.transpose() * &p;
        if done {
            break;
        }
    }
    p
}

fn rel(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).amax() / b.amax()
}

/// The hover case result carries the plant it used: labels, A–G equal to an independently
/// built plant (exact), Q = 800 I and R = I in full, the settings of the paper case, poles
/// labelled; K rebuilt from the exported A, B, Q, R by an independent Kleinman-Newton CARE in
/// this test matches to 1e-9 relative (the acceptance test).
#[test]
fn case_result_carries_the_plant_and_k_is_reproducible() {
    let model = paper_plant(6.5, 0.07).unwrap();
    let spec = CaseSpec::paper_hover(800.0);
    let out = run_case(&model, &spec).unwrap();
    let r = &out.result;
    let ss = r.state_space.as_ref().unwrap();
    assert_eq!(
        ss.states,
        [
            "q_flap1",
            "qdot_flap1",
            "q_lag1",
            "qdot_lag1",
            "q_torsion1",
            "qdot_torsion1"
        ]
    );
    assert_eq!(ss.inputs, ["u_flap1", "u_lag1", "u_torsion1"]);
    assert_eq!(ss.outputs, ["tip_flap_m", "tip_lag_m", "tip_torsion_rad"]);
    assert_eq!(ss.disturbances, ["w_load"]);
    assert_eq!(r.gain_columns, ss.states);
    // Plant rebuilt here from the same loads.
    let geom = spec.geometry;
    let h = aero::hover_loads(
        &geom,
        &spec.coefficients,
        HoverTrim::AngleOfAttack(4f64.to_radians()),
        &model.span_m,
    )
    .unwrap();
    let steady = aero::generalized_forces(&model, &h.loads).unwrap();
    let vib = aero::vibratory_disturbance(&model, &steady, &VibratoryLoad::default()).unwrap();
    let plant = ModalStateSpace::new(&model, &Default::default(), &vib.channels).unwrap();
    assert_eq!(mat(&ss.a), plant.a);
    assert_eq!(mat(&ss.b), plant.b);
    assert_eq!(mat(&ss.c), plant.c);
    assert_eq!(mat(&ss.g), plant.g);
    assert_eq!(mat(&ss.d), DMatrix::<f64>::zeros(3, 3));
    let w = r.weights.as_ref().unwrap();
    assert_eq!(mat(&w.q), DMatrix::identity(6, 6) * 800.0);
    assert_eq!(mat(&w.r), DMatrix::identity(3, 3));
    let s = r.settings.as_ref().unwrap();
    assert_eq!(s.excitation_frequency_rad_s, [44.5]);
    assert_eq!(s.load_fraction, Some(0.02));
    assert_eq!((s.dt_s, s.t_end_s, s.window_start_s), (2e-4, 30.0, 25.0));
    assert!((s.window_end_s - 30.0).abs() < 1e-9);
    assert!(r.estimator.is_none());
    assert_eq!(r.labelled_poles.len(), 6);
    for (p, q) in r.labelled_poles.iter().zip(&r.closed_loop_poles) {
        assert_eq!([p.re, p.im], *q);
    }
    // K from the exported matrices with an independent CARE.
    let a = mat(&ss.a);
    let b = mat(&ss.b);
    let p = care_kleinman(&a, &b, &mat(&w.q), &mat(&w.r));
    let k = mat(&w.r).try_inverse().unwrap() * b.transpose() * p;
    let e = rel(&mat(&r.gain), &k);
    assert!(e < 1e-9, "K mismatch {e:e}");
    // The JSON block names the keys.
    let j = serde_json::to_value(r).unwrap();
    for key in [
        "a",
        "b",
        "c",
        "d",
        "g",
        "states",
        "inputs",
        "outputs",
        "disturbances",
    ] {
        assert!(j["state_space"].get(key).is_some(), "{key}");
    }
    assert!(j["weights"]["q"].is_array() && j["settings"]["dt_s"].is_number());
    assert!(j.get("estimator").is_none());
    // The earlier fields are unchanged in kind.
    assert!(j["gain"].is_array() && j["flap"]["reduction_pct"].is_number());
}

/// Reads a stored-entry ZIP archive (APPNOTE 4.3: local headers, CRC-32 checked) and parses
/// each NPY 1.0 member (magic, header dict, `<f8` C-order 2-D data) by hand: an independent
/// reader of what `numpy.load` reads.
fn read_npz_by_hand(bytes: &[u8]) -> Vec<(String, usize, usize, Vec<f64>)> {
    let u16at = |i: usize| u16::from_le_bytes([bytes[i], bytes[i + 1]]) as usize;
    let u32at = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().unwrap()) as usize;
    let mut out = vec![];
    let mut i = 0;
    while u32at(i) == 0x0403_4b50 {
        assert_eq!(u16at(i + 8), 0, "stored");
        let crc = u32at(i + 14) as u32;
        let size = u32at(i + 18);
        let name_len = u16at(i + 26);
        let extra = u16at(i + 28);
        let name = String::from_utf8(bytes[i + 30..i + 30 + name_len].to_vec()).unwrap();
        let data = &bytes[i + 30 + name_len + extra..i + 30 + name_len + extra + size];
        assert_eq!(crc32fast::hash(data), crc, "{name}: CRC-32");
        assert_eq!(&data[..6], b"\x93NUMPY");
        let hlen = u16::from_le_bytes([data[8], data[9]]) as usize;
        let header = std::str::from_utf8(&data[10..10 + hlen]).unwrap();
        assert!(header.contains("'descr': '<f8'"), "{header}");
        assert!(header.contains("'fortran_order': False"), "{header}");
        let sh = &header[header.find("'shape': (").unwrap() + 10..];
        let sh = &sh[..sh.find(')').unwrap()];
        let dims: Vec<usize> = sh
            .split(',')
            .filter(|t| !t.trim().is_empty())
            .map(|t| t.trim().parse().unwrap())
            .collect();
        assert_eq!(dims.len(), 2, "{name}");
        let body = &data[10 + hlen..];
        assert_eq!(body.len(), 8 * dims[0] * dims[1], "{name}");
        let vals = body
            .chunks(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect();
        out.push((
            name.trim_end_matches(".npy").to_string(),
            dims[0],
            dims[1],
            vals,
        ));
        i += 30 + name_len + extra + size;
    }
    assert_eq!(
        u32at(i),
        0x0201_4b50,
        "central directory follows the entries"
    );
    out
}

/// The LQG result's `.npz` export holds A, B, C, D, G, K, L (and Q, R, W, V, the compensator)
/// with the values of the JSON result, bit for bit (reference: the JSON arrays; read back with
/// the hand parser above, and with python3's numpy.load when numpy is installed). Also checks
/// the estimator block: W, V and the sensors the settings asked for.
#[test]
fn npz_export_reads_back_by_name() {
    let model = paper_plant(6.5, 0.07).unwrap();
    let settings = LqgSettings {
        process_noise: 2.0,
        measurement_noise: 1e-6,
        sensors: SensorSet::Both,
        recovery: 0.0,
    };
    let spec = CaseSpec {
        controller: Controller::LqgWith(settings),
        t_end_s: 2.0,
        window_start_s: 1.0,
        ..CaseSpec::paper_hover(800.0)
    };
    let out = run_case(&model, &spec).unwrap();
    let r = &out.result;
    let est = r.estimator.as_ref().unwrap();
    assert_eq!(est.sensors.len(), 6);
    assert_eq!(est.sensors[3], "tip_flap_rate_m_s");
    assert_eq!(mat(&est.measurement_noise), DMatrix::identity(6, 6) * 1e-6);
    let wm = mat(&est.process_noise);
    for i in 0..6 {
        assert_eq!(wm[(i, i)], if i % 2 == 1 { 2.0 } else { 0.0 });
    }
    let parts: Vec<_> = r.labelled_poles.iter().map(|p| p.part).collect();
    assert_eq!(parts.len(), 12);
    assert!(
        parts[..6]
            .iter()
            .all(|p| *p == control::report::PolePart::Regulator)
    );
    assert!(
        parts[6..]
            .iter()
            .all(|p| *p == control::report::PolePart::Estimator)
    );

    let dir = std::env::temp_dir().join(format!("control_npz_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("plant.npz");
    control::export::write_result_npz(&path, r).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let arrays = read_npz_by_hand(&bytes);
    let get = |n: &str| {
        arrays
            .iter()
            .find(|a| a.0 == n)
            .unwrap_or_else(|| panic!("{n}"))
    };
    let ss = r.state_space.as_ref().unwrap();
    for (name, rows) in [
        ("A", &ss.a),
        ("B", &ss.b),
        ("C", &ss.c),
        ("D", &ss.d),
        ("G", &ss.g),
        ("K", &r.gain),
        ("L", &est.kalman_gain),
        ("W", &est.process_noise),
        ("V", &est.measurement_noise),
    ] {
        let (_, nr, nc, vals) = get(name);
        assert_eq!((*nr, *nc), (rows.len(), rows[0].len()), "{name}");
        let flat: Vec<f64> = rows.iter().flatten().copied().collect();
        assert_eq!(vals, &flat, "{name}");
    }
    for name in ["Q", "R", "Ak", "Bk", "Ck", "Dk", "M", "Cs"] {
        get(name);
    }
    // numpy itself, when present.
    let has_numpy = std::process::Command::new("python3")
        .args(["-c", "import numpy"])
        .status()
        .is_ok_and(|s| s.success());
    if has_numpy {
        let script = format!(
            "import numpy as np; d = np.load({:?}); print(' '.join(repr(float(d[k].sum())) + ':' + 'x'.join(map(str, d[k].shape)) for k in ['A','B','C','D','G','K','L']))",
            path.display().to_string()
        );
        let o = std::process::Command::new("python3")
            .args(["-c", &script])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let text = String::from_utf8(o.stdout).unwrap();
        for (tok, name) in text
            .split_whitespace()
            .zip(["A", "B", "C", "D", "G", "K", "L"])
        {
            let (sum, shape) = tok.split_once(':').unwrap();
            let (_, nr, nc, vals) = get(name);
            assert_eq!(shape, format!("{nr}x{nc}"), "{name}");
            let s: f64 = sum.parse().unwrap();
            let want: f64 = vals.iter().sum();
            assert!((s - want).abs() <= 1e-12 * want.abs().max(1e-300), "{name}");
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// The Kalman gain of `design_lqg_with` equals the filter Riccati solved here independently:
/// A P + P Aᵀ − P C_sᵀ V⁻¹ C_s P + Γ W Γᵀ = 0 as the Kleinman CARE of (Aᵀ, C_sᵀ), L = P C_sᵀ V⁻¹,
/// for each sensor set and two noise ratios (tolerance 1e-9 relative).
#[test]
fn kalman_gain_matches_an_independent_filter_riccati() {
    let model = paper_plant(6.5, 0.07).unwrap();
    let plant = ModalStateSpace::new(&model, &Default::default(), &[]).unwrap();
    for sensors in [
        SensorSet::Displacement,
        SensorSet::Velocity,
        SensorSet::Both,
    ] {
        for (w, v) in [(1.0, 1e-4), (3.0, 1e-7)] {
            let s = LqgSettings {
                process_noise: w,
                measurement_noise: v,
                sensors,
                recovery: 0.0,
            };
            let d = design_lqg_with(&plant, &LqrWeights::paper(10.0), &s).unwrap();
            // Sensor matrix built here: displacement rows C on q, velocity rows C on q̇.
            let mut cv = DMatrix::zeros(3, 6);
            for k in 0..3 {
                for i in 0..3 {
                    cv[(i, 2 * k + 1)] = plant.c[(i, 2 * k)];
                }
            }
            let cs = match sensors {
                SensorSet::Displacement => plant.c.clone(),
                SensorSet::Velocity => cv,
                SensorSet::Both => {
                    let mut c = DMatrix::zeros(6, 6);
                    c.view_mut((0, 0), (3, 6)).copy_from(&plant.c);
                    c.view_mut((3, 0), (3, 6)).copy_from(&cv);
                    c
                }
            };
            assert_eq!(d.estimator.sensors, cs);
            let mut gw = DMatrix::zeros(6, 6);
            for k in 0..3 {
                gw[(2 * k + 1, 2 * k + 1)] = w;
            }
            let vm = DMatrix::identity(cs.nrows(), cs.nrows()) * v;
            let p = care_kleinman(&plant.a.transpose(), &cs.transpose(), &gw, &vm);
            let l = &p * cs.transpose() / v;
            let e = rel(&d.estimator.gain, &l);
            assert!(e < 1e-9, "{sensors:?} w={w} v={v}: {e:e}");
        }
    }
}

/// q = 0 is a valid LQR: K = 0 exactly, P = 0, the open-loop poles, and a case with zero
/// reduction (reference: the cost of eq. 91 with Q = 0 is minimized by u = 0 for a stable A).
#[test]
fn zero_weight_is_a_valid_lqr() {
    let model = paper_plant(6.5, 0.07).unwrap();
    let plant = ModalStateSpace::new(&model, &Default::default(), &[]).unwrap();
    let d = design_lqr(&plant, &LqrWeights::paper(0.0)).unwrap();
    assert!(d.gain.iter().all(|v| *v == 0.0));
    assert!(d.riccati.x.iter().all(|v| *v == 0.0));
    let out = run_case(
        &model,
        &CaseSpec {
            t_end_s: 3.0,
            window_start_s: 2.0,
            ..CaseSpec::paper_hover(0.0)
        },
    )
    .unwrap();
    for o in [&out.result.flap, &out.result.lag, &out.result.torsion] {
        assert_eq!(o.reduction_pct, 0.0);
    }
    // σ_min(I + L) = 1 everywhere for L = 0.
    let rb = out.result.robustness.unwrap();
    assert!((rb.min_return_difference - 1.0).abs() < 1e-15);
}

/// `Weighting::Outputs` at stations builds Q = q Σ CₛᵀCₛ: at the tip alone it equals q·CᵀC of
/// the tip outputs (1e-12 relative: the tip is the last span station), and two stations add.
#[test]
fn output_weighting_at_stations() {
    let model = paper_plant(6.5, 0.07).unwrap();
    let plant = ModalStateSpace::new(&model, &Default::default(), &[]).unwrap();
    let tip = *model.span_m.last().unwrap();
    let q = 7.0;
    let w = LqrWeights::from_weighting(
        &model,
        &plant,
        &Weighting::Outputs {
            stations_m: vec![tip],
        },
        q,
        1.0,
    )
    .unwrap();
    let qm = w.q_matrix(6, &plant.c).unwrap();
    let want = plant.c.transpose() * &plant.c * q;
    assert!(rel(&qm, &want) < 1e-12);
    let mid = model.span_m[20];
    let w2 = LqrWeights::from_weighting(
        &model,
        &plant,
        &Weighting::Outputs {
            stations_m: vec![mid, tip],
        },
        q,
        1.0,
    )
    .unwrap();
    let cm = ModalStateSpace::new(
        &model,
        &StateSpaceOptions {
            outputs: OutputSelection::Station(mid),
            ..Default::default()
        },
        &[],
    )
    .unwrap()
    .c;
    let want2 = want + cm.transpose() * cm * q;
    assert!(rel(&w2.q_matrix(6, &plant.c).unwrap(), &want2) < 1e-12);
    assert_eq!(
        LqrWeights::from_weighting(&model, &plant, &Weighting::States, q, 1.0)
            .unwrap()
            .q_matrix(6, &plant.c)
            .unwrap(),
        DMatrix::identity(6, 6) * q
    );
}

fn hover_steady(model: &ModalModel) -> Vec<f64> {
    let h = aero::hover_loads(
        &aero::RotorGeometry::bo105(0.0),
        &aero::AirfoilCoefficients::naca23012(),
        HoverTrim::AngleOfAttack(4f64.to_radians()),
        &model.span_m,
    )
    .unwrap();
    aero::generalized_forces(model, &h.loads).unwrap()
}

/// Eq. 76 with the mode-frequency excitation (one channel per mode) puts the signed Fₙ in B,
/// as the single-channel 1P load does (before, B took |Fₙ| and the lag gain flipped sign).
/// Reference: B = diag(Fₙ) of eq. 76; exact.
#[test]
fn paper_form_keeps_the_sign_of_f_with_several_channels() {
    let model = paper_plant(6.5, 0.07).unwrap();
    let steady = hover_steady(&model);
    let plant_for = |freq| {
        let vib = aero::vibratory_disturbance(
            &model,
            &steady,
            &VibratoryLoad {
                fraction: 0.02,
                waveform: Waveform::Harmonic(freq),
            },
        )
        .unwrap();
        ModalStateSpace::new(
            &model,
            &StateSpaceOptions {
                convention: InputConvention::PaperEq76,
                ..Default::default()
            },
            &vib.channels,
        )
        .unwrap()
    };
    let one = plant_for(ExcitationFrequency::PerRev(1));
    let modes = plant_for(ExcitationFrequency::ModeFrequency);
    assert!(
        steady.iter().any(|f| *f < 0.0),
        "the test needs a negative F"
    );
    assert_eq!(one.b, modes.b);
    let k1 = design_lqr(&one, &LqrWeights::paper(2000.0)).unwrap().gain;
    let k2 = design_lqr(&modes, &LqrWeights::paper(2000.0)).unwrap().gain;
    assert!(rel(&k1, &k2) < 1e-12);
}

/// Degenerate models are typed errors naming the mode: a zero generalized force in the eq. 76
/// form (uncontrollable), zero tip values (unobservable), and a duplicated mode.
#[test]
fn degenerate_models_are_named_errors() {
    let model = paper_plant(6.5, 0.07).unwrap();
    let lag = model
        .modes
        .iter()
        .position(|m| m.kind == ModeKind::Lag)
        .unwrap();
    let mut f = hover_steady(&model);
    f[lag] = 0.0;
    let e = ModalStateSpace::new(
        &model,
        &StateSpaceOptions {
            convention: InputConvention::PaperEq76,
            ..Default::default()
        },
        &[f.clone()],
    )
    .unwrap_err();
    assert!(
        matches!(&e, ControlError::ModeUncontrollable { mode, .. } if mode == "lag 1"),
        "{e}"
    );
    // The physical form has its own actuator per mode: the same forces are fine.
    ModalStateSpace::new(&model, &Default::default(), &[f]).unwrap();

    let mut blind = model.clone();
    blind.modes[lag].tip = modal::ShapeValues {
        flap: 0.0,
        lag: 0.0,
        torsion: 0.0,
    };
    let e = ModalStateSpace::new(&blind, &Default::default(), &[]).unwrap_err();
    assert!(
        matches!(&e, ControlError::ModeUnobservable { mode, .. } if mode == "lag 1"),
        "{e}"
    );
    // At the root every shape is zero: the inner-station output is unobservable too.
    let e = ModalStateSpace::new(
        &model,
        &StateSpaceOptions {
            outputs: OutputSelection::Station(0.0),
            ..Default::default()
        },
        &[],
    )
    .unwrap_err();
    assert!(matches!(e, ControlError::ModeUnobservable { .. }), "{e}");

    let mut dup = model.clone();
    let mut copy = dup.modes[0].clone();
    copy.order = 2;
    dup.modes.push(copy);
    let e = ModalStateSpace::new(
        &dup,
        &StateSpaceOptions {
            modes: ModeSelection::Indices(vec![0, 3]),
            ..Default::default()
        },
        &[],
    )
    .unwrap_err();
    assert!(matches!(e, ControlError::DuplicateModes { .. }), "{e}");
    let kind = dup.modes[0].kind;
    assert!(
        e.to_string().contains(&format!("{kind} 1"))
            && e.to_string().contains(&format!("{kind} 2")),
        "{e}"
    );
}
