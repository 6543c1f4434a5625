//! `cargo bench --bench tui`: the terminal UI's costs in a release build.
//!
//! - `frame`: drawing one frame of each spec in `specs/` (its analysis done once beforehand)
//!   into ratatui's `TestBackend` at 120×40, the robot at the execution's last step.
//! - `reanalyse`: what a saved edit of a grid spec costs before its frame: the analysis the
//!   worker runs (parse, solve, counterstrategy, revisions, execution). The rest of save→frame
//!   is the watcher's 30 ms debounce and notify's latency.

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use specmend::tui::analysis::analyse;
use specmend::tui::app::App;
use specmend::tui::theme::Theme;
use specmend::tui::worker::Update;
use std::path::PathBuf;
use std::sync::OnceLock;

fn main() {
    divan::main();
}

const SPECS: [&str; 7] = [
    "paper_example1.toml",
    "door_grid.toml",
    "factory_grid.toml",
    "patrol_grid.toml",
    "door_unicycle.toml",
    "door_double_integrator.toml",
    "factory_unicycle.toml",
];

const GRID_SPECS: [&str; 4] = [
    "paper_example1.toml",
    "door_grid.toml",
    "factory_grid.toml",
    "patrol_grid.toml",
];

fn source(name: &str) -> (String, PathBuf) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("specs")
        .join(name);
    (std::fs::read_to_string(&path).unwrap(), path)
}

/// An app with its analysis (and execution) done, at the execution's last step.
fn opened(name: &str) -> App {
    let (text, path) = source(name);
    let mut app = App::new(text, path, name.into(), Theme::named("dark").unwrap());
    let job = app.job();
    let (analysis, deferred) = analyse(
        &job.source,
        &job.path,
        &job.decisions.accepted,
        job.node_budget,
        &|_| {},
    )
    .unwrap();
    app.finished(job.generation, Update::Analysis(Ok(Box::new(analysis))));
    if let Some(d) = deferred {
        let execution = d.execution().map_err(|e| e.to_string());
        app.finished(job.generation, Update::Execution(execution));
    }
    app.step = app
        .analysis
        .as_ref()
        .and_then(|a| a.trace.as_ref())
        .map_or(0, |t| t.steps.len().saturating_sub(1));
    app
}

fn apps() -> &'static Vec<App> {
    static APPS: OnceLock<Vec<App>> = OnceLock::new();
    APPS.get_or_init(|| SPECS.iter().map(|n| opened(n)).collect())
}

#[divan::bench(args = SPECS)]
fn frame(bencher: divan::Bencher, name: &str) {
    let app = &apps()[SPECS.iter().position(|n| *n == name).unwrap()];
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    bencher.bench_local(|| {
        terminal
            .draw(|f| specmend::tui::view::draw(f, app))
            .unwrap();
    });
}

#[divan::bench(args = GRID_SPECS, sample_count = 20)]
fn reanalyse(name: &str) -> bool {
    let (text, path) = source(name);
    let (analysis, _) = analyse(
        &text,
        &path,
        &[],
        specmend::check::DEFAULT_NODE_BUDGET,
        &|_| {},
    )
    .unwrap();
    analysis.report.realizable
}
