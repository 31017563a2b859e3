//! The span-coarsened twin of a blade model, the start of a cold rotating prestress on a large
//! mesh.
//!
//! The twin is the same cross-section mesh swept along the same span with fewer, longer
//! elements ([`twin_divisions`]). A cold prestress (no earlier speed to start from) otherwise
//! begins with a factorization of K for u₀ = K⁻¹ f and freezes a second one, of A(u₀)
//! ([`fe_core::prestress`]). Started instead from the twin's converged prestress state,
//! interpolated linearly along the span between the twin's stations
//! ([`interpolate_along_span`]), it factorizes A(u_twin) only: the factorization of K is
//! replaced by the twin's whole prestress, a small fraction of it. The fixed point is the
//! same, since every update corrects with the true residual of the fine model; the
//! interpolated state only has to be a good place to freeze the operator.
//!
//! Measured on the Bo 105 blade at Ω = 44.5 rad/s (cold `BladeFeModel::prestress`, 2-core box):
//! fine mesh (212,706 DOFs, span 234) 12.6-12.9 s with 2 factorizations and 4 updates, against
//! 9.0-9.3 s from a span-30 twin (twin build and prestress 1.5 s; the fine iteration 1
//! factorization, 5 updates). A twin of span 16 under the medium mesh's 128 started the
//! iteration too far off (it refactored: 2 factorizations, 7 updates), hence
//! [`TWIN_MIN_SPAN`]; one of span 32 did not, but cost as much as it saved there, hence
//! [`TWIN_MIN_RATIO`] (the medium mesh has no twin).

use std::time::Instant;

use fe_mesh::{BladeMesh, MeshDivisions};

use crate::error::{BladeFeError, Result};
use crate::model::BladeFeModel;
use crate::progress::Progress;
use crate::spec::{FeSpec, MeshChoice};

/// The twin has about 1/`TWIN_SPAN_RATIO` of the model's span divisions (and of its DOFs).
pub const TWIN_SPAN_RATIO: usize = 8;

/// The twin has at least this many span divisions (about 14 cm elements on the 4.61 m Bo 105
/// blade): coarser, its state is too far from the model's for the frozen operator to contract
/// fast (medium mesh: a span-16 twin made the iteration refactor, a span-32 one did not).
pub const TWIN_MIN_SPAN: usize = 32;

/// A model has a twin only when its span divisions are at least `TWIN_MIN_RATIO` times the
/// twin's: the twin (build, analysis, its own two factorizations and updates) must cost well
/// under the factorization of K it saves. Measured: at 4 (medium mesh, span 128 against 32)
/// the twin took 0.56 s and the prestress 2.09 s against 1.92 s without it (no gain); at 7.3
/// (fine mesh) it saved 3.3 s of 12.7.
pub const TWIN_MIN_RATIO: usize = 6;

/// The divisions of the twin of a model with divisions `d`: the same section (shell layers,
/// contour, core) and grading, and max(⌈span / [`TWIN_SPAN_RATIO`]⌉, [`TWIN_MIN_SPAN`]) span
/// divisions; `None` when the model's span has fewer than [`TWIN_MIN_RATIO`] times that
/// (the twin would cost too large a share of what it saves).
pub fn twin_divisions(d: &MeshDivisions) -> Option<MeshDivisions> {
    let span = d.span.div_ceil(TWIN_SPAN_RATIO).max(TWIN_MIN_SPAN);
    (TWIN_MIN_RATIO * span <= d.span).then_some(MeshDivisions { span, ..*d })
}

/// A nodal field of `twin` (`[node][xyz]`) on the nodes of `fine`, linear along the span
/// between the twin's stations: node q of station x in `fine` gets the twin's node q at the
/// two twin stations around x, weighted by distance (both meshes sweep the same section mesh,
/// node index = station × section nodes + section node).
///
/// Errors: different section meshes, or a field of the wrong length
/// ([`BladeFeError::Invalid`]).
pub fn interpolate_along_span(
    fine: &BladeMesh,
    twin: &BladeMesh,
    field: &[[f64; 3]],
) -> Result<Vec<[f64; 3]>> {
    let n2 = fine.section.nodes.len();
    if twin.section.nodes.len() != n2 {
        return Err(BladeFeError::invalid(
            "twin mesh section",
            format!("{} section nodes", twin.section.nodes.len()),
            format!("the model's {n2}"),
        ));
    }
    let (xs, xt) = (&fine.span_stations, &twin.span_stations);
    if xt.len() < 2 || field.len() != n2 * xt.len() {
        return Err(BladeFeError::invalid(
            "twin field",
            format!("{} nodes", field.len()),
            format!(
                "{} (section nodes × twin stations, ≥ 2 stations)",
                n2 * xt.len()
            ),
        ));
    }
    let mut out = Vec::with_capacity(n2 * xs.len());
    let mut j = 0;
    for &x in xs {
        while j + 2 < xt.len() && xt[j + 1] < x {
            j += 1;
        }
        let w = ((x - xt[j]) / (xt[j + 1] - xt[j])).clamp(0.0, 1.0);
        let (a, b) = (
            &field[j * n2..(j + 1) * n2],
            &field[(j + 1) * n2..(j + 2) * n2],
        );
        out.extend(
            a.iter()
                .zip(b)
                .map(|(ua, ub)| std::array::from_fn(|c| (1.0 - w) * ua[c] + w * ub[c])),
        );
    }
    Ok(out)
}

/// What the twin start of a prestress cost: the twin's span divisions and the seconds of its
/// build, prestress and interpolation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TwinStart {
    pub(crate) span_divisions: usize,
    pub(crate) seconds: f64,
}

/// The prestress start of a cold solve on `model` from its twin: the twin built (its memory
/// is a small fraction of the model's), its prestress at Ω (cold itself, so from its own twin
/// only when its span is long enough to have one: 50 divisions under the paper mesh's 399
/// have none), interpolated along the span onto the model's equations. `None` when the model
/// is too small to have a twin.
pub(crate) fn twin_start(
    model: &BladeFeModel,
    omega: f64,
    progress: &dyn Progress,
) -> Result<Option<(Vec<f64>, TwinStart)>> {
    let Some(divisions) = twin_divisions(&model.mesh_spec().divisions) else {
        return Ok(None);
    };
    progress.stage(&format!(
        "prestress start on the span-coarsened twin ({} span divisions), Omega = {omega:.2} rad/s",
        divisions.span
    ));
    let t = Instant::now();
    let spec = FeSpec {
        mesh: MeshChoice::Divisions(divisions),
        ..*model.spec()
    };
    let twin = BladeFeModel::build_unmeasured(model.blade(), &spec, &())?;
    let state = twin.prestress(omega)?;
    let nodal = interpolate_along_span(model.mesh(), twin.mesh(), &state.nodal_displacement)?;
    let flat: Vec<f64> = nodal.iter().flatten().copied().collect();
    let u = model.dofs().restrict(&flat)?;
    Ok(Some((
        u,
        TwinStart {
            span_divisions: divisions.span,
            seconds: t.elapsed().as_secs_f64(),
        },
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn divisions(span: usize) -> MeshDivisions {
        MeshDivisions {
            shell_layers: 1,
            contour: 40,
            core_thickness: 3,
            span,
            span_grading: 1.0,
        }
    }

    // Paper (399), fine (234) and medium (128) spans of the Bo 105 presets, and the edge.
    #[test]
    fn twin_keeps_the_section_and_takes_an_eighth_of_the_span_but_at_least_32() {
        assert_eq!(twin_divisions(&divisions(399)).map(|d| d.span), Some(50));
        assert_eq!(twin_divisions(&divisions(234)).map(|d| d.span), Some(32));
        assert_eq!(twin_divisions(&divisions(192)).map(|d| d.span), Some(32));
        assert_eq!(twin_divisions(&divisions(191)), None);
        assert_eq!(twin_divisions(&divisions(128)), None);
        let d = twin_divisions(&divisions(400)).expect("twin");
        assert_eq!(
            d,
            MeshDivisions {
                span: 50,
                ..divisions(400)
            }
        );
    }
}
