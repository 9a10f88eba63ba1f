//! `oleo sweep`: a stability map over a parameter grid.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use oleo::driver;

use super::{cli_error, report, request, warn, ModelArgs};

#[derive(Args)]
pub struct SweepArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// A varied parameter: NAME=START:STOP:STEP (repeatable; the grid is their product).
    #[arg(long, required = true)]
    vary: Vec<String>,
    /// Linearise at a steady state at each point (default: the initial point).
    #[arg(long)]
    steady: bool,
    /// Results: one row per grid point.
    #[arg(long, short)]
    out: PathBuf,
    /// Plot the stability map (largest real part against the first varied parameter).
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Plot the eigenvalue loci (imaginary against real part over the sweep).
    #[arg(long)]
    loci: Option<PathBuf>,
}

pub fn sweep(args: &SweepArgs) -> ExitCode {
    use oleo::output::{plot_xy, CurveStyle, XyCurve};
    let mut axes = Vec::new();
    for v in &args.vary {
        match oleo::sweep::parse_axis(v) {
            Ok(a) => axes.push(a),
            Err(d) => return report(&oleo::diagnostics::SourceMap::new(), &[d]),
        }
    }
    let mut req = request!(args.model);
    // Units (and the other flattening warnings) once for the model, not at every point.
    if req.units != oleo::units::UnitCheck::Off {
        if let Err(code) = super::flatten_model(&req) {
            return code;
        }
        req.units = oleo::units::UnitCheck::Off;
    }
    let points = match oleo::sweep::sweep(&req, &axes, args.steady) {
        Ok(p) => p,
        Err(errs) => {
            // Flatten the first point again to render the spans of the model's files and
            // of its `--param` values (every point failed; its errors are reported).
            let first = oleo::sweep::grid(&axes)
                .into_iter()
                .next()
                .unwrap_or_default();
            let (lib, _) =
                driver::flatten_request(&oleo::sweep::point_request(&req, &axes, &first));
            return report(&lib.sources, &errs);
        }
    };
    let mut text = String::new();
    for a in &axes {
        text.push_str(&a.name);
        text.push(',');
    }
    text.push_str("max_real,stable,frequency_hz,damping_ratio,error\n");
    let num = |x: f64| {
        if x.is_nan() {
            String::new()
        } else {
            oleo::output::format_f64(x)
        }
    };
    for p in &points {
        for v in &p.values {
            text.push_str(&oleo::output::format_f64(*v));
            text.push(',');
        }
        // A failed point: NaN numbers (empty fields) and its code in `error`.
        let (stable, error) = match &p.error {
            Some(d) => (String::new(), d.code.as_str()),
            None => (u8::from(p.stable).to_string(), ""),
        };
        text.push_str(&format!(
            "{},{stable},{},{},{error}\n",
            num(p.max_real),
            num(p.frequency_hz),
            num(p.damping_ratio)
        ));
    }
    if let Err(e) = std::fs::write(&args.out, text) {
        return cli_error(
            format!("cannot write `{}`: {e}", args.out.display()),
            "check the folder exists and is writable",
        );
    }
    let name = &axes[0].name;
    if let Some(plot) = &args.plot {
        let curve = XyCurve {
            name: "largest real part".into(),
            x: points.iter().map(|p| p.values[0]).collect(),
            y: points.iter().map(|p| p.max_real).collect(),
            style: CurveStyle::LinePoints,
        };
        let zero = XyCurve {
            name: "stability boundary".into(),
            x: vec![axes[0].values[0], *axes[0].values.last().unwrap_or(&0.0)],
            y: vec![0.0, 0.0],
            style: CurveStyle::Line,
        };
        if let Err(e) = plot_xy(
            plot,
            "Stability map",
            name,
            "max Re(eigenvalue) [1/s]",
            &[curve, zero],
        ) {
            return report(&oleo::diagnostics::SourceMap::new(), &[e.into()]);
        }
    }
    if let Some(loci) = &args.loci {
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for p in &points {
            for m in &p.modes {
                x.push(m.real);
                y.push(m.imag);
            }
        }
        let curve = XyCurve {
            name: format!("eigenvalues over {name}"),
            x,
            y,
            style: CurveStyle::Points,
        };
        if let Err(e) = plot_xy(loci, "Eigenvalue loci", "Re [1/s]", "Im [rad/s]", &[curve]) {
            return report(&oleo::diagnostics::SourceMap::new(), &[e.into()]);
        }
    }
    if let Some(w) = oleo::sweep::failed_points_warning(&axes, &points) {
        let (lib, _) = driver::load(&req);
        warn(&lib.sources, &[w]);
    }
    let failed = points.iter().filter(|p| p.error.is_some()).count();
    let unstable = points
        .iter()
        .filter(|p| p.error.is_none() && !p.stable)
        .count();
    let failed = if failed > 0 {
        format!(", {failed} failed")
    } else {
        String::new()
    };
    eprintln!(
        "{} grid points, {} unstable{failed} -> {}",
        points.len(),
        unstable,
        args.out.display()
    );
    ExitCode::SUCCESS
}
