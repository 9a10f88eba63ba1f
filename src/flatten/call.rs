//! Function calls in expressions: built-in operators, array functions and user functions.

use crate::ast::{self, BinOp};
use crate::diagnostics::{Code, Diagnostic, Span};
use crate::flat::{Builtin, Expr, Value};

use super::expr::{map_builtin, show_dims, stack, Val};
use super::function::function_name;
use super::{Flattener, Scope};

type Iters = [(String, Value)];

fn bad_args(name: &str, what: &str, span: Span) -> Diagnostic {
    Diagnostic::new(Code::BadArguments, format!("`{name}` {what}")).at(span)
}

impl<'a> Flattener<'a> {
    pub(crate) fn translate_call(
        &mut self,
        func: &ast::ComponentRef,
        args: &ast::FunctionArgs,
        scope: Scope,
        iters: &Iters,
        span: Span,
    ) -> Result<Val, Diagnostic> {
        let names: Vec<&str> = func.parts.iter().map(|p| p.ident.name.as_str()).collect();
        let short = match names.as_slice() {
            [one] => Some(*one),
            ["Modelica", "Math", f] => Some(*f),
            _ => None,
        };
        if let Some(name) = short {
            if let Some(v) = self.array_function(name, args, scope, iters, span)? {
                return Ok(v);
            }
            if let Some(b) = builtin_for(name) {
                return self.builtin_call(name, b, args, scope, iters, span);
            }
            if matches!(name, "assert" | "reinit" | "terminate") {
                return Err(Diagnostic::new(
                    Code::InvalidUse,
                    format!("`{name}` is a statement, not a value"),
                )
                .at(span)
                .with_help(format!("write `{name}(...);` as an equation of its own")));
            }
            if name == "String" {
                // The formatting arguments (significantDigits, minimumLength, leftJustified,
                // format) only shape message text; the value is what matters here.
                let Some(first) = args.positional.first() else {
                    return Err(bad_args(name, "needs the value to convert", span));
                };
                let v = self.translate(first, scope, iters)?;
                let x = self.expect_scalar(&v, "the argument of String", span)?;
                return Ok(Val::S(Expr::Call {
                    name: "String".into(),
                    args: vec![x],
                    output: 0,
                }));
            }
        }
        if let Some((name, b)) = self.external_builtin(func, scope) {
            return self.builtin_call(&name, b, args, scope, iters, span);
        }
        let call = self.user_call(func, args, scope, iters, span)?;
        call.output(0).ok_or_else(|| {
            Diagnostic::new(
                Code::InvalidUse,
                "this function has no output to use as a value",
            )
            .at(span)
        })
    }

    /// The external clause of the function `func` names, if it is one.
    pub(crate) fn external_clause(
        &mut self,
        func: &ast::ComponentRef,
        scope: Scope,
    ) -> Option<ast::External> {
        let name = function_name(func);
        let class = self.lookup_class_scoped(scope, &name).ok()?;
        let def = self.lib.get(class).def.clone();
        let ast::ClassBody::Long(l) = &def.body else {
            return None;
        };
        l.sections.iter().find_map(|s| match s {
            ast::Section::External(e) => {
                let mut e = (**e).clone();
                if e.function.is_none() {
                    e.function = Some(def.name.clone());
                }
                Some(e)
            }
            _ => None,
        })
    }

    /// A function declared `external "builtin"` (`Modelica.Math.sin`) that is one of the
    /// built-in mathematical functions: (its name, the built-in).
    fn external_builtin(
        &mut self,
        func: &ast::ComponentRef,
        scope: Scope,
    ) -> Option<(String, Builtin)> {
        let ext = self.external_clause(func, scope)?;
        if ext.language.as_deref() != Some("builtin") {
            return None;
        }
        let name = ext.function?.name;
        let b = builtin_for(&name)?;
        matches!(
            b,
            Builtin::Sin
                | Builtin::Cos
                | Builtin::Tan
                | Builtin::Asin
                | Builtin::Acos
                | Builtin::Atan
                | Builtin::Atan2
                | Builtin::Sinh
                | Builtin::Cosh
                | Builtin::Tanh
                | Builtin::Exp
                | Builtin::Log
                | Builtin::Log10
                | Builtin::Sqrt
                | Builtin::Abs
                | Builtin::Sign
                | Builtin::Floor
                | Builtin::Ceil
                | Builtin::Min
                | Builtin::Max
        )
        .then_some((name, b))
    }

    /// Translate positional arguments (no named ones), checking their count.
    pub(crate) fn positional(
        &mut self,
        name: &str,
        args: &ast::FunctionArgs,
        min: usize,
        max: usize,
        scope: Scope,
        iters: &Iters,
        span: Span,
    ) -> Result<Vec<Val>, Diagnostic> {
        if !args.named.is_empty() {
            return Err(bad_args(
                name,
                "takes no named arguments",
                args.named[0].name.span,
            ));
        }
        if !args.iterators.is_empty() {
            return Err(bad_args(name, "takes no iterators", span));
        }
        let n = args.positional.len();
        if n < min || n > max {
            let want = if min == max {
                format!("{min}")
            } else {
                format!("{min} to {max}")
            };
            return Err(bad_args(
                name,
                &format!("takes {want} argument(s), but {n} were given"),
                span,
            ));
        }
        args.positional
            .iter()
            .map(|a| self.translate(a, scope, iters))
            .collect()
    }

    fn builtin_call(
        &mut self,
        name: &str,
        b: Builtin,
        args: &ast::FunctionArgs,
        scope: Scope,
        iters: &Iters,
        span: Span,
    ) -> Result<Val, Diagnostic> {
        if b == Builtin::Homotopy {
            // homotopy(actual = a, simplified = s), positional or named.
            let mut actual = args.positional.first().cloned();
            let mut simplified = args.positional.get(1).cloned();
            for na in &args.named {
                match na.name.name.as_str() {
                    "actual" => actual = Some(na.value.clone()),
                    "simplified" => simplified = Some(na.value.clone()),
                    other => {
                        return Err(bad_args(
                            name,
                            &format!("has no argument `{other}`"),
                            na.name.span,
                        ))
                    }
                }
            }
            let (Some(a), Some(s)) = (actual, simplified) else {
                return Err(bad_args(name, "needs `actual` and `simplified`", span));
            };
            let a = self.translate(&a, scope, iters)?;
            let s = self.translate(&s, scope, iters)?;
            return zip2(a, s, span, |x, y| {
                Expr::Builtin(Builtin::Homotopy, vec![x, y])
            });
        }
        let (min, max) = b.arity();
        let (min, max) = match b {
            Builtin::Sample => (2, 2),
            _ => (min, max),
        };
        let vals = self.positional(name, args, min, max, scope, iters, span)?;
        match b {
            Builtin::Pre | Builtin::Edge | Builtin::Change => {
                for v in vals[0].clone().into_elements() {
                    if !matches!(v, Expr::Var(_)) {
                        return Err(bad_args(name, "needs a variable as its argument", span));
                    }
                }
                Ok(map_builtin(b, vals[0].clone()))
            }
            Builtin::Der => Ok(map_builtin(b, vals[0].clone())),
            Builtin::Smooth => {
                let order = self.expect_scalar(&vals[0], "the order of smooth", span)?;
                let v = vals[1].clone();
                Ok(match v {
                    Val::S(e) => Val::S(Expr::Builtin(b, vec![order, e])),
                    Val::A(d, xs) => Val::A(
                        d,
                        xs.into_iter()
                            .map(|e| Expr::Builtin(b, vec![order.clone(), e]))
                            .collect(),
                    ),
                })
            }
            _ if b.is_elementwise() && vals.len() == 1 => Ok(map_builtin(b, vals[0].clone())),
            _ => {
                let mut scalars = Vec::new();
                for v in &vals {
                    scalars.push(self.expect_scalar(
                        v,
                        &format!("an argument of `{name}`"),
                        span,
                    )?);
                }
                Ok(Val::S(Expr::Builtin(b, scalars)))
            }
        }
    }

    /// The terms a reduction (`sum`, `product`, `min`, `max`) combines: the elements of its
    /// array argument, or the body evaluated once per iteration (`sum(e for i in r)`).
    fn reduction_terms(
        &mut self,
        name: &str,
        args: &ast::FunctionArgs,
        scope: Scope,
        iters: &Iters,
        span: Span,
    ) -> Result<Vec<Expr>, Diagnostic> {
        if args.iterators.is_empty() {
            return Ok(self
                .positional(name, args, 1, 1, scope, iters, span)?
                .remove(0)
                .into_elements());
        }
        let body = args
            .positional
            .first()
            .ok_or_else(|| bad_args(name, "needs an expression", span))?;
        let mut out = Vec::new();
        let iterators =
            super::implicit_range::fill(&args.iterators, super::implicit_range::Body::Expr(body));
        self.for_each_iteration(&iterators, scope, iters, span, &mut |f, it| {
            let v = f.translate(body, scope, it)?;
            out.push(f.expect_scalar(&v, "a reduction term", span)?);
            Ok(())
        })?;
        Ok(out)
    }

    /// Array functions (`size`, `sum`, `cross`, ...); `None` if `name` is not one.
    fn array_function(
        &mut self,
        name: &str,
        args: &ast::FunctionArgs,
        scope: Scope,
        iters: &Iters,
        span: Span,
    ) -> Result<Option<Val>, Diagnostic> {
        let v = match name {
            "size" => {
                let vals = self.positional(name, args, 1, 2, scope, iters, span)?;
                let dims = vals[0].dims();
                if vals.len() == 1 {
                    Val::A(
                        vec![dims.len()],
                        dims.iter().map(|d| Expr::Integer(*d as i64)).collect(),
                    )
                } else {
                    let k = self.expect_scalar(&vals[1], "the dimension of size", span)?;
                    let k = self.eval_flat(&k).map_err(|e| self.eval_error(e, span))?;
                    let k = k.as_i64().unwrap_or(0);
                    match usize::try_from(k)
                        .ok()
                        .and_then(|k| k.checked_sub(1))
                        .and_then(|k| dims.get(k))
                    {
                        Some(d) => Val::S(Expr::Integer(*d as i64)),
                        None => {
                            return Err(bad_args(
                                name,
                                &format!(
                                    "dimension {k} does not exist for an array of size {}",
                                    show_dims(&dims)
                                ),
                                span,
                            ))
                        }
                    }
                }
            }
            "ndims" => {
                let vals = self.positional(name, args, 1, 1, scope, iters, span)?;
                Val::S(Expr::Integer(vals[0].dims().len() as i64))
            }
            "sum" | "product" => {
                let op = if name == "sum" {
                    BinOp::Add
                } else {
                    BinOp::Mul
                };
                let elems = self.reduction_terms(name, args, scope, iters, span)?;
                let unit = if name == "sum" {
                    Expr::Integer(0)
                } else {
                    Expr::Integer(1)
                };
                Val::S(
                    elems
                        .into_iter()
                        .reduce(|a, b| Expr::binary(op, a, b))
                        .unwrap_or(unit),
                )
            }
            "min" | "max" if args.positional.len() == 1 || !args.iterators.is_empty() => {
                let b = if name == "min" {
                    Builtin::Min
                } else {
                    Builtin::Max
                };
                let elems = self.reduction_terms(name, args, scope, iters, span)?;
                match elems
                    .into_iter()
                    .reduce(|a, c| Expr::Builtin(b, vec![a, c]))
                {
                    Some(e) => Val::S(e),
                    None => return Err(bad_args(name, "of an empty array is undefined", span)),
                }
            }
            "cross" => {
                let vals = self.positional(name, args, 2, 2, scope, iters, span)?;
                let (a, b) = (vals[0].clone(), vals[1].clone());
                if a.dims() != [3] || b.dims() != [3] {
                    return Err(bad_args(
                        name,
                        &format!(
                            "needs two 3-vectors, got {} and {}",
                            show_dims(&a.dims()),
                            show_dims(&b.dims())
                        ),
                        span,
                    ));
                }
                let (x, y) = (a.into_elements(), b.into_elements());
                let m = |i: usize, j: usize| {
                    Expr::binary(
                        BinOp::Sub,
                        Expr::binary(BinOp::Mul, x[i].clone(), y[j].clone()),
                        Expr::binary(BinOp::Mul, x[j].clone(), y[i].clone()),
                    )
                };
                Val::A(vec![3], vec![m(1, 2), m(2, 0), m(0, 1)])
            }
            "transpose" => {
                let vals = self.positional(name, args, 1, 1, scope, iters, span)?;
                match vals[0].clone() {
                    Val::A(d, xs) if d.len() == 2 => {
                        let (r, c) = (d[0], d[1]);
                        Val::A(
                            vec![c, r],
                            (0..c * r)
                                .map(|k| xs[(k % r) * c + k / r].clone())
                                .collect(),
                        )
                    }
                    v => {
                        return Err(bad_args(
                            name,
                            &format!("needs a matrix, got {}", show_dims(&v.dims())),
                            span,
                        ))
                    }
                }
            }
            "zeros" | "ones" | "fill" => {
                let vals = self.positional(
                    name,
                    args,
                    usize::from(name == "fill") + 1,
                    8,
                    scope,
                    iters,
                    span,
                )?;
                let (fill, sizes) = match name {
                    "zeros" => (Val::S(Expr::Integer(0)), &vals[..]),
                    "ones" => (Val::S(Expr::Integer(1)), &vals[..]),
                    _ => (vals[0].clone(), &vals[1..]),
                };
                let mut dims = Vec::new();
                for s in sizes {
                    let e = self.expect_scalar(s, "a size", span)?;
                    let n = self.eval_flat(&e).map_err(|e| self.eval_error(e, span))?;
                    dims.push(
                        n.as_i64().filter(|n| *n >= 0).ok_or_else(|| {
                            bad_args(name, "needs non-negative Integer sizes", span)
                        })? as usize,
                    );
                }
                let count: usize = dims.iter().product();
                let fill_d = fill.dims();
                let elems = fill.into_elements();
                dims.extend(fill_d);
                Val::A(dims, (0..count).flat_map(|_| elems.clone()).collect())
            }
            "identity" => {
                let vals = self.positional(name, args, 1, 1, scope, iters, span)?;
                let e = self.expect_scalar(&vals[0], "the size", span)?;
                let n = self
                    .eval_flat(&e)
                    .map_err(|e| self.eval_error(e, span))?
                    .as_i64()
                    .unwrap_or(-1);
                let n = usize::try_from(n)
                    .map_err(|_| bad_args(name, "needs a non-negative Integer size", span))?;
                Val::A(
                    vec![n, n],
                    (0..n * n)
                        .map(|k| Expr::Integer(i64::from(k / n == k % n)))
                        .collect(),
                )
            }
            "diagonal" => {
                let vals = self.positional(name, args, 1, 1, scope, iters, span)?;
                let v = vals[0].clone();
                if v.dims().len() != 1 {
                    return Err(bad_args(name, "needs a vector", span));
                }
                let xs = v.into_elements();
                let n = xs.len();
                Val::A(
                    vec![n, n],
                    (0..n * n)
                        .map(|k| {
                            if k / n == k % n {
                                xs[k / n].clone()
                            } else {
                                Expr::Integer(0)
                            }
                        })
                        .collect(),
                )
            }
            "scalar" => {
                let vals = self.positional(name, args, 1, 1, scope, iters, span)?;
                let d = vals[0].dims();
                match vals[0].clone().scalar() {
                    Some(e) => Val::S(e),
                    None => {
                        return Err(bad_args(
                            name,
                            &format!("needs an array with one element, got {}", show_dims(&d)),
                            span,
                        ))
                    }
                }
            }
            "matrix" => {
                // Spec 10.3.3: the first two dimensions kept, any further ones of size 1.
                let vals = self.positional(name, args, 1, 1, scope, iters, span)?;
                let d = vals[0].dims();
                let xs = vals[0].clone().into_elements();
                let dims = match d.as_slice() {
                    [] => vec![1, 1],
                    [n] => vec![*n, 1],
                    [r, c, rest @ ..] if rest.iter().all(|x| *x == 1) => vec![*r, *c],
                    _ => {
                        return Err(bad_args(
                            name,
                            &format!(
                                "needs dimensions beyond the second of size 1, got {}",
                                show_dims(&d)
                            ),
                            span,
                        ))
                    }
                };
                Val::A(dims, xs)
            }
            "vector" => {
                let vals = self.positional(name, args, 1, 1, scope, iters, span)?;
                let xs = vals[0].clone().into_elements();
                Val::A(vec![xs.len()], xs)
            }
            "linspace" => {
                let vals = self.positional(name, args, 3, 3, scope, iters, span)?;
                let mut nums = Vec::new();
                for v in &vals {
                    let e = self.expect_scalar(v, "an argument of linspace", span)?;
                    nums.push(e);
                }
                let n = self
                    .eval_flat(&nums[2])
                    .map_err(|e| self.eval_error(e, span))?
                    .as_i64()
                    .unwrap_or(0);
                if n < 2 {
                    return Err(bad_args(name, "needs n >= 2", span));
                }
                let (a, b) = (nums[0].clone(), nums[1].clone());
                let items = (0..n)
                    .map(|i| {
                        Expr::binary(
                            BinOp::Add,
                            a.clone(),
                            Expr::binary(
                                BinOp::Mul,
                                Expr::binary(BinOp::Sub, b.clone(), a.clone()),
                                Expr::Real(i as f64 / (n - 1) as f64),
                            ),
                        )
                    })
                    .collect();
                Val::A(vec![n as usize], items)
            }
            "skew" => {
                let vals = self.positional(name, args, 1, 1, scope, iters, span)?;
                if vals[0].dims() != [3] {
                    return Err(bad_args(name, "needs a 3-vector", span));
                }
                let x = vals[0].clone().into_elements();
                let z = || Expr::Integer(0);
                let n = |e: &Expr| Expr::negate(e.clone());
                Val::A(
                    vec![3, 3],
                    vec![
                        z(),
                        n(&x[2]),
                        x[1].clone(),
                        x[2].clone(),
                        z(),
                        n(&x[0]),
                        n(&x[1]),
                        x[0].clone(),
                        z(),
                    ],
                )
            }
            "cat" => {
                let vals = self.positional(name, args, 2, 64, scope, iters, span)?;
                let k = self.expect_scalar(&vals[0], "the dimension of cat", span)?;
                let k = self
                    .eval_flat(&k)
                    .map_err(|e| self.eval_error(e, span))?
                    .as_i64()
                    .unwrap_or(0);
                let parts: Vec<(Vec<usize>, Vec<Expr>)> = vals[1..]
                    .iter()
                    .map(|v| (v.dims(), v.clone().into_elements()))
                    .collect();
                let Some(dims) = concatenated_dims(&parts, k) else {
                    return Err(bad_args(
                        name,
                        &format!("needs arrays of at least {k} dimension(s) that agree outside dimension {k}"),
                        span,
                    ));
                };
                // Row-major: the dimensions before k repeat; each argument contributes its
                // block of the dimensions from k on.
                let k = (k - 1) as usize;
                let outer: usize = dims[..k].iter().product();
                let mut items = Vec::new();
                for o in 0..outer {
                    for (d, elements) in &parts {
                        let block: usize = d[k..].iter().product();
                        items.extend(elements[o * block..(o + 1) * block].iter().cloned());
                    }
                }
                Val::A(dims, items)
            }
            _ => return Ok(None),
        };
        let _ = stack;
        Ok(Some(v))
    }
}

/// Combine two equally shaped values element by element.
fn zip2(a: Val, b: Val, span: Span, f: impl Fn(Expr, Expr) -> Expr) -> Result<Val, Diagnostic> {
    match (a, b) {
        (Val::S(x), Val::S(y)) => Ok(Val::S(f(x, y))),
        (Val::A(da, xs), Val::A(db, ys)) if da == db => Ok(Val::A(
            da,
            xs.into_iter().zip(ys).map(|(x, y)| f(x, y)).collect(),
        )),
        (a, b) => Err(Diagnostic::new(
            Code::TypeMismatch,
            format!(
                "sizes {} and {} do not match",
                show_dims(&a.dims()),
                show_dims(&b.dims())
            ),
        )
        .at(span)),
    }
}

/// The built-in a (short) function name denotes.
fn builtin_for(name: &str) -> Option<Builtin> {
    match name {
        "Integer" => Some(Builtin::IntegerOf),
        "ceil" | "floor" | "integer" => Builtin::from_name(name),
        other => Builtin::from_name(other),
    }
}

/// The sizes of `cat(k, parts...)`: the parts' sizes with dimension k summed, or `None`
/// when k is out of range or the parts disagree elsewhere.
fn concatenated_dims(parts: &[(Vec<usize>, Vec<Expr>)], k: i64) -> Option<Vec<usize>> {
    let k = usize::try_from(k).ok()?.checked_sub(1)?;
    let (first, _) = parts.first()?;
    if k >= first.len() {
        return None;
    }
    let mut dims = first.clone();
    dims[k] = 0;
    for (d, _) in parts {
        if d.len() != first.len() || (0..d.len()).any(|i| i != k && d[i] != first[i]) {
            return None;
        }
        dims[k] += d[k];
    }
    Some(dims)
}
