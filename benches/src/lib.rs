//! # benches
//!
//! Criterion benchmarks of the FE pipeline's kernels (`cargo bench -p benches`): element
//! stiffness (C3D8R, C3D8I, C3D8), assembly of K and M, the shifted LDLᵀ factorization with AMD
//! and METIS orderings, and shift-invert Lanczos, on structured block meshes whose sizes are
//! printed. The whole-blade ladder with times, peak memory and factor fill per phase is
//! `rotorfe convergence --levels …`.
//!
//! The `peer` binary runs rotorfe and CalculiX on the same exported Bo 105 blade mesh, each
//! in its own child process, and reports sizes, wall times, peak memory, rotorfe's phases and
//! kernel rates against the machine's GEMM and streaming rates, and the frequencies mode by
//! mode:
//!
//! ```text
//! cargo run --release -p benches --bin peer -- --mesh coarse --element c3d8i --nmodes 20 --out PEER.md
//! cargo run --release -p benches --bin peer -- --rates
//! ```
//!
//! * [`child`] — wall time and peak RSS of a child process (GNU time or `/proc` polling);
//! * [`calculix`] — the `.inp` deck, the ccx run and its `.dat` eigenvalue table;
//! * [`solve`] — rotorfe's in-process solve by phase, and its kernel rates;
//! * [`rates`] — the machine's dense GEMM and streaming-bandwidth rates;
//! * [`slepc_peer`] — SLEPc + MUMPS on 1, 2, … MPI ranks on rotorfe's own exported pencil
//!   (`--slepc-ranks 1,2`);
//! * [`peer`] — the combined report (markdown);
//! * [`elements`] — the element comparison on the blade (`elements` binary: C3D8R physical and
//!   stiffness, C3D8I, C3D8 on several meshes, at rest and rotating, beside ccx C3D8R/C3D8I);
//! * [`example_blades`] — the shipped example blades: lofted FE against Galerkin and against
//!   CalculiX on the exported deck (`example_blades` binary);
//! * [`error`] — typed errors.
//!
//! ```
//! use benches::calculix::parse_dat_eigenvalues;
//! use benches::peer::relative_difference;
//!
//! // A ccx eigenvalue table: mode, ω², ω (rad/s), f (Hz), imaginary part.
//! let dat = "     E I G E N V A L U E   O U T P U T\n\n MODE NO    EIGENVALUE\n\n      1   0.1083542E+05   0.1040933E+03   0.1656697E+02   0.0000000E+00\n";
//! let rows = parse_dat_eigenvalues(dat)?;
//! assert_eq!(rows[0].mode, 1);
//! // ω² = 10835.42 and ω = 104.0933 rad/s agree to the table's 7 digits.
//! assert!(relative_difference(rows[0].omega_rad_s.powi(2), rows[0].eigenvalue).abs() < 1e-6);
//! # Ok::<(), benches::error::BenchError>(())
//! ```
//!
//! This library also holds the criterion benchmarks' shared fixtures ([`block_beam`],
//! [`assembler`]).
#![warn(missing_docs)]

pub mod calculix;
pub mod child;
pub mod elements;
pub mod error;
pub mod example_blades;
pub mod peer;
pub mod rates;
pub mod refinement;
pub mod slepc_peer;
pub mod solve;

use fe_core::assembly::Assembler;
use fe_core::dofs::DofMap;
use fe_core::element::ElementKind;
use fe_core::material::{Isotropic, Material};
use fe_mesh::Mesh;

/// A slender steel-like block beam along x with `n` elements along the span and an
/// `n/10 × n/20` section (at least 2 × 1), clamped at x = 0.
pub fn block_beam(n: usize) -> Mesh {
    let ny = (n / 10).max(2);
    let nz = (n / 20).max(1);
    Mesh::block([0.0; 3], [1.0, 0.05, 0.025], [n, ny, nz], "steel")
}

/// The assembler of `mesh` with `kind` elements and a clamped `x_min` face.
pub fn assembler(mesh: &Mesh, kind: ElementKind) -> Assembler<'_> {
    let steel = Material::Isotropic(Isotropic::new(210e9, 0.3, 7800.0).expect("valid steel"));
    let dofs = DofMap::from_mesh(mesh, &["x_min"]).expect("x_min set");
    Assembler::new(mesh, &[steel], kind, dofs).expect("valid assembler")
}
