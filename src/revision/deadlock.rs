//! Deadlock-committed states (the paper's Algorithm 2, commitStates, with `Q_reach`), their
//! grouping by region and input valuation (`P_dead(R_i)`), and the safety revisions of
//! eqs. envSafety and sysSafety written in the spec language.
//!
//! The paper's `ψ1(q)` (command and configuration) and `ψ2(q)` (inputs) are defined here and
//! shared with [`super::livelock`].
//!
//! In specmend's counterstrategy a deadlock state is the position *before* the deadlock (the
//! paper's `δ^{c-1}(q_dead)`): it stores the input after which the system has no safe move.
//! So the revisions for a deadlock state `q` are `ψ1(q) -> !ψ2(q)'` and `ψ2(q)' -> !ψ1(q)'`,
//! exactly the paper's eqs. envSafetySimple / sysSafetySimple.

use crate::ir::logic::Game;
use crate::ir::lower::Layout;
use crate::spec::{Command, Robot, Task};
use crate::strategy::counter::{CounterState, CounterStrategy, OutcomeKind};
use std::collections::{BTreeMap, BTreeSet, VecDeque};

/// The result of Algorithm 2.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Commitment {
    /// `Q_commit`: the deadlock states and every state all of whose system moves lead into
    /// the set (a command that breaks the system safety counts as leading into it: taking
    /// it loses).
    pub commit: BTreeSet<usize>,
    /// `Q_reach`: for each committed state, the deadlock states reachable from it (along
    /// followed successors, which never leave `Q_commit`).
    pub reach: BTreeMap<usize, BTreeSet<usize>>,
}

/// Every system move of `s` leads into the set marked by `inside`: each available command
/// breaks `ρs` (the system loses by taking it) or all its followed outcomes are inside.
/// Outcomes the abstraction avoids do not count: the robot cannot pick its outcome.
fn all_moves_inside(s: &CounterState, inside: &[bool]) -> bool {
    s.moves.iter().all(|m| {
        m.breaks_safety
            || m.outcomes.iter().all(|o| match o.kind {
                OutcomeKind::Successor(t) => inside[t],
                OutcomeKind::BreaksSafety | OutcomeKind::Avoided => true,
            })
    })
}

/// Algorithm 2 (commitStates): a backward breadth-first search inside the counterstrategy from
/// `Q_dead`, adding a predecessor once all its moves lead into `Q_commit`; then `Q_reach` by a
/// backward search from each deadlock state inside `Q_commit`. Cost: O(states × moves) for
/// the fixpoint, O(deadlocks × transitions) for `Q_reach`.
pub fn commit_states(cs: &CounterStrategy) -> Commitment {
    let n = cs.states.len();
    let mut preds: Vec<Vec<usize>> = vec![Vec::new(); n];
    for s in &cs.states {
        for t in s.successors() {
            preds[t].push(s.id);
        }
    }
    let mut inside = vec![false; n];
    let mut queue: VecDeque<usize> = VecDeque::new();
    for s in cs.states.iter().filter(|s| s.deadlock) {
        inside[s.id] = true;
        queue.push_back(s.id);
    }
    while let Some(q) = queue.pop_front() {
        for &p in &preds[q] {
            if !inside[p] && all_moves_inside(&cs.states[p], &inside) {
                inside[p] = true;
                queue.push_back(p);
            }
        }
    }
    let commit: BTreeSet<usize> = (0..n).filter(|&q| inside[q]).collect();
    let mut reach: BTreeMap<usize, BTreeSet<usize>> =
        commit.iter().map(|&q| (q, BTreeSet::new())).collect();
    for d in cs.states.iter().filter(|s| s.deadlock).map(|s| s.id) {
        let mut seen = vec![false; n];
        let mut stack = vec![d];
        seen[d] = true;
        while let Some(q) = stack.pop() {
            if let Some(set) = reach.get_mut(&q) {
                set.insert(d);
            }
            for &p in &preds[q] {
                if inside[p] && !seen[p] {
                    seen[p] = true;
                    stack.push(p);
                }
            }
        }
    }
    Commitment { commit, reach }
}

/// The cells (0-based) of the committed states, sorted: what a later livelock round needs as
/// `previous_commit`.
pub fn committed_cells(layout: &Layout, cs: &CounterStrategy, c: &Commitment) -> Vec<u32> {
    let cells: BTreeSet<u32> = c
        .commit
        .iter()
        .map(|&q| cs.states[q].values[layout.cell])
        .collect();
    cells.into_iter().collect()
}

/// `ψ1(q)`: the cell and the command that moved the robot into it (none at an initial
/// position). Ordered by cell, then command (the initial position first).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Psi1 {
    pub cell: u32,
    pub command: Option<Command>,
}

impl Psi1 {
    /// `ψ1` of a counterstrategy state of a grid task.
    pub fn of(task: &Task, layout: &Layout, s: &CounterState) -> Psi1 {
        let value = s.values[layout.command];
        let command = match &task.robot {
            Robot::Grid(g) => usize::try_from(value)
                .ok()
                .and_then(|v| g.commands.get(v).copied()),
            Robot::Continuous { .. } => None,
        };
        Psi1 {
            cell: s.values[layout.cell],
            command,
        }
    }

    /// `x5` for the cell alone.
    pub fn cell_name(self) -> String {
        cell_name(self.cell)
    }

    /// The spec-language text: `x5 & S`, or `x5` at an initial position.
    pub fn text(self) -> String {
        match self.command {
            Some(c) => format!("x{} & {}", self.cell + 1, c.name()),
            None => cell_name(self.cell),
        }
    }

    /// Its primed negation: `!(x5 & S)'`, `!x5'`.
    pub fn negated_next(self) -> String {
        match self.command {
            Some(_) => format!("!({})'", self.text()),
            None => format!("!{}'", self.text()),
        }
    }

    /// "x5 after S", "x5 at the start".
    pub fn describe(self) -> String {
        match self.command {
            Some(c) => format!("x{} after {}", self.cell + 1, c.name()),
            None => format!("x{} at the start", self.cell + 1),
        }
    }
}

/// `x{n+1}`: the paper's cell names.
pub fn cell_name(cell: u32) -> String {
    format!("x{}", cell + 1)
}

/// `ψ2`: an input valuation with the inputs' names, in [`CounterStrategy::input_vars`] order.
pub fn valuation(game: &Game, cs: &CounterStrategy, values: &[u32]) -> Vec<(String, bool)> {
    cs.input_vars
        .iter()
        .zip(values)
        .map(|(&v, &x)| (game.variables[v].name.clone(), x == 1))
        .collect()
}

/// One literal over a primed input: `sen'` or `!sen'`.
fn literal(name: &str, value: bool) -> String {
    if value {
        format!("{name}'")
    } else {
        format!("!{name}'")
    }
}

/// `ψ2'` as a conjunction of primed literals: `sen'`, `a' & !b'` (`true` for no inputs).
pub fn cube_next(valuation: &[(String, bool)]) -> String {
    if valuation.is_empty() {
        return "true".into();
    }
    let parts: Vec<String> = valuation.iter().map(|(n, v)| literal(n, *v)).collect();
    parts.join(" & ")
}

/// `!ψ2'` written readably: `!sen'`, `sen'` (for `!sen` forbidden), `!(a' & !b')`.
pub fn not_cube_next(valuation: &[(String, bool)]) -> String {
    match valuation {
        [] => "false".into(),
        [(n, v)] => literal(n, !v),
        _ => format!("!({})", cube_next(valuation)),
    }
}

/// Eq. envSafety for one committed state and one deadlock valuation: `ψ1(q) -> !ψ2'`.
pub fn env_safety(psi1: Psi1, forbidden: &[(String, bool)]) -> String {
    format!("{} -> {}", psi1.text(), not_cube_next(forbidden))
}

/// Eq. sysSafety: `ψ2' -> !ψ1(q)'`; `None` at an initial position (no command): the robot
/// can never enter it again, so there is nothing to forbid.
pub fn sys_safety(psi1: Psi1, forbidden: &[(String, bool)]) -> Option<String> {
    psi1.command
        .map(|_| format!("{} -> {}", cube_next(forbidden), psi1.negated_next()))
}

/// Where a deadlock forces the robot: a region (index into `Workspace::regions`) or, when the
/// cell lies in no region, the cell itself.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Place {
    Region(usize),
    Cell(u32),
}

impl Place {
    pub fn name(self, task: &Task) -> String {
        match self {
            Place::Region(r) => task.workspace.regions[r].name.clone(),
            Place::Cell(c) => cell_name(c),
        }
    }
}

/// `P_dead(R_i)` for one input valuation, with the committed states that reach it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DeadlockGroup {
    pub place: Place,
    /// The deadlock input `ψ2`, over [`CounterStrategy::input_vars`].
    pub input: Vec<u32>,
    /// The deadlock states of the group, sorted.
    pub deadlocks: Vec<usize>,
    /// For each deadlock state, the configurations in `place` it forces the robot into.
    pub forced: BTreeMap<usize, Vec<u32>>,
    /// The committed states `q` with `Q_reach(q)` meeting `deadlocks`, sorted.
    pub committed: Vec<usize>,
}

/// The place a deadlock state forces the robot into and the configurations there: the cells
/// of the outcomes that break `ρs` (every command breaks it), in the smallest region holding
/// one of them (file order on ties); if none lies in a region, the first such cell. A dead end
/// (no command available) forces the robot to stay where it is.
fn forced_place(task: &Task, layout: &Layout, s: &CounterState) -> (Place, Vec<u32>) {
    let mut cells: BTreeSet<u32> = s
        .moves
        .iter()
        .flat_map(|m| &m.outcomes)
        .filter(|o| o.kind == OutcomeKind::BreaksSafety)
        .filter_map(|o| o.config.first().copied())
        .collect();
    if cells.is_empty() {
        cells.insert(s.values[layout.cell]);
    }
    let region = task
        .workspace
        .regions
        .iter()
        .enumerate()
        .filter(|(_, r)| r.cells.iter().any(|c| cells.contains(c)))
        .min_by_key(|(i, r)| (r.cells.len(), *i));
    match region {
        Some((i, r)) => (
            Place::Region(i),
            cells.into_iter().filter(|c| r.cells.contains(c)).collect(),
        ),
        None => {
            let first = cells.first().copied().unwrap_or(s.values[layout.cell]);
            (Place::Cell(first), vec![first])
        }
    }
}

/// The paper's grouping for user feedback: one group per `(R_i, ψ2)`, sorted by place and
/// valuation.
pub fn groups(
    task: &Task,
    layout: &Layout,
    cs: &CounterStrategy,
    c: &Commitment,
) -> Vec<DeadlockGroup> {
    let mut by_key: BTreeMap<(Place, Vec<u32>), DeadlockGroup> = BTreeMap::new();
    for s in cs.states.iter().filter(|s| s.deadlock) {
        let (place, cells) = forced_place(task, layout, s);
        let g = by_key
            .entry((place, s.input.clone()))
            .or_insert_with(|| DeadlockGroup {
                place,
                input: s.input.clone(),
                deadlocks: Vec::new(),
                forced: BTreeMap::new(),
                committed: Vec::new(),
            });
        g.deadlocks.push(s.id);
        g.forced.insert(s.id, cells);
    }
    for g in by_key.values_mut() {
        g.committed = c
            .reach
            .iter()
            .filter(|(_, ds)| g.deadlocks.iter().any(|d| ds.contains(d)))
            .map(|(&q, _)| q)
            .collect();
    }
    by_key.into_values().collect()
}

/// Eq. furthestStates' pairs for a group: `(γY(q), forced configuration of q')` for committed
/// `q` and `q' ∈ Q_reach(q) ∩ P_dead(R_i)`, restricted to the states `keep` accepts.
pub fn distance_pairs(
    layout: &Layout,
    cs: &CounterStrategy,
    c: &Commitment,
    g: &DeadlockGroup,
    keep: &dyn Fn(usize) -> bool,
) -> Vec<(u32, u32)> {
    let mut pairs = Vec::new();
    for &q in g.committed.iter().filter(|&&q| keep(q)) {
        let from = cs.states[q].values[layout.cell];
        for d in &c.reach[&q] {
            if let Some(cells) = g.forced.get(d) {
                pairs.extend(cells.iter().map(|&to| (from, to)));
            }
        }
    }
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(pairs: &[(&str, bool)]) -> Vec<(String, bool)> {
        pairs.iter().map(|(n, b)| ((*n).to_string(), *b)).collect()
    }

    #[test]
    fn formula_shapes() {
        let q = Psi1 {
            cell: 4,
            command: Some(Command::S),
        };
        assert_eq!(env_safety(q, &v(&[("sen", true)])), "x5 & S -> !sen'");
        assert_eq!(
            sys_safety(q, &v(&[("sen", true)])).as_deref(),
            Some("sen' -> !(x5 & S)'")
        );
        assert_eq!(
            env_safety(q, &v(&[("a", true), ("b", false)])),
            "x5 & S -> !(a' & !b')"
        );
        assert_eq!(
            sys_safety(q, &v(&[("a", true), ("b", false)])).as_deref(),
            Some("a' & !b' -> !(x5 & S)'")
        );
        let start = Psi1 {
            cell: 0,
            command: None,
        };
        assert_eq!(env_safety(start, &v(&[("sen", false)])), "x1 -> sen'");
        assert_eq!(sys_safety(start, &v(&[("sen", false)])), None);
    }
}
