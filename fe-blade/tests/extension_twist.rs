//! Extension-twist coupling of a circumferentially uniform stiffness (CUS) blade, three ways:
//! the section's warping finite elements (`section::anisotropic`, the method of VABS and BECAS,
//! validated in the section crate against the closed form and published box beams), the
//! modified Galerkin beam carrying its K_et (`galerkin`, validated against the exact coupled
//! cantilever), and the 3D brick model whose shell is the laminate's monoclinic homogenized
//! solid (`fe_blade::materials`).
//!
//! The blade: the Bo 105 geometry (NACA 23012, l = 4.61 m, e₁ = 0.30 m, cores as in the paper)
//! with the shell lay-up [20]₄: every ply at +20° from the span toward the counter-clockwise
//! contour tangent, the same all round the contour (CUS), which couples extension to twist.
//!
//! References and tolerances:
//! (a) section: the warping FE's EA, GJ and K_et (about the tension centre) against the
//!     thin-walled closed form on the shell's mid-line (Rehfield 1985 / PreComp, hoop resultant
//!     free: EA, GJ, K_et from the laminate's reduced membrane compliance): EA and K_et within
//!     3 % (measured +1.5 % and +0.3 %), GJ within 15 % (measured +11.7 %: the closed form's
//!     single mid-line cell omits the cores and the solid trailing edge, which carry torsion);
//! (b) the FE's steady centrifugal tip twist (the prestress state, twist of the tip section by
//!     the beam reading) against the beam's φ(l) = −Ω² ∫₀ˡ K_et T/Ω² / (EA GJ − K_et²) dx
//!     (`galerkin::Beam::centrifugal_twist_rad`) with the section's K_et, EA and GJ: at
//!     Ω = 10 rad/s and at the rotor speed 44.5 rad/s within 10 %, of the beam's sign. Measured:
//!     +8.4 % at 10 rad/s (0.78° against 0.72°; +8.5 % and +8.8 % on the finer meshes 80x3x24
//!     and 40x3x48, so not a mesh error: the 3D blade twists more than the beam's formula at
//!     low speed, while its torsion frequency agrees to 0.7 %, see (c)), −6.8 % at 44.5 rad/s
//!     (13.3° against 14.3°: the FE's stress stiffening includes the tension's torsional
//!     stiffening T k_A² and the large-twist propeller moment, which the beam's linear formula
//!     omits). Beside it, at 10 rad/s, the FE's tip extension against the section's axial
//!     compliance, u(l) = (K⁻¹)₁₁ ∫₀ˡ T dx, within 2 % (measured +0.3 %), and the root tension
//!     against ∫ m Ω² r dr within 1 % (measured −0.4 %): the FE's axial and torsional (see (c))
//!     stiffnesses agree with the section's, its extension-twist compliance (K⁻¹)₁₂ is the
//!     part 8 % larger (the full 4 × 4 compliance with K_ft, K_lt gives the same (K⁻¹)₁₂ as the
//!     2 × 2 formula, so the bending couplings do not explain it). It is not an element error:
//!     two bricks through the shell give +8.5 %, and full-integration C3D8 (+2.2 % on this
//!     mesh, shear-locked along the span) approaches the C3D8I value as the span is refined
//!     (+6.1 % at 40x3x48); the gap lies between the 3D model and the section's wall model;
//! (c) the first torsion frequency at rest, FE against Galerkin with the section's K_et, within
//!     4 %; and the shift K_et causes (coupled against the same blade with K_et removed: on the
//!     beam K_et = 0 with EA, GJ kept; in 3D the shell's compliance with S16 = S26 = 0 and
//!     S11, S66 reduced so that the hoop-free wall keeps its EA and GJ, ã′11 = ã11 − ã16²/ã66,
//!     ã′66 = ã66 − ã16²/ã11) of the same sign in both, sizes within a factor 1.5. Measured:
//!     FE 25.51 Hz against Galerkin 25.33 Hz (+0.7 %); shift −10.40 % (FE) and −10.42 %
//!     (Galerkin).
//!
//! The mesh is "40x3x24" (contour, core, span divisions) with C3D8I bricks, or the value of
//! `ROTORFE_CUS_MESH` (the convergence table of docs/design.md §4 was made that way).

mod common;

use fe_blade::beam_reading::{SpanStations, beam_motion, read_modes};
use fe_blade::materials::{materials, shell_compliance};
use fe_blade::{BeamReference, BladeDescription, BladeFeModel, ElementChoice, FeSpec, MeshChoice};
use fe_core::assembly::Assembler;
use fe_core::dofs::DofMap;
use fe_core::element::MassKind;
use fe_core::material::{Anisotropic, Material};
use fe_mesh::MaterialRegion;
use modal::ModeKind;
use section::SectionSpec;
use section::anisotropic::ClassicalStiffness;

/// The Bo 105's rotor speed, rad/s.
const OMEGA: f64 = 44.5;
/// A low speed where the twist is small and the tension's own torsional stiffening
/// (T k_A², the trapeze effect, absent from the beam's steady-twist formula) negligible, rad/s.
const OMEGA_LINEAR: f64 = 10.0;

fn cus_section() -> SectionSpec {
    let mut s = SectionSpec::default();
    s.shell.plies_deg = vec![20.0; 4];
    s
}

fn about_tension_centre(k: &ClassicalStiffness) -> ClassicalStiffness {
    k.about(k.tension_centre())
}

fn cus_blade() -> BladeDescription {
    let mut b = common::blade();
    b.stations = section::BladeStations::uniform(cus_section(), 0.0);
    let props = section::analyze(b.root_section()).expect("section").exact;
    b.reference = BeamReference::from(&props);
    b
}

fn spec() -> FeSpec {
    let mesh = std::env::var("ROTORFE_CUS_MESH").unwrap_or_else(|_| "40x3x24".into());
    FeSpec {
        mesh: mesh.parse::<MeshChoice>().expect("mesh"),
        element: ElementChoice::C3d8i,
        ..FeSpec::default()
    }
}

/// The beam of the blade with the section FE's EA, GJ and `k_et`.
fn beam(b: &BladeDescription, k: &ClassicalStiffness, k_et: f64) -> galerkin::Beam {
    let props = section::analyze(b.root_section()).expect("section").exact;
    let mut st = galerkin::BeamStation::from_section(0.0, &props);
    st.ea = k.ea();
    st.gj = k.gj();
    st.k_extension_torsion = k_et;
    galerkin::Beam::uniform_station(b.length_m, b.root_offset_m, st).expect("beam")
}

fn beam_torsion_1(beam: &galerkin::Beam) -> f64 {
    let sol = galerkin::solve(beam, 0.0, &galerkin::GalerkinOptions::default()).expect("galerkin");
    sol.frequencies_of_kind(ModeKind::Torsion)[0]
}

/// The first torsion frequency (rad/s) of the model's mesh with `mats`, at rest.
fn fe_torsion_1(model: &BladeFeModel, mats: &[Material]) -> f64 {
    let mesh = &model.mesh().mesh;
    let dofs = DofMap::from_mesh(mesh, &["root"]).expect("dofs");
    let asm = Assembler::new(mesh, mats, model.spec().element_kind(), dofs).expect("assembler");
    let k = asm.assemble_stiffness().expect("K");
    let m = asm.assemble_mass(MassKind::Consistent).expect("M");
    let sol = fe_eigen::solve(
        k.as_ref(),
        m.as_ref(),
        &fe_eigen::LanczosOptions {
            n_wanted: 8,
            ..Default::default()
        },
    )
    .expect("eigen");
    let b = model.blade();
    let stations = SpanStations::from_mesh(mesh, b.root_offset_m);
    let read = read_modes(
        mesh,
        asm.dofs(),
        &stations,
        &b.reference,
        b.root_section().chord,
        &b.damping,
        0.0,
        &sol.values,
        sol.vectors.as_ref(),
    )
    .expect("beam reading");
    read.modal
        .find(ModeKind::Torsion, 1)
        .expect("a torsion mode among the first eight")
        .omega_rad_s
}

/// The shell with K_et removed (module docs (c)): S16 = S26 = 0, S11 and S66 reduced.
fn decoupled_materials(b: &BladeDescription) -> Vec<Material> {
    let lam = b.root_section().laminate().expect("laminate");
    let mut s = shell_compliance(b.root_section(), &lam);
    let (s11, s16, s66) = (s[(0, 0)], s[(0, 3)], s[(3, 3)]);
    s[(0, 0)] = s11 - s16 * s16 / s66;
    s[(3, 3)] = s66 - s16 * s16 / s11;
    for (i, j) in [(0, 3), (3, 0), (1, 3), (3, 1)] {
        s[(i, j)] = 0.0;
    }
    let shell = Material::Anisotropic(
        Anisotropic::from_compliance("shell (K_et removed)", s, lam.density()).expect("material"),
    );
    let mut mats = materials(b.root_section(), &MaterialRegion::ALL).expect("materials");
    mats[MaterialRegion::Shell.index()] = shell;
    mats
}

#[test]
fn cus_blade_extension_twist_section_beam_and_fe_agree() {
    let b = cus_blade();
    // (a) the section
    let an = section::anisotropic::analyze(b.root_section(), 0.4).expect("anisotropic section");
    let k = about_tension_centre(&an.finite_element.stiffness);
    let tw = about_tension_centre(&an.thin_walled);
    let (ea, gj, k_et) = (k.ea(), k.gj(), k.k_extension_twist());
    println!(
        "section FE: EA = {ea:.5e} N, GJ = {gj:.5e} N m², K_et = {k_et:.5e} N m; thin-walled: EA = {:.5e}, GJ = {:.5e}, K_et = {:.5e}",
        tw.ea(),
        tw.gj(),
        tw.k_extension_twist()
    );
    for (name, fe, closed, tol) in [
        ("EA", ea, tw.ea(), 0.03),
        ("GJ", gj, tw.gj(), 0.15),
        ("K_et", k_et, tw.k_extension_twist(), 0.03),
    ] {
        let gap = fe / closed - 1.0;
        println!("  {name}: FE / closed form − 1 = {gap:+.4}");
        assert!(
            gap.abs() < tol,
            "{name}: FE {fe:e} vs closed form {closed:e} ({gap:+.4})"
        );
    }
    assert!(
        k_et.abs() > 0.05 * (ea * gj).sqrt(),
        "a CUS coupling worth testing: {k_et:e}"
    );

    // (b) steady twist under rotation
    let model = BladeFeModel::build(&b, &spec()).expect("FE model");
    let coupled = beam(&b, &k, k_et);
    for (omega, tol) in [(OMEGA_LINEAR, 0.10), (OMEGA, 0.10)] {
        let state = model.prestress(omega).expect("prestress");
        let flat: Vec<f64> = state.nodal_displacement.iter().flatten().copied().collect();
        let motion = beam_motion(
            &model.mesh().mesh,
            model.stations(),
            &flat,
            b.reference.point,
        );
        let fe_twist = *motion.theta.last().expect("stations");
        if std::env::var("ROTORFE_TWIST_PROFILE").is_ok() {
            for (x, th) in model
                .stations()
                .x_from_root
                .iter()
                .zip(&motion.theta)
                .step_by(4)
            {
                let bt = coupled.centrifugal_twist_rad(*x, omega).expect("twist");
                println!(
                    "   x = {x:.3} m: FE {:.5}°, beam {:.5}°",
                    th.to_degrees(),
                    bt.to_degrees()
                );
            }
        }
        let beam_twist = coupled
            .centrifugal_twist_rad(b.length_m, omega)
            .expect("beam twist");
        let gap = fe_twist / beam_twist - 1.0;
        println!(
            "tip twist at {omega} rad/s: FE {:.5}°, beam {:.5}° ({gap:+.4}); {} elements",
            fe_twist.to_degrees(),
            beam_twist.to_degrees(),
            model.mesh().mesh.n_elements()
        );
        let tip_u = state
            .mean_displacement(&model.mesh().mesh.node_sets["tip"])
            .expect("tip")[0];
        let (l, e1) = (b.length_m, b.root_offset_m);
        let beam_u = k.compliance()[0][0]
            * b.reference.mass_per_length
            * omega
            * omega
            * (e1 * l * l / 2.0 + l * l * l / 3.0);
        println!("   tip extension: FE {tip_u:.5e} m, beam (F11 ∫T) {beam_u:.5e} m");
        if omega == OMEGA_LINEAR {
            // the axial compliance F11 = (K⁻¹)11 of the section against the FE's extension
            assert!(
                (tip_u / beam_u - 1.0).abs() < 0.02,
                "tip extension {tip_u} vs {beam_u}"
            );
        }
        println!(
            "   root tension: FE {:.5e} N, beam {:.5e} N",
            state.root_axial_force([1.0, 0.0, 0.0]).expect("force"),
            b.root_tension_beam_estimate(omega)
        );
        let tension = state.root_axial_force([1.0, 0.0, 0.0]).expect("force");
        assert!((tension / b.root_tension_beam_estimate(omega) - 1.0).abs() < 0.01);
        assert!(
            gap.abs() < tol,
            "Ω = {omega}: FE twist {fe_twist:e} vs beam {beam_twist:e} ({gap:+.4})"
        );
    }

    // (c) first torsion frequency at rest, coupled and with K_et removed
    // the uniform blade's materials are the section's regions, in their order
    let names = &model.mesh().mesh.material_names;
    assert!(
        MaterialRegion::ALL
            .iter()
            .map(|r| r.name())
            .eq(names.iter().map(String::as_str))
    );
    let fe_c = fe_torsion_1(
        &model,
        &materials(b.root_section(), &MaterialRegion::ALL).expect("materials"),
    );
    let fe_d = fe_torsion_1(&model, &decoupled_materials(&b));
    let gb_c = beam_torsion_1(&coupled);
    let gb_d = beam_torsion_1(&beam(&b, &k, 0.0));
    let (shift_fe, shift_beam) = (fe_c / fe_d - 1.0, gb_c / gb_d - 1.0);
    println!(
        "torsion 1 at rest: FE {:.3} Hz (K_et removed {:.3}, shift {shift_fe:+.4}), Galerkin {:.3} Hz (removed {:.3}, shift {shift_beam:+.4})",
        fe_c / std::f64::consts::TAU,
        fe_d / std::f64::consts::TAU,
        gb_c / std::f64::consts::TAU,
        gb_d / std::f64::consts::TAU
    );
    let gap = fe_c / gb_c - 1.0;
    assert!(
        gap.abs() < 0.04,
        "torsion 1: FE {fe_c} vs Galerkin {gb_c} rad/s ({gap:+.4})"
    );
    assert!(
        shift_fe < 0.0 && shift_beam < 0.0,
        "{shift_fe} {shift_beam}"
    );
    let ratio = shift_fe / shift_beam;
    assert!(
        (1.0 / 1.5..1.5).contains(&ratio),
        "shift ratio FE/beam {ratio}"
    );
}
