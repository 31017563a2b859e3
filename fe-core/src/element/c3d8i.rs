//! C3D8I: the trilinear brick enhanced by the 9 incompatible modes of Wilson, Taylor, Doherty &
//! Ghaboussi (1973), P_k = 1 − ξ_k² (k = 1, 2, 3) for each displacement component, with the
//! Taylor, Beresford & Wilson (1976) correction, 2×2×2 Gauss integration and static
//! condensation of the 9 internal parameters α.
//!
//! Taylor correction: the incompatible-mode gradients are evaluated with the centre Jacobian,
//! G_k = (det J₀ / det J) J₀⁻¹ ∂P_k/∂ξ, so that ∫ G_k dV = det J₀ J₀⁻¹ Σ_g ∂P_k/∂ξ(ξ_g) = 0 and
//! a constant stress does no work on the modes: the element passes the patch test on
//! distorted meshes.
//!
//! Condensation: with K_uu, K_uα, K_αα from 2×2×2 Gauss, K = K_uu − K_uα K_αα⁻¹ K_αu. It is
//! formed as K = Σ_g B̂_gᵀ D B̂_g det J_g with the effective strain operator
//! B̂_g = B_g − B_α,g K_αα⁻¹ K_αu (identical algebraically), which also recovers the strains
//! and stresses at the Gauss points including the incompatible modes.

use nalgebra::{SMatrix, SVector, Vector6};

use super::stress::{PointGradients, small_strain};
use crate::element::IntegrationPoint;
use crate::error::FeError;
use crate::hex8::{ElementCoords, gauss_2x2x2, gradients, jacobian, strain_displacement};
use crate::material::ConstitutiveMatrix;

/// The 6×9 strain operator of the incompatible modes at natural point `p` (α index 3k + i:
/// mode k, displacement component i), with the Taylor correction.
fn incompatible_strain(
    jinv0: &nalgebra::Matrix3<f64>,
    ratio: f64,
    p: [f64; 3],
) -> SMatrix<f64, 6, 9> {
    let mut out = SMatrix::<f64, 6, 9>::zeros();
    for k in 0..3 {
        let mut dp = nalgebra::Vector3::zeros();
        dp[k] = -2.0 * p[k];
        let g = jinv0 * dp * ratio;
        let (dx, dy, dz) = (g[0], g[1], g[2]);
        let c = 3 * k;
        out[(0, c)] = dx;
        out[(1, c + 1)] = dy;
        out[(2, c + 2)] = dz;
        out[(3, c)] = dy;
        out[(3, c + 1)] = dx;
        out[(4, c)] = dz;
        out[(4, c + 2)] = dx;
        out[(5, c + 1)] = dz;
        out[(5, c + 2)] = dy;
    }
    out
}

/// The centre Jacobian's inverse J₀⁻¹ and det J₀ of the Taylor correction; error if
/// det J₀ ≤ 0.
fn centre_jacobian(
    element: usize,
    coords: &ElementCoords,
) -> Result<(nalgebra::Matrix3<f64>, f64), FeError> {
    let j0 = jacobian(coords, [0.0; 3]);
    let det0 = j0.determinant();
    let inverted = FeError::NonPositiveJacobian {
        element,
        det_j: det0,
        point: [0.0; 3],
    };
    if !(det0.is_finite() && det0 > 0.0) {
        return Err(inverted);
    }
    let jinv0 = j0.try_inverse().ok_or(inverted)?;
    Ok((jinv0, det0))
}

/// The Cholesky factor of K_αα, or the named error when it is singular.
fn alpha_stiffness_factor(
    element: usize,
    kaa: SMatrix<f64, 9, 9>,
) -> Result<nalgebra::Cholesky<f64, nalgebra::Const<9>>, FeError> {
    kaa.cholesky().ok_or(FeError::NotPositiveDefinite {
        matrix: "C3D8I K_alpha_alpha",
        reason: format!("element {element}: incompatible-mode stiffness is singular"),
    })
}

/// The 8 Gauss points of C3D8I with effective (condensed) strain operators B̂ and volume
/// weights; the compatible gradients are kept for the stress stiffness.
pub fn integration_points(
    element: usize,
    coords: &ElementCoords,
    d: &ConstitutiveMatrix,
) -> Result<Vec<IntegrationPoint>, FeError> {
    let (jinv0, det0) = centre_jacobian(element, coords)?;
    // Row ↔ column convention: J[i][j] = ∂x_j/∂ξ_i, so ∇ = J⁻¹ ∂/∂ξ.
    let mut points = Vec::with_capacity(8);
    let mut ba_all = Vec::with_capacity(8);
    let mut kaa = SMatrix::<f64, 9, 9>::zeros();
    let mut kau = SMatrix::<f64, 9, 24>::zeros();
    for p in gauss_2x2x2() {
        let (g, det) = gradients(element, coords, p)?;
        let b = strain_displacement(&g);
        let ba = incompatible_strain(&jinv0, det0 / det, p);
        let dba = d * ba * det;
        kaa += ba.transpose() * dba;
        kau += dba.transpose() * b;
        points.push(IntegrationPoint {
            natural: p,
            b,
            gradients: g,
            volume: det,
        });
        ba_all.push(ba);
    }
    let x = alpha_stiffness_factor(element, kaa)?.solve(&kau); // K_αα⁻¹ K_αu, 9×24
    for (pt, ba) in points.iter_mut().zip(ba_all.iter()) {
        pt.b -= ba * x;
    }
    Ok(points)
}

/// The condensed strains ε_g = B̂_g u_e at the 8 Gauss points for element displacements `ue`
/// (into `strains`), without forming B̂ ([`super::stress`]): α = K_αα⁻¹ Σ_g B_α,gᵀ D (B_g u_e)
/// V_g, ε_g = B_g u_e − B_α,g α. Returns the points' gradients and volumes.
pub(super) fn point_strains(
    element: usize,
    coords: &ElementCoords,
    d: &ConstitutiveMatrix,
    ue: &SVector<f64, 24>,
    strains: &mut [Vector6<f64>; 8],
) -> Result<PointGradients, FeError> {
    let (jinv0, det0) = centre_jacobian(element, coords)?;
    // the compatible gradients at the 8 Gauss points, as C3D8's
    let geometry = super::ElementKind::C3D8.point_gradients(element, coords)?;
    let mut ba_all = [SMatrix::<f64, 6, 9>::zeros(); 8];
    let mut kaa = SMatrix::<f64, 9, 9>::zeros();
    let mut kau_u = SVector::<f64, 9>::zeros();
    let points = gauss_2x2x2();
    for (k, (g, &det)) in geometry
        .gradients()
        .iter()
        .zip(geometry.volumes())
        .enumerate()
    {
        let ba = incompatible_strain(&jinv0, det0 / det, points[k]);
        let dba = d * ba * det;
        kaa += ba.transpose() * dba;
        strains[k] = small_strain(g, ue);
        kau_u += dba.transpose() * strains[k];
        ba_all[k] = ba;
    }
    let alpha = alpha_stiffness_factor(element, kaa)?.solve(&kau_u);
    for (eps, ba) in strains.iter_mut().zip(&ba_all) {
        *eps -= ba * alpha;
    }
    Ok(geometry)
}
