//! The flat model: scalar variables with dotted names and scalar equations over them.
//!
//! This is the flattener's output and the structural analysis' input. Arrays are already
//! expanded (`x[2]`), connections already turned into equations, parameters kept as
//! variables with their binding expressions (so `--param` and sweeps can change them
//! without flattening again) and their values as evaluated at flattening time.

use std::fmt::{self, Write as _};

use indexmap::IndexMap;

pub use crate::ast::{BinOp, Causality, UnOp, Variability};
use crate::diagnostics::Span;

/// Index of a variable in [`FlatModel::variables`].
pub type VarId = usize;

/// Scalar type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ScalarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl ScalarType {
    pub fn keyword(self) -> &'static str {
        match self {
            ScalarType::Real => "Real",
            ScalarType::Integer => "Integer",
            ScalarType::Boolean => "Boolean",
            ScalarType::String => "String",
        }
    }
}

/// `stateSelect` attribute values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum StateSelect {
    Never,
    Avoid,
    #[default]
    Default,
    Prefer,
    Always,
}

impl StateSelect {
    pub fn from_name(s: &str) -> Option<StateSelect> {
        Some(match s {
            "never" => StateSelect::Never,
            "avoid" => StateSelect::Avoid,
            "default" => StateSelect::Default,
            "prefer" => StateSelect::Prefer,
            "always" => StateSelect::Always,
            _ => return None,
        })
    }

    /// The value of `StateSelect.<literal>` (1 = never ... 5 = always).
    pub fn from_index(k: usize) -> Option<StateSelect> {
        ["never", "avoid", "default", "prefer", "always"]
            .get(k.checked_sub(1)?)
            .and_then(|n| StateSelect::from_name(n))
    }

    pub fn name(self) -> &'static str {
        match self {
            StateSelect::Never => "never",
            StateSelect::Avoid => "avoid",
            StateSelect::Default => "default",
            StateSelect::Prefer => "prefer",
            StateSelect::Always => "always",
        }
    }
}

/// A constant value (parameters, constants, evaluated structural expressions).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i64),
    Bool(bool),
    String(String),
}

impl Value {
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Real(x) => Some(*x),
            Value::Integer(i) => Some(*i as f64),
            Value::Bool(b) => Some(f64::from(u8::from(*b))),
            Value::String(_) => None,
        }
    }

    pub fn as_bool(&self) -> Option<bool> {
        match self {
            Value::Bool(b) => Some(*b),
            _ => None,
        }
    }

    /// Integer value of an Integer, or of a Real that is exactly integral.
    pub fn as_i64(&self) -> Option<i64> {
        match self {
            Value::Integer(i) => Some(*i),
            Value::Real(x) if x.fract() == 0.0 && x.abs() < 9.0e15 => Some(*x as i64),
            _ => None,
        }
    }

    pub fn to_expr(&self) -> Expr {
        match self {
            Value::Real(x) => Expr::Real(*x),
            Value::Integer(i) => Expr::Integer(*i),
            Value::Bool(b) => Expr::Bool(*b),
            Value::String(s) => Expr::String(s.clone()),
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => f.write_str(&format_real(*x)),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Bool(b) => write!(f, "{b}"),
            Value::String(s) => write!(f, "{s:?}"),
        }
    }
}

/// Print a real so that it reads back as the same Real (always with a `.` or exponent).
pub fn format_real(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x.is_infinite() {
        return if x > 0.0 {
            "1e+308".into()
        } else {
            "-1e+308".into()
        };
    }
    let s = format!("{x:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") {
        s
    } else {
        format!("{s}.0")
    }
}

/// Built-in operators and functions that survive flattening.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Builtin {
    Der,
    Pre,
    Edge,
    Change,
    Initial,
    Terminal,
    Sample,
    NoEvent,
    Smooth,
    Homotopy,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Atan2,
    Sinh,
    Cosh,
    Tanh,
    Exp,
    Log,
    Log10,
    Sqrt,
    Abs,
    Sign,
    Min,
    Max,
    Floor,
    Ceil,
    Mod,
    Rem,
    Div,
    IntegerOf,
    Delay,
    SemiLinear,
}

impl Builtin {
    /// Modelica name and arity range.
    pub fn name(self) -> &'static str {
        use Builtin::*;
        match self {
            Der => "der",
            Pre => "pre",
            Edge => "edge",
            Change => "change",
            Initial => "initial",
            Terminal => "terminal",
            Sample => "sample",
            NoEvent => "noEvent",
            Smooth => "smooth",
            Homotopy => "homotopy",
            Sin => "sin",
            Cos => "cos",
            Tan => "tan",
            Asin => "asin",
            Acos => "acos",
            Atan => "atan",
            Atan2 => "atan2",
            Sinh => "sinh",
            Cosh => "cosh",
            Tanh => "tanh",
            Exp => "exp",
            Log => "log",
            Log10 => "log10",
            Sqrt => "sqrt",
            Abs => "abs",
            Sign => "sign",
            Min => "min",
            Max => "max",
            Floor => "floor",
            Ceil => "ceil",
            Mod => "mod",
            Rem => "rem",
            Div => "div",
            IntegerOf => "integer",
            Delay => "delay",
            SemiLinear => "semiLinear",
        }
    }

    pub fn from_name(s: &str) -> Option<Builtin> {
        use Builtin::*;
        Some(match s {
            "der" => Der,
            "pre" => Pre,
            "edge" => Edge,
            "change" => Change,
            "initial" => Initial,
            "terminal" => Terminal,
            "sample" => Sample,
            "noEvent" => NoEvent,
            "smooth" => Smooth,
            "homotopy" => Homotopy,
            "sin" => Sin,
            "cos" => Cos,
            "tan" => Tan,
            "asin" => Asin,
            "acos" => Acos,
            "atan" => Atan,
            "atan2" => Atan2,
            "sinh" => Sinh,
            "cosh" => Cosh,
            "tanh" => Tanh,
            "exp" => Exp,
            "log" => Log,
            "log10" => Log10,
            "sqrt" => Sqrt,
            "abs" => Abs,
            "sign" => Sign,
            "min" => Min,
            "max" => Max,
            "floor" => Floor,
            "ceil" => Ceil,
            "mod" => Mod,
            "rem" => Rem,
            "div" => Div,
            "integer" => IntegerOf,
            "delay" => Delay,
            "semiLinear" => SemiLinear,
            _ => return None,
        })
    }

    /// (min, max) number of scalar arguments.
    pub fn arity(self) -> (usize, usize) {
        use Builtin::*;
        match self {
            Initial | Terminal => (0, 0),
            Atan2 | Mod | Rem | Div | Smooth | Homotopy | Sample | Min | Max => (2, 2),
            Delay => (2, 3),
            SemiLinear => (3, 3),
            _ => (1, 1),
        }
    }

    /// Element-wise numeric functions (apply to each element of an array argument).
    pub fn is_elementwise(self) -> bool {
        use Builtin::*;
        matches!(
            self,
            Der | Pre
                | NoEvent
                | Sin
                | Cos
                | Tan
                | Asin
                | Acos
                | Atan
                | Sinh
                | Cosh
                | Tanh
                | Exp
                | Log
                | Log10
                | Sqrt
                | Abs
                | Sign
                | Floor
                | Ceil
                | IntegerOf
        )
    }
}

/// A scalar expression over flat variables.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    Real(f64),
    Integer(i64),
    Bool(bool),
    String(String),
    Var(VarId),
    Time,
    Unary(UnOp, Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    If(Vec<(Expr, Expr)>, Box<Expr>),
    Builtin(Builtin, Vec<Expr>),
    /// Call of a user function (by fully qualified name) with scalar arguments; `output`
    /// selects which output (0 for the first) for functions with several.
    Call {
        name: String,
        args: Vec<Expr>,
        output: usize,
    },
}

impl Expr {
    pub fn binary(op: BinOp, a: Expr, b: Expr) -> Expr {
        Expr::Binary(op, Box::new(a), Box::new(b))
    }

    pub fn negate(a: Expr) -> Expr {
        Expr::Unary(UnOp::Neg, Box::new(a))
    }

    pub fn der(a: Expr) -> Expr {
        Expr::Builtin(Builtin::Der, vec![a])
    }

    /// Visit every variable referenced (der(x) visits x).
    pub fn visit_vars(&self, f: &mut impl FnMut(VarId, bool)) {
        self.visit_vars_in(false, f)
    }

    fn visit_vars_in(&self, under_der: bool, f: &mut impl FnMut(VarId, bool)) {
        match self {
            Expr::Var(v) => f(*v, under_der),
            Expr::Unary(_, a) => a.visit_vars_in(under_der, f),
            Expr::Binary(_, a, b) => {
                a.visit_vars_in(under_der, f);
                b.visit_vars_in(under_der, f);
            }
            Expr::If(branches, other) => {
                for (c, e) in branches {
                    c.visit_vars_in(under_der, f);
                    e.visit_vars_in(under_der, f);
                }
                other.visit_vars_in(under_der, f);
            }
            Expr::Builtin(b, args) => {
                let d = under_der || *b == Builtin::Der;
                for a in args {
                    a.visit_vars_in(d, f);
                }
            }
            Expr::Call { args, .. } => {
                for a in args {
                    a.visit_vars_in(under_der, f);
                }
            }
            _ => {}
        }
    }
}

/// Where an equation came from, for messages.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Origin {
    pub span: Span,
    /// Dotted instance path of the component whose class holds the equation ("" for the
    /// top level), or a note such as "connect(a.p, b.n)".
    pub context: String,
}

/// An action inside a `when` clause.
#[derive(Debug, Clone, PartialEq)]
pub enum WhenAction {
    /// `v = e` inside `when`: v keeps its value between events.
    Assign {
        var: VarId,
        value: Expr,
        origin: Origin,
    },
    Reinit {
        var: VarId,
        value: Expr,
        origin: Origin,
    },
    Assert {
        condition: Expr,
        message: Expr,
        origin: Origin,
    },
    Terminate {
        message: Expr,
        origin: Origin,
    },
}

/// A flat equation.
#[derive(Debug, Clone, PartialEq)]
pub enum Equation {
    /// `lhs = rhs`
    Equal {
        lhs: Expr,
        rhs: Expr,
        origin: Origin,
    },
    /// `when c1 then ... elsewhen c2 then ... end when`
    When {
        branches: Vec<(Expr, Vec<WhenAction>)>,
        origin: Origin,
    },
    /// `assert(condition, message, level)`: level 0 error, 1 warning
    Assert {
        condition: Expr,
        message: Expr,
        warning: bool,
        origin: Origin,
    },
}

impl Equation {
    pub fn origin(&self) -> &Origin {
        match self {
            Equation::Equal { origin, .. }
            | Equation::When { origin, .. }
            | Equation::Assert { origin, .. } => origin,
        }
    }

    /// How many unknowns this equation determines (for the balance count).
    pub fn count(&self) -> usize {
        match self {
            Equation::Equal { .. } => 1,
            Equation::When { branches, .. } => branches
                .first()
                .map(|(_, acts)| {
                    acts.iter()
                        .filter(|a| matches!(a, WhenAction::Assign { .. }))
                        .count()
                })
                .unwrap_or(0),
            Equation::Assert { .. } => 0,
        }
    }
}

/// A statement of a flat algorithm section (variables are flat variables).
#[derive(Debug, Clone, PartialEq)]
pub enum Statement {
    Assign {
        var: VarId,
        value: Expr,
        origin: Origin,
    },
    If {
        branches: Vec<(Expr, Vec<Statement>)>,
        otherwise: Vec<Statement>,
    },
    While {
        condition: Expr,
        body: Vec<Statement>,
    },
    When {
        branches: Vec<(Expr, Vec<Statement>)>,
    },
    Reinit {
        var: VarId,
        value: Expr,
        origin: Origin,
    },
    Assert {
        condition: Expr,
        message: Expr,
        warning: bool,
        origin: Origin,
    },
    Terminate {
        message: Expr,
        origin: Origin,
    },
    Break,
    Return,
}

impl Statement {
    /// Variables assigned anywhere in this statement.
    pub fn assigned(&self, out: &mut Vec<VarId>) {
        match self {
            Statement::Assign { var, .. } if !out.contains(var) => out.push(*var),
            Statement::If {
                branches,
                otherwise,
            } => {
                for (_, b) in branches {
                    b.iter().for_each(|s| s.assigned(out));
                }
                otherwise.iter().for_each(|s| s.assigned(out));
            }
            Statement::While { body, .. } => body.iter().for_each(|s| s.assigned(out)),
            Statement::When { branches } => {
                for (_, b) in branches {
                    b.iter().for_each(|s| s.assigned(out));
                }
            }
            _ => {}
        }
    }
}

/// An algorithm section: its statements and the variables it assigns (its outputs).
#[derive(Debug, Clone, PartialEq)]
pub struct Algorithm {
    pub statements: Vec<Statement>,
    pub outputs: Vec<VarId>,
    pub origin: Origin,
}

/// A scalar variable of the flat model.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Dotted name: `gear.tyre.y`, `m[2].s`.
    pub name: String,
    pub ty: ScalarType,
    pub variability: Variability,
    pub causality: Causality,
    /// Declared `input` at the top level: known from outside, not an unknown.
    pub top_level_input: bool,
    pub flow: bool,
    /// Binding (`= expr`): for parameters and constants, their value expression; for
    /// other variables it has been turned into an equation and is `None` here.
    pub binding: Option<Expr>,
    /// Evaluated value of a parameter or constant.
    pub value: Option<Value>,
    pub start: Option<Expr>,
    pub fixed: Option<bool>,
    pub min: Option<Expr>,
    pub max: Option<Expr>,
    pub nominal: Option<Expr>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub state_select: StateSelect,
    /// For a variable of an enumeration type: its literals (the value k is the k-th).
    pub enumeration: Option<std::sync::Arc<[String]>>,
    pub description: Option<String>,
    pub protected: bool,
    /// The declaration.
    pub span: Span,
    /// Where the binding and each attribute got their values (the modifier or `--param`
    /// that won), so a diagnostic can point at the user's text, not the declaration.
    pub spans: AttrSpans,
}

/// Source of a variable's binding and attributes: the expression that set each, if any.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AttrSpans {
    pub binding: Option<Span>,
    pub start: Option<Span>,
    pub fixed: Option<Span>,
    pub min: Option<Span>,
    pub max: Option<Span>,
    pub nominal: Option<Span>,
    pub unit: Option<Span>,
    pub display_unit: Option<Span>,
}

impl Variable {
    pub fn new(name: String, ty: ScalarType, span: Span) -> Variable {
        Variable {
            name,
            ty,
            variability: Variability::Continuous,
            causality: Causality::None,
            top_level_input: false,
            flow: false,
            binding: None,
            value: None,
            start: None,
            fixed: None,
            min: None,
            max: None,
            nominal: None,
            unit: None,
            display_unit: None,
            state_select: StateSelect::Default,
            enumeration: None,
            description: None,
            protected: false,
            span,
            spans: AttrSpans::default(),
        }
    }

    /// Is this an unknown of the simulation (not a parameter, constant or top-level input)?
    pub fn is_unknown(&self) -> bool {
        matches!(
            self.variability,
            Variability::Continuous | Variability::Discrete
        ) && !self.top_level_input
    }
}

/// Simulation defaults from `annotation(experiment(...))`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Experiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub interval: Option<f64>,
    pub tolerance: Option<f64>,
}

/// A user function kept for later stages: inputs, outputs, locals and its algorithm.
#[derive(Debug, Clone, PartialEq)]
pub struct Function {
    pub name: String,
    /// Local variable table: inputs first, then outputs, then protected locals.
    pub variables: Vec<Variable>,
    pub inputs: Vec<VarId>,
    pub outputs: Vec<VarId>,
    /// Statements over the function's local variables (`Expr::Var` indexes `variables`).
    pub body: Vec<Statement>,
    pub span: Span,
}

/// A connector of a component, or an `input` variable of one, as the flattener found
/// it: what structure diagnostics need to name an unconnected input or flange (and
/// W201) instead of one of its variables.
#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    /// Dotted name: `j.flange_a`, `pid.u`, `a[2].p`.
    pub name: String,
    /// Dotted name of the component holding it (`j`).
    pub component: String,
    /// Name of its class (`Flange_a`, `RealInput`; `Real` for a plain input).
    pub class: String,
    /// Its declaration, in the component's class.
    pub span: Span,
    /// The declaration of the model's own component that contains it (`j` in the model,
    /// or `a` for `a.b.u`): the line a user changes.
    pub component_span: Span,
    /// Components between the model and the connector: 1 for `j.flange_a`.
    pub depth: usize,
    /// Its scalar variables (parameters excluded).
    pub variables: Vec<VarId>,
    /// A connector (usable in `connect`), not a plain `input Real u` of the component.
    pub connectable: bool,
    /// Appears as an inside connector in some `connect`.
    pub connected: bool,
    /// One of its variables got a value from a modifier (`t(tau = 1)`).
    pub bound: bool,
    /// An equation written outside its component uses one of its variables: the signal
    /// is given textually (`lqr.x[1] = gear.psi;`), which Modelica allows instead of a
    /// connection.
    pub set_textually: bool,
    /// Declared with a condition (`if useSupport`), so optional.
    pub conditional: bool,
    /// The reason of a `mustBeConnected = "..."` annotation, if any.
    pub must_be_connected: Option<String>,
    pub protected: bool,
}

impl Connector {
    /// Every variable is an input (a causal input connector or an input variable).
    pub fn is_input(&self, m: &FlatModel) -> bool {
        !self.variables.is_empty()
            && self
                .variables
                .iter()
                .all(|v| m.variables[*v].causality == Causality::Input)
    }

    /// Every variable is an output.
    pub fn is_output(&self, m: &FlatModel) -> bool {
        !self.variables.is_empty()
            && self
                .variables
                .iter()
                .all(|v| m.variables[*v].causality == Causality::Output)
    }

    /// Its name inside its component (`tau` of `t.tau`).
    pub fn member_name(&self) -> &str {
        self.name
            .strip_prefix(&self.component)
            .and_then(|r| r.strip_prefix('.'))
            .unwrap_or(&self.name)
    }

    /// The name of `v` inside the connector (`phi` of `j.flange_a.phi`).
    pub fn member<'m>(&self, m: &'m FlatModel, v: VarId) -> &'m str {
        let full = &m.variables[v].name;
        full.strip_prefix(&self.name)
            .and_then(|r| r.strip_prefix('.'))
            .unwrap_or(full)
    }
}

/// The flattened model.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FlatModel {
    pub name: String,
    /// The model's class name where it is declared: its file is the user's, whose
    /// equations a structure diagnostic blames before library ones.
    pub span: Span,
    pub description: Option<String>,
    pub variables: Vec<Variable>,
    pub equations: Vec<Equation>,
    pub initial_equations: Vec<Equation>,
    pub algorithms: Vec<Algorithm>,
    pub initial_algorithms: Vec<Algorithm>,
    pub functions: IndexMap<String, Function>,
    pub experiment: Experiment,
    /// Warnings found while flattening (W-codes), shown by every model command.
    pub warnings: Vec<crate::diagnostics::Diagnostic>,
    /// Connectors and input variables of the model's components.
    pub connectors: Vec<Connector>,
}

impl FlatModel {
    /// Find a variable by its dotted name.
    pub fn var_id(&self, name: &str) -> Option<VarId> {
        self.variables.iter().position(|v| v.name == name)
    }

    /// Number of scalar unknowns (continuous and discrete variables, not top-level inputs).
    pub fn unknown_count(&self) -> usize {
        self.variables.iter().filter(|v| v.is_unknown()).count()
    }

    /// Number of scalar equations, counting `when` assignments and algorithm outputs.
    pub fn equation_count(&self) -> usize {
        self.equations.iter().map(Equation::count).sum::<usize>()
            + self
                .algorithms
                .iter()
                .map(|a| a.outputs.len())
                .sum::<usize>()
    }

    /// Render an expression with this model's variable names.
    pub fn show(&self, e: &Expr) -> String {
        let mut s = String::new();
        write_expr(
            &mut s,
            e,
            &|v| {
                self.variables
                    .get(v)
                    .map(|x| x.name.clone())
                    .unwrap_or_else(|| format!("<var {v}>"))
            },
            0,
        );
        s
    }
}

fn precedence(op: BinOp) -> u8 {
    match op {
        BinOp::Or => 1,
        BinOp::And => 2,
        BinOp::Eq | BinOp::Ne | BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge => 4,
        BinOp::Add | BinOp::Sub | BinOp::ElemAdd | BinOp::ElemSub => 5,
        BinOp::Mul | BinOp::Div | BinOp::ElemMul | BinOp::ElemDiv => 6,
        BinOp::Pow | BinOp::ElemPow => 8,
    }
}

/// Write `e` as Modelica text, parenthesising by precedence.
pub fn write_expr(out: &mut String, e: &Expr, name: &dyn Fn(VarId) -> String, outer: u8) {
    match e {
        Expr::Real(x) => {
            if *x < 0.0 && outer > 5 {
                let _ = write!(out, "({})", format_real(*x));
            } else {
                out.push_str(&format_real(*x));
            }
        }
        Expr::Integer(i) => {
            if *i < 0 && outer > 5 {
                let _ = write!(out, "({i})");
            } else {
                let _ = write!(out, "{i}");
            }
        }
        Expr::Bool(b) => {
            let _ = write!(out, "{b}");
        }
        Expr::String(s) => {
            let _ = write!(out, "{s:?}");
        }
        Expr::Var(v) => out.push_str(&name(*v)),
        Expr::Time => out.push_str("time"),
        Expr::Unary(op, a) => {
            // Unary minus binds like an additive operator at the start of an expression:
            // `-a * b` is `-(a * b)`, so it needs parentheses beyond the left of `+`/`-`.
            let (sym, p, paren) = match op {
                UnOp::Not => ("not ", 3, outer > 3),
                UnOp::Neg | UnOp::ElemNeg => ("-", 6, outer > 5),
                UnOp::Plus | UnOp::ElemPlus => ("+", 6, outer > 5),
            };
            if paren {
                out.push('(');
            }
            out.push_str(sym);
            write_expr(out, a, name, p);
            if paren {
                out.push(')');
            }
        }
        Expr::Binary(op, a, b) => {
            let p = precedence(*op);
            let paren = outer > p || (outer == p && matches!(op, BinOp::Pow | BinOp::ElemPow));
            if paren {
                out.push('(');
            }
            // Left-associative: the right operand needs parentheses at equal precedence.
            let left_p = if matches!(op, BinOp::Pow | BinOp::ElemPow) || p == 4 {
                p + 1
            } else {
                p
            };
            write_expr(out, a, name, left_p);
            let _ = write!(out, " {} ", op.symbol());
            write_expr(out, b, name, p + 1);
            if paren {
                out.push(')');
            }
        }
        Expr::If(branches, other) => {
            if outer > 0 {
                out.push('(');
            }
            for (i, (c, v)) in branches.iter().enumerate() {
                out.push_str(if i == 0 { "if " } else { " elseif " });
                write_expr(out, c, name, 0);
                out.push_str(" then ");
                write_expr(out, v, name, 0);
            }
            out.push_str(" else ");
            write_expr(out, other, name, 0);
            if outer > 0 {
                out.push(')');
            }
        }
        Expr::Builtin(b, args) => {
            out.push_str(b.name());
            write_args(out, args, name);
        }
        Expr::Call {
            name: f,
            args,
            output,
        } => {
            out.push_str(f);
            write_args(out, args, name);
            if *output > 0 {
                let _ = write!(out, " /* output {} */", output + 1);
            }
        }
    }
}

fn write_args(out: &mut String, args: &[Expr], name: &dyn Fn(VarId) -> String) {
    out.push('(');
    for (i, a) in args.iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        write_expr(out, a, name, 0);
    }
    out.push(')');
}

impl fmt::Display for FlatModel {
    /// Readable Modelica-like text: declarations with dotted names, then equations.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for func in self.functions.values() {
            f.write_str(&func.to_string())?;
        }
        writeln!(f, "class {}", self.name)?;
        for v in &self.variables {
            writeln!(f, "  {};", self.declaration(v))?;
        }
        let sections: [(&str, &Vec<Equation>); 2] = [
            ("initial equation", &self.initial_equations),
            ("equation", &self.equations),
        ];
        for (title, eqs) in sections {
            if eqs.is_empty() {
                continue;
            }
            writeln!(f, "{title}")?;
            for e in eqs {
                f.write_str(&self.equation_text(e, "  "))?;
            }
        }
        for (title, algs) in [
            ("initial algorithm", &self.initial_algorithms),
            ("algorithm", &self.algorithms),
        ] {
            for a in algs {
                writeln!(f, "{title}")?;
                for s in &a.statements {
                    f.write_str(&self.statement_text(s, "  "))?;
                }
            }
        }
        writeln!(f, "end {};", self.name)
    }
}

impl fmt::Display for Function {
    /// The function as Modelica text, its locals named as declared.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Reuse the model printer over the function's own variable table.
        let view = FlatModel {
            variables: self.variables.clone(),
            ..Default::default()
        };
        writeln!(f, "function {}", self.name)?;
        for (i, v) in self.variables.iter().enumerate() {
            let prefix = if self.inputs.contains(&i) {
                "input "
            } else if self.outputs.contains(&i) {
                "output "
            } else {
                "protected "
            };
            let mut decl = v.clone();
            decl.causality = Causality::None;
            decl.protected = false;
            writeln!(f, "  {prefix}{};", view.declaration(&decl))?;
        }
        writeln!(f, "algorithm")?;
        for s in &self.body {
            f.write_str(&view.statement_text(s, "  "))?;
        }
        writeln!(f, "end {};", self.name)
    }
}

impl FlatModel {
    fn declaration(&self, v: &Variable) -> String {
        let mut s = String::new();
        if v.protected {
            s.push_str("protected ");
        }
        let kw = v.variability.keyword();
        if !kw.is_empty() {
            s.push_str(kw);
            s.push(' ');
        }
        if v.flow {
            s.push_str("flow ");
        }
        match v.causality {
            Causality::Input => s.push_str("input "),
            Causality::Output => s.push_str("output "),
            Causality::None => {}
        }
        s.push_str(v.ty.keyword());
        s.push(' ');
        s.push_str(&v.name);
        let mut attrs: Vec<String> = Vec::new();
        if let Some(u) = &v.unit {
            attrs.push(format!("unit = {u:?}"));
        }
        if let Some(u) = &v.display_unit {
            attrs.push(format!("displayUnit = {u:?}"));
        }
        for (n, e) in [
            ("min", &v.min),
            ("max", &v.max),
            ("start", &v.start),
            ("nominal", &v.nominal),
        ] {
            if let Some(e) = e {
                attrs.push(format!("{n} = {}", self.show(e)));
            }
        }
        if let Some(fx) = v.fixed {
            attrs.push(format!("fixed = {fx}"));
        }
        if v.state_select != StateSelect::Default {
            attrs.push(format!(
                "stateSelect = StateSelect.{}",
                v.state_select.name()
            ));
        }
        if !attrs.is_empty() {
            let _ = write!(s, "({})", attrs.join(", "));
        }
        if let Some(b) = &v.binding {
            let _ = write!(s, " = {}", self.show(b));
        }
        if let Some(d) = &v.description {
            let _ = write!(s, " {d:?}");
        }
        s
    }

    /// One equation as text (with a trailing newline).
    pub fn equation_text(&self, e: &Equation, indent: &str) -> String {
        match e {
            Equation::Equal { lhs, rhs, .. } => {
                format!("{indent}{} = {};\n", self.show(lhs), self.show(rhs))
            }
            Equation::Assert {
                condition,
                message,
                warning,
                ..
            } => {
                let level = if *warning {
                    ", AssertionLevel.warning"
                } else {
                    ""
                };
                format!(
                    "{indent}assert({}, {}{level});\n",
                    self.show(condition),
                    self.show(message)
                )
            }
            Equation::When { branches, .. } => {
                let mut s = String::new();
                for (i, (c, acts)) in branches.iter().enumerate() {
                    let kw = if i == 0 { "when" } else { "elsewhen" };
                    let _ = writeln!(s, "{indent}{kw} {} then", self.show(c));
                    for a in acts {
                        let inner = format!("{indent}  ");
                        let line = match a {
                            WhenAction::Assign { var, value, .. } => {
                                format!("{} = {}", self.show(&Expr::Var(*var)), self.show(value))
                            }
                            WhenAction::Reinit { var, value, .. } => format!(
                                "reinit({}, {})",
                                self.show(&Expr::Var(*var)),
                                self.show(value)
                            ),
                            WhenAction::Assert {
                                condition, message, ..
                            } => {
                                format!("assert({}, {})", self.show(condition), self.show(message))
                            }
                            WhenAction::Terminate { message, .. } => {
                                format!("terminate({})", self.show(message))
                            }
                        };
                        let _ = writeln!(s, "{inner}{line};");
                    }
                }
                let _ = writeln!(s, "{indent}end when;");
                s
            }
        }
    }

    fn statement_text(&self, st: &Statement, indent: &str) -> String {
        let inner = format!("{indent}  ");
        let block = |body: &[Statement]| {
            body.iter()
                .map(|s| self.statement_text(s, &inner))
                .collect::<String>()
        };
        match st {
            Statement::Assign { var, value, .. } => format!(
                "{indent}{} := {};\n",
                self.show(&Expr::Var(*var)),
                self.show(value)
            ),
            Statement::Reinit { var, value, .. } => format!(
                "{indent}reinit({}, {});\n",
                self.show(&Expr::Var(*var)),
                self.show(value)
            ),
            Statement::Assert {
                condition, message, ..
            } => format!(
                "{indent}assert({}, {});\n",
                self.show(condition),
                self.show(message)
            ),
            Statement::Terminate { message, .. } => {
                format!("{indent}terminate({});\n", self.show(message))
            }
            Statement::Break => format!("{indent}break;\n"),
            Statement::Return => format!("{indent}return;\n"),
            Statement::While { condition, body } => format!(
                "{indent}while {} loop\n{}{indent}end while;\n",
                self.show(condition),
                block(body)
            ),
            Statement::If {
                branches,
                otherwise,
            } => {
                let mut s = String::new();
                for (i, (c, b)) in branches.iter().enumerate() {
                    let kw = if i == 0 { "if" } else { "elseif" };
                    let _ = write!(s, "{indent}{kw} {} then\n{}", self.show(c), block(b));
                }
                if !otherwise.is_empty() {
                    let _ = write!(s, "{indent}else\n{}", block(otherwise));
                }
                let _ = writeln!(s, "{indent}end if;");
                s
            }
            Statement::When { branches } => {
                let mut s = String::new();
                for (i, (c, b)) in branches.iter().enumerate() {
                    let kw = if i == 0 { "when" } else { "elsewhen" };
                    let _ = write!(s, "{indent}{kw} {} then\n{}", self.show(c), block(b));
                }
                let _ = writeln!(s, "{indent}end when;");
                s
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printer_parenthesises_by_precedence() {
        let m = FlatModel {
            variables: vec![
                Variable::new("a".into(), ScalarType::Real, Span::default()),
                Variable::new("b".into(), ScalarType::Real, Span::default()),
            ],
            ..Default::default()
        };
        let a = || Expr::Var(0);
        let b = || Expr::Var(1);
        let e = Expr::binary(BinOp::Mul, Expr::binary(BinOp::Add, a(), b()), b());
        assert_eq!(m.show(&e), "(a + b) * b");
        let e = Expr::binary(BinOp::Sub, a(), Expr::binary(BinOp::Sub, b(), a()));
        assert_eq!(m.show(&e), "a - (b - a)");
        let e = Expr::binary(BinOp::Sub, Expr::binary(BinOp::Sub, a(), b()), a());
        assert_eq!(m.show(&e), "a - b - a");
        let e = Expr::negate(Expr::binary(BinOp::Pow, a(), Expr::Integer(2)));
        assert_eq!(m.show(&e), "-a ^ 2");
        let e = Expr::binary(BinOp::Pow, Expr::negate(a()), Expr::Integer(2));
        assert_eq!(m.show(&e), "(-a) ^ 2");
        assert_eq!(format_real(1.0), "1.0");
        assert_eq!(format_real(1e-9), "1e-9");
    }
}
