//! Typed reads of TOML values and tables, every failure located at the offending value.

use std::ops::Range;

use toml::Spanned;
use toml::de::{DeString, DeTable, DeValue};

use super::ast::Span;
use super::report::{Diagnostic, clip};

pub(crate) type Value<'i> = Spanned<DeValue<'i>>;
pub(crate) type Key<'i> = Spanned<DeString<'i>>;

pub(crate) fn span(range: Range<usize>) -> Span {
    Span {
        start: range.start,
        end: range.end,
    }
}

/// Where a TOML string's content sits in the file, so that an offset inside the decoded
/// string can be pointed at. Exact when the decoded string equals the raw text between the
/// quotes (literal strings, basic strings without escapes); otherwise every offset maps to
/// the whole string token.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Origin {
    base: usize,
    exact: bool,
    token: Span,
}

impl Origin {
    pub fn of_string(source: &str, token: Range<usize>, decoded: &str) -> Origin {
        let raw = source.get(token.clone()).unwrap_or("");
        let delimiter = if raw.starts_with("\"\"\"") || raw.starts_with("'''") {
            3
        } else {
            1
        };
        let inner = raw
            .get(delimiter..raw.len().saturating_sub(delimiter))
            .unwrap_or("");
        let trimmed = if delimiter == 3 {
            inner
                .strip_prefix("\r\n")
                .or_else(|| inner.strip_prefix('\n'))
                .unwrap_or(inner)
        } else {
            inner
        };
        Origin {
            base: token.start + delimiter + (inner.len() - trimmed.len()),
            exact: trimmed == decoded,
            token: span(token),
        }
    }

    /// A formula written outside any file (a revision): offsets are its own.
    pub fn plain(text: &str) -> Origin {
        Origin {
            base: 0,
            exact: true,
            token: span(0..text.len()),
        }
    }

    /// The file range of a byte range of the decoded string.
    pub fn span(&self, local: Range<usize>) -> Span {
        if self.exact {
            Span {
                start: self.base + local.start,
                end: self.base + local.end,
            }
        } else {
            self.token
        }
    }

    /// The file range of the whole decoded string (`len` bytes).
    pub fn content(&self, len: usize) -> Span {
        self.span(0..len)
    }
}

/// A string value with where it came from.
pub(crate) struct Str<'a> {
    pub text: &'a str,
    pub origin: Origin,
    /// The whole value, quotes included.
    pub span: Span,
}

impl Str<'_> {
    pub fn content(&self) -> Span {
        self.origin.content(self.text.len())
    }
}

/// The entries of a table in the order they appear in the file.
pub(crate) fn entries<'a, 'i>(table: &'a DeTable<'i>) -> Vec<(&'a Key<'i>, &'a Value<'i>)> {
    let mut entries: Vec<_> = table.iter().collect();
    entries.sort_by_key(|(key, _)| key.span().start);
    entries
}

pub(crate) fn get<'a, 'i>(table: &'a DeTable<'i>, key: &str) -> Option<&'a Value<'i>> {
    table.get(key)
}

/// Rejects keys not in `known`, naming the closest known key when there is one.
pub(crate) fn check_keys(
    table: &DeTable<'_>,
    known: &[&str],
    place: &str,
) -> Result<(), Diagnostic> {
    for (key, _) in entries(table) {
        let name: &str = key.get_ref();
        if known.contains(&name) {
            continue;
        }
        let mut d = Diagnostic::new(
            span(key.span()),
            format!("unknown key `{}` {place}", clip(name)),
        );
        if let Some(close) = closest(name, known) {
            d = d.note(format!("did you mean `{close}`?"));
        }
        return Err(d.note(format!("expected one of: {}", known.join(", "))));
    }
    Ok(())
}

fn closest<'k>(name: &str, known: &[&'k str]) -> Option<&'k str> {
    if name.len() > 64 {
        return None;
    }
    known
        .iter()
        .map(|k| (edit_distance(name, k), *k))
        .filter(|&(d, k)| d <= 2 && d < k.len())
        .min_by_key(|&(d, _)| d)
        .map(|(_, k)| k)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != cb));
            diagonal = above;
        }
    }
    row[b.len()]
}

fn article(kind: &str) -> &'static str {
    if kind.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}

/// `what` names the value, e.g. "`cell` in [workspace]"; `expected` the type, e.g. "a table".
pub(crate) fn wrong_type(value: &Value<'_>, what: &str, expected: &str) -> Diagnostic {
    let found = value.get_ref().type_str();
    Diagnostic::new(
        span(value.span()),
        format!(
            "{what} must be {expected}, found {} {found}",
            article(found)
        ),
    )
}

pub(crate) fn table<'a, 'i>(
    value: &'a Value<'i>,
    what: &str,
) -> Result<&'a DeTable<'i>, Diagnostic> {
    value
        .get_ref()
        .as_table()
        .ok_or_else(|| wrong_type(value, what, "a table"))
}

pub(crate) fn array<'a, 'i>(
    value: &'a Value<'i>,
    what: &str,
) -> Result<&'a [Value<'i>], Diagnostic> {
    match value.get_ref() {
        DeValue::Array(items) => Ok(items),
        _ => Err(wrong_type(value, what, "an array")),
    }
}

pub(crate) fn string<'a>(
    source: &str,
    value: &'a Value<'_>,
    what: &str,
) -> Result<Str<'a>, Diagnostic> {
    match value.get_ref() {
        DeValue::String(text) => Ok(Str {
            text,
            origin: Origin::of_string(source, value.span(), text),
            span: span(value.span()),
        }),
        _ => Err(wrong_type(value, what, "a string")),
    }
}

/// An array of strings.
pub(crate) fn strings<'a>(
    source: &str,
    value: &'a Value<'_>,
    what: &str,
) -> Result<Vec<Str<'a>>, Diagnostic> {
    array(value, what)?
        .iter()
        .map(|item| string(source, item, &format!("each element of {what}")))
        .collect()
}

/// A string or an array of strings (a formula list).
pub(crate) fn string_or_strings<'a>(
    source: &str,
    value: &'a Value<'_>,
    what: &str,
) -> Result<Vec<Str<'a>>, Diagnostic> {
    match value.get_ref() {
        DeValue::String(_) => Ok(vec![string(source, value, what)?]),
        DeValue::Array(_) => strings(source, value, what),
        _ => Err(wrong_type(value, what, "a string or an array of strings")),
    }
}

/// An integer or a float.
pub(crate) fn number(value: &Value<'_>, what: &str) -> Result<f64, Diagnostic> {
    let parsed = match value.get_ref() {
        DeValue::Float(f) => f.as_str().parse::<f64>().ok(),
        DeValue::Integer(i) => i64::from_str_radix(i.as_str(), i.radix())
            .ok()
            .map(|n| n as f64),
        _ => return Err(wrong_type(value, what, "a number")),
    };
    parsed.ok_or_else(|| {
        Diagnostic::new(
            span(value.span()),
            format!("{what} is not a number I can read"),
        )
    })
}

/// A non-negative integer that fits in `u32`.
pub(crate) fn small_uint(value: &Value<'_>, what: &str) -> Result<u32, Diagnostic> {
    match value.get_ref() {
        DeValue::Integer(i) => i64::from_str_radix(i.as_str(), i.radix())
            .ok()
            .and_then(|n| u32::try_from(n).ok())
            .ok_or_else(|| {
                Diagnostic::new(
                    span(value.span()),
                    format!("{what} must be a non-negative integer up to {}", u32::MAX),
                )
            }),
        _ => Err(wrong_type(value, what, "a non-negative integer")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn origins() {
        let src = r#"a = "x\ty""#;
        let o = Origin::of_string(src, 4..10, "x\ty");
        assert_eq!(o.span(1..2), Span { start: 4, end: 10 });
        let src = "a = 'r2 -> b'";
        let o = Origin::of_string(src, 4..13, "r2 -> b");
        assert_eq!(o.span(6..7), Span { start: 11, end: 12 });
        let src = "a = \"\"\"\nab\"\"\"";
        let o = Origin::of_string(src, 4..src.len(), "ab");
        assert_eq!(o.span(1..2), Span { start: 9, end: 10 });
    }

    #[test]
    fn distances() {
        assert_eq!(edit_distance("livenes", "liveness"), 1);
        assert_eq!(
            closest("livenes", &["init", "safety", "liveness"]),
            Some("liveness")
        );
        assert_eq!(closest("zzz", &["init", "safety"]), None);
    }
}
