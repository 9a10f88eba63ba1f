//! The output module: streamed CSV results, `--vars` patterns and plots.

use oleo::diagnostics::{Code, Diagnostic};
use oleo::output::{
    axis_label, format_f64, plot_time_series, plot_xy, read_csv, select_vars, split_var_list,
    CsvWriter, CurveStyle, FlushPolicy, OutputError, TimeSeries, XyCurve,
};
use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("output_api");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn names(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// Deterministic bit patterns spread over the whole f64 range (xorshift64).
fn awkward_values(n: usize) -> Vec<f64> {
    let mut s = 0x9E37_79B9_7F4A_7C15u64;
    let mut out = vec![
        0.0,
        -0.0,
        1.0,
        -1.0,
        0.1,
        1.0 / 3.0,
        f64::MIN_POSITIVE,
        5e-324,
        -2.5e-310,
        f64::MAX,
        f64::MIN,
        f64::EPSILON,
        1e15,
        9.999999999999998e14,
        1e-4,
        9.999999999999999e-5,
        123456789.12345679,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ];
    while out.len() < n {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        let x = f64::from_bits(s);
        if !x.is_nan() {
            out.push(x);
        }
    }
    out
}

#[test]
fn csv_values_round_trip_bit_identical() {
    let path = tmp("round_trip.csv");
    let cols = names(&["gear.psi", "gear.omega", "x[1]", "weird,name", "q\"uote"]);
    let vals = awkward_values(5 * 400);
    let mut w = CsvWriter::create(&path, &cols).unwrap();
    for (k, row) in vals.chunks(5).enumerate() {
        w.write_row(k as f64 * 1e-3, row).unwrap();
    }
    assert_eq!(w.finish().unwrap(), 400);

    let text = std::fs::read_to_string(&path).unwrap();
    let header = text.lines().next().unwrap();
    assert_eq!(
        header,
        "time,gear.psi,gear.omega,x[1],\"weird,name\",\"q\"\"uote\""
    );

    let t = read_csv(&path).unwrap();
    let mut expect = vec!["time".to_string()];
    expect.extend(cols.iter().cloned());
    assert_eq!(t.names, expect);
    assert_eq!(t.rows(), 400);
    for (k, row) in vals.chunks(5).enumerate() {
        assert_eq!(t.time().unwrap()[k].to_bits(), (k as f64 * 1e-3).to_bits());
        for (j, x) in row.iter().enumerate() {
            let back = t.columns[j + 1][k];
            assert_eq!(back.to_bits(), x.to_bits(), "{x:e} came back as {back:e}");
        }
    }
}

#[test]
fn nan_is_written_and_read_back() {
    let path = tmp("nan.csv");
    let mut w = CsvWriter::create(&path, &names(&["a"])).unwrap();
    w.write_row(0.0, &[f64::NAN]).unwrap();
    w.finish().unwrap();
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "time,a\n0,NaN\n");
    assert!(read_csv(&path).unwrap().column("a").unwrap()[0].is_nan());
}

#[test]
fn numbers_are_short() {
    assert_eq!(format_f64(0.001), "0.001");
    assert_eq!(format_f64(2.0), "2");
    assert_eq!(format_f64(-1.5e-9), "-1.5e-9");
    assert_eq!(format_f64(3e20), "3e20");
}

#[test]
fn dropped_writer_leaves_every_row() {
    // An error path drops the writer without `finish`: every row written is in the file.
    let path = tmp("dropped.csv");
    {
        let mut w = CsvWriter::create(&path, &names(&["y"])).unwrap();
        for k in 0..1234 {
            w.write_row(k as f64, &[k as f64 * 0.5]).unwrap();
        }
    }
    let t = read_csv(&path).unwrap();
    assert_eq!(t.rows(), 1234);
    assert_eq!(t.column("y").unwrap()[1233], 616.5);
}

#[test]
fn rows_reach_the_file_while_the_writer_lives() {
    // Flushed rows survive even if the process dies without unwinding (forget = no Drop).
    let path = tmp("live.csv");
    let mut w = CsvWriter::create_with(&path, &names(&["y"]), FlushPolicy::EveryRow).unwrap();
    assert_eq!(
        read_csv(&path).unwrap().rows(),
        0,
        "header alone is a valid CSV"
    );
    for k in 0..10 {
        w.write_row(k as f64, &[1.0]).unwrap();
        assert_eq!(read_csv(&path).unwrap().rows(), k + 1);
    }
    std::mem::forget(w);
    assert_eq!(read_csv(&path).unwrap().rows(), 10);

    // The default policy flushes by wall time; an explicit flush pushes everything.
    let path = tmp("live_default.csv");
    let mut w = CsvWriter::create(&path, &names(&["y"])).unwrap();
    for k in 0..100 {
        w.write_row(k as f64, &[2.0]).unwrap();
    }
    w.flush().unwrap();
    std::mem::forget(w);
    assert_eq!(read_csv(&path).unwrap().rows(), 100);
}

#[test]
fn a_row_cut_by_a_crash_is_dropped_on_reading() {
    let path = tmp("cut.csv");
    std::fs::write(&path, "time,a,b\n0,1,2\n0.1,1.5,2.5\n0.2,1.7").unwrap();
    let t = read_csv(&path).unwrap();
    assert_eq!(t.rows(), 2);
    std::fs::write(&path, "time,a,b\n0,1,2\n0.1,1.5,2.").unwrap();
    assert_eq!(read_csv(&path).unwrap().rows(), 2, "cut number");
    // In the middle of the file, a bad line is an error naming it.
    std::fs::write(&path, "time,a,b\n0,1\n0.1,1.5,2.5\n").unwrap();
    let e = read_csv(&path).unwrap_err();
    assert!(e.reason.contains("line 2"), "{e}");
    // Text among numbers is an error naming it; a column of text only (a sweep's
    // `error` codes) is a text column.
    std::fs::write(&path, "time,a\n0,1\n1,x\n").unwrap();
    let e = read_csv(&path).unwrap_err();
    assert!(
        e.reason.contains("line 3") && e.reason.contains("`x`"),
        "{e}"
    );
    std::fs::write(&path, "time,a\n0,x\n").unwrap();
    assert!(read_csv(&path).unwrap().is_text("a"));
}

#[test]
fn writer_rejects_bad_shapes() {
    let path = tmp("bad.csv");
    let mut w = CsvWriter::create(&path, &names(&["a", "b"])).unwrap();
    let e = w.write_row(0.0, &[1.0]).unwrap_err();
    assert!(e.reason.contains("1 values for 2 columns"), "{e}");
    assert!(CsvWriter::create(&path, &names(&["a", "a"])).is_err());
    assert!(CsvWriter::create(&path, &names(&["time"])).is_err());
    let e = CsvWriter::create(tmp("no/such/dir/x.csv"), &names(&["a"])).unwrap_err();
    assert!(e.reason.starts_with("cannot create"), "{e}");
    let d: Diagnostic = e.into();
    assert_eq!(d.code, Code::Io);
    assert!(d.message.contains("x.csv"));
}

fn model_names() -> Vec<String> {
    names(&[
        "gear.psi",
        "gear.omega",
        "gear.tyre.F_y",
        "gearbox.phi",
        "shaft.phi",
        "m[1].v",
        "m[2].v",
        "m[2].s",
        "x[1]",
        "x[2]",
        "y",
    ])
}

fn pick(pats: &[&str]) -> Vec<String> {
    let all = model_names();
    select_vars(&all, &names(pats))
        .unwrap()
        .into_iter()
        .map(|i| all[i].clone())
        .collect()
}

#[test]
fn patterns_select_variables() {
    assert_eq!(
        pick(&[]).len(),
        model_names().len(),
        "no pattern: everything"
    );
    assert_eq!(
        pick(&["gear.*"]),
        ["gear.psi", "gear.omega", "gear.tyre.F_y"]
    );
    assert_eq!(pick(&["*.phi"]), ["gearbox.phi", "shaft.phi"]);
    assert_eq!(pick(&["m[2].*"]), ["m[2].v", "m[2].s"]);
    assert_eq!(pick(&["x[1]"]), ["x[1]"], "brackets are literal");
    assert_eq!(pick(&["x[?]"]), ["x[1]", "x[2]"]);
    assert_eq!(pick(&["y", "gear.psi"]), ["y", "gear.psi"], "pattern order");
    assert_eq!(
        pick(&["gear.psi", "gear.*"]),
        ["gear.psi", "gear.omega", "gear.tyre.F_y"]
    );
    assert_eq!(pick(&["time", "y"]), ["y"], "time is always written");
    assert_eq!(
        split_var_list("psi, gear.*,A[1,2],,"),
        ["psi", "gear.*", "A[1,2]"]
    );
}

#[test]
fn unknown_pattern_names_itself_and_suggests() {
    let all = model_names();
    let e = select_vars(&all, &names(&["y", "gear.pis"])).unwrap_err();
    assert_eq!(e.pattern, "gear.pis");
    assert_eq!(e.suggestions[0], "gear.psi");
    assert!(
        e.to_string().contains("`gear.pis` matches no variable"),
        "{e}"
    );

    let e = select_vars(&all, &names(&["psi"])).unwrap_err();
    assert_eq!(e.suggestions, ["gear.psi"], "last component");

    let e = select_vars(&all, &names(&["GEAR.*"])).unwrap_err();
    assert_eq!(e.suggestions.len(), 3, "case-insensitive match");

    let e = select_vars(&all, &names(&["m[3].*"])).unwrap_err();
    assert!(
        e.suggestions.iter().any(|s| s.starts_with("m[")),
        "{:?}",
        e.suggestions
    );

    let e = select_vars(&all, &names(&["completely_different"])).unwrap_err();
    assert!(e.suggestions.is_empty());

    let d: Diagnostic = select_vars(&all, &names(&["gear.pis"])).unwrap_err().into();
    assert_eq!(d.code, Code::UnknownName);
    assert!(d.help.unwrap().contains("`gear.psi`"));
}

fn shimmy_like() -> (Vec<f64>, Vec<TimeSeries>) {
    let t: Vec<f64> = (0..=2000).map(|k| k as f64 * 1e-3).collect();
    let psi = t
        .iter()
        .map(|t| 0.17 * (1.0 - (-3.0 * t).exp()) * (193.0 * t).sin())
        .collect();
    let omega = t
        .iter()
        .map(|t| 30.0 * (193.0 * t).cos() * (1.0 - (-3.0 * t).exp()))
        .collect();
    let y = t.iter().map(|t| 1e-3 * (-t).exp()).collect();
    (
        t,
        vec![
            ("gear.psi".into(), psi, Some("rad".into())),
            ("gear.omega".into(), omega, Some("rad/s".into())),
            ("gear.y".into(), y, Some("m".into())),
        ],
    )
}

#[test]
fn svg_plot_has_labels_and_legend() {
    let (t, series) = shimmy_like();
    let path = tmp("shimmy.svg");
    plot_time_series(&path, "Shimmy at V = 100 m/s", &t, &series).unwrap();
    let svg = std::fs::read_to_string(&path).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    for text in [
        "Shimmy at V = 100 m/s",
        "time [s]",
        "gear.psi [rad]",
        "gear.omega [rad/s]",
        "gear.y [m]",
        ">\ngear.psi ", // legend entries (padded with blanks)
        ">\ngear.omega ",
        ">\ngear.y ",
        ">\n1.0\n<", // a time tick
    ] {
        assert!(svg.contains(text), "no {text:?} in the SVG");
    }
    assert!(svg.contains("#1F77B4"), "first palette colour");
}

#[test]
fn many_series_go_to_several_panels_or_fail() {
    let t: Vec<f64> = (0..50).map(|k| k as f64).collect();
    let mk = |n: usize| -> Vec<TimeSeries> {
        (0..n)
            .map(|i| {
                (
                    format!("m[{i}].v"),
                    t.iter().map(|x| x * i as f64).collect(),
                    None,
                )
            })
            .collect()
    };
    let path = tmp("panels.svg");
    plot_time_series(&path, "", &t, &mk(20)).unwrap();
    let svg = std::fs::read_to_string(&path).unwrap();
    assert!(svg.contains(">\nm[19].v "));
    assert_eq!(
        svg.matches(">\ntime [s]\n<").count(),
        1,
        "x label on the bottom panel only"
    );
    let e = plot_time_series(&path, "", &t, &mk(49)).unwrap_err();
    assert!(e.help.unwrap().contains("--vars"));
}

#[test]
fn plot_rejects_bad_input() {
    let (t, series) = shimmy_like();
    let e = plot_time_series(&tmp("x.pdf"), "", &t, &series).unwrap_err();
    assert!(e.reason.contains(".pdf"), "{e}");
    let e = plot_time_series(&tmp("x.svg"), "", &t[..10], &series).unwrap_err();
    assert!(e.reason.contains("gear.psi"), "{e}");
    let e: OutputError = plot_time_series(&tmp("x.svg"), "", &t, &[]).unwrap_err();
    assert!(e.reason.contains("nothing to plot"));
}

#[test]
fn png_plot_is_written() {
    let (t, series) = shimmy_like();
    let path = tmp("shimmy.png");
    plot_time_series(&path, "Shimmy at V = 100 m/s", &t, &series[..2]).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert!(bytes.len() > 10_000);
}

#[test]
fn xy_plot_with_points_and_gaps() {
    let v: Vec<f64> = (0..=60).map(|k| 5.0 * k as f64).collect();
    let stable = |c: f64| -> Vec<f64> {
        v.iter()
            .map(|&v| {
                if v > 50.0 * c && v < 200.0 * c {
                    0.0
                } else {
                    1.0
                }
            })
            .collect()
    };
    let mut gap = stable(1.0);
    gap[10] = f64::NAN;
    let curves = vec![
        XyCurve {
            name: "k = -40".into(),
            x: v.clone(),
            y: stable(1.0),
            style: CurveStyle::Line,
        },
        XyCurve {
            name: "k = -20".into(),
            x: v.clone(),
            y: stable(0.8),
            style: CurveStyle::Points,
        },
        XyCurve {
            name: "gap".into(),
            x: v.clone(),
            y: gap,
            style: CurveStyle::LinePoints,
        },
    ];
    for ext in ["svg", "png"] {
        let path = tmp(&format!("stability.{ext}"));
        plot_xy(
            &path,
            "Stability",
            &axis_label("V", Some("m/s")),
            "stable",
            &curves,
        )
        .unwrap();
    }
    let svg = std::fs::read_to_string(tmp("stability.svg")).unwrap();
    assert!(svg.contains("V [m/s]") && svg.contains(">\nk = -20 "));
}

/// The committed reference data (tests/reference, made by the scripts there) reads back
/// with the expected columns, and satisfies the invariants of its physics.
#[test]
fn reference_data_is_well_formed() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference");
    let check = |file: &str, cols: &[&str], rows: usize| {
        let t = read_csv(dir.join(file)).unwrap();
        assert_eq!(t.names, names(cols), "{file}");
        assert_eq!(t.rows(), rows, "{file}");
        let time = t.column(cols[0]).unwrap();
        assert!(
            time.windows(2).all(|w| w[1] > w[0]),
            "{file}: times increase"
        );
        t
    };
    let somieski = ["time", "psi", "omega", "y"];
    let s = check("somieski.csv", &somieski, 2001);
    assert_eq!(s.column("y").unwrap()[0], 1e-3);
    let amp = s.column("psi").unwrap()[1500..]
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(
        (amp.to_degrees() - 10.0).abs() < 0.1,
        "limit cycle about 10 deg: {amp}"
    );
    check("somieski_c1e5.csv", &somieski, 2001);
    check("somieski_v250.csv", &somieski, 501);

    let p = check(
        "pendulum.csv",
        &["time", "x", "y", "vx", "vy", "tension"],
        501,
    );
    for k in 0..p.rows() {
        let [x, y, vx, vy] = ["x", "y", "vx", "vy"].map(|n| p.column(n).unwrap()[k]);
        assert!((x * x + y * y - 1.0).abs() < 1e-12, "on the circle");
        assert!((x * vx + y * vy).abs() < 1e-11, "velocity tangent");
    }

    let r = check("rlc.csv", &["time", "capacitor.v", "inductor.i"], 3001);
    assert_eq!(
        r.column("capacitor.v").unwrap()[100],
        0.0,
        "before the step at 10 ms"
    );
    assert!((r.column("capacitor.v").unwrap()[3000] - 10.0).abs() < 1e-5);

    let rob = check("robertson.csv", &["time", "y1", "y2", "y3"], 13);
    for k in 0..rob.rows() {
        let sum: f64 = ["y1", "y2", "y3"]
            .iter()
            .map(|n| rob.column(n).unwrap()[k])
            .sum();
        assert!((sum - 1.0).abs() < 1e-13);
    }

    let b = check("bouncing_ball.csv", &["time", "h", "v"], 3001);
    assert!(b.column("h").unwrap().iter().all(|h| *h > -1e-12));
    let imp = check(
        "bouncing_ball_impacts.csv",
        &["k", "time", "v_before", "v_after"],
        6,
    );
    let t1 = imp.column("time").unwrap()[0];
    assert!((t1 - (2.0f64 / 9.81).sqrt()).abs() < 1e-15);
}

#[test]
fn plot_from_a_results_csv() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference");
    let table = read_csv(dir.join("somieski.csv")).unwrap();
    let unit = |n: &str| match n {
        "psi" => Some("rad".to_string()),
        "omega" => Some("rad/s".to_string()),
        "y" => Some("m".to_string()),
        _ => None,
    };
    for ext in ["svg", "png"] {
        let path = tmp(&format!("somieski_reference.{ext}"));
        oleo::output::plot_table(&path, "ShimmySomieski (reference)", &table, &unit).unwrap();
    }
    let svg = std::fs::read_to_string(tmp("somieski_reference.svg")).unwrap();
    assert!(svg.contains("omega [rad/s]") && svg.contains("time [s]"));
}
