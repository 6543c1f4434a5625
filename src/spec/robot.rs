//! `[robot]`: the model, and for grids the commands, slip and per-cell moves.

use std::collections::BTreeMap;

use toml::de::DeTable;

use super::ast::{Command, GridRobot, Robot, Span, Workspace};
use super::names::cell_index;
use super::report::{Diagnostic, clip};
use super::value::{self, Value};

const MODELS: [&str; 3] = ["grid", "unicycle", "double-integrator"];
const GRID_KEYS: [&str; 4] = ["model", "commands", "slip", "moves"];

/// `ws` gives the cell names (the `x1..xN` keys of `[robot.moves]`), the map's size (for the
/// limits on `slip`) and its extent (for a continuous model's grid).
pub(crate) fn read(
    source: &str,
    table: &DeTable<'_>,
    header: Span,
    ws: &Workspace,
) -> Result<Robot, Diagnostic> {
    let extent = (ws.cols as f64 * ws.cell_size, ws.rows as f64 * ws.cell_size);
    let model_value = value::get(table, "model").ok_or_else(|| {
        Diagnostic::new(header, "[robot] has no `model`")
            .note(format!("expected `model = ` one of: {}", quoted(&MODELS)))
    })?;
    let model = value::string(source, model_value, "`model` in [robot]")?;
    match model.text {
        "grid" => read_grid(source, table, ws).map(Robot::Grid),
        "unicycle" | "double-integrator" => {
            super::continuous::read(table, header, model.text, extent).map(Robot::Continuous)
        }
        other => Err(
            Diagnostic::new(model.span, format!("unknown robot model `{}`", clip(other)))
                .note(format!("expected one of: {}", quoted(&MODELS))),
        ),
    }
}

fn quoted(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("\"{n}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

fn all_commands() -> String {
    Command::ALL.map(Command::name).join(", ")
}

fn read_grid(source: &str, table: &DeTable<'_>, ws: &Workspace) -> Result<GridRobot, Diagnostic> {
    let cells = ws.rows * ws.cols;
    value::check_keys(table, &GRID_KEYS, "in [robot] (model \"grid\")")?;
    let commands = match value::get(table, "commands") {
        None => Command::ALL.to_vec(),
        Some(v) => read_commands(source, v)?,
    };
    let slip = match value::get(table, "slip") {
        None => 0,
        Some(v) => {
            let slip = value::small_uint(v, "`slip` in [robot]")?;
            let free = cells - ws.obstacles.len();
            super::limits::grid_slip(
                value::span(v.span()),
                slip,
                (ws.rows, ws.cols),
                free,
                commands.len(),
            )?;
            slip
        }
    };
    let mut moves = BTreeMap::new();
    if let Some(moves_value) = value::get(table, "moves") {
        let moves_table = value::table(moves_value, "`moves` in [robot]")?;
        for (key, list) in value::entries(moves_table) {
            let name: &str = key.get_ref();
            let Some(cell) = cell_index(name, cells) else {
                return Err(Diagnostic::new(
                    value::span(key.span()),
                    format!("[robot.moves] key `{}` is not a cell", clip(name)),
                )
                .note(format!(
                    "expected cell names x1..x{cells} (row-major from the top-left)"
                )));
            };
            moves.insert(cell, read_moves(source, name, list, &commands)?);
        }
    }
    Ok(GridRobot {
        commands,
        slip,
        moves,
    })
}

fn command(text: &str) -> Option<Command> {
    Command::ALL.into_iter().find(|c| c.name() == text)
}

fn read_commands(source: &str, value: &Value<'_>) -> Result<Vec<Command>, Diagnostic> {
    let names = value::strings(source, value, "`commands` in [robot]")?;
    if names.is_empty() {
        return Err(
            Diagnostic::new(value::span(value.span()), "`commands` in [robot] is empty")
                .note(format!("expected some of: {}", all_commands())),
        );
    }
    let mut commands = Vec::new();
    for name in &names {
        let Some(c) = command(name.text) else {
            return Err(Diagnostic::new(
                name.span,
                format!("unknown command `{}`", clip(name.text)),
            )
            .note(format!("expected one of: {}", all_commands())));
        };
        if commands.contains(&c) {
            return Err(Diagnostic::new(
                name.span,
                format!("command `{}` is listed twice", name.text),
            ));
        }
        commands.push(c);
    }
    Ok(commands)
}

fn read_moves(
    source: &str,
    cell: &str,
    value: &Value<'_>,
    allowed: &[Command],
) -> Result<Vec<Command>, Diagnostic> {
    let names = value::strings(source, value, &format!("`{cell}` in [robot.moves]"))?;
    let mut moves = Vec::new();
    for name in &names {
        let known = || {
            allowed
                .iter()
                .map(|c| c.name())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let c = match command(name.text) {
            Some(c) if allowed.contains(&c) => c,
            Some(_) => {
                return Err(Diagnostic::new(
                    name.span,
                    format!("command `{}` is not in [robot] commands", name.text),
                )
                .note(format!("commands: {}", known())));
            }
            None => {
                return Err(Diagnostic::new(
                    name.span,
                    format!("unknown command `{}`", clip(name.text)),
                )
                .note(format!("expected one of: {}", known())));
            }
        };
        if moves.contains(&c) {
            return Err(Diagnostic::new(
                name.span,
                format!("command `{}` is listed twice for {cell}", name.text),
            ));
        }
        moves.push(c);
    }
    Ok(moves)
}
