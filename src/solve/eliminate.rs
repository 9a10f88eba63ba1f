//! Eliminating explicit algebraic unknowns before integration.
//!
//! After index reduction most algebraic unknowns of a component model are given by one
//! equation each, linearly: a force `f = c*s + d*v`, a slip angle `alpha = y/sigma`, a
//! flow through a port. IDA need not iterate on them. Here they are solved symbolically
//! and substituted into everything else, so the integrator sees only the states and the
//! algebraic unknowns that are truly implicit (algebraic loops, nonlinear equations).
//! The eliminated variables are still written to the results: their output nodes are the
//! substituted expressions.
//!
//! The order comes from a block-lower-triangular sort of the index-1 system, where the
//! unknowns are `y'` of the differential entries and `y` of the algebraic ones (the
//! differential `y` are known from the integrator). A scalar block `(r, z)` is
//! eliminated when `r` is linear in `z` with a coefficient made only of constants and
//! parameters, nonzero at the parameter values; then `z = -r|_{z=0} / coefficient`.
//! Variables whose left limit `pre(z)` is used are kept (their `pre` is a value IDA
//! holds).

use std::collections::HashMap;

use crate::ast::Variability;
use crate::expr::{Env, Leaf, NodeId, SharedMemo, Sym};
use crate::flatten::maximum_matching;
use crate::structure::blt::blt;

use super::dae::{Action, Dae, ResidualOrigin};

/// Solve the explicit algebraic unknowns of `dae` symbolically and remove them from `y`.
/// Returns how many were eliminated (0 leaves the DAE unchanged).
pub fn eliminate_algebraic(dae: &mut Dae) -> usize {
    let n = dae.y.len();
    if n == 0 || dae.residuals.len() != n {
        return 0;
    }
    let y_base = dae.y_base;
    let y_index = |s: Sym| -> Option<usize> {
        (s.0 >= y_base && ((s.0 - y_base) as usize) < n).then(|| (s.0 - y_base) as usize)
    };
    let kept_pre = pre_used(dae, &y_index);

    // Incidence of the index-1 system and the solvable pairs, solvable columns first so
    // the matching's greedy start prefers them.
    let values = symbol_values(dae);
    let mut adj: Vec<Vec<usize>> = Vec::with_capacity(n);
    let mut coefficient: Vec<HashMap<usize, NodeId>> = vec![HashMap::new(); n];
    for (r, &res) in dae.residuals.clone().iter().enumerate() {
        let mut solvable = Vec::new();
        let mut other = Vec::new();
        for leaf in dae.graph.support(res) {
            let (s, is_der) = match leaf {
                Leaf::Sym(s) => (s, false),
                Leaf::Der(s) => (s, true),
                Leaf::Pre(_) => continue,
            };
            let Some(i) = y_index(s) else { continue };
            if dae.y[i].differential != is_der {
                continue; // a known state value, or y' of an algebraic entry (none)
            }
            if !is_der && !kept_pre[i] {
                if let Some(a) = linear_coefficient(dae, res, s, &values) {
                    coefficient[r].insert(i, a);
                    solvable.push(i);
                    continue;
                }
            }
            other.push(i);
        }
        solvable.extend(other);
        adj.push(solvable);
    }
    let (col_of_row, _) = maximum_matching(&adj, n);
    if col_of_row.iter().any(Option::is_none) {
        return 0; // structurally singular in this view: leave it to IDA's messages
    }
    let order = blt(&adj, &col_of_row, n);

    // Definitions in solving order; one shared memo (valid because a block only uses
    // unknowns of earlier blocks, which are final by then).
    let mut def: Vec<Option<NodeId>> = vec![None; n];
    let mut memo = SharedMemo::default();
    let mut kept_rows = Vec::new();
    let mut solved_order = Vec::new();
    let last = order.blocks.len().saturating_sub(1);
    for (b, block) in order.blocks.iter().enumerate() {
        // IDA needs at least one equation: a model that is all explicit keeps its last
        // block (nothing solved before it depends on it).
        let keep_one = b == last && kept_rows.is_empty();
        if let ([r], false) = (&block[..], keep_one) {
            let r = *r;
            let Some(i) = col_of_row[r] else { continue };
            if let Some(&a) = coefficient[r].get(&i) {
                let z = dae.y_sym(i);
                let zero = dae.graph.zero();
                let rest = dae.graph.substitute(dae.residuals[r], &mut |l| {
                    (l == Leaf::Sym(z)).then_some(zero)
                });
                let neg = dae.graph.neg(rest);
                let solved = dae.graph.div(neg, a);
                let solved = substitute_defs(dae, solved, &mut memo, &def);
                def[i] = Some(solved);
                solved_order.push((i, r));
                continue;
            }
        }
        kept_rows.extend(block.iter().copied());
    }
    let eliminated = def.iter().filter(|d| d.is_some()).count();
    if eliminated == 0 {
        return 0;
    }
    kept_rows.sort_unstable();

    // Everything else in terms of the kept entries, then renumbered.
    let mut new_index = vec![None; n];
    let mut kept = Vec::new();
    for (i, d) in def.iter().enumerate() {
        if d.is_none() {
            new_index[i] = Some(kept.len());
            kept.push(i);
        }
    }
    let renamed: Vec<Option<[NodeId; 3]>> = new_index
        .iter()
        .map(|j| {
            j.map(|j| {
                let s = Sym(y_base + j as u32);
                [dae.graph.sym(s), dae.graph.der(s), dae.graph.pre(s)]
            })
        })
        .collect();
    let mut renumber_memo = SharedMemo::default();
    let mut map = |dae: &mut Dae, e: NodeId| -> NodeId {
        let e = substitute_defs(dae, e, &mut memo, &def);
        dae.graph
            .substitute_shared(e, &mut renumber_memo, &mut |l| {
                let nodes = renamed[y_index(l.sym())?]?;
                Some(match l {
                    Leaf::Sym(_) => nodes[0],
                    Leaf::Der(_) => nodes[1],
                    Leaf::Pre(_) => nodes[2],
                })
            })
    };

    let residuals: Vec<NodeId> = kept_rows
        .iter()
        .map(|&r| map(dae, dae.residuals[r]))
        .collect();
    let origins: Vec<ResidualOrigin> = kept_rows
        .iter()
        .map(|&r| match dae.origins[r].clone() {
            ResidualOrigin::Link { var, of } => ResidualOrigin::Link {
                var: new_index[var].unwrap_or(var),
                of: new_index[of].unwrap_or(of),
            },
            o => o,
        })
        .collect();
    for k in 0..dae.initial.len() {
        dae.initial[k].node = map(dae, dae.initial[k].node);
    }
    for k in 0..dae.initial_discrete.len() {
        dae.initial_discrete[k].1 = map(dae, dae.initial_discrete[k].1);
    }
    for k in 0..dae.parameter_starts.len() {
        dae.parameter_starts[k].1 = map(dae, dae.parameter_starts[k].1);
    }
    let starts = std::mem::take(&mut dae.default_starts);
    for (i, node) in starts {
        if let Some(j) = new_index[i] {
            let node = map(dae, node);
            dae.default_starts.push((j, node));
        }
    }
    let mut whens = std::mem::take(&mut dae.whens);
    for clause in &mut whens {
        for (cond, actions) in &mut clause.branches {
            *cond = map(dae, *cond);
            for a in actions {
                match a {
                    Action::Assign { value, .. } => *value = map(dae, *value),
                    Action::Reinit { entry, value, .. } => {
                        *value = map(dae, *value);
                        // Reinit targets are states, never eliminated.
                        *entry = new_index[*entry].unwrap_or(*entry);
                    }
                    Action::Assert { condition, .. } => *condition = map(dae, *condition),
                    Action::Terminate { .. } => {}
                }
            }
        }
    }
    dae.whens = whens;
    for k in 0..dae.checks.len() {
        dae.checks[k].condition = map(dae, dae.checks[k].condition);
    }
    for k in 0..dae.discrete_defs.len() {
        dae.discrete_defs[k].1 = map(dae, dae.discrete_defs[k].1);
    }
    for k in 0..dae.outputs.len() {
        dae.outputs[k].1 = map(dae, dae.outputs[k].1);
    }
    for l in 0..dae.selection_levels.len() {
        for k in 0..dae.selection_levels[l].entries.len() {
            let node = dae.selection_levels[l].entries[k].2;
            dae.selection_levels[l].entries[k].2 = map(dae, node);
        }
    }
    for k in 0..dae.jumps.len() {
        dae.jumps[k].arg = map(dae, dae.jumps[k].arg);
        dae.jumps[k].lower = map(dae, dae.jumps[k].lower);
        dae.jumps[k].upper = map(dae, dae.jumps[k].upper);
    }
    dae.definitions = solved_order
        .iter()
        .filter_map(|&(i, r)| Some((map(dae, def[i]?), dae.origins[r].clone())))
        .collect();
    dae.residuals = residuals;
    dae.origins = origins;
    dae.y_start = kept.iter().map(|&i| dae.y_start[i]).collect();
    dae.y = kept.iter().map(|&i| dae.y[i].clone()).collect();
    dae.jacobians.clear();
    n - kept.len()
}

/// `e` with the eliminated unknowns replaced by their definitions (which are final).
fn substitute_defs(
    dae: &mut Dae,
    e: NodeId,
    memo: &mut SharedMemo,
    def: &[Option<NodeId>],
) -> NodeId {
    let y_base = dae.y_base;
    dae.graph.substitute_shared(e, memo, &mut |l| match l {
        Leaf::Sym(s) if s.0 >= y_base => def.get((s.0 - y_base) as usize).copied().flatten(),
        _ => None,
    })
}

/// The coefficient `a` if `res = a*z + b` with `a` a nonzero function of constants and
/// parameters only (so dividing by it is safe for the whole run).
fn linear_coefficient(dae: &mut Dae, res: NodeId, z: Sym, values: &[f64]) -> Option<NodeId> {
    let a = dae.graph.diff(res, z).ok()?;
    for leaf in dae.graph.support(a) {
        let Leaf::Sym(s) = leaf else { return None };
        if s.0 < dae.known_base || s.0 >= dae.y_base {
            return None;
        }
        let v = (s.0 - dae.known_base) as usize;
        let var = dae.model.variables.get(v)?;
        if !matches!(
            var.variability,
            Variability::Parameter | Variability::Constant
        ) {
            return None;
        }
    }
    if dae.graph.uses_time(a) {
        return None;
    }
    let value = dae.graph.eval(a, &Env::new(values, 0.0)).ok()?;
    (value.is_finite() && value != 0.0).then_some(a)
}

/// Values of every symbol below `y_base` (parameters at their start values), for
/// evaluating coefficients.
fn symbol_values(dae: &Dae) -> Vec<f64> {
    let mut v = vec![0.0; dae.y_base as usize];
    for (k, x) in dae.known_start.iter().enumerate() {
        if let Some(slot) = v.get_mut(dae.known_base as usize + k) {
            *slot = *x;
        }
    }
    v
}

/// Every node the run evaluates besides the residuals.
fn all_roots(dae: &Dae) -> Vec<NodeId> {
    let mut roots = dae.residuals.clone();
    roots.extend(dae.initial.iter().map(|i| i.node));
    roots.extend(dae.initial_discrete.iter().map(|d| d.1));
    roots.extend(dae.parameter_starts.iter().map(|d| d.1));
    roots.extend(dae.default_starts.iter().map(|d| d.1));
    for clause in &dae.whens {
        for (cond, actions) in &clause.branches {
            roots.push(*cond);
            roots.extend(actions.iter().filter_map(Action::node));
        }
    }
    roots.extend(dae.checks.iter().map(|c| c.condition));
    roots.extend(dae.discrete_defs.iter().map(|d| d.1));
    roots.extend(dae.outputs.iter().map(|o| o.1));
    for j in &dae.jumps {
        roots.extend([j.arg, j.lower, j.upper]);
    }
    for l in &dae.selection_levels {
        roots.extend(l.entries.iter().map(|e| e.2));
    }
    roots
}

/// Which y entries appear under `pre(...)` anywhere: they stay in `y`.
fn pre_used(dae: &Dae, y_index: &dyn Fn(Sym) -> Option<usize>) -> Vec<bool> {
    let mut used = vec![false; dae.y.len()];
    for node in dae.graph.reachable(&all_roots(dae)) {
        if let crate::expr::Node::Leaf(Leaf::Pre(s)) = dae.graph.node(node) {
            if let Some(i) = y_index(s) {
                used[i] = true;
            }
        }
    }
    used
}
