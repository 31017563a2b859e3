//! The mixed-precision shift-invert operator, measured (the lever "factor K − σM in f32
//! and recover f64 accuracy by iterative refinement"): on the Bo 105 blade's own pencils, how
//! many refinement steps an f32 LDLᵀ needs to solve A X = B to the accuracy the f64 factor
//! gives, and what that costs against one f64 block solve.
//!
//! For A = K − σM (σ = 0: A = K at rest, K_Ω = K + K_σ − Ω² M_Ω rotating) and a block B = M V
//! of random V (the right-hand sides shift-invert Lanczos solves), the refinement is
//!
//! X₀ = 0, R₀ = B;  X_{k+1} = X_k + F⁻¹ R_k,  R_{k+1} = B − A X_{k+1},
//!
//! with F = fl₃₂(A) = L D Lᵀ the f32 factor (each column of R scaled to unit max-norm before
//! it is rounded to f32, so that no residual underflows), the residual in f64. It converges
//! when the spectral radius of I − F⁻¹A is below one; its contraction per step is that
//! radius, the quantity the Sturm certificate of fe-eigen estimates too. The reference
//! accuracy is the f64 factor's own: max_j ‖B_j − A X_j‖ / ‖B_j‖ of one f64 block solve.

use std::time::Instant;

use faer::Mat;
use fe_blade::{BladeFeModel, MeshChoice};
use serde::Serialize;

use crate::error::BenchError;

/// One pencil's measurement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RefinementCase {
    /// Rotor speed Ω, rad/s.
    pub omega_rad_s: f64,
    /// Shift σ of A = K − σM, rad²/s².
    pub sigma: f64,
    /// Free DOFs.
    pub dofs: usize,
    /// Right-hand sides of the block.
    pub rhs: usize,
    /// Seconds of the f64 numeric LDLᵀ.
    pub factor_f64_seconds: f64,
    /// Seconds of the f32 numeric LDLᵀ.
    pub factor_f32_seconds: f64,
    /// Bytes of the f64 factor.
    pub factor_f64_bytes: usize,
    /// Bytes of the f32 factor.
    pub factor_f32_bytes: usize,
    /// Seconds of one f64 block solve (all right-hand sides).
    pub solve_f64_seconds: f64,
    /// Seconds of one f32 block solve.
    pub solve_f32_seconds: f64,
    /// Seconds of one f64 block product A X (the refinement's residual).
    pub matvec_seconds: f64,
    /// max_j ‖B_j − A X_j‖ / ‖B_j‖ of the f64 solve (the accuracy to reach).
    pub f64_residual: f64,
    /// The same after each refinement step of the f32 factor (step 1 = the plain f32 solve).
    pub refinement_residuals: Vec<f64>,
    /// Steps until the refinement reached `max(f64_residual × 10, 1e-14)`; `None` if it did not
    /// within the budget.
    pub steps_to_f64_accuracy: Option<usize>,
    /// Geometric mean of the residual ratio per step (`None` with fewer than two steps).
    pub contraction: Option<f64>,
    /// The same solve by GMRES on A x = b right-preconditioned with the f32 factor (restart
    /// 30, f64 Arnoldi basis): iterations per right-hand side until the f64 accuracy, `None`
    /// for a column that did not reach it within `max_steps` iterations.
    pub gmres_iterations: Vec<Option<usize>>,
    /// Seconds of one f32 single-right-hand-side solve (GMRES applies one per iteration).
    pub solve_f32_single_seconds: f64,
}

impl RefinementCase {
    /// Seconds of one refined f32 solve to f64 accuracy (steps × (f32 solve + product)),
    /// when it converged.
    pub fn refined_solve_seconds(&self) -> Option<f64> {
        self.steps_to_f64_accuracy
            .map(|k| k as f64 * (self.solve_f32_seconds + self.matvec_seconds))
    }

    /// Seconds of the block by f32-preconditioned GMRES (Σ iterations × (f32 single solve +
    /// one product, A·X's cost per column)), when every column converged.
    pub fn gmres_block_seconds(&self) -> Option<f64> {
        let per_product = self.matvec_seconds / self.rhs.max(1) as f64;
        self.gmres_iterations
            .iter()
            .map(|k| k.map(|k| k as f64 * (self.solve_f32_single_seconds + per_product)))
            .sum()
    }
}

/// splitmix64, for reproducible random blocks.
fn splitmix(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64 - 0.5
}

fn column_norm(m: &Mat<f64>, j: usize) -> f64 {
    (0..m.nrows())
        .map(|i| m[(i, j)] * m[(i, j)])
        .sum::<f64>()
        .sqrt()
}

/// A = K − σM applied as two symmetric products.
struct Shifted<'a> {
    k: &'a fe_eigen::SymmetricCsc,
    m: &'a fe_eigen::SymmetricCsc,
    sigma: f64,
}

impl Shifted<'_> {
    /// y = (K − σM) x.
    fn mul_slice(&self, x: &[f64], y: &mut [f64]) -> Result<(), BenchError> {
        self.k.mul_slice(x, y)?;
        if self.sigma != 0.0 {
            let mut mx = vec![0.0; x.len()];
            self.m.mul_slice(x, &mut mx)?;
            for (yi, mi) in y.iter_mut().zip(&mx) {
                *yi -= self.sigma * mi;
            }
        }
        Ok(())
    }
}

/// R = B − A X, column by column.
fn residual(a: &Shifted<'_>, b: &Mat<f64>, x: &Mat<f64>) -> Result<Mat<f64>, BenchError> {
    let n = b.nrows();
    let mut r = Mat::<f64>::zeros(n, b.ncols());
    let mut xj = vec![0.0; n];
    let mut axj = vec![0.0; n];
    for j in 0..b.ncols() {
        for i in 0..n {
            xj[i] = x[(i, j)];
        }
        a.mul_slice(&xj, &mut axj)?;
        for i in 0..n {
            r[(i, j)] = b[(i, j)] - axj[i];
        }
    }
    Ok(r)
}

fn max_relative(r: &Mat<f64>, b: &Mat<f64>) -> f64 {
    (0..b.ncols())
        .map(|j| column_norm(r, j) / column_norm(b, j))
        .fold(0.0, f64::max)
}

/// F⁻¹ R in f32 for every column of `r`: each column scaled to unit max-norm before it is
/// rounded to f32 (no residual underflows), solved, widened and scaled back. Returns the
/// correction and the seconds of the f32 solve.
fn solve_f32_scaled(
    factor: &fe_eigen::ShiftedFactor<'_, f32>,
    r: &Mat<f64>,
) -> Result<(Mat<f64>, f64), BenchError> {
    let (n, cols) = (r.nrows(), r.ncols());
    let scale: Vec<f64> = (0..cols)
        .map(|j| {
            (0..n)
                .map(|i| r[(i, j)].abs())
                .fold(0.0, f64::max)
                .max(f64::MIN_POSITIVE)
        })
        .collect();
    let mut d = Mat::<f32>::from_fn(n, cols, |i, j| (r[(i, j)] / scale[j]) as f32);
    let t = Instant::now();
    factor.solve_in_place(d.as_mut())?;
    let seconds = t.elapsed().as_secs_f64();
    Ok((
        Mat::from_fn(n, cols, |i, j| f64::from(d[(i, j)]) * scale[j]),
        seconds,
    ))
}

/// GMRES(`restart`) on A x = b with right preconditioning by the f32 factor (x = F⁻¹ y,
/// Arnoldi on A F⁻¹ in f64, modified Gram-Schmidt, Givens rotations): the iterations until
/// ‖b − A x‖ ≤ `tol`·‖b‖, `None` if not within `max_iter`. Returns the f32 solve seconds too.
fn gmres_f32(
    a: &Shifted<'_>,
    factor: &fe_eigen::ShiftedFactor<'_, f32>,
    b: &[f64],
    tol: f64,
    restart: usize,
    max_iter: usize,
) -> Result<(Option<usize>, f64), BenchError> {
    let n = b.len();
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let b_norm = norm(b);
    let mut solve_seconds = f64::INFINITY;
    let mut precondition = |v: &[f64]| -> Result<Vec<f64>, BenchError> {
        let (z, secs) = solve_f32_scaled(factor, &Mat::from_fn(n, 1, |i, _| v[i]))?;
        solve_seconds = solve_seconds.min(secs);
        Ok((0..n).map(|i| z[(i, 0)]).collect())
    };
    let mut x = vec![0.0; n];
    let mut ax = vec![0.0; n];
    let mut iterations = 0;
    while iterations < max_iter {
        a.mul_slice(&x, &mut ax)?;
        let r: Vec<f64> = b.iter().zip(&ax).map(|(b, a)| b - a).collect();
        let beta = norm(&r);
        if beta <= tol * b_norm {
            return Ok((Some(iterations), solve_seconds));
        }
        let mut basis: Vec<Vec<f64>> = vec![r.iter().map(|v| v / beta).collect()];
        let mut z_basis: Vec<Vec<f64>> = Vec::new();
        let mut h: Vec<Vec<f64>> = Vec::new();
        let (mut cs, mut sn): (Vec<f64>, Vec<f64>) = (Vec::new(), Vec::new());
        let mut g = vec![beta];
        for k in 0..restart {
            iterations += 1;
            let z = precondition(&basis[k])?;
            let mut w = vec![0.0; n];
            a.mul_slice(&z, &mut w)?;
            z_basis.push(z);
            let mut col = vec![0.0; k + 2];
            for (i, v) in basis.iter().enumerate() {
                let d: f64 = w.iter().zip(v).map(|(a, b)| a * b).sum();
                col[i] = d;
                for (wi, vi) in w.iter_mut().zip(v) {
                    *wi -= d * vi;
                }
            }
            col[k + 1] = norm(&w);
            for i in 0..k {
                let t = cs[i] * col[i] + sn[i] * col[i + 1];
                col[i + 1] = -sn[i] * col[i] + cs[i] * col[i + 1];
                col[i] = t;
            }
            let rho = col[k].hypot(col[k + 1]);
            let (c, s) = (col[k] / rho, col[k + 1] / rho);
            cs.push(c);
            sn.push(s);
            col[k] = rho;
            let next = -s * g[k];
            g[k] *= c;
            g.push(next);
            let sub = col[k + 1];
            col[k + 1] = 0.0;
            h.push(col);
            basis.push(w.iter().map(|v| v / sub.max(f64::MIN_POSITIVE)).collect());
            if g[k + 1].abs() <= tol * b_norm || iterations >= max_iter {
                break;
            }
        }
        // x += Z y, H y = g (upper triangular).
        let m = h.len();
        let mut y = vec![0.0; m];
        for i in (0..m).rev() {
            let mut t = g[i];
            for j in i + 1..m {
                t -= h[j][i] * y[j];
            }
            y[i] = t / h[i][i];
        }
        for (yj, z) in y.iter().zip(&z_basis) {
            for (xi, zi) in x.iter_mut().zip(z) {
                *xi += yj * zi;
            }
        }
    }
    a.mul_slice(&x, &mut ax)?;
    let r: f64 = norm(&b.iter().zip(&ax).map(|(b, a)| b - a).collect::<Vec<_>>());
    Ok(((r <= tol * b_norm).then_some(iterations), solve_seconds))
}

/// Measures the refinement on `model`'s pencil at Ω and shift σ (rad²/s²; 0 = the Lanczos
/// shift rotorfe uses) with `rhs` right-hand sides and at most `max_steps` steps.
pub fn measure(
    model: &BladeFeModel,
    omega: f64,
    sigma: f64,
    rhs: usize,
    max_steps: usize,
) -> Result<RefinementCase, BenchError> {
    let (pencil, _state) = model.pencil_at(omega)?;
    let a = Shifted {
        k: pencil.k(),
        m: pencil.m(),
        sigma,
    };
    let symbolic = model.symbolic();
    let n = pencil.n();
    // B = M V, V random in [-0.5, 0.5).
    let mut seed = 0x5EED_u64;
    let mut b = Mat::<f64>::zeros(n, rhs);
    let mut v = vec![0.0; n];
    let mut mv = vec![0.0; n];
    for j in 0..rhs {
        for x in v.iter_mut() {
            *x = splitmix(&mut seed);
        }
        pencil.m().mul_slice(&v, &mut mv)?;
        for i in 0..n {
            b[(i, j)] = mv[i];
        }
    }

    let t = Instant::now();
    let f64_factor = symbolic.factorize(&pencil, sigma)?;
    let factor_f64_seconds = t.elapsed().as_secs_f64();
    let factor_f64_bytes = f64_factor.factor_bytes();
    let mut x = b.clone();
    let t = Instant::now();
    f64_factor.solve_in_place(x.as_mut())?;
    let solve_f64_seconds = t.elapsed().as_secs_f64();
    drop(f64_factor);
    let t = Instant::now();
    let r = residual(&a, &b, &x)?;
    let matvec_seconds = t.elapsed().as_secs_f64();
    let f64_residual = max_relative(&r, &b);

    let t = Instant::now();
    let f32_factor = symbolic.factorize_as::<f32>(&pencil, sigma)?;
    let factor_f32_seconds = t.elapsed().as_secs_f64();
    let factor_f32_bytes = f32_factor.factor_bytes();
    let target = (10.0 * f64_residual).max(1e-14);
    let mut x = Mat::<f64>::zeros(n, rhs);
    let mut r = b.clone();
    let mut residuals = Vec::new();
    let mut solve_f32_seconds = f64::INFINITY;
    let mut steps_to = None;
    for step in 1..=max_steps {
        let (d, secs) = solve_f32_scaled(&f32_factor, &r)?;
        solve_f32_seconds = solve_f32_seconds.min(secs);
        x += &d;
        r = residual(&a, &b, &x)?;
        let rel = max_relative(&r, &b);
        residuals.push(rel);
        if !rel.is_finite() {
            break;
        }
        if rel <= target {
            steps_to = Some(step);
            break;
        }
    }
    let mut gmres_iterations = Vec::with_capacity(rhs);
    let mut solve_f32_single_seconds = f64::INFINITY;
    for j in 0..rhs {
        let bj: Vec<f64> = (0..n).map(|i| b[(i, j)]).collect();
        let (it, secs) = gmres_f32(&a, &f32_factor, &bj, target, 30, max_steps)?;
        gmres_iterations.push(it);
        solve_f32_single_seconds = solve_f32_single_seconds.min(secs);
    }
    let converging: Vec<f64> = residuals
        .windows(2)
        .map(|w| w[1] / w[0])
        .filter(|q| q.is_finite() && *q > 0.0)
        .collect();
    let contraction = (!converging.is_empty())
        .then(|| (converging.iter().map(|q| q.ln()).sum::<f64>() / converging.len() as f64).exp());
    Ok(RefinementCase {
        omega_rad_s: omega,
        sigma,
        dofs: n,
        rhs,
        factor_f64_seconds,
        factor_f32_seconds,
        factor_f64_bytes,
        factor_f32_bytes,
        solve_f64_seconds,
        solve_f32_seconds,
        matvec_seconds,
        f64_residual,
        refinement_residuals: residuals,
        steps_to_f64_accuracy: steps_to,
        contraction,
        gmres_iterations,
        solve_f32_single_seconds,
    })
}

/// The Bo 105 model of the peer runs on `mesh` (C3D8I).
pub fn model(mesh: MeshChoice) -> Result<BladeFeModel, BenchError> {
    let (blade, spec) = crate::solve::peer_blade(mesh, "c3d8i")?;
    Ok(BladeFeModel::build(&blade, &spec)?)
}

/// The markdown table of the cases of one mesh.
pub fn markdown(mesh: &str, cases: &[RefinementCase]) -> String {
    let mut s = format!(
        "| mesh | Ω (rad/s) | σ | DOFs | LDLᵀ f64 / f32 (s) | factor f64 / f32 (GiB) | block solve f64 / f32 (s, {} rhs) | A·X (s) | f64 residual | f32 + refinement: residual per step | steps to f64 accuracy | contraction | refined solve / f64 solve | f32-preconditioned GMRES: iterations per rhs | GMRES block / f64 block solve |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
        cases.first().map_or(0, |c| c.rhs)
    );
    let gib = |b: usize| b as f64 / (1u64 << 30) as f64;
    for c in cases {
        let steps: Vec<String> = c
            .refinement_residuals
            .iter()
            .map(|r| format!("{r:.1e}"))
            .collect();
        s.push_str(&format!(
            "| {mesh} | {} | {:.3e} | {} | {:.2} / {:.2} | {:.3} / {:.3} | {:.3} / {:.3} | {:.3} | {:.1e} | {} | {} | {} | {} | {} | {} |\n",
            c.omega_rad_s,
            c.sigma,
            c.dofs,
            c.factor_f64_seconds,
            c.factor_f32_seconds,
            gib(c.factor_f64_bytes),
            gib(c.factor_f32_bytes),
            c.solve_f64_seconds,
            c.solve_f32_seconds,
            c.matvec_seconds,
            c.f64_residual,
            steps.join(", "),
            c.steps_to_f64_accuracy
                .map_or_else(|| "not reached".into(), |k| k.to_string()),
            c.contraction
                .map_or_else(|| "-".into(), |q| format!("{q:.2e}")),
            c.refined_solve_seconds()
                .map_or_else(|| "-".into(), |t| format!("{:.1}×", t / c.solve_f64_seconds)),
            c.gmres_iterations
                .iter()
                .map(|k| k.map_or_else(|| "—".into(), |k| k.to_string()))
                .collect::<Vec<_>>()
                .join(", "),
            c.gmres_block_seconds()
                .map_or_else(|| "-".into(), |t| format!("{:.1}×", t / c.solve_f64_seconds)),
        ));
    }
    s
}
