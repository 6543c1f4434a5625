//! The abstraction `δa(y, u', y')` and `avail(y, u')` as BDDs, from either form of
//! [`MoveTable`], and the built-in progress assumption of docs/SEMANTICS.md §5.
//!
//! Explicit tables become BDDs straight from their sorted rows. Factored tables (continuous
//! models, Definition 2 of the paper) are built per coordinate: one relation
//! `R_f(u', internal, f, f')` per field, from rows of `commands × internal valuations ×
//! field values`, and `δa = ∧_f R_f`, masked by availability. Because the internal fields
//! (θ, or the velocities) sit in the low bits and come first in the order, each `R_f` is small
//! and the conjunction never builds per-cell boxes.

use crate::game::GameError;
use crate::game::encoding::Encoding;
use crate::game::ops::Ops;
use crate::ir::logic::{Factored, Motion, MoveTable};
use biodivine_lib_bdd::{Bdd, BddVariable};

/// `δa(y, u', y')` (masked by availability) and `avail(y, u')` of `motion`.
///
/// # Errors
/// The node budget.
pub fn relation(enc: &Encoding, ops: &Ops, motion: &Motion) -> Result<(Bdd, Bdd), GameError> {
    match &motion.moves {
        MoveTable::Explicit(entries) => Ok(explicit(enc, motion, entries)),
        MoveTable::Factored(f) => factored(enc, ops, motion, f),
    }
}

fn explicit(enc: &Encoding, motion: &Motion, entries: &[(u32, u32, Vec<u32>)]) -> (Bdd, Bdd) {
    let u = &enc.vars[motion.command];
    let y = &enc.vars[motion.cell];
    let mut delta_vars: Vec<BddVariable> = y.current.clone();
    delta_vars.extend(&u.next);
    delta_vars.extend(&y.next);
    let avail_vars: Vec<BddVariable> = delta_vars[..y.current.len() + u.next.len()].to_vec();
    if delta_vars.len() <= 128 {
        // Packed rows: bit `i` is column `i` of `delta_vars` (cell, then command, then
        // successor), one machine word per row.
        let (cell_bits, command_bits) = (y.current.len(), u.next.len());
        let mut delta_rows = Vec::new();
        let mut avail_rows = Vec::with_capacity(entries.len());
        for (cell, command, successors) in entries {
            let prefix = u128::from(*cell) | u128::from(*command) << cell_bits;
            avail_rows.push(prefix);
            delta_rows.extend(
                successors
                    .iter()
                    .map(|&s| prefix | u128::from(s) << (cell_bits + command_bits)),
            );
        }
        return (
            enc.packed_rows_to_bdd(&delta_vars, delta_rows),
            enc.packed_rows_to_bdd(&avail_vars, avail_rows),
        );
    }
    let mut delta_rows = Vec::new();
    let mut avail_rows = Vec::new();
    for (cell, command, successors) in entries {
        let mut prefix: Vec<bool> = bits(*cell, y.current.len());
        prefix.extend(bits(*command, u.next.len()));
        avail_rows.push(prefix.clone());
        for s in successors {
            let mut row = prefix.clone();
            row.extend(bits(*s, y.next.len()));
            delta_rows.push(row);
        }
    }
    (
        enc.rows_to_bdd(&delta_vars, delta_rows),
        enc.rows_to_bdd(&avail_vars, avail_rows),
    )
}

/// The factored construction (see the module docs). A command is available at a cell when
/// the cell is free, no field's successor interval leaves its grid, and every successor is
/// free: `avail = free(y) ∧ ¬blocked ∧ ¬∃y'. δ_raw ∧ ¬free(y')`.
fn factored(
    enc: &Encoding,
    ops: &Ops,
    motion: &Motion,
    f: &Factored,
) -> Result<(Bdd, Bdd), GameError> {
    let u = &enc.vars[motion.command];
    let y = &enc.vars[motion.cell];
    let internal_bits = f.internal_bits as usize;
    let internal_current = &y.current[..internal_bits];
    let internal_count = 1u32 << f.internal_bits;
    let mut delta = enc.set.mk_true();
    let mut blocked = enc.set.mk_false();
    for (index, field) in f.fields.iter().enumerate() {
        let shift = field.shift as usize;
        let width = field.width as usize;
        let field_current = &y.current[shift..shift + width];
        let field_next = &y.next[shift..shift + width];
        let mut vars: Vec<BddVariable> = u.next.clone();
        vars.extend(internal_current);
        if field.translational {
            vars.extend(field_current);
        }
        vars.extend(field_next);
        let mut rows = Vec::new();
        let mut blocked_rows = Vec::new();
        for command in 0..f.commands {
            for internal in 0..internal_count {
                let Some(ranges) = f
                    .ranges
                    .get(((command as usize) << internal_bits) | internal as usize)
                else {
                    continue;
                };
                let Some(&(lo, hi)) = ranges.get(index) else {
                    continue;
                };
                let mut prefix = bits(command, u.next.len());
                prefix.extend(bits(internal, internal_bits));
                let currents: Vec<Option<u32>> = if field.translational {
                    (0..field.size).map(Some).collect()
                } else {
                    vec![None]
                };
                for current in currents {
                    let mut row_prefix = prefix.clone();
                    if let Some(c) = current {
                        row_prefix.extend(bits(c, width));
                    }
                    let base = i64::from(current.unwrap_or(0));
                    let size = i64::from(field.size);
                    let mut leaves = false;
                    let mut values = Vec::new();
                    for offset in lo..=hi {
                        let mut v = base + i64::from(offset);
                        if field.cyclic {
                            v = v.rem_euclid(size);
                        } else if v < 0 || v >= size {
                            leaves = true;
                            continue;
                        }
                        values.push(u32::try_from(v).unwrap_or(u32::MAX));
                    }
                    if leaves {
                        blocked_rows.push(row_prefix.clone());
                    }
                    for v in values {
                        let mut row = row_prefix.clone();
                        row.extend(bits(v, width));
                        rows.push(row);
                    }
                }
            }
        }
        let relation = enc.rows_to_bdd(&vars, rows);
        delta = ops.and(&delta, &relation)?;
        let blocked_vars = &vars[..vars.len() - width];
        blocked = ops.or(&blocked, &enc.rows_to_bdd(blocked_vars, blocked_rows))?;
    }
    let free = enc.value_set(&y.current, &f.free);
    let free_next = enc.prime(&free);
    let leaves_free = ops.and_exists(&delta, &free_next.not(), &y.next)?;
    let has_successor = ops.exists(&delta, &y.next)?;
    let avail = ops.and(
        &ops.and_not(&ops.and_not(&free, &blocked)?, &leaves_free)?,
        &has_successor,
    )?;
    let delta = ops.and(&delta, &avail)?;
    Ok((delta, avail))
}

/// The progress assumption `GF( δa(y,u') ⊆ {y} ∨ y' ≠ y )` of docs/SEMANTICS.md §5, as a
/// transition goal over `(y, u', y')`.
///
/// # Errors
/// The node budget.
pub fn progress(
    enc: &Encoding,
    ops: &Ops,
    motion: &Motion,
    delta: &Bdd,
    avail: &Bdd,
) -> Result<Bdd, GameError> {
    let y = &enc.vars[motion.cell];
    let mut same = enc.set.mk_true();
    for (&c, &n) in y.current.iter().zip(&y.next) {
        same = ops.and(&same, &enc.set.mk_var(c).iff(&enc.set.mk_var(n)))?;
    }
    let stays_only = ops.and(avail, &ops.imp_for_all(delta, &same, &y.next)?)?;
    ops.or(&stays_only, &same.not())
}

/// The `width` low bits of `value`, least significant first.
fn bits(value: u32, width: usize) -> Vec<bool> {
    (0..width).map(|b| (value >> b) & 1 == 1).collect()
}
