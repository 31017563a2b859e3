//! The sparse products y = A x and Y = A X with a [`SymmetricCsc`] (both triangles stored, so
//! every row is a gather over its column, parallel over chunks of rows with rayon and
//! independent of the thread count) and its norm ‖A‖_∞.

use faer::{Mat, MatMut, MatRef};
use rayon::prelude::*;

use super::SymmetricCsc;
use crate::error::EigenError;

impl SymmetricCsc {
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
