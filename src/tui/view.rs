//! Drawing one frame from the [`App`]: title, map, revisions, trace (or the why view), status
//! bar, and the help overlay. Pure: the same state draws the same frame (snapshot tests rely on it).

mod map;
mod side;
mod why;

use super::app::{App, KEYMAP};
use crate::tui::theme::Role;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Wrap};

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
    if app.quit_asked {
        draw_quit_question(frame, app, area);
    }
    if app.help {
        draw_help(frame, app, area);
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
    let [title, body, status] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Min(10),
        Constraint::Length(1),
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
    let (rows, cols) = app.map_size()?;
    let (row, col) = map::cell_at(areas(app, area).map, x, y)?;
    (row < rows && col < cols).then_some((row, col))
}

fn draw_title(frame: &mut Frame<'_>, app: &App, area: Rect) {
    let title = Line::from(vec![
        Span::styled(" specmend ", app.theme.style(Role::Title)),
        Span::styled(format!("{}  ", app.name), app.theme.style(Role::Chrome)),
        Span::styled(
            format!("round {} of Algorithm 1", app.round),
            app.theme.style(Role::Chrome),
        ),
        Span::styled("   ? help  q quit", app.theme.style(Role::Chrome)),
    ]);
    frame.render_widget(Paragraph::new(title), area);
}

fn draw_status(frame: &mut Frame<'_>, app: &App, area: Rect) {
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
                count(a.report.winning_initial),
                count(a.report.initial_positions),
                count(a.report.positions)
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
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}

/// A count of positions as people write it: `32`, or `1.2e24` past what digits can show.
fn count(x: f64) -> String {
    if x < 1e15 {
        format!("{x:.0}")
    } else {
        format!("{x:.1e}")
    }
}

/// " (solving the game)": what the worker is computing, when it said.
fn stage_text(app: &App) -> String {
    app.stage
        .as_ref()
        .map_or_else(String::new, |s| format!(" ({s})"))
}

/// The question `q` asks when accepted revisions are not written, in a box of its own (the
/// status bar could cut it), wrapped to the terminal.
fn draw_quit_question(frame: &mut Frame<'_>, app: &App, area: Rect) {
    let unwritten = app.unwritten();
    let copy = app.revised_path();
    let copy = copy.file_name().map_or_else(
        || copy.display().to_string(),
        |n| n.to_string_lossy().into(),
    );
    let what = if unwritten == 1 {
        "1 accepted revision is not written.".to_string()
    } else {
        format!("{unwritten} accepted revisions are not written.")
    };
    let key = |k: &'static str, what: String| {
        Line::from(vec![
            Span::styled(format!("{k:>5}  "), app.theme.style(Role::Title)),
            Span::styled(what, app.theme.style(Role::Chrome)),
        ])
    };
    let lines = vec![
        Line::from(Span::styled(what, app.theme.style(Role::Chrome))),
        Line::from(""),
        key("w", format!("write them to {copy} and quit")),
        key("d", "discard them and quit".into()),
        key("esc", "keep working".into()),
    ];
    let width = 60.min(area.width);
    let height = 9.min(area.height);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    frame.render_widget(Clear, popup);
    frame.render_widget(
        Paragraph::new(lines).wrap(Wrap { trim: false }).block(
            Block::default()
                .borders(Borders::ALL)
                .title(" quit? ")
                .style(app.theme.style(Role::Chrome)),
        ),
        popup,
    );
}

fn draw_help(frame: &mut Frame<'_>, app: &App, area: Rect) {
    // Wide enough for the longest row at the smallest terminal, 80 columns.
    let width = 76.min(area.width);
    let listed: Vec<_> = KEYMAP.iter().filter(|b| b.listed()).collect();
    let height = (listed.len() as u16 + 4).min(area.height);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    let lines: Vec<Line<'_>> = listed
        .iter()
        .map(|b| {
            Line::from(vec![
                Span::styled(format!("{:>12}  ", b.label), app.theme.style(Role::Title)),
                Span::styled(b.what, app.theme.style(Role::Chrome)),
            ])
        })
        .collect();
    frame.render_widget(Clear, popup);
    frame.render_widget(
        Paragraph::new(lines).block(
            Block::default()
                .borders(Borders::ALL)
                .title(" keys (any key closes) ")
                .style(app.theme.style(Role::Chrome)),
        ),
        popup,
    );
}
