//! Laminate → solid: the elastic constants of each mesh material (docs/design.md §4), in the
//! form the `.inp` writer takes and from which the FE materials are built, so that an exported
//! deck and rotorfe's own model are the same.
//!
//! # The shell: one homogenized layer with the laminate's membrane anisotropy
//!
//! The mesh has one brick through the shell's thickness (or a few, all of the same material),
//! so the shell is a homogeneous solid whose in-plane behaviour is the laminate's membrane
//! law N = A ε⁰ (classical lamination theory, Jones §4.3): in the element frame (1 = span x,
//! 2 = contour tangent, 3 = outward normal) its in-plane compliance is h A⁻¹ (3 × 3 in
//! 11, 22, 12), which keeps the extension-shear terms (h A⁻¹)₁₆, (h A⁻¹)₂₆ of an unbalanced
//! lay-up: the solid is monoclinic (symmetric about the 1-2 plane, [`Anisotropic`]). The
//! transverse constants are as for the balanced shell: E3 = ply E2, G13 = G23 = ply G12,
//! ν13 = ν23 = ply ν12, i.e. S13 = −ν13 S11, S23 = −ν23 S22, and no 33-12 coupling (S36 = 0).
//!
//! A balanced lay-up (A16 = A26 = 0 exactly, as the Bo 105's [45/−45/−45/45]) keeps the
//! orthotropic path (engineering constants from A⁻¹, `TYPE=ENGINEERING CONSTANTS`), so every
//! result of such a blade is unchanged.
//!
//! Why a homogenized layer and not ply-by-ply bricks: a linear (C3D8-family) brick has one
//! through-thickness strain state per element, so one brick (per material layer) represents
//! only a uniform membrane strain through the shell: with the material of each brick uniform,
//! the coupling of membrane strain with curvature (B, nonzero for an unsymmetric stack) and
//! the ply-order dependence of D (D16, D26 of the stacking) have no strain field to act on.
//! Ply-by-ply bricks would need at least one brick per ply through a 2 mm shell (eight plies:
//! elements 0.25 mm thick against 10-100 mm in span and contour, aspect ratios of hundreds)
//! and gain only the shell's own wall bending stiffness, a (h/c)² effect on the blade's
//! beam-like modes; the membrane A, which carries the blade's EA, GJ and extension-twist
//! coupling K_et, is exact with the homogenized layer. The section analysis smears the wall
//! the same way (`section::anisotropic::blade_section`).
//!
//! # Frames
//!
//! The ply angle of `SectionSpec.shell` is measured from the span axis x toward the contour
//! tangent s traversed counter-clockwise in the section frame (y to the leading edge, z up),
//! as in `section::anisotropic`. fe-mesh's shell element frame has axis 3 the outward normal
//! and axis 2 = 3 × 1, the contour tangent traversed clockwise: axis 2 = −s. A ply at θ from x
//! toward s is at −θ from x toward axis 2, so the in-plane shear terms change sign:
//! S16 → −S16, S26 → −S26 in the element frame ([`shell_compliance`]).

use fe_core::material::{Anisotropic, ConstitutiveMatrix, Isotropic, Material, Orthotropic};
use fe_mesh::inp::{Elastic, InpMaterial};
use fe_mesh::{EngineeringConstants, MaterialRegion};
use section::SectionSpec;
use section::laminate::Laminate;

use crate::error::Result;
use crate::material_id::ElementRegion;

/// The shell's 6×6 compliance in fe-mesh's shell element frame (1 = span, 2 = clockwise
/// contour tangent, 3 = outward normal; Voigt 11, 22, 33, 12, 13, 23, fe-core's order) from
/// the laminate (module docs): the in-plane block h A⁻¹ with the 12-shear rows and columns
/// turned to the element's tangent, S13 = −ν13 S11, S23 = −ν23 S22, S33 = 1/E3 and the
/// transverse shears 1/G13, 1/G23, with E3 = ply E2, G13 = G23 = ply G12, ν13 = ν23 = ply ν12.
pub fn shell_compliance(section: &SectionSpec, lam: &Laminate) -> ConstitutiveMatrix {
    let ply = section.shell.material;
    let a = lam.abd().a;
    let h = lam.thickness();
    // A (in the leading 3×3 block of a 6×6 identity) is symmetric positive definite for a
    // valid laminate (the section validated it).
    let padded = ConstitutiveMatrix::from_fn(|i, j| match (i < 3, j < 3) {
        (true, true) => a[i][j],
        _ => f64::from(u8::from(i == j)),
    });
    let inv = padded
        .cholesky()
        .map_or_else(ConstitutiveMatrix::zeros, |c| c.inverse());
    // laminate (x, s, xs) → Voigt slots (0, 1, 3); xs turned to the element tangent (−s).
    let slot = [0usize, 1, 3];
    let sign = [1.0, 1.0, -1.0];
    let mut s = ConstitutiveMatrix::zeros();
    for i in 0..3 {
        for j in 0..3 {
            s[(slot[i], slot[j])] = sign[i] * sign[j] * h * inv[(i, j)];
        }
    }
    s[(0, 2)] = -ply.nu12 * s[(0, 0)];
    s[(2, 0)] = s[(0, 2)];
    s[(1, 2)] = -ply.nu12 * s[(1, 1)];
    s[(2, 1)] = s[(1, 2)];
    s[(2, 2)] = 1.0 / ply.e2;
    s[(4, 4)] = 1.0 / ply.g12;
    s[(5, 5)] = 1.0 / ply.g12;
    s
}

/// Whether the laminate's membrane stiffness has no extension-shear coupling, A16 = A26 = 0
/// exactly (a balanced lay-up): then the shell is orthotropic (module docs).
pub fn is_membrane_orthotropic(lam: &Laminate) -> bool {
    let a = lam.abd().a;
    a[0][2] == 0.0 && a[1][2] == 0.0
}

/// The shell's elastic constants: orthotropic engineering constants when the lay-up is
/// balanced ([`is_membrane_orthotropic`]), else the monoclinic stiffness of
/// [`shell_compliance`].
fn shell_elastic(section: &SectionSpec, lam: &Laminate) -> Result<Elastic> {
    let ply = section.shell.material;
    if is_membrane_orthotropic(lam) {
        let c = lam.in_plane_constants();
        return Ok(Elastic::EngineeringConstants(EngineeringConstants {
            e1: c.ex,
            e2: c.ey,
            e3: ply.e2,
            nu12: c.nu_xy,
            nu13: ply.nu12,
            nu23: ply.nu12,
            g12: c.gxy,
            g13: ply.g12,
            g23: ply.g12,
        }));
    }
    let m = Anisotropic::from_compliance("shell", shell_compliance(section, lam), lam.density())?;
    let d = m.stiffness();
    Ok(Elastic::Anisotropic {
        d: std::array::from_fn(|i| std::array::from_fn(|j| d[(i, j)])),
    })
}

/// The material constants of each section region, in the order of `regions` (named by
/// [`MaterialRegion::name`]; a mesh of the section has its materials in the order of
/// [`MaterialRegion::ALL`]).
///
/// The shell is the laminate homogenized (module docs): for a balanced lay-up in-plane
/// engineering constants from the laminate's A matrix (1 = span, 2 = contour tangent;
/// E_x = 1/(h (A⁻¹)₁₁) and so on, classical lamination theory), transverse E3 = ply E2,
/// G13 = G23 = ply G12, ν13 = ν23 = ply ν12; for an unbalanced one the monoclinic stiffness
/// with the same transverse constants ([`shell_compliance`]). The cores are isotropic with the
/// configured Poisson ratio.
pub fn material_constants(
    section: &SectionSpec,
    regions: &[MaterialRegion],
) -> Result<Vec<InpMaterial>> {
    let lam = section.laminate()?;
    let core = &section.core;
    regions
        .iter()
        .map(|&region| {
            let (density, elastic) = match region {
                MaterialRegion::Shell => (lam.density(), shell_elastic(section, &lam)?),
                MaterialRegion::Rohacell => (
                    core.rohacell.density,
                    Elastic::Isotropic {
                        e: core.rohacell.modulus,
                        nu: core.poisson,
                    },
                ),
                MaterialRegion::Honeycomb => (
                    core.honeycomb.density,
                    Elastic::Isotropic {
                        e: core.honeycomb.modulus,
                        nu: core.poisson,
                    },
                ),
            };
            Ok(InpMaterial {
                name: region.name().to_string(),
                density,
                elastic,
            })
        })
        .collect()
}

/// The constants of the lower skin's shell material ([`ElementRegion::LowerSkin`],
/// [`crate::lofted`]): the lower skin's laminate (`section::SectionSpec::lower_laminate`)
/// homogenized as the shell of [`material_constants`] (same transverse constants, from
/// `shell.material`).
pub fn lower_shell_constants(section: &SectionSpec) -> Result<InpMaterial> {
    let lam = section.lower_laminate()?;
    Ok(InpMaterial {
        name: ElementRegion::LowerSkin.set_name().to_string(),
        density: lam.density(),
        elastic: shell_elastic(section, &lam)?,
    })
}

/// The FE materials of the section regions, in the order of `regions`, from
/// [`material_constants`].
pub fn materials(section: &SectionSpec, regions: &[MaterialRegion]) -> Result<Vec<Material>> {
    materials_from_constants(material_constants(section, regions)?)
}

/// The FE materials of a list of material constants (the deck's), in its order.
pub fn materials_from_constants(constants: Vec<InpMaterial>) -> Result<Vec<Material>> {
    constants
        .into_iter()
        .map(|m| {
            Ok(match m.elastic {
                Elastic::Isotropic { e, nu } => {
                    Material::Isotropic(Isotropic::new(e, nu, m.density)?)
                }
                Elastic::EngineeringConstants(c) => {
                    Material::Orthotropic(Orthotropic::new(c, m.density)?)
                }
                Elastic::Anisotropic { d } => Material::Anisotropic(Anisotropic::from_stiffness(
                    &m.name,
                    ConstitutiveMatrix::from_fn(|i, j| d[i][j]),
                    m.density,
                )?),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Bo 105's balanced [45/−45/−45/45] shell keeps the orthotropic engineering constants
    /// (A16 = A26 = 0 exactly, so every existing result is the same), and the monoclinic
    /// compliance of [`shell_compliance`] is that material's compliance to 1e-12 relative
    /// (Jones §4.3: for A16 = A26 = 0, h A⁻¹ is diagonal in the shear and E_x = 1/(h A⁻¹)₁₁).
    #[test]
    fn balanced_shell_is_the_orthotropic_material() {
        let spec = SectionSpec::default();
        let lam = spec.laminate().unwrap();
        assert!(is_membrane_orthotropic(&lam));
        let mats = materials(&spec, &MaterialRegion::ALL).unwrap();
        let Material::Orthotropic(o) = mats[0] else {
            panic!("the Bo 105 shell must stay orthotropic: {:?}", mats[0]);
        };
        let s = shell_compliance(&spec, &lam);
        let gap = (s - o.compliance()).abs().max() / o.compliance().abs().max();
        assert!(gap < 1e-12, "{gap:e}");
    }

    /// An unbalanced [20]₄ shell is monoclinic: its D has the extension-shear terms D1112,
    /// D2212 (Voigt slots (11, 12), (22, 12)) and no transverse-shear coupling with the in-plane
    /// components; turned back to the laminate's tangent (sign of the 12 rows), the in-plane
    /// compliance is h A⁻¹ of classical lamination theory (1e-12).
    #[test]
    #[allow(clippy::needless_range_loop)] // a matrix product by indices
    fn unbalanced_shell_is_monoclinic() {
        let mut spec = SectionSpec::default();
        spec.shell.plies_deg = vec![20.0; 4];
        let lam = spec.laminate().unwrap();
        assert!(!is_membrane_orthotropic(&lam));
        let mats = materials(&spec, &MaterialRegion::ALL).unwrap();
        let Material::Anisotropic(m) = mats[0] else {
            panic!("expected a monoclinic shell: {:?}", mats[0]);
        };
        let d = m.stiffness();
        assert!(d[(0, 3)].abs() > 0.1 * (d[(0, 0)] * d[(3, 3)]).sqrt());
        for i in 0..4 {
            assert!(d[(i, 4)] == 0.0 && d[(i, 5)] == 0.0);
        }
        let a = lam.abd().a;
        let h = lam.thickness();
        let s = m.compliance();
        // S · (A/h) = I on the in-plane block, with the 12 sign turned back.
        let slot = [0usize, 1, 3];
        let sign = [1.0, 1.0, -1.0];
        for i in 0..3 {
            for j in 0..3 {
                let p: f64 = (0..3)
                    .map(|k| sign[i] * sign[k] * s[(slot[i], slot[k])] * a[k][j] / h)
                    .sum();
                let e = if i == j { 1.0 } else { 0.0 };
                assert!((p - e).abs() < 1e-9, "({i},{j}) {p}");
            }
        }
    }
}
