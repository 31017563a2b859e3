//! The exported deck of a CUS blade (monoclinic shell written as `*ELASTIC, TYPE=ANISO` with
//! the shell's `*ORIENTATION`) solved by CalculiX (`ccx`, a second, independent FE code)
//! against rotorfe's own FE model of the same mesh, first six frequencies at rest. The blade is
//! the Bo 105 geometry with the shell lay-up [20]₄ (extension-twist coupled); C3D8I bricks on
//! the meshes "40x3x24" and "40x3x48". The test passes without comparing when `ccx` is not on
//! the PATH (it says so on stderr).
//!
//! Reference and tolerance: as the validation case `calculix.blade_c3d8i` (orthotropic shell):
//! the two codes' C3D8I differ by an O(h²) term that grows with the shell elements' aspect
//! ratio, so the largest difference must be below 4e-2 at span 24 and 1e-2 at span 48 and fall
//! 2-6× per halving of the span elements: both codes converge to one limit with the anisotropic
//! shell. A misplaced coupling constant of the `TYPE=ANISO` card or a wrong orientation would
//! leave a difference that does not fall with the mesh. Measured (CalculiX 2.20): 3.9e-2 and
//! 9.8e-3, ratio 3.99; the torsion mode (5) +0.29 % and +0.11 %, lag 1 +0.32 % and +0.26 %.
//! (The 0.5 % on every mode aimed at needs about 96 span elements, beyond a test's budget.)

mod common;
use common::dat_frequencies;

use std::process::Command;

use fe_blade::materials::material_constants;
use fe_blade::{
    BeamReference, BladeDescription, BladeFeModel, ElementChoice, FeSpec, MeshChoice, SolveOptions,
};
use fe_mesh::MaterialRegion;
use fe_mesh::inp::{Elastic, InpElementType, InpOptions, inp_string};

/// The largest relative difference rotorfe − ccx over the first `n` modes of `b` on `mesh`,
/// `None` without ccx.
fn max_gap(b: &BladeDescription, mesh: &str, n: usize) -> Option<f64> {
    let spec = FeSpec {
        mesh: mesh.parse::<MeshChoice>().expect("mesh"),
        element: ElementChoice::C3d8i,
        ..FeSpec::default()
    };
    let model = BladeFeModel::build(b, &spec).expect("model");
    let m = &model.mesh().mesh;
    let mats = material_constants(b.root_section(), &MaterialRegion::ALL).expect("materials");
    assert!(matches!(mats[0].elastic, Elastic::Anisotropic { .. }));
    let deck = inp_string(
        m,
        &mats,
        &InpOptions {
            heading: "CUS blade".into(),
            element_type: InpElementType::C3D8I,
            clamped_node_set: "root".into(),
            n_modes: n,
        },
    )
    .expect("deck");
    assert!(deck.contains("*ELASTIC, TYPE=ANISO"));
    let dir = std::env::temp_dir().join(format!("rotorfe_cus_ccx_{}_{mesh}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::fs::write(dir.join("job.inp"), &deck).expect("deck file");
    let run = match Command::new("ccx")
        .args(["-i", "job"])
        .current_dir(&dir)
        .env("OMP_NUM_THREADS", "2")
        .output()
    {
        Ok(r) => r,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            eprintln!("ccx (CalculiX) is not on the PATH: comparison skipped");
            return None;
        }
        Err(e) => panic!("ccx: {e}"),
    };
    let dat = std::fs::read_to_string(dir.join("job.dat")).unwrap_or_default();
    let ccx = dat_frequencies(&dat);
    assert!(
        ccx.len() >= n,
        "ccx gave {} frequencies; stdout tail: {}",
        ccx.len(),
        String::from_utf8_lossy(&run.stdout)
            .lines()
            .rev()
            .take(15)
            .collect::<Vec<_>>()
            .join("\n")
    );
    let _ = std::fs::remove_dir_all(&dir);
    let sol = BladeFeModel::solve(&model, &SolveOptions::sweep(&[0.0], n)).expect("solve");
    let ours = sol[0].frequencies_hz();
    let mut worst = 0.0f64;
    for (i, (a, c)) in ours.iter().zip(&ccx).enumerate().take(n) {
        let gap = a / c - 1.0;
        println!(
            "{mesh} mode {}: rotorfe {a:.4} Hz, ccx {c:.4} Hz ({gap:+.5})",
            i + 1
        );
        worst = worst.max(gap.abs());
    }
    Some(worst)
}

#[test]
fn ccx_solves_the_monoclinic_deck_like_rotorfe() {
    let mut b = common::blade();
    for st in &mut b.stations.stations {
        st.section.shell.plies_deg = vec![20.0; 4];
    }
    b.reference = BeamReference::from(&section::analyze(b.root_section()).expect("section").exact);
    let Some(coarse) = max_gap(&b, "40x3x24", 6) else {
        return;
    };
    let fine = max_gap(&b, "40x3x48", 6).expect("ccx ran once already");
    println!(
        "max |difference|: span 24 {coarse:.4}, span 48 {fine:.4}, ratio {:.2}",
        coarse / fine
    );
    assert!(coarse < 4e-2, "span 24: {coarse}");
    assert!(fine < 1e-2, "span 48: {fine}");
    assert!(
        (2.0..6.0).contains(&(coarse / fine)),
        "ratio {}",
        coarse / fine
    );
}
