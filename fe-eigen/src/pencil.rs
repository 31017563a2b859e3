//! The symmetric pencil (K, M): validated, canonical (sorted, duplicate-free) compressed-column
//! copies of both matrices, sparse products with them, and the norm estimate ‖K‖ used in the
//! relative residual ‖Kx − λMx‖ / (‖K‖‖x‖).
//!
//! - `csc`: the matrix ([`SymmetricCsc`]) and its shared pattern ([`CscPattern`]).
//! - `product`: its sparse products and norm.

use std::sync::Arc;

use faer::sparse::{SparseColMat, SparseColMatRef};

use crate::error::EigenError;

mod csc;
mod product;

pub(crate) use csc::dimension_fields;
pub use csc::{CscPattern, SymmetricCsc};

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
    use faer::Mat;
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
