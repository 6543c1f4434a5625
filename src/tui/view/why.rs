//! The why view, in the side panel: the verdict and who is to blame (its title) and why in
//! the diagnosis's own sentences, and the core's lines quoted from the file with their line
//! numbers, sections, roles and what deleting each does to the core and to the file (the
//! labels of `specmend why`, from [`crate::diagnosis::words`]). The selected line's
//! squares are highlighted on the map ([`super::map`]).

use crate::diagnosis::{Blame, CoreLine, Diagnosis, Verdict, words};
use crate::tui::app::App;
use crate::tui::theme::Role;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Block, Borders, Paragraph, Wrap};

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
        lines.push(Line::styled(entry(line, d.verdict), style));
        if i == selected {
            selected_rows.1 = super::wrapped_rows(&lines, width);
        }
    }
    let visible = usize::from(area.height.saturating_sub(2));
    let scroll = selected_rows.1.saturating_sub(visible).min(selected_rows.0);
    let more = if scroll > 0 { " (↑ more)" } else { "" };
    let title = format!(" why: {}{more} ", d.headline);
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
/// diagnosis's sentences (what to fix first, the conflict, the blame, what deleting each line
/// does to the file), and the core's heading with the view's keys.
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
            .chain(&d.deletions)
            .map(|s| Line::from(s.as_str())),
    );
    lines.push(Line::styled(
        format!(
            "{} (↑ ↓, e edits, {}esc closes):",
            words::core_title(1, 1, d.core.len()),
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

/// `line 54  sys.safety #1  !door'  (conflict · core → realizable · delete → fixes the
/// task)`: where the line is, what it says, its role and what deleting it does to the core
/// and to the file, in the labels `specmend why` prints.
fn entry(line: &CoreLine, verdict: Verdict) -> String {
    let labels: Vec<&str> = [
        line.role_label(),
        line.core_label(),
        line.file_label(verdict),
    ]
    .into_iter()
    .filter(|l| !l.is_empty())
    .collect();
    format!(
        "line {}  {}  {}  ({})",
        line.line,
        line.place(),
        line.formula,
        labels.join(" · ")
    )
}
