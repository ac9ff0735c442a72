//! Bad pipeline input is an error that names the file and the field, never a panic.

use gearfe_components::components_file::ComponentsFile;

const GOOD: &str = r#"
[material]
youngs_modulus_pa = 200e9
poisson_ratio = 0.3

[[shafts]]
name = "s"
mesh = "s.msh"
mesh_size_m = 0.005
axisymmetric = { element_size_m = 0.001 }
torque_n_m = 1.0
load_seat = "g1"
react_seat = "g2"
positions = 17
load_gear_pitch_radius_m = 0.04
bending_force_n = 100.0
segments = [
  { name = "g1", role = "gear", length_m = 0.02, diameter_m = 0.03 },
  { name = "b", role = "bearing", length_m = 0.02, diameter_m = 0.03 },
  { name = "g2", role = "gear", length_m = 0.02, diameter_m = 0.03 },
]

[[bearings]]
name = "NJ306"
kind = "cylindrical"
bore_m = 0.030
outer_diameter_m = 0.072
width_m = 0.019
pitch_diameter_m = 0.051
roller_diameter_m = 0.011
roller_effective_length_m = 0.011
roller_count = 12
contact_angle_deg = 0.0
diametral_clearance_m = 32.5e-6
operating_force_n = [-5.5, -26.5]
load_range_n = [10.0, 100.0]
"#;

fn err(text: &str) -> String {
    ComponentsFile::parse(text, "f.toml")
        .unwrap_err()
        .to_string()
}

#[test]
fn good_file_parses() {
    let c = ComponentsFile::parse(GOOD, "f.toml").unwrap();
    assert_eq!(c.shafts[0].segments.len(), 3);
    assert_eq!(c.bearings[0].roller_count, 12);
}

#[test]
fn errors_name_file_and_field() {
    let cases = [
        (
            GOOD.replace("poisson_ratio = 0.3", "poisson_ratio = 0.5"),
            "material.poisson_ratio",
        ),
        (
            GOOD.replace("react_seat = \"g2\"", "react_seat = \"b\""),
            "react_seat",
        ),
        (
            GOOD.replace("react_seat = \"g2\"", "react_seat = \"zz\""),
            "no segment named 'zz'",
        ),
        (
            GOOD.replace(
                "length_m = 0.02, diameter_m = 0.03 },\n  { name = \"b\"",
                "length_m = -1, diameter_m = 0.03 },\n  { name = \"b\"",
            ),
            "length_m",
        ),
        (
            GOOD.replace("roller_count = 12", "roller_count = 20"),
            "do not fit",
        ),
        (
            GOOD.replace("pitch_diameter_m = 0.051", "pitch_diameter_m = 0.035"),
            "pitch_diameter_m",
        ),
        (
            GOOD.replace("contact_angle_deg = 0.0", "contact_angle_deg = 12.0"),
            "contact_angle_deg",
        ),
        (
            GOOD.replace("width_m = 0.019", "width_m = 0.019\ncolour = 1"),
            "colour",
        ),
        (GOOD.replace("positions = 17", "positions = 0"), "positions"),
        (
            GOOD.replace(
                "load_range_n = [10.0, 100.0]",
                "load_range_n = [10.0, 100.0]\nfe = { mesh = \"m\", h_far_m = 1e-3, h_contact_m = 1e-6, grading = 0.7, mesh_algorithm = 8, loads_n = [20.0] }",
            ),
            "fe.mesh_algorithm",
        ),
    ];
    for (text, needle) in cases {
        let e = err(&text);
        assert!(e.contains("f.toml"), "{e}");
        assert!(e.contains(needle), "expected '{needle}' in: {e}");
    }
}

/// Two shafts or two bearings of one name were reported only through their consequences
/// (issue 17 item 6): one of them silently stood for both in the stiffness file.
#[test]
fn a_name_used_twice_is_an_error() {
    let shaft = &GOOD[GOOD.find("[[shafts]]").unwrap()..GOOD.find("[[bearings]]").unwrap()];
    let e = err(&format!("{GOOD}\n{shaft}"));
    assert!(
        e.contains("f.toml: shafts.name") && e.contains("`s` is used twice"),
        "{e}"
    );
    let bearing = &GOOD[GOOD.find("[[bearings]]").unwrap()..];
    let e = err(&format!("{GOOD}\n{bearing}"));
    assert!(
        e.contains("f.toml: bearings.name") && e.contains("`NJ306` is used twice"),
        "{e}"
    );
}
