//! The revision loop "accept everything" on generated unrealizable grid specs, judged by the
//! independent referee (`tests/referee/`): whenever the loop claims the revised spec is
//! realizable (and not vacuous), the referee's explicit solver must agree on the revised TOML.
//!
//! Loop (the paper's Algorithm 1 with a user who accepts every proposal): check; if realizable,
//! stop; else extract the counterstrategy; accept every deadlock proposal, or else the livelock
//! proposal (with the committed cells of all earlier rounds); give up when nothing new is
//! proposed or after [`MAX_ROUNDS`] rounds. The counts of each outcome are printed.

#[allow(dead_code)]
mod referee;

use std::collections::BTreeMap;
use std::path::Path;

use referee::formula::{Cmd, Formula};
use referee::generator::{Section, Style, Task, random_task};
use specmend::check::{self, DEFAULT_NODE_BUDGET};
use specmend::revision::apply::with_revisions;
use specmend::revision::livelock;
use specmend::revision::propose::{committed_cells, deadlock_proposals, livelock_proposal};
use specmend::strategy::counter::CounterError;

/// Unrealizable generated specs to revise (at least).
const WANT: usize = 200;
/// Seeds tried at most to find them.
const MAX_SEEDS: u64 = 3000;
const MAX_ROUNDS: usize = 8;
const STATE_BUDGET: usize = 200_000;

#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Outcome {
    Succeeded {
        rounds: usize,
    },
    /// Realizable in the end, but vacuous: not claimed as a success.
    Vacuous,
    NoInitialPositions,
    /// A deadlock whose candidates were all dropped (or already in the spec).
    DeadlockDropped,
    /// Deadlock-free, and no state is cut.
    NoCutStates,
    /// Cut states, but every liveness candidate was dropped (or already in the spec).
    LivelockDropped,
    RoundLimit,
}

impl Outcome {
    fn label(&self) -> &'static str {
        match self {
            Outcome::Succeeded { .. } => "succeeded",
            Outcome::Vacuous => "gave up: realizable but vacuous",
            Outcome::NoInitialPositions => "gave up: no initial positions",
            Outcome::DeadlockDropped => "gave up: all deadlock candidates dropped",
            Outcome::NoCutStates => "gave up: no proposals (no cut states)",
            Outcome::LivelockDropped => "gave up: all livelock candidates dropped",
            Outcome::RoundLimit => "gave up: round limit",
        }
    }
}

/// Runs the loop on a spec text; returns the outcome and the final text.
fn revise_all(text: &str) -> Result<(Outcome, String), String> {
    let mut text = text.to_string();
    let mut previous: Vec<u32> = Vec::new();
    for round in 0..MAX_ROUNDS {
        let loaded =
            check::load(&text, Path::new("t.toml")).map_err(|e| format!("load: {e}\n{text}"))?;
        let report = check::check_game(&loaded.game, DEFAULT_NODE_BUDGET)
            .map_err(|e| format!("check: {e}"))?;
        if report.realizable {
            let outcome = if report.vacuous {
                Outcome::Vacuous
            } else {
                Outcome::Succeeded { rounds: round }
            };
            return Ok((outcome, text));
        }
        let cs = match check::counterstrategy(&loaded, DEFAULT_NODE_BUDGET, STATE_BUDGET) {
            Ok(cs) => cs,
            Err(CounterError::NoInitialPositions) => {
                return Ok((Outcome::NoInitialPositions, text));
            }
            Err(e) => return Err(format!("counterstrategy: {e}")),
        };
        let deadlocks = cs.states.iter().any(|s| s.deadlock);
        let proposals =
            deadlock_proposals(&text, &loaded, &cs).map_err(|e| format!("deadlock: {e}"))?;
        previous.extend(committed_cells(&loaded, &cs));
        previous.sort_unstable();
        previous.dedup();
        let revisions: Vec<_> = if deadlocks {
            if proposals.is_empty() {
                return Ok((Outcome::DeadlockDropped, text));
            }
            proposals.into_iter().flat_map(|p| p.revisions).collect()
        } else {
            assert!(proposals.is_empty(), "deadlock proposals without deadlocks");
            match livelock_proposal(&text, &loaded, &cs, &previous)
                .map_err(|e| format!("livelock: {e}"))?
            {
                Some(p) => p.revisions,
                None => {
                    let cuts = livelock::paper_cuts(&loaded, &cs).map_err(|e| e.to_string())?;
                    let outcome = if livelock::cut_states(&cuts).is_empty() {
                        Outcome::NoCutStates
                    } else {
                        Outcome::LivelockDropped
                    };
                    return Ok((outcome, text));
                }
            }
        };
        text = with_revisions(&text, &revisions).map_err(|e| format!("apply: {e}"))?;
    }
    let loaded = check::load(&text, Path::new("t.toml")).map_err(|e| format!("load: {e}"))?;
    let report =
        check::check_game(&loaded.game, DEFAULT_NODE_BUDGET).map_err(|e| format!("check: {e}"))?;
    Ok(match (report.realizable, report.vacuous) {
        (true, false) => (Outcome::Succeeded { rounds: MAX_ROUNDS }, text),
        (true, true) => (Outcome::Vacuous, text),
        _ => (Outcome::RoundLimit, text),
    })
}

#[test]
fn accepting_every_revision_is_confirmed_by_the_referee() {
    let mut counts: BTreeMap<&'static str, usize> = BTreeMap::new();
    let mut rounds: BTreeMap<usize, usize> = BTreeMap::new();
    let mut disagreements = Vec::new();
    let mut errors = Vec::new();
    let mut unrealizable = 0;
    for seed in 0..MAX_SEEDS {
        if unrealizable >= WANT {
            break;
        }
        let task = random_task(seed);
        let verdict = referee::solver::solve(&task);
        if verdict.realizable || verdict.initial == 0 {
            continue;
        }
        unrealizable += 1;
        let (outcome, revised) = match revise_all(&task.to_toml()) {
            Ok(r) => r,
            Err(e) => {
                errors.push(format!("seed {seed}: {e}"));
                continue;
            }
        };
        *counts.entry(outcome.label()).or_default() += 1;
        if let Outcome::Succeeded { rounds: r } = outcome {
            *rounds.entry(r).or_default() += 1;
            match task_from_toml(&revised) {
                Ok(t) => {
                    let v = referee::solver::solve(&t);
                    if !v.realizable || v.vacuous {
                        disagreements.push(format!(
                            "seed {seed}: the loop claims success, the referee says {v:?}\n{revised}"
                        ));
                    }
                }
                Err(e) => disagreements.push(format!("seed {seed}: referee cannot read: {e}")),
            }
        }
    }
    println!("unrealizable generated specs revised: {unrealizable}");
    for (label, n) in &counts {
        println!("  {label}: {n}");
    }
    println!("  rounds of the successes: {rounds:?}");
    assert!(
        unrealizable >= WANT,
        "only {unrealizable} unrealizable specs"
    );
    assert!(errors.is_empty(), "{}", errors.join("\n"));
    assert!(disagreements.is_empty(), "{}", disagreements.join("\n\n"));
    assert!(
        counts.get("succeeded").copied().unwrap_or(0) > 0,
        "the loop never succeeded"
    );
}

/// A spec file as the referee's `Task`, if the referee can represent it (a grid task with
/// only the keys the referee knows); formulas are parsed by the referee's parser.
fn task_from_toml(text: &str) -> Result<Task, String> {
    let t: toml::Table = toml::from_str(text).map_err(|e| e.to_string())?;
    let known_keys = |tab: &toml::Table, keys: &[&str], what: &str| -> Result<(), String> {
        match tab.keys().find(|k| !keys.contains(&k.as_str())) {
            Some(k) => Err(format!("{what}: key {k:?} unknown to the referee")),
            None => Ok(()),
        }
    };
    known_keys(&t, &["name", "workspace", "robot", "env", "sys"], "top")?;
    let table = |v: Option<&toml::Value>, what: &str| -> Result<toml::Table, String> {
        v.map_or(Ok(toml::Table::new()), |v| {
            v.as_table()
                .cloned()
                .ok_or(format!("{what} is not a table"))
        })
    };
    let strings = |v: Option<&toml::Value>, what: &str| -> Result<Vec<String>, String> {
        match v {
            None => Ok(vec![]),
            Some(toml::Value::String(s)) => Ok(vec![s.clone()]),
            Some(toml::Value::Array(a)) => a
                .iter()
                .map(|x| x.as_str().map(str::to_string))
                .collect::<Option<Vec<_>>>()
                .ok_or(format!("{what}: not a list of strings")),
            Some(_) => Err(format!("{what}: not a string or list")),
        }
    };
    let ws = table(t.get("workspace"), "workspace")?;
    known_keys(&ws, &["cell", "map", "regions"], "workspace")?;
    let robot = table(t.get("robot"), "robot")?;
    known_keys(&robot, &["model", "commands", "slip", "moves"], "robot")?;
    if robot.get("model").and_then(toml::Value::as_str) != Some("grid") {
        return Err("not a grid model".into());
    }
    let map = strings(ws.get("map"), "map")?;
    let regions: Vec<(String, Vec<char>)> = table(ws.get("regions"), "regions")?
        .iter()
        .map(|(n, c)| c.as_str().map(|c| (n.clone(), c.chars().collect())))
        .collect::<Option<_>>()
        .ok_or("regions: not strings")?;
    let commands = strings(robot.get("commands"), "commands")?
        .iter()
        .map(|c| Cmd::from_name(c))
        .collect::<Option<Vec<_>>>()
        .ok_or("unknown command")?;
    let slip = robot
        .get("slip")
        .map_or(Some(0), toml::Value::as_integer)
        .ok_or("slip")?;
    let env = table(t.get("env"), "env")?;
    known_keys(&env, &["inputs", "init", "safety", "liveness"], "env")?;
    let sys = table(t.get("sys"), "sys")?;
    known_keys(&sys, &["init", "safety", "liveness"], "sys")?;
    let mut task = Task {
        name: t
            .get("name")
            .and_then(toml::Value::as_str)
            .unwrap_or("spec")
            .to_string(),
        map: map.iter().map(|r| r.chars().collect()).collect(),
        regions,
        commands,
        slip: u32::try_from(slip).map_err(|e| e.to_string())?,
        moves: BTreeMap::new(),
        inputs: strings(env.get("inputs"), "inputs")?,
        env: Section::default(),
        sys: Section::default(),
        style: Style::default(),
    };
    for (cell, cmds) in table(robot.get("moves"), "moves")? {
        let k = match task.resolve(&cell) {
            Some(referee::formula::Atom::Cell(k)) => k,
            _ => return Err(format!("moves: {cell:?} is not a cell")),
        };
        let cmds = strings(Some(&cmds), "moves")?
            .iter()
            .map(|c| Cmd::from_name(c))
            .collect::<Option<Vec<_>>>()
            .ok_or("moves: unknown command")?;
        task.moves.insert(k, cmds);
    }
    let parse = |task: &Task, tab: &toml::Table, key: &str| -> Result<Vec<Formula>, String> {
        strings(tab.get(key), key)?
            .iter()
            .map(|f| Formula::parse(f, &|n| task.resolve(n)))
            .collect()
    };
    let (env_s, sys_s) = (
        Section {
            init: parse(&task, &env, "init")?,
            safety: parse(&task, &env, "safety")?,
            liveness: parse(&task, &env, "liveness")?,
        },
        Section {
            init: parse(&task, &sys, "init")?,
            safety: parse(&task, &sys, "safety")?,
            liveness: parse(&task, &sys, "liveness")?,
        },
    );
    task.env = env_s;
    task.sys = sys_s;
    task.validate();
    Ok(task)
}
