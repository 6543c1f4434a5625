//! Evaluating formulas on a simulated step: a spec [`Expr`] on the true continuous positions
//! (for the checks), and a compiled [`Formula`] on abstract positions (initial positions,
//! why an input is illegal, goal fulfilment).
//!
//! Both evaluators are iterative (an explicit stack), so a formula's depth costs heap, not
//! call stack; the spec parser bounds depth at [`crate::spec::MAX_FORMULA_DEPTH`] anyway.

use crate::abstraction::continuous::{StateGrid, distance_to_squares};
use crate::ir::logic::Formula;
use crate::spec::{Expr, Symbol, Workspace};

/// Slack when a distance exactly equals a `near(...)` bound (as the abstraction uses).
const TOUCH: f64 = 1e-9;

enum Op<'e> {
    Visit(&'e Expr, bool),
    Not,
    And,
    Or,
    Implies,
    Iff,
}

/// The value of `expr` when each name `(symbol, primed)` has the value `name(symbol, primed)`;
/// a name inside `(f)'` is primed.
pub fn eval_expr(expr: &Expr, name: &mut dyn FnMut(Symbol, bool) -> bool) -> bool {
    let mut ops = vec![Op::Visit(expr, false)];
    let mut values: Vec<bool> = Vec::new();
    let pop = |values: &mut Vec<bool>| values.pop().unwrap_or(false);
    while let Some(op) = ops.pop() {
        match op {
            Op::Visit(e, primed) => match e {
                Expr::Const(b, _) => values.push(*b),
                Expr::Name {
                    symbol, primed: p, ..
                } => values.push(name(*symbol, primed || *p)),
                Expr::Not(a) => {
                    ops.push(Op::Not);
                    ops.push(Op::Visit(a, primed));
                }
                Expr::And(a, b) | Expr::Or(a, b) | Expr::Implies(a, b) | Expr::Iff(a, b) => {
                    ops.push(match e {
                        Expr::And(..) => Op::And,
                        Expr::Or(..) => Op::Or,
                        Expr::Implies(..) => Op::Implies,
                        _ => Op::Iff,
                    });
                    ops.push(Op::Visit(b, primed));
                    ops.push(Op::Visit(a, primed));
                }
                Expr::Next(a, _) => ops.push(Op::Visit(a, true)),
            },
            Op::Not => {
                let a = pop(&mut values);
                values.push(!a);
            }
            Op::And | Op::Or | Op::Implies | Op::Iff => {
                let b = pop(&mut values);
                let a = pop(&mut values);
                values.push(match op {
                    Op::And => a && b,
                    Op::Or => a || b,
                    Op::Implies => !a || b,
                    _ => a == b,
                });
            }
        }
    }
    pop(&mut values)
}

/// Every distinct `(symbol, primed)` that `expr` mentions, in first-occurrence order.
pub fn names_of(expr: &Expr) -> Vec<(Symbol, bool)> {
    let mut out: Vec<(Symbol, bool)> = Vec::new();
    let mut stack = vec![(expr, false)];
    while let Some((e, primed)) = stack.pop() {
        match e {
            Expr::Const(..) => {}
            Expr::Name {
                symbol, primed: p, ..
            } => {
                let key = (*symbol, primed || *p);
                if !out.contains(&key) {
                    out.push(key);
                }
            }
            Expr::Not(a) => stack.push((a, primed)),
            Expr::And(a, b) | Expr::Or(a, b) | Expr::Implies(a, b) | Expr::Iff(a, b) => {
                stack.push((b, primed));
                stack.push((a, primed));
            }
            Expr::Next(a, _) => stack.push((a, true)),
        }
    }
    out
}

/// The meaning of a name that denotes abstract states, at cell `code`: a cell name `xK`
/// holds when the cell's centre lies in map square `K`; `near(r, d)` when the centre lies
/// within `d` metres of region `r` (as [`crate::ir::lower`] reads them for continuous models).
/// Other symbols are not abstract and give `None`.
pub fn abstract_name(ws: &Workspace, grid: &StateGrid, symbol: Symbol, code: u32) -> Option<bool> {
    let centre = grid.centre(code);
    let (cx, cy) = (centre[0], centre[1]);
    match symbol {
        Symbol::Cell(k) => Some(StateGrid::map_square(ws, cx, cy) == Some(k)),
        Symbol::Near {
            region,
            millimetres,
        } => {
            let squares = &ws.regions.get(region)?.cells;
            let metres = f64::from(millimetres) / 1000.0;
            Some(distance_to_squares(ws, squares, cx, cy) <= metres + TOUCH)
        }
        // Continuous models have no command names (the parser refuses them), so a command
        // name is false, as the compiler reads it.
        Symbol::Command(_) => Some(false),
        Symbol::Input(_) | Symbol::Region(_) => None,
    }
}

/// The value of every name over one step `k → k+1`: inputs `x_k` and `x_{k+1}`, regions at
/// the sample `ξ(kτ)` and at the instant being checked, and the abstract names (cells,
/// `near`) at `y_k` and `y_{k+1}`.
#[derive(Clone, Debug, PartialEq)]
pub struct StepValues {
    /// `[x_k, x_{k+1}]`.
    pub inputs: [Vec<bool>; 2],
    /// Region membership of the true position: `[at ξ(kτ), at the instant checked]`.
    pub regions: [Vec<bool>; 2],
    /// `(symbol, primed, value)` of the abstract names in use.
    pub abstract_values: Vec<(Symbol, bool, bool)>,
}

impl StepValues {
    /// The value of a name (`false` for a name not in use).
    pub fn get(&self, symbol: Symbol, primed: bool) -> bool {
        let side = usize::from(primed);
        match symbol {
            Symbol::Input(i) => self.inputs[side].get(i).copied().unwrap_or(false),
            Symbol::Region(r) => self.regions[side].get(r).copied().unwrap_or(false),
            _ => self
                .abstract_values
                .iter()
                .find(|(s, p, _)| *s == symbol && *p == primed)
                .is_some_and(|(_, _, v)| *v),
        }
    }
}

enum FOp<'f> {
    Visit(&'f Formula),
    Not,
    And,
    Or,
    Xor,
    Iff,
}

/// The value of a compiled formula at the step `current → next` (positions: one value per
/// game variable); primed atoms are false without `next`.
pub fn eval_formula(f: &Formula, current: &[u32], next: Option<&[u32]>) -> bool {
    let mut ops = vec![FOp::Visit(f)];
    let mut values: Vec<bool> = Vec::new();
    let pop = |values: &mut Vec<bool>| values.pop().unwrap_or(false);
    while let Some(op) = ops.pop() {
        match op {
            FOp::Visit(f) => match f {
                Formula::Const(b) => values.push(*b),
                Formula::In {
                    var,
                    primed,
                    values: set,
                } => {
                    let position = if *primed { next } else { Some(current) };
                    let value = position.and_then(|p| p.get(*var));
                    values.push(value.is_some_and(|v| set.binary_search(v).is_ok()));
                }
                Formula::Not(a) => {
                    ops.push(FOp::Not);
                    ops.push(FOp::Visit(a));
                }
                Formula::And(a, b)
                | Formula::Or(a, b)
                | Formula::Xor(a, b)
                | Formula::Iff(a, b) => {
                    ops.push(match f {
                        Formula::And(..) => FOp::And,
                        Formula::Or(..) => FOp::Or,
                        Formula::Xor(..) => FOp::Xor,
                        _ => FOp::Iff,
                    });
                    ops.push(FOp::Visit(b));
                    ops.push(FOp::Visit(a));
                }
            },
            FOp::Not => {
                let a = pop(&mut values);
                values.push(!a);
            }
            FOp::And | FOp::Or | FOp::Xor | FOp::Iff => {
                let b = pop(&mut values);
                let a = pop(&mut values);
                values.push(match op {
                    FOp::And => a && b,
                    FOp::Or => a || b,
                    FOp::Xor => a != b,
                    _ => a == b,
                });
            }
        }
    }
    pop(&mut values)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::Span;

    fn name(i: usize, primed: bool) -> Expr {
        Expr::Name {
            symbol: Symbol::Input(i),
            primed,
            span: Span::default(),
        }
    }

    #[test]
    fn evaluates_connectives_and_primes() {
        // (a -> b') <-> !(a & !b')
        let a = name(0, false);
        let b = Expr::Next(Box::new(name(1, false)), Span::default());
        let lhs = Expr::Implies(Box::new(a.clone()), Box::new(b.clone()));
        let rhs = Expr::Not(Box::new(Expr::And(
            Box::new(a),
            Box::new(Expr::Not(Box::new(b))),
        )));
        let f = Expr::Iff(Box::new(lhs), Box::new(rhs));
        for bits in 0..4u8 {
            let mut seen = Vec::new();
            let v = eval_expr(&f, &mut |s, p| {
                seen.push((s, p));
                match s {
                    Symbol::Input(0) => bits & 1 == 1,
                    _ => bits & 2 == 2,
                }
            });
            assert!(v);
            assert!(seen.contains(&(Symbol::Input(1), true)));
        }
        assert_eq!(
            names_of(&f),
            vec![(Symbol::Input(0), false), (Symbol::Input(1), true)]
        );
    }

    #[test]
    fn deep_formulas_do_not_overflow() {
        let mut f = name(0, false);
        for _ in 0..100_000 {
            f = Expr::Not(Box::new(f));
        }
        assert!(eval_expr(&f, &mut |_, _| true));
        // Drop iteratively: the default recursive drop of a 100 000-deep box chain is fine on
        // the test thread's stack only up to a point.
        let mut cur = f;
        while let Expr::Not(inner) = cur {
            cur = *inner;
        }
    }

    #[test]
    fn compiled_formulas() {
        let f = Formula::and(
            Formula::is_in(1, false, vec![2, 3]),
            Formula::not(Formula::bit(0, true)),
        );
        assert!(eval_formula(&f, &[1, 3], Some(&[0, 0])));
        assert!(!eval_formula(&f, &[1, 3], Some(&[1, 0])));
        assert!(!eval_formula(&f, &[1, 1], Some(&[0, 0])));
    }
}
