//! The import rules of `ARCHITECTURE.md`, read off the source: every `crate::…` path and
//! every external crate named outside comments in `src/`. A new import that crosses a layer
//! fails here with the file and line.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The crate's modules (a top-level module, or a sub-module that is a layer of its own) and
/// the ones each may import (ARCHITECTURE.md).
fn allowed() -> BTreeMap<&'static str, Vec<&'static str>> {
    let library = vec![
        "memory",
        "diagnostic",
        "save",
        "spec",
        "slugs",
        "slugs::dddmp",
        "spectra",
        "abstraction",
        "abstraction::dynamics",
        "ir::logic",
        "ir::lower",
        "load",
        "game",
        "check",
        "strategy",
        "explain",
        "revision",
        "diagnosis",
        "session",
        "simulate",
    ];
    let mut cli = library.clone();
    cli.push("tui");
    BTreeMap::from([
        ("ir", vec!["ir::logic", "ir::lower"]),
        ("diagnostic", vec![]),
        ("memory", vec![]),
        ("ir::logic", vec![]),
        ("slugs::dddmp", vec!["diagnostic"]),
        ("abstraction::dynamics", vec![]),
        ("save", vec![]),
        ("spec", vec!["diagnostic", "abstraction::dynamics"]),
        (
            "abstraction",
            vec!["spec", "abstraction::dynamics", "ir::logic", "memory"],
        ),
        (
            "ir::lower",
            vec!["spec", "abstraction", "abstraction::dynamics", "ir::logic"],
        ),
        ("slugs", vec!["diagnostic", "ir::logic", "slugs::dddmp"]),
        ("spectra", vec!["diagnostic", "ir::logic"]),
        (
            "load",
            vec![
                "spec",
                "slugs",
                "spectra",
                "ir::lower",
                "abstraction",
                "ir::logic",
            ],
        ),
        ("game", vec!["ir::logic", "memory"]),
        (
            "strategy",
            vec![
                "spec",
                "ir::lower",
                "abstraction",
                "ir::logic",
                "load",
                "game",
            ],
        ),
        (
            "check",
            vec![
                "spec",
                "ir::lower",
                "abstraction",
                "ir::logic",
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
                "ir::lower",
                "abstraction",
                "ir::logic",
                "load",
                "game",
                "strategy",
                "explain",
            ],
        ),
        (
            "diagnosis",
            vec!["spec", "ir::lower", "ir::logic", "load", "game", "strategy"],
        ),
        (
            "session",
            vec![
                "spec",
                "ir::lower",
                "ir::logic",
                "load",
                "game",
                "check",
                "strategy",
                "revision",
                "diagnosis",
            ],
        ),
        (
            "simulate",
            vec![
                "diagnostic",
                "spec",
                "ir::lower",
                "abstraction",
                "abstraction::dynamics",
                "ir::logic",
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

/// The layer a module path (`abstraction::dynamics::growth`) belongs to: the longest
/// listed prefix of it.
fn unit<'a>(allowed: &BTreeMap<&'a str, Vec<&'a str>>, path: &str) -> Option<&'a str> {
    allowed
        .keys()
        .filter(|k| path == **k || path.starts_with(&format!("{k}::")))
        .max_by_key(|k| k.len())
        .copied()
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

/// `src/game/ops.rs` → `game::ops`; `src/tui.rs` → `tui`; `src/lib.rs` → `lib`.
fn module_path(src: &Path, file: &Path) -> String {
    let relative = file.strip_prefix(src).unwrap().with_extension("");
    relative
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect::<Vec<_>>()
        .join("::")
}

/// The code of a line: nothing after `//` (doc comments included).
fn code(line: &str) -> &str {
    line.split("//").next().unwrap_or("")
}

/// The module paths (up to three segments) that follow `crate::` on a line of code.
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
            let path: String = line[at + m.len()..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
                .collect();
            path.split("::")
                .filter(|s| !s.is_empty())
                .take(3)
                .collect::<Vec<_>>()
                .join("::")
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
        let path = module_path(&src, file);
        if path == "lib" || path == "main" {
            continue;
        }
        let module = unit(&allowed, &path).unwrap_or_else(|| {
            panic!(
                "{}: module `{path}` is not in ARCHITECTURE.md",
                file.display()
            )
        });
        let may = &allowed[module];
        let text = std::fs::read_to_string(file).unwrap();
        for (n, line) in text.lines().enumerate() {
            let line = code(line);
            for target in crate_paths(line) {
                checked += 1;
                let Some(target) = unit(&allowed, &target) else {
                    continue;
                };
                if target != module && !may.contains(&target) {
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
                let top = module.split("::").next().unwrap_or(module);
                if named && !owners.contains(&top) {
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
    assert_eq!(crate_paths("use crate::tui::view;"), ["tui::view"]);
    assert_eq!(
        crate_paths("    let x = crate::game::ops::Ops::new(1);"),
        ["game::ops::Ops"]
    );
    assert!(crate_paths("use specmend::tui;").is_empty());
    assert_eq!(code("let a = 1; // crate::tui"), "let a = 1; ");
    let allowed = allowed();
    assert_eq!(unit(&allowed, "game::ops::Ops"), Some("game"));
    assert_eq!(
        unit(&allowed, "abstraction::dynamics::growth"),
        Some("abstraction::dynamics")
    );
    assert!(!allowed["game"].contains(&"revision"));
    assert!(!allowed["session"].contains(&"tui"));
}
