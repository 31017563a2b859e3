//! The embedded Bo 105 configuration (`study/config/bo105.toml`, what `rotorfe run` uses and
//! `rotorfe init` writes out) against the one home of the paper's numbers, the `bo105` crate,
//! and against the library defaults built from it: the TOML is the users' copy of those
//! numbers, and this test fails the day the two disagree.
//!
//! The values are the paper's Tables 1-3 (planform, shell ply, core materials), §2.3.1 (damping
//! ratios), §2.4 and its ref. \[33\] (NACA 23012 coefficients), §4.2.2 (the flight cases), and the
//! choices of docs/design.md §4 where it is silent. Exact equality: the TOML writes the same
//! decimal literals the constants do, and both parse to the same f64.

use study::config::BladeConfig;

/// Planform, operating point and aerodynamics of the embedded configuration equal the
/// `bo105` constants exactly.
#[test]
fn embedded_planform_and_aerodynamics_are_the_bo105_constants() {
    let cfg = BladeConfig::bo105();
    let b = &cfg.blade;
    assert_eq!(b.length_m, bo105::BLADE_LENGTH_M);
    assert_eq!(b.root_offset_m, bo105::ROOT_OFFSET_M);
    assert_eq!(b.rotor_speed_rad_s, bo105::ROTOR_SPEED_RAD_S);
    assert_eq!(b.blade_count as usize, bo105::BLADE_COUNT);
    let a = &cfg.aero;
    assert_eq!(a.air_density_kg_m3, bo105::aero::AIR_DENSITY_KG_M3);
    assert_eq!(a.lift_slope_per_rad, bo105::aero::LIFT_SLOPE_PER_RAD);
    assert_eq!(a.drag_d0, bo105::aero::DRAG_D0);
    assert_eq!(a.drag_d1, bo105::aero::DRAG_D1);
    assert_eq!(a.drag_d2, bo105::aero::DRAG_D2);
    assert_eq!(a.moment_cm0, bo105::aero::MOMENT_CM);
    assert_eq!(
        a.hover_angle_of_attack_deg,
        bo105::aero::ANGLE_OF_ATTACK_DEG
    );
    assert_eq!(a.advance_ratio, bo105::aero::ADVANCE_RATIO);
}

/// The embedded `[section]` is the library's default section and the `[damping]` table the
/// modal default, both of which read the `bo105` constants; spot checks of those constants
/// guard against a default that stopped reading them.
#[test]
fn embedded_section_and_damping_are_the_library_defaults() {
    let cfg = BladeConfig::bo105();
    assert_eq!(cfg.section, section::SectionSpec::default());
    assert_eq!(cfg.section.chord, bo105::CHORD_M);
    assert_eq!(cfg.section.shell.thickness, bo105::SHELL_THICKNESS_M);
    assert_eq!(cfg.section.shell.plies_deg, bo105::SHELL_PLIES_DEG.to_vec());
    assert_eq!(cfg.section.shell.material.e1, bo105::glass_epoxy::E1_PA);
    assert_eq!(
        cfg.section.core.honeycomb.density,
        bo105::honeycomb::DENSITY_KG_M3
    );
    assert_eq!(cfg.damping, modal::DampingByKind::default());
    assert_eq!(cfg.damping.flap, bo105::modes::FLAP_DAMPING_RATIO);
}

/// The control crate's Bo 105 rotor and airfoil equal the embedded configuration's.
#[test]
fn control_geometry_and_airfoil_are_the_embedded_ones() {
    let cfg = BladeConfig::bo105();
    let g = control::aero::RotorGeometry::bo105(0.0);
    assert_eq!(g.blade_length_m, cfg.blade.length_m);
    assert_eq!(g.root_offset_m, cfg.blade.root_offset_m);
    assert_eq!(g.chord_m, cfg.section.chord);
    assert_eq!(g.rotor_speed_rad_s, cfg.blade.rotor_speed_rad_s);
    assert_eq!(g.blade_count, cfg.blade.blade_count as usize);
    assert_eq!(g.air_density_kg_m3, cfg.aero.air_density_kg_m3);
    let c = control::aero::AirfoilCoefficients::naca23012();
    assert_eq!(c.lift_slope_per_rad, cfg.aero.lift_slope_per_rad);
    assert_eq!(c.cm, cfg.aero.moment_cm0);
}

/// `fe_blade::BladeDescription::bo105()` is the embedded configuration's blade exactly (its
/// section, l and e₁ of Table 3, untwisted, the beam reading about the shear centre of the
/// section's exact analysis, the damping of §2.3.1): the constructor and the TOML read the same
/// `bo105` constants, and this test fails the day either stops.
#[test]
fn fe_blade_bo105_is_the_embedded_blade() {
    let cfg = BladeConfig::bo105();
    let props = section::analyze(&cfg.section).expect("section").exact;
    let blade = fe_blade::BladeDescription::bo105().expect("the Bo 105 section analyses");
    assert_eq!(blade, cfg.blade_description(&props));
    assert_eq!(blade.length_m, bo105::BLADE_LENGTH_M);
    assert_eq!(blade.root_offset_m, bo105::ROOT_OFFSET_M);
}
