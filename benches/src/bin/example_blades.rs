//! `example_blades`: the shipped example blades on a given mesh, FE against Galerkin at rest
//! and at the rotor speed, and rotorfe against CalculiX on the exported lofted deck (see
//! `benches::example_blades`).
//!
//! ```text
//! example_blades [--mesh fine] [--element c3d8i] [--nmodes 20] [--ccx-mesh 16x3x96]
//!                [--ccx-element c3d8i] [--blades examples/blades/a.toml,...] [--out FILE.md]
//! ```

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

/// The same allocator as the `rotorfe` binary (fe_eigen::huge_pages), so that the solves
/// measured here are the ones the command line runs.
#[global_allocator]
static ALLOCATOR: fe_eigen::huge_pages::HugePageAllocator = fe_eigen::huge_pages::HugePageAllocator;

use benches::error::BenchError;
use benches::example_blades::{deck_check, solver_check};
use clap::Parser;
use fe_blade::ElementChoice;

/// The example blades: lofted FE against Galerkin, and against CalculiX on the deck.
#[derive(Debug, Parser)]
#[command(name = "example_blades", version)]
struct Args {
    /// Mesh of the FE-against-Galerkin check (preset, element count or divisions).
    #[arg(long, default_value = "fine")]
    mesh: String,
    /// Element of that check.
    #[arg(long, default_value = "c3d8i")]
    element: ElementChoice,
    /// FE modes solved.
    #[arg(long, default_value_t = 20)]
    nmodes: usize,
    /// Mesh of the CalculiX check (none: no CalculiX check).
    #[arg(long)]
    ccx_mesh: Option<String>,
    /// Element of the CalculiX check.
    #[arg(long, default_value = "c3d8i")]
    ccx_element: ElementChoice,
    /// The blade configurations.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "examples/blades/tapered_composite.toml,examples/blades/airfoil_blend.toml"
    )]
    blades: Vec<PathBuf>,
    /// Write the markdown report to this file as well.
    #[arg(long)]
    out: Option<PathBuf>,
}

fn run(args: &Args) -> Result<(), BenchError> {
    if args.nmodes == 0 || args.nmodes > 200 {
        return Err(BenchError::invalid("--nmodes", args.nmodes, "1 to 200"));
    }
    let mut md = String::new();
    for blade in &args.blades {
        let c = solver_check(blade, &args.mesh, args.element, args.nmodes)?;
        let _ = writeln!(
            md,
            "### {} — FE ({} {:?}, {} DOFs) against Galerkin\n\nFE build {:.1} s, solve at both speeds {:.1} s ({} modes).\n\n| Ω (rad/s) | mode | FE (Hz) | Galerkin (Hz) | FE/Galerkin − 1 | MAC |\n|---|---|---|---|---|---|",
            blade.display(),
            c.mesh,
            args.element,
            c.n_dofs,
            c.build_seconds,
            c.solve_seconds,
            args.nmodes
        );
        for m in &c.modes {
            let _ = writeln!(
                md,
                "| {} | {:?} 1 | {:.4} | {:.4} | {:+.2} % | {:.4} |",
                m.omega_rad_s,
                m.kind,
                m.fe_hz,
                m.galerkin_hz,
                100.0 * m.gap,
                m.mac
            );
        }
        md.push('\n');
        if let Some(mesh) = &args.ccx_mesh {
            match deck_check(blade, mesh, args.ccx_element, 10)? {
                None => md.push_str("CalculiX (ccx) is not on the PATH: no deck check.\n\n"),
                Some(d) => {
                    let _ = writeln!(
                        md,
                        "rotorfe against CalculiX on the exported deck ({mesh} {:?}, {} point mass(es)): largest |rotorfe/ccx − 1| = {:.2e}\n\n| mode | rotorfe (Hz) | ccx (Hz) | rotorfe/ccx − 1 |\n|---|---|---|---|",
                        args.ccx_element, d.point_masses, d.max_gap
                    );
                    for (i, (a, c)) in d.rotorfe_hz.iter().zip(&d.ccx_hz).enumerate() {
                        let _ =
                            writeln!(md, "| {} | {a:.4} | {c:.4} | {:+.2e} |", i + 1, a / c - 1.0);
                    }
                    md.push('\n');
                }
            }
        }
    }
    print!("{md}");
    if let Some(out) = &args.out {
        std::fs::write(out, &md).map_err(BenchError::io(format!("{}", out.display())))?;
    }
    Ok(())
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
