//! The explicit controller as JSON: every state with its labels (inputs, command, cell,
//! regions; or slugs' variables) and its successors.

use crate::ir::logic::Game;
use crate::ir::lower::Layout;
use crate::spec::Task;
use crate::strategy::controller::Controller;
use serde_json::{Value, json};

/// The JSON document for a controller of `game` (labelled with the task's names if any).
pub fn to_json(game: &Game, task: Option<&(Task, Layout)>, controller: &Controller) -> Value {
    let states: Vec<Value> = controller
        .states
        .iter()
        .map(|s| {
            let labels = position_labels(game, task, &s.values);
            json!({
                "id": s.id,
                "rank": s.rank,
                "initial": s.initial,
                "labels": labels,
                "values": s.values,
                "successors": s.successors,
            })
        })
        .collect();
    let variables: Vec<Value> = game
        .variables
        .iter()
        .map(|v| json!({"name": v.name, "domain": v.domain}))
        .collect();
    json!({ "variables": variables, "states": states })
}

/// The labels of one position: for a task its inputs, the command that moved the robot there
/// (`null` at the start), its cell and regions; for a slugs file every variable's value.
pub fn position_labels(game: &Game, task: Option<&(Task, Layout)>, values: &[u32]) -> Value {
    let mut labels = serde_json::Map::new();
    match task {
        Some((task, layout)) => {
            let inputs: serde_json::Map<String, Value> = task
                .inputs
                .iter()
                .zip(&layout.inputs)
                .map(|(name, &var)| (name.clone(), Value::Bool(values[var] == 1)))
                .collect();
            labels.insert("inputs".into(), Value::Object(inputs));
            labels.insert(
                "command".into(),
                layout
                    .command_name(task, values[layout.command])
                    .map_or(Value::Null, Value::String),
            );
            cell_labels(task, layout, values[layout.cell], &mut labels);
        }
        None => {
            for (v, value) in game.variables.iter().zip(values) {
                labels.insert(v.name.clone(), Value::Bool(*value == 1));
            }
        }
    }
    Value::Object(labels)
}

/// A command's name (see [`Layout::command_name`]), `null` for "no command yet".
pub fn command_name(task: &Task, layout: &Layout, value: Option<u32>) -> Value {
    value
        .and_then(|v| layout.command_name(task, v))
        .map_or(Value::Null, Value::String)
}

/// `cell` (`x1 …` on a grid, the cell's centre for a continuous model) and `regions` of a
/// cell.
pub fn cell_labels(
    task: &Task,
    layout: &Layout,
    cell: u32,
    out: &mut serde_json::Map<String, Value>,
) {
    out.insert("cell".into(), Value::String(layout.cell_name(cell)));
    let regions: Vec<Value> = layout
        .regions_at(task, cell)
        .into_iter()
        .map(Value::String)
        .collect();
    out.insert("regions".into(), Value::Array(regions));
}
