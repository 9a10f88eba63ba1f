//! `initial algorithm` sections as equations of the initial system.
//!
//! An initial algorithm runs once, at initialisation, in statement order (Modelica 3.6
//! §8.6, §11.1). Executed symbolically it is a set of equations `v = f(inputs)`, one per
//! assigned variable, with `f` its value after the last statement: assignments substitute
//! the values assigned before them, `if` statements become if-expressions. A variable read
//! before the algorithm assigns it has its value from before the algorithm (§11.1.2): the
//! start value for a continuous variable, `pre(v)` for a discrete one. The equations then
//! join the initial equations: a continuous unknown or a `fixed = false` parameter gets a
//! row of the Newton system, a discrete variable is set in the event iteration at the
//! start (see `dae`).

use std::collections::HashMap;

use crate::diagnostics::{Code, Diagnostic, Span};
use crate::flat::{
    Algorithm, BinOp, Builtin, Equation, Expr, FlatModel, Origin, Statement, UnOp, VarId,
    WhenAction,
};

/// The model with its initial algorithms turned into initial equations (after the
/// model's own initial equations, in section order). Unchanged if it has none.
pub fn as_initial_equations(m: &FlatModel) -> Result<Option<FlatModel>, Vec<Diagnostic>> {
    if m.initial_algorithms.is_empty() {
        return Ok(None);
    }
    let mut out = m.clone();
    let mut errors = Vec::new();
    for alg in std::mem::take(&mut out.initial_algorithms) {
        match final_values(&alg, m) {
            Ok(eqs) => out.initial_equations.extend(eqs),
            Err(d) => errors.push(d),
        }
    }
    if errors.is_empty() {
        Ok(Some(out))
    } else {
        Err(errors)
    }
}

/// The model with its (non-initial) algorithm sections turned into equations, executed
/// symbolically in the same way: each variable assigned outside `when` becomes
/// `v = its value after the last statement`; a top-level `when` statement becomes a `when`
/// equation whose actions are the values its branch leaves; an `assert` becomes an assert
/// equation guarded by the `if` branches around it. Unchanged if it has none.
pub fn as_equations(m: &FlatModel) -> Result<Option<FlatModel>, Vec<Diagnostic>> {
    if m.algorithms.is_empty() {
        return Ok(None);
    }
    let mut out = m.clone();
    let mut errors = Vec::new();
    for alg in std::mem::take(&mut out.algorithms) {
        match model_algorithm(&alg, m) {
            Ok(eqs) => out.equations.extend(eqs),
            Err(d) => errors.push(d),
        }
    }
    if errors.is_empty() {
        Ok(Some(out))
    } else {
        Err(errors)
    }
}

/// The equations of one algorithm section of the model.
fn model_algorithm(alg: &Algorithm, m: &FlatModel) -> Result<Vec<Equation>, Diagnostic> {
    // Variables assigned in `when` statements hold their values between events; the
    // others are computed continuously.
    let mut at_events: Vec<VarId> = Vec::new();
    for s in &alg.statements {
        if let Statement::When { .. } = s {
            s.assigned(&mut at_events);
        }
    }
    let continuous: Vec<VarId> = alg
        .outputs
        .iter()
        .copied()
        .filter(|v| !at_events.contains(v))
        .collect();
    let mut run = Run::new(m, &continuous);
    run.in_model = true;
    let mut out = Vec::new();
    for s in &alg.statements {
        match s {
            Statement::When { branches } => {
                let mut arms = Vec::new();
                for (c, body) in branches {
                    let condition = run.substitute(c);
                    let mut inner = Run::new(m, &[]);
                    inner.in_model = true;
                    inner.block(body, alg.origin.span)?;
                    let mut assigned = Vec::new();
                    body.iter().for_each(|b| b.assigned(&mut assigned));
                    let mut actions: Vec<WhenAction> = assigned
                        .iter()
                        .filter_map(|v| {
                            let value = inner.values.get(v)?.clone();
                            let span = inner.spans.get(v).copied().unwrap_or(alg.origin.span);
                            Some(WhenAction::Assign {
                                var: *v,
                                value,
                                origin: Origin {
                                    span,
                                    context: alg.origin.context.clone(),
                                },
                            })
                        })
                        .collect();
                    actions.extend(inner.actions);
                    for a in inner.asserts {
                        if let Equation::Assert {
                            condition,
                            message,
                            origin,
                            ..
                        } = a
                        {
                            actions.push(WhenAction::Assert {
                                condition,
                                message,
                                origin,
                            });
                        }
                    }
                    arms.push((condition, actions));
                }
                out.push(Equation::When {
                    branches: arms,
                    origin: alg.origin.clone(),
                });
            }
            other => {
                let mut assigned = Vec::new();
                other.assigned(&mut assigned);
                if let Some(v) = assigned.iter().find(|v| at_events.contains(v)) {
                    return Err(Diagnostic::new(
                        Code::Unsupported,
                        format!(
                            "not supported yet: `{}` is assigned both inside and outside `when` in one algorithm",
                            m.variables[*v].name
                        ),
                    )
                    .at(alg.origin.span)
                    .with_help("assign it only inside the `when` statement, or split the algorithm"));
                }
                run.statement(other, alg.origin.span)?;
            }
        }
    }
    if !run.actions.is_empty() {
        return Err(Diagnostic::new(
            Code::InvalidUse,
            "`reinit` and `terminate` are only allowed inside `when`",
        )
        .at(alg.origin.span));
    }
    for v in &continuous {
        if let Some(value) = run.values.get(v) {
            let span = run.spans.get(v).copied().unwrap_or(alg.origin.span);
            out.push(Equation::Equal {
                lhs: Expr::Var(*v),
                rhs: value.clone(),
                origin: Origin {
                    span,
                    context: alg.origin.context.clone(),
                },
            });
        }
    }
    out.extend(run.asserts);
    Ok(out)
}

/// Symbolic state: the value each variable assigned so far holds, and where.
struct Run<'a> {
    model: &'a FlatModel,
    outputs: &'a [VarId],
    values: HashMap<VarId, Expr>,
    spans: HashMap<VarId, Span>,
    /// A model's algorithm (not an initial one): `assert` becomes an equation, `reinit`
    /// and `terminate` inside `when` become actions.
    in_model: bool,
    /// The conditions of the `if` branches around the current statement.
    guards: Vec<Expr>,
    asserts: Vec<Equation>,
    actions: Vec<WhenAction>,
}

impl<'a> Run<'a> {
    fn new(model: &'a FlatModel, outputs: &'a [VarId]) -> Run<'a> {
        Run {
            model,
            outputs,
            values: HashMap::new(),
            spans: HashMap::new(),
            in_model: false,
            guards: Vec::new(),
            asserts: Vec::new(),
            actions: Vec::new(),
        }
    }

    /// The conjunction of the guards (`true` outside any `if`).
    fn guard(&self) -> Option<Expr> {
        self.guards
            .iter()
            .cloned()
            .reduce(|a, b| Expr::binary(BinOp::And, a, b))
    }
}

/// `v = value` for every variable `alg` assigns, in the order of their first assignment.
fn final_values(alg: &Algorithm, m: &FlatModel) -> Result<Vec<Equation>, Diagnostic> {
    let mut run = Run::new(m, &alg.outputs);
    run.block(&alg.statements, alg.origin.span)?;
    Ok(alg
        .outputs
        .iter()
        .filter_map(|v| {
            let value = run.values.get(v)?.clone();
            let span = run.spans.get(v).copied().unwrap_or(alg.origin.span);
            Some(Equation::Equal {
                lhs: Expr::Var(*v),
                rhs: value,
                origin: Origin {
                    span,
                    context: alg.origin.context.clone(),
                },
            })
        })
        .collect())
}

impl Run<'_> {
    fn block(&mut self, statements: &[Statement], section: Span) -> Result<(), Diagnostic> {
        for s in statements {
            self.statement(s, section)?;
        }
        Ok(())
    }

    fn statement(&mut self, s: &Statement, section: Span) -> Result<(), Diagnostic> {
        match s {
            Statement::Assign { var, value, origin } => {
                let v = self.substitute(value);
                self.values.insert(*var, v);
                self.spans.insert(*var, origin.span);
                Ok(())
            }
            Statement::If {
                branches,
                otherwise,
            } => {
                let conditions: Vec<Expr> =
                    branches.iter().map(|(c, _)| self.substitute(c)).collect();
                let before = (self.values.clone(), self.spans.clone());
                let mut outcomes = Vec::new();
                for (k, body) in branches
                    .iter()
                    .map(|(_, b)| b)
                    .chain([otherwise])
                    .enumerate()
                {
                    (self.values, self.spans) = before.clone();
                    // Branch k runs when its condition holds and no earlier one does.
                    let mut guard: Vec<Expr> = conditions[..k]
                        .iter()
                        .map(|c| Expr::Unary(UnOp::Not, Box::new(c.clone())))
                        .collect();
                    guard.extend(conditions.get(k).cloned());
                    let n = guard.len();
                    self.guards.extend(guard);
                    let r = self.block(body, section);
                    self.guards.truncate(self.guards.len() - n);
                    r?;
                    outcomes.push((self.values.clone(), self.spans.clone()));
                }
                (self.values, self.spans) = before;
                let mut assigned: Vec<VarId> = Vec::new();
                s.assigned(&mut assigned);
                for v in assigned {
                    // Each branch's value, or the value before the `if` where it keeps it.
                    let prior = self.substitute(&Expr::Var(v));
                    let value_in = |k: usize| outcomes[k].0.get(&v).cloned();
                    let mut arms = Vec::new();
                    for (k, c) in conditions.iter().enumerate() {
                        arms.push((c.clone(), value_in(k).unwrap_or_else(|| prior.clone())));
                    }
                    let other = value_in(conditions.len()).unwrap_or(prior);
                    self.values.insert(v, Expr::If(arms, Box::new(other)));
                    if let Some(span) = outcomes.iter().find_map(|o| o.1.get(&v)) {
                        self.spans.insert(v, *span);
                    }
                }
                Ok(())
            }
            Statement::Assert {
                condition,
                message,
                warning,
                origin,
            } if self.in_model => {
                let mut condition = self.substitute(condition);
                if let Some(g) = self.guard() {
                    let not_g = Expr::Unary(UnOp::Not, Box::new(g));
                    condition = Expr::binary(BinOp::Or, not_g, condition);
                }
                self.asserts.push(Equation::Assert {
                    condition,
                    message: self.substitute(message),
                    warning: *warning,
                    origin: origin.clone(),
                });
                Ok(())
            }
            Statement::Reinit { var, value, origin } if self.in_model && self.guards.is_empty() => {
                self.actions.push(WhenAction::Reinit {
                    var: *var,
                    value: self.substitute(value),
                    origin: origin.clone(),
                });
                Ok(())
            }
            Statement::Terminate { message, origin } if self.in_model && self.guards.is_empty() => {
                self.actions.push(WhenAction::Terminate {
                    message: self.substitute(message),
                    origin: origin.clone(),
                });
                Ok(())
            }
            other => {
                let place = if self.in_model {
                    "an algorithm section"
                } else {
                    "an initial algorithm"
                };
                let (what, span) = match other {
                    Statement::While { .. } => ("`while` loops", section),
                    Statement::When { .. } => ("`when` statements", section),
                    Statement::Reinit { origin, .. } => ("`reinit`", origin.span),
                    Statement::Assert { origin, .. } => ("`assert`", origin.span),
                    Statement::Terminate { origin, .. } => ("`terminate`", origin.span),
                    Statement::Break => ("`break`", section),
                    _ => ("`return`", section),
                };
                Err(Diagnostic::new(
                    Code::Unsupported,
                    format!("not supported yet: {what} in {place}"),
                )
                .at(span)
                .with_help(if self.in_model {
                    "write the loop in a function and call it, or use equations"
                } else {
                    "write the initial values with assignments and `if` statements, or as initial equations"
                }))
            }
        }
    }

    /// `e` with the variables assigned so far replaced by their values, and the
    /// algorithm's other outputs by their values before it (`pre` stays `pre`).
    fn substitute(&self, e: &Expr) -> Expr {
        match e {
            Expr::Var(v) => match self.values.get(v) {
                Some(x) => x.clone(),
                None if self.outputs.contains(v) => self.before(*v),
                None => e.clone(),
            },
            Expr::Builtin(Builtin::Pre, _) => e.clone(),
            Expr::Unary(op, a) => Expr::Unary(*op, Box::new(self.substitute(a))),
            Expr::Binary(op, a, b) => Expr::Binary(
                *op,
                Box::new(self.substitute(a)),
                Box::new(self.substitute(b)),
            ),
            Expr::If(arms, other) => Expr::If(
                arms.iter()
                    .map(|(c, x)| (self.substitute(c), self.substitute(x)))
                    .collect(),
                Box::new(self.substitute(other)),
            ),
            Expr::Builtin(b, args) => {
                Expr::Builtin(*b, args.iter().map(|a| self.substitute(a)).collect())
            }
            Expr::Call { name, args, output } => Expr::Call {
                name: name.clone(),
                args: args.iter().map(|a| self.substitute(a)).collect(),
                output: *output,
            },
            _ => e.clone(),
        }
    }

    /// The value of output `v` before the algorithm: `pre(v)` for a discrete variable,
    /// else its start value (0 without one).
    fn before(&self, v: VarId) -> Expr {
        let var = &self.model.variables[v];
        let discrete = var.variability == crate::flat::Variability::Discrete
            || var.ty != crate::flat::ScalarType::Real;
        if discrete {
            Expr::Builtin(Builtin::Pre, vec![Expr::Var(v)])
        } else {
            var.start.clone().unwrap_or(Expr::Real(0.0))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flat::{ScalarType, Variable};

    fn model(names: &[&str]) -> FlatModel {
        let mut m = FlatModel::default();
        for n in names {
            m.variables.push(Variable::new(
                n.to_string(),
                ScalarType::Real,
                Span::default(),
            ));
        }
        m
    }

    fn assign(var: VarId, value: Expr) -> Statement {
        Statement::Assign {
            var,
            value,
            origin: Origin {
                span: Span::default(),
                context: String::new(),
            },
        }
    }

    fn rhs_of(eqs: &[Equation], v: VarId) -> Expr {
        eqs.iter()
            .find_map(|e| match e {
                Equation::Equal {
                    lhs: Expr::Var(x),
                    rhs,
                    ..
                } if *x == v => Some(rhs.clone()),
                _ => None,
            })
            .expect("an equation for the variable")
    }

    #[test]
    fn later_assignments_see_earlier_ones_and_reads_before_assignment_see_the_start() {
        // a := b + 1; b := 2 * a; a := a + b   with b(start = 10):
        // a = 11, b = 22, then a = 33.
        let mut m = model(&["a", "b"]);
        m.variables[1].start = Some(Expr::Real(10.0));
        let add = |x: Expr, y: Expr| Expr::binary(BinOp::Add, x, y);
        let statements = vec![
            assign(0, add(Expr::Var(1), Expr::Real(1.0))),
            assign(1, Expr::binary(BinOp::Mul, Expr::Real(2.0), Expr::Var(0))),
            assign(0, add(Expr::Var(0), Expr::Var(1))),
        ];
        let mut outputs = Vec::new();
        statements.iter().for_each(|s| s.assigned(&mut outputs));
        let alg = Algorithm {
            statements,
            outputs,
            origin: Origin {
                span: Span::default(),
                context: String::new(),
            },
        };
        let eqs = final_values(&alg, &m).expect("straight-line code");
        let eval = |e: &Expr| {
            crate::eval::eval(e, &mut |_| Err(crate::eval::EvalError::NotConstant(0)))
                .expect("constant")
                .as_f64()
                .expect("real")
        };
        assert_eq!(eval(&rhs_of(&eqs, 0)), 33.0);
        assert_eq!(eval(&rhs_of(&eqs, 1)), 22.0);
    }

    #[test]
    fn if_statements_become_if_expressions_keeping_unassigned_values() {
        // x := 1; if c then x := 2; y := 5; end if;   with c a Boolean input and y(start 7).
        let mut m = model(&["x", "y", "c"]);
        m.variables[1].start = Some(Expr::Real(7.0));
        m.variables[2].ty = ScalarType::Boolean;
        let statements = vec![
            assign(0, Expr::Real(1.0)),
            Statement::If {
                branches: vec![(
                    Expr::Var(2),
                    vec![assign(0, Expr::Real(2.0)), assign(1, Expr::Real(5.0))],
                )],
                otherwise: vec![],
            },
        ];
        let mut outputs = Vec::new();
        statements.iter().for_each(|s| s.assigned(&mut outputs));
        let alg = Algorithm {
            statements,
            outputs,
            origin: Origin {
                span: Span::default(),
                context: String::new(),
            },
        };
        let eqs = final_values(&alg, &m).expect("straight-line code");
        for (c, x, y) in [(true, 2.0, 5.0), (false, 1.0, 7.0)] {
            let eval = |e: &Expr| {
                crate::eval::eval(e, &mut |v| {
                    assert_eq!(v, 2);
                    Ok(crate::flat::Value::Bool(c))
                })
                .expect("constant")
                .as_f64()
                .expect("real")
            };
            assert_eq!(eval(&rhs_of(&eqs, 0)), x, "x with c = {c}");
            assert_eq!(eval(&rhs_of(&eqs, 1)), y, "y with c = {c}");
        }
    }
}
