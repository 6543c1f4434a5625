//! What the UI shows about one version of the task: the verdict, the round's proposed
//! revisions, a counterstrategy execution, which map squares are deadlock, committed or
//! cut cells, and, when no revision applies, the round's diagnosis ([`super::why`]).
//! Computed in the worker ([`super::worker`]) by the library's [`Session`] (the paper's
//! Algorithm 1, one round per change of the accepted revisions), and placed on the map here.
//!
//! A realizable task's analysis comes with an execution of its controller instead
//! ([`controller`]).
//!
//! A continuous model's analysis comes in two parts: the verdict and the deadlock zones
//! first ([`analyse`]), then the execution ([`Deferred::execution`]), whose environment
//! fixpoint takes longer than the check itself on the factory unicycle.

use crate::check::{CheckReport, Loaded};
use crate::ir::lower::Geometry;
use crate::revision::Proposal;
use crate::session::{Limits, Round, Session, Weakening};
use crate::strategy::counter::Explorer;
use crate::strategy::trace::{self, Trace};
use crate::tui::why::Why;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::Instant;

pub mod controller;

pub use controller::{Controller, ControllerRun, ControllerStep};

/// A highlight of one map square, in increasing priority.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Mark {
    /// A cut state's cell (livelock, the paper's blue).
    Cut,
    /// A deadlock-committed cell (the paper's yellow).
    Committed,
    /// A deadlock state's cell.
    Deadlock,
}

/// One step of the shown execution, placed on the map.
#[derive(Clone, Debug, PartialEq)]
pub struct PlacedStep {
    /// Map square (grids: the cell; continuous models: the square holding the centre).
    pub square: Option<u32>,
    /// Whether any input is on at this step (the paper's red; green when all are off).
    pub inputs_on: bool,
    /// The robot's direction of travel (continuous models), radians from +x.
    pub heading: Option<f64>,
}

/// The counterstrategy and the game it was read from: the play mode walks it, expanding the
/// states it reaches.
pub struct Counter {
    pub loaded: Arc<Loaded>,
    pub explorer: Mutex<Explorer>,
}

/// What lives in one map square (the cell panel).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SquareFacts {
    /// Abstraction cells whose centre lies in the square (continuous models; a grid cell is
    /// its square).
    pub abstract_cells: Option<usize>,
    /// Counterstrategy states at the square: all listed, and of the expanded ones the
    /// deadlocks and the cut states.
    pub states: usize,
    pub expanded: usize,
    pub deadlocks: usize,
    pub cuts: usize,
}

impl Counter {
    /// Where counterstrategy state `id` puts the robot on the map.
    pub fn place(&self, id: usize) -> PlacedStep {
        let explorer = self
            .explorer
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        place(&self.loaded, explorer.strategy(), id)
    }

    /// The abstraction cells and counterstrategy states in map square `square`.
    pub fn square_facts(&self, square: u32) -> SquareFacts {
        let explorer = self
            .explorer
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let cs = explorer.strategy();
        let mut facts = SquareFacts::default();
        if let Some((task, layout)) = &self.loaded.task
            && let Geometry::Continuous(grid) = &layout.geometry
        {
            facts.abstract_cells = Some(
                crate::abstraction::continuous::square_cells(&task.workspace, grid, square).len(),
            );
        }
        for s in &cs.states {
            if place(&self.loaded, cs, s.id).square != Some(square) {
                continue;
            }
            facts.states += 1;
            if s.expanded {
                facts.expanded += 1;
                facts.deadlocks += usize::from(s.deadlock);
                facts.cuts += usize::from(s.cut);
            }
        }
        facts
    }
}

/// The analysis of one version of the task.
#[derive(Clone)]
pub struct Analysis {
    pub report: CheckReport,
    /// The round's proposals (empty when realizable, or when none is found).
    pub proposals: Vec<Proposal>,
    pub trace: Option<Trace>,
    pub placed: Vec<PlacedStep>,
    pub marks: BTreeMap<u32, Mark>,
    /// Why there is no trace, when there is none but the task is unrealizable.
    pub note: Option<String>,
    /// The workspace to draw (`None` for slugs files).
    pub workspace: Option<crate::spec::Workspace>,
    pub counter: Option<Arc<Counter>>,
    /// A realizable task's controller, for the play as the environment.
    pub controller: Option<Arc<Controller>>,
    /// An execution of that controller (its steps are `placed` on the map).
    pub run: Option<ControllerRun>,
    /// The execution is still being computed ([`Deferred`]).
    pub pending: bool,
    /// Why an unrealizable task has no proposals, when more can be said than "none found".
    pub why_no_revisions: Option<String>,
    /// The round's diagnosis (an unrealizable round without proposals: the robot is to
    /// blame, or the paper's revisions found nothing), placed on the map: the why view.
    pub why: Option<Why>,
    /// Which round of Algorithm 1 this is, as the session counts them ([`Round::number`]).
    pub round: usize,
    /// The decisions it was computed with, as the session holds them.
    pub decisions: Decisions,
    /// The spec's text with those revisions written in, as `specmend revise -o` writes it
    /// ([`Session::revised_text`], computed on the worker): what `w` writes. The error as the
    /// user should read it, when the revisions cannot be written into the text.
    pub revised_text: Result<Arc<str>, String>,
    pub elapsed_ms: f64,
}

/// The user's decisions a job carries, which the session is given before its round: the
/// proposals accepted (in order) and rejected, and the guarantees dropped (weakening, when
/// the robot is to blame).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Decisions {
    pub accepted: Vec<Proposal>,
    pub rejected: Vec<Proposal>,
    pub weakened: Vec<Weakening>,
}

/// What the worker keeps between jobs: the [`Session`] of the file's current text, so a
/// toggled revision extends the solved game instead of reading the task (and building a
/// continuous model's abstraction) again.
#[derive(Default)]
pub struct Analyst {
    session: Option<Session>,
}

/// The second part of a continuous model's analysis: the session, whose last round's
/// execution is still to be walked.
pub struct Deferred {
    session: Session,
}

/// The execution computed by [`Deferred::execution`].
pub struct Execution {
    pub trace: Option<Trace>,
    pub placed: Vec<PlacedStep>,
    pub counter: Option<Arc<Counter>>,
    pub note: Option<String>,
}

impl Analyst {
    /// One round of the session for `source` with the user's `decisions` (accepted revisions,
    /// rejected ones never proposed again, dropped guarantees), opening a new session
    /// when the text, the path or the budget changed. `control` cancels the job. A grid task's
    /// execution comes with it; a continuous model's is [`Self::execution`].
    ///
    /// # Errors
    /// A parse error (located), the node budget, or cancellation.
    pub fn analyse(
        &mut self,
        source: &str,
        path: &Path,
        decisions: &Decisions,
        limits: Limits,
        stage: &dyn Fn(String),
    ) -> Result<Analysis, crate::Error> {
        let started = Instant::now();
        let reusable = self.session.as_ref().is_some_and(|s| {
            s.source() == source
                && s.path() == path
                && s.limits().node_budget == limits.node_budget
                && s.limits().state_budget == limits.state_budget
        });
        match self.session.as_mut() {
            Some(session) if reusable => session.set_control(limits.control),
            _ => {
                self.session = None;
                let session = Session::open(
                    source.to_string(),
                    path.to_path_buf(),
                    limits,
                    &mut |done, total| stage(format!("abstraction: {done} of {total} commands")),
                )?;
                self.session = Some(session);
            }
        }
        let session = self.session.as_mut().ok_or(crate::Error::NotATask)?;
        session.set_decisions(decisions.accepted.clone(), decisions.rejected.clone());
        session.set_weakened(decisions.weakened.clone());
        let round = session.round(&|what| stage(what.to_string()))?;
        let mut analysis = of_round(session.written(), round);
        analysis.decisions = Decisions {
            accepted: session.accepted().to_vec(),
            rejected: session.rejected().to_vec(),
            weakened: session.weakened().to_vec(),
        };
        analysis.revised_text = session
            .revised_text()
            .map(Arc::from)
            .map_err(|e| e.to_string());
        if analysis.report.realizable && analysis.report.vacuous {
            // Realizable only because the robot can make the environment break its
            // assumptions: the why view says which ones (the round itself diagnoses only
            // unrealizable tasks).
            stage("finding the assumptions the robot can break".into());
            let d = session.diagnose(crate::diagnosis::Options::default())?;
            let task = session.written().task.as_ref().map(|(task, _)| task);
            analysis.why = Some(Why::new(d, task));
        }
        if !analysis.report.realizable && analysis.why.is_none() && session.written().task.is_none()
        {
            // A file without a map (slugs, Spectra): its revisions are mined assumptions, and
            // the core says which of its own lines conflict; the why view (`y`) shows it
            // beside the revisions, as `specmend why` does.
            stage("finding the lines that conflict".into());
            let d = session.diagnose(crate::diagnosis::Options::default())?;
            analysis.why = Some(Why::new(d, None));
        }
        if analysis.report.realizable {
            let solved = session.solve()?;
            let controller = Controller::new(solved.loaded, solved.game, solved.solution);
            analysis.drive(Arc::new(controller));
        } else if !analysis.pending {
            let execution = session.execution()?;
            analysis.add(placed(execution));
        }
        analysis.elapsed_ms = started.elapsed().as_secs_f64() * 1000.0;
        Ok(analysis)
    }

    /// The execution of the last round, walked on demand (a continuous model's).
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn execution(&mut self) -> Result<Execution, crate::Error> {
        let session = self.session.as_mut().ok_or(crate::Error::NotATask)?;
        Ok(placed(session.execution()?))
    }
}

/// Analyses `source` (the file's text) with `accepted` proposals in a session of its own:
/// [`Analyst::analyse`] for one job. `stage` hears what is being computed.
///
/// # Errors
/// A parse error (located), the node budget, or cancellation.
pub fn analyse(
    source: &str,
    path: &Path,
    accepted: &[Proposal],
    node_budget: usize,
    stage: &dyn Fn(String),
) -> Result<(Analysis, Option<Deferred>), crate::Error> {
    let mut analyst = Analyst::default();
    let limits = Limits::new(node_budget, crate::session::DEFAULT_STATE_BUDGET);
    let decisions = Decisions {
        accepted: accepted.to_vec(),
        ..Decisions::default()
    };
    let analysis = analyst.analyse(source, path, &decisions, limits, stage)?;
    let deferred = if analysis.pending {
        analyst.session.map(|session| Deferred { session })
    } else {
        None
    };
    Ok((analysis, deferred))
}

/// The verdict, proposals, marks and diagnosis of a round.
fn of_round(written: &crate::check::Loaded, round: Round) -> Analysis {
    let mut marks = BTreeMap::new();
    for &c in &round.deadlock_cells {
        marks.insert(c, Mark::Deadlock);
    }
    for &c in &round.committed_cells {
        marks.entry(c).or_insert(Mark::Committed);
    }
    for &c in &round.cut_cells {
        marks.entry(c).or_insert(Mark::Cut);
    }
    let pending = !round.report.realizable && written.is_continuous();
    let number = round.number;
    Analysis {
        pending,
        report: round.report,
        proposals: round.proposals,
        trace: None,
        placed: Vec::new(),
        marks,
        note: None,
        workspace: written.task.as_ref().map(|(t, _)| t.workspace.clone()),
        counter: None,
        controller: None,
        run: None,
        why_no_revisions: round.why_none,
        why: round
            .diagnosis
            .map(|d| Why::new(d, written.task.as_ref().map(|(task, _)| task))),
        round: number,
        decisions: Decisions::default(),
        revised_text: Err("not computed".into()),
        elapsed_ms: 0.0,
    }
}

/// An execution placed on the map, with the counterstrategy kept for the play mode.
fn placed(execution: Option<crate::session::Execution>) -> Execution {
    let Some(execution) = execution else {
        return Execution {
            trace: None,
            placed: Vec::new(),
            counter: None,
            note: None,
        };
    };
    let crate::session::Execution {
        trace,
        loaded,
        explorer,
        note,
    } = execution;
    let Some(explorer) = explorer else {
        return Execution {
            trace,
            placed: Vec::new(),
            counter: None,
            note,
        };
    };
    let placed = trace.as_ref().map_or_else(Vec::new, |t| {
        t.steps
            .iter()
            .map(|step| place(&loaded, explorer.strategy(), step.state))
            .collect()
    });
    let counter = Arc::new(Counter {
        loaded,
        explorer: Mutex::new(explorer),
    });
    Execution {
        trace,
        placed,
        counter: Some(counter),
        note,
    }
}

impl Deferred {
    /// The environment's fixpoint, then one execution walked on demand (a continuous model's
    /// counterstrategy is far too large to list).
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn execution(mut self) -> Result<Execution, crate::Error> {
        Ok(placed(self.session.execution()?))
    }
}

impl Analysis {
    /// Adds a realizable task's controller and its execution (or why there is none).
    pub fn drive(&mut self, controller: Arc<Controller>) {
        match controller.run() {
            Ok(run) => {
                self.placed = run.steps.iter().map(|s| s.placed.clone()).collect();
                self.run = Some(run);
            }
            Err(e) => self.note = Some(format!("no controller execution: {e}")),
        }
        self.controller = Some(controller);
    }

    /// Adds the execution (the second part of a continuous model's analysis).
    pub fn add(&mut self, execution: Execution) {
        // Where the execution's deadlock happens (the zones mark only where it is forced).
        if self.pending
            && let Some(trace) = &execution.trace
            && matches!(trace.ending, trace::Ending::Deadlock { .. })
            && let Some(square) = execution.placed.last().and_then(|p| p.square)
        {
            self.marks.insert(square, Mark::Deadlock);
        }
        self.trace = execution.trace;
        self.placed = execution.placed;
        self.counter = execution.counter;
        self.note = execution.note;
        self.pending = false;
    }
}

/// Where counterstrategy state `id` puts the robot on the map.
fn place(loaded: &Loaded, cs: &crate::strategy::counter::CounterStrategy, id: usize) -> PlacedStep {
    let state = &cs.states[id];
    let inputs_on = cs.input_vars.iter().any(|&v| state.values[v] != 0);
    place_values(loaded, &state.values, inputs_on)
}

/// Where the position `values` (one value per game variable) puts the robot on the map.
fn place_values(loaded: &Loaded, values: &[u32], inputs_on: bool) -> PlacedStep {
    let Some((task, layout)) = &loaded.task else {
        return PlacedStep {
            square: None,
            inputs_on,
            heading: None,
        };
    };
    let cell = values[layout.cell];
    match &layout.geometry {
        Geometry::Continuous(grid) => {
            let centre = grid.centre(cell);
            PlacedStep {
                square: crate::abstraction::continuous::StateGrid::map_square(
                    &task.workspace,
                    centre[0],
                    centre[1],
                ),
                inputs_on,
                heading: grid.heading(cell),
            }
        }
        Geometry::Grid => PlacedStep {
            square: Some(cell),
            inputs_on,
            heading: None,
        },
    }
}
