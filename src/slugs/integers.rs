//! Integer variables `x:min...max` and their bits as slugs' compiler names them
//! (`x@0.min.max`, `x@1`, …, LSB first, holding `x - min`), with its range constraints (§1.2).

use super::lines::Section;
use super::scope::Scope;
use crate::ir::logic::{F, Formula, Owner, VarId};
use std::collections::HashMap;

/// One declared integer variable.
pub(super) struct IntVar {
    pub name: String,
    pub min: i128,
    /// Its bit variables, least significant first (none when `min == max`).
    pub bits: Vec<VarId>,
}

/// The integer variables of a structured file, by name.
#[derive(Default)]
pub(super) struct Ints {
    pub vars: Vec<IntVar>,
    by_name: HashMap<String, usize>,
}

/// A range constraint the compiler appends: `(section, formula)`.
pub(super) type Limit = (Section, F);

impl Ints {
    pub(super) fn index(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }

    /// Declares `name:min...max` (the text after the `:` is `range`), adding its bits to
    /// `scope`. Returns the constraints the compiler adds when `max - min + 1` is not a power
    /// of two: `value <= max - min` on the current bits in `*_INIT` and on the next bits in
    /// `*_TRANS`.
    pub(super) fn declare(
        &mut self,
        name: &str,
        range: &str,
        owner: Owner,
        scope: &mut Scope,
    ) -> Result<Vec<Limit>, String> {
        if name.is_empty() {
            return Err("an integer variable needs a name before the `:`".into());
        }
        if range.contains(':') {
            return Err("too many `:`s; write `name:min...max`".into());
        }
        let parts: Vec<&str> = range.split("...").collect();
        let [low, high] = parts.as_slice() else {
            return Err("expected `name:min...max`, where min and max are integers".into());
        };
        let (Some(min), Some(max)) = (integer(low), integer(high)) else {
            return Err(format!(
                "the bounds `{}` and `{}` of `{name}` must be integers",
                low.trim(),
                high.trim()
            ));
        };
        if min > max {
            return Err(format!(
                "the minimum {min} of `{name}` is larger than its maximum {max}"
            ));
        }
        if self.by_name.contains_key(name) || scope.lookup(name).is_some() {
            return Err(format!("variable `{name}` is declared twice"));
        }
        // `max - min` always fits: both are i128.
        let span = max.abs_diff(min);
        let count = (u128::BITS - span.leading_zeros()) as usize;
        let mut bits = Vec::with_capacity(count);
        for i in 0..count {
            let bit_name = if i == 0 {
                format!("{name}@0.{min}.{max}")
            } else {
                format!("{name}@{i}")
            };
            bits.push(scope.declare(&bit_name, owner)?);
        }
        let mut limits = Vec::new();
        // Not a power of two: `span + 1 < 2^count` (the all-ones span is exactly 2^128).
        let size = span.checked_add(1);
        if let Some(size) = size.filter(|s| !s.is_power_of_two()) {
            let (init, trans) = match owner {
                Owner::Env => (Section::EnvInit, Section::EnvTrans),
                _ => (Section::SysInit, Section::SysTrans),
            };
            limits.push((init, below(scope, &bits, size, false)));
            limits.push((trans, below(scope, &bits, size, true)));
        }
        self.by_name.insert(name.to_string(), self.vars.len());
        self.vars.push(IntVar {
            name: name.to_string(),
            min,
            bits,
        });
        Ok(limits)
    }
}

/// Python's `int()` on a bound, without its rarer forms (underscores, non-ASCII digits).
fn integer(text: &str) -> Option<i128> {
    let text = text.trim();
    let digits = text.strip_prefix(['+', '-']).unwrap_or(text);
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    text.parse().ok()
}

/// `bits < size` built as the compiler builds it: from the least significant bit up,
/// `f_i = !b_i | f_(i-1)` where bit i of `size` is set and `!b_i & f_(i-1)` elsewhere, `f_-1 = 0`.
fn below(scope: &Scope, bits: &[VarId], size: u128, primed: bool) -> F {
    let mut f = Formula::constant(false);
    for (i, &bit) in bits.iter().enumerate() {
        // The limit is a declaration's own constraint, always allowed where it goes.
        let leaf = Formula::not(
            scope
                .leaf(bit, primed, Section::SysTrans)
                .unwrap_or_else(|_| Formula::bit(bit, primed)),
        );
        f = if (size >> i) & 1 == 1 {
            Formula::or(leaf, f)
        } else {
            Formula::and(leaf, f)
        };
    }
    f
}
