//! Evaluation context, errors, user functions, and the DAG evaluator for one-off values.
//!
//! The evaluator visits every node reachable from the root once, children first, with the
//! operator semantics of `ops.rs`; it exists for tests, diagnostics and one-off values.
//! The solver's hot loop uses a compiled [`Tape`](super::Tape), which gives the same bits.

use std::fmt;

use super::graph::{ExprGraph, Node};
use super::hash::FxHashMap;
use super::ops::{self, truth};
use super::{Flag, Leaf, NodeId};

/// User functions, interpreted elsewhere. Indices are [`ExprGraph::functions`] positions.
pub trait FunctionTable {
    /// Output `output` of function `f` at `args`. The message of an error is reported only
    /// if the failed value reaches an output (see [`EvalError::Function`]).
    fn call(&self, f: usize, args: &[f64], output: usize) -> Result<f64, String>;

    /// `∂ output / ∂ args[k]`. The default is a central difference with step
    /// `h = ε^(1/3)·max(1, |args[k]|)` (ε the machine epsilon), which balances truncation
    /// (`O(h²)`) against rounding (`O(ε/h)`) for about 10 correct digits on smooth
    /// functions; override it with an exact derivative where one exists.
    fn partial(&self, f: usize, args: &[f64], output: usize, k: usize) -> Result<f64, String> {
        let h = f64::EPSILON.cbrt() * args[k].abs().max(1.0);
        let mut x = args.to_vec();
        x[k] = args[k] + h;
        let up = self.call(f, &x, output)?;
        x[k] = args[k] - h;
        let down = self.call(f, &x, output)?;
        Ok((up - down) / (2.0 * h))
    }
}

/// Settings shared by the evaluator and the tapes.
#[derive(Clone, Copy, Default)]
pub struct EvalOptions<'a> {
    /// Held relation values, by crossing index: a relation with a crossing reads its entry
    /// (its value at the last event). `None`: every relation is evaluated live.
    pub held: Option<&'a [bool]>,
    /// Homotopy parameter λ: `None` evaluates `homotopy(a, s)` as `a`.
    pub lambda: Option<f64>,
    /// User functions, needed only if the expression calls any.
    pub functions: Option<&'a dyn FunctionTable>,
    /// Value of `initial()`.
    pub initial: bool,
    /// Value of `terminal()`.
    pub terminal: bool,
}

impl fmt::Debug for EvalOptions<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("EvalOptions")
            .field("held", &self.held)
            .field("lambda", &self.lambda)
            .field("functions", &self.functions.is_some())
            .field("initial", &self.initial)
            .field("terminal", &self.terminal)
            .finish()
    }
}

/// Values for a DAG evaluation: `syms[i]` is the value of `Sym(i)`, `ders[i]` of `der(Sym(i))`,
/// `pres[i]` of `pre(Sym(i))`.
#[derive(Debug, Clone, Copy)]
pub struct Env<'a> {
    pub syms: &'a [f64],
    pub ders: &'a [f64],
    pub pres: &'a [f64],
    pub time: f64,
    pub options: EvalOptions<'a>,
}

impl<'a> Env<'a> {
    /// Symbols only, relations live, no λ, no functions.
    pub fn new(syms: &'a [f64], time: f64) -> Env<'a> {
        Env {
            syms,
            ders: &[],
            pres: &[],
            time,
            options: EvalOptions::default(),
        }
    }

    /// The value of a leaf, if the environment has one.
    pub fn leaf(&self, l: Leaf) -> Option<f64> {
        match l {
            Leaf::Sym(s) => self.syms.get(s.0 as usize).copied(),
            Leaf::Der(s) => self.ders.get(s.0 as usize).copied(),
            Leaf::Pre(s) => self.pres.get(s.0 as usize).copied(),
        }
    }
}

/// Why an evaluation failed.
#[derive(Debug, Clone, PartialEq)]
pub enum EvalError {
    /// Output `output` is NaN or infinite (division by zero, `sqrt` or `log` of a negative,
    /// overflow, ...).
    NonFinite { output: usize, value: f64 },
    /// A user function failed (its value became NaN) and `output` is the first output that
    /// is not finite. A failure whose value reaches no output (an untaken `if` branch) is
    /// not an error.
    Function {
        output: usize,
        function: usize,
        message: String,
    },
    /// The expression calls user functions but no [`FunctionTable`] was given.
    NoFunctionTable { function: usize },
    /// The [`Env`] has no value for a leaf.
    Unbound { leaf: Leaf },
    /// A slice of the wrong length was passed.
    Shape {
        what: &'static str,
        expected: usize,
        got: usize,
    },
}

impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EvalError::NonFinite { output, value } => {
                write!(f, "output {output} evaluated to {value}")
            }
            EvalError::Function {
                output,
                function,
                message,
            } => write!(f, "output {output}: function #{function} failed: {message}"),
            EvalError::NoFunctionTable { function } => {
                write!(f, "function #{function} called without a function table")
            }
            EvalError::Unbound { leaf } => write!(f, "no value for {leaf}"),
            EvalError::Shape {
                what,
                expected,
                got,
            } => write!(f, "{what}: expected {expected} values, got {got}"),
        }
    }
}

impl std::error::Error for EvalError {}

/// The first failed user-function call of an evaluation, reported if an output is not finite.
pub(crate) type CallFailure = Option<(usize, String)>;

/// Turn the outputs and a recorded call failure into the evaluation's result.
pub(crate) fn check_outputs(out: &[f64], failure: &CallFailure) -> Result<(), EvalError> {
    // Fast path without branches, so it vectorises: only inf and NaN have every exponent
    // bit set. (It matters next to native tapes, where it is a good part of the cost.)
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    if !out
        .iter()
        .fold(false, |bad, v| bad | (v.to_bits() & EXPONENT == EXPONENT))
    {
        return Ok(());
    }
    for (output, &value) in out.iter().enumerate() {
        if !value.is_finite() {
            return Err(match failure {
                Some((function, message)) => EvalError::Function {
                    output,
                    function: *function,
                    message: message.clone(),
                },
                None => EvalError::NonFinite { output, value },
            });
        }
    }
    Ok(())
}

impl ExprGraph {
    /// Value of `node`; a non-finite value is an error (output 0).
    pub fn eval(&self, node: NodeId, env: &Env<'_>) -> Result<f64, EvalError> {
        let mut out = [0.0];
        self.eval_many(&[node], env, &mut out)?;
        Ok(out[0])
    }

    /// Values of several nodes (shared subexpressions computed once) into `out`; the
    /// values are written even when the result is an error.
    pub fn eval_many(
        &self,
        nodes: &[NodeId],
        env: &Env<'_>,
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        if out.len() != nodes.len() {
            return Err(EvalError::Shape {
                what: "eval outputs",
                expected: nodes.len(),
                got: out.len(),
            });
        }
        let opts = &env.options;
        let mut val: FxHashMap<NodeId, f64> = FxHashMap::default();
        let mut failure: CallFailure = None;
        for n in self.reachable(nodes) {
            let v = |x: NodeId| val[&x];
            let x = match self.node(n) {
                Node::Const(_) | Node::Bool(_) => self.number(n).unwrap_or(f64::NAN),
                Node::Leaf(l) => env.leaf(l).ok_or(EvalError::Unbound { leaf: l })?,
                Node::Time => env.time,
                Node::Flag(Flag::Initial) => truth(opts.initial),
                Node::Flag(Flag::Terminal) => truth(opts.terminal),
                Node::Unary(op, a) => op.apply(v(a)),
                Node::Binary(op, a, b) => op.apply(v(a), v(b)),
                Node::Rel { op, a, b, .. } => match (self.crossing_of(n), opts.held) {
                    (Some(i), Some(held)) => truth(*held.get(i).ok_or(EvalError::Shape {
                        what: "held relation values",
                        expected: self.crossings().len(),
                        got: held.len(),
                    })?),
                    _ => op.apply(v(a), v(b)),
                },
                Node::If(c, t, f) => ops::select(v(c), v(t), v(f)),
                Node::NoEvent(a) | Node::Smooth(_, a) => v(a),
                Node::Homotopy(a, s) => ops::homotopy(v(a), v(s), opts.lambda),
                Node::SemiLinear(x, p, q) => ops::semi_linear(v(x), v(p), v(q)),
                Node::Call(c) => {
                    let call = self.call_data(c);
                    let table = opts.functions.ok_or(EvalError::NoFunctionTable {
                        function: call.function,
                    })?;
                    let args: Vec<f64> = call.args.iter().map(|&a| v(a)).collect();
                    let r = match call.partial {
                        None => table.call(call.function, &args, call.output),
                        Some(k) => table.partial(call.function, &args, call.output, k),
                    };
                    match r {
                        Ok(x) => x,
                        Err(message) => {
                            failure.get_or_insert((call.function, message));
                            f64::NAN
                        }
                    }
                }
            };
            val.insert(n, x);
        }
        for (o, n) in out.iter_mut().zip(nodes) {
            *o = val[n];
        }
        check_outputs(out, &failure)
    }
}
