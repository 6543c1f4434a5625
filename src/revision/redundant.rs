//! Revisions another one covers: in one section, a formula implied by another (over the
//! game's positions) adds nothing once both are in, so only the covering one is kept.
//! `x1 -> !sen'` covers `x1 & W -> !sen'`; `near(door, 1.38) -> door_open'` covers
//! `near(door, 0.88) -> door_open'`; for liveness, `GF a` covers `GF b` when `a` implies `b`.
//!
//! Implication is decided with BDDs over the game's variables (current and next positions
//! inside their domains), never by the formulas' text. Dropping a covered formula leaves the
//! conjunction of the section, and so the game and every verdict, unchanged.

use super::Revision;
use super::judge;
use crate::game::SymbolicGame;
use crate::game::formula::FormulaCompiler;
use crate::load::Loaded;

/// A kept revision and the ones it covers (in their order).
#[derive(Clone, Debug, PartialEq)]
pub struct Covering {
    pub revision: Revision,
    pub covers: Vec<Revision>,
}

impl Covering {
    /// The kept revision, its comment saying which formulas it covers (they are left out).
    pub fn annotated(self) -> Revision {
        let mut revision = self.revision;
        if !self.covers.is_empty() {
            let names: Vec<String> = self
                .covers
                .iter()
                .map(|r| format!("`{}`", r.formula))
                .collect();
            revision.comment.push_str(&format!(
                "\nIt covers {} (implied by it, so left out).",
                crate::explain::list(&names, "and")
            ));
        }
        revision
    }
}

/// `revisions` without the covered ones, each kept revision with what it covers. A revision
/// is covered when another of the same section implies it and is strictly stronger, or is
/// equivalent and comes first. The order of the kept ones is kept. Cost: one BDD per formula
/// and one conjunction per ordered pair of one section.
///
/// # Errors
/// The node budget, cancellation, or (a bug) a formula that does not parse over `loaded`'s
/// names.
pub fn covering(
    loaded: &Loaded,
    game: &SymbolicGame,
    revisions: &[Revision],
) -> Result<Vec<Covering>, crate::Error> {
    let ops = &game.ops;
    let mut fc = FormulaCompiler::new(&game.enc, ops.clone());
    let domain = ops.and(&game.valid, &game.enc.prime(&game.valid))?;
    let mut bdds = Vec::with_capacity(revisions.len());
    for r in revisions {
        let f = judge::lowered(loaded, r)?;
        bdds.push(ops.and(&fc.compile(&f)?, &domain)?);
    }
    let n = revisions.len();
    // implies[i][j]: revision i implies revision j (same section only).
    let mut implies = vec![vec![false; n]; n];
    for i in 0..n {
        for j in 0..n {
            if i != j && revisions[i].kind == revisions[j].kind {
                implies[i][j] = ops.and_not(&bdds[i], &bdds[j])?.is_false();
            }
        }
    }
    // j covers i: j implies i, and i does not imply j or j comes first.
    let covers = |j: usize, i: usize| implies[j][i] && (!implies[i][j] || j < i);
    // The first revision that covers i and is not covered itself (the order is strict and
    // finite, so one exists whenever i is covered at all).
    let owner: Vec<Option<usize>> = (0..n)
        .map(|i| (0..n).find(|&j| covers(j, i) && !(0..n).any(|k| covers(k, j))))
        .collect();
    let out = (0..n)
        .filter(|&i| owner[i].is_none())
        .map(|i| Covering {
            revision: revisions[i].clone(),
            covers: (0..n)
                .filter(|&k| owner[k] == Some(i))
                .map(|k| revisions[k].clone())
                .collect(),
        })
        .collect();
    Ok(out)
}

/// The revisions of `targets` that some revision of `by` of the same section implies (and
/// that are not in `by` themselves), in their order.
///
/// # Errors
/// As [`covering`].
pub fn covered_by(
    loaded: &Loaded,
    game: &SymbolicGame,
    by: &[Revision],
    targets: &[Revision],
) -> Result<Vec<Revision>, crate::Error> {
    let ops = &game.ops;
    let mut fc = FormulaCompiler::new(&game.enc, ops.clone());
    let domain = ops.and(&game.valid, &game.enc.prime(&game.valid))?;
    let mut compile = |r: &Revision| -> Result<_, crate::Error> {
        let f = judge::lowered(loaded, r)?;
        Ok(ops.and(&fc.compile(&f)?, &domain)?)
    };
    let strong: Vec<_> = by
        .iter()
        .map(|r| Ok((r.kind, compile(r)?)))
        .collect::<Result<_, crate::Error>>()?;
    let mut out = Vec::new();
    for t in targets {
        if by
            .iter()
            .any(|r| r.kind == t.kind && r.formula == t.formula)
        {
            continue;
        }
        let weak = compile(t)?;
        for (kind, b) in &strong {
            if *kind == t.kind && ops.and_not(b, &weak)?.is_false() {
                out.push(t.clone());
                break;
            }
        }
    }
    Ok(out)
}

/// The kept revisions of [`covering`], without what they cover.
///
/// # Errors
/// As [`covering`].
pub fn without_covered(
    loaded: &Loaded,
    game: &SymbolicGame,
    revisions: &[Revision],
) -> Result<Vec<Revision>, crate::Error> {
    Ok(covering(loaded, game, revisions)?
        .into_iter()
        .map(|c| c.revision)
        .collect())
}
