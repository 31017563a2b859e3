//! The PETSc binary writer: a compressed-column matrix streamed out row by row (one cursor per
//! column, bucketed by the row of its next entry: three integers per row or column, never a
//! second copy of the matrix) and vectors, each file written to a temporary file beside the
//! target and renamed over it when complete (the format: [`crate::petsc`]).

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use super::{MAT_FILE_CLASSID, PetscMatWritten, PetscSymmetry, VEC_FILE_CLASSID, io_err};
use crate::error::{MeshError, Result};
use crate::mtx::CscRef;

const I32_MAX: usize = i32::MAX as usize;
const NONE: u32 = u32::MAX;

fn check_target(path: &Path) -> Result<()> {
    match std::fs::symlink_metadata(path) {
        Ok(md) => {
            let ft = md.file_type();
            let kind = if ft.is_symlink() {
                "symbolic link"
            } else if ft.is_dir() {
                "directory"
            } else if ft.is_file() {
                return Ok(());
            } else {
                "device, FIFO or socket"
            };
            Err(MeshError::UnsafeTarget {
                path: path.display().to_string(),
                kind,
            })
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(io_err(path)(e)),
    }
}

/// Writes through `body` into a temporary file next to `path`, then renames it to `path`.
/// On any error the temporary file is removed and `path` is left as it was.
fn atomic_write(path: &Path, body: impl FnOnce(&mut BufWriter<&File>) -> Result<()>) -> Result<()> {
    check_target(path)?;
    let io = io_err(path);
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = tempfile::Builder::new()
        .prefix(&format!(".{name}."))
        .suffix(".partial")
        .tempfile_in(dir)
        .map_err(&io)?;
    {
        let mut w = BufWriter::with_capacity(1 << 20, tmp.as_file());
        body(&mut w)?;
        w.flush().map_err(&io)?;
    }
    tmp.as_file().sync_all().map_err(&io)?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        tmp.as_file()
            .set_permissions(std::fs::Permissions::from_mode(0o644))
            .map_err(&io)?;
    }
    tmp.persist(path).map_err(|e| io(e.error))?;
    Ok(())
}

fn put_i32(w: &mut impl Write, v: usize, path: &Path) -> Result<()> {
    // callers have checked v ≤ i32::MAX
    w.write_all(&(v as i32).to_be_bytes()).map_err(io_err(path))
}

/// Walks the rows of a CSC matrix (sorted row indices within each column) in order with one
/// cursor per column; `head[r]` lists (through `link`) the columns whose next entry is in row r.
struct RowCursor<'a> {
    a: CscRef<'a>,
    next: Vec<u32>,
    head: Vec<u32>,
    link: Vec<u32>,
}

impl<'a> RowCursor<'a> {
    fn new(a: CscRef<'a>) -> Self {
        let mut c = RowCursor {
            a,
            next: a.col_ptr[..a.ncols].iter().map(|&p| p as u32).collect(),
            head: vec![NONE; a.nrows],
            link: vec![NONE; a.ncols],
        };
        for j in 0..a.ncols {
            c.enqueue(j);
        }
        c
    }

    fn enqueue(&mut self, j: usize) {
        let p = self.next[j] as usize;
        if p < self.a.col_ptr[j + 1] {
            let r = self.a.row_idx[p];
            self.link[j] = self.head[r];
            self.head[r] = j as u32;
        }
    }

    /// Appends the entries (column, value) of row `r` to `out`, ascending in column.
    /// Rows must be asked for in increasing order, each once.
    fn row(&mut self, r: usize, out: &mut Vec<(usize, f64)>) {
        let start = out.len();
        let mut j = self.head[r];
        self.head[r] = NONE;
        while j != NONE {
            let col = j as usize;
            let following = self.link[col];
            let p = self.next[col] as usize;
            out.push((col, self.a.values[p]));
            self.next[col] += 1;
            self.enqueue(col);
            j = following;
        }
        out[start..].sort_unstable_by_key(|e| e.0);
    }
}

/// The stored layout found for [`PetscSymmetry::Symmetric`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Layout {
    AsStored,
    CheckedFull,
    Lower,
    Upper,
}

/// Calls `f(row, entries)` for each row of the matrix to write, in order.
fn for_each_row(
    a: CscRef<'_>,
    layout: Layout,
    mut f: impl FnMut(usize, &[(usize, f64)]) -> Result<()>,
) -> Result<()> {
    let mut cursor = RowCursor::new(a);
    let mut row = Vec::new();
    let col = |j: usize| (a.col_ptr[j]..a.col_ptr[j + 1]).map(|k| (a.row_idx[k], a.values[k]));
    for r in 0..a.nrows {
        row.clear();
        match layout {
            Layout::AsStored => cursor.row(r, &mut row),
            Layout::CheckedFull => {
                cursor.row(r, &mut row);
                let mirror = col(r);
                if mirror.len() != row.len() {
                    return Err(MeshError::invalid(
                        "values",
                        format!(
                            "row {r} has {} entries but column {r} has {}",
                            row.len(),
                            a.col_ptr[r + 1] - a.col_ptr[r]
                        ),
                        "a symmetric matrix (every entry mirrored)",
                    ));
                }
                for (&(c, v), (i, w)) in row.iter().zip(mirror) {
                    if c != i || (v - w).abs() > 1e-12 * v.abs().max(w.abs()) {
                        return Err(MeshError::invalid(
                            "values",
                            format!("a[{r},{c}] = {v} vs a[{i},{r}] = {w}"),
                            "a symmetric matrix (every entry mirrored, equal values)",
                        ));
                    }
                }
            }
            Layout::Lower => {
                // row r = (row r of the lower triangle, columns < r) ++ (column r, rows ≥ r)
                cursor.row(r, &mut row);
                if row.last().is_some_and(|e| e.0 == r) {
                    row.pop();
                }
                row.extend(col(r));
            }
            Layout::Upper => {
                // row r = (column r of the upper triangle, rows < r) ++ (row r, columns ≥ r)
                row.extend(col(r).filter(|e| e.0 < r));
                cursor.row(r, &mut row);
            }
        }
        f(r, &row)?;
    }
    Ok(())
}

/// Writes `a` to `path` as a PETSc binary `Mat` (AIJ, full storage for
/// [`PetscSymmetry::Symmetric`]), streamed row by row; see the module documentation for the
/// format. Row indices must be strictly ascending within each column; rows, columns and
/// written entries must fit PETSc's 32-bit indices (≤ 2³¹ − 1).
pub fn write_petsc_mat(
    path: impl AsRef<Path>,
    a: CscRef<'_>,
    symmetry: PetscSymmetry,
) -> Result<PetscMatWritten> {
    let path = path.as_ref();
    a.check()?;
    for j in 0..a.ncols {
        let rows = &a.row_idx[a.col_ptr[j]..a.col_ptr[j + 1]];
        if let Some(w) = rows.windows(2).find(|w| w[1] <= w[0]) {
            return Err(MeshError::invalid(
                "row_idx",
                format!("column {j} has row {} after row {}", w[1], w[0]),
                "strictly ascending row indices within each column",
            ));
        }
    }
    for (field, v) in [("nrows", a.nrows), ("ncols", a.ncols)] {
        if v > I32_MAX {
            return Err(MeshError::invalid(
                field,
                v,
                "≤ 2^31 − 1 (PETSc binary files with 32-bit indices)",
            ));
        }
    }
    // Row lengths of the matrix to write.
    let mut row_len = vec![0usize; a.nrows];
    for &r in a.row_idx {
        row_len[r] += 1;
    }
    let layout = match symmetry {
        PetscSymmetry::General => Layout::AsStored,
        PetscSymmetry::Symmetric => {
            if a.nrows != a.ncols {
                return Err(MeshError::invalid(
                    "nrows / ncols",
                    format!("{} / {}", a.nrows, a.ncols),
                    "a square matrix for the symmetric form",
                ));
            }
            let (mut lower, mut upper) = (false, false);
            for j in 0..a.ncols {
                for &i in &a.row_idx[a.col_ptr[j]..a.col_ptr[j + 1]] {
                    lower |= i > j;
                    upper |= i < j;
                }
            }
            match (lower, upper) {
                (true, true) => Layout::CheckedFull,
                (false, true) => Layout::Upper,
                _ => Layout::Lower, // lower triangle or diagonal
            }
        }
    };
    if matches!(layout, Layout::Lower | Layout::Upper) {
        for (r, len) in row_len.iter_mut().enumerate() {
            let column = a.col_ptr[r + 1] - a.col_ptr[r];
            let rows = &a.row_idx[a.col_ptr[r]..a.col_ptr[r + 1]];
            let diag = usize::from(rows.binary_search(&r).is_ok());
            *len += column - diag;
        }
    }
    let nnz: usize = row_len.iter().sum();
    if nnz > I32_MAX {
        return Err(MeshError::invalid(
            "nnz",
            nnz,
            "≤ 2^31 − 1 entries (PETSc binary files with 32-bit indices)",
        ));
    }
    let io = io_err(path);
    atomic_write(path, |w| {
        for v in [MAT_FILE_CLASSID as usize, a.nrows, a.ncols, nnz] {
            put_i32(w, v, path)?;
        }
        for &len in &row_len {
            put_i32(w, len, path)?;
        }
        for_each_row(a, layout, |_, row| {
            for &(c, _) in row {
                w.write_all(&(c as i32).to_be_bytes()).map_err(&io)?;
            }
            Ok(())
        })?;
        // The rows were checked in the first walk; the second only writes values.
        let values_layout = if layout == Layout::CheckedFull {
            Layout::AsStored
        } else {
            layout
        };
        for_each_row(a, values_layout, |_, row| {
            for &(_, v) in row {
                w.write_all(&v.to_be_bytes()).map_err(&io)?;
            }
            Ok(())
        })
    })?;
    Ok(PetscMatWritten {
        nrows: a.nrows,
        ncols: a.ncols,
        nnz,
    })
}

/// Writes the vectors to `path` as consecutive PETSc binary `Vec` objects (one `VecView`
/// each, as a PETSc viewer that viewed them in turn would). Lengths must be ≤ 2³¹ − 1 and
/// values finite.
pub fn write_petsc_vecs(path: impl AsRef<Path>, vectors: &[&[f64]]) -> Result<()> {
    let path = path.as_ref();
    for (k, v) in vectors.iter().enumerate() {
        if v.len() > I32_MAX {
            return Err(MeshError::invalid(
                "vectors",
                format!("vector {k} of length {}", v.len()),
                "length ≤ 2^31 − 1 (PETSc binary files with 32-bit indices)",
            ));
        }
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(MeshError::invalid(
                "vectors",
                format!("vector {k} entry {i} = {}", v[i]),
                "finite entries",
            ));
        }
    }
    let io = io_err(path);
    atomic_write(path, |w| {
        for v in vectors {
            put_i32(w, VEC_FILE_CLASSID as usize, path)?;
            put_i32(w, v.len(), path)?;
            for x in v.iter() {
                w.write_all(&x.to_be_bytes()).map_err(&io)?;
            }
        }
        Ok(())
    })
}

/// Writes one vector as a PETSc binary `Vec` file (see [`write_petsc_vecs`]).
pub fn write_petsc_vec(path: impl AsRef<Path>, values: &[f64]) -> Result<()> {
    write_petsc_vecs(path, &[values])
}
