//! Spec files (docs/FORMAT.md): TOML in, a resolved [`Task`] out, with caret errors.

pub mod ast;
mod continuous;
mod formula;
pub mod limits;
mod load;
mod names;
mod report;
mod robot;
mod sections;
mod value;
mod workspace;

pub use ast::*;

use std::path::Path;

pub use formula::MAX_DEPTH as MAX_FORMULA_DEPTH;
pub use workspace::MAX_CELLS;

/// A spec file that cannot be read: where, and what was expected (rendered with the line and
/// a caret, as every reader's errors are).
pub type SpecError = crate::diagnostic::SourceError;

/// Reads a task from the text of a spec file; `path` is only used in messages.
///
/// Checks, in order: TOML syntax, the keys and types of every table, the map and regions,
/// the robot, the names (a name that means two things is an error where it is declared),
/// then each formula: syntax, names, and what its section may mention (docs/SEMANTICS.md).
/// Limits: maps of at most [`MAX_CELLS`] cells, formula trees at most [`MAX_FORMULA_DEPTH`]
/// deep. Never panics; cost is linear in the file's size (times the map size for regions).
///
/// # Errors
/// The first problem found, located in the file.
pub fn parse(source: &str, path: &Path) -> Result<(Task, Vec<Warning>), SpecError> {
    let shown = path.display().to_string();
    match load::task(source) {
        Ok((task, warnings)) => Ok((
            task,
            warnings
                .iter()
                .map(|w| report::warning(source, &shown, w))
                .collect(),
        )),
        Err(d) => Err(report::error(source, &shown, &d)),
    }
}

/// One formula written against `task`'s names (a revision the tool proposes), resolved as a
/// formula of the file would be; errors are located in `text` itself.
///
/// # Errors
/// Text that is not a formula over the task's names.
pub fn formula_of(task: &Task, text: &str) -> Result<Located, SpecError> {
    let regions: Vec<(String, Span)> = task
        .workspace
        .regions
        .iter()
        .map(|r| (r.name.clone(), Span::default()))
        .collect();
    let inputs: Vec<(String, Span)> = task
        .inputs
        .iter()
        .map(|n| (n.clone(), Span::default()))
        .collect();
    let commands = match &task.robot {
        Robot::Grid(grid) => grid.commands.clone(),
        Robot::Continuous(_) => Vec::new(),
    };
    let cells = task.workspace.rows * task.workspace.cols;
    let located = names::Names::declare(&regions, &inputs, commands, cells).and_then(|names| {
        let resolve = |name: &str, span: Span| names.resolve(name, span);
        let expr = formula::parse(text, &value::Origin::plain(text), &resolve)?;
        Ok(Located {
            expr,
            text: text.to_string(),
            span: Span::default(),
        })
    });
    located.map_err(|d| report::error(text, "<revision>", &d))
}
