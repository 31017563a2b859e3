//! A symmetric sparse matrix in canonical compressed-column form: the pattern K and M of one
//! assembly share ([`CscPattern`]), the checks that make a `faer` matrix one (square, finite,
//! symmetric to round-off, both triangles stored) and its entries.

use std::sync::Arc;

use faer::sparse::{SparseColMat, SparseColMatRef};

use crate::error::EigenError;

/// A canonical compressed-column sparsity pattern (rows sorted and unique within each
/// column), shared between matrices that have it: K and M of one FE assembly. A symbolic
/// analysis made from a pencil knows its patterns weakly, to recognise them at once.
#[derive(Debug, PartialEq, Eq)]
pub struct CscPattern {
    pub(super) col_ptr: Vec<usize>,
    pub(super) row_idx: Vec<usize>,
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
    pub(super) n: usize,
    pub(super) pattern: Arc<CscPattern>,
    pub(super) values: Vec<f64>,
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
    pub(super) fn share_pattern(&mut self, shared: &Arc<CscPattern>) {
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
}

/// The fields a dimension error of matrix `name` ("K" or "M") names.
pub(crate) fn dimension_fields(name: &str) -> (&'static str, &'static str) {
    if name == "K" {
        ("K.nrows()", "K.ncols()")
    } else {
        ("M.nrows()", "M.ncols()")
    }
}
