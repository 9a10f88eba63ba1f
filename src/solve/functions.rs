//! An interpreter for user functions (`function ... algorithm ... end`), so that the
//! compiled tapes can call them. Scalar inputs and outputs; loops were unrolled by the
//! flattener where their ranges were constant, `while` runs here (with a bound).

use std::cell::Cell;
use std::collections::HashMap;

use crate::eval::{eval_calls, EvalError};
use crate::expr::FunctionTable;
use crate::flat::{FlatModel, Function, ScalarType, Statement, Value};

/// Most nested calls (recursive functions) before giving up.
const MAX_DEPTH: usize = 200;
/// Most iterations of one `while` loop.
const MAX_ITERATIONS: usize = 10_000_000;

pub struct Interpreter {
    functions: Vec<Function>,
    by_name: HashMap<String, usize>,
    /// Graph function index → position in `functions`.
    graph_index: Vec<Option<usize>>,
    depth: Cell<usize>,
}

enum Flow {
    Normal,
    Break,
    Return,
}

impl Interpreter {
    /// Interpreter for the model's functions; `graph_names` is the expression graph's
    /// function table (its indices are what tapes call).
    pub fn new(model: &FlatModel, graph_names: &[String]) -> Interpreter {
        let functions: Vec<Function> = model.functions.values().cloned().collect();
        Interpreter::with_graph(functions, graph_names)
    }

    /// Interpreter for `functions`, called by name only (the flattener evaluates parameter
    /// bindings and array sizes that call functions with it).
    pub fn for_functions(functions: Vec<Function>) -> Interpreter {
        Interpreter::with_graph(functions, &[])
    }

    fn with_graph(functions: Vec<Function>, graph_names: &[String]) -> Interpreter {
        let by_name: HashMap<String, usize> = functions
            .iter()
            .enumerate()
            .map(|(i, f)| (f.name.clone(), i))
            .collect();
        let graph_index = graph_names
            .iter()
            .map(|n| by_name.get(n).copied())
            .collect();
        Interpreter {
            functions,
            by_name,
            graph_index,
            depth: Cell::new(0),
        }
    }

    /// Call function `name` with `args`; the value of output number `output`.
    pub fn call_named(
        &self,
        name: &str,
        args: &[Value],
        output: usize,
    ) -> Result<Value, EvalError> {
        let Some(&i) = self.by_name.get(name) else {
            return Err(EvalError::Invalid(format!("unknown function `{name}`")));
        };
        let f = &self.functions[i];
        if self.depth.get() >= MAX_DEPTH {
            return Err(EvalError::Invalid(format!(
                "`{name}` recursed more than {MAX_DEPTH} levels deep"
            )));
        }
        self.depth.set(self.depth.get() + 1);
        let r = self.run(f, args);
        self.depth.set(self.depth.get() - 1);
        let locals = r?;
        let Some(&out) = f.outputs.get(output) else {
            return Err(EvalError::Invalid(format!(
                "`{name}` has no output {}",
                output + 1
            )));
        };
        Ok(locals[out].clone())
    }

    fn run(&self, f: &Function, args: &[Value]) -> Result<Vec<Value>, EvalError> {
        if args.len() != f.inputs.len() {
            return Err(EvalError::Invalid(format!(
                "`{}` takes {} inputs, got {}",
                f.name,
                f.inputs.len(),
                args.len()
            )));
        }
        let mut locals: Vec<Value> = f.variables.iter().map(|v| zero(v.ty)).collect();
        for (&i, a) in f.inputs.iter().zip(args) {
            locals[i] = coerce(f.variables[i].ty, a.clone());
        }
        // Defaults of outputs and locals, in declaration order.
        for (i, v) in f.variables.iter().enumerate() {
            if f.inputs.contains(&i) {
                continue;
            }
            if let Some(e) = v.binding.as_ref().or(v.start.as_ref()) {
                let val = self.eval(e, &locals)?;
                locals[i] = coerce(v.ty, val);
            }
        }
        self.block(&f.body, &mut locals, f)?;
        Ok(locals)
    }

    fn eval(&self, e: &crate::flat::Expr, locals: &[Value]) -> Result<Value, EvalError> {
        eval_calls(
            e,
            &mut |v| locals.get(v).cloned().ok_or(EvalError::NotConstant(v)),
            &|name, args, out| self.call_named(name, args, out),
        )
    }

    fn block(
        &self,
        stmts: &[Statement],
        locals: &mut Vec<Value>,
        f: &Function,
    ) -> Result<Flow, EvalError> {
        for s in stmts {
            match self.statement(s, locals, f)? {
                Flow::Normal => {}
                other => return Ok(other),
            }
        }
        Ok(Flow::Normal)
    }

    fn statement(
        &self,
        s: &Statement,
        locals: &mut Vec<Value>,
        f: &Function,
    ) -> Result<Flow, EvalError> {
        match s {
            Statement::Assign { var, value, .. } => {
                let v = self.eval(value, locals)?;
                let ty = f
                    .variables
                    .get(*var)
                    .map(|x| x.ty)
                    .unwrap_or(ScalarType::Real);
                if let Some(slot) = locals.get_mut(*var) {
                    *slot = coerce(ty, v);
                }
            }
            Statement::If {
                branches,
                otherwise,
            } => {
                for (c, body) in branches {
                    if self.eval(c, locals)? == Value::Bool(true) {
                        return self.block(body, locals, f);
                    }
                }
                return self.block(otherwise, locals, f);
            }
            Statement::While { condition, body } => {
                let mut n = 0;
                while self.eval(condition, locals)? == Value::Bool(true) {
                    n += 1;
                    if n > MAX_ITERATIONS {
                        return Err(EvalError::Invalid(format!(
                            "a `while` loop in `{}` ran {MAX_ITERATIONS} times without ending",
                            f.name
                        )));
                    }
                    match self.block(body, locals, f)? {
                        Flow::Break => break,
                        Flow::Return => return Ok(Flow::Return),
                        Flow::Normal => {}
                    }
                }
            }
            Statement::Assert {
                condition, message, ..
            } => {
                if self.eval(condition, locals)? != Value::Bool(true) {
                    let m = self
                        .eval(message, locals)
                        .map(|v| v.to_string())
                        .unwrap_or_default();
                    return Err(EvalError::Invalid(format!(
                        "assertion in `{}` failed: {m}",
                        f.name
                    )));
                }
            }
            Statement::Break => return Ok(Flow::Break),
            Statement::Return => return Ok(Flow::Return),
            Statement::When { .. } | Statement::Reinit { .. } | Statement::Terminate { .. } => {
                return Err(EvalError::Invalid(format!(
                    "`{}` uses when/reinit/terminate, which functions cannot",
                    f.name
                )));
            }
        }
        Ok(Flow::Normal)
    }
}

fn zero(ty: ScalarType) -> Value {
    match ty {
        ScalarType::Real => Value::Real(0.0),
        ScalarType::Integer => Value::Integer(0),
        ScalarType::Boolean => Value::Bool(false),
        ScalarType::String => Value::String(String::new()),
    }
}

fn coerce(ty: ScalarType, v: Value) -> Value {
    match (ty, v) {
        (ScalarType::Real, v) => Value::Real(v.as_f64().unwrap_or(f64::NAN)),
        (ScalarType::Integer, Value::Real(x)) => Value::Integer(x.round() as i64),
        (ScalarType::Boolean, Value::Real(x)) => Value::Bool(x != 0.0),
        (_, v) => v,
    }
}

impl FunctionTable for Interpreter {
    fn call(&self, f: usize, args: &[f64], output: usize) -> Result<f64, String> {
        let Some(Some(i)) = self.graph_index.get(f) else {
            return Err(format!("unknown function #{f}"));
        };
        let func = &self.functions[*i];
        let vals: Vec<Value> = args
            .iter()
            .zip(&func.inputs)
            .map(|(a, &k)| coerce(func.variables[k].ty, Value::Real(*a)))
            .collect();
        let name = func.name.clone();
        match self.call_named(&name, &vals, output) {
            Ok(v) => v
                .as_f64()
                .ok_or_else(|| format!("`{name}` returned {v}, not a number")),
            Err(e) => Err(format!("{e:?}")),
        }
    }
}
