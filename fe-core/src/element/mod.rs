//! Hexahedral solid elements: the common integration-point representation and the
//! [`ElementKind`] dispatch. One sub-module per element type.
//!
//! Every element is represented by its integration points, each carrying the (effective)
//! strain operator B̂ (6×24, ε = B̂ u), the compatible shape-function gradients ∇N_a and the
//! volume it represents (w_g det J_g). Then
//! * stiffness K = Σ_g B̂_gᵀ D B̂_g V_g (+ hourglass stiffness for C3D8R),
//! * stresses σ_g = D B̂_g u,
//! * stress (geometric) stiffness K_σ = Σ_g G_gᵀ S(σ_g) G_g V_g (see `rotating`).
//!
//! The prestress iterations need only σ_g, ∇N_a and V_g; [`stress`] evaluates them from the
//! displacement gradients without forming B̂.

pub mod c3d8;
pub mod c3d8i;
pub mod c3d8r;
pub mod mass;
pub mod stress;

use nalgebra::SMatrix;

use crate::error::FeError;
use crate::hex8::{ElementCoords, ElementMatrix, Gradients};
use crate::material::ElementMaterial;

pub use c3d8r::{HourglassControl, HourglassForm, HourglassModulus};
pub use mass::MassKind;
pub use stress::{PointGradients, PointStresses};

/// One integration point of an element.
#[derive(Debug, Clone, PartialEq)]
pub struct IntegrationPoint {
    /// Natural coordinates (ξ, η, ζ).
    pub natural: [f64; 3],
    /// Effective strain operator B̂ (6×24), Voigt order of [`crate::material`].
    pub b: SMatrix<f64, 6, 24>,
    /// Compatible shape-function gradients, column a = ∇N_a.
    pub gradients: Gradients,
    /// The volume represented by the point, w_g det J_g (m³).
    pub volume: f64,
}

/// The element formulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ElementKind {
    /// Full 2×2×2 Gauss integration.
    C3D8,
    /// Uniform strain (one point, Flanagan-Belytschko) with hourglass control: the
    /// stiffness form or the physical stabilization ([`HourglassControl`]).
    C3D8R(HourglassControl),
    /// Incompatible modes (Wilson-Taylor, 9 modes, Taylor correction), condensed.
    C3D8I,
}

impl ElementKind {
    /// C3D8R with the default (Abaqus, stiffness-form 0.005 G) hourglass control.
    pub fn c3d8r() -> Self {
        ElementKind::C3D8R(HourglassControl::default())
    }

    /// C3D8R with the physical stabilization from the material matrix
    /// ([`HourglassControl::physical`]).
    pub fn c3d8r_physical() -> Self {
        ElementKind::C3D8R(HourglassControl::physical())
    }

    /// Abaqus' name of the element type.
    pub fn name(&self) -> &'static str {
        match self {
            ElementKind::C3D8 => "C3D8",
            ElementKind::C3D8R(_) => "C3D8R",
            ElementKind::C3D8I => "C3D8I",
        }
    }

    /// Checks the parameters of the formulation.
    pub fn validate(&self) -> Result<(), FeError> {
        match self {
            ElementKind::C3D8R(h) => h.validate(),
            _ => Ok(()),
        }
    }

    /// The integration points of element `element` (index used in error messages).
    pub fn integration_points(
        &self,
        element: usize,
        coords: &ElementCoords,
        material: &ElementMaterial,
    ) -> Result<Vec<IntegrationPoint>, FeError> {
        match self {
            ElementKind::C3D8 => c3d8::integration_points(element, coords),
            ElementKind::C3D8R(_) => c3d8r::integration_points(element, coords),
            ElementKind::C3D8I => c3d8i::integration_points(element, coords, &material.d),
        }
    }

    /// The element stiffness matrix (24×24, node-major DOFs), symmetric.
    pub fn stiffness(
        &self,
        element: usize,
        coords: &ElementCoords,
        material: &ElementMaterial,
    ) -> Result<ElementMatrix, FeError> {
        let points = self.integration_points(element, coords, material)?;
        let mut k = ElementMatrix::zeros();
        for p in &points {
            let db = material.d * p.b * p.volume;
            k += p.b.transpose() * db;
        }
        if let ElementKind::C3D8R(control) = self
            && control.scaling > 0.0
        {
            let p = &points[0];
            k += match control.form {
                HourglassForm::Stiffness => {
                    c3d8r::hourglass_stiffness(coords, &p.gradients, p.volume, material, control)
                }
                HourglassForm::Physical => c3d8r::physical_hourglass_stiffness(
                    element,
                    coords,
                    p.volume,
                    material,
                    control.scaling,
                )?,
            };
        }
        Ok((k + k.transpose()) * 0.5)
    }
}
