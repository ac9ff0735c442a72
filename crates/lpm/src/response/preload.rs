//! The loaded static state of a closed torque loop (back-to-back rig).
//!
//! No external torque acts: the actuator shaft s is pre-twisted by δ₀, so its spring force is
//! `k_s (v_s·q − δ₀)` and the equations are `K(t₀) q = f_pre = δ₀ k_s v_s`. K is singular (the
//! loop's rigid rotation r, with `v·r = 0` for every spring), and `rᵀ f_pre = 0`, so the system
//! is consistent; the solution orthogonal to the rigid modes (`rᵀMq = 0`) is the one of the
//! shifted, regular matrix `K + c Σ_r (Mr)(Mr)ᵀ` (c = largest ω² of the model): multiplying by
//! rᵀ gives `c rᵀMq = rᵀf = 0`.
//!
//! δ₀ is chosen so that the torque shaft t (default the actuator shaft) carries the requested
//! torque T (`k_t (v_t·q − δ₀[t = s])`; shaft torques around the loop differ by the gear ratios): linear meshes
//! make the torque proportional to δ₀; with tooth separations (tip relief, no-load TE) the static
//! problem is piecewise linear and δ₀ is found by the secant method on the torque. The loaded
//! flank of each mesh is the sign of its deflection in the gap-free linear solution.
//!
//! In equilibrium every spring force follows from T, so the choice of the pre-twisted shaft
//! changes no force and no mesh deflection (tested): only how the rigid rotation is split
//! between the two halves of the loop, which carries no energy.

use super::system::{dot, solve_dense, DynSystem, MeshScratch};
use crate::error::LpmError;

/// The loaded static state.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticState {
    pub q: Vec<f64>,
    /// Pre-twist of the actuator shaft (rad).
    pub delta0_rad: f64,
    /// Torque in the torque shaft (N·m, magnitude).
    pub loop_torque_n_m: f64,
    /// `s_j Δ_j` of each mesh (m): compression along the line of action.
    pub mesh_compression_m: Vec<f64>,
    /// `|F_j|` of each mesh (N).
    pub mesh_force_n: Vec<f64>,
}

/// A torsional shaft spring of the model: its dense direction `v = e_θa − e_θb` and stiffness.
#[derive(Debug, Clone, PartialEq)]
pub struct ShaftSpring {
    pub direction: Vec<f64>,
    pub k_n_m_per_rad: f64,
}

/// The shaft whose torque is prescribed, and whether it is the pre-twisted shaft itself.
#[derive(Debug, Clone, PartialEq)]
pub struct TorqueShaft {
    pub shaft: ShaftSpring,
    pub is_preload: bool,
}

impl TorqueShaft {
    /// `|k (v·q − δ₀)|` (δ₀ only for the pre-twisted shaft).
    pub fn torque(&self, q: &[f64], d0: f64) -> f64 {
        let s = &self.shaft;
        (s.k_n_m_per_rad * (dot(&s.direction, q) - if self.is_preload { d0 } else { 0.0 })).abs()
    }
}

/// Solve the static state at time `t0` for torque `torque` in shaft `ts`, the pre-twist acting
/// on `preload` (direction `v_s`, stiffness `k_s`); `rigid_mode_shift` is the factor c of the
/// shifted matrix (module docs). Sets `sys.flank` and `sys.f_pre`.
pub fn solve_static(
    sys: &mut DynSystem,
    preload: &ShaftSpring,
    ts: &TorqueShaft,
    torque: f64,
    t0: f64,
    rigid_mode_shift: f64,
) -> Result<StaticState, LpmError> {
    let (vs, ks) = (&preload.direction, preload.k_n_m_per_rad);
    let n = sys.n;
    let vnorm = dot(vs, vs).sqrt();
    for r in &sys.rigid {
        let rn = dot(r, r).sqrt();
        if dot(r, vs).abs() > 1e-9 * rn * vnorm {
            return Err(LpmError::Numeric(
                "the preload shaft is not inside a closed torque loop (its twist moves a rigid-body mode): a pre-twist cannot lock a torque in".into(),
            ));
        }
    }
    // Shift matrix S = c Σ (Mr)(Mr)ᵀ.
    let mut sh = vec![0.0; n * n];
    for r in &sys.rigid {
        let mut mr = vec![0.0; n];
        super::system::matvec(&sys.mass, r, &mut mr);
        for i in 0..n {
            for j in 0..n {
                sh[i * n + j] += rigid_mode_shift * mr[i] * mr[j];
            }
        }
    }
    let f_unit: Vec<f64> = vs.iter().map(|x| ks * x).collect();
    // Gap-free linear solve with the stiffness at t0: flanks and the torque per unit pre-twist.
    let mut a = sys.k_lin.clone();
    for (i, x) in a.iter_mut().enumerate() {
        *x += sh[i];
    }
    for (j, m) in sys.meshes.iter().enumerate() {
        let k = m.k_at(sys.pinion_angle_deg(j, t0));
        for r in 0..n {
            for c in 0..n {
                a[r * n + c] += k * sys.mesh_directions[j][r] * sys.mesh_directions[j][c];
            }
        }
    }
    let mut q1 = f_unit.clone();
    if !solve_dense(&mut a, &mut q1) {
        return Err(LpmError::Numeric(
            "static stiffness singular after removing the rigid modes (a part of the train is not held)".into(),
        ));
    }
    for (j, m) in sys.meshes.iter().enumerate() {
        let d = dot(&sys.mesh_directions[j], &q1);
        let scale =
            dot(&q1, &q1).sqrt() * dot(&sys.mesh_directions[j], &sys.mesh_directions[j]).sqrt();
        if d.abs() <= 1e-12 * scale {
            return Err(LpmError::Numeric(format!(
                "mesh {} carries no load in the static state: it is not in the torque loop of the preload shaft",
                m.name
            )));
        }
        sys.flank[j] = d.signum();
    }
    let tau1 = ts.torque(&q1, 1.0);
    let mut d0 = torque / tau1;
    let mut w = MeshScratch::default();
    let gaps = sys.meshes.iter().any(|m| m.has_gaps());
    let mut q: Vec<f64> = q1.iter().map(|x| x * d0).collect();
    if gaps {
        // Secant on δ₀ for the torque, Newton on q for each δ₀.
        let torque_of = |sys: &DynSystem,
                         d0: f64,
                         q: &mut Vec<f64>,
                         w: &mut MeshScratch|
         -> Result<f64, LpmError> {
            static_newton(sys, &sh, &f_unit, d0, t0, q, w)?;
            Ok(ts.torque(q, d0))
        };
        let mut x0 = d0;
        let mut t0v = torque_of(sys, x0, &mut q, &mut w)?;
        let mut x1 = d0 * torque / t0v.max(f64::MIN_POSITIVE);
        if !x1.is_finite() || x1 <= 0.0 {
            x1 = 2.0 * d0;
        }
        let mut converged = (t0v - torque).abs() <= 1e-12 * torque;
        for _ in 0..100 {
            if converged {
                break;
            }
            let t1v = torque_of(sys, x1, &mut q, &mut w)?;
            if (t1v - torque).abs() <= 1e-12 * torque {
                x0 = x1;
                converged = true;
                break;
            }
            let x2 = if t1v != t0v {
                x1 + (torque - t1v) * (x1 - x0) / (t1v - t0v)
            } else {
                2.0 * x1
            };
            x0 = x1;
            t0v = t1v;
            x1 = if x2 > 0.0 { x2 } else { 0.5 * x1 };
        }
        if !converged {
            return Err(LpmError::Numeric(
                "static state with tooth modifications: the pre-twist for the loop torque did not converge".into(),
            ));
        }
        d0 = x0;
        torque_of(sys, d0, &mut q, &mut w)?;
    }
    sys.f_pre = f_unit.iter().map(|x| x * d0).collect();
    let mut comp = Vec::new();
    let mut force = Vec::new();
    for j in 0..sys.meshes.len() {
        let dj = dot(&sys.mesh_directions[j], &q);
        comp.push(sys.flank[j] * dj);
        force.push(sys.mesh_force(j, dj, t0, &mut w).0.abs());
    }
    Ok(StaticState {
        loop_torque_n_m: ts.torque(&q, d0),
        q,
        delta0_rad: d0,
        mesh_compression_m: comp,
        mesh_force_n: force,
    })
}

/// Newton on `(K_lin + S) q + Σ F_j(v_j·q) v_j = δ₀ f_unit` from the guess in `q`.
fn static_newton(
    sys: &DynSystem,
    sh: &[f64],
    f_unit: &[f64],
    d0: f64,
    t0: f64,
    q: &mut [f64],
    w: &mut MeshScratch,
) -> Result<(), LpmError> {
    let n = sys.n;
    let f: Vec<f64> = f_unit.iter().map(|x| x * d0).collect();
    let fnorm = dot(&f, &f).sqrt();
    for _ in 0..100 {
        let mut r = sys.internal_force(q, t0, w);
        let mut sq = vec![0.0; n];
        super::system::matvec(sh, q, &mut sq);
        for i in 0..n {
            r[i] = f[i] - r[i] - sq[i];
        }
        if dot(&r, &r).sqrt() <= 1e-13 * fnorm {
            return Ok(());
        }
        let mut j = sys.k_lin.clone();
        for (i, x) in j.iter_mut().enumerate() {
            *x += sh[i];
        }
        for m in 0..sys.meshes.len() {
            let (_, df) = sys.mesh_force(m, dot(&sys.mesh_directions[m], q), t0, w);
            for a in 0..n {
                for b in 0..n {
                    j[a * n + b] += df * sys.mesh_directions[m][a] * sys.mesh_directions[m][b];
                }
            }
        }
        if !solve_dense(&mut j, &mut r) {
            return Err(LpmError::Numeric(
                "static state: a mesh lost all contact (tooth modifications larger than the static deflection?)".into(),
            ));
        }
        for i in 0..n {
            q[i] += r[i];
        }
    }
    Err(LpmError::Numeric(
        "static state with tooth modifications: Newton did not converge in 100 iterations".into(),
    ))
}
