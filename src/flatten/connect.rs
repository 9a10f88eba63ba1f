//! Connections (spec §9): `connect` statements become connection sets; potential
//! variables of a set are equal, flow variables sum to zero (inside connectors counted
//! positive, outside ones negative), and unconnected flows are zero.

use std::collections::{HashMap, HashSet};

use crate::ast;
use crate::diagnostics::{Code, Diagnostic, Span};
use crate::flat::{self, Expr, Origin, Value, VarId};

use super::{Flattener, InstKind, Node, Scope};

/// One side of a connection set element: a variable seen from inside or outside.
type Key = (VarId, bool);

#[derive(Debug, Clone)]
pub(crate) struct ConnectStmt {
    pub pairs: Vec<(VarId, bool, VarId, bool)>,
    pub span: Span,
    pub context: String,
}

type Iters = [(String, Value)];

impl<'a> Flattener<'a> {
    /// Resolve both sides of `connect(a, b)` and pair their variables.
    pub(crate) fn record_connect(
        &mut self,
        a: &ast::ComponentRef,
        b: &ast::ComponentRef,
        scope: Scope,
        iters: &Iters,
        span: Span,
    ) -> Result<(), Diagnostic> {
        let (Some(na), Some(nb)) = (
            self.connect_side(a, scope, iters)?,
            self.connect_side(b, scope, iters)?,
        ) else {
            return Ok(()); // a disabled conditional connector: the connection is dropped
        };
        let (out_a, out_b) = (self.is_outside(a, scope), self.is_outside(b, scope));
        let la = self.leaves(&na, String::new())?;
        let lb = self.leaves(&nb, String::new())?;
        let name_a = ref_text(a);
        let name_b = ref_text(b);
        if la.len() != lb.len() || la.iter().zip(&lb).any(|(x, y)| x.0 != y.0) {
            let only_a: Vec<&str> = la
                .iter()
                .filter(|x| !lb.iter().any(|y| y.0 == x.0))
                .map(|x| x.0.as_str())
                .collect();
            let only_b: Vec<&str> = lb
                .iter()
                .filter(|y| !la.iter().any(|x| x.0 == y.0))
                .map(|y| y.0.as_str())
                .collect();
            let mut d = Diagnostic::new(
                Code::IncompatibleConnectors,
                format!("`{name_a}` and `{name_b}` are connectors of different types"),
            )
            .at(span);
            if !only_a.is_empty() {
                d = d.note(format!("only `{name_a}` has: {}", show_leaves(&only_a)));
            }
            if !only_b.is_empty() {
                d = d.note(format!("only `{name_b}` has: {}", show_leaves(&only_b)));
            }
            if only_a.is_empty() && only_b.is_empty() {
                d = d.note(format!(
                    "sizes differ: {} and {} variables",
                    la.len(),
                    lb.len()
                ));
            }
            return Err(
                d.with_help("connect connectors of the same class (or with the same variables)")
            );
        }
        let mut pairs = Vec::new();
        for ((n, va), (_, vb)) in la.iter().zip(&lb) {
            let (x, y) = (&self.model.variables[*va], &self.model.variables[*vb]);
            if x.flow != y.flow {
                let which = if x.flow { &name_a } else { &name_b };
                return Err(Diagnostic::new(
                    Code::IncompatibleConnectors,
                    format!(
                        "`{}` is a flow variable in `{which}` but not on the other side",
                        display_leaf(n, x)
                    ),
                )
                .at(span));
            }
            if x.ty != y.ty {
                return Err(Diagnostic::new(
                    Code::IncompatibleConnectors,
                    format!(
                        "`{}` is {} on one side and {} on the other",
                        display_leaf(n, x),
                        x.ty.keyword(),
                        y.ty.keyword()
                    ),
                )
                .at(span));
            }
            if x.causality == flat::Causality::Output
                && y.causality == flat::Causality::Output
                && !out_a
                && !out_b
            {
                return Err(Diagnostic::new(Code::IncompatibleConnectors, format!("`{name_a}` and `{name_b}` are both outputs; an output can only drive inputs")).at(span));
            }
            pairs.push((*va, out_a, *vb, out_b));
        }
        let context = format!("connect({name_a}, {name_b})");
        self.connects.push(ConnectStmt {
            pairs,
            span,
            context,
        });
        Ok(())
    }

    fn connect_side(
        &mut self,
        r: &ast::ComponentRef,
        scope: Scope,
        iters: &Iters,
    ) -> Result<Option<Node>, Diagnostic> {
        // A disabled conditional component anywhere on the path (`force.support` with
        // `useSupport = false`) drops the connection.
        let mut inst = scope.instance;
        for part in &r.parts {
            let Some(id) = inst else { break };
            if !self.instances[id].slots.contains_key(&part.ident.name) {
                break;
            }
            let Some(mut node) = self.ensure_slot(id, &part.ident.name)? else {
                return Ok(None);
            };
            // Elements of an array of components have the same conditional members.
            while let Node::Array(_, items) = &node {
                match items.first() {
                    Some(first) => node = first.clone(),
                    None => break,
                }
            }
            inst = match node {
                Node::Inst(i) => Some(i),
                _ => None,
            };
        }
        let node = self.resolve_node(r, scope, iters)?;
        if !self.is_connector_node(&node) {
            return Err(Diagnostic::new(
                Code::InvalidUse,
                format!("`{}` is not a connector", ref_text(r)),
            )
            .at(r.span)
            .with_help("`connect` joins connectors (components whose class is a `connector`)"));
        }
        Ok(Some(node))
    }

    fn is_connector_node(&self, n: &Node) -> bool {
        match n {
            Node::Var(v) => self.meta[*v].in_connector,
            Node::Inst(i) => self.instances[*i].kind == InstKind::Connector,
            Node::Array(_, items) => {
                !items.is_empty() && items.iter().all(|x| self.is_connector_node(x))
            }
        }
    }

    /// `c` or `c.x` (the first part a connector of this instance) is outside; `m.c` inside.
    fn is_outside(&mut self, r: &ast::ComponentRef, scope: Scope) -> bool {
        let Some(inst) = scope.instance else {
            return false;
        };
        match self.ensure_slot(inst, &r.parts[0].ident.name) {
            Ok(Some(n)) => self.is_connector_node(&n),
            _ => false,
        }
    }

    /// The scalar variables of a connector node, with names relative to it.
    pub(crate) fn leaves(
        &mut self,
        n: &Node,
        prefix: String,
    ) -> Result<Vec<(String, VarId)>, Diagnostic> {
        Ok(match n {
            Node::Var(v) => vec![(prefix, *v)],
            Node::Array(dims, items) => {
                let mut out = Vec::new();
                for (idx, it) in super::indices(dims).iter().zip(items.iter()) {
                    out.extend(self.leaves(it, format!("{prefix}{}", super::index_suffix(idx)))?);
                }
                out
            }
            Node::Inst(i) => {
                let names: Vec<String> = self.instances[*i].slots.keys().cloned().collect();
                let mut out = Vec::new();
                for name in names {
                    if let Some(child) = self.ensure_slot(*i, &name)? {
                        if let Node::Var(v) = child {
                            if matches!(
                                self.model.variables[v].variability,
                                flat::Variability::Parameter | flat::Variability::Constant
                            ) {
                                continue; // parameters are not connected
                            }
                        }
                        let p = if prefix.is_empty() {
                            name.clone()
                        } else {
                            format!("{prefix}.{name}")
                        };
                        out.extend(self.leaves(&child, p)?);
                    }
                }
                out
            }
        })
    }

    /// Build the connection sets and emit their equations, then zero unconnected flows.
    pub(crate) fn generate_connections(&mut self) {
        let mut uf = UnionFind::default();
        let mut origin_of: HashMap<Key, (Span, String)> = HashMap::new();
        for c in &self.connects {
            for &(va, oa, vb, ob) in &c.pairs {
                uf.union((va, oa), (vb, ob));
                origin_of
                    .entry((va, oa))
                    .or_insert((c.span, c.context.clone()));
                origin_of
                    .entry((vb, ob))
                    .or_insert((c.span, c.context.clone()));
            }
        }
        let sets = uf.sets();
        let mut connected_inside: HashSet<VarId> = HashSet::new();
        for set in &sets {
            let (span, context) = origin_of.get(&set[0]).cloned().unwrap_or_default();
            let origin = Origin { span, context };
            let flow = self.model.variables[set[0].0].flow;
            for k in set {
                if !k.1 {
                    connected_inside.insert(k.0);
                }
            }
            if flow {
                let mut sum: Option<Expr> = None;
                for &(v, outside) in set {
                    let term = Expr::Var(v);
                    sum = Some(match (sum, outside) {
                        (None, false) => term,
                        (None, true) => Expr::negate(term),
                        (Some(s), false) => Expr::binary(ast::BinOp::Add, s, term),
                        (Some(s), true) => Expr::binary(ast::BinOp::Sub, s, term),
                    });
                }
                if let Some(s) = sum {
                    self.model.equations.push(flat::Equation::Equal {
                        lhs: s,
                        rhs: Expr::Integer(0),
                        origin: origin.clone(),
                    });
                }
            } else {
                let mut seen = Vec::new();
                for &(v, _) in set {
                    if !seen.contains(&v) {
                        seen.push(v);
                    }
                }
                for w in seen.windows(2) {
                    self.model.equations.push(flat::Equation::Equal {
                        lhs: Expr::Var(w[0]),
                        rhs: Expr::Var(w[1]),
                        origin: origin.clone(),
                    });
                }
            }
        }
        // Flow variables of connectors not connected from outside their component (and of
        // the model's own connectors) carry no flow.
        for v in 0..self.model.variables.len() {
            let var = &self.model.variables[v];
            if var.flow
                && self.meta[v].in_connector
                && !self.meta[v].hidden
                && !connected_inside.contains(&v)
            {
                let origin = Origin {
                    span: var.span,
                    context: format!("unconnected flow {}", var.name),
                };
                self.model.equations.push(flat::Equation::Equal {
                    lhs: Expr::Var(v),
                    rhs: Expr::Integer(0),
                    origin,
                });
            }
        }
        self.connected_inside = connected_inside;
    }
}

pub(crate) fn ref_text(r: &ast::ComponentRef) -> String {
    r.parts
        .iter()
        .map(|p| {
            if p.subscripts.is_empty() {
                p.ident.name.clone()
            } else {
                format!("{}[..]", p.ident.name)
            }
        })
        .collect::<Vec<_>>()
        .join(".")
}

fn show_leaves(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn display_leaf(rel: &str, v: &flat::Variable) -> String {
    if rel.is_empty() {
        v.name.clone()
    } else {
        rel.to_string()
    }
}

/// Union-find over connection keys, keeping first-seen order within each set.
#[derive(Default)]
struct UnionFind {
    index: HashMap<Key, usize>,
    keys: Vec<Key>,
    parent: Vec<usize>,
}

impl UnionFind {
    fn id(&mut self, k: Key) -> usize {
        if let Some(i) = self.index.get(&k) {
            return *i;
        }
        let i = self.keys.len();
        self.keys.push(k);
        self.parent.push(i);
        self.index.insert(k, i);
        i
    }

    fn find(&mut self, mut i: usize) -> usize {
        while self.parent[i] != i {
            self.parent[i] = self.parent[self.parent[i]];
            i = self.parent[i];
        }
        i
    }

    fn union(&mut self, a: Key, b: Key) {
        let (ia, ib) = (self.id(a), self.id(b));
        let (ra, rb) = (self.find(ia), self.find(ib));
        if ra != rb {
            let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
            self.parent[hi] = lo;
        }
    }

    fn sets(&mut self) -> Vec<Vec<Key>> {
        let mut groups: Vec<Vec<Key>> = Vec::new();
        let mut slot: HashMap<usize, usize> = HashMap::new();
        for i in 0..self.keys.len() {
            let r = self.find(i);
            let g = *slot.entry(r).or_insert_with(|| {
                groups.push(Vec::new());
                groups.len() - 1
            });
            groups[g].push(self.keys[i]);
        }
        groups
    }
}
