//! C3D8R: the uniform-strain reduced-integration brick of Flanagan & Belytschko (1981) with
//! hourglass control of one of two forms ([`HourglassForm`]): the stiffness form of Abaqus and
//! CalculiX, or a physical stabilization derived from the element's material matrix.
//!
//! * Mean gradients (FB eq. 15-16): b̄_a = (1/V) ∫_V ∇N_a dV, integrated exactly (the
//!   integrand is at most cubic per natural coordinate, so the 2×2×2 rule is exact);
//!   V = ∫ dV. The uniform strain is ε = B̄ u and K_strain = V B̄ᵀ D B̄ (one point).
//! * Hourglass base vectors h_α (nodal values of ηζ, ξζ, ξη, ξηζ; FB's Γ vectors) are
//!   orthogonalized against the linear field (FB eq. 32): γ_α = h_α − Σ_i (h_α · x_i) b̄_i,
//!   so γ_α · x_j = 0 and γ_α · 1 = 0 and linear fields (patch test) feel no hourglass force.
//! * Hourglass stiffness K_hg = k Σ_α γ_α γ_αᵀ ⊗ I₃ with
//!   k = s · M · Σ_{a,i} b_ai² / V, b = V b̄ = ∫ ∇N dV (FB's volume-derivative vectors), where
//!   M is the modulus and s the scaling of [`HourglassControl`].
//!
//! # The default scaling and its source
//! * CalculiX (`shape8hr.f` and `hgstiffness.f`, O.-E. Bernhardi's implementation of FB
//!   1981; read in its source): exactly this form with unnormalized γ (entries of h are ±1),
//!   `a = 0.0005 · Σ b_ai² / V` and `k = E · a` with E = `elas(1)`, Young's modulus for an
//!   isotropic material. Its source comments "in ABAQUS, a 0.005 is used as default value".
//!   (Its γ loop re-initializes γ for each coordinate direction, so only the z term of the
//!   orthogonalization survives; we implement FB's full orthogonalization.)
//! * Abaqus/Standard: the hourglass stiffness of the total-stiffness method is given by the
//!   factors `r_F G` (`*HOURGLASS STIFFNESS`, Abaqus Analysis User's Guide "Section
//!   controls"), i.e. it scales the initial shear modulus G; the default factor 0.005 is the
//!   value quoted by CalculiX. The length measure Abaqus pairs with it
//!   is not published in the pages read; we use FB's/CalculiX's Σ b²/V.
//!
//! [`HourglassControl::default`] is therefore s = 0.005 on G ("Abaqus");
//! [`HourglassControl::calculix`] is s = 0.0005 on E. For ν = 0.3 the CalculiX value is
//! 0.0005 · 2.6 G = 0.0013 G, about a quarter of the default. Both are configurable.
//!
//! # The physical stabilization ([`HourglassForm::Physical`])
//! The stiffness form knows only one modulus and the element size: on a thin shell (2 mm over
//! 0.3 m elements) it is far too stiff in bending and twist. The physical form takes the
//! hourglass energy from the strain field of the hourglass displacements, with the element's
//! full (rotated, orthotropic) D, in the manner of Puso (2000, "A highly efficient enhanced
//! assumed strain physically stabilized hexahedral element", IJNME 49: 1029-1064) and of
//! Belytschko & Bindeman (1993, "Assumed strain stabilization of the eight node hexahedral
//! element", CMAME 105: 225-260), whose ASQBI is its isotropic counterpart:
//!
//! * corotational coordinates ξ̂_k(x) = ∇ξ_k(0) · (x − x(0)), linear in x (∇ξ_k(0) the
//!   columns of J₀⁻¹, J₀ the centre Jacobian; ξ̂ = ξ on a parallelepiped);
//! * the hourglass fields are the physical polynomials
//!   P_α = (ξ̂_η ξ̂_ζ, ξ̂_ξ ξ̂_ζ, ξ̂_ξ ξ̂_η, ξ̂_ξ ξ̂_η ξ̂_ζ): each displacement component is split
//!   exactly on the nodal basis {1, ξ̂_ξ, ξ̂_η, ξ̂_ζ, P_0 … P_3}, u_i = linear + Σ_α (q_iα/8) P_α,
//!   q_iα = γ̂_α · u_i ([`physical_hourglass_vectors`], an 8×8 inverse). Linear fields have
//!   q = 0, so the patch test holds on any element and K = K_strain + Γᵀ K̂ Γ;
//! * with them, the 9 incompatible modes of Wilson et al. (1973) in the same coordinates,
//!   β_ik (1 − ξ̂_k²) (component i, direction k); their strains are exact polynomials
//!   (∇ξ̂_k = ∇ξ_k(0) constant: a first-order Taylor expansion of the map about the centre);
//! * the strain is then a sum of monomials orthogonal on the element's parent cube (measure
//!   V/8 dξ): ξ̂_m (from P_a, P_b with {a, b, m} = {ξ, η, ζ}, and β_·m) with ∫ ξ̂_m² = V/3, and
//!   ξ̂_a ξ̂_b (from P_ξηζ) with ∫ (ξ̂_a ξ̂_b)² = V/9. The energy ½ ∫ εᵀ D ε dV splits into three
//!   9-unknown blocks and three 3-unknown blocks; the β of each linear block are condensed by
//!   a 3×3 solve, K̂_m = K_qq − K_qβ K_ββ⁻¹ K_βq ([`physical_amplitude_stiffness`]).
//!
//! On a parallelepiped (J constant, ξ̂ = ξ, b̄ = ∇N(0)) the one-point strain and the
//! hourglass strains are orthogonal, so K equals the stiffness of C3D8I (incompatible modes,
//! 2×2×2 Gauss) exactly: the element bends exactly for any D (pure bending, Poisson
//! contraction included), and the parasitic shear of thin elements is condensed away as in
//! C3D8I. On other elements it differs from C3D8I by the Taylor expansion about the centre. The
//! stabilization has no tuning parameter; `scaling` multiplies it (1 = as derived).
//!
//! The amplitudes are taken on the corotational polynomials rather than on FB's γ (which
//! pair with the isoparametric patterns ηζ, …): on tapered elements (a tube wall meshed with
//! radial sides) the isoparametric patterns differentiated with J₀ lose the cancellation of
//! the Jacobian's variation through the thickness; measured on the 8-sided tube of
//! `tests/bredt_tube_torsion.rs`, γ gives +1 % on the torsion frequency against C3D8I, the
//! corotational basis the C3D8I value to 1e-5.
//!
//! Why this form: Belytschko & Bindeman's ASQBI is written for isotropic material (its
//! coefficients contain ν), Krysl's energy-sampling stabilization (IJNME 2015-2016) uses a
//! fictitious isotropic stabilization material with a parameter fitted to the bending of an
//! isotropic element; the condensed incompatible-mode energy takes any D, including the
//! rotated orthotropic laminate of the blade shell, and needs no parameter.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use crate::element::IntegrationPoint;
use crate::error::FeError;
use crate::hex8::{
    ElementCoords, ElementMatrix, Gradients, NODE_NATURAL, gauss_2x2x2, gradients, jacobian,
    strain_displacement,
};
use crate::material::{ConstitutiveMatrix, ElementMaterial};

/// Which modulus scales the hourglass stiffness.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HourglassModulus {
    /// The (representative) shear modulus G (Abaqus).
    Shear,
    /// The (representative) Young's modulus E (CalculiX).
    Young,
}

/// The form of the hourglass stabilization of C3D8R.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HourglassForm {
    /// Flanagan-Belytschko stiffness form, k = s · M · Σ b² / V on the orthogonalized
    /// hourglass vectors (Abaqus/CalculiX defaults; [`hourglass_stiffness`]).
    #[default]
    Stiffness,
    /// Physical stabilization from the element's material matrix D and geometry: the
    /// hourglass energy of the incompatible-mode (enhanced assumed strain) field with the
    /// centre Jacobian J₀, condensed in closed form (Puso 2000;
    /// [`physical_hourglass_stiffness`]). Exact in bending on parallelepipeds.
    Physical,
}

/// Hourglass control of C3D8R.
///
/// * [`HourglassForm::Stiffness`]: k = scaling · modulus · Σ b² / V (the module documentation);
/// * [`HourglassForm::Physical`]: K_hg = scaling · Γᵀ K̂ Γ with K̂ from D (the module
///   documentation); `scaling` = 1 is the derived stabilization, `modulus` is not used.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HourglassControl {
    /// The dimensionless scaling s ≥ 0 (0 disables hourglass control).
    pub scaling: f64,
    /// The modulus that multiplies it (stiffness form only).
    pub modulus: HourglassModulus,
    /// Stiffness or physical stabilization.
    pub form: HourglassForm,
}

impl Default for HourglassControl {
    /// Abaqus/Standard's default: the stiffness form with 0.005 · G.
    fn default() -> Self {
        Self {
            scaling: 0.005,
            modulus: HourglassModulus::Shear,
            form: HourglassForm::Stiffness,
        }
    }
}

impl HourglassControl {
    /// The stiffness form k = scaling · G · Σ b² / V (Abaqus' choice of modulus).
    pub fn stiffness(scaling: f64) -> Self {
        Self {
            scaling,
            ..Self::default()
        }
    }

    /// CalculiX's default: 0.0005 · E (`shape8hr.f`).
    pub fn calculix() -> Self {
        Self {
            scaling: 0.0005,
            modulus: HourglassModulus::Young,
            form: HourglassForm::Stiffness,
        }
    }

    /// The physical stabilization from the material matrix ([`HourglassForm::Physical`],
    /// scaling 1).
    pub fn physical() -> Self {
        Self {
            scaling: 1.0,
            modulus: HourglassModulus::Shear,
            form: HourglassForm::Physical,
        }
    }

    /// No hourglass control (the element then has 12 spurious zero-energy modes).
    pub fn none() -> Self {
        Self {
            scaling: 0.0,
            modulus: HourglassModulus::Shear,
            form: HourglassForm::Stiffness,
        }
    }

    /// Checks that the scaling is finite and ≥ 0.
    pub fn validate(&self) -> Result<(), FeError> {
        if self.scaling.is_finite() && self.scaling >= 0.0 {
            Ok(())
        } else {
            Err(FeError::InvalidParameter {
                field: "hourglass_scaling",
                value: self.scaling,
                expected: "a finite value >= 0",
            })
        }
    }
}

/// Mean gradients b̄ (column a = (1/V) ∫ ∇N_a dV) and the element volume V.
pub fn mean_gradients(element: usize, coords: &ElementCoords) -> Result<(Gradients, f64), FeError> {
    let mut b = Gradients::zeros();
    let mut v = 0.0;
    for p in gauss_2x2x2() {
        let (g, det) = gradients(element, coords, p)?;
        b += g * det;
        v += det;
    }
    Ok((b / v, v))
}

/// The single integration point of C3D8R: the mean-gradient B̄ at the centroid, weight V.
pub fn integration_points(
    element: usize,
    coords: &ElementCoords,
) -> Result<Vec<IntegrationPoint>, FeError> {
    let (b, v) = mean_gradients(element, coords)?;
    Ok(vec![IntegrationPoint {
        natural: [0.0; 3],
        b: strain_displacement(&b),
        gradients: b,
        volume: v,
    }])
}

/// The four orthogonalized hourglass vectors γ_α (rows), FB 1981 eq. 32 (unnormalized h).
pub fn hourglass_vectors(coords: &ElementCoords, mean_grad: &Gradients) -> SMatrix<f64, 4, 8> {
    let mut gamma = SMatrix::<f64, 4, 8>::zeros();
    for a in 0..8 {
        let [x, y, z] = NODE_NATURAL[a];
        gamma[(0, a)] = y * z;
        gamma[(1, a)] = x * z;
        gamma[(2, a)] = x * y;
        gamma[(3, a)] = x * y * z;
    }
    for alpha in 0..4 {
        let h: [f64; 8] = std::array::from_fn(|a| gamma[(alpha, a)]);
        for i in 0..3 {
            let hx: f64 = (0..8).map(|a| h[a] * coords[a][i]).sum();
            for a in 0..8 {
                gamma[(alpha, a)] -= hx * mean_grad[(i, a)];
            }
        }
    }
    gamma
}

/// The hourglass stiffness k Σ_α γ_α γ_αᵀ ⊗ I₃ (see the module documentation).
pub fn hourglass_stiffness(
    coords: &ElementCoords,
    mean_grad: &Gradients,
    volume: f64,
    material: &ElementMaterial,
    control: &HourglassControl,
) -> ElementMatrix {
    let modulus = match control.modulus {
        HourglassModulus::Shear => material.shear_modulus,
        HourglassModulus::Young => material.youngs_modulus,
    };
    // Σ b_ai² / V with b = V b̄.
    let length = volume * mean_grad.norm_squared();
    let k = control.scaling * modulus * length;
    let gamma = hourglass_vectors(coords, mean_grad);
    let s = gamma.transpose() * gamma * k;
    let mut out = ElementMatrix::zeros();
    for a in 0..8 {
        for b in 0..8 {
            for i in 0..3 {
                out[(3 * a + i, 3 * b + i)] = s[(a, b)];
            }
        }
    }
    out
}

/// The strain (Voigt, engineering shears) of the displacement gradient ∂u_i/∂x_j = w_j
/// (only component i of u varies, along w).
fn strain_of_gradient(i: usize, w: &Vector3<f64>) -> SVector<f64, 6> {
    let mut e = SVector::<f64, 6>::zeros();
    match i {
        0 => {
            e[0] = w[0];
            e[3] = w[1];
            e[4] = w[2];
        }
        1 => {
            e[1] = w[1];
            e[3] = w[0];
            e[5] = w[2];
        }
        _ => {
            e[2] = w[2];
            e[4] = w[0];
            e[5] = w[1];
        }
    }
    e
}

/// The 12×12 physical hourglass stiffness K̂ on the hourglass amplitudes q (index 3α + i:
/// pattern α, displacement component i), for the centre inverse Jacobian `jinv0`
/// (∂/∂x_j = Σ_k jinv0[(j, k)] ∂/∂ξ_k), the volume `volume` and the material matrix `d`.
///
/// See the module documentation: the ξ-linear patterns are condensed against the
/// incompatible modes monomial by monomial (3×3 solves); the ξηζ pattern has no enhanced
/// partner. Returns `None` if a 3×3 block is singular (not for a valid D and element).
pub fn physical_amplitude_stiffness(
    jinv0: &Matrix3<f64>,
    volume: f64,
    d: &ConstitutiveMatrix,
) -> Option<SMatrix<f64, 12, 12>> {
    // c_k = ∇ξ_k, the physical gradient of natural coordinate k (column k of J₀⁻¹).
    let c: [Vector3<f64>; 3] = std::array::from_fn(|k| jinv0.column(k).into_owned());
    let mut khat = SMatrix::<f64, 12, 12>::zeros();
    for m in 0..3 {
        // The patterns φ_a (a ≠ m) that are linear in ξ_m after one differentiation:
        // φ_a = ξ_b ξ_m with {a, b, m} = {0, 1, 2}; ∂φ_a/∂ξ_b = ξ_m.
        let (a, b) = ((m + 1) % 3, (m + 2) % 3);
        // Unknowns: q_a (0..3), q_b (3..6), enhanced β_m (6..9).
        let mut e = SMatrix::<f64, 6, 9>::zeros();
        for i in 0..3 {
            e.set_column(i, &strain_of_gradient(i, &(c[b] * 0.125)));
            e.set_column(3 + i, &strain_of_gradient(i, &(c[a] * 0.125)));
            e.set_column(6 + i, &strain_of_gradient(i, &(c[m] * -2.0)));
        }
        // ∫ ξ_m² dξ over the cube = 8/3, with det J₀ → V/8.
        let k = e.transpose() * d * e * (volume / 3.0);
        let kqq = k.fixed_view::<6, 6>(0, 0).into_owned();
        let kqb = k.fixed_view::<6, 3>(0, 6).into_owned();
        let kbb = k.fixed_view::<3, 3>(6, 6).into_owned();
        let kbb_inv = kbb.cholesky()?.inverse();
        let s = kqq - kqb * kbb_inv * kqb.transpose();
        let index = |l: usize| if l < 3 { 3 * a + l } else { 3 * b + l - 3 };
        for r in 0..6 {
            for col in 0..6 {
                khat[(index(r), index(col))] += s[(r, col)];
            }
        }
    }
    for ck in &c {
        // φ_3 = ξηζ: ∂φ_3/∂ξ_k is the bilinear product of the other two coordinates,
        // ∫ (ξ_a ξ_b)² dξ = 8/9 → V/9.
        let mut e = SMatrix::<f64, 6, 3>::zeros();
        for i in 0..3 {
            e.set_column(i, &strain_of_gradient(i, &(ck * 0.125)));
        }
        let kk = e.transpose() * d * e * (volume / 9.0);
        for r in 0..3 {
            for col in 0..3 {
                khat[(9 + r, 9 + col)] += kk[(r, col)];
            }
        }
    }
    Some((khat + khat.transpose()) * 0.5)
}

/// The hourglass amplitude functionals of the physical stabilization (rows, scaled by 8 so
/// that they equal h_α on the cube): with the centred corotational coordinates
/// ξ̂_k(x) = ∇ξ_k(0) · (x − x(0)) and the nodal values ĥ_α of the products
/// (ξ̂_η ξ̂_ζ, ξ̂_ξ ξ̂_ζ, ξ̂_ξ ξ̂_η, ξ̂_ξ ξ̂_η ξ̂_ζ), the rows are 8× rows 4..8 of
/// [1, ξ̂_ξ, ξ̂_η, ξ̂_ζ, ĥ_0, …, ĥ_3]⁻¹: they annihilate every linear field and pick the
/// amplitude of each physical polynomial. `None` if that basis is singular.
pub fn physical_hourglass_vectors(
    coords: &ElementCoords,
    jinv0: &Matrix3<f64>,
) -> Option<SMatrix<f64, 4, 8>> {
    let mut centre = Vector3::zeros();
    for x in coords {
        centre += Vector3::from(*x) / 8.0;
    }
    let mut basis = SMatrix::<f64, 8, 8>::zeros();
    for (a, x) in coords.iter().enumerate() {
        let d = Vector3::from(*x) - centre;
        let xi = jinv0.transpose() * d;
        basis[(a, 0)] = 1.0;
        basis[(a, 1)] = xi[0];
        basis[(a, 2)] = xi[1];
        basis[(a, 3)] = xi[2];
        basis[(a, 4)] = xi[1] * xi[2];
        basis[(a, 5)] = xi[0] * xi[2];
        basis[(a, 6)] = xi[0] * xi[1];
        basis[(a, 7)] = xi[0] * xi[1] * xi[2];
    }
    let inv = basis.try_inverse()?;
    Some(inv.fixed_view::<4, 8>(4, 0) * 8.0)
}

/// The physical hourglass stiffness scaling · Γᵀ K̂ Γ of one element (24×24), Γ the map
/// from nodal displacements to the hourglass amplitudes q_iα = γ̂_α · u_i
/// ([`physical_hourglass_vectors`]) and K̂ from [`physical_amplitude_stiffness`].
///
/// Error if the centre Jacobian is not positive, or the hourglass basis or a condensation
/// block is singular.
pub fn physical_hourglass_stiffness(
    element: usize,
    coords: &ElementCoords,
    volume: f64,
    material: &ElementMaterial,
    scaling: f64,
) -> Result<ElementMatrix, FeError> {
    let centre = [0.0; 3];
    let j0 = jacobian(coords, centre);
    let det0 = j0.determinant();
    let bad = FeError::NonPositiveJacobian {
        element,
        det_j: det0,
        point: centre,
    };
    if !(det0.is_finite() && det0 > 0.0) {
        return Err(bad);
    }
    let jinv0 = j0.try_inverse().ok_or(bad)?;
    let khat = physical_amplitude_stiffness(&jinv0, volume, &material.d).ok_or_else(|| {
        FeError::NotPositiveDefinite {
            matrix: "C3D8R physical hourglass enhanced-mode block",
            reason: format!("element {element}: the enhanced-mode stiffness is singular"),
        }
    })? * scaling;
    let gamma =
        physical_hourglass_vectors(coords, &jinv0).ok_or_else(|| FeError::NotPositiveDefinite {
            matrix: "C3D8R physical hourglass basis",
            reason: format!("element {element}: the corotational hourglass basis is singular"),
        })?;
    let mut g = SMatrix::<f64, 12, 24>::zeros();
    for alpha in 0..4 {
        for a in 0..8 {
            for i in 0..3 {
                g[(3 * alpha + i, 3 * a + i)] = gamma[(alpha, a)];
            }
        }
    }
    Ok(g.transpose() * khat * g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::element::ElementKind;
    use crate::hex8::NODE_NATURAL;
    use crate::material::{Isotropic, Material};

    /// Reference: hand calculation for the cube [−1, 1]³ (side a = 2): b_ai = ∫ ∂N_a/∂x_i dV
    /// = ±a²/4 = ±1, so Σ b² / V = 24/8 = 3; the h_α are orthogonal to the linear field, so
    /// γ_α = h_α with |γ_α|² = 8, and B̄ h_α = 0. Hence K (h_α ⊗ e_i) = 8 k (h_α ⊗ e_i) with
    /// k = 0.005 · G · 3 (tolerance 1e-12 relative, round-off).
    #[test]
    fn hourglass_stiffness_of_unit_cube_by_hand() {
        let coords: ElementCoords = NODE_NATURAL;
        let iso = Isotropic::new(200e9, 0.25, 7800.0).unwrap();
        let mat = ElementMaterial::new(
            &Material::Isotropic(iso),
            &[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        )
        .unwrap();
        let k = ElementKind::c3d8r().stiffness(0, &coords, &mat).unwrap();
        let expected = 8.0 * 0.005 * iso.shear_modulus() * 3.0;
        for alpha in 0..4 {
            for i in 0..3 {
                let mut u = nalgebra::SVector::<f64, 24>::zeros();
                for (a, q) in NODE_NATURAL.iter().enumerate() {
                    let h = match alpha {
                        0 => q[1] * q[2],
                        1 => q[0] * q[2],
                        2 => q[0] * q[1],
                        _ => q[0] * q[1] * q[2],
                    };
                    u[3 * a + i] = h;
                }
                let ku = k * u;
                let err = (ku - u * expected).amax();
                assert!(err < 1e-12 * expected, "alpha {alpha} dir {i}: {err:e}");
            }
        }
        // CalculiX's variant: 0.0005 · E instead of 0.005 · G.
        let kc = ElementKind::C3D8R(HourglassControl::calculix())
            .stiffness(0, &coords, &mat)
            .unwrap();
        let mut u = nalgebra::SVector::<f64, 24>::zeros();
        for (a, q) in NODE_NATURAL.iter().enumerate() {
            u[3 * a] = q[0] * q[1] * q[2];
        }
        let ratio = (u.transpose() * kc * u)[0] / (u.transpose() * k * u)[0];
        assert!((ratio - 0.0005 * 200e9 / (0.005 * iso.shear_modulus())).abs() < 1e-10);
    }
}
