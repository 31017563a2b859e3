//! The M-orthonormal basis the eigensolvers grow: columns V with Z = MV kept beside them, new
//! blocks M-orthogonalized against the basis by classical Gram-Schmidt applied twice
//! ("twice is enough", Giraud et al. 2005) and within themselves by Cholesky QR applied twice
//! (CholQR2, Yamamoto et al. 2015), falling back to column-by-column Gram-Schmidt when a
//! block is nearly rank deficient. Shared by the shift-invert Lanczos ([`crate::lanczos`])
//! and the preconditioned Davidson ([`crate::davidson`]).

use faer::linalg::matmul::matmul;
use faer::reborrow::*;
use faer::{Accum, Mat, Par};

use crate::error::EigenError;
use crate::pencil::SymmetricCsc;

// splitmix64: a small deterministic generator for start vectors (no dependency needed).
pub(crate) struct SplitMix(pub(crate) u64);
impl SplitMix {
    pub(crate) fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

// The upper-triangular R with RᵀR = G for a small symmetric G, or None when a pivot is not
// safely positive (relative to the diagonal of G: condition above about 1e10, beyond which
// CholQR2 loses orthogonality).
pub(crate) fn upper_cholesky(g: &Mat<f64>) -> Option<Mat<f64>> {
    let q = g.nrows();
    let mut r = Mat::<f64>::zeros(q, q);
    for j in 0..q {
        let mut d = g[(j, j)];
        for k in 0..j {
            d -= r[(k, j)] * r[(k, j)];
        }
        if !(d.is_finite() && d > 1e-10 * g[(j, j)]) {
            return None;
        }
        let rjj = d.sqrt();
        r[(j, j)] = rjj;
        for i in j + 1..q {
            let mut s = g[(j, i)];
            for k in 0..j {
                s -= r[(k, j)] * r[(k, i)];
            }
            r[(j, i)] = s / rjj;
        }
    }
    Some(r)
}

// Inverse of a small upper-triangular matrix with a non-zero diagonal (back substitution).
pub(crate) fn upper_triangular_inverse(r: &Mat<f64>) -> Mat<f64> {
    let q = r.nrows();
    let mut inv = Mat::<f64>::zeros(q, q);
    for j in 0..q {
        inv[(j, j)] = 1.0 / r[(j, j)];
        for i in (0..j).rev() {
            let mut s = 0.0;
            for k in i + 1..=j {
                s += r[(i, k)] * inv[(k, j)];
            }
            inv[(i, j)] = -s / r[(i, i)];
        }
    }
    inv
}

/// The relative residual ‖Kx − λMx‖₂ / (‖K‖ ‖x‖₂) from x, Kx and Mx (`k_norm` = ‖K‖).
pub(crate) fn relative_residual(
    x: &[f64],
    kx: &[f64],
    mx: &[f64],
    lambda: f64,
    k_norm: f64,
) -> f64 {
    let r2: f64 = kx
        .iter()
        .zip(mx)
        .map(|(k, m)| (k - lambda * m).powi(2))
        .sum();
    r2.sqrt() / (k_norm * dot(x, x).sqrt())
}

pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The basis V (n × ncv, M-orthonormal columns) and Z = MV.
pub(crate) struct MBasis<'p> {
    pub(crate) m: &'p SymmetricCsc,
    pub(crate) m_norm: f64,
    pub(crate) n: usize,
    pub(crate) ncv: usize,
    pub(crate) v: Mat<f64>,
    pub(crate) z: Mat<f64>,
    pub(crate) rng: SplitMix,
    pub(crate) par: Par,
    /// Products with M made so far.
    pub(crate) matvecs: usize,
}

impl<'p> MBasis<'p> {
    /// An empty basis of `ncv` columns for vectors of M's size.
    pub(crate) fn new(m: &'p SymmetricCsc, m_norm: f64, ncv: usize, seed: u64, par: Par) -> Self {
        let n = m.n();
        Self {
            m,
            m_norm,
            n,
            ncv,
            v: Mat::zeros(n, ncv),
            z: Mat::zeros(n, ncv),
            rng: SplitMix(seed),
            par,
            matvecs: 0,
        }
    }

    // x -= V[:, 0..upto] (Z[:, 0..upto]ᵀ x), returning the coefficients (upto × q).
    pub(crate) fn project_out(&self, upto: usize, x: &mut Mat<f64>) -> Mat<f64> {
        let q = x.ncols();
        let mut c = Mat::<f64>::zeros(upto, q);
        if upto == 0 {
            return c;
        }
        let zs = self.z.as_ref().subcols(0, upto);
        let vs = self.v.as_ref().subcols(0, upto);
        matmul(
            c.as_mut(),
            Accum::Replace,
            zs.transpose(),
            x.as_ref(),
            1.0,
            self.par,
        );
        matmul(x.as_mut(), Accum::Add, vs, c.as_ref(), -1.0, self.par);
        c
    }

    // Block M-orthonormalization of the columns of w (already M-orthogonal to the basis) by
    // Cholesky QR applied twice (CholQR2, Yamamoto et al. 2015), with mw = M w: the Gram matrix
    // G = wᵀ(Mw) = RᵀR gives Q = w R⁻¹ and M Q = (M w) R⁻¹ with no further product with M.
    // Stores Q in V[:, dest..dest+q) and M Q in Z, and returns R (q × q, upper triangular).
    // Returns None, with w and mw untouched, when the block is numerically rank deficient or
    // heavily cancelled (a column lost more than 1 - 1e-3 of its M-norm in the projections, or
    // G is not safely positive definite); the caller then uses the column-by-column `qr_into`,
    // which overwrites the columns from `dest` on. No n × q temporaries: the first pass writes into the basis columns [dest, dest + q)
    // (free until this block is stored), the second into w and mw, whose contents are only
    // overwritten once both passes have succeeded.
    pub(crate) fn cholesky_qr_into(
        &mut self,
        w: &mut Mat<f64>,
        mw: &mut Mat<f64>,
        dest: usize,
        before: &[f64],
    ) -> Result<Option<Mat<f64>>, EigenError> {
        let q = w.ncols();
        // the upper Cholesky factor of xᵀ(Mx), None when a pass must give up
        let gram_factor = |x: faer::MatRef<'_, f64>, mx: faer::MatRef<'_, f64>, pass: usize| {
            let mut g = Mat::<f64>::zeros(q, q);
            matmul(g.as_mut(), Accum::Replace, x.transpose(), mx, 1.0, self.par);
            for c in 0..q {
                let d = g[(c, c)];
                // First pass: the surviving M-norm against the norm before projection.
                let floor = if pass == 0 { 1e-3 * before[c] } else { 0.5 };
                if !(d.is_finite() && d > floor * floor) {
                    return None;
                }
            }
            upper_cholesky(&g)
        };
        let Some(r0) = gram_factor(w.as_ref(), mw.as_ref(), 0) else {
            return Ok(None);
        };
        let r0_inv = upper_triangular_inverse(&r0);
        matmul(
            self.v.as_mut().subcols_mut(dest, q),
            Accum::Replace,
            w.as_ref(),
            r0_inv.as_ref(),
            1.0,
            self.par,
        );
        matmul(
            self.z.as_mut().subcols_mut(dest, q),
            Accum::Replace,
            mw.as_ref(),
            r0_inv.as_ref(),
            1.0,
            self.par,
        );
        let (x, mx) = (
            self.v.as_ref().subcols(dest, q),
            self.z.as_ref().subcols(dest, q),
        );
        let Some(r1) = gram_factor(x, mx, 1) else {
            return Ok(None);
        };
        let r1_inv = upper_triangular_inverse(&r1);
        matmul(
            w.as_mut(),
            Accum::Replace,
            x,
            r1_inv.as_ref(),
            1.0,
            self.par,
        );
        matmul(
            mw.as_mut(),
            Accum::Replace,
            mx,
            r1_inv.as_ref(),
            1.0,
            self.par,
        );
        let mut r_total = Mat::<f64>::zeros(q, q);
        matmul(
            r_total.as_mut(),
            Accum::Replace,
            r1.as_ref(),
            r0.as_ref(),
            1.0,
            Par::Seq,
        );
        self.put_columns(dest, w, mw);
        Ok(Some(r_total))
    }

    // M x and the M-norms of the columns of x; a clearly negative xᵀMx proves M indefinite.
    pub(crate) fn m_norms(&mut self, x: &Mat<f64>) -> Result<(Mat<f64>, Vec<f64>), EigenError> {
        let mut mx = Mat::<f64>::zeros(self.n, x.ncols());
        self.m.mul_mat_unchecked(x.as_ref(), mx.as_mut());
        self.matvecs += x.ncols();
        let mut norms = Vec::with_capacity(x.ncols());
        for c in 0..x.ncols() {
            let xs = x.col_as_slice(c);
            let q = dot(xs, mx.col_as_slice(c));
            let scale = dot(xs, xs) * self.m_norm;
            if q < -1e-10 * scale {
                return Err(EigenError::NotPositiveDefinite {
                    matrix: "M",
                    detail: format!(
                        "a basis vector x has xᵀMx = {q:e} < 0 (‖x‖² ‖M‖ = {scale:e}); \
                         the eigensolvers need M positive definite"
                    ),
                });
            }
            norms.push(q.max(0.0).sqrt());
        }
        Ok((mx, norms))
    }

    // Stores an M-normalized vector x (with mx = M x, norm = ‖x‖_M) in column `col`.
    pub(crate) fn store(&mut self, col: usize, x: &Mat<f64>, mx: &Mat<f64>, norm: f64) {
        let inv = 1.0 / norm;
        for (dst, src) in self
            .v
            .col_as_slice_mut(col)
            .iter_mut()
            .zip(x.col_as_slice(0))
        {
            *dst = src * inv;
        }
        for (dst, src) in self
            .z
            .col_as_slice_mut(col)
            .iter_mut()
            .zip(mx.col_as_slice(0))
        {
            *dst = src * inv;
        }
    }

    // A random vector M-orthonormal to columns 0..upto, stored in column `col`.
    pub(crate) fn random_into(&mut self, col: usize, upto: usize) -> Result<(), EigenError> {
        for _ in 0..5 {
            let mut x = Mat::<f64>::zeros(self.n, 1);
            for e in x.col_as_slice_mut(0) {
                *e = self.rng.next_f64();
            }
            let (_, before) = self.m_norms(&x)?;
            self.project_out(upto, &mut x);
            self.project_out(upto, &mut x);
            let (mx, after) = self.m_norms(&x)?;
            if after[0] > 1e-8 * before[0] && after[0].is_finite() {
                self.store(col, &x, &mx, after[0]);
                return Ok(());
            }
        }
        Err(EigenError::InvalidOption {
            field: "LanczosOptions::krylov_dim",
            value: format!("{}", self.ncv),
            expected: format!(
                "a Krylov dimension the problem (n = {}) can fill with independent vectors",
                self.n
            ),
        })
    }

    // M-orthonormalizes the columns of w into V[:, dest..dest+q) against everything before
    // them (CGS2 per column); `before` are the M-norms of w before any projection. Returns
    // the within-block upper-triangular R (q × q), with zero columns for deflated vectors.
    pub(crate) fn qr_into(
        &mut self,
        w: Mat<f64>,
        dest: usize,
        before: &[f64],
    ) -> Result<Mat<f64>, EigenError> {
        let q = w.ncols();
        let mut r = Mat::<f64>::zeros(q, q);
        for c in 0..q {
            let mut x = Mat::from_fn(self.n, 1, |i, _| w[(i, c)]);
            let upto = dest + c;
            for _ in 0..2 {
                let coef = self.project_out(upto, &mut x);
                for rr in 0..c {
                    r[(rr, c)] += coef[(dest + rr, 0)];
                }
            }
            let (mut mx, mut after) = self.m_norms(&x)?;
            if after[0] < 1e-3 * before[c] && after[0] > 1e-10 * before[c] {
                // heavy cancellation: one more pass keeps the basis orthogonal to ε
                let coef = self.project_out(upto, &mut x);
                for rr in 0..c {
                    r[(rr, c)] += coef[(dest + rr, 0)];
                }
                let again = self.m_norms(&x)?;
                mx = again.0;
                after = again.1;
            }
            if after[0].is_nan() || after[0] <= 1e-10 * before[c] || !after[0].is_finite() {
                for rr in 0..q {
                    r[(rr, c)] = 0.0;
                }
                self.random_into(dest + c, upto)?;
            } else {
                r[(c, c)] = after[0];
                self.store(dest + c, &x, &mx, after[0]);
            }
        }
        Ok(r)
    }

    /// M-orthonormalizes the block w (already M-orthogonal to the basis, mw = M w, `before`
    /// the M-norms before projection) into columns [dest, dest + q): CholQR2, or
    /// column-by-column Gram-Schmidt when the block is nearly rank deficient. Returns R.
    pub(crate) fn orthonormalize_into(
        &mut self,
        mut w: Mat<f64>,
        mut mw: Mat<f64>,
        dest: usize,
        before: &[f64],
    ) -> Result<Mat<f64>, EigenError> {
        match self.cholesky_qr_into(&mut w, &mut mw, dest, before)? {
            Some(r) => Ok(r),
            None => self.qr_into(w, dest, before),
        }
    }

    /// Two Gram-Schmidt passes of the block w against columns [0, upto), then one product
    /// with M for the whole block (updating M w through Z = MV instead would lose accuracy to
    /// cancellation). Returns the coefficients c (upto × q, both passes), M w, and the
    /// M-norms before projection, by Pythagoras since V is M-orthonormal:
    /// ‖w‖²_M = ‖w − Vc‖²_M + ‖c‖².
    #[allow(clippy::type_complexity)]
    pub(crate) fn project_block(
        &mut self,
        upto: usize,
        w: &mut Mat<f64>,
    ) -> Result<(Mat<f64>, Mat<f64>, Vec<f64>), EigenError> {
        let q = w.ncols();
        let mut c = self.project_out(upto, w);
        let c2 = self.project_out(upto, w);
        for i in 0..upto {
            for j in 0..q {
                c[(i, j)] += c2[(i, j)];
            }
        }
        let (mw, after) = self.m_norms(w)?;
        let before = (0..q)
            .map(|j| {
                let cc: f64 = (0..upto).map(|i| c[(i, j)] * c[(i, j)]).sum();
                (after[j] * after[j] + cc).sqrt()
            })
            .collect();
        Ok((c, mw, before))
    }

    /// Columns [dest, dest + q) of V and Z ← x and mx (n × q each).
    pub(crate) fn put_columns(&mut self, dest: usize, x: &Mat<f64>, mx: &Mat<f64>) {
        for c in 0..x.ncols() {
            self.v
                .col_as_slice_mut(dest + c)
                .copy_from_slice(x.col_as_slice(c));
            self.z
                .col_as_slice_mut(dest + c)
                .copy_from_slice(mx.col_as_slice(c));
        }
    }

    /// Grows the basis to `ncv` columns (no-op when it has as many).
    pub(crate) fn grow(&mut self, ncv: usize) {
        if ncv <= self.ncv {
            return;
        }
        let (n, old) = (self.n, self.ncv);
        self.v = Mat::from_fn(n, ncv, |i, j| if j < old { self.v[(i, j)] } else { 0.0 });
        self.z = Mat::from_fn(n, ncv, |i, j| if j < old { self.z[(i, j)] } else { 0.0 });
        self.ncv = ncv;
    }

    /// V[:, 0..k) ← V[:, 0..a) S and Z likewise (S is a × k, k ≤ a, orthonormal columns): the
    /// Ritz vectors of a restart, in place ([`rotate_in_place`]); V and Z on two threads when
    /// the basis products are parallel.
    pub(crate) fn rotate(&mut self, a: usize, s: &Mat<f64>) {
        let (v, z) = (&mut self.v, &mut self.z);
        if self.par == Par::Seq {
            rotate_in_place(v, a, s);
            rotate_in_place(z, a, s);
        } else {
            rayon::join(|| rotate_in_place(v, a, s), || rotate_in_place(z, a, s));
        }
    }
}

/// X[:, 0..k) ← X[:, 0..a) S for S of a × k, k ≤ a, in place: a block of 2048 rows at a time
/// (each row of X S needs only the same row of X), so that no n × k copy is made.
pub(crate) fn rotate_in_place(x: &mut Mat<f64>, a: usize, s: &Mat<f64>) {
    const ROWS: usize = 2048;
    let (n, k) = (x.nrows(), s.ncols());
    let mut block = Mat::<f64>::zeros(ROWS.min(n), k);
    let mut first = 0;
    while first < n {
        let rows = ROWS.min(n - first);
        let mut out = block.as_mut().subrows_mut(0, rows);
        matmul(
            out.rb_mut(),
            Accum::Replace,
            x.as_ref().submatrix(first, 0, rows, a),
            s.as_ref(),
            1.0,
            Par::Seq,
        );
        x.as_mut()
            .submatrix_mut(first, 0, rows, k)
            .copy_from(out.rb());
        first += rows;
    }
}
