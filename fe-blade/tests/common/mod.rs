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

/// The frequencies (Hz) of the "E I G E N V A L U E   O U T P U T" table of a ccx `.dat`
/// file: rows `mode, eigenvalue, rad/time, cycles/time, imaginary`.
pub fn dat_frequencies(text: &str) -> Vec<f64> {
    let mut out = Vec::new();
    let mut inside = false;
    for line in text.lines() {
        if line.contains("E I G E N V A L U E   O U T P U T") {
            inside = true;
            continue;
        }
        if inside && line.contains("P A R T I C I P A T I O N") {
            break;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if inside
            && f.len() == 5
            && f[0].parse::<usize>().is_ok()
            && let Ok(hz) = f[3].parse::<f64>()
        {
            out.push(hz);
        }
    }
    out
}
