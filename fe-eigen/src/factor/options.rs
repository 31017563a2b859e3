//! What a shifted factorization is asked for ([`FactorOptions`]: the fill-reducing ordering,
//! faer's kernel, parallelism) and what it reports: the symbolic statistics ([`FactorStats`])
//! and the bytes of one numeric factorization ([`FactorizationBytes`]).

use crate::ordering::{Ordering, OrderingKind};

/// Which of faer's two numeric kernels to use.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum FactorKernel {
    /// faer decides from the flop / nnz ratio (supernodal for 2D/3D meshes).
    #[default]
    Auto,
    /// Always supernodal (dense blocks; fastest in 3D).
    Supernodal,
    /// Always simplicial (column by column; fine for very sparse factors).
    Simplicial,
}

/// Options of the shifted factorization.
#[derive(Debug, Clone)]
pub struct FactorOptions {
    /// Fill-reducing ordering (default AMD).
    pub ordering: Ordering,
    /// Numeric kernel (default: faer's automatic choice).
    pub kernel: FactorKernel,
    /// A pivot d_j with |d_j| ≤ `pivot_tolerance` · max_j |(K − σM)_jj| is treated as zero:
    /// σ is then numerically an eigenvalue and [`EigenError::SingularShift`](crate::EigenError::SingularShift) is returned.
    /// Default 1e-13.
    pub pivot_tolerance: f64,
    /// Use rayon parallelism in faer's numeric factorization (default true).
    pub parallel: bool,
    /// Use rayon parallelism in the per-iteration kernels: faer's triangular solves and the
    /// Lanczos' dense basis products (default false: measured on a 64k 3D Laplacian with
    /// METIS, sequential solves were 1.5-3× faster than parallel ones for 1-8 right-hand
    /// sides, see the `solve_blocks` example).
    pub parallel_solve: bool,
    /// Without `parallel_solve`, solve a block of right-hand sides as column groups on the
    /// rayon threads (one group per thread, each a sequential pass over L; default true).
    /// Each group reads the whole factor, so this trades memory traffic for the idle cores of
    /// the sequential solve: on the 2-core box the 8-column Lanczos block solves were 10-23 %
    /// faster (fine Bo 105 mesh at rest, 11 block solves: 4.46 and 4.74 s → 3.96 and 4.09 s;
    /// medium 8-speed sweep: 0.39 → 0.30-0.35 s per speed), interleaved runs. One thread or
    /// one column: the plain sequential solve.
    pub split_block_solves: bool,
}

impl Default for FactorOptions {
    fn default() -> Self {
        Self {
            ordering: Ordering::Amd,
            kernel: FactorKernel::Auto,
            pivot_tolerance: 1e-13,
            parallel: true,
            parallel_solve: false,
            split_block_solves: true,
        }
    }
}

/// Size and cost figures of the symbolic factorization, for reports.
#[derive(Debug, Clone, PartialEq)]
pub struct FactorStats {
    /// Problem size n.
    pub n: usize,
    /// Stored entries of the lower triangle of the union pattern of K and M (incl. diagonal).
    pub nnz_lower: usize,
    /// Entries of L (lower triangle incl. diagonal), Σ_j c_j.
    pub nnz_l: usize,
    /// Floating-point operations of one numeric LDLᵀ, Σ_j [η_j(η_j + 1) + η_j] with
    /// η_j = c_j − 1 the off-diagonal count of column j of L (rank-one updates + divisions).
    pub flops: f64,
    /// Bytes of the numeric factor values (supernodal blocks stored dense).
    pub factor_bytes: usize,
    /// "supernodal" or "simplicial".
    pub kernel: &'static str,
    /// Number of supernodes (0 for simplicial).
    pub supernodes: usize,
    /// Ordering used (displayed "amd", "metis", ...).
    pub ordering: OrderingKind,
    /// Wall-clock seconds of the ordering.
    pub ordering_seconds: f64,
    /// Wall-clock seconds of the symbolic factorization (including AMD when used).
    pub symbolic_seconds: f64,
}

/// The memory of one numeric factorization, bytes ([`PencilSymbolic::factorization_bytes`](super::PencilSymbolic::factorization_bytes)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FactorizationBytes {
    /// The factor's values, kept while the factor lives.
    pub factor: usize,
    /// The values of K − σM on the union pattern, freed when the factorization returns.
    pub values: usize,
    /// faer's workspace, freed when the factorization returns.
    pub workspace: usize,
}

impl FactorizationBytes {
    /// The peak while factorizing: factor + values + workspace.
    pub fn peak(&self) -> usize {
        self.factor + self.values + self.workspace
    }
}
