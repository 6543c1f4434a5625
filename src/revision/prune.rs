//! Accepted revisions the final task does not need: once the task with every accepted
//! revision is realizable and not vacuous, a revision it stays so without is left out of the
//! written file (an early round's livelock assumption that a later mined one made useless,
//! say). Decided by solving, oldest first: first whole proposals, then single assumptions of
//! the proposals kept. A guarantee a proposal added (a deadlock revision's system-safety
//! twin) goes only with the last of its proposal's assumptions: it only ever makes the task
//! harder, so it is never "needed" by itself.

use super::{Revision, RevisionKind, judge};
use crate::game::SymbolicGame;
use crate::load::Loaded;

/// The revisions to write and the ones left out, each in the order accepted.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Pruned {
    pub kept: Vec<Revision>,
    pub left_out: Vec<Revision>,
}

/// [`Pruned`] for the accepted proposals' formulas `groups` (one group per proposal, in
/// the order accepted) on `game`, the encoded game of `loaded` without them. When the task
/// with all of them is not realizable and not vacuous, every one is kept. Cost: one solve per
/// group and per assumption, at most.
///
/// # Errors
/// The node budget, cancellation, or (a bug) a formula that does not parse.
pub fn needed(
    loaded: &Loaded,
    game: &SymbolicGame,
    groups: &[Vec<Revision>],
) -> Result<Pruned, crate::Error> {
    let all: Vec<Revision> = groups.iter().flatten().cloned().collect();
    let fine = |revisions: &[Revision]| -> Result<bool, crate::Error> {
        let revised = game.extended(&judge::extension(loaded, revisions)?)?;
        let solution = revised.solve()?;
        Ok(revised.initial_verdict(&solution.win)?.realizable
            && !revised.is_vacuous(&solution.win, &revised.env_can_force()?)?)
    };
    // keep[g][k]: formula k of group g is written.
    let mut keep: Vec<Vec<bool>> = groups.iter().map(|g| vec![true; g.len()]).collect();
    if all.is_empty() || !fine(&all)? {
        return Ok(Pruned {
            kept: all,
            left_out: Vec::new(),
        });
    }
    let chosen = |keep: &[Vec<bool>]| -> Vec<Revision> {
        groups
            .iter()
            .zip(keep)
            .flat_map(|(g, k)| g.iter().zip(k).filter(|(_, kept)| **kept).map(|(r, _)| r))
            .cloned()
            .collect()
    };
    for g in 0..groups.len() {
        let before = keep[g].clone();
        keep[g].iter_mut().for_each(|k| *k = false);
        if !fine(&chosen(&keep))? {
            keep[g] = before;
        }
    }
    for g in 0..groups.len() {
        for k in 0..groups[g].len() {
            if !keep[g][k] || groups[g][k].kind == RevisionKind::SysSafety {
                continue;
            }
            keep[g][k] = false;
            let assumptions_left = groups[g]
                .iter()
                .zip(&keep[g])
                .any(|(r, &kept)| kept && r.kind != RevisionKind::SysSafety);
            let mut trial = keep.clone();
            if !assumptions_left {
                trial[g].iter_mut().for_each(|k| *k = false);
            }
            if fine(&chosen(&trial))? {
                keep = trial;
            } else {
                keep[g][k] = true;
            }
        }
    }
    let kept = chosen(&keep);
    let left_out = all.iter().filter(|r| !kept.contains(r)).cloned().collect();
    Ok(Pruned { kept, left_out })
}

/// The sentence for the formulas left out.
pub fn sentence(left_out: &[Revision]) -> String {
    let quoted: Vec<String> = left_out
        .iter()
        .map(|r| format!("`{}`", r.formula))
        .collect();
    format!(
        "Left out {}: accepted, but the task is realizable and not vacuous without {}.",
        crate::explain::list(&quoted, "and"),
        if left_out.len() == 1 { "it" } else { "them" }
    )
}
