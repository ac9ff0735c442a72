//! Modal assurance criterion: which mode of one model is which mode of another.
//!
//! Two models of the same rig with different stiffnesses (the paper's and the FE's) order their
//! modes differently, so comparing "mode 5" with "mode 5" compares different motions. The MAC
//! compares shapes instead (Allemang & Brown 1982, *Proc. 1st IMAC*, 110–116; Allemang 2003,
//! *Sound & Vibration* 37(8), 14–23, eq 1), here in its mass-weighted form, since both models
//! share one mass matrix M:
//!
//! ```text
//! MAC(φ_a, φ_b) = (φ_aᵀ M φ_b)² / ((φ_aᵀ M φ_a) (φ_bᵀ M φ_b))   ∈ [0, 1]
//! ```
//!
//! It is 1 for the same shape (any scale or sign) and 0 for M-orthogonal shapes, so the modes
//! of one model give the identity MAC matrix against themselves.
//!
//! Pairing ([`pair_modes`]): the largest MAC of the whole matrix pairs its two modes, both are
//! removed, and so on (greedy assignment on descending MAC, unique in both directions). Pairs
//! below `threshold` are left unpaired: the motion has no counterpart in the other model.
//!
//! [`UNAMBIGUOUS`] = ½: when the modes of `a` are all n M-orthonormal modes of the model, they
//! are a basis, and for any shape b the MACs against them sum to 1 (Parseval in the M inner
//! product: Σᵢ (φᵢᵀMb)² = bᵀMb). So at most one mode of `a` can exceed ½ with a given b: above
//! ½ a pairing is unique whatever the assignment rule.

use crate::error::LpmError;
use crate::modal::Modes;
use faer::Mat;

/// The MAC above which a pairing is unique (see the module doc).
pub const UNAMBIGUOUS: f64 = 0.5;

/// Mass-weighted MAC of two shapes (Allemang 2003 eq 1). Errors on a length that is not M's size or
/// a shape of zero M-norm (the MAC is then undefined, not 0).
pub fn mac(a: &[f64], b: &[f64], m: &Mat<f64>) -> Result<f64, LpmError> {
    let n = m.nrows();
    if a.len() != n || b.len() != n || m.ncols() != n {
        return Err(LpmError::Numeric(format!(
            "MAC: shapes of {} and {} entries against a {}×{} mass matrix",
            a.len(),
            b.len(),
            m.nrows(),
            m.ncols()
        )));
    }
    let inner = |x: &[f64], y: &[f64]| -> f64 {
        (0..n)
            .map(|i| x[i] * (0..n).map(|j| m[(i, j)] * y[j]).sum::<f64>())
            .sum()
    };
    let (ab, aa, bb) = (inner(a, b), inner(a, a), inner(b, b));
    if !(aa > 0.0 && bb > 0.0) {
        return Err(LpmError::Numeric(format!(
            "MAC: a shape has zero mass norm (φᵀMφ = {aa:e} and {bb:e})"
        )));
    }
    Ok((ab * ab / (aa * bb)).clamp(0.0, 1.0))
}

/// `macs[i][j]` = MAC of mode i of `a` with mode j of `b`.
pub fn mac_matrix(a: &Modes, b: &Modes, m: &Mat<f64>) -> Result<Vec<Vec<f64>>, LpmError> {
    a.shapes
        .iter()
        .map(|x| b.shapes.iter().map(|y| mac(x, y, m)).collect())
        .collect()
}

/// For each mode j of `b`: the mode of `a` with the same shape and their MAC, `None` when no
/// pair reaches `threshold` (see the module doc for the assignment).
pub fn pair_modes(
    a: &Modes,
    b: &Modes,
    m: &Mat<f64>,
    threshold: f64,
) -> Result<Vec<Option<(usize, f64)>>, LpmError> {
    let macs = mac_matrix(a, b, m)?;
    let mut cells: Vec<(usize, usize, f64)> = macs
        .iter()
        .enumerate()
        .flat_map(|(i, row)| row.iter().enumerate().map(move |(j, &v)| (i, j, v)))
        .filter(|c| c.2 >= threshold)
        .collect();
    // Descending MAC; ties by index so that the result does not depend on the sort.
    cells.sort_by(|x, y| y.2.total_cmp(&x.2).then(x.0.cmp(&y.0)).then(x.1.cmp(&y.1)));
    let mut used_a = vec![false; a.shapes.len()];
    let mut out = vec![None; b.shapes.len()];
    for (i, j, v) in cells {
        if !used_a[i] && out[j].is_none() {
            used_a[i] = true;
            out[j] = Some((i, v));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::modal::solve;

    fn diag(v: &[f64]) -> Mat<f64> {
        Mat::from_fn(v.len(), v.len(), |i, j| if i == j { v[i] } else { 0.0 })
    }

    /// Hand values: with M = I, [1, 0] against [1, 1] is cos²45° = 1/2; the mass weighting
    /// changes it to (m₁)² / (m₁ (m₁ + m₂)) = 1/3 for M = diag(1, 2).
    #[test]
    fn mac_of_known_vectors() {
        let v = mac(&[1.0, 0.0], &[1.0, 1.0], &diag(&[1.0, 1.0])).unwrap();
        assert!((v - 0.5).abs() < 1e-15, "{v}");
        let v = mac(&[1.0, 0.0], &[1.0, 1.0], &diag(&[1.0, 2.0])).unwrap();
        assert!((v - 1.0 / 3.0).abs() < 1e-15, "{v}");
        // Scale and sign do not matter.
        let v = mac(&[2.0, -3.0], &[-4.0, 6.0], &diag(&[1.0, 2.0])).unwrap();
        assert!((v - 1.0).abs() < 1e-15, "{v}");
    }

    /// The modes of a 3-DOF chain (fixed–m–k–m–k–m, unequal masses) against themselves: the
    /// identity to round-off (their M-orthogonality), and pairing is the identity.
    #[test]
    fn a_model_against_itself_is_the_identity() {
        let m = diag(&[1.0, 2.0, 0.5]);
        let k = Mat::from_fn(3, 3, |i, j| match (i, j) {
            (0, 0) => 3.0,
            (1, 1) => 3.0,
            (2, 2) => 1.0,
            (0, 1) | (1, 0) => -1.0,
            (1, 2) | (2, 1) => -1.0,
            _ => 0.0,
        });
        let modes = solve(&m, &k, 1e-9).unwrap();
        let macs = mac_matrix(&modes, &modes, &m).unwrap();
        for (i, row) in macs.iter().enumerate() {
            for (j, &v) in row.iter().enumerate() {
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((v - want).abs() < 1e-12, "MAC[{i}][{j}] = {v}");
            }
        }
        let p = pair_modes(&modes, &modes, &m, UNAMBIGUOUS).unwrap();
        for (j, x) in p.iter().enumerate() {
            assert_eq!(x.map(|x| x.0), Some(j));
        }
        // Parseval: any shape's MACs against the full set of modes sum to 1.
        let b = [0.3, -1.2, 2.0];
        let sum: f64 = modes.shapes.iter().map(|a| mac(a, &b, &m).unwrap()).sum();
        assert!((sum - 1.0).abs() < 1e-12, "{sum}");
    }

    /// Two uncoupled oscillators whose stiffnesses swap order: mode 1 of one model is mode 2 of
    /// the other (MAC 1), which comparing by index would miss.
    #[test]
    fn pairing_follows_the_shape_when_the_order_changes() {
        let m = diag(&[1.0, 1.0]);
        let a = solve(&m, &diag(&[1.0, 4.0]), 1e-9).unwrap();
        let b = solve(&m, &diag(&[9.0, 2.0]), 1e-9).unwrap();
        let p = pair_modes(&a, &b, &m, UNAMBIGUOUS).unwrap();
        assert_eq!(p[0].map(|x| x.0), Some(1));
        assert_eq!(p[1].map(|x| x.0), Some(0));
        assert!((p[0].unwrap().1 - 1.0).abs() < 1e-12);
        // Above every MAC: nothing pairs.
        let none = pair_modes(&a, &b, &m, 1.0 + 1e-9).unwrap();
        assert!(none.iter().all(Option::is_none));
    }

    #[test]
    fn wrong_sizes_and_zero_shapes_are_errors() {
        let m = diag(&[1.0, 1.0]);
        assert!(mac(&[1.0], &[1.0, 0.0], &m).is_err());
        assert!(mac(&[0.0, 0.0], &[1.0, 0.0], &m).is_err());
    }
}
