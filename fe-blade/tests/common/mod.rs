//! What the fe-blade tests share: the Bo 105 blade of the paper, and the reading of CalculiX's
//! eigenvalue table.
#![allow(dead_code)] // each test binary uses what it needs

use fe_blade::BladeDescription;

/// The Bo 105 blade of the paper, untwisted ([`BladeDescription::bo105`]: the default section,
/// NACA 23012 with a [±45]s glass-epoxy shell and Rohacell and honeycomb core; l and e₁ of
/// Table 3).
pub fn blade() -> BladeDescription {
    BladeDescription::bo105().expect("the Bo 105 section analyses")
}

/// The frequencies (Hz) of the first "E I G E N V A L U E   O U T P U T" table of a ccx `.dat`
/// file, ω/2π of the rows `validation::cases::calculix::parse_dat_eigenvalues` reads; none
/// when the file has no such table.
pub fn dat_frequencies(text: &str) -> Vec<f64> {
    validation::cases::calculix::parse_dat_eigenvalues(text)
        .map(|rows| {
            rows.iter()
                .map(|&(_, _, w)| w / std::f64::consts::TAU)
                .collect()
        })
        .unwrap_or_default()
}
