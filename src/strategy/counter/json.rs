//! A counterstrategy as JSON, labelled like the controller's.

use super::{CounterStrategy, OutcomeKind};
use crate::ir::logic::Game;
use crate::ir::lower::Layout;
use crate::spec::Task;
use crate::strategy::json as json_labels;
use serde_json::{Value, json};

/// The JSON document for a counterstrategy of `game`, labelled with the task's names if any
/// (inputs, command, cell and regions, as the controller's JSON; slugs files: every variable).
pub fn to_json(game: &Game, task: Option<&(Task, Layout)>, cs: &CounterStrategy) -> Value {
    let input_labels = |input: &[u32]| -> Value {
        let map: serde_json::Map<String, Value> = cs
            .input_vars
            .iter()
            .zip(input)
            .map(|(&v, &x)| (game.variables[v].name.clone(), Value::Bool(x == 1)))
            .collect();
        Value::Object(map)
    };
    let command_label = |command: &[u32]| -> Value {
        match task {
            Some((task, layout)) => {
                json_labels::command_name(task, layout, command.first().copied())
            }
            None => {
                let map: serde_json::Map<String, Value> = cs
                    .command_vars
                    .iter()
                    .zip(command)
                    .map(|(&v, &x)| (game.variables[v].name.clone(), Value::Bool(x == 1)))
                    .collect();
                Value::Object(map)
            }
        }
    };
    let states: Vec<Value> = cs
        .states
        .iter()
        .map(|s| {
            let labels = json_labels::position_labels(game, task, &s.values);
            let moves: Vec<Value> = s
                .moves
                .iter()
                .map(|m| {
                    let outcomes: Vec<Value> = m
                        .outcomes
                        .iter()
                        .map(|o| {
                            let mut out = serde_json::Map::new();
                            if let (Some((task, layout)), Some(&cell)) = (task, o.config.first()) {
                                json_labels::cell_labels(task, layout, cell, &mut out);
                            }
                            let (kind, successor) = match o.kind {
                                OutcomeKind::Successor(t) => ("successor", json!(t)),
                                OutcomeKind::BreaksSafety => ("breaks_safety", Value::Null),
                                OutcomeKind::Avoided => ("avoided", Value::Null),
                            };
                            out.insert("kind".into(), json!(kind));
                            out.insert("successor".into(), successor);
                            Value::Object(out)
                        })
                        .collect();
                    json!({
                        "command": command_label(&m.command),
                        "breaks_safety": m.breaks_safety,
                        "outcomes": outcomes,
                    })
                })
                .collect();
            let winning_inputs = s.winning_inputs.as_ref().map_or(Value::Null, |list| {
                Value::Array(list.iter().map(|x| input_labels(x)).collect())
            });
            json!({
                "id": s.id,
                "initial": s.initial,
                "blocked_goal": s.blocked_goal,
                "pursued_assumption": s.pursued_assumption,
                "level": s.level,
                "labels": labels,
                "values": s.values,
                "input": input_labels(&s.input),
                "deadlock": s.deadlock,
                "cut": s.cut,
                "winning_inputs": winning_inputs,
                "moves": moves,
                "successors": s.successors(),
            })
        })
        .collect();
    let variables: Vec<Value> = game
        .variables
        .iter()
        .map(|v| json!({"name": v.name, "domain": v.domain}))
        .collect();
    json!({
        "variables": variables,
        "states": states,
        "unstartable_inputs": cs.unstartable_inputs,
    })
}
