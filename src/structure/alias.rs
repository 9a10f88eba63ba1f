//! Alias elimination: `a = b`, `a = -b`, `a + b = 0` and `a = <known>` equations are
//! removed and their variables replaced by one representative (or the known value).
//!
//! Connection equations make most of these: a model of N components typically has about
//! half of its equations of this form. Eliminated variables keep a defining expression so
//! results still report them.

use crate::ast::{BinOp, UnOp};
use crate::flat::{Equation, Expr, FlatModel, VarId, Variability, Variable, WhenAction};

/// What alias elimination produced.
#[derive(Debug, Clone)]
pub struct Aliased {
    /// The model with alias equations removed and aliases substituted everywhere.
    pub model: FlatModel,
    /// Every eliminated variable with the expression that computes it (over kept
    /// variables, parameters and constants).
    pub eliminated: Vec<(VarId, Expr)>,
}

/// A signed atom: ±variable, or a known expression (parameters, constants).
enum Side {
    Var(f64, VarId),
    Known(Expr),
}

/// Eliminate aliases in `m`.
pub fn eliminate_aliases(m: &FlatModel) -> Aliased {
    let n = m.variables.len();
    let eligible = eligible_variables(m);
    let mut uf = SignedUnionFind::new(n);
    let mut known_of_root: Vec<Option<Expr>> = vec![None; n];
    let differentiated = differentiated_variables(m);
    let priority: Vec<Priority> = m
        .variables
        .iter()
        .enumerate()
        .map(|(i, v)| Priority::of(v, i, differentiated[i]))
        .collect();
    let mut keep = Vec::with_capacity(m.equations.len());
    for eq in &m.equations {
        let Equation::Equal { lhs, rhs, .. } = eq else {
            keep.push(eq.clone());
            continue;
        };
        let used = match alias_form(lhs, rhs, m, &eligible) {
            Some((Side::Var(sa, a), Side::Var(sb, b))) => {
                // sa*a + sb*b = 0  =>  a = (-sb/sa) * b
                m.variables[a].ty == m.variables[b].ty
                    && uf.union(a, b, -sb / sa, &priority, &mut known_of_root)
            }
            Some((Side::Var(sa, a), Side::Known(k))) | Some((Side::Known(k), Side::Var(sa, a))) => {
                // sa*a = k  (from `a = k` or `k = a`, signs folded into sa)
                let (root, s) = uf.find(a);
                if known_of_root[root].is_some() {
                    false
                } else {
                    // root = a / s = k / (sa * s)
                    let factor = 1.0 / (sa * s);
                    known_of_root[root] = Some(scale(factor, k));
                    true
                }
            }
            _ => false,
        };
        if !used {
            keep.push(eq.clone());
        }
    }
    // Definitions of eliminated variables.
    let mut subst: Vec<Option<Expr>> = vec![None; n];
    let mut eliminated = Vec::new();
    for (v, slot) in subst.iter_mut().enumerate() {
        let (root, s) = uf.find(v);
        let def = match &known_of_root[root] {
            Some(k) => Some(scale(s, k.clone())),
            None if root != v => Some(scale(s, Expr::Var(root))),
            None => None,
        };
        if let Some(d) = def {
            *slot = Some(d.clone());
            eliminated.push((v, d));
        }
    }
    let mut model = m.clone();
    model.equations = keep;
    let inherited = inherit_starts(&mut model.variables, &uf, &known_of_root);
    // A fixed start of an eliminated alias that its representative did not take is still
    // an initial condition: as an initial equation `v = start` (on the representative
    // after substitution), so a redundant one is checked (W203, or E302 if it disagrees)
    // instead of vanishing.
    for (v, var) in m.variables.iter().enumerate() {
        if subst[v].is_none() || inherited[v] || var.fixed != Some(true) {
            continue;
        }
        let Some(start) = &var.start else { continue };
        model.initial_equations.push(Equation::Equal {
            lhs: Expr::Var(v),
            rhs: start.clone(),
            origin: crate::flat::Origin {
                span: var.spans.fixed.or(var.spans.start).unwrap_or(var.span),
                context: format!("{FIXED_START_OF}{}", var.name),
            },
        });
    }
    substitute_model(&mut model, &subst);
    Aliased { model, eliminated }
}

/// Unknowns that may be eliminated: not assigned in `when` or algorithms, not reinit
/// targets (those stay as they are so event handling keeps its variables).
fn eligible_variables(m: &FlatModel) -> Vec<bool> {
    let mut ok: Vec<bool> = m.variables.iter().map(|v| v.is_unknown()).collect();
    for eq in &m.equations {
        if let Equation::When { branches, .. } = eq {
            for (_, acts) in branches {
                for a in acts {
                    if let WhenAction::Assign { var, .. } | WhenAction::Reinit { var, .. } = a {
                        ok[*var] = false;
                    }
                }
            }
        }
    }
    for a in &m.algorithms {
        for v in &a.outputs {
            ok[*v] = false;
        }
        for s in &a.statements {
            mark_reinit(s, &mut ok);
        }
    }
    ok
}

fn mark_reinit(s: &crate::flat::Statement, ok: &mut [bool]) {
    use crate::flat::Statement as S;
    match s {
        S::Reinit { var, .. } => ok[*var] = false,
        S::If {
            branches,
            otherwise,
        } => {
            branches
                .iter()
                .flat_map(|(_, b)| b)
                .chain(otherwise)
                .for_each(|x| mark_reinit(x, ok));
        }
        S::While { body, .. } => body.iter().for_each(|x| mark_reinit(x, ok)),
        S::When { branches } => branches
            .iter()
            .flat_map(|(_, b)| b)
            .for_each(|x| mark_reinit(x, ok)),
        _ => {}
    }
}

/// Recognise `±a ± b = 0`-shaped and `±a = known` equations.
fn alias_form(lhs: &Expr, rhs: &Expr, m: &FlatModel, eligible: &[bool]) -> Option<(Side, Side)> {
    let mut terms: Vec<(f64, &Expr)> = Vec::new();
    collect_terms(lhs, 1.0, &mut terms)?;
    collect_terms(rhs, -1.0, &mut terms)?;
    let mut vars = Vec::new();
    let mut known = Vec::new();
    for (s, e) in terms {
        match e {
            Expr::Var(v) if eligible[*v] => vars.push((s, *v)),
            e if is_known(e, m) => known.push((s, e)),
            _ => return None,
        }
    }
    match (vars.len(), known.len()) {
        (2, 0) if vars[0].1 != vars[1].1 => Some((
            Side::Var(vars[0].0, vars[0].1),
            Side::Var(vars[1].0, vars[1].1),
        )),
        (1, _) => {
            // s*a + Σ sk*k = 0  =>  s*a = -Σ sk*k
            let mut k: Option<Expr> = None;
            for (s, e) in known {
                let t = scale(-s, e.clone());
                k = Some(match k {
                    None => t,
                    Some(acc) => Expr::binary(BinOp::Add, acc, t),
                });
            }
            Some((
                Side::Var(vars[0].0, vars[0].1),
                Side::Known(k.unwrap_or(Expr::Real(0.0))),
            ))
        }
        _ => None,
    }
}

/// Flatten a sum/difference/negation into signed terms; None if it is anything else
/// at the top (products, calls) — those are not aliases.
fn collect_terms<'e>(e: &'e Expr, sign: f64, out: &mut Vec<(f64, &'e Expr)>) -> Option<()> {
    match e {
        Expr::Binary(BinOp::Add, a, b) => {
            collect_terms(a, sign, out)?;
            collect_terms(b, sign, out)
        }
        Expr::Binary(BinOp::Sub, a, b) => {
            collect_terms(a, sign, out)?;
            collect_terms(b, -sign, out)
        }
        Expr::Unary(UnOp::Neg, a) => collect_terms(a, -sign, out),
        Expr::Integer(0) => Some(()),
        Expr::Real(x) if *x == 0.0 => Some(()),
        _ => {
            if out.len() >= 4 {
                return None;
            }
            out.push((sign, e));
            Some(())
        }
    }
}

/// Does `e` depend only on parameters and constants?
fn is_known(e: &Expr, m: &FlatModel) -> bool {
    let mut known = true;
    let mut time = false;
    e.visit_vars(&mut |v, _| {
        if !matches!(
            m.variables[v].variability,
            Variability::Parameter | Variability::Constant
        ) {
            known = false;
        }
    });
    check_time(e, &mut time);
    known && !time
}

fn check_time(e: &Expr, found: &mut bool) {
    match e {
        Expr::Time => *found = true,
        Expr::Unary(_, a) => check_time(a, found),
        Expr::Binary(_, a, b) => {
            check_time(a, found);
            check_time(b, found);
        }
        Expr::If(br, o) => {
            for (c, x) in br {
                check_time(c, found);
                check_time(x, found);
            }
            check_time(o, found);
        }
        // Event operators and user functions: treat as time-varying.
        Expr::Builtin(_, _) | Expr::Call { .. } => *found = true,
        _ => {}
    }
}

/// `s * e`, without writing `1 *` or `-1 *`.
fn scale(s: f64, e: Expr) -> Expr {
    if s == 1.0 {
        e
    } else if s == -1.0 {
        match e {
            Expr::Unary(UnOp::Neg, a) => *a,
            Expr::Real(x) => Expr::Real(-x),
            Expr::Integer(i) if i != i64::MIN => Expr::Integer(-i),
            e => Expr::negate(e),
        }
    } else {
        Expr::binary(BinOp::Mul, Expr::Real(s), e)
    }
}

/// Why one variable makes a better representative than another (higher is better).
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd)]
struct Priority {
    differentiated: bool,
    fixed: bool,
    has_start: bool,
    public: bool,
    /// Shallower names (fewer dots) read better in results.
    shallow: i64,
    /// Earlier declared wins ties.
    early: i64,
}

impl Priority {
    fn of(v: &Variable, i: usize, differentiated: bool) -> Priority {
        Priority {
            differentiated,
            fixed: v.fixed == Some(true),
            has_start: v.start.is_some(),
            public: !v.protected,
            shallow: -(v.name.matches('.').count() as i64),
            early: -(i as i64),
        }
    }
}

/// Which variables appear under `der` in some equation.
fn differentiated_variables(m: &FlatModel) -> Vec<bool> {
    let mut out = vec![false; m.variables.len()];
    for eq in &m.equations {
        if let Equation::Equal { lhs, rhs, .. } = eq {
            for e in [lhs, rhs] {
                e.visit_vars(&mut |x, d| {
                    if d {
                        out[x] = true;
                    }
                });
            }
        }
    }
    out
}

/// Union-find where each node stores `node = sign * parent`.
struct SignedUnionFind {
    parent: Vec<usize>,
    sign: Vec<f64>,
}

impl SignedUnionFind {
    fn new(n: usize) -> Self {
        SignedUnionFind {
            parent: (0..n).collect(),
            sign: vec![1.0; n],
        }
    }

    /// Root of `v` and the factor s with `v = s * root`.
    fn find(&mut self, v: usize) -> (usize, f64) {
        let mut path = Vec::new();
        let mut cur = v;
        while self.parent[cur] != cur {
            path.push(cur);
            cur = self.parent[cur];
        }
        let root = cur;
        // Compress: walk back from the node nearest the root.
        for &node in path.iter().rev() {
            let p = self.parent[node];
            if p != root {
                self.sign[node] *= self.sign[p];
            }
            self.parent[node] = root;
        }
        (root, if v == root { 1.0 } else { self.sign[v] })
    }

    /// Record `a = f * b`. Returns false (and changes nothing) if it would close a cycle
    /// or join two sets that both have known values.
    fn union(
        &mut self,
        a: usize,
        b: usize,
        f: f64,
        prio: &[Priority],
        known: &mut [Option<Expr>],
    ) -> bool {
        let (ra, sa) = self.find(a);
        let (rb, sb) = self.find(b);
        if ra == rb {
            return false;
        }
        if known[ra].is_some() && known[rb].is_some() {
            return false;
        }
        // a = sa*ra, b = sb*rb, a = f*b  =>  ra = (f*sb/sa) * rb
        let k = f * sb / sa;
        if prio[ra] >= prio[rb] {
            // rb = ra / k
            self.parent[rb] = ra;
            self.sign[rb] = 1.0 / k;
            if let Some(e) = known[rb].take() {
                known[ra] = Some(scale(k, e));
            }
        } else {
            self.parent[ra] = rb;
            self.sign[ra] = k;
            if let Some(e) = known[ra].take() {
                known[rb] = Some(scale(1.0 / k, e));
            }
        }
        true
    }
}

/// The origin context of the initial equation that keeps an eliminated alias's fixed
/// start, followed by the alias's name (so messages can show it as a fixed start).
pub const FIXED_START_OF: &str = "fixed start of ";

/// A representative without a start value takes one from an alias that has it. Returns
/// which variables gave theirs.
fn inherit_starts(
    vars: &mut [Variable],
    uf: &SignedUnionFind,
    known: &[Option<Expr>],
) -> Vec<bool> {
    let mut gave = vec![false; vars.len()];
    let mut giver: Vec<Option<usize>> = vec![None; vars.len()];
    for v in 0..vars.len() {
        let root = uf.parent[v];
        if root == v || known[root].is_some() {
            continue;
        }
        let s = uf.sign[v];
        let better = vars[v].fixed == Some(true) && vars[root].fixed != Some(true);
        if (vars[root].start.is_none() || better) && vars[v].start.is_some() {
            let start = vars[v].start.clone().map(|e| scale(1.0 / s, e));
            vars[root].start = start;
            if vars[v].fixed.is_some() {
                vars[root].fixed = vars[v].fixed;
                // The representative now points at the alias's modifiers.
                vars[root].spans.fixed = vars[v].spans.fixed;
            }
            vars[root].spans.start = vars[v].spans.start;
            // An earlier alias's fixed start it replaces is no longer carried.
            if let Some(old) = giver[root].replace(v) {
                gave[old] = false;
            }
            gave[v] = vars[v].fixed == Some(true);
        }
    }
    gave
}

/// Replace eliminated variables everywhere in the model.
fn substitute_model(m: &mut FlatModel, subst: &[Option<Expr>]) {
    let sub = |e: &mut Expr| substitute(e, subst);
    for eq in m.equations.iter_mut().chain(m.initial_equations.iter_mut()) {
        match eq {
            Equation::Equal { lhs, rhs, .. } => {
                sub(lhs);
                sub(rhs);
            }
            Equation::Assert {
                condition, message, ..
            } => {
                sub(condition);
                sub(message);
            }
            Equation::When { branches, .. } => {
                for (c, acts) in branches {
                    sub(c);
                    for a in acts {
                        match a {
                            WhenAction::Assign { value, .. } | WhenAction::Reinit { value, .. } => {
                                sub(value)
                            }
                            WhenAction::Assert {
                                condition, message, ..
                            } => {
                                sub(condition);
                                sub(message);
                            }
                            WhenAction::Terminate { message, .. } => sub(message),
                        }
                    }
                }
            }
        }
    }
    for a in m
        .algorithms
        .iter_mut()
        .chain(m.initial_algorithms.iter_mut())
    {
        for s in &mut a.statements {
            substitute_statement(s, subst);
        }
    }
}

fn substitute_statement(s: &mut crate::flat::Statement, subst: &[Option<Expr>]) {
    use crate::flat::Statement as S;
    match s {
        S::Assign { value, .. } | S::Reinit { value, .. } => substitute(value, subst),
        S::If {
            branches,
            otherwise,
        } => {
            for (c, b) in branches {
                substitute(c, subst);
                b.iter_mut().for_each(|x| substitute_statement(x, subst));
            }
            otherwise
                .iter_mut()
                .for_each(|x| substitute_statement(x, subst));
        }
        S::While { condition, body } => {
            substitute(condition, subst);
            body.iter_mut().for_each(|x| substitute_statement(x, subst));
        }
        S::When { branches } => {
            for (c, b) in branches {
                substitute(c, subst);
                b.iter_mut().for_each(|x| substitute_statement(x, subst));
            }
        }
        S::Assert {
            condition, message, ..
        } => {
            substitute(condition, subst);
            substitute(message, subst);
        }
        S::Terminate { message, .. } => substitute(message, subst),
        S::Break | S::Return => {}
    }
}

/// Replace variables by their definitions (der(a) with a = s*b becomes s*der(b)).
pub fn substitute(e: &mut Expr, subst: &[Option<Expr>]) {
    match e {
        Expr::Var(v) => {
            if let Some(Some(d)) = subst.get(*v) {
                *e = d.clone();
            }
        }
        Expr::Builtin(crate::flat::Builtin::Der, args) if args.len() == 1 => {
            if let Expr::Var(v) = &args[0] {
                if let Some(Some(d)) = subst.get(*v) {
                    *e = der_of(d.clone());
                    return;
                }
            }
            args.iter_mut().for_each(|a| substitute(a, subst));
        }
        Expr::Unary(_, a) => substitute(a, subst),
        Expr::Binary(_, a, b) => {
            substitute(a, subst);
            substitute(b, subst);
        }
        Expr::If(br, o) => {
            for (c, x) in br {
                substitute(c, subst);
                substitute(x, subst);
            }
            substitute(o, subst);
        }
        Expr::Builtin(_, args) | Expr::Call { args, .. } => {
            args.iter_mut().for_each(|a| substitute(a, subst))
        }
        _ => {}
    }
}

/// der of a definition `s * b` or `known`: `s * der(b)` or 0.
fn der_of(d: Expr) -> Expr {
    match d {
        Expr::Var(b) => Expr::der(Expr::Var(b)),
        Expr::Unary(UnOp::Neg, a) => Expr::negate(der_of(*a)),
        Expr::Binary(BinOp::Mul, s, a) if matches!(*s, Expr::Real(_)) => {
            Expr::binary(BinOp::Mul, *s, der_of(*a))
        }
        // A parameter expression: constant in time.
        _ => Expr::Real(0.0),
    }
}

#[cfg(test)]
#[allow(clippy::field_reassign_with_default)]
mod tests {
    use super::*;
    use crate::diagnostics::Span;
    use crate::flat::{Origin, ScalarType};

    fn var(name: &str) -> Variable {
        Variable::new(name.into(), ScalarType::Real, Span::default())
    }

    fn eq(l: Expr, r: Expr) -> Equation {
        Equation::Equal {
            lhs: l,
            rhs: r,
            origin: Origin::default(),
        }
    }

    #[test]
    fn chains_of_aliases_collapse_to_one_variable_with_signs() {
        // a = b, c = -b, a + d = 0, der(a) = -a  =>  b, c, d eliminated in favour of a.
        let mut m = FlatModel::default();
        m.variables = vec![var("a"), var("x.b"), var("x.c"), var("x.d")];
        let v = Expr::Var;
        m.equations = vec![
            eq(v(0), v(1)),
            eq(v(2), Expr::negate(v(1))),
            eq(Expr::binary(BinOp::Add, v(0), v(3)), Expr::Integer(0)),
            eq(Expr::der(v(0)), Expr::negate(v(0))),
        ];
        let r = eliminate_aliases(&m);
        assert_eq!(r.model.equations.len(), 1);
        let defs: Vec<(VarId, String)> =
            r.eliminated.iter().map(|(v, e)| (*v, m.show(e))).collect();
        assert_eq!(
            defs,
            vec![
                (1, "a".to_string()),
                (2, "-a".to_string()),
                (3, "-a".to_string())
            ]
        );
    }

    #[test]
    fn alias_to_parameter_makes_the_set_known() {
        let mut m = FlatModel::default();
        let mut p = var("p");
        p.variability = Variability::Parameter;
        m.variables = vec![var("a"), var("b"), p];
        let v = Expr::Var;
        m.equations = vec![
            eq(v(0), v(1)),
            eq(v(1), Expr::binary(BinOp::Mul, Expr::Integer(2), v(2))),
        ];
        let r = eliminate_aliases(&m);
        assert!(r.model.equations.is_empty());
        let defs: Vec<String> = r.eliminated.iter().map(|(_, e)| m.show(e)).collect();
        assert_eq!(defs, vec!["2 * p".to_string(), "2 * p".to_string()]);
    }

    #[test]
    fn inconsistent_cycles_are_kept_as_equations() {
        // a = b and a = -b force a = b = 0: the second is not an alias any more.
        let mut m = FlatModel::default();
        m.variables = vec![var("a"), var("b")];
        let v = Expr::Var;
        m.equations = vec![eq(v(0), v(1)), eq(v(0), Expr::negate(v(1)))];
        let r = eliminate_aliases(&m);
        assert_eq!(r.model.equations.len(), 1);
        assert_eq!(r.eliminated.len(), 1);
    }
}
