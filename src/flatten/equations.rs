//! Equations and algorithm statements: AST → flat, with `for` unrolled, `if` on
//! parameters decided now, arrays expanded element by element, and `connect` recorded.

use crate::ast::{self, EquationKind, ExprKind, StatementKind};
use crate::diagnostics::{Code, Diagnostic, Span};
use crate::flat::{self, Expr, Origin, Value, WhenAction};

use super::expr::show_dims;
use super::{unsupported, Flattener, InstanceId, Scope};

/// A target element of a tuple of outputs, its value, and where the target is written.
type TuplePair = (Expr, Expr, Span);

type Iters = [(String, Value)];

/// Which kind of equation section is being translated.
#[derive(Clone, Copy, PartialEq)]
enum Ctx {
    Normal,
    Initial,
    When,
}

impl<'a> Flattener<'a> {
    /// Translate the equation and algorithm sections of an instance.
    pub(crate) fn translate_sections(&mut self, inst: InstanceId) {
        let sections = self.instances[inst].sections.clone();
        for s in sections {
            let scope = Scope {
                instance: Some(inst),
                class: s.class,
            };
            let ast::ClassBody::Long(l) = &s.def.body else {
                continue;
            };
            for sec in &l.sections {
                match sec {
                    ast::Section::Equations {
                        initial, equations, ..
                    } => {
                        let ctx = if *initial { Ctx::Initial } else { Ctx::Normal };
                        let mut out = Vec::new();
                        for eq in equations {
                            if let Err(d) = self.translate_equation(eq, scope, &[], ctx, &mut out) {
                                self.errors.push(d);
                            }
                        }
                        if *initial {
                            self.model.initial_equations.extend(out);
                        } else {
                            self.model.equations.extend(out);
                        }
                    }
                    ast::Section::Algorithm {
                        initial,
                        statements,
                        span,
                    } => {
                        self.in_initial_algorithm = *initial;
                        let translated = self.translate_statements(statements, scope, &[], false);
                        self.in_initial_algorithm = false;
                        match translated {
                            Ok(stmts) => {
                                let mut outputs = Vec::new();
                                stmts.iter().for_each(|s| s.assigned(&mut outputs));
                                let alg = flat::Algorithm {
                                    statements: stmts,
                                    outputs,
                                    origin: self.origin(*span, scope),
                                };
                                if *initial {
                                    self.model.initial_algorithms.push(alg);
                                } else {
                                    self.model.algorithms.push(alg);
                                }
                            }
                            Err(d) => self.errors.push(d),
                        }
                    }
                    _ => {}
                }
            }
        }
    }

    pub(crate) fn origin(&self, span: Span, scope: Scope) -> Origin {
        Origin {
            span,
            context: scope
                .instance
                .map(|i| self.instances[i].path.clone())
                .unwrap_or_default(),
        }
    }

    fn translate_equation(
        &mut self,
        eq: &ast::Equation,
        scope: Scope,
        iters: &Iters,
        ctx: Ctx,
        out: &mut Vec<flat::Equation>,
    ) -> Result<(), Diagnostic> {
        let span = eq.span;
        match &eq.kind {
            EquationKind::Simple { lhs, rhs } => {
                if let ExprKind::Tuple(targets) = &lhs.kind {
                    return self.tuple_equation(targets, rhs, scope, iters, span, out);
                }
                let l = self.translate(lhs, scope, iters)?;
                let r = self.translate(rhs, scope, iters)?;
                if l.dims() != r.dims() {
                    return Err(Diagnostic::new(
                        Code::TypeMismatch,
                        format!(
                            "the two sides of this equation have sizes {} and {}",
                            show_dims(&l.dims()),
                            show_dims(&r.dims())
                        ),
                    )
                    .at(span)
                    .with_help("both sides of an equation must have the same size"));
                }
                for (a, b) in l.into_elements().into_iter().zip(r.into_elements()) {
                    let (ta, tb) = (self.type_of(&a), self.type_of(&b));
                    if !(super::compatible(ta, tb) || super::compatible(tb, ta)) {
                        return Err(Diagnostic::new(
                            Code::TypeMismatch,
                            format!(
                                "this equation sets a {} equal to a {}",
                                ta.keyword(),
                                tb.keyword()
                            ),
                        )
                        .at(span));
                    }
                    out.push(flat::Equation::Equal {
                        lhs: a,
                        rhs: b,
                        origin: self.origin(span, scope),
                    });
                }
                Ok(())
            }
            EquationKind::Connect { a, b } => {
                if ctx != Ctx::Normal {
                    return Err(Diagnostic::new(
                        Code::InvalidUse,
                        "`connect` is only allowed in a normal equation section",
                    )
                    .at(span));
                }
                self.record_connect(a, b, scope, iters, span)
            }
            EquationKind::For { indices, body } => {
                let indices = super::implicit_range::fill(
                    indices,
                    super::implicit_range::Body::Equations(body),
                );
                self.for_each_iteration(&indices, scope, iters, span, &mut |f, it| {
                    for e in body {
                        f.translate_equation(e, scope, it, ctx, out)?;
                    }
                    Ok(())
                })
            }
            EquationKind::If {
                branches,
                otherwise,
            } => self.if_equation(branches, otherwise, scope, iters, ctx, span, out),
            EquationKind::When { branches } => {
                if ctx == Ctx::Initial {
                    return Err(Diagnostic::new(
                        Code::InvalidUse,
                        "`when` is not allowed in an initial equation section",
                    )
                    .at(span));
                }
                if ctx == Ctx::When {
                    return Err(Diagnostic::new(
                        Code::InvalidUse,
                        "`when` equations cannot be nested",
                    )
                    .at(span));
                }
                let mut fb = Vec::new();
                for (c, body) in branches {
                    let cond = self.when_condition(c, scope, iters)?;
                    let mut acts = Vec::new();
                    for e in body {
                        self.when_action(e, scope, iters, &mut acts)?;
                    }
                    fb.push((cond, acts));
                }
                let counts: Vec<usize> = fb
                    .iter()
                    .map(|(_, a)| {
                        a.iter()
                            .filter(|x| matches!(x, WhenAction::Assign { .. }))
                            .count()
                    })
                    .collect();
                if counts.windows(2).any(|w| w[0] != w[1]) {
                    return Err(Diagnostic::new(
                        Code::InvalidUse,
                        "every branch of a `when` equation must assign the same variables",
                    )
                    .at(span));
                }
                out.push(flat::Equation::When {
                    branches: fb,
                    origin: self.origin(span, scope),
                });
                Ok(())
            }
            EquationKind::Call { func, args } => {
                let name = call_name(func);
                match name.as_str() {
                    "assert" => {
                        let (c, m, w) = self.assert_args(args, scope, iters, span)?;
                        out.push(flat::Equation::Assert {
                            condition: c,
                            message: m,
                            warning: w,
                            origin: self.origin(span, scope),
                        });
                        Ok(())
                    }
                    "reinit" => Err(Diagnostic::new(
                        Code::InvalidUse,
                        "`reinit` is only allowed inside a `when` equation",
                    )
                    .at(span)),
                    "terminate" => Err(Diagnostic::new(
                        Code::InvalidUse,
                        "`terminate` is only allowed inside a `when` equation",
                    )
                    .at(span)),
                    _ => Err(unsupported("calling a function as an equation", span)),
                }
            }
        }
    }

    /// `(a, b) = f(x)`: one equation per output element.
    fn tuple_equation(
        &mut self,
        targets: &[Option<ast::Expr>],
        rhs: &ast::Expr,
        scope: Scope,
        iters: &Iters,
        span: Span,
        out: &mut Vec<flat::Equation>,
    ) -> Result<(), Diagnostic> {
        let (pairs, _) = self.tuple_pairs(targets, rhs, scope, iters, span, "=")?;
        for (lhs, rhs, _) in pairs {
            out.push(flat::Equation::Equal {
                lhs,
                rhs,
                origin: self.origin(span, scope),
            });
        }
        Ok(())
    }

    /// The (target element, output element, target span) pairs of `(a, b) = f(x)` or
    /// `(a, b) := f(x)`, with the call's scalar arguments.
    fn tuple_pairs(
        &mut self,
        targets: &[Option<ast::Expr>],
        value: &ast::Expr,
        scope: Scope,
        iters: &Iters,
        span: Span,
        operator: &str,
    ) -> Result<(Vec<TuplePair>, Vec<Expr>), Diagnostic> {
        let ExprKind::Call { func, args } = &value.kind else {
            return Err(Diagnostic::new(
                Code::InvalidUse,
                format!("a parenthesised list on the left of `{operator}` needs a function call on the right"),
            )
            .at(span));
        };
        let call = self.user_call(func, args, scope, iters, value.span)?;
        let n_out = call.outputs.len();
        if targets.len() > n_out {
            return Err(Diagnostic::new(
                Code::BadArguments,
                format!(
                    "the function has {n_out} output(s) but {} targets are given",
                    targets.len()
                ),
            )
            .at(span));
        }
        let mut pairs = Vec::new();
        for (k, t) in targets.iter().enumerate() {
            let Some(t) = t else { continue };
            let l = self.translate(t, scope, iters)?;
            let Some(r) = call.output(k) else { continue };
            if l.dims() != r.dims() {
                return Err(Diagnostic::new(
                    Code::TypeMismatch,
                    format!(
                        "output {} of the function has sizes {}, but its target has {}",
                        k + 1,
                        super::expr::show_dims(&r.dims()),
                        super::expr::show_dims(&l.dims())
                    ),
                )
                .at(t.span));
            }
            for (lhs, rhs) in l.into_elements().into_iter().zip(r.into_elements()) {
                pairs.push((lhs, rhs, t.span));
            }
        }
        Ok((pairs, call.args))
    }

    /// A function called as a statement: the MSL's error reporting (`ModelicaError`, as
    /// `Modelica.Utilities.Streams.error`) stops the run with its message; printing
    /// (`ModelicaInternal_print`) has no effect on results and is dropped.
    fn function_statement(
        &mut self,
        func: &ast::ComponentRef,
        args: &ast::FunctionArgs,
        scope: Scope,
        iters: &Iters,
        span: Span,
        out: &mut Vec<flat::Statement>,
    ) -> Result<(), Diagnostic> {
        let external = self.external_clause(func, scope);
        let c_name = external
            .as_ref()
            .and_then(|e| e.function.as_ref())
            .map(|f| f.name.as_str());
        match c_name {
            Some("ModelicaError") => {
                let Some(message) = args
                    .positional
                    .first()
                    .or(args.named.first().map(|n| &n.value))
                else {
                    return Err(Diagnostic::new(
                        Code::BadArguments,
                        "the error function needs its message",
                    )
                    .at(span));
                };
                let m = self.translate(message, scope, iters)?;
                let message = self.expect_scalar(&m, "the message", span)?;
                out.push(flat::Statement::Assert {
                    condition: Expr::Bool(false),
                    message,
                    warning: false,
                    origin: self.origin(span, scope),
                });
                Ok(())
            }
            Some("ModelicaInternal_print") => Ok(()),
            _ => Err(unsupported(
                &format!("calling the function `{}` as a statement", call_name(func)),
                span,
            )
            .with_help("use the function's outputs in an assignment (`y := f(x);`)")),
        }
    }

    /// `(a, b) := f(x)`: each target takes its output of the call. The outputs are read
    /// from calls evaluated one after another, so a target may not be an argument too.
    fn tuple_assignment(
        &mut self,
        targets: &[Option<ast::Expr>],
        value: &ast::Expr,
        scope: Scope,
        iters: &Iters,
        span: Span,
        out: &mut Vec<flat::Statement>,
    ) -> Result<(), Diagnostic> {
        let (pairs, args) = self.tuple_pairs(targets, value, scope, iters, span, ":=")?;
        let mut read = std::collections::HashSet::new();
        for a in &args {
            a.visit_vars(&mut |v, _| {
                read.insert(v);
            });
        }
        for (lhs, rhs, at) in pairs {
            let Expr::Var(var) = lhs else {
                return Err(Diagnostic::new(
                    Code::InvalidUse,
                    "each target of `:=` must be a variable",
                )
                .at(at));
            };
            if read.contains(&var) {
                return Err(unsupported(
                    "a multiple-output assignment whose target is also an argument of the call",
                    at,
                )
                .with_help("assign the outputs to new variables first"));
            }
            self.check_assign_type(var, &rhs, span)?;
            out.push(flat::Statement::Assign {
                var,
                value: rhs,
                origin: self.origin(span, scope),
            });
        }
        Ok(())
    }

    #[allow(clippy::too_many_arguments)]
    fn if_equation(
        &mut self,
        branches: &[(ast::Expr, Vec<ast::Equation>)],
        otherwise: &[ast::Equation],
        scope: Scope,
        iters: &Iters,
        ctx: Ctx,
        span: Span,
        out: &mut Vec<flat::Equation>,
    ) -> Result<(), Diagnostic> {
        let mut dynamic: Vec<(Expr, Vec<flat::Equation>)> = Vec::new();
        for (c, body) in branches {
            let cv = self.translate(c, scope, iters)?;
            let cond = self.expect_scalar(&cv, "an `if` condition", c.span)?;
            self.expect_boolean(&cond, "an `if` condition", c.span)?;
            match self.eval_flat(&cond) {
                Ok(Value::Bool(true)) if dynamic.is_empty() => {
                    for e in body {
                        self.translate_equation(e, scope, iters, ctx, out)?;
                    }
                    return Ok(());
                }
                Ok(Value::Bool(false)) => continue,
                Ok(v) if !matches!(v, Value::Bool(_)) => {
                    return Err(Diagnostic::new(
                        Code::TypeMismatch,
                        format!("an `if` condition must be Boolean, not {v}"),
                    )
                    .at(c.span));
                }
                _ => {}
            }
            let mut eqs = Vec::new();
            for e in body {
                self.translate_equation(e, scope, iters, ctx, &mut eqs)?;
            }
            dynamic.push((cond, eqs));
        }
        let mut other = Vec::new();
        for e in otherwise {
            self.translate_equation(e, scope, iters, ctx, &mut other)?;
        }
        if dynamic.is_empty() {
            out.extend(other);
            return Ok(());
        }
        // Asserts of a branch hold when the branch is taken: `not taken or condition`.
        let mut guards = Vec::new();
        let mut none_before: Option<Expr> = None;
        for (c, _) in &dynamic {
            let taken = match &none_before {
                Some(nb) => Expr::binary(ast::BinOp::And, nb.clone(), c.clone()),
                None => c.clone(),
            };
            guards.push(taken);
            let not_c = Expr::Unary(flat::UnOp::Not, Box::new(c.clone()));
            none_before = Some(match none_before {
                Some(nb) => Expr::binary(ast::BinOp::And, nb, not_c),
                None => not_c,
            });
        }
        guards.push(none_before.unwrap_or(Expr::Bool(true)));
        let branches = dynamic
            .iter_mut()
            .map(|(_, eqs)| eqs)
            .chain(std::iter::once(&mut other));
        for (eqs, taken) in branches.zip(guards) {
            let (asserts, rest): (Vec<_>, Vec<_>) = std::mem::take(eqs)
                .into_iter()
                .partition(|e| matches!(e, flat::Equation::Assert { .. }));
            *eqs = rest;
            for a in asserts {
                if let flat::Equation::Assert {
                    condition,
                    message,
                    warning,
                    origin,
                } = a
                {
                    let not_taken = Expr::Unary(flat::UnOp::Not, Box::new(taken.clone()));
                    out.push(flat::Equation::Assert {
                        condition: Expr::binary(ast::BinOp::Or, not_taken, condition),
                        message,
                        warning,
                        origin,
                    });
                }
            }
        }
        // A condition that changes during simulation: each branch must give the same
        // number of equations; equation k becomes `0 = if c1 then r1_k elseif ... `.
        let n = other.len();
        for (_, eqs) in &dynamic {
            if eqs.len() != n {
                return Err(Diagnostic::new(Code::InvalidUse, format!("the branches of this `if` equation have {} and {} equations; with a condition that can change during simulation they must have the same number", eqs.len(), n))
                    .at(span)
                    .with_help("give every branch (including `else`) the same number of equations"));
            }
        }
        let residual = |e: &flat::Equation| -> Result<Expr, Diagnostic> {
            match e {
                flat::Equation::Equal { lhs, rhs, .. } => {
                    Ok(Expr::binary(ast::BinOp::Sub, lhs.clone(), rhs.clone()))
                }
                _ => Err(unsupported(
                    "`when` or `assert` inside an `if` equation with a time-varying condition",
                    span,
                )),
            }
        };
        for k in 0..n {
            let mut br = Vec::new();
            for (c, eqs) in &dynamic {
                br.push((c.clone(), residual(&eqs[k])?));
            }
            let e = Expr::If(br, Box::new(residual(&other[k])?));
            out.push(flat::Equation::Equal {
                lhs: Expr::Integer(0),
                rhs: e,
                origin: self.origin(span, scope),
            });
        }
        Ok(())
    }

    /// A `when` condition: a Boolean or a vector of Booleans (any of them).
    fn when_condition(
        &mut self,
        c: &ast::Expr,
        scope: Scope,
        iters: &Iters,
    ) -> Result<Expr, Diagnostic> {
        let v = self.translate(c, scope, iters)?;
        let elems = v.into_elements();
        let mut acc: Option<Expr> = None;
        for e in elems {
            if self.type_of(&e) != flat::ScalarType::Boolean {
                return Err(Diagnostic::new(
                    Code::TypeMismatch,
                    "a `when` condition must be Boolean",
                )
                .at(c.span));
            }
            acc = Some(match acc {
                None => e,
                Some(a) => Expr::binary(ast::BinOp::Or, a, e),
            });
        }
        acc.ok_or_else(|| Diagnostic::new(Code::InvalidUse, "empty `when` condition").at(c.span))
    }

    fn when_action(
        &mut self,
        e: &ast::Equation,
        scope: Scope,
        iters: &Iters,
        acts: &mut Vec<WhenAction>,
    ) -> Result<(), Diagnostic> {
        let span = e.span;
        match &e.kind {
            EquationKind::Simple { lhs, rhs } => {
                let msg = "inside `when`, the left side of an equation must be a variable";
                for (var, value) in self.assignments(lhs, rhs, scope, iters, span, msg)? {
                    acts.push(WhenAction::Assign {
                        var,
                        value,
                        origin: self.origin(span, scope),
                    });
                }
                Ok(())
            }
            EquationKind::Call { func, args } => {
                let name = call_name(func);
                match name.as_str() {
                    "reinit" => {
                        let vals = self.positional("reinit", args, 2, 2, scope, iters, span)?;
                        let (x, v) = (vals[0].clone(), vals[1].clone());
                        if x.dims() != v.dims() {
                            return Err(Diagnostic::new(
                                Code::TypeMismatch,
                                "reinit: the variable and the value differ in size",
                            )
                            .at(span));
                        }
                        for (a, b) in x.into_elements().into_iter().zip(v.into_elements()) {
                            let Expr::Var(var) = a else {
                                return Err(Diagnostic::new(
                                    Code::BadArguments,
                                    "the first argument of `reinit` must be a state variable",
                                )
                                .at(span));
                            };
                            acts.push(WhenAction::Reinit {
                                var,
                                value: b,
                                origin: self.origin(span, scope),
                            });
                        }
                        Ok(())
                    }
                    "assert" => {
                        let (c, m, _) = self.assert_args(args, scope, iters, span)?;
                        acts.push(WhenAction::Assert {
                            condition: c,
                            message: m,
                            origin: self.origin(span, scope),
                        });
                        Ok(())
                    }
                    "terminate" => {
                        let vals = self.positional("terminate", args, 1, 1, scope, iters, span)?;
                        let m = self.expect_scalar(&vals[0], "the message", span)?;
                        acts.push(WhenAction::Terminate {
                            message: m,
                            origin: self.origin(span, scope),
                        });
                        Ok(())
                    }
                    _ => Err(unsupported("calling a function as an equation", span)),
                }
            }
            EquationKind::For { indices, body } => {
                let indices = super::implicit_range::fill(
                    indices,
                    super::implicit_range::Body::Equations(body),
                );
                self.for_each_iteration(&indices, scope, iters, span, &mut |f, it| {
                    for b in body {
                        f.when_action(b, scope, it, acts)?;
                    }
                    Ok(())
                })
            }
            EquationKind::If { .. } => Err(unsupported("`if` equations inside `when`", span)),
            EquationKind::When { .. } => {
                Err(Diagnostic::new(Code::InvalidUse, "`when` equations cannot be nested").at(span))
            }
            EquationKind::Connect { .. } => Err(Diagnostic::new(
                Code::InvalidUse,
                "`connect` is not allowed inside `when`",
            )
            .at(span)),
        }
    }

    /// `assert(condition, message [, level])`.
    fn assert_args(
        &mut self,
        args: &ast::FunctionArgs,
        scope: Scope,
        iters: &Iters,
        span: Span,
    ) -> Result<(Expr, Expr, bool), Diagnostic> {
        let mut cond = args.positional.first().cloned();
        let mut msg = args.positional.get(1).cloned();
        let mut level = args.positional.get(2).cloned();
        for na in &args.named {
            match na.name.name.as_str() {
                "condition" => cond = Some(na.value.clone()),
                "message" => msg = Some(na.value.clone()),
                "level" => level = Some(na.value.clone()),
                other => {
                    return Err(Diagnostic::new(
                        Code::BadArguments,
                        format!("`assert` has no argument `{other}`"),
                    )
                    .at(na.name.span))
                }
            }
        }
        let (Some(cond), Some(msg)) = (cond, msg) else {
            return Err(Diagnostic::new(
                Code::BadArguments,
                "`assert` needs a condition and a message",
            )
            .at(span));
        };
        let c = self.translate(&cond, scope, iters)?;
        let c = self.expect_scalar(&c, "the condition of assert", cond.span)?;
        if self.type_of(&c) != flat::ScalarType::Boolean {
            return Err(Diagnostic::new(
                Code::TypeMismatch,
                "the condition of `assert` must be Boolean",
            )
            .at(cond.span));
        }
        let m = self.translate(&msg, scope, iters)?;
        let m = self.expect_scalar(&m, "the message of assert", msg.span)?;
        let warning = match level.as_ref().map(|l| &l.kind) {
            Some(ExprKind::Ref(r)) => r
                .parts
                .last()
                .map(|p| p.ident.name == "warning")
                .unwrap_or(false),
            _ => false,
        };
        Ok((c, m, warning))
    }

    /// Translate algorithm statements (`for` loops with constant ranges are unrolled).
    pub(crate) fn translate_statements(
        &mut self,
        stmts: &[ast::Statement],
        scope: Scope,
        iters: &Iters,
        in_function: bool,
    ) -> Result<Vec<flat::Statement>, Diagnostic> {
        let mut out = Vec::new();
        for s in stmts {
            self.translate_statement(s, scope, iters, in_function, &mut out)?;
        }
        Ok(out)
    }

    fn translate_statement(
        &mut self,
        s: &ast::Statement,
        scope: Scope,
        iters: &Iters,
        in_function: bool,
        out: &mut Vec<flat::Statement>,
    ) -> Result<(), Diagnostic> {
        let span = s.span;
        match &s.kind {
            StatementKind::Assign { target, value } => {
                if let ExprKind::Tuple(targets) = &target.kind {
                    return self.tuple_assignment(targets, value, scope, iters, span, out);
                }
                for (var, b) in self.assignments(
                    target,
                    value,
                    scope,
                    iters,
                    span,
                    "the target of `:=` must be a variable",
                )? {
                    let v = &self.model.variables[var];
                    let free_parameter = self.in_initial_algorithm
                        && v.variability == flat::Variability::Parameter
                        && v.fixed == Some(false);
                    if !in_function
                        && !free_parameter
                        && matches!(
                            v.variability,
                            flat::Variability::Parameter | flat::Variability::Constant
                        )
                    {
                        return Err(Diagnostic::new(
                            Code::InvalidUse,
                            format!(
                                "`{}` is a parameter and cannot be assigned",
                                self.model.variables[var].name
                            ),
                        )
                        .at(target.span));
                    }
                    out.push(flat::Statement::Assign {
                        var,
                        value: b,
                        origin: self.origin(span, scope),
                    });
                }
            }
            StatementKind::Call { func, args } => {
                let name = call_name(func);
                match name.as_str() {
                    "assert" => {
                        let (c, m, w) = self.assert_args(args, scope, iters, span)?;
                        out.push(flat::Statement::Assert {
                            condition: c,
                            message: m,
                            warning: w,
                            origin: self.origin(span, scope),
                        });
                    }
                    "terminate" => {
                        let vals = self.positional("terminate", args, 1, 1, scope, iters, span)?;
                        let m = self.expect_scalar(&vals[0], "the message", span)?;
                        out.push(flat::Statement::Terminate {
                            message: m,
                            origin: self.origin(span, scope),
                        });
                    }
                    "reinit" => {
                        let vals = self.positional("reinit", args, 2, 2, scope, iters, span)?;
                        let x = self.expect_scalar(&vals[0], "reinit's variable", span)?;
                        let v = self.expect_scalar(&vals[1], "reinit's value", span)?;
                        let Expr::Var(var) = x else {
                            return Err(Diagnostic::new(
                                Code::BadArguments,
                                "the first argument of `reinit` must be a state variable",
                            )
                            .at(span));
                        };
                        out.push(flat::Statement::Reinit {
                            var,
                            value: v,
                            origin: self.origin(span, scope),
                        });
                    }
                    _ => return self.function_statement(func, args, scope, iters, span, out),
                }
            }
            StatementKind::If {
                branches,
                otherwise,
            } => {
                let mut br = Vec::new();
                let mut taken = None;
                for (c, body) in branches {
                    let cv = self.translate(c, scope, iters)?;
                    let cond = self.expect_scalar(&cv, "an `if` condition", c.span)?;
                    self.expect_boolean(&cond, "an `if` condition", c.span)?;
                    // In a function, a condition on constants and on inputs the instance was
                    // made for (`order == 4`) is decided here: the other branches may index
                    // arrays that this instance sizes smaller.
                    if in_function {
                        match self.eval_flat(&cond) {
                            Ok(Value::Bool(false)) => continue,
                            Ok(Value::Bool(true)) => {
                                taken = Some(body);
                                break;
                            }
                            _ => {}
                        }
                    }
                    br.push((
                        cond,
                        self.translate_statements(body, scope, iters, in_function)?,
                    ));
                }
                let other = self.translate_statements(
                    taken.map_or(otherwise.as_slice(), |b| b.as_slice()),
                    scope,
                    iters,
                    in_function,
                )?;
                if br.is_empty() {
                    out.extend(other);
                } else {
                    out.push(flat::Statement::If {
                        branches: br,
                        otherwise: other,
                    });
                }
            }
            StatementKind::For { indices, body } => {
                let indices = super::implicit_range::fill(
                    indices,
                    super::implicit_range::Body::Statements(body),
                );
                self.for_each_iteration(&indices, scope, iters, span, &mut |f, it| {
                    for b in body {
                        f.translate_statement(b, scope, it, in_function, out)?;
                    }
                    Ok(())
                })?;
            }
            StatementKind::While { condition, body } => {
                let cv = self.translate(condition, scope, iters)?;
                let cond = self.expect_scalar(&cv, "a `while` condition", condition.span)?;
                let body = self.translate_statements(body, scope, iters, in_function)?;
                out.push(flat::Statement::While {
                    condition: cond,
                    body,
                });
            }
            StatementKind::When { branches } => {
                let mut br = Vec::new();
                for (c, body) in branches {
                    let cond = self.when_condition(c, scope, iters)?;
                    br.push((
                        cond,
                        self.translate_statements(body, scope, iters, in_function)?,
                    ));
                }
                out.push(flat::Statement::When { branches: br });
            }
            StatementKind::Break => out.push(flat::Statement::Break),
            StatementKind::Return => out.push(flat::Statement::Return),
        }
        Ok(())
    }

    /// `target = value` element by element: each target element must be a variable and
    /// take the value's type (shared by `when` equations and `:=`).
    fn assignments(
        &mut self,
        target: &ast::Expr,
        value: &ast::Expr,
        scope: Scope,
        iters: &Iters,
        span: Span,
        not_variable: &str,
    ) -> Result<Vec<(usize, Expr)>, Diagnostic> {
        let l = self.translate(target, scope, iters)?;
        let r = self.translate(value, scope, iters)?;
        if l.dims() != r.dims() {
            return Err(Diagnostic::new(
                Code::TypeMismatch,
                format!(
                    "cannot assign a value of size {} to a target of size {}",
                    show_dims(&r.dims()),
                    show_dims(&l.dims())
                ),
            )
            .at(span));
        }
        let mut out = Vec::new();
        for (a, b) in l.into_elements().into_iter().zip(r.into_elements()) {
            let Expr::Var(var) = a else {
                return Err(Diagnostic::new(Code::InvalidUse, not_variable).at(target.span));
            };
            self.check_assign_type(var, &b, span)?;
            out.push((var, b));
        }
        Ok(out)
    }
}

/// The dotted name of a called function (`assert`, `Modelica.Math.sin`).
fn call_name(func: &ast::ComponentRef) -> String {
    func.parts
        .iter()
        .map(|p| p.ident.name.as_str())
        .collect::<Vec<_>>()
        .join(".")
}
