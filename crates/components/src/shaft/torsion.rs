//! Torsional stiffness of a shaft between its two gear seats (paper eqs 29–30), by FE.
//!
//! Set-up (as in the paper, the torque is applied at one gear seat and reacted at the other):
//! - both gear seats are tied to reference points on the axis by **distributing** couplings
//!   (`CouplingKind::Distributing`): the hub's torque reaches the seat as a shear flow while the
//!   seat surface stays free to warp and to breathe. A rigid coupling would stiffen the seat
//!   (a rigid ring around the shaft) and so overestimate k_t by the seat's own twist; a gear hub
//!   shrunk on a shaft is neither, but a hub does not stop its bore from warping, and the
//!   distributing coupling's rotation is the seat's least-squares mean rotation;
//! - the react seat's reference point is held in rotation about the axis and axially (rz, z);
//! - every bearing seat is a radial pin: a distributing coupling whose reference point (on the
//!   axis at the seat's centre) is held in x and y only, so the seat's mean radial translation
//!   is zero while it stays free to twist, tilt and ovalize. A rolling bearing carries radial
//!   load and no torque; its tilt stiffness (roller line contacts over ~10 mm) is some 100×
//!   below the shaft's, so it is a pin for bending too — and its own radial compliance is the
//!   bearing model's, added in series ([`crate::support`]). (Holding every seat node radially
//!   would clamp the seat against tilt and make the short gear spans 2–3× too stiff in
//!   bending; the axial location is the react point's.)
//! - load: the torque T about the axis on the load seat's reference point, plus, at each of
//!   `positions` angular positions φ_k = 360°·k/N of the mesh point, the tangential mesh force
//!   T/r_p that comes with it (so the bearings react a rotating radial load).
//!
//! Twist: the rotation rz of the load seat's reference point minus that of the react seat (0):
//! it is work-conjugate to the applied torque (the torque does work T·rz on it). **Not** eq 30's
//! `θ = sin(δ/L)`: δ is a tangential displacement at some radius r, so the kinematic twist is
//! `atan(δ/r) ≈ δ/r`; dividing by the length L gives a shear strain (rad), not a twist, and is off
//! by the factor r/L (for r = 20 mm, L = 200 mm a factor 10); the sine of it has no meaning.
//!
//! k_t = T/θ per position; mean and relative spread (max − min)/mean. For an axisymmetric shaft
//! the spread is only the mesh's lack of exact axial symmetry (the radial mesh force bends the
//! shaft but bending does not couple into torsion of a body of revolution).

use crate::components_file::{MaterialSpec, SegmentRole, ShaftSpec};
use crate::error::ComponentsError;
use gearfe_fem::{Analysis, CouplingKind, Model};
use gearfe_msh::Mesh;
use serde::Serialize;

/// Torsional stiffness per load position.
#[derive(Clone, Debug, Serialize)]
pub struct ShaftTorsion {
    /// Shaft name.
    pub name: String,
    /// Torque (N·m).
    pub torque_n_m: f64,
    /// k_t under the pure torque, without mesh force (N·m/rad).
    pub pure_torque_n_m_per_rad: f64,
    /// Angular positions of the mesh point (deg).
    pub position_deg: Vec<f64>,
    /// Twist at each position (rad).
    pub twist_rad: Vec<f64>,
    /// k_t at each position (N·m/rad).
    pub k_n_m_per_rad: Vec<f64>,
    /// Mean of `k_n_m_per_rad`.
    pub mean_n_m_per_rad: f64,
    /// (max − min) / mean of `k_n_m_per_rad`.
    pub spread_rel: f64,
    /// Seat-to-seat beam reference 1 / (Σ L/(G J) + seats/3) (N·m/rad).
    pub beam_n_m_per_rad: f64,
    /// The beam reference's compliance segment by segment along the torque path.
    pub path: Vec<super::beam::PathSegment>,
    /// Unknowns of the FE system.
    pub unknowns: usize,
}

/// Reads a mesh, naming the file in the error.
pub fn read_mesh(path: &std::path::Path) -> Result<Mesh, ComponentsError> {
    gearfe_msh::read(path).map_err(|e| ComponentsError::Mesh {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}

/// The shaft model with its supports: returns the model and the (load, react) couplings.
pub fn supported_model<'a>(
    shaft: &ShaftSpec,
    mesh: &'a Mesh,
    material: &MaterialSpec,
) -> Result<(Model<'a>, usize, usize), ComponentsError> {
    let what = format!("shaft '{}'", shaft.name);
    let mut m = Model::new(mesh, Analysis::Solid3d, material.fem(), 1.0)
        .map_err(ComponentsError::fem(what.clone()))?;
    let centre = |name: &str| {
        shaft
            .span(name)
            .map(|(a, b)| [0.0, 0.0, 0.5 * (a + b)])
            .ok_or_else(|| ComponentsError::input(what.clone(), format!("no segment '{name}'")))
    };
    let load = m
        .couple(
            "load_seat",
            &shaft.load_seat,
            CouplingKind::Distributing,
            centre(&shaft.load_seat)?,
        )
        .map_err(ComponentsError::fem(format!("{what}, load seat")))?;
    let react = m
        .couple(
            "react_seat",
            &shaft.react_seat,
            CouplingKind::Distributing,
            centre(&shaft.react_seat)?,
        )
        .map_err(ComponentsError::fem(format!("{what}, react seat")))?;
    m.fix_ref(react, &[2, 5])
        .map_err(ComponentsError::fem(format!("{what}, react seat")))?;
    for s in shaft
        .segments
        .iter()
        .filter(|s| s.role == SegmentRole::Bearing)
    {
        let k = m
            .couple(
                &format!("bearing_{}", s.name),
                &s.name,
                CouplingKind::Distributing,
                centre(&s.name)?,
            )
            .map_err(ComponentsError::fem(format!(
                "{what}, bearing seat '{}'",
                s.name
            )))?;
        m.fix_ref(k, &[0, 1]).map_err(ComponentsError::fem(format!(
            "{what}, bearing seat '{}'",
            s.name
        )))?;
    }
    Ok((m, load, react))
}

/// FE torsional stiffness `k_t = T/θ` of `shaft` (Paper eq 29); the bending cases of
/// [`super::fe::shaft_fe`] come with it on the same factorization. θ is the load seat's
/// work-conjugate rotation, not Paper eq 30's `sin(δ/L)` (module doc).
pub fn shaft_torsion(
    shaft: &ShaftSpec,
    mesh: &Mesh,
    material: &MaterialSpec,
) -> Result<ShaftTorsion, ComponentsError> {
    Ok(super::fe::shaft_fe(shaft, mesh, material)?.torsion)
}

/// The torsion result from the twists of the pure-torque case (`twist[0]`) and of the
/// positions (`twist[1..]`); `unknowns` is the FE system size.
pub(crate) fn from_twists(
    shaft: &ShaftSpec,
    material: &MaterialSpec,
    position_deg: Vec<f64>,
    twist: &[f64],
    unknowns: usize,
) -> Result<ShaftTorsion, ComponentsError> {
    let what = format!("shaft '{}'", shaft.name);
    if let Some(bad) = twist.iter().find(|th| !(th.is_finite() && **th > 0.0)) {
        return Err(ComponentsError::input(
            what,
            format!("non-positive twist {bad:e} rad: check the seats and the supports"),
        ));
    }
    let t = shaft.torque_n_m;
    let n = position_deg.len();
    let k: Vec<f64> = twist[1..].iter().map(|th| t / th).collect();
    let mean = k.iter().sum::<f64>() / n as f64;
    let (lo, hi) = k
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &v| (l.min(v), h.max(v)));
    let beam = seat_to_seat(shaft, material)?;
    Ok(ShaftTorsion {
        name: shaft.name.clone(),
        torque_n_m: t,
        pure_torque_n_m_per_rad: t / twist[0],
        position_deg,
        twist_rad: twist[1..].to_vec(),
        k_n_m_per_rad: k,
        mean_n_m_per_rad: mean,
        spread_rel: (hi - lo) / mean,
        beam_n_m_per_rad: 1.0 / beam,
        path: super::beam::torque_path(shaft, material).unwrap_or_default(),
        unknowns,
    })
}

fn seat_to_seat(shaft: &ShaftSpec, material: &MaterialSpec) -> Result<f64, ComponentsError> {
    super::beam::seat_to_seat_torsion_compliance(shaft, material)
        .ok_or_else(|| ComponentsError::input(format!("shaft '{}'", shaft.name), "seats not found"))
}
