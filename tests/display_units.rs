//! `simulate --display-units`, `--units-row` and `--plot` in display units, through the
//! binary, on `tests/models/DisplayUnits.mo`: closed-form signals whose values in the
//! display units are computed here by hand (pi rad = 180 deg, 1 bar = 1e5 Pa,
//! degC = K - 273.15, 1 l/min = 1e-3/60 m3/s).

use std::path::{Path, PathBuf};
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

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("oleo-display-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).expect("scratch folder");
    d
}

fn simulate(out: &Path, extra: &[&str]) -> String {
    let out_s = out.to_string_lossy().to_string();
    let mut args = vec![
        "simulate",
        "tests/models/DisplayUnits.mo",
        "--units=strict",
        "--stop",
        "1",
        "--interval",
        "0.25",
        "--quiet",
        "-o",
        &out_s,
    ];
    args.extend_from_slice(extra);
    let o = oleo(&args);
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(0), "{err}");
    std::fs::read_to_string(out).expect("CSV written")
}

/// Rows of the CSV as numbers, after `skip` header rows.
fn rows(csv: &str, skip: usize) -> Vec<Vec<f64>> {
    csv.lines()
        .skip(skip)
        .map(|l| l.split(',').map(|f| f.parse::<f64>().expect(f)).collect())
        .collect()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs().max(1.0)
}

#[test]
fn display_units_convert_the_csv_values_and_keep_the_names() {
    let d = scratch("csv");
    let csv = simulate(&d.join("r.csv"), &["--display-units", "--units-row"]);
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("time,phi,p,T,Q,x,n"));
    assert_eq!(lines.next(), Some("s,deg,bar,degC,l/min,m,"));
    let rows = rows(&csv, 2);
    assert_eq!(rows.len(), 5);
    for r in &rows {
        let t = r[0];
        let want = [
            180.0 * t,          // phi = pi t rad
            2.5 + t,            // p = 2.5e5 + 1e5 t Pa
            300.0 + t - 273.15, // T = 300 + t K
            60.0 * (1.0 + t),   // Q = 1e-3 (1 + t) m3/s
            t,                  // x: no displayUnit, metres
            2.0 * t,            // n: no unit
        ];
        for (k, w) in want.iter().enumerate() {
            assert!(
                close(r[k + 1], *w),
                "t = {t}, column {}: {} vs {w}",
                k + 1,
                r[k + 1]
            );
        }
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn units_row_alone_names_the_declared_units_and_keeps_si_values() {
    let d = scratch("row");
    let csv = simulate(&d.join("r.csv"), &["--units-row"]);
    assert_eq!(csv.lines().nth(1), Some("s,rad,Pa,K,m3/s,m,"));
    let last = rows(&csv, 2).pop().expect("rows");
    assert!(close(last[0], 1.0));
    assert!(close(last[1], std::f64::consts::PI));
    assert!(close(last[2], 3.5e5));
    assert!(close(last[3], 301.0));
    assert!(close(last[4], 2e-3));
    // The CSV reader takes the second row as the units, not as data.
    let table = oleo::output::read_csv(d.join("r.csv")).expect("readable");
    assert_eq!(table.units, ["s", "rad", "Pa", "K", "m3/s", "m", ""]);
    assert_eq!(table.rows(), 5);
    // Without --units-row the file has one header row and SI values.
    let plain = simulate(&d.join("p.csv"), &[]);
    assert!(
        plain
            .lines()
            .nth(1)
            .is_some_and(|l| l.starts_with("0,0,250000,300,")),
        "{plain}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn plot_labels_and_values_are_in_display_units() {
    let d = scratch("plot");
    let fig = d.join("f.svg");
    let fig_s = fig.to_string_lossy().to_string();
    // Without --vars the plot shows only the states (x): name the signals.
    simulate(
        &d.join("r.csv"),
        &["--plot", &fig_s, "--vars", "phi,p,T,Q,x"],
    );
    let svg = std::fs::read_to_string(&fig).expect("figure");
    let texts: Vec<String> = svg
        .split("<text")
        .skip(1)
        .filter_map(|p| p.split('>').nth(1).and_then(|r| r.split('<').next()))
        .map(|t| t.trim().to_string())
        .collect();
    for label in ["phi [deg]", "p [bar]", "T [degC]", "Q [l/min]", "x [m]"] {
        assert!(
            texts.iter().any(|t| t == label),
            "no `{label}` in {texts:?}"
        );
    }
    assert!(
        !texts.iter().any(|t| t == "phi [rad]" || t == "p [Pa]"),
        "{texts:?}"
    );
    // Tick labels: phi spans 0..180 deg (not 0..pi), T 26.85..27.85 degC (not 300..301 K).
    let number = |t: &String| t.parse::<f64>().ok();
    let ticks: Vec<f64> = texts.iter().filter_map(number).collect();
    assert!(ticks.contains(&150.0), "phi ticks in deg: {ticks:?}");
    assert!(
        ticks.iter().any(|t| (27.0..=27.8).contains(t)),
        "T ticks in degC: {ticks:?}"
    );
    assert!(
        !ticks.iter().any(|t| (299.0..=302.0).contains(t)),
        "T ticks in K: {ticks:?}"
    );
    let _ = std::fs::remove_dir_all(&d);
}
