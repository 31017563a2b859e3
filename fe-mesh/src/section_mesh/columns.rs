//! Step 7, the core columns: how the n_side edges of each side are shared between the Rohacell
//! core (nose column → split), the honeycomb core (split → cut) and the trailing-edge wedge, and
//! where the columns stand — equally spaced in a length coordinate σ along the core (the mean
//! arc length of the two inner curves), with the split and the cut exactly on a column.

use super::geom::dist;
use super::profile::Profile;
use super::spec::{CheckedSpec, Divisions};
use super::stations::CoreStations;
use crate::error::{MeshError, Result};

/// Stations of the σ table between the nose column and the cut.
const N_SIGMA: usize = 600;

/// The core columns m = 0 ..= n_f + n_h (0 the nose column, n_f the split, n_f + n_h the cut)
/// and the division of each side.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct CoreColumns {
    /// Column intervals of the Rohacell core n_f (nose column → split).
    pub front: usize,
    /// Column intervals of the honeycomb core n_h (split → cut).
    pub aft: usize,
    /// Edges of each outer surface across the trailing-edge wedge n_w.
    pub wedge: usize,
    /// Abscissa y of each column, m.
    pub y: Vec<f64>,
    /// Parameter of each column's lower end on the lower inner branch.
    pub s_lower: Vec<f64>,
    /// Parameter of each column's upper end on the upper inner branch.
    pub s_upper: Vec<f64>,
    /// Parameter on the outer lower surface below the cut (the wedge's lower start).
    pub s_lower_cut: f64,
    /// Parameter on the outer upper surface above the cut (the wedge's upper start).
    pub s_upper_cut: f64,
}

impl CoreColumns {
    /// Number of column intervals n_f + n_h.
    pub fn intervals(&self) -> usize {
        self.front + self.aft
    }
}

/// How the n_side edges of each side are shared: the only part of the section mesh's topology
/// that depends on the geometry (every other count follows from the divisions alone), so two
/// sections meshed with the same divisions and the same counts have the same topology.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ColumnCounts {
    /// Column intervals of the Rohacell core n_f (≥ 1).
    pub front: usize,
    /// Column intervals of the honeycomb core n_h (≥ 1).
    pub aft: usize,
    /// Edges across the trailing-edge wedge n_w (≥ 1).
    pub wedge: usize,
}

/// Shares the side edges in proportion to the lengths (σ of the split, σ of the cut, the wedge
/// length along the outer surfaces; each part ≥ 1 edge) and places the columns; error when the
/// inner offset has no point at some abscissa between the nose column and the cut.
pub fn core_columns(
    prof: &Profile,
    st: &CoreStations,
    div: &Divisions,
    spec: &CheckedSpec<'_>,
) -> Result<CoreColumns> {
    core_columns_with(prof, st, div, spec, None)
}

/// [`core_columns`], with the sharing of the side edges given (`Some`) instead of derived from
/// the lengths: the columns still stand equally spaced in σ within each part, the split and the
/// cut on a column. Error naming `column counts` when they are not ≥ 1 each with
/// n_f + n_h + n_w = n_side.
pub fn core_columns_with(
    prof: &Profile,
    st: &CoreStations,
    div: &Divisions,
    spec: &CheckedSpec<'_>,
    counts: Option<ColumnCounts>,
) -> Result<CoreColumns> {
    let spec = spec.spec();
    let (c, rf) = (spec.geometry.chord, spec.geometry.reference_chord_fraction);
    let (y_n, y_w, y_s) = (st.nose_column, st.cut, st.split);
    let (s_te_l, s_te_u) = (prof.s_te_l, prof.s_te_u);
    let n_side = div.side;

    // arclength-like coordinate along the core columns (mean of both inner curves)
    let nfine = N_SIGMA;
    let mut ys = Vec::with_capacity(nfine + 1);
    let mut sigma = vec![0.0; nfine + 1];
    let mut prev: Option<([f64; 2], [f64; 2])> = None;
    for k in 0..=nfine {
        let y = y_n + (y_w - y_n) * k as f64 / nfine as f64;
        let (su, sl) = (prof.upper_at(y), prof.lower_at(y));
        let (su, sl) = match (su, sl) {
            (Some(a), Some(b)) => (a, b),
            _ => {
                return Err(MeshError::Geometry {
                    what: "inner offset",
                    detail: format!("no inner offset point at x/c = {:.4}", rf - y / c),
                });
            }
        };
        let (pu, pl) = (prof.inner(su), prof.inner(sl));
        if let Some((qu, ql)) = prev {
            sigma[k] = sigma[k - 1] + 0.5 * (dist(pu, qu) + dist(pl, ql));
        }
        prev = Some((pu, pl));
        ys.push(y);
    }
    let sigma_at = |y: f64| -> f64 {
        let t = ((y - y_n) / (y_w - y_n) * nfine as f64).clamp(0.0, nfine as f64);
        let k = (t.floor() as usize).min(nfine - 1);
        sigma[k] + (t - k as f64) * (sigma[k + 1] - sigma[k])
    };
    let y_at_sigma = |sg: f64| -> f64 {
        let k = sigma.partition_point(|&v| v <= sg).clamp(1, nfine) - 1;
        let f = if sigma[k + 1] > sigma[k] {
            (sg - sigma[k]) / (sigma[k + 1] - sigma[k])
        } else {
            0.0
        };
        ys[k] + f * (ys[k + 1] - ys[k])
    };
    let sig_s = sigma_at(y_s);
    let sig_w = sigma[nfine];
    let s_uw = prof.upper_at(y_w).unwrap_or(s_te_u);
    let s_lw = prof.lower_at(y_w).unwrap_or(s_te_l);
    let pc = &prof.contour;
    let wedge_len =
        0.5 * (dist(pc.point(s_uw), pc.point(s_te_u)) + dist(pc.point(s_lw), pc.point(s_te_l)));
    let total = sig_w + wedge_len;
    let mut n_w = ((n_side as f64 * wedge_len / total).round() as usize).max(1);
    let mut n_f = ((n_side as f64 * sig_s / total).round() as usize).max(1);
    while n_w + n_f + 1 > n_side {
        if n_f > 1 && n_f >= n_w {
            n_f -= 1;
        } else {
            n_w -= 1;
        }
    }
    let mut n_h = n_side - n_w - n_f;
    if let Some(k) = counts {
        if k.front < 1 || k.aft < 1 || k.wedge < 1 || k.front + k.aft + k.wedge != n_side {
            return Err(MeshError::invalid(
                "column counts",
                format!("{k:?}"),
                format!("each at least 1, summing to the {n_side} edges of a side"),
            ));
        }
        (n_f, n_h, n_w) = (k.front, k.aft, k.wedge);
    }
    let n_cols = n_f + n_h; // M
    let mut col_y = Vec::with_capacity(n_cols + 1);
    for m in 0..=n_cols {
        let sg = if m <= n_f {
            sig_s * m as f64 / n_f as f64
        } else {
            sig_s + (sig_w - sig_s) * (m - n_f) as f64 / n_h as f64
        };
        col_y.push(match m {
            0 => y_n,
            _ if m == n_f => y_s,
            _ if m == n_cols => y_w,
            _ => y_at_sigma(sg),
        });
    }
    let col_sl: Vec<f64> = col_y
        .iter()
        .map(|&y| prof.lower_at(y).unwrap_or(s_te_l))
        .collect();
    let col_su: Vec<f64> = col_y
        .iter()
        .map(|&y| prof.upper_at(y).unwrap_or(s_te_u))
        .collect();
    Ok(CoreColumns {
        front: n_f,
        aft: n_h,
        wedge: n_w,
        y: col_y,
        s_lower: col_sl,
        s_upper: col_su,
        s_lower_cut: s_lw,
        s_upper_cut: s_uw,
    })
}
