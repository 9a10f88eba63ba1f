//! `oleo simulate`: integrate, stream the CSV, plot.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use std::collections::HashMap;

use oleo::diagnostics::Diagnostic;
use oleo::flat::{FlatModel, Variable};
use oleo::flatten::check_balance;
use oleo::solve::simulate::{SimOptions, Simulation};
use oleo::units::DisplayConversion;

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
    /// Output interval [s] (default: experiment annotation, else (stop - start)/500 or
    /// finer: 20 rows a period of the fastest oscillatory mode at the start).
    #[arg(long)]
    interval: Option<f64>,
    /// Relative tolerance (default: experiment annotation, else 1e-6).
    #[arg(long)]
    tolerance: Option<f64>,
    /// Variables to write: names or glob patterns, comma-separated (`gear.*,x[1]`).
    #[arg(long, value_delimiter = ',')]
    vars: Vec<String>,
    /// Also plot (by extension: .svg or .png) the --vars columns, or without --vars the
    /// states, each in its `displayUnit` (angles in deg, pressures in bar where the model
    /// says so).
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Write each variable in its `displayUnit` (rad as deg, Pa as bar, K as degC) rather
    /// than its `unit`; the column names stay the same.
    #[arg(long)]
    display_units: bool,
    /// Add a second header row with each column's unit (the display unit with
    /// --display-units; `s` for time, empty where a variable has none).
    #[arg(long)]
    units_row: bool,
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
struct CsvSink<'f> {
    /// The model's variables by name, for their units (only with --display-units,
    /// --units-row or --plot).
    vars: Option<HashMap<&'f str, &'f Variable>>,
    display_units: bool,
    units_row: bool,
    /// Per written column, the conversion into its display unit (--display-units).
    convert: Vec<Option<DisplayConversion>>,
    /// The values as written (converted), for the row.
    written: Vec<f64>,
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

impl CsvSink<'_> {
    fn variable(&self, name: &str) -> Option<&Variable> {
        self.vars.as_ref()?.get(name).copied()
    }
}

impl oleo::solve::simulate::Sink for CsvSink<'_> {
    fn header(&mut self, names: &[String]) -> Result<(), Diagnostic> {
        self.selected = if self.patterns.is_empty() {
            (0..names.len()).collect()
        } else {
            oleo::output::select_vars(names, &self.patterns)?
        };
        self.names = self.selected.iter().map(|i| names[*i].clone()).collect();
        if self.display_units {
            self.convert = self
                .names
                .iter()
                .map(|n| self.variable(n).and_then(DisplayConversion::of))
                .collect();
        }
        self.writer = Some(if self.units_row {
            let units: Vec<String> = self
                .names
                .iter()
                .zip(self.convert.iter().chain(std::iter::repeat(&None)))
                .map(|(n, c)| match c {
                    Some(c) => c.display.clone(),
                    None => self
                        .variable(n)
                        .and_then(|v| v.unit.clone())
                        .unwrap_or_default(),
                })
                .collect();
            oleo::output::CsvWriter::create_with_units(&self.path, &self.names, &units)?
        } else {
            oleo::output::CsvWriter::create(&self.path, &self.names)?
        });
        self.columns = vec![Vec::new(); self.names.len()];
        Ok(())
    }

    fn row(&mut self, t: f64, values: &[f64]) -> Result<(), Diagnostic> {
        self.row.clear();
        self.row.extend(self.selected.iter().map(|i| values[*i]));
        if let Some(w) = &mut self.writer {
            if self.convert.iter().any(Option::is_some) {
                self.written.clear();
                self.written.extend(
                    self.row
                        .iter()
                        .zip(&self.convert)
                        .map(|(x, c)| c.as_ref().map_or(*x, |c| c.apply(*x))),
                );
                w.write_row(t, &self.written)?;
            } else {
                w.write_row(t, &self.row)?;
            }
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
    if args.interval.is_none() && flat.experiment.interval.is_none() {
        opts.interval = default_interval(&mut sim, &opts, args.quiet);
    }
    let progress = oleo::output::Progress::new(opts.start, opts.stop, args.quiet);
    let vars = (args.display_units || args.units_row || args.plot.is_some()).then(|| {
        flat.variables
            .iter()
            .map(|v| (v.name.as_str(), v))
            .collect::<HashMap<&str, &Variable>>()
    });
    let mut sink = CsvSink {
        vars,
        display_units: args.display_units,
        units_row: args.units_row,
        convert: Vec::new(),
        written: Vec::new(),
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
                if let (Some(plot), true) = (&args.plot, n > 1) {
                    // The plot of what was computed is as useful as the rows.
                    if plot_results(args, &flat, &sim, &sink, plot).is_ok() {
                        eprintln!("note: their plot is in {}", plot.display());
                    }
                }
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
        if let Err(d) = plot_results(args, &flat, &sim, &sink, plot) {
            return report(&lib.sources, &[d]);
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

/// States plotted by default, at most (more need `--vars`).
const DEFAULT_PLOT_STATES: usize = 16;

/// `--plot`: the `--vars` columns, or without `--vars` the states (said on stderr, with
/// how many there are when not all fit).
fn plot_results(
    args: &SimulateArgs,
    flat: &FlatModel,
    sim: &Simulation,
    sink: &CsvSink,
    plot: &std::path::Path,
) -> Result<(), Diagnostic> {
    let column = |name: &str| sink.names.iter().position(|n| n == name);
    let chosen: Vec<usize> = if args.vars.is_empty() {
        let states: Vec<usize> = sim
            .dae
            .y
            .iter()
            .filter(|e| e.differential)
            .filter_map(|e| column(&e.name))
            .collect();
        if states.is_empty() {
            // No states (an algebraic or discrete model): every column, as many as fit.
            eprintln!("plot: the model has no states; plotting its variables (choose with --vars)");
            (0..sink.names.len()).take(DEFAULT_PLOT_STATES).collect()
        } else {
            let shown = states.len().min(DEFAULT_PLOT_STATES);
            let names: Vec<&str> = states[..shown]
                .iter()
                .map(|&i| sink.names[i].as_str())
                .collect();
            if shown < states.len() {
                eprintln!(
                    "plot: the first {shown} of the {} states ({}, ...); choose others with --vars",
                    states.len(),
                    names.join(", ")
                );
            } else {
                eprintln!(
                    "plot: the {shown} state(s) ({}); choose other variables with --vars",
                    names.join(", ")
                );
            }
            states[..shown].to_vec()
        }
    } else {
        (0..sink.names.len()).collect()
    };
    let series: Vec<(String, Vec<f64>, Option<String>)> = chosen
        .iter()
        .map(|&i| {
            // Each series in its display unit where the variable has one.
            let name = sink.names[i].clone();
            let var = flat.var_id(&name).map(|v| &flat.variables[v]);
            match var.and_then(DisplayConversion::of) {
                Some(conv) => {
                    let values = sink.columns[i].iter().map(|x| conv.apply(*x)).collect();
                    (name, values, Some(conv.display.clone()))
                }
                None => (
                    name,
                    sink.columns[i].clone(),
                    var.and_then(|v| v.unit.clone()),
                ),
            }
        })
        .collect();
    oleo::output::plot_time_series(plot, &flat.name, &sink.time, &series).map_err(Into::into)
}

/// The default output interval (no `--interval`, no `experiment(Interval)`): fine enough
/// for the fastest oscillatory mode at the start (see `oleo::sampling`), said on stderr
/// when it is finer than (stop - start)/500.
fn default_interval(sim: &mut Simulation, opts: &SimOptions, quiet: bool) -> f64 {
    use oleo::sampling::{Choice, POINTS_PER_PERIOD};
    let (dt, choice) = oleo::sampling::default_interval(sim, opts.start, opts.stop);
    match choice {
        Choice::Mode {
            frequency_hz,
            capped,
        } if !quiet => {
            let per = 1.0 / (frequency_hz * dt);
            eprintln!(
                "note: output interval {} s: {per:.0} rows a period of the fastest oscillatory mode at the start ({frequency_hz:.4} Hz){}; set --interval to choose",
                oleo::output::format_f64(dt),
                if capped {
                    format!(", fewer than {POINTS_PER_PERIOD} because the run would need more than {} rows", oleo::sampling::MAX_ROWS)
                } else {
                    String::new()
                }
            );
        }
        Choice::NotAnalysed { reason } if !quiet => {
            eprintln!(
                "note: output interval (stop - start)/500 = {} s, not checked against the model's modes: {reason}; set --interval to choose",
                oleo::output::format_f64(dt)
            );
        }
        _ => {}
    }
    dt
}
