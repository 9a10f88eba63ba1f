//! Rebuilding expressions: substitution of leaves, and the live rewrite behind `noEvent`.
//!
//! Both walk the DAG bottom-up over a sorted work list (no recursion) and rebuild each node
//! through the simplifying constructors, so substituting a constant folds what it can.

use super::graph::{Call, ExprGraph, Node};
use super::hash::FxHashMap;
use super::{Leaf, NodeId};

/// The memo of [`ExprGraph::substitute_shared`]: what each node already became.
#[derive(Debug, Default)]
pub struct SharedMemo {
    map: FxHashMap<NodeId, NodeId>,
}

impl ExprGraph {
    /// Replace leaves: `f(leaf)` gives the replacement, `None` keeps the leaf. Used to map
    /// aliases away, to turn `der(x)` into a derivative variable, or parameters into
    /// constants. Relations keep their event flag; their crossing indices do not carry over
    /// to the rebuilt nodes, so run [`ExprGraph::find_crossings`] on the results.
    pub fn substitute(&mut self, e: NodeId, f: &mut dyn FnMut(Leaf) -> Option<NodeId>) -> NodeId {
        let mut memo: FxHashMap<NodeId, NodeId> = FxHashMap::default();
        for n in self.reachable(&[e]) {
            let new = match self.node(n) {
                Node::Leaf(l) => {
                    let r = f(l).unwrap_or(n);
                    debug_assert!(r.index() < self.len(), "substitute: foreign node id");
                    r
                }
                _ => self.rebuild(n, &memo, false),
            };
            memo.insert(n, new);
        }
        memo[&e]
    }

    /// [`ExprGraph::substitute`] over many expressions with one memo, so a subexpression
    /// they share is rebuilt once: linear in the graph rather than in roots × size. The
    /// caller promises that `f` never changes its answer for a leaf already seen.
    pub fn substitute_shared(
        &mut self,
        e: NodeId,
        memo: &mut SharedMemo,
        f: &mut dyn FnMut(Leaf) -> Option<NodeId>,
    ) -> NodeId {
        let pending = self.collect_pending(&[e], &|n| memo.map.contains_key(&n));
        for n in pending {
            let new = match self.node(n) {
                Node::Leaf(l) => f(l).unwrap_or(n),
                _ => self.rebuild(n, &memo.map, false),
            };
            memo.map.insert(n, new);
        }
        memo.map[&e]
    }

    /// The same expression with every relation live (memoised across calls).
    pub(super) fn live_form(&mut self, e: NodeId) -> NodeId {
        if let Some(&r) = self.live_cache.get(&e) {
            return r;
        }
        let mut memo = std::mem::take(&mut self.live_cache);
        let pending = self.collect_pending(&[e], &|n| memo.contains_key(&n));
        for n in pending {
            let new = self.rebuild(n, &memo, true);
            memo.insert(n, new);
            // The rewrite of a live node is itself.
            memo.insert(new, new);
        }
        let r = memo[&e];
        self.live_cache = memo;
        r
    }

    /// Node `n` rebuilt over the mapped children (`memo`); `live` clears event flags.
    fn rebuild(&mut self, n: NodeId, memo: &FxHashMap<NodeId, NodeId>, live: bool) -> NodeId {
        let m = |x: NodeId| memo[&x];
        match self.node(n) {
            Node::Const(_) | Node::Bool(_) | Node::Leaf(_) | Node::Time | Node::Flag(_) => n,
            Node::Unary(op, a) => self.unary(op, m(a)),
            Node::Binary(op, a, b) => self.binary(op, m(a), m(b)),
            Node::Rel { op, a, b, event } => self.relation(op, m(a), m(b), event && !live),
            Node::If(c, t, f) => self.if_else(m(c), m(t), m(f)),
            // Under `live` the child is already live; otherwise a substituted subexpression
            // may bring event relations under `noEvent`, so rewrite it.
            Node::NoEvent(a) if live => self.no_event_raw(m(a)),
            Node::NoEvent(a) => self.no_event(m(a)),
            Node::Smooth(k, a) if live => self.smooth_raw(k, m(a)),
            Node::Smooth(k, a) => self.smooth(k, m(a)),
            Node::Homotopy(a, s) => self.homotopy(m(a), m(s)),
            Node::SemiLinear(x, p, q) => self.semi_linear(m(x), m(p), m(q)),
            Node::Call(c) => {
                let call = self.call_data(c);
                let new = Call {
                    args: call.args.iter().map(|&a| m(a)).collect(),
                    ..call.clone()
                };
                self.intern_call(new)
            }
        }
    }
}
