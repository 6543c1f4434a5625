//! Replays the engine's explicit controllers (`specmend::check::controller_json`) against the
//! referee's own semantics (`tests/referee/`): its move computation and its formula evaluator.
//! The only engine code used is `check::load`, `check::check_source` and
//! `check::controller_json`; every judgement below is the referee's.
//!
//! For each controller:
//! 1. the `initial` states are exactly the initial positions (env init ∧ sys init, no command);
//! 2. at every state and every input the environment may pick, the successors carry one
//!    command, available at the cell, whose abstraction outcomes they cover exactly; no
//!    successor has a forbidden input; every transition keeps the system safety;
//! 3. every infinite path of the controller graph that meets every environment liveness
//!    infinitely often meets every system liveness infinitely often (SCC check per goal).
//!
//! Mutated controllers (a dropped or redirected successor, a lost `initial` flag, a hand-made
//! controller that never reaches its goal) must be rejected, so the checker can fail.

#[allow(dead_code)]
mod referee;

use referee::from_toml::task_from_toml;

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use referee::formula::holds_all;
use referee::formula::{Cmd, State};
use referee::generator::{Section, Task, random_task};
use referee::replay::{env_next, sccs, show};
use referee::solver::successors;
use serde_json::Value;

/// Realizable generated specs to replay (at least).
const WANT_GENERATED: usize = 400;
/// Seeds tried at most to find them.
const MAX_SEEDS: u64 = 4000;
const NODE_BUDGET: usize = 1 << 22;
const STATE_BUDGET: usize = 200_000;

/// One controller state, decoded with the referee's names.
#[derive(Clone, Debug)]
struct CState {
    rank: usize,
    initial: bool,
    pos: State,
    successors: Vec<usize>,
}

/// Where a problem was found (mutation tests look at the kind).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Decode,
    Initial,
    Step,
    Safety,
    Liveness,
}

#[derive(Clone, Debug)]
struct Problem {
    kind: Kind,
    what: String,
}

fn problem(kind: Kind, what: String) -> Problem {
    Problem { kind, what }
}

/// Decodes the controller JSON; label inconsistencies are problems of kind `Decode`.
fn decode(task: &Task, json: &Value) -> Result<Vec<CState>, String> {
    let states = json["states"].as_array().ok_or("no \"states\" array")?;
    let mut out = Vec::with_capacity(states.len());
    for (k, s) in states.iter().enumerate() {
        let id = s["id"].as_u64().ok_or(format!("state {k}: no id"))? as usize;
        if id != k {
            return Err(format!("state at index {k} has id {id}"));
        }
        let labels = &s["labels"];
        let inputs_obj = labels["inputs"]
            .as_object()
            .ok_or(format!("state {k}: no inputs"))?;
        if inputs_obj.len() != task.inputs.len() {
            return Err(format!("state {k}: inputs {inputs_obj:?}"));
        }
        let mut inputs = 0u32;
        for (i, name) in task.inputs.iter().enumerate() {
            let b = inputs_obj
                .get(name)
                .and_then(Value::as_bool)
                .ok_or(format!("state {k}: input {name} missing"))?;
            inputs |= u32::from(b) << i;
        }
        let cmd = match &labels["command"] {
            Value::Null => None,
            Value::String(c) => Some(Cmd::from_name(c).ok_or(format!("state {k}: command {c:?}"))?),
            other => return Err(format!("state {k}: command {other}")),
        };
        let cell_name = labels["cell"]
            .as_str()
            .ok_or(format!("state {k}: no cell"))?;
        let cell: usize = cell_name
            .strip_prefix('x')
            .and_then(|n| n.parse().ok())
            .filter(|&n: &usize| (1..=task.cells()).contains(&n))
            .ok_or(format!("state {k}: cell {cell_name:?}"))?
            - 1;
        if !task.is_free(cell) {
            return Err(format!("state {k}: cell {cell_name} is an obstacle"));
        }
        let regions = task.region_mask(cell);
        let labelled: BTreeSet<&str> = labels["regions"]
            .as_array()
            .ok_or(format!("state {k}: no regions"))?
            .iter()
            .filter_map(Value::as_str)
            .collect();
        let expected: BTreeSet<&str> = task
            .regions
            .iter()
            .enumerate()
            .filter(|(r, _)| regions >> r & 1 == 1)
            .map(|(_, (n, _))| n.as_str())
            .collect();
        if labelled != expected {
            return Err(format!(
                "state {k} at {cell_name}: regions {labelled:?}, referee {expected:?}"
            ));
        }
        let succ = s["successors"]
            .as_array()
            .ok_or(format!("state {k}: no successors"))?
            .iter()
            .map(|v| v.as_u64().map(|x| x as usize))
            .collect::<Option<Vec<usize>>>()
            .ok_or(format!("state {k}: bad successor list"))?;
        out.push(CState {
            rank: s["rank"].as_u64().ok_or(format!("state {k}: no rank"))? as usize,
            initial: s["initial"]
                .as_bool()
                .ok_or(format!("state {k}: no initial"))?,
            pos: State {
                inputs,
                regions,
                cmd,
                cell,
            },
            successors: succ,
        });
    }
    Ok(out)
}

/// Checks 1–3 on a decoded controller; returns every problem found.
fn replay(task: &Task, ctrl: &[CState]) -> Vec<Problem> {
    let mut out = Vec::new();
    let n = ctrl.len();
    let valuations = 1u32 << task.inputs.len();

    // 1. Initial states are exactly the initial positions.
    let mut initial_positions = BTreeSet::new();
    for x in 0..valuations {
        for y in task.free_cells() {
            let s = State {
                inputs: x,
                regions: task.region_mask(y),
                cmd: None,
                cell: y,
            };
            if holds_all(&task.env.init, &s, &s) && holds_all(&task.sys.init, &s, &s) {
                initial_positions.insert((x, y));
            }
        }
    }
    let mut initial_states = BTreeSet::new();
    for (id, s) in ctrl.iter().enumerate().filter(|(_, s)| s.initial) {
        let key = (s.pos.inputs, s.pos.cell);
        if s.pos.cmd.is_some() || !initial_positions.contains(&key) {
            out.push(problem(
                Kind::Initial,
                format!(
                    "initial state {id} {} is not an initial position",
                    show(task, &s.pos)
                ),
            ));
        }
        initial_states.insert(key);
    }
    for &(x, y) in initial_positions.difference(&initial_states) {
        let s = State {
            inputs: x,
            regions: task.region_mask(y),
            cmd: None,
            cell: y,
        };
        out.push(problem(
            Kind::Initial,
            format!("initial position {} has no initial state", show(task, &s)),
        ));
    }

    // 2. One step: env moves, one available command, every abstraction outcome, sys safety.
    for (id, s) in ctrl.iter().enumerate() {
        if let Some(&bad) = s.successors.iter().find(|&&t| t >= n) {
            out.push(problem(
                Kind::Step,
                format!("state {id}: successor {bad} does not exist"),
            ));
            continue;
        }
        let mut by_input: BTreeMap<u32, Vec<usize>> = BTreeMap::new();
        for &t in &s.successors {
            by_input.entry(ctrl[t].pos.inputs).or_default().push(t);
            if !holds_all(&task.sys.safety, &s.pos, &ctrl[t].pos) {
                out.push(problem(
                    Kind::Safety,
                    format!(
                        "transition {id} {} -> {t} {} breaks the system safety",
                        show(task, &s.pos),
                        show(task, &ctrl[t].pos)
                    ),
                ));
            }
        }
        for x2 in 0..valuations {
            let legal = holds_all(&task.env.safety, &s.pos, &env_next(x2));
            let succ = by_input.get(&x2).map_or(&[][..], Vec::as_slice);
            if !legal {
                for &t in succ {
                    out.push(problem(
                        Kind::Step,
                        format!(
                            "state {id} {}: successor {t} {} has inputs env safety forbids",
                            show(task, &s.pos),
                            show(task, &ctrl[t].pos)
                        ),
                    ));
                }
                continue;
            }
            if succ.is_empty() {
                out.push(problem(
                    Kind::Step,
                    format!(
                        "state {id} {}: no successor for the legal input {x2:#b}",
                        show(task, &s.pos)
                    ),
                ));
                continue;
            }
            let cmds: BTreeSet<Option<Cmd>> = succ.iter().map(|&t| ctrl[t].pos.cmd).collect();
            let [Some(u2)] = cmds.iter().copied().collect::<Vec<_>>()[..] else {
                out.push(problem(
                    Kind::Step,
                    format!(
                        "state {id} {}: input {x2:#b} answered with commands {cmds:?}",
                        show(task, &s.pos)
                    ),
                ));
                continue;
            };
            let Some(ys) = successors(task, s.pos.cell, u2) else {
                out.push(problem(
                    Kind::Step,
                    format!(
                        "state {id} {}: command {} is not available at x{}",
                        show(task, &s.pos),
                        u2.name(),
                        s.pos.cell + 1
                    ),
                ));
                continue;
            };
            let want: BTreeSet<usize> = ys.into_iter().collect();
            let got: BTreeSet<usize> = succ.iter().map(|&t| ctrl[t].pos.cell).collect();
            if want != got {
                out.push(problem(
                    Kind::Step,
                    format!(
                        "state {id} {}: input {x2:#b}, command {}: successor cells {:?}, \
                         abstraction gives {:?} (0-based)",
                        show(task, &s.pos),
                        u2.name(),
                        got,
                        want
                    ),
                ));
            }
        }
    }

    // 3. Liveness, per system goal, on the transitions (v, v').
    let n_je = task.env.liveness.len();
    let all_je: u32 = (1u32 << n_je) - 1;
    for (i, js) in task.sys.liveness.iter().enumerate() {
        let adj: Vec<Vec<usize>> = ctrl
            .iter()
            .map(|s| {
                s.successors
                    .iter()
                    .copied()
                    .filter(|&t| t < n && !js.eval(&s.pos, &ctrl[t].pos))
                    .collect()
            })
            .collect();
        let comp = sccs(&adj);
        // Per component: has an inner edge, and which env goals its inner edges meet.
        let mut inner: BTreeMap<usize, (usize, u32)> = BTreeMap::new();
        for (a, succ) in adj.iter().enumerate() {
            for &b in succ {
                if comp[a] != comp[b] {
                    continue;
                }
                let e = inner.entry(comp[a]).or_insert((a, 0));
                for (j, je) in task.env.liveness.iter().enumerate() {
                    if je.eval(&ctrl[a].pos, &ctrl[b].pos) {
                        e.1 |= 1 << j;
                    }
                }
            }
        }
        for (c, (example, met)) in inner {
            if met == all_je {
                let size = comp.iter().filter(|&&k| k == c).count();
                out.push(problem(
                    Kind::Liveness,
                    format!(
                        "system goal {i} ({}) can be avoided forever while every env goal \
                         holds infinitely often: a cycle of {size} states through state \
                         {example} {} rank {}",
                        js.render(&|a| task.atom_name(a), false),
                        show(task, &ctrl[example].pos),
                        ctrl[example].rank
                    ),
                ));
            }
        }
    }
    out
}

/// Engine verdict and controller for one task text: `None` if unrealizable.
fn engine_controller(text: &str) -> Result<Option<Value>, String> {
    let path = Path::new("t.toml");
    let report = specmend::check::check_source(text, path).map_err(|e| format!("check: {e}"))?;
    if !report.realizable {
        return Ok(None);
    }
    let loaded = specmend::check::load(text, path).map_err(|e| format!("load: {e}"))?;
    specmend::check::controller_json(&loaded, NODE_BUDGET, STATE_BUDGET)
        .map(Some)
        .map_err(|e| format!("controller: {e}"))
}

/// The realizable spec files of `specs/` the referee can represent, and the skipped ones.
fn spec_files() -> (Vec<(String, Task, String)>, Vec<String>) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs");
    let mut used = Vec::new();
    let mut skipped = Vec::new();
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .expect("specs/")
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    for p in paths {
        let text = std::fs::read_to_string(&p).expect("spec file");
        let name = p.file_name().unwrap().to_string_lossy().to_string();
        let realizable = text.lines().any(|l| {
            l.trim_start_matches('#')
                .trim()
                .strip_prefix("specmend check:")
                .is_some_and(|v| v.trim().starts_with("realizable"))
        });
        if !realizable {
            continue;
        }
        match task_from_toml(&text) {
            Ok(task) => used.push((name, task, text)),
            Err(e) => skipped.push(format!("{name}: {e}")),
        }
    }
    (used, skipped)
}

#[derive(Default)]
struct Tally {
    controllers: usize,
    states: usize,
    transitions: usize,
    failures: Vec<String>,
}

impl Tally {
    /// Replays the engine's controller for one task; `Some(controller)` if there was one.
    fn run(&mut self, label: &str, task: &Task, text: &str) -> Option<Vec<CState>> {
        let json = match engine_controller(text) {
            Ok(Some(j)) => j,
            Ok(None) => return None,
            Err(e) => {
                self.failures
                    .push(format!("{label}: engine error {e}\n{text}"));
                return None;
            }
        };
        let ctrl = match decode(task, &json) {
            Ok(c) => c,
            Err(e) => {
                self.failures
                    .push(format!("{label}: {:?}: {e}\n{text}", Kind::Decode));
                return None;
            }
        };
        self.controllers += 1;
        self.states += ctrl.len();
        self.transitions += ctrl.iter().map(|s| s.successors.len()).sum::<usize>();
        let problems = replay(task, &ctrl);
        if !problems.is_empty() {
            let first: Vec<String> = problems
                .iter()
                .take(5)
                .map(|p| format!("  [{:?}] {}", p.kind, p.what))
                .collect();
            self.failures.push(format!(
                "{label}: {} problems in a controller of {} states:\n{}\n{text}",
                problems.len(),
                ctrl.len(),
                first.join("\n")
            ));
        }
        Some(ctrl)
    }
}

/// Mutations of one correct controller that the checker must reject; returns how many were
/// tried (all detected, or the failures list says which were not).
fn mutate(task: &Task, ctrl: &[CState], label: &str, failures: &mut Vec<String>) -> usize {
    let mut tried = 0;
    let mut expect_caught = |what: String, m: &[CState], failures: &mut Vec<String>| {
        tried += 1;
        if replay(task, m).is_empty() {
            failures.push(format!("{label}: mutation not detected: {what}"));
        }
    };
    // Drop one successor (the last of the first state that has any).
    if let Some(id) = ctrl.iter().position(|s| !s.successors.is_empty()) {
        let mut m = ctrl.to_vec();
        let t = m[id].successors.pop().expect("non-empty");
        expect_caught(format!("dropped successor {t} of {id}"), &m, failures);
        // Redirect it instead, to a state whose position no successor of `id` has.
        let positions: Vec<State> = ctrl[id].successors.iter().map(|&t| ctrl[t].pos).collect();
        if let Some(other) = (0..ctrl.len()).find(|&o| !positions.contains(&ctrl[o].pos)) {
            let mut m = ctrl.to_vec();
            let last = m[id].successors.len() - 1;
            m[id].successors[last] = other;
            expect_caught(
                format!("redirected successor {t} of {id} to {other}"),
                &m,
                failures,
            );
        }
    }
    // Lose the `initial` flag of an initial state whose position has no other initial state.
    if let Some(id) = ctrl
        .iter()
        .position(|s| s.initial && ctrl.iter().filter(|o| o.initial && o.pos == s.pos).count() == 1)
    {
        let mut m = ctrl.to_vec();
        m[id].initial = false;
        expect_caught(format!("initial flag of {id} cleared"), &m, failures);
    }
    tried
}

#[test]
fn controllers_replay_under_the_referee_semantics() {
    let mut tally = Tally::default();
    let mut mutations = 0;
    let mut mutation_failures = Vec::new();
    let mut generated = 0;
    let mut seeds = 0;
    for seed in 0..MAX_SEEDS {
        if generated >= WANT_GENERATED {
            break;
        }
        seeds += 1;
        let task = random_task(seed);
        let text = task.to_toml();
        if let Some(ctrl) = tally.run(&format!("seed {seed}"), &task, &text) {
            generated += 1;
            mutations += mutate(
                &task,
                &ctrl,
                &format!("seed {seed}"),
                &mut mutation_failures,
            );
        }
    }
    // Safety games (the system's goal `true`): their passes take one predecessor step each,
    // and the controller reads that step's set as its only ring.
    let mut safety = 0;
    for seed in 0..MAX_SEEDS {
        if safety >= WANT_GENERATED / 2 {
            break;
        }
        let mut task = random_task(seed + 1_000_000);
        task.sys.liveness = vec![referee::formula::Formula::Const(true)];
        let text = task.to_toml();
        if tally
            .run(&format!("safety seed {seed}"), &task, &text)
            .is_some()
        {
            safety += 1;
        }
    }
    let mut known = 0;
    for k in referee::known::all() {
        let text = k.task.to_toml();
        if tally
            .run(&format!("known {}", k.name), &k.task, &text)
            .is_some()
        {
            known += 1;
        }
    }
    let (files, skipped) = spec_files();
    let mut from_specs = 0;
    for (name, task, text) in &files {
        if tally.run(&format!("specs/{name}"), task, text).is_some() {
            from_specs += 1;
        } else {
            tally.failures.push(format!(
                "specs/{name} says realizable but the engine gave no controller"
            ));
        }
    }
    println!(
        "controller replay: {} controllers replayed ({generated} generated from {seeds} seeds, \
         {safety} safety games, {known} known tasks, {from_specs} from specs/ {:?}), {} states, {} transitions; \
         {mutations} mutations, {} undetected; {} failures; skipped specs: {skipped:?}",
        tally.controllers,
        files.iter().map(|f| &f.0).collect::<Vec<_>>(),
        tally.states,
        tally.transitions,
        mutation_failures.len(),
        tally.failures.len(),
    );
    for f in tally.failures.iter().take(6) {
        println!("---- DISAGREEMENT ----\n{f}");
    }
    assert!(
        tally.failures.is_empty(),
        "{} controllers disagree with the referee (first ones printed above)",
        tally.failures.len()
    );
    assert!(
        mutation_failures.is_empty(),
        "{}",
        mutation_failures.join("\n")
    );
    assert!(
        generated >= WANT_GENERATED,
        "only {generated} realizable generated specs in {seeds} seeds"
    );
    assert!(
        safety >= WANT_GENERATED / 2,
        "only {safety} realizable safety games in {MAX_SEEDS} seeds"
    );
    assert!(
        mutations >= 2 * WANT_GENERATED,
        "only {mutations} mutations"
    );
}

/// A one-row task: the robot starts in `A` and must visit `B`.
fn two_cells(env: Section) -> Task {
    let mut t = Task::new(
        &["AB"],
        &[("r1", "A"), ("r2", "B")],
        &[Cmd::E, Cmd::W, Cmd::Stay],
        0,
        &["sen"],
    );
    t.env = env;
    t.sys.init = vec![t.f("r1")];
    t.sys.liveness = vec![t.f("r2")];
    t
}

/// A hand-made controller that stays in `A` forever, on the inputs `xs`.
fn stay_forever(xs: &[u32]) -> Vec<CState> {
    let pos = |inputs, cmd| State {
        inputs,
        regions: 1,
        cmd,
        cell: 0,
    };
    let loop_ids: Vec<usize> = (0..xs.len()).map(|k| xs.len() + k).collect();
    let mut out: Vec<CState> = xs
        .iter()
        .map(|&x| CState {
            rank: 0,
            initial: true,
            pos: pos(x, None),
            successors: loop_ids.clone(),
        })
        .collect();
    out.extend(xs.iter().map(|&x| CState {
        rank: 0,
        initial: false,
        pos: pos(x, Some(Cmd::Stay)),
        successors: loop_ids.clone(),
    }));
    out
}

/// The liveness check can fail: a controller that is safe and well-formed but never reaches
/// its goal is rejected (and only for liveness); the engine's own controller is accepted; and
/// the same loop is accepted when the environment cannot keep its assumption.
#[test]
fn liveness_mutation_is_detected() {
    let task = two_cells(Section::default());
    let json = engine_controller(&task.to_toml())
        .expect("engine")
        .expect("realizable");
    let good = decode(&task, &json).expect("decodes");
    let problems = replay(&task, &good);
    assert!(problems.is_empty(), "{problems:?}");

    let bad = stay_forever(&[0, 1]);
    let problems = replay(&task, &bad);
    assert!(!problems.is_empty(), "the stay-forever loop was accepted");
    assert!(
        problems.iter().all(|p| p.kind == Kind::Liveness),
        "{problems:?}"
    );

    // sen is always off (env safety) but assumed on infinitely often: the loop is fine.
    let mut t = two_cells(Section::default());
    t.env = Section {
        init: vec![t.f("!sen")],
        safety: vec![t.f("!sen'")],
        liveness: vec![t.f("sen")],
    };
    let problems = replay(&t, &stay_forever(&[0]));
    assert!(problems.is_empty(), "{problems:?}");
    // With the assumption `!sen` instead, it is a violation again.
    t.env.liveness = vec![t.f("!sen")];
    let problems = replay(&t, &stay_forever(&[0]));
    assert!(
        !problems.is_empty() && problems.iter().all(|p| p.kind == Kind::Liveness),
        "{problems:?}"
    );
}
