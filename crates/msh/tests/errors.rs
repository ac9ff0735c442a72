//! Every error path has a small fixture in meshes/bad/ (made by meshes/bad/make_bad.py), and
//! its message names the file, the line (ASCII) or byte offset (binary) and what went wrong.

mod common;

use common::bad;
use gearfe_msh::{read, Location, MshError};

/// (file, location, phrase the message must contain)
const CASES: &[(&str, Location, &str)] = &[
    (
        "bad_no_meshformat.msh",
        Location::Line(1),
        "not a gmsh mesh file: expected `$MeshFormat` at the start",
    ),
    (
        "bad_version_30.msh",
        Location::Line(2),
        "unsupported MSH version 3.0 (supported: 2.2 (ASCII) and 4.1",
    ),
    (
        "bad_version_40.msh",
        Location::Line(2),
        "unsupported MSH version 4 ",
    ),
    (
        "bad_truncated.msh",
        Location::Line(23),
        "expected x coordinate (a number), found end of file",
    ),
    (
        "bad_missing_end.msh",
        Location::Line(25),
        "expected `$EndNodes` after the last node, found `$Elements`",
    ),
    (
        "bad_unclosed_section.msh",
        Location::Line(33),
        "section `$NodeData` is not closed",
    ),
    (
        "bad_non_numeric.msh",
        Location::Line(23),
        "expected y coordinate (a number), found `1x`",
    ),
    (
        "bad_few_nodes.msh",
        Location::Line(26),
        "declares 5 nodes but only 4 have coordinates",
    ),
    (
        "bad_node_ref.msh",
        Location::Line(31),
        "element 2 refers to node 999, which is not in $Nodes",
    ),
    (
        "bad_element_type.msh",
        Location::Line(30),
        "unknown element type code 99",
    ),
    (
        "bad_duplicate_node.msh",
        Location::Line(20),
        "duplicate node tag 2",
    ),
    (
        "bad_physical_dim.msh",
        Location::Line(6),
        "physical name \"clamp\" is given for a group of dimension 1",
    ),
    (
        "bad_entity_ref.msh",
        Location::Line(30),
        "entity of dimension 3 tag 7, which is not in $Entities",
    ),
    (
        "bad_no_elements.msh",
        Location::Line(26),
        "expected a `$Elements` section",
    ),
    (
        "bad_22_node_ref.msh",
        Location::Line(17),
        "element 1 refers to node 999, which is not in $Nodes",
    ),
    (
        "bad_22_few_elements.msh",
        Location::Line(18),
        "$Elements declares 3 elements but only 1",
    ),
    (
        "bad_bin_data_size.msh",
        Location::Offset(17),
        "binary data-size 4 is not supported: expected 8",
    ),
    ("bad_bin_big_endian.msh", Location::Offset(20), "big-endian"),
    (
        "bad_bin_truncated.msh",
        Location::Offset(420),
        "found only 2 bytes before the end of the file",
    ),
    (
        "bad_bin_node_ref.msh",
        Location::Offset(460),
        "element 1 refers to node 999",
    ),
];

#[test]
fn each_bad_fixture_fails_with_file_location_and_reason() {
    for &(name, at, phrase) in CASES {
        let path = bad(name);
        let err = read(&path).expect_err(name);
        let msg = err.to_string();
        assert_eq!(err.location(), Some(at), "{msg}");
        let loc = match at {
            Location::Line(l) => format!("{name}:{l}: "),
            Location::Offset(o) => format!("{name}:byte {o}: "),
        };
        assert!(msg.contains(&loc), "{msg} should contain {loc}");
        assert!(msg.contains(phrase), "{msg} should contain {phrase}");
    }
}

#[test]
fn every_bad_fixture_on_disk_is_covered_and_the_good_ones_read() {
    let dir = bad("");
    for entry in std::fs::read_dir(&dir).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if name.starts_with("bad_") {
            assert!(
                CASES.iter().any(|c| c.0 == name),
                "{name} has no expected message"
            );
        } else if name.starts_with("good_") {
            let m = read(&dir.join(&name)).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(m.nodes.len(), 4, "{name}");
        }
    }
}

#[test]
fn a_missing_file_is_an_io_error_naming_it() {
    let err = read(std::path::Path::new("no/such/mesh.msh")).unwrap_err();
    assert!(matches!(err, MshError::Io { .. }));
    assert!(err
        .to_string()
        .starts_with("no/such/mesh.msh: cannot read the file"));
}

#[test]
fn binary_msh22_and_unknown_file_types_are_refused_with_the_supported_list() {
    let e = gearfe_msh::parse(b"$MeshFormat\n2.2 1 8\n", "x.msh")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("MSH 2.2 binary files are not supported (supported: 2.2 (ASCII)"),
        "{e}"
    );
    let e = gearfe_msh::parse(b"$MeshFormat\n4.1 2 8\n", "x.msh")
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("x.msh:2: expected file type 0 (ASCII) or 1 (binary), found 2"),
        "{e}"
    );
}

/// Issue 17: a mesh path may point at any file of the machine; the message names the file and
/// says it is not a mesh, without quoting a line of it.
#[test]
fn a_foreign_file_is_named_not_quoted() {
    let dir = std::env::temp_dir().join(format!("gearfe_msh_foreign_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("passwd.msh");
    std::fs::write(&f, "root:x:0:0:secret-token:/root:/bin/bash\n").unwrap();
    let e = read(&f).unwrap_err().to_string();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        e.contains("passwd.msh") && e.contains("not a gmsh mesh file"),
        "{e}"
    );
    assert!(!e.contains("secret-token") && !e.contains("root:x"), "{e}");
}
