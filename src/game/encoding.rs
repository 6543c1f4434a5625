//! The BDD variable order and the binary encoding of every game variable.
//!
//! Order (deliberate, see README "Variable order"): the bits in the order given by
//! [`crate::game::order`] (TOML tasks: the command `u`, the cell `y`, then the inputs, each
//! variable's bits least significant first; slugs and Spectra files: the FORCE heuristic over
//! their formulas), and every bit's current copy immediately followed by its next copy.
//! Interleaving keeps `v ↔ v'` relations (frame conditions, `y' = y + 1` moves) linear in
//! size, and makes renaming a current-state BDD to the next state an order-preserving
//! relabelling ([`Encoding::prime`]).

use crate::game::GameError;
use crate::game::order::Bit;
use crate::ir::logic::{Owner, Variable};
use biodivine_lib_bdd::{
    Bdd, BddNode, BddPointer, BddVariable, BddVariableSet, BddVariableSetBuilder,
};
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// A multiplicative hash for the unique table's small integer keys: SipHash, the default,
/// was a tenth of building a large grid's move table, and the keys are not attacker-chosen.
#[derive(Default)]
struct NodeHasher(u64);

impl Hasher for NodeHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }
    fn write_u16(&mut self, n: u16) {
        self.write_u64(u64::from(n));
    }
    fn write_u32(&mut self, n: u32) {
        self.write_u64(u64::from(n));
    }
    fn write_u64(&mut self, n: u64) {
        self.0 = (self.0.rotate_left(5) ^ n).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

/// The bits of one game variable.
#[derive(Clone, Debug)]
pub struct VarBits {
    pub owner: Owner,
    pub domain: u32,
    /// Current-state bits, least significant first.
    pub current: Vec<BddVariable>,
    /// Next-state bits, least significant first.
    pub next: Vec<BddVariable>,
}

/// The BDD variable set of a game and the bits of each of its variables.
#[derive(Clone)]
pub struct Encoding {
    pub set: BddVariableSet,
    pub vars: Vec<VarBits>,
    /// `prime_map[i]` is the next copy of BDD variable `i` when `i` is a current bit.
    next_of: Vec<Option<BddVariable>>,
    current_bits: Vec<BddVariable>,
}

/// Number of bits needed for values `0..domain`.
pub fn bits_for(domain: u32) -> usize {
    if domain <= 1 {
        0
    } else {
        (32 - (domain - 1).leading_zeros()) as usize
    }
}

impl Encoding {
    /// Allocates the bits of `variables` in `order` (each bit of every variable once; see
    /// [`crate::game::order`]), every current bit followed by its next copy.
    ///
    /// # Errors
    /// More than 65535 BDD variables.
    pub fn new(variables: &[Variable], order: &[Bit]) -> Result<Self, GameError> {
        let total: usize = variables.iter().map(|v| 2 * bits_for(v.domain)).sum();
        if total > usize::from(u16::MAX) {
            return Err(GameError::TooManyVariables(total));
        }
        let mut builder = BddVariableSetBuilder::new();
        let mut placed: Vec<Vec<Option<(BddVariable, BddVariable)>>> = variables
            .iter()
            .map(|v| vec![None; bits_for(v.domain)])
            .collect();
        for &(index, bit) in order {
            // The library's own names, never the user's: they only need to be unique, and a
            // user's name may hold characters the library refuses (a slugs name is any token
            // without whitespace, `a=b` included). Nothing reads them back.
            let current = builder.make_variable(&format!("v{index}_{bit}"));
            let next = builder.make_variable(&format!("v{index}_{bit}'"));
            placed[index][bit] = Some((current, next));
        }
        // `order` lists every bit; a variable with a missing one gets none.
        let vars: Vec<VarBits> = placed
            .into_iter()
            .zip(variables)
            .map(|(bits, v)| {
                let pairs: Option<Vec<(BddVariable, BddVariable)>> = bits.into_iter().collect();
                match pairs {
                    Some(pairs) => VarBits {
                        owner: v.owner,
                        domain: v.domain,
                        current: pairs.iter().map(|p| p.0).collect(),
                        next: pairs.iter().map(|p| p.1).collect(),
                    },
                    None => VarBits {
                        owner: v.owner,
                        domain: 1,
                        current: vec![],
                        next: vec![],
                    },
                }
            })
            .collect();
        let set = builder.build();
        let mut next_of = vec![None; usize::from(set.num_vars())];
        let mut current_bits = Vec::new();
        for v in &vars {
            for (c, n) in v.current.iter().zip(&v.next) {
                next_of[c.to_index()] = Some(*n);
                current_bits.push(*c);
            }
        }
        Ok(Self {
            set,
            vars,
            next_of,
            current_bits,
        })
    }

    pub fn num_vars(&self) -> u16 {
        self.set.num_vars()
    }

    /// All current-state bits.
    pub fn current_bits(&self) -> &[BddVariable] {
        &self.current_bits
    }

    /// Next-state bits of the variables owned by `owner`.
    pub fn next_bits_of(&self, owner: Owner) -> Vec<BddVariable> {
        self.vars
            .iter()
            .filter(|v| v.owner == owner)
            .flat_map(|v| v.next.iter().copied())
            .collect()
    }

    /// Current-state bits of the variables owned by `owner`.
    pub fn current_bits_of(&self, owner: Owner) -> Vec<BddVariable> {
        self.vars
            .iter()
            .filter(|v| v.owner == owner)
            .flat_map(|v| v.current.iter().copied())
            .collect()
    }

    /// Renames a BDD over current-state bits only to the same function of the next-state bits.
    /// The renaming is order-preserving (each next bit sits right after its current bit), so it
    /// relabels nodes in place in `O(size)`.
    ///
    /// # Panics
    /// If `bdd` mentions a next-state bit (an engine bug, never user input).
    pub fn prime(&self, bdd: &Bdd) -> Bdd {
        let mut nodes = bdd.clone().to_nodes();
        for node in nodes.iter_mut().skip(2) {
            node.var = self.next_of[node.var.to_index()]
                .expect("prime() is only applied to current-state sets (engine invariant)");
        }
        Bdd::from_nodes(&nodes).expect("an order-preserving relabelling keeps a valid BDD")
    }

    /// The set `{ value ∈ values }` of one variable's bits (`bits`, least significant first),
    /// built directly as nodes in `O(|values| · |bits|)`, with no BDD operations.
    pub fn value_set(&self, bits: &[BddVariable], values: &[u32]) -> Bdd {
        if bits.len() <= 32 {
            return self.packed_rows_to_bdd(bits, values.iter().map(|&v| u128::from(v)).collect());
        }
        let rows: Vec<Vec<bool>> = values
            .iter()
            .map(|&value| (0..bits.len()).map(|b| (value >> b) & 1 == 1).collect())
            .collect();
        self.rows_to_bdd(bits, rows)
    }

    /// The set of full assignments `rows` to `vars` (any order of `vars`; each row gives the
    /// values in the order of `vars`), built directly as reduced nodes; variables not in `vars`
    /// are unconstrained. Cost `O(|rows| · |vars|)` plus sorting.
    pub fn rows_to_bdd(&self, vars: &[BddVariable], rows: Vec<Vec<bool>>) -> Bdd {
        let num_vars = self.num_vars();
        if rows.is_empty() {
            return self.set.mk_false();
        }
        if vars.len() <= 128 {
            let packed = rows
                .iter()
                .map(|r| {
                    r.iter()
                        .enumerate()
                        .fold(0u128, |p, (i, &b)| p | u128::from(b) << i)
                })
                .collect();
            return self.packed_rows_to_bdd(vars, packed);
        }
        // Permute columns into BDD order.
        let mut order: Vec<usize> = (0..vars.len()).collect();
        order.sort_by_key(|&i| vars[i]);
        let sorted_vars: Vec<BddVariable> = order.iter().map(|&i| vars[i]).collect();
        let mut rows: Vec<Vec<bool>> = rows
            .into_iter()
            .map(|r| order.iter().map(|&i| r[i]).collect())
            .collect();
        rows.sort_unstable();
        rows.dedup();
        let mut builder = NodeBuilder::new(num_vars);
        let root = builder.build(&sorted_vars, &rows, 0);
        builder.finish(root)
    }
}

impl Encoding {
    /// [`Self::rows_to_bdd`] for at most 128 `vars`, each row packed in a `u128` (bit `i` is
    /// the value of `vars[i]`). Sorting and splitting machine words instead of `Vec<bool>`s
    /// made a 1000×1000 grid's move table (5·10⁶ rows) build in about a second instead of
    /// half a minute, and without a heap allocation per row.
    pub fn packed_rows_to_bdd(&self, vars: &[BddVariable], rows: Vec<u128>) -> Bdd {
        assert!(
            vars.len() <= 128,
            "packed rows have at most 128 columns (engine invariant)"
        );
        if rows.is_empty() {
            return self.set.mk_false();
        }
        let mut order: Vec<usize> = (0..vars.len()).collect();
        order.sort_by_key(|&i| vars[i]);
        let sorted_vars: Vec<BddVariable> = order.iter().map(|&i| vars[i]).collect();
        // Column `order[rank]` moves to bit `127 − rank`: numeric order is the rows'
        // lexicographic order in BDD variable order.
        // One table per byte of a row: the key bits of each of its 256 values.
        let mut rank_of = vec![0; vars.len()];
        for (rank, &column) in order.iter().enumerate() {
            rank_of[column] = rank;
        }
        let bytes = vars.len().div_ceil(8);
        let tables: Vec<[u128; 256]> = (0..bytes)
            .map(|byte| {
                let mut table = [0u128; 256];
                for (value, key) in table.iter_mut().enumerate() {
                    for bit in 0..8 {
                        let column = byte * 8 + bit;
                        if value >> bit & 1 == 1 && column < vars.len() {
                            *key |= 1u128 << (127 - rank_of[column]);
                        }
                    }
                }
                table
            })
            .collect();
        let mut keys: Vec<u128> = rows
            .into_iter()
            .map(|r| {
                tables.iter().enumerate().fold(0u128, |k, (byte, table)| {
                    k | table[(r >> (8 * byte)) as usize & 0xff]
                })
            })
            .collect();
        keys.sort_unstable();
        keys.dedup();
        let mut builder = NodeBuilder::new(self.num_vars());
        let root = builder.build_packed(&sorted_vars, &keys, 0);
        builder.finish(root)
    }
}

/// Builds a reduced BDD bottom-up from sorted rows, with a unique table.
struct NodeBuilder {
    nodes: Vec<BddNode>,
    unique: HashMap<(u16, u32, u32), u32, BuildHasherDefault<NodeHasher>>,
}

impl NodeBuilder {
    fn new(num_vars: u16) -> Self {
        Self {
            nodes: vec![BddNode::mk_zero(num_vars), BddNode::mk_one(num_vars)],
            unique: HashMap::default(),
        }
    }

    /// Node for the rows (all of which agree on columns before `depth`), over columns `depth..`.
    /// Recursion depth is the number of columns (at most a few dozen bits).
    fn build(&mut self, vars: &[BddVariable], rows: &[Vec<bool>], depth: usize) -> u32 {
        if rows.is_empty() {
            return 0;
        }
        if depth == vars.len() {
            return 1;
        }
        let split = rows.partition_point(|r| !r[depth]);
        let low = self.build(vars, &rows[..split], depth + 1);
        let high = self.build(vars, &rows[split..], depth + 1);
        self.node(vars[depth], low, high)
    }

    /// [`Self::build`] over packed rows (column `depth` at bit `127 − depth`).
    fn build_packed(&mut self, vars: &[BddVariable], rows: &[u128], depth: usize) -> u32 {
        if rows.is_empty() {
            return 0;
        }
        if depth == vars.len() {
            return 1;
        }
        let bit = 1u128 << (127 - depth);
        let split = rows.partition_point(|r| r & bit == 0);
        let low = self.build_packed(vars, &rows[..split], depth + 1);
        let high = self.build_packed(vars, &rows[split..], depth + 1);
        self.node(vars[depth], low, high)
    }

    /// The node `(var, low, high)`, reduced and shared.
    fn node(&mut self, var: BddVariable, low: u32, high: u32) -> u32 {
        if low == high {
            return low;
        }
        let key = (u16::try_from(var.to_index()).unwrap_or(u16::MAX), low, high);
        if let Some(&p) = self.unique.get(&key) {
            return p;
        }
        let index = u32::try_from(self.nodes.len()).unwrap_or(u32::MAX);
        self.nodes.push(BddNode::mk_node(
            var,
            BddPointer::from_index(low as usize),
            BddPointer::from_index(high as usize),
        ));
        self.unique.insert(key, index);
        index
    }

    /// The reachable nodes of `root`, re-emitted in post-order so the root comes last, as
    /// biodivine-lib-bdd requires.
    fn finish(self, root: u32) -> Bdd {
        let zero = self.nodes[0];
        if root == 0 {
            return Bdd::from_nodes(&[zero]).expect("a lone zero terminal is a valid BDD");
        }
        let mut out = vec![zero, self.nodes[1]];
        let mut new_index: HashMap<u32, u32> = HashMap::from([(0, 0), (1, 1)]);
        let mut stack = vec![root];
        while let Some(&top) = stack.last() {
            if new_index.contains_key(&top) {
                stack.pop();
                continue;
            }
            let node = self.nodes[top as usize];
            let (low, high) = (
                node.low_link.to_index() as u32,
                node.high_link.to_index() as u32,
            );
            match (new_index.get(&low), new_index.get(&high)) {
                (Some(&l), Some(&h)) => {
                    stack.pop();
                    new_index.insert(top, out.len() as u32);
                    out.push(BddNode::mk_node(
                        node.var,
                        BddPointer::from_index(l as usize),
                        BddPointer::from_index(h as usize),
                    ));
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
        Bdd::from_nodes(&out).expect("nodes re-emitted in post-order form a valid BDD")
    }
}
