//! Hand-made games with answers derived by hand, through the public engine API.

use specmend::check::check_game;
use specmend::ir::logic::{Formula, Game, InitRule, Owner, Variable};

/// Input `a`, output `b`, `G(b' <-> a')`, sys goal `GF b`, env goals as given.
fn follower(
    env_liveness: Vec<specmend::ir::logic::F>,
    env_safety: Vec<specmend::ir::logic::F>,
) -> Game {
    Game {
        variables: vec![
            Variable::boolean("a", Owner::Env),
            Variable::boolean("b", Owner::Sys),
        ],
        env_init: vec![],
        sys_init: vec![],
        env_safety,
        sys_safety: vec![Formula::iff(Formula::bit(1, true), Formula::bit(0, true))],
        env_liveness,
        sys_liveness: vec![Formula::bit(1, false)],
        motion: None,
        init_rule: InitRule::Slugs,
        origins: Default::default(),
        labels: Default::default(),
    }
}

#[test]
fn follower_wins_when_env_must_raise_a() {
    let r = check_game(&follower(vec![Formula::bit(0, false)], vec![]), 1 << 20).unwrap();
    assert!(r.realizable);
    assert!(!r.vacuous);
}

#[test]
fn follower_loses_without_assumption() {
    let r = check_game(&follower(vec![], vec![]), 1 << 20).unwrap();
    assert!(!r.realizable);
}

#[test]
fn assumption_the_env_cannot_keep_is_vacuous() {
    // The env must keep `a` false forever yet raise it infinitely often: no environment can.
    let g = follower(
        vec![Formula::bit(0, false)],
        vec![Formula::not(Formula::bit(0, true))],
    );
    let r = check_game(&g, 1 << 20).unwrap();
    assert!(r.realizable);
    assert!(r.vacuous);
}
