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
            let mut worst_fd = 0.0f64;
            for i in 0..n * n {
                let scale = runtime[i].abs().max(1.0);
                let exact = (runtime[i] - entries[i]).abs() / scale;
                if exact > 1e-12 {
                    failures.push(format!(
                        "{file}, cj = {cj}: entry ({}, {}) is {} from the runtime, {} from the entries",
                        i / n, i % n, runtime[i], entries[i]
                    ));
                }
                let d = fds
                    .iter()
                    .map(|fd| (runtime[i] - fd[i]).abs() / scale)
                    .fold(f64::INFINITY, f64::min);
                worst_fd = worst_fd.max(d);
            }
            println!("{file}: n = {n}, cj = {cj}: worst relative difference to central differences {worst_fd:.2e}");
            // The best step is good to 1e-9 for the mechanical models; for the hydraulic
            // ones rounding leaves eps · 1e7 / 1e-3 ≈ 2e-6 (5.4e-6 measured). A wrong or
            // missing term is off by far more than 1e-4.
            if worst_fd.is_nan() || worst_fd > 1e-4 {
                failures.push(format!(
                    "{file}, cj = {cj}: iteration matrix differs from central differences by {worst_fd:.2e}"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
