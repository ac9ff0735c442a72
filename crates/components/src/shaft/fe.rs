//! One FE model per shaft for everything the LPM needs from it: the torsion cases of
//! [`super::torsion`] (pure torque and the angular positions of the mesh force) and the bending
//! cases of [`super::bending`] (a radial force along x and along y at every gear seat), solved
//! with one assembly and one factorization.

use super::bending::{SeatBending, ShaftBending};
use super::torsion::{supported_model, ShaftTorsion};
use crate::components_file::{ComponentsFile, MaterialSpec, SegmentRole, ShaftModel, ShaftSpec};
use crate::error::ComponentsError;
use crate::meshes::{ensure_mesh, geo_of, Meshing};
use gearfe_fem::{assemble, factorize, solve, CouplingKind, LoadCase, LoadKind};
use gearfe_msh::Mesh;

/// Torsion and bending of one shaft.
#[derive(Clone, Debug)]
pub struct ShaftFe {
    pub torsion: ShaftTorsion,
    pub bending: ShaftBending,
}

/// One shaft by the model its components file chooses (`model`).
#[derive(Clone, Debug)]
pub struct ShaftRun {
    pub fe: ShaftFe,
    pub model: ShaftModel,
    /// Axial and tilt stiffness at the gear seats (the axisymmetric model only; empty for 3-D).
    pub axial_tilt: Vec<super::axisym::SeatAxialTilt>,
}

/// Runs `shaft` of components file `c` with its `model`: the axisymmetric harmonic model
/// ([`super::axisym`], no mesh file), or the 3-D model on its mesh made fresh by `meshing`.
pub fn shaft_run(
    c: &ComponentsFile,
    shaft: &ShaftSpec,
    meshing: &Meshing,
) -> Result<ShaftRun, ComponentsError> {
    match shaft.model {
        ShaftModel::Axisymmetric => {
            let h = shaft
                .axisymmetric
                .as_ref()
                .ok_or_else(|| {
                    ComponentsError::input(
                        format!("shaft '{}': axisymmetric", shaft.name),
                        "missing: model = \"axisymmetric\" needs `axisymmetric = { element_size_m = ... }`",
                    )
                })?
                .element_size_m;
            let r = super::axisym::shaft_axisym(shaft, &c.material, h)?;
            Ok(ShaftRun {
                fe: r.fe,
                model: shaft.model,
                axial_tilt: r.axial_tilt,
            })
        }
        ShaftModel::Solid3d => {
            let mesh = shaft_mesh(c, shaft, meshing)?;
            Ok(ShaftRun {
                fe: shaft_fe(shaft, &mesh, &c.material)?,
                model: shaft.model,
                axial_tilt: Vec::new(),
            })
        }
    }
}

/// The mesh of `shaft` (`mesh` of the components file `c`), made fresh first: the `.geo` beside
/// it must be what [`super::geo::shaft_geo`] gives for the shaft now, else the mesh is made with
/// gmsh or refused ([`crate::meshes`]).
pub fn shaft_mesh(
    c: &ComponentsFile,
    shaft: &ShaftSpec,
    meshing: &Meshing,
) -> Result<Mesh, ComponentsError> {
    let msh = c.path(&shaft.mesh);
    let text = super::geo::shaft_geo(shaft);
    ensure_mesh(meshing, &msh, &geo_of(&msh), &text, 3)?;
    super::torsion::read_mesh(&msh)
}

/// Runs the torsion and bending cases of `shaft` on one factorization.
pub fn shaft_fe(
    shaft: &ShaftSpec,
    mesh: &Mesh,
    material: &MaterialSpec,
) -> Result<ShaftFe, ComponentsError> {
    let what = format!("shaft '{}'", shaft.name);
    let (mut m, load, react) = supported_model(shaft, mesh, material)?;
    // Every gear seat has a coupling: the load and react seats' from the torsion set-up, a free
    // distributing one for any other.
    let mut seats = Vec::new();
    let mut z = 0.0;
    for s in &shaft.segments {
        let zc = z + 0.5 * s.length_m;
        z += s.length_m;
        if s.role != SegmentRole::Gear {
            continue;
        }
        let k = if s.name == shaft.load_seat {
            load
        } else if s.name == shaft.react_seat {
            react
        } else {
            m.couple(
                &format!("seat_{}", s.name),
                &s.name,
                CouplingKind::Distributing,
                [0.0, 0.0, zc],
            )
            .map_err(ComponentsError::fem(format!("{what}, seat '{}'", s.name)))?
        };
        seats.push((s.name.clone(), k));
    }
    let t = shaft.torque_n_m;
    let ft = t / shaft.load_gear_pitch_radius_m;
    let n = shaft.positions;
    let position_deg: Vec<f64> = (0..n).map(|k| 360.0 * k as f64 / n as f64).collect();
    let ref_load = |m: &gearfe_fem::Model, coupling: usize, force: [f64; 3], moment: [f64; 3]| {
        let mut c = LoadCase::new(m);
        c.add(
            m,
            &m.refs[coupling].name.clone(),
            LoadKind::RefLoad {
                coupling,
                force,
                moment,
            },
        )
        .map(|_| c)
        .map_err(ComponentsError::fem(what.clone()))
    };
    let mut cases = Vec::with_capacity(n + 1 + 2 * seats.len());
    for k in 0..=n {
        let force = if k == 0 {
            [0.0; 3]
        } else {
            let p = position_deg[k - 1].to_radians();
            [-ft * p.sin(), ft * p.cos(), 0.0]
        };
        cases.push(ref_load(&m, load, force, [0.0, 0.0, t])?);
    }
    let fb = shaft.bending_force_n;
    for &(_, k) in &seats {
        for dir in 0..2 {
            let mut force = [0.0; 3];
            force[dir] = fb;
            cases.push(ref_load(&m, k, force, [0.0; 3])?);
        }
    }
    let sys = assemble(&m).map_err(ComponentsError::fem(what.clone()))?;
    let f = factorize(&m, &sys).map_err(ComponentsError::fem(what.clone()))?;
    let us = solve(&sys, &f, &cases);
    let twist: Vec<f64> = us[..=n]
        .iter()
        .map(|u| u[m.ref_dof(load, 5)] - u[m.ref_dof(react, 5)])
        .collect();
    let torsion = super::torsion::from_twists(shaft, material, position_deg, &twist, sys.n)?;
    let mut out = Vec::new();
    for (i, (name, k)) in seats.iter().enumerate() {
        let d = [
            us[n + 1 + 2 * i][m.ref_dof(*k, 0)],
            us[n + 2 + 2 * i][m.ref_dof(*k, 1)],
        ];
        out.push(seat_bending(shaft, material, name, fb, d)?);
    }
    Ok(ShaftFe {
        torsion,
        bending: ShaftBending {
            name: shaft.name.clone(),
            seats: out,
        },
    })
}

/// The bending result at gear seat `seat` from its deflections `d` (m, along x and y) under the
/// force `fb` (N), with the pinned stepped Timoshenko beam's reference.
pub(crate) fn seat_bending(
    shaft: &ShaftSpec,
    material: &MaterialSpec,
    seat: &str,
    fb: f64,
    d: [f64; 2],
) -> Result<SeatBending, ComponentsError> {
    if d.iter().any(|x| !(x.is_finite() && *x > 0.0)) {
        return Err(ComponentsError::input(
            format!("shaft '{}' bending at '{seat}'", shaft.name),
            format!("non-positive deflection {d:?} m"),
        ));
    }
    let beam = super::beam::stepped_beam_bending_at(shaft, material, 16, seat, &|_| {
        super::beam::SeatSupport::Centre
    })?;
    Ok(SeatBending {
        seat: seat.to_string(),
        force_n: fb,
        deflection_m: d,
        k_n_per_m: [fb / d[0], fb / d[1]],
        beam_timoshenko_n_per_m: fb / beam.timoshenko_m,
    })
}
