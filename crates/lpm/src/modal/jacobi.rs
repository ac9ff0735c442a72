//! One-sided (Hestenes) Jacobi orthogonalization of a matrix's columns: `G V = W` with `V`
//! orthogonal and the columns of `W` mutually orthogonal, so that their norms are the singular
//! values of `G` and the normalized non-zero columns its left singular vectors.
//!
//! Chosen over a bidiagonalizing SVD or an eigensolver on `G Gᵀ` because it computes each
//! singular value to high *relative* accuracy when `G` is a well-conditioned matrix with scaled
//! columns (Demmel & Veselić, "Jacobi's method is more accurate than QR", SIAM J. Matrix Anal.
//! Appl. 13 (1992) §4): the LPM's `G = M^{-1/2} Dᵀ diag(√k)` has one column per spring scaled by
//! √k, so a mode carried by a 1 N/m spring is as accurate beside a 1e16 N/m one as alone.

use crate::error::LpmError;
use faer::Mat;

/// Sweeps before giving up; a few are enough for the LPM's 12 × 12 (quadratic convergence).
const MAX_SWEEPS: usize = 60;

/// Orthogonalizes the columns of `g` in place (a column pair counts as orthogonal when
/// `|gᵢ·gⱼ| ≤ n ε ‖gᵢ‖ ‖gⱼ‖`). Returns the column norms.
pub fn orthogonalize_columns(g: &mut Mat<f64>) -> Result<Vec<f64>, LpmError> {
    let (rows, cols) = (g.nrows(), g.ncols());
    let tol = (rows.max(cols) as f64) * f64::EPSILON;
    for _ in 0..MAX_SWEEPS {
        let mut rotated = false;
        for j in 0..cols {
            for k in j + 1..cols {
                let (mut a, mut b, mut c) = (0.0, 0.0, 0.0);
                for r in 0..rows {
                    a += g[(r, j)] * g[(r, j)];
                    b += g[(r, k)] * g[(r, k)];
                    c += g[(r, j)] * g[(r, k)];
                }
                if c == 0.0 || c.abs() <= tol * (a * b).sqrt() {
                    continue;
                }
                rotated = true;
                // The rotation that zeroes the pair's inner product (Golub & Van Loan §8.5).
                let zeta = (b - a) / (2.0 * c);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let t = if zeta == 0.0 { 1.0 } else { t };
                let cs = 1.0 / (1.0 + t * t).sqrt();
                let sn = cs * t;
                for r in 0..rows {
                    let (x, y) = (g[(r, j)], g[(r, k)]);
                    g[(r, j)] = cs * x - sn * y;
                    g[(r, k)] = sn * x + cs * y;
                }
            }
        }
        if !rotated {
            return Ok((0..cols)
                .map(|c| (0..rows).map(|r| g[(r, c)] * g[(r, c)]).sum::<f64>().sqrt())
                .collect());
        }
    }
    Err(LpmError::Numeric(format!(
        "the one-sided Jacobi iteration did not converge in {MAX_SWEEPS} sweeps on a {rows}×{cols} \
         matrix"
    )))
}

#[cfg(test)]
mod tests {
    use super::orthogonalize_columns;
    use faer::Mat;

    #[test]
    fn singular_values_of_a_graded_matrix_to_relative_accuracy() {
        // G = B diag(1, 1e-8): B = [[2, 1], [1, 3]] (σ(B) = (5 ± √5)/2), the second column
        // scaled. σ(G)² are the eigenvalues of Gᵀ G = [[5, 5e-8], [5e-8, 1e-15]]: their
        // product det(G)² = 25e-16 and sum 5 + 1e-15, so σ_min = 5e-8 / √(5 + 1e-15).
        let mut g = Mat::from_fn(2, 2, |i, j| {
            let b = [[2.0, 1.0], [1.0, 3.0]][i][j];
            b * [1.0, 1e-8][j]
        });
        let mut s = orthogonalize_columns(&mut g).unwrap();
        s.sort_by(f64::total_cmp);
        let small = 5e-8 / (5.0f64 + 1e-15).sqrt();
        assert!((s[0] / small - 1.0).abs() < 1e-14, "{s:?}");
        assert!((s[1] / 5.0f64.sqrt() - 1.0).abs() < 1e-14, "{s:?}");
        let dot: f64 = (0..2).map(|r| g[(r, 0)] * g[(r, 1)]).sum();
        assert!(dot.abs() < 1e-15 * s[0] * s[1]);
    }

    #[test]
    fn a_dependent_column_becomes_zero() {
        let mut g = Mat::from_fn(2, 3, |i, j| [[1.0, 2.0, 3.0], [1.0, 2.0, 3.0]][i][j]);
        let mut s = orthogonalize_columns(&mut g).unwrap();
        s.sort_by(f64::total_cmp);
        assert!(s[0] < 1e-14 && s[1] < 1e-14, "{s:?}");
        assert!((s[2] - 28.0f64.sqrt()).abs() < 1e-13, "{s:?}");
    }
}
