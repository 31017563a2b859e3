//! The lofted FE blade: a blade given at stations (`section::BladeStations`) meshed through
//! them, with per-interval materials, non-structural mass and point masses.

mod common;

use std::process::Command;

use common::{blade, dat_frequencies};
use fe_blade::{
    BeamReference, BladeDescription, BladeFeModel, ElementChoice, FeSpec, MeshChoice, SolveOptions,
};
use modal::ModeKind;
use section::{BladeStations, NonStructuralMass, PointMass, SectionSpec, Station};

fn spec(mesh: &str) -> FeSpec {
    FeSpec {
        mesh: mesh.parse::<MeshChoice>().expect("mesh"),
        element: ElementChoice::C3d8i,
        ..FeSpec::default()
    }
}

fn station(s: f64, section: SectionSpec, twist_deg: f64) -> Station {
    Station {
        span_fraction: s,
        section,
        twist_deg,
        nonstructural_mass: None,
    }
}

fn with_chord(chord: f64) -> SectionSpec {
    SectionSpec {
        chord,
        ..SectionSpec::default()
    }
}

/// The tapered blade of these tests: NACA 23012, chord 0.30 m at the root to 0.20 m at the tip
/// (linear), the Bo 105 lay-up, with `twist` degrees root to tip.
fn tapered(twist: f64) -> BladeDescription {
    let stations = BladeStations::new(
        vec![
            station(0.0, with_chord(0.30), 0.0),
            station(1.0, with_chord(0.20), twist),
        ],
        vec![],
    )
    .expect("stations");
    let props = section::analyze(&stations.stations[0].section)
        .expect("section")
        .exact;
    // The Bo 105's planform and damping.
    BladeDescription {
        stations,
        reference: BeamReference::from(&props),
        ..blade()
    }
}

/// The tapered, twisted blade with a root doubler (a [45/−45/0/0/−45/45] 3 mm shell to 20 %
/// span), a leading-edge balance mass (0.5 kg/m at 5 % chord from 20 % span to the tip) and a
/// tip mass (0.3 kg, 20 mm ahead of the axis, J = 1e-4 kg m²).
fn engineered() -> BladeDescription {
    let mut root = with_chord(0.30);
    root.shell.thickness = 0.003;
    root.shell.plies_deg = vec![45.0, -45.0, 0.0, 0.0, -45.0, 45.0];
    let mut mid = station(0.2, with_chord(0.28), -1.6);
    mid.nonstructural_mass = Some(NonStructuralMass {
        mass_per_length_kg_m: 0.5,
        chord_fraction: 0.05,
    });
    let stations = BladeStations::new(
        vec![
            station(0.0, root, 0.0),
            mid,
            station(1.0, with_chord(0.20), -8.0),
        ],
        vec![PointMass {
            span_fraction: 1.0,
            mass_kg: 0.3,
            chordwise_offset_m: 0.02,
            rotary_inertia_kg_m2: 1e-4,
        }],
    )
    .expect("stations");
    let mut b = tapered(0.0);
    b.stations = stations;
    b
}

/// The uniform Bo 105 written as three identical stations (0, 0.5, 1) goes through the
/// lofting (interior station pinned on a node plane, per-interval materials) and must give
/// today's uniform model: the first 6 frequencies at rest and at 44.5 rad/s equal to 1e-9
/// relative, same DOFs and the same pattern of K.
#[test]
fn uniform_blade_as_stations_gives_the_same_frequencies() {
    let today = blade();
    let mut lofted = blade();
    let s = today.root_section().clone();
    lofted.stations = BladeStations::new(
        vec![
            station(0.0, s.clone(), 0.0),
            station(0.5, s.clone(), 0.0),
            station(1.0, s, 0.0),
        ],
        vec![],
    )
    .unwrap();
    let (a, b) = (
        BladeFeModel::build(&today, &spec("40x3x16")).unwrap(),
        BladeFeModel::build(&lofted, &spec("40x3x16")).unwrap(),
    );
    assert_eq!(a.n_dofs(), b.n_dofs());
    assert_eq!(
        a.stiffness().symbolic().row_idx(),
        b.stiffness().symbolic().row_idx()
    );
    let sa = BladeFeModel::solve(&a, &SolveOptions::sweep(&[0.0, 44.5], 6)).unwrap();
    let sb = BladeFeModel::solve(&b, &SolveOptions::sweep(&[0.0, 44.5], 6)).unwrap();
    for (x, y) in sa.iter().zip(&sb) {
        for (fa, fb) in x.frequencies_hz().iter().zip(y.frequencies_hz()) {
            assert!((fa / fb - 1.0).abs() < 1e-9, "{fa} vs {fb}");
        }
    }
}

/// Area of a quadrilateral (shoelace), m².
fn quad_area(p: [[f64; 2]; 4]) -> f64 {
    0.5 * (0..4)
        .map(|k| p[k][0] * p[(k + 1) % 4][1] - p[(k + 1) % 4][0] * p[k][1])
        .sum::<f64>()
}

/// The mass of the engineered blade (taper, twist, root doubler, balance mass, tip mass):
/// the FE total Σ ρ_e V_e + point masses equals, to 1e-10 relative, the integral of the mass
/// per length of the section meshes, computed independently of the bricks: on each span layer
/// the section's area is quadratic in the span coordinate (a ruled layer), so Simpson's rule
/// on the plane and mid-plane quads (2D shoelace areas, densities of the interval's station
/// lay-up) is exact, plus m′ L for the balance mass and the 0.3 kg tip mass. The integral of
/// the station-interpolated sections (the loft rule without the chordal twist of each layer)
/// agrees to 1e-4 (the layers' twist of 8°/n_s shortens their chords by O(Δθ²)).
#[test]
fn mass_total_is_the_integral_of_the_stations() {
    let b = engineered();
    let model = BladeFeModel::build(&b, &spec("40x3x20")).unwrap();
    let mesh = model.mesh();
    let m = &mesh.mesh;
    let (n2, nq) = (mesh.section.nodes.len(), mesh.section.quads.len());
    let density = |k: usize, region: usize| {
        let s = &b.stations.stations[k].section;
        match region {
            0 => s.laminate().unwrap().density(),
            1 => s.core.rohacell.density,
            _ => s.core.honeycomb.density,
        }
    };
    let xs = &mesh.span_stations;
    let mut integral = 0.0;
    for p in 0..xs.len() - 1 {
        let s_mid = (0.5 * (xs[p] + xs[p + 1]) - b.root_offset_m) / b.length_m;
        let k = b.stations.interval(s_mid);
        let plane = |q: usize, w: f64| -> f64 {
            let quad = mesh.section.quads[q];
            quad_area(quad.map(|i| {
                let (a, c) = (m.nodes[p * n2 + i], m.nodes[(p + 1) * n2 + i]);
                [(1.0 - w) * a[1] + w * c[1], (1.0 - w) * a[2] + w * c[2]]
            }))
        };
        let per_length = |w: f64| -> f64 {
            (0..nq)
                .map(|q| density(k, mesh.section.material[q]) * plane(q, w))
                .sum()
        };
        let l = xs[p + 1] - xs[p];
        integral += l * (per_length(0.0) + 4.0 * per_length(0.5) + per_length(1.0)) / 6.0;
        if let Some(n) = b.stations.stations[k].nonstructural_mass {
            integral += n.mass_per_length_kg_m * l;
        }
    }
    integral += 0.3;
    let total = model.total_mass();
    assert!(
        (total / integral - 1.0).abs() < 1e-10,
        "{total} vs {integral}"
    );
    // the balance mass is 0.5 kg/m over 80 % of the span
    assert!(m.material_names.iter().any(|n| n.contains("_nsm")));
    assert!(
        m.material_names.iter().any(|n| n == "shell")
            && m.material_names.iter().any(|n| n.starts_with("shell_s1"))
    );
    eprintln!("FE mass {total:.9} kg, integral {integral:.9} kg");
}

/// The point mass's coupling (RBE3-like rigid map, fe_blade::point_mass): for each of the six
/// rigid motions q of its brick (translations, rotations about the point), G B q = q to 1e-12,
/// so the nodes carry exactly the point's inertia: the total mass 0.3 kg, the first moment
/// about the rotor axis m·X_p and the rotary inertia about the X axis through the origin
/// J + m (Y_p² + Z_p²) from uᵀ (Gᵀ M_p G) u to 1e-10 relative.
#[test]
fn point_mass_inertia_is_exact() {
    let b = engineered();
    let model = BladeFeModel::build(&b, &spec("40x3x20")).unwrap();
    let c = &model.point_masses()[0];
    let m = &model.mesh().mesh;
    let rigid = |q: [f64; 6], about: [f64; 3]| -> nalgebra::SVector<f64, 24> {
        let mut u = nalgebra::SVector::<f64, 24>::zeros();
        for (k, &n) in c.nodes.iter().enumerate() {
            let r = [
                m.nodes[n][0] - about[0],
                m.nodes[n][1] - about[1],
                m.nodes[n][2] - about[2],
            ];
            let t = [q[3], q[4], q[5]];
            u[3 * k] = q[0] + t[1] * r[2] - t[2] * r[1];
            u[3 * k + 1] = q[1] + t[2] * r[0] - t[0] * r[2];
            u[3 * k + 2] = q[2] + t[0] * r[1] - t[1] * r[0];
        }
        u
    };
    for i in 0..6 {
        let mut q = [0.0; 6];
        q[i] = 1.0;
        let g = c.g * rigid(q, c.position);
        for j in 0..6 {
            assert!((g[j] - q[j]).abs() < 1e-12, "motion {i}: {g:?}");
        }
    }
    let mn = c.nodal(&c.point_mass_matrix());
    let energy = |u: nalgebra::SVector<f64, 24>| (u.transpose() * mn * u)[(0, 0)];
    let mass = energy(rigid([1.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0; 3]));
    assert!((mass / 0.3 - 1.0).abs() < 1e-10, "{mass}");
    let p = c.position;
    let ix = energy(rigid([0.0, 0.0, 0.0, 1.0, 0.0, 0.0], [0.0; 3]));
    let expect = 1e-4 + 0.3 * (p[1] * p[1] + p[2] * p[2]);
    assert!((ix / expect - 1.0).abs() < 1e-10, "{ix} vs {expect}");
    // first moment about the rotor axis: cross term of a z translation and a rotation about y
    let (ut, ur) = (
        rigid([0.0, 0.0, 1.0, 0.0, 0.0, 0.0], [0.0; 3]),
        rigid([0.0, 0.0, 0.0, 0.0, -1.0, 0.0], [0.0; 3]),
    );
    let moment = (ut.transpose() * mn * ur)[(0, 0)];
    assert!((moment / (0.3 * p[0]) - 1.0).abs() < 1e-10, "{moment}");
    assert!((p[0] - 4.91).abs() < 1e-12);
}

/// Relative gap and MAC of the FE mode `kind` 1 against the Galerkin one.
fn gap_and_mac(
    fe: &modal::ModalModel,
    gal: &galerkin::GalerkinSolution,
    gm: &modal::ModalModel,
    kind: ModeKind,
) -> (f64, f64) {
    let f = fe.find(kind, 1).expect("FE mode");
    let j = gm
        .modes
        .iter()
        .position(|g| g.kind == kind && g.order == 1)
        .expect("Galerkin mode");
    let shape = gal.spanwise_shape(j, &fe.span_m).expect("shape");
    let mac = modal::tracking::shape_mac(&f.shape, &shape, 0.25).expect("mac");
    (f.omega_rad_s / gm.modes[j].omega_rad_s - 1.0, mac)
}

/// FE against Galerkin on the tapered blade (chord 0.30 → 0.20 m, untwisted): the Galerkin
/// beam from `section::analyze` at 9 stations of `BladeStations::section_at` (linear between
/// them), the FE model lofted through the two stations on the 40x3x48 C3D8I mesh
/// (`ROTORFE_LOFT_MESH` overrides it). First flap and lag within 2 %, first torsion within 4 %,
/// MAC ≥ 0.95 for each, at rest and at 44.5 rad/s. Measured: at rest flap +1.43 %, lag
/// −0.05 %, torsion +0.16 %; at 44.5 rad/s +0.09 %, +0.14 %, −0.73 %; MAC ≥ 0.996. On 40x3x24
/// the flap at rest is +4.4 % (the uniform Bo 105 on that mesh: +4.9 %, the C3D8I span
/// convergence, not the loft), on 48x4x96 +0.68 %.
#[test]
fn tapered_blade_fe_matches_galerkin() {
    let b = tapered(0.0);
    let sections: Vec<(f64, section::SectionProperties)> = (0..9)
        .map(|i| {
            let s = i as f64 / 8.0;
            let sec = b.stations.section_at(s).unwrap();
            (s * b.length_m, section::analyze(&sec).unwrap().exact)
        })
        .collect();
    let beam = galerkin::Beam::from_sections(b.length_m, b.root_offset_m, &sections).unwrap();
    let mesh = std::env::var("ROTORFE_LOFT_MESH").unwrap_or_else(|_| "40x3x48".into());
    let model = BladeFeModel::build(&b, &spec(&mesh)).unwrap();
    let fe = BladeFeModel::solve(&model, &SolveOptions::sweep(&[0.0, 44.5], 8)).unwrap();
    for (sol, omega) in fe.iter().zip([0.0, 44.5]) {
        let gal = galerkin::solve(&beam, omega, &galerkin::GalerkinOptions::default()).unwrap();
        let gm = gal
            .to_modal_model(&modal::DampingByKind::default(), 41)
            .unwrap();
        for (kind, tol) in [
            (ModeKind::Flap, 0.02),
            (ModeKind::Lag, 0.02),
            (ModeKind::Torsion, 0.04),
        ] {
            let (gap, mac) = gap_and_mac(&sol.modal, &gal, &gm, kind);
            eprintln!("Omega {omega}: {kind:?} 1 FE/Galerkin - 1 = {gap:+.4}, MAC {mac:.4}");
            assert!(
                gap.abs() < tol && mac >= 0.95,
                "{kind:?} at {omega}: {gap} MAC {mac}"
            );
        }
    }
}

/// The rotating and export paths on the engineered blade (taper, twist, doubler, balance and
/// tip mass), 40x3x16: the prestress root force against the beam estimate of the stations'
/// mass (positive and within 35 %: the estimate is the root section's m over the span, a tapered blade's
/// is lower), the Coriolis matrix skew-symmetric (1e-12 relative), a two-speed Campbell sweep
/// with rising first flap, a three-level convergence ladder, and .vtu, .mtx and .petsc files
/// written.
#[test]
fn rotating_and_export_paths_run_on_the_lofted_blade() {
    let b = engineered();
    let model = BladeFeModel::build(&b, &spec("40x3x16")).unwrap();
    let sweep = BladeFeModel::solve(&model, &SolveOptions::sweep(&[0.0, 44.5], 6)).unwrap();
    let flap = |i: usize| sweep[i].modal.find(ModeKind::Flap, 1).unwrap().omega_rad_s;
    assert!(
        flap(1) > flap(0),
        "centrifugal stiffening: {} vs {}",
        flap(1),
        flap(0)
    );
    let g = model.coriolis(44.5).unwrap();
    let d = g.to_dense();
    let scale = d.norm_max();
    assert!((&d + d.transpose()).norm_max() <= 1e-12 * scale);
    let state = model.prestress(44.5).unwrap();
    let force = state.root_axial_force([1.0, 0.0, 0.0]).unwrap();
    let beam = b.root_tension_beam_estimate(44.5);
    assert!(
        force > 0.0 && (force / beam - 1.0).abs() < 0.35,
        "{force} vs {beam}"
    );
    let levels: Vec<(String, MeshChoice)> = ["40x3x8", "40x3x12", "40x3x16"]
        .iter()
        .map(|s| (s.to_string(), s.parse().unwrap()))
        .collect();
    let conv = fe_blade::convergence::run(&b, &spec("40x3x8"), &levels, &[0.0], 4, &()).unwrap();
    assert_eq!(conv.levels.len(), 3);
    let dir = tempfile::tempdir().unwrap();
    fe_mesh::vtk::write_vtu(
        dir.path().join("b.vtu"),
        &model.mesh().mesh,
        &Default::default(),
    )
    .unwrap();
    let (sym, val) = model.stiffness().parts();
    let csc = fe_mesh::mtx::CscRef {
        nrows: model.n_dofs(),
        ncols: model.n_dofs(),
        col_ptr: sym.col_ptr(),
        row_idx: sym.row_idx(),
        values: val,
    };
    fe_mesh::mtx::write_mtx(
        dir.path().join("k.mtx"),
        csc,
        fe_mesh::mtx::MtxSymmetry::SymmetricLower,
    )
    .unwrap();
    fe_mesh::petsc::write_petsc_mat(
        dir.path().join("k.petsc"),
        csc,
        fe_mesh::petsc::PetscSymmetry::Symmetric,
    )
    .unwrap();
    for f in ["b.vtu", "k.mtx", "k.petsc"] {
        assert!(
            std::fs::metadata(dir.path().join(f)).unwrap().len() > 1000,
            "{f}"
        );
    }
}

/// CalculiX (ccx, when installed) on the exported deck of the lofted blade with the root
/// doubler, the balance mass and the tip mass with its rotary inertia (per-interval and
/// added-density materials; the tip mass as carrier nodes tied to its brick by `*EQUATION`s,
/// `fe_mesh::inp_point_mass`): the first 6 frequencies at rest within 1e-5 of rotorfe's on the
/// same 40x3x16 mesh of full-integration C3D8 bricks (the one formulation both codes implement
/// alike: their C3D8I differ by an O(h²) term, 3e-2 at this span, tests/calculix_cus.rs). The
/// tolerance is that of two exact eliminations of one linear constraint set, the deck's 13
/// significant digits and the 7 of ccx's `.dat` table; the tip mass moves the first flap
/// frequency by more than 1 %, and the rotary inertia alone the first torsion frequency by more
/// than 1e-4 (checked here on rotorfe's side), so a coupling that is wrong or missing fails it.
/// Measured (CalculiX 2.20): largest gap 9.4e-8; shifts 5.5e-2 (flap) and 2.1e-3 (torsion).
#[test]
fn calculix_agrees_on_the_lofted_deck() {
    let b = engineered();
    let full = FeSpec {
        element: ElementChoice::C3d8,
        ..spec("40x3x16")
    };
    let model = BladeFeModel::build(&b, &full).unwrap();
    let masses: Vec<_> = model
        .point_masses()
        .iter()
        .map(|c| c.inp_point_mass())
        .collect();
    assert_eq!(masses.len(), 1);
    let deck = fe_mesh::inp_point_mass::inp_string_with_point_masses(
        &model.mesh().mesh,
        model.material_constants(),
        &fe_mesh::inp::InpOptions {
            heading: "lofted blade".into(),
            element_type: fe_mesh::inp::InpElementType::C3D8,
            clamped_node_set: "root".into(),
            n_modes: 6,
        },
        &masses,
    )
    .unwrap();
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("job.inp"), &deck).unwrap();
    let run = match Command::new("ccx")
        .args(["-i", "job"])
        .current_dir(dir.path())
        .env("OMP_NUM_THREADS", "2")
        .output()
    {
        Ok(r) => r,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            eprintln!("ccx (CalculiX) is not on the PATH: comparison skipped");
            return;
        }
        Err(e) => panic!("ccx: {e}"),
    };
    let ccx =
        dat_frequencies(&std::fs::read_to_string(dir.path().join("job.dat")).unwrap_or_default());
    assert!(
        ccx.len() >= 6,
        "ccx: {}",
        String::from_utf8_lossy(&run.stdout)
    );
    let rest = &BladeFeModel::solve(&model, &SolveOptions::sweep(&[0.0], 6)).unwrap()[0];
    let ours = rest.frequencies_hz();
    for (i, (a, c)) in ours.iter().zip(&ccx).enumerate() {
        eprintln!(
            "mode {}: rotorfe {a:.6} Hz, ccx {c:.6} Hz ({:+.2e})",
            i + 1,
            a / c - 1.0
        );
        assert!((a / c - 1.0).abs() < 1e-5, "mode {}: {a} vs {c}", i + 1);
    }
    // The masses matter at this tolerance: without the tip mass the first flap is > 1 %
    // higher, without its rotary inertia the first torsion > 1e-4 higher.
    let omega_of = |blade: &BladeDescription, kind: ModeKind| {
        let m = BladeFeModel::build(blade, &full).unwrap();
        BladeFeModel::solve(&m, &SolveOptions::sweep(&[0.0], 6)).unwrap()[0]
            .modal
            .find(kind, 1)
            .unwrap()
            .omega_rad_s
    };
    let with = |kind| rest.modal.find(kind, 1).unwrap().omega_rad_s;
    let mut bare = b.clone();
    bare.stations.point_masses.clear();
    let flap_shift = omega_of(&bare, ModeKind::Flap) / with(ModeKind::Flap) - 1.0;
    let mut no_j = b.clone();
    no_j.stations.point_masses[0].rotary_inertia_kg_m2 = 0.0;
    let torsion_shift = omega_of(&no_j, ModeKind::Torsion) / with(ModeKind::Torsion) - 1.0;
    eprintln!(
        "tip mass: flap-1 shift {flap_shift:+.3e}, its J: torsion-1 shift {torsion_shift:+.3e}"
    );
    assert!(flap_shift > 1e-2 && torsion_shift > 1e-4);
}
