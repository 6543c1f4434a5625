//! A BDD built in memory in CUDD's complement-edge form, the form a DDDMP file stores
//! (`dddmp-2.0`'s `DddmpCuddDdArrayStoreBdd` writes CUDD's nodes as they are): one terminal,
//! the constant 1; 0 is its complement; then-edges are never complemented, so every function
//! has exactly one node and a complement bit. Nodes are hash-consed per level, and only
//! conjunction is an operation (`∨` and `¬` follow by De Morgan, for free).
//!
//! [`Builder::finish`] numbers the nodes reachable from a root as dddmp does
//! (`DddmpNumberDdNodes`: post-order, then-child first, so every node comes after its
//! children) into the [`DddmpBdd`] the reader returns, which [`super::write`] prints.

use super::bdd::{DddmpBdd, Edge, Node, Span};
use std::collections::HashMap;

/// A function of the builder: a node (0 is the terminal) and a complement bit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Ref(u32);

impl Ref {
    /// The constant 1.
    pub const ONE: Ref = Ref(0);
    /// The constant 0 (the complement of the terminal).
    pub const ZERO: Ref = Ref(1);

    fn node(self) -> usize {
        (self.0 >> 1) as usize
    }

    fn complemented(self) -> bool {
        self.0 & 1 == 1
    }

    /// Whether this is one of the two constants.
    #[must_use]
    pub fn is_constant(self) -> bool {
        self.node() == 0
    }
}

/// The complement (constant time).
impl std::ops::Not for Ref {
    type Output = Ref;
    fn not(self) -> Ref {
        Ref(self.0 ^ 1)
    }
}

/// One inner node: the level it tests, its (regular) then-child and its else-child.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct Inner {
    level: u32,
    then: Ref,
    other: Ref,
}

/// A forest of complement-edge BDDs over the levels `0..order.len()`; level `l` tests
/// variable id `order[l]`.
pub struct Builder {
    order: Vec<usize>,
    /// `nodes[0]` is the terminal (its entry is a placeholder).
    nodes: Vec<Inner>,
    unique: HashMap<Inner, u32>,
    and_memo: HashMap<(Ref, Ref), Ref>,
}

/// What a node is, for readers of the forest (the prefix-formula printer).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum View {
    /// The constant 1 or 0.
    Constant(bool),
    /// `if level then then_edge else else_edge`, then complemented when `complemented`.
    Branch {
        level: usize,
        then_edge: Ref,
        else_edge: Ref,
        complemented: bool,
    },
}

impl Builder {
    /// An empty forest; `order[level]` is the variable id tested at `level` (distinct ids).
    #[must_use]
    pub fn new(order: Vec<usize>) -> Self {
        let terminal = Inner {
            level: u32::MAX,
            then: Ref::ONE,
            other: Ref::ONE,
        };
        Self {
            order,
            nodes: vec![terminal],
            unique: HashMap::new(),
            and_memo: HashMap::new(),
        }
    }

    /// Number of levels.
    #[must_use]
    pub fn levels(&self) -> usize {
        self.order.len()
    }

    fn level_of(&self, r: Ref) -> u32 {
        self.nodes[r.node()].level
    }

    /// `if level then then_edge else else_edge`, reduced, with the complement moved off the
    /// then-edge (CUDD's canonical form). Both children must test later levels.
    pub fn node(&mut self, level: usize, then_edge: Ref, else_edge: Ref) -> Ref {
        if then_edge == else_edge {
            return then_edge;
        }
        let level = u32::try_from(level).unwrap_or(u32::MAX - 1);
        debug_assert!(level < self.level_of(then_edge) && level < self.level_of(else_edge));
        let flip = then_edge.complemented();
        let key = Inner {
            level,
            then: if flip { !then_edge } else { then_edge },
            other: if flip { !else_edge } else { else_edge },
        };
        let index = match self.unique.get(&key) {
            Some(&i) => i,
            None => {
                let i = u32::try_from(self.nodes.len()).unwrap_or(u32::MAX >> 1);
                self.nodes.push(key);
                self.unique.insert(key, i);
                i
            }
        };
        let r = Ref(index << 1);
        if flip { !r } else { r }
    }

    /// The literal "the variable at `level` is `value`".
    pub fn literal(&mut self, level: usize, value: bool) -> Ref {
        if value {
            self.node(level, Ref::ONE, Ref::ZERO)
        } else {
            self.node(level, Ref::ZERO, Ref::ONE)
        }
    }

    /// The two cofactors of `r` at `level` (`r` itself twice when it does not test it).
    fn cofactors(&self, r: Ref, level: u32) -> (Ref, Ref) {
        let n = self.nodes[r.node()];
        if n.level != level {
            return (r, r);
        }
        if r.complemented() {
            (!n.then, !n.other)
        } else {
            (n.then, n.other)
        }
    }

    /// `a ∧ b`, memoised; cost `O(|a| · |b|)` at worst. Iterative, so deep BDDs cannot
    /// overflow the stack.
    pub fn and(&mut self, a: Ref, b: Ref) -> Ref {
        enum Step {
            Visit(Ref, Ref),
            Combine(Ref, Ref, u32),
        }
        let mut results: Vec<Ref> = Vec::new();
        let mut stack = vec![Step::Visit(a, b)];
        while let Some(step) = stack.pop() {
            match step {
                Step::Visit(a, b) => {
                    let (a, b) = if a <= b { (a, b) } else { (b, a) };
                    if a == Ref::ZERO || b == Ref::ZERO || a == !b {
                        results.push(Ref::ZERO);
                    } else if a == Ref::ONE || a == b {
                        results.push(b);
                    } else if b == Ref::ONE {
                        results.push(a);
                    } else if let Some(&r) = self.and_memo.get(&(a, b)) {
                        results.push(r);
                    } else {
                        let level = self.level_of(a).min(self.level_of(b));
                        let (a1, a0) = self.cofactors(a, level);
                        let (b1, b0) = self.cofactors(b, level);
                        stack.push(Step::Combine(a, b, level));
                        stack.push(Step::Visit(a0, b0));
                        stack.push(Step::Visit(a1, b1));
                    }
                }
                Step::Combine(a, b, level) => {
                    // The then-result was pushed first, the else-result last.
                    let other = results.pop().unwrap_or(Ref::ZERO);
                    let then = results.pop().unwrap_or(Ref::ZERO);
                    let r = self.node(level as usize, then, other);
                    self.and_memo.insert((a, b), r);
                    results.push(r);
                }
            }
        }
        results.pop().unwrap_or(Ref::ZERO)
    }

    /// `a ∨ b`.
    pub fn or(&mut self, a: Ref, b: Ref) -> Ref {
        !self.and(!a, !b)
    }

    /// The set of rows `keys` over the levels `levels` (strictly increasing): bit
    /// `levels.len() − 1 − i` of a key is the value at `levels[i]`, so numeric order is the
    /// rows' order along the levels. Levels not listed are unconstrained. Sorts and
    /// deduplicates `keys`; cost `O(|keys| · |levels|)` plus the sort.
    ///
    /// # Panics
    /// If more than 64 levels are listed (callers pass one variable's bits, or `δa`'s).
    pub fn rows(&mut self, levels: &[usize], keys: &mut Vec<u64>) -> Ref {
        assert!(levels.len() <= 64, "a row key holds at most 64 bits");
        keys.sort_unstable();
        keys.dedup();
        // Explicit stack over (range, depth): the recursion of the textbook construction.
        enum Step {
            Visit(usize, usize, usize),
            Combine(usize),
        }
        let width = levels.len();
        let mut results: Vec<Ref> = Vec::new();
        let mut stack = vec![Step::Visit(0, keys.len(), 0)];
        while let Some(step) = stack.pop() {
            match step {
                Step::Visit(start, end, depth) => {
                    if start == end {
                        results.push(Ref::ZERO);
                    } else if depth == width {
                        results.push(Ref::ONE);
                    } else {
                        let bit = width - 1 - depth;
                        let split =
                            start + keys[start..end].partition_point(|k| (k >> bit) & 1 == 0);
                        stack.push(Step::Combine(depth));
                        stack.push(Step::Visit(start, split, depth + 1));
                        stack.push(Step::Visit(split, end, depth + 1));
                    }
                }
                Step::Combine(depth) => {
                    // The then-half (bit set) was pushed last, so it finished first.
                    let other = results.pop().unwrap_or(Ref::ZERO);
                    let then = results.pop().unwrap_or(Ref::ZERO);
                    let r = self.node(levels[depth], then, other);
                    results.push(r);
                }
            }
        }
        results.pop().unwrap_or(Ref::ZERO)
    }

    /// What `r` is: a constant, or a node with its children.
    #[must_use]
    pub fn view(&self, r: Ref) -> View {
        if r.is_constant() {
            return View::Constant(r == Ref::ONE);
        }
        let n = self.nodes[r.node()];
        View::Branch {
            level: n.level as usize,
            then_edge: n.then,
            else_edge: n.other,
            complemented: r.complemented(),
        }
    }

    /// An identity for `r`'s node, ignoring the complement bit (for memo tables).
    #[must_use]
    pub fn node_id(r: Ref) -> usize {
        r.node()
    }

    /// The value of `r` under `value` (level → value).
    pub fn eval(&self, r: Ref, mut value: impl FnMut(usize) -> bool) -> bool {
        let mut parity = r.complemented();
        let mut node = r.node();
        while node != 0 {
            let n = self.nodes[node];
            let next = if value(n.level as usize) {
                n.then
            } else {
                n.other
            };
            parity ^= next.complemented();
            node = next.node();
        }
        !parity
    }

    /// Number of nodes reachable from `r`, the terminal included (CUDD's `Cudd_DagSize`).
    #[must_use]
    pub fn size(&self, r: Ref) -> usize {
        self.post_order(r).len()
    }

    /// The nodes reachable from `r` in dddmp's numbering order: post-order, then-child first.
    fn post_order(&self, r: Ref) -> Vec<usize> {
        let mut order = Vec::new();
        let mut done = vec![false; self.nodes.len()];
        let mut stack = vec![(r.node(), false)];
        while let Some((node, expanded)) = stack.pop() {
            if done[node] {
                continue;
            }
            if node == 0 || expanded {
                done[node] = true;
                order.push(node);
                continue;
            }
            let n = self.nodes[node];
            stack.push((node, true));
            stack.push((n.other.node(), false));
            stack.push((n.then.node(), false));
        }
        order
    }

    /// `root` as the contents of a DDDMP file of a manager with `nvars` variables: the
    /// support's ids in increasing order (as dddmp lists them), each with its level as
    /// `.permids`, nodes numbered as dddmp numbers them, `.varinfo 4` (no extra node field,
    /// as in the paper's files).
    #[must_use]
    pub fn finish(&self, root: Ref, nvars: usize) -> DddmpBdd {
        let order = self.post_order(root);
        let mut support: Vec<usize> = order
            .iter()
            .filter(|&&n| n != 0)
            .map(|&n| self.order[self.nodes[n].level as usize])
            .collect();
        support.sort_unstable();
        support.dedup();
        let level_of_id: HashMap<usize, usize> = self
            .order
            .iter()
            .enumerate()
            .map(|(level, &id)| (id, level))
            .collect();
        let permids: Vec<usize> = support.iter().map(|id| level_of_id[id]).collect();
        // A node line's variable field is its level's rank among the support's levels.
        let mut support_levels = permids.clone();
        support_levels.sort_unstable();
        let position_of_level: HashMap<usize, usize> = support_levels
            .iter()
            .enumerate()
            .map(|(position, &level)| (level, position))
            .collect();
        let mut number = vec![0usize; self.nodes.len()];
        let mut nodes = Vec::with_capacity(order.len());
        let edge = |number: &[usize], r: Ref| Edge {
            node: number[r.node()],
            complemented: r.complemented(),
        };
        for &n in &order {
            let node = if n == 0 {
                Node::One
            } else {
                let inner = self.nodes[n];
                let level = inner.level as usize;
                Node::Branch {
                    var: self.order[level],
                    position: position_of_level[&level],
                    then_edge: edge(&number, inner.then),
                    else_edge: edge(&number, inner.other),
                }
            };
            nodes.push(node);
            number[n] = nodes.len();
        }
        DddmpBdd {
            version: Some("DDDMP-2.0".into()),
            name: None,
            varinfo: 4,
            nvars,
            id_spans: vec![Span::default(); support.len()],
            ids: support,
            permids,
            auxids: None,
            varnames: None,
            suppvarnames: None,
            orderedvarnames: None,
            roots: vec![edge(&number, root)],
            rootnames: None,
            nodes,
            root_span: Span::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn complement_edges_are_canonical() {
        let mut b = Builder::new(vec![0, 1, 2]);
        let x = b.literal(0, true);
        let y = b.literal(1, true);
        let nx = b.literal(0, false);
        assert_eq!(nx, !x, "¬x is x's node complemented");
        let f = b.and(x, y);
        let g = !b.or(!x, !y);
        assert_eq!(f, g, "De Morgan gives the same node");
        assert_eq!(b.and(f, !f), Ref::ZERO);
        assert_eq!(b.or(f, !f), Ref::ONE);
    }

    #[test]
    fn rows_agree_with_their_keys() {
        let mut b = Builder::new(vec![5, 3, 9, 0]);
        let mut keys = vec![0b101u64, 0b000, 0b111, 0b101];
        let r = b.rows(&[0, 2, 3], &mut keys);
        for a in 0u32..16 {
            let v = |level: usize| (a >> level) & 1 == 1;
            let key = u64::from(v(0)) << 2 | u64::from(v(2)) << 1 | u64::from(v(3));
            assert_eq!(
                b.eval(r, v),
                [0b101, 0b000, 0b111].contains(&key),
                "{a:04b}"
            );
        }
    }
}
