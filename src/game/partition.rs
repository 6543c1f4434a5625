//! Partitioned safety relations with early quantification, for games whose safety is a long
//! conjunction (slugs files: one conjunct per line).
//!
//! `∃V. T ∧ R_1 ∧ … ∧ R_m` is computed as a chain of relational products that quantifies each
//! variable of `V` right after the last part that mentions it (the classic image computation
//! of Burch, Clarke and Long), so the monolithic `∧ R_k` is never built: for slugs' factory
//! files it has millions of nodes while every intermediate of the chain stays small. The
//! universal form `∀V. (∧R_k) → T` is `¬∃V. (∧R_k) ∧ ¬T`.

use crate::game::GameError;
use crate::game::ops::Ops;
use biodivine_lib_bdd::{Bdd, BddVariable};
use std::collections::HashSet;

/// Largest BDD a cluster of parts may grow to before a new cluster starts.
const CLUSTER_NODES: usize = 50_000;

/// Parts conjoined in order into clusters of at most [`CLUSTER_NODES`] nodes: each part
/// joins the last cluster unless that outgrows the bound, when it starts the next one.
///
/// A left fold reads the growing cluster again at every part (316 GenBuf lines, 0.16–0.55 s
/// per candidate order), so the parts go in by runs of [`RUN`], each conjoined on its own
/// first: a run that fits joins in one step, one that does not goes in part by part. A
/// conjunction is one BDD whatever the order it is built in, so the clusters are the fold's
/// unless a run fits where one of its prefixes would not.
fn cluster(parts: Vec<Bdd>, ops: &Ops) -> Vec<Bdd> {
    let small = Ops {
        budget: CLUSTER_NODES.min(ops.budget),
        ..ops.clone()
    };
    let parts: Vec<Bdd> = parts.into_iter().filter(|p| !p.is_true()).collect();
    let mut clusters: Vec<Bdd> = Vec::new();
    for run in parts.chunks(RUN) {
        if let Some(last) = clusters.last_mut()
            && let Some(merged) = conjoin(run, &small).and_then(|r| small.and(last, &r).ok())
        {
            *last = merged;
            continue;
        }
        for part in run {
            if let Some(last) = clusters.last_mut()
                && let Ok(merged) = small.and(last, part)
            {
                *last = merged;
                continue;
            }
            clusters.push(part.clone());
        }
    }
    clusters
}

/// Parts taken together by [`cluster`].
const RUN: usize = 16;

/// `∧ run` under `small`'s budget, or `None`.
fn conjoin(run: &[Bdd], small: &Ops) -> Option<Bdd> {
    let (first, rest) = run.split_first()?;
    rest.iter()
        .try_fold(first.clone(), |acc, part| small.and(&acc, part).ok())
}

/// A conjunction kept as clustered parts, with the schedule for quantifying one variable set.
#[derive(Clone)]
pub struct Partitioned {
    parts: Vec<Bdd>,
    /// Variables quantified before any part (they occur in no part).
    first: Vec<BddVariable>,
    /// `after[k]`: variables quantified with part `k` (no later part mentions them).
    after: Vec<Vec<BddVariable>>,
}

impl Partitioned {
    /// Clusters `parts` (in order) and schedules the quantification of `vars`.
    ///
    /// # Errors
    /// The node budget.
    pub fn new(parts: Vec<Bdd>, vars: &[BddVariable], ops: &Ops) -> Result<Self, GameError> {
        let clusters = cluster(parts, ops);
        let supports: Vec<HashSet<BddVariable>> = clusters.iter().map(Bdd::support_set).collect();
        let mut first = Vec::new();
        let mut after = vec![Vec::new(); clusters.len()];
        for &v in vars {
            match (0..clusters.len())
                .rev()
                .find(|&k| supports[k].contains(&v))
            {
                Some(k) => after[k].push(v),
                None => first.push(v),
            }
        }
        Ok(Self {
            parts: clusters,
            first,
            after,
        })
    }

    /// `∃vars. start ∧ ∧_k parts_k`.
    ///
    /// # Errors
    /// The node budget.
    pub fn and_exists(&self, start: &Bdd, ops: &Ops) -> Result<Bdd, GameError> {
        let mut acc = if self.first.is_empty() {
            start.clone()
        } else {
            ops.exists(start, &self.first)?
        };
        for (part, vars) in self.parts.iter().zip(&self.after) {
            if acc.is_false() {
                return Ok(acc);
            }
            acc = ops.and_exists(&acc, part, vars)?;
        }
        Ok(acc)
    }

    /// `∀vars. (∧_k parts_k) → target`.
    ///
    /// # Errors
    /// The node budget.
    pub fn imp_for_all(&self, target: &Bdd, ops: &Ops) -> Result<Bdd, GameError> {
        Ok(self.and_exists(&target.not(), ops)?.not())
    }

    /// The monolithic conjunction (for the few places that need it, e.g. extraction).
    ///
    /// # Errors
    /// The node budget.
    pub fn conjunction(&self, ops: &Ops, one: Bdd) -> Result<Bdd, GameError> {
        ops.and_all(self.parts.clone(), one)
    }

    /// The clusters, in order.
    pub fn parts(&self) -> &[Bdd] {
        &self.parts
    }

    pub fn nodes(&self) -> usize {
        self.parts.iter().map(Bdd::size).sum()
    }
}
