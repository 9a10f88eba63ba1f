//! Initialisation (issue 13, parts 6 and 10): consistent but singular starts, initial
//! algorithms, parameters computed at initialisation, and models without continuous
//! unknowns, each compared with a closed form or a SciPy reference in `tests/reference/`.
//! The warnings and errors of the initial system are in `tests/bad/` (`warn_init_*`,
//! `num_init_*`).

mod components_common;

use components_common::{flatten, render, root, simulate, Memory, Run};
use oleo::output::read_csv;
use oleo::solve::simulate::{SimOptions, Simulation};
use oleo::solve::sparse_newton::LinearPath;

fn run(file: &str) -> Memory {
    simulate(file, Run::default())
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "different numbers of rows");
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

/// The Cartesian pendulum against the angle-coordinate SciPy reference `name`: the
/// constraint at every row and the positions, velocities and rod force.
fn pendulum_matches(r: &Memory, name: &str) {
    let refr = read_csv(root().join("tests/reference").join(name)).expect("reference");
    let rt = refr.time().expect("time column");
    assert_eq!(r.time.len(), rt.len(), "rows");
    for (a, b) in r.time.iter().zip(rt) {
        assert!((a - b).abs() < 1e-9, "time grid differs: {a} vs {b}");
    }
    let (x, y) = (r.col("x"), r.col("y"));
    // Output rows are projected onto the equations, so the position constraint (an
    // equation of the index-reduced DAE) holds to rounding at every row.
    let drift = x
        .iter()
        .zip(&y)
        .fold(0.0f64, |a, (x, y)| a.max((x * x + y * y - 1.0).abs()));
    assert!(drift < 1e-8, "{name}: constraint drift {drift}");
    // rtol 1e-8 (the models' annotation) over 5 s, about 2.5 periods: the phase error
    // stays below 1e-5 of the amplitude (the 30-degree case in simulate.rs agrees).
    for (ours, theirs) in [
        ("x", "x"),
        ("y", "y"),
        ("vx", "vx"),
        ("vy", "vy"),
        ("F", "tension"),
    ] {
        let reference = refr.column(theirs).expect("column");
        let scale = reference.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let d = max_abs_diff(&r.col(ours), reference) / scale;
        assert!(d < 1e-5, "{name}: {ours} relative difference {d}");
    }
}

#[test]
fn pendulum_started_at_the_bottom_with_a_vanishing_constraint_gradient_initialises_and_swings() {
    // y = -L fixed at the bottom: x^2 + y^2 = L^2 has the double root x = 0 there, so the
    // initial system's Jacobian is singular (∂/∂x = 2x = 0) although the start is
    // consistent. The least-squares step solves it; the run matches the SciPy reference
    // (theta' (0) = 1 rad/s, amplitude 18.4 degrees).
    let r = run("tests/sim/PendulumBottom.mo");
    assert_eq!((r.col("x")[0], r.col("y")[0]), (0.0, -1.0));
    assert!(
        (r.col("vx")[0] - 1.0).abs() < 1e-12,
        "vx(0) = {}",
        r.col("vx")[0]
    );
    // At the start the rod carries the weight and the centripetal force: m (g + v^2/L).
    assert!(
        (r.col("F")[0] - 10.81).abs() < 1e-9,
        "F(0) = {}",
        r.col("F")[0]
    );
    pendulum_matches(&r, "pendulum_bottom.csv");
}

#[test]
fn horizontal_pendulum_runs_on_its_constraint_and_matches_the_reference() {
    // The issue's case: it used to fail with E302 (singular initial Jacobian) although
    // the start satisfies every equation. It falls from rest through the bottom to the
    // other horizontal and back, so no one pair of states serves the whole run: y is
    // the state at the start (x^2 + y^2 = L^2 cannot give y from x there), x at the
    // bottom. The run re-selects its states where the old choice degrades.
    let r = run("tests/sim/PendulumHorizontal.mo");
    assert_eq!((r.col("x")[0], r.col("y")[0]), (1.0, 0.0));
    pendulum_matches(&r, "pendulum_horizontal.csv");
}

#[test]
fn horizontal_pendulum_switches_its_states_at_each_bottom_and_each_horizontal() {
    // Period of a 90-degree pendulum: 4 K(sin 45°) sqrt(L/g) = 7.4163 * 0.31928 = 2.368 s;
    // in 5 s it passes the bottom and a horizontal 4 times each: 8 re-selections, the
    // states alternating between (x, vx) and (y, vy).
    let (lib, flat) = flatten("tests/sim/PendulumHorizontal.mo", None, &[]);
    let mut sim = Simulation::new(&flat).unwrap_or_else(|e| panic!("{}", render(&lib, &e)));
    let opts = SimOptions::from_experiment(&flat.experiment, None, None, None);
    let mut mem = Memory::default();
    let stats = sim
        .run(&opts, &mut mem)
        .unwrap_or_else(|e| panic!("{}", render(&lib, &e)));
    let switches: Vec<&String> = stats
        .notes
        .iter()
        .filter(|n| n.contains("dynamic state selection"))
        .collect();
    assert_eq!(switches.len(), 8, "{:#?}", stats.notes);
    for (k, note) in switches.iter().enumerate() {
        let now = if k % 2 == 0 {
            "states x, vx"
        } else {
            "states y, vy"
        };
        assert!(note.contains(now), "switch {k}: {note}");
    }
    // The first switch: where x falls below 0.1 L on the way to the bottom.
    let t_switch: f64 = switches[0]
        .strip_prefix("t = ")
        .and_then(|s| s.split(':').next())
        .and_then(|s| s.parse().ok())
        .expect("the time of the first switch");
    let k = mem
        .time
        .iter()
        .position(|&t| t >= t_switch)
        .expect("a row after the switch");
    let x = mem.col("x");
    let (t0, t1) = (mem.time[k - 1], mem.time[k]);
    let x_switch = x[k - 1] + (x[k] - x[k - 1]) * (t_switch - t0) / (t1 - t0);
    // The acceleration level's Jacobian in (der(der(x)), der(der(y)), der(vx), der(vy)):
    // rows (2x, 2y, 0, 0), (1, 0, -1, 0), (0, 1, 0, -1). Its four 3-column minors are 2x,
    // 2y, 2x, 2y, so with x the dummy the quality is |2x| / sqrt(8 L^2) = |x| / (sqrt(2) L):
    // the switch is at the step where x falls below 0.1 sqrt(2) = 0.1414 (a step is
    // about 4 ms there, 0.02 L).
    assert!(
        (0.12..0.1415).contains(&x_switch),
        "x at the first switch (t = {t_switch}): {x_switch}"
    );
    // Through the binary: exit 0 and the switches said on stderr.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_oleo"))
        .args([
            "simulate",
            "tests/sim/PendulumHorizontal.mo",
            "--quiet",
            "-o",
        ])
        .arg(std::env::temp_dir().join("oleo-pendulum-horizontal.csv"))
        .current_dir(root())
        .output()
        .expect("run oleo");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert_eq!(
        stderr.matches("dynamic state selection").count(),
        8,
        "{stderr}"
    );
}

#[test]
fn horizontal_pendulum_initialises_on_both_linear_paths() {
    // x = L fixed, y = 0, vy = 0 fixed: consistent, with the constraint's gradient in y
    // zero. The initial point is exact: at rest, the rod slack (F = 0), falling with g.
    for path in [LinearPath::Dense, LinearPath::Sparse] {
        let (lib, flat) = flatten("tests/sim/PendulumHorizontal.mo", None, &[]);
        let mut sim = Simulation::new(&flat).unwrap_or_else(|e| panic!("{}", render(&lib, &e)));
        sim.set_init_linear_path(path)
            .unwrap_or_else(|e| panic!("{}", render(&lib, &[e])));
        let op = sim
            .initialize(0.0)
            .unwrap_or_else(|e| panic!("{path:?}: {}", render(&lib, &e)));
        let value = |name: &str| {
            let i = sim
                .dae
                .y
                .iter()
                .position(|e| e.name == name)
                .unwrap_or_else(|| panic!("no entry {name}"));
            op.y[i]
        };
        assert_eq!((value("x"), value("y")), (1.0, 0.0), "{path:?}");
        assert!(value("F").abs() < 1e-12, "{path:?}: F = {}", value("F"));
        let vy = sim.dae.y.iter().position(|e| e.name == "vy").expect("vy");
        assert!(
            (op.yp[vy] + 9.81).abs() < 1e-12,
            "{path:?}: der(vy) = {}",
            op.yp[vy]
        );
    }
}

#[test]
fn an_initial_algorithm_determines_a_discrete_variable_held_for_the_run() {
    // T := 3; U := 2 T + 1; T := T + U  gives T = 10, U = 7 (statement order), held;
    // x' = -x / T from 1: x = exp(-t/10).
    let r = run("tests/sim/InitialAlgorithmHeld.mo");
    assert!(
        r.col("T").iter().all(|t| *t == 10.0),
        "T is not 10 throughout"
    );
    assert!(
        r.col("U").iter().all(|u| *u == 7.0),
        "U is not 7 throughout"
    );
    let exact: Vec<f64> = r.time.iter().map(|t| (-t / 10.0).exp()).collect();
    // rtol 1e-6 (default): the global error of a decaying exponential stays below 1e-6.
    let d = max_abs_diff(&r.col("x"), &exact);
    assert!(d < 1e-6, "x: {d}");
}

#[test]
fn trapezoid_period_logic_starts_from_its_initial_algorithm() {
    // startTime = -0.7, period 0.5: the initial algorithm gives count = integer(1.4) = 1
    // and T_start = -0.2, so the run starts 0.2 s into a period (on the plateau), and
    // later periods start at -0.2 + 0.5 k. By hand, with tau = t - T_start:
    // v = offset + V tau/0.1 (tau < 0.1), V (< 0.3), V (0.4 - tau)/0.1 (< 0.4), 0.
    let r = simulate(
        "tests/sim/TrapezoidStart.mo",
        Run {
            stop: Some(2.0),
            interval: Some(0.01),
            ..Run::default()
        },
    );
    let (v_amp, offset) = (10.0, 1.0);
    let wave = |t: f64| {
        let t_start = -0.2 + 0.5 * ((t + 0.2) / 0.5 + 1e-9).floor();
        let tau = t - t_start;
        let shape = if tau < 0.1 {
            v_amp * tau / 0.1
        } else if tau < 0.3 {
            v_amp
        } else if tau < 0.4 {
            v_amp * (0.4 - tau) / 0.1
        } else {
            0.0
        };
        (t_start, offset + shape)
    };
    assert_eq!(r.col("count")[0], 1.0);
    assert!((r.col("T_start")[0] + 0.2).abs() < 1e-12);
    let (ts, v, count) = (r.col("T_start"), r.col("v"), r.col("count"));
    for (k, &t) in r.time.iter().enumerate() {
        // Rows within 1e-9 s of a period boundary or a corner may show either side.
        let phase = (t + 0.2).rem_euclid(0.5);
        if [0.0, 0.1, 0.3, 0.4, 0.5]
            .iter()
            .any(|c| (phase - c).abs() < 1e-9)
        {
            continue;
        }
        let (t_start, expected) = wave(t);
        assert!(
            (ts[k] - t_start).abs() < 1e-9,
            "T_start at {t}: {} vs {t_start}",
            ts[k]
        );
        assert_eq!(count[k], ((t + 0.7) / 0.5).floor(), "count at {t}");
        // v is an explicit function of time and T_start: rounding only.
        assert!(
            (v[k] - expected).abs() < 1e-9,
            "v at {t}: {} vs {expected}",
            v[k]
        );
    }
}

#[test]
fn fixed_false_parameters_are_found_at_initialisation_and_held() {
    // p = 2 x(0) = 4 (initial equation), q = 2 p = 8 (binding), r := q + 1 = 9 (initial
    // algorithm): x = 2 exp(-4 t), z = exp(-9 t).
    let (lib, flat) = flatten("tests/sim/FreeParameter.mo", None, &[]);
    let mut sim = Simulation::new(&flat).unwrap_or_else(|e| panic!("{}", render(&lib, &e)));
    let opts = SimOptions::from_experiment(&flat.experiment, Some(1.0), None, Some(1e-9));
    let mut r = Memory::default();
    sim.run(&opts, &mut r)
        .unwrap_or_else(|e| panic!("{}", render(&lib, &e)));
    let x_exact: Vec<f64> = r.time.iter().map(|t| 2.0 * (-4.0 * t).exp()).collect();
    let z_exact: Vec<f64> = r.time.iter().map(|t| (-9.0 * t).exp()).collect();
    // rtol 1e-9: the global error stays below 1e-8 (absolute, values of order 1).
    assert!(max_abs_diff(&r.col("x"), &x_exact) < 1e-8);
    assert!(max_abs_diff(&r.col("z"), &z_exact) < 1e-8);
    // The parameters keep their initial values in the final state.
    let state = sim.last_state.clone().expect("a final state");
    let value = |name: &str| {
        let v = sim.dae.model.var_id(name).expect("variable");
        state
            .known
            .iter()
            .find(|(k, _)| *k == v)
            .map(|(_, x)| *x)
            .unwrap_or_else(|| panic!("{name} is not a known value"))
    };
    assert!((value("p") - 4.0).abs() < 1e-12, "p = {}", value("p"));
    assert!((value("q") - 8.0).abs() < 1e-12, "q = {}", value("q"));
    assert!((value("r") - 9.0).abs() < 1e-12, "r = {}", value("r"));
}

#[test]
fn a_sampled_counter_without_continuous_unknowns_counts_exactly() {
    // sample(0, 0.1) fires at k * 0.1, the first at t = 0, so at an output row t the
    // counter is the number of such instants <= t; an instant within rounding of the row
    // (3 * 0.1 = 0.30000000000000004 against the row 150 * 0.002 = 0.3) is the row's, whose
    // values are those after the event.
    let r = run("tests/sim/SampledCounter.mo");
    assert_eq!(
        r.names,
        vec!["n".to_string()],
        "the hidden state is not a column"
    );
    assert_eq!(r.time.len(), 501);
    for (t, n) in r.time.iter().zip(r.col("n")) {
        let expected = (0..=20)
            .filter(|k| *k as f64 * 0.1 <= *t + 1e-10 * t.max(1.0))
            .count() as f64;
        assert_eq!(n, expected, "n at t = {t}");
    }
    assert_eq!(r.last("n"), 11.0);
}

#[test]
fn an_algebraic_function_of_time_without_states_is_exact() {
    // y = sin(time): no states; every row is the equation solved at its time, and the
    // crossing of 0.5 at pi/6 counts once.
    let r = simulate(
        "tests/sim/SineOfTime.mo",
        Run {
            stop: Some(10.0),
            ..Run::default()
        },
    );
    let exact: Vec<f64> = r.time.iter().map(|t| t.sin()).collect();
    let d = max_abs_diff(&r.col("y"), &exact);
    assert!(d < 1e-10, "y: {d}");
    // y > 0.5 becomes true at pi/6, 2pi + pi/6 (2 times in 10 s; not at 13/6 pi > 10).
    for (t, c) in r.time.iter().zip(r.col("crossings")) {
        let expected = [
            std::f64::consts::PI / 6.0,
            2.0 * std::f64::consts::PI + std::f64::consts::PI / 6.0,
        ]
        .iter()
        .filter(|s| **s < *t - 1e-6)
        .count() as f64;
        if (t - std::f64::consts::PI / 6.0).abs() > 1e-6 {
            assert_eq!(c, expected, "crossings at t = {t}");
        }
    }
}
