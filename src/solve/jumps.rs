//! `floor`, `ceil`, `integer`, `div`, `mod` and `rem` of a continuously varying argument
//! as events (Modelica 3.6, section 3.7.2: outside `noEvent` they trigger state events
//! where their value jumps).
//!
//! Each such call gets a hidden discrete variable `k` holding its integer part, which the
//! equations read instead: between events the residual is smooth. Two zero crossings
//! watch the argument leave the interval on which `k` is right (`arg < low(k)`,
//! `arg > high(k)`); at their events the simulation moves `k` one step in the crossing's
//! direction (further if the argument jumped), and at the start sets it from the
//! argument. The value after an event is taken from the direction of the crossing, not
//! from the argument at the event instant, where it sits on the boundary to rounding.
//!
//! `mod(x, y) = x - floor(x/y)*y` and `rem(x, y) = x - div(x, y)*y` reuse the same counter
//! on `x/y`; `div` truncates towards zero.

use crate::ast::BinOp;
use crate::flat::{Builtin, Equation, Expr, FlatModel, ScalarType, VarId, Variability, Variable};

/// Prefix of the hidden counters (not a valid Modelica name, so never a clash).
pub const HIDDEN: &str = "$jump";

/// Which integer part a counter tracks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rounding {
    /// `floor(x)`, `integer(x)`: the largest integer not above x.
    Floor,
    /// `ceil(x)`: the smallest integer not below x.
    Ceil,
    /// `div`: towards zero.
    Trunc,
}

impl Rounding {
    /// The integer part of `x`.
    pub fn apply(self, x: f64) -> f64 {
        match self {
            Rounding::Floor => x.floor(),
            Rounding::Ceil => x.ceil(),
            Rounding::Trunc => x.trunc(),
        }
    }

    /// The interval `(low, high)` of arguments on which the integer part is `k` (its ends
    /// open or closed as the rounding has them; only crossings of them matter).
    pub fn interval(self, k: f64) -> (f64, f64) {
        match self {
            Rounding::Floor => (k, k + 1.0),
            Rounding::Ceil => (k - 1.0, k),
            Rounding::Trunc if k > 0.0 => (k, k + 1.0),
            Rounding::Trunc if k < 0.0 => (k - 1.0, k),
            Rounding::Trunc => (-1.0, 1.0),
        }
    }

    /// The counter's value after an event: one step in the crossing's direction (`up`:
    /// the argument rose through `high`, `down`: fell through `low`), or further if it
    /// jumped; otherwise unchanged unless the argument is clearly outside the interval
    /// (by more than `tol`), as after a `reinit`. Never moves on a tie, so the event
    /// iteration settles.
    pub fn after_event(self, k: f64, x: f64, up: bool, down: bool, tol: f64) -> f64 {
        if !x.is_finite() {
            return k;
        }
        let (low, high) = self.interval(k);
        let exact = self.apply(x);
        if up {
            return exact.max(k + 1.0);
        }
        if down {
            return exact.min(k - 1.0);
        }
        if x > high + tol || x < low - tol {
            exact
        } else {
            k
        }
    }
}

/// One hidden counter: its variable and the argument it tracks.
#[derive(Debug, Clone, PartialEq)]
pub struct Jump {
    pub var: VarId,
    pub rounding: Rounding,
    pub arg: Expr,
}

/// Rewrite every event-generating integer function of a varying argument in the
/// continuous and discrete equations and `when` conditions (not in `when` bodies or
/// initial equations, which are evaluated at events only). Returns the model with the
/// hidden counters appended to its variables, and the counters.
pub fn expand_jumps(m: &FlatModel) -> (FlatModel, Vec<Jump>) {
    let mut out = m.clone();
    let varying = varying_variables(m);
    let mut rw = Rewriter {
        model: m,
        varying: &varying,
        jumps: Vec::new(),
        new_vars: Vec::new(),
    };
    for eq in &mut out.equations {
        match eq {
            Equation::Equal { lhs, rhs, origin } => {
                rw.rewrite(lhs, false, origin.span);
                rw.rewrite(rhs, false, origin.span);
            }
            Equation::When { branches, origin } => {
                for (c, _) in branches {
                    rw.rewrite(c, false, origin.span);
                }
            }
            Equation::Assert { .. } => {}
        }
    }
    let (jumps, new_vars) = (rw.jumps, rw.new_vars);
    out.variables.extend(new_vars);
    (out, jumps)
}

/// Variables that change continuously during integration: Real unknowns that no `when`
/// or algorithm assigns (those change at events only) and that are not inputs.
fn varying_variables(m: &FlatModel) -> Vec<bool> {
    let at_events = crate::structure::assigned_at_events(m);
    m.variables
        .iter()
        .enumerate()
        .map(|(i, v)| {
            v.ty == ScalarType::Real
                && v.variability == Variability::Continuous
                && !v.top_level_input
                && !at_events[i]
        })
        .collect()
}

struct Rewriter<'a> {
    model: &'a FlatModel,
    varying: &'a [bool],
    jumps: Vec<Jump>,
    new_vars: Vec<Variable>,
}

impl Rewriter<'_> {
    /// Rewrite inside `e`; `live` under `noEvent`/`smooth`, where nothing generates events.
    fn rewrite(&mut self, e: &mut Expr, live: bool, span: crate::diagnostics::Span) {
        match e {
            Expr::Unary(_, a) => self.rewrite(a, live, span),
            Expr::Binary(_, a, b) => {
                self.rewrite(a, live, span);
                self.rewrite(b, live, span);
            }
            Expr::If(br, o) => {
                for (c, x) in br {
                    self.rewrite(c, live, span);
                    self.rewrite(x, live, span);
                }
                self.rewrite(o, live, span);
            }
            Expr::Call { args, .. } => args.iter_mut().for_each(|a| self.rewrite(a, live, span)),
            Expr::Builtin(b, args) => {
                let inner = live || matches!(b, Builtin::NoEvent | Builtin::Smooth);
                // `pre(x)` changes at events only.
                if *b != Builtin::Pre {
                    args.iter_mut().for_each(|a| self.rewrite(a, inner, span));
                }
                if live {
                    return;
                }
                if let Some(new) = self.replacement(*b, args, span) {
                    *e = new;
                }
            }
            _ => {}
        }
    }

    /// The counter form of an event-generating call, if its argument varies.
    fn replacement(
        &mut self,
        b: Builtin,
        args: &[Expr],
        span: crate::diagnostics::Span,
    ) -> Option<Expr> {
        let quotient = |args: &[Expr]| -> Option<Expr> {
            Some(Expr::binary(
                BinOp::Div,
                args.first()?.clone(),
                args.get(1)?.clone(),
            ))
        };
        let (rounding, arg) = match b {
            Builtin::Floor | Builtin::IntegerOf => (Rounding::Floor, args.first()?.clone()),
            Builtin::Ceil => (Rounding::Ceil, args.first()?.clone()),
            Builtin::Div | Builtin::Rem => (Rounding::Trunc, quotient(args)?),
            Builtin::Mod => (Rounding::Floor, quotient(args)?),
            _ => return None,
        };
        if !self.varies(&arg) {
            return None;
        }
        let k = self.counter(rounding, arg, span);
        Some(match b {
            // x - k*y
            Builtin::Mod | Builtin::Rem => Expr::binary(
                BinOp::Sub,
                args[0].clone(),
                Expr::binary(BinOp::Mul, k, args[1].clone()),
            ),
            _ => k,
        })
    }

    /// A new hidden counter for `arg`.
    fn counter(&mut self, rounding: Rounding, arg: Expr, span: crate::diagnostics::Span) -> Expr {
        let id = self.model.variables.len() + self.new_vars.len();
        let mut v = Variable::new(
            format!("{HIDDEN}{}", self.jumps.len() + 1),
            ScalarType::Real,
            span,
        );
        v.variability = Variability::Discrete;
        v.start = Some(Expr::Real(0.0));
        v.protected = true;
        self.new_vars.push(v);
        self.jumps.push(Jump {
            var: id,
            rounding,
            arg,
        });
        Expr::Var(id)
    }

    /// Whether `e` changes during integration: it uses `time` or a varying variable
    /// (outside `pre`).
    fn varies(&self, e: &Expr) -> bool {
        match e {
            Expr::Time => true,
            Expr::Var(v) => self.varying.get(*v).copied().unwrap_or(false),
            Expr::Unary(_, a) => self.varies(a),
            Expr::Binary(_, a, b) => self.varies(a) || self.varies(b),
            Expr::If(br, o) => {
                br.iter().any(|(c, x)| self.varies(c) || self.varies(x)) || self.varies(o)
            }
            Expr::Builtin(Builtin::Pre, _) => false,
            Expr::Builtin(_, args) | Expr::Call { args, .. } => args.iter().any(|a| self.varies(a)),
            _ => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn intervals_and_steps() {
        assert_eq!(Rounding::Floor.interval(2.0), (2.0, 3.0));
        assert_eq!(Rounding::Ceil.interval(2.0), (1.0, 2.0));
        assert_eq!(Rounding::Trunc.interval(0.0), (-1.0, 1.0));
        assert_eq!(Rounding::Trunc.interval(-2.0), (-3.0, -2.0));
        // Rising through 3 at the boundary, rounding below it: one step up all the same.
        let below = 3.0 - 1e-15;
        assert_eq!(
            Rounding::Floor.after_event(2.0, below, true, false, 1e-9),
            3.0
        );
        // Falling through 2 exactly at 2: one step down; on the tie nothing moves back.
        assert_eq!(
            Rounding::Floor.after_event(2.0, 2.0, false, true, 1e-9),
            1.0
        );
        assert_eq!(
            Rounding::Floor.after_event(1.0, 2.0, false, false, 1e-9),
            1.0
        );
        // A jump (reinit) far outside: the exact integer part.
        assert_eq!(
            Rounding::Floor.after_event(1.0, 7.5, false, false, 1e-9),
            7.0
        );
        assert_eq!(
            Rounding::Trunc.after_event(0.0, -2.5, false, false, 1e-9),
            -2.0
        );
        assert_eq!(Rounding::Ceil.after_event(2.0, 2.5, true, false, 1e-9), 3.0);
    }
}
