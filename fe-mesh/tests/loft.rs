//! The lofted blade mesh (fe_mesh::loft): one section topology at every node plane, stations on
//! node planes, linear interpolation between them, the uniform blade unchanged.

mod common;

use common::naca;
use fe_mesh::topology::face_census;
use fe_mesh::{
    BladeMeshSpec, LoftStation, MeshDivisions, MeshError, SectionGeometry, mesh_blade, mesh_section,
};

fn divs(contour: usize, core: usize, span: usize) -> MeshDivisions {
    MeshDivisions {
        shell_layers: 1,
        contour,
        core_thickness: core,
        span,
        span_grading: 1.0,
    }
}

/// NACA 00tt (thickness ratio `t`) or NACA 23012 polylines, 121 cosine-spaced stations.
fn foil(t: f64, cambered: bool) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let (u, l) = naca(120, cambered, false);
    let k = t / 0.12;
    let scale = |p: &Vec<[f64; 2]>| p.iter().map(|q| [q[0], k * q[1]]).collect::<Vec<_>>();
    (scale(&u), scale(&l))
}

fn station(s: f64, t: f64, chord: f64, h: f64, twist: f64) -> LoftStation {
    let (upper, lower) = foil(t, false);
    LoftStation {
        span_fraction: s,
        section: SectionGeometry {
            upper,
            lower,
            chord,
            reference_chord_fraction: 0.25,
            shell_thickness: h,
            core_split_chord_fraction: 0.25,
            trailing_edge_cut_thickness: None,
        },
        twist_deg: twist,
    }
}

fn tapered(d: MeshDivisions) -> BladeMeshSpec {
    let (u, l) = foil(0.12, false);
    let mut spec = BladeMeshSpec::bo105(u, l, d);
    spec.stations = vec![
        station(0.0, 0.15, 0.30, 0.0025, 4.0),
        station(0.4, 0.12, 0.27, 0.002, 0.0),
        station(1.0, 0.12, 0.18, 0.0015, -6.0),
    ];
    spec
}

fn turn(p: [f64; 2], theta: f64) -> [f64; 2] {
    let (s, c) = theta.sin_cos();
    [p[0] * c - p[1] * s, p[0] * s + p[1] * c]
}

/// The uniform blade, with no stations and as two identical stations at 0 and 1 (twist 0 and
/// −8°, graded 1:2), against today's sweep written out here from its definition: every node
/// plane is the section mesh of `mesh_section` turned by θ = −8°·(X − e₁)/l at the graded
/// planes of `span_stations` (tolerance 1e-12 m), connectivity, materials and sets identical;
/// the two inputs give bitwise the same mesh.
#[test]
fn uniform_blade_is_the_swept_mesh() {
    let (u, l) = foil(0.12, true);
    let mut d = divs(48, 4, 10);
    d.span_grading = 0.5;
    let mut plain = BladeMeshSpec::bo105(u.clone(), l.clone(), d);
    plain.twist_deg = -8.0;
    let a = mesh_blade(&plain).unwrap();
    let mut two = plain.clone();
    let st = |s: f64, tw: f64| LoftStation {
        span_fraction: s,
        section: plain.section.clone(),
        twist_deg: tw,
    };
    two.stations = vec![st(0.0, 0.0), st(1.0, -8.0)];
    let b = mesh_blade(&two).unwrap();
    assert_eq!(a.mesh, b.mesh);
    let section = mesh_section(&plain.section_spec()).unwrap();
    let xs = fe_mesh::blade::span_stations(plain.root_offset, plain.length, 10, 0.5);
    let n2 = section.nodes.len();
    assert_eq!(a.mesh.n_nodes(), n2 * 11);
    for (p, &x) in xs.iter().enumerate() {
        let theta = (-8f64).to_radians() * (x - plain.root_offset) / plain.length;
        for (i, q) in section.nodes.iter().enumerate() {
            let r = turn(*q, theta);
            let n = a.mesh.nodes[p * n2 + i];
            assert!(
                (n[0] - x).abs() < 1e-12
                    && (n[1] - r[0]).abs() < 1e-12
                    && (n[2] - r[1]).abs() < 1e-12,
                "plane {p} node {i}: {n:?} vs ({x}, {r:?})"
            );
        }
    }
    for p in 0..10 {
        for (q, quad) in section.quads.iter().enumerate() {
            let e = a.mesh.elements[p * section.quads.len() + q];
            let expect: Vec<usize> = (0..8)
                .map(|k| {
                    if k < 4 {
                        p * n2 + quad[k]
                    } else {
                        (p + 1) * n2 + quad[k - 4]
                    }
                })
                .collect();
            assert_eq!(e.to_vec(), expect);
            assert_eq!(
                a.mesh.element_material[p * section.quads.len() + q],
                section.material[q]
            );
        }
    }
    assert!(a.element_interval.iter().all(|&k| k == 0));
    assert_eq!(a.station_planes, vec![0, 10]);
}

/// A tapered (chord 0.30 → 0.27 → 0.18 m), thinning (NACA 0015 → 0012, shell 2.5 → 2 → 1.5 mm)
/// and twisted (4° → 0° → −6°) blade of three stations: the stations are node planes
/// (X = e₁ + s·l exactly), each station plane is its own section mesh turned by its twist
/// (1e-12 m), every plane has the root's topology, a plane between stations is the linear
/// interpolation of the two station meshes at its span fraction (1e-12 m), each element's
/// interval is the one its planes lie in, and the mesh is conforming with positive Jacobians.
#[test]
fn tapered_blade_interpolates_between_stations() {
    let spec = tapered(divs(48, 4, 12));
    let b = mesh_blade(&spec).unwrap();
    let n2 = b.section.nodes.len();
    let nq = b.section.quads.len();
    assert_eq!(b.station_planes.len(), 3);
    let sections: Vec<_> = spec
        .stations
        .iter()
        .map(|s| {
            fe_mesh::section_mesh::mesh_section_with(
                &s.section_spec(&spec),
                Some(b.section.layout.column_counts()),
            )
            .unwrap()
        })
        .collect();
    for (k, st) in spec.stations.iter().enumerate() {
        let p = b.station_planes[k];
        assert_eq!(
            b.span_stations[p],
            spec.root_offset + spec.length * st.span_fraction
        );
        assert_eq!(sections[k].quads, b.section.quads);
        for i in 0..n2 {
            let r = turn(sections[k].nodes[i], st.twist_deg.to_radians());
            let n = b.mesh.nodes[p * n2 + i];
            assert!((n[1] - r[0]).abs() < 1e-12 && (n[2] - r[1]).abs() < 1e-12);
        }
    }
    for p in 0..=12 {
        let s = (b.span_stations[p] - spec.root_offset) / spec.length;
        let k = usize::from(p >= b.station_planes[1]);
        let (s0, s1) = (
            spec.stations[k].span_fraction,
            spec.stations[k + 1].span_fraction,
        );
        let t = (s - s0) / (s1 - s0);
        for i in 0..n2 {
            let (pa, pb) = (sections[k].nodes[i], sections[k + 1].nodes[i]);
            let q = [pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])];
            let c = b.section_coordinates(p * n2 + i);
            assert!(
                (c[0] - q[0]).abs() < 1e-12 && (c[1] - q[1]).abs() < 1e-12,
                "plane {p}"
            );
        }
        if p < 12 {
            assert!(
                b.element_interval[p * nq..(p + 1) * nq]
                    .iter()
                    .all(|&e| e == k)
            );
        }
    }
    assert_eq!(face_census(&b.mesh).over_shared, 0);
    assert!(b.quality.min_scaled_jacobian > 0.2, "{:?}", b.quality);
}

/// The root's sharing of the side edges is imposed: a thick root (NACA 0024) has a short
/// trailing-edge wedge and a thin tip (NACA 0009) a long one, so meshed on its own the tip has
/// another topology (asserted), and lofted it has the root's (same quads), conforming and valid.
#[test]
fn station_topology_is_the_roots() {
    let (u, l) = foil(0.12, false);
    let mut spec = BladeMeshSpec::bo105(u, l, divs(60, 6, 6));
    spec.stations = vec![
        station(0.0, 0.24, 0.30, 0.002, 0.0),
        station(1.0, 0.09, 0.27, 0.0015, 0.0),
    ];
    let own_tip = mesh_section(&spec.stations[1].section_spec(&spec)).unwrap();
    let own_root = mesh_section(&spec.stations[0].section_spec(&spec)).unwrap();
    assert_ne!(
        own_tip.layout.column_counts(),
        own_root.layout.column_counts()
    );
    let b = mesh_blade(&spec).unwrap();
    assert_eq!(b.section.quads, own_root.quads);
    assert_eq!(face_census(&b.mesh).over_shared, 0);
    assert!(b.quality.min_scaled_jacobian > 0.0);
    eprintln!(
        "root {:?} tip {:?} lofted min SJ {:.3}",
        own_root.layout.column_counts(),
        own_tip.layout.column_counts(),
        b.quality.min_scaled_jacobian
    );
}

/// Bad stations: typed errors naming `stations[k].field`, the value and what was expected;
/// a station whose shell is too thick for its chord names the station and the mesher's field;
/// fewer span elements than station intervals names `divisions.span`.
#[test]
fn bad_stations_are_named() {
    let msg = |spec: &BladeMeshSpec| mesh_blade(spec).unwrap_err().to_string();
    let mut s = tapered(divs(48, 4, 12));
    s.stations[1].span_fraction = 0.0;
    assert!(msg(&s).contains("stations[1].span_fraction"), "{}", msg(&s));
    let mut s = tapered(divs(48, 4, 12));
    s.stations[2].span_fraction = 0.9;
    assert!(msg(&s).contains("stations[2].span_fraction"), "{}", msg(&s));
    let mut s = tapered(divs(48, 4, 12));
    s.stations[0].twist_deg = f64::NAN;
    assert!(msg(&s).contains("stations[0].twist_deg"), "{}", msg(&s));
    let mut s = tapered(divs(48, 4, 12));
    s.stations[2].section.chord = 0.03; // 1.5 mm shell on a 30 mm chord: over 5 %
    let e = mesh_blade(&s).unwrap_err();
    assert!(matches!(e, MeshError::AtStation { station: 2, .. }), "{e}");
    assert!(e.to_string().contains("shell_thickness"), "{e}");
    let s = tapered(divs(48, 4, 1));
    assert!(msg(&s).contains("divisions.span"), "{}", msg(&s));
}

/// An extreme taper cannot invert a lofted element: between two planes the element is ruled,
/// det J = x_ζ · det J₂D(t) with J₂D(t) the interpolated quad's, positive for similar sections
/// (module docs of fe_mesh::loft). Checked on a 4:1 taper (chord 0.36 → 0.09 m, shell scaled
/// with it) twisted by 60° over a single span element: all Jacobians positive.
#[test]
fn extreme_taper_keeps_positive_jacobians() {
    let (u, l) = foil(0.12, false);
    let mut spec = BladeMeshSpec::bo105(u, l, divs(48, 4, 1));
    spec.stations = vec![
        station(0.0, 0.12, 0.36, 0.0024, 30.0),
        station(1.0, 0.12, 0.09, 0.0006, -30.0),
    ];
    let b = mesh_blade(&spec).unwrap();
    assert!(b.quality.min_scaled_jacobian > 0.0, "{:?}", b.quality);
}
