//! The README starts with the two set-up commands, and CI runs the second one.
//!
//! Goal: keep them true — the first is the main job (`cargo run --release`, which is `gearfe run`
//! on the default rig file: that file must exist), the second is the test command that
//! `.ci/run` calls.

use gearfe_e2e::root;

#[test]
fn readme_opens_with_the_main_job_and_the_test_command() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let block = readme
        .split("```sh\n")
        .nth(1)
        .and_then(|b| b.split("```").next())
        .expect("a ```sh block");
    let lines: Vec<&str> = block.lines().collect();
    assert_eq!(
        lines,
        ["cargo run --release", "cargo test --release --workspace"],
        "the README's first code block"
    );
    assert!(
        root().join("pipelines/back_to_back.toml").is_file(),
        "the default rig file of `cargo run --release`"
    );
    let ci = std::fs::read_to_string(root().join(".ci/run")).unwrap();
    // The command as it stands, or piped on (to keep its log) with nothing added to it.
    let calls = |l: &str| {
        let t = l.trim();
        t == lines[1]
            || t.strip_prefix(lines[1])
                .is_some_and(|rest| rest.starts_with(" 2>&1 |") || rest.starts_with(" |"))
    };
    assert!(
        ci.lines().any(calls),
        ".ci/run must call the README's test command"
    );
}
