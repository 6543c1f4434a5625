//! Hand-made tasks whose verdicts are derived by hand (the reasoning is in each `why`).
//! The referee must reproduce them (`solver` tests) and so must the engine (`cross_check`).

use super::formula::Cmd::{self, E, N, S, Stay, W};
use super::generator::Task;

/// A task and its hand-derived verdict.
pub struct Known {
    pub name: &'static str,
    pub task: Task,
    pub realizable: bool,
    pub vacuous: bool,
    pub why: &'static str,
}

/// Formula texts of one section: init, safety, liveness.
type Texts<'a> = [&'a [&'a str]; 3];

const NONE: Texts = [&[], &[], &[]];

fn with(mut t: Task, env: Texts, sys: Texts) -> Task {
    let parse = |t: &Task, fs: &[&str]| fs.iter().map(|s| t.f(s)).collect::<Vec<_>>();
    t.env.init = parse(&t, env[0]);
    t.env.safety = parse(&t, env[1]);
    t.env.liveness = parse(&t, env[2]);
    t.sys.init = parse(&t, sys[0]);
    t.sys.safety = parse(&t, sys[1]);
    t.sys.liveness = parse(&t, sys[2]);
    t
}

fn known(
    name: &'static str,
    task: Task,
    (realizable, vacuous): (bool, bool),
    why: &'static str,
) -> Known {
    Known {
        name,
        task,
        realizable,
        vacuous,
        why,
    }
}

/// The grid of the paper's Example 1 with its arrow field (docs/EXAMPLE1.md).
pub fn paper_grid() -> Task {
    let mut t = Task::new(
        &["....", "....", "B...", "B..."],
        &[("r2", "B"), ("r1", ".")],
        &[N, S, E, W],
        0,
        &["sen"],
    );
    let arrows: [&[Cmd]; 16] = [
        &[S],
        &[W],
        &[W, S],
        &[W, S],
        &[S],
        &[N, W],
        &[W, S],
        &[W],
        &[E],
        &[N, E],
        &[S],
        &[N],
        &[E],
        &[N, E],
        &[E],
        &[N],
    ];
    for (k, a) in arrows.iter().enumerate() {
        t.moves.insert(k, a.to_vec());
    }
    t
}

pub fn all() -> Vec<Known> {
    let ew = Task::new(&[".A"], &[("r1", "A")], &[E, W], 0, &["sen"]);
    let mut only_e = ew.clone();
    only_e.commands = vec![E];
    let mut park = ew.clone();
    park.commands = vec![E, Stay];
    let ews = Task::new(&[".A"], &[("r1", "A")], &[E, W, Stay], 0, &["sen"]);
    let island = Task::new(&[".A#."], &[("r1", "A")], &[E, W, Stay], 0, &["sen"]);
    let slip4 = Task::new(&["...A"], &[("r1", "A")], &[E, W, Stay], 1, &["sen"]);
    let mut slip4_0 = slip4.clone();
    slip4_0.slip = 0;
    let slip3 = Task::new(&["..A"], &[("r1", "A")], &[E, W, Stay], 1, &["sen"]);
    let mut slip3_0 = slip3.clone();
    slip3_0.slip = 0;
    let shuttle = Task::new(&["A..A"], &[("r1", "A")], &[E, W], 1, &["sen"]);
    let mut shuttle_stay = shuttle.clone();
    shuttle_stay.commands.push(Stay);
    let wall = Task::new(&["..A#"], &[("r1", "A")], &[E, W, Stay], 1, &["sen"]);
    let line = Task::new(
        &["A.B"],
        &[("r1", "A"), ("r2", "B")],
        &[E, W, Stay],
        0,
        &["sen"],
    );
    let wait: Texts = [&[], &["sen' -> stay'"], &["r1", "r2"]];
    let paper = paper_grid();
    vec![
        known(
            "back-and-forth",
            with(ew.clone(), NONE, [&[], &[], &["r1"]]),
            (true, false),
            "from x1 move E into A, from A move W and back",
        ),
        known(
            "dead-end",
            with(only_e, NONE, [&[], &[], &["r1"]]),
            (false, false),
            "at x2 only E is a command and it leaves the map: no available command",
        ),
        known(
            "park",
            with(park.clone(), NONE, [&[], &[], &["r1"]]),
            (true, false),
            "move E into A and stay there",
        ),
        known(
            "transition-goal",
            with(ew, NONE, [&[], &[], &["x1 & x2'"]]),
            (true, false),
            "the step x1 -> x2 recurs when the robot goes back with W",
        ),
        known(
            "transition-goal-once",
            with(park, NONE, [&[], &[], &["x1 & x2'"]]),
            (false, false),
            "without W the step x1 -> x2 happens at most once (a state goal x2 would be met)",
        ),
        known(
            "island-start",
            with(island.clone(), NONE, [&[], &[], &["r1"]]),
            (false, false),
            "the robot may start in x4, cut off from A by the obstacle",
        ),
        known(
            "island-excluded",
            with(island.clone(), NONE, [&["!x4"], &[], &["r1"]]),
            (true, false),
            "every other start reaches A and stays",
        ),
        known(
            "no-initial-position",
            with(island, [&["sen"], &[], &[]], [&["!sen"], &[], &["true"]]),
            (false, false),
            "env init and sys init contradict: no initial position",
        ),
        known(
            "slip-overshoot",
            with(slip4.clone(), NONE, [&["x1"], &[], &["r1"]]),
            (false, false),
            "x4 is entered only by E from x2 (x3's E slips off the map), which may land on x3",
        ),
        known(
            "slip-overshoot-no-slip",
            with(slip4_0, NONE, [&["x1"], &[], &["r1"]]),
            (true, false),
            "without slip E E E reaches x4",
        ),
        known(
            "slip-into-obstacle",
            with(wall, NONE, [&["!r1"], &[], &["r1"]]),
            (false, false),
            "E from x2 could slip onto the obstacle x4, so it is not available; E from x1 may \
             land on x2, where W slips off the map: only stay is left there",
        ),
        known(
            "slip-trap",
            with(slip3.clone(), NONE, [&["!x2"], &[], &["r1"]]),
            (false, false),
            "E from x1 may land on x2, where E and W slip off the map and only stay is left",
        ),
        known(
            "slip-park",
            with(slip3.clone(), NONE, [&["x3"], &[], &["r1"]]),
            (true, false),
            "starting in A the robot stays",
        ),
        known(
            "slip-two-goals",
            with(slip3, NONE, [&["x3"], &[], &["r1", "x1"]]),
            (false, false),
            "W from x3 may land in the trap x2",
        ),
        known(
            "slip-two-goals-no-slip",
            with(slip3_0, NONE, [&["x3"], &[], &["r1", "x1"]]),
            (true, false),
            "without slip the robot shuttles x1 <-> x3",
        ),
        known(
            "sensor-holds-robot",
            with(ews.clone(), NONE, [&[], &["sen' -> stay'"], &["r1"]]),
            (false, false),
            "the env keeps sen on and the robot must stay in x1 forever",
        ),
        known(
            "assumption-frees-robot",
            with(
                ews.clone(),
                [&[], &[], &["!sen"]],
                [&[], &["sen' -> stay'"], &["r1"]],
            ),
            (true, false),
            "sen is off infinitely often; the robot moves when it sees sen' off",
        ),
        known(
            "primed-assumption",
            with(
                ews.clone(),
                [&[], &[], &["!sen'"]],
                [&[], &["sen' -> stay'"], &["r1"]],
            ),
            (true, false),
            "the same with the assumption on the next input",
        ),
        known(
            "two-goals-need-assumption",
            with(line.clone(), [&[], &[], &["!sen"]], wait),
            (true, false),
            "A and B alternately, moving only when sen' is off; the env can keep sen off",
        ),
        known(
            "two-goals-no-assumption",
            with(line.clone(), NONE, wait),
            (false, false),
            "sen on forever freezes the robot",
        ),
        known(
            "sticky-sensor-at-start",
            with(line.clone(), [&[], &["sen -> sen'"], &["!sen"]], wait),
            (true, true),
            "an initial sen stays on: the assumption is already lost there",
        ),
        known(
            "sticky-sensor-off-at-start",
            with(line, [&["!sen"], &["sen -> sen'"], &["!sen"]], wait),
            (true, false),
            "the env keeps sen off forever, and if it raises it the assumption is broken",
        ),
        known(
            "blocked-assumption",
            with(
                ews.clone(),
                [&[], &["r1 -> !sen'"], &["sen"]],
                [&[], &[], &["r1"]],
            ),
            (true, true),
            "in A the env may not raise sen, so the robot parked in A kills GF sen",
        ),
        known(
            "free-assumption",
            with(ews.clone(), [&[], &[], &["sen"]], [&[], &[], &["r1"]]),
            (true, false),
            "the env can always raise sen",
        ),
        known(
            "assumption-about-robot",
            with(ews.clone(), [&[], &[], &["r1"]], [&[], &[], &["x1"]]),
            (true, true),
            "the robot stays in x1 and never visits A, which the env assumed",
        ),
        known(
            "slip-helps-environment",
            with(shuttle, [&[], &[], &["r1"]], [&[], &[], &["true"]]),
            (true, false),
            "x2 only has E (landing on x3 or x4), x3 only W (x2 or x1): the abstraction can \
             always push the robot into A for the environment",
        ),
        known(
            "slip-helps-environment-not-against-stay",
            with(shuttle_stay, [&[], &[], &["r1"]], [&[], &[], &["true"]]),
            (true, true),
            "with stay the robot parks in x2 and never visits A",
        ),
        known(
            "env-stuck",
            with(ews, [&[], &["!r1"], &[]], [&[], &[], &["false"]]),
            (true, true),
            "in A the env has no legal input, so the goal false is met by moving into A",
        ),
        known(
            "paper-example-1",
            with(
                paper.clone(),
                [&[], &["r2 -> !sen'"], &["!sen"]],
                [&[], &["sen' -> !r2'"], &["r2"]],
            ),
            (false, false),
            "deadlock: x5 only moves S into r2 (x9) and the env raises sen",
        ),
        known(
            "paper-example-1-no-sensor",
            with(paper.clone(), [&[], &[], &["!sen"]], [&[], &[], &["r2"]]),
            (true, false),
            "every cell leads into the cycle x5 -> x9 -> x10 -> x6 -> x5",
        ),
        known(
            "paper-example-1-x5-revision",
            with(
                paper,
                [&[], &["r2 -> !sen'", "x5 -> !sen'"], &["!sen"]],
                [&[], &["sen' -> !r2'"], &["r2"]],
            ),
            (true, false),
            "r2 is entered only from x5 (x13 only at the start), where sen may no longer rise",
        ),
    ]
}
