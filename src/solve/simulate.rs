//! The simulation run: build, initialise, integrate with IDA, handle events, stream
//! output rows to a sink.
//!
//! Events: relations that change during integration are zero crossings (IDA root
//! finding). At a root the relations are re-evaluated, `when` clauses whose condition
//! became true fire (assigning discrete variables, re-initialising states), discrete
//! definitions are re-evaluated, algebraic variables are made consistent again (IDA's
//! `calc_ic`), and this repeats until nothing changes (event iteration).

use std::cell::OnceCell;

use crate::diagnostics::{Code, Diagnostic};
use crate::expr::{NodeId, RelOp};
use crate::flat::{self, FlatModel};

use super::dae::{Action, Dae};
use super::guard::Guard;
pub use super::guard::{CheckBounds, DEFAULT_MAX_ABS};
use super::ida::{AbsTol, IcMode, Ida, IdaError, IdaOptions, LinearSolver, Step, TaskMode};
use super::init;
use super::runtime::{Compiled, Frozen, PreSource, System};
use super::sparse_newton::{LinearPath, NewtonMatrix};

/// Settings of one run.
#[derive(Debug, Clone)]
pub struct SimOptions {
    pub start: f64,
    pub stop: f64,
    pub interval: f64,
    pub tolerance: f64,
    pub linear_solver: LinearSolver,
    /// Variables leaving their `min`/`max`: warn (W301), stop (E306) or ignore.
    pub check_bounds: CheckBounds,
    /// Divergence (E305) beyond this many nominal units (non-finite values always).
    pub max_abs: f64,
}

impl SimOptions {
    /// Defaults from the model's `experiment` annotation, overridden where given.
    pub fn from_experiment(
        ex: &flat::Experiment,
        stop: Option<f64>,
        interval: Option<f64>,
        tolerance: Option<f64>,
    ) -> SimOptions {
        let start = ex.start_time.unwrap_or(0.0);
        let stop = stop.or(ex.stop_time).unwrap_or(1.0);
        let interval = interval.or(ex.interval).unwrap_or((stop - start) / 500.0);
        SimOptions {
            start,
            stop,
            interval,
            tolerance: tolerance.or(ex.tolerance).unwrap_or(1e-6),
            linear_solver: LinearSolver::Auto,
            check_bounds: CheckBounds::default(),
            max_abs: DEFAULT_MAX_ABS,
        }
    }
}

/// Where result rows go.
pub trait Sink {
    fn header(&mut self, names: &[String]) -> Result<(), Diagnostic>;
    fn row(&mut self, t: f64, values: &[f64]) -> Result<(), Diagnostic>;
    /// Progress: the solver reached `t`.
    fn progress(&mut self, _t: f64) {}
}

/// Counters of a finished run.
#[derive(Debug, Clone, Default)]
pub struct RunStats {
    pub steps: i64,
    pub residual_evals: i64,
    pub jacobian_evals: i64,
    pub events: usize,
    pub rows: usize,
    pub states: usize,
    pub unknowns: usize,
    pub index: u32,
    /// How many variables left their `min`/`max` (each reported once, W301).
    pub out_of_bounds: usize,
    /// Warnings of the run (W3xx), in the order they arose.
    pub warnings: Vec<Diagnostic>,
    /// Informational messages (e.g. the model called `terminate()`).
    pub notes: Vec<String>,
}

/// A prepared simulation (built and compiled, not yet initialised).
pub struct Simulation {
    pub dae: Dae,
    /// The state after initialisation, then after the last completed run.
    pub last_state: Option<OperatingState>,
    /// Warnings of the last initialisation (W202 start values taken as initial
    /// conditions, W203 redundant ones dropped); `run` reports them with its own.
    pub init_warnings: Vec<Diagnostic>,
    init: init::InitProblem,
    sys: Option<System>,
    when_nodes: Vec<(usize, usize)>,
    action_nodes: Vec<NodeId>,
    n_outputs: usize,
    /// The output projection's matrix, analysed at the first output row.
    projection: OnceCell<Option<Projection>>,
    /// Per jump counter: the crossing indices of its lower and upper relation.
    jump_crossings: Vec<(Option<usize>, Option<usize>)>,
    /// Whether explicit algebraic unknowns were eliminated (kept for a rebuild).
    eliminate: bool,
    /// The selection quality below which the run re-selects its states (lowered after a
    /// re-selection that could not do better, so it is not retried at every step).
    reselect_below: f64,
}

/// A watched state selection is replaced when its chosen columns keep less than this
/// share of the level's Jacobian volume (`|det B| / sqrt(det J Jᵀ)`, 1 at best; a
/// pendulum's `|x| / L` when `x` is the dummy).
const RESELECT_BELOW: f64 = 0.1;

const WHEN: &str = "when";
const ACTIONS: &str = "actions";
const CHECKS: &str = "checks";
const DISCRETE: &str = "discrete";
const OUTPUTS: &str = "outputs";
const INITIAL: &str = "initial";
const INITIAL_DISCRETE: &str = "initial-discrete";
const JUMP_ARGS: &str = "jump arguments";
const JUMP_RELATIONS: &str = "jump relations";
const SELECTION: &str = "state selection";

impl Simulation {
    /// Build and compile a flat model, with the explicit algebraic unknowns eliminated
    /// (unless the environment sets `OLEO_ELIMINATE=0`, for comparison and debugging).
    pub fn new(flat: &FlatModel) -> Result<Simulation, Vec<Diagnostic>> {
        let eliminate = std::env::var("OLEO_ELIMINATE").map_or(true, |v| v != "0");
        Simulation::with_elimination(flat, eliminate)
    }

    /// Build and compile a flat model; `eliminate` solves the explicit algebraic
    /// unknowns symbolically so that IDA integrates only the rest (see `eliminate`).
    pub fn with_elimination(
        flat: &FlatModel,
        eliminate: bool,
    ) -> Result<Simulation, Vec<Diagnostic>> {
        Simulation::selecting_at(flat, eliminate, None)
    }

    /// Build and compile with the dummy derivatives chosen at `at` (a value per model
    /// variable; `None`: the start values), see [`Dae::build_selecting_at`].
    fn selecting_at(
        flat: &FlatModel,
        eliminate: bool,
        at: Option<&[f64]>,
    ) -> Result<Simulation, Vec<Diagnostic>> {
        let mut dae = Dae::build_selecting_at(flat, at)?;
        if eliminate {
            let start = std::time::Instant::now();
            super::eliminate::eliminate_algebraic(&mut dae);
            crate::timing::record("eliminate", start);
        }
        let start = std::time::Instant::now();
        let mut when_nodes = Vec::new();
        let mut conds = Vec::new();
        let mut action_nodes = Vec::new();
        for (w, clause) in dae.whens.iter().enumerate() {
            for (b, (c, acts)) in clause.branches.iter().enumerate() {
                when_nodes.push((w, b));
                conds.push(*c);
                action_nodes.extend(acts.iter().filter_map(Action::node));
            }
        }
        let checks: Vec<NodeId> = dae.checks.iter().map(|c| c.condition).collect();
        let discrete: Vec<NodeId> = dae.discrete_defs.iter().map(|d| d.1).collect();
        let outputs: Vec<NodeId> = dae.outputs.iter().map(|o| o.1).collect();
        let mut initial: Vec<NodeId> = dae.initial.iter().map(|i| i.node).collect();
        initial.extend(dae.default_starts.iter().map(|d| d.1));
        initial.extend(dae.parameter_starts.iter().map(|d| d.1));
        let initial_discrete: Vec<NodeId> = dae.initial_discrete.iter().map(|d| d.1).collect();
        let extra = vec![
            (WHEN, conds),
            (ACTIONS, action_nodes.clone()),
            (CHECKS, checks),
            (DISCRETE, discrete),
            (OUTPUTS, outputs.clone()),
            (INITIAL, initial),
            (INITIAL_DISCRETE, initial_discrete),
            (
                super::runtime::DEFINITIONS,
                dae.definitions.iter().map(|d| d.0).collect(),
            ),
            (JUMP_ARGS, dae.jumps.iter().map(|j| j.arg).collect()),
            (
                JUMP_RELATIONS,
                dae.jumps.iter().flat_map(|j| [j.lower, j.upper]).collect(),
            ),
            (
                SELECTION,
                dae.selection_levels
                    .iter()
                    .flat_map(|l| l.entries.iter().map(|e| e.2))
                    .collect(),
            ),
        ];
        let compiled = Compiled::new(&mut dae, &extra).map_err(|e| {
            vec![Diagnostic::new(
                Code::Unsupported,
                format!("not supported yet: {e}"),
            )]
        })?;
        let known = compiled.known_from(&dae.known_start);
        let pre = compiled
            .pre_sources
            .iter()
            .map(|p| match p {
                PreSource::Y(i) => dae.y_start[*i],
                PreSource::Known(v) => dae.known_start[*v],
            })
            .collect();
        let held = vec![false; compiled.crossings.len()];
        let mut sys = System::new(
            compiled,
            known,
            pre,
            Frozen {
                held,
                initial: true,
                lambda: None,
            },
        );
        if !dae.model.functions.is_empty() {
            let interp = super::functions::Interpreter::new(&dae.model, dae.graph.functions());
            sys.functions = Some(std::rc::Rc::new(interp));
        }
        let start = crate::timing::record("compile", start);
        let init = init::prepare(&mut dae, &sys)?;
        crate::timing::record("init-setup", start);
        let jump_crossings = dae
            .jumps
            .iter()
            .map(|j| {
                (
                    dae.graph.crossing_of(j.lower),
                    dae.graph.crossing_of(j.upper),
                )
            })
            .collect();
        Ok(Simulation {
            eliminate,
            reselect_below: RESELECT_BELOW,
            jump_crossings,
            last_state: None,
            init_warnings: Vec::new(),
            n_outputs: outputs.len(),
            dae,
            init,
            sys: Some(sys),
            when_nodes,
            action_nodes,
            projection: OnceCell::new(),
        })
    }

    /// Consistent initial values at `t0`, with event iteration; leaves `sys` ready to
    /// integrate (pre values set, `initial()` false) and records the state.
    fn initialize_system(
        &mut self,
        sys: &mut System,
        t0: f64,
    ) -> Result<(Vec<f64>, Vec<f64>), Vec<Diagnostic>> {
        let n = self.dae.y.len();
        let mut y = self.dae.y_start.clone();
        let mut yp = vec![0.0; n];
        let mut last_held: Option<Vec<bool>> = None;
        // Values assigned at initialisation from parameters and time alone (most are)
        // are right before the first solve; the rest are corrected in the loop.
        self.update_initial_discrete(sys, t0, &y, &yp);
        for _ in 0..20 {
            let held = sys
                .relations_live(t0, &y, &yp)
                .unwrap_or_else(|_| sys.frozen.held.clone());
            sys.frozen.held = held.clone();
            if let Err(e) = init::solve(&self.init, &self.dae, sys, t0, &mut y, &mut yp) {
                return Err(self.definition_failure(sys, t0, &y, &yp).unwrap_or(e));
            }
            // Discrete values set at initialisation (initial algorithms and equations),
            // in order, the jump counters, then the discrete definitions; the continuous
            // system again if any of them changed.
            let assigned = self.update_initial_discrete(sys, t0, &y, &yp);
            let jumped = self.update_jumps(sys, t0, &y, &yp, None);
            let defined = self.update_discrete(sys, t0, &y, &yp);
            let now = sys
                .relations_live(t0, &y, &yp)
                .unwrap_or_else(|_| held.clone());
            if now == held && last_held.as_ref() == Some(&now) && !assigned && !jumped && !defined {
                break;
            }
            sys.frozen.held = now.clone();
            last_held = Some(now);
        }
        if let Some(e) = self.definition_failure(sys, t0, &y, &yp) {
            return Err(e);
        }
        let mut warnings = self.init.warnings.clone();
        warnings.extend(init::check_dropped(
            &self.init, &self.dae, sys, t0, &y, &yp,
        )?);
        self.init_warnings = warnings;
        sys.frozen.initial = false;
        self.set_pre(sys, &y);
        self.last_state = Some(OperatingState::capture(sys, t0, &y, &yp));
        Ok((y, yp))
    }

    /// An eliminated unknown that is not finite at the start, as the initialisation
    /// error naming its equation (what the residual of that equation gave before it was
    /// eliminated).
    fn definition_failure(
        &self,
        sys: &mut System,
        t0: f64,
        y: &[f64],
        yp: &[f64],
    ) -> Option<Vec<Diagnostic>> {
        let (k, value) = sys.failed_definition(t0, y, yp)?;
        let (_, origin) = self.dae.definitions.get(k)?;
        let what = self.dae.describe_origin(origin);
        let mut d = Diagnostic::new(
            Code::Initialization,
            format!(
                "the equations cannot be evaluated at the start values: `{what}` gives {value}"
            ),
        );
        if let Some(span) = self.dae.origin_span(origin) {
            d = d.at(span);
        }
        Some(vec![d.with_help("give start values that keep every expression defined (no division by zero, no sqrt/log of negatives)")])
    }

    /// Initialise only (no integration): the consistent initial point.
    pub fn initialize(&mut self, t0: f64) -> Result<OperatingState, Vec<Diagnostic>> {
        let Some(mut sys) = self.sys.take() else {
            return Err(vec![Diagnostic::new(
                Code::Solver,
                "this simulation has already run",
            )]);
        };
        let r = self.initialize_system(&mut sys, t0);
        self.sys = Some(sys);
        r?;
        self.last_state.clone().ok_or_else(|| {
            vec![Diagnostic::new(
                Code::Initialization,
                "no state after initialisation",
            )]
        })
    }

    /// Solve the initialisation's Newton systems dense or sparse (by default by size):
    /// tests check that the two agree.
    pub fn set_init_linear_path(&mut self, path: LinearPath) -> Result<(), Diagnostic> {
        self.init
            .set_linear_path(path)
            .map_err(|e| Diagnostic::new(Code::Initialization, e))
    }

    /// Give parameters new values and make the simulation ready to initialise again (a
    /// parameter sweep reuses one compiled model). `values` are (variable of
    /// `dae.model`, value); the caller is responsible for the values being consistent
    /// (derived parameters recomputed) and for the model's structure not depending on
    /// them (sizes, branches, fixed start values are fixed when the model is built).
    pub fn set_parameters(&mut self, values: &[(flat::VarId, f64)]) -> Result<(), Diagnostic> {
        let Some(sys) = self.sys.as_mut() else {
            return Err(Diagnostic::new(
                Code::Solver,
                "this simulation has already run",
            ));
        };
        for &(v, x) in values {
            if let Some(slot) = self.dae.known_start.get_mut(v) {
                *slot = x;
            }
            set_known(sys, v, x);
        }
        sys.frozen.initial = true;
        sys.frozen.held = vec![false; sys.frozen.held.len()];
        let pre: Vec<f64> = sys
            .compiled
            .pre_sources
            .iter()
            .map(|p| match p {
                PreSource::Y(i) => self.dae.y_start.get(*i).copied().unwrap_or(0.0),
                PreSource::Known(v) => self.dae.known_start.get(*v).copied().unwrap_or(0.0),
            })
            .collect();
        sys.set_pre(&pre);
        self.last_state = None;
        Ok(())
    }

    /// Names of the output columns (after `time`).
    pub fn output_names(&self) -> Vec<String> {
        self.dae.outputs.iter().map(|o| o.0.clone()).collect()
    }

    /// Initialise and integrate, streaming rows to `sink`. On failure the errors come
    /// with the warnings the run had issued so far.
    pub fn run(
        &mut self,
        opts: &SimOptions,
        sink: &mut dyn Sink,
    ) -> Result<RunStats, Vec<Diagnostic>> {
        let mut stats = RunStats::default();
        match self.run_into(opts, sink, &mut stats) {
            Ok(()) => Ok(stats),
            Err(mut errors) => {
                errors.append(&mut stats.warnings);
                Err(errors)
            }
        }
    }

    fn run_into(
        &mut self,
        opts: &SimOptions,
        sink: &mut dyn Sink,
        stats: &mut RunStats,
    ) -> Result<(), Vec<Diagnostic>> {
        let Some(mut sys) = self.sys.take() else {
            return Err(vec![Diagnostic::new(
                Code::Solver,
                "this simulation has already run",
            )]);
        };
        let valid = opts.stop > opts.start && opts.interval > 0.0 && opts.interval.is_finite();
        if !valid {
            return Err(vec![Diagnostic::new(Code::Cli, format!("need stop time > start time and a positive interval (got start {}, stop {}, interval {})", opts.start, opts.stop, opts.interval))]);
        }
        let t0 = opts.start;
        let start = std::time::Instant::now();
        let (mut y, mut yp) = self.initialize_system(&mut sys, t0)?;
        let start = crate::timing::record("init", start);
        let mut when_prev = self.when_values(&mut sys, t0, &y, &yp);
        sink.header(&self.output_names()).map_err(|d| vec![d])?;
        stats.states = self.dae.visible_states().len();
        stats.unknowns = (0..self.dae.y.len())
            .filter(|&i| !self.dae.is_hidden(i))
            .count();
        stats.index = self.dae.index;
        stats.warnings.extend(self.init_warnings.iter().cloned());
        let mut guard = Guard::new(&self.dae, opts.check_bounds, opts.max_abs, opts.tolerance);

        let ida_opts = self.ida_options(opts);
        let n = self.dae.y.len();
        // Give algebraic entries their derivatives too (IDA's predictor uses y' of every
        // component): solve the equations a small step ahead and difference.
        let h = 1e-7 * opts.interval.min(opts.stop - t0);
        let ahead: Vec<f64> = (0..n)
            .map(|i| {
                if self.dae.y[i].differential {
                    y[i] + h * yp[i]
                } else {
                    y[i]
                }
            })
            .collect();
        let (ya, _) = project(&self.dae, &mut sys, &self.projection, t0 + h, &ahead, &yp);
        for i in 0..n {
            if !self.dae.y[i].differential {
                let d = (ya[i] - y[i]) / h;
                if d.is_finite() {
                    yp[i] = d;
                }
            }
        }
        let max_steps = ida_opts.max_steps;
        let mut ida =
            Ida::new(sys, t0, &y, &yp, &ida_opts).map_err(|e| vec![self.ida_failure(&e, t0)])?;
        // `sample(start, ...)` is due at its start: conditions true now fire at once.
        let mut idx = 0;
        for clause in &self.dae.whens {
            for sampled in &clause.sampled {
                if *sampled {
                    when_prev[idx] = false;
                }
                idx += 1;
            }
        }
        // One event iteration at the start with `initial()` false, as after any event:
        // discrete equations that read `initial()` (`startForward = ... or initial() and
        // v > 0` in the MSL friction) take their values for the run before the first row,
        // as Dymola records them. It returns at once when nothing changes.
        self.handle_event(&mut ida, t0, &mut y, &mut yp, &mut when_prev, &[], stats)?;
        guard
            .check_y(&self.dae, t0, &y, &mut stats.warnings)
            .map_err(|d| vec![d])?;
        let s = ida.system_mut();
        self.check_asserts(s, t0, &y, &yp, stats)?;
        self.emit(s, t0, &y, &yp, sink, stats, &mut guard)?;

        // IDA steps one at a time, so that every accepted step is checked (bounds,
        // divergence); output instants the step passed are interpolated (IDAGetDky, what
        // IDA's own normal mode does).
        let n_out = ((opts.stop - t0) / opts.interval + 1e-9).floor() as usize;
        let mut k = 1;
        // The solver's time, and whether a step was taken since the last restart (only
        // then can the step's polynomial be interpolated).
        let mut t_solver = t0;
        let mut stepped = false;
        let mut steps_since_output = 0i64;
        let (mut yv, mut ypv) = (vec![0.0; n], vec![0.0; n]);
        // An output instant that the last step ended on (within rounding) waits for the
        // next step: if that finds an event at the same instant, the row shows the values
        // after it (as for any event at an output instant); otherwise the row is these
        // values at the step's end. (output index, the step's end, y, y').
        let mut held_row: Option<(usize, f64, Vec<f64>, Vec<f64>)> = None;
        while k <= n_out + 1 {
            let target = if k <= n_out {
                t0 + k as f64 * opts.interval
            } else {
                opts.stop
            };
            if k > n_out
                && (target - (t0 + n_out as f64 * opts.interval)).abs()
                    <= 1e-12 * target.abs().max(1.0)
            {
                break;
            }
            let at_stop = t_solver >= opts.stop;
            let held_here = held_row.as_ref().filter(|h| h.0 == k).map(|h| h.1);
            let hold = stepped
                && !at_stop
                && held_here.is_none()
                && target <= t_solver
                && t_solver - target <= 1e-10 * target.abs().max(1.0);
            if hold {
                held_row = Some((k, t_solver, ida.y().to_vec(), ida.yp().to_vec()));
            }
            let wait = hold || held_here == Some(t_solver);
            if stepped && !wait && (target <= t_solver || at_stop) {
                let t = target.min(t_solver);
                if let Some((_, _, hy, hyp)) = held_row.take().filter(|h| h.0 == k) {
                    yv.copy_from_slice(&hy);
                    ypv.copy_from_slice(&hyp);
                } else if t == t_solver {
                    yv.copy_from_slice(ida.y());
                    ypv.copy_from_slice(ida.yp());
                } else {
                    ida.dky(t, 0, &mut yv)
                        .and_then(|()| ida.dky(t, 1, &mut ypv))
                        .map_err(|e| vec![self.ida_failure(&e, t)])?;
                }
                sink.progress(t);
                let s = ida.system_mut();
                self.check_asserts(s, t, &yv, &ypv, stats)?;
                self.emit(s, t, &yv, &ypv, sink, stats, &mut guard)?;
                steps_since_output = 0;
                k += 1;
                continue;
            }
            // The last step's end, once the output instants inside it are written (so a
            // failure there keeps every row before it).
            if stepped {
                guard
                    .check_y(&self.dae, t_solver, ida.y(), &mut stats.warnings)
                    .map_err(|d| vec![d])?;
                // Dynamic state selection: the chosen dummies have become ill-conditioned
                // here (a pendulum passing where its state coordinate stops determining
                // the other): rebuild with a selection made at this point and go on.
                let (yn, ypn) = (ida.y().to_vec(), ida.yp().to_vec());
                let quality = self.selection_quality(ida.system_mut(), t_solver, &yn, &ypn);
                if quality < self.reselect_below {
                    // A row waiting on this step's end is written first (its layout).
                    if let Some((_, th, hy, hyp)) = held_row.take() {
                        let s = ida.system_mut();
                        self.check_asserts(s, th, &hy, &hyp, stats)?;
                        self.emit(s, target, &hy, &hyp, sink, stats, &mut guard)?;
                        k += 1;
                    }
                    ida = self.reselect(ida, t_solver, quality, opts, &mut guard, stats)?;
                    let n = self.dae.y.len();
                    yv.resize(n, 0.0);
                    ypv.resize(n, 0.0);
                    let (yn, ypn) = (ida.y().to_vec(), ida.yp().to_vec());
                    when_prev = self.when_values(ida.system_mut(), t_solver, &yn, &ypn);
                    stepped = false;
                    continue;
                }
            }
            let step = match ida.solve(target, TaskMode::OneStep) {
                Ok(_) if steps_since_output >= max_steps => {
                    let e = ida.too_much_work();
                    return Err(vec![self.solver_failure(&e, &guard, t0, ida.y(), ida.yp())]);
                }
                Ok(step) => step,
                Err(e) => return Err(vec![self.solver_failure(&e, &guard, t0, ida.y(), ida.yp())]),
            };
            steps_since_output += 1;
            match step {
                Step::Reached(t) | Step::Stopped(t) => {
                    t_solver = t;
                    stepped = true;
                }
                Step::Root(t, dirs) => {
                    // An output instant within rounding of the event is the event's: its
                    // row shows the values after it (IDA locates a root to about 1e-14
                    // relative, on either side of an instant that equals it exactly).
                    let same_instant = 1e-10 * t.abs().max(1.0);
                    // Output instants before the event, from this step's polynomial.
                    while k <= n_out {
                        let tk = t0 + k as f64 * opts.interval;
                        if tk >= t - same_instant {
                            break;
                        }
                        if let Some((_, _, hy, hyp)) = held_row.take().filter(|h| h.0 == k) {
                            // The instant the previous step ended on: no event there.
                            yv.copy_from_slice(&hy);
                            ypv.copy_from_slice(&hyp);
                        } else {
                            ida.dky(tk, 0, &mut yv)
                                .and_then(|()| ida.dky(tk, 1, &mut ypv))
                                .map_err(|e| vec![self.ida_failure(&e, tk)])?;
                        }
                        let s = ida.system_mut();
                        self.check_asserts(s, tk, &yv, &ypv, stats)?;
                        self.emit(s, tk, &yv, &ypv, sink, stats, &mut guard)?;
                        steps_since_output = 0;
                        k += 1;
                    }
                    stats.events += 1;
                    let (mut ye, mut ype) = (ida.y().to_vec(), ida.yp().to_vec());
                    self.handle_event(
                        &mut ida,
                        t,
                        &mut ye,
                        &mut ype,
                        &mut when_prev,
                        &dirs,
                        stats,
                    )?;
                    t_solver = t;
                    stepped = false;
                    guard
                        .check_y(&self.dae, t, &ye, &mut stats.warnings)
                        .map_err(|d| vec![d])?;
                    // An event at an output instant (within rounding, either side): that
                    // row shows the values after it (as IDA's normal mode has it: a root
                    // exactly at the output time is returned first).
                    let target = if k <= n_out {
                        t0 + k as f64 * opts.interval
                    } else {
                        opts.stop
                    };
                    if (target - t).abs() <= same_instant {
                        let s = ida.system_mut();
                        self.check_asserts(s, t, &ye, &ype, stats)?;
                        self.emit_at(s, t, target, &ye, &ype, sink, stats, &mut guard)?;
                        steps_since_output = 0;
                        k += 1;
                    }
                    // A row held for an instant the event has now written is done.
                    held_row = held_row.filter(|h| h.0 >= k);
                }
            }
        }
        crate::timing::record("integrate", start);
        let (tf, yf, ypf) = (t_solver, ida.y().to_vec(), ida.yp().to_vec());
        self.last_state = Some(OperatingState::capture(ida.system(), tf, &yf, &ypf));
        let st = ida.stats();
        stats.steps += st.steps;
        stats.residual_evals += st.residual_evals;
        stats.jacobian_evals += st.jacobian_evals;
        stats.out_of_bounds = guard.violated;
        stats.warnings.extend(solver_warnings(ida.take_warnings()));
        Ok(())
    }

    /// IDA's options for this DAE: per-component absolute tolerances from the nominal
    /// values, the differential/algebraic split.
    fn ida_options(&self, opts: &SimOptions) -> IdaOptions {
        let atol: Vec<f64> = self
            .dae
            .y
            .iter()
            .map(|e| {
                let nominal = self.dae.model.variables[e.var]
                    .nominal
                    .as_ref()
                    .and_then(|x| {
                        crate::eval::eval(x, &mut |_| {
                            Err(crate::eval::EvalError::TimeVarying("var"))
                        })
                        .ok()
                    })
                    .and_then(|v| v.as_f64())
                    .unwrap_or(1.0);
                0.01 * opts.tolerance * nominal.abs().max(1e-12)
            })
            .collect();
        IdaOptions {
            rtol: opts.tolerance,
            atol: AbsTol::PerComponent(atol),
            max_steps: 200_000,
            linear_solver: opts.linear_solver,
            id: Some(self.dae.y.iter().map(|e| e.differential).collect()),
            // Algebraic variables follow the states; leaving them out of the error test
            // halves the steps at tyre-law kinks. Without states they must be in it.
            suppress_alg: self.dae.y.iter().any(|e| e.differential),
            stop_time: Some(opts.stop),
            ..IdaOptions::default()
        }
    }

    /// How well the watched state selection determines its dummy derivatives here: the
    /// smallest, over the watched levels, of `|det B| / sqrt(det J Jᵀ)` (J the level's
    /// Jacobian with respect to its candidates, B the chosen columns; 1 at best, 0 when
    /// singular; by Cauchy-Binet the share of B among all choices). 1 without levels.
    fn selection_quality(&self, sys: &mut System, t: f64, y: &[f64], yp: &[f64]) -> f64 {
        let levels = &self.dae.selection_levels;
        if levels.is_empty() {
            return 1.0;
        }
        let total = levels.iter().map(|l| l.entries.len()).sum();
        let mut values = vec![0.0; total];
        if sys.eval_extra(SELECTION, t, y, yp, &mut values).is_err() {
            return 1.0;
        }
        let mut next = values.into_iter();
        let mut worst = 1.0f64;
        for level in levels {
            let mut jac = vec![vec![0.0; level.names.len()]; level.rows];
            for &(r, c, _) in &level.entries {
                jac[r][c] += next.next().unwrap_or(0.0);
            }
            let chosen: Vec<Vec<f64>> = jac
                .iter()
                .map(|row| level.chosen.iter().map(|&c| row[c]).collect())
                .collect();
            let gram: Vec<Vec<f64>> = jac
                .iter()
                .map(|a| {
                    jac.iter()
                        .map(|b| a.iter().zip(b).map(|(x, y)| x * y).sum())
                        .collect()
                })
                .collect();
            let q = determinant(chosen).abs() / determinant(gram).abs().sqrt();
            if q.is_finite() {
                worst = worst.min(q);
            }
        }
        worst
    }

    /// Replace the DAE by one whose dummy derivatives are chosen at the current point `t`
    /// (the values of every variable and derivative carried over, the algebraic ones
    /// made consistent by IDA), and return the integrator for it.
    fn reselect(
        &mut self,
        mut ida: Ida<System>,
        t: f64,
        quality: f64,
        opts: &SimOptions,
        guard: &mut Guard,
        stats: &mut RunStats,
    ) -> Result<Ida<System>, Vec<Diagnostic>> {
        use std::collections::HashMap;
        let (y, yp) = (ida.y().to_vec(), ida.yp().to_vec());
        let sys = ida.system_mut();
        let mut out = vec![0.0; self.n_outputs];
        let _ = sys.eval_extra(OUTPUTS, t, &y, &yp, &mut out);
        let known = known_by_var(sys);
        // Every model variable's value now, and each (variable, order)'s value.
        let mut at = self.dae.known_start.clone();
        let mut value: HashMap<(usize, u32), f64> = HashMap::new();
        for (&v, x) in self.dae.output_vars.iter().zip(&out) {
            if let Some(slot) = at.get_mut(v) {
                *slot = *x;
            }
            value.insert((v, 0), *x);
        }
        for (&v, &x) in &known {
            if let Some(slot) = at.get_mut(v) {
                *slot = x;
            }
        }
        for (k, e) in self.dae.y.iter().enumerate() {
            value.insert((e.var, e.order), y[k]);
            if e.differential {
                value.insert((e.var, e.order + 1), yp[k]);
            }
            if e.order == 0 {
                if let Some(slot) = at.get_mut(e.var) {
                    *slot = y[k];
                }
            }
        }
        let dummies = |dae: &Dae| -> Vec<String> {
            dae.selection_levels
                .iter()
                .flat_map(|l| l.chosen.iter().map(|&c| l.names[c].clone()))
                .collect()
        };
        let mut next = Simulation::selecting_at(&self.dae.original, self.eliminate, Some(&at))?;
        if dummies(&next.dae) == dummies(&self.dae) || next.output_names() != self.output_names() {
            // No better choice here: go on, and look again only if it degrades further.
            self.reselect_below = quality / 2.0;
            return Ok(ida);
        }
        let Some(mut sys) = next.sys.take() else {
            return Err(vec![Diagnostic::new(
                Code::Solver,
                "internal: the re-selected model has no system",
            )]);
        };
        for (&v, &x) in &known {
            set_known(&mut sys, v, x);
        }
        let ny: Vec<f64> = next
            .dae
            .y
            .iter()
            .map(|e| value.get(&(e.var, e.order)).copied().unwrap_or(0.0))
            .collect();
        let nyp: Vec<f64> = next
            .dae
            .y
            .iter()
            .map(|e| value.get(&(e.var, e.order + 1)).copied().unwrap_or(0.0))
            .collect();
        sys.frozen.initial = false;
        if let Ok(held) = sys.relations_live(t, &ny, &nyp) {
            sys.frozen.held = held;
        }
        next.set_pre(&mut sys, &ny);
        // IDA's counters and warnings restart with the new integrator: keep them.
        let st = ida.stats();
        stats.steps += st.steps;
        stats.residual_evals += st.residual_evals;
        stats.jacobian_evals += st.jacobian_evals;
        stats.warnings.extend(solver_warnings(ida.take_warnings()));
        let states = |dae: &Dae| -> String {
            let names: Vec<&str> = dae
                .visible_states()
                .iter()
                .map(|&i| dae.y[i].name.as_str())
                .collect();
            names.join(", ")
        };
        let (was, now) = (states(&self.dae), states(&next.dae));
        next.last_state = self.last_state.take();
        next.init_warnings = std::mem::take(&mut self.init_warnings);
        *self = next;
        let mut ida = Ida::new(sys, t, &ny, &nyp, &self.ida_options(opts))
            .map_err(|e| vec![self.ida_failure(&e, t)])?;
        let dt = t.abs().max(1.0) * 1e-6;
        ida.calc_ic(IcMode::YaYdpInit, t + dt)
            .map_err(|e| vec![self.ida_failure(&e, t)])?;
        let mut fresh = Guard::new(&self.dae, opts.check_bounds, opts.max_abs, opts.tolerance);
        fresh.carry_over(guard);
        *guard = fresh;
        stats.notes.push(format!(
            "t = {t:.6}: states {now} (were {was}): the constraints no longer determined the others well (share {quality:.3} of the best choice); re-selected there (dynamic state selection)"
        ));
        Ok(ida)
    }

    /// Write one result row (projected onto the equations), after checking it.
    #[allow(clippy::too_many_arguments)]
    fn emit(
        &self,
        sys: &mut System,
        t: f64,
        y: &[f64],
        yp: &[f64],
        sink: &mut dyn Sink,
        stats: &mut RunStats,
        guard: &mut Guard,
    ) -> Result<(), Vec<Diagnostic>> {
        self.emit_at(sys, t, t, y, yp, sink, stats, guard)
    }

    /// [`Simulation::emit`] of the state at `t` as the row of the output instant `row`
    /// (an event within rounding of it: the values after the event, evaluated at the
    /// event's time so that its relations are on their new side).
    #[allow(clippy::too_many_arguments)]
    fn emit_at(
        &self,
        sys: &mut System,
        t: f64,
        row: f64,
        y: &[f64],
        yp: &[f64],
        sink: &mut dyn Sink,
        stats: &mut RunStats,
        guard: &mut Guard,
    ) -> Result<(), Vec<Diagnostic>> {
        let (y, yp) = &project(&self.dae, sys, &self.projection, t, y, yp);
        if let Some((k, value)) = sys.failed_definition(t, y, yp) {
            // An eliminated unknown that only the results use: the run stops as it
            // would have when its equation was a residual.
            let what = self
                .dae
                .definitions
                .get(k)
                .map(|(_, o)| self.dae.describe_origin(o))
                .unwrap_or_default();
            let mut d = Diagnostic::new(
                Code::Solver,
                format!("the solver failed at t = {t}: `{what}` gives {value}"),
            );
            if let Some(span) = self
                .dae
                .definitions
                .get(k)
                .and_then(|(_, o)| self.dae.origin_span(o))
            {
                d = d.at(span);
            }
            return Err(vec![d.with_help("a finite escape time, a singularity or a discontinuity without an event are the usual causes; the results up to this time were written")]);
        }
        let mut out = vec![0.0; self.n_outputs];
        // A non-finite value is divergence, which the guard reports with its name.
        let _ = sys.eval_extra(OUTPUTS, t, y, yp, &mut out);
        guard
            .check_row(&self.dae, t, &out, &mut stats.warnings)
            .map_err(|d| vec![d])?;
        sink.row(row, &out).map_err(|d| vec![d])?;
        stats.rows += 1;
        Ok(())
    }

    fn check_asserts(
        &self,
        sys: &mut System,
        t: f64,
        y: &[f64],
        yp: &[f64],
        stats: &mut RunStats,
    ) -> Result<(), Vec<Diagnostic>> {
        if self.dae.checks.is_empty() {
            return Ok(());
        }
        let mut out = vec![1.0; self.dae.checks.len()];
        let _ = sys.eval_extra(CHECKS, t, y, yp, &mut out);
        for (c, v) in self.dae.checks.iter().zip(&out) {
            if *v == 0.0 {
                let msg = message_text(&c.message);
                if c.warning {
                    stats.warnings.push(
                        Diagnostic::new(
                            Code::AssertionWarning,
                            format!("assertion warning at t = {t}: {msg}"),
                        )
                        .at(c.span),
                    );
                } else {
                    return Err(vec![Diagnostic::new(
                        Code::Assertion,
                        format!("assertion failed at t = {t}: {msg}"),
                    )
                    .at(c.span)]);
                }
            }
        }
        Ok(())
    }

    /// Values of every when-branch condition.
    fn when_values(&self, sys: &mut System, t: f64, y: &[f64], yp: &[f64]) -> Vec<bool> {
        let mut out = vec![0.0; self.when_nodes.len()];
        let _ = sys.eval_extra(WHEN, t, y, yp, &mut out);
        out.iter().map(|v| *v != 0.0).collect()
    }

    /// Discrete values assigned at initialisation, in order (each sees the ones before
    /// it: they are evaluated one at a time). True if any changed.
    fn update_initial_discrete(&self, sys: &mut System, t: f64, y: &[f64], yp: &[f64]) -> bool {
        let k = self.dae.initial_discrete.len();
        let mut changed = false;
        for (i, (v, _)) in self.dae.initial_discrete.iter().enumerate() {
            let mut out = vec![0.0; k];
            let _ = sys.eval_extra(INITIAL_DISCRETE, t, y, yp, &mut out);
            changed |= set_known(sys, *v, out[i]);
        }
        changed
    }

    /// Move the jump counters (see `jumps`): at the start (`dirs` `None`) to the integer
    /// part of their argument; at an event one step in the direction IDA found their
    /// crossing (`dirs`, by crossing index; empty after the first round of an event
    /// iteration), or to the integer part if the argument is clearly outside. Returns
    /// whether any changed.
    fn update_jumps(
        &self,
        sys: &mut System,
        t: f64,
        y: &[f64],
        yp: &[f64],
        dirs: Option<&[i32]>,
    ) -> bool {
        if self.dae.jumps.is_empty() {
            return false;
        }
        let mut args = vec![f64::NAN; self.dae.jumps.len()];
        let _ = sys.eval_extra(JUMP_ARGS, t, y, yp, &mut args);
        let known = known_by_var(sys);
        let mut changed = false;
        for ((j, &(lower, upper)), x) in self.dae.jumps.iter().zip(&self.jump_crossings).zip(args) {
            let k = known.get(&j.var).copied().unwrap_or(0.0);
            let new = match dirs {
                None if x.is_finite() => j.rounding.apply(x),
                None => k,
                Some(d) => {
                    let dir = |c: Option<usize>| c.and_then(|i| d.get(i)).copied().unwrap_or(0);
                    let tol = 1e-9 * (1.0 + x.abs());
                    j.rounding
                        .after_event(k, x, dir(upper) > 0, dir(lower) < 0, tol)
                }
            };
            if new != k {
                changed |= set_known(sys, j.var, new);
            }
        }
        changed
    }

    /// Discrete variables defined by equations: evaluate in order (a few passes for
    /// definitions that use each other).
    fn update_discrete(&self, sys: &mut System, t: f64, y: &[f64], yp: &[f64]) -> bool {
        if self.dae.discrete_defs.is_empty() {
            return false;
        }
        let mut changed = false;
        for _ in 0..self.dae.discrete_defs.len().max(1) {
            let mut out = vec![0.0; self.dae.discrete_defs.len()];
            let _ = sys.eval_extra(DISCRETE, t, y, yp, &mut out);
            let mut any = false;
            for ((v, _), val) in self.dae.discrete_defs.iter().zip(out) {
                any |= set_known(sys, *v, val);
            }
            changed |= any;
            if !any {
                break;
            }
        }
        changed
    }

    /// pre(x) takes the current values.
    fn set_pre(&self, sys: &mut System, y: &[f64]) {
        let known = known_by_var(sys);
        let pre: Vec<f64> = sys
            .compiled
            .pre_sources
            .iter()
            .map(|p| match p {
                PreSource::Y(i) => y[*i],
                PreSource::Known(v) => known.get(v).copied().unwrap_or(0.0),
            })
            .collect();
        sys.set_pre(&pre);
    }

    fn handle_event(
        &self,
        ida: &mut Ida<System>,
        t: f64,
        y: &mut [f64],
        yp: &mut [f64],
        when_prev: &mut Vec<bool>,
        roots: &[i32],
        stats: &mut RunStats,
    ) -> Result<(), Vec<Diagnostic>> {
        // At a root the crossing function is (nearly) zero, so a strict relation's value
        // there is rounding: take it from the direction of the crossing instead.
        let forced: Vec<Option<bool>> = self
            .dae
            .graph
            .crossings()
            .iter()
            .enumerate()
            .map(|(i, c)| {
                let dir = roots.get(i).copied().unwrap_or(0);
                match (c.op, dir) {
                    (_, 0) => None,
                    (RelOp::Gt | RelOp::Ge, d) => Some(d > 0),
                    (RelOp::Lt | RelOp::Le, d) => Some(d < 0),
                    _ => None,
                }
            })
            .collect();
        for iteration in 0..50 {
            let sys = ida.system_mut();
            self.set_pre(sys, y);
            let mut held = sys.relations_live(t, y, yp).map_err(|e| {
                vec![Diagnostic::new(
                    Code::Evaluation,
                    format!("at t = {t}: {e}"),
                )]
            })?;
            // Forced values hold while the crossing function is still at its root; once
            // an action moved it away (a sample's next instant), the live value counts.
            let g = sys.crossing_values(t, y, yp).unwrap_or_default();
            let near = 1e-9 * (1.0 + t.abs() + y.iter().fold(0.0f64, |a, x| a.max(x.abs())));
            for (i, (h, f)) in held.iter_mut().zip(&forced).enumerate() {
                if let (Some(v), Some(gi)) = (f, g.get(i)) {
                    if gi.abs() <= near {
                        *h = *v;
                    }
                }
            }
            let held_changed = held != sys.frozen.held;
            sys.frozen.held = held;
            // Integer parts first: `when integer(time/T) > pre(c)` sees the new value.
            let dirs = if iteration == 0 { roots } else { &[] };
            let jumped = self.update_jumps(sys, t, y, yp, Some(dirs));
            // Discrete definitions first, so that `when edge(off)` sees `off` change in
            // the round where `pre(off)` still holds the old value.
            let defined_first = self.update_discrete(sys, t, y, yp);
            let conds = self.when_values(sys, t, y, yp);
            let mut actions = vec![0.0; self.action_nodes.len()];
            let _ = sys.eval_extra(ACTIONS, t, y, yp, &mut actions);
            let mut fired = false;
            let mut a_index = 0;
            let mut cond_index = 0;
            let mut reinit = false;
            for clause in &self.dae.whens {
                let mut done = false;
                for (_, acts) in &clause.branches {
                    let now = conds[cond_index];
                    let before = when_prev[cond_index];
                    cond_index += 1;
                    let fire = !done && now && !before;
                    for a in acts {
                        match a {
                            Action::Assign { var, .. } => {
                                if fire {
                                    fired |= set_known(sys, *var, actions[a_index]);
                                }
                                a_index += 1;
                            }
                            Action::Reinit { entry, .. } => {
                                if fire {
                                    y[*entry] = actions[a_index];
                                    reinit = true;
                                    fired = true;
                                }
                                a_index += 1;
                            }
                            Action::Assert { message, span, .. } => {
                                if fire && actions[a_index] == 0.0 {
                                    return Err(vec![Diagnostic::new(
                                        Code::Assertion,
                                        format!(
                                            "assertion failed at t = {t}: {}",
                                            message_text(message)
                                        ),
                                    )
                                    .at(*span)]);
                                }
                                a_index += 1;
                            }
                            Action::Terminate { message } => {
                                if fire {
                                    stats.notes.push(format!(
                                        "terminate() at t = {t}: {}",
                                        message_text(message)
                                    ));
                                }
                            }
                        }
                    }
                    done |= fire;
                }
            }
            *when_prev = conds;
            let discrete_changed = self.update_discrete(sys, t, y, yp) || defined_first;
            // Consistent algebraic variables for the new discrete state.
            // IDA's counters restart at a re-initialisation: keep what they counted.
            let st = ida.stats();
            stats.steps += st.steps;
            stats.residual_evals += st.residual_evals;
            stats.jacobian_evals += st.jacobian_evals;
            ida.reinit(t, y, yp)
                .map_err(|e| vec![self.ida_failure(&e, t)])?;
            if held_changed || fired || discrete_changed || reinit || jumped {
                let dt = (t.abs().max(1.0)) * 1e-6;
                ida.calc_ic(IcMode::YaYdpInit, t + dt)
                    .map_err(|e| vec![self.ida_failure(&e, t)])?;
                y.copy_from_slice(ida.y());
                yp.copy_from_slice(ida.yp());
            }
            if !(held_changed || fired || discrete_changed || jumped) {
                return Ok(());
            }
        }
        Err(vec![Diagnostic::new(Code::Solver, format!("event iteration at t = {t} did not settle after 50 rounds (chattering or an inconsistent when/if logic)"))])
    }

    /// A failed step: divergence (E305) if the solution was escaping to infinity, else
    /// the solver's failure (E303).
    fn solver_failure(
        &self,
        e: &IdaError,
        guard: &Guard,
        t0: f64,
        y: &[f64],
        yp: &[f64],
    ) -> Diagnostic {
        let Some(mut d) = guard.escape(&self.dae, t0, e.t, y, yp) else {
            return self.ida_failure(e, e.t);
        };
        d = d.note(format!(
            "the solver stopped: {} ({})",
            e.message, e.flag_name
        ));
        if let Some(m) = &e.residual_message {
            d = d.note(format!("model: {m}"));
        }
        d
    }

    fn ida_failure(&self, e: &IdaError, t: f64) -> Diagnostic {
        let mut d = Diagnostic::new(
            Code::Solver,
            format!(
                "the solver failed at t = {t}: {} ({})",
                e.message, e.flag_name
            ),
        );
        let worst: Vec<String> = e
            .worst_components
            .iter()
            .filter_map(|(i, _)| self.dae.y.get(*i).map(|y| y.name.clone()))
            .collect();
        if !worst.is_empty() {
            d = d.note(format!(
                "variables with the largest error: {}",
                worst.join(", ")
            ));
        }
        if let Some(m) = &e.residual_message {
            d = d.note(format!("model: {m}"));
        }
        d.with_help("a finite escape time, a singularity or a discontinuity without an event are the usual causes; the results up to this time were written")
    }
}

/// The Newton matrix of the output projection, analysed once per simulation: the unknown
/// columns are y of algebraic entries and y' of differential ones (column i stands for
/// entry i either way).
struct Projection {
    /// Whether each entry of the DAE's Jacobian belongs to the projection's matrix.
    kept: Vec<bool>,
    matrix: NewtonMatrix,
}

impl Projection {
    fn new(dae: &Dae, sys: &System) -> Option<Projection> {
        let n = dae.y.len();
        let mut kept = Vec::with_capacity(sys.compiled.jacobian.entries.len());
        let mut pattern = Vec::new();
        for &(row, c) in &sys.compiled.jacobian.entries {
            let (col, wrt_yp) = if c < n { (c, false) } else { (c - n, true) };
            let keep = dae.y.get(col).map(|e| e.differential) == Some(wrt_yp);
            kept.push(keep);
            if keep {
                pattern.push((row, col));
            }
        }
        let matrix = NewtonMatrix::new(n, &pattern, LinearPath::Auto).ok()?;
        Some(Projection { kept, matrix })
    }
}

/// IDA interpolates every component between its steps, so at an output instant the
/// algebraic variables (and derivatives) satisfy the equations only to about the local
/// error. Project them back: keep the interpolated states, and solve `F = 0` for the
/// algebraic entries and the derivatives by Newton (one or two iterations from the
/// interpolant), sparse for large models. Returns the inputs unchanged if that does not
/// converge.
fn project(
    dae: &Dae,
    sys: &mut System,
    cache: &OnceCell<Option<Projection>>,
    t: f64,
    y: &[f64],
    yp: &[f64],
) -> (Vec<f64>, Vec<f64>) {
    let n = y.len();
    let (mut y2, mut yp2) = (y.to_vec(), yp.to_vec());
    if n == 0 {
        return (y2, yp2);
    }
    let Some(projection) = cache.get_or_init(|| Projection::new(dae, sys)) else {
        return (y2, yp2);
    };
    if projection.kept.len() != sys.compiled.jacobian.entries.len() {
        return (y2, yp2);
    }
    let mut jm = projection.matrix.clone();
    let scale = 1.0 + y.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let mut r = vec![0.0; n];
    for _ in 0..4 {
        if sys.eval_residual(t, &y2, &yp2, &mut r).is_err() {
            return (y.to_vec(), yp.to_vec());
        }
        if r.iter().fold(0.0f64, |a, x| a.max(x.abs())) <= 1e-14 * scale {
            break;
        }
        let Ok(vals) = sys.eval_jacobian_entries(t, &y2, &yp2) else {
            return (y.to_vec(), yp.to_vec());
        };
        let kept = vals.iter().zip(&projection.kept).filter(|(_, k)| **k);
        jm.assemble(kept.map(|(v, _)| *v));
        for ri in r.iter_mut() {
            *ri = -*ri;
        }
        if jm.solve(&mut r).is_err() {
            return (y.to_vec(), yp.to_vec());
        }
        for (i, dx) in r.iter().enumerate() {
            if dae.y[i].differential {
                yp2[i] += dx;
            } else {
                y2[i] += dx;
            }
        }
    }
    (y2, yp2)
}

/// A complete state of the simulation at one instant: enough to evaluate any graph node
/// (for linearisation).
#[derive(Debug, Clone, PartialEq)]
pub struct OperatingState {
    pub t: f64,
    pub y: Vec<f64>,
    pub yp: Vec<f64>,
    /// Known variables (parameters, discrete, inputs) and their values.
    pub known: Vec<(usize, f64)>,
    /// `pre` inputs and their values.
    pub pre: Vec<(PreSource, f64)>,
    pub held: Vec<bool>,
}

impl OperatingState {
    fn capture(sys: &System, t: f64, y: &[f64], yp: &[f64]) -> OperatingState {
        OperatingState {
            t,
            y: y.to_vec(),
            yp: yp.to_vec(),
            known: sys
                .compiled
                .known_vars
                .iter()
                .copied()
                .zip(sys.known().iter().copied())
                .collect(),
            pre: sys
                .compiled
                .pre_sources
                .iter()
                .copied()
                .zip(sys.pre().iter().copied())
                .collect(),
            held: sys.frozen.held.clone(),
        }
    }
}

/// IDA's recovered problems as W302, each distinct message once with its count.
fn solver_warnings(list: Vec<(String, usize)>) -> impl Iterator<Item = Diagnostic> {
    list.into_iter().map(|(w, count)| {
        let text = if count > 1 {
            format!("{w} (issued {count} times)")
        } else {
            w
        };
        Diagnostic::new(Code::SolverWarning, text)
    })
}

/// Determinant of a small dense matrix (Gaussian elimination, partial pivoting).
fn determinant(mut a: Vec<Vec<f64>>) -> f64 {
    let n = a.len();
    let mut det = 1.0;
    for c in 0..n {
        let Some(p) = (c..n).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs())) else {
            return 0.0;
        };
        if a[p][c] == 0.0 {
            return 0.0;
        }
        if p != c {
            a.swap(p, c);
            det = -det;
        }
        det *= a[c][c];
        let (top, below) = a.split_at_mut(c + 1);
        let pivot = &top[c];
        for row in below {
            let f = row[c] / pivot[c];
            for (x, p) in row[c..].iter_mut().zip(&pivot[c..]) {
                *x -= f * p;
            }
        }
    }
    det
}

/// The known values (parameters, discrete variables, counters) by model variable.
fn known_by_var(sys: &System) -> std::collections::HashMap<usize, f64> {
    sys.compiled
        .known_vars
        .iter()
        .copied()
        .zip(sys.known().iter().copied())
        .collect()
}

fn set_known(sys: &mut System, v: usize, value: f64) -> bool {
    match sys.compiled.known_vars.iter().position(|x| *x == v) {
        Some(k) => sys.set_known(k, value),
        None => false,
    }
}

fn message_text(e: &flat::Expr) -> String {
    match e {
        flat::Expr::String(s) => s.clone(),
        other => format!("{other:?}"),
    }
}

#[cfg(test)]
mod tests {
    use super::determinant;

    #[test]
    fn determinant_matches_the_cofactor_expansion() {
        // 2(3*2 - 1*0) - 1(1*2 - 1*4) + 4(1*0 - 3*4) = 12 + 2 - 48 = -34; the row swap
        // (pivot 4 in the first column) must not change it.
        let a = vec![
            vec![2.0, 1.0, 4.0],
            vec![1.0, 3.0, 1.0],
            vec![4.0, 0.0, 2.0],
        ];
        assert!((determinant(a) + 34.0).abs() < 1e-12);
        assert_eq!(determinant(vec![vec![1.0, 2.0], vec![2.0, 4.0]]), 0.0);
        assert_eq!(determinant(Vec::new()), 1.0);
    }
}
