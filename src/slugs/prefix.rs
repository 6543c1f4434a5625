//! One formula line in slugs' prefix notation, with `$ n …` / `? i` memory buffers
//! (docs/SLUGS.md §2), read iteratively so long lines cannot overflow the stack; formulas
//! deeper than [`MAX_DEPTH`] are refused.

use super::arith::MAX_DEPTH;
use super::lines::Section;
use super::report::{Fault, end_column};
use super::scope::Scope;
use crate::ir::logic::{F, Formula};

/// The whitespace-separated tokens of `raw` with their 1-based columns.
fn tokens(raw: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start: Option<(usize, usize)> = None; // (byte, column)
    let mut column = 0;
    for (byte, c) in raw.char_indices() {
        column += 1;
        if c.is_ascii_whitespace() {
            if let Some((b, col)) = start.take() {
                out.push((col, &raw[b..byte]));
            }
        } else if start.is_none() {
            start = Some((byte, column));
        }
    }
    if let Some((b, col)) = start {
        out.push((col, &raw[b..]));
    }
    out
}

#[derive(Clone, Copy)]
enum Op {
    And,
    Or,
    Xor,
}

/// A formula and its depth.
type Node = (F, u32);

/// An operator still waiting for operands.
enum Frame {
    Not,
    Binary(Op, Option<Node>),
    /// `$ size`: the cells read so far; the buffer's value is its last cell.
    Buffer {
        size: usize,
        cells: Vec<Node>,
    },
}

/// Reads one prefix formula from `raw`, resolving names in `scope` under the variable
/// restrictions of `section`.
///
/// Stricter than slugs in one place: a `? i` that reads a cell not yet computed (slugs reads an
/// uninitialised BDD there) is an error.
pub(super) fn parse(raw: &str, scope: &Scope, section: Section) -> Result<F, Fault> {
    let tokens = tokens(raw);
    let end = end_column(raw);
    let premature = || {
        Fault::new(
            end,
            "premature end of line: an operator is missing an operand",
        )
    };
    let mut stack: Vec<Frame> = Vec::new();
    let mut i = 0;
    loop {
        let &(column, token) = tokens.get(i).ok_or_else(premature)?;
        i += 1;
        let mut value = match token {
            "!" => {
                stack.push(Frame::Not);
                continue;
            }
            "&" | "|" | "^" => {
                let op = match token {
                    "&" => Op::And,
                    "|" => Op::Or,
                    _ => Op::Xor,
                };
                stack.push(Frame::Binary(op, None));
                continue;
            }
            "1" => (Formula::constant(true), 1),
            "0" => (Formula::constant(false), 1),
            "$" => {
                let &(col, count) = tokens.get(i).ok_or_else(premature)?;
                i += 1;
                let size: usize = count.parse().map_err(|_| {
                    Fault::new(
                        col,
                        format!("expected the number of cells after `$`, found `{count}`"),
                    )
                })?;
                if size == 0 {
                    return Err(Fault::new(
                        col,
                        "a `$` buffer needs at least one cell (its value is the last one)",
                    ));
                }
                stack.push(Frame::Buffer {
                    size,
                    cells: Vec::with_capacity(size.min(1024)),
                });
                continue;
            }
            "?" => {
                let Some(Frame::Buffer { size, cells }) = stack
                    .iter()
                    .rev()
                    .find(|f| matches!(f, Frame::Buffer { .. }))
                else {
                    return Err(Fault::new(column, "`?` outside of any `$` memory buffer"));
                };
                let &(col, index) = tokens.get(i).ok_or_else(premature)?;
                i += 1;
                let index: usize = index.parse().map_err(|_| {
                    Fault::new(
                        col,
                        format!("expected a cell number after `?`, found `{index}`"),
                    )
                })?;
                if index >= *size {
                    return Err(Fault::new(
                        col,
                        format!(
                            "`? {index}` is out of range: the innermost `$` buffer has {size} cells"
                        ),
                    ));
                }
                match cells.get(index) {
                    Some(cell) => cell.clone(),
                    None => {
                        return Err(Fault::new(
                            col,
                            format!(
                                "`? {index}` reads a cell that is not computed yet (only cells \
                                 before the current one, 0..{}, can be read)",
                                cells.len()
                            ),
                        ));
                    }
                }
            }
            name => match scope.lookup(name) {
                Some((var, primed)) => (
                    scope
                        .leaf(var, primed, section)
                        .map_err(|m| Fault::new(column, m))?,
                    1,
                ),
                None => {
                    return Err(Fault::new(
                        column,
                        format!("the variable `{name}` has not been declared"),
                    ));
                }
            },
        };
        // Feed the finished value to the operators waiting for it.
        loop {
            if value.1 > MAX_DEPTH {
                return Err(Fault::new(column, super::arith::too_deep()));
            }
            match stack.pop() {
                None => {
                    if let Some(&(col, stray)) = tokens.get(i) {
                        return Err(Fault::new(
                            col,
                            format!(
                                "there are stray characters after the formula: `{stray}` (a `#` \
                                 comment must be on its own line)"
                            ),
                        ));
                    }
                    return Ok(value.0);
                }
                Some(Frame::Not) => value = (Formula::not(value.0), value.1 + 1),
                Some(Frame::Binary(op, None)) => {
                    stack.push(Frame::Binary(op, Some(value)));
                    break;
                }
                Some(Frame::Binary(op, Some(left))) => {
                    let depth = left.1.max(value.1) + 1;
                    value = match op {
                        Op::And => (Formula::and(left.0, value.0), depth),
                        Op::Or => (Formula::or(left.0, value.0), depth),
                        Op::Xor => (Formula::xor(left.0, value.0), depth),
                    };
                }
                Some(Frame::Buffer { size, mut cells }) => {
                    if cells.len() + 1 < size {
                        cells.push(value);
                        stack.push(Frame::Buffer { size, cells });
                        break;
                    }
                    // The last cell is the buffer's value.
                }
            }
        }
    }
}
