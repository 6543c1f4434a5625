//! `specmend why` on generated grid tasks, judged by the independent referee
//! (`tests/referee/`): the blame decision against the referee's cooperative game, and every
//! core against the referee's solver (the core unrealizable, each one-smaller set realizable,
//! vacuously exactly when the diagnosis says so; for tasks without initial positions, the
//! init lines contradictory and each one-smaller set not).

#[allow(dead_code)]
mod referee;

use referee::generator::{Task, random_task};
use referee::solver::{initial_wins, solve, together_wins};
use specmend::check::DEFAULT_NODE_BUDGET;
use specmend::diagnosis::{self, Blame, CoreLine, Diagnosis, Dropping, Options, Verdict};
use specmend::game::SymbolicGame;
use std::collections::BTreeMap;
use std::path::Path;

/// Unrealizable generated specs to diagnose (at least).
const WANT: usize = 300;
const MAX_SEEDS: u64 = 5000;

fn diagnose(task: &Task) -> Result<Diagnosis, String> {
    let text = task.to_toml();
    let loaded = specmend::load::load(&text, Path::new("t.toml")).map_err(|e| e.to_string())?;
    let game = SymbolicGame::new(&loaded.game, DEFAULT_NODE_BUDGET).map_err(|e| e.to_string())?;
    diagnosis::diagnose(&loaded, &game, Options::default()).map_err(|e| e.to_string())
}

/// `task` with only the lines of `keep` in the sections `keep` speaks of (`sys.safety` and
/// `sys.liveness`, or the init sections); other sections as they are.
fn reduced(task: &Task, keep: &[&CoreLine], sections: &[&str]) -> Task {
    let mut t = task.clone();
    let kept = |section: &str, list: &mut Vec<referee::formula::Formula>| {
        if !sections.contains(&section) {
            return;
        }
        let old = std::mem::take(list);
        *list = old
            .into_iter()
            .enumerate()
            .filter(|(i, _)| keep.iter().any(|l| l.section == section && l.index == *i))
            .map(|(_, f)| f)
            .collect();
    };
    kept("sys.safety", &mut t.sys.safety);
    kept("sys.liveness", &mut t.sys.liveness);
    kept("env.init", &mut t.env.init);
    kept("sys.init", &mut t.sys.init);
    t
}

/// The referee's judgement of one guarantee core; `None` when it agrees.
fn judge_core(task: &Task, core: &[CoreLine]) -> Option<String> {
    const SECTIONS: [&str; 2] = ["sys.safety", "sys.liveness"];
    let all: Vec<&CoreLine> = core.iter().collect();
    let whole = solve(&reduced(task, &all, &SECTIONS));
    if whole.realizable {
        return Some(format!("the core is realizable: {whole:?}"));
    }
    for line in core {
        let rest: Vec<&CoreLine> = core.iter().filter(|l| *l != line).collect();
        let v = solve(&reduced(task, &rest, &SECTIONS));
        let expected = match line.dropping {
            Dropping::Realizable => v.realizable && !v.vacuous,
            Dropping::Vacuous => v.realizable && v.vacuous,
            Dropping::Conflicting => !v.realizable,
        };
        if !expected {
            return Some(format!(
                "dropping line {} ({} #{}) is {:?}, the referee says {v:?}",
                line.line, line.section, line.index, line.dropping
            ));
        }
    }
    None
}

/// The referee's judgement of the lines that lose even with a helping environment, from a
/// start that loses the game as written (from any start that loses together, when every
/// such start wins the game): with them alone the two players together still lose from one
/// of those starts, without any one of them they win from all of them.
fn judge_together_core(task: &Task, core: &[CoreLine]) -> Option<String> {
    const SECTIONS: [&str; 2] = ["sys.safety", "sys.liveness"];
    let starts = initial_wins(task);
    let losing_both: Vec<usize> = (0..starts.len())
        .filter(|&i| !starts[i].0 && !starts[i].1)
        .collect();
    let targets = if losing_both.is_empty() {
        (0..starts.len()).filter(|&i| !starts[i].1).collect()
    } else {
        losing_both
    };
    let loses = |lines: &[&CoreLine]| {
        let together = initial_wins(&reduced(task, lines, &SECTIONS));
        targets.iter().any(|&i| !together[i].1)
    };
    let all: Vec<&CoreLine> = core.iter().collect();
    if !loses(&all) {
        return Some("the cooperative core wins together from every target start".to_string());
    }
    for line in core {
        let rest: Vec<&CoreLine> = core.iter().filter(|l| *l != line).collect();
        if loses(&rest) {
            return Some(format!(
                "the cooperative core without line {} still loses together",
                line.line
            ));
        }
    }
    None
}

/// The referee's judgement of an init core (a task without initial positions).
fn judge_init_core(task: &Task, core: &[CoreLine]) -> Option<String> {
    const SECTIONS: [&str; 2] = ["env.init", "sys.init"];
    let all: Vec<&CoreLine> = core.iter().collect();
    if solve(&reduced(task, &all, &SECTIONS)).initial != 0 {
        return Some("the init core has initial positions".to_string());
    }
    for line in core {
        let rest: Vec<&CoreLine> = core.iter().filter(|l| *l != line).collect();
        if solve(&reduced(task, &rest, &SECTIONS)).initial == 0 {
            return Some(format!(
                "the init core without line {} still has none",
                line.line
            ));
        }
    }
    None
}

#[test]
fn blame_and_cores_are_confirmed_by_the_referee() {
    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    let mut wrong = Vec::new();
    let mut unrealizable = 0;
    let mut slowest = 0f64;
    for seed in 0..MAX_SEEDS {
        if unrealizable >= WANT {
            break;
        }
        let task = random_task(seed);
        let verdict = solve(&task);
        if verdict.realizable {
            continue;
        }
        let started = std::time::Instant::now();
        let diagnosed = diagnose(&task);
        // A measurement for the closing note (printed, never asserted).
        slowest = slowest.max(started.elapsed().as_secs_f64());
        let d = match diagnosed {
            Ok(d) => d,
            Err(e) => {
                wrong.push(format!("seed {seed}: {e}"));
                continue;
            }
        };
        if verdict.initial == 0 {
            *counts.entry("no initial position".into()).or_default() += 1;
            if d.verdict != Verdict::NoInitialPosition {
                wrong.push(format!(
                    "seed {seed}: no initial position, why says {:?}",
                    d.verdict
                ));
            } else if let Some(e) = judge_init_core(&task, &d.core) {
                wrong.push(format!("seed {seed}: {e}\n{}", task.to_toml()));
            }
            continue;
        }
        unrealizable += 1;
        let expected = if together_wins(&task) {
            Blame::Environment
        } else {
            Blame::Robot
        };
        *counts
            .entry(format!("blame {}", expected.word()))
            .or_default() += 1;
        *counts
            .entry(format!("core of {} lines", d.core.len()))
            .or_default() += 1;
        if d.realizable || d.verdict != Verdict::Unrealizable {
            wrong.push(format!("seed {seed}: why says {:?}", d.verdict));
            continue;
        }
        if d.blame != Some(expected) {
            wrong.push(format!(
                "seed {seed}: blame {:?}, the referee's cooperative game says {expected:?}\n{}",
                d.blame,
                task.to_toml()
            ));
        }
        if let Some(e) = judge_core(&task, &d.core) {
            wrong.push(format!("seed {seed}: {e}\n{}", task.to_toml()));
        }
        if expected == Blame::Robot
            && let Some(e) = judge_together_core(&task, &d.together_core)
        {
            wrong.push(format!("seed {seed}: {e}\n{}", task.to_toml()));
        }
    }
    println!("unrealizable generated specs diagnosed: {unrealizable}");
    println!("  slowest diagnosis: {slowest:.3} s");
    for (label, n) in &counts {
        println!("  {label}: {n}");
    }
    assert!(
        unrealizable >= WANT,
        "only {unrealizable} unrealizable specs"
    );
    assert!(wrong.is_empty(), "{}", wrong.join("\n\n"));
    for blame in ["blame environment", "blame robot"] {
        assert!(
            counts.get(blame).copied().unwrap_or(0) > 0,
            "no case of {blame}"
        );
    }
}
