//! Formula nodes that know their depth, and unsigned bit vectors of them (LSB first) with
//! slugs' compiler's exact `+` and its comparisons (docs/SLUGS.md §1.6). Constants are folded
//! as nodes are built.
//!
//! The depth lets the readers refuse formulas so deep that dropping or walking them recursively
//! would overflow the stack ([`MAX_DEPTH`]).

use crate::ir::logic::{F, Formula};

/// The deepest formula a reader builds (nodes on the longest path from the root).
pub(super) const MAX_DEPTH: u32 = 10_000;

/// What a reader says of a formula deeper than [`MAX_DEPTH`].
pub(super) fn too_deep() -> String {
    format!("the formula is nested more than {MAX_DEPTH} operators deep")
}

/// The widest number expression, in bits, so that one `+` or comparison stays shallow.
pub(super) const MAX_BITS: usize = 1024;

/// A formula and its depth.
#[derive(Clone, Debug)]
pub(super) struct Node {
    pub f: F,
    pub depth: u32,
}

/// A number as nodes for its bits, least significant first; `[]` is 0.
pub(super) type Bits = Vec<Node>;

/// A comparison operator of the structured language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Cmp {
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

impl Node {
    pub(super) fn leaf(f: F) -> Node {
        Node { f, depth: 1 }
    }

    pub(super) fn constant(value: bool) -> Node {
        Node::leaf(Formula::constant(value))
    }

    fn value(&self) -> Option<bool> {
        match *self.f {
            Formula::Const(v) => Some(v),
            _ => None,
        }
    }

    fn unary(f: F, a: &Node) -> Node {
        Node {
            f,
            depth: a.depth + 1,
        }
    }

    fn binary(f: F, a: &Node, b: &Node) -> Node {
        Node {
            f,
            depth: a.depth.max(b.depth) + 1,
        }
    }

    pub(super) fn not(a: Node) -> Node {
        match a.value() {
            Some(v) => Node::constant(!v),
            None => Node::unary(Formula::not(a.f.clone()), &a),
        }
    }

    pub(super) fn and(a: Node, b: Node) -> Node {
        match (a.value(), b.value()) {
            (Some(false), _) | (_, Some(false)) => Node::constant(false),
            (Some(true), _) => b,
            (_, Some(true)) => a,
            _ => Node::binary(Formula::and(a.f.clone(), b.f.clone()), &a, &b),
        }
    }

    pub(super) fn or(a: Node, b: Node) -> Node {
        match (a.value(), b.value()) {
            (Some(true), _) | (_, Some(true)) => Node::constant(true),
            (Some(false), _) => b,
            (_, Some(false)) => a,
            _ => Node::binary(Formula::or(a.f.clone(), b.f.clone()), &a, &b),
        }
    }

    pub(super) fn xor(a: Node, b: Node) -> Node {
        match (a.value(), b.value()) {
            (Some(x), _) => {
                if x {
                    Node::not(b)
                } else {
                    b
                }
            }
            (_, Some(y)) => {
                if y {
                    Node::not(a)
                } else {
                    a
                }
            }
            _ => Node::binary(Formula::xor(a.f.clone(), b.f.clone()), &a, &b),
        }
    }

    pub(super) fn iff(a: Node, b: Node) -> Node {
        Node::binary(Formula::iff(a.f.clone(), b.f.clone()), &a, &b)
    }

    /// `a -> b` as `!a | b`, two levels deep.
    pub(super) fn implies(a: Node, b: Node) -> Node {
        let depth = (a.depth + 1).max(b.depth) + 1;
        Node {
            f: Formula::implies(a.f, b.f),
            depth,
        }
    }
}

/// The binary digits of `value`, as the compiler writes a numeral (no leading zeros).
pub(super) fn numeral(mut value: u128) -> Bits {
    let mut bits = Vec::new();
    while value != 0 {
        bits.push(Node::constant(value & 1 == 1));
        value >>= 1;
    }
    bits
}

/// `a + b`, exact: a ripple-carry adder whose result has one bit more than the longer operand
/// (none is added when an operand is the empty number 0), as in the compiler.
pub(super) fn add(a: Bits, b: Bits) -> Bits {
    if a.is_empty() {
        return b;
    }
    if b.is_empty() {
        return a;
    }
    let (short, long) = if b.len() < a.len() { (b, a) } else { (a, b) };
    let mut sum = Vec::with_capacity(long.len() + 1);
    sum.push(Node::xor(short[0].clone(), long[0].clone()));
    let mut carry = Node::and(short[0].clone(), long[0].clone());
    for i in 1..short.len() {
        let (x, y) = (short[i].clone(), long[i].clone());
        sum.push(Node::xor(Node::xor(x.clone(), y.clone()), carry.clone()));
        let both = Node::and(x.clone(), y.clone());
        carry = Node::or(
            Node::or(both, Node::and(carry.clone(), x)),
            Node::and(carry, y),
        );
    }
    for y in &long[short.len()..] {
        sum.push(Node::xor(y.clone(), carry.clone()));
        carry = Node::and(y.clone(), carry);
    }
    sum.push(carry);
    sum
}

/// `a > b` (`or_equal`: `a >= b`), most significant bit deciding, operands zero-extended.
fn greater(a: &Bits, b: &Bits, or_equal: bool) -> Node {
    let mut f = Node::constant(or_equal);
    for (x, y) in a.iter().zip(b) {
        let strictly = Node::and(x.clone(), Node::not(y.clone()));
        let not_less = Node::or(Node::not(y.clone()), x.clone());
        f = Node::or(strictly, Node::and(not_less, f));
    }
    for y in b.iter().skip(a.len()) {
        f = Node::and(Node::not(y.clone()), f);
    }
    for x in a.iter().skip(b.len()) {
        f = Node::or(x.clone(), f);
    }
    f
}

/// `a op b` on the unsigned values of the bit vectors.
pub(super) fn compare(op: Cmp, a: &Bits, b: &Bits) -> Node {
    match op {
        Cmp::Gt => greater(a, b, false),
        Cmp::Ge => greater(a, b, true),
        Cmp::Lt => greater(b, a, false),
        Cmp::Le => greater(b, a, true),
        Cmp::Eq | Cmp::Ne => {
            let mut f = Node::constant(true);
            for (x, y) in a.iter().zip(b) {
                f = Node::and(Node::not(Node::xor(x.clone(), y.clone())), f);
            }
            let longer = if a.len() > b.len() {
                &a[b.len()..]
            } else {
                &b[a.len()..]
            };
            for z in longer {
                f = Node::and(Node::not(z.clone()), f);
            }
            if op == Cmp::Ne { Node::not(f) } else { f }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(bits: &Bits) -> u128 {
        bits.iter()
            .rev()
            .fold(0, |acc, b| (acc << 1) | u128::from(b.value() == Some(true)))
    }

    #[test]
    fn constants_add_and_compare_exactly() {
        for x in 0..20u128 {
            for y in 0..20u128 {
                let s = add(numeral(x), numeral(y));
                assert_eq!(value(&s), x + y);
                let (a, b) = (numeral(x), numeral(y));
                let cases = [
                    (Cmp::Eq, x == y),
                    (Cmp::Ne, x != y),
                    (Cmp::Lt, x < y),
                    (Cmp::Le, x <= y),
                    (Cmp::Gt, x > y),
                    (Cmp::Ge, x >= y),
                ];
                for (op, want) in cases {
                    assert_eq!(compare(op, &a, &b).value(), Some(want), "{x} {op:?} {y}");
                }
            }
        }
    }

    #[test]
    fn depth_counts_the_longest_path() {
        let a = Node::leaf(Formula::bit(0, false));
        let b = Node::not(Node::not(a.clone()));
        assert_eq!(b.depth, 3);
        assert_eq!(Node::and(a, b).depth, 4);
    }
}
