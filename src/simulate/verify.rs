//! The checks of one simulated step, independent of how the step was produced (so a step can
//! be perturbed by hand and checked):
//!
//! 1. the new cell is one the abstraction predicted ([`Step::predicted`]), and the explicit
//!    move table ([`crate::ir::logic::MoveTable::successors`]) agrees with that prediction;
//! 2. at every integration step the state lies in the workspace and off obstacles;
//! 3. every `[sys] safety` formula holds on the true positions: unprimed regions at the
//!    sample `ξ(kτ)`, primed regions at every integration step `ξ(t)`, `t ∈ (kτ, (k+1)τ]`;
//!    inputs `x_k` / `x_{k+1}`; cell names and `near(...)` on the abstract cells `y_k` /
//!    `y_{k+1}` (they name abstract states). The formula is the one written in the file, not
//!    its ε-strengthened form: this is what the strengthening (eq. (epsformula)) must
//!    guarantee.

use super::World;
use super::eval::{eval_expr, names_of};
use super::run::Step;
use crate::spec::{Located, Symbol};

/// Most predicted cells listed in a message.
const MAX_LISTED: usize = 6;

/// A broken check: a bug in the abstraction, the controller, or the strengthening.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Violation {
    /// The step `k → k+1` it happened in.
    pub step: usize,
    /// When, seconds.
    pub time: f64,
    /// The continuous state then.
    pub state: Vec<f64>,
    /// `abstraction`, `workspace`, `obstacle` or `safety`.
    pub check: &'static str,
    pub expected: String,
    pub actual: String,
}

impl Violation {
    /// The loud multi-line report of one violation.
    pub fn render(&self, world: &World<'_>) -> String {
        format!(
            "VIOLATION ({}) at step {} (t = {:.3} s), state {}\n  expected: {}\n  actual:   {}",
            self.check,
            self.step,
            self.time,
            world.state_label(&self.state),
            self.expected,
            self.actual
        )
    }
}

/// Checks steps of one world.
pub struct Verifier<'w, 'a> {
    world: &'w World<'a>,
    safety: &'w [Located],
    /// Abstract names (cells, `near`) the safety formulas mention.
    symbols: Vec<(Symbol, bool)>,
}

impl<'w, 'a> Verifier<'w, 'a> {
    pub fn new(world: &'w World<'a>) -> Self {
        let safety = world.task.sys.safety.as_slice();
        let mut symbols: Vec<(Symbol, bool)> = Vec::new();
        for l in safety {
            for key in names_of(&l.expr) {
                let concrete = matches!(key.0, Symbol::Input(_) | Symbol::Region(_));
                if !concrete && !symbols.contains(&key) {
                    symbols.push(key);
                }
            }
        }
        Verifier {
            world,
            safety,
            symbols,
        }
    }

    /// Every violation in `step` (at most one per check and formula: the first instant).
    ///
    /// Cost: `τ / h` points × (workspace test + every safety formula).
    pub fn check(&self, step: &Step) -> Vec<Violation> {
        let mut out = self.abstraction(step);
        let w = self.world;
        let k = step.from.k;
        let mut values = w.step_values(&step.from, &step.to, &self.symbols);
        let mut outside = false;
        let mut hit = false;
        let mut broken = vec![false; self.safety.len()];
        for (t, p) in step.points() {
            let (x, y) = (p[0], p[1]);
            let violation = |check, expected: String, actual: String| Violation {
                step: k,
                time: t,
                state: p.to_vec(),
                check,
                expected,
                actual,
            };
            if !outside && !w.inside(x, y) {
                outside = true;
                let (ew, eh) = w.grid.extent;
                out.push(violation(
                    "workspace",
                    format!("the position stays in the workspace [0, {ew}] × [0, {eh}] m"),
                    format!("({x:.4}, {y:.4}) is outside it"),
                ));
            }
            if !hit && let Some(square) = w.obstacle_at(x, y) {
                hit = true;
                out.push(violation(
                    "obstacle",
                    "the position stays off obstacles".into(),
                    format!("({x:.4}, {y:.4}) is inside obstacle square x{}", square + 1),
                ));
            }
            values.regions[1] = w.regions_at(x, y);
            for (i, l) in self.safety.iter().enumerate() {
                if broken[i] {
                    continue;
                }
                if !eval_expr(&l.expr, &mut |s, primed| values.get(s, primed)) {
                    broken[i] = true;
                    let names: Vec<String> = names_of(&l.expr)
                        .into_iter()
                        .map(|(s, primed)| {
                            let v = values.get(s, primed);
                            format!("{}={}", w.symbol_name(s, primed), u8::from(v))
                        })
                        .collect();
                    out.push(violation(
                        "safety",
                        format!(
                            "sys safety `{}` holds at every integration step of the step",
                            l.text
                        ),
                        format!("it is false here, with {}", names.join(" ")),
                    ));
                }
            }
        }
        out
    }

    /// Check 1: the cell is in the grid, predicted, and the move table agrees.
    fn abstraction(&self, step: &Step) -> Vec<Violation> {
        let w = self.world;
        let from_cell = step.from.position[w.layout.cell];
        let command = step.command(w);
        let violation = |expected: String, actual: String| Violation {
            step: step.from.k,
            time: step.to.time,
            state: step.to.state.clone(),
            check: "abstraction",
            expected,
            actual,
        };
        let what = format!(
            "command ({}) from cell {}",
            w.grid.command_label(command),
            w.grid.label(from_cell)
        );
        let mut out = Vec::new();
        let Some(cell) = step.cell else {
            out.push(violation(
                format!("after {what}: a state inside the state grid"),
                "the state left the grid".into(),
            ));
            return out;
        };
        if !step.predicted.contains(&cell) {
            let mut listed: Vec<String> = step
                .predicted
                .iter()
                .take(MAX_LISTED)
                .map(|&c| w.grid.label(c))
                .collect();
            if step.predicted.len() > MAX_LISTED {
                listed.push(format!("and {} more", step.predicted.len() - MAX_LISTED));
            }
            out.push(violation(
                format!(
                    "after {what}: one of the {} predicted cells {}",
                    step.predicted.len(),
                    listed.join(", ")
                ),
                format!("cell {}", w.grid.label(cell)),
            ));
        }
        let table = w
            .game
            .motion
            .as_ref()
            .and_then(|m| m.moves.successors(from_cell, command));
        let mut predicted = step.predicted.clone();
        predicted.sort_unstable();
        if table.as_ref() != Some(&predicted) {
            out.push(violation(
                format!("the move table's successors of {what} are the controller's prediction"),
                match table {
                    None => "the move table does not allow the command there".into(),
                    Some(t) => format!(
                        "the table has {} successors, the prediction {}",
                        t.len(),
                        predicted.len()
                    ),
                },
            ));
        }
        out
    }
}
