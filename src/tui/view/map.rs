//! The workspace as a character map: regions in their colours (the map's own characters),
//! obstacles, the execution's path coloured by the environment's state, deadlock, committed
//! and cut cells with their own glyphs as well as colours, the squares the why view's
//! selected line mentions, the robot at the current step, and a legend.

use crate::tui::analysis::{Analysis, Mark};
use crate::tui::app::App;
use crate::tui::theme::{Glyph, Role};
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph, Wrap};

/// Columns the map panel wants.
pub fn width(app: &App) -> u16 {
    let cols = app
        .analysis
        .as_ref()
        .and_then(|a| a.workspace.as_ref())
        .map_or(20, |w| w.cols);
    u16::try_from(cols + 4).unwrap_or(u16::MAX)
}

/// The map cell under terminal position `(x, y)` when the map panel is `area`: the rows
/// start inside the border, the columns after the border and one space.
pub fn cell_at(area: Rect, x: u16, y: u16) -> Option<(usize, usize)> {
    let col = x.checked_sub(area.x + 2)?;
    let row = y.checked_sub(area.y + 1)?;
    (x < area.x + area.width - 1 && y < area.y + area.height - 1)
        .then_some((usize::from(row), usize::from(col)))
}

pub fn draw(frame: &mut Frame<'_>, app: &App, area: Rect) {
    let block = Block::default()
        .borders(Borders::ALL)
        .title(" workspace ")
        .style(app.theme.style(Role::Chrome));
    let map = match &app.analysis {
        Some(a) if a.workspace.is_some() => Paragraph::new(map_lines(app, a)),
        // A message, not a map: wrapped to the panel.
        Some(_) => Paragraph::new("(a slugs file has no workspace)").wrap(Wrap { trim: true }),
        None => Paragraph::new("synthesizing…"),
    };
    frame.render_widget(map.block(block), area);
}

fn map_lines<'a>(app: &'a App, a: &'a Analysis) -> Vec<Line<'a>> {
    let t = &app.theme;
    let Some(ws) = &a.workspace else {
        return Vec::new();
    };
    let robot = match (&app.play, &a.counter) {
        (Some(play), Some(counter)) => play.path.last().map(|&q| counter.place(q)),
        _ => a.placed.get(app.step).cloned(),
    };
    let robot_glyph = robot
        .as_ref()
        .and_then(|p| p.heading)
        .map_or_else(|| t.glyph(Glyph::Robot), arrow);
    let robot = robot.and_then(|p| p.square);
    let mut path: std::collections::BTreeMap<u32, bool> = std::collections::BTreeMap::new();
    for p in a.placed.iter().take(app.step + 1) {
        if let Some(k) = p.square {
            path.insert(k, p.inputs_on);
        }
    }
    let mentioned: &[u32] = app
        .why_shown()
        .and_then(|(why, line)| why.mentioned.get(line))
        .map_or(&[], Vec::as_slice);
    let region_of = |k: u32| {
        ws.regions
            .iter()
            .position(|r| r.cells.binary_search(&k).is_ok())
    };
    let mut lines = Vec::new();
    for row in 0..ws.rows {
        let mut spans = vec![Span::raw(" ")];
        for col in 0..ws.cols {
            let k = u32::try_from(row * ws.cols + col).unwrap_or(u32::MAX);
            let ch = ws.map[row][col];
            let (glyph, style): (char, Style) = if Some(k) == robot {
                (robot_glyph, t.style(Role::Robot))
            } else if mentioned.binary_search(&k).is_ok() {
                (t.glyph(Glyph::Mentioned), t.style(Role::Mentioned))
            } else if let Some(mark) = a.marks.get(&k) {
                match mark {
                    Mark::Deadlock => (t.glyph(Glyph::Deadlock), t.style(Role::Deadlock)),
                    Mark::Committed => (t.glyph(Glyph::Committed), t.style(Role::Committed)),
                    Mark::Cut => (t.glyph(Glyph::Cut), t.style(Role::Cut)),
                }
            } else if let Some(&on) = path.get(&k) {
                let role = if on { Role::TraceOn } else { Role::TraceOff };
                (t.glyph(Glyph::Trace), t.style(role))
            } else if ws.obstacles.binary_search(&k).is_ok() {
                ('#', t.style(Role::Obstacle))
            } else if let Some(r) = region_of(k) {
                (ch, t.region(r))
            } else {
                (ch, t.style(Role::Free))
            };
            let style = if app.cursor == Some((row, col)) {
                style.add_modifier(ratatui::style::Modifier::REVERSED)
            } else {
                style
            };
            spans.push(Span::styled(glyph.to_string(), style));
        }
        lines.push(Line::from(spans));
    }
    lines.push(Line::from(""));
    for (i, r) in ws.regions.iter().enumerate() {
        let chars: String = r.chars.iter().collect();
        lines.push(Line::from(vec![
            Span::styled(format!(" {chars} "), t.region(i)),
            Span::styled(r.name.clone(), t.style(Role::Chrome)),
        ]));
    }
    if !ws.obstacles.is_empty() {
        lines.push(Line::from(vec![
            Span::styled(" # ", t.style(Role::Obstacle)),
            Span::styled("obstacle", t.style(Role::Chrome)),
        ]));
    }
    let mut legend = vec![
        (Glyph::Robot, Role::Robot, "robot at this step"),
        (Glyph::Trace, Role::TraceOff, "path (inputs off)"),
        (Glyph::Trace, Role::TraceOn, "path (an input on)"),
        (Glyph::Deadlock, Role::Deadlock, "deadlock"),
        (Glyph::Committed, Role::Committed, "deadlock-committed"),
        (Glyph::Cut, Role::Cut, "cut (livelock)"),
    ];
    if app.why_shown().is_some() {
        legend.push((Glyph::Mentioned, Role::Mentioned, "in the selected line"));
    }
    let heading = a.placed.iter().any(|p| p.heading.is_some());
    for (glyph, role, what) in legend {
        let (shown, what) = if heading && glyph == Glyph::Robot {
            ('→', "robot and its heading")
        } else {
            (t.glyph(glyph), what)
        };
        lines.push(Line::from(vec![
            Span::styled(format!(" {shown} "), t.style(role)),
            Span::styled(what, t.style(Role::Chrome)),
        ]));
    }
    lines
}

/// The arrow nearest a heading (radians counter-clockwise from +x; the map has y up).
fn arrow(heading: f64) -> char {
    const ARROWS: [char; 8] = ['→', '↗', '↑', '↖', '←', '↙', '↓', '↘'];
    let eighth = (heading / std::f64::consts::FRAC_PI_4).round();
    // rem_euclid keeps the index in 0..8 for any heading, negative ones included.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let index = (eighth.rem_euclid(8.0)) as usize;
    ARROWS[index % 8]
}
