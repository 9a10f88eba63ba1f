//! Stability maps: linearise the model over a grid of parameter values and report the
//! largest real part of A's eigenvalues, stability, and the least stable oscillatory
//! mode's frequency at every point (thesis Figs 2.5 and 2.6). Grid points run in
//! parallel (rayon).
//!
//! Fast path: when the varied parameters do not change the model's structure (probed by
//! flattening at the first, middle and last grid points: same variables, equations,
//! start values), the model is built and compiled once per worker and each point only
//! sets the parameters (derived ones recomputed from their bindings), initialises and
//! linearises. Otherwise every point flattens the model with its overrides.
//!
//! A point that fails (initialisation, a parameter outside its `min`/`max`, a singular
//! linearisation, anything) does not stop the map: it becomes a row of NaN with its
//! error ([`Point::error`]), and [`failed_points_warning`] names the failed points (W303).
//! Only a sweep whose every point fails is an error (the first point's).

use faer::Mat;
use rayon::prelude::*;

use crate::control::{eigen, Mode};
use crate::diagnostics::{Code, Diagnostic};
use crate::driver::{flatten_request, ModelRequest};
use crate::flat::{FlatModel, Value, VarId, Variability};
use crate::linearize::{linearize, steady_state};
use crate::solve::simulate::Simulation;

/// One varied parameter and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub name: String,
    pub values: Vec<f64>,
}

/// The result at one grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// The varied parameters' values, in axis order.
    pub values: Vec<f64>,
    pub max_real: f64,
    pub stable: bool,
    /// Frequency of the least stable oscillatory mode (NaN if A has none).
    pub frequency_hz: f64,
    /// Its damping ratio (NaN if none).
    pub damping_ratio: f64,
    /// All eigenvalues (for root loci).
    pub modes: Vec<Mode>,
    /// Why this point failed (its numbers are then NaN); `None` for a good point.
    pub error: Option<Diagnostic>,
}

impl Point {
    /// The row of a failed point: NaN numbers, not stable, the first error kept.
    pub fn failed(values: &[f64], errors: Vec<Diagnostic>) -> Point {
        let error = errors.into_iter().find(|d| !d.is_warning());
        Point {
            values: values.to_vec(),
            max_real: f64::NAN,
            stable: false,
            frequency_hz: f64::NAN,
            damping_ratio: f64::NAN,
            modes: Vec::new(),
            error: Some(error.unwrap_or_else(|| {
                Diagnostic::new(Code::Solver, "the grid point failed without a message")
            })),
        }
    }
}

/// Parse `NAME=START:STOP:STEP` (the grid includes STOP when the steps land on it).
pub fn parse_axis(text: &str) -> Result<Axis, Diagnostic> {
    let bad = |why: &str| {
        Diagnostic::new(Code::Cli, format!("`--vary {text}`: {why}"))
            .with_help("write NAME=START:STOP:STEP, e.g. --vary V=10:300:5")
    };
    let (name, range) = text.split_once('=').ok_or_else(|| bad("no `=`"))?;
    let parts: Vec<&str> = range.split(':').collect();
    if parts.len() != 3 {
        return Err(bad("the range needs three numbers START:STOP:STEP"));
    }
    let num = |s: &str| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| bad(&format!("`{s}` is not a number")))
    };
    let (start, stop, step) = (num(parts[0])?, num(parts[1])?, num(parts[2])?);
    if !(start.is_finite() && stop.is_finite() && step.is_finite())
        || step == 0.0
        || (stop - start) * step < 0.0
    {
        return Err(bad("STEP must be non-zero and lead from START to STOP"));
    }
    let n = ((stop - start) / step + 1e-9).floor() as i64 + 1;
    if n > 10_000_000 {
        return Err(bad("more than 10 million points"));
    }
    let values = (0..n).map(|k| start + k as f64 * step).collect();
    Ok(Axis {
        name: name.trim().to_string(),
        values,
    })
}

/// All grid points (the product of the axes, last axis fastest).
pub fn grid(axes: &[Axis]) -> Vec<Vec<f64>> {
    let mut out = vec![Vec::new()];
    for a in axes {
        let mut next = Vec::with_capacity(out.len() * a.values.len());
        for p in &out {
            for v in &a.values {
                let mut q = p.clone();
                q.push(*v);
                next.push(q);
            }
        }
        out = next;
    }
    out
}

/// Linearise at every grid point (in parallel) and analyse A. Failed points are rows
/// with their error; `Err` only if every point failed (the first point's errors) or the
/// model itself is broken (a syntax or name error at the first point).
pub fn sweep(
    base: &ModelRequest,
    axes: &[Axis],
    steady: bool,
) -> Result<Vec<Point>, Vec<Diagnostic>> {
    let points = grid(axes);
    // Check the model once, so a broken model gives one error, not one per point.
    if let Err(errors) = point(
        base,
        axes,
        &points.first().cloned().unwrap_or_default(),
        steady,
    ) {
        if errors
            .iter()
            .all(|d| d.is_warning() || is_model_wide(d.code))
        {
            return Err(errors);
        }
    }
    let results = match Parametric::probe(base, axes, &points) {
        Some(plan) => sweep_parametric(&plan, base, axes, &points, steady),
        None => each_flattening(base, axes, &points, steady),
    }?;
    collect(&points, results)
}

/// Errors that no parameter value causes or cures: syntax, names, the command line.
fn is_model_wide(code: Code) -> bool {
    let s = code.as_str();
    s.starts_with("E0") || s.starts_with("E1") || s.starts_with("E9")
}

/// The points with failures as NaN rows; the first point's errors if all failed.
fn collect(
    points: &[Vec<f64>],
    results: Vec<Result<Point, Vec<Diagnostic>>>,
) -> Result<Vec<Point>, Vec<Diagnostic>> {
    if !results.is_empty() && results.iter().all(Result::is_err) {
        return Err(results
            .into_iter()
            .next()
            .and_then(Result::err)
            .unwrap_or_default());
    }
    Ok(points
        .iter()
        .zip(results)
        .map(|(values, r)| r.unwrap_or_else(|e| Point::failed(values, e)))
        .collect())
}

/// W303 naming the failed points (the first few, their codes, and the first error's
/// message), or `None` if every point succeeded.
pub fn failed_points_warning(axes: &[Axis], points: &[Point]) -> Option<Diagnostic> {
    const SHOWN: usize = 5;
    let failed: Vec<&Point> = points.iter().filter(|p| p.error.is_some()).collect();
    let first = failed.first()?;
    let names: Vec<String> = failed
        .iter()
        .take(SHOWN)
        .map(|p| {
            let at: Vec<String> = axes
                .iter()
                .zip(&p.values)
                .map(|(a, v)| format!("{} = {}", a.name, crate::flatten::format_number(*v)))
                .collect();
            let code = p.error.as_ref().map_or("?", |d| d.code.as_str());
            format!("{} ({code})", at.join(", "))
        })
        .collect();
    let more = if failed.len() > SHOWN {
        format!(", and {} more", failed.len() - SHOWN)
    } else {
        String::new()
    };
    let mut d = Diagnostic::new(
        Code::SweepPointFailed,
        format!(
            "{} of {} grid points failed: {}{more}; their rows hold NaN and the code in the `error` column",
            failed.len(),
            points.len(),
            names.join("; ")
        ),
    );
    if let Some(e) = &first.error {
        d = d.note(format!(
            "the first failure: {}[{}]: {}",
            e.severity(),
            e.code,
            e.message
        ));
    }
    Some(
        d.with_help(
            "run `oleo linearize` with the point's --param values to see its error in full",
        ),
    )
}

/// The slow path: every grid point flattens and builds the model anew (public as the
/// reference the fast path is tested against). Failed points are rows with their error.
pub fn sweep_flattening(
    base: &ModelRequest,
    axes: &[Axis],
    points: &[Vec<f64>],
    steady: bool,
) -> Result<Vec<Point>, Vec<Diagnostic>> {
    let results = each_flattening(base, axes, points, steady)?;
    collect(points, results)
}

/// Every point through [`point`], in parallel.
fn each_flattening(
    base: &ModelRequest,
    axes: &[Axis],
    points: &[Vec<f64>],
    steady: bool,
) -> Result<Vec<Result<Point, Vec<Diagnostic>>>, Vec<Diagnostic>> {
    // Flattening recurses with the model's depth: give the workers room.
    let pool = rayon::ThreadPoolBuilder::new()
        .stack_size(256 << 20)
        .build()
        .map_err(|e| {
            vec![Diagnostic::new(
                Code::Solver,
                format!("cannot start worker threads: {e}"),
            )]
        })?;
    Ok(pool.install(|| {
        points
            .par_iter()
            .map(|values| point(base, axes, values, steady))
            .collect()
    }))
}

/// Whether [`sweep`] can take the fast path for these axes (the structure probe passes).
pub fn is_parametric(base: &ModelRequest, axes: &[Axis]) -> bool {
    Parametric::probe(base, axes, &grid(axes)).is_some()
}

/// A model whose structure does not depend on the varied parameters.
struct Parametric {
    flat: FlatModel,
    /// The flat variable of each axis.
    axis_vars: Vec<VarId>,
    /// Parameters with a binding, in the flat model (recomputed at every point).
    derived: Vec<VarId>,
}

impl Parametric {
    /// Flatten at the first, middle and last grid points; `None` (use the slow path) if
    /// an axis is not a scalar parameter or the structure differs between them.
    fn probe(base: &ModelRequest, axes: &[Axis], points: &[Vec<f64>]) -> Option<Parametric> {
        let picks = [0, points.len() / 2, points.len().saturating_sub(1)];
        let mut flats = Vec::new();
        for &k in &picks {
            let mut req = base.clone();
            for (a, v) in axes.iter().zip(points.get(k)?) {
                req.params
                    .push(format!("{}={}", a.name, crate::flat::format_real(*v)));
            }
            flats.push(flatten_request(&req).1.ok()?);
        }
        let shape = |f: &FlatModel| structure_signature(f);
        let first = shape(&flats[0]);
        if flats[1..].iter().any(|f| shape(f) != first) {
            return None;
        }
        let flat = flats.swap_remove(0);
        let mut axis_vars = Vec::new();
        for a in axes {
            let v = flat.variables.iter().position(|v| v.name == a.name)?;
            if flat.variables[v].variability != Variability::Parameter {
                return None;
            }
            axis_vars.push(v);
        }
        let derived = (0..flat.variables.len())
            .filter(|&v| {
                flat.variables[v].variability == Variability::Parameter
                    && flat.variables[v].binding.is_some()
                    && !axis_vars.contains(&v)
            })
            .collect();
        Some(Parametric {
            flat,
            axis_vars,
            derived,
        })
    }

    /// Whether these parameter values lie within their declared `min`/`max` (E213 is
    /// reported by the slow path, which points at the `--param` text).
    fn within_bounds(&self, params: &[(VarId, f64)]) -> bool {
        let vars = &self.flat.variables;
        let mut current: Vec<Option<f64>> = vars
            .iter()
            .map(|v| v.value.as_ref().and_then(Value::as_f64))
            .collect();
        for &(v, x) in params {
            current[v] = Some(x);
        }
        params.iter().all(|&(v, x)| {
            let bounds = crate::flatten::Bounds::of(&vars[v], &mut |p| current[p]);
            bounds
                .violated(x, crate::flatten::PARAMETER_TOLERANCE)
                .is_none()
        })
    }

    /// Values of every parameter at a grid point: the axes' values, and the bound
    /// parameters re-evaluated from their bindings until nothing changes (chains of
    /// derived parameters settle in as many passes as they are long).
    fn parameter_values(&self, values: &[f64]) -> Option<Vec<(VarId, f64)>> {
        let vars = &self.flat.variables;
        let mut current: Vec<Option<Value>> = vars.iter().map(|v| v.value.clone()).collect();
        for (&v, &x) in self.axis_vars.iter().zip(values) {
            current[v] = Some(Value::Real(x));
        }
        for _pass in 0..=self.derived.len() {
            let mut changed = false;
            for &v in &self.derived {
                let binding = vars[v].binding.as_ref()?;
                let new = crate::eval::eval(binding, &mut |x| {
                    current[x]
                        .clone()
                        .ok_or(crate::eval::EvalError::NotConstant(x))
                })
                .ok()?;
                if current[v].as_ref() != Some(&new) {
                    current[v] = Some(new);
                    changed = true;
                }
            }
            if !changed {
                let mut out: Vec<(VarId, f64)> = Vec::new();
                for v in self.axis_vars.iter().chain(&self.derived) {
                    out.push((*v, current[*v].as_ref()?.as_f64()?));
                }
                return Some(out);
            }
        }
        None
    }
}

/// What must not change for one compiled model to serve every grid point: variables
/// (names, kinds, fixed flags, start values of non-parameters) and equation texts.
fn structure_signature(f: &FlatModel) -> (Vec<String>, Vec<String>, Vec<String>) {
    let starts = crate::solve::dae::start_values(f);
    let vars = f
        .variables
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let start = if v.variability == Variability::Parameter {
                String::new()
            } else {
                format!("{:?}", starts[i])
            };
            format!("{} {:?} {:?} {start}", v.name, v.variability, v.fixed)
        })
        .collect();
    let eqs = f.equations.iter().map(|e| f.equation_text(e, "")).collect();
    let init = f
        .initial_equations
        .iter()
        .map(|e| f.equation_text(e, ""))
        .collect();
    (vars, eqs, init)
}

/// The fast path: one compiled model per worker, re-parameterised at every point. A
/// point that fails here (a parameter outside its bounds, or a point where the
/// start-point choices of the build do not hold) is run again through the slow path,
/// which either succeeds or reports the point's own error. If the model cannot be
/// compiled at all, every point takes the slow path.
fn sweep_parametric(
    plan: &Parametric,
    base: &ModelRequest,
    axes: &[Axis],
    points: &[Vec<f64>],
    steady: bool,
) -> Result<Vec<Result<Point, Vec<Diagnostic>>>, Vec<Diagnostic>> {
    let Ok(probe) = Simulation::new(&plan.flat) else {
        return each_flattening(base, axes, points, steady);
    };
    // The variables of the built DAE's model, by the flat model's names.
    let index: std::collections::HashMap<&str, VarId> = probe
        .dae
        .model
        .variables
        .iter()
        .enumerate()
        .map(|(i, v)| (v.name.as_str(), i))
        .collect();
    let dae_var = |v: VarId| index.get(plan.flat.variables[v].name.as_str()).copied();
    let t0 = plan.flat.experiment.start_time.unwrap_or(0.0);
    let pool = rayon::ThreadPoolBuilder::new()
        .stack_size(64 << 20)
        .build()
        .map_err(|e| {
            vec![Diagnostic::new(
                Code::Solver,
                format!("cannot start worker threads: {e}"),
            )]
        })?;
    let fast: Vec<Result<Point, ()>> = pool.install(|| {
        points
            .par_iter()
            .map_init(
                || Simulation::new(&plan.flat).ok(),
                |sim, values| {
                    let sim = sim.as_mut().ok_or(())?;
                    let params = plan.parameter_values(values).ok_or(())?;
                    if !plan.within_bounds(&params) {
                        return Err(());
                    }
                    let mapped: Vec<(VarId, f64)> = params
                        .iter()
                        .filter_map(|&(v, x)| dae_var(v).map(|d| (d, x)))
                        .collect();
                    sim.set_parameters(&mapped).map_err(|_| ())?;
                    let mut op = sim.initialize(t0).map_err(|_| ())?;
                    if steady {
                        op = steady_state(&mut sim.dae, &op).map_err(|_| ())?;
                    }
                    let lin = linearize(&mut sim.dae, &op, &[], &[]).map_err(|_| ())?;
                    analyse(values, &lin.a).map_err(|_| ())
                },
            )
            .collect()
    });
    // The points the fast path could not do, again through the slow path.
    Ok(pool.install(|| {
        fast.into_par_iter()
            .zip(points.par_iter())
            .map(|(r, values)| match r {
                Ok(p) => Ok(p),
                Err(()) => point(base, axes, values, steady),
            })
            .collect()
    }))
}

/// The request for one grid point: the base model with the axes' values as `--param`s
/// (flattening it again gives the sources its diagnostics point into).
pub fn point_request(base: &ModelRequest, axes: &[Axis], values: &[f64]) -> ModelRequest {
    let mut req = base.clone();
    for (a, v) in axes.iter().zip(values) {
        req.params
            .push(format!("{}={}", a.name, crate::flat::format_real(*v)));
    }
    req
}

/// Linearise (and analyse) one grid point, flattening the model with its values.
fn point(
    base: &ModelRequest,
    axes: &[Axis],
    values: &[f64],
    steady: bool,
) -> Result<Point, Vec<Diagnostic>> {
    let req = point_request(base, axes, values);
    let at = |d: Vec<Diagnostic>| {
        let names: Vec<String> = axes
            .iter()
            .zip(values)
            .map(|(a, v)| format!("{} = {v}", a.name))
            .collect();
        d.into_iter()
            .map(|x| {
                if is_model_wide(x.code) {
                    x
                } else {
                    x.note(format!("at the grid point {}", names.join(", ")))
                }
            })
            .collect::<Vec<_>>()
    };
    let (_, flat) = flatten_request(&req);
    let flat = flat.map_err(at)?;
    let mut sim = Simulation::new(&flat).map_err(at)?;
    let mut op = sim
        .initialize(flat.experiment.start_time.unwrap_or(0.0))
        .map_err(at)?;
    if steady {
        op = steady_state(&mut sim.dae, &op).map_err(at)?;
    }
    let lin = linearize(&mut sim.dae, &op, &[], &[]).map_err(at)?;
    analyse(values, &lin.a).map_err(at)
}

/// The stability numbers of A at one grid point.
fn analyse(values: &[f64], a: &[Vec<f64>]) -> Result<Point, Vec<Diagnostic>> {
    let n = a.len();
    let a = Mat::<f64>::from_fn(n, n, |i, j| a[i][j]);
    let modes = eigen(&a).map_err(|e| {
        vec![Diagnostic::new(
            Code::Evaluation,
            format!("eigenvalues: {e:?}"),
        )]
    })?;
    let max_real = modes
        .iter()
        .map(|m| m.real)
        .fold(f64::NEG_INFINITY, f64::max);
    let least = modes.iter().filter(|m| m.is_oscillatory()).max_by(|x, y| {
        x.real
            .partial_cmp(&y.real)
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    Ok(Point {
        values: values.to_vec(),
        max_real: if n == 0 { f64::NEG_INFINITY } else { max_real },
        stable: n == 0 || max_real < 0.0,
        frequency_hz: least.map(|m| m.frequency_hz).unwrap_or(f64::NAN),
        damping_ratio: least.map(|m| m.damping_ratio).unwrap_or(f64::NAN),
        modes,
        error: None,
    })
}
