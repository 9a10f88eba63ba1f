//! `oleo spectrum` and `output::spectrum` against closed forms: sines of known frequency
//! and amplitude, sampled uniformly and written by the test.
//!
//! Tolerances (from the brief): the dominant frequency within a tenth of half a bin
//! (0.05 df), the amplitude within 1 %. The Hann window's main lobe (4 bins wide) and a
//! record of many periods keep the leakage of the negative-frequency image below that.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use oleo::output::amplitude_spectrum;

fn oleo(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_oleo"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("NO_COLOR", "1")
        .output()
        .expect("the oleo binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("spectrum")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch folder");
    d
}

/// `time` and `y = offset + sum a sin(2 pi f t + phase)` on a uniform grid.
fn signal(dt: f64, n: usize, offset: f64, sines: &[(f64, f64, f64)]) -> (Vec<f64>, Vec<f64>) {
    let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
    let y = t
        .iter()
        .map(|t| {
            offset
                + sines
                    .iter()
                    .map(|(a, f, p)| a * (2.0 * PI * f * t + p).sin())
                    .sum::<f64>()
        })
        .collect();
    (t, y)
}

fn write_csv(path: &Path, t: &[f64], y: &[f64]) {
    let mut s = String::from("time,gear.psi,other\n");
    for (t, y) in t.iter().zip(y) {
        s.push_str(&format!("{t},{y},0\n"));
    }
    std::fs::write(path, s).expect("write the test CSV");
}

#[test]
fn sine_on_a_bin_reads_its_amplitude_exactly() {
    // 1000 samples at 1 kHz: df = 1 Hz; 50 Hz is bin 50.
    let (t, y) = signal(1e-3, 1000, 0.3, &[(0.25, 50.0, 0.4)]);
    let s = amplitude_spectrum(&t, &y).unwrap();
    assert!((s.df - 1.0).abs() < 1e-12);
    assert!(
        (s.amplitude[50] - 0.25).abs() < 1e-12,
        "{}",
        s.amplitude[50]
    );
    // The Hann window's neighbours carry half of it; everything else ~0 (mean removed).
    assert!((s.amplitude[49] - 0.125).abs() < 1e-12);
    assert!(s.amplitude[0] < 1e-12 && s.amplitude[60] < 1e-12);
}

#[test]
fn off_bin_sines_give_frequency_and_amplitude() {
    // Offsets across a whole bin (the worst case for scalloping is half a bin).
    let (dt, n) = (1e-3, 2000); // df = 0.5 Hz
    let df = 1.0 / (n as f64 * dt);
    let (mut worst_f, mut worst_a) = (0.0f64, 0.0f64);
    for k in 0..=20 {
        let f = 30.0 + k as f64 * df / 20.0;
        let (t, y) = signal(dt, n, -1.0, &[(0.1745, f, 0.3)]);
        let p = amplitude_spectrum(&t, &y).unwrap().dominant().unwrap();
        worst_f = worst_f.max((p.frequency_hz - f).abs() / df);
        worst_a = worst_a.max((p.amplitude / 0.1745 - 1.0).abs());
    }
    eprintln!(
        "worst frequency error {worst_f:.4} bin, amplitude error {:.3} %",
        100.0 * worst_a
    );
    assert!(worst_f < 0.05, "frequency off by {worst_f} bins");
    assert!(worst_a < 0.01, "amplitude off by {} %", 100.0 * worst_a);
}

#[test]
fn two_sines_give_both_peaks() {
    let (dt, n) = (1e-3, 4000); // df = 0.25 Hz
    let (t, y) = signal(dt, n, 0.0, &[(1.0, 12.1, 0.0), (0.3, 47.33, 1.0)]);
    let s = amplitude_spectrum(&t, &y).unwrap();
    let peaks = s.peaks(2);
    assert_eq!(peaks.len(), 2);
    for (p, (a, f)) in peaks.iter().zip([(1.0, 12.1), (0.3, 47.33)]) {
        assert!((p.frequency_hz - f).abs() < 0.05 * s.df, "{p:?} vs {f} Hz");
        assert!(
            (p.amplitude / a - 1.0).abs() < 0.01,
            "{p:?} vs amplitude {a}"
        );
    }
}

#[test]
fn cli_prints_the_dominant_peak_and_writes_the_spectrum() {
    let d = scratch("cli");
    let csv = d.join("r.csv");
    // 0..1 s: 5 Hz (outside the window); 1..3 s: 30.71 Hz, amplitude 0.1745.
    let (t, mut y) = signal(1e-3, 3001, 0.2, &[(0.1745, 30.71, 0.0)]);
    for (t, y) in t.iter().zip(y.iter_mut()) {
        if *t < 1.0 {
            *y = 2.0 * (2.0 * PI * 5.0 * t).sin();
        }
    }
    write_csv(&csv, &t, &y);
    let out = d.join("spec.csv");
    let fig = d.join("spec.svg");
    let o = oleo(&[
        "spectrum",
        csv.to_str().unwrap(),
        "--var",
        "gear.psi",
        "--from",
        "1",
        "--to",
        "3",
        "--out",
        out.to_str().unwrap(),
        "--plot",
        fig.to_str().unwrap(),
        "--max-freq",
        "100",
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout).to_string();
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(0), "{stdout}\n{stderr}");
    // "dominant 30.710 Hz, amplitude 0.1745"
    let words: Vec<&str> = stdout.split_whitespace().collect();
    assert_eq!(words.first(), Some(&"dominant"), "{stdout}");
    let f: f64 = words[1].parse().unwrap();
    let a: f64 = words[4].parse().unwrap();
    let df = 1.0 / (2001.0 * 1e-3);
    assert!((f - 30.71).abs() < 0.05 * df, "{stdout}");
    assert!((a / 0.1745 - 1.0).abs() < 0.01, "{stdout}");
    let table = oleo::output::read_csv(&out).unwrap();
    assert_eq!(table.names, ["frequency_hz", "amplitude"]);
    let freqs = table.column("frequency_hz").unwrap();
    assert!(*freqs.last().unwrap() <= 100.0 && *freqs.last().unwrap() > 99.0);
    assert!((freqs[1] - df).abs() < 1e-9);
    assert!(std::fs::read_to_string(&fig).unwrap().contains("<svg"));
}

#[test]
fn cli_rejects_non_uniform_grids_and_unknown_columns() {
    let d = scratch("bad");
    let csv = d.join("r.csv");
    let (mut t, y) = signal(1e-2, 200, 0.0, &[(1.0, 3.0, 0.0)]);
    t[100] += 1e-5; // one sample 0.1 % of a step late
    write_csv(&csv, &t, &y);
    let out = d.join("s.csv");
    let run = |var: &str| {
        let o = oleo(&[
            "spectrum",
            csv.to_str().unwrap(),
            "--var",
            var,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(1));
        String::from_utf8_lossy(&o.stderr).to_string()
    };
    let err = run("gear.psi");
    assert!(
        err.contains("not uniform") && err.contains("row 99"),
        "{err}"
    );
    let err = run("gear.ps");
    assert!(
        err.contains("no column `gear.ps`") && err.contains("did you mean `gear.psi`"),
        "{err}"
    );
}
