//! Assumptions mined from the counterstrategy where the paper's revisions give up (a
//! livelock without cut states, a deadlock whose candidates were all dropped), in the spirit
//! of counterstrategy-guided assumption mining (Alur, Moarref and Topcu, FMCAD 2013): the
//! environment's recurring behaviour in the counterstrategy — an input it keeps at one value
//! while the robot is in a cell — is turned into an assumption against it, and the weakest
//! candidate that makes the task realizable without making it vacuous is proposed.
//!
//! Candidates of a map task, from weakest to strongest, for each place `c` — on a grid a
//! cell the counterstrategy visits, for a continuous model (whose counterstrategy is never
//! listed) a region — and each input literal `l`:
//!
//! 1. `GF (!c | l')`: if the robot stays in `c`, the environment gives `l` again and again;
//! 2. `GF l'`: the environment gives `l` again and again;
//! 3. `G (c & l -> l')`: in `c`, the environment keeps `l` once given;
//! 4. `G (c -> l')`: in `c`, the environment gives `l` next.
//!
//! A slugs file has no places: its candidates are the environment's inputs alone and
//! conditioned on the robot's outputs ([`slugs`]), written in the file's own syntax.
//!
//! The search ([`search`]): first each candidate alone, by an early-stopping solve, weakest
//! first; then, when no single candidate is enough, the one that grows the winning region
//! most is kept and the search goes on from there (greedily, up to [`MAX_ASSUMPTIONS`]
//! assumptions); then pairs of `GF l'` (two goals of the robot may each need one). A set is
//! proposed only when the task with it is realizable and not vacuous; a set kept on the way
//! passes the vacuity guard ([`Judge::keeps_force`]). What the search may spend is bounded
//! ([`Budget`]), so a large game gives up rather than run for hours.

mod slugs;

use super::judge::{self, Judge};
use super::slugs_text::Syntax;
use super::{Cause, Proposal, Revision, RevisionKind};
use crate::game::{Solution, SymbolicGame};
use crate::load::Loaded;
use crate::strategy::counter::CounterStrategy;
use std::collections::BTreeSet;

/// Most assumptions one mined proposal adds.
pub const MAX_ASSUMPTIONS: usize = 3;

/// Most candidates tried per step (the cells nearest the counterstrategy's start first).
const MAX_CANDIDATES: usize = 400;

/// `GF l'` candidates paired at most in the last stage of the search (the first ones).
const MAX_PAIRED: usize = 16;

/// A search may spend this many times the predecessor steps of the round's own solve...
const BUDGET_SOLVES: u64 = 150;

/// ... and at least this many steps (a small game's solve takes a few dozen).
const BUDGET_FLOOR: u64 = 20_000;

/// Which form a candidate has (the search pairs the [`Family::Recurring`] ones).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Family {
    /// `GF l'`.
    Recurring,
    /// `GF (!c | l')`: while the robot keeps `c`.
    Waiting,
    /// `GF (l1' & l2')`.
    Together,
    /// `G (c & l -> l')`, `G (l -> l')`.
    Keeps,
    /// `G (c -> l')`.
    Gives,
    /// `G l'`.
    Always,
}

/// One candidate assumption with its sentence.
#[derive(Clone, Debug, PartialEq)]
struct Candidate {
    revision: Revision,
    sentence: String,
    /// The grid cell it is about, if any.
    cell: Option<u32>,
    family: Family,
}

/// What a search may spend, in predecessor steps of the session's BDD operations
/// ([`crate::game::ops::Control::steps`]: deterministic, unlike time).
#[derive(Clone, Copy, Debug)]
pub struct Budget {
    steps: u64,
}

impl Budget {
    /// [`BUDGET_SOLVES`] solves like the round's `solution` (at least [`BUDGET_FLOOR`]
    /// steps).
    pub fn after(solution: &Solution) -> Budget {
        let solve = u64::try_from(solution.cpre_calls).unwrap_or(u64::MAX);
        Budget {
            steps: solve.saturating_mul(BUDGET_SOLVES).max(BUDGET_FLOOR),
        }
    }
}

/// Where a candidate speaks of the robot: a grid cell (`x5`) or a region (`room`).
#[derive(Clone, Debug, PartialEq)]
pub struct Place {
    pub name: String,
    pub cell: Option<u32>,
}

/// The places of a grid round: the cells the counterstrategy `cs` visits, in the order its
/// states are numbered (nearest the start first).
pub fn counterstrategy_cells(loaded: &Loaded, cs: &CounterStrategy) -> Vec<Place> {
    let Some((_, layout)) = &loaded.task else {
        return Vec::new();
    };
    let mut places: Vec<Place> = Vec::new();
    for s in &cs.states {
        let cell = s.values[layout.cell];
        if !places.iter().any(|p| p.cell == Some(cell)) {
            places.push(Place {
                name: layout.cell_name(cell),
                cell: Some(cell),
            });
        }
    }
    places
}

/// The places of a continuous model's round: its regions (its cells are too many to name).
pub fn regions(loaded: &Loaded) -> Vec<Place> {
    let Some((task, _)) = &loaded.task else {
        return Vec::new();
    };
    task.workspace
        .regions
        .iter()
        .map(|r| Place {
            name: r.name.clone(),
            cell: None,
        })
        .collect()
}

/// A mined proposal for a map task over `places` (never with a formula of `refused`: the
/// user rejected it), or `None` when no set of up to [`MAX_ASSUMPTIONS`] candidates makes
/// the task realizable without making it vacuous within `budget`. `solution` is the
/// round's of `game`. `safety`: try the safety kinds too (a continuous model's solves are
/// slow; its rounds try liveness only). A slugs file gets [`mined_slugs_proposal`] instead.
///
/// # Errors
/// The node budget, cancellation, or (a bug) a candidate that does not parse.
pub fn mined_proposal(
    loaded: &Loaded,
    game: &SymbolicGame,
    solution: &Solution,
    places: &[Place],
    safety: bool,
    refused: &BTreeSet<String>,
    budget: Budget,
) -> Result<Option<Proposal>, crate::Error> {
    let Some((task, _)) = &loaded.task else {
        return Ok(None);
    };
    let existing: BTreeSet<&str> = task
        .env
        .safety
        .iter()
        .chain(&task.env.liveness)
        .map(|l| l.text.trim())
        .collect();
    let pool: Vec<Candidate> = candidates(&task.inputs, places)
        .into_iter()
        .filter(|c| safety || c.revision.kind == RevisionKind::EnvLiveness)
        .filter(|c| !existing.contains(c.revision.formula.as_str()))
        .filter(|c| !refused.contains(&c.revision.formula))
        .take(MAX_CANDIDATES)
        .collect();
    Ok(search(loaded, game, solution, &pool, budget)?.map(|chosen| proposal(&chosen)))
}

/// A mined proposal for a slugs file, its formulas in the file's `syntax` ([`slugs`]: the
/// environment's inputs, alone or with the robot's outputs), or `None` as for
/// [`mined_proposal`]. Formulas already in the file and those of `refused` are skipped.
///
/// # Errors
/// The node budget, or cancellation.
pub fn mined_slugs_proposal(
    loaded: &Loaded,
    game: &SymbolicGame,
    solution: &Solution,
    syntax: Syntax,
    refused: &BTreeSet<String>,
    budget: Budget,
) -> Result<Option<Proposal>, crate::Error> {
    let existing: BTreeSet<&str> = loaded
        .game
        .origins
        .values()
        .map(|o| o.text.as_str())
        .collect();
    let pool: Vec<Candidate> = slugs::candidates(&loaded.game, syntax)
        .into_iter()
        .filter(|c| !existing.contains(c.revision.formula.as_str()))
        .filter(|c| !refused.contains(&c.revision.formula))
        .collect();
    Ok(search(loaded, game, solution, &pool, budget)?.map(|chosen| proposal(&chosen)))
}

/// The task with `trial` added is realizable and not vacuous.
fn fixes(revised: &SymbolicGame) -> Result<bool, crate::Error> {
    let solution = revised.solve()?;
    Ok(revised.initial_verdict(&solution.win)?.realizable
        && !revised.is_vacuous(&solution.win, &revised.env_can_force()?)?)
}

/// The first set of candidates of `pool` that makes `game` realizable and not vacuous (see
/// the module docs for the order), or `None` within `budget`.
fn search(
    loaded: &Loaded,
    game: &SymbolicGame,
    solution: &Solution,
    pool: &[Candidate],
    budget: Budget,
) -> Result<Option<Vec<Candidate>>, crate::Error> {
    let control = &game.ops.control;
    let start = control.steps();
    let spent = || control.steps().saturating_sub(start) > budget.steps;
    let with = |trial: &[&Candidate]| -> Result<SymbolicGame, crate::Error> {
        let revisions: Vec<Revision> = trial.iter().map(|c| c.revision.clone()).collect();
        Ok(game.extended(&judge::extension(loaded, &revisions)?)?)
    };
    // Each candidate alone, weakest first: most trials lose, and an early-stopping solve
    // says so soon.
    for candidate in pool {
        if spent() {
            return Ok(None);
        }
        let revised = with(&[candidate])?;
        if revised.decide()? && fixes(&revised)? {
            return Ok(Some(vec![candidate.clone()]));
        }
    }
    // Greedily, the candidate that grows the winning region most.
    let judge = Judge::new(loaded, game)?;
    let mut chosen: Vec<&Candidate> = Vec::new();
    let mut best_size = game.count_current(&solution.win);
    'greedy: for _ in 0..MAX_ASSUMPTIONS {
        let mut best: Option<(f64, &Candidate)> = None;
        for candidate in pool {
            if spent() {
                return Ok(None);
            }
            if chosen.contains(&candidate) {
                continue;
            }
            let mut trial = chosen.clone();
            trial.push(candidate);
            let revised = with(&trial)?;
            let solution = revised.solve()?;
            let size = revised.count_current(&solution.win);
            if size <= best_size || best.as_ref().is_some_and(|(s, _)| size <= *s) {
                continue;
            }
            let revisions: Vec<Revision> = trial.iter().map(|c| c.revision.clone()).collect();
            if !judge.keeps_force(&revisions)? {
                continue;
            }
            if revised.initial_verdict(&solution.win)?.realizable {
                if fixes(&revised)? {
                    return Ok(Some(trial.into_iter().cloned().collect()));
                }
                continue;
            }
            best = Some((size, candidate));
        }
        match best {
            Some((size, candidate)) => {
                best_size = size;
                chosen.push(candidate);
            }
            None => break 'greedy,
        }
    }
    // Two recurring inputs at once: each of two goals may need its own.
    let recurring: Vec<&Candidate> = pool
        .iter()
        .filter(|c| c.family == Family::Recurring)
        .take(MAX_PAIRED)
        .collect();
    for (i, a) in recurring.iter().enumerate() {
        for b in &recurring[i + 1..] {
            if spent() {
                return Ok(None);
            }
            let revised = with(&[a, b])?;
            if revised.decide()? && fixes(&revised)? {
                return Ok(Some(vec![(*a).clone(), (*b).clone()]));
            }
        }
    }
    Ok(None)
}

/// The candidate pool over `inputs` and `places` (in the order given), weakest kinds first.
fn candidates(inputs: &[String], places: &[Place]) -> Vec<Candidate> {
    let literals: Vec<(String, String)> = inputs
        .iter()
        .flat_map(|i| {
            [
                (i.clone(), format!("{i} is true")),
                (format!("!{i}"), format!("{i} is false")),
            ]
        })
        .collect();
    let candidate = |family, kind, formula: String, sentence: String, cell| Candidate {
        revision: Revision::new(
            kind,
            formula,
            format!("{sentence}\nMined from the counterstrategy (beyond the paper)."),
        ),
        sentence,
        cell,
        family,
    };
    /// A kind of candidate about a place: its section, formula and sentence from the place
    /// name, the literal and what the literal says.
    type AtPlace = (
        Family,
        RevisionKind,
        fn(&str, &str) -> String,
        fn(&str, &str) -> String,
    );
    let waiting: AtPlace = (
        Family::Waiting,
        RevisionKind::EnvLiveness,
        |c, l| format!("!{c} | {l}'"),
        |c, says| format!("Assume that while the robot waits in {c}, {says} again and again."),
    );
    let keeps: AtPlace = (
        Family::Keeps,
        RevisionKind::EnvSafety,
        |c, l| format!("{c} & {l} -> {l}'"),
        |c, says| format!("Assume that while the robot is in {c}, once {says} it stays so."),
    );
    let gives: AtPlace = (
        Family::Gives,
        RevisionKind::EnvSafety,
        |c, l| format!("{c} -> {l}'"),
        |c, says| format!("Assume that when the robot is in {c}, next {says}."),
    );
    let at_places = |(family, kind, formula, sentence): AtPlace| -> Vec<Candidate> {
        let mut out = Vec::new();
        for place in places {
            for (l, says) in &literals {
                let name = place.name.as_str();
                out.push(candidate(
                    family,
                    kind,
                    formula(name, l),
                    sentence(name, says),
                    place.cell,
                ));
            }
        }
        out
    };
    let everywhere = literals.iter().map(|(l, says)| {
        let sentence = format!("Assume that {says} again and again.");
        candidate(
            Family::Recurring,
            RevisionKind::EnvLiveness,
            format!("{l}'"),
            sentence,
            None,
        )
    });
    let mut out = at_places(waiting);
    out.extend(everywhere);
    out.extend(at_places(keeps));
    out.extend(at_places(gives));
    out
}

fn proposal(chosen: &[Candidate]) -> Proposal {
    let explanation = chosen
        .iter()
        .map(|c| c.sentence.as_str())
        .collect::<Vec<_>>()
        .join(" ");
    let mut cells: Vec<String> = Vec::new();
    for c in chosen {
        if let Some(cell) = c.cell {
            let name = super::deadlock::cell_name(cell);
            if !cells.contains(&name) {
                cells.push(name);
            }
        }
    }
    Proposal {
        cause: Cause::Mined,
        explanation,
        region: None,
        inputs: Vec::new(),
        distance_m: None,
        cells,
        revisions: chosen.iter().map(|c| c.revision.clone()).collect(),
        covers: Vec::new(),
        round_committed: Vec::new(),
        targeted: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weakest_kinds_come_first() {
        let place = Place {
            name: "x5".to_string(),
            cell: Some(4),
        };
        let pool = candidates(&["sen".to_string()], &[place]);
        let formulas: Vec<&str> = pool.iter().map(|c| c.revision.formula.as_str()).collect();
        assert_eq!(
            formulas,
            [
                "!x5 | sen'",
                "!x5 | !sen'",
                "sen'",
                "!sen'",
                "x5 & sen -> sen'",
                "x5 & !sen -> !sen'",
                "x5 -> sen'",
                "x5 -> !sen'",
            ]
        );
    }
}
