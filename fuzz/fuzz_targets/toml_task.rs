//! The TOML task reader: TOML syntax, every table's keys and types, the map and regions, the
//! robot, the names, the formula parser and each section's rules (`specmend::spec::parse`),
//! then, for small grid tasks, the lowering to the game IR (`specmend::load::load`).
//!
//! Choice: every input is parsed, but only a *small grid* task is lowered, because lowering
//! cost grows with the map, the slip and a continuous model's discretisation by design (those
//! are bounded by the resource limits of `src/spec` and `src/abstraction`, not by this reader).
//! A continuous task is lowered with a progress callback that cancels the abstraction at its
//! first report, so its up-front checks run but not the (long) abstraction itself.
//! Inputs over 64 KiB are skipped.
#![no_main]

use libfuzzer_sys::fuzz_target;
use specmend::spec::{Robot, Task};
use std::path::Path;

/// Largest map (cells) lowered whole.
const MAX_LOWERED_CELLS: usize = 1024;
/// Largest slip lowered whole.
const MAX_LOWERED_SLIP: u32 = 4;

fn small(task: &Task) -> bool {
    let cells = task.workspace.rows.saturating_mul(task.workspace.cols);
    match &task.robot {
        Robot::Grid(robot) => cells <= MAX_LOWERED_CELLS && robot.slip <= MAX_LOWERED_SLIP,
        Robot::Continuous(_) => cells <= MAX_LOWERED_CELLS,
    }
}

fuzz_target!(|data: &[u8]| {
    if data.len() > 64 * 1024 {
        return;
    }
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let path = Path::new("fuzz.toml");
    let Ok((task, _)) = specmend::spec::parse(text, path) else {
        return;
    };
    if small(&task) {
        let _ = specmend::load::load_with_progress(text, path, &mut |_, _| false);
    }
});
