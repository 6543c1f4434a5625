//! The revision loop "accept everything" on generated unrealizable grid specs, judged by the
//! independent referee (`tests/referee/`): whenever the loop claims the revised spec is
//! realizable (and not vacuous), the referee's explicit solver must agree on the revised TOML.
//!
//! Loop (the paper's Algorithm 1 with a user who accepts every proposal, through the library's
//! `Session` as `specmend revise --yes` runs it): check; if realizable, stop; else accept every
//! proposal of the round (deadlock proposals, or else the livelock proposal, or else a mined
//! assumption); give up when nothing is proposed or after [`MAX_ROUNDS`] rounds. The revised
//! text is written out and read by the referee from scratch. The counts of each outcome are
//! printed, and the seeds of the environment-blamed specs not fixed.
//!
//! The success rate is measured where the referee's cooperative game blames the environment
//! (a helping environment would let the robot win): at least [`WANT_ENVIRONMENT`] such specs,
//! of which at least 85% must end realizable and not vacuous.

#[allow(dead_code)]
mod referee;

use referee::from_toml::task_from_toml;

use std::collections::BTreeMap;
use std::path::PathBuf;

use referee::generator::random_task;
use specmend::check::DEFAULT_NODE_BUDGET;
use specmend::revision::Cause;
use specmend::session::{Findings, Limits, Session};

/// Unrealizable generated specs to revise (at least).
const WANT: usize = 200;
/// Of them, specs the referee's cooperative game blames on the environment (at least): the
/// sample the success rate is measured on. Past the first [`WANT`] unrealizable specs only
/// these are revised.
const WANT_ENVIRONMENT: usize = 150;
/// Seeds tried at most to find them.
const MAX_SEEDS: u64 = 20_000;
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
    /// Even a helping environment cannot let the robot win: no environment revision is
    /// offered (the diagnosis names the guarantees at fault).
    RobotToBlame,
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
            Outcome::RobotToBlame => "not revised: the robot is to blame",
            Outcome::DeadlockDropped => "gave up: all deadlock candidates dropped",
            Outcome::NoCutStates => "gave up: no proposals (no cut states)",
            Outcome::LivelockDropped => "gave up: all livelock candidates dropped",
            Outcome::RoundLimit => "gave up: round limit",
        }
    }
}

/// Runs the loop on a spec text through the library's session (accepted revisions extend
/// the solved game in place); returns the outcome and the final text, written out.
fn revise_all(text: &str) -> Result<(Outcome, String), String> {
    let mut session = Session::open(
        text.to_string(),
        PathBuf::from("t.toml"),
        Limits::new(DEFAULT_NODE_BUDGET, STATE_BUDGET),
        &mut |_, _| {},
    )
    .map_err(|e| format!("load: {e}\n{text}"))?;
    for round in 0..=MAX_ROUNDS {
        let r = session.round(&|_| {}).map_err(|e| format!("round: {e}"))?;
        let revised = session.revised_text().map_err(|e| format!("apply: {e}"))?;
        if r.report.realizable {
            let outcome = if r.report.vacuous {
                Outcome::Vacuous
            } else {
                Outcome::Succeeded { rounds: round }
            };
            return Ok((outcome, revised));
        }
        if round == MAX_ROUNDS {
            return Ok((Outcome::RoundLimit, revised));
        }
        let deadlocks = match &r.findings {
            Findings::Counterstrategy {
                deadlock_states, ..
            } => *deadlock_states > 0,
            Findings::NoCounterstrategy { .. } => {
                return Ok((Outcome::NoInitialPositions, revised));
            }
            other => return Err(format!("a grid round found {other:?}")),
        };
        let robot = r
            .diagnosis
            .as_ref()
            .is_some_and(|d| d.blame == Some(specmend::diagnosis::Blame::Robot));
        if r.proposals.is_empty() {
            let outcome = if robot {
                Outcome::RobotToBlame
            } else if deadlocks {
                Outcome::DeadlockDropped
            } else if r.cut_cells.is_empty() {
                Outcome::NoCutStates
            } else {
                Outcome::LivelockDropped
            };
            return Ok((outcome, revised));
        }
        for p in &r.proposals {
            // Deadlock proposals only where there are deadlocks (without one that helps, the
            // round goes on to the livelock step).
            assert!(
                p.cause != Cause::Deadlock || deadlocks,
                "a deadlock proposal without deadlocks"
            );
            session.accept(p);
        }
    }
    unreachable!("the loop returns by its last round")
}

#[test]
fn accepting_every_revision_is_confirmed_by_the_referee() {
    let mut counts: BTreeMap<&'static str, usize> = BTreeMap::new();
    let mut rounds: BTreeMap<usize, usize> = BTreeMap::new();
    let mut disagreements = Vec::new();
    let mut errors = Vec::new();
    let mut unrealizable = 0;
    let mut blamed_on_environment: BTreeMap<&'static str, usize> = BTreeMap::new();
    let mut environment_blamed = 0;
    // The environment-blamed specs the loop did not fix, to look into.
    let mut unfixed = Vec::new();
    let mut seeds = 0;
    for seed in 0..MAX_SEEDS {
        if unrealizable >= WANT && environment_blamed >= WANT_ENVIRONMENT {
            break;
        }
        seeds = seed + 1;
        let task = random_task(seed);
        let verdict = referee::solver::solve(&task);
        if verdict.realizable || verdict.initial == 0 {
            continue;
        }
        let environment_to_blame = referee::solver::together_wins(&task);
        if unrealizable >= WANT && !environment_to_blame {
            continue;
        }
        unrealizable += 1;
        environment_blamed += usize::from(environment_to_blame);
        let (outcome, revised) = match revise_all(&task.to_toml()) {
            Ok(r) => r,
            Err(e) => {
                errors.push(format!("seed {seed}: {e}"));
                continue;
            }
        };
        *counts.entry(outcome.label()).or_default() += 1;
        if environment_to_blame {
            *blamed_on_environment.entry(outcome.label()).or_default() += 1;
            if !matches!(outcome, Outcome::Succeeded { .. }) {
                unfixed.push(format!("seed {seed}: {}", outcome.label()));
            }
        }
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
    println!("unrealizable generated specs revised: {unrealizable} (of {seeds} seeds)");
    for (label, n) in &counts {
        println!("  {label}: {n}");
    }
    println!("  rounds of the successes: {rounds:?}");
    let environment: usize = blamed_on_environment.values().sum();
    let succeeded = blamed_on_environment.get("succeeded").copied().unwrap_or(0);
    println!("where the referee's cooperative game blames the environment: {environment}");
    for (label, n) in &blamed_on_environment {
        println!("  {label}: {n}");
    }
    println!("  not fixed: {}", unfixed.join("; "));
    assert!(
        unrealizable >= WANT && environment >= WANT_ENVIRONMENT,
        "only {unrealizable} unrealizable specs, {environment} blamed on the environment"
    );
    assert!(errors.is_empty(), "{}", errors.join("\n"));
    assert!(disagreements.is_empty(), "{}", disagreements.join("\n\n"));
    assert!(
        counts.get("succeeded").copied().unwrap_or(0) > 0,
        "the loop never succeeded"
    );
    // What `revise` promises: where a cooperating environment would let the robot win, it makes at
    // least 85% realizable and not vacuous (each success confirmed by the referee above).
    assert!(
        succeeded * 100 >= environment * 85,
        "only {succeeded} of {environment} specs blamed on the environment were fixed"
    );
}
