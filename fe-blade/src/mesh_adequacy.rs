//! Whether a blade mesh can resolve what it is asked to compute: a mesh too coarse for its
//! element gives frequencies that look like any other (the first flap of the Bo 105 blade at
//! 4.98 Hz on 20×3×1 divisions, against 0.79 Hz converged) and must say so.
//!
//! Two rules, each a [`MeshWarning`] (docs/outputs.md, "Mesh warnings"):
//!
//! - **Shell aspect along the span.** The blade's bending and torsion are carried by the thin
//!   shell; the span length of a shell element over the thickness of one shell layer must stay
//!   within what the element tolerates ([`max_shell_aspect`]): the fully integrated C3D8 locks in
//!   bending (shear locking: its bending stiffness grows with the square of the aspect ratio),
//!   the incompatible-mode C3D8I and the reduced-integration C3D8R represent pure bending within
//!   one element and tolerate long elements.
//! - **Span elements per half-wave.** Each computed mode needs at least
//!   [`MIN_SPAN_ELEMENTS_PER_HALF_WAVE`] span elements over each of its half-waves along the
//!   span; the half-waves of a mode are counted from its own shape (the sign changes of its
//!   dominant component, flap w, lag v or twist θ, plus one).
//!
//! [`check_mesh`] applies the first rule to a mesh before it is built, [`check_modes`] the second
//! to the modes a mesh gave, [`assess`] both (every [`crate::FeSolution`] carries its
//! [`crate::FeSolution::mesh_warnings`]). Each warning says
//! which span division would satisfy it.

use fe_mesh::{BladeMeshSpec, MeshDivisions};
use modal::{ModalModel, ModeKind};
use serde::Serialize;

use crate::spec::ElementChoice;

/// The fewest span elements over one half-wave of a computed mode: 4. A brick's displacement
/// along the span is (nearly) linear, a half sine drawn with four chords; on the coarse preset
/// (58 span elements, 11.6 per half-wave of the fifth flap mode) that mode is within 0.3 % of
/// the medium preset.
pub const MIN_SPAN_ELEMENTS_PER_HALF_WAVE: usize = 4;

/// The largest span-length-over-shell-layer-thickness of a shell element that `element`
/// tolerates in the blade's bending, measured on the Bo 105 blade at rest against the medium
/// preset (aspect 18, first flap 0.789 Hz with C3D8I):
///
/// - C3D8I and C3D8R: 60. C3D8I gives the first flap +2.3 % high on 40×3×32 divisions
///   (aspect 72) and +9 % on 40×3×16 (aspect 144); the coarse preset (aspect 40) is within
///   0.4 % with C3D8I and C3D8R.
/// - C3D8: 6.5. The fully integrated brick shear-locks in bending: its first flap is +14 % on
///   the medium preset (aspect 18) and +58 % on the coarse one (aspect 40), both within 0.3 %
///   of f/f₀ = √(1 + 9.4e-4 a²); that fit reaches +2 % at a = 6.5. The coarse and medium
///   presets are longer than that along the span: C3D8 warns on them, as it should (C3D8I
///   does not lock).
pub fn max_shell_aspect(element: ElementChoice) -> f64 {
    match element {
        ElementChoice::C3d8 => 6.5,
        ElementChoice::C3d8i | ElementChoice::C3d8r => 60.0,
    }
}

/// Why a mesh is too coarse for what it computed.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "rule", rename_all = "snake_case")]
pub enum MeshWarning {
    /// The shell elements are too long along the span for the element formulation.
    ShellAspect {
        /// The element formulation.
        element: ElementChoice,
        /// Longest span element over the thickness of one shell layer.
        aspect: f64,
        /// The most `element` tolerates ([`max_shell_aspect`]).
        max_aspect: f64,
        /// The mesh's span divisions.
        span_elements: usize,
        /// The fewest uniform span divisions that satisfy the rule.
        suggested_span: usize,
    },
    /// A computed mode has too few span elements per half-wave.
    SpanResolution {
        /// Index of the mode (1-based, ascending frequency).
        mode: usize,
        /// Its kind.
        kind: ModeKind,
        /// Its order within the kind.
        order: usize,
        /// Half-waves of its dominant component along the span.
        half_waves: usize,
        /// The mesh's span divisions.
        span_elements: usize,
        /// The fewest span divisions that give [`MIN_SPAN_ELEMENTS_PER_HALF_WAVE`].
        suggested_span: usize,
    },
}

impl std::fmt::Display for MeshWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::ShellAspect {
                element,
                aspect,
                max_aspect,
                span_elements,
                suggested_span,
            } => write!(
                f,
                "mesh too coarse for {element}: its shell elements are {aspect:.0} times longer \
                 along the span than thick (at most {max_aspect:.0} for {element}; {span_elements} \
                 span divisions), so the frequencies are not converged: use at least \
                 {suggested_span} span divisions (--divisions NC,NZ,{suggested_span}) or --mesh \
                 medium{}",
                if *element == ElementChoice::C3d8 {
                    ", or --element c3d8i"
                } else {
                    ""
                }
            ),
            Self::SpanResolution {
                mode,
                kind,
                order,
                half_waves,
                span_elements,
                suggested_span,
            } => write!(
                f,
                "mesh too coarse for mode {mode} ({kind} {order}): {half_waves} half-waves along \
                 the span on {span_elements} span divisions, fewer than \
                 {MIN_SPAN_ELEMENTS_PER_HALF_WAVE} elements per half-wave, so its frequency is \
                 not converged: use at least {suggested_span} span divisions (--divisions \
                 NC,NZ,{suggested_span}) or --mesh medium"
            ),
        }
    }
}

/// The longest span element of divisions `d` on a blade of length `length_m`, m.
fn longest_span_element(d: &MeshDivisions, length_m: f64) -> f64 {
    let x = fe_mesh::blade::span_stations(0.0, length_m, d.span.max(1), d.span_grading);
    x.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max)
}

/// The shell-aspect rule on a mesh specification, before meshing: the longest span element
/// over the shell layer thickness h/n_t against [`max_shell_aspect`].
pub fn check_mesh(spec: &BladeMeshSpec, element: ElementChoice) -> Vec<MeshWarning> {
    check_divisions(
        &spec.divisions,
        spec.length,
        spec.section.shell_thickness,
        element,
    )
}

/// [`check_mesh`] from the divisions `d`, the blade length and the shell thickness, m.
pub fn check_divisions(
    d: &MeshDivisions,
    length_m: f64,
    shell_thickness_m: f64,
    element: ElementChoice,
) -> Vec<MeshWarning> {
    let layer = shell_thickness_m / d.shell_layers.max(1) as f64;
    let aspect = longest_span_element(d, length_m) / layer;
    let max_aspect = max_shell_aspect(element);
    if aspect.is_finite() && aspect > max_aspect {
        vec![MeshWarning::ShellAspect {
            element,
            aspect,
            max_aspect,
            span_elements: d.span,
            suggested_span: (length_m / (max_aspect * layer)).ceil() as usize,
        }]
    } else {
        Vec::new()
    }
}

/// Half-waves of a sampled shape: sign changes of the samples above 1 % of its largest
/// magnitude, plus one (a cantilever mode of order n has n − 1 interior nodes).
pub fn half_waves(shape: &[f64]) -> usize {
    let peak = shape.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut last = 0.0f64;
    let mut changes = 0;
    for &v in shape.iter().filter(|v| v.abs() > 0.01 * peak) {
        if last != 0.0 && v.signum() != last.signum() {
            changes += 1;
        }
        last = v;
    }
    changes + 1
}

/// The span-resolution rule on the modes a mesh of `span_elements` span divisions gave: each
/// mode's half-waves ([`half_waves`] of its flap w, lag v or twist θ, whichever its kind is;
/// axial and unclassified modes by the component of largest amplitude).
pub fn check_modes(span_elements: usize, modal: &ModalModel) -> Vec<MeshWarning> {
    let mut out = Vec::new();
    for (i, m) in modal.modes.iter().enumerate() {
        let s = &m.shape;
        let peak = |c: &[f64]| c.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let component: &[f64] = match m.kind {
            ModeKind::Flap => &s.w,
            ModeKind::Lag => &s.v,
            ModeKind::Torsion => &s.theta,
            _ if peak(&s.w) >= peak(&s.v) => &s.w,
            _ => &s.v,
        };
        if component.is_empty() {
            continue;
        }
        let n = half_waves(component);
        let needed = n * MIN_SPAN_ELEMENTS_PER_HALF_WAVE;
        if span_elements < needed {
            out.push(MeshWarning::SpanResolution {
                mode: i + 1,
                kind: m.kind,
                order: m.order,
                half_waves: n,
                span_elements,
                suggested_span: needed,
            });
        }
    }
    // One warning for the worst mode says what to use; the others would repeat it.
    out.sort_by_key(|w| match w {
        MeshWarning::SpanResolution { suggested_span, .. } => usize::MAX - suggested_span,
        MeshWarning::ShellAspect { .. } => 0,
    });
    out.truncate(1);
    out
}

/// Both rules on the modes `modal` that the mesh of `spec` gave with `element`: the mesh
/// ([`check_mesh`]) and the modes ([`check_modes`]). Empty when the mesh resolves what it
/// computed. Every [`crate::FeSolution`] carries its own ([`crate::FeSolution::mesh_warnings`]).
pub fn assess(
    spec: &BladeMeshSpec,
    element: ElementChoice,
    modal: &ModalModel,
) -> Vec<MeshWarning> {
    let mut out = check_mesh(spec, element);
    out.extend(check_modes(spec.divisions.span, modal));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Half-waves of sampled sines: sin(kπx/2) on [0, 1] (k odd: a cantilever-like shape with
    /// (k − 1)/2 interior zeros) has (k + 1)/2 half-waves; exact counts.
    #[test]
    fn half_waves_count_sign_changes() {
        for (k, expected) in [(1, 1), (3, 2), (5, 3), (9, 5)] {
            let s: Vec<f64> = (0..=200)
                .map(|i| (k as f64 * std::f64::consts::FRAC_PI_2 * i as f64 / 200.0).sin())
                .collect();
            assert_eq!(half_waves(&s), expected, "k = {k}");
        }
        assert_eq!(half_waves(&[0.0, 0.0]), 1);
    }

    /// The shell-aspect rule: span elements 4.61/58 m over a 2 mm shell (the coarse preset,
    /// aspect 39.7) warn for C3D8 (limit 6.5, suggesting ⌈4.61/(6.5·0.002)⌉ = 355 divisions) and
    /// not for C3D8I (limit 60); one span element warns for C3D8I too, suggesting
    /// ⌈4.61/(60·0.002)⌉ = 39 divisions. Exact integer counts.
    #[test]
    fn shell_aspect_rule_by_element() {
        let d = |span| MeshDivisions {
            shell_layers: 1,
            contour: 20,
            core_thickness: 3,
            span,
            span_grading: 1.0,
        };
        let spec = BladeMeshSpec::bo105(vec![], vec![], d(58));
        assert!(check_mesh(&spec, ElementChoice::C3d8i).is_empty());
        let w = check_mesh(&spec, ElementChoice::C3d8);
        assert!(
            matches!(
                w[..],
                [MeshWarning::ShellAspect {
                    suggested_span: 355,
                    ..
                }]
            ),
            "{w:?}"
        );
        let one = BladeMeshSpec::bo105(vec![], vec![], d(1));
        let w = check_mesh(&one, ElementChoice::C3d8i);
        assert!(
            matches!(
                w[..],
                [MeshWarning::ShellAspect {
                    suggested_span: 39,
                    ..
                }]
            ),
            "{w:?}"
        );
        let text = w[0].to_string();
        assert!(
            text.contains("--divisions NC,NZ,39") && text.contains("--mesh medium"),
            "{text}"
        );
    }
}
