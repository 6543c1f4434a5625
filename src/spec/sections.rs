//! What each section may mention (docs/SEMANTICS.md §3).

use super::ast::{Expr, Located, Span, Symbol};
use super::report::Diagnostic;

/// The rule a section's formulas follow.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Rule {
    /// env init, sys init: no `'`, no command names.
    Init,
    /// env safety: `'` only on env inputs.
    EnvSafety,
    /// sys safety, env and sys liveness: everything.
    Free,
}

fn kind(symbol: Symbol) -> &'static str {
    match symbol {
        Symbol::Input(_) => "an input",
        Symbol::Region(_) => "a region",
        Symbol::Command(_) => "a command",
        Symbol::Cell(_) => "a cell",
        Symbol::Near { .. } => "a distance to a region",
    }
}

/// Every name of `expr` with its span and whether it is read at the next position (primed
/// itself or inside a `(f)'`); `Next` nodes are reported as `None` symbols with their span.
/// Iterative: formulas are at most [`super::formula::MAX_DEPTH`] deep but cost no stack.
fn names(expr: &Expr) -> Vec<(Option<Symbol>, Span, bool)> {
    let mut out = Vec::new();
    let mut stack = vec![(expr, false)];
    while let Some((e, next)) = stack.pop() {
        match e {
            Expr::Const(..) => {}
            Expr::Name {
                symbol,
                primed,
                span,
            } => out.push((Some(*symbol), *span, next || *primed)),
            Expr::Not(a) => stack.push((a, next)),
            Expr::And(a, b) | Expr::Or(a, b) | Expr::Implies(a, b) | Expr::Iff(a, b) => {
                stack.push((b, next));
                stack.push((a, next));
            }
            Expr::Next(a, span) => {
                out.push((None, *span, true));
                stack.push((a, true));
            }
        }
    }
    out
}

/// Checks one formula of `section` ("env init", ...); `Ok(Some(_))` is a warning.
/// `name` spells a symbol as the file does.
pub(crate) fn check(
    section: &str,
    rule: Rule,
    formula: &Located,
    name: &dyn Fn(Symbol) -> String,
) -> Result<Option<Diagnostic>, Diagnostic> {
    let names = names(&formula.expr);
    match rule {
        Rule::Free => Ok(None),
        Rule::Init => {
            for (symbol, span, next) in names {
                if next {
                    return Err(Diagnostic::new(span, format!("{section} may not use `'`"))
                        .note("an initial condition is about the first position only"));
                }
                if let Some(Symbol::Command(c)) = symbol {
                    return Err(Diagnostic::new(
                        span,
                        format!("{section} may not mention command `{}`", c.name()),
                    )
                    .note("at the initial position no command is active"));
                }
            }
            Ok(None)
        }
        Rule::EnvSafety => {
            let mut primed = false;
            for (symbol, span, next) in names {
                primed |= next;
                match symbol {
                    Some(
                        s @ (Symbol::Region(_)
                        | Symbol::Command(_)
                        | Symbol::Cell(_)
                        | Symbol::Near { .. }),
                    ) if next => {
                        return Err(Diagnostic::new(
                            span,
                            format!(
                                "{section} may prime only inputs; `{}` is {}",
                                name(s),
                                kind(s)
                            ),
                        )
                        .note("the environment picks the next inputs; the robot's next command and cell are the system's move"));
                    }
                    _ => {}
                }
            }
            if primed {
                Ok(None)
            } else {
                Ok(Some(Diagnostic::new(
                    formula.span,
                    format!(
                        "{section} formula has no primed name: it only restricts the current \
                         position; did you forget a `'`?"
                    ),
                )))
            }
        }
    }
}
