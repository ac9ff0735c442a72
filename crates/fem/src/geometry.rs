//! Isoparametric mapping: Jacobians, physical gradients, facet measures and normals.

use crate::element::RefElement;

/// Shape functions tabulated at one natural point.
#[derive(Clone, Debug)]
pub struct Tabulated {
    /// Values N_a.
    pub n: Vec<f64>,
    /// Natural derivatives ∂N_a/∂ξ_k.
    pub dn: Vec<[f64; 3]>,
}

/// Tabulates the shape functions of `re` at `xi`.
pub fn tabulate(re: &RefElement, xi: [f64; 3]) -> Tabulated {
    let nn = re.num_nodes();
    let mut t = Tabulated {
        n: vec![0.0; nn],
        dn: vec![[0.0; 3]; nn],
    };
    (re.shape)(xi, &mut t.n, &mut t.dn);
    t
}

/// Physical gradients `g[a][j] = ∂N_a/∂x_j` of a solid element of dimension `d` (2 or 3) and
/// the Jacobian determinant, from node coordinates `x`.
pub fn gradients(d: usize, x: &[[f64; 3]], t: &Tabulated, g: &mut [[f64; 3]]) -> f64 {
    // J[k][j] = ∂x_k/∂ξ_j
    let mut j = [[0.0; 3]; 3];
    for (a, xa) in x.iter().enumerate() {
        for k in 0..d {
            for l in 0..d {
                j[k][l] += xa[k] * t.dn[a][l];
            }
        }
    }
    let (det, inv) = if d == 3 {
        let det = j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1])
            - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0])
            + j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
        let r = 1.0 / det;
        let inv = [
            [
                (j[1][1] * j[2][2] - j[1][2] * j[2][1]) * r,
                (j[0][2] * j[2][1] - j[0][1] * j[2][2]) * r,
                (j[0][1] * j[1][2] - j[0][2] * j[1][1]) * r,
            ],
            [
                (j[1][2] * j[2][0] - j[1][0] * j[2][2]) * r,
                (j[0][0] * j[2][2] - j[0][2] * j[2][0]) * r,
                (j[0][2] * j[1][0] - j[0][0] * j[1][2]) * r,
            ],
            [
                (j[1][0] * j[2][1] - j[1][1] * j[2][0]) * r,
                (j[0][1] * j[2][0] - j[0][0] * j[2][1]) * r,
                (j[0][0] * j[1][1] - j[0][1] * j[1][0]) * r,
            ],
        ];
        (det, inv)
    } else {
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        let r = 1.0 / det;
        let inv = [
            [j[1][1] * r, -j[0][1] * r, 0.0],
            [-j[1][0] * r, j[0][0] * r, 0.0],
            [0.0; 3],
        ];
        (det, inv)
    };
    // ∂N/∂x_j = Σ_l ∂N/∂ξ_l (J⁻¹)_{l j}
    for (a, ga) in g.iter_mut().enumerate() {
        *ga = [0.0; 3];
        for jj in 0..d {
            ga[jj] = (0..d).map(|l| t.dn[a][l] * inv[l][jj]).sum();
        }
    }
    det
}

/// Position `Σ N_a x_a` at a tabulated point.
pub fn position(x: &[[f64; 3]], t: &Tabulated) -> [f64; 3] {
    let mut p = [0.0; 3];
    for (a, xa) in x.iter().enumerate() {
        for k in 0..3 {
            p[k] += t.n[a] * xa[k];
        }
    }
    p
}

/// Measure density and unit normal of a facet (a line in 2-D, a surface in 3-D) at a point:
/// `dA = |∂x/∂ξ × ∂x/∂η| dξ dη` (surface) or `dL = |∂x/∂ξ| dξ` (line, normal in the xy-plane,
/// rotated −90° from the tangent). The normal's sign follows the facet's node order.
pub fn facet_measure(facet_dim: usize, x: &[[f64; 3]], t: &Tabulated) -> (f64, [f64; 3]) {
    let mut a = [0.0; 3];
    let mut b = [0.0; 3];
    for (i, xi) in x.iter().enumerate() {
        for k in 0..3 {
            a[k] += xi[k] * t.dn[i][0];
            b[k] += xi[k] * t.dn[i][1];
        }
    }
    if facet_dim == 1 {
        let len = norm_of(&a[..2]);
        (len, [a[1] / len, -a[0] / len, 0.0])
    } else {
        let c = cross(a, b);
        let len = norm(c);
        (len, [c[0] / len, c[1] / len, c[2] / len])
    }
}

/// Cross product.
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Dot product.
pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Euclidean norm, without overflow or underflow: `sqrt(a·a)` when the sum of squares is a
/// normal finite number (the common case, bit for bit), else the same norm scaled by the
/// largest component, `m·sqrt(Σ (a_i/m)²)`, so `[1e-200, 0, 0]` has norm 1e-200 and
/// `[1e200, 0, 0]` norm 1e200. NaN in, NaN out.
pub fn norm(a: [f64; 3]) -> f64 {
    norm_of(&a)
}

/// [`norm`] of a vector of any length.
pub fn norm_of(a: &[f64]) -> f64 {
    let s: f64 = a.iter().map(|x| x * x).sum();
    if s.is_finite() && s >= f64::MIN_POSITIVE {
        return s.sqrt();
    }
    if a.iter().any(|x| x.is_nan()) {
        return f64::NAN;
    }
    let m = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if m == 0.0 || m.is_infinite() {
        return m;
    }
    m * a.iter().map(|x| (x / m) * (x / m)).sum::<f64>().sqrt()
}

/// `a − b`.
pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
