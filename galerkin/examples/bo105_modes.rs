//! Bo 105 blade with rough section properties: first three flap, lag and torsion frequencies,
//! non-rotating and at Ω = 44.5 rad/s, and the solve time.
//!
//! Run with `cargo run -p galerkin --example bo105_modes`.

use galerkin::{Beam, BeamStation, GalerkinOptions, GalerkinSystem};
use modal::ModeKind;

fn main() -> Result<(), galerkin::GalerkinError> {
    let station = BeamStation {
        r_m: 0.0,
        mass_per_length: 3.5,
        ei_flap: 2.0e4,
        ei_lag: 4.0e5,
        gj: 2.0e4,
        ea: 1.0e8,
        e: -0.03,
        k_m1: 0.01,
        k_m2: 0.07,
        // The rough estimate has no tension-centre or normal mass-centre data.
        ..BeamStation::default()
    };
    // l and e₁ of the paper's Table 3.
    let untwisted = Beam::uniform_station(bo105::BLADE_LENGTH_M, bo105::ROOT_OFFSET_M, station)?;
    let twisted = untwisted.clone().with_twist(galerkin::Twist {
        pretwist_rad: (-8.0f64).to_radians(),
        pitch_rad: 0.0,
    })?;
    let options = GalerkinOptions::default();
    for (name, beam) in [("untwisted", &untwisted), ("pretwist -8 deg", &twisted)] {
        for omega in [0.0, 44.5] {
            let repeats = 50;
            let t0 = std::time::Instant::now();
            for _ in 0..repeats {
                std::hint::black_box(GalerkinSystem::assemble(beam, &options)?);
            }
            let system = GalerkinSystem::assemble(beam, &options)?;
            let t1 = std::time::Instant::now();
            for _ in 0..repeats {
                std::hint::black_box(system.solve(omega)?);
            }
            let sol = system.solve(omega)?;
            let t2 = std::time::Instant::now();
            println!(
                "{name}, Omega = {omega} rad/s  (assembly {:.2} ms, eigen-solution {:.2} ms, N = {} per family)",
                (t1 - t0).as_secs_f64() * 1e3 / repeats as f64,
                (t2 - t1).as_secs_f64() * 1e3 / repeats as f64,
                options.n_flap
            );
            for kind in [ModeKind::Flap, ModeKind::Lag, ModeKind::Torsion] {
                let f: Vec<String> = sol
                    .frequencies_of_kind(kind)
                    .iter()
                    .take(3)
                    .map(|w| format!("{:.3} Hz", w / (2.0 * std::f64::consts::PI)))
                    .collect();
                println!("  {kind:8}: {}", f.join(", "));
            }
            let o = sol.orthonormality();
            println!("  eq. 47 max error: {:.2e}", o.max_error());
            for (i, m) in sol.modes.iter().take(8).enumerate() {
                let p = m.participation;
                println!(
                    "  mode {}: {:.3} Hz {:8} flap {:.3} lag {:.3} torsion {:.3}",
                    i + 1,
                    m.omega_rad_s / (2.0 * std::f64::consts::PI),
                    m.kind,
                    p.flap,
                    p.lag,
                    p.torsion
                );
            }
        }
    }
    Ok(())
}
