//! Point masses on the FE blade, lumped on the nodes of their section consistently with a rigid
//! section (docs/design.md, "The lofted FE blade").
//!
//! # The rule (an RBE3-like weighted rigid-body map)
//!
//! A point mass m at span fraction s, on the chord line at its chordwise offset d from the
//! reference axis (section frame (y, z) = (d, 0), turned by the twist at s), with rotary
//! inertia J about a spanwise axis through it, is attached to the 8 nodes of the brick that
//! contains it (the brick of the span layer holding X = e₁ + s l whose section quad contains
//! the point; the nearest quad centroid if none does). Its six rigid-body motions
//! q = (u_p, θ_p) are the weighted least-squares fit to the nodes' translations u_i,
//! min Σ w_i |u_i − u_p − θ_p × r_i|², r_i = x_i − x_p, with equal weights:
//! q = G u, G = A⁻¹ (B_1ᵀ … B_8ᵀ), B_i = (I, −\[r_i\]×), A = Σ B_iᵀ B_i. The nodes then carry
//! M_nodes = Gᵀ M_p G with M_p = diag(m, m, m, J, 0, 0) (axes X, Y, Z at the point). Because
//! G B = I for the stacked B of a rigid motion, every rigid motion of the brick sees exactly
//! the point's inertia: the total mass, the first moments m x_p and the rotary inertia
//! J + m |r|² about any axis are exact (tests/lofted.rs). The coupled nodes are those of one
//! brick, so the block lies in the assembler's pattern and the sparsity is unchanged.
//!
//! Rotating: the centrifugal load is the point's m Ω² P (x_p − p) (P the projector normal to
//! the spin axis through p) taken to the nodes by Gᵀ, the spin softening and the Coriolis
//! matrix are Gᵀ diag(m P, 0) G and Gᵀ diag(2Ω m \[n×\], 0) G: the translational terms of a
//! rigid point; the point's own rotary inertia enters M only (its gyroscopic terms are
//! neglected, as the beam model neglects them).

use faer::sparse::SparseColMat;
use fe_core::dofs::DofMap;
use fe_mesh::BladeMesh;
use nalgebra::{Matrix3, Matrix6, SMatrix};

use crate::blade::BladeDescription;
use crate::error::{BladeFeError, Result};

/// One point mass coupled to the nodes of its brick.
#[derive(Debug, Clone, PartialEq)]
pub struct PointMassCoupling {
    /// The 8 nodes the mass is attached to.
    pub nodes: [usize; 8],
    /// Where the mass is, global frame, m.
    pub position: [f64; 3],
    /// Mass m, kg.
    pub mass_kg: f64,
    /// Rotary inertia J about the spanwise axis through the mass, kg m².
    pub rotary_inertia_kg_m2: f64,
    /// G: the point's (u, θ) from the nodes' translations (6 × 24, node-major x, y, z).
    pub g: SMatrix<f64, 6, 24>,
}

fn skew(r: [f64; 3]) -> Matrix3<f64> {
    Matrix3::new(0.0, -r[2], r[1], r[2], 0.0, -r[0], -r[1], r[0], 0.0)
}

impl PointMassCoupling {
    /// The coupling of a mass at `position` to `nodes` (module docs); error naming the point
    /// mass when the nodes cannot determine a rigid motion (A singular).
    pub fn new(
        mesh: &fe_mesh::Mesh,
        nodes: [usize; 8],
        position: [f64; 3],
        mass_kg: f64,
        rotary_inertia_kg_m2: f64,
        index: usize,
    ) -> Result<Self> {
        let mut a = Matrix6::<f64>::zeros();
        let mut bt = SMatrix::<f64, 6, 24>::zeros();
        for (k, &n) in nodes.iter().enumerate() {
            let x = mesh.nodes[n];
            let r = [x[0] - position[0], x[1] - position[1], x[2] - position[2]];
            let mut b = SMatrix::<f64, 3, 6>::zeros();
            b.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&Matrix3::identity());
            b.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-skew(r)));
            a += b.transpose() * b;
            bt.fixed_view_mut::<6, 3>(0, 3 * k)
                .copy_from(&b.transpose());
        }
        let inv = a.try_inverse().ok_or_else(|| {
            BladeFeError::invalid(
                format!("point_masses[{index}]"),
                format!("{position:?}"),
                "a position whose brick determines a rigid motion",
            )
        })?;
        Ok(Self {
            nodes,
            position,
            mass_kg,
            rotary_inertia_kg_m2,
            g: inv * bt,
        })
    }

    /// Gᵀ D G for a 6 × 6 point matrix D (24 × 24 on the nodes' translations).
    pub fn nodal(&self, d: &Matrix6<f64>) -> SMatrix<f64, 24, 24> {
        self.g.transpose() * d * self.g
    }

    /// The point's mass matrix M_p = diag(m, m, m, J, 0, 0).
    pub fn point_mass_matrix(&self) -> Matrix6<f64> {
        let m = self.mass_kg;
        Matrix6::from_diagonal(&nalgebra::Vector6::new(
            m,
            m,
            m,
            self.rotary_inertia_kg_m2,
            0.0,
            0.0,
        ))
    }

    /// A translational 3 × 3 point matrix `t` (times m) as the 6 × 6 diag(m t, 0).
    pub fn translational(&self, t: &Matrix3<f64>) -> Matrix6<f64> {
        let mut d = Matrix6::zeros();
        d.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(t * self.mass_kg));
        d
    }

    /// Adds Gᵀ D G to `matrix` (on the equations of `dofs`; clamped DOFs dropped). Every pair
    /// of the brick's DOFs is in the assembler's pattern.
    pub fn add_to(
        &self,
        matrix: &mut SparseColMat<usize, f64>,
        dofs: &DofMap,
        d: &Matrix6<f64>,
    ) -> Result<()> {
        let block = self.nodal(d);
        let eq: Vec<Option<usize>> = (0..24)
            .map(|i| dofs.equation(self.nodes[i / 3], i % 3))
            .collect();
        let (col_ptr, row_idx) = {
            let s = matrix.symbolic();
            (s.col_ptr().to_vec(), s.row_idx().to_vec())
        };
        let values = matrix.val_mut();
        for j in 0..24 {
            let Some(cj) = eq[j] else { continue };
            let rows = &row_idx[col_ptr[cj]..col_ptr[cj + 1]];
            for i in 0..24 {
                let Some(ri) = eq[i] else { continue };
                let at = rows.binary_search(&ri).map_err(|_| {
                    BladeFeError::invalid(
                        "point mass coupling",
                        format!("equations ({ri}, {cj})"),
                        "a pair of DOFs of one brick, in the matrix pattern",
                    )
                })?;
                values[col_ptr[cj] + at] += block[(i, j)];
            }
        }
        Ok(())
    }

    /// The mass as the `.inp` deck writes it ([`fe_mesh::inp_point_mass`]): T = the first
    /// three rows of G, R = its fourth (θ_x), so the deck's m TᵀT + J RᵀR is this coupling's
    /// Gᵀ M_p G exactly.
    pub fn inp_point_mass(&self) -> fe_mesh::inp_point_mass::InpPointMass {
        let row = |i: usize| -> [f64; 24] { std::array::from_fn(|j| self.g[(i, j)]) };
        fe_mesh::inp_point_mass::InpPointMass {
            position: self.position,
            mass_kg: self.mass_kg,
            rotary_inertia_kg_m2: self.rotary_inertia_kg_m2,
            nodes: self.nodes,
            translation: [row(0), row(1), row(2)],
            rotation_x: row(3),
        }
    }

    /// Adds Gᵀ f to the load `load` (free equations) for a point force `f` (and no moment).
    pub fn add_force(&self, load: &mut [f64], dofs: &DofMap, f: [f64; 3]) {
        let mut q = nalgebra::Vector6::zeros();
        q[0] = f[0];
        q[1] = f[1];
        q[2] = f[2];
        let nodal = self.g.transpose() * q;
        for i in 0..24 {
            if let Some(e) = dofs.equation(self.nodes[i / 3], i % 3) {
                load[e] += nodal[i];
            }
        }
    }
}

/// The brick containing the section point `(y, z)` (section frame) in span layer `p`: the quad
/// whose lower-plane corners contain it, else the nearest by centroid.
fn containing_element(mesh: &BladeMesh, p: usize, y: f64, z: f64) -> usize {
    let nq = mesh.section.quads.len();
    let mut best = (f64::INFINITY, p * nq);
    for e in p * nq..(p + 1) * nq {
        let c: Vec<[f64; 2]> = (0..4)
            .map(|k| mesh.section_coordinates(mesh.mesh.elements[e][k]))
            .collect();
        let inside = (0..4).all(|k| {
            let (a, b) = (c[k], c[(k + 1) % 4]);
            (b[0] - a[0]) * (z - a[1]) - (b[1] - a[1]) * (y - a[0]) >= 0.0
        });
        if inside {
            return e;
        }
        let (cy, cz) = (
            c.iter().map(|q| q[0]).sum::<f64>() / 4.0,
            c.iter().map(|q| q[1]).sum::<f64>() / 4.0,
        );
        let d = (cy - y).hypot(cz - z);
        if d < best.0 {
            best = (d, e);
        }
    }
    best.1
}

/// The couplings of every point mass of `blade` on `mesh` (module docs).
pub fn couple_point_masses(
    blade: &BladeDescription,
    mesh: &BladeMesh,
) -> Result<Vec<PointMassCoupling>> {
    let st = &blade.stations;
    let xs = &mesh.span_stations;
    let layers = xs.len() - 1;
    st.point_masses
        .iter()
        .enumerate()
        .map(|(i, pm)| {
            let x = blade.root_offset_m + pm.span_fraction * blade.length_m;
            let p = (0..layers).find(|&p| x <= xs[p + 1]).unwrap_or(layers - 1);
            let theta = st.twist_deg_at(pm.span_fraction).to_radians();
            let (y, z) = (pm.chordwise_offset_m, 0.0);
            let e = containing_element(mesh, p, y, z);
            let (s, c) = theta.sin_cos();
            let position = [x, y * c - z * s, y * s + z * c];
            PointMassCoupling::new(
                &mesh.mesh,
                mesh.mesh.elements[e],
                position,
                pm.mass_kg,
                pm.rotary_inertia_kg_m2,
                i,
            )
        })
        .collect()
}
