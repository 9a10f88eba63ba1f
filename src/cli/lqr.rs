//! `oleo lqr`: the LQR gain from a linearisation.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use super::{cli_error, is_dotted_name, read_state_space};

#[derive(Args)]
pub struct LqrArgs {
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

pub fn lqr(args: &LqrArgs) -> ExitCode {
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
