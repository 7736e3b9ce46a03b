//! A ground call stops at the caller's deadline or interrupt flag.
//!
//! `q(X,Y,Z) :- p(X), p(Y), p(Z).` over `p(1..2000)` has 8·10⁹ instances: without the
//! checks in the join loops it runs for minutes or out of memory. Each test grounds on
//! a thread and waits for it with a generous timeout inside the harness (no timing is
//! asserted: a loaded machine may take longer, it only must not take forever).

mod support;

use aspire_ground::{Config, GroundError, Stop, Stopped};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};
use support::Session;

const HUGE: &str = "p(1..2000). q(X,Y,Z) :- p(X), p(Y), p(Z).";

/// Grounds `text` under `stop` on a thread; the result, or `None` if the call did not
/// return within `patience`.
fn ground_with(
    text: &'static str,
    stop: Stop,
    patience: Duration,
) -> Option<Result<(), GroundError>> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let mut s = Session::new(text, Config::default());
        s.grounder.set_stop(stop);
        let part = aspire_ground::Part::base(&mut s.symbols);
        let r = s
            .grounder
            .ground(&[part], &mut s.symbols, &mut s.diags)
            .map(|_| ());
        let _ = tx.send(r);
    });
    rx.recv_timeout(patience).ok()
}

#[test]
fn a_deadline_stops_a_huge_join() {
    let stop = Stop {
        deadline: Some(Instant::now() + Duration::from_millis(200)),
        interrupt: None,
    };
    let r = ground_with(HUGE, stop, Duration::from_secs(120))
        .expect("the ground call returns after its deadline");
    assert_eq!(r, Err(GroundError::Stopped(Stopped::TimeLimit)));
}

#[test]
fn an_interrupt_flag_stops_a_huge_join() {
    let flag = Arc::new(AtomicBool::new(false));
    let stop = Stop {
        deadline: None,
        interrupt: Some(flag.clone()),
    };
    let setter = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_millis(200));
        flag.store(true, Ordering::SeqCst);
    });
    let r = ground_with(HUGE, stop, Duration::from_secs(120))
        .expect("the ground call returns once the flag is set");
    setter.join().expect("the setter finishes");
    assert_eq!(r, Err(GroundError::Stopped(Stopped::Interrupted)));
}

#[test]
fn a_huge_interval_stops_too() {
    // No join at all: one interval literal with 2·10⁹ values.
    let stop = Stop {
        deadline: Some(Instant::now() + Duration::from_millis(200)),
        interrupt: None,
    };
    let r = ground_with(
        "q(X) :- X = 1..2000000000, X < 0.",
        stop,
        Duration::from_secs(120),
    )
    .expect("the ground call returns after its deadline");
    assert_eq!(r, Err(GroundError::Stopped(Stopped::TimeLimit)));
}

#[test]
fn a_call_within_its_limits_is_unchanged() {
    let flag = Arc::new(AtomicBool::new(false));
    let stop = Stop {
        deadline: Some(Instant::now() + Duration::from_secs(3600)),
        interrupt: Some(flag),
    };
    let r = ground_with(
        "p(1..30). q(X,Y) :- p(X), p(Y), X < Y.",
        stop,
        Duration::from_secs(120),
    )
    .expect("a small call returns");
    assert_eq!(r, Ok(()));
}
