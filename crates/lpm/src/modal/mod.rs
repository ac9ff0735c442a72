//! Undamped modes: the generalized symmetric eigenproblem `K Q = ω² M Q` (paper eq 4).
//!
//! [`solve_model`] solves an assembled model from its springs, exact at any stiffness ratio and
//! with the rigid-body modes found from the topology ([`springs`]). [`solve`] below is the
//! general dense path for given matrices `M`, `K`:
//!
//! `M = L Lᵀ` (Cholesky, M symmetric positive definite; diagonal in the planar model but not
//! assumed so), then the standard symmetric problem `A = L⁻¹ K L⁻ᵀ`, `A U = U Λ`, `Q = L⁻ᵀ U`.
//! `Q` is mass-normalized (`Qᵀ M Q = I`) because `U` is orthonormal.
//!
//! K is only positive semi-definite (the back-to-back loop has a free rigid rotation), so rounding
//! leaves eigenvalues of order `ε·λ_max` of either sign for rigid modes. Every eigenvalue with
//! `λ < tol · λ_max` (including negative ones) is set to exactly 0, giving 0 Hz rather than NaN or
//! noise. A genuinely negative eigenvalue larger than that means K is not semi-definite (bad
//! input) and is reported as an error.

mod jacobi;
pub mod springs;

pub use springs::solve_model;

use crate::error::LpmError;
use faer::{Mat, Side};
use std::f64::consts::PI;

/// Modal solution: eigenvalues ω² (rad²/s²), frequencies (Hz), mass-normalized shapes.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    pub omega2: Vec<f64>,
    pub frequencies_hz: Vec<f64>,
    /// `shapes[i][dof]`: mode i, mass-normalized, sign fixed so that the largest-magnitude
    /// component is positive (first such component on ties).
    pub shapes: Vec<Vec<f64>>,
}

/// Solve `K Q = ω² M Q`, the free undamped `M ẍ + K x = 0` (Paper eqs 3–4); eigenvalues below
/// `zero_tol_rel · λ_max` become 0.
///
/// A matrices-only path, kept as an independent reference for the tests: its rigid-mode cut is
/// not scale-invariant (a stiffness ratio beyond about `1 / zero_tol_rel` turns a genuine mode
/// into a rigid one). An LPM model goes through [`solve_model`], which needs no tolerance and
/// names the gear or spring at fault. Errors: non-square or mismatched matrices, a non-finite
/// entry (named by matrix, row, column and value), M not positive definite, K not semi-definite.
pub fn solve(m: &Mat<f64>, k: &Mat<f64>, zero_tol_rel: f64) -> Result<Modes, LpmError> {
    let n = m.nrows();
    if m.ncols() != n || k.nrows() != n || k.ncols() != n || n == 0 {
        return Err(LpmError::Numeric(format!(
            "M ({}×{}) and K ({}×{}) must be square, same size, non-empty",
            m.nrows(),
            m.ncols(),
            k.nrows(),
            k.ncols()
        )));
    }
    if !(zero_tol_rel.is_finite() && (0.0..1.0).contains(&zero_tol_rel)) {
        return Err(LpmError::Numeric(format!(
            "zero_tol_rel = {zero_tol_rel}: expected a finite fraction in [0, 1)"
        )));
    }
    for (name, a) in [("M", m), ("K", k)] {
        for j in 0..n {
            for i in 0..n {
                let v = a[(i, j)];
                if !v.is_finite() {
                    return Err(LpmError::Numeric(format!(
                        "{name}[{i}, {j}] = {v}: every entry of the mass and stiffness matrices \
                         must be finite (a model's springs and gears are named by solve_model)"
                    )));
                }
            }
        }
    }
    let llt = m
        .llt(Side::Lower)
        .map_err(|e| LpmError::Numeric(format!("mass matrix is not positive definite: {e:?}")))?;
    let l = llt.L();
    // Y = L⁻¹ K, then A = L⁻¹ Yᵀ = L⁻¹ K L⁻ᵀ (K symmetric).
    let y = forward_solve(l, k);
    let yt = y.transpose().to_owned();
    let mut a = forward_solve(l, &yt);
    for i in 0..n {
        for j in 0..i {
            let s = 0.5 * (a[(i, j)] + a[(j, i)]);
            a[(i, j)] = s;
            a[(j, i)] = s;
        }
    }
    let evd = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| LpmError::Numeric(format!("eigensolver: {e:?}")))?;
    let s = evd.S();
    let u = evd.U();
    let lam_max = (0..n).map(|i| s[i].abs()).fold(0.0_f64, f64::max);
    let tol = zero_tol_rel * lam_max;
    let q = backward_solve_transposed(l, u);
    let mut order: Vec<usize> = (0..n).collect();
    let lam: Vec<f64> = (0..n).map(|i| s[i]).collect();
    order.sort_by(|&a, &b| lam[a].total_cmp(&lam[b]));
    let mut modes = Modes {
        omega2: Vec::new(),
        frequencies_hz: Vec::new(),
        shapes: Vec::new(),
    };
    for &c in &order {
        let mut w2 = lam[c];
        if w2 < tol {
            if w2 < -1e3 * tol.max(f64::MIN_POSITIVE) {
                return Err(LpmError::Numeric(format!(
                    "negative eigenvalue {w2:e} (stiffness matrix not semi-definite)"
                )));
            }
            w2 = 0.0;
        }
        let mut shape: Vec<f64> = (0..n).map(|r| q[(r, c)]).collect();
        fix_sign(&mut shape);
        modes.omega2.push(w2);
        modes.frequencies_hz.push(w2.sqrt() / (2.0 * PI));
        modes.shapes.push(shape);
    }
    Ok(modes)
}

/// Make the largest-magnitude component positive (the first one within 1e-9 relative on ties).
pub fn fix_sign(shape: &mut [f64]) {
    let amax = shape.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    if let Some(&pivot) = shape.iter().find(|x| x.abs() >= amax * (1.0 - 1e-9)) {
        if pivot < 0.0 {
            shape.iter_mut().for_each(|x| *x = -*x);
        }
    }
}

/// `L⁻¹ B` for lower-triangular `L`.
fn forward_solve(l: faer::MatRef<'_, f64>, b: &Mat<f64>) -> Mat<f64> {
    let n = l.nrows();
    let mut x = b.clone();
    for c in 0..b.ncols() {
        for i in 0..n {
            let mut s = x[(i, c)];
            for j in 0..i {
                s -= l[(i, j)] * x[(j, c)];
            }
            x[(i, c)] = s / l[(i, i)];
        }
    }
    x
}

/// `L⁻ᵀ B` for lower-triangular `L`.
fn backward_solve_transposed(l: faer::MatRef<'_, f64>, b: faer::MatRef<'_, f64>) -> Mat<f64> {
    let n = l.nrows();
    let mut x = b.to_owned();
    for c in 0..b.ncols() {
        for i in (0..n).rev() {
            let mut s = x[(i, c)];
            for j in i + 1..n {
                s -= l[(j, i)] * x[(j, c)];
            }
            x[(i, c)] = s / l[(i, i)];
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    fn diag(v: &[f64]) -> Mat<f64> {
        Mat::from_fn(v.len(), v.len(), |i, j| if i == j { v[i] } else { 0.0 })
    }

    #[test]
    fn non_finite_entry_is_named_by_matrix_row_column_and_value() {
        let mut k = diag(&[1.0, 2.0]);
        k[(1, 0)] = f64::NAN;
        let e = solve(&diag(&[1.0, 1.0]), &k, 1e-9).unwrap_err().to_string();
        assert!(e.contains("K[1, 0] = NaN"), "{e}");
        let e = solve(&diag(&[1.0, f64::INFINITY]), &diag(&[1.0, 2.0]), 1e-9)
            .unwrap_err()
            .to_string();
        assert!(e.contains("M[1, 1] = inf"), "{e}");
    }

    #[test]
    fn tolerance_outside_0_1_is_refused() {
        for tol in [f64::NAN, -1e-9, 1.0, f64::INFINITY] {
            let e = solve(&diag(&[1.0]), &diag(&[1.0]), tol)
                .unwrap_err()
                .to_string();
            assert!(e.contains("zero_tol_rel"), "{tol}: {e}");
        }
    }
}
