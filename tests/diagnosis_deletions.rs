//! Every `dropping_from_file` label of `specmend why` on generated grid tasks, confirmed by
//! the independent referee (`tests/referee/`): the line is deleted from the referee's own
//! task (its section and index) and the smaller task solved from scratch. Covered: the
//! core, the cooperative core, the assumptions that cannot hold and the assumptions the
//! robot could break, of unrealizable tasks (the robot or the environment to blame), of
//! vacuous tasks and of tasks without a start. Every `another_conflict` is confirmed too:
//! the task with only those guarantees (or init lines) still fails the same way.

#[allow(dead_code)]
mod referee;

use referee::formula::Formula;
use referee::generator::{Task, random_task};
use referee::solver::{Verdict, solve, together_wins};
use specmend::check::DEFAULT_NODE_BUDGET;
use specmend::diagnosis::{self, CoreLine, Diagnosis, FileVerdict, LineRef, Options};
use specmend::game::SymbolicGame;
use std::collections::BTreeMap;
use std::path::Path;

/// Generated tasks to diagnose (at least): unrealizable, vacuous or without a start.
const WANT: usize = 300;
const MAX_SEEDS: u64 = 6000;

fn diagnose(text: &str) -> Result<Diagnosis, String> {
    let loaded = specmend::load::load(text, Path::new("t.toml")).map_err(|e| e.to_string())?;
    let game = SymbolicGame::new(&loaded.game, DEFAULT_NODE_BUDGET).map_err(|e| e.to_string())?;
    diagnosis::diagnose(&loaded, &game, Options::default()).map_err(|e| e.to_string())
}

/// The list of `task` that a section name of the TOML format names.
fn section<'a>(task: &'a mut Task, name: &str) -> &'a mut Vec<Formula> {
    match name {
        "env.init" => &mut task.env.init,
        "env.safety" => &mut task.env.safety,
        "env.liveness" => &mut task.env.liveness,
        "sys.init" => &mut task.sys.init,
        "sys.safety" => &mut task.sys.safety,
        "sys.liveness" => &mut task.sys.liveness,
        other => panic!("no section {other}"),
    }
}

/// `task` without formula `index` of `name`.
fn without(task: &Task, name: &str, index: usize) -> Task {
    let mut t = task.clone();
    section(&mut t, name).remove(index);
    t
}

/// The referee's verdict in the words of `dropping_from_file`.
fn label(v: Verdict) -> FileVerdict {
    match (v.realizable, v.vacuous) {
        (true, false) => FileVerdict::Realizable,
        (true, true) => FileVerdict::Vacuous,
        (false, _) => FileVerdict::Unrealizable,
    }
}

/// `task` with only the formulas `refs` in the sections `sections` (the other sections as
/// they are).
fn only(task: &Task, refs: &[LineRef], sections: &[&str]) -> Task {
    let mut t = task.clone();
    for &name in sections {
        let keep: Vec<usize> = refs
            .iter()
            .filter(|r| r.section == name)
            .map(|r| r.index)
            .collect();
        let list = section(&mut t, name);
        let old = std::mem::take(list);
        *list = old
            .into_iter()
            .enumerate()
            .filter(|(i, _)| keep.contains(i))
            .map(|(_, f)| f)
            .collect();
    }
    t
}

/// What is wrong with the labels of `d`'s lines, judged by the referee.
fn judge(task: &Task, d: &Diagnosis) -> Vec<String> {
    let mut lines: Vec<&CoreLine> = d.core.iter().collect();
    lines.extend(&d.together_core);
    lines.extend(&d.breakable_assumptions);
    lines.extend(d.false_assumptions.iter().flat_map(|f| &f.lines));
    lines.sort_by_key(|l| (l.section.clone(), l.index));
    lines.dedup_by_key(|l| (l.section.clone(), l.index));
    let mut wrong = Vec::new();
    for line in lines {
        let v = solve(&without(task, &line.section, line.index));
        if label(v) != line.dropping_from_file {
            wrong.push(format!(
                "deleting line {} ({} #{}) is {:?}, the referee says {v:?}",
                line.line, line.section, line.index, line.dropping_from_file
            ));
        }
        if line.another_conflict.is_empty() {
            continue;
        }
        if line
            .another_conflict
            .iter()
            .any(|r| r.section == line.section && r.index == line.index)
        {
            wrong.push(format!("line {}'s other conflict holds it", line.line));
        }
        let failing = match d.verdict {
            diagnosis::Verdict::NoInitialPosition => {
                let t = only(task, &line.another_conflict, &["env.init", "sys.init"]);
                solve(&t).initial == 0
            }
            _ => {
                let t = only(
                    task,
                    &line.another_conflict,
                    &["sys.safety", "sys.liveness"],
                );
                !solve(&t).realizable
            }
        };
        if !failing {
            wrong.push(format!(
                "line {}'s other conflict {:?} does not fail",
                line.line, line.another_conflict
            ));
        }
    }
    wrong
}

#[test]
fn every_deletion_label_is_confirmed_by_the_referee() {
    let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
    let mut labels: BTreeMap<String, usize> = BTreeMap::new();
    let mut wrong = Vec::new();
    let mut diagnosed = 0;
    for seed in 0..MAX_SEEDS {
        if diagnosed >= WANT {
            break;
        }
        let task = random_task(seed);
        let verdict = solve(&task);
        let kind = match (verdict.realizable, verdict.vacuous, verdict.initial) {
            (true, false, _) => continue,
            (true, true, _) => "vacuous",
            (false, _, 0) => "no initial position",
            (false, _, _) if together_wins(&task) => "unrealizable, the environment to blame",
            (false, _, _) => "unrealizable, the robot to blame",
        };
        let text = task.to_toml();
        let d = match diagnose(&text) {
            Ok(d) => d,
            Err(e) => {
                wrong.push(format!("seed {seed}: {e}"));
                continue;
            }
        };
        diagnosed += 1;
        *counts.entry(kind).or_default() += 1;
        for line in d.core.iter().chain(&d.together_core) {
            *labels
                .entry(format!("{:?}", line.dropping_from_file))
                .or_default() += 1;
        }
        for w in judge(&task, &d) {
            wrong.push(format!("seed {seed} ({kind}): {w}\n{text}"));
        }
    }
    println!("generated tasks diagnosed: {diagnosed}");
    for (kind, n) in &counts {
        println!("  {kind}: {n}");
    }
    for (label, n) in &labels {
        println!("  core lines labelled {label}: {n}");
    }
    assert!(diagnosed >= WANT, "only {diagnosed} tasks");
    assert!(wrong.is_empty(), "{}", wrong.join("\n\n"));
    for kind in [
        "vacuous",
        "unrealizable, the environment to blame",
        "unrealizable, the robot to blame",
    ] {
        assert!(
            counts.get(kind).copied().unwrap_or(0) > 0,
            "no case: {kind}"
        );
    }
    for label in ["Realizable", "Vacuous", "Unrealizable"] {
        assert!(labels.contains_key(label), "no core line labelled {label}");
    }
}
