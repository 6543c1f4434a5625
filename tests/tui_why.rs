//! The why view when the robot is to blame, headless: the diagnosis said in the panel and
//! marked on the map.
//!
//! Frames are drawn into ratatui's TestBackend; the helpers the UI tests share are in
//! `tests/tui_common/`.

use ratatui::buffer::Buffer;
use specmend::tui::app::{App, Effect, Key};
use specmend::tui::theme::{Glyph, Role};
use specmend::tui::view;
use std::path::PathBuf;

mod tui_common;
use tui_common::{door_grid_robot_to_blame, frame, opened_with, press, text};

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
