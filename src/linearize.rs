//! Linearisation of the index-1 DAE at an operating point: exact A, B, C, D.
//!
//! With `y = (x, z)` (differential and algebraic entries) and inputs `u`, the DAE
//! `F(x', x, z, u) = 0` perturbs to `F_x' δx' + F_x δx + F_z δz + F_u δu = 0`. The matrix
//! `M = [F_x'  F_z]` is nonsingular for an index-1 system, so
//! `[δx'; δz] = -M⁻¹ (F_x δx + F_u δu)`: the top rows give A and B, the bottom rows the
//! algebraic sensitivities (implicit function theorem). An output `h(x, z, x', u)` then
//! has `C = h_x + h_z Z_x + h_x' A` and `D = h_u + h_z Z_u + h_x' B`. Every partial
//! derivative is symbolic (no finite differences).

use faer::linalg::solvers::Solve;
use faer::Mat;

use crate::diagnostics::{Code, Diagnostic};
use crate::expr::{Env, EvalOptions, Leaf, NodeId};
use crate::solve::dae::Dae;
use crate::solve::runtime::PreSource;
use crate::solve::simulate::OperatingState;

/// The linear model `x' = A x + B u`, `y = C x + D u` around an operating point.
#[derive(Debug, Clone, PartialEq)]
pub struct Linearization {
    pub model: String,
    pub time: f64,
    pub states: Vec<String>,
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
    /// Row-major matrices.
    pub a: Vec<Vec<f64>>,
    pub b: Vec<Vec<f64>>,
    pub c: Vec<Vec<f64>>,
    pub d: Vec<Vec<f64>>,
    /// Values of the states, inputs and outputs at the operating point.
    pub operating_point: Vec<(String, f64)>,
}

fn err(msg: impl Into<String>) -> Vec<Diagnostic> {
    vec![Diagnostic::new(Code::Cli, msg)]
}

/// Values of every symbol at an operating point, as the graph evaluator wants them.
struct Values {
    syms: Vec<f64>,
    ders: Vec<f64>,
    pres: Vec<f64>,
}

impl Values {
    fn new(dae: &Dae, op: &OperatingState) -> Values {
        let len = dae.y_base as usize + dae.y.len();
        let (mut syms, mut ders, mut pres) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
        for (i, (y, yp)) in op.y.iter().zip(&op.yp).enumerate() {
            let s = dae.y_sym(i).0 as usize;
            syms[s] = *y;
            ders[s] = *yp;
            pres[s] = *y;
        }
        for &(v, val) in &op.known {
            let s = dae.known_sym(v).0 as usize;
            if s < len {
                syms[s] = val;
                pres[s] = val;
            }
        }
        for &(src, val) in &op.pre {
            let s = match src {
                PreSource::Y(i) => dae.y_sym(i).0 as usize,
                PreSource::Known(v) => dae.known_sym(v).0 as usize,
            };
            if s < len {
                pres[s] = val;
            }
        }
        Values { syms, ders, pres }
    }
}

/// Linearise `dae` at `op` for the named top-level inputs and outputs.
pub fn linearize(
    dae: &mut Dae,
    op: &OperatingState,
    inputs: &[String],
    outputs: &[String],
) -> Result<Linearization, Vec<Diagnostic>> {
    let n = dae.y.len();
    let diff: Vec<usize> = (0..n).filter(|i| dae.y[*i].differential).collect();
    let alg: Vec<usize> = (0..n).filter(|i| !dae.y[*i].differential).collect();
    let (nx, nz) = (diff.len(), alg.len());
    if dae.visible_states().is_empty() {
        let d = Diagnostic::new(
            Code::Cli,
            format!(
                "`{}` has no states: no continuous variable is integrated (its variables are discrete, or algebraic functions of time and inputs), so there is no state-space model to linearise",
                dae.original.name
            ),
        )
        .with_help("simulate it instead; linearisation needs a model with `der(...)` of some variable");
        return Err(vec![d]);
    }
    // Inputs: top-level `input` variables.
    let mut input_vars = Vec::new();
    for name in inputs {
        let v = dae.model.var_id(name).ok_or_else(|| {
            err(format!(
                "`--inputs {name}`: the model has no variable `{name}`"
            ))
        })?;
        if !dae.model.variables[v].top_level_input {
            let inputs_here: Vec<String> = dae
                .model
                .variables
                .iter()
                .filter(|x| x.top_level_input)
                .map(|x| x.name.clone())
                .collect();
            let mut d = Diagnostic::new(Code::Cli, format!("`--inputs {name}`: `{name}` is not an input of the model (declare it `input Real {name}` at the top level)"));
            if !inputs_here.is_empty() {
                d = d.with_help(format!("the model's inputs: {}", inputs_here.join(", ")));
            }
            return Err(vec![d]);
        }
        input_vars.push(v);
    }
    let output_nodes: Vec<NodeId> = outputs
        .iter()
        .map(|name| {
            dae.outputs
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, node)| *node)
                .ok_or_else(|| {
                    let names: Vec<String> = dae.outputs.iter().map(|(n, _)| n.clone()).collect();
                    let mut d = Diagnostic::new(
                        Code::Cli,
                        format!("`--outputs {name}`: the model has no variable `{name}`"),
                    );
                    if let Some(s) = crate::library::closest(name, names.into_iter()) {
                        d = d.with_help(format!("did you mean `{s}`?"));
                    }
                    vec![d]
                })
        })
        .collect::<Result<_, _>>()?;

    let values = Values::new(dae, op);
    let env = Env {
        syms: &values.syms,
        ders: &values.ders,
        pres: &values.pres,
        time: op.t,
        options: EvalOptions {
            held: Some(&op.held),
            ..EvalOptions::default()
        },
    };
    let y_leaf = |i: usize| Leaf::Sym(dae.y_sym(i));
    let yp_leaf = |i: usize| Leaf::Der(dae.y_sym(i));
    let u_leaf = |v: usize| Leaf::Sym(dae.known_sym(v));
    // Jacobian columns: x' (diff), x (diff), z (alg), u.
    let mut wrt: Vec<Leaf> = diff.iter().map(|&i| yp_leaf(i)).collect();
    wrt.extend(diff.iter().map(|&i| y_leaf(i)));
    wrt.extend(alg.iter().map(|&i| y_leaf(i)));
    wrt.extend(input_vars.iter().map(|&v| u_leaf(v)));
    let nu = input_vars.len();
    let jac = |dae: &mut Dae, rows: &[NodeId]| -> Result<Vec<Vec<f64>>, Vec<Diagnostic>> {
        let jacobian = dae
            .jacobian(rows, &wrt)
            .map_err(|e| err(format!("cannot differentiate: {e}")))?;
        let mut m = vec![vec![0.0; wrt.len()]; rows.len()];
        let values = jacobian.eval(&env).map_err(|x| {
            vec![Diagnostic::new(
                Code::Evaluation,
                format!("a Jacobian entry cannot be evaluated at the operating point: {x}"),
            )]
        })?;
        for (e, v) in jacobian.entries.iter().zip(values) {
            m[e.row][e.col] = v;
        }
        Ok(m)
    };
    let residuals = dae.residuals.clone();
    let jf = jac(dae, &residuals)?;
    // M = [F_x' F_z] (n × n), rhs = [F_x F_u].
    let m = Mat::<f64>::from_fn(n, n, |r, c| {
        if c < nx {
            jf[r][c]
        } else {
            jf[r][2 * nx + (c - nx)]
        }
    });
    let rhs = Mat::<f64>::from_fn(n, nx + nu, |r, c| {
        if c < nx {
            -jf[r][nx + c]
        } else {
            -jf[r][2 * nx + nz + (c - nx)]
        }
    });
    let sol = m.partial_piv_lu().solve(&rhs);
    if (0..n).any(|r| (0..nx + nu).any(|c| !sol[(r, c)].is_finite())) {
        return Err(vec![Diagnostic::new(Code::Evaluation, "the DAE is singular at the operating point: [dF/dx', dF/dz] cannot be inverted (index > 1 there, or a singular algebraic loop)")]);
    }
    let a: Vec<Vec<f64>> = (0..nx)
        .map(|r| (0..nx).map(|c| sol[(r, c)]).collect())
        .collect();
    let b: Vec<Vec<f64>> = (0..nx)
        .map(|r| (0..nu).map(|c| sol[(r, nx + c)]).collect())
        .collect();
    let zx: Vec<Vec<f64>> = (0..nz)
        .map(|r| (0..nx).map(|c| sol[(nx + r, c)]).collect())
        .collect();
    let zu: Vec<Vec<f64>> = (0..nz)
        .map(|r| (0..nu).map(|c| sol[(nx + r, nx + c)]).collect())
        .collect();
    // Outputs.
    let jh = jac(dae, &output_nodes)?;
    let p = outputs.len();
    let mut c = vec![vec![0.0; nx]; p];
    let mut d = vec![vec![0.0; nu]; p];
    for k in 0..p {
        let h = &jh[k];
        for j in 0..nx {
            let mut v = h[nx + j];
            for (r, zrow) in zx.iter().enumerate() {
                v += h[2 * nx + r] * zrow[j];
            }
            for (r, arow) in a.iter().enumerate() {
                v += h[r] * arow[j];
            }
            c[k][j] = v;
        }
        for j in 0..nu {
            let mut v = h[2 * nx + nz + j];
            for (r, zrow) in zu.iter().enumerate() {
                v += h[2 * nx + r] * zrow[j];
            }
            for (r, brow) in b.iter().enumerate() {
                v += h[r] * brow[j];
            }
            d[k][j] = v;
        }
    }
    let states: Vec<String> = diff.iter().map(|&i| dae.y[i].name.clone()).collect();
    let mut operating_point = Vec::new();
    for (k, &i) in diff.iter().enumerate() {
        operating_point.push((states[k].clone(), op.y[i]));
    }
    for (name, &v) in inputs.iter().zip(&input_vars) {
        let val = op
            .known
            .iter()
            .find(|(x, _)| *x == v)
            .map(|(_, x)| *x)
            .unwrap_or(0.0);
        operating_point.push((name.clone(), val));
    }
    for (name, node) in outputs.iter().zip(&output_nodes) {
        if let Ok(v) = dae.graph.eval(*node, &env) {
            if !operating_point.iter().any(|(n, _)| n == name) {
                operating_point.push((name.clone(), v));
            }
        }
    }
    Ok(Linearization {
        model: dae.original.name.clone(),
        time: op.t,
        states,
        inputs: inputs.to_vec(),
        outputs: outputs.to_vec(),
        a,
        b,
        c,
        d,
        operating_point,
    })
}

/// A steady state near `start`: all derivatives zero, `F(y, 0) = 0` solved for `y` by
/// Newton's method with a backtracking line search. Inputs and parameters keep their
/// values.
pub fn steady_state(
    dae: &mut Dae,
    start: &OperatingState,
) -> Result<OperatingState, Vec<Diagnostic>> {
    let n = dae.y.len();
    let mut op = start.clone();
    op.yp = vec![0.0; n];
    let wrt: Vec<Leaf> = (0..n).map(|i| Leaf::Sym(dae.y_sym(i))).collect();
    let residuals = dae.residuals.clone();
    let entries = dae
        .graph
        .jacobian(&residuals, &wrt)
        .map_err(|e| err(format!("cannot differentiate: {e}")))?;
    let eval_f = |dae: &Dae, op: &OperatingState| -> Result<Vec<f64>, String> {
        let values = Values::new(dae, op);
        let env = Env {
            syms: &values.syms,
            ders: &values.ders,
            pres: &values.pres,
            time: op.t,
            options: EvalOptions {
                held: Some(&op.held),
                ..EvalOptions::default()
            },
        };
        residuals
            .iter()
            .map(|r| dae.graph.eval(*r, &env).map_err(|e| e.to_string()))
            .collect()
    };
    let norm = |f: &[f64]| f.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let mut f = eval_f(dae, &op).map_err(|e| {
        vec![Diagnostic::new(
            Code::Evaluation,
            format!(
                "the residuals cannot be evaluated at the start of the steady-state search: {e}"
            ),
        )]
    })?;
    let scale = 1.0 + op.y.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    for _ in 0..100 {
        if norm(&f) <= 1e-10 * scale {
            return Ok(op);
        }
        let values = Values::new(dae, &op);
        let env = Env {
            syms: &values.syms,
            ders: &values.ders,
            pres: &values.pres,
            time: op.t,
            options: EvalOptions {
                held: Some(&op.held),
                ..EvalOptions::default()
            },
        };
        let mut jm = Mat::<f64>::zeros(n, n);
        for e in &entries {
            jm[(e.row, e.col)] = dae.graph.eval(e.node, &env).unwrap_or(f64::NAN);
        }
        let rhs = Mat::<f64>::from_fn(n, 1, |i, _| -f[i]);
        let dx = jm.partial_piv_lu().solve(&rhs);
        if (0..n).any(|i| !dx[(i, 0)].is_finite()) {
            return Err(vec![Diagnostic::new(Code::Initialization, "no steady state found: the Jacobian dF/dy is singular (the model may have no isolated equilibrium, e.g. a free rigid-body mode)").with_help("fix a position or give start values closer to an equilibrium")]);
        }
        let y0 = op.y.clone();
        let f0 = norm(&f);
        let mut alpha = 1.0;
        loop {
            for i in 0..n {
                op.y[i] = y0[i] + alpha * dx[(i, 0)];
            }
            if let Ok(fnew) = eval_f(dae, &op) {
                if norm(&fnew) < (1.0 - 1e-4 * alpha) * f0 {
                    f = fnew;
                    break;
                }
            }
            alpha *= 0.5;
            if alpha < 1e-8 {
                return Err(vec![Diagnostic::new(Code::Initialization, format!("no steady state found: Newton's method stalled with residual {f0:.3e}")).with_help("give start values closer to an equilibrium, or linearise at the initial point instead")]);
            }
        }
    }
    Err(vec![Diagnostic::new(
        Code::Initialization,
        "no steady state found in 100 Newton iterations",
    )])
}
