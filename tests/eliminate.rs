//! Eliminating the explicit algebraic unknowns (`solve::eliminate`) must not change any
//! result: every model here is simulated twice, as the full DAE (every unknown integrated
//! by IDA, the path all other references were first checked on) and eliminated, at a
//! tight tolerance, and every column of the two runs is compared. The reference is the
//! full-DAE run: a different system of equations for IDA (10 unknowns instead of 3 for
//! Somieski), solved independently.

mod components_common;

use components_common::{flatten, render, Memory};
use oleo::solve::simulate::{SimOptions, Simulation};

/// Both runs of one model: (full, eliminated, unknowns full, unknowns eliminated), and
/// each column's unit (empty where it has none).
fn both(file: &str, model: Option<&str>, stop: Option<f64>) -> (Runs, usize, usize) {
    let mut out = Vec::new();
    let mut units = Vec::new();
    for eliminate in [false, true] {
        let (lib, flat) = flatten(file, model, &[]);
        let mut sim = Simulation::with_elimination(&flat, eliminate)
            .unwrap_or_else(|e| panic!("{file}: {}", render(&lib, &e)));
        let mut opts = SimOptions::from_experiment(&flat.experiment, stop, None, Some(1e-10));
        // Some of these models grow without bound (ProductStart: e^(25 t)); the
        // comparison is about the two paths, not about divergence.
        opts.max_abs = f64::INFINITY;
        let mut mem = Memory::default();
        let stats = sim
            .run(&opts, &mut mem)
            .unwrap_or_else(|e| panic!("{file}: {}", render(&lib, &e)));
        units = mem
            .names
            .iter()
            .map(|n| {
                flat.var_id(n)
                    .and_then(|v| flat.variables[v].unit.clone())
                    .unwrap_or_default()
            })
            .collect();
        out.push((mem, stats.unknowns));
    }
    let (elim, n_elim) = out.pop().expect("two runs");
    let (full, n_full) = out.pop().expect("two runs");
    (Runs { full, elim, units }, n_full, n_elim)
}

/// The full and the eliminated run of one model, and the columns' units.
struct Runs {
    full: Memory,
    elim: Memory,
    units: Vec<String>,
}

/// Largest difference over all columns and rows, relative to each column's own range;
/// a column that stays near zero (a free end's force: 0 in one run, 1e-11 in the other)
/// is compared with 1e-6 of the largest range among the columns of its unit (the
/// algebraic unknowns are converged relative to the quantities they balance, not to 1).
fn worst_difference(runs: &Runs) -> (f64, String) {
    let (full, elim) = (&runs.full, &runs.elim);
    assert_eq!(full.names, elim.names, "the same columns");
    assert_eq!(full.time, elim.time, "the same rows");
    let range: Vec<f64> = (0..full.names.len())
        .map(|c| full.rows.iter().fold(0.0f64, |a, r| a.max(r[c].abs())))
        .collect();
    let mut by_unit: std::collections::HashMap<&str, f64> = Default::default();
    for (u, r) in runs.units.iter().zip(&range) {
        let m = by_unit.entry(u.as_str()).or_insert(0.0);
        *m = m.max(*r);
    }
    let mut worst = (0.0, String::new());
    for (c, name) in full.names.iter().enumerate() {
        let scale = range[c]
            .max(1e-6 * by_unit[runs.units[c].as_str()])
            .max(f64::MIN_POSITIVE);
        for (a, b) in full.rows.iter().zip(&elim.rows) {
            let d = (a[c] - b[c]).abs() / scale;
            if d > worst.0 || (d.is_nan() && !worst.0.is_nan()) {
                worst = (d, name.clone());
            }
        }
    }
    worst
}

#[test]
fn somieski_integrates_its_three_states_only() {
    // psi, omega and the tyre's lateral deflection y are the states (thesis eqs 2.1-2.6);
    // the slip angle, the tyre force and the four moments are explicit.
    let (runs, n_full, n_elim) = both("models/ShimmySomieski.mo", None, Some(0.5));
    assert_eq!((n_full, n_elim), (10, 3));
    let (d, col) = worst_difference(&runs);
    println!("Somieski: worst relative difference {d:.3e} in {col}");
    assert!(d <= 1e-6, "{col}: {d:.3e}");
}

#[test]
fn every_sample_model_gives_the_same_results() {
    // The last number is the unknowns left for IDA (the states, where every algebraic
    // unknown is explicit; more where a loop or a nonlinear equation remains).
    let cases: &[(&str, Option<&str>, Option<f64>, usize)] = &[
        ("tests/sim/MassSpringDamper.mo", None, None, 2),
        ("tests/sim/ForcedMassSpringDamper.mo", None, None, 2),
        ("tests/sim/MassChain.mo", None, None, 100),
        ("tests/sim/BouncingBall.mo", None, None, 2),
        ("tests/sim/Pendulum.mo", None, None, 8),
        ("tests/sim/RigidInertias.mo", None, None, 5),
        ("tests/sim/SteadyStart.mo", None, None, 1),
        ("tests/sim/HomotopyStart.mo", None, None, 2),
        ("tests/sim/ProductStart.mo", None, None, 2),
        ("tests/sim/StrictRelations.mo", None, None, 1),
        ("tests/sim/WhileFunction.mo", None, None, 2),
        ("tests/sim/Robertson.mo", None, None, 2),
        ("tests/hydraulics/AccumulatorFill.mo", None, None, 1),
        ("tests/hydraulics/CylinderSteady.mo", None, None, 4),
        ("tests/hydraulics/DirectionalValveFlows.mo", None, None, 1),
        ("tests/hydraulics/ReliefValveFlow.mo", None, None, 2),
        ("tests/models/ElectricalRLC.mo", None, None, 2),
        ("tests/models/TwoInertia.mo", None, None, 4),
        ("models/ShimmyStringTyre.mo", None, Some(0.3), 3),
        ("models/ShimmyMagicFormula.mo", None, Some(0.3), 3),
        ("models/ShimmyPid.mo", None, Some(0.3), 5),
        ("models/ShimmyLqr.mo", None, Some(0.3), 3),
        ("models/HydraulicSupply.mo", None, Some(0.5), 6),
        ("models/ValveCylinder.mo", None, Some(0.5), 26),
    ];
    let mut failures = Vec::new();
    for &(file, model, stop, left) in cases {
        let (runs, n_full, n_elim) = both(file, model, stop);
        let (d, col) = worst_difference(&runs);
        println!(
            "{file}: {n_full} -> {n_elim} unknowns, worst relative difference {d:.3e} in {col}"
        );
        if d.is_nan() || d > 1e-5 {
            failures.push(format!("{file}: {col} differs by {d:.3e}"));
        }
        if n_elim != left {
            failures.push(format!("{file}: {n_elim} unknowns left, expected {left}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
