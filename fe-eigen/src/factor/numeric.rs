//! The numeric side of [`super::PencilSymbolic`]: the LDLᵀ of K − σM on the analysed
//! pattern ([`PencilSymbolic::factorize`], [`PencilSymbolic::factorize_as`]), its inertia,
//! and the block solves of the resulting [`ShiftedFactor`].

use std::time::Instant;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::ldlt::factor::{LdltParams, LdltRegularization};
use faer::sparse::linalg::cholesky::{LdltRef, SymbolicCholesky, SymbolicCholeskyRaw};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, Mat, MatMut, Par, Side, Spec};

use super::{FactorScalar, Inertia, PencilSymbolic, par_of};
use crate::error::EigenError;
use crate::pencil::SymmetricPencil;

impl PencilSymbolic {
    /// Numeric LDLᵀ of K − σM for the pencil's current values (which must lie on the analysed
    /// patterns; new values on the same patterns are fine, e.g. K(Ω) in a Campbell sweep).
    ///
    /// Errors: σ not finite; a pattern other than the analysed one; a zero, near-zero
    /// (see [`super::FactorOptions::pivot_tolerance`]) or non-finite pivot ([`EigenError::SingularShift`]).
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
        self.check_pattern(
            "K",
            pencil.k(),
            &self.k_source,
            &self.k_col_ptr,
            &self.k_map,
        )?;
        self.check_pattern(
            "M",
            pencil.m(),
            &self.m_source,
            self.m_col_ptr.as_ref().unwrap_or(&self.k_col_ptr),
            self.m_map.as_ref().unwrap_or(&self.k_map),
        )?;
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
        // Lent storage needs no clearing: faer's supernodal kernel zero-fills the values
        // first, and its simplicial kernel assigns each before reading it. An f32
        // factorization frees lent f64 storage rather than keep it beside its own factor.
        let mut l_values = match self.take_spare().map(T::from_spare) {
            Some(Ok(v)) => v,
            _ => fresh_values(self.symbolic.len_val(), par),
        };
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

/// A new zeroed block for a factor's values, its pages first written by every thread of
/// `par`. A zeroed allocation this large is fresh memory whose pages the kernel clears at
/// their first write, and faer's supernodal kernel zero-fills the values on the calling thread
/// alone. On the 2-core reference box the first factorization of the Bo 105 fine mesh
/// (0.9 GB factor) spent 0.3-0.8 s of its 4 s in that thread's page faults, the paper mesh's
/// (6.4 GB) about 5 s (`benches/results/first-touch-and-early-count.md`). Touched here in
/// 4 MiB chunks by all threads first, the kernel's clearing is shared and faer's own
/// zero-fill runs over mapped pages.
fn fresh_values<T: FactorScalar>(len: usize, par: Par) -> Vec<T> {
    use rayon::prelude::*;
    let mut values = vec![T::from_f64(0.0); len];
    if let Par::Rayon(_) = par {
        let chunk = (4 << 20) / std::mem::size_of::<T>().max(1);
        values
            .par_chunks_mut(chunk)
            .for_each(|c| c.fill(T::from_f64(0.0)));
    }
    values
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
    /// The values of L and D in faer's layout (lent on by [`PencilSymbolic::reusing`]).
    pub(super) l_values: Vec<T>,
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
    /// With [`super::FactorOptions::split_block_solves`] (and not `parallel_solve`) the columns are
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
