//! Executions walked on demand (`strategy::trace::explored_trace`) are plays of the
//! counterstrategy: every step follows a successor of a command that breaks no guarantee, the
//! first is an initial state, and the ending holds (a deadlock state last, or a lasso whose
//! last state repeats the cycle's first). Checked on a continuous deadlock, a continuous
//! livelock and a grid task walked instead of extracted.

use specmend::check::{self, DEFAULT_NODE_BUDGET};
use specmend::strategy::counter::OutcomeKind;
use specmend::strategy::trace::{Ending, explored_trace};
use std::path::PathBuf;

fn walked(name: &str, edit: impl Fn(String) -> String) -> (Ending, usize) {
    let path = PathBuf::from(format!("{}/specs/{name}", env!("CARGO_MANIFEST_DIR")));
    let source = edit(std::fs::read_to_string(&path).unwrap());
    let loaded = check::load(&source, &path).unwrap();
    let mut explorer = check::explorer(&loaded, DEFAULT_NODE_BUDGET, usize::MAX).unwrap();
    let trace = explored_trace(&loaded, &mut explorer)
        .unwrap()
        .expect("an execution");
    assert!(trace.explored);
    let cs = explorer.strategy();
    let ids: Vec<usize> = trace.steps.iter().map(|s| s.state).collect();
    assert!(
        cs.states[ids[0]].initial,
        "{name}: starts in an initial state"
    );
    for pair in ids.windows(2) {
        let from = &cs.states[pair[0]];
        assert!(
            from.expanded && !from.deadlock,
            "{name}: a step leaves a deadlock"
        );
        let followed = from.moves.iter().any(|m| {
            !m.breaks_safety
                && m.outcomes
                    .iter()
                    .any(|o| o.kind == OutcomeKind::Successor(pair[1]))
        });
        assert!(followed, "{name}: {} -> {} is not a play", pair[0], pair[1]);
    }
    let last = *ids.last().unwrap();
    match &trace.ending {
        Ending::Deadlock { .. } => assert!(cs.states[last].deadlock, "{name}: ends in a deadlock"),
        Ending::Livelock { cycle_start, .. } => {
            assert_eq!(ids[*cycle_start], last, "{name}: the lasso closes");
            assert!(*cycle_start < ids.len() - 1);
        }
    }
    (trace.ending, ids.len())
}

#[test]
fn explored_executions_are_plays_of_the_counterstrategy() {
    let (ending, _) = walked("door_double_integrator.toml", |s| s);
    assert!(matches!(ending, Ending::Deadlock { .. }), "{ending:?}");

    let (ending, _) = walked("door_unicycle.toml", |s| {
        let only_room = s.replace(
            r#"liveness = ["door_closed | room", "door_closed | home", "!door_closed | home"]"#,
            r#"liveness = ["room"]"#,
        );
        assert_ne!(s, only_room);
        only_room
    });
    assert!(matches!(ending, Ending::Livelock { .. }), "{ending:?}");

    let (ending, steps) = walked("factory_grid.toml", |s| s);
    assert!(matches!(ending, Ending::Deadlock { .. }), "{ending:?}");
    assert!(steps >= 2);
}
