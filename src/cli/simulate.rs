//! `oleo simulate`: integrate, stream the CSV, plot.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use oleo::diagnostics::Diagnostic;
use oleo::flatten::check_balance;

use super::{flatten_model, print_timings, report, request, warn, ModelArgs};

#[derive(Args)]
pub struct SimulateArgs {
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
    /// Variables leaving their declared min/max during the run: warn (W301, once per
    /// variable), error (E306: stop, exit 2, rows kept) or off.
    #[arg(long, value_name = "warn|error|off", default_value = "warn", value_parser = ["warn", "error", "off"])]
    check_bounds: String,
    /// Stop with E305 (exit 2, rows kept) when a variable exceeds this many times its
    /// nominal value (1 where none is declared); non-finite values always stop the run.
    #[arg(long, value_name = "X", default_value_t = oleo::solve::simulate::DEFAULT_MAX_ABS)]
    max_abs: f64,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Print the wall time of each phase, the sizes and the peak memory to stderr.
    #[arg(long)]
    timings: bool,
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

pub fn simulate(args: &SimulateArgs) -> ExitCode {
    let started = std::time::Instant::now();
    if args.timings {
        oleo::timing::enable();
    }
    let (lib, flat) = match flatten_model(&request!(args.model)) {
        Ok(x) => x,
        Err(code) => return code,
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
    opts.check_bounds =
        oleo::solve::simulate::CheckBounds::parse(&args.check_bounds).unwrap_or_default();
    if args.max_abs.is_nan() || args.max_abs <= 0.0 {
        return super::cli_error(
            format!("`--max-abs {}` must be a positive number", args.max_abs),
            "write e.g. --max-abs 1e12 (in nominal units of each variable)",
        );
    }
    opts.max_abs = args.max_abs;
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
    warn(&lib.sources, &stats.warnings);
    for n in &stats.notes {
        eprintln!("note: {n}");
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
        let bounds = match stats.out_of_bounds {
            0 => String::new(),
            1 => ", 1 variable out of bounds".to_string(),
            n => format!(", {n} variables out of bounds"),
        };
        eprintln!(
            "{}: {} rows to {} ({} unknowns, {} states, index {}, {} steps, {} events{bounds})",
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
