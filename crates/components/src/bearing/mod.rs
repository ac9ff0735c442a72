//! Rolling-bearing stiffness, three independent ways, each giving the same results
//! ([`ModelCurves`]): the Palmgren / Harris load distribution ([`distribution`], [`palmgren`]),
//! ISO/TS 16281's laminae ([`iso16281`]) and the 2-D FE model with real contact ([`fe`] on the
//! meshes of [`geo`]); Hertz line contact ([`hertz`]) for the mesh sizes and the checks.
//!
//! For every model and both roller phases (a roller on the operating load's line, and the load
//! line between two rollers), at the operating reaction F_op (a vector: the gear's weight share
//! plus its share of the mesh force, `components.toml`):
//! - the paper's secants ([`phase_curve`]): `k = |F| / |δ|` under the combined load,
//!   `k_x = F_x/δ_x`, `k_y = F_y/δ_y` of the same case;
//! - the tangent stiffness matrix dF/dδ (what a small vibration about the operating point sees:
//!   the LPM gets its diagonal k_xx, k_yy, the off-diagonal is reported);
//! - the load–deflection curve along F_op's direction over `load_range_n`: force, deflection
//!   along the load, secant F/δ, tangent along the load (e·K·e) and k_xx, k_yy.

pub mod distribution;
pub mod fe;
pub mod geo;
pub mod hertz;
pub mod iso16281;
pub mod outline;
pub mod palmgren;

use crate::components_file::BearingSpec;
use crate::error::ComponentsError;
use distribution::{preload_axial_approach, RollerSet, VecPoint};
use serde::Serialize;
use std::f64::consts::PI;

/// The Palmgren / Harris roller set of a catalogue bearing.
pub fn roller_set(b: &BearingSpec) -> RollerSet {
    let k_n = palmgren::roller_stiffness_coefficient(b.roller_effective_length_m);
    let n = palmgren::LINE_EXPONENT;
    let alpha = b.contact_angle_deg.to_radians();
    RollerSet {
        count: b.roller_count,
        k_n,
        exponent: n,
        contact_angle_rad: alpha,
        diametral_clearance_m: b.diametral_clearance_m,
        axial_approach_m: preload_axial_approach(
            b.roller_count,
            k_n,
            n,
            alpha,
            b.diametral_clearance_m,
            b.axial_preload_n,
        ),
        slice_drop_m: Vec::new(),
    }
}

/// The angle of the operating force from −y (rad, toward +x positive): the on-roller phase.
pub fn load_angle(b: &BearingSpec) -> f64 {
    let f = b.operating_force_n;
    f[0].atan2(-f[1])
}

/// The two roller phases relative to the operating load line: (name, φ from −y).
pub fn phases(b: &BearingSpec) -> [(&'static str, f64); 2] {
    let beta = load_angle(b);
    [
        ("on_roller", beta),
        ("straddling", beta + PI / b.roller_count as f64),
    ]
}

/// The forces of one phase's run, in this order: the operating force, then for every load of
/// the table the force along F_op's direction e; each followed by its two tangent probes
/// (+1 % of |F| along e, and across it along e⊥ = (−e_y, e_x)). 3 (1 + N) force vectors.
pub fn load_sets(b: &BearingSpec, loads_n: &[f64]) -> Vec<[f64; 2]> {
    let f = b.operating_force_n;
    let m = (f[0] * f[0] + f[1] * f[1]).sqrt();
    let e = [f[0] / m, f[1] / m];
    let mut out = Vec::new();
    for mag in std::iter::once(m).chain(loads_n.iter().copied()) {
        let base = [mag * e[0], mag * e[1]];
        let h = 0.01 * mag;
        out.push(base);
        out.push([base[0] + h * e[0], base[1] + h * e[1]]);
        out.push([base[0] - h * e[1], base[1] + h * e[0]]);
    }
    out
}

/// One point of a load–deflection curve along the operating direction e.
#[derive(Clone, Debug, Serialize)]
pub struct CurvePoint {
    pub force_n: f64,
    /// Displacement along the load, δ·e (m).
    pub deflection_m: f64,
    /// F / δ (N/m).
    pub secant_n_per_m: f64,
    /// dF/dδ along the load (N/m): e·K·e (analytical), 1/(e·C·e) from the probes (FE).
    pub tangent_n_per_m: f64,
    pub tangent_xx_n_per_m: f64,
    pub tangent_yy_n_per_m: f64,
    pub tangent_xy_n_per_m: f64,
}

/// The operating point of one phase.
#[derive(Clone, Debug, Serialize)]
pub struct OperatingPoint {
    pub force_n: [f64; 2],
    pub displacement_m: [f64; 2],
    /// Tangent dF/dδ, [[xx, xy], [yx, yy]] (N/m).
    pub tangent_n_per_m: [[f64; 2]; 2],
    /// The secant √(F_x² + F_y²) / |δ| (N/m; [`phase_curve`]).
    pub secant_n_per_m: f64,
    /// F_x/δ_x, F_y/δ_y of the same combined load (N/m; [`phase_curve`]); `None` (null) where the
    /// operating force has no component along that axis (0/δ: no stiffness is defined there).
    pub axis_secant_n_per_m: [Option<f64>; 2],
}

/// One roller phase: operating point and curve.
#[derive(Clone, Debug, Serialize)]
pub struct PhaseCurve {
    pub phase: String,
    /// φ from −y of roller 0 (rad).
    pub phase_rad: f64,
    pub operating: OperatingPoint,
    pub curve: Vec<CurvePoint>,
}

/// One model's results for one bearing.
#[derive(Clone, Debug, Serialize)]
pub struct ModelCurves {
    pub model: String,
    pub phases: Vec<PhaseCurve>,
}

impl ModelCurves {
    /// The LPM's k_x, k_y: the tangent k_xx, k_yy at the operating reaction, mean of the phases.
    pub fn lpm_tangent(&self) -> [f64; 2] {
        let n = self.phases.len() as f64;
        let s = self.phases.iter().fold([0.0; 2], |a, p| {
            let t = p.operating.tangent_n_per_m;
            [a[0] + t[0][0], a[1] + t[1][1]]
        });
        [s[0] / n, s[1] / n]
    }
}

/// A phase's results from the solved points in the order of [`load_sets`]: the secant
/// `|F|/|δ|` (Paper eq 31) with `|F| = √(F_x² + F_y²)` (Paper eq 32), `F_x/δ_x`, `F_y/δ_y`
/// (Paper eqs 33–34), the tangent and the curve. The tangent is exact for the analytical models,
/// the finite difference of the probes for the FE.
pub fn phase_curve(
    b: &BearingSpec,
    name: &str,
    phase_rad: f64,
    points: &[VecPoint],
) -> Result<PhaseCurve, ComponentsError> {
    let what = format!("bearing '{}' ({name})", b.name);
    let f = b.operating_force_n;
    let m = (f[0] * f[0] + f[1] * f[1]).sqrt();
    let e = [f[0] / m, f[1] / m];
    if points.len() < 3 || !points.len().is_multiple_of(3) {
        return Err(ComponentsError::input(what, "wrong number of solved loads"));
    }
    let mut triples = points.chunks(3).map(|t| {
        let k = tangent_of(&t[0], &t[1], &t[2]);
        (t[0].clone(), k)
    });
    let (op, (kop, _)) = triples.next().expect("checked length");
    let d = op.displacement_m;
    let dmag = (d[0] * d[0] + d[1] * d[1]).sqrt();
    let operating = OperatingPoint {
        force_n: op.force_n,
        displacement_m: d,
        tangent_n_per_m: kop,
        secant_n_per_m: m / dmag,
        // F_i / δ_i, undefined (None) for an axis the force has no component on.
        axis_secant_n_per_m: [0, 1].map(|i| {
            let k = op.force_n[i] / d[i];
            (op.force_n[i] != 0.0 && k.is_finite()).then_some(k)
        }),
    };
    let mut curve = Vec::new();
    for (p, (k, along)) in triples {
        let fm = (p.force_n[0].powi(2) + p.force_n[1].powi(2)).sqrt();
        let dl = p.displacement_m[0] * e[0] + p.displacement_m[1] * e[1];
        if dl.is_nan() || dl <= 0.0 {
            return Err(ComponentsError::input(
                what,
                format!("non-positive deflection {dl:e} m at {fm} N"),
            ));
        }
        curve.push(CurvePoint {
            force_n: fm,
            deflection_m: dl,
            secant_n_per_m: fm / dl,
            tangent_n_per_m: along.unwrap_or(
                e[0] * (k[0][0] * e[0] + k[0][1] * e[1]) + e[1] * (k[1][0] * e[0] + k[1][1] * e[1]),
            ),
            tangent_xx_n_per_m: k[0][0],
            tangent_yy_n_per_m: k[1][1],
            tangent_xy_n_per_m: 0.5 * (k[0][1] + k[1][0]),
        });
    }
    Ok(PhaseCurve {
        phase: name.to_string(),
        phase_rad,
        operating,
        curve,
    })
}

/// The tangent dF/dδ from a point and its two probes (+h along e, +h along e⊥): the inverse of
/// the finite-difference compliance in the (e, e⊥) frame, rotated to x, y, and the tangent
/// along the load 1/c_ee (dF/dδ along e with the ring free across). Analytical models pass
/// their exact tangent in `p.tangent_n_per_m` and it is used as it is (the FE passes zeros).
fn tangent_of(p: &VecPoint, pe: &VecPoint, pp: &VecPoint) -> ([[f64; 2]; 2], Option<f64>) {
    let t = p.tangent_n_per_m;
    if t[0][0] != 0.0 || t[1][1] != 0.0 {
        return (t, None);
    }
    let d = |a: &VecPoint| {
        [
            a.displacement_m[0] - p.displacement_m[0],
            a.displacement_m[1] - p.displacement_m[1],
        ]
    };
    let df = |a: &VecPoint| [a.force_n[0] - p.force_n[0], a.force_n[1] - p.force_n[1]];
    let h = df(pe)[0].hypot(df(pe)[1]);
    let e = [df(pe)[0] / h, df(pe)[1] / h];
    let q = [-e[1], e[0]];
    let (de, dq) = (d(pe), d(pp));
    // Compliance in the (e, q) frame: column j = response to a unit force along j.
    let c = [
        [
            (de[0] * e[0] + de[1] * e[1]) / h,
            (dq[0] * e[0] + dq[1] * e[1]) / h,
        ],
        [
            (de[0] * q[0] + de[1] * q[1]) / h,
            (dq[0] * q[0] + dq[1] * q[1]) / h,
        ],
    ];
    let det = c[0][0] * c[1][1] - c[0][1] * c[1][0];
    let k = [
        [c[1][1] / det, -c[0][1] / det],
        [-c[1][0] / det, c[0][0] / det],
    ];
    // Rotate K from (e, q) to (x, y): R = [e q] columns.
    let r = [[e[0], q[0]], [e[1], q[1]]];
    let mut out = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            for a in 0..2 {
                for b in 0..2 {
                    out[i][j] += r[i][a] * k[a][b] * r[j][b];
                }
            }
        }
    }
    (out, Some(1.0 / c[0][0]))
}

/// An analytical model's curves (both phases) from its roller set, at the loads `loads_n`.
pub fn analytical_curves(
    b: &BearingSpec,
    set: &RollerSet,
    model: &str,
    loads_n: &[f64],
) -> Result<ModelCurves, ComponentsError> {
    let what = format!("bearing '{}' ({model})", b.name);
    let sets = load_sets(b, loads_n);
    let mut phases_out = Vec::new();
    for (name, phi) in phases(b) {
        let pts = sets
            .iter()
            .map(|&f| set.solve_force(f, phi, &what))
            .collect::<Result<Vec<_>, _>>()?;
        phases_out.push(phase_curve(b, name, phi, &pts)?);
    }
    Ok(ModelCurves {
        model: model.to_string(),
        phases: phases_out,
    })
}

/// The three analytical models of `b` at the loads `loads_n`: Palmgren / Harris, ISO/TS 16281
/// with straight rollers, ISO/TS 16281 with its default logarithmic profile.
pub fn analytical_models_at(
    b: &BearingSpec,
    loads_n: &[f64],
) -> Result<Vec<ModelCurves>, ComponentsError> {
    Ok(vec![
        analytical_curves(b, &roller_set(b), "palmgren", loads_n)?,
        analytical_curves(
            b,
            &iso16281::iso_roller_set(b, false),
            "iso16281_straight",
            loads_n,
        )?,
        analytical_curves(
            b,
            &iso16281::iso_roller_set(b, true),
            "iso16281_profiled",
            loads_n,
        )?,
    ])
}

/// [`analytical_models_at`] over the components file's `load_range_n`.
pub fn analytical_models(b: &BearingSpec) -> Result<Vec<ModelCurves>, ComponentsError> {
    analytical_models_at(b, &b.load_range_n)
}
