//! The referee's game over every position of a task, explicitly: each legal input, each
//! available command, each outcome, with its safety and goal bits, and the system's `Win`
//! (the same fixpoint as [`super::solver`], over all positions rather than the reachable
//! ones). The replay tests judge strategies on it.

use super::formula::{Cmd, State, goal_bits, holds_all};
use super::generator::Task;
use super::replay::env_next;
use super::solver::successors;
use std::collections::HashMap;

/// The position `(inputs, cmd, cell)` with its region bits.
pub fn position(task: &Task, inputs: u32, cmd: Option<Cmd>, cell: usize) -> State {
    State {
        inputs,
        regions: task.region_mask(cell),
        cmd,
        cell,
    }
}

/// One outcome `y'` of an available command after a legal input.
#[derive(Clone, Copy)]
pub struct Succ {
    pub next: usize,
    pub safe: bool,
    pub js: u32,
    pub je: u32,
}

/// The system's answers to one legal input: each available command with its outcomes.
pub type Answers = Vec<(Cmd, Vec<Succ>)>;

/// Every position of a task (all inputs, no command or any robot command, every free cell),
/// `moves[v] = [(x', answers)]` over the legal inputs `x'`, and `Win`.
pub struct Explicit {
    pub positions: Vec<State>,
    pub index: HashMap<(u32, Option<Cmd>, usize), usize>,
    pub moves: Vec<Vec<(u32, Answers)>>,
    pub win: Vec<bool>,
}

impl Explicit {
    pub fn new(task: &Task) -> Explicit {
        let mut positions = Vec::new();
        let mut index = HashMap::new();
        let cmds: Vec<Option<Cmd>> = std::iter::once(None)
            .chain(task.commands.iter().copied().map(Some))
            .collect();
        for x in 0..1u32 << task.inputs.len() {
            for &c in &cmds {
                for y in task.free_cells() {
                    index.insert((x, c, y), positions.len());
                    positions.push(position(task, x, c, y));
                }
            }
        }
        let moves = positions
            .iter()
            .map(|cur| {
                (0..1u32 << task.inputs.len())
                    .filter(|&x2| holds_all(&task.env.safety, cur, &env_next(x2)))
                    .map(|x2| {
                        let sys = Cmd::ALL
                            .into_iter()
                            .filter_map(|c| successors(task, cur.cell, c).map(|ys| (c, ys)))
                            .map(|(c, ys)| {
                                let outs = ys
                                    .into_iter()
                                    .map(|y2| {
                                        let nxt = position(task, x2, Some(c), y2);
                                        Succ {
                                            next: index[&(x2, Some(c), y2)],
                                            safe: holds_all(&task.sys.safety, cur, &nxt),
                                            js: goal_bits(&task.sys.liveness, cur, &nxt),
                                            je: goal_bits(&task.env.liveness, cur, &nxt),
                                        }
                                    })
                                    .collect();
                                (c, outs)
                            })
                            .collect();
                        (x2, sys)
                    })
                    .collect()
            })
            .collect();
        let mut e = Explicit {
            positions,
            index,
            moves,
            win: vec![],
        };
        e.win = e.solve(
            task.sys.liveness.len().max(1),
            task.env.liveness.len().max(1),
        );
        e
    }

    pub fn cpre(&self, target: &dyn Fn(&Succ) -> bool) -> Vec<bool> {
        self.moves
            .iter()
            .map(|env| {
                env.iter().all(|(_, sys)| {
                    sys.iter()
                        .any(|(_, ys)| ys.iter().all(|s| s.safe && target(s)))
                })
            })
            .collect()
    }

    /// `νZ. ∧i μY. ∨j νX. CPre((Js_i ∧ Z') ∨ Y' ∨ (¬Je_j ∧ X'))`, as the referee's solver.
    pub fn solve(&self, n_js: usize, n_je: usize) -> Vec<bool> {
        let n = self.moves.len();
        let mut z = vec![true; n];
        loop {
            let mut z_new = vec![true; n];
            for i in 0..n_js {
                let mut y = vec![false; n];
                loop {
                    let mut y_new = vec![false; n];
                    for j in 0..n_je {
                        let mut x = vec![true; n];
                        loop {
                            let x_new = self.cpre(&|s| {
                                (s.js >> i & 1 == 1 && z[s.next])
                                    || y[s.next]
                                    || (s.je >> j & 1 == 0 && x[s.next])
                            });
                            if x_new == x {
                                break;
                            }
                            x = x_new;
                        }
                        for (a, b) in y_new.iter_mut().zip(&x) {
                            *a |= *b;
                        }
                    }
                    if y_new == y {
                        break;
                    }
                    y = y_new;
                }
                for (a, b) in z_new.iter_mut().zip(&y) {
                    *a &= *b;
                }
            }
            if z_new == z {
                return z;
            }
            z = z_new;
        }
    }

    pub fn win_at(&self, s: &State) -> bool {
        self.win[self.index[&(s.inputs, s.cmd, s.cell)]]
    }

    pub fn initial(&self, task: &Task) -> Vec<usize> {
        (0..self.positions.len())
            .filter(|&v| {
                let s = &self.positions[v];
                s.cmd.is_none()
                    && holds_all(&task.env.init, s, s)
                    && holds_all(&task.sys.init, s, s)
            })
            .collect()
    }
}
