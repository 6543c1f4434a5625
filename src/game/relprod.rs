//! The relational product `∃V. a ∧ b` (and its dual `∀V. a → b = ¬∃V. a ∧ ¬b`) as one
//! recursive pass with early termination, the operation every predecessor of the game is made
//! of (docs/SEMANTICS.md (CPre): `∀x'`, `∃u'`, `∀y'`).
//!
//! biodivine-lib-bdd's `binary_op_with_exists` first builds the whole product `a ∧ b` and
//! merges the children of each quantified node afterwards. This pass is the classic
//! `AndAbstract` of CUDD instead: at a quantified variable it computes the low half first and,
//! when that is already `true`, never visits the high half; the two halves are merged by an
//! `or` on the result's own nodes, so nodes below a quantified variable that the answer does
//! not need are never built. On the factory unicycle (δa of 1,469 nodes against targets of
//! about 1,000) this is where the fixpoint spends over 80% of its time.
//!
//! Recursion depth is at most twice the number of BDD variables; games with more variables
//! than [`MAX_RECURSIVE_VARS`] use the library's iterative operation.

use biodivine_lib_bdd::{Bdd, BddNode, BddPointer, BddVariable};
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// Games with more BDD variables than this use biodivine-lib-bdd's iterative operation (the
/// recursion here is two frames per variable).
pub const MAX_RECURSIVE_VARS: u16 = 4096;

thread_local! {
    /// The products' work on this thread so far: the recursive steps they memoised.
    static WORK: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

thread_local! {
    /// The [`work_done`] past which a product on this thread gives up (as past its node
    /// limit): a probe of a candidate order that cannot win stops there.
    static WORK_CAP: std::cell::Cell<u64> = const { std::cell::Cell::new(u64::MAX) };
}

/// Runs `f` with the products on this thread giving up past `work` more work.
pub fn with_work_cap<T>(work: u64, f: impl FnOnce() -> T) -> T {
    let cap = work_done().saturating_add(work);
    let saved = WORK_CAP.with(|c| c.replace(cap));
    let result = f();
    WORK_CAP.with(|c| c.set(saved));
    result
}

/// The work of every product run on this thread so far, a measure of time that does not
/// depend on the machine or its load (an order probe compares candidates by it).
pub fn work_done() -> u64 {
    WORK.with(std::cell::Cell::get)
}

/// `∃ vars. a ∧ b`, or `None` when more than `limit` nodes were built.
pub fn and_exists(a: &Bdd, b: &Bdd, vars: &[BddVariable], limit: usize) -> Option<Bdd> {
    Product::new(a, b, false, vars, limit).run()
}

/// `∀ vars. a → b`, or `None` when more than `limit` nodes were built.
pub fn imp_for_all(a: &Bdd, b: &Bdd, vars: &[BddVariable], limit: usize) -> Option<Bdd> {
    Product::new(a, b, true, vars, limit).run().map(|r| r.not())
}

/// One product: the operands, which variables are quantified, and the result's node store.
struct Product<'a> {
    a: &'a Bdd,
    b: &'a Bdd,
    /// Read `b` as `¬b` (its terminals swapped), for the universal dual.
    negate_b: bool,
    quantified: Vec<bool>,
    /// The result's nodes; 0 and 1 are the terminals. Unreachable nodes are dropped at the end.
    nodes: Vec<BddNode>,
    unique: FastMap<BddNode, u32>,
    products: FastMap<(u32, u32), u32>,
    unions: FastMap<(u32, u32), u32>,
    limit: usize,
    /// Memoised steps this product may take before it gives up ([`with_work_cap`]).
    allowance: usize,
    num_vars: u16,
}

const ZERO: u32 = 0;
const ONE: u32 = 1;

impl<'a> Product<'a> {
    fn new(a: &'a Bdd, b: &'a Bdd, negate_b: bool, vars: &[BddVariable], limit: usize) -> Self {
        let num_vars = a.num_vars();
        let mut quantified = vec![false; usize::from(num_vars) + 1];
        for v in vars {
            quantified[v.to_index()] = true;
        }
        let capacity = a.size().max(b.size());
        Self {
            a,
            b,
            negate_b,
            quantified,
            nodes: vec![BddNode::mk_zero(num_vars), BddNode::mk_one(num_vars)],
            unique: FastMap::with_capacity_and_hasher(capacity, Default::default()),
            products: FastMap::with_capacity_and_hasher(capacity, Default::default()),
            unions: FastMap::default(),
            limit,
            allowance: usize::try_from(
                WORK_CAP
                    .with(std::cell::Cell::get)
                    .saturating_sub(work_done()),
            )
            .unwrap_or(usize::MAX),
            num_vars,
        }
    }

    fn run(mut self) -> Option<Bdd> {
        let root = self.product(self.a.root_pointer(), self.b.root_pointer());
        WORK.with(|w| w.set(w.get() + (self.products.len() + self.unions.len()) as u64));
        Some(self.finish(root?))
    }

    /// `∃V. a[f] ∧ b[g]` as a node of the store.
    fn product(&mut self, f: BddPointer, g: BddPointer) -> Option<u32> {
        let g_terminal = g.is_terminal().then(|| g.is_one() != self.negate_b);
        if f.is_zero() || g_terminal == Some(false) {
            return Some(ZERO);
        }
        if f.is_one() && g_terminal == Some(true) {
            return Some(ONE);
        }
        let key = (f.to_index() as u32, g.to_index() as u32);
        if let Some(&done) = self.products.get(&key) {
            return Some(done);
        }
        let (fv, gv) = (self.a.var_of(f), self.b.var_of(g));
        let var = fv.min(gv);
        let (f0, f1) = cofactors(self.a, f, fv == var);
        let (g0, g1) = cofactors(self.b, g, gv == var);
        let result = if self.quantified[var.to_index()] {
            let low = self.product(f0, g0)?;
            if low == ONE {
                ONE
            } else {
                let high = self.product(f1, g1)?;
                self.union(low, high)?
            }
        } else {
            let low = self.product(f0, g0)?;
            let high = self.product(f1, g1)?;
            self.node(var, low, high)?
        };
        self.products.insert(key, result);
        if self.products.len() > self.allowance {
            return None;
        }
        Some(result)
    }

    /// `p ∨ q` over the store's own nodes.
    fn union(&mut self, p: u32, q: u32) -> Option<u32> {
        if p == ONE || q == ONE {
            return Some(ONE);
        }
        if p == ZERO || p == q {
            return Some(q);
        }
        if q == ZERO {
            return Some(p);
        }
        let key = (p.min(q), p.max(q));
        if let Some(&done) = self.unions.get(&key) {
            return Some(done);
        }
        let (np, nq) = (self.nodes[p as usize], self.nodes[q as usize]);
        let var = np.var.min(nq.var);
        let (p0, p1) = if np.var == var {
            (index(np.low_link), index(np.high_link))
        } else {
            (p, p)
        };
        let (q0, q1) = if nq.var == var {
            (index(nq.low_link), index(nq.high_link))
        } else {
            (q, q)
        };
        let low = self.union(p0, q0)?;
        let high = self.union(p1, q1)?;
        let result = self.node(var, low, high)?;
        self.unions.insert(key, result);
        Some(result)
    }

    /// The reduced node `(var, low, high)`, shared through the unique table.
    fn node(&mut self, var: BddVariable, low: u32, high: u32) -> Option<u32> {
        if low == high {
            return Some(low);
        }
        let node = BddNode::mk_node(
            var,
            BddPointer::from_index(low as usize),
            BddPointer::from_index(high as usize),
        );
        if let Some(&id) = self.unique.get(&node) {
            return Some(id);
        }
        if self.nodes.len() > self.limit {
            return None;
        }
        let id = self.nodes.len() as u32;
        self.nodes.push(node);
        self.unique.insert(node, id);
        Some(id)
    }

    /// The nodes reachable from `root`, children before parents and the root last, as the
    /// library's `Bdd` expects.
    fn finish(self, root: u32) -> Bdd {
        if root == ZERO || root == ONE {
            let mut terminal = vec![BddNode::mk_zero(self.num_vars)];
            if root == ONE {
                terminal.push(BddNode::mk_one(self.num_vars));
            }
            return Bdd::from_nodes(&terminal).unwrap_or_else(|_| unreachable!("terminal"));
        }
        let mut renamed: Vec<u32> = vec![u32::MAX; self.nodes.len()];
        renamed[0] = 0;
        renamed[1] = 1;
        let mut out = vec![self.nodes[0], self.nodes[1]];
        let mut stack = vec![root];
        while let Some(&top) = stack.last() {
            if renamed[top as usize] != u32::MAX {
                stack.pop();
                continue;
            }
            let node = self.nodes[top as usize];
            let (low, high) = (index(node.low_link), index(node.high_link));
            let (new_low, new_high) = (renamed[low as usize], renamed[high as usize]);
            if new_low != u32::MAX && new_high != u32::MAX {
                out.push(BddNode::mk_node(
                    node.var,
                    BddPointer::from_index(new_low as usize),
                    BddPointer::from_index(new_high as usize),
                ));
                renamed[top as usize] = (out.len() - 1) as u32;
                stack.pop();
            } else {
                if new_low == u32::MAX {
                    stack.push(low);
                }
                if new_high == u32::MAX {
                    stack.push(high);
                }
            }
        }
        Bdd::from_nodes(&out).unwrap_or_else(|e| unreachable!("a well-formed product: {e}"))
    }
}

fn cofactors(bdd: &Bdd, p: BddPointer, splits: bool) -> (BddPointer, BddPointer) {
    if splits {
        (bdd.low_link_of(p), bdd.high_link_of(p))
    } else {
        (p, p)
    }
}

fn index(p: BddPointer) -> u32 {
    p.to_index() as u32
}

/// FxHash (rustc's hasher): keys here are small integers, for which SipHash costs more than
/// the product itself.
#[derive(Default)]
pub(super) struct FxHasher(u64);

impl Hasher for FxHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.add(u64::from(b));
        }
    }
    fn write_u16(&mut self, n: u16) {
        self.add(u64::from(n));
    }
    fn write_u32(&mut self, n: u32) {
        self.add(u64::from(n));
    }
    fn write_u64(&mut self, n: u64) {
        self.add(n);
    }
    fn write_usize(&mut self, n: usize) {
        self.add(n as u64);
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

impl FxHasher {
    fn add(&mut self, word: u64) {
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

/// A hash map with [`FxHasher`], for maps keyed by node indices.
pub(super) type FastMap<K, V> = HashMap<K, V, BuildHasherDefault<FxHasher>>;

#[cfg(test)]
mod tests {
    use super::*;
    use biodivine_lib_bdd::{BddVariableSet, op_function};

    /// A pseudo-random function over `set`'s variables: a disjunction of random cubes.
    fn random_bdd(set: &BddVariableSet, seed: &mut u64, cubes: usize) -> Bdd {
        let mut next = || {
            *seed ^= *seed << 13;
            *seed ^= *seed >> 7;
            *seed ^= *seed << 17;
            *seed
        };
        let vars = set.variables();
        let mut f = set.mk_false();
        for _ in 0..cubes {
            let mut cube = set.mk_true();
            for v in &vars {
                match next() % 3 {
                    0 => cube = cube.and(&set.mk_var(*v)),
                    1 => cube = cube.and(&set.mk_not_var(*v)),
                    _ => {}
                }
            }
            f = f.or(&cube);
        }
        f
    }

    #[test]
    fn agrees_with_the_library_on_random_functions() {
        let set = BddVariableSet::new_anonymous(9);
        let vars = set.variables();
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        for round in 0..300 {
            let a = random_bdd(&set, &mut seed, 1 + round % 7);
            let b = random_bdd(&set, &mut seed, 1 + round % 5);
            let quantified: Vec<BddVariable> = vars
                .iter()
                .copied()
                .filter(|v| (seed >> (v.to_index() + round % 3)) & 1 == 1)
                .collect();
            let exists = Bdd::binary_op_with_exists(&a, &b, op_function::and, &quantified);
            let for_all = Bdd::binary_op_with_for_all(&a, &b, op_function::imp, &quantified);
            assert_eq!(and_exists(&a, &b, &quantified, usize::MAX), Some(exists));
            assert_eq!(imp_for_all(&a, &b, &quantified, usize::MAX), Some(for_all));
        }
    }

    #[test]
    fn constants_and_the_node_limit() {
        let set = BddVariableSet::new_anonymous(4);
        let vars = set.variables();
        let (t, f) = (set.mk_true(), set.mk_false());
        assert_eq!(and_exists(&t, &t, &vars, 10), Some(t.clone()));
        assert_eq!(and_exists(&t, &f, &vars, 10), Some(f.clone()));
        assert_eq!(imp_for_all(&f, &f, &vars, 10), Some(t.clone()));
        assert_eq!(imp_for_all(&t, &f, &vars, 10), Some(f.clone()));
        let parity = vars
            .iter()
            .fold(set.mk_false(), |acc, v| acc.xor(&set.mk_var(*v)));
        assert_eq!(and_exists(&parity, &t, &[], 3), None);
        assert_eq!(and_exists(&parity, &t, &[], 100), Some(parity.clone()));
        // A work cap stops a product as the node limit does, and only inside its scope.
        assert_eq!(with_work_cap(2, || and_exists(&parity, &t, &[], 100)), None);
        assert_eq!(
            with_work_cap(1_000, || and_exists(&parity, &t, &[], 100)),
            Some(parity.clone())
        );
        assert_eq!(and_exists(&parity, &t, &[], 100), Some(parity));
    }
}
