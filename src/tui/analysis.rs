//! What the UI shows about one version of the task: the verdict, the round's proposed
//! revisions, a counterstrategy execution, and which map squares are deadlock, committed or
//! cut cells. Computed in the worker ([`super::worker`]), from the spec text and the
//! revisions the user has accepted so far (the paper's Algorithm 1, one round per change).
//!
//! A continuous model's analysis comes in two parts: the verdict and the deadlock zones
//! first ([`analyse`]), then the execution ([`Deferred::execution`]), whose environment
//! fixpoint takes longer than the check itself on the factory unicycle.

use crate::check::{self, CheckReport, Loaded};
use crate::compile::Geometry;
use crate::game::SymbolicGame;
use crate::revision::{Proposal, Revision, apply, propose, zone};
use crate::strategy::counter::{CounterError, Explorer};
use crate::strategy::trace::{self, Trace};
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// Largest counterstrategy the UI extracts whole; beyond it, executions are walked on demand.
const STATE_BUDGET: usize = 200_000;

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
    pub loaded: Loaded,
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
    /// The execution is still being computed ([`Deferred`]).
    pub pending: bool,
    /// Why an unrealizable task has no proposals, when more can be said than "none found".
    pub why_no_revisions: Option<String>,
    pub elapsed_ms: f64,
}

/// The second part of a continuous model's analysis.
pub struct Deferred {
    loaded: Loaded,
    symbolic: SymbolicGame,
    node_budget: usize,
}

/// The execution computed by [`Deferred::execution`].
pub struct Execution {
    pub trace: Option<Trace>,
    pub placed: Vec<PlacedStep>,
    pub counter: Option<Arc<Counter>>,
    pub note: Option<String>,
}

/// Analyses `source` (the file's text) with `accepted` revisions added. `stage` hears what is
/// being computed (the abstraction's progress included).
///
/// # Errors
/// A parse error (located), the node budget, cancellation, or a failure writing the
/// revisions in.
pub fn analyse(
    source: &str,
    path: &Path,
    accepted: &[Revision],
    node_budget: usize,
    stage: &dyn Fn(String),
) -> Result<(Analysis, Option<Deferred>), crate::Error> {
    let started = Instant::now();
    let text = if accepted.is_empty() {
        source.to_string()
    } else {
        match apply::with_revisions(source, accepted) {
            Ok(t) => t,
            Err(e) => {
                // The file itself is broken: the spec parser says where.
                check::load(source, path)?;
                return Err(e.into());
            }
        }
    };
    let loaded = check::load_with_progress(&text, path, &mut |done, total| {
        stage(format!("abstraction: {done} of {total} commands"));
        !crate::game::ops::cancel_requested()
    })?;
    stage("solving the game".into());
    let (mut report, symbolic, solution) = check::solved(&loaded.game, node_budget)?;
    check::complete_report(&mut report, &loaded);
    let mut analysis = Analysis {
        report,
        proposals: Vec::new(),
        trace: None,
        placed: Vec::new(),
        marks: BTreeMap::new(),
        note: None,
        workspace: loaded.task.as_ref().map(|(t, _)| t.workspace.clone()),
        counter: None,
        pending: false,
        why_no_revisions: None,
        elapsed_ms: 0.0,
    };
    let mut deferred = None;
    if !analysis.report.realizable {
        stage("finding revisions".into());
        if loaded.is_continuous() {
            let (proposals, stats) =
                zone::zone_proposals(&text, &loaded, &symbolic, &solution.win)?;
            if proposals.is_empty() && stats.input_zones == 0 {
                analysis.why_no_revisions = Some(zone::LIVELOCK_ONLY.to_string());
            }
            for p in &proposals {
                for cell in &p.cells {
                    if let Some(k) = square_of_name(cell) {
                        analysis.marks.insert(k, Mark::Committed);
                    }
                }
            }
            analysis.proposals = proposals;
            analysis.pending = true;
            deferred = Some(Deferred {
                loaded,
                symbolic,
                node_budget,
            });
        } else {
            drop(solution);
            grid_counterstrategy(&mut analysis, &text, loaded, symbolic, node_budget)?;
        }
    }
    analysis.elapsed_ms = started.elapsed().as_secs_f64() * 1000.0;
    Ok((analysis, deferred))
}

/// A grid task's counterstrategy, extracted whole: its deadlock, committed and cut cells, the
/// round's proposals and the shortest execution to show.
fn grid_counterstrategy(
    analysis: &mut Analysis,
    text: &str,
    loaded: Loaded,
    symbolic: SymbolicGame,
    node_budget: usize,
) -> Result<(), crate::Error> {
    let env = symbolic.solve_env()?;
    let mut explorer = match Explorer::new(Arc::new(symbolic), Arc::new(env), STATE_BUDGET) {
        Ok(e) => e,
        Err(CounterError::Game(g)) => return Err(g.into()),
        Err(e) => {
            analysis.note = Some(format!("no counterstrategy: {e}"));
            return Ok(());
        }
    };
    match explorer.expand_all() {
        Ok(()) => {}
        Err(CounterError::StateBudget(n)) => {
            // Too large to list: show one execution walked on demand, and no revisions.
            explorer.set_state_budget(usize::MAX);
            analysis.trace = trace::explored_trace(&loaded, &mut explorer, node_budget)?;
            analysis.note = Some(format!(
                "the counterstrategy has more than {n} states: revisions are not searched here (specmend revise does)"
            ));
            finish(analysis, loaded, explorer);
            return Ok(());
        }
        Err(e) => return Err(e.into()),
    }
    analysis.trace = trace::trace(&loaded, &mut explorer, node_budget)?;
    let cs = explorer.strategy();
    let deadlocks = propose::deadlock_proposals(text, &loaded, cs)?;
    if let Some((_, layout)) = &loaded.task {
        for s in cs.states.iter().filter(|s| s.deadlock) {
            analysis.marks.insert(s.values[layout.cell], Mark::Deadlock);
        }
        for c in propose::committed_cells(&loaded, cs) {
            analysis.marks.entry(c).or_insert(Mark::Committed);
        }
        if deadlocks.is_empty() {
            let cuts = crate::strategy::cuts::paper_cuts(&loaded, cs)?;
            for q in crate::strategy::cuts::cut_states(&cuts) {
                analysis
                    .marks
                    .entry(cs.states[q].values[layout.cell])
                    .or_insert(Mark::Cut);
            }
        }
    }
    analysis.proposals = if deadlocks.is_empty() {
        propose::livelock_proposal(text, &loaded, cs, &[])?
            .into_iter()
            .collect()
    } else {
        deadlocks
    };
    finish(analysis, loaded, explorer);
    Ok(())
}

/// Places the trace on the map and keeps the counterstrategy for the play mode.
fn finish(analysis: &mut Analysis, loaded: Loaded, explorer: Explorer) {
    let (placed, counter) = placed_and_kept(analysis.trace.as_ref(), loaded, explorer);
    analysis.placed = placed;
    analysis.counter = Some(counter);
}

fn placed_and_kept(
    trace: Option<&Trace>,
    loaded: Loaded,
    explorer: Explorer,
) -> (Vec<PlacedStep>, Arc<Counter>) {
    let placed = trace.map_or_else(Vec::new, |t| {
        t.steps
            .iter()
            .map(|step| place(&loaded, explorer.strategy(), step.state))
            .collect()
    });
    let counter = Arc::new(Counter {
        loaded,
        explorer: Mutex::new(explorer),
    });
    (placed, counter)
}

impl Deferred {
    /// The environment's fixpoint, then one execution walked on demand (a continuous model's
    /// counterstrategy is far too large to list).
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn execution(self) -> Result<Execution, crate::Error> {
        let env = self.symbolic.solve_env()?;
        let mut explorer = match Explorer::new(Arc::new(self.symbolic), Arc::new(env), usize::MAX) {
            Ok(e) => e,
            Err(CounterError::Game(g)) => return Err(g.into()),
            Err(e) => {
                return Ok(Execution {
                    trace: None,
                    placed: Vec::new(),
                    counter: None,
                    note: Some(format!("no counterstrategy: {e}")),
                });
            }
        };
        let trace = trace::explored_trace(&self.loaded, &mut explorer, self.node_budget)?;
        let note = trace
            .is_none()
            .then(|| "no execution found within the walk's limit".to_string());
        let (placed, counter) = placed_and_kept(trace.as_ref(), self.loaded, explorer);
        Ok(Execution {
            trace,
            placed,
            counter: Some(counter),
            note,
        })
    }
}

impl Analysis {
    /// Adds the second part of a continuous model's analysis.
    pub fn add(&mut self, execution: Execution) {
        // Where the execution's deadlock happens (the zones mark only where it is forced).
        if let Some(trace) = &execution.trace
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
    let Some((task, layout)) = &loaded.task else {
        return PlacedStep {
            square: None,
            inputs_on,
            heading: None,
        };
    };
    let cell = state.values[layout.cell];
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

/// `x12` → square 11.
fn square_of_name(name: &str) -> Option<u32> {
    name.strip_prefix('x')?.parse::<u32>().ok()?.checked_sub(1)
}
