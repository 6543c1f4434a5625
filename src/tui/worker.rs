//! The background synthesis worker: the UI sends jobs and keeps drawing; updates come back
//! tagged with the job's generation, and an update for an older job than the latest is
//! dropped (a newer edit or toggle supersedes it: the user never sees a stale verdict).
//!
//! A job sends what it is doing ([`Update::Stage`]), then its analysis, then (continuous
//! models) the execution. A newer job stops the running one at its next BDD operation (the
//! user never waits for a result they have already superseded), and so does
//! [`Worker::cancel`].

use super::analysis::{Analysis, Execution, analyse};
use crate::game::ops;
use crate::revision::Revision;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::thread::JoinHandle;

/// One synthesis request.
pub struct Job {
    pub generation: u64,
    pub source: String,
    pub path: PathBuf,
    pub accepted: Vec<Revision>,
    /// Largest BDD the synthesis may build.
    pub node_budget: usize,
}

/// What a job reports.
pub enum Update {
    /// What is being computed.
    Stage(String),
    /// The verdict and revisions, or the error as the user should read it.
    Analysis(Result<Box<Analysis>, String>),
    /// The execution of a continuous model (after its analysis).
    Execution(Result<Execution, String>),
}

/// An update of job `generation`.
pub struct Done {
    pub generation: u64,
    pub update: Update,
}

/// The worker thread and its channels.
pub struct Worker {
    jobs: Option<Sender<Job>>,
    pub results: Receiver<Done>,
    handle: Option<JoinHandle<()>>,
}

impl Worker {
    /// Starts the thread. `wake` is called after each update (the UI uses it to stop
    /// waiting for input).
    pub fn start(wake: impl Fn() + Send + Sync + 'static) -> Worker {
        let (job_tx, job_rx) = channel::<Job>();
        let (done_tx, done_rx) = channel::<Done>();
        let handle = std::thread::spawn(move || {
            let send = |generation: u64, update: Update| {
                let sent = done_tx.send(Done { generation, update }).is_ok();
                wake();
                sent
            };
            let mut waiting: Option<Job> = None;
            while let Some(mut job) = waiting.take().or_else(|| job_rx.recv().ok()) {
                // Only the newest pending job matters.
                while let Ok(newer) = job_rx.try_recv() {
                    job = newer;
                }
                ops::clear_cancel();
                let flow = run_job(&job, &send, &job_rx);
                // A cancel was meant for this job only: left set, it would also stop the UI
                // thread's own BDD work (the play mode's expansions) until the next job.
                ops::clear_cancel();
                match flow {
                    Flow::Next(newer) => waiting = newer,
                    Flow::Stop => break,
                }
            }
        });
        Worker {
            jobs: Some(job_tx),
            results: done_rx,
            handle: Some(handle),
        }
    }

    /// Queues a job: it replaces any not yet started and stops the running one (the worker
    /// clears the cancellation when it starts the new job).
    pub fn submit(&self, job: Job) {
        ops::request_cancel();
        if let Some(tx) = &self.jobs {
            let _ = tx.send(job);
        }
    }

    /// Stops the running job at its next BDD operation (it reports "cancelled", which the UI
    /// drops: it has moved on to a newer generation).
    pub fn cancel(&self) {
        ops::request_cancel();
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
fn run_job(job: &Job, send: &(dyn Fn(u64, Update) -> bool + Sync), jobs: &Receiver<Job>) -> Flow {
    let generation = job.generation;
    let current = std::sync::Mutex::new(String::from("reading the task"));
    let finished = std::sync::atomic::AtomicBool::new(false);
    let first_step = crate::game::steps_taken();
    let stage = |what: String| {
        if let Ok(mut c) = current.lock() {
            c.clone_from(&what);
        }
        send(generation, Update::Stage(what));
    };
    std::thread::scope(|scope| {
        scope.spawn(|| {
            let mut said = first_step;
            let mut waited = std::time::Duration::ZERO;
            let tick = std::time::Duration::from_millis(50);
            while !finished.load(std::sync::atomic::Ordering::Relaxed) {
                std::thread::sleep(tick);
                waited += tick;
                let steps = crate::game::steps_taken();
                if waited >= PROGRESS_EVERY && steps != said {
                    waited = std::time::Duration::ZERO;
                    said = steps;
                    let what = current.lock().map(|c| c.clone()).unwrap_or_default();
                    let progress = format!("{what}: {} steps", steps - first_step);
                    send(generation, Update::Stage(progress));
                }
            }
        });
        let flow = run_stages(job, &stage, send, jobs);
        finished.store(true, std::sync::atomic::Ordering::Relaxed);
        flow
    })
}

/// [`run_job`]'s own work.
fn run_stages(
    job: &Job,
    stage: &dyn Fn(String),
    send: &(dyn Fn(u64, Update) -> bool + Sync),
    jobs: &Receiver<Job>,
) -> Flow {
    let generation = job.generation;
    let (analysis, deferred) = match analyse(
        &job.source,
        &job.path,
        &job.accepted,
        job.node_budget,
        stage,
    ) {
        Ok((a, d)) => (Ok(Box::new(a)), d),
        Err(e) => (Err(e.to_string()), None),
    };
    if !send(generation, Update::Analysis(analysis)) {
        return Flow::Stop;
    }
    let Some(deferred) = deferred else {
        return Flow::Next(None);
    };
    if let Ok(newer) = jobs.try_recv() {
        return Flow::Next(Some(newer));
    }
    stage("solving the environment's side".into());
    let execution = deferred.execution().map_err(|e| e.to_string());
    if send(generation, Update::Execution(execution)) {
        Flow::Next(None)
    } else {
        Flow::Stop
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        self.jobs = None;
        // A running job stops at its next BDD operation; the process may exit before that.
        ops::request_cancel();
        let _ = self.handle.take();
    }
}
