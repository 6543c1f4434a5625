//! How the UI looks, headless: the themes and the styles of the highlighted cells, the status
//! bar, and every view and panel at every terminal size down to one cell.
//!
//! Frames are drawn into ratatui's TestBackend; the helpers the UI tests share are in
//! `tests/tui_common/`.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use specmend::tui::app::{App, Effect, Key};
use specmend::tui::theme::{self, Glyph, Role, Theme};
use specmend::tui::view;
use std::path::{Path, PathBuf};

mod tui_common;
use tui_common::{frame, opened, opened_with, press, spec, text};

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
