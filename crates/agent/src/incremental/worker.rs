//! The second thread of a run: background jobs, one at a time, each giving back what it
//! worked on (the incremental reasoner's session).
//!
//! A thread kept for the run starts each job at once and with its allocator's memory at
//! hand; with a thread made per job, a step could wait longer for a job than the job
//! itself took. A job is handed over with [`Worker::run`]; its result comes back
//! through [`Worker::result`], in order. Dropping the worker ends the thread's loop
//! (after the job at hand) and joins it.

use std::sync::mpsc;
use std::thread::JoinHandle;

/// A job: work in the background that gives back a `T`.
pub(super) type Job<T> = Box<dyn FnOnce() -> T + Send>;

/// One thread for a run's background jobs.
pub(super) struct Worker<T> {
    /// `None` once the worker is dropped (the thread's loop ends).
    jobs: Option<mpsc::Sender<Job<T>>>,
    done: mpsc::Receiver<T>,
    thread: Option<JoinHandle<()>>,
}

impl<T: Send + 'static> Worker<T> {
    pub(super) fn new() -> Worker<T> {
        let (jobs, inbox) = mpsc::channel::<Job<T>>();
        let (outbox, done) = mpsc::channel();
        let thread = std::thread::spawn(move || {
            for job in inbox {
                if outbox.send(job()).is_err() {
                    break;
                }
            }
        });
        Worker {
            jobs: Some(jobs),
            done,
            thread: Some(thread),
        }
    }

    /// Hands `job` to the thread. A send fails only if the thread is gone; the next
    /// [`Worker::result`] says so.
    pub(super) fn run(&self, job: Job<T>) {
        if let Some(jobs) = &self.jobs {
            let _ = jobs.send(job);
        }
    }

    /// The result of the oldest job not yet collected (`None`: the thread failed).
    pub(super) fn result(&self) -> Option<T> {
        self.done.recv().ok()
    }
}

impl<T> Drop for Worker<T> {
    fn drop(&mut self) {
        self.jobs = None;
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

impl<T> std::fmt::Debug for Worker<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Worker").finish_non_exhaustive()
    }
}
