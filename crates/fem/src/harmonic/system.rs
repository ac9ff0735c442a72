//! One harmonic's system: assembly with the axis conditions, one sparse Cholesky factor, and
//! the solve of many load cases at once under linear constraints (held coupling components).
//!
//! The unconstrained harmonic stiffness K is singular by the harmonic's rigid-body modes R
//! ([`super`]). They are removed exactly, without springs or penalties: a statically determinate
//! set S of DOFs (one per mode) is dropped, so that `K_S` is positive definite, and every
//! displacement is written `q = v + R a` (v zero on S). For held functionals `C q = 0` with
//! multipliers λ, stationarity of `½ qᵀ K q − fᵀ q + λᵀ C q` gives
//! `K_S v = f − Cᵀ λ`, `(C R)ᵀ λ = Rᵀ f`, `C v + C R a = 0`, i.e. with `X = K_S⁻¹ [f, Cᵀ]` the
//! small dense system `[C K_S⁻¹ Cᵀ, −C R; (C R)ᵀ, 0] [λ; a] = [C K_S⁻¹ f; Rᵀ f]`. This is the
//! constrained minimum of the energy whatever S is (S only fixes the parametrization).

use super::element::stiffness;
use super::{Section, U, V, W};
use crate::element::RefElement;
use crate::error::FemError;
use crate::material::Material;
use crate::solver::{Factor, FactorError, Ordering};
use faer::sparse::{SparseColMat, Triplet};
use faer::Mat;

/// A linear functional of the full DOF vector (index `3 node + component`).
#[derive(Clone, Debug, Default)]
pub struct Functional {
    /// (full DOF, coefficient), DOFs in ascending order, each once.
    pub terms: Vec<(usize, f64)>,
}

impl Functional {
    /// Sums the coefficients of repeated DOFs.
    pub fn new(mut terms: Vec<(usize, f64)>) -> Functional {
        terms.sort_by_key(|t| t.0);
        let mut out: Vec<(usize, f64)> = Vec::with_capacity(terms.len());
        for (d, c) in terms {
            match out.last_mut() {
                Some(l) if l.0 == d => l.1 += c,
                _ => out.push((d, c)),
            }
        }
        Functional { terms: out }
    }

    /// Its value on `q`.
    pub fn apply(&self, q: &[f64]) -> f64 {
        self.terms.iter().map(|&(d, c)| c * q[d]).sum()
    }

    /// The work-conjugate load of `amount` on it: `amount · ∇`, a full vector of `n_full`.
    pub fn load(&self, amount: f64, n_full: usize) -> Vec<f64> {
        let mut f = vec![0.0; n_full];
        for &(d, c) in &self.terms {
            f[d] += amount * c;
        }
        f
    }
}

/// The factored system of harmonic `n` over the components `comps` of every node.
pub struct HarmonicSystem {
    /// The harmonic.
    pub n: u32,
    /// Full DOF → (equation, coefficient) or `None` (held on the axis, in S, or not in `comps`).
    map: Vec<Option<(usize, f64)>>,
    /// Unknowns of the factored system.
    pub equations: usize,
    /// Rigid-body modes (full vectors).
    rigid: Vec<Vec<f64>>,
    factor: Factor,
}

impl HarmonicSystem {
    /// Assembles and factors harmonic `n` of `section` over the components `comps` (a subset of
    /// [`U`], [`V`], [`W`]: at n = 0 the torsion field V and the axial fields U, W are
    /// uncoupled and may be solved apart; n ≥ 1 needs all three).
    pub fn new(
        section: &Section,
        material: &Material,
        n: u32,
        comps: &[usize],
    ) -> Result<HarmonicSystem, FemError> {
        material.validate().map_err(FemError::Material)?;
        let has = |c: usize| comps.contains(&c);
        if n >= 1 && !(has(U) && has(V) && has(W)) {
            return Err(FemError::Input(format!(
                "harmonic {n}: U, V and W are coupled; all three components are needed"
            )));
        }
        let nn = section.nodes.len();
        // Rigid modes of the components and their statically determinate supports S.
        let mut rigid = Vec::new();
        let mut support = Vec::new();
        let off_axis: Vec<usize> = (0..nn).filter(|&i| !section.on_axis(i)).collect();
        let far = *off_axis
            .iter()
            .max_by(|&&a, &&b| section.nodes[a][0].total_cmp(&section.nodes[b][0]))
            .ok_or_else(|| FemError::Input("the half-section lies on the axis".into()))?;
        if n == 0 {
            if has(V) {
                let mut r = vec![0.0; 3 * nn];
                for i in 0..nn {
                    r[3 * i + V] = section.nodes[i][0];
                }
                rigid.push(r);
                support.push(3 * far + V);
            }
            if has(W) {
                let mut r = vec![0.0; 3 * nn];
                for i in 0..nn {
                    r[3 * i + W] = 1.0;
                }
                rigid.push(r);
                support.push(3 * far + W);
            }
        } else if n == 1 {
            let z = |i: &usize| section.nodes[*i][1];
            let lo = *off_axis
                .iter()
                .min_by(|a, b| z(a).total_cmp(&z(b)))
                .unwrap_or(&far);
            let hi = *off_axis
                .iter()
                .max_by(|a, b| z(a).total_cmp(&z(b)))
                .unwrap_or(&far);
            if !(z(&hi) > z(&lo)) {
                return Err(FemError::Input(
                    "harmonic 1: the half-section has no axial extent".into(),
                ));
            }
            let (mut t, mut rot) = (vec![0.0; 3 * nn], vec![0.0; 3 * nn]);
            for i in 0..nn {
                let [r, zi] = section.nodes[i];
                t[3 * i + U] = 1.0;
                t[3 * i + V] = -1.0;
                rot[3 * i + U] = zi;
                rot[3 * i + V] = -zi;
                rot[3 * i + W] = -r;
            }
            rigid.push(t);
            rigid.push(rot);
            support.push(3 * lo + U);
            support.push(3 * hi + U);
        }
        // DOF map with the axis conditions.
        let mut map = vec![None; 3 * nn];
        let mut eq = 0;
        for i in 0..nn {
            let axis = section.on_axis(i);
            for c in 0..3 {
                let d = 3 * i + c;
                let held_on_axis = axis
                    && match n {
                        0 => c == U || c == V,
                        1 => c == W || c == V,
                        _ => true,
                    };
                if !has(c) || held_on_axis || support.contains(&d) {
                    continue;
                }
                map[d] = Some((eq, 1.0));
                eq += 1;
            }
            if axis && n == 1 {
                // V = −U on the axis.
                map[3 * i + V] = map[3 * i + U].map(|(e, c)| (e, -c));
            }
        }
        let (lambda, mu) = (material.lame_lambda(), material.shear_modulus());
        let mut trip = Vec::new();
        for (tag, (kind, nodes)) in section.elements.iter().enumerate() {
            let re = RefElement::of(*kind).expect("checked in Section::new");
            let x: Vec<[f64; 2]> = nodes.iter().map(|&k| section.nodes[k]).collect();
            let ke = stiffness(&re, &x, n, lambda, mu, comps, tag)?;
            let nd = 3 * nodes.len();
            let dofs: Vec<Option<(usize, f64)>> = nodes
                .iter()
                .flat_map(|&k| (0..3).map(move |c| 3 * k + c))
                .map(|d| map[d])
                .collect();
            for a in 0..nd {
                let Some((ea, ca)) = dofs[a] else { continue };
                for b in 0..nd {
                    let Some((eb, cb)) = dofs[b] else { continue };
                    if ea >= eb {
                        trip.push(Triplet::new(ea, eb, ca * cb * ke[a * nd + b]));
                    }
                }
            }
        }
        let k = SparseColMat::<usize, f64>::try_new_from_triplets(eq, eq, &trip)
            .map_err(|e| FemError::Solver(format!("harmonic {n}: assembly: {e:?}")))?;
        let k = k.as_ref();
        let factor = Factor::from_lower_csc(
            eq,
            k.symbolic().col_ptr(),
            k.symbolic().row_idx(),
            k.val(),
            Ordering::Amd,
            crate::parallelism(),
        )
        .map_err(|e| match e {
            FactorError::NotPositiveDefinite { .. } => FemError::Solver(format!(
                "harmonic {n}: the stiffness is not positive definite: a mechanism beyond the rigid-body modes"
            )),
            FactorError::Solver(m) => FemError::Solver(format!("harmonic {n}: {m}")),
        })?;
        Ok(HarmonicSystem {
            n,
            map,
            equations: eq,
            rigid,
            factor,
        })
    }

    /// Number of full DOFs (3 per node).
    pub fn n_full(&self) -> usize {
        self.map.len()
    }

    /// Solves every load (full vectors of work-conjugate generalized forces) with every
    /// functional of `held` set to zero; returns the full displacement vectors. Errors when the
    /// held functionals leave a rigid-body mode free.
    pub fn solve(
        &self,
        loads: &[Vec<f64>],
        held: &[Functional],
    ) -> Result<Vec<Vec<f64>>, FemError> {
        let (nl, m, k, ne) = (loads.len(), held.len(), self.rigid.len(), self.equations);
        let reduce = |f: &dyn Fn(usize) -> f64, out: &mut [f64]| {
            for (d, e) in self.map.iter().enumerate() {
                if let Some((e, c)) = e {
                    out[*e] += c * f(d);
                }
            }
        };
        let mut x = Mat::<f64>::zeros(ne, nl + m);
        for (j, f) in loads.iter().enumerate() {
            let mut col = vec![0.0; ne];
            reduce(&|d| f[d], &mut col);
            for (i, v) in col.into_iter().enumerate() {
                x[(i, j)] = v;
            }
        }
        // Cᵀ in equations: C's full coefficients mapped like a load.
        let c_eq: Vec<Vec<f64>> = held
            .iter()
            .map(|c| {
                let full = c.load(1.0, self.n_full());
                let mut col = vec![0.0; ne];
                reduce(&|d| full[d], &mut col);
                col
            })
            .collect();
        for (j, col) in c_eq.iter().enumerate() {
            for (i, v) in col.iter().enumerate() {
                x[(i, nl + j)] = *v;
            }
        }
        self.factor.solve_in_place(&mut x, crate::parallelism());
        let dot = |a: &[f64], col: usize| (0..ne).map(|i| a[i] * x[(i, col)]).sum::<f64>();
        let s = m + k;
        let mut lhs = nalgebra::DMatrix::<f64>::zeros(s, s);
        let mut rhs = nalgebra::DMatrix::<f64>::zeros(s, nl);
        for a in 0..m {
            for b in 0..m {
                lhs[(a, b)] = dot(&c_eq[a], nl + b);
            }
            for (l, r) in self.rigid.iter().enumerate() {
                let g = held[a].apply(r);
                lhs[(a, m + l)] = -g;
                lhs[(m + l, a)] = g;
            }
            for j in 0..nl {
                rhs[(a, j)] = dot(&c_eq[a], j);
            }
        }
        for (l, r) in self.rigid.iter().enumerate() {
            for (j, f) in loads.iter().enumerate() {
                rhs[(m + l, j)] = r.iter().zip(f).map(|(a, b)| a * b).sum::<f64>();
            }
        }
        let sol = if s == 0 {
            rhs.clone()
        } else {
            let sv = lhs.clone().svd(false, false);
            let (hi, lo) = (sv.singular_values.max(), sv.singular_values.min());
            if !(lo > 1e-12 * hi) {
                return Err(FemError::Input(format!(
                    "harmonic {}: the {m} held components leave a rigid-body mode free (or repeat one another)",
                    self.n
                )));
            }
            lhs.lu().solve(&rhs).ok_or_else(|| {
                FemError::Solver(format!("harmonic {}: singular constraint system", self.n))
            })?
        };
        let mut out = Vec::with_capacity(nl);
        for j in 0..nl {
            let mut v = vec![0.0; ne];
            for (i, vi) in v.iter_mut().enumerate() {
                *vi = x[(i, j)] - (0..m).map(|a| sol[(a, j)] * x[(i, nl + a)]).sum::<f64>();
            }
            let mut q = vec![0.0; self.n_full()];
            for (d, e) in self.map.iter().enumerate() {
                if let Some((e, c)) = e {
                    q[d] = c * v[*e];
                }
            }
            for (l, r) in self.rigid.iter().enumerate() {
                let a = sol[(m + l, j)];
                for (qd, rd) in q.iter_mut().zip(r) {
                    *qd += a * rd;
                }
            }
            if q.iter().any(|v| !v.is_finite()) {
                return Err(FemError::NonFinite(format!(
                    "harmonic {}: load case {j}",
                    self.n
                )));
            }
            out.push(q);
        }
        Ok(out)
    }
}

/// The unconstrained stiffness of harmonic `n` applied to the full vector `q` (no axis
/// conditions, no supports): `K q`, for patch tests.
pub fn apply_stiffness(
    section: &Section,
    material: &Material,
    n: u32,
    q: &[f64],
) -> Result<Vec<f64>, FemError> {
    let (lambda, mu) = (material.lame_lambda(), material.shear_modulus());
    let mut out = vec![0.0; q.len()];
    for (tag, (kind, nodes)) in section.elements.iter().enumerate() {
        let re = RefElement::of(*kind).expect("checked in Section::new");
        let x: Vec<[f64; 2]> = nodes.iter().map(|&k| section.nodes[k]).collect();
        let ke = stiffness(&re, &x, n, lambda, mu, &[U, V, W], tag)?;
        let dofs: Vec<usize> = nodes
            .iter()
            .flat_map(|&k| (0..3).map(move |c| 3 * k + c))
            .collect();
        let nd = dofs.len();
        for a in 0..nd {
            out[dofs[a]] += (0..nd).map(|b| ke[a * nd + b] * q[dofs[b]]).sum::<f64>();
        }
    }
    Ok(out)
}
