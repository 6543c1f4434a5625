//! A DDDMP line split into whitespace-separated tokens with their columns, and the header
//! keywords.

/// One whitespace-separated token and its 1-based column.
#[derive(Clone, Copy)]
pub(super) struct Token<'a> {
    pub(super) column: usize,
    pub(super) text: &'a str,
}

pub(super) fn tokens(raw: &str) -> Vec<Token<'_>> {
    let mut out = Vec::new();
    let mut start: Option<(usize, usize)> = None;
    let mut column = 0;
    for (byte, c) in raw.char_indices() {
        column += 1;
        if c.is_whitespace() {
            if let Some((b, col)) = start.take() {
                out.push(Token {
                    column: col,
                    text: &raw[b..byte],
                });
            }
        } else if start.is_none() {
            start = Some((byte, column));
        }
    }
    if let Some((b, col)) = start {
        out.push(Token {
            column: col,
            text: &raw[b..],
        });
    }
    out
}

/// The header keywords this reader knows, for messages.
pub(super) const KEYWORDS: &str = ".ver .mode .varinfo .dd .nnodes .nvars .nsuppvars .varnames \
     .orderedvarnames .suppvarnames .ids .permids .auxids .nroots .rootids .rootnames .bdd .nodes";
