//! What the headless UI tests share (`tests/tui_*.rs`): a spec of `specs/`, an app with its
//! first analysis done as the worker would do it, keys carried out as the runtime would, a
//! frame drawn into ratatui's TestBackend and its text, compared with committed snapshots
//! (`tests/snapshots/`; CI fails on a missing one), and the task variants several of them
//! edit.
// Each test crate uses its own part of this module.
#![allow(dead_code)]

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use specmend::tui::app::{App, Effect, Key};
use specmend::tui::theme::Theme;
use specmend::tui::view;
use specmend::tui::worker::Update;
use std::path::PathBuf;

pub fn spec(name: &str) -> (String, PathBuf) {
    let path = PathBuf::from(format!("{}/specs/{name}", env!("CARGO_MANIFEST_DIR")));
    (std::fs::read_to_string(&path).unwrap(), path)
}

/// An app with its first analysis done (synchronously, as the worker would).
pub fn opened(name: &str, theme: &str) -> App {
    let (source, _) = spec(name);
    // A relative path, so error messages in the frames do not depend on the checkout.
    opened_with(source, PathBuf::from(format!("specs/{name}")), theme)
}

/// [`opened`] on a text of the test's own, named by `path`.
pub fn opened_with(source: String, path: PathBuf, theme: &str) -> App {
    let name = path.display().to_string();
    let mut app = App::new(source, path, name, Theme::named(theme).unwrap());
    app.show_times = false;
    // A new app is a new UI, with a worker of its own.
    ANALYST.with(|analyst| *analyst.borrow_mut() = Default::default());
    settle(&mut app);
    app
}

thread_local! {
    /// The test thread's worker state: one analyst kept across jobs, as the worker keeps its
    /// own (a session of the file's current text, whose rounds it counts).
    static ANALYST: std::cell::RefCell<specmend::tui::analysis::Analyst> =
        std::cell::RefCell::new(specmend::tui::analysis::Analyst::default());
}

/// Runs the pending job the way the worker does (with the app's node and state budgets, in
/// the analyst the thread keeps across jobs).
pub fn settle(app: &mut App) {
    ANALYST.with(|analyst| settle_in(app, &mut analyst.borrow_mut(), true));
}

/// [`settle`] up to the verdict and revisions: a continuous model's execution, which the
/// worker computes after them, is left out (it would only add time).
pub fn settle_verdict(app: &mut App) {
    ANALYST.with(|analyst| settle_in(app, &mut analyst.borrow_mut(), false));
}

fn settle_in(app: &mut App, analyst: &mut specmend::tui::analysis::Analyst, with_execution: bool) {
    let job = app.job();
    let limits = specmend::session::Limits::new(job.node_budget, job.state_budget);
    match analyst.analyse(&job.source, &job.path, &job.decisions, limits, &|_| {}) {
        Ok(analysis) => {
            let pending = analysis.pending;
            app.finished(job.generation, Update::Analysis(Ok(Box::new(analysis))));
            if pending && with_execution {
                let execution = analyst.execution().map_err(|e| e.to_string());
                app.finished(job.generation, Update::Execution(execution));
            }
        }
        Err(e) => {
            app.finished(job.generation, Update::Analysis(Err(e.to_string())));
        }
    }
}

/// A key; a re-synthesis it asks for is run at once ([`settle`]).
pub fn press_settled(app: &mut App, key: Key) -> Effect {
    let effect = app.key(key);
    if effect == Effect::Synthesize {
        settle(app);
    }
    effect
}

pub fn frame(app: &App, width: u16, height: u16) -> Buffer {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
    terminal.draw(|f| view::draw(f, app)).unwrap();
    terminal.backend().buffer().clone()
}

pub fn text(buffer: &Buffer) -> String {
    let area = buffer.area;
    let mut out = String::new();
    for y in 0..area.height {
        let line: String = (0..area.width)
            .map(|x| buffer[(x, y)].symbol().to_string())
            .collect();
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

pub fn press(app: &mut App, key: Key) {
    let effect = app.key(key);
    carry_out(app, effect);
}

/// Carries out an effect as the runtime would, synchronously: a job, or the play mode's
/// expansions (what the expander thread does), whose answer may ask for more.
pub fn carry_out(app: &mut App, effect: Effect) {
    match effect {
        Effect::Synthesize => settle(app),
        Effect::Expand(states) => {
            let counter = app.analysis.as_ref().unwrap().counter.clone().unwrap();
            let update = specmend::tui::worker::expand(&counter, &states);
            let next = app.finished(0, update);
            carry_out(app, next);
        }
        Effect::Quit
        | Effect::Write
        | Effect::WriteAlternative
        | Effect::WriteAndQuit
        | Effect::Edit { .. }
        | Effect::Cancel
        | Effect::None => {}
    }
}

/// `text` with `from` replaced by `to` (which must be in it).
pub fn replaced(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "`{from}` is in the text");
    text.replace(from, to)
}

/// The door grid with `from` replaced by `to` in its text.
pub fn door_grid_with(from: &str, to: &str) -> String {
    replaced(&spec("door_grid.toml").0, from, to)
}

/// The robot is to blame: the door grid's robot may never enter the door, which is on the
/// only way to room B. `specmend why` says so with the core `!door'` and `B`.
pub fn door_grid_robot_to_blame() -> String {
    door_grid_with(
        r#"safety = ["!door_open' -> !door'"]"#,
        r#"safety = ["!door'"]"#,
    )
}
