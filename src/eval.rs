//! Constant evaluation of flat expressions (parameters, structural expressions).
//!
//! Used where a value must be known before simulation: array sizes, `for` ranges,
//! parameter values, `if` conditions on parameters. Variables are looked up through a
//! closure so the caller decides which ones are known.

use crate::ast::{BinOp, UnOp};
use crate::flat::{Builtin, Expr, Value, VarId};

/// Why an expression has no constant value.
#[derive(Debug, Clone, PartialEq)]
pub enum EvalError {
    /// It depends on this variable, which has no known value.
    NotConstant(VarId),
    /// It depends on time, `der`, `pre` or an event operator.
    TimeVarying(&'static str),
    /// A domain or type error, described.
    Invalid(String),
    /// Parameters defined in terms of each other.
    Cycle(String),
    /// Valid Modelica that cannot be evaluated here yet, named (E005, not a numerical
    /// failure).
    Unsupported(String),
}

/// Evaluate `e` given the values of the variables it may use.
pub fn eval(
    e: &Expr,
    var: &mut dyn FnMut(VarId) -> Result<Value, EvalError>,
) -> Result<Value, EvalError> {
    eval_calls(e, var, &|name, _, _| {
        Err(EvalError::Unsupported(format!(
            "a call of the function `{name}` in a value needed before simulation (a parameter's binding, an array size, a condition): user functions are evaluated only during the run"
        )))
    })
}

/// A user-function callback: (qualified name, argument values, output index).
pub type CallFn<'a> = &'a dyn Fn(&str, &[Value], usize) -> Result<Value, EvalError>;

/// Evaluate `e`, calling user functions through `call`.
pub fn eval_calls(
    e: &Expr,
    var: &mut dyn FnMut(VarId) -> Result<Value, EvalError>,
    call: CallFn<'_>,
) -> Result<Value, EvalError> {
    Ok(match e {
        Expr::Real(x) => Value::Real(*x),
        Expr::Integer(i) => Value::Integer(*i),
        Expr::Bool(b) => Value::Bool(*b),
        Expr::String(s) => Value::String(s.clone()),
        Expr::Var(v) => var(*v)?,
        Expr::Time => return Err(EvalError::TimeVarying("time")),
        Expr::Unary(op, a) => {
            let a = eval_calls(a, var, call)?;
            match (op, a) {
                (UnOp::Not, Value::Bool(b)) => Value::Bool(!b),
                (UnOp::Neg | UnOp::ElemNeg, Value::Integer(i)) => Value::Integer(
                    i.checked_neg()
                        .ok_or_else(|| EvalError::Invalid("integer overflow".into()))?,
                ),
                (UnOp::Neg | UnOp::ElemNeg, Value::Real(x)) => Value::Real(-x),
                (UnOp::Plus | UnOp::ElemPlus, v @ (Value::Integer(_) | Value::Real(_))) => v,
                (op, v) => {
                    return Err(EvalError::Invalid(format!(
                        "operator {op:?} cannot be applied to {v}"
                    )))
                }
            }
        }
        Expr::Binary(op, a, b) => {
            let a = eval_calls(a, var, call)?;
            // Short-circuit `and`/`or` so guarded expressions evaluate.
            match (op, &a) {
                (BinOp::And, Value::Bool(false)) => return Ok(Value::Bool(false)),
                (BinOp::Or, Value::Bool(true)) => return Ok(Value::Bool(true)),
                _ => {}
            }
            let b = eval_calls(b, var, call)?;
            binary(*op, a, b)?
        }
        Expr::If(branches, other) => {
            for (c, v) in branches {
                match eval_calls(c, var, call)? {
                    Value::Bool(true) => return eval_calls(v, var, call),
                    Value::Bool(false) => {}
                    v => {
                        return Err(EvalError::Invalid(format!(
                            "`if` condition is {v}, not a Boolean"
                        )))
                    }
                }
            }
            eval_calls(other, var, call)?
        }
        Expr::Builtin(b, args) => builtin(*b, args, var, call)?,
        Expr::Call { name, args, .. } if name == "String" => {
            let v = args.first().map(|a| eval_calls(a, var, call)).transpose()?;
            Value::String(
                v.map(|v| match v {
                    Value::String(s) => s,
                    Value::Real(x) => format!("{x}"),
                    v => v.to_string(),
                })
                .unwrap_or_default(),
            )
        }
        Expr::Call { name, args, output } => {
            let vals = args
                .iter()
                .map(|a| eval_calls(a, var, call))
                .collect::<Result<Vec<_>, _>>()?;
            call(name, &vals, *output)?
        }
    })
}

fn num(v: &Value) -> Result<f64, EvalError> {
    v.as_f64()
        .ok_or_else(|| EvalError::Invalid(format!("{v} is not a number")))
}

fn binary(op: BinOp, a: Value, b: Value) -> Result<Value, EvalError> {
    use Value::*;
    let overflow = || EvalError::Invalid("integer overflow".into());
    Ok(match (op, &a, &b) {
        (BinOp::And, Bool(x), Bool(y)) => Bool(*x && *y),
        (BinOp::Or, Bool(x), Bool(y)) => Bool(*x || *y),
        (BinOp::Add | BinOp::ElemAdd, String(x), String(y)) => String(format!("{x}{y}")),
        (BinOp::Add | BinOp::ElemAdd, Integer(x), Integer(y)) => {
            Integer(x.checked_add(*y).ok_or_else(overflow)?)
        }
        (BinOp::Sub | BinOp::ElemSub, Integer(x), Integer(y)) => {
            Integer(x.checked_sub(*y).ok_or_else(overflow)?)
        }
        (BinOp::Mul | BinOp::ElemMul, Integer(x), Integer(y)) => {
            Integer(x.checked_mul(*y).ok_or_else(overflow)?)
        }
        (BinOp::Eq, String(x), String(y)) => Bool(x == y),
        (BinOp::Ne, String(x), String(y)) => Bool(x != y),
        (BinOp::Eq, Bool(x), Bool(y)) => Bool(x == y),
        (BinOp::Ne, Bool(x), Bool(y)) => Bool(x != y),
        (BinOp::Pow | BinOp::ElemPow, Integer(x), Integer(y)) if *y >= 0 => {
            let e = u32::try_from(*y).map_err(|_| overflow())?;
            Integer(x.checked_pow(e).ok_or_else(overflow)?)
        }
        _ => {
            let (x, y) = (num(&a)?, num(&b)?);
            match op {
                BinOp::Add | BinOp::ElemAdd => Real(x + y),
                BinOp::Sub | BinOp::ElemSub => Real(x - y),
                BinOp::Mul | BinOp::ElemMul => Real(x * y),
                BinOp::Div | BinOp::ElemDiv => {
                    if y == 0.0 {
                        return Err(EvalError::Invalid("division by zero".into()));
                    }
                    Real(x / y)
                }
                BinOp::Pow | BinOp::ElemPow => Real(x.powf(y)),
                BinOp::Eq => Bool(x == y),
                BinOp::Ne => Bool(x != y),
                BinOp::Lt => Bool(x < y),
                BinOp::Le => Bool(x <= y),
                BinOp::Gt => Bool(x > y),
                BinOp::Ge => Bool(x >= y),
                BinOp::And | BinOp::Or => {
                    return Err(EvalError::Invalid(format!(
                        "`{}` needs Boolean operands",
                        op.symbol()
                    )))
                }
            }
        }
    })
}

fn builtin(
    b: Builtin,
    args: &[Expr],
    var: &mut dyn FnMut(VarId) -> Result<Value, EvalError>,
    call: CallFn<'_>,
) -> Result<Value, EvalError> {
    use Builtin::*;
    match b {
        Der | Pre | Edge | Change | Sample | Delay => return Err(EvalError::TimeVarying(b.name())),
        Initial | Terminal => return Err(EvalError::TimeVarying(b.name())),
        _ => {}
    }
    let vals = args
        .iter()
        .map(|a| eval_calls(a, var, call))
        .collect::<Result<Vec<_>, _>>()?;
    let x = |i: usize| -> Result<f64, EvalError> {
        vals.get(i)
            .ok_or_else(|| EvalError::Invalid(format!("{} needs more arguments", b.name())))
            .and_then(num)
    };
    let real = |v: f64| -> Result<Value, EvalError> {
        if v.is_finite() {
            Ok(Value::Real(v))
        } else {
            Err(EvalError::Invalid(format!("{} gives {v}", b.name())))
        }
    };
    let both_int = vals.len() == 2 && vals.iter().all(|v| matches!(v, Value::Integer(_)));
    match b {
        NoEvent => vals
            .into_iter()
            .next()
            .ok_or_else(|| EvalError::Invalid("noEvent needs an argument".into())),
        Smooth => vals
            .into_iter()
            .nth(1)
            .ok_or_else(|| EvalError::Invalid("smooth needs two arguments".into())),
        Homotopy => vals
            .into_iter()
            .next()
            .ok_or_else(|| EvalError::Invalid("homotopy needs an argument".into())),
        Sin => real(x(0)?.sin()),
        Cos => real(x(0)?.cos()),
        Tan => real(x(0)?.tan()),
        Asin => real(x(0)?.asin()),
        Acos => real(x(0)?.acos()),
        Atan => real(x(0)?.atan()),
        Atan2 => real(x(0)?.atan2(x(1)?)),
        Sinh => real(x(0)?.sinh()),
        Cosh => real(x(0)?.cosh()),
        Tanh => real(x(0)?.tanh()),
        Exp => real(x(0)?.exp()),
        Log => real(x(0)?.ln()),
        Log10 => real(x(0)?.log10()),
        Sqrt => real(x(0)?.sqrt()),
        Abs => match vals.first() {
            Some(Value::Integer(i)) => Ok(Value::Integer(i.abs())),
            _ => real(x(0)?.abs()),
        },
        Sign => {
            let v = x(0)?;
            Ok(Value::Integer(if v > 0.0 {
                1
            } else if v < 0.0 {
                -1
            } else {
                0
            }))
        }
        Min | Max => {
            if both_int {
                let (a, c) = (vals[0].as_i64().unwrap_or(0), vals[1].as_i64().unwrap_or(0));
                Ok(Value::Integer(if b == Min { a.min(c) } else { a.max(c) }))
            } else {
                real(if b == Min {
                    x(0)?.min(x(1)?)
                } else {
                    x(0)?.max(x(1)?)
                })
            }
        }
        Floor => real(x(0)?.floor()),
        Ceil => real(x(0)?.ceil()),
        IntegerOf => Ok(Value::Integer(x(0)?.floor() as i64)),
        Div | Mod | Rem => {
            let (a, d) = (x(0)?, x(1)?);
            if d == 0.0 {
                return Err(EvalError::Invalid(format!(
                    "{}(_, 0): division by zero",
                    b.name()
                )));
            }
            let v = match b {
                Div => (a / d).trunc(),
                Mod => a - (a / d).floor() * d,
                _ => a - (a / d).trunc() * d,
            };
            if both_int {
                Ok(Value::Integer(v as i64))
            } else {
                real(v)
            }
        }
        SemiLinear => {
            let (a, p, n) = (x(0)?, x(1)?, x(2)?);
            real(if a >= 0.0 { a * p } else { a * n })
        }
        _ => Err(EvalError::TimeVarying(b.name())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ev(e: &Expr) -> Result<Value, EvalError> {
        eval(e, &mut |v| Err(EvalError::NotConstant(v)))
    }

    #[test]
    fn arithmetic_follows_modelica_types() {
        let two = Expr::Integer(2);
        let e = Expr::binary(BinOp::Mul, two.clone(), Expr::Integer(3));
        assert_eq!(ev(&e), Ok(Value::Integer(6)));
        let e = Expr::binary(BinOp::Div, Expr::Integer(1), Expr::Integer(2));
        assert_eq!(ev(&e), Ok(Value::Real(0.5)));
        let e = Expr::binary(BinOp::Div, Expr::Integer(1), Expr::Integer(0));
        assert!(matches!(ev(&e), Err(EvalError::Invalid(_))));
        assert_eq!(
            ev(&Expr::Builtin(
                Builtin::Mod,
                vec![Expr::Integer(-7), Expr::Integer(3)]
            )),
            Ok(Value::Integer(2))
        );
        assert_eq!(
            ev(&Expr::Builtin(
                Builtin::Rem,
                vec![Expr::Integer(-7), Expr::Integer(3)]
            )),
            Ok(Value::Integer(-1))
        );
        assert_eq!(ev(&Expr::Var(3)), Err(EvalError::NotConstant(3)));
        assert!(matches!(
            ev(&Expr::Builtin(Builtin::Sqrt, vec![Expr::Real(-1.0)])),
            Err(EvalError::Invalid(_))
        ));
    }
}
