//! The terminal UI, headless: frames drawn from scripted sessions into ratatui's TestBackend
//! and compared with committed snapshots (`tests/snapshots/`; CI fails on a missing one), plus
//! the themes and the styles of the highlighted cells.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use specmend::tui::app::{App, Effect, Key};
use specmend::tui::theme::{self, Glyph, Role, Theme};
use specmend::tui::view;
use specmend::tui::worker::Update;
use std::path::{Path, PathBuf};

mod tui_common;
use tui_common::{frame, opened, opened_with, settle, settle_verdict, spec, text};

fn press(app: &mut App, key: Key) {
    let effect = app.key(key);
    carry_out(app, effect);
}

/// Carries out an effect as the runtime would, synchronously: a job, or the play mode's
/// expansions (what the expander thread does), whose answer may ask for more.
fn carry_out(app: &mut App, effect: Effect) {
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

#[test]
fn every_theme_file_loads_and_a_bad_theme_is_an_error() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("themes");
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let t = Theme::named(path.to_str().unwrap()).unwrap_or_else(|e| panic!("{e}"));
        assert!(!t.name.is_empty());
        seen += 1;
    }
    assert_eq!(seen, theme::BUILT_IN.len(), "every theme file is built in");
    let bad = theme::BUILT_IN[0].1.replace("deadlock = {", "deadlok = {");
    let e = theme::parse(&bad, "bad.toml").unwrap_err();
    assert!(e.contains("unknown role `deadlok`"), "{e}");
    let bad = theme::BUILT_IN[0].1.replace("\"yellow\"", "\"yelow\"");
    assert!(
        theme::parse(&bad, "bad.toml")
            .unwrap_err()
            .contains("unknown colour `yelow`")
    );
    let bad = theme::BUILT_IN[0].1.replace("cut = \"%\"", "cut = \"X\"");
    assert!(
        theme::parse(&bad, "bad.toml")
            .unwrap_err()
            .contains("must differ")
    );
}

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

#[test]
fn stepping_through_the_execution() {
    let mut app = opened("paper_example1.toml", "dark");
    let steps = app
        .analysis
        .as_ref()
        .unwrap()
        .trace
        .as_ref()
        .unwrap()
        .steps
        .len();
    press(&mut app, Key::Char('g'));
    assert_eq!(app.step, steps - 1, "g jumps to the deadlock");
    press(&mut app, Key::Left);
    press(&mut app, Key::Char('0'));
    assert_eq!(app.step, 0);
    press(&mut app, Key::Right);
    assert_eq!(app.step, 1.min(steps - 1));
}

#[test]
fn a_parse_error_keeps_the_last_good_result_on_screen() {
    let mut app = opened("door_grid.toml", "dark");
    let good = app.analysis.as_ref().unwrap().report.realizable;
    app.source = app
        .source
        .replace("liveness = [\"A\", \"B\"]", "liveness = [\"A\", \"B & \"]")
        .into();
    settle(&mut app);
    assert!(app.error.is_some());
    assert_eq!(app.analysis.as_ref().unwrap().report.realizable, good);
    let shown = text(&frame(&app, 100, 40));
    assert!(shown.contains("error"), "{shown}");
    insta::assert_snapshot!(shown);
}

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

/// The embedded example has no file: `e` says so instead of opening an editor (and the file
/// is not then reported gone).
#[test]
fn the_embedded_example_has_no_file_to_edit() {
    let mut app = opened("paper_example1.toml", "dark");
    app.embedded = true;
    assert_eq!(app.key(Key::Char('e')), Effect::None);
    assert!(app.message.as_deref().unwrap().contains("no file to edit"));
    app.embedded = false;
    assert_eq!(app.key(Key::Char('e')), Effect::Edit { line: None });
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

#[test]
fn a_small_terminal_gets_a_message() {
    let app = opened("paper_example1.toml", "dark");
    insta::assert_snapshot!(text(&frame(&app, 60, 20)));
}

#[test]
fn highlights_have_their_theme_styles_and_glyphs() {
    for name in theme::BUILT_IN.map(|(n, _)| n) {
        let app = opened("factory_grid.toml", name);
        let buffer = frame(&app, 100, 34);
        let t = &app.theme;
        let mut found = 0;
        for (what, role) in [
            (Glyph::Deadlock, Role::Deadlock),
            (Glyph::Committed, Role::Committed),
            (Glyph::Robot, Role::Robot),
        ] {
            let glyph = t.glyph(what).to_string();
            let ws = app.analysis.as_ref().unwrap().workspace.clone().unwrap();
            let hit = (0..ws.rows)
                .flat_map(|row| (0..ws.cols).map(move |col| (row, col)))
                .filter_map(|(row, col)| view::map_cell_position(&app, buffer.area, row, col))
                .find(|&(x, y)| buffer[(x, y)].symbol() == glyph);
            if let Some((x, y)) = hit {
                let cell = &buffer[(x, y)];
                // The robot on a highlight keeps it visible: underlined, on its colour.
                let on_a_mark = cell.modifier.contains(ratatui::style::Modifier::UNDERLINED);
                assert!(what == Glyph::Robot || !on_a_mark, "{name} {what:?}");
                if !on_a_mark {
                    assert_eq!(
                        cell.bg,
                        t.style(role).bg.unwrap_or(cell.bg),
                        "{name} {what:?}"
                    );
                }
                assert_eq!(
                    cell.fg,
                    t.style(role).fg.unwrap_or(cell.fg),
                    "{name} {what:?}"
                );
                found += 1;
            }
        }
        assert!(found >= 2, "{name}: highlighted cells on the factory map");
    }
}

/// The paper example written to `task.toml` in a fresh folder of its own (named by `what`):
/// the folder, the file and the text.
fn paper_example_on_disk(what: &str) -> (PathBuf, PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("specmend-tui-{what}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("task.toml");
    let (source, _) = spec("paper_example1.toml");
    std::fs::write(&file, &source).unwrap();
    (dir, file, source)
}

/// Waits for the watcher's report of a change, and lets the burst of events it belongs to
/// pass.
fn changed(watch: &specmend::tui::watch::FileWatch) {
    watch
        .changes
        .recv_timeout(std::time::Duration::from_secs(10))
        .expect("the watcher reports the change");
    std::thread::sleep(std::time::Duration::from_millis(60));
    while watch.changes.try_recv().is_ok() {}
}

/// A file edit on disk reaches the app through the real watcher and re-synthesizes; a
/// broken save shows the error with the last good result; a deleted file is survived.
#[test]
fn edits_on_disk_are_watched_and_re_synthesized() {
    let (dir, file, source) = paper_example_on_disk("watch");
    let mut app = App::new(
        source.clone(),
        file.clone(),
        "task.toml".into(),
        Theme::default_theme(),
    );
    app.show_times = false;
    settle(&mut app);
    assert!(!app.analysis.as_ref().unwrap().report.realizable);
    let watch = specmend::tui::watch::watch(&file).unwrap();
    // Without the sensor guarantee the task is realizable. Saved the way editors do: a new
    // file renamed over the old one.
    let relaxed = source.replace("safety = [\"sen' -> !r2'\"]", "safety = []");
    assert_ne!(
        relaxed, source,
        "the example's guarantee is where this test expects it"
    );
    std::fs::write(dir.join("task.toml.tmp"), &relaxed).unwrap();
    std::fs::rename(dir.join("task.toml.tmp"), &file).unwrap();
    changed(&watch);
    assert!(app.reload_from_disk());
    settle(&mut app);
    assert!(app.analysis.as_ref().unwrap().report.realizable);
    // A broken save: the error is shown, the last good (realizable) result stays.
    std::fs::write(&file, relaxed.replace("[sys]", "[sys")).unwrap();
    changed(&watch);
    assert!(app.reload_from_disk());
    settle(&mut app);
    let e = app.error.clone().expect("the parse error is shown");
    assert!(e.contains("task.toml:") && e.contains('^'), "{e}");
    assert!(app.analysis.as_ref().unwrap().report.realizable);
    // Deleted: survived and said.
    std::fs::remove_file(&file).unwrap();
    changed(&watch);
    assert!(!app.reload_from_disk());
    let shown = text(&frame(&app, 100, 40));
    assert!(shown.contains("is gone"), "{shown}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Reading the watched file is not a change: the UI's own reads after a change must not ask for
/// another read (before this was fixed, a 50 MB file was read again and again, and its state never
/// reached the screen; a small one was re-read about thirty times a second, for ever).
#[test]
fn reading_the_watched_file_is_not_a_change() {
    let (dir, file, source) = paper_example_on_disk("reads");
    let watch = specmend::tui::watch::watch(&file).unwrap();
    for _ in 0..5 {
        assert_eq!(std::fs::read_to_string(&file).unwrap(), source);
    }
    assert!(
        watch
            .changes
            .recv_timeout(std::time::Duration::from_millis(500))
            .is_err(),
        "a read was reported as a change"
    );
    std::fs::write(&file, "[sys]\n").unwrap();
    changed(&watch);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A spec that is a symbolic link to a file in another directory is followed there: an edit
/// of the target, saved in place or by an editor's rename, reaches the app through the real
/// watcher (before this was fixed, only the link's own directory was watched and edits were
/// never seen).
#[test]
fn a_linked_spec_is_watched_in_its_targets_directory() {
    let (real_dir, real, source) = paper_example_on_disk("link-target");
    let link_dir = std::env::temp_dir().join(format!("specmend-tui-link-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&link_dir);
    std::fs::create_dir_all(&link_dir).unwrap();
    let link = link_dir.join("task.toml");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    let mut app = opened_with(source.clone(), link.clone(), "dark");
    let watch = specmend::tui::watch::watch(&link).unwrap();
    let relaxed = source.replace("safety = [\"sen' -> !r2'\"]", "safety = []");
    assert_ne!(relaxed, source);
    // Saved in place.
    std::fs::write(&real, &relaxed).unwrap();
    changed(&watch);
    assert!(app.reload_from_disk());
    settle(&mut app);
    assert!(app.analysis.as_ref().unwrap().report.realizable);
    // Saved by an editor: a new file renamed over the target.
    std::fs::write(real_dir.join("task.toml.tmp"), &source).unwrap();
    std::fs::rename(real_dir.join("task.toml.tmp"), &real).unwrap();
    changed(&watch);
    assert!(app.reload_from_disk());
    settle(&mut app);
    assert!(!app.analysis.as_ref().unwrap().report.realizable);
    let _ = std::fs::remove_dir_all(&real_dir);
    let _ = std::fs::remove_dir_all(&link_dir);
}

/// A named pipe or a directory put where the spec was is said, not read: reading a pipe
/// would block the UI until some program wrote to it, and the UI must never hang on its file.
#[test]
fn a_pipe_or_a_directory_in_the_specs_place_is_said_not_read() {
    let (dir, file, source) = paper_example_on_disk("fifo");
    let mut app = opened_with(source, file.clone(), "dark");
    std::fs::remove_file(&file).unwrap();
    let made = std::process::Command::new("mkfifo").arg(&file).status();
    if made.is_ok_and(|s| s.success()) {
        assert!(!app.reload_from_disk(), "the pipe is not read");
        let state = app.file_state.clone().unwrap();
        assert!(state.contains("not a regular file"), "{state}");
        assert!(app.analysis.is_some(), "the last result stays");
        std::fs::remove_file(&file).unwrap();
    } else {
        assert!(
            std::env::var_os("CI").is_none(),
            "mkfifo is part of coreutils"
        );
    }
    std::fs::create_dir(&file).unwrap();
    assert!(!app.reload_from_disk());
    assert!(
        app.file_state
            .clone()
            .unwrap()
            .contains("is now a directory")
    );
    let _ = std::fs::remove_dir_all(&dir);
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

/// Each theme's full frame with its styles (foreground, background, modifiers of every
/// cell), mid-trace on the paper example so the path, the robot and the highlights show.
#[test]
fn each_theme_styles_the_whole_frame() {
    for (theme_name, _) in theme::BUILT_IN {
        let mut app = opened("paper_example1.toml", theme_name);
        press(&mut app, Key::Char(' '));
        press(&mut app, Key::Right);
        press(&mut app, Key::Right);
        insta::assert_snapshot!(format!("theme-{theme_name}"), styled(&frame(&app, 80, 24)));
    }
}

/// The frame's text, then per row the runs of cells with a non-default style:
/// `columns fg/bg modifiers`.
fn styled(buffer: &Buffer) -> String {
    let mut out = text(buffer);
    out.push_str("--- styles ---\n");
    let area = buffer.area;
    for y in 0..area.height {
        let mut runs: Vec<(u16, u16, String)> = Vec::new();
        for x in 0..area.width {
            let cell = &buffer[(x, y)];
            let style = format!("{:?}/{:?} {:?}", cell.fg, cell.bg, cell.modifier);
            match runs.last_mut() {
                Some((_, end, s)) if *s == style && *end + 1 == x => *end = x,
                _ => runs.push((x, x, style)),
            }
        }
        let shown: Vec<String> = runs
            .into_iter()
            .filter(|(_, _, s)| s != "Reset/Reset NONE")
            .map(|(a, b, s)| format!("{a}-{b} {s}"))
            .collect();
        if !shown.is_empty() {
            out.push_str(&format!("{y}: {}\n", shown.join(", ")));
        }
    }
    out
}

/// Continuous models: on the unrealizable double-integrator door an execution walked on demand, the
/// robot drawn as an arrow along its velocity at the map square holding its cell's centre; playing
/// from a step and letting the abstraction take another successor moves the robot to another cell
/// of the same command.
#[test]
fn continuous_models_show_an_execution_with_the_heading() {
    let mut app = opened("door_double_integrator.toml", "dark");
    let a = app.analysis.as_ref().unwrap();
    assert!(!a.report.realizable && !a.pending);
    let trace = a.trace.as_ref().expect("an execution");
    assert!(trace.explored, "walked on demand");
    assert_eq!(a.placed.len(), trace.steps.len());
    // The robot's square and glyph at every step: an arrow where it moves.
    let ws = a.workspace.clone().unwrap();
    for step in 0..trace.steps.len() {
        app.step = step;
        let placed = app.analysis.as_ref().unwrap().placed[step].clone();
        let k = placed.square.expect("on the map") as usize;
        let buffer = frame(&app, 110, 36);
        let (x, y) = view::map_cell_position(&app, buffer.area, k / ws.cols, k % ws.cols)
            .expect("the robot's square is in view");
        let glyph = buffer[(x, y)].symbol().to_string();
        match placed.heading {
            Some(_) => assert!("→↗↑↖←↙↓↘".contains(&glyph), "step {step}: {glyph:?}"),
            None => assert_eq!(
                glyph,
                app.theme.glyph(Glyph::Robot).to_string(),
                "step {step}"
            ),
        }
    }
    app.step = 0;

    // Play from step 0: → to the first safe command (there are more than nine, so digits
    // cannot reach them all), enter takes it; then ask for its other outcomes.
    press(&mut app, Key::Char('p'));
    let safe = {
        let counter = app.analysis.as_ref().unwrap().counter.clone().unwrap();
        let explorer = counter.explorer.lock().unwrap();
        let at = *app.play.as_ref().unwrap().path.last().unwrap();
        explorer.strategy().states[at]
            .moves
            .iter()
            .position(|m| !m.breaks_safety)
            .expect("a safe command at the start")
    };
    for _ in 0..safe {
        press(&mut app, Key::Right);
    }
    assert_eq!(app.play.as_ref().unwrap().choice, safe);
    let shown = text(&frame(&app, 110, 36));
    assert!(
        shown.contains(&format!("command {} of", safe + 1)),
        "{shown}"
    );
    press(&mut app, Key::Enter);
    assert_eq!(
        app.play.as_ref().unwrap().path.len(),
        2,
        "enter took the command"
    );
    assert_eq!(app.play.as_ref().unwrap().moves[0].1, safe);
    let first = app.play.as_ref().unwrap().path.clone();
    press(&mut app, Key::Char('o'));
    let other = app.play.as_ref().unwrap().path.clone();
    assert_eq!(first.len(), other.len(), "o replaces the last step");
    let counter = app.analysis.as_ref().unwrap().counter.clone().unwrap();
    let explorer = counter.explorer.lock().unwrap();
    let (from, index) = app.play.as_ref().unwrap().moves[0];
    let outcomes = explorer.strategy().states[from].moves[index]
        .outcomes
        .iter()
        .filter(|o| {
            matches!(
                o.kind,
                specmend::strategy::counter::OutcomeKind::Successor(_)
            )
        })
        .count();
    if outcomes > 1 {
        assert_ne!(first.last(), other.last(), "another successor");
    } else {
        assert_eq!(first.last(), other.last(), "the only successor");
    }
}

/// Mid-trace on the livelock of the paper example (its deadlock revision accepted): the path so
/// far, coloured by the sensor, with the cut cells.
#[test]
fn mid_trace_on_the_livelock() {
    let mut app = opened("paper_example1.toml", "dark");
    press(&mut app, Key::Char(' '));
    for _ in 0..6 {
        press(&mut app, Key::Right);
    }
    assert_eq!(app.step, 6);
    let buffer = frame(&app, 100, 30);
    // The path drawn so far: the inputs-off glyph in the inputs-off style, the inputs-on
    // glyph in the inputs-on style (glyph and colour both tell them apart).
    let t = &app.theme;
    let off = t.glyph(Glyph::TraceOff).to_string();
    let on = t.glyph(Glyph::TraceOn).to_string();
    assert_ne!(off, on);
    let ws = app.analysis.as_ref().unwrap().workspace.clone().unwrap();
    let path: Vec<(u16, u16)> = (0..ws.rows)
        .flat_map(|row| (0..ws.cols).map(move |col| (row, col)))
        .filter_map(|(row, col)| view::map_cell_position(&app, buffer.area, row, col))
        .filter(|&(x, y)| [&off, &on].contains(&&buffer[(x, y)].symbol().to_string()))
        .collect();
    assert!(!path.is_empty());
    let styled = path.iter().all(|&(x, y)| {
        let cell = &buffer[(x, y)];
        let role = if cell.symbol() == on {
            Role::TraceOn
        } else {
            Role::TraceOff
        };
        Some(cell.fg) == t.style(role).fg
    });
    assert!(styled);
    insta::assert_snapshot!(text(&buffer));
}

/// Selecting a cell shows what lives there: region, highlight, visits, revisions.
#[test]
fn selecting_a_cell_shows_what_lives_there() {
    let mut app = opened("paper_example1.toml", "dark");
    press(&mut app, Key::Char('s'));
    // The cursor starts on the robot (x5: row 1, column 0), a deadlock-committed cell.
    assert_eq!(app.cursor, Some((1, 0)));
    // The panel counts the counterstrategy states at x5 (value 4 of the cell variable), the
    // deadlock the execution starts in among them.
    let (states, deadlocks) = {
        let counter = app.analysis.as_ref().unwrap().counter.clone().unwrap();
        let cell = counter.loaded.task.as_ref().unwrap().1.cell;
        let explorer = counter.explorer.lock().unwrap();
        let here: Vec<_> = explorer
            .strategy()
            .states
            .iter()
            .filter(|s| s.values[cell] == 4)
            .collect();
        (here.len(), here.iter().filter(|s| s.deadlock).count())
    };
    assert!(deadlocks >= 1);
    let shown = text(&frame(&app, 100, 30));
    assert!(
        shown.contains(&format!(
            "{states} counterstrategy states ({deadlocks} deadlock"
        )),
        "{shown}"
    );
    press(&mut app, Key::Up);
    assert_eq!(app.cursor, Some((0, 0)));
    let shown = text(&frame(&app, 100, 30));
    assert!(
        shown.contains("cell x1 (row 0, column 0): in r1"),
        "{shown}"
    );
    assert!(shown.contains("deadlock-committed"), "{shown}");
    assert!(
        shown.contains("revision: When within 2.2 m of r2"),
        "{shown}"
    );
    insta::assert_snapshot!(shown);
    press(&mut app, Key::Esc);
    assert_eq!(app.cursor, None);
}

/// The digit of the first command at the play's current state that breaks no guarantee.
fn first_safe_command(app: &App) -> Option<char> {
    let play = app.play.as_ref()?;
    let counter = app.analysis.as_ref()?.counter.clone()?;
    let explorer = counter.explorer.lock().unwrap();
    let state = &explorer.strategy().states[*play.path.last()?];
    let index = state.moves.iter().position(|m| !m.breaks_safety)?;
    char::from_digit(u32::try_from(index + 1).ok()?, 10)
}

/// A click lands on the map cell drawn under it, and nowhere else: every cell of the paper
/// example's map maps back to itself; the border, the title and the side panels select
/// nothing; a click opens the cell panel.
#[test]
fn a_click_selects_the_map_cell_under_it() {
    let mut app = opened("paper_example1.toml", "dark");
    let area = ratatui::layout::Rect::new(0, 0, 100, 30);
    let buffer = frame(&app, 100, 30);
    let ws = app.analysis.as_ref().unwrap().workspace.clone().unwrap();
    for row in 0..ws.rows {
        for col in 0..ws.cols {
            let (x, y) = view::map_cell_position(&app, area, row, col).expect("in view");
            assert_eq!(view::map_cell_at(&app, area, x, y), Some((row, col)));
            // The square's second column selects it too; the map reads as squares.
            assert_eq!(view::map_cell_at(&app, area, x + 1, y), Some((row, col)));
            // What is drawn there is that cell's map character, or a highlight of it.
            let drawn = buffer[(x, y)].symbol().chars().next().unwrap();
            let own = ws.map[row][col];
            assert!(
                drawn == own || "@*X!%#".contains(drawn),
                "({row}, {col}): {drawn:?} over {own:?}"
            );
        }
    }
    for (x, y) in [
        (0, 0),
        (0, 2),
        (1, 2),
        (2, 1),
        (2 + 2 * ws.cols as u16, 2),
        (60, 5),
    ] {
        assert_eq!(view::map_cell_at(&app, area, x, y), None, "({x}, {y})");
    }
    assert_eq!(
        view::map_cell_at(&app, Rect::new(0, 0, 60, 20), 2, 2),
        None,
        "too small"
    );
    app.click_cell(1, 2);
    assert_eq!(app.cursor, Some((1, 2)));
    let shown = text(&frame(&app, 100, 30));
    assert!(shown.contains("cell x7 (row 1, column 2)"), "{shown}");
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

/// `w` writes the accepted revisions to `FILE.revised.toml`, never over the file itself; a
/// revised copy that holds something else (the user's own edits) is replaced only after a
/// second `w`, and any other key in between takes the question back.
#[test]
fn writing_the_revised_copy_never_loses_the_users_text() {
    let dir = std::env::temp_dir().join(format!("specmend-w-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("task.toml");
    let (source, _) = spec("paper_example1.toml");
    std::fs::write(&file, &source).unwrap();
    let copy = dir.join("task.revised.toml");
    std::fs::write(&copy, "# my own notes\n").unwrap();

    let mut app = opened_with(source.clone(), file.clone(), "dark");
    press(&mut app, Key::Char(' '));
    assert_eq!(app.key(Key::Char('w')), Effect::Write);
    specmend::tui::write_revised(&mut app);
    assert_eq!(std::fs::read_to_string(&copy).unwrap(), "# my own notes\n");
    assert!(app.message.as_deref().unwrap().contains("w replaces it"));
    // Another key takes the question back.
    press(&mut app, Key::Right);
    assert_eq!(app.key(Key::Char('w')), Effect::Write);
    specmend::tui::write_revised(&mut app);
    assert_eq!(std::fs::read_to_string(&copy).unwrap(), "# my own notes\n");
    // Twice in a row: replaced, with the accepted revision in it.
    assert_eq!(app.key(Key::Char('w')), Effect::Write);
    specmend::tui::write_revised(&mut app);
    let written = std::fs::read_to_string(&copy).unwrap();
    assert!(written.contains("x1 -> !sen'"), "{written}");
    assert_eq!(
        std::fs::read_to_string(&file).unwrap(),
        source,
        "the file itself is untouched"
    );
    // What this session wrote, it may write again at once.
    press(&mut app, Key::Down);
    press(&mut app, Key::Char(' '));
    assert_eq!(app.key(Key::Char('w')), Effect::Write);
    specmend::tui::write_revised(&mut app);
    assert_ne!(
        std::fs::read_to_string(&copy).unwrap(),
        written,
        "rewritten with both rounds"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Play mode: the user is the robot; a command that breaks a guarantee is refused with the
/// guarantee named, and a deadlock says "no possible system moves".
#[test]
fn playing_the_robot_against_the_counterstrategy() {
    let mut app = opened("paper_example1.toml", "dark");
    press(&mut app, Key::Char('p'));
    let play = app.play.clone().expect("play mode starts");
    assert_eq!(play.path.len(), 1);
    let shown = text(&frame(&app, 100, 30));
    assert!(
        shown.contains("command 1 of 1: S (breaks a guarantee)"),
        "{shown}"
    );
    // Taking the first safe command each time, the counterstrategy drives the robot into a
    // deadlock ("no possible system moves"); there every command is refused, with the
    // guarantee it would break named.
    let said = |app: &App| app.play.as_ref().unwrap().said.clone().unwrap_or_default();
    let mut saw_deadlock = said(&app).contains("no possible system moves");
    for _ in 0..20 {
        if saw_deadlock {
            break;
        }
        let key = first_safe_command(&app).unwrap_or('1');
        press(&mut app, Key::Char(key));
        let now = said(&app);
        assert!(
            !now.starts_with("refused"),
            "a safe command was refused: {now}"
        );
        saw_deadlock = now.contains("no possible system moves");
    }
    assert!(saw_deadlock, "the counterstrategy reaches a deadlock");
    assert_eq!(
        first_safe_command(&app),
        None,
        "a deadlock has no safe command"
    );
    press(&mut app, Key::Char('1'));
    let refused = app.play.as_ref().unwrap().said.clone().unwrap_or_default();
    assert!(refused.starts_with("refused: "), "{refused}");
    assert!(refused.contains("breaking `sen' -> !r2'`"), "{refused}");
    insta::assert_snapshot!(text(&frame(&app, 100, 30)));
    press(&mut app, Key::Esc);
    assert!(app.play.is_none());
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

/// `text` with `from` replaced by `to` (which must be in it).
fn replaced(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "`{from}` is in the text");
    text.replace(from, to)
}

/// The door grid with `from` replaced by `to` in its text.
fn door_grid_with(from: &str, to: &str) -> String {
    replaced(&spec("door_grid.toml").0, from, to)
}

/// The robot is to blame: the door grid's robot may never enter the door, which is on the
/// only way to room B. `specmend why` says so with the core `!door'` and `B`.
fn door_grid_robot_to_blame() -> String {
    door_grid_with(
        r#"safety = ["!door_open' -> !door'"]"#,
        r#"safety = ["!door'"]"#,
    )
}

/// The 1-based line of `text` that contains `needle` (once).
fn line_of(text: &str, needle: &str) -> usize {
    let lines: Vec<usize> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.contains(needle))
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(lines.len(), 1, "`{needle}` is on one line");
    lines[0]
}

/// The text in the why panel of `buffer` (the side panel titled " why: "), its rows joined
/// and runs of spaces collapsed: what the panel says, whatever its wrapping.
fn why_panel_text(buffer: &Buffer) -> String {
    let area = buffer.area;
    let row = |y: u16| -> String {
        (0..area.width)
            .map(|x| buffer[(x, y)].symbol().to_string())
            .collect()
    };
    let top = (0..area.height)
        .find(|&y| row(y).contains("┌ why: "))
        .expect("the why panel is on screen");
    let left = row(top).find("┌ why: ").expect("its title");
    let left = row(top)[..left].chars().count() as u16;
    let mut joined = String::new();
    for y in top + 1..area.height {
        if buffer[(left, y)].symbol() != "│" {
            break;
        }
        let inside: String = (left + 1..area.width - 1)
            .map(|x| buffer[(x, y)].symbol().to_string())
            .collect();
        joined.push(' ');
        joined.push_str(&inside);
    }
    joined.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The why panel's text `panel` says everything the diagnosis `d` does: each line of the
/// core quoted (line, section, number, formula) with what dropping it gives, and every
/// sentence, whole; a sentence on what dropping one line gives may be left out, since that
/// line's row says it.
fn says_everything(panel: &str, d: &specmend::diagnosis::Diagnosis) {
    for l in &d.core {
        let labels: Vec<&str> = [l.role_label(), l.core_label(), l.file_label(d.verdict)]
            .into_iter()
            .filter(|label| !label.is_empty())
            .collect();
        let row = format!(
            "line {} {} #{} {} ({})",
            l.line,
            l.section,
            l.index + 1,
            l.formula,
            labels.join(" · ")
        );
        assert!(panel.contains(&row), "`{row}` in {panel}");
    }
    for sentence in d.sentences.iter().chain(&d.deletions) {
        let sentence = sentence.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(panel.contains(&sentence), "`{sentence}` in {panel}");
    }
}

/// The background of the first cell of `needle` in `buffer` (on one row).
fn background_of(buffer: &Buffer, needle: &str) -> ratatui::style::Color {
    let area = buffer.area;
    for y in 0..area.height {
        let cells: Vec<String> = (0..area.width)
            .map(|x| buffer[(x, y)].symbol().to_string())
            .collect();
        if let Some(at) = cells.concat().find(needle) {
            // `at` counts bytes; the cells before it may be wider than one byte.
            let x = cells
                .iter()
                .scan(0, |bytes, c| {
                    *bytes += c.len();
                    Some(*bytes)
                })
                .position(|end| end > at)
                .unwrap();
            return buffer[(x as u16, y)].bg;
        }
    }
    panic!("`{needle}` is not on screen");
}

/// Whether map square `k` of `app`'s workspace is drawn as the "mentioned" highlight.
fn mentioned_on_map(app: &App, buffer: &Buffer, k: u32) -> bool {
    let ws = app.analysis.as_ref().unwrap().workspace.clone().unwrap();
    let (row, col) = (k as usize / ws.cols, k as usize % ws.cols);
    let Some((x, y)) = view::map_cell_position(app, buffer.area, row, col) else {
        return false;
    };
    let cell = &buffer[(x, y)];
    let t = &app.theme;
    cell.symbol() == t.glyph(Glyph::Mentioned).to_string()
        && Some(cell.bg) == t.style(Role::Mentioned).bg
}

/// When the robot is to blame the why view opens by itself: who is to blame and why in the
/// diagnosis's sentences (every one, wrapped, at 80×24; those on what dropping a line gives
/// beside that line), the core's lines quoted with their line numbers and what dropping
/// each gives; ↑ ↓ select a line and the map
/// highlights the squares it names; `e` opens the editor at the selected line; esc closes
/// the view, the revisions panel points to it, and `y` opens it again.
#[test]
fn the_why_view_when_the_robot_is_to_blame() {
    use specmend::diagnosis::{Blame, Dropping};
    let source = door_grid_robot_to_blame();
    let mut app = opened_with(
        source.clone(),
        PathBuf::from("specs/door_grid.toml"),
        "dark",
    );
    let a = app.analysis.as_ref().unwrap();
    assert!(!a.report.realizable && a.proposals.is_empty());
    let why = a.why.clone().expect("the round has a diagnosis");
    let d = &why.diagnosis;
    assert_eq!(d.blame, Some(Blame::Robot));
    let core: Vec<(&str, usize, &str, Dropping)> = d
        .core
        .iter()
        .map(|l| (l.section.as_str(), l.line, l.formula.as_str(), l.dropping))
        .collect();
    assert_eq!(
        core,
        vec![
            (
                "sys.safety",
                line_of(&source, r#"safety = ["!door'"]"#),
                "!door'",
                Dropping::Realizable
            ),
            (
                "sys.liveness",
                line_of(&source, r#"liveness = ["A", "B"]"#),
                "B",
                Dropping::Realizable
            ),
        ]
    );
    assert_eq!(app.why, Some(0), "the why view opens by itself");

    let buffer = frame(&app, 80, 24);
    let shown = text(&buffer);
    assert!(
        shown.contains("┌ why: unrealizable; the robot is to blame"),
        "{shown}"
    );
    let panel = why_panel_text(&buffer);
    // Everything is said on a screen tall enough to hold it all.
    says_everything(&why_panel_text(&frame(&app, 80, 40)), d);
    let door_line = core[0].1;
    assert!(
        panel.contains(&format!(
            "line {door_line} sys.safety #1 !door' (conflict ·"
        )),
        "{panel}"
    );
    assert!(panel.contains("30 of 30 initial positions"), "{panel}");
    // The first line names the door (x17, square 16); room B is not highlighted.
    let door = 16;
    let room_b = app
        .analysis
        .as_ref()
        .unwrap()
        .workspace
        .as_ref()
        .unwrap()
        .regions[1]
        .cells
        .clone();
    assert!(mentioned_on_map(&app, &buffer, door));
    assert!(!room_b.iter().any(|&k| mentioned_on_map(&app, &buffer, k)));
    let selected = app.theme.style(Role::Selected).bg.unwrap();
    assert_eq!(
        background_of(&buffer, &format!("line {door_line} ")),
        selected
    );
    insta::assert_snapshot!(text(&buffer));

    // ↓ selects the goal B: its cells are highlighted, the door no longer.
    press(&mut app, Key::Down);
    assert_eq!(app.why, Some(1));
    let buffer = frame(&app, 80, 24);
    assert!(room_b.iter().all(|&k| mentioned_on_map(&app, &buffer, k)));
    assert!(!mentioned_on_map(&app, &buffer, door));
    assert_eq!(
        background_of(&buffer, &format!("line {} ", core[1].1)),
        selected
    );
    assert_ne!(
        background_of(&buffer, &format!("line {door_line} ")),
        selected
    );
    press(&mut app, Key::Down);
    assert_eq!(app.why, Some(1), "the last line stays selected");
    assert_eq!(
        app.key(Key::Char('e')),
        Effect::Edit {
            line: Some(core[1].1)
        },
        "e edits the file at the selected line"
    );
    press(&mut app, Key::Up);
    assert_eq!(
        app.key(Key::Char('e')),
        Effect::Edit {
            line: Some(door_line)
        }
    );
    app.embedded = true;
    assert_eq!(app.key(Key::Char('e')), Effect::None);
    assert!(app.message.as_deref().unwrap().contains("no file to edit"));
    app.embedded = false;

    press(&mut app, Key::Esc);
    assert_eq!(app.why, None);
    let closed = text(&frame(&app, 80, 24));
    assert!(closed.contains("y: why it fails"), "{closed}");
    assert!(!closed.contains("┌ why: "), "{closed}");
    press(&mut app, Key::Char('y'));
    assert_eq!(app.why, Some(0));
    press(&mut app, Key::Char('y'));
    assert_eq!(app.why, None, "y closes it too");
    press(&mut app, Key::Char('y'));
    assert_eq!(
        app.key(Key::Char('q')),
        Effect::None,
        "q leaves the view, not the app"
    );
    assert_eq!(app.why, None);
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

/// `q` with accepted revisions no write holds asks first, as editors do; `d` discards, `w`
/// writes and quits, any other key keeps working. Once written, `q` quits at once.
#[test]
fn quitting_with_unwritten_revisions_asks_first() {
    let (dir, file, source) = paper_example_on_disk("quit");
    let mut app = opened_with(source, file, "dark");
    assert_eq!(
        app.key(Key::Char('q')),
        Effect::Quit,
        "nothing accepted yet"
    );
    press(&mut app, Key::Char(' '));
    assert_eq!(app.unwritten(), 1);
    assert_eq!(app.key(Key::Char('q')), Effect::None);
    let asked = app.message.clone().unwrap();
    assert!(
        asked.contains("1 accepted revision is not written"),
        "{asked}"
    );
    assert!(asked.contains("task.revised.toml"), "{asked}");
    assert_eq!(app.key(Key::Esc), Effect::None, "esc keeps working");
    assert_eq!(app.accepted.len(), 1);
    assert_eq!(app.key(Key::CtrlC), Effect::None, "Ctrl-C asks too");
    assert_eq!(
        app.key(Key::Char('d')),
        Effect::Quit,
        "d discards and quits"
    );
    assert_eq!(app.key(Key::Char('q')), Effect::None);
    assert_eq!(app.key(Key::Char('w')), Effect::WriteAndQuit);
    specmend::tui::write_revised(&mut app);
    assert_eq!(app.unwritten(), 0, "{:?}", app.message);
    assert!(
        std::fs::read_to_string(dir.join("task.revised.toml"))
            .unwrap()
            .contains("x1 -> !sen'")
    );
    assert_eq!(
        app.key(Key::Char('q')),
        Effect::Quit,
        "written: nothing to lose"
    );
    let _ = std::fs::remove_dir_all(&dir);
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

/// A revised copy's name taken by a file this session did not write: `w` says where it
/// would write and offers a free name, which `n` takes; the user's file stays as it was.
#[test]
fn a_taken_revised_name_offers_another() {
    let (dir, file, source) = paper_example_on_disk("taken");
    std::fs::write(dir.join("task.revised.toml"), "# mine\n").unwrap();
    std::fs::write(dir.join("task.revised-2.toml"), "# mine too\n").unwrap();
    let mut app = opened_with(source, file, "dark");
    press(&mut app, Key::Char(' '));
    assert_eq!(app.key(Key::Char('w')), Effect::Write);
    specmend::tui::write_revised(&mut app);
    let said = app.message.clone().unwrap();
    assert!(said.contains("task.revised.toml exists"), "{said}");
    assert!(said.contains("n writes"), "{said}");
    assert!(said.contains("task.revised-3.toml"), "{said}");
    assert_eq!(app.key(Key::Char('n')), Effect::WriteAlternative);
    specmend::tui::write_alternative(&mut app);
    assert!(
        std::fs::read_to_string(dir.join("task.revised-3.toml"))
            .unwrap()
            .contains("x1 -> !sen'")
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("task.revised.toml")).unwrap(),
        "# mine\n"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("task.revised-2.toml")).unwrap(),
        "# mine too\n"
    );
    assert_eq!(app.unwritten(), 0);
    // Both answers are in the message log.
    assert!(
        app.log.iter().any(|m| m.contains("n writes")),
        "{:?}",
        app.log
    );
    assert!(
        app.log.iter().any(|m| m.starts_with("written to")),
        "{:?}",
        app.log
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The status bar tells the truth: a file broken from the start has "no result yet" (not
/// "synthesizing…" forever), a cancel's message goes once a later result is shown, and the
/// verdict counts winning starts, not BDD nodes.
#[test]
fn the_status_bar_shows_the_state_truly() {
    let (source, _) = spec("door_grid.toml");
    let broken = source.replace("liveness = [\"A\", \"B\"]", "liveness = [\"A\", \"B & \"]");
    let app = opened_with(broken, PathBuf::from("specs/broken.toml"), "dark");
    assert!(app.error.is_some());
    let bar = status_line(&frame(&app, 120, 30));
    assert!(bar.contains("no result yet"), "{bar}");
    assert!(!bar.contains("synthesizing"), "{bar}");

    let mut app = opened("paper_example1.toml", "dark");
    let bar = status_line(&frame(&app, 120, 30));
    let report = &app.analysis.as_ref().unwrap().report;
    let starts = format!(
        "{} of {} starts winning",
        report.winning_initial, report.initial_positions
    );
    assert!(bar.contains(&starts), "{bar}");
    assert!(!bar.contains("BDD nodes"), "{bar}");

    // A toggle starts a job; cancelling it says so, and the next result clears the word.
    assert_eq!(app.key(Key::Char(' ')), Effect::Synthesize);
    let _running = app.job();
    assert_eq!(app.key(Key::Char('c')), Effect::Cancel);
    assert!(status_line(&frame(&app, 120, 30)).contains("cancelled"));
    press(&mut app, Key::Char('r'));
    let bar = status_line(&frame(&app, 120, 30));
    assert!(!bar.contains("cancelled"), "{bar}");
}

/// The last non-empty line of a frame: the status bar.
fn status_line(buffer: &Buffer) -> String {
    text(buffer)
        .lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .unwrap_or_default()
        .to_string()
}

/// Whitespace collapsed to single spaces, so text wrapped across rows reads as one line.
fn collapsed(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Nothing cut off at 80×24: a long status message wraps whole, the title keeps its keys
/// with a long name, the help lists every binding in full, and the message log (`m`) keeps
/// every message of the session.
#[test]
fn messages_and_help_are_never_cut_at_80_by_24() {
    let (source, _) = spec("paper_example1.toml");
    let long_name = PathBuf::from(
        "/a/very/long/folder/name/that/does/not/fit/in/the/title/bar/paper_example1.toml",
    );
    let mut app = opened_with(source, long_name, "dark");
    app.embedded = true;
    press(&mut app, Key::Char('e'));
    let message = app.message.clone().unwrap();
    assert!(message.contains("no file to edit"), "{message}");
    let shown = text(&frame(&app, 80, 24));
    let rows: Vec<&str> = shown.lines().collect();
    assert!(
        rows[0].contains("? help  m messages  q quit"),
        "{}",
        rows[0]
    );
    assert!(rows[0].contains("paper_example1.toml"), "{}", rows[0]);
    let bottom = collapsed(&rows[rows.len() - 4..].join(" "));
    assert!(bottom.contains(&collapsed(&message)), "{bottom}");

    press(&mut app, Key::Char('?'));
    let help = collapsed(&text(&frame(&app, 80, 24)));
    for binding in specmend::tui::app::KEYMAP.iter().filter(|b| b.listed()) {
        assert!(
            help.contains(&collapsed(binding.what)),
            "help at 80×24 cuts `{}`:\n{help}",
            binding.what
        );
    }
    press(&mut app, Key::Esc);

    press(&mut app, Key::Char('c'));
    assert_eq!(app.message.as_deref(), Some("nothing to cancel"));
    press(&mut app, Key::Char('m'));
    assert!(app.log_open);
    let log = collapsed(&text(&frame(&app, 80, 24)).replace('│', " "));
    assert!(log.contains(&collapsed(&message)), "{log}");
    assert!(log.contains("nothing to cancel"), "{log}");
    assert_eq!(app.log.len(), 2, "{:?}", app.log);
    assert_eq!(app.key(Key::Char('j')), Effect::None);
    assert!(!app.log_open, "any key closes the log");
}

/// The map's legend explains `#` when the map has obstacles, and only then.
#[test]
fn the_legend_explains_obstacles() {
    let walls = opened("door_grid.toml", "dark");
    assert!(
        text(&frame(&walls, 120, 40)).contains(" # obstacle"),
        "{}",
        text(&frame(&walls, 120, 40))
    );
    let open = opened("paper_example1.toml", "dark");
    assert!(!text(&frame(&open, 120, 40)).contains("obstacle"));
}

/// A 100×100 grid task: start region A in the top-left corner, goal G in the bottom-right
/// one, a wall of obstacles across the middle with one gap.
fn hundred_by_hundred() -> String {
    let mut rows = Vec::new();
    for r in 0..100 {
        let row: String = (0..100)
            .map(|c| match (r, c) {
                (0, 0) => 'A',
                (99, 99) => 'G',
                (50, c) if c != 70 => '#',
                _ => '.',
            })
            .collect();
        rows.push(format!("  \"{row}\","));
    }
    format!(
        "name = \"big\"\n[workspace]\ncell = 1.0\nmap = [\n{}\n]\nregions = {{ start = \"A\", goal = \"G\" }}\n\
         [robot]\nmodel = \"grid\"\ncommands = [\"N\", \"S\", \"E\", \"W\", \"stay\"]\n\
         [env]\ninputs = [\"alarm\"]\n[sys]\ninit = [\"start\"]\nliveness = [\"goal\", \"start\"]\n",
        rows.join("\n")
    )
}

/// A new user opens a 100×100 map, moves the cursor to the far corner and reads the cell
/// under it: the map pans to keep the cursor in view (drawn reversed), the rulers number
/// the rows and columns shown, the legend stays, and zooming out draws the whole map in
/// blocks, the wall's gap still visible.
#[test]
fn a_hundred_by_hundred_map_pans_to_the_cursor_and_zooms_out() {
    let mut app = opened_with(hundred_by_hundred(), PathBuf::from("big.toml"), "dark");
    assert!(app.analysis.as_ref().is_some_and(|a| a.report.realizable));
    for (width, height) in [(80, 24), (200, 50)] {
        let area = Rect::new(0, 0, width, height);
        app.cursor = None;
        press(&mut app, Key::Char('s'));
        assert_eq!(app.cursor, Some((0, 0)));
        for _ in 0..9 {
            press(&mut app, Key::Char('J'));
            press(&mut app, Key::Char('L'));
        }
        press(&mut app, Key::End);
        for _ in 0..9 {
            press(&mut app, Key::Down);
        }
        assert_eq!(app.cursor, Some((99, 99)));
        let buffer = frame(&app, width, height);
        let shown = text(&buffer);
        assert!(shown.contains("cell x10000 (row 99, column 99)"), "{shown}");
        let (x, y) = view::map_cell_position(&app, area, 99, 99).expect("the cursor is in view");
        assert_eq!(buffer[(x, y)].symbol(), "G");
        assert!(
            buffer[(x, y)]
                .modifier
                .contains(ratatui::style::Modifier::REVERSED)
        );
        assert_eq!(view::map_cell_at(&app, area, x, y), Some((99, 99)));
        // The rulers: the last row's number beside it, the column numbers above.
        let row_line: String = (0..x)
            .map(|x| buffer[(x, y)].symbol().to_string())
            .collect();
        assert!(
            row_line.trim_start_matches('│').trim().starts_with("99"),
            "{row_line:?}"
        );
        assert!(shown.contains("90"), "{shown}");
        // The legend is there, the goal region's name in it.
        assert!(shown.contains("G goal"), "{shown}");
        assert!(shown.contains("# obstacle"), "{shown}");
    }
    // Zoomed out until the whole map fits: the far corner and the wall's gap are drawn.
    app.cursor = None;
    let area = Rect::new(0, 0, 200, 50);
    for _ in 0..5 {
        press(&mut app, Key::Char('-'));
    }
    let scale = specmend::tui::view::ZOOM_LEVELS[app.zoom.unwrap()].1;
    assert!(scale >= 4, "zoomed out to blocks");
    let buffer = frame(&app, 200, 50);
    let (x, y) = view::map_cell_position(&app, area, 99, 99).expect("the whole map in view");
    assert_eq!(
        buffer[(x, y)].symbol(),
        "G",
        "the goal's block shows the goal"
    );
    // The start's block shows the robot: the task is realizable, and its controller's
    // execution begins there.
    let (x, y) = view::map_cell_position(&app, area, 0, 0).unwrap();
    assert_eq!(buffer[(x, y)].symbol(), "@");
    // The wall stays visible (its blocks are part wall), the open floor is free.
    let (wx, wy) = view::map_cell_position(&app, area, 50, 10).unwrap();
    let (fx, fy) = view::map_cell_position(&app, area, 20, 20).unwrap();
    assert_eq!(buffer[(wx, wy)].symbol(), "▒");
    assert_eq!(buffer[(fx, fy)].symbol(), ".");
    assert!(text(&buffer).contains("▒ obstacle in part of the block"));
    assert!(text(&buffer).contains(&format!("{scale}×{scale}")));
    // Back in: one character a cell again.
    for _ in 0..5 {
        press(&mut app, Key::Char('+'));
    }
    assert_eq!(specmend::tui::view::ZOOM_LEVELS[app.zoom.unwrap()], (2, 1));
}

/// Example 1, round 1: the robot starts on the deadlock cell. The deadlock stays visible
/// under it (the robot drawn underlined on the deadlock's colour) and the legend says so in
/// words, in every theme.
#[test]
fn the_mark_under_the_robot_stays_visible() {
    for name in theme::BUILT_IN.map(|(n, _)| n) {
        let app = opened("paper_example1.toml", name);
        let a = app.analysis.as_ref().unwrap();
        let robot = a.placed[0].square.unwrap();
        assert_eq!(
            a.marks.get(&robot),
            Some(&specmend::tui::analysis::Mark::Deadlock)
        );
        let area = Rect::new(0, 0, 100, 30);
        let buffer = frame(&app, 100, 30);
        let ws = a.workspace.as_ref().unwrap();
        let k = robot as usize;
        let (x, y) = view::map_cell_position(&app, area, k / ws.cols, k % ws.cols).unwrap();
        let cell = &buffer[(x, y)];
        let t = &app.theme;
        assert_eq!(cell.symbol(), t.glyph(Glyph::Robot).to_string(), "{name}");
        assert!(
            cell.modifier.contains(ratatui::style::Modifier::UNDERLINED),
            "{name}"
        );
        let deadlock = t.style(Role::Deadlock);
        assert_eq!(Some(cell.bg), deadlock.bg.or(deadlock.fg), "{name}");
        assert!(text(&buffer).contains("the robot stands on a"), "{name}");
    }
}

/// Example 1 after the deadlock revision: x3, x7 and x10 are the paper's cut cells. The cell
/// panel calls them cut cells and does not contradict that with a "0 cut" count of another
/// notion of cut.
#[test]
fn a_cut_cell_is_not_contradicted_by_the_cell_panel() {
    let mut app = opened("paper_example1.toml", "dark");
    press(&mut app, Key::Char(' '));
    let a = app.analysis.clone().unwrap();
    let ws = a.workspace.clone().unwrap();
    let cuts: Vec<u32> = a
        .marks
        .iter()
        .filter(|(_, m)| **m == specmend::tui::analysis::Mark::Cut)
        .map(|(k, _)| *k)
        .collect();
    assert_eq!(cuts, [2, 6, 9], "x3, x7, x10 as in the paper");
    for k in cuts {
        app.click_cell(k as usize / ws.cols, k as usize % ws.cols);
        let shown = text(&frame(&app, 120, 30));
        assert!(shown.contains("a cut cell"), "{shown}");
        assert!(!shown.contains("0 cut"), "{shown}");
    }
}

/// The execution's ends by the usual keys: Home / g / 0 to the first step, End / G to the
/// last, f to the livelock cycle's start (Example 1 after the deadlock revision).
#[test]
fn home_end_and_g_walk_to_the_executions_ends() {
    let mut app = opened("paper_example1.toml", "dark");
    press(&mut app, Key::Char(' '));
    let trace = app.analysis.as_ref().unwrap().trace.clone().unwrap();
    let last = trace.steps.len() - 1;
    assert!(last > 1);
    for (key, step) in [
        (Key::End, last),
        (Key::Home, 0),
        (Key::Char('G'), last),
        (Key::Char('g'), 0),
        (Key::Char('G'), last),
        (Key::Char('0'), 0),
    ] {
        press(&mut app, key);
        assert_eq!(app.step, step, "{key:?}");
    }
    press(&mut app, Key::Char('f'));
    match trace.ending {
        specmend::strategy::trace::Ending::Livelock { cycle_start, .. } => {
            assert_eq!(app.step, cycle_start);
        }
        specmend::strategy::trace::Ending::Deadlock { .. } => {
            panic!("Example 1, round 2 livelocks")
        }
    }
}

/// The text inside the bordered panel whose title starts with `title`, all whitespace
/// removed (wrapping may break a line anywhere), or `None` when no such panel is drawn.
fn panel_text(buffer: &Buffer, title: &str) -> Option<String> {
    let area = buffer.area;
    let row = |y: u16| -> Vec<String> {
        (0..area.width)
            .map(|x| buffer[(x, y)].symbol().to_string())
            .collect()
    };
    for y in 0..area.height {
        let cells = row(y);
        let line: String = cells.concat();
        let Some(byte) = line.find(title) else {
            continue;
        };
        let at = line[..byte].chars().count();
        let left = (0..at).rev().find(|&x| cells[x] == "┌")?;
        let right = (at..cells.len()).find(|&x| cells[x] == "┐")?;
        let mut text = String::new();
        for y in y + 1..area.height {
            let cells = row(y);
            if cells[left] == "└" {
                return Some(text.split_whitespace().collect());
            }
            text.push_str(&cells[left + 1..right].concat());
        }
    }
    None
}

/// Nothing cut off at 80×24 or 200×50: on every spec, the execution pane (first and last
/// step), the cell panel and the play panel show the same text as on a terminal large
/// enough for anything, and the revisions' first entry is there whole.
#[test]
fn every_panel_shows_its_whole_text_at_80_by_24_and_200_by_50() {
    for name in [
        "paper_example1.toml",
        "door_grid.toml",
        "factory_grid.toml",
        "door_double_integrator.toml",
        "door_unicycle.toml",
    ] {
        let mut app = opened(name, "dark");
        let steps = app
            .analysis
            .as_ref()
            .and_then(|a| a.trace.as_ref())
            .map_or(0, |t| t.steps.len());
        let mut views: Vec<String> = Vec::new();
        let mut check = |app: &App, what: &str, title: &str| {
            let whole = panel_text(&frame(app, 300, 120), title)
                .unwrap_or_else(|| panic!("{name} {what}: no `{title}` panel"));
            for (w, h) in [(80, 24), (200, 50)] {
                let shown = panel_text(&frame(app, w, h), title)
                    .unwrap_or_else(|| panic!("{name} {what} at {w}×{h}: no panel"));
                assert_eq!(shown, whole, "{name} {what} at {w}×{h} cuts the panel");
            }
            views.push(whole);
        };
        check(&app, "first step", " execution");
        app.step = steps.saturating_sub(1);
        check(&app, "last step", " execution");
        press(&mut app, Key::Char('s'));
        check(&app, "cell", " cell (");
        press(&mut app, Key::Esc);
        if steps > 0 {
            app.step = 0;
            press(&mut app, Key::Char('p'));
            if app.play.is_some() {
                check(&app, "play", " play (");
                press(&mut app, Key::Esc);
            }
        }
        assert!(views.len() >= 3, "{name}");
    }
}

/// A save of random bytes over the watched file says the file cannot be read (it is not
/// UTF-8), not that it is gone; the last good result stays (a bad save loses nothing shown).
#[test]
fn random_bytes_over_the_file_are_not_called_gone() {
    let (dir, file, source) = paper_example_on_disk("random-bytes");
    let mut app = opened_with(source, file.clone(), "dark");
    let before = app.analysis.as_ref().map(|a| a.report.realizable);
    std::fs::write(&file, [0xff_u8, 0xfe, 0x00, 0x80].repeat(1000)).unwrap();
    assert!(!app.reload_from_disk());
    let state = app.file_state.clone().unwrap();
    assert!(
        state.contains("cannot be read") && state.contains("not UTF-8"),
        "{state}"
    );
    assert_eq!(app.analysis.as_ref().map(|a| a.report.realizable), before);
    std::fs::remove_file(&file).unwrap();
    assert!(!app.reload_from_disk());
    assert!(app.file_state.clone().unwrap().contains("is gone"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every view draws at any size down to one cell without a panic (a terminal resized to
/// 1×1 and back once ended the UI): the main view, the help, the selection, play, the messages and
/// a zoomed-out map, and draws the same whole frame afterwards.
#[test]
fn every_view_draws_down_to_one_cell() {
    let sizes = [(1, 1), (2, 1), (1, 2), (3, 3), (12, 4), (40, 6), (80, 24)];
    for name in ["paper_example1.toml", "factory_grid.toml"] {
        let modes: [&[Key]; 6] = [
            &[],
            &[Key::Char('?')],
            &[Key::Char('s'), Key::Char('J')],
            &[Key::Char('p')],
            &[Key::Char('m')],
            &[Key::Char('-'), Key::Char('-')],
        ];
        for keys in modes {
            let mut app = opened(name, "dark");
            for key in keys {
                press(&mut app, *key);
            }
            for (w, h) in sizes {
                let shown = frame(&app, w, h);
                assert_eq!(shown.area, Rect::new(0, 0, w, h), "{name} {keys:?}");
            }
            // And back: a whole frame again, the same as before the squeeze.
            let before = text(&frame(&app, 110, 36));
            for (w, h) in sizes {
                frame(&app, w, h);
            }
            assert_eq!(text(&frame(&app, 110, 36)), before, "{name} {keys:?}");
            assert!(before.trim().len() > 200, "{name} {keys:?}: {before}");
        }
    }
}
