//! The whole pipeline on small inputs: open a session (read, lower, encode), solve, run one
//! round of Algorithm 1, accept its first proposal and write the revised text, which must
//! read again. `Err` anywhere (a located parse error, the node budget) is an expected
//! outcome; only panics, aborts and hangs are findings.
//!
//! The first byte picks the format: `S` a `.structuredslugs` file, `P` a `.slugsin` file,
//! anything else a TOML task (`fuzz/seeds.sh` writes the seeds so). Inputs are at
//! most 4 KiB. A small node budget turns a BDD blow-up into a budget error. Skipped, because
//! they are slow by nature (their cost is bounded by the resource limits of `src/spec` and
//! `src/abstraction`, and by the size of the game), not buggy: TOML tasks with more than 256
//! cells, a slip above 2 or a continuous model, and games of more than 16 state bits (slugs'
//! 16×16 moving obstacle, 24 bits, takes 24 s here: the node budget bounds the nodes an
//! operation builds, not the pairs its product visits), and games whose environment has more
//! than 8 bits (a round's counterstrategy explorer lists the environment's valuations of
//! every state it expands: 12 input bits took over 30 s here, bounded by the state budget).
#![no_main]

use libfuzzer_sys::fuzz_target;
use specmend::ir::logic::{Game, Owner};
use specmend::session::{Limits, Session};
use specmend::spec::Robot;
use std::path::{Path, PathBuf};

const MAX_BYTES: usize = 4 * 1024;
const NODE_BUDGET: usize = 20_000;
const STATE_BUDGET: usize = 2_000;
const MAX_CELLS: usize = 256;
const MAX_SLIP: u32 = 2;
const MAX_BITS: u32 = 16;
const MAX_ENV_BITS: u32 = 8;

/// The game's state bits (unprimed) of the variables `owned` picks.
fn bits(game: &Game, owned: impl Fn(Owner) -> bool) -> u32 {
    game.variables
        .iter()
        .filter(|v| owned(v.owner))
        .map(|v| u32::BITS - v.domain.saturating_sub(1).leading_zeros())
        .sum()
}

/// A TOML task small enough to run whole (see the module docs).
fn small_task(text: &str) -> bool {
    let Ok((task, _)) = specmend::spec::parse(text, Path::new("fuzz.toml")) else {
        return false; // the session would report the same error
    };
    let cells = task.workspace.rows.saturating_mul(task.workspace.cols);
    matches!(&task.robot, Robot::Grid(g) if g.slip <= MAX_SLIP) && cells <= MAX_CELLS
}

fuzz_target!(|data: &[u8]| {
    if data.is_empty() || data.len() > MAX_BYTES {
        return;
    }
    let Ok(text) = std::str::from_utf8(&data[1..]) else {
        return;
    };
    let path = match data[0] {
        b'S' => "fuzz.structuredslugs",
        b'P' => "fuzz.slugsin",
        _ => "fuzz.toml",
    };
    let toml = path.ends_with(".toml");
    if toml && !small_task(text) {
        return;
    }
    match specmend::load::load(text, Path::new(path)) {
        Ok(loaded)
            if bits(&loaded.game, |_| true) > MAX_BITS
                || bits(&loaded.game, |o| o == Owner::Env) > MAX_ENV_BITS =>
        {
            return;
        }
        Err(_) => return, // the session would report the same error
        Ok(_) => {}
    }
    let limits = Limits::new(NODE_BUDGET, STATE_BUDGET);
    let Ok(mut session) = Session::open(
        text.to_string(),
        PathBuf::from(path),
        limits,
        &mut |_, _| {},
    ) else {
        return;
    };
    if session.solve().is_err() {
        return;
    }
    let Ok(round) = session.round(&|_| {}) else {
        return;
    };
    if let Some(first) = round.proposals.first() {
        session.accept(first);
        if let Ok(revised) = session.revised_text() {
            if toml {
                if let Err(e) = specmend::spec::parse(&revised, Path::new(path)) {
                    panic!(
                        "the revised task does not read again: {}\n{revised}",
                        e.rendered
                    );
                }
            }
        }
    }
});
