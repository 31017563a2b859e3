//! Reading a beam from any of the files rotorfe accepts, recognized by content (the `.dat`
//! extension is shared by all of OpenFAST's and BModes' files, so the name cannot tell them
//! apart):
//!
//! | the file has a parameter line … | it is read as |
//! |---|---|
//! | `TipRad` and `BldFile(1)` (or `BldFile1`) | an ElastoDyn main input file: l = TipRad − HubRad, e1 = HubRad, the blade file named by `BldFile(1)` ([`crate::elastodyn`]) |
//! | `sec_props_file` | a BModes main file and the section file it names ([`crate::bmodes`]) |
//! | `NBlInpSt` or `n_secs` | a bare ElastoDyn blade or BModes section file: refused, since it holds no blade length; give the main file |
//! | none of these | a rotorfe beam file (TOML, [`crate::beam_file`]) |
//!
//! A tip mass (`TipMass(1)`, `tip_mass`) other than 0 is refused: this beam has no point
//! masses. ElastoDyn's `PreCone` and the BModes `precone` are not modelled (the beam is
//! straight and radial) and are ignored.

use std::path::Path;

use crate::beam::Beam;
use crate::bmodes::BModesBlade;
use crate::elastodyn::{ElastoDynBlade, ElastoDynOptions};
use crate::error::{GalerkinError, Result};
use crate::fast_input::InputLines;

/// The format of a beam file (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BeamFormat {
    /// A rotorfe beam file (TOML).
    Toml,
    /// An OpenFAST ElastoDyn main input file naming the blade file.
    ElastoDynMain,
    /// An ElastoDyn blade file on its own.
    ElastoDynBlade,
    /// A BModes main file naming the section-properties file.
    BModesMain,
    /// A BModes section-properties file on its own.
    BModesSections,
}

impl BeamFormat {
    /// The format of file text `text` (module docs).
    pub fn detect(text: &str) -> Self {
        let l = InputLines::new("", text);
        let has = |label: &str| l.find(label).is_some();
        if has("TipRad") && (has("BldFile(1)") || has("BldFile1")) {
            Self::ElastoDynMain
        } else if has("sec_props_file") {
            Self::BModesMain
        } else if has("NBlInpSt") {
            Self::ElastoDynBlade
        } else if has("n_secs") {
            Self::BModesSections
        } else {
            Self::Toml
        }
    }
}

/// Reads the beam of `path` in whichever format it is (module docs); ElastoDyn's missing
/// properties are filled by `options`.
pub fn read_beam(path: impl AsRef<Path>, options: &ElastoDynOptions) -> Result<Beam> {
    let path = path.as_ref();
    let name = path.display().to_string();
    if path.is_dir() {
        return Err(GalerkinError::Io {
            path: name,
            message: "a directory; expected a beam properties file (a rotorfe beam TOML, an \
                      ElastoDyn main input file or a BModes main file)"
                .into(),
        });
    }
    let text = std::fs::read_to_string(path).map_err(|e| GalerkinError::Io {
        path: name.clone(),
        message: e.to_string(),
    })?;
    match BeamFormat::detect(&text) {
        BeamFormat::Toml => Beam::from_toml_str(&text),
        BeamFormat::BModesMain => BModesBlade::read(path)?.to_beam(),
        BeamFormat::ElastoDynMain => elastodyn_main(path, &name, &text, options),
        f => {
            let (label, main) = if f == BeamFormat::ElastoDynBlade {
                (
                    "NBlInpSt",
                    "the ElastoDyn main input file (its TipRad, HubRad and BldFile(1) lines)",
                )
            } else {
                (
                    "n_secs",
                    "the BModes main file (.bmi, its radius, hub_rad and sec_props_file lines)",
                )
            };
            let l = InputLines::new(&name, &text);
            let line = l.find(label).map_or(0, |(i, _)| i);
            Err(l.error(
                line,
                label,
                "a blade file without the blade length",
                &format!("{main}, which gives the length and names this file"),
            ))
        }
    }
}

fn elastodyn_main(path: &Path, name: &str, text: &str, options: &ElastoDynOptions) -> Result<Beam> {
    let l = InputLines::new(name, text);
    let (ti, tip) = l.required("TipRad", "the tip radius in m")?;
    let (hi, hub) = l.required("HubRad", "the hub radius in m")?;
    if hub < 0.0 {
        return Err(l.error(
            hi,
            "HubRad",
            &hub.to_string(),
            "a non-negative hub radius in m",
        ));
    }
    if tip <= hub {
        return Err(l.error(
            ti,
            "TipRad",
            &tip.to_string(),
            &format!("a tip radius above HubRad = {hub} m"),
        ));
    }
    if let Some((i, m)) = l.number("TipMass(1)")?.filter(|(_, m)| *m != 0.0) {
        return Err(l.error(
            i,
            "TipMass(1)",
            &m.to_string(),
            "0 kg (this beam has no point masses)",
        ));
    }
    let (bi, blade) = l
        .string("BldFile(1)")
        .or_else(|| l.string("BldFile1"))
        .ok_or_else(|| {
            l.error(
                l.lines.len(),
                "BldFile(1)",
                "missing",
                "the name of the blade file",
            )
        })?;
    let blade_path = path.parent().unwrap_or(Path::new(".")).join(&blade);
    let blade = ElastoDynBlade::read(&blade_path).map_err(|e| match e {
        GalerkinError::Io { message, .. } => l.error(
            bi,
            "BldFile(1)",
            &blade,
            &format!("a readable blade file next to the main file ({message})"),
        ),
        other => other,
    })?;
    blade.to_beam(tip - hub, hub, options)
}
