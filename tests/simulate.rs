//! Whole models simulated and compared with independent references: closed forms
//! computed here, or SciPy runs / closed forms stored in `tests/reference/` with the
//! scripts that made them. Each tolerance is stated and justified where it is used.

use std::path::Path;

use oleo::diagnostics::Diagnostic;
use oleo::driver::{flatten_request, ModelRequest};
use oleo::flat::FlatModel;
use oleo::library::Library;
use oleo::output::read_csv;
use oleo::solve::ida::LinearSolver;
use oleo::solve::simulate::{OperatingState, SimOptions, Simulation};
use oleo::solve::sparse_newton::LinearPath;

mod components_common;
use components_common::{root, Memory};

/// Simulate `file` with `params` overrides; tolerance/stop override the annotation.
fn run(file: &str, params: &[&str], tolerance: Option<f64>, stop: Option<f64>) -> Memory {
    run_with(file, params, tolerance, stop, LinearSolver::Auto)
}

fn run_with(
    file: &str,
    params: &[&str],
    tolerance: Option<f64>,
    stop: Option<f64>,
    solver: LinearSolver,
) -> Memory {
    let (lib, flat, mut sim) = build(file, params);
    let mut opts = SimOptions::from_experiment(&flat.experiment, stop, None, tolerance);
    opts.linear_solver = solver;
    let mut mem = Memory::default();
    sim.run(&opts, &mut mem)
        .unwrap_or_else(|e| panic!("{}", render(&lib, &e)));
    mem
}

/// Flatten and compile `file` with `params` overrides, panicking with the rendered
/// diagnostics.
fn build(file: &str, params: &[&str]) -> (Library, FlatModel, Simulation) {
    let req = ModelRequest {
        file: root().join(file),
        params: params.iter().map(|s| s.to_string()).collect(),
        ignore_env: true,
        ..Default::default()
    };
    let (lib, flat) = flatten_request(&req);
    let flat = flat.unwrap_or_else(|e| panic!("{}", render(&lib, &e)));
    let sim = Simulation::new(&flat).unwrap_or_else(|e| panic!("{}", render(&lib, &e)));
    (lib, flat, sim)
}

fn render(lib: &Library, e: &[Diagnostic]) -> String {
    e.iter()
        .map(|d| d.render_plain(&lib.sources))
        .collect::<Vec<_>>()
        .join("\n")
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

/// Largest difference between our column and a reference column at the same times,
/// relative to the reference's largest magnitude.
fn rel_diff(ours: &[f64], reference: &[f64]) -> f64 {
    assert_eq!(ours.len(), reference.len(), "different numbers of rows");
    let d = ours
        .iter()
        .zip(reference)
        .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
    d / max_abs(reference).max(1e-300)
}

fn reference(name: &str) -> oleo::output::ResultTable {
    read_csv(root().join("tests/reference").join(name)).unwrap_or_else(|e| panic!("{name}: {e:?}"))
}

fn assert_same_times(ours: &[f64], reference: &[f64]) {
    assert_eq!(ours.len(), reference.len());
    for (a, b) in ours.iter().zip(reference) {
        assert!((a - b).abs() < 1e-9, "time grid differs: {a} vs {b}");
    }
}

#[test]
fn mass_spring_damper_matches_closed_form() {
    // m x'' + d x' + c x = 0, x(0) = 0.1, v(0) = 0: under-damped (zeta = 0.1).
    let r = run("tests/sim/MassSpringDamper.mo", &[], None, None);
    let (w0, zeta, x0) = (2.0f64, 0.1f64, 0.1f64);
    let wd = w0 * (1.0 - zeta * zeta).sqrt();
    let exact: Vec<f64> = r
        .time
        .iter()
        .map(|&t| x0 * (-zeta * w0 * t).exp() * ((wd * t).cos() + zeta * w0 / wd * (wd * t).sin()))
        .collect();
    // rtol 1e-8 (annotation): the global error over 10 s stays well below 1e-6 m.
    let err = r
        .col("x")
        .iter()
        .zip(&exact)
        .fold(0.0f64, |a, (x, e)| a.max((x - e).abs()));
    assert!(err < 1e-6, "max |x - exact| = {err}");
    assert_eq!(r.time.len(), 1001);
}

#[test]
fn series_rlc_step_matches_closed_form() {
    let r = run("tests/models/ElectricalRLC.mo", &[], None, None);
    let refr = reference("rlc.csv");
    assert_same_times(&r.time, refr.time().unwrap());
    // rtol 1e-8; the step at 10 ms is a time event located by root finding, so the
    // trajectories agree to about 1e-6 of their range (the closed form starts exactly).
    for name in ["capacitor.v", "inductor.i"] {
        let d = rel_diff(&r.col(name), refr.column(name).unwrap());
        assert!(d < 1e-5, "{name}: relative difference {d}");
    }
}

#[test]
fn cartesian_pendulum_index_3_keeps_its_constraint_and_matches_angle_reference() {
    let r = run("tests/sim/Pendulum.mo", &[], None, None);
    let refr = reference("pendulum.csv");
    assert_same_times(&r.time, refr.time().unwrap());
    let (x, y) = (r.col("x"), r.col("y"));
    // The constraint is an equation of the index-reduced DAE, and output rows are
    // projected back onto the equations after IDA's interpolation, so it holds to
    // rounding at every row (rtol 1e-8 here).
    let drift = x
        .iter()
        .zip(&y)
        .fold(0.0f64, |a, (x, y)| a.max((x * x + y * y - 1.0).abs()));
    assert!(drift < 1e-8, "constraint drift {drift}");
    // Against the angle-coordinate ODE (SciPy Radau 1e-10) over 5 s.
    for (ours, theirs) in [("x", "x"), ("y", "y"), ("vx", "vx"), ("vy", "vy")] {
        let d = rel_diff(&r.col(ours), refr.column(theirs).unwrap());
        assert!(d < 1e-5, "{ours}: relative difference {d}");
    }
    // The rod force per unit length times L is the tension (m = 1, L = 1).
    let d = rel_diff(&r.col("F"), refr.column("tension").unwrap());
    assert!(d < 1e-5, "F: relative difference {d}");
}

#[test]
fn rigidly_coupled_inertias_index_2_match_closed_form() {
    // J1 phi1'' = T - tau, J2 phi2'' = tau, phi1 = phi2: one body of inertia J1 + J2.
    let r = run("tests/sim/RigidInertias.mo", &[], None, None);
    let (j1, j2, tq) = (1.0, 3.0, 2.0);
    let a = tq / (j1 + j2);
    for (k, &t) in r.time.iter().enumerate() {
        let (phi, w) = (0.5 * a * t * t, a * t);
        assert!((r.col("phi1")[k] - phi).abs() < 1e-7, "phi1 at {t}");
        assert!((r.col("phi2")[k] - phi).abs() < 1e-7, "phi2 at {t}");
        assert!((r.col("w2")[k] - w).abs() < 1e-7, "w2 at {t}");
        assert!((r.col("tau")[k] - j2 * a).abs() < 1e-7, "tau at {t}");
    }
}

#[test]
fn bouncing_ball_matches_closed_form_impacts() {
    let r = run("tests/sim/BouncingBall.mo", &[], None, None);
    let refr = reference("bouncing_ball.csv");
    let n = r.time.len();
    let (rt, rh) = (refr.time().unwrap(), refr.column("h").unwrap());
    // The reference runs to 3 s; compare our 0..2.5 s rows. Impacts are found by root
    // finding to about 1e-10 s; heights then agree to 1e-6 m at rtol 1e-8.
    let h = r.col("h");
    for k in 0..n {
        assert!((rt[k] - r.time[k]).abs() < 1e-9);
        assert!(
            (h[k] - rh[k]).abs() < 1e-6,
            "h at t = {}: {} vs {}",
            r.time[k],
            h[k],
            rh[k]
        );
    }
    assert!(
        h.iter().all(|x| *x > -1e-6),
        "the ball went through the floor"
    );
    // Each impact of the closed form (bouncing_ball_impacts.csv) within the run: the rows
    // either side lie on the parabolas through it, v = v_before - g (t - t_k) before and
    // v_after - g (t - t_k) after, so the impact time and the reinit are both checked.
    let impacts = reference("bouncing_ball_impacts.csv");
    let (ti, vb, va) = (
        impacts.column("time").unwrap(),
        impacts.column("v_before").unwrap(),
        impacts.column("v_after").unwrap(),
    );
    let (v, g) = (r.col("v"), 9.81);
    let mut compared = 0;
    for k in 0..ti.len() {
        let Some(j) = r.time.iter().position(|&t| t > ti[k]) else {
            continue;
        };
        compared += 1;
        let before = vb[k] - g * (r.time[j - 1] - ti[k]);
        let after = va[k] - g * (r.time[j] - ti[k]);
        assert!(
            (v[j - 1] - before).abs() < 1e-6,
            "v before impact {k}: {} vs {before}",
            v[j - 1]
        );
        assert!(
            (v[j] - after).abs() < 1e-6,
            "v after impact {k}: {} vs {after}",
            v[j]
        );
    }
    // The run ends at 2.5 s: impacts 1 to 4 of the 6 before 3 s.
    assert_eq!(compared, 4, "impacts compared");
    let rebounds = v.windows(2).filter(|w| w[0] < 0.0 && w[1] > 0.0).count();
    assert_eq!(rebounds, 4, "rebounds in the run");
}

#[test]
fn robertson_stiff_dae_matches_published_values() {
    let r = run("tests/sim/Robertson.mo", &[], None, None);
    let refr = reference("robertson.csv");
    let (rt, names) = (refr.time().unwrap(), ["y1", "y2", "y3"]);
    // The reference instants up to 40 s (0, 0.4, 4, 40) must all be rows of the run: a
    // changed output grid must not shrink the comparison to t = 0.
    let mut compared = 0;
    for (k, &t) in rt.iter().enumerate() {
        if t > 40.0 + 1e-9 {
            break;
        }
        let row = r
            .time
            .iter()
            .position(|x| (x - t).abs() < 1e-9)
            .unwrap_or_else(|| panic!("no row at the reference instant t = {t}"));
        compared += 1;
        for name in names {
            let (ours, theirs) = (r.col(name)[row], refr.column(name).unwrap()[k]);
            // rtol 1e-8 with atol 1e-10: 1e-5 relative (y2 is 1e-5 small, so its
            // absolute accuracy 1e-10 is what bounds it).
            assert!(
                (ours - theirs).abs() <= 1e-5 * theirs.abs() + 1e-10,
                "{name} at t = {t}: {ours} vs {theirs}"
            );
        }
    }
    assert_eq!(compared, 4, "reference instants compared");
}

#[test]
fn somieski_shimmy_matches_scipy_reference() {
    // The limit cycle grows from a 1 mm lateral offset; SciPy Radau 1e-10 with the tyre
    // law kinks located. At rtol 1e-9 the phase drift stays below 1e-5 of the amplitude.
    for (file, params) in [
        ("somieski.csv", vec![]),
        ("somieski_c1e5.csv", vec!["c=-1e5"]),
    ] {
        let r = run("models/ShimmySomieski.mo", &params, Some(1e-9), None);
        let refr = reference(file);
        assert_same_times(&r.time, refr.time().unwrap());
        for name in ["psi", "omega", "y"] {
            let d = rel_diff(&r.col(name), refr.column(name).unwrap());
            assert!(d < 1e-4, "{file} {name}: relative difference {d}");
        }
    }
}

#[test]
fn results_cover_every_variable_including_aliases() {
    let r = run("tests/models/TwoInertia.mo", &[], None, Some(0.1));
    // Connection aliases are eliminated internally but still reported.
    for name in [
        "inertia1.flange_b.phi",
        "spring.flange_a.phi",
        "inertia2.flange_b.tau",
    ] {
        assert!(
            r.names.iter().any(|n| n == name),
            "{name} missing from {:?}",
            r.names
        );
    }
    let (a, b) = (r.col("inertia1.flange_b.phi"), r.col("spring.flange_a.phi"));
    assert_eq!(a, b);
    assert!(r.col("inertia2.flange_b.tau").iter().all(|x| *x == 0.0));
    let _ = Path::new("");
}

#[test]
fn mass_chain_eigenmode_matches_closed_form_on_dense_and_sparse_paths() {
    // 50 masses between walls, started in the first eigenmode: every mass moves as
    // x_i(t) = sin(i pi / 51) cos(w1 t), w1 = 2 sqrt(c/m) sin(pi / 102). 151 unknowns,
    // so Auto picks the sparse (KLU) path; dense must agree. rtol 1e-8 over 2 s.
    let (n, c, m) = (50.0f64, 100.0f64, 1.0f64);
    let w1 = 2.0 * (c / m).sqrt() * (std::f64::consts::PI / (2.0 * (n + 1.0))).sin();
    for solver in [
        LinearSolver::Dense,
        LinearSolver::Sparse,
        LinearSolver::Auto,
    ] {
        let r = run_with("tests/sim/MassChain.mo", &[], None, None, solver);
        for i in [1usize, 10, 25, 50] {
            let s = r.col(&format!("mass[{i}].s"));
            let amp = (i as f64 * std::f64::consts::PI / (n + 1.0)).sin();
            let err = r
                .time
                .iter()
                .zip(&s)
                .fold(0.0f64, |a, (t, x)| a.max((x - amp * (w1 * t).cos()).abs()));
            assert!(err < 1e-6, "{solver:?} mass[{i}]: max error {err}");
        }
    }
}

#[test]
fn user_functions_and_sampled_when_clauses() {
    // a = square(time) + pi through the function interpreter; count increments at
    // every sample instant 0, 0.1, 0.2, ... (sample fires at its start time).
    let r = run("tests/flatten/ok/functions.mo", &[], None, None);
    let (a, count) = (r.col("a"), r.col("count"));
    for (k, &t) in r.time.iter().enumerate() {
        assert!(
            (a[k] - (t * t + std::f64::consts::PI)).abs() < 1e-12,
            "a({t})"
        );
        // Instants already passed at t. On a sample instant itself the row may show either
        // side: 3 * 0.1 is 0.30000000000000004 in floating point, later than the row 0.3.
        let x = t / 0.1;
        if (x - x.round()).abs() < 1e-9 {
            continue;
        }
        assert_eq!(count[k], x.floor() + 1.0, "count at t = {t}");
    }
}

#[test]
fn homotopy_continuation_rescues_initialisation() {
    // The real root of x^3 - 2x + 2 (closed form by Cardano), reached from x = 0 only
    // through homotopy from the simplified x + 2 = 0; z = x t.
    let root =
        -(1.0f64 + (19.0f64 / 27.0).sqrt()).cbrt() - (1.0f64 - (19.0f64 / 27.0).sqrt()).cbrt();
    assert!((root.powi(3) - 2.0 * root + 2.0).abs() < 1e-12);
    let r = run("tests/sim/HomotopyStart.mo", &[], None, None);
    for (k, &t) in r.time.iter().enumerate() {
        assert!((r.col("x")[k] - root).abs() < 1e-10, "x at {t}");
        assert!((r.col("z")[k] - root * t).abs() < 1e-6, "z at {t}");
    }
}

#[test]
fn interpreted_function_with_a_while_loop() {
    // Not inlinable (while): the tapes call the interpreter; its partial derivative for
    // the Jacobian is a central difference. Closed forms: a = sqrt(1 + t),
    // z = (2/3)((1 + t)^1.5 - 1); rtol 1e-10 bounds the integral's error well below 1e-7.
    let r = run("tests/sim/WhileFunction.mo", &[], None, None);
    for (k, &t) in r.time.iter().enumerate() {
        assert!((r.col("a")[k] - (1.0 + t).sqrt()).abs() < 1e-12, "a at {t}");
        let z = 2.0 / 3.0 * ((1.0 + t).powf(1.5) - 1.0);
        assert!(
            (r.col("z")[k] - z).abs() < 1e-7,
            "z at {t}: {} vs {z}",
            r.col("z")[k]
        );
    }
}

#[test]
#[allow(clippy::approx_constant)] // the model writes 3.14159, not pi
fn initialisation_is_not_swamped_by_residual_units() {
    // y = -0.09 e^{-t}, alpha = y/0.3, M = -5730 sin(3.14159 alpha): the moment
    // equation's residual is 1e4 times the others; Newton's line search measures rows
    // scaled by the Jacobian, so the start converges (it stalled before).
    let r = run("tests/sim/LargeSlipStart.mo", &[], None, Some(1.0));
    for (k, &t) in r.time.iter().enumerate() {
        let y = -0.09 * (-t).exp();
        let m = -5730.0 * (3.14159 * y / 0.3).sin();
        assert!(
            (r.col("M")[k] - m).abs() < 1e-6 * 5730.0,
            "M at {t}: {} vs {m}",
            r.col("M")[k]
        );
    }
}

#[test]
fn strict_relations_switch_at_their_roots() {
    // x' = 1 until x > 0.12 (t = 0.12), then 2: x = 0.12 + 2 (t - 0.12). The when on
    // time > 0.13 fires once. At the root the crossing function is ~0, so the relation's
    // new value comes from the crossing direction (it was lost before).
    let r = run("tests/sim/StrictRelations.mo", &[], None, None);
    for (k, &t) in r.time.iter().enumerate() {
        let x = if t <= 0.12 {
            t
        } else {
            0.12 + 2.0 * (t - 0.12)
        };
        assert!(
            (r.col("x")[k] - x).abs() < 1e-7,
            "x at {t}: {}",
            r.col("x")[k]
        );
        let n = if t > 0.13 + 1e-9 {
            1.0
        } else if t < 0.13 - 1e-9 {
            0.0
        } else {
            continue;
        };
        assert_eq!(r.col("n")[k], n, "n at {t}");
    }
}

#[test]
fn initialisation_takes_full_newton_steps_first() {
    // s' = v, v' = -f, s_rel = 4 - s, v_rel = der(s_rel) (index 2), f = 25 v_rel,
    // p = f v_rel from s = 3, v = 10: at t = 0, v_rel = -10, f = -250, p = 2500.
    let r = run("tests/sim/ProductStart.mo", &[], None, Some(0.1));
    assert_eq!((r.col("v_rel")[0], r.col("f")[0]), (-10.0, -250.0));
    assert!((r.col("p")[0] - 2500.0).abs() < 1e-9);
}

/// The consistent initial point of `file` with the initial system solved on `path`.
fn initialised(file: &str, path: LinearPath) -> Result<OperatingState, String> {
    let (lib, _, mut sim) = build(file, &[]);
    sim.set_init_linear_path(path)
        .unwrap_or_else(|e| panic!("{}", render(&lib, &[e])));
    sim.initialize(0.0).map_err(|e| render(&lib, &e))
}

#[test]
fn initialisation_is_the_same_on_dense_and_sparse_paths() {
    // The same Newton iteration with two LU factorisations of the same matrix: the
    // points agree to rounding (1e-12 of each value's size, plus 1e-12 absolute where a
    // value is ~0). Models with initial equations, fixed starts on index-2/3 systems,
    // products of unknowns that start at 0, homotopy, and a 299-row chain.
    for file in [
        "tests/sim/ProductStart.mo",
        "tests/sim/SteadyStart.mo",
        "tests/sim/LargeSlipStart.mo",
        "tests/sim/HomotopyStart.mo",
        "tests/sim/Pendulum.mo",
        "tests/sim/RigidInertias.mo",
        "tests/sim/MassChain.mo",
        "tests/sim/ChainStart.mo",
    ] {
        let dense = initialised(file, LinearPath::Dense).unwrap_or_else(|e| panic!("{e}"));
        let sparse = initialised(file, LinearPath::Sparse).unwrap_or_else(|e| panic!("{e}"));
        let pairs = dense
            .y
            .iter()
            .zip(&sparse.y)
            .chain(dense.yp.iter().zip(&sparse.yp));
        for (k, (a, b)) in pairs.enumerate() {
            assert!(
                (a - b).abs() <= 1e-12 * (1.0 + a.abs()),
                "{file}, entry {k} of (y, y'): dense {a}, sparse {b}"
            );
        }
    }
}

#[test]
fn chain_initialises_its_forces_and_accelerations_on_the_sparse_path() {
    // 20 masses hung on springs from a wall, every spring stretched by 1 mm at rest:
    // spring force c 1e-3 = 10 N in each, masses at i mm, and only the free end
    // accelerates (a_20 = -10 / 1). 299 rows in the initial system, so the default path
    // is sparse. Exact arithmetic up to rounding: 1e-9 relative.
    let r = run("tests/sim/ChainStart.mo", &[], None, None);
    for i in 1..=20 {
        let f = r.col(&format!("spring[{i}].f"))[0];
        assert!((f - 10.0).abs() < 1e-8, "spring[{i}].f = {f}");
        let s = r.col(&format!("mass[{i}].s"))[0];
        assert!((s - i as f64 * 1e-3).abs() < 1e-12, "mass[{i}].s = {s}");
        let a = r.col(&format!("mass[{i}].a"))[0];
        let expected = if i == 20 { -10.0 } else { 0.0 };
        assert!((a - expected).abs() < 1e-8, "mass[{i}].a = {a}");
    }
}

#[test]
fn singular_initial_jacobian_is_reported_on_both_paths() {
    // x_i^2 = 1 from x_i = 0: the Jacobian is zero there. Both factorisations must give
    // the same diagnostic (the sparse one must not panic or return garbage).
    for path in [LinearPath::Dense, LinearPath::Sparse, LinearPath::Auto] {
        let e = initialised("tests/sim/SingularStart.mo", path)
            .err()
            .unwrap_or_else(|| panic!("{path:?}: a singular start initialised"));
        assert!(
            e.contains("the Jacobian of the initial system is singular at the current point"),
            "{path:?}: {e}"
        );
    }
}
