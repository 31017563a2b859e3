//! A reusable shifted factorization K − σM = P L D Lᵀ Pᵀ (faer's sparse LDLᵀ without
//! pivoting, supernodal or simplicial, with a fill-reducing permutation P).
//!
//! The symbolic analysis ([`PencilSymbolic::analyze`]) is done once for the union of the
//! patterns of K and M; every numeric factorization ([`PencilSymbolic::factorize`]) reuses it,
//! for any shift σ and for new values of K and M on the same patterns (Campbell sweeps).
//! By Sylvester's law of inertia the number of negative pivots of D equals the number of
//! eigenvalues of K x = λ M x below σ when M is positive definite (the Sturm-sequence count).
//!
//! This file holds the symbolic analysis; its submodules `options` the options and
//! statistics ([`FactorOptions`], [`FactorStats`], [`FactorizationBytes`]), `scalar` the
//! factor's scalar ([`FactorScalar`]: f64 or f32), and `numeric` the numeric factorization and
//! the block solves of [`ShiftedFactor`].

use std::sync::{Arc, Mutex, Weak};
use std::time::Instant;

use faer::linalg::cholesky::ldlt::factor::LdltParams;
use faer::sparse::SymbolicSparseColMatRef;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::{Par, Side, Spec};

use crate::error::EigenError;
use crate::ordering::{Ordering, inverse_permutation, metis_nested_dissection_lower};
use crate::pencil::{CscPattern, SymmetricCsc, SymmetricPencil};

mod numeric;
mod options;
mod scalar;
pub use numeric::ShiftedFactor;
pub use options::{FactorKernel, FactorOptions, FactorStats, FactorizationBytes};
pub use scalar::FactorScalar;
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
    // What recognises a pencil's K (resp. M) as the analysed one: its column pointers, with
    // the map and the union pattern above for the rows of the lower triangle, the only
    // entries a factorization reads (M's pointers are None with K's pattern). No copy of the
    // patterns is kept: at the paper mesh one is 0.55 GB. The source patterns themselves,
    // weakly (holding no rows), for the quick answer when a pencil shares them.
    k_col_ptr: Vec<usize>,
    m_col_ptr: Option<Vec<usize>>,
    k_source: Weak<CscPattern>,
    m_source: Weak<CscPattern>,
    symbolic: SymbolicCholesky<usize>,
    // perm[new] = old; identity when faer keeps no permutation.
    perm: Vec<usize>,
    stats: FactorStats,
    options: FactorOptions,
    // The values of a released f64 factor, lent to the next f64 factorization for the span
    // of [`Self::reusing`] (see there).
    spare: Mutex<Option<Vec<f64>>>,
}

fn par_of(parallel: bool) -> Par {
    if parallel && rayon::current_num_threads() > 1 {
        Par::rayon(0)
    } else {
        Par::Seq
    }
}

fn map_into_union(
    n: usize,
    (a_col_ptr, a_row_idx): (&[usize], &[usize]),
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
    let mut map = vec![u32::MAX; a_row_idx.len()];
    for j in 0..n {
        let urows = &row_idx[col_ptr[j]..col_ptr[j + 1]];
        let range = a_col_ptr[j]..a_col_ptr[j + 1];
        for (slot, &i) in map[range.clone()].iter_mut().zip(&a_row_idx[range]) {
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
    ///
    /// The analysis keeps no copy of K's and M's patterns: a pencil given to
    /// [`Self::factorize`] later is recognised by its column pointers and the rows of its lower
    /// triangle, the only entries a factorization reads (at once when it shares this pencil's
    /// patterns).
    pub fn analyze(pencil: &SymmetricPencil, options: &FactorOptions) -> Result<Self, EigenError> {
        let (k, m) = (pencil.k().pattern(), pencil.m().pattern());
        let mut symbolic = Self::analyze_shared(
            pencil.n(),
            (k.col_ptr(), k.row_idx()),
            (!Arc::ptr_eq(k, m)).then(|| (m.col_ptr(), m.row_idx())),
            options,
        )?;
        symbolic.k_source = Arc::downgrade(k);
        symbolic.m_source = Arc::downgrade(m);
        Ok(symbolic)
    }

    /// [`Self::analyze`] from the sparsity patterns of K and M alone, for a caller that keeps
    /// its matrices in faer's form and will make pencils of them later (an FE model analysed
    /// once at its build): no value is read or copied, and neither matrix is checked for
    /// symmetry here (the pencils are, when they are made).
    ///
    /// Errors: a non-square K, an M of another size, or a pattern that is not compact,
    /// canonical compressed-column form ([`EigenError::NotCanonical`]).
    pub fn analyze_patterns(
        k: SymbolicSparseColMatRef<'_, usize>,
        m: SymbolicSparseColMatRef<'_, usize>,
        options: &FactorOptions,
    ) -> Result<Self, EigenError> {
        let n = k.nrows();
        let k = canonical_parts("K", k, n)?;
        let m = canonical_parts("M", m, n)?;
        Self::analyze_shared(n, k, (m != k).then_some(m), options)
    }

    // The analysis of canonical patterns `k` and `m` (None: M has K's pattern) of size n.
    fn analyze_shared(
        n: usize,
        k: (&[usize], &[usize]),
        m: Option<(&[usize], &[usize])>,
        options: &FactorOptions,
    ) -> Result<Self, EigenError> {
        if !(options.pivot_tolerance.is_finite() && options.pivot_tolerance >= 0.0) {
            return Err(EigenError::InvalidOption {
                field: "FactorOptions::pivot_tolerance",
                value: format!("{}", options.pivot_tolerance),
                expected: "a finite number >= 0".into(),
            });
        }
        // Union of the lower triangles, always with the diagonal.
        let mut col_ptr = Vec::with_capacity(n + 1);
        col_ptr.push(0);
        let (kc, kr_all) = k;
        let (mc, mr_all) = m.unwrap_or(k);
        let mut row_idx = Vec::with_capacity(kr_all.len() / 2 + n);
        let mut diag_pos = Vec::with_capacity(n);
        for j in 0..n {
            let kr = &kr_all[kc[j]..kc[j + 1]];
            let mr = &mr_all[mc[j]..mc[j + 1]];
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
        let k_map = map_into_union(n, k, &col_ptr, &row_idx)?;
        let m_map = match m {
            Some(m) => Some(map_into_union(n, m, &col_ptr, &row_idx)?),
            None => None,
        };

        let t0 = Instant::now();
        let custom: Option<Vec<usize>> = match &options.ordering {
            Ordering::Metis => Some(metis_nested_dissection_lower(n, &col_ptr, &row_idx)?),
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
            ordering: options.ordering.kind(),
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
            k_col_ptr: kc.to_vec(),
            m_col_ptr: m.map(|(mc, _)| mc.to_vec()),
            k_source: Weak::new(),
            m_source: Weak::new(),
            symbolic,
            perm,
            stats,
            options: options.clone(),
            spare: Mutex::new(None),
        })
    }

    /// Runs `work` with `released`'s storage lent to the f64 factorizations `work` makes on
    /// this analysis: the first of them factorizes into those pages instead of fresh ones,
    /// and whatever `work` did not take is freed when it returns, so memory never holds more
    /// than it would without the loan. For a factor that is dropped just before another
    /// factorization of the same analysis: the eigen factor before the Sturm count, a
    /// preconditioner before its count (both done so here), or a caller's own sequence of
    /// shifts. Fresh pages cost the kernel's zeroing on first touch.
    pub fn reusing<R>(&self, released: ShiftedFactor<'_, f64>, work: impl FnOnce() -> R) -> R {
        self.lend(Some(released.l_values));
        let out = work();
        self.lend(None);
        out
    }

    fn lend(&self, storage: Option<Vec<f64>>) {
        let mut spare = self
            .spare
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        *spare = storage;
    }

    // The lent storage of `reusing`, when it fits a factor of this analysis.
    fn take_spare(&self) -> Option<Vec<f64>> {
        let mut spare = self
            .spare
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        spare.take().filter(|v| v.len() == self.symbolic.len_val())
    }

    /// Bytes this analysis holds: its union pattern, position maps and permutation, faer's
    /// symbolic structure (supernode row indices and pointers, or the simplicial pattern of L
    /// and the elimination tree) and the column pointers of the analysed K and M (it keeps no
    /// copy of their row indices).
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
        let pointers = w * (self.k_col_ptr.len() + self.m_col_ptr.as_ref().map_or(0, Vec::len));
        own + faer + pointers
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

    // Whether `a` (K or M of a pencil) has the analysed pattern where a factorization reads
    // it: the same column pointers, and in every column the same split between the upper
    // and the lower triangle and the same lower rows (the map sends each lower entry to its
    // union position, whose row is recorded). Upper rows are not compared: the
    // factorization never reads them, and the pencil's own check ties them to the lower
    // ones. A pencil sharing the analysed pattern itself passes at once.
    fn check_pattern(
        &self,
        name: &'static str,
        a: &SymmetricCsc,
        source: &Weak<CscPattern>,
        col_ptr: &[usize],
        map: &[u32],
    ) -> Result<(), EigenError> {
        if std::ptr::eq(source.as_ptr(), Arc::as_ptr(a.pattern())) {
            return Ok(());
        }
        let mismatch = |col: usize| {
            Err(EigenError::PatternMismatch {
                matrix: name,
                detail: format!("first difference in column {col}"),
            })
        };
        let (cp, ri) = (a.col_ptr(), a.row_idx());
        if cp != col_ptr {
            let col = (0..self.n)
                .find(|&j| cp.get(j + 1) != col_ptr.get(j + 1))
                .unwrap_or(0);
            return mismatch(col);
        }
        for j in 0..self.n {
            let union = self.col_ptr[j]..self.col_ptr[j + 1];
            for p in cp[j]..cp[j + 1] {
                let (i, u) = (ri[p], map[p]);
                let same = if i >= j {
                    u != u32::MAX && union.contains(&(u as usize)) && self.row_idx[u as usize] == i
                } else {
                    u == u32::MAX
                };
                if !same {
                    return mismatch(j);
                }
            }
        }
        Ok(())
    }
}

// The column pointers and row indices of faer's pattern `a`, checked to be an n × n
// compact canonical pattern (rows strictly increasing within each column, below n).
fn canonical_parts<'a>(
    name: &'static str,
    a: SymbolicSparseColMatRef<'a, usize>,
    n: usize,
) -> Result<(&'a [usize], &'a [usize]), EigenError> {
    let (nrows_field, ncols_field) = crate::pencil::dimension_fields(name);
    for (field, found) in [(nrows_field, a.nrows()), (ncols_field, a.ncols())] {
        if found != n {
            return Err(EigenError::DimensionMismatch {
                field,
                expected: n,
                found,
            });
        }
    }
    let not_canonical = |col: usize, detail: String| {
        Err(EigenError::NotCanonical {
            matrix: name,
            col,
            detail,
        })
    };
    if a.col_nnz().is_some() {
        return not_canonical(
            0,
            "per-column counts are given (an uncompressed pattern)".into(),
        );
    }
    let (col_ptr, row_idx) = (a.col_ptr(), a.row_idx());
    for j in 0..n {
        let rows = &row_idx[col_ptr[j]..col_ptr[j + 1]];
        if let Some(w) = rows.windows(2).find(|w| w[0] >= w[1]) {
            return not_canonical(j, format!("row {} follows row {}", w[1], w[0]));
        }
        if let Some(&last) = rows.last()
            && last >= n
        {
            return not_canonical(j, format!("row {last} is out of range 0..{n}"));
        }
    }
    Ok((&col_ptr[..n + 1], &row_idx[..col_ptr[n]]))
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

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::{SparseColMat, Triplet};

    fn laplacian_pencil(n: usize) -> SymmetricPencil {
        let mut k = Vec::new();
        for i in 0..n {
            k.push(Triplet::new(i, i, 2.0));
            if i + 1 < n {
                k.push(Triplet::new(i, i + 1, -1.0));
                k.push(Triplet::new(i + 1, i, -1.0));
            }
        }
        let m: Vec<_> = (0..n).map(|i| Triplet::new(i, i, 1.0)).collect();
        SymmetricPencil::new(
            SparseColMat::try_new_from_triplets(n, n, &k)
                .expect("K")
                .as_ref(),
            SparseColMat::try_new_from_triplets(n, n, &m)
                .expect("M")
                .as_ref(),
        )
        .expect("pencil")
    }

    // A released factor's storage serves the next f64 factorization inside `reusing` (the
    // same allocation, the right inertia: eigenvalues 2 − 2cos(kπ/41) of the 1D Laplacian,
    // 7 of them below 0.35), and nothing is held after it.
    #[test]
    fn a_released_factor_lends_its_storage_once() {
        let pencil = laplacian_pencil(40);
        let symbolic =
            PencilSymbolic::analyze(&pencil, &FactorOptions::default()).expect("analysis");
        let below = |s: f64| {
            (1..=40)
                .filter(|&k| 2.0 - 2.0 * (k as f64 * std::f64::consts::PI / 41.0).cos() < s)
                .count()
        };
        let first = symbolic.factorize(&pencil, 0.01).expect("first");
        assert_eq!(first.inertia().negative, below(0.01));
        let storage = first.l_values.as_ptr();
        let (second, third) = symbolic.reusing(first, || {
            let second = symbolic.factorize(&pencil, 0.35).expect("second");
            let third = symbolic.factorize(&pencil, 0.35).expect("third");
            (second, third)
        });
        assert_eq!(second.inertia().negative, below(0.35));
        assert_eq!(below(0.35), 7);
        assert_eq!(second.l_values.as_ptr(), storage);
        assert_ne!(third.l_values.as_ptr(), storage);
        assert_eq!(second.l_values, third.l_values);
        // an unused loan is freed when the work returns
        symbolic.reusing(second, || ());
        assert!(symbolic.spare.lock().expect("lock").is_none());
    }
}
