//! The referee's explicit-state GR(1) solver: positions enumerated one by one, moves listed
//! explicitly, and the two fixpoints of docs/SEMANTICS.md (§4, §8) iterated over
//! plain boolean vectors. Deliberately naive: it shares no code or idea of encoding with the
//! BDD engine.

use std::collections::HashMap;

use super::formula::{Cmd, State, goal_bits, holds_all};
use super::generator::Task;

/// The referee's answer for one task.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Verdict {
    pub realizable: bool,
    /// Realizable and some initial position is outside the environment's `Force` set.
    pub vacuous: bool,
    pub initial: usize,
    pub winning_initial: usize,
    /// Positions reachable from the initial ones.
    pub positions: usize,
}

/// The cells a command can lead to from cell `k`, or `None` if it is not available there
/// (not a robot command, forbidden by `[robot.moves]`, or some successor off the map or on an
/// obstacle). A move slips by up to `slip` extra cells; `stay` never slips.
pub fn successors(task: &Task, k: usize, c: Cmd) -> Option<Vec<usize>> {
    if !task.commands.contains(&c) {
        return None;
    }
    if let Some(allowed) = task.moves.get(&k)
        && !allowed.contains(&c)
    {
        return None;
    }
    if c == Cmd::Stay {
        return Some(vec![k]);
    }
    let (dr, dc) = c.delta();
    let (rows, cols) = (task.rows() as i64, task.cols() as i64);
    let (r, col) = ((k / task.cols()) as i64, (k % task.cols()) as i64);
    let mut out = Vec::new();
    for step in 1..=1 + i64::from(task.slip) {
        let (r2, c2) = (r + dr * step, col + dc * step);
        if !(0..rows).contains(&r2) || !(0..cols).contains(&c2) {
            return None;
        }
        let k2 = (r2 * cols + c2) as usize;
        if !task.is_free(k2) {
            return None;
        }
        out.push(k2);
    }
    Some(out)
}

/// One abstraction outcome `y'` of a system move.
#[derive(Clone, Copy, Debug)]
struct Succ {
    /// Index of `v' = (x', u', y')`; meaningless when `!safe`.
    next: usize,
    /// `ρs(v, x', u', y')`.
    safe: bool,
    /// Bit `i`: system goal `i` holds on the transition.
    js: u32,
    /// Bit `j`: environment assumption `j` holds on the transition.
    je: u32,
}

/// `moves[v][legal x'][available u'][y']`.
struct Game {
    moves: Vec<Vec<Vec<Vec<Succ>>>>,
    initial: Vec<usize>,
    n_js: usize,
    n_je: usize,
}

fn build(task: &Task) -> Game {
    task.validate();
    let valuations = 1u32 << task.inputs.len();
    let free = task.free_cells();
    let available: Vec<Vec<(Cmd, Vec<usize>)>> = (0..task.cells())
        .map(|k| {
            Cmd::ALL
                .into_iter()
                .filter_map(|c| successors(task, k, c).map(|s| (c, s)))
                .collect()
        })
        .collect();
    let state = |inputs: u32, cmd: Option<Cmd>, cell: usize| State {
        inputs,
        regions: task.region_mask(cell),
        cmd,
        cell,
    };

    let mut states: Vec<State> = Vec::new();
    let mut index: HashMap<(u32, Option<Cmd>, usize), usize> = HashMap::new();
    let mut intern = |s: State, states: &mut Vec<State>| -> usize {
        *index.entry((s.inputs, s.cmd, s.cell)).or_insert_with(|| {
            states.push(s);
            states.len() - 1
        })
    };
    let mut initial = Vec::new();
    for x in 0..valuations {
        for &y in &free {
            let s = state(x, None, y);
            if holds_all(&task.env.init, &s, &s) && holds_all(&task.sys.init, &s, &s) {
                initial.push(intern(s, &mut states));
            }
        }
    }

    let mut moves = Vec::new();
    let mut v = 0;
    while v < states.len() {
        let cur = states[v];
        let mut env_moves = Vec::new();
        for x2 in 0..valuations {
            // Env safety primes only inputs (validated), so the rest of `v'` is never read.
            let env_next = State {
                inputs: x2,
                regions: 0,
                cmd: None,
                cell: usize::MAX,
            };
            if !holds_all(&task.env.safety, &cur, &env_next) {
                continue;
            }
            let mut sys_moves = Vec::new();
            for (u2, ys) in &available[cur.cell] {
                let mut succs = Vec::new();
                for &y2 in ys {
                    let nxt = state(x2, Some(*u2), y2);
                    let safe = holds_all(&task.sys.safety, &cur, &nxt);
                    succs.push(Succ {
                        next: if safe {
                            intern(nxt, &mut states)
                        } else {
                            usize::MAX
                        },
                        safe,
                        js: goal_bits(&task.sys.liveness, &cur, &nxt),
                        je: goal_bits(&task.env.liveness, &cur, &nxt),
                    });
                }
                sys_moves.push(succs);
            }
            env_moves.push(sys_moves);
        }
        moves.push(env_moves);
        v += 1;
    }
    Game {
        moves,
        initial,
        n_js: task.sys.liveness.len().max(1),
        n_je: task.env.liveness.len().max(1),
    }
}

impl Game {
    /// `CPre(T)` at every position: for every legal `x'` some available `u'` all of whose
    /// outcomes keep `ρs` and satisfy `T`.
    fn cpre(&self, target: &dyn Fn(&Succ) -> bool) -> Vec<bool> {
        self.moves
            .iter()
            .map(|env| {
                env.iter()
                    .all(|sys| sys.iter().any(|ys| ys.iter().all(|s| s.safe && target(s))))
            })
            .collect()
    }

    /// `Pre^c(T)`: some legal `x'` such that every available `u'` has an outcome breaking
    /// `ρs` or satisfying `T`.
    fn pre_c(&self, target: &dyn Fn(&Succ) -> bool) -> Vec<bool> {
        self.moves
            .iter()
            .map(|env| {
                env.iter()
                    .any(|sys| sys.iter().all(|ys| ys.iter().any(|s| !s.safe || target(s))))
            })
            .collect()
    }

    /// `νZ. ∧i μY. ∨j νX. CPre((Js_i ∧ Z') ∨ Y' ∨ (¬Je_j ∧ X'))`.
    fn win(&self) -> Vec<bool> {
        let n = self.moves.len();
        let mut z = vec![true; n];
        loop {
            let mut z_new = vec![true; n];
            for i in 0..self.n_js {
                let mut y = vec![false; n];
                loop {
                    let mut y_new = vec![false; n];
                    for j in 0..self.n_je {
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
                    assert!(
                        y.iter().zip(&y_new).all(|(a, b)| !a || *b),
                        "μY not monotone"
                    );
                    if y_new == y {
                        break;
                    }
                    y = y_new;
                }
                for (a, b) in z_new.iter_mut().zip(&y) {
                    *a &= *b;
                }
            }
            assert!(
                z.iter().zip(&z_new).all(|(a, b)| *a || !b),
                "νZ not monotone"
            );
            if z_new == z {
                return z;
            }
            z = z_new;
        }
    }

    /// `νZ. ∧j μY. Pre^c((Je_j ∧ Z') ∨ Y')`: where the environment can keep its assumptions.
    fn force(&self) -> Vec<bool> {
        let n = self.moves.len();
        let mut z = vec![true; n];
        loop {
            let mut z_new = vec![true; n];
            for j in 0..self.n_je {
                let mut y = vec![false; n];
                loop {
                    let y_new = self.pre_c(&|s| (s.je >> j & 1 == 1 && z[s.next]) || y[s.next]);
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
}

// The cooperative game is read by the diagnosis tests only.
#[allow(dead_code)]
impl Game {
    /// The joint predecessor: some legal `x'` and some available `u'` all of whose outcomes
    /// keep `ρs` and satisfy `T` (the two players choose together; the abstraction does not).
    fn pre_together(&self, target: &dyn Fn(&Succ) -> bool) -> Vec<bool> {
        self.moves
            .iter()
            .map(|env| {
                env.iter()
                    .any(|sys| sys.iter().any(|ys| ys.iter().all(|s| s.safe && target(s))))
            })
            .collect()
    }

    /// Generalized Büchi for the two players together against the abstraction: every
    /// environment and every system goal recurs, `νZ. ∧k μY. Pre_together((G_k ∧ Z') ∨ Y')`.
    /// (Grids have no assumption about the abstraction.)
    fn together(&self) -> Vec<bool> {
        let n = self.moves.len();
        // (system goal?, index): every goal bit of both sides.
        let goals: Vec<(bool, usize)> = (0..self.n_js)
            .map(|i| (true, i))
            .chain((0..self.n_je).map(|j| (false, j)))
            .collect();
        let holds = |(system, k): (bool, usize), s: &Succ| {
            let bits = if system { s.js } else { s.je };
            bits >> k & 1 == 1
        };
        let mut z = vec![true; n];
        loop {
            let mut z_new = vec![true; n];
            for &goal in &goals {
                let mut y = vec![false; n];
                loop {
                    let y_new = self.pre_together(&|s| (holds(goal, s) && z[s.next]) || y[s.next]);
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
}

/// Whether the two players together win from every initial position (and there is one):
/// when they do not, no assumption about the environment can make the task realizable
/// without making it vacuous.
#[allow(dead_code)]
pub fn together_wins(task: &Task) -> bool {
    let game = build(task);
    let win = game.together();
    !game.initial.is_empty() && game.initial.iter().all(|&v| win[v])
}

/// For each initial position, in an order that is the same for tasks that differ only in
/// their safety and liveness sections: whether it wins the game, and whether it wins the
/// cooperative game of [`together_wins`].
#[allow(dead_code)]
pub fn initial_wins(task: &Task) -> Vec<(bool, bool)> {
    let game = build(task);
    let win = game.win();
    let together = game.together();
    game.initial
        .iter()
        .map(|&v| (win[v], together[v]))
        .collect()
}

/// Realizability (every initial position winning, and there is one) and vacuity.
pub fn solve(task: &Task) -> Verdict {
    let game = build(task);
    let win = game.win();
    let winning_initial = game.initial.iter().filter(|&&v| win[v]).count();
    let realizable = !game.initial.is_empty() && winning_initial == game.initial.len();
    let vacuous = realizable && {
        let force = game.force();
        game.initial.iter().any(|&v| !force[v])
    };
    Verdict {
        realizable,
        vacuous,
        initial: game.initial.len(),
        winning_initial,
        positions: game.moves.len(),
    }
}

#[cfg(test)]
mod tests {
    use super::super::formula::Cmd::{E, N, S, Stay, W};
    use super::super::known;
    use super::*;

    #[test]
    fn slip_and_availability() {
        let t = Task::new(
            &["....", ".#.."],
            &[("r1", "A")],
            &[N, S, E, W, Stay],
            1,
            &["sen"],
        );
        // x1 (0): E reaches x2, x3; S slips off the map; W and N leave the map.
        assert_eq!(successors(&t, 0, E), Some(vec![1, 2]));
        assert_eq!(successors(&t, 0, S), None);
        assert_eq!(successors(&t, 0, W), None);
        assert_eq!(successors(&t, 0, Stay), Some(vec![0]));
        // x3 (2): E would slip to column 4, off the map.
        assert_eq!(successors(&t, 2, E), None);
        // x7 (6): W would hit the obstacle x6.
        assert_eq!(successors(&t, 6, W), None);
        let mut t0 = t.clone();
        t0.slip = 0;
        assert_eq!(successors(&t0, 4, N), Some(vec![0]));
        assert_eq!(successors(&t0, 6, W), None);
        assert_eq!(successors(&t0, 6, E), Some(vec![7]));
        t0.moves.insert(6, vec![N]);
        assert_eq!(successors(&t0, 6, E), None);
        assert_eq!(successors(&t0, 6, N), Some(vec![2]));
        t0.commands = vec![E];
        assert_eq!(successors(&t0, 6, N), None);
        // A slip cell beyond an obstacle also blocks the move.
        let t2 = Task::new(&["..#"], &[("r1", ".")], &[E, W], 1, &["sen"]);
        assert_eq!(successors(&t2, 0, E), None);
    }

    #[test]
    fn known_answers() {
        let mut wrong = Vec::new();
        for k in known::all() {
            let v = solve(&k.task);
            if (v.realizable, v.vacuous) != (k.realizable, k.vacuous) {
                wrong.push(format!(
                    "{}: referee {v:?}, by hand ({}, {}): {}",
                    k.name, k.realizable, k.vacuous, k.why
                ));
            }
        }
        assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    }
}
