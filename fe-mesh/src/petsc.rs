//! PETSc binary `Mat` and `Vec` files, as read by PETSc's `MatLoad` / `VecLoad` (and so by
//! petsc4py/slepc4py): the input format of SLEPc runs on the assembled K and M.
//!
//! The format (PETSc manual, `MatLoad` and `PetscViewerBinaryOpen`; PETSc built with 32-bit
//! indices and real double scalars, the Debian default), all numbers **big-endian**:
//!
//! * `Mat` (AIJ, row-major): i32 `MAT_FILE_CLASSID` = 1211216, i32 rows M, i32 columns N,
//!   i32 total stored entries nz, then M i32 row lengths, nz i32 0-based column indices
//!   (row by row, ascending within a row), nz f64 values in the same order.
//! * `Vec`: i32 `VEC_FILE_CLASSID` = 1211214, i32 length n, n f64 values. A file may hold
//!   several objects one after the other (a viewer that viewed several vectors).
//!
//! The matrix comes in as compressed columns ([`CscRef`](crate::mtx::CscRef), e.g. a stiffness or mass matrix
//! from `fe-core`) and is streamed out row by row through a buffered writer: the rows are
//! walked with one cursor per column (bucketed by the row of each column's next entry), so
//! the extra memory is three integers per row/column, never a second copy of the matrix.
//! Writes go to a temporary file in the target directory that is renamed over the target
//! when complete, so a reader never sees a half-written file; a target that is a symbolic
//! link, a directory or a device is refused ([`MeshError::UnsafeTarget`]).
//!
//! - `writer`: the writer (CSC in, PETSc rows out, atomically).
//! - `reader`: the reader, for tests and for verifying a written file.

use std::path::Path;

use crate::error::MeshError;

mod reader;
mod writer;

pub use reader::{read_petsc_mat, read_petsc_vec, read_petsc_vecs};
pub use writer::{write_petsc_mat, write_petsc_vec, write_petsc_vecs};

/// Class id opening a PETSc binary `Mat` (`MAT_FILE_CLASSID` in petscmat.h).
pub const MAT_FILE_CLASSID: i32 = 1_211_216;
/// Class id opening a PETSc binary `Vec` (`VEC_FILE_CLASSID` in petscvec.h).
pub const VEC_FILE_CLASSID: i32 = 1_211_214;

/// How the stored entries of the input relate to the matrix to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PetscSymmetry {
    /// Write the stored entries as they are (any matrix, square or not).
    General,
    /// The matrix is symmetric and the input holds both triangles, only the lower (i ≥ j) or
    /// only the upper (i ≤ j) one — detected from the pattern. The file gets FULL storage
    /// (both triangles: PETSc's AIJ `MatLoad` expects it). When both triangles are given,
    /// every entry must have its mirror with a value equal to within 1e-12 relative (the
    /// MatrixMarket writer's test); the rows are then written exactly as stored.
    Symmetric,
}

/// Figures of a written `Mat` file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PetscMatWritten {
    /// Rows.
    pub nrows: usize,
    /// Columns.
    pub ncols: usize,
    /// Entries written (full storage): 4·(4 + nrows + nnz) + 8·nnz bytes.
    pub nnz: usize,
}

/// A matrix read from a PETSc binary `Mat` file, in compressed sparse row form (0-based).
#[derive(Debug, Clone, PartialEq)]
pub struct PetscCsr {
    /// Rows.
    pub nrows: usize,
    /// Columns.
    pub ncols: usize,
    /// Row pointers, length nrows + 1.
    pub row_ptr: Vec<usize>,
    /// Column index of each entry, ascending within a row as in the file.
    pub col_idx: Vec<usize>,
    /// Value of each entry.
    pub values: Vec<f64>,
}

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> MeshError + '_ {
    move |source| MeshError::Io {
        path: path.display().to_string(),
        source,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mtx::CscRef;

    /// Owned CSC built from (row, col, value) triplets, sorted, no duplicates.
    struct Csc {
        n: usize,
        col_ptr: Vec<usize>,
        row_idx: Vec<usize>,
        values: Vec<f64>,
    }

    impl Csc {
        fn from_triplets(n: usize, mut t: Vec<(usize, usize, f64)>) -> Self {
            t.sort_by_key(|&(i, j, _)| (j, i));
            let mut col_ptr = vec![0; n + 1];
            for &(_, j, _) in &t {
                col_ptr[j + 1] += 1;
            }
            for j in 0..n {
                col_ptr[j + 1] += col_ptr[j];
            }
            Csc {
                n,
                col_ptr,
                row_idx: t.iter().map(|e| e.0).collect(),
                values: t.iter().map(|e| e.2).collect(),
            }
        }
        fn view(&self) -> CscRef<'_> {
            CscRef {
                nrows: self.n,
                ncols: self.n,
                col_ptr: &self.col_ptr,
                row_idx: &self.row_idx,
                values: &self.values,
            }
        }
    }

    /// Dense form of a CSR read back.
    fn dense_of(m: &PetscCsr) -> Vec<Vec<f64>> {
        let mut d = vec![vec![0.0; m.ncols]; m.nrows];
        for (i, row) in d.iter_mut().enumerate() {
            for k in m.row_ptr[i]..m.row_ptr[i + 1] {
                row[m.col_idx[k]] = m.values[k];
            }
        }
        d
    }

    /// A 6×6 symmetric matrix with irregular pattern and distinct values:
    /// a[i][j] = 10 + i + j (+ 0.25 on the diagonal) where (i + j) % 3 == 0 or i == j.
    fn sym_entry(i: usize, j: usize) -> Option<f64> {
        if i == j {
            Some(10.25 + 2.0 * i as f64)
        } else if (i + j).is_multiple_of(3) {
            Some(10.0 + (i + j) as f64 + 1e-3 * (i * j) as f64)
        } else {
            None
        }
    }

    fn sym_triplets(n: usize, keep: impl Fn(usize, usize) -> bool) -> Vec<(usize, usize, f64)> {
        let mut t = Vec::new();
        for i in 0..n {
            for j in 0..n {
                if keep(i, j)
                    && let Some(v) = sym_entry(i, j)
                {
                    t.push((i, j, v));
                }
            }
        }
        t
    }

    /// Header bytes against the format as specified (PETSc manual, MatLoad): the 2×3 matrix
    /// [[1, 0, 2], [0, 0, 3]] must be exactly, big-endian,
    /// 00 12 7B 50 | 00 00 00 02 | 00 00 00 03 | 00 00 00 03 (1211216 = 0x00127B50, M, N, nz),
    /// row lengths 2, 1; columns 0, 2, 2; values 1.0 = 3F F0 00…, 2.0 = 40 00 00…,
    /// 3.0 = 40 08 00…; and a Vec [0.5, −1] is 00 12 7B 4E | 00 00 00 02 | 3F E0… | BF F0….
    #[test]
    fn bytes_match_the_format_by_hand() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.petsc");
        let a = CscRef {
            nrows: 2,
            ncols: 3,
            col_ptr: &[0, 1, 1, 3],
            row_idx: &[0, 0, 1],
            values: &[1.0, 2.0, 3.0],
        };
        let w = write_petsc_mat(&p, a, PetscSymmetry::General).unwrap();
        assert_eq!(w.nnz, 3);
        let bytes = std::fs::read(&p).unwrap();
        let mut expect: Vec<u8> = vec![
            0x00, 0x12, 0x7B, 0x50, 0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, 3, // header
            0, 0, 0, 2, 0, 0, 0, 1, // row lengths
            0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 2, // columns
        ];
        expect.extend_from_slice(&[0x3F, 0xF0, 0, 0, 0, 0, 0, 0]);
        expect.extend_from_slice(&[0x40, 0x00, 0, 0, 0, 0, 0, 0]);
        expect.extend_from_slice(&[0x40, 0x08, 0, 0, 0, 0, 0, 0]);
        assert_eq!(bytes, expect);
        assert_eq!(bytes.len(), 4 * (4 + 2 + 3) + 8 * 3);

        let pv = dir.path().join("v.petsc");
        write_petsc_vec(&pv, &[0.5, -1.0]).unwrap();
        let bytes = std::fs::read(&pv).unwrap();
        assert_eq!(
            bytes,
            vec![
                0x00, 0x12, 0x7B, 0x4E, 0, 0, 0, 2, 0x3F, 0xE0, 0, 0, 0, 0, 0, 0, 0xBF, 0xF0, 0, 0,
                0, 0, 0, 0
            ]
        );
        assert_eq!(0x0012_7B50, MAT_FILE_CLASSID);
        assert_eq!(0x0012_7B4E, VEC_FILE_CLASSID);
    }

    /// Full symmetric storage written and read back: the CSR equals the input's rows
    /// exactly (bit for bit; for a symmetric matrix also the CSC arrays themselves).
    #[test]
    fn round_trip_full_symmetric() {
        let n = 6;
        let a = Csc::from_triplets(n, sym_triplets(n, |_, _| true));
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("k.petsc");
        for sym in [PetscSymmetry::General, PetscSymmetry::Symmetric] {
            let w = write_petsc_mat(&p, a.view(), sym).unwrap();
            assert_eq!(w.nnz, a.values.len());
            let back = read_petsc_mat(&p).unwrap();
            assert_eq!(back.row_ptr, a.col_ptr);
            assert_eq!(back.col_idx, a.row_idx);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&back.values), bits(&a.values));
        }
    }

    /// A general (unsymmetric) square matrix: the row walk must transpose the
    /// CSC storage. Reference: the dense matrix built from the triplets directly.
    #[test]
    fn round_trip_general_unsymmetric() {
        let n = 7;
        let mut t = Vec::new();
        for i in 0..n {
            for j in 0..n {
                if (3 * i + 5 * j) % 4 == 1 || i == j {
                    t.push((i, j, (i * 10 + j) as f64 + 0.5));
                }
            }
        }
        let a = Csc::from_triplets(n, t.clone());
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("g.petsc");
        write_petsc_mat(&p, a.view(), PetscSymmetry::General).unwrap();
        let back = dense_of(&read_petsc_mat(&p).unwrap());
        let mut expect = vec![vec![0.0; n]; n];
        for (i, j, v) in t {
            expect[i][j] = v;
        }
        assert_eq!(back, expect);
    }

    /// One triangle in, both out: the lower and the upper triangle of the symmetric test
    /// matrix each give a file identical (byte for byte) to the one from full storage.
    #[test]
    fn triangle_is_expanded_to_full_storage() {
        let n = 6;
        let full = Csc::from_triplets(n, sym_triplets(n, |_, _| true));
        let lower = Csc::from_triplets(n, sym_triplets(n, |i, j| i >= j));
        let upper = Csc::from_triplets(n, sym_triplets(n, |i, j| i <= j));
        assert!(lower.values.len() < full.values.len());
        let dir = tempfile::tempdir().unwrap();
        let pf = dir.path().join("f.petsc");
        write_petsc_mat(&pf, full.view(), PetscSymmetry::Symmetric).unwrap();
        let reference = std::fs::read(&pf).unwrap();
        for (name, tri) in [("lower", &lower), ("upper", &upper)] {
            let p = dir.path().join(format!("{name}.petsc"));
            let w = write_petsc_mat(&p, tri.view(), PetscSymmetry::Symmetric).unwrap();
            assert_eq!(w.nnz, full.values.len(), "{name}");
            assert_eq!(std::fs::read(&p).unwrap(), reference, "{name}");
        }
        // and the dense read-back is symmetric with the defining entries
        let d = dense_of(&read_petsc_mat(&pf).unwrap());
        for (i, row) in d.iter().enumerate() {
            for (j, &x) in row.iter().enumerate() {
                assert_eq!(x, sym_entry(i, j).unwrap_or(0.0));
            }
        }
    }

    /// Vectors: several in one file round-trip exactly, an empty file holds none.
    #[test]
    fn vec_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("x.petsc");
        let a = [1.0, -2.5e-300, f64::MAX, 0.0];
        let b: Vec<f64> = (0..1000).map(|i| (i as f64).sin()).collect();
        write_petsc_vecs(&p, &[&a, &b, &[]]).unwrap();
        let back = read_petsc_vecs(&p).unwrap();
        assert_eq!(back, vec![a.to_vec(), b.clone(), vec![]]);
        write_petsc_vec(&p, &b).unwrap();
        assert_eq!(read_petsc_vec(&p).unwrap(), b);
        std::fs::write(&p, b"").unwrap();
        assert!(read_petsc_vecs(&p).unwrap().is_empty());
    }

    /// Bad inputs and targets give typed errors, and never leave a partial file behind.
    #[test]
    fn refusals_and_bad_files() {
        let dir = tempfile::tempdir().unwrap();
        // unsymmetric values in symmetric mode
        let t = vec![(0, 0, 1.0), (1, 0, 2.0), (0, 1, 2.5), (1, 1, 1.0)];
        let a = Csc::from_triplets(2, t);
        let p = dir.path().join("u.petsc");
        let e = write_petsc_mat(&p, a.view(), PetscSymmetry::Symmetric).unwrap_err();
        assert!(e.to_string().contains("symmetric"), "{e}");
        assert!(!p.exists());
        // a missing mirror
        let a = Csc::from_triplets(3, vec![(0, 0, 1.0), (1, 0, 2.0), (0, 1, 2.0), (2, 1, 4.0)]);
        let e = write_petsc_mat(&p, a.view(), PetscSymmetry::Symmetric).unwrap_err();
        assert!(e.to_string().contains("mirrored"), "{e}");
        // unsorted rows
        let bad = CscRef {
            nrows: 2,
            ncols: 1,
            col_ptr: &[0, 2],
            row_idx: &[1, 0],
            values: &[1.0, 1.0],
        };
        let e = write_petsc_mat(&p, bad, PetscSymmetry::General).unwrap_err();
        assert!(e.to_string().contains("row_idx"), "{e}");
        // no temporary files left in the directory
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);

        // refuse a directory and a symbolic link (its target stays untouched)
        let d = dir.path().join("adir");
        std::fs::create_dir(&d).unwrap();
        let e = write_petsc_vec(&d, &[1.0]).unwrap_err();
        assert!(
            matches!(
                e,
                MeshError::UnsafeTarget {
                    kind: "directory",
                    ..
                }
            ),
            "{e}"
        );
        #[cfg(unix)]
        {
            let target = dir.path().join("target.txt");
            std::fs::write(&target, b"keep").unwrap();
            let link = dir.path().join("link.petsc");
            std::os::unix::fs::symlink(&target, &link).unwrap();
            let e = write_petsc_vec(&link, &[1.0]).unwrap_err();
            assert!(
                matches!(
                    e,
                    MeshError::UnsafeTarget {
                        kind: "symbolic link",
                        ..
                    }
                ),
                "{e}"
            );
            assert_eq!(std::fs::read(&target).unwrap(), b"keep");
            let e = write_petsc_vec("/dev/null", &[1.0]).unwrap_err();
            assert!(matches!(e, MeshError::UnsafeTarget { .. }), "{e}");
        }

        // truncated and foreign files
        let p = dir.path().join("t.petsc");
        write_petsc_vec(&p, &[1.0, 2.0]).unwrap();
        let mut bytes = std::fs::read(&p).unwrap();
        bytes.truncate(bytes.len() - 3);
        std::fs::write(&p, &bytes).unwrap();
        let e = read_petsc_vecs(&p).unwrap_err();
        assert!(matches!(e, MeshError::Format { .. }), "{e}");
        let e = read_petsc_mat(&p).unwrap_err();
        assert!(e.to_string().contains("MAT_FILE_CLASSID"), "{e}");
    }
}
