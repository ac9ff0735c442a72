//! The rig file (`pipelines/back_to_back.toml`): which part files describe the gears, the
//! shafts and bearings, and the lumped-parameter model; the operating point; the FE settings.
//! Loading it loads and checks every part, and the parts against each other.

use gearfe_components::components_file::ComponentsFile;
use gearfe_gear::geometry::config::GearFile;
use gearfe_lpm::LpmFile;
use serde::Deserialize;
use std::path::{Path, PathBuf};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RigToml {
    rig: RigSection,
    parts: Parts,
    operating: Operating,
    fe: FeSection,
    #[serde(default)]
    damage: Option<Damage>,
}

/// The tooth-root crack of the vibration step.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Damage {
    crack_depth_m: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RigSection {
    name: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Parts {
    gears: PathBuf,
    components: PathBuf,
    lpm: PathBuf,
}

/// The operating point of the rig.
#[derive(Debug, Clone, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct Operating {
    /// LPM gear whose speed is the input speed.
    pub input_gear: String,
    pub input_speed_rpm: f64,
    /// Loop torque (N·m) on the input gear.
    pub torque_n_m: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FeSection {
    level: String,
    stages: Vec<String>,
    gmsh: String,
    /// Per mesh level, the bearings (components file names) computed by their FE contact model.
    bearing_fe: std::collections::BTreeMap<String, Vec<String>>,
}

/// `a/b/../c` → `a/c` (lexically; for paths people read in messages and the report).
fn tidy(p: &Path) -> PathBuf {
    use std::path::Component;
    let mut out: Vec<Component> = Vec::new();
    for c in p.components() {
        match (c, out.last()) {
            (Component::ParentDir, Some(Component::Normal(_))) => {
                out.pop();
            }
            (Component::CurDir, _) => {}
            _ => out.push(c),
        }
    }
    if out.is_empty() {
        PathBuf::from(".")
    } else {
        out.iter().collect()
    }
}

/// Every bearing that `fe.bearing_fe.<level>` names is a bearing of the components file with an
/// `fe` model, named once.
fn check_bearing_fe(
    c: &ComponentsFile,
    file: &Path,
    level: &str,
    names: &[String],
) -> Result<(), String> {
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(format!("fe.bearing_fe.{level}: `{n}` is named twice"));
        }
        match c.bearings.iter().find(|b| &b.name == n) {
            None => {
                return Err(format!(
                    "fe.bearing_fe.{level}: no bearing `{n}` in {} (it has {})",
                    file.display(),
                    c.bearings
                        .iter()
                        .map(|b| b.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
            }
            Some(b) if b.fe.is_none() => {
                return Err(format!(
                    "fe.bearing_fe.{level}: bearing `{n}` has no `fe` model in {}",
                    file.display()
                ))
            }
            Some(_) => {}
        }
    }
    Ok(())
}

/// A loaded and cross-checked rig.
pub struct Rig {
    /// The rig file.
    pub file: PathBuf,
    pub name: String,
    pub gears_file: PathBuf,
    pub gears: GearFile,
    pub components_file: PathBuf,
    pub components: ComponentsFile,
    pub lpm_file: PathBuf,
    pub lpm: LpmFile,
    pub operating: Operating,
    /// Mesh level: coarse, default or fine.
    pub level: String,
    /// Stages computed by FE.
    pub stages: Vec<String>,
    /// gmsh program, used only for missing or stale meshes.
    pub gmsh: String,
    /// Crack depth of the cracked vibration case (m), if any.
    pub crack_depth_m: Option<f64>,
    /// The bearings whose FE contact models run at this level (`fe.bearing_fe.<level>`); the
    /// others are the Palmgren / Harris discrete-roller model.
    pub bearing_fe: Vec<String>,
}

impl Rig {
    /// Reads the rig file and its parts; `level` overrides the file's mesh level.
    pub fn load(path: &Path, level: Option<&str>) -> Result<Rig, String> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| format!("{name}: {e}"))?;
        let t: RigToml = toml::from_str(&text).map_err(|e| {
            let at = gearfe_fem::case::toml_location(&name, &text, &e);
            format!("{at}: {}", e.message().trim())
        })?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let gears_file = tidy(&dir.join(&t.parts.gears));
        let components_file = tidy(&dir.join(&t.parts.components));
        let lpm_file = tidy(&dir.join(&t.parts.lpm));
        let gears = GearFile::load(&gears_file).map_err(|e| format!("{name}: parts.gears: {e}"))?;
        let components = ComponentsFile::load(&components_file)
            .map_err(|e| format!("{name}: parts.components: {e}"))?;
        let lpm = LpmFile::load(&lpm_file).map_err(|e| format!("{name}: parts.lpm: {e}"))?;
        // The file's level is checked even when `--level` overrides it.
        super::super::stiffness::level_refine(&t.fe.level)
            .map_err(|e| format!("{name}: fe.level: {e}"))?;
        let level = level.unwrap_or(&t.fe.level).to_string();
        super::super::stiffness::level_refine(&level).map_err(|e| format!("--level: {e}"))?;
        for (l, names) in &t.fe.bearing_fe {
            super::super::stiffness::level_refine(l)
                .map_err(|e| format!("{name}: fe.bearing_fe.{l}: {e}"))?;
            check_bearing_fe(&components, &components_file, l, names)
                .map_err(|e| format!("{name}: {e}"))?;
        }
        let bearing_fe = t.fe.bearing_fe.get(&level).cloned().unwrap_or_default();
        let rig = Rig {
            file: path.to_path_buf(),
            name: t.rig.name,
            gears_file,
            gears,
            components_file,
            components,
            lpm_file,
            lpm,
            operating: t.operating,
            level,
            stages: t.fe.stages,
            gmsh: t.fe.gmsh,
            crack_depth_m: t.damage.map(|d| d.crack_depth_m),
            bearing_fe,
        };
        rig.check().map_err(|e| format!("{name}: {e}"))?;
        Ok(rig)
    }

    /// The parts must describe the same rig: every FE stage is a stage of the gear file and a
    /// gear mesh of the LPM, every shaft and bearing of the components file is in the LPM, the
    /// input gear exists, and the torque the shaft models are loaded with is the operating one.
    fn check(&self) -> Result<(), String> {
        let o = &self.operating;
        for (what, v, (lo, hi)) in [
            (
                "operating.input_speed_rpm",
                o.input_speed_rpm,
                gearfe_lpm::lpm_file::SPEED_RPM,
            ),
            (
                "operating.torque_n_m",
                o.torque_n_m,
                gearfe_lpm::lpm_file::TORQUE_N_M,
            ),
        ] {
            if !(v.is_finite() && (lo..=hi).contains(&v)) {
                return Err(format!("{what} must be in [{lo:e}, {hi:e}], got {v:e}"));
            }
        }
        if let Some(d) = self.crack_depth_m {
            if !(d.is_finite() && d > 0.0) {
                return Err(format!(
                    "damage.crack_depth_m must be finite and > 0, got {d:e}"
                ));
            }
        }
        if !self.lpm.gears.iter().any(|g| g.name == o.input_gear) {
            return Err(format!(
                "operating.input_gear `{}` is not a gear of {}",
                o.input_gear,
                self.lpm_file.display()
            ));
        }
        if self.gmsh.trim().is_empty() {
            return Err("fe.gmsh is empty: name the gmsh program (e.g. \"gmsh\")".into());
        }
        if self.stages.is_empty() {
            return Err("fe.stages is empty: name at least one stage of the gear file".into());
        }
        for (i, s) in self.stages.iter().enumerate() {
            if self.stages[..i].contains(s) {
                return Err(format!("fe.stages: `{s}` is named twice"));
            }
            self.gears
                .stage(s)
                .map_err(|e| format!("fe.stages: `{s}`: {e}"))?;
            if !self.lpm.meshes.iter().any(|m| &m.name == s) {
                return Err(format!(
                    "fe.stages: `{s}` is not a gear_meshes name of {}",
                    self.lpm_file.display()
                ));
            }
        }
        if let Some(d) = self.crack_depth_m {
            // The cracked case interpolates between the cracked meshes the FE computes; beyond
            // the deepest it has nothing (found here, before any solve).
            let deepest = self
                .gears
                .mesh
                .iter()
                .filter(|m| self.stages.contains(&m.stage))
                .filter_map(|m| m.crack_depth_m)
                .fold(0.0, f64::max);
            if d > deepest {
                return Err(format!(
                    "damage.crack_depth_m = {d} m is beyond the deepest cracked mesh of the FE \
                     stages in {} ({deepest} m): add a mesh with that crack_depth_m or choose a \
                     depth up to {deepest} m",
                    self.gears_file.display()
                ));
            }
        }
        for s in &self.components.shafts {
            if !self.lpm.shafts.iter().any(|x| x.name == s.name) {
                return Err(format!(
                    "shaft `{}` of {} is not a shaft of {}",
                    s.name,
                    self.components_file.display(),
                    self.lpm_file.display()
                ));
            }
            if (s.torque_n_m - o.torque_n_m).abs() > 1e-12 * o.torque_n_m {
                return Err(format!(
                    "shaft `{}` of {} is loaded with {} N·m, the operating torque is {} N·m",
                    s.name,
                    self.components_file.display(),
                    s.torque_n_m,
                    o.torque_n_m
                ));
            }
        }
        for b in &self.components.bearings {
            if !self.lpm.bearings.iter().any(|x| x.name == b.name) {
                return Err(format!(
                    "bearing `{}` of {} is not a bearing of {}",
                    b.name,
                    self.components_file.display(),
                    self.lpm_file.display()
                ));
            }
        }
        Ok(())
    }

    /// The components as this run computes them: the FE models of the bearings that
    /// `fe.bearing_fe.<level>` does not name are left out (those bearings are Palmgren / Harris).
    pub fn components_for_level(&self) -> ComponentsFile {
        let mut c = self.components.clone();
        for b in &mut c.bearings {
            if !self.bearing_fe.contains(&b.name) {
                b.fe = None;
            }
        }
        c
    }

    /// The folder of the gear file (its mesh paths are relative to it).
    pub fn gears_dir(&self) -> PathBuf {
        self.gears_file
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_default()
    }
}
