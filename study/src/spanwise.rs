//! The section analysis along the span of a blade described by stations, and the Galerkin beam
//! built from it station by station (docs/design.md, "A blade described by stations").
//!
//! Section properties are not linear between stations when chord, thickness or airfoil change
//! (EI grows with the cube of the thickness), so the interpolated section
//! (`section::BladeStations::section_at`) is analysed at the stations and at
//! `galerkin.samples_per_interval` equally spaced points inside each interval; the beam
//! interpolates the properties linearly between these samples. Where the lay-up, core or
//! non-structural mass changes at a station (they are piecewise constant, from the station at or
//! below), both limits are analysed, the interval below's at its end and the station's own, and
//! the beam carries them as a jump (two beam stations at the same r).
//!
//! Offsets: the section properties are about the reference axis at each section; the beam axis
//! is the elastic axis (the shear centres), taken as straight. A non-structural mass on the
//! chord at chord fraction f enters at y = (f_ref − f) c from the reference axis
//! (`galerkin::BeamStation::with_nonstructural_mass`); a point mass's chordwise offset from the
//! reference axis becomes e_p = offset − y_sc from the elastic axis, with y_sc interpolated
//! between the samples.
//!
//! Elastic couplings: each sample's beam station carries the K_et, K_ft, K_lt of the anisotropic
//! analysis matching the configured method, about that section's tension centre
//! ([`crate::couplings`]); they are interpolated linearly like the other properties.

use galerkin::{Beam, BeamStation, PointMass, Twist};
use section::stations::{BladeStations, NonStructuralMass};
use section::{SectionAnalysis, SectionSpec};
use serde::Serialize;

use crate::config::{BladeConfig, SectionMethod};
use crate::couplings::SectionCouplings;
use crate::error::StudyError;

/// Which side of a station a sample describes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// The section of the interval starting here (or an interior point): the right limit.
    Right,
    /// The end of the interval below a station whose lay-up, core or non-structural mass differs
    /// from its own: the left limit.
    Left,
}

/// A span point at which the section is analysed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SamplePoint {
    /// Span fraction (0 root, 1 tip).
    pub span_fraction: f64,
    /// The station interval whose section rules apply (`BladeStations::section_in`).
    pub interval: usize,
    /// The limit taken at a station.
    pub side: Side,
}

/// The span points analysed: each station, `per_interval` equally spaced points inside each
/// interval, and the left limit at each inner station where the section or the non-structural
/// mass jumps. On a blade whose stations all have the same section only the stations are taken.
pub fn sample_points(blade: &BladeStations, per_interval: usize) -> Vec<SamplePoint> {
    let st = &blade.stations;
    let uniform = blade.has_uniform_section();
    let n = if uniform { 0 } else { per_interval };
    let mut out = Vec::new();
    for k in 0..st.len() - 1 {
        let (a, b) = (st[k].span_fraction, st[k + 1].span_fraction);
        out.push(SamplePoint {
            span_fraction: a,
            interval: k,
            side: Side::Right,
        });
        for j in 1..=n {
            out.push(SamplePoint {
                span_fraction: a + (b - a) * j as f64 / (n + 1) as f64,
                interval: k,
                side: Side::Right,
            });
        }
        let last = k + 2 == st.len();
        if last || jumps_at(blade, k + 1) {
            out.push(SamplePoint {
                span_fraction: b,
                interval: k,
                side: if last { Side::Right } else { Side::Left },
            });
        }
    }
    out
}

/// Whether the lay-up, core, mesh or non-structural mass changes at inner station `k`.
fn jumps_at(blade: &BladeStations, k: usize) -> bool {
    let (below, here) = (&blade.stations[k - 1], &blade.stations[k]);
    let (a, b) = (&below.section, &here.section);
    !a.same_materials(b) || a.mesh != b.mesh || below.nonstructural_mass != here.nonstructural_mass
}

/// Both section analyses at one span point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpanSample {
    /// Where, and which limit.
    #[serde(flatten)]
    pub point: SamplePoint,
    /// Distance from the blade root, m.
    pub r_m: f64,
    /// Absolute structural twist, degrees.
    pub twist_deg: f64,
    /// Chord, m.
    pub chord_m: f64,
    /// The non-structural mass carried here.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nonstructural_mass: Option<NonStructuralMass>,
    /// Both analyses of the (structural) section.
    pub paper: section::SectionProperties,
    /// Exact integration with the warping FE.
    pub exact: section::SectionProperties,
    /// The elastic couplings by both anisotropic analyses ([`crate::couplings`]).
    pub couplings: SectionCouplings,
    /// The beam station the Galerkin model uses here (the configured method's properties with
    /// the non-structural mass and the matching couplings), about the elastic axis.
    pub beam: BeamStation,
    /// Chordwise position of the shear centre from the reference axis, m (configured method).
    #[serde(skip)]
    shear_center_y: f64,
}

/// The section analyses along the span of the configured blade (module docs). Equal sections
/// are analysed once.
pub fn spanwise_sections(cfg: &BladeConfig) -> Result<Vec<SpanSample>, StudyError> {
    let blade = cfg.blade_stations()?;
    let length = cfg.blade.flexible_length_m();
    let mut cache: Vec<(SectionSpec, SectionAnalysis, SectionCouplings)> = Vec::new();
    let mut out = Vec::new();
    for p in sample_points(&blade, cfg.galerkin.samples_per_interval) {
        let spec = blade
            .section_in(p.interval, p.span_fraction)
            .map_err(crate::config::station_error)?;
        let (analysis, couplings) = match cache.iter().find(|(s, _, _)| *s == spec) {
            Some((_, a, c)) => (a.clone(), *c),
            None => {
                let at = format!("the section at span_fraction {:.4}", p.span_fraction);
                let a = section::analyze(&spec)
                    .map_err(|e| StudyError::Config(format!("{at}: {e}")))?;
                let c = crate::couplings::section_couplings(&spec, &at)?;
                cache.push((spec.clone(), a.clone(), c));
                (a, c)
            }
        };
        let props = match cfg.galerkin.section_method {
            SectionMethod::Paper => analysis.paper,
            SectionMethod::Exact => analysis.exact,
        };
        let r_m = p.span_fraction * length;
        let nsm = blade.stations[p.interval].nonstructural_mass;
        let mut beam = couplings
            .for_method(cfg.galerkin.section_method)
            .applied_to(BeamStation::from_section(r_m, &props));
        if let Some(m) = nsm {
            let y = (spec.reference_chord_fraction - m.chord_fraction) * spec.chord;
            beam = beam.with_nonstructural_mass(
                m.mass_per_length_kg_m,
                y - props.shear_center_y,
                -props.shear_center_z,
            );
        }
        out.push(SpanSample {
            point: p,
            r_m,
            twist_deg: blade.twist_deg_at(p.span_fraction),
            chord_m: spec.chord,
            nonstructural_mass: nsm,
            paper: analysis.paper,
            exact: analysis.exact,
            couplings,
            beam,
            shear_center_y: props.shear_center_y,
        });
    }
    Ok(out)
}

/// `beam` twisted as the stations say: a twist linear from root to tip (within 1e-9°) as the
/// beam's linear law (pitch = root twist, pretwist = tip − root), any other as the root pitch
/// plus a table of the stations' twists over the root's, interpolated linearly between them
/// (`galerkin::Beam::with_spanwise_twist`), which is the stations' own rule.
pub fn with_station_twist(beam: Beam, blade: &BladeStations) -> Result<Beam, StudyError> {
    let st = &blade.stations;
    let (root, tip) = (st[0].twist_deg, st[st.len() - 1].twist_deg);
    let linear = st
        .iter()
        .all(|s| (s.twist_deg - (root + (tip - root) * s.span_fraction)).abs() <= 1e-9);
    if linear {
        return Ok(beam.with_twist(Twist {
            pretwist_rad: (tip - root).to_radians(),
            pitch_rad: root.to_radians(),
        })?);
    }
    let l = beam.length_m();
    let table = galerkin::spanwise_twist::SpanwiseTwist::new(
        st.iter().map(|s| s.span_fraction * l).collect(),
        st.iter()
            .map(|s| (s.twist_deg - root).to_radians())
            .collect(),
    )?;
    Ok(beam
        .with_twist(Twist {
            pretwist_rad: 0.0,
            pitch_rad: root.to_radians(),
        })?
        .with_spanwise_twist(table)?)
}

/// The Galerkin beam of the samples: one beam station per sample (a left and a right limit at
/// the same r make a jump), the stations' twist and the point masses (offsets from the elastic
/// axis, module docs).
pub fn spanwise_beam(cfg: &BladeConfig, samples: &[SpanSample]) -> Result<Beam, StudyError> {
    let blade = cfg.blade_stations()?;
    let rows: Vec<BeamStation> = samples.iter().map(|s| s.beam).collect();
    let beam = Beam::new(cfg.blade.flexible_length_m(), cfg.blade.root_offset_m, rows)?;
    let beam = with_station_twist(beam, &blade)?;
    with_point_masses(cfg, beam, &blade, |r| shear_center_at(samples, r))
}

/// `beam` with the configured point masses, their offsets moved from the reference axis to the
/// elastic axis by the shear-centre position `y_sc(r)`.
pub(crate) fn with_point_masses(
    cfg: &BladeConfig,
    beam: Beam,
    blade: &BladeStations,
    y_sc: impl Fn(f64) -> f64,
) -> Result<Beam, StudyError> {
    if blade.point_masses.is_empty() {
        return Ok(beam);
    }
    let l = cfg.blade.flexible_length_m();
    let masses = blade
        .point_masses
        .iter()
        .map(|p| {
            let r_m = p.span_fraction * l;
            PointMass {
                r_m,
                mass_kg: p.mass_kg,
                chordwise_offset_m: p.chordwise_offset_m - y_sc(r_m),
                rotary_inertia_kg_m2: p.rotary_inertia_kg_m2,
            }
        })
        .collect();
    Ok(beam.with_point_masses(masses)?)
}

/// The shear centre's chordwise position at r, linear between the samples (the outboard limit
/// at a jump).
fn shear_center_at(samples: &[SpanSample], r: f64) -> f64 {
    let k = samples.partition_point(|s| s.r_m <= r);
    if k == 0 {
        return samples[0].shear_center_y;
    }
    if k == samples.len() {
        return samples[k - 1].shear_center_y;
    }
    let (a, b) = (&samples[k - 1], &samples[k]);
    let t = (r - a.r_m) / (b.r_m - a.r_m);
    a.shear_center_y + t * (b.shear_center_y - a.shear_center_y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use section::skin::SkinLayup;

    /// A change of the lower skin's lay-up alone (a CAS root doubler on the lower skin) is a
    /// jump: the station's left limit is analysed besides its own section; the same blade
    /// without it has none.
    #[test]
    fn a_lower_skin_change_is_a_jump() {
        let mut blade = BladeStations::uniform(SectionSpec::default(), 0.0);
        let mut middle = blade.stations[0].clone();
        middle.span_fraction = 0.5;
        blade.stations.insert(1, middle);
        let lefts = |b: &BladeStations| {
            sample_points(b, 2)
                .iter()
                .filter(|p| p.side == Side::Left)
                .count()
        };
        assert_eq!(lefts(&blade), 0);
        let plies = blade.stations[1].section.shell.plies_deg.clone();
        for st in &mut blade.stations[1..] {
            st.section.shell.lower = Some(SkinLayup {
                plies_deg: plies.iter().map(|a| -a).rev().collect(),
                ply_materials: Vec::new(),
            });
        }
        assert!(jumps_at(&blade, 1));
        assert_eq!(lefts(&blade), 1);
    }
}
