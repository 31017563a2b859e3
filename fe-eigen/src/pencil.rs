//! The symmetric pencil (K, M): validated, canonical (sorted, duplicate-free) compressed-column
//! copies of both matrices, sparse products with them, and the norm estimate ‖K‖ used in the
//! relative residual ‖Kx − λMx‖ / (‖K‖‖x‖).

use std::sync::Arc;

use faer::sparse::{SparseColMat, SparseColMatRef};
use faer::{Mat, MatMut, MatRef};
use rayon::prelude::*;

use crate::error::EigenError;

/// A canonical compressed-column sparsity pattern (rows sorted and unique within each
/// column), shared between matrices that have it: K and M of one FE assembly. A symbolic
/// analysis made from a pencil knows its patterns weakly, to recognise them at once.
#[derive(Debug, PartialEq, Eq)]
pub struct CscPattern {
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
}

impl CscPattern {
    /// Column pointers (n + 1).
    pub fn col_ptr(&self) -> &[usize] {
        &self.col_ptr
    }

    /// Row indices, sorted within each column.
    pub fn row_idx(&self) -> &[usize] {
        &self.row_idx
    }
}

/// A symmetric sparse matrix in canonical compressed-column form (rows sorted within each
/// column, duplicates summed), with BOTH triangles stored.
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetricCsc {
    n: usize,
    pattern: Arc<CscPattern>,
    values: Vec<f64>,
}

impl SymmetricCsc {
    /// Takes ownership of `a` (no copy when it is already canonical, as an FE assembly's
    /// matrix is; otherwise it is canonicalized as [`Self::from_faer`] does) and checks it as
    /// [`Self::from_faer`] does. When `share` holds the same pattern, that allocation is used
    /// and `a`'s own is freed, so that K and M of one assembly store their pattern once.
    pub fn from_owned(
        name: &'static str,
        a: SparseColMat<usize, f64>,
        n: usize,
        share: Option<&Arc<CscPattern>>,
    ) -> Result<Self, EigenError> {
        let canonical = a.nrows() == n
            && a.ncols() == n
            && a.symbolic().col_nnz().is_none()
            && (0..n).all(|j| {
                a.symbolic()
                    .row_idx_of_col_raw(j)
                    .windows(2)
                    .all(|w| w[0] < w[1])
            });
        if !canonical {
            let mut out = Self::from_faer(name, a.as_ref(), n)?;
            if let Some(shared) = share {
                out.share_pattern(shared);
            }
            return Ok(out);
        }
        let (symbolic, values) = a.into_parts();
        if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(EigenError::NonFinite {
                field: format!("{name} value #{i}"),
                value: *v,
            });
        }
        let (_, _, col_ptr, _, row_idx) = symbolic.into_parts();
        let mut out = Self {
            n,
            pattern: Arc::new(CscPattern { col_ptr, row_idx }),
            values,
        };
        if let Some(shared) = share {
            out.share_pattern(shared);
        }
        out.check_symmetric(name)?;
        Ok(out)
    }

    /// Uses `shared` instead of its own pattern when the two are equal, freeing its own: K
    /// and M of one assembly then store their pattern once.
    fn share_pattern(&mut self, shared: &Arc<CscPattern>) {
        if !Arc::ptr_eq(&self.pattern, shared) && **shared == *self.pattern {
            self.pattern = Arc::clone(shared);
        }
    }

    /// The shared pattern.
    pub fn pattern(&self) -> &Arc<CscPattern> {
        &self.pattern
    }

    /// Copies `a` into canonical form and checks it: square of size `n`, finite, and
    /// symmetric in pattern and value (|a_ij − a_ji| ≤ 1e-12·max|a|; a missing mirror entry
    /// counts as 0). `name` ("K" or "M") is used in error messages.
    pub fn from_faer(
        name: &'static str,
        a: SparseColMatRef<'_, usize, f64>,
        n: usize,
    ) -> Result<Self, EigenError> {
        let (nrows_field, ncols_field) = dimension_fields(name);
        if a.nrows() != n {
            return Err(EigenError::DimensionMismatch {
                field: nrows_field,
                expected: n,
                found: a.nrows(),
            });
        }
        if a.ncols() != n {
            return Err(EigenError::DimensionMismatch {
                field: ncols_field,
                expected: n,
                found: a.ncols(),
            });
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        col_ptr.push(0);
        let mut row_idx = Vec::with_capacity(a.compute_nnz());
        let mut values = Vec::with_capacity(a.compute_nnz());
        let mut scratch: Vec<(usize, f64)> = Vec::new();
        for j in 0..n {
            scratch.clear();
            let rows = a.symbolic().row_idx_of_col_raw(j);
            let vals = a.val_of_col(j);
            for (&i, &v) in rows.iter().zip(vals) {
                if !v.is_finite() {
                    return Err(EigenError::NonFinite {
                        field: format!("{name}[{i}, {j}]"),
                        value: v,
                    });
                }
                scratch.push((i, v));
            }
            scratch.sort_unstable_by_key(|e| e.0);
            let mut last: Option<usize> = None;
            for &(i, v) in &scratch {
                if last == Some(i) {
                    if let Some(x) = values.last_mut() {
                        *x += v;
                    }
                } else {
                    row_idx.push(i);
                    values.push(v);
                    last = Some(i);
                }
            }
            col_ptr.push(row_idx.len());
        }
        let out = Self {
            n,
            pattern: Arc::new(CscPattern { col_ptr, row_idx }),
            values,
        };
        out.check_symmetric(name)?;
        Ok(out)
    }

    fn check_symmetric(&self, name: &'static str) -> Result<(), EigenError> {
        let scale = self.values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let tol = 1e-12 * scale;
        // One pass: the rows of every column are sorted, so the transposed entries (j, i) of
        // the lower entries (i, j), i > j, are met in column i in increasing j; a cursor per
        // column walks its upper part, and any upper entry it skips has no lower mirror.
        let mut cursor: Vec<usize> = self.pattern.col_ptr[..self.n].to_vec();
        let mismatch = |row: usize, col: usize, value: f64, transpose: f64| {
            Err(EigenError::NotSymmetric {
                matrix: name,
                row,
                col,
                value,
                transpose,
            })
        };
        for j in 0..self.n {
            for p in self.pattern.col_ptr[j]..self.pattern.col_ptr[j + 1] {
                let i = self.pattern.row_idx[p];
                if i <= j {
                    continue;
                }
                let v = self.values[p];
                // advance column i's cursor to row j, checking the skipped upper entries
                let end = self.pattern.col_ptr[i + 1];
                while cursor[i] < end && self.pattern.row_idx[cursor[i]] < j {
                    let (r, u) = (self.pattern.row_idx[cursor[i]], self.values[cursor[i]]);
                    if u.abs() > tol {
                        return mismatch(r, i, u, 0.0);
                    }
                    cursor[i] += 1;
                }
                let t = if cursor[i] < end && self.pattern.row_idx[cursor[i]] == j {
                    let t = self.values[cursor[i]];
                    cursor[i] += 1;
                    t
                } else {
                    0.0
                };
                if (v - t).abs() > tol {
                    return mismatch(i, j, v, t);
                }
            }
        }
        // upper entries left after the last lower mirror of each column
        for (i, &start) in cursor.iter().enumerate() {
            for p in start..self.pattern.col_ptr[i + 1] {
                let r = self.pattern.row_idx[p];
                if r < i && self.values[p].abs() > tol {
                    return mismatch(r, i, self.values[p], 0.0);
                }
            }
        }
        Ok(())
    }

    /// The stored value at (row, col), if that position is in the pattern.
    pub fn get(&self, row: usize, col: usize) -> Option<f64> {
        if col >= self.n {
            return None;
        }
        let range = self.pattern.col_ptr[col]..self.pattern.col_ptr[col + 1];
        let rows = &self.pattern.row_idx[range.clone()];
        rows.binary_search(&row)
            .ok()
            .map(|k| self.values[range.start + k])
    }

    /// Dimension n of the n × n matrix.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Column pointers (length n + 1).
    pub fn col_ptr(&self) -> &[usize] {
        &self.pattern.col_ptr
    }

    /// Row indices, sorted within each column.
    pub fn row_idx(&self) -> &[usize] {
        &self.pattern.row_idx
    }

    /// Stored values.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Number of stored entries (both triangles).
    pub fn nnz(&self) -> usize {
        self.pattern.row_idx.len()
    }

    /// Y = A X for a block of columns (X and Y are n × p, column-major `faer::Mat`s).
    /// Because both triangles are stored, row i of A equals column i, so every y_i is a gather
    /// (a dot product of column i with x) and rows are computed in parallel with rayon; the
    /// result does not depend on the thread count.
    pub fn mul_mat(&self, x: &Mat<f64>, y: &mut Mat<f64>) -> Result<(), EigenError> {
        for (field, found) in [("x.nrows()", x.nrows()), ("y.nrows()", y.nrows())] {
            if found != self.n {
                return Err(EigenError::DimensionMismatch {
                    field,
                    expected: self.n,
                    found,
                });
            }
        }
        if y.ncols() != x.ncols() {
            return Err(EigenError::DimensionMismatch {
                field: "y.ncols()",
                expected: x.ncols(),
                found: y.ncols(),
            });
        }
        self.mul_mat_unchecked(x.as_ref(), y.as_mut());
        Ok(())
    }

    /// Y = A X without the dimension checks (X and Y views of n rows and equal column
    /// counts, rows contiguous within each column).
    ///
    /// One pass over the matrix per eight columns: X is copied row-major, so that the entries
    /// each stored value multiplies are contiguous, and each chunk of rows accumulates its
    /// rows of Y in registers and writes them into Y's columns (no row-major copy of Y). Each
    /// y_ic is summed over column i's stored entries in their stored order, whatever the
    /// column count and the thread count.
    pub(crate) fn mul_mat_unchecked(&self, x: MatRef<'_, f64>, y: MatMut<'_, f64>) {
        let q = x.ncols();
        if q == 0 {
            return;
        }
        let column = |c: usize| {
            x.col(c)
                .try_as_col_major()
                .expect("mul_mat: X's columns are contiguous")
                .as_slice()
        };
        if q == 1 {
            let y0 = y
                .col_mut(0)
                .try_as_col_major_mut()
                .expect("mul_mat: Y's columns are contiguous")
                .as_slice_mut();
            self.mul_slice_unchecked(column(0), y0);
            return;
        }
        let n = self.n;
        let mut xt = vec![0.0; n * q];
        xt.par_chunks_mut(ROW_CHUNK * q)
            .enumerate()
            .for_each(|(chunk, rows)| {
                let base = chunk * ROW_CHUNK;
                for c in 0..q {
                    let col = &column(c)[base..];
                    for (k, row) in rows.chunks_mut(q).enumerate() {
                        row[c] = col[k];
                    }
                }
            });
        let rows_times = |first: usize, mut out: MatMut<'_, f64>| {
            for k in 0..out.nrows() {
                let range = self.pattern.col_ptr[first + k]..self.pattern.col_ptr[first + k + 1];
                let (vals, rows) = (&self.values[range.clone()], &self.pattern.row_idx[range]);
                let mut c0 = 0;
                while c0 < q {
                    c0 += match q - c0 {
                        w if w >= 8 => {
                            store(&mut out, k, c0, gather_row::<8>(vals, rows, &xt, q, c0))
                        }
                        w if w >= 4 => {
                            store(&mut out, k, c0, gather_row::<4>(vals, rows, &xt, q, c0))
                        }
                        _ => store(&mut out, k, c0, gather_row::<1>(vals, rows, &xt, q, c0)),
                    };
                }
            }
        };
        for_row_chunks(y, 0, &rows_times);
    }

    /// y = A x for one vector held in slices (both of length n).
    pub fn mul_slice(&self, x: &[f64], y: &mut [f64]) -> Result<(), EigenError> {
        for (field, found) in [("x.len()", x.len()), ("y.len()", y.len())] {
            if found != self.n {
                return Err(EigenError::DimensionMismatch {
                    field,
                    expected: self.n,
                    found,
                });
            }
        }
        self.mul_slice_unchecked(x, y);
        Ok(())
    }

    fn mul_slice_unchecked(&self, x: &[f64], y: &mut [f64]) {
        const CHUNK: usize = 4096;
        y.par_chunks_mut(CHUNK).enumerate().for_each(|(c, ys)| {
            let base = c * CHUNK;
            for (k, yi) in ys.iter_mut().enumerate() {
                let i = base + k;
                let mut s = 0.0;
                for p in self.pattern.col_ptr[i]..self.pattern.col_ptr[i + 1] {
                    s += self.values[p] * x[self.pattern.row_idx[p]];
                }
                *yi = s;
            }
        });
    }

    /// The maximum absolute row sum ‖A‖_∞ (= ‖A‖₁ for symmetric A), an upper bound on ‖A‖₂.
    pub fn norm_inf(&self) -> f64 {
        (0..self.n)
            .map(|j| {
                self.values[self.pattern.col_ptr[j]..self.pattern.col_ptr[j + 1]]
                    .iter()
                    .map(|v| v.abs())
                    .sum::<f64>()
            })
            .fold(0.0, f64::max)
    }
}

/// The fields a dimension error of matrix `name` ("K" or "M") names.
pub(crate) fn dimension_fields(name: &str) -> (&'static str, &'static str) {
    if name == "K" {
        ("K.nrows()", "K.ncols()")
    } else {
        ("M.nrows()", "M.ncols()")
    }
}

/// Rows per task of the sparse products.
const ROW_CHUNK: usize = 2048;

/// Σ_p a_p X[r_p, c0..c0 + W] over the stored entries (values `vals`, rows `rows`) of one
/// column, with X row-major in `xt` (q entries per row), accumulated in registers.
#[inline(always)]
fn gather_row<const W: usize>(
    vals: &[f64],
    rows: &[usize],
    xt: &[f64],
    q: usize,
    c0: usize,
) -> [f64; W] {
    let mut acc = [0.0f64; W];
    for (&a, &r) in vals.iter().zip(rows) {
        let xr = &xt[r * q + c0..][..W];
        for (s, &xv) in acc.iter_mut().zip(xr) {
            *s += a * xv;
        }
    }
    acc
}

/// Writes `acc` into row `k`, columns c0.., of `out`; returns the columns written.
#[inline(always)]
fn store<const W: usize>(out: &mut MatMut<'_, f64>, k: usize, c0: usize, acc: [f64; W]) -> usize {
    for (w, v) in acc.into_iter().enumerate() {
        out[(k, c0 + w)] = v;
    }
    W
}

/// Calls `f(first_row, rows)` on chunks of at most [`ROW_CHUNK`] rows of `y`, in parallel
/// (rayon halves the rows until a chunk is that small).
fn for_row_chunks<F>(y: MatMut<'_, f64>, first: usize, f: &F)
where
    F: Fn(usize, MatMut<'_, f64>) + Sync,
{
    let rows = y.nrows();
    if rows <= ROW_CHUNK {
        f(first, y);
        return;
    }
    let mid = (rows / 2).div_ceil(ROW_CHUNK) * ROW_CHUNK;
    let (top, bottom) = y.split_at_row_mut(mid);
    rayon::join(
        || for_row_chunks(top, first, f),
        || for_row_chunks(bottom, first + mid, f),
    );
}

/// The symmetric pencil (K, M) of the generalized eigenproblem K x = λ M x, validated once and
/// shared by the factorization, Lanczos and the Sturm check.
///
/// Input convention: both matrices are `faer` compressed-column matrices of the same size with
/// the FULL symmetric pattern (both triangles) stored; they may or may not share a pattern.
#[derive(Debug, Clone)]
pub struct SymmetricPencil {
    k: SymmetricCsc,
    m: Arc<SymmetricCsc>,
    k_norm: f64,
    m_norm: f64,
}

/// A pencil's validated mass-like matrix M with its norm ‖M‖_∞, to be shared by further
/// pencils of the same M without copying or checking it again
/// ([`SymmetricPencil::with_shared_mass`]): a speed sweep's pencils (K_Ω, M), one per speed.
#[derive(Debug, Clone)]
pub struct SharedMass {
    m: Arc<SymmetricCsc>,
    norm: f64,
}

impl SharedMass {
    /// The matrix.
    pub fn matrix(&self) -> &SymmetricCsc {
        &self.m
    }
}

impl SymmetricPencil {
    /// Validates and copies K and M (sizes, finiteness, symmetry) and estimates ‖K‖, ‖M‖ by the
    /// maximum absolute row sum.
    pub fn new(
        k: SparseColMatRef<'_, usize, f64>,
        m: SparseColMatRef<'_, usize, f64>,
    ) -> Result<Self, EigenError> {
        let n = k.nrows();
        if k.ncols() != n {
            return Err(EigenError::DimensionMismatch {
                field: "K.ncols()",
                expected: n,
                found: k.ncols(),
            });
        }
        let k = SymmetricCsc::from_faer("K", k, n)?;
        let mut m = SymmetricCsc::from_faer("M", m, n)?;
        m.share_pattern(&k.pattern);
        Ok(Self::from_parts(k, Arc::new(m)))
    }

    /// The pencil from owned matrices, without copying them when they are canonical (see
    /// [`SymmetricCsc::from_owned`]); M shares K's pattern when it is the same. This is the
    /// form for large FE models: K and M of 850,000 DOFs are about 1 GB each.
    pub fn from_matrices(
        k: SparseColMat<usize, f64>,
        m: SparseColMat<usize, f64>,
    ) -> Result<Self, EigenError> {
        let n = k.nrows();
        if k.ncols() != n {
            return Err(EigenError::DimensionMismatch {
                field: "K.ncols()",
                expected: n,
                found: k.ncols(),
            });
        }
        for (field, found) in [("M.nrows()", m.nrows()), ("M.ncols()", m.ncols())] {
            if found != n {
                return Err(EigenError::DimensionMismatch {
                    field,
                    expected: n,
                    found,
                });
            }
        }
        // K and M are checked on two threads (0.13 and 0.15 s each at 212,706 DOFs); M then
        // takes K's pattern when it is the same, and its own is freed. An error names K
        // before M, as a check in that order would.
        let (k, m) = rayon::join(
            || SymmetricCsc::from_owned("K", k, n, None),
            || SymmetricCsc::from_owned("M", m, n, None),
        );
        let (k, mut m) = (k?, m?);
        m.share_pattern(&k.pattern);
        Ok(Self::from_parts(k, Arc::new(m)))
    }

    /// The pencil (K, M) with an M validated before ([`Self::shared_mass`] of another pencil):
    /// K is taken without a copy and checked as in [`Self::from_matrices`], and stores its
    /// pattern once with M's when they are equal; M is neither copied nor checked again.
    pub fn with_shared_mass(
        k: SparseColMat<usize, f64>,
        mass: &SharedMass,
    ) -> Result<Self, EigenError> {
        let n = mass.m.n();
        for (field, found) in [("K.nrows()", k.nrows()), ("K.ncols()", k.ncols())] {
            if found != n {
                return Err(EigenError::DimensionMismatch {
                    field,
                    expected: n,
                    found,
                });
            }
        }
        let k = SymmetricCsc::from_owned("K", k, n, Some(mass.m.pattern()))?;
        let k_norm = k.norm_inf();
        Ok(Self {
            k,
            m: Arc::clone(&mass.m),
            k_norm,
            m_norm: mass.norm,
        })
    }

    /// This pencil's M, to share with further pencils ([`Self::with_shared_mass`]).
    pub fn shared_mass(&self) -> SharedMass {
        SharedMass {
            m: Arc::clone(&self.m),
            norm: self.m_norm,
        }
    }

    fn from_parts(k: SymmetricCsc, m: Arc<SymmetricCsc>) -> Self {
        let k_norm = k.norm_inf();
        let m_norm = m.norm_inf();
        Self {
            k,
            m,
            k_norm,
            m_norm,
        }
    }

    /// Problem size n.
    pub fn n(&self) -> usize {
        self.k.n()
    }

    /// The stiffness-like matrix K.
    pub fn k(&self) -> &SymmetricCsc {
        &self.k
    }

    /// The mass-like matrix M.
    pub fn m(&self) -> &SymmetricCsc {
        &self.m
    }

    /// ‖K‖_∞ (maximum absolute row sum), the ‖K‖ of the relative residual.
    pub fn k_norm(&self) -> f64 {
        self.k_norm
    }

    /// ‖M‖_∞ (maximum absolute row sum).
    pub fn m_norm(&self) -> f64 {
        self.m_norm
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::{SparseColMat, Triplet};

    fn csc(n: usize, entries: &[(usize, usize, f64)]) -> Result<SymmetricCsc, EigenError> {
        let t: Vec<Triplet<usize, usize, f64>> = entries
            .iter()
            .map(|&(i, j, v)| Triplet::new(i, j, v))
            .collect();
        let a = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &t).expect("triplets");
        SymmetricCsc::from_faer("K", a.as_ref(), n)
    }

    fn faer_matrix(n: usize, entries: &[(usize, usize, f64)]) -> SparseColMat<usize, f64> {
        let t: Vec<Triplet<usize, usize, f64>> = entries
            .iter()
            .map(|&(i, j, v)| Triplet::new(i, j, v))
            .collect();
        SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &t).expect("triplets")
    }

    // A pencil on a shared M (what a speed sweep builds at every speed) equals the one built
    // from both matrices: same K, same M (the very allocation), same norms, K's pattern
    // stored once with M's; K is still checked, and a K of the wrong size is a named error.
    #[test]
    fn a_pencil_on_a_shared_mass_equals_one_built_from_both_matrices() {
        let k = [
            (0, 0, 4.0),
            (1, 0, -1.0),
            (0, 1, -1.0),
            (1, 1, 3.0),
            (2, 2, 2.0),
        ];
        let m = [
            (0, 0, 2.0),
            (1, 0, 0.5),
            (0, 1, 0.5),
            (1, 1, 1.0),
            (2, 2, 1.5),
        ];
        let first = SymmetricPencil::from_matrices(faer_matrix(3, &k), faer_matrix(3, &m)).unwrap();
        let shared = first.shared_mass();
        let k2: Vec<_> = k.iter().map(|&(i, j, v)| (i, j, 2.0 * v)).collect();
        let second = SymmetricPencil::with_shared_mass(faer_matrix(3, &k2), &shared).unwrap();
        let reference =
            SymmetricPencil::from_matrices(faer_matrix(3, &k2), faer_matrix(3, &m)).unwrap();
        assert_eq!(second.k(), reference.k());
        assert_eq!(second.m(), reference.m());
        assert!(std::ptr::eq(shared.matrix(), first.m()));
        assert_eq!(second.k_norm(), reference.k_norm());
        assert_eq!(second.m_norm(), reference.m_norm());
        assert!(std::ptr::eq(second.m(), first.m()));
        assert!(Arc::ptr_eq(second.k().pattern(), second.m().pattern()));
        // K and M are checked on two threads: M still takes K's pattern, and with both
        // matrices bad the error names K
        assert!(Arc::ptr_eq(first.k().pattern(), first.m().pattern()));
        let bad_k: Vec<_> = k
            .iter()
            .map(|&(i, j, v)| (i, j, if i < j { 9.0 } else { v }))
            .collect();
        let bad_m: Vec<_> = m
            .iter()
            .map(|&(i, j, v)| (i, j, if i < j { 9.0 } else { v }))
            .collect();
        assert!(matches!(
            SymmetricPencil::from_matrices(faer_matrix(3, &bad_k), faer_matrix(3, &bad_m)),
            Err(EigenError::NotSymmetric { matrix: "K", .. })
        ));
        let skew = [
            (0, 0, 4.0),
            (1, 0, -1.0),
            (0, 1, 1.0),
            (1, 1, 3.0),
            (2, 2, 2.0),
        ];
        assert!(matches!(
            SymmetricPencil::with_shared_mass(faer_matrix(3, &skew), &shared),
            Err(EigenError::NotSymmetric { matrix: "K", .. })
        ));
        assert!(matches!(
            SymmetricPencil::with_shared_mass(faer_matrix(2, &[(0, 0, 1.0)]), &shared),
            Err(EigenError::DimensionMismatch {
                field: "K.nrows()",
                expected: 3,
                found: 2
            })
        ));
    }

    // The one-pass symmetry check against hand-made cases: every kind of defect is found and
    // reported at its position, and symmetric matrices (including explicit zeros without a
    // mirror) pass.
    #[test]
    fn symmetry_check_finds_every_defect() {
        let sym = [
            (0, 0, 4.0),
            (1, 0, 1.0),
            (0, 1, 1.0),
            (2, 0, -2.0),
            (0, 2, -2.0),
            (2, 2, 3.0),
            (1, 1, 5.0),
            (3, 1, 0.5),
            (1, 3, 0.5),
            (3, 3, 1.0),
        ];
        assert!(csc(4, &sym).is_ok());
        let mut zero_without_mirror = sym.to_vec();
        zero_without_mirror.push((3, 2, 0.0));
        assert!(csc(4, &zero_without_mirror).is_ok());

        let mut lower_only = sym.to_vec();
        lower_only.push((3, 0, 7.0));
        let e = csc(4, &lower_only).unwrap_err();
        assert!(
            matches!(e, EigenError::NotSymmetric { row: 3, col: 0, .. }),
            "{e:?}"
        );

        let mut upper_only = sym.to_vec();
        upper_only.push((0, 3, 7.0));
        let e = csc(4, &upper_only).unwrap_err();
        assert!(
            matches!(e, EigenError::NotSymmetric { row: 0, col: 3, .. }),
            "{e:?}"
        );

        let mut unequal = sym.to_vec();
        unequal[1] = (1, 0, 1.5);
        let e = csc(4, &unequal).unwrap_err();
        assert!(
            matches!(e, EigenError::NotSymmetric { row: 1, col: 0, .. }),
            "{e:?}"
        );
    }

    // The multi-column product (one pass per eight columns, on views too) against one
    // product per column (the reference): equal to the bit, the sums run in the same order.
    #[test]
    fn block_product_matches_column_products() {
        let n = 5000;
        let mut entries = Vec::new();
        for i in 0..n {
            entries.push((i, i, 4.0 + (i % 7) as f64));
            for d in [1usize, 37, 411] {
                if i + d < n {
                    let v = ((i * 31 + d) % 13) as f64 - 6.0;
                    entries.push((i + d, i, v));
                    entries.push((i, i + d, v));
                }
            }
        }
        let a = csc(n, &entries).expect("symmetric");
        // every register width (8, 4, 1) and their mixes, and row chunks split across threads
        for q in [2usize, 3, 4, 5, 8, 9, 13, 20] {
            let x = Mat::from_fn(n, q, |i, j| ((i * 7 + j * 3) % 11) as f64 - 5.0);
            let mut y = Mat::<f64>::zeros(n, q);
            a.mul_mat(&x, &mut y).expect("sizes");
            // a view of some columns of a wider X into some columns of a wider Y
            let mut wide = Mat::<f64>::zeros(n, q + 2);
            a.mul_mat_unchecked(
                x.as_ref().subcols(1, q - 1),
                wide.as_mut().subcols_mut(2, q - 1),
            );
            for j in 0..q {
                let mut yj = vec![0.0; n];
                a.mul_slice(x.col_as_slice(j), &mut yj).expect("sizes");
                for i in 0..n {
                    assert_eq!(y[(i, j)], yj[i], "q = {q}: ({i}, {j})");
                    if j >= 1 {
                        assert_eq!(wide[(i, j + 1)], yj[i], "view, q = {q}: ({i}, {j})");
                    }
                }
            }
        }
    }
}
