//! Translating AST expressions in an instance scope into flat scalar expressions.
//!
//! Array expressions are expanded here: a translated expression is a [`Val`], either a
//! scalar or an array of scalars with its sizes, and array operators (element-wise
//! arithmetic, matrix products, `sum`, `cross`, `transpose`, ...) are applied to the
//! elements. Names resolve to instance slots first, then lexically to package constants,
//! which are inlined as values.

use crate::ast::{self, BinOp, ExprKind, UnOp};
use crate::diagnostics::{Code, Diagnostic, Span};
use crate::flat::{Builtin, Expr, Value, Variability};

use super::connect::ref_text;
use super::{unsupported, Flattener, InstKind, Node, Scope, Slot};
use crate::library::Found;

/// A translated expression: a scalar or a row-major array of scalars.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Val {
    S(Expr),
    A(Vec<usize>, Vec<Expr>),
}

impl Val {
    pub fn dims(&self) -> Vec<usize> {
        match self {
            Val::S(_) => vec![],
            Val::A(d, _) => d.clone(),
        }
    }

    pub fn scalar(self) -> Option<Expr> {
        match self {
            Val::S(e) => Some(e),
            Val::A(d, mut items) if d.iter().all(|x| *x == 1) && items.len() == 1 => items.pop(),
            Val::A(..) => None,
        }
    }

    /// The elements in row-major order (one for a scalar).
    pub fn into_elements(self) -> Vec<Expr> {
        match self {
            Val::S(e) => vec![e],
            Val::A(_, items) => items,
        }
    }

    fn map(self, f: &mut impl FnMut(Expr) -> Expr) -> Val {
        match self {
            Val::S(e) => Val::S(f(e)),
            Val::A(d, items) => Val::A(d, items.into_iter().map(f).collect()),
        }
    }
}

fn shape_error(what: &str, a: &[usize], b: &[usize], span: Span) -> Diagnostic {
    Diagnostic::new(
        Code::TypeMismatch,
        format!(
            "{what}: sizes {} and {} do not match",
            show_dims(a),
            show_dims(b)
        ),
    )
    .at(span)
}

pub(crate) fn show_dims(d: &[usize]) -> String {
    if d.is_empty() {
        "scalar".into()
    } else {
        format!(
            "[{}]",
            d.iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )
    }
}

/// What a component reference stands for.
enum Resolved {
    Node(Node),
    Value(Val),
}

/// A resolved subscript: one index or a selection.
enum Sub {
    One(usize),
    Many(Vec<usize>),
}

type Iters = [(String, Value)];

impl<'a> Flattener<'a> {
    /// Translate `e` in `scope`, with `for`-iterator values `iters`.
    pub(crate) fn translate(
        &mut self,
        e: &ast::Expr,
        scope: Scope,
        iters: &Iters,
    ) -> Result<Val, Diagnostic> {
        let span = e.span;
        Ok(match &e.kind {
            ExprKind::Real(x) => Val::S(Expr::Real(*x)),
            ExprKind::Integer(i) => Val::S(Expr::Integer(*i)),
            ExprKind::Bool(b) => Val::S(Expr::Bool(*b)),
            ExprKind::String(s) => Val::S(Expr::String(s.clone())),
            ExprKind::End => match iters.iter().rev().find(|(n, _)| n == "end") {
                Some((_, v)) => Val::S(v.to_expr()),
                None => {
                    return Err(Diagnostic::new(
                        Code::InvalidUse,
                        "`end` can only be used inside a subscript",
                    )
                    .at(span))
                }
            },
            ExprKind::Ref(r) => self.translate_ref(r, scope, iters)?,
            ExprKind::Unary { op, operand } => {
                let v = self.translate(operand, scope, iters)?;
                if *op == UnOp::Not {
                    self.expect_scalar(&v, "`not`", span)?;
                }
                v.map(&mut |x| match (op, x) {
                    (UnOp::Plus | UnOp::ElemPlus, x) => x,
                    (UnOp::Neg | UnOp::ElemNeg, Expr::Real(r)) => Expr::Real(-r),
                    (UnOp::Neg | UnOp::ElemNeg, Expr::Integer(i)) if i != i64::MIN => {
                        Expr::Integer(-i)
                    }
                    (op, x) => Expr::Unary(*op, Box::new(x)),
                })
            }
            ExprKind::Binary { op, lhs, rhs } => {
                let a = self.translate(lhs, scope, iters)?;
                let b = self.translate(rhs, scope, iters)?;
                binary(*op, a, b, span)?
            }
            ExprKind::If {
                branches,
                otherwise,
            } => {
                let mut conds = Vec::new();
                let mut vals = Vec::new();
                for (c_ast, v) in branches {
                    let c = self.translate(c_ast, scope, iters)?;
                    let c = self.expect_scalar(&c, "an `if` condition", span)?;
                    self.expect_boolean(&c, "an `if` condition", c_ast.span)?;
                    // A condition known now selects its branch at once.
                    match self.eval_flat(&c) {
                        Ok(Value::Bool(true)) if conds.is_empty() => {
                            return self.translate(v, scope, iters);
                        }
                        Ok(Value::Bool(false)) => continue,
                        Ok(Value::Bool(true)) | Err(_) => {}
                        Ok(other) => {
                            return Err(Diagnostic::new(
                                Code::TypeMismatch,
                                format!("an `if` condition must be Boolean, not {other}"),
                            )
                            .at(c_ast.span))
                        }
                    }
                    conds.push(c);
                    vals.push(self.translate(v, scope, iters)?);
                }
                let other = self.translate(otherwise, scope, iters)?;
                if conds.is_empty() {
                    return Ok(other);
                }
                let dims = other.dims();
                for v in &vals {
                    if v.dims() != dims {
                        return Err(shape_error(
                            "the branches of this `if` expression",
                            &v.dims(),
                            &dims,
                            span,
                        ));
                    }
                }
                let n = other.clone().into_elements().len();
                let vals: Vec<Vec<Expr>> = vals.into_iter().map(Val::into_elements).collect();
                let other = other.into_elements();
                let items: Vec<Expr> = (0..n)
                    .map(|k| {
                        Expr::If(
                            conds
                                .iter()
                                .cloned()
                                .zip(vals.iter().map(|v| v[k].clone()))
                                .collect(),
                            Box::new(other[k].clone()),
                        )
                    })
                    .collect();
                if dims.is_empty() {
                    Val::S(items.into_iter().next().unwrap_or(Expr::Real(0.0)))
                } else {
                    Val::A(dims, items)
                }
            }
            ExprKind::Range { start, step, stop } => {
                let values = self.range_values(start, step.as_deref(), stop, scope, iters)?;
                Val::A(
                    vec![values.len()],
                    values.iter().map(Value::to_expr).collect(),
                )
            }
            ExprKind::Array(items) => {
                let vals = items
                    .iter()
                    .map(|x| self.translate(x, scope, iters))
                    .collect::<Result<Vec<_>, _>>()?;
                stack(vals, span)?
            }
            ExprKind::ArrayComprehension { body, iterators } => {
                let mut vals = Vec::new();
                let iterators =
                    super::implicit_range::fill(iterators, super::implicit_range::Body::Expr(body));
                self.for_each_iteration(&iterators, scope, iters, span, &mut |f, it| {
                    vals.push(f.translate(body, scope, it)?);
                    Ok(())
                })?;
                stack(vals, span)?
            }
            ExprKind::Matrix(rows) => {
                let mut row_vals = Vec::new();
                for row in rows {
                    let cells = row
                        .iter()
                        .map(|x| self.translate(x, scope, iters))
                        .collect::<Result<Vec<_>, _>>()?;
                    row_vals.push(concat_columns(cells, span)?);
                }
                concat_rows(row_vals, span)?
            }
            ExprKind::Call { func, args } => self.translate_call(func, args, scope, iters, span)?,
            ExprKind::Tuple(items) => {
                if items.len() == 1 {
                    if let Some(Some(x)) = items.first() {
                        return self.translate(x, scope, iters);
                    }
                }
                return Err(Diagnostic::new(
                    Code::InvalidUse,
                    "a parenthesised list is only allowed on the left of a function call equation",
                )
                .at(span));
            }
        })
    }

    /// A condition (`if`, `while`) must be Boolean: `if i then` with an Integer is an
    /// error (spec 11.2.6), not a comparison with zero.
    pub(crate) fn expect_boolean(
        &self,
        e: &Expr,
        what: &str,
        span: Span,
    ) -> Result<(), Diagnostic> {
        let ty = self.type_of(e);
        if ty == crate::flat::ScalarType::Boolean {
            return Ok(());
        }
        Err(Diagnostic::new(
            Code::TypeMismatch,
            format!(
                "{what} must be a Boolean, but this is {} {}",
                if ty.keyword().starts_with(['I', 'E']) {
                    "an"
                } else {
                    "a"
                },
                ty.keyword()
            ),
        )
        .at(span)
        .with_help("compare it: e.g. `if i <> 0 then`"))
    }

    pub(crate) fn expect_scalar(
        &self,
        v: &Val,
        what: &str,
        span: Span,
    ) -> Result<Expr, Diagnostic> {
        v.clone().scalar().ok_or_else(|| {
            Diagnostic::new(
                Code::TypeMismatch,
                format!(
                    "{what} must be a scalar, but this is an array of size {}",
                    show_dims(&v.dims())
                ),
            )
            .at(span)
        })
    }

    /// Values of a range `start:step:stop` (constant).
    pub(crate) fn range_values(
        &mut self,
        start: &ast::Expr,
        step: Option<&ast::Expr>,
        stop: &ast::Expr,
        scope: Scope,
        iters: &Iters,
    ) -> Result<Vec<Value>, Diagnostic> {
        let a = self.eval_expr_iters(start, scope, iters)?;
        let b = self.eval_expr_iters(stop, scope, iters)?;
        let s = match step {
            Some(s) => Some(self.eval_expr_iters(s, scope, iters)?),
            None => None,
        };
        let span = start.span.to(stop.span);
        if let (Some(a), Some(b), true) = (
            a.as_i64(),
            b.as_i64(),
            matches!(
                (&a, &b, &s),
                (
                    Value::Integer(_),
                    Value::Integer(_),
                    None | Some(Value::Integer(_))
                )
            ),
        ) {
            let st = s.as_ref().and_then(Value::as_i64).unwrap_or(1);
            if st == 0 {
                return Err(
                    Diagnostic::new(Code::InvalidUse, "a range step cannot be zero").at(span),
                );
            }
            let n = if (st > 0 && b < a) || (st < 0 && b > a) {
                0
            } else {
                (b - a) / st + 1
            };
            if n > 10_000_000 {
                return Err(Diagnostic::new(
                    Code::InvalidUse,
                    format!("the range has {n} elements, more than oleo expands"),
                )
                .at(span));
            }
            return Ok((0..n).map(|k| Value::Integer(a + k * st)).collect());
        }
        let (Some(a), Some(b)) = (a.as_f64(), b.as_f64()) else {
            return Err(
                Diagnostic::new(Code::TypeMismatch, "range bounds must be numbers").at(span),
            );
        };
        let st = s.as_ref().and_then(Value::as_f64).unwrap_or(1.0);
        if st == 0.0 || !st.is_finite() {
            return Err(Diagnostic::new(
                Code::InvalidUse,
                "a range step must be a non-zero number",
            )
            .at(span));
        }
        let n = ((b - a) / st + 1e-10).floor() + 1.0;
        if n > 1e7 {
            return Err(
                Diagnostic::new(Code::InvalidUse, "the range has too many elements").at(span),
            );
        }
        Ok((0..(n.max(0.0) as i64))
            .map(|k| Value::Real(a + k as f64 * st))
            .collect())
    }

    /// Run `body` once per combination of the iterators' values.
    pub(crate) fn for_each_iteration(
        &mut self,
        indices: &[ast::ForIndex],
        scope: Scope,
        iters: &Iters,
        span: Span,
        body: &mut dyn FnMut(&mut Self, &Iters) -> Result<(), Diagnostic>,
    ) -> Result<(), Diagnostic> {
        let Some((first, rest)) = indices.split_first() else {
            return body(self, iters);
        };
        let Some(range) = &first.range else {
            return Err(Diagnostic::new(
                Code::InvalidUse,
                format!(
                    "the range of `{}` cannot be deduced: the loop uses it as no array's subscript",
                    first.name.name
                ),
            )
            .at(first.name.span)
            .with_help(format!("write the range: `for {} in 1:n`", first.name.name)));
        };
        let values: Vec<Value> = match &range.kind {
            ExprKind::Range { start, step, stop } => {
                self.range_values(start, step.as_deref(), stop, scope, iters)?
            }
            // `for b in Boolean`: the type's values, false before true (spec 11.2.2.1).
            ExprKind::Ref(r)
                if !r.global
                    && r.parts.len() == 1
                    && r.parts[0].subscripts.is_empty()
                    && r.parts[0].ident.name == "Boolean"
                    && !iters.iter().any(|(n, _)| n == "Boolean") =>
            {
                vec![Value::Bool(false), Value::Bool(true)]
            }
            _ => {
                let v = self.translate(range, scope, iters)?;
                if let Val::S(_) = v {
                    return Err(Diagnostic::new(
                        Code::TypeMismatch,
                        format!(
                            "the range of `{}` is a scalar; a `for` range is a vector (spec 11.2.2)",
                            first.name.name
                        ),
                    )
                    .at(range.span)
                    .with_help("write a range such as `1:n` or a vector such as `{1, 2}`"));
                }
                v.into_elements()
                    .iter()
                    .map(|e| {
                        self.eval_flat(e)
                            .map_err(|err| self.eval_error(err, range.span))
                    })
                    .collect::<Result<Vec<_>, _>>()?
            }
        };
        let _ = span;
        for v in values {
            let mut it: Vec<(String, Value)> = iters.to_vec();
            it.push((first.name.name.clone(), v));
            self.for_each_iteration(rest, scope, &it, span, body)?;
        }
        Ok(())
    }

    fn translate_ref(
        &mut self,
        r: &ast::ComponentRef,
        scope: Scope,
        iters: &Iters,
    ) -> Result<Val, Diagnostic> {
        if !r.global && r.parts.len() == 1 && r.parts[0].subscripts.is_empty() {
            let n = &r.parts[0].ident.name;
            if let Some((_, v)) = iters.iter().rev().find(|(k, _)| k == n) {
                return Ok(Val::S(v.to_expr()));
            }
            if n == "time" {
                self.check_time_allowed(scope, r.span)?;
                return Ok(Val::S(Expr::Time));
            }
        }
        let node = match self.resolve_ref(r, scope, iters) {
            Ok(Resolved::Node(n)) => n,
            Ok(Resolved::Value(v)) => return Ok(v),
            Err(d) if d.code == Code::NotConstant => {
                return self.dynamic_subscripts(r, scope, iters).unwrap_or(Err(d))
            }
            Err(d) => {
                let names: Vec<String> = r.parts.iter().map(|p| p.ident.name.clone()).collect();
                return match builtin_constant(&names) {
                    Some(v) => Ok(Val::S(Expr::Real(v))),
                    None => Err(d),
                };
            }
        };
        self.node_value(&node, r)
    }

    /// `x[i]` with an index known only while simulating (a loop counter in a function, a
    /// discrete mode): the element chosen by comparing the index with each position.
    /// `None` when the reference is not of that form (the caller reports the original
    /// error).
    fn dynamic_subscripts(
        &mut self,
        r: &ast::ComponentRef,
        scope: Scope,
        iters: &Iters,
    ) -> Option<Result<Val, Diagnostic>> {
        let (last, head) = r.parts.split_last()?;
        if last.subscripts.is_empty() || head.iter().any(|p| !p.subscripts.is_empty()) {
            return None;
        }
        let mut bare = r.clone();
        if let Some(p) = bare.parts.last_mut() {
            p.subscripts.clear();
        }
        let whole = match self.resolve_ref(&bare, scope, iters) {
            Ok(Resolved::Node(n)) => self.node_value(&n, &bare),
            Ok(Resolved::Value(v)) => Ok(v),
            Err(e) => Err(e),
        };
        let whole = match whole {
            Ok(v) => v,
            Err(e) => return Some(Err(e)),
        };
        Some(self.select_dynamic(whole, &last.subscripts, scope, iters, last.ident.span))
    }

    fn select_dynamic(
        &mut self,
        whole: Val,
        subs: &[ast::Subscript],
        scope: Scope,
        iters: &Iters,
        span: Span,
    ) -> Result<Val, Diagnostic> {
        let dims = whole.dims();
        let items = whole.into_elements();
        if subs.len() > dims.len() {
            return Err(Diagnostic::new(
                Code::BadSubscript,
                format!(
                    "{} subscripts for an array of {} dimension(s)",
                    subs.len(),
                    dims.len()
                ),
            )
            .at(span));
        }
        // Per dimension: every position (`:` or beyond the subscripts), or one index
        // expression (a constant or one evaluated while simulating).
        let mut chosen: Vec<Option<Expr>> = Vec::new();
        for (k, n) in dims.iter().enumerate() {
            match subs.get(k) {
                None | Some(ast::Subscript::Colon(_)) => chosen.push(None),
                Some(ast::Subscript::Expr(e)) => {
                    let mut it = iters.to_vec();
                    it.push(("end".into(), Value::Integer(*n as i64)));
                    let v = self.translate(e, scope, &it)?;
                    let Some(x) = v.scalar() else {
                        return Err(unsupported(
                            "an array of indices that is known only while simulating",
                            e.span,
                        ));
                    };
                    // A Boolean index selects element 1 (false) or 2 (true).
                    let x = if self.type_of(&x) == crate::flat::ScalarType::Boolean {
                        Expr::If(vec![(x, Expr::Integer(2))], Box::new(Expr::Integer(1)))
                    } else {
                        x
                    };
                    chosen.push(Some(x));
                }
            }
        }
        let mut strides = vec![1; dims.len()];
        for k in (0..dims.len().saturating_sub(1)).rev() {
            strides[k] = strides[k + 1] * dims[k + 1];
        }
        let out_dims: Vec<usize> = dims
            .iter()
            .zip(&chosen)
            .filter(|(_, c)| c.is_none())
            .map(|(n, _)| *n)
            .collect();
        let mut out = Vec::new();
        for free in super::indices(&out_dims) {
            out.push(pick(&items, &dims, &strides, &chosen, &free, 0, 0));
        }
        Ok(if out_dims.is_empty() {
            Val::S(out.pop().unwrap_or(Expr::Real(0.0)))
        } else {
            Val::A(out_dims, out)
        })
    }

    /// The value of a resolved node: variables (constants inlined), or an error for a
    /// structured component.
    pub(crate) fn node_value(
        &mut self,
        node: &Node,
        r: &ast::ComponentRef,
    ) -> Result<Val, Diagnostic> {
        match node {
            Node::Var(v) => Ok(Val::S(self.var_expr(*v, r.span)?)),
            Node::Inst(i) => {
                let path = self.instances[*i].path.clone();
                Err(Diagnostic::new(
                    Code::InvalidUse,
                    format!("`{path}` is a component, not a value"),
                )
                .at(r.span)
                .with_help("refer to one of its variables, e.g. `a.x` instead of `a`"))
            }
            Node::Array(dims, items) => {
                let mut all_dims = dims.clone();
                let mut elems = Vec::new();
                let mut inner: Option<Vec<usize>> = None;
                for it in items.iter() {
                    let v = self.node_value(it, r)?;
                    let d = v.dims();
                    if let Some(prev) = &inner {
                        if *prev != d {
                            return Err(shape_error("array elements", prev, &d, r.span));
                        }
                    }
                    inner = Some(d);
                    elems.extend(v.into_elements());
                }
                all_dims.extend(inner.unwrap_or_default());
                Ok(Val::A(all_dims, elems))
            }
        }
    }

    /// A variable as an expression: constants and package variables inlined.
    fn var_expr(&mut self, v: usize, span: Span) -> Result<Expr, Diagnostic> {
        let hidden =
            self.meta[v].hidden && self.instances[self.meta[v].owner].kind == InstKind::Package;
        let constant = self.model.variables[v].variability == Variability::Constant;
        if hidden || constant {
            return match self.param_value(v) {
                Ok(val) => Ok(val.to_expr()),
                Err(e) if hidden => Err(self.eval_error(e, span)),
                Err(_) => Ok(Expr::Var(v)),
            };
        }
        Ok(Expr::Var(v))
    }

    /// Resolve a component reference to a node (instance slots, then package constants).
    pub(crate) fn resolve_node(
        &mut self,
        r: &ast::ComponentRef,
        scope: Scope,
        iters: &Iters,
    ) -> Result<Node, Diagnostic> {
        match self.resolve_ref(r, scope, iters)? {
            Resolved::Node(n) => Ok(n),
            Resolved::Value(_) => Err(Diagnostic::new(
                Code::InvalidUse,
                format!("`{}` is a value, not a component", ref_text(r)),
            )
            .at(r.span)),
        }
    }

    /// Resolve a component reference: a node (instance slots, then package constants),
    /// or a value the name stands for (an enumeration literal; an enumeration type, which
    /// as a range or a dimension means all its literals).
    fn resolve_ref(
        &mut self,
        r: &ast::ComponentRef,
        scope: Scope,
        iters: &Iters,
    ) -> Result<Resolved, Diagnostic> {
        let first = &r.parts[0];
        let mut start: Option<(Node, usize)> = None;
        if let (false, Some(inst)) = (r.global, scope.instance) {
            if let Some(n) = self.ensure_slot(inst, &first.ident.name)? {
                start = Some((n, 0));
            } else if self.instances[inst].slots.contains_key(&first.ident.name) {
                return Err(Diagnostic::new(
                    Code::InvalidUse,
                    format!(
                        "`{}` is a conditional component that is disabled here",
                        first.ident.name
                    ),
                )
                .at(r.span));
            }
        }
        if start.is_none() {
            let names: Vec<String> = r.parts.iter().map(|p| p.ident.name.clone()).collect();
            let found = self.lookup_scoped(scope, r.global, &names);
            match found {
                Ok(Found::Component { owner, name, rest }) => {
                    let pkg = self.package_instance(owner)?;
                    let consumed = names.len() - rest.len() - 1;
                    for p in &r.parts[..consumed] {
                        if !p.subscripts.is_empty() {
                            return Err(Diagnostic::new(
                                Code::BadSubscript,
                                format!("`{}` is a class and cannot be subscripted", p.ident.name),
                            )
                            .at(p.ident.span));
                        }
                    }
                    match self.ensure_slot(pkg, &name)? {
                        Some(n) => start = Some((n, consumed)),
                        None => {
                            return Err(Diagnostic::new(
                                Code::UnknownName,
                                format!("`{name}` is not available"),
                            )
                            .at(r.span))
                        }
                    }
                }
                Ok(Found::EnumLiteral { index, .. }) => {
                    self.no_class_subscripts(r)?;
                    return Ok(Resolved::Value(Val::S(Expr::Integer(index as i64))));
                }
                Ok(Found::Class(c)) if self.lib.enumeration_literals(c).is_some() => {
                    self.no_class_subscripts(r)?;
                    let n = self.lib.enumeration_literals(c).map_or(0, |l| l.len());
                    return Ok(Resolved::Value(Val::A(
                        vec![n],
                        (1..=n as i64).map(Expr::Integer).collect(),
                    )));
                }
                Ok(Found::Class(c)) => {
                    let full = self.lib.get(c).full_name.clone();
                    return Err(Diagnostic::new(
                        Code::InvalidUse,
                        format!("`{full}` is a class, not a value"),
                    )
                    .at(r.span));
                }
                Err(d) if d.code == Code::UnknownClass => return Err(self.unknown_name(r, scope)),
                Err(mut d) => {
                    if let Some(s) = d.span.take() {
                        d = d.also(s, "found here");
                    }
                    return Err(d.at(r.span));
                }
            }
        }
        let Some((mut node, idx)) = start else {
            return Err(self.unknown_name(r, scope));
        };
        node = self.apply_subscripts(
            node,
            &r.parts[idx].subscripts,
            scope,
            iters,
            r.parts[idx].ident.span,
        )?;
        for p in &r.parts[idx + 1..] {
            self.check_member_visible(&node, p)?;
            node = self.member_node(node, p)?;
            node = self.apply_subscripts(node, &p.subscripts, scope, iters, p.ident.span)?;
        }
        Ok(Resolved::Node(node))
    }

    /// An enumeration literal or type named through classes: none may be subscripted.
    fn no_class_subscripts(&self, r: &ast::ComponentRef) -> Result<(), Diagnostic> {
        match r.parts.iter().find(|p| !p.subscripts.is_empty()) {
            Some(p) => Err(Diagnostic::new(
                Code::BadSubscript,
                format!("`{}` is a class and cannot be subscripted", p.ident.name),
            )
            .at(p.ident.span)),
            None => Ok(()),
        }
    }

    fn unknown_name(&self, r: &ast::ComponentRef, scope: Scope) -> Diagnostic {
        let name = r.parts[0].ident.name.clone();
        let mut d = Diagnostic::new(Code::UnknownName, format!("unknown name `{name}`"))
            .at(r.parts[0].ident.span);
        if let Some(inst) = scope.instance {
            let cands = self.instances[inst]
                .slots
                .keys()
                .cloned()
                .collect::<Vec<_>>();
            if let Some(s) = crate::library::closest(&name, cands.into_iter()) {
                d = d.with_help(format!("did you mean `{s}`?"));
            } else {
                d = d.with_help("declare it, or check the spelling");
            }
        }
        d
    }

    /// `time` is not available in a function, record or connector (spec 3.6.7).
    fn check_time_allowed(&self, scope: Scope, at: Span) -> Result<(), Diagnostic> {
        let def = &self.lib.get(scope.class).def;
        if !matches!(
            def.kind,
            ast::ClassKind::Function
                | ast::ClassKind::OperatorFunction
                | ast::ClassKind::Record
                | ast::ClassKind::OperatorRecord
                | ast::ClassKind::Connector
                | ast::ClassKind::ExpandableConnector
        ) {
            return Ok(());
        }
        Err(Diagnostic::new(
            Code::InvalidUse,
            format!(
                "`time` cannot be used in the {} `{}`",
                def.kind.keyword(),
                def.name.name
            ),
        )
        .at(at)
        .with_help(if matches!(def.kind, ast::ClassKind::Function | ast::ClassKind::OperatorFunction) {
            "pass the time as an input of the function (spec 3.6.7)"
        } else {
            "bind the element to `time` where the component is declared, in a model (spec 3.6.7)"
        }))
    }

    /// `a.x` with `x` protected in `a`'s class: not accessible by dot notation (spec 4.1).
    fn check_member_visible(&self, node: &Node, p: &ast::RefPart) -> Result<(), Diagnostic> {
        let inst = match node {
            Node::Inst(i) => *i,
            Node::Array(_, items) => match items.first() {
                Some(Node::Inst(i)) => *i,
                _ => return Ok(()),
            },
            Node::Var(_) => return Ok(()),
        };
        let name = &p.ident.name;
        if !self.instances[inst].protected.contains(name) {
            return Ok(());
        }
        let path = self.instances[inst].path.clone();
        let mut d = Diagnostic::new(
            Code::InvalidUse,
            format!("`{name}` is protected in `{path}` and cannot be accessed as `{path}.{name}`"),
        )
        .at(p.ident.span)
        .with_help(format!(
            "protected elements are only visible inside their class, by their simple name (spec 4.1); make `{name}` public in the class of `{path}`, or give that class a public output for it"
        ));
        if let Some(Slot::Pending(decl)) = self.instances[inst].slots.get(name) {
            d = d.also(decl.comp.name.span, "declared protected here");
        }
        Err(d)
    }

    /// Select member `p` of a node (mapping over arrays of instances).
    fn member_node(&mut self, node: Node, p: &ast::RefPart) -> Result<Node, Diagnostic> {
        match node {
            Node::Inst(i) => match self.ensure_slot(i, &p.ident.name)? {
                Some(n) => Ok(n),
                None => {
                    let path = self.instances[i].path.clone();
                    let cands = self.instances[i].slots.keys().cloned().collect::<Vec<_>>();
                    let mut d = Diagnostic::new(
                        Code::UnknownName,
                        format!("`{path}` has no element `{}`", p.ident.name),
                    )
                    .at(p.ident.span);
                    if let Some(s) = crate::library::closest(&p.ident.name, cands.into_iter()) {
                        d = d.with_help(format!("did you mean `{s}`?"));
                    }
                    Err(d)
                }
            },
            Node::Array(dims, items) => {
                let items = items
                    .iter()
                    .map(|n| self.member_node(n.clone(), p))
                    .collect::<Result<Vec<_>, _>>()?;
                Ok(Node::Array(dims, std::rc::Rc::new(items)))
            }
            Node::Var(v) => {
                let name = self.model.variables[v].name.clone();
                Err(Diagnostic::new(
                    Code::UnknownName,
                    format!(
                        "`{name}` is a variable and has no element `{}`",
                        p.ident.name
                    ),
                )
                .at(p.ident.span))
            }
        }
    }

    /// Apply subscripts to an array node.
    pub(crate) fn apply_subscripts(
        &mut self,
        node: Node,
        subs: &[ast::Subscript],
        scope: Scope,
        iters: &Iters,
        span: Span,
    ) -> Result<Node, Diagnostic> {
        if subs.is_empty() {
            return Ok(node);
        }
        let Node::Array(dims, items) = node else {
            return Err(Diagnostic::new(
                Code::BadSubscript,
                "this is not an array and cannot be subscripted",
            )
            .at(span));
        };
        if subs.len() > dims.len() {
            return Err(Diagnostic::new(
                Code::BadSubscript,
                format!(
                    "{} subscripts for an array of {} dimension(s)",
                    subs.len(),
                    dims.len()
                ),
            )
            .at(span));
        }
        let mut sel = Vec::new();
        for (k, s) in subs.iter().enumerate() {
            let n = dims[k];
            sel.push(match s {
                ast::Subscript::Colon(_) => Sub::Many((1..=n).collect()),
                ast::Subscript::Expr(e) => {
                    let mut it = iters.to_vec();
                    it.push(("end".into(), Value::Integer(n as i64)));
                    let v = self.translate(e, scope, &it)?;
                    let vals = v.clone().into_elements();
                    let mut out = Vec::new();
                    for x in &vals {
                        let val = self.eval_flat(x).map_err(|err| self.eval_error(err, e.span))?;
                        // A Boolean subscript indexes a dimension of type Boolean: false, true.
                        let i = match val {
                            Value::Bool(b) => i64::from(b) + 1,
                            _ => val.as_i64().ok_or_else(|| Diagnostic::new(Code::BadSubscript, format!("a subscript must be an Integer, not {val}")).at(e.span))?,
                        };
                        if i < 1 || i as usize > n {
                            return Err(Diagnostic::new(Code::BadSubscript, format!("index {i} is out of bounds: the array has size {n} in dimension {}", k + 1)).at(e.span));
                        }
                        out.push(i as usize);
                    }
                    match v {
                        Val::S(_) => Sub::One(out[0]),
                        Val::A(..) => Sub::Many(out),
                    }
                }
            });
        }
        // Strides of the row-major layout.
        let mut strides = vec![1; dims.len()];
        for k in (0..dims.len().saturating_sub(1)).rev() {
            strides[k] = strides[k + 1] * dims[k + 1];
        }
        let mut picks: Vec<(usize, Vec<usize>)> = vec![(0, vec![])];
        for (k, s) in sel.iter().enumerate() {
            let mut next = Vec::new();
            for (off, shape) in &picks {
                match s {
                    Sub::One(i) => next.push((off + (i - 1) * strides[k], shape.clone())),
                    Sub::Many(is) => {
                        for i in is {
                            let mut sh = shape.clone();
                            sh.push(is.len());
                            next.push((off + (i - 1) * strides[k], sh));
                        }
                    }
                }
            }
            picks = next;
        }
        let mut new_dims: Vec<usize> = sel
            .iter()
            .filter_map(|s| {
                if let Sub::Many(v) = s {
                    Some(v.len())
                } else {
                    None
                }
            })
            .collect();
        let rest = &dims[subs.len()..];
        let block: usize = rest.iter().product();
        let mut out = Vec::new();
        for (off, _) in &picks {
            for j in 0..block {
                if let Some(n) = items.get(off + j) {
                    out.push(n.clone());
                }
            }
        }
        new_dims.extend_from_slice(rest);
        if new_dims.is_empty() {
            return out
                .pop()
                .ok_or_else(|| Diagnostic::new(Code::BadSubscript, "empty selection").at(span));
        }
        Ok(Node::Array(new_dims, std::rc::Rc::new(out)))
    }
}

/// `Modelica.Constants` values used when no Modelica library is on the path.
pub(crate) fn builtin_constant(names: &[String]) -> Option<f64> {
    let n: Vec<&str> = names.iter().map(String::as_str).collect();
    let last = match n.as_slice() {
        ["Modelica", "Constants", x] => *x,
        _ => return None,
    };
    Some(match last {
        "pi" => std::f64::consts::PI,
        "e" => std::f64::consts::E,
        "g_n" => 9.80665,
        "eps" => f64::EPSILON,
        "small" => 1e-60,
        "inf" => 1e60,
        "R" => 8.314462618,
        "sigma" => 5.670374419e-8,
        "mu_0" => 1.25663706212e-6,
        "epsilon_0" => 8.8541878128e-12,
        "c" => 299792458.0,
        "k" => 1.380649e-23,
        "N_A" => 6.02214076e23,
        "T_zero" => -273.15,
        "D2R" => std::f64::consts::PI / 180.0,
        "R2D" => 180.0 / std::f64::consts::PI,
        _ => return None,
    })
}

/// Element-wise or matrix binary operation on translated values.
pub(crate) fn binary(op: BinOp, a: Val, b: Val, span: Span) -> Result<Val, Diagnostic> {
    use BinOp::*;
    let elementwise = matches!(op, ElemAdd | ElemSub | ElemMul | ElemDiv | ElemPow);
    // After expansion every operation is on scalars: `.*` is `*` between elements.
    let scalar_op = match op {
        ElemAdd => Add,
        ElemSub => Sub,
        ElemMul => Mul,
        ElemDiv => Div,
        ElemPow => Pow,
        o => o,
    };
    let bin = |x: Expr, y: Expr| Expr::binary(scalar_op, x, y);
    match (a, b) {
        (Val::S(x), Val::S(y)) => Ok(Val::S(bin(x, y))),
        (Val::A(d, xs), Val::S(y)) if elementwise || matches!(op, Mul | Div) => Ok(Val::A(
            d,
            xs.into_iter().map(|x| bin(x, y.clone())).collect(),
        )),
        (Val::S(x), Val::A(d, ys)) if elementwise || op == Mul => Ok(Val::A(
            d,
            ys.into_iter().map(|y| bin(x.clone(), y)).collect(),
        )),
        (Val::A(da, xs), Val::A(db, ys)) if matches!(op, Add | Sub) || elementwise => {
            if da != db {
                return Err(shape_error(
                    &format!("operands of `{}`", op.symbol()),
                    &da,
                    &db,
                    span,
                ));
            }
            Ok(Val::A(
                da,
                xs.into_iter().zip(ys).map(|(x, y)| bin(x, y)).collect(),
            ))
        }
        (Val::A(da, xs), Val::A(db, ys)) if op == Mul => matmul(&da, xs, &db, ys, span),
        // Matrix power by a literal non-negative Integer (spec 10.6.7): repeated products.
        (Val::A(d, xs), Val::S(Expr::Integer(n)))
            if op == Pow && d.len() == 2 && d[0] == d[1] && n >= 0 =>
        {
            let size = d[0];
            let identity: Vec<Expr> = (0..size * size)
                .map(|k| Expr::Real(if k / size == k % size { 1.0 } else { 0.0 }))
                .collect();
            let mut result = Val::A(d.clone(), identity);
            for _ in 0..n {
                let Val::A(dr, rs) = result else { break };
                result = matmul(&dr, rs, &d, xs.clone(), span)?;
            }
            Ok(result)
        }
        (a, b) => Err(Diagnostic::new(
            Code::TypeMismatch,
            format!(
                "`{}` cannot combine {} with {}",
                op.symbol(),
                show_dims(&a.dims()),
                show_dims(&b.dims())
            ),
        )
        .at(span)),
    }
}

/// Sum of products, written as a left-to-right chain.
fn dot(terms: impl Iterator<Item = (Expr, Expr)>) -> Expr {
    let mut acc: Option<Expr> = None;
    for (x, y) in terms {
        let p = Expr::binary(BinOp::Mul, x, y);
        acc = Some(match acc {
            None => p,
            Some(a) => Expr::binary(BinOp::Add, a, p),
        });
    }
    acc.unwrap_or(Expr::Real(0.0))
}

fn matmul(
    da: &[usize],
    xs: Vec<Expr>,
    db: &[usize],
    ys: Vec<Expr>,
    span: Span,
) -> Result<Val, Diagnostic> {
    match (da, db) {
        ([n], [m]) if n == m => Ok(Val::S(dot(xs.into_iter().zip(ys)))),
        ([r, c], [m]) if c == m => Ok(Val::A(
            vec![*r],
            (0..*r)
                .map(|i| dot((0..*c).map(|k| (xs[i * c + k].clone(), ys[k].clone()))))
                .collect(),
        )),
        ([m], [r, c]) if m == r => Ok(Val::A(
            vec![*c],
            (0..*c)
                .map(|j| dot((0..*r).map(|k| (xs[k].clone(), ys[k * c + j].clone()))))
                .collect(),
        )),
        ([r, k1], [k2, c]) if k1 == k2 => {
            let mut out = Vec::with_capacity(r * c);
            for i in 0..*r {
                for j in 0..*c {
                    out.push(dot(
                        (0..*k1).map(|k| (xs[i * k1 + k].clone(), ys[k * c + j].clone()))
                    ));
                }
            }
            Ok(Val::A(vec![*r, *c], out))
        }
        _ => Err(shape_error("matrix product", da, db, span)),
    }
}

/// `{a, b, c}`: stack equally sized values along a new first dimension.
pub(crate) fn stack(vals: Vec<Val>, span: Span) -> Result<Val, Diagnostic> {
    let n = vals.len();
    let inner = vals.first().map(Val::dims).unwrap_or_default();
    let mut items = Vec::new();
    for v in vals {
        if v.dims() != inner {
            return Err(shape_error(
                "array constructor elements",
                &inner,
                &v.dims(),
                span,
            ));
        }
        items.extend(v.into_elements());
    }
    let mut dims = vec![n];
    dims.extend(inner);
    Ok(Val::A(dims, items))
}

/// Cells of one matrix row `[a, b, c]`, concatenated along the second dimension.
fn concat_columns(cells: Vec<Val>, span: Span) -> Result<Val, Diagnostic> {
    // Promote scalars to 1x1 and vectors to column matrices.
    let mats: Vec<(usize, usize, Vec<Expr>)> = cells
        .into_iter()
        .map(|c| match c {
            Val::S(e) => Ok((1, 1, vec![e])),
            Val::A(d, xs) if d.len() == 1 => Ok((d[0], 1, xs)),
            Val::A(d, xs) if d.len() == 2 => Ok((d[0], d[1], xs)),
            Val::A(d, _) => Err(Diagnostic::new(
                Code::TypeMismatch,
                format!(
                    "a matrix cell of size {} has too many dimensions",
                    show_dims(&d)
                ),
            )
            .at(span)),
        })
        .collect::<Result<_, _>>()?;
    let rows = mats.first().map(|m| m.0).unwrap_or(0);
    if mats.iter().any(|m| m.0 != rows) {
        return Err(Diagnostic::new(
            Code::TypeMismatch,
            "cells of a matrix row must have the same number of rows",
        )
        .at(span));
    }
    let cols: usize = mats.iter().map(|m| m.1).sum();
    let mut out = Vec::with_capacity(rows * cols);
    for i in 0..rows {
        for (_, c, xs) in &mats {
            for j in 0..*c {
                out.push(xs[i * c + j].clone());
            }
        }
    }
    Ok(Val::A(vec![rows, cols], out))
}

fn concat_rows(rows: Vec<Val>, span: Span) -> Result<Val, Diagnostic> {
    let mut cols = None;
    let mut n = 0;
    let mut out = Vec::new();
    for r in rows {
        let Val::A(d, xs) = r else { continue };
        if *cols.get_or_insert(d[1]) != d[1] {
            return Err(Diagnostic::new(
                Code::TypeMismatch,
                "rows of a matrix must have the same number of columns",
            )
            .at(span));
        }
        n += d[0];
        out.extend(xs);
    }
    Ok(Val::A(vec![n, cols.unwrap_or(0)], out))
}

/// Apply a scalar builtin to every element.
pub(crate) fn map_builtin(b: Builtin, v: Val) -> Val {
    v.map(&mut |x| Expr::Builtin(b, vec![x]))
}

/// The element at the chosen positions: free dimensions take the next index of `free`
/// (1-based), a chosen one branches on its index expression (the last position is the
/// fallback, as an out-of-range index is an error in Modelica anyway).
fn pick(
    items: &[Expr],
    dims: &[usize],
    strides: &[usize],
    chosen: &[Option<Expr>],
    free: &[usize],
    k: usize,
    offset: usize,
) -> Expr {
    if k == dims.len() {
        return items.get(offset).cloned().unwrap_or(Expr::Real(0.0));
    }
    match &chosen[k] {
        None => {
            let i = free.first().copied().unwrap_or(1);
            pick(
                items,
                dims,
                strides,
                chosen,
                &free[1..],
                k + 1,
                offset + (i - 1) * strides[k],
            )
        }
        Some(Expr::Integer(i)) if *i >= 1 && (*i as usize) <= dims[k] => pick(
            items,
            dims,
            strides,
            chosen,
            free,
            k + 1,
            offset + (*i as usize - 1) * strides[k],
        ),
        Some(e) => {
            let n = dims[k];
            let mut branches = Vec::new();
            for i in 1..n {
                let cond = Expr::Builtin(
                    Builtin::NoEvent,
                    vec![Expr::Binary(
                        BinOp::Eq,
                        Box::new(e.clone()),
                        Box::new(Expr::Integer(i as i64)),
                    )],
                );
                branches.push((
                    cond,
                    pick(
                        items,
                        dims,
                        strides,
                        chosen,
                        free,
                        k + 1,
                        offset + (i - 1) * strides[k],
                    ),
                ));
            }
            let last = pick(
                items,
                dims,
                strides,
                chosen,
                free,
                k + 1,
                offset + (n.max(1) - 1) * strides[k],
            );
            if branches.is_empty() {
                last
            } else {
                Expr::If(branches, Box::new(last))
            }
        }
    }
}
