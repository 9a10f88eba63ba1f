//! Symbolic expressions: the core that structural analysis, index reduction and the solver
//! share.
//!
//! An [`ExprGraph`] is a hash-consed DAG arena. Every node is built through simplifying
//! constructors ([`ExprGraph::add`], [`ExprGraph::sin`], ...; `simplify.rs`), so equal
//! subexpressions are one [`NodeId`] and `a + b` is the same node as `b + a`. Flat model
//! expressions enter through [`ExprGraph::from_flat`] (`build.rs`).
//!
//! On top of the graph:
//!
//! - differentiation (`diff.rs`): partial derivatives [`ExprGraph::diff`], memoised per
//!   (node, variable) so derivative DAGs stay shared, and the total time derivative
//!   [`ExprGraph::time_derivative`] used by index reduction;
//! - zero crossings (`crossings.rs`): relations that can change during integration get an
//!   index; evaluation reads their *held* value (the value at the last event) so the
//!   residual is smooth between events, while the crossing functions `a - b` go to the
//!   solver's root finder;
//! - evaluation: a DAG walk for one-off values ([`ExprGraph::eval`], `eval.rs`) and a flat
//!   register tape for the solver's hot loop ([`Tape`], [`JacobianTape`],
//!   [`CrossingTape`]; `tape.rs`), which runs as native code where Cranelift can compile
//!   it (`jit.rs`). All use the operator semantics of `ops.rs`, so they agree bit for bit.
//!
//! # Invariants
//!
//! - Children are created before their parents, so `child < parent` for every edge: the
//!   id order is a topological order. All passes rely on it and are iterative (explicit
//!   stacks, sorted work lists), so a chain of 10⁵ nodes never overflows the stack.
//! - A relation node carries an `event` flag. Relations built inside `noEvent(...)` or
//!   `smooth(...)`, and those the differentiator introduces (for `min`, `max`,
//!   `semiLinear`), are *live*: never zero-crossing candidates, always evaluated as
//!   written. The public constructors [`ExprGraph::no_event`] and [`ExprGraph::smooth`]
//!   rewrite their argument's relations to live ones, so a relation node inside `noEvent`
//!   can never be held.
//!
//! # NaN policy
//!
//! Evaluation never branches on domain errors: `1/0` gives `inf`, `sqrt(-1)` and `log(-1)`
//! give NaN, exactly as IEEE 754 does, and the *outputs* are checked once at the end: a
//! non-finite output is an [`EvalError::NonFinite`] naming the output. To keep that check
//! sound, NaN also propagates through the Boolean part: a relation, `and`, `or` or `not`
//! with a NaN operand is NaN (not `false` as in IEEE), and `if` with a NaN condition is NaN;
//! `min`/`max` propagate NaN too. A NaN in an untaken `if` branch does not reach the output
//! and is not an error — that is what guards like `if x > 0 then sqrt(x) else 0` rely on.
//! Constant folding never produces a non-finite constant: such a fold keeps the node, so
//! the error surfaces at evaluation with its output index.
//!
//! The simplifier follows common CAS and Modelica-tool practice and may drop a NaN that a
//! literal evaluation would produce: `0 * x → 0`, `0 / x → 0`, `x - x → 0`,
//! `if c then a else a → a`. These rules are what keep derivative graphs small.
//!
//! # Not handled (yet)
//!
//! `floor`, `ceil`, `integer`, `div`, `mod` and `rem` are evaluated live here: the
//! simulation replaces those of varying arguments by event counters before it builds the
//! graph (`solve::jumps`), so the graph never sees their jumps. `sample`, `delay` and
//! string expressions are rejected by [`ExprGraph::from_flat`] with an error naming them.

mod build;
mod crossings;
mod diff;
mod eval;
mod graph;
mod hash;
mod jit;
mod ops;
mod rewrite;
mod simplify;
mod tape;

use std::fmt;

pub use crossings::Crossing;
pub use eval::{Env, EvalError, EvalOptions, FunctionTable};
pub use graph::{Call, CallId, ExprGraph, Node};
pub use ops::{BinaryOp, RelOp, UnaryOp};
pub use rewrite::SharedMemo;
pub use tape::{CrossingTape, JacobianEntry, JacobianTape, Tape};

/// A node of an [`ExprGraph`]. Ids are only meaningful for the graph that made them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(u32);

impl NodeId {
    /// Position in the arena (also a topological rank: children have smaller ids).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// A symbol: a variable whose meaning the caller decides (state, algebraic variable,
/// parameter, derivative dummy...). The number is the caller's own index.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Sym(pub u32);

/// A value supplied from outside: a symbol, its derivative `der(s)` or its left limit
/// `pre(s)`. These are the inputs of a [`Tape`] and the variables one can differentiate
/// with respect to (the DAE residual `F(t, y, y')` needs both `∂F/∂y` and `∂F/∂y'`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Leaf {
    Sym(Sym),
    Der(Sym),
    Pre(Sym),
}

impl Leaf {
    /// The symbol this leaf refers to.
    pub fn sym(self) -> Sym {
        match self {
            Leaf::Sym(s) | Leaf::Der(s) | Leaf::Pre(s) => s,
        }
    }
}

impl From<Sym> for Leaf {
    fn from(s: Sym) -> Leaf {
        Leaf::Sym(s)
    }
}

impl fmt::Display for Leaf {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Leaf::Sym(s) => write!(f, "s{}", s.0),
            Leaf::Der(s) => write!(f, "der(s{})", s.0),
            Leaf::Pre(s) => write!(f, "pre(s{})", s.0),
        }
    }
}

/// The inputs of a tape are leaves.
pub type TapeInput = Leaf;

/// Boolean built-ins whose value comes from the simulation phase, not from variables.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Flag {
    /// `initial()`: true during initialisation.
    Initial,
    /// `terminal()`: true at the end of the simulation.
    Terminal,
}

/// Why an expression could not be built, differentiated or compiled.
#[derive(Debug, Clone, PartialEq)]
pub enum ExprError {
    /// A construct this module does not represent (strings, `delay`, `sample`, ...).
    Unsupported { construct: String },
    /// A built-in called with the wrong number of arguments.
    Arity {
        builtin: &'static str,
        min: usize,
        max: usize,
        got: usize,
    },
    /// A built-in argument of the wrong form (`pre(x + y)`, `smooth(k, e)` with `k` not a
    /// constant non-negative integer).
    BadArgument {
        builtin: &'static str,
        reason: String,
    },
    /// No symbolic derivative exists: second derivatives of user functions, `der(der(x))`
    /// in a total time derivative (substitute derivative variables first).
    NotDifferentiable { what: String },
    /// A tape was compiled over outputs that use a leaf missing from its inputs.
    MissingInput { leaf: Leaf },
}

impl fmt::Display for ExprError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExprError::Unsupported { construct } => {
                write!(f, "{construct} is not supported in equations")
            }
            ExprError::Arity {
                builtin,
                min,
                max,
                got,
            } => {
                if min == max {
                    write!(f, "{builtin}() takes {min} argument(s), got {got}")
                } else {
                    write!(f, "{builtin}() takes {min} to {max} arguments, got {got}")
                }
            }
            ExprError::BadArgument { builtin, reason } => write!(f, "{builtin}(): {reason}"),
            ExprError::NotDifferentiable { what } => write!(f, "cannot differentiate {what}"),
            ExprError::MissingInput { leaf } => {
                write!(f, "the expression uses {leaf}, which is not a tape input")
            }
        }
    }
}

impl std::error::Error for ExprError {}
