//! `specmend why` on the unrealizable files people bring: every unrealizable spec in
//! `specs/` and every unrealizable file of slugs' corpus (the external corpus, found by `tests/external/mod.rs`). Each
//! core is confirmed by writing the reduced file — the core alone (every other written
//! guarantee deleted), and the core less each of its lines — and checking it from scratch:
//! the core alone is unrealizable, each one-smaller file realizable (vacuously exactly when
//! the diagnosis says so).
//!
//! The corpus files whose diagnosis takes minutes (see `SLOW`) run with
//! `cargo test --release --test diagnosis_files -- --ignored`.

mod external;

use specmend::check::{DEFAULT_NODE_BUDGET, check_source};
use specmend::diagnosis::{
    self, Blame, CoreLine, Diagnosis, Dropping, FileVerdict, Options, Verdict,
};
use specmend::game::SymbolicGame;
use specmend::ir::logic::{Part, Section};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn corpus() -> PathBuf {
    external::path("slugs")
}

/// Corpus files whose diagnosis takes over a minute here (release build, 2 cores).
const SLOW: &[&str] = &[
    "generated/cinderella_stepmother_n6c1_14_by_5.structuredslugs",
    "generated/factory_assembly_5x6_2_0errors.structuredslugs",
    "generated/moving_obstacle_24x24_8glitches.structuredslugs",
    "generated/moving_obstacle_32x32_12glitches.structuredslugs",
];

/// The corpus files slugs decides (not `unknown` in `verdicts.tsv`), with the `.slugsin`
/// slugs' compiler made beside each generated `.structuredslugs`.
fn decided_corpus() -> Vec<String> {
    let table = std::fs::read_to_string(corpus().join("verdicts.tsv")).expect("verdicts.tsv");
    let mut files = Vec::new();
    for line in table.lines().skip(1) {
        let cols: Vec<&str> = line.split('\t').collect();
        if cols.get(1) == Some(&"unknown") {
            continue;
        }
        files.push(cols[0].to_string());
        if let Some(stem) = cols[0].strip_suffix(".structuredslugs") {
            let twin = format!("{stem}.slugsin");
            if corpus().join(&twin).is_file() {
                files.push(twin);
            }
        }
    }
    files
}

/// Whether `file` is one of [`SLOW`] or its compiled twin.
fn slow(file: &str) -> bool {
    SLOW.iter().any(|s| {
        file == *s
            || s.strip_suffix(".structuredslugs")
                .is_some_and(|stem| file == format!("{stem}.slugsin"))
    })
}

/// The corpus files slugs calls unrealizable.
fn unrealizable_corpus() -> Vec<String> {
    let table = std::fs::read_to_string(corpus().join("verdicts.tsv")).expect("verdicts.tsv");
    table
        .lines()
        .skip(1)
        .filter_map(|line| {
            let cols: Vec<&str> = line.split('\t').collect();
            (cols.get(1) == Some(&"unrealizable")).then(|| cols[0].to_string())
        })
        .collect()
}

fn diagnose(source: &str, path: &Path) -> Diagnosis {
    let loaded = specmend::load::load(source, path).unwrap_or_else(|e| panic!("{e}"));
    let game = SymbolicGame::new(&loaded.game, DEFAULT_NODE_BUDGET).unwrap();
    diagnosis::diagnose(&loaded, &game, Options::default()).unwrap()
}

/// The written guarantees a core search may drop: every written formula of the guarantee
/// sections (for TOML tasks `sys.init` stays: it says where the robot starts).
fn droppable(source: &str, path: &Path) -> Vec<Part> {
    let loaded = specmend::load::load(source, path).unwrap();
    loaded
        .game
        .origins
        .keys()
        .filter(|p| p.section.is_guarantee())
        .filter(|p| loaded.task.is_none() || p.section != specmend::ir::logic::Section::SysInit)
        .copied()
        .collect()
}

/// `source` without the formulas `dropped`: a slugs file loses their lines; a TOML task
/// loses their entries in its lists (comments and layout kept by `toml_edit`).
fn without(source: &str, path: &Path, dropped: &BTreeSet<Part>) -> String {
    let loaded = specmend::load::load(source, path).unwrap();
    if loaded.task.is_none() {
        let lines: BTreeSet<usize> = dropped
            .iter()
            .map(|p| loaded.game.origins[p].line)
            .collect();
        return source
            .split('\n')
            .enumerate()
            .map(|(i, l)| if lines.contains(&(i + 1)) { "" } else { l })
            .collect::<Vec<_>>()
            .join("\n");
    }
    let mut doc: toml_edit::DocumentMut = source.parse().unwrap();
    use specmend::ir::logic::Section;
    for (table, key, section) in [
        ("sys", "init", Section::SysInit),
        ("sys", "safety", Section::SysSafety),
        ("sys", "liveness", Section::SysLiveness),
        ("env", "init", Section::EnvInit),
        ("env", "safety", Section::EnvSafety),
        ("env", "liveness", Section::EnvLiveness),
    ] {
        let mut indices: Vec<usize> = dropped
            .iter()
            .filter(|p| p.section == section)
            .map(|p| p.index)
            .collect();
        indices.sort_unstable();
        if indices.is_empty() {
            continue;
        }
        if doc[table][key].is_str() {
            // A one-formula init written as a string.
            assert_eq!(indices, [0], "{table}.{key}");
            doc[table][key] = toml_edit::value(toml_edit::Array::new());
            continue;
        }
        let Some(list) = doc[table][key].as_array_mut() else {
            panic!("{table}.{key} is not a list");
        };
        for i in indices.into_iter().rev() {
            list.remove(i);
        }
    }
    doc.to_string()
}

/// Confirms one file's diagnosis by the reduced files; returns what is wrong.
fn confirm(source: &str, path: &Path, d: &Diagnosis) -> Vec<String> {
    let mut wrong = Vec::new();
    if d.verdict != Verdict::Unrealizable || d.blame.is_none() {
        return vec![format!("why says {:?} / {:?}", d.verdict, d.blame)];
    }
    let core: BTreeSet<Part> = d.core.iter().map(|l| l.part).collect();
    let others: BTreeSet<Part> = droppable(source, path)
        .into_iter()
        .filter(|p| !core.contains(p))
        .collect();
    let alone = without(source, path, &others);
    match check_source(&alone, path) {
        Ok(r) if !r.realizable => {}
        other => wrong.push(format!("the core alone is not unrealizable: {other:?}")),
    }
    for line in &d.core {
        let mut dropped = others.clone();
        dropped.insert(line.part);
        let smaller = without(source, path, &dropped);
        let expected = |r: &specmend::check::CheckReport| match line.dropping {
            Dropping::Realizable => r.realizable && !r.vacuous,
            Dropping::Vacuous => r.realizable && r.vacuous,
            Dropping::Conflicting => !r.realizable,
        };
        match check_source(&smaller, path) {
            Ok(r) if expected(&r) => {}
            other => wrong.push(format!(
                "without line {} ({} #{}) the diagnosis says {:?}, the reduced file: {:?}",
                line.line, line.section, line.index, line.dropping, other
            )),
        }
    }
    wrong
}

fn confirm_files(files: &[PathBuf]) {
    let mut wrong = Vec::new();
    for file in files {
        let source = std::fs::read_to_string(file).unwrap();
        let d = diagnose(&source, file);
        let lines: Vec<String> = d.core.iter().map(CoreLine::summary).collect();
        println!(
            "{}: the {} is to blame; core {:?}",
            file.display(),
            d.blame.map_or("?", Blame::word),
            lines
        );
        for w in confirm(&source, file, &d) {
            wrong.push(format!("{}: {w}", file.display()));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn every_unrealizable_spec_of_the_project_gets_a_confirmed_core() {
    let mut files = Vec::new();
    for entry in std::fs::read_dir(root().join("specs")).unwrap() {
        let path = entry.unwrap().path();
        let source = std::fs::read_to_string(&path).unwrap();
        if !check_source(&source, &path).unwrap().realizable {
            files.push(path);
        }
    }
    files.sort();
    assert!(files.len() >= 4, "{files:?}");
    confirm_files(&files);
}

#[test]
fn every_unrealizable_corpus_file_gets_a_confirmed_core() {
    if external::absent("slugs") {
        return;
    }
    let files: Vec<PathBuf> = unrealizable_corpus()
        .iter()
        .filter(|f| !SLOW.contains(&f.as_str()))
        .map(|f| corpus().join(f))
        .collect();
    assert!(files.len() >= 10, "{files:?}");
    confirm_files(&files);
}

#[test]
#[ignore = "minutes: the corpus's slowest unrealizable files"]
fn the_slowest_unrealizable_corpus_files_get_a_confirmed_core() {
    if external::absent("slugs") {
        return;
    }
    let files: Vec<PathBuf> = SLOW.iter().map(|f| corpus().join(f)).collect();
    confirm_files(&files);
}

/// What `check` says of a file, in the words of `dropping_from_file`.
fn file_verdict(r: &specmend::check::CheckReport) -> FileVerdict {
    match (r.realizable, r.vacuous) {
        (true, false) => FileVerdict::Realizable,
        (true, true) => FileVerdict::Vacuous,
        (false, _) => FileVerdict::Unrealizable,
    }
}

/// Confirms every `dropping_from_file` of one file's diagnosis by checking the file with the
/// line deleted, and every `another_conflict` by checking it with only those guarantees (or
/// init lines) left; returns what is wrong and how many lines were confirmed.
fn confirm_deletions(source: &str, path: &Path, d: &Diagnosis) -> (Vec<String>, usize) {
    let mut lines: Vec<&CoreLine> = d.core.iter().collect();
    lines.extend(&d.together_core);
    lines.extend(&d.breakable_assumptions);
    lines.extend(d.false_assumptions.iter().flat_map(|f| &f.lines));
    lines.sort_by_key(|l| l.part);
    lines.dedup_by_key(|l| l.part);
    let loaded = specmend::load::load(source, path).unwrap();
    let part_of = |r: &specmend::diagnosis::LineRef| {
        loaded
            .game
            .origins
            .iter()
            .find(|(p, o)| {
                o.line == r.line
                    && p.index == r.index
                    && diagnosis::section_name(&loaded, p.section) == r.section
            })
            .map(|(p, _)| *p)
    };
    let mut wrong = Vec::new();
    for line in &lines {
        let edited = without(source, path, &BTreeSet::from([line.part]));
        match check_source(&edited, path) {
            Ok(r) if file_verdict(&r) == line.dropping_from_file => {}
            other => wrong.push(format!(
                "deleting line {} ({}) is {:?}, check of the edited file: {other:?}",
                line.line,
                line.place(),
                line.dropping_from_file
            )),
        }
        if line.another_conflict.is_empty() {
            continue;
        }
        let kept: BTreeSet<Part> = line.another_conflict.iter().filter_map(part_of).collect();
        if kept.contains(&line.part) || kept.len() != line.another_conflict.len() {
            wrong.push(format!(
                "line {}: other conflict {:?}",
                line.line, line.another_conflict
            ));
            continue;
        }
        let no_start = d.verdict == Verdict::NoInitialPosition;
        let others: BTreeSet<Part> = loaded
            .game
            .origins
            .keys()
            .filter(|p| {
                if no_start {
                    matches!(p.section, Section::EnvInit | Section::SysInit)
                } else {
                    p.section.is_guarantee()
                        && (loaded.task.is_none() || p.section != Section::SysInit)
                }
            })
            .filter(|p| !kept.contains(p))
            .copied()
            .collect();
        let alone = without(source, path, &others);
        let fails = match check_source(&alone, path) {
            Ok(r) if no_start => r.initial_positions == 0.0,
            Ok(r) => !r.realizable,
            Err(_) => false,
        };
        if !fails {
            wrong.push(format!(
                "line {}: the other conflict {:?} alone does not fail",
                line.line, line.another_conflict
            ));
        }
    }
    (wrong, lines.len())
}

#[test]
fn every_deletion_label_is_true_of_the_file() {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("specs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    if !external::absent("slugs") {
        let mut skipped = Vec::new();
        for file in decided_corpus() {
            if slow(&file) {
                skipped.push(file);
            } else {
                files.push(corpus().join(file));
            }
        }
        // The skip is said, not silent (`--ignored` runs them).
        use std::io::Write;
        let _ = writeln!(
            std::io::stderr(),
            "skipped (minutes each; slugs' unknown files are not listed): {}",
            skipped.join(", ")
        );
    }
    confirm_all_deletions(&files);
}

#[test]
#[ignore = "minutes: the corpus's slowest files"]
fn every_deletion_label_of_the_slowest_corpus_files_is_true_of_the_file() {
    if external::absent("slugs") {
        return;
    }
    let files: Vec<PathBuf> = decided_corpus()
        .into_iter()
        .filter(|f| slow(f))
        .map(|f| corpus().join(f))
        .collect();
    confirm_all_deletions(&files);
}

fn confirm_all_deletions(files: &[PathBuf]) {
    let mut wrong = Vec::new();
    let mut confirmed = 0;
    let mut diagnosed = 0;
    for file in files {
        let source = std::fs::read_to_string(file).unwrap();
        let report = check_source(&source, file).unwrap();
        if report.realizable && !report.vacuous && report.initial_positions > 0.0 {
            continue;
        }
        let d = diagnose(&source, file);
        diagnosed += 1;
        let (w, n) = confirm_deletions(&source, file, &d);
        println!("{}: {:?}, {n} lines confirmed", file.display(), d.verdict);
        confirmed += n;
        wrong.extend(w.into_iter().map(|w| format!("{}: {w}", file.display())));
    }
    println!("{diagnosed} files diagnosed, {confirmed} deletions confirmed");
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    assert!(files.is_empty() || confirmed > 0);
}
