//! SIGINT (Ctrl-C), SIGTERM and SIGHUP: stop the running solve call and print what was
//! found, as clingo does for all three (clasp's `getSignals`).
//!
//! The signal handler (installed once, by the `ctrlc` crate with its `termination`
//! feature, which adds SIGTERM and SIGHUP: safe signal handling needs FFI, which our
//! `unsafe_code = deny` lint rightly forbids here) sets a global flag and, when a solver
//! is running, that solver's interrupt flag. The solve call then returns with the
//! models found so far, the summary says `INTERRUPTED : 1` (a JSON document is
//! completed), and the exit code gets clasp's interrupt bit (1). Grounding watches a
//! flag of its own, registered the same way (`solve::ground_stop`); a second signal
//! exits at once.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

static INTERRUPTED: AtomicBool = AtomicBool::new(false);
static CURRENT: Mutex<Option<Arc<AtomicBool>>> = Mutex::new(None);

/// Installs the handler (once; later calls do nothing).
pub fn install() {
    let _ = ctrlc::set_handler(|| {
        // A second signal ends the process at once.
        if INTERRUPTED.swap(true, Ordering::SeqCst) {
            crate::eout!("*** Info : (aspire): INTERRUPTED by signal!");
            std::process::exit(1);
        }
        if let Ok(slot) = CURRENT.lock()
            && let Some(flag) = slot.as_ref()
        {
            flag.store(true, Ordering::SeqCst);
        }
    });
}

/// Registers the interrupt flag of the solver about to run (set at once if a signal
/// already came).
pub fn watch(flag: Arc<AtomicBool>) {
    if INTERRUPTED.load(Ordering::SeqCst) {
        flag.store(true, Ordering::SeqCst);
    }
    if let Ok(mut slot) = CURRENT.lock() {
        *slot = Some(flag);
    }
}

/// Whether a signal came.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::SeqCst)
}
