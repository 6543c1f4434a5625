//! The why view, in the side panel: who is to blame (its title) and why in the diagnosis's
//! own sentences, the initial cells that lose, and the core's lines quoted from the file with
//! their line numbers and sections and what dropping each gives. The selected line's
//! squares are highlighted on the map ([`super::map`]).

use crate::diagnosis::{Blame, CoreLine, Diagnosis, Dropping, Verdict};
use crate::tui::app::App;
use crate::tui::theme::Role;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Block, Borders, Paragraph, Wrap};

/// Most characters of losing cell names listed.
const CELL_NAMES: usize = 160;

/// The why panel in `area`: the explanation, then the core's lines, scrolled to keep the
/// selected one in view.
pub fn draw(frame: &mut Frame<'_>, app: &App, area: Rect) {
    let Some((why, selected)) = app.why_shown() else {
        return;
    };
    let t = &app.theme;
    let d = &why.diagnosis;
    let mut lines = explanation(app, d);
    let width = area.width.saturating_sub(2).max(1);
    let mut selected_rows = (0, 0);
    for (i, line) in d.core.iter().enumerate() {
        let mut style = t.style(Role::Title);
        if i == selected {
            selected_rows.0 = super::wrapped_rows(&lines, width);
            style = style.patch(t.style(Role::Selected));
        }
        lines.push(Line::styled(
            format!("{}  ({})", quoted(line), dropping(line.dropping)),
            style,
        ));
        if i == selected {
            selected_rows.1 = super::wrapped_rows(&lines, width);
        }
    }
    let visible = usize::from(area.height.saturating_sub(2));
    let scroll = selected_rows.1.saturating_sub(visible).min(selected_rows.0);
    let more = if scroll > 0 { " (↑ more)" } else { "" };
    let title = format!(" why: {}{more} ", headline(d));
    frame.render_widget(
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .scroll((u16::try_from(scroll).unwrap_or(u16::MAX), 0))
            .block(Block::default().borders(Borders::ALL).title(title))
            .style(t.style(Role::Chrome)),
        area,
    );
}

/// Everything above the core's lines: why the paper's revisions do not apply, the
/// diagnosis's sentences, the starts that lose, and the core's heading with the view's keys.
fn explanation<'a>(app: &'a App, d: &'a Diagnosis) -> Vec<Line<'a>> {
    let t = &app.theme;
    let mut lines = Vec::new();
    // Why the paper's revisions found nothing, when the environment is to blame (when the
    // robot is, the diagnosis's first sentence says why none can apply).
    if d.blame == Some(Blame::Environment)
        && let Some(none) = app
            .analysis
            .as_ref()
            .and_then(|a| a.why_no_revisions.as_ref())
    {
        lines.push(Line::from(none.as_str()));
    }
    lines.extend(
        d.sentences
            .iter()
            .filter(|s| !about_one_line(s, &d.core))
            .map(|s| Line::from(s.as_str())),
    );
    if let Some(starts) = losing_starts(d) {
        lines.push(Line::from(starts));
    }
    lines.push(Line::styled(
        format!(
            "core, {} (↑ ↓, e edits, {}esc closes):",
            match d.core.len() {
                1 => "1 line".to_string(),
                n => format!("{n} lines"),
            },
            if d.blame == Some(Blame::Robot) {
                "d drops it, "
            } else {
                ""
            }
        ),
        t.style(Role::Title),
    ));
    lines
}

/// Whether `sentence` is the diagnosis's word on what dropping one line of `core` gives
/// ("Without line 54 (sys.safety #1) …", "Line 3 (env.init #1) is part of …"): the list
/// of the core's lines says it beside the line, so the panel leaves the sentence out (a
/// sentence worded otherwise is shown: nothing is lost if the wording changes).
fn about_one_line(sentence: &str, core: &[CoreLine]) -> bool {
    core.iter().any(|l| {
        let at = format!("{} ({} #{})", l.line, l.section, l.index + 1);
        sentence.starts_with(&format!("Without line {at}"))
            || sentence.starts_with(&format!("Line {at}"))
    })
}

/// Who is to blame (the status bar says the verdict), or the kind of failure, as
/// `specmend why` heads it.
fn headline(d: &Diagnosis) -> String {
    match (d.verdict, d.blame) {
        (Verdict::Realizable, _) => "realizable".into(),
        (Verdict::Vacuous, _) => "realizable, but only vacuously".into(),
        (Verdict::NoInitialPosition, _) => "no initial position".into(),
        (Verdict::Unrealizable, Some(b)) => format!("the {} is to blame", b.word()),
        (Verdict::Unrealizable, None) => "unrealizable".into(),
    }
}

/// `line 54  sys.safety #1  !door'`: where the line is and what it says.
fn quoted(line: &CoreLine) -> String {
    format!(
        "line {}  {} #{}  {}",
        line.line,
        line.section,
        line.index + 1,
        line.formula
    )
}

/// What the core becomes without the line.
fn dropping(d: Dropping) -> &'static str {
    match d {
        Dropping::Realizable => "drop it → realizable",
        Dropping::Vacuous => "drop it → realizable only vacuously: no fix",
        Dropping::Conflicting => "part of the conflict",
    }
}

/// "Losing even if the environment helps: 30 of 30 initial positions, in x1, x2, …": the
/// starts the diagnosis names (when it names cells).
fn losing_starts(d: &Diagnosis) -> Option<String> {
    if d.starts.cells.is_empty() {
        return None;
    }
    let (what, losing) = match d.blame {
        Some(Blame::Robot) => (
            "Losing even if the environment helps",
            d.starts.losing_together,
        ),
        _ => ("Losing", d.starts.losing),
    };
    Some(format!(
        "{what}: {} of {} initial positions, in {}.",
        count(losing),
        count(d.starts.total),
        names(&d.starts.cells)
    ))
}

/// Cell names joined, up to about [`CELL_NAMES`] characters, then `…` (the diagnosis lists
/// a bounded number of cells itself, so the rest is not counted).
fn names(cells: &[String]) -> String {
    let mut shown = String::new();
    for name in cells {
        if !shown.is_empty() && shown.len() + name.len() > CELL_NAMES {
            return format!("{shown}, …");
        }
        if !shown.is_empty() {
            shown.push_str(", ");
        }
        shown.push_str(name);
    }
    shown
}

/// A count of positions: whole numbers as such, huge ones in scientific notation.
fn count(x: f64) -> String {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        format!("{x:.0}")
    } else {
        format!("{x:.3e}")
    }
}
