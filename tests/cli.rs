//! The `oleo` binary end to end: exit codes, messages and the balance report.
//!
//! The expected equation/unknown counts of the two test models were derived by hand (see
//! the comments at the top of `tests/models/*.mo`).

use std::path::Path;
use std::process::{Command, Output};

fn oleo(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_oleo"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env_remove("OLEO_PATH")
        .env("NO_COLOR", "1")
        .output()
        .expect("the oleo binary runs")
}

fn text(o: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).to_string(),
        String::from_utf8_lossy(&o.stderr).to_string(),
    )
}

#[test]
fn check_reports_balance_of_rlc_circuit() {
    let o = oleo(&["check", "tests/models/ElectricalRLC.mo"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "stdout: {out}\nstderr: {err}");
    assert!(out.contains("26 equations, 26 unknowns"), "{out}");
}

#[test]
fn check_reports_balance_of_two_inertia_drive() {
    let o = oleo(&["check", "tests/models/TwoInertia.mo"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "stdout: {out}\nstderr: {err}");
    assert!(out.contains("30 equations, 30 unknowns"), "{out}");
}

#[test]
fn shimmy_model_checks() {
    let o = oleo(&["check", "models/ShimmySomieski.mo"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "stdout: {out}\nstderr: {err}");
    assert!(out.contains("balanced"), "{out}");
}

#[test]
fn unbalanced_model_names_the_surplus() {
    let o = oleo(&["check", "tests/flatten/bad/under_determined.mo"]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("E206"), "{err}");
    assert!(err.contains("2 unknowns but only 1 equations"), "{err}");
    assert!(err.contains("`y`"), "{err}");
    assert!(err.contains("under_determined.mo:4:8"), "{err}");
}

#[test]
fn syntax_error_is_located_and_exit_code_one() {
    let o = oleo(&["check", "tests/flatten/bad/syntax_missing_semicolon.mo"]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("E001"), "{err}");
    assert!(err.contains("syntax_missing_semicolon.mo:4:3"), "{err}");
}

#[test]
fn missing_empty_and_binary_files_are_user_errors() {
    let dir = std::env::temp_dir().join(format!("oleo-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let empty = dir.join("empty.mo");
    std::fs::write(&empty, "").unwrap();
    let binary = dir.join("binary.mo");
    std::fs::write(&binary, [0u8, 159, 146, 150, 255, 0, 1]).unwrap();
    for (file, code) in [
        ("does/not/exist.mo", "E902"),
        (empty.to_str().unwrap(), "E106"),
        (binary.to_str().unwrap(), "E006"),
    ] {
        let o = oleo(&["check", file]);
        let (_, err) = text(&o);
        assert_eq!(o.status.code(), Some(1), "{file}: {err}");
        assert!(err.contains(code), "{file}: {err}");
        assert!(!err.contains("panicked"), "{file}: {err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn param_overrides_reach_into_components_and_reject_unknown_names() {
    let o = oleo(&[
        "flatten",
        "tests/flatten/ok/connectors_flow.mo",
        "--param",
        "r1.R=42",
    ]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(out.contains("parameter Real r1.R = 42"), "{out}");
    let o = oleo(&[
        "check",
        "tests/flatten/ok/connectors_flow.mo",
        "--param",
        "r1.Q=42",
    ]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("E202"), "{err}");
    let o = oleo(&[
        "check",
        "tests/flatten/ok/connectors_flow.mo",
        "--param",
        "r1.R=abc(",
    ]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("--param r1.R"), "{err}");
    let o = oleo(&[
        "check",
        "tests/flatten/ok/connectors_flow.mo",
        "--param",
        "r1.v=1",
    ]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("not a parameter"), "{err}");
}

#[test]
fn model_selection_by_qualified_name() {
    let o = oleo(&[
        "check",
        "tests/flatten/ok/connectors_flow.mo",
        "--model",
        "ConnectorsFlow.Resistor",
    ]);
    let (_, err) = text(&o);
    // A lone resistor: 6 equations for 6 unknowns, but its pins' flows are zero twice
    // over (0 = p.i + n.i with p.i = 0 and n.i = 0) while p.v and n.v are only fixed as a
    // difference: structurally singular.
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("E212"), "{err}");
    assert!(err.contains("structurally singular"), "{err}");
    let o = oleo(&[
        "check",
        "tests/flatten/ok/connectors_flow.mo",
        "--model",
        "ConnectorsFlow.Nope",
    ]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("E106"), "{err}");
}

#[test]
fn library_packages_load_from_lib_dirs_and_oleo_path() {
    let lib = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/flatten/lib");
    let o = oleo(&[
        "check",
        "tests/flatten/ok/library_package.mo",
        "--lib",
        lib.to_str().unwrap(),
    ]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(out.contains("balanced"), "{out}");
    let o = Command::new(env!("CARGO_BIN_EXE_oleo"))
        .args(["check", "tests/flatten/ok/library_package.mo"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("OLEO_PATH", &lib)
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let o = oleo(&["check", "tests/flatten/ok/library_package.mo"]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("E101") && err.contains("MyLib"), "{err}");
}

#[test]
fn help_lists_the_commands() {
    let o = oleo(&["--help"]);
    let (out, _) = text(&o);
    assert_eq!(o.status.code(), Some(0));
    assert!(out.contains("check") && out.contains("flatten"), "{out}");
    let o = oleo(&["frobnicate"]);
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn numerical_failure_exits_2_names_time_and_keeps_results() {
    // x' = x^2 from x(0) = 1 escapes at t = 1 (x = 1/(1 - t)).
    let out = std::env::temp_dir().join(format!("oleo-escape-{}.csv", std::process::id()));
    let o = oleo(&[
        "simulate",
        "tests/sim/FiniteEscape.mo",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    // It passes --max-abs (1e15) just before t = 1: divergence, naming the variable.
    assert!(err.contains("E305") && err.contains("t = 0.99"), "{err}");
    assert!(
        err.contains("`x` = "),
        "the diverging variable is named: {err}"
    );
    let table = oleo::output::read_csv(&out).expect("partial results are a valid CSV");
    let t = table.time().unwrap();
    assert_eq!(t.len(), 100, "rows 0 .. 0.99 s");
    // The kept rows are right: x = 1/(1 - t). Sensitivity to earlier errors grows like
    // x(t)^2, so at rtol 1e-6 the rows up to t = 0.9 (x <= 10) agree to 1e-3 relative.
    let x = table.column("x").unwrap();
    for (ti, xi) in t.iter().zip(x).filter(|(t, _)| **t <= 0.9) {
        let exact = 1.0 / (1.0 - ti);
        assert!(
            (xi - exact).abs() <= 1e-3 * exact,
            "x({ti}) = {xi}, exact {exact}"
        );
    }
    let _ = std::fs::remove_file(&out);
}

#[test]
fn assertion_violation_stops_with_its_message() {
    let out = std::env::temp_dir().join(format!("oleo-assert-{}.csv", std::process::id()));
    let o = oleo(&[
        "simulate",
        "tests/sim/AssertLimit.mo",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("E304") && err.contains("x exceeded its limit") && err.contains("t = 0.5"),
        "{err}"
    );
    assert!(err.contains("AssertLimit.mo:5:3"), "{err}");
    let table = oleo::output::read_csv(&out).unwrap();
    assert_eq!(
        table.time().unwrap().len(),
        5,
        "rows before the violation are kept"
    );
    let _ = std::fs::remove_file(&out);
}

#[test]
fn simulate_writes_selected_columns_and_a_plot() {
    let dir = std::env::temp_dir().join(format!("oleo-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, svg) = (dir.join("s.csv"), dir.join("s.svg"));
    let o = oleo(&[
        "simulate",
        "tests/sim/SteadyStart.mo",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
        "--vars",
        "x",
        "--quiet",
    ]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    let table = oleo::output::read_csv(&csv).unwrap();
    assert_eq!(table.names, vec!["time".to_string(), "x".to_string()]);
    // Started in steady state by `der(x) = 0`: x = u = 2 throughout.
    assert!(table
        .column("x")
        .unwrap()
        .iter()
        .all(|x| (x - 2.0).abs() < 1e-9));
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.contains("<svg") && plot.contains("time [s]"));
    let o = oleo(&[
        "simulate",
        "tests/sim/SteadyStart.mo",
        "--out",
        csv.to_str().unwrap(),
        "--vars",
        "nope",
        "--quiet",
    ]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("nope"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn initialisation_failure_names_the_equation() {
    // Without homotopy, Newton from x = 0 stalls at the local minimum of |x^3 - 2x + 2|.
    let out = std::env::temp_dir().join(format!("oleo-init-{}.csv", std::process::id()));
    let o = oleo(&[
        "simulate",
        "tests/sim/NoHomotopyStart.mo",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("E302") && err.contains("x ^ 3 - 2 * x + 2"),
        "{err}"
    );
    let _ = std::fs::remove_file(&out);
}

#[test]
fn check_reports_index_states_and_loops() {
    // The Cartesian pendulum has index 3 and two degrees of freedom; the reduced
    // system couples the constraint and its derivatives in one algebraic loop.
    let o = oleo(&["check", "tests/sim/Pendulum.mo"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(out.contains("index 3; 2 states"), "{out}");
    assert!(out.contains("algebraic loops: [5]"), "{out}");
    // The shimmy model is an ODE in disguise: index 1, three states, no loops.
    let o = oleo(&["check", "models/ShimmySomieski.mo"]);
    let (out, _) = text(&o);
    assert!(
        out.contains("index 1; 3 states (psi, omega, y)") && out.contains("loops: none"),
        "{out}"
    );
}

#[test]
fn sweep_writes_the_stability_map_contract() {
    let dir = std::env::temp_dir().join(format!("oleo-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("map.csv");
    let o = oleo(&[
        "sweep",
        "models/ShimmySomieski.mo",
        "--param",
        "y_0=0",
        "--param",
        "c=-1e5",
        "--vary",
        "V=50:60:5",
        "--vary",
        "k=-40:-20:20",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        dir.join("m.svg").to_str().unwrap(),
        "--loci",
        dir.join("l.svg").to_str().unwrap(),
    ]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    let body = std::fs::read_to_string(&csv).unwrap();
    let mut lines = body.lines();
    assert_eq!(
        lines.next(),
        Some("V,k,max_real,stable,frequency_hz,damping_ratio,error")
    );
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    // The grid is the product, last axis fastest: (50,-40), (50,-20), (55,-40), ...
    assert_eq!(rows.len(), 6);
    assert_eq!((rows[0][0].as_str(), rows[0][1].as_str()), ("50", "-40"));
    assert_eq!((rows[1][0].as_str(), rows[1][1].as_str()), ("50", "-20"));
    // At k = -40 the gear is stable at 50 m/s and unstable at 55 (boundary 51.9 m/s).
    assert_eq!(rows[0][3], "1");
    assert_eq!(rows[2][3], "0");
    assert!(std::fs::read_to_string(dir.join("m.svg"))
        .unwrap()
        .contains("<svg"));
    let o = oleo(&[
        "sweep",
        "models/ShimmySomieski.mo",
        "--vary",
        "V=1:2",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn lqr_of_the_double_integrator_is_the_closed_form() {
    // x'' = u with Q = I, R = 1: P = [[sqrt3, 1], [1, sqrt3]], K = [1, sqrt3], closed-loop
    // poles -(sqrt3 +- i)/2.
    let dir = std::env::temp_dir().join(format!("oleo-lqr-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (lin, k) = (dir.join("lin.json"), dir.join("k.json"));
    let o = oleo(&[
        "linearize",
        "tests/sim/DoubleIntegrator.mo",
        "--out",
        lin.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o).1);
    let o = oleo(&[
        "lqr",
        lin.to_str().unwrap(),
        "--q",
        "1",
        "--r",
        "1",
        "--out",
        k.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o).1);
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&k).unwrap()).unwrap();
    let s3 = 3f64.sqrt();
    let kk: Vec<f64> = doc["K"][0]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(
        (kk[0] - 1.0).abs() < 1e-12 && (kk[1] - s3).abs() < 1e-12,
        "{kk:?}"
    );
    let p = &doc["P"];
    assert!(
        (p[0][0].as_f64().unwrap() - s3).abs() < 1e-12
            && (p[0][1].as_f64().unwrap() - 1.0).abs() < 1e-12
    );
    for l in doc["closed_loop_eigenvalues"].as_array().unwrap() {
        assert!((l["re"].as_f64().unwrap() + s3 / 2.0).abs() < 1e-12);
        assert!((l["im"].as_f64().unwrap().abs() - 0.5).abs() < 1e-12);
    }
    // Bryson's rule with a name the model does not have is a user error.
    let o = oleo(&[
        "lqr",
        lin.to_str().unwrap(),
        "--bryson-x",
        "nope=1",
        "--out",
        k.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bode_of_the_pid_block_matches_its_transfer_function() {
    // The controller model in the language, linearised, against the closed form
    // C(jw) = kp (1 + 1/(Ti jw) + Td jw) / (1 + T_f jw) with kp = 1, Ti = 1, Td = 0.01,
    // T_f = 1/400.
    let dir = std::env::temp_dir().join(format!("oleo-bode-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (lin, csv) = (dir.join("pid.json"), dir.join("bode.csv"));
    let o = oleo(&[
        "linearize",
        "models/ShimmyControl.mo",
        "--outputs",
        "u",
        "--out",
        lin.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o).1);
    let o = oleo(&[
        "bode",
        lin.to_str().unwrap(),
        "--from",
        "0.1",
        "--to",
        "1e4",
        "--points",
        "50",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        dir.join("bode.svg").to_str().unwrap(),
    ]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(out.contains("phase margin"), "{out}");
    // One figure, magnitude above phase on a shared log axis; no second file.
    let svg = std::fs::read_to_string(dir.join("bode.svg")).expect("bode.svg");
    let mag = svg.find("magnitude [dB]").expect("a magnitude panel");
    let phase = svg.find("phase [deg]").expect("a phase panel");
    assert!(mag < phase, "magnitude is drawn first (the upper panel)");
    assert!(
        svg.contains("omega [rad/s]"),
        "the shared x axis is labelled"
    );
    assert!(!dir.join("bode_phase.svg").exists());
    let body = std::fs::read_to_string(&csv).unwrap();
    let mut lines = body.lines();
    assert_eq!(lines.next(), Some("omega_rad_s,magnitude_db,phase_deg"));
    let mut n = 0;
    for l in lines {
        let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        let w = v[0];
        // C = (1 + Td jw + 1/(Ti jw)) / (1 + T_f jw): real and imaginary parts by hand.
        let (nr, ni) = (1.0, 0.01 * w - 1.0 / w);
        let (dr, di) = (1.0, w / 400.0);
        let mag = ((nr * nr + ni * ni) / (dr * dr + di * di)).sqrt();
        let phase = (ni.atan2(nr) - di.atan2(dr)).to_degrees();
        assert!((v[1] - 20.0 * mag.log10()).abs() < 1e-9, "magnitude at {w}");
        assert!(
            (v[2] - phase).abs() < 1e-9,
            "phase at {w}: {} vs {phase}",
            v[2]
        );
        n += 1;
    }
    assert_eq!(n, 50);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn linearize_reports_modes_and_reduces_to_the_output_space() {
    let dir = std::env::temp_dir().join(format!("oleo-reduce-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("r.json");
    // Outputs psi and omega: C = [I 0], C+ = [I; 0], so the reduction (thesis 4.3) keeps
    // the top-left block of eq. 2.13's A: [0 1; c/I_z (k + kappa/V)/I_z], B = [0; 1/I_z].
    let o = oleo(&[
        "linearize",
        "models/ShimmySomieski.mo",
        "--param",
        "y_0=0",
        "--outputs",
        "psi,omega",
        "--reduce",
        "--out",
        out.to_str().unwrap(),
    ]);
    let (stdout, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    // The least stable pair at 100 m/s (hand-derived A, numpy: 16.27 +- 193.04i, 30.72 Hz).
    assert!(
        stdout.contains("16.2706") && stdout.contains("30.7231 Hz") && stdout.contains("unstable"),
        "{stdout}"
    );
    assert!(
        stdout.contains("controllable: yes") && stdout.contains("observable: yes"),
        "{stdout}"
    );
    assert!(
        err.contains("changes the dynamics"),
        "the reduction is an approximation here: {err}"
    );
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let a: Vec<Vec<f64>> = doc["A"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        })
        .collect();
    let want = [[0.0, 1.0], [-1e4, -42.7]];
    for i in 0..2 {
        for j in 0..2 {
            assert!((a[i][j] - want[i][j]).abs() < 1e-9, "A = {a:?}");
        }
    }
    assert_eq!(doc["states"], serde_json::json!(["psi", "omega"]));
    let _ = std::fs::remove_dir_all(&dir);
}

/// An installed binary (copied out of the source tree, as `cargo install` does) finds the
/// bundled library through the copy embedded in it, says where in `--version`, and a
/// model built from `Oleo` components checks; a moved checkout behaves the same.
#[test]
fn an_installed_binary_finds_the_bundled_library() {
    let root = std::env::temp_dir().join(format!("oleo-install-{}", std::process::id()));
    let bin_dir = root.join("bin");
    let home = root.join("home");
    std::fs::create_dir_all(&bin_dir).expect("temp folder");
    let exe = bin_dir.join("oleo");
    std::fs::copy(env!("CARGO_BIN_EXE_oleo"), &exe).expect("copy the binary");
    let model = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/ShimmyStringTyre.mo");
    let user_model = root.join("Gear.mo");
    std::fs::copy(&model, &user_model).expect("copy a model");
    let run = |args: &[&str]| {
        Command::new(&exe)
            .args(args)
            .current_dir(&root)
            .env("HOME", &home)
            .env_remove("XDG_CACHE_HOME")
            .env_remove("OLEO_COMPONENTS")
            .env_remove("OLEO_PATH")
            .env("NO_COLOR", "1")
            .output()
            .expect("the copied binary runs")
    };
    let o = run(&["--version"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{out}{err}");
    assert!(
        out.starts_with(&format!("oleo {}", env!("CARGO_PKG_VERSION"))),
        "{out}"
    );
    assert!(out.contains("embedded in the binary"), "{out}");
    assert!(
        out.contains(&home.join(".cache/oleo").display().to_string()),
        "{out}"
    );
    let o = run(&["check", "Gear.mo"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{out}{err}");
    assert!(out.contains("balanced"), "{out}");
    // A second run reuses the extracted copy.
    let o = run(&["check", "Gear.mo"]);
    assert_eq!(o.status.code(), Some(0));
    let _ = std::fs::remove_dir_all(&root);
}

/// A development build run from its own tree uses that tree's `components/`.
#[test]
fn a_development_build_uses_its_source_tree() {
    let o = oleo(&["--version"]);
    let (out, _) = text(&o);
    assert_eq!(o.status.code(), Some(0));
    let tree = Path::new(env!("CARGO_MANIFEST_DIR")).join("components");
    assert!(out.contains(&tree.display().to_string()), "{out}");
    assert!(out.contains("source tree"), "{out}");
}

/// Without `--interval` or `experiment(Interval)`, the output grid resolves the fastest
/// oscillatory mode at the start: 50 Hz over 1 s needs 1/(50*20) = 1 ms (1001 rows), where
/// (stop - start)/500 gives 2 ms (10 rows a period). `--plot` without `--vars` draws the
/// states and says so.
#[test]
fn default_interval_resolves_the_fastest_mode_and_plot_shows_the_states() {
    let dir = std::env::temp_dir().join(format!("oleo-interval-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let csv = dir.join("osc.csv");
    let svg = dir.join("osc.svg");
    let o = oleo(&[
        "simulate",
        "tests/models/Oscillator50Hz.mo",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{out}{err}");
    assert!(err.contains("output interval 0.001 s"), "{err}");
    assert!(err.contains("50.0000 Hz"), "{err}");
    assert!(err.contains("plot: the 2 state(s) (x, v)"), "{err}");
    let rows = std::fs::read_to_string(&csv).expect("csv");
    assert_eq!(rows.lines().count(), 1 + 1001, "header + 1001 rows");
    let plot = std::fs::read_to_string(&svg).expect("svg");
    assert!(
        plot.contains(">\nx, v\n<"),
        "the y axis names the states x and v"
    );
    assert!(!plot.contains(">\ne\n<"), "the non-state e is not plotted");
    // An explicit interval wins, without the note.
    let o = oleo(&[
        "simulate",
        "tests/models/Oscillator50Hz.mo",
        "--out",
        csv.to_str().unwrap(),
        "--interval",
        "0.01",
    ]);
    let (_, err) = text(&o);
    assert!(!err.contains("output interval"), "{err}");
    assert_eq!(
        std::fs::read_to_string(&csv).expect("csv").lines().count(),
        1 + 101
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The README's first-model walkthrough works as written: its model (taken from the
/// README itself) checks with the stated counts, and the eigenvalues `linearize` prints
/// are those of thesis eq. 2.13, derived by hand, for the same gear (the linear relaxation
/// tyre with y = sigma alpha is eq. 2.7 linearised; c = -1e5 N.m/rad, k = -40 N.m.s/rad,
/// V = 60 m/s, I_z = 1 kg.m2, Table 2.1 tyre data).
#[test]
fn the_readme_walkthrough_runs_as_written() {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md"))
        .expect("README.md");
    let start = readme
        .find("```modelica\nmodel MyGear")
        .expect("the walkthrough model")
        + 12;
    let end = start + readme[start..].find("```").expect("its end");
    let dir = std::env::temp_dir().join(format!("oleo-walkthrough-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("MyGear.mo");
    std::fs::write(&file, &readme[start..end]).expect("write the model");
    let f = file.to_str().unwrap();
    let o = oleo(&["check", f]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{out}{err}");
    assert!(out.contains("35 equations, 35 unknowns"), "{out}");
    assert!(out.contains("3 states"), "{out}");
    let json = dir.join("gear.json");
    let o = oleo(&["linearize", f, "--out", json.to_str().unwrap()]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{out}{err}");
    // Eq. 2.13 in (psi, y, omega).
    let (a, e, v, sigma, i_z, f_z) = (0.1, 0.1, 60.0, 0.3, 1.0, 9000.0);
    let (c_fa, c_ma, c, k) = (20.0, -2.0, -1e5, -40.0);
    let kappa = -0.15 * a * a * c_fa * f_z;
    let rows = [
        [0.0, 0.0, 1.0],
        [v, -v / sigma, e - a],
        [
            c / i_z,
            f_z * (c_ma - e * c_fa) / (sigma * i_z),
            (k + kappa / v) / i_z,
        ],
    ];
    let m = faer::Mat::from_fn(3, 3, |i, j| rows[i][j]);
    let want: Vec<faer::c64> = m.eigenvalues().expect("eigenvalues");
    let got: Vec<(f64, f64)> = out
        .lines()
        .filter(|l| l.contains(" Hz "))
        .filter_map(|l| {
            let mut w = l.split_whitespace();
            let re = w.next()?.parse().ok()?;
            let im = w.next()?.trim_end_matches('i').parse().ok()?;
            Some((re, im))
        })
        .collect();
    assert_eq!(got.len(), 3, "{out}");
    for l in &want {
        let close = got
            .iter()
            .any(|(re, im)| (re - l.re).abs() + (im - l.im).abs() < 1e-5 * l.norm().max(1.0));
        assert!(close, "eigenvalue {l:?} of eq. 2.13 not in {got:?}");
    }
    // The numbers the README quotes.
    let pair = want
        .iter()
        .find(|l| l.im > 0.0)
        .expect("an oscillatory pair");
    assert!(
        readme.contains(&format!("{:.2} ± {:.0}j", pair.re, pair.im)),
        "{pair:?}"
    );
    assert!(readme.contains(&format!("{:.1} Hz", pair.im / (2.0 * std::f64::consts::PI))));
    let _ = std::fs::remove_dir_all(&dir);
}
