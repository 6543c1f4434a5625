//! Cancelling the UI's background synthesis, with the real worker thread. In a test binary of
//! its own: cancellation is process-wide (every BDD operation checks one flag), and other
//! tests in the same process would see it.

use specmend::tui::worker::{Job, Update, Worker};
use std::path::PathBuf;

fn job(generation: u64, name: &str) -> Job {
    let path = PathBuf::from(format!("{}/specs/{name}", env!("CARGO_MANIFEST_DIR")));
    Job {
        generation,
        source: std::fs::read_to_string(&path).unwrap(),
        path,
        accepted: Vec::new(),
        node_budget: specmend::check::DEFAULT_NODE_BUDGET,
    }
}

/// The factory unicycle takes minutes in a debug build: a cancel after its first progress
/// report ends it with "cancelled" instead of a verdict, and the next job runs normally.
#[test]
fn a_cancelled_synthesis_stops_and_the_next_one_runs() {
    let worker = Worker::start(|| {});
    worker.submit(job(1, "factory_unicycle.toml"));
    let first = worker.results.recv().unwrap();
    assert_eq!(first.generation, 1);
    assert!(
        matches!(first.update, Update::Stage(_)),
        "a progress report first"
    );
    worker.cancel();
    let verdict = loop {
        let done = worker.results.recv().unwrap();
        match done.update {
            Update::Stage(_) => {}
            Update::Analysis(result) => break result,
            Update::Execution(_) => panic!("no execution before the analysis"),
        }
    };
    let error = verdict.err().expect("the cancelled job has no verdict");
    assert!(error.contains("cancelled"), "{error}");
    // The cancel ends with its job: the UI thread's own BDD work (play mode) runs again.
    let mut cleared = false;
    for _ in 0..1000 {
        if !specmend::game::ops::cancel_requested() {
            cleared = true;
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    assert!(cleared, "the cancel outlived its job");

    worker.submit(job(2, "door_grid.toml"));
    let verdict = loop {
        let done = worker.results.recv().unwrap();
        if let (2, Update::Analysis(result)) = (done.generation, done.update) {
            break result;
        }
    };
    let analysis = verdict.expect("the next job is not cancelled");
    assert!(!analysis.report.realizable);

    // A newer job supersedes the running one: the factory unicycle is stopped, not finished,
    // and the newer job's verdict follows.
    // It is first allowed to reach the game, whose progress is reported in predecessor steps.
    worker.submit(job(4, "factory_unicycle.toml"));
    loop {
        let done = worker.results.recv().unwrap();
        assert_eq!(done.generation, 4);
        match done.update {
            Update::Stage(what) if what.starts_with("solving the game: ") => {
                assert!(what.ends_with(" steps"), "{what}");
                break;
            }
            Update::Stage(_) => {}
            _ => panic!("job 4 ended before its progress was reported"),
        }
    }
    worker.submit(job(5, "paper_example1.toml"));
    let mut superseded = None;
    let newer = loop {
        let done = worker.results.recv().unwrap();
        match (done.generation, done.update) {
            (4, Update::Analysis(result)) => superseded = Some(result),
            (5, Update::Analysis(result)) => break result,
            _ => {}
        }
    };
    let superseded = superseded.expect("the superseded job reports").err();
    assert!(superseded.is_some_and(|e| e.contains("cancelled")));
    assert!(!newer.expect("the newer job runs").report.realizable);

    // Past the abstraction, the fixpoint itself stops: every BDD operation checks the flag.
    let (source, path) = (
        job(3, "door_grid.toml").source,
        PathBuf::from("door_grid.toml"),
    );
    let loaded = specmend::check::load(&source, &path).unwrap();
    specmend::game::ops::request_cancel();
    let cancelled = specmend::check::solved(&loaded.game, specmend::check::DEFAULT_NODE_BUDGET);
    specmend::game::ops::clear_cancel();
    assert!(
        matches!(cancelled, Err(specmend::game::GameError::Cancelled)),
        "the solve is cancelled"
    );
    assert!(specmend::check::solved(&loaded.game, specmend::check::DEFAULT_NODE_BUDGET).is_ok());
}
