//! `oleo check` (balance and structure) and `oleo flatten` (the flat model as text).

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use oleo::flatten::check_balance;

use super::{flatten_model, out, print_timings, report, request, ModelArgs};

#[derive(Args)]
pub struct CheckArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Print the wall time of each phase, the sizes and the peak memory to stderr.
    #[arg(long)]
    timings: bool,
}

pub fn check(cargs: &CheckArgs) -> ExitCode {
    let args = &cargs.model;
    let started = std::time::Instant::now();
    if cargs.timings {
        oleo::timing::enable();
    }
    let (lib, flat) = match flatten_model(&request!(args)) {
        Ok(x) => x,
        Err(code) => return code,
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

pub fn flatten(args: &ModelArgs, out: Option<PathBuf>) -> ExitCode {
    let (_lib, flat) = match flatten_model(&request!(args)) {
        Ok(x) => x,
        Err(code) => return code,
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
