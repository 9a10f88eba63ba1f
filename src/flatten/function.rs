//! User-defined functions: instantiated once each in a hidden instance, their algorithm
//! translated to flat statements, then given a local variable table at the end.

use indexmap::IndexMap;

use crate::ast::{self, Causality, ClassKind};
use crate::diagnostics::{Code, Diagnostic, Span};
use crate::flat::{self, Expr, Value, VarId};

use super::expr::Val;
use super::{remap_expr, remap_statement, Flattener, InstKind, InstanceId, Node, Scope, Slot};

/// An input or output of a function: its sizes and its scalar variables (row-major).
#[derive(Debug, Clone)]
pub(crate) struct Port {
    pub name: String,
    pub dims: Vec<usize>,
    pub vars: Vec<VarId>,
}

#[derive(Debug)]
pub(crate) struct FnState {
    inst: InstanceId,
    inputs: Vec<Port>,
    outputs: Vec<Port>,
    body: Vec<flat::Statement>,
    span: Span,
    /// Its declaration was rejected (reported once): later calls are follow-on errors.
    failed: bool,
}

pub(crate) type Functions = IndexMap<String, FnState>;

type Iters = [(String, Value)];

/// A translated call of a user function: the scalar arguments, and where each output's
/// elements are among the function's scalar outputs.
pub(crate) struct UserCall {
    pub name: String,
    pub args: Vec<Expr>,
    /// (first scalar output, sizes) per declared output.
    pub outputs: Vec<(usize, Vec<usize>)>,
}

impl UserCall {
    /// Output `k` as a value: one call expression per element.
    pub fn output(&self, k: usize) -> Option<Val> {
        let (first, dims) = self.outputs.get(k)?;
        let call = |j: usize| Expr::Call {
            name: self.name.clone(),
            args: self.args.clone(),
            output: first + j,
        };
        Some(if dims.is_empty() {
            Val::S(call(0))
        } else {
            let n: usize = dims.iter().product();
            Val::A(dims.clone(), (0..n).map(call).collect())
        })
    }
}

impl<'a> Flattener<'a> {
    /// Translate a call of a user function. A function with inputs of unknown size
    /// (`input Real x[:]`) is instantiated once per combination of argument sizes, so its
    /// sizes are known inside it (`size(x, 1)`, outputs sized by inputs, `for` ranges).
    pub(crate) fn user_call(
        &mut self,
        func: &ast::ComponentRef,
        args: &ast::FunctionArgs,
        scope: Scope,
        iters: &Iters,
        span: Span,
    ) -> Result<UserCall, Diagnostic> {
        let name = function_name(func);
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
        if def.partial {
            return Err(Diagnostic::new(
                Code::InvalidUse,
                format!("`{}` is a partial function and cannot be called", name.dotted()),
            )
            .at(func.span)
            .also(def.name.span, "declared partial here")
            .with_help("call a function that extends it and completes it, or redeclare it with one (spec 12.2)"));
        }
        let full = self.lib.get(class).full_name.clone();
        if !args.iterators.is_empty() {
            return Err(super::unsupported(
                "reduction iterators on user functions",
                span,
            ));
        }
        let mut positional = Vec::new();
        for a in &args.positional {
            positional.push((self.translate(a, scope, iters)?, a.span));
        }
        let mut named = Vec::new();
        for na in &args.named {
            named.push((
                na.name.clone(),
                self.translate(&na.value, scope, iters)?,
                na.value.span,
            ));
        }
        let mut sizes = Sizes {
            positional: positional.iter().map(|(v, _)| v.dims()).collect(),
            named: named
                .iter()
                .map(|(n, v, _)| (n.name.clone(), v.dims()))
                .collect(),
            values: Vec::new(),
        };
        // Inputs that size the function's arrays (`output Real y[n]`) must be known here:
        // the function is instantiated once per value, as it is per size.
        let (input_order, sizing) = sizing_inputs(&def);
        let given_args = positional
            .iter()
            .enumerate()
            .filter_map(|(k, (v, at))| input_order.get(k).map(|n| (n.clone(), v, *at)))
            .chain(named.iter().map(|(n, v, at)| (n.name.clone(), v, *at)));
        let mut values = Vec::new();
        for (input, v, at) in given_args {
            if !sizing.contains(&input) {
                continue;
            }
            let Some(e) = v.clone().scalar() else {
                continue;
            };
            let value = self.eval_flat(&e).map_err(|err| {
                let mut d = self.eval_error(err, at);
                d.message = format!(
                    "input `{input}` of `{full}` sizes arrays of the function, so it must be known before simulation: {}",
                    d.message
                );
                d
            })?;
            values.push((input, value));
        }
        sizes.values = values;
        let key = sizes.key(&full);
        self.declare_function(&key, class, &sizes)?;
        let Some(state) = self.functions.get(&key) else {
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
        let mut outputs = Vec::new();
        let mut first = 0;
        for o in &state.outputs {
            outputs.push((first, o.dims.clone()));
            first += o.vars.len();
        }
        if positional.len() > inputs.len() {
            return Err(Diagnostic::new(
                Code::BadArguments,
                format!(
                    "`{full}` takes {} argument(s), but {} were given",
                    inputs.len(),
                    positional.len()
                ),
            )
            .at(span));
        }
        let mut given: Vec<Option<(Val, Span)>> = vec![None; inputs.len()];
        for (k, a) in positional.into_iter().enumerate() {
            given[k] = Some(a);
        }
        for (n, v, at) in named {
            let Some(k) = inputs.iter().position(|p| p.name == n.name) else {
                return Err(Diagnostic::new(
                    Code::BadArguments,
                    format!("`{full}` has no input `{}`", n.name),
                )
                .at(n.span));
            };
            if given[k].is_some() {
                return Err(Diagnostic::new(
                    Code::BadArguments,
                    format!("input `{}` is given twice", n.name),
                )
                .at(n.span));
            }
            given[k] = Some((v, at));
        }
        let mut call_args = Vec::new();
        for (port, g) in inputs.iter().zip(given) {
            match g {
                Some((v, at)) => {
                    if v.dims() != port.dims {
                        return Err(Diagnostic::new(
                            Code::TypeMismatch,
                            format!(
                                "input `{}` of `{full}` has sizes {}, but the argument has {}",
                                port.name,
                                super::expr::show_dims(&port.dims),
                                super::expr::show_dims(&v.dims())
                            ),
                        )
                        .at(at));
                    }
                    call_args.extend(v.into_elements());
                }
                None => {
                    for &iv in &port.vars {
                        let default = self.model.variables[iv].binding.clone();
                        match default.and_then(|d| self.eval_flat(&d).ok()) {
                            Some(v) => call_args.push(v.to_expr()),
                            None => {
                                return Err(Diagnostic::new(
                                    Code::BadArguments,
                                    format!("`{full}` needs its input `{}`", port.name),
                                )
                                .at(span))
                            }
                        }
                    }
                }
            }
        }
        Ok(UserCall {
            name: key,
            args: call_args,
            outputs,
        })
    }

    /// Instantiate a function once per set of argument sizes (its locals are hidden
    /// variables).
    fn declare_function(
        &mut self,
        key: &str,
        class: crate::library::ClassId,
        sizes: &Sizes,
    ) -> Result<(), Diagnostic> {
        if self.functions.contains_key(key) {
            return Ok(());
        }
        let span = self.lib.get(class).def.name.span;
        let inst = self.new_instance(key.to_string(), None, InstKind::Function);
        self.functions.insert(
            key.to_string(),
            FnState {
                inst,
                inputs: vec![],
                outputs: vec![],
                body: vec![],
                span,
                failed: false,
            },
        );
        let r = self.prepare_function(key, class, inst, span, sizes);
        self.functions_prepared += 1;
        if r.is_err() {
            if let Some(st) = self.functions.get_mut(key) {
                st.failed = true;
            }
        }
        r
    }

    /// Instantiate a function's variables (inputs of unknown size take the sizes of the
    /// arguments) and translate its algorithm.
    fn prepare_function(
        &mut self,
        full: &str,
        class: crate::library::ClassId,
        inst: InstanceId,
        span: Span,
        sizes: &Sizes,
    ) -> Result<(), Diagnostic> {
        let def = self.lib.get(class).def.clone();
        if let ast::ClassBody::Long(l) = &def.body {
            for sec in &l.sections {
                if let ast::Section::External(ext) = sec {
                    let c_name = ext
                        .function
                        .as_ref()
                        .map_or(def.name.name.as_str(), |f| f.name.as_str());
                    let language = ext.language.as_deref().unwrap_or("C");
                    return Err(super::unsupported(
                        &format!(
                            "external functions (`{full}` calls the {language} function `{c_name}`; oleo runs no foreign code)"
                        ),
                        ext.span,
                    )
                    .with_help("write the function's algorithm in Modelica"));
                }
            }
        }
        self.fill_instance(inst, class, &super::Mod::default())?;
        let declared: Vec<(String, Causality)> = self.instances[inst]
            .slots
            .iter()
            .filter_map(|(n, s)| match s {
                Slot::Pending(d) => Some((n.clone(), d.comp.type_prefixes.causality)),
                _ => None,
            })
            .collect();
        let input_names: Vec<String> = declared
            .iter()
            .filter(|(_, c)| *c == Causality::Input)
            .map(|(n, _)| n.clone())
            .collect();
        for (k, dims) in sizes.positional.iter().enumerate() {
            if let Some(n) = input_names.get(k) {
                self.argument_sizes.insert((inst, n.clone()), dims.clone());
            }
        }
        for (n, dims) in &sizes.named {
            self.argument_sizes.insert((inst, n.clone()), dims.clone());
        }
        for (n, value) in &sizes.values {
            if let Some(Node::Var(v)) = self.ensure_slot(inst, n)? {
                self.model.variables[v].value = Some(value.clone());
            }
        }
        // A sizing input left to its default takes the default's value.
        for n in sizing_inputs(&def).1 {
            if sizes.values.iter().any(|(g, _)| *g == n) {
                continue;
            }
            if let Some(Node::Var(v)) = self.ensure_slot(inst, &n)? {
                if let Some(b) = self.model.variables[v].binding.clone() {
                    if let Ok(value) = self.eval_flat(&b) {
                        self.model.variables[v].value = Some(value);
                    }
                }
            }
        }
        let names: Vec<String> = self.instances[inst].slots.keys().cloned().collect();
        let mut inputs = Vec::new();
        let mut outputs = Vec::new();
        for n in names {
            let Some(node) = self.ensure_slot(inst, &n)? else {
                continue;
            };
            let Some((dims, vars)) = scalar_vars(&node) else {
                continue;
            };
            // The declared causality (an empty array has no variable to ask).
            let causality = match declared.iter().find(|(d, _)| *d == n) {
                Some((_, c)) => *c,
                None => match vars.first() {
                    Some(&first) => self.model.variables[first].causality,
                    None => Causality::None,
                },
            };
            let port = Port {
                name: n,
                dims,
                vars,
            };
            match causality {
                Causality::Input => inputs.push(port),
                Causality::Output => outputs.push(port),
                Causality::None => {}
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

    /// The type of scalar output `output` of the function instance `key`.
    pub(crate) fn function_output_type(
        &self,
        key: &str,
        output: usize,
    ) -> Option<flat::ScalarType> {
        let st = self.functions.get(key)?;
        let v = st.outputs.iter().flat_map(|p| p.vars.iter()).nth(output)?;
        Some(self.model.variables.get(*v)?.ty)
    }

    /// Give each function its own local variable table.
    pub(crate) fn build_functions(&mut self) -> IndexMap<String, flat::Function> {
        let mut out = IndexMap::new();
        for (name, st) in &self.functions {
            let mut map = vec![usize::MAX; self.meta.len()];
            let mut vars = Vec::new();
            let ports: Vec<VarId> = st
                .inputs
                .iter()
                .chain(&st.outputs)
                .flat_map(|p| p.vars.iter().copied())
                .collect();
            let n_in: usize = st.inputs.iter().map(|p| p.vars.len()).sum();
            let n_out: usize = st.outputs.iter().map(|p| p.vars.len()).sum();
            let order: Vec<VarId> = ports
                .iter()
                .copied()
                .chain(
                    (0..self.meta.len())
                        .filter(|v| self.meta[*v].owner == st.inst && !ports.contains(v)),
                )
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
                    inputs: (0..n_in).collect(),
                    outputs: (n_in..n_in + n_out).collect(),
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

/// The sizes of a call's arguments: they select the function's instance.
pub(crate) struct Sizes {
    positional: Vec<Vec<usize>>,
    named: Vec<(String, Vec<usize>)>,
    /// Values of the scalar inputs that size arrays of the function.
    values: Vec<(String, Value)>,
}

impl Sizes {
    /// The function's name, with the argument sizes when any argument is an array
    /// (`Modelica.Math.Vectors.norm[3]`... written `norm_3`), so each size has its own.
    fn key(&self, full: &str) -> String {
        let mut parts: Vec<String> = Vec::new();
        let show = |d: &Vec<usize>| {
            d.iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join("x")
        };
        for d in &self.positional {
            parts.push(if d.is_empty() { "s".into() } else { show(d) });
        }
        for (n, d) in &self.named {
            if !d.is_empty() {
                parts.push(format!("{n}{}", show(d)));
            }
        }
        for (n, v) in &self.values {
            let shown: String = v
                .to_string()
                .chars()
                .map(|c| if c.is_ascii_alphanumeric() { c } else { 'm' })
                .collect();
            parts.push(format!("{n}{shown}"));
        }
        if self.values.is_empty()
            && self.positional.iter().all(Vec::is_empty)
            && self.named.iter().all(|(_, d)| d.is_empty())
        {
            return full.to_string();
        }
        format!("{full}_{}", parts.join("_"))
    }
}

/// The scalar variables of a variable or an array of variables (row-major), with sizes.
fn scalar_vars(node: &Node) -> Option<(Vec<usize>, Vec<VarId>)> {
    match node {
        Node::Var(v) => Some((vec![], vec![*v])),
        Node::Array(dims, items) => {
            let mut vars = Vec::new();
            let mut inner: Option<Vec<usize>> = None;
            for it in items.iter() {
                let (d, vs) = scalar_vars(it)?;
                if inner.as_ref().is_some_and(|i| *i != d) {
                    return None;
                }
                inner = Some(d);
                vars.extend(vs);
            }
            let mut all = dims.clone();
            all.extend(inner.unwrap_or_default());
            Some((all, vars))
        }
        Node::Inst(_) => None,
    }
}

/// The function's inputs in declaration order, and its scalar inputs that appear in an array
/// dimension of one of its declarations (`input Integer n; output Real y[n];`).
fn sizing_inputs(def: &ast::ClassDef) -> (Vec<String>, Vec<String>) {
    let mut inputs = Vec::new();
    let mut scalar_inputs = Vec::new();
    let mut in_dims = Vec::new();
    if let ast::ClassBody::Long(l) = &def.body {
        for sec in &l.sections {
            let ast::Section::Elements { elements, .. } = sec else {
                continue;
            };
            for el in elements {
                let ast::Element::Component(c) = el else {
                    continue;
                };
                if c.type_prefixes.causality == Causality::Input {
                    inputs.push(c.name.name.clone());
                    if c.dims.is_empty() && c.type_spec.dims.is_empty() {
                        scalar_inputs.push(c.name.name.clone());
                    }
                }
                for sub in c.dims.iter().chain(&c.type_spec.dims) {
                    if let ast::Subscript::Expr(e) = sub {
                        referenced_names(e, &mut in_dims);
                    }
                }
            }
        }
    }
    let sizing = scalar_inputs
        .iter()
        .filter(|n| in_dims.contains(n))
        .cloned()
        .collect();
    (inputs, sizing)
}

/// First identifiers of the component references in `e` (`n` in `2*n + size(x, 1)`).
fn referenced_names(e: &ast::Expr, out: &mut Vec<String>) {
    let mut refs = Vec::new();
    super::implicit_range::expr_refs(e, &mut refs);
    out.extend(
        refs.iter()
            .filter_map(|r| r.parts.first().map(|p| p.ident.name.clone())),
    );
}

/// The class name a call names (`Modelica.Math.sin` in `Modelica.Math.sin(x)`).
pub(crate) fn function_name(func: &ast::ComponentRef) -> ast::Name {
    ast::Name {
        global: func.global,
        parts: func.parts.iter().map(|p| p.ident.clone()).collect(),
        span: func.span,
    }
}
