//! A safe wrapper over SUNDIALS IDA, the variable-order BDF solver for DAEs
//! `F(t, y, y') = 0`.
//!
//! Invariants and boundary: this module knows nothing of models or expressions; it takes a
//! [`DaeSystem`] (residual, Jacobian, optional sparsity pattern and root functions) and
//! owns every SUNDIALS object for one integration. No SUNDIALS handle or raw pointer leaves
//! it. All return codes are checked and turned into an [`IdaError`] carrying the flag
//! name, its meaning, the time, and the last message from the model callbacks and from
//! SUNDIALS itself (captured through `IDASetErrHandlerFn`, so nothing is printed).
//!
//! ```
//! use oleo::solve::ida::*;
//!
//! /// y' = -y as F = y' + y.
//! struct Decay;
//! impl DaeSystem for Decay {
//!     fn size(&self) -> usize { 1 }
//!     fn residual(&mut self, _t: f64, y: &[f64], yp: &[f64], r: &mut [f64])
//!         -> Result<(), ResidualError> {
//!         r[0] = yp[0] + y[0];
//!         Ok(())
//!     }
//!     fn jacobian(&mut self, _t: f64, cj: f64, _y: &[f64], _yp: &[f64], jac: &mut JacobianSink)
//!         -> Result<(), ResidualError> {
//!         jac.set(0, 0, 1.0 + cj);
//!         Ok(())
//!     }
//! }
//!
//! let mut ida = Ida::new(Decay, 0.0, &[1.0], &[-1.0], &IdaOptions::default())?;
//! assert_eq!(ida.solve(1.0, TaskMode::Normal)?, Step::Reached(1.0));
//! assert!((ida.y()[0] - (-1.0f64).exp()).abs() < 1e-5);
//! # Ok::<(), IdaError>(())
//! ```
//!
//! Built and tested against SUNDIALS 6.4 (Debian 12). SUNDIALS 7 removed
//! `IDASetErrHandlerFn` (replaced by `SUNContext_PushErrHandler`), so this file would need
//! a variant of [`Ida::new`]'s error-handler hookup to build there; everything else used
//! here exists in both.

mod callbacks;
mod flags;
mod jacobian;
mod owners;

use std::ffi::{c_int, c_long};
use std::fmt;

use sundials_sys as sys;

use callbacks::{MatrixKind, Shared};
use flags::Family;
use jacobian::CompiledPattern;
use owners::{Context, IdaMem, LinSol, Matrix, NVector, Pinned};

pub use jacobian::JacobianSink;

/// Systems with at least this many equations use KLU under [`LinearSolver::Auto`] when they
/// declare a sparsity pattern; below it dense LU is as fast and simpler.
pub const AUTO_SPARSE_MIN_SIZE: usize = 100;

/// How many of the worst components an [`IdaError`] lists.
const WORST_COMPONENTS: usize = 5;

/// The DAE the solver integrates. All slices have length [`size`](Self::size)
/// (`g` in [`roots`](Self::roots): [`n_roots`](Self::n_roots)).
pub trait DaeSystem {
    /// Number of equations and unknowns.
    fn size(&self) -> usize;

    /// `r = F(t, y, yp)`. Return `Err(Recoverable)` for a failure a smaller step may avoid
    /// (NaN, domain error): IDA retries. `Err(Fatal)` stops the run.
    fn residual(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError>;

    /// Iteration matrix `J = dF/dy + cj · dF/dyp`, written into `jac` (which starts zeroed).
    fn jacobian(
        &mut self,
        t: f64,
        cj: f64,
        y: &[f64],
        yp: &[f64],
        jac: &mut JacobianSink,
    ) -> Result<(), ResidualError>;

    /// Structural nonzeros of `J` as `(row, col)` pairs, each at most once. Called once,
    /// at setup. Required for the sparse path; on the dense path it enables
    /// [`JacobianSink::values_mut`].
    fn jacobian_pattern(&self) -> Option<Vec<(usize, usize)>> {
        None
    }

    /// Number of root (event) functions.
    fn n_roots(&self) -> usize {
        0
    }

    /// Root functions `g(t, y, yp)`; IDA locates sign changes of each component.
    /// Any error stops the run.
    fn roots(
        &mut self,
        _t: f64,
        _y: &[f64],
        _yp: &[f64],
        _g: &mut [f64],
    ) -> Result<(), ResidualError> {
        Ok(())
    }
}

/// Failure of a model callback.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ResidualError {
    /// IDA may retry with a smaller step (callback returns `1` to SUNDIALS).
    Recoverable(String),
    /// Stop the integration (callback returns `-1`).
    Fatal(String),
}

/// Absolute tolerance: one value or one per component.
#[derive(Clone, Debug, PartialEq)]
pub enum AbsTol {
    Scalar(f64),
    PerComponent(Vec<f64>),
}

impl From<f64> for AbsTol {
    fn from(v: f64) -> Self {
        Self::Scalar(v)
    }
}

impl From<Vec<f64>> for AbsTol {
    fn from(v: Vec<f64>) -> Self {
        Self::PerComponent(v)
    }
}

/// Which direct linear solver factorises the iteration matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinearSolver {
    /// Dense LU (`SUNLinSol_Dense` on a `SUNDenseMatrix`).
    Dense,
    /// KLU on a CSC `SUNSparseMatrix`; needs [`DaeSystem::jacobian_pattern`].
    Sparse,
    /// Sparse if the system has at least [`AUTO_SPARSE_MIN_SIZE`] equations and a
    /// pattern, dense otherwise.
    Auto,
}

/// Solver settings. `Default` gives rtol 1e-6, atol 1e-8, 5000 steps per `solve` call.
#[derive(Clone, Debug, PartialEq)]
pub struct IdaOptions {
    pub rtol: f64,
    pub atol: AbsTol,
    /// Maximum internal steps per call to [`Ida::solve`] (`IDASetMaxNumSteps`).
    pub max_steps: i64,
    /// Maximum BDF order, 1..=5 (`IDASetMaxOrd`).
    pub max_order: Option<i32>,
    pub linear_solver: LinearSolver,
    /// `true` for differential, `false` for algebraic components (`IDASetId`). Needed by
    /// [`IcMode::YaYdpInit`] and [`suppress_alg`](Self::suppress_alg).
    pub id: Option<Vec<bool>>,
    /// Leave algebraic components out of the local error test (`IDASetSuppressAlg`);
    /// usual for index-reduced systems.
    pub suppress_alg: bool,
    pub init_step: Option<f64>,
    pub max_step: Option<f64>,
    /// Never step past this time (`IDASetStopTime`).
    pub stop_time: Option<f64>,
}

impl Default for IdaOptions {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: AbsTol::Scalar(1e-8),
            max_steps: 5000,
            max_order: None,
            linear_solver: LinearSolver::Auto,
            id: None,
            suppress_alg: false,
            init_step: None,
            max_step: None,
            stop_time: None,
        }
    }
}

/// Initial-condition problem solved by [`Ida::calc_ic`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IcMode {
    /// `IDA_YA_YDP_INIT`: given the differential components of `y`, compute the algebraic
    /// components of `y` and all of `y'`. Needs [`IdaOptions::id`].
    YaYdpInit,
    /// `IDA_Y_INIT`: given `y'`, compute all of `y`.
    YInit,
}

/// How far [`Ida::solve`] goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TaskMode {
    /// `IDA_NORMAL`: step past `t_out` and interpolate back to it.
    Normal,
    /// `IDA_ONE_STEP`: take one internal step and return.
    OneStep,
}

/// Why [`Ida::solve`] returned.
#[derive(Clone, Debug, PartialEq)]
pub enum Step {
    /// The output time (or, in one-step mode, the end of the step) was reached.
    Reached(f64),
    /// A root function crossed zero at this time. One entry per root function:
    /// `+1` rising, `-1` falling, `0` no root.
    Root(f64, Vec<i32>),
    /// The stop time was reached.
    Stopped(f64),
}

impl Step {
    pub fn t(&self) -> f64 {
        match *self {
            Step::Reached(t) | Step::Root(t, _) | Step::Stopped(t) => t,
        }
    }
}

/// Integrator counters (`IDAGetIntegratorStats` and friends).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    pub steps: i64,
    pub residual_evals: i64,
    pub jacobian_evals: i64,
    pub linear_setups: i64,
    pub nonlinear_iters: i64,
    pub nonlinear_conv_fails: i64,
    pub error_test_fails: i64,
    pub root_evals: i64,
    pub last_order: i32,
    pub current_order: i32,
    pub last_step: f64,
    pub current_step: f64,
    pub current_time: f64,
}

/// A failed solver call.
#[derive(Clone, Debug, PartialEq)]
pub struct IdaError {
    /// The SUNDIALS return code (IDA or IDALS family, see `flag_name`).
    pub code: i32,
    /// The symbolic name, e.g. `"IDA_CONV_FAIL"`.
    pub flag_name: &'static str,
    /// What the code means and what typically causes it, plus the failing call.
    pub message: String,
    /// The solver's time when it failed (the initial time for setup errors).
    pub t: f64,
    /// The last error reported by a model callback (residual, Jacobian, roots), with its
    /// time; includes the text of a panic.
    pub residual_message: Option<String>,
    /// The last error message SUNDIALS produced.
    pub sundials_message: Option<String>,
    /// For step failures: components with the largest weighted local error
    /// `|err_i| · w_i`, largest first, as `(index, weighted error)`.
    pub worst_components: Vec<(usize, f64)>,
}

impl fmt::Display for IdaError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} at t = {}: {}", self.flag_name, self.t, self.message)?;
        if let Some(m) = &self.residual_message {
            write!(f, "; model: {m}")?;
        }
        if let Some(m) = &self.sundials_message {
            write!(f, "; SUNDIALS: {m}")?;
        }
        Ok(())
    }
}

impl std::error::Error for IdaError {}

/// One IDA integration of a [`DaeSystem`].
///
/// Field order is drop order and matters: IDA memory first (it refers to everything
/// else), then the linear solver before its matrix, the vectors, the user data the
/// callbacks point at, and the SUNDIALS context last.
pub struct Ida<S: DaeSystem> {
    mem: IdaMem,
    linear_solver: LinSol,
    matrix: Matrix,
    y: NVector,
    yp: NVector,
    /// Work vector for `dky`, `error_weights`, `local_errors` (written through C).
    scratch: NVector,
    shared: Pinned<Shared<S>>,
    ctx: Context,
    t: f64,
    has_id: bool,
    has_stepped: bool,
    solver_kind: LinearSolver,
}

// SAFETY: every SUNDIALS object here is owned exclusively by this `Ida` and used only
// through `&self`/`&mut self`; serial N_Vectors, dense/KLU solvers and the context keep no
// thread-local state, so moving the whole solver to another thread is sound when `S` may
// move. (`Sync` is not implemented: `dky` and friends write a scratch vector via `&self`.)
unsafe impl<S: DaeSystem + Send> Send for Ida<S> {}

impl<S: DaeSystem> Ida<S> {
    /// Set up IDA for `system` from `(t0, y0, yp0)`. `y0`, `yp0` need not be consistent if
    /// [`calc_ic`](Self::calc_ic) is called next.
    pub fn new(
        system: S,
        t0: f64,
        y0: &[f64],
        yp0: &[f64],
        opts: &IdaOptions,
    ) -> Result<Self, IdaError> {
        let n = system.size();
        let n_roots = system.n_roots();
        validate_inputs(n, t0, y0, yp0, opts)?;
        let pattern = compile_pattern(&system, n, t0)?;
        let kind = choose_solver(opts.linear_solver, n, pattern.is_some(), t0)?;

        let ctx = Context::new().ok_or_else(|| setup_error("SUNContext_Create failed", t0))?;
        let y = vector_from(y0, &ctx, t0)?;
        let yp = vector_from(yp0, &ctx, t0)?;
        let scratch =
            NVector::new(n, &ctx).ok_or_else(|| setup_error("N_VNew_Serial failed", t0))?;
        let (matrix, linear_solver) = make_linear_solver(kind, n, pattern.as_ref(), &y, &ctx, t0)?;
        let shared = Pinned::new(Shared {
            system,
            n,
            n_roots,
            matrix: if kind == LinearSolver::Sparse {
                MatrixKind::Sparse
            } else {
                MatrixKind::Dense
            },
            pattern,
            last_callback_error: None,
            last_sundials_error: None,
            warnings: Vec::new(),
            dropped_warnings: 0,
        });
        let mem = IdaMem::new(&ctx).ok_or_else(|| setup_error("IDACreate failed", t0))?;

        let mut ida = Self {
            mem,
            linear_solver,
            matrix,
            y,
            yp,
            scratch,
            shared,
            ctx,
            t: t0,
            has_id: opts.id.is_some(),
            has_stepped: false,
            solver_kind: kind,
        };
        ida.configure(t0, opts)?;
        Ok(ida)
    }

    /// All IDA calls that attach callbacks and options, each checked.
    fn configure(&mut self, t0: f64, opts: &IdaOptions) -> Result<(), IdaError> {
        let mem = self.mem.raw();
        let user_data = self.shared.as_ptr().cast();
        let ls = self.linear_solver.raw();
        let a = self.matrix.raw();
        // SAFETY: `mem` is live; `user_data` outlives it (field order); the vectors,
        // matrix and linear solver are live and were made with the same context.
        unsafe {
            self.check(
                sys::IDASetErrHandlerFn(mem, Some(callbacks::error_handler::<S>), user_data),
                "IDASetErrHandlerFn",
            )?;
            self.check(sys::IDASetUserData(mem, user_data), "IDASetUserData")?;
            let (y, yp) = (self.y.raw(), self.yp.raw());
            self.check(
                sys::IDAInit(mem, Some(callbacks::residual::<S>), t0, y, yp),
                "IDAInit",
            )?;
            self.check_ls(sys::IDASetLinearSolver(mem, ls, a), "IDASetLinearSolver")?;
            self.check_ls(
                sys::IDASetJacFn(mem, Some(callbacks::jacobian::<S>)),
                "IDASetJacFn",
            )?;
        }
        self.set_tolerances(opts)?;
        self.set_options(opts)?;
        self.set_id(opts)?;
        let n_roots = self.shared.get().n_roots;
        if n_roots > 0 {
            let nrt = c_int::try_from(n_roots).map_err(|_| self.input_error("too many roots"))?;
            // SAFETY: live memory; the root trampoline reads n_roots from Shared.
            let rc = unsafe { sys::IDARootInit(mem, nrt, Some(callbacks::roots::<S>)) };
            self.check(rc, "IDARootInit")?;
        }
        Ok(())
    }

    fn set_tolerances(&mut self, opts: &IdaOptions) -> Result<(), IdaError> {
        let mem = self.mem.raw();
        match &opts.atol {
            // SAFETY: live memory; plain values.
            AbsTol::Scalar(a) => {
                let rc = unsafe { sys::IDASStolerances(mem, opts.rtol, *a) };
                self.check(rc, "IDASStolerances")
            }
            AbsTol::PerComponent(a) => {
                let v = vector_from(a, &self.ctx, self.t)?;
                // SAFETY: live memory and vector; IDA copies the tolerances.
                let rc = unsafe { sys::IDASVtolerances(mem, opts.rtol, v.raw()) };
                self.check(rc, "IDASVtolerances")
            }
        }
    }

    fn set_options(&mut self, opts: &IdaOptions) -> Result<(), IdaError> {
        let mem = self.mem.raw();
        let max_steps = c_long::try_from(opts.max_steps).unwrap_or(c_long::MAX);
        // SAFETY: live memory; plain values, validated by IDA (checked return codes).
        unsafe {
            self.check(sys::IDASetMaxNumSteps(mem, max_steps), "IDASetMaxNumSteps")?;
            if let Some(q) = opts.max_order {
                self.check(sys::IDASetMaxOrd(mem, q), "IDASetMaxOrd")?;
            }
            if let Some(h) = opts.init_step {
                self.check(sys::IDASetInitStep(mem, h), "IDASetInitStep")?;
            }
            if let Some(h) = opts.max_step {
                self.check(sys::IDASetMaxStep(mem, h), "IDASetMaxStep")?;
            }
            if let Some(t) = opts.stop_time {
                self.check(sys::IDASetStopTime(mem, t), "IDASetStopTime")?;
            }
        }
        Ok(())
    }

    fn set_id(&mut self, opts: &IdaOptions) -> Result<(), IdaError> {
        let mem = self.mem.raw();
        let Some(id) = &opts.id else {
            if opts.suppress_alg {
                return Err(
                    self.input_error("suppress_alg needs `id` (which components are algebraic)")
                );
            }
            return Ok(());
        };
        let values: Vec<f64> = id.iter().map(|&d| if d { 1.0 } else { 0.0 }).collect();
        let v = vector_from(&values, &self.ctx, self.t)?;
        // SAFETY: live memory and vector; IDA copies `id`.
        unsafe {
            self.check(sys::IDASetId(mem, v.raw()), "IDASetId")?;
            let suppress = c_int::from(opts.suppress_alg);
            self.check(sys::IDASetSuppressAlg(mem, suppress), "IDASetSuppressAlg")?;
        }
        Ok(())
    }

    /// Make `(y, y')` consistent (`IDACalcIC`), then fetch the corrected values.
    /// `t_out1` is the first output time; IDA uses it only to size the trial step.
    pub fn calc_ic(&mut self, mode: IcMode, t_out1: f64) -> Result<(), IdaError> {
        let icopt = match mode {
            IcMode::YaYdpInit if !self.has_id => {
                return Err(self.input_error("IcMode::YaYdpInit needs IdaOptions::id"));
            }
            IcMode::YaYdpInit => sys::IDA_YA_YDP_INIT,
            IcMode::YInit => sys::IDA_Y_INIT,
        };
        self.clear_messages();
        let mem = self.mem.raw();
        // SAFETY: live memory; callbacks reach Shared through the pinned pointer only.
        let rc = unsafe { sys::IDACalcIC(mem, icopt, t_out1) };
        self.check(rc, "IDACalcIC")?;
        // SAFETY: live memory and our own vectors of length n.
        let rc = unsafe { sys::IDAGetConsistentIC(mem, self.y.raw(), self.yp.raw()) };
        self.check(rc, "IDAGetConsistentIC")
    }

    /// Advance towards `t_out`. On return `y()`, `yp()`, `t()` hold the solution at the
    /// returned time; on failure they hold the solver's last successful state.
    pub fn solve(&mut self, t_out: f64, mode: TaskMode) -> Result<Step, IdaError> {
        let itask = match mode {
            TaskMode::Normal => sys::IDA_NORMAL,
            TaskMode::OneStep => sys::IDA_ONE_STEP,
        };
        self.clear_messages();
        let mut t_ret = self.t;
        // SAFETY: live memory and our own vectors; callbacks reach Shared through the
        // pinned pointer only, while no Rust reference to it is alive.
        let rc = unsafe {
            sys::IDASolve(
                self.mem.raw(),
                t_out,
                &mut t_ret,
                self.y.raw(),
                self.yp.raw(),
                itask,
            )
        };
        self.has_stepped = true;
        if t_ret.is_finite() {
            self.t = t_ret;
        }
        match rc {
            sys::IDA_SUCCESS => Ok(Step::Reached(t_ret)),
            sys::IDA_TSTOP_RETURN => Ok(Step::Stopped(t_ret)),
            sys::IDA_ROOT_RETURN => self.root_info().map(|dirs| Step::Root(t_ret, dirs)),
            rc => {
                let mut err = self.error(Family::Ida, rc, "IDASolve");
                err.worst_components = self.worst_components();
                Err(err)
            }
        }
    }

    /// The error `IDASolve` gives after [`IdaOptions::max_steps`] steps without reaching
    /// the output time, for a caller that steps with [`TaskMode::OneStep`] and counts.
    pub fn too_much_work(&self) -> IdaError {
        let mut err = self.error(Family::Ida, sys::IDA_TOO_MUCH_WORK, "IDASolve");
        err.worst_components = self.worst_components();
        err
    }

    fn root_info(&self) -> Result<Vec<i32>, IdaError> {
        let mut dirs = vec![0 as c_int; self.shared.get().n_roots];
        // SAFETY: `dirs` has one slot per root function, as IDARootInit was told.
        let rc = unsafe { sys::IDAGetRootInfo(self.mem.raw(), dirs.as_mut_ptr()) };
        self.check(rc, "IDAGetRootInfo")?;
        Ok(dirs)
    }

    /// Current solution.
    pub fn y(&self) -> &[f64] {
        self.y.as_slice()
    }

    /// Current derivative.
    pub fn yp(&self) -> &[f64] {
        self.yp.as_slice()
    }

    /// Time of the current solution.
    pub fn t(&self) -> f64 {
        self.t
    }

    /// The linear solver in use (`Auto` resolved).
    pub fn linear_solver(&self) -> LinearSolver {
        self.solver_kind
    }

    /// Dense output (`IDAGetDky`): the `k`-th derivative of the interpolating polynomial at
    /// `t`, which must lie within the last step. `k = 0` value, `1` derivative.
    ///
    /// IDA itself only rejects times before the last step and silently extrapolates past
    /// the current time; we reject those too (`IDA_BAD_T`), since extrapolated values are
    /// not error-controlled.
    pub fn dky(&self, t: f64, k: i32, out: &mut [f64]) -> Result<(), IdaError> {
        if out.len() != self.scratch.as_slice().len() {
            return Err(self.input_error("dky: output slice length differs from system size"));
        }
        let outside = if !self.has_stepped {
            Some("no step has been taken since the last (re)initialisation")
        } else if self.is_past_current_step(t) {
            Some("t is beyond the current time")
        } else {
            None
        };
        if let Some(why) = outside {
            let mut err = self.error(Family::Ida, sys::IDA_BAD_T, "IDAGetDky");
            err.message = format!("{}: {why} (t = {t})", err.message);
            return Err(err);
        }
        // SAFETY: live memory; `scratch` is ours, length n, and no Rust view of it is live
        // (the C write happens through the handle, not through a Rust reference).
        let rc = unsafe { sys::IDAGetDky(self.mem.raw(), t, k, self.scratch.raw()) };
        self.check(rc, "IDAGetDky")?;
        out.copy_from_slice(self.scratch.as_slice());
        Ok(())
    }

    /// True if `t` lies beyond the solver's current internal time in the direction of
    /// integration (with IDA's own round-off allowance of 100 ulp).
    fn is_past_current_step(&self, t: f64) -> bool {
        let (mut t_cur, mut h) = (self.t, 0.0);
        // SAFETY: live memory, valid out-pointers.
        unsafe {
            sys::IDAGetCurrentTime(self.mem.raw(), &mut t_cur);
            sys::IDAGetLastStep(self.mem.raw(), &mut h);
        }
        let fuzz = 100.0 * f64::EPSILON * (t_cur.abs() + h.abs());
        h != 0.0 && (t - t_cur) * h.signum() > fuzz
    }

    /// Re-initialise after an event (`IDAReInit`) with new `(t0, y0, yp0)`. Options, root
    /// functions and the linear solver stay.
    pub fn reinit(&mut self, t0: f64, y0: &[f64], yp0: &[f64]) -> Result<(), IdaError> {
        let n = self.shared.get().n;
        if y0.len() != n || yp0.len() != n {
            return Err(self.input_error("reinit: y0/yp0 length differs from system size"));
        }
        self.y.as_mut_slice().copy_from_slice(y0);
        self.yp.as_mut_slice().copy_from_slice(yp0);
        self.clear_messages();
        // SAFETY: live memory and our own vectors (IDA copies them).
        let rc = unsafe { sys::IDAReInit(self.mem.raw(), t0, self.y.raw(), self.yp.raw()) };
        self.check(rc, "IDAReInit")?;
        self.t = t0;
        self.has_stepped = false;
        Ok(())
    }

    /// Never step past `t` (`IDASetStopTime`). Once reached ([`Step::Stopped`]) SUNDIALS
    /// forgets it and later `solve` calls integrate on; there is no call to cancel a stop
    /// time before it is reached (`IDAClearStopTime` arrived in 6.5.1).
    pub fn set_stop_time(&mut self, t: f64) -> Result<(), IdaError> {
        // SAFETY: live memory, plain value.
        let rc = unsafe { sys::IDASetStopTime(self.mem.raw(), t) };
        self.check(rc, "IDASetStopTime")
    }

    pub fn system(&self) -> &S {
        &self.shared.get().system
    }

    pub fn system_mut(&mut self) -> &mut S {
        &mut self.shared.get_mut().system
    }

    /// Warnings SUNDIALS issued so far, each distinct one once as `(text, count)` (the
    /// first text; messages that differ only in their numbers count as one; at most 50
    /// distinct ones kept), emptied by this call.
    pub fn take_warnings(&mut self) -> Vec<(String, usize)> {
        let sh = self.shared.get_mut();
        let mut out: Vec<(String, usize)> = std::mem::take(&mut sh.warnings)
            .into_iter()
            .map(|w| (w.text, w.count))
            .collect();
        if sh.dropped_warnings > 0 {
            out.push((format!("... and {} other warnings", sh.dropped_warnings), 1));
            sh.dropped_warnings = 0;
        }
        out
    }

    /// Solver counters. Counters that cannot be read are left at zero.
    pub fn stats(&self) -> Stats {
        let mem = self.mem.raw();
        let mut s = Stats::default();
        let (mut nst, mut nre, mut nls, mut netf) = (0, 0, 0, 0);
        let (mut nni, mut nncf, mut nje, mut nge) = (0, 0, 0, 0);
        let mut h_used = 0.0;
        // SAFETY: live memory; every pointer is a valid out-parameter.
        unsafe {
            sys::IDAGetIntegratorStats(
                mem,
                &mut nst,
                &mut nre,
                &mut nls,
                &mut netf,
                &mut s.last_order,
                &mut s.current_order,
                &mut h_used,
                &mut s.last_step,
                &mut s.current_step,
                &mut s.current_time,
            );
            sys::IDAGetNonlinSolvStats(mem, &mut nni, &mut nncf);
            sys::IDAGetNumJacEvals(mem, &mut nje);
            sys::IDAGetNumGEvals(mem, &mut nge);
        }
        s.steps = count(nst);
        s.residual_evals = count(nre);
        s.linear_setups = count(nls);
        s.error_test_fails = count(netf);
        s.nonlinear_iters = count(nni);
        s.nonlinear_conv_fails = count(nncf);
        s.jacobian_evals = count(nje);
        s.root_evals = count(nge);
        s
    }

    /// Error weights `w_i = 1 / (rtol·|y_i| + atol_i)` (`IDAGetErrWeights`); empty before
    /// the first `solve` or `calc_ic`, when IDA has not computed them.
    pub fn error_weights(&self) -> Vec<f64> {
        // SAFETY: `scratch` has length n; IDA copies its weights into it.
        self.read_into_scratch(|mem, v| unsafe { sys::IDAGetErrWeights(mem, v) })
    }

    /// Estimated local errors of the last step (`IDAGetEstLocalErrors`); empty before the
    /// first `solve`.
    pub fn local_errors(&self) -> Vec<f64> {
        // SAFETY: as for `error_weights`.
        self.read_into_scratch(|mem, v| unsafe { sys::IDAGetEstLocalErrors(mem, v) })
    }

    fn read_into_scratch(
        &self,
        get: impl FnOnce(*mut std::ffi::c_void, sys::N_Vector) -> c_int,
    ) -> Vec<f64> {
        if !self.has_stepped || get(self.mem.raw(), self.scratch.raw()) != sys::IDA_SUCCESS {
            return Vec::new();
        }
        self.scratch.as_slice().to_vec()
    }

    /// Components with the largest `|local error| · weight`, largest first.
    fn worst_components(&self) -> Vec<(usize, f64)> {
        let (w, e) = (self.error_weights(), self.local_errors());
        let mut scored: Vec<(usize, f64)> = w
            .iter()
            .zip(&e)
            .map(|(w, e)| (e * w).abs())
            .enumerate()
            .filter(|(_, s)| s.is_finite() && *s > 0.0)
            .collect();
        scored.sort_by(|a, b| b.1.total_cmp(&a.1));
        scored.truncate(WORST_COMPONENTS);
        scored
    }

    fn clear_messages(&mut self) {
        let sh = self.shared.get_mut();
        sh.last_callback_error = None;
        sh.last_sundials_error = None;
    }

    fn check(&self, rc: c_int, call: &str) -> Result<(), IdaError> {
        if rc < 0 {
            Err(self.error(Family::Ida, rc, call))
        } else {
            Ok(())
        }
    }

    fn check_ls(&self, rc: c_int, call: &str) -> Result<(), IdaError> {
        if rc < 0 {
            Err(self.error(Family::Ls, rc, call))
        } else {
            Ok(())
        }
    }

    fn error(&self, family: Family, code: c_int, call: &str) -> IdaError {
        let (flag_name, meaning) = flags::describe(family, code);
        let sh = self.shared.get();
        // `self.t` rather than IDAGetCurrentTime: before IDAInit the latter reads an
        // uninitialised field, and after a failed IDASolve `self.t` already holds the
        // solver's last time (IDASolve returns it in `tret`).
        IdaError {
            code,
            flag_name,
            message: format!("{call} failed: {meaning}"),
            t: self.t,
            residual_message: sh.last_callback_error.clone(),
            sundials_message: sh.last_sundials_error.clone(),
            worst_components: Vec::new(),
        }
    }

    fn input_error(&self, what: &str) -> IdaError {
        input_error(what, self.t)
    }
}

/// A SUNDIALS counter (`long`: 64-bit on Linux, 32-bit on Windows) as `i64`.
#[allow(clippy::useless_conversion)]
fn count(v: c_long) -> i64 {
    i64::from(v)
}

/// Check sizes and values before any SUNDIALS object exists, so errors are plain.
fn validate_inputs(
    n: usize,
    t0: f64,
    y0: &[f64],
    yp0: &[f64],
    opts: &IdaOptions,
) -> Result<(), IdaError> {
    let fail = |what: String| Err(input_error(&what, t0));
    if n == 0 {
        return fail("the system has no equations".into());
    }
    if y0.len() != n || yp0.len() != n {
        return fail(format!(
            "y0 has {} and yp0 {} entries, but the system has {n} equations",
            y0.len(),
            yp0.len()
        ));
    }
    if !t0.is_finite() || y0.iter().chain(yp0).any(|v| !v.is_finite()) {
        return fail("t0, y0 and yp0 must be finite".into());
    }
    if !is_tolerance(opts.rtol) {
        return fail(format!("rtol must be finite and >= 0, got {}", opts.rtol));
    }
    match &opts.atol {
        AbsTol::Scalar(a) if !is_tolerance(*a) => {
            return fail(format!("atol must be finite and >= 0, got {a}"))
        }
        AbsTol::PerComponent(a) if a.len() != n => {
            return fail(format!("atol has {} entries for {n} equations", a.len()))
        }
        AbsTol::PerComponent(a) if a.iter().any(|v| !is_tolerance(*v)) => {
            return fail("every atol entry must be finite and >= 0".into())
        }
        _ => {}
    }
    if let Some(id) = &opts.id {
        if id.len() != n {
            return fail(format!("id has {} entries for {n} equations", id.len()));
        }
    }
    Ok(())
}

/// Finite and non-negative (rejects NaN too).
fn is_tolerance(v: f64) -> bool {
    v.is_finite() && v >= 0.0
}

fn compile_pattern<S: DaeSystem>(
    system: &S,
    n: usize,
    t0: f64,
) -> Result<Option<CompiledPattern>, IdaError> {
    system
        .jacobian_pattern()
        .map(|entries| CompiledPattern::compile(n, &entries))
        .transpose()
        .map_err(|m| input_error(&m, t0))
}

fn choose_solver(
    wanted: LinearSolver,
    n: usize,
    has_pattern: bool,
    t0: f64,
) -> Result<LinearSolver, IdaError> {
    match wanted {
        LinearSolver::Sparse if !has_pattern => Err(input_error(
            "the sparse linear solver needs DaeSystem::jacobian_pattern",
            t0,
        )),
        LinearSolver::Auto if has_pattern && n >= AUTO_SPARSE_MIN_SIZE => Ok(LinearSolver::Sparse),
        LinearSolver::Auto => Ok(LinearSolver::Dense),
        other => Ok(other),
    }
}

fn make_linear_solver(
    kind: LinearSolver,
    n: usize,
    pattern: Option<&CompiledPattern>,
    y: &NVector,
    ctx: &Context,
    t0: f64,
) -> Result<(Matrix, LinSol), IdaError> {
    let (matrix, solver) = match (kind, pattern) {
        (LinearSolver::Sparse, Some(p)) => {
            let a = Matrix::sparse_csc(n, p.nnz(), ctx)
                .ok_or_else(|| setup_error("SUNSparseMatrix failed", t0))?;
            let ls =
                LinSol::klu(y, &a, ctx).ok_or_else(|| setup_error("SUNLinSol_KLU failed", t0))?;
            (a, ls)
        }
        _ => {
            let a =
                Matrix::dense(n, ctx).ok_or_else(|| setup_error("SUNDenseMatrix failed", t0))?;
            let ls = LinSol::dense(y, &a, ctx)
                .ok_or_else(|| setup_error("SUNLinSol_Dense failed", t0))?;
            (a, ls)
        }
    };
    Ok((matrix, solver))
}

fn vector_from(values: &[f64], ctx: &Context, t: f64) -> Result<NVector, IdaError> {
    NVector::from_slice(values, ctx).ok_or_else(|| setup_error("N_VNew_Serial failed", t))
}

fn input_error(what: &str, t: f64) -> IdaError {
    IdaError {
        code: sys::IDA_ILL_INPUT,
        flag_name: "IDA_ILL_INPUT",
        message: what.to_string(),
        t,
        residual_message: None,
        sundials_message: None,
        worst_components: Vec::new(),
    }
}

fn setup_error(what: &str, t: f64) -> IdaError {
    IdaError {
        code: sys::IDA_MEM_FAIL,
        flag_name: "IDA_MEM_FAIL",
        message: format!("{what} (out of memory or SUNDIALS misconfigured)"),
        t,
        residual_message: None,
        sundials_message: None,
        worst_components: Vec::new(),
    }
}
