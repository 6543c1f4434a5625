//! Spectra's `counter`: an auxiliary `Int(lo..hi)` variable and the step constraints that move
//! it, read as a monitor of that type whose constraints are built as Spectra's translation
//! builds them (`CounterTranslator` in `SpectraSynthesizer/spectra-synt`; see
//! `docs/SPECTRA.md`):
//!
//! - each clause without a keyword is an initial constraint;
//! - `inc: p`: `G p -> (next(c) = c + 1 | overflow)`, `dec: p`: `G p -> (next(c) = c - 1 |
//!   underflow)`, where `false` (the default) adds nothing, `keep` allows `c = hi &
//!   next(c) = hi` (`lo` for an underflow) and `modulo` allows `c = hi & next(c) = lo` (`hi`);
//! - `reset: p`: `G p -> next(c) = lo`;
//! - otherwise the value stays: `G !inc & !dec & !reset -> next(c) = c`.
//!
//! A clause's constraint is reported at the clause (`counter c: inc: press`), the last one at
//! the counter's name.

use super::Parser;
use crate::spectra::Fault;
use crate::spectra::ast::{At, Constraint, Decl, Expr, Op, Temporal, Type};

/// What an increment at the top (a decrement at the bottom) of the range may do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Wrap {
    /// Nothing: the step that would leave the range is not allowed.
    Forbid,
    /// The counter stays at the bound.
    Keep,
    /// The counter jumps to the other bound.
    Modulo,
}

/// A clause as written: its expression, where it starts and its text.
struct Clause {
    expr: Expr,
    at: At,
    text: String,
}

/// A counter's clauses, before they become constraints.
struct Counter {
    name: String,
    at: At,
    lo: Expr,
    hi: Expr,
    initial: Vec<Clause>,
    inc: Option<Clause>,
    dec: Option<Clause>,
    reset: Option<Clause>,
    /// `None` until written: Spectra's default is `false`.
    overflow: Option<Wrap>,
    underflow: Option<Wrap>,
}

impl Parser<'_> {
    /// `counter NAME(lo..hi) { clause; … }`, after the keyword, as a monitor of type
    /// `Int(lo..hi)`.
    ///
    /// # Errors
    /// A clause that does not parse, or one of `inc`, `dec`, `reset`, `overflow`,
    /// `underflow` written twice, located.
    pub(super) fn counter(&mut self, at: At) -> Result<Decl, Fault> {
        let name_at = self.here();
        let name = self.name("the counter's name")?;
        self.sym("(")?;
        let lo = self.additive()?;
        self.sym("..")?;
        let hi = self.additive()?;
        self.sym(")")?;
        self.sym("{")?;
        let mut counter = Counter {
            name,
            at: name_at,
            lo,
            hi,
            initial: Vec::new(),
            inc: None,
            dec: None,
            reset: None,
            overflow: None,
            underflow: None,
        };
        while !self.eat_sym("}") {
            if *self.peek() == super::Tok::End {
                return Err(self.expected("`}`"));
            }
            self.counter_clause(&mut counter)?;
            self.sym(";")?;
        }
        Ok(Decl::Monitor {
            ty: Type::Int(Box::new(counter.lo.clone()), Box::new(counter.hi.clone())),
            name: counter.name.clone(),
            body: counter.constraints(),
            at,
            keyword: "counter",
        })
    }

    /// One clause of a counter, without its `;`.
    fn counter_clause(&mut self, counter: &mut Counter) -> Result<(), Fault> {
        let at = self.here();
        let start = self.tokens[self.next].offset;
        let keyword = match (self.peek(), self.peek_at(1)) {
            (super::Tok::Name(w), super::Tok::Sym(":")) => w.clone(),
            _ => String::new(),
        };
        let twice = || {
            Fault::at(
                at.line,
                at.column,
                format!("a counter has one `{keyword}:` clause; this is its second"),
            )
        };
        match keyword.as_str() {
            "overflow" | "underflow" => {
                self.bump();
                self.bump();
                let wrap = if self.eat_word("keep") {
                    Wrap::Keep
                } else if self.eat_word("modulo") {
                    Wrap::Modulo
                } else if self.eat_word("false") {
                    Wrap::Forbid
                } else {
                    return Err(self.expected("`keep`, `modulo` or `false`"));
                };
                let slot = if keyword == "overflow" {
                    &mut counter.overflow
                } else {
                    &mut counter.underflow
                };
                if slot.is_some() {
                    return Err(twice());
                }
                *slot = Some(wrap);
            }
            "inc" | "dec" | "reset" => {
                self.bump();
                self.bump();
                let expr = self.expr()?;
                let clause = Clause {
                    expr,
                    at,
                    text: self.text_from(start),
                };
                let slot = match keyword.as_str() {
                    "inc" => &mut counter.inc,
                    "dec" => &mut counter.dec,
                    _ => &mut counter.reset,
                };
                if slot.is_some() {
                    return Err(twice());
                }
                *slot = Some(clause);
            }
            _ => {
                let expr = self.expr()?;
                counter.initial.push(Clause {
                    expr,
                    at,
                    text: self.text_from(start),
                });
            }
        }
        Ok(())
    }
}

impl Counter {
    /// The counter's constraints, in the order of the module comment.
    fn constraints(&self) -> Vec<Constraint> {
        let mut out: Vec<Constraint> = self
            .initial
            .iter()
            .map(|c| Constraint {
                temporal: Temporal::Initial,
                expr: c.expr.clone(),
                at: c.at,
                text: c.text.clone(),
            })
            .collect();
        let step = |c: &Clause, expr: Expr| Constraint {
            temporal: Temporal::Always,
            expr,
            at: c.at,
            text: c.text.clone(),
        };
        if let Some(inc) = &self.inc {
            out.push(step(
                inc,
                self.moves(inc, Op::Add, self.overflow, &self.hi, &self.lo),
            ));
        }
        if let Some(dec) = &self.dec {
            out.push(step(
                dec,
                self.moves(dec, Op::Sub, self.underflow, &self.lo, &self.hi),
            ));
        }
        if let Some(reset) = &self.reset {
            let to_lo = self.next_is(self.lo.clone(), reset.at);
            out.push(step(reset, implies(&reset.expr, to_lo, reset.at)));
        }
        let at = self.at;
        let idle = [&self.inc, &self.dec, &self.reset]
            .into_iter()
            .flatten()
            .map(|c| Expr::Not(Box::new(c.expr.clone()), at))
            .reduce(|a, b| Expr::Binary(Op::And, Box::new(a), Box::new(b), at))
            .unwrap_or(Expr::Bool(true, at));
        let stays = self.next_is(self.var(at), at);
        out.push(Constraint {
            temporal: Temporal::Always,
            expr: implies(&idle, stays, at),
            at,
            text: "keeps its value unless inc, dec or reset".into(),
        });
        out
    }

    fn var(&self, at: At) -> Expr {
        Expr::Name(self.name.clone(), at)
    }

    /// `next(c) = value`.
    fn next_is(&self, value: Expr, at: At) -> Expr {
        let next = Expr::Next(Box::new(self.var(at)), at);
        Expr::Binary(Op::Eq, Box::new(next), Box::new(value), at)
    }

    /// `c + 1` or `c - 1`.
    fn shifted(&self, op: Op, at: At) -> Expr {
        Expr::Binary(
            op,
            Box::new(self.var(at)),
            Box::new(Expr::Number(1, at)),
            at,
        )
    }

    /// `inc: p` (`op` `+`) or `dec: p` (`-`): `p -> (next(c) = c op 1 | past the bound)`,
    /// where a step past `bound` does what `wrap` says (Spectra's default: nothing).
    fn moves(&self, c: &Clause, op: Op, wrap: Option<Wrap>, bound: &Expr, other: &Expr) -> Expr {
        let moved = self.next_is(self.shifted(op, c.at), c.at);
        let wrapped = self.wrap(wrap.unwrap_or(Wrap::Forbid), bound, other, c.at);
        implies(&c.expr, or(moved, wrapped, c.at), c.at)
    }

    /// What a step past `bound` may do instead: `c = bound & next(c) = bound` (keep) or
    /// `c = bound & next(c) = other` (modulo), or nothing.
    fn wrap(&self, wrap: Wrap, bound: &Expr, other: &Expr, at: At) -> Expr {
        let to = match wrap {
            Wrap::Forbid => return Expr::Bool(false, at),
            Wrap::Keep => bound.clone(),
            Wrap::Modulo => other.clone(),
        };
        let at_bound = Expr::Binary(Op::Eq, Box::new(self.var(at)), Box::new(bound.clone()), at);
        Expr::Binary(
            Op::And,
            Box::new(at_bound),
            Box::new(self.next_is(to, at)),
            at,
        )
    }
}

fn implies(condition: &Expr, then: Expr, at: At) -> Expr {
    Expr::Binary(Op::Implies, Box::new(condition.clone()), Box::new(then), at)
}

fn or(a: Expr, b: Expr, at: At) -> Expr {
    Expr::Binary(Op::Or, Box::new(a), Box::new(b), at)
}
