//! The TOML pipeline file: a description of the gear train from which [`Model`] is built.
//!
//! Every physical number lives in the file; the code holds only the equations (paper eqs 5–22)
//! and the interpretation rules selected in `[model]`. Parse errors and invalid values are
//! reported with the file name, the field and the 1-based TOML line.

use crate::error::{line_of, LpmError};
use crate::model::{
    mesh_vector, Gear, Model, Spring, SpringKind, DOFS_PER_GEAR, DOF_THETA, DOF_X, DOF_Y,
};
use serde::Deserialize;
use std::collections::BTreeMap;
use toml::Spanned;

/// Lever arm of the mesh force about a gear axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LeverRadius {
    /// `r = d/2`, the pitch radius (Table 1's definition, used by the paper's numbers).
    Pitch,
    /// `r_b = d/2 · cos α_t`, the base radius (physically correct for a force on the line of action).
    Base,
}

/// How a gear's polar inertia is obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InertiaRule {
    /// Use `inertia_kg_m2` as written.
    Given,
    /// The written `inertia_kg_m2` was computed as `m·d²/2` with the diameter where the radius
    /// belongs; use a quarter of it (`m·(d/2)²/2`, a solid disc at the pitch radius).
    GivenQuartered,
    /// Compute a solid disc at the pitch radius, `J = m·(d/2)²/2`, from `mass_kg` and
    /// `pitch_diameter_m`.
    SolidDisc,
}

/// Interpretation options of `[model]`.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelOptions {
    pub name: String,
    /// Power n of cos β in the transverse mesh stiffness `k = K_m cosⁿβ` (eqs 17–19 literally
    /// give 3; a normal stiffness projected to the transverse plane gives 2).
    pub helix_cos_power: u32,
    pub lever_radius: LeverRadius,
    pub inertia: InertiaRule,
    /// Eigenvalues below `zero_tol_rel · λ_max` (also negative ones) are set to 0: rigid modes.
    pub zero_tol_rel: f64,
}

/// A gear as described in the file (SI units).
#[derive(Debug, Clone, PartialEq)]
pub struct GearSpec {
    pub name: String,
    pub mass_kg: f64,
    pub inertia_kg_m2: Option<f64>,
    pub pitch_diameter_m: f64,
    pub teeth: Option<u32>,
    line: usize,
}

/// A gear mesh (eqs 17–22).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshSpec {
    pub name: String,
    pub gear: String,
    pub mate: String,
    pub k_n_per_m: f64,
    /// The direction `k_n_per_m` acts along: the LPM file's values are the paper's Table 2 K_m,
    /// normal to the flank (projected by `cosⁿβ`); a stiffness file may give the transverse
    /// line of action (used as it is).
    pub k_direction: gearfe_stiffness::Direction,
    pub pressure_angle_deg: f64,
    pub helix_angle_deg: f64,
    /// Angle of the line of action from the y axis; defaults to the pressure angle (eq 21).
    pub line_of_action_deg: Option<f64>,
    pub fitted_from_mode: Option<usize>,
    line: usize,
}

/// A torsional shaft between two gears.
#[derive(Debug, Clone, PartialEq)]
pub struct ShaftSpec {
    pub name: String,
    pub gear_a: String,
    pub gear_b: String,
    pub k_n_m_per_rad: f64,
    pub fitted_from_mode: Option<usize>,
    line: usize,
}

/// `count` identical bearings under one gear, each with stiffness `kx`, `ky`.
#[derive(Debug, Clone, PartialEq)]
pub struct BearingSpec {
    pub name: String,
    pub gear: String,
    pub count: u32,
    pub kx_n_per_m: f64,
    pub ky_n_per_m: f64,
    pub fitted_from_mode: Option<usize>,
    line: usize,
}

/// A list of reference frequencies (e.g. Table 6 columns), all modes including rigid ones.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    pub frequencies_hz: Vec<f64>,
    pub source: String,
}

/// Speed range and excitation orders of the interference diagram.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellSpec {
    /// Gear whose speed is the abscissa.
    pub reference_gear: String,
    pub speed_min_rpm: f64,
    pub speed_max_rpm: f64,
    pub mesh_harmonics: u32,
    pub steps: usize,
}

/// A validated pipeline file.
#[derive(Debug, Clone, PartialEq)]
pub struct Pipeline {
    pub file: String,
    pub options: ModelOptions,
    pub gears: Vec<GearSpec>,
    pub meshes: Vec<MeshSpec>,
    pub shafts: Vec<ShaftSpec>,
    pub bearings: Vec<BearingSpec>,
    pub references: BTreeMap<String, Reference>,
    pub campbell: Option<CampbellSpec>,
    /// The `[response]` table (time response, spectra, crack sweep), if present.
    pub response: Option<crate::response::settings::ResponseSettings>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawModel {
    name: String,
    helix_cos_power: Spanned<i64>,
    lever_radius: Spanned<String>,
    inertia: Spanned<String>,
    zero_tol_rel: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGear {
    name: Spanned<String>,
    mass_kg: Spanned<f64>,
    inertia_kg_m2: Option<Spanned<f64>>,
    pitch_diameter_m: Spanned<f64>,
    teeth: Option<Spanned<i64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMesh {
    name: Spanned<String>,
    gear: Spanned<String>,
    mate: Spanned<String>,
    k_n_per_m: Spanned<f64>,
    pressure_angle_deg: Spanned<f64>,
    helix_angle_deg: Spanned<f64>,
    line_of_action_deg: Option<Spanned<f64>>,
    fitted_from_mode: Option<usize>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawShaft {
    name: Spanned<String>,
    gear_a: Spanned<String>,
    gear_b: Spanned<String>,
    k_n_m_per_rad: Spanned<f64>,
    fitted_from_mode: Option<usize>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBearing {
    name: Spanned<String>,
    gear: Spanned<String>,
    count: Spanned<i64>,
    kx_n_per_m: Spanned<f64>,
    ky_n_per_m: Spanned<f64>,
    fitted_from_mode: Option<usize>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawReference {
    frequencies_hz: Spanned<Vec<f64>>,
    source: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCampbell {
    reference_gear: Spanned<String>,
    speed_min_rpm: Spanned<f64>,
    speed_max_rpm: Spanned<f64>,
    mesh_harmonics: Spanned<i64>,
    steps: Spanned<i64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPipeline {
    model: RawModel,
    gears: Vec<RawGear>,
    #[serde(default)]
    gear_meshes: Vec<RawMesh>,
    #[serde(default)]
    shafts: Vec<RawShaft>,
    #[serde(default)]
    bearings: Vec<RawBearing>,
    #[serde(default)]
    references: BTreeMap<String, RawReference>,
    campbell: Option<RawCampbell>,
    response: Option<crate::response::settings::RawResponse>,
}

/// Context for error messages: file name and text.
pub(crate) struct Ctx<'a> {
    pub(crate) file: &'a str,
    pub(crate) text: &'a str,
}

impl Ctx<'_> {
    pub(crate) fn err<T>(
        &self,
        span: std::ops::Range<usize>,
        field: &str,
        message: impl Into<String>,
    ) -> Result<T, LpmError> {
        Err(LpmError::Field {
            file: self.file.to_string(),
            line: line_of(self.text, span.start),
            field: field.to_string(),
            message: message.into(),
        })
    }

    /// A finite, strictly positive number.
    pub(crate) fn positive(&self, v: &Spanned<f64>, field: &str) -> Result<f64, LpmError> {
        let x = *v.get_ref();
        if x.is_finite() && x > 0.0 {
            Ok(x)
        } else {
            self.err(
                v.span(),
                field,
                format!("must be a finite positive number, got {x}"),
            )
        }
    }

    /// A finite number in `[lo, hi]`.
    pub(crate) fn in_range(
        &self,
        v: &Spanned<f64>,
        field: &str,
        lo: f64,
        hi: f64,
    ) -> Result<f64, LpmError> {
        let x = *v.get_ref();
        if x.is_finite() && (lo..=hi).contains(&x) {
            Ok(x)
        } else {
            self.err(v.span(), field, format!("must be in [{lo}, {hi}], got {x}"))
        }
    }

    pub(crate) fn name(&self, v: &Spanned<String>, field: &str) -> Result<String, LpmError> {
        let s = v.get_ref().trim();
        if s.is_empty() {
            self.err(v.span(), field, "must not be empty")
        } else {
            Ok(s.to_string())
        }
    }

    pub(crate) fn gear_ref(
        &self,
        v: &Spanned<String>,
        field: &str,
        gears: &[GearSpec],
    ) -> Result<String, LpmError> {
        let s = v.get_ref();
        if gears.iter().any(|g| &g.name == s) {
            Ok(s.clone())
        } else {
            let known: Vec<&str> = gears.iter().map(|g| g.name.as_str()).collect();
            self.err(
                v.span(),
                field,
                format!("unknown gear `{s}` (gears: {})", known.join(", ")),
            )
        }
    }

    pub(crate) fn count(&self, v: &Spanned<i64>, field: &str, min: i64) -> Result<u32, LpmError> {
        let x = *v.get_ref();
        if x >= min && x <= u32::MAX as i64 {
            Ok(x as u32)
        } else {
            self.err(
                v.span(),
                field,
                format!("must be an integer ≥ {min}, got {x}"),
            )
        }
    }

    pub(crate) fn unique(
        &self,
        seen: &mut Vec<String>,
        v: &Spanned<String>,
        field: &str,
    ) -> Result<(), LpmError> {
        if seen.contains(v.get_ref()) {
            return self.err(v.span(), field, format!("duplicate name `{}`", v.get_ref()));
        }
        seen.push(v.get_ref().clone());
        Ok(())
    }
}

impl Pipeline {
    /// Read and validate a pipeline file.
    pub fn load(path: &std::path::Path) -> Result<Pipeline, LpmError> {
        let text = std::fs::read_to_string(path).map_err(|e| LpmError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Pipeline::parse(&text, &path.display().to_string())
    }

    /// Parse and validate pipeline text; `file` is used in error messages only.
    pub fn parse(text: &str, file: &str) -> Result<Pipeline, LpmError> {
        let raw: RawPipeline = toml::from_str(text).map_err(|e| LpmError::Parse {
            file: file.to_string(),
            line: e.span().map(|s| line_of(text, s.start)).unwrap_or(0),
            message: e.message().trim().to_string(),
        })?;
        let cx = Ctx { file, text };
        let options = parse_options(&cx, &raw.model)?;
        let mut names = Vec::new();
        let mut gears = Vec::new();
        for g in &raw.gears {
            cx.unique(&mut names, &g.name, "gears.name")?;
            let inertia = match &g.inertia_kg_m2 {
                Some(j) => Some(cx.positive(j, "gears.inertia_kg_m2")?),
                None => None,
            };
            if inertia.is_none() && options.inertia != InertiaRule::SolidDisc {
                return cx.err(
                    g.name.span(),
                    "gears.inertia_kg_m2",
                    "missing (required unless model.inertia = \"solid_disc\")",
                );
            }
            gears.push(GearSpec {
                name: cx.name(&g.name, "gears.name")?,
                mass_kg: cx.positive(&g.mass_kg, "gears.mass_kg")?,
                inertia_kg_m2: inertia,
                pitch_diameter_m: cx.positive(&g.pitch_diameter_m, "gears.pitch_diameter_m")?,
                teeth: match &g.teeth {
                    Some(t) => Some(cx.count(t, "gears.teeth", 1)?),
                    None => None,
                },
                line: line_of(text, g.name.span().start),
            });
        }
        if gears.is_empty() {
            return Err(LpmError::Field {
                file: file.into(),
                line: 1,
                field: "gears".into(),
                message: "at least one gear is required".into(),
            });
        }
        let mut meshes = Vec::new();
        let mut snames = Vec::new();
        for m in &raw.gear_meshes {
            cx.unique(&mut snames, &m.name, "gear_meshes.name")?;
            let gear = cx.gear_ref(&m.gear, "gear_meshes.gear", &gears)?;
            let mate = cx.gear_ref(&m.mate, "gear_meshes.mate", &gears)?;
            if gear == mate {
                return cx.err(
                    m.mate.span(),
                    "gear_meshes.mate",
                    "a gear cannot mesh with itself",
                );
            }
            meshes.push(MeshSpec {
                name: cx.name(&m.name, "gear_meshes.name")?,
                gear,
                mate,
                k_n_per_m: cx.positive(&m.k_n_per_m, "gear_meshes.k_n_per_m")?,
                k_direction: gearfe_stiffness::Direction::NormalToFlank,
                pressure_angle_deg: cx.in_range(
                    &m.pressure_angle_deg,
                    "gear_meshes.pressure_angle_deg",
                    0.0,
                    45.0,
                )?,
                helix_angle_deg: cx.in_range(
                    &m.helix_angle_deg,
                    "gear_meshes.helix_angle_deg",
                    0.0,
                    45.0,
                )?,
                line_of_action_deg: match &m.line_of_action_deg {
                    Some(a) => {
                        Some(cx.in_range(a, "gear_meshes.line_of_action_deg", -360.0, 360.0)?)
                    }
                    None => None,
                },
                fitted_from_mode: m.fitted_from_mode,
                line: line_of(text, m.name.span().start),
            });
        }
        let mut shafts = Vec::new();
        for s in &raw.shafts {
            cx.unique(&mut snames, &s.name, "shafts.name")?;
            let a = cx.gear_ref(&s.gear_a, "shafts.gear_a", &gears)?;
            let b = cx.gear_ref(&s.gear_b, "shafts.gear_b", &gears)?;
            if a == b {
                return cx.err(
                    s.gear_b.span(),
                    "shafts.gear_b",
                    "a shaft needs two different gears",
                );
            }
            shafts.push(ShaftSpec {
                name: cx.name(&s.name, "shafts.name")?,
                gear_a: a,
                gear_b: b,
                k_n_m_per_rad: cx.positive(&s.k_n_m_per_rad, "shafts.k_n_m_per_rad")?,
                fitted_from_mode: s.fitted_from_mode,
                line: line_of(text, s.name.span().start),
            });
        }
        let mut bearings = Vec::new();
        for b in &raw.bearings {
            cx.unique(&mut snames, &b.name, "bearings.name")?;
            bearings.push(BearingSpec {
                name: cx.name(&b.name, "bearings.name")?,
                gear: cx.gear_ref(&b.gear, "bearings.gear", &gears)?,
                count: cx.count(&b.count, "bearings.count", 1)?,
                kx_n_per_m: cx.positive(&b.kx_n_per_m, "bearings.kx_n_per_m")?,
                ky_n_per_m: cx.positive(&b.ky_n_per_m, "bearings.ky_n_per_m")?,
                fitted_from_mode: b.fitted_from_mode,
                line: line_of(text, b.name.span().start),
            });
        }
        let mut references = BTreeMap::new();
        for (name, r) in &raw.references {
            let f = r.frequencies_hz.get_ref();
            if f.is_empty() || f.iter().any(|x| !x.is_finite() || *x < 0.0) {
                return cx.err(
                    r.frequencies_hz.span(),
                    "references.frequencies_hz",
                    "must be a non-empty list of finite non-negative numbers",
                );
            }
            references.insert(
                name.clone(),
                Reference {
                    frequencies_hz: f.clone(),
                    source: r.source.clone(),
                },
            );
        }
        let campbell = match &raw.campbell {
            None => None,
            Some(c) => {
                let lo = cx.positive(&c.speed_min_rpm, "campbell.speed_min_rpm")?;
                let hi = cx.positive(&c.speed_max_rpm, "campbell.speed_max_rpm")?;
                if hi <= lo {
                    return cx.err(
                        c.speed_max_rpm.span(),
                        "campbell.speed_max_rpm",
                        "must exceed speed_min_rpm",
                    );
                }
                Some(CampbellSpec {
                    reference_gear: cx.gear_ref(
                        &c.reference_gear,
                        "campbell.reference_gear",
                        &gears,
                    )?,
                    speed_min_rpm: lo,
                    speed_max_rpm: hi,
                    mesh_harmonics: cx.count(&c.mesh_harmonics, "campbell.mesh_harmonics", 1)?,
                    steps: cx.count(&c.steps, "campbell.steps", 2)? as usize,
                })
            }
        };
        let response = match &raw.response {
            None => None,
            Some(r) => Some(crate::response::settings::parse(
                &cx, r, &gears, &meshes, &shafts,
            )?),
        };
        Ok(Pipeline {
            file: file.to_string(),
            options,
            gears,
            meshes,
            shafts,
            bearings,
            references,
            campbell,
            response,
        })
    }

    fn gear_index(&self, name: &str) -> Result<usize, LpmError> {
        self.gears
            .iter()
            .position(|g| g.name == name)
            .ok_or_else(|| LpmError::Field {
                file: self.file.clone(),
                line: 0,
                field: "gear".into(),
                message: format!("unknown gear `{name}`"),
            })
    }

    /// Polar inertia of a gear under the selected [`InertiaRule`].
    pub fn inertia_of(&self, g: &GearSpec) -> Result<f64, LpmError> {
        let r = g.pitch_diameter_m / 2.0;
        let missing = || LpmError::Field {
            file: self.file.clone(),
            line: g.line,
            field: "gears.inertia_kg_m2".into(),
            message: "missing".into(),
        };
        Ok(match self.options.inertia {
            InertiaRule::Given => g.inertia_kg_m2.ok_or_else(missing)?,
            InertiaRule::GivenQuartered => g.inertia_kg_m2.ok_or_else(missing)? / 4.0,
            InertiaRule::SolidDisc => g.mass_kg * r * r / 2.0,
        })
    }

    /// Lever arm of gear `g` in mesh `m` (pitch or base radius, eqs 21–22).
    pub fn lever_arm(&self, g: &GearSpec, m: &MeshSpec) -> f64 {
        let r = g.pitch_diameter_m / 2.0;
        match self.options.lever_radius {
            LeverRadius::Pitch => r,
            LeverRadius::Base => {
                let alpha_n = m.pressure_angle_deg.to_radians();
                let beta = m.helix_angle_deg.to_radians();
                let alpha_t = (alpha_n.tan() / beta.cos()).atan();
                r * alpha_t.cos()
            }
        }
    }

    /// Build the assembled [`Model`].
    pub fn build(&self) -> Result<Model, LpmError> {
        let mut gears = Vec::new();
        for g in &self.gears {
            gears.push(Gear {
                name: g.name.clone(),
                mass_kg: g.mass_kg,
                inertia_kg_m2: self.inertia_of(g)?,
            });
        }
        let mut springs = Vec::new();
        for m in &self.meshes {
            let (ig, im) = (self.gear_index(&m.gear)?, self.gear_index(&m.mate)?);
            let rg = self.lever_arm(&self.gears[ig], m);
            let rm = self.lever_arm(&self.gears[im], m);
            // Default line of action: the pressure angle as eq 21 has it; with the base radius
            // as lever arm (a physical model) the transverse pressure angle α_t, so that the
            // line's angle and the lever arm belong to the same transverse geometry.
            let gamma = match (m.line_of_action_deg, self.options.lever_radius) {
                (Some(g), _) => g.to_radians(),
                (None, LeverRadius::Pitch) => m.pressure_angle_deg.to_radians(),
                (None, LeverRadius::Base) => {
                    let (an, b) = (
                        m.pressure_angle_deg.to_radians(),
                        m.helix_angle_deg.to_radians(),
                    );
                    (an.tan() / b.cos()).atan()
                }
            };
            let factor = match m.k_direction {
                gearfe_stiffness::Direction::NormalToFlank => m
                    .helix_angle_deg
                    .to_radians()
                    .cos()
                    .powi(self.options.helix_cos_power as i32),
                _ => 1.0,
            };
            springs.push(Spring {
                param: m.name.clone(),
                value: m.k_n_per_m,
                factor,
                v: mesh_vector(ig, im, gamma, rg, rm),
                kind: SpringKind::Mesh { gear: ig, mate: im },
            });
        }
        for s in &self.shafts {
            let (a, b) = (self.gear_index(&s.gear_a)?, self.gear_index(&s.gear_b)?);
            springs.push(Spring {
                param: s.name.clone(),
                value: s.k_n_m_per_rad,
                factor: 1.0,
                v: vec![
                    (DOFS_PER_GEAR * a + DOF_THETA, 1.0),
                    (DOFS_PER_GEAR * b + DOF_THETA, -1.0),
                ],
                kind: SpringKind::Shaft { a, b },
            });
        }
        for b in &self.bearings {
            let g = self.gear_index(&b.gear)?;
            for (axis, suffix, k) in [(DOF_X, "kx", b.kx_n_per_m), (DOF_Y, "ky", b.ky_n_per_m)] {
                springs.push(Spring {
                    param: format!("{}.{suffix}", b.name),
                    value: k,
                    factor: b.count as f64,
                    v: vec![(DOFS_PER_GEAR * g + axis, 1.0)],
                    kind: SpringKind::Bearing {
                        gear: g,
                        axis,
                        count: b.count,
                    },
                });
            }
        }
        Ok(Model { gears, springs })
    }

    /// Modes (1-based, as in Table 6) that some value in the file was fitted to.
    pub fn fitted_modes(&self) -> Vec<usize> {
        let mut v: Vec<usize> = self
            .meshes
            .iter()
            .filter_map(|m| m.fitted_from_mode)
            .chain(self.shafts.iter().filter_map(|s| s.fitted_from_mode))
            .chain(self.bearings.iter().filter_map(|b| b.fitted_from_mode))
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    }
}

fn parse_options(cx: &Ctx, m: &RawModel) -> Result<ModelOptions, LpmError> {
    let p = *m.helix_cos_power.get_ref();
    if !(0..=4).contains(&p) {
        return cx.err(
            m.helix_cos_power.span(),
            "model.helix_cos_power",
            format!("must be 0, 1, 2, 3 or 4, got {p}"),
        );
    }
    let lever_radius = match m.lever_radius.get_ref().as_str() {
        "pitch" => LeverRadius::Pitch,
        "base" => LeverRadius::Base,
        other => {
            return cx.err(
                m.lever_radius.span(),
                "model.lever_radius",
                format!("must be \"pitch\" or \"base\", got \"{other}\""),
            )
        }
    };
    let inertia = match m.inertia.get_ref().as_str() {
        "given" => InertiaRule::Given,
        "given_quartered" => InertiaRule::GivenQuartered,
        "solid_disc" => InertiaRule::SolidDisc,
        other => {
            return cx.err(
                m.inertia.span(),
                "model.inertia",
                format!(
                    "must be \"given\", \"given_quartered\" or \"solid_disc\", got \"{other}\""
                ),
            )
        }
    };
    let zero_tol_rel = match &m.zero_tol_rel {
        Some(t) => cx.in_range(t, "model.zero_tol_rel", 0.0, 1e-3)?,
        None => 1e-9,
    };
    Ok(ModelOptions {
        name: m.name.clone(),
        helix_cos_power: p as u32,
        lever_radius,
        inertia,
        zero_tol_rel,
    })
}
