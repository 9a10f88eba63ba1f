//! Run-time checks of a simulation's values: `min`/`max` (W301 once per variable, or
//! E306 with `--check-bounds=error`) and divergence (E305: a value that is not finite or
//! exceeds `--max-abs` times its nominal). IDA's unknowns are checked after every accepted
//! step, the whole result row (every variable, eliminated ones too) at every output
//! instant. Only bounded entries are compared with their bounds; the divergence test is
//! one branch-free pass, so the checks cost a few percent of a step at most.

use crate::diagnostics::{Code, Diagnostic};
use crate::flat::VarId;
use crate::flatten::{format_number, Bounds, Side};

use super::dae::Dae;

/// What to do when a variable leaves its `min`/`max` during a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CheckBounds {
    /// W301, once per variable (the default).
    #[default]
    Warn,
    /// E306: stop (exit 2), keeping the rows written so far.
    Error,
    /// No check.
    Off,
}

impl CheckBounds {
    /// `warn`, `error` or `off`.
    pub fn parse(text: &str) -> Option<CheckBounds> {
        match text {
            "warn" => Some(CheckBounds::Warn),
            "error" => Some(CheckBounds::Error),
            "off" => Some(CheckBounds::Off),
            _ => None,
        }
    }
}

/// Default `--max-abs`: values beyond 1e15 nominal units are taken as divergence.
pub const DEFAULT_MAX_ABS: f64 = 1e15;

/// How many of the worst variables an E305 names.
const WORST: usize = 3;

/// A bounded entry of a checked vector.
struct Bounded {
    index: usize,
    var: VarId,
    bounds: Bounds,
}

/// The checks of one kind of vector (IDA's `y`, or an output row).
struct Table {
    bounded: Vec<Bounded>,
    /// `1 / nominal` per entry (1 where none is declared).
    inv_scale: Vec<f64>,
    /// The model variable of each entry, `None` for derivative entries.
    vars: Vec<Option<VarId>>,
    names: Vec<String>,
}

impl Table {
    fn new(dae: &Dae, entries: Vec<(String, Option<VarId>)>) -> Table {
        let values = &dae.known_start;
        let mut bounded = Vec::new();
        let mut inv_scale = Vec::with_capacity(entries.len());
        let mut vars = Vec::with_capacity(entries.len());
        let mut names = Vec::with_capacity(entries.len());
        for (index, (name, var)) in entries.into_iter().enumerate() {
            let bounds = var
                .and_then(|v| dae.model.variables.get(v))
                .map(|x| Bounds::of(x, &mut |p| values.get(p).copied()));
            // A discrete variable is assigned, not integrated: a huge value there (a time
            // initialised to -inf, as in the MSL's switch with arc) is not divergence.
            let discrete = var
                .and_then(|v| dae.model.variables.get(v))
                .is_some_and(|x| x.variability == crate::flat::Variability::Discrete);
            inv_scale.push(if discrete {
                0.0
            } else {
                1.0 / bounds.map_or(1.0, |b| b.scale())
            });
            if let (Some(b), Some(v)) = (bounds, var) {
                if b.any() {
                    bounded.push(Bounded {
                        index,
                        var: v,
                        bounds: b,
                    });
                }
            }
            vars.push(var);
            names.push(name);
        }
        Table {
            bounded,
            inv_scale,
            vars,
            names,
        }
    }

    /// Whether some value is not finite or beyond `max_abs` nominal units (one pass
    /// without branches).
    fn diverged(&self, values: &[f64], max_abs: f64) -> bool {
        values
            .iter()
            .zip(&self.inv_scale)
            .fold(false, |bad, (x, s)| {
                bad | !x.is_finite() | (x.abs() * s > max_abs)
            })
    }
}

/// The run-time checks of one simulation.
pub(crate) struct Guard {
    mode: CheckBounds,
    max_abs: f64,
    /// Bounds are violated beyond `factor` times the variable's scale.
    factor: f64,
    y: Table,
    rows: Table,
    /// Each variable's group: variables with the same result expression (aliases such
    /// as a port's pressure and its component's) are one quantity, reported once.
    group: Vec<usize>,
    /// The names in each group, in result order.
    group_names: Vec<Vec<String>>,
    /// Groups already reported out of bounds.
    reported: Vec<bool>,
    /// How many variables left their bounds.
    pub violated: usize,
}

impl Guard {
    pub fn new(dae: &Dae, mode: CheckBounds, max_abs: f64, rtol: f64) -> Guard {
        let y = dae
            .y
            .iter()
            .map(|e| (e.name.clone(), (e.order == 0).then_some(e.var)))
            .collect();
        let rows = dae
            .outputs
            .iter()
            .zip(&dae.output_vars)
            .map(|((name, _), v)| (name.clone(), Some(*v)))
            .collect();
        let mut group = vec![usize::MAX; dae.model.variables.len()];
        let mut group_names: Vec<Vec<String>> = Vec::new();
        let mut by_node = std::collections::HashMap::new();
        for ((name, node), &v) in dae.outputs.iter().zip(&dae.output_vars) {
            let g = *by_node.entry(*node).or_insert_with(|| {
                group_names.push(Vec::new());
                group_names.len() - 1
            });
            group_names[g].push(name.clone());
            if let Some(slot) = group.get_mut(v) {
                *slot = g;
            }
        }
        for (v, slot) in group.iter_mut().enumerate() {
            if *slot == usize::MAX {
                group_names.push(vec![dae.model.variables[v].name.clone()]);
                *slot = group_names.len() - 1;
            }
        }
        Guard {
            reported: vec![false; group_names.len()],
            group,
            group_names,
            mode,
            max_abs: if max_abs > 0.0 {
                max_abs
            } else {
                f64::INFINITY
            },
            factor: rtol.max(1e-9),
            y: Table::new(dae, y),
            rows: Table::new(dae, rows),
            violated: 0,
        }
    }

    /// Take over what `old` (the guard of the same run before its DAE was rebuilt) has
    /// reported, by variable name, so nothing is reported twice.
    pub fn carry_over(&mut self, old: &Guard) {
        let mut group_of = std::collections::HashMap::new();
        for (g, names) in self.group_names.iter().enumerate() {
            for n in names {
                group_of.insert(n.as_str(), g);
            }
        }
        for (g, names) in old.group_names.iter().enumerate() {
            if old.reported.get(g).copied().unwrap_or(false) {
                for n in names {
                    if let Some(&k) = group_of.get(n.as_str()) {
                        self.reported[k] = true;
                    }
                }
            }
        }
        self.violated = old.violated;
    }

    /// Check IDA's unknowns after an accepted step.
    pub fn check_y(
        &mut self,
        dae: &Dae,
        t: f64,
        y: &[f64],
        warnings: &mut Vec<Diagnostic>,
    ) -> Result<(), Diagnostic> {
        self.check_in(false, dae, t, y, warnings)
    }

    /// Check a result row (every variable) before it is written.
    pub fn check_row(
        &mut self,
        dae: &Dae,
        t: f64,
        row: &[f64],
        warnings: &mut Vec<Diagnostic>,
    ) -> Result<(), Diagnostic> {
        self.check_in(true, dae, t, row, warnings)
    }

    /// [`check`] against the table of result rows (`rows`) or of IDA's unknowns.
    fn check_in(
        &mut self,
        rows: bool,
        dae: &Dae,
        t: f64,
        values: &[f64],
        warnings: &mut Vec<Diagnostic>,
    ) -> Result<(), Diagnostic> {
        check(
            if rows { &self.rows } else { &self.y },
            self.mode,
            self.max_abs,
            self.factor,
            &mut Groups {
                group: &self.group,
                names: &self.group_names,
                reported: &mut self.reported,
            },
            &mut self.violated,
            dae,
            t,
            values,
            warnings,
        )
    }

    /// The variables of `y` (by entry) that grow without bound at a solver failure: far
    /// above their start and nominal (a factor 1000) and growing by a factor e in less
    /// than a thousandth of the time simulated, the signature of a finite escape time.
    /// `None` if the failure does not look like one.
    pub fn escape(&self, dae: &Dae, t0: f64, t: f64, y: &[f64], yp: &[f64]) -> Option<Diagnostic> {
        let elapsed = (t - t0).abs();
        let mut found: Vec<(usize, f64)> = Vec::new();
        for (i, e) in dae.y.iter().enumerate() {
            let (Some(&x), Some(&d)) = (y.get(i), yp.get(i)) else {
                continue;
            };
            if !e.differential || !x.is_finite() || x == 0.0 {
                continue;
            }
            let start = dae.y_start.get(i).copied().unwrap_or(0.0).abs();
            let scale = start.max(1.0 / self.y.inv_scale[i]);
            let grown = x.abs() / scale;
            let e_folding = (x / d).abs();
            if grown >= 1e3 && e_folding.is_finite() && e_folding <= 1e-3 * elapsed {
                found.push((i, e_folding));
            }
        }
        if found.is_empty() {
            return None;
        }
        found.sort_by(|a, b| a.1.total_cmp(&b.1));
        found.truncate(WORST);
        let list: Vec<String> = found
            .iter()
            .map(|&(i, tau)| {
                format!(
                    "`{}` = {} (growing by a factor e every {} s)",
                    self.y.names[i],
                    short(y[i]),
                    short(tau)
                )
            })
            .collect();
        let mut d = Diagnostic::new(
            Code::Divergence,
            format!(
                "the solution escapes to infinity near t = {t}: {}",
                list.join(", ")
            ),
        );
        if let Some(v) = found
            .first()
            .and_then(|&(i, _)| self.y.vars[i])
            .and_then(|v| dae.model.variables.get(v))
        {
            d = d.at(v.span).label(format!("`{}` diverges", v.name));
        }
        Some(d.with_help(
            "a finite escape time (a growth faster than exponential, e.g. der(x) = x^2) has no solution past it: check the equations and the parameters; the results up to this time were written",
        ))
    }
}

/// The alias groups and which were reported (see [`Guard`]).
struct Groups<'a> {
    group: &'a [usize],
    names: &'a [Vec<String>],
    reported: &'a mut [bool],
}

#[allow(clippy::too_many_arguments)]
fn check(
    table: &Table,
    mode: CheckBounds,
    max_abs: f64,
    factor: f64,
    groups: &mut Groups<'_>,
    violated: &mut usize,
    dae: &Dae,
    t: f64,
    values: &[f64],
    warnings: &mut Vec<Diagnostic>,
) -> Result<(), Diagnostic> {
    if table.diverged(values, max_abs) {
        return Err(divergence(table, max_abs, dae, t, values));
    }
    if mode == CheckBounds::Off {
        return Ok(());
    }
    for b in &table.bounded {
        let Some(&x) = values.get(b.index) else {
            continue;
        };
        let Some(side) = b.bounds.violated(x, factor) else {
            continue;
        };
        let g = groups.group.get(b.var).copied().unwrap_or(usize::MAX);
        if groups.reported.get(g).copied().unwrap_or(true) {
            continue;
        }
        groups.reported[g] = true;
        *violated += 1;
        let name = &table.names[b.index];
        let same: Vec<String> = groups.names[g]
            .iter()
            .filter(|n| *n != name)
            .take(3)
            .map(|n| format!("`{n}`"))
            .collect();
        let d = out_of_bounds(dae, b.var, name, &same, x, t, side, mode);
        if mode == CheckBounds::Error {
            return Err(d);
        }
        warnings.push(d);
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn out_of_bounds(
    dae: &Dae,
    var: VarId,
    name: &str,
    same: &[String],
    x: f64,
    t: f64,
    side: Side,
    mode: CheckBounds,
) -> Diagnostic {
    let (code, message) = match mode {
        CheckBounds::Error => (
            Code::VariableOutOfBounds,
            format!("`{name}` = {} at t = {t} is {}", short(x), side.describe()),
        ),
        _ => (
            Code::VariableOutOfBoundsWarning,
            format!(
                "`{name}` = {} at t = {t} is {} (reported once per variable)",
                short(x),
                side.describe()
            ),
        ),
    };
    let mut d = Diagnostic::new(code, message);
    if !same.is_empty() {
        d = d.note(format!("the same quantity as {}", same.join(", ")));
    }
    if let Some(v) = dae.model.variables.get(var) {
        d = d
            .at(v.span)
            .label(format!("`{}` leaves its bounds", v.name));
        let bound = match side {
            Side::Below(_) => v.spans.min,
            Side::Above(_) => v.spans.max,
        };
        if let Some(s) = bound {
            d = d.also(s, "the bound is declared here");
        }
    }
    let help = match mode {
        CheckBounds::Error => "check the parameters and the physics (an absolute pressure below 0, a negative mass...); the results up to this time were written",
        _ => "check the parameters and the physics (an absolute pressure below 0, a negative mass...); --check-bounds=error stops the run here, --check-bounds=off silences this",
    };
    d.with_help(help)
}

fn divergence(table: &Table, max_abs: f64, dae: &Dae, t: f64, values: &[f64]) -> Diagnostic {
    // The worst entries: non-finite first, then by nominal units.
    let mut bad: Vec<(usize, f64)> = values
        .iter()
        .zip(&table.inv_scale)
        .enumerate()
        .map(|(i, (x, s))| {
            (
                i,
                if x.is_finite() {
                    x.abs() * s
                } else {
                    f64::INFINITY
                },
            )
        })
        .filter(|&(i, score)| score > max_abs || !values[i].is_finite())
        .collect();
    bad.sort_by(|a, b| b.1.total_cmp(&a.1));
    let count = bad.len();
    bad.truncate(WORST);
    let list: Vec<String> = bad
        .iter()
        .map(|&(i, _)| format!("`{}` = {}", table.names[i], short(values[i])))
        .collect();
    let more = if count > WORST {
        format!(" and {} more", count - WORST)
    } else {
        String::new()
    };
    let why = if bad.iter().any(|&(i, _)| !values[i].is_finite()) {
        "not finite".to_string()
    } else {
        format!("beyond --max-abs {} nominal units", format_number(max_abs))
    };
    let mut d = Diagnostic::new(
        Code::Divergence,
        format!(
            "the solution diverges at t = {t}: {}{more} ({why})",
            list.join(", ")
        ),
    );
    if let Some(v) = bad
        .first()
        .and_then(|&(i, _)| table.vars[i])
        .and_then(|v| dae.model.variables.get(v))
    {
        d = d.at(v.span).label(format!("`{}` diverges", v.name));
    }
    d.with_help("check the parameters and the physics (a negative inertia, an unstable loop...); --max-abs raises the limit; the results up to this time were written")
}

/// A value in few digits (`9.2e292`, `-193.5`).
fn short(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return format!("{x}");
    }
    let a = x.abs();
    if (1e-3..1e6).contains(&a) {
        let s = format!("{x:.6}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    } else {
        format!("{x:.3e}")
    }
}

#[cfg(test)]
mod tests {
    use super::short;

    #[test]
    fn short_numbers() {
        assert_eq!(short(-193.5), "-193.5");
        assert_eq!(short(9.2e292), "9.200e292");
        assert_eq!(short(f64::NAN), "NaN");
        assert_eq!(short(0.0), "0");
    }
}
