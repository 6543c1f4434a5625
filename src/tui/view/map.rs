//! The workspace as a character map: regions in their colours (the map's own characters),
//! obstacles, the execution's path coloured and drawn by the environment's state, deadlock,
//! committed and cut cells with their own glyphs as well as colours, the squares the why
//! view's selected line mentions, the robot at the current step (what lies under it stays
//! visible), and a legend that always shows. A map too big for its panel pans to follow the
//! cursor or the robot, with rulers, and zooms out to blocks of cells ([`viewport`]).

mod viewport;

use crate::tui::analysis::{Analysis, Mark};
use crate::tui::app::App;
use crate::tui::theme::{Glyph, Role, Theme};
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph, Wrap};
use std::collections::BTreeMap;
pub use viewport::{LEVELS, Viewport};

/// Columns the map panel wants: the whole map in square cells, with its border.
pub fn width(app: &App) -> u16 {
    let cols = app
        .analysis
        .as_ref()
        .and_then(|a| a.workspace.as_ref())
        .map_or(20, |w| w.cols);
    u16::try_from(2 * cols + 3).unwrap_or(u16::MAX)
}

/// The map cell under terminal position `(x, y)` when the map panel is `area`.
pub fn cell_at(app: &App, area: Rect, x: u16, y: u16) -> Option<(usize, usize)> {
    let a = app.analysis.as_ref()?;
    let ws = a.workspace.as_ref()?;
    let (view, ..) = layout(app, a, &Marks::of(app, a), area);
    view.cell_at(x, y, (ws.rows, ws.cols))
}

/// Where map cell `(row, col)` is drawn when the map panel is `area`, if it is in view.
pub fn position_of(app: &App, area: Rect, row: usize, col: usize) -> Option<(u16, u16)> {
    let a = app.analysis.as_ref().filter(|a| a.workspace.is_some())?;
    let (view, ..) = layout(app, a, &Marks::of(app, a), area);
    view.position_of(row, col)
}

pub fn draw(frame: &mut Frame<'_>, app: &App, area: Rect) {
    let block = Block::default()
        .borders(Borders::ALL)
        .style(app.theme.style(Role::Chrome));
    let Some(a) = app.analysis.as_ref().filter(|a| a.workspace.is_some()) else {
        let text = if app.analysis.is_some() {
            // A message, not a map: wrapped to the panel.
            "(no workspace: the game is over variables, not cells; each step shows their values beside this panel)"
        } else {
            "synthesizing…"
        };
        frame.render_widget(
            Paragraph::new(text)
                .wrap(Wrap { trim: true })
                .block(block.title(" workspace ")),
            area,
        );
        return;
    };
    let marks = Marks::of(app, a);
    let (view, legend_rows, full) = layout(app, a, &marks, area);
    let inner = block.inner(area);
    frame.render_widget(block.title(title(app, a, &view, area.width)), area);
    frame.render_widget(Paragraph::new(map_lines(app, a, &marks, &view)), inner);
    // The legend under the map, after a blank row.
    let below = view.cells.y + u16::try_from(view.rows_shown).unwrap_or(0) + 1;
    let legend_area = Rect {
        y: below.min(inner.y + inner.height - legend_rows),
        height: legend_rows,
        ..inner
    };
    let lines = legend(app, a, &marks, view.scale, full);
    frame.render_widget(
        Paragraph::new(lines).wrap(Wrap { trim: false }),
        legend_area,
    );
}

/// Rows `lines` take wrapped to `width`.
fn legend_rows(lines: &[Line<'_>], width: u16) -> u16 {
    u16::try_from(super::wrapped_rows(lines, width)).unwrap_or(u16::MAX)
}

/// The viewport, the legend's rows and whether the legend is one entry a row, in the map
/// panel `area`: one entry a row below the map when both fit, otherwise run together into as
/// few rows as it takes (at most half the panel).
fn layout(app: &App, a: &Analysis, marks: &Marks<'_>, area: Rect) -> (Viewport, u16, bool) {
    let inner = Block::default().borders(Borders::ALL).inner(area);
    let (rows, cols) = a.workspace.as_ref().map_or((0, 0), |w| (w.rows, w.cols));
    let focus = focus(app, a);
    // The auto zoom never draws blocks, so only a chosen level has a scale above 1.
    let scale = app.zoom.map_or(1, |z| LEVELS[z.min(LEVELS.len() - 1)].1);
    let full_rows = legend_rows(&legend(app, a, marks, scale, true), inner.width);
    let with_full = Rect {
        height: inner.height.saturating_sub(full_rows + 1),
        ..inner
    };
    let view = Viewport::new(with_full, (rows, cols), app.zoom, focus);
    let all_shown = view.rows_shown == rows.div_ceil(view.scale)
        && view.cols_shown == cols.div_ceil(view.scale);
    if all_shown && full_rows + 1 < inner.height {
        return (view, full_rows, true);
    }
    let compact_rows =
        legend_rows(&legend(app, a, marks, scale, false), inner.width).min(inner.height / 2);
    let rest = Rect {
        height: inner.height.saturating_sub(compact_rows + 1),
        ..inner
    };
    (
        Viewport::new(rest, (rows, cols), app.zoom, focus),
        compact_rows,
        false,
    )
}

/// What the window follows: the cursor when selecting, else the robot.
fn focus(app: &App, a: &Analysis) -> (usize, usize) {
    let cols = a.workspace.as_ref().map_or(1, |w| w.cols.max(1));
    app.cursor.unwrap_or_else(|| {
        robot_place(app, a)
            .and_then(|p| p.square)
            .map_or((0, 0), |k| (k as usize / cols, k as usize % cols))
    })
}

fn robot_place(app: &App, a: &Analysis) -> Option<crate::tui::analysis::PlacedStep> {
    match (&app.play, &a.counter) {
        (Some(play), Some(counter)) => play.path.last().map(|&q| counter.place(q)),
        _ => a.placed.get(app.step).cloned(),
    }
}

/// The panel's title: the cell under the cursor when selecting, and the zoom when the map
/// is zoomed out; shortened to fit the panel's `width`.
fn title(app: &App, a: &Analysis, view: &Viewport, width: u16) -> String {
    let cell = match (app.cursor, &a.workspace) {
        (Some((row, col)), Some(ws)) => Some((row * ws.cols + col + 1, row, col)),
        _ => None,
    };
    let zoom = (view.scale > 1).then_some(view.scale);
    let long = {
        let mut t = " workspace".to_string();
        if let Some((name, row, col)) = cell {
            t.push_str(&format!(" · x{name} row {row} col {col}"));
        }
        if let Some(k) = zoom {
            t.push_str(&format!(" · {k}×{k} cells a character"));
        }
        t + " "
    };
    if long.chars().count() + 2 <= usize::from(width) {
        return long;
    }
    let mut short = String::new();
    if let Some((name, row, col)) = cell {
        short.push_str(&format!(" x{name} r{row} c{col}"));
    } else {
        short.push_str(" workspace");
    }
    if let Some(k) = zoom {
        short.push_str(&format!(" {k}×{k}"));
    }
    short + " "
}

/// A highlight a cell can carry besides the robot, most important last.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Highlight {
    PathOff,
    PathOn,
    Mark(Mark),
    Mentioned,
}

impl Highlight {
    fn look(self, t: &Theme) -> (char, Style) {
        match self {
            Highlight::PathOff => (t.glyph(Glyph::TraceOff), t.style(Role::TraceOff)),
            Highlight::PathOn => (t.glyph(Glyph::TraceOn), t.style(Role::TraceOn)),
            Highlight::Mark(Mark::Cut) => (t.glyph(Glyph::Cut), t.style(Role::Cut)),
            Highlight::Mark(Mark::Committed) => {
                (t.glyph(Glyph::Committed), t.style(Role::Committed))
            }
            Highlight::Mark(Mark::Deadlock) => (t.glyph(Glyph::Deadlock), t.style(Role::Deadlock)),
            Highlight::Mentioned => (t.glyph(Glyph::Mentioned), t.style(Role::Mentioned)),
        }
    }

    fn word(self) -> &'static str {
        match self {
            Highlight::PathOff | Highlight::PathOn => "path",
            Highlight::Mark(Mark::Cut) => "cut",
            Highlight::Mark(Mark::Committed) => "deadlock-committed",
            Highlight::Mark(Mark::Deadlock) => "deadlock",
            Highlight::Mentioned => "mentioned",
        }
    }
}

/// Every highlighted square of the frame.
struct Marks<'a> {
    robot: Option<u32>,
    robot_glyph: char,
    /// The path so far: square → an input was on there.
    path: BTreeMap<u32, bool>,
    mentioned: &'a [u32],
    marks: &'a BTreeMap<u32, Mark>,
}

impl<'a> Marks<'a> {
    fn of(app: &'a App, a: &'a Analysis) -> Marks<'a> {
        let robot = robot_place(app, a);
        let robot_glyph = robot
            .as_ref()
            .and_then(|p| p.heading)
            .map_or_else(|| app.theme.glyph(Glyph::Robot), arrow);
        let mut path = BTreeMap::new();
        for p in a.placed.iter().take(app.step + 1) {
            if let Some(k) = p.square {
                path.insert(k, p.inputs_on);
            }
        }
        Marks {
            robot: robot.and_then(|p| p.square),
            robot_glyph,
            path,
            mentioned: app
                .why_shown()
                .and_then(|(why, line)| why.mentioned.get(line))
                .map_or(&[], Vec::as_slice),
            marks: &a.marks,
        }
    }

    /// A mark the robot hides at square `k` (the path under it is no news: the robot is
    /// always at the path's end).
    fn under_robot(&self, k: u32) -> Option<Highlight> {
        self.highlight(k)
            .filter(|h| !matches!(h, Highlight::PathOff | Highlight::PathOn))
    }

    /// The most important highlight of square `k` other than the robot.
    fn highlight(&self, k: u32) -> Option<Highlight> {
        if self.mentioned.binary_search(&k).is_ok() {
            Some(Highlight::Mentioned)
        } else if let Some(&mark) = self.marks.get(&k) {
            Some(Highlight::Mark(mark))
        } else {
            self.path.get(&k).map(|&on| {
                if on {
                    Highlight::PathOn
                } else {
                    Highlight::PathOff
                }
            })
        }
    }
}

/// The robot on square `robot`: what lies under it kept as its background and an underline.
fn robot_look(t: &Theme, marks: &Marks<'_>, robot: u32) -> (char, Style) {
    let mut style = t.style(Role::Robot);
    if let Some(under) = marks.under_robot(robot) {
        let (_, below) = under.look(t);
        if let Some(colour) = below.bg.or(below.fg) {
            style = style.bg(colour);
        }
        style = style.add_modifier(Modifier::UNDERLINED);
    }
    (marks.robot_glyph, style)
}

/// How one drawn character looks: the robot over everything (what lies under it kept as its
/// background and an underline), then the highlights, obstacles, regions, free cells. A
/// zoomed-out character shows its block's most important content.
fn look(
    app: &App,
    a: &Analysis,
    marks: &Marks<'_>,
    rows: std::ops::Range<usize>,
    cols: std::ops::Range<usize>,
) -> (char, Style) {
    let t = &app.theme;
    let Some(ws) = &a.workspace else {
        return (' ', Style::default());
    };
    let squares = || {
        rows.clone()
            .flat_map(|r| cols.clone().map(move |c| (r, c)))
            .map(|(r, c)| {
                (
                    u32::try_from(r * ws.cols + c).unwrap_or(u32::MAX),
                    ws.map[r][c],
                )
            })
    };
    let top = squares().filter_map(|(k, _)| marks.highlight(k)).max();
    if let Some(robot) = marks.robot.filter(|k| squares().any(|(s, _)| s == *k)) {
        return robot_look(t, marks, robot);
    }
    if let Some(h) = top {
        return h.look(t);
    }
    let region_of = |k: u32| {
        ws.regions
            .iter()
            .position(|r| r.cells.binary_search(&k).is_ok())
    };
    if let Some((k, ch)) = squares().find(|&(k, _)| region_of(k).is_some()) {
        let blocked = ws.obstacles.binary_search(&k).is_ok();
        if !blocked {
            return (ch, t.region(region_of(k).unwrap_or(0)));
        }
    }
    let blocked = squares()
        .filter(|(k, _)| ws.obstacles.binary_search(k).is_ok())
        .count();
    match squares().find(|(k, _)| ws.obstacles.binary_search(k).is_err()) {
        // A zoomed-out block with walls in part of it: the walls stay visible.
        Some(_) if blocked > 0 => (PART_BLOCKED, t.style(Role::Obstacle)),
        Some((_, ch)) => (ch, t.style(Role::Free)),
        None => ('#', t.style(Role::Obstacle)),
    }
}

/// A zoomed-out block that is partly obstacle.
const PART_BLOCKED: char = '▒';

fn map_lines<'a>(
    app: &'a App,
    a: &'a Analysis,
    marks: &Marks<'_>,
    view: &Viewport,
) -> Vec<Line<'a>> {
    let t = &app.theme;
    let Some(ws) = &a.workspace else {
        return Vec::new();
    };
    let mut lines = Vec::new();
    if !view.whole {
        lines.push(column_ruler(view, ws.cols, t));
    }
    let cursor = app.cursor;
    for down in 0..view.rows_shown {
        let rows = view.rows_of(down, ws.rows);
        let mut spans = vec![Span::raw(" ")];
        if view.gutter > 0 {
            let label = format!("{:>w$} ", rows.start, w = usize::from(view.gutter) - 1);
            spans.push(Span::styled(label, t.style(Role::Chrome)));
        }
        for across in 0..view.cols_shown {
            let cols = view.cols_of(across, ws.cols);
            let (glyph, style) = look(app, a, marks, rows.clone(), cols.clone());
            let style = match cursor {
                Some((r, c)) if rows.contains(&r) && cols.contains(&c) => {
                    style.add_modifier(Modifier::REVERSED)
                }
                _ => style,
            };
            let mut text = glyph.to_string();
            text.extend(std::iter::repeat_n(' ', view.cell_width - 1));
            spans.push(Span::styled(text, style));
        }
        lines.push(Line::from(spans));
    }
    lines
}

/// The column numbers above a panned or zoomed map, as far apart as they need to be.
fn column_ruler(view: &Viewport, cols: usize, t: &Theme) -> Line<'static> {
    let width = view.cols_shown * view.cell_width;
    let label_room = viewport::digits(cols.saturating_sub(1)) + 1;
    // Label every `every` blocks: the smallest of 1, 2, 5, 10, 20, 50, … that leaves room.
    let every = [1, 2, 5]
        .into_iter()
        .cycle()
        .scan(1, |decade, m| {
            let step = m * *decade;
            if m == 5 {
                *decade *= 10;
            }
            Some(step)
        })
        .find(|&step| step * view.cell_width >= label_room)
        .unwrap_or(1);
    let mut ruler = vec![' '; width];
    let first_block = view.first_col / view.scale;
    for across in 0..view.cols_shown {
        if !(first_block + across).is_multiple_of(every) {
            continue;
        }
        let label = (view.first_col + across * view.scale).to_string();
        let at = across * view.cell_width;
        if at + label.len() <= width {
            for (i, ch) in label.chars().enumerate() {
                ruler[at + i] = ch;
            }
        }
    }
    let lead = " ".repeat(1 + usize::from(view.gutter));
    Line::styled(
        format!("{lead}{}", ruler.into_iter().collect::<String>()),
        t.style(Role::Chrome),
    )
}

/// The legend: the regions, obstacles and every highlight, one entry a row (`full`) or run
/// together into a paragraph; first, when the robot stands on a highlight, which one.
fn legend<'a>(
    app: &'a App,
    a: &'a Analysis,
    marks: &Marks<'_>,
    view_scale: usize,
    full: bool,
) -> Vec<Line<'a>> {
    let t = &app.theme;
    let Some(ws) = &a.workspace else {
        return Vec::new();
    };
    let mut entries: Vec<(String, Style, String)> = Vec::new();
    if let Some(robot) = marks.robot
        && let Some(under) = marks.under_robot(robot)
    {
        let (glyph, style) = robot_look(t, marks, robot);
        entries.push((
            glyph.to_string(),
            style,
            format!("the robot stands on a {} cell", under.word()),
        ));
    }
    for (i, r) in ws.regions.iter().enumerate() {
        entries.push((r.chars.iter().collect(), t.region(i), r.name.clone()));
    }
    if !ws.obstacles.is_empty() {
        entries.push(("#".into(), t.style(Role::Obstacle), "obstacle".into()));
        if view_scale > 1 {
            entries.push((
                PART_BLOCKED.to_string(),
                t.style(Role::Obstacle),
                "obstacle in part of the block".into(),
            ));
        }
    }
    let heading = a.placed.iter().any(|p| p.heading.is_some());
    let robot = if heading {
        ('→', "robot and its heading")
    } else {
        (t.glyph(Glyph::Robot), "robot at this step")
    };
    entries.push((robot.0.to_string(), t.style(Role::Robot), robot.1.into()));
    let mut highlights = vec![
        (Glyph::TraceOff, Role::TraceOff, "path (inputs off)"),
        (Glyph::TraceOn, Role::TraceOn, "path (an input on)"),
        (Glyph::Deadlock, Role::Deadlock, "deadlock"),
        (Glyph::Committed, Role::Committed, "deadlock-committed"),
        (Glyph::Cut, Role::Cut, "cut (livelock)"),
    ];
    if app.why_shown().is_some() {
        highlights.push((Glyph::Mentioned, Role::Mentioned, "in the selected line"));
    }
    for (glyph, role, what) in highlights {
        entries.push((t.glyph(glyph).to_string(), t.style(role), what.into()));
    }
    if full {
        return entries
            .into_iter()
            .map(|(glyph, style, what)| {
                Line::from(vec![
                    Span::styled(format!(" {glyph} "), style),
                    Span::styled(what, t.style(Role::Chrome)),
                ])
            })
            .collect();
    }
    let mut spans = Vec::new();
    for (glyph, style, what) in entries {
        spans.push(Span::styled(format!(" {glyph} "), style));
        spans.push(Span::styled(format!("{what} "), t.style(Role::Chrome)));
    }
    vec![Line::from(spans)]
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
