//! Drawing one frame from the [`App`]: title, map, revisions, trace (or the why view), status
//! bar, and the help overlay. Pure: the same state draws the same frame (snapshot tests rely on it).

mod map;
mod overlay;
mod side;
mod why;

use super::app::App;
use crate::game::count::display;
use crate::tui::theme::Role;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Wrap};

/// The map's zoom levels, most detailed first: (characters per cell, cells per character).
pub use map::LEVELS as ZOOM_LEVELS;

/// The smallest terminal the layout works in.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;

/// Draws the whole UI.
pub fn draw(frame: &mut Frame<'_>, app: &App) {
    let area = frame.area();
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        let text = format!(
            "specmend needs a terminal of at least {MIN_WIDTH}×{MIN_HEIGHT}; this one is {}×{}. Enlarge it, or press q to quit.",
            area.width, area.height
        );
        frame.render_widget(
            Paragraph::new(text)
                .style(app.theme.style(Role::Error))
                .wrap(Wrap { trim: true }),
            area,
        );
        return;
    }
    let Areas {
        title,
        map: left,
        side: right,
        status,
    } = areas(app, area);
    draw_title(frame, app, title);
    map::draw(frame, app, left);
    side::draw(frame, app, right);
    draw_status(frame, app, status);
    if app.log_open {
        overlay::draw_log(frame, app, area);
    }
    if app.quit_asked {
        overlay::draw_quit_question(frame, app, area);
    }
    if app.help {
        overlay::draw_help(frame, app, area);
    }
}

/// Where the panels go in a terminal of size `area`.
struct Areas {
    title: Rect,
    map: Rect,
    side: Rect,
    status: Rect,
}

fn areas(app: &App, area: Rect) -> Areas {
    // The status bar wraps rather than cut a message: up to three rows.
    let status_rows = Paragraph::new(status_line(app))
        .wrap(Wrap { trim: false })
        .line_count(area.width)
        .clamp(1, 3) as u16;
    let [title, body, status] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Min(10),
        Constraint::Length(status_rows),
    ])
    .areas(area);
    let map_width = map::width(app).clamp(30, body.width / 2);
    let [map, side] =
        Layout::horizontal([Constraint::Length(map_width), Constraint::Min(40)]).areas(body);
    Areas {
        title,
        map,
        side,
        status,
    }
}

/// How many rows `lines` take wrapped to `width` columns (ratatui's own count), to scroll a
/// selected entry into view.
fn wrapped_rows(lines: &[Line<'_>], width: u16) -> usize {
    Paragraph::new(lines.to_vec())
        .wrap(Wrap { trim: false })
        .line_count(width)
}

/// The map cell `(row, column)` drawn at terminal position `(x, y)` in a terminal of size
/// `area`, if there is one (a mouse click selects it).
pub fn map_cell_at(app: &App, area: Rect, x: u16, y: u16) -> Option<(usize, usize)> {
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        return None;
    }
    map::cell_at(app, areas(app, area).map, x, y)
}

/// The terminal position at which map cell `(row, col)` is drawn in a terminal of size
/// `area`, if it is in view (the inverse of [`map_cell_at`]).
pub fn map_cell_position(app: &App, area: Rect, row: usize, col: usize) -> Option<(u16, u16)> {
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        return None;
    }
    map::position_of(app, areas(app, area).map, row, col)
}

/// The title bar. The keys at its end always show: a name too long for the terminal is
/// shortened from the left (`…/specs/door.toml`), then the round.
fn draw_title(frame: &mut Frame<'_>, app: &App, area: Rect) {
    const KEYS: &str = "   ? help  m messages  q quit";
    let round = format!("round {} of Algorithm 1", app.round());
    let fixed = " specmend ".chars().count() + 2 + KEYS.chars().count();
    let room = usize::from(area.width).saturating_sub(fixed);
    let (name, round) = if app.name.chars().count() + round.chars().count() <= room {
        (app.name.clone(), round)
    } else {
        let short_round = format!("round {}", app.round());
        let room = room.saturating_sub(short_round.chars().count());
        (shorten_left(&app.name, room), short_round)
    };
    let title = Line::from(vec![
        Span::styled(" specmend ", app.theme.style(Role::Title)),
        Span::styled(format!("{name}  "), app.theme.style(Role::Chrome)),
        Span::styled(round, app.theme.style(Role::Chrome)),
        Span::styled(KEYS, app.theme.style(Role::Chrome)),
    ]);
    frame.render_widget(Paragraph::new(title), area);
}

/// `text` in at most `width` characters, its end kept: `…` replaces what is cut.
fn shorten_left(text: &str, width: usize) -> String {
    let count = text.chars().count();
    if count <= width {
        return text.to_string();
    }
    let kept: String = text.chars().skip(count + 1 - width.max(1)).collect();
    format!("…{kept}")
}

/// The status bar's text: the verdict and its counts, what runs, the file's state, the
/// message.
fn status_line(app: &App) -> Line<'_> {
    let t = &app.theme;
    let mut spans = Vec::new();
    match &app.analysis {
        None if app.busy => spans.push(Span::styled(
            format!(" synthesizing…{}", stage_text(app)),
            t.style(Role::Chrome),
        )),
        None => spans.push(Span::styled(" no result yet", t.style(Role::Chrome))),
        Some(a) => {
            let (word, style) = match (a.report.realizable, a.report.vacuous) {
                (true, false) => ("REALIZABLE", t.style(Role::Good)),
                (true, true) => ("REALIZABLE (vacuous)", t.style(Role::Bad)),
                (false, _) => ("UNREALIZABLE", t.style(Role::Bad)),
            };
            spans.push(Span::styled(format!(" {word} "), style));
            if let Some(f) = &app.file_state {
                spans.push(Span::styled(format!(" {f} "), t.style(Role::Error)));
            }
            let mut facts = format!(
                " {} of {} starts winning, {} positions",
                display(a.report.winning_initial),
                display(a.report.initial_positions),
                display(a.report.positions)
            );
            if app.show_times {
                facts.push_str(&format!(", {:.0} ms", a.elapsed_ms));
            }
            spans.push(Span::styled(facts, t.style(Role::Chrome)));
        }
    }
    if app.busy && app.analysis.is_some() {
        spans.push(Span::styled(
            format!("  re-synthesizing…{} (c cancels)", stage_text(app)),
            t.style(Role::Chrome),
        ));
    }
    if app.error.is_some() {
        spans.push(Span::styled(
            "  error below: the last good result is shown",
            t.style(Role::Error),
        ));
    }
    if app.file_state.is_none() && app.watching {
        spans.push(Span::styled("  watching the file", t.style(Role::Chrome)));
    }
    if let Some(m) = &app.message {
        spans.push(Span::styled(format!("  {m}"), t.style(Role::Chrome)));
    }
    Line::from(spans)
}

fn draw_status(frame: &mut Frame<'_>, app: &App, area: Rect) {
    frame.render_widget(
        Paragraph::new(status_line(app)).wrap(Wrap { trim: false }),
        area,
    );
}

/// " (solving the game)": what the worker is computing, when it said.
fn stage_text(app: &App) -> String {
    app.stage
        .as_ref()
        .map_or_else(String::new, |s| format!(" ({s})"))
}
