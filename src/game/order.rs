//! A static variable order for games without a robot (slugs and Spectra files), where the
//! declaration order often puts related variables far apart (inputs first, then outputs).
//!
//! biodivine-lib-bdd has no dynamic reordering (slugs relies on CUDD's sifting), so a first
//! order is chosen before any BDD is built (and later sifted once, `game::sift`),
//! with the FORCE heuristic (Aloul, Markov, Sakallah,
//! "FORCE: a fast and easy-to-implement variable-ordering heuristic", GLSVLSI 2003): each
//! formula is a hyperedge over the variable groups it mentions; groups move to the mean centre
//! of their hyperedges until the total span stops shrinking. A group is one slugs integer
//! (the bits `x@0.0.5`, `x@1`, … stay together, least significant first) or one Boolean.
//!
//! A hyperedge over `k` groups weighs `1/(k − 1)`, the clique model of circuit placement: it
//! pulls as hard as one two-group edge in all. Unweighted, the wide formulas decide the order,
//! and they say the least about it: LTLMoP's mutual exclusions ("at most one region",
//! `!a' | !(b' | c' | …)` over every region) are linear in any order, yet with equal weight
//! they gathered all the `_rc` inputs in one block and all the region outputs in another,
//! away from the pairs (`r_rc & r -> r_rc'`) whose distance makes the relation blow up: the
//! `fmr_challenge` spec of jadecastro/LTLMoP had a 338,281-node `ρe` and 260,000-node `X`
//! sets (58 s; slugs 0.6 s); weighted, 1,715 nodes and 0.08 s.
//!
//! Candidate orders come out, and the game keeps the one whose compiled safety relations are
//! smallest ([`candidate_orders`]): FORCE with one hyperedge per formula, and FORCE with one
//! per top-level conjunct (`a & b` is two constraints, and one slugs line often joins
//! unrelated ones). Neither is right everywhere:
//! - The moving-obstacle files state the robot's x and y dynamics on one line. As one
//!   hyperedge it tied the two axes together, and FORCE put the commands `movx`, `movy` after
//!   every position. Split, FORCE finds the two axes (`movx` `obsx`/`robx` interleaved, then
//!   `obsmove`, `glitches`, then the y axis), the order CUDD's sifting ends with in slugs. At
//!   16×16 with 4 glitches the relation shrinks from 3,471 to 699 nodes, the winning region
//!   from 15,406 to 1,886, and the check from 7.7 s to 1.0 s.
//! - Cinderella's `x0'+…+x5' <= 5` is a conjunction of carry constraints. Split, they pull the
//!   inputs together, away from the buckets `y_i' = y_i + x_i'` they fill: `ρs` grows from
//!   1,482 to 48,254 nodes.
//!
//! A third candidate is FORCE unweighted, as published: on most factory files it gives the
//! smaller relation and the faster solve (5x3_1_0errors: 8,381 nodes against 11,107, 55 ms
//! against 93 ms).

use crate::game::encoding::bits_for;
use crate::ir::logic::{F, Formula, Game, Owner, VarId};
use std::collections::{HashMap, HashSet};

/// One BDD bit of a game variable: the variable and the bit's place, least significant first.
pub type Bit = (VarId, usize);

/// The orders worth trying for a game, best guess first: [`SymbolicGame`] compiles the
/// safety relations in each, and among those with about the fewest nodes keeps the one whose
/// fixpoint starts with the least work (a measured choice where the heuristics disagree:
/// weighted FORCE with formulas or with their conjuncts as hyperedges, and unweighted FORCE
/// with formulas). Robot games and tiny games have one.
///
/// A game whose variables have several values each (a Spectra file: `Int(0..4)`, an
/// enumeration) gets the same three over single bits as well: one variable's bits may then
/// part, as a slugs integer's `x@0 x@1` never do, and two variables' bits may interleave
/// (`mLeft@0 mRight@0 mLeft@1 mRight@1`). Spectra's `AirportShuttle_158` (36 variables,
/// 54 bits) had 46,384 relation nodes in the best variable-level order and was past 120 s; the
/// same game exported to slugs, whose reader makes every bit a Boolean of its own, took
/// 6.7 s with 26,978 nodes.
///
/// [`SymbolicGame`]: crate::game::SymbolicGame
pub fn candidate_orders(game: &Game) -> Vec<Vec<Bit>> {
    let declared: Vec<VarId> = (0..game.variables.len()).collect();
    if game.motion.is_some() {
        // Robot games: the command and the cell first, the environment's inputs last. The
        // abstraction `δa(y, u', y')` does not read the inputs, and the fixpoint's
        // relational products quantify `u'` and `y'`: with the inputs below them the
        // products split by input value at the bottom, not at the top (measured on the
        // unicycle factory: 13.7 s → 6.7 s per check).
        let owner = |v: &VarId| game.variables[*v].owner == Owner::Env;
        let mut order: Vec<VarId> = declared.iter().copied().filter(|v| !owner(v)).collect();
        order.extend(declared.iter().copied().filter(owner));
        return vec![bits_of(game, &order)];
    }
    if game.variables.len() < 3 {
        return vec![bits_of(game, &declared)];
    }
    let mut groupings = vec![Groups::of(game, Grouping::ByName)];
    if game.variables.iter().any(|v| bits_for(v.domain) > 1) {
        groupings.push(Groups::of(game, Grouping::ByBit));
    }
    let mut orders: Vec<Vec<Bit>> = Vec::new();
    for groups in &groupings {
        // Blocks: pairs of integers compared or added with each other are interleaved bit by
        // bit (`robx@0 obsx@0 robx@1 obsx@1 …`): a comparison or sum of two n-bit numbers is
        // O(n) nodes interleaved and O(2^n) in consecutive blocks.
        let partner = match std::env::var("SPECMEND_ORDER").as_deref() {
            Ok("groups") => vec![None; groups.members.len()],
            Ok("declared") => return vec![bits_of(game, &declared)],
            _ => pair_up(game, groups),
        };
        let blocks = Blocks::of(groups, &partner);
        // The weighted orders first; the unweighted one is FORCE as published, which still
        // suits the factory files best (see the module doc).
        let whole = groups.edges(game, false);
        let split = groups.edges(game, true);
        for (edges, weighted) in [(&whole, true), (&split, true), (&whole, false)] {
            let order: Vec<Bit> = blocks
                .force_order(edges, weighted)
                .into_iter()
                .map(|unit| groups.bits[unit])
                .collect();
            if crate::game::trace() {
                let names: Vec<String> = order
                    .iter()
                    .map(|&(v, bit)| format!("{}:{bit}", game.variables[v].name))
                    .collect();
                eprintln!("candidate variable order: {}", names.join(" "));
            }
            if !orders.contains(&order) {
                orders.push(order);
            }
        }
    }
    if groupings.len() > 1 {
        // And the order the author wrote (Spectra solves in it), last.
        let written = bits_of(game, &declared);
        if !orders.contains(&written) {
            orders.push(written);
        }
    }
    orders
}

/// The bits of `variables` in that order, each variable's least significant first.
fn bits_of(game: &Game, variables: &[VarId]) -> Vec<Bit> {
    variables
        .iter()
        .flat_map(|&v| (0..bits_for(game.variables[v].domain)).map(move |bit| (v, bit)))
        .collect()
}

/// What moves as one in FORCE before pairing.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Grouping {
    /// Every bit of one variable, and the Booleans of one slugs integer (`x@0.0.5`, `x@1`,
    /// …) together.
    ByName,
    /// Every bit alone.
    ByBit,
}

/// The bits of a game ("units") and their groups, in declaration order of each group's
/// first bit.
struct Groups {
    /// Every bit of the game, in declaration order.
    bits: Vec<Bit>,
    /// `first_unit[v]`: the unit of variable `v`'s bit 0 (its bits are consecutive units).
    first_unit: Vec<usize>,
    /// The group of each unit.
    group_of: Vec<usize>,
    /// The units of each group, least significant first.
    members: Vec<Vec<usize>>,
}

impl Groups {
    fn of(game: &Game, grouping: Grouping) -> Groups {
        let mut bits = Vec::new();
        let mut first_unit = Vec::with_capacity(game.variables.len());
        let mut group_of = Vec::new();
        let mut names: HashMap<&str, usize> = HashMap::new();
        let mut members: Vec<Vec<usize>> = Vec::new();
        for (id, v) in game.variables.iter().enumerate() {
            first_unit.push(bits.len());
            let base = v.name.split('@').next().unwrap_or(&v.name);
            let named = match grouping {
                Grouping::ByName => Some(*names.entry(base).or_insert_with(|| {
                    members.push(Vec::new());
                    members.len() - 1
                })),
                Grouping::ByBit => None,
            };
            for bit in 0..bits_for(v.domain) {
                let unit = bits.len();
                bits.push((id, bit));
                let g = named.unwrap_or_else(|| {
                    members.push(Vec::new());
                    members.len() - 1
                });
                members[g].push(unit);
                group_of.push(g);
            }
        }
        Groups {
            bits,
            first_unit,
            group_of,
            members,
        }
    }

    /// The units whose value `var ∈ values` depends on: a bit matters when flipping it turns a
    /// value of the domain in the set into one of the domain outside it (values beyond the
    /// domain are don't-cares, as in slugs' domain lines).
    fn units_read(&self, game: &Game, var: VarId, values: &[u32]) -> Vec<usize> {
        let domain = game.variables[var].domain;
        let n = bits_for(domain);
        let first = self.first_unit[var];
        if domain > 4096 {
            return (first..first + n).collect();
        }
        let member = |v: u32| values.binary_search(&v).is_ok();
        (0..n)
            .filter(|&bit| {
                (0..domain).any(|v| {
                    let w = v ^ (1 << bit);
                    w < domain && member(v) != member(w)
                })
            })
            .map(|bit| first + bit)
            .collect()
    }

    /// The hyperedges over groups: one per formula, or with `split`, one per top-level
    /// conjunct of each formula.
    fn edges(&self, game: &Game, split: bool) -> Vec<Vec<usize>> {
        let mut edges = Vec::new();
        for list in formula_lists(game) {
            for f in list {
                let parts = if split { conjuncts(f) } else { vec![f.clone()] };
                for part in parts {
                    let mut groups: Vec<usize> = self
                        .support(game, &part)
                        .into_iter()
                        .map(|u| self.group_of[u])
                        .collect();
                    groups.sort_unstable();
                    groups.dedup();
                    if groups.len() > 1 {
                        edges.push(groups);
                    }
                }
            }
        }
        edges
    }

    /// The units a formula reads (iterative walk over the DAG).
    fn support(&self, game: &Game, root: &F) -> HashSet<usize> {
        let mut seen: HashSet<*const Formula> = HashSet::new();
        let mut out = HashSet::new();
        let mut stack = vec![root];
        while let Some(f) = stack.pop() {
            if !seen.insert(F::as_ptr(f)) {
                continue;
            }
            match &**f {
                Formula::Const(_) => {}
                Formula::In { var, values, .. } => {
                    out.extend(self.units_read(game, *var, values));
                }
                Formula::Not(a) => stack.push(a),
                Formula::And(a, b)
                | Formula::Or(a, b)
                | Formula::Xor(a, b)
                | Formula::Iff(a, b) => {
                    stack.push(a);
                    stack.push(b);
                }
            }
        }
        out
    }
}

/// Groups with their interleaved partners merged: the units FORCE moves.
struct Blocks {
    block_of: Vec<usize>,
    /// The units of each block, in order.
    units: Vec<Vec<usize>>,
}

impl Blocks {
    fn of(groups: &Groups, partner: &[Option<usize>]) -> Blocks {
        let members = &groups.members;
        let mut block_of = vec![usize::MAX; members.len()];
        let mut units: Vec<Vec<usize>> = Vec::new();
        for g in 0..members.len() {
            if block_of[g] != usize::MAX {
                continue;
            }
            let block = match partner[g] {
                Some(h) => {
                    block_of[h] = units.len();
                    interleave(&members[g], &members[h])
                }
                None => members[g].clone(),
            };
            block_of[g] = units.len();
            units.push(block);
        }
        Blocks { block_of, units }
    }

    /// FORCE over the blocks with `edges` (over groups), flattened to units.
    fn force_order(&self, edges: &[Vec<usize>], weighted: bool) -> Vec<usize> {
        let block_edges: Vec<Vec<usize>> = edges
            .iter()
            .map(|e| {
                let mut b: Vec<usize> = e.iter().map(|&g| self.block_of[g]).collect();
                b.sort_unstable();
                b.dedup();
                b
            })
            .filter(|b| b.len() > 1)
            .collect();
        force(self.units.len(), &block_edges, weighted)
            .into_iter()
            .flat_map(|b| self.units[b].clone())
            .collect()
    }
}

/// `a@0 b@0 a@1 b@1 …`, the longer one's extra bits last.
fn interleave(a: &[usize], b: &[usize]) -> Vec<usize> {
    let mut out = Vec::with_capacity(a.len() + b.len());
    for i in 0..a.len().max(b.len()) {
        out.extend(a.get(i));
        out.extend(b.get(i));
    }
    out
}

/// What a subformula mentions, up to two groups.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Reach {
    None,
    One(usize),
    Two(usize, usize),
    Many,
}

impl Reach {
    fn join(self, other: Reach) -> Reach {
        let mut groups = Vec::with_capacity(4);
        for r in [self, other] {
            match r {
                Reach::None => {}
                Reach::One(a) => groups.push(a),
                Reach::Two(a, b) => groups.extend([a, b]),
                Reach::Many => return Reach::Many,
            }
        }
        groups.sort_unstable();
        groups.dedup();
        match groups[..] {
            [] => Reach::None,
            [a] => Reach::One(a),
            [a, b] => Reach::Two(a, b),
            _ => Reach::Many,
        }
    }
}

/// Pairs of multi-bit groups to interleave: the number of formula nodes whose support is
/// exactly the two groups is their affinity; a greedy maximum-weight matching over groups
/// of similar width picks the pairs.
fn pair_up(game: &Game, groups: &Groups) -> Vec<Option<usize>> {
    let members = &groups.members;
    let mut reach: HashMap<*const Formula, Reach> = HashMap::new();
    let mut affinity: HashMap<(usize, usize), usize> = HashMap::new();
    for list in formula_lists(game) {
        for root in list.iter() {
            // Post-order without recursion.
            let mut stack: Vec<(&F, bool)> = vec![(root, false)];
            while let Some((f, expanded)) = stack.pop() {
                let key = F::as_ptr(f);
                if reach.contains_key(&key) {
                    continue;
                }
                let children: Vec<&F> = match &**f {
                    Formula::Const(_) | Formula::In { .. } => vec![],
                    Formula::Not(a) => vec![a],
                    Formula::And(a, b)
                    | Formula::Or(a, b)
                    | Formula::Xor(a, b)
                    | Formula::Iff(a, b) => vec![a, b],
                };
                if !expanded && children.iter().any(|c| !reach.contains_key(&F::as_ptr(c))) {
                    stack.push((f, true));
                    for c in children {
                        stack.push((c, false));
                    }
                    continue;
                }
                let r = match &**f {
                    Formula::Const(_) => Reach::None,
                    // Primed occurrences count as a group of their own, so only comparisons
                    // between current values (`robx < obsx`) pair two groups; relations with
                    // next values (`y' = y + x'`) are left to FORCE.
                    Formula::In {
                        var,
                        values,
                        primed,
                    } => groups.units_read(game, *var, values).into_iter().fold(
                        Reach::None,
                        |acc, u| {
                            acc.join(Reach::One(2 * groups.group_of[u] + usize::from(*primed)))
                        },
                    ),
                    _ => children
                        .iter()
                        .fold(Reach::None, |acc, c| acc.join(reach[&F::as_ptr(c)])),
                };
                // Only entangled pairs count: a node over two groups with a child that is
                // itself over both (a bit-level comparison), not `arm1=0 & arm1op=0`.
                let entangled = children
                    .iter()
                    .any(|c| matches!(reach[&F::as_ptr(c)], Reach::Two(..)));
                if let (Reach::Two(a, b), true) = (r, entangled)
                    && a % 2 == 0
                    && b % 2 == 0
                {
                    *affinity.entry((a / 2, b / 2)).or_default() += 1;
                }
                reach.insert(key, r);
            }
        }
    }
    let mut pairs: Vec<((usize, usize), usize)> = affinity
        .into_iter()
        .filter(|&((a, b), _)| {
            let (na, nb) = (members[a].len(), members[b].len());
            na > 1 && na == nb
        })
        .collect();
    pairs.sort_by(|x, y| y.1.cmp(&x.1).then(x.0.cmp(&y.0)));
    let mut partner = vec![None; members.len()];
    for ((a, b), _) in pairs {
        if partner[a].is_none() && partner[b].is_none() {
            partner[a] = Some(b);
            partner[b] = Some(a);
        }
    }
    partner
}

/// Every formula list of the game.
fn formula_lists(game: &Game) -> [&Vec<F>; 6] {
    [
        &game.env_init,
        &game.sys_init,
        &game.env_safety,
        &game.sys_safety,
        &game.env_liveness,
        &game.sys_liveness,
    ]
}

/// The top-level conjuncts of a formula: `a & (b & c)` is three constraints, each its own
/// hyperedge (a line of slugs often joins unrelated constraints with `&`). Each shared node
/// is visited once (a slugs `$` buffer may refer to its own entries again and again, so the
/// formula as a tree can be exponentially larger than its graph), and a conjunct met twice is
/// one constraint.
fn conjuncts(root: &F) -> Vec<F> {
    let mut seen: HashSet<*const Formula> = HashSet::new();
    let mut out = Vec::new();
    let mut stack = vec![root.clone()];
    while let Some(f) = stack.pop() {
        if !seen.insert(F::as_ptr(&f)) {
            continue;
        }
        match &*f {
            Formula::And(a, b) => {
                stack.push(b.clone());
                stack.push(a.clone());
            }
            _ => out.push(f),
        }
    }
    out
}

/// FORCE on `n` groups: returns the groups in their new order, the best (least total
/// weighted span) of up to 50 rounds, starting from the identity. Each group moves to the
/// weighted mean of its edges' centres; unweighted, every edge weighs 1.
fn force(n: usize, edges: &[Vec<usize>], weighted: bool) -> Vec<usize> {
    // Every edge has at least two groups (single-group formulas are no edge).
    let weight: Vec<f64> = edges
        .iter()
        .map(|e| {
            if weighted {
                1.0 / (e.len() - 1) as f64
            } else {
                1.0
            }
        })
        .collect();
    let span = |pos: &[f64]| -> f64 {
        edges
            .iter()
            .zip(&weight)
            .map(|(e, w)| {
                let (lo, hi) = e.iter().fold((f64::MAX, f64::MIN), |(lo, hi), &g| {
                    (lo.min(pos[g]), hi.max(pos[g]))
                });
                w * (hi - lo)
            })
            .sum()
    };
    let mut order: Vec<usize> = (0..n).collect();
    let mut pos: Vec<f64> = (0..n).map(|i| i as f64).collect();
    let mut best = (span(&pos), order.clone());
    let mut incident: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (k, e) in edges.iter().enumerate() {
        for &g in e {
            incident[g].push(k);
        }
    }
    let mut stale = 0;
    for _ in 0..50 {
        let cog: Vec<f64> = edges
            .iter()
            .map(|e| e.iter().map(|&g| pos[g]).sum::<f64>() / e.len() as f64)
            .collect();
        let target: Vec<f64> = (0..n)
            .map(|g| {
                if incident[g].is_empty() {
                    pos[g]
                } else {
                    let pull: f64 = incident[g].iter().map(|&k| weight[k] * cog[k]).sum();
                    pull / incident[g].iter().map(|&k| weight[k]).sum::<f64>()
                }
            })
            .collect();
        order.sort_by(|&a, &b| {
            target[a]
                .total_cmp(&target[b])
                .then(pos[a].total_cmp(&pos[b]))
        });
        for (rank, &g) in order.iter().enumerate() {
            pos[g] = rank as f64;
        }
        let cost = span(&pos);
        if cost < best.0 - 1e-9 {
            best = (cost, order.clone());
            stale = 0;
        } else {
            stale += 1;
            if stale >= 3 {
                break;
            }
        }
    }
    best.1
}
