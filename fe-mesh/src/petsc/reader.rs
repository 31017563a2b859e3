//! The PETSc binary reader: a `Mat` file back to compressed sparse rows ([`PetscCsr`]) and
//! the vectors of a `Vec` file, every short or malformed file reported with its byte offset
//! (the check of a written file; the format: [`crate::petsc`]).

use std::fs::File;
use std::io::{BufReader, Read};
use std::path::Path;

use super::{MAT_FILE_CLASSID, PetscCsr, VEC_FILE_CLASSID, io_err};
use crate::error::{MeshError, Result};

/// Big-endian reader that reports the byte offset of a short or malformed file.
struct BeReader<'p> {
    r: BufReader<File>,
    offset: u64,
    len: u64,
    path: &'p Path,
    format: &'static str,
}

impl<'p> BeReader<'p> {
    fn open(path: &'p Path, format: &'static str) -> Result<Self> {
        let f = File::open(path).map_err(io_err(path))?;
        let len = f.metadata().map_err(io_err(path))?.len();
        Ok(BeReader {
            r: BufReader::with_capacity(1 << 20, f),
            offset: 0,
            len,
            path,
            format,
        })
    }

    fn bad(&self, detail: String) -> MeshError {
        MeshError::Format {
            path: self.path.display().to_string(),
            format: self.format,
            detail,
        }
    }

    fn bytes<const N: usize>(&mut self, what: &str) -> Result<[u8; N]> {
        let mut b = [0u8; N];
        self.r.read_exact(&mut b).map_err(|e| {
            if e.kind() == std::io::ErrorKind::UnexpectedEof {
                self.bad(format!(
                    "the file ends ({} bytes) inside {what} at byte {}",
                    self.len, self.offset
                ))
            } else {
                io_err(self.path)(e)
            }
        })?;
        self.offset += N as u64;
        Ok(b)
    }

    fn i32(&mut self, what: &str) -> Result<i32> {
        Ok(i32::from_be_bytes(self.bytes::<4>(what)?))
    }

    /// A non-negative count.
    fn count(&mut self, what: &str) -> Result<usize> {
        let at = self.offset;
        let v = self.i32(what)?;
        usize::try_from(v).map_err(|_| self.bad(format!("{what} = {v} at byte {at}, expected ≥ 0")))
    }

    fn f64(&mut self, what: &str) -> Result<f64> {
        Ok(f64::from_be_bytes(self.bytes::<8>(what)?))
    }

    /// Fails early when `n` items of `size` bytes cannot fit in the rest of the file.
    fn expect_room(&self, n: usize, size: u64, what: &str) -> Result<()> {
        let need = n as u64 * size;
        if self.len - self.offset < need {
            return Err(self.bad(format!(
                "{what} need {need} bytes from byte {} but the file has {}",
                self.offset, self.len
            )));
        }
        Ok(())
    }

    fn at_end(&self) -> bool {
        self.offset >= self.len
    }
}

/// Reads a PETSc binary `Mat` file (AIJ, 32-bit indices, real double values; one matrix at
/// the start of the file) into compressed sparse row form.
pub fn read_petsc_mat(path: impl AsRef<Path>) -> Result<PetscCsr> {
    let path = path.as_ref();
    let mut r = BeReader::open(path, "PETSc binary Mat")?;
    let id = r.i32("the class id")?;
    if id != MAT_FILE_CLASSID {
        return Err(r.bad(format!(
            "class id {id} at byte 0, expected MAT_FILE_CLASSID = {MAT_FILE_CLASSID}"
        )));
    }
    let nrows = r.count("the row count")?;
    let ncols = r.count("the column count")?;
    let at = r.offset;
    let nz = r.i32("the entry count")?;
    let nnz = usize::try_from(nz).map_err(|_| {
        r.bad(format!(
            "entry count {nz} at byte {at}: expected ≥ 0 (−1 marks a dense matrix, not supported)"
        ))
    })?;
    r.expect_room(nrows, 4, "the row lengths")?;
    let mut row_ptr = Vec::with_capacity(nrows + 1);
    row_ptr.push(0usize);
    for _ in 0..nrows {
        let len = r.count("a row length")?;
        row_ptr.push(row_ptr.last().copied().unwrap_or(0) + len);
    }
    if row_ptr[nrows] != nnz {
        return Err(r.bad(format!(
            "the row lengths sum to {}, expected the entry count {nnz}",
            row_ptr[nrows]
        )));
    }
    r.expect_room(nnz, 12, "the column indices and values")?;
    let mut col_idx = Vec::with_capacity(nnz);
    for _ in 0..nnz {
        let at = r.offset;
        let c = r.count("a column index")?;
        if c >= ncols {
            return Err(r.bad(format!("column index {c} at byte {at}, expected < {ncols}")));
        }
        col_idx.push(c);
    }
    let mut values = Vec::with_capacity(nnz);
    for _ in 0..nnz {
        values.push(r.f64("a value")?);
    }
    Ok(PetscCsr {
        nrows,
        ncols,
        row_ptr,
        col_idx,
        values,
    })
}

/// Reads every `Vec` object of a PETSc binary file, in order (32-bit lengths, real double
/// values). An empty file gives no vectors.
pub fn read_petsc_vecs(path: impl AsRef<Path>) -> Result<Vec<Vec<f64>>> {
    let path = path.as_ref();
    let mut r = BeReader::open(path, "PETSc binary Vec")?;
    let mut out = Vec::new();
    while !r.at_end() {
        let at = r.offset;
        let id = r.i32("a class id")?;
        if id != VEC_FILE_CLASSID {
            return Err(r.bad(format!(
                "class id {id} at byte {at}, expected VEC_FILE_CLASSID = {VEC_FILE_CLASSID}"
            )));
        }
        let n = r.count("a vector length")?;
        r.expect_room(n, 8, "the vector values")?;
        let mut v = Vec::with_capacity(n);
        for _ in 0..n {
            v.push(r.f64("a value")?);
        }
        out.push(v);
    }
    Ok(out)
}

/// Reads a PETSc binary file holding exactly one `Vec`.
pub fn read_petsc_vec(path: impl AsRef<Path>) -> Result<Vec<f64>> {
    let path = path.as_ref();
    let mut all = read_petsc_vecs(path)?;
    if all.len() != 1 {
        return Err(MeshError::Format {
            path: path.display().to_string(),
            format: "PETSc binary Vec",
            detail: format!("{} vectors in the file, expected exactly 1", all.len()),
        });
    }
    Ok(all.pop().unwrap_or_default())
}
