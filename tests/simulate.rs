//! `specmend simulate`: the controller in closed loop on the continuous dynamics, through the
//! binary and through the library, on small realizable unicycle tasks written here.
//!
//! The abstraction relates a state to every cell within `η` of its reach box, so sideways
//! drift of one cell per step is always possible: a unicycle that cannot stop needs `v·τ >
//! η` and room to turn. These 4 m × 4 m tasks at `η = (0.1, 0.1, 0.15)` solve in about 2 s in
//! a debug build; smaller rooms or coarser grids are unrealizable.

mod common;

use common::specmend;
use specmend::simulate::env::Environment;
use specmend::simulate::inputs::Script;
use specmend::simulate::prng::SplitMix64;
use specmend::simulate::run::Stepper;
use specmend::simulate::svg::POINTS_PER_STEP;
use specmend::simulate::verify::Verifier;
use specmend::simulate::{self, Options, Prepared, World, start};
use std::path::{Path, PathBuf};

/// Start in the middle, visit the goal; a pillar in one corner; no inputs.
const GOAL: &str = r#"
name = "sim-goal"

[workspace]
cell = 0.5
map = [
  "........",
  "...GG...",
  "...GG...",
  "........",
  "...SS...",
  "...SS...",
  "........",
  ".......#",
]
regions = { goal = "G", start = "S" }

[robot]
model = "unicycle"
tau = 0.35
eta = [0.1, 0.1, 0.15]
mu = [0.2, 0.5]
v = [0.4, 0.4]
omega = [-1.0, 1.0]
epsilon = 0.2

[sys]
init = ["start"]
liveness = ["goal"]
"#;

/// As [`GOAL`], with a hazard to keep out of while the alarm is on; the alarm is never
/// switched on within 0.8 m of the hazard.
const HAZARD: &str = r##"
name = "sim-hazard"

[workspace]
cell = 0.5
map = [
  "........",
  "...GG...",
  "...GG...",
  "......HH",
  "...SS.HH",
  "...SS...",
  "........",
  "#.......",
]
regions = { goal = "G", start = "S", hazard = "H" }

[robot]
model = "unicycle"
tau = 0.35
eta = [0.1, 0.1, 0.15]
mu = [0.2, 0.5]
v = [0.4, 0.4]
omega = [-1.0, 1.0]
epsilon = 0.2

[env]
inputs = ["alarm"]
safety = ["near(hazard, 0.8) -> !alarm'"]

[sys]
init = ["start"]
safety = ["alarm' -> !hazard'"]
liveness = ["goal"]
"##;

/// A 2 m room is too small for this unicycle: unrealizable (and quick to decide).
const TOO_SMALL: &str = r#"
name = "sim-too-small"

[workspace]
cell = 0.25
map = ["GGGG....", "GGGG....", "GGGG....", "GGGG....", "........", "........", "........", "........"]
regions = { goal = "G" }

[robot]
model = "unicycle"
tau = 0.35
eta = [0.2, 0.2, 0.3]
mu = [0.2, 0.5]
v = [0.2, 0.4]
omega = [-1.0, 1.0]
epsilon = 0.25

[sys]
liveness = ["goal"]
"#;

/// A scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("specmend-simulate-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn hazard_runs_200_samples_clean_and_deterministically() {
    let dir = scratch("hazard");
    let spec = write(&dir, "hazard.toml", HAZARD);
    let check = specmend(&["check", s(&spec)]);
    assert_eq!(check.status.code(), Some(0), "{}", text(&check.stdout));
    assert!(text(&check.stdout).contains("realizable"));

    let run = |tag: &str| {
        let (csv, svg) = (
            dir.join(format!("{tag}.csv")),
            dir.join(format!("{tag}.svg")),
        );
        let out = specmend(&[
            "simulate",
            s(&spec),
            "--steps",
            "200",
            "--seed",
            "3",
            "--json",
            "--csv",
            s(&csv),
            "--svg",
            s(&svg),
        ]);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
        let csv = std::fs::read_to_string(csv).unwrap();
        let svg = std::fs::read_to_string(svg).unwrap();
        (text(&out.stdout), csv, svg)
    };
    let (json, csv, svg) = run("a");
    assert_eq!(
        run("b"),
        (json.clone(), csv.clone(), svg.clone()),
        "same seed, same output"
    );

    let summary: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(summary["steps"], 200);
    assert_eq!(summary["violations"].as_array().unwrap().len(), 0);
    assert_eq!(summary["safety_formulas"], 1);
    assert_eq!(summary["goals"][0]["formula"], "goal");
    assert!(
        summary["goals"][0]["fulfilled"].as_u64().unwrap() > 0,
        "{json}"
    );
    assert!(
        summary["goals"][0]["visits"].as_u64().unwrap() > 0,
        "{json}"
    );
    assert!(summary["stopped"].is_null());

    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(
        rows[0],
        "time,sample,x,y,theta,cell,command,u_v,u_omega,env_alarm,rank"
    );
    assert_eq!(rows.len(), 1 + 201, "a row per sample, 0 ..= 200");
    assert!(rows.iter().all(|r| r.split(',').count() == 11));
    assert!(rows[1].starts_with("0.000,0,"));
    assert!(rows[201].starts_with("70.000,200,"), "{}", rows[201]);

    assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
    assert!(svg.trim_end().ends_with("</svg>"));
    assert_eq!(svg.matches("<g ").count(), svg.matches("</g>").count());
    for label in [">goal<", ">start<", ">hazard<", ">alarm=0<"] {
        assert!(svg.contains(label), "no {label} in the SVG");
    }
    assert_eq!(svg.matches("<circle ").count(), 201, "a dot per sample");
    let segments: usize = svg
        .lines()
        .filter(|l| l.starts_with("<polyline "))
        .map(|l| {
            let points = l.split("points=\"").nth(1).unwrap();
            points.trim_end_matches("\"/>").split(' ').count() - 1
        })
        .sum();
    assert_eq!(segments, 200 * POINTS_PER_STEP);
}

#[test]
fn goal_task_text_summary_and_every_step_csv() {
    let dir = scratch("goal");
    let spec = write(&dir, "goal.toml", GOAL);
    let csv = dir.join("steps.csv");
    let out = specmend(&[
        "simulate",
        s(&spec),
        "--steps",
        "40",
        "--csv",
        s(&csv),
        "--csv-every-step",
        "--start",
        "2.0,1.5,1.57",
    ]);
    let stdout = text(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(
        stdout.contains("simulated 40 steps (14.00 s) of the unicycle"),
        "{stdout}"
    );
    assert!(stdout.contains("start: (x 2.000, y 1.500, theta 1.570), given by --start"));
    assert!(stdout.contains("violations: 0"), "{stdout}");
    assert!(stdout.contains("`goal`: held at"), "{stdout}");
    let rows = std::fs::read_to_string(csv).unwrap();
    let rows: Vec<&str> = rows.lines().collect();
    assert_eq!(
        rows[0],
        "time,sample,x,y,theta,cell,command,u_v,u_omega,rank"
    );
    assert_eq!(
        rows.len(),
        1 + 1 + 40 * 350,
        "sample 0, then 350 steps of 1 ms per step"
    );
    assert!(rows[350].starts_with("0.349,,"), "{}", rows[350]);
    assert!(rows[351].starts_with("0.350,1,"), "{}", rows[351]);
}

/// The outputs are never replaced unasked (a run never loses a file): an existing CSV or SVG is
/// refused before the run, naming it, and left as it was; `--force` replaces it whole.
#[test]
fn existing_outputs_are_kept_unless_forced() {
    let dir = scratch("outputs");
    let spec = write(&dir, "goal.toml", GOAL);
    let csv = write(&dir, "mine.csv", "the user's own table\n");
    let svg = dir.join("fresh.svg");
    let args = |force: bool| {
        let mut a = vec!["simulate", s(&spec), "--steps", "5", "--svg", s(&svg)];
        a.extend(["--csv", s(&csv)]);
        if force {
            a.push("--force");
        }
        specmend(&a)
    };
    let refused = args(false);
    assert_eq!(refused.status.code(), Some(2), "{}", text(&refused.stderr));
    let said = text(&refused.stderr);
    assert!(
        said.contains("mine.csv") && said.contains("exists") && said.contains("--force"),
        "{said}"
    );
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap(),
        "the user's own table\n"
    );
    assert!(
        !svg.exists(),
        "nothing is written when an output is refused"
    );
    let forced = args(true);
    assert_eq!(forced.status.code(), Some(0), "{}", text(&forced.stderr));
    let rows = std::fs::read_to_string(&csv).unwrap();
    assert!(rows.starts_with("time,sample,"), "{rows}");
    assert_eq!(rows.lines().count(), 1 + 1 + 5);
    assert!(
        std::fs::read_to_string(&svg)
            .unwrap()
            .trim_end()
            .ends_with("</svg>")
    );
    // No temporary file is left beside them.
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().all(|n| !n.contains("specmend-")), "{names:?}");
}

#[test]
fn scripted_inputs_errors_are_located_and_illegal_inputs_refused() {
    let dir = scratch("script");
    let spec = write(&dir, "hazard.toml", HAZARD);

    let typo = write(&dir, "typo.txt", "0: alarm=0\n1: alrm=1\n");
    let out = specmend(&["simulate", s(&spec), "--inputs", s(&typo)]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = text(&out.stderr);
    assert!(
        stderr.starts_with(&format!("{}:2:4: error: unknown input `alrm`", s(&typo))),
        "{stderr}"
    );

    // The start cell's centre is 0.75 m from the hazard: the alarm may not go on.
    let illegal = write(
        &dir,
        "illegal.txt",
        "# the alarm goes on at once\n0: alarm=0\nalarm=1\n",
    );
    let out = specmend(&[
        "simulate",
        s(&spec),
        "--inputs",
        s(&illegal),
        "--start",
        "2.26,1.56,0.02",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stdout));
    let stderr = text(&out.stderr);
    assert!(
        stderr.starts_with(&format!(
            "{}:3:1: error: sample 1: the environment may not set alarm=1 here: it breaks env \
             safety `near(hazard, 0.8) -> !alarm'`",
            s(&illegal)
        )),
        "{stderr}"
    );

    // The same script from a start far from the hazard is fine, and the alarm holds.
    let out = specmend(&[
        "simulate",
        s(&spec),
        "--inputs",
        s(&illegal),
        "--start",
        "1.75,1.25,3.0",
        "--steps",
        "5",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let summary: serde_json::Value = serde_json::from_str(&text(&out.stdout)).unwrap();
    assert_eq!(summary["final"]["inputs"], "alarm=1");
    assert!(
        summary["environment"]
            .as_str()
            .unwrap()
            .starts_with("script ")
    );
}

#[test]
fn unrealizable_grid_and_bad_start_are_refused() {
    let dir = scratch("refused");
    let small = write(&dir, "small.toml", TOO_SMALL);
    let out = specmend(&["simulate", s(&small)]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("unrealizable: there is no controller to simulate"));

    let grid = concat!(env!("CARGO_MANIFEST_DIR"), "/specs/door_grid.toml");
    let out = specmend(&["simulate", grid]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("simulation needs a continuous model"),
        "{}",
        text(&out.stderr)
    );

    let goal = write(&dir, "goal.toml", GOAL);
    let out = specmend(&["simulate", s(&goal), "--start", "0.3,0.3"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("--start needs 3 numbers (x,y,theta), found 2"));
}

#[test]
fn the_verifier_catches_planted_violations() {
    let prepared = Prepared::new(HAZARD, Path::new("hazard.toml")).unwrap();
    let world = World::new(&prepared).unwrap();

    // The library's driver, twice: same seed, same summary.
    let options = Options {
        steps: 30,
        seed: 11,
        ..Options::default()
    };
    let first = simulate::run(&world, &options, |_| Ok(())).unwrap();
    assert!(first.violations.is_empty(), "{:?}", first.violations);
    assert_eq!(first, simulate::run(&world, &options, |_| Ok(())).unwrap());

    // One honest step, then perturbed copies of it.
    let start = start::choose(&world, None, None, &mut SplitMix64::new(5)).unwrap();
    let mut stepper = Stepper::new(&world, &start);
    let step = stepper.step(&mut Environment::random(5)).unwrap().unwrap();
    let verifier = Verifier::new(&world);
    assert!(verifier.check(&step).is_empty());
    let checks = |step: &simulate::Step| -> Vec<&'static str> {
        verifier.check(step).iter().map(|v| v.check).collect()
    };
    let dim = step.dim;

    // The robot lands in a cell the abstraction did not predict.
    let mut bad = step.clone();
    let far = world.grid.cell_of(&[0.35, 3.65, 0.0]).unwrap();
    assert!(!step.predicted.contains(&far));
    bad.cell = Some(far);
    bad.to.position[world.layout.cell] = far;
    assert_eq!(checks(&bad), ["abstraction"]);
    let v = &verifier.check(&bad)[0];
    assert!(v.expected.contains("predicted cells"), "{}", v.expected);
    assert!(
        v.render(&world)
            .starts_with("VIOLATION (abstraction) at step 0")
    );

    // The state leaves the workspace midway, or crosses the pillar.
    let mut bad = step.clone();
    bad.path[10 * dim] = -0.05;
    assert_eq!(checks(&bad), ["workspace"]);
    let mut bad = step.clone();
    bad.path[10 * dim] = 0.25;
    bad.path[10 * dim + 1] = 0.25;
    assert_eq!(checks(&bad), ["obstacle"]);
    assert!((verifier.check(&bad)[0].time - 0.011).abs() < 1e-9);

    // With the alarm on, the true trajectory dips into the hazard between samples.
    let mut bad = step.clone();
    bad.to.position[world.layout.inputs[0]] = 1;
    assert!(
        verifier.check(&bad).is_empty(),
        "the alarm alone breaks nothing"
    );
    bad.path[20 * dim] = 3.5;
    bad.path[20 * dim + 1] = 2.0;
    assert_eq!(checks(&bad), ["safety"]);
    let v = &verifier.check(&bad)[0];
    assert!(
        v.expected.contains("`alarm' -> !hazard'`"),
        "{}",
        v.expected
    );
    assert!(v.actual.contains("alarm'=1 hazard'=1"), "{}", v.actual);
}

#[test]
fn scripts_read_through_the_library() {
    let names = vec!["alarm".to_string()];
    let script = Script::parse("0: alarm=1\n3: alarm=0\n", "s.txt", &names).unwrap();
    assert_eq!(script.values_at(2), vec![true]);
    assert_eq!(script.values_at(3), vec![false]);
    let e = Script::parse("0: alarm=yes\n", "s.txt", &names).unwrap_err();
    assert_eq!((e.line, e.column), (1, 10));
    assert!(e.rendered.contains("1 | 0: alarm=yes\n"), "{}", e.rendered);
}
