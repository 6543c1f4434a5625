//! A debugging session driven from the keyboard, headless: the paper's example frame by frame,
//! the help, accepting revisions round after round on every spec, the revisions list, and random
//! keys.
//!
//! Frames are drawn into ratatui's TestBackend; the helpers the UI tests share are in
//! `tests/tui_common/`.

use specmend::tui::app::{App, Effect, Key};
use std::path::{Path, PathBuf};

mod tui_common;
use tui_common::{
    carry_out, door_grid_robot_to_blame, frame, opened, opened_with, press, settle_verdict, spec,
    text,
};

#[test]
fn paper_example_first_frame() {
    let app = opened("paper_example1.toml", "dark");
    insta::assert_snapshot!(text(&frame(&app, 100, 30)));
}

#[test]
fn paper_example_help_overlay() {
    let mut app = opened("paper_example1.toml", "dark");
    press(&mut app, Key::Char('?'));
    insta::assert_snapshot!(text(&frame(&app, 100, 30)));
    press(&mut app, Key::Char('x'));
    assert!(!app.help, "any key closes the help");
}

#[test]
fn paper_example_after_accepting_the_deadlock_revision_shows_the_livelock() {
    let mut app = opened("paper_example1.toml", "dark");
    press(&mut app, Key::Enter);
    press(&mut app, Key::Char(' '));
    assert_eq!(app.accepted.len(), 1);
    assert_eq!(app.round(), 2);
    press(&mut app, Key::Enter);
    let shown = text(&frame(&app, 100, 30));
    assert!(
        shown.contains("[x] deadlock: When within 2.2 m of r2"),
        "{shown}"
    );
    assert!(shown.contains("[ ] livelock:"), "{shown}");
    insta::assert_snapshot!(shown);
    // Accepting the livelock revision too makes it realizable: Algorithm 1 by keyboard.
    press(&mut app, Key::Down);
    press(&mut app, Key::Char(' '));
    let a = app.analysis.as_ref().unwrap();
    assert!(a.report.realizable && !a.report.vacuous);
    insta::assert_snapshot!(text(&frame(&app, 100, 30)));
}

/// Any sequence of keys, in any mode, at any size, draws a frame and never panics:
/// pseudo-random keys (a fixed seed) on each grid spec, on a continuous one and on a task
/// whose round has a diagnosis (the why view), frames between them at sizes from below the
/// minimum to large.
#[test]
fn random_keys_never_break_the_ui() {
    let keys = [
        Key::Char(' '),
        Key::Char('j'),
        Key::Char('k'),
        Key::Char('g'),
        Key::Char('0'),
        Key::Char('p'),
        Key::Char('o'),
        Key::Char('1'),
        Key::Char('2'),
        Key::Char('9'),
        Key::Char('s'),
        Key::Char('t'),
        Key::Char('?'),
        Key::Char('c'),
        Key::Char('x'),
        Key::Char('y'),
        Key::Char('e'),
        Key::Up,
        Key::Down,
        Key::Left,
        Key::Right,
        Key::Enter,
        Key::Esc,
    ];
    let sizes = [(80, 24), (60, 20), (120, 40), (81, 25)];
    let specs = [
        ("paper_example1.toml", 400),
        ("door_grid.toml", 400),
        ("factory_grid.toml", 400),
        ("patrol_grid.toml", 400),
        ("door_double_integrator.toml", 120),
    ];
    let run = |mut app: App, presses: usize| {
        let mut seed: u64 = 0x5eed;
        for i in 0..presses {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let key = keys[(seed >> 33) as usize % keys.len()];
            let effect = app.key(key);
            carry_out(&mut app, effect);
            let (w, h) = sizes[i % sizes.len()];
            let _ = frame(&app, w, h);
        }
    };
    for (name, presses) in specs {
        run(opened(name, "dark"), presses);
    }
    // A task with a diagnosis, so the why view is in the mix.
    let path = PathBuf::from("specs/door_grid.toml");
    run(opened_with(door_grid_robot_to_blame(), path, "dark"), 400);
}

/// A continuous livelock (the unicycle door whose only goal is the room, the door possibly
/// closed forever): the paper has no livelock revision for continuous models, so the
/// revisions panel offers assumptions mined from the counterstrategy, and the execution goes
/// around the livelock.
#[test]
fn a_continuous_livelock_is_explained_in_the_ui() {
    let (source, _) = spec("door_unicycle.toml");
    let livelock = source.replace(
        r#"liveness = ["door_closed | room", "door_closed | home", "!door_closed | home"]"#,
        r#"liveness = ["room"]"#,
    );
    assert_ne!(source, livelock);
    let mut app = opened_with(livelock, PathBuf::from("specs/door_unicycle.toml"), "dark");
    let proposals = app.analysis.as_ref().unwrap().proposals.clone();
    assert!(!proposals.is_empty(), "a livelock revision is proposed");
    assert!(
        proposals
            .iter()
            .all(|p| p.cause == specmend::revision::Cause::Mined),
        "{proposals:?}"
    );
    let shown = text(&frame(&app, 110, 36));
    assert!(shown.contains("[ ] mined: "), "{shown}");
    let trace = app
        .analysis
        .as_ref()
        .unwrap()
        .trace
        .clone()
        .expect("an execution");
    assert!(
        matches!(
            trace.ending,
            specmend::strategy::trace::Ending::Livelock { .. }
        ),
        "{:?}",
        trace.ending
    );
    press(&mut app, Key::Char('g'));
    assert!(text(&frame(&app, 110, 36)).contains("livelock: the steps from"));
}

/// The first frame of every grid spec in `specs/` (continuous ones take seconds to solve and
/// are covered by the library's tests).
/// Every spec in `specs/`, debugged to realizable by keyboard as a new user would: the
/// first frame; `g` (the deadlock, or the start of the livelock cycle); then round after
/// round, `space` on the first proposal not yet accepted, until the task is realizable and
/// not vacuous. A frame of each round is a snapshot. Later rounds of continuous models skip
/// the execution (the worker computes it after the verdict; here it would only add time).
#[test]
fn every_spec_is_debugged_to_realizable_by_keyboard() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs");
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .collect();
    names.sort();
    assert!(names.len() >= 7, "{names:?}");
    for name in &names {
        let mut app = opened(name, "dark");
        insta::assert_snapshot!(format!("{name}-first"), text(&frame(&app, 110, 36)));
        if app.analysis.as_ref().unwrap().trace.is_some() {
            press(&mut app, Key::Char('g'));
            insta::assert_snapshot!(format!("{name}-jump"), text(&frame(&app, 110, 36)));
        }
        let mut round = 1;
        while !app.analysis.as_ref().unwrap().report.realizable {
            assert!(
                round <= 4,
                "{name}: still unrealizable after {round} rounds"
            );
            let entries = app.entries();
            let next = entries
                .iter()
                .position(|e| !e.accepted)
                .unwrap_or_else(|| panic!("{name}: round {round} proposes nothing"));
            while app.selected < next {
                press(&mut app, Key::Down);
            }
            while app.selected > next {
                press(&mut app, Key::Up);
            }
            assert_eq!(app.key(Key::Char(' ')), Effect::Synthesize);
            settle_verdict(&mut app);
            round += 1;
            insta::assert_snapshot!(format!("{name}-round{round}"), text(&frame(&app, 110, 36)));
        }
        assert!(!app.analysis.as_ref().unwrap().report.vacuous, "{name}");
    }
}

/// A long revisions list scrolls to keep the selected entry in view (here at 80×24, with
/// twelve accepted entries above this round's proposal).
#[test]
fn the_revisions_list_scrolls_to_the_selected_entry() {
    let mut app = opened("paper_example1.toml", "dark");
    let proposal = app.analysis.as_ref().unwrap().proposals[0].clone();
    for k in 0..12 {
        let mut p = proposal.clone();
        p.explanation = format!("entry number {k}");
        app.accepted.push(p);
    }
    let top = text(&frame(&app, 80, 24));
    assert!(
        top.contains("entry number 0") && !top.contains("↑ more above"),
        "{top}"
    );
    for _ in 0..12 {
        press(&mut app, Key::Down);
    }
    assert_eq!(app.selected, 12);
    let bottom = text(&frame(&app, 80, 24));
    assert!(bottom.contains("When within 2.2 m of r2"), "{bottom}");
    assert!(
        bottom.contains("↑ more above") && !bottom.contains("entry number 0"),
        "{bottom}"
    );
    // Expanded, the selected entry shows from its first line.
    press(&mut app, Key::Enter);
    let expanded = text(&frame(&app, 80, 24));
    assert!(
        expanded.contains("[ ] deadlock: When within 2.2 m of r2"),
        "{expanded}"
    );
    assert!(expanded.contains("[env] safety  x1 -> !sen'"), "{expanded}");
}

/// While a toggle's re-synthesis runs, the accepted proposal is listed once (as accepted).
#[test]
fn an_accepted_proposal_is_listed_once_while_the_next_round_runs() {
    let mut app = opened("factory_grid.toml", "dark");
    let before = app.entries().len();
    assert_eq!(app.key(Key::Char(' ')), Effect::Synthesize);
    let entries = app.entries();
    assert_eq!(entries.len(), before, "no entry is duplicated");
    assert!(entries[0].accepted && !entries[1].accepted);
}

/// `q` inside the help, the cell selection, play mode and the why view leaves that mode,
/// not the app.
#[test]
fn q_leaves_a_mode_not_the_app() {
    let mut app = opened("paper_example1.toml", "dark");
    press(&mut app, Key::Char('?'));
    assert!(app.help);
    assert_eq!(app.key(Key::Char('q')), Effect::None);
    assert!(!app.help);
    press(&mut app, Key::Char('s'));
    assert!(app.cursor.is_some());
    assert_eq!(app.key(Key::Char('q')), Effect::None);
    assert!(app.cursor.is_none());
    press(&mut app, Key::Char('p'));
    assert!(app.play.is_some(), "{:?}", app.message);
    assert_eq!(app.key(Key::Char('q')), Effect::None);
    assert!(app.play.is_none());
    // The why view: `the_why_view_when_the_robot_is_to_blame`.
    assert_eq!(app.key(Key::Char('q')), Effect::Quit, "the main view quits");
}
