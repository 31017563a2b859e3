//! Shared helpers of fe-mesh's integration tests: the closed-form NACA airfoils of the unit tests
//! (the same file, `src/test_airfoils.rs`, included here so both use one generator) and the
//! Bo 105-like section spec.

#![allow(dead_code)]

#[path = "../../src/test_airfoils.rs"]
mod test_airfoils;

#[allow(unused_imports)]
pub use test_airfoils::{naca, naca_thickness, profile_area};

use fe_mesh::{SectionGeometry, SectionSpec};

/// The Bo 105-like section of the fe-mesh tests: NACA 0012 (`cambered` false) or NACA 23012
/// (true) with 161 cosine-spaced stations per side, open trailing edge, chord 0.27 m, reference
/// axis and Rohacell/honeycomb split at 25% chord, 2 mm shell of one layer (the `bo105` crate's
/// values), default cut h/2.
pub fn spec(cambered: bool, contour: usize, core: usize) -> SectionSpec {
    let (upper, lower) = naca(160, cambered, false);
    SectionSpec {
        geometry: SectionGeometry {
            upper,
            lower,
            chord: bo105::CHORD_M,
            reference_chord_fraction: bo105::REFERENCE_CHORD_FRACTION,
            shell_thickness: bo105::SHELL_THICKNESS_M,
            core_split_chord_fraction: bo105::CORE_SPLIT_CHORD_FRACTION,
            trailing_edge_cut_thickness: None,
        },
        shell_layers: 1,
        contour,
        core_thickness: core,
    }
}

/// Smallest of the four corner cross products of a quad, (p_{k+1} − p_k) × (p_{k−1} − p_k)
/// turned so that a strictly convex counter-clockwise quad has all four > 0.
pub fn min_corner_cross(nodes: &[[f64; 2]], q: &[usize; 4]) -> f64 {
    (0..4)
        .map(|k| {
            let (a, b, d) = (nodes[q[(k + 3) % 4]], nodes[q[k]], nodes[q[(k + 1) % 4]]);
            (d[0] - b[0]) * (a[1] - b[1]) - (d[1] - b[1]) * (a[0] - b[0])
        })
        .fold(f64::INFINITY, f64::min)
}

/// Shoelace area of a closed polygon (counter-clockwise positive).
pub fn polygon_area(pts: &[[f64; 2]]) -> f64 {
    let mut a = 0.0;
    for k in 0..pts.len() {
        let (p, q) = (pts[k], pts[(k + 1) % pts.len()]);
        a += p[0] * q[1] - q[0] * p[1];
    }
    0.5 * a
}
