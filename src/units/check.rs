//! Unit inference and checking over a flat model (see `docs/units.md`).
//!
//! Every equation, binding, `when` assignment, algorithm statement and non-literal
//! `start`/`min`/`max`/`nominal` is a *site*. Evaluating a site's expressions gives each
//! sub-expression a [`Term`]: a known unit, the unit-free `Empty` of a literal (it takes
//! the unit of whatever it is added to and counts as 1 in a product, as the Modelica unit
//! checking proposal and OpenModelica do), `Undef` where nothing is known, or, while
//! inferring, a known unit times powers of not-yet-known variables.
//!
//! Inference is a worklist: a site that equates a known unit with a term holding one
//! unknown variable solves that variable; the sites that mention it are then evaluated
//! again. Each site runs once plus once per variable solved in it (with a budget that keeps
//! the pass linear), then a last pass checks every site and reports its first problem.

use std::collections::HashMap;

use smallvec::SmallVec;

use crate::diagnostics::{Code, Diagnostic, Span};
use crate::flat::{
    BinOp, Builtin, Equation, Expr, FlatModel, ScalarType, Statement, UnOp, VarId, Variability,
    WhenAction,
};

use super::parse::{parse_unit, UnitError};
use super::unit::{Ratio, Unit, S};

/// What `--units` asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum UnitCheck {
    /// No check.
    Off,
    /// Problems are warnings (W401-W403).
    #[default]
    Warn,
    /// Problems are errors (E401-E403).
    Strict,
}

/// Check the units of a flat model; the diagnostics carry W or E codes by `mode` (none
/// for [`UnitCheck::Off`]). Each equation (source span) is reported at most once.
pub fn check_units(flat: &FlatModel, mode: UnitCheck) -> Vec<Diagnostic> {
    if mode == UnitCheck::Off {
        return Vec::new();
    }
    let mut c = Checker::new(flat, mode);
    let sites = c.sites();
    c.infer(&sites);
    c.infer = false;
    for s in &sites {
        c.site(s);
    }
    c.finish()
}

/// What is known of a variable's unit.
#[derive(Debug, Clone, Copy)]
enum VarUnit {
    Declared(Unit),
    /// Inferred at the site with this span.
    Inferred(Unit, Span),
    /// A Real without a (valid) unit: to be inferred.
    Unknown,
    /// Boolean, Integer, String, or a constant without a unit: unit-free like a literal.
    Free,
}

/// The unit of an expression.
#[derive(Debug, Clone, PartialEq)]
enum Term {
    /// A literal (or a unit-free variable): meets any unit.
    Empty,
    /// Unknown: meets any unit.
    Undef,
    Known(Unit),
    /// `unit * prod(var^exp)` over variables whose unit is still unknown (inference only).
    Partial(Unit, Vec<(VarId, Ratio)>),
}

/// Where a problem is and what kind: decides the wording.
#[derive(Debug, Clone, Copy)]
enum Kind<'a> {
    Equation,
    Assign,
    Binding,
    Attribute(&'static str),
    Sum,
    Comparison,
    Branches,
    SameArgs(&'static str),
    Dimensionless(&'static str),
    Input { function: &'a str, input: &'a str },
    Time(&'static str),
}

/// The first problem found at the current site.
struct Problem {
    code: Code,
    message: String,
    help: String,
    vars: Vec<VarId>,
}

/// A place that equates units, for the worklist and the report.
enum Site<'a> {
    Equation(&'a Equation),
    Algorithm(&'a [Statement], Span),
    Binding(VarId, &'a Expr, Span),
    Attribute(VarId, &'a Expr, &'static str, Span),
}

struct Checker<'a> {
    flat: &'a FlatModel,
    mode: UnitCheck,
    vars: Vec<VarUnit>,
    /// Parsed unit strings: a model has few distinct ones, so a short list compared by
    /// text beats hashing each variable's string.
    parsed: Vec<(&'a str, Result<Option<Unit>, UnitError>)>,
    infer: bool,
    /// Variables solved during the current evaluation (inference).
    solved: Vec<VarId>,
    problem: Option<Problem>,
    /// The span of the site being evaluated (where an inferred unit came from).
    here: Span,
    out: Vec<Diagnostic>,
    /// Index in `out` of the report for a span and code, and how many more instances.
    seen: HashMap<(Span, Code), (usize, usize)>,
}

fn code(mode: UnitCheck, warn: Code, err: Code) -> Code {
    if mode == UnitCheck::Strict {
        err
    } else {
        warn
    }
}

/// Text of an expression for a message, cut to a readable length.
fn short(text: String) -> String {
    const MAX: usize = 60;
    if text.chars().count() <= MAX {
        text
    } else {
        let cut: String = text.chars().take(MAX - 3).collect();
        format!("{cut}...")
    }
}

/// Is this a plain literal (nothing to check)?
fn is_literal(e: &Expr) -> bool {
    match e {
        Expr::Real(_) | Expr::Integer(_) | Expr::Bool(_) | Expr::String(_) => true,
        Expr::Unary(_, a) => is_literal(a),
        _ => false,
    }
}

/// Operands of a chain of `+`/`-` (any nesting), left to right, without recursion (a
/// sum of 1e5 terms is a chain 1e5 deep); short chains stay off the heap.
fn sum_terms(e: &Expr) -> SmallVec<[&Expr; 4]> {
    let mut out = SmallVec::new();
    let mut stack: SmallVec<[&Expr; 8]> = smallvec::smallvec![e];
    while let Some(x) = stack.pop() {
        match x {
            Expr::Binary(BinOp::Add | BinOp::Sub | BinOp::ElemAdd | BinOp::ElemSub, a, b) => {
                stack.push(b);
                stack.push(a);
            }
            _ => out.push(x),
        }
    }
    out
}

/// Factors of a chain of `*`/`/`, left to right, each with `true` if it divides.
fn product_factors(e: &Expr) -> SmallVec<[(&Expr, bool); 4]> {
    let mut out = SmallVec::new();
    let mut stack: SmallVec<[(&Expr, bool); 8]> = smallvec::smallvec![(e, false)];
    while let Some((x, inv)) = stack.pop() {
        match x {
            Expr::Binary(BinOp::Mul | BinOp::ElemMul, a, b) => {
                stack.push((b, inv));
                stack.push((a, inv));
            }
            Expr::Binary(BinOp::Div | BinOp::ElemDiv, a, b) => {
                stack.push((b, !inv));
                stack.push((a, inv));
            }
            _ => out.push((x, inv)),
        }
    }
    out
}

/// Multiply two terms (`Empty` is 1; `Undef` absorbs).
fn times(a: Term, b: Term) -> Term {
    match (a, b) {
        (Term::Empty, x) | (x, Term::Empty) => x,
        (Term::Undef, _) | (_, Term::Undef) => Term::Undef,
        (Term::Known(u), Term::Known(w)) => u.mul(&w).map_or(Term::Undef, Term::Known),
        (Term::Known(u), Term::Partial(k, vs)) | (Term::Partial(k, vs), Term::Known(u)) => {
            u.mul(&k).map_or(Term::Undef, |k| Term::Partial(k, vs))
        }
        (Term::Partial(k1, mut v1), Term::Partial(k2, v2)) => {
            let Some(k) = k1.mul(&k2) else {
                return Term::Undef;
            };
            for (v, e) in v2 {
                match v1.iter_mut().find(|(w, _)| *w == v) {
                    Some((_, f)) => match f.checked_add(e) {
                        Some(s) => *f = s,
                        None => return Term::Undef,
                    },
                    None => v1.push((v, e)),
                }
            }
            v1.retain(|(_, e)| !e.is_zero());
            if v1.is_empty() {
                Term::Known(k)
            } else {
                Term::Partial(k, v1)
            }
        }
    }
}

/// A term to a rational power.
fn power(t: Term, p: Ratio) -> Term {
    match t {
        Term::Known(u) => u.powr(p).map_or(Term::Undef, Term::Known),
        Term::Partial(k, vs) => {
            let Some(k) = k.powr(p) else {
                return Term::Undef;
            };
            let vs: Option<Vec<(VarId, Ratio)>> = vs
                .into_iter()
                .map(|(v, e)| Some((v, e.checked_mul(p)?)))
                .collect();
            vs.map_or(Term::Undef, |vs| Term::Partial(k, vs))
        }
        other => other,
    }
}

/// The value of an exponent built from literals and constants, as a small fraction.
fn constant_ratio(flat: &FlatModel, e: &Expr) -> Option<Ratio> {
    fn value(flat: &FlatModel, e: &Expr, depth: usize) -> Option<f64> {
        if depth > 20 {
            return None;
        }
        Some(match e {
            Expr::Integer(i) => *i as f64,
            Expr::Real(x) => *x,
            Expr::Unary(UnOp::Neg | UnOp::ElemNeg, a) => -value(flat, a, depth + 1)?,
            Expr::Unary(UnOp::Plus | UnOp::ElemPlus, a) => value(flat, a, depth + 1)?,
            Expr::Binary(op, a, b) => {
                let (a, b) = (value(flat, a, depth + 1)?, value(flat, b, depth + 1)?);
                match op {
                    BinOp::Add => a + b,
                    BinOp::Sub => a - b,
                    BinOp::Mul => a * b,
                    BinOp::Div => a / b,
                    _ => return None,
                }
            }
            Expr::Var(v) => {
                let var = flat.variables.get(*v)?;
                if var.variability != Variability::Constant {
                    return None;
                }
                var.value.as_ref()?.as_f64()?
            }
            _ => return None,
        })
    }
    Ratio::from_f64(value(flat, e, 0)?)
}

impl<'a> Checker<'a> {
    fn new(flat: &'a FlatModel, mode: UnitCheck) -> Checker<'a> {
        let mut c = Checker {
            flat,
            mode,
            vars: Vec::with_capacity(flat.variables.len()),
            parsed: Vec::new(),
            infer: true,
            solved: Vec::new(),
            problem: None,
            here: Span::default(),
            out: Vec::new(),
            seen: HashMap::new(),
        };
        for f in flat.functions.values() {
            for v in &f.variables {
                c.declared(v);
            }
        }
        for v in &flat.variables {
            let declared = c.declared(v);
            c.vars.push(match (v.ty, declared) {
                (ScalarType::Real, Some(u)) => VarUnit::Declared(u),
                (ScalarType::Real, None) if v.variability != Variability::Constant => {
                    VarUnit::Unknown
                }
                _ => VarUnit::Free,
            });
        }
        c
    }

    /// Parse a unit string once per model.
    fn parse(&mut self, text: &'a str) -> Result<Option<Unit>, UnitError> {
        if let Some((_, r)) = self.parsed.iter().rev().find(|(t, _)| *t == text) {
            return r.clone();
        }
        let r = parse_unit(text);
        if self.parsed.len() < 256 {
            self.parsed.push((text, r.clone()));
        }
        r
    }

    /// A variable's declared unit; a bad `unit` or `displayUnit` string is reported (W402)
    /// at the modifier that set it.
    fn declared(&mut self, v: &'a crate::flat::Variable) -> Option<Unit> {
        let text = v.unit.as_deref().filter(|u| !u.is_empty());
        let unit = match text.map(|t| (t, self.parse(t))) {
            Some((_, Ok(u))) => u,
            Some((t, Err(e))) => {
                let span = v.spans.unit.unwrap_or(v.span);
                self.bad_string("unit", t, &v.name, &e, span);
                None
            }
            None => None,
        };
        if let Some(d) = v.display_unit.as_deref().filter(|u| !u.is_empty()) {
            let span = v.spans.display_unit.unwrap_or(v.span);
            match self.parse(d) {
                Err(e) => self.bad_string("displayUnit", d, &v.name, &e, span),
                Ok(Some(du)) => {
                    if let (Some(u), Some(t)) = (unit, text) {
                        if !u.same_dimension(&du) {
                            let c = code(self.mode, Code::UnitSyntaxWarning, Code::UnitSyntax);
                            let d = Diagnostic::new(
                                c,
                                format!(
                                    "displayUnit `{d}` of `{}` cannot show its unit `{t}`: \
                                     {d} is {du}, {t} is {u}",
                                    v.name
                                ),
                            )
                            .at(span)
                            .label("a display unit of another dimension")
                            .with_help(format!(
                                "give a displayUnit of the same dimension as `{t}`, or none"
                            ));
                            self.report(span, d);
                        }
                    }
                }
                Ok(None) => {}
            }
        }
        unit
    }

    fn bad_string(&mut self, attr: &str, text: &str, var: &str, e: &UnitError, span: Span) {
        let c = code(self.mode, Code::UnitSyntaxWarning, Code::UnitSyntax);
        let d = Diagnostic::new(
            c,
            format!(
                "{attr} = \"{text}\" of `{var}` is not a Modelica unit expression: {} \
                 (at character {})",
                e.message,
                e.at + 1
            ),
        )
        .at(span)
        .label(format!("not a unit: \"{text}\""))
        .with_help(e.help.clone())
        .note(format!(
            "until it is corrected the {attr} is ignored (a unit is then inferred from the equations)"
        ));
        self.report(span, d);
    }

    /// Keep the first report per span and code; count the rest (component arrays repeat
    /// one equation many times).
    fn report(&mut self, span: Span, d: Diagnostic) {
        match self.seen.get_mut(&(span, d.code)) {
            Some((_, more)) => *more += 1,
            None => {
                self.seen.insert((span, d.code), (self.out.len(), 0));
                self.out.push(d);
            }
        }
    }

    fn finish(mut self) -> Vec<Diagnostic> {
        for (i, more) in self.seen.values() {
            if *more > 0 {
                let d = &mut self.out[*i];
                d.notes.push(format!(
                    "{more} more instance(s) of this declaration or equation have the same kind of problem"
                ));
            }
        }
        self.out
    }

    /// The sites of the model in a fixed order: bindings and attributes, equations, initial
    /// equations, algorithms.
    fn sites(&self) -> Vec<Site<'a>> {
        let flat = self.flat;
        let mut sites = Vec::with_capacity(flat.equations.len() + flat.initial_equations.len());
        for (i, v) in flat.variables.iter().enumerate() {
            if let Some(b) = &v.binding {
                if !is_literal(b) {
                    sites.push(Site::Binding(i, b, v.spans.binding.unwrap_or(v.span)));
                }
            }
            let attrs = [
                ("start", &v.start, v.spans.start),
                ("min", &v.min, v.spans.min),
                ("max", &v.max, v.spans.max),
                ("nominal", &v.nominal, v.spans.nominal),
            ];
            for (name, e, span) in attrs {
                if let Some(e) = e.as_ref().filter(|e| !is_literal(e)) {
                    sites.push(Site::Attribute(i, e, name, span.unwrap_or(v.span)));
                }
            }
        }
        sites.extend(flat.equations.iter().map(Site::Equation));
        sites.extend(flat.initial_equations.iter().map(Site::Equation));
        for a in flat.algorithms.iter().chain(&flat.initial_algorithms) {
            sites.push(Site::Algorithm(&a.statements, a.origin.span));
        }
        sites
    }

    /// Solve what can be solved, site by site, until nothing changes (or the budget, a
    /// few evaluations per site, is spent).
    fn infer(&mut self, sites: &[Site<'a>]) {
        let unknown: Vec<bool> = self
            .vars
            .iter()
            .map(|v| matches!(v, VarUnit::Unknown))
            .collect();
        if !unknown.contains(&true) {
            return;
        }
        // Sites of each unknown variable, as offsets into one array (CSR).
        let mut start = vec![0u32; self.vars.len() + 1];
        let mut mentions: Vec<Vec<VarId>> = Vec::with_capacity(sites.len());
        for s in sites {
            let mut vs = Vec::new();
            site_vars(s, &mut |v| {
                if unknown.get(v).copied().unwrap_or(false) {
                    vs.push(v);
                }
            });
            vs.sort_unstable();
            vs.dedup();
            for v in &vs {
                start[*v + 1] += 1;
            }
            mentions.push(vs);
        }
        for i in 0..self.vars.len() {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut of_var = vec![0u32; start[self.vars.len()] as usize];
        for (s, vs) in mentions.iter().enumerate() {
            for v in vs {
                of_var[fill[*v] as usize] = s as u32;
                fill[*v] += 1;
            }
        }
        let mut queued: Vec<bool> = mentions.iter().map(|m| !m.is_empty()).collect();
        let mut queue: std::collections::VecDeque<usize> =
            (0..sites.len()).filter(|s| queued[*s]).collect();
        let mut budget = 4 * sites.len() + 1000;
        while let Some(s) = queue.pop_front() {
            if budget == 0 {
                break;
            }
            budget -= 1;
            queued[s] = false;
            self.solved.clear();
            self.site(&sites[s]);
            for v in std::mem::take(&mut self.solved) {
                for &t in &of_var[start[v] as usize..start[v + 1] as usize] {
                    if !queued[t as usize] {
                        queued[t as usize] = true;
                        queue.push_back(t as usize);
                    }
                }
            }
        }
    }

    /// Evaluate one site; in the check pass, report its first problem at its span.
    fn site(&mut self, s: &Site<'a>) {
        self.here = match s {
            Site::Equation(eq) => eq.origin().span,
            Site::Algorithm(_, span)
            | Site::Binding(_, _, span)
            | Site::Attribute(_, _, _, span) => *span,
        };
        match s {
            Site::Equation(eq) => self.equation(eq),
            Site::Algorithm(body, span) => self.statements(body, *span),
            Site::Binding(v, e, span) => {
                let t = self.eval(e);
                self.assign(*v, t, e, Kind::Binding);
                self.flush(*span);
            }
            Site::Attribute(v, e, name, span) => {
                let t = self.eval(e);
                self.assign(*v, t, e, Kind::Attribute(name));
                self.flush(*span);
            }
        }
    }

    fn equation(&mut self, eq: &'a Equation) {
        match eq {
            Equation::Equal { lhs, rhs, origin } => {
                let (a, b) = (self.eval(lhs), self.eval(rhs));
                self.unify(a, lhs, b, rhs, Kind::Equation);
                self.flush(origin.span);
            }
            Equation::When { branches, origin } => {
                for (cond, actions) in branches {
                    self.eval(cond);
                    self.flush(origin.span);
                    for a in actions {
                        match a {
                            WhenAction::Assign { var, value, origin }
                            | WhenAction::Reinit { var, value, origin } => {
                                let t = self.eval(value);
                                self.assign(*var, t, value, Kind::Assign);
                                self.flush(origin.span);
                            }
                            WhenAction::Assert {
                                condition, origin, ..
                            } => {
                                self.eval(condition);
                                self.flush(origin.span);
                            }
                            WhenAction::Terminate { .. } => {}
                        }
                    }
                }
            }
            Equation::Assert {
                condition, origin, ..
            } => {
                self.eval(condition);
                self.flush(origin.span);
            }
        }
    }

    fn statements(&mut self, body: &'a [Statement], span: Span) {
        for st in body {
            match st {
                Statement::Assign { var, value, origin }
                | Statement::Reinit { var, value, origin } => {
                    let t = self.eval(value);
                    self.assign(*var, t, value, Kind::Assign);
                    self.flush(origin.span);
                }
                Statement::Assert {
                    condition, origin, ..
                } => {
                    self.eval(condition);
                    self.flush(origin.span);
                }
                Statement::If {
                    branches,
                    otherwise,
                } => {
                    for (c, b) in branches {
                        self.eval(c);
                        self.flush(span);
                        self.statements(b, span);
                    }
                    self.statements(otherwise, span);
                }
                Statement::While { condition, body } => {
                    self.eval(condition);
                    self.flush(span);
                    self.statements(body, span);
                }
                Statement::When { branches } => {
                    for (c, b) in branches {
                        self.eval(c);
                        self.flush(span);
                        self.statements(b, span);
                    }
                }
                Statement::Terminate { .. } | Statement::Break | Statement::Return => {}
            }
        }
    }

    /// `var = value` (a binding, an assignment): the value must have the variable's unit.
    fn assign(&mut self, var: VarId, t: Term, value: &Expr, kind: Kind<'a>) {
        let v = Expr::Var(var);
        let vt = self.var(var);
        self.unify(vt, &v, t, value, kind);
    }

    /// Turn the pending problem into a diagnostic at `span`.
    fn flush(&mut self, span: Span) {
        let Some(p) = self.problem.take() else {
            return;
        };
        let label = if matches!(p.code, Code::UnitOffset | Code::UnitOffsetWarning) {
            "an offset unit in arithmetic"
        } else {
            "units do not match here"
        };
        let mut d = Diagnostic::new(p.code, p.message)
            .at(span)
            .label(label)
            .with_help(p.help);
        let mut shown = 0;
        for v in p.vars {
            if let VarUnit::Inferred(u, from) = self.vars[v] {
                if from != span && shown < 3 {
                    shown += 1;
                    d = d.also(
                        from,
                        format!(
                            "`{}` has no declared unit; its unit {u} was inferred here",
                            self.flat.variables[v].name
                        ),
                    );
                }
            }
        }
        self.report(span, d);
    }

    fn var(&self, v: VarId) -> Term {
        match self.vars.get(v) {
            Some(VarUnit::Declared(u) | VarUnit::Inferred(u, _)) => Term::Known(*u),
            Some(VarUnit::Unknown) if self.infer => Term::Partial(Unit::ONE, vec![(v, Ratio::ONE)]),
            Some(VarUnit::Unknown) | None => Term::Undef,
            Some(VarUnit::Free) => Term::Empty,
        }
    }

    /// How a unit reads in a message: a variable's declared text, else the canonical one.
    fn unit_text(&self, e: &Expr, u: &Unit) -> String {
        let mut e = e;
        while let Expr::Unary(UnOp::Neg | UnOp::Plus | UnOp::ElemNeg | UnOp::ElemPlus, a) = e {
            e = a;
        }
        if let Expr::Var(v) = e {
            let var = &self.flat.variables[*v];
            match self.vars.get(*v) {
                Some(VarUnit::Declared(_)) => {
                    if let Some(t) = &var.unit {
                        return format!("\"{t}\"");
                    }
                }
                Some(VarUnit::Inferred(..)) => return format!("\"{u}\" (inferred)"),
                _ => {}
            }
        }
        format!("\"{u}\"")
    }

    fn record(&mut self, code: Code, message: String, help: String, exprs: &[&Expr]) {
        if self.infer || self.problem.is_some() {
            return;
        }
        let mut vars = Vec::new();
        for e in exprs {
            e.visit_vars(&mut |v, _| {
                if !vars.contains(&v) {
                    vars.push(v)
                }
            });
        }
        self.problem = Some(Problem {
            code,
            message,
            help,
            vars,
        });
    }

    /// Report that `a` (in `ua`) and `b` (in `ub`) should have had one unit.
    fn mismatch(&mut self, kind: Kind<'a>, a: &Expr, ua: &Unit, b: &Expr, ub: &Unit) {
        if self.infer || self.problem.is_some() {
            return;
        }
        let offset_only = ua.same_dimension(ub)
            && (ua.scale - ub.scale).abs() <= 1e-9 * ua.scale.abs()
            && (ua.has_offset() || ub.has_offset());
        let (sa, sb) = (short(self.flat.show(a)), short(self.flat.show(b)));
        let (ta, tb) = (self.unit_text(a, ua), self.unit_text(b, ub));
        let both = format!("`{sa}` is in {ta}, `{sb}` in {tb}");
        let message = match kind {
            Kind::Equation => format!("the two sides of an equation have different units: {both}"),
            Kind::Assign => format!("a value of another unit is assigned: {both}"),
            Kind::Binding => format!("the binding of `{sa}` has another unit: {both}"),
            Kind::Attribute(name) => format!("the {name} value of `{sa}` has another unit: {both}"),
            Kind::Sum => format!("terms of a sum have different units: {both}"),
            Kind::Comparison => {
                format!("the two sides of a comparison have different units: {both}")
            }
            Kind::Branches => {
                format!("the branches of an if-expression have different units: {both}")
            }
            Kind::SameArgs(f) => format!("the arguments of `{f}` must have one unit: {both}"),
            Kind::Dimensionless(f) => format!(
                "the argument of `{f}` must be dimensionless (\"1\" or \"rad\"): `{sb}` is in {tb}"
            ),
            Kind::Input { function, input } => {
                format!("argument `{sb}` of `{function}` is in {tb}, its input `{input}` in {ta}")
            }
            Kind::Time(f) => {
                format!("the time argument of `{f}` must be in \"s\": `{sb}` is in {tb}")
            }
        };
        if offset_only {
            let c = code(self.mode, Code::UnitOffsetWarning, Code::UnitOffset);
            self.record(
                c,
                format!("{message}; they differ by an offset"),
                "a value in an offset unit (degC, degF) is not a value in K: convert with \
                 Modelica.Units.Conversions.from_degC/to_degC, or work in K and show degC \
                 with `displayUnit = \"degC\"`"
                    .into(),
                &[a, b],
            );
            return;
        }
        let help = match kind {
            Kind::Dimensionless(_) => "divide by a reference value with the same unit (a named \
                parameter), or correct the `unit` of a declaration"
                .to_string(),
            _ => "correct the equation or the `unit` of a declaration; a literal has no unit, \
                  so a coefficient that carries one must be a parameter with a `unit`"
                .to_string(),
        };
        let c = code(self.mode, Code::UnitMismatchWarning, Code::UnitMismatch);
        self.record(c, message, help, &[a, b]);
    }

    /// A value in an offset unit used where only its difference is meaningful.
    fn offset_use(&mut self, e: &Expr, u: &Unit, how: &str) {
        if self.infer || self.problem.is_some() {
            return;
        }
        let s = short(self.flat.show(e));
        let t = self.unit_text(e, u);
        let c = code(self.mode, Code::UnitOffsetWarning, Code::UnitOffset);
        self.record(
            c,
            format!("`{s}` is in {t}, an offset unit, and is {how}"),
            "a product, power or function of a temperature in degC or degF depends on where \
             the scale's zero is: use K (show degC with `displayUnit = \"degC\"`), or convert \
             with Modelica.Units.Conversions.from_degC first"
                .into(),
            &[e],
        );
    }

    /// `a` and `b` must have one unit; the result is that unit. While inferring, a known
    /// side solves a single unknown variable of the other.
    fn unify(&mut self, a: Term, ea: &Expr, b: Term, eb: &Expr, kind: Kind<'a>) -> Term {
        match (a, b) {
            (Term::Empty, x) | (x, Term::Empty) => x,
            (Term::Undef, x) | (x, Term::Undef) => x,
            (Term::Known(u), Term::Known(w)) => {
                if u.equivalent(&w) {
                    Term::Known(u)
                } else {
                    self.mismatch(kind, ea, &u, eb, &w);
                    Term::Undef
                }
            }
            (Term::Known(u), Term::Partial(k, vs)) | (Term::Partial(k, vs), Term::Known(u)) => {
                self.solve(&k, &vs, &u);
                Term::Known(u)
            }
            (p @ Term::Partial(..), Term::Partial(..)) => p,
        }
    }

    /// `k * v^e = u` for a single unknown `v`: `v = (u/k)^(1/e)`.
    fn solve(&mut self, k: &Unit, vs: &[(VarId, Ratio)], u: &Unit) {
        let [(v, e)] = vs else {
            return;
        };
        if !matches!(self.vars.get(*v), Some(VarUnit::Unknown)) {
            return;
        }
        let keeps_offset = *e == Ratio::ONE && k.equivalent(&Unit::ONE);
        let target = if keeps_offset { *u } else { u.without_offset() };
        let Some(solution) = e
            .recip()
            .and_then(|r| target.div(k).and_then(|q| q.powr(r)))
        else {
            return;
        };
        let solution = if keeps_offset { target } else { solution };
        self.vars[*v] = VarUnit::Inferred(solution, self.here);
        self.solved.push(*v);
    }

    /// The unit of an expression (and, in the check pass, the first problem inside it).
    fn eval(&mut self, e: &Expr) -> Term {
        match e {
            Expr::Real(_) | Expr::Integer(_) | Expr::Bool(_) | Expr::String(_) => Term::Empty,
            Expr::Var(v) => self.var(*v),
            Expr::Time => Term::Known(Unit::base(S)),
            Expr::Unary(UnOp::Not, a) => {
                self.eval(a);
                Term::Empty
            }
            Expr::Unary(_, a) => self.eval(a),
            Expr::Binary(op, a, b) => match op {
                BinOp::Add | BinOp::Sub | BinOp::ElemAdd | BinOp::ElemSub => self.sum(e),
                BinOp::Mul | BinOp::Div | BinOp::ElemMul | BinOp::ElemDiv => self.product(e),
                BinOp::Pow | BinOp::ElemPow => self.pow(a, b),
                BinOp::Eq | BinOp::Ne | BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge => {
                    let (ta, tb) = (self.eval(a), self.eval(b));
                    self.unify(ta, a, tb, b, Kind::Comparison);
                    Term::Empty
                }
                BinOp::And | BinOp::Or => {
                    self.eval(a);
                    self.eval(b);
                    Term::Empty
                }
            },
            Expr::If(branches, otherwise) => {
                let mut acc: Option<(Term, &Expr)> = None;
                for (c, v) in branches {
                    self.eval(c);
                    let t = self.eval(v);
                    acc = Some(self.branch(acc, t, v));
                }
                let t = self.eval(otherwise);
                self.branch(acc, t, otherwise).0
            }
            Expr::Builtin(b, args) => self.builtin(*b, args),
            Expr::Call { name, args, output } => self.call(name, args, *output),
        }
    }

    fn branch<'e>(
        &mut self,
        acc: Option<(Term, &'e Expr)>,
        t: Term,
        e: &'e Expr,
    ) -> (Term, &'e Expr) {
        match acc {
            None => (t, e),
            Some((a, ea)) => {
                // Keep the expression of the branch whose unit is kept, for the message.
                let keep_first = !matches!(a, Term::Empty | Term::Undef);
                let r = self.unify(a, ea, t, e, Kind::Branches);
                (r, if keep_first { ea } else { e })
            }
        }
    }

    fn sum(&mut self, e: &Expr) -> Term {
        let terms = sum_terms(e);
        let mut reference: Option<(Unit, &Expr)> = None;
        let mut partials = Vec::new();
        let mut undef = false;
        for t in terms {
            match self.eval(t) {
                Term::Known(u) => match reference {
                    None => reference = Some((u, t)),
                    Some((r, re)) => {
                        if !r.equivalent(&u) {
                            self.mismatch(Kind::Sum, re, &r, t, &u);
                        }
                    }
                },
                Term::Partial(k, vs) => partials.push((k, vs)),
                Term::Undef => undef = true,
                Term::Empty => {}
            }
        }
        if let Some((r, _)) = reference {
            for (k, vs) in &partials {
                self.solve(k, vs, &r);
            }
            return Term::Known(r);
        }
        match partials.into_iter().next() {
            Some((k, vs)) => Term::Partial(k, vs),
            None if undef => Term::Undef,
            None => Term::Empty,
        }
    }

    fn product(&mut self, e: &Expr) -> Term {
        let factors = product_factors(e);
        let mut acc = Term::Empty;
        let mut offset: Option<(&Expr, Unit, bool)> = None;
        let mut unitful = 0;
        for (f, inv) in factors {
            let t = self.eval(f);
            if let Term::Known(u) = &t {
                if u.has_offset() && offset.is_none() {
                    offset = Some((f, *u, inv));
                }
            }
            if !matches!(t, Term::Empty) {
                unitful += 1;
            }
            let t = if inv { power(t, Ratio::int(-1)) } else { t };
            acc = times(acc, t);
        }
        if let Some((f, u, inv)) = offset {
            if inv || unitful > 1 {
                let how = if inv { "divided by" } else { "multiplied" };
                self.offset_use(f, &u, how);
            }
        }
        acc
    }

    fn pow(&mut self, base: &Expr, exponent: &Expr) -> Term {
        let t = self.eval(base);
        let te = self.eval(exponent);
        self.dimensionless_term(te, exponent, "^");
        if let Some(p) = constant_ratio(self.flat, exponent) {
            if let Term::Known(u) = &t {
                if u.has_offset() && p != Ratio::ONE {
                    self.offset_use(base, u, "raised to a power");
                }
            }
            return power(t, p);
        }
        // A non-constant exponent: the base must be a number.
        self.dimensionless_term(t, base, "^")
    }

    /// The argument of `f` must be dimensionless: the result is "1" (Empty stays Empty).
    fn dimensionless_term(&mut self, t: Term, e: &Expr, f: &'static str) -> Term {
        match t {
            Term::Empty => Term::Empty,
            Term::Undef => Term::Known(Unit::ONE),
            Term::Known(u) if u.has_offset() => {
                self.offset_use(e, &u, &format!("the argument of `{f}`"));
                Term::Known(Unit::ONE)
            }
            t => {
                let one = Expr::Integer(1);
                self.unify(Term::Known(Unit::ONE), &one, t, e, Kind::Dimensionless(f));
                Term::Known(Unit::ONE)
            }
        }
    }

    fn builtin(&mut self, b: Builtin, args: &[Expr]) -> Term {
        use Builtin::*;
        let arg = |i: usize| args.get(i);
        match b {
            Der => {
                let t = arg(0).map_or(Term::Undef, |a| self.eval(a));
                let t = match t {
                    Term::Known(u) => Term::Known(u.without_offset()),
                    t => t,
                };
                times(
                    t,
                    Term::Known(Unit::base(S).powr(Ratio::int(-1)).unwrap_or(Unit::ONE)),
                )
            }
            Pre | NoEvent | Abs | Floor | Ceil | IntegerOf => {
                arg(0).map_or(Term::Undef, |a| self.eval(a))
            }
            Edge | Change | Initial | Terminal => {
                for a in args {
                    self.eval(a);
                }
                Term::Empty
            }
            Sample => {
                for a in args {
                    self.time_arg(a, "sample");
                }
                Term::Empty
            }
            Smooth => {
                if let Some(a) = arg(0) {
                    self.eval(a);
                }
                arg(1).map_or(Term::Undef, |a| self.eval(a))
            }
            Homotopy | Min | Max | Mod | Rem | Atan2 => {
                let (Some(a), Some(c)) = (arg(0), arg(1)) else {
                    return Term::Undef;
                };
                let (ta, tc) = (self.eval(a), self.eval(c));
                let t = self.unify(ta, a, tc, c, Kind::SameArgs(b.name()));
                if b == Atan2 {
                    return match t {
                        Term::Empty => Term::Empty,
                        _ => Term::Known(Unit::ONE),
                    };
                }
                t
            }
            Sin | Cos | Tan | Asin | Acos | Atan | Sinh | Cosh | Tanh | Exp | Log | Log10 => {
                let Some(a) = arg(0) else {
                    return Term::Undef;
                };
                let t = self.eval(a);
                self.dimensionless_term(t, a, b.name())
            }
            Sqrt => {
                let Some(a) = arg(0) else {
                    return Term::Undef;
                };
                let t = self.eval(a);
                if let Term::Known(u) = &t {
                    if u.has_offset() {
                        self.offset_use(a, u, "the argument of `sqrt`");
                    }
                }
                power(t, Ratio::new(1, 2).unwrap_or(Ratio::ONE))
            }
            Sign => match arg(0).map(|a| self.eval(a)) {
                Some(Term::Empty) => Term::Empty,
                _ => Term::Known(Unit::ONE),
            },
            Div => {
                let (Some(a), Some(c)) = (arg(0), arg(1)) else {
                    return Term::Undef;
                };
                let (ta, tc) = (self.eval(a), self.eval(c));
                times(ta, power(tc, Ratio::int(-1)))
            }
            Delay => {
                let t = arg(0).map_or(Term::Undef, |a| self.eval(a));
                for a in args.iter().skip(1) {
                    self.time_arg(a, "delay");
                }
                t
            }
            SemiLinear => {
                let (Some(x), Some(p), Some(n)) = (arg(0), arg(1), arg(2)) else {
                    return Term::Undef;
                };
                let tx = self.eval(x);
                let (tp, tn) = (self.eval(p), self.eval(n));
                let k = self.unify(tp, p, tn, n, Kind::SameArgs("semiLinear"));
                times(tx, k)
            }
        }
    }

    /// A time argument (of `sample`, `delay`): seconds.
    fn time_arg(&mut self, a: &Expr, f: &'static str) {
        let t = self.eval(a);
        let s = Expr::Time;
        self.unify(Term::Known(Unit::base(S)), &s, t, a, Kind::Time(f));
    }

    /// A user function: arguments against the inputs' declared units; the result has the
    /// output's declared unit, or none.
    fn call(&mut self, name: &str, args: &[Expr], output: usize) -> Term {
        let Some(f) = self.flat.functions.get(name) else {
            for a in args {
                self.eval(a);
            }
            return Term::Undef;
        };
        let positional = f.inputs.len() == args.len();
        for (i, a) in args.iter().enumerate() {
            let t = self.eval(a);
            let input = f.inputs.get(i).and_then(|v| f.variables.get(*v));
            let Some(input) = input.filter(|_| positional) else {
                continue;
            };
            let Some(text) = input.unit.as_deref() else {
                continue;
            };
            if let Ok(Some(u)) = self.parse(text) {
                let name = name_of(&input.name);
                let decl = Expr::String(String::new());
                let kind = Kind::Input {
                    function: &f.name,
                    input: name,
                };
                self.unify_input(Term::Known(u), &decl, text, t, a, kind);
            }
        }
        let out = f.outputs.get(output).and_then(|v| f.variables.get(*v));
        match out.and_then(|o| o.unit.as_deref()).map(|t| self.parse(t)) {
            Some(Ok(Some(u))) => Term::Known(u),
            _ => Term::Undef,
        }
    }

    /// As `unify` for an argument against a function input, whose unit text is `text`.
    fn unify_input(&mut self, u: Term, decl: &Expr, text: &str, t: Term, a: &Expr, kind: Kind<'a>) {
        if let (Term::Known(du), Term::Known(au)) = (&u, &t) {
            if !du.equivalent(au) && !self.infer && self.problem.is_none() {
                let Kind::Input { function, input } = kind else {
                    return;
                };
                let sa = short(self.flat.show(a));
                let ta = self.unit_text(a, au);
                let offset_only =
                    du.same_dimension(au) && (du.scale - au.scale).abs() <= 1e-9 * du.scale;
                let (code_w, code_e) = if offset_only {
                    (Code::UnitOffsetWarning, Code::UnitOffset)
                } else {
                    (Code::UnitMismatchWarning, Code::UnitMismatch)
                };
                let c = code(self.mode, code_w, code_e);
                self.record(
                    c,
                    format!(
                        "argument `{sa}` of `{function}` is in {ta}, but its input `{input}` is declared in \"{text}\""
                    ),
                    format!("pass a value in \"{text}\", or correct the `unit` of a declaration"),
                    &[a],
                );
                return;
            }
        }
        self.unify(u, decl, t, a, kind);
    }
}

/// The last component of a dotted name.
fn name_of(n: &str) -> &str {
    n.rsplit('.').next().unwrap_or(n)
}

/// Every variable a site mentions (assigned ones included).
fn site_vars(s: &Site<'_>, f: &mut impl FnMut(VarId)) {
    fn expr(e: &Expr, f: &mut impl FnMut(VarId)) {
        e.visit_vars(&mut |v, _| f(v));
    }
    fn stmts(body: &[Statement], f: &mut impl FnMut(VarId)) {
        for st in body {
            match st {
                Statement::Assign { var, value, .. } | Statement::Reinit { var, value, .. } => {
                    f(*var);
                    expr(value, f);
                }
                Statement::Assert { condition, .. } => expr(condition, f),
                Statement::If {
                    branches,
                    otherwise,
                } => {
                    for (c, b) in branches {
                        expr(c, f);
                        stmts(b, f);
                    }
                    stmts(otherwise, f);
                }
                Statement::While { condition, body } => {
                    expr(condition, f);
                    stmts(body, f);
                }
                Statement::When { branches } => {
                    for (c, b) in branches {
                        expr(c, f);
                        stmts(b, f);
                    }
                }
                _ => {}
            }
        }
    }
    match s {
        Site::Equation(Equation::Equal { lhs, rhs, .. }) => {
            expr(lhs, f);
            expr(rhs, f);
        }
        Site::Equation(Equation::When { branches, .. }) => {
            for (c, actions) in branches {
                expr(c, f);
                for a in actions {
                    match a {
                        WhenAction::Assign { var, value, .. }
                        | WhenAction::Reinit { var, value, .. } => {
                            f(*var);
                            expr(value, f);
                        }
                        WhenAction::Assert { condition, .. } => expr(condition, f),
                        WhenAction::Terminate { .. } => {}
                    }
                }
            }
        }
        Site::Equation(Equation::Assert { condition, .. }) => expr(condition, f),
        Site::Algorithm(body, _) => stmts(body, f),
        Site::Binding(v, e, _) | Site::Attribute(v, e, _, _) => {
            f(*v);
            expr(e, f);
        }
    }
}
