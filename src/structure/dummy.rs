//! Dummy-derivative state selection (Mattsson & Söderlind 1993).
//!
//! After Pantelides, some derivatives are fixed by differentiated constraints instead
//! of by integration. At each differentiation level, as many derivatives as there are
//! differentiated equations are chosen, such that the Jacobian of those equations with
//! respect to the chosen derivatives is nonsingular; they become algebraic "dummy"
//! derivatives. The variables whose derivatives stay are the states. Columns are tried
//! in order of how little the user wants their variable as a state (`stateSelect`), and
//! among equals the largest pivot wins (numerical robustness at the start point).

use super::pantelides::Structure;

/// A selection: per variable node, whether it is a dummy derivative.
#[derive(Debug, Clone, PartialEq)]
pub struct Selection {
    pub dummy: Vec<bool>,
    /// Each differentiation level's choice, highest first (for watching it at run time).
    pub levels: Vec<Level>,
}

/// One level of the selection: its differentiated equations, the derivatives that could
/// be dummies, and those chosen (`|chosen| = |equations|`).
#[derive(Debug, Clone, PartialEq)]
pub struct Level {
    pub equations: Vec<usize>,
    pub candidates: Vec<usize>,
    pub chosen: Vec<usize>,
}

/// Why no selection exists.
#[derive(Debug, Clone, PartialEq)]
pub struct SelectionError {
    /// The equation nodes of the level whose Jacobian is singular.
    pub equations: Vec<usize>,
}

/// Choose dummy derivatives. `jac(eq, var)` gives ∂eq/∂var at the start point (only
/// asked for pairs in the incidence); `preference(base)` ranks how much a base variable
/// should be a state (higher: keep as state; from `stateSelect`).
pub fn select_dummies(
    s: &Structure,
    jac: &mut dyn FnMut(usize, usize) -> f64,
    preference: &dyn Fn(usize) -> i32,
) -> Result<Selection, SelectionError> {
    select_dummies_with(s, jac, preference, Pivoting::Ordered)
}

/// How the columns of a level are picked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pivoting {
    /// Columns in order of preference, then magnitude; the first with a nonzero pivot is
    /// taken (cheap on large levels; what the start of a run uses).
    Ordered,
    /// Within the least-wanted preference class, the largest pivot over every remaining
    /// row and column (complete pivoting), on levels of up to `COMPLETE_UP_TO`
    /// equations: the best-conditioned choice, for re-selecting during a run.
    Complete,
}

/// Largest level that [`Pivoting::Complete`] applies to (larger ones stay ordered).
const COMPLETE_UP_TO: usize = 40;

/// [`select_dummies`] with a choice of pivoting.
pub fn select_dummies_with(
    s: &Structure,
    jac: &mut dyn FnMut(usize, usize) -> f64,
    preference: &dyn Fn(usize) -> i32,
    pivoting: Pivoting,
) -> Result<Selection, SelectionError> {
    let mut dummy = vec![false; s.vars.len()];
    // Level 1: highest-order equations obtained by differentiation.
    let mut g: Vec<usize> = (0..s.eqs.len())
        .filter(|&e| s.eq_der[e].is_none() && s.eq_origin[e].1 >= 1)
        .collect();
    // Candidates: the highest derivatives (order >= 1) appearing in them.
    let mut z: Vec<usize> = Vec::new();
    let mut in_z = vec![false; s.vars.len()];
    for &e in &g {
        for &v in &s.eqs[e] {
            if s.der_of[v].is_none() && s.vars[v].1 >= 1 && !in_z[v] {
                in_z[v] = true;
                z.push(v);
            }
        }
    }
    let antiderivative = antiderivatives(s);
    let predecessor = predecessors(s);
    let mut levels = Vec::new();
    while !g.is_empty() {
        let complete = pivoting == Pivoting::Complete && g.len() <= COMPLETE_UP_TO;
        let chosen = choose_columns(&g, &z, s, jac, preference, complete)?;
        for &v in &chosen {
            dummy[v] = true;
        }
        levels.push(Level {
            equations: g.clone(),
            candidates: z.clone(),
            chosen: chosen.clone(),
        });
        // Next level: the equations one differentiation lower (if still differentiated),
        // and the chosen variables one derivative lower (if still derivatives).
        g = g
            .iter()
            .filter_map(|&e| predecessor[e])
            .filter(|&e| s.eq_origin[e].1 >= 1)
            .collect();
        z = chosen
            .iter()
            .filter_map(|&v| antiderivative[v])
            .filter(|&v| s.vars[v].1 >= 1)
            .collect();
    }
    Ok(Selection { dummy, levels })
}

fn antiderivatives(s: &Structure) -> Vec<Option<usize>> {
    let mut a = vec![None; s.vars.len()];
    for (v, d) in s.der_of.iter().enumerate() {
        if let Some(d) = d {
            a[*d] = Some(v);
        }
    }
    a
}

fn predecessors(s: &Structure) -> Vec<Option<usize>> {
    let mut p = vec![None; s.eqs.len()];
    for (e, d) in s.eq_der.iter().enumerate() {
        if let Some(d) = d {
            p[*d] = Some(e);
        }
    }
    p
}

/// Pick |g| columns of ∂g/∂z forming a nonsingular matrix (Gaussian elimination with
/// column order by preference, row pivoting by magnitude). The matrix is kept sparse
/// (rows as column -> value maps, plus the rows of every column), so a level of 10⁴
/// constraints in a chain costs about its nonzeros and fill-in, not |g|·|z|.
fn choose_columns(
    g: &[usize],
    z: &[usize],
    s: &Structure,
    jac: &mut dyn FnMut(usize, usize) -> f64,
    preference: &dyn Fn(usize) -> i32,
    complete: bool,
) -> Result<Vec<usize>, SelectionError> {
    use std::collections::{BTreeMap, BTreeSet, HashMap};
    if z.len() < g.len() {
        return Err(SelectionError {
            equations: g.to_vec(),
        });
    }
    let column: HashMap<usize, usize> = z.iter().enumerate().map(|(c, &v)| (v, c)).collect();
    let mut rows: Vec<BTreeMap<usize, f64>> = Vec::with_capacity(g.len());
    let mut col_rows: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); z.len()];
    for (r, &e) in g.iter().enumerate() {
        let mut row = BTreeMap::new();
        for &v in &s.eqs[e] {
            if let Some(&c) = column.get(&v) {
                let x = jac(e, v);
                if x != 0.0 {
                    row.insert(c, x);
                    col_rows[c].insert(r);
                }
            }
        }
        rows.push(row);
    }
    let scale = rows
        .iter()
        .flat_map(|r| r.values())
        .fold(0.0f64, |m, x| m.max(x.abs()))
        .max(1e-300);
    let tol = 1e-10 * scale;
    // Columns least wanted as states first; then by column magnitude (larger first).
    let mut norms = vec![0.0f64; z.len()];
    for row in &rows {
        for (&c, x) in row {
            norms[c] = norms[c].max(x.abs());
        }
    }
    let mut order: Vec<usize> = (0..z.len()).collect();
    order.sort_by(|&x, &y| {
        preference(s.vars[z[x]].0)
            .cmp(&preference(s.vars[z[y]].0))
            .then(
                norms[y]
                    .partial_cmp(&norms[x])
                    .unwrap_or(std::cmp::Ordering::Equal),
            )
            .then(x.cmp(&y))
    });
    let mut row_used = vec![false; g.len()];
    let mut chosen = Vec::new();
    let mut col_used = vec![false; z.len()];
    let mut next_in_order = order.clone().into_iter();
    loop {
        if chosen.len() == g.len() {
            break;
        }
        let (c, p) = if complete {
            // The largest |a[r][c]| over unused rows and columns of the least-wanted
            // preference class that has one above the tolerance.
            let mut best: Option<(i32, f64, usize, usize)> = None;
            for &c in &order {
                if col_used[c] {
                    continue;
                }
                let class = preference(s.vars[z[c]].0);
                for &r in col_rows[c].iter().filter(|r| !row_used[**r]) {
                    let a = rows[r][&c].abs();
                    if a <= tol {
                        continue;
                    }
                    let better = match best {
                        None => true,
                        Some((bc, ba, _, _)) => class < bc || (class == bc && a > ba),
                    };
                    if better {
                        best = Some((class, a, c, r));
                    }
                }
            }
            let Some((_, _, c, r)) = best else { break };
            (c, r)
        } else {
            let Some(c) = next_in_order.next() else { break };
            // The unused row with the largest |a[r][c]| (the last of equals, in row order).
            let pivot = col_rows[c]
                .iter()
                .copied()
                .filter(|r| !row_used[*r])
                .max_by(|&p, &q| {
                    let (a, b) = (rows[p][&c].abs(), rows[q][&c].abs());
                    a.partial_cmp(&b).unwrap_or(std::cmp::Ordering::Equal)
                });
            let Some(p) = pivot else { continue };
            if rows[p][&c].abs() <= tol {
                continue;
            }
            (c, p)
        };
        col_used[c] = true;
        row_used[p] = true;
        chosen.push(z[c]);
        let pivot_row = rows[p].clone();
        let pivot_value = pivot_row[&c];
        let targets: Vec<usize> = col_rows[c]
            .iter()
            .copied()
            .filter(|&r| r != p && !row_used[r])
            .collect();
        for r in targets {
            let f = rows[r][&c] / pivot_value;
            if f == 0.0 {
                continue;
            }
            for (&k, &y) in &pivot_row {
                if k == c {
                    continue;
                }
                let entry = rows[r].entry(k).or_insert(0.0);
                *entry -= f * y;
                col_rows[k].insert(r);
            }
            rows[r].remove(&c);
            col_rows[c].remove(&r);
        }
    }
    if chosen.len() < g.len() {
        let equations = g
            .iter()
            .zip(&row_used)
            .filter(|(_, u)| !**u)
            .map(|(e, _)| *e)
            .collect();
        return Err(SelectionError { equations });
    }
    Ok(chosen)
}

#[cfg(test)]
mod tests {
    use super::super::pantelides::pantelides;
    use super::*;

    /// Pendulum at 30° from the vertical (x = 0.5, y = -0.866): the level-2 choice
    /// between x' and y' (constraint x x' + y y' = 0) takes the larger |y| column, so y'
    /// is the dummy and x the position state; two states in all (one of x/y, one of u/v).
    #[test]
    fn pendulum_keeps_two_states() {
        let (x, y, u, v, l) = (0, 1, 2, 3, 4);
        let eqs = vec![
            vec![(x, 1), (u, 0)],
            vec![(y, 1), (v, 0)],
            vec![(u, 1), (l, 0), (x, 0)],
            vec![(v, 1), (l, 0), (y, 0)],
            vec![(x, 0), (y, 0)],
        ];
        let mut s = Structure::new(5, &eqs);
        pantelides(&mut s, 5).unwrap();
        let (px, py) = (0.5, -0.866);
        // Jacobian entries of the differentiated equations at the start point, by hand:
        // constraint'' : 2x x'' + 2y y'' + ...  -> d/dx'' = 2x, d/dy'' = 2y
        // (x' = u)'    : x'' - u'             -> d/dx'' = 1, d/du' = -1
        // (y' = v)'    : y'' - v'             -> d/dy'' = 1, d/dv' = -1
        // constraint'  : 2x x' + 2y y'        -> d/dx' = 2x, d/dy' = 2y
        let mut jac = |e: usize, var: usize| {
            let (base, order) = s.vars[var];
            let (orig, times) = s.eq_origin[e];
            match (orig, times, base, order) {
                (4, 2, 0, 2) => 2.0 * px,
                (4, 2, 1, 2) => 2.0 * py,
                (4, 1, 0, 1) => 2.0 * px,
                (4, 1, 1, 1) => 2.0 * py,
                (0, 1, 0, 2) | (1, 1, 1, 2) => 1.0,
                (0, 1, 2, 1) | (1, 1, 3, 1) => -1.0,
                _ => 0.0,
            }
        };
        let sel = select_dummies(&s.clone(), &mut jac, &|_| 0).unwrap();
        let dummies: Vec<(usize, u32)> = (0..s.vars.len())
            .filter(|v| sel.dummy[*v])
            .map(|v| s.vars[v])
            .collect();
        assert_eq!(dummies.len(), 4, "{dummies:?}");
        assert!(dummies.contains(&(y, 1)), "{dummies:?}");
        // Derivatives that are integrated: the states.
        let states: Vec<(usize, u32)> = (0..s.vars.len())
            .filter(|&n| s.der_of[n].is_some_and(|d| !sel.dummy[d]))
            .map(|n| s.vars[n])
            .collect();
        assert_eq!(states.len(), 2, "{states:?}");
        assert!(states.contains(&(x, 0)), "{states:?}");
    }
}
