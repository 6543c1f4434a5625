//! What the UI shows about one version of the task: the verdict, the round's proposed
//! revisions, a counterstrategy execution, and which map squares are deadlock, committed or
//! cut cells. Computed in the worker ([`super::worker`]), from the spec text and the
//! revisions the user has accepted so far (the paper's Algorithm 1, one round per change).

use crate::check::{self, CheckReport, DEFAULT_NODE_BUDGET, Loaded};
use crate::compile::Geometry;
use crate::revision::{Proposal, Revision, apply, livelock, propose, zone};
use crate::strategy::counter::CounterStrategy;
use crate::strategy::trace::Trace;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

/// Largest counterstrategy the UI extracts (continuous models use the symbolic path).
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
    /// The counterstrategy and the game it was read from (grid tasks): the play mode walks it.
    pub counter: Option<Arc<(Loaded, CounterStrategy)>>,
    pub elapsed_ms: f64,
}

/// Analyses `source` (the file's text) with `accepted` revisions added.
///
/// # Errors
/// A parse error (located), the node budget, or a failure writing the revisions in.
pub fn analyse(source: &str, path: &Path, accepted: &[Revision]) -> Result<Analysis, crate::Error> {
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
    let loaded = check::load(&text, path)?;
    let (mut report, symbolic, solution) = check::solved(&loaded.game, DEFAULT_NODE_BUDGET)?;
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
        elapsed_ms: 0.0,
    };
    if analysis.report.realizable {
        analysis.elapsed_ms = started.elapsed().as_secs_f64() * 1000.0;
        return Ok(analysis);
    }
    let continuous = loaded
        .task
        .as_ref()
        .is_some_and(|(_, l)| matches!(l.geometry, Geometry::Continuous(_)));
    if continuous {
        let (proposals, _) = zone::zone_proposals(&text, &loaded, &symbolic, &solution.win)?;
        for p in &proposals {
            for cell in &p.cells {
                if let Some(k) = square_of_name(cell) {
                    analysis.marks.insert(k, Mark::Committed);
                }
            }
        }
        analysis.proposals = proposals;
        analysis.note = Some(
            "continuous model: the deadlock zones are shown; explicit executions are too large to list"
                .into(),
        );
    } else {
        drop((symbolic, solution));
        match check::counterstrategy(&loaded, DEFAULT_NODE_BUDGET, STATE_BUDGET) {
            Ok(cs) => {
                let deadlocks = propose::deadlock_proposals(&text, &loaded, &cs)?;
                if let Some((_, layout)) = &loaded.task {
                    for s in cs.states.iter().filter(|s| s.deadlock) {
                        analysis.marks.insert(s.values[layout.cell], Mark::Deadlock);
                    }
                    for c in propose::committed_cells(&loaded, &cs) {
                        analysis.marks.entry(c).or_insert(Mark::Committed);
                    }
                    if deadlocks.is_empty() {
                        let cuts = livelock::paper_cuts(&loaded, &cs)?;
                        for q in livelock::cut_states(&cuts) {
                            analysis
                                .marks
                                .entry(cs.states[q].values[layout.cell])
                                .or_insert(Mark::Cut);
                        }
                    }
                }
                analysis.proposals = if deadlocks.is_empty() {
                    propose::livelock_proposal(&text, &loaded, &cs, &[])?
                        .into_iter()
                        .collect()
                } else {
                    deadlocks
                };
                analysis.trace = crate::strategy::trace::trace(&loaded, &cs, DEFAULT_NODE_BUDGET)?;
                if let (Some(t), Some((_, layout))) = (&analysis.trace, &loaded.task) {
                    analysis.placed = t
                        .steps
                        .iter()
                        .map(|step| PlacedStep {
                            square: Some(cs.states[step.state].values[layout.cell]),
                            inputs_on: step.inputs.iter().any(|(_, v)| *v),
                        })
                        .collect();
                }
                analysis.counter = Some(Arc::new((loaded, cs)));
            }
            Err(e) => analysis.note = Some(format!("no counterstrategy: {e}")),
        }
    }
    analysis.elapsed_ms = started.elapsed().as_secs_f64() * 1000.0;
    Ok(analysis)
}

/// `x12` → square 11.
fn square_of_name(name: &str) -> Option<u32> {
    name.strip_prefix('x')?.parse::<u32>().ok()?.checked_sub(1)
}
