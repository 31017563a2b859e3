//! Bad input to `mesh_section`, one table: every case must give a typed error whose message names
//! the field, the value found and what was expected (`MeshError::InvalidInput`), or, for a
//! geometry the mesher cannot handle, a `MeshError::Geometry` naming the condition and the
//! values involved — never a panic. Reference: the admissible ranges documented on
//! `SectionSpec` and `validate_spec`.

mod common;

use common::spec;
use fe_mesh::{MeshError, SectionSpec, mesh_section};

type Edit = fn(&mut SectionSpec);

/// (what is wrong, the edit of the valid NACA 0012 spec (n_c 60, n_z 6), field, value, expected).
const INVALID: &[(&str, Edit, &str, &str, &str)] = &[
    (
        "negative chord",
        |s| s.geometry.chord = -1.0,
        "chord",
        "-1",
        "a finite value > 0",
    ),
    (
        "NaN chord",
        |s| s.geometry.chord = f64::NAN,
        "chord",
        "NaN",
        "a finite value > 0",
    ),
    (
        "negative shell",
        |s| s.geometry.shell_thickness = -1.0,
        "shell_thickness",
        "-1",
        "a finite value > 0",
    ),
    (
        "shell ≥ 5% chord",
        |s| s.geometry.shell_thickness = 0.02,
        "shell_thickness",
        "0.02",
        "less than 5% of the chord",
    ),
    (
        "infinite reference axis",
        |s| s.geometry.reference_chord_fraction = f64::INFINITY,
        "reference_chord_fraction",
        "inf",
        "a finite number",
    ),
    (
        "split outside (0, 1)",
        |s| s.geometry.core_split_chord_fraction = 1.5,
        "core_split_chord_fraction",
        "1.5",
        "a chord fraction in (0, 1)",
    ),
    (
        "split aft of the trailing-edge cut",
        |s| s.geometry.core_split_chord_fraction = 0.99,
        "core_split_chord_fraction",
        "0.99",
        "a chord fraction between the nose cap column",
    ),
    (
        "split inside the nose cap",
        |s| s.geometry.core_split_chord_fraction = 0.001,
        "core_split_chord_fraction",
        "0.001",
        "a chord fraction between the nose cap column",
    ),
    (
        "no shell layer",
        |s| s.shell_layers = 0,
        "shell_layers",
        "0",
        "at least 1",
    ),
    (
        "two core divisions",
        |s| s.core_thickness = 2,
        "core_thickness",
        "2",
        "at least 3 divisions",
    ),
    (
        "negative cut thickness",
        |s| s.geometry.trailing_edge_cut_thickness = Some(-0.001),
        "trailing_edge_cut_thickness",
        "-0.001",
        "a finite value > 0",
    ),
    (
        "too few contour edges",
        |s| s.contour = 8,
        "contour",
        "8",
        "at least n_arc + 6 = 14 edges",
    ),
    (
        "two-point upper polyline",
        |s| s.geometry.upper.truncate(2),
        "upper",
        "2 points",
        "at least 3 points",
    ),
    (
        "NaN in the lower polyline",
        |s| s.geometry.lower[5][1] = f64::NAN,
        "lower",
        "NaN]",
        "finite (x/c, z/c)",
    ),
    (
        "polylines start apart",
        |s| s.geometry.upper[0][1] = 0.01,
        "upper[0] / lower[0]",
        "[0.0, 0.01] / [0.0, 0.0]",
        "both polylines to start at the same leading-edge point",
    ),
    (
        "upper and lower swapped",
        |s| std::mem::swap(&mut s.geometry.upper, &mut s.geometry.lower),
        "upper / lower",
        "signed profile area -",
        "the upper polyline above the lower one",
    ),
];

/// (what is wrong, edit, condition named, text the detail must contain).
const UNSUPPORTED: &[(&str, Edit, &str, &str)] = &[
    (
        "shell thicker than the leading-edge radius (1.1019 t² c = 4.3 mm)",
        |s| s.geometry.shell_thickness = 0.012,
        "shell thickness vs. profile curvature",
        "shell thickness h = 0.012 m",
    ),
    (
        "cut thicker than a quarter of the core",
        |s| s.geometry.trailing_edge_cut_thickness = Some(0.01),
        "core thickness",
        "4 τ = 4.0000e-2 m",
    ),
];

#[test]
fn every_bad_field_names_field_value_and_expectation() {
    for (what, edit, field, value, expected) in INVALID {
        let mut s = spec(false, 60, 6);
        edit(&mut s);
        match mesh_section(&s) {
            Err(e @ MeshError::InvalidInput { .. }) => {
                let MeshError::InvalidInput {
                    field: f,
                    value: v,
                    expected: x,
                } = &e
                else {
                    unreachable!()
                };
                assert_eq!(f, field, "{what}: {e}");
                assert!(v.contains(value), "{what}: value {v:?} lacks {value:?}");
                assert!(
                    x.contains(expected),
                    "{what}: expected {x:?} lacks {expected:?}"
                );
                let msg = e.to_string();
                assert!(
                    msg.contains(&format!("`{field}`")) && msg.contains(expected),
                    "{what}: {msg}"
                );
            }
            other => panic!("{what}: expected InvalidInput on {field}, got {other:?}"),
        }
    }
}

#[test]
fn unsupported_geometry_names_the_condition_and_values() {
    for (what, edit, condition, detail) in UNSUPPORTED {
        let mut s = spec(false, 60, 6);
        edit(&mut s);
        match mesh_section(&s) {
            Err(MeshError::Geometry { what: w, detail: d }) => {
                assert_eq!(w, *condition, "{what}: {d}");
                assert!(d.contains(detail), "{what}: {d:?} lacks {detail:?}");
            }
            other => panic!("{what}: expected Geometry ({condition}), got {other:?}"),
        }
    }
}
