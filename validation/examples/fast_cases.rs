//! Runs rotorfe's fast reference cases through the `validation` library (the same registry and
//! runner as the `rotorfe-validate` binary) and prints, per case, its verdict, its worst
//! comparison (measured against reference, relative error against the stated tolerance) and its
//! time, then the totals.
//!
//! Run: `cargo run --release -p validation --example fast_cases [-- GROUP]`, GROUP one of
//! section, galerkin, fe, eigen, control, cross-solver, calculix (default: every group). The
//! whole report, slow cases included, is `cargo run --release -p validation --bin rotorfe-validate`.

use validation::report::{Selection, run_selected};
use validation::{Group, Status, cases};

fn main() -> Result<(), validation::ValidationError> {
    let group = std::env::args()
        .nth(1)
        .map(|g| Group::parse(&g))
        .transpose()?;
    let selection = Selection {
        fast_only: true,
        group,
    };
    let results = run_selected(&cases::all(), &selection);
    let mut counts = [0usize; 3];
    for r in &results {
        let status = r.status();
        counts[match status {
            Status::Pass => 0,
            Status::Fail => 1,
            Status::Skip => 2,
        }] += 1;
        let worst = match r.outcome.worst() {
            Some(c) => format!(
                "worst {}: {:.6e} vs {:.6e}, rel. error {:.1e} (tol {:.0e})",
                c.quantity, c.measured, c.reference, c.relative_error, c.tolerance
            ),
            None => r
                .outcome
                .skipped
                .clone()
                .or_else(|| r.outcome.details.first().cloned())
                .unwrap_or_default(),
        };
        println!(
            "{:<4} {:<32} {:>7.3} s  {worst}",
            status.label(),
            r.case.id,
            r.seconds
        );
    }
    println!(
        "{} cases: {} passed, {} failed, {} skipped",
        results.len(),
        counts[0],
        counts[1],
        counts[2]
    );
    Ok(())
}
