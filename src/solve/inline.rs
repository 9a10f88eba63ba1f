//! Inlining user functions whose bodies are straight-line code (assignments and `if`),
//! so their calls become ordinary expressions: exact symbolic derivatives, and no
//! interpreter in the solver's hot loop. Functions with loops, `while`, `break` or
//! `return`, or that would grow too large, stay calls (see `functions`).
//!
//! A function body does not generate events (Modelica 3.6: only a function annotated
//! `GenerateEvents = true`, section 18.3, does; oleo ignores that annotation): its relations, the
//! conditions of its `if` statements and expressions, and its event-generating
//! built-ins (`floor`, `ceil`, `integer`, `div`, `mod`, `rem`) are wrapped in `noEvent`
//! when inlined, so the inlined expression behaves as the interpreted call does.

use crate::flat::{Builtin, Equation, Expr, FlatModel, Function, Statement, WhenAction};

/// Largest inlined expression, in nodes, before a call is left as a call.
const MAX_NODES: usize = 20_000;
/// Deepest nesting of inlined calls.
const MAX_DEPTH: usize = 16;

/// The model with every inlinable call replaced by its expression.
pub fn inline_functions(m: &FlatModel) -> FlatModel {
    if m.functions.is_empty() {
        return m.clone();
    }
    let mut out = m.clone();
    let f = |e: &mut Expr| rewrite(e, m, 0);
    for eq in out
        .equations
        .iter_mut()
        .chain(out.initial_equations.iter_mut())
    {
        match eq {
            Equation::Equal { lhs, rhs, .. } => {
                f(lhs);
                f(rhs);
            }
            Equation::Assert { condition, .. } => f(condition),
            Equation::When { branches, .. } => {
                for (c, acts) in branches {
                    f(c);
                    for a in acts {
                        match a {
                            WhenAction::Assign { value, .. } | WhenAction::Reinit { value, .. } => {
                                f(value)
                            }
                            WhenAction::Assert { condition, .. } => f(condition),
                            WhenAction::Terminate { .. } => {}
                        }
                    }
                }
            }
        }
    }
    out
}

/// Replace inlinable calls inside `e`, innermost first.
fn rewrite(e: &mut Expr, m: &FlatModel, depth: usize) {
    match e {
        Expr::Call { name, args, output } => {
            for a in args.iter_mut() {
                rewrite(a, m, depth);
            }
            if depth < MAX_DEPTH {
                if let Some(f) = m.functions.get(name.as_str()) {
                    if let Some(mut body) = inline(f, args, *output) {
                        rewrite(&mut body, m, depth + 1);
                        if size(&body) <= MAX_NODES {
                            *e = body;
                        }
                    }
                }
            }
        }
        Expr::Unary(_, a) => rewrite(a, m, depth),
        Expr::Binary(_, a, b) => {
            rewrite(a, m, depth);
            rewrite(b, m, depth);
        }
        Expr::If(br, o) => {
            for (c, x) in br {
                rewrite(c, m, depth);
                rewrite(x, m, depth);
            }
            rewrite(o, m, depth);
        }
        Expr::Builtin(_, args) => args.iter_mut().for_each(|a| rewrite(a, m, depth)),
        _ => {}
    }
}

/// The expression of output `output` of `f` applied to `args`, if `f` is straight-line.
pub fn inline(f: &Function, args: &[Expr], output: usize) -> Option<Expr> {
    if args.len() != f.inputs.len() {
        return None;
    }
    let mut env: Vec<Expr> = vec![Expr::Real(0.0); f.variables.len()];
    for (&i, a) in f.inputs.iter().zip(args) {
        env[i] = a.clone();
    }
    for (i, v) in f.variables.iter().enumerate() {
        if f.inputs.contains(&i) {
            continue;
        }
        if let Some(b) = v.binding.as_ref().or(v.start.as_ref()) {
            env[i] = subst(b, &env);
        }
    }
    exec(&f.body, &mut env)?;
    let out = env.get(*f.outputs.get(output)?)?.clone();
    (size(&out) <= MAX_NODES).then_some(out)
}

/// Execute statements symbolically; `None` for anything but assignments and `if`.
fn exec(stmts: &[Statement], env: &mut [Expr]) -> Option<()> {
    for s in stmts {
        match s {
            Statement::Assign { var, value, .. } => {
                let v = subst(value, env);
                *env.get_mut(*var)? = v;
            }
            Statement::If {
                branches,
                otherwise,
            } => {
                let mut conds = Vec::new();
                let mut envs = Vec::new();
                for (c, body) in branches {
                    conds.push(no_event(subst(c, env)));
                    let mut e = env.to_vec();
                    exec(body, &mut e)?;
                    envs.push(e);
                }
                let mut other = env.to_vec();
                exec(otherwise, &mut other)?;
                for (k, slot) in env.iter_mut().enumerate() {
                    if envs.iter().all(|e| e[k] == other[k]) {
                        *slot = other[k].clone();
                    } else {
                        let br = conds
                            .iter()
                            .cloned()
                            .zip(envs.iter().map(|e| e[k].clone()))
                            .collect();
                        *slot = Expr::If(br, Box::new(other[k].clone()));
                    }
                }
                if env.iter().map(size).sum::<usize>() > MAX_NODES {
                    return None;
                }
            }
            // Asserts in functions guard their domain; the inlined expression keeps the
            // arithmetic (a violated domain shows up as a non-finite residual).
            Statement::Assert { .. } => {}
            _ => return None,
        }
    }
    Some(())
}

/// `noEvent(e)`, without wrapping twice.
fn no_event(e: Expr) -> Expr {
    match e {
        Expr::Builtin(Builtin::NoEvent, _) => e,
        other => Expr::Builtin(Builtin::NoEvent, vec![other]),
    }
}

/// `e` with function-local variables replaced by their current expressions, and the
/// function's own relations and event-generating built-ins under `noEvent` (the
/// substituted arguments keep theirs).
fn subst(e: &Expr, env: &[Expr]) -> Expr {
    use crate::ast::BinOp::{Eq, Ge, Gt, Le, Lt, Ne};
    match e {
        Expr::Var(v) => env.get(*v).cloned().unwrap_or(Expr::Real(f64::NAN)),
        Expr::Unary(op, a) => Expr::Unary(*op, Box::new(subst(a, env))),
        Expr::Binary(op, a, b) => {
            let e = Expr::Binary(*op, Box::new(subst(a, env)), Box::new(subst(b, env)));
            if matches!(op, Lt | Le | Gt | Ge | Eq | Ne) {
                no_event(e)
            } else {
                e
            }
        }
        Expr::Builtin(
            b @ (Builtin::Floor
            | Builtin::Ceil
            | Builtin::IntegerOf
            | Builtin::Div
            | Builtin::Mod
            | Builtin::Rem),
            args,
        ) => no_event(Expr::Builtin(
            *b,
            args.iter().map(|a| subst(a, env)).collect(),
        )),
        Expr::If(br, o) => Expr::If(
            br.iter()
                .map(|(c, x)| (subst(c, env), subst(x, env)))
                .collect(),
            Box::new(subst(o, env)),
        ),
        Expr::Builtin(b, args) => Expr::Builtin(*b, args.iter().map(|a| subst(a, env)).collect()),
        Expr::Call { name, args, output } => Expr::Call {
            name: name.clone(),
            args: args.iter().map(|a| subst(a, env)).collect(),
            output: *output,
        },
        other => other.clone(),
    }
}

/// Number of nodes of an expression tree.
fn size(e: &Expr) -> usize {
    match e {
        Expr::Unary(_, a) => 1 + size(a),
        Expr::Binary(_, a, b) => 1 + size(a) + size(b),
        Expr::If(br, o) => 1 + br.iter().map(|(c, x)| size(c) + size(x)).sum::<usize>() + size(o),
        Expr::Builtin(_, args) | Expr::Call { args, .. } => {
            1 + args.iter().map(size).sum::<usize>()
        }
        _ => 1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ast::BinOp;
    use crate::diagnostics::Span;
    use crate::flat::{Origin, ScalarType, Variable};

    fn var(n: &str) -> Variable {
        Variable::new(n.into(), ScalarType::Real, Span::default())
    }

    /// `y := if x <= 0 then 0 else x*x` (as an if statement) inlines to an if-expression
    /// whose condition is under noEvent; a `while` keeps the call.
    #[test]
    fn straight_line_bodies_inline_and_loops_do_not() {
        let o = Origin::default();
        let f = Function {
            name: "f".into(),
            variables: vec![var("x"), var("y")],
            inputs: vec![0],
            outputs: vec![1],
            body: vec![Statement::If {
                branches: vec![(
                    Expr::binary(BinOp::Le, Expr::Var(0), Expr::Real(0.0)),
                    vec![Statement::Assign {
                        var: 1,
                        value: Expr::Real(0.0),
                        origin: o.clone(),
                    }],
                )],
                otherwise: vec![Statement::Assign {
                    var: 1,
                    value: Expr::binary(BinOp::Mul, Expr::Var(0), Expr::Var(0)),
                    origin: o.clone(),
                }],
            }],
            span: Span::default(),
        };
        let arg = Expr::Time;
        let e = inline(&f, std::slice::from_ref(&arg), 0).unwrap();
        let want = Expr::If(
            vec![(
                Expr::Builtin(
                    Builtin::NoEvent,
                    vec![Expr::binary(BinOp::Le, Expr::Time, Expr::Real(0.0))],
                ),
                Expr::Real(0.0),
            )],
            Box::new(Expr::binary(BinOp::Mul, Expr::Time, Expr::Time)),
        );
        assert_eq!(e, want);
        let mut g = f.clone();
        g.body = vec![Statement::While {
            condition: Expr::Bool(false),
            body: vec![],
        }];
        assert!(inline(&g, &[arg], 0).is_none());
    }
}
