//! The compiled DAE: tapes for residuals, Jacobian, zero crossings and outputs, and the
//! values that stay fixed between events (parameters, discrete variables, held
//! relations). Implements IDA's [`DaeSystem`]; nothing here walks an expression tree.

use std::collections::HashMap;
use std::rc::Rc;

use super::functions::Interpreter;

use crate::expr::{CrossingTape, EvalError, EvalOptions, JacobianTape, Leaf, NodeId, Sym, Tape};
use crate::flat::VarId;

use super::dae::Dae;
use super::ida::{DaeSystem, JacobianSink, ResidualError};

/// Where a `pre(...)` input takes its value from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PreSource {
    Y(usize),
    Known(VarId),
}

/// The compiled model.
pub struct Compiled {
    pub n: usize,
    /// Tape input layout: y (n), y' (n), known values, pre values.
    pub inputs: Vec<Leaf>,
    pub known_vars: Vec<VarId>,
    pub pre_sources: Vec<PreSource>,
    pub residual: Tape,
    /// ∂F/∂y (columns < n) and ∂F/∂y' (columns ≥ n), as sparse entries.
    pub jacobian: JacobianTape,
    pub pattern: Vec<(usize, usize)>,
    /// How the Jacobian entries make up the iteration matrix's slots.
    assembly: Assembly,
    pub crossings: CrossingTape,
    /// Any extra tapes compiled over the same inputs, by name.
    pub extra: HashMap<&'static str, Tape>,
    /// Readable text of each residual, for failure messages.
    pub residual_text: Vec<String>,
    /// Readable text of the equation behind each eliminated unknown (`dae.definitions`,
    /// whose values are the extra tape [`DEFINITIONS`]).
    pub definition_text: Vec<String>,
}

/// How the Jacobian entries (∂F/∂y columns < n, ∂F/∂y' columns ≥ n) make up the slots of
/// the iteration matrix `∂F/∂y + cj ∂F/∂y'`: each slot is set by the first entry that
/// reaches it and added to by the second (its ∂/∂y' partner). Four lists of
/// `(entry, slot)` rather than one with flags, so filling takes no branch and no zeroing
/// pass.
#[derive(Debug, Clone, Default)]
struct Assembly {
    set_y: Vec<(u32, u32)>,
    set_yp: Vec<(u32, u32)>,
    add_y: Vec<(u32, u32)>,
    add_yp: Vec<(u32, u32)>,
}

impl Assembly {
    /// The pattern (each `(row, column of y)` once, in the order the entries first reach
    /// it) and the assembly of `entries` into it.
    fn new(entries: &[(usize, usize)], n: usize) -> (Vec<(usize, usize)>, Assembly) {
        let mut slot_of: HashMap<(usize, usize), usize> = HashMap::new();
        let mut pattern = Vec::new();
        let mut a = Assembly::default();
        for (k, &(r, c)) in entries.iter().enumerate() {
            let col = c % n.max(1);
            let mut first = false;
            let slot = *slot_of.entry((r, col)).or_insert_with(|| {
                first = true;
                pattern.push((r, col));
                pattern.len() - 1
            });
            let list = match (first, c >= n) {
                (true, false) => &mut a.set_y,
                (true, true) => &mut a.set_yp,
                (false, false) => &mut a.add_y,
                (false, true) => &mut a.add_yp,
            };
            list.push((k as u32, slot as u32));
        }
        (pattern, a)
    }

    /// The slots' values from the entries' values.
    fn fill(&self, entries: &[f64], cj: f64, out: &mut [f64]) {
        for &(k, s) in &self.set_y {
            out[s as usize] = entries[k as usize];
        }
        for &(k, s) in &self.set_yp {
            out[s as usize] = cj * entries[k as usize];
        }
        for &(k, s) in &self.add_y {
            out[s as usize] += entries[k as usize];
        }
        for &(k, s) in &self.add_yp {
            out[s as usize] += cj * entries[k as usize];
        }
    }
}

/// The extra tape of the eliminated unknowns' values, in solving order.
pub const DEFINITIONS: &str = "definitions";

/// Evaluation state fixed between events, besides the known and `pre` values (which
/// [`System`] keeps in its tape input buffer: see [`System::set_known`]).
#[derive(Debug, Clone)]
pub struct Frozen {
    pub held: Vec<bool>,
    /// `initial()` is true during initialisation.
    pub initial: bool,
    /// Homotopy parameter during continuation (`None`: `homotopy(a, s)` is `a`).
    pub lambda: Option<f64>,
}

/// Evaluation options: held relation values (or all live) and the function table.
fn options<'a>(
    frozen: &'a Frozen,
    functions: Option<&'a Interpreter>,
    held: bool,
) -> EvalOptions<'a> {
    EvalOptions {
        held: if held { Some(&frozen.held) } else { None },
        initial: frozen.initial,
        lambda: frozen.lambda,
        functions: functions.map(|f| f as &dyn crate::expr::FunctionTable),
        ..EvalOptions::default()
    }
}

/// The DAE as IDA sees it.
pub struct System {
    /// Interpreter for user functions the tapes call.
    pub functions: Option<Rc<Interpreter>>,
    pub compiled: Compiled,
    pub frozen: Frozen,
    buf: Vec<f64>,
    scratch: Vec<f64>,
    jac_values: Vec<f64>,
    /// Last evaluation failure, for messages.
    pub last_error: Option<EvalError>,
    /// The last residual failure at a finite point, for messages (see `residual`).
    blame: Option<String>,
}

impl Compiled {
    /// Compile the residual, Jacobian and crossing tapes, plus `extra` named node lists.
    pub fn new(
        dae: &mut Dae,
        extra: &[(&'static str, Vec<NodeId>)],
    ) -> Result<Compiled, crate::expr::ExprError> {
        let n = dae.y.len();
        let y_base = dae.y_base;
        let known_base = dae.known_base;
        let mut roots: Vec<NodeId> = dae.residuals.clone();
        for (_, nodes) in extra {
            roots.extend(nodes.iter().copied());
        }
        // Find the crossings before compiling: tapes capture the indices.
        dae.graph
            .find_crossings(&roots, &mut |s: Sym| s.0 >= y_base);
        for c in dae.graph.crossings().to_vec() {
            roots.push(c.function);
        }
        let mut known_vars = Vec::new();
        let mut pre_sources = Vec::new();
        let mut seen_known = std::collections::BTreeSet::new();
        let mut seen_pre = std::collections::BTreeSet::new();
        let leaves = dae.graph.leaves(&roots);
        for leaf in leaves {
            match leaf {
                Leaf::Sym(s) if s.0 >= known_base && s.0 < y_base => {
                    seen_known.insert(s.0);
                }
                Leaf::Pre(s) => {
                    seen_pre.insert(s.0);
                }
                _ => {}
            }
        }
        let mut inputs: Vec<Leaf> = (0..n).map(|i| Leaf::Sym(Sym(y_base + i as u32))).collect();
        inputs.extend((0..n).map(|i| Leaf::Der(Sym(y_base + i as u32))));
        for s in seen_known {
            known_vars.push((s - known_base) as usize);
            inputs.push(Leaf::Sym(Sym(s)));
        }
        for s in seen_pre {
            pre_sources.push(if s >= y_base {
                PreSource::Y((s - y_base) as usize)
            } else {
                PreSource::Known((s - known_base) as usize)
            });
            inputs.push(Leaf::Pre(Sym(s)));
        }
        let residual = Tape::compile(&dae.graph, &dae.residuals, &inputs)?;
        let wrt: Vec<Leaf> = inputs[..2 * n].to_vec();
        let jacobian = JacobianTape::compile(&mut dae.graph, &dae.residuals, &wrt, &inputs)?;
        let (pattern, assembly) = Assembly::new(&jacobian.entries, n);
        let crossings = CrossingTape::compile(&dae.graph, &inputs)?;
        let mut tapes = HashMap::new();
        for (name, nodes) in extra {
            tapes.insert(*name, Tape::compile(&dae.graph, nodes, &inputs)?);
        }
        let residual_text = (0..n).map(|i| dae.describe_residual(i)).collect();
        let definition_text = dae
            .definitions
            .iter()
            .map(|(_, o)| dae.describe_origin(o))
            .collect();
        Ok(Compiled {
            residual_text,
            definition_text,
            n,
            inputs,
            known_vars,
            pre_sources,
            residual,
            jacobian,
            pattern,
            assembly,
            crossings,
            extra: tapes,
        })
    }

    /// Known values (in input order) from per-variable values.
    pub fn known_from(&self, values: &[f64]) -> Vec<f64> {
        self.known_vars
            .iter()
            .map(|v| values.get(*v).copied().unwrap_or(0.0))
            .collect()
    }
}

impl System {
    /// The system with known values `known` (in `compiled.known_vars` order) and `pre`
    /// values (in `compiled.pre_sources` order); missing values are 0.
    pub fn new(compiled: Compiled, known: Vec<f64>, pre: Vec<f64>, frozen: Frozen) -> System {
        let len = compiled.inputs.len();
        let nj = compiled.jacobian.entries.len();
        let mut sys = System {
            functions: None,
            compiled,
            frozen,
            buf: vec![0.0; len],
            scratch: Vec::new(),
            jac_values: vec![0.0; nj],
            last_error: None,
            blame: None,
        };
        for (slot, v) in sys.known_slots().iter_mut().zip(known) {
            *slot = v;
        }
        sys.set_pre(&pre);
        sys
    }

    /// The known values (parameters, discrete variables, inputs) in
    /// `compiled.known_vars` order. They live in the tape input buffer, after y and y', so
    /// an evaluation copies only y and y'.
    pub fn known(&self) -> &[f64] {
        &self.buf[self.known_range()]
    }

    fn known_slots(&mut self) -> &mut [f64] {
        let range = self.known_range();
        &mut self.buf[range]
    }

    /// Where the known values sit in the input buffer; the `pre` values follow.
    fn known_range(&self) -> std::ops::Range<usize> {
        let start = 2 * self.compiled.n;
        start..start + self.compiled.known_vars.len()
    }

    /// Set the `k`-th known value; whether it changed.
    pub fn set_known(&mut self, k: usize, value: f64) -> bool {
        match self.known_slots().get_mut(k) {
            Some(slot) if *slot != value => {
                *slot = value;
                true
            }
            _ => false,
        }
    }

    /// The `pre` values in `compiled.pre_sources` order.
    pub fn pre(&self) -> &[f64] {
        &self.buf[self.known_range().end..]
    }

    /// Set the `pre` values (in `compiled.pre_sources` order).
    pub fn set_pre(&mut self, pre: &[f64]) {
        let start = self.known_range().end;
        for (slot, v) in self.buf[start..].iter_mut().zip(pre) {
            *slot = *v;
        }
    }

    /// Put y and y' into the input buffer (the known and `pre` values are there already).
    fn load(&mut self, y: &[f64], yp: &[f64]) {
        let n = self.compiled.n;
        self.buf[..n].copy_from_slice(&y[..n]);
        self.buf[n..2 * n].copy_from_slice(&yp[..n]);
    }

    /// Evaluation options for the current frozen values.
    pub fn eval_options(&self) -> EvalOptions<'_> {
        options(&self.frozen, self.functions.as_deref(), true)
    }

    /// The current input buffer (after `load`).
    pub fn inputs_for(&mut self, y: &[f64], yp: &[f64]) -> &[f64] {
        self.load(y, yp);
        &self.buf
    }

    /// Evaluate a named extra tape at (t, y, y').
    pub fn eval_extra(
        &mut self,
        name: &str,
        t: f64,
        y: &[f64],
        yp: &[f64],
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        self.load(y, yp);
        let opts = options(&self.frozen, self.functions.as_deref(), true);
        match self.compiled.extra.get(name) {
            Some(t_) => t_.eval_with(&self.buf, t, &opts, out, &mut self.scratch),
            None => Ok(()),
        }
    }

    /// The first eliminated unknown (index into `dae.definitions`) whose value at
    /// (t, y, y') is not finite, with that value.
    pub fn failed_definition(&mut self, t: f64, y: &[f64], yp: &[f64]) -> Option<(usize, f64)> {
        let n = self.compiled.definition_text.len();
        if n == 0 {
            return None;
        }
        let mut out = vec![0.0; n];
        // The tape reports the first non-finite output as an error; the values are
        // written either way, and the first non-finite one in solving order is the cause.
        let _ = self.eval_extra(DEFINITIONS, t, y, yp, &mut out);
        out.iter().position(|v| !v.is_finite()).map(|k| (k, out[k]))
    }

    /// Crossing function values at (t, y, y').
    pub fn crossing_values(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
    ) -> Result<Vec<f64>, EvalError> {
        self.load(y, yp);
        let mut g = vec![0.0; self.compiled.crossings.len()];
        let opts = options(&self.frozen, self.functions.as_deref(), true);
        self.compiled
            .crossings
            .eval_functions(&self.buf, t, &opts, &mut g, &mut self.scratch)?;
        Ok(g)
    }

    /// Fresh relation values at (t, y, y').
    pub fn relations_live(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
    ) -> Result<Vec<bool>, EvalError> {
        self.load(y, yp);
        let mut out = vec![false; self.compiled.crossings.len()];
        let opts = options(&self.frozen, self.functions.as_deref(), false);
        self.compiled
            .crossings
            .relations_live(&self.buf, t, &opts, &mut out, &mut self.scratch)?;
        Ok(out)
    }

    /// Residual with the current frozen values (also used by initialisation).
    pub fn eval_residual(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), EvalError> {
        self.load(y, yp);
        let opts = options(&self.frozen, self.functions.as_deref(), true);
        self.compiled
            .residual
            .eval_with(&self.buf, t, &opts, r, &mut self.scratch)
    }

    /// Jacobian entries ∂F/∂y, ∂F/∂y' in `compiled.jacobian.entries` order.
    pub fn eval_jacobian_entries(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
    ) -> Result<&[f64], EvalError> {
        self.load(y, yp);
        let opts = options(&self.frozen, self.functions.as_deref(), true);
        self.compiled.jacobian.tape.eval_with(
            &self.buf,
            t,
            &opts,
            &mut self.jac_values,
            &mut self.scratch,
        )?;
        Ok(&self.jac_values)
    }

    /// The iteration matrix `∂F/∂y + cj ∂F/∂y'` IDA asks for at (t, y, y'), one value per
    /// `compiled.pattern` slot, into `out` (what the Jacobian callback hands to IDA).
    pub fn eval_iteration_into(
        &mut self,
        t: f64,
        cj: f64,
        y: &[f64],
        yp: &[f64],
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        if out.len() != self.compiled.pattern.len() {
            return Err(EvalError::Shape {
                what: "iteration matrix slots",
                expected: self.compiled.pattern.len(),
                got: out.len(),
            });
        }
        self.eval_jacobian_entries(t, y, yp)?;
        self.compiled.assembly.fill(&self.jac_values, cj, out);
        Ok(())
    }
}

/// A recoverable failure naming the equation whose residual went wrong.
fn recoverable(e: EvalError, text: &[String]) -> ResidualError {
    match &e {
        EvalError::NonFinite { output, value } => match text.get(*output) {
            Some(t) => ResidualError::Recoverable(format!("the residual of `{t}` is {value}")),
            None => ResidualError::Recoverable(e.to_string()),
        },
        _ => ResidualError::Recoverable(e.to_string()),
    }
}

impl DaeSystem for System {
    fn size(&self) -> usize {
        self.compiled.n
    }

    fn residual(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError> {
        let res = self.eval_residual(t, y, yp, r);
        res.map_err(|e| {
            self.last_error = Some(e.clone());
            // A residual uses eliminated unknowns: the first of them (in solving order)
            // that is not finite names the equation that really failed.
            let err = match self.failed_definition(t, y, yp) {
                Some((k, value)) => ResidualError::Recoverable(format!(
                    "`{}` gives {value}",
                    self.compiled.definition_text[k]
                )),
                None => recoverable(e, &self.compiled.residual_text),
            };
            // Once IDA's own iterate is NaN (its step size collapsed after repeated
            // failures), every residual is NaN: keep blaming the equation that failed
            // first, at a point where y and y' were still finite.
            let finite = y.iter().chain(yp).all(|v| v.is_finite());
            match (&err, finite, &self.blame) {
                (ResidualError::Recoverable(m), true, _) => {
                    self.blame = Some(format!("{m} at t = {t}"));
                    err
                }
                (_, false, Some(b)) => ResidualError::Recoverable(format!(
                    "{b} (then the solver's iterate became non-finite)"
                )),
                _ => err,
            }
        })
    }

    fn jacobian(
        &mut self,
        t: f64,
        cj: f64,
        y: &[f64],
        yp: &[f64],
        jac: &mut JacobianSink,
    ) -> Result<(), ResidualError> {
        let result = match jac.values_mut() {
            Some(vals) => self.eval_iteration_into(t, cj, y, yp, vals),
            None => {
                let mut vals = vec![0.0; self.compiled.pattern.len()];
                let r = self.eval_iteration_into(t, cj, y, yp, &mut vals);
                for (&(row, col), v) in self.compiled.pattern.iter().zip(vals) {
                    jac.add(row, col, v);
                }
                r
            }
        };
        result.map_err(|e| {
            self.last_error = Some(e.clone());
            ResidualError::Recoverable(format!("Jacobian: {e}"))
        })
    }

    fn jacobian_pattern(&self) -> Option<Vec<(usize, usize)>> {
        Some(self.compiled.pattern.clone())
    }

    fn n_roots(&self) -> usize {
        self.compiled.crossings.len()
    }

    fn roots(&mut self, t: f64, y: &[f64], yp: &[f64], g: &mut [f64]) -> Result<(), ResidualError> {
        self.load(y, yp);
        let opts = options(&self.frozen, self.functions.as_deref(), true);
        self.compiled
            .crossings
            .eval_functions(&self.buf, t, &opts, g, &mut self.scratch)
            .map_err(|e| ResidualError::Fatal(e.to_string()))
    }
}
