//! Model updating: fit chosen stiffness parameters to measured frequencies by damped least
//! squares (Levenberg–Marquardt) with the analytic sensitivities of [`crate::sensitivity`].
//!
//! - Unknowns `θ_j = ln p_j` (keeps stiffnesses positive, makes the Jacobian dimensionless).
//! - Residuals `r_i = (f_model,i − f_meas,i) / f_meas,i` for every measured mode with f > 0
//!   (relative: a frequency measurement error scales with the frequency / FFT resolution).
//! - Jacobian `J_ij = (∂f_i/∂p_j) p_j / f_meas,i`.
//! - Step `(JᵀJ + μ diag JᵀJ) δ = −Jᵀ r`, μ adapted (÷3 on success, ×4 on failure).
//! - Pairing: `Order` pairs the i-th measured with the i-th model mode; `Mac` pairs each measured
//!   mode with the model mode whose shape best matches (mass-weighted MAC) the *initial* model's
//!   mode of the same order, so modes that swap order while the parameters move stay tracked (no
//!   measured shapes are needed).
//! - Uncertainty: `cov θ = s² (JᵀJ)⁻¹` at the solution, `s² = Σr²/(m − n)` if m > n, otherwise
//!   `sigma_rel²` given by the caller; `σ(p_j)/p_j ≈ sqrt(cov_jj)`. A singular `JᵀJ` (more
//!   parameters than independent data, or parameters the data cannot separate) gives
//!   `rel_std = ∞` (`null` in JSON): those parameters are not identifiable.

use crate::error::LpmError;
use crate::modal::{solve_model, Modes};
use crate::model::Model;
use crate::sensitivity::frequency_sensitivities;
use serde::Serialize;

/// Residuals, Jacobian, pairing and modes at one parameter point.
type Eval = (Vec<f64>, Vec<Vec<f64>>, Vec<usize>, Modes);

/// Mode pairing rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pairing {
    Order,
    Mac,
}

/// One fitted parameter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FittedParam {
    pub name: String,
    pub initial: f64,
    pub fitted: f64,
    pub ratio: f64,
    pub rel_std: f64,
}

/// One measured mode after the fit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Residual {
    pub measured_mode: usize,
    pub model_mode: usize,
    pub measured_hz: f64,
    pub initial_hz: f64,
    pub fitted_hz: f64,
    pub residual_rel: f64,
}

/// Calibration outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Calibration {
    pub params: Vec<FittedParam>,
    pub residuals: Vec<Residual>,
    pub rms_rel_initial: f64,
    pub rms_rel_fitted: f64,
    pub iterations: usize,
    pub sigma_rel_used: f64,
}

/// Mass-weighted MAC of two shapes (diagonal of M given as `mdiag`-free full matrix products).
fn mac(model: &Model, a: &[f64], b: &[f64]) -> f64 {
    let m = model.mass_matrix();
    let n = a.len();
    let dot = |x: &[f64], y: &[f64]| -> f64 {
        (0..n)
            .map(|i| (0..n).map(|j| x[i] * m[(i, j)] * y[j]).sum::<f64>())
            .sum()
    };
    let ab = dot(a, b);
    ab * ab / (dot(a, a) * dot(b, b))
}

/// Model mode index paired with each measured mode index.
fn pair(
    model: &Model,
    modes: &Modes,
    reference: &Modes,
    measured: &[usize],
    how: Pairing,
) -> Vec<usize> {
    match how {
        Pairing::Order => measured.to_vec(),
        Pairing::Mac => {
            let mut used = vec![false; modes.shapes.len()];
            measured
                .iter()
                .map(|&i| {
                    let mut best = (0, -1.0);
                    for (j, s) in modes.shapes.iter().enumerate() {
                        if used[j] || modes.frequencies_hz[j] <= 0.0 {
                            continue;
                        }
                        let v = mac(model, &reference.shapes[i], s);
                        if v > best.1 {
                            best = (j, v);
                        }
                    }
                    used[best.0] = true;
                    best.0
                })
                .collect()
        }
    }
}

/// Solve a small SPD / general system by Gaussian elimination with partial pivoting.
fn solve_small(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    let scale = a.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if a[p][c].is_nan() || a[p][c].abs() <= 1e-12 * scale {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        let (top, rest) = a.split_at_mut(c + 1);
        let pivot_row = &top[c];
        for (k, row) in rest.iter_mut().enumerate() {
            let f = row[c] / pivot_row[c];
            for (x, &y) in row[c..].iter_mut().zip(&pivot_row[c..]) {
                *x -= f * y;
            }
            b[c + 1 + k] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    Some(x)
}

/// Fit `params` of `model` to `measured_hz` (one entry per model mode in order, 0 for rigid modes
/// or modes to ignore). `sigma_rel` is used for the uncertainty when there are no spare residuals.
pub fn calibrate(
    model: &Model,
    params: &[String],
    measured_hz: &[f64],
    pairing: Pairing,
    sigma_rel: f64,
) -> Result<Calibration, LpmError> {
    let names = model.param_names();
    let cols: Vec<usize> = params
        .iter()
        .map(|p| {
            names.iter().position(|n| n == p).ok_or_else(|| {
                LpmError::Numeric(format!(
                    "unknown parameter `{p}` (known: {})",
                    names.join(", ")
                ))
            })
        })
        .collect::<Result<_, _>>()?;
    for (i, p) in params.iter().enumerate() {
        if params[..i].contains(p) {
            return Err(LpmError::Numeric(format!("parameter `{p}` is given twice")));
        }
    }
    let initial = solve_model(model)?;
    if measured_hz.len() > initial.frequencies_hz.len() {
        return Err(LpmError::Numeric(format!(
            "{} measured frequencies for a model with {} modes",
            measured_hz.len(),
            initial.frequencies_hz.len()
        )));
    }
    let measured: Vec<usize> = (0..measured_hz.len())
        .filter(|&i| measured_hz[i] > 0.0)
        .collect();
    if let Some((i, f)) = measured_hz
        .iter()
        .enumerate()
        .find(|(_, f)| !(f.is_finite() && **f >= 0.0))
    {
        return Err(LpmError::Request(format!(
            "measured frequency {i} is {f} Hz: expected finite and ≥ 0 (0 = not measured)"
        )));
    }
    if pairing == Pairing::Order {
        // Pairing by order puts the i-th measured frequency on the i-th mode: an unsorted list
        // would fit modes to the wrong measurements.
        if let Some(w) = measured
            .windows(2)
            .find(|w| measured_hz[w[1]] < measured_hz[w[0]])
        {
            return Err(LpmError::Request(format!(
                "measured frequencies not ascending: entry {} ({} Hz) after entry {} ({} Hz); \
                 pairing by order needs them sorted (or pair by MAC)",
                w[1], measured_hz[w[1]], w[0], measured_hz[w[0]]
            )));
        }
    }
    if measured.is_empty() || cols.is_empty() {
        return Err(LpmError::Numeric(
            "nothing to fit: need parameters and positive measured frequencies".into(),
        ));
    }
    let eval = |m: &Model| -> Result<Eval, LpmError> {
        let modes = solve_model(m)?;
        let pairs = pair(m, &modes, &initial, &measured, pairing);
        let sens = frequency_sensitivities(m, &modes);
        let r = measured
            .iter()
            .zip(&pairs)
            .map(|(&i, &j)| (modes.frequencies_hz[j] - measured_hz[i]) / measured_hz[i])
            .collect();
        let jac = measured
            .iter()
            .zip(&pairs)
            .map(|(&i, &j)| {
                cols.iter()
                    .map(|&c| sens[j][c] * m.param(&names[c]).unwrap_or(0.0) / measured_hz[i])
                    .collect()
            })
            .collect();
        Ok((r, jac, pairs, modes))
    };
    let cost = |r: &[f64]| r.iter().map(|x| x * x).sum::<f64>();
    let mut cur = model.clone();
    let (mut r, mut jac, mut pairs, mut modes) = eval(&cur)?;
    let rms0 = (cost(&r) / r.len() as f64).sqrt();
    let initial_pairs = pairs.clone();
    let mut mu = 1e-3;
    let mut iterations = 0;
    let n = cols.len();
    for it in 0..200 {
        iterations = it + 1;
        let jtj = normal_matrix(&jac, n);
        let jtr: Vec<f64> = (0..n)
            .map(|a| jac.iter().zip(&r).map(|(row, ri)| row[a] * ri).sum())
            .collect();
        let mut improved = false;
        for _ in 0..30 {
            let mut a = jtj.clone();
            for (k, row) in a.iter_mut().enumerate() {
                row[k] += mu * jtj[k][k].max(1e-12);
            }
            let Some(delta) = solve_small(a, jtr.iter().map(|x| -x).collect()) else {
                break;
            };
            let mut trial = cur.clone();
            for (k, &c) in cols.iter().enumerate() {
                let p = cur.param(&names[c]).unwrap_or(1.0);
                trial.set_param(&names[c], p * delta[k].clamp(-2.0, 2.0).exp());
            }
            let t = eval(&trial)?;
            if cost(&t.0) < cost(&r) {
                let step = delta.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
                cur = trial;
                (r, jac, pairs, modes) = t;
                mu = (mu / 3.0).max(1e-12);
                improved = step > 1e-12;
                break;
            }
            mu *= 4.0;
        }
        if !improved {
            break;
        }
    }
    let m_res = r.len();
    let s2 = if m_res > n {
        cost(&r) / (m_res - n) as f64
    } else {
        sigma_rel * sigma_rel
    };
    let jtj = normal_matrix(&jac, n);
    let mut rel_std = vec![f64::INFINITY; n];
    for (k, s) in rel_std.iter_mut().enumerate() {
        let mut e = vec![0.0; n];
        e[k] = 1.0;
        if let Some(col) = solve_small(jtj.clone(), e) {
            if col[k] > 0.0 && col[k].is_finite() {
                *s = (s2 * col[k]).sqrt();
            }
        }
    }
    let params_out = cols
        .iter()
        .enumerate()
        .map(|(k, &c)| {
            let (a, b) = (
                model.param(&names[c]).unwrap_or(0.0),
                cur.param(&names[c]).unwrap_or(0.0),
            );
            FittedParam {
                name: names[c].clone(),
                initial: a,
                fitted: b,
                ratio: b / a,
                rel_std: rel_std[k],
            }
        })
        .collect();
    let residuals = measured
        .iter()
        .enumerate()
        .map(|(k, &i)| Residual {
            measured_mode: i + 1,
            model_mode: pairs[k] + 1,
            measured_hz: measured_hz[i],
            initial_hz: initial.frequencies_hz[initial_pairs[k]],
            fitted_hz: modes.frequencies_hz[pairs[k]],
            residual_rel: r[k],
        })
        .collect();
    Ok(Calibration {
        params: params_out,
        residuals,
        rms_rel_initial: rms0,
        rms_rel_fitted: (cost(&r) / m_res as f64).sqrt(),
        iterations,
        sigma_rel_used: s2.sqrt(),
    })
}

/// The normal matrix JᵀJ of a Jacobian given by rows, `n` columns.
fn normal_matrix(jac: &[Vec<f64>], n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|a| {
            (0..n)
                .map(|b| jac.iter().map(|row| row[a] * row[b]).sum())
                .collect()
        })
        .collect()
}
