//! The background synthesis worker: the UI sends jobs and keeps drawing; updates come back
//! tagged with the job's generation, and an update for an older job than the latest is
//! dropped (a newer edit or toggle supersedes it: the user never sees a stale verdict).
//!
//! A job sends what it is doing ([`Update::Stage`]), then its analysis, then (continuous
//! models) the execution. Each job has its own cancellation token ([`Control`]): a newer job
//! cancels exactly the running one at its next BDD operation (the user never waits for a
//! result they have already superseded), and so does [`Worker::cancel`]. A finished job's
//! token is never cancelled, so the counterstrategy it left on screen stays usable.
//!
//! The worker keeps one [`Analyst`] (the library's session of the file's current text)
//! across jobs: toggling a revision re-solves the game extended in place.

use super::analysis::{Analysis, Analyst, Counter, Decisions, Execution};
use crate::game::ops::Control;
use crate::session::Limits;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Mutex, PoisonError};
use std::thread::JoinHandle;

/// One synthesis request.
pub struct Job {
    pub generation: u64,
    pub source: std::sync::Arc<str>,
    pub path: PathBuf,
    /// The user's decisions: accepted and rejected proposals, dropped guarantees.
    pub decisions: Decisions,
    /// Largest BDD the synthesis may build.
    pub node_budget: usize,
    /// Largest counterstrategy extracted whole.
    pub state_budget: usize,
}

/// What a job reports.
pub enum Update {
    /// What is being computed.
    Stage(String),
    /// The verdict and revisions, or the error as the user should read it.
    Analysis(Result<Box<Analysis>, String>),
    /// The execution of a continuous model (after its analysis).
    Execution(Result<Execution, String>),
    /// Play mode's states of `counter` are expanded (or why not).
    Expanded {
        counter: Arc<Counter>,
        result: Result<(), String>,
    },
}

/// Expands `states` of `counter` (the play mode's next states): what the expander thread
/// does with an [`crate::tui::app::Effect::Expand`], and the tests' harness too.
pub fn expand(counter: &Arc<Counter>, states: &[usize]) -> Update {
    let mut explorer = counter
        .explorer
        .lock()
        .unwrap_or_else(PoisonError::into_inner);
    let listed = explorer.strategy().states.len();
    // A panic here (a bug) must not kill the expander thread: play mode would wait forever.
    let result = caught(|| {
        states
            .iter()
            .filter(|&&id| id < listed)
            .try_for_each(|&id| explorer.expand(id).map(|_| ()))
            .map_err(|e| e.to_string())
    });
    Update::Expanded {
        counter: counter.clone(),
        result,
    }
}

/// An update of job `generation`.
pub struct Done {
    pub generation: u64,
    pub update: Update,
}

/// The token of the job now running, if any.
type Running = Arc<Mutex<Option<Control>>>;

/// The worker thread and its channels, and the expander thread that expands the play mode's
/// states (so neither a long synthesis nor the UI thread waits for the other).
pub struct Worker {
    jobs: Option<Sender<Job>>,
    expansions: Option<Sender<(Arc<Counter>, Vec<usize>)>>,
    pub results: Receiver<Done>,
    handle: Option<JoinHandle<()>>,
    running: Running,
}

impl Worker {
    /// Starts the thread. `wake` is called after each update (the UI uses it to stop
    /// waiting for input).
    pub fn start(wake: impl Fn() + Send + Sync + 'static) -> Worker {
        let (job_tx, job_rx) = channel::<Job>();
        let (done_tx, done_rx) = channel::<Done>();
        let wake = Arc::new(wake);
        let (expand_tx, expand_rx) = channel::<(Arc<Counter>, Vec<usize>)>();
        let expanded_tx = done_tx.clone();
        let expander_wake = wake.clone();
        std::thread::spawn(move || {
            while let Ok((counter, states)) = expand_rx.recv() {
                let update = expand(&counter, &states);
                // The generation does not matter: the app matches the counterstrategy.
                if expanded_tx
                    .send(Done {
                        generation: 0,
                        update,
                    })
                    .is_err()
                {
                    return;
                }
                expander_wake();
            }
        });
        let running: Running = Arc::default();
        let slot = running.clone();
        let handle = std::thread::spawn(move || {
            let send = |generation: u64, update: Update| {
                let sent = done_tx.send(Done { generation, update }).is_ok();
                wake();
                sent
            };
            let mut analyst = Analyst::default();
            let mut waiting: Option<Job> = None;
            while let Some(mut job) = waiting.take().or_else(|| job_rx.recv().ok()) {
                // Only the newest pending job matters; its token is in the slot before the
                // last look at the queue, so a submit after that look cancels this job.
                let control = loop {
                    while let Ok(newer) = job_rx.try_recv() {
                        job = newer;
                    }
                    let control = Control::new();
                    *slot.lock().unwrap_or_else(PoisonError::into_inner) = Some(control.clone());
                    match job_rx.try_recv() {
                        Ok(newer) => job = newer,
                        Err(_) => break control,
                    }
                };
                // The job leaves the slot before it sends its last update: once the UI holds
                // the result, a newer job must not cancel the token its counterstrategy uses.
                let release = || *slot.lock().unwrap_or_else(PoisonError::into_inner) = None;
                let flow = run_job(&mut analyst, &job, control, &send, &release, &job_rx);
                *slot.lock().unwrap_or_else(PoisonError::into_inner) = None;
                match flow {
                    Flow::Next(newer) => waiting = newer,
                    Flow::Stop => break,
                }
            }
        });
        Worker {
            jobs: Some(job_tx),
            expansions: Some(expand_tx),
            results: done_rx,
            handle: Some(handle),
            running,
        }
    }

    /// Queues a job: it replaces any not yet started and stops the running one.
    pub fn submit(&self, job: Job) {
        self.cancel();
        if let Some(tx) = &self.jobs {
            let _ = tx.send(job);
        }
    }

    /// Expands `states` of `counter` on the expander thread; an [`Update::Expanded`] follows.
    pub fn expand(&self, counter: Arc<Counter>, states: Vec<usize>) {
        if let Some(tx) = &self.expansions {
            let _ = tx.send((counter, states));
        }
    }

    /// Stops the running job at its next BDD operation (it reports "cancelled", which the UI
    /// drops: it has moved on to a newer generation).
    pub fn cancel(&self) {
        if let Some(control) = &*self.running.lock().unwrap_or_else(PoisonError::into_inner) {
            control.cancel();
        }
    }
}

/// What the worker does after a job.
enum Flow {
    /// Take the next job (one that arrived before the execution phase, if any).
    Next(Option<Job>),
    /// The UI is gone.
    Stop,
}

/// How often the worker says how far a long step has come.
const PROGRESS_EVERY: std::time::Duration = std::time::Duration::from_millis(250);

/// Runs one job: its analysis, then (continuous models, unless a newer job is waiting) its
/// execution, sending each update. Meanwhile a second thread repeats the stage with the
/// predecessor steps taken so far, so a synthesis of many seconds visibly moves.
fn run_job(
    analyst: &mut Analyst,
    job: &Job,
    control: Control,
    send: &(dyn Fn(u64, Update) -> bool + Sync),
    release: &dyn Fn(),
    jobs: &Receiver<Job>,
) -> Flow {
    let generation = job.generation;
    let current = std::sync::Mutex::new(String::from("reading the task"));
    let finished = std::sync::atomic::AtomicBool::new(false);
    let steps = control.clone();
    let stage = |what: String| {
        if let Ok(mut c) = current.lock() {
            c.clone_from(&what);
        }
        send(generation, Update::Stage(what));
    };
    std::thread::scope(|scope| {
        scope.spawn(|| {
            let mut said = 0;
            let mut waited = std::time::Duration::ZERO;
            let tick = std::time::Duration::from_millis(50);
            while !finished.load(std::sync::atomic::Ordering::Relaxed) {
                std::thread::sleep(tick);
                waited += tick;
                let taken = steps.steps();
                if waited >= PROGRESS_EVERY && taken != said {
                    waited = std::time::Duration::ZERO;
                    said = taken;
                    let what = current.lock().map(|c| c.clone()).unwrap_or_default();
                    let progress = format!("{what}: {taken} steps");
                    send(generation, Update::Stage(progress));
                }
            }
        });
        let flow = run_stages(analyst, job, control, &stage, send, release, jobs);
        finished.store(true, std::sync::atomic::Ordering::Relaxed);
        flow
    })
}

/// [`run_job`]'s own work.
fn run_stages(
    analyst: &mut Analyst,
    job: &Job,
    control: Control,
    stage: &dyn Fn(String),
    send: &(dyn Fn(u64, Update) -> bool + Sync),
    release: &dyn Fn(),
    jobs: &Receiver<Job>,
) -> Flow {
    let generation = job.generation;
    let limits = Limits {
        node_budget: job.node_budget,
        state_budget: job.state_budget,
        control,
    };
    let analysis = guarded(analyst, |analyst| {
        injected_fault();
        analyst
            .analyse(&job.source, &job.path, &job.decisions, limits, stage)
            .map(Box::new)
            .map_err(|e| e.to_string())
    });
    let pending = analysis.as_ref().is_ok_and(|a| a.pending);
    if !pending {
        release();
    }
    if !send(generation, Update::Analysis(analysis)) {
        return Flow::Stop;
    }
    if !pending {
        return Flow::Next(None);
    }
    if let Ok(newer) = jobs.try_recv() {
        return Flow::Next(Some(newer));
    }
    stage("solving the environment's side".into());
    let execution = guarded(analyst, |analyst| {
        analyst.execution().map_err(|e| e.to_string())
    });
    release();
    if send(generation, Update::Execution(execution)) {
        Flow::Next(None)
    } else {
        Flow::Stop
    }
}

/// Runs `work`; a panic in it (a bug) becomes an error the UI shows beside the last good
/// result instead of a thread that dies with the terminal half restored. The analyst, whose
/// session may be half updated, starts afresh.
fn guarded<T>(
    analyst: &mut Analyst,
    work: impl FnOnce(&mut Analyst) -> Result<T, String>,
) -> Result<T, String> {
    let mut panicked = true;
    let result = caught(|| {
        let result = work(&mut *analyst);
        panicked = false;
        result
    });
    if panicked {
        *analyst = Analyst::default();
    }
    result
}

/// Runs `work`, a panic in it becoming the error the UI shows.
fn caught<T>(work: impl FnOnce() -> Result<T, String>) -> Result<T, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(work))
        .unwrap_or_else(|payload| Err(internal_error(payload.as_ref())))
}

/// A caught panic as the UI says it.
fn internal_error(payload: &(dyn std::any::Any + Send)) -> String {
    let what = payload
        .downcast_ref::<String>()
        .map(String::as_str)
        .or_else(|| payload.downcast_ref::<&str>().copied())
        .unwrap_or("a panic");
    format!(
        "internal error, a bug in specmend (please report it): {what}. The last good result is shown."
    )
}

/// Fault injection for the end-to-end test of [`guarded`]: `SPECMEND_FAULT=worker-panic`
/// makes every analysis panic.
fn injected_fault() {
    if std::env::var_os("SPECMEND_FAULT").is_some_and(|v| v == "worker-panic") {
        panic!("injected fault (SPECMEND_FAULT=worker-panic)");
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        self.jobs = None;
        self.expansions = None;
        // A running job stops at its next BDD operation; the process may exit before that.
        self.cancel();
        let _ = self.handle.take();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_the_error_the_ui_shows() {
        let said = caught::<()>(|| panic!("a bug at {}", 7)).unwrap_err();
        assert!(
            said.starts_with("internal error, a bug in specmend"),
            "{said}"
        );
        assert!(said.contains("a bug at 7"), "{said}");
        assert_eq!(caught(|| Ok::<_, String>(3)), Ok(3));
        assert_eq!(caught::<()>(|| Err("plain".into())), Err("plain".into()));
    }
}
