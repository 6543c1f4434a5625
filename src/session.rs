//! One task being debugged: the paper's Algorithm 1, written once for every front end.
//!
//! A [`Session`] owns the spec's text and path, the task as written (read and abstracted
//! once), its symbolic game (encoded once), the revisions the user accepted and rejected, and
//! the rounds so far. [`Session::round`] runs one round of Algorithm 1 on the task with the
//! accepted revisions and returns plain data ([`Round`]): the verdict, the proposals with
//! their sentences, the deadlock, committed and cut cells, the execution to show, and why
//! there is nothing to propose. `specmend revise`, `specmend trace`, `specmend simulate` and
//! the terminal UI's worker all go through it.
//!
//! Accepted revisions extend the encoded game in place ([`SymbolicGame::extended`]); the
//! text is rewritten only when the user writes it out ([`Session::revised_text`]). The vacuity
//! guard and the cut states reuse the round's solved game and environment fixpoint. One
//! [`Limits`] (the user's node and state budgets and the job's cancellation token) governs
//! every BDD the session builds.

mod round;

pub use round::{Execution, Findings, NONE_FOUND, ROBOT_TO_BLAME, Round};

use crate::check::{self, CheckReport, Loaded};
use crate::diagnosis::{self, Diagnosis};
use crate::game::ops::{Control, Ops};
use crate::game::symbolic::Extension;
use crate::game::{Solution, SymbolicGame};
use crate::revision::{Proposal, Revision, RevisionKind, apply, redundant};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Default largest explicit counterstrategy, in states.
pub const DEFAULT_STATE_BUDGET: usize = 200_000;

/// What one session's work may cost, and how it is stopped.
#[derive(Clone, Debug)]
pub struct Limits {
    /// Largest BDD any operation may build.
    pub node_budget: usize,
    /// Largest counterstrategy extracted whole; beyond it, executions are walked on demand.
    pub state_budget: usize,
    /// Cancels every BDD operation of the session (and its abstraction) at the next step.
    pub control: Control,
}

impl Limits {
    pub fn new(node_budget: usize, state_budget: usize) -> Limits {
        Limits {
            node_budget,
            state_budget,
            control: Control::new(),
        }
    }

    fn ops(&self) -> Ops {
        Ops::new(self.node_budget, self.control.clone())
    }
}

impl Default for Limits {
    fn default() -> Self {
        Limits::new(check::DEFAULT_NODE_BUDGET, DEFAULT_STATE_BUDGET)
    }
}

/// The task with the accepted revisions, solved once per change of the accepted set.
#[derive(Clone)]
pub struct Solved {
    /// The revisions it was built with, in order.
    revisions: Vec<Revision>,
    /// The task with the revisions in its sections and its game.
    pub loaded: Arc<Loaded>,
    pub game: Arc<SymbolicGame>,
    pub report: CheckReport,
    pub solution: Arc<Solution>,
}

/// One task being debugged (see the module docs).
pub struct Session {
    source: String,
    path: PathBuf,
    limits: Limits,
    /// The task as written.
    written: Arc<Loaded>,
    /// Its game, encoded once (the abstraction's `δa` included).
    encoded: Arc<SymbolicGame>,
    accepted: Vec<Proposal>,
    rejected: Vec<Proposal>,
    rounds: usize,
    /// The accepted revisions of the last round run: a round with the same ones continues
    /// that round of Algorithm 1 (its next candidates, after rejections) instead of starting
    /// a new one.
    last_round: Option<Vec<Revision>>,
    solved: Option<Solved>,
    /// The last round's counterstrategy, for its execution.
    kept: Option<round::Kept>,
}

impl Session {
    /// Reads `source` (the text of `path`; the format follows the extension) and encodes its
    /// game. `progress` hears a continuous model's abstraction progress (commands done, of
    /// commands); the session's cancellation stops it too.
    ///
    /// # Errors
    /// A located parse error, the node budget, or cancellation.
    pub fn open(
        source: String,
        path: PathBuf,
        limits: Limits,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Session, crate::Error> {
        let control = limits.control.clone();
        let loaded = check::load_with_progress(&source, &path, &mut |done, total| {
            progress(done, total);
            !control.is_cancelled()
        })?;
        let encoded = SymbolicGame::with_ops(&loaded.game, limits.ops())?;
        Ok(Session {
            source,
            path,
            limits,
            written: Arc::new(loaded),
            encoded: Arc::new(encoded),
            accepted: Vec::new(),
            rejected: Vec::new(),
            rounds: 0,
            last_round: None,
            solved: None,
            kept: None,
        })
    }

    /// Hands the session to another job: every later BDD operation checks `control`. The
    /// cached solution is dropped (it was computed under the old token).
    pub fn set_control(&mut self, control: Control) {
        Arc::make_mut(&mut self.encoded).ops.control = control.clone();
        self.limits.control = control;
        self.solved = None;
        self.kept = None;
    }

    /// The spec's text as read.
    pub fn source(&self) -> &str {
        &self.source
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    pub fn limits(&self) -> &Limits {
        &self.limits
    }

    /// The task as written (no revisions).
    pub fn written(&self) -> &Loaded {
        &self.written
    }

    /// Accepted proposals, in the order they were accepted.
    pub fn accepted(&self) -> &[Proposal] {
        &self.accepted
    }

    /// Rejected proposals, in the order they were rejected.
    pub fn rejected(&self) -> &[Proposal] {
        &self.rejected
    }

    /// Rounds of Algorithm 1 run so far: results of distinct accepted sets, in turn (a round
    /// run again after rejections only, with the same accepted revisions, is the same round).
    pub fn rounds(&self) -> usize {
        self.rounds
    }

    /// Accepts a proposal: the next round plays the task with its revisions.
    pub fn accept(&mut self, proposal: &Proposal) {
        self.rejected.retain(|p| p != proposal);
        if !self.accepted.contains(proposal) {
            self.accepted.push(proposal.clone());
        }
    }

    /// Rejects a proposal (withdrawing it if it was accepted).
    pub fn reject(&mut self, proposal: &Proposal) {
        self.accepted.retain(|p| p != proposal);
        if !self.rejected.contains(proposal) {
            self.rejected.push(proposal.clone());
        }
    }

    /// Replaces the accepted proposals (the UI's toggles), in order.
    pub fn set_accepted(&mut self, accepted: Vec<Proposal>) {
        self.rejected.retain(|p| !accepted.contains(p));
        self.accepted = accepted;
    }

    /// Replaces both decisions at once (the UI's accepted and rejected lists): a proposal in
    /// both counts as accepted.
    pub fn set_decisions(&mut self, accepted: Vec<Proposal>, rejected: Vec<Proposal>) {
        self.rejected = rejected;
        self.set_accepted(accepted);
    }

    /// Whether a round's candidate was rejected already: each of its formulas belongs to a
    /// rejected proposal. Such a candidate is never proposed again.
    pub fn refuses(&self, candidate: &Proposal) -> bool {
        refused_by(&self.rejected, candidate)
    }

    /// The revision formulas of the accepted proposals, in order.
    pub fn accepted_revisions(&self) -> Vec<Revision> {
        self.accepted
            .iter()
            .flat_map(|p| p.revisions.iter().cloned())
            .collect()
    }

    /// The spec's text with the accepted revisions written in (comments and layout kept).
    /// A formula implied by another accepted one of its section is left out (the other
    /// covers it: [`redundant::covering`]), and the header's `# specmend check:` verdict is
    /// brought up to date when this session has solved the accepted set, dropped otherwise
    /// ([`apply::with_verdict`]).
    ///
    /// # Errors
    /// The spec text is not TOML any more (it was, when read), a formula key of another
    /// type, the node budget or cancellation.
    pub fn revised_text(&self) -> Result<String, crate::Error> {
        let revisions = self.accepted_revisions();
        if revisions.is_empty() {
            return Ok(self.source.clone());
        }
        let kept: Vec<Revision> = redundant::covering(&self.written, &self.encoded, &revisions)?
            .into_iter()
            .map(redundant::Covering::annotated)
            .collect();
        let verdict = self
            .solved
            .as_ref()
            .filter(|s| s.revisions == revisions)
            .map(|s| apply::Verdict::of(s.report.realizable, s.report.vacuous));
        Ok(apply::with_verdict(&self.source, &kept, verdict)?)
    }

    /// The task with the accepted revisions, encoded and solved (cached until the accepted
    /// set changes): its report, the loaded task (its sections with the revisions), the game
    /// and the solution.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn solve(&mut self) -> Result<Solved, crate::Error> {
        let revisions = self.accepted_revisions();
        if let Some(s) = self.solved.as_ref().filter(|s| s.revisions == revisions) {
            return Ok(s.clone());
        }
        self.solved = None;
        let (loaded, game) = self.revised(&revisions)?;
        let (mut report, solution) = check::solve(&loaded.game, &game)?;
        check::complete_report(&mut report, &loaded);
        let solved = Solved {
            revisions,
            loaded,
            game,
            report,
            solution: Arc::new(solution),
        };
        self.solved = Some(solved.clone());
        Ok(solved)
    }

    /// Why the task with the accepted revisions is unrealizable (or vacuous): who is to
    /// blame, a minimal set of conflicting lines, what dropping each gives
    /// ([`crate::diagnosis`]). Reuses the solved game.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn diagnose(&mut self, options: diagnosis::Options) -> Result<Diagnosis, crate::Error> {
        let solved = self.solve()?;
        Ok(diagnosis::diagnose_solved(
            &solved.loaded,
            &solved.game,
            &solved.solution,
            None,
            options,
        )?)
    }

    /// The loaded task and its game with `revisions` added: the task's sections get the
    /// formulas (so strategies name the revised guarantees), the game gets their BDDs. Without
    /// revisions, the task as written and its encoded game, shared.
    fn revised(
        &self,
        revisions: &[Revision],
    ) -> Result<(Arc<Loaded>, Arc<SymbolicGame>), crate::Error> {
        if revisions.is_empty() {
            return Ok((self.written.clone(), self.encoded.clone()));
        }
        let mut loaded = self.written.as_ref().clone();
        let mut extension = Extension::default();
        for r in revisions {
            let (located, f) = crate::revision::judge::lowered(&self.written, r)?;
            let (task, _) = loaded.task.as_mut().ok_or(crate::Error::NotATask)?;
            let (section, list, added) = match r.kind {
                RevisionKind::EnvSafety => (
                    &mut task.env.safety,
                    &mut loaded.game.env_safety,
                    &mut extension.env_safety,
                ),
                RevisionKind::SysSafety => (
                    &mut task.sys.safety,
                    &mut loaded.game.sys_safety,
                    &mut extension.sys_safety,
                ),
                RevisionKind::EnvLiveness => (
                    &mut task.env.liveness,
                    &mut loaded.game.env_liveness,
                    &mut extension.env_liveness,
                ),
            };
            section.push(located);
            list.push(f.clone());
            added.push(f);
        }
        let game = self.encoded.extended(&extension)?;
        Ok((Arc::new(loaded), Arc::new(game)))
    }
}

/// Whether `candidate` was rejected already: every formula of it is in one of `rejected`.
/// The one test of "rejected" for every front end.
pub fn refused_by(rejected: &[Proposal], candidate: &Proposal) -> bool {
    !candidate.revisions.is_empty()
        && candidate.revisions.iter().all(|r| {
            rejected.iter().any(|p| {
                p.revisions
                    .iter()
                    .any(|q| q.kind == r.kind && q.formula == r.formula)
            })
        })
}
