//! BDD operations under a node budget: every result larger than the budget becomes
//! [`GameError::NodeBudget`] instead of a process that eats all memory. Every operation also
//! checks its job's cancellation token ([`Control`]), so the terminal UI can stop a synthesis
//! it no longer needs between two BDD operations, and the process's memory cap
//! ([`crate::memory`]), so a task too large for it stops with an error naming the BDD.

use crate::game::GameError;
use crate::game::relprod;
use biodivine_lib_bdd::{Bdd, BddVariable, op_function};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// One job's cancellation token and progress counter, shared by every BDD operation of that
/// job (clones share them). Cancelling one job never touches another: several sessions run
/// in one process side by side.
#[derive(Clone, Debug, Default)]
pub struct Control {
    cancelled: Arc<AtomicBool>,
    steps: Arc<AtomicU64>,
    /// A probe's budget of predecessor steps: once past it, every operation fails as
    /// cancelled ([`Self::probing`]).
    step_limit: Option<u64>,
}

impl Control {
    /// A token that is not cancelled, with no steps taken.
    pub fn new() -> Control {
        Control::default()
    }

    /// Makes every later BDD operation of this job fail with [`GameError::Cancelled`].
    pub fn cancel(&self) {
        self.cancelled.store(true, Ordering::Relaxed);
    }

    /// [`Self::cancel`] was called (or a probe's steps are spent).
    pub fn is_cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
            || self
                .step_limit
                .is_some_and(|limit| self.steps.load(Ordering::Relaxed) > limit)
    }

    /// The same job's token for a probe of `steps` predecessor steps: cancelling the job
    /// cancels the probe, and the probe's steps are counted apart.
    pub fn probing(&self, steps: u64) -> Control {
        Control {
            cancelled: Arc::clone(&self.cancelled),
            steps: Arc::default(),
            step_limit: Some(steps),
        }
    }

    /// Counts one predecessor step (a progress signal, not a measurement).
    pub fn step(&self) {
        self.steps.fetch_add(1, Ordering::Relaxed);
    }

    /// Predecessor steps this job has taken so far.
    pub fn steps(&self) -> u64 {
        self.steps.load(Ordering::Relaxed)
    }

    /// Whether two tokens are the same job's.
    pub fn same_job(&self, other: &Control) -> bool {
        Arc::ptr_eq(&self.cancelled, &other.cancelled)
    }
}

/// The node budget, the label of the computation it guards (for the error message), and the
/// job's [`Control`].
#[derive(Clone, Debug)]
pub struct Ops {
    pub budget: usize,
    pub what: &'static str,
    pub control: Control,
}

type OpFn = fn(Option<bool>, Option<bool>) -> Option<bool>;

fn imp(l: Option<bool>, r: Option<bool>) -> Option<bool> {
    op_function::imp(l, r)
}

impl Ops {
    /// Operations of the job `control` under `budget` nodes.
    pub fn new(budget: usize, control: Control) -> Self {
        Self {
            budget,
            what: "the game",
            control,
        }
    }

    fn over(&self) -> GameError {
        GameError::NodeBudget {
            what: self.what.to_string(),
            budget: self.budget,
        }
    }

    /// Cancellation, then the memory cap (one atomic load each).
    pub(super) fn interrupted(&self) -> Option<GameError> {
        if self.control.is_cancelled() {
            return Some(GameError::Cancelled);
        }
        crate::memory::over().map(|exceeded| GameError::Memory {
            what: self.what.to_string(),
            exceeded,
        })
    }

    fn check(&self, bdd: Bdd) -> Result<Bdd, GameError> {
        if let Some(e) = self.interrupted() {
            Err(e)
        } else if bdd.size() > self.budget {
            Err(self.over())
        } else {
            Ok(bdd)
        }
    }

    fn apply(&self, a: &Bdd, b: &Bdd, op: OpFn) -> Result<Bdd, GameError> {
        if let Some(e) = self.interrupted() {
            return Err(e);
        }
        Bdd::binary_op_with_limit(self.budget, a, b, op).ok_or_else(|| self.over())
    }

    pub fn and(&self, a: &Bdd, b: &Bdd) -> Result<Bdd, GameError> {
        self.apply(a, b, op_function::and)
    }
    pub fn or(&self, a: &Bdd, b: &Bdd) -> Result<Bdd, GameError> {
        self.apply(a, b, op_function::or)
    }
    pub fn and_not(&self, a: &Bdd, b: &Bdd) -> Result<Bdd, GameError> {
        self.apply(a, b, op_function::and_not)
    }
    pub fn xor(&self, a: &Bdd, b: &Bdd) -> Result<Bdd, GameError> {
        self.apply(a, b, op_function::xor)
    }
    pub fn iff(&self, a: &Bdd, b: &Bdd) -> Result<Bdd, GameError> {
        self.apply(a, b, op_function::iff)
    }
    pub fn imp(&self, a: &Bdd, b: &Bdd) -> Result<Bdd, GameError> {
        self.apply(a, b, imp)
    }

    /// `∃ vars. a ∧ b` in one pass (relational product).
    pub fn and_exists(&self, a: &Bdd, b: &Bdd, vars: &[BddVariable]) -> Result<Bdd, GameError> {
        if vars.is_empty() {
            return self.and(a, b);
        }
        if a.num_vars() > relprod::MAX_RECURSIVE_VARS {
            return self.check(Bdd::binary_op_with_exists(a, b, op_function::and, vars));
        }
        let product = relprod::and_exists(a, b, vars, self.store_limit());
        self.check(product.ok_or_else(|| self.over())?)
    }

    /// `∀ vars. a → b` in one pass.
    pub fn imp_for_all(&self, a: &Bdd, b: &Bdd, vars: &[BddVariable]) -> Result<Bdd, GameError> {
        if vars.is_empty() {
            return self.imp(a, b);
        }
        if a.num_vars() > relprod::MAX_RECURSIVE_VARS {
            return self.check(Bdd::binary_op_with_for_all(a, b, imp, vars));
        }
        let product = relprod::imp_for_all(a, b, vars, self.store_limit());
        self.check(product.ok_or_else(|| self.over())?)
    }

    /// Nodes a relational product may build, reachable or not, before it is given up: four
    /// times the budget (the result itself must still fit the budget).
    fn store_limit(&self) -> usize {
        self.budget.saturating_mul(4)
    }

    /// `∃ vars. a`.
    pub fn exists(&self, a: &Bdd, vars: &[BddVariable]) -> Result<Bdd, GameError> {
        self.check(a.exists(vars))
    }

    /// `∀ vars. a`.
    pub fn for_all(&self, a: &Bdd, vars: &[BddVariable]) -> Result<Bdd, GameError> {
        self.check(a.for_all(vars))
    }

    /// Conjunction of many BDDs as a balanced tree (operand sizes stay small for longer than
    /// a left fold).
    pub fn and_all(&self, mut items: Vec<Bdd>, one: Bdd) -> Result<Bdd, GameError> {
        self.balanced(&mut items, one, Self::and)
    }

    /// Disjunction of many BDDs as a balanced tree.
    pub fn or_all(&self, mut items: Vec<Bdd>, zero: Bdd) -> Result<Bdd, GameError> {
        self.balanced(&mut items, zero, Self::or)
    }

    fn balanced(
        &self,
        items: &mut Vec<Bdd>,
        unit: Bdd,
        op: fn(&Self, &Bdd, &Bdd) -> Result<Bdd, GameError>,
    ) -> Result<Bdd, GameError> {
        if items.is_empty() {
            return Ok(unit);
        }
        while items.len() > 1 {
            let mut next = Vec::with_capacity(items.len().div_ceil(2));
            let mut iter = items.drain(..);
            while let Some(a) = iter.next() {
                match iter.next() {
                    Some(b) => next.push(op(self, &a, &b)?),
                    None => next.push(a),
                }
            }
            drop(iter);
            *items = next;
        }
        Ok(items.pop().unwrap_or(unit))
    }
}
