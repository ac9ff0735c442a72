//! The example of `docs/stiffness-schema.md` is a valid version 2 file.

#[test]
fn the_schema_docs_example_parses() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../docs/stiffness-schema.md"
    );
    let doc = std::fs::read_to_string(path).unwrap();
    let start = doc.find("```json\n").expect("a json block") + "```json\n".len();
    let end = start + doc[start..].find("```").expect("its end");
    let s = gearfe_stiffness::parse(&doc[start..end], path).unwrap_or_else(|e| panic!("{e}"));
    let m = &s.gear_meshes["stage2"];
    assert_eq!(
        m.direction,
        gearfe_stiffness::Direction::TransverseLineOfAction
    );
    assert_eq!(m.load_cases[0].curve.as_ref().unwrap().tooth_pairs.len(), 2);
    assert_eq!(s.provenance[0].inputs.len(), 1);
}
