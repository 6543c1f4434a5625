//! The UI and `specmend revise --yes --json` run one Algorithm 1: on every spec in `specs/`
//! and on the referee's generated unrealizable grid specs, the rounds the UI shows (driven by
//! keyboard through the app, the job running in the worker's session as the worker runs it)
//! and the rounds the real binary reports are the same: the verdict, every proposal (cause,
//! sentence, region, inputs, distance, cells, formulas and their comments) and the map's
//! deadlock, committed and cut cells, round after round.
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
fn cli_rounds(path: &Path, state_budget: usize) -> Vec<Shown> {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_specmend"))
        .args(["revise", "--yes", "--json", "--dry-run", "--max-rounds"])
        .arg(MAX_ROUNDS.to_string())
        .arg("--state-budget")
        .arg(state_budget.to_string())
        .arg(path)
        .output()
        .unwrap();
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

/// The rounds the UI shows, accepting every proposal of each round by keyboard.
fn ui_rounds(source: String, path: PathBuf, state_budget: usize) -> Vec<Shown> {
    let name = path.display().to_string();
    let mut app = App::new(source, path, name, Theme::named("dark").unwrap());
    app.state_budget = state_budget;
    let mut analyst = Analyst::default();
    let mut rounds = Vec::new();
    for _ in 0..MAX_ROUNDS {
        let job = app.job();
        let limits = Limits::new(job.node_budget, job.state_budget);
        let result = analyst
            .analyse(
                &job.source,
                &job.path,
                &job.accepted,
                &job.rejected,
                limits,
                &|_| {},
            )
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
    rounds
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
    for path in paths {
        let source = std::fs::read_to_string(&path).unwrap();
        let ui = ui_rounds(source, path.clone(), budget);
        let cli = cli_rounds(&path, budget);
        assert_same(&path.display().to_string(), &ui, &cli);
        let last = ui.last().unwrap();
        assert!(
            last.realizable,
            "{}: debugged to realizable",
            path.display()
        );
    }
}

/// Over the state budget, the UI still proposes revisions (the deadlocks read from the
/// symbolic deadlock region), the same as `revise`, and they fix the task.
#[test]
fn a_grid_counterstrategy_over_the_state_budget_is_still_revised_in_the_ui() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/factory_grid.toml");
    let source = std::fs::read_to_string(&path).unwrap();
    let budget = 20;
    let ui = ui_rounds(source, path.clone(), budget);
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
        &cli_rounds(&path, budget),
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
        let ui = ui_rounds(text, path.clone(), budget);
        let cli = cli_rounds(&path, budget);
        assert_same(&format!("seed {seed}"), &ui, &cli);
        with_proposals += usize::from(!ui[0].proposals.is_empty());
    }
    std::fs::remove_dir_all(&dir).unwrap();
    println!("compared {compared} generated specs, {with_proposals} with proposals in round 1");
    assert_eq!(compared, 200);
    assert!(with_proposals > 0, "some spec is revised at all");
}
