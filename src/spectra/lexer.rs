//! Spectra's tokens: names, numbers, strings (import paths) and symbols, each with its line
//! and column; `//`, `/* */` and `--` comments are skipped.

use super::Fault;

/// What a token is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Tok {
    Name(String),
    Number(i64),
    Str(String),
    /// Punctuation and operators, longest match first (`<->`, `->`, `..`, `:=`, …).
    Sym(&'static str),
    End,
}

/// A token and where it starts (1-based line and character column, byte offset).
#[derive(Clone, Debug)]
pub struct Token {
    pub tok: Tok,
    pub line: usize,
    pub column: usize,
    pub offset: usize,
}

const SYMBOLS: [&str; 28] = [
    "<->", "->", "<=", ">=", "!=", "..", ":=", "=", "<", ">", "+", "-", "*", "/", "%", "&", "|",
    "!", "(", ")", "{", "}", "[", "]", ",", ";", ":", ".",
];

/// The tokens of `source`, ending with [`Tok::End`].
///
/// # Errors
/// A character no token starts with, an unterminated string or block comment, or a number
/// too large, located.
pub fn lex(source: &str) -> Result<Vec<Token>, Fault> {
    let mut out = Vec::new();
    let bytes = source.as_bytes();
    let (mut i, mut line, mut line_start) = (0usize, 1usize, 0usize);
    let column = |at: usize, line_start: usize| source[line_start..at].chars().count() + 1;
    while i < bytes.len() {
        let c = bytes[i];
        if c == b'\n' {
            i += 1;
            line += 1;
            line_start = i;
            continue;
        }
        if c.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        let rest = &source[i..];
        if rest.starts_with("//") || rest.starts_with("--") {
            i += rest.find('\n').unwrap_or(rest.len());
            continue;
        }
        if let Some(body) = rest.strip_prefix("/*") {
            let Some(end) = body.find("*/") else {
                return Err(Fault::at(
                    line,
                    column(i, line_start),
                    "this comment has no `*/`",
                ));
            };
            for (k, b) in rest[..end + 4].bytes().enumerate() {
                if b == b'\n' {
                    line += 1;
                    line_start = i + k + 1;
                }
            }
            i += end + 4;
            continue;
        }
        let (tok_line, tok_column) = (line, column(i, line_start));
        let token = |tok: Tok| Token {
            tok,
            line: tok_line,
            column: tok_column,
            offset: i,
        };
        if c.is_ascii_alphabetic() || c == b'_' {
            let len = rest
                .find(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '_'))
                .unwrap_or(rest.len());
            out.push(token(Tok::Name(rest[..len].to_string())));
            i += len;
        } else if c.is_ascii_digit() {
            let len = rest
                .find(|ch: char| !ch.is_ascii_digit())
                .unwrap_or(rest.len());
            let value = rest[..len].parse::<i64>().map_err(|_| {
                Fault::at(
                    tok_line,
                    tok_column,
                    format!("the number {} is too large", &rest[..len]),
                )
            })?;
            out.push(token(Tok::Number(value)));
            i += len;
        } else if c == b'"' {
            let Some(end) = rest[1..]
                .find(['"', '\n'])
                .filter(|&e| rest.as_bytes()[e + 1] == b'"')
            else {
                return Err(Fault::at(
                    tok_line,
                    tok_column,
                    "this string has no closing `\"`",
                ));
            };
            out.push(token(Tok::Str(rest[1..end + 1].to_string())));
            i += end + 2;
        } else if let Some(sym) = SYMBOLS.iter().find(|s| rest.starts_with(**s)) {
            out.push(token(Tok::Sym(sym)));
            i += sym.len();
        } else {
            let ch = rest.chars().next().unwrap_or('?');
            return Err(Fault::at(
                tok_line,
                tok_column,
                format!("`{ch}` starts no Spectra token"),
            ));
        }
    }
    out.push(Token {
        tok: Tok::End,
        line,
        column: column(bytes.len(), line_start),
        offset: bytes.len(),
    });
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(source: &str) -> Vec<Tok> {
        lex(source).unwrap().into_iter().map(|t| t.tok).collect()
    }

    #[test]
    fn tokens_and_comments() {
        assert_eq!(
            kinds("a<->b -- c\n/* d\n e */ x..y // z\n\"p.spectra\" 42"),
            vec![
                Tok::Name("a".into()),
                Tok::Sym("<->"),
                Tok::Name("b".into()),
                Tok::Name("x".into()),
                Tok::Sym(".."),
                Tok::Name("y".into()),
                Tok::Str("p.spectra".into()),
                Tok::Number(42),
                Tok::End,
            ]
        );
        let t = lex("/* a\n b */\n  x").unwrap();
        assert_eq!((t[0].line, t[0].column), (3, 3));
    }

    #[test]
    fn errors_are_located() {
        let e = lex("a\n  # b").unwrap_err();
        assert_eq!((e.line, e.column), (2, 3));
        assert!(lex("/* open").is_err());
        assert!(lex("\"open").is_err());
    }
}
