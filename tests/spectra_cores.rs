//! On the Spectra benchmarks' unrealizable files, the core `why` gives is confirmed on
//! exported reduced games: the file's game with only the core's guarantees (every assumption
//! kept, and every formula a reader added, such as a pattern's or a monitor's own
//! constraints) is unrealizable, and without any one of the core's lines it is realizable.
//! Each reduced game is written by `export --slugsin` and solved from its text: by slugs when
//! `SPECMEND_SLUGS` names a slugs binary (an independent solver; the project never builds
//! one), else by specmend's own `.slugsin` reader, which reads every bit as a Boolean of its
//! own, a different encoding from the Spectra reader's.
//!
//! The smallest files first: 12 by default (a debug build spends minutes on them),
//! `SPECMEND_CORES_FILES=all` or a number for more (the note runs them all with slugs in a
//! release build).

#[allow(dead_code)]
mod external;

use specmend::check::{DEFAULT_NODE_BUDGET, check_game};
use specmend::diagnosis::{self, Options};
use specmend::game::SymbolicGame;
use specmend::ir::logic::{Formula, Game, Part, Section};
use specmend::slugs::export::slugsin;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Arc;

/// The guarantees a core may hold: those written in the file (with an origin).
fn written_guarantees(game: &Game) -> Vec<Part> {
    game.origins
        .keys()
        .copied()
        .filter(|p| {
            matches!(
                p.section,
                Section::SysInit | Section::SysSafety | Section::SysLiveness
            )
        })
        .collect()
}

/// `game` with the written guarantees outside `kept` replaced by `true` (the indices of the
/// others stay as they are).
fn keeping(game: &Game, kept: &BTreeSet<Part>) -> Game {
    let mut reduced = game.clone();
    for part in written_guarantees(game) {
        if kept.contains(&part) {
            continue;
        }
        let list = match part.section {
            Section::SysInit => &mut reduced.sys_init,
            Section::SysSafety => &mut reduced.sys_safety,
            _ => &mut reduced.sys_liveness,
        };
        list[part.index] = Arc::new(Formula::Const(true));
    }
    reduced
}

/// Who solves the exported games.
enum Solver {
    Slugs(PathBuf),
    ReadBack,
}

impl Solver {
    fn from_env() -> Solver {
        match std::env::var_os("SPECMEND_SLUGS") {
            Some(bin) => Solver::Slugs(PathBuf::from(bin)),
            None => {
                eprintln!(
                    "SPECMEND_SLUGS is not set: the exported games are solved by specmend's own .slugsin reader"
                );
                Solver::ReadBack
            }
        }
    }

    /// Whether the export of `game` is realizable, solved from the exported text.
    fn realizable(&self, game: &Game, scratch: &Path) -> bool {
        let exported = slugsin(game).expect("a Spectra game is exported");
        match self {
            Solver::ReadBack => {
                let loaded = specmend::load::load(&exported.text, Path::new("reduced.slugsin"))
                    .expect("the export reads back");
                check_game(&loaded.game, DEFAULT_NODE_BUDGET)
                    .expect("the export is solved")
                    .realizable
            }
            Solver::Slugs(bin) => {
                let file = scratch.join("reduced.slugsin");
                std::fs::write(&file, &exported.text).unwrap();
                let out = Command::new(bin)
                    .args(&exported.flags)
                    .arg(&file)
                    .output()
                    .expect("slugs runs");
                let text = String::from_utf8_lossy(&out.stderr).to_string()
                    + &String::from_utf8_lossy(&out.stdout);
                if text.contains("RESULT: Specification is realizable") {
                    true
                } else if text.contains("RESULT: Specification is unrealizable") {
                    false
                } else {
                    panic!("slugs gave no verdict on {}: {text}", file.display())
                }
            }
        }
    }
}

/// How many of the smallest files to test.
fn how_many() -> usize {
    match std::env::var("SPECMEND_CORES_FILES").as_deref() {
        Ok("all") => usize::MAX,
        Ok(n) => n
            .parse()
            .expect("SPECMEND_CORES_FILES is a number or `all`"),
        Err(_) => 12,
    }
}

#[test]
fn the_cores_of_unrealizable_spectra_files_are_confirmed_on_exported_reduced_games() {
    let Some(files) = external::spectra_files() else {
        return;
    };
    let solver = Solver::from_env();
    let scratch = std::env::temp_dir().join(format!("specmend-cores-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    let mut unrealizable: Vec<(usize, PathBuf, String)> = files
        .iter()
        .filter(|f| f.display().to_string().contains("/unrealizable/"))
        .map(|f| {
            let text = std::fs::read_to_string(f).unwrap();
            (text.len(), f.clone(), text)
        })
        .collect();
    unrealizable.sort();
    let mut confirmed = 0;
    let mut failures = Vec::new();
    let mut attempted = 0;
    for (_, file, text) in unrealizable.iter().take(how_many()) {
        let name = file.display().to_string();
        let Ok(loaded) = specmend::load::load(text, file) else {
            continue; // refused files are the reader test's
        };
        let game = SymbolicGame::new(&loaded.game, DEFAULT_NODE_BUDGET).unwrap();
        attempted += 1;
        let d = match diagnosis::diagnose(&loaded, &game, Options::default()) {
            Ok(d) => d,
            Err(e) => {
                // A limit (the node budget), not a wrong core: counted against the share.
                eprintln!("{name}: not diagnosed: {e}");
                continue;
            }
        };
        if d.realizable {
            failures.push(format!("{name}: realizable per specmend"));
            continue;
        }
        if d.core.is_empty() {
            failures.push(format!("{name}: unrealizable with an empty core"));
            continue;
        }
        let core: BTreeSet<Part> = d.core.iter().map(|l| l.part).collect();
        let lines: Vec<usize> = d.core.iter().map(|l| l.line).collect();
        if solver.realizable(&keeping(&loaded.game, &core), &scratch) {
            failures.push(format!(
                "{name}: the core (lines {lines:?}) alone is realizable"
            ));
            continue;
        }
        let mut minimal = true;
        for line in &d.core {
            let mut smaller = core.clone();
            smaller.remove(&line.part);
            if !solver.realizable(&keeping(&loaded.game, &smaller), &scratch) {
                failures.push(format!(
                    "{name}: the core (lines {lines:?}) without line {} is still unrealizable",
                    line.line
                ));
                minimal = false;
                break;
            }
        }
        if minimal {
            confirmed += 1;
            eprintln!("{name}: core of {} lines confirmed", d.core.len());
        }
    }
    std::fs::remove_dir_all(&scratch).ok();
    eprintln!(
        "spectra cores: {confirmed} of {attempted} read files confirmed; failures: {failures:#?}"
    );
    assert!(failures.is_empty(), "{failures:#?}");
    // Every read file is diagnosed and confirmed but for a node budget now and then.
    assert!(
        attempted > 0 && confirmed * 10 >= attempted * 9,
        "{confirmed} of {attempted} confirmed"
    );
}
