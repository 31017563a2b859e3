//! The geometry of a blade section as the blade mesher takes it: the outer profile, the chord,
//! the reference axis, the shell thickness, the Rohacell/honeycomb split and the trailing-edge
//! cut. One type for the section of a uniform blade ([`crate::BladeMeshSpec::section`]) and
//! the section at each station of a lofted one ([`crate::LoftStation::section`]); with the
//! blade's section divisions it is the section mesher's input ([`SectionGeometry::with_divisions`]).

use serde::{Deserialize, Serialize};

use crate::blade::MeshDivisions;
use crate::section_mesh::SectionSpec;

/// The section geometry of a blade or of one of its stations (module docs). Lengths in m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SectionGeometry {
    /// Upper outer profile, leading edge → trailing edge, chord-normalized (x/c, z/c).
    pub upper: Vec<[f64; 2]>,
    /// Lower outer profile, leading edge → trailing edge, chord-normalized (x/c, z/c).
    pub lower: Vec<[f64; 2]>,
    /// Chord c, m (Bo 105: 0.27).
    pub chord: f64,
    /// Chord fraction of the reference axis from the leading edge (0.25).
    pub reference_chord_fraction: f64,
    /// Shell thickness h, m (0.002).
    pub shell_thickness: f64,
    /// Chord fraction of the Rohacell/honeycomb split (0.25).
    pub core_split_chord_fraction: f64,
    /// Core thickness at which the core is cut for the solid trailing-edge wedge, m
    /// (`None`: h/2; see [`crate::section_mesh`]).
    #[serde(default)]
    pub trailing_edge_cut_thickness: Option<f64>,
}

impl SectionGeometry {
    /// The section mesher's input: this geometry with the blade's section divisions (shell
    /// layers, contour edges, core divisions; the span divisions are the blade's alone).
    pub fn with_divisions(&self, d: &MeshDivisions) -> SectionSpec {
        SectionSpec {
            geometry: self.clone(),
            shell_layers: d.shell_layers,
            contour: d.contour,
            core_thickness: d.core_thickness,
        }
    }
}
