//! `min`/`max` of variables: their values, the tolerance they are checked with, and the
//! check of parameter values after flattening (E213).
//!
//! A value `x` violates `min` when `x < min - tol` (and `max` when `x > max + tol`), with
//! `tol = factor · scale`: `scale` is the variable's `nominal` when it declares one, else
//! the larger of 1 and `|bound|`, so rounding in a derived value never counts as a
//! violation. Parameters are checked with `factor` [`PARAMETER_TOLERANCE`]; the run-time
//! check (`solve::guard`) uses the same rule with the run's relative tolerance.

use crate::diagnostics::{Code, Diagnostic};
use crate::eval::{self, EvalError};
use crate::flat::{Expr, FlatModel, Value, VarId, Variability, Variable};

/// Relative tolerance of the parameter check.
pub const PARAMETER_TOLERANCE: f64 = 1e-9;

/// A variable's evaluated bounds and nominal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The `nominal` attribute, if declared and evaluable.
    pub nominal: Option<f64>,
}

/// Which bound a value is on the wrong side of.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Side {
    Below(f64),
    Above(f64),
}

impl Bounds {
    /// Evaluate `var`'s `min`, `max` and `nominal` (they may use parameters: `value(v)`
    /// gives their values). An attribute that cannot be evaluated is treated as absent.
    pub fn of(var: &Variable, value: &mut dyn FnMut(VarId) -> Option<f64>) -> Bounds {
        let mut num = |e: &Option<Expr>| -> Option<f64> {
            let e = e.as_ref()?;
            let v = eval::eval(e, &mut |x| {
                value(x).map(Value::Real).ok_or(EvalError::NotConstant(x))
            })
            .ok()?;
            v.as_f64().filter(|x| !x.is_nan())
        };
        Bounds {
            min: num(&var.min).filter(|m| *m > f64::NEG_INFINITY),
            max: num(&var.max).filter(|m| *m < f64::INFINITY),
            nominal: num(&var.nominal)
                .map(f64::abs)
                .filter(|n| n.is_finite() && *n > 0.0),
        }
    }

    /// Whether any bound is declared.
    pub fn any(&self) -> bool {
        self.min.is_some() || self.max.is_some()
    }

    /// The scale of the variable: its `nominal`, else 1 (what `--max-abs` divides by).
    pub fn scale(&self) -> f64 {
        self.nominal.unwrap_or(1.0)
    }

    /// The bound `x` violates beyond `factor` times the bound's scale (see the module
    /// docs), if any. NaN violates nothing (divergence is checked separately).
    pub fn violated(&self, x: f64, factor: f64) -> Option<Side> {
        let tol = |b: f64| factor * self.nominal.unwrap_or_else(|| b.abs().max(1.0));
        if let Some(m) = self.min {
            if x < m - tol(m) {
                return Some(Side::Below(m));
            }
        }
        if let Some(m) = self.max {
            if x > m + tol(m) {
                return Some(Side::Above(m));
            }
        }
        None
    }
}

impl Side {
    pub fn bound(self) -> f64 {
        match self {
            Side::Below(b) | Side::Above(b) => b,
        }
    }

    /// "below its minimum 0" / "above its maximum 1".
    pub fn describe(self) -> String {
        match self {
            Side::Below(b) => format!("below its minimum {}", format_number(b)),
            Side::Above(b) => format!("above its maximum {}", format_number(b)),
        }
    }
}

/// A number as a user would write it (`-1`, `0.5`, `1e15`, `2.5e-5`).
pub fn format_number(x: f64) -> String {
    if x == 0.0 || (1e-4..1e6).contains(&x.abs()) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// E213 for every parameter or constant whose value lies outside its `min`/`max`. The
/// error is at the text that set the value (the modifier or `--param`), with the bound and
/// the declaration as secondary labels.
pub fn check_parameter_bounds(m: &FlatModel) -> Vec<Diagnostic> {
    let values: Vec<Option<f64>> = m
        .variables
        .iter()
        .map(|v| v.value.as_ref().and_then(Value::as_f64))
        .collect();
    let mut violations: Vec<(VarId, f64, Side)> = Vec::new();
    for (id, var) in m.variables.iter().enumerate() {
        if !matches!(
            var.variability,
            Variability::Parameter | Variability::Constant
        ) {
            continue;
        }
        let Some(x) = var.value.as_ref().and_then(Value::as_f64) else {
            continue;
        };
        if var.min.is_none() && var.max.is_none() {
            continue;
        }
        let bounds = Bounds::of(var, &mut |v| values.get(v).copied().flatten());
        let Some(side) = bounds.violated(x, PARAMETER_TOLERANCE) else {
            continue;
        };
        violations.push((id, x, side));
    }
    // A parameter bound to another out-of-bounds one (`J = I_z`) follows from it: report
    // the cause only.
    let bad: Vec<VarId> = violations.iter().map(|v| v.0).collect();
    violations
        .iter()
        .filter(|(id, _, _)| {
            let mut follows = false;
            if let Some(b) = &m.variables[*id].binding {
                b.visit_vars(&mut |v, _| follows |= v != *id && bad.contains(&v));
            }
            !follows
        })
        .map(|&(id, x, side)| parameter_error(&m.variables[id], x, side))
        .collect()
}

fn parameter_error(var: &Variable, x: f64, side: Side) -> Diagnostic {
    let kind = if var.variability == Variability::Constant {
        "constant"
    } else {
        "parameter"
    };
    let mut d = Diagnostic::new(
        Code::ParameterOutOfBounds,
        format!(
            "{kind} `{}` = {} is {}",
            var.name,
            format_number(x),
            side.describe()
        ),
    );
    let bound_span = match side {
        Side::Below(_) => var.spans.min,
        Side::Above(_) => var.spans.max,
    };
    let what = match side {
        Side::Below(_) => "minimum",
        Side::Above(_) => "maximum",
    };
    d = match var.spans.binding {
        Some(s) => d
            .at(s)
            .label(format!("sets `{}` to {}", var.name, format_number(x))),
        None => d.at(var.span),
    };
    if let Some(s) = bound_span {
        d = d.also(
            s,
            format!(
                "the {what} {} is declared here",
                format_number(side.bound())
            ),
        );
    }
    if var.spans.binding.is_some() {
        d = d.also(var.span, format!("`{}` is declared here", var.name));
    }
    d.with_help(format!(
        "give `{}` a value {} {}",
        var.name,
        match side {
            Side::Below(_) => "of at least",
            Side::Above(_) => "of at most",
        },
        format_number(side.bound())
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostics::Span;
    use crate::flat::ScalarType;

    fn bounded(min: Option<f64>, max: Option<f64>, nominal: Option<f64>) -> Bounds {
        Bounds { min, max, nominal }
    }

    /// The tolerance scales with the nominal, else with the bound (at least 1).
    #[test]
    fn tolerance_is_relative_to_the_scale() {
        let b = bounded(Some(0.0), None, None);
        assert_eq!(b.violated(-0.5e-9, 1e-9), None);
        assert_eq!(b.violated(-2e-9, 1e-9), Some(Side::Below(0.0)));
        let p = bounded(Some(1e5), None, None);
        assert_eq!(p.violated(1e5 - 1e-5, 1e-9), None);
        assert_eq!(p.violated(1e5 - 1e-3, 1e-9), Some(Side::Below(1e5)));
        let n = bounded(None, Some(1.0), Some(1e3));
        assert_eq!(n.violated(1.0 + 0.5e-6, 1e-9), None);
        assert_eq!(n.violated(1.0 + 2e-6, 1e-9), Some(Side::Above(1.0)));
        assert_eq!(n.violated(f64::NAN, 1e-9), None);
    }

    #[test]
    fn numbers_read_as_written() {
        assert_eq!(format_number(-1.0), "-1");
        assert_eq!(format_number(0.5), "0.5");
        assert_eq!(format_number(1e15), "1e15");
        assert_eq!(format_number(2.5e-5), "2.5e-5");
    }

    /// A parameter below its `min` is E213 at its binding; one inside is not.
    #[test]
    fn parameters_outside_their_bounds_are_errors() {
        let mut m = FlatModel::default();
        for (name, value) in [("J", -1.0), ("m", 2.0)] {
            let mut v = Variable::new(name.into(), ScalarType::Real, Span::default());
            v.variability = Variability::Parameter;
            v.value = Some(Value::Real(value));
            v.min = Some(Expr::Real(0.0));
            m.variables.push(v);
        }
        let errs = check_parameter_bounds(&m);
        assert_eq!(errs.len(), 1);
        assert_eq!(errs[0].code, Code::ParameterOutOfBounds);
        assert_eq!(errs[0].message, "parameter `J` = -1 is below its minimum 0");
    }
}
