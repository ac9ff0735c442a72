//! gmsh `.geo` source of the 2-D (plane-strain) section of a roller bearing: inner ring, outer
//! ring and Z roller discs, the load direction of the phase reference along −y.
//!
//! Cylindrical bearing (α = 0): the radial section. Radii: bore d/2, inner raceway
//! (d_m − D_w)/2, outer raceway (d_m + D_w)/2, outer D/2.
//!
//! Tapered bearing: the section *normal to the roller axis* at the mean roller diameter D_w
//! (Tredgold's equivalent-cylinder development, as for bevel gears). A cone of local radius r
//! whose generator is inclined by α has, normal to the generator, the radius of curvature
//! r / cos α; so the raceways become circles of radius `R = r / cos α` around the roller discs
//! of diameter D_w, with r_i,o = d_m/2 ∓ (D_w/2) cos α the raceway radii of the mean section
//! (then R_o − R_i = D_w), and the ring walls keep their thickness measured along the contact
//! normal (radial wall × cos α). In this plane a radial displacement δ_r of the real bearing is
//! the normal approach δ_r cos α and a roller's normal force Q has the radial share Q cos α, so
//! the real radial force and displacement are `F_r = F_n cos α`, `δ_r = δ_n / cos α`
//! ([`super::fe`] applies it). For α = 0 both descriptions coincide.
//!
//! Clearance: roller discs of radius D_w/2 − g/2 with g the normal clearance of one roller,
//! `g = (P_d/2) cos α − δ_a sin α` (P_d the diametral clearance, δ_a the axial approach of a
//! preloaded tapered pair, [`super::distribution::preload_axial_approach`]); g < 0 is an
//! interference the contact solve starts from.
//!
//! Roller j sits at the angle ψ_j = 2πj/Z + φ from −y. Each roller has an embedded centre
//! point `roller_J_centre` and a point `roller_J_rot` at half its radius along +x (its y held: the rotation).
//! Mesh size: a Distance field from every roller's two contact points (on the roller and on the
//! raceway; the curves are split there) and a linear Threshold, `h = h_c` within 2 h_c of a
//! contact growing by `grading` per unit distance up to `h_far` — every roller refined, so that
//! a load in any direction (eqs 31–34) finds resolved contacts; graded so that the contact
//! half-width is resolved from the lightest (a few µm) to the heaviest load of the table.
//! gmsh's default 2-D algorithm (Frontal-Delaunay) leaves at h_c ≤ 0.5 µm (33208) a few slivers
//! with all three corners on the outer raceway, which the second-order arc nodes then invert
//! (`fe.mesh_algorithm = 1`, MeshAdapt, meshes them; absent, the `.geo` names no algorithm).
//! Groups: surfaces `inner`, `outer`, `roller_J`; curves `bore`, `housing`, `inner_race`,
//! `outer_race`, `roller_J_edge`; points `roller_J_centre`, `roller_J_rot`.

use crate::components_file::BearingSpec;
use std::f64::consts::PI;
use std::fmt::Write;

/// Meshing parameters (numerical, not physical).
#[derive(Clone, Copy, Debug)]
pub struct BearingMeshing {
    /// Roller phase φ (rad).
    pub phase_rad: f64,
    /// Element size away from the contacts (m).
    pub h_far: f64,
    /// Element size at the contacts (m).
    pub h_contact: f64,
    /// Growth of the element size per unit distance from a contact.
    pub grading: f64,
    /// gmsh's `Mesh.Algorithm` (None: its default, no line written).
    pub algorithm: Option<u32>,
}

/// The section's radii (m) and the scale factors to the real bearing.
#[derive(Clone, Copy, Debug)]
pub struct Section {
    pub bore: f64,
    pub inner_race: f64,
    pub outer_race: f64,
    pub housing: f64,
    pub pitch: f64,
    /// Radius of the roller discs (m), the clearance taken off.
    pub roller: f64,
    /// Normal clearance of one roller g (m).
    pub normal_clearance_m: f64,
    /// cos α: F_real = F_section · cos α, δ_real = δ_section / cos α.
    pub cos_alpha: f64,
}

impl Section {
    /// The 2-D line-contact law ([`super::hertz::roller_stack`]) of one roller of this section
    /// under the normal load `q_n` (N) over `length_m`: the roller disc between the two raceways,
    /// the ring walls from the raceways to the bore and to the housing. `None` for no load.
    pub fn roller_stack(
        &self,
        q_n: f64,
        length_m: f64,
        youngs_modulus_pa: f64,
        poisson_ratio: f64,
    ) -> Option<super::hertz::RollerStack> {
        super::hertz::roller_stack(
            q_n,
            length_m,
            self.roller,
            self.inner_race,
            self.outer_race,
            self.inner_race - self.bore,
            self.housing - self.outer_race,
            youngs_modulus_pa,
            poisson_ratio,
        )
    }
}

/// The radii of the section of `b` (see the module doc).
pub fn section(b: &BearingSpec) -> Section {
    let alpha = b.contact_angle_deg.to_radians();
    let (s, c) = alpha.sin_cos();
    let set = super::roller_set(b);
    let rm = b.pitch_diameter_m / 2.0;
    let ri = rm - 0.5 * b.roller_diameter_m * c;
    let ro = rm + 0.5 * b.roller_diameter_m * c;
    let g = 0.5 * b.diametral_clearance_m * c - set.axial_approach_m * s;
    Section {
        bore: ri / c - (ri - b.bore_m / 2.0) * c,
        inner_race: ri / c,
        outer_race: ro / c,
        housing: ro / c + (b.outer_diameter_m / 2.0 - ro) * c,
        pitch: rm / c,
        roller: 0.5 * b.roller_diameter_m - 0.5 * g,
        normal_clearance_m: g,
        cos_alpha: c,
    }
}

/// Writes a circle of radius `r` about `c` as arcs between the points at `angles` (rad,
/// increasing, consecutive ones less than π apart); returns (arc tags, point tags).
fn circle(
    s: &mut String,
    next: &mut usize,
    c: [f64; 2],
    r: f64,
    angles: &[f64],
) -> (Vec<usize>, Vec<usize>) {
    let pc = *next;
    let _ = writeln!(s, "Point({pc}) = {{{}, {}, 0, hf}};", c[0], c[1]);
    *next += 1;
    let mut pts = Vec::new();
    for a in angles {
        let p = *next;
        let _ = writeln!(
            s,
            "Point({p}) = {{{}, {}, 0, hf}};",
            c[0] + r * a.cos(),
            c[1] + r * a.sin()
        );
        *next += 1;
        pts.push(p);
    }
    let mut arcs = Vec::new();
    for k in 0..pts.len() {
        let l = *next;
        let _ = writeln!(
            s,
            "Circle({l}) = {{{}, {pc}, {}}};",
            pts[k],
            pts[(k + 1) % pts.len()]
        );
        *next += 1;
        arcs.push(l);
    }
    (arcs, pts)
}

fn quarters(a0: f64) -> Vec<f64> {
    (0..4).map(|k| a0 + PI / 2.0 * k as f64).collect()
}

fn list(v: &[usize]) -> String {
    v.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The `.geo` text.
pub fn bearing_geo(b: &BearingSpec, m: &BearingMeshing) -> String {
    let mut s = String::new();
    let sec = section(b);
    let _ = writeln!(
        s,
        "// 2-D section of bearing '{}' generated by gearfe-components (bearing::geo); phase {:.6} rad;\n// radii (m): bore {:.6e}, inner race {:.6e}, outer race {:.6e}, housing {:.6e}, roller {:.6e}; cos(alpha) {:.6}.",
        b.name, m.phase_rad, sec.bore, sec.inner_race, sec.outer_race, sec.housing, sec.roller, sec.cos_alpha
    );
    let _ = writeln!(s, "If (!Exists(hf))\n  hf = {};\nEndIf", m.h_far);
    let _ = writeln!(s, "If (!Exists(hc))\n  hc = {};\nEndIf", m.h_contact);
    let z = b.roller_count;
    let th: Vec<f64> = (0..z)
        .map(|j| -PI / 2.0 + 2.0 * PI * j as f64 / z as f64 + m.phase_rad)
        .collect();
    let mut next = 1;
    let (bore, _) = circle(&mut s, &mut next, [0.0, 0.0], sec.bore, &quarters(0.0));
    let (irace, ip) = circle(&mut s, &mut next, [0.0, 0.0], sec.inner_race, &th);
    let (orace, op) = circle(&mut s, &mut next, [0.0, 0.0], sec.outer_race, &th);
    let (house, _) = circle(&mut s, &mut next, [0.0, 0.0], sec.housing, &quarters(0.0));
    let mut contact_points: Vec<usize> = ip.iter().chain(&op).copied().collect();
    let _ = writeln!(s, "Curve Loop(1) = {{{}}};", list(&irace));
    let _ = writeln!(s, "Curve Loop(2) = {{{}}};", list(&bore));
    let _ = writeln!(s, "Plane Surface(1) = {{1, 2}};");
    let _ = writeln!(s, "Curve Loop(3) = {{{}}};", list(&house));
    let _ = writeln!(s, "Curve Loop(4) = {{{}}};", list(&orace));
    let _ = writeln!(s, "Plane Surface(2) = {{3, 4}};");
    for (j, &t) in th.iter().enumerate() {
        let c = [sec.pitch * t.cos(), sec.pitch * t.sin()];
        // Points at the outer contact (t), then +90°, the inner contact (t + 180°), +270°.
        let (arcs, pts) = circle(&mut s, &mut next, c, sec.roller, &quarters(t));
        contact_points.push(pts[0]);
        contact_points.push(pts[2]);
        let (cl, sf) = (10 + 2 * j, 10 + 2 * j);
        let _ = writeln!(s, "Curve Loop({cl}) = {{{}}};", list(&arcs));
        let _ = writeln!(s, "Plane Surface({sf}) = {{{cl}}};");
        let (pc, pr) = (next, next + 1);
        next += 2;
        let _ = writeln!(s, "Point({pc}) = {{{}, {}, 0, hf}};", c[0], c[1]);
        let _ = writeln!(
            s,
            "Point({pr}) = {{{}, {}, 0, hf}};",
            c[0] + 0.5 * sec.roller,
            c[1]
        );
        let _ = writeln!(s, "Point{{{pc}, {pr}}} In Surface{{{sf}}};");
        let _ = writeln!(s, "Physical Surface(\"roller_{j}\") = {{{sf}}};");
        let _ = writeln!(
            s,
            "Physical Curve(\"roller_{j}_edge\") = {{{}}};",
            list(&arcs)
        );
        let _ = writeln!(s, "Physical Point(\"roller_{j}_centre\") = {{{pc}}};");
        let _ = writeln!(s, "Physical Point(\"roller_{j}_rot\") = {{{pr}}};");
    }
    let _ = writeln!(
        s,
        "Field[1] = Distance; Field[1].PointsList = {{{}}};",
        list(&contact_points)
    );
    let _ = writeln!(
        s,
        "Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = hc; Field[2].SizeMax = hf; Field[2].DistMin = 2 * hc; Field[2].DistMax = 2 * hc + (hf - hc) / {};",
        m.grading
    );
    let _ = writeln!(s, "Background Field = 2;");
    let _ = writeln!(s, "Mesh.CharacteristicLengthExtendFromBoundary = 0;");
    let _ = writeln!(s, "Mesh.CharacteristicLengthFromPoints = 0;");
    let _ = writeln!(s, "Mesh.CharacteristicLengthMax = hf;");
    if let Some(a) = m.algorithm {
        let _ = writeln!(s, "Mesh.Algorithm = {a};");
    }
    let _ = writeln!(s, "Physical Surface(\"inner\") = {{1}};");
    let _ = writeln!(s, "Physical Surface(\"outer\") = {{2}};");
    let _ = writeln!(s, "Physical Curve(\"bore\") = {{{}}};", list(&bore));
    let _ = writeln!(s, "Physical Curve(\"inner_race\") = {{{}}};", list(&irace));
    let _ = writeln!(s, "Physical Curve(\"outer_race\") = {{{}}};", list(&orace));
    let _ = writeln!(s, "Physical Curve(\"housing\") = {{{}}};", list(&house));
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_algorithm_is_named_only_when_given() {
        let text = include_str!("../../../../pipelines/components.toml");
        let c = crate::components_file::ComponentsFile::parse(text, "components.toml").unwrap();
        let b = &c.bearings[0];
        let mut m = BearingMeshing {
            phase_rad: 0.0,
            h_far: 1.5e-3,
            h_contact: 4e-6,
            grading: 0.7,
            algorithm: None,
        };
        assert!(!bearing_geo(b, &m).contains("Mesh.Algorithm"));
        m.algorithm = Some(1);
        let g = bearing_geo(b, &m);
        assert_eq!(g.matches("Mesh.Algorithm = 1;").count(), 1);
        assert_eq!(g.replace("Mesh.Algorithm = 1;\n", ""), {
            m.algorithm = None;
            bearing_geo(b, &m)
        });
    }
}
