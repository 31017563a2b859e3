//! The `refinement` benchmark end to end on a small blade mesh: what it reports is a solve, not
//! a timing, so its accuracy claims are checked here (timings are never asserted).

use std::process::Command;

fn refinement(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_refinement"))
        .args(args)
        .output()
        .expect("run refinement")
}

/// On a ~1,000-brick blade at 44.5 rad/s with σ = 1.15e6 rad²/s² (inside the band, away from
/// every eigenvalue), the f32 factor's refinement and f32-preconditioned GMRES must both reach
/// the benchmark's own target, 10× the f64 solve's relative residual (the reference: the f64
/// LDLᵀ solve of the same block); every reported residual is finite and the residual
/// sequence ends at or below the target exactly when a step count is reported. At σ = 0 and
/// rest the same f32 factor is reported as diverging (contraction > 1), the finding the
/// benchmark documents: κ(K) of the blade exceeds 1/ε₃₂.
#[test]
fn refinement_reports_converged_solves_and_the_divergence_at_rest() {
    let out = refinement(&[
        "--mesh",
        "1000",
        "--omegas",
        "0,44.5",
        "--shifts",
        "0,1.15e6",
        "--rhs",
        "2",
        "--max-steps",
        "60",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let cases: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).expect("json");
    assert_eq!(cases.len(), 4);
    for c in &cases {
        let f64_residual = c["f64_residual"].as_f64().unwrap();
        let target = (10.0 * f64_residual).max(1e-14);
        let residuals: Vec<f64> = c["refinement_residuals"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r.as_f64().unwrap())
            .collect();
        assert!(residuals.iter().all(|r| r.is_finite()), "{c}");
        let last = *residuals.last().unwrap();
        match c["steps_to_f64_accuracy"].as_u64() {
            Some(k) => {
                assert_eq!(k as usize, residuals.len(), "{c}");
                assert!(last <= target, "{c}");
            }
            None => assert!(last > target, "{c}"),
        }
        let (omega, sigma) = (
            c["omega_rad_s"].as_f64().unwrap(),
            c["sigma"].as_f64().unwrap(),
        );
        if sigma > 0.0 && omega > 0.0 {
            assert!(c["steps_to_f64_accuracy"].as_u64().is_some(), "{c}");
            assert!(
                c["gmres_iterations"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .all(|k| k.as_u64().is_some()),
                "{c}"
            );
        }
        if sigma == 0.0 && omega == 0.0 {
            assert!(c["contraction"].as_f64().unwrap() > 1.0, "{c}");
        }
    }
}

/// Bad arguments are named.
#[test]
fn bad_arguments_name_the_flag() {
    let out = refinement(&["--rhs", "0"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--rhs"));
}
