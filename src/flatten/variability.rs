//! Variability of bindings (spec 3.8): a parameter or constant keeps one value for the
//! whole run, so its binding may use only parameters and constants. One that uses
//! `time`, a variable or an input is an error (E207) at the binding, the user's text;
//! `parameter Real p(fixed = false)` is computed at initialisation and not checked here.

use crate::diagnostics::{Code, Diagnostic};
use crate::flat::{Expr, VarId, Variability};

use super::Flattener;

/// What a binding depends on that a parameter may not.
enum Varying {
    Time,
    Input(VarId),
    Discrete(VarId),
    Continuous(VarId),
    /// A parameter, in the binding of a constant.
    Parameter(VarId),
}

impl<'a> Flattener<'a> {
    /// E207 for each parameter or constant whose own binding varies during the run.
    pub(crate) fn check_binding_variability(&mut self) {
        for v in 0..self.model.variables.len() {
            let var = &self.model.variables[v];
            if !matches!(
                var.variability,
                Variability::Parameter | Variability::Constant
            ) || var.fixed == Some(false)
                || self.meta[v].hidden
                || self.failed_vars.contains(&v)
            {
                continue;
            }
            let Some(binding) = &var.binding else {
                continue;
            };
            let constant = var.variability == Variability::Constant;
            let Some(cause) = self.first_varying(binding, constant) else {
                continue;
            };
            let d = self.varying_binding(v, binding, cause);
            self.errors.push(d);
        }
    }

    fn first_varying(&self, e: &Expr, constant: bool) -> Option<Varying> {
        let mut found = None;
        walk(e, &mut |x| {
            if found.is_some() {
                return;
            }
            found = match x {
                Expr::Time => Some(Varying::Time),
                Expr::Var(w) if !self.meta[*w].hidden => {
                    let var = &self.model.variables[*w];
                    match var.variability {
                        Variability::Parameter if constant => Some(Varying::Parameter(*w)),
                        Variability::Parameter | Variability::Constant => None,
                        _ if var.top_level_input
                            || var.causality == crate::flat::Causality::Input =>
                        {
                            Some(Varying::Input(*w))
                        }
                        Variability::Discrete => Some(Varying::Discrete(*w)),
                        Variability::Continuous if var.ty != crate::flat::ScalarType::Real => {
                            Some(Varying::Discrete(*w))
                        }
                        Variability::Continuous => Some(Varying::Continuous(*w)),
                    }
                }
                _ => None,
            };
        });
        found
    }

    fn varying_binding(&self, v: VarId, binding: &Expr, cause: Varying) -> Diagnostic {
        let var = &self.model.variables[v];
        let kind = match var.variability {
            Variability::Constant => "constant",
            _ => "parameter",
        };
        let name = |w: VarId| self.model.variables[w].name.clone();
        let what = match cause {
            Varying::Time => "`time`".to_string(),
            Varying::Input(w) => format!("the input `{}`", name(w)),
            Varying::Discrete(w) => {
                format!("`{}`, a discrete variable that changes at events", name(w))
            }
            Varying::Continuous(w) => format!("the variable `{}`", name(w)),
            Varying::Parameter(w) => format!("the parameter `{}`", name(w)),
        };
        let text = self.model.show(binding);
        let mut d = Diagnostic::new(
            Code::NotConstant,
            match cause {
                Varying::Parameter(_) => format!(
                    "constant `{}` is bound to `{text}`, which depends on {what}: a constant's binding may use only constants and literals",
                    var.name
                ),
                _ => format!(
                    "{kind} `{}` is bound to `{text}`, which depends on {what}: a {kind} keeps one value for the whole run",
                    var.name
                ),
            },
        )
        .at(var.spans.binding.unwrap_or(var.span))
        .label(match cause {
            Varying::Parameter(_) => "a parameter can be changed before the run, a constant cannot".to_string(),
            _ => format!("this value changes during the run, `{}` cannot", var.name),
        });
        if var.spans.binding.is_some_and(|s| s != var.span) {
            d = d.also(var.span, "declared here");
        }
        if matches!(cause, Varying::Parameter(_)) {
            return d.with_help(format!(
                "bind the constant `{}` to constants and literals only, or declare it `parameter` (spec 3.8.1)",
                var.name
            ));
        }
        d.with_help(format!(
            "bind `{}` to parameters and constants only, or drop the `{kind}` prefix so that `{} = {text}` becomes an equation",
            var.name, var.name
        ))
    }
}

/// Visit every node of `e` (iteratively: a long flat sum is a deep chain).
fn walk(e: &Expr, f: &mut impl FnMut(&Expr)) {
    let mut todo = vec![e];
    while let Some(x) = todo.pop() {
        f(x);
        match x {
            Expr::Unary(_, a) => todo.push(a),
            Expr::Binary(_, a, b) => {
                todo.push(b);
                todo.push(a);
            }
            Expr::If(branches, other) => {
                todo.push(other);
                for (c, y) in branches.iter().rev() {
                    todo.push(y);
                    todo.push(c);
                }
            }
            Expr::Builtin(_, args) | Expr::Call { args, .. } => todo.extend(args.iter().rev()),
            _ => {}
        }
    }
}
