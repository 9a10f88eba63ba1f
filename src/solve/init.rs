//! Initialisation: a consistent `(y, y')` at the start time.
//!
//! Unknowns are all of `y`, the derivatives of its differential entries and the Real
//! parameters computed at initialisation (`fixed = false`). Equations are the DAE
//! residuals, the initial conditions (initial equations and algorithms, `fixed = true`
//! start values, bindings of parameters computed then) and, where those leave degrees of
//! freedom, the start values of states (chosen by a matching that keeps the user's
//! conditions first; a W202 warning names them). A user condition that the others
//! already determine is dropped and checked after the solve: W203 if it holds, E302 if
//! not. Newton's method with a backtracking line search solves the system (with a
//! least-squares step where its matrix is singular), with relations re-evaluated until
//! they agree with the solution (event iteration at the start).

use crate::diagnostics::{Code, Diagnostic, Span};
use crate::expr::{JacobianTape, Leaf, NodeId, Tape};
use crate::flatten::matching_in_order;

use super::dae::Dae;
use super::runtime::System;
use super::sparse_newton::{LinearPath, NewtonMatrix, RankDeficiency, LEAST_SQUARES_MAX};

/// The initial-condition rows chosen for the Newton system.
pub struct InitProblem {
    /// Labels and spans of the chosen initial conditions (user's first).
    labels: Vec<String>,
    spans: Vec<Span>,
    /// Differential entries of y, whose derivatives are unknowns too.
    diff: Vec<usize>,
    /// The free parameters (`dae.free_parameters`) as columns after the derivatives,
    /// with their slot among the system's known values (`None`: no tape reads it).
    params: Vec<(usize, Option<usize>)>,
    tape: Tape,
    jac: JacobianTape,
    /// ∂F/∂p of the DAE residuals for the free parameters (none without them).
    param_jac: Option<JacobianTape>,
    /// The model uses `homotopy(...)`: continuation is possible.
    homotopy: bool,
    /// Column in the initial system of each entry of the DAE's Jacobian; `None` for
    /// ∂F/∂y' of algebraic entries, whose derivatives are not unknowns.
    dae_cols: Vec<Option<usize>>,
    /// The Newton matrix's pattern (DAE entries kept, then the initial conditions'),
    /// analysed once: every iteration has the same entries.
    pattern: Vec<(usize, usize)>,
    matrix: NewtonMatrix,
    /// User conditions left out because the others already determine what they fix
    /// (indices into `dae.initial`), their residual tape and Jacobian (to check them
    /// after the solve), and the columns each involves.
    dropped: Vec<usize>,
    dropped_tape: Option<(Tape, JacobianTape)>,
    dropped_support: Vec<Vec<usize>>,
    /// The Newton row matched to each column, to name what a dropped condition
    /// conflicts with.
    column_row: Vec<Option<usize>>,
    /// W202: the variables whose start values became initial conditions.
    pub warnings: Vec<Diagnostic>,
}

impl InitProblem {
    /// Solve the Newton systems dense or sparse (by default by size); tests compare them.
    pub fn set_linear_path(&mut self, path: LinearPath) -> Result<(), String> {
        self.matrix = NewtonMatrix::new(self.matrix.size(), &self.pattern, path)?;
        Ok(())
    }
}

/// Choose the initial conditions: user conditions that add information, missing ones
/// from state (and `fixed = false` parameter) start values.
pub fn prepare(dae: &mut Dae, sys: &System) -> Result<InitProblem, Vec<Diagnostic>> {
    let n = dae.y.len();
    let diff: Vec<usize> = (0..n).filter(|i| dae.y[*i].differential).collect();
    let np = dae.free_parameters.len();
    let mut col_of_leaf = std::collections::HashMap::new();
    for i in 0..n {
        col_of_leaf.insert(Leaf::Sym(dae.y_sym(i)), i);
    }
    for (k, &i) in diff.iter().enumerate() {
        col_of_leaf.insert(Leaf::Der(dae.y_sym(i)), n + k);
    }
    let param_base = n + diff.len();
    for (k, &v) in dae.free_parameters.iter().enumerate() {
        col_of_leaf.insert(Leaf::Sym(dae.known_sym(v)), param_base + k);
    }
    let n_cols = param_base + np;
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
    // The DAE rows look at algebraic unknowns and derivatives before states (and free
    // parameters), so they take the columns the integration's matching gives them and
    // leave the states to the initial conditions: otherwise each condition on a state
    // needs an augmenting path through the whole model (quadratic on long chains).
    let is_state = |c: usize| c >= param_base || (c < n && dae.y[c].differential);
    let mut adj: Vec<Vec<usize>> = dae
        .residuals
        .iter()
        .map(|r| {
            let mut cols = support_cols(dae, *r);
            cols.sort_by_key(|&c| (is_state(c), c));
            cols
        })
        .collect();
    let n_user = dae.initial.len();
    for c in &dae.initial {
        adj.push(support_cols(dae, c.node));
    }
    let n_default = dae.default_starts.len();
    for (_, node) in &dae.default_starts {
        adj.push(support_cols(dae, *node));
    }
    for (_, node) in &dae.parameter_starts {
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
    // A user condition without a column of its own fixes nothing the others leave free:
    // drop it from the Newton system, check it after the solve (W203 or E302).
    let dropped: Vec<usize> = (0..n_user).filter(|k| row_match[n + k].is_none()).collect();
    let mut rows = Vec::new();
    let mut labels = Vec::new();
    let mut spans = Vec::new();
    // Newton row of each matching row (DAE rows keep theirs; chosen conditions follow).
    let mut newton_row: Vec<Option<usize>> = (0..n).map(Some).collect();
    newton_row.resize(adj.len(), None);
    for (k, c) in dae.initial.iter().enumerate() {
        if row_match[n + k].is_some() {
            rows.push(c.node);
            labels.push(c.label.clone());
            spans.push(c.span);
            newton_row[n + k] = Some(n + rows.len() - 1);
        }
    }
    let mut from_start = Vec::new();
    for (k, (i, node)) in dae.default_starts.iter().enumerate() {
        if row_match[n + n_user + k].is_some() {
            rows.push(*node);
            let var = &dae.model.variables[dae.y[*i].start_var.unwrap_or(dae.y[*i].var)];
            labels.push(format!(
                "{} = its start value (no initial condition given)",
                dae.y[*i].name
            ));
            let span = var.spans.start.unwrap_or(var.span);
            spans.push(span);
            newton_row[n + n_user + k] = Some(n + rows.len() - 1);
            let value = dae.y_start[*i];
            let given = dae.y[*i].start_var.is_some() && var.start.is_some();
            from_start.push((dae.y[*i].name.clone(), value, span, given));
        }
    }
    for (k, (p, node)) in dae.parameter_starts.iter().enumerate() {
        if row_match[n + n_user + n_default + k].is_some() {
            rows.push(*node);
            let v = dae.free_parameters[*p];
            let var = &dae.model.variables[v];
            labels.push(format!(
                "{} = its start value (parameter with fixed = false and no initial condition)",
                var.name
            ));
            let span = var.spans.start.unwrap_or(var.span);
            spans.push(span);
            newton_row[n + n_user + n_default + k] = Some(n + rows.len() - 1);
            let value = dae.known_start.get(v).copied().unwrap_or(0.0);
            from_start.push((var.name.clone(), value, span, var.start.is_some()));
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
    let mut warnings = Vec::new();
    if let Some(w) = under_specified(&from_start) {
        warnings.push(w);
    }
    let inputs = sys.compiled.inputs.clone();
    let compile_err =
        |e: crate::expr::ExprError| vec![Diagnostic::new(Code::Initialization, e.to_string())];
    let tape = Tape::compile(&dae.graph, &rows, &inputs).map_err(compile_err)?;
    let mut wrt: Vec<Leaf> = (0..n).map(|i| Leaf::Sym(dae.y_sym(i))).collect();
    wrt.extend(diff.iter().map(|&i| Leaf::Der(dae.y_sym(i))));
    let param_leaves: Vec<Leaf> = dae
        .free_parameters
        .iter()
        .map(|&v| Leaf::Sym(dae.known_sym(v)))
        .collect();
    wrt.extend(param_leaves.iter().copied());
    let jac = JacobianTape::compile(&mut dae.graph, &rows, &wrt, &inputs).map_err(compile_err)?;
    let param_jac = if np > 0 {
        let residuals = dae.residuals.clone();
        Some(
            JacobianTape::compile(&mut dae.graph, &residuals, &param_leaves, &inputs)
                .map_err(compile_err)?,
        )
    } else {
        None
    };
    let (dae_cols, mut pattern) = newton_pattern(&sys.compiled.jacobian.entries, &diff, n, &jac);
    if let Some(pj) = &param_jac {
        // Between the DAE's own entries and the initial conditions' (see `jacobian`).
        let at = pattern.len() - jac.entries.len();
        let extra: Vec<(usize, usize)> = pj
            .entries
            .iter()
            .map(|&(r, c)| (r, param_base + c))
            .collect();
        pattern.splice(at..at, extra);
    }
    let matrix = NewtonMatrix::new(n_cols, &pattern, LinearPath::Auto)
        .map_err(|e| vec![Diagnostic::new(Code::Initialization, e)])?;
    let homotopy = dae
        .graph
        .reachable(&dae.residuals)
        .into_iter()
        .any(|n| matches!(dae.graph.node(n), crate::expr::Node::Homotopy(..)));
    let dropped_tape = if dropped.is_empty() {
        None
    } else {
        let nodes: Vec<NodeId> = dropped.iter().map(|&k| dae.initial[k].node).collect();
        let t = Tape::compile(&dae.graph, &nodes, &inputs).map_err(compile_err)?;
        let j =
            JacobianTape::compile(&mut dae.graph, &nodes, &wrt, &inputs).map_err(compile_err)?;
        Some((t, j))
    };
    let dropped_support = dropped.iter().map(|&k| adj[n + k].clone()).collect();
    let mut column_row = vec![None; n_cols];
    for (r, c) in row_match.iter().enumerate() {
        if let (Some(c), Some(row)) = (c, newton_row[r]) {
            column_row[*c] = Some(row);
        }
    }
    let params = dae
        .free_parameters
        .iter()
        .enumerate()
        .map(|(k, &v)| {
            let slot = sys.compiled.known_vars.iter().position(|x| *x == v);
            (k, slot)
        })
        .collect();
    Ok(InitProblem {
        homotopy,
        labels,
        spans,
        diff,
        params,
        tape,
        jac,
        param_jac,
        dae_cols,
        pattern,
        matrix,
        dropped,
        dropped_tape,
        dropped_support,
        column_row,
        warnings,
    })
}

/// W202 naming the variables whose start values were taken as initial conditions
/// (name, value, span of the start modifier or the declaration, whether a start was
/// given), as Dymola and OpenModelica report an under-specified initialisation.
fn under_specified(from_start: &[(String, f64, Span, bool)]) -> Option<Diagnostic> {
    let ((first, _, span, _), rest) = from_start.split_first()?;
    let shown: Vec<String> = from_start
        .iter()
        .take(12)
        .map(|(name, value, _, given)| {
            let how = if *given { "start" } else { "default start" };
            format!("`{name}` = {} ({how})", crate::flat::format_real(*value))
        })
        .collect();
    let more = if from_start.len() > 12 {
        format!(", and {} more", from_start.len() - 12)
    } else {
        String::new()
    };
    let mut d = Diagnostic::new(
        Code::InitialUnderSpecified,
        format!(
            "the initial conditions are not fully specified: {} variable(s) start from their start values: {}{more}",
            from_start.len(),
            shown.join(", ")
        ),
    )
    .at(*span)
    .label(format!("`{first}` starts from this value"));
    for (name, _, span, _) in rest.iter().take(7) {
        d = d.also(*span, format!("`{name}` starts from this value"));
    }
    Some(d.with_help("add `fixed = true` to these start values, or initial equations, to make the choice explicit (and silence this warning)"))
}

/// The columns of the DAE's Jacobian entries in the initial system (`y`, then `y'` of the
/// differential entries) and the Newton matrix's pattern: the DAE rows' entries that have
/// a column, then the initial conditions' rows below them.
fn newton_pattern(
    entries: &[(usize, usize)],
    diff: &[usize],
    n: usize,
    jac: &JacobianTape,
) -> (Vec<Option<usize>>, Vec<(usize, usize)>) {
    let mut diff_pos = vec![None; n];
    for (k, &i) in diff.iter().enumerate() {
        diff_pos[i] = Some(n + k);
    }
    let dae_cols: Vec<Option<usize>> = entries
        .iter()
        .map(|&(_, c)| {
            if c < n {
                Some(c)
            } else {
                diff_pos.get(c - n).copied().flatten()
            }
        })
        .collect();
    let mut pattern: Vec<(usize, usize)> = entries
        .iter()
        .zip(&dae_cols)
        .filter_map(|(&(r, _), c)| c.map(|c| (r, c)))
        .collect();
    pattern.extend(jac.entries.iter().map(|&(r, c)| (n + r, c)));
    (dae_cols, pattern)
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
    let (y0, yp0, p0) = (y.to_vec(), yp.to_vec(), parameter_values(problem, sys));
    let first = newton(problem, dae, sys, t0, y, yp);
    if first.is_ok() || !problem.homotopy {
        return first;
    }
    y.copy_from_slice(&y0);
    yp.copy_from_slice(&yp0);
    for (k, p) in p0.iter().enumerate() {
        set_parameter(problem, sys, k, *p);
    }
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

/// The user conditions dropped as redundant, at the solved point: a W203 warning for
/// each that holds there (to 1e-8 of its terms' size), E302 for those that do not.
pub fn check_dropped(
    problem: &InitProblem,
    dae: &Dae,
    sys: &mut System,
    t0: f64,
    y: &[f64],
    yp: &[f64],
) -> Result<Vec<Diagnostic>, Vec<Diagnostic>> {
    let Some((tape, jac)) = &problem.dropped_tape else {
        return Ok(Vec::new());
    };
    let n = y.len();
    let param_base = n + problem.diff.len();
    let inputs = sys.inputs_for(y, yp).to_vec();
    let opts = sys.eval_options();
    let mut scratch = Vec::new();
    let mut r = vec![0.0; problem.dropped.len()];
    let _ = tape.eval_with(&inputs, t0, &opts, &mut r, &mut scratch);
    let mut jv = vec![0.0; jac.entries.len()];
    let _ = jac
        .tape
        .eval_with(&inputs, t0, &opts, &mut jv, &mut scratch);
    let p = parameter_values(problem, sys);
    let value = |c: usize| {
        if c < n {
            y[c]
        } else if c < param_base {
            problem.diff.get(c - n).map_or(0.0, |&i| yp[i])
        } else {
            p.get(c - param_base).copied().unwrap_or(0.0)
        }
    };
    // The size of each row's terms: Σ |∂r/∂x| (1 + |x|).
    let mut size = vec![0.0f64; r.len()];
    for (&(row, c), d) in jac.entries.iter().zip(&jv) {
        size[row] += d.abs() * (1.0 + value(c).abs());
    }
    let mut warnings = Vec::new();
    let mut errors = Vec::new();
    for (k, &c) in problem.dropped.iter().enumerate() {
        let cond = &dae.initial[c];
        let holds = r[k].is_finite() && r[k].abs() <= 1e-8 * size[k].max(1e-300);
        let what = "is redundant: the equations and the other initial conditions already determine what it fixes";
        let mut d = if holds {
            Diagnostic::new(
                Code::InitialOverSpecified,
                format!("the initial conditions are over-specified: `{}` {what}; it agrees with them and was dropped", cond.label),
            )
            .at(cond.span)
            .label("redundant initial condition")
        } else {
            let mut d = Diagnostic::new(
                Code::Initialization,
                format!("the initial conditions are over-specified and disagree: `{}` {what}, and it does not hold at the initial point they give (residual {:.6e})", cond.label, r[k]),
            )
            .at(cond.span)
            .label("conflicting initial condition");
            if let Some((v, start)) = cond.fixed {
                d = d.note(format!(
                    "they give `{}` = {}",
                    dae.model.variables[v].name,
                    crate::flat::format_real(start + r[k])
                ));
            }
            d
        };
        // The rows that determine the unknowns it involves (its columns' matches), the
        // user's conditions first.
        let mut related: Vec<usize> = problem.dropped_support[k]
            .iter()
            .filter_map(|&c| problem.column_row.get(c).copied().flatten())
            .collect();
        related.sort_by_key(|&row| (row < n, row));
        related.dedup();
        for (j, &row) in related.iter().take(5).enumerate() {
            let (text, span) = row_origin(problem, dae, row);
            if let (Some(span), true) = (span, j < 3) {
                d = d.also(span, "this already determines it");
            }
            d = d.note(format!("determined by: {text}"));
        }
        if holds {
            warnings.push(d.with_help("remove this `fixed = true` or initial equation: the model already determines the value"));
        } else {
            errors.push(d.with_help("remove this `fixed = true` or initial equation (the model already determines the value), or change it to agree with the others"));
        }
    }
    if errors.is_empty() {
        Ok(warnings)
    } else {
        Err(errors)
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
        let (ys, yps, ps) = (y.to_vec(), yp.to_vec(), parameter_values(problem, sys));
        sys.frozen.lambda = Some(next);
        match newton(problem, dae, sys, t0, y, yp) {
            Ok(()) => {
                lambda = next;
                step = (step * 1.5).min(0.5);
            }
            Err(e) => {
                y.copy_from_slice(&ys);
                yp.copy_from_slice(&yps);
                for (k, p) in ps.iter().enumerate() {
                    set_parameter(problem, sys, k, *p);
                }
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
    let param_base = n + problem.diff.len();
    let m = param_base + problem.params.len();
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
    let mut jm = problem.matrix.clone();
    jacobian(problem, sys, t0, y, yp, &mut jm, &mut scratch)
        .map_err(|e| vec![Diagnostic::new(Code::Initialization, e)])?;
    let row_scale: Vec<f64> = jm
        .row_max_abs()
        .into_iter()
        .map(|s| {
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
    let norm2 = |g: &[f64]| {
        g.iter()
            .zip(&row_scale)
            .map(|(x, s)| (x * s) * (x * s))
            .sum::<f64>()
            .sqrt()
    };
    let mut f = norm(&g);
    let mut step = vec![0.0; m];
    // Converged when the residual is small and Newton's last step was too: a residual
    // inside `tol` can still hide a variable far off when its equations are stiff in it
    // (an orifice's pressure drop inside a flow balance), and IDA then fails to start.
    let mut step_small = false;
    // The rank deficiency of the last singular iteration, for the report if Newton fails.
    let mut last_deficiency: Option<RankDeficiency> = None;
    for iter in 0..100 {
        if f <= tol && step_small {
            return Ok(());
        }
        // The first iteration uses the Jacobian that gave the row scales.
        if iter > 0 {
            jacobian(problem, sys, t0, y, yp, &mut jm, &mut scratch)
                .map_err(|e| vec![Diagnostic::new(Code::Initialization, e)])?;
        }
        let g0 = g.clone();
        for (s, gi) in step.iter_mut().zip(&g) {
            *s = -gi;
        }
        // A singular matrix (a consistent start where a constraint's gradient vanishes,
        // or redundant equations) gets the least-squares, minimum-norm step instead.
        let mut deficiency = None;
        let regular = jm.solve(&mut step).is_ok();
        if !regular {
            for (s, gi) in step.iter_mut().zip(&g) {
                *s = -gi;
            }
            match jm.solve_least_squares(&mut step) {
                Ok(d) => {
                    deficiency = Some(d.clone());
                    last_deficiency = Some(d);
                }
                Err(_) if f <= tol => return Ok(()), // consistent at a singular point
                Err(_) => {
                    let mut d = not_converged(
                        problem,
                        dae,
                        &g,
                        "the Jacobian of the initial system is singular at the current point",
                    );
                    if m > LEAST_SQUARES_MAX {
                        d = d.note(format!("the least-squares fallback is limited to {LEAST_SQUARES_MAX} unknowns; this system has {m}"));
                    }
                    return Err(vec![d]);
                }
            }
        }
        let p_now = parameter_values(problem, sys);
        step_small = (0..n)
            .map(|i| step[i].abs() / (1.0 + y[i].abs()))
            .chain(
                problem
                    .diff
                    .iter()
                    .enumerate()
                    .map(|(k, &i)| step[n + k].abs() / (1.0 + yp[i].abs())),
            )
            .chain(
                p_now
                    .iter()
                    .enumerate()
                    .map(|(k, p)| step[param_base + k].abs() / (1.0 + p.abs())),
            )
            .fold(0.0f64, f64::max)
            <= 1e-10;
        if f <= tol && (step_small || deficiency.is_some()) {
            return Ok(());
        }
        if let Some(d) = &deficiency {
            if step_small {
                // The least-squares point of a singular system, and still a residual:
                // its equations contradict each other, or the start sits where their
                // gradients vanish.
                return Err(vec![singular_failure(problem, dae, &g, d)]);
            }
        }
        // Backtracking line search on the max-norm of the residual (or, for a
        // least-squares step, on its 2-norm, which that step is a descent direction of).
        // A Newton step that finds no descent (a nearly singular matrix gives a huge,
        // useless step) is replaced by the least-squares step once.
        let (y0, yp0, p0) = (y.to_vec(), yp.to_vec(), p_now);
        let (f0, f2) = (f, norm2(&g));
        let mut accepted = false;
        for attempt in 0..2 {
            if attempt == 1 {
                // Not where the Newton step is merely at rounding (accepted below).
                if deficiency.is_some() || m > LEAST_SQUARES_MAX || f0 <= 1e-8 * scale {
                    break;
                }
                for (s, gi) in step.iter_mut().zip(&g0) {
                    *s = -gi;
                }
                match jm.solve_least_squares(&mut step) {
                    Ok(d) => deficiency = Some(d),
                    Err(_) => break,
                }
            }
            let mut alpha = 1.0;
            while alpha > 1e-6 {
                for i in 0..n {
                    y[i] = y0[i] + alpha * step[i];
                }
                for (k, &i) in problem.diff.iter().enumerate() {
                    yp[i] = yp0[i] + alpha * step[n + k];
                }
                for (k, p) in p0.iter().enumerate() {
                    set_parameter(problem, sys, k, p + alpha * step[param_base + k]);
                }
                if eval(sys, y, yp, &mut g, &mut scratch).is_ok() {
                    let f_new = norm(&g);
                    // The first full steps are taken even if the residual grows: a
                    // product of unknowns that all start at 0 (p = f v) looks worse after
                    // the step that fixes f and v, and is exact after the next. Only then
                    // damp.
                    let trusted = iter < 3 && alpha == 1.0 && f_new < 1e6 * f0.max(1e-300);
                    let descent = deficiency.is_some() && norm2(&g) < (1.0 - 1e-4 * alpha) * f2;
                    if f_new.is_finite()
                        && (trusted || descent || f_new < (1.0 - 1e-4 * alpha) * f0)
                    {
                        f = f_new;
                        accepted = true;
                        break;
                    }
                }
                alpha *= 0.5;
            }
            if accepted {
                break;
            }
        }
        if !accepted {
            y.copy_from_slice(&y0);
            yp.copy_from_slice(&yp0);
            for (k, p) in p0.iter().enumerate() {
                set_parameter(problem, sys, k, *p);
            }
            let _ = eval(sys, y, yp, &mut g, &mut scratch);
            if norm(&g) <= 1e-8 * scale {
                return Ok(()); // as good as floating point allows
            }
            if let Some(d) = &last_deficiency {
                return Err(vec![singular_failure(problem, dae, &g, d)]);
            }
            return Err(vec![not_converged(
                problem,
                dae,
                &g,
                "Newton's method made no progress (line search failed)",
            )]);
        }
    }
    if let Some(d) = &last_deficiency {
        return Err(vec![singular_failure(problem, dae, &g, d)]);
    }
    Err(vec![not_converged(
        problem,
        dae,
        &g,
        "Newton's method did not converge in 100 iterations",
    )])
}

/// Fill `jm` with the Jacobian of the initial system at `(y, y')`.
fn jacobian(
    problem: &InitProblem,
    sys: &mut System,
    t0: f64,
    y: &[f64],
    yp: &[f64],
    jm: &mut NewtonMatrix,
    scratch: &mut Vec<f64>,
) -> Result<(), String> {
    let vals = sys
        .eval_jacobian_entries(t0, y, yp)
        .map_err(|e| e.to_string())?
        .to_vec();
    if vals.len() != problem.dae_cols.len() {
        return Err("the Jacobian of the equations changed its pattern".into());
    }
    let inputs = sys.inputs_for(y, yp).to_vec();
    let opts = sys.eval_options();
    let mut iv = vec![0.0; problem.jac.entries.len()];
    problem
        .jac
        .tape
        .eval_with(&inputs, t0, &opts, &mut iv, scratch)
        .map_err(|e| e.to_string())?;
    let dae_vals = vals
        .iter()
        .zip(&problem.dae_cols)
        .filter_map(|(v, c)| c.map(|_| *v));
    let mut pv = Vec::new();
    if let Some(pj) = &problem.param_jac {
        pv = vec![0.0; pj.entries.len()];
        pj.tape
            .eval_with(&inputs, t0, &opts, &mut pv, scratch)
            .map_err(|e| e.to_string())?;
    }
    jm.assemble(dae_vals.chain(pv).chain(iv.iter().copied()));
    Ok(())
}

/// Current values of the free parameters (in `dae.free_parameters` order).
fn parameter_values(problem: &InitProblem, sys: &System) -> Vec<f64> {
    problem
        .params
        .iter()
        .map(|(_, slot)| {
            slot.and_then(|s| sys.known().get(s).copied())
                .unwrap_or(0.0)
        })
        .collect()
}

/// Set free parameter `k` (a known value of the system).
fn set_parameter(problem: &InitProblem, sys: &mut System, k: usize, value: f64) {
    if let Some((_, Some(slot))) = problem.params.get(k) {
        sys.set_known(*slot, value);
    }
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

/// Name of column `c` of the initial system: `y[c]`, then the derivatives of the
/// differential entries.
fn column_name(problem: &InitProblem, dae: &Dae, c: usize) -> String {
    let n = dae.y.len();
    let param_base = n + problem.diff.len();
    if c < n {
        dae.y[c].name.clone()
    } else if c < param_base {
        problem
            .diff
            .get(c - n)
            .map(|&i| format!("der({})", dae.y[i].name))
            .unwrap_or_default()
    } else {
        dae.free_parameters
            .get(c - param_base)
            .map(|&v| dae.model.variables[v].name.clone())
            .unwrap_or_default()
    }
}

/// A singular initial system that Newton's method could not solve: the dependent
/// equations (initial conditions first, as they are the user's choice, then by the size
/// of their residual) and the variables they leave undetermined. Either the equations
/// contradict each other, or the start sits where their gradients vanish (`x^2 = 1`
/// from `x = 0`): from a singular point the two look alike, so the message says both.
fn singular_failure(problem: &InitProblem, dae: &Dae, g: &[f64], d: &RankDeficiency) -> Diagnostic {
    let n = dae.residuals.len();
    let mut rows: Vec<usize> = Vec::new();
    for dep in &d.dependent_rows {
        for &(r, _) in dep {
            if !rows.contains(&r) && r < g.len() {
                rows.push(r);
            }
        }
    }
    rows.sort_by(|&a, &b| {
        (a < n).cmp(&(b < n)).then(
            g[b].abs()
                .partial_cmp(&g[a].abs())
                .unwrap_or(std::cmp::Ordering::Equal),
        )
    });
    let mut cols: Vec<usize> = Vec::new();
    for free in &d.free_columns {
        for &(c, _) in free {
            if !cols.contains(&c) {
                cols.push(c);
            }
        }
    }
    cols.sort_unstable();
    let mut diag = Diagnostic::new(
        Code::Initialization,
        format!(
            "initialisation failed: the Jacobian of the initial system is singular at the current point (rank {} of {}), and no least-squares step satisfies these equations: they contradict each other, or the start values sit where their gradients vanish",
            d.rank,
            g.len()
        ),
    );
    for &r in rows.iter().take(8) {
        let (what, span) = row_origin(problem, dae, r);
        if diag.span.is_none() {
            if let Some(span) = span {
                diag = diag.at(span).label("one of the dependent conditions");
            }
        }
        diag = diag.note(format!("dependent (residual {:.3e}): {what}", g[r]));
    }
    if !cols.is_empty() {
        let names: Vec<String> = cols
            .iter()
            .take(8)
            .map(|&c| format!("`{}`", column_name(problem, dae, c)))
            .collect();
        diag = diag.note(format!(
            "these equations leave undetermined: {}",
            names.join(", ")
        ));
    }
    if rows.iter().any(|&r| r >= n) {
        diag.with_help("remove one of the conflicting initial conditions (`fixed = true` or an initial equation) or change its value to agree with the others; if they agree, start the undetermined variables away from where the equations' gradients vanish")
    } else {
        diag.with_help("if these equations are dependent and disagree, remove or correct one; if they have a solution, start the undetermined variables away from where the equations' gradients vanish")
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
