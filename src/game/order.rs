//! A static variable order for games without a robot (slugs files), where the declaration
//! order often puts related variables far apart (inputs first, then outputs).
//!
//! biodivine-lib-bdd has no dynamic reordering (slugs relies on CUDD's sifting), so the order
//! is chosen once, before any BDD is built, with the FORCE heuristic (Aloul, Markov, Sakallah,
//! "FORCE: a fast and easy-to-implement variable-ordering heuristic", GLSVLSI 2003): each
//! formula is a hyperedge over the variable groups it mentions; groups move to the mean centre
//! of their hyperedges until the total span stops shrinking. A group is one slugs integer
//! (the bits `x@0.0.5`, `x@1`, … stay together, least significant first) or one Boolean.

use crate::logic::{F, Formula, Game, VarId};
use std::collections::{HashMap, HashSet};

/// The game variables in the order their bits should be allocated.
pub fn variable_order(game: &Game) -> Vec<VarId> {
    let declared: Vec<VarId> = (0..game.variables.len()).collect();
    if game.motion.is_some() || game.variables.len() < 3 {
        return declared;
    }
    // Groups in declaration order of their first bit.
    let mut group_of = Vec::with_capacity(game.variables.len());
    let mut names: HashMap<&str, usize> = HashMap::new();
    let mut members: Vec<Vec<VarId>> = Vec::new();
    for (id, v) in game.variables.iter().enumerate() {
        let base = v.name.split('@').next().unwrap_or(&v.name);
        let g = *names.entry(base).or_insert_with(|| {
            members.push(Vec::new());
            members.len() - 1
        });
        members[g].push(id);
        group_of.push(g);
    }
    let lists = [
        &game.env_init,
        &game.sys_init,
        &game.env_safety,
        &game.sys_safety,
        &game.env_liveness,
        &game.sys_liveness,
    ];
    let mut edges: Vec<Vec<usize>> = Vec::new();
    for list in lists {
        for f in list {
            let mut groups: Vec<usize> = support(f).into_iter().map(|v| group_of[v]).collect();
            groups.sort_unstable();
            groups.dedup();
            if groups.len() > 1 {
                edges.push(groups);
            }
        }
    }
    let order = force(members.len(), &edges);
    order.into_iter().flat_map(|g| members[g].clone()).collect()
}

/// The variables a formula mentions (iterative walk over the DAG).
fn support(root: &F) -> HashSet<VarId> {
    let mut seen: HashSet<*const Formula> = HashSet::new();
    let mut out = HashSet::new();
    let mut stack = vec![root];
    while let Some(f) = stack.pop() {
        if !seen.insert(F::as_ptr(f)) {
            continue;
        }
        match &**f {
            Formula::Const(_) => {}
            Formula::In { var, .. } => {
                out.insert(*var);
            }
            Formula::Not(a) => stack.push(a),
            Formula::And(a, b) | Formula::Or(a, b) | Formula::Xor(a, b) | Formula::Iff(a, b) => {
                stack.push(a);
                stack.push(b);
            }
        }
    }
    out
}

/// FORCE on `n` groups: returns the groups in their new order, the best (least total span)
/// of up to 50 rounds, starting from the identity.
fn force(n: usize, edges: &[Vec<usize>]) -> Vec<usize> {
    let span = |pos: &[f64]| -> f64 {
        edges
            .iter()
            .map(|e| {
                let (lo, hi) = e.iter().fold((f64::MAX, f64::MIN), |(lo, hi), &g| {
                    (lo.min(pos[g]), hi.max(pos[g]))
                });
                hi - lo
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
                    incident[g].iter().map(|&k| cog[k]).sum::<f64>() / incident[g].len() as f64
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
