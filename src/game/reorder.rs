//! Reordering between the passes of a verdict's fixpoint (docs/SEMANTICS.md (Win)): the
//! variable order is chosen before the first step ([`SymbolicGame::with_ops`]), for the relations; the `Z`
//! iterates that grow out of it may want another. When `Z` has outgrown a size, the
//! game's live BDDs and `Z` are sifted together ([`crate::game::sift`]: each bit with its
//! primed copy as one block), the game is encoded again in the sifted order, `Z` is carried
//! over, and the fixpoint goes on from it. biodivine-lib-bdd has no reordering of its own,
//! so a reorder is a rebuild: it is tried only when `Z` has grown enough since the last
//! one, and kept only when it shrinks the live nodes enough ([`ReorderPolicy`]).
//!
//! Going on from an iterate is sound: `Z_k` contains `Win` and is mapped into itself by
//! the operator (the iterates decrease from the top), so the fixpoint from `Z_k` is `Win`.

use crate::game::GameError;
use crate::game::solve::{Bounds, End, Solution};
use crate::game::symbolic::{SymbolicGame, sifts};
use crate::ir::logic::Game;
use biodivine_lib_bdd::Bdd;

/// When a verdict's fixpoint sifts its order again ([`SymbolicGame::solve_for_verdict`]).
#[derive(Clone, Copy, Debug)]
pub struct ReorderPolicy {
    /// The first try waits for `Z` to have more nodes than this (and than the relations):
    /// a rebuild costs about a compile of the game, which small iterates do not repay.
    pub first: usize,
    /// The next try waits for `Z` to grow past this factor of its size at the last try.
    pub growth: usize,
    /// The sifted order is kept when the live table shrinks to at most this fraction.
    pub gain: (usize, usize),
}

impl Default for ReorderPolicy {
    /// 4,000 nodes, twice the size, nine tenths. Moving obstacle 32×32_12: its `Z` reaches
    /// 4,652 nodes in the 15th pass, sifting it with the relations takes 23 ms and shrinks
    /// them from 5,846 to 3,797 nodes, and the fixpoint's 57 steps go from 2.7 s to 1.2 s.
    /// A step's cost grows faster than `Z`, so small gains pay too: at 64×64_27 keeping
    /// only orders that gain a fifth took 64 s (it turned down 18% at `Z` = 46,526 nodes,
    /// and the last 20 steps ran on 73,000–89,000 nodes), a tenth 21 s, any gain 21 s.
    fn default() -> Self {
        ReorderPolicy {
            first: 4_000,
            growth: 2,
            gain: (9, 10),
        }
    }
}

impl ReorderPolicy {
    /// A try after every pass, kept whenever the order changes: for tests, so that a
    /// wrong carry of `Z` into the new order shows in small games.
    pub fn every_pass() -> Self {
        ReorderPolicy {
            first: 0,
            growth: 0,
            gain: (1, 0),
        }
    }
}

/// The sifting's swap budget per try, in times the table's size.
const REORDER_WORK: usize = 400;

impl SymbolicGame {
    /// The fixpoint of [`SymbolicGame::solve`] for a verdict alone, with the order sifted
    /// again while `Z` grows, for the game `game` this one encodes (as
    /// [`SymbolicGame::with_ops`] built it: an extended game's revisions are not in `game`).
    ///
    /// It stops at the first `Z` iterate that holds no initial position (for slugs' rule,
    /// no input valuation with a winning output), since every iterate contains `Win` and so
    /// none wins. An iterate that loses only some goes on from that iterate to `Win` (a
    /// post-fixpoint above it: no step is repeated), so the count of winning initial
    /// positions stays exact. Returns the game in whose encoding the solution is (`None`:
    /// this one), the solution, and whether it is complete: when it stopped early, its
    /// `win` is an iterate above `Win`, good only for [`SymbolicGame::initial_verdict`]
    /// (which finds no winning start in it). Robot tasks, and any game with
    /// `SPECMEND_NO_REORDER` or `SPECMEND_NO_SIFT` set, keep their order.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn solve_for_verdict(
        &self,
        game: &Game,
        policy: &ReorderPolicy,
    ) -> Result<(Option<SymbolicGame>, Solution, bool), GameError> {
        let reorders = sifts(game) && std::env::var_os("SPECMEND_NO_REORDER").is_none();
        let mut reordered: Option<SymbolicGame> = None;
        let mut upper: Option<Bdd> = None;
        let mut early = true;
        let mut cpre_calls = 0;
        // `every_pass` (a first of 0) tries at once; otherwise the relations' size is a
        // floor too (a sifting costs about the table it sifts).
        let mut pause_above = reorders.then(|| match policy.first {
            0 => 0,
            first => first.max(self.relation_nodes),
        });
        loop {
            let at = reordered.as_ref().unwrap_or(self);
            let bounds = Bounds {
                upper: upper.as_ref(),
                lower: None,
            };
            let (mut solution, end) =
                at.fixpoint_passes(&at.objective(), early, bounds, pause_above)?;
            cpre_calls += solution.cpre_calls;
            solution.cpre_calls = cpre_calls;
            match end {
                End::Converged => return Ok((reordered, solution, true)),
                // No start left ends it; some left go on to `Win`, so the counts stay exact.
                End::Stopped => {
                    if at.initial_verdict(&solution.win)?.winning_initial == 0.0 {
                        return Ok((reordered, solution, false));
                    }
                    early = false;
                    upper = Some(solution.win);
                }
                End::Paused => {
                    let z = solution.win;
                    match at.reordered(game, &z, policy)? {
                        Some((game_in_order, z_in_order)) => {
                            pause_above = Some(z_in_order.size().saturating_mul(policy.growth));
                            upper = Some(z_in_order);
                            reordered = Some(game_in_order);
                        }
                        None => {
                            pause_above = Some(z.size().saturating_mul(policy.growth));
                            upper = Some(z);
                        }
                    }
                }
            }
        }
    }

    /// `game` encoded in the order that sifting this game's live BDDs with `z` finds, and
    /// `z` in it; `None` when the order gains less than `policy.gain` (or the new
    /// encoding is past the node budget).
    ///
    /// # Errors
    /// Cancellation or the memory cap (also checked between the sifting's blocks).
    fn reordered(
        &self,
        game: &Game,
        z: &Bdd,
        policy: &ReorderPolicy,
    ) -> Result<Option<(SymbolicGame, Bdd)>, GameError> {
        let started = std::time::Instant::now();
        let stop = || self.ops.interrupted().is_some();
        let sifted = self.sifted(&[z], REORDER_WORK, &stop);
        if let Some(e) = self.ops.interrupted() {
            return Err(e);
        }
        let Some(sifted) = sifted else {
            return Ok(None);
        };
        let (num, den) = policy.gain;
        let gains = sifted.after.saturating_mul(den) <= sifted.before.saturating_mul(num);
        if crate::game::trace() {
            eprintln!(
                "reorder at Z {} nodes: live {} -> {} nodes{}",
                z.size(),
                sifted.before,
                sifted.after,
                if gains { "" } else { " (kept the order)" }
            );
        }
        if sifted.unchanged || !gains {
            return Ok(None);
        }
        let next = match SymbolicGame::rebuilt(game, &sifted.order, &self.ops) {
            Ok(next) => next,
            Err(GameError::NodeBudget { .. }) => return Ok(None),
            Err(e) => return Err(e),
        };
        // The sifted copy numbers the `l`-th bit of the order `l`, as the encoding does (each
        // current bit then its next): checked, since a mismatch would be a wrong `Z`.
        let numbered_alike = sifted.order.iter().enumerate().all(|(k, &(v, bit))| {
            next.enc.vars[v].current[bit].to_index() == 2 * k
                && next.enc.vars[v].next[bit].to_index() == 2 * k + 1
        });
        let Some(z_sifted) = sifted.extra.into_iter().next().filter(|_| numbered_alike) else {
            return Ok(None);
        };
        // Through the library once, so the set compares equal with the ones it builds.
        let z_in_order = next.ops.and(&z_sifted, &next.valid)?;
        if crate::game::trace() {
            eprintln!(
                "reordered in {:?}: relations {} nodes, Z {} nodes",
                started.elapsed(),
                next.relation_nodes,
                z_in_order.size()
            );
        }
        Ok(Some((next, z_in_order)))
    }
}
