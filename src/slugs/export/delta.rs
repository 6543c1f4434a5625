//! The abstraction `δa(y, u', y')` of a game as the DDDMP BDD the paper's fork loads, over
//! its BDD ids (`src/slugs/motion.rs`, point 2): with `n` state and `m` command bits, id
//! `k < n` is state bit `n−1−k`, id `n+j` is next command bit `m−1−j`, id `n+m+k` is next
//! state bit `n−1−k`.
//!
//! The file's variable order (its `.permids`) is not the ids': it is the engine's order for
//! a robot game, the command's bits least significant first, then each cell bit followed by
//! its next copy. `Dddmp_cuddBddLoad` rebuilds every node with `Cudd_bddIte` in the loading
//! manager's own order, so the order of the file only decides its size: in the ids' order
//! (all current bits, then all next bits) `δa` has a node per cell and command, millions for
//! the unicycle; interleaved it has a few thousand, as in the engine.
//!
//! An explicit move table becomes rows directly. A factored one (continuous models) is built
//! as the engine's `game/motion.rs` builds it, one relation per coordinate from rows, and
//! masked by availability, here the explicit list of available `(cell, command)` pairs that
//! [`MoveTable::at`] gives: `δa = avail(y, u') ∧ ∧_f R_f`. For an available pair the
//! product of the coordinates' successor sets is [`MoveTable::successors`] by definition.

use crate::ir::logic::{Factored, Motion, MoveTable};
use crate::slugs::dddmp::{Builder, DddmpBdd, Ref};

/// One column of a row: a bit of the next command, of the cell, or of the next cell.
#[derive(Clone, Copy)]
enum Bit {
    Command(usize),
    Cell(usize),
    Next(usize),
}

/// The fork's ids and the file's levels for `n` state and `m` command bits.
pub(super) struct Layout {
    n: usize,
    m: usize,
}

impl Layout {
    pub(super) fn new(n: usize, m: usize) -> Self {
        Self { n, m }
    }

    fn level(&self, bit: Bit) -> usize {
        match bit {
            Bit::Command(j) => j,
            Bit::Cell(i) => self.m + 2 * i,
            Bit::Next(i) => self.m + 2 * i + 1,
        }
    }

    fn id(&self, bit: Bit) -> usize {
        let (n, m) = (self.n, self.m);
        match bit {
            Bit::Cell(i) => n - 1 - i,
            Bit::Command(j) => n + m - 1 - j,
            Bit::Next(i) => n + m + n - 1 - i,
        }
    }

    /// `order[level]` = the fork id tested at that level.
    fn order(&self) -> Vec<usize> {
        let mut bits: Vec<Bit> = (0..self.m).map(Bit::Command).collect();
        for i in 0..self.n {
            bits.push(Bit::Cell(i));
            bits.push(Bit::Next(i));
        }
        bits.iter().map(|&b| self.id(b)).collect()
    }
}

/// Columns sorted by level, and the rows' keys packed in that order.
struct Columns<'a> {
    layout: &'a Layout,
    bits: Vec<Bit>,
}

impl<'a> Columns<'a> {
    fn new(layout: &'a Layout, mut bits: Vec<Bit>) -> Self {
        bits.sort_by_key(|&b| layout.level(b));
        Self { layout, bits }
    }

    fn levels(&self) -> Vec<usize> {
        self.bits.iter().map(|&b| self.layout.level(b)).collect()
    }

    /// The key of the row `(command, cell, next)` (each column reads its bit).
    fn key(&self, command: u32, cell: u32, next: u32) -> u64 {
        self.bits.iter().fold(0u64, |key, &b| {
            let value = match b {
                Bit::Command(j) => command >> j,
                Bit::Cell(i) => cell >> i,
                Bit::Next(i) => next >> i,
            };
            key << 1 | u64::from(value & 1)
        })
    }
}

/// `δa` of `motion` with `n` state and `m` command bits, as a DDDMP BDD over the fork's
/// `2n + m` ids, and its node count.
///
/// # Errors
/// More than 64 bits in one row (`2n + m` for an explicit table).
pub(super) fn abstraction(
    motion: &Motion,
    n: usize,
    m: usize,
) -> Result<(DddmpBdd, usize), String> {
    let layout = Layout::new(n, m);
    let mut b = Builder::new(layout.order());
    let root = match &motion.moves {
        MoveTable::Explicit(entries) => {
            if 2 * n + m > 64 {
                return Err(format!(
                    "the abstraction has {} bits per transition; the exporter takes at most 64",
                    2 * n + m
                ));
            }
            let mut bits: Vec<Bit> = (0..m).map(Bit::Command).collect();
            bits.extend((0..n).map(Bit::Cell));
            bits.extend((0..n).map(Bit::Next));
            let columns = Columns::new(&layout, bits);
            let mut keys: Vec<u64> = entries
                .iter()
                .flat_map(|(cell, command, next)| {
                    next.iter().map(|&s| columns.key(*command, *cell, s))
                })
                .collect();
            b.rows(&columns.levels(), &mut keys)
        }
        MoveTable::Factored(f) => {
            let widest = f.fields.iter().map(|x| x.width as usize).max().unwrap_or(0);
            let row = m + (f.internal_bits as usize) + 2 * widest;
            if m + n > 64 || row > 64 {
                return Err(format!(
                    "the abstraction's rows have up to {} bits; the exporter takes at most 64",
                    row.max(m + n)
                ));
            }
            factored(&mut b, &layout, motion, f)
        }
    };
    Ok((b.finish(root, 2 * n + m), b.size(root)))
}

/// `avail ∧ ∧_f R_f` (module docs); the caller checked that every row fits in 64 bits.
fn factored(b: &mut Builder, layout: &Layout, motion: &Motion, f: &Factored) -> Ref {
    let (n, m) = (layout.n, layout.m);
    let avail_columns = Columns::new(
        layout,
        (0..m)
            .map(Bit::Command)
            .chain((0..n).map(Bit::Cell))
            .collect(),
    );
    let mut keys: Vec<u64> = motion
        .free_cells
        .iter()
        .flat_map(|&cell| {
            motion
                .moves
                .at(cell)
                .into_iter()
                .map(move |(command, _)| (cell, command))
        })
        .map(|(cell, command)| avail_columns.key(command, cell, 0))
        .collect();
    let mut delta = b.rows(&avail_columns.levels(), &mut keys);
    let internal_bits = f.internal_bits as usize;
    for (index, field) in f.fields.iter().enumerate() {
        let (shift, width) = (field.shift as usize, field.width as usize);
        let mut bits: Vec<Bit> = (0..m).map(Bit::Command).collect();
        bits.extend((0..internal_bits).map(Bit::Cell));
        if field.translational {
            bits.extend((shift..shift + width).map(Bit::Cell));
        }
        bits.extend((shift..shift + width).map(Bit::Next));
        let columns = Columns::new(layout, bits);
        let mut keys = Vec::new();
        for command in 0..f.commands {
            for internal in 0..1u32 << internal_bits {
                let index_of = ((command as usize) << internal_bits) | internal as usize;
                let Some(&(lo, hi)) = f.ranges.get(index_of).and_then(|r| r.get(index)) else {
                    continue;
                };
                let currents: Vec<u32> = if field.translational {
                    (0..field.size).collect()
                } else {
                    vec![0]
                };
                for current in currents {
                    let size = i64::from(field.size);
                    // Translational fields move by an offset, internal ones are absolute.
                    let base = if field.translational {
                        i64::from(current)
                    } else {
                        0
                    };
                    for offset in lo..=hi {
                        let mut v = base + i64::from(offset);
                        if field.cyclic {
                            v = v.rem_euclid(size);
                        } else if v < 0 || v >= size {
                            continue;
                        }
                        let v = u32::try_from(v).unwrap_or(0);
                        let cell = internal | current << shift;
                        keys.push(columns.key(command, cell, v << shift));
                    }
                }
            }
        }
        let relation = b.rows(&columns.levels(), &mut keys);
        delta = b.and(delta, relation);
    }
    delta
}
