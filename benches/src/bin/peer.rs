//! `peer`: rotorfe against CalculiX on the same exported Bo 105 blade mesh, each solver in its
//! own child process (wall time and peak RSS measured independently), and the machine's GEMM
//! and streaming rates (`--rates` alone measures only those).
//!
//! ```text
//! peer [--mesh coarse|medium|fine|paper | --elements N] [--element c3d8i|c3d8r|c3d8]
//!      [--nmodes 20] [--threads T] [--ccx-threads T] [--out FILE.md] [--json] [--workdir DIR]
//!      [--no-ccx] [--no-kernel] [--no-rates] [--ccx-shapes] [--slepc-ranks 1,2]
//! peer --rates [--matmul-n 2000] [--stream-mib 1024] [--out FILE.md] [--json]
//! ```

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// The same allocator as the `rotorfe` binary (fe_eigen::huge_pages), so that the solves
/// measured here are the ones the command line runs.
#[global_allocator]
static ALLOCATOR: fe_eigen::huge_pages::HugePageAllocator = fe_eigen::huge_pages::HugePageAllocator;

use benches::calculix::{self, CCX};
use benches::child::{run_measured, tail, which};
use benches::error::BenchError;
use benches::peer::{CcxOutcome, PeerReport, markdown};
use benches::rates::MachineRates;
use benches::slepc_peer::{self, PencilExport, SlepcOutcome};
use benches::solve::{self, KernelRates, RotorfeRun};
use clap::Parser;
use study::BladeConfig;

/// rotorfe vs CalculiX on the Bo 105 blade: sizes, times, peak memory, rates, frequencies.
#[derive(Debug, Parser)]
#[command(name = "peer", version)]
struct Args {
    /// Mesh preset (coarse, medium, fine, paper); default coarse.
    #[arg(long, conflicts_with = "elements")]
    mesh: Option<String>,
    /// About this many elements instead of a preset.
    #[arg(long)]
    elements: Option<usize>,
    /// Element formulation, the same in both solvers.
    #[arg(long, default_value = "c3d8i")]
    element: String,
    /// Number of modes.
    #[arg(long, default_value_t = 20)]
    nmodes: usize,
    /// Threads for each solver (default: all available).
    #[arg(long)]
    threads: Option<usize>,
    /// Threads for ccx only (default: --threads).
    #[arg(long)]
    ccx_threads: Option<usize>,
    /// Also write the markdown report to this file.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print JSON instead of markdown.
    #[arg(long)]
    json: bool,
    /// Keep the deck and ccx's files in this directory (default: a removed temporary one).
    #[arg(long)]
    workdir: Option<PathBuf>,
    /// Do not run ccx.
    #[arg(long)]
    no_ccx: bool,
    /// Do not measure rotorfe's factorization and solve rates.
    #[arg(long)]
    no_kernel: bool,
    /// Do not measure the machine's GEMM and streaming rates.
    #[arg(long)]
    no_rates: bool,
    /// Keep ccx's `*NODE FILE` request (mode shapes to .frd).
    #[arg(long)]
    ccx_shapes: bool,
    /// Measure only the machine's rates.
    #[arg(long)]
    rates: bool,
    /// Order of the GEMM of the machine rates.
    #[arg(long, default_value_t = 2000)]
    matmul_n: usize,
    /// MiB streamed for the bandwidth.
    #[arg(long, default_value_t = 1024)]
    stream_mib: usize,
    /// Also solve rotorfe's exported pencil with SLEPc + MUMPS (fe-eigen/scripts/slepc_modes.py) on
    /// each of these MPI rank counts, e.g. `1,2`.
    #[arg(long, value_delimiter = ',')]
    slepc_ranks: Vec<usize>,
    /// Internal: run one side in this process (`rotorfe`, `kernel` or `slepc-export`) and
    /// print its JSON.
    #[arg(long, hide = true)]
    only: Option<String>,
    /// Internal: the pencil stem of `--only slepc-export`.
    #[arg(long, hide = true)]
    pencil_stem: Option<PathBuf>,
}

fn threads_of(args: &Args) -> usize {
    args.threads.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    })
}

fn to_json<T: serde::Serialize>(v: &T) -> Result<String, BenchError> {
    serde_json::to_string_pretty(v).map_err(|e| BenchError::Parse {
        what: "JSON output".into(),
        detail: e.to_string(),
    })
}

fn mesh_args(args: &Args) -> Vec<String> {
    match (&args.mesh, args.elements) {
        (_, Some(n)) => vec!["--elements".into(), n.to_string()],
        (Some(m), None) => vec!["--mesh".into(), m.clone()],
        (None, None) => vec!["--mesh".into(), "coarse".into()],
    }
}

fn machine_rates(args: &Args) -> Result<MachineRates, BenchError> {
    eprintln!(
        "peer: machine rates (GEMM {n}×{n}, streaming {} MiB)",
        args.stream_mib,
        n = args.matmul_n
    );
    MachineRates::measure(threads_of(args), args.matmul_n, args.stream_mib << 20, 3)
}

/// Runs this binary as a child with `--only side`, measured; returns its JSON text and the
/// measurement.
fn run_side(
    args: &Args,
    side: &str,
    dir: &Path,
) -> Result<(String, benches::child::Measured), BenchError> {
    std::fs::create_dir_all(dir).map_err(BenchError::io(format!("creating {}", dir.display())))?;
    let exe = std::env::current_exe().map_err(BenchError::io("locating the peer binary"))?;
    let exe = exe.to_string_lossy().to_string();
    let mut child_args = vec!["--only".to_string(), side.to_string()];
    if side == "slepc-export" {
        child_args.extend([
            "--pencil-stem".into(),
            dir.join("pencil").to_string_lossy().to_string(),
        ]);
    }
    child_args.extend(mesh_args(args));
    child_args.extend([
        "--element".into(),
        args.element.clone(),
        "--nmodes".into(),
        args.nmodes.to_string(),
    ]);
    let threads = threads_of(args).to_string();
    let env = [("RAYON_NUM_THREADS", threads)];
    let (out, err) = (
        dir.join(format!("{side}.json")),
        dir.join(format!("{side}.stderr")),
    );
    let (measured, _) =
        run_measured(&exe, &child_args, dir, &env, &out, &err, true)?.ok_or_else(|| {
            BenchError::External {
                program: exe.clone(),
                detail: "the peer binary itself was not found".into(),
            }
        })?;
    let stderr = std::fs::read_to_string(&err).unwrap_or_default();
    if !measured.success() {
        return Err(BenchError::External {
            program: format!("peer --only {side}"),
            detail: format!(
                "exit status {:?}: {}",
                measured.exit_code,
                tail(&stderr, 10)
            ),
        });
    }
    let text = std::fs::read_to_string(&out)
        .map_err(BenchError::io(format!("reading {}", out.display())))?;
    Ok((text, measured))
}

fn parse_json<T: serde::de::DeserializeOwned>(text: &str, what: &str) -> Result<T, BenchError> {
    serde_json::from_str(text).map_err(|e| BenchError::Parse {
        what: what.into(),
        detail: format!("{e}: {}", tail(text, 3)),
    })
}

fn ccx_version() -> Option<String> {
    let out = std::process::Command::new(CCX).arg("-v").output().ok()?;
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .find(|l| l.contains("Version"))
        .map(|l| l.trim().to_string())
}

fn peer(args: &Args) -> Result<(PeerReport, bool), BenchError> {
    let choice = solve::mesh_choice(args.mesh.as_deref(), args.elements)?;
    let label = match (&args.mesh, args.elements) {
        (_, Some(n)) => format!("~{n} elements"),
        (Some(m), None) => m.clone(),
        (None, None) => "coarse".into(),
    };
    let element = calculix::inp_element_type(&args.element)?;
    if args.nmodes == 0 {
        return Err(BenchError::invalid("--nmodes", args.nmodes, "at least 1"));
    }
    let threads = threads_of(args);
    let temp;
    let dir = match &args.workdir {
        Some(d) => d.clone(),
        None => {
            temp = tempfile::tempdir().map_err(BenchError::io("creating a temporary directory"))?;
            temp.path().to_path_buf()
        }
    };
    let load_average = std::fs::read_to_string("/proc/loadavg")
        .ok()
        .map(|s| s.trim().to_string());
    let ccx_dir = dir.join("ccx");
    std::fs::create_dir_all(&ccx_dir)
        .map_err(BenchError::io(format!("creating {}", ccx_dir.display())))?;

    // 1. The deck, from the same mesh and material constants rotorfe builds.
    eprintln!("peer: writing the .inp deck ({label}, {})", args.element);
    let t = Instant::now();
    let (deck_bytes, elements) = {
        let cfg = BladeConfig::bo105();
        let analysis = study::pipeline::section_analysis(&cfg)?;
        let description = cfg.blade_description(study::pipeline::beam_section(&cfg, &analysis));
        let spec = description.mesh_spec(choice)?;
        let blade = fe_mesh::mesh_blade(&spec)?;
        let mats =
            fe_blade::materials::material_constants(&cfg.section, &fe_mesh::MaterialRegion::ALL)?;
        let deck = calculix::blade_deck(&blade.mesh, &mats, element, args.nmodes, args.ccx_shapes)?;
        let path = ccx_dir.join("job.inp");
        std::fs::write(&path, &deck)
            .map_err(BenchError::io(format!("writing {}", path.display())))?;
        (deck.len(), blade.mesh.n_elements())
    };
    let deck_seconds = t.elapsed().as_secs_f64();

    // 2. rotorfe in its own process.
    eprintln!("peer: rotorfe ({elements} elements, {threads} threads)");
    let (text, rotorfe_process) = run_side(args, "rotorfe", &dir.join("rotorfe"))?;
    let rotorfe: RotorfeRun = parse_json(&text, "rotorfe child output")?;
    if rotorfe.elements != elements {
        return Err(BenchError::invalid(
            "rotorfe mesh elements",
            rotorfe.elements,
            format!("{elements}, the exported deck's count"),
        ));
    }
    eprintln!(
        "peer: rotorfe {:.2} s, {} DOFs",
        rotorfe_process.seconds, rotorfe.dofs
    );

    // 3. ccx in its own process.
    let ccx = if args.no_ccx {
        CcxOutcome::Skipped("--no-ccx".into())
    } else if which(CCX).is_none() {
        eprintln!("peer: ccx is not on the PATH; CalculiX side skipped");
        CcxOutcome::Skipped("ccx (CalculiX) is not on the PATH".into())
    } else {
        let ccx_threads = args.ccx_threads.unwrap_or(threads);
        eprintln!("peer: ccx ({ccx_threads} threads)");
        match calculix::run_ccx(&ccx_dir, ccx_threads)? {
            Some(run) => {
                eprintln!("peer: ccx {:.2} s", run.measured.seconds);
                if let Some(why) = &run.failure {
                    eprintln!("peer: ccx FAILED: {why}");
                }
                CcxOutcome::Ran(run)
            }
            None => CcxOutcome::Skipped("ccx (CalculiX) is not on the PATH".into()),
        }
    };
    let ccx_failed = matches!(&ccx, CcxOutcome::Ran(r) if r.failure.is_some());

    // 4. Kernel rates in a third process (not part of the timed solve).
    let kernel = if args.no_kernel {
        None
    } else {
        eprintln!("peer: rotorfe kernel rates");
        let (text, _) = run_side(args, "kernel", &dir.join("kernel"))?;
        Some(parse_json::<KernelRates>(&text, "kernel child output")?)
    };
    let machine = if args.no_rates {
        None
    } else {
        Some(machine_rates(args)?)
    };

    // 5. SLEPc + MUMPS on the pencil rotorfe solved, exported by a child process (so neither
    // side's memory holds the other's matrices).
    let slepc = if args.slepc_ranks.is_empty() {
        None
    } else {
        Some(slepc_side(args, &dir.join("slepc"), &rotorfe)?)
    };
    Ok((
        PeerReport {
            mesh: label,
            threads,
            ccx_threads: args.ccx_threads.unwrap_or(threads),
            ccx_version: if matches!(ccx, CcxOutcome::Ran(_)) {
                ccx_version()
            } else {
                None
            },
            load_average,
            deck_seconds,
            deck_bytes,
            ccx_writes_shapes: args.ccx_shapes,
            rotorfe,
            rotorfe_process,
            ccx,
            kernel,
            machine,
            slepc,
        },
        ccx_failed,
    ))
}

fn slepc_side(args: &Args, dir: &Path, native: &RotorfeRun) -> Result<SlepcOutcome, BenchError> {
    eprintln!("peer: exporting the pencil for SLEPc");
    let (text, _) = run_side(args, "slepc-export", dir)?;
    let export: PencilExport = parse_json(&text, "pencil export output")?;
    if export.dofs != native.dofs {
        return Err(BenchError::invalid(
            "exported pencil DOFs",
            export.dofs,
            format!("{}, the native solve's", native.dofs),
        ));
    }
    let stem = dir.join("pencil");
    let mut runs = Vec::new();
    for &ranks in &args.slepc_ranks {
        eprintln!("peer: SLEPc + MUMPS on {ranks} rank(s)");
        let threads = threads_of(args);
        match slepc_peer::run_slepc(&stem, ranks, threads, args.nmodes, &native.frequencies_hz) {
            Ok(r) => {
                eprintln!(
                    "peer: SLEPc {:.2} s plain, {:.2} s with the inertia check",
                    r.plain_seconds(),
                    r.certified_seconds()
                );
                runs.push(r);
            }
            // A missing peer is a skip with its reason, as for ccx; any other failure is an
            // error of the run.
            Err(e) if runs.is_empty() && e.is_missing_peer() => {
                eprintln!("peer: SLEPc side skipped: {e}");
                return Ok(SlepcOutcome::Skipped(e.to_string()));
            }
            Err(e) => return Err(e),
        }
    }
    Ok(SlepcOutcome::Ran { export, runs })
}

fn emit(args: &Args, md: &str, json: &str) -> Result<(), BenchError> {
    if args.json {
        println!("{json}");
    } else {
        print!("{md}");
    }
    if let Some(path) = &args.out {
        std::fs::write(path, md).map_err(BenchError::io(format!("writing {}", path.display())))?;
        eprintln!("peer: wrote {}", path.display());
    }
    Ok(())
}

fn run(args: &Args) -> Result<ExitCode, BenchError> {
    match args.only.as_deref() {
        Some("rotorfe") => {
            let choice = solve::mesh_choice(args.mesh.as_deref(), args.elements)?;
            let run = solve::run_rotorfe(choice, &args.element, args.nmodes)?;
            println!("{}", to_json(&run)?);
            return Ok(ExitCode::SUCCESS);
        }
        Some("kernel") => {
            let choice = solve::mesh_choice(args.mesh.as_deref(), args.elements)?;
            let cfg = BladeConfig::bo105();
            let kind = args.element.parse::<fe_blade::ElementChoice>()?.kind(
                fe_blade::HourglassChoice::Stiffness,
                cfg.fe.spec.hourglass_scaling,
            );
            let rates = solve::kernel_rates(&cfg, choice, kind)?;
            println!("{}", to_json(&rates)?);
            return Ok(ExitCode::SUCCESS);
        }
        Some("slepc-export") => {
            let choice = solve::mesh_choice(args.mesh.as_deref(), args.elements)?;
            let stem = args
                .pencil_stem
                .as_deref()
                .ok_or_else(|| BenchError::invalid("--pencil-stem", "none", "a path stem"))?;
            let export = slepc_peer::export_pencil(choice, &args.element, stem)?;
            println!("{}", to_json(&export)?);
            return Ok(ExitCode::SUCCESS);
        }
        Some(other) => {
            return Err(BenchError::invalid(
                "--only",
                other,
                "rotorfe, kernel or slepc-export",
            ));
        }
        None => {}
    }
    if args.rates {
        let m = machine_rates(args)?;
        emit(args, &m.markdown(), &to_json(&m)?)?;
        return Ok(ExitCode::SUCCESS);
    }
    let (report, ccx_failed) = peer(args)?;
    emit(args, &markdown(&report), &to_json(&report)?)?;
    Ok(if ccx_failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("peer: {e}");
            ExitCode::from(2)
        }
    }
}
