//! The import rules of `ARCHITECTURE.md`, read off the source: every `crate::…` path and
//! every external crate named outside comments in `src/`. A new import that crosses a layer
//! fails here with the file and line.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The crate's top-level modules and the ones each may import (ARCHITECTURE.md).
fn allowed() -> BTreeMap<&'static str, Vec<&'static str>> {
    let library = vec![
        "spec",
        "slugs",
        "dddmp",
        "abstraction",
        "dynamics",
        "compile",
        "logic",
        "load",
        "game",
        "check",
        "strategy",
        "explain",
        "revision",
        "session",
        "simulate",
    ];
    let mut cli = library.clone();
    cli.push("tui");
    BTreeMap::from([
        ("logic", vec![]),
        ("dddmp", vec![]),
        ("dynamics", vec![]),
        ("spec", vec!["dynamics"]),
        ("abstraction", vec!["spec", "dynamics", "logic"]),
        ("compile", vec!["spec", "abstraction", "logic"]),
        ("slugs", vec!["logic", "dddmp"]),
        (
            "load",
            vec!["spec", "slugs", "compile", "abstraction", "logic"],
        ),
        ("game", vec!["logic"]),
        (
            "strategy",
            vec!["spec", "compile", "abstraction", "logic", "load", "game"],
        ),
        (
            "check",
            vec![
                "spec",
                "compile",
                "abstraction",
                "logic",
                "load",
                "game",
                "strategy",
            ],
        ),
        ("explain", vec!["spec", "abstraction"]),
        (
            "revision",
            vec![
                "spec",
                "compile",
                "abstraction",
                "logic",
                "load",
                "game",
                "strategy",
                "explain",
            ],
        ),
        (
            "session",
            vec![
                "spec", "compile", "logic", "load", "game", "check", "strategy", "revision",
            ],
        ),
        (
            "simulate",
            vec![
                "spec",
                "compile",
                "abstraction",
                "dynamics",
                "logic",
                "load",
                "game",
                "check",
                "strategy",
                "session",
            ],
        ),
        ("cli", cli),
        ("tui", library),
    ])
}

/// External crates and the top-level modules that may name them.
const EXTERNAL: &[(&str, &[&str])] = &[
    ("ratatui", &["tui"]),
    ("crossterm", &["tui"]),
    ("notify", &["tui"]),
    ("signal_hook", &["tui"]),
    ("biodivine_lib_bdd", &["game", "strategy"]),
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// `src/game/ops.rs` → `game`; `src/tui.rs` → `tui`; `src/lib.rs` → `lib`.
fn top_module(src: &Path, file: &Path) -> String {
    let relative = file.strip_prefix(src).unwrap();
    let first = relative.components().next().unwrap().as_os_str();
    first.to_string_lossy().trim_end_matches(".rs").to_string()
}

/// The code of a line: nothing after `//` (doc comments included).
fn code(line: &str) -> &str {
    line.split("//").next().unwrap_or("")
}

/// The module names that follow `crate::` on a line of code.
fn crate_paths(line: &str) -> Vec<String> {
    line.match_indices("crate::")
        .filter(|(at, _)| {
            // `specmend::…` is not `crate::`; a path segment must start the match.
            line[..*at]
                .chars()
                .last()
                .is_none_or(|c| !c.is_alphanumeric() && c != '_')
        })
        .map(|(at, m)| {
            line[at + m.len()..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect()
        })
        .collect()
}

#[test]
fn imports_follow_the_layers_of_architecture_md() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    let allowed = allowed();
    let mut broken = Vec::new();
    let mut checked = 0;
    for file in &files {
        let module = top_module(&src, file);
        if module == "lib" || module == "main" {
            continue;
        }
        let may = allowed.get(module.as_str()).unwrap_or_else(|| {
            panic!(
                "{}: module `{module}` is not in ARCHITECTURE.md",
                file.display()
            )
        });
        let text = std::fs::read_to_string(file).unwrap();
        for (n, line) in text.lines().enumerate() {
            let line = code(line);
            for target in crate_paths(line) {
                checked += 1;
                let known = allowed.contains_key(target.as_str());
                if known && target != module && !may.contains(&target.as_str()) {
                    broken.push(format!(
                        "{}:{}: `{module}` may not import `{target}`",
                        file.display(),
                        n + 1
                    ));
                }
            }
            for (name, owners) in EXTERNAL {
                let named =
                    line.contains(&format!("{name}::")) || line.contains(&format!("use {name}"));
                if named && !owners.contains(&module.as_str()) {
                    broken.push(format!(
                        "{}:{}: only {owners:?} may use `{name}`",
                        file.display(),
                        n + 1
                    ));
                }
            }
        }
    }
    assert!(checked > 100, "the scan found only {checked} crate paths");
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}

/// The rules themselves: the scan does see a crossing import.
#[test]
fn a_crossing_import_is_seen() {
    assert_eq!(crate_paths("use crate::tui::view;"), ["tui"]);
    assert_eq!(
        crate_paths("    let x = crate::game::ops::Ops::new(1);"),
        ["game"]
    );
    assert!(crate_paths("use specmend::tui;").is_empty());
    assert_eq!(code("let a = 1; // crate::tui"), "let a = 1; ");
    let allowed = allowed();
    assert!(!allowed["game"].contains(&"revision"));
    assert!(!allowed["session"].contains(&"tui"));
}
