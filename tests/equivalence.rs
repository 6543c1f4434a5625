//! The UI and `specmend revise --yes --json` run one Algorithm 1: on every spec in `specs/`
//! and on the referee's generated unrealizable grid specs, the rounds the UI shows (driven by
//! keyboard through the app, the job running in the worker's session as the worker runs it)
//! and the rounds the real binary reports are the same: the verdict, every proposal (cause,
//! sentence, region, inputs, distance, cells, formulas and their comments) and the map's
//! deadlock, committed and cut cells, round after round.
//!
//! And for the same decisions the two write the same revised file, byte for byte (the UI's
//! `w` and `revise -o`).
//!
//! The UI's user accepts every proposal of a round by keyboard (`space` on each open entry);
//! only the last of those toggles' jobs runs, as in the UI, where each newer job supersedes
//! the one before.

#[allow(dead_code)]
mod referee;

use serde_json::Value;
use specmend::session::Limits;
use specmend::tui::analysis::Analyst;
use specmend::tui::app::{App, Effect, Key};
use specmend::tui::theme::Theme;
use specmend::tui::worker::Update;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Rounds compared at most (both sides stop at the first realizable round or when nothing
/// is proposed).
const MAX_ROUNDS: usize = 10;

/// One round as both sides can say it.
#[derive(Debug, PartialEq)]
struct Shown {
    realizable: bool,
    proposals: Vec<Value>,
    /// Map cell → its mark (`Deadlock` over `Committed` over `Cut`, as the map draws them).
    marks: BTreeMap<u32, String>,
}

/// The rounds of `specmend revise --yes --json`.
/// With `written`, the revised spec is written there (`-o`); without, nothing is written
/// (`--dry-run`).
fn cli_rounds(path: &Path, state_budget: usize, written: Option<&Path>) -> Vec<Shown> {
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_specmend"));
    command
        .args(["revise", "--yes", "--json", "--max-rounds"])
        .arg(MAX_ROUNDS.to_string())
        .arg("--state-budget")
        .arg(state_budget.to_string())
        .arg(path);
    match written {
        Some(out) => command.arg("-o").arg(out),
        None => command.arg("--dry-run"),
    };
    let out = command.output().unwrap();
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "{}: {e}\n{}",
            path.display(),
            String::from_utf8_lossy(&out.stderr)
        )
    });
    let cells = |round: &Value, key: &str| -> Vec<u32> {
        round[key]
            .as_array()
            .map(|a| {
                a.iter()
                    .filter_map(|c| c.as_u64())
                    .map(|c| c as u32)
                    .collect()
            })
            .unwrap_or_default()
    };
    doc["rounds"]
        .as_array()
        .unwrap()
        .iter()
        .map(|round| {
            let mut marks = BTreeMap::new();
            for c in cells(round, "deadlock_cells") {
                marks.insert(c, "Deadlock".to_string());
            }
            for c in cells(round, "committed_cells") {
                marks.entry(c).or_insert_with(|| "Committed".to_string());
            }
            for c in cells(round, "cut_cells") {
                marks.entry(c).or_insert_with(|| "Cut".to_string());
            }
            let proposals = round["proposals"]
                .as_array()
                .map(|list| {
                    list.iter()
                        .map(|p| {
                            let mut p = p.clone();
                            p.as_object_mut().unwrap().remove("accepted");
                            p
                        })
                        .collect()
                })
                .unwrap_or_default();
            Shown {
                realizable: round["realizable"].as_bool().unwrap(),
                proposals,
                marks,
            }
        })
        .collect()
}

/// The rounds the UI shows, accepting every proposal of each round by keyboard, and the app
/// at the end (its last result on screen).
fn ui_rounds(source: String, path: PathBuf, state_budget: usize) -> (Vec<Shown>, App) {
    let name = path.display().to_string();
    let mut app = App::new(source, path, name, Theme::named("dark").unwrap());
    app.state_budget = state_budget;
    let mut analyst = Analyst::default();
    let mut rounds = Vec::new();
    for _ in 0..MAX_ROUNDS {
        let job = app.job();
        let limits = Limits::new(job.node_budget, job.state_budget);
        let result = analyst
            .analyse(&job.source, &job.path, &job.decisions, limits, &|_| {})
            .map(Box::new)
            .map_err(|e| e.to_string());
        app.finished(job.generation, Update::Analysis(result));
        let analysis = app.analysis.as_ref().expect("an analysis on screen");
        assert!(app.error.is_none(), "{:?}", app.error);
        let shown = Shown {
            realizable: analysis.report.realizable,
            proposals: analysis
                .proposals
                .iter()
                .map(|p| serde_json::to_value(p).unwrap())
                .collect(),
            marks: analysis
                .marks
                .iter()
                .map(|(&c, m)| (c, format!("{m:?}")))
                .collect(),
        };
        let done = shown.realizable || shown.proposals.is_empty();
        rounds.push(shown);
        if done {
            break;
        }
        // `space` on every open entry, in order.
        while let Some(next) = app.entries().iter().position(|e| !e.accepted) {
            while app.selected < next {
                app.key(Key::Down);
            }
            while app.selected > next {
                app.key(Key::Up);
            }
            assert_eq!(app.key(Key::Char(' ')), Effect::Synthesize);
        }
    }
    (rounds, app)
}

fn assert_same(what: &str, ui: &[Shown], cli: &[Shown]) {
    assert_eq!(
        ui.len(),
        cli.len(),
        "{what}: rounds\nUI {ui:#?}\nCLI {cli:#?}"
    );
    for (k, (u, c)) in ui.iter().zip(cli).enumerate() {
        assert_eq!(u, c, "{what}: round {}", k + 1);
    }
}

#[test]
fn every_spec_gets_the_same_rounds_in_the_ui_and_from_revise() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    paths.sort();
    assert!(paths.len() >= 7);
    let budget = specmend::session::DEFAULT_STATE_BUDGET;
    for spec in paths {
        // A copy in a folder of its own, for the UI's `w` writes beside the file.
        let name = spec.file_name().unwrap().to_string_lossy().into_owned();
        let dir = std::env::temp_dir().join(format!("specmend-same-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(&name);
        let source = std::fs::read_to_string(&spec).unwrap();
        std::fs::write(&path, &source).unwrap();
        let (ui, mut app) = ui_rounds(source, path.clone(), budget);
        let cli_file = dir.join("cli.toml");
        let cli = cli_rounds(&path, budget, Some(&cli_file));
        assert_same(&name, &ui, &cli);
        let last = ui.last().unwrap();
        assert!(last.realizable, "{name}: debugged to realizable");
        // The same decisions, the same file, byte for byte.
        assert_eq!(app.key(Key::Char('w')), Effect::Write);
        specmend::tui::write_revised(&mut app);
        let stem = name.trim_end_matches(".toml");
        let ui_file = std::fs::read_to_string(dir.join(format!("{stem}.revised.toml")));
        let cli_file = std::fs::read_to_string(&cli_file);
        assert_eq!(ui_file.ok(), cli_file.ok(), "{name}: the written files");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

/// Over the state budget, the UI still proposes revisions (the deadlocks read from the
/// symbolic deadlock region), the same as `revise`, and they fix the task.
#[test]
fn a_grid_counterstrategy_over_the_state_budget_is_still_revised_in_the_ui() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/factory_grid.toml");
    let source = std::fs::read_to_string(&path).unwrap();
    let budget = 20;
    let (ui, _) = ui_rounds(source, path.clone(), budget);
    assert!(
        !ui[0].realizable && !ui[0].proposals.is_empty(),
        "round 1 over the budget proposes: {:?}",
        ui[0]
    );
    assert!(
        ui[0].marks.values().any(|m| m == "Committed"),
        "the committed cells are on the map"
    );
    assert_same(
        "factory_grid over the state budget",
        &ui,
        &cli_rounds(&path, budget, None),
    );
}

#[test]
fn generated_specs_get_the_same_rounds_in_the_ui_and_from_revise() {
    let dir = std::env::temp_dir().join(format!("specmend-equivalence-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut compared = 0;
    let mut with_proposals = 0;
    for seed in 0..3000 {
        if compared >= 200 {
            break;
        }
        let task = referee::generator::random_task(seed);
        let verdict = referee::solver::solve(&task);
        if verdict.realizable || verdict.initial == 0 {
            continue;
        }
        compared += 1;
        let path = dir.join(format!("seed{seed}.toml"));
        let text = task.to_toml();
        std::fs::write(&path, &text).unwrap();
        let budget = specmend::session::DEFAULT_STATE_BUDGET;
        let (ui, _) = ui_rounds(text, path.clone(), budget);
        let cli = cli_rounds(&path, budget, None);
        assert_same(&format!("seed {seed}"), &ui, &cli);
        with_proposals += usize::from(!ui[0].proposals.is_empty());
    }
    std::fs::remove_dir_all(&dir).unwrap();
    println!("compared {compared} generated specs, {with_proposals} with proposals in round 1");
    assert_eq!(compared, 200);
    assert!(with_proposals > 0, "some spec is revised at all");
}

/// The first proposal the user is asked about is rejected, every later one accepted: as
/// `specmend revise` reads the answers typed at its prompts.
const REJECT_FIRST: &str = "n";

/// The file the UI's `w` writes after the decisions `answers` (one `y`/`n` per proposal, in
/// the order the proposals are listed, round after round; every proposal after them is
/// accepted), made by keyboard: `space` accepts the selected entry, `x` rejects it.
fn ui_written(source: &str, dir: &Path, answers: &str) -> Option<String> {
    let file = dir.join("task.toml");
    std::fs::write(&file, source).unwrap();
    let mut app = App::new(
        source.to_string(),
        file.clone(),
        "task".into(),
        Theme::named("dark").unwrap(),
    );
    let mut analyst = Analyst::default();
    let mut answers = answers.chars();
    let mut run = |app: &mut App| {
        let job = app.job();
        let limits = Limits::new(job.node_budget, job.state_budget);
        let result = analyst
            .analyse(&job.source, &job.path, &job.decisions, limits, &|_| {})
            .map(Box::new)
            .map_err(|e| e.to_string());
        app.finished(job.generation, Update::Analysis(result))
    };
    run(&mut app);
    for _ in 0..MAX_ROUNDS {
        if app.analysis.as_ref().unwrap().report.realizable {
            break;
        }
        // Every open entry of the round decided, then the one job the last decision asks
        // for (each newer job supersedes the one before, as in the UI).
        let mut synthesize = false;
        while let Some(next) = app.entries().iter().position(|e| e.open()) {
            while app.selected < next {
                app.key(Key::Down);
            }
            while app.selected > next {
                app.key(Key::Up);
            }
            let key = match answers.next() {
                Some('n') => Key::Char('x'),
                _ => Key::Char(' '),
            };
            synthesize |= app.key(key) == Effect::Synthesize;
        }
        if !synthesize {
            break;
        }
        run(&mut app);
    }
    assert_eq!(app.key(Key::Char('w')), Effect::Write);
    specmend::tui::write_revised(&mut app);
    std::fs::read_to_string(dir.join("task.revised.toml")).ok()
}

/// The file `specmend revise` writes with `-o` for the same answers, typed at its prompts in
/// a terminal that `script` gives it.
fn cli_written(source: &str, dir: &Path, answers: &str) -> Option<String> {
    let file = dir.join("task.toml");
    std::fs::write(&file, source).unwrap();
    let out = dir.join("cli.toml");
    let _ = std::fs::remove_file(&out);
    let bin = env!("CARGO_BIN_EXE_specmend");
    let typed: String = answers
        .chars()
        .map(|c| format!("{c}\n"))
        .chain(std::iter::repeat_n("y\n".to_string(), 60))
        .collect();
    let command = format!("{bin} revise {} -o {}", file.display(), out.display());
    let mut child = std::process::Command::new("script")
        .args(["-qec", &command, "/dev/null"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("script runs");
    use std::io::Write;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(typed.as_bytes())
        .unwrap();
    child.wait_with_output().unwrap();
    std::fs::read_to_string(&out).ok()
}

/// For the same decisions with a rejection (the first proposal rejected, every later one
/// accepted), the UI's `w` and `revise -o` write the same bytes, on every grid spec in
/// `specs/` (accepting everything is compared on every spec above).
#[test]
fn the_ui_and_revise_write_the_same_file_after_a_rejection() {
    let scripted = std::process::Command::new("script")
        .arg("--version")
        .output()
        .is_ok();
    assert!(
        scripted || std::env::var_os("CI").is_none(),
        "script is missing on CI"
    );
    let specs = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(specs)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    paths.sort();
    if !scripted {
        eprintln!("script is not installed: skipping the typed answers");
        return;
    }
    let mut compared = 0;
    for path in paths {
        let source = std::fs::read_to_string(&path).unwrap();
        if !source.contains("model = \"grid\"") {
            continue;
        }
        let name = path.file_stem().unwrap().to_string_lossy();
        let dir =
            std::env::temp_dir().join(format!("specmend-written-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let cli = cli_written(&source, &dir, REJECT_FIRST);
        let ui = ui_written(&source, &dir, REJECT_FIRST);
        assert_eq!(ui, cli, "{name}: the first proposal rejected");
        compared += usize::from(cli.is_some());
        std::fs::remove_dir_all(&dir).unwrap();
    }
    assert!(compared >= 2, "only {compared} written files compared");
}

/// Weakening, the same in both front ends: on generated specs where the robot is to blame,
/// `revise --yes --weaken --json -o` drops guarantees of the core round after round; the UI's
/// user drops the same lines (`d` on each in the why view) and writes with `w`; the two files
/// are the same bytes.
#[test]
fn the_ui_and_revise_write_the_same_file_after_weakening() {
    let dir = std::env::temp_dir().join(format!("specmend-weakened-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut compared = 0;
    for seed in 0..400 {
        if compared >= 5 {
            break;
        }
        let task = referee::generator::random_task(seed);
        let verdict = referee::solver::solve(&task);
        if verdict.realizable || verdict.initial == 0 || referee::solver::together_wins(&task) {
            continue;
        }
        let text = task.to_toml();
        let file = dir.join("task.toml");
        std::fs::write(&file, &text).unwrap();
        let cli_file = dir.join("cli.toml");
        let _ = std::fs::remove_file(&cli_file);
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_specmend"))
            .args(["revise", "--yes", "--weaken", "--json"])
            .arg(&file)
            .arg("-o")
            .arg(&cli_file)
            .output()
            .unwrap();
        let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
        let rounds = doc["rounds"].as_array().unwrap().clone();
        let dropped = rounds
            .iter()
            .filter(|r| r.get("weakening").is_some())
            .count();
        let Ok(cli) = std::fs::read_to_string(&cli_file) else {
            continue;
        };
        if dropped == 0 {
            continue;
        }
        // The UI: the why view opens on each robot-blamed round; `d` on the same line.
        let mut app = App::new(
            text.clone(),
            file.clone(),
            "task".into(),
            Theme::named("dark").unwrap(),
        );
        let mut analyst = Analyst::default();
        let mut run = |app: &mut App| {
            let job = app.job();
            let limits = Limits::new(job.node_budget, job.state_budget);
            let result = analyst
                .analyse(&job.source, &job.path, &job.decisions, limits, &|_| {})
                .map(Box::new)
                .map_err(|e| e.to_string());
            app.finished(job.generation, Update::Analysis(result));
        };
        run(&mut app);
        // The CLI's decisions, round by round: every proposal accepted (`--yes`), or the
        // guarantee it dropped.
        for round in &rounds {
            if let Some(w) = round.get("weakening") {
                let (section, index) = (w["section"].as_str().unwrap(), w["index"].as_u64());
                let (why, _) = app
                    .why_shown()
                    .unwrap_or_else(|| panic!("seed {seed}: the why view is open"));
                let at = why
                    .diagnosis
                    .core
                    .iter()
                    .position(|l| l.section == section && Some(l.index as u64) == index)
                    .unwrap_or_else(|| panic!("seed {seed}: {section} #{index:?} in the core"));
                while app.why_shown().unwrap().1 < at {
                    app.key(Key::Down);
                }
                assert_eq!(app.key(Key::Char('d')), Effect::Synthesize, "seed {seed}");
                run(&mut app);
            } else if round["proposals"].as_array().is_some_and(|p| !p.is_empty()) {
                app.key(Key::Esc);
                while let Some(next) = app.entries().iter().position(|e| e.open()) {
                    while app.selected < next {
                        app.key(Key::Down);
                    }
                    app.key(Key::Char(' '));
                }
                run(&mut app);
            }
        }
        assert_eq!(app.key(Key::Char('w')), Effect::Write);
        specmend::tui::write_revised(&mut app);
        let ui = std::fs::read_to_string(dir.join("task.revised.toml")).ok();
        assert_eq!(ui.as_deref(), Some(cli.as_str()), "seed {seed}");
        let _ = std::fs::remove_file(dir.join("task.revised.toml"));
        compared += 1;
    }
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(compared >= 3, "only {compared} weakened files compared");
}
