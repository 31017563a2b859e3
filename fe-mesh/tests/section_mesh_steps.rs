//! Each step of `mesh_section` run and checked on its own (the steps are listed in the
//! `fe_mesh::section_mesh` module documentation), on the Bo 105-like sections of the fe-mesh
//! tests (NACA 0012 and 23012, c = 0.27 m, h = 2 mm). References and tolerances are stated per
//! test; the block steps are checked by tiling: a block's quads, all strictly convex and
//! counter-clockwise, must sum to the shoelace area of the block's own boundary polygon (built
//! from the node rows the step hands to the next), to 1e-12 relative (rounding only).

mod common;

use common::{min_corner_cross, polygon_area, spec};
use fe_mesh::SectionSpec;
use fe_mesh::section_mesh::{
    NoseFan, SectionBuilder, aft_core, assemble, columns, nose, profile, shell, spec as sspec,
    stations, wedge,
};

fn cases() -> Vec<SectionSpec> {
    vec![spec(false, 60, 6), spec(true, 40, 4), {
        let mut s = spec(true, 160, 10);
        s.shell_layers = 2;
        s.geometry.trailing_edge_cut_thickness = Some(0.004);
        s.geometry.core_split_chord_fraction = 0.4;
        s
    }]
}

fn quads_area(nodes: &[[f64; 2]], quads: &[[usize; 4]]) -> f64 {
    quads
        .iter()
        .map(|q| polygon_area(&q.map(|i| nodes[i])))
        .sum()
}

fn assert_convex(nodes: &[[f64; 2]], quads: &[[usize; 4]], what: &str) {
    for q in quads {
        assert!(
            min_corner_cross(nodes, q) > 0.0,
            "{what}: quad {q:?} not convex CCW"
        );
    }
}

/// Step 0: τ resolves to h/2 when not given, else to the given value (the `SectionSpec` doc).
#[test]
fn validate_resolves_cut_thickness() {
    let s = spec(false, 60, 6);
    assert_eq!(sspec::validate_spec(&s).unwrap().cut_thickness(), 0.001);
    let mut s = s;
    s.geometry.trailing_edge_cut_thickness = Some(0.003);
    assert_eq!(sspec::validate_spec(&s).unwrap().cut_thickness(), 0.003);
}

/// Steps 1–4: (a) the spline passes through the input points mapped to the section frame
/// y = (0.25 − x/c)·c, z = (z/c)·c (to 1e-15 m); (b) the inner offset lies at the shell
/// thickness from the outer profile: forward of the cut, the distance of inner(s) to a
/// 40,000-segment polyline of the outer contour is h to 1e-4·h (the inscribed polyline's
/// sagitta, L²κ/8 ≈ 2e-8 m, is the only error); (c) NACA 0012 (symmetric) has its inner leading
/// edge on the chord line, z = 0 to 1e-4·h.
#[test]
fn offset_profile_lies_at_shell_thickness() {
    for s in cases() {
        let cs = sspec::validate_spec(&s).unwrap();
        let prof = profile::offset_profile(&cs).unwrap();
        let c = &prof.contour;
        let (u0, p0) = (
            s.geometry.upper[5],
            c.point(c.knot(s.geometry.lower.len() - 1 + 5)),
        );
        assert!(
            (p0[0] - (0.25 - u0[0]) * 0.27).abs() < 1e-15 && (p0[1] - u0[1] * 0.27).abs() < 1e-15
        );
        let st = stations::core_stations(&prof, &cs).unwrap();
        let n = 40_000;
        let poly: Vec<[f64; 2]> = (0..=n)
            .map(|k| c.point(c.length() * k as f64 / n as f64))
            .collect();
        let dist_to_poly = |p: [f64; 2]| {
            poly.windows(2)
                .map(|w| {
                    let (a, b) = (w[0], w[1]);
                    let d = [b[0] - a[0], b[1] - a[1]];
                    let t = (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1])
                        / (d[0] * d[0] + d[1] * d[1]))
                        .clamp(0.0, 1.0);
                    ((p[0] - a[0] - t * d[0]).powi(2) + (p[1] - a[1] - t * d[1]).powi(2)).sqrt()
                })
                .fold(f64::INFINITY, f64::min)
        };
        let mut checked = 0;
        for k in 0..=200 {
            let sp = prof.s_te_l + (prof.s_te_u - prof.s_te_l) * k as f64 / 200.0;
            let p = prof.inner(sp);
            if p[0] <= st.cut {
                continue;
            }
            let d = dist_to_poly(p);
            assert!((d - prof.h).abs() < 1e-4 * prof.h, "s = {sp}: distance {d}");
            checked += 1;
        }
        assert!(checked > 150, "{checked}");
        if s.geometry
            .upper
            .iter()
            .zip(&s.geometry.lower)
            .all(|(u, l)| u[1] == -l[1])
        {
            assert!(prof.inner(prof.s_ile)[1].abs() < 1e-4 * prof.h);
        }
    }
}

/// Step 5: the cut is where the core height is τ (to 1e-9 m, the root finder's tolerance on a
/// slope of order 0.1), the nose column lies half a core height aft of the inner leading edge
/// (1e-9 m), the split at (0.25 − split)·c exactly, and cut < split < nose column. NACA 0012:
/// the thickest core is 2·(0.06 c − h) = 0.0284 m (closed-form maximum half-thickness 0.0600 c
/// at x/c = 0.30, Abbott & von Doenhoff; the offset normal is vertical there) to 0.2%.
#[test]
fn core_stations_satisfy_their_definitions() {
    for s in cases() {
        let cs = sspec::validate_spec(&s).unwrap();
        let prof = profile::offset_profile(&cs).unwrap();
        let st = stations::core_stations(&prof, &cs).unwrap();
        let tau = cs.cut_thickness();
        assert!((prof.core_height(st.cut).unwrap() - tau).abs() < 1e-9);
        let depth = st.inner_leading_edge - st.nose_column;
        assert!((depth - 0.5 * prof.core_height(st.nose_column).unwrap()).abs() < 1e-9);
        assert_eq!(
            st.split,
            (s.geometry.reference_chord_fraction - s.geometry.core_split_chord_fraction)
                * s.geometry.chord
        );
        assert!(st.cut < st.split && st.split < st.nose_column);
        assert!(st.thickest_height > 4.0 * tau);
    }
    let s = spec(false, 60, 6);
    let cs = sspec::validate_spec(&s).unwrap();
    let prof = profile::offset_profile(&cs).unwrap();
    let st = stations::core_stations(&prof, &cs).unwrap();
    let exact = 2.0 * (0.06 * 0.27 - 0.002);
    assert!(
        (st.thickest_height - exact).abs() / exact < 2e-3,
        "{} vs {exact}",
        st.thickest_height
    );
}

/// Step 6: the counts by the documented formulas, worked by hand for n_z = 3, 4, 10:
/// (n_r, n_zc, n_d, n_arc) = (1, 1, 1, 3), (1, 2, 1, 4), (2, 6, 3, 12); the smallest contour
/// accepted is n_arc + 6, and side = ⌈(n_c − n_arc)/2⌉.
#[test]
fn divisions_by_hand() {
    for (nz, (nr, nzc, nd, n_arc)) in [(3, (1, 1, 1, 3)), (4, (1, 2, 1, 4)), (10, (2, 6, 3, 12))] {
        let s = spec(false, n_arc + 6, nz);
        let d = sspec::divisions(&sspec::validate_spec(&s).unwrap()).unwrap();
        assert_eq!(
            (
                d.nose_ring_layers,
                d.nose_block_height,
                d.nose_block_depth,
                d.nose_arc
            ),
            (nr, nzc, nd, n_arc)
        );
        assert_eq!(d.side, 3);
        let s = spec(false, n_arc + 5, nz);
        assert!(sspec::divisions(&sspec::validate_spec(&s).unwrap()).is_err());
        let s = spec(false, n_arc + 9, nz);
        assert_eq!(
            sspec::divisions(&sspec::validate_spec(&s).unwrap())
                .unwrap()
                .side,
            5
        );
    }
}

/// Step 7: the side's edges are shared out (front + aft + wedge = side, each ≥ 1), the columns
/// run aft strictly, column 0 is the nose column, column n_f the split and the last the cut
/// (exactly), and each column's ends lie on the inner curves at its abscissa (1e-12 m).
#[test]
fn core_columns_partition_the_side() {
    for s in cases() {
        let cs = sspec::validate_spec(&s).unwrap();
        let prof = profile::offset_profile(&cs).unwrap();
        let st = stations::core_stations(&prof, &cs).unwrap();
        let div = sspec::divisions(&cs).unwrap();
        let cols = columns::core_columns(&prof, &st, &div, &cs).unwrap();
        assert_eq!(cols.front + cols.aft + cols.wedge, div.side);
        assert!(cols.front >= 1 && cols.aft >= 1 && cols.wedge >= 1);
        let m = cols.intervals();
        assert_eq!(
            (cols.y[0], cols.y[cols.front], cols.y[m]),
            (st.nose_column, st.split, st.cut)
        );
        assert!(cols.y.windows(2).all(|w| w[1] < w[0]));
        for k in 0..=m {
            assert!((prof.inner(cols.s_lower[k])[0] - cols.y[k]).abs() < 1e-12);
            assert!((prof.inner(cols.s_upper[k])[0] - cols.y[k]).abs() < 1e-12);
        }
    }
}

/// Step 8: nose station i lies on the ray from M at θ_i = −π/2 + π i/n_arc (angle to 1e-9 rad)
/// and the stations run monotonically from the first column's lower end to its upper end.
#[test]
fn nose_stations_lie_on_their_rays() {
    for s in cases() {
        let cs = sspec::validate_spec(&s).unwrap();
        let prof = profile::offset_profile(&cs).unwrap();
        let st = stations::core_stations(&prof, &cs).unwrap();
        let div = sspec::divisions(&cs).unwrap();
        let cols = columns::core_columns(&prof, &st, &div, &cs).unwrap();
        let fan = NoseFan::new(&prof, &cols, div.nose_arc).unwrap();
        assert_eq!(fan.stations.len(), div.nose_arc + 1);
        assert!(fan.stations.windows(2).all(|w| w[1] > w[0]));
        for (i, &sn) in fan.stations.iter().enumerate() {
            let p = prof.inner(sn);
            let th = (p[1] - fan.mid[1]).atan2(p[0] - fan.mid[0]);
            assert!(
                (th - fan.theta(i)).abs() < 1e-9,
                "station {i}: {th} vs {}",
                fan.theta(i)
            );
        }
    }
}

/// Steps 9–13 one after another, each block checked on its own: shell nodes at depth k·h/n_t
/// along the normal (1e-12 m); every block's quads convex, counter-clockwise and tiling the
/// block's boundary polygon (area to 1e-12 relative); finally the whole section tiles its outer
/// boundary polygon and every edge is shared by two quads except the outer boundary's.
#[test]
fn blocks_tile_their_regions() {
    for s in cases() {
        let cs = sspec::validate_spec(&s).unwrap();
        let prof = profile::offset_profile(&cs).unwrap();
        let st = stations::core_stations(&prof, &cs).unwrap();
        let div = sspec::divisions(&cs).unwrap();
        let cols = columns::core_columns(&prof, &st, &div, &cs).unwrap();
        let fan = NoseFan::new(&prof, &cols, div.nose_arc).unwrap();
        let (nt, nz, n_arc, m) = (
            div.shell_layers,
            div.core_thickness,
            div.nose_arc,
            cols.intervals(),
        );
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();

        let mut b = SectionBuilder::default();
        let band = shell::shell_band(&mut b, &prof, &cols, &fan, nt);
        for (i, &sp) in band.stations.iter().enumerate() {
            let (o, n) = (prof.contour.point(sp), prof.contour.outward_normal(sp));
            for k in 0..=nt {
                let p = b.nodes[band.grid[i][k]];
                let d = prof.h * k as f64 / nt as f64;
                assert!(
                    (p[0] - (o[0] - d * n[0])).abs() < 1e-12
                        && (p[1] - (o[1] - d * n[1])).abs() < 1e-12
                );
            }
        }
        let mut ring: Vec<[f64; 2]> = band.grid.iter().map(|c| b.nodes[c[0]]).collect();
        ring.extend(band.grid.iter().rev().map(|c| b.nodes[c[nt]]));
        ring.extend((1..nt).rev().map(|k| b.nodes[band.grid[0][k]]));
        assert_convex(&b.nodes, &b.quads, "shell band");
        assert!(rel(quads_area(&b.nodes, &b.quads), polygon_area(&ring)) < 1e-12);

        let q0 = b.quads.len();
        let core = aft_core::core_block(&mut b, &band, &cols, &div);
        let mut poly: Vec<[f64; 2]> = (0..=m).map(|k| b.nodes[core[k][0]]).collect();
        poly.extend((1..=nz).map(|j| b.nodes[core[m][j]]));
        poly.extend((0..m).rev().map(|k| b.nodes[core[k][nz]]));
        poly.extend((1..nz).rev().map(|j| b.nodes[core[0][j]]));
        poly.reverse(); // traced clockwise (column 0 is the forward one): make it counter-clockwise
        assert_convex(&b.nodes, &b.quads[q0..], "core");
        assert!(rel(quads_area(&b.nodes, &b.quads[q0..]), polygon_area(&poly)) < 1e-12);

        let q0 = b.quads.len();
        nose::nose_cap(&mut b, &prof, &fan, &band, &core, &div).unwrap();
        let mut poly: Vec<[f64; 2]> = (0..=n_arc).map(|i| b.nodes[band.grid[m + i][nt]]).collect();
        poly.extend((1..nz).rev().map(|j| b.nodes[core[0][j]]));
        assert_convex(&b.nodes, &b.quads[q0..], "nose cap");
        assert!(rel(quads_area(&b.nodes, &b.quads[q0..]), polygon_area(&poly)) < 1e-12);

        let q0 = b.quads.len();
        let w = wedge::trailing_edge_wedge(&mut b, &prof, &band, &core, &cols, &div);
        let n_st = band.grid.len();
        let mut poly: Vec<[f64; 2]> = w.bottom.iter().map(|&i| b.nodes[i]).collect();
        poly.extend(w.base[1..].iter().map(|&i| b.nodes[i]));
        poly.extend(w.top.iter().rev().skip(1).map(|&i| b.nodes[i]));
        poly.extend((1..=nt).map(|k| b.nodes[band.grid[n_st - 1][k]]));
        poly.extend((0..nz).rev().map(|j| b.nodes[core[m][j]]));
        poly.extend((1..nt).rev().map(|k| b.nodes[band.grid[0][k]]));
        assert_eq!(poly.len(), 2 * (w.bottom.len() - 1) + 2 * w.layers);
        poly.reverse(); // traced clockwise (the base is at the smaller y): make it counter-clockwise
        assert_convex(&b.nodes, &b.quads[q0..], "wedge");
        assert!(rel(quads_area(&b.nodes, &b.quads[q0..]), polygon_area(&poly)) < 1e-12);

        let boundary = assemble::outer_boundary(&band, &w);
        let outer: Vec<[f64; 2]> = boundary.iter().map(|&i| b.nodes[i]).collect();
        assert!(rel(quads_area(&b.nodes, &b.quads), polygon_area(&outer)) < 1e-12);
        let mut edges = std::collections::HashMap::new();
        for q in &b.quads {
            for k in 0..4 {
                *edges.entry((q[k], q[(k + 1) % 4])).or_insert(0) += 1;
            }
        }
        let mut free: Vec<(usize, usize)> = edges
            .keys()
            .filter(|&&(i, j)| !edges.contains_key(&(j, i)))
            .copied()
            .collect();
        assert!(
            edges.values().all(|&n| n == 1),
            "an edge used twice in one direction"
        );
        let mut loop_edges: Vec<(usize, usize)> = (0..boundary.len())
            .map(|k| (boundary[k], boundary[(k + 1) % boundary.len()]))
            .collect();
        free.sort_unstable();
        loop_edges.sort_unstable();
        assert_eq!(
            free, loop_edges,
            "free edges are exactly the outer boundary"
        );
    }
}
