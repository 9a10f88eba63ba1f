//! `oleo plot`, `linearize --pzmap`, `--params` files and `lqr --param-file`, end to end.
//!
//! References are closed forms: a log10 axis puts the decades 1, 10, 100 equally far
//! apart; the model `FeedbackLoop.Lead` is y = 0.5/(s+1) u + 0.5/(s+3) u =
//! (s+2)/((s+1)(s+3)) u (poles -1, -3, zero -2); `FeedbackLoop.FirstOrder` closed by
//! `u = -K x` decays as x0 exp(-(a+K) t); the scalar LQR of der(x) = -a x + u with
//! weights q, r has K = -a + sqrt(a^2 + q/r). The models are in `tests/cli_plot/`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const MODEL: &str = "tests/cli_plot/FeedbackLoop.mo";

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

/// A fresh folder for one test's files.
fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("cli_plot")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch folder");
    d
}

fn s(p: &Path) -> String {
    p.display().to_string()
}

fn ok(o: &Output) -> (String, String) {
    let (out, err) = text(o);
    assert_eq!(o.status.code(), Some(0), "stdout: {out}\nstderr: {err}");
    (out, err)
}

/// A user error: exit 1 (not a panic's 101), stderr returned.
fn user_error(o: &Output) -> String {
    let (out, err) = text(o);
    assert_eq!(o.status.code(), Some(1), "stdout: {out}\nstderr: {err}");
    assert!(!err.contains("panicked"), "{err}");
    err
}

/// (x, y, text) of the SVG `<text>` elements.
fn svg_text_items(svg: &str) -> Vec<(f64, f64, String)> {
    let attr = |part: &str, name: &str| {
        part.split(&format!(" {name}=\""))
            .nth(1)
            .and_then(|r| r.split('"').next())
            .and_then(|v| v.parse::<f64>().ok())
    };
    let mut out = Vec::new();
    for part in svg.split("<text").skip(1) {
        let (Some(x), Some(y)) = (attr(part, "x"), attr(part, "y")) else {
            continue;
        };
        let Some(body) = part.split('>').nth(1).and_then(|r| r.split('<').next()) else {
            continue;
        };
        out.push((x, y, body.trim().to_string()));
    }
    out
}

/// (x, text) of the SVG `<text>` elements.
fn svg_texts(svg: &str) -> Vec<(f64, String)> {
    svg_text_items(svg)
        .into_iter()
        .map(|(x, _, t)| (x, t))
        .collect()
}

/// Distinct stroke colours of the drawn polylines (the curves; the grid is light grey).
fn curve_colours(svg: &str) -> Vec<String> {
    let mut cs: Vec<String> = svg
        .split("<polyline")
        .skip(1)
        .filter_map(|p| {
            p.split("stroke=\"")
                .nth(1)?
                .split('"')
                .next()
                .map(str::to_string)
        })
        .filter(|c| c != "#DDDDDD" && c != "#404040" && c != "#000000")
        .collect();
    cs.sort();
    cs.dedup();
    cs
}

fn write(path: &Path, text: &str) {
    std::fs::write(path, text).expect("write test input");
}

#[test]
fn overlay_of_two_grids_on_two_panels_with_legend_and_distinct_colours() {
    let d = scratch("overlay");
    let a = d.join("coarse.csv");
    let b = d.join("fine.csv");
    // y = t^2 on a coarse grid, y = 2 t on a fine one: different grids, one figure.
    let mut ta = String::from("time,y\n");
    for k in 0..=10 {
        let t = k as f64 * 0.1;
        ta.push_str(&format!("{t},{}\n", t * t));
    }
    let mut tb = String::from("t,v,w\n");
    for k in 0..=100 {
        let t = k as f64 * 0.01;
        tb.push_str(&format!("{t},{},{}\n", 2.0 * t, -t));
    }
    write(&a, &ta);
    write(&b, &tb);
    let fig = d.join("fig.svg");
    let o = oleo(&[
        "plot",
        "--out",
        &s(&fig),
        "--title",
        "Overlay",
        "--ylabel",
        "upper [m]",
        "--ylabel",
        "lower [m]",
        &format!("{}:y=t squared", s(&a)),
        &format!("{}:v", s(&b)),
        &format!("{}:w*-3=three t@2", s(&b)),
    ]);
    ok(&o);
    let svg = std::fs::read_to_string(&fig).expect("figure written");
    let texts: Vec<String> = svg_texts(&svg).into_iter().map(|(_, t)| t).collect();
    for want in [
        "Overlay",
        "t squared",
        "fine:v",
        "three t",
        "upper [m]",
        "lower [m]",
        "time",
    ] {
        assert!(
            texts.iter().any(|t| t == want),
            "no text `{want}` in {texts:?}"
        );
    }
    // The x label (first file's first column) only under the bottom panel.
    assert_eq!(texts.iter().filter(|t| *t == "time").count(), 1);
    assert_eq!(curve_colours(&svg).len(), 3, "{:?}", curve_colours(&svg));
}

#[test]
fn factor_label_and_panel_reach_the_curves() {
    use oleo::output::{overlay_panels, CurveSpec, OverlayRequest};
    let d = scratch("factor");
    let f = d.join("r.csv");
    write(&f, "time,psi\n0,0.5\n1,-1\n2,2\n");
    let spec = CurveSpec::parse(&format!("{}:psi*57.2958=psi [deg]@2", s(&f))).unwrap();
    assert_eq!(spec.column, "psi");
    assert_eq!(spec.factor, 57.2958);
    assert_eq!(spec.label.as_deref(), Some("psi [deg]"));
    assert_eq!(spec.panel, 2);
    let plain = CurveSpec::parse(&format!("{}:psi", s(&f))).unwrap();
    assert_eq!(plain.legend(), "r:psi");
    let (panels, x) = overlay_panels(&OverlayRequest {
        specs: vec![plain, spec],
        x: None,
        y_labels: vec![],
    })
    .unwrap();
    assert_eq!(x, "time");
    assert_eq!(panels.len(), 2);
    assert_eq!(
        panels[1].curves[0].y,
        vec![0.5 * 57.2958, -57.2958, 2.0 * 57.2958]
    );
    assert_eq!(panels[0].curves[0].x, vec![0.0, 1.0, 2.0]);
    assert_eq!(panels[0].y_label, "psi");
}

#[test]
fn a_sweep_map_with_failed_points_plots_and_its_error_column_is_text() {
    use oleo::output::{overlay_panels, CurveSpec, OverlayRequest};
    let d = scratch("failed_points");
    let f = d.join("s.csv");
    // What `oleo sweep` writes when V = 0 fails: empty numbers, the code in `error`.
    write(
        &f,
        "V,max_real,stable,frequency_hz,damping_ratio,error\n\
         0,,,,,E302\n\
         50,23.3,0,27.1,-0.135,\n\
         100,16.2,0,30.7,-0.084,\n",
    );
    let table = oleo::output::read_csv(&f).expect("the map reads");
    assert!(table.is_text("error") && !table.is_text("max_real"));
    let spec = CurveSpec::parse(&format!("{}:damping_ratio", s(&f))).unwrap();
    let (panels, x) = overlay_panels(&OverlayRequest {
        specs: vec![spec],
        x: None,
        y_labels: vec![],
    })
    .unwrap();
    assert_eq!(x, "V");
    let y = &panels[0].curves[0].y;
    assert!(y[0].is_nan() && y[1..] == [-0.135, -0.084], "{y:?}");
    let fig = d.join("m.svg");
    ok(&oleo(&[
        "plot",
        &format!("{}:damping_ratio", s(&f)),
        "--out",
        &s(&fig),
    ]));
    let err = user_error(&oleo(&[
        "plot",
        &format!("{}:error", s(&f)),
        "--out",
        &s(&fig),
    ]));
    assert!(
        err.contains("column `error`") && err.contains("holds text"),
        "{err}"
    );
    // A number garbled in a numeric column is still an error naming the line.
    write(&f, "V,max_real\n0,1\n50,1.2.3\n100,2\n");
    let e = match oleo::output::read_csv(&f) {
        Ok(_) => panic!("a garbled number read as a number"),
        Err(e) => e.to_string(),
    };
    assert!(e.contains("line 3") && e.contains("1.2.3"), "{e}");
}

#[test]
fn log_x_puts_decades_equally_apart() {
    let d = scratch("logx");
    let f = d.join("bode.csv");
    let mut t = String::from("omega_rad_s,magnitude_db,phase_deg\n");
    for k in 0..=60 {
        let w = 10f64.powf(-1.0 + k as f64 / 20.0); // 0.1 .. 100
        t.push_str(&format!("{w},{},{}\n", -20.0 * w.log10(), -90.0));
    }
    write(&f, &t);
    let fig = d.join("bode.svg");
    ok(&oleo(&[
        "plot",
        "--logx",
        "--out",
        &s(&fig),
        &format!("{}:magnitude_db", s(&f)),
    ]));
    let svg = std::fs::read_to_string(&fig).unwrap();
    let ticks = svg_text_items(&svg);
    // The x-axis tick labels are on the row of "0.1" (no y tick reads 0.1).
    let row = ticks
        .iter()
        .find(|(_, _, t)| t == "0.1")
        .map(|(_, y, _)| *y)
        .expect("a tick 0.1");
    let x_of = |label: &str| {
        ticks
            .iter()
            .find(|(_, y, t)| t == label && (*y - row).abs() < 0.5)
            .map(|(x, _, _)| *x)
            .unwrap_or_else(|| panic!("no x tick `{label}` in {ticks:?}"))
    };
    let (x01, x1, x10, x100) = (x_of("0.1"), x_of("1"), x_of("10"), x_of("100"));
    // Equal spacing per decade (to a pixel of rounding), i.e. a real log scale.
    let step = (x100 - x01) / 3.0;
    for (got, k) in [(x1, 1.0), (x10, 2.0)] {
        assert!(
            (got - (x01 + k * step)).abs() <= 1.5,
            "{x01} {x1} {x10} {x100}"
        );
    }
    assert!(step > 100.0, "{step}");
}

#[test]
fn plot_errors_name_the_offending_text() {
    let d = scratch("errors");
    let f = d.join("b.csv");
    write(&f, "omega_rad_s,magnitude_db,phase_deg\n1,0,0\n2,-1,-5\n");
    let fig = s(&d.join("e.svg"));
    let err = user_error(&oleo(&["plot", "--out", &fig, &format!("{}:magn", s(&f))]));
    assert!(err.contains("no column `magn`"), "{err}");
    assert!(err.contains("did you mean `magnitude_db`"), "{err}");
    assert!(
        err.contains("omega_rad_s, magnitude_db, phase_deg"),
        "{err}"
    );

    let err = user_error(&oleo(&[
        "plot",
        "--out",
        &fig,
        &format!("{}:phase_deg*abc", s(&f)),
    ]));
    assert!(err.contains("the factor `abc`"), "{err}");

    let missing = s(&d.join("missing.csv"));
    let err = user_error(&oleo(&["plot", "--out", &fig, &format!("{missing}:a")]));
    assert!(err.contains("missing.csv"), "{err}");

    for bad in ["3", "5:1", "a:b"] {
        let err = user_error(&oleo(&[
            "plot",
            "--out",
            &fig,
            "--xlim",
            bad,
            &format!("{}:phase_deg", s(&f)),
        ]));
        assert!(err.contains(&format!("--xlim {bad}")), "{err}");
    }
    let err = user_error(&oleo(&[
        "plot",
        "--out",
        &fig,
        "--logx",
        "--xlim",
        "-1:10",
        &format!("{}:phase_deg", s(&f)),
    ]));
    assert!(err.contains("--xlim -1:10"), "{err}");

    let err = user_error(&oleo(&[
        "plot",
        "--out",
        &fig,
        &format!("{}:phase_deg@3", s(&f)),
    ]));
    assert!(err.contains("panel 1 has no curves"), "{err}");
    let err = user_error(&oleo(&[
        "plot",
        "--out",
        &fig,
        &format!("{}:phase_deg@x", s(&f)),
    ]));
    assert!(err.contains("`@x` is not a panel number"), "{err}");
    let err = user_error(&oleo(&[
        "plot",
        "--out",
        &fig,
        "--x",
        "w",
        &format!("{}:phase_deg", s(&f)),
    ]));
    assert!(err.contains("no column `w`"), "{err}");
    let err = user_error(&oleo(&[
        "plot",
        "--out",
        &s(&d.join("e.pdf")),
        &format!("{}:phase_deg", s(&f)),
    ]));
    assert!(err.contains(".pdf"), "{err}");
}

/// Markers in a pole-zero map SVG: (crosses, rings), the legend's sample included.
fn markers(svg: &str) -> (usize, usize) {
    let pole = "#1F77B4";
    let zero = "#FF7F0E";
    let lines = svg
        .split("<line")
        .skip(1)
        .filter(|p| p.split("/>").next().is_some_and(|e| e.contains(pole)))
        .count();
    let rings = svg
        .split("<circle")
        .skip(1)
        .filter(|p| {
            p.split("/>")
                .next()
                .is_some_and(|e| e.contains(zero) && e.contains("fill=\"none\""))
        })
        .count();
    (lines / 2, rings)
}

/// Parse `re+imi` entries of the printed analysis.
fn printed_reals(out: &str, prefix: &str) -> Vec<f64> {
    out.lines()
        .find(|l| l.starts_with(prefix))
        .map(|l| {
            l[prefix.len()..]
                .split(',')
                .filter_map(|z| {
                    let z = z.trim();
                    let cut = z[1..].find(['+', '-']).map(|i| i + 1)?;
                    z[..cut].parse::<f64>().ok()
                })
                .collect()
        })
        .unwrap_or_default()
}

#[test]
fn pole_zero_map_of_a_known_transfer_function() {
    let d = scratch("pzmap");
    let fig = d.join("pz.svg");
    let o = oleo(&[
        "linearize",
        MODEL,
        "--model",
        "FeedbackLoop.Lead",
        "--inputs",
        "u",
        "--outputs",
        "y",
        "--out",
        &s(&d.join("lead.json")),
        "--pzmap",
        &s(&fig),
    ]);
    let (out, _) = ok(&o);
    // Poles: the eigenvalue lines; zeros: the printed list.
    let mut poles: Vec<f64> = out
        .lines()
        .filter(|l| l.trim_end().ends_with(|c: char| c.is_ascii_digit()) && l.contains("zeta"))
        .filter_map(|l| l.split_whitespace().next()?.parse::<f64>().ok())
        .collect();
    poles.sort_by(f64::total_cmp);
    assert_eq!(poles.len(), 2, "{out}");
    assert!(
        (poles[0] + 3.0).abs() < 1e-9 && (poles[1] + 1.0).abs() < 1e-9,
        "{poles:?}"
    );
    let zeros = printed_reals(&out, "transmission zeros: ");
    assert_eq!(zeros.len(), 1, "{out}");
    assert!((zeros[0] + 2.0).abs() < 1e-6, "{zeros:?}");
    let svg = std::fs::read_to_string(&fig).unwrap();
    assert_eq!(
        markers(&svg),
        (2 + 1, 1 + 1),
        "two poles and one zero, plus the legend's"
    );
    let texts: Vec<String> = svg_texts(&svg).into_iter().map(|(_, t)| t).collect();
    assert!(texts.iter().any(|t| t == "poles") && texts.iter().any(|t| t == "zeros"));
}

#[test]
fn pole_zero_map_of_a_non_square_system_has_poles_only() {
    let d = scratch("pzmap_nonsquare");
    let fig = d.join("pz.svg");
    let o = oleo(&[
        "linearize",
        MODEL,
        "--model",
        "FeedbackLoop.Lead",
        "--inputs",
        "u",
        "--outputs",
        "x1,x2",
        "--out",
        &s(&d.join("lead.json")),
        "--pzmap",
        &s(&fig),
    ]);
    let (_, err) = ok(&o);
    assert!(
        err.contains("only for square systems") && err.contains("poles only"),
        "{err}"
    );
    let svg = std::fs::read_to_string(&fig).unwrap();
    assert_eq!(markers(&svg), (3, 0));
}

/// x at t = 1 from a simulation of `model` with extra arguments.
fn x_at_1(d: &Path, model: &str, var: &str, extra: &[&str]) -> f64 {
    let out = d.join(format!("{model}.csv"));
    let mut args = vec!["simulate", MODEL, "--model", model, "--quiet", "--out"];
    let o = s(&out);
    args.push(&o);
    args.extend_from_slice(extra);
    ok(&oleo(&args));
    let t = oleo::output::read_csv(&out).unwrap();
    let time = t.time().unwrap();
    let k = time
        .iter()
        .position(|t| (*t - 1.0).abs() < 1e-12)
        .expect("a row at t = 1");
    t.column(var).unwrap()[k]
}

#[test]
fn matrix_overrides_reach_state_feedback() {
    let d = scratch("matrix");
    // x(1) = 2 exp(-(1 + 3)); IDA at rtol 1e-10: 1e-7 relative is ample.
    let x = x_at_1(
        &d,
        "FeedbackLoop.FirstOrder",
        "x",
        &["--param", "lqr.K=[3]"],
    );
    let want = 2.0 * (-4f64).exp();
    assert!((x / want - 1.0).abs() < 1e-7, "{x} vs {want}");
    // K = [2, 3] on (x1, x2): x1(1) = -3 exp(-2) + 4 exp(-3) (c = 3, b = 2, A = -3).
    let x1 = x_at_1(
        &d,
        "FeedbackLoop.TwoStates",
        "x1",
        &["--param", "lqr.K=[2, 3]"],
    );
    let want = -3.0 * (-2f64).exp() + 4.0 * (-3f64).exp();
    assert!((x1 - want).abs() < 1e-7 * want.abs(), "{x1} vs {want}");
}

#[test]
fn parameter_files_with_comments_and_command_line_precedence() {
    let d = scratch("params");
    let file = d.join("gain.params");
    write(&file, "# gains\n\n// from oleo lqr\nlqr.K = [3]\n  a = 1\n");
    let f = s(&file);
    let x = x_at_1(&d, "FeedbackLoop.FirstOrder", "x", &["--params", &f]);
    assert!((x / (2.0 * (-4f64).exp()) - 1.0).abs() < 1e-7, "{x}");
    // --param wins over the file: K = 1.
    let x = x_at_1(
        &d,
        "FeedbackLoop.FirstOrder",
        "x",
        &["--params", &f, "--param", "lqr.K=[1]"],
    );
    assert!((x / (2.0 * (-2f64).exp()) - 1.0).abs() < 1e-7, "{x}");
    // Two files: the later one wins (a = 2 with K = 3: exp(-5)).
    let second = d.join("a.params");
    write(&second, "a=2\n");
    let x = x_at_1(
        &d,
        "FeedbackLoop.FirstOrder",
        "x",
        &["--params", &f, "--params", &s(&second)],
    );
    assert!((x / (2.0 * (-5f64).exp()) - 1.0).abs() < 1e-7, "{x}");
}

#[test]
fn parameter_file_errors_name_file_and_line() {
    let d = scratch("params_bad");
    for (body, line, what) in [
        (
            "a = 1\n# ok\nlqr.K [3]\n",
            3,
            "`lqr.K [3]` is not of the form NAME=VALUE",
        ),
        ("\n2a = 1\n", 2, "`2a` is not a parameter name"),
        ("a = 1 +\n", 1, "the value of `a` is not a valid expression"),
    ] {
        let file = d.join("bad.params");
        write(&file, body);
        let err = user_error(&oleo(&[
            "check",
            MODEL,
            "--model",
            "FeedbackLoop.FirstOrder",
            "--params",
            &s(&file),
        ]));
        assert!(err.contains(&format!("bad.params:{line}")), "{err}");
        assert!(err.contains(what), "{err}");
    }
    let err = user_error(&oleo(&[
        "check",
        MODEL,
        "--params",
        &s(&d.join("none.params")),
    ]));
    assert!(err.contains("none.params"), "{err}");
}

#[test]
fn lqr_gain_file_closes_the_loop() {
    let d = scratch("lqr");
    let lin = s(&d.join("plant.json"));
    ok(&oleo(&[
        "linearize",
        MODEL,
        "--model",
        "FeedbackLoop.Plant",
        "--inputs",
        "u",
        "--out",
        &lin,
    ]));
    let gain = d.join("gain.params");
    let k_json = s(&d.join("k.json"));
    ok(&oleo(&[
        "lqr",
        &lin,
        "--q",
        "3",
        "--r",
        "1",
        "--out",
        &k_json,
        "--param-file",
        &s(&gain),
        "--param-name",
        "lqr.K",
    ]));
    // K = -a + sqrt(a^2 + q/r) = -1 + 2 = 1.
    let text = std::fs::read_to_string(&gain).unwrap();
    let line = text.lines().find(|l| !l.starts_with("//")).unwrap();
    let inner = line
        .strip_prefix("lqr.K = [")
        .and_then(|r| r.strip_suffix(']'))
        .unwrap_or_else(|| panic!("{line}"));
    let k: f64 = inner.parse().unwrap();
    assert!((k - 1.0).abs() < 1e-9, "{k}");
    assert_eq!(text.lines().count(), 2, "{text}");
    // Closed loop through the file: x(1) = 2 exp(-(1 + K)).
    let x = x_at_1(&d, "FeedbackLoop.FirstOrder", "x", &["--params", &s(&gain)]);
    let want = 2.0 * (-(1.0 + k)).exp();
    assert!((x / want - 1.0).abs() < 1e-7, "{x} vs {want}");
}
