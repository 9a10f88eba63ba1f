//! Structural analysis: from the flat model to the equations the solver integrates.
//!
//! Steps: alias elimination ([`alias`]); splitting the continuous part (Real unknowns
//! and their equations) from the discrete part (variables changed only at events);
//! Pantelides' index reduction ([`pantelides`]); BLT ordering ([`blt`]). The symbolic
//! work (differentiating equations, choosing dummy derivatives) happens in `solve`,
//! which owns the expression graph; this module is structure only.

pub mod alias;
pub mod blt;
pub mod dummy;
pub mod pantelides;

use crate::diagnostics::{Code, Diagnostic};
use crate::flat::{Equation, Expr, FlatModel, ScalarType, VarId, WhenAction};

pub use alias::{eliminate_aliases, Aliased};
pub use pantelides::{pantelides, PantelidesError, Structure};

/// Most differentiations of one equation oleo performs (index up to this + 1).
pub const MAX_DIFFERENTIATIONS: u32 = 6;

/// The continuous/discrete split of an alias-free model.
#[derive(Debug, Clone)]
pub struct Split {
    /// Continuous unknowns: Real variables not assigned at events.
    pub unknowns: Vec<VarId>,
    /// Position of each model variable in `unknowns`.
    pub unknown_index: Vec<Option<usize>>,
    /// Indices (into the model's equations) of the continuous equations.
    pub equations: Vec<usize>,
    /// Discrete unknowns: assigned in `when`, or Integer/Boolean variables.
    pub discrete: Vec<VarId>,
    /// Equations (indices) that define discrete variables outside `when` (`b = x > 0`),
    /// with the variable each defines.
    pub discrete_equations: Vec<(usize, VarId)>,
}

/// Per variable, whether a `when` or an algorithm assigns it: such variables change at
/// events only.
pub fn assigned_at_events(m: &FlatModel) -> Vec<bool> {
    let mut at_events = vec![false; m.variables.len()];
    for eq in &m.equations {
        if let Equation::When { branches, .. } = eq {
            for (_, acts) in branches {
                for a in acts {
                    if let WhenAction::Assign { var, .. } = a {
                        at_events[*var] = true;
                    }
                }
            }
        }
    }
    for a in &m.algorithms {
        for v in &a.outputs {
            at_events[*v] = true;
        }
    }
    at_events
}

/// Split the model into its continuous and discrete parts. `eliminated[v]` marks
/// variables alias elimination removed (they are neither unknowns nor known).
pub fn split(m: &FlatModel, eliminated: &[bool]) -> Result<Split, Vec<Diagnostic>> {
    let n = m.variables.len();
    let at_events = assigned_at_events(m);
    let mut discrete = Vec::new();
    let mut unknowns = Vec::new();
    let mut unknown_index = vec![None; n];
    for (i, v) in m.variables.iter().enumerate() {
        if !v.is_unknown() || eliminated.get(i).copied().unwrap_or(false) {
            continue;
        }
        if at_events[i]
            || v.ty != ScalarType::Real
            || v.variability == crate::flat::Variability::Discrete
        {
            discrete.push(i);
        } else {
            unknown_index[i] = Some(unknowns.len());
            unknowns.push(i);
        }
    }
    let mut equations = Vec::new();
    let mut discrete_equations = Vec::new();
    let mut errors = Vec::new();
    for (k, eq) in m.equations.iter().enumerate() {
        let Equation::Equal { lhs, rhs, origin } = eq else {
            continue;
        };
        // An Integer or Boolean unknown alone on one side is defined by the equation even
        // when the other side reads continuous unknowns (`b = x > 0.5`): it changes only at
        // events, and the equation cannot determine a Real unknown.
        if let Some(v) = defined_variable(lhs, rhs, m, &discrete) {
            if m.variables[v].ty != ScalarType::Real {
                discrete_equations.push((k, v));
                continue;
            }
        }
        // An equation with no continuous unknown defines a discrete variable.
        let mut has_continuous = false;
        for e in [lhs, rhs] {
            e.visit_vars(&mut |v, _| has_continuous |= unknown_index[v].is_some());
        }
        if has_continuous {
            equations.push(k);
            continue;
        }
        match defined_variable(lhs, rhs, m, &discrete) {
            Some(v) => discrete_equations.push((k, v)),
            None => errors.push(
                Diagnostic::new(Code::Unsupported, format!("not supported yet: this equation has no continuous unknown and is not of the form `v = expression` for a discrete variable: {}", m.equation_text(eq, "").trim()))
                    .at(origin.span)
                    .with_help("write it as `b = <expression>` with the discrete variable alone on one side"),
            ),
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    Ok(Split {
        unknowns,
        unknown_index,
        equations,
        discrete,
        discrete_equations,
    })
}

/// `v = e` or `e = v` with v a discrete unknown not occurring in e (other than as
/// `pre(v)`, its value before the event: `mode = if ... pre(mode) ...` defines `mode`).
fn defined_variable(lhs: &Expr, rhs: &Expr, _m: &FlatModel, discrete: &[VarId]) -> Option<VarId> {
    for (a, b) in [(lhs, rhs), (rhs, lhs)] {
        if let Expr::Var(v) = a {
            if discrete.contains(v) && !occurs_outside_pre(b, *v) {
                return Some(*v);
            }
        }
    }
    None
}

/// Does `v` occur in `e` other than inside `pre(...)`?
fn occurs_outside_pre(e: &Expr, v: VarId) -> bool {
    match e {
        Expr::Var(x) => *x == v,
        Expr::Builtin(crate::flat::Builtin::Pre, _) => false,
        Expr::Unary(_, a) => occurs_outside_pre(a, v),
        Expr::Binary(_, a, b) => occurs_outside_pre(a, v) || occurs_outside_pre(b, v),
        Expr::If(branches, other) => {
            branches
                .iter()
                .any(|(c, x)| occurs_outside_pre(c, v) || occurs_outside_pre(x, v))
                || occurs_outside_pre(other, v)
        }
        Expr::Builtin(_, args) | Expr::Call { args, .. } => {
            args.iter().any(|a| occurs_outside_pre(a, v))
        }
        _ => false,
    }
}

/// Structural incidence of the continuous equations: per equation, (unknown position,
/// derivative order) pairs.
pub fn incidence(m: &FlatModel, s: &Split) -> Vec<Vec<(usize, u32)>> {
    s.equations
        .iter()
        .map(|&k| {
            let mut out: Vec<(usize, u32)> = Vec::new();
            if let Equation::Equal { lhs, rhs, .. } = &m.equations[k] {
                for e in [lhs, rhs] {
                    e.visit_vars(&mut |v, d| {
                        if let Some(i) = s.unknown_index[v] {
                            let p = (i, u32::from(d));
                            if !out.contains(&p) {
                                out.push(p);
                            }
                        }
                    });
                }
            }
            out
        })
        .collect()
}

/// Run Pantelides on the continuous part; a structurally singular system becomes a
/// diagnostic naming its equations.
pub fn reduce_index(
    m: &FlatModel,
    s: &Split,
) -> Result<(Structure, Vec<Option<usize>>), Vec<Diagnostic>> {
    let inc = incidence(m, s);
    let mut st = Structure::new(s.unknowns.len(), &inc);
    match pantelides(&mut st, MAX_DIFFERENTIATIONS) {
        Ok(assign) => Ok((st, assign)),
        Err(PantelidesError::Singular { mut equations }) => {
            // Name the user's latest equation first, a library one only if nothing else.
            let blame = crate::flatten::blame::Blame::new(m);
            equations.sort_by_key(|e| {
                std::cmp::Reverse(blame.equation_key(m.equations[s.equations[*e]].origin(), *e))
            });
            let mut d = Diagnostic::new(
                Code::Singular,
                format!("the model is structurally singular: {} equation(s) cannot all be satisfied by its unknowns, even after differentiating them {MAX_DIFFERENTIATIONS} times", equations.len()),
            );
            if let Some(first) = equations.first() {
                d = d.at(m.equations[s.equations[*first]].origin().span);
            }
            for e in equations.iter().take(12) {
                d = d.note(format!(
                    "involved: {}",
                    m.equation_text(&m.equations[s.equations[*e]], "").trim()
                ));
            }
            Err(vec![d.with_help("check for redundant equations (e.g. two constraints fixing the same variable) or missing ones")])
        }
    }
}
