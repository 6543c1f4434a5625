//! The sizes a task may ask of the abstraction, checked while the spec is read, before
//! anything is built: a typo in `slip`, `mu` or `tau` is an error at that key, naming what
//! to change, rather than an hour of computing or a failed allocation (docs/FORMAT.md,
//! "Limits"). Each limit is far above every task in `specs/` and the tests, and far below what
//! would take more than a few seconds or a few hundred megabytes to build.

use super::report::Diagnostic;

/// Most moves of a grid robot, counted with their landing cells: free cells × commands ×
/// (`slip` + 1). A 1000×1000 map with all five commands and no slip has 5,000,000.
pub const MAX_GRID_MOVES: u64 = 20_000_000;

/// Most commands of a continuous model: the points of the input grid `[U]μ`.
pub const MAX_COMMANDS: u64 = 10_000;

/// Most rows of a continuous model's successor table: commands × the values of the internal
/// coordinates (the headings of a unicycle, the velocity cells of a double integrator). The
/// paper's factory unicycle has 33 × 42.
pub const MAX_TABLE: u64 = 1_000_000;

/// Most integration steps (of [`crate::abstraction::dynamics::integrate::STEP`]) the
/// abstraction takes in all: one flow of `τ` per table row. The factory unicycle takes
/// 485,100 (about 0.1 s); one step costs some hundred nanoseconds, so the limit is a few
/// seconds of integration.
pub const MAX_INTEGRATION_STEPS: u64 = 10_000_000;

/// A grid's `slip` (at `span`): the moves it makes within [`MAX_GRID_MOVES`]. A move lands on
/// at most as many cells as the map's longest side (a slip past that makes every move leave
/// the map, which is allowed: the command is then never available).
pub(crate) fn grid_slip(
    span: super::ast::Span,
    slip: u32,
    (rows, cols): (usize, usize),
    free_cells: usize,
    commands: usize,
) -> Result<(), Diagnostic> {
    let landing = (u64::from(slip) + 1).min(rows.max(cols) as u64);
    let moves = free_cells as u64 * commands as u64 * landing;
    if moves > MAX_GRID_MOVES {
        let most =
            (MAX_GRID_MOVES / (free_cells as u64 * commands as u64).max(1)).saturating_sub(1);
        return Err(Diagnostic::new(
            span,
            format!(
                "`slip = {slip}` makes {moves} moves ({free_cells} free cells × {commands} \
                 commands × {landing} landing cells); at most {MAX_GRID_MOVES} are supported"
            ),
        )
        .note(format!(
            "lower `slip` to at most {most}, or use a smaller map"
        )));
    }
    Ok(())
}

/// The input grid: one count per input (`⌊(hi − lo)/μ⌋ + 1`), checked against
/// [`MAX_COMMANDS`] and, with `internal` values of the internal coordinates, [`MAX_TABLE`]; the
/// error is at `mu` (`span`) and says how far to raise it.
pub(crate) fn input_grid(
    span: super::ast::Span,
    mu: &[f64],
    per_input: &[f64],
    internal: f64,
) -> Result<f64, Diagnostic> {
    let commands: f64 = per_input.iter().product();
    // A uniform factor on every μ that brings the product down to `limit`.
    let raise = |limit: f64| {
        let factor = (commands / limit).powf(1.0 / per_input.len() as f64);
        mu.iter()
            .map(|m| format!("{:.3}", m * factor * 1.01))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if commands > MAX_COMMANDS as f64 {
        return Err(Diagnostic::new(
            span,
            format!(
                "`mu` makes {commands:.0} commands (an input grid of {}); at most {MAX_COMMANDS} \
                 are supported",
                counts(per_input)
            ),
        )
        .note(raise_mu(&raise(MAX_COMMANDS as f64))));
    }
    let table = commands * internal;
    if table > MAX_TABLE as f64 {
        return Err(Diagnostic::new(
            span,
            format!(
                "`mu` and `eta` make a successor table of {table:.0} rows ({commands:.0} \
                 commands × {internal:.0} heading or velocity cells); at most {MAX_TABLE} are \
                 supported"
            ),
        )
        .note(format!(
            "{}, or raise the heading/velocity entries of `eta`",
            raise_mu(&raise(MAX_TABLE as f64 / internal))
        )));
    }
    Ok(commands)
}

/// The integration the abstraction does: `⌈τ / step⌉` steps for each of `rows` table rows,
/// within [`MAX_INTEGRATION_STEPS`]; the error is at `tau` (`span`).
pub(crate) fn integration(
    span: super::ast::Span,
    tau: f64,
    step: f64,
    rows: f64,
) -> Result<(), Diagnostic> {
    let per_row = (tau / step).ceil().max(1.0);
    let total = per_row * rows;
    if total > MAX_INTEGRATION_STEPS as f64 {
        let most = MAX_INTEGRATION_STEPS as f64 / rows * step;
        return Err(Diagnostic::new(
            span,
            format!(
                "`tau = {tau}` needs {total:.3e} integration steps ({per_row:.0} steps of {step} s \
                 for each of {rows:.0} commands × heading or velocity cells); at most {:.0e} are \
                 supported",
                MAX_INTEGRATION_STEPS as f64
            ),
        )
        .note(format!(
            "lower `tau` to at most {most:.3} s (or make the input grid coarser with a larger `mu`)"
        )));
    }
    Ok(())
}

/// Most entries of one formula list (`[env] safety`, `[sys] liveness`, …). Each liveness entry
/// is a goal of the GR(1) fixpoint, which visits every goal in every round: 10⁶ entries ran
/// for minutes. Far above any hand-written task.
pub const MAX_ENTRIES: usize = 10_000;

/// The error at the first entry past [`MAX_ENTRIES`] of `list` (`[sys] liveness`).
pub(crate) fn too_many_entries(span: super::ast::Span, list: &str, count: usize) -> Diagnostic {
    Diagnostic::new(
        span,
        format!("{list} has {count} entries; at most {MAX_ENTRIES} are supported"),
    )
    .note(format!(
        "this is entry {}: combine entries (an array of safety entries is their conjunction), \
         or split the task",
        MAX_ENTRIES + 1
    ))
}

fn counts(per_input: &[f64]) -> String {
    per_input
        .iter()
        .map(|n| format!("{n:.0}"))
        .collect::<Vec<_>>()
        .join(" × ")
}

/// "raise `mu` to about [0.009, 0.009]".
fn raise_mu(to: &str) -> String {
    format!("raise `mu` to about [{to}]")
}
