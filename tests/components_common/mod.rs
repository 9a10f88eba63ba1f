//! Shared helpers of the whole-model tests (`simulate.rs`, `components_*.rs`): run a model
//! through the library API (flatten_request -> Simulation::new -> run) into memory, and
//! compare columns with closed forms or with a reference CSV (the MSL's Dymola results).

#![allow(dead_code)]

use std::path::PathBuf;

use oleo::diagnostics::Diagnostic;
use oleo::driver::{flatten_request, ModelRequest};
use oleo::output::read_csv;
use oleo::solve::simulate::{SimOptions, Simulation, Sink};

/// Keeps every row in memory.
#[derive(Default)]
pub struct Memory {
    pub names: Vec<String>,
    pub time: Vec<f64>,
    pub rows: Vec<Vec<f64>>,
}

impl Sink for Memory {
    fn header(&mut self, names: &[String]) -> Result<(), Diagnostic> {
        self.names = names.to_vec();
        Ok(())
    }
    fn row(&mut self, t: f64, values: &[f64]) -> Result<(), Diagnostic> {
        self.time.push(t);
        self.rows.push(values.to_vec());
        Ok(())
    }
}

impl Memory {
    pub fn col(&self, name: &str) -> Vec<f64> {
        let i = self
            .names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.names));
        self.rows.iter().map(|r| r[i]).collect()
    }

    /// Value of `name` in the last row.
    pub fn last(&self, name: &str) -> f64 {
        *self.col(name).last().expect("no rows")
    }

    /// Value of `name` in the row nearest to time `t`.
    pub fn at(&self, name: &str, t: f64) -> f64 {
        let i = self
            .time
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - t).abs().total_cmp(&(b.1 - t).abs()))
            .map(|(i, _)| i)
            .expect("no rows");
        self.col(name)[i]
    }
}

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// How a run is set up; `None` fields come from the model's `experiment` annotation.
#[derive(Default, Clone, Copy)]
pub struct Run<'a> {
    pub model: Option<&'a str>,
    pub params: &'a [&'a str],
    pub stop: Option<f64>,
    pub interval: Option<f64>,
    pub tolerance: Option<f64>,
}

pub fn render(lib: &oleo::library::Library, e: &[Diagnostic]) -> String {
    e.iter()
        .map(|d| d.render_plain(&lib.sources))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Flatten `file` (relative to the crate root) with `--param`-style overrides; panics with
/// the rendered diagnostics on failure. The library is returned for rendering later ones.
pub fn flatten(
    file: &str,
    model: Option<&str>,
    params: &[&str],
) -> (oleo::library::Library, oleo::flat::FlatModel) {
    let req = ModelRequest {
        file: root().join(file),
        model: model.map(str::to_string),
        params: params.iter().map(|s| s.to_string()).collect(),
        ignore_env: true,
        ..Default::default()
    };
    let (lib, flat) = flatten_request(&req);
    let flat = flat.unwrap_or_else(|e| panic!("{}", render(&lib, &e)));
    (lib, flat)
}

/// Simulate `file` (relative to the crate root) as `run` says; panics with the rendered
/// diagnostics on any failure.
pub fn simulate(file: &str, run: Run<'_>) -> Memory {
    let (lib, flat) = flatten(file, run.model, run.params);
    let mut sim = Simulation::new(&flat).unwrap_or_else(|e| panic!("{}", render(&lib, &e)));
    let opts = SimOptions::from_experiment(&flat.experiment, run.stop, run.interval, run.tolerance);
    let mut mem = Memory::default();
    sim.run(&opts, &mut mem)
        .unwrap_or_else(|e| panic!("{}", render(&lib, &e)));
    mem
}

/// Largest |ours[k] - exact(t_k)| over the rows.
pub fn max_err(time: &[f64], ours: &[f64], exact: impl Fn(f64) -> f64) -> f64 {
    time.iter()
        .zip(ours)
        .fold(0.0f64, |a, (&t, &x)| a.max((x - exact(t)).abs()))
}

/// Like [`max_err`], leaving out rows within `gap` of the instants in `skip` (jumps of a
/// discontinuous signal, where a row may show either side).
pub fn max_err_away_from(
    time: &[f64],
    ours: &[f64],
    skip: &[f64],
    gap: f64,
    exact: impl Fn(f64) -> f64,
) -> f64 {
    time.iter()
        .zip(ours)
        .filter(|(t, _)| skip.iter().all(|s| (*t - s).abs() > gap))
        .fold(0.0f64, |a, (&t, &x)| a.max((x - exact(t)).abs()))
}

/// Print the measured error next to its tolerance (visible with `--nocapture`) and assert.
pub fn check(label: &str, err: f64, tol: f64) {
    println!("{label}: max error {err:.3e} (tolerance {tol:.1e})");
    assert!(err <= tol, "{label}: max error {err:.3e} exceeds {tol:.1e}");
}

/// Linear interpolation of (time, values) at `t`; `time` ascending.
pub fn interp(time: &[f64], values: &[f64], t: f64) -> f64 {
    let k = time.partition_point(|&x| x < t);
    if k == 0 {
        return values[0];
    }
    if k >= time.len() {
        return values[time.len() - 1];
    }
    if (time[k] - t).abs() <= 1e-12 * t.abs().max(1.0) {
        return values[k];
    }
    let (t0, t1) = (time[k - 1], time[k]);
    values[k - 1] + (values[k] - values[k - 1]) * (t - t0) / (t1 - t0)
}

/// An MSL example's Dymola reference, from `../shared/reference/msl/<name>/`.
pub struct MslReference {
    pub dir: PathBuf,
    pub table: oleo::output::ResultTable,
    /// `comparisonSignals.txt` without `time`.
    pub signals: Vec<String>,
    pub stop_time: f64,
    pub interval: f64,
    pub tolerance: f64,
}

pub fn msl_reference(name: &str) -> MslReference {
    let dir = root().join("../shared/reference/msl").join(name);
    assert!(
        dir.is_dir(),
        "MSL reference folder {} is missing",
        dir.display()
    );
    let csv = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.extension().is_some_and(|x| x == "csv"))
        .unwrap_or_else(|| panic!("no CSV in {}", dir.display()));
    let table = read_csv(&csv).unwrap_or_else(|e| panic!("{}: {e:?}", csv.display()));
    let signals = std::fs::read_to_string(dir.join("comparisonSignals.txt"))
        .unwrap()
        .lines()
        .map(str::trim)
        .filter(|s| !s.is_empty() && *s != "time")
        .map(str::to_string)
        .collect();
    let creation = std::fs::read_to_string(dir.join("creation.txt")).unwrap();
    let setting = |key: &str| -> f64 {
        creation
            .lines()
            .find_map(|l| l.trim().strip_prefix(key))
            .and_then(|rest| rest.split("//").next())
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or_else(|| panic!("{key} missing in creation.txt of {name}"))
    };
    MslReference {
        dir,
        table,
        signals,
        stop_time: setting("StopTime="),
        interval: setting("Interval="),
        tolerance: setting("Tolerance="),
    }
}

/// Our deviation from one reference signal.
#[derive(Debug, Clone)]
pub struct Deviation {
    pub signal: String,
    /// max over the reference rows of |ours - reference|.
    pub max_abs: f64,
    /// `max_abs` relative to the signal's largest magnitude max|reference| (`max_abs`
    /// itself for a signal that is zero throughout).
    pub max_rel: f64,
    /// Time of the largest deviation.
    pub at: f64,
    /// Rows where |d| > rel_tol * max|reference| + abs_tol.
    pub failures: usize,
    pub rows: usize,
}

/// Compare `ours` with the reference at the reference's time points: our result is
/// interpolated linearly where the grids differ; where the reference repeats a time stamp
/// (an event: the values before and after), a row counts as matched by the closer of the
/// duplicates. Criterion per row: |d| <= rel_tol * max|reference signal| + abs_tol.
pub fn compare(
    ours: &Memory,
    reference: &MslReference,
    rel_tol: f64,
    abs_tol: f64,
) -> Vec<Deviation> {
    let rt = reference
        .table
        .time()
        .expect("reference has no time column");
    reference
        .signals
        .iter()
        .map(|name| {
            let rv = reference
                .table
                .column(name)
                .unwrap_or_else(|| panic!("reference has no column {name}"));
            let ov = ours.col(name);
            let scale = rv.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            let (mut max_abs, mut at, mut failures, mut rows) = (0.0f64, 0.0, 0, 0);
            let mut k = 0;
            while k < rt.len() {
                let mut j = k + 1;
                while j < rt.len() && rt[j] == rt[k] {
                    j += 1;
                }
                let o = interp(&ours.time, &ov, rt[k]);
                let d = rv[k..j]
                    .iter()
                    .map(|r| (o - r).abs())
                    .fold(f64::INFINITY, f64::min);
                if d > max_abs {
                    max_abs = d;
                    at = rt[k];
                }
                if d > rel_tol * scale + abs_tol {
                    failures += 1;
                }
                rows += 1;
                k = j;
            }
            Deviation {
                signal: name.clone(),
                max_abs,
                // A signal that is identically zero has no scale: report the absolute value.
                max_rel: if scale > 0.0 {
                    max_abs / scale
                } else {
                    max_abs
                },
                at,
                failures,
                rows,
            }
        })
        .collect()
}

/// Print each deviation (visible with `--nocapture`).
pub fn report(example: &str, devs: &[Deviation]) {
    for d in devs {
        println!(
            "{example} {}: max |d| = {:.3e} at t = {:.4}, relative to max|ref| {:.3e}, {} of {} rows outside",
            d.signal, d.max_abs, d.at, d.max_rel, d.failures, d.rows
        );
    }
}

/// Classical fourth-order Runge-Kutta for x' = f(t, x) from `x0` at 0, with `steps` steps
/// per `dt_out`, sampled at k*dt_out for k = 0..=n_out: an independent reference for the
/// linear examples (its error ~ (w h)^4 is far below the tolerances used).
pub fn rk4(
    f: impl Fn(f64, &[f64], &mut [f64]),
    x0: &[f64],
    dt_out: f64,
    n_out: usize,
    steps: usize,
) -> Vec<Vec<f64>> {
    let n = x0.len();
    let h = dt_out / steps as f64;
    let mut x = x0.to_vec();
    let mut out = vec![x.clone()];
    let (mut k1, mut k2, mut k3, mut k4, mut tmp) = (
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
    );
    for k in 0..n_out {
        for s in 0..steps {
            let t = k as f64 * dt_out + s as f64 * h;
            f(t, &x, &mut k1);
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * h * k1[i];
            }
            f(t + 0.5 * h, &tmp, &mut k2);
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * h * k2[i];
            }
            f(t + 0.5 * h, &tmp, &mut k3);
            for i in 0..n {
                tmp[i] = x[i] + h * k3[i];
            }
            f(t + h, &tmp, &mut k4);
            for i in 0..n {
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        out.push(x.clone());
    }
    out
}
