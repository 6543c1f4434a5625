//! The paper's Example 1 end to end (docs/EXAMPLE1.md, points 1–7): the deadlock, Algorithm 2's
//! committed cells, the safety revisions and their explanation, the livelock that remains, the
//! single liveness revision, and the realizable, non-vacuous result.

use specmend::check::{self, DEFAULT_NODE_BUDGET, Loaded};
use specmend::game::SymbolicGame;
use specmend::revision::apply::with_revisions;
use specmend::revision::propose::{committed_cells, deadlock_proposals, livelock_proposal};
use specmend::revision::{Cause, Proposal, Revision, RevisionKind, deadlock};
use specmend::strategy::counter::{CounterStrategy, OutcomeKind};
use std::collections::BTreeSet;
use std::path::Path;

const EXAMPLE: &str = include_str!("../specs/paper_example1.toml");
const STATE_BUDGET: usize = 100_000;

fn load(text: &str) -> Loaded {
    check::load(text, Path::new("paper_example1.toml")).expect("the spec loads")
}

fn counter(loaded: &Loaded) -> CounterStrategy {
    check::counterstrategy(loaded, DEFAULT_NODE_BUDGET, STATE_BUDGET).expect("unrealizable")
}

/// The game a counterstrategy of `loaded` is read from.
fn game(loaded: &Loaded) -> SymbolicGame {
    SymbolicGame::new(&loaded.game, DEFAULT_NODE_BUDGET).unwrap()
}

fn cell_names(cells: &[u32]) -> Vec<String> {
    cells.iter().map(|c| format!("x{}", c + 1)).collect()
}

/// The environment can keep its assumptions from every initial position (docs/SEMANTICS.md
/// §8), whatever the verdict.
fn env_can_force_everywhere(loaded: &Loaded) -> bool {
    let g = SymbolicGame::new(&loaded.game, DEFAULT_NODE_BUDGET).unwrap();
    let force = g.env_can_force().unwrap();
    g.init.and_not(&force).is_false()
}

fn formulas(revisions: &[Revision], kind: RevisionKind) -> Vec<&str> {
    revisions
        .iter()
        .filter(|r| r.kind == kind)
        .map(|r| r.formula.as_str())
        .collect()
}

/// Points 1–4: returns the spec with every deadlock revision accepted and the committed cells.
fn deadlock_round() -> (String, Vec<u32>, Vec<Proposal>) {
    let loaded = load(EXAMPLE);
    let report = check::check_game(&loaded.game, DEFAULT_NODE_BUDGET).unwrap();
    assert!(!report.realizable, "point 1: unrealizable");
    let cs = counter(&loaded);
    let (task, layout) = loaded.task.as_ref().unwrap();

    // Point 1: the deadlock is at x5; its only command S leads into r2 (x9) and sen turns on.
    let dead: Vec<_> = cs.states.iter().filter(|s| s.deadlock).collect();
    assert!(!dead.is_empty(), "point 1: a deadlock");
    for s in &dead {
        assert_eq!(s.values[layout.cell], 4, "deadlock at x5");
        assert_eq!(s.input, vec![1], "sen on");
        assert_eq!(s.moves.len(), 1);
        let m = &s.moves[0];
        assert_eq!(task_command(task, m.command[0]), "S");
        assert!(m.breaks_safety);
        assert_eq!(m.outcomes[0].config, vec![8], "into x9");
        assert_eq!(m.outcomes[0].kind, OutcomeKind::BreaksSafety);
    }

    // Point 2: Algorithm 2 commits exactly x1, x2, x5, x6; x3, x7, x10 keep a way out.
    let commit = deadlock::commit_states(&cs);
    let cells = committed_cells(&loaded, &cs);
    assert_eq!(cell_names(&cells), ["x1", "x2", "x5", "x6"], "point 2");
    for q in &commit.commit {
        assert!(
            commit.reach[q].iter().all(|d| cs.states[*d].deadlock),
            "Q_reach holds deadlock states"
        );
        assert!(
            !commit.reach[q].is_empty(),
            "every committed state reaches a deadlock"
        );
    }

    // Point 3: ψ1(q) -> !sen' and sen' -> !ψ1(q)' for the committed states. A formula
    // implied by another of the proposal is left out: `x5 -> !sen'` (ψ1 of the initial
    // position at x5, no command) covers `x5 & S -> !sen'` and `x5 & W -> !sen'`.
    let proposals = deadlock_proposals(&loaded, &game(&loaded), &cs).unwrap();
    assert_eq!(
        proposals.len(),
        1,
        "one (region, valuation) group: (r2, sen)"
    );
    let p = &proposals[0];
    assert_eq!(p.cause, Cause::Deadlock);
    let env = formulas(&p.revisions, RevisionKind::EnvSafety);
    let sys = formulas(&p.revisions, RevisionKind::SysSafety);
    // Kept, or covered by the formula of its cell alone.
    let in_env = |f: &str| {
        let cell = f.split([' ', '&']).next().unwrap();
        env.contains(&f) || env.contains(&format!("{cell} -> !sen'").as_str())
    };
    for f in [
        "x5 & S -> !sen'",
        "x5 & W -> !sen'",
        "x2 & W -> !sen'",
        "x1 & W -> !sen'",
    ] {
        assert!(in_env(f), "point 3: {f} in {env:?}");
    }
    for f in [
        "sen' -> !(x5 & S)'",
        "sen' -> !(x2 & W)'",
        "sen' -> !(x6 & N)'",
    ] {
        assert!(sys.contains(&f), "point 3: {f} in {sys:?}");
    }
    let committed: BTreeSet<String> = cell_names(&cells).into_iter().collect();
    for f in &env {
        let (lhs, rhs) = f.split_once(" -> ").unwrap();
        assert_eq!(rhs, "!sen'");
        assert!(committed.contains(lhs.split(" & ").next().unwrap()), "{f}");
    }
    for f in &sys {
        let (lhs, rhs) = f.split_once(" -> ").unwrap();
        assert_eq!(lhs, "sen'");
        let inner = rhs.strip_prefix("!(").unwrap().strip_suffix(")'").unwrap();
        assert!(in_env(&format!("{inner} -> !sen'")), "{f} has its env twin");
    }
    // Every distinct ψ1 of a committed state got its formulas, kept or covered: none was
    // dropped. A formula is left out only for one that covers it.
    let psi1s: BTreeSet<_> = commit
        .commit
        .iter()
        .map(|&q| deadlock::Psi1::of(task, layout, &cs.states[q]))
        .collect();
    for q in &psi1s {
        assert!(in_env(&deadlock::env_safety(*q, &p.inputs)), "{q:?}");
    }
    let covered = p
        .revisions
        .iter()
        .filter(|r| r.comment.contains("It covers"))
        .count();
    assert!(env.len() < psi1s.len() && covered > 0, "point 7: {env:?}");
    assert_eq!(
        sys.len(),
        psi1s.iter().filter(|q| q.command.is_some()).count()
    );

    // Point 4: the explanation, measured from x2 to x9.
    assert_eq!(
        p.explanation,
        "When within 2.2 m of r2, never set sen to true."
    );
    assert!((p.distance_m.unwrap() - 5f64.sqrt()).abs() < 1e-9);
    assert_eq!(p.region.as_deref(), Some("r2"));
    assert_eq!(p.inputs, vec![("sen".to_string(), true)]);
    assert_eq!(p.cells, ["x1", "x2", "x5", "x6"]);
    for r in &p.revisions {
        if r.kind == specmend::revision::RevisionKind::SysSafety {
            // The robot's guarantee first, in its own words, then the group's explanation.
            assert!(r.comment.starts_with("Do not move "), "{}", r.comment);
            assert!(r.comment.contains(" while sen is true."), "{}", r.comment);
        }
        assert!(r.comment.contains(&p.explanation), "{}", r.comment);
        // The comment names the robot's cell and regions, not internal state numbers.
        assert!(
            r.comment
                .contains("Deadlock-committed: with the robot at x")
                && r.comment.contains("(in r1)")
                && r.comment.contains("a deadlock in r2"),
            "{}",
            r.comment
        );
        assert!(!r.comment.contains("state"), "{}", r.comment);
    }

    let all: Vec<Revision> = proposals.iter().flat_map(|p| p.revisions.clone()).collect();
    let revised = with_revisions(EXAMPLE, &all).unwrap();
    // Point 3: none of them falsifies the environment.
    assert!(env_can_force_everywhere(&load(&revised)));
    (revised, cells, proposals)
}

fn task_command(task: &specmend::spec::Task, value: u32) -> &'static str {
    match &task.robot {
        specmend::spec::Robot::Grid(g) => g.commands[value as usize].name(),
        specmend::spec::Robot::Continuous { .. } => unreachable!("a grid task"),
    }
}

#[test]
fn deadlock_revisions_follow_the_paper() {
    deadlock_round();
}

#[test]
fn livelock_revision_makes_it_realizable_and_not_vacuous() {
    let (revised, previous, _) = deadlock_round();

    // Point 5: still unrealizable, now by a livelock cut at the entrances of the zone.
    let loaded = load(&revised);
    let report = check::check_game(&loaded.game, DEFAULT_NODE_BUDGET).unwrap();
    assert!(!report.realizable, "point 5: still unrealizable");
    let cs = counter(&loaded);
    assert!(
        cs.states.iter().all(|s| !s.deadlock),
        "point 5: no deadlock left"
    );
    assert!(
        deadlock_proposals(&loaded, &game(&loaded), &cs)
            .unwrap()
            .is_empty()
    );
    let g = game(&loaded);
    let env = g.solve_env().unwrap();
    let cuts = specmend::strategy::cuts::paper_cuts(&loaded, &g, &env, &cs).unwrap();
    let (_, layout) = loaded.task.as_ref().unwrap();
    let cut_cells: BTreeSet<String> = specmend::strategy::cuts::cut_states(&cuts)
        .iter()
        .map(|&q| format!("x{}", cs.states[q].values[layout.cell] + 1))
        .collect();
    assert!(!cut_cells.is_empty());
    let entrances: BTreeSet<String> = ["x3", "x7", "x10"].map(String::from).into();
    assert!(
        cut_cells.is_subset(&entrances),
        "point 5: cut at {cut_cells:?}"
    );

    // Point 6: one env liveness GF(∨ ψ1(q) & !sen') over P_cut.
    let p = livelock_proposal(&loaded, &g, &cs, &cuts, &previous)
        .unwrap()
        .expect("a livelock proposal");
    assert_eq!(p.cause, Cause::Livelock);
    assert_eq!(p.revisions.len(), 1);
    let r = &p.revisions[0];
    assert_eq!(r.kind, RevisionKind::EnvLiveness);
    let disjuncts: Vec<&str> = r
        .formula
        .split(" | ")
        .map(|d| d.trim_start_matches('(').trim_end_matches(')'))
        .collect();
    for d in ["x7 & W & !sen'", "x3 & W & !sen'", "x7 & S & !sen'"] {
        assert!(disjuncts.contains(&d), "point 6: {d} in {}", r.formula);
    }
    for d in &disjuncts {
        let parts: Vec<&str> = d.split(" & ").collect();
        assert_eq!(parts.len(), 3, "{d}");
        assert!(entrances.contains(parts[0]), "{d}");
        assert_eq!(parts[2], "!sen'");
    }
    assert_eq!(
        p.explanation,
        "Infinitely often, when the robot waits to enter r2 from x3, x7 or x10, sen must be off."
    );
    assert_eq!(p.region.as_deref(), Some("r2"));
    assert_eq!(p.inputs, vec![("sen".to_string(), false)]);
    assert!(r.comment.starts_with(&p.explanation));
    assert!(
        r.comment.contains("Cut positions") && r.comment.contains("x7 after W (in r1)"),
        "{}",
        r.comment
    );
    assert!(!r.comment.contains("states"), "{}", r.comment);

    // Point 7: realizable and not vacuous.
    let done = with_revisions(&revised, &p.revisions).unwrap();
    let report = check::check_source(&done, Path::new("paper_example1.toml")).unwrap();
    assert!(report.realizable, "point 7: realizable");
    assert!(!report.vacuous, "point 7: not vacuous");
}

#[test]
fn slugs_files_get_no_proposals() {
    let src = "[INPUT]\na\n\n[OUTPUT]\nb\n\n[SYS_TRANS]\n!b'\n\n[SYS_LIVENESS]\nb\n";
    let loaded = check::load(src, Path::new("t.structuredslugs")).unwrap();
    let cs = counter(&loaded);
    let g = game(&loaded);
    assert!(deadlock_proposals(&loaded, &g, &cs).unwrap().is_empty());
    assert!(
        livelock_proposal(&loaded, &g, &cs, &[], &[])
            .unwrap()
            .is_none()
    );
}
