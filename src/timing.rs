//! Opt-in wall-clock timings of the pipeline's phases (`oleo check/simulate --timings`).
//!
//! Off unless [`enable`] was called on the thread; then each [`record`] appends a
//! `(phase, seconds)` pair that the caller collects with [`take`]. Recording costs one
//! `Instant::now()` and a thread-local lookup, so the library calls it unconditionally.

use std::cell::RefCell;
use std::time::Instant;

thread_local! {
    static PHASES: RefCell<Option<Vec<(&'static str, f64)>>> = const { RefCell::new(None) };
}

/// Start recording on this thread (clears earlier records).
pub fn enable() {
    PHASES.with(|p| *p.borrow_mut() = Some(Vec::new()));
}

/// Record `phase` as lasting from `since` until now; returns now (the next phase's start).
pub fn record(phase: &'static str, since: Instant) -> Instant {
    let now = Instant::now();
    PHASES.with(|p| {
        if let Some(v) = p.borrow_mut().as_mut() {
            v.push((phase, (now - since).as_secs_f64()));
        }
    });
    now
}

/// The records so far, in order (empty when not enabled); recording stays on.
pub fn take() -> Vec<(&'static str, f64)> {
    PHASES.with(|p| {
        p.borrow_mut()
            .as_mut()
            .map(std::mem::take)
            .unwrap_or_default()
    })
}
