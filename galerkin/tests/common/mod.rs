//! Helpers shared by the galerkin integration tests, written independently of the crate's own
//! quadrature so that the tests check it rather than reuse it.

/// Gauss-Legendre 5-point rule mapped to [0, 1] (abscissae and weights from Abramowitz &
/// Stegun, Table 25.4).
pub fn gauss5_unit() -> [(f64, f64); 5] {
    let x = [0.0, 0.538_469_310_105_683_1, 0.906_179_845_938_664];
    let w = [
        0.568_888_888_888_888_9,
        0.478_628_670_499_366_5,
        0.236_926_885_056_189_1,
    ];
    [
        (-x[2], w[2]),
        (-x[1], w[1]),
        (x[0], w[0]),
        (x[1], w[1]),
        (x[2], w[2]),
    ]
    .map(|(t, wt)| (0.5 * (t + 1.0), 0.5 * wt))
}

/// The composite 5-point rule on [0, l] with `panels` equal panels.
#[allow(dead_code)] // each test crate compiles this module and uses what it needs
pub fn composite_gauss5(l: f64, panels: usize) -> Vec<(f64, f64)> {
    let h = l / panels as f64;
    (0..panels)
        .flat_map(|p| {
            gauss5_unit()
                .into_iter()
                .map(move |(t, wt)| (h * (p as f64 + t), h * wt))
        })
        .collect()
}
