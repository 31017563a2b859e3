//! Parallel, deterministic assembly of element matrices into one precomputed CSC pattern.
//!
//! The pattern holds the FULL symmetric structure (both triangles) over the free equations of
//! a [`DofMap`]: column j (node J, component c) has the rows of all 3 components of every free
//! node that shares an element with J, sorted. It is computed once; K, M, K_σ, M_Ω and G all
//! use it, so adding two matrices is adding their value arrays.
//!
//! Element matrices are computed in parallel (rayon) in fixed-size chunks and scattered into
//! the values in element order by one thread, so the floating-point sums, and hence the bits
//! of the result, do not depend on the number of threads.

use std::sync::Arc;

use faer::sparse::{SparseColMat, SymbolicSparseColMat, SymbolicSparseColMatRef};
use fe_mesh::Mesh;
use nalgebra::SVector;
use rayon::prelude::*;

use crate::dofs::DofMap;
use crate::element::{ElementKind, MassKind, mass::scalar_mass};
use crate::error::FeError;
use crate::hex8::{ElementCoords, ElementMatrix, expand_scalar};
use crate::material::{ElementMaterial, Material, validate_frame};

/// Elements per parallel chunk (bounds the memory of element matrices in flight).
const CHUNK: usize = 4096;

/// The CSC sparsity pattern shared by all matrices of one model (full symmetric pattern).
///
/// Stored as the node graph, not as row indices: the rows of equation column j are the
/// equations of the free nodes sharing an element with j's node, in node order, so the
/// column pointers, the node adjacency and the DOF map determine them. The row indices are
/// written out only where a matrix needs its own ([`Self::to_sparse`]): at the paper's mesh
/// they are 0.55 GB, against 0.08 GB for the adjacency (one entry per node pair, where the
/// rows hold nine) and the DOF map together.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SparsityPattern {
    n: usize,
    nnz: usize,
    col_ptr: Vec<usize>,
    /// Free neighbour nodes of each node, sorted: `adjacency[adj_ptr[J]..adj_ptr[J+1]]`.
    adj_ptr: Vec<usize>,
    adjacency: Vec<usize>,
    dofs: DofMap,
}

impl SparsityPattern {
    /// The pattern of `mesh` over the equations of `dofs` (a copy of which it keeps).
    pub fn new(mesh: &Mesh, dofs: &DofMap) -> Self {
        Self::with_dofs(mesh, dofs.clone())
    }

    /// [`Self::new`], taking the DOF map.
    fn with_dofs(mesh: &Mesh, dofs: DofMap) -> Self {
        let n_nodes = mesh.n_nodes();
        let mut neighbours: Vec<Vec<usize>> = vec![Vec::new(); n_nodes];
        for el in &mesh.elements {
            for &a in el {
                if dofs.is_clamped(a) {
                    continue;
                }
                for &b in el {
                    if !dofs.is_clamped(b) {
                        neighbours[a].push(b);
                    }
                }
            }
        }
        let mut adj_ptr = Vec::with_capacity(n_nodes + 1);
        let mut adjacency = Vec::new();
        adj_ptr.push(0);
        for list in neighbours.iter_mut() {
            list.sort_unstable();
            list.dedup();
            adjacency.extend_from_slice(list);
            adj_ptr.push(adjacency.len());
        }
        let n = dofs.n_equations();
        let mut pattern = Self {
            n,
            nnz: 0,
            col_ptr: Vec::with_capacity(n + 1),
            adj_ptr,
            adjacency,
            dofs,
        };
        pattern.col_ptr.push(0);
        for j in 0..n {
            let rows = pattern.rows_of_col(j).count();
            pattern.nnz += rows;
            pattern.col_ptr.push(pattern.nnz);
        }
        pattern
    }

    /// The rows of column `j`, ascending: every equation of the free nodes adjacent to the
    /// node of equation j.
    fn rows_of_col(&self, j: usize) -> impl Iterator<Item = usize> + '_ {
        let (node, _) = self.dofs.node_dof(j);
        self.adjacency[self.adj_ptr[node]..self.adj_ptr[node + 1]]
            .iter()
            .flat_map(move |&i| (0..3).filter_map(move |c| self.dofs.equation(i, c)))
    }

    /// Matrix dimension (number of equations).
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.nnz
    }

    /// The DOF map whose equations the pattern's rows and columns are.
    pub fn dofs(&self) -> &DofMap {
        &self.dofs
    }

    /// Column pointers.
    pub fn col_ptr(&self) -> &[usize] {
        &self.col_ptr
    }

    /// The row indices, written out (sorted within each column; [`Self::nnz`] of them).
    pub fn to_row_idx(&self) -> Vec<usize> {
        let mut row_idx = Vec::with_capacity(self.nnz);
        for j in 0..self.n {
            row_idx.extend(self.rows_of_col(j));
        }
        row_idx
    }

    /// Whether `a` is an n × n compact pattern with exactly these columns and rows.
    pub fn matches(&self, a: SymbolicSparseColMatRef<'_, usize>) -> bool {
        a.nrows() == self.n
            && a.ncols() == self.n
            && a.col_nnz().is_none()
            && a.col_ptr() == self.col_ptr.as_slice()
            && (0..self.n).all(|j| {
                self.rows_of_col(j)
                    .eq(a.row_idx()[self.col_ptr[j]..self.col_ptr[j + 1]]
                        .iter()
                        .copied())
            })
    }

    /// A faer matrix with this pattern and the given values (length [`Self::nnz`]).
    pub fn to_sparse(&self, values: Vec<f64>) -> Result<SparseColMat<usize, f64>, FeError> {
        if values.len() != self.nnz() {
            return Err(FeError::LengthMismatch {
                field: "sparse values",
                found: values.len(),
                expected: self.nnz(),
            });
        }
        let sym = SymbolicSparseColMat::new_checked(
            self.n,
            self.n,
            self.col_ptr.clone(),
            None,
            self.to_row_idx(),
        );
        Ok(SparseColMat::new(sym, values))
    }

    /// Adds the element matrix `ke` of an element with nodes `nodes` into `values`.
    pub fn scatter(&self, nodes: &[usize; 8], ke: &ElementMatrix, values: &mut [f64]) {
        let dofs = &self.dofs;
        for (a, &nj) in nodes.iter().enumerate() {
            if dofs.is_clamped(nj) {
                continue;
            }
            let adj = &self.adjacency[self.adj_ptr[nj]..self.adj_ptr[nj + 1]];
            for (b, &ni) in nodes.iter().enumerate() {
                if dofs.is_clamped(ni) {
                    continue;
                }
                // The pattern was built from the same connectivity: ni is in adj.
                let Ok(rank) = adj.binary_search(&ni) else {
                    continue;
                };
                for c in 0..3 {
                    let Some(col) = dofs.equation(nj, c) else {
                        continue;
                    };
                    let pos = self.col_ptr[col] + 3 * rank;
                    for r in 0..3 {
                        values[pos + r] += ke[(3 * b + r, 3 * a + c)];
                    }
                }
            }
        }
    }
}

/// The mesh an [`Assembler`] works on: borrowed for the assembler's lifetime, or shared
/// through an [`Arc`] so that a model can own its assembler and its mesh together (an
/// `Assembler<'static>` from [`Assembler::shared`]).
#[derive(Clone)]
enum MeshHandle<'m> {
    Borrowed(&'m Mesh),
    Shared(Arc<dyn AsRef<Mesh> + Send + Sync>),
}

impl std::fmt::Debug for MeshHandle<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let m: &Mesh = self;
        write!(
            f,
            "{} mesh of {} nodes, {} elements",
            match self {
                MeshHandle::Borrowed(_) => "borrowed",
                MeshHandle::Shared(_) => "shared",
            },
            m.n_nodes(),
            m.n_elements()
        )
    }
}

impl std::ops::Deref for MeshHandle<'_> {
    type Target = Mesh;
    fn deref(&self) -> &Mesh {
        match self {
            MeshHandle::Borrowed(m) => m,
            MeshHandle::Shared(m) => (**m).as_ref(),
        }
    }
}

/// A mesh with its materials, element formulation, DOF map and sparsity pattern: everything
/// needed to assemble the model's matrices.
#[derive(Debug, Clone)]
pub struct Assembler<'m> {
    mesh: MeshHandle<'m>,
    kind: ElementKind,
    /// With the DOF map it is built on ([`Self::dofs`]).
    pattern: SparsityPattern,
    materials: Vec<ElementMaterial>,
}

impl Assembler<'static> {
    /// As [`Assembler::new`], with the mesh shared instead of borrowed (any owner of a
    /// [`Mesh`], e.g. an `Arc<fe_mesh::BladeMesh>`), so that the assembler can live in a
    /// struct beside the mesh it assembles (a model built once and solved many times).
    pub fn shared(
        mesh: Arc<dyn AsRef<Mesh> + Send + Sync>,
        materials: &[Material],
        kind: ElementKind,
        dofs: DofMap,
    ) -> Result<Self, FeError> {
        Self::with_handle(MeshHandle::Shared(mesh), materials, kind, dofs)
    }
}

impl<'m> Assembler<'m> {
    /// Prepares assembly: `materials[k]` is the material named `mesh.material_names[k]`;
    /// the constitutive matrix of each element is rotated to global by its frame.
    pub fn new(
        mesh: &'m Mesh,
        materials: &[Material],
        kind: ElementKind,
        dofs: DofMap,
    ) -> Result<Self, FeError> {
        Self::with_handle(MeshHandle::Borrowed(mesh), materials, kind, dofs)
    }

    fn with_handle(
        handle: MeshHandle<'m>,
        materials: &[Material],
        kind: ElementKind,
        dofs: DofMap,
    ) -> Result<Self, FeError> {
        let mesh: &Mesh = &handle;
        kind.validate()?;
        let ne = mesh.n_elements();
        if mesh.element_material.len() != ne {
            return Err(FeError::InvalidMesh {
                field: "element_material",
                found: format!("length {}", mesh.element_material.len()),
                expected: format!("length {ne} (one per element)"),
            });
        }
        if mesh.element_frames.len() != ne {
            return Err(FeError::InvalidMesh {
                field: "element_frames",
                found: format!("length {}", mesh.element_frames.len()),
                expected: format!("length {ne} (one per element)"),
            });
        }
        if dofs.n_nodes() != mesh.n_nodes() {
            return Err(FeError::InvalidMesh {
                field: "dofs",
                found: format!("a DOF map of {} nodes", dofs.n_nodes()),
                expected: format!("{} nodes (the mesh)", mesh.n_nodes()),
            });
        }
        for (e, el) in mesh.elements.iter().enumerate() {
            if let Some(&bad) = el.iter().find(|&&n| n >= mesh.n_nodes()) {
                return Err(FeError::InvalidMesh {
                    field: "elements",
                    found: format!("element {e} has node {bad}"),
                    expected: format!("node indices < {}", mesh.n_nodes()),
                });
            }
        }
        for m in materials {
            m.validate()?;
        }
        let element_materials = (0..ne)
            .into_par_iter()
            .map(|e| {
                let k = mesh.element_material[e];
                let m = materials.get(k).ok_or_else(|| FeError::InvalidMesh {
                    field: "element_material",
                    found: format!("element {e} has material index {k}"),
                    expected: format!("an index < {} (the materials given)", materials.len()),
                })?;
                validate_frame(e, &mesh.element_frames[e])?;
                ElementMaterial::new(m, &mesh.element_frames[e])
            })
            .collect::<Result<Vec<_>, FeError>>()?;
        let pattern = SparsityPattern::with_dofs(mesh, dofs);
        Ok(Self {
            mesh: handle,
            kind,
            pattern,
            materials: element_materials,
        })
    }

    /// The mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The element formulation.
    pub fn kind(&self) -> ElementKind {
        self.kind
    }

    /// The DOF map.
    pub fn dofs(&self) -> &DofMap {
        self.pattern.dofs()
    }

    /// The shared sparsity pattern.
    pub fn pattern(&self) -> &SparsityPattern {
        &self.pattern
    }

    /// The material of element `e` in the global frame.
    pub fn element_material(&self, e: usize) -> &ElementMaterial {
        &self.materials[e]
    }

    /// Node coordinates of element `e`.
    pub fn element_coords(&self, e: usize) -> ElementCoords {
        let el = &self.mesh.elements[e];
        std::array::from_fn(|a| self.mesh.nodes[el[a]])
    }

    /// Assembles any per-element 24×24 matrix `element_matrix(e)` into the shared pattern
    /// (values only).
    pub fn assemble_values<F>(&self, element_matrix: F) -> Result<Vec<f64>, FeError>
    where
        F: Fn(usize) -> Result<ElementMatrix, FeError> + Sync,
    {
        let ne = self.mesh.n_elements();
        let mut values = vec![0.0; self.pattern.nnz()];
        let mut start = 0;
        while start < ne {
            let end = (start + CHUNK).min(ne);
            let mats = (start..end)
                .into_par_iter()
                .map(&element_matrix)
                .collect::<Result<Vec<_>, FeError>>()?;
            for (e, ke) in (start..end).zip(mats.iter()) {
                self.pattern
                    .scatter(&self.mesh.elements[e], ke, &mut values);
            }
            start = end;
        }
        Ok(values)
    }

    /// Assembles any per-element matrix into a faer sparse matrix with the shared pattern.
    pub fn assemble<F>(&self, element_matrix: F) -> Result<SparseColMat<usize, f64>, FeError>
    where
        F: Fn(usize) -> Result<ElementMatrix, FeError> + Sync,
    {
        self.pattern
            .to_sparse(self.assemble_values(element_matrix)?)
    }

    /// Assembles any per-element 24-vector into an equation vector (clamped DOFs dropped),
    /// deterministically (element order).
    pub fn assemble_vector<F>(&self, element_vector: F) -> Result<Vec<f64>, FeError>
    where
        F: Fn(usize) -> Result<SVector<f64, 24>, FeError> + Sync,
    {
        let ne = self.mesh.n_elements();
        let mut out = vec![0.0; self.dofs().n_equations()];
        let mut start = 0;
        while start < ne {
            let end = (start + CHUNK).min(ne);
            let vecs = (start..end)
                .into_par_iter()
                .map(&element_vector)
                .collect::<Result<Vec<_>, FeError>>()?;
            for (e, fe) in (start..end).zip(vecs.iter()) {
                for (a, &node) in self.mesh.elements[e].iter().enumerate() {
                    for c in 0..3 {
                        if let Some(eq) = self.dofs().equation(node, c) {
                            out[eq] += fe[3 * a + c];
                        }
                    }
                }
            }
            start = end;
        }
        Ok(out)
    }

    /// The element stiffness of element `e`.
    pub fn element_stiffness(&self, e: usize) -> Result<ElementMatrix, FeError> {
        self.kind
            .stiffness(e, &self.element_coords(e), &self.materials[e])
    }

    /// The element mass of element `e` (m ⊗ I₃).
    pub fn element_mass(&self, e: usize, kind: MassKind) -> Result<ElementMatrix, FeError> {
        let m = scalar_mass(e, &self.element_coords(e), self.materials[e].density, kind)?;
        Ok(expand_scalar(&m, &nalgebra::Matrix3::identity()))
    }

    /// The global stiffness matrix K over the free equations.
    pub fn assemble_stiffness(&self) -> Result<SparseColMat<usize, f64>, FeError> {
        self.assemble(|e| self.element_stiffness(e))
    }

    /// The global mass matrix M over the free equations.
    pub fn assemble_mass(&self, kind: MassKind) -> Result<SparseColMat<usize, f64>, FeError> {
        self.assemble(|e| self.element_mass(e, kind))
    }
}

/// y = A x for a CSC matrix (full pattern stored).
pub fn mat_vec(a: &SparseColMat<usize, f64>, x: &[f64]) -> Result<Vec<f64>, FeError> {
    let (sym, val) = a.parts();
    if x.len() != sym.ncols() {
        return Err(FeError::LengthMismatch {
            field: "x",
            found: x.len(),
            expected: sym.ncols(),
        });
    }
    let mut y = vec![0.0; sym.nrows()];
    let cp = sym.col_ptr();
    let ri = sym.row_idx();
    for j in 0..sym.ncols() {
        let xj = x[j];
        for p in cp[j]..cp[j + 1] {
            y[ri[p]] += val[p] * xj;
        }
    }
    Ok(y)
}
