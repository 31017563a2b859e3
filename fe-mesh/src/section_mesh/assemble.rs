//! The growing mesh the block steps write into ([`SectionBuilder`]), and the last steps: the
//! outer boundary loop ([`outer_boundary`]) and the [`SectionLayout`] ([`section_layout`]).

use super::spec::{CheckedSpec, Divisions, SectionLayout, SectionMesh};
use super::stations::CoreStations;
use super::{columns::CoreColumns, profile::Profile, shell::ShellBand, wedge::Wedge};

/// One quad of a block before orientation: corners, material, outward shell normal.
pub type BlockQuad = ([usize; 4], usize, Option<[f64; 2]>);

/// Nodes and quads of the section so far. Nodes shared between blocks are created once (a block
/// step reuses the node indices of the blocks built before it), so the mesh is conforming by
/// construction.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SectionBuilder {
    /// Node coordinates (y, z), m.
    pub nodes: Vec<[f64; 2]>,
    /// Quads, counter-clockwise.
    pub quads: Vec<[usize; 4]>,
    /// Material of each quad.
    pub material: Vec<usize>,
    /// Outward shell normal of each shell quad, `None` for core quads.
    pub shell_normal: Vec<Option<[f64; 2]>>,
}

impl SectionBuilder {
    /// Appends a node and returns its index.
    pub fn push(&mut self, p: [f64; 2]) -> usize {
        self.nodes.push(p);
        self.nodes.len() - 1
    }

    /// Appends a block of quads, all reversed (corners 0, 3, 2, 1) if the block's summed signed
    /// (shoelace) area is negative, so that every block comes out counter-clockwise.
    pub fn add_block(&mut self, block: Vec<BlockQuad>) {
        let mut a = 0.0;
        for (q, _, _) in &block {
            for k in 0..4 {
                let (p, r) = (self.nodes[q[k]], self.nodes[q[(k + 1) % 4]]);
                a += p[0] * r[1] - r[0] * p[1];
            }
        }
        for (q, m, n) in block {
            self.quads.push(if a >= 0.0 {
                q
            } else {
                [q[0], q[3], q[2], q[1]]
            });
            self.material.push(m);
            self.shell_normal.push(n);
        }
    }

    /// The finished [`SectionMesh`] with the given outer boundary and layout.
    pub fn into_mesh(self, outer_boundary: Vec<usize>, layout: SectionLayout) -> SectionMesh {
        SectionMesh {
            nodes: self.nodes,
            quads: self.quads,
            material: self.material,
            shell_normal: self.shell_normal,
            outer_boundary,
            layout,
        }
    }
}

/// The outer boundary loop, counter-clockwise from the lower trailing edge: the lower wedge
/// surface backward, the shell band's outer nodes, the upper wedge surface, then the
/// trailing-edge base downward.
pub fn outer_boundary(shell: &ShellBand, wedge: &Wedge) -> Vec<usize> {
    let n_st = shell.grid.len();
    let nb = wedge.layers;
    let mut outer_boundary: Vec<usize> = wedge.bottom.iter().rev().copied().collect();
    outer_boundary.extend(shell.grid.iter().skip(1).take(n_st - 2).map(|col| col[0]));
    outer_boundary.extend(wedge.top.iter().copied());
    outer_boundary.extend(wedge.base.iter().rev().skip(1).take(nb - 1).copied());
    outer_boundary
}

/// The [`SectionLayout`]: the stations (as chord fractions) and counts used, and the sizes of
/// the finished mesh in `built`.
pub fn section_layout(
    spec: &CheckedSpec<'_>,
    prof: &Profile,
    st: &CoreStations,
    div: &Divisions,
    cols: &CoreColumns,
    built: &SectionBuilder,
) -> SectionLayout {
    let (c, rf) = (
        spec.spec().geometry.chord,
        spec.spec().geometry.reference_chord_fraction,
    );
    SectionLayout {
        nose_column_chord_fraction: rf - st.nose_column / c,
        cut_chord_fraction: rf - st.cut / c,
        cut_thickness: spec.cut_thickness(),
        trailing_edge_truncated: prof.truncated,
        nose_arc: div.nose_arc,
        nose_ring_layers: div.nose_ring_layers,
        front_core_intervals: cols.front,
        aft_core_intervals: cols.aft,
        wedge_intervals: cols.wedge,
        contour_edges: div.nose_arc + 2 * div.side,
        quads: built.quads.len(),
        nodes: built.nodes.len(),
    }
}
