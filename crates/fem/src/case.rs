//! The static case file of `gearfe static` (TOML, paths relative to the file) and its run.
//!
//! ```toml
//! mesh = "beam.msh"
//! analysis = "3d"            # or "plane_strain", "plane_stress"
//! thickness = 1.0            # 2-D only, m
//! [material]
//! youngs_modulus = 200e9     # Pa
//! poisson_ratio = 0.3
//! [[fix]]
//! group = "clamp"
//! dofs = ["x", "y", "z"]     # optional; default all. Cylindrical: frame = "cylindrical",
//!                            # axis_point, axis, dofs from ["radial", "tangential", "axial"]
//! [[coupling]]               # a reference point tied to a group
//! name = "seat"; group = "seat"; kind = "rigid"   # or "distributing"
//! point = [0, 0, 0]; fix = ["x", "rz"]            # optional; force/moment optional
//! [[load]]
//! group = "tip"
//! force = [0.0, -1000.0, 0.0]   # or torque + point, pressure, or point_force + point
//! ```
//!
//! Every number is checked where it is read, and an error names the file, the line and the
//! field: all must be finite, and lie in the ranges below (wide enough for any engineering
//! structure, and far from where the solver's products overflow or underflow in `f64`; a
//! zero load or coordinate is always accepted).
//!
//! | field | accepted |
//! |---|---|
//! | `material.youngs_modulus` | [`YOUNGS_MODULUS_PA`] (1 kPa … 10 TPa) |
//! | `material.poisson_ratio` | −1 < ν < 0.5 |
//! | `thickness` | 0 < t ≤ [`LENGTH_MAX_M`] |
//! | `point`, `axis_point` (each coordinate) | \|x\| ≤ [`LENGTH_MAX_M`] |
//! | `axis` | a non-zero direction |
//! | `fix.value` (each) | \|u\| ≤ [`DISPLACEMENT_MAX_M`] |
//! | `force`, `point_force` (magnitude) | 0, or [`FORCE_N`] |
//! | `torque`, `moment` (magnitude) | 0, or [`MOMENT_N_M`] |
//! | `pressure` | 0, or \|p\| in [`PRESSURE_PA`] |
//!
//! Two couplings may not share a name, and a coupling's group may not contain nodes that a
//! `[[fix]]` holds (the split of the reaction between the two would be undefined).

use crate::coupling::{CouplingKind, CylindricalComponent};
use crate::error::FemError;
use crate::loads::{LoadCase, LoadKind};
use crate::material::{Analysis, Material};
use crate::model::Model;
use serde::Deserialize;
use std::path::{Path, PathBuf};
use toml::Spanned;

pub use crate::model::LENGTH_MAX_M;
/// Accepted Young's modulus (Pa): from soft gels to beyond diamond (1.2 TPa).
pub const YOUNGS_MODULUS_PA: (f64, f64) = (1e3, 1e13);
/// Largest accepted prescribed displacement (m).
pub const DISPLACEMENT_MAX_M: f64 = 1e3;
/// Accepted magnitude of a non-zero force (N).
pub const FORCE_N: (f64, f64) = (1e-9, 1e12);
/// Accepted magnitude of a non-zero torque or moment (N·m).
pub const MOMENT_N_M: (f64, f64) = (1e-9, 1e12);
/// Accepted magnitude of a non-zero pressure (Pa).
pub const PRESSURE_PA: (f64, f64) = (1e-9, 1e12);

/// A parsed case file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StaticCase {
    /// Mesh path, relative to the case file.
    pub mesh: PathBuf,
    /// "3d", "plane_strain" or "plane_stress".
    pub analysis: Analysis,
    /// Thickness (m) of a plane model.
    #[serde(default)]
    pub thickness: Option<Spanned<f64>>,
    /// The material.
    pub material: CaseMaterial,
    /// Supports.
    #[serde(default)]
    pub fix: Vec<Fix>,
    /// Couplings.
    #[serde(default)]
    pub coupling: Vec<Coupling>,
    /// Loads.
    #[serde(default)]
    pub load: Vec<Load>,
    /// The case file's text, for the line numbers of later messages.
    #[serde(skip)]
    text: String,
}

/// The `[material]` table.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseMaterial {
    /// Young's modulus E (Pa).
    pub youngs_modulus: Spanned<f64>,
    /// Poisson's ratio ν.
    pub poisson_ratio: Spanned<f64>,
}

impl CaseMaterial {
    /// The material itself.
    pub fn material(&self) -> Material {
        Material {
            youngs_modulus: *self.youngs_modulus.get_ref(),
            poisson_ratio: *self.poisson_ratio.get_ref(),
        }
    }
}

/// A `[[fix]]` entry.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fix {
    /// Physical group.
    pub group: Spanned<String>,
    /// Components: x, y, z (cartesian) or radial, tangential, axial (cylindrical).
    #[serde(default)]
    pub dofs: Option<Vec<String>>,
    /// Prescribed values (m), one per DOF; zero when absent (cartesian only).
    #[serde(default)]
    pub value: Option<Spanned<Vec<f64>>>,
    /// "cartesian" (default) or "cylindrical".
    #[serde(default)]
    pub frame: Option<String>,
    /// A point on the cylinder's axis (m).
    #[serde(default)]
    pub axis_point: Option<Spanned<[f64; 3]>>,
    /// The cylinder's axis direction.
    #[serde(default)]
    pub axis: Option<Spanned<[f64; 3]>>,
}

/// A `[[coupling]]` entry.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Coupling {
    /// Name in the results.
    pub name: Spanned<String>,
    /// Physical group of the coupled nodes.
    pub group: String,
    /// "rigid" or "distributing".
    pub kind: CouplingKind,
    /// Reference point (m).
    pub point: Spanned<[f64; 3]>,
    /// Fixed reference DOFs (x, y, z, rx, ry, rz; 2-D: x, y, rz).
    #[serde(default)]
    pub fix: Vec<String>,
    /// Force on the reference point (N).
    #[serde(default)]
    pub force: Option<Spanned<[f64; 3]>>,
    /// Moment on the reference point (N·m).
    #[serde(default)]
    pub moment: Option<Spanned<[f64; 3]>>,
}

/// A `[[load]]` entry: exactly one of `force`, `torque` (+ `point`), `pressure`,
/// `point_force` (+ `point`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Load {
    /// Physical group (not needed for `point_force`).
    #[serde(default)]
    pub group: Option<String>,
    /// Total force (N).
    #[serde(default)]
    pub force: Option<Spanned<[f64; 3]>>,
    /// Torque vector (N·m).
    #[serde(default)]
    pub torque: Option<Spanned<[f64; 3]>>,
    /// Axis point of a torque, or the point of a point force (m).
    #[serde(default)]
    pub point: Option<Spanned<[f64; 3]>>,
    /// Pressure (Pa).
    #[serde(default)]
    pub pressure: Option<Spanned<f64>>,
    /// Force at the nearest node (N).
    #[serde(default)]
    pub point_force: Option<Spanned<[f64; 3]>>,
}

/// The 1-based line of byte `offset` of `text`.
fn line_of(text: &str, offset: usize) -> usize {
    let mut o = offset.min(text.len());
    while !text.is_char_boundary(o) {
        o -= 1;
    }
    text[..o].matches('\n').count() + 1
}

/// Where a TOML reader's error is, `FILE:LINE` (or `FILE` without a span); the message to go
/// with it is `e.message()`, without the line itself: an input path may point at any file of
/// the machine, whose content an error should not print. Shared by the readers of the case
/// file, the gear file, the components file and the rig file.
pub fn toml_location(file: &str, text: &str, e: &toml::de::Error) -> String {
    match e.span() {
        Some(s) => format!("{file}:{}", line_of(text, s.start)),
        None => file.to_string(),
    }
}

/// Reads and parses a case file and checks every number in it; errors name the file, the
/// line and the field.
pub fn read_case(path: &Path) -> Result<StaticCase, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: cannot read the case file: {e}", path.display()))?;
    let mut case: StaticCase = toml::from_str(&text).map_err(|e| {
        let at = toml_location(&path.display().to_string(), &text, &e);
        format!("{at}: {}", e.message().trim())
    })?;
    case.text = text;
    case.validate()
        .map_err(|(line, msg)| format!("{}:{line}: {msg}", path.display()))?;
    Ok(case)
}

/// What a field is checked against.
enum Range {
    /// Every component within ±max.
    Each(f64),
    /// The magnitude zero or within [lo, hi].
    Magnitude(f64, f64),
}

/// What a vector field stands for.
#[derive(Clone, Copy)]
enum Quantity {
    /// A point (m), each coordinate within ±[`LENGTH_MAX_M`].
    Position,
    /// A force (N), magnitude 0 or in [`FORCE_N`].
    Force,
    /// A torque or moment (N·m), magnitude 0 or in [`MOMENT_N_M`].
    Moment,
}

/// A named vector field of a case-file block, if present, and the quantity it is.
type VectorField<'a> = (&'a str, Option<&'a Spanned<[f64; 3]>>, Quantity);

impl StaticCase {
    /// The line of a span in the case file (1 when the case was not read from a file).
    fn line<T>(&self, s: &Spanned<T>) -> usize {
        line_of(&self.text, s.span().start)
    }

    /// Checks a vector field: finite and in `range` (`unit` for the message).
    fn check3(
        &self,
        what: &str,
        field: &str,
        v: &Spanned<[f64; 3]>,
        unit: &str,
        range: Range,
    ) -> Result<(), (usize, String)> {
        let x = v.get_ref();
        let err = |why: String| {
            Err((
                self.line(v),
                format!(
                    "{what}: {field} = {x:?}{}{unit}: {why}",
                    if unit.is_empty() { "" } else { " " }
                ),
            ))
        };
        if !x.iter().all(|c| c.is_finite()) {
            return err("expected finite numbers".into());
        }
        match range {
            Range::Each(max) => {
                if let Some(c) = x.iter().find(|c| c.abs() > max) {
                    return err(format!("{c:e} is beyond the accepted ±{max:e} {unit}"));
                }
            }
            Range::Magnitude(lo, hi) => {
                let m = crate::geometry::norm(*x);
                if m != 0.0 && !(lo..=hi).contains(&m) {
                    return err(format!(
                        "its magnitude {m:e} {unit} is outside the accepted {lo:e} … {hi:e} {unit} (or 0)"
                    ));
                }
            }
        }
        Ok(())
    }

    /// Checks the vector fields that are present, each against the range of its quantity.
    fn check_vectors(&self, what: &str, fields: &[VectorField<'_>]) -> Result<(), (usize, String)> {
        for (field, v, q) in fields {
            if let Some(v) = v {
                let (unit, range) = match q {
                    Quantity::Position => ("m", Range::Each(LENGTH_MAX_M)),
                    Quantity::Force => ("N", Range::Magnitude(FORCE_N.0, FORCE_N.1)),
                    Quantity::Moment => ("N·m", Range::Magnitude(MOMENT_N_M.0, MOMENT_N_M.1)),
                };
                self.check3(what, field, v, unit, range)?;
            }
        }
        Ok(())
    }

    /// Checks a scalar field: finite and in `[lo, hi]` (by magnitude, zero allowed, when
    /// `magnitude`).
    fn check1(
        &self,
        what: &str,
        v: &Spanned<f64>,
        unit: &str,
        (lo, hi): (f64, f64),
        magnitude: bool,
    ) -> Result<(), (usize, String)> {
        let x = *v.get_ref();
        let ok = if magnitude {
            x == 0.0 || (lo..=hi).contains(&x.abs())
        } else {
            (lo..=hi).contains(&x)
        };
        if ok {
            return Ok(());
        }
        let expected = if !x.is_finite() {
            "expected a finite number".to_string()
        } else if magnitude {
            format!("expected 0 or a magnitude within {lo:e} … {hi:e} {unit}")
        } else {
            format!("expected {lo:e} … {hi:e} {unit}")
        };
        Err((self.line(v), format!("{what} = {x:e} {unit}: {expected}")))
    }

    /// Checks every number against the ranges of the module documentation, and that the
    /// coupling names are distinct.
    fn validate(&self) -> Result<(), (usize, String)> {
        let m = &self.material;
        self.check1(
            "material: youngs_modulus",
            &m.youngs_modulus,
            "Pa",
            YOUNGS_MODULUS_PA,
            false,
        )?;
        let nu = *m.poisson_ratio.get_ref();
        if !(nu > -1.0 && nu < 0.5) {
            return Err((
                self.line(&m.poisson_ratio),
                format!("material: poisson_ratio = {nu}: expected −1 < ν < 0.5"),
            ));
        }
        if let Some(t) = &self.thickness {
            let x = *t.get_ref();
            if !(x.is_finite() && x > 0.0 && x <= LENGTH_MAX_M) {
                return Err((
                    self.line(t),
                    format!("thickness = {x:e} m: expected 0 < t ≤ {LENGTH_MAX_M:e} m"),
                ));
            }
        }
        for (i, f) in self.fix.iter().enumerate() {
            let what = format!("fix {} (group '{}')", i + 1, f.group.get_ref());
            if let Some(v) = &f.value {
                for x in v.get_ref() {
                    if !(x.is_finite() && x.abs() <= DISPLACEMENT_MAX_M) {
                        return Err((
                            self.line(v),
                            format!(
                                "{what}: value = {:?} m: {x:e} is not a finite displacement within ±{DISPLACEMENT_MAX_M:e} m",
                                v.get_ref()
                            ),
                        ));
                    }
                }
            }
            self.check_vectors(
                &what,
                &[("axis_point", f.axis_point.as_ref(), Quantity::Position)],
            )?;
            if let Some(a) = &f.axis {
                self.check3(&what, "axis", a, "", Range::Each(f64::MAX))?;
                if crate::geometry::norm(*a.get_ref()) == 0.0 {
                    return Err((
                        self.line(a),
                        format!(
                            "{what}: axis = {:?}: expected a non-zero direction",
                            a.get_ref()
                        ),
                    ));
                }
            }
        }
        for (i, c) in self.coupling.iter().enumerate() {
            let what = format!("coupling '{}'", c.name.get_ref());
            if let Some(first) = self.coupling[..i]
                .iter()
                .find(|o| o.name.get_ref() == c.name.get_ref())
            {
                return Err((
                    self.line(&c.name),
                    format!(
                        "coupling name '{}' is used twice (lines {} and {}): every coupling needs its own name",
                        c.name.get_ref(),
                        self.line(&first.name),
                        self.line(&c.name)
                    ),
                ));
            }
            self.check_vectors(
                &what,
                &[
                    ("point", Some(&c.point), Quantity::Position),
                    ("force", c.force.as_ref(), Quantity::Force),
                    ("moment", c.moment.as_ref(), Quantity::Moment),
                ],
            )?;
        }
        for (i, l) in self.load.iter().enumerate() {
            let what = match &l.group {
                Some(g) => format!("load {} (group '{g}')", i + 1),
                None => format!("load {}", i + 1),
            };
            self.check_vectors(
                &what,
                &[
                    ("point", l.point.as_ref(), Quantity::Position),
                    ("force", l.force.as_ref(), Quantity::Force),
                    ("point_force", l.point_force.as_ref(), Quantity::Force),
                    ("torque", l.torque.as_ref(), Quantity::Moment),
                ],
            )?;
            if let Some(p) = &l.pressure {
                self.check1(&format!("{what}: pressure"), p, "Pa", PRESSURE_PA, true)?;
            }
        }
        Ok(())
    }
}

/// The mesh path of a case, resolved against the case file's folder.
pub fn mesh_path(case_file: &Path, case: &StaticCase) -> PathBuf {
    case_file
        .parent()
        .unwrap_or(Path::new("."))
        .join(&case.mesh)
}

fn cartesian(name: &str, d: usize, what: &str) -> Result<usize, FemError> {
    let c = match name {
        "x" => 0,
        "y" => 1,
        "z" => 2,
        _ => usize::MAX,
    };
    if c < d {
        Ok(c)
    } else {
        Err(FemError::Input(format!(
            "{what}: unknown DOF '{name}' (expected one of {})",
            ["x", "y", "z"][..d].join(", ")
        )))
    }
}

/// Applies a case's supports and couplings to a model and returns its load case.
pub fn apply(case: &StaticCase, model: &mut Model) -> Result<LoadCase, FemError> {
    let d = model.dim();
    for f in &case.fix {
        let group = f.group.get_ref();
        let what = format!("fix '{group}' (line {})", case.line(&f.group));
        match f.frame.as_deref().unwrap_or("cartesian") {
            "cartesian" => {
                let names: Vec<String> = f.dofs.clone().unwrap_or_else(|| {
                    ["x", "y", "z"][..d].iter().map(|s| s.to_string()).collect()
                });
                let comps = names
                    .iter()
                    .map(|n| cartesian(n, d, &what))
                    .collect::<Result<Vec<_>, _>>()?;
                let value = f.value.as_ref().map(|v| v.get_ref().as_slice());
                if let Some(v) = value {
                    if v.len() != comps.len() {
                        return Err(FemError::Input(format!(
                            "{what}: {} values for {} DOFs",
                            v.len(),
                            comps.len()
                        )));
                    }
                }
                model.fix_group(group, &comps, value)?;
            }
            "cylindrical" => {
                let names = f.dofs.clone().unwrap_or_else(|| vec!["radial".into()]);
                let comps = names
                    .iter()
                    .map(|n| match n.as_str() {
                        "radial" => Ok(CylindricalComponent::Radial),
                        "tangential" => Ok(CylindricalComponent::Tangential),
                        "axial" => Ok(CylindricalComponent::Axial),
                        _ => Err(FemError::Input(format!(
                            "{what}: unknown DOF '{n}' (expected radial, tangential, axial)"
                        ))),
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                let (p, a) = match (&f.axis_point, &f.axis) {
                    (Some(p), Some(a)) => (*p.get_ref(), *a.get_ref()),
                    _ => {
                        return Err(FemError::Input(format!(
                            "{what}: a cylindrical frame needs axis_point and axis"
                        )))
                    }
                };
                model.fix_cylindrical(group, p, a, &comps)?;
            }
            other => {
                return Err(FemError::Input(format!(
                    "{what}: unknown frame '{other}' (expected cartesian or cylindrical)"
                )))
            }
        }
    }
    let mut ref_loads = Vec::new();
    for c in &case.coupling {
        let name = c.name.get_ref();
        let k = model.couple(name, &c.group, c.kind, *c.point.get_ref())?;
        refuse_fixed_nodes(case, model, c, k)?;
        let names = model.ref_components();
        let comps = c
            .fix
            .iter()
            .map(|n| {
                names.iter().position(|m| m == n).ok_or_else(|| {
                    FemError::Input(format!(
                        "coupling '{name}': unknown DOF '{n}' (expected one of {})",
                        names.join(", ")
                    ))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        model.fix_ref(k, &comps)?;
        if c.force.is_some() || c.moment.is_some() {
            let get = |v: &Option<Spanned<[f64; 3]>>| v.as_ref().map_or([0.0; 3], |v| *v.get_ref());
            ref_loads.push((name.clone(), k, get(&c.force), get(&c.moment)));
        }
    }
    let mut lc = LoadCase::new(model);
    for (name, k, force, moment) in ref_loads {
        lc.add(
            model,
            &name,
            LoadKind::RefLoad {
                coupling: k,
                force,
                moment,
            },
        )?;
    }
    for (i, l) in case.load.iter().enumerate() {
        let what = format!(
            "load {} (group '{}')",
            i + 1,
            l.group.as_deref().unwrap_or("-")
        );
        let kinds = [
            l.force.is_some(),
            l.torque.is_some(),
            l.pressure.is_some(),
            l.point_force.is_some(),
        ];
        if kinds.iter().filter(|k| **k).count() != 1 {
            return Err(FemError::Input(format!(
                "{what}: give exactly one of force, torque, pressure, point_force"
            )));
        }
        let group = || {
            l.group
                .clone()
                .ok_or_else(|| FemError::Input(format!("{what}: needs a group")))
        };
        let point = l.point.as_ref().map(|p| *p.get_ref());
        if let Some(f) = &l.force {
            lc.add(model, &group()?, LoadKind::Force(*f.get_ref()))?;
        } else if let Some(t) = &l.torque {
            let t = *t.get_ref();
            let point = point.ok_or_else(|| {
                FemError::Input(format!("{what}: a torque needs the axis point `point`"))
            })?;
            lc.add(model, &group()?, LoadKind::Torque { torque: t, point })?;
        } else if let Some(p) = &l.pressure {
            lc.add(model, &group()?, LoadKind::Pressure(*p.get_ref()))?;
        } else if let Some(f) = &l.point_force {
            let f = *f.get_ref();
            let point = point
                .ok_or_else(|| FemError::Input(format!("{what}: a point force needs `point`")))?;
            let label = l.group.clone().unwrap_or_else(|| "point_force".into());
            lc.add(model, &label, LoadKind::PointForce { force: f, point })?;
        }
    }
    Ok(lc)
}

/// Refuses a coupling whose group shares nodes with a `[[fix]]` applied before it: the
/// reaction on such a node is split between the fix and the coupling in a way the equations
/// leave undefined, so the coupling's reaction would include the fix's (and the balance
/// would count it twice).
fn refuse_fixed_nodes(
    case: &StaticCase,
    model: &Model,
    c: &Coupling,
    k: usize,
) -> Result<(), FemError> {
    let d = model.dim();
    let nodes = &model.refs[k].nodes;
    for (i, (group, dofs)) in model.fixed_groups.iter().enumerate() {
        let shared = dofs
            .iter()
            .map(|dof| dof / d)
            .filter(|n| nodes.binary_search(n).is_ok())
            .collect::<std::collections::BTreeSet<_>>();
        if let Some(first) = shared.first() {
            let fix_line = case.fix.get(i).map_or(String::new(), |f| {
                format!(" (line {})", case.line(&f.group))
            });
            return Err(FemError::Input(format!(
                "coupling '{}' (line {}): its group '{}' shares {} nodes (node {} the first) with fix '{group}'{fix_line}; the reaction there would be split between the fix and the coupling in an undefined way, and counted twice. Fix the reference point instead (`fix = [...]` in the coupling) or couple a group without fixed nodes",
                c.name.get_ref(),
                case.line(&c.name),
                c.group,
                shared.len(),
                model.mesh.node_tags[*first],
            )));
        }
    }
    Ok(())
}

/// Builds the model of a case on an already-read mesh.
pub fn build<'m>(
    case: &StaticCase,
    mesh: &'m gearfe_msh::Mesh,
) -> Result<(Model<'m>, LoadCase), FemError> {
    let d = case.analysis.dim();
    let thickness = match (d, &case.thickness) {
        (2, Some(t)) => *t.get_ref(),
        (2, None) => {
            return Err(FemError::Input(
                "a plane analysis needs `thickness` (m)".into(),
            ))
        }
        (_, _) => 1.0,
    };
    let mut model = Model::new(mesh, case.analysis, case.material.material(), thickness)?;
    let lc = apply(case, &mut model)?;
    Ok((model, lc))
}
