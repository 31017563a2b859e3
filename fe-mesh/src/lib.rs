//! # fe-mesh
//!
//! All-hexahedral meshes of the composite rotor blade (the paper's §2.2.4 / Fig. 6 C3D8R model,
//! 252,000 bricks), mesh quality and topology checks, and writers for VTK (ParaView), Abaqus /
//! CalculiX `.inp`, MatrixMarket and PETSc binary.
//!
//! * [`section_mesh`] — the 2D cross-section: shell band (n_t layers between the outer profile
//!   and its inward normal offset), solid trailing-edge wedge, core columns (Rohacell forward of
//!   the split, honeycomb aft; the split is a mesh line) and an O-grid nose cap;
//! * [`blade`] — the sweep along the span (grading, linear twist), sets, material frames;
//! * [`loft`] — the blade given at span stations: one section topology at every node plane,
//!   node positions and twist interpolated between stations, the interval of each element;
//! * [`presets`] — size presets and [`divisions_for_target`];
//! * [`quality`] — scaled Jacobian (8 corners + centre), aspect ratio, [`Mesh::validate`];
//! * [`estimate`] — nodes, elements, DOFs and matrix entries from the divisions alone;
//! * [`topology`] — face census (conformity) and coincident nodes;
//! * [`vtk`], [`inp`], [`mtx`], [`petsc`] — file writers ([`petsc`] also reads); [`inp_point_mass`]
//!   — point masses in the `.inp` deck, tied to their brick by a rigid map.
//!
//! Coordinates follow docs/design.md §3: X along the span from the root x = e₁ to the tip
//! x = e₁ + l, Y along the chord with the leading edge toward +Y, Z up, (Y, Z) origin on the
//! reference axis: Y = (x_ref/c − x/c)·c, Z = (z/c)·c. SI units.
//!
//! ```
//! use fe_mesh::{BladeMeshSpec, MeshDivisions, mesh_blade};
//!
//! // NACA 0012 (closed-form thickness, open trailing edge), 61 cosine-spaced stations per side
//! let n = 60;
//! let mut upper = Vec::new();
//! let mut lower = Vec::new();
//! for k in 0..=n {
//!     let x = 0.5 * (1.0 - (std::f64::consts::PI * k as f64 / n as f64).cos());
//!     let yt = 0.6 * (0.2969 * x.sqrt() - 0.1260 * x - 0.3516 * x * x + 0.2843 * x.powi(3) - 0.1015 * x.powi(4));
//!     upper.push([x, yt]);
//!     lower.push([x, -yt]);
//! }
//! let divisions = MeshDivisions {
//!     shell_layers: 1,
//!     contour: 40,
//!     core_thickness: 4,
//!     span: 20,
//!     span_grading: 1.0,
//! };
//! let blade = mesh_blade(&BladeMeshSpec::bo105(upper, lower, divisions))?;
//! assert_eq!(blade.mesh.n_elements(), blade.section.quads.len() * 20);
//! assert!(blade.quality.min_scaled_jacobian > 0.0);
//! assert!(blade.mesh.node_sets["root"].iter().all(|&i| blade.mesh.nodes[i][0] == 0.30));
//! # Ok::<(), fe_mesh::MeshError>(())
//! ```
#![warn(missing_docs)]

pub mod blade;
pub mod contour;
pub mod error;
pub mod estimate;
pub mod inp;
pub mod inp_point_mass;
pub mod loft;
pub mod mesh;
pub mod mtx;
pub mod orthotropic;
pub mod petsc;
pub mod presets;
pub mod quality;
pub mod region;
pub mod section_geometry;
pub mod section_mesh;
#[cfg(test)]
#[allow(dead_code)] // profile_area is used by tests/ only (through tests/common)
pub(crate) mod test_airfoils;
pub mod topology;
pub mod vtk;

pub use blade::{BladeMesh, BladeMeshSpec, MeshDivisions, mesh_blade};
pub use error::{MeshError, Result};
pub use estimate::MeshCounts;
pub use loft::LoftStation;
pub use mesh::Mesh;
pub use orthotropic::EngineeringConstants;
pub use presets::{MeshPreset, divisions_for_target};
pub use quality::MeshQuality;
pub use region::MaterialRegion;
pub use section_geometry::SectionGeometry;
pub use section_mesh::{SectionMesh, SectionSpec, ShellSide, mesh_section};
