//! The element comparison on the Bo 105 blade: C3D8R with the physical
//! stabilization, C3D8R with the stiffness hourglass control k = s·G·Σb²/V (the
//! Abaqus/CalculiX form), C3D8I and C3D8, each on a list of meshes, solved at rest and
//! rotating on one model per (element, mesh) by [`fe_blade::BladeFeModel::solve`]; the
//! first three flap, first two lag and first torsion frequencies are read from the modes' beam
//! labels (`Flap 1`, …, [`modal::ModalModel::find`]) and compared with a reference run (the
//! C3D8I solve on the finest mesh of the run), beside CalculiX's C3D8R and C3D8I on the same
//! exported deck.
//!
//! This module holds the pieces the `elements` binary puts together: the formulations
//! ([`Formulation`]), one in-process case ([`run_case`], what each child process runs), the
//! pairing of ccx eigenvalues with labelled modes ([`pair_nearest`]) and the report
//! ([`ElementsReport`], [`markdown`]).

use std::fmt;
use std::str::FromStr;
use std::time::Instant;

use fe_blade::{BladeFeModel, ElementChoice, HourglassChoice, MeshChoice};
use fe_mesh::inp::InpElementType;
use modal::ModeKind;
use serde::{Deserialize, Serialize};
use study::BladeConfig;

use crate::child::{Measured, own_peak_rss_bytes};
use crate::error::BenchError;

/// The modes compared, in table order: flap 1-3, lag 1-2, torsion 1.
pub const TARGET_MODES: [(ModeKind, usize); 6] = [
    (ModeKind::Flap, 1),
    (ModeKind::Flap, 2),
    (ModeKind::Flap, 3),
    (ModeKind::Lag, 1),
    (ModeKind::Lag, 2),
    (ModeKind::Torsion, 1),
];

/// Column headings of [`TARGET_MODES`].
pub const TARGET_LABELS: [&str; 6] = ["flap 1", "flap 2", "flap 3", "lag 1", "lag 2", "torsion 1"];

/// The rotor speeds of each case, rad/s: at rest and the Bo 105's nominal 44.5 rad/s.
pub const SPEEDS_RAD_S: [f64; 2] = [0.0, 44.5];

/// Modes solved at each speed (enough for torsion 1 on every mesh where the element
/// resolves it; a mode not among them is reported as missing).
pub const N_MODES: usize = 12;

/// One element formulation of the comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Formulation {
    /// C3D8R with the physical stabilization (fe-core's default C3D8R).
    C3d8rPhysical,
    /// C3D8R with the stiffness hourglass control at the configuration's scaling (0.005):
    /// the Abaqus/CalculiX C3D8R.
    C3d8rStiffness,
    /// Incompatible-modes brick.
    C3d8i,
    /// Fully integrated trilinear brick.
    C3d8,
}

impl Formulation {
    /// Every formulation, in table order.
    pub const ALL: [Formulation; 4] = [
        Self::C3d8rPhysical,
        Self::C3d8rStiffness,
        Self::C3d8i,
        Self::C3d8,
    ];

    /// The name on the command line and in reports (`c3d8r`, `c3d8r-stiffness`, `c3d8i`,
    /// `c3d8`).
    pub fn name(self) -> &'static str {
        match self {
            Self::C3d8rPhysical => "c3d8r",
            Self::C3d8rStiffness => "c3d8r-stiffness",
            Self::C3d8i => "c3d8i",
            Self::C3d8 => "c3d8",
        }
    }

    /// A longer description for table rows.
    pub fn description(self) -> &'static str {
        match self {
            Self::C3d8rPhysical => "C3D8R physical",
            Self::C3d8rStiffness => "C3D8R stiffness 0.005",
            Self::C3d8i => "C3D8I",
            Self::C3d8 => "C3D8",
        }
    }

    /// fe-blade's element and hourglass choice.
    pub fn choice(self) -> (ElementChoice, HourglassChoice) {
        match self {
            Self::C3d8rPhysical => (ElementChoice::C3d8r, HourglassChoice::Physical),
            Self::C3d8rStiffness => (ElementChoice::C3d8r, HourglassChoice::Stiffness),
            Self::C3d8i => (ElementChoice::C3d8i, HourglassChoice::Physical),
            Self::C3d8 => (ElementChoice::C3d8, HourglassChoice::Physical),
        }
    }

    /// The CalculiX element of the same formulation, if CalculiX has one: its C3D8R is the
    /// stiffness form, its C3D8I the incompatible-modes brick. ccx's C3D8 is not run (the
    /// fully integrated brick is not part of the comparison with CalculiX).
    pub fn ccx_peer(self) -> Option<InpElementType> {
        match self {
            Self::C3d8rStiffness => Some(InpElementType::C3D8R),
            Self::C3d8i => Some(InpElementType::C3D8I),
            Self::C3d8rPhysical | Self::C3d8 => None,
        }
    }
}

impl fmt::Display for Formulation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Formulation {
    type Err = BenchError;

    /// Parses [`Formulation::name`] (case-insensitive); `c3d8r-physical` is accepted for
    /// `c3d8r`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim().to_ascii_lowercase();
        if t == "c3d8r-physical" {
            return Ok(Self::C3d8rPhysical);
        }
        Self::ALL
            .into_iter()
            .find(|f| f.name() == t)
            .ok_or_else(|| {
                BenchError::invalid("--elements", s, "c3d8r, c3d8r-stiffness, c3d8i or c3d8")
            })
    }
}

/// A mesh of the comparison: the text the user gave and its parsed choice.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshArg {
    /// As given (`coarse`, `300`, `120x6x300`): the row label and the child's argument.
    pub label: String,
    /// The parsed mesh.
    pub choice: MeshChoice,
}

impl FromStr for MeshArg {
    type Err = BenchError;

    /// A preset, an element count or divisions, as [`MeshChoice`]'s parser accepts them; the
    /// error names `--meshes`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let choice = s.parse::<MeshChoice>().map_err(|e| {
            BenchError::invalid(
                "--meshes",
                format!("\"{s}\""),
                format!("a preset, an element count or divisions ({e})"),
            )
        })?;
        Ok(Self {
            label: s.trim().to_string(),
            choice,
        })
    }
}

/// The frequencies of one speed of one case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpeedResult {
    /// Rotor speed, rad/s.
    pub omega_rad_s: f64,
    /// Frequency of each of [`TARGET_MODES`], Hz (f = ω/2π); `None` when that mode is not
    /// among the modes solved.
    pub target_hz: Vec<Option<f64>>,
    /// Every mode solved, Hz, ascending.
    pub all_hz: Vec<f64>,
    /// The beam reading of each mode of `all_hz` (`Flap 1`, `Lag 1`, `Other 1`, …).
    pub labels: Vec<String>,
    /// The Sturm check of the solve passed.
    pub sturm_passed: bool,
}

/// What one (formulation, mesh) case reports from its own process.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseRun {
    /// [`Formulation::name`].
    pub formulation: String,
    /// The mesh as given.
    pub mesh: String,
    /// Elements.
    pub elements: usize,
    /// Free DOFs.
    pub dofs: usize,
    /// Each speed of [`SPEEDS_RAD_S`], in order.
    pub speeds: Vec<SpeedResult>,
    /// Meshing, s.
    pub mesh_seconds: f64,
    /// Assembly of K and M (once, shared by both speeds), s.
    pub assembly_seconds: f64,
    /// Section analysis, model build and both speeds, in process, s.
    pub in_process_seconds: f64,
    /// The process's own peak RSS at the end (`VmHWM`), bytes.
    pub own_peak_rss_bytes: Option<u64>,
}

/// Builds the Bo 105 blade of `study::BladeConfig::bo105()` with `formulation` on `mesh`
/// and solves it at each speed of [`SPEEDS_RAD_S`] for [`N_MODES`] modes on one model
/// (mesh and assembly once; the rotating speed adds the centrifugal prestress, its stress
/// stiffness and the spin softening); the configuration's other FE settings (hourglass
/// scaling 0.005, Lanczos block size) are kept.
pub fn run_case(formulation: Formulation, mesh: &MeshArg) -> Result<CaseRun, BenchError> {
    let t = Instant::now();
    let cfg = BladeConfig::bo105();
    let analysis = study::pipeline::section_analysis(&cfg)?;
    let section = study::pipeline::beam_section(&cfg, &analysis);
    let (element, hourglass) = formulation.choice();
    let spec = fe_blade::FeSpec {
        mesh: mesh.choice,
        element,
        hourglass,
        ..cfg.fe_spec()
    };
    let model = BladeFeModel::build(&cfg.blade_description(section), &spec)?;
    let sols = BladeFeModel::solve(
        model,
        &fe_blade::SolveOptions::sweep(&SPEEDS_RAD_S, N_MODES),
    )?;
    let in_process_seconds = t.elapsed().as_secs_f64();
    let first = sols.first().ok_or_else(|| BenchError::Parse {
        what: "fe_blade sweep".into(),
        detail: "no solution returned".into(),
    })?;
    let speeds = sols
        .iter()
        .zip(SPEEDS_RAD_S)
        .map(|(sol, omega)| SpeedResult {
            omega_rad_s: omega,
            target_hz: TARGET_MODES
                .iter()
                .map(|&(kind, n)| {
                    sol.modal
                        .find(kind, n)
                        .map(|m| m.omega_rad_s / std::f64::consts::TAU)
                })
                .collect(),
            all_hz: sol
                .modal
                .modes
                .iter()
                .map(|m| m.omega_rad_s / std::f64::consts::TAU)
                .collect(),
            labels: sol
                .modal
                .modes
                .iter()
                .map(|m| format!("{:?} {}", m.kind, m.order))
                .collect(),
            sturm_passed: sol.solver.sturm_passed,
        })
        .collect();
    Ok(CaseRun {
        formulation: formulation.name().to_string(),
        mesh: mesh.label.clone(),
        elements: first.blade.mesh.n_elements(),
        dofs: first.dofs,
        speeds,
        mesh_seconds: first.timings.mesh,
        assembly_seconds: first.timings.assembly,
        in_process_seconds,
        own_peak_rss_bytes: own_peak_rss_bytes(),
    })
}

/// The `.inp` deck of the Bo 105 blade on `mesh` with CalculiX element `element`, for
/// `n_modes` modes, clamped at the root, without mode-shape output; and its element count.
pub fn ccx_deck(
    mesh: &MeshArg,
    element: InpElementType,
    n_modes: usize,
) -> Result<(String, usize), BenchError> {
    let cfg = BladeConfig::bo105();
    let analysis = study::pipeline::section_analysis(&cfg)?;
    let description = cfg.blade_description(study::pipeline::beam_section(&cfg, &analysis));
    let spec = description.mesh_spec(mesh.choice)?;
    let blade = fe_mesh::mesh_blade(&spec)?;
    let mats =
        fe_blade::materials::material_constants(&cfg.section, &fe_mesh::MaterialRegion::ALL)?;
    let deck = crate::calculix::blade_deck(&blade.mesh, &mats, element, n_modes, false)?;
    Ok((deck, blade.mesh.n_elements()))
}

/// Elements of the Bo 105 blade mesh `mesh` (meshing only, no assembly).
pub fn mesh_elements(mesh: &MeshArg) -> Result<usize, BenchError> {
    let cfg = BladeConfig::bo105();
    let analysis = study::pipeline::section_analysis(&cfg)?;
    let description = cfg.blade_description(study::pipeline::beam_section(&cfg, &analysis));
    let spec = description.mesh_spec(mesh.choice)?;
    Ok(fe_mesh::mesh_blade(&spec)?.mesh.n_elements())
}

/// For each labelled frequency of `targets` (Hz, `None` = absent), the frequency of
/// `candidates` (Hz) nearest to it in relative terms, |f/f_target − 1|, each candidate used
/// at most once: pairs are fixed in order of increasing relative distance over all
/// (target, candidate) combinations, so two targets never take the same ccx mode.
pub fn pair_nearest(targets: &[Option<f64>], candidates: &[f64]) -> Vec<Option<f64>> {
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for (i, t) in targets.iter().enumerate() {
        let Some(t) = *t else { continue };
        for (j, &c) in candidates.iter().enumerate() {
            let d = (c / t - 1.0).abs();
            if d.is_finite() {
                pairs.push((d, i, j));
            }
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out = vec![None; targets.len()];
    let mut used = vec![false; candidates.len()];
    for (_, i, j) in pairs {
        if out[i].is_none() && !used[j] {
            out[i] = Some(candidates[j]);
            used[j] = true;
        }
    }
    out
}

/// A case as its child process reported it, with the parent's measurement of that process.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeasuredCase {
    /// The child's own report.
    pub run: CaseRun,
    /// Wall time and peak RSS of the child process.
    pub process: Measured,
}

/// What became of one CalculiX run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum CcxStatus {
    /// ccx ran and its eigenvalues were read.
    Ran {
        /// Wall time and peak RSS of the ccx process.
        process: Measured,
        /// Every eigenfrequency ccx printed, Hz, ascending.
        all_hz: Vec<f64>,
        /// [`TARGET_MODES`] paired by [`pair_nearest`] with the rotorfe run of the same
        /// formulation on the same mesh at rest.
        target_hz: Vec<Option<f64>>,
        /// The rotorfe formulation the pairing used.
        paired_with: String,
    },
    /// ccx was not run (the reason).
    Skipped(String),
    /// ccx ran but failed (its reason and output tail).
    Failed(String),
}

/// One CalculiX run (at rest only: ccx's `*FREQUENCY` step here has no prestress).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CcxCase {
    /// `C3D8R` or `C3D8I`.
    pub element: String,
    /// The mesh as given.
    pub mesh: String,
    /// Elements of the deck.
    pub elements: usize,
    /// Equations ccx solved.
    pub equations: Option<usize>,
    /// The outcome.
    pub status: CcxStatus,
}

/// The whole comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ElementsReport {
    /// The meshes, in the order run.
    pub meshes: Vec<String>,
    /// Threads of each child process (`RAYON_NUM_THREADS`) and of ccx.
    pub threads: usize,
    /// `/proc/loadavg` before the first and after the last run.
    pub load_average: [Option<String>; 2],
    /// The cases, formulation-major in [`Formulation::ALL`] order, meshes in the given order.
    pub cases: Vec<MeasuredCase>,
    /// The CalculiX runs.
    pub ccx: Vec<CcxCase>,
    /// ccx's version line, if it ran.
    pub ccx_version: Option<String>,
}

impl ElementsReport {
    /// The reference case: C3D8I on the mesh with the most elements among the C3D8I cases;
    /// `None` without a C3D8I case.
    pub fn reference(&self) -> Option<&MeasuredCase> {
        self.cases
            .iter()
            .filter(|c| c.run.formulation == Formulation::C3d8i.name())
            .max_by_key(|c| c.run.elements)
    }
}

/// 100·(f/f_ref − 1), percent.
pub fn percent_difference(f: f64, reference: f64) -> f64 {
    100.0 * (f / reference - 1.0)
}

fn cell(f: Option<f64>, reference: Option<f64>) -> String {
    match (f, reference) {
        (Some(f), Some(r)) => format!("{f:.4} ({:+.2} %)", percent_difference(f, r)),
        (Some(f), None) => format!("{f:.4}"),
        (None, _) => "—".into(),
    }
}

fn gib(bytes: Option<u64>) -> String {
    bytes.map_or("—".into(), |b| {
        format!("{:.2}", b as f64 / (1u64 << 30) as f64)
    })
}

/// The report as markdown: one table per speed (rows formulation × mesh, the six
/// frequencies with the % difference against the reference, DOFs, assembly and total
/// seconds, peak GiB), the ccx rows in the at-rest table, then the run's conditions.
pub fn markdown(r: &ElementsReport) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let reference = r.reference();
    let ref_label = reference.map_or_else(
        || "no C3D8I case in this run: no % differences".to_string(),
        |c| {
            format!(
                "reference = rotorfe C3D8I on the finest mesh of this run ({}, {} elements)",
                c.run.mesh, c.run.elements
            )
        },
    );
    let _ = writeln!(
        s,
        "## Element comparison on the Bo 105 blade: meshes {}\n",
        r.meshes.join(", ")
    );
    for (k, &omega) in SPEEDS_RAD_S.iter().enumerate() {
        let _ = writeln!(
            s,
            "### Ω = {omega} rad/s{} — frequencies, Hz ({ref_label})\n",
            if omega == 0.0 { " (at rest)" } else { "" }
        );
        let ref_hz: Vec<Option<f64>> = (0..TARGET_MODES.len())
            .map(|i| reference.and_then(|c| c.run.speeds.get(k)?.target_hz[i]))
            .collect();
        let _ = writeln!(
            s,
            "| element | mesh | elements | DOFs | {} | assembly s | total s | peak GiB |",
            TARGET_LABELS.join(" | ")
        );
        let _ = writeln!(s, "|---|---|---:|---:|{}---:|---:|---:|", "---:|".repeat(6));
        for c in &r.cases {
            let Some(sp) = c.run.speeds.get(k) else {
                continue;
            };
            let name = c
                .run
                .formulation
                .parse::<Formulation>()
                .map_or(c.run.formulation.clone(), |f| f.description().to_string());
            let cells: Vec<String> = sp
                .target_hz
                .iter()
                .zip(&ref_hz)
                .map(|(&f, &rf)| cell(f, rf))
                .collect();
            let _ = writeln!(
                s,
                "| {name}{} | {} | {} | {} | {} | {:.2} | {:.1} | {} |",
                if sp.sturm_passed {
                    ""
                } else {
                    " (Sturm FAILED)"
                },
                c.run.mesh,
                c.run.elements,
                c.run.dofs,
                cells.join(" | "),
                c.run.assembly_seconds,
                c.process.seconds,
                gib(c.process.peak_rss_bytes),
            );
        }
        if k == 0 {
            for c in &r.ccx {
                match &c.status {
                    CcxStatus::Ran {
                        process, target_hz, ..
                    } => {
                        let cells: Vec<String> = target_hz
                            .iter()
                            .zip(&ref_hz)
                            .map(|(&f, &rf)| cell(f, rf))
                            .collect();
                        let _ = writeln!(
                            s,
                            "| CalculiX {} | {} | {} | {} | {} | | {:.1} | {} |",
                            c.element,
                            c.mesh,
                            c.elements,
                            c.equations.map_or("—".into(), |e| e.to_string()),
                            cells.join(" | "),
                            process.seconds,
                            gib(process.peak_rss_bytes),
                        );
                    }
                    CcxStatus::Skipped(why) | CcxStatus::Failed(why) => {
                        let first = why.lines().next().unwrap_or_default();
                        let what = if matches!(c.status, CcxStatus::Failed(_)) {
                            "failed"
                        } else {
                            "not run"
                        };
                        let _ = writeln!(
                            s,
                            "| CalculiX {} | {} | {} | | {what}: {first} |{} | | |",
                            c.element,
                            c.mesh,
                            c.elements,
                            " |".repeat(5)
                        );
                    }
                }
            }
        }
        s.push('\n');
    }
    let _ = writeln!(
        s,
        "Each rotorfe row is one child process (`elements --only-case`): Bo 105 blade of \
         `BladeConfig::bo105()`, mesh and assembly once, then {N_MODES} modes at Ω = 0 and at \
         44.5 rad/s (centrifugal prestress, stress stiffness, spin softening) on the same model. \
         Frequencies are read from the modes' beam labels (`Flap n`, `Lag n`, `Torsion n`); \
         — = not among the {N_MODES} modes. Total s and peak GiB are the child's wall time and \
         peak RSS ({}), section analysis and both speeds included; assembly s is K and M once.",
        r.cases
            .first()
            .map_or("—", |c| c.process.rss_method.label())
    );
    let _ = writeln!(
        s,
        "\nCalculiX rows (at rest only): ccx ({}) on the same exported deck ({N_MODES} modes, \
         SPOOLES + ARPACK shift-invert), C3D8R with its default hourglass control, the \
         stiffness form of rotorfe's `c3d8r-stiffness`. Its eigenvalues carry no beam labels: \
         each of the six modes is paired with the ccx frequency **nearest** to the labelled \
         mode of the same formulation and mesh in rotorfe (C3D8R ↔ c3d8r-stiffness, C3D8I ↔ \
         c3d8i), each ccx mode used once; DOFs for ccx are its equations (C3D8I keeps the \
         incompatible modes as extra unknowns).",
        r.ccx_version.as_deref().unwrap_or("(not run)")
    );
    let _ = writeln!(
        s,
        "\nThreads per process: {}. Load average before / after: {} / {} — other builds share \
         the machine, so times are indicative; frequencies do not depend on the load.",
        r.threads,
        r.load_average[0].as_deref().unwrap_or("—"),
        r.load_average[1].as_deref().unwrap_or("—"),
    );
    s
}

/// `/proc/loadavg`, trimmed (`None` where it cannot be read).
pub fn load_average() -> Option<String> {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .map(|s| s.trim().to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference: the names documented on Formulation::name, round-tripped; an unknown name is
    // a typed error naming the option and the value.
    #[test]
    fn formulation_names_round_trip() {
        for f in Formulation::ALL {
            assert_eq!(f.name().parse::<Formulation>().unwrap(), f);
        }
        let e = "c3d20".parse::<Formulation>().unwrap_err().to_string();
        assert!(e.contains("--elements") && e.contains("c3d20"), "{e}");
        let e = "huge".parse::<MeshArg>().unwrap_err().to_string();
        assert!(e.contains("--meshes") && e.contains("huge"), "{e}");
    }

    // Reference: hand-worked assignment. Targets 1.0 and 1.05 with candidates 1.04, 1.2 and
    // 0.99: the closest pair overall is (1.05, 1.04) at 0.95 %, then (1.0, 0.99) at 1 %; 1.04
    // would be nearest to 1.0 too (4 %) but is taken. An absent target stays absent.
    #[test]
    fn nearest_pairing_uses_each_candidate_once() {
        let p = pair_nearest(&[Some(1.0), Some(1.05), None], &[1.04, 1.2, 0.99]);
        assert_eq!(p, vec![Some(0.99), Some(1.04), None]);
        assert_eq!(pair_nearest(&[Some(1.0)], &[]), vec![None]);
    }
}
