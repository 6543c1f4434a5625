//! The map and the execution on it, headless: stepping, the robot's mark and heading, the
//! selected cell, clicks, a large map that pans and zooms, the legend, and play mode against the
//! counterstrategy.
//!
//! Frames are drawn into ratatui's TestBackend; the helpers the UI tests share are in
//! `tests/tui_common/`.

use ratatui::layout::Rect;
use specmend::tui::app::{App, Key};
use specmend::tui::theme::{self, Glyph, Role};
use specmend::tui::view;
use std::path::PathBuf;

mod tui_common;
use tui_common::{frame, opened, opened_with, press, text};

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
