//! Initialisation: a consistent `(y, y')` at the start time.
//!
//! Unknowns are all of `y` and the derivatives of its differential entries. Equations are
//! the DAE residuals, the initial conditions (initial equations and `fixed = true` start
//! values) and, where those leave degrees of freedom, the start values of states (chosen
//! by a matching that keeps the user's conditions first). Newton's method with a
//! backtracking line search solves the system, with relations re-evaluated until they
//! agree with the solution (event iteration at the start).

use faer::linalg::solvers::Solve;
use faer::Mat;

use crate::diagnostics::{Code, Diagnostic, Span};
use crate::expr::{JacobianTape, Leaf, NodeId, Sym, Tape};
use crate::flatten::matching_in_order;

use super::dae::Dae;
use super::runtime::System;

/// The initial-condition rows chosen for the Newton system.
pub struct InitProblem {
    /// Residual nodes of the chosen initial conditions (user's first).
    rows: Vec<NodeId>,
    labels: Vec<String>,
    spans: Vec<Span>,
    /// Differential entries of y, whose derivatives are unknowns too.
    diff: Vec<usize>,
    tape: Tape,
    jac: JacobianTape,
    /// The model uses `homotopy(...)`: continuation is possible.
    homotopy: bool,
}

/// Choose the initial conditions: every user condition must add information; missing
/// ones come from state start values.
pub fn prepare(dae: &mut Dae, sys: &System) -> Result<InitProblem, Vec<Diagnostic>> {
    let n = dae.y.len();
    let diff: Vec<usize> = (0..n).filter(|i| dae.y[*i].differential).collect();
    let mut col_of_leaf = std::collections::HashMap::new();
    for i in 0..n {
        col_of_leaf.insert(Leaf::Sym(dae.y_sym(i)), i);
    }
    for (k, &i) in diff.iter().enumerate() {
        col_of_leaf.insert(Leaf::Der(dae.y_sym(i)), n + k);
    }
    let n_cols = n + diff.len();
    let support_cols = |dae: &Dae, node: NodeId| -> Vec<usize> {
        let mut cols: Vec<usize> = dae
            .graph
            .support(node)
            .iter()
            .filter_map(|l| col_of_leaf.get(l).copied())
            .collect();
        cols.sort_unstable();
        cols.dedup();
        cols
    };
    let mut adj: Vec<Vec<usize>> = dae
        .residuals
        .iter()
        .map(|r| support_cols(dae, *r))
        .collect();
    let n_user = dae.initial.len();
    for (node, _, _) in &dae.initial {
        adj.push(support_cols(dae, *node));
    }
    for (_, node) in &dae.default_starts {
        adj.push(support_cols(dae, *node));
    }
    let (row_match, _) = matching_in_order(&adj, n_cols);
    let unmatched_dae: Vec<usize> = (0..n).filter(|r| row_match[*r].is_none()).collect();
    if !unmatched_dae.is_empty() {
        let mut d = Diagnostic::new(Code::Initialization, "the initialisation problem is structurally singular: some equations cannot be satisfied at the start");
        for r in unmatched_dae.iter().take(8) {
            d = d.note(format!("equation: {}", dae.describe_residual(*r)));
        }
        return Err(vec![d]);
    }
    let redundant: Vec<usize> = (0..n_user).filter(|k| row_match[n + k].is_none()).collect();
    if !redundant.is_empty() {
        let (_, label, span) = &dae.initial[redundant[0]];
        let mut d = Diagnostic::new(Code::Initialization, format!("too many initial conditions: `{label}` fixes nothing the other conditions leave free (over-determined initialisation)")).at(*span);
        for k in &redundant[1..] {
            d = d.note(format!("also redundant: {}", dae.initial[*k].1));
        }
        return Err(vec![d.with_help("remove `fixed = true` or the initial equation for a variable that the model already determines (e.g. a position fixed by a constraint)")]);
    }
    let mut rows = Vec::new();
    let mut labels = Vec::new();
    let mut spans = Vec::new();
    for (node, label, span) in &dae.initial {
        rows.push(*node);
        labels.push(label.clone());
        spans.push(*span);
    }
    for (k, (i, node)) in dae.default_starts.iter().enumerate() {
        if row_match[n + n_user + k].is_some() {
            rows.push(*node);
            labels.push(format!(
                "{} = its start value (no initial condition given)",
                dae.y[*i].name
            ));
            spans.push(dae.model.variables[dae.y[*i].var].span);
        }
    }
    if n + rows.len() != n_cols {
        return Err(vec![Diagnostic::new(
            Code::Initialization,
            format!(
                "the initialisation problem has {} unknowns but only {} conditions",
                n_cols,
                n + rows.len()
            ),
        )]);
    }
    let inputs = sys.compiled.inputs.clone();
    let tape = Tape::compile(&dae.graph, &rows, &inputs)
        .map_err(|e| vec![Diagnostic::new(Code::Initialization, e.to_string())])?;
    let mut wrt: Vec<Leaf> = (0..n).map(|i| Leaf::Sym(dae.y_sym(i))).collect();
    wrt.extend(diff.iter().map(|&i| Leaf::Der(dae.y_sym(i))));
    let jac = JacobianTape::compile(&mut dae.graph, &rows, &wrt, &inputs)
        .map_err(|e| vec![Diagnostic::new(Code::Initialization, e.to_string())])?;
    let _ = Sym(0);
    let homotopy = dae
        .graph
        .reachable(&dae.residuals)
        .into_iter()
        .any(|n| matches!(dae.graph.node(n), crate::expr::Node::Homotopy(..)));
    Ok(InitProblem {
        homotopy,
        rows,
        labels,
        spans,
        diff,
        tape,
        jac,
    })
}

/// Solve the initial system at `t0` from `y`, `yp`: Newton's method, and if that fails
/// and the model uses `homotopy(actual, simplified)`, continuation from the simplified
/// model (λ = 0) to the actual one (λ = 1).
pub fn solve(
    problem: &InitProblem,
    dae: &Dae,
    sys: &mut System,
    t0: f64,
    y: &mut [f64],
    yp: &mut [f64],
) -> Result<(), Vec<Diagnostic>> {
    let (y0, yp0) = (y.to_vec(), yp.to_vec());
    let first = newton(problem, dae, sys, t0, y, yp);
    if first.is_ok() || !problem.homotopy {
        return first;
    }
    y.copy_from_slice(&y0);
    yp.copy_from_slice(&yp0);
    match continuation(problem, dae, sys, t0, y, yp) {
        Ok(()) => Ok(()),
        Err(mut e) => {
            sys.frozen.lambda = None;
            if let (Some(d), Err(mut orig)) = (e.first_mut(), first) {
                d.notes.push("Newton's method failed from the start values, and so did the homotopy continuation from the simplified model".into());
                orig.append(&mut e);
                return Err(orig);
            }
            Err(e)
        }
    }
}

/// Follow λ from 0 to 1, each Newton solve starting from the previous solution.
fn continuation(
    problem: &InitProblem,
    dae: &Dae,
    sys: &mut System,
    t0: f64,
    y: &mut [f64],
    yp: &mut [f64],
) -> Result<(), Vec<Diagnostic>> {
    sys.frozen.lambda = Some(0.0);
    newton(problem, dae, sys, t0, y, yp)?;
    let (mut lambda, mut step) = (0.0f64, 0.1f64);
    while lambda < 1.0 {
        let next = (lambda + step).min(1.0);
        let (ys, yps) = (y.to_vec(), yp.to_vec());
        sys.frozen.lambda = Some(next);
        match newton(problem, dae, sys, t0, y, yp) {
            Ok(()) => {
                lambda = next;
                step = (step * 1.5).min(0.5);
            }
            Err(e) => {
                y.copy_from_slice(&ys);
                yp.copy_from_slice(&yps);
                step *= 0.5;
                if step < 1e-6 {
                    let mut e = e;
                    if let Some(d) = e.first_mut() {
                        d.notes.push(format!(
                            "homotopy continuation stalled at lambda = {lambda}"
                        ));
                    }
                    return Err(e);
                }
            }
        }
    }
    sys.frozen.lambda = None;
    Ok(())
}

/// Newton's method on the initial system at time `t0`, starting from `y`, `yp`.
fn newton(
    problem: &InitProblem,
    dae: &Dae,
    sys: &mut System,
    t0: f64,
    y: &mut [f64],
    yp: &mut [f64],
) -> Result<(), Vec<Diagnostic>> {
    let n = y.len();
    let m = n + problem.diff.len();
    let mut g = vec![0.0; m];
    let mut scratch = Vec::new();
    let eval = |sys: &mut System,
                y: &[f64],
                yp: &[f64],
                g: &mut [f64],
                scratch: &mut Vec<f64>|
     -> Result<(), String> {
        sys.eval_residual(t0, y, yp, &mut g[..n])
            .map_err(|e| e.to_string())?;
        let inputs = sys.inputs_for(y, yp).to_vec();
        let opts = sys.eval_options();
        problem
            .tape
            .eval_with(&inputs, t0, &opts, &mut g[n..], scratch)
            .map_err(|e| e.to_string())
    };
    if let Err(e) = eval(sys, y, yp, &mut g, &mut scratch) {
        let mut d = Diagnostic::new(
            Code::Initialization,
            format!("the equations cannot be evaluated at the start values: {e}"),
        );
        // Name the first equation whose value is not finite, with its location.
        if let Some(r) = g.iter().position(|v| !v.is_finite()) {
            let (what, span) = row_origin(problem, dae, r);
            d.message = format!(
                "the equations cannot be evaluated at the start values: `{what}` gives {}",
                g[r]
            );
            if let Some(span) = span {
                d = d.at(span);
            }
        }
        return Err(vec![d.with_help("give start values that keep every expression defined (no division by zero, no sqrt/log of negatives)")]);
    }
    // Residuals come in their equations' units (N.m beside rad): measure progress in
    // rows scaled by the Jacobian's row sizes at the start, so no equation swamps the
    // others in the line search.
    let first = jacobian(problem, sys, t0, y, yp, n, m, &mut scratch)
        .map_err(|e| vec![Diagnostic::new(Code::Initialization, e)])?;
    let row_scale: Vec<f64> = (0..m)
        .map(|i| {
            let s = (0..m).fold(0.0f64, |a, j| a.max(first[(i, j)].abs()));
            if s > 0.0 && s.is_finite() {
                1.0 / s
            } else {
                1.0
            }
        })
        .collect();
    let norm = |g: &[f64]| {
        g.iter()
            .zip(&row_scale)
            .fold(0.0f64, |a, (x, s)| a.max((x * s).abs()))
    };
    let scale = 1.0 + y.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let tol = 1e-12 * scale;
    let mut f = norm(&g);
    let mut jm_first = Some(first);
    // Converged when the residual is small and Newton's last step was too: a residual
    // inside `tol` can still hide a variable far off when its equations are stiff in it
    // (an orifice's pressure drop inside a flow balance), and IDA then fails to start.
    let mut step_small = false;
    for iter in 0..100 {
        if f <= tol && step_small {
            return Ok(());
        }
        let jm = match jm_first.take() {
            Some(j) => j,
            None => jacobian(problem, sys, t0, y, yp, n, m, &mut scratch)
                .map_err(|e| vec![Diagnostic::new(Code::Initialization, e)])?,
        };
        let rhs = Mat::<f64>::from_fn(m, 1, |i, _| -g[i]);
        let dx = jm.partial_piv_lu().solve(&rhs);
        let step: Vec<f64> = (0..m).map(|i| dx[(i, 0)]).collect();
        if step.iter().any(|x| !x.is_finite()) && f <= tol {
            return Ok(()); // consistent, at a point where the Jacobian is singular
        }
        step_small = (0..n)
            .map(|i| step[i].abs() / (1.0 + y[i].abs()))
            .chain(
                problem
                    .diff
                    .iter()
                    .enumerate()
                    .map(|(k, &i)| step[n + k].abs() / (1.0 + yp[i].abs())),
            )
            .fold(0.0f64, f64::max)
            <= 1e-10;
        if f <= tol && step_small {
            return Ok(());
        }
        if step.iter().any(|x| !x.is_finite()) {
            return Err(vec![not_converged(
                problem,
                dae,
                &g,
                "the Jacobian of the initial system is singular at the current point",
            )]);
        }
        // Backtracking line search on the max-norm of the residual.
        let (y0, yp0) = (y.to_vec(), yp.to_vec());
        let mut alpha = 1.0;
        let mut accepted = false;
        while alpha > 1e-6 {
            for i in 0..n {
                y[i] = y0[i] + alpha * step[i];
            }
            for (k, &i) in problem.diff.iter().enumerate() {
                yp[i] = yp0[i] + alpha * step[n + k];
            }
            if eval(sys, y, yp, &mut g, &mut scratch).is_ok() {
                let f_new = norm(&g);
                // The first full steps are taken even if the residual grows: a product of
                // unknowns that all start at 0 (p = f v) looks worse after the step that
                // fixes f and v, and is exact after the next. Only then damp.
                let trusted = iter < 3 && alpha == 1.0 && f_new < 1e6 * f.max(1e-300);
                if f_new.is_finite() && (trusted || f_new < (1.0 - 1e-4 * alpha) * f) {
                    f = f_new;
                    accepted = true;
                    break;
                }
            }
            alpha *= 0.5;
        }
        if !accepted {
            y.copy_from_slice(&y0);
            yp.copy_from_slice(&yp0);
            let _ = eval(sys, y, yp, &mut g, &mut scratch);
            if norm(&g) <= 1e-8 * scale {
                return Ok(()); // as good as floating point allows
            }
            return Err(vec![not_converged(
                problem,
                dae,
                &g,
                "Newton's method made no progress (line search failed)",
            )]);
        }
    }
    Err(vec![not_converged(
        problem,
        dae,
        &g,
        "Newton's method did not converge in 100 iterations",
    )])
}

fn jacobian(
    problem: &InitProblem,
    sys: &mut System,
    t0: f64,
    y: &[f64],
    yp: &[f64],
    n: usize,
    m: usize,
    scratch: &mut Vec<f64>,
) -> Result<Mat<f64>, String> {
    let mut jm = Mat::<f64>::zeros(m, m);
    let entries = sys.compiled.jacobian.entries.clone();
    let vals = sys
        .eval_jacobian_entries(t0, y, yp)
        .map_err(|e| e.to_string())?
        .to_vec();
    let diff_pos: std::collections::HashMap<usize, usize> = problem
        .diff
        .iter()
        .enumerate()
        .map(|(k, &i)| (i, n + k))
        .collect();
    for (&(r, c), v) in entries.iter().zip(&vals) {
        let col = if c < n {
            Some(c)
        } else {
            diff_pos.get(&(c - n)).copied()
        };
        if let Some(col) = col {
            jm[(r, col)] += v;
        }
    }
    let inputs = sys.inputs_for(y, yp).to_vec();
    let opts = sys.eval_options();
    let mut iv = vec![0.0; problem.jac.entries.len()];
    problem
        .jac
        .tape
        .eval_with(&inputs, t0, &opts, &mut iv, scratch)
        .map_err(|e| e.to_string())?;
    for (&(r, c), v) in problem.jac.entries.iter().zip(&iv) {
        jm[(n + r, c)] += v;
    }
    let _ = problem.rows.len();
    Ok(jm)
}

/// Text and source span of row `r` of the initial system: a DAE residual, then the
/// initial conditions.
fn row_origin(problem: &InitProblem, dae: &Dae, r: usize) -> (String, Option<Span>) {
    let n = dae.residuals.len();
    if r < n {
        (dae.describe_residual(r), dae.residual_span(r))
    } else {
        (
            problem.labels.get(r - n).cloned().unwrap_or_default(),
            problem.spans.get(r - n).copied(),
        )
    }
}

fn not_converged(problem: &InitProblem, dae: &Dae, g: &[f64], why: &str) -> Diagnostic {
    let mut worst: Vec<usize> = (0..g.len()).collect();
    worst.sort_by(|a, b| {
        g[*b]
            .abs()
            .partial_cmp(&g[*a].abs())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let mut d = Diagnostic::new(
        Code::Initialization,
        format!("initialisation failed: {why}"),
    );
    for &r in worst.iter().take(5).filter(|r| g[**r] != 0.0) {
        let (what, span) = row_origin(problem, dae, r);
        if d.span.is_none() {
            if let Some(span) = span {
                d = d.at(span);
            }
        }
        d = d.note(format!("residual {:.3e} in: {what}", g[r]));
    }
    d.with_help(
        "better start values (`start = ...`) for the variables of these equations usually help",
    )
}
