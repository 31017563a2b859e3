//! # fe-blade — the composite rotor blade as a 3D finite-element model
//!
//! The blade of a beam model (section, length, root offset, pretwist) meshed with C3D8-family
//! bricks (laminated shell, Rohacell and honeycomb cores), built **once** and solved at any
//! rotor speed, with the centrifugal prestress, stress stiffening and spin softening of
//! fe-core and the Sturm-certified shift-invert Lanczos of fe-eigen; each mode is read as a
//! beam mode (flap w, lag v, twist θ along the span, its kind and kinetic-energy
//! participation) and the modes become a [`modal::ModalModel`] for the controller.
//!
//! - [`spec`]: what to build ([`MeshChoice`], [`ElementChoice`], [`FeSpec`]), parsed once.
//! - [`blade`]: the blade described ([`BladeDescription`], [`BeamReference`]).
//! - [`materials`]: laminate → solid engineering constants.
//! - [`material_id`]: the typed id of each material and element set ([`material_id::MaterialId`],
//!   [`material_id::ElementRegion`]).
//! - [`lofted`]: the materials of a lofted blade (per station interval, non-structural mass).
//! - [`point_mass`]: point masses on the nodes of their brick by a rigid-section map.
//! - [`model`]: [`BladeFeModel`]: `build` once, [`BladeFeModel::solve`] many times, and the
//!   pieces (K, M, prestress state, K_Ω, Coriolis G, the pencil).
//! - [`solve`]: what a solve asks for ([`SolveOptions`]: speeds, modes, backend, progress)
//!   and how it holds the model ([`Held`]).
//! - [`beam_reading`]: the one classifier of FE modes ([`beam_reading::classify`]).
//! - [`solution`]: [`FeSolution`] and its reports.
//! - [`sparse`]: the matrices as `nalgebra_sparse::CscMatrix` and `sprs::CsMat`.
//! - [`sweep`]: what a speed sweep carries between speeds and the order it solves them in.
//! - [`twin`]: the span-coarsened twin whose prestress starts a cold one on a large mesh.
//! - [`mesh_adequacy`]: whether a mesh is fine enough for its element and its modes
//!   ([`mesh_adequacy::MeshWarning`]).
//! - [`memory`]: the memory estimate of a solve ([`memory::MemoryEstimate`]) and its limit.
//! - [`convergence`]: the mesh ladder with Richardson extrapolation (paper Fig. 8).
//!
//! ```
//! use fe_blade::{BladeDescription, BladeFeModel, ElementChoice, FeSpec, MeshChoice, SolveOptions};
//!
//! // The Bo 105 blade of the paper: NACA 23012, [±45]s glass-epoxy shell, Rohacell and
//! // honeycomb core, l = 4.61 m, e₁ = 0.30 m, untwisted.
//! let blade = BladeDescription::bo105()?;
//! let spec = FeSpec {
//!     mesh: "40x3x24".parse::<MeshChoice>()?, // contour 40, core 3, span 24: a tiny mesh
//!     element: ElementChoice::C3d8i,
//!     ..FeSpec::default()
//! };
//! let model = BladeFeModel::build(&blade, &spec)?; // mesh, K, M, symbolic analysis: once
//! for sol in BladeFeModel::solve(&model, &SolveOptions::sweep(&[0.0, 44.5], 4))? {
//!     assert!(sol.solver.sturm_passed); // no mode below the fourth was missed
//!     let flap = sol.modal.find(modal::ModeKind::Flap, 1).expect("a flap mode");
//!     println!("Omega = {:>4} rad/s: flap 1 at {:.3} Hz", sol.modal.rotor_speed_rad_s, flap.frequency_hz());
//! }
//! # Ok::<(), fe_blade::BladeFeError>(())
//! ```
#![warn(missing_docs)]

pub mod beam_reading;
pub mod blade;
pub mod convergence;
pub mod error;
pub mod lofted;
pub mod material_id;
pub mod materials;
pub mod memory;
pub mod memory_limit;
pub mod mesh_adequacy;
pub mod model;
pub mod point_mass;
pub mod progress;
pub mod slepc_backend;
pub mod solution;
pub mod solve;
pub mod sparse;
pub mod spec;
pub mod static_load;
pub mod sweep;
pub mod twin;

pub use blade::{BeamReference, BladeDescription};
pub use error::BladeFeError;
pub use memory::MemoryEstimate;
pub use model::BladeFeModel;
pub use progress::Progress;
pub use solution::{
    BackendKind, BackendReport, FactorOrdering, FeSolution, PrestressReport, SolveMethod,
    SolverReport, Timings,
};
pub use solve::{EigenBackend, Held, SolveOptions};
pub use spec::{EigenSolverChoice, ElementChoice, FeSettings, FeSpec, HourglassChoice, MeshChoice};
