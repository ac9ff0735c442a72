//! The axisymmetric model of a stepped shaft: a structured quad8 half-section made in memory
//! from the components file's segments (so it is always the geometry the file gives now), and
//! the torsion, bending, axial and tilt cases in Fourier-harmonic form
//! ([`gearfe_fem::harmonic`]).
//!
//! Half-section: the corner lines along r are 0, every segment radius, and between two
//! consecutive radii ceil(Δr / h) equal steps; along z every segment is split into
//! ceil(L / h) equal steps. A segment of radius R has the elements of the radial steps below R,
//! so neighbouring segments share their nodes up to the smaller radius (conforming at every
//! step) and each segment's lateral face r = R is a row of line3 edges.
//!
//! The set-up means exactly what the 3-D model's does ([`super::torsion`], [`super::bending`]):
//! every seat a distributing coupling (the ring form of [`gearfe_fem::harmonic::ring`]) with its
//! reference point on the axis at the seat's centre; the react seat held in rz and z
//! (harmonic 0), every bearing seat a radial pin, its mean radial translation held, free to tilt
//! (harmonic 1). The harmonics are uncoupled for a body of revolution, so
//! - torsion (harmonic 0, u_θ): torque T on the load seat, twist = θ_z(load) − θ_z(react);
//! - the mesh force of the torsion positions is harmonic 1 and does not couple into torsion:
//!   the twist at every position is the pure-torque twist (spread 0), the output fields kept;
//! - bending (harmonic 1): the radial force on each gear seat; δx = u_x of its reference point,
//!   and δy = δx (the antisymmetric family has the same stiffness);
//! - axial (harmonic 0, u_r, u_z): the force along z on each gear seat, reacted by the react
//!   seat's axial hold: k_axial = F / u_z (none at the react seat itself);
//! - tilt (harmonic 1): a moment about y on each gear seat, the bearing seats pinned:
//!   k_tilt = M / θ_y.
//!
//! One factorization per system (torsion, axial, harmonic 1); all cases of a system are solved
//! as one block.

use super::bending::ShaftBending;
use super::fe::ShaftFe;
use crate::components_file::{MaterialSpec, SegmentRole, ShaftSpec};
use crate::error::ComponentsError;
use gearfe_fem::harmonic::{HarmonicSystem, Ring, Section, U, V, W};
use gearfe_msh::ElementType;
use serde::Serialize;

/// The structured half-section and each segment's lateral face.
#[derive(Clone, Debug)]
pub struct HalfSection {
    pub section: Section,
    /// Per segment, in order: its lateral face r = R as line3 edges `[end, end, middle]`.
    pub faces: Vec<Vec<Vec<usize>>>,
    /// The end faces z = 0 and z = L, as line3 edges.
    pub ends: [Vec<Vec<usize>>; 2],
}

/// The structured quad8 half-section of `shaft` with element size `h` (m) (module doc).
pub fn half_section(shaft: &ShaftSpec, h: f64) -> Result<HalfSection, ComponentsError> {
    let what = format!("shaft '{}': half-section", shaft.name);
    if !(h.is_finite() && h > 0.0) {
        return Err(ComponentsError::input(
            what,
            format!("element size {h} m: expected a positive number"),
        ));
    }
    let radii = shaft.radii();
    let mut r = vec![0.0];
    let mut line_of_radius = vec![0usize];
    for w in radii.windows(2) {
        let k = ((w[1] - w[0]) / h).ceil().max(1.0) as usize;
        for i in 1..=k {
            r.push(if i == k {
                w[1]
            } else {
                w[0] + (w[1] - w[0]) * i as f64 / k as f64
            });
        }
        line_of_radius.push(r.len() - 1);
    }
    let mut z = vec![0.0];
    let mut seg_of = Vec::new(); // segment of each axial step
    for (s, g) in shaft.segments.iter().enumerate() {
        let z0 = z[z.len() - 1];
        let k = (g.length_m / h).ceil().max(1.0) as usize;
        for i in 1..=k {
            z.push(z0 + g.length_m * i as f64 / k as f64);
            seg_of.push(s);
        }
    }
    let nr_of = |s: usize| {
        let k = radii.partition_point(|&x| x < 0.5 * shaft.segments[s].diameter_m);
        line_of_radius[k]
    };
    let (ci, cj) = (2 * (r.len() - 1) + 1, 2 * (z.len() - 1) + 1);
    let coord = |v: &[f64], k: usize| {
        if k.is_multiple_of(2) {
            v[k / 2]
        } else {
            0.5 * (v[k / 2] + v[k / 2 + 1])
        }
    };
    let mut id = vec![usize::MAX; ci * cj];
    let mut nodes = Vec::new();
    let mut elements = Vec::new();
    let mut node = |i: usize, j: usize, nodes: &mut Vec<[f64; 2]>| {
        let k = j * ci + i;
        if id[k] == usize::MAX {
            id[k] = nodes.len();
            nodes.push([coord(&r, i), coord(&z, j)]);
        }
        id[k]
    };
    let mut faces = vec![Vec::new(); shaft.segments.len()];
    for (j, &s) in seg_of.iter().enumerate() {
        let nr = nr_of(s);
        let j0 = 2 * j;
        for i in 0..nr {
            let i0 = 2 * i;
            let e = [
                (i0, j0),
                (i0 + 2, j0),
                (i0 + 2, j0 + 2),
                (i0, j0 + 2),
                (i0 + 1, j0),
                (i0 + 2, j0 + 1),
                (i0 + 1, j0 + 2),
                (i0, j0 + 1),
            ]
            .map(|(a, b)| node(a, b, &mut nodes));
            elements.push((ElementType::Quad8, e.to_vec()));
        }
        let t = 2 * nr;
        faces[s].push(vec![
            node(t, j0, &mut nodes),
            node(t, j0 + 2, &mut nodes),
            node(t, j0 + 1, &mut nodes),
        ]);
    }
    let last = 2 * (z.len() - 1);
    let ends = [(0, 0), (last, shaft.segments.len() - 1)].map(|(j, s)| {
        (0..nr_of(s))
            .map(|i| {
                vec![
                    node(2 * i, j, &mut nodes),
                    node(2 * i + 2, j, &mut nodes),
                    node(2 * i + 1, j, &mut nodes),
                ]
            })
            .collect::<Vec<_>>()
    });
    let section = Section::new(nodes, elements, &what).map_err(ComponentsError::fem(what))?;
    Ok(HalfSection {
        section,
        faces,
        ends,
    })
}

/// Twist (rad) of `shaft` under its torque between two rings of its half-section of element
/// size `h`: the load seat's against the react seat's (`end_faces = false`: the torsion case of
/// [`shaft_axisym`]), or the end face z = L against the end face z = 0 (`true`), the second ring
/// held in rotation. Returns (twist, unknowns).
pub fn twist(
    shaft: &ShaftSpec,
    material: &MaterialSpec,
    h: f64,
    end_faces: bool,
) -> Result<(f64, usize), ComponentsError> {
    let what = format!("shaft '{}' (axisymmetric torsion)", shaft.name);
    let hs = half_section(shaft, h)?;
    let sec = &hs.section;
    let face = |name: &str| -> Result<Ring, ComponentsError> {
        let i = shaft
            .segments
            .iter()
            .position(|g| g.name == name)
            .ok_or_else(|| ComponentsError::input(what.clone(), format!("no segment '{name}'")))?;
        Ring::new(sec, &hs.faces[i], &format!("{what}, seat '{name}'"))
            .map_err(ComponentsError::fem(what.clone()))
    };
    let (a, b) = if end_faces {
        let r = |k: usize| {
            Ring::new(sec, &hs.ends[k], &format!("{what}, end_{k}"))
                .map_err(ComponentsError::fem(what.clone()))
        };
        (r(1)?, r(0)?)
    } else {
        (face(&shaft.load_seat)?, face(&shaft.react_seat)?)
    };
    ring_twist(sec, &material.fem(), &a, &b, shaft.torque_n_m)
        .map_err(|e| ComponentsError::fem(what.clone())(e))
}

/// Harmonic 0 torsion: the twist θ_z(a) − θ_z(b) (rad) under the torque `t` on ring `a`, ring
/// `b` held in rotation, and the unknowns of the system.
fn ring_twist(
    sec: &Section,
    material: &gearfe_fem::Material,
    a: &Ring,
    b: &Ring,
    t: f64,
) -> Result<(f64, usize), gearfe_fem::FemError> {
    let sys = HarmonicSystem::new(sec, material, 0, &[V])?;
    let q = sys.solve(&[a.twist().load(t, sys.n_full())], &[b.twist()])?;
    Ok((
        a.twist().apply(&q[0]) - b.twist().apply(&q[0]),
        sys.equations,
    ))
}

/// Axial and tilt stiffness at one gear seat (for a 6-DOF shaft model).
#[derive(Clone, Debug, Serialize)]
pub struct SeatAxialTilt {
    /// The gear seat (segment name).
    pub seat: String,
    /// F / u_z under an axial force on the seat, reacted at the react seat (N/m); `None` at
    /// the react seat, which is the axial hold.
    pub axial_n_per_m: Option<f64>,
    /// M / θ_y under a moment about a transverse axis on the seat, bearing seats pinned
    /// (N·m/rad).
    pub tilt_n_m_per_rad: f64,
    /// The cross terms of the seat's 2 × 2 lateral flexibility: θ_y per unit force and u_x
    /// per unit moment (equal by Maxwell–Betti reciprocity; rad/N and m/(N·m)).
    pub cross_rad_per_n: [f64; 2],
}

/// The axisymmetric model's results: what [`super::fe::shaft_fe`] gives, plus the axial and
/// tilt stiffness at the gear seats.
#[derive(Clone, Debug)]
pub struct AxisymFe {
    pub fe: ShaftFe,
    pub axial_tilt: Vec<SeatAxialTilt>,
    /// Quad8 elements of the half-section.
    pub elements: usize,
}

/// Runs every case of `shaft` on its half-section of element size `h` (m) (module doc).
pub fn shaft_axisym(
    shaft: &ShaftSpec,
    material: &MaterialSpec,
    h: f64,
) -> Result<AxisymFe, ComponentsError> {
    let what = format!("shaft '{}' (axisymmetric)", shaft.name);
    let hs = half_section(shaft, h)?;
    let sec = &hs.section;
    let mut rings = Vec::new();
    let mut z0 = 0.0;
    for (s, g) in shaft.segments.iter().enumerate() {
        let ring = Ring::new(sec, &hs.faces[s], &format!("{what}, seat '{}'", g.name))
            .map_err(ComponentsError::fem(what.clone()))?;
        rings.push((g, z0 + 0.5 * g.length_m, ring));
        z0 += g.length_m;
    }
    let ring = |name: &str| {
        rings
            .iter()
            .find(|(g, _, _)| g.name == name)
            .ok_or_else(|| ComponentsError::input(what.clone(), format!("no segment '{name}'")))
    };
    let (load, react) = (ring(&shaft.load_seat)?, ring(&shaft.react_seat)?);
    let gears: Vec<_> = rings
        .iter()
        .filter(|(g, _, _)| g.role == SegmentRole::Gear)
        .collect();
    let bearings: Vec<_> = rings
        .iter()
        .filter(|(g, _, _)| g.role == SegmentRole::Bearing)
        .map(|(_, zc, r)| r.lateral(*zc))
        .collect();
    let mat = material.fem();
    let fem = |e| ComponentsError::fem(what.clone())(e);
    let (t, fb) = (shaft.torque_n_m, shaft.bending_force_n);
    // The three systems are independent: each factored and solved on its own thread (their
    // results do not depend on the order).
    let torsion_case = || ring_twist(sec, &mat, &load.2, &react.2, t);
    let axial_case = || -> Result<(Vec<Vec<f64>>, usize), gearfe_fem::FemError> {
        let ax = HarmonicSystem::new(sec, &mat, 0, &[U, W])?;
        let loads: Vec<Vec<f64>> = gears
            .iter()
            .map(|(_, _, r)| r.axial().load(fb, ax.n_full()))
            .collect();
        Ok((ax.solve(&loads, &[react.2.axial()])?, ax.equations))
    };
    // Harmonic 1: bending force and unit moment per gear seat.
    let lateral_case = || -> Result<(Vec<Vec<f64>>, usize), gearfe_fem::FemError> {
        let h1 = HarmonicSystem::new(sec, &mat, 1, &[U, V, W])?;
        let mut loads = Vec::new();
        for (_, zc, r) in &gears {
            loads.push(r.lateral(*zc).load(fb, h1.n_full()));
            loads.push(r.tilt().load(1.0, h1.n_full()));
        }
        Ok((h1.solve(&loads, &bearings)?, h1.equations))
    };
    let (tr, ar, lr) = std::thread::scope(|sc| {
        let a = sc.spawn(axial_case);
        let l = sc.spawn(lateral_case);
        let tr = torsion_case();
        (tr, a.join(), l.join())
    });
    let joined = |what: &str| {
        ComponentsError::input(what.to_string(), "the solver thread panicked".to_string())
    };
    let (twist, n0) = tr.map_err(fem)?;
    let (qa, na) = ar.map_err(|_| joined(&what))?.map_err(fem)?;
    let (q1, n1) = lr.map_err(|_| joined(&what))?.map_err(fem)?;
    let n = shaft.positions;
    let position_deg: Vec<f64> = (0..n).map(|k| 360.0 * k as f64 / n as f64).collect();
    let unknowns = n0 + na + n1;
    let torsion =
        super::torsion::from_twists(shaft, material, position_deg, &vec![twist; n + 1], unknowns)?;
    let mut seats = Vec::new();
    let mut axial_tilt = Vec::new();
    for (i, (g, zc, r)) in gears.iter().enumerate() {
        let d = r.lateral(*zc).apply(&q1[2 * i]);
        seats.push(super::fe::seat_bending(
            shaft,
            material,
            &g.name,
            fb,
            [d, d],
        )?);
        let th = r.tilt().apply(&q1[2 * i + 1]);
        let uz = r.axial().apply(&qa[i]);
        let is_react = g.name == shaft.react_seat;
        if !(th.is_finite() && th > 0.0) || !(is_react || uz.is_finite() && uz > 0.0) {
            return Err(ComponentsError::input(
                format!("{what} at '{}'", g.name),
                format!("non-positive tilt {th:e} rad or axial displacement {uz:e} m"),
            ));
        }
        axial_tilt.push(SeatAxialTilt {
            seat: g.name.clone(),
            axial_n_per_m: (!is_react).then(|| fb / uz),
            tilt_n_m_per_rad: 1.0 / th,
            cross_rad_per_n: [
                r.tilt().apply(&q1[2 * i]) / fb,
                r.lateral(*zc).apply(&q1[2 * i + 1]),
            ],
        });
    }
    Ok(AxisymFe {
        fe: ShaftFe {
            torsion,
            bending: ShaftBending {
                name: shaft.name.clone(),
                seats,
            },
        },
        axial_tilt,
        elements: sec.elements.len(),
    })
}
