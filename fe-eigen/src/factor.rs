//! A reusable shifted factorization K − σM = P L D Lᵀ Pᵀ (faer's sparse LDLᵀ without
//! pivoting, supernodal or simplicial, with a fill-reducing permutation P).
//!
//! The symbolic analysis ([`PencilSymbolic::analyze`]) is done once for the union of the
//! patterns of K and M; every numeric factorization ([`PencilSymbolic::factorize`]) reuses it,
//! for any shift σ and for new values of K and M on the same patterns (Campbell sweeps).
//! By Sylvester's law of inertia the number of negative pivots of D equals the number of
//! eigenvalues of K x = λ M x below σ when M is positive definite (the Sturm-sequence count).

use std::sync::Arc;
use std::time::Instant;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::ldlt::factor::{LdltParams, LdltRegularization};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LdltRef, SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::traits::RealField;
use faer::{Conj, Mat, MatMut, Par, Side, Spec};

use crate::error::EigenError;
use crate::ordering::{Ordering, inverse_permutation, metis_nested_dissection};
use crate::pencil::{CscPattern, SymmetricCsc, SymmetricPencil};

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
    /// σ is then numerically an eigenvalue and [`EigenError::SingularShift`] is returned.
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
    /// Ordering used ("amd", "metis", ...).
    pub ordering: &'static str,
    /// Wall-clock seconds of the ordering.
    pub ordering_seconds: f64,
    /// Wall-clock seconds of the symbolic factorization (including AMD when used).
    pub symbolic_seconds: f64,
}

/// The memory of one numeric factorization, bytes ([`PencilSymbolic::factorization_bytes`]).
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

mod sealed {
    pub trait Sealed {}
    impl Sealed for f64 {}
    impl Sealed for f32 {}
}

/// The scalar of a numeric factorization: `f64` (the shift-invert operator, and the default
/// everywhere) or `f32` (a Sturm count at half the factor's bytes and 0.6-0.75 of its time on
/// the blade meshes; its inertia is trusted only after the a-posteriori check of
/// [`crate::sturm`]).
///
/// K − σM is always formed in f64 and rounded once per entry to the factor's scalar.
pub trait FactorScalar: RealField + Copy + sealed::Sealed {
    /// "double" or "single", for reports.
    const NAME: &'static str;
    /// Rounds an f64 to this scalar (round to nearest).
    fn from_f64(x: f64) -> Self;
    /// Widens this scalar to f64 (exact).
    fn to_f64(self) -> f64;
    /// Converts a vector of f64 values, reusing the allocation when this scalar is f64.
    fn from_f64_vec(v: Vec<f64>) -> Vec<Self>;
}

impl FactorScalar for f64 {
    const NAME: &'static str = "double";
    fn from_f64(x: f64) -> Self {
        x
    }
    fn to_f64(self) -> f64 {
        self
    }
    fn from_f64_vec(v: Vec<f64>) -> Vec<Self> {
        v
    }
}

impl FactorScalar for f32 {
    const NAME: &'static str = "single";
    fn from_f64(x: f64) -> Self {
        x as f32
    }
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    fn from_f64_vec(v: Vec<f64>) -> Vec<Self> {
        v.into_iter().map(|x| x as f32).collect()
    }
}

/// Counts of the signs of the pivots of D in K − σM = P L D Lᵀ Pᵀ (Sylvester's inertia).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Inertia {
    /// Negative pivots = eigenvalues of the pencil below σ (M positive definite).
    pub negative: usize,
    /// Positive pivots = eigenvalues above σ.
    pub positive: usize,
}

/// The symbolic analysis of K − σM for the union pattern of a [`SymmetricPencil`], reusable
/// for every shift and every new set of values on the same patterns.
#[derive(Debug)]
pub struct PencilSymbolic {
    n: usize,
    // Lower triangle (incl. diagonal) of the union pattern, canonical CSC.
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    diag_pos: Vec<usize>,
    // For every stored entry of K (resp. M) in its lower triangle, its union position;
    // u32::MAX for upper-triangle entries. M's map is None when M has K's pattern (one map
    // serves both). 32-bit positions halve the maps of large models.
    k_map: Vec<u32>,
    m_map: Option<Vec<u32>>,
    // The analysed patterns, shared with the pencil (not copied).
    k_pattern: Arc<CscPattern>,
    m_pattern: Arc<CscPattern>,
    symbolic: SymbolicCholesky<usize>,
    // perm[new] = old; identity when faer keeps no permutation.
    perm: Vec<usize>,
    stats: FactorStats,
    options: FactorOptions,
}

fn par_of(parallel: bool) -> Par {
    if parallel && rayon::current_num_threads() > 1 {
        Par::rayon(0)
    } else {
        Par::Seq
    }
}

fn map_into_union(
    a: &SymmetricCsc,
    col_ptr: &[usize],
    row_idx: &[usize],
) -> Result<Vec<u32>, EigenError> {
    if row_idx.len() >= u32::MAX as usize {
        return Err(EigenError::Factorization(format!(
            "the lower triangle of K and M has {} entries; at most {} are supported",
            row_idx.len(),
            u32::MAX - 1
        )));
    }
    let mut map = vec![u32::MAX; a.nnz()];
    for j in 0..a.n() {
        let urows = &row_idx[col_ptr[j]..col_ptr[j + 1]];
        let range = a.col_ptr()[j]..a.col_ptr()[j + 1];
        for (slot, &i) in map[range.clone()].iter_mut().zip(&a.row_idx()[range]) {
            if i >= j {
                let k = urows.binary_search(&i).map_err(|_| {
                    EigenError::Factorization(format!("internal: entry ({i}, {j}) not in union"))
                })?;
                *slot = (col_ptr[j] + k) as u32;
            }
        }
    }
    Ok(map)
}

impl PencilSymbolic {
    /// Symbolic analysis: the lower-triangular union pattern of K and M, the fill-reducing
    /// ordering of `options.ordering`, and faer's symbolic Cholesky (elimination tree, column
    /// counts, supernodes).
    pub fn analyze(pencil: &SymmetricPencil, options: &FactorOptions) -> Result<Self, EigenError> {
        if !(options.pivot_tolerance.is_finite() && options.pivot_tolerance >= 0.0) {
            return Err(EigenError::InvalidOption {
                field: "FactorOptions::pivot_tolerance",
                value: format!("{}", options.pivot_tolerance),
                expected: "a finite number >= 0".into(),
            });
        }
        let n = pencil.n();
        let (k, m) = (pencil.k(), pencil.m());
        // Union of the lower triangles, always with the diagonal.
        let mut col_ptr = Vec::with_capacity(n + 1);
        col_ptr.push(0);
        let mut row_idx = Vec::with_capacity(k.nnz() / 2 + n);
        let mut diag_pos = Vec::with_capacity(n);
        for j in 0..n {
            let kr = &k.row_idx()[k.col_ptr()[j]..k.col_ptr()[j + 1]];
            let mr = &m.row_idx()[m.col_ptr()[j]..m.col_ptr()[j + 1]];
            let (mut a, mut b) = (
                kr.partition_point(|&i| i < j),
                mr.partition_point(|&i| i < j),
            );
            diag_pos.push(row_idx.len());
            row_idx.push(j);
            while a < kr.len() || b < mr.len() {
                let next = match (kr.get(a), mr.get(b)) {
                    (Some(&x), Some(&y)) => x.min(y),
                    (Some(&x), None) => x,
                    (None, Some(&y)) => y,
                    (None, None) => break,
                };
                if kr.get(a) == Some(&next) {
                    a += 1;
                }
                if mr.get(b) == Some(&next) {
                    b += 1;
                }
                if next != j {
                    row_idx.push(next);
                }
            }
            col_ptr.push(row_idx.len());
        }
        let k_map = map_into_union(k, &col_ptr, &row_idx)?;
        let m_map = if Arc::ptr_eq(k.pattern(), m.pattern()) {
            None
        } else {
            Some(map_into_union(m, &col_ptr, &row_idx)?)
        };

        let t0 = Instant::now();
        let custom: Option<Vec<usize>> = match &options.ordering {
            Ordering::Metis => {
                let (cp, ri) = k_m_full_ptr(pencil);
                Some(metis_nested_dissection(n, &cp, &ri)?)
            }
            Ordering::Custom(p) => {
                inverse_permutation(p, n)?;
                Some(p.clone())
            }
            // faer's `Identity` ordering expects the upper triangle; an explicit identity
            // permutation goes through the same permuting path as every other ordering.
            Ordering::Natural => Some((0..n).collect()),
            Ordering::Amd => None,
        };
        let ordering_seconds = t0.elapsed().as_secs_f64();
        let inv = match &custom {
            Some(p) => Some(inverse_permutation(p, n)?),
            None => None,
        };

        let symbolic_pattern = SymbolicSparseColMatRef::new_checked(n, n, &col_ptr, None, &row_idx);
        let threshold = match options.kernel {
            FactorKernel::Auto => SupernodalThreshold::AUTO,
            FactorKernel::Supernodal => SupernodalThreshold::FORCE_SUPERNODAL,
            FactorKernel::Simplicial => SupernodalThreshold::FORCE_SIMPLICIAL,
        };
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: threshold,
            ..Default::default()
        };
        let t1 = Instant::now();
        let symbolic = {
            let ord =
                match (&custom, &inv) {
                    (Some(p), Some(q)) => SymmetricOrdering::Custom(
                        faer::perm::PermRef::new_checked(p.as_slice(), q.as_slice(), n),
                    ),
                    _ => SymmetricOrdering::Amd,
                };
            factorize_symbolic_cholesky(symbolic_pattern, Side::Lower, ord, params)
                .map_err(|e| EigenError::Factorization(format!("symbolic analysis: {e:?}")))?
        };
        let symbolic_seconds = t1.elapsed().as_secs_f64();
        let perm: Vec<usize> = match symbolic.perm() {
            Some(p) => p.arrays().0.to_vec(),
            None => (0..n).collect(),
        };
        let (nnz_l, flops, supernodes, kernel) = column_counts(&symbolic);
        let stats = FactorStats {
            n,
            nnz_lower: row_idx.len(),
            nnz_l,
            flops,
            factor_bytes: symbolic.len_val() * std::mem::size_of::<f64>(),
            kernel,
            supernodes,
            ordering: options.ordering.name(),
            ordering_seconds,
            symbolic_seconds,
        };
        Ok(Self {
            n,
            col_ptr,
            row_idx,
            diag_pos,
            k_map,
            m_map,
            k_pattern: Arc::clone(k.pattern()),
            m_pattern: Arc::clone(m.pattern()),
            symbolic,
            perm,
            stats,
            options: options.clone(),
        })
    }

    /// Bytes this analysis holds: its union pattern, position maps and permutation, faer's
    /// symbolic structure (supernode row indices and pointers, or the simplicial pattern of L
    /// and the elimination tree) and the analysed K and M patterns it keeps (shared with the
    /// pencil it was analysed from while that pencil lives; its own once that pencil is gone,
    /// as in a model that analyses a copy of its matrices).
    pub fn memory_bytes(&self) -> usize {
        let w = std::mem::size_of::<usize>();
        let own = w * (self.col_ptr.len() + self.row_idx.len() + self.diag_pos.len())
            + std::mem::size_of::<u32>()
                * (self.k_map.len() + self.m_map.as_ref().map_or(0, Vec::len))
            + w * self.perm.len();
        let faer = match self.symbolic.raw() {
            SymbolicCholeskyRaw::Supernodal(s) => {
                // begin, col_ptr_for_row_idx, col_ptr_for_val, nnz_per_super and the
                // row-major supernode graph (at most one entry per supernode row index)
                w * (4 * (s.n_supernodes() + 1) + 2 * s.row_idx().len())
            }
            SymbolicCholeskyRaw::Simplicial(s) => {
                w * (s.col_ptr().len() + s.row_idx().len() + self.n)
            }
        } + 2 * w * self.n;
        let pattern = |p: &CscPattern| w * (p.col_ptr().len() + p.row_idx().len());
        let patterns = pattern(&self.k_pattern)
            + if Arc::ptr_eq(&self.k_pattern, &self.m_pattern) {
                0
            } else {
                pattern(&self.m_pattern)
            };
        own + faer + patterns
    }

    /// Bytes one numeric factorization ([`Self::factorize`]) allocates: the factor's values
    /// (kept, [`FactorStats::factor_bytes`]) and, while it runs, the values of K − σM on the
    /// union pattern and faer's workspace (a permuted copy of that matrix and the largest
    /// supernodal update), exactly as faer computes its requirement.
    pub fn factorization_bytes(&self) -> FactorizationBytes {
        self.factorization_bytes_as::<f64>()
    }

    /// Like [`Self::factorization_bytes`] for a factorization in scalar `T`
    /// ([`Self::factorize_as`]): the factor and faer's workspace in `T`; the values of K − σM
    /// in f64 plus, for f32, their rounded copy (both live while it is made).
    pub fn factorization_bytes_as<T: FactorScalar>(&self) -> FactorizationBytes {
        let params: Spec<LdltParams, T> = Default::default();
        let workspace = self
            .symbolic
            .factorize_numeric_ldlt_scratch::<T>(par_of(self.options.parallel), params)
            .size_bytes();
        let t = std::mem::size_of::<T>();
        let f = std::mem::size_of::<f64>();
        FactorizationBytes {
            factor: self.symbolic.len_val() * t,
            values: self.row_idx.len() * if t == f { f } else { f + t },
            workspace,
        }
    }

    /// Bytes of faer's workspace for one block solve with `rhs` right-hand sides.
    pub fn solve_workspace_bytes(&self, rhs: usize) -> usize {
        self.symbolic
            .solve_in_place_scratch::<f64>(rhs, par_of(self.options.parallel_solve))
            .size_bytes()
    }

    /// Size and cost figures (nnz(L), flops, bytes, timings).
    pub fn stats(&self) -> &FactorStats {
        &self.stats
    }

    /// Problem size n.
    pub fn n(&self) -> usize {
        self.n
    }

    /// The options this analysis was made with.
    pub fn options(&self) -> &FactorOptions {
        &self.options
    }

    /// The fill-reducing permutation, `perm[new] = old`.
    pub fn permutation(&self) -> &[usize] {
        &self.perm
    }

    fn check_pattern(
        name: &'static str,
        a: &SymmetricCsc,
        pattern: &Arc<CscPattern>,
    ) -> Result<(), EigenError> {
        if Arc::ptr_eq(a.pattern(), pattern) {
            return Ok(());
        }
        let (cp, ri) = (pattern.col_ptr(), pattern.row_idx());
        if a.col_ptr() != cp || a.row_idx() != ri {
            let col = (0..a.n())
                .find(|&j| {
                    a.col_ptr().get(j + 1) != cp.get(j + 1)
                        || a.row_idx()[a.col_ptr()[j]..a.col_ptr()[j + 1]]
                            != ri[cp[j]..cp[j + 1].min(ri.len())]
                })
                .unwrap_or(0);
            return Err(EigenError::PatternMismatch {
                matrix: name,
                detail: format!("first difference in column {col}"),
            });
        }
        Ok(())
    }

    /// Numeric LDLᵀ of K − σM for the pencil's current values (which must lie on the analysed
    /// patterns; new values on the same patterns are fine, e.g. K(Ω) in a Campbell sweep).
    ///
    /// Errors: σ not finite; a pattern other than the analysed one; a zero, near-zero
    /// (see [`FactorOptions::pivot_tolerance`]) or non-finite pivot ([`EigenError::SingularShift`]).
    pub fn factorize(
        &self,
        pencil: &SymmetricPencil,
        sigma: f64,
    ) -> Result<ShiftedFactor<'_>, EigenError> {
        self.factorize_as::<f64>(pencil, sigma)
    }

    /// [`Self::factorize`] in scalar `T`: K − σM is formed in f64, rounded entrywise to `T`
    /// and factorized in `T` on the same symbolic analysis. With `T = f32` the factor takes
    /// half the bytes; it is the exact LDLᵀ of no matrix in particular, only of some
    /// F = K − σM + E with E of the order of f32 rounding — see [`crate::sturm`] for when its
    /// inertia may be taken for that of K − σM. The same errors as [`Self::factorize`]
    /// (the pivot tolerance applies relative to the f64 diagonal).
    pub fn factorize_as<T: FactorScalar>(
        &self,
        pencil: &SymmetricPencil,
        sigma: f64,
    ) -> Result<ShiftedFactor<'_, T>, EigenError> {
        if !sigma.is_finite() {
            return Err(EigenError::NonFinite {
                field: "shift".into(),
                value: sigma,
            });
        }
        if pencil.n() != self.n {
            return Err(EigenError::DimensionMismatch {
                field: "pencil size",
                expected: self.n,
                found: pencil.n(),
            });
        }
        Self::check_pattern("K", pencil.k(), &self.k_pattern)?;
        Self::check_pattern("M", pencil.m(), &self.m_pattern)?;
        let t0 = Instant::now();
        let mut values = vec![0.0; self.row_idx.len()];
        for (p, &u) in self.k_map.iter().enumerate() {
            if u != u32::MAX {
                values[u as usize] += pencil.k().values()[p];
            }
        }
        let m_map = self.m_map.as_ref().unwrap_or(&self.k_map);
        for (p, &u) in m_map.iter().enumerate() {
            if u != u32::MAX {
                values[u as usize] -= sigma * pencil.m().values()[p];
            }
        }
        let diag_scale = self
            .diag_pos
            .iter()
            .map(|&d| values[d].abs())
            .fold(0.0, f64::max);
        let threshold = self.options.pivot_tolerance * diag_scale;
        let values = T::from_f64_vec(values);
        let a = SparseColMatRef::new(
            SymbolicSparseColMatRef::new_checked(
                self.n,
                self.n,
                &self.col_ptr,
                None,
                &self.row_idx,
            ),
            &values,
        );
        let par = par_of(self.options.parallel);
        let params: Spec<LdltParams, T> = Default::default();
        let mut l_values = vec![T::from_f64(0.0); self.symbolic.len_val()];
        let req = self
            .symbolic
            .factorize_numeric_ldlt_scratch::<T>(par, params);
        let mut mem = MemBuffer::try_new(req)
            .map_err(|_| EigenError::Factorization("out of memory for LDL^T workspace".into()))?;
        let stack = MemStack::new(&mut mem);
        let result = self.symbolic.factorize_numeric_ldlt(
            &mut l_values,
            a,
            Side::Lower,
            LdltRegularization::default(),
            par,
            stack,
            params,
        );
        drop(mem);
        drop(values);
        if let Err(faer::linalg::cholesky::ldlt::factor::LdltError::ZeroPivot { index }) = result {
            // faer's simplicial kernel reports the 1-based column, the supernodal one 0-based.
            let index = match self.symbolic.raw() {
                SymbolicCholeskyRaw::Simplicial(_) => index.saturating_sub(1),
                SymbolicCholeskyRaw::Supernodal(_) => index,
            };
            return Err(EigenError::SingularShift {
                shift: sigma,
                index: self.perm.get(index).copied().unwrap_or(index),
                pivot: 0.0,
                threshold,
            });
        }
        let pivots = diagonal_of_d(&self.symbolic, &l_values);
        let mut negative = 0;
        for (j, &d) in pivots.iter().enumerate() {
            if !d.is_finite() || d.abs() <= threshold {
                return Err(EigenError::SingularShift {
                    shift: sigma,
                    index: self.perm[j],
                    pivot: if d.is_finite() { d } else { 0.0 },
                    threshold,
                });
            }
            if d < 0.0 {
                negative += 1;
            }
        }
        Ok(ShiftedFactor {
            symbolic: self,
            l_values,
            sigma,
            inertia: Inertia {
                negative,
                positive: self.n - negative,
            },
            numeric_seconds: t0.elapsed().as_secs_f64(),
        })
    }
}

// The full (both-triangle) union pattern of K and M, without values, for METIS.
fn k_m_full_ptr(pencil: &SymmetricPencil) -> (Vec<usize>, Vec<usize>) {
    let (k, m) = (pencil.k(), pencil.m());
    let mut col_ptr = Vec::with_capacity(k.n() + 1);
    col_ptr.push(0);
    let mut rows = Vec::with_capacity(k.nnz());
    for j in 0..k.n() {
        let start = rows.len();
        rows.extend_from_slice(&k.row_idx()[k.col_ptr()[j]..k.col_ptr()[j + 1]]);
        rows.extend_from_slice(&m.row_idx()[m.col_ptr()[j]..m.col_ptr()[j + 1]]);
        rows[start..].sort_unstable();
        let mut w = start;
        for r in start..rows.len() {
            if r == start || rows[r] != rows[w - 1] {
                rows[w] = rows[r];
                w += 1;
            }
        }
        rows.truncate(w);
        col_ptr.push(rows.len());
    }
    (col_ptr, rows)
}

// nnz(L), flops, supernode count and kernel name from the symbolic structure.
fn column_counts(symbolic: &SymbolicCholesky<usize>) -> (usize, f64, usize, &'static str) {
    let mut nnz = 0usize;
    let mut flops = 0.0f64;
    let mut add = |c: usize| {
        nnz += c;
        let eta = (c - 1) as f64;
        flops += eta * (eta + 1.0) + eta;
    };
    match symbolic.raw() {
        SymbolicCholeskyRaw::Supernodal(s) => {
            let ns = s.n_supernodes();
            for k in 0..ns {
                let ncols = s.supernode_end()[k] - s.supernode_begin()[k];
                let below = s.col_ptr_for_row_idx()[k + 1] - s.col_ptr_for_row_idx()[k];
                for j in 0..ncols {
                    add(ncols - j + below);
                }
            }
            (nnz, flops, ns, "supernodal")
        }
        SymbolicCholeskyRaw::Simplicial(s) => {
            let cp = s.col_ptr();
            for j in 0..s.nrows() {
                add(cp[j + 1] - cp[j]);
            }
            (nnz, flops, 0, "simplicial")
        }
    }
}

// The pivots d_j (in permuted order) stored on the diagonal of faer's LDLᵀ factor.
fn diagonal_of_d<T: FactorScalar>(symbolic: &SymbolicCholesky<usize>, values: &[T]) -> Vec<f64> {
    let n = symbolic.nrows();
    let mut d = vec![0.0; n];
    match symbolic.raw() {
        SymbolicCholeskyRaw::Supernodal(s) => {
            for k in 0..s.n_supernodes() {
                let start = s.supernode_begin()[k];
                let ncols = s.supernode_end()[k] - start;
                let nrows = ncols + s.col_ptr_for_row_idx()[k + 1] - s.col_ptr_for_row_idx()[k];
                let base = s.col_ptr_for_val()[k];
                for j in 0..ncols {
                    // column-major block nrows × ncols; diagonal (j, j)
                    d[start + j] = values[base + j * nrows + j].to_f64();
                }
            }
        }
        SymbolicCholeskyRaw::Simplicial(s) => {
            let f = s.factor();
            let (cp, ri) = (f.col_ptr(), f.row_idx());
            for j in 0..n {
                for p in cp[j]..cp[j + 1] {
                    if ri[p] == j {
                        d[j] = values[p].to_f64();
                    }
                }
            }
        }
    }
    d
}

/// A numeric factorization K − σM = P L D Lᵀ Pᵀ in scalar `T` (f64 unless made by
/// [`PencilSymbolic::factorize_as`]), borrowing its [`PencilSymbolic`].
#[derive(Debug)]
pub struct ShiftedFactor<'a, T = f64> {
    symbolic: &'a PencilSymbolic,
    l_values: Vec<T>,
    sigma: f64,
    inertia: Inertia,
    numeric_seconds: f64,
}

impl<T: FactorScalar> ShiftedFactor<'_, T> {
    /// The shift σ.
    pub fn shift(&self) -> f64 {
        self.sigma
    }

    /// Signs of the pivots: `negative` = number of eigenvalues of K x = λ M x below σ.
    pub fn inertia(&self) -> Inertia {
        self.inertia
    }

    /// Wall-clock seconds of the numeric factorization.
    pub fn numeric_seconds(&self) -> f64 {
        self.numeric_seconds
    }

    /// Problem size n.
    pub fn n(&self) -> usize {
        self.symbolic.n
    }

    /// Solves (K − σM) X = B in place for all columns of `rhs` at once (block solve: one pass
    /// over L for all right-hand sides).
    ///
    /// With [`FactorOptions::split_block_solves`] (and not `parallel_solve`) the columns are
    /// solved in groups, one per rayon thread, concurrently; the result is the same to
    /// rounding, not bit for bit (faer's kernels order a column's sums by the block width;
    /// tests/factor.rs bounds the difference by 1e-14 relative).
    pub fn solve_in_place(&self, rhs: MatMut<'_, T>) -> Result<(), EigenError> {
        if rhs.nrows() != self.symbolic.n {
            return Err(EigenError::DimensionMismatch {
                field: "rhs.nrows()",
                expected: self.symbolic.n,
                found: rhs.nrows(),
            });
        }
        let options = &self.symbolic.options;
        let groups = if options.split_block_solves && !options.parallel_solve {
            rayon::current_num_threads().min(rhs.ncols())
        } else {
            1
        };
        self.solve_groups(rhs, groups)
    }

    /// Solves `rhs` as `groups` column groups, halving recursively under `rayon::join`.
    fn solve_groups(&self, rhs: MatMut<'_, T>, groups: usize) -> Result<(), EigenError> {
        if groups <= 1 || rhs.ncols() < 2 {
            return self.solve_block(rhs);
        }
        let left = groups / 2;
        let at = rhs.ncols() * left / groups;
        let (a, b) = rhs.split_at_col_mut(at);
        let (ra, rb) = rayon::join(
            || self.solve_groups(a, left),
            || self.solve_groups(b, groups - left),
        );
        ra.and(rb)
    }

    /// One pass over L for all columns of `rhs` (faer's supernodal or simplicial solve).
    fn solve_block(&self, rhs: MatMut<'_, T>) -> Result<(), EigenError> {
        let par = par_of(self.symbolic.options.parallel_solve);
        let req = self
            .symbolic
            .symbolic
            .solve_in_place_scratch::<T>(rhs.ncols(), par);
        let mut mem = MemBuffer::try_new(req)
            .map_err(|_| EigenError::Factorization("out of memory for solve workspace".into()))?;
        let stack = MemStack::new(&mut mem);
        LdltRef::new(&self.symbolic.symbolic, &self.l_values).solve_in_place_with_conj(
            Conj::No,
            rhs,
            par,
            stack,
        );
        Ok(())
    }

    /// Bytes of the factor's values.
    pub fn factor_bytes(&self) -> usize {
        self.l_values.len() * std::mem::size_of::<T>()
    }
}

impl ShiftedFactor<'_> {
    /// Solves (K − σM) x = b for one right-hand side.
    pub fn solve(&self, b: &[f64]) -> Result<Vec<f64>, EigenError> {
        let mut x = Mat::from_fn(b.len(), 1, |i, _| b[i]);
        self.solve_in_place(x.as_mut())?;
        Ok(x.col_as_slice(0).to_vec())
    }
}
