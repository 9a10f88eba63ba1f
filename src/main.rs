//! The `oleo` command line: a thin layer over the library. It parses arguments, runs a
//! pipeline stage, and is the only place that renders diagnostics (with miette).

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use miette::{
    GraphicalReportHandler, GraphicalTheme, LabeledSpan, MietteDiagnostic, NamedSource, Report,
};

use oleo::diagnostics::{Diagnostic, SourceMap};

/// Print a line to stdout; a closed pipe (`oleo check m.mo | head -1`) is not an error.
macro_rules! out {
    ($($t:tt)*) => {{
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}
use oleo::driver::{self, ModelRequest};
use oleo::flatten::check_balance;

#[derive(Parser)]
#[command(
    name = "oleo",
    version,
    about = "Equation-based modelling of landing-gear dynamics (a Modelica subset)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Parse and flatten a model, and check that it has as many equations as unknowns.
    Check(CheckArgs),
    /// Print the flat model (dotted names, scalar equations) as Modelica-like text.
    Flatten {
        #[command(flatten)]
        model: ModelArgs,
        /// Write to this file instead of standard output.
        #[arg(long, short)]
        out: Option<PathBuf>,
    },
    /// Simulate a model with IDA and write the results as CSV (streamed as it runs).
    Simulate(SimulateArgs),
    /// Linearise at an operating point and export A, B, C, D (JSON, MAT v5 or .m).
    Linearize(LinearizeArgs),
    /// Stability map: linearise over a parameter grid; max real part, stability and the
    /// least stable mode's frequency at each point.
    Sweep(SweepArgs),
    /// LQR state feedback u = -K x from a linearisation (JSON from `oleo linearize`).
    Lqr(LqrArgs),
    /// Frequency response (magnitude, phase) and stability margins of a linearisation.
    Bode(BodeArgs),
    /// Overlay curves from CSV files (results, bode, sweep, spectrum) on stacked panels.
    Plot(PlotArgs),
    /// Amplitude spectrum (Hann window) of one column of a results CSV, and its peak.
    Spectrum(SpectrumArgs),
}

#[derive(Args)]
struct PlotArgs {
    /// Curves: FILE:COLUMN[*FACTOR][=LABEL][@PANEL]. FACTOR scales y (`*57.2958` for rad to
    /// deg); LABEL is the legend text (default FILE-stem:COLUMN); PANEL counts from 1 at
    /// the top (default 1). Each curve uses its own file's x column.
    #[arg(required = true, value_name = "SPEC")]
    specs: Vec<String>,
    /// The figure (.svg or .png).
    #[arg(long, short)]
    out: PathBuf,
    /// Title above the panels.
    #[arg(long)]
    title: Option<String>,
    /// The x column of every file (default: each file's first column).
    #[arg(long, value_name = "COLUMN")]
    x: Option<String>,
    /// Label of the x axis (default: the x column's name), under the bottom panel.
    #[arg(long)]
    xlabel: Option<String>,
    /// Label of a panel's y axis (repeatable: one per panel, from the top).
    #[arg(long)]
    ylabel: Vec<String>,
    /// log10 x axis (points at x <= 0 are left out).
    #[arg(long)]
    logx: bool,
    /// Show only A <= x <= B.
    #[arg(long, value_name = "A:B", allow_hyphen_values = true)]
    xlim: Option<String>,
}

#[derive(Args)]
struct SpectrumArgs {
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

#[derive(Args)]
struct LqrArgs {
    /// The linearisation (JSON written by `oleo linearize`).
    lin: PathBuf,
    /// Q = q I.
    #[arg(long, requires = "r", conflicts_with_all = ["bryson_x", "bryson_u"])]
    q: Option<f64>,
    /// R = r I.
    #[arg(long, requires = "q")]
    r: Option<f64>,
    /// Bryson's rule for states: NAME=MAX,... (Q_ii = 1/MAX^2; unnamed states weigh 0).
    #[arg(long = "bryson-x", value_delimiter = ',')]
    bryson_x: Vec<String>,
    /// Bryson's rule for inputs: NAME=MAX,... (R_jj = 1/MAX^2; unnamed inputs weigh 1).
    #[arg(long = "bryson-u", value_delimiter = ',')]
    bryson_u: Vec<String>,
    /// Output JSON with K, P and the closed-loop eigenvalues.
    #[arg(long, short)]
    out: PathBuf,
    /// Also write K as a parameter file for `--params`: `NAME = [k11, k12; k21, ...]`.
    #[arg(long = "param-file", value_name = "FILE")]
    param_file: Option<PathBuf>,
    /// The parameter K is written to in --param-file (e.g. `lqr.K` for a
    /// StateFeedback component `lqr`).
    #[arg(long = "param-name", value_name = "NAME", default_value = "K")]
    param_name: String,
}

#[derive(Args)]
struct BodeArgs {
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

#[derive(Args)]
struct SweepArgs {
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

#[derive(Args)]
struct LinearizeArgs {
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

#[derive(Args)]
struct CheckArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Print the wall time of each phase, the sizes and the peak memory to stderr.
    #[arg(long)]
    timings: bool,
}

#[derive(Args)]
struct SimulateArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Results file (CSV: `time,<name>,...`, one row per output instant).
    #[arg(long, short)]
    out: PathBuf,
    /// Stop time [s] (default: the model's experiment annotation, else 1).
    #[arg(long)]
    stop: Option<f64>,
    /// Output interval [s] (default: experiment annotation, else (stop - start)/500).
    #[arg(long)]
    interval: Option<f64>,
    /// Relative tolerance (default: experiment annotation, else 1e-6).
    #[arg(long)]
    tolerance: Option<f64>,
    /// Variables to write: names or glob patterns, comma-separated (`gear.*,x[1]`).
    #[arg(long, value_delimiter = ',')]
    vars: Vec<String>,
    /// Also plot the written variables (by extension: .svg or .png).
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Linear solver: dense, sparse (KLU) or auto.
    #[arg(long, default_value = "auto")]
    solver: String,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Print the wall time of each phase, the sizes and the peak memory to stderr.
    #[arg(long)]
    timings: bool,
}

#[derive(Args)]
struct ModelArgs {
    /// The model file (`.mo`), or a package's `package.mo`.
    file: PathBuf,
    /// Qualified name of the model (default: the file's only or last model).
    #[arg(long)]
    model: Option<String>,
    /// Extra library folder (repeatable), searched before OLEO_PATH and the bundled components.
    #[arg(long = "lib", value_name = "DIR")]
    libs: Vec<PathBuf>,
    /// Override a parameter: NAME=VALUE (repeatable; dotted names reach into components).
    #[arg(long = "param", value_name = "NAME=VALUE")]
    params: Vec<String>,
    /// Read overrides from a file (repeatable): one NAME=VALUE a line as --param takes it;
    /// blank lines and lines starting with `#` or `//` are skipped; --param wins.
    #[arg(long = "params", value_name = "FILE")]
    param_files: Vec<PathBuf>,
}

impl ModelArgs {
    /// The request, with the `--params` files' lines before the `--param` values (the
    /// flattener applies overrides in order, so the command line wins).
    fn request(&self) -> Result<ModelRequest, ExitCode> {
        let mut params = Vec::new();
        for f in &self.param_files {
            params.extend(read_param_file(f)?);
        }
        params.extend(self.params.iter().cloned());
        Ok(ModelRequest {
            file: self.file.clone(),
            model: self.model.clone(),
            libs: self.libs.clone(),
            params,
            ignore_env: false,
        })
    }
}

/// The `NAME=VALUE` lines of a `--params` file. Each is checked here so that an error
/// names `FILE:LINE` and the line, not a `--param` the user never typed.
fn read_param_file(path: &std::path::Path) -> Result<Vec<String>, ExitCode> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        cli_error(
            format!("cannot read the parameter file `{}`: {e}", path.display()),
            "check the path given to --params",
        )
    })?;
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.is_empty() || t.starts_with('#') || t.starts_with("//") {
            continue;
        }
        let at = format!("{}:{}", path.display(), k + 1);
        let Some((name, value)) = t.split_once('=') else {
            return Err(cli_error(
                format!("{at}: `{t}` is not of the form NAME=VALUE"),
                "write one override a line, e.g. `gear.c = -1e5`",
            ));
        };
        if !is_dotted_name(name.trim()) {
            return Err(cli_error(
                format!("{at}: `{}` is not a parameter name", name.trim()),
                "use a dotted name such as `gear.c` or `lqr.K`",
            ));
        }
        let mut sources = SourceMap::new();
        let file = sources.add(at.clone(), value.to_string());
        if let Err(mut errs) = oleo::syntax::parse_expression(file, value) {
            for d in &mut errs {
                d.message = format!(
                    "{at}: the value of `{}` is not a valid expression: {}",
                    name.trim(),
                    d.message
                );
            }
            return Err(report(&sources, &errs));
        }
        out.push(t.to_string());
    }
    Ok(out)
}

/// `a.b_2.c`: dot-separated identifiers (what `--param` accepts as a name).
fn is_dotted_name(name: &str) -> bool {
    !name.is_empty()
        && name.split('.').all(|s| {
            !s.is_empty()
                && s.chars().all(|c| c.is_alphanumeric() || c == '_')
                && !s.starts_with(|c: char| c.is_ascii_digit())
        })
}

/// The request of a model command, or the exit code of a bad `--params` file.
macro_rules! request {
    ($args:expr) => {
        match $args.request() {
            Ok(r) => r,
            Err(code) => return code,
        }
    };
}

fn main() -> ExitCode {
    // Deeply nested models recurse deeply; run on a thread with a large stack.
    let worker = std::thread::Builder::new().stack_size(1 << 30).spawn(run);
    match worker.map(|h| h.join()) {
        Ok(Ok(code)) => code,
        _ => {
            eprintln!("error: oleo stopped unexpectedly (internal error); please report this with the model that caused it");
            ExitCode::from(1)
        }
    }
}

fn run() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 1 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match cli.command {
        Command::Check(args) => check(&args),
        Command::Flatten { model, out } => flatten(&model, out),
        Command::Simulate(args) => simulate(&args),
        Command::Linearize(args) => linearize(&args),
        Command::Sweep(args) => sweep(&args),
        Command::Lqr(args) => lqr(&args),
        Command::Bode(args) => bode(&args),
        Command::Plot(args) => plot(&args),
        Command::Spectrum(args) => spectrum(&args),
    }
}

fn check(cargs: &CheckArgs) -> ExitCode {
    let args = &cargs.model;
    let started = std::time::Instant::now();
    if cargs.timings {
        oleo::timing::enable();
    }
    let (lib, flat) = driver::flatten_request(&request!(args));
    let flat = match flat {
        Ok(f) => f,
        Err(errs) => return report(&lib.sources, &errs),
    };
    let t_balance = std::time::Instant::now();
    let b = match check_balance(&flat) {
        Ok(b) => b,
        Err(errs) => return report(&lib.sources, &errs),
    };
    oleo::timing::record("balance", t_balance);
    let params = flat
        .variables
        .iter()
        .filter(|v| matches!(v.variability, oleo::flat::Variability::Parameter))
        .count();
    out!(
        "{}: {} equations, {} unknowns ({} differentiated), {} parameters — balanced",
        flat.name,
        b.equations,
        b.unknowns,
        b.differentiated,
        params
    );
    // Structural analysis as the simulator does it: index, states, algebraic loops.
    match oleo::solve::dae::Dae::build(&flat) {
        Ok(dae) => {
            let t_blt = std::time::Instant::now();
            let r = dae.report();
            oleo::timing::record("blt", t_blt);
            if cargs.timings {
                print_timings(
                    started,
                    &[
                        ("equations", b.equations),
                        ("unknowns", dae.y.len()),
                        ("states", r.states.len()),
                    ],
                );
            }
            let shown: Vec<&str> = r.states.iter().take(12).map(String::as_str).collect();
            let more = if r.states.len() > 12 { ", ..." } else { "" };
            out!(
                "index {}; {} states ({}{more}); {} BLT blocks, algebraic loops: {}",
                r.index,
                r.states.len(),
                shown.join(", "),
                r.blocks,
                if r.loops.is_empty() {
                    "none".to_string()
                } else {
                    format!("{:?}", r.loops)
                }
            );
            ExitCode::SUCCESS
        }
        Err(errs) => report(&lib.sources, &errs),
    }
}

fn flatten(args: &ModelArgs, out: Option<PathBuf>) -> ExitCode {
    let (lib, flat) = driver::flatten_request(&request!(args));
    let flat = match flat {
        Ok(f) => f,
        Err(errs) => return report(&lib.sources, &errs),
    };
    let text = flat.to_string();
    let written = match &out {
        Some(path) => std::fs::write(path, &text)
            .map_err(|e| format!("cannot write `{}`: {e}", path.display())),
        None => std::io::stdout()
            .write_all(text.as_bytes())
            .map_err(|e| format!("cannot write output: {e}")),
    };
    if let Err(msg) = written {
        eprintln!("error[E902]: {msg}");
        return ExitCode::from(1);
    }
    if let Err(errs) = check_balance(&flat) {
        // The flat text is still useful for finding the imbalance: warn, don't fail.
        for e in &errs {
            eprintln!("warning: {}", e.message);
        }
    }
    ExitCode::SUCCESS
}

/// Streams selected columns to the CSV writer and keeps them for the plot.
struct CsvSink {
    path: PathBuf,
    writer: Option<oleo::output::CsvWriter>,
    patterns: Vec<String>,
    selected: Vec<usize>,
    names: Vec<String>,
    keep: bool,
    time: Vec<f64>,
    columns: Vec<Vec<f64>>,
    progress: Option<oleo::output::Progress>,
    row: Vec<f64>,
}

impl oleo::solve::simulate::Sink for CsvSink {
    fn header(&mut self, names: &[String]) -> Result<(), Diagnostic> {
        self.selected = if self.patterns.is_empty() {
            (0..names.len()).collect()
        } else {
            oleo::output::select_vars(names, &self.patterns)?
        };
        self.names = self.selected.iter().map(|i| names[*i].clone()).collect();
        self.writer = Some(oleo::output::CsvWriter::create(&self.path, &self.names)?);
        self.columns = vec![Vec::new(); self.names.len()];
        Ok(())
    }

    fn row(&mut self, t: f64, values: &[f64]) -> Result<(), Diagnostic> {
        self.row.clear();
        self.row.extend(self.selected.iter().map(|i| values[*i]));
        if let Some(w) = &mut self.writer {
            w.write_row(t, &self.row)?;
        }
        if self.keep {
            self.time.push(t);
            for (c, v) in self.columns.iter_mut().zip(&self.row) {
                c.push(*v);
            }
        }
        Ok(())
    }

    fn progress(&mut self, t: f64) {
        if let Some(p) = &self.progress {
            p.set_time(t);
        }
    }
}

fn simulate(args: &SimulateArgs) -> ExitCode {
    let started = std::time::Instant::now();
    if args.timings {
        oleo::timing::enable();
    }
    let (lib, flat) = driver::flatten_request(&request!(args.model));
    let flat = match flat {
        Ok(f) => f,
        Err(errs) => return report(&lib.sources, &errs),
    };
    if let Err(errs) = check_balance(&flat) {
        return report(&lib.sources, &errs);
    }
    let solver = match args.solver.as_str() {
        "dense" => oleo::solve::ida::LinearSolver::Dense,
        "sparse" => oleo::solve::ida::LinearSolver::Sparse,
        "auto" => oleo::solve::ida::LinearSolver::Auto,
        other => {
            eprintln!("error[E901]: unknown --solver `{other}`; use dense, sparse or auto");
            return ExitCode::from(1);
        }
    };
    let mut opts = oleo::solve::simulate::SimOptions::from_experiment(
        &flat.experiment,
        args.stop,
        args.interval,
        args.tolerance,
    );
    opts.linear_solver = solver;
    let mut sim = match oleo::solve::simulate::Simulation::new(&flat) {
        Ok(s) => s,
        Err(errs) => return report(&lib.sources, &errs),
    };
    let progress = oleo::output::Progress::new(opts.start, opts.stop, args.quiet);
    let mut sink = CsvSink {
        path: args.out.clone(),
        writer: None,
        patterns: args.vars.clone(),
        selected: Vec::new(),
        names: Vec::new(),
        keep: args.plot.is_some(),
        time: Vec::new(),
        columns: Vec::new(),
        progress: Some(progress),
        row: Vec::new(),
    };
    let result = sim.run(&opts, &mut sink);
    if let Some(p) = &sink.progress {
        p.finish();
    }
    let rows = sink.writer.take().map(|w| w.finish());
    let stats = match result {
        Ok(s) => s,
        Err(errs) => {
            let code = report(&lib.sources, &errs);
            if let Some(Ok(n)) = rows {
                eprintln!(
                    "note: {n} rows up to the failure were written to {}",
                    args.out.display()
                );
            }
            return code;
        }
    };
    if let Some(Err(e)) = rows {
        return report(&lib.sources, &[e.into()]);
    }
    for w in &stats.warnings {
        eprintln!("warning: {w}");
    }
    if let Some(plot) = &args.plot {
        let units: Vec<Option<String>> = sink
            .names
            .iter()
            .map(|n| flat.var_id(n).and_then(|v| flat.variables[v].unit.clone()))
            .collect();
        let series: Vec<(String, Vec<f64>, Option<String>)> = sink
            .names
            .iter()
            .cloned()
            .zip(sink.columns.iter().cloned())
            .zip(units)
            .map(|((n, c), u)| (n, c, u))
            .take(16)
            .collect();
        if let Err(e) = oleo::output::plot_time_series(plot, &flat.name, &sink.time, &series) {
            return report(&lib.sources, &[e.into()]);
        }
    }
    if args.timings {
        let equations = check_balance(&flat).map(|b| b.equations).unwrap_or(0);
        print_timings(
            started,
            &[
                ("equations", equations),
                ("unknowns", stats.unknowns),
                ("states", stats.states),
                ("steps", stats.steps.max(0) as usize),
                ("residual_evals", stats.residual_evals.max(0) as usize),
                ("jacobian_evals", stats.jacobian_evals.max(0) as usize),
            ],
        );
    }
    if !args.quiet {
        eprintln!(
            "{}: {} rows to {} ({} unknowns, {} states, index {}, {} steps, {} events)",
            flat.name,
            stats.rows,
            args.out.display(),
            stats.unknowns,
            stats.states,
            stats.index,
            stats.steps,
            stats.events
        );
    }
    ExitCode::SUCCESS
}

/// `--timings`: one `timing PHASE SECONDS s` line per recorded phase, then the sizes
/// (`timing NAME COUNT`) and the peak resident memory (`timing peak_rss KB kB`, Linux).
fn print_timings(started: std::time::Instant, counts: &[(&str, usize)]) {
    for (phase, secs) in oleo::timing::take() {
        eprintln!("timing {phase} {secs:.6} s");
    }
    eprintln!("timing total {:.6} s", started.elapsed().as_secs_f64());
    for (name, n) in counts {
        eprintln!("timing {name} {n}");
    }
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let hwm = status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok());
    if let Some(kb) = hwm {
        eprintln!("timing peak_rss {kb} kB");
    }
}

/// No rows kept: for simulating to an operating point.
struct NullSink;

impl oleo::solve::simulate::Sink for NullSink {
    fn header(&mut self, _: &[String]) -> Result<(), Diagnostic> {
        Ok(())
    }
    fn row(&mut self, _: f64, _: &[f64]) -> Result<(), Diagnostic> {
        Ok(())
    }
}

fn cli_error(msg: impl Into<String>, help: &str) -> ExitCode {
    let d = Diagnostic::new(oleo::diagnostics::Code::Cli, msg).with_help(help);
    report(&oleo::diagnostics::SourceMap::new(), &[d])
}

fn linearize(args: &LinearizeArgs) -> ExitCode {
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
    let (lib, flat) = driver::flatten_request(&request!(args.model));
    let flat = match flat {
        Ok(f) => f,
        Err(errs) => return report(&lib.sources, &errs),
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
                Ok(_) => sim.last_state.clone(),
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

fn sweep(args: &SweepArgs) -> ExitCode {
    use oleo::output::{plot_xy, CurveStyle, XyCurve};
    let mut axes = Vec::new();
    for v in &args.vary {
        match oleo::sweep::parse_axis(v) {
            Ok(a) => axes.push(a),
            Err(d) => return report(&oleo::diagnostics::SourceMap::new(), &[d]),
        }
    }
    let req = request!(args.model);
    let points = match oleo::sweep::sweep(&req, &axes, args.steady) {
        Ok(p) => p,
        Err(errs) => {
            // Re-load to render the spans of the model's own files.
            let (lib, _) = driver::load(&req);
            return report(&lib.sources, &errs);
        }
    };
    let mut text = String::new();
    for a in &axes {
        text.push_str(&a.name);
        text.push(',');
    }
    text.push_str("max_real,stable,frequency_hz,damping_ratio\n");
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
        text.push_str(&format!(
            "{},{},{},{}\n",
            num(p.max_real),
            u8::from(p.stable),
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
    let unstable = points.iter().filter(|p| !p.stable).count();
    eprintln!(
        "{} grid points, {} unstable -> {}",
        points.len(),
        unstable,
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

/// Read a linearisation JSON into a named state-space system.
fn read_state_space(
    path: &std::path::Path,
) -> Result<(oleo::output::export::LinearModel, oleo::control::StateSpace), ExitCode> {
    let lin = oleo::output::export::read_json(path)
        .map_err(|e| report(&oleo::diagnostics::SourceMap::new(), &[e.into()]))?;
    let ss = oleo::control::StateSpace::from_rows(
        &lin.a,
        &lin.b,
        &lin.c,
        &lin.d,
        lin.states.clone(),
        lin.inputs.clone(),
        lin.outputs.clone(),
    )
    .map_err(|e| {
        cli_error(
            format!("`{}`: {e}", path.display()),
            "write the file with `oleo linearize`",
        )
    })?;
    Ok((lin, ss))
}

fn matrix_json(m: &faer::Mat<f64>) -> serde_json::Value {
    serde_json::Value::Array(
        (0..m.nrows())
            .map(|i| {
                serde_json::Value::Array(
                    (0..m.ncols())
                        .map(|j| serde_json::json!(m[(i, j)]))
                        .collect(),
                )
            })
            .collect(),
    )
}

fn name_values(list: &[String], flag: &str) -> Result<Vec<(String, f64)>, ExitCode> {
    list.iter()
        .map(|item| {
            match item
                .split_once('=')
                .map(|(n, v)| (n.trim(), v.trim().parse::<f64>()))
            {
                Some((n, Ok(v))) if !n.is_empty() => Ok((n.to_string(), v)),
                _ => Err(cli_error(
                    format!("`{flag} {item}` is not NAME=MAX"),
                    "write e.g. --bryson-x psi=0.1,omega=5",
                )),
            }
        })
        .collect()
}

fn lqr(args: &LqrArgs) -> ExitCode {
    use oleo::control::{lqr_for, Weights};
    let (lin, ss) = match read_state_space(&args.lin) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let weights = match (args.q, args.r) {
        (Some(q), Some(r)) => Weights::Scalar { q, r },
        _ if !args.bryson_x.is_empty() || !args.bryson_u.is_empty() => {
            let x_max = match name_values(&args.bryson_x, "--bryson-x") {
                Ok(v) => v,
                Err(c) => return c,
            };
            let u_max = match name_values(&args.bryson_u, "--bryson-u") {
                Ok(v) => v,
                Err(c) => return c,
            };
            Weights::Bryson { x_max, u_max }
        }
        _ => {
            return cli_error(
                "choose the weights: --q Q --r R, or Bryson's rule with --bryson-x/--bryson-u",
                "e.g. --q 1000 --r 1",
            )
        }
    };
    let sol = match lqr_for(&ss, &weights) {
        Ok(s) => s,
        Err(e) => {
            let code = if e.is_user_error() { 1 } else { 2 };
            eprintln!(
                "error[{}]: LQR: {e}",
                if code == 1 { "E901" } else { "E301" }
            );
            return ExitCode::from(code);
        }
    };
    let eig: Vec<serde_json::Value> = sol
        .closed_loop_eigenvalues
        .iter()
        .map(|l| serde_json::json!({"re": l.re, "im": l.im}))
        .collect();
    let doc = serde_json::json!({
        "model": lin.model,
        "states": lin.states,
        "inputs": lin.inputs,
        "K": matrix_json(&sol.k),
        "P": matrix_json(&sol.p),
        "Q": matrix_json(&sol.q),
        "R": matrix_json(&sol.r),
        "closed_loop_eigenvalues": eig,
        "riccati_residual": sol.scaled_residual,
    });
    let text = match serde_json::to_string_pretty(&doc) {
        Ok(t) => t,
        Err(e) => {
            return cli_error(
                format!("cannot format the result: {e}"),
                "a weight or the model may be non-finite",
            )
        }
    };
    if let Err(e) = std::fs::write(&args.out, text) {
        return cli_error(
            format!("cannot write `{}`: {e}", args.out.display()),
            "check the folder exists and is writable",
        );
    }
    if let Some(file) = &args.param_file {
        if let Err(code) = write_gain_file(file, &args.param_name, &sol.k, &lin) {
            return code;
        }
    }
    let worst = sol
        .closed_loop_eigenvalues
        .iter()
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max);
    eprintln!(
        "K ({}x{}) -> {}; closed loop max Re = {worst:.4} 1/s; Riccati residual {:.1e}",
        sol.k.nrows(),
        sol.k.ncols(),
        args.out.display(),
        sol.scaled_residual
    );
    ExitCode::SUCCESS
}

fn bode(args: &BodeArgs) -> ExitCode {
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
        use oleo::output::{plot_xy, CurveStyle, XyCurve};
        let stem = plot
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_default();
        let ext = plot
            .extension()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| "svg".into());
        let lw: Vec<f64> = resp.omega_rad_s.iter().map(|w| w.log10()).collect();
        let title = format!("{} -> {}", ss.inputs[input], ss.outputs[output]);
        let mag = XyCurve {
            name: "magnitude".into(),
            x: lw.clone(),
            y: resp.magnitude_db.clone(),
            style: CurveStyle::Line,
        };
        let ph = XyCurve {
            name: "phase".into(),
            x: lw,
            y: resp.phase_deg.clone(),
            style: CurveStyle::Line,
        };
        let phase_path = plot.with_file_name(format!("{stem}_phase.{ext}"));
        for (path, curve, label) in [
            (plot.clone(), mag, "magnitude [dB]"),
            (phase_path, ph, "phase [deg]"),
        ] {
            if let Err(e) = plot_xy(&path, &title, "log10(omega [rad/s])", label, &[curve]) {
                return report(&oleo::diagnostics::SourceMap::new(), &[e.into()]);
            }
        }
    }
    ExitCode::SUCCESS
}

/// Render diagnostics to stderr and return the exit code they call for.
fn report(sources: &SourceMap, errs: &[Diagnostic]) -> ExitCode {
    let handler = GraphicalReportHandler::new_themed(
        if std::env::var_os("NO_COLOR").is_some() || !is_tty() {
            GraphicalTheme::unicode_nocolor()
        } else {
            GraphicalTheme::unicode()
        },
    );
    let mut numerical = false;
    for d in errs {
        numerical |= d.is_numerical();
        let mut text = String::new();
        let rendered = render_one(sources, d);
        if handler.render_report(&mut text, rendered.as_ref()).is_err() {
            text = d.render_plain(sources);
        }
        eprintln!("{text}");
    }
    if errs.len() > 1 {
        eprintln!("{} errors", errs.len());
    }
    ExitCode::from(if numerical { 2 } else { 1 })
}

fn is_tty() -> bool {
    use std::io::IsTerminal;
    std::io::stderr().is_terminal()
}

/// A miette report for one diagnostic, with its source file and labels.
fn render_one(sources: &SourceMap, d: &Diagnostic) -> Report {
    let mut md = MietteDiagnostic::new(d.message.clone()).with_code(d.code.as_str());
    let mut help = d.help.clone().unwrap_or_default();
    for n in &d.notes {
        if !help.is_empty() {
            help.push('\n');
        }
        help.push_str(&format!("note: {n}"));
    }
    let Some(span) = d.span else {
        if !help.is_empty() {
            md = md.with_help(help);
        }
        return Report::new(md);
    };
    let Some(file) = sources.get(span.file) else {
        return Report::new(md);
    };
    let location = sources.location(span);
    let mut labels = vec![LabeledSpan::new_primary_with_span(
        Some(d.label.clone().unwrap_or_else(|| location.clone())),
        (span.start as usize, span.len().max(1)),
    )];
    for s in &d.secondary {
        if s.span.file == span.file {
            labels.push(LabeledSpan::new_with_span(
                Some(s.message.clone()),
                (s.span.start as usize, s.span.len().max(1)),
            ));
        } else {
            if !help.is_empty() {
                help.push('\n');
            }
            help.push_str(&format!("{}: {}", sources.location(s.span), s.message));
        }
    }
    md = md.with_labels(labels);
    if !help.is_empty() {
        md = md.with_help(help);
    }
    Report::new(md).with_source_code(NamedSource::new(
        file.path.display().to_string(),
        file.text.to_string(),
    ))
}

/// `oleo plot`: curves from CSV files on stacked panels.
fn plot(args: &PlotArgs) -> ExitCode {
    use oleo::output::{
        overlay_panels, parse_limits, plot_panels, CurveSpec, OverlayRequest, XAxis,
    };
    let no_sources = SourceMap::new();
    let specs: Result<Vec<CurveSpec>, Diagnostic> =
        args.specs.iter().map(|s| CurveSpec::parse(s)).collect();
    let specs = match specs {
        Ok(s) => s,
        Err(d) => return report(&no_sources, &[d]),
    };
    let range = match args.xlim.as_deref().map(parse_limits).transpose() {
        Ok(r) => r,
        Err(d) => return report(&no_sources, &[d]),
    };
    if args.logx && range.is_some_and(|(lo, _)| lo <= 0.0) {
        return cli_error(
            format!(
                "`--xlim {}`: a log axis needs positive limits",
                args.xlim.as_deref().unwrap_or_default()
            ),
            "give e.g. --xlim 0.1:100 with --logx",
        );
    }
    let req = OverlayRequest {
        specs,
        x: args.x.clone(),
        y_labels: args.ylabel.clone(),
    };
    let (panels, x_column) = match overlay_panels(&req) {
        Ok(p) => p,
        Err(d) => return report(&no_sources, &[d]),
    };
    if args.logx
        && panels
            .iter()
            .flat_map(|p| &p.curves)
            .any(|c| c.x.iter().any(|x| *x <= 0.0))
    {
        eprintln!("warning: --logx leaves out the points at x <= 0");
    }
    let axis = XAxis {
        label: args.xlabel.clone().unwrap_or(x_column),
        log: args.logx,
        range,
    };
    let title = args.title.clone().unwrap_or_default();
    if let Err(e) = plot_panels(&args.out, &title, &axis, &panels) {
        return report(&no_sources, &[e.into()]);
    }
    let curves: usize = panels.iter().map(|p| p.curves.len()).sum();
    eprintln!(
        "{curves} curve(s) on {} panel(s) -> {}",
        panels.len(),
        args.out.display()
    );
    ExitCode::SUCCESS
}

/// `oleo spectrum`: the amplitude spectrum of one column over a time window.
fn spectrum(args: &SpectrumArgs) -> ExitCode {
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

/// `lqr --param-file`: K as one `NAME = [k11, k12; k21, ...]` line (Modelica matrix,
/// shortest round-trip numbers) after a comment naming the column order.
fn write_gain_file(
    file: &std::path::Path,
    name: &str,
    k: &faer::Mat<f64>,
    lin: &oleo::output::export::LinearModel,
) -> Result<(), ExitCode> {
    if !is_dotted_name(name) {
        return Err(cli_error(
            format!("`--param-name {name}` is not a parameter name"),
            "use a dotted name such as `lqr.K`",
        ));
    }
    if (0..k.nrows()).any(|i| (0..k.ncols()).any(|j| !k[(i, j)].is_finite())) {
        return Err(cli_error(
            "the gain K has non-finite entries; not writing --param-file",
            "check the weights and the linearisation",
        ));
    }
    let rows: Vec<String> = (0..k.nrows())
        .map(|i| {
            (0..k.ncols())
                .map(|j| oleo::output::format_f64(k[(i, j)]))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect();
    let text = format!(
        "// LQR gain, u = -K x; rows: {}; columns: {}\n{name} = [{}]\n",
        lin.inputs.join(", "),
        lin.states.join(", "),
        rows.join("; ")
    );
    std::fs::write(file, text).map_err(|e| {
        cli_error(
            format!("cannot write `{}`: {e}", file.display()),
            "check the folder exists and is writable",
        )
    })
}
