//! Which equation or variable a structure diagnostic names.
//!
//! When equations and unknowns cannot be matched one to one, a maximum matching leaves
//! some equations or unknowns over, but *which* ones is the matching's accident: any
//! equation of the over-determined part (Dulmage–Mendelsohn: the unmatched equations and
//! those reachable from them by alternating paths) can be the one left over. The rows
//! matchable together form a matroid, so a greedy matching that takes the equations in
//! order of preference leaves over the least defensible ones: a matching in order of
//! increasing blame leaves unmatched exactly the most blameworthy equations the
//! structure allows. Equations are blamed in this order: those the user wrote in the
//! model's file (the latest written first), then the user's `connect` lines, then
//! library equations, and the generated `flow = 0` of unconnected connectors last.
//! Unknowns the same way: an unconnected input first, then the potential of a connector
//! connected to nothing, then the user's variables, then the library's.

use std::collections::HashMap;

use crate::diagnostics::{FileId, Span};
use crate::flat::{Connector, FlatModel, Origin, VarId};

use super::balance::matching_in_order;

/// Why an unknown may lack its equation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cause {
    /// An input of a component with no connection, binding or equation.
    UnconnectedInput,
    /// A potential variable of a component's connector connected to nothing.
    OpenConnector,
}

/// Blame preferences of one flat model.
pub struct Blame<'m> {
    m: &'m FlatModel,
    user_file: FileId,
    causes: HashMap<VarId, (Cause, usize)>,
}

impl<'m> Blame<'m> {
    pub fn new(m: &'m FlatModel) -> Blame<'m> {
        let mut causes = HashMap::new();
        for (k, c) in m.connectors.iter().enumerate() {
            // Protected connectors are the component's own wiring: the user connects the
            // public one they are joined to.
            if c.depth == 0 || c.connected || c.set_textually || c.protected {
                continue;
            }
            let cause = if c.is_input(m) && !c.bound {
                Cause::UnconnectedInput
            } else if c.connectable && !c.is_input(m) && !c.is_output(m) {
                Cause::OpenConnector
            } else {
                continue;
            };
            for &v in &c.variables {
                if cause == Cause::OpenConnector && m.variables[v].flow {
                    continue;
                }
                causes.entry(v).or_insert((cause, k));
            }
        }
        Blame {
            m,
            user_file: m.span.file,
            causes,
        }
    }

    /// Is the equation written by the user in the model's file?
    pub fn in_user_file(&self, span: Span) -> bool {
        span.file == self.user_file
    }

    /// Blame key of an equation: larger is blamed first.
    pub fn equation_key(&self, origin: &Origin, index: usize) -> (u8, u32, usize) {
        let generated = origin.context.starts_with("unconnected flow ");
        let connect = origin.context.starts_with("connect(");
        let rank = match (generated, connect, self.in_user_file(origin.span)) {
            (true, _, _) => 0,
            (false, false, true) => 3,
            (false, true, true) => 2,
            _ => 1,
        };
        (rank, origin.span.start, index)
    }

    /// Blame key of an unknown: larger is blamed first.
    pub fn variable_key(&self, v: VarId) -> (u8, usize) {
        let rank = match self.cause(v) {
            Some((Cause::UnconnectedInput, _)) => 4,
            Some((Cause::OpenConnector, _)) => 3,
            None if self.in_user_file(self.m.variables[v].span) => 2,
            None => 1,
        };
        (rank, v)
    }

    /// The connector whose being unconnected explains `v`, if any.
    pub fn cause(&self, v: VarId) -> Option<(Cause, &'m Connector)> {
        self.causes
            .get(&v)
            .map(|(c, k)| (*c, &self.m.connectors[*k]))
    }
}

/// Rows (equations) left unmatched by a maximum matching that prefers to match rows of
/// small `key`: the most blameworthy surplus, largest key first; with that matching's
/// row of each column.
pub fn surplus_rows<K: Ord + Copy>(
    adj: &[Vec<usize>],
    n_cols: usize,
    key: &[K],
) -> (Vec<usize>, Vec<Option<usize>>) {
    let mut order: Vec<usize> = (0..adj.len()).collect();
    order.sort_by_key(|r| key[*r]);
    let sorted: Vec<Vec<usize>> = order.iter().map(|r| adj[*r].clone()).collect();
    let (matched, row_of_col) = matching_in_order(&sorted, n_cols);
    let mut out: Vec<usize> = order
        .iter()
        .zip(&matched)
        .filter(|(_, m)| m.is_none())
        .map(|(r, _)| *r)
        .collect();
    out.sort_by_key(|r| std::cmp::Reverse(key[*r]));
    let row_of_col = row_of_col
        .into_iter()
        .map(|r| r.map(|k| order[k]))
        .collect();
    (out, row_of_col)
}

/// Columns (unknowns, those with `is_unknown`) left unmatched by a maximum matching
/// that prefers to match columns of small `key`: the most blameworthy missing unknowns,
/// largest key first.
pub fn missing_columns<K: Ord + Copy>(
    adj: &[Vec<usize>],
    n_cols: usize,
    is_unknown: &[bool],
    key: impl Fn(usize) -> K,
) -> Vec<usize> {
    let mut transposed: Vec<Vec<usize>> = vec![Vec::new(); n_cols];
    for (r, cols) in adj.iter().enumerate() {
        for &c in cols {
            transposed[c].push(r);
        }
    }
    let mut order: Vec<usize> = (0..n_cols).filter(|c| is_unknown[*c]).collect();
    order.sort_by_key(|c| key(*c));
    let sorted: Vec<Vec<usize>> = order.iter().map(|c| transposed[*c].clone()).collect();
    let (matched, _) = matching_in_order(&sorted, adj.len());
    let mut out: Vec<usize> = order
        .iter()
        .zip(&matched)
        .filter(|(_, m)| m.is_none())
        .map(|(c, _)| *c)
        .collect();
    out.sort_by_key(|c| std::cmp::Reverse(key(*c)));
    out
}

/// The over-determined part around the unmatched rows `from`: every row reachable from
/// them by alternating paths (row, one of its columns, the row matched to it, ...).
/// These are the equations that compete for the same unknowns.
pub fn competing_rows(
    adj: &[Vec<usize>],
    row_of_col: &[Option<usize>],
    from: &[usize],
) -> Vec<usize> {
    let mut seen = vec![false; adj.len()];
    let mut todo: Vec<usize> = from.to_vec();
    for r in from {
        seen[*r] = true;
    }
    let mut out = Vec::new();
    while let Some(r) = todo.pop() {
        out.push(r);
        for &c in &adj[r] {
            if let Some(r2) = row_of_col[c] {
                if !seen[r2] {
                    seen[r2] = true;
                    todo.push(r2);
                }
            }
        }
    }
    out
}

/// How to call a connector of class `class` in a message: flange, pin, port, or
/// connector.
pub fn connector_noun(class: &str) -> &'static str {
    let c = class.to_lowercase();
    if c.contains("flange") {
        "flange"
    } else if c.contains("pin") {
        "pin"
    } else if c.contains("port") {
        "port"
    } else {
        "connector"
    }
}
