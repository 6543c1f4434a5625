//! The explicit controller as JSON: every state with its labels (inputs, command, cell,
//! regions; or slugs' variables) and its successors.

use crate::compile::Layout;
use crate::logic::Game;
use crate::spec::Task;
use crate::strategy::controller::Controller;
use serde_json::{Value, json};

/// The JSON document for a controller of `game` (labelled with the task's names if any).
pub fn to_json(game: &Game, task: Option<&(Task, Layout)>, controller: &Controller) -> Value {
    let states: Vec<Value> = controller
        .states
        .iter()
        .map(|s| {
            let mut labels = serde_json::Map::new();
            match task {
                Some((task, layout)) => {
                    let inputs: serde_json::Map<String, Value> = task
                        .inputs
                        .iter()
                        .zip(&layout.inputs)
                        .map(|(name, &var)| (name.clone(), Value::Bool(s.values[var] == 1)))
                        .collect();
                    labels.insert("inputs".into(), Value::Object(inputs));
                    let command = match &task.robot {
                        crate::spec::Robot::Grid(g) => g
                            .commands
                            .get(s.values[layout.command] as usize)
                            .map_or(Value::Null, |c| Value::String(c.name().into())),
                        crate::spec::Robot::Continuous { .. } => Value::Null,
                    };
                    labels.insert("command".into(), command);
                    let cell = s.values[layout.cell];
                    labels.insert("cell".into(), Value::String(format!("x{}", cell + 1)));
                    let regions: Vec<Value> = task
                        .workspace
                        .regions
                        .iter()
                        .filter(|r| r.cells.contains(&cell))
                        .map(|r| Value::String(r.name.clone()))
                        .collect();
                    labels.insert("regions".into(), Value::Array(regions));
                }
                None => {
                    for (v, value) in game.variables.iter().zip(&s.values) {
                        labels.insert(v.name.clone(), Value::Bool(*value == 1));
                    }
                }
            }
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
