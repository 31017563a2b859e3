//! `elements`: which element for the Bo 105 blade. C3D8R (physical stabilization), C3D8R
//! (stiffness hourglass, the Abaqus/CalculiX form), C3D8I and C3D8 on each mesh, every
//! (element, mesh) solved at rest and at 44.5 rad/s in its own child process (wall time and
//! peak RSS are the child's), beside CalculiX's C3D8R and C3D8I at rest on the same deck.
//!
//! ```text
//! elements [--meshes coarse,medium,fine] [--elements c3d8r,c3d8r-stiffness,c3d8i,c3d8]
//!          [--ccx | --no-ccx] [--ccx-max-mesh medium] [--ccx-elements c3d8r,c3d8i]
//!          [--threads T] [--out-dir benches/results] [--no-write] [--json] [--workdir DIR]
//! ```
//!
//! The markdown is written to `<out-dir>/elements-<meshes>.md` (meshes joined by `-`).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The same allocator as the `rotorfe` binary (fe_eigen::huge_pages), so that the solves
/// measured here are the ones the command line runs.
#[global_allocator]
static ALLOCATOR: fe_eigen::huge_pages::HugePageAllocator = fe_eigen::huge_pages::HugePageAllocator;

use benches::calculix::{self, CCX};
use benches::child::{run_measured, tail, which};
use benches::elements::{
    self, CcxCase, CcxStatus, ElementsReport, Formulation, MeasuredCase, MeshArg, N_MODES,
};
use benches::error::BenchError;
use clap::Parser;
use fe_mesh::inp::InpElementType;

/// Element comparison on the Bo 105 blade: frequencies, sizes, times, peak memory.
#[derive(Debug, Parser)]
#[command(name = "elements", version)]
struct Args {
    /// Meshes: presets (coarse, medium, fine, paper), element counts or divisions.
    #[arg(long, value_delimiter = ',', default_value = "coarse,medium,fine")]
    meshes: Vec<String>,
    /// Formulations to run (c3d8r = physical stabilization, c3d8r-stiffness, c3d8i, c3d8).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "c3d8r,c3d8r-stiffness,c3d8i,c3d8"
    )]
    elements: Vec<String>,
    /// Run CalculiX (default: when `ccx` is on the PATH).
    #[arg(long, conflicts_with = "no_ccx")]
    ccx: bool,
    /// Do not run CalculiX.
    #[arg(long)]
    no_ccx: bool,
    /// Largest mesh ccx runs on (by element count); larger ones take many minutes.
    #[arg(long, default_value = "medium")]
    ccx_max_mesh: String,
    /// ccx elements to run (c3d8r, c3d8i); each also needs its rotorfe formulation
    /// (c3d8r-stiffness, c3d8i) in `--elements` for the pairing.
    #[arg(long, value_delimiter = ',', default_value = "c3d8r,c3d8i")]
    ccx_elements: Vec<String>,
    /// Threads of each process (default: all available).
    #[arg(long)]
    threads: Option<usize>,
    /// Directory of the markdown result file.
    #[arg(long, default_value = concat!(env!("CARGO_MANIFEST_DIR"), "/results"))]
    out_dir: PathBuf,
    /// Do not write the result file.
    #[arg(long)]
    no_write: bool,
    /// Print JSON instead of markdown.
    #[arg(long)]
    json: bool,
    /// Keep the children's and ccx's files in this directory (default: a removed temporary
    /// one).
    #[arg(long)]
    workdir: Option<PathBuf>,
    /// Internal: run one case (FORMULATION MESH) in this process and print its JSON.
    #[arg(long, hide = true, num_args = 2, value_names = ["FORMULATION", "MESH"])]
    only_case: Option<Vec<String>>,
}

fn to_json<T: serde::Serialize>(v: &T) -> Result<String, BenchError> {
    serde_json::to_string_pretty(v).map_err(|e| BenchError::Parse {
        what: "JSON output".into(),
        detail: e.to_string(),
    })
}

fn threads_of(args: &Args) -> usize {
    args.threads.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    })
}

/// Runs this binary with `--only-case formulation mesh` in `dir`, measured.
fn run_child(
    f: Formulation,
    mesh: &MeshArg,
    threads: usize,
    dir: &Path,
) -> Result<MeasuredCase, BenchError> {
    std::fs::create_dir_all(dir).map_err(BenchError::io(format!("creating {}", dir.display())))?;
    let exe = std::env::current_exe().map_err(BenchError::io("locating the elements binary"))?;
    let exe = exe.to_string_lossy().to_string();
    let child_args = vec![
        "--only-case".to_string(),
        f.name().to_string(),
        mesh.label.clone(),
    ];
    let env = [("RAYON_NUM_THREADS", threads.to_string())];
    let (out, err) = (dir.join("case.json"), dir.join("case.stderr"));
    let (process, _) =
        run_measured(&exe, &child_args, dir, &env, &out, &err, true)?.ok_or_else(|| {
            BenchError::External {
                program: exe.clone(),
                detail: "the elements binary itself was not found".into(),
            }
        })?;
    if !process.success() {
        let stderr = std::fs::read_to_string(&err).unwrap_or_default();
        return Err(BenchError::External {
            program: format!("elements --only-case {f} {}", mesh.label),
            detail: format!(
                "exit status {:?}, signal {:?}: {}",
                process.exit_code,
                process.signal,
                tail(&stderr, 10)
            ),
        });
    }
    let text = std::fs::read_to_string(&out)
        .map_err(BenchError::io(format!("reading {}", out.display())))?;
    let run = serde_json::from_str(&text).map_err(|e| BenchError::Parse {
        what: "elements child output".into(),
        detail: format!("{e}: {}", tail(&text, 3)),
    })?;
    Ok(MeasuredCase { run, process })
}

fn ccx_version() -> Option<String> {
    let out = std::process::Command::new(CCX).arg("-v").output().ok()?;
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .find(|l| l.contains("Version"))
        .map(|l| l.trim().to_string())
}

/// ccx `element` on `mesh` at rest, its six modes paired with `partner` (the rotorfe case of
/// the same formulation and mesh).
fn run_ccx_case(
    element: InpElementType,
    mesh: &MeshArg,
    partner: &MeasuredCase,
    threads: usize,
    dir: &Path,
) -> Result<CcxCase, BenchError> {
    std::fs::create_dir_all(dir).map_err(BenchError::io(format!("creating {}", dir.display())))?;
    let (deck, n_elements) = elements::ccx_deck(mesh, element, N_MODES)?;
    let path = dir.join("job.inp");
    std::fs::write(&path, deck).map_err(BenchError::io(format!("writing {}", path.display())))?;
    let name = format!("{element:?}");
    let mk = |equations, status| CcxCase {
        element: name.clone(),
        mesh: mesh.label.clone(),
        elements: n_elements,
        equations,
        status,
    };
    let Some(run) = calculix::run_ccx(dir, threads)? else {
        return Ok(mk(
            None,
            CcxStatus::Skipped("ccx is not on the PATH".into()),
        ));
    };
    if let Some(why) = run.failure {
        return Ok(mk(run.equations, CcxStatus::Failed(why)));
    }
    let all_hz: Vec<f64> = run.eigenvalues.iter().map(|e| e.frequency_hz).collect();
    let targets = &partner.run.speeds[0].target_hz;
    Ok(mk(
        run.equations,
        CcxStatus::Ran {
            process: run.measured,
            target_hz: elements::pair_nearest(targets, &all_hz),
            all_hz,
            paired_with: partner.run.formulation.clone(),
        },
    ))
}

fn comparison(args: &Args) -> Result<ElementsReport, BenchError> {
    let meshes: Vec<MeshArg> = args
        .meshes
        .iter()
        .map(|m| m.parse())
        .collect::<Result<_, _>>()?;
    if meshes.is_empty() {
        return Err(BenchError::invalid(
            "--meshes",
            "(empty)",
            "at least one mesh",
        ));
    }
    let formulations: Vec<Formulation> = {
        let chosen: Vec<Formulation> = args
            .elements
            .iter()
            .map(|e| e.parse())
            .collect::<Result<_, _>>()?;
        // Table order, whatever the order given.
        Formulation::ALL
            .into_iter()
            .filter(|f| chosen.contains(f))
            .collect()
    };
    if formulations.is_empty() {
        return Err(BenchError::invalid(
            "--elements",
            "(empty)",
            "at least one formulation",
        ));
    }
    let ccx_elements: Vec<InpElementType> = args
        .ccx_elements
        .iter()
        .map(|e| match e.trim().to_ascii_lowercase().as_str() {
            "c3d8r" => Ok(InpElementType::C3D8R),
            "c3d8i" => Ok(InpElementType::C3D8I),
            other => Err(BenchError::invalid(
                "--ccx-elements",
                other,
                "c3d8r or c3d8i",
            )),
        })
        .collect::<Result<_, _>>()?;
    let ccx_max: MeshArg = args.ccx_max_mesh.parse().map_err(|_| {
        BenchError::invalid(
            "--ccx-max-mesh",
            &args.ccx_max_mesh,
            "a preset, an element count or divisions",
        )
    })?;
    let ccx_wanted = !args.no_ccx && (args.ccx || which(CCX).is_some());
    let threads = threads_of(args);
    let temp;
    let dir = match &args.workdir {
        Some(d) => d.clone(),
        None => {
            temp = tempfile::tempdir().map_err(BenchError::io("creating a temporary directory"))?;
            temp.path().to_path_buf()
        }
    };
    let load_before = elements::load_average();
    let mut cases = Vec::new();
    for &f in &formulations {
        for mesh in &meshes {
            eprintln!("elements: {f} on {} ({threads} threads)", mesh.label);
            let c = run_child(f, mesh, threads, &dir.join(format!("{f}-{}", mesh.label)))?;
            eprintln!(
                "elements: {f} on {}: {} elements, {:.1} s, peak {:.2} GiB",
                mesh.label,
                c.run.elements,
                c.process.seconds,
                c.process.peak_rss_bytes.unwrap_or(0) as f64 / (1u64 << 30) as f64
            );
            cases.push(c);
        }
    }
    let mut ccx = Vec::new();
    if ccx_wanted {
        let max_elements = elements::mesh_elements(&ccx_max)?;
        for element in &ccx_elements {
            let partner_kind = Formulation::ALL
                .into_iter()
                .find(|f| f.ccx_peer() == Some(*element));
            for mesh in &meshes {
                let partner = cases.iter().find(|c| {
                    Some(c.run.formulation.as_str()) == partner_kind.map(Formulation::name)
                        && c.run.mesh == mesh.label
                });
                let Some(partner) = partner else {
                    eprintln!(
                        "elements: ccx {element:?} on {} skipped: its rotorfe formulation is \
                         not in --elements",
                        mesh.label
                    );
                    continue;
                };
                if partner.run.elements > max_elements {
                    ccx.push(CcxCase {
                        element: format!("{element:?}"),
                        mesh: mesh.label.clone(),
                        elements: partner.run.elements,
                        equations: None,
                        status: CcxStatus::Skipped(format!(
                            "larger than --ccx-max-mesh {} ({max_elements} elements)",
                            args.ccx_max_mesh
                        )),
                    });
                    continue;
                }
                eprintln!("elements: ccx {element:?} on {}", mesh.label);
                let c = run_ccx_case(
                    *element,
                    mesh,
                    partner,
                    threads,
                    &dir.join(format!("ccx-{element:?}-{}", mesh.label)),
                )?;
                if let CcxStatus::Ran { process, .. } = &c.status {
                    eprintln!("elements: ccx {:.1} s", process.seconds);
                }
                ccx.push(c);
            }
        }
    }
    let ran_ccx = ccx
        .iter()
        .any(|c| matches!(c.status, CcxStatus::Ran { .. }));
    Ok(ElementsReport {
        meshes: meshes.iter().map(|m| m.label.clone()).collect(),
        threads,
        load_average: [load_before, elements::load_average()],
        cases,
        ccx,
        ccx_version: if ran_ccx { ccx_version() } else { None },
    })
}

fn run(args: &Args) -> Result<(), BenchError> {
    if let Some(case) = &args.only_case {
        let (f, m) = match case.as_slice() {
            [f, m] => (f.parse::<Formulation>()?, m.parse::<MeshArg>()?),
            _ => {
                return Err(BenchError::invalid(
                    "--only-case",
                    case.join(" "),
                    "FORMULATION MESH",
                ));
            }
        };
        println!("{}", to_json(&elements::run_case(f, &m)?)?);
        return Ok(());
    }
    let report = comparison(args)?;
    let md = elements::markdown(&report);
    if args.json {
        println!("{}", to_json(&report)?);
    } else {
        print!("{md}");
    }
    if !args.no_write {
        std::fs::create_dir_all(&args.out_dir).map_err(BenchError::io(format!(
            "creating {}",
            args.out_dir.display()
        )))?;
        let path = args
            .out_dir
            .join(format!("elements-{}.md", report.meshes.join("-")));
        std::fs::write(&path, &md)
            .map_err(BenchError::io(format!("writing {}", path.display())))?;
        eprintln!("elements: wrote {}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("elements: {e}");
            ExitCode::from(2)
        }
    }
}
