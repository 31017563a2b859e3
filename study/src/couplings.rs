//! The elastic couplings of a section (extension-twist, flap-twist, lag-twist and the product
//! bending stiffness) as the Galerkin beam takes them (docs/design.md, "Elastic couplings in the
//! study").
//!
//! The beam's diagonal stiffnesses (EA, EI_flap, EI_lag, GJ) and EI_product stay those of the
//! configured `galerkin.section_method`; the couplings come from the classical 4 × 4 of the
//! anisotropic section analysis that matches it (`section::anisotropic`):
//!
//! * `exact` (the default): the 2D warping finite elements, each ply's 3D law rotated into the
//!   contour frame (the approach of VABS and BECAS);
//! * `paper`: the thin-walled closed form on the shell's mid-line, hoop resultant free, with the
//!   laminate's A16/A26 and B, D couplings (the paper's thin-wall idealisation extended as
//!   PreComp extends it).
//!
//! The 4 × 4 is taken about its own tension centre (`ClassicalStiffness::about(tension_centre())`),
//! where the extension-bending couplings vanish, as `galerkin::coupling` expects, and turned into
//! the beam's sign convention: K_et = K12, K_ft = −K23 (the 4 × 4's flap curvature is κ2 = −w″),
//! K_lt = K24, EI_fl = −K34 (`galerkin::BeamStation::k_flap_torsion` and neighbours).
//!
//! A balanced lay-up (the Bo 105's [45/−45/−45/45]) has A16 = A26 = 0 and no physical elastic
//! coupling; the computed terms are then round-off, below [`ROUND_OFF_RATIO`] of √(K_ii K_jj)
//! (on the Bo 105 both analyses give exactly 0). They are passed to the beam as computed, not
//! zeroed (checked by `rotorfe run` on the Bo 105 and by `study/tests/coupled_cus.rs`).

use galerkin::BeamStation;
use section::SectionSpec;
use section::anisotropic::{ClassicalStiffness, blade_section, thin_walled, warping};
use serde::Serialize;

use crate::config::{BladeConfig, SectionMethod};
use crate::error::StudyError;
use crate::spanwise::{self, Side};

/// A coupling below this fraction of √(K_ii K_jj) is called round-off in the report and in
/// `rotorfe section` (a balanced lay-up's computed couplings are 1e-12 to 1e-14 of it).
pub const ROUND_OFF_RATIO: f64 = 1e-9;

/// The coupling terms of one 4 × 4 in the beam's convention (module docs), about its tension
/// centre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CouplingTerms {
    /// Extension-twist coupling K_et = K12, N m.
    pub k_extension_torsion: f64,
    /// Flap-twist coupling K_ft = −K23, N m².
    pub k_flap_torsion: f64,
    /// Lag-twist coupling K_lt = K24, N m².
    pub k_lag_torsion: f64,
    /// Product bending stiffness EI_fl = −K34, N m².
    pub ei_product: f64,
    /// Largest twist-coupling ratio |K_ij| / √(K_ii K_jj) over K_et, K_ft and K_lt (0 without
    /// elastic couplings, < 1); the flap-lag product term is not a twist coupling and not in it.
    pub max_twist_coupling_ratio: f64,
    /// The tension centre (y, z) about which the terms are taken, m from the reference axis.
    pub tension_centre_m: [f64; 2],
    /// The full 4 × 4 about the tension centre, order (extension, twist, flap, lag), the
    /// 4 × 4's own signs (`section::anisotropic::stiffness`).
    pub stiffness: [[f64; 4]; 4],
}

impl CouplingTerms {
    /// The terms of `k` about its tension centre (module docs).
    pub fn of(k: &ClassicalStiffness) -> Self {
        let tc = k.tension_centre();
        let kt = k.about(tc);
        Self {
            k_extension_torsion: kt.k_extension_twist(),
            k_flap_torsion: -kt.k_flap_twist(),
            k_lag_torsion: kt.k_lag_twist(),
            ei_product: -kt.k[2][3],
            max_twist_coupling_ratio: [(0, 1), (1, 2), (1, 3)]
                .iter()
                .map(|&(i, j)| kt.k[i][j].abs() / (kt.k[i][i] * kt.k[j][j]).sqrt())
                .fold(0.0, f64::max),
            tension_centre_m: tc,
            stiffness: kt.k,
        }
    }

    /// Whether every coupling is round-off (below [`ROUND_OFF_RATIO`] of its diagonal terms).
    pub fn is_round_off(&self) -> bool {
        self.max_twist_coupling_ratio < ROUND_OFF_RATIO
    }

    /// `station` with these elastic couplings (K_et, K_ft, K_lt). Where they are round-off (a
    /// balanced lay-up) its stiffnesses are kept bit for bit; where they are not, EA, GJ, EI_flap,
    /// EI_lag and EI_product come from the same 4 × 4 (K11, K22, K33, K44, −K34 about the tension
    /// centre), because the closed forms' wall modulus (A11 − A12²/A22)/h holds the wall's
    /// extension-shear coupling A16 at zero strain and so overstates an unbalanced wall's axial
    /// stiffness (a \[20\]₄ glass wall: 35.8 GPa against 27.8 GPa with its shear free).
    pub fn applied_to(&self, station: BeamStation) -> BeamStation {
        let station = BeamStation {
            k_extension_torsion: self.k_extension_torsion,
            k_flap_torsion: self.k_flap_torsion,
            k_lag_torsion: self.k_lag_torsion,
            ..station
        };
        if self.is_round_off() {
            return station;
        }
        let k = &self.stiffness;
        BeamStation {
            ea: k[0][0],
            gj: k[1][1],
            ei_flap: k[2][2],
            ei_lag: k[3][3],
            ei_product: -k[2][3],
            ..station
        }
    }
}

/// Both anisotropic estimates of a section's couplings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SectionCouplings {
    /// By the 2D warping finite elements (the `exact` method's).
    pub finite_element: CouplingTerms,
    /// By the thin-walled closed form (the `paper` method's).
    pub thin_walled: CouplingTerms,
}

impl SectionCouplings {
    /// The terms the beam takes with `method` (module docs).
    pub fn for_method(&self, method: SectionMethod) -> &CouplingTerms {
        match method {
            SectionMethod::Exact => &self.finite_element,
            SectionMethod::Paper => &self.thin_walled,
        }
    }
}

/// The plies' through-thickness Poisson ratio ν23 the warping analysis completes their 3D law
/// with: ν12 of the shell's first ply, the assumption of the 3D model's shell solid
/// (ν13 = ν23 = ν12, `section::spec`), so that section and 3D model see one material.
pub fn through_thickness_poisson(spec: &SectionSpec) -> f64 {
    spec.shell
        .ply_materials
        .first()
        .unwrap_or(&spec.shell.material)
        .nu12
}

/// The couplings of `spec` by both anisotropic analyses (the 4 × 4 only: the Timoshenko 6 × 6
/// is not needed by the beam). `field` names the section in errors.
pub fn section_couplings(spec: &SectionSpec, field: &str) -> Result<SectionCouplings, StudyError> {
    let named = |e: section::SectionError| StudyError::Config(format!("{field}: {e}"));
    let (layout, lam) = spec.layout_and_laminate().map_err(named)?;
    let mesh =
        blade_section::section_warping_mesh(spec, &layout, &lam, through_thickness_poisson(spec))
            .map_err(named)?;
    let fe = warping::solve(&mesh).map_err(named)?;
    let midline = layout.reference_loop();
    let walls = spec.midline_laminates(&layout, &midline).map_err(named)?;
    let tw = thin_walled::thin_walled_stiffness(&midline, &walls).map_err(named)?;
    Ok(SectionCouplings {
        finite_element: CouplingTerms::of(&fe.stiffness),
        thin_walled: CouplingTerms::of(&tw),
    })
}

/// The couplings at one station of a blade described by stations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StationCouplings {
    /// Span fraction of the station (0 root, 1 tip).
    pub span_fraction: f64,
    /// `right`: the station's own section; `left`: the end of the interval below, where the
    /// lay-up, core or non-structural mass changes at the station.
    pub side: Side,
    /// Both anisotropic analyses of that section.
    pub couplings: SectionCouplings,
}

/// The couplings at every station of `cfg`'s blade, and at the left limit of each station
/// where the section's materials change (`spanwise::sample_points` without interior points).
/// Equal sections are analysed once. A blade without stations gives its root and tip, the
/// same section.
pub fn station_couplings(cfg: &BladeConfig) -> Result<Vec<StationCouplings>, StudyError> {
    let blade = cfg.blade_stations()?;
    let mut cache: Vec<(SectionSpec, SectionCouplings)> = Vec::new();
    let mut out = Vec::new();
    for p in spanwise::sample_points(&blade, 0) {
        let spec = blade
            .section_in(p.interval, p.span_fraction)
            .map_err(crate::config::station_error)?;
        let couplings = match cache.iter().find(|(s, _)| *s == spec) {
            Some((_, c)) => *c,
            None => {
                let at = format!("the section at span_fraction {:.4}", p.span_fraction);
                let c = section_couplings(&spec, &at)?;
                cache.push((spec, c));
                c
            }
        };
        out.push(StationCouplings {
            span_fraction: p.span_fraction,
            side: p.side,
            couplings,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sign conversion on a hand-made 4 × 4, about its tension centre (the extension-twist
    /// and bending-twist terms move it off the origin): K_et = K12, K_ft = −K23, K_lt = K24,
    /// EI_fl = −K34; a coupled station takes the 4 × 4's diagonal, a round-off one keeps its own.
    #[test]
    fn beam_signs_of_the_classical_terms() {
        let k = ClassicalStiffness::new([
            [1e8, 2e4, 0.0, 0.0],
            [2e4, 1e4, 3e3, -4e3],
            [0.0, 3e3, 5e4, 6e3],
            [0.0, -4e3, 6e3, 9e5],
        ])
        .unwrap();
        let t = CouplingTerms::of(&k);
        let kt = k.about(k.tension_centre());
        assert_eq!(t.k_extension_torsion, kt.k[0][1]);
        assert_eq!(t.k_flap_torsion, -kt.k[1][2]);
        assert_eq!(t.k_lag_torsion, kt.k[1][3]);
        assert_eq!(t.ei_product, -kt.k[2][3]);
        assert!((t.k_extension_torsion / 2e4 - 1.0).abs() < 0.05);
        assert!(!t.is_round_off());
        let station = BeamStation::default();
        let coupled = t.applied_to(station);
        assert_eq!(
            [coupled.ea, coupled.gj, coupled.ei_flap, coupled.ei_lag],
            [kt.k[0][0], kt.k[1][1], kt.k[2][2], kt.k[3][3]]
        );
        let balanced = CouplingTerms::of(
            &ClassicalStiffness::new([
                [1e8, 0.0, 0.0, 0.0],
                [0.0, 1e4, 0.0, 0.0],
                [0.0, 0.0, 5e4, 0.0],
                [0.0, 0.0, 0.0, 9e5],
            ])
            .unwrap(),
        );
        assert_eq!(balanced.applied_to(station), station);
    }

    /// A bending-twist (CAS) Bo 105 section, four plies at +20° on the upper skin and −20° on
    /// the lower (`examples/blades/cas_bending_twist.toml`): the thin-walled closed form, given
    /// each mid-line edge's own skin, against the warping finite elements of the same section.
    /// The closed form sees the shell wall only (no foam or honeycomb core) as a membrane, so it
    /// is an estimate, not the reference. Measured (2026-12-25): K_ft −1814 against −2005 N m²
    /// (−9.5 %), GJ 3660 against 4085 N m²; the dimensionless coupling K_ft/√(GJ·EI_flap),
    /// which the stiffness the core adds cancels from, 0.4379 against 0.4516 (−3.0 %). Held to
    /// 12 % and 5 %. Given only the upper laminate (a CUS wall) the closed form's K_ft is
    /// a small fraction of this, which the check refuses.
    #[test]
    fn cas_thin_walled_sees_both_skins() {
        let mut spec = SectionSpec::default();
        spec.shell.plies_deg = vec![20.0; 4];
        spec.shell.lower = Some(section::skin::SkinLayup {
            plies_deg: vec![-20.0; 4],
            ply_materials: Vec::new(),
        });
        let c = section_couplings(&spec, "section").unwrap();
        let (fe, tw) = (c.finite_element, c.thin_walled);
        println!("finite element {fe:?}\nthin walled {tw:?}");
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        let ratio =
            |t: &CouplingTerms| t.k_flap_torsion / (t.stiffness[1][1] * t.stiffness[2][2]).sqrt();
        assert!(fe.k_flap_torsion.abs() > 1e3, "{fe:?}");
        assert!(
            rel(tw.k_flap_torsion, fe.k_flap_torsion) < 0.12,
            "{tw:?} against {fe:?}"
        );
        assert!(rel(ratio(&tw), ratio(&fe)) < 0.05, "{tw:?} against {fe:?}");
        let (layout, upper) = spec.layout_and_laminate().unwrap();
        let upper_only = thin_walled::thin_walled_stiffness(&layout.reference_loop(), &[upper]);
        let upper_only = CouplingTerms::of(&upper_only.unwrap());
        println!("thin walled, upper laminate all round {upper_only:?}");
        assert!(upper_only.k_flap_torsion.abs() < 0.2 * fe.k_flap_torsion.abs());
    }
}
