//! Anderson mixing of the prestress updates: the next increment from the differences of the
//! last few iterates and updates, which restores a fast contraction when the frozen factor is
//! a stale operator ([`crate::prestress::PrestressOptions::acceleration_depth`]).

/// The Anderson mixing of [`PrestressOptions::acceleration_depth`]: the differences of the
/// last `depth` iterates and updates.
pub(super) struct Anderson {
    depth: usize,
    last: Option<(Vec<f64>, Vec<f64>)>,
    du: std::collections::VecDeque<Vec<f64>>,
    dg: std::collections::VecDeque<Vec<f64>>,
}

impl Anderson {
    pub(super) fn new(depth: usize) -> Self {
        Self {
            depth,
            last: None,
            du: Default::default(),
            dg: Default::default(),
        }
    }

    pub(super) fn reset(&mut self) {
        self.last = None;
        self.du.clear();
        self.dg.clear();
    }

    /// The increment to add to the iterate `u` whose modified Newton update is `g`: `g`
    /// itself without history (or depth 0), else g − (ΔU + ΔG) γ with γ the least-squares
    /// coefficients of g on ΔG (normal equations, a relative 1e-12 diagonal shift against
    /// a rank-deficient history; a failed solve falls back to `g`).
    pub(super) fn increment(&mut self, u: &[f64], g: Vec<f64>) -> Vec<f64> {
        if self.depth == 0 {
            return g;
        }
        if let Some((u0, g0)) = self.last.take() {
            self.du
                .push_back(u.iter().zip(&u0).map(|(a, b)| a - b).collect());
            self.dg
                .push_back(g.iter().zip(&g0).map(|(a, b)| a - b).collect());
            if self.dg.len() > self.depth {
                self.du.pop_front();
                self.dg.pop_front();
            }
        }
        self.last = Some((u.to_vec(), g.clone()));
        let m = self.dg.len();
        if m == 0 {
            return g;
        }
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let mut gram = nalgebra::DMatrix::<f64>::zeros(m, m);
        let mut rhs = nalgebra::DVector::<f64>::zeros(m);
        for i in 0..m {
            for j in 0..=i {
                let v = dot(&self.dg[i], &self.dg[j]);
                gram[(i, j)] = v;
                gram[(j, i)] = v;
            }
            rhs[i] = dot(&self.dg[i], &g);
        }
        let shift = 1e-12 * gram.trace() / m as f64;
        for i in 0..m {
            gram[(i, i)] += shift;
        }
        let gamma = match gram.cholesky() {
            Some(c) => c.solve(&rhs),
            None => return g,
        };
        if gamma.iter().any(|v| !v.is_finite()) {
            return g;
        }
        let mut out = g;
        for (j, &c) in gamma.iter().enumerate() {
            for ((o, a), b) in out.iter_mut().zip(&self.du[j]).zip(&self.dg[j]) {
                *o -= c * (a + b);
            }
        }
        out
    }
}
