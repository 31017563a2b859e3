//! The Bo 105's balanced [45/−45/−45/45] shell: its laminate has A16 = A26 = 0 exactly, so the
//! FE shell stays the orthotropic material of engineering constants (every existing result of
//! the blade unchanged, bit for bit), and the monoclinic path, entered with that material's own
//! compliance, gives the same stiffness matrix K to 1e-12 of its largest entry (round-off) and
//! the same first eight frequencies at rest to 1e-6 (the eigensolver's convergence: its
//! residual tolerance is relative to ‖K‖, far above the low modes' λ; mesh "40x3x12", C3D8I).

mod common;

use fe_blade::materials::materials;
use fe_blade::{BladeFeModel, ElementChoice, FeSpec, MeshChoice};
use fe_core::assembly::Assembler;
use fe_core::dofs::DofMap;
use fe_core::element::MassKind;
use fe_core::material::{Anisotropic, Material};
use fe_mesh::MaterialRegion;

fn frequencies(model: &BladeFeModel, mats: &[Material]) -> (Vec<f64>, Vec<f64>) {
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
            tolerance: 1e-13,
            ..Default::default()
        },
    )
    .expect("eigen");
    let values = k.val().to_vec();
    (sol.values.iter().map(|l| l.sqrt()).collect(), values)
}

#[test]
fn balanced_shell_is_orthotropic_and_the_monoclinic_path_agrees() {
    let b = common::blade();
    let spec = FeSpec {
        mesh: "40x3x12".parse::<MeshChoice>().expect("mesh"),
        element: ElementChoice::C3d8i,
        ..FeSpec::default()
    };
    let model = BladeFeModel::build(&b, &spec).expect("model");
    // the uniform blade's materials are the section's regions, in their order
    let names = &model.mesh().mesh.material_names;
    assert!(
        MaterialRegion::ALL
            .iter()
            .map(|r| r.name())
            .eq(names.iter().map(String::as_str))
    );
    let ortho = materials(b.root_section(), &MaterialRegion::ALL).expect("materials");
    let shell = MaterialRegion::Shell.index();
    let Material::Orthotropic(o) = ortho[shell] else {
        panic!(
            "the balanced shell must stay orthotropic: {:?}",
            ortho[shell]
        );
    };
    let mut mono = ortho.clone();
    mono[shell] = Material::Anisotropic(
        Anisotropic::from_compliance("shell", o.compliance(), o.density).expect("material"),
    );
    let ((f_o, k_o), (f_m, k_m)) = (frequencies(&model, &ortho), frequencies(&model, &mono));
    let k_max = k_o.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let k_gap = k_o
        .iter()
        .zip(&k_m)
        .map(|(a, c)| (a - c).abs())
        .fold(0.0f64, f64::max)
        / k_max;
    println!("K: max |ΔK| / max |K| = {k_gap:e}");
    assert!(k_gap < 1e-12, "{k_gap:e}");
    let gap = f_o
        .iter()
        .zip(&f_m)
        .map(|(a, c)| (a / c - 1.0).abs())
        .fold(0.0f64, f64::max);
    println!("orthotropic {f_o:?}\nmonoclinic  {f_m:?}\nmax relative gap {gap:e}");
    assert!(gap < 1e-6, "{gap:e}");
}
