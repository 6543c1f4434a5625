//! Block sifting (Rudell, "Dynamic variable ordering for ordered binary decision diagrams",
//! ICCAD 1993; blocks as in Panda and Somenzi's group sifting, ICCAD 1995) of a set of BDDs,
//! on a node table of its own: biodivine-lib-bdd has no reordering, and its BDDs are
//! ordered by variable index. The BDDs are copied into one shared table, blocks of adjacent
//! variables (a bit with its primed copy) are moved up and down by swaps of adjacent
//! levels, each block is left where the table was smallest, and the order comes out; the
//! game is then built again in that order.
//!
//! A swap of levels `l` (variable `a`) and `l + 1` (`b`) rewrites only the nodes of `a`: a
//! node `a ? f1 : f0` that depends on `b` becomes `b ? (a ? f11 : f01) : (a ? f10 : f00)`
//! in place (its parents keep pointing at it), one that does not moves down unchanged, and
//! the nodes of `b` no one points at any more are freed. The total stays exact throughout.

use crate::game::relprod::FastMap;
use biodivine_lib_bdd::{Bdd, BddNode, BddPointer, BddVariable};

/// A node of the table: its variable, children and how many edges and roots point at it.
#[derive(Clone, Copy)]
struct Node {
    var: u16,
    low: u32,
    high: u32,
    refs: u32,
}

/// The shared table of the BDDs being sifted.
pub struct Forest {
    nodes: Vec<Node>,
    /// Per variable: `(low, high) → node`.
    unique: Vec<FastMap<(u32, u32), u32>>,
    free: Vec<u32>,
    /// `var_at[level]` and its inverse.
    var_at: Vec<u16>,
    level_of: Vec<u16>,
    /// Live inner nodes.
    live: usize,
    /// Nodes rewritten or moved by swaps so far.
    work: usize,
}

const TERMINALS: u32 = 2;

impl Forest {
    /// The table of `bdds`, all over the same variables, in index order.
    #[cfg(test)]
    pub fn new(bdds: &[&Bdd]) -> Forest {
        Self::with_roots(bdds).0
    }

    /// [`Self::new`], with the node of each BDD's root (its handle for [`Self::export`]:
    /// swaps rewrite nodes in place, so a root stays the same node and function).
    pub fn with_roots(bdds: &[&Bdd]) -> (Forest, Vec<u32>) {
        let num_vars = bdds.first().map_or(0, |b| b.num_vars());
        let terminal = Node {
            var: num_vars,
            low: 0,
            high: 0,
            refs: 1,
        };
        let mut forest = Forest {
            nodes: vec![terminal, terminal],
            unique: vec![FastMap::default(); usize::from(num_vars)],
            work: 0,
            free: Vec::new(),
            var_at: (0..num_vars).collect(),
            level_of: (0..num_vars).collect(),
            live: 0,
        };
        let mut roots = Vec::with_capacity(bdds.len());
        for bdd in bdds {
            let mut memo = vec![u32::MAX; bdd.size()];
            let root = forest.copy(bdd, bdd.root_pointer(), &mut memo);
            forest.nodes[root as usize].refs += 1;
            roots.push(root);
        }
        (forest, roots)
    }

    /// The node of `bdd`'s `pointer`, copied with everything below it.
    fn copy(&mut self, bdd: &Bdd, pointer: BddPointer, memo: &mut [u32]) -> u32 {
        if pointer.is_zero() {
            return 0;
        }
        if pointer.is_one() {
            return 1;
        }
        let k = pointer.to_index();
        if memo[k] != u32::MAX {
            return memo[k];
        }
        let low = self.copy(bdd, bdd.low_link_of(pointer), memo);
        let high = self.copy(bdd, bdd.high_link_of(pointer), memo);
        let var = bdd.var_of(pointer).to_index() as u16;
        let node = self.make(var, low, high);
        // The copy hands out nodes without a reference of its own: the parent's edge (or
        // the root's count) is the one.
        self.nodes[node as usize].refs -= 1;
        memo[k] = node;
        node
    }

    /// Live inner nodes, shared ones once.
    pub fn size(&self) -> usize {
        self.live
    }

    /// The function of `root` as a biodivine BDD in the table's current order: the variable
    /// at level `l` becomes variable `l` (the numbering of a game encoded in that order).
    pub fn export(&self, root: u32) -> Bdd {
        let num_vars = self.var_at.len() as u16;
        let mut out = vec![BddNode::mk_zero(num_vars), BddNode::mk_one(num_vars)];
        let mut index_of: FastMap<u32, u32> = FastMap::default();
        index_of.insert(0, 0);
        index_of.insert(1, 1);
        // Post-order without recursion: a node is emitted once both children are.
        let mut stack = vec![root];
        while let Some(&n) = stack.last() {
            if index_of.contains_key(&n) {
                stack.pop();
                continue;
            }
            let Node { var, low, high, .. } = self.nodes[n as usize];
            match (index_of.get(&low), index_of.get(&high)) {
                (Some(&l), Some(&h)) => {
                    let level =
                        BddVariable::from_index(usize::from(self.level_of[usize::from(var)]));
                    out.push(BddNode::mk_node(
                        level,
                        BddPointer::from_index(l as usize),
                        BddPointer::from_index(h as usize),
                    ));
                    index_of.insert(n, (out.len() - 1) as u32);
                    stack.pop();
                }
                (l, h) => {
                    if h.is_none() {
                        stack.push(high);
                    }
                    if l.is_none() {
                        stack.push(low);
                    }
                }
            }
        }
        if root == 0 {
            out.truncate(1);
        }
        Bdd::from_nodes(&out).expect("a sifted table read out in post-order is a BDD")
    }

    #[cfg(test)]
    fn level(&self, node: u32) -> u16 {
        let var = self.nodes[node as usize].var;
        self.level_of
            .get(usize::from(var))
            .copied()
            .unwrap_or(u16::MAX)
    }

    /// `var ? high : low`, found or made; the result carries one more reference (the
    /// caller's), and a new node references its children.
    fn make(&mut self, var: u16, low: u32, high: u32) -> u32 {
        if low == high {
            self.nodes[low as usize].refs += 1;
            return low;
        }
        if let Some(&node) = self.unique[usize::from(var)].get(&(low, high)) {
            self.nodes[node as usize].refs += 1;
            return node;
        }
        self.nodes[low as usize].refs += 1;
        self.nodes[high as usize].refs += 1;
        let fresh = Node {
            var,
            low,
            high,
            refs: 1,
        };
        let node = match self.free.pop() {
            Some(n) => {
                self.nodes[n as usize] = fresh;
                n
            }
            None => {
                self.nodes.push(fresh);
                (self.nodes.len() - 1) as u32
            }
        };
        self.unique[usize::from(var)].insert((low, high), node);
        self.live += 1;
        node
    }

    /// Drops one reference to `node`, freeing it (and what only it held) at zero.
    fn release(&mut self, node: u32) {
        if node < TERMINALS || self.nodes[node as usize].refs > 1 {
            if node >= TERMINALS {
                self.nodes[node as usize].refs -= 1;
            }
            return;
        }
        let mut stack = vec![node];
        while let Some(n) = stack.pop() {
            if n < TERMINALS {
                continue;
            }
            let entry = &mut self.nodes[n as usize];
            entry.refs -= 1;
            if entry.refs == 0 {
                let Node { var, low, high, .. } = *entry;
                self.unique[usize::from(var)].remove(&(low, high));
                self.free.push(n);
                self.live -= 1;
                stack.push(low);
                stack.push(high);
            }
        }
    }

    /// The cofactors of `node` by `var` (the node itself twice when it does not test it).
    fn cofactors(&self, node: u32, var: u16) -> (u32, u32) {
        let n = self.nodes[node as usize];
        if node >= TERMINALS && n.var == var {
            (n.low, n.high)
        } else {
            (node, node)
        }
    }

    /// Exchanges the variables at `level` and `level + 1`.
    pub fn swap(&mut self, level: usize) {
        let (a, b) = (self.var_at[level], self.var_at[level + 1]);
        let upper: Vec<(u32, u32, u32)> = self.unique[usize::from(a)]
            .iter()
            .map(|(&(low, high), &node)| (node, low, high))
            .collect();
        self.work += upper.len();
        for (node, f0, f1) in upper {
            let tests_b = |n: u32| n >= TERMINALS && self.nodes[n as usize].var == b;
            if !tests_b(f0) && !tests_b(f1) {
                continue;
            }
            let (f00, f01) = self.cofactors(f0, b);
            let (f10, f11) = self.cofactors(f1, b);
            self.unique[usize::from(a)].remove(&(f0, f1));
            let low = self.make(a, f00, f10);
            let high = self.make(a, f01, f11);
            self.nodes[node as usize] = Node {
                var: b,
                low,
                high,
                refs: self.nodes[node as usize].refs,
            };
            self.unique[usize::from(b)].insert((low, high), node);
            self.release(f0);
            self.release(f1);
        }
        self.var_at.swap(level, level + 1);
        self.level_of[usize::from(a)] = (level + 1) as u16;
        self.level_of[usize::from(b)] = level as u16;
    }

    /// Whether every node's variable is above its children's (the table is a BDD).
    #[cfg(test)]
    fn is_ordered(&self) -> bool {
        self.unique.iter().flatten().all(|(&(low, high), &node)| {
            let l = self.level(node);
            self.level(low) > l && self.level(high) > l
        })
    }

    /// The value of the function of `root` at `values` (indexed by variable).
    #[cfg(test)]
    fn eval(&self, root: u32, values: &[bool]) -> bool {
        let mut n = root;
        while n >= TERMINALS {
            let node = self.nodes[n as usize];
            n = if values[usize::from(node.var)] {
                node.high
            } else {
                node.low
            };
        }
        n == 1
    }
}

/// Sifts `blocks` (each a run of adjacent variables, together covering every level, in
/// level order) one after another: each moves to every position it can reach while the
/// table stays within `max_growth` of the best seen, and stays at the best. Returns the
/// blocks in their new order.
///
/// The sifting stops after `work` times the table's starting size in nodes swapped (the
/// largest blocks, which go first, are where it gains most): a fixpoint that takes a second
/// must not wait a second for its order. It also stops between two blocks when `stop` says
/// so (the job's cancellation or memory cap).
pub fn sift(
    forest: &mut Forest,
    mut blocks: Vec<Vec<u16>>,
    max_growth: f64,
    work: usize,
    stop: &dyn Fn() -> bool,
) -> Vec<Vec<u16>> {
    let budget = forest.size().saturating_mul(work);
    // The largest blocks (by nodes at their levels) first, as Rudell sifts.
    let mut by_size: Vec<Vec<u16>> = blocks.clone();
    let count = |forest: &Forest, block: &[u16]| -> usize {
        block
            .iter()
            .map(|&v| forest.unique[usize::from(v)].len())
            .sum()
    };
    by_size.sort_by_key(|b| std::cmp::Reverse(count(forest, b)));
    for block in by_size {
        if forest.work > budget || stop() {
            break;
        }
        let Some(mut at) = blocks.iter().position(|b| *b == block) else {
            continue;
        };
        let mut best = (forest.size(), at);
        let limit = |best: usize| (best as f64 * max_growth) as usize;
        // Down to the bottom, then up to the top.
        while at + 1 < blocks.len() && forest.size() <= limit(best.0) {
            move_down(forest, &mut blocks, at);
            at += 1;
            if forest.size() < best.0 {
                best = (forest.size(), at);
            }
        }
        while at > 0 && (forest.size() <= limit(best.0) || at > best.1) {
            move_down(forest, &mut blocks, at - 1);
            at -= 1;
            if forest.size() < best.0 {
                best = (forest.size(), at);
            }
        }
        while at < best.1 {
            move_down(forest, &mut blocks, at);
            at += 1;
        }
    }
    blocks
}

/// Exchanges block `k` with block `k + 1` by adjacent swaps.
fn move_down(forest: &mut Forest, blocks: &mut [Vec<u16>], k: usize) {
    let top = blocks[..k].iter().map(Vec::len).sum::<usize>();
    let (p, q) = (blocks[k].len(), blocks[k + 1].len());
    for j in 0..q {
        for level in (top + j..top + j + p).rev() {
            forest.swap(level);
        }
    }
    blocks.swap(k, k + 1);
}

#[cfg(test)]
mod tests {
    use super::*;
    use biodivine_lib_bdd::{BddVariable, BddVariableSet};

    /// `x0 x4 | x1 x5 | x2 x6 | x3 x7` has 2^4-ish nodes in index order and 8 with each pair
    /// adjacent: sifting finds an order that small.
    #[test]
    fn sifting_pairs_up_a_bad_order() {
        let set = BddVariableSet::new_anonymous(8);
        let var = |k: usize| set.mk_var(BddVariable::from_index(k));
        let mut f = set.mk_false();
        for k in 0..4 {
            f = f.or(&var(k).and(&var(k + 4)));
        }
        let mut forest = Forest::new(&[&f]);
        let start = forest.size();
        let blocks: Vec<Vec<u16>> = (0..8).map(|v| vec![v]).collect();
        sift(&mut forest, blocks, 2.0, usize::MAX, &|| false);
        assert!(forest.is_ordered());
        assert!(
            start > 20 && forest.size() == 8,
            "{start} -> {}",
            forest.size()
        );
    }

    /// Random functions: sifting keeps every one of them, keeps the table a BDD, and never
    /// ends larger than it started.
    #[test]
    fn sifting_keeps_the_functions_and_never_grows() {
        let n = 8u16;
        let set = BddVariableSet::new_anonymous(n);
        let mut seed = 12345u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        for _ in 0..40 {
            let mut bdds = Vec::new();
            for _ in 0..3 {
                let mut f = set.mk_false();
                for _ in 0..6 {
                    let mut cube = set.mk_true();
                    for v in 0..n {
                        match next() % 3 {
                            0 => cube = cube.and(&set.mk_var(BddVariable::from_index(v.into()))),
                            1 => {
                                cube =
                                    cube.and(&set.mk_var(BddVariable::from_index(v.into())).not())
                            }
                            _ => {}
                        }
                    }
                    f = f.or(&cube);
                }
                bdds.push(f);
            }
            let refs: Vec<&Bdd> = bdds.iter().collect();
            let (mut forest, roots) = Forest::with_roots(&refs);
            let start = forest.size();
            let blocks: Vec<Vec<u16>> = (0..n).map(|v| vec![v]).collect();
            sift(&mut forest, blocks, 1.5, usize::MAX, &|| false);
            assert!(forest.is_ordered());
            assert!(forest.size() <= start, "{} > {start}", forest.size());
            for x in 0..(1u32 << n) {
                let values: Vec<bool> = (0..n).map(|v| x >> v & 1 == 1).collect();
                let valuation = biodivine_lib_bdd::BddValuation::new(values.clone());
                // The same valuation read by level, for the exported copies.
                let by_level: Vec<bool> = (0..n)
                    .map(|l| values[usize::from(forest.var_at[usize::from(l)])])
                    .collect();
                let leveled = biodivine_lib_bdd::BddValuation::new(by_level);
                for (b, &r) in bdds.iter().zip(&roots) {
                    assert_eq!(b.eval_in(&valuation), forest.eval(r, &values));
                    assert_eq!(b.eval_in(&valuation), forest.export(r).eval_in(&leveled));
                }
            }
        }
    }
}
