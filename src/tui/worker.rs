//! The background synthesis worker: the UI sends jobs and keeps drawing; results come back
//! tagged with the job's generation, and a result for an older job than the latest is
//! dropped (a newer edit or toggle supersedes it: the user never sees a stale verdict).

use super::analysis::{Analysis, analyse};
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
}

/// What came back: the analysis, or the error as the user should read it.
pub struct Done {
    pub generation: u64,
    pub result: Result<Analysis, String>,
}

/// The worker thread and its channels.
pub struct Worker {
    jobs: Option<Sender<Job>>,
    pub results: Receiver<Done>,
    handle: Option<JoinHandle<()>>,
}

impl Worker {
    /// Starts the thread. `wake` is called after each result (the UI uses it to stop
    /// waiting for input).
    pub fn start(wake: impl Fn() + Send + 'static) -> Worker {
        let (job_tx, job_rx) = channel::<Job>();
        let (done_tx, done_rx) = channel::<Done>();
        let handle = std::thread::spawn(move || {
            while let Ok(mut job) = job_rx.recv() {
                // Only the newest pending job matters.
                while let Ok(newer) = job_rx.try_recv() {
                    job = newer;
                }
                let result =
                    analyse(&job.source, &job.path, &job.accepted).map_err(|e| e.to_string());
                if done_tx
                    .send(Done {
                        generation: job.generation,
                        result,
                    })
                    .is_err()
                {
                    break;
                }
                wake();
            }
        });
        Worker {
            jobs: Some(job_tx),
            results: done_rx,
            handle: Some(handle),
        }
    }

    /// Queues a job (a newer one replaces any not yet started).
    pub fn submit(&self, job: Job) {
        if let Some(tx) = &self.jobs {
            let _ = tx.send(job);
        }
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        self.jobs = None;
        // A running synthesis cannot be interrupted inside a BDD operation; the thread ends
        // after it, and the process may exit before that.
        let _ = self.handle.take();
    }
}
