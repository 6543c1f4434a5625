//! What the terminal UI says about the result on screen: a status message that speaks of
//! the result is cleared once another job or result makes it stale (one that tells of
//! something done stays), and a vacuous task is explained in the why view, not called
//! "nothing to explain".

use specmend::tui::app::{App, Effect, Key, Msg};
use std::path::PathBuf;

mod tui_common;
use tui_common::{frame, press_settled, settle, spec, text};

fn opened(name: &str) -> App {
    tui_common::opened(name, "dark")
}

/// The patrol task made vacuous: when the robot stays in the left dock the environment must
/// both set and clear `bay_busy`, so the robot wins by staying there.
fn vacuous_patrol() -> String {
    let (source, _) = spec("patrol_grid.toml");
    let stuck =
        "safety = [\"dock_left & stay -> bay_busy'\", \"dock_left & stay -> !bay_busy'\"]\n";
    let patched = source.replacen(
        "liveness = [\"!bay_busy\"]",
        &format!("{stuck}liveness = [\"!bay_busy\"]"),
        1,
    );
    assert_ne!(
        patched, source,
        "the patrol task has its environment liveness"
    );
    patched
}

#[test]
fn a_message_about_the_result_is_cleared_by_the_next_result() {
    let mut app = opened("patrol_grid.toml");
    assert!(app.analysis.as_ref().unwrap().report.realizable);
    app.key(Key::Char('f'));
    assert_eq!(
        app.message.as_deref(),
        Some("the task is realizable: no failure to jump to")
    );
    // The file is saved unrealizable: the old word on the result must go.
    let (unrealizable, _) = spec("paper_example1.toml");
    let effect = app.update(Msg::FileRead(Ok(unrealizable.into())));
    assert_eq!(effect, Effect::Synthesize);
    settle(&mut app);
    assert!(!app.analysis.as_ref().unwrap().report.realizable);
    assert_eq!(app.message, None, "a stale message stays");
    let shown = text(&frame(&app, 120, 32));
    assert!(!shown.contains("no failure to jump to"), "{shown}");
}

#[test]
fn nothing_to_cancel_goes_when_a_job_starts() {
    let mut app = opened("paper_example1.toml");
    app.key(Key::Char('c'));
    assert_eq!(app.message.as_deref(), Some("nothing to cancel"));
    assert_eq!(app.key(Key::Char(' ')), Effect::Synthesize);
    let _job = app.job();
    assert_eq!(app.message, None, "\"nothing to cancel\" while a job runs");
}

#[test]
fn a_message_of_something_done_stays_across_results() {
    let mut app = opened("paper_example1.toml");
    app.key(Key::Char('t'));
    let theme = app.message.clone().expect("the theme is said");
    assert!(theme.starts_with("theme: "), "{theme}");
    press_settled(&mut app, Key::Char(' '));
    assert_eq!(app.message.as_deref(), Some(theme.as_str()));
}

#[test]
fn a_vacuous_task_is_explained_in_the_why_view() {
    let source = vacuous_patrol();
    let mut app = tui_common::opened_with(source, PathBuf::from("vacuous.toml"), "dark");
    let a = app.analysis.as_ref().unwrap();
    assert!(a.report.realizable && a.report.vacuous, "{:?}", a.report);
    let (why, _) = app
        .why_shown()
        .expect("the why view opens on a vacuous task");
    let core: Vec<&str> = why
        .diagnosis
        .core
        .iter()
        .map(|l| l.formula.as_str())
        .collect();
    assert!(
        core.iter().any(|f| f.starts_with("dock_left & stay")),
        "the core names the assumptions the robot breaks: {core:?}"
    );
    let shown = text(&frame(&app, 120, 40));
    assert!(shown.contains("vacuous"), "{shown}");
    assert!(shown.contains("dock_left & stay"), "{shown}");
    // Closed and opened again with `y`: not "nothing to explain".
    app.key(Key::Esc);
    app.key(Key::Char('y'));
    assert!(app.why_shown().is_some(), "{:?}", app.message);
}
