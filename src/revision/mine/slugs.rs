//! The candidate assumptions of a slugs file (no map, no cells to name): the environment's
//! inputs as literals — a Boolean input at one value, or an integer input of a
//! `.structuredslugs` file (its bits `x@0.min.max`, `x@1`, … as slugs' compiler names them)
//! at one value — and the robot's outputs likewise, as conditions.
//!
//! Forms, those of one literal first (there are few of them, and each is tried by a solve),
//! weakest first; then those pairing two literals; the strongest last:
//!
//! 1. `GF l'` — `l` comes again and again;
//! 2. `G (l -> l')` — once `l`, it stays so;
//! 3. `GF (l1' & l2')` — `l1` and `l2` come together again and again;
//! 4. `GF (!o | l')` — as long as the robot keeps `o`, `l` comes again and again;
//! 5. `G (o -> l')` — whenever the robot has `o`, next `l`;
//! 6. `G l'` — `l` at every step.
//!
//! Each formula is written in the file's own syntax ([`Syntax`]) and carries its meaning
//! over the game's variables ([`Revision::lowered`]).

use super::{Candidate, Family};
use crate::ir::logic::{F, Formula, Game, Owner, VarId};
use crate::revision::slugs_text::Syntax;
use crate::revision::{Revision, RevisionKind};

/// Most candidates of each of the forms that pair two literals (3, 4 and 5).
const MAX_PAIRED: usize = 60;

/// Most values of one integer made literals (the first ones).
const MAX_VALUES: u32 = 32;

/// A variable of the file as its author wrote it.
#[derive(Clone, Debug, PartialEq)]
enum Var {
    Bool {
        id: VarId,
        name: String,
    },
    /// A variable of more than two values the file names (a Spectra enumeration or
    /// integer), one game variable.
    Value {
        id: VarId,
        name: String,
        labels: Vec<String>,
    },
    /// `name:min...max`, its bits least significant first.
    Int {
        name: String,
        min: i64,
        values: u32,
        bits: Vec<(VarId, String)>,
    },
}

/// A variable at one value (an integer's real value is `min + value`), now or next.
#[derive(Clone, Debug, PartialEq)]
struct Literal<'a> {
    var: &'a Var,
    value: u32,
    primed: bool,
}

impl Literal<'_> {
    fn primed(&self) -> Self {
        Literal {
            primed: true,
            ..self.clone()
        }
    }

    /// The literal over the game's bits.
    fn lowered(&self) -> F {
        match self.var {
            Var::Value { id, .. } => Formula::is_in(*id, self.primed, vec![self.value]),
            Var::Bool { id, .. } => {
                let bit = Formula::bit(*id, self.primed);
                if self.value == 1 {
                    bit
                } else {
                    Formula::not(bit)
                }
            }
            Var::Int { bits, .. } => {
                let mut out: Option<F> = None;
                for (k, (id, _)) in bits.iter().enumerate() {
                    let bit = Formula::bit(*id, self.primed);
                    let lit = if self.value >> k & 1 == 1 {
                        bit
                    } else {
                        Formula::not(bit)
                    };
                    out = Some(match out {
                        None => lit,
                        Some(f) => Formula::and(f, lit),
                    });
                }
                out.unwrap_or_else(|| Formula::constant(true))
            }
        }
    }

    /// `a'`, `!a'`, `x' = 3` (infix); `a'`, `! a'`, `& x@0.0.5' ! x@1'` (prefix);
    /// `next(a)`, `!next(a)`, `next(mode) = BUSY` (Spectra).
    fn text(&self, syntax: Syntax) -> String {
        let prime = if self.primed { "'" } else { "" };
        let next = |name: &str| {
            if self.primed {
                format!("next({name})")
            } else {
                name.to_string()
            }
        };
        match (self.var, syntax) {
            (Var::Bool { name, .. }, Syntax::Spectra) => {
                let not = if self.value == 1 { "" } else { "!" };
                format!("{not}{}", next(name))
            }
            (Var::Value { name, labels, .. }, Syntax::Spectra) => {
                format!("{} = {}", next(name), label(labels, self.value))
            }
            (Var::Value { name, labels, .. }, _) => {
                format!("{name}{prime} = {}", label(labels, self.value))
            }
            (Var::Int { name, min, .. }, Syntax::Spectra) => {
                format!("{} = {}", next(name), min + i64::from(self.value))
            }
            (Var::Bool { name, .. }, Syntax::Infix) => {
                let not = if self.value == 1 { "" } else { "!" };
                format!("{not}{name}{prime}")
            }
            (Var::Bool { name, .. }, Syntax::Prefix) => {
                let not = if self.value == 1 { "" } else { "! " };
                format!("{not}{name}{prime}")
            }
            (Var::Int { name, min, .. }, Syntax::Infix) => {
                format!("{name}{prime} = {}", min + i64::from(self.value))
            }
            (Var::Int { bits, .. }, Syntax::Prefix) => {
                let lits: Vec<String> = bits
                    .iter()
                    .enumerate()
                    .map(|(k, (_, bit))| {
                        let not = if self.value >> k & 1 == 1 { "" } else { "! " };
                        format!("{not}{bit}{prime}")
                    })
                    .collect();
                prefix_and(&lits)
            }
        }
    }

    /// `! l` in the file's syntax (`x != 3` for an integer in infix).
    fn negated_text(&self, syntax: Syntax) -> String {
        match (self.var, syntax) {
            (Var::Value { .. }, _) | (Var::Int { .. }, Syntax::Spectra) => {
                self.text(syntax).replacen(" = ", " != ", 1)
            }
            (Var::Bool { .. }, _) => Literal {
                value: 1 - self.value,
                ..self.clone()
            }
            .text(syntax),
            (Var::Int { name, min, .. }, Syntax::Infix) => {
                let prime = if self.primed { "'" } else { "" };
                format!("{name}{prime} != {}", min + i64::from(self.value))
            }
            (Var::Int { .. }, Syntax::Prefix) => format!("! {}", self.text(syntax)),
        }
    }

    /// What the literal says: `order_rice is false`, `x0 is 1`.
    fn says(&self) -> String {
        match self.var {
            Var::Bool { name, .. } => {
                format!(
                    "{name} is {}",
                    if self.value == 1 { "true" } else { "false" }
                )
            }
            Var::Int { name, min, .. } => format!("{name} is {}", min + i64::from(self.value)),
            Var::Value { name, labels, .. } => format!("{name} is {}", label(labels, self.value)),
        }
    }
}

/// A goal's literal: read on the step in slugs (`GF a'`); Spectra's goals take no `next`, and
/// infinitely often either way is the same.
fn goal<'a>(l: &Literal<'a>, syntax: Syntax) -> Literal<'a> {
    if syntax == Syntax::Spectra {
        l.clone()
    } else {
        l.primed()
    }
}

/// The name of value `value` (its code when the file names none).
fn label(labels: &[String], value: u32) -> String {
    labels
        .get(value as usize)
        .cloned()
        .unwrap_or_else(|| value.to_string())
}

/// `& & a b c` for `[a, b, c]`.
fn prefix_and(items: &[String]) -> String {
    match items {
        [] => "1".to_string(),
        [one] => one.clone(),
        [first, rest @ ..] => {
            let mut out = first.clone();
            for item in rest {
                out = format!("& {out} {item}");
            }
            out
        }
    }
}

/// The variables of `game` owned by `owner`, integers regrouped from their bits.
fn variables(game: &Game, owner: Owner) -> Vec<Var> {
    let mut out: Vec<Var> = Vec::new();
    for (id, v) in game.variables.iter().enumerate() {
        if v.owner != owner {
            continue;
        }
        // A variable whose values the file names (a Spectra enumeration or integer, two
        // values or more) is one literal per value; other non-Booleans are not mined.
        if let Some(labels) = game.labels.get(&id) {
            out.push(Var::Value {
                id,
                name: v.name.clone(),
                labels: labels.clone(),
            });
            continue;
        }
        if v.domain != 2 {
            continue;
        }
        match bit_of(&v.name) {
            Some(BitName {
                base,
                range: Some((min, max)),
                ..
            }) => out.push(Var::Int {
                name: base.to_string(),
                min,
                // A range no bits hold (or a reversed one) makes the bits Booleans below.
                values: max
                    .checked_sub(min)
                    .and_then(|d| d.checked_add(1))
                    .and_then(|n| u32::try_from(n).ok())
                    .unwrap_or(u32::MAX),
                bits: vec![(id, v.name.clone())],
            }),
            Some(BitName {
                base,
                index,
                range: None,
            }) => match out.last_mut() {
                Some(Var::Int { name, bits, .. }) if name == base && bits.len() == index => {
                    bits.push((id, v.name.clone()));
                }
                _ => out.push(Var::Bool {
                    id,
                    name: v.name.clone(),
                }),
            },
            _ => out.push(Var::Bool {
                id,
                name: v.name.clone(),
            }),
        }
    }
    // An integer whose bits cannot hold its range was not written by slugs' compiler: its
    // bits are Booleans of their own.
    out.into_iter()
        .flat_map(|var| match var {
            Var::Int {
                ref bits, values, ..
            } if bits.len() >= 32 || (1u64 << bits.len()) < u64::from(values) => bits
                .iter()
                .map(|(id, name)| Var::Bool {
                    id: *id,
                    name: name.clone(),
                })
                .collect::<Vec<_>>(),
            var => vec![var],
        })
        .collect()
}

/// An integer's bit as slugs' compiler names it: `x@0.2.5` is bit 0 of `x:2...5`, `x@3`
/// bit 3 of `x`.
struct BitName<'a> {
    base: &'a str,
    index: usize,
    /// `(min, max)`, on bit 0 only.
    range: Option<(i64, i64)>,
}

/// The bit `name` names, if it is one.
fn bit_of(name: &str) -> Option<BitName<'_>> {
    let (base, rest) = name.split_once('@')?;
    let mut parts = rest.split('.');
    let index: usize = parts.next()?.parse().ok()?;
    let range = match (parts.next(), parts.next(), parts.next()) {
        (None, _, _) => None,
        (Some(min), Some(max), None) => Some((min.parse().ok()?, max.parse().ok()?)),
        _ => return None,
    };
    if (index == 0) != range.is_some() {
        return None;
    }
    Some(BitName { base, index, range })
}

/// Every value of `var` as a literal, now.
fn literals(var: &Var) -> Vec<Literal<'_>> {
    let values = match var {
        Var::Bool { .. } => 2,
        Var::Int { values, .. } => *values,
        Var::Value { labels, .. } => u32::try_from(labels.len()).unwrap_or(u32::MAX),
    };
    // A Boolean's `true` first, as a reader names it.
    let order: Vec<u32> = match var {
        Var::Bool { .. } => vec![1, 0],
        Var::Int { .. } | Var::Value { .. } => (0..values.min(MAX_VALUES)).collect(),
    };
    order
        .into_iter()
        .map(|value| Literal {
            var,
            value,
            primed: false,
        })
        .collect()
}

/// The candidate pool of a slugs game (see the module docs), in order.
pub(super) fn candidates(game: &Game, syntax: Syntax) -> Vec<Candidate> {
    let inputs = variables(game, Owner::Env);
    let outputs = variables(game, Owner::Sys);
    let ins: Vec<Literal> = inputs.iter().flat_map(literals).collect();
    let outs: Vec<Literal> = outputs.iter().flat_map(literals).collect();
    let or = |a: String, b: String| match syntax {
        Syntax::Infix | Syntax::Spectra => format!("{a} | {b}"),
        Syntax::Prefix => format!("| {a} {b}"),
    };
    let and = |a: String, b: String| match syntax {
        Syntax::Infix | Syntax::Spectra => format!("{a} & {b}"),
        Syntax::Prefix => format!("& {a} {b}"),
    };
    let implies = |a: String, b: String| match syntax {
        Syntax::Infix | Syntax::Spectra => format!("{a} -> {b}"),
        Syntax::Prefix => format!("| {} {b}", negated_prefix(&a)),
    };
    let make = |family, kind, formula: String, lowered: F, sentence: String| Candidate {
        revision: Revision {
            kind,
            formula,
            comment: format!(
                "{sentence}\nAssumed by specmend revise (mined from the environment's inputs)."
            ),
            lowered: Some(lowered),
        },
        sentence,
        cell: None,
        family,
    };
    let mut out = Vec::new();
    for l in &ins {
        let n = goal(l, syntax);
        out.push(make(
            Family::Recurring,
            RevisionKind::EnvLiveness,
            n.text(syntax),
            n.lowered(),
            format!("Assume that {} again and again.", l.says()),
        ));
    }
    for l in &ins {
        let n = l.primed();
        out.push(make(
            Family::Keeps,
            RevisionKind::EnvSafety,
            implies(l.text(syntax), n.text(syntax)),
            Formula::implies(l.lowered(), n.lowered()),
            format!("Assume that once {} it stays so.", l.says()),
        ));
    }
    let pairs = ins
        .iter()
        .enumerate()
        .flat_map(|(i, a)| ins[i + 1..].iter().map(move |b| (a, b)))
        .filter(|(a, b)| a.var != b.var)
        .take(MAX_PAIRED);
    for (a, b) in pairs {
        let (na, nb) = (goal(a, syntax), goal(b, syntax));
        out.push(make(
            Family::Together,
            RevisionKind::EnvLiveness,
            and(na.text(syntax), nb.text(syntax)),
            Formula::and(na.lowered(), nb.lowered()),
            format!(
                "Assume that {} and {} together again and again.",
                a.says(),
                b.says()
            ),
        ));
    }
    let conditioned: Vec<(&Literal, &Literal)> = outs
        .iter()
        .flat_map(|o| ins.iter().map(move |l| (o, l)))
        .take(MAX_PAIRED)
        .collect();
    for &(o, l) in &conditioned {
        let n = l.primed();
        out.push(make(
            Family::Waiting,
            RevisionKind::EnvLiveness,
            or(o.negated_text(syntax), n.text(syntax)),
            Formula::or(Formula::not(o.lowered()), n.lowered()),
            format!(
                "Assume that as long as {}, {} again and again.",
                o.says(),
                l.says()
            ),
        ));
    }
    for &(o, l) in &conditioned {
        let n = l.primed();
        out.push(make(
            Family::Gives,
            RevisionKind::EnvSafety,
            implies(o.text(syntax), n.text(syntax)),
            Formula::implies(o.lowered(), n.lowered()),
            format!("Assume that whenever {}, next {}.", o.says(), l.says()),
        ));
    }
    for l in &ins {
        let n = l.primed();
        out.push(make(
            Family::Always,
            RevisionKind::EnvSafety,
            n.text(syntax),
            n.lowered(),
            format!("Assume that {} at every step.", l.says()),
        ));
    }
    out
}

/// `! f` in prefix, without a double negation of a negated literal.
fn negated_prefix(f: &str) -> String {
    match f.strip_prefix("! ") {
        Some(inner) if !inner.contains(' ') => inner.to_string(),
        _ => format!("! {f}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ir::logic::{InitRule, Variable};

    fn game(vars: &[(&str, Owner)]) -> Game {
        Game {
            variables: vars
                .iter()
                .map(|(n, o)| Variable::boolean(*n, *o))
                .collect(),
            env_init: Vec::new(),
            sys_init: Vec::new(),
            env_safety: Vec::new(),
            sys_safety: Vec::new(),
            env_liveness: Vec::new(),
            sys_liveness: Vec::new(),
            motion: None,
            init_rule: InitRule::Slugs,
            origins: Default::default(),
            labels: Default::default(),
        }
    }

    #[test]
    fn integer_bits_are_regrouped_as_the_compiler_named_them() {
        let g = game(&[
            ("x@0.2.6", Owner::Env),
            ("x@1", Owner::Env),
            ("x@2", Owner::Env),
            ("door", Owner::Env),
            ("y@1", Owner::Env),
        ]);
        let vars = variables(&g, Owner::Env);
        assert_eq!(vars.len(), 3, "{vars:?}");
        let Var::Int {
            name, min, values, ..
        } = &vars[0]
        else {
            panic!("{vars:?}")
        };
        assert_eq!((name.as_str(), *min, *values), ("x", 2, 5));
        let four = Literal {
            var: &vars[0],
            value: 2,
            primed: true,
        };
        assert_eq!(four.text(Syntax::Infix), "x' = 4");
        assert_eq!(four.negated_text(Syntax::Infix), "x' != 4");
        assert_eq!(four.text(Syntax::Prefix), "& & ! x@0.2.6' x@1' ! x@2'");
        assert_eq!(four.says(), "x is 4");
        // A stray bit is a Boolean of its own.
        assert!(matches!(&vars[2], Var::Bool { name, .. } if name == "y@1"));
    }

    #[test]
    fn the_forms_come_in_order_in_the_files_syntax() {
        let g = game(&[("a", Owner::Env), ("b", Owner::Env), ("o", Owner::Sys)]);
        let pool = candidates(&g, Syntax::Prefix);
        let texts: Vec<&str> = pool.iter().map(|c| c.revision.formula.as_str()).collect();
        assert_eq!(&texts[..4], ["a'", "! a'", "b'", "! b'"]);
        assert!(texts.contains(&"| ! o a'"), "{texts:?}");
        assert!(texts.contains(&"& a' ! b'"), "{texts:?}");
        assert!(texts.contains(&"| ! a a'"), "{texts:?}");
        assert!(texts.contains(&"| a ! a'"), "{texts:?}");
        assert!(texts.contains(&"| ! o ! b'"), "{texts:?}");
        let infix = candidates(&g, Syntax::Infix);
        let texts: Vec<&str> = infix.iter().map(|c| c.revision.formula.as_str()).collect();
        assert!(texts.contains(&"!o | a'"), "{texts:?}");
        assert!(texts.contains(&"!a -> !a'"), "{texts:?}");
        let order = [
            Family::Recurring,
            Family::Keeps,
            Family::Together,
            Family::Waiting,
            Family::Gives,
            Family::Always,
        ];
        let ranks: Vec<usize> = pool
            .iter()
            .map(|c| order.iter().position(|f| *f == c.family).unwrap())
            .collect();
        assert!(ranks.windows(2).all(|w| w[0] <= w[1]), "{ranks:?}");
        assert_eq!(ranks.last(), Some(&5));
    }
}
