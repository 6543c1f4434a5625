//! Located problems in a slugs file, rendered as `path:line:col: error: …` with a caret.

use super::SlugsError;

/// A problem inside one line; the file reader adds the line number.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) struct Fault {
    /// 1-based, in characters of the raw (untrimmed) line.
    pub column: usize,
    pub message: String,
}

impl Fault {
    pub(super) fn new(column: usize, message: impl Into<String>) -> Self {
        Self {
            column,
            message: message.into(),
        }
    }
}

/// The 1-based column just after the last non-whitespace character of `raw`, where
/// "the line ends too early" problems are reported.
pub(super) fn end_column(raw: &str) -> usize {
    raw.trim_end().chars().count() + 1
}

/// Builds the error for `fault` on line `line` (1-based) whose text is `raw`.
pub(super) fn locate(path: &str, line: usize, raw: &str, fault: Fault) -> SlugsError {
    SlugsError::at(path, line, fault.column, raw, fault.message)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn caret_under_column() {
        let e = locate("f.slugsin", 3, "  & a", Fault::new(5, "bad"));
        assert_eq!(
            e.rendered,
            "f.slugsin:3:5: error: bad\n  |\n3 |   & a\n  |     ^"
        );
        assert_eq!((e.line, e.column), (3, 5));
    }

    #[test]
    fn caret_after_end_and_tabs() {
        let e = locate("f", 1, "\t&", Fault::new(3, "end"));
        assert_eq!(e.rendered, "f:1:3: error: end\n  |\n1 | \t&\n  | \t ^");
    }
}
