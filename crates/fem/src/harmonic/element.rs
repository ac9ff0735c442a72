//! Stiffness of one (r, z) element for harmonic n (convention and strains: [`super`]).
//!
//! `K_e = Σ_g w_g |J| r [c_a B_aᵀ D_a B_a + c_b B_bᵀ D_b B_b]`, with B_a the rows
//! (ε_r, ε_θ, ε_z, γ_rz), D_a their isotropic law (λ + 2μ on the diagonal of the normal
//! strains, λ off it, μ for γ_rz), B_b the rows (γ_rθ, γ_zθ) with D_b = μ I, and c_a, c_b the
//! θ-integrals (2π, 2π at n = 0; π, π for n ≥ 1). Quadrature ([`rule`]): quads the element's
//! stiffness rule (3×3 Gauss for quad8), triangles the degree-4 rule, one degree above the plane
//! rule because of the factor r; every point is interior, so r > 0 at each even for an element
//! touching the axis.

use crate::element::RefElement;
use crate::error::FemError;
use std::f64::consts::PI;

/// Shape values, r and the physical derivatives (∂/∂r, ∂/∂z) at natural point `xi`; `None`
/// for a non-positive Jacobian. Returns (r, z, |J|).
pub fn physical(
    re: &RefElement,
    x: &[[f64; 2]],
    xi: [f64; 3],
    n: &mut [f64],
    dn: &mut [[f64; 3]],
    d: &mut [[f64; 2]],
) -> Option<(f64, f64, f64)> {
    (re.shape)(xi, n, dn);
    let mut j = [[0.0; 2]; 2];
    let (mut r, mut z) = (0.0, 0.0);
    for a in 0..x.len() {
        r += n[a] * x[a][0];
        z += n[a] * x[a][1];
        for p in 0..2 {
            for q in 0..2 {
                j[p][q] += x[a][p] * dn[a][q]; // ∂x_p/∂ξ_q
            }
        }
    }
    let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    if !(det > 0.0 && det.is_finite()) {
        return None;
    }
    // ∂N/∂x_p = Σ_q ∂N/∂ξ_q (J⁻¹)_{q p}
    let inv = [
        [j[1][1] / det, -j[0][1] / det],
        [-j[1][0] / det, j[0][0] / det],
    ];
    for a in 0..x.len() {
        for p in 0..2 {
            d[a][p] = dn[a][0] * inv[0][p] + dn[a][1] * inv[1][p];
        }
    }
    Some((r, z, det))
}

/// The θ-integrals (c_a, c_b) of harmonic `n`.
pub fn theta_weights(n: u32) -> (f64, f64) {
    if n == 0 {
        (2.0 * PI, 2.0 * PI)
    } else {
        (PI, PI)
    }
}

/// The quadrature rule of the harmonic stiffness of `re` (module doc).
pub fn rule(re: &RefElement) -> crate::quadrature::Rule {
    match re.kind {
        gearfe_msh::ElementType::Tri3 | gearfe_msh::ElementType::Tri6 => crate::quadrature::tri(4),
        _ => re.stiffness_rule,
    }
}

/// Stiffness of element `x` (nodes (r, z), in `re`'s order) for harmonic `n`
/// (Zienkiewicz, Taylor & Zhu §9.3; strains and axis conditions in [`super`]), Lamé constants
/// `lambda`, `mu`: a row-major `3 nn × 3 nn` matrix in node-major DOFs (U, V, W), its entries
/// computed for the components `comps` only (zero elsewhere). `tag` names the element in the
/// error for a non-positive Jacobian or a quadrature point at r ≤ 0.
pub fn stiffness(
    re: &RefElement,
    x: &[[f64; 2]],
    n: u32,
    lambda: f64,
    mu: f64,
    comps: &[usize],
    tag: usize,
) -> Result<Vec<f64>, FemError> {
    let nn = x.len();
    let nd = 3 * nn;
    let s = n as f64;
    let (ca, cb) = theta_weights(n);
    let mut ke = vec![0.0; nd * nd];
    let (mut sh, mut dn, mut d) = (vec![0.0; nn], vec![[0.0; 3]; nn], vec![[0.0; 2]; nn]);
    // B rows: 0 ε_r, 1 ε_θ, 2 ε_z, 3 γ_rz, 4 γ_rθ, 5 γ_zθ; columns 3a + (U, V, W).
    let mut b = vec![[0.0; 6]; nd];
    let active: Vec<usize> = (0..nd).filter(|i| comps.contains(&(i % 3))).collect();
    for &(xi, wq) in rule(re) {
        let (r, _, det) = physical(re, x, xi, &mut sh, &mut dn, &mut d).ok_or_else(|| {
            FemError::Input(format!(
                "half-section element {tag}: non-positive Jacobian (inverted or degenerate)"
            ))
        })?;
        if !(r > 0.0) {
            return Err(FemError::Input(format!(
                "half-section element {tag}: a quadrature point at r = {r:e} m ≤ 0: the half-section crosses the axis"
            )));
        }
        for a in 0..nn {
            let (nr, nz, nv) = (d[a][0], d[a][1], sh[a] / r);
            b[3 * a] = [nr, nv, 0.0, nz, -s * nv, 0.0];
            b[3 * a + 1] = [0.0, s * nv, 0.0, 0.0, nr - nv, nz];
            b[3 * a + 2] = [0.0, 0.0, nz, nr, 0.0, -s * nv];
        }
        let w = wq * det * r;
        let l2m = lambda + 2.0 * mu;
        for &i in &active {
            let bi = &b[i];
            // D B_i
            let db = [
                ca * (l2m * bi[0] + lambda * (bi[1] + bi[2])),
                ca * (l2m * bi[1] + lambda * (bi[0] + bi[2])),
                ca * (l2m * bi[2] + lambda * (bi[0] + bi[1])),
                ca * mu * bi[3],
                cb * mu * bi[4],
                cb * mu * bi[5],
            ];
            for &j in active.iter().filter(|&&j| j >= i) {
                let bj = &b[j];
                let v: f64 = (0..6).map(|k| db[k] * bj[k]).sum();
                ke[i * nd + j] += w * v;
            }
        }
    }
    for i in 0..nd {
        for j in 0..i {
            ke[i * nd + j] = ke[j * nd + i];
        }
    }
    Ok(ke)
}
