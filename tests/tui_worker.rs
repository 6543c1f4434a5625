//! Synthesis off the UI thread: the real worker and watcher through `update`, cancellation, the
//! expander of play mode, and the budgets' messages.
//!
//! Frames are drawn into ratatui's TestBackend; the helpers the UI tests share are in
//! `tests/tui_common/`.

use specmend::tui::app::{App, Effect, Key};
use specmend::tui::theme::Theme;
use specmend::tui::worker::Update;
use std::path::PathBuf;

mod tui_common;
use tui_common::{carry_out, door_grid_with, frame, opened, press, replaced, settle, spec, text};

/// A task too large for the node budget is an error in its panel (the engine's message), not
/// a frozen UI; with the last good result on screen when there is one.
#[test]
fn the_node_budget_message_is_shown() {
    let mut app = opened("factory_grid.toml", "dark");
    assert!(app.analysis.is_some());
    app.node_budget = 10;
    press(&mut app, Key::Char('r'));
    let shown = text(&frame(&app, 110, 36));
    assert!(shown.contains("node budget of 10 nodes"), "{shown}");
    assert!(
        shown.contains("error below: the last good result is shown"),
        "{shown}"
    );
    assert!(
        shown.contains("When within"),
        "the last good revisions stay: {shown}"
    );
}

/// A job for the real worker.
fn worker_job(generation: u64, name: &str) -> specmend::tui::worker::Job {
    let (source, path) = spec(name);
    specmend::tui::worker::Job {
        generation,
        source: source.into(),
        path,
        decisions: Default::default(),
        node_budget: specmend::check::DEFAULT_NODE_BUDGET,
        state_budget: specmend::session::DEFAULT_STATE_BUDGET,
    }
}

/// The next analysis the worker reports for `generation`.
fn worker_analysis(
    worker: &specmend::tui::worker::Worker,
    generation: u64,
) -> Result<Box<specmend::tui::analysis::Analysis>, String> {
    loop {
        let done = worker.results.recv().unwrap();
        if let (g, Update::Analysis(result)) = (done.generation, done.update)
            && g == generation
        {
            return result;
        }
    }
}

/// Cancelling the UI's background synthesis, with the real worker thread. Each job has its
/// own cancellation token, so this runs beside the other tests of this binary: the factory
/// unicycle (minutes in a debug build) is cancelled after its first progress report and ends
/// with "cancelled" instead of a verdict; the next job runs; a newer job stops exactly the
/// running one, and a finished job's counterstrategy stays usable after later cancels.
#[test]
fn a_cancelled_synthesis_stops_and_the_next_one_runs() {
    use specmend::tui::worker::Worker;
    let worker = Worker::start(|| {});
    worker.submit(worker_job(1, "factory_unicycle.toml"));
    let first = worker.results.recv().unwrap();
    assert_eq!(first.generation, 1);
    assert!(
        matches!(first.update, Update::Stage(_)),
        "a progress report first"
    );
    worker.cancel();
    let error = worker_analysis(&worker, 1).err().expect("no verdict");
    assert!(error.contains("cancelled"), "{error}");

    worker.submit(worker_job(2, "door_grid.toml"));
    let door = worker_analysis(&worker, 2).expect("the next job is not cancelled");
    assert!(!door.report.realizable);
    let counter = door.counter.clone().expect("a counterstrategy to play");

    // A newer job supersedes the running one: the factory unicycle is stopped, not finished,
    // and the newer job's verdict follows. It is first allowed to reach the game, whose
    // progress is reported in predecessor steps.
    worker.submit(worker_job(4, "factory_unicycle.toml"));
    loop {
        let done = worker.results.recv().unwrap();
        assert_eq!(done.generation, 4);
        match done.update {
            Update::Stage(what) if what.starts_with("solving the game: ") => {
                assert!(what.ends_with(" steps"), "{what}");
                break;
            }
            Update::Stage(_) => {}
            _ => panic!("job 4 ended before its progress was reported"),
        }
    }
    worker.submit(worker_job(5, "paper_example1.toml"));
    let superseded = worker_analysis(&worker, 4).err();
    assert!(superseded.is_some_and(|e| e.contains("cancelled")));
    let newer = worker_analysis(&worker, 5).expect("the newer job runs");
    assert!(!newer.report.realizable);

    // Job 2 finished before the cancels: its game still computes (the play mode's
    // expansions and broken guarantees run on it), so its token was not cancelled.
    let game = counter.explorer.lock().unwrap().game();
    assert!(!game.ops.control.is_cancelled());
    game.env_can_force()
        .expect("a finished job's token is never cancelled");
}

/// Two sessions in one process: cancelling one stops its fixpoint at the next BDD operation
/// and leaves the other alone.
#[test]
fn cancelling_one_session_leaves_another_running() {
    use specmend::session::{Limits, Session};
    let (source, path) = spec("door_grid.toml");
    let open = || {
        Session::open(
            source.clone(),
            path.clone(),
            Limits::default(),
            &mut |_, _| {},
        )
        .unwrap()
    };
    let (mut cancelled, mut other) = (open(), open());
    cancelled.limits().control.cancel();
    let error = cancelled
        .round(&|_| {})
        .expect_err("the cancelled round fails");
    assert!(error.to_string().contains("cancelled"), "{error}");
    let round = other
        .round(&|_| {})
        .expect("the other session is not cancelled");
    assert!(!round.report.realizable);
    assert!(!round.proposals.is_empty());
}

/// Feeds the worker's updates to the app through [`App::update`] until the latest job's
/// result (and a continuous model's execution) is on screen.
fn pump(app: &mut App, worker: &specmend::tui::worker::Worker) {
    use specmend::tui::app::Msg;
    loop {
        let done = worker
            .results
            .recv_timeout(std::time::Duration::from_secs(600))
            .expect("the worker answers");
        assert_eq!(app.update(Msg::Worker(done)), Effect::None);
        let pending = app.analysis.as_ref().is_some_and(|a| a.pending);
        if !app.busy && !pending {
            return;
        }
    }
}

/// A whole session through the one entry point the binary's loop uses, [`App::update`], with
/// the real worker and the real file watcher (the terminal aside): the first analysis, a
/// revision accepted by key, a click on the map, and an edit saved on disk, each message
/// returning the effect the runtime carries out.
#[test]
fn a_session_runs_through_update_with_the_real_worker_and_watcher() {
    use specmend::tui::app::Msg;
    use specmend::tui::worker::Worker;
    let dir = std::env::temp_dir().join(format!("specmend-tui-update-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("task.toml");
    let (source, _) = spec("paper_example1.toml");
    std::fs::write(&file, &source).unwrap();
    let mut app = App::new(
        source.clone(),
        file.clone(),
        "task.toml".into(),
        Theme::default_theme(),
    );
    let worker = Worker::start(|| {});
    let watch = specmend::tui::watch::watch(&file).unwrap();
    worker.submit(app.job());
    pump(&mut app, &worker);
    let first = app.analysis.as_ref().unwrap();
    assert!(!first.report.realizable);
    assert!(!first.proposals.is_empty());

    // `space` accepts the selected proposal; the runtime starts the job it asks for.
    assert_eq!(app.update(Msg::Key(Key::Char(' '))), Effect::Synthesize);
    worker.submit(app.job());
    pump(&mut app, &worker);
    assert_eq!(app.accepted.len(), 1);
    let second = app.analysis.as_ref().unwrap();
    assert!(!second.report.realizable, "the livelock round");
    assert!(second.proposals.iter().all(|p| !app.accepted.contains(p)));

    // A click on the map selects the cell.
    assert_eq!(app.update(Msg::ClickCell { row: 1, col: 2 }), Effect::None);
    assert_eq!(app.cursor, Some((1, 2)));
    assert_eq!(app.update(Msg::Key(Key::Esc)), Effect::None);

    // An edit saved on disk: the watcher reports it, the message asks for a job. Without the
    // robot's goal the task is realizable, the accepted revision included.
    let relaxed = source.replace("liveness = [\"r2\"]", "liveness = []");
    assert_ne!(relaxed, source);
    std::fs::write(dir.join("task.toml.tmp"), &relaxed).unwrap();
    std::fs::rename(dir.join("task.toml.tmp"), &file).unwrap();
    watch
        .changes
        .recv_timeout(std::time::Duration::from_secs(10))
        .expect("the watcher reports the save");
    assert_eq!(app.update(Msg::FileChanged), Effect::Synthesize);
    worker.submit(app.job());
    pump(&mut app, &worker);
    assert!(app.error.is_none(), "{:?}", app.error);
    assert_eq!(*app.source, *relaxed);
    assert!(app.analysis.as_ref().unwrap().report.realizable);
    // Nothing changed since: no job.
    assert_eq!(app.update(Msg::FileChanged), Effect::None);
    // The accepted revision was never written: `q` asks, `d` discards it and quits.
    assert_eq!(app.update(Msg::Key(Key::Char('q'))), Effect::None);
    assert_eq!(app.update(Msg::Key(Key::Char('d'))), Effect::Quit);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Play mode never expands on the UI thread: on a walked (continuous) counterstrategy the
/// states after the current one are asked of the expander ahead; a command taken before the
/// expander answered waits for it, says so, and is replayed when the expansion comes back.
#[test]
fn play_mode_asks_the_expander_for_states_it_has_not_seen() {
    let mut app = opened("door_double_integrator.toml", "dark");
    press(&mut app, Key::Char('0'));
    let Effect::Expand(ahead) = app.key(Key::Char('p')) else {
        panic!("the states after the start are asked for ahead");
    };
    assert!(app.play.as_ref().unwrap().waiting.is_none());
    // The user is faster than the expander: a step into a state it has not expanded waits.
    let key = {
        let counter = app.analysis.as_ref().unwrap().counter.clone().unwrap();
        let explorer = counter.explorer.lock().unwrap();
        let cs = explorer.strategy();
        let at = app.play.as_ref().unwrap().path[0];
        let index = cs.states[at]
            .moves
            .iter()
            .position(|m| {
                !m.breaks_safety
                    && m.successors()
                        .next()
                        .is_some_and(|s| !cs.states[s].expanded)
            })
            .expect("a safe command into a state not yet expanded");
        assert!(index < 9, "reachable by a digit");
        char::from_digit(u32::try_from(index + 1).unwrap(), 10).unwrap()
    };
    let Effect::Expand(states) = app.key(Key::Char(key)) else {
        panic!("a step into a state not yet expanded asks for it");
    };
    let play = app.play.as_ref().unwrap();
    assert_eq!(play.path.len(), 1, "the step waits for the expansion");
    assert_eq!(play.waiting, Some(Key::Char(key)));
    assert!(
        play.said.as_deref().is_some_and(|s| s.contains("choosing")),
        "{:?}",
        play.said
    );
    assert!(states.iter().all(|s| ahead.contains(s)));
    let counter = app.analysis.as_ref().unwrap().counter.clone().unwrap();
    let next = app.finished(0, specmend::tui::worker::expand(&counter, &states));
    let play = app.play.as_ref().unwrap();
    assert_eq!(play.path.len(), 2, "the replayed key took the step");
    assert!(play.waiting.is_none());
    assert!(!play.said.as_deref().is_some_and(|s| s.contains("choosing")));
    // The states after the new one are asked for ahead; answering them moves nothing.
    carry_out(&mut app, next);
    assert_eq!(app.play.as_ref().unwrap().path.len(), 2);
}

/// The door grid without `stay`, its deadlock revision written into the file, loses by a
/// livelock. With a state budget smaller than its 30 initial positions the counterstrategy
/// cannot be listed; the deadlocks are then read symbolically (this used to end in "no
/// counterstrategy" and nothing proposed), so the round still proposes: the zone revision at
/// the door. With the whole counterstrategy the paper's livelock revision applies instead,
/// and the why view stays closed.
#[test]
fn over_the_state_budget_the_deadlocks_are_read_symbolically_in_the_ui() {
    let source = door_grid_with(
        r#"commands = ["N", "S", "E", "W", "stay"]"#,
        r#"commands = ["N", "S", "E", "W"]"#,
    );
    let source = replaced(
        &source,
        r#"liveness = ["door_open"]"#,
        r#"liveness = ["door_open"]
safety = ["x15 & E -> door_open'", "x16 & E -> door_open'"]"#,
    );
    let source = replaced(
        &source,
        r#"safety = ["!door_open' -> !door'"]"#,
        r#"safety = ["!door_open' -> !door'", "!door_open' -> !(x15 & E)'", "!door_open' -> !(x16 & E)'"]"#,
    );
    let path = PathBuf::from("specs/door_grid.toml");
    let mut app = App::new(
        source.clone(),
        path.clone(),
        path.display().to_string(),
        Theme::named("dark").unwrap(),
    );
    app.show_times = false;
    app.state_budget = 20;
    settle(&mut app);
    let a = app.analysis.as_ref().unwrap();
    assert!(!a.report.realizable);
    let formulas: Vec<&str> = a
        .proposals
        .iter()
        .flat_map(|p| p.revisions.iter().map(|r| r.formula.as_str()))
        .collect();
    assert!(
        formulas.contains(&"near(door, 0.75) -> door_open'"),
        "{formulas:?}"
    );
    app.state_budget = specmend::session::DEFAULT_STATE_BUDGET;
    press(&mut app, Key::Char('r'));
    let a = app.analysis.as_ref().unwrap();
    assert!(!a.proposals.is_empty() && a.why.is_none());
    assert_eq!(app.why, None, "the why view stays closed with proposals");
}
