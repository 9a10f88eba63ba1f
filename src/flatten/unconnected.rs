//! The connectors of the model's components, whether each is connected, and W201 for
//! those left open.
//!
//! The table (`FlatModel::connectors`) lets the balance check name an unconnected input
//! or flange as the cause of a missing equation. The warning follows the MSL convention:
//! every connector of a component the model declares must be connected, except
//! - connectors of the model itself (its interface, connected by whoever uses it);
//! - connectors inside components' own components: each class wires its own parts and
//!   is checked when it is the model (`oleo check Component.mo`);
//! - conditional connectors (`Support support if useSupport`): optional by design
//!   (Modelica 3.6 `mustBeConnected = "..."` makes an enabled one required again);
//! - protected connectors (internal wiring);
//! - outputs (reading a signal is optional) and inputs given a value by a modifier
//!   (`Torque t(tau = 1)`).
//!
//! Expandable connectors are not supported (E005), so they never get here.

use std::collections::{HashMap, HashSet};

use crate::ast;
use crate::diagnostics::{Code, Diagnostic, Span};
use crate::flat::{self, Causality, VarId};

use super::{index_suffix, indices, CompInfo, Flattener, InstKind, InstanceId, Node};

/// A connector (or input variable) declaration of a component, as instantiated.
#[derive(Debug, Clone)]
pub(crate) struct ConnectorDecl {
    owner: InstanceId,
    path: String,
    class: String,
    span: Span,
    connectable: bool,
    conditional: bool,
    must_be_connected: Option<String>,
    protected: bool,
    node: Node,
}

impl<'a> Flattener<'a> {
    /// Remember a component that is a connector of a model instance, or an `input`
    /// variable of a component (it has no connection, only a binding, to get its value).
    pub(crate) fn record_connector(
        &mut self,
        inst: InstanceId,
        info: &CompInfo,
        comp: &ast::Component,
        connector_class: Option<String>,
        node: &Node,
    ) {
        let owner = &self.instances[inst];
        if owner.kind != InstKind::Model {
            return; // inside a connector (a part of it), a record, a package or a function
        }
        let connectable = connector_class.is_some();
        let plain_input = !connectable
            && owner.parent.is_some()
            && info.causality == Causality::Input
            && matches!(node, Node::Var(_) | Node::Array(..));
        if !connectable && !plain_input {
            return;
        }
        let class = connector_class.unwrap_or_else(|| comp.type_spec.name.dotted());
        self.connector_decls.push(ConnectorDecl {
            owner: inst,
            path: info.path.clone(),
            class,
            span: info.span,
            connectable,
            conditional: comp.condition.is_some(),
            must_be_connected: must_be_connected(comp),
            protected: info.protected,
            node: node.clone(),
        });
    }

    /// Build `FlatModel::connectors` (one entry per array element) and warn (W201) about
    /// the component connectors left unconnected. Runs after the connections.
    pub(crate) fn collect_connectors(&mut self) {
        let decls = std::mem::take(&mut self.connector_decls);
        let textual = self.used_outside_their_component(&decls);
        for d in &decls {
            let elements: Vec<(String, Node)> = match &d.node {
                Node::Array(dims, items) => indices(dims)
                    .iter()
                    .zip(items.iter())
                    .map(|(idx, n)| (format!("{}{}", d.path, index_suffix(idx)), n.clone()))
                    .collect(),
                n => vec![(d.path.clone(), n.clone())],
            };
            let (depth, component_span) = self.outermost_component(d.owner, d.span);
            for (name, node) in elements {
                let Ok(leaves) = self.leaves(&node, String::new()) else {
                    continue;
                };
                let variables: Vec<VarId> = leaves
                    .into_iter()
                    .map(|(_, v)| v)
                    .filter(|v| !self.meta[*v].hidden)
                    .collect();
                if variables.is_empty() {
                    continue;
                }
                let c = flat::Connector {
                    name,
                    component: self.instances[d.owner].path.clone(),
                    class: d.class.clone(),
                    span: d.span,
                    component_span,
                    depth,
                    connected: variables.iter().any(|v| self.connected_inside.contains(v)),
                    bound: variables.iter().any(|v| self.meta[*v].bound),
                    set_textually: variables.iter().any(|v| textual.contains(v)),
                    variables,
                    connectable: d.connectable,
                    conditional: d.conditional,
                    must_be_connected: d.must_be_connected.clone(),
                    protected: d.protected,
                };
                if let Some(w) = self.unconnected_warning(&c) {
                    self.model.warnings.push(w);
                }
                self.model.connectors.push(c);
            }
        }
        self.connector_decls = decls;
    }

    /// Variables of the recorded connectors that an equation written outside their
    /// component uses (connection equations and generated ones do not count).
    fn used_outside_their_component(&self, decls: &[ConnectorDecl]) -> HashSet<VarId> {
        let mut owner_path: HashMap<VarId, &str> = HashMap::new();
        for d in decls {
            let path = self.instances[d.owner].path.as_str();
            let mut add = |n: &Node| {
                if let Node::Var(v) = n {
                    owner_path.insert(*v, path);
                }
            };
            match &d.node {
                Node::Array(_, items) => items.iter().for_each(&mut add),
                n => add(n),
            }
            // Structured connectors: their variables are owned by the connector instance.
        }
        for (v, m) in self.meta.iter().enumerate() {
            if m.in_connector && !owner_path.contains_key(&v) {
                if let Some(path) = self.component_of_connector_var(m.owner) {
                    owner_path.insert(v, path);
                }
            }
        }
        let mut out = HashSet::new();
        for eq in &self.model.equations {
            let context = eq.origin().context.as_str();
            if context.starts_with("connect(") || context.starts_with("unconnected flow ") {
                continue;
            }
            let mut visit = |v: VarId| {
                if let Some(p) = owner_path.get(&v) {
                    let inside = context == *p || context.starts_with(&format!("{p}."));
                    if !inside {
                        out.insert(v);
                    }
                }
            };
            match eq {
                flat::Equation::Equal { lhs, rhs, .. } => {
                    lhs.visit_vars(&mut |v, _| visit(v));
                    rhs.visit_vars(&mut |v, _| visit(v));
                }
                flat::Equation::When { branches, .. } => {
                    for (_, acts) in branches {
                        for a in acts {
                            if let flat::WhenAction::Assign { var, .. } = a {
                                visit(*var);
                            }
                        }
                    }
                }
                flat::Equation::Assert { .. } => {}
            }
        }
        out
    }

    /// The path of the model instance a connector instance belongs to.
    fn component_of_connector_var(&self, mut inst: InstanceId) -> Option<&str> {
        loop {
            let i = &self.instances[inst];
            if i.kind == InstKind::Model {
                return Some(i.path.as_str());
            }
            inst = i.parent?;
        }
    }

    /// (depth, declaration of the model's component containing `owner`'s connectors).
    fn outermost_component(&self, owner: InstanceId, own: Span) -> (usize, Span) {
        let (mut depth, mut span, mut cur) = (0, own, owner);
        while let Some(p) = self.instances[cur].parent {
            depth += 1;
            span = self.instances[cur].decl;
            cur = p;
        }
        (depth, span)
    }

    fn unconnected_warning(&self, c: &flat::Connector) -> Option<Diagnostic> {
        let m = &self.model;
        let optional = c.conditional && c.must_be_connected.is_none();
        if !c.connectable
            || c.connected
            || c.set_textually
            || c.depth != 1
            || c.protected
            || optional
            || c.is_output(m)
            || (c.is_input(m) && c.bound)
        {
            return None;
        }
        let what = if c.is_input(m) {
            format!("input `{}` is not connected", c.name)
        } else {
            format!("connector `{}` is connected to nothing", c.name)
        };
        let consequence = if c.is_input(m) {
            "its value must then come from an equation of the model".to_string()
        } else {
            let flows: Vec<String> = c
                .variables
                .iter()
                .filter(|v| m.variables[**v].flow)
                .map(|v| format!("`{}`", c.member(m, *v)))
                .collect();
            if flows.is_empty() {
                "nothing outside the component sets or uses its variables".to_string()
            } else {
                format!("its flow {} is zero there (a free end)", flows.join(", "))
            }
        };
        let mut d = Diagnostic::new(Code::UnconnectedConnector, format!("{what}: {consequence}"))
            .at(c.component_span)
            .label(format!("`{}` is declared here", c.component));
        if c.span != c.component_span {
            d = d.also(
                c.span,
                format!("`{}` ({}) is declared here", c.name, c.class),
            );
        }
        if let Some(reason) = &c.must_be_connected {
            d = d.note(format!("its class says it must be connected: {reason}"));
        }
        let help = if c.is_input(m) {
            format!(
                "connect it (`connect(<output>, {})`), give it a value in the modifier (`{}`), or set it with an equation",
                c.name,
                modifier_text(c)
            )
        } else {
            format!(
                "connect it (`connect({}, ...)`), or leave it if that end is meant to be free (no force, torque or flow there)",
                c.name
            )
        };
        Some(d.with_help(help))
    }
}

/// `t(tau = ...)` for the input `t.tau` (`a(b(u = ...))` for `a.b.u`).
pub(crate) fn modifier_text(c: &flat::Connector) -> String {
    let inner = c
        .name
        .strip_prefix(&c.component)
        .and_then(|r| r.strip_prefix('.'))
        .unwrap_or(&c.name);
    let parts: Vec<&str> = c.component.split('.').collect();
    let mut s = format!("{inner} = ...");
    for p in parts.iter().rev() {
        s = format!("{p}({s})");
    }
    s
}

/// The reason of a `mustBeConnected = "..."` annotation on the declaration.
fn must_be_connected(comp: &ast::Component) -> Option<String> {
    let ann = comp.annotation.as_ref()?;
    ann.arguments.iter().find_map(|a| match a {
        ast::Argument::Modify {
            name,
            modification: Some(m),
            ..
        } if name.dotted() == "mustBeConnected" => match m.binding.as_ref().map(|e| &e.kind) {
            Some(ast::ExprKind::String(s)) => Some(s.clone()),
            _ => None,
        },
        _ => None,
    })
}
