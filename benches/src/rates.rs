//! The machine's reference rates, against which the solver's kernels are judged: the dense
//! matrix-multiply rate (faer's GEMM, C = A·B, 2n³ floating-point operations) and the streaming
//! memory bandwidth (a sum over a large array, reading 8 bytes per element, and a copy, reading
//! and writing 8 bytes each — write-allocate traffic not counted, as in McCalpin's STREAM).
//!
//! A sparse supernodal LDLᵀ spends most of its flops in dense blocks, so its GFLOP/s divided by
//! the GEMM rate says how close the factorization runs to the machine's peak; a triangular
//! solve reads the factor once per pass, so its bytes/s divided by the streaming bandwidth says
//! how close the solves run to the memory's limit.

use std::time::Instant;

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use serde::{Deserialize, Serialize};

use crate::error::BenchError;

/// The measured reference rates of the machine.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MachineRates {
    /// Threads used for both measurements.
    pub threads: usize,
    /// Order n of the square GEMM.
    pub matmul_n: usize,
    /// Best GEMM rate, GFLOP/s (2n³ / best time).
    pub matmul_gflops: f64,
    /// Bytes of the streamed array.
    pub stream_bytes: usize,
    /// Best read bandwidth of the sum on all `threads`, GB/s (10⁹ bytes/s).
    pub sum_gb_s: f64,
    /// Best read bandwidth of the sum on one thread, GB/s — the reference for fe-eigen's
    /// triangular solves, which run on one thread by default.
    pub sum_1_thread_gb_s: f64,
    /// Best copy bandwidth (bytes read + bytes written), GB/s.
    pub copy_gb_s: f64,
    /// Size of the largest CPU cache (Linux sysfs), bytes, if known: data that fits in it is
    /// not streamed from memory.
    pub last_level_cache_bytes: Option<u64>,
}

impl MachineRates {
    /// Measures both rates with `threads` threads: GEMM of order `matmul_n` (best of `reps`
    /// after one warm-up) and sum / copy over `stream_bytes` bytes (best of `reps`).
    pub fn measure(
        threads: usize,
        matmul_n: usize,
        stream_bytes: usize,
        reps: usize,
    ) -> Result<Self, BenchError> {
        let (matmul_gflops, _) = dense_matmul_gflops(matmul_n, threads, reps)?;
        let (sum_gb_s, copy_gb_s) = stream_bandwidth(stream_bytes, threads, reps)?;
        let sum_1_thread_gb_s = if threads == 1 {
            sum_gb_s
        } else {
            stream_bandwidth(stream_bytes, 1, reps)?.0
        };
        Ok(MachineRates {
            threads,
            matmul_n,
            matmul_gflops,
            stream_bytes,
            sum_gb_s,
            sum_1_thread_gb_s,
            copy_gb_s,
            last_level_cache_bytes: last_level_cache_bytes(),
        })
    }

    /// The rates as a markdown table.
    pub fn markdown(&self) -> String {
        format!(
            "| machine rate ({} threads) | value |\n|---|---:|\n| dense GEMM {n}×{n} (faer, 2n³ flops) | {:.1} GFLOP/s |\n| streaming sum over {:.0} MiB (read) | {:.2} GB/s |\n| streaming sum, 1 thread | {:.2} GB/s |\n| streaming copy over {:.0} MiB (read + write) | {:.2} GB/s |\n| last-level cache | {} |\n",
            self.threads,
            self.matmul_gflops,
            self.stream_bytes as f64 / MIB,
            self.sum_gb_s,
            self.sum_1_thread_gb_s,
            self.stream_bytes as f64 / MIB,
            self.copy_gb_s,
            self.last_level_cache_bytes
                .map_or("unknown".into(), |b| format!("{:.0} MiB", b as f64 / MIB)),
            n = self.matmul_n,
        )
    }
}

/// A sysfs cache size (`48K`, `1280K`, `48M`, or plain bytes) in bytes.
pub fn parse_cache_size(text: &str) -> Option<u64> {
    let t = text.trim();
    let (digits, scale) = match t.chars().last()? {
        'K' => (&t[..t.len() - 1], 1024),
        'M' => (&t[..t.len() - 1], 1024 * 1024),
        'G' => (&t[..t.len() - 1], 1024 * 1024 * 1024),
        _ => (t, 1),
    };
    digits.parse::<u64>().ok().map(|v| v * scale)
}

/// The largest cache of CPU 0 from `/sys/devices/system/cpu/cpu0/cache/index*/size`.
pub fn last_level_cache_bytes() -> Option<u64> {
    let dir = std::fs::read_dir("/sys/devices/system/cpu/cpu0/cache").ok()?;
    dir.filter_map(Result::ok)
        .filter_map(|e| std::fs::read_to_string(e.path().join("size")).ok())
        .filter_map(|s| parse_cache_size(&s))
        .max()
}

/// Bytes per MiB.
pub const MIB: f64 = 1024.0 * 1024.0;

fn check_positive(field: &str, v: usize) -> Result<(), BenchError> {
    if v == 0 {
        return Err(BenchError::invalid(field, v, "at least 1"));
    }
    Ok(())
}

/// Dense GEMM rate C = A·B of order `n` with faer on `threads` rayon threads: (best GFLOP/s
/// over `reps` timed runs after one warm-up, the largest relative error of 4 entries of C
/// recomputed by direct dot products — a check that the product timed is the product asked).
pub fn dense_matmul_gflops(
    n: usize,
    threads: usize,
    reps: usize,
) -> Result<(f64, f64), BenchError> {
    check_positive("matmul n", n)?;
    check_positive("threads", threads)?;
    check_positive("reps", reps)?;
    let a = Mat::<f64>::from_fn(n, n, |i, j| ((i * 7 + j * 3) % 11) as f64 - 5.0);
    let b = Mat::<f64>::from_fn(n, n, |i, j| ((i * 5 + j * 13) % 17) as f64 / 17.0 - 0.5);
    let mut c = Mat::<f64>::zeros(n, n);
    let par = if threads == 1 {
        Par::Seq
    } else {
        Par::rayon(threads)
    };
    let mut best = f64::INFINITY;
    for rep in 0..=reps {
        let t = Instant::now();
        matmul(c.as_mut(), Accum::Replace, a.as_ref(), b.as_ref(), 1.0, par);
        let s = t.elapsed().as_secs_f64();
        if rep > 0 {
            best = best.min(s);
        }
    }
    let mut err = 0.0f64;
    for (i, j) in [(0, 0), (n - 1, n - 1), (n / 2, n / 3), (n / 3, n - 1)] {
        let direct: f64 = (0..n).map(|k| a[(i, k)] * b[(k, j)]).sum();
        let scale: f64 = (0..n).map(|k| (a[(i, k)] * b[(k, j)]).abs()).sum();
        err = err.max((c[(i, j)] - direct).abs() / scale.max(f64::MIN_POSITIVE));
    }
    let flops = 2.0 * (n as f64).powi(3);
    Ok((flops / best / 1e9, err))
}

/// Streaming bandwidth over an array of `bytes` bytes split among `threads` threads: (best
/// sum GB/s, best copy GB/s) over `reps` runs. The array holds ones, so each sum is checked
/// against the element count (exact in f64 below 2⁵³); the copy moves the first half of the
/// array onto the second half (bytes read + written = `bytes`).
pub fn stream_bandwidth(
    bytes: usize,
    threads: usize,
    reps: usize,
) -> Result<(f64, f64), BenchError> {
    check_positive("threads", threads)?;
    check_positive("reps", reps)?;
    let n = bytes / 8;
    if n < 16 * threads {
        return Err(BenchError::invalid(
            "stream bytes",
            bytes,
            format!("at least {} (16 f64 per thread)", 128 * threads),
        ));
    }
    let mut data = vec![1.0f64; n];
    let mut best_sum = f64::INFINITY;
    for _ in 0..reps {
        let t = Instant::now();
        let total = parallel_sum(&data, threads);
        let s = t.elapsed().as_secs_f64();
        if total != n as f64 {
            return Err(BenchError::Parse {
                what: "streaming sum".into(),
                detail: format!("sum of {n} ones = {total}"),
            });
        }
        best_sum = best_sum.min(s);
    }
    let half = n / 2;
    let mut best_copy = f64::INFINITY;
    for _ in 0..reps {
        let (src, dst) = data.split_at_mut(half);
        let t = Instant::now();
        parallel_copy(src, &mut dst[..half], threads);
        best_copy = best_copy.min(t.elapsed().as_secs_f64());
    }
    let read = (n * 8) as f64;
    let moved = (2 * half * 8) as f64;
    Ok((read / best_sum / 1e9, moved / best_copy / 1e9))
}

/// Σ x over `threads` threads, each with 8 independent accumulators (so that the sum streams
/// at memory speed rather than at one add per floating-point latency).
fn parallel_sum(x: &[f64], threads: usize) -> f64 {
    let chunk = x.len().div_ceil(threads);
    std::thread::scope(|s| {
        let handles: Vec<_> = x
            .chunks(chunk)
            .map(|part| s.spawn(move || chunk_sum(part)))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or(f64::NAN))
            .sum()
    })
}

fn chunk_sum(x: &[f64]) -> f64 {
    let mut acc = [0.0f64; 8];
    let (blocks, rest) = x.as_chunks::<8>();
    for b in blocks {
        for k in 0..8 {
            acc[k] += b[k];
        }
    }
    acc.iter().sum::<f64>() + rest.iter().sum::<f64>()
}

/// dst ← src over `threads` threads.
fn parallel_copy(src: &[f64], dst: &mut [f64], threads: usize) {
    let chunk = src.len().div_ceil(threads);
    std::thread::scope(|s| {
        for (from, to) in src.chunks(chunk).zip(dst.chunks_mut(chunk)) {
            s.spawn(move || to.copy_from_slice(from));
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference: the 4 entries of C recomputed by direct dot products (integers and
    // sixteenths: exact to rounding), tolerance 1e-12 relative; a rate must be positive
    // and below 10⁴ GFLOP/s (no 2-core machine exceeds that).
    #[test]
    fn gemm_rate_is_measured_on_a_correct_product() {
        let (gflops, err) = dense_matmul_gflops(96, 2, 1).unwrap();
        assert!(err < 1e-12, "{err}");
        assert!(gflops > 0.0 && gflops < 1e4, "{gflops}");
        assert!(dense_matmul_gflops(0, 2, 1).is_err());
    }

    // Reference: the sum of n ones is n (checked inside); the copy leaves the second half
    // equal to the first; bandwidths positive and below 10⁴ GB/s.
    #[test]
    fn stream_rates_are_positive_and_bad_sizes_are_errors() {
        let (sum, copy) = stream_bandwidth(8 << 20, 2, 2).unwrap();
        assert!(
            sum > 0.0 && sum < 1e4 && copy > 0.0 && copy < 1e4,
            "{sum} {copy}"
        );
        let e = stream_bandwidth(8, 2, 1).unwrap_err().to_string();
        assert!(e.contains("stream bytes") && e.contains('8'), "{e}");
        let src: Vec<f64> = (0..1001).map(f64::from).collect();
        let mut dst = vec![0.0; 1001];
        parallel_copy(&src, &mut dst, 3);
        assert_eq!(src, dst);
        assert_eq!(parallel_sum(&src, 3), 500_500.0);
    }

    // Reference: the sysfs cache-size format of the Linux kernel's
    // Documentation/ABI/testing/sysfs-devices-system-cpu ("size: ... e.g. 32K"); 48M = 48·2²⁰.
    #[test]
    fn reads_sysfs_cache_sizes() {
        assert_eq!(parse_cache_size("48K\n"), Some(48 * 1024));
        assert_eq!(parse_cache_size("49152K"), Some(48 << 20));
        assert_eq!(parse_cache_size("48M"), Some(48 << 20));
        assert_eq!(parse_cache_size("512"), Some(512));
        assert_eq!(parse_cache_size("big"), None);
    }
}
