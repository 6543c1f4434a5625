//! A counterstrategy execution like the paper's σ: from an initial position to a deadlock,
//! or a lasso that goes once around a livelock cycle, labelled with the task's names.

use crate::game::SymbolicGame;
use crate::game::formula::FormulaCompiler;
use crate::ir::logic::Game;
use crate::load::Loaded;
use crate::strategy::counter::{CounterError, CounterStrategy, Explorer};
use crate::strategy::guide::Guide;
use crate::strategy::valuations;
use std::collections::{HashMap, VecDeque};

/// How the trace ends.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Ending {
    /// At the last step the environment sets its input and every available command breaks a
    /// guarantee (or none is available).
    Deadlock {
        /// For each available command: the command, the cell it may lead to, the guarantee
        /// it breaks there.
        broken: Vec<BrokenMove>,
    },
    /// The steps from `cycle_start` on repeat forever; the blocked goal is never reached.
    Livelock {
        cycle_start: usize,
        blocked_goal: String,
    },
}

/// A command that breaks a guarantee at a deadlock.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct BrokenMove {
    pub command: String,
    pub cell: String,
    pub guarantee: String,
}

/// `broken` one command at a time, in order: the first cell each command breaks a guarantee
/// in, and how many other cells it may break one in.
pub fn by_command(broken: &[BrokenMove]) -> Vec<(&BrokenMove, usize)> {
    let mut out: Vec<(&BrokenMove, usize)> = Vec::new();
    for b in broken {
        match out.iter_mut().find(|(first, _)| first.command == b.command) {
            Some((_, others)) => *others += 1,
            None => out.push((b, 0)),
        }
    }
    out
}

/// One position of the execution.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Step {
    /// Counterstrategy state id.
    pub state: usize,
    /// The cell (`x5`), or the system's variables for slugs files.
    pub cell: String,
    pub regions: Vec<String>,
    /// The command that moved the robot here (`None` at the start).
    pub command: Option<String>,
    /// Inputs at this position, `name=true/false`.
    pub inputs: Vec<(String, bool)>,
    /// The input the environment picks next.
    pub next_inputs: Vec<(String, bool)>,
    /// The system guarantee the environment is preventing (its text).
    pub blocking: String,
}

/// A counterstrategy execution.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Trace {
    pub steps: Vec<Step>,
    pub ending: Ending,
    /// Found by [`explored_trace`]: a short execution, not necessarily the shortest.
    pub explored: bool,
}

/// The shortest execution from an initial state to a deadlock of a counterstrategy extracted
/// whole; when no deadlock is reachable, a lasso around a livelock cycle walked as
/// [`explored_trace`] walks (the robot heading for its blocked goal, so the cycle shows the
/// environment holding it back rather than the robot idling). Deterministic: the first
/// initial state that reaches a deadlock, successors in id order.
///
/// # Errors
/// The node budget while naming broken guarantees.
pub fn trace(loaded: &Loaded, explorer: &mut Explorer) -> Result<Option<Trace>, crate::Error> {
    let path = match path_to_deadlock(explorer.strategy()) {
        Some(path) => Some(path),
        None => walk(explorer)?,
    };
    match path {
        Some(path) => label(loaded, &explorer.game(), explorer.strategy(), path).map(Some),
        None => Ok(None),
    }
}

/// The states of an execution and, for a lasso, the step its cycle starts at.
type Path = (Vec<usize>, Option<usize>);

/// Longest walk [`explored_trace`] takes before it gives up finding a deadlock or a repeat.
pub const WALK_LIMIT: usize = 2_000;

/// An execution of a counterstrategy too large to extract whole, visiting states on demand:
/// from the initial state nearest the environment's target (least level, then layer), each
/// step follows the successor nearest it, so a deadlock is reached in as few steps as the
/// levels allow; a walk that repeats a state is a lasso around a livelock cycle. `None` when
/// neither happens within [`WALK_LIMIT`] steps.
///
/// # Errors
/// The state or node budget while visiting.
pub fn explored_trace(
    loaded: &Loaded,
    explorer: &mut Explorer,
) -> Result<Option<Trace>, crate::Error> {
    let Some(path) = walk(explorer)? else {
        return Ok(None);
    };
    let mut trace = label(loaded, &explorer.game(), explorer.strategy(), path)?;
    trace.explored = true;
    Ok(Some(trace))
}

/// The walk of [`explored_trace`]: at each state the robot takes the safe command whose
/// successors come nearest its blocked goal ([`Guide`]), and of that command's successors the
/// counterstrategy's abstraction takes the one nearest the environment's target.
fn walk(explorer: &mut Explorer) -> Result<Option<Path>, CounterError> {
    let rank = |cs: &CounterStrategy, id: usize| (cs.states[id].level, cs.states[id].layer, id);
    // Without the guide (a game too large for `T`), the robot takes the first command.
    let mut guide = Guide::new(explorer.game()).ok();
    let cs = explorer.strategy();
    let Some(mut at) = cs
        .states
        .iter()
        .filter(|s| s.initial)
        .map(|s| s.id)
        .min_by_key(|&id| rank(cs, id))
    else {
        return Ok(None);
    };
    let mut seen: HashMap<usize, usize> = HashMap::new();
    let mut path = Vec::new();
    while path.len() < WALK_LIMIT {
        if let Some(&index) = seen.get(&at) {
            path.push(at);
            return Ok(Some((path, Some(index))));
        }
        seen.insert(at, path.len());
        path.push(at);
        if explorer.expand(at)?.deadlock {
            return Ok(Some((path, None)));
        }
        let cs = explorer.strategy();
        let state = &cs.states[at];
        let mut best: Option<((usize, usize), usize)> = None;
        for m in state.moves.iter().filter(|m| !m.breaks_safety) {
            let followed: Vec<usize> = m.successors().collect();
            let Some(&taken) = followed.iter().min_by_key(|&&id| rank(cs, id)) else {
                continue;
            };
            let mut nearest = usize::MAX;
            if let Some(guide) = guide.as_mut() {
                for &s in &followed {
                    let d = guide.distance(state.blocked_goal, &cs.states[s].values)?;
                    nearest = nearest.min(d.unwrap_or(usize::MAX));
                }
            }
            let score = (nearest, taken);
            if best.is_none_or(|(b, _)| score < b) {
                best = Some((score, taken));
            }
        }
        match best {
            Some((_, next)) => at = next,
            None => return Ok(None),
        }
    }
    Ok(None)
}

/// Names the steps of a path and its ending.
fn label(
    loaded: &Loaded,
    g: &SymbolicGame,
    cs: &CounterStrategy,
    (ids, cycle_start): (Vec<usize>, Option<usize>),
) -> Result<Trace, crate::Error> {
    let names = Names::new(loaded);
    let steps: Vec<Step> = ids.iter().map(|&id| names.step(cs, id)).collect();
    let last = &cs.states[*ids.last().unwrap_or(&0)];
    let ending = match cycle_start {
        None => Ending::Deadlock {
            broken: broken_moves(loaded, g, cs, last.id, &names)?,
        },
        Some(start) => Ending::Livelock {
            cycle_start: start,
            blocked_goal: names.goal(last.blocked_goal),
        },
    };
    Ok(Trace {
        steps,
        ending,
        explored: false,
    })
}

/// BFS from the initial states to the nearest deadlock state.
fn path_to_deadlock(cs: &CounterStrategy) -> Option<(Vec<usize>, Option<usize>)> {
    let mut parent: HashMap<usize, Option<usize>> = HashMap::new();
    let mut queue = VecDeque::new();
    for s in cs.states.iter().filter(|s| s.initial) {
        parent.insert(s.id, None);
        queue.push_back(s.id);
    }
    while let Some(id) = queue.pop_front() {
        if cs.states[id].deadlock {
            let mut path = vec![id];
            let mut at = id;
            while let Some(Some(p)) = parent.get(&at) {
                path.push(*p);
                at = *p;
            }
            path.reverse();
            return Some((path, None));
        }
        for s in cs.states[id].successors() {
            if let std::collections::hash_map::Entry::Vacant(e) = parent.entry(s) {
                e.insert(Some(id));
                queue.push_back(s);
            }
        }
    }
    None
}

/// Task names for labels.
struct Names<'a> {
    loaded: &'a Loaded,
}

impl<'a> Names<'a> {
    fn new(loaded: &'a Loaded) -> Self {
        Self { loaded }
    }

    fn game(&self) -> &Game {
        &self.loaded.game
    }

    fn goal(&self, index: usize) -> String {
        crate::strategy::words::goal_text(self.loaded, index)
    }

    fn inputs(&self, cs: &CounterStrategy, values: &[u32]) -> Vec<(String, bool)> {
        cs.input_vars
            .iter()
            .zip(values)
            .map(|(&v, &x)| {
                // A variable with named values shows its value (`Obstacle=CLEAR`).
                if self.game().labels.contains_key(&v) {
                    (self.game().value_text(v, x), true)
                } else {
                    (self.game().variables[v].name.clone(), x == 1)
                }
            })
            .collect()
    }

    fn step(&self, cs: &CounterStrategy, id: usize) -> Step {
        let s = &cs.states[id];
        let current: Vec<u32> = cs.input_vars.iter().map(|&v| s.values[v]).collect();
        let (cell, regions, command) = match &self.loaded.task {
            Some((task, layout)) => {
                let cell = s.values[layout.cell];
                (
                    layout.cell_name(cell),
                    layout.regions_at(task, cell),
                    layout.command_name(task, s.values[layout.command]),
                )
            }
            None => {
                let outs: Vec<String> = cs
                    .command_vars
                    .iter()
                    .map(|&v| self.game().value_text(v, s.values[v]))
                    .collect();
                (outs.join(" "), vec![], None)
            }
        };
        Step {
            state: id,
            cell,
            regions,
            command,
            inputs: self.inputs(cs, &current),
            next_inputs: self.inputs(cs, &s.input),
            blocking: self.goal(s.blocked_goal),
        }
    }
}

/// At a deadlock state: which guarantee each available command breaks, and where.
/// For state `id`: every command that may lead to a cell breaking a guarantee, with the cell
/// and the guarantee (what a deadlock, or a refused move in the UI's play mode, shows).
///
/// # Errors
/// The node budget.
/// `g` is the game `cs` was read from.
pub fn broken_at(
    loaded: &Loaded,
    g: &SymbolicGame,
    cs: &CounterStrategy,
    id: usize,
) -> Result<Vec<BrokenMove>, crate::Error> {
    broken_moves(loaded, g, cs, id, &Names::new(loaded))
}

fn broken_moves(
    loaded: &Loaded,
    g: &SymbolicGame,
    cs: &CounterStrategy,
    id: usize,
    names: &Names,
) -> Result<Vec<BrokenMove>, crate::Error> {
    let Some((task, layout)) = &loaded.task else {
        return Ok(vec![]);
    };
    let mut fc = FormulaCompiler::new(&g.enc, g.ops.clone());
    let mut guarantees = Vec::new();
    for (f, located) in loaded.game.sys_safety.iter().zip(&task.sys.safety) {
        guarantees.push((fc.compile(f)?, located.text.clone()));
    }
    let s = &cs.states[id];
    let mut out = Vec::new();
    for m in &s.moves {
        for o in &m.outcomes {
            let mut next = s.values.clone();
            for (&v, &x) in cs.input_vars.iter().zip(&s.input) {
                next[v] = x;
            }
            for (&v, &x) in cs.command_vars.iter().zip(&m.command) {
                next[v] = x;
            }
            for (&v, &x) in cs.config_vars.iter().zip(&o.config) {
                next[v] = x;
            }
            let point = valuations::point(&g.enc, &s.values, Some(&next));
            if let Some((_, text)) = guarantees.iter().find(|(b, _)| !b.eval_in(&point)) {
                out.push(BrokenMove {
                    command: names
                        .loaded
                        .task
                        .as_ref()
                        .and_then(|(task, _)| layout.command_name(task, next[layout.command]))
                        .unwrap_or_default(),
                    cell: layout.cell_name(next[layout.cell]),
                    guarantee: text.clone(),
                });
            }
        }
    }
    Ok(out)
}
