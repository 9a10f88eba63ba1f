//! Front-end behaviour through the binary that the bad corpus cannot state: what must
//! *not* be reported (no spurious W201 on the bundled models, one error for a rejected
//! function), what must keep working (`fixed = false` parameters, Boolean relations on
//! states), and the time a lookup through nested `extends` takes.

use std::path::Path;
use std::process::{Command, Output};
use std::time::{Duration, Instant};

use oleo::ast::ClassKind;
use oleo::library::{ClassId, Library};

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

/// A model file in a fresh scratch folder.
fn scratch(name: &str, body: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("oleo-front-end-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch folder");
    let file = dir.join(format!("{name}.mo"));
    std::fs::write(&file, body).expect("write model");
    file
}

/// Qualified names of the non-partial models and blocks in `c` and below it.
fn models_below(lib: &mut Library, c: ClassId, out: &mut Vec<String>) {
    let def = lib.get(c).def.clone();
    if matches!(def.kind, ClassKind::Model | ClassKind::Block) && !def.partial {
        out.push(lib.get(c).full_name.clone());
    }
    let names = lib.child_names(c);
    for n in names.iter() {
        if let Some(k) = lib.local_class(c, n) {
            models_below(lib, k, out);
        }
    }
}

/// Every complete bundled model (models/*.mo, and every model and block of the Oleo
/// library) checks without W201: their connectors are all connected, or optional,
/// outputs, bound inputs, or inputs set by an equation.
#[test]
fn no_bundled_model_gets_an_unconnected_connector_warning() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut runs: Vec<(String, String)> = Vec::new();
    let mut lib = Library::new();
    lib.add_path(&root.join("components"));
    let oleo_pkg = lib.top_level("Oleo").expect("the bundled Oleo package");
    let mut names = Vec::new();
    models_below(&mut lib, oleo_pkg, &mut names);
    for n in names {
        runs.push(("components/Oleo/package.mo".into(), n));
    }
    let mut files: Vec<_> = std::fs::read_dir(root.join("models"))
        .expect("models/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "mo"))
        .collect();
    files.sort();
    for f in files {
        let mut lib = Library::new();
        lib.add_path(&root.join("components"));
        let classes = lib.load_file(&f).expect("a bundled model parses");
        let mut names = Vec::new();
        for c in classes {
            models_below(&mut lib, c, &mut names);
        }
        let rel = f.strip_prefix(root).unwrap_or(&f).display().to_string();
        for n in names {
            runs.push((rel.clone(), n));
        }
    }
    let mut complete = 0;
    let mut warned = Vec::new();
    for (file, model) in &runs {
        let o = oleo(&["check", file, "--model", model]);
        let (_, err) = text(&o);
        if o.status.code() != Some(0) {
            continue; // a component that needs its inputs (checked where it is used)
        }
        complete += 1;
        if err.contains("W201") {
            warned.push(format!("{model}:\n{err}"));
        }
    }
    eprintln!("{complete} of {} bundled models check", runs.len());
    assert!(
        complete >= 40,
        "only {complete} of {} bundled models check",
        runs.len()
    );
    assert!(
        warned.is_empty(),
        "spurious W201 on bundled models:\n{}",
        warned.join("\n")
    );
}

/// The exceptions to W201, one each: the model's own connector, an output nobody reads,
/// an input bound by a modifier, an input set by an equation, a disabled conditional
/// connector, the open connectors of a component's own part. A connector left open next
/// to them is still warned (so the check can fail).
#[test]
fn unconnected_connector_warning_spares_optional_connectors() {
    let body = "model Holder \"a part whose inner inertia has both flanges open\"
  Oleo.Mechanics.Rotational.Components.Inertia part(J = 1, phi(start = 0, fixed = true), w(start = 0, fixed = true));
end Holder;

model M
  Holder holder \"its part's connectors are Holder's business\";
  Oleo.Mechanics.Rotational.Interfaces.Flange_a flange \"the model's own connector\";
  Oleo.Mechanics.Rotational.Components.Inertia j(J = 2, phi(start = 0, fixed = true), w(start = 0, fixed = true));
  Oleo.Mechanics.Rotational.Sources.Torque t(tau = 1) \"input given by the modifier\";
  Oleo.Mechanics.Rotational.Sources.Torque t2 \"input set by an equation below\";
  Oleo.Mechanics.Rotational.Sensors.SpeedSensor speed \"output read by nobody\";
  Oleo.Mechanics.Rotational.Components.Inertia k(J = 1, phi(start = 0, fixed = true), w(start = 0, fixed = true));
  Oleo.Tyres.StringTyre tyre(V = 50) \"its lateral_shift input is disabled\";
equation
  connect(t.flange, j.flange_a);
  connect(t2.flange, j.flange_b);
  connect(speed.flange, j.flange_b);
  connect(flange, j.flange_b);
  connect(k.flange_a, tyre.flange_a);
  t2.tau = -0.5;
end M;
";
    let file = scratch("optional", body);
    let o = oleo(&["check", &file.display().to_string()]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{out}\n{err}");
    let warnings: Vec<&str> = err.lines().filter(|l| l.contains('⚠')).collect();
    assert_eq!(warnings.len(), 1, "{err}");
    assert!(
        warnings[0].contains("connector `k.flange_b` is connected to nothing"),
        "{err}"
    );
}

/// A function rejected once is reported once: its later calls do not add
/// "takes 0 argument(s)" errors (there were 160 for one MSL function).
#[test]
fn a_rejected_function_is_reported_once() {
    let o = oleo(&[
        "check",
        "tests/bad/unsupported_rejected_function_called_again.mo",
    ]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(err.matches("× ").count(), 1, "{err}");
    assert!(
        !err.contains("E210") && !err.contains("argument(s)"),
        "{err}"
    );
}

/// `parameter Real p(fixed = false)` is computed at initialisation: the variability check
/// must not reject it, nor a parameter that depends on it.
#[test]
fn fixed_false_parameters_keep_flattening() {
    let body = "model M
  parameter Real p(fixed = false);
  parameter Real q = 2*p;
  parameter Real r(fixed = false) = 2*x \"its binding holds at the start only\";
  Real x(start = 1, fixed = true);
initial equation
  p = 3;
equation
  der(x) = -q*x;
end M;
";
    let file = scratch("fixed_false", body);
    let o = oleo(&["flatten", &file.display().to_string()]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{out}\n{err}");
    assert!(!err.contains("E207"), "{err}");
}

/// `Boolean b = x > 0.5` beside `der(x) = -x` is no structural singularity (it was E212
/// "even after differentiating them 6 times"): b is defined at events. The run is
/// compared with the closed form x = exp(-t), b = (t < ln 2).
#[test]
fn boolean_defined_by_a_relation_on_a_state_simulates() {
    let body = "model M
  Real x(start = 1, fixed = true);
  Boolean b;
equation
  der(x) = -x;
  b = x > 0.5;
end M;
";
    let file = scratch("boolean_relation", body);
    let csv = file.with_extension("csv");
    let o = oleo(&[
        "simulate",
        &file.display().to_string(),
        "--stop",
        "1",
        "--interval",
        "0.01",
        "--out",
        &csv.display().to_string(),
    ]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{out}\n{err}");
    let table = std::fs::read_to_string(&csv).expect("the CSV");
    let mut rows = 0;
    for line in table.lines().skip(1) {
        let v: Vec<f64> = line
            .split(',')
            .map(|x| x.parse().expect("a number"))
            .collect();
        let (t, x, b) = (v[0], v[1], v[2]);
        assert!((x - (-t).exp()).abs() < 1e-4, "x({t}) = {x}");
        // Away from the crossing at ln 2 = 0.6931 the Boolean is exact.
        if (t - 2f64.ln()).abs() > 0.005 {
            assert_eq!(b == 1.0, t < 2f64.ln(), "b({t}) = {b}");
        }
        rows += 1;
    }
    assert_eq!(rows, 101);
}

/// The MSL-shaped chain of local extends (a block extending a local class that extends
/// `Modelica.Blocks.Interfaces.SISO`) used to loop for minutes; with the real MSL on
/// `--lib` it must answer in a few seconds. Skipped without the MSL.
#[test]
fn nested_extends_with_the_msl_on_the_path_answer_quickly() {
    let msl = Path::new("/work/shared/msl/4.0.0");
    if !msl.join("Modelica").is_dir() {
        eprintln!("no MSL at {}: skipped", msl.display());
        return;
    }
    let body = "model A
  extends B;
  model B
    extends Modelica.Blocks.Interfaces.SISO;
  equation
    y = 2*u;
  end B;
  Modelica.Blocks.Sources.Constant k(k = 1);
end A;
";
    let file = scratch("msl_chain", body);
    let started = Instant::now();
    let o = oleo(&[
        "check",
        &file.display().to_string(),
        "--lib",
        &msl.display().to_string(),
    ]);
    let elapsed = started.elapsed();
    let (out, err) = text(&o);
    assert!(elapsed < Duration::from_secs(10), "took {elapsed:?}");
    // u is the model's input (known): y = 2u and k's output make it balanced.
    assert_eq!(o.status.code(), Some(0), "{out}\n{err}");
    assert!(out.starts_with("A:"), "{out}");
}

/// `--model` naming a class on the library path needs no file: the same model as when its
/// file is given; without either, a usage error (exit 1) that says what to give.
#[test]
fn a_library_class_runs_without_a_file() {
    let by_file = oleo(&["check", "tests/models/Oscillator50Hz.mo"]);
    let by_name = oleo(&[
        "check",
        "--lib",
        "tests/models",
        "--model",
        "Oscillator50Hz",
    ]);
    let (out_file, err_file) = text(&by_file);
    let (out_name, err_name) = text(&by_name);
    assert_eq!(by_file.status.code(), Some(0), "{err_file}");
    assert_eq!(by_name.status.code(), Some(0), "{err_name}");
    assert_eq!(out_file, out_name);
    let neither = oleo(&["check", "--lib", "tests/models"]);
    let (_, err) = text(&neither);
    assert_eq!(neither.status.code(), Some(1), "{err}");
    assert!(err.contains("no model given"), "{err}");
    let unknown = oleo(&["check", "--lib", "tests/models", "--model", "NoSuchModel"]);
    assert_eq!(unknown.status.code(), Some(1));
}
