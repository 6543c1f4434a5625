//! Cross-check: the BDD engine (`specmend::check::check_source`) against the independent
//! explicit-state referee in `tests/referee/`, on random small grid tasks.

mod referee;

use std::path::Path;

use referee::formula::Formula;
use referee::generator::{Task, random_task};
use referee::solver::{Verdict, solve};

const SPECS: u64 = 1500;

#[derive(Default, Debug)]
struct Counts {
    realizable: usize,
    unrealizable: usize,
    vacuous: usize,
    no_initial: usize,
}

impl Counts {
    fn add(&mut self, v: &Verdict) {
        if v.realizable {
            self.realizable += 1;
        } else {
            self.unrealizable += 1;
        }
        self.vacuous += usize::from(v.vacuous);
        self.no_initial += usize::from(v.initial == 0);
    }

    /// A degenerate generator (all one verdict, never vacuous) fails the test.
    fn assert_mixed(&self, total: usize) {
        assert!(
            self.realizable * 20 >= total,
            "too few realizable specs: {self:?}"
        );
        assert!(
            self.unrealizable * 20 >= total,
            "too few unrealizable specs: {self:?}"
        );
        assert!(self.vacuous >= 1, "no vacuous spec: {self:?}");
    }
}

/// The generator alone: both verdicts and vacuity occur (runs without the engine).
#[test]
fn referee_verdicts_are_mixed() {
    let mut counts = Counts::default();
    for seed in 0..SPECS {
        counts.add(&solve(&random_task(seed)));
    }
    println!("referee on {SPECS} generated specs: {counts:?}");
    counts.assert_mixed(SPECS as usize);
}

/// The hand-made tasks of `referee::known`, verdicts derived by hand, through the engine.
#[test]
fn engine_on_known_tasks() {
    let mut wrong = Vec::new();
    for k in referee::known::all() {
        let text = k.task.to_toml();
        match specmend::check::check_source(&text, Path::new("known.toml")) {
            Ok(r) if (r.realizable, r.vacuous) == (k.realizable, k.vacuous) => {}
            Ok(r) => wrong.push(format!(
                "{}: engine ({}, {}), by hand ({}, {}): {}\n{text}",
                k.name, r.realizable, r.vacuous, k.realizable, k.vacuous, k.why
            )),
            Err(e) => wrong.push(format!("{}: engine error: {e}\n{text}", k.name)),
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn engine_agrees_with_referee() {
    agree_with_referee("specs", (0..SPECS).map(|seed| (seed, random_task(seed))));
}

/// Safety games (the system's only goal `true`, the environment's assumptions kept): the
/// fixpoint takes each pass of such a goal in one predecessor step, not by its general loop.
#[test]
fn engine_agrees_with_referee_on_safety_games() {
    let safety = (0..SAFETY_SPECS).map(|seed| {
        let mut task = random_task(seed + 1_000_000);
        task.sys.liveness = vec![Formula::Const(true)];
        (seed + 1_000_000, task)
    });
    agree_with_referee("safety games", safety);
}

const SAFETY_SPECS: u64 = 600;

/// Engine and referee on every task: the same realizability and vacuity, and both verdicts
/// (and vacuity) among them.
fn agree_with_referee(what: &str, tasks: impl Iterator<Item = (u64, Task)>) {
    let mut counts = Counts::default();
    let mut mismatches = Vec::new();
    let mut total = 0;
    for (seed, task) in tasks {
        total += 1;
        let text = task.to_toml();
        let expected = solve(&task);
        counts.add(&expected);
        let got = specmend::check::check_source(&text, Path::new("generated.toml"));
        // The counts too: `check` may stop an unrealizable game early, and must still count
        // the winning initial positions exactly.
        let got = match got {
            Ok(r) => (
                r.realizable,
                r.vacuous,
                r.initial_positions as usize,
                r.winning_initial as usize,
            ),
            Err(e) => {
                mismatches.push(format!(
                    "seed {seed}: engine error: {e}\nreferee: {expected:?}\n{text}"
                ));
                continue;
            }
        };
        let want = (
            expected.realizable,
            expected.vacuous,
            expected.initial,
            expected.winning_initial,
        );
        if got != want {
            mismatches.push(format!(
                "seed {seed}: engine (realizable, vacuous, initial, winning) = {got:?}, \
                 referee = {want:?} [{} reachable positions]\n{text}",
                expected.positions
            ));
        }
    }
    println!(
        "cross-check on {total} {what}: {} realizable, {} unrealizable ({} without initial \
         positions), {} vacuous, {} mismatches",
        counts.realizable,
        counts.unrealizable,
        counts.no_initial,
        counts.vacuous,
        mismatches.len()
    );
    for m in mismatches.iter().take(8) {
        println!("---- MISMATCH ----\n{m}");
    }
    assert!(
        mismatches.is_empty(),
        "{} mismatches (first ones printed above)",
        mismatches.len()
    );
    counts.assert_mixed(total);
}

/// Debugging aid: `REFEREE_SEED=57 cargo test --test cross_check show_generated -- --ignored
/// --nocapture` prints that generated spec and both verdicts.
#[test]
#[ignore = "prints one generated spec on demand"]
fn show_generated() {
    let seed = std::env::var("REFEREE_SEED").map_or(0, |s| s.parse().expect("REFEREE_SEED"));
    let task = random_task(seed);
    let text = task.to_toml();
    println!("{text}");
    println!("referee: {:?}", solve(&task));
    match specmend::check::check_source(&text, Path::new("generated.toml")) {
        Ok(r) => println!("engine: realizable {}, vacuous {}", r.realizable, r.vacuous),
        Err(e) => println!("engine error: {e}"),
    }
}
