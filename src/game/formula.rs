//! [`crate::ir::logic::Formula`] DAGs → BDDs, memoised per shared node, without recursion (slugs'
//! generated files nest formulas thousands deep).

use crate::game::GameError;
use crate::game::encoding::Encoding;
use crate::game::ops::Ops;
use crate::ir::logic::{F, Formula};
use biodivine_lib_bdd::Bdd;
use std::collections::HashMap;

/// Compiles formulas of one game, sharing the memo across calls (slugs' buffers are shared
/// between lines only within a line, but atoms repeat everywhere).
pub struct FormulaCompiler<'a> {
    enc: &'a Encoding,
    ops: Ops,
    memo: HashMap<*const Formula, Bdd>,
    /// Keeps every memoised node alive so its address is not reused.
    keep: Vec<F>,
}

impl<'a> FormulaCompiler<'a> {
    pub fn new(enc: &'a Encoding, ops: Ops) -> Self {
        Self {
            enc,
            ops,
            memo: HashMap::new(),
            keep: Vec::new(),
        }
    }

    /// The BDD of one formula.
    ///
    /// # Errors
    /// The node budget.
    pub fn compile(&mut self, root: &F) -> Result<Bdd, GameError> {
        let mut stack: Vec<(F, bool)> = vec![(root.clone(), false)];
        while let Some((node, expanded)) = stack.pop() {
            let key = F::as_ptr(&node);
            if self.memo.contains_key(&key) {
                continue;
            }
            let children: Vec<&F> = match &*node {
                Formula::Const(_) | Formula::In { .. } => vec![],
                Formula::Not(a) => vec![a],
                Formula::And(a, b)
                | Formula::Or(a, b)
                | Formula::Xor(a, b)
                | Formula::Iff(a, b) => {
                    vec![a, b]
                }
            };
            let ready = children
                .iter()
                .all(|c| self.memo.contains_key(&F::as_ptr(c)));
            if !ready {
                if expanded {
                    // Children were pushed but are still missing: impossible, they are
                    // processed before their parent is popped again.
                    unreachable!("formula children are compiled before their parent");
                }
                let pending: Vec<F> = children.into_iter().cloned().collect();
                stack.push((node.clone(), true));
                for c in pending {
                    stack.push((c, false));
                }
                continue;
            }
            let bdd = self.node(&node)?;
            self.memo.insert(key, bdd);
            self.keep.push(node);
        }
        Ok(self.memo[&F::as_ptr(root)].clone())
    }

    fn get(&self, f: &F) -> &Bdd {
        &self.memo[&F::as_ptr(f)]
    }

    fn node(&self, node: &F) -> Result<Bdd, GameError> {
        let ops = &self.ops;
        Ok(match &**node {
            Formula::Const(true) => self.enc.set.mk_true(),
            Formula::Const(false) => self.enc.set.mk_false(),
            Formula::In {
                var,
                primed,
                values,
            } => {
                let bits = &self.enc.vars[*var];
                // Values outside the domain are never taken; dropping them keeps the bit
                // encoding from aliasing them onto valid values.
                let valid: Vec<u32> = values
                    .iter()
                    .copied()
                    .filter(|&v| v < bits.domain)
                    .collect();
                let bits = if *primed { &bits.next } else { &bits.current };
                self.enc.value_set(bits, &valid)
            }
            Formula::Not(a) => self.get(a).not(),
            Formula::And(a, b) => ops.and(self.get(a), self.get(b))?,
            Formula::Or(a, b) => ops.or(self.get(a), self.get(b))?,
            Formula::Xor(a, b) => ops.xor(self.get(a), self.get(b))?,
            Formula::Iff(a, b) => ops.iff(self.get(a), self.get(b))?,
        })
    }

    /// The conjunction of a list (balanced), `true` when empty.
    ///
    /// # Errors
    /// The node budget.
    pub fn conjunction(&mut self, list: &[F]) -> Result<Bdd, GameError> {
        let mut parts = Vec::with_capacity(list.len());
        for f in list {
            parts.push(self.compile(f)?);
        }
        self.ops.and_all(parts, self.enc.set.mk_true())
    }
}
