//! CalculiX (`ccx`) on rotorfe's exported blade: the `.inp` deck from fe-mesh's writer with
//! the same element type and materials, a `*FREQUENCY` step for the same number of modes, the
//! run in a work directory with both solvers' thread counts set, and the eigenvalue table of
//! its `.dat` file ("E I G E N V A L U E   O U T P U T": mode, eigenvalue ω², ω in rad/time,
//! f in cycles/time, imaginary part).

use std::path::Path;

use fe_mesh::Mesh;
use fe_mesh::inp::{InpElementType, InpMaterial, InpOptions};
use serde::{Deserialize, Serialize};

use crate::child::{Measured, TimedLine, run_measured, tail, which};
use crate::error::BenchError;

/// The program name looked up on the `PATH`.
pub const CCX: &str = "ccx";

/// The `*NODE FILE` request of fe-mesh's deck (nodal displacements of every mode to `.frd`).
const NODE_FILE_REQUEST: &str = "*NODE FILE\nU\n";

/// The `.inp` element type of a rotorfe element name (`c3d8i`, `c3d8r`, `c3d8`).
pub fn inp_element_type(name: &str) -> Result<InpElementType, BenchError> {
    match name {
        "c3d8i" => Ok(InpElementType::C3D8I),
        "c3d8r" => Ok(InpElementType::C3D8R),
        "c3d8" => Ok(InpElementType::C3D8),
        other => Err(BenchError::invalid(
            "--element",
            other,
            "c3d8i, c3d8r or c3d8",
        )),
    }
}

/// The deck of a clamped (`root`) natural-frequency analysis of `mesh` for `n_modes` modes.
/// With `write_shapes == false` the `*NODE FILE` request is removed: ccx then writes only the
/// eigenvalues (`.dat`) and its eigenvector file, not the formatted `.frd` mode shapes, which
/// rotorfe does not write either.
pub fn blade_deck(
    mesh: &Mesh,
    materials: &[InpMaterial],
    element: InpElementType,
    n_modes: usize,
    write_shapes: bool,
) -> Result<String, BenchError> {
    let options = InpOptions {
        heading: format!(
            "rotorfe peer run: Bo 105 blade, {} elements, {n_modes} modes",
            mesh.n_elements()
        ),
        element_type: element,
        clamped_node_set: "root".into(),
        n_modes,
    };
    let deck = fe_mesh::inp::inp_string(mesh, materials, &options)?;
    if write_shapes {
        return Ok(deck);
    }
    if !deck.contains(NODE_FILE_REQUEST) {
        return Err(BenchError::Parse {
            what: "fe-mesh .inp deck".into(),
            detail: "no \"*NODE FILE\\nU\" request to remove".into(),
        });
    }
    Ok(deck.replacen(NODE_FILE_REQUEST, "", 1))
}

/// One row of the ccx eigenvalue table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CcxEigenvalue {
    /// Mode number (1-based).
    pub mode: usize,
    /// Eigenvalue ω², (rad/s)².
    pub eigenvalue: f64,
    /// Angular frequency ω, rad/s.
    pub omega_rad_s: f64,
    /// Frequency f = ω / 2π, Hz.
    pub frequency_hz: f64,
}

/// The rows of the first "E I G E N V A L U E   O U T P U T" table of a ccx `.dat` file, read
/// by the validation crate's parser ([`validation::cases::calculix::parse_dat_eigenvalues`]);
/// the frequency is ω/2π.
pub fn parse_dat_eigenvalues(dat: &str) -> Result<Vec<CcxEigenvalue>, BenchError> {
    let rows =
        validation::cases::calculix::parse_dat_eigenvalues(dat).map_err(|e| BenchError::Parse {
            what: "ccx .dat file".into(),
            detail: e.to_string(),
        })?;
    Ok(rows
        .into_iter()
        .map(|(mode, eigenvalue, omega_rad_s)| CcxEigenvalue {
            mode,
            eigenvalue,
            omega_rad_s,
            frequency_hz: omega_rad_s / std::f64::consts::TAU,
        })
        .collect())
}

/// The lines of ccx's standard output that say which solver and how many threads it used
/// (e.g. "Using up to 2 cpu(s) for spooles.", "Factoring the system of equations using the
/// symmetric spooles solver"), each once, in order.
pub fn solver_notes(stdout: &str) -> Vec<String> {
    let keys = [
        "cpu(s)",
        "spooles",
        "pardiso",
        "arpack",
        "Lanczos",
        "eigenvalue",
        "solver",
    ];
    let mut out: Vec<String> = Vec::new();
    for line in stdout.lines().map(str::trim) {
        let lower = line.to_ascii_lowercase();
        if keys.iter().any(|k| lower.contains(&k.to_ascii_lowercase()))
            && !out.iter().any(|l| l == line)
            && out.len() < 12
        {
            out.push(line.to_string());
        }
    }
    out
}

/// ccx's own "Total CalculiX Time: T" from its standard output, s.
pub fn total_calculix_time(stdout: &str) -> Option<f64> {
    stdout
        .lines()
        .find_map(|l| l.trim().strip_prefix("Total CalculiX Time:"))
        .and_then(|v| v.trim().parse().ok())
}

/// The number that follows the line `key` in ccx's standard output ("number of equations",
/// "number of nonzero lower triangular matrix elements": ccx prints the value on the next line).
pub fn number_after(stdout: &str, key: &str) -> Option<usize> {
    let mut lines = stdout.lines().map(str::trim);
    lines.find(|l| l.starts_with(key))?;
    lines.find(|l| !l.is_empty())?.parse().ok()
}

/// The markers of ccx's phases in its standard output, in order, with the phase each one
/// closes.
const PHASE_MARKERS: [(&str, &str); 5] = [
    ("STEP ", "reading the deck"),
    ("Determining the structure of the matrix", "preprocessing"),
    (
        "Factoring the system of equations",
        "matrix structure, assembly of K and M",
    ),
    (
        "Calculating the eigenvalues and the eigenmodes",
        "SPOOLES factorization",
    ),
    ("U^T*M*U", "ARPACK shift-invert iterations"),
];

/// ccx's phases from the arrival times of its (unbuffered) output lines: each phase ends when
/// the next marker line appears ("STEP", "Determining the structure of the matrix",
/// "Factoring the system of equations", "Calculating the eigenvalues and the eigenmodes", the
/// first "U^T*M*U" check), and the last, "eigenvectors, output", ends at `total_seconds`.
/// Phases whose marker is missing are merged into the next one found.
pub fn ccx_phases(lines: &[TimedLine], total_seconds: f64) -> Vec<(String, f64)> {
    let mut out = Vec::new();
    let mut last = 0.0;
    let mut from = 0;
    let mut pending: Vec<&str> = Vec::new();
    for (marker, phase) in PHASE_MARKERS {
        pending.push(phase);
        if let Some(i) = lines[from..]
            .iter()
            .position(|l| l.text.trim_start().starts_with(marker))
        {
            let t = lines[from + i].seconds;
            out.push((pending.join(" + "), t - last));
            pending.clear();
            last = t;
            from += i;
        }
    }
    pending.push("eigenvectors, output");
    out.push((pending.join(" + "), (total_seconds - last).max(0.0)));
    out
}

/// What a ccx run produced.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CcxRun {
    /// Wall time, peak RSS and exit status.
    pub measured: Measured,
    /// The eigenvalue table (empty if ccx failed).
    pub eigenvalues: Vec<CcxEigenvalue>,
    /// ccx's own total time, s.
    pub ccx_reported_seconds: Option<f64>,
    /// Equations of ccx's system (for C3D8I these include the incompatible-mode DOFs, which
    /// ccx keeps as extra nodes instead of condensing them element by element).
    pub equations: Option<usize>,
    /// Nonzeros of the lower triangle of ccx's matrix.
    pub matrix_nonzeros_lower: Option<usize>,
    /// Solver and thread lines of its output.
    pub solver_notes: Vec<String>,
    /// Phases and their wall seconds (see [`ccx_phases`]).
    pub phases: Vec<(String, f64)>,
    /// Why the run failed (exit status, `*ERROR` lines, the tail of its output), if it did.
    pub failure: Option<String>,
}

/// Runs `ccx -i job` on `dir/job.inp` with `threads` threads for the equation solver and the
/// other parallel parts (`OMP_NUM_THREADS`, `CCX_NPROC_EQUATION_SOLVER`,
/// `CCX_NPROC_STIFFNESS`, `CCX_NPROC_RESULTS`), under `stdbuf -o0` when available so that its
/// output lines time its phases. `Ok(None)` when ccx is not on the PATH.
pub fn run_ccx(dir: &Path, threads: usize) -> Result<Option<CcxRun>, BenchError> {
    if which(CCX).is_none() {
        return Ok(None);
    }
    let (program, args): (&str, Vec<String>) = if which("stdbuf").is_some() {
        (
            "stdbuf",
            vec!["-o0".into(), CCX.into(), "-i".into(), "job".into()],
        )
    } else {
        (CCX, vec!["-i".into(), "job".into()])
    };
    let n = threads.to_string();
    let env = [
        ("OMP_NUM_THREADS", n.clone()),
        ("CCX_NPROC_EQUATION_SOLVER", n.clone()),
        ("CCX_NPROC_STIFFNESS", n.clone()),
        ("CCX_NPROC_RESULTS", n),
    ];
    let (out_path, err_path) = (dir.join("ccx.stdout"), dir.join("ccx.stderr"));
    let Some((measured, lines)) =
        run_measured(program, &args, dir, &env, &out_path, &err_path, true)?
    else {
        return Ok(None);
    };
    let stdout = lines
        .iter()
        .map(|l| l.text.as_str())
        .collect::<Vec<_>>()
        .join("\n");
    let stderr = std::fs::read_to_string(&err_path).unwrap_or_default();
    let dat = std::fs::read_to_string(dir.join("job.dat"));
    let errors: Vec<&str> = stdout
        .lines()
        .filter(|l| l.contains("*ERROR"))
        .take(5)
        .collect();
    let parsed = dat
        .map_err(|e| format!("no job.dat ({e})"))
        .and_then(|d| parse_dat_eigenvalues(&d).map_err(|e| e.to_string()));
    let failure = match (&parsed, measured.success() && errors.is_empty()) {
        (Ok(_), true) => None,
        (p, _) => Some(format!(
            "exit status {:?}{}; {}{}; stdout tail:\n{}\nstderr tail:\n{}",
            measured.exit_code,
            measured.signal.map_or(String::new(), |s| format!(
                ", killed by signal {s}{}",
                if s == 9 {
                    " (SIGKILL: out of memory?)"
                } else {
                    ""
                }
            )),
            errors.join(" | "),
            p.as_ref()
                .err()
                .map(|e| format!(" {e}"))
                .unwrap_or_default(),
            tail(&stdout, 15),
            tail(&stderr, 15)
        )),
    };
    Ok(Some(CcxRun {
        measured,
        eigenvalues: parsed.unwrap_or_default(),
        ccx_reported_seconds: total_calculix_time(&stdout),
        equations: number_after(&stdout, "number of equations"),
        matrix_nonzeros_lower: number_after(
            &stdout,
            "number of nonzero lower triangular matrix elements",
        ),
        solver_notes: solver_notes(&stdout),
        phases: ccx_phases(&lines, measured.seconds),
        failure,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference: the head and tail of job.dat as ccx 2.20 (Debian calculix-ccx) wrote it for the
    // coarse Bo 105 blade, C3D8I, 20 modes, on this machine (rows 1-3 and 20 kept), followed by
    // the next table, which must end the parse. Values are the printed digits.
    const DAT: &str = "
     E I G E N V A L U E   O U T P U T

 MODE NO    EIGENVALUE                       FREQUENCY   
                                     REAL PART            IMAGINARY PART
                           (RAD/TIME)      (CYCLES/TIME     (RAD/TIME)

      1   0.2406915E+02   0.4906032E+01   0.7808192E+00   0.0000000E+00
      2   0.9417225E+03   0.3068750E+02   0.4884067E+01   0.0000000E+00
      3   0.1164829E+04   0.3412960E+02   0.5431894E+01   0.0000000E+00
     20   0.2271241E+07   0.1507064E+04   0.2398566E+03   0.0000000E+00

     P A R T I C I P A T I O N   F A C T O R S

      1   0.1E+00   0.2E+00   0.3E+00   0.4E+00
";

    #[test]
    fn parses_the_ccx_eigenvalue_table() {
        let rows = parse_dat_eigenvalues(DAT).unwrap();
        assert_eq!(rows.len(), 4, "the participation table must not be read");
        assert_eq!(rows[3].mode, 20);
        assert_eq!(rows[0].eigenvalue, 24.06915);
        assert_eq!(rows[1].omega_rad_s, 30.68750);
        // ccx's own frequency column, 0.2398566E+03, to its 7 printed digits
        assert!((rows[3].frequency_hz / 239.8566 - 1.0).abs() < 1e-6);
        // Internal consistency of ccx's columns: ω² = eigenvalue and f = ω/2π to 7 digits.
        for r in &rows {
            assert!((r.omega_rad_s.powi(2) / r.eigenvalue - 1.0).abs() < 1e-6);
            assert!((r.omega_rad_s / std::f64::consts::TAU / r.frequency_hz - 1.0).abs() < 1e-6);
        }
        assert!(parse_dat_eigenvalues("no table here").is_err());
        let empty = "     E I G E N V A L U E   O U T P U T\n\n MODE NO\n";
        let e = parse_dat_eigenvalues(empty).unwrap_err().to_string();
        assert!(e.contains("no rows"), "{e}");
    }

    // Reference: lines of ccx 2.20's standard output for the same run (copied), with
    // hand-set arrival times; phase durations are the differences of those times.
    #[test]
    fn reads_equations_solver_lines_and_phases_from_ccx_output() {
        let text = [
            (0.1, " STEP            1"),
            (0.2, " Frequency analysis was selected"),
            (0.3, " Determining the structure of the matrix:"),
            (
                0.3,
                " Using up to 2 cpu(s) for setting up the structure of the matrix.",
            ),
            (0.3, " number of equations"),
            (0.3, " 38628"),
            (0.3, " number of nonzero lower triangular matrix elements"),
            (0.3, " 1141866"),
            (
                0.5,
                " Factoring the system of equations using the symmetric spooles solver",
            ),
            (0.5, " Using up to 2 cpu(s) for spooles."),
            (1.5, " Calculating the eigenvalues and the eigenmodes"),
            (9.5, "U^T*M*U=1.000000 for eigenmode 1"),
            (9.6, "U^T*M*U=1.000000 for eigenmode 2"),
            (9.7, " Total CalculiX Time: 9.912345"),
        ];
        let lines: Vec<TimedLine> = text
            .iter()
            .map(|&(seconds, t)| TimedLine {
                seconds,
                text: t.into(),
            })
            .collect();
        let stdout: String = text.iter().map(|(_, t)| format!("{t}\n")).collect();
        assert_eq!(number_after(&stdout, "number of equations"), Some(38628));
        assert_eq!(
            number_after(
                &stdout,
                "number of nonzero lower triangular matrix elements"
            ),
            Some(1141866)
        );
        assert_eq!(total_calculix_time(&stdout), Some(9.912345));
        let notes = solver_notes(&stdout);
        assert!(
            notes
                .iter()
                .any(|l| l == "Using up to 2 cpu(s) for spooles.")
        );
        assert!(notes.iter().any(|l| l.contains("symmetric spooles solver")));
        let phases = ccx_phases(&lines, 10.0);
        let expect = [
            ("reading the deck", 0.1),
            ("preprocessing", 0.2),
            ("matrix structure, assembly of K and M", 0.2),
            ("SPOOLES factorization", 1.0),
            ("ARPACK shift-invert iterations", 8.0),
            ("eigenvectors, output", 0.5),
        ];
        assert_eq!(phases.len(), expect.len(), "{phases:?}");
        for ((name, secs), (want, t)) in phases.iter().zip(expect) {
            assert_eq!(name, want);
            assert!((secs - t).abs() < 1e-12, "{name}: {secs} vs {t}");
        }
        // A missing marker merges its phase into the next one.
        let merged = ccx_phases(&lines[..8], 1.0);
        assert_eq!(
            merged.last().unwrap().0,
            "matrix structure, assembly of K and M + SPOOLES factorization + ARPACK shift-invert iterations + eigenvectors, output"
        );
    }

    // Reference: fe-mesh's writer (fe_mesh::inp) puts "*NODE FILE\nU" in the step; without
    // shapes it must be gone and the *FREQUENCY count must be the requested one.
    #[test]
    fn deck_has_the_frequency_step_and_optionally_no_node_file() {
        let mut mesh = Mesh::block([0.0; 3], [1.0, 0.1, 0.1], [4, 1, 1], "steel");
        let root = mesh.node_sets["x_min"].clone();
        mesh.node_sets.insert("root".into(), root);
        let mats = [InpMaterial {
            name: "steel".into(),
            density: 7800.0,
            elastic: fe_mesh::inp::Elastic::Isotropic { e: 210e9, nu: 0.3 },
        }];
        let deck = blade_deck(&mesh, &mats, InpElementType::C3D8I, 7, false).unwrap();
        assert!(
            deck.contains("*FREQUENCY\n7\n") && !deck.contains("*NODE FILE"),
            "{deck}"
        );
        assert!(deck.contains("TYPE=C3D8I"));
        let with = blade_deck(&mesh, &mats, InpElementType::C3D8R, 7, true).unwrap();
        assert!(with.contains("*NODE FILE\nU\n") && with.contains("TYPE=C3D8R"));
        assert!(inp_element_type("c3d20").is_err());
    }
}
