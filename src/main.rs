//! The `oleo` command line: a thin layer over the library. It parses the arguments and
//! hands each subcommand to its module in `cli/`, which runs the stages and renders
//! diagnostics (with miette, in `cli::report`).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod cli;

use cli::bode::{bode, BodeArgs};
use cli::check::{check, flatten, CheckArgs};
use cli::linearize::{linearize, LinearizeArgs};
use cli::lqr::{lqr, LqrArgs};
use cli::plot::{plot, PlotArgs};
use cli::simulate::{simulate, SimulateArgs};
use cli::spectrum::{spectrum, SpectrumArgs};
use cli::sweep::{sweep, SweepArgs};
use cli::ModelArgs;

#[derive(Parser)]
#[command(
    name = "oleo",
    about = "Equation-based modelling of landing-gear dynamics (a Modelica subset)",
    disable_version_flag = true,
    arg_required_else_help = true
)]
struct Cli {
    /// Print the version and where the bundled component library is.
    #[arg(short = 'V', long)]
    version: bool,
    #[command(subcommand)]
    command: Option<Command>,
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
    let Some(command) = cli.command else {
        print_version();
        return ExitCode::SUCCESS;
    };
    match command {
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

/// `oleo --version`: the version, and the bundled library's folder and how it was found.
fn print_version() {
    println!("oleo {}", env!("CARGO_PKG_VERSION"));
    match oleo::bundled::locate() {
        Ok(l) => println!(
            "bundled library: {} ({})",
            l.path.display(),
            l.origin.describe()
        ),
        Err(e) => println!(
            "bundled library: not available: {e} ({} files embedded; set OLEO_COMPONENTS to a copy of components/)",
            oleo::bundled::embedded_files()
        ),
    }
}
