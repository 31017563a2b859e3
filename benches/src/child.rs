//! Wall time and peak resident memory of a child process, measured from outside it.
//!
//! Peak resident set size (RSS) is a process-wide high-water mark (Linux `VmHWM` in
//! `/proc/<pid>/status`, `ru_maxrss` from `wait4`), so each solver is run in its own child
//! process and measured independently. When GNU time is installed (`/usr/bin/time`, Debian
//! package `time`) the child runs under `/usr/bin/time -v -o FILE`, which reports the kernel's
//! `ru_maxrss` of the child exactly ("Maximum resident set size (kbytes)"); otherwise the
//! parent polls the child's `VmHWM` every [`POLL_INTERVAL`], which can miss growth in the last
//! interval before exit (the method used is reported with the figure).

use std::path::Path;
use std::process::{Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use crate::error::BenchError;

/// GNU time, used for the exact peak RSS of a child when present.
pub const GNU_TIME: &str = "/usr/bin/time";

/// Polling interval of `/proc/<pid>/status` when GNU time is absent.
pub const POLL_INTERVAL: Duration = Duration::from_millis(50);

/// How a peak RSS figure was obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum RssMethod {
    /// `ru_maxrss` of the child, from GNU time's `-v` report (exact).
    GnuTime,
    /// The child's `VmHWM`, polled by the parent (a lower bound).
    Polled,
    /// The process's own `VmHWM`, read by itself at the end of the measured work.
    SelfReported,
}

impl RssMethod {
    /// A short description for reports.
    pub fn label(self) -> &'static str {
        match self {
            RssMethod::GnuTime => "ru_maxrss via /usr/bin/time -v",
            RssMethod::Polled => "VmHWM polled every 50 ms (lower bound)",
            RssMethod::SelfReported => "own VmHWM at the end of the solve",
        }
    }
}

/// The measured figures of one child run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Measured {
    /// Wall-clock seconds from spawn to exit.
    pub seconds: f64,
    /// Peak resident set size, bytes (`None` if it could not be read).
    pub peak_rss_bytes: Option<u64>,
    /// How the peak was obtained.
    pub rss_method: RssMethod,
    /// Exit status of the program itself (not of the GNU time wrapper); `None` when it was
    /// killed by a signal.
    pub exit_code: Option<i32>,
    /// The signal that terminated it (9 = SIGKILL, e.g. the kernel's out-of-memory killer).
    pub signal: Option<i32>,
}

impl Measured {
    /// Whether the program exited with status 0.
    pub fn success(&self) -> bool {
        self.exit_code == Some(0)
    }
}

/// One line of a child's standard output and when it arrived, seconds after the spawn.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimedLine {
    /// Seconds from spawn to the line's arrival.
    pub seconds: f64,
    /// The line, without its newline.
    pub text: String,
}

/// `VmHWM` (peak resident set size) from the text of a `/proc/<pid>/status` file, bytes.
pub fn vm_hwm_bytes(status: &str) -> Option<u64> {
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|kb| kb.parse::<u64>().ok())
        .map(|kb| kb * 1024)
}

/// This process's own peak resident set size (`VmHWM`), bytes; `None` without `/proc`.
pub fn own_peak_rss_bytes() -> Option<u64> {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| vm_hwm_bytes(&s))
}

/// The figures of a GNU `time -v` report: (maximum resident set size in bytes, exit status of
/// the timed command, the signal that killed it). GNU time prints "Command terminated by
/// signal N" and then "Exit status: 0" for a killed command, so the status is `None` then.
pub fn parse_gnu_time(report: &str) -> Result<(u64, Option<i32>, Option<i32>), BenchError> {
    let field = |key: &str| {
        report
            .lines()
            .map(str::trim)
            .find_map(|l| l.strip_prefix(key))
            .map(|v| v.trim_start_matches(':').trim().to_string())
    };
    let kb = field("Maximum resident set size (kbytes)")
        .and_then(|v| v.parse::<u64>().ok())
        .ok_or_else(|| BenchError::Parse {
            what: "GNU time report".into(),
            detail: format!(
                "no \"Maximum resident set size (kbytes): N\" line in {:?}",
                tail(report, 5)
            ),
        })?;
    // GNU time prints "Command exited with non-zero status N" first and "Exit status: N" last.
    let signal = field("Command terminated by signal").and_then(|v| v.parse::<i32>().ok());
    let status = if signal.is_some() {
        None
    } else {
        field("Exit status").and_then(|v| v.parse::<i32>().ok())
    };
    Ok((kb * 1024, status, signal))
}

/// The last `n` lines of `text`.
pub fn tail(text: &str, n: usize) -> String {
    let lines: Vec<&str> = text.lines().collect();
    lines[lines.len().saturating_sub(n)..].join("\n")
}

/// Runs `program args…` in `dir` with the extra environment `env`, its standard output and
/// error written to `stdout_path` and `stderr_path`, and measures its wall time and peak RSS
/// (GNU time when `use_gnu_time` and installed, else polling). Standard output is read through
/// a pipe as it comes, so each line is returned with its arrival time (a program that buffers
/// its output must be run unbuffered, e.g. under `stdbuf -o0`, for these times to mean
/// anything). `Ok(None)` when the program is not found.
pub fn run_measured(
    program: &str,
    args: &[String],
    dir: &Path,
    env: &[(&str, String)],
    stdout_path: &Path,
    stderr_path: &Path,
    use_gnu_time: bool,
) -> Result<Option<(Measured, Vec<TimedLine>)>, BenchError> {
    if which(program).is_none() {
        return Ok(None);
    }
    let time_report = dir.join("gnu_time.txt");
    let gnu = use_gnu_time && Path::new(GNU_TIME).is_file();
    let mut cmd = if gnu {
        let mut c = Command::new(GNU_TIME);
        c.arg("-v").arg("-o").arg(&time_report).arg(program);
        c
    } else {
        Command::new(program)
    };
    cmd.args(args).current_dir(dir);
    for (k, v) in env {
        cmd.env(k, v);
    }
    let out = std::fs::File::create(stdout_path).map_err(BenchError::io(format!(
        "creating {}",
        stdout_path.display()
    )))?;
    let err = std::fs::File::create(stderr_path).map_err(BenchError::io(format!(
        "creating {}",
        stderr_path.display()
    )))?;
    cmd.stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::from(err));
    let start = Instant::now();
    let mut child = match cmd.spawn() {
        Ok(c) => c,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(BenchError::io(format!("starting {program}"))(e)),
    };
    let reader = child.stdout.take().map(|pipe| {
        std::thread::spawn(move || -> std::io::Result<Vec<TimedLine>> {
            use std::io::{BufRead, Write};
            let mut file = std::io::BufWriter::new(out);
            let mut lines = Vec::new();
            let mut reader = std::io::BufReader::new(pipe);
            let mut buf = Vec::new();
            // Bytes, not `lines()`: a stray non-UTF-8 byte must not end the capture.
            while reader.read_until(b'\n', &mut buf)? > 0 {
                file.write_all(&buf)?;
                while buf.last().is_some_and(|&b| b == b'\n' || b == b'\r') {
                    buf.pop();
                }
                let text = String::from_utf8_lossy(&buf).into_owned();
                buf.clear();
                lines.push(TimedLine {
                    seconds: start.elapsed().as_secs_f64(),
                    text,
                });
            }
            file.flush()?;
            Ok(lines)
        })
    });
    let mut polled: Option<u64> = None;
    let status: ExitStatus = if gnu {
        child
            .wait()
            .map_err(BenchError::io(format!("waiting for {program}")))?
    } else {
        let proc_status = format!("/proc/{}/status", child.id());
        loop {
            if let Some(hwm) = std::fs::read_to_string(&proc_status)
                .ok()
                .and_then(|s| vm_hwm_bytes(&s))
            {
                polled = Some(polled.map_or(hwm, |p| p.max(hwm)));
            }
            match child
                .try_wait()
                .map_err(BenchError::io(format!("waiting for {program}")))?
            {
                Some(s) => break s,
                None => std::thread::sleep(POLL_INTERVAL),
            }
        }
    };
    let seconds = start.elapsed().as_secs_f64();
    let lines = match reader.map(std::thread::JoinHandle::join) {
        Some(Ok(Ok(lines))) => lines,
        Some(Ok(Err(e))) => {
            return Err(BenchError::io(format!("reading the output of {program}"))(
                e,
            ));
        }
        Some(Err(_)) => {
            return Err(BenchError::External {
                program: program.into(),
                detail: "the thread reading its output panicked".into(),
            });
        }
        None => Vec::new(),
    };
    if gnu {
        let report = std::fs::read_to_string(&time_report)
            .map_err(BenchError::io(format!("reading {}", time_report.display())))?;
        let (rss, code, signal) = parse_gnu_time(&report)?;
        Ok(Some((
            Measured {
                seconds,
                peak_rss_bytes: Some(rss),
                rss_method: RssMethod::GnuTime,
                exit_code: if signal.is_some() {
                    None
                } else {
                    code.or(status.code())
                },
                signal,
            },
            lines,
        )))
    } else {
        Ok(Some((
            Measured {
                seconds,
                peak_rss_bytes: polled,
                rss_method: RssMethod::Polled,
                exit_code: status.code(),
                signal: std::os::unix::process::ExitStatusExt::signal(&status),
            },
            lines,
        )))
    }
}

/// The full path of `program` on the `PATH`, if any (a name containing `/` is returned as is
/// when it is a file).
pub fn which(program: &str) -> Option<std::path::PathBuf> {
    if program.contains('/') {
        let p = std::path::PathBuf::from(program);
        return p.is_file().then_some(p);
    }
    std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|d| d.join(program))
            .find(|p| p.is_file())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference: the layout of /proc/<pid>/status documented in proc(5) ("VmHWM: Peak
    // resident set size", in kB); 1234 kB = 1 263 616 bytes exactly.
    #[test]
    fn reads_vm_hwm_from_proc_status_text() {
        let text = "Name:\tccx\nVmPeak:\t  99999 kB\nVmHWM:\t    1234 kB\nVmRSS:\t  1000 kB\n";
        assert_eq!(vm_hwm_bytes(text), Some(1234 * 1024));
        assert_eq!(vm_hwm_bytes("Name:\tx\n"), None);
        // This process has a /proc entry on Linux and a non-zero peak.
        assert!(own_peak_rss_bytes().is_some_and(|b| b > 0));
    }

    // Reference: the report GNU time 1.9 writes with -v (lines copied from a run of
    // `/usr/bin/time -v true` on this machine, with the RSS and status lines edited); the
    // non-zero exit status must be the command's, and kB are 1024 bytes.
    #[test]
    fn parses_gnu_time_verbose_report() {
        let report = "Command exited with non-zero status 3\n\tCommand being timed: \"ccx -i job\"\n\tUser time (seconds): 0.00\n\tElapsed (wall clock) time (h:mm:ss or m:ss): 0:00.00\n\tMaximum resident set size (kbytes): 5120\n\tPage size (bytes): 4096\n\tExit status: 3\n";
        let (rss, code, signal) = parse_gnu_time(report).unwrap();
        assert_eq!(rss, 5120 * 1024);
        assert_eq!((code, signal), (Some(3), None));
        // A killed command (report of `/usr/bin/time -v sh -c 'kill -9 $$'` on this machine):
        // GNU time says "Exit status: 0", which must not read as success.
        let killed = "Command terminated by signal 9\n\tMaximum resident set size (kbytes): 1600\n\tExit status: 0\n";
        assert_eq!(
            parse_gnu_time(killed).unwrap(),
            (1600 * 1024, None, Some(9))
        );
        let e = parse_gnu_time("garbage").unwrap_err().to_string();
        assert!(e.contains("Maximum resident set size"), "{e}");
    }

    // Reference: a child that allocates and touches 64 MiB must show a peak RSS of at least
    // 64 MiB whichever method is used (GNU time or polling); `true` exits 0, `false` 1.
    #[test]
    fn measures_a_child_and_its_exit_status() {
        let dir = tempfile::tempdir().unwrap();
        let (o, e) = (dir.path().join("o"), dir.path().join("e"));
        for gnu in [true, false] {
            let (m, _) = run_measured("true", &[], dir.path(), &[], &o, &e, gnu)
                .unwrap()
                .unwrap();
            assert!(m.success());
            let (m, _) = run_measured("false", &[], dir.path(), &[], &o, &e, gnu)
                .unwrap()
                .unwrap();
            assert_eq!((m.exit_code, m.signal), (Some(1), None));
            let kill = "kill -9 $$".to_string();
            let (m, _) = run_measured("sh", &["-c".into(), kill], dir.path(), &[], &o, &e, gnu)
                .unwrap()
                .unwrap();
            assert!(!m.success() && m.signal == Some(9), "{m:?}");
            // Lines arrive in order with non-decreasing times and are also written to the file.
            let script = "echo one; sleep 0.3; echo two".to_string();
            let (m, lines) =
                run_measured("sh", &["-c".into(), script], dir.path(), &[], &o, &e, gnu)
                    .unwrap()
                    .unwrap();
            assert!(m.success());
            let texts: Vec<&str> = lines.iter().map(|l| l.text.as_str()).collect();
            assert_eq!(texts, ["one", "two"]);
            assert!(lines[1].seconds - lines[0].seconds >= 0.25, "{lines:?}");
            assert_eq!(std::fs::read_to_string(&o).unwrap(), "one\ntwo\n");
            // A non-UTF-8 byte (0xFF) becomes U+FFFD and the capture goes on.
            let bad = r"printf 'a\377b\nc\n'".to_string();
            let (_, lines) = run_measured("sh", &["-c".into(), bad], dir.path(), &[], &o, &e, gnu)
                .unwrap()
                .unwrap();
            let texts: Vec<&str> = lines.iter().map(|l| l.text.as_str()).collect();
            assert_eq!(texts, ["a\u{FFFD}b", "c"]);
        }
        let script = "x = bytearray(64 * 1024 * 1024)\nfor i in range(0, len(x), 4096): x[i] = 1\n";
        if which("python3").is_some() {
            let (m, _) = run_measured(
                "python3",
                &["-c".into(), script.into()],
                dir.path(),
                &[],
                &o,
                &e,
                true,
            )
            .unwrap()
            .unwrap();
            assert!(m.peak_rss_bytes.unwrap() >= 64 * 1024 * 1024, "{m:?}");
        }
        assert!(
            run_measured("no-such-program-xyz", &[], dir.path(), &[], &o, &e, true)
                .unwrap()
                .is_none()
        );
    }
}
