//! Revisions of an unrealizable task (the paper's Section 6): what to add to the
//! specification so that it becomes realizable, grouped the way a person judges them.
//!
//! - [`deadlock`]: Algorithm 2 (deadlock-committed states, `Q_reach`) and the
//!   environment- and system-safety revisions (eqs. envSafety, sysSafety);
//! - [`livelock`]: `P_cut` (eq. cut_states) and the liveness revision (eq. envLiveness), from
//!   the cut states `Q_cut` of [`crate::strategy::cuts`];
//! - [`mine`]: assumptions mined from the counterstrategy where the paper's revisions give
//!   up, for map tasks and slugs files alike;
//! - [`effect`]: whether a candidate changes the game it targets (checked by a solve);
//! - [`prune`]: accepted revisions the final task does not need;
//! - [`apply`] and [`slugs_text`]: writing accepted revisions into the spec text (a TOML
//!   task, or a slugs file in its own syntax).

pub mod apply;
pub mod deadlock;
pub mod effect;
pub(crate) mod judge;
pub mod livelock;
pub mod mine;
pub mod propose;
pub mod prune;
pub mod redundant;
pub mod slugs_text;
pub mod zone;

use crate::ir::logic::F;

/// Which section a revision formula is added to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RevisionKind {
    /// `[env] safety`: an assumption on the environment (eq. envSafety).
    EnvSafety,
    /// `[sys] safety`: a guarantee of the robot (eq. sysSafety).
    SysSafety,
    /// `[env] liveness`: a fairness assumption (eq. envLiveness).
    EnvLiveness,
}

impl RevisionKind {
    /// `(table, key)` in the spec file.
    pub fn section(self) -> (&'static str, &'static str) {
        match self {
            RevisionKind::EnvSafety => ("env", "safety"),
            RevisionKind::SysSafety => ("sys", "safety"),
            RevisionKind::EnvLiveness => ("env", "liveness"),
        }
    }
}

/// One formula to add, written in the spec language as a user would write it
/// (e.g. `x5 & S -> !sen'`; for a slugs file in the file's own syntax, `| ! a b'` or
/// `!a | b'`).
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Revision {
    pub kind: RevisionKind,
    pub formula: String,
    /// The comment written above it in the file (its explanation).
    pub comment: String,
    /// The formula over the game's variables, for a slugs file: there is no task to read
    /// `formula` against, so the miner that wrote the text keeps what it means. `None` for a
    /// TOML task, whose `formula` is read against the task ([`judge::lowered`]).
    #[serde(skip)]
    pub lowered: Option<F>,
}

impl Revision {
    /// A revision of a TOML task: `formula` is read against the task when it is used.
    pub fn new(kind: RevisionKind, formula: impl Into<String>, comment: impl Into<String>) -> Self {
        Revision {
            kind,
            formula: formula.into(),
            comment: comment.into(),
            lowered: None,
        }
    }

    /// Whether `other` adds the same formula to the same section (comments aside).
    pub fn same_formula(&self, other: &Revision) -> bool {
        self.kind == other.kind && self.formula == other.formula
    }
}

/// Why a group of revisions is proposed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Cause {
    Deadlock,
    Livelock,
    /// Assumptions mined from the counterstrategy where the paper's revisions give up
    /// ([`mine`]).
    Mined,
}

/// What one prompt proposes: a plain-English explanation and the formulas behind it.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Proposal {
    pub cause: Cause,
    /// E.g. "When within 2.2 m of r2, never set sen to true."
    pub explanation: String,
    /// The region the deadlock forces the robot into, if any.
    pub region: Option<String>,
    /// The inputs (sensors) the revision restricts, with the value it forbids / requires.
    pub inputs: Vec<(String, bool)>,
    /// `dist_i` of docs/SEMANTICS.md §9, metres.
    pub distance_m: Option<f64>,
    /// Cells (`x5`) of the counterstrategy states the revision mentions.
    pub cells: Vec<String>,
    pub revisions: Vec<Revision>,
    /// Revisions accepted in earlier rounds that this proposal's formulas imply (decided with
    /// BDDs, [`redundant`]): once it is accepted too, they add nothing and are left out of
    /// the written file (`near(door, 1.38) -> door_open'` covers `near(door, 0.88) -> …`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub covers: Vec<Revision>,
    /// For a deadlock proposal, the deadlock-committed cells of its round (Algorithm 2):
    /// once it is accepted, later livelock rounds choose `P_cut` next to them.
    #[serde(skip)]
    pub round_committed: Vec<u32>,
    /// The counterstrategy states it is meant to take away (a deadlock's, a livelock's cut
    /// states): [`effect`] checks that it does.
    #[serde(skip)]
    pub targeted: Vec<effect::Targeted>,
}
