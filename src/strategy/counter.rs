//! The environment's counterstrategy as an explicit graph (the paper's Section 5.1), read off
//! the levels of [`SymbolicGame::solve_env`], with deadlock states and `M_X(q)`.
//!
//! A state `q` is a position `v = (γX(q), γU(q), γY(q))` (`γU` is the command that moved the
//! robot into `q`), the index of the system goal the environment keeps false and of the
//! environment goal it is fulfilling, and the one input `x'` the environment plays next. Its
//! moves list every command the system may answer with and every abstraction outcome of it:
//!
//! - an outcome that breaks `ρs` ends the play (a system loss) and is not followed; a command
//!   with such an outcome is *unsafe* and the abstraction, the environment's ally, takes it;
//! - of a safe command, the outcomes that keep the environment's certificate are successors;
//!   the others are outcomes the abstraction avoids (it never has to pick them);
//! - when every available command is unsafe (or none is available) the state is a
//!   **deadlock**: its input is stored, it has no successors (slugs' `--counterStrategy`
//!   deadlock form, SLUGS_FORMAT.md §3.3, folded into the state that picks the input).
//!
//! Every play that follows the successors satisfies every environment goal infinitely often
//! and, from some point on, never fulfils one system goal (or ends in a deadlock).

use crate::compile::Layout;
use crate::game::counter_solve::EnvSolution;
use crate::game::encoding::Encoding;
use crate::game::ops::Ops;
use crate::game::{GameError, SymbolicGame};
use crate::logic::{Game, InitRule, Owner, VarId};
use crate::spec::Task;
use crate::strategy::json as json_labels;
use crate::strategy::valuations::{assignments, decode, point, restrict_current};
use biodivine_lib_bdd::{Bdd, BddVariable};
use serde_json::{Value, json};
use std::collections::HashMap;
use std::sync::Arc;

/// At most this many valuations are listed in [`CounterState::winning_inputs`].
pub const WINNING_INPUTS_LIMIT: usize = 4096;

/// An explicit counterstrategy.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct CounterStrategy {
    /// The environment's variables (`Owner::Env`, game order): the order of
    /// [`CounterState::input`] and of each entry of [`CounterState::winning_inputs`].
    pub input_vars: Vec<VarId>,
    /// The system's variables: the order of [`CounterMove::command`].
    pub command_vars: Vec<VarId>,
    /// The abstraction's variables (the cell; none for slugs files): the order of
    /// [`Outcome::config`].
    pub config_vars: Vec<VarId>,
    pub states: Vec<CounterState>,
    /// slugs' initial rule: losing input valuations for which sys init allows no output at
    /// all (the system cannot start; they have no initial state).
    pub unstartable_inputs: usize,
}

/// One counterstrategy state.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct CounterState {
    pub id: usize,
    /// Current value of every game variable, in [`Game::variables`] order.
    pub values: Vec<u32>,
    pub initial: bool,
    /// Index of the system liveness guarantee the environment keeps false (`i_s(q)`).
    pub blocked_goal: usize,
    /// Index of the environment liveness assumption being fulfilled (`i_e(q)`).
    pub pursued_assumption: usize,
    /// The `μW1` level of the position ([`EnvSolution::level_of`]): it never grows along a
    /// transition, and while it stays `blocked_goal` stays and is not fulfilled.
    pub level: usize,
    /// The least `n ≥ 1` with the position in `L^n` of `layers[blocked_goal][pursued_assumption]`
    /// at its level: the environment's distance to its target (a deadlock input at 1).
    #[serde(skip)]
    pub layer: usize,
    /// The environment's next input `x'`, over [`CounterStrategy::input_vars`].
    pub input: Vec<u32>,
    /// After `input` the system has no safe move; `moves` say why and nothing is followed.
    pub deadlock: bool,
    /// Every command available at the cell (slugs: every output `ρs` allows after `input`).
    pub moves: Vec<CounterMove>,
    /// `M_X(q)`: the legal inputs after which, whatever available command the system takes,
    /// some outcome breaks `ρs` or stays in the environment's winning region (the paper's
    /// `N^c` of the last pass, which is `Pre^c(lose')`). `None` when it has more than
    /// [`WINNING_INPUTS_LIMIT`] valuations.
    pub winning_inputs: Option<Vec<Vec<u32>>>,
    /// Some legal input is not in `M_X(q)`: after it the system has a move into its winning
    /// region (the paper's `Q_cut`). Exact even when `winning_inputs` is `None`.
    pub cut: bool,
    /// `input`, `deadlock`, `moves`, `winning_inputs` and `cut` are computed (an
    /// [`Explorer`] computes them when a state is first visited).
    #[serde(skip)]
    pub expanded: bool,
}

/// One system command at a state, after the state's input.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct CounterMove {
    /// Values of [`CounterStrategy::command_vars`].
    pub command: Vec<u32>,
    /// Some outcome breaks `ρs`: taking this command loses the play for the system.
    pub breaks_safety: bool,
    /// One per abstraction successor `y' ∈ δa(y, u')`, in value order (one outcome with an
    /// empty `config` for slugs files).
    pub outcomes: Vec<Outcome>,
}

/// One abstraction outcome of a command.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Outcome {
    /// Values of [`CounterStrategy::config_vars`].
    pub config: Vec<u32>,
    pub kind: OutcomeKind,
}

/// What the counterstrategy does with an outcome.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum OutcomeKind {
    /// Followed: the play continues in this state.
    Successor(usize),
    /// Breaks `ρs`: the system loses; not followed.
    BreaksSafety,
    /// The abstraction does not pick it (another outcome of the command is taken).
    Avoided,
}

impl CounterState {
    /// The followed successor states, sorted and deduplicated.
    pub fn successors(&self) -> Vec<usize> {
        let mut out: Vec<usize> = self
            .moves
            .iter()
            .flat_map(CounterMove::successors)
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }
}

impl CounterMove {
    /// The followed successor states of this command, in outcome order.
    pub fn successors(&self) -> impl Iterator<Item = usize> + '_ {
        self.outcomes.iter().filter_map(|o| match o.kind {
            OutcomeKind::Successor(s) => Some(s),
            _ => None,
        })
    }
}

/// Why no counterstrategy was produced.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CounterError {
    #[error(transparent)]
    Game(#[from] GameError),
    #[error("the counterstrategy has more than {0} states; raise --state-budget")]
    StateBudget(usize),
    #[error("the specification is realizable: there is no counterstrategy")]
    Realizable,
    #[error(
        "no position satisfies env init and sys init: the specification is unrealizable, but there is no play to counter"
    )]
    NoInitialPositions,
    #[error("internal error in the counterstrategy extraction (a bug in specmend): {0}")]
    Inconsistent(String),
}

/// The BDD facts of the game the extraction needs at every state.
struct Ctx {
    g: Arc<SymbolicGame>,
    env: Arc<EnvSolution>,
    ops: Ops,
    rho_e: Bdd,
    rho_s: Bdd,
    lose_next: Bdd,
    env_vars: Vec<VarId>,
    sys_vars: Vec<VarId>,
    abs_vars: Vec<VarId>,
    /// `EnvLevel::target(i, j, k)` of level `m`, by `(m, i, j, k)`.
    targets: HashMap<(usize, usize, usize, usize), Bdd>,
}

/// Where a position stands in the certificate.
#[derive(Clone, Copy)]
struct Rank {
    level: usize,
    goal: usize,
    /// The least `n` with the position in `layers[goal][assumption][n]` (at least 1).
    layer: usize,
}

/// The counterstrategy, computed state by state on demand: a state is listed when it is first
/// reached and expanded (its input, moves and outcomes) when it is visited. What a state
/// holds does not depend on the order of visits, so a walk through a task too large to
/// extract whole (a continuous model) shows the same states [`Explorer::expand_all`] lists.
///
/// Initial states: every initial position not in `Win` (robotics rule), or for slugs' rule
/// every valuation allowed by env init ∧ sys init whose input valuation has no winning output
/// (all its outputs allowed by sys init). All start with goal indices 0.
///
/// At a state with position `v`, level `m`, blocked goal `i`, assumption `j` and layer `n`
/// (`v ∈ L^n \ L^{n-1}` of `layers[i][j]`), the input is the first (in value order) legal `x'`
/// of the first of: a deadlock input; an input forcing `T_{i,j}(L^k)` for `k = 0, 1, …, n-1`
/// (the lowest layer reachable in one step, the environment's analogue of the controller's
/// rings). Outcomes in `T_{i,j}(L^{n-1})` of safe commands are followed. A successor keeps `i`
/// while it is in `W2_i` of its own level (always, when the level did not drop) and otherwise
/// takes the least goal blocked there; `j` advances when the transition fulfils `Je_j`.
pub struct Explorer {
    ctx: Ctx,
    strategy: CounterStrategy,
    index: HashMap<(Vec<u32>, usize, usize), usize>,
    state_budget: usize,
}

impl Explorer {
    /// Lists the initial states (none expanded yet).
    ///
    /// # Errors
    /// Realizable, no initial position, the state budget, or the node budget.
    pub fn new(
        g: Arc<SymbolicGame>,
        env: Arc<EnvSolution>,
        state_budget: usize,
    ) -> Result<Explorer, CounterError> {
        let ops = Ops {
            what: "the counterstrategy",
            ..g.ops.clone()
        };
        let owned = |o: Owner| -> Vec<VarId> {
            (0..g.enc.vars.len())
                .filter(|&i| g.enc.vars[i].owner == o)
                .collect()
        };
        let (initial, unstartable_inputs) = initial_positions(&g, &env)?;
        let ctx = Ctx {
            rho_e: g.rho_e()?,
            rho_s: g.rho_s()?,
            lose_next: g.enc.prime(&env.lose),
            ops,
            env_vars: owned(Owner::Env),
            sys_vars: owned(Owner::Sys),
            abs_vars: owned(Owner::Abstraction),
            targets: HashMap::new(),
            g,
            env,
        };
        let mut explorer = Explorer {
            strategy: CounterStrategy {
                input_vars: ctx.env_vars.clone(),
                command_vars: ctx.sys_vars.clone(),
                config_vars: ctx.abs_vars.clone(),
                states: Vec::new(),
                unstartable_inputs,
            },
            ctx,
            index: HashMap::new(),
            state_budget,
        };
        for values in initial {
            let rank = explorer.ctx.rank(&values, 0, 0)?;
            explorer.intern(values, rank, 0, true)?;
        }
        Ok(explorer)
    }

    /// Expands every state reachable from the initial ones, breadth first. On the state
    /// budget the explorer stays usable: what was expanded stays, and a larger budget
    /// ([`Explorer::set_state_budget`]) lets a walk go on.
    ///
    /// # Errors
    /// As [`Explorer::expand`].
    pub fn expand_all(&mut self) -> Result<(), CounterError> {
        let mut next = 0;
        while next < self.strategy.states.len() {
            self.expand(next)?;
            next += 1;
        }
        Ok(())
    }

    /// Allows up to `states` listed states from now on.
    pub fn set_state_budget(&mut self, states: usize) {
        self.state_budget = states;
    }

    /// The game the counterstrategy plays.
    pub fn game(&self) -> Arc<SymbolicGame> {
        Arc::clone(&self.ctx.g)
    }

    /// The counterstrategy as listed (complete after [`Explorer::expand_all`]).
    pub fn into_strategy(self) -> CounterStrategy {
        self.strategy
    }

    /// The states listed so far (expanded or not).
    pub fn strategy(&self) -> &CounterStrategy {
        &self.strategy
    }

    /// Expands state `id` (once; later calls return it as it is) and lists its successors.
    ///
    /// # Errors
    /// The state budget, the node budget, or an inconsistency (a bug).
    pub fn expand(&mut self, id: usize) -> Result<&CounterState, CounterError> {
        if self.strategy.states[id].expanded {
            return Ok(&self.strategy.states[id]);
        }
        let n_env = self.ctx.g.env_live.len();
        let state = &self.strategy.states[id];
        let (values, j) = (state.values.clone(), state.pursued_assumption);
        // The rank the state was listed with (it depends on the position, goal and
        // assumption only).
        let rank = Rank {
            level: state.level,
            goal: state.blocked_goal,
            layer: state.layer,
        };
        let step = self.ctx.step(&values, rank, j)?;
        let mut moves = Vec::with_capacity(step.moves.len());
        for (command, outcomes) in step.moves {
            let breaks_safety = outcomes.iter().any(|o| matches!(o, Pending::Breaks(_)));
            let mut done = Vec::with_capacity(outcomes.len());
            for o in outcomes {
                let (config, kind) = match o {
                    Pending::Breaks(c) => (c, OutcomeKind::BreaksSafety),
                    Pending::Avoided(c) => (c, OutcomeKind::Avoided),
                    Pending::Follow {
                        config,
                        next,
                        fulfils,
                    } => {
                        let j2 = if fulfils { (j + 1) % n_env } else { j };
                        let r2 = self.ctx.rank(&next, rank.goal, j2)?;
                        let s = self.intern(next, r2, j2, false)?;
                        (config, OutcomeKind::Successor(s))
                    }
                };
                done.push(Outcome { config, kind });
            }
            moves.push(CounterMove {
                command,
                breaks_safety,
                outcomes: done,
            });
        }
        let s = &mut self.strategy.states[id];
        s.input = step.input;
        s.deadlock = step.deadlock;
        s.moves = moves;
        s.winning_inputs = step.winning_inputs;
        s.cut = step.cut;
        s.expanded = true;
        Ok(&self.strategy.states[id])
    }

    fn intern(
        &mut self,
        values: Vec<u32>,
        rank: Rank,
        assumption: usize,
        initial: bool,
    ) -> Result<usize, CounterError> {
        let key = (values, rank.goal, assumption);
        if let Some(&id) = self.index.get(&key) {
            return Ok(id);
        }
        let states = &mut self.strategy.states;
        let id = states.len();
        if id >= self.state_budget {
            return Err(CounterError::StateBudget(self.state_budget));
        }
        states.push(CounterState {
            id,
            values: key.0.clone(),
            initial,
            blocked_goal: rank.goal,
            pursued_assumption: assumption,
            level: rank.level,
            layer: rank.layer,
            input: vec![],
            deadlock: false,
            moves: vec![],
            winning_inputs: None,
            cut: false,
            expanded: false,
        });
        self.index.insert(key, id);
        Ok(id)
    }
}

/// An outcome before its successor state is known.
enum Pending {
    Breaks(Vec<u32>),
    Avoided(Vec<u32>),
    Follow {
        config: Vec<u32>,
        next: Vec<u32>,
        /// The transition fulfils the pursued assumption `Je_j`.
        fulfils: bool,
    },
}

/// The environment's move at one state.
struct Step {
    input: Vec<u32>,
    deadlock: bool,
    moves: Vec<(Vec<u32>, Vec<Pending>)>,
    winning_inputs: Option<Vec<Vec<u32>>>,
    cut: bool,
}

/// The game's relations with the current position fixed.
struct Here {
    rho_e: Bdd,
    rho_s: Bdd,
    /// `avail(y, u')`, `∃y'. δa ∧ ¬ρs`, `δa(y, u', y')` (robot tasks).
    motion: Option<(Bdd, Bdd, Bdd)>,
}

impl Ctx {
    /// The rank of a position, keeping `goal` if the position is in its `W2` at its level.
    fn rank(&self, values: &[u32], goal: usize, assumption: usize) -> Result<Rank, CounterError> {
        let here = point(&self.g.enc, values, None);
        let level = self.env.level_of(&here).ok_or_else(|| {
            CounterError::Inconsistent(format!("position {values:?} is not losing"))
        })?;
        let l = &self.env.levels[level];
        let goal = if l.blocking[goal].eval_in(&here) {
            goal
        } else {
            l.blocking
                .iter()
                .position(|b| b.eval_in(&here))
                .ok_or_else(|| {
                    CounterError::Inconsistent(format!("position {values:?} blocks no goal"))
                })?
        };
        let layer = l.layers[goal][assumption]
            .iter()
            .position(|s| s.eval_in(&here))
            .filter(|&n| n >= 1)
            .ok_or_else(|| {
                CounterError::Inconsistent(format!("position {values:?} is in no layer"))
            })?;
        Ok(Rank { level, goal, layer })
    }

    fn target(&mut self, rank: Rank, j: usize, k: usize) -> Result<Bdd, GameError> {
        let key = (rank.level, rank.goal, j, k);
        if let Some(t) = self.targets.get(&key) {
            return Ok(t.clone());
        }
        let t = self.env.levels[rank.level].target(&self.g, rank.goal, j, k)?;
        self.targets.insert(key, t.clone());
        Ok(t)
    }

    /// `∀u'. avail → ∃y' ∈ δa. ¬ρs ∨ t` (slugs: `∀u'. ρs → t`) at the fixed position: the
    /// inputs after which the environment can answer every command inside `t`.
    fn forces(&self, here: &Here, t: &Bdd) -> Result<Bdd, GameError> {
        let (ops, g) = (&self.ops, &*self.g);
        match &here.motion {
            Some((avail, can_break, delta)) => {
                let reach = ops.and_exists(delta, t, &g.y_next)?;
                let bad = ops.or(can_break, &reach)?;
                ops.imp_for_all(avail, &bad, &g.u_next)
            }
            None => ops.imp_for_all(&here.rho_s, t, &g.u_next),
        }
    }

    fn step(&mut self, values: &[u32], rank: Rank, j: usize) -> Result<Step, CounterError> {
        let game = Arc::clone(&self.g);
        let g = &*game;
        let enc = &g.enc;
        let ops = self.ops.clone();
        let here = Here {
            rho_e: restrict_current(enc, &self.rho_e, values),
            rho_s: restrict_current(enc, &self.rho_s, values),
            motion: g.motion.as_ref().map(|m| {
                (
                    restrict_current(enc, &m.avail, values),
                    restrict_current(enc, &m.can_break, values),
                    restrict_current(enc, &m.delta, values),
                )
            }),
        };
        let stuck = match &here.motion {
            Some((avail, can_break, _)) => ops.imp_for_all(avail, can_break, &g.u_next)?,
            None => ops.for_all(&here.rho_s.not(), &g.u_next)?,
        };
        let deadlocks = ops.and(&here.rho_e, &stuck)?;
        let mut choice = first(&deadlocks, &g.x_next).map(|x| (x, true));
        for k in 0..rank.layer {
            if choice.is_some() {
                break;
            }
            let t = restrict_current(enc, &self.target(rank, j, k)?, values);
            let forced = ops.and(&here.rho_e, &self.forces(&here, &t)?)?;
            choice = first(&forced, &g.x_next).map(|x| (x, false));
        }
        let Some((x_row, deadlock)) = choice else {
            return Err(CounterError::Inconsistent(format!(
                "no input forces the environment's target at {values:?}"
            )));
        };

        let lose_next = self.lose_next.clone();
        let winning = ops.and(&here.rho_e, &self.forces(&here, &lose_next)?)?;
        let cut = !ops.and_not(&here.rho_e, &winning)?.is_false();
        let rows = assignments(&winning, &g.x_next, WINNING_INPUTS_LIMIT + 1);
        let winning_inputs = (rows.len() <= WINNING_INPUTS_LIMIT).then(|| {
            rows.iter()
                .map(|r| decode_vars(enc, &self.env_vars, r))
                .collect()
        });

        let mut next = values.to_vec();
        split_into(&mut next, &self.env_vars, enc, &x_row);
        let fix_x = fix(&g.x_next, &x_row);
        let level = &self.env.levels[rank.level];
        let (i, k) = (rank.goal, rank.layer - 1);
        let follows = |step_point: &biodivine_lib_bdd::BddValuation, to: &[u32]| -> bool {
            let there = point(enc, to, None);
            (!g.sys_live[i].eval_in(step_point) || level.lower.eval_in(&there))
                && level.blocking[i].eval_in(&there)
                && (g.env_live[j].eval_in(step_point) || level.layers[i][j][k].eval_in(&there))
        };
        let mut moves = Vec::new();
        match &here.motion {
            Some((avail, _, delta)) => {
                for u_row in assignments(avail, &g.u_next, usize::MAX) {
                    let mut with_u = next.clone();
                    split_into(&mut with_u, &self.sys_vars, enc, &u_row);
                    let ys = delta.restrict(&fix(&g.u_next, &u_row));
                    let mut outcomes = Vec::new();
                    let mut broken = false;
                    let mut kept = Vec::new();
                    for y_row in assignments(&ys, &g.y_next, usize::MAX) {
                        let mut to = with_u.clone();
                        split_into(&mut to, &self.abs_vars, enc, &y_row);
                        let p = point(enc, values, Some(&to));
                        let safe = self.rho_s.eval_in(&p);
                        broken |= !safe;
                        kept.push((decode_vars(enc, &self.abs_vars, &y_row), to, p, safe));
                    }
                    for (config, to, p, safe) in kept {
                        outcomes.push(if broken {
                            if safe {
                                Pending::Avoided(config)
                            } else {
                                Pending::Breaks(config)
                            }
                        } else if follows(&p, &to) {
                            Pending::Follow {
                                config,
                                fulfils: g.env_live[j].eval_in(&p),
                                next: to,
                            }
                        } else {
                            Pending::Avoided(config)
                        });
                    }
                    if !broken && !outcomes.iter().any(|o| matches!(o, Pending::Follow { .. })) {
                        return Err(CounterError::Inconsistent(format!(
                            "a safe command at {values:?} has no outcome in the target"
                        )));
                    }
                    moves.push((decode_vars(enc, &self.sys_vars, &u_row), outcomes));
                }
            }
            None => {
                let allowed = here.rho_s.restrict(&fix_x);
                for u_row in assignments(&allowed, &g.u_next, usize::MAX) {
                    let mut to = next.clone();
                    split_into(&mut to, &self.sys_vars, enc, &u_row);
                    let p = point(enc, values, Some(&to));
                    if !follows(&p, &to) {
                        return Err(CounterError::Inconsistent(format!(
                            "an output allowed at {values:?} leaves the target"
                        )));
                    }
                    let outcome = Pending::Follow {
                        config: vec![],
                        fulfils: g.env_live[j].eval_in(&p),
                        next: to,
                    };
                    moves.push((decode_vars(enc, &self.sys_vars, &u_row), vec![outcome]));
                }
            }
        }
        Ok(Step {
            input: decode_vars(enc, &self.env_vars, &x_row),
            deadlock,
            moves,
            winning_inputs,
            cut,
        })
    }
}

/// The first assignment of `bits` in `set` (in value order), if any.
fn first(set: &Bdd, bits: &[BddVariable]) -> Option<Vec<bool>> {
    if set.is_false() {
        return None;
    }
    assignments(set, bits, 1).into_iter().next()
}

fn fix(bits: &[BddVariable], row: &[bool]) -> Vec<(BddVariable, bool)> {
    bits.iter().copied().zip(row.iter().copied()).collect()
}

/// Writes the values of the variables `which` (bits concatenated in variable order) into `values`.
fn split_into(values: &mut [u32], which: &[usize], enc: &Encoding, row: &[bool]) {
    let mut offset = 0;
    for &v in which {
        let n = enc.vars[v].next.len();
        values[v] = decode(&row[offset..offset + n]);
        offset += n;
    }
}

/// The values of the variables `which` from their concatenated bits.
fn decode_vars(enc: &Encoding, which: &[usize], row: &[bool]) -> Vec<u32> {
    let mut offset = 0;
    which
        .iter()
        .map(|&v| {
            let n = enc.vars[v].next.len();
            let value = decode(&row[offset..offset + n]);
            offset += n;
            value
        })
        .collect()
}

/// The losing initial positions (see [`Explorer`]) and the number of unstartable inputs.
fn initial_positions(
    g: &SymbolicGame,
    env: &EnvSolution,
) -> Result<(Vec<Vec<u32>>, usize), CounterError> {
    let ops = &g.ops;
    let (start, unstartable) = match g.init_rule {
        InitRule::Robotics => {
            if g.init.is_false() {
                return Err(CounterError::NoInitialPositions);
            }
            (ops.and(&g.init, &env.lose)?, 0.0)
        }
        InitRule::Slugs => {
            let non_inputs: Vec<_> = g
                .enc
                .current_bits()
                .iter()
                .copied()
                .filter(|b| !g.x_current.contains(b))
                .collect();
            let inputs_ok = ops.exists(&ops.and(&g.env_init, &g.valid)?, &non_inputs)?;
            let winning = ops.and_not(&g.init, &env.lose)?;
            let good = ops.exists(&winning, &non_inputs)?;
            let losing = ops.and_not(&inputs_ok, &good)?;
            let startable = ops.exists(&g.init, &non_inputs)?;
            let n = g.x_current.len();
            let unstartable = g.count_over(&ops.and_not(&losing, &startable)?, n);
            (ops.and(&g.init, &losing)?, unstartable)
        }
    };
    if start.is_false() && unstartable == 0.0 {
        return Err(CounterError::Realizable);
    }
    let bits: Vec<_> = g.enc.current_bits().to_vec();
    let all: Vec<usize> = (0..g.enc.vars.len()).collect();
    let rows = assignments(&start, &bits, usize::MAX);
    let out = rows
        .iter()
        .map(|row| decode_vars_current(&g.enc, &all, row))
        .collect();
    // A count of input valuations: small, integral.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    Ok((out, unstartable as usize))
}

/// Like [`decode_vars`], for a row over current-state bits.
fn decode_vars_current(enc: &Encoding, which: &[usize], row: &[bool]) -> Vec<u32> {
    let mut offset = 0;
    which
        .iter()
        .map(|&v| {
            let n = enc.vars[v].current.len();
            let value = decode(&row[offset..offset + n]);
            offset += n;
            value
        })
        .collect()
}

/// The JSON document for a counterstrategy of `game`, labelled with the task's names if any
/// (inputs, command, cell and regions, as the controller's JSON; slugs files: every variable).
pub fn to_json(game: &Game, task: Option<&(Task, Layout)>, cs: &CounterStrategy) -> Value {
    let input_labels = |input: &[u32]| -> Value {
        let map: serde_json::Map<String, Value> = cs
            .input_vars
            .iter()
            .zip(input)
            .map(|(&v, &x)| (game.variables[v].name.clone(), Value::Bool(x == 1)))
            .collect();
        Value::Object(map)
    };
    let command_label = |command: &[u32]| -> Value {
        match task {
            Some((task, layout)) => {
                json_labels::command_name(task, layout, command.first().copied())
            }
            None => {
                let map: serde_json::Map<String, Value> = cs
                    .command_vars
                    .iter()
                    .zip(command)
                    .map(|(&v, &x)| (game.variables[v].name.clone(), Value::Bool(x == 1)))
                    .collect();
                Value::Object(map)
            }
        }
    };
    let states: Vec<Value> = cs
        .states
        .iter()
        .map(|s| {
            let labels = json_labels::position_labels(game, task, &s.values);
            let moves: Vec<Value> = s
                .moves
                .iter()
                .map(|m| {
                    let outcomes: Vec<Value> = m
                        .outcomes
                        .iter()
                        .map(|o| {
                            let mut out = serde_json::Map::new();
                            if let (Some((task, layout)), Some(&cell)) = (task, o.config.first()) {
                                json_labels::cell_labels(task, layout, cell, &mut out);
                            }
                            let (kind, successor) = match o.kind {
                                OutcomeKind::Successor(t) => ("successor", json!(t)),
                                OutcomeKind::BreaksSafety => ("breaks_safety", Value::Null),
                                OutcomeKind::Avoided => ("avoided", Value::Null),
                            };
                            out.insert("kind".into(), json!(kind));
                            out.insert("successor".into(), successor);
                            Value::Object(out)
                        })
                        .collect();
                    json!({
                        "command": command_label(&m.command),
                        "breaks_safety": m.breaks_safety,
                        "outcomes": outcomes,
                    })
                })
                .collect();
            let winning_inputs = s.winning_inputs.as_ref().map_or(Value::Null, |list| {
                Value::Array(list.iter().map(|x| input_labels(x)).collect())
            });
            json!({
                "id": s.id,
                "initial": s.initial,
                "blocked_goal": s.blocked_goal,
                "pursued_assumption": s.pursued_assumption,
                "level": s.level,
                "labels": labels,
                "values": s.values,
                "input": input_labels(&s.input),
                "deadlock": s.deadlock,
                "cut": s.cut,
                "winning_inputs": winning_inputs,
                "moves": moves,
                "successors": s.successors(),
            })
        })
        .collect();
    let variables: Vec<Value> = game
        .variables
        .iter()
        .map(|v| json!({"name": v.name, "domain": v.domain}))
        .collect();
    json!({
        "variables": variables,
        "states": states,
        "unstartable_inputs": cs.unstartable_inputs,
    })
}
