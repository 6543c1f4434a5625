//! A spec file read into the referee's own `Task` with the `toml` crate and the referee's own
//! formula parser (no specmend code), for the tests that replay specmend's output on files.

use super::formula::{Cmd, Formula};
use super::generator::{Section, Style, Task};
use std::collections::BTreeMap;

/// A spec file as the referee's `Task`, if the referee can represent it (a grid task with
/// only the keys the referee knows); formulas are parsed by the referee's parser.
pub fn task_from_toml(text: &str) -> Result<Task, String> {
    let t: toml::Table = toml::from_str(text).map_err(|e| e.to_string())?;
    let known_keys = |tab: &toml::Table, keys: &[&str], what: &str| -> Result<(), String> {
        match tab.keys().find(|k| !keys.contains(&k.as_str())) {
            Some(k) => Err(format!("{what}: key {k:?} unknown to the referee")),
            None => Ok(()),
        }
    };
    known_keys(&t, &["name", "workspace", "robot", "env", "sys"], "top")?;
    let table = |v: Option<&toml::Value>, what: &str| -> Result<toml::Table, String> {
        v.map_or(Ok(toml::Table::new()), |v| {
            v.as_table()
                .cloned()
                .ok_or(format!("{what} is not a table"))
        })
    };
    let strings = |v: Option<&toml::Value>, what: &str| -> Result<Vec<String>, String> {
        match v {
            None => Ok(vec![]),
            Some(toml::Value::String(s)) => Ok(vec![s.clone()]),
            Some(toml::Value::Array(a)) => a
                .iter()
                .map(|x| x.as_str().map(str::to_string))
                .collect::<Option<Vec<_>>>()
                .ok_or(format!("{what}: not a list of strings")),
            Some(_) => Err(format!("{what}: not a string or list")),
        }
    };
    let ws = table(t.get("workspace"), "workspace")?;
    known_keys(&ws, &["cell", "map", "regions"], "workspace")?;
    let robot = table(t.get("robot"), "robot")?;
    known_keys(&robot, &["model", "commands", "slip", "moves"], "robot")?;
    if robot.get("model").and_then(toml::Value::as_str) != Some("grid") {
        return Err("not a grid model".into());
    }
    let map = strings(ws.get("map"), "map")?;
    let regions: Vec<(String, Vec<char>)> = table(ws.get("regions"), "regions")?
        .iter()
        .map(|(n, c)| c.as_str().map(|c| (n.clone(), c.chars().collect())))
        .collect::<Option<_>>()
        .ok_or("regions: not strings")?;
    let commands = strings(robot.get("commands"), "commands")?
        .iter()
        .map(|c| Cmd::from_name(c))
        .collect::<Option<Vec<_>>>()
        .ok_or("unknown command")?;
    let slip = robot
        .get("slip")
        .map_or(Some(0), toml::Value::as_integer)
        .ok_or("slip")?;
    let env = table(t.get("env"), "env")?;
    known_keys(&env, &["inputs", "init", "safety", "liveness"], "env")?;
    let sys = table(t.get("sys"), "sys")?;
    known_keys(&sys, &["init", "safety", "liveness"], "sys")?;
    let mut task = Task {
        name: t
            .get("name")
            .and_then(toml::Value::as_str)
            .unwrap_or("spec")
            .to_string(),
        map: map.iter().map(|r| r.chars().collect()).collect(),
        regions,
        commands,
        slip: u32::try_from(slip).map_err(|e| e.to_string())?,
        moves: BTreeMap::new(),
        inputs: strings(env.get("inputs"), "inputs")?,
        env: Section::default(),
        sys: Section::default(),
        style: Style::default(),
    };
    for (cell, cmds) in table(robot.get("moves"), "moves")? {
        let k = match task.resolve(&cell) {
            Some(super::formula::Atom::Cell(k)) => k,
            _ => return Err(format!("moves: {cell:?} is not a cell")),
        };
        let cmds = strings(Some(&cmds), "moves")?
            .iter()
            .map(|c| Cmd::from_name(c))
            .collect::<Option<Vec<_>>>()
            .ok_or("moves: unknown command")?;
        task.moves.insert(k, cmds);
    }
    let parse = |task: &Task, tab: &toml::Table, key: &str| -> Result<Vec<Formula>, String> {
        strings(tab.get(key), key)?
            .iter()
            .map(|f| Formula::parse(f, &|n| task.resolve(n)))
            .collect()
    };
    let (env_s, sys_s) = (
        Section {
            init: parse(&task, &env, "init")?,
            safety: parse(&task, &env, "safety")?,
            liveness: parse(&task, &env, "liveness")?,
        },
        Section {
            init: parse(&task, &sys, "init")?,
            safety: parse(&task, &sys, "safety")?,
            liveness: parse(&task, &sys, "liveness")?,
        },
    );
    task.env = env_s;
    task.sys = sys_s;
    task.validate();
    Ok(task)
}
