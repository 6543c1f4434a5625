//! The overlays drawn over the main view: the help, the message log and the quit question,
//! each in a box centred on the terminal, wrapped to it.

use super::super::app::{App, KEYMAP};
use crate::tui::theme::Role;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Wrap};

/// A box of at most `width × height` centred in `area`.
fn centred(area: Rect, width: u16, height: u16) -> Rect {
    let (width, height) = (width.min(area.width), height.min(area.height));
    Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    }
}

/// The session's messages, newest last, over the whole terminal; the newest that fit are
/// shown whole.
pub(super) fn draw_log(frame: &mut Frame<'_>, app: &App, area: Rect) {
    let popup = area;
    let inner_width = popup.width.saturating_sub(2).max(1);
    let inner_height = usize::from(popup.height.saturating_sub(2));
    let mut lines: Vec<Line<'_>> = app
        .log
        .iter()
        .map(|m| {
            Line::from(Span::styled(
                format!("· {m}"),
                app.theme.style(Role::Chrome),
            ))
        })
        .collect();
    if lines.is_empty() {
        lines.push(Line::from("no messages yet"));
    }
    // Drop the oldest until the rest fit.
    while lines.len() > 1 && super::wrapped_rows(&lines, inner_width) > inner_height {
        lines.remove(0);
    }
    frame.render_widget(Clear, popup);
    frame.render_widget(
        Paragraph::new(lines).wrap(Wrap { trim: false }).block(
            Block::default()
                .borders(Borders::ALL)
                .title(" messages, newest last (any key closes) ")
                .style(app.theme.style(Role::Chrome)),
        ),
        popup,
    );
}

/// The question `q` asks when accepted revisions are not written, in a box of its own (the
/// status bar could cut it), wrapped to the terminal.
pub(super) fn draw_quit_question(frame: &mut Frame<'_>, app: &App, area: Rect) {
    let copy = app.revised_path();
    let copy = copy.file_name().map_or_else(
        || copy.display().to_string(),
        |n| n.to_string_lossy().into(),
    );
    let what = app.unwritten_sentence();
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
    let popup = centred(area, 60, 9);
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

pub(super) fn draw_help(frame: &mut Frame<'_>, app: &App, area: Rect) {
    // Wide enough for the longest row at the smallest terminal, 80 columns.
    let listed: Vec<_> = KEYMAP.iter().filter(|b| b.listed()).collect();
    let popup = centred(area, 76, listed.len() as u16 + 4);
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
