//! Replays the engine's counterstrategies (`specmend::check::counterstrategy_json`) against the
//! referee's own semantics (`tests/referee/`): its move computation and its formula evaluator.
//! The engine is used only through `check::load`, `check::counterstrategy_json` and (for the
//! duality check) `SymbolicGame::{solve, solve_env}`; every judgement below is the referee's.
//!
//! The referee's explicit game over every position (`referee::explicit::Explicit`) is built
//! from the referee's `successors` and `Formula::eval` and iterates the same `Win` fixpoint as
//! its solver; its count of winning initial positions is checked against
//! `referee::solver::solve`.
//!
//! For each counterstrategy of an unrealizable spec:
//! - (a) the initial states are exactly the initial positions outside `Win`, and every state's
//!   position is outside `Win`;
//! - (b) every state's input is legal under `ρe`;
//! - (c) every state lists exactly the commands available at its cell, each with exactly its
//!   abstraction outcomes; an outcome marked as breaking `ρs` does break it; a followed outcome
//!   keeps `ρs` and leads to a state at that position with the state's input; a command whose
//!   outcomes all keep `ρs` has at least one followed outcome (the environment answers every
//!   safe command). An outcome that breaks `ρs` is never followed: the system has lost. The
//!   other outcomes of a command are ones the abstraction, the environment's ally, need not
//!   take;
//! - (d) a deadlock state has no safe command after its input (and no successors); a state
//!   that is not a deadlock has one;
//! - (e) the environment wins every infinite play along the followed successors: for each
//!   environment goal `j` the graph without `Je_j` transitions is acyclic (no play can avoid
//!   `Je_j` forever), and no strongly connected component has, for every system goal `i`, an
//!   inner transition fulfilling `Js_i` (a play that fulfils every system goal infinitely often
//!   exists iff such a component does). Plays that end are deadlocks or system losses;
//! - `M_X(q)` (`winning_inputs`) is exactly the set of legal inputs after which every available
//!   command has an outcome that breaks `ρs` or stays outside `Win`, and `cut` says whether
//!   some legal input is not in it.
//!
//! Mutations (a dropped outcome, a lost initial flag, a deadlock flag on a live state, an
//! illegal input, a hand-made counterstrategy that lets the system win) must be rejected.

#[allow(dead_code)]
mod referee;

mod external;

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use referee::explicit::{Explicit, position};
use referee::formula::holds_all;
use referee::formula::{Cmd, Formula, State};
use referee::generator::{Section, Task, random_task};
use referee::replay::{env_next, sccs, show};
use referee::solver::successors;
use serde_json::Value;

/// Unrealizable generated specs to replay (at least).
const WANT_GENERATED: usize = 400;
/// Seeds tried at most to find them.
const MAX_SEEDS: u64 = 2500;
const NODE_BUDGET: usize = 1 << 22;
const STATE_BUDGET: usize = 200_000;

/// What the environment's ally does with one outcome.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum OKind {
    Successor(usize),
    Breaks,
    Avoided,
}

#[derive(Clone, Debug)]
struct CMove {
    cmd: Cmd,
    breaks_safety: bool,
    /// (cell, kind)
    outcomes: Vec<(usize, OKind)>,
}

/// One counterstrategy state, decoded with the referee's names.
#[derive(Clone, Debug)]
struct CState {
    initial: bool,
    /// The engine's certificate: `μW1` level and the system goal kept false.
    level: usize,
    blocked_goal: usize,
    pos: State,
    /// The environment's next input.
    input: u32,
    deadlock: bool,
    moves: Vec<CMove>,
    successors: Vec<usize>,
    cut: bool,
    winning_inputs: Option<BTreeSet<u32>>,
}

impl CState {
    fn followed(&self) -> impl Iterator<Item = (Cmd, usize, usize)> + '_ {
        self.moves.iter().flat_map(|m| {
            m.outcomes.iter().filter_map(move |&(cell, k)| match k {
                OKind::Successor(t) => Some((m.cmd, cell, t)),
                _ => None,
            })
        })
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Initial,
    Region,
    Input,
    Step,
    Deadlock,
    Plays,
    Certificate,
    WinningInputs,
}

#[derive(Clone, Debug)]
struct Problem {
    kind: Kind,
    what: String,
}

fn problem(kind: Kind, what: String) -> Problem {
    Problem { kind, what }
}

// ---------------------------------------------------------------------------------------------
// Decoding.

fn cell_of(task: &Task, v: &Value, what: &str) -> Result<usize, String> {
    let name = v["cell"].as_str().ok_or(format!("{what}: no cell"))?;
    let cell = name
        .strip_prefix('x')
        .and_then(|n| n.parse().ok())
        .filter(|&n: &usize| (1..=task.cells()).contains(&n))
        .ok_or(format!("{what}: cell {name:?}"))?
        - 1;
    if !task.is_free(cell) {
        return Err(format!("{what}: cell {name} is an obstacle"));
    }
    let labelled: BTreeSet<&str> = v["regions"]
        .as_array()
        .ok_or(format!("{what}: no regions"))?
        .iter()
        .filter_map(Value::as_str)
        .collect();
    let mask = task.region_mask(cell);
    let expected: BTreeSet<&str> = task
        .regions
        .iter()
        .enumerate()
        .filter(|(r, _)| mask >> r & 1 == 1)
        .map(|(_, (n, _))| n.as_str())
        .collect();
    if labelled != expected {
        return Err(format!(
            "{what} at {name}: regions {labelled:?}, referee {expected:?}"
        ));
    }
    Ok(cell)
}

fn inputs_of(task: &Task, v: &Value, what: &str) -> Result<u32, String> {
    let obj = v.as_object().ok_or(format!("{what}: not an object"))?;
    if obj.len() != task.inputs.len() {
        return Err(format!("{what}: inputs {obj:?}"));
    }
    let mut inputs = 0u32;
    for (i, name) in task.inputs.iter().enumerate() {
        let b = obj
            .get(name)
            .and_then(Value::as_bool)
            .ok_or(format!("{what}: input {name} missing"))?;
        inputs |= u32::from(b) << i;
    }
    Ok(inputs)
}

fn decode(task: &Task, json: &Value) -> Result<Vec<CState>, String> {
    let states = json["states"].as_array().ok_or("no \"states\" array")?;
    let mut out = Vec::with_capacity(states.len());
    for (k, s) in states.iter().enumerate() {
        let what = format!("state {k}");
        if s["id"].as_u64() != Some(k as u64) {
            return Err(format!("state at index {k} has id {}", s["id"]));
        }
        let labels = &s["labels"];
        let inputs = inputs_of(task, &labels["inputs"], &what)?;
        let cmd = match &labels["command"] {
            Value::Null => None,
            Value::String(c) => Some(Cmd::from_name(c).ok_or(format!("{what}: command {c:?}"))?),
            other => return Err(format!("{what}: command {other}")),
        };
        let cell = cell_of(task, labels, &what)?;
        let mut moves = Vec::new();
        for m in s["moves"].as_array().ok_or(format!("{what}: no moves"))? {
            let name = m["command"]
                .as_str()
                .ok_or(format!("{what}: move command"))?;
            let cmd = Cmd::from_name(name).ok_or(format!("{what}: command {name:?}"))?;
            let mut outcomes = Vec::new();
            for o in m["outcomes"]
                .as_array()
                .ok_or(format!("{what}: outcomes"))?
            {
                let cell = cell_of(task, o, &what)?;
                let kind = match (o["kind"].as_str(), o["successor"].as_u64()) {
                    (Some("successor"), Some(t)) => OKind::Successor(t as usize),
                    (Some("breaks_safety"), None) => OKind::Breaks,
                    (Some("avoided"), None) => OKind::Avoided,
                    _ => return Err(format!("{what}: outcome {o}")),
                };
                outcomes.push((cell, kind));
            }
            moves.push(CMove {
                cmd,
                breaks_safety: m["breaks_safety"]
                    .as_bool()
                    .ok_or(format!("{what}: breaks_safety"))?,
                outcomes,
            });
        }
        let winning_inputs = match &s["winning_inputs"] {
            Value::Null => None,
            Value::Array(list) => Some(
                list.iter()
                    .map(|x| inputs_of(task, x, &what))
                    .collect::<Result<BTreeSet<u32>, String>>()?,
            ),
            other => return Err(format!("{what}: winning_inputs {other}")),
        };
        out.push(CState {
            initial: s["initial"].as_bool().ok_or(format!("{what}: initial"))?,
            level: s["level"].as_u64().ok_or(format!("{what}: level"))? as usize,
            blocked_goal: s["blocked_goal"]
                .as_u64()
                .ok_or(format!("{what}: blocked_goal"))? as usize,
            pos: position(task, inputs, cmd, cell),
            input: inputs_of(task, &s["input"], &what)?,
            deadlock: s["deadlock"].as_bool().ok_or(format!("{what}: deadlock"))?,
            moves,
            successors: s["successors"]
                .as_array()
                .ok_or(format!("{what}: successors"))?
                .iter()
                .map(|v| v.as_u64().map(|x| x as usize))
                .collect::<Option<Vec<usize>>>()
                .ok_or(format!("{what}: bad successor list"))?,
            cut: s["cut"].as_bool().ok_or(format!("{what}: cut"))?,
            winning_inputs,
        });
    }
    Ok(out)
}

// ---------------------------------------------------------------------------------------------
// The checks.

/// (a): initial states and the region.
fn check_initial(task: &Task, game: &Explicit, cs: &[CState]) -> Vec<Problem> {
    let mut out = Vec::new();
    let losing: BTreeSet<(u32, usize)> = game
        .initial(task)
        .into_iter()
        .filter(|&v| !game.win[v])
        .map(|v| (game.positions[v].inputs, game.positions[v].cell))
        .collect();
    let mut seen = BTreeSet::new();
    for (id, s) in cs.iter().enumerate() {
        if game.win_at(&s.pos) {
            out.push(problem(
                Kind::Region,
                format!(
                    "state {id} {} is winning for the system",
                    show(task, &s.pos)
                ),
            ));
        }
        if !s.initial {
            continue;
        }
        let key = (s.pos.inputs, s.pos.cell);
        if s.pos.cmd.is_some() || !losing.contains(&key) {
            out.push(problem(
                Kind::Initial,
                format!(
                    "initial state {id} {} is not a losing initial position",
                    show(task, &s.pos)
                ),
            ));
        }
        seen.insert(key);
    }
    for &(x, y) in losing.difference(&seen) {
        out.push(problem(
            Kind::Initial,
            format!(
                "losing initial position {} has no initial state",
                show(task, &position(task, x, None, y))
            ),
        ));
    }
    out
}

/// (b), (c), (d) and `M_X`.
fn check_steps(task: &Task, game: &Explicit, cs: &[CState]) -> Vec<Problem> {
    let mut out = Vec::new();
    let n = cs.len();
    for (id, s) in cs.iter().enumerate() {
        let here = show(task, &s.pos);
        if !holds_all(&task.env.safety, &s.pos, &env_next(s.input)) {
            out.push(problem(
                Kind::Input,
                format!("state {id} {here}: input {:#b} breaks env safety", s.input),
            ));
        }
        let mut followed: Vec<usize> = s.followed().map(|(_, _, t)| t).collect();
        followed.sort_unstable();
        followed.dedup();
        if followed != s.successors {
            out.push(problem(
                Kind::Step,
                format!("state {id}: successor list disagrees with the followed outcomes"),
            ));
        }
        let listed: BTreeMap<Cmd, &CMove> = s.moves.iter().map(|m| (m.cmd, m)).collect();
        if listed.len() != s.moves.len() {
            out.push(problem(Kind::Step, format!("state {id}: a command twice")));
        }
        let mut safe_commands = 0;
        for c in Cmd::ALL {
            let ys = successors(task, s.pos.cell, c);
            let Some(m) = listed.get(&c) else {
                if ys.is_some() {
                    out.push(problem(
                        Kind::Step,
                        format!("state {id} {here}: available command {} missing", c.name()),
                    ));
                }
                continue;
            };
            let Some(ys) = ys else {
                out.push(problem(
                    Kind::Step,
                    format!("state {id} {here}: command {} is not available", c.name()),
                ));
                continue;
            };
            let want: BTreeSet<usize> = ys.iter().copied().collect();
            let got: Vec<usize> = m.outcomes.iter().map(|o| o.0).collect();
            if got.len() != want.len() || got.iter().copied().collect::<BTreeSet<_>>() != want {
                out.push(problem(
                    Kind::Step,
                    format!(
                        "state {id} {here}: command {}: outcome cells {got:?}, abstraction {want:?}",
                        c.name()
                    ),
                ));
                continue;
            }
            let mut unsafe_cmd = false;
            for &(y2, kind) in &m.outcomes {
                let nxt = position(task, s.input, Some(c), y2);
                let safe = holds_all(&task.sys.safety, &s.pos, &nxt);
                unsafe_cmd |= !safe;
                match kind {
                    OKind::Breaks if safe => out.push(problem(
                        Kind::Step,
                        format!(
                            "state {id} {here}: {} into x{} is marked as breaking ρs but keeps it",
                            c.name(),
                            y2 + 1
                        ),
                    )),
                    OKind::Successor(t) if t >= n || !safe || cs[t].pos != nxt => {
                        out.push(problem(
                            Kind::Step,
                            format!(
                                "state {id} {here}: {} into x{} followed to state {t}, \
                                 expected a safe move to {}",
                                c.name(),
                                y2 + 1,
                                show(task, &nxt)
                            ),
                        ));
                    }
                    _ => {}
                }
            }
            if m.breaks_safety != unsafe_cmd {
                out.push(problem(
                    Kind::Step,
                    format!("state {id} {here}: {} breaks_safety flag wrong", c.name()),
                ));
            }
            let answered = m
                .outcomes
                .iter()
                .any(|o| matches!(o.1, OKind::Successor(_) | OKind::Breaks));
            if !answered {
                out.push(problem(
                    Kind::Step,
                    format!(
                        "state {id} {here}: the environment does not answer {}",
                        c.name()
                    ),
                ));
            }
            if !unsafe_cmd {
                safe_commands += 1;
            }
        }
        if s.deadlock && (safe_commands > 0 || !s.successors.is_empty()) {
            out.push(problem(
                Kind::Deadlock,
                format!(
                    "state {id} {here}: a deadlock, but after input {:#b} the system has \
                     {safe_commands} safe commands",
                    s.input
                ),
            ));
        }
        if !s.deadlock && safe_commands == 0 {
            out.push(problem(
                Kind::Deadlock,
                format!("state {id} {here}: no safe command, but not marked as a deadlock"),
            ));
        }
        // M_X(q) and cut, from the referee's Win.
        let v = game.index[&(s.pos.inputs, s.pos.cmd, s.pos.cell)];
        let mx: BTreeSet<u32> = game.moves[v]
            .iter()
            .filter(|(_, sys)| {
                sys.iter()
                    .all(|(_, ys)| ys.iter().any(|o| !o.safe || !game.win[o.next]))
            })
            .map(|(x2, _)| *x2)
            .collect();
        let cut = mx.len() < game.moves[v].len();
        if s.cut != cut || s.winning_inputs.as_ref().is_some_and(|w| *w != mx) {
            out.push(problem(
                Kind::WinningInputs,
                format!(
                    "state {id} {here}: M_X {:?} cut {}, referee {mx:?} cut {cut}",
                    s.winning_inputs, s.cut
                ),
            ));
        }
    }
    out
}

/// (e): every infinite play along followed successors is won by the environment.
fn check_plays(task: &Task, cs: &[CState]) -> Vec<Problem> {
    let mut out = Vec::new();
    let n = cs.len();
    let edges = |keep: &dyn Fn(&State, &State) -> bool| -> Vec<Vec<usize>> {
        cs.iter()
            .map(|s| {
                s.successors
                    .iter()
                    .copied()
                    .filter(|&t| t < n && keep(&s.pos, &cs[t].pos))
                    .collect()
            })
            .collect()
    };
    let has_cycle = |adj: &[Vec<usize>]| -> Option<usize> {
        let comp = sccs(adj);
        (0..n).find(|&a| adj[a].iter().any(|&b| comp[a] == comp[b]))
    };
    let env_goals: Vec<Formula> = if task.env.liveness.is_empty() {
        vec![Formula::Const(true)]
    } else {
        task.env.liveness.clone()
    };
    let sys_goals: Vec<Formula> = if task.sys.liveness.is_empty() {
        vec![Formula::Const(true)]
    } else {
        task.sys.liveness.clone()
    };
    for (j, je) in env_goals.iter().enumerate() {
        let adj = edges(&|a, b| !je.eval(a, b));
        if let Some(a) = has_cycle(&adj) {
            out.push(problem(
                Kind::Plays,
                format!(
                    "a play can avoid env goal {j} forever: a cycle through state {a} {}",
                    show(task, &cs[a].pos)
                ),
            ));
        }
    }
    let adj = edges(&|_, _| true);
    let comp = sccs(&adj);
    let mut met: BTreeMap<usize, (usize, u32)> = BTreeMap::new();
    for (a, succ) in adj.iter().enumerate() {
        for &b in succ.iter().filter(|&&b| comp[a] == comp[b]) {
            let e = met.entry(comp[a]).or_insert((a, 0));
            for (i, js) in sys_goals.iter().enumerate() {
                if js.eval(&cs[a].pos, &cs[b].pos) {
                    e.1 |= 1 << i;
                }
            }
        }
    }
    // The engine's own certificate (not needed for the verdict above, but documented): the
    // level never grows, and while it stays the blocked goal stays and is not fulfilled.
    for (a, s) in cs.iter().enumerate() {
        for &b in s.successors.iter().filter(|&&b| b < n) {
            let t = &cs[b];
            let same = t.level == s.level;
            let fulfilled = sys_goals
                .get(s.blocked_goal)
                .is_some_and(|js| js.eval(&s.pos, &t.pos));
            if t.level > s.level || (same && (t.blocked_goal != s.blocked_goal || fulfilled)) {
                out.push(problem(
                    Kind::Certificate,
                    format!(
                        "transition {a} -> {b}: level {} -> {}, blocked goal {} -> {}, \
                         fulfilled {fulfilled}",
                        s.level, t.level, s.blocked_goal, t.blocked_goal
                    ),
                ));
            }
        }
    }
    let all = (1u32 << sys_goals.len()) - 1;
    for (example, bits) in met.into_values() {
        if bits == all {
            out.push(problem(
                Kind::Plays,
                format!(
                    "a play can fulfil every system goal infinitely often: a component through \
                     state {example} {}",
                    show(task, &cs[example].pos)
                ),
            ));
        }
    }
    out
}

fn replay(task: &Task, game: &Explicit, cs: &[CState]) -> Vec<Problem> {
    let mut out = check_initial(task, game, cs);
    out.extend(check_steps(task, game, cs));
    out.extend(check_plays(task, cs));
    out
}

// ---------------------------------------------------------------------------------------------
// Driving the engine.

fn load(text: &str) -> Result<specmend::check::Loaded, String> {
    specmend::check::load(text, Path::new("t.toml")).map_err(|e| format!("load: {e}"))
}

/// The engine's environment region equals `valid ∧ ¬Win` (the two fixpoints are duals).
fn duality_holds(loaded: &specmend::check::Loaded) -> Result<bool, String> {
    let g =
        specmend::game::SymbolicGame::new(&loaded.game, NODE_BUDGET).map_err(|e| e.to_string())?;
    let sol = g.solve().map_err(|e| e.to_string())?;
    let env = g.solve_env().map_err(|e| e.to_string())?;
    let expected = g.valid.and_not(&sol.win);
    Ok(env.lose.xor(&expected).is_false())
}

#[derive(Default)]
struct Tally {
    counterstrategies: usize,
    states: usize,
    deadlocks: usize,
    cut: usize,
    realizable: usize,
    failures: Vec<String>,
}

impl Tally {
    /// Replays the engine's counterstrategy for one task; `Some` if the task is unrealizable.
    fn run(&mut self, label: &str, task: &Task, text: &str) -> Option<Vec<CState>> {
        let fail = |t: &mut Tally, what: String| {
            t.failures.push(format!("{label}: {what}\n{text}"));
            None
        };
        let loaded = match load(text) {
            Ok(l) => l,
            Err(e) => return fail(self, e),
        };
        match duality_holds(&loaded) {
            Ok(true) => {}
            Ok(false) => return fail(self, "lose != valid ∧ ¬Win".into()),
            Err(e) => return fail(self, e),
        }
        let game = Explicit::new(task);
        let verdict = referee::solver::solve(task);
        let initial = game.initial(task);
        let won = initial.iter().filter(|&&v| game.win[v]).count();
        if (won, initial.len()) != (verdict.winning_initial, verdict.initial) {
            return fail(
                self,
                "the explicit game disagrees with the referee's solver".into(),
            );
        }
        let result = specmend::check::counterstrategy_json(&loaded, NODE_BUDGET, STATE_BUDGET);
        use specmend::strategy::counter::CounterError;
        let json = match (result, initial.is_empty(), won == initial.len()) {
            (Err(CounterError::NoInitialPositions), true, _) => return None,
            (Err(CounterError::Realizable), false, true) => {
                self.realizable += 1;
                return None;
            }
            (Ok(json), false, false) => json,
            (r, _, _) => {
                return fail(
                    self,
                    format!(
                        "engine {:?} for {won} of {} initial positions winning",
                        r.map(|_| "a counterstrategy"),
                        initial.len()
                    ),
                );
            }
        };
        let cs = match decode(task, &json) {
            Ok(c) => c,
            Err(e) => return fail(self, format!("decode: {e}")),
        };
        self.counterstrategies += 1;
        self.states += cs.len();
        self.deadlocks += cs.iter().filter(|s| s.deadlock).count();
        self.cut += cs.iter().filter(|s| s.cut).count();
        let problems = replay(task, &game, &cs);
        if !problems.is_empty() {
            let first: Vec<String> = problems
                .iter()
                .take(5)
                .map(|p| format!("  [{:?}] {}", p.kind, p.what))
                .collect();
            self.failures.push(format!(
                "{label}: {} problems in a counterstrategy of {} states:\n{}\n{text}",
                problems.len(),
                cs.len(),
                first.join("\n")
            ));
        }
        Some(cs)
    }
}

/// Mutations of one correct counterstrategy that the checker must reject; returns how many
/// were tried.
fn mutate(
    task: &Task,
    game: &Explicit,
    cs: &[CState],
    label: &str,
    failures: &mut Vec<String>,
) -> usize {
    let mut tried = 0;
    let mut expect = |what: &str, m: &[CState], kind: Kind, failures: &mut Vec<String>| {
        tried += 1;
        if !replay(task, game, m).iter().any(|p| p.kind == kind) {
            failures.push(format!("{label}: mutation not detected: {what}"));
        }
    };
    // Drop one outcome of a command.
    if let Some(id) = cs.iter().position(|s| !s.moves.is_empty()) {
        let mut m = cs.to_vec();
        m[id].moves[0].outcomes.pop();
        expect("dropped an outcome", &m, Kind::Step, failures);
    }
    // A live state marked as a deadlock.
    if let Some(id) = cs.iter().position(|s| !s.deadlock) {
        let mut m = cs.to_vec();
        m[id].deadlock = true;
        expect(
            "deadlock flag on a live state",
            &m,
            Kind::Deadlock,
            failures,
        );
    }
    // A deadlock state that forgets it is one.
    if let Some(id) = cs.iter().position(|s| s.deadlock) {
        let mut m = cs.to_vec();
        m[id].deadlock = false;
        expect("deadlock flag cleared", &m, Kind::Deadlock, failures);
    }
    // An input env safety forbids.
    let valuations = 1u32 << task.inputs.len();
    let illegal = cs.iter().enumerate().find_map(|(id, s)| {
        (0..valuations)
            .find(|&x| !holds_all(&task.env.safety, &s.pos, &env_next(x)))
            .map(|x| (id, x))
    });
    if let Some((id, x)) = illegal {
        let mut m = cs.to_vec();
        m[id].input = x;
        expect("an illegal input", &m, Kind::Input, failures);
    }
    // Lose the initial flag of an initial state.
    if let Some(id) = cs
        .iter()
        .position(|s| s.initial && cs.iter().filter(|o| o.initial && o.pos == s.pos).count() == 1)
    {
        let mut m = cs.to_vec();
        m[id].initial = false;
        expect("initial flag cleared", &m, Kind::Initial, failures);
    }
    tried
}

#[test]
fn counterstrategies_replay_under_the_referee_semantics() {
    let mut tally = Tally::default();
    let (mut mutations, mut mutation_failures) = (0, Vec::new());
    let (mut generated, mut seeds) = (0, 0);
    for seed in 0..MAX_SEEDS {
        if generated >= WANT_GENERATED {
            break;
        }
        seeds += 1;
        let task = random_task(seed);
        let text = task.to_toml();
        if let Some(cs) = tally.run(&format!("seed {seed}"), &task, &text) {
            generated += 1;
            let game = Explicit::new(&task);
            mutations += mutate(
                &task,
                &game,
                &cs,
                &format!("seed {seed}"),
                &mut mutation_failures,
            );
        }
    }
    let mut known = 0;
    for k in referee::known::all() {
        if tally
            .run(&format!("known {}", k.name), &k.task, &k.task.to_toml())
            .is_some()
        {
            known += 1;
        }
    }
    println!(
        "counterstrategy replay: {} counterstrategies replayed ({generated} generated from \
         {seeds} seeds, {known} known tasks), {} states, {} deadlock states, {} cut states; \
         {} realizable specs answered `realizable`; {mutations} mutations, {} undetected; \
         {} failures",
        tally.counterstrategies,
        tally.states,
        tally.deadlocks,
        tally.cut,
        tally.realizable,
        mutation_failures.len(),
        tally.failures.len(),
    );
    for f in tally.failures.iter().take(6) {
        println!("---- DISAGREEMENT ----\n{f}");
    }
    assert!(
        tally.failures.is_empty(),
        "{} counterstrategies disagree with the referee (first ones printed above)",
        tally.failures.len()
    );
    assert!(
        mutation_failures.is_empty(),
        "{}",
        mutation_failures.join("\n")
    );
    assert!(
        generated >= WANT_GENERATED,
        "only {generated} unrealizable generated specs in {seeds} seeds"
    );
    assert!(
        tally.deadlocks > 0,
        "no deadlock state in any counterstrategy"
    );
}

/// The paper's Example 1 (docs/EXAMPLE1.md item 1): the engine's counterstrategy for
/// `specs/paper_example1.toml` replays, and its deadlock is the robot at x5 (where the only
/// command is S, into r2 = x9) with the environment turning `sen` on.
#[test]
fn paper_example1_counterstrategy() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/paper_example1.toml");
    let text = std::fs::read_to_string(path).expect("specs/paper_example1.toml");
    let mut task = referee::known::paper_grid();
    task.env = Section {
        init: vec![],
        safety: vec![task.f("r2 -> !sen'")],
        liveness: vec![task.f("!sen")],
    };
    task.sys = Section {
        init: vec![],
        safety: vec![task.f("sen' -> !r2'")],
        liveness: vec![task.f("r2")],
    };
    // The referee's task is the file's task: the engine gives the same counterstrategy for both.
    let loaded = load(&text).expect("loads");
    let from_file = specmend::check::counterstrategy_json(&loaded, NODE_BUDGET, STATE_BUDGET)
        .expect("unrealizable");
    let mut tally = Tally::default();
    let cs = tally
        .run("specs/paper_example1.toml", &task, &text)
        .expect("unrealizable");
    assert!(tally.failures.is_empty(), "{}", tally.failures.join("\n"));
    let from_referee_task = specmend::check::counterstrategy_json(
        &load(&task.to_toml()).expect("loads"),
        NODE_BUDGET,
        STATE_BUDGET,
    )
    .expect("unrealizable");
    assert_eq!(from_file["states"], from_referee_task["states"]);
    for s in from_file["states"].as_array().expect("states") {
        let l = &s["labels"];
        let moves: Vec<String> = s["moves"]
            .as_array()
            .expect("moves")
            .iter()
            .map(|m| {
                let o: Vec<String> = m["outcomes"]
                    .as_array()
                    .expect("outcomes")
                    .iter()
                    .map(|o| format!("{}:{}", o["cell"], o["successor"]))
                    .collect();
                format!("{}->{}", m["command"], o.join(","))
            })
            .collect();
        println!(
            "  q{} init={} ({} {} {}) level {} goals ({},{}) input {} deadlock={} cut={} [{}]",
            s["id"],
            s["initial"],
            l["inputs"],
            l["command"],
            l["cell"],
            s["level"],
            s["blocked_goal"],
            s["pursued_assumption"],
            s["input"],
            s["deadlock"],
            s["cut"],
            moves.join(" ")
        );
    }

    let deadlocks: Vec<(usize, &CState)> =
        cs.iter().enumerate().filter(|(_, s)| s.deadlock).collect();
    println!("Example 1: {} states, deadlocks:", cs.len());
    for (id, s) in &deadlocks {
        println!(
            "  state {id} {} with input sen={}: moves {:?}",
            show(&task, &s.pos),
            s.input,
            s.moves
        );
    }
    assert!(!deadlocks.is_empty());
    for (_, s) in &deadlocks {
        assert_eq!(s.pos.cell, 4, "deadlock at x5");
        assert_eq!(s.input, 1, "sen turns on");
        assert_eq!(s.moves.len(), 1);
        assert_eq!(s.moves[0].cmd, Cmd::S);
        assert_eq!(s.moves[0].outcomes, vec![(8, OKind::Breaks)]);
    }
}

/// The state budget ends the extraction with an error.
#[test]
fn state_budget_is_an_error() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/paper_example1.toml");
    let text = std::fs::read_to_string(path).expect("specs/paper_example1.toml");
    let loaded = load(&text).expect("loads");
    let err = specmend::check::counterstrategy(&loaded, NODE_BUDGET, 10).expect_err("budget");
    assert_eq!(
        err,
        specmend::strategy::counter::CounterError::StateBudget(10)
    );
    assert!(err.to_string().contains("more than 10 states"), "{err}");
}

/// A one-cell task where only the environment moves: the system wants `sen` infinitely often.
fn one_cell() -> Task {
    let mut t = Task::new(&["A"], &[("r1", "A")], &[Cmd::Stay], 0, &["sen"]);
    t.env.liveness = vec![t.f("!sen")];
    t.sys.liveness = vec![t.f("sen")];
    t
}

/// A hand-made counterstrategy: the robot stays in `A` and `sen` is off from the first step on.
fn sen_off_forever() -> Vec<CState> {
    // Starting with `sen` on fulfils the system goal once: that state is a level higher.
    let state = |initial, inputs: u32, cmd| CState {
        initial,
        level: inputs as usize,
        blocked_goal: 0,
        pos: State {
            inputs,
            regions: 1,
            cmd,
            cell: 0,
        },
        input: 0,
        deadlock: false,
        moves: vec![CMove {
            cmd: Cmd::Stay,
            breaks_safety: false,
            outcomes: vec![(0, OKind::Successor(1))],
        }],
        successors: vec![1],
        cut: false,
        winning_inputs: Some(BTreeSet::from([0, 1])),
    };
    vec![
        state(true, 0, None),
        state(false, 0, Some(Cmd::Stay)),
        state(true, 1, None),
    ]
}

/// The play check can fail: the hand-made counterstrategy is well formed, and it is accepted
/// exactly when it wins (the environment keeps `GF !sen` and the system's `GF sen` never
/// holds); with the goals swapped it is rejected, and only by the play check.
#[test]
fn play_mutations_are_detected() {
    let task = one_cell();
    let text = task.to_toml();
    let mut tally = Tally::default();
    tally.run("one cell", &task, &text).expect("unrealizable");
    assert!(tally.failures.is_empty(), "{}", tally.failures.join("\n"));

    let hand = sen_off_forever();
    assert!(check_plays(&task, &hand).is_empty());
    let game = Explicit::new(&task);
    let problems = replay(&task, &game, &hand);
    // `sen` is uncontrolled: every input keeps the environment winning, so M_X is {0, 1}.
    assert!(problems.is_empty(), "{problems:?}");

    // The environment must turn `sen` on infinitely often: the loop breaks its assumption.
    let mut t = one_cell();
    t.env.liveness = vec![t.f("sen")];
    let problems = check_plays(&t, &hand);
    assert!(!problems.is_empty(), "a loop breaking GF sen was accepted");
    // The system's goal is `!sen`: the loop fulfils it forever.
    let mut t = one_cell();
    t.sys.liveness = vec![t.f("!sen")];
    assert!(!check_plays(&t, &hand).is_empty());
    // No system liveness (the goal `true`): only deadlocks win for the environment.
    let mut t = one_cell();
    t.sys.liveness = vec![];
    assert!(!check_plays(&t, &hand).is_empty());
}

/// slugs' unrealizable examples (slugs' initial rule, no abstraction): the environment's region
/// is the complement of `Win`, and the counterstrategy extracts within the budgets. There is
/// no referee for slugs files; the structure is checked on the plain data. Without the full
/// corpus, the files of its sample (`tests/corpus-sample/slugs/`) are checked and the others
/// said skipped.
#[test]
fn slugs_counterstrategies_extract() {
    let files = [
        "examples/baby_network.slugsin",
        "examples/example_outermost_fixed_point_unrealizability.slugsin",
        "examples/specification_debugging_examples/section_3_2_errorneous_spec.structuredslugs",
        "examples/unrealizable1.slugsin",
        "examples/unrealizable_waiter.txt",
        "examples/unrealizable_waiter2.txt",
        "generated/factory_assembly_3x3_1_1errors.structuredslugs",
        "generated/moving_obstacle_8x8_1glitches.structuredslugs",
        "generated/cinderella_stepmother_n5c2_6_by_4.structuredslugs",
    ];
    let mut checked = 0;
    for file in files {
        let Some(path) = external::file("slugs", file) else {
            continue;
        };
        checked += 1;
        let text = std::fs::read_to_string(&path).expect("corpus file");
        let loaded = specmend::check::load(&text, &path).expect("loads");
        assert_eq!(duality_holds(&loaded), Ok(true), "{file}");
        let cs = specmend::check::counterstrategy(&loaded, NODE_BUDGET, STATE_BUDGET)
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        assert!(
            cs.states.iter().any(|s| s.initial) || cs.unstartable_inputs > 0,
            "{file}"
        );
        for s in &cs.states {
            assert_eq!(s.deadlock, s.moves.is_empty(), "{file}: state {}", s.id);
            assert!(s.successors().iter().all(|&t| t < cs.states.len()));
        }
        println!(
            "{file}: {} states, {} deadlocks, {} cut",
            cs.states.len(),
            cs.states.iter().filter(|s| s.deadlock).count(),
            cs.states.iter().filter(|s| s.cut).count()
        );
    }
    assert!(checked >= 4, "only {checked} files checked");
}
