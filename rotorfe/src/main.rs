//! The `rotorfe` command line.

use clap::Parser;
use rotorfe::cli::Cli;

/// Large blocks (sparse factors, matrices) on transparent huge pages: fewer page faults per
/// factorization (fe_eigen::huge_pages).
#[global_allocator]
static ALLOCATOR: fe_eigen::huge_pages::HugePageAllocator = fe_eigen::huge_pages::HugePageAllocator;

fn main() {
    let cli = Cli::parse();
    if let Err(e) = rotorfe::signals::install() {
        eprintln!("warning: SIGINT/SIGTERM will not clean temporary outputs: {e}");
    }
    if let Err(e) = rotorfe::commands::run(cli) {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
