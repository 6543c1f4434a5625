//! One task being debugged: the paper's Algorithm 1, written once for every front end.
//!
//! A [`Session`] owns the spec's text and path, the task as written (read and abstracted
//! once), its symbolic game (encoded once), the user's decisions — the proposals accepted
//! and rejected, the guarantees dropped ([`Weakening`]) — the round number, and the revised
//! text. `specmend revise`, `specmend trace`, `specmend simulate` and the terminal UI's
//! worker all go through it, so for the same decisions they show the same rounds and write
//! the same bytes.
//!
//! What a front end calls:
//!
//! 1. [`Session::open`] on the file's text (a TOML task or a slugs file);
//! 2. [`Session::round`]: one round of Algorithm 1 as plain data ([`Round`]): the verdict,
//!    the proposals with their sentences, the heading to print above them
//!    ([`Round::heading`]), the deadlock, committed and cut cells, why there is nothing to
//!    propose and the diagnosis then; [`Session::execution`] the counterstrategy execution
//!    beside it;
//! 3. the user's answers: [`Session::accept`] / [`Session::reject`] one proposal, or
//!    [`Session::set_decisions`] all of them (the UI's toggles); when the robot is to blame,
//!    [`Session::weakening`] names the guarantee to drop and [`Session::weaken`] drops it
//!    ([`Session::set_weakened`] replaces them all); then the next [`Session::round`];
//! 4. [`Session::written_out`] (or [`Session::revised_text`]): the text to write, with the
//!    revisions the final task does not need left out and what to say about them, and
//!    [`crate::save::revised_path`] where to write it when the user named no file.
//!
//! Accepted revisions extend the encoded game in place ([`SymbolicGame::extended`]) and
//! weakened guarantees restrict it ([`SymbolicGame::restricted`]); the text is rewritten
//! only when it is written out. The vacuity guard and the cut states reuse the round's
//! solved game and environment fixpoint. One [`Limits`] (the user's node and state budgets
//! and the job's cancellation token) governs every BDD the session builds.

mod execution;
mod proposals;
mod round;
mod weaken;
pub mod words;

pub use execution::Execution;
pub use round::{Findings, Round};
pub use weaken::Weakening;
pub use words::{
    ALL_REJECTED, Heading, NO_START, NONE_FOUND, NONE_FOUND_SLUGS, REJECTED_OR_UNHELPFUL,
    ROBOT_TO_BLAME,
};

use crate::check::{self, CheckReport, Loaded};
use crate::diagnosis::{self, Diagnosis};
use crate::game::ops::{Control, Ops};
use crate::game::symbolic::Extension;
use crate::game::{Solution, SymbolicGame};
use crate::ir::logic::Part;
use crate::revision::slugs_text::{self, Syntax};
use crate::revision::{Proposal, Revision, RevisionKind, apply, prune, redundant};
use std::collections::BTreeSet;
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

/// The decisions a game is built with: the guarantees dropped and the revisions added.
#[derive(Clone, Debug, PartialEq)]
struct Decided {
    weakened: BTreeSet<Part>,
    revisions: Vec<Revision>,
}

/// The task with the accepted revisions (and without the weakened guarantees), solved once
/// per change of those decisions.
#[derive(Clone)]
pub struct Solved {
    /// The decisions it was built with.
    decided: Decided,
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
    weakened: Vec<Weakening>,
    rounds: usize,
    /// The decisions of the last round run: a round with the same ones continues that round
    /// of Algorithm 1 (its next candidates, after rejections) instead of starting a new one.
    last_round: Option<Decided>,
    solved: Option<Solved>,
    /// The last round's counterstrategy, for its execution.
    kept: Option<execution::Kept>,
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
        Session::open_as(source, path, limits, None, progress)
    }

    /// [`Session::open`] with a slugs file's `SYS_INIT` read by `rule` (`--sys-init`;
    /// `None`: the format's own rule, see [`crate::load::with_sys_init`]).
    ///
    /// # Errors
    /// As [`Session::open`], and `--sys-init slugs` for a TOML task.
    pub fn open_as(
        source: String,
        path: PathBuf,
        limits: Limits,
        rule: Option<crate::load::SysInitRule>,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Session, crate::Error> {
        let control = limits.control.clone();
        let loaded = check::load_with_progress(&source, &path, &mut |done, total| {
            progress(done, total);
            !control.is_cancelled()
        })?;
        let loaded = crate::load::with_sys_init(loaded, rule, &path)?;
        let encoded = SymbolicGame::with_ops(&loaded.game, limits.ops())?;
        Ok(Session {
            source,
            path,
            limits,
            written: Arc::new(loaded),
            encoded: Arc::new(encoded),
            accepted: Vec::new(),
            rejected: Vec::new(),
            weakened: Vec::new(),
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

    /// The guarantees dropped, in the order they were dropped.
    pub fn weakened(&self) -> &[Weakening] {
        &self.weakened
    }

    /// How the file writes formulas, for a slugs file (`None` for a TOML task).
    pub fn slugs_syntax(&self) -> Option<Syntax> {
        if self.written.task.is_some() {
            None
        } else {
            Syntax::of_path(&self.path)
        }
    }

    /// Rounds of Algorithm 1 run so far: results of distinct decisions, in turn (a round run
    /// again after rejections only, with the same accepted revisions and weakenings, is the
    /// same round).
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

    /// The guarantee to drop when the robot is to blame, by the diagnosis `d` of the last
    /// round ([`Round::diagnosis`]): the core line whose removal makes the task realizable and
    /// not vacuous, else the first whose removal makes the core realizable
    /// ([`diagnosis::weakening`]). `None` when no line of the core is such a fix.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn weakening(&mut self, d: &Diagnosis) -> Result<Option<Weakening>, crate::Error> {
        let solved = self.solve()?;
        let dropped = self.weakened_parts();
        Ok(diagnosis::weakening(&solved.game, d)?.map(|line| Weakening::of(&line, &dropped)))
    }

    /// Drops a guarantee: the next round plays the task without it, and the revised text
    /// leaves it out.
    pub fn weaken(&mut self, weakening: &Weakening) {
        if !self.weakened.iter().any(|w| w.part == weakening.part) {
            self.weakened.push(weakening.clone());
        }
    }

    /// Replaces the dropped guarantees (the UI's toggles), in order.
    pub fn set_weakened(&mut self, weakened: Vec<Weakening>) {
        self.weakened = weakened;
    }

    /// The dropped guarantees' parts in the task as written.
    fn weakened_parts(&self) -> BTreeSet<Part> {
        self.weakened.iter().map(|w| w.part).collect()
    }

    /// The decisions the next game is built with.
    fn decided(&self) -> Decided {
        Decided {
            weakened: self.weakened_parts(),
            revisions: self.accepted_revisions(),
        }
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

    /// What the session writes for the decisions so far ([`Revised`]): the spec's text with
    /// the accepted revisions written in (comments and layout kept; for a slugs file in its
    /// own syntax, [`slugs_text`]) and the weakened guarantees taken out. A formula implied
    /// by another accepted one of its section is left out (the other covers it, and its
    /// comment says so: [`redundant::covering`]); then, once the task is realizable and not
    /// vacuous, so is every accepted formula it does not need ([`prune::needed`]). The header's
    /// `# specmend check:` verdict, if the file has one, is brought up to date
    /// ([`apply::with_verdict`]; the decisions are solved for it unless this session has
    /// solved them already). Without decisions, the text as read.
    ///
    /// # Errors
    /// The spec text is not TOML any more (it was, when read), a formula key of another
    /// type, the node budget or cancellation.
    pub fn written_out(&self) -> Result<Revised, crate::Error> {
        let decided = self.decided();
        if decided.revisions.is_empty() && decided.weakened.is_empty() {
            return Ok(Revised {
                text: self.source.clone(),
                left_out: Vec::new(),
            });
        }
        let verdict = match self.solved.as_ref().filter(|s| s.decided == decided) {
            Some(s) => apply::Verdict::of(s.report.realizable, s.report.vacuous),
            None => {
                let (loaded, game) = self.revised(&decided.revisions)?;
                let (report, _) = check::solve(&loaded.game, &game)?;
                apply::Verdict::of(report.realizable, report.vacuous)
            }
        };
        let (loaded, base) = self.restricted()?;
        // Covered formulas go first (the covering one says so), then those not needed.
        let covering = redundant::covering(&loaded, &base, &decided.revisions)?;
        let uncovered: Vec<&Revision> = covering.iter().map(|c| &c.revision).collect();
        let groups: Vec<Vec<Revision>> = self
            .accepted
            .iter()
            .map(|p| {
                p.revisions
                    .iter()
                    .filter(|r| uncovered.contains(r))
                    .cloned()
                    .collect::<Vec<_>>()
            })
            .filter(|g| !g.is_empty())
            .collect();
        let pruned = if verdict == apply::Verdict::Realizable {
            prune::needed(&loaded, &base, &groups)?
        } else {
            prune::Pruned {
                kept: groups.concat(),
                left_out: Vec::new(),
            }
        };
        let kept: Vec<Revision> = covering
            .into_iter()
            .filter(|c| pruned.kept.contains(&c.revision))
            .map(redundant::Covering::annotated)
            .collect();
        let toml = self.written.task.is_some();
        let mut text = self.source.clone();
        if !decided.weakened.is_empty() {
            let parts: Vec<Part> = decided.weakened.iter().copied().collect();
            text = if toml {
                apply::without_formulas(&text, &self.written.game.origins, &parts, true)?
            } else {
                let lines: Vec<usize> = parts
                    .iter()
                    .filter_map(|p| self.written.game.origins.get(p).map(|o| o.line))
                    .collect();
                slugs_text::without_lines(
                    &text,
                    self.slugs_syntax().unwrap_or(Syntax::Prefix),
                    &lines,
                    &words::dropped_line,
                )
            };
        }
        text = if kept.is_empty() {
            apply::replace_verdict(&text, Some(verdict))
        } else if toml {
            apply::with_verdict(&text, &kept, Some(verdict))?
        } else {
            slugs_text::with_revisions(
                &text,
                self.slugs_syntax().unwrap_or(Syntax::Prefix),
                &kept,
                Some(verdict),
            )
        };
        Ok(Revised {
            text,
            left_out: pruned.left_out,
        })
    }

    /// The text [`Self::written_out`] writes: byte for byte what `specmend revise -o` and the
    /// UI's `w` write for the same decisions.
    ///
    /// # Errors
    /// As [`Self::written_out`].
    pub fn revised_text(&self) -> Result<String, crate::Error> {
        Ok(self.written_out()?.text)
    }

    /// The task with the accepted revisions and without the weakened guarantees, encoded and
    /// solved (cached until those decisions change): its report, the loaded task (its
    /// sections with the revisions), the game and the solution.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn solve(&mut self) -> Result<Solved, crate::Error> {
        let decided = self.decided();
        if let Some(s) = self.solved.as_ref().filter(|s| s.decided == decided) {
            return Ok(s.clone());
        }
        self.solved = None;
        let (loaded, game) = self.revised(&decided.revisions)?;
        let (mut report, solution) = check::solve(&loaded.game, &game)?;
        check::complete_report(&mut report, &loaded);
        let solved = Solved {
            decided,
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
        let mut d = diagnosis::diagnose_solved(
            &solved.loaded,
            &solved.game,
            &solved.solution,
            None,
            options,
        )?;
        weaken::renumbered(&mut d, &self.weakened_parts());
        Ok(d)
    }

    /// The task as written without the weakened guarantees, and its game: the encoded game
    /// restricted ([`SymbolicGame::restricted`]); without weakenings, both shared.
    fn restricted(&self) -> Result<(Arc<Loaded>, Arc<SymbolicGame>), crate::Error> {
        let dropped = self.weakened_parts();
        if dropped.is_empty() {
            return Ok((self.written.clone(), self.encoded.clone()));
        }
        let loaded = weaken::restricted_loaded(&self.written, &dropped);
        let game = self.encoded.restricted(&dropped)?;
        Ok((Arc::new(loaded), Arc::new(game)))
    }

    /// The loaded task and its game with `revisions` added (and the weakened guarantees
    /// left out): the task's sections get the formulas (so strategies name the revised
    /// guarantees), the game gets their BDDs. Without decisions, the task as written and its
    /// encoded game, shared.
    fn revised(
        &self,
        revisions: &[Revision],
    ) -> Result<(Arc<Loaded>, Arc<SymbolicGame>), crate::Error> {
        let (base_loaded, base_game) = self.restricted()?;
        if revisions.is_empty() {
            return Ok((base_loaded, base_game));
        }
        let mut loaded = base_loaded.as_ref().clone();
        let mut extension = Extension::default();
        for r in revisions {
            let f = crate::revision::judge::lowered(&base_loaded, r)?;
            let (list, added) = match r.kind {
                RevisionKind::EnvSafety => (&mut loaded.game.env_safety, &mut extension.env_safety),
                RevisionKind::SysSafety => (&mut loaded.game.sys_safety, &mut extension.sys_safety),
                RevisionKind::EnvLiveness => {
                    (&mut loaded.game.env_liveness, &mut extension.env_liveness)
                }
            };
            list.push(f.clone());
            added.push(f);
            if let Some((task, _)) = loaded.task.as_mut() {
                let located = crate::revision::judge::located(task, r)?;
                match r.kind {
                    RevisionKind::EnvSafety => task.env.safety.push(located),
                    RevisionKind::SysSafety => task.sys.safety.push(located),
                    RevisionKind::EnvLiveness => task.env.liveness.push(located),
                }
            }
        }
        let game = base_game.extended(&extension)?;
        Ok((Arc::new(loaded), Arc::new(game)))
    }
}

/// What a session writes ([`Session::written_out`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Revised {
    /// The text to write.
    pub text: String,
    /// Accepted formulas the final task does not need, left out of `text`.
    pub left_out: Vec<Revision>,
}

impl Revised {
    /// What to say about the formulas left out, if any.
    pub fn left_out_sentence(&self) -> Option<String> {
        (!self.left_out.is_empty()).then(|| prune::sentence(&self.left_out))
    }
}

/// Whether `candidate` was rejected already: every formula of it is in one of `rejected`.
/// The one test of "rejected" for every front end.
pub fn refused_by(rejected: &[Proposal], candidate: &Proposal) -> bool {
    !candidate.revisions.is_empty()
        && candidate.revisions.iter().all(|r| {
            rejected
                .iter()
                .any(|p| p.revisions.iter().any(|q| q.same_formula(r)))
        })
}
