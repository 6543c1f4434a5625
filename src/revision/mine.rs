//! Assumptions mined from the counterstrategy where the paper's revisions give up (a
//! livelock without cut states, a deadlock whose candidates were all dropped), in the spirit
//! of counterstrategy-guided assumption mining (Alur, Moarref and Topcu, FMCAD 2013): the
//! environment's recurring behaviour in the counterstrategy — an input it keeps at one value
//! while the robot is in a cell — is turned into an assumption against it, and the weakest
//! candidate that makes the task realizable without making it vacuous is proposed.
//!
//! Candidates, from weakest to strongest, for each place `c` — on a grid a cell the
//! counterstrategy visits, for a continuous model (whose counterstrategy is never listed) a
//! region — and each input literal `l`:
//!
//! 1. `GF (!c | l')`: if the robot stays in `c`, the environment gives `l` again and again;
//! 2. `GF l'`: the environment gives `l` again and again;
//! 3. `G (c & l -> l')`: in `c`, the environment keeps `l` once given;
//! 4. `G (c -> l')`: in `c`, the environment gives `l` next.
//!
//! Each is tried on the round's solved game, extended in place; when no single candidate is
//! enough, the one that grows the winning region most is kept and the search goes on from
//! there (greedily, up to [`MAX_ASSUMPTIONS`] assumptions). Every candidate set passes the
//! vacuity guard ([`Judge::keeps_force`]) and is re-checked for realizability.

use super::judge::{self, Judge};
use super::{Cause, Proposal, Revision, RevisionKind};
use crate::game::SymbolicGame;
use crate::load::Loaded;
use crate::strategy::counter::CounterStrategy;
use std::collections::BTreeSet;

/// Most assumptions one mined proposal adds.
pub const MAX_ASSUMPTIONS: usize = 3;

/// Most candidates tried per step (the cells nearest the counterstrategy's start first).
const MAX_CANDIDATES: usize = 400;

/// One candidate assumption with its sentence.
#[derive(Clone, Debug, PartialEq)]
struct Candidate {
    revision: Revision,
    sentence: String,
    /// The grid cell it is about, if any.
    cell: Option<u32>,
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

/// A mined proposal over `places` (never with a formula of `refused`: the user rejected
/// it), or `None` when no set of up to [`MAX_ASSUMPTIONS`]
/// candidates makes the task realizable without making it vacuous. `safety`: try the
/// safety kinds too (a continuous model's solves are slow; its rounds try liveness only).
/// Slugs files (no task to name places in) get none.
///
/// # Errors
/// The node budget, cancellation, or (a bug) a candidate that does not parse.
pub fn mined_proposal(
    loaded: &Loaded,
    game: &SymbolicGame,
    places: &[Place],
    safety: bool,
    refused: &BTreeSet<String>,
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
    let judge = Judge::new(loaded, game)?;
    let mut chosen: Vec<Candidate> = Vec::new();
    let mut best_size = game.count_current(&game.solve()?.win);
    for _ in 0..MAX_ASSUMPTIONS {
        let mut best: Option<(f64, Candidate)> = None;
        for candidate in &pool {
            if chosen.contains(candidate) {
                continue;
            }
            let mut trial: Vec<Revision> = chosen.iter().map(|c| c.revision.clone()).collect();
            trial.push(candidate.revision.clone());
            let revised = game.extended(&judge::extension(loaded, &trial)?)?;
            let solution = revised.solve()?;
            let size = revised.count_current(&solution.win);
            let realizable = revised.initial_verdict(&solution.win)?.realizable;
            if !(realizable || size > best_size) || !judge.keeps_force(&trial)? {
                continue;
            }
            if realizable {
                chosen.push(candidate.clone());
                return Ok(Some(proposal(&chosen)));
            }
            if best.as_ref().is_none_or(|(s, _)| size > *s) {
                best = Some((size, candidate.clone()));
            }
        }
        match best {
            Some((size, candidate)) => {
                best_size = size;
                chosen.push(candidate);
            }
            None => break,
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
    let candidate = |kind, formula: String, sentence: String, cell| Candidate {
        revision: Revision {
            kind,
            formula,
            comment: format!("{sentence}\nMined from the counterstrategy (beyond the paper)."),
        },
        sentence,
        cell,
    };
    /// A kind of candidate about a place: its section, formula and sentence from the place
    /// name, the literal and what the literal says.
    type AtPlace = (
        RevisionKind,
        fn(&str, &str) -> String,
        fn(&str, &str) -> String,
    );
    let waiting: AtPlace = (
        RevisionKind::EnvLiveness,
        |c, l| format!("!{c} | {l}'"),
        |c, says| format!("Assume that while the robot waits in {c}, {says} again and again."),
    );
    let keeps: AtPlace = (
        RevisionKind::EnvSafety,
        |c, l| format!("{c} & {l} -> {l}'"),
        |c, says| format!("Assume that while the robot is in {c}, once {says} it stays so."),
    );
    let gives: AtPlace = (
        RevisionKind::EnvSafety,
        |c, l| format!("{c} -> {l}'"),
        |c, says| format!("Assume that when the robot is in {c}, next {says}."),
    );
    let at_places = |(kind, formula, sentence): AtPlace| -> Vec<Candidate> {
        let mut out = Vec::new();
        for place in places {
            for (l, says) in &literals {
                let name = place.name.as_str();
                out.push(candidate(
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
        candidate(RevisionKind::EnvLiveness, format!("{l}'"), sentence, None)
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
