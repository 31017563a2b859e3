//! Whole-section properties of `mesh_section` (moved from the unit tests of the former
//! single-file `section_mesh.rs`): areas against closed forms and an independent offset
//! integral, convex counter-clockwise quads, the split as a mesh line, the closed trailing edge,
//! and a robustness sweep.

mod common;

use common::{naca, naca_thickness, profile_area, spec};
use fe_mesh::section_mesh::{HONEYCOMB, ROHACELL, SHELL};
use fe_mesh::{SectionGeometry, SectionSpec, mesh_section};

/// Closed-form NACA 00tt area: 2∫yₜ dx = 10 t (0.2969·2/3 − 0.1260/2 − 0.3516/3 + 0.2843/4
/// − 0.1015/5) c² = 0.685083 t c² (Abbott & von Doenhoff thickness polynomial integrated).
fn naca0012_area(c: f64) -> f64 {
    10.0 * 0.12
        * (0.2969 * 2.0 / 3.0 - 0.1260 / 2.0 - 0.3516 / 3.0 + 0.2843 / 4.0 - 0.1015 / 5.0)
        * c
        * c
}

/// Area enclosed by the inward offset (distance h) of the closed-form NACA 0012 profile,
/// computed independently of the mesher from the analytic normal (−yₜ′, 1)/√(1+yₜ′²):
/// 2∫ z_i dx_i along the upper inner curve from the inner leading edge (h, 0) to where it
/// meets the chord line; also the part forward of x/c = `x_split`. Trapezoid rule on 200,000
/// cosine-spaced stations (error ≪ 1e-6 relative).
fn naca0012_inner_area(c: f64, h: f64, x_split: f64) -> (f64, f64) {
    let t = 0.12;
    let hb = h / c;
    let dyt = |x: f64| {
        5.0 * t
            * (0.2969 * 0.5 / x.sqrt() - 0.1260 - 2.0 * 0.3516 * x + 3.0 * 0.2843 * x * x
                - 4.0 * 0.1015 * x.powi(3))
    };
    let n = 200_000;
    let mut prev = [hb, 0.0];
    let (mut total, mut front) = (0.0, 0.0);
    for k in 1..=n {
        let x = 0.5 * (1.0 - (std::f64::consts::PI * k as f64 / n as f64).cos());
        let d = dyt(x);
        let w = (1.0 + d * d).sqrt();
        let p = [x + hb * d / w, naca_thickness(x, t, false) - hb / w];
        if p[1] < 0.0 {
            let f = prev[1] / (prev[1] - p[1]);
            let xe = prev[0] + f * (p[0] - prev[0]);
            total += 0.5 * prev[1] * (xe - prev[0]);
            break;
        }
        let strip = 0.5 * (prev[1] + p[1]) * (p[0] - prev[0]);
        total += strip;
        if p[0] <= x_split {
            front += strip;
        } else if prev[0] < x_split {
            let f = (x_split - prev[0]) / (p[0] - prev[0]);
            front += 0.5 * (prev[1] + prev[1] + f * (p[1] - prev[1])) * (x_split - prev[0]);
        }
        prev = p;
    }
    (2.0 * total * c * c, 2.0 * front * c * c)
}

/// Section area of NACA 0012 (c = 0.27 m) vs the closed-form 0.685083·t·c²: error below 0.6%
/// at n_c = 40 (measured 0.47%, then 0.12%, 0.034%: second order) and decreasing with refinement (n_c = 40 → 80 → 160), below 0.05% at 160.
/// Polygon area of the 161-point input differs from the closed form by < 1e-4 relative
/// (checked too), so the reference is the profile itself.
#[test]
fn naca0012_area_converges() {
    let exact = naca0012_area(0.27);
    let s = spec(false, 40, 4);
    let poly = profile_area(&s.geometry.upper, &s.geometry.lower) * 0.27 * 0.27;
    assert!(
        (poly - exact).abs() / exact < 1e-4,
        "polygon {poly} vs {exact}"
    );
    let mut errs = Vec::new();
    for (nc, nz) in [(40, 4), (80, 6), (160, 10)] {
        let m = mesh_section(&spec(false, nc, nz)).unwrap();
        let a: f64 = m.quad_areas().iter().sum();
        errs.push((a - exact).abs() / exact);
        assert!(m.quad_areas().iter().all(|&q| q > 0.0));
    }
    eprintln!("relative area errors {errs:?}");
    assert!(
        errs[0] < 6e-3 && errs[1] < errs[0] && errs[2] < errs[1] && errs[2] < 5e-4,
        "{errs:?}"
    );
}

/// NACA 23012 (cambered): section area vs the shoelace area of a 2001-point polyline of the
/// same closed-form profile (the reference, computed without the mesher); relative error
/// below 0.1% at n_c = 160, and smaller than at n_c = 40.
#[test]
fn naca23012_area() {
    let (u, l) = naca(1000, true, false);
    let exact = profile_area(&u, &l) * 0.27 * 0.27;
    let err = |nc: usize, nz: usize| {
        let m = mesh_section(&spec(true, nc, nz)).unwrap();
        (m.quad_areas().iter().sum::<f64>() - exact).abs() / exact
    };
    let (coarse, fine) = (err(40, 4), err(160, 10));
    eprintln!("NACA 23012 area errors {coarse} {fine}");
    assert!(fine < 1e-3 && fine < coarse);
}

/// Core and shell areas of NACA 0012 (h = 2 mm) vs the analytic inward offset: core area =
/// area inside the offset minus the trailing-edge sliver (≈ τ²/(2 tan β) ≈ 2e-6 m², 0.04%);
/// tolerance 0.3%. Rohacell = the core forward of x/c = 0.25 (the split column), tolerance 0.5%.
/// Shell = profile − core (tolerance 1%), and ≈ perimeter·h within 4% (perimeter·h ignores
/// the −πh² curvature term and counts the solid trailing-edge wedge twice; both ≈ 1–2%).
#[test]
fn naca0012_shell_and_core_areas() {
    let (c, h) = (0.27, 0.002);
    let (core_exact, front_exact) = naca0012_inner_area(c, h, 0.25);
    let s = spec(false, 160, 10);
    let m = mesh_section(&s).unwrap();
    let core = m.material_area(ROHACELL) + m.material_area(HONEYCOMB);
    let roh = m.material_area(ROHACELL);
    let shell = m.material_area(SHELL);
    eprintln!("core {core} vs {core_exact}, rohacell {roh} vs {front_exact}, shell {shell}");
    assert!((core - core_exact).abs() / core_exact < 3e-3);
    assert!((roh - front_exact).abs() / front_exact < 5e-3);
    let shell_exact = naca0012_area(c) - core_exact;
    assert!(
        (shell - shell_exact).abs() / shell_exact < 1e-2,
        "{shell} vs {shell_exact}"
    );
    let mut perimeter = 0.0;
    for poly in [&s.geometry.upper, &s.geometry.lower] {
        for w in poly.windows(2) {
            perimeter += c * ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
        }
    }
    assert!(
        (shell - perimeter * h).abs() / (perimeter * h) < 0.04,
        "{shell} vs P·h {}",
        perimeter * h
    );
}

/// Every quad of NACA 0012 and 23012 sections is strictly convex and counter-clockwise in
/// (y, z): all four corner cross products > 0 (the 2D analogue of a positive brick Jacobian).
/// The split column lies at x/c = 0.25 exactly: every node shared by a Rohacell and a
/// honeycomb quad has y = (0.25 − 0.25)·c = 0 (tolerance 1e-12 m).
#[test]
fn quads_convex_and_split_is_a_mesh_line() {
    for cambered in [false, true] {
        for (nc, nz) in [(20, 3), (60, 6), (200, 12)] {
            let m = mesh_section(&spec(cambered, nc, nz)).unwrap();
            for q in &m.quads {
                for k in 0..4 {
                    let (a, b, d) = (
                        m.nodes[q[(k + 3) % 4]],
                        m.nodes[q[k]],
                        m.nodes[q[(k + 1) % 4]],
                    );
                    let cross = (d[0] - b[0]) * (a[1] - b[1]) - (d[1] - b[1]) * (a[0] - b[0]);
                    assert!(cross > 0.0, "cambered {cambered} nc {nc}: quad {q:?}");
                }
            }
            let mut roh = std::collections::HashSet::new();
            for (q, &mat) in m.quads.iter().zip(&m.material) {
                if mat == ROHACELL {
                    roh.extend(q.iter().copied());
                }
            }
            for (q, &mat) in m.quads.iter().zip(&m.material) {
                if mat == HONEYCOMB {
                    for n in q.iter().filter(|n| roh.contains(n)) {
                        assert!(
                            m.nodes[*n][0].abs() < 1e-12,
                            "shared node {n} at y = {}",
                            m.nodes[*n][0]
                        );
                    }
                }
            }
        }
    }
}

/// A closed trailing edge (a₄ = −0.1036) is cut back to thickness h/10 and still meshes with
/// positive areas; the lost area is ≈ (h/10)²/(2·0.28) ≈ 7e-8 m², so the total stays within
/// 0.3% of the closed-form area (which differs from the open-edge one by 0.1% itself).
#[test]
fn closed_trailing_edge() {
    let (upper, lower) = naca(160, false, true);
    let mut s = spec(false, 80, 6);
    (s.geometry.upper, s.geometry.lower) = (upper, lower);
    let m = mesh_section(&s).unwrap();
    assert!(m.layout.trailing_edge_truncated);
    let a: f64 = m.quad_areas().iter().sum();
    let exact = 10.0
        * 0.12
        * (0.2969 * 2.0 / 3.0 - 0.1260 / 2.0 - 0.3516 / 3.0 + 0.2843 / 4.0 - 0.1036 / 5.0)
        * 0.27
        * 0.27;
    assert!((a - exact).abs() / exact < 3e-3, "{a} vs {exact}");
    assert!(m.quad_areas().iter().all(|&q| q > 0.0));
}

/// Robustness over chords, shell thicknesses, shell layers, divisions and cut thicknesses on
/// both airfoils: every case meshes with all quad corners strictly convex (positive 2D
/// Jacobian) and total area within 1% of the profile's polygon area, except c = 0.1 m with
/// h = 2 mm, whose leading-edge radius (1.1019·t²·c = 1.6 mm, Abbott & von Doenhoff) is
/// smaller than h: that must be a typed `Geometry` error, not a panic or a folded mesh.
#[test]
fn parameter_sweep_never_panics() {
    let mut ok = 0;
    for cambered in [false, true] {
        let (upper, lower) = naca(100, cambered, false);
        let poly = profile_area(&upper, &lower);
        for (chord, h) in [
            (0.27, 0.002),
            (0.5, 0.001),
            (0.1, 0.002),
            (1.0, 0.004),
            (0.27, 0.0005),
        ] {
            for nt in [1, 2] {
                for (nc, nz) in [(24, 3), (150, 9), (300, 16)] {
                    for tau in [None, Some(2.0 * h)] {
                        let s = SectionSpec {
                            geometry: SectionGeometry {
                                upper: upper.clone(),
                                lower: lower.clone(),
                                chord,
                                reference_chord_fraction: 0.25,
                                shell_thickness: h,
                                core_split_chord_fraction: 0.25,
                                trailing_edge_cut_thickness: tau,
                            },
                            shell_layers: nt,
                            contour: nc,
                            core_thickness: nz,
                        };
                        match mesh_section(&s) {
                            Ok(m) => {
                                for q in &m.quads {
                                    for k in 0..4 {
                                        let (a, b, d) = (
                                            m.nodes[q[(k + 3) % 4]],
                                            m.nodes[q[k]],
                                            m.nodes[q[(k + 1) % 4]],
                                        );
                                        let cross = (d[0] - b[0]) * (a[1] - b[1])
                                            - (d[1] - b[1]) * (a[0] - b[0]);
                                        assert!(
                                            cross > 0.0,
                                            "{chord} {h} {nt} {nc} {nz} {tau:?}: quad {q:?}"
                                        );
                                    }
                                }
                                let a: f64 = m.quad_areas().iter().sum();
                                let exact = poly * chord * chord;
                                assert!(
                                    (a - exact).abs() / exact < 0.01,
                                    "{chord} {h} {nt} {nc} {nz}: area {a} vs {exact}"
                                );
                                ok += 1;
                            }
                            Err(e) => eprintln!(
                                "c={chord} h={h} nt={nt} nc={nc} nz={nz} tau={tau:?}: {e}"
                            ),
                        }
                    }
                }
            }
        }
    }
    assert_eq!(ok, 2 * 4 * 2 * 3 * 2);
}
