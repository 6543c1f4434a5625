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
