//! Problems located in a spec file, rendered as `path:line:column: error: ...` with a caret.

use super::SpecError;
use super::ast::{Span, Warning};

/// Lines longer than this (in characters) are shown as a window around the caret.
const MAX_SHOWN_LINE: usize = 160;
/// How many characters of context a windowed line keeps before the caret.
const WINDOW_BEFORE: usize = 60;

/// At most this many characters of user text are quoted in a message.
const MAX_QUOTED: usize = 40;

/// `text` for quoting in a message, cut to [`MAX_QUOTED`] characters.
pub(crate) fn clip(text: &str) -> std::borrow::Cow<'_, str> {
    match text.char_indices().nth(MAX_QUOTED) {
        None => text.into(),
        Some((at, _)) => format!("{}…", &text[..at]).into(),
    }
}

/// A problem with a byte range in the file, before it is rendered.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Diagnostic {
    pub span: Span,
    pub message: String,
    /// Shown after the caret as `= note`.
    pub notes: Vec<String>,
}

impl Diagnostic {
    pub fn new(span: Span, message: impl Into<String>) -> Self {
        Diagnostic {
            span,
            message: message.into(),
            notes: Vec::new(),
        }
    }

    #[must_use]
    pub fn note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }
}

/// The 1-based line and column (in characters) of a byte offset, clamped into the text and
/// moved back to a character boundary.
pub(crate) fn line_column(source: &str, offset: usize) -> (usize, usize) {
    let offset = floor_boundary(source, offset);
    let before = &source[..offset];
    let line = before.bytes().filter(|&b| b == b'\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, source[line_start..offset].chars().count() + 1)
}

fn floor_boundary(source: &str, offset: usize) -> usize {
    let mut offset = offset.min(source.len());
    while !source.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}

/// `severity` is `error` or `warning`. Returns the line, the column and the rendered text.
fn render(source: &str, path: &str, severity: &str, d: &Diagnostic) -> (usize, usize, String) {
    let start = floor_boundary(source, d.span.start);
    let end = floor_boundary(source, d.span.end.max(start));
    let (line, column) = line_column(source, start);
    let line_start = source[..start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = source[start..]
        .find('\n')
        .map_or(source.len(), |i| start + i);
    let text = source[line_start..line_end].trim_end_matches('\r');
    let text_end = line_start + text.len();
    let caret_start = start.min(text_end);
    let caret_chars = source[caret_start..end.clamp(caret_start, text_end)]
        .chars()
        .count()
        .max(1);

    // Which characters of the line are shown, and where the caret sits among them.
    let col0 = column - 1;
    let line_chars = text.chars().count();
    let (skip, take) = if line_chars > MAX_SHOWN_LINE {
        let skip = col0.saturating_sub(WINDOW_BEFORE);
        (skip, MAX_SHOWN_LINE)
    } else {
        (0, line_chars)
    };
    let mut shown: String = text.chars().skip(skip).take(take).collect();
    let mut pad: String = text
        .chars()
        .skip(skip)
        .take(col0.saturating_sub(skip))
        .map(|c| if c == '\t' { '\t' } else { ' ' })
        .collect();
    if skip > 0 {
        shown.insert(0, '…');
        pad.insert(0, ' ');
    }
    if skip + take < line_chars {
        shown.push('…');
    }
    let carets = caret_chars.min((skip + take).saturating_sub(col0).max(1));
    let out = crate::diagnostic::render(
        severity,
        &d.message,
        &crate::diagnostic::Caret {
            path,
            line,
            column,
            shown: &shown,
            pad: &pad,
            carets,
            notes: &d.notes,
        },
    );
    (line, column, out)
}

pub(crate) fn error(source: &str, path: &str, d: &Diagnostic) -> SpecError {
    let (line, column, rendered) = render(source, path, "error", d);
    SpecError {
        path: path.to_string(),
        line,
        column,
        message: d.message.clone(),
        rendered,
    }
}

pub(crate) fn warning(source: &str, path: &str, d: &Diagnostic) -> Warning {
    Warning {
        message: render(source, path, "warning", d).2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn caret_under_the_span() {
        let src = "a = 1\nsafety = [\"r2 -> !sne'\"]\n";
        let start = src.find("sne").unwrap();
        let d = Diagnostic::new(
            Span {
                start,
                end: start + 3,
            },
            "unknown name `sne`",
        )
        .note("expected one of: inputs sen");
        let e = error(src, "f.toml", &d);
        assert_eq!((e.line, e.column), (2, 19));
        assert_eq!(
            e.rendered,
            "f.toml:2:19: error: unknown name `sne`\n  |\n2 | safety = [\"r2 -> !sne'\"]\n  |                   ^^^\n  = expected one of: inputs sen"
        );
    }

    #[test]
    fn offsets_inside_a_character_and_past_the_end() {
        let src = "é = 1";
        assert_eq!(line_column(src, 1), (1, 1));
        assert_eq!(line_column(src, 100), (1, 6));
        let d = Diagnostic::new(Span { start: 1, end: 99 }, "m");
        assert_eq!(error(src, "p", &d).column, 1);
        assert_eq!(line_column("", 0), (1, 1));
    }

    #[test]
    fn long_lines_are_windowed() {
        let src = format!("x = \"{}bad{}\"", "a".repeat(1000), "b".repeat(1000));
        let start = src.find("bad").unwrap();
        let d = Diagnostic::new(
            Span {
                start,
                end: start + 3,
            },
            "m",
        );
        let e = error(&src, "p", &d);
        assert_eq!(e.column, start + 1);
        let shown = e.rendered.lines().nth(2).unwrap();
        let caret = e.rendered.lines().nth(3).unwrap();
        assert!(shown.chars().count() < 200);
        let at = caret.chars().position(|c| c == '^').unwrap();
        let under: String = shown.chars().skip(at).take(3).collect();
        assert_eq!(under, "bad");
    }
}
