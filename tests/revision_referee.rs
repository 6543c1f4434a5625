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

use referee::from_toml::task_from_toml;

use std::collections::BTreeMap;
use std::path::Path;

use referee::generator::random_task;
use specmend::check::{self, DEFAULT_NODE_BUDGET};
use specmend::revision::apply::with_revisions;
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
                    let cuts = specmend::strategy::cuts::paper_cuts(&loaded, &cs)
                        .map_err(|e| e.to_string())?;
                    let outcome = if specmend::strategy::cuts::cut_states(&cuts).is_empty() {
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
