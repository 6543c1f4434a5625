//! The system step's joint relation (`SymbolicGame::joint_relation`): where `ρe` is no
//! larger than `ρs`, the system step runs on `ρe ∧ ρs`, which cuts its result to the
//! environment's legal next inputs. The predecessor must not change: these tests compare
//! `CPre` and the verdict with the joint relation and without it, on a request/acknowledge
//! handshake of the shape of GenBuf (where the joint relation is used), and check that a
//! game whose `ρe` dominates does not get one.

use biodivine_lib_bdd::Bdd;
use specmend::game::SymbolicGame;
use std::path::Path;

/// `n` clients hold a request until it is acknowledged and drop it after; the robot
/// acknowledges only a pending request, one client at a time, none while a client before it
/// waits, and must serve every client infinitely often. With `strict`, an acknowledgement must follow a request at once, which
/// the robot cannot do for two clients asking together (unrealizable).
fn handshake(n: usize, strict: bool) -> String {
    let mut lines = vec!["[INPUT]".to_string()];
    lines.extend((0..n).map(|i| format!("req{i}")));
    lines.push("[OUTPUT]".into());
    lines.extend((0..n).map(|i| format!("ack{i}")));
    lines.push("[ENV_INIT]".into());
    lines.extend((0..n).map(|i| format!("! req{i}")));
    lines.push("[SYS_INIT]".into());
    lines.extend((0..n).map(|i| format!("! ack{i}")));
    lines.push("[ENV_TRANS]".into());
    for i in 0..n {
        lines.push(format!("| ! & req{i} ! ack{i} req{i}'"));
        lines.push(format!("| ! ack{i} ! req{i}'"));
    }
    lines.push("[SYS_TRANS]".into());
    for i in 0..n {
        lines.push(format!("| ! ack{i}' req{i}"));
        if strict {
            lines.push(format!("| ! & req{i} ! ack{i} ack{i}'"));
        }
        for k in i + 1..n {
            lines.push(format!("| ! ack{i}' ! ack{k}'"));
            lines.push(format!("| ! ack{k}' ! & req{i} ! ack{i}"));
        }
    }
    lines.push("[ENV_LIVENESS]".into());
    lines.extend((0..n).map(|i| format!("| ! req{i} ack{i}")));
    lines.push("[SYS_LIVENESS]".into());
    lines.extend((0..n).map(|i| format!("| ! req{i} ack{i}")));
    lines.join("\n") + "\n"
}

fn game(text: &str) -> SymbolicGame {
    let loaded = specmend::load::load(text, Path::new("handshake.slugsin")).unwrap();
    SymbolicGame::new(&loaded.game, 1 << 24).unwrap()
}

/// Targets over next-state bits: every cube fixing three current bits, primed, and their
/// pairwise unions.
fn targets(g: &SymbolicGame) -> Vec<Bdd> {
    let bits = g.enc.current_bits().to_vec();
    let mut cubes = Vec::new();
    for (k, window) in bits.windows(3).enumerate() {
        let mut cube = g.enc.set.mk_true();
        for (j, &bit) in window.iter().enumerate() {
            let literal = if (k >> j) & 1 == 1 {
                g.enc.set.mk_var(bit)
            } else {
                g.enc.set.mk_not_var(bit)
            };
            cube = cube.and(&literal);
        }
        cubes.push(cube);
    }
    let mut out: Vec<Bdd> = cubes.iter().map(|c| g.enc.prime(c)).collect();
    for pair in cubes.windows(2) {
        out.push(g.enc.prime(&pair[0].or(&pair[1])));
    }
    out
}

#[test]
fn the_joint_relation_keeps_every_predecessor() {
    for strict in [false, true] {
        let joint = game(&handshake(4, strict));
        assert!(
            joint.joint_parts.is_some(),
            "the handshake's ρe ({} nodes) is smaller than its ρs ({} nodes)",
            joint.rho_e_parts.nodes(),
            joint.rho_s_parts.nodes()
        );
        let mut separate = joint.clone();
        separate.joint_parts = None;
        for target in targets(&joint) {
            assert_eq!(
                joint.cpre(&target).unwrap(),
                separate.cpre(&target).unwrap()
            );
        }
        let win = joint.solve().unwrap().win;
        assert_eq!(win, separate.solve().unwrap().win);
        let realizable = joint.initial_verdict(&win).unwrap().realizable;
        assert_eq!(realizable, !strict, "strict = {strict}");
    }
}

#[test]
fn a_game_whose_environment_relation_dominates_keeps_them_apart() {
    // One output and many inputs bound to each other: ρe is the larger relation.
    let mut lines = vec!["[INPUT]".to_string()];
    lines.extend((0..6).map(|i| format!("e{i}")));
    lines.push("[OUTPUT]".into());
    lines.push("s".into());
    lines.push("[ENV_TRANS]".into());
    for i in 0..5 {
        lines.push(format!("| ! e{i}' e{}'", i + 1));
        lines.push(format!("| ! e{i} | e{i}' s"));
    }
    lines.push("[SYS_TRANS]".into());
    lines.push("| ! e0 s'".into());
    let g = game(&(lines.join("\n") + "\n"));
    assert!(g.rho_e_parts.nodes() > g.rho_s_parts.nodes());
    assert!(g.joint_parts.is_none());
}
