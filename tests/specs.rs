//! Every spec in `specs/` says in a comment what `specmend check` answers
//! (`# specmend check: realizable` / `unrealizable` / `realizable, vacuous`); this holds.

use std::path::PathBuf;

#[test]
fn every_spec_gets_the_verdict_its_comment_states() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("specs");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("toml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let claim = text
            .lines()
            .find_map(|l| l.strip_prefix("# specmend check: "))
            .unwrap_or_else(|| panic!("{}: no `# specmend check:` comment", path.display()))
            .trim()
            .to_string();
        let report = specmend::check::check_source(&text, &path).unwrap_or_else(|e| panic!("{e}"));
        let actual = match (report.realizable, report.vacuous) {
            (true, false) => "realizable",
            (true, true) => "realizable, vacuous",
            (false, _) => "unrealizable",
        };
        assert!(
            claim.starts_with(actual),
            "{}: the comment says `{claim}`, specmend says `{actual}`",
            path.display()
        );
        seen += 1;
    }
    assert!(
        seen >= 4,
        "expected the paper example, door, factory and a realizable task"
    );
}

/// A continuous model lowers `<->` with both sides in both polarities (a region is inflated where
/// it occurs negatively, deflated where positively); a chain of them is lowered once per
/// subformula, not once per path (a shared subformula is one node of a graph, not copied: 2^24
/// copies before). 24 nested `door_open <-> (door_open <-> …)` over an input (no polarity) is
/// `true`, so the task keeps its verdict.
#[test]
fn a_chain_of_iffs_in_a_continuous_model_is_lowered_once_per_subformula() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("specs/door_double_integrator.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let rule = r#"safety = ["!door_open' -> !door'"]"#;
    assert!(text.contains(rule));
    let chain = (0..24).fold("true".to_string(), |inner, _| {
        format!("(door_open <-> {inner})")
    });
    let edited = text.replace(
        rule,
        &format!(r#"safety = ["!door_open' -> !door'", "{chain}"]"#),
    );
    let before = specmend::check::check_source(&text, &path).unwrap();
    let after = specmend::check::check_source(&edited, &path).unwrap();
    assert_eq!(
        (after.realizable, after.vacuous),
        (before.realizable, before.vacuous)
    );
}
