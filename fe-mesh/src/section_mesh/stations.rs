//! Step 5, the chordwise stations of the core: the thickest core station, the trailing-edge cut
//! (core height = τ), the nose-cap column (depth from the inner leading edge = half the core
//! height) and the Rohacell/honeycomb split, as abscissae y in the section frame.

use super::geom::bisect;
use super::profile::Profile;
use super::spec::CheckedSpec;
use crate::error::{MeshError, Result};

/// Stations along the chord (abscissa y, m, section frame; the leading edge is at large y).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct CoreStations {
    /// Abscissa of the inner leading edge.
    pub inner_leading_edge: f64,
    /// Abscissa of the thickest core (largest core height over 399 stations).
    pub thickest: f64,
    /// The largest core height found, m.
    pub thickest_height: f64,
    /// Abscissa of the cut: core height = τ, aft of the thickest station.
    pub cut: f64,
    /// Abscissa of the first core column (the aft end of the nose cap).
    pub nose_column: f64,
    /// Abscissa of the Rohacell/honeycomb split, (x_ref/c − split)·c.
    pub split: f64,
}

/// Places the core stations on the profile; [`MeshError::Geometry`] when the core is not
/// thicker than 4τ anywhere, does not thin to τ before the trailing edge, or the nose column
/// cannot be placed; [`MeshError::InvalidInput`] naming `core_split_chord_fraction` when the
/// split does not lie between the nose column and the cut.
pub fn core_stations(prof: &Profile, spec: &CheckedSpec<'_>) -> Result<CoreStations> {
    let tau = spec.cut_thickness();
    let spec = spec.spec();
    let (c, rf, split) = (
        spec.geometry.chord,
        spec.geometry.reference_chord_fraction,
        spec.geometry.core_split_chord_fraction,
    );
    let y_ile = prof.inner(prof.s_ile)[0];

    // thickest core station
    let y_aft_valid = prof.inner(prof.s_te_l)[0].max(prof.inner(prof.s_te_u)[0]);
    let mut y_maxh = y_ile;
    let mut hmax = 0.0;
    for k in 1..400 {
        let y = y_ile + (y_aft_valid - y_ile) * k as f64 / 400.0;
        if let Some(hh) = prof.core_height(y)
            && hh > hmax
        {
            hmax = hh;
            y_maxh = y;
        }
    }
    if hmax <= 4.0 * tau {
        return Err(MeshError::Geometry {
            what: "core thickness",
            detail: format!(
                "the thickest core ({hmax:.4e} m) is not more than 4 τ = {:.4e} m",
                4.0 * tau
            ),
        });
    }
    // the cut: core height = τ, aft of the thickest station
    let y_w = bisect(y_aft_valid, y_maxh, |y| prof.core_height(y).map_or(-tau, |hh| hh - tau)).ok_or(
        MeshError::Geometry {
            what: "trailing edge",
            detail: format!(
                "the core does not thin to the cut thickness τ = {tau} m before the trailing edge (trailing edge thicker than 2h + τ?)"
            ),
        },
    )?;
    // the nose column: depth from the inner leading edge = half the core height there
    let g = |y: f64| (y_ile - y) - 0.5 * prof.core_height(y).unwrap_or(0.0);
    let mut d_prev = 1e-6 * c;
    let mut y_n = None;
    let mut d = d_prev;
    while y_ile - d > y_maxh {
        if g(y_ile - d) >= 0.0 {
            y_n = bisect(y_ile - d, y_ile - d_prev, g);
            break;
        }
        d_prev = d;
        d *= 1.2;
    }
    let y_n = y_n.ok_or(MeshError::Geometry {
        what: "nose",
        detail:
            "could not place the nose cap column (no station where depth = half the core height)"
                .into(),
    })?;
    let y_s = (rf - split) * c;
    if !(y_s < y_n && y_s > y_w) {
        return Err(MeshError::invalid(
            "core_split_chord_fraction",
            split,
            format!(
                "a chord fraction between the nose cap column x/c = {:.4} and the trailing-edge cut x/c = {:.4}",
                rf - y_n / c,
                rf - y_w / c
            ),
        ));
    }
    Ok(CoreStations {
        inner_leading_edge: y_ile,
        thickest: y_maxh,
        thickest_height: hmax,
        cut: y_w,
        nose_column: y_n,
        split: y_s,
    })
}
