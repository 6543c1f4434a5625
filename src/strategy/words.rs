//! An execution in words, for every front end (`specmend trace`, the terminal UI's execution
//! and controller panels): inputs, regions, goals, and how a counterstrategy execution ends.
//! Each sentence is written here once; the front ends only lay it out.

use crate::ir::logic::{Part, Section};
use crate::load::Loaded;
use crate::strategy::trace::{BrokenMove, Ending, Trace, by_command};

/// `sen !door`: the inputs that are on by name, the others with `!`; "no inputs" when the
/// task has none.
pub fn inputs_label(inputs: &[(String, bool)]) -> String {
    if inputs.is_empty() {
        return "no inputs".into();
    }
    inputs
        .iter()
        .map(|(n, on)| if *on { n.clone() } else { format!("!{n}") })
        .collect::<Vec<_>>()
        .join(" ")
}

/// `r1,r2`, or `-` outside every region.
pub fn regions_label(regions: &[String]) -> String {
    if regions.is_empty() {
        "-".into()
    } else {
        regions.join(",")
    }
}

/// The text of system goal `index` (of `[sys] liveness`, or a slugs file's `SYS_LIVENESS`)
/// as written; `true` for the one goal of a task without any.
pub fn goal_text(loaded: &Loaded, index: usize) -> String {
    if let Some((task, _)) = &loaded.task {
        return task
            .sys
            .liveness
            .get(index)
            .map_or_else(|| "true".into(), |l| l.text.clone());
    }
    let part = Part {
        section: Section::SysLiveness,
        index,
    };
    loaded
        .game
        .origins
        .get(&part)
        .map_or_else(|| "true".into(), |o| o.text.clone())
}

/// "the environment keeps the robot from GF kitchen" (a goal quoted with its own `GF`, as a
/// Spectra line is, keeps it).
pub fn keeps_from(goal: &str) -> String {
    let goal = goal.trim();
    if ["GF", "alwEv", "alwaysEventually"].iter().any(|k| {
        goal.strip_prefix(k)
            .is_some_and(|r| r.starts_with([' ', '(']))
    }) {
        format!("the environment keeps the robot from {goal}")
    } else {
        format!("the environment keeps the robot from GF {goal}")
    }
}

/// "the environment sets sen and every available command breaks a guarantee", the deadlock
/// at the last step of `trace` (`no command is available here` when none is).
pub fn deadlock_sentence(trace: &Trace) -> String {
    let sets = trace
        .steps
        .last()
        .map(|s| inputs_label(&s.next_inputs))
        .unwrap_or_default();
    match &trace.ending {
        Ending::Deadlock { broken } if broken.is_empty() => {
            format!("the environment sets {sets} and no command is available here")
        }
        _ => format!("the environment sets {sets} and every available command breaks a guarantee"),
    }
}

/// One line per command of a deadlock: "S may lead to x9 (or 1 other cell), breaking
/// `sen' -> !r2'`".
pub fn broken_moves(broken: &[BrokenMove]) -> Vec<String> {
    by_command(broken)
        .into_iter()
        .map(|(b, more)| {
            let others = match more {
                0 => String::new(),
                1 => " (or 1 other cell)".into(),
                n => format!(" (or {n} other cells)"),
            };
            format!(
                "{} may lead to {}{others}, breaking `{}`",
                b.command, b.cell, b.guarantee
            )
        })
        .collect()
}

/// "the steps from 3 on repeat forever: the robot never fulfils `GF r2` while the environment
/// keeps its assumptions".
pub fn livelock_sentence(cycle_start: usize, blocked_goal: &str) -> String {
    format!(
        "the steps from {cycle_start} on repeat forever: the robot never fulfils `GF {blocked_goal}` while the environment keeps its assumptions"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_read_as_literals() {
        let inputs = [("sen".to_string(), true), ("door".to_string(), false)];
        assert_eq!(inputs_label(&inputs), "sen !door");
        assert_eq!(inputs_label(&[]), "no inputs");
        assert_eq!(regions_label(&[]), "-");
    }

    #[test]
    fn a_command_with_several_bad_cells_is_said_once() {
        let broken = |command: &str, cell: &str| BrokenMove {
            command: command.into(),
            cell: cell.into(),
            guarantee: "g".into(),
        };
        let lines = broken_moves(&[broken("S", "x9"), broken("S", "x10"), broken("E", "x6")]);
        assert_eq!(
            lines,
            [
                "S may lead to x9 (or 1 other cell), breaking `g`",
                "E may lead to x6, breaking `g`"
            ]
        );
    }
}
