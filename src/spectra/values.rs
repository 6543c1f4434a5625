//! Spectra's values as formulas: a Boolean is a formula; an integer or enumeration value is a
//! list of cases `(value, when)`, one per value it can take, each `when` a formula saying it
//! takes that value (the cases exclude each other). Arithmetic and comparison go case by case,
//! so `x + 1 = next(x)` means what Spectra means: a value outside a variable's range matches
//! no value of the variable.

use super::Fault;
use super::ast::{At, Op};
use crate::ir::logic::{F, Formula};
use std::collections::BTreeMap;
use std::sync::Arc;

/// The most cases one arithmetic operation may produce (pairs of operand values).
const MAX_PAIRS: usize = 1 << 20;

/// A value of an expression.
#[derive(Clone, Debug)]
pub enum Val {
    Bool(F),
    /// An integer: `(value, when)`.
    Int(Vec<(i64, F)>),
    /// A value of the enumeration `values`: `(index, when)`.
    Enum(Arc<[String]>, Vec<(usize, F)>),
    /// An enumeration value named on its own (`RED`), typed by what it is compared with.
    Label(String),
}

impl Val {
    /// An integer constant.
    pub fn int(value: i64) -> Val {
        Val::Int(vec![(value, Formula::constant(true))])
    }

    /// The value as a Boolean formula.
    ///
    /// # Errors
    /// A number or an enumeration value where a condition is expected.
    pub fn boolean(self, at: At) -> Result<F, Fault> {
        match self {
            Val::Bool(f) => Ok(f),
            Val::Int(_) => Err(Fault::at(
                at.line,
                at.column,
                "a number where a condition is expected",
            )),
            Val::Enum(..) | Val::Label(_) => Err(Fault::at(
                at.line,
                at.column,
                "an enumeration value where a condition is expected (compare it: `x = A`)",
            )),
        }
    }

    /// The constant integer, if the value is one.
    pub fn constant(&self) -> Option<i64> {
        match self {
            Val::Int(cases) => match cases.as_slice() {
                [(v, f)] if **f == Formula::Const(true) => Some(*v),
                _ => None,
            },
            _ => None,
        }
    }
}

/// `!f`, `a & b`, … with constants folded (so a predicate over constants stays small).
pub fn not(f: F) -> F {
    match *f {
        Formula::Const(v) => Formula::constant(!v),
        _ => Formula::not(f),
    }
}

pub fn and(a: F, b: F) -> F {
    match (&*a, &*b) {
        (Formula::Const(false), _) | (_, Formula::Const(false)) => Formula::constant(false),
        (Formula::Const(true), _) => b,
        (_, Formula::Const(true)) => a,
        _ => Formula::and(a, b),
    }
}

pub fn or(a: F, b: F) -> F {
    match (&*a, &*b) {
        (Formula::Const(true), _) | (_, Formula::Const(true)) => Formula::constant(true),
        (Formula::Const(false), _) => b,
        (_, Formula::Const(false)) => a,
        _ => Formula::or(a, b),
    }
}

/// A disjunction of many, balanced (so a long one is shallow).
pub fn any(mut items: Vec<F>) -> F {
    items.retain(|f| **f != Formula::Const(false));
    if items.iter().any(|f| **f == Formula::Const(true)) {
        return Formula::constant(true);
    }
    balanced(&items, &or, false)
}

/// A conjunction of many, balanced.
pub fn all(mut items: Vec<F>) -> F {
    items.retain(|f| **f != Formula::Const(true));
    if items.iter().any(|f| **f == Formula::Const(false)) {
        return Formula::constant(false);
    }
    balanced(&items, &and, true)
}

fn balanced(items: &[F], join: &dyn Fn(F, F) -> F, empty: bool) -> F {
    match items {
        [] => Formula::constant(empty),
        [one] => one.clone(),
        _ => {
            let (a, b) = items.split_at(items.len() / 2);
            join(balanced(a, join, empty), balanced(b, join, empty))
        }
    }
}

/// The cases of an integer operation `a op b`, merged by result value.
///
/// # Errors
/// Division or `mod` by zero in every case, or too many pairs of values.
pub fn arithmetic(op: Op, a: &[(i64, F)], b: &[(i64, F)], at: At) -> Result<Vec<(i64, F)>, Fault> {
    if a.len().saturating_mul(b.len()) > MAX_PAIRS {
        return Err(Fault::at(
            at.line,
            at.column,
            format!(
                "this arithmetic has {} × {} pairs of values, more than specmend weighs ({MAX_PAIRS})",
                a.len(),
                b.len()
            ),
        ));
    }
    // By result value, then by case of `a`: the cases of `b` that give it.
    let mut merged: BTreeMap<i64, BTreeMap<usize, Vec<F>>> = BTreeMap::new();
    for (i, (x, _)) in a.iter().enumerate() {
        for (y, fy) in b {
            let value = match op {
                Op::Add => x.checked_add(*y),
                Op::Sub => x.checked_sub(*y),
                Op::Mul => x.checked_mul(*y),
                // Spectra's division and modulo are Java's on non-negative ranges; a zero
                // divisor gives no value (the case is impossible).
                Op::Div => (*y != 0).then(|| x / y),
                Op::Mod => (*y != 0).then(|| x.rem_euclid(*y)),
                _ => None,
            };
            if let Some(v) = value {
                merged
                    .entry(v)
                    .or_default()
                    .entry(i)
                    .or_default()
                    .push(fy.clone());
            }
        }
    }
    Ok(merged
        .into_iter()
        .map(|(v, by_a)| {
            let terms = by_a
                .into_iter()
                .map(|(i, fys)| and(a[i].1.clone(), either(fys)))
                .collect();
            (v, any(terms))
        })
        .collect())
}

/// `a op b` for a comparison of two integers.
pub fn compare(op: Op, a: &[(i64, F)], b: &[(i64, F)]) -> F {
    let holds = |x: i64, y: i64| match op {
        Op::Eq => x == y,
        Op::Ne => x != y,
        Op::Lt => x < y,
        Op::Le => x <= y,
        Op::Gt => x > y,
        _ => x >= y,
    };
    let terms = a
        .iter()
        .filter_map(|(x, fx)| {
            let fys: Vec<F> = b
                .iter()
                .filter(|(y, _)| holds(*x, *y))
                .map(|(_, fy)| fy.clone())
                .collect();
            (!fys.is_empty()).then(|| and(fx.clone(), either(fys)))
        })
        .collect();
    any(terms)
}

/// The disjunction of some cases of one value, its atoms on one variable (`v = 3`, `v = 5`,
/// the cases of a variable) merged into one (`v ∈ {3, 5}`): comparing two `Int(0..255)`
/// variables is then 256 terms, not the 32,640 pairs of values (Spectra's `ConvoyCar`
/// files: 2.5 s to compile their relations, slugs 0.13 s).
fn either(cases: Vec<F>) -> F {
    let mut atoms: BTreeMap<(usize, bool), Vec<u32>> = BTreeMap::new();
    let mut rest = Vec::new();
    for f in cases {
        match &*f {
            Formula::In {
                var,
                primed,
                values,
            } => atoms
                .entry((*var, *primed))
                .or_default()
                .extend(values.iter().copied()),
            _ => rest.push(f),
        }
    }
    rest.extend(
        atoms
            .into_iter()
            .map(|((var, primed), values)| Formula::is_in(var, primed, values)),
    );
    any(rest)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `f` with every variable at `x` (the tests of one variable).
    fn eval(f: &F, x: u32) -> bool {
        eval2(f, x, x)
    }

    /// `x + 1 = 3` over `x ∈ 0..3` holds at `x = 2` only; `x + 1` at the top of the range
    /// matches nothing, as a value outside a range does in Spectra.
    #[test]
    fn arithmetic_goes_case_by_case() {
        let x: Vec<(i64, F)> = (0..4)
            .map(|k| (k, Formula::is_in(0, false, vec![k as u32])))
            .collect();
        let sum = arithmetic(Op::Add, &x, &[(1, Formula::constant(true))], At::default()).unwrap();
        let three = compare(Op::Eq, &sum, &[(3, Formula::constant(true))]);
        assert_eq!(
            (0..4).filter(|&k| eval(&three, k)).collect::<Vec<_>>(),
            vec![2]
        );
        let same = compare(Op::Eq, &sum, &x);
        assert!((0..4).all(|k| !eval(&same, k)));
        let m = arithmetic(Op::Mod, &x, &[(2, Formula::constant(true))], At::default()).unwrap();
        let even = compare(Op::Eq, &m, &[(0, Formula::constant(true))]);
        assert_eq!(
            (0..4).filter(|&k| eval(&even, k)).collect::<Vec<_>>(),
            vec![0, 2]
        );
    }

    /// Values of variables 0 and 1 (`x`, `y`) in `f`.
    fn eval2(f: &F, x: u32, y: u32) -> bool {
        match &**f {
            Formula::Const(v) => *v,
            Formula::In { var, values, .. } => values.contains(if *var == 0 { &x } else { &y }),
            Formula::Not(a) => !eval2(a, x, y),
            Formula::And(a, b) => eval2(a, x, y) && eval2(b, x, y),
            Formula::Or(a, b) => eval2(a, x, y) || eval2(b, x, y),
            Formula::Xor(a, b) => eval2(a, x, y) != eval2(b, x, y),
            Formula::Iff(a, b) => eval2(a, x, y) == eval2(b, x, y),
        }
    }

    fn conjunctions(f: &F) -> usize {
        match &**f {
            Formula::Const(_) | Formula::In { .. } => 0,
            Formula::Not(a) => conjunctions(a),
            Formula::And(a, b) => 1 + conjunctions(a) + conjunctions(b),
            Formula::Or(a, b) | Formula::Xor(a, b) | Formula::Iff(a, b) => {
                conjunctions(a) + conjunctions(b)
            }
        }
    }

    /// Two variables of 0..=255 compare in one term per value of the first (the second's
    /// values merged into one atom), and mean what they say on every pair; so does their
    /// difference.
    #[test]
    fn comparing_two_variables_is_one_term_per_value() {
        let var = |v: usize| -> Vec<(i64, F)> {
            (0..256)
                .map(|k| (k, Formula::is_in(v, false, vec![k as u32])))
                .collect()
        };
        let (x, y) = (var(0), var(1));
        let greater = compare(Op::Gt, &x, &y);
        assert!(conjunctions(&greater) <= 256, "{}", conjunctions(&greater));
        let diff = arithmetic(Op::Sub, &x, &y, At::default()).unwrap();
        let one = compare(Op::Eq, &diff, &[(1, Formula::constant(true))]);
        for (a, b) in [(0, 0), (1, 0), (0, 1), (200, 3), (255, 254), (17, 17)] {
            assert_eq!(eval2(&greater, a, b), a > b, "{a} > {b}");
            assert_eq!(eval2(&one, a, b), a == b + 1, "{a} - {b} = 1");
        }
    }
}
