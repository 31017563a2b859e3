//! The study's "Elastic couplings" section: the coupling terms of the blade's section by both
//! anisotropic analyses (of each station for a blade described by stations), and the frequency shift the couplings cause, the Galerkin beam solved
//! twice (as built, and with K_et = K_ft = K_lt = 0, every other property kept;
//! `study::pipeline::ElasticCouplings`). The rule for which analysis feeds the beam is
//! `study::couplings`'.

use std::fmt::Write as _;

use modal::{ModalModel, ModeKind};
use serde::Serialize;
use study::config::{BladeConfig, SectionMethod};
use study::couplings::{CouplingTerms, SectionCouplings, StationCouplings};
use study::pipeline::{self, ElasticCouplings};

use crate::error::RotorfeError;

/// One first-of-family frequency with and without the couplings.
#[derive(Debug, Clone, Serialize)]
pub(super) struct FrequencyShift {
    /// Rotor speed, rad/s.
    pub omega_rad_s: f64,
    /// Mode family (first mode of it).
    pub kind: ModeKind,
    /// With the couplings, Hz.
    pub coupled_hz: f64,
    /// With K_et = K_ft = K_lt = 0, Hz.
    pub uncoupled_hz: f64,
    /// coupled / uncoupled − 1.
    pub relative_shift: f64,
    /// Torsion participation of the coupled mode (flap, lag, torsion, axial fractions sum to 1).
    pub torsion_participation: f64,
}

/// The couplings of the study: the root section's terms and the shifts.
#[derive(Debug, Clone, Serialize)]
pub(super) struct CouplingStudy {
    /// The root section's couplings by both anisotropic analyses (beam sign convention).
    pub root_section: SectionCouplings,
    /// Each station's couplings (and the left limits where the materials change); empty for a
    /// uniform blade.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub stations: Vec<StationCouplings>,
    /// The section method whose anisotropic analysis the beam took them from
    /// (`galerkin.section_method`).
    pub beam_method: SectionMethod,
    /// First flap, lag and torsion frequencies with and without the couplings, per speed.
    pub shifts: Vec<FrequencyShift>,
}

/// Solves the blade's Galerkin beam without its elastic couplings at the speeds of `coupled`
/// (the run's Galerkin models, couplings included) and collects the shifts.
pub(super) fn coupling_study(
    cfg: &BladeConfig,
    section: &section::SectionAnalysis,
    coupled: &[&ModalModel],
) -> Result<CouplingStudy, RotorfeError> {
    let stations = if cfg.blade.stations.is_empty() {
        Vec::new()
    } else {
        study::couplings::station_couplings(cfg)?
    };
    // A blade by stations has its root section's terms as the first station's.
    let root_section = match stations.first() {
        Some(root) => root.couplings,
        None => study::couplings::section_couplings(&cfg.root_section()?, "section")?,
    };
    let beam = pipeline::blade_beam_with(cfg, section, ElasticCouplings::Removed)?;
    let speeds: Vec<f64> = coupled.iter().map(|m| m.rotor_speed_rad_s).collect();
    let uncoupled = pipeline::galerkin_sweep(cfg, &beam, &speeds, cfg.galerkin.modes)?;
    let mut shifts = Vec::new();
    for (with, (_, without)) in coupled.iter().zip(&uncoupled) {
        for kind in [ModeKind::Flap, ModeKind::Lag, ModeKind::Torsion] {
            let (Some(a), Some(b)) = (with.find(kind, 1), without.find(kind, 1)) else {
                continue;
            };
            shifts.push(FrequencyShift {
                omega_rad_s: with.rotor_speed_rad_s,
                kind,
                coupled_hz: a.frequency_hz(),
                uncoupled_hz: b.frequency_hz(),
                relative_shift: a.omega_rad_s / b.omega_rad_s - 1.0,
                torsion_participation: a.participation.torsion,
            });
        }
    }
    Ok(CouplingStudy {
        root_section,
        stations,
        beam_method: cfg.galerkin.section_method,
        shifts,
    })
}

/// The cells of one row of the terms table (after the row's leading cells), each term as
/// `{:.4e}` with a negative zero printed as 0.
fn terms_cells(t: &CouplingTerms) -> String {
    // x + 0.0 is +0.0 for x = −0.0 and x otherwise.
    let e = |x: f64| format!("{:.4e}", x + 0.0);
    format!(
        "{} | {} | {} | {} | {:.2e} |",
        e(t.k_extension_torsion),
        e(t.k_flap_torsion),
        e(t.k_lag_torsion),
        e(t.ei_product),
        t.max_twist_coupling_ratio + 0.0
    )
}

/// One row of the terms table.
fn terms_row(s: &mut String, name: &str, t: &CouplingTerms) {
    let _ = writeln!(s, "| {name} | {}", terms_cells(t));
}

/// The coupling terms of a section by both anisotropic analyses as a Markdown table (beam sign
/// convention, about each analysis's tension centre; `rotorfe section` prints it too).
pub(crate) fn terms_table(c: &SectionCouplings) -> String {
    let mut s = String::from(
        "| analysis | K_et (N m) | K_ft (N m²) | K_lt (N m²) | EI_fl (N m²) | ratio |\n",
    );
    s.push_str("|---|---:|---:|---:|---:|---:|\n");
    terms_row(&mut s, "warping FE", &c.finite_element);
    terms_row(&mut s, "thin-walled closed form", &c.thin_walled);
    s
}

/// The report section (Markdown).
pub(super) fn couplings_md(study: &CouplingStudy, stations: bool) -> String {
    let mut s = String::from("\n## Elastic couplings\n\n");
    let c = &study.root_section;
    let _ = writeln!(
        s,
        "Coupling stiffnesses of the {} section about its tension centre, beam sign convention (K_et = K12, K_ft = −K23, K_lt = K24, EI_fl = −K34 of the classical 4 × 4); the ratio is the largest |K_ij| / √(K_ii K_jj) of K_et, K_ft and K_lt. The Galerkin beam takes the `{}` method's: the warping finite elements with `exact`, the thin-walled closed form with `paper` (docs/design.md, \"Elastic couplings in the study\").\n",
        if stations { "root" } else { "blade's" },
        study.beam_method.name()
    );
    s.push_str(&terms_table(c));
    if !study.stations.is_empty() {
        let _ = writeln!(
            s,
            "\nAlong the span, by the analysis the beam takes (`{}`); `left` is the end of the interval below a station whose materials change:\n",
            study.beam_method.name()
        );
        s.push_str(
            "| span fraction | side | K_et (N m) | K_ft (N m²) | K_lt (N m²) | EI_fl (N m²) | ratio |\n",
        );
        s.push_str("|---:|---|---:|---:|---:|---:|---:|\n");
        for st in &study.stations {
            let t = st.couplings.for_method(study.beam_method);
            let side = match st.side {
                study::spanwise::Side::Right => "station",
                study::spanwise::Side::Left => "left",
            };
            let _ = writeln!(s, "| {:.4} | {side} | {}", st.span_fraction, terms_cells(t));
        }
    }
    if c.for_method(study.beam_method).is_round_off() {
        let _ = writeln!(
            s,
            "\nThe lay-up is balanced: every coupling the beam takes is round-off (ratio below {:.0e}), and so are the shifts below.",
            study::couplings::ROUND_OFF_RATIO
        );
    }
    s.push_str(
        "\nFirst frequencies of the Galerkin beam with the couplings and with K_et = K_ft = K_lt = 0 (every other property kept):\n\n",
    );
    s.push_str(
        "| Ω (rad/s) | mode | coupled (Hz) | uncoupled (Hz) | shift | torsion participation |\n",
    );
    s.push_str("|---:|---|---:|---:|---:|---:|\n");
    for r in &study.shifts {
        let _ = writeln!(
            s,
            "| {:.1} | {} 1 | {:.4} | {:.4} | {:+.3e} | {:.3} |",
            r.omega_rad_s,
            r.kind,
            r.coupled_hz,
            r.uncoupled_hz,
            r.relative_shift,
            r.torsion_participation
        );
    }
    s
}
