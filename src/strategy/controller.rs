//! The robot's controller as an explicit graph, read off the last pass of the GR(1) fixpoint
//! (the paper's Section 5: rank `i` is the system goal pursued; the rings `Y_i^r` and the sets
//! `X_{i,r,j}` say which move makes progress).

use crate::game::ops::Ops;
use crate::game::{GameError, Solution, SymbolicGame};
use crate::logic::{InitRule, Owner};
use crate::strategy::valuations::{self, assignments, decode};
use biodivine_lib_bdd::Bdd;
use std::collections::HashMap;

/// One controller state: a position and the goal being pursued.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct ControllerState {
    pub id: usize,
    /// Index of the system liveness guarantee being pursued.
    pub rank: usize,
    /// Current value of every game variable, in [`crate::logic::Game::variables`] order.
    pub values: Vec<u32>,
    pub initial: bool,
    pub successors: Vec<usize>,
}

/// An explicit controller.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Controller {
    pub states: Vec<ControllerState>,
}

/// Why no controller was produced.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ControllerError {
    #[error(transparent)]
    Game(#[from] GameError),
    #[error(
        "the controller has more than {0} states; raise --state-budget or use the symbolic strategy"
    )]
    StateBudget(usize),
    #[error("the specification is unrealizable: there is no controller")]
    Unrealizable,
}

/// Builds the explicit controller reachable from the initial positions.
///
/// At a state `(v, i)` in ring `r` (least `r` with `v ∈ Y_i^r`) and least `j` with
/// `v ∈ X_{i,r,j}`, for every legal input `x'` the controller takes the first command `u'`
/// (in variable-value order) with `avail ∧ ∀y' ∈ δa. ρs ∧ ((Js_i ∧ Z') ∨ Y_i^{r-1}' ∨
/// (¬Je_j ∧ X_{i,r,j}'))`; every abstraction successor becomes a successor state, whose rank
/// moves to `i+1` when the transition fulfils `Js_i` into `Z`.
///
/// # Errors
/// Unrealizable, the state budget, or the node budget.
pub fn extract(
    g: &SymbolicGame,
    sol: &Solution,
    state_budget: usize,
) -> Result<Controller, ControllerError> {
    let enc = &g.enc;
    let ops = Ops {
        what: "the controller",
        ..g.ops.clone()
    };
    let n_goals = g.sys_live.len();
    let z_next = enc.prime(&sol.win);
    let primed_rings: Vec<Vec<Bdd>> = sol
        .rings
        .iter()
        .map(|rs| rs.iter().map(|r| enc.prime(r)).collect())
        .collect();
    let env_vars: Vec<usize> = (0..enc.vars.len())
        .filter(|&i| enc.vars[i].owner == Owner::Env)
        .collect();
    let sys_vars: Vec<usize> = (0..enc.vars.len())
        .filter(|&i| enc.vars[i].owner == Owner::Sys)
        .collect();
    let abs_vars: Vec<usize> = (0..enc.vars.len())
        .filter(|&i| enc.vars[i].owner == Owner::Abstraction)
        .collect();
    let x_bits = g.x_next.clone();
    let u_bits = g.u_next.clone();
    let y_bits = g.y_next.clone();

    let rho_e = g.rho_e()?;
    let rho_s = g.rho_s()?;
    let initial = initial_states(g, sol)?;
    if initial.is_empty() && !g.init.is_false() {
        return Err(ControllerError::Unrealizable);
    }
    let mut states: Vec<ControllerState> = Vec::new();
    let mut index: HashMap<(Vec<u32>, usize), usize> = HashMap::new();
    let mut queue = std::collections::VecDeque::new();
    for values in initial {
        let id = states.len();
        index.insert((values.clone(), 0), id);
        states.push(ControllerState {
            id,
            rank: 0,
            values: values.clone(),
            initial: true,
            successors: vec![],
        });
        queue.push_back(id);
    }
    while let Some(id) = queue.pop_front() {
        let (values, rank) = (states[id].values.clone(), states[id].rank);
        let here = valuations::point(enc, &values, None);
        let ring = sol.rings[rank].iter().position(|r| r.eval_in(&here));
        let Some(ring) = ring else {
            return Err(ControllerError::Unrealizable);
        };
        let j = sol.xs[rank][ring]
            .iter()
            .position(|x| x.eval_in(&here))
            .unwrap_or(0);
        let lower = if ring == 0 {
            enc.set.mk_false()
        } else {
            primed_rings[rank][ring - 1].clone()
        };
        let stay = ops.and_not(&enc.prime(&sol.xs[rank][ring][j]), &g.env_live[j])?;
        let goal = ops.and(&g.sys_live[rank], &z_next)?;
        let target = ops.or(&ops.or(&goal, &lower)?, &stay)?;
        let target_here = valuations::restrict_current(enc, &target, &values);
        let rho_e_here = valuations::restrict_current(enc, &rho_e, &values);
        let mut successors = Vec::new();
        for x_row in assignments(&rho_e_here, &x_bits, usize::MAX) {
            let mut next = values.clone();
            split_into(&mut next, &env_vars, enc, &x_row);
            let fix_x: Vec<_> = x_bits.iter().copied().zip(x_row.iter().copied()).collect();
            let options = match &g.motion {
                Some(m) => {
                    let safe =
                        valuations::restrict_current(enc, &m.avail_safe, &values).restrict(&fix_x);
                    let delta_here = valuations::restrict_current(enc, &m.delta, &values);
                    let t = target_here.restrict(&fix_x);
                    ops.and(&safe, &ops.imp_for_all(&delta_here, &t, &y_bits)?)?
                }
                None => {
                    let rs = valuations::restrict_current(enc, &rho_s, &values).restrict(&fix_x);
                    ops.and(&rs, &target_here.restrict(&fix_x))?
                }
            };
            let Some(u_row) = assignments(&options.exists(&y_bits), &u_bits, 1)
                .into_iter()
                .next()
            else {
                return Err(ControllerError::Unrealizable);
            };
            split_into(&mut next, &sys_vars, enc, &u_row);
            let fix_u: Vec<_> = u_bits.iter().copied().zip(u_row.iter().copied()).collect();
            let y_rows = match &g.motion {
                Some(m) => {
                    let d = valuations::restrict_current(enc, &m.delta, &values).restrict(&fix_u);
                    assignments(&d, &y_bits, usize::MAX)
                }
                None => vec![vec![]],
            };
            for y_row in y_rows {
                let mut succ = next.clone();
                split_into(&mut succ, &abs_vars, enc, &y_row);
                let step = valuations::point(enc, &values, Some(&succ));
                let reached = g.sys_live[rank].eval_in(&step) && z_next.eval_in(&step);
                let new_rank = if reached { (rank + 1) % n_goals } else { rank };
                let key = (succ.clone(), new_rank);
                let sid = match index.get(&key) {
                    Some(&s) => s,
                    None => {
                        let s = states.len();
                        if s >= state_budget {
                            return Err(ControllerError::StateBudget(state_budget));
                        }
                        index.insert(key, s);
                        states.push(ControllerState {
                            id: s,
                            rank: new_rank,
                            values: succ,
                            initial: false,
                            successors: vec![],
                        });
                        queue.push_back(s);
                        s
                    }
                };
                if !successors.contains(&sid) {
                    successors.push(sid);
                }
            }
        }
        successors.sort_unstable();
        states[id].successors = successors;
    }
    Ok(Controller { states })
}

/// Writes the values of the variables `which` (bits concatenated in variable order) into `values`.
fn split_into(
    values: &mut [u32],
    which: &[usize],
    enc: &crate::game::encoding::Encoding,
    row: &[bool],
) {
    let mut offset = 0;
    for &v in which {
        let n = enc.vars[v].next.len();
        values[v] = decode(&row[offset..offset + n]);
        offset += n;
    }
}

/// The initial controller states: every initial position (robotics rule), or for slugs' rule
/// every winning initial valuation (as slugs' `--explicitStrategy` lists them).
fn initial_states(g: &SymbolicGame, sol: &Solution) -> Result<Vec<Vec<u32>>, GameError> {
    let start = match g.init_rule {
        InitRule::Robotics => g.init.clone(),
        InitRule::Slugs => g.ops.and(&g.init, &sol.win)?,
    };
    let bits: Vec<_> = g.enc.current_bits().to_vec();
    let rows = assignments(&start, &bits, usize::MAX);
    let mut out = Vec::with_capacity(rows.len());
    for row in rows {
        let mut values = vec![0u32; g.enc.vars.len()];
        let mut offset = 0;
        for (i, v) in g.enc.vars.iter().enumerate() {
            let n = v.current.len();
            values[i] = decode(&row[offset..offset + n]);
            offset += n;
        }
        out.push(values);
    }
    Ok(out)
}
