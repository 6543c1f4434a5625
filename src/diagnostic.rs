//! One located-error type for every reader of the user's files (spec TOML, slugs files, DDDMP
//! abstractions, input scripts), rendered one way, as rustc renders its own:
//!
//! ```text
//! specs/t.toml:3:19: error: unknown name `sne`
//!   |
//! 3 | safety = ["r2 -> !sne'"]
//!   |                   ^^^
//!   = expected one of: inputs sen; regions r2, r1; …
//! ```

use std::path::Path;

/// A problem located in a file: where, what, and the rendered text with the line and a caret.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{rendered}")]
pub struct SourceError {
    pub path: String,
    /// 1-based.
    pub line: usize,
    /// 1-based, in characters.
    pub column: usize,
    /// One line: what is wrong and what was expected.
    pub message: String,
    /// `path:line:column: error: message`, the source line under a gutter, a caret under the
    /// offending text, and any notes.
    pub rendered: String,
}

/// What to point at in one line of a file.
pub struct Caret<'a> {
    pub path: &'a str,
    pub line: usize,
    pub column: usize,
    /// The line's text as shown (a reader may cut a long line to a window around the caret).
    pub shown: &'a str,
    /// What comes before the caret under `shown`: spaces, and tabs where the line has tabs, so
    /// the caret lines up whatever the tab width.
    pub pad: &'a str,
    /// How many `^`: the width of the offending text (at least 1).
    pub carets: usize,
    /// Shown after the caret, each as `= note`.
    pub notes: &'a [String],
}

/// The text of a located problem; `severity` is `error` or `warning`.
pub fn render(severity: &str, message: &str, caret: &Caret<'_>) -> String {
    let Caret {
        path,
        line,
        column,
        shown,
        pad,
        carets,
        notes,
    } = caret;
    let blank = " ".repeat(line.to_string().len() + 1);
    let mut out = format!(
        "{path}:{line}:{column}: {severity}: {message}\n{blank}|\n{line} | {shown}\n{blank}| {pad}{}",
        "^".repeat((*carets).max(1))
    );
    for note in *notes {
        out.push_str(&format!("\n{blank}= {note}"));
    }
    out
}

/// The whitespace before character column `column` (1-based) of `text`, tabs kept; a column
/// past the end of the line continues with spaces.
pub fn pad_to(text: &str, column: usize) -> String {
    let before = column.saturating_sub(1);
    let mut pad: String = text
        .chars()
        .take(before)
        .map(|c| if c == '\t' { '\t' } else { ' ' })
        .collect();
    pad.push_str(&" ".repeat(before.saturating_sub(text.chars().count())));
    pad
}

impl SourceError {
    /// An error about the file as a whole (an option that does not apply to it), reported
    /// at its first line and column without a caret: `path: error: message`.
    pub fn of_file(path: &Path, message: &str) -> SourceError {
        let path = path.display().to_string();
        SourceError {
            rendered: format!("{path}: error: {message}"),
            path,
            line: 1,
            column: 1,
            message: message.to_string(),
        }
    }

    /// The error `message` at `column` (1-based, in characters) of line `line`, whose text is
    /// `raw`, with one caret.
    pub fn at(
        path: &str,
        line: usize,
        column: usize,
        raw: &str,
        message: impl Into<String>,
    ) -> SourceError {
        let raw = raw.strip_suffix('\r').unwrap_or(raw);
        let column = column.max(1);
        let message = message.into();
        let pad = pad_to(raw, column);
        let rendered = render(
            "error",
            &message,
            &Caret {
                path,
                line,
                column,
                shown: raw,
                pad: &pad,
                carets: 1,
                notes: &[],
            },
        );
        SourceError {
            path: path.to_string(),
            line,
            column,
            message,
            rendered,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn caret_under_the_column_with_a_gutter() {
        let e = SourceError::at("f.slugsin", 3, 5, "  & a", "bad");
        assert_eq!(
            e.rendered,
            "f.slugsin:3:5: error: bad\n  |\n3 |   & a\n  |     ^"
        );
        assert_eq!((e.line, e.column), (3, 5));
    }

    #[test]
    fn tabs_are_kept_and_a_column_past_the_end_points_after_it() {
        let e = SourceError::at("f", 1, 4, "\t&\r", "end");
        assert_eq!(e.rendered, "f:1:4: error: end\n  |\n1 | \t&\n  | \t  ^");
    }
}
