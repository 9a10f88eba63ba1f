//! The iteration matrix IDA receives, `∂F/∂y + cj ∂F/∂y'` (the Jacobian tape's entries
//! summed into the pattern's slots by `System::eval_iteration_into`). Checked against an
//! independent reference, the central difference of the residual tape along
//! `(e_j, cj e_j)`: `d/dh F(y + h e_j, y' + cj h e_j) = ∂F/∂y_j + cj ∂F/∂y'_j`, and the
//! slot assembly against the entries summed here, for models with every kind of equation
//! (mechanics, index reduction, hydraulics with regularised square roots, tyres, events).

mod components_common;

use components_common::{flatten, render};
use oleo::solve::dae::Dae;
use oleo::solve::runtime::{Compiled, Frozen, System};

/// The full DAE of `file` as IDA would see it, with the start values of the knowns.
fn system(file: &str) -> System {
    let (lib, flat) = flatten(file, None, &[]);
    let mut dae = Dae::build(&flat).unwrap_or_else(|e| panic!("{file}: {}", render(&lib, &e)));
    let compiled =
        Compiled::new(&mut dae, &[]).unwrap_or_else(|e| panic!("{file}: compile failed: {e}"));
    let known = compiled.known_from(&dae.known_start);
    let held = vec![false; compiled.crossings.len()];
    let pre = vec![0.5; compiled.pre_sources.len()];
    System::new(
        compiled,
        known,
        pre,
        Frozen {
            held,
            initial: false,
            lambda: None,
        },
    )
}

/// A deterministic point with every entry in [0.5, 1.5] (away from zero, where the
/// models' square roots and divisions are smooth).
fn point(n: usize, seed: f64) -> Vec<f64> {
    (0..n)
        .map(|i| 1.0 + 0.5 * (seed * (i as f64 + 1.0)).sin())
        .collect()
}

/// Dense row-major `n × n` iteration matrix as the runtime assembles it for IDA.
fn from_runtime(sys: &mut System, y: &[f64], yp: &[f64], cj: f64) -> Vec<f64> {
    let n = sys.compiled.n;
    let pattern = sys.compiled.pattern.clone();
    let mut values = vec![0.0; pattern.len()];
    sys.eval_iteration_into(0.1, cj, y, yp, &mut values)
        .unwrap_or_else(|e| panic!("iteration matrix: {e}"));
    let mut j = vec![0.0; n * n];
    for (&(r, c), v) in pattern.iter().zip(values) {
        j[r * n + c] += v;
    }
    j
}

/// The same matrix from the Jacobian entries (∂F/∂y columns < n, ∂F/∂y' columns ≥ n).
fn from_entries(sys: &mut System, y: &[f64], yp: &[f64], cj: f64) -> Vec<f64> {
    let n = sys.compiled.n;
    let entries = sys.compiled.jacobian.entries.clone();
    let values = sys
        .eval_jacobian_entries(0.1, y, yp)
        .unwrap_or_else(|e| panic!("Jacobian tape: {e}"))
        .to_vec();
    let mut j = vec![0.0; n * n];
    for (&(r, c), v) in entries.iter().zip(values) {
        j[r * n + c % n] += if c >= n { cj * v } else { v };
    }
    j
}

/// Central differences of the residual along `(e_j, cj e_j)`, column by column, with the
/// step `rel · max(|y_j|, 1)`.
fn by_differences(sys: &mut System, y: &[f64], yp: &[f64], cj: f64, rel: f64) -> Vec<f64> {
    let n = sys.compiled.n;
    let mut j = vec![0.0; n * n];
    let (mut rp, mut rm) = (vec![0.0; n], vec![0.0; n]);
    for col in 0..n {
        let h = rel * y[col].abs().max(1.0);
        let (mut yh, mut yph) = (y.to_vec(), yp.to_vec());
        yh[col] = y[col] + h;
        yph[col] = yp[col] + cj * h;
        sys.eval_residual(0.1, &yh, &yph, &mut rp)
            .unwrap_or_else(|e| panic!("residual: {e}"));
        yh[col] = y[col] - h;
        yph[col] = yp[col] - cj * h;
        sys.eval_residual(0.1, &yh, &yph, &mut rm)
            .unwrap_or_else(|e| panic!("residual: {e}"));
        for row in 0..n {
            j[row * n + col] = (rp[row] - rm[row]) / (2.0 * h);
        }
    }
    j
}

/// The entry farthest from central differences, relative to what the differences can
/// resolve, if any is beyond it: `(index, error, allowed)`, and the worst ratio.
///
/// Each entry is compared with the closest of the steps (a wrong entry is off at every
/// step). What is allowed scales with the entry, with the differences' own disagreement
/// between neighbouring steps, and with their rounding floor, never with a floor of 1:
/// 1e-6 |entry| + 10 min_k |fd_k - fd_(k+1)| + 10 eps S_i / h_j, where S_i =
/// sum_k |J_ik| max(|y_k|, 1) is the size of row i's terms and h_j = 1e-3 max(|y_j|, 1) the
/// largest step. Entries below that floor (a leakage of 1e-14 in a row of flows of 1) are
/// what differences cannot see; [`resolvable`] says which are judged.
fn off_differences(
    runtime: &[f64],
    fds: &[Vec<f64>],
    y: &[f64],
) -> (Option<(usize, f64, f64)>, f64) {
    let mut bad = None;
    let mut worst = 0.0f64;
    for (i, &x) in runtime.iter().enumerate() {
        let err = fds
            .iter()
            .map(|fd| (x - fd[i]).abs())
            .fold(f64::INFINITY, f64::min);
        let ratio = err / allowed(runtime, fds, y, i);
        if (ratio.is_nan() || ratio > 1.0) && bad.is_none() {
            bad = Some((i, err, allowed(runtime, fds, y, i)));
        }
        if ratio > worst || ratio.is_nan() {
            worst = ratio;
        }
    }
    (bad, worst)
}

/// What [`off_differences`] allows entry `i` (row-major, n = y.len()) to differ by.
fn allowed(runtime: &[f64], fds: &[Vec<f64>], y: &[f64], i: usize) -> f64 {
    let n = y.len();
    let (row, col) = (i / n, i % n);
    let noise = fds
        .windows(2)
        .map(|w| (w[0][i] - w[1][i]).abs())
        .fold(f64::INFINITY, f64::min);
    let size: f64 = (0..n)
        .map(|k| runtime[row * n + k].abs() * y[k].abs().max(1.0))
        .sum();
    let floor = f64::EPSILON * size / (1e-3 * y[col].abs().max(1.0));
    1e-6 * runtime[i].abs() + 10.0 * noise + 10.0 * floor + f64::MIN_POSITIVE
}

/// Whether central differences can resolve entry `i`: a change of the entry by its own
/// size exceeds what [`off_differences`] allows.
fn resolvable(runtime: &[f64], fds: &[Vec<f64>], y: &[f64], i: usize) -> bool {
    runtime[i] != 0.0 && 2.0 * runtime[i].abs() > allowed(runtime, fds, y, i)
}

#[test]
fn iteration_tape_matches_differences_and_entries() {
    let files = [
        "models/ShimmySomieski.mo",
        "models/ShimmyMagicFormula.mo",
        "tests/sim/Pendulum.mo",
        "tests/sim/MassChain.mo",
        "tests/sim/BouncingBall.mo",
        "tests/hydraulics/CylinderSteady.mo",
        "tests/hydraulics/ReliefValveFlow.mo",
        "models/ValveCylinder.mo",
    ];
    let mut failures = Vec::new();
    let mut mutants_tried = 0;
    for file in files {
        let mut sys = system(file);
        let n = sys.compiled.n;
        for (k, cj) in [0.0, 1.0, 2.5e3].into_iter().enumerate() {
            let y = point(n, 0.7 + k as f64);
            let yp = point(n, 1.3 + k as f64);
            let runtime = from_runtime(&mut sys, &y, &yp, cj);
            let entries = from_entries(&mut sys, &y, &yp, cj);
            // The hydraulic residuals add terms of 1e7 (pressures in Pa) to terms of 1: a
            // small step loses digits to rounding, a large one to curvature. Each entry is
            // compared with the best of four steps; a wrong entry is off at every step.
            let fds: Vec<Vec<f64>> = [1e-3, 1e-4, 1e-5, 1e-6]
                .into_iter()
                .map(|rel| by_differences(&mut sys, &y, &yp, cj, rel))
                .collect();
            for i in 0..n * n {
                let scale = runtime[i].abs().max(f64::MIN_POSITIVE);
                if (runtime[i] - entries[i]).abs() > 1e-12 * scale {
                    failures.push(format!(
                        "{file}, cj = {cj}: entry ({}, {}) is {} from the runtime, {} from the entries",
                        i / n, i % n, runtime[i], entries[i]
                    ));
                }
            }
            let (bad, worst) = off_differences(&runtime, &fds, &y);
            println!(
                "{file}: n = {n}, cj = {cj}: worst |entry - differences| / allowed {worst:.2e}"
            );
            if let Some((i, err, allowed)) = bad {
                failures.push(format!(
                    "{file}, cj = {cj}: entry ({}, {}) = {} is {err:.2e} from central differences (allowed {allowed:.2e})",
                    i / n, i % n, runtime[i]
                ));
            }
            // The check must see a wrong small entry: every resolvable entry below 1e-5
            // flipped and tripled (a mutation that passed the former max(|entry|, 1)
            // scaling) fails it.
            let mutated: Vec<f64> = (0..n * n)
                .map(|i| {
                    let x = runtime[i];
                    if x.abs() < 1e-5 && resolvable(&runtime, &fds, &y, i) {
                        -3.0 * x
                    } else {
                        x
                    }
                })
                .collect();
            if mutated != runtime {
                mutants_tried += 1;
                if off_differences(&mutated, &fds, &y).0.is_none() {
                    failures.push(format!(
                        "{file}, cj = {cj}: small entries flipped and tripled pass the comparison"
                    ));
                }
            }
        }
    }
    assert!(
        mutants_tried >= 3,
        "only {mutants_tried} matrices have small entries"
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
