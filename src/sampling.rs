//! The default output interval: fine enough to draw the fastest oscillation the model
//! starts with. `(stop - start)/500` misses a 54 Hz shimmy over 2 s (4.6 rows a period,
//! clipped peaks), so when neither the command line nor the `experiment` annotation sets
//! an interval, the linearisation at the consistent start decides: at least
//! [`POINTS_PER_PERIOD`] rows over the period of its fastest oscillatory mode.

use crate::control::eigen;
use crate::linearize::linearize;
use crate::solve::simulate::Simulation;

/// Rows per period of the fastest oscillatory mode, at least.
pub const POINTS_PER_PERIOD: f64 = 20.0;
/// The interval without oscillations: this many rows over the run.
pub const DEFAULT_ROWS: f64 = 500.0;
/// Never more rows than this from the default (a stiff oil column at kHz over minutes).
pub const MAX_ROWS: f64 = 100_000.0;
/// Above this many states the eigenvalues (dense, O(n³)) cost more than they save.
pub const MAX_STATES: usize = 2000;
/// Modes damped more than this do not visibly oscillate and need no resolving.
pub const MAX_DAMPING: f64 = 0.9;

/// How the default interval was chosen.
#[derive(Debug, Clone, PartialEq)]
pub enum Choice {
    /// (stop - start)/500: no oscillatory mode faster than that grid resolves.
    Plain,
    /// Refined for a mode of this frequency [Hz]; `capped` when [`MAX_ROWS`] stopped it
    /// short of [`POINTS_PER_PERIOD`].
    Mode { frequency_hz: f64, capped: bool },
    /// Not analysed: too many states for a dense eigenvalue problem.
    NotAnalysed { reason: String },
    /// The start could not be linearised; the run will report why.
    Failed,
}

/// The default output interval over `[start, stop]` and why.
pub fn default_interval(sim: &mut Simulation, start: f64, stop: f64) -> (f64, Choice) {
    let span = stop - start;
    let plain = span / DEFAULT_ROWS;
    let states = sim.dae.y.iter().filter(|e| e.differential).count();
    if states == 0 {
        return (plain, Choice::Plain);
    }
    if states > MAX_STATES {
        let reason = format!("{states} states (the analysis stops at {MAX_STATES})");
        return (plain, Choice::NotAnalysed { reason });
    }
    match fastest_oscillation_hz(sim, start) {
        Ok(None) => (plain, Choice::Plain),
        Ok(Some(f)) => interval_for(span, f),
        Err(()) => (plain, Choice::Failed),
    }
}

/// The interval for a run of length `span` with a mode of `frequency_hz`.
pub fn interval_for(span: f64, frequency_hz: f64) -> (f64, Choice) {
    let plain = span / DEFAULT_ROWS;
    let wanted = round_down(1.0 / (frequency_hz * POINTS_PER_PERIOD));
    if wanted >= plain {
        return (plain, Choice::Plain);
    }
    let floor = span / MAX_ROWS;
    let capped = wanted < floor;
    (
        wanted.max(floor),
        Choice::Mode {
            frequency_hz,
            capped,
        },
    )
}

/// The largest 1, 2 or 5 times a power of ten not above `x` (a grid people read).
fn round_down(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return x;
    }
    let mut p = 10f64.powf(x.log10().floor());
    // log10 may land just below an exact power of ten.
    if x / p >= 10.0 * (1.0 - 1e-9) {
        p *= 10.0;
    }
    let m = x / p * (1.0 + 1e-9);
    let step = if m >= 5.0 {
        5.0
    } else if m >= 2.0 {
        2.0
    } else {
        1.0
    };
    step * p
}

/// The frequency [Hz] of the fastest oscillatory mode of the linearisation at the
/// consistent start, or `None` when no mode oscillates.
fn fastest_oscillation_hz(sim: &mut Simulation, start: f64) -> Result<Option<f64>, ()> {
    let op = sim.initialize(start).map_err(drop)?;
    let lin = linearize(&mut sim.dae, &op, &[], &[]).map_err(drop)?;
    let n = lin.a.len();
    let a = faer::Mat::from_fn(n, n, |i, j| lin.a[i][j]);
    let modes = eigen(&a).map_err(drop)?;
    let fastest = modes
        .iter()
        .filter(|m| m.imag.abs() > 0.0 && m.frequency_hz.is_finite())
        .filter(|m| m.damping_ratio < MAX_DAMPING)
        .map(|m| m.frequency_hz)
        .fold(None, |acc: Option<f64>, f| {
            Some(acc.map_or(f, |a| a.max(f)))
        });
    Ok(fastest)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twenty_rows_a_period_or_the_plain_grid() {
        // 2 s at 54 Hz: 1/(54*20) = 0.926 ms, finer than 2/500 = 4 ms; read as 0.5 ms.
        let (dt, c) = interval_for(2.0, 54.0);
        assert_eq!(dt, 5e-4);
        assert_eq!(
            c,
            Choice::Mode {
                frequency_hz: 54.0,
                capped: false
            }
        );
        // A slow mode: the plain grid already resolves it.
        assert_eq!(interval_for(2.0, 1.0), (0.004, Choice::Plain));
        // 10 kHz over 100 s would be 2e7 rows: capped at MAX_ROWS.
        let (dt, c) = interval_for(100.0, 1e4);
        assert!((dt - 100.0 / MAX_ROWS).abs() < 1e-15);
        assert!(matches!(c, Choice::Mode { capped: true, .. }));
    }

    #[test]
    fn intervals_are_read_off_a_1_2_5_grid() {
        assert_eq!(round_down(1e-3), 1e-3);
        assert_eq!(round_down(0.0010000000126), 1e-3);
        assert_eq!(round_down(0.000999), 5e-4);
        assert_eq!(round_down(0.0049), 2e-3);
        assert_eq!(round_down(7.0), 5.0);
        assert_eq!(round_down(20.0), 20.0);
    }
}
