//! `oleo spectrum`: the amplitude spectrum of one column of a results CSV.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use oleo::diagnostics::SourceMap;

use super::{cli_error, out, report};

#[derive(Args)]
pub struct SpectrumArgs {
    /// A results CSV with a uniformly spaced `time` column (`oleo simulate --out`).
    csv: PathBuf,
    /// The column to analyse.
    #[arg(long)]
    var: String,
    /// Start of the window [s] (default: the first row).
    #[arg(long, allow_hyphen_values = true)]
    from: Option<f64>,
    /// End of the window [s] (default: the last row).
    #[arg(long, allow_hyphen_values = true)]
    to: Option<f64>,
    /// Spectrum CSV: frequency_hz, amplitude.
    #[arg(long, short)]
    out: PathBuf,
    /// Also plot the spectrum (.svg or .png).
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Write and search only frequencies up to this [Hz].
    #[arg(long = "max-freq", value_name = "HZ")]
    max_freq: Option<f64>,
}

/// `oleo spectrum`: the amplitude spectrum of one column over a time window.
pub fn spectrum(args: &SpectrumArgs) -> ExitCode {
    use oleo::output::{amplitude_spectrum, format_f64, read_csv, spectrum::window_range};
    let no_sources = SourceMap::new();
    let table = match read_csv(&args.csv) {
        Ok(t) => t,
        Err(e) => return report(&no_sources, &[e.into()]),
    };
    let columns = || table.names.join(", ");
    let Some(time) = table.time() else {
        return cli_error(
            format!("`{}` has no `time` column", args.csv.display()),
            &format!(
                "a results CSV from `oleo simulate` starts with `time`; columns: {}",
                columns()
            ),
        );
    };
    let Some(values) = table.column(&args.var) else {
        let guess = oleo::library::closest(&args.var, table.names.iter().cloned());
        let help = match guess {
            Some(g) => format!("did you mean `{g}`? columns: {}", columns()),
            None => format!("columns: {}", columns()),
        };
        return cli_error(
            format!("`{}` has no column `{}`", args.csv.display(), args.var),
            &help,
        );
    };
    if let (Some(a), Some(b)) = (args.from, args.to) {
        if a.is_nan() || b.is_nan() || a >= b {
            return cli_error(
                format!("the window --from {a} --to {b} is empty"),
                "give --from smaller than --to",
            );
        }
    }
    let rows = window_range(time, args.from, args.to);
    let (t, v) = (&time[rows.clone()], &values[rows]);
    let mut spec = match amplitude_spectrum(t, v) {
        Ok(s) => s,
        Err(e) => {
            return cli_error(
                format!("`{}`, column `{}`: {e}", args.csv.display(), args.var),
                "simulate with a fixed --interval (rows at events break the grid) and choose a window with --from/--to",
            )
        }
    };
    if let Some(f) = args.max_freq {
        if f.is_nan() || f <= 0.0 {
            return cli_error(
                format!("--max-freq {f} is not positive"),
                "give a frequency in Hz",
            );
        }
        spec.truncate(f);
    }
    let mut text = String::from("frequency_hz,amplitude\n");
    for (f, a) in spec.frequency_hz.iter().zip(&spec.amplitude) {
        text.push_str(&format!("{},{}\n", format_f64(*f), format_f64(*a)));
    }
    if let Err(e) = std::fs::write(&args.out, text) {
        return cli_error(
            format!("cannot write `{}`: {e}", args.out.display()),
            "check the folder exists and is writable",
        );
    }
    eprintln!(
        "{} samples from t = {} to {} s, bin spacing {} Hz -> {}",
        t.len(),
        t[0],
        t[t.len() - 1],
        format_f64(spec.df),
        args.out.display()
    );
    match spec.dominant() {
        Some(p) => {
            // Enough decimals to show a hundredth of a bin.
            let digits = (-(spec.df / 100.0).log10()).ceil().clamp(2.0, 9.0) as usize;
            let amp = if p.amplitude != 0.0 && p.amplitude.abs() < 1e-3 {
                format!("{:.4e}", p.amplitude)
            } else {
                format!("{:.4}", p.amplitude)
            };
            out!("dominant {:.digits$} Hz, amplitude {amp}", p.frequency_hz);
        }
        None => out!("dominant: none (the signal is constant over the window)"),
    }
    if let Some(fig) = &args.plot {
        use oleo::output::{plot_xy, CurveStyle, XyCurve};
        let curve = XyCurve {
            name: args.var.clone(),
            x: spec.frequency_hz.clone(),
            y: spec.amplitude.clone(),
            style: CurveStyle::Line,
        };
        let title = format!("Amplitude spectrum of {}", args.var);
        if let Err(e) = plot_xy(fig, &title, "frequency [Hz]", "amplitude", &[curve]) {
            return report(&no_sources, &[e.into()]);
        }
    }
    ExitCode::SUCCESS
}
