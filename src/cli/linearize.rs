//! `oleo linearize`: A, B, C, D at an operating point, exported; the analysis printed.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use oleo::diagnostics::SourceMap;
use oleo::flatten::check_balance;

use super::{cli_error, flatten_model, out, report, request, warn, ModelArgs, NullSink};

#[derive(Args)]
pub struct LinearizeArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Inputs (top-level `input` variables), comma-separated (default: all of them).
    #[arg(long, value_delimiter = ',')]
    inputs: Vec<String>,
    /// Outputs (any variables), comma-separated (default: the states).
    #[arg(long, value_delimiter = ',')]
    outputs: Vec<String>,
    /// Operating point after simulating to this time: `--at t=2.5` (default: the
    /// consistent initial point).
    #[arg(long, conflicts_with = "steady")]
    at: Option<String>,
    /// Operating point: a steady state near the start values (all derivatives zero).
    #[arg(long)]
    steady: bool,
    /// json, mat or m (default: from the extension of --out, else json).
    #[arg(long)]
    format: Option<String>,
    /// Export the output-space reduction of thesis section 4.3 instead
    /// (Ã = C A C⁺, B̃ = C B, C̃ = I); warns when it changes the dynamics.
    #[arg(long)]
    reduce: bool,
    /// Output file.
    #[arg(long, short)]
    out: PathBuf,
    /// Also plot the poles (x) and transmission zeros (o) in the complex plane (.svg/.png).
    #[arg(long, value_name = "FIG")]
    pzmap: Option<PathBuf>,
}

pub fn linearize(args: &LinearizeArgs) -> ExitCode {
    use oleo::output::export::{ExportFormat, LinearModel};
    let format = match args.format.as_deref() {
        None => ExportFormat::from_path(&args.out).unwrap_or(ExportFormat::Json),
        Some("json") => ExportFormat::Json,
        Some("mat") => ExportFormat::Mat,
        Some("m") => ExportFormat::M,
        Some(other) => {
            return cli_error(format!("unknown --format `{other}`"), "use json, mat or m")
        }
    };
    let at = match &args.at {
        None => None,
        Some(text) => match text
            .strip_prefix("t=")
            .map(str::trim)
            .map(str::parse::<f64>)
        {
            Some(Ok(t)) if t.is_finite() => Some(t),
            _ => {
                return cli_error(
                    format!("`--at {text}` is not of the form t=TIME"),
                    "write e.g. --at t=2.5",
                )
            }
        },
    };
    let (lib, flat) = match flatten_model(&request!(args.model)) {
        Ok(x) => x,
        Err(code) => return code,
    };
    if let Err(errs) = check_balance(&flat) {
        return report(&lib.sources, &errs);
    }
    let mut sim = match oleo::solve::simulate::Simulation::new(&flat) {
        Ok(s) => s,
        Err(errs) => return report(&lib.sources, &errs),
    };
    let t0 = flat.experiment.start_time.unwrap_or(0.0);
    let op = match at {
        Some(t) if t > t0 => {
            let opts = oleo::solve::simulate::SimOptions::from_experiment(
                &flat.experiment,
                Some(t),
                Some(t - t0),
                None,
            );
            match sim.run(&opts, &mut NullSink) {
                Ok(stats) => {
                    warn(&lib.sources, &stats.warnings);
                    sim.last_state.clone()
                }
                Err(errs) => return report(&lib.sources, &errs),
            }
        }
        _ => match sim.initialize(t0) {
            Ok(s) => Some(s),
            Err(errs) => return report(&lib.sources, &errs),
        },
    };
    let Some(mut op) = op else {
        return cli_error("no operating point was reached", "check --at");
    };
    warn(&lib.sources, &sim.init_warnings);
    if args.steady {
        op = match oleo::linearize::steady_state(&mut sim.dae, &op) {
            Ok(s) => s,
            Err(errs) => return report(&lib.sources, &errs),
        };
    }
    let inputs: Vec<String> = if args.inputs.is_empty() {
        flat.variables
            .iter()
            .filter(|v| v.top_level_input)
            .map(|v| v.name.clone())
            .collect()
    } else {
        args.inputs.clone()
    };
    let outputs: Vec<String> = if args.outputs.is_empty() {
        sim.dae
            .y
            .iter()
            .filter(|e| e.differential)
            .map(|e| e.name.clone())
            .collect()
    } else {
        args.outputs.clone()
    };
    let lin = match oleo::linearize::linearize(&mut sim.dae, &op, &inputs, &outputs) {
        Ok(l) => l,
        Err(errs) => return report(&lib.sources, &errs),
    };
    let ss = oleo::control::StateSpace::from_rows(
        &lin.a,
        &lin.b,
        &lin.c,
        &lin.d,
        lin.states.clone(),
        lin.inputs.clone(),
        lin.outputs.clone(),
    );
    let mut lin = lin;
    if let Ok(ss) = &ss {
        print_analysis(ss);
        if args.reduce {
            match oleo::control::output_space_reduction(ss) {
                Ok(r) => {
                    for w in &r.warnings {
                        eprintln!("warning: output-space reduction: {w}");
                    }
                    let rows = |mm: &faer::Mat<f64>| {
                        (0..mm.nrows())
                            .map(|i| (0..mm.ncols()).map(|j| mm[(i, j)]).collect::<Vec<f64>>())
                            .collect::<Vec<_>>()
                    };
                    lin.states = r.system.states.clone();
                    lin.a = rows(&r.system.a);
                    lin.b = rows(&r.system.b);
                    lin.c = rows(&r.system.c);
                    lin.d = rows(&r.system.d);
                }
                Err(e) => {
                    return cli_error(
                        format!("output-space reduction: {e}"),
                        "choose outputs with --outputs",
                    )
                }
            }
        }
    }
    let model = match LinearModel::new(
        lin.model,
        lin.states,
        lin.inputs,
        lin.outputs,
        lin.a,
        lin.b,
        lin.c,
        lin.d,
        lin.operating_point,
        lin.time,
    ) {
        Ok(m) => m,
        Err(e) => return cli_error(format!("{e:?}"), "this is a bug in oleo; please report it"),
    };
    if let Err(e) = format.write(&model, &args.out) {
        return report(&lib.sources, &[e.into()]);
    }
    if let Some(fig) = &args.pzmap {
        if let Err(code) = pole_zero_map(&model, fig) {
            return code;
        }
    }
    eprintln!(
        "{}: {} states, {} inputs, {} outputs at t = {} -> {}",
        flat.name,
        model.n_states(),
        model.n_inputs(),
        model.n_outputs(),
        model.time,
        args.out.display()
    );
    ExitCode::SUCCESS
}

/// Eigenvalues (frequency, damping), controllability and observability, zeros.
fn print_analysis(ss: &oleo::control::StateSpace) {
    if let Ok(modes) = oleo::control::eigen(&ss.a) {
        out!("eigenvalues (re, im [1/s]; frequency [Hz]; damping ratio):");
        for m in &modes {
            out!(
                "  {:>14.6} {:>+14.6}i  {:>10.4} Hz  zeta {:>8.4}{}",
                m.real,
                m.imag,
                m.frequency_hz,
                m.damping_ratio,
                if m.real >= 0.0 { "  unstable" } else { "" }
            );
        }
    }
    if ss.n_inputs() > 0 {
        if let Ok(c) = oleo::control::controllability(&ss.a, &ss.b) {
            out!(
                "controllable: {} (rank deficiency {}, PBH and rank tests {})",
                if c.is_full() { "yes" } else { "no" },
                c.krylov_deficiency(),
                if c.tests_agree() { "agree" } else { "disagree" }
            );
        }
    }
    if ss.n_outputs() > 0 {
        if let Ok(o) = oleo::control::observability(&ss.a, &ss.c) {
            out!(
                "observable: {} (rank deficiency {}, PBH and rank tests {})",
                if o.is_full() { "yes" } else { "no" },
                o.krylov_deficiency(),
                if o.tests_agree() { "agree" } else { "disagree" }
            );
        }
    }
    if ss.n_inputs() == ss.n_outputs() && ss.n_inputs() > 0 {
        if let Ok(z) = oleo::control::transmission_zeros(ss) {
            let list: Vec<String> = z
                .zeros
                .iter()
                .map(|l| format!("{:.6}{:+.6}i", l.re, l.im))
                .collect();
            out!(
                "transmission zeros: {}",
                if list.is_empty() {
                    "none".into()
                } else {
                    list.join(", ")
                }
            );
        }
    }
}

/// `linearize --pzmap`: eigenvalues of A (x) and, for square systems, the transmission
/// zeros (o) in the complex plane.
fn pole_zero_map(
    model: &oleo::output::export::LinearModel,
    fig: &std::path::Path,
) -> Result<(), ExitCode> {
    use oleo::output::{plot_xy, CurveStyle, XyCurve};
    let ss = oleo::control::StateSpace::from_rows(
        &model.a,
        &model.b,
        &model.c,
        &model.d,
        model.states.clone(),
        model.inputs.clone(),
        model.outputs.clone(),
    )
    .map_err(|e| cli_error(format!("pole-zero map: {e}"), "check the linearisation"))?;
    let poles = oleo::control::eigen(&ss.a).map_err(|e| {
        eprintln!("error[E301]: pole-zero map: eigenvalues of A: {e}");
        ExitCode::from(2)
    })?;
    let (m, p) = (ss.n_inputs(), ss.n_outputs());
    let zeros = if m == p && m > 0 {
        match oleo::control::transmission_zeros(&ss) {
            Ok(z) => Some(z.zeros),
            Err(e) => {
                eprintln!("warning: pole-zero map: no zeros plotted: {e}");
                None
            }
        }
    } else {
        eprintln!(
            "note: pole-zero map: transmission zeros exist only for square systems ({m} inputs, {p} outputs); plotting the poles only"
        );
        None
    };
    let mut curves = vec![XyCurve {
        name: "poles".into(),
        x: poles.iter().map(|l| l.real).collect(),
        y: poles.iter().map(|l| l.imag).collect(),
        style: CurveStyle::Crosses,
    }];
    if let Some(z) = zeros {
        curves.push(XyCurve {
            name: if z.is_empty() {
                "zeros (none)".into()
            } else {
                "zeros".into()
            },
            x: z.iter().map(|l| l.re).collect(),
            y: z.iter().map(|l| l.im).collect(),
            style: CurveStyle::Rings,
        });
    }
    let title = if model.model.is_empty() {
        "Pole-zero map".to_string()
    } else {
        format!("Pole-zero map of {}", model.model)
    };
    plot_xy(fig, &title, "Re [1/s]", "Im [1/s]", &curves)
        .map_err(|e| report(&SourceMap::new(), &[e.into()]))
}
