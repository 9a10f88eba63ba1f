//! User-defined functions: instantiated once each in a hidden instance, their algorithm
//! translated to flat statements, then given a local variable table at the end.

use indexmap::IndexMap;

use crate::ast::{self, Causality, ClassKind};
use crate::diagnostics::{Code, Diagnostic, Span};
use crate::flat::{self, Expr, Value, VarId};

use super::{remap_expr, remap_statement, Flattener, InstKind, InstanceId, Node, Scope, Slot};

#[derive(Debug)]
pub(crate) struct FnState {
    inst: InstanceId,
    inputs: Vec<(String, VarId)>,
    outputs: Vec<(String, VarId)>,
    body: Vec<flat::Statement>,
    span: Span,
    /// Its declaration was rejected (reported once): later calls are follow-on errors.
    failed: bool,
}

pub(crate) type Functions = IndexMap<String, FnState>;

type Iters = [(String, Value)];

impl<'a> Flattener<'a> {
    /// Translate a call of a user function; returns the call and its number of outputs.
    pub(crate) fn user_call(
        &mut self,
        func: &ast::ComponentRef,
        args: &ast::FunctionArgs,
        scope: Scope,
        iters: &Iters,
        span: Span,
    ) -> Result<(Expr, usize), Diagnostic> {
        let name = ast::Name {
            global: func.global,
            parts: func.parts.iter().map(|p| p.ident.clone()).collect(),
            span: func.span,
        };
        let class = self.lookup_class_scoped(scope, &name).map_err(|d| {
            let mut d = d.at(func.span);
            d.message = format!("unknown function `{}`", name.dotted());
            d
        })?;
        let def = self.lib.get(class).def.clone();
        if !matches!(def.kind, ClassKind::Function | ClassKind::OperatorFunction) {
            return Err(Diagnostic::new(
                Code::InvalidUse,
                format!(
                    "`{}` is a {}, not a function",
                    name.dotted(),
                    def.kind.keyword()
                ),
            )
            .at(func.span));
        }
        let full = self.lib.get(class).full_name.clone();
        self.declare_function(&full, class)?;
        let Some(state) = self.functions.get(&full) else {
            return Err(Diagnostic::new(
                Code::InvalidUse,
                format!("function `{full}` could not be prepared"),
            )
            .at(span));
        };
        if state.failed {
            return Err(Diagnostic::new(
                Code::InvalidUse,
                format!("`{full}` cannot be called: its declaration was rejected"),
            )
            .at(span)
            .follow_on());
        }
        let inputs = state.inputs.clone();
        let n_out = state.outputs.len();
        if !args.iterators.is_empty() {
            return Err(super::unsupported(
                "reduction iterators on user functions",
                span,
            ));
        }
        if args.positional.len() > inputs.len() {
            return Err(Diagnostic::new(
                Code::BadArguments,
                format!(
                    "`{full}` takes {} argument(s), but {} were given",
                    inputs.len(),
                    args.positional.len()
                ),
            )
            .at(span));
        }
        let mut given: Vec<Option<Expr>> = vec![None; inputs.len()];
        for (k, a) in args.positional.iter().enumerate() {
            let v = self.translate(a, scope, iters)?;
            given[k] = Some(self.expect_scalar(&v, "a function argument", a.span)?);
        }
        for na in &args.named {
            let Some(k) = inputs.iter().position(|(n, _)| *n == na.name.name) else {
                return Err(Diagnostic::new(
                    Code::BadArguments,
                    format!("`{full}` has no input `{}`", na.name.name),
                )
                .at(na.name.span));
            };
            if given[k].is_some() {
                return Err(Diagnostic::new(
                    Code::BadArguments,
                    format!("input `{}` is given twice", na.name.name),
                )
                .at(na.name.span));
            }
            let v = self.translate(&na.value, scope, iters)?;
            given[k] = Some(self.expect_scalar(&v, "a function argument", na.value.span)?);
        }
        let mut call_args = Vec::new();
        for (k, g) in given.into_iter().enumerate() {
            match g {
                Some(e) => call_args.push(e),
                None => {
                    let (iname, iv) = &inputs[k];
                    let default = self.model.variables[*iv].binding.clone();
                    let value = default.and_then(|d| self.eval_flat(&d).ok());
                    match value {
                        Some(v) => call_args.push(v.to_expr()),
                        None => {
                            return Err(Diagnostic::new(
                                Code::BadArguments,
                                format!("`{full}` needs its input `{iname}`"),
                            )
                            .at(span))
                        }
                    }
                }
            }
        }
        Ok((
            Expr::Call {
                name: full,
                args: call_args,
                output: 0,
            },
            n_out,
        ))
    }

    /// Instantiate a function once (its locals are hidden variables).
    fn declare_function(
        &mut self,
        full: &str,
        class: crate::library::ClassId,
    ) -> Result<(), Diagnostic> {
        if self.functions.contains_key(full) {
            return Ok(());
        }
        let span = self.lib.get(class).def.name.span;
        let inst = self.new_instance(full.to_string(), None, InstKind::Function);
        self.functions.insert(
            full.to_string(),
            FnState {
                inst,
                inputs: vec![],
                outputs: vec![],
                body: vec![],
                span,
                failed: false,
            },
        );
        let r = self.prepare_function(full, class, inst, span);
        if r.is_err() {
            if let Some(st) = self.functions.get_mut(full) {
                st.failed = true;
            }
        }
        r
    }

    /// Instantiate a function's variables and translate its algorithm.
    fn prepare_function(
        &mut self,
        full: &str,
        class: crate::library::ClassId,
        inst: InstanceId,
        span: Span,
    ) -> Result<(), Diagnostic> {
        self.fill_instance(inst, class, &super::Mod::default())?;
        let names: Vec<String> = self.instances[inst].slots.keys().cloned().collect();
        let mut inputs = Vec::new();
        let mut outputs = Vec::new();
        for n in names {
            let node = self.ensure_slot(inst, &n)?;
            let causality = match self.instances[inst].slots.get(&n) {
                Some(Slot::Done(Node::Var(v))) => Some((self.model.variables[*v].causality, *v)),
                Some(Slot::Done(Node::Array(..))) => {
                    return Err(super::unsupported(
                        "array variables in functions",
                        self.model.variables.last().map(|v| v.span).unwrap_or(span),
                    ));
                }
                _ => None,
            };
            let _ = node;
            match causality {
                Some((Causality::Input, v)) => inputs.push((n, v)),
                Some((Causality::Output, v)) => outputs.push((n, v)),
                _ => {}
            }
        }
        if outputs.is_empty() {
            return Err(super::unsupported("functions without outputs", span));
        }
        // Known before the body is translated, so that a recursive call checks its arguments.
        if let Some(st) = self.functions.get_mut(full) {
            st.inputs = inputs;
            st.outputs = outputs;
        }
        let mut body = Vec::new();
        let sections = self.instances[inst].sections.clone();
        for s in sections {
            let scope = Scope {
                instance: Some(inst),
                class: s.class,
            };
            if let ast::ClassBody::Long(l) = &s.def.body {
                for sec in &l.sections {
                    match sec {
                        ast::Section::Algorithm { statements, .. } => {
                            body.extend(self.translate_statements(statements, scope, &[], true)?);
                        }
                        ast::Section::Equations { span, .. } => {
                            return Err(Diagnostic::new(
                                Code::InvalidUse,
                                "a function cannot have equations; use an algorithm section",
                            )
                            .at(*span));
                        }
                        _ => {}
                    }
                }
            }
        }
        if let Some(st) = self.functions.get_mut(full) {
            st.body = body;
        }
        Ok(())
    }

    /// Give each function its own local variable table.
    pub(crate) fn build_functions(&mut self) -> IndexMap<String, flat::Function> {
        let mut out = IndexMap::new();
        for (name, st) in &self.functions {
            let mut map = vec![usize::MAX; self.meta.len()];
            let mut vars = Vec::new();
            let order: Vec<VarId> = st
                .inputs
                .iter()
                .map(|x| x.1)
                .chain(st.outputs.iter().map(|x| x.1))
                .chain((0..self.meta.len()).filter(|v| {
                    self.meta[*v].owner == st.inst
                        && !st.inputs.iter().chain(&st.outputs).any(|x| x.1 == *v)
                }))
                .collect();
            for v in order {
                if map[v] == usize::MAX {
                    map[v] = vars.len();
                    vars.push(v);
                }
            }
            let mut variables: Vec<flat::Variable> = Vec::new();
            for v in &vars {
                let mut var = self.function_var(*v);
                let prefix = format!("{name}.");
                if let Some(local) = var.name.strip_prefix(&prefix) {
                    var.name = local.to_string();
                }
                if let Some(b) = &mut var.binding {
                    remap_expr(b, &map);
                }
                variables.push(var);
            }
            let mut body = st.body.clone();
            for s in &mut body {
                remap_statement(s, &map);
            }
            out.insert(
                name.clone(),
                flat::Function {
                    name: name.clone(),
                    variables,
                    inputs: (0..st.inputs.len()).collect(),
                    outputs: (st.inputs.len()..st.inputs.len() + st.outputs.len()).collect(),
                    body,
                    span: st.span,
                },
            );
        }
        out
    }

    fn function_var(&self, v: VarId) -> flat::Variable {
        self.model.variables[v].clone()
    }
}
