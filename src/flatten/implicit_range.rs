//! `for` iterators without a range (`for i loop x[i] = ...`, `sum(a[i] for i)`): the
//! range is deduced from the arrays the iterator indexes (Modelica 3.6 §10.4.1.2,
//! §11.2.2.2): `i` used as subscript k of `a` ranges over `1:size(a, k)`.

use crate::ast::{
    ComponentRef, Equation, EquationKind, Expr, ExprKind, ForIndex, FunctionArgs, Statement,
    StatementKind, Subscript,
};

/// What a loop body is made of.
pub(crate) enum Body<'a> {
    Equations(&'a [Equation]),
    Statements(&'a [Statement]),
    Expr(&'a Expr),
}

/// The iterators with each missing range filled in from `body`; an iterator whose range
/// cannot be deduced is left without one (the caller reports it).
pub(crate) fn fill(indices: &[ForIndex], body: Body<'_>) -> Vec<ForIndex> {
    let mut refs = Vec::new();
    match body {
        Body::Equations(eqs) => eqs.iter().for_each(|e| equation_refs(e, &mut refs)),
        Body::Statements(ss) => ss.iter().for_each(|s| statement_refs(s, &mut refs)),
        Body::Expr(e) => expr_refs(e, &mut refs),
    }
    indices
        .iter()
        .map(|ix| {
            let mut ix = ix.clone();
            if ix.range.is_none() {
                ix.range = refs.iter().find_map(|r| range_from(r, &ix.name.name));
            }
            ix
        })
        .collect()
}

/// `1:size(a, k)` if `name` is the k-th subscript of a part of `r`.
fn range_from(r: &ComponentRef, name: &str) -> Option<Expr> {
    for (j, part) in r.parts.iter().enumerate() {
        let Some(k) = part.subscripts.iter().position(|s| match s {
            Subscript::Expr(Expr {
                kind: ExprKind::Ref(x),
                ..
            }) => {
                !x.global
                    && x.parts.len() == 1
                    && x.parts[0].subscripts.is_empty()
                    && x.parts[0].ident.name == name
            }
            _ => false,
        }) else {
            continue;
        };
        let mut array = ComponentRef {
            global: r.global,
            parts: r.parts[..=j].to_vec(),
            span: r.span,
        };
        if let Some(last) = array.parts.last_mut() {
            last.subscripts.clear();
        }
        let span = r.span;
        let at = |kind| Expr { kind, span };
        let size = at(ExprKind::Call {
            func: ComponentRef {
                global: false,
                parts: vec![crate::ast::RefPart {
                    ident: crate::ast::Ident {
                        name: "size".into(),
                        span,
                    },
                    subscripts: vec![],
                }],
                span,
            },
            args: FunctionArgs {
                positional: vec![
                    at(ExprKind::Ref(array)),
                    at(ExprKind::Integer(k as i64 + 1)),
                ],
                named: vec![],
                iterators: vec![],
            },
        });
        return Some(at(ExprKind::Range {
            start: Box::new(at(ExprKind::Integer(1))),
            step: None,
            stop: Box::new(size),
        }));
    }
    None
}

fn equation_refs<'a>(eq: &'a Equation, out: &mut Vec<&'a ComponentRef>) {
    match &eq.kind {
        EquationKind::Simple { lhs, rhs } => {
            expr_refs(lhs, out);
            expr_refs(rhs, out);
        }
        EquationKind::Connect { a, b } => {
            out.push(a);
            out.push(b);
        }
        EquationKind::If {
            branches,
            otherwise,
        } => {
            for (c, body) in branches {
                expr_refs(c, out);
                body.iter().for_each(|e| equation_refs(e, out));
            }
            otherwise.iter().for_each(|e| equation_refs(e, out));
        }
        EquationKind::For { body, .. } => body.iter().for_each(|e| equation_refs(e, out)),
        EquationKind::When { branches } => {
            for (c, body) in branches {
                expr_refs(c, out);
                body.iter().for_each(|e| equation_refs(e, out));
            }
        }
        EquationKind::Call { args, .. } => args_refs(args, out),
    }
}

fn statement_refs<'a>(s: &'a Statement, out: &mut Vec<&'a ComponentRef>) {
    match &s.kind {
        StatementKind::Assign { target, value } => {
            expr_refs(target, out);
            expr_refs(value, out);
        }
        StatementKind::Call { args, .. } => args_refs(args, out),
        StatementKind::If {
            branches,
            otherwise,
        } => {
            for (c, body) in branches {
                expr_refs(c, out);
                body.iter().for_each(|b| statement_refs(b, out));
            }
            otherwise.iter().for_each(|b| statement_refs(b, out));
        }
        StatementKind::When { branches } => {
            for (c, body) in branches {
                expr_refs(c, out);
                body.iter().for_each(|b| statement_refs(b, out));
            }
        }
        StatementKind::For { body, .. } => body.iter().for_each(|b| statement_refs(b, out)),
        StatementKind::While { condition, body } => {
            expr_refs(condition, out);
            body.iter().for_each(|b| statement_refs(b, out));
        }
        StatementKind::Break | StatementKind::Return => {}
    }
}

fn args_refs<'a>(args: &'a FunctionArgs, out: &mut Vec<&'a ComponentRef>) {
    args.positional.iter().for_each(|a| expr_refs(a, out));
    args.named.iter().for_each(|a| expr_refs(&a.value, out));
}

/// Every component reference in `e`, subscripts included.
pub(crate) fn expr_refs<'a>(e: &'a Expr, out: &mut Vec<&'a ComponentRef>) {
    match &e.kind {
        ExprKind::Ref(r) => {
            out.push(r);
            for p in &r.parts {
                for s in &p.subscripts {
                    if let Subscript::Expr(x) = s {
                        expr_refs(x, out);
                    }
                }
            }
        }
        ExprKind::Call { args, .. } => args_refs(args, out),
        ExprKind::Binary { lhs, rhs, .. } => {
            expr_refs(lhs, out);
            expr_refs(rhs, out);
        }
        ExprKind::Unary { operand, .. } => expr_refs(operand, out),
        ExprKind::If {
            branches,
            otherwise,
        } => {
            for (c, v) in branches {
                expr_refs(c, out);
                expr_refs(v, out);
            }
            expr_refs(otherwise, out);
        }
        ExprKind::Range { start, step, stop } => {
            expr_refs(start, out);
            if let Some(s) = step {
                expr_refs(s, out);
            }
            expr_refs(stop, out);
        }
        ExprKind::Array(items) => items.iter().for_each(|i| expr_refs(i, out)),
        ExprKind::ArrayComprehension { body, .. } => expr_refs(body, out),
        ExprKind::Matrix(rows) => rows.iter().flatten().for_each(|i| expr_refs(i, out)),
        ExprKind::Tuple(items) => items.iter().flatten().for_each(|i| expr_refs(i, out)),
        ExprKind::Real(_)
        | ExprKind::Integer(_)
        | ExprKind::Bool(_)
        | ExprKind::String(_)
        | ExprKind::End => {}
    }
}
