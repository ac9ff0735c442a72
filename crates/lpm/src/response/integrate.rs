//! Newmark average-acceleration integration (γ = ½, β = ¼: unconditionally stable, second
//! order, no numerical damping; on a linear system it is the trapezoidal rule, which keeps the
//! energy of an undamped constant-stiffness system exactly and maps each continuous eigenvalue
//! λ to `(1 + λh/2)/(1 − λh/2)`, i.e. a period elongation of about (ωh)²/12).
//!
//! Each step solves `A q₊ + Σ_j F_j(v_j·q₊, t₊) v_j = r` with `A = K_lin + M/(βh²) + γC/(βh)`
//! constant and `r` from the previous state. Only the mesh forces are nonlinear (time-varying
//! stiffness, contact loss), and they act along the few directions `v_j`, so with `y = A⁻¹r`,
//! `W = A⁻¹V` and `G = VᵀA⁻¹V` (precomputed once) the step reduces to the m-dimensional equation
//! `Δ + G F(Δ) = Vᵀy` for the mesh deflections (m = 2 for the paper rig), solved by Newton —
//! exact after at most a few iterations because F is piecewise linear in Δ — with a Gauss–Seidel
//! fallback of exact one-dimensional solves if Newton cycles between contact states. Then
//! `q₊ = y − W F(Δ)`.
//!
//! [`DenseStep`] is the plain peer: it assembles the full effective matrix and factors it in
//! every Newton iteration of every step. Both give the same trajectory to rounding (tested); the
//! benchmark compares their speed.

use super::system::{dot, inverse, matvec, solve_dense, DynSystem, MeshScratch};
use crate::error::LpmError;

const GAMMA: f64 = 0.5;
const BETA: f64 = 0.25;

/// The dynamic state at step `step` (time `step·h`).
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Generalized displacements q (m for x, y; rad for θ).
    pub q: Vec<f64>,
    /// Velocities q̇.
    pub q_dot: Vec<f64>,
    /// Accelerations q̈.
    pub q_ddot: Vec<f64>,
    pub step: u64,
    /// Mesh deflections `Δ_j` and forces `F_j` at this state.
    pub delta: Vec<f64>,
    pub force: Vec<f64>,
}

impl State {
    /// The state at rest at `q` (step 0) with consistent acceleration `M⁻¹(f_pre − f_int(q))`.
    pub fn at_rest(sys: &DynSystem, q: Vec<f64>) -> Result<State, LpmError> {
        let mut w = MeshScratch::default();
        let fi = sys.internal_force(&q, 0.0, &mut w);
        let mut rhs: Vec<f64> = sys.f_pre.iter().zip(&fi).map(|(a, b)| a - b).collect();
        let mut m = sys.mass.clone();
        if !solve_dense(&mut m, &mut rhs) {
            return Err(LpmError::Numeric("mass matrix singular".into()));
        }
        let delta = sys.deflections(&q);
        let force = (0..sys.meshes.len())
            .map(|j| sys.mesh_force(j, delta[j], 0.0, &mut w).0)
            .collect();
        Ok(State {
            q_dot: vec![0.0; sys.n],
            q_ddot: rhs,
            q,
            step: 0,
            delta,
            force,
        })
    }
}

/// Newmark coefficients for step h.
#[derive(Debug, Clone, Copy)]
struct Coef {
    a0: f64,
    a1: f64,
    a2: f64,
    a3: f64,
    a4: f64,
    a5: f64,
}

impl Coef {
    fn new(h: f64) -> Coef {
        Coef {
            a0: 1.0 / (BETA * h * h),
            a1: GAMMA / (BETA * h),
            a2: 1.0 / (BETA * h),
            a3: 1.0 / (2.0 * BETA) - 1.0,
            a4: GAMMA / BETA - 1.0,
            a5: h / 2.0 * (GAMMA / BETA - 2.0),
        }
    }
}

/// Statistics of the nonlinear solves.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SolveStats {
    pub steps: u64,
    pub newton_iterations: u64,
    pub fallbacks: u64,
}

/// The reduced Newmark stepper (module docs).
#[derive(Debug, Clone)]
pub struct Newmark {
    pub h: f64,
    c: Coef,
    n: usize,
    m: usize,
    /// `A⁻¹(a0 M + a1 C)`, `A⁻¹(a2 M + a4 C)`, `A⁻¹(a3 M + a5 C)` (row-major n×n).
    yq: Vec<f64>,
    yv: Vec<f64>,
    ya: Vec<f64>,
    /// `A⁻¹ f_pre`.
    yf: Vec<f64>,
    /// `W = A⁻¹V` stored column by column (m vectors of n).
    w: Vec<Vec<f64>>,
    /// `G = VᵀA⁻¹V`, m×m row-major.
    g: Vec<f64>,
    pub stats: SolveStats,
    scratch: MeshScratch,
    y: Vec<f64>,
    tmp: Vec<f64>,
}

fn axpy_mat(out: &mut [f64], a: f64, m1: &[f64], b: f64, m2: &[f64]) {
    for ((o, x), y) in out.iter_mut().zip(m1).zip(m2) {
        *o = a * x + b * y;
    }
}

/// `K_lin + a0 M + a1 C` (row-major).
fn effective(sys: &DynSystem, c: &Coef) -> Vec<f64> {
    sys.k_lin
        .iter()
        .zip(&sys.mass)
        .zip(&sys.damping)
        .map(|((k, m), d)| k + c.a0 * m + c.a1 * d)
        .collect()
}

impl Newmark {
    /// The stepper for step `h` (s): average acceleration, β = ¼, γ = ½ (Newmark 1959), with the
    /// effective matrix factored once and the mesh springs as a low-rank update (module docs).
    pub fn new(sys: &DynSystem, h: f64) -> Result<Newmark, LpmError> {
        let n = sys.n;
        let c = Coef::new(h);
        let a = effective(sys, &c);
        let ainv = inverse(&a, n)
            .ok_or_else(|| LpmError::Numeric("Newmark effective matrix singular".into()))?;
        let prod = |m: &[f64]| {
            let mut out = vec![0.0; n * n];
            for i in 0..n {
                for k in 0..n {
                    let x = ainv[i * n + k];
                    if x != 0.0 {
                        for j in 0..n {
                            out[i * n + j] += x * m[k * n + j];
                        }
                    }
                }
            }
            out
        };
        let mut tmp = vec![0.0; n * n];
        axpy_mat(&mut tmp, c.a0, &sys.mass, c.a1, &sys.damping);
        let yq = prod(&tmp);
        axpy_mat(&mut tmp, c.a2, &sys.mass, c.a4, &sys.damping);
        let yv = prod(&tmp);
        axpy_mat(&mut tmp, c.a3, &sys.mass, c.a5, &sys.damping);
        let ya = prod(&tmp);
        let mut yf = vec![0.0; n];
        matvec(&ainv, &sys.f_pre, &mut yf);
        let m = sys.meshes.len();
        let w: Vec<Vec<f64>> = sys
            .mesh_directions
            .iter()
            .map(|v| {
                let mut o = vec![0.0; n];
                matvec(&ainv, v, &mut o);
                o
            })
            .collect();
        let mut g = vec![0.0; m * m];
        for i in 0..m {
            for j in 0..m {
                g[i * m + j] = dot(&sys.mesh_directions[i], &w[j]);
            }
        }
        Ok(Newmark {
            h,
            c,
            n,
            m,
            yq,
            yv,
            ya,
            yf,
            w,
            g,
            stats: SolveStats::default(),
            scratch: MeshScratch::default(),
            y: vec![0.0; n],
            tmp: vec![0.0; n],
        })
    }

    /// Advance `st` by one step of `M ẍ + C ẋ + K x = F(t)` (Paper eqs 1–2; the mesh forces are
    /// the nonlinear part of `K x`).
    pub fn step(&mut self, sys: &DynSystem, st: &mut State) -> Result<(), LpmError> {
        let (n, m) = (self.n, self.m);
        let t1 = (st.step + 1) as f64 * self.h;
        // y = A⁻¹ r.
        matvec(&self.yq, &st.q, &mut self.y);
        matvec(&self.yv, &st.q_dot, &mut self.tmp);
        for i in 0..n {
            self.y[i] += self.tmp[i] + self.yf[i];
        }
        matvec(&self.ya, &st.q_ddot, &mut self.tmp);
        for i in 0..n {
            self.y[i] += self.tmp[i];
        }
        let d: Vec<f64> = (0..m)
            .map(|j| dot(&sys.mesh_directions[j], &self.y))
            .collect();
        let mut delta = st.delta.clone();
        let force = self.solve_reduced(sys, &d, &mut delta, t1)?;
        let c = self.c;
        for i in 0..n {
            let mut q = self.y[i];
            for (wj, fj) in self.w.iter().zip(&force) {
                q -= wj[i] * fj;
            }
            let a_new = c.a0 * (q - st.q[i]) - c.a2 * st.q_dot[i] - c.a3 * st.q_ddot[i];
            st.q_dot[i] += self.h * ((1.0 - GAMMA) * st.q_ddot[i] + GAMMA * a_new);
            st.q_ddot[i] = a_new;
            st.q[i] = q;
        }
        st.delta = delta;
        st.force = force;
        st.step += 1;
        self.stats.steps += 1;
        Ok(())
    }

    /// Solve `Δ + G F(Δ) = d`; returns F(Δ), leaves Δ in `delta`.
    fn solve_reduced(
        &mut self,
        sys: &DynSystem,
        d: &[f64],
        delta: &mut [f64],
        t: f64,
    ) -> Result<Vec<f64>, LpmError> {
        let m = self.m;
        let scale = d
            .iter()
            .chain(delta.iter())
            .fold(0.0_f64, |a, x| a.max(x.abs()))
            .max(1e-300);
        let mut f = vec![0.0; m];
        let mut df = vec![0.0; m];
        for it in 0..30 {
            for j in 0..m {
                (f[j], df[j]) = sys.mesh_force(j, delta[j], t, &mut self.scratch);
            }
            let mut r: Vec<f64> = (0..m)
                .map(|i| delta[i] + (0..m).map(|j| self.g[i * m + j] * f[j]).sum::<f64>() - d[i])
                .collect();
            if r.iter().all(|x| x.abs() <= 1e-14 * scale) {
                self.stats.newton_iterations += it as u64;
                return Ok(f);
            }
            let mut jac = vec![0.0; m * m];
            for i in 0..m {
                for j in 0..m {
                    jac[i * m + j] = self.g[i * m + j] * df[j] + if i == j { 1.0 } else { 0.0 };
                }
            }
            if !solve_dense(&mut jac, &mut r) {
                break;
            }
            for i in 0..m {
                delta[i] -= r[i];
            }
        }
        // Fallback: Gauss–Seidel sweeps of exact 1-D solves (each x + G_jj F_j(x) is monotone
        // and piecewise linear, so 1-D Newton converges in finitely many steps).
        self.stats.fallbacks += 1;
        for _ in 0..1000 {
            let mut change = 0.0_f64;
            for j in 0..m {
                let rhs = d[j]
                    - (0..m)
                        .filter(|&l| l != j)
                        .map(|l| {
                            self.g[j * m + l] * sys.mesh_force(l, delta[l], t, &mut self.scratch).0
                        })
                        .sum::<f64>();
                let gjj = self.g[j * m + j];
                let mut x = delta[j];
                for _ in 0..100 {
                    let (fx, dfx) = sys.mesh_force(j, x, t, &mut self.scratch);
                    let r = x + gjj * fx - rhs;
                    if r.abs() <= 1e-15 * scale {
                        break;
                    }
                    x -= r / (1.0 + gjj * dfx);
                }
                change = change.max((x - delta[j]).abs());
                delta[j] = x;
            }
            if change <= 1e-15 * scale {
                for j in 0..m {
                    f[j] = sys.mesh_force(j, delta[j], t, &mut self.scratch).0;
                }
                return Ok(f);
            }
        }
        Err(LpmError::Numeric(format!(
            "mesh contact iteration did not converge at t = {t:e} s"
        )))
    }
}

/// The plain peer: full effective matrix assembled and factored in every Newton iteration.
#[derive(Debug, Clone)]
pub struct DenseStep {
    pub h: f64,
    c: Coef,
    scratch: MeshScratch,
}

impl DenseStep {
    pub fn new(h: f64) -> DenseStep {
        DenseStep {
            h,
            c: Coef::new(h),
            scratch: MeshScratch::default(),
        }
    }

    /// Advance `st` by one step.
    pub fn step(&mut self, sys: &DynSystem, st: &mut State) -> Result<(), LpmError> {
        let n = sys.n;
        let c = self.c;
        let t1 = (st.step + 1) as f64 * self.h;
        let mut rhs = sys.f_pre.clone();
        let mut tmp = vec![0.0; n];
        let x: Vec<f64> = (0..n)
            .map(|i| c.a0 * st.q[i] + c.a2 * st.q_dot[i] + c.a3 * st.q_ddot[i])
            .collect();
        matvec(&sys.mass, &x, &mut tmp);
        for i in 0..n {
            rhs[i] += tmp[i];
        }
        let x: Vec<f64> = (0..n)
            .map(|i| c.a1 * st.q[i] + c.a4 * st.q_dot[i] + c.a5 * st.q_ddot[i])
            .collect();
        matvec(&sys.damping, &x, &mut tmp);
        for i in 0..n {
            rhs[i] += tmp[i];
        }
        let rn = dot(&rhs, &rhs).sqrt().max(1e-300);
        let mut q = st.q.clone();
        let mut converged = false;
        for _ in 0..50 {
            let mut a = effective(sys, &c);
            let mut r = vec![0.0; n];
            matvec(&a, &q, &mut r);
            for j in 0..sys.meshes.len() {
                let (f, df) =
                    sys.mesh_force(j, dot(&sys.mesh_directions[j], &q), t1, &mut self.scratch);
                for p in 0..n {
                    r[p] += f * sys.mesh_directions[j][p];
                    for s in 0..n {
                        a[p * n + s] += df * sys.mesh_directions[j][p] * sys.mesh_directions[j][s];
                    }
                }
            }
            for i in 0..n {
                r[i] = rhs[i] - r[i];
            }
            if dot(&r, &r).sqrt() <= 1e-15 * rn {
                converged = true;
                break;
            }
            if !solve_dense(&mut a, &mut r) {
                break;
            }
            for i in 0..n {
                q[i] += r[i];
            }
            // A correction at rounding level of q ends the iteration (the residual of a
            // converged step is rounding of the large inertia terms of rhs).
            if dot(&r, &r).sqrt() <= 1e-13 * dot(&q, &q).sqrt() {
                converged = true;
                break;
            }
        }
        if !converged {
            return Err(LpmError::Numeric(format!(
                "dense peer: Newton did not converge at t = {t1:e} s"
            )));
        }
        for (i, qi) in q.iter().enumerate() {
            let a_new = c.a0 * (qi - st.q[i]) - c.a2 * st.q_dot[i] - c.a3 * st.q_ddot[i];
            st.q_dot[i] += self.h * ((1.0 - GAMMA) * st.q_ddot[i] + GAMMA * a_new);
            st.q_ddot[i] = a_new;
        }
        st.q = q;
        st.delta = sys.deflections(&st.q);
        st.force = (0..sys.meshes.len())
            .map(|j| sys.mesh_force(j, st.delta[j], t1, &mut self.scratch).0)
            .collect();
        st.step += 1;
        Ok(())
    }
}
