//! `specmend new FILE`: a commented starter task that checks realizable, written once and
//! never over an existing file.

mod common;

use common::specmend_in as specmend;
use std::path::{Path, PathBuf};

/// An empty folder of this test's own.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("specmend-new-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The folder's entries, sorted (a temporary file left behind would show here).
fn entries(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn the_starter_task_is_written_and_checks_realizable() {
    let dir = folder("fresh");
    let out = specmend(&["new", "my_task.toml"], &dir);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("Wrote my_task.toml"), "{stdout}");
    assert!(
        stdout.contains("`specmend my_task.toml`"),
        "the next command: {stdout}"
    );
    assert_eq!(
        entries(&dir),
        ["my_task.toml"],
        "only the task, no temporary file"
    );

    let text = std::fs::read_to_string(dir.join("my_task.toml")).unwrap();
    // What the starter task must teach: a region, an obstacle, a sensor input, a goal.
    for part in [
        "regions = {",
        "#",
        "inputs = [\"person\"]",
        "liveness = [\"home\", \"kitchen\"]",
    ] {
        assert!(text.contains(part), "{part:?} not in the starter");
    }
    // Every line that is not blank teaches something: a comment line, or a comment beside it.
    for (k, line) in text.lines().enumerate() {
        let line = line.trim();
        assert!(
            line.is_empty() || line.starts_with('#') || line.contains(" # "),
            "line {} has no comment: {line}",
            k + 1
        );
    }

    let out = specmend(&["check", "my_task.toml"], &dir);
    let checked = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{checked}");
    assert!(
        checked.starts_with("my_task.toml: realizable\n"),
        "{checked}"
    );
    assert!(
        out.stderr.is_empty(),
        "no warning: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn new_never_overwrites_a_file() {
    let dir = folder("exists");
    let mine = "# my own task, not to be lost\n";
    std::fs::write(dir.join("task.toml"), mine).unwrap();
    let out = specmend(&["new", "task.toml"], &dir);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("task.toml") && stderr.contains("exists"),
        "{stderr}"
    );
    assert!(
        out.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("task.toml")).unwrap(),
        mine
    );
    assert_eq!(entries(&dir), ["task.toml"]);

    // A second `new` on a file the first one wrote fails too and leaves it as it was.
    assert_eq!(
        specmend(&["new", "starter.toml"], &dir).status.code(),
        Some(0)
    );
    let first = std::fs::read(dir.join("starter.toml")).unwrap();
    let again = specmend(&["new", "starter.toml"], &dir);
    assert_eq!(again.status.code(), Some(2));
    assert_eq!(std::fs::read(dir.join("starter.toml")).unwrap(), first);
    assert_eq!(entries(&dir), ["starter.toml", "task.toml"]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn new_into_a_missing_folder_is_an_error_naming_the_file() {
    let dir = folder("missing");
    let out = specmend(&["new", "no/such/folder/task.toml"], &dir);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("no/such/folder/task.toml"), "{stderr}");
    assert!(entries(&dir).is_empty());
    let _ = std::fs::remove_dir_all(&dir);
}
