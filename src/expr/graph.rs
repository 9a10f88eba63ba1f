//! The arena: node kinds, hash-consing, traversal helpers and printing.

use std::fmt::Write as _;

use super::crossings::Crossing;
use super::hash::{FxHashMap, FxHashSet};
use super::ops::{BinaryOp, RelOp, UnaryOp};
use super::{Flag, Leaf, NodeId};

/// Index of a user-function call in [`ExprGraph::call_data`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct CallId(pub(crate) u32);

/// A call of a user function (its body is interpreted elsewhere, through a
/// [`FunctionTable`](super::FunctionTable)).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Call {
    /// Index into [`ExprGraph::functions`] (the function's name).
    pub function: usize,
    /// Which output (0 for the first).
    pub output: usize,
    /// `Some(k)`: this node is the partial derivative `∂f/∂args[k]` of the call, evaluated
    /// by [`FunctionTable::partial`](super::FunctionTable::partial).
    pub partial: Option<usize>,
    pub args: Vec<NodeId>,
}

/// One node. Booleans are their own constant kind; relations and logic evaluate to
/// `1.0`/`0.0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Node {
    /// A Real constant, stored by its bits so the node can be hashed. Always finite when
    /// made by folding.
    Const(u64),
    Bool(bool),
    /// A symbol, its derivative or its left limit: values supplied by the caller.
    Leaf(Leaf),
    Time,
    Flag(Flag),
    Unary(UnaryOp, NodeId),
    Binary(BinaryOp, NodeId, NodeId),
    /// `a op b`. `event: false` for relations that never generate events (inside
    /// `noEvent`/`smooth`, or made by the differentiator); see the module docs.
    Rel {
        op: RelOp,
        a: NodeId,
        b: NodeId,
        event: bool,
    },
    /// `if c then t else f`
    If(NodeId, NodeId, NodeId),
    /// `noEvent(e)`: evaluates to `e`; its relations are live.
    NoEvent(NodeId),
    /// `smooth(k, e)`: evaluates to `e`, which is `k` times continuously differentiable;
    /// its relations are live.
    Smooth(u32, NodeId),
    /// `homotopy(actual, simplified)`
    Homotopy(NodeId, NodeId),
    /// `semiLinear(x, kp, kn)`
    SemiLinear(NodeId, NodeId, NodeId),
    Call(CallId),
}

impl Node {
    /// The constant value of a `Const` or `Bool` node.
    pub fn number(self) -> Option<f64> {
        match self {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            Node::Bool(b) => Some(if b { 1.0 } else { 0.0 }),
            _ => None,
        }
    }

    /// Does this node evaluate to a Boolean?
    pub fn is_boolean(self) -> bool {
        matches!(
            self,
            Node::Bool(_)
                | Node::Flag(_)
                | Node::Rel { .. }
                | Node::Unary(UnaryOp::Not, _)
                | Node::Binary(BinaryOp::And | BinaryOp::Or, _, _)
        )
    }
}

/// A hash-consed expression DAG. See the module docs for its invariants.
#[derive(Debug, Clone)]
pub struct ExprGraph {
    nodes: Vec<Node>,
    index: FxHashMap<Node, NodeId>,
    calls: Vec<Call>,
    call_index: FxHashMap<Call, CallId>,
    functions: Vec<String>,
    function_index: FxHashMap<String, usize>,
    /// Partial derivatives already computed, per variable: node → ∂node/∂leaf.
    pub(super) diff_cache: FxHashMap<Leaf, FxHashMap<NodeId, NodeId>>,
    /// node → the same node with every relation live (for `noEvent`).
    pub(super) live_cache: FxHashMap<NodeId, NodeId>,
    pub(super) crossings: Vec<Crossing>,
    pub(super) crossing_of: FxHashMap<NodeId, usize>,
}

impl Default for ExprGraph {
    fn default() -> Self {
        ExprGraph::new()
    }
}

impl ExprGraph {
    pub fn new() -> ExprGraph {
        ExprGraph {
            nodes: Vec::new(),
            index: FxHashMap::default(),
            calls: Vec::new(),
            call_index: FxHashMap::default(),
            functions: Vec::new(),
            function_index: FxHashMap::default(),
            diff_cache: FxHashMap::default(),
            live_cache: FxHashMap::default(),
            crossings: Vec::new(),
            crossing_of: FxHashMap::default(),
        }
    }

    /// Number of nodes in the arena (reachable or not).
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    pub fn node(&self, id: NodeId) -> Node {
        self.nodes[id.index()]
    }

    pub fn call_data(&self, id: CallId) -> &Call {
        &self.calls[id.0 as usize]
    }

    /// The constant value of a node, if it is a `Const` or `Bool`.
    pub fn number(&self, id: NodeId) -> Option<f64> {
        self.node(id).number()
    }

    pub(super) fn is_zero(&self, id: NodeId) -> bool {
        matches!(self.node(id), Node::Const(b) if f64::from_bits(b) == 0.0)
    }

    pub(super) fn is_const(&self, id: NodeId, x: f64) -> bool {
        matches!(self.node(id), Node::Const(b) if f64::from_bits(b) == x)
    }

    /// Names of the user functions, indexed by [`Call::function`].
    pub fn functions(&self) -> &[String] {
        &self.functions
    }

    /// The index of a user function by name, adding it on first use.
    pub fn function_index(&mut self, name: &str) -> usize {
        if let Some(&i) = self.function_index.get(name) {
            return i;
        }
        let i = self.functions.len();
        self.functions.push(name.to_string());
        self.function_index.insert(name.to_string(), i);
        i
    }

    /// Add a node as it is (no simplification), or find the equal one.
    pub(super) fn intern(&mut self, node: Node) -> NodeId {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = NodeId(u32::try_from(self.nodes.len()).expect("expression graph too large"));
        debug_assert!({
            let mut ok = true;
            self.for_each_child_of(node, |c| ok &= c < id);
            ok
        });
        self.nodes.push(node);
        self.index.insert(node, id);
        id
    }

    pub(super) fn intern_call(&mut self, call: Call) -> NodeId {
        let id = match self.call_index.get(&call) {
            Some(&id) => id,
            None => {
                let id = CallId(u32::try_from(self.calls.len()).expect("too many calls"));
                self.calls.push(call.clone());
                self.call_index.insert(call, id);
                id
            }
        };
        self.intern(Node::Call(id))
    }

    /// Visit the children of a node, in operand order.
    pub fn for_each_child(&self, id: NodeId, f: impl FnMut(NodeId)) {
        self.for_each_child_of(self.node(id), f)
    }

    fn for_each_child_of(&self, node: Node, mut f: impl FnMut(NodeId)) {
        match node {
            Node::Const(_) | Node::Bool(_) | Node::Leaf(_) | Node::Time | Node::Flag(_) => {}
            Node::Unary(_, a) | Node::NoEvent(a) | Node::Smooth(_, a) => f(a),
            Node::Binary(_, a, b) | Node::Rel { a, b, .. } | Node::Homotopy(a, b) => {
                f(a);
                f(b)
            }
            Node::If(a, b, c) | Node::SemiLinear(a, b, c) => {
                f(a);
                f(b);
                f(c)
            }
            Node::Call(c) => self.calls[c.0 as usize].args.iter().for_each(|&a| f(a)),
        }
    }

    /// The children of a node, in operand order.
    pub fn children(&self, id: NodeId) -> Vec<NodeId> {
        let mut v = Vec::new();
        self.for_each_child(id, |c| v.push(c));
        v
    }

    /// Nodes reachable from `roots` (stopping at, and excluding, nodes for which `done`
    /// holds), in ascending id order: every node comes after its children. Iterative.
    pub(super) fn collect_pending(
        &self,
        roots: &[NodeId],
        done: &dyn Fn(NodeId) -> bool,
    ) -> Vec<NodeId> {
        let mut seen = FxHashSet::default();
        let mut stack: Vec<NodeId> = Vec::new();
        let mut out = Vec::new();
        for &r in roots {
            if !done(r) && seen.insert(r) {
                stack.push(r);
            }
        }
        while let Some(n) = stack.pop() {
            out.push(n);
            self.for_each_child(n, |c| {
                if !done(c) && seen.insert(c) {
                    stack.push(c);
                }
            });
        }
        out.sort_unstable();
        out
    }

    /// Nodes reachable from `roots`, children before parents.
    pub fn reachable(&self, roots: &[NodeId]) -> Vec<NodeId> {
        self.collect_pending(roots, &|_| false)
    }

    /// The leaves (symbols, derivatives, left limits) an expression uses, sorted.
    pub fn support(&self, root: NodeId) -> Vec<Leaf> {
        let mut v = self.leaves(&[root]);
        v.sort_unstable();
        v
    }

    /// The leaves the expressions `roots` use, each once, in the order they are reached.
    pub fn leaves(&self, roots: &[NodeId]) -> Vec<Leaf> {
        self.reachable(roots)
            .into_iter()
            .filter_map(|n| match self.node(n) {
                Node::Leaf(l) => Some(l),
                _ => None,
            })
            .collect()
    }

    /// Does the expression use `time`?
    pub fn uses_time(&self, root: NodeId) -> bool {
        self.reachable(&[root])
            .into_iter()
            .any(|n| self.node(n) == Node::Time)
    }

    /// Modelica-like text of an expression, leaves named by `name`. The DAG is printed as
    /// a tree, so the text is cut (with `…`) beyond about `budget` characters or a nesting
    /// of 200; meant for messages and debugging.
    pub fn display(&self, id: NodeId, name: &dyn Fn(Leaf) -> String, budget: usize) -> String {
        let mut s = String::new();
        self.write(&mut s, id, name, 0, budget);
        s
    }

    /// As [`ExprGraph::display`], leaves shown as `s3`, `der(s3)`, `pre(s3)`.
    pub fn show(&self, id: NodeId) -> String {
        self.display(id, &|l| l.to_string(), 2000)
    }

    fn write(
        &self,
        s: &mut String,
        id: NodeId,
        name: &dyn Fn(Leaf) -> String,
        depth: usize,
        budget: usize,
    ) {
        if depth > 200 || s.len() > budget {
            s.push('…');
            return;
        }
        let sub = |s: &mut String, c: NodeId| self.write(s, c, name, depth + 1, budget);
        match self.node(id) {
            Node::Const(b) => {
                let _ = write!(s, "{}", crate::flat::format_real(f64::from_bits(b)));
            }
            Node::Bool(b) => {
                let _ = write!(s, "{b}");
            }
            Node::Leaf(l) => s.push_str(&name(l)),
            Node::Time => s.push_str("time"),
            Node::Flag(Flag::Initial) => s.push_str("initial()"),
            Node::Flag(Flag::Terminal) => s.push_str("terminal()"),
            Node::Unary(UnaryOp::Neg, a) => {
                s.push_str("(-");
                sub(s, a);
                s.push(')');
            }
            Node::Unary(UnaryOp::Not, a) => {
                s.push_str("(not ");
                sub(s, a);
                s.push(')');
            }
            Node::Unary(op, a) => {
                let _ = write!(s, "{}(", op.name());
                sub(s, a);
                s.push(')');
            }
            Node::Binary(op, a, b) if op.is_infix() => {
                s.push('(');
                sub(s, a);
                let _ = write!(s, " {} ", op.name());
                sub(s, b);
                s.push(')');
            }
            Node::Binary(op, a, b) => {
                let _ = write!(s, "{}(", op.name());
                sub(s, a);
                s.push_str(", ");
                sub(s, b);
                s.push(')');
            }
            Node::Rel { op, a, b, .. } => {
                s.push('(');
                sub(s, a);
                let _ = write!(s, " {} ", op.name());
                sub(s, b);
                s.push(')');
            }
            Node::If(c, t, f) => {
                s.push_str("(if ");
                sub(s, c);
                s.push_str(" then ");
                sub(s, t);
                s.push_str(" else ");
                sub(s, f);
                s.push(')');
            }
            Node::NoEvent(a) => {
                s.push_str("noEvent(");
                sub(s, a);
                s.push(')');
            }
            Node::Smooth(k, a) => {
                let _ = write!(s, "smooth({k}, ");
                sub(s, a);
                s.push(')');
            }
            Node::Homotopy(a, b) => {
                s.push_str("homotopy(");
                sub(s, a);
                s.push_str(", ");
                sub(s, b);
                s.push(')');
            }
            Node::SemiLinear(a, b, c) => {
                s.push_str("semiLinear(");
                sub(s, a);
                s.push_str(", ");
                sub(s, b);
                s.push_str(", ");
                sub(s, c);
                s.push(')');
            }
            Node::Call(c) => {
                let call = &self.calls[c.0 as usize];
                if let Some(k) = call.partial {
                    let _ = write!(s, "d{}/darg{}", self.functions[call.function], k + 1);
                } else {
                    s.push_str(&self.functions[call.function]);
                }
                s.push('(');
                for (i, &a) in call.args.iter().enumerate() {
                    if i > 0 {
                        s.push_str(", ");
                    }
                    sub(s, a);
                }
                s.push(')');
                if call.output > 0 {
                    let _ = write!(s, "[output {}]", call.output + 1);
                }
            }
        }
    }
}
