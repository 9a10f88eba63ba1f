//! `oleo bode`: frequency response and margins of one channel.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use super::{cli_error, out, read_state_space, report};

#[derive(Args)]
pub struct BodeArgs {
    /// The linearisation (JSON written by `oleo linearize`).
    lin: PathBuf,
    /// Lowest frequency [rad/s].
    #[arg(long, default_value_t = 0.1)]
    from: f64,
    /// Highest frequency [rad/s].
    #[arg(long, default_value_t = 1e4)]
    to: f64,
    /// Number of log-spaced frequencies.
    #[arg(long, default_value_t = 500)]
    points: usize,
    /// Input of the channel (needed when the model has several).
    #[arg(long)]
    input: Option<String>,
    /// Output of the channel (needed when the model has several).
    #[arg(long)]
    output: Option<String>,
    /// CSV with omega_rad_s, magnitude_db, phase_deg.
    #[arg(long, short)]
    out: PathBuf,
    /// Also plot magnitude and phase (.svg or .png).
    #[arg(long)]
    plot: Option<PathBuf>,
}

pub fn bode(args: &BodeArgs) -> ExitCode {
    use oleo::control::{bode, logspace, margins};
    let (_, ss) = match read_state_space(&args.lin) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let (input, output) = match ss.channel(args.input.as_deref(), args.output.as_deref()) {
        Ok(c) => c,
        Err(e) => return cli_error(format!("{e}"), "name the channel with --input and --output"),
    };
    let omegas = match logspace(args.from, args.to, args.points) {
        Ok(w) => w,
        Err(e) => return cli_error(format!("{e}"), "need 0 < --from < --to and --points >= 2"),
    };
    let resp = match bode(&ss, input, output, &omegas) {
        Ok(b) => b,
        Err(e) => return cli_error(format!("{e}"), "check the linearisation"),
    };
    let mut text = String::from("omega_rad_s,magnitude_db,phase_deg\n");
    for k in 0..resp.omega_rad_s.len() {
        text.push_str(&format!(
            "{},{},{}\n",
            oleo::output::format_f64(resp.omega_rad_s[k]),
            oleo::output::format_f64(resp.magnitude_db[k]),
            oleo::output::format_f64(resp.phase_deg[k])
        ));
    }
    if let Err(e) = std::fs::write(&args.out, text) {
        return cli_error(
            format!("cannot write `{}`: {e}", args.out.display()),
            "check the folder exists and is writable",
        );
    }
    match margins(&ss, input, output, &omegas) {
        Ok(m) => {
            match &m.gain_margin_db {
                Some(g) => out!(
                    "gain margin {:.3} dB at {:.4} rad/s",
                    g.margin,
                    g.omega_rad_s
                ),
                None => {
                    out!("gain margin: none (the phase never crosses -180 deg in the range)")
                }
            }
            match &m.phase_margin_deg {
                Some(p) => out!(
                    "phase margin {:.3} deg at {:.4} rad/s",
                    p.margin,
                    p.omega_rad_s
                ),
                None => out!("phase margin: none (the gain never crosses 0 dB in the range)"),
            }
        }
        Err(e) => eprintln!("warning: margins: {e}"),
    }
    if let Some(plot) = &args.plot {
        use oleo::output::{plot_panels, CurveStyle, XAxis, XyCurve, XyPanel};
        let title = format!("{} -> {}", ss.inputs[input], ss.outputs[output]);
        let curve = |name: &str, y: &[f64]| XyCurve {
            name: name.into(),
            x: resp.omega_rad_s.clone(),
            y: y.to_vec(),
            style: CurveStyle::Line,
        };
        let panels = [
            XyPanel {
                y_label: "magnitude [dB]".into(),
                curves: vec![curve("magnitude", &resp.magnitude_db)],
            },
            XyPanel {
                y_label: "phase [deg]".into(),
                curves: vec![curve("phase", &resp.phase_deg)],
            },
        ];
        let axis = XAxis {
            label: "omega [rad/s]".into(),
            log: true,
            range: None,
        };
        if let Err(e) = plot_panels(plot, &title, &axis, &panels) {
            return report(&oleo::diagnostics::SourceMap::new(), &[e.into()]);
        }
    }
    ExitCode::SUCCESS
}
