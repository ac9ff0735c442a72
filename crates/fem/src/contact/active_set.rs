//! The active-set iteration of the condensed contact problem with floating bodies
//! (see [`super`]): find λ ≥ 0 and t with
//! `g = g_f + C λ + G t ≥ 0`, `λ·g = 0`, `Gᵀ λ + F = 0` (t: one unknown per free translation
//! direction of a body, F its load along it).
//!
//! One active set A (the contacts with g = 0) is solved through the Schur complement of C_AA
//! (dense Cholesky; SPD as long as no two contacts have the same B row):
//! `S t = F − G_Aᵀ C_AA⁻¹ g_f,A` with `S = G_Aᵀ C_AA⁻¹ G_A` (N/m, positive semi-definite),
//! then `λ_A = −C_AA⁻¹ (g_f,A + G_A t)`. S is singular in every direction no active contact
//! fixes: a roller without contact, a free roller with one active contact (its tangential
//! position; bearing rollers are guided radially by their cage instead,
//! [`super::FloatingBody::guide`]), bodies whose contact normals are all parallel. There
//! t is the pseudo-inverse solution (zero translation in those directions: S's eigenvectors
//! with eigenvalues below [`NULL_EIGENVALUE`] × the largest), provided the load has no component
//! there. When it has one, the active set cannot carry the load: the bodies move along that
//! component w until the first open contacts close (the smallest step `g_i / (−(G w)_i)` with
//! `(G w)_i < 0`, and those within 1e-9 of it), which join the active set — or, if none
//! closes, the body is unsupported and the solve stops naming it.
//!
//! Why the Schur complement and not the regularised saddle system `[C_AA G_A; G_Aᵀ −εI]`: any
//! ε small enough not to change the solution (m/N, against G's dimensionless O(1) entries) lies
//! below the elimination's round-off, so the free directions give zero or garbage pivots.
//!
//! Releases: every contact with λ < 0 leaves at once; should an active set recur (the
//! iteration cycling), the rest of the solve releases only the most negative one per
//! iteration, the classic safe rule. A solve may start from a previous solution's active set
//! (the load sets of one condensation: the LCP's solution is unique, the start only changes
//! the work).
//!
//! Without floating bodies the problem is the standard linear complementarity problem
//! `w = A z + q`, `z ≥ 0`, `w ≥ 0`, `z·w = 0` with A = C symmetric positive definite, which
//! [`solve_lcp`] offers on its own for any dense SPD matrix (the same iteration, warm start
//! included).

use crate::error::FemError;
use nalgebra::{DMatrix, DVector};
use std::collections::HashSet;

/// Settings of [`solve_lcp`]; the defaults are those of the contact solve
/// ([`super::ContactSettings::default`]).
#[derive(Clone, Copy, Debug)]
pub struct LcpSettings {
    /// Maximum active-set iterations.
    pub max_iterations: usize,
    /// A free entry of w may be as low as −`tolerance` × max |q_i| (absolute floor 1e-15).
    pub tolerance: f64,
}

impl Default for LcpSettings {
    fn default() -> Self {
        LcpSettings {
            max_iterations: 200,
            tolerance: 1e-9,
        }
    }
}

/// The solution of [`solve_lcp`].
#[derive(Clone, Debug)]
pub struct LcpSolution {
    /// z ≥ 0 (exactly 0 off the active set).
    pub z: Vec<f64>,
    /// w = A z + q ≥ 0 up to the tolerance (0 to round-off on the active set).
    pub w: Vec<f64>,
    /// The active set: the entries with w = 0 and z free (z may be 0 there too). Pass it as the
    /// `start` of a nearby problem.
    pub active: Vec<bool>,
    /// Active-set iterations used (1 when the start was already the solution's set).
    pub iterations: usize,
}

/// Solves the dense linear complementarity problem `w = A z + q`, `z ≥ 0`, `w ≥ 0`, `z·w = 0`
/// for a symmetric positive definite `A` (n × n) by the active-set iteration of the contact
/// solve (see the module doc): each iteration solves `A_SS z_S = −q_S` on the active set S by a
/// dense Cholesky factorization, releases the entries with z < −1e-12 (absolute, in z's units)
/// and, when none is negative, adds those with w below the tolerance. An SPD `A` is a
/// P-matrix, so the solution exists and is unique for every q (Cottle, Pang & Stone, *The
/// Linear Complementarity Problem*, 1992, ch. 3). The contact problem is the case A = C
/// (compliance, m/N), q = g_f (free gaps, m), z = λ (forces, N), w = g (gaps), and the
/// iteration's messages speak of contacts.
///
/// `start`: the active set of a previous solution (e.g. of a nearby `q`), ignored unless it has
/// n entries; without it the iteration starts from the entries with q < 0. The start changes
/// only the work, not the solution.
///
/// Errors: `A` not square, `q` of another length, a non-finite entry, `A` not symmetric (to
/// 1e-12 of its largest entry), an active set whose `A_SS` is not positive definite, or no
/// convergence in `settings.max_iterations`.
pub fn solve_lcp(
    a: &DMatrix<f64>,
    q: &[f64],
    settings: LcpSettings,
    start: Option<&[bool]>,
) -> Result<LcpSolution, FemError> {
    let n = q.len();
    if a.nrows() != n || a.ncols() != n {
        return Err(FemError::Input(format!(
            "LCP: A is {} × {} and q has {n} entries: expected A of {n} × {n}",
            a.nrows(),
            a.ncols()
        )));
    }
    if let Some(i) = q.iter().position(|v| !v.is_finite()) {
        return Err(FemError::Input(format!(
            "LCP: q[{i}] = {}: expected a finite number",
            q[i]
        )));
    }
    let amax = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for i in 0..n {
        for j in 0..n {
            if !a[(i, j)].is_finite() {
                return Err(FemError::Input(format!(
                    "LCP: A[({i}, {j})] = {}: expected a finite number",
                    a[(i, j)]
                )));
            }
            if j > i && (a[(i, j)] - a[(j, i)]).abs() > 1e-12 * amax {
                return Err(FemError::Input(format!(
                    "LCP: A[({i}, {j})] = {:e} but A[({j}, {i})] = {:e}: expected a symmetric A",
                    a[(i, j)],
                    a[(j, i)]
                )));
            }
        }
    }
    let gm = DMatrix::<f64>::zeros(n, 0);
    let s = Lcp {
        cm: a,
        gm: &gm,
        gf: q,
        columns: &[],
    }
    .solve(&[], settings.max_iterations, settings.tolerance, start)?;
    Ok(LcpSolution {
        z: s.lambda,
        w: s.gap,
        active: s.active,
        iterations: s.iterations,
    })
}

/// Eigenvalues of S below this fraction of the largest are free directions.
const NULL_EIGENVALUE: f64 = 1e-10;

/// The condensed problem.
pub(super) struct Lcp<'a> {
    /// Compliance C (n_c × n_c, m/N).
    pub cm: &'a DMatrix<f64>,
    /// G (n_c × number of translation unknowns).
    pub gm: &'a DMatrix<f64>,
    /// Free gaps (m).
    pub gf: &'a [f64],
    /// The floating body of each column of G (for messages).
    pub columns: &'a [String],
}

/// The solution of the iteration.
pub(super) struct ActiveSetSolution {
    pub lambda: Vec<f64>,
    pub t: Vec<f64>,
    pub gap: Vec<f64>,
    pub active: Vec<bool>,
    pub iterations: usize,
}

/// One active set solved: λ over all contacts (zero off A), t, and the load component no
/// active contact holds (empty when held).
struct Solved {
    lambda: Vec<f64>,
    t: Vec<f64>,
    unheld: Option<Vec<f64>>,
}

impl Lcp<'_> {
    fn solve_set(&self, idx: &[usize], forces: &[f64]) -> Result<Solved, FemError> {
        let (nc, nt, na) = (self.gf.len(), self.gm.ncols(), idx.len());
        let mut lambda = vec![0.0; nc];
        // S t = r, with Y = C_AA⁻¹ [g_f,A | G_A].
        let (s, r, y) = if na > 0 {
            let caa = DMatrix::from_fn(na, na, |p, q| self.cm[(idx[p], idx[q])]);
            let chol = caa.cholesky().ok_or_else(|| {
                FemError::Solver(format!(
                    "contact: the compliance of the {na} active contacts is not positive definite (two slave nodes with the same B row: on the same master point with the same normal?)"
                ))
            })?;
            let rhs = DMatrix::from_fn(na, 1 + nt, |p, k| {
                if k == 0 {
                    self.gf[idx[p]]
                } else {
                    self.gm[(idx[p], k - 1)]
                }
            });
            let y = chol.solve(&rhs);
            let ga = DMatrix::from_fn(na, nt, |p, k| self.gm[(idx[p], k)]);
            let s = ga.transpose() * y.columns(1, nt);
            let q = ga.transpose() * y.column(0);
            let r = DVector::from_fn(nt, |k, _| forces[k] - q[k]);
            (0.5 * (&s + s.transpose()), r, Some(y))
        } else {
            (
                DMatrix::zeros(nt, nt),
                DVector::from_column_slice(forces),
                None,
            )
        };
        let mut t = DVector::<f64>::zeros(nt);
        let mut w = DVector::<f64>::zeros(nt);
        if nt > 0 {
            let eig = s.symmetric_eigen();
            let smax = eig.eigenvalues.iter().fold(0.0f64, |m, e| m.max(*e));
            for (k, &ev) in eig.eigenvalues.iter().enumerate() {
                let v = eig.eigenvectors.column(k);
                let c = v.dot(&r);
                if ev > NULL_EIGENVALUE * smax && ev > 0.0 {
                    t += v * (c / ev);
                } else {
                    w += v * c;
                }
            }
        }
        let fscale = forces.iter().map(|f| f.abs()).sum::<f64>() + r.abs().sum();
        let unheld =
            (w.norm() > 1e-9 * fscale.max(f64::MIN_POSITIVE)).then(|| w.iter().copied().collect());
        if let Some(y) = y {
            let la = -(y.column(0) + y.columns(1, nt) * &t);
            for (p, &i) in idx.iter().enumerate() {
                lambda[i] = la[p];
            }
        }
        Ok(Solved {
            lambda,
            t: t.iter().copied().collect(),
            unheld,
        })
    }

    fn gaps(&self, lambda: &[f64], t: &[f64]) -> Vec<f64> {
        let (nc, nt) = (self.gf.len(), t.len());
        let nz: Vec<usize> = (0..nc).filter(|&j| lambda[j] != 0.0).collect();
        (0..nc)
            .map(|i| {
                self.gf[i]
                    + nz.iter().map(|&j| self.cm[(i, j)] * lambda[j]).sum::<f64>()
                    + (0..nt).map(|k| self.gm[(i, k)] * t[k]).sum::<f64>()
            })
            .collect()
    }

    /// The open contacts that close first when the bodies move along `w` (all those within
    /// 1e-9 of the first one's step, to round-off: symmetric contacts close together).
    fn first_closing(&self, active: &[bool], gap: &[f64], w: &[f64]) -> Vec<usize> {
        let steps: Vec<(usize, f64)> = (0..gap.len())
            .filter(|&i| !active[i])
            .filter_map(|i| {
                let d: f64 = (0..w.len()).map(|k| self.gm[(i, k)] * w[k]).sum();
                (d < 0.0).then(|| (i, gap[i] / -d))
            })
            .collect();
        let Some(first) = steps.iter().map(|s| s.1).reduce(f64::min) else {
            return Vec::new();
        };
        let band = first + 1e-9 * first.abs();
        steps
            .into_iter()
            .filter(|s| s.1 <= band)
            .map(|s| s.0)
            .collect()
    }

    /// Runs the iteration from `start` (a previous solution's active set, e.g. of a nearby
    /// load: the solution is unique, the start only changes the work), else from the
    /// penetrating contacts or, if none, the contacts closest to closing.
    pub fn solve(
        &self,
        forces: &[f64],
        max_iterations: usize,
        gap_tolerance: f64,
        start: Option<&[bool]>,
    ) -> Result<ActiveSetSolution, FemError> {
        let (gf, nc, nt) = (self.gf, self.gf.len(), self.gm.ncols());
        let scale = gf.iter().fold(0.0f64, |m, g| m.max(g.abs()));
        let tol = (gap_tolerance * scale).max(1e-15);
        let fsum: f64 = forces.iter().map(|f| f.abs()).sum();
        let ltol = 1e-12 * fsum.max(1.0);
        let mut active: Vec<bool> = match start {
            Some(a) if a.len() == nc => a.to_vec(),
            _ => gf.iter().map(|&g| g < 0.0).collect(),
        };
        if nt > 0 && !active.iter().any(|a| *a) {
            // Floating bodies under load: start from the contacts closest to closing.
            let gmin = gf.iter().fold(f64::MAX, |m, g| m.min(*g));
            for (a, g) in active.iter_mut().zip(gf) {
                *a = *g <= gmin + tol.max(1e-3 * scale);
            }
        }
        let mut seen: HashSet<Vec<bool>> = HashSet::new();
        let mut one_at_a_time = false;
        let mut iterations = 0;
        let mut last = None;
        while iterations < max_iterations {
            iterations += 1;
            if !seen.insert(active.clone()) {
                one_at_a_time = true;
            }
            let idx: Vec<usize> = (0..nc).filter(|&i| active[i]).collect();
            let sol = self.solve_set(&idx, forces)?;
            let gap = self.gaps(&sol.lambda, &sol.t);
            if let Some(w) = &sol.unheld {
                let closing = self.first_closing(&active, &gap, w);
                if closing.is_empty() {
                    let k = (0..nt)
                        .max_by(|a, b| w[*a].abs().total_cmp(&w[*b].abs()))
                        .unwrap_or(0);
                    return Err(FemError::Solver(format!(
                        "contact: floating body '{}' is loaded ({:.3e} N along one of its translations) where no contact holds it and none closes when it moves that way (a loaded body without contact?)",
                        self.columns.get(k).map_or("?", String::as_str),
                        w.get(k).copied().unwrap_or(0.0)
                    )));
                }
                for i in closing {
                    active[i] = true;
                }
                continue;
            }
            let negative: Vec<usize> = idx
                .iter()
                .copied()
                .filter(|&i| sol.lambda[i] < -ltol)
                .collect();
            if !negative.is_empty() {
                if one_at_a_time {
                    let w = *negative
                        .iter()
                        .min_by(|a, b| sol.lambda[**a].total_cmp(&sol.lambda[**b]))
                        .expect("non-empty");
                    active[w] = false;
                } else {
                    for i in negative {
                        active[i] = false;
                    }
                }
                last = Some(gap);
                continue;
            }
            let penetrating: Vec<usize> =
                (0..nc).filter(|&i| !active[i] && gap[i] < -tol).collect();
            if penetrating.is_empty() {
                return Ok(ActiveSetSolution {
                    lambda: sol.lambda,
                    t: sol.t,
                    gap,
                    active,
                    iterations,
                });
            }
            for i in penetrating {
                active[i] = true;
            }
            last = Some(gap);
        }
        let worst = last
            .unwrap_or_default()
            .iter()
            .fold(0.0f64, |m, g| m.min(*g));
        Err(FemError::Solver(format!(
            "contact: the active set did not converge in {max_iterations} iterations ({} of {nc} contacts active, worst penetration {:.3e} m)",
            active.iter().filter(|a| **a).count(),
            -worst
        )))
    }
}
