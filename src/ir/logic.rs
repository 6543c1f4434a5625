//! The game as plain data, before any BDD: finite-domain variables, who picks them, and the
//! GR(1) formulas over them (docs/SEMANTICS.md §1 and §4).
//!
//! Every front end (the TOML task compiler, the slugs importers) produces a [`Game`]; only
//! `game/` turns it into BDDs. Formulas are DAGs (`Arc` sharing, so a game can move to a worker thread), so slugs' memory buffers
//! (`$ n …` / `? i`) stay linear in size.

use std::sync::Arc as Rc;

/// Index of a variable in [`Game::variables`].
pub type VarId = usize;

/// Who picks a variable's next value in one step (docs/SEMANTICS.md §2).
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

/// How the initial positions are quantified (docs/SEMANTICS.md §6).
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
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    /// The `Owner::Sys` variable holding the command that moved the robot into its cell.
    pub command: VarId,
    /// The value of `command` meaning "no command is active" (initial positions only); `None`
    /// when the initial command is left to the formulas (imported slugs abstractions).
    pub no_command: Option<u32>,
    /// The `Owner::Abstraction` variable holding the cell.
    pub cell: VarId,
    /// Cells the robot can occupy (free cells), sorted; everything else is never a position.
    pub free_cells: Vec<u32>,
    /// The transition structure.
    pub moves: MoveTable,
    /// The built-in progress assumption of docs/SEMANTICS.md §5:
    /// `GF( δa(y,u') ⊆ {y} ∨ y' ≠ y )`, added after the game's own environment liveness.
    pub progress: bool,
}

/// `δa(y, u')`: which commands are available at a cell and where they may lead.
#[derive(Clone, Debug, PartialEq)]
pub enum MoveTable {
    /// Explicit successor lists `(cell, command, successors)`, one per (cell, command) with the
    /// command available at the cell (successors sorted and non-empty); a missing entry means
    /// "not available". Grids and imported abstractions.
    Explicit(Vec<(u32, u32, Vec<u32>)>),
    /// A translation-invariant abstraction of a continuous model (see [`Factored`]).
    Factored(Factored),
}

impl MoveTable {
    /// The successors of `command` at `cell`, or `None` when it is not available there.
    pub fn successors(&self, cell: u32, command: u32) -> Option<Vec<u32>> {
        match self {
            MoveTable::Explicit(entries) => entries
                .iter()
                .find(|(c, u, _)| *c == cell && *u == command)
                .map(|(_, _, s)| s.clone()),
            MoveTable::Factored(f) => f.successors(cell, command),
        }
    }

    /// Every `(command, successors)` available at `cell`, by command.
    pub fn at(&self, cell: u32) -> Vec<(u32, Vec<u32>)> {
        match self {
            MoveTable::Explicit(entries) => entries
                .iter()
                .filter(|(c, _, _)| *c == cell)
                .map(|(_, u, s)| (*u, s.clone()))
                .collect(),
            MoveTable::Factored(f) => (0..f.commands)
                .filter_map(|u| f.successors(cell, u).map(|s| (u, s)))
                .collect(),
        }
    }
}

/// One coordinate of a continuous model's cell, as a bit field of the cell's code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Field {
    /// Position of the field's least significant bit in the cell code.
    pub shift: u32,
    /// Number of bits.
    pub width: u32,
    /// Number of grid values (`≤ 2^width`); codes beyond are not cells.
    pub size: u32,
    /// θ: successor indices wrap around modulo `size`.
    pub cyclic: bool,
    /// `x`, `y`: the successor range is an offset from the current index, the same for every
    /// index (translation invariance); otherwise it is absolute.
    pub translational: bool,
}

impl Field {
    /// This field's index in `code`.
    pub fn get(&self, code: u32) -> u32 {
        (code >> self.shift) & ((1u32 << self.width) - 1)
    }
}

/// `δa` of a translation-invariant model (the unicycle, the double integrator): the cell code
/// is a concatenation of [`Field`]s, internal ones (θ; or the velocities) in the low bits, then
/// `x`, then `y`. For every command and every valuation of the internal fields, `ranges` gives
/// each field's successor interval: absolute for internal fields, an offset for translational
/// ones. The successors of a cell are the product of the intervals; a command is available
/// when every successor is a free cell (the whole reach set stays in the workspace, off
/// obstacles, and inside the state grid).
#[derive(Clone, Debug, PartialEq)]
pub struct Factored {
    pub fields: Vec<Field>,
    pub commands: u32,
    /// Number of internal-field valuations: the internal fields are the low `internal_bits`
    /// bits of a code, and `internal_bits` is the sum of their widths.
    pub internal_bits: u32,
    /// `ranges[command << internal_bits | internal]`: one `(lo, hi)` per field; empty when the
    /// internal valuation is not a grid value.
    pub ranges: Vec<Vec<(i32, i32)>>,
    /// The free cells, sorted (the same list as [`Motion::free_cells`]).
    pub free: Vec<u32>,
}

impl Factored {
    fn is_free(&self, code: u32) -> bool {
        self.free.binary_search(&code).is_ok()
    }

    /// The successor intervals of `command` at `cell`, as absolute index lists per field, or
    /// `None` when one leaves the grid.
    fn field_values(&self, cell: u32, command: u32) -> Option<Vec<Vec<u32>>> {
        let internal = cell & ((1u32 << self.internal_bits) - 1);
        let index = (command as usize) << self.internal_bits | internal as usize;
        let ranges = self.ranges.get(index)?;
        if ranges.is_empty() {
            return None;
        }
        let mut out = Vec::with_capacity(self.fields.len());
        for (field, &(lo, hi)) in self.fields.iter().zip(ranges) {
            let base = if field.translational {
                i64::from(field.get(cell))
            } else {
                0
            };
            let size = i64::from(field.size);
            let mut values = Vec::new();
            for offset in lo..=hi {
                let mut v = base + i64::from(offset);
                if field.cyclic {
                    v = v.rem_euclid(size);
                } else if v < 0 || v >= size {
                    return None;
                }
                values.push(u32::try_from(v).ok()?);
            }
            values.sort_unstable();
            values.dedup();
            out.push(values);
        }
        Some(out)
    }

    /// The successors of `command` at `cell` (sorted), or `None` when it is not available.
    pub fn successors(&self, cell: u32, command: u32) -> Option<Vec<u32>> {
        if command >= self.commands || !self.is_free(cell) {
            return None;
        }
        let values = self.field_values(cell, command)?;
        let mut codes = vec![0u32];
        for (field, vs) in self.fields.iter().zip(&values) {
            codes = codes
                .iter()
                .flat_map(|&c| vs.iter().map(move |&v| c | v << field.shift))
                .collect();
        }
        if codes.iter().all(|&c| self.is_free(c)) {
            codes.sort_unstable();
            Some(codes)
        } else {
            None
        }
    }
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
    /// The names of the values of a variable, by code, where the file named them (a Spectra
    /// enumeration's `{A, B}`, an `Int(2..5)`'s numbers); others show their codes.
    pub labels: Labels,
    /// Where each formula was written: its line in the spec file and its text as written.
    /// A formula with no entry was added by a reader (a structuredslugs integer's range
    /// constraint), not written by the user.
    pub origins: Origins,
}

/// Value names by variable ([`Game::labels`]).
pub type Labels = std::collections::BTreeMap<VarId, Vec<String>>;

/// The line each of a game's formulas was written on.
pub type Origins = std::collections::BTreeMap<Part, Origin>;

/// One formula's place in the spec file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Origin {
    /// 1-based line.
    pub line: usize,
    /// The formula as written (trimmed).
    pub text: String,
}

/// One of a game's six formula lists (docs/SEMANTICS.md §3: env / sys × init / safety /
/// liveness).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Section {
    EnvInit,
    SysInit,
    EnvSafety,
    SysSafety,
    EnvLiveness,
    SysLiveness,
}

impl Section {
    pub const ALL: [Section; 6] = [
        Section::EnvInit,
        Section::SysInit,
        Section::EnvSafety,
        Section::SysSafety,
        Section::EnvLiveness,
        Section::SysLiveness,
    ];

    /// The sections of the system's guarantees.
    pub const GUARANTEES: [Section; 3] =
        [Section::SysInit, Section::SysSafety, Section::SysLiveness];

    /// The sections of the environment's assumptions.
    pub const ASSUMPTIONS: [Section; 3] =
        [Section::EnvInit, Section::EnvSafety, Section::EnvLiveness];

    /// Whether the section belongs to the system (a guarantee) rather than the environment.
    pub fn is_guarantee(self) -> bool {
        Self::GUARANTEES.contains(&self)
    }
}

/// One formula of a game: its section and its 0-based position in that section's list.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Part {
    pub section: Section,
    pub index: usize,
}

impl Game {
    /// `name=VALUE` for value `value` of `var`, by the file's name for it where it has one
    /// (`moveMode=FWD`), else by code (`c=3`).
    pub fn value_text(&self, var: VarId, value: u32) -> String {
        let name = &self.variables[var].name;
        match self.labels.get(&var).and_then(|l| l.get(value as usize)) {
            Some(label) => format!("{name}={label}"),
            None => format!("{name}={value}"),
        }
    }

    /// The formulas of `section`, in order.
    pub fn section(&self, section: Section) -> &[F] {
        match section {
            Section::EnvInit => &self.env_init,
            Section::SysInit => &self.sys_init,
            Section::EnvSafety => &self.env_safety,
            Section::SysSafety => &self.sys_safety,
            Section::EnvLiveness => &self.env_liveness,
            Section::SysLiveness => &self.sys_liveness,
        }
    }
}

/// Calls `visit(var, primed)` for every `In` leaf of a formula DAG (each shared node once).
pub fn for_each_leaf(root: &F, mut visit: impl FnMut(VarId, bool)) {
    let mut seen: std::collections::HashSet<*const Formula> = std::collections::HashSet::new();
    let mut stack: Vec<&F> = vec![root];
    while let Some(f) = stack.pop() {
        if !seen.insert(F::as_ptr(f)) {
            continue;
        }
        match &**f {
            Formula::Const(_) => {}
            Formula::In { var, primed, .. } => visit(*var, *primed),
            Formula::Not(a) => stack.push(a),
            Formula::And(a, b) | Formula::Or(a, b) | Formula::Xor(a, b) | Formula::Iff(a, b) => {
                stack.push(a);
                stack.push(b);
            }
        }
    }
}
