//! The abstract syntax tree of the Modelica subset, as written (no lookup, no evaluation).
//!
//! Every node carries a [`Span`]. The tree mirrors Modelica 3.6 concrete syntax closely
//! enough that a file can be printed back as valid Modelica; the syntax module builds it
//! and the flatten module reads it. Nothing here knows about solvers.

use crate::diagnostics::Span;

/// An identifier with its location.
#[derive(Debug, Clone, PartialEq)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

/// A possibly qualified class or package name: `Modelica.SIunits.Angle`, `.A.B`.
#[derive(Debug, Clone, PartialEq)]
pub struct Name {
    /// A leading dot: look up from the top-level scope only.
    pub global: bool,
    pub parts: Vec<Ident>,
    pub span: Span,
}

impl Name {
    pub fn dotted(&self) -> String {
        let s = self
            .parts
            .iter()
            .map(|p| p.name.as_str())
            .collect::<Vec<_>>()
            .join(".");
        if self.global {
            format!(".{s}")
        } else {
            s
        }
    }
}

/// One file: optional `within` and its class definitions.
#[derive(Debug, Clone, PartialEq)]
pub struct StoredDefinition {
    /// `within A.B;` (`Some` with empty parts for a bare `within;`).
    pub within: Option<Name>,
    pub classes: Vec<ClassDef>,
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ClassKind {
    Class,
    Model,
    Block,
    Connector,
    ExpandableConnector,
    Record,
    OperatorRecord,
    Type,
    Package,
    Function,
    OperatorFunction,
    Operator,
}

impl ClassKind {
    pub fn keyword(self) -> &'static str {
        match self {
            ClassKind::Class => "class",
            ClassKind::Model => "model",
            ClassKind::Block => "block",
            ClassKind::Connector => "connector",
            ClassKind::ExpandableConnector => "expandable connector",
            ClassKind::Record => "record",
            ClassKind::OperatorRecord => "operator record",
            ClassKind::Type => "type",
            ClassKind::Package => "package",
            ClassKind::Function => "function",
            ClassKind::OperatorFunction => "operator function",
            ClassKind::Operator => "operator",
        }
    }
}

/// Prefixes that may stand before a class or element definition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ElementPrefixes {
    pub redeclare: bool,
    pub final_: bool,
    pub inner: bool,
    pub outer: bool,
    pub replaceable: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ClassDef {
    pub name: Ident,
    pub kind: ClassKind,
    pub partial: bool,
    pub encapsulated: bool,
    pub prefixes: ElementPrefixes,
    pub body: ClassBody,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ClassBody {
    /// `model M "doc" ... end M;`
    Long(LongClass),
    /// `type Angle = Real(unit = "rad") "doc";` or `connector C = D;`
    Short(ShortClass),
    /// `type E = enumeration(a, b);`
    Enumeration(Enumeration),
    /// `model M = der(...)` and other forms oleo does not support; kept to report them.
    Unsupported(String),
}

#[derive(Debug, Clone, PartialEq)]
pub struct LongClass {
    pub description: Option<String>,
    /// `model extends Base(...)` (class extension) — parsed, reported as unsupported.
    pub extends_base: Option<(Ident, Option<Vec<Argument>>)>,
    pub sections: Vec<Section>,
    /// The class annotation (`annotation(...);` directly in the class body).
    pub annotation: Option<Annotation>,
    /// The identifier after `end`.
    pub end_name: Ident,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ShortClass {
    pub causality: Causality,
    /// `type Vec3 = Real[3];`
    pub base: TypeSpec,
    pub modification: Option<Vec<Argument>>,
    pub description: Option<String>,
    pub annotation: Option<Annotation>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Enumeration {
    pub literals: Vec<(Ident, Option<String>)>,
    pub description: Option<String>,
    pub annotation: Option<Annotation>,
}

/// A class body is a sequence of sections in source order.
#[derive(Debug, Clone, PartialEq)]
pub enum Section {
    /// Element list; `protected: true` after the `protected` keyword.
    Elements {
        protected: bool,
        elements: Vec<Element>,
    },
    Equations {
        initial: bool,
        equations: Vec<Equation>,
        span: Span,
    },
    Algorithm {
        initial: bool,
        statements: Vec<Statement>,
        span: Span,
    },
    /// `external "C" y = f(u, n);`: the body of a function implemented outside Modelica.
    External(Box<External>),
}

#[derive(Debug, Clone, PartialEq)]
pub enum Element {
    Extends(Extends),
    Import(Import),
    Class(Box<ClassDef>),
    Component(Component),
}

/// An external function clause: its language and the foreign call, if written out.
#[derive(Debug, Clone, PartialEq)]
pub struct External {
    /// `"C"`, `"builtin"`, `"FORTRAN 77"` (`None`: C, the default).
    pub language: Option<String>,
    /// The foreign function's name (`None`: the Modelica function's own name).
    pub function: Option<Ident>,
    /// The variable the foreign function's result is stored in (`y` in `y = f(u)`).
    pub output: Option<ComponentRef>,
    pub args: Vec<Expr>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Extends {
    pub base: Name,
    pub modification: Option<Vec<Argument>>,
    pub annotation: Option<Annotation>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ImportKind {
    /// `import A.B.C;` (binds `C`)
    Qualified(Name),
    /// `import D = A.B.C;`
    Renaming(Ident, Name),
    /// `import A.B.*;`
    Unqualified(Name),
    /// `import A.B.{C, D};`
    Multiple(Name, Vec<Ident>),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Import {
    pub kind: ImportKind,
    pub description: Option<String>,
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum Variability {
    #[default]
    Continuous,
    Discrete,
    Parameter,
    Constant,
}

impl Variability {
    pub fn keyword(self) -> &'static str {
        match self {
            Variability::Continuous => "",
            Variability::Discrete => "discrete",
            Variability::Parameter => "parameter",
            Variability::Constant => "constant",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum Causality {
    #[default]
    None,
    Input,
    Output,
}

/// Type prefixes of a component clause.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TypePrefixes {
    pub flow: bool,
    pub stream: bool,
    pub variability: Variability,
    pub causality: Causality,
}

/// A type name with optional array dimensions: `Real[3]`, `Modelica.Units.SI.Angle`.
#[derive(Debug, Clone, PartialEq)]
pub struct TypeSpec {
    pub name: Name,
    pub dims: Vec<Subscript>,
    pub span: Span,
}

/// One declared component (a clause `Real a, b;` yields two, sharing prefixes and type).
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    pub prefixes: ElementPrefixes,
    pub type_prefixes: TypePrefixes,
    pub type_spec: TypeSpec,
    pub name: Ident,
    /// Dimensions written after the name: `Real x[3]`.
    pub dims: Vec<Subscript>,
    pub modification: Option<Modification>,
    /// Conditional component: `... if cond`.
    pub condition: Option<Expr>,
    pub description: Option<String>,
    pub annotation: Option<Annotation>,
    /// `replaceable ... constrainedby T(mods)`: the constraining type and its modifiers.
    pub constrainedby: Option<Box<Constraining>>,
    pub span: Span,
}

/// The constraining clause of a replaceable element.
#[derive(Debug, Clone, PartialEq)]
pub struct Constraining {
    pub name: Name,
    pub modification: Option<Vec<Argument>>,
}

/// `(args) = binding` or `= binding` or `:= binding`.
#[derive(Debug, Clone, PartialEq)]
pub struct Modification {
    pub arguments: Option<Vec<Argument>>,
    pub binding: Option<Expr>,
    pub span: Span,
}

/// An argument of a class modification.
#[derive(Debug, Clone, PartialEq)]
pub enum Argument {
    /// `each final a.b(...) = e "doc"`
    Modify {
        each: bool,
        final_: bool,
        name: Name,
        modification: Option<Modification>,
        description: Option<String>,
        span: Span,
    },
    /// `redeclare [each] [final] <component or short class>` and `replaceable ...` in a
    /// modification: the element replaces the one of that name (spec 7.3).
    Redeclare {
        each: bool,
        final_: bool,
        /// An [`Element::Component`] or an [`Element::Class`] (a short class definition).
        element: Box<Element>,
        span: Span,
    },
}

impl Argument {
    pub fn span(&self) -> Span {
        match self {
            Argument::Modify { span, .. } | Argument::Redeclare { span, .. } => *span,
        }
    }
}

/// `annotation(...)`: kept as the class-modification data it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Annotation {
    pub arguments: Vec<Argument>,
    pub span: Span,
}

/// An array subscript: `:` or an expression.
#[derive(Debug, Clone, PartialEq)]
pub enum Subscript {
    Colon(Span),
    Expr(Expr),
}

/// One part of a component reference: `a[1, 2]`.
#[derive(Debug, Clone, PartialEq)]
pub struct RefPart {
    pub ident: Ident,
    pub subscripts: Vec<Subscript>,
}

/// `a.b[2].c`, possibly global (`.a.b`).
#[derive(Debug, Clone, PartialEq)]
pub struct ComponentRef {
    pub global: bool,
    pub parts: Vec<RefPart>,
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    ElemAdd,
    ElemSub,
    ElemMul,
    ElemDiv,
    ElemPow,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
    And,
    Or,
}

impl BinOp {
    pub fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Pow => "^",
            BinOp::ElemAdd => ".+",
            BinOp::ElemSub => ".-",
            BinOp::ElemMul => ".*",
            BinOp::ElemDiv => "./",
            BinOp::ElemPow => ".^",
            BinOp::Eq => "==",
            BinOp::Ne => "<>",
            BinOp::Lt => "<",
            BinOp::Le => "<=",
            BinOp::Gt => ">",
            BinOp::Ge => ">=",
            BinOp::And => "and",
            BinOp::Or => "or",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UnOp {
    Neg,
    Plus,
    Not,
    ElemNeg,
    ElemPlus,
}

/// A named argument `name = value` in a call.
#[derive(Debug, Clone, PartialEq)]
pub struct NamedArg {
    pub name: Ident,
    pub value: Expr,
}

/// A `for` iterator: `i in 1:n` (range may be omitted in Modelica; oleo requires it).
#[derive(Debug, Clone, PartialEq)]
pub struct ForIndex {
    pub name: Ident,
    pub range: Option<Expr>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct FunctionArgs {
    pub positional: Vec<Expr>,
    pub named: Vec<NamedArg>,
    /// Reduction / comprehension: `sum(x[i] for i in 1:n)` — the single positional
    /// argument is the body.
    pub iterators: Vec<ForIndex>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    Real(f64),
    Integer(i64),
    Bool(bool),
    String(String),
    Ref(ComponentRef),
    /// `f(args)`; `der`, `pre`, `sin`, user functions alike (the name is a component
    /// reference without subscripts, e.g. `Modelica.Math.sin`).
    Call {
        func: ComponentRef,
        args: FunctionArgs,
    },
    Binary {
        op: BinOp,
        lhs: Box<Expr>,
        rhs: Box<Expr>,
    },
    Unary {
        op: UnOp,
        operand: Box<Expr>,
    },
    /// `if c1 then e1 elseif c2 then e2 else e3`
    If {
        branches: Vec<(Expr, Expr)>,
        otherwise: Box<Expr>,
    },
    /// `start:stop` or `start:step:stop`
    Range {
        start: Box<Expr>,
        step: Option<Box<Expr>>,
        stop: Box<Expr>,
    },
    /// `{a, b, c}` (also `{e for i in r}` via `ArrayComprehension`)
    Array(Vec<Expr>),
    ArrayComprehension {
        body: Box<Expr>,
        iterators: Vec<ForIndex>,
    },
    /// `[a, b; c, d]`: rows of columns
    Matrix(Vec<Vec<Expr>>),
    /// `end` inside a subscript
    End,
    /// `(a, b)` output list or parenthesised expression list; `None` for omitted slots.
    Tuple(Vec<Option<Expr>>),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Equation {
    pub kind: EquationKind,
    pub description: Option<String>,
    pub annotation: Option<Annotation>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum EquationKind {
    /// `lhs = rhs`
    Simple { lhs: Expr, rhs: Expr },
    /// `connect(a, b)`
    Connect { a: ComponentRef, b: ComponentRef },
    /// `if ... then ... elseif ... else ... end if`
    If {
        branches: Vec<(Expr, Vec<Equation>)>,
        otherwise: Vec<Equation>,
    },
    /// `for i in 1:n loop ... end for`
    For {
        indices: Vec<ForIndex>,
        body: Vec<Equation>,
    },
    /// `when c then ... elsewhen c2 then ... end when`
    When {
        branches: Vec<(Expr, Vec<Equation>)>,
    },
    /// A call used as an equation: `assert(...)`, `reinit(...)`, `terminate(...)`.
    Call {
        func: ComponentRef,
        args: FunctionArgs,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Statement {
    pub kind: StatementKind,
    pub description: Option<String>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum StatementKind {
    /// `target := value` (target is a reference or an output tuple)
    Assign {
        target: Expr,
        value: Expr,
    },
    /// `f(args);` (assert, reinit, terminate or a function with no outputs)
    Call {
        func: ComponentRef,
        args: FunctionArgs,
    },
    If {
        branches: Vec<(Expr, Vec<Statement>)>,
        otherwise: Vec<Statement>,
    },
    For {
        indices: Vec<ForIndex>,
        body: Vec<Statement>,
    },
    While {
        condition: Expr,
        body: Vec<Statement>,
    },
    When {
        branches: Vec<(Expr, Vec<Statement>)>,
    },
    Break,
    Return,
}

impl ClassDef {
    /// The class's description string, if any.
    pub fn description(&self) -> Option<&str> {
        match &self.body {
            ClassBody::Long(l) => l.description.as_deref(),
            ClassBody::Short(s) => s.description.as_deref(),
            ClassBody::Enumeration(e) => e.description.as_deref(),
            ClassBody::Unsupported(_) => None,
        }
    }

    /// The class annotation, if any.
    pub fn annotation(&self) -> Option<&Annotation> {
        match &self.body {
            ClassBody::Long(l) => l.annotation.as_ref(),
            ClassBody::Short(s) => s.annotation.as_ref(),
            ClassBody::Enumeration(e) => e.annotation.as_ref(),
            ClassBody::Unsupported(_) => None,
        }
    }

    /// All elements of a long class, with their visibility.
    pub fn elements(&self) -> impl Iterator<Item = (bool, &Element)> {
        let sections: &[Section] = match &self.body {
            ClassBody::Long(l) => &l.sections,
            _ => &[],
        };
        sections.iter().flat_map(|s| match s {
            Section::Elements {
                protected,
                elements,
            } => elements.iter().map(|e| (*protected, e)).collect::<Vec<_>>(),
            _ => Vec::new(),
        })
    }

    /// Nested class definitions (direct children only).
    pub fn nested_classes(&self) -> impl Iterator<Item = &ClassDef> {
        self.elements().filter_map(|(_, e)| match e {
            Element::Class(c) => Some(c.as_ref()),
            _ => None,
        })
    }
}

impl Expr {
    /// Takes the kind out of an expression. `Expr` implements `Drop`, so its fields cannot
    /// be moved out by pattern matching; match on `e.into_kind()` (or on `&e.kind`) instead.
    pub fn into_kind(mut self) -> ExprKind {
        std::mem::replace(&mut self.kind, ExprKind::End)
    }
}

/// Dropping an expression tree iteratively: a chain such as `1 + 1 + ... + 1` with 100 000
/// terms is a left-deep tree that the compiler's recursive drop glue would overflow the
/// stack on. Children are moved to an explicit stack before the node itself is dropped.
impl Drop for Expr {
    fn drop(&mut self) {
        if !has_children(&self.kind) {
            return;
        }
        let mut pending = Vec::new();
        detach_children(&mut self.kind, &mut pending);
        while let Some(mut e) = pending.pop() {
            detach_children(&mut e.kind, &mut pending);
        }
    }
}

/// Cheap test so that leaves (the common case) skip the explicit stack.
fn has_children(kind: &ExprKind) -> bool {
    match kind {
        ExprKind::Real(_)
        | ExprKind::Integer(_)
        | ExprKind::Bool(_)
        | ExprKind::String(_)
        | ExprKind::End => false,
        ExprKind::Ref(r) => r.parts.iter().any(|p| !p.subscripts.is_empty()),
        _ => true,
    }
}

/// Moves every direct child expression of `kind` into `out`, leaving `kind` a leaf.
fn detach_children(kind: &mut ExprKind, out: &mut Vec<Expr>) {
    if !has_children(kind) {
        return;
    }
    fn subscripts(r: ComponentRef, out: &mut Vec<Expr>) {
        for part in r.parts {
            for s in part.subscripts {
                if let Subscript::Expr(e) = s {
                    out.push(e);
                }
            }
        }
    }
    fn iterators(its: Vec<ForIndex>, out: &mut Vec<Expr>) {
        out.extend(its.into_iter().filter_map(|i| i.range));
    }
    match std::mem::replace(kind, ExprKind::End) {
        ExprKind::Ref(r) => subscripts(r, out),
        ExprKind::Call { func, args } => {
            subscripts(func, out);
            out.extend(args.positional);
            out.extend(args.named.into_iter().map(|n| n.value));
            iterators(args.iterators, out);
        }
        ExprKind::Binary { lhs, rhs, .. } => {
            out.push(*lhs);
            out.push(*rhs);
        }
        ExprKind::Unary { operand, .. } => out.push(*operand),
        ExprKind::If {
            branches,
            otherwise,
        } => {
            for (c, v) in branches {
                out.push(c);
                out.push(v);
            }
            out.push(*otherwise);
        }
        ExprKind::Range { start, step, stop } => {
            out.push(*start);
            out.extend(step.map(|s| *s));
            out.push(*stop);
        }
        ExprKind::Array(v) => out.extend(v),
        ExprKind::ArrayComprehension {
            body,
            iterators: its,
        } => {
            out.push(*body);
            iterators(its, out);
        }
        ExprKind::Matrix(rows) => out.extend(rows.into_iter().flatten()),
        ExprKind::Tuple(v) => out.extend(v.into_iter().flatten()),
        leaf => *kind = leaf,
    }
}
