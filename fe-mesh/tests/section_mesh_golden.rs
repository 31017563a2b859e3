//! Golden test of `mesh_section`: the refactor of the mesher into named steps must not change a
//! single bit of its output.
//!
//! Reference: digests of the meshes produced by the single-function mesher of commit 6cd6a49
//! (before the split into `section_mesh/` steps), recorded by running this test against that
//! code. The digest is 64-bit FNV-1a over every output field in order: node coordinates as IEEE
//! bit patterns (`f64::to_bits`), quad connectivity, materials, shell normals (bit patterns, a
//! tag for `None`), the outer boundary and every `SectionLayout` field. Tolerance: none — any
//! change of any bit changes the digest (up to a 2⁻⁶⁴ collision chance); node and quad counts are
//! compared first so that a mismatch is easier to read.

mod common;

use common::{naca, spec};
use fe_mesh::{SectionMesh, SectionSpec, mesh_section};

/// 64-bit FNV-1a (Fowler–Noll–Vo), fed 8 bytes per value.
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
    fn u64(&mut self, v: u64) {
        for b in v.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
}

fn digest(m: &SectionMesh) -> u64 {
    let mut h = Fnv::new();
    h.u64(m.nodes.len() as u64);
    for p in &m.nodes {
        h.f64(p[0]);
        h.f64(p[1]);
    }
    h.u64(m.quads.len() as u64);
    for q in &m.quads {
        q.iter().for_each(|&i| h.u64(i as u64));
    }
    m.material.iter().for_each(|&i| h.u64(i as u64));
    for n in &m.shell_normal {
        match n {
            Some(n) => {
                h.u64(1);
                h.f64(n[0]);
                h.f64(n[1]);
            }
            None => h.u64(0),
        }
    }
    h.u64(m.outer_boundary.len() as u64);
    m.outer_boundary.iter().for_each(|&i| h.u64(i as u64));
    let l = &m.layout;
    h.f64(l.nose_column_chord_fraction);
    h.f64(l.cut_chord_fraction);
    h.f64(l.cut_thickness);
    h.u64(u64::from(l.trailing_edge_truncated));
    for v in [
        l.nose_arc,
        l.nose_ring_layers,
        l.front_core_intervals,
        l.aft_core_intervals,
        l.wedge_intervals,
        l.contour_edges,
        l.quads,
        l.nodes,
    ] {
        h.u64(v as u64);
    }
    h.0
}

/// The cases: name, spec, and the recorded (nodes, quads, digest).
fn cases() -> Vec<(&'static str, SectionSpec, (usize, usize, u64))> {
    let closed = {
        let (upper, lower) = naca(160, false, true);
        let mut s = spec(false, 80, 6);
        (s.geometry.upper, s.geometry.lower) = (upper, lower);
        s
    };
    vec![
        (
            "NACA 23012 coarse (n_c 40, n_z 4)",
            spec(true, 40, 4),
            (142, 118, 0x9e2c_dd65_6730_bd2f),
        ),
        (
            "NACA 23012 fine (n_c 160, n_z 10)",
            spec(true, 160, 10),
            (1029, 942, 0xf0ba_bab8_6770_0e86),
        ),
        (
            "NACA 23012 medium, 2 shell layers, cut 4 mm, split 40%",
            {
                let mut s = spec(true, 90, 7);
                s.shell_layers = 2;
                s.geometry.trailing_edge_cut_thickness = Some(0.004);
                s.geometry.core_split_chord_fraction = 0.40;
                s
            },
            (540, 488, 0x04c7_5c5a_24dd_7ce5),
        ),
        (
            "NACA 23012 fine, cut 1 mm, split 15%, reference axis 30%",
            {
                let mut s = spec(true, 200, 12);
                s.geometry.trailing_edge_cut_thickness = Some(0.001);
                s.geometry.core_split_chord_fraction = 0.15;
                s.geometry.reference_chord_fraction = 0.30;
                s
            },
            (1476, 1368, 0x84b6_e101_2027_b451),
        ),
        (
            "NACA 0012 closed trailing edge (truncated)",
            closed,
            (357, 312, 0xb9b7_95e8_2f14_1bb7),
        ),
    ]
}

#[test]
fn section_meshes_are_bit_identical_to_the_recorded_ones() {
    let mut failures = Vec::new();
    for (name, s, (nodes, quads, expected)) in cases() {
        let m = mesh_section(&s).unwrap_or_else(|e| panic!("{name}: {e}"));
        let got = (m.nodes.len(), m.quads.len(), digest(&m));
        eprintln!("{name}: ({}, {}, {:#018x})", got.0, got.1, got.2);
        if got != (nodes, quads, expected) {
            failures.push(format!(
                "{name}: got ({}, {}, {:#018x}), recorded ({nodes}, {quads}, {expected:#018x})",
                got.0, got.1, got.2
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The digest is sensitive: one ulp on one node coordinate, or one swapped corner, changes it.
#[test]
fn digest_detects_one_ulp_and_one_swapped_corner() {
    let m = mesh_section(&spec(true, 40, 4)).unwrap();
    let base = digest(&m);
    let mut ulp = m.clone();
    ulp.nodes[17][1] = f64::from_bits(ulp.nodes[17][1].to_bits() + 1);
    assert_ne!(digest(&ulp), base);
    let mut swapped = m.clone();
    swapped.quads[5].swap(1, 3);
    assert_ne!(digest(&swapped), base);
}
