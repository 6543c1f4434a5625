//! The infix lexer of slugs' compiler (docs/SLUGS.md §1.5): identifiers with their trailing
//! `'`, keywords, numerals and single characters; names are resolved here.

use super::integers::Ints;
use super::report::Fault;
use super::scope::Scope;
use crate::ir::logic::VarId;

/// Reserved words of the structured language (case-sensitive).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Keyword {
    X,
    Finally,
    Globally,
    Until,
    WeakUntil,
    True,
    False,
    Next,
    Lsbo,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) enum Tok {
    /// A declared Boolean (or integer bit); `primed` when written `a'`.
    Bool {
        var: VarId,
        primed: bool,
    },
    /// A declared integer variable (index into [`Ints`]); `primed` when written `x'`.
    Int {
        index: usize,
        primed: bool,
    },
    /// An identifier that is neither a keyword nor declared; an error where a name is expected.
    Unknown,
    Numeral(u128),
    Keyword(Keyword),
    Char(char),
}

#[derive(Clone, Debug)]
pub(super) struct Token {
    pub tok: Tok,
    /// 1-based column in the raw line.
    pub column: usize,
    pub text: String,
}

fn starts_word(c: char) -> bool {
    c.is_ascii_alphabetic() || matches!(c, '_' | '.' | '\'' | '@')
}

fn continues_word(c: char) -> bool {
    starts_word(c) || c.is_ascii_digit()
}

fn keyword(word: &str) -> Option<Keyword> {
    Some(match word {
        "X" => Keyword::X,
        "F" => Keyword::Finally,
        "G" => Keyword::Globally,
        "U" => Keyword::Until,
        "W" => Keyword::WeakUntil,
        "TRUE" => Keyword::True,
        "FALSE" => Keyword::False,
        "next" => Keyword::Next,
        "LEASTSIGNIFICANTBITOVERWRITES" => Keyword::Lsbo,
        _ => return None,
    })
}

/// The error for the undeclared name `word`, listing the names a typo could have meant.
pub(super) fn unknown(word: &str, column: usize, scope: &Scope, ints: &Ints) -> Fault {
    Fault::new(
        column,
        format!("unknown name `{word}`; {}", known_names(scope, ints)),
    )
}

fn known_names(scope: &Scope, ints: &Ints) -> String {
    const SHOWN: usize = 40;
    let mut names: Vec<String> = Vec::new();
    let bit_of_int: std::collections::HashSet<VarId> = ints
        .vars
        .iter()
        .flat_map(|v| v.bits.iter().copied())
        .collect();
    for (id, v) in scope.variables.iter().enumerate() {
        if !bit_of_int.contains(&id) {
            names.push(v.name.clone());
        }
    }
    names.extend(ints.vars.iter().map(|v| format!("{} (integer)", v.name)));
    if names.is_empty() {
        return "no variables are declared".into();
    }
    let total = names.len();
    let mut list = names.into_iter().take(SHOWN).collect::<Vec<_>>().join(", ");
    if total > SHOWN {
        list = format!("{list}, … ({} more)", total - SHOWN);
    }
    format!("declared names: {list}")
}

/// Splits `raw` into tokens, resolving identifiers against the declarations.
pub(super) fn lex(raw: &str, scope: &Scope, ints: &Ints) -> Result<Vec<Token>, Fault> {
    let chars: Vec<char> = raw.chars().collect();
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let column = i + 1;
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        if starts_word(c) {
            let start = i;
            while i < chars.len() && continues_word(chars[i]) {
                i += 1;
            }
            let word: String = chars[start..i].iter().collect();
            let tok = if let Some(k) = keyword(&word) {
                Tok::Keyword(k)
            } else if let Some((var, primed)) = scope.lookup(&word) {
                Tok::Bool { var, primed }
            } else {
                let (base, primed) = match word.strip_suffix('\'') {
                    Some(base) => (base, true),
                    None => (word.as_str(), false),
                };
                match ints.index(base) {
                    Some(index) => Tok::Int { index, primed },
                    None => Tok::Unknown,
                }
            };
            tokens.push(Token {
                tok,
                column,
                text: word,
            });
            continue;
        }
        if c.is_ascii_digit() {
            let start = i;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
            let text: String = chars[start..i].iter().collect();
            let value = text
                .parse::<u128>()
                .map_err(|_| Fault::new(column, format!("the number {text} is too large")))?;
            tokens.push(Token {
                tok: Tok::Numeral(value),
                column,
                text,
            });
            continue;
        }
        tokens.push(Token {
            tok: Tok::Char(c),
            column,
            text: c.to_string(),
        });
        i += 1;
    }
    Ok(tokens)
}
