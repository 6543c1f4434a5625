//! `specmend why` on the unrealizable files people bring: every unrealizable spec in
//! `specs/` and every unrealizable file of slugs' corpus (`../shared/corpus/slugs`). Each
//! core is confirmed by writing the reduced file — the core alone (every other written
//! guarantee deleted), and the core less each of its lines — and checking it from scratch:
//! the core alone is unrealizable, each one-smaller file realizable (vacuously exactly when
//! the diagnosis says so).
//!
//! The corpus files whose diagnosis takes minutes (see `SLOW`) run with
//! `cargo test --release --test diagnosis_files -- --ignored`.

mod external;

use specmend::check::{DEFAULT_NODE_BUDGET, check_source};
use specmend::diagnosis::{self, Blame, CoreLine, Diagnosis, Dropping, Options, Verdict};
use specmend::game::SymbolicGame;
use specmend::ir::logic::Part;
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
/// loses their entries in its `[sys]` lists (comments and layout kept by `toml_edit`).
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
    for (key, section) in [
        ("init", specmend::ir::logic::Section::SysInit),
        ("safety", specmend::ir::logic::Section::SysSafety),
        ("liveness", specmend::ir::logic::Section::SysLiveness),
    ] {
        let mut indices: Vec<usize> = dropped
            .iter()
            .filter(|p| p.section == section)
            .map(|p| p.index)
            .collect();
        indices.sort_unstable();
        let Some(list) = doc["sys"][key].as_array_mut() else {
            assert!(indices.is_empty(), "{key} is not a list");
            continue;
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
