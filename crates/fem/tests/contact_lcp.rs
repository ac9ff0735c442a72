//! The dense LCP of the contact solver on its own (`contact::solve_lcp`): w = A z + q, z ≥ 0,
//! w ≥ 0, z·w = 0 for SPD A, against solutions known in closed form and against the
//! enumeration of every complementary basis (the independent reference: for an SPD A exactly
//! one basis gives z ≥ 0 and w ≥ 0).

use gearfe_fem::contact::{solve_lcp, LcpSettings};
use nalgebra::DMatrix;

/// The solution by enumeration of the 2ⁿ active sets (n ≤ ~12).
fn enumerate(a: &DMatrix<f64>, q: &[f64]) -> Vec<f64> {
    let n = q.len();
    let mut found = Vec::new();
    for mask in 0u32..(1 << n) {
        let s: Vec<usize> = (0..n).filter(|&i| mask & (1 << i) != 0).collect();
        let mut z = vec![0.0; n];
        if !s.is_empty() {
            let ass = DMatrix::from_fn(s.len(), s.len(), |p, r| a[(s[p], s[r])]);
            let rhs = DMatrix::from_fn(s.len(), 1, |p, _| -q[s[p]]);
            let zs = ass.lu().solve(&rhs).expect("SPD blocks are regular");
            for (p, &i) in s.iter().enumerate() {
                z[i] = zs[p];
            }
        }
        let w: Vec<f64> = (0..n)
            .map(|i| q[i] + (0..n).map(|j| a[(i, j)] * z[j]).sum::<f64>())
            .collect();
        if z.iter().all(|&v| v >= -1e-12) && w.iter().all(|&v| v >= -1e-12) {
            found.push(z);
        }
    }
    assert_eq!(found.len(), 1, "an SPD LCP has exactly one solution");
    found.remove(0)
}

#[test]
fn two_by_two_in_closed_form() {
    // A = [[2, 1], [1, 2]], q = (−1, 1): z₂ = 0, 2 z₁ − 1 = 0 → z = (½, 0), w = (0, 3/2).
    let a = DMatrix::from_row_slice(2, 2, &[2.0, 1.0, 1.0, 2.0]);
    let s = solve_lcp(&a, &[-1.0, 1.0], LcpSettings::default(), None).unwrap();
    assert!((s.z[0] - 0.5).abs() < 1e-15 && s.z[1] == 0.0, "{:?}", s.z);
    assert!(
        s.w[0].abs() < 1e-15 && (s.w[1] - 1.5).abs() < 1e-15,
        "{:?}",
        s.w
    );
    assert_eq!(s.active, vec![true, false]);

    // Both penetrating: z = A⁻¹ (1, 1) = (⅓, ⅓), w = 0.
    let s = solve_lcp(&a, &[-1.0, -1.0], LcpSettings::default(), None).unwrap();
    for z in &s.z {
        assert!((z - 1.0 / 3.0).abs() < 1e-15, "{:?}", s.z);
    }
    assert!(s.w.iter().all(|w| w.abs() < 1e-15), "{:?}", s.w);

    // q ≥ 0: nothing active, z = 0, w = q, in one iteration.
    let s = solve_lcp(&a, &[0.5, 2.0], LcpSettings::default(), None).unwrap();
    assert_eq!(
        (s.z, s.w, s.iterations),
        (vec![0.0, 0.0], vec![0.5, 2.0], 1)
    );
}

#[test]
fn three_contacts_where_the_start_must_release_one() {
    // A = [[4, 2, 0], [2, 4, 2], [0, 2, 4]], q = (−1, −0.9, −1). The start (all three, q < 0)
    // gives z = A⁻¹ (1, 0.9, 1) = (0.275, −0.05, 0.275): z₂ < 0 leaves. With 1 and 3 active,
    // 4 z₁ = 1: z = (¼, 0, ¼) and w₂ = 2·¼ + 2·¼ − 0.9 = 0.1 > 0, the solution.
    let a = DMatrix::from_row_slice(3, 3, &[4.0, 2.0, 0.0, 2.0, 4.0, 2.0, 0.0, 2.0, 4.0]);
    let q = [-1.0, -0.9, -1.0];
    let s = solve_lcp(&a, &q, LcpSettings::default(), None).unwrap();
    assert!(
        (s.z[0] - 0.25).abs() < 1e-15 && (s.z[2] - 0.25).abs() < 1e-15,
        "{:?}",
        s.z
    );
    assert_eq!(s.z[1], 0.0);
    assert!((s.w[1] - 0.1).abs() < 1e-15, "{:?}", s.w);
    assert!(
        s.iterations >= 2,
        "the start (all three) is not the solution's set"
    );
}

#[test]
fn random_spd_problems_match_the_enumeration_and_warm_starts() {
    // A = Mᵀ M + n I from a fixed pseudo-random M, q of mixed signs.
    let mut seed = 12345u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    for n in [1, 3, 6, 9] {
        let m = DMatrix::from_fn(n, n, |_, _| next());
        let a = m.transpose() * &m + DMatrix::identity(n, n) * 0.1 * n as f64;
        let a = (&a + a.transpose()) * 0.5;
        let q: Vec<f64> = (0..n).map(|_| next()).collect();
        let z_ref = enumerate(&a, &q);
        let s = solve_lcp(&a, &q, LcpSettings::default(), None).unwrap();
        for i in 0..n {
            assert!(
                (s.z[i] - z_ref[i]).abs() < 1e-12,
                "n = {n}: z {:?} vs {z_ref:?}",
                s.z
            );
            assert!(s.z[i] >= 0.0 && s.w[i] >= -1e-12 && (s.z[i] * s.w[i]).abs() < 1e-12);
        }
        // Started from its own active set, the solve is done in one iteration, same answer.
        let warm = solve_lcp(&a, &q, LcpSettings::default(), Some(&s.active)).unwrap();
        assert_eq!(warm.iterations, 1);
        assert_eq!(warm.z, s.z);
        // A nearby q from the previous set: the same answer as a cold start.
        let q2: Vec<f64> = q.iter().map(|v| v * 1.01).collect();
        let cold = solve_lcp(&a, &q2, LcpSettings::default(), None).unwrap();
        let warm = solve_lcp(&a, &q2, LcpSettings::default(), Some(&s.active)).unwrap();
        for i in 0..n {
            assert!((cold.z[i] - warm.z[i]).abs() < 1e-12);
        }
    }
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let a = DMatrix::from_row_slice(2, 2, &[2.0, 1.0, 1.0, 2.0]);
    let e = solve_lcp(&a, &[1.0], LcpSettings::default(), None).unwrap_err();
    assert!(e.to_string().contains("expected A of 1 × 1"), "{e}");
    let e = solve_lcp(&a, &[1.0, f64::NAN], LcpSettings::default(), None).unwrap_err();
    assert!(e.to_string().contains("q[1]"), "{e}");
    let b = DMatrix::from_row_slice(2, 2, &[2.0, 1.0, 0.0, 2.0]);
    let e = solve_lcp(&b, &[-1.0, -1.0], LcpSettings::default(), None).unwrap_err();
    assert!(e.to_string().contains("symmetric"), "{e}");
    let c = DMatrix::from_row_slice(2, 2, &[-1.0, 0.0, 0.0, 1.0]);
    assert!(solve_lcp(&c, &[-1.0, -1.0], LcpSettings::default(), None).is_err());
}
