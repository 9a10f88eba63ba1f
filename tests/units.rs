//! The unit check on the bundled library and models.
//!
//! - Every model in `models/` and every non-partial model or block in `components/` is
//!   unit-clean under `--units=strict` (no E401-E403, no W40x).
//! - A unit error put into each bundled model's main equation (or the binding that sets
//!   its main parameter) is caught: a copy of `models/` with one edit, checked through the
//!   binary, shows W401 at the edited line. Each edit was chosen by hand so that the units
//!   of the two sides differ (stated beside it); the reference is that hand derivation.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use oleo::diagnostics::Code;
use oleo::driver::{flatten_request, ModelRequest};
use oleo::units::UnitCheck;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

fn oleo(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_oleo"))
        .args(args)
        .current_dir(dir)
        .env_remove("OLEO_PATH")
        .env("NO_COLOR", "1")
        .output()
        .expect("the oleo binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

fn model_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("models"))
        .expect("models/ exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "mo"))
        .collect();
    files.sort();
    files
}

#[test]
fn every_bundled_model_is_unit_clean_under_strict() {
    let files = model_files();
    assert!(files.len() >= 10, "models/ has {} files", files.len());
    for f in &files {
        let name = f.to_string_lossy().to_string();
        let o = oleo(&["check", "--units=strict", &name], &root());
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(0), "{name}:\n{err}");
        assert!(
            !err.contains("E40") && !err.contains("W40"),
            "{name}:\n{err}"
        );
    }
}

/// `(qualified name, file)` of every non-partial model or block of `components/`, one
/// class per file as the library is laid out (`within P;` then the class).
fn component_models() -> Vec<(String, PathBuf)> {
    fn walk(dir: &Path, out: &mut Vec<(String, PathBuf)>) {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
            .expect("readable folder")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                walk(&p, out);
                continue;
            }
            if p.extension().is_none_or(|x| x != "mo") || p.ends_with("package.mo") {
                continue;
            }
            let text = std::fs::read_to_string(&p).expect("readable file");
            let within = text
                .lines()
                .find_map(|l| l.trim().strip_prefix("within "))
                .map(|w| w.trim_end_matches(';').trim().to_string())
                .unwrap_or_default();
            let class = text.lines().map(str::trim).find_map(|l| {
                let rest = l
                    .strip_prefix("model ")
                    .or_else(|| l.strip_prefix("block "))?;
                rest.split_whitespace().next().map(str::to_string)
            });
            if let Some(c) = class {
                out.push((format!("{within}.{c}"), p));
            }
        }
    }
    let mut out = Vec::new();
    walk(&root().join("components"), &mut out);
    out
}

#[test]
fn every_component_is_unit_clean_under_strict() {
    let models = component_models();
    assert!(models.len() >= 60, "{} component models", models.len());
    let mut checked = 0;
    for (name, file) in &models {
        let mut req = ModelRequest {
            file: file.clone(),
            model: Some(name.clone()),
            ignore_env: true,
            units: UnitCheck::Strict,
            ..Default::default()
        };
        // Parameters without a default get one (their units are declared, not valued).
        for _ in 0..10 {
            let (lib, flat) = flatten_request(&req);
            let errs = match flat {
                Ok(f) => {
                    assert!(
                        !f.warnings
                            .iter()
                            .any(|w| w.code.as_str().starts_with("W40")),
                        "{name}: {:?}",
                        f.warnings
                    );
                    checked += 1;
                    break;
                }
                Err(e) => e,
            };
            let units: Vec<String> = errs
                .iter()
                .filter(|d| d.code.as_str().starts_with("E40"))
                .map(|d| d.render_plain(&lib.sources))
                .collect();
            assert!(units.is_empty(), "{name}:\n{}", units.join("\n"));
            let missing: Vec<String> = errs
                .iter()
                .filter(|d| d.code == Code::MissingValue)
                .filter_map(|d| d.message.split('`').nth(1).map(str::to_string))
                .collect();
            assert!(
                !missing.is_empty(),
                "{name} does not flatten: {:?}",
                errs.iter()
                    .map(|d| d.render_plain(&lib.sources))
                    .collect::<Vec<_>>()
            );
            req.params
                .extend(missing.into_iter().map(|p| format!("{p}=1")));
        }
    }
    assert_eq!(checked, models.len(), "every component was checked");
}

/// One edit of a bundled model: the file, the text replaced and its replacement (on one
/// line), and why the units then disagree.
struct Break {
    file: &'static str,
    from: &'static str,
    to: &'static str,
    why: &'static str,
}

const BREAKS: [Break; 11] = [
    Break {
        file: "ShimmySomieski.mo",
        from: "M_1 = c*psi;",
        to: "M_1 = c*omega;",
        why: "N.m/rad * rad/s = N.m/s, not the N.m of M_1",
    },
    Break {
        file: "ShimmyStringTyre.mo",
        from: "spring(c = -c)",
        to: "spring(c = -k)",
        why: "a damping constant N.m.s/rad bound to the spring rate N.m/rad",
    },
    Break {
        file: "ShimmyPulse.mo",
        from: "period = 2*pulse_width,",
        to: "period = 2*shift,",
        why: "the pulse period (s) bound to a length (m)",
    },
    Break {
        file: "ShimmyMagicFormula.mo",
        from: "alpha_0 = y_0/sigma)",
        to: "alpha_0 = y_0)",
        why: "the initial slip angle (rad) bound to a length (m)",
    },
    Break {
        file: "ShimmyMagicFormulaPulse.mo",
        from: "period = 2*pulse_width,",
        to: "period = 2*shift,",
        why: "the pulse period (s) bound to a length (m)",
    },
    Break {
        file: "ShimmyLqr.mo",
        from: "psi = gear.inertia.phi;",
        to: "psi = gear.inertia.w;",
        why: "an angle (rad) equated with an angular speed (rad/s)",
    },
    Break {
        file: "ShimmyPid.mo",
        from: "psi = gear.inertia.phi;",
        to: "psi = gear.inertia.w;",
        why: "an angle (rad) equated with an angular speed (rad/s)",
    },
    Break {
        file: "ShimmyControl.mo",
        from: "if with_I then 1 / Ti else 0",
        to: "if with_I then Ti else 0",
        why: "the integral gain (1/s) bound to a time (s)",
    },
    Break {
        file: "HydraulicSteering.mo",
        from: "controller.x = cylinder.x;",
        to: "controller.x = cylinder.v;",
        why: "a position (m) equated with a speed (m/s)",
    },
    Break {
        file: "HydraulicSupply.mo",
        from: "reliefProtect(p_crack = p_protect,",
        to: "reliefProtect(p_crack = displacement,",
        why: "a cracking pressure (Pa) bound to a volume (m3)",
    },
    Break {
        file: "ValveCylinder.mo",
        from: "T_cmd*der(x_cmd) = x_ref - x_cmd;",
        to: "der(x_cmd) = x_ref - x_cmd;",
        why: "a speed (m/s) equated with a position difference (m)",
    },
];

#[test]
fn a_unit_error_in_each_bundled_model_is_caught_at_its_line() {
    let files: Vec<String> = model_files()
        .iter()
        .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().to_string()))
        .collect();
    for f in &files {
        assert!(
            BREAKS.iter().any(|b| b.file == f),
            "models/{f} has no unit-breaking edit in BREAKS"
        );
    }
    let scratch = std::env::temp_dir().join(format!("oleo-units-{}", std::process::id()));
    for b in &BREAKS {
        let dir = scratch.join(b.file.trim_end_matches(".mo"));
        std::fs::create_dir_all(&dir).expect("scratch folder");
        for f in &files {
            std::fs::copy(root().join("models").join(f), dir.join(f)).expect("copy");
        }
        let path = dir.join(b.file);
        let text = std::fs::read_to_string(&path).expect("model text");
        assert_eq!(text.matches(b.from).count(), 1, "{}: `{}`", b.file, b.from);
        let at = text.find(b.from).unwrap_or(0);
        let line = text[..at].matches('\n').count() + 1;
        std::fs::write(&path, text.replacen(b.from, b.to, 1)).expect("write");
        let o = oleo(&["check", b.file], &dir);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(0), "{}: {}\n{err}", b.file, b.why);
        let location = format!("{}:{line}:", b.file);
        let w401 = err
            .split("W401")
            .skip(1)
            .any(|report| report.contains(&location));
        assert!(w401, "{}: no W401 at {location} ({})\n{err}", b.file, b.why);
    }
    let _ = std::fs::remove_dir_all(&scratch);
}

/// One model of the inference table: its text, the command-line options, and the
/// diagnostics expected (code and the line of the user's equation), derived by hand from
/// the rules in docs/units.md.
struct Case {
    name: &'static str,
    options: &'static [&'static str],
    text: &'static str,
    expect: &'static [(&'static str, usize)],
    messages: &'static [&'static str],
}

const CASES: &[Case] = &[
    Case {
        name: "no_units_anywhere",
        options: &[],
        text: "model M\n  Real x(start = 1, fixed = true);\nequation\n  der(x) = -x;\nend M;\n",
        expect: &[],
        messages: &[],
    },
    Case {
        name: "inferred_acceleration",
        options: &[],
        text: "model M\n  Real v(unit = \"m/s\", start = 0, fixed = true);\n  Real a;\n  Real F(unit = \"N\") = 2;\n  parameter Real m(unit = \"kg\") = 1;\nequation\n  a = der(v);\n  F = m*a;\nend M;\n",
        expect: &[],
        messages: &[],
    },
    Case {
        name: "inferred_then_contradicted",
        options: &[],
        text: "model M\n  Real k;\n  Real x(unit = \"m\") = 1;\n  Real v(unit = \"m/s\") = 1;\n  Real F1(unit = \"N\");\n  Real F2(unit = \"N\");\nequation\n  F1 = k*x;\n  F2 = k*v;\nend M;\n",
        expect: &[("W401", 9)],
        messages: &[
            "`k` has no declared unit; its unit kg/s2 was inferred here",
            "`F2` is in \"N\", `k * v` in \"kg.m/s3\"",
        ],
    },
    Case {
        // x and p are solved only after later equations: x through y, two hops away.
        name: "inference_propagates_through_chains",
        options: &[],
        text: "model M\n  Real x;\n  Real y;\n  Real p;\n  Real F(unit = \"N\") = 1;\n  Real v(unit = \"m/s\") = 1;\n  parameter Real s0(unit = \"s\") = 1;\nequation\n  x*p = F;\n  x = y;\n  y = v;\n  p = 3*s0;\nend M;\n",
        expect: &[("W401", 9)],
        messages: &["`F` in \"N\""],
    },
    Case {
        name: "sqrt_and_powers",
        options: &[],
        text: "model M\n  Real A(unit = \"m2\") = 4;\n  Real d(unit = \"m\");\n  Real V(unit = \"m3\");\n  Real e(unit = \"m\");\nequation\n  d = sqrt(A);\n  V = d^3;\n  e = A^(1/2) + 2*d;\nend M;\n",
        expect: &[],
        messages: &[],
    },
    Case {
        name: "sqrt_wrong",
        options: &[],
        text: "model M\n  Real A(unit = \"m2\") = 4;\n  Real d(unit = \"m\");\nequation\n  d = sqrt(A)*A;\nend M;\n",
        expect: &[("W401", 5)],
        messages: &["`d` is in \"m\", `sqrt(A) * A` in \"m3\""],
    },
    Case {
        name: "sine_of_a_length",
        options: &[],
        text: "model M\n  Real x(unit = \"m\") = 1;\n  Real y;\n  Real z;\nequation\n  y = sin(x);\n  z = cos(2*x/x);\nend M;\n",
        expect: &[("W401", 6)],
        messages: &["the argument of `sin` must be dimensionless"],
    },
    Case {
        name: "literals_are_wildcards",
        options: &[],
        text: "model M\n  Real x(unit = \"m\") = 1;\n  Real y(unit = \"m\");\n  Real z(unit = \"m\");\nequation\n  y = x + 2;\n  z = 2*x - 0.5;\nend M;\n",
        expect: &[],
        messages: &[],
    },
    Case {
        name: "branches_and_comparisons",
        options: &[],
        text: "model M\n  Real x(unit = \"m\") = 1;\n  Real v(unit = \"m/s\") = 1;\n  Real y(unit = \"m\");\n  Boolean b;\nequation\n  y = if time > 0.5 then x else v;\n  b = x > v;\nend M;\n",
        expect: &[("W401", 7), ("W401", 8)],
        messages: &["the branches of an if-expression have different units", "the two sides of a comparison"],
    },
    Case {
        name: "scaled_units_are_not_equal",
        options: &[],
        text: "model M\n  Real a(unit = \"mm\");\n  Real b(unit = \"m\") = 1;\n  Real c(unit = \"mm\");\nequation\n  a = b;\n  c = a + 1;\nend M;\n",
        expect: &[("W401", 6)],
        messages: &["`a` is in \"mm\", `b` in \"m\""],
    },
    Case {
        name: "offset_units",
        options: &[],
        text: "model M\n  Real Tc(unit = \"degC\") = 20;\n  Real Tc2(unit = \"degC\") = 30;\n  Real Tm(unit = \"degC\");\n  Real Tk(unit = \"K\");\nequation\n  Tm = 0.5*(Tc + Tc2);\n  Tk = Tc;\nend M;\n",
        expect: &[("W403", 8)],
        messages: &["they differ by an offset"],
    },
    Case {
        name: "non_constant_exponent",
        options: &[],
        text: "model M\n  parameter Real n = 2;\n  Real x(unit = \"m\") = 1;\n  Real y;\nequation\n  y = x^n;\nend M;\n",
        expect: &[("W401", 6)],
        messages: &["the argument of `^` must be dimensionless"],
    },
    Case {
        name: "function_inputs_and_outputs",
        options: &[],
        text: "model M\n  function f\n    input Real F(unit = \"N\");\n    output Real x(unit = \"m\");\n  algorithm\n    x := F/1000;\n  end f;\n  Real p(unit = \"Pa\") = 1;\n  Real F(unit = \"N\") = 1;\n  Real x(unit = \"m\");\n  Real y(unit = \"m/s\");\nequation\n  x = f(F);\n  y = f(p);\nend M;\n",
        expect: &[("W401", 14)],
        messages: &["argument `p` of `M.f` is in \"Pa\", but its input `F` is declared in \"N\""],
    },
    Case {
        name: "when_and_algorithm",
        options: &[],
        text: "model M\n  Real v(unit = \"m/s\", start = 1, fixed = true);\n  Real x(unit = \"m\", start = 0, fixed = true);\n  discrete Real s(unit = \"s\");\nequation\n  der(x) = v;\n  der(v) = 0;\n  when x > 1 then\n    reinit(v, -x);\n  end when;\nalgorithm\n  s := x;\nend M;\n",
        expect: &[("W401", 9), ("W401", 12)],
        messages: &["a value of another unit is assigned"],
    },
    Case {
        name: "off_is_silent",
        options: &["--units=off"],
        text: "model M\n  Real phi(unit = \"rad\") = 1;\n  Real w(unit = \"rad/s\");\nequation\n  w = phi;\nend M;\n",
        expect: &[],
        messages: &[],
    },
    Case {
        name: "one_report_for_an_array_of_components",
        options: &["--model", "M"],
        text: "model M\n  model C\n    Real x(unit = \"m\") = 1;\n    Real v(unit = \"m/s\");\n  equation\n    v = x;\n  end C;\n  C c[3];\nend M;\n",
        expect: &[("W401", 6)],
        messages: &["2 more instance(s)"],
    },
];

#[test]
fn inference_and_checking_rules() {
    let scratch = std::env::temp_dir().join(format!("oleo-units-rules-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).expect("scratch");
    let failures: Vec<String> = std::thread::scope(|s| {
        let handles: Vec<_> = CASES
            .iter()
            .map(|c| {
                let scratch = &scratch;
                s.spawn(move || {
                    let file = scratch.join(format!("{}.mo", c.name));
                    std::fs::write(&file, c.text).expect("write");
                    let flat = scratch.join(format!("{}.flat", c.name));
                    let (f, o) = (file.to_string_lossy(), flat.to_string_lossy());
                    let mut args = vec!["flatten", f.as_ref(), "-o", o.as_ref()];
                    args.extend_from_slice(c.options);
                    let out = oleo(&args, &root());
                    let err = stderr(&out);
                    let mut problems = Vec::new();
                    if out.status.code() != Some(0) {
                        problems.push(format!("exit {:?}", out.status.code()));
                    }
                    let shown = err.matches("W40").count();
                    if shown != c.expect.len() {
                        problems.push(format!(
                            "{} unit warnings, expected {}",
                            shown,
                            c.expect.len()
                        ));
                    }
                    for (code, line) in c.expect {
                        let at = format!("{}.mo:{line}:", c.name);
                        if !err.split(code).skip(1).any(|r| r.contains(&at)) {
                            problems.push(format!("no {code} at {at}"));
                        }
                    }
                    for m in c.messages {
                        if !err.contains(m) {
                            problems.push(format!("no message `{m}`"));
                        }
                    }
                    (!problems.is_empty())
                        .then(|| format!("{}: {}\n{err}", c.name, problems.join("; ")))
                })
            })
            .collect();
        handles
            .into_iter()
            .filter_map(|h| h.join().expect("case thread"))
            .collect()
    });
    let _ = std::fs::remove_dir_all(&scratch);
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}
