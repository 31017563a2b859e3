//! The assembler's sparsity pattern, stored as a node graph, against the pattern counted
//! straight from the mesh's connectivity.

use std::collections::BTreeSet;

use fe_core::assembly::Assembler;
use fe_core::dofs::DofMap;
use fe_core::element::ElementKind;
use fe_core::material::{Isotropic, Material};
use fe_mesh::Mesh;

// Reference: every pair of free nodes sharing a brick couples their 3 × 3 equations. The
// pattern's written-out rows, its count and the assembled K's pattern must be that set,
// column by column in ascending rows; `matches` recognises K's pattern and refuses another.
#[test]
fn the_node_graph_pattern_is_the_connectivity_pattern() {
    let mesh = Mesh::block([0.0, 0.0, 0.0], [3.0, 1.0, 0.5], [4, 2, 2], "iso");
    let dofs = DofMap::from_mesh(&mesh, &["x_min"]).expect("dofs");
    let material = Material::Isotropic(Isotropic::new(70e9, 0.3, 2700.0).expect("material"));
    let asm = Assembler::new(&mesh, &[material], ElementKind::C3D8I, dofs).expect("assembler");
    let dofs = asm.dofs();
    let mut coupled = BTreeSet::new();
    for element in &mesh.elements {
        for &a in element {
            for &b in element {
                for (ca, cb) in (0..3).flat_map(|ca| (0..3).map(move |cb| (ca, cb))) {
                    if let (Some(row), Some(col)) = (dofs.equation(a, ca), dofs.equation(b, cb)) {
                        coupled.insert((col, row));
                    }
                }
            }
        }
    }
    let pattern = asm.pattern();
    assert_eq!(pattern.nnz(), coupled.len());
    let expected_rows: Vec<usize> = coupled.iter().map(|&(_, row)| row).collect();
    assert_eq!(pattern.to_row_idx(), expected_rows);
    let n = dofs.n_equations();
    for j in 0..n {
        let count = coupled.range((j, 0)..(j + 1, 0)).count();
        assert_eq!(
            pattern.col_ptr()[j + 1] - pattern.col_ptr()[j],
            count,
            "column {j}"
        );
    }
    let k = asm.assemble_stiffness().expect("K");
    assert_eq!(k.symbolic().row_idx(), expected_rows.as_slice());
    assert!(pattern.matches(k.symbolic()));
    let diagonal = faer::sparse::SparseColMat::<usize, f64>::try_new_from_triplets(
        n,
        n,
        &(0..n)
            .map(|i| faer::sparse::Triplet::new(i, i, 1.0))
            .collect::<Vec<_>>(),
    )
    .expect("diagonal");
    assert!(!pattern.matches(diagonal.symbolic()));
}
