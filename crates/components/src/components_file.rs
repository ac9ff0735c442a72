//! The physical inputs of the component extractors, read from a TOML file
//! (`pipelines/components.toml`). All values SI; the unit is in every key. Every number carries
//! its source in a comment of that file; the code holds none.

use crate::error::ComponentsError;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The whole file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComponentsFile {
    /// Linear-elastic material of shafts, rings and rollers.
    pub material: MaterialSpec,
    /// Stepped shafts.
    #[serde(default)]
    pub shafts: Vec<ShaftSpec>,
    /// Bearings (one entry per bearing type).
    #[serde(default)]
    pub bearings: Vec<BearingSpec>,
    /// Directory of the file (paths inside it are relative to it); set by [`ComponentsFile::load`].
    #[serde(skip)]
    pub dir: PathBuf,
}

/// Isotropic linear elasticity.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    pub youngs_modulus_pa: f64,
    pub poisson_ratio: f64,
}

impl MaterialSpec {
    /// The FE material.
    pub fn fem(&self) -> gearfe_fem::Material {
        gearfe_fem::Material {
            youngs_modulus: self.youngs_modulus_pa,
            poisson_ratio: self.poisson_ratio,
        }
    }

    /// Shear modulus G = E / (2 (1 + ν)).
    pub fn shear_modulus_pa(&self) -> f64 {
        self.youngs_modulus_pa / (2.0 * (1.0 + self.poisson_ratio))
    }

    /// Plane-strain modulus of one body, E / (1 − ν²).
    pub fn plane_strain_modulus_pa(&self) -> f64 {
        self.youngs_modulus_pa / (1.0 - self.poisson_ratio * self.poisson_ratio)
    }
}

/// What a shaft segment carries.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SegmentRole {
    /// A gear hub sits here (torque and mesh force enter through it).
    Gear,
    /// A bearing's inner ring sits here (radial support, no torque).
    Bearing,
    /// Free surface.
    Plain,
}

/// One cylindrical segment of a stepped shaft, along +z from the previous one.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Segment {
    /// Name; also the name of its lateral surface's physical group in the mesh.
    pub name: String,
    pub length_m: f64,
    pub diameter_m: f64,
    pub role: SegmentRole,
}

/// Which FE model of a shaft `gearfe run` uses.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ShaftModel {
    /// Fourier-harmonic axisymmetric elements on a structured half-section made in memory from
    /// the segments ([`crate::shaft::axisym`]): for bodies of revolution.
    #[default]
    Axisymmetric,
    /// The 3-D tet10 model of the gmsh mesh `mesh` ([`crate::shaft::fe`]): for shafts with
    /// features that are not bodies of revolution (declared in `non_axisymmetric`).
    Solid3d,
}

/// Mesh density of the axisymmetric model.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisymSpec {
    /// Target quad8 edge length (m): every segment's length and every radial band between two
    /// segment radii is split into ceil(extent / size) equal elements.
    pub element_size_m: f64,
}

/// More quad8 elements than this in one half-section is refused as a refinement setting
/// mistake (an hour of factoring, gigabytes of memory), not run.
pub const AXISYM_MAX_ELEMENTS: usize = 2_000_000;

/// A stepped shaft and how it is loaded.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftSpec {
    /// The name of the shaft in the LPM file (`shafts[].name`).
    pub name: String,
    /// The model `gearfe run` uses (default `"axisymmetric"`).
    #[serde(default)]
    pub model: ShaftModel,
    /// Features that make the shaft not a body of revolution (free text, e.g. "keyway in
    /// gear3_seat"): the segments cannot describe them, and an axisymmetric model refuses a
    /// shaft that declares any.
    #[serde(default)]
    pub non_axisymmetric: Vec<String>,
    /// Mesh density of the axisymmetric model (required when `model = "axisymmetric"`).
    #[serde(default)]
    pub axisymmetric: Option<AxisymSpec>,
    /// The `.msh` file of the 3-D model (relative to the components file), generated from
    /// [`crate::shaft::geo::shaft_geo`].
    pub mesh: String,
    /// Target element size of the 3-D mesh (m).
    pub mesh_size_m: f64,
    /// Torque of the torsion case (N·m).
    pub torque_n_m: f64,
    /// Gear seat where the torque is applied.
    pub load_seat: String,
    /// Gear seat where it is reacted.
    pub react_seat: String,
    /// Number of angular positions of the load (the paper: 17).
    pub positions: usize,
    /// Pitch radius of the gear on the load seat (m): the tangential mesh force T / r that
    /// accompanies the torque at each angular position.
    pub load_gear_pitch_radius_m: f64,
    /// Radial force of the bending case at the load seat (N).
    pub bending_force_n: f64,
    /// Segments in order along z.
    pub segments: Vec<Segment>,
}

/// Rolling-element type.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum BearingKind {
    Cylindrical,
    Tapered,
}

/// A bearing: catalogue main dimensions and (estimated) internal geometry.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingSpec {
    /// Name in the LPM file (`bearings[].name`).
    pub name: String,
    pub kind: BearingKind,
    pub bore_m: f64,
    pub outer_diameter_m: f64,
    pub width_m: f64,
    pub roller_count: usize,
    /// Roller diameter (mean diameter for a tapered roller), m.
    pub roller_diameter_m: f64,
    /// Effective (straight) contact length of a roller, m.
    pub roller_effective_length_m: f64,
    /// Pitch diameter of the roller set, m.
    pub pitch_diameter_m: f64,
    /// Contact angle (outer raceway, tapered; 0 for cylindrical), degrees.
    pub contact_angle_deg: f64,
    /// Diametral radial clearance P_d (m); negative is a preload interference.
    pub diametral_clearance_m: f64,
    /// Axial preload of the tapered pair (N); 0 for cylindrical.
    #[serde(default)]
    pub axial_preload_n: f64,
    /// Operating reaction of one bearing (N, x and y; the force the shaft puts on the inner
    /// ring): the gear's weight share plus its share of the mesh force, with their directions.
    pub operating_force_n: [f64; 2],
    /// Radial loads of the load-deflection table (N).
    pub load_range_n: Vec<f64>,
    /// Where the bearing sits: the LPM's bearing spring is the bearing in series with the
    /// shaft's bending at that gear seat and with the housing ([`crate::support`]). Without it
    /// the entry is the bearing alone.
    #[serde(default)]
    pub support: Option<SupportSpec>,
    /// The paper's Table 5 k_x, k_y (N/m), for the comparison only (never used as a result).
    #[serde(default)]
    pub paper_table5_n_per_m: Option<[f64; 2]>,
    /// The 2-D FE model (meshes and meshing); without it the bearing is analytical only.
    #[serde(default)]
    pub fe: Option<BearingFeSpec>,
}

/// The FE model of a bearing: `MESH_on.msh` / `MESH_straddle.msh` (and their `.geo`), meshed
/// from [`crate::bearing::geo`] with these sizes.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingFeSpec {
    /// Path prefix of the meshes, relative to the components file.
    pub mesh: String,
    /// Element size away from the contacts (m).
    pub h_far_m: f64,
    /// Element size at the contacts (m).
    pub h_contact_m: f64,
    /// Growth of the element size per unit distance from a contact.
    pub grading: f64,
    /// gmsh's 2-D meshing algorithm (`Mesh.Algorithm`: 1 MeshAdapt, 2 automatic, 5 Delaunay,
    /// 6 Frontal-Delaunay, 7 BAMG); absent: gmsh's default (6), and the `.geo` names none.
    #[serde(default)]
    pub mesh_algorithm: Option<u32>,
    /// Loads of the FE load–deflection table (N; each costs three contact solves, so fewer
    /// than the analytical `load_range_n`).
    pub loads_n: Vec<f64>,
}

/// The position of a bearing type in the rig.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportSpec {
    /// The shaft (`shafts[].name`).
    pub shaft: String,
    /// Its gear seat the bearings support (a segment with role "gear").
    pub gear_seat: String,
    /// Bearings of this type under that gear: must equal the LPM file's `count`.
    pub bearings_per_gear: usize,
    /// Radial stiffness of one bearing's housing seat (N/m); rigid when absent.
    #[serde(default)]
    pub housing_stiffness_n_per_m: Option<f64>,
}

fn positive(what: &str, x: f64) -> Result<(), ComponentsError> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(ComponentsError::input(
            what,
            format!("must be finite and positive, got {x}"),
        ))
    }
}

impl ComponentsFile {
    /// Reads and checks a components file.
    pub fn load(path: &Path) -> Result<ComponentsFile, ComponentsError> {
        let text = std::fs::read_to_string(path).map_err(|e| ComponentsError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        let mut c = ComponentsFile::parse(&text, &path.display().to_string())?;
        c.dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Ok(c)
    }

    /// Parses and checks TOML text; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<ComponentsFile, ComponentsError> {
        let c: ComponentsFile = toml::from_str(text).map_err(|e| {
            ComponentsError::input(
                gearfe_fem::case::toml_location(file, text, &e),
                e.message().trim().to_string(),
            )
        })?;
        c.check(file)?;
        Ok(c)
    }

    /// Path of a file named relative to the components file.
    pub fn path(&self, rel: &str) -> PathBuf {
        self.dir.join(rel)
    }

    fn check(&self, file: &str) -> Result<(), ComponentsError> {
        positive(
            &format!("{file}: material.youngs_modulus_pa"),
            self.material.youngs_modulus_pa,
        )?;
        let nu = self.material.poisson_ratio;
        if !(nu > -1.0 && nu < 0.5) {
            return Err(ComponentsError::input(
                format!("{file}: material.poisson_ratio"),
                format!("must lie in (-1, 0.5), got {nu}"),
            ));
        }
        for (i, s) in self.shafts.iter().enumerate() {
            if self.shafts[..i].iter().any(|o| o.name == s.name) {
                return Err(ComponentsError::input(
                    format!("{file}: shafts.name"),
                    format!("`{}` is used twice", s.name),
                ));
            }
            s.check(&format!("{file}: shafts.{}", s.name))?;
        }
        for (i, b) in self.bearings.iter().enumerate() {
            if self.bearings[..i].iter().any(|o| o.name == b.name) {
                return Err(ComponentsError::input(
                    format!("{file}: bearings.name"),
                    format!("`{}` is used twice", b.name),
                ));
            }
        }
        for b in &self.bearings {
            let what = format!("{file}: bearings.{}", b.name);
            b.check(&what)?;
            if let Some(sp) = &b.support {
                let w = format!("{what}.support");
                let shaft = self
                    .shafts
                    .iter()
                    .find(|s| s.name == sp.shaft)
                    .ok_or_else(|| {
                        ComponentsError::input(
                            format!("{w}.shaft"),
                            format!("no shaft named '{}'", sp.shaft),
                        )
                    })?;
                match shaft.segments.iter().find(|g| g.name == sp.gear_seat) {
                    Some(g) if g.role == SegmentRole::Gear => {}
                    _ => {
                        return Err(ComponentsError::input(
                            format!("{w}.gear_seat"),
                            format!(
                                "shaft '{}' has no gear seat (role = \"gear\") named '{}'",
                                sp.shaft, sp.gear_seat
                            ),
                        ))
                    }
                }
                if sp.bearings_per_gear == 0 {
                    return Err(ComponentsError::input(
                        format!("{w}.bearings_per_gear"),
                        "must be at least 1",
                    ));
                }
                if let Some(k) = sp.housing_stiffness_n_per_m {
                    positive(&format!("{w}.housing_stiffness_n_per_m"), k)?;
                }
            }
        }
        Ok(())
    }
}

impl ShaftSpec {
    /// Checks lengths, diameters, names and the two seats.
    pub fn check(&self, what: &str) -> Result<(), ComponentsError> {
        positive(&format!("{what}.mesh_size_m"), self.mesh_size_m)?;
        positive(&format!("{what}.torque_n_m"), self.torque_n_m)?;
        positive(
            &format!("{what}.load_gear_pitch_radius_m"),
            self.load_gear_pitch_radius_m,
        )?;
        positive(&format!("{what}.bending_force_n"), self.bending_force_n)?;
        if self.positions == 0 {
            return Err(ComponentsError::input(
                format!("{what}.positions"),
                "must be at least 1",
            ));
        }
        if self.segments.is_empty() {
            return Err(ComponentsError::input(
                format!("{what}.segments"),
                "a shaft needs at least one segment",
            ));
        }
        for (i, g) in self.segments.iter().enumerate() {
            let w = format!("{what}.segments[{i}] ('{}')", g.name);
            positive(&format!("{w}.length_m"), g.length_m)?;
            positive(&format!("{w}.diameter_m"), g.diameter_m)?;
            if g.name.is_empty() || g.name.contains('"') || g.name.starts_with("end_") {
                return Err(ComponentsError::input(
                    w,
                    "name must be non-empty, without quotes, not starting with 'end_'",
                ));
            }
            if self.segments[..i].iter().any(|h| h.name == g.name) {
                return Err(ComponentsError::input(w, "duplicate segment name"));
            }
        }
        if let Some(a) = &self.axisymmetric {
            let h = a.element_size_m;
            positive(&format!("{what}.axisymmetric.element_size_m"), h)?;
            let n = self.axisym_elements(h);
            if n > AXISYM_MAX_ELEMENTS {
                return Err(ComponentsError::input(
                    format!("{what}.axisymmetric.element_size_m"),
                    format!(
                        "{h} m gives {n} quad8 elements in the half-section, above the {AXISYM_MAX_ELEMENTS} accepted: expected a size of the order of a tenth of the smallest radius or a millimetre"
                    ),
                ));
            }
        }
        if self.model == ShaftModel::Axisymmetric {
            if let Some(f) = self.non_axisymmetric.first() {
                return Err(ComponentsError::input(
                    format!("{what}.model"),
                    format!(
                        "\"axisymmetric\" for a shaft that declares a non-axisymmetric feature (non_axisymmetric: '{f}'): expected model = \"solid3d\""
                    ),
                ));
            }
            if self.axisymmetric.is_none() {
                return Err(ComponentsError::input(
                    format!("{what}.axisymmetric"),
                    "missing: model = \"axisymmetric\" needs `axisymmetric = { element_size_m = ... }`",
                ));
            }
        }
        for (field, seat) in [
            ("load_seat", &self.load_seat),
            ("react_seat", &self.react_seat),
        ] {
            match self.segments.iter().find(|g| &g.name == seat) {
                Some(g) if g.role == SegmentRole::Gear => {}
                Some(_) => {
                    return Err(ComponentsError::input(
                        format!("{what}.{field}"),
                        format!("segment '{seat}' is not a gear seat (role = \"gear\")"),
                    ))
                }
                None => {
                    return Err(ComponentsError::input(
                        format!("{what}.{field}"),
                        format!("no segment named '{seat}'"),
                    ))
                }
            }
        }
        if self.load_seat == self.react_seat {
            return Err(ComponentsError::input(
                format!("{what}.react_seat"),
                "must differ from load_seat",
            ));
        }
        Ok(())
    }

    /// Axial start and end (m) of segment `name`.
    pub fn span(&self, name: &str) -> Option<(f64, f64)> {
        let mut z = 0.0;
        for g in &self.segments {
            if g.name == name {
                return Some((z, z + g.length_m));
            }
            z += g.length_m;
        }
        None
    }

    /// Quad8 elements of the axisymmetric half-section of element size `h` (m)
    /// ([`crate::shaft::axisym`]).
    pub fn axisym_elements(&self, h: f64) -> usize {
        let radii = self.radii();
        let mut lines = vec![0usize];
        for w in radii.windows(2) {
            let k = ((w[1] - w[0]) / h).ceil().clamp(1.0, 1e12) as usize;
            lines.push(lines[lines.len() - 1].saturating_add(k));
        }
        self.segments
            .iter()
            .map(|g| {
                let k = radii.partition_point(|&r| r < 0.5 * g.diameter_m);
                let nz = (g.length_m / h).ceil().clamp(1.0, 1e12) as usize;
                nz.saturating_mul(lines[k.min(lines.len() - 1)])
            })
            .fold(0usize, usize::saturating_add)
    }

    /// 0 and every segment radius, ascending, each once (m).
    pub fn radii(&self) -> Vec<f64> {
        let mut r: Vec<f64> = std::iter::once(0.0)
            .chain(self.segments.iter().map(|g| 0.5 * g.diameter_m))
            .collect();
        r.sort_by(f64::total_cmp);
        r.dedup();
        r
    }

    /// Total length (m).
    pub fn length_m(&self) -> f64 {
        self.segments.iter().map(|g| g.length_m).sum()
    }
}

impl BearingSpec {
    /// Checks dimensions and the internal geometry's consistency.
    pub fn check(&self, what: &str) -> Result<(), ComponentsError> {
        for (f, v) in [
            ("bore_m", self.bore_m),
            ("outer_diameter_m", self.outer_diameter_m),
            ("width_m", self.width_m),
            ("roller_diameter_m", self.roller_diameter_m),
            ("roller_effective_length_m", self.roller_effective_length_m),
            ("pitch_diameter_m", self.pitch_diameter_m),
        ] {
            positive(&format!("{what}.{f}"), v)?;
        }
        let [fx, fy] = self.operating_force_n;
        if !(fx.is_finite() && fy.is_finite() && fx.hypot(fy) > 0.0) {
            return Err(ComponentsError::input(
                format!("{what}.operating_force_n"),
                format!("must be finite and non-zero, got [{fx}, {fy}]"),
            ));
        }
        if let Some(fe) = &self.fe {
            for (f, v) in [
                ("h_far_m", fe.h_far_m),
                ("h_contact_m", fe.h_contact_m),
                ("grading", fe.grading),
            ] {
                positive(&format!("{what}.fe.{f}"), v)?;
            }
            for &f in &fe.loads_n {
                positive(&format!("{what}.fe.loads_n"), f)?;
            }
            if let Some(a) = fe.mesh_algorithm {
                if ![1, 2, 5, 6, 7].contains(&a) {
                    return Err(ComponentsError::input(
                        format!("{what}.fe.mesh_algorithm"),
                        format!("must be a triangle algorithm of gmsh (1, 2, 5, 6 or 7), got {a}"),
                    ));
                }
            }
            if fe.h_contact_m >= fe.h_far_m {
                return Err(ComponentsError::input(
                    format!("{what}.fe.h_contact_m"),
                    "must be below h_far_m",
                ));
            }
        }
        if self.roller_count < 3 {
            return Err(ComponentsError::input(
                format!("{what}.roller_count"),
                format!("needs at least 3 rollers, got {}", self.roller_count),
            ));
        }
        let inner_raceway = self.pitch_diameter_m - self.roller_diameter_m;
        let outer_raceway = self.pitch_diameter_m + self.roller_diameter_m;
        if !(inner_raceway > self.bore_m && outer_raceway < self.outer_diameter_m) {
            return Err(ComponentsError::input(
                format!("{what}.pitch_diameter_m"),
                format!(
                    "raceways {:.4} / {:.4} m must lie between bore {} m and outer diameter {} m",
                    inner_raceway, outer_raceway, self.bore_m, self.outer_diameter_m
                ),
            ));
        }
        if std::f64::consts::PI * self.pitch_diameter_m
            <= self.roller_count as f64 * self.roller_diameter_m
        {
            return Err(ComponentsError::input(
                format!("{what}.roller_count"),
                "the rollers do not fit on the pitch circle",
            ));
        }
        let a = self.contact_angle_deg;
        let ok = match self.kind {
            BearingKind::Cylindrical => a == 0.0,
            BearingKind::Tapered => a > 0.0 && a < 45.0,
        };
        if !ok {
            return Err(ComponentsError::input(
                format!("{what}.contact_angle_deg"),
                format!("{a} is not valid for a {:?} bearing", self.kind),
            ));
        }
        if !self.diametral_clearance_m.is_finite() || !self.axial_preload_n.is_finite() {
            return Err(ComponentsError::input(
                what,
                "clearance and preload must be finite",
            ));
        }
        if self.axial_preload_n < 0.0 {
            return Err(ComponentsError::input(
                format!("{what}.axial_preload_n"),
                "must be ≥ 0",
            ));
        }
        // A cylindrical bearing (α = 0) has no contact angle to carry a thrust: its models
        // ignored a preload silently.
        if self.kind == BearingKind::Cylindrical && self.axial_preload_n != 0.0 {
            return Err(ComponentsError::input(
                format!("{what}.axial_preload_n"),
                format!(
                    "{} N on a cylindrical bearing: it carries no axial load (contact angle 0); expected 0",
                    self.axial_preload_n
                ),
            ));
        }
        for &f in &self.load_range_n {
            positive(&format!("{what}.load_range_n"), f)?;
        }
        Ok(())
    }
}
