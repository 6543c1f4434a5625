//! The revision proposals of one round of the paper's Algorithm 1: deadlock revisions grouped
//! by region and input valuation, or one livelock liveness assumption, each candidate checked
//! by adding it to the round's solved game ([`crate::game::SymbolicGame::extended`]).
//!
//! A candidate is dropped when it takes away the environment's ability to keep its
//! assumptions (docs/SEMANTICS.md §8; the paper's "falsifies the left-hand side"): some
//! initial position from which the environment could force `νZ. ∧j μY. Pre^c(...)` in the
//! original spec no longer lies in that set in the revised one. This covers an env safety that
//! leaves the environment no legal move anywhere it can be driven, and a liveness assumption
//! the system could falsify. Candidates are checked cumulatively in proposal order, so
//! accepting all proposals of a round (or any subset of their env-safety and liveness
//! formulas) is never vacuous for this reason.

use super::deadlock::{self, Psi1};
use super::effect::Targeted;
use super::judge::Judge;
use super::livelock::{self, LivenessForm};
use super::{Cause, Proposal, Revision, RevisionKind, redundant};
use crate::explain;
use crate::game::SymbolicGame;
use crate::load::Loaded;
use crate::strategy::counter::CounterStrategy;
use crate::strategy::cuts::Cut;
use crate::strategy::relevance::Relevance;
use std::collections::{BTreeMap, BTreeSet, HashSet};

/// A `ψ1` whose formulas survived the check: the states it comes from and its formulas.
type KeptPsi1 = (Psi1, Vec<usize>, Vec<(RevisionKind, String)>);

/// The deadlock-committed cells of `cs` (Algorithm 2), for a later [`livelock_proposal`];
/// empty for slugs files.
pub fn committed_cells(loaded: &Loaded, cs: &CounterStrategy) -> Vec<u32> {
    match &loaded.task {
        Some((_, layout)) => deadlock::committed_cells(layout, cs, &deadlock::commit_states(cs)),
        None => Vec::new(),
    }
}

/// The deadlock proposals of a counterstrategy (Algorithm 1, step 1 and 2): for each group
/// `(R_i, ψ2)` of [`deadlock::groups`], the revisions of eqs. envSafety and sysSafety for every
/// distinct `ψ1(q)` of its committed states, with the explanation "When within `dist_i` of
/// `R_i`, never set …". A `ψ1` whose env-safety formula would take away the environment's
/// ability to keep its assumptions is dropped (its system-safety twin with it); formulas
/// already in the spec are not proposed again; groups left empty are not proposed.
///
/// Empty for slugs files and for counterstrategies without deadlock states.
///
/// # Errors
/// The node budget, or (a bug) a candidate text that does not parse.
pub fn deadlock_proposals(
    loaded: &Loaded,
    game: &SymbolicGame,
    cs: &CounterStrategy,
) -> Result<Vec<Proposal>, crate::Error> {
    let Some((task, layout)) = &loaded.task else {
        return Ok(Vec::new());
    };
    if !cs.states.iter().any(|s| s.deadlock) {
        return Ok(Vec::new());
    }
    let commitment = deadlock::commit_states(cs);
    let existing: HashSet<&str> = task
        .env
        .safety
        .iter()
        .chain(&task.sys.safety)
        .map(|l| l.text.trim())
        .collect();
    let judge = Judge::new(loaded, game)?;
    let relevance = Relevance::new(judge.game)?;
    let mut kept_so_far: Vec<Revision> = Vec::new();
    let mut proposals = Vec::new();
    for group in deadlock::groups(task, layout, cs, &commitment) {
        let needed = relevance.needed_inputs(cs, &group.deadlocks, &group.input);
        let forbidden: Vec<(String, bool)> = deadlock::valuation(&loaded.game, cs, &group.input)
            .into_iter()
            .zip(&needed)
            .filter_map(|(literal, &keep)| keep.then_some(literal))
            .collect();
        let place = group.place.name(task);
        // Distinct ψ1 of the group, each with the states it comes from.
        let mut psi1s: BTreeMap<Psi1, Vec<usize>> = BTreeMap::new();
        for &q in &group.committed {
            psi1s
                .entry(Psi1::of(task, layout, &cs.states[q]))
                .or_default()
                .push(q);
        }
        let mut kept: Vec<KeptPsi1> = Vec::new();
        let mut revisions: Vec<Revision> = Vec::new();
        for (psi1, states) in psi1s {
            let mut formulas = vec![(
                RevisionKind::EnvSafety,
                deadlock::env_safety(psi1, &forbidden),
            )];
            if let Some(f) = deadlock::sys_safety(psi1, &forbidden) {
                formulas.push((RevisionKind::SysSafety, f));
            }
            formulas.retain(|(_, f)| {
                !existing.contains(f.as_str()) && !kept_so_far.iter().any(|r| &r.formula == f)
            });
            if formulas.is_empty() {
                continue;
            }
            let trial: Vec<Revision> = kept_so_far
                .iter()
                .chain(&revisions)
                .cloned()
                .chain(
                    formulas
                        .iter()
                        .map(|(kind, f)| Revision::new(*kind, f.clone(), "")),
                )
                .collect();
            if !judge.keeps_force(&trial)? {
                continue;
            }
            revisions.extend(
                formulas
                    .iter()
                    .map(|(kind, f)| Revision::new(*kind, f.clone(), "")),
            );
            kept.push((psi1, states, formulas));
        }
        if kept.is_empty() {
            continue;
        }
        let kept_states: BTreeSet<usize> = kept.iter().flat_map(|k| k.1.iter().copied()).collect();
        let pairs = deadlock::distance_pairs(layout, cs, &commitment, &group, &|q| {
            kept_states.contains(&q)
        });
        let distance = explain::furthest_pair(&task.workspace, pairs).map(|(_, _, d)| d);
        let explanation = explain::deadlock_sentence(&place, distance, &forbidden);
        let revisions: Vec<Revision> = kept
            .iter()
            .flat_map(|(psi1, _, formulas)| {
                let comment = format!(
                    "{explanation}\nDeadlock-committed: with the robot at {} ({}), the environment can force a deadlock in {place}.",
                    psi1.describe(),
                    regions_of(task, psi1.cell),
                );
                let robot = explain::sys_revision_sentence(
                    &psi1.cell_name(),
                    psi1.command.map(|c| c.name()),
                    &forbidden,
                );
                formulas.iter().map(move |(kind, f)| {
                    // The robot's guarantee gets its own sentence first.
                    let comment = match kind {
                        RevisionKind::SysSafety => format!("{robot}\n{comment}"),
                        _ => comment.clone(),
                    };
                    Revision::new(*kind, f.clone(), comment)
                })
            })
            .collect();
        // A formula another of the group implies adds nothing (`x1 -> !sen'` covers
        // `x1 & W -> !sen'`): the covering one is kept, and says so.
        let revisions: Vec<Revision> = redundant::covering(loaded, game, &revisions)?
            .into_iter()
            .map(redundant::Covering::annotated)
            .collect();
        kept_so_far.extend(revisions.iter().cloned());
        let cells: BTreeSet<u32> = kept.iter().map(|k| k.0.cell).collect();
        proposals.push(Proposal {
            cause: Cause::Deadlock,
            explanation,
            region: match group.place {
                deadlock::Place::Region(_) => Some(place.clone()),
                deadlock::Place::Cell(_) => None,
            },
            inputs: forbidden,
            distance_m: distance,
            cells: cells.into_iter().map(deadlock::cell_name).collect(),
            revisions,
            covers: Vec::new(),
            round_committed: Vec::new(),
            targeted: Targeted::deadlocks(cs, &group.deadlocks),
        });
    }
    Ok(proposals)
}

/// The livelock proposal of a deadlock-free counterstrategy (Algorithm 1, step 3): one
/// environment liveness `GF ∨_{q ∈ P_cut} (ψ1(q) & χ_q')` (eq. envLiveness; see
/// [`livelock`] for `χ`), from the cut states `cuts` of [`crate::strategy::cuts::paper_cuts`].
/// `previous_commit` are the deadlock-committed cells of the earlier rounds
/// ([`committed_cells`]); `P_cut` are the cut states with a command into one of them.
/// When the paper's formula would be vacuous, the [`LivenessForm::Waiting`] form is tried
/// on the same states. When that set is empty, or both formulas are already in the spec or
/// are dropped, all of `Q_cut` is tried. A formula that would take away the environment's ability to keep its assumptions
/// (the revised spec would be vacuous) is dropped.
///
/// `None` for slugs files, for counterstrategies with deadlock states or without cut states,
/// and when every candidate is dropped.
///
/// # Errors
/// The node budget, or (a bug) a candidate text that does not parse.
pub fn livelock_proposal(
    loaded: &Loaded,
    game: &SymbolicGame,
    cs: &CounterStrategy,
    cuts: &[Cut],
    previous_commit: &[u32],
) -> Result<Option<Proposal>, crate::Error> {
    if cs.states.iter().any(|s| s.deadlock) {
        return Ok(None);
    }
    livelock_of(
        loaded,
        game,
        cs,
        cuts,
        previous_commit,
        &BTreeSet::new(),
        &mut |_| Ok(true),
    )
}

/// Algorithm 1's step 3 as a session runs it: the livelock proposal of
/// [`livelock_proposal`] (with `despite_deadlocks`, of
/// [`livelock_despite_deadlocks`]), skipping the formulas of `refused` and every candidate
/// `accept` turns down (it is asked about each candidate proposal, in order: the paper's
/// form on `P_cut`, the waiting form, then the same on all of `Q_cut`), so the next one is
/// tried.
///
/// # Errors
/// As [`livelock_proposal`], and `accept`'s.
#[allow(clippy::too_many_arguments)]
pub fn livelock_accepted(
    loaded: &Loaded,
    game: &SymbolicGame,
    cs: &CounterStrategy,
    cuts: &[Cut],
    commit: &[u32],
    refused: &BTreeSet<String>,
    despite_deadlocks: bool,
    accept: &mut dyn FnMut(&Proposal) -> Result<bool, crate::Error>,
) -> Result<Option<Proposal>, crate::Error> {
    if !despite_deadlocks && cs.states.iter().any(|s| s.deadlock) {
        return Ok(None);
    }
    livelock_of(loaded, game, cs, cuts, commit, refused, accept)
}

/// Algorithm 1's step 3 in a round whose deadlock revisions the user all rejected: the
/// livelock proposal of [`livelock_proposal`] from the same counterstrategy, deadlock
/// states and all (the paper computes `Q_cut` from `M_X` whatever step 2 decided).
/// `commit` are the committed cells to choose `P_cut` next to (this round's with the
/// earlier ones); formulas of `refused` (the user rejected them) are not proposed.
///
/// # Errors
/// As [`livelock_proposal`].
pub fn livelock_despite_deadlocks(
    loaded: &Loaded,
    game: &SymbolicGame,
    cs: &CounterStrategy,
    cuts: &[Cut],
    commit: &[u32],
    refused: &BTreeSet<String>,
) -> Result<Option<Proposal>, crate::Error> {
    livelock_of(loaded, game, cs, cuts, commit, refused, &mut |_| Ok(true))
}

/// [`livelock_proposal`] without its deadlock test, skipping the formulas of `refused` and
/// the candidates `accept` turns down.
fn livelock_of(
    loaded: &Loaded,
    game: &SymbolicGame,
    cs: &CounterStrategy,
    cuts: &[Cut],
    previous_commit: &[u32],
    refused: &BTreeSet<String>,
    accept: &mut dyn FnMut(&Proposal) -> Result<bool, crate::Error>,
) -> Result<Option<Proposal>, crate::Error> {
    let Some((task, layout)) = &loaded.task else {
        return Ok(None);
    };
    let q_cut = crate::strategy::cuts::cut_states(cuts);
    if q_cut.is_empty() {
        return Ok(None);
    }
    let existing: HashSet<&str> = task
        .env
        .liveness
        .iter()
        .map(|l| l.text.trim())
        .chain(refused.iter().map(String::as_str))
        .collect();
    let mut tries = vec![livelock::p_cut(cs, &q_cut, previous_commit)];
    if tries[0] != q_cut {
        tries.push(q_cut);
    }
    let judge = Judge::new(loaded, game)?;
    for states in tries.into_iter().filter(|t| !t.is_empty()) {
        let parts = livelock::disjuncts(task, layout, &loaded.game, game, cs, cuts, &states);
        if parts.is_empty() {
            continue;
        }
        let texts: Vec<String> = parts.iter().map(|p| p.2.clone()).collect();
        let configurations: Vec<String> = parts.iter().map(|p| p.0.text()).collect();
        let paper = livelock::liveness_formula(&texts);
        let waiting = livelock::waiting_formula(&texts, &configurations);
        let mut cells: Vec<u32> = parts.iter().map(|p| p.0.cell).collect();
        cells.sort_unstable();
        cells.dedup();
        let cell_names: Vec<String> = cells.iter().map(|&c| deadlock::cell_name(c)).collect();
        let goals: BTreeSet<Option<String>> = states
            .iter()
            .map(|&q| livelock::goal_region(task, cs.states[q].blocked_goal))
            .collect();
        let region = match goals.into_iter().collect::<Vec<_>>().as_slice() {
            [Some(r)] => Some(r.clone()),
            _ => None,
        };
        let first = parts[0].1.cube.clone();
        let required = if parts.iter().all(|p| p.1.cube == first) {
            first.unwrap_or_default()
        } else {
            Vec::new()
        };
        let at: Vec<String> = parts
            .iter()
            .map(|p| format!("{} ({})", p.0.describe(), regions_of(task, p.0.cell)))
            .collect();
        let cut_states: Vec<usize> = parts.iter().map(|p| p.3).collect();
        for (form, formula) in [
            (LivenessForm::Paper, paper),
            (LivenessForm::Waiting, waiting),
        ] {
            if existing.contains(formula.as_str()) {
                continue;
            }
            let probe = Revision::new(RevisionKind::EnvLiveness, formula.clone(), "");
            if !judge.keeps_force(std::slice::from_ref(&probe))? {
                continue;
            }
            let explanation = match form {
                LivenessForm::Paper => {
                    explain::livelock_sentence(&cell_names, region.as_deref(), &required)
                }
                LivenessForm::Waiting => {
                    explain::waiting_sentence(&cell_names, region.as_deref(), &required)
                }
            };
            let comment = format!(
                "{explanation}\nCut positions (the environment keeps the robot from {}): the robot at {}.",
                region.as_deref().unwrap_or("its goal"),
                explain::list(&at, "and"),
            );
            let proposal = Proposal {
                cause: Cause::Livelock,
                explanation,
                region: region.clone(),
                inputs: required.clone(),
                distance_m: None,
                cells: cell_names.clone(),
                revisions: vec![Revision::new(RevisionKind::EnvLiveness, formula, comment)],
                covers: Vec::new(),
                round_committed: Vec::new(),
                targeted: Targeted::cuts(cs, &cut_states),
            };
            if accept(&proposal)? {
                return Ok(Some(proposal));
            }
        }
    }
    Ok(None)
}

/// Proposals whose sentences read the same (among themselves or beside an accepted one)
/// get what tells them apart: the cells each names that the others do not, or else the
/// formulas.
pub fn tell_apart(proposals: &mut [Proposal], accepted: &[Proposal]) {
    let sentences: Vec<String> = proposals.iter().map(|p| p.explanation.clone()).collect();
    for i in 0..proposals.len() {
        let same: Vec<&Proposal> = proposals
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != i && sentences[j] == sentences[i])
            .map(|(_, p)| p)
            .chain(accepted.iter().filter(|p| p.explanation == sentences[i]))
            .collect();
        if same.is_empty() {
            continue;
        }
        let p = &proposals[i];
        let own: Vec<String> = p
            .cells
            .iter()
            .filter(|c| same.iter().all(|o| !o.cells.contains(c)))
            .cloned()
            .collect();
        let apart = if own.is_empty() {
            let formulas: Vec<String> = p
                .revisions
                .iter()
                .filter(|r| {
                    same.iter()
                        .all(|o| !o.revisions.iter().any(|q| q.formula == r.formula))
                })
                .map(|r| format!("`{}`", r.formula))
                .collect();
            if formulas.is_empty() {
                continue;
            }
            format!("(this one: {})", explain::list(&formulas, "and"))
        } else {
            format!("(this one for the robot at {})", explain::list(&own, "or"))
        };
        proposals[i].explanation = format!("{} {apart}", sentences[i]);
    }
}

/// "in r1", "in r1 and corridor", "in no region": the regions holding `cell`.
fn regions_of(task: &crate::spec::Task, cell: u32) -> String {
    let names: Vec<String> = task
        .workspace
        .regions
        .iter()
        .filter(|r| r.cells.contains(&cell))
        .map(|r| r.name.clone())
        .collect();
    if names.is_empty() {
        "in no region".to_string()
    } else {
        format!("in {}", explain::list(&names, "and"))
    }
}
