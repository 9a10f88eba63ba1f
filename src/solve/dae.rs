//! Assembling the index-1 DAE `F(t, y, y') = 0` that IDA integrates.
//!
//! From the flat model: alias elimination, the continuous/discrete split and Pantelides
//! (all in `structure`), then here the symbolic part: every continuous equation becomes a
//! residual node; the equations Pantelides marked are differentiated symbolically; dummy
//! derivatives are chosen with the Jacobian at the start point; and the derivative
//! variables are laid out as IDA's `y` and `y'`:
//!
//! - a variable node whose derivative is integrated (not a dummy) is differential: its
//!   derivative is `y'` of it;
//! - a derivative that is also needed as a variable of its own (because it is
//!   differentiated further, or a dummy) is a separate entry of `y`, tied to the `y'` of
//!   its antiderivative by a link equation `y[k] - y'[k-1] = 0` when it is integrated;
//! - dummy derivatives and all other variables are algebraic.

use std::collections::HashMap;

use crate::ast::BinOp;
use crate::diagnostics::{Code, Diagnostic, Span};
use crate::expr::{Env, EvalError, ExprGraph, JacobianEntry, Leaf, NodeId, Sym, Tape};
use crate::flat::{self, Equation, Expr, FlatModel, StateSelect, VarId, Variability, WhenAction};
use crate::structure::{self, dummy, Aliased, Structure};

/// Where a residual came from (for messages).
#[derive(Debug, Clone, PartialEq)]
pub enum ResidualOrigin {
    /// Equation `equation` of the alias-free model, differentiated `times` times.
    Equation { equation: usize, times: u32 },
    /// `y[var] = der(y[of])`: a derivative that is also a variable.
    Link { var: usize, of: usize },
}

/// One entry of IDA's `y`.
#[derive(Debug, Clone, PartialEq)]
pub struct YEntry {
    /// The model variable and derivative order this entry holds.
    pub var: VarId,
    pub order: u32,
    /// Integrated (its derivative is `y'`), or algebraic.
    pub differential: bool,
    /// The entry's name: `x`, `der(x)`, `der(der(x))`.
    pub name: String,
    /// The variable whose `start` is this entry's start value: `var` itself, or for a
    /// derivative named after a velocity variable (`w = der(phi)`), that variable.
    /// `None` for other derivatives, which start at 0.
    pub start_var: Option<VarId>,
}

/// A `when` clause with its compiled pieces as graph nodes.
#[derive(Debug, Clone)]
pub struct WhenClause {
    /// Per branch: the condition node and its actions.
    pub branches: Vec<(NodeId, Vec<Action>)>,
    /// Per branch: the condition came from `sample(...)` (it fires at its start time).
    pub sampled: Vec<bool>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub enum Action {
    /// Discrete variable gets a value.
    Assign {
        var: VarId,
        value: NodeId,
    },
    /// A state is re-initialised: `y[entry] = value`.
    Reinit {
        entry: usize,
        value: NodeId,
        span: Span,
    },
    Assert {
        condition: NodeId,
        message: Expr,
        span: Span,
    },
    Terminate {
        message: Expr,
    },
}

impl Action {
    /// The expression the action evaluates (none for `terminate`).
    pub fn node(&self) -> Option<NodeId> {
        match self {
            Action::Assign { value, .. } | Action::Reinit { value, .. } => Some(*value),
            Action::Assert { condition, .. } => Some(*condition),
            Action::Terminate { .. } => None,
        }
    }
}

/// An initial condition of the Newton system at the start: an initial equation (or an
/// initial algorithm's assignment), a `fixed = true` start, or a parameter's binding that
/// depends on a `fixed = false` parameter.
#[derive(Debug, Clone)]
pub struct InitialCondition {
    /// Residual node (`lhs - rhs`).
    pub node: NodeId,
    /// The condition as text, for messages.
    pub label: String,
    /// Where the user wrote it: the equation, or the `fixed`/`start` modifier.
    pub span: Span,
    /// For a fixed start: the variable and its start value.
    pub fixed: Option<(VarId, f64)>,
}

/// A hidden counter holding the integer part of a varying argument (see `jumps`): the
/// argument and the two relations whose crossings move it.
#[derive(Debug, Clone)]
pub struct JumpCounter {
    pub var: VarId,
    pub rounding: super::jumps::Rounding,
    pub arg: NodeId,
    /// `arg < low(k)` and `arg > high(k)`.
    pub lower: NodeId,
    pub upper: NodeId,
}

/// Largest level (differentiated equations) whose state selection is watched at run time.
const MAX_WATCHED_LEVEL: usize = 40;

/// A level of the dummy-derivative selection whose Jacobian varies along the solution
/// (a pendulum's `2 x`, `2 y`): watched during a run, which re-selects when the chosen
/// columns become ill-conditioned (dynamic state selection by restart).
#[derive(Debug, Clone)]
pub struct WatchedLevel {
    /// Number of differentiated equations (rows of the level's Jacobian).
    pub rows: usize,
    /// The candidate derivatives (columns), by name for messages.
    pub names: Vec<String>,
    /// The columns chosen as dummies.
    pub chosen: Vec<usize>,
    /// Nonzero entries `(row, column, ∂residual/∂candidate)` as expressions of y.
    pub entries: Vec<(usize, usize, NodeId)>,
}

/// An `assert` outside `when`: checked after every step.
#[derive(Debug, Clone)]
pub struct Check {
    pub condition: NodeId,
    pub message: Expr,
    pub warning: bool,
    pub span: Span,
}

/// The assembled DAE and everything the run needs.
pub struct Dae {
    pub graph: ExprGraph,
    pub model: FlatModel,
    /// The original flat model's variables (for output names and alias definitions).
    pub original: FlatModel,
    pub y: Vec<YEntry>,
    pub residuals: Vec<NodeId>,
    pub origins: Vec<ResidualOrigin>,
    /// Known values during integration (parameters, discrete variables, inputs), by
    /// flat variable of the alias-free model: their `Sym` is `known_base + var`.
    pub known_base: u32,
    /// Base of the symbols of `y` entries: `Sym(y_base + i)` (and `Der` of it for `y'`).
    pub y_base: u32,
    /// Initial conditions (initial equations and algorithms, fixed starts, bindings of
    /// parameters computed at initialisation).
    pub initial: Vec<InitialCondition>,
    /// Discrete variables (and non-Real parameters) given their values at
    /// initialisation, by an initial equation `v = expr` (or `pre(v) = expr`), an initial
    /// algorithm, or a binding computed then: evaluated in order in the event iteration
    /// at the start, after the continuous initial system.
    pub initial_discrete: Vec<(VarId, NodeId)>,
    /// Real parameters without a value before simulation (`fixed = false`, or bound to
    /// one): unknowns of the initial system, constant afterwards (spec §8.6). Their
    /// symbols are known ones.
    pub free_parameters: Vec<VarId>,
    /// Start-value residuals `p - start` for `fixed = false` parameters without a
    /// binding, used if no initial condition determines them (index into
    /// `free_parameters`, node).
    pub parameter_starts: Vec<(usize, NodeId)>,
    /// Start-value residuals `y[i] - start` that may be added for differential entries
    /// that no initial condition fixes, in order of preference.
    pub default_starts: Vec<(usize, NodeId)>,
    pub whens: Vec<WhenClause>,
    pub checks: Vec<Check>,
    /// Discrete variables defined by ordinary equations (`b = x > 0`), in dependency order.
    pub discrete_defs: Vec<(VarId, NodeId)>,
    /// Discrete unknowns of the alias-free model.
    pub discrete: Vec<VarId>,
    /// Node of every variable of the original model, for output (None: parameter or
    /// constant, reported from its value).
    pub outputs: Vec<(String, NodeId)>,
    /// The model variable of each output (an index into `model.variables`).
    pub output_vars: Vec<VarId>,
    /// Counters of `floor`, `integer`, ... of varying arguments (events at their jumps).
    pub jumps: Vec<JumpCounter>,
    /// Start values of the `y` entries.
    pub y_start: Vec<f64>,
    /// Values of known symbols at the start (parameters, discrete starts, inputs).
    pub known_start: Vec<f64>,
    /// How many times each original equation was differentiated (for reports).
    pub index: u32,
    /// Jacobians already built and compiled, by rows and columns: a sweep linearises
    /// the same DAE at many points and needs each once.
    pub jacobians: HashMap<(Vec<NodeId>, Vec<Leaf>), CompiledJacobian>,
    /// Algebraic unknowns solved symbolically and removed from `y` (see `eliminate`), in
    /// solving order: the value's node and the equation it was solved from. Checked for
    /// non-finite values so a failure still names that equation.
    pub definitions: Vec<(NodeId, ResidualOrigin)>,
    /// The state selection's levels watched during a run (see [`WatchedLevel`]).
    pub selection_levels: Vec<WatchedLevel>,
}

impl Dae {
    /// The sparse symbolic Jacobian d rows / d wrt, compiled (cached).
    pub fn jacobian(
        &mut self,
        rows: &[NodeId],
        wrt: &[Leaf],
    ) -> Result<&CompiledJacobian, crate::expr::ExprError> {
        use std::collections::hash_map::Entry;
        let slot = match self.jacobians.entry((rows.to_vec(), wrt.to_vec())) {
            Entry::Occupied(e) => return Ok(e.into_mut()),
            Entry::Vacant(v) => v,
        };
        let entries = self.graph.jacobian(rows, wrt)?;
        let nodes: Vec<NodeId> = entries.iter().map(|e| e.node).collect();
        let leaves = self.graph.leaves(&nodes);
        let tape = Tape::compile(&self.graph, &nodes, &leaves)?;
        Ok(slot.insert(CompiledJacobian {
            entries,
            tape,
            leaves,
        }))
    }
}

/// A Jacobian built once and compiled to a tape over the leaves it reads, to evaluate at
/// many points (the graph evaluator hashes every node on every call).
#[derive(Debug, Clone)]
pub struct CompiledJacobian {
    pub entries: Vec<JacobianEntry>,
    tape: Tape,
    leaves: Vec<Leaf>,
}

impl CompiledJacobian {
    /// The entries' values at `env` (the same values, bit for bit, as evaluating each
    /// entry's node in the graph).
    pub fn eval(&self, env: &Env<'_>) -> Result<Vec<f64>, EvalError> {
        let inputs = self
            .leaves
            .iter()
            .map(|&l| env.leaf(l).ok_or(EvalError::Unbound { leaf: l }))
            .collect::<Result<Vec<f64>, EvalError>>()?;
        let mut values = vec![0.0; self.entries.len()];
        self.tape.eval_with(
            &inputs,
            env.time,
            &env.options,
            &mut values,
            &mut Vec::new(),
        )?;
        Ok(values)
    }
}

/// Symbol layout while building: structure nodes first, then known variables.
struct Layout {
    n_nodes: u32,
}

impl Layout {
    fn node(&self, j: usize) -> Sym {
        Sym(j as u32)
    }
    fn known(&self, v: VarId) -> Sym {
        Sym(self.n_nodes + v as u32)
    }
}

fn err(code: Code, msg: impl Into<String>, span: Span) -> Vec<Diagnostic> {
    vec![Diagnostic::new(code, msg).at(span)]
}

fn expr_err(e: crate::expr::ExprError, span: Span) -> Vec<Diagnostic> {
    let code = match e {
        crate::expr::ExprError::Unsupported { .. } => Code::Unsupported,
        _ => Code::InvalidUse,
    };
    let msg = match code {
        Code::Unsupported => format!("not supported yet: {e}"),
        _ => e.to_string(),
    };
    err(code, msg, span)
}

/// Name of the hidden state a model without continuous unknowns is given (not a valid
/// Modelica name, so never a clash; left out of results and state lists).
pub const CLOCK: &str = "$clock";

/// The model with a hidden state `der($clock) = 0`, `$clock(start = 0, fixed = true)`:
/// IDA then steps a model of only discrete and explicit algebraic variables through its
/// output instants and events, and the event machinery (zero crossings, `sample`) works
/// unchanged. The state is constant, so it adds no error and no steps of its own.
fn with_clock(flat: &FlatModel) -> FlatModel {
    let mut m = flat.clone();
    let id = m.variables.len();
    let mut v = flat::Variable::new(CLOCK.to_string(), flat::ScalarType::Real, Span::default());
    v.start = Some(Expr::Real(0.0));
    v.fixed = Some(true);
    v.protected = true;
    m.variables.push(v);
    m.equations.push(Equation::Equal {
        lhs: Expr::der(Expr::Var(id)),
        rhs: Expr::Real(0.0),
        origin: flat::Origin {
            span: Span::default(),
            context: "no continuous unknowns".into(),
        },
    });
    m
}

impl Dae {
    /// Build the DAE of a flat model. A model without continuous unknowns (only
    /// discrete variables, or algebraic ones solved explicitly) gets a hidden constant
    /// state, [`CLOCK`], so that IDA has a system to step.
    pub fn build(flat: &FlatModel) -> Result<Dae, Vec<Diagnostic>> {
        Dae::build_selecting_at(flat, None)
    }

    /// As [`Dae::build`], with the dummy derivatives chosen at the point `at` (a value per
    /// variable of the model, as [`Dae::model`] numbers them) instead of the start values:
    /// a run whose state selection degrades is rebuilt with this at its current point.
    pub fn build_selecting_at(
        flat: &FlatModel,
        at: Option<&[f64]>,
    ) -> Result<Dae, Vec<Diagnostic>> {
        let dae = Dae::build_model(flat, at)?;
        if !dae.y.is_empty() {
            return Ok(dae);
        }
        Dae::build_model(&with_clock(flat), None)
    }

    /// Is `y[i]` hidden (the [`CLOCK`] of a model without states)?
    pub fn is_hidden(&self, i: usize) -> bool {
        self.y.get(i).is_some_and(|e| e.name.starts_with('$'))
    }

    /// The states users see: differential entries that are not hidden.
    pub fn visible_states(&self) -> Vec<usize> {
        (0..self.y.len())
            .filter(|&i| self.y[i].differential && !self.is_hidden(i))
            .collect()
    }

    fn build_model(flat: &FlatModel, at: Option<&[f64]>) -> Result<Dae, Vec<Diagnostic>> {
        let start = std::time::Instant::now();
        let converted = super::initial_algorithm::as_equations(flat)?;
        let (expanded, sampled) = super::sample::expand_samples(converted.as_ref().unwrap_or(flat));
        let expanded = super::inline::inline_functions(&expanded);
        let with_initial = super::initial_algorithm::as_initial_equations(&expanded)?;
        let (expanded, jump_args) =
            super::jumps::expand_jumps(with_initial.as_ref().unwrap_or(&expanded));
        let flat = &expanded;
        let Aliased {
            model: m,
            eliminated,
        } = structure::eliminate_aliases(flat);
        let start = crate::timing::record("alias", start);
        let mut is_eliminated = vec![false; m.variables.len()];
        for (v, _) in &eliminated {
            is_eliminated[*v] = true;
        }
        let split = structure::split(&m, &is_eliminated)?;
        let (st, _assign) = structure::reduce_index(&m, &split)?;
        let start = crate::timing::record("index", start);
        let lay = Layout {
            n_nodes: st.vars.len() as u32,
        };
        let mut g = ExprGraph::new();
        let n_vars = m.variables.len();

        // Values of parameters and starts (for the dummy selection and initial guesses).
        let values = start_values(&m);
        let mut var_node = |g: &mut ExprGraph, v: VarId| -> NodeId {
            if let Some(u) = split.unknown_index[v] {
                return g.sym(lay.node(u));
            }
            match (&m.variables[v].variability, &m.variables[v].value) {
                (Variability::Constant, Some(val)) => g.constant(val.as_f64().unwrap_or(0.0)),
                _ => g.sym(lay.known(v)),
            }
        };
        let build = |g: &mut ExprGraph,
                     e: &Expr,
                     span: Span,
                     var_node: &mut dyn FnMut(&mut ExprGraph, VarId) -> NodeId|
         -> Result<NodeId, Vec<Diagnostic>> {
            let mut cache: HashMap<VarId, NodeId> = HashMap::new();
            // from_flat borrows the graph mutably, so variable nodes are made first.
            let mut vars = Vec::new();
            e.visit_vars(&mut |v, _| vars.push(v));
            for v in vars {
                if let std::collections::hash_map::Entry::Vacant(slot) = cache.entry(v) {
                    slot.insert(var_node(g, v));
                }
            }
            let fallback = g.zero();
            let n = g
                .from_flat(e, &mut |v| cache.get(&v).copied().unwrap_or(fallback))
                .map_err(|x| expr_err(x, span))?;
            Ok(n)
        };

        // Residuals of the original continuous equations.
        let n_orig = split.equations.len();
        let mut residual: Vec<NodeId> = Vec::with_capacity(st.eqs.len());
        for &k in &split.equations {
            let Equation::Equal { lhs, rhs, origin } = &m.equations[k] else {
                continue;
            };
            let l = build(&mut g, lhs, origin.span, &mut var_node)?;
            let r = build(&mut g, rhs, origin.span, &mut var_node)?;
            let res = g.sub(l, r);
            let res = der_leaves_to_nodes(&mut g, res, &st, &lay)
                .map_err(|x| expr_err(x, origin.span))?;
            residual.push(res);
        }
        // Differentiated equations, in the order Pantelides created them.
        let mut predecessor = vec![None; st.eqs.len()];
        for (e, d) in st.eq_der.iter().enumerate() {
            if let Some(d) = d {
                predecessor[*d] = Some(e);
            }
        }
        for (e, pred) in predecessor.iter().enumerate().skip(n_orig) {
            let Some(p) = *pred else {
                return Err(err(
                    Code::Singular,
                    "internal: differentiated equation without its origin",
                    Span::default(),
                ));
            };
            let span = m.equations[split.equations[st.eq_origin[e].0]]
                .origin()
                .span;
            // time_derivative needs nodes for the derivative symbols: build them first.
            let mut der_nodes: HashMap<u32, NodeId> = HashMap::new();
            for leaf in g.support(residual[p]) {
                if let Leaf::Sym(s) = leaf {
                    let j = s.0 as usize;
                    if j < st.vars.len() {
                        if let Some(dj) = st.der_of[j] {
                            der_nodes.insert(s.0, g.sym(lay.node(dj)));
                        }
                    }
                }
            }
            let d = g
                .time_derivative(residual[p], &mut |s: Sym| der_nodes.get(&s.0).copied())
                .map_err(|x| expr_err(x, span))?;
            residual.push(d);
        }

        let start = crate::timing::record("residuals", start);
        // Dummy derivatives, with the Jacobian at the start point.
        let node_start: Vec<f64> = st
            .vars
            .iter()
            .map(|&(u, k)| {
                let v = split.unknowns[u];
                match (k, at) {
                    (0, Some(at)) => at.get(v).copied().unwrap_or(values[v]),
                    (0, None) => values[v],
                    _ => 0.0,
                }
            })
            .collect();
        let mut syms = node_start.clone();
        syms.extend(values.iter().copied());
        let env = crate::expr::Env::new(&syms, 0.0);
        let mut jac_cache: HashMap<(usize, usize), f64> = HashMap::new();
        let mut jac = |e: usize, v: usize| -> f64 {
            *jac_cache
                .entry((e, v))
                .or_insert_with(|| match g.diff(residual[e], lay.node(v)) {
                    Ok(dn) => g.eval(dn, &env).unwrap_or(0.0),
                    Err(_) => 0.0,
                })
        };
        let preference = |u: usize| -> i32 {
            let var = &m.variables[split.unknowns[u]];
            let ss = match var.state_select {
                StateSelect::Never => -2,
                StateSelect::Avoid => -1,
                StateSelect::Default => 0,
                StateSelect::Prefer => 1,
                StateSelect::Always => 2,
            };
            // A fixed start favours a state at the start; later (a re-selection during
            // the run) only stateSelect and the Jacobian count.
            4 * ss + 2 * i32::from(var.fixed == Some(true) && at.is_none())
        };
        // At the start, the cheap ordered choice; re-selecting during a run, the
        // best-conditioned one at that point.
        let pivoting = if at.is_some() {
            dummy::Pivoting::Complete
        } else {
            dummy::Pivoting::Ordered
        };
        let selection = dummy::select_dummies_with(&st, &mut jac, &preference, pivoting).map_err(|e| {
            let eqs: Vec<String> = e.equations.iter().map(|x| m.equation_text(&m.equations[split.equations[st.eq_origin[*x].0]], "").trim().to_string()).collect();
            let mut d = Diagnostic::new(Code::Singular, "no set of states makes the differentiated constraints solvable at the start values (singular Jacobian in the dummy-derivative selection)");
            for t in eqs {
                d = d.note(format!("involved: {t}"));
            }
            vec![d.with_help("check the start values: a constraint that is singular at the start point (e.g. a pendulum started exactly horizontal with y fixed) needs different start values")]
        })?;
        let start = crate::timing::record("dummy", start);

        // Layout of y.
        let velocity_names = velocity_names(&m, &split.unknowns);
        let mut y_of_node: Vec<Option<usize>> = vec![None; st.vars.len()];
        let mut y = Vec::new();
        let mut antideriv = vec![None; st.vars.len()];
        for (j, d) in st.der_of.iter().enumerate() {
            if let Some(d) = d {
                antideriv[*d] = Some(j);
            }
        }
        for (j, &(u, k)) in st.vars.iter().enumerate() {
            let integrated_highest = k >= 1 && !selection.dummy[j] && st.der_of[j].is_none();
            if integrated_highest {
                continue;
            }
            let var = split.unknowns[u];
            let differential = st.der_of[j].is_some_and(|d| !selection.dummy[d]);
            let (name, start_var) = match (k, velocity_names.get(&var)) {
                (0, _) => (m.variables[var].name.clone(), Some(var)),
                (1, Some(&v)) => (m.variables[v].name.clone(), Some(v)),
                _ => (derivative_name(&m.variables[var].name, k), None),
            };
            y_of_node[j] = Some(y.len());
            y.push(YEntry {
                var,
                order: k,
                differential,
                name,
                start_var,
            });
        }
        let y_base = lay.n_nodes + n_vars as u32;
        // Map structure nodes to y / y' leaves.
        let mut node_value: Vec<NodeId> = Vec::with_capacity(st.vars.len());
        for j in 0..st.vars.len() {
            let n = match y_of_node[j] {
                Some(i) => g.sym(Sym(y_base + i as u32)),
                None => {
                    let a = antideriv[j].and_then(|a| y_of_node[a]);
                    match a {
                        Some(i) => g.der(Sym(y_base + i as u32)),
                        None => {
                            return Err(err(
                                Code::Singular,
                                "internal: derivative without a state",
                                Span::default(),
                            ))
                        }
                    }
                }
            };
            node_value.push(n);
        }
        // `pre(x)` of a continuous variable is `pre` of its y entry.
        let pre_value: Vec<Option<NodeId>> = (0..st.vars.len())
            .map(|j| y_of_node[j].map(|i| g.pre(Sym(y_base + i as u32))))
            .collect();
        let to_y = |g: &mut ExprGraph, e: NodeId| -> NodeId {
            g.substitute(e, &mut |leaf| match leaf {
                Leaf::Sym(s) if (s.0 as usize) < st.vars.len() => Some(node_value[s.0 as usize]),
                Leaf::Pre(s) if (s.0 as usize) < st.vars.len() => pre_value[s.0 as usize],
                _ => None,
            })
        };
        let mut residuals = Vec::new();
        let mut origins = Vec::new();
        for (e, r) in residual.iter().enumerate() {
            residuals.push(to_y(&mut g, *r));
            origins.push(ResidualOrigin::Equation {
                equation: split.equations[st.eq_origin[e].0],
                times: st.eq_origin[e].1,
            });
        }
        for (j, &(_, k)) in st.vars.iter().enumerate() {
            if k == 0 {
                continue;
            }
            let (Some(i), Some(a)) = (y_of_node[j], antideriv[j].and_then(|a| y_of_node[a])) else {
                continue;
            };
            if selection.dummy[j] {
                continue;
            }
            let yi = g.sym(Sym(y_base + i as u32));
            let da = g.der(Sym(y_base + a as u32));
            residuals.push(g.sub(yi, da));
            origins.push(ResidualOrigin::Link { var: i, of: a });
        }
        if residuals.len() != y.len() {
            return Err(err(
                Code::Singular,
                format!(
                    "internal: {} residuals for {} unknowns after index reduction",
                    residuals.len(),
                    y.len()
                ),
                Span::default(),
            ));
        }

        // The levels whose choice depends on the point (some Jacobian entry is not
        // constant), watched during a run; entries as expressions of y.
        let mut selection_levels = Vec::new();
        for level in &selection.levels {
            if level.candidates.len() <= level.equations.len()
                || level.equations.len() > MAX_WATCHED_LEVEL
            {
                continue;
            }
            let mut entries = Vec::new();
            let mut varying = false;
            for (r, &e) in level.equations.iter().enumerate() {
                for (c, &v) in level.candidates.iter().enumerate() {
                    if !st.eqs[e].contains(&v) {
                        continue;
                    }
                    let Ok(d) = g.diff(residual[e], lay.node(v)) else {
                        continue;
                    };
                    // Varying: it depends on an unknown (a node symbol) or on time.
                    varying |= g.uses_time(d)
                        || g.support(d).iter().any(|l| match l {
                            Leaf::Sym(x) => (x.0 as usize) < st.vars.len(),
                            _ => true,
                        });
                    entries.push((r, c, to_y(&mut g, d)));
                }
            }
            if !varying {
                continue;
            }
            let chosen = level
                .chosen
                .iter()
                .filter_map(|v| level.candidates.iter().position(|c| c == v))
                .collect();
            let names = level
                .candidates
                .iter()
                .map(|&v| {
                    let (u, k) = st.vars[v];
                    derivative_name(&m.variables[split.unknowns[u]].name, k)
                })
                .collect();
            selection_levels.push(WatchedLevel {
                rows: level.equations.len(),
                names,
                chosen,
                entries,
            });
        }

        // Map a flat expression of the alias-free model onto y leaves.
        let mut flat_to_y =
            |g: &mut ExprGraph, e: &Expr, span: Span| -> Result<NodeId, Vec<Diagnostic>> {
                let n = build(g, e, span, &mut var_node)?;
                let n = der_leaves_to_nodes(g, n, &st, &lay).map_err(|x| expr_err(x, span))?;
                Ok(to_y(g, n))
            };

        // Initial conditions: initial equations, then fixed start values.
        let mut is_discrete = vec![false; n_vars];
        for &v in &split.discrete {
            is_discrete[v] = true;
        }
        let mut initial = Vec::new();
        let mut initial_discrete = Vec::new();
        for eq in &m.initial_equations {
            match eq {
                Equation::Equal { lhs, rhs, origin } => {
                    if let Some((v, value)) = discrete_definition(lhs, rhs, &is_discrete) {
                        initial_discrete.push((v, flat_to_y(&mut g, &value, origin.span)?));
                        continue;
                    }
                    let l = flat_to_y(&mut g, lhs, origin.span)?;
                    let r = flat_to_y(&mut g, rhs, origin.span)?;
                    // The fixed start of an eliminated alias (see `structure::alias`).
                    let label = match origin
                        .context
                        .strip_prefix(structure::alias::FIXED_START_OF)
                    {
                        Some(name) => format!("{name} = {} (fixed start)", m.show(rhs)),
                        None => m.equation_text(eq, "").trim().to_string(),
                    };
                    initial.push(InitialCondition {
                        node: g.sub(l, r),
                        label,
                        span: origin.span,
                        fixed: None,
                    });
                }
                Equation::Assert { .. } => {}
                Equation::When { origin, .. } => {
                    return Err(err(
                        Code::InvalidUse,
                        "`when` is not allowed in initial equations",
                        origin.span,
                    ))
                }
            }
        }
        for (i, e) in y.iter().enumerate() {
            let var = &m.variables[e.var];
            if e.order == 0 && var.fixed == Some(true) {
                let ys = g.sym(Sym(y_base + i as u32));
                let s = g.constant(values[e.var]);
                initial.push(InitialCondition {
                    node: g.sub(ys, s),
                    label: format!(
                        "{} = {} (fixed start)",
                        var.name,
                        flat::format_real(values[e.var])
                    ),
                    span: var.spans.fixed.or(var.spans.start).unwrap_or(var.span),
                    fixed: Some((e.var, values[e.var])),
                });
            }
        }
        // Parameters without a value before simulation: Real ones are unknowns of the
        // initial system (their binding, if any, an initial condition); others are
        // computed from their binding with the discrete variables.
        let mut free_parameters = Vec::new();
        let mut parameter_starts = Vec::new();
        for (v, var) in m.variables.iter().enumerate() {
            if var.variability != Variability::Parameter || var.value.is_some() {
                continue;
            }
            let span = var.spans.binding.unwrap_or(var.span);
            match (&var.binding, var.ty) {
                (Some(b), flat::ScalarType::Real) => {
                    let p = g.sym(lay.known(v));
                    let r = flat_to_y(&mut g, b, span)?;
                    initial.push(InitialCondition {
                        node: g.sub(p, r),
                        label: format!("{} = {} (parameter binding)", var.name, m.show(b)),
                        span,
                        fixed: None,
                    });
                    free_parameters.push(v);
                }
                (Some(b), _) => initial_discrete.push((v, flat_to_y(&mut g, b, span)?)),
                (None, flat::ScalarType::Real) if var.fixed == Some(false) => {
                    let p = g.sym(lay.known(v));
                    let s = g.constant(values[v]);
                    parameter_starts.push((free_parameters.len(), g.sub(p, s)));
                    free_parameters.push(v);
                }
                _ => {}
            }
        }
        // Fixed starts of non-state unknowns not in y (e.g. an integrated highest
        // derivative is never an order-0 variable, so nothing else to do).
        let mut default_starts = Vec::new();
        let mut order: Vec<usize> = (0..y.len()).filter(|i| y[*i].differential).collect();
        order.sort_by_key(|&i| {
            let given = y[i]
                .start_var
                .is_some_and(|v| m.variables[v].start.is_some());
            (std::cmp::Reverse(i32::from(given)), y[i].order, i)
        });
        for i in order {
            let ys = g.sym(Sym(y_base + i as u32));
            let sv = y[i].start_var.map_or(0.0, |v| values[v]);
            let s = g.constant(sv);
            default_starts.push((i, g.sub(ys, s)));
        }

        // When clauses.
        let mut whens = Vec::new();
        let mut checks = Vec::new();
        for eq in &m.equations {
            match eq {
                Equation::When { branches, origin } => {
                    let mut bs = Vec::new();
                    for (c, acts) in branches {
                        let cn = flat_to_y(&mut g, c, origin.span)?;
                        let mut out = Vec::new();
                        for a in acts {
                            out.push(match a {
                                WhenAction::Assign { var, value, origin } => Action::Assign { var: *var, value: flat_to_y(&mut g, value, origin.span)? },
                                WhenAction::Reinit { var, value, origin } => {
                                    let entry = split.unknown_index[*var].and_then(|u| y_of_node[u]).filter(|i| y[*i].differential);
                                    let Some(entry) = entry else {
                                        return Err(err(Code::InvalidUse, format!("`reinit({}, ...)`: `{}` is not a state of the model", m.variables[*var].name, m.variables[*var].name), origin.span));
                                    };
                                    Action::Reinit { entry, value: flat_to_y(&mut g, value, origin.span)?, span: origin.span }
                                }
                                WhenAction::Assert { condition, message, origin } => Action::Assert { condition: flat_to_y(&mut g, condition, origin.span)?, message: message.clone(), span: origin.span },
                                WhenAction::Terminate { message, .. } => Action::Terminate { message: message.clone() },
                            });
                        }
                        bs.push((cn, out));
                    }
                    let flags = sampled.get(whens.len()).cloned().unwrap_or_default();
                    whens.push(WhenClause {
                        branches: bs,
                        sampled: flags,
                        span: origin.span,
                    });
                }
                Equation::Assert {
                    condition,
                    message,
                    warning,
                    origin,
                } => {
                    checks.push(Check {
                        condition: flat_to_y(&mut g, condition, origin.span)?,
                        message: message.clone(),
                        warning: *warning,
                        span: origin.span,
                    });
                }
                Equation::Equal { .. } => {}
            }
        }
        let mut discrete_defs = Vec::new();
        for &(k, v) in &split.discrete_equations {
            let Equation::Equal { lhs, rhs, origin } = &m.equations[k] else {
                continue;
            };
            let other = if matches!(lhs, Expr::Var(x) if *x == v) {
                rhs
            } else {
                lhs
            };
            discrete_defs.push((v, flat_to_y(&mut g, other, origin.span)?));
        }
        let mut jumps = Vec::new();
        for j in &jump_args {
            let span = m.variables[j.var].span;
            let k = Expr::Var(j.var);
            let add = |a: Expr, b: f64| Expr::binary(BinOp::Add, a, Expr::Real(b));
            let gt0 = Expr::binary(BinOp::Gt, k.clone(), Expr::Real(0.0));
            let lt0 = Expr::binary(BinOp::Lt, k.clone(), Expr::Real(0.0));
            let (low, high) = match j.rounding {
                super::jumps::Rounding::Floor => (k.clone(), add(k.clone(), 1.0)),
                super::jumps::Rounding::Ceil => (add(k.clone(), -1.0), k.clone()),
                super::jumps::Rounding::Trunc => (
                    Expr::If(vec![(gt0, k.clone())], Box::new(add(k.clone(), -1.0))),
                    Expr::If(vec![(lt0, k.clone())], Box::new(add(k.clone(), 1.0))),
                ),
            };
            let lower = Expr::binary(BinOp::Lt, j.arg.clone(), low);
            let upper = Expr::binary(BinOp::Gt, j.arg.clone(), high);
            jumps.push(JumpCounter {
                var: j.var,
                rounding: j.rounding,
                arg: flat_to_y(&mut g, &j.arg, span)?,
                lower: flat_to_y(&mut g, &lower, span)?,
                upper: flat_to_y(&mut g, &upper, span)?,
            });
        }
        if !m.algorithms.is_empty() {
            return Err(err(
                Code::Unsupported,
                "not supported yet: algorithm sections in models (use equations)",
                m.algorithms[0].origin.span,
            ));
        }

        // Output nodes for every non-parameter variable of the original model.
        let mut outputs = Vec::new();
        let mut output_vars = Vec::new();
        let elim: HashMap<VarId, &Expr> = eliminated.iter().map(|(v, e)| (*v, e)).collect();
        for (v, var) in flat.variables.iter().enumerate() {
            if matches!(
                var.variability,
                Variability::Parameter | Variability::Constant
            ) || var.name.starts_with('$')
            {
                continue;
            }
            let e = elim.get(&v).map(|e| (*e).clone()).unwrap_or(Expr::Var(v));
            let n = flat_to_y(&mut g, &e, var.span)?;
            outputs.push((var.name.clone(), n));
            output_vars.push(v);
        }

        let y_start: Vec<f64> = y
            .iter()
            .map(|e| e.start_var.map_or(0.0, |v| values[v]))
            .collect();
        let index = st.eq_origin.iter().map(|(_, t)| *t).max().unwrap_or(0) + 1;
        crate::timing::record("dae", start);
        Ok(Dae {
            graph: g,
            model: m,
            original: flat.clone(),
            y,
            residuals,
            origins,
            known_base: lay.n_nodes,
            y_base,
            initial,
            initial_discrete,
            free_parameters,
            parameter_starts,
            default_starts,
            whens,
            checks,
            discrete_defs,
            discrete: split.discrete.clone(),
            outputs,
            output_vars,
            jumps,
            y_start,
            known_start: values,
            index,
            jacobians: HashMap::new(),
            definitions: Vec::new(),
            selection_levels,
        })
    }

    /// The symbol of known model variable `v`.
    pub fn known_sym(&self, v: VarId) -> Sym {
        Sym(self.known_base + v as u32)
    }

    /// The symbol of `y[i]`.
    pub fn y_sym(&self, i: usize) -> Sym {
        Sym(self.y_base + i as u32)
    }

    /// Source span of the equation behind residual `i` (none for link equations
    /// `v = der(x)` that index reduction added).
    pub fn residual_span(&self, i: usize) -> Option<Span> {
        self.origins.get(i).and_then(|o| self.origin_span(o))
    }

    /// Human description of residual `i`.
    pub fn describe_residual(&self, i: usize) -> String {
        self.origins
            .get(i)
            .map(|o| self.describe_origin(o))
            .unwrap_or_default()
    }

    /// Source span of an equation (none for link equations).
    pub fn origin_span(&self, origin: &ResidualOrigin) -> Option<Span> {
        match origin {
            ResidualOrigin::Equation { equation, .. } => {
                self.model.equations.get(*equation).map(|e| e.origin().span)
            }
            ResidualOrigin::Link { .. } => None,
        }
    }

    /// The equation's text, with how often it was differentiated.
    pub fn describe_origin(&self, origin: &ResidualOrigin) -> String {
        match origin {
            ResidualOrigin::Equation { equation, times } => {
                let Some(eq) = self.model.equations.get(*equation) else {
                    return String::new();
                };
                let t = self.model.equation_text(eq, "").trim().to_string();
                match times {
                    0 => t,
                    1 => format!("d/dt of ({t})"),
                    n => format!("d^{n}/dt^{n} of ({t})"),
                }
            }
            ResidualOrigin::Link { var, of } => {
                let name = |i: &usize| self.y.get(*i).map(|e| e.name.clone()).unwrap_or_default();
                format!("{} = der({})", name(var), name(of))
            }
        }
    }
}

/// `der(s)` leaves of structure nodes become the symbols of their derivative nodes;
/// `der` of a known symbol (parameter, discrete) is zero.
fn der_leaves_to_nodes(
    g: &mut ExprGraph,
    e: NodeId,
    st: &Structure,
    lay: &Layout,
) -> Result<NodeId, crate::expr::ExprError> {
    let mut missing = None;
    let mut nodes: HashMap<Leaf, NodeId> = HashMap::new();
    for leaf in g.support(e) {
        if let Leaf::Der(s) = leaf {
            let j = s.0 as usize;
            let n = if j < st.vars.len() {
                match st.der_of[j] {
                    Some(d) => g.sym(lay.node(d)),
                    None => {
                        missing = Some(j);
                        g.zero()
                    }
                }
            } else {
                g.zero()
            };
            nodes.insert(leaf, n);
        }
    }
    if let Some(j) = missing {
        return Err(crate::expr::ExprError::NotDifferentiable {
            what: format!("the derivative of variable node {j}"),
        });
    }
    Ok(g.substitute(e, &mut |leaf| nodes.get(&leaf).copied()))
}

/// `v = e`, `e = v`, `pre(v) = e` or `e = pre(v)` with `v` discrete and not in `e`: the
/// initial value of a discrete variable.
fn discrete_definition(lhs: &Expr, rhs: &Expr, is_discrete: &[bool]) -> Option<(VarId, Expr)> {
    for (a, b) in [(lhs, rhs), (rhs, lhs)] {
        let v = match a {
            Expr::Var(v) => *v,
            Expr::Builtin(flat::Builtin::Pre, args) => match args.as_slice() {
                [Expr::Var(v)] => *v,
                _ => continue,
            },
            _ => continue,
        };
        if !is_discrete.get(v).copied().unwrap_or(false) {
            continue;
        }
        let mut occurs = false;
        b.visit_vars(&mut |x, _| occurs |= x == v);
        if !occurs {
            return Some((v, b.clone()));
        }
    }
    None
}

/// For each unknown x with an equation `v = der(x)` (or `der(x) = v`) of an unknown v, the
/// v to name the entry `der(x)` by when it becomes a state: `inertia.w` reads better than
/// `der(damper.phi_rel)`, and is a variable that `--outputs` and the CSV know. Among several
/// such v the one with the strongest stateSelect, then a fixed start, then the first wins.
fn velocity_names(m: &FlatModel, unknowns: &[VarId]) -> HashMap<VarId, VarId> {
    let unknown: std::collections::HashSet<VarId> = unknowns.iter().copied().collect();
    let rank = |v: VarId| {
        let var = &m.variables[v];
        (var.state_select as i32, var.fixed == Some(true))
    };
    let mut out: HashMap<VarId, VarId> = HashMap::new();
    for eq in &m.equations {
        let Equation::Equal { lhs, rhs, .. } = eq else {
            continue;
        };
        let pair = match (lhs, rhs) {
            (Expr::Var(v), Expr::Builtin(flat::Builtin::Der, args))
            | (Expr::Builtin(flat::Builtin::Der, args), Expr::Var(v)) => match args.as_slice() {
                [Expr::Var(x)] => Some((*x, *v)),
                _ => None,
            },
            _ => None,
        };
        let Some((x, v)) = pair else { continue };
        if !unknown.contains(&v) || !unknown.contains(&x) || v == x {
            continue;
        }
        match out.get(&x) {
            Some(&old) if rank(old) >= rank(v) => {}
            _ => {
                out.insert(x, v);
            }
        }
    }
    out
}

/// `x`, `der(x)`, `der(der(x))`.
pub fn derivative_name(base: &str, order: u32) -> String {
    let mut s = base.to_string();
    for _ in 0..order {
        s = format!("der({s})");
    }
    s
}

/// Numeric values of parameters and starts of every variable (0 where unknown).
pub fn start_values(m: &FlatModel) -> Vec<f64> {
    let mut vals: Vec<f64> = m
        .variables
        .iter()
        .map(|v| v.value.as_ref().and_then(|x| x.as_f64()).unwrap_or(0.0))
        .collect();
    for (i, v) in m.variables.iter().enumerate() {
        if v.value.is_some() {
            continue;
        }
        if let Some(s) = &v.start {
            let r = crate::eval::eval(s, &mut |x| {
                m.variables[x]
                    .value
                    .clone()
                    .ok_or(crate::eval::EvalError::NotConstant(x))
            });
            if let Ok(val) = r {
                vals[i] = val.as_f64().unwrap_or(0.0);
            }
        }
    }
    vals
}

/// What structural analysis found, for `oleo check`.
#[derive(Debug, Clone, PartialEq)]
pub struct StructureReport {
    /// Names of the integrated entries (the states).
    pub states: Vec<String>,
    /// Differentiation index before reduction (1 for an ODE-like model).
    pub index: u32,
    /// Dummy derivatives and other derivative variables that became algebraic.
    pub derivative_variables: usize,
    /// Sizes of the algebraic loops (BLT blocks of more than one equation) when the
    /// states are known and their derivatives and the algebraic variables unknown.
    pub loops: Vec<usize>,
    /// Number of BLT blocks.
    pub blocks: usize,
}

impl Dae {
    /// States, index and the BLT block structure of the reduced DAE.
    pub fn report(&self) -> StructureReport {
        let n = self.y.len();
        // Unknown columns: y' of differential entries, y of algebraic ones.
        let mut col = std::collections::HashMap::new();
        for (i, e) in self.y.iter().enumerate() {
            if e.differential {
                col.insert(Leaf::Der(self.y_sym(i)), i);
            } else {
                col.insert(Leaf::Sym(self.y_sym(i)), i);
            }
        }
        let inc: Vec<Vec<usize>> = self
            .residuals
            .iter()
            .map(|r| {
                let mut c: Vec<usize> = self
                    .graph
                    .support(*r)
                    .iter()
                    .filter_map(|l| col.get(l).copied())
                    .collect();
                c.sort_unstable();
                c.dedup();
                c
            })
            .collect();
        let (row_match, _) = crate::flatten::maximum_matching(&inc, n);
        let blt = structure::blt::blt(&inc, &row_match, n);
        StructureReport {
            states: self
                .visible_states()
                .into_iter()
                .map(|i| self.y[i].name.clone())
                .collect(),
            index: self.index,
            derivative_variables: self.y.iter().filter(|e| e.order > 0).count(),
            loops: blt.loops(),
            blocks: blt.blocks.len(),
        }
    }
}
