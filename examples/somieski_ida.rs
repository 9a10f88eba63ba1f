//! Hand-written Rust + IDA program for Somieski's shimmy model: the practical limit
//! `oleo simulate models/ShimmySomieski.mo` is timed against (BENCHMARKS.md,
//! `scripts/bench-peers`). The model is the 3-state ODE of `benches/common/somieski_hand.rs`
//! with an analytic dense Jacobian, integrated by the same safe IDA wrapper oleo uses.
//!
//! ```text
//! cargo run --release --example somieski_ida -- [--stop 3] [--interval 0.001]
//!     [--rtol 1e-8] [--atol 1e-10] [-o results.csv]
//! ```
//! Writes the same columns as `oleo simulate` (time, u, psi, ..., M_4); atol defaults to
//! oleo's (0.01 rtol times the nominal value 1).

use std::io::Write;
use std::process::ExitCode;

#[path = "../benches/common/somieski_hand.rs"]
mod hand;

fn main() -> ExitCode {
    let mut stop = 3.0;
    let mut interval = 1e-3;
    let mut rtol = 1e-8;
    let mut atol: Option<f64> = None;
    let mut out: Option<String> = None;
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut i = 0;
    while i < args.len() {
        let value = args.get(i + 1);
        let number = value.and_then(|v| v.parse::<f64>().ok());
        match (args[i].as_str(), number) {
            ("--stop", Some(x)) => stop = x,
            ("--interval", Some(x)) => interval = x,
            ("--rtol", Some(x)) => rtol = x,
            ("--atol", Some(x)) => atol = Some(x),
            ("-o" | "--out", _) if value.is_some() => out = value.cloned(),
            (other, _) => {
                eprintln!("usage: somieski_ida [--stop S] [--interval S] [--rtol R] [--atol A] [-o FILE] (bad argument `{other}`)");
                return ExitCode::from(1);
            }
        }
        i += 2;
    }
    if !(stop > 0.0 && interval > 0.0 && rtol > 0.0) {
        eprintln!("error: --stop, --interval and --rtol must be positive");
        return ExitCode::from(1);
    }
    let atol = atol.unwrap_or(0.01 * rtol);
    let mut text = String::with_capacity(1 << 20);
    text.push_str("time,");
    text.push_str(&hand::COLUMNS.join(","));
    text.push('\n');
    let mut row = |t: f64, v: &[f64]| {
        use std::fmt::Write as _;
        let _ = write!(text, "{t}");
        for x in v {
            let _ = write!(text, ",{x}");
        }
        text.push('\n');
    };
    let steps = match hand::simulate(stop, interval, rtol, atol, &mut row) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: IDA failed: {e}");
            return ExitCode::from(2);
        }
    };
    if let Some(path) = out {
        let written = std::fs::File::create(&path).and_then(|mut f| f.write_all(text.as_bytes()));
        if let Err(e) = written {
            eprintln!("error: cannot write `{path}`: {e}");
            return ExitCode::from(1);
        }
    }
    eprintln!("somieski_ida: {steps} steps");
    ExitCode::SUCCESS
}
