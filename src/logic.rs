//! The game as plain data, before any BDD: finite-domain variables, who picks them, and the
//! GR(1) formulas over them (SEMANTICS.md "Variables" and "Winning").
//!
//! Every front end (the TOML task compiler, the slugs importers) produces a [`Game`]; only
//! `game/` turns it into BDDs. Formulas are DAGs (`Arc` sharing, so a game can move to a worker thread), so slugs' memory buffers
//! (`$ n …` / `? i`) stay linear in size.

use std::sync::Arc as Rc;

/// Index of a variable in [`Game::variables`].
pub type VarId = usize;

/// Who picks a variable's next value in one step (SEMANTICS.md "One step: three moves").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Owner {
    /// `x`: environment inputs, picked first.
    Env,
    /// `u`: the robot's command (or slugs' `[OUTPUT]` bits), picked second.
    Sys,
    /// `y`: the robot's cell, picked last and adversarially by the abstraction.
    Abstraction,
}

/// A finite-domain variable with values `0..domain`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Variable {
    pub name: String,
    pub owner: Owner,
    /// Number of values (at least 1). A Boolean has domain 2 and is true at value 1.
    pub domain: u32,
}

impl Variable {
    pub fn boolean(name: impl Into<String>, owner: Owner) -> Self {
        Self {
            name: name.into(),
            owner,
            domain: 2,
        }
    }
}

/// A shared formula node.
pub type F = Rc<Formula>;

/// A Boolean formula over the current (unprimed) and next (primed) copies of the variables.
#[derive(Debug, PartialEq, Eq)]
pub enum Formula {
    Const(bool),
    /// `var ∈ values` (current copy, or next copy when `primed`). `values` is sorted and
    /// deduplicated; a Boolean `b` is `In { values: [1] }`.
    In {
        var: VarId,
        primed: bool,
        values: Rc<[u32]>,
    },
    Not(F),
    And(F, F),
    Or(F, F),
    Xor(F, F),
    Iff(F, F),
}

impl Formula {
    pub fn constant(value: bool) -> F {
        Rc::new(Formula::Const(value))
    }
    /// The Boolean variable `var` (value 1), optionally primed.
    pub fn bit(var: VarId, primed: bool) -> F {
        Rc::new(Formula::In {
            var,
            primed,
            values: Rc::from(vec![1u32]),
        })
    }
    /// `var ∈ values`; sorts and deduplicates `values`.
    pub fn is_in(var: VarId, primed: bool, mut values: Vec<u32>) -> F {
        values.sort_unstable();
        values.dedup();
        Rc::new(Formula::In {
            var,
            primed,
            values: Rc::from(values),
        })
    }
    #[allow(clippy::should_implement_trait)] // a constructor of shared nodes, not `std::ops::Not`
    pub fn not(f: F) -> F {
        Rc::new(Formula::Not(f))
    }
    pub fn and(a: F, b: F) -> F {
        Rc::new(Formula::And(a, b))
    }
    pub fn or(a: F, b: F) -> F {
        Rc::new(Formula::Or(a, b))
    }
    pub fn implies(a: F, b: F) -> F {
        Rc::new(Formula::Or(Rc::new(Formula::Not(a)), b))
    }
    pub fn iff(a: F, b: F) -> F {
        Rc::new(Formula::Iff(a, b))
    }
    pub fn xor(a: F, b: F) -> F {
        Rc::new(Formula::Xor(a, b))
    }
}

/// How the initial positions are quantified (SEMANTICS.md "Initial positions").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InitRule {
    /// Every position allowed by env init ∧ sys init must be winning, and there must be one
    /// (slugs' `--sysInitRoboticsSemantics`). Used for TOML tasks.
    Robotics,
    /// slugs' default: every input valuation allowed by env init has an output valuation
    /// allowed by sys init that is winning.
    Slugs,
}

/// The robot's abstraction `δa` over the command variable `u` and the cell variable `y`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Motion {
    /// The `Owner::Sys` variable holding the command that moved the robot into its cell.
    pub command: VarId,
    /// The value of `command` meaning "no command is active" (initial positions only).
    pub no_command: u32,
    /// The `Owner::Abstraction` variable holding the cell.
    pub cell: VarId,
    /// Cells the robot can occupy (free cells); everything else is never a position.
    pub free_cells: Vec<u32>,
    /// The transition structure.
    pub moves: MoveTable,
}

/// `δa(y, u')` as explicit successor lists, one per (cell, command) with the command
/// available at the cell; a missing entry means "not available".
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct MoveTable {
    /// `(cell, command, successors)`, successors sorted and non-empty.
    pub entries: Vec<(u32, u32, Vec<u32>)>,
}

/// A whole game: variables, formulas, and (for robot tasks) the abstraction.
#[derive(Clone, Debug)]
pub struct Game {
    pub variables: Vec<Variable>,
    /// Conjunctions; an empty list is `true`.
    pub env_init: Vec<F>,
    pub sys_init: Vec<F>,
    pub env_safety: Vec<F>,
    pub sys_safety: Vec<F>,
    /// One `GF` formula each; an empty list means the single goal `true`.
    pub env_liveness: Vec<F>,
    pub sys_liveness: Vec<F>,
    /// `None` for imported slugs files (the abstraction is trivial).
    pub motion: Option<Motion>,
    pub init_rule: InitRule,
}
