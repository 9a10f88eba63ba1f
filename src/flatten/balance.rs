//! The balance check: as many scalar equations as unknowns, and if not, which ones are
//! the surplus (found with a maximum bipartite matching of equations to unknowns).

use crate::diagnostics::{Code, Diagnostic};
use crate::flat::{Connector, Equation, FlatModel, Origin, WhenAction};

use super::blame::{competing_rows, connector_noun, missing_columns, surplus_rows, Blame, Cause};

/// Counts of a balanced model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Balance {
    pub equations: usize,
    pub unknowns: usize,
    /// Of the unknowns, how many appear differentiated (candidate states).
    pub differentiated: usize,
}

/// One scalar equation for the matching: a label and the unknowns it involves.
struct Row {
    label: String,
    origin: Origin,
    vars: Vec<usize>,
}

/// Most equations or variables listed in one diagnostic.
const LIMIT: usize = 12;

/// Check that `m` has as many equations as unknowns; say which are surplus if not.
pub fn check_balance(m: &FlatModel) -> Result<Balance, Vec<Diagnostic>> {
    let unknown: Vec<bool> = m.variables.iter().map(|v| v.is_unknown()).collect();
    let mut differentiated = vec![false; m.variables.len()];
    let mut rows = Vec::new();
    for eq in &m.equations {
        match eq {
            Equation::Equal { lhs, rhs, origin } => {
                let mut vars = Vec::new();
                for e in [lhs, rhs] {
                    e.visit_vars(&mut |v, d| {
                        if unknown.get(v).copied().unwrap_or(false) {
                            if d {
                                differentiated[v] = true;
                            }
                            if !vars.contains(&v) {
                                vars.push(v);
                            }
                        }
                    });
                }
                rows.push(Row {
                    label: m.equation_text(eq, "").trim_end().to_string(),
                    origin: origin.clone(),
                    vars,
                });
            }
            Equation::When { branches, origin } => {
                if let Some((_, acts)) = branches.first() {
                    for a in acts {
                        if let WhenAction::Assign { var, .. } = a {
                            rows.push(Row {
                                label: format!("{} = ... (in when)", m.variables[*var].name),
                                origin: origin.clone(),
                                vars: vec![*var],
                            });
                        }
                    }
                }
            }
            Equation::Assert { .. } => {}
        }
    }
    for a in &m.algorithms {
        for v in &a.outputs {
            rows.push(Row {
                label: format!("{} := ... (algorithm)", m.variables[*v].name),
                origin: a.origin.clone(),
                vars: vec![*v],
            });
        }
    }
    held_after_initialisation(m, &unknown, &mut rows);
    let n_unknowns = unknown.iter().filter(|u| **u).count();
    let n_eq = rows.len();
    let n_diff = differentiated.iter().filter(|d| **d).count();
    let adj: Vec<Vec<usize>> = rows.iter().map(|r| r.vars.clone()).collect();
    let (eq_match, var_match) = maximum_matching(&adj, m.variables.len());
    let all_matched = eq_match.iter().all(Option::is_some)
        && (0..m.variables.len()).all(|v| !unknown[v] || var_match[v].is_some());
    if n_eq == n_unknowns && all_matched {
        return Ok(Balance {
            equations: n_eq,
            unknowns: n_unknowns,
            differentiated: n_diff,
        });
    }
    // Which equations and unknowns to name: see `blame`.
    let blame = Blame::new(m);
    let keys: Vec<_> = rows
        .iter()
        .enumerate()
        .map(|(i, r)| blame.equation_key(&r.origin, i))
        .collect();
    let (surplus, row_of_col) = surplus_rows(&adj, m.variables.len(), &keys);
    let missing = missing_columns(&adj, m.variables.len(), &unknown, |v| blame.variable_key(v));
    let d = if n_eq == n_unknowns {
        singular(m, &blame, &rows, &surplus, &missing)
    } else if n_eq > n_unknowns {
        over_determined(
            m,
            &rows,
            &adj,
            &row_of_col,
            &surplus,
            &missing,
            n_eq,
            n_unknowns,
        )
    } else {
        under_determined(m, &blame, &missing, n_eq, n_unknowns)
    };
    Err(vec![d])
}

/// `a`, `b`, ... (at most LIMIT names, then "...").
fn name_list(m: &FlatModel, vars: &[usize]) -> String {
    let shown: Vec<String> = vars
        .iter()
        .take(LIMIT)
        .map(|v| format!("`{}`", m.variables[*v].name))
        .collect();
    format!(
        "{}{}",
        shown.join(", "),
        if vars.len() > LIMIT { ", ..." } else { "" }
    )
}

/// Balanced by count, but some equations compete for the same unknowns while others are
/// left without one: structurally singular. An unconnected input or connector among the
/// unknowns left over is named as the cause, at the user's component.
fn singular(
    m: &FlatModel,
    blame: &Blame,
    rows: &[Row],
    surplus: &[usize],
    missing: &[usize],
) -> Diagnostic {
    let cause = missing.iter().find_map(|v| blame.cause(*v));
    let mut d = match cause {
        Some((k, c)) => Diagnostic::new(
            Code::Singular,
            format!(
                "the model is structurally singular: {}",
                cause_text(m, k, c)
            ),
        )
        .at(c.component_span)
        .label(format!("`{}` is declared here", c.component)),
        None => {
            let mut d = Diagnostic::new(
                Code::Singular,
                format!(
                    "the model is structurally singular: {} equation(s) cannot be matched to an unknown of their own",
                    surplus.len()
                ),
            );
            if let Some(first) = surplus.first() {
                d = d.at(rows[*first].origin.span).label(
                    "this equation only involves unknowns other equations already determine",
                );
            }
            d
        }
    };
    for r in surplus.iter().take(LIMIT) {
        d = d.note(format!("redundant or conflicting: {}", rows[*r].label));
    }
    d = d.note(format!(
        "not determined by any equation: {}",
        name_list(m, missing)
    ));
    match cause {
        Some((k, c)) => d.with_help(fix_text(k, c)),
        None => d.with_help("some variables have no equation while others have too many: check the connections and the equations listed"),
    }
}

#[allow(clippy::too_many_arguments)]
fn over_determined(
    m: &FlatModel,
    rows: &[Row],
    adj: &[Vec<usize>],
    row_of_col: &[Option<usize>],
    surplus: &[usize],
    missing: &[usize],
    n_eq: usize,
    n_unknowns: usize,
) -> Diagnostic {
    let mut d = Diagnostic::new(
        Code::OverDetermined,
        format!(
            "the model has {n_eq} equations but only {n_unknowns} unknowns: {} equation(s) too many",
            n_eq - n_unknowns
        ),
    );
    if let Some(first) = surplus.first() {
        d = d
            .at(rows[*first].origin.span)
            .label("this equation has no unknown left to determine");
    }
    for r in surplus.iter().take(LIMIT) {
        d = d.note(format!("surplus candidate: {}", rows[*r].label));
    }
    if surplus.len() > LIMIT {
        d = d.note(format!("... and {} more", surplus.len() - LIMIT));
    }
    // The equations it competes with: removing any one of them instead also balances.
    let mut rivals: Vec<usize> = competing_rows(adj, row_of_col, surplus)
        .into_iter()
        .filter(|r| !surplus.contains(r))
        .collect();
    rivals.sort_unstable();
    if !rivals.is_empty() {
        let shown: Vec<&str> = rivals
            .iter()
            .take(LIMIT)
            .map(|r| rows[*r].label.as_str())
            .collect();
        d = d.note(format!(
            "it determines the same unknowns as: {}{}",
            shown.join("  "),
            if rivals.len() > LIMIT { "  ..." } else { "" }
        ));
    }
    if !missing.is_empty() {
        d = d.note(format!(
            "while these have no equation: {}",
            name_list(m, missing)
        ));
    }
    d.with_help("remove the redundant equation (or one of those it competes with), or declare a variable that they determine")
}

fn under_determined(
    m: &FlatModel,
    blame: &Blame,
    missing: &[usize],
    n_eq: usize,
    n_unknowns: usize,
) -> Diagnostic {
    let counts = format!(
        "the model has {n_unknowns} unknowns but only {n_eq} equations: {} equation(s) missing",
        n_unknowns - n_eq
    );
    let not_determined = format!("not determined by any equation: {}", name_list(m, missing));
    let Some(&first) = missing.first() else {
        return Diagnostic::new(Code::UnderDetermined, counts);
    };
    let Some((cause, c)) = blame.cause(first) else {
        return Diagnostic::new(Code::UnderDetermined, counts)
            .at(m.variables[first].span)
            .label("no equation determines this variable")
            .note(not_determined)
            .with_help(
                "add equations for these variables, bind them (`Real x = ...`), or make them parameters",
            );
    };
    let mut d = Diagnostic::new(
        Code::UnderDetermined,
        format!("{} ({counts})", cause_text(m, cause, c)),
    )
    .at(c.component_span);
    d = match cause {
        Cause::UnconnectedInput => d.label(format!(
            "`{}` is declared here; its input `{}` has no connection and no value",
            c.component,
            c.member_name()
        )),
        Cause::OpenConnector => d.label(format!(
            "`{}` is declared here; nothing is connected to `{}`",
            c.component, c.name
        )),
    };
    if c.span != c.component_span {
        d = d.also(c.span, format!("`{}` is declared here", c.name));
    }
    let mut others: Vec<String> = Vec::new();
    for v in missing.iter().skip(1) {
        if let Some((k, o)) = blame.cause(*v) {
            let t = cause_text(m, k, o);
            if o.name != c.name && !others.contains(&t) {
                others.push(t);
            }
        }
    }
    for o in others.iter().take(LIMIT) {
        d = d.note(format!("also: {o}"));
    }
    d = d.note(not_determined);
    d.with_help(fix_text(cause, c))
}

/// What fixes an unconnected input or connector.
fn fix_text(cause: Cause, c: &Connector) -> String {
    match cause {
        Cause::UnconnectedInput => format!(
            "connect it to a signal (`connect(<output>, {})`), or give it a value in the modifier (`{}`)",
            c.name,
            super::unconnected::modifier_text(c)
        ),
        Cause::OpenConnector => format!(
            "connect `{}` to the rest of the system, or fix it (connect it to a Fixed or Ground component, or give its potential a value)",
            c.name
        ),
    }
}

/// "input `j.u` is not connected" / "flange `j.flange_a` is connected to nothing: its
/// potential `phi` is not determined".
fn cause_text(m: &FlatModel, cause: Cause, c: &Connector) -> String {
    match cause {
        Cause::UnconnectedInput => format!("input `{}` is not connected", c.name),
        Cause::OpenConnector => {
            let potentials: Vec<String> = c
                .variables
                .iter()
                .filter(|v| !m.variables[**v].flow)
                .map(|v| format!("`{}`", c.member(m, *v)))
                .collect();
            format!(
                "{} `{}` is connected to nothing: its potential {} {} not determined",
                connector_noun(&c.class),
                c.name,
                potentials.join(", "),
                if potentials.len() == 1 { "is" } else { "are" }
            )
        }
    }
}

/// Discrete unknowns that an initial algorithm or initial equation assigns and no
/// equation determines are given their value at initialisation and hold it afterwards
/// (`discrete Real T; initial algorithm T := 3;`): a row each, so they are not reported
/// as undetermined. Only those the other rows leave unmatched, so a variable that also
/// has an equation is not counted twice.
fn held_after_initialisation(m: &FlatModel, unknown: &[bool], rows: &mut Vec<Row>) {
    let is_discrete = |v: usize| {
        let var = &m.variables[v];
        unknown[v]
            && (var.variability == crate::flat::Variability::Discrete
                || var.ty != crate::flat::ScalarType::Real)
    };
    let mut candidates: Vec<(usize, crate::diagnostics::Span, &str)> = Vec::new();
    for a in &m.initial_algorithms {
        for &v in &a.outputs {
            candidates.push((v, a.origin.span, "initial algorithm"));
        }
    }
    for eq in &m.initial_equations {
        if let Equation::Equal { lhs, rhs, origin } = eq {
            for side in [lhs, rhs] {
                let v = match side {
                    crate::flat::Expr::Var(v) => *v,
                    crate::flat::Expr::Builtin(crate::flat::Builtin::Pre, args) => {
                        match args.as_slice() {
                            [crate::flat::Expr::Var(v)] => *v,
                            _ => continue,
                        }
                    }
                    _ => continue,
                };
                candidates.push((v, origin.span, "initial equation"));
            }
        }
    }
    candidates.retain(|(v, _, _)| is_discrete(*v));
    if candidates.is_empty() {
        return;
    }
    let adj: Vec<Vec<usize>> = rows.iter().map(|r| r.vars.clone()).collect();
    let (_, var_match) = maximum_matching(&adj, m.variables.len());
    let mut added = vec![false; m.variables.len()];
    for (v, span, what) in candidates {
        if var_match[v].is_none() && !added[v] {
            added[v] = true;
            rows.push(Row {
                label: format!("{} := ... ({what}; held afterwards)", m.variables[v].name),
                origin: Origin {
                    span,
                    context: String::new(),
                },
                vars: vec![v],
            });
        }
    }
}

/// Maximum bipartite matching (augmenting paths, iterative so large models cannot
/// overflow the stack). Returns, per row, its matched column and, per column, its row.
pub fn maximum_matching(
    adj: &[Vec<usize>],
    n_cols: usize,
) -> (Vec<Option<usize>>, Vec<Option<usize>>) {
    hopcroft_karp(adj, n_cols)
}

/// Hopcroft–Karp: augment along many shortest paths per phase, O(E √V). The row-by-row
/// search needed one long augmenting path per row on chains of 10⁴ components (quadratic).
fn hopcroft_karp(adj: &[Vec<usize>], n_cols: usize) -> (Vec<Option<usize>>, Vec<Option<usize>>) {
    const INF: usize = usize::MAX;
    let n_rows = adj.len();
    let mut row_of: Vec<Option<usize>> = vec![None; n_cols];
    let mut col_of: Vec<Option<usize>> = vec![None; n_rows];
    // Greedy start.
    for (r, cols) in adj.iter().enumerate() {
        if let Some(&c) = cols.iter().find(|c| row_of[**c].is_none()) {
            row_of[c] = Some(r);
            col_of[r] = Some(c);
        }
    }
    let mut dist = vec![INF; n_rows];
    let mut next_edge = vec![0usize; n_rows];
    loop {
        // BFS layers from the free rows over alternating paths.
        let mut queue: Vec<usize> = Vec::new();
        for r in 0..n_rows {
            if col_of[r].is_none() {
                dist[r] = 0;
                queue.push(r);
            } else {
                dist[r] = INF;
            }
        }
        let mut found = false;
        let mut head = 0;
        while head < queue.len() {
            let r = queue[head];
            head += 1;
            for &c in &adj[r] {
                match row_of[c] {
                    None => found = true,
                    Some(r2) if dist[r2] == INF => {
                        dist[r2] = dist[r] + 1;
                        queue.push(r2);
                    }
                    Some(_) => {}
                }
            }
        }
        if !found {
            break;
        }
        // DFS along the layers from every free row; a row that leads nowhere is cut off.
        next_edge.iter_mut().for_each(|k| *k = 0);
        for start in 0..n_rows {
            if col_of[start].is_some() {
                continue;
            }
            let mut stack = vec![start];
            let mut path: Vec<usize> = Vec::new();
            while let Some(&u) = stack.last() {
                if next_edge[u] >= adj[u].len() {
                    dist[u] = INF;
                    stack.pop();
                    path.pop();
                    continue;
                }
                let c = adj[u][next_edge[u]];
                next_edge[u] += 1;
                match row_of[c] {
                    None => {
                        path.push(c);
                        for (r, c) in stack.iter().zip(&path) {
                            row_of[*c] = Some(*r);
                            col_of[*r] = Some(*c);
                        }
                        break;
                    }
                    Some(r2) if dist[r2] != INF && dist[r2] == dist[u] + 1 => {
                        path.push(c);
                        stack.push(r2);
                    }
                    Some(_) => {}
                }
            }
        }
    }
    (col_of, row_of)
}

/// A maximum matching that favours earlier rows: rows are taken in order and a row once
/// matched stays matched, so a later row is matched only if it adds to the earlier ones
/// (used to add optional equations, such as default initial conditions, by preference).
pub fn matching_in_order(
    adj: &[Vec<usize>],
    n_cols: usize,
) -> (Vec<Option<usize>>, Vec<Option<usize>>) {
    matching(adj, n_cols, false)
}

fn matching(
    adj: &[Vec<usize>],
    n_cols: usize,
    greedy: bool,
) -> (Vec<Option<usize>>, Vec<Option<usize>>) {
    let mut row_of: Vec<Option<usize>> = vec![None; n_cols];
    let mut col_of: Vec<Option<usize>> = vec![None; adj.len()];
    // Cheap greedy start (only when row order does not matter).
    for (r, cols) in adj.iter().enumerate().filter(|_| greedy) {
        if let Some(&c) = cols.iter().find(|c| row_of[**c].is_none()) {
            row_of[c] = Some(r);
            col_of[r] = Some(c);
        }
    }
    let mut visited = vec![usize::MAX; n_cols];
    // A failed search's columns stay dead: an augmentation elsewhere cannot pass through
    // them (from any of them every reachable column was visited and matched), so no
    // later search can end through them either. Without this, every row that cannot be
    // matched (surplus optional equations) searched the whole graph again.
    const DEAD: usize = usize::MAX - 1;
    // Lookahead (Duff's MC21): each row's free columns are searched from where the last
    // search stopped, so finding a free column costs O(edges) over the whole matching and
    // a path ends as soon as a row on it has a free column, instead of going deep first
    // (quadratic on long chains of equations).
    let mut free_from = vec![0usize; adj.len()];
    let mut free_column = |r: usize, row_of: &[Option<usize>], visited: &[usize], start: usize| {
        while free_from[r] < adj[r].len() {
            let c = adj[r][free_from[r]];
            if row_of[c].is_none() && visited[c] != start {
                return Some(c);
            }
            free_from[r] += 1;
        }
        None
    };
    for start in 0..adj.len() {
        if col_of[start].is_some() {
            continue;
        }
        // DFS over rows; stack of (row, next edge index); parent column per row on path.
        let mut stack: Vec<(usize, usize)> = vec![(start, 0)];
        let mut path_cols: Vec<usize> = Vec::new();
        let mut touched: Vec<usize> = Vec::new();
        let mut found = false;
        while let Some(&mut (r, ref mut k)) = stack.last_mut() {
            if *k == 0 {
                if let Some(c) = free_column(r, &row_of, &visited, start) {
                    visited[c] = start;
                    path_cols.push(c);
                    found = true;
                    break;
                }
            }
            if *k >= adj[r].len() {
                stack.pop();
                path_cols.pop();
                continue;
            }
            let c = adj[r][*k];
            *k += 1;
            if visited[c] == start || visited[c] == DEAD {
                continue;
            }
            visited[c] = start;
            touched.push(c);
            path_cols.push(c);
            match row_of[c] {
                None => {
                    found = true;
                    break;
                }
                Some(r2) => stack.push((r2, 0)),
            }
        }
        if found {
            // Rows on the stack are matched to the columns on the path, in order.
            for (i, (r, _)) in stack.iter().enumerate() {
                let c = path_cols[i];
                row_of[c] = Some(*r);
                col_of[*r] = Some(c);
            }
        } else {
            for c in touched {
                visited[c] = DEAD;
            }
        }
    }
    (col_of, row_of)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hopcroft–Karp against the row-by-row augmenting search (an independent algorithm)
    /// on pseudo-random sparse graphs: the same matching size, and a valid matching.
    #[test]
    fn hopcroft_karp_matches_row_by_row_search() {
        let mut seed = 12345u64;
        let mut next = |m: usize| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 33) as usize) % m
        };
        for case in 0..200 {
            let (rows, cols) = (1 + next(30), 1 + next(30));
            let adj: Vec<Vec<usize>> = (0..rows)
                .map(|_| {
                    let mut r: Vec<usize> = (0..next(4)).map(|_| next(cols)).collect();
                    r.sort_unstable();
                    r.dedup();
                    r
                })
                .collect();
            let (hk, hk_cols) = hopcroft_karp(&adj, cols);
            let (dfs, _) = matching(&adj, cols, true);
            let size = |m: &[Option<usize>]| m.iter().filter(|x| x.is_some()).count();
            assert_eq!(size(&hk), size(&dfs), "case {case}: {adj:?}");
            for (r, c) in hk.iter().enumerate() {
                if let Some(c) = c {
                    assert!(adj[r].contains(c));
                    assert_eq!(hk_cols[*c], Some(r));
                }
            }
        }
    }

    #[test]
    fn matching_finds_augmenting_paths() {
        // Greedy would match row0-col0 and leave row1 (which only has col0) unmatched.
        let adj = vec![vec![0, 1], vec![0]];
        let (rows, cols) = maximum_matching(&adj, 2);
        assert_eq!(rows, vec![Some(1), Some(0)]);
        assert_eq!(cols, vec![Some(1), Some(0)]);
        // Three rows on two columns: one row stays unmatched.
        let adj = vec![vec![0], vec![0, 1], vec![1]];
        let (rows, _) = maximum_matching(&adj, 2);
        assert_eq!(rows.iter().filter(|r| r.is_some()).count(), 2);
    }
}
