//! Newton steps on a square system with a fixed sparsity pattern: the consistent
//! initialisation and the projection of output rows onto the equations.
//!
//! The pattern `(row, col)` is given once and the values come in the same order at every
//! iteration (duplicates are summed). Large systems use faer's sparse LU, with the
//! symbolic analysis (fill-reducing column order, elimination tree) done once for the
//! pattern; a dense matrix of 1e4 unknowns is 800 MB and its LU minutes. Small systems are
//! solved dense, which is faster below [`DENSE_MAX`].
//!
//! A singular matrix has a least-squares fallback ([`NewtonMatrix::solve_least_squares`]):
//! the minimum-norm step from an SVD of the equilibrated matrix, with the rank and the
//! dependent rows and undetermined columns, so that a consistent but singular system (a
//! pendulum started horizontal) still converges and an inconsistent one can be named.

use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{Pair, SparseColMatRef, SymbolicSparseColMat};
use faer::{Mat, MatMut};

/// Largest system solved dense by [`LinearPath::Auto`]. Measured (assemble + factor +
/// solve, release build): on banded DAE-like patterns the two cost the same at m ≈ 20–30
/// (3 µs) and sparse is 8x faster at m = 100; on patterns with much fill the crossover
/// is m ≈ 75. Below 40 either takes under 10 µs.
pub const DENSE_MAX: usize = 40;

/// How [`NewtonMatrix`] factors: by size, or forced (tests compare the two).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LinearPath {
    Auto,
    Dense,
    Sparse,
}

/// The matrix is singular (structurally, or numerically: a non-finite step).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Singular;

/// Largest system the least-squares fallback factors (a dense SVD: 8 MB and about 0.1 s
/// at this size, growing with the cube).
pub const LEAST_SQUARES_MAX: usize = 1000;

/// Singular values below this fraction of the largest count as zero (of the matrix with
/// rows and columns scaled to a largest entry of 1).
const RANK_TOLERANCE: f64 = 1e-10;

/// What the least-squares solve found about a rank-deficient matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct RankDeficiency {
    /// Numerical rank (below the size: the matrix is singular).
    pub rank: usize,
    /// Per rank deficiency (at most [`NULL_VECTORS`]): the rows of a dependent combination
    /// (a left null vector's entries, scaled to a largest magnitude of 1, small ones
    /// dropped), and the columns the rows leave undetermined (a right null vector's).
    pub dependent_rows: Vec<Vec<(usize, f64)>>,
    pub free_columns: Vec<Vec<(usize, f64)>>,
    /// The part of the right-hand side no step can remove (scaled rows, 2-norm): zero
    /// for a consistent system.
    pub residual: f64,
}

/// How many null vectors a [`RankDeficiency`] reports.
pub const NULL_VECTORS: usize = 4;

/// A square matrix with a fixed pattern, its values, and the means to solve with it.
/// Cloning is cheap next to a factorisation (the symbolic LU is shared).
#[derive(Clone)]
pub struct NewtonMatrix {
    m: usize,
    /// Compressed-column structure of the pattern (rows sorted, duplicates merged).
    symbolic: SymbolicSparseColMat<usize>,
    /// Position in `vals` of each pattern entry.
    slot: Vec<usize>,
    /// Values in compressed-column order, set by [`NewtonMatrix::assemble`].
    vals: Vec<f64>,
    /// The symbolic LU of the pattern; `None` on the dense path.
    lu: Option<SymbolicLu<usize>>,
}

impl NewtonMatrix {
    /// Analyse an `m × m` pattern. Fails only when faer cannot allocate or index it.
    pub fn new(m: usize, pattern: &[(usize, usize)], path: LinearPath) -> Result<Self, String> {
        if let Some(&(r, c)) = pattern.iter().find(|(r, c)| *r >= m || *c >= m) {
            return Err(format!(
                "Jacobian entry ({r}, {c}) outside the {m} x {m} system"
            ));
        }
        let pairs: Vec<Pair<usize, usize>> =
            pattern.iter().map(|&(r, c)| Pair::new(r, c)).collect();
        let (symbolic, _) = SymbolicSparseColMat::try_new_from_indices(m, m, &pairs)
            .map_err(|e| format!("sparse Jacobian: {e:?}"))?;
        let (col_ptr, row_idx) = (symbolic.col_ptr(), symbolic.row_idx());
        let mut slot = Vec::with_capacity(pattern.len());
        for &(r, c) in pattern {
            let (a, b) = (col_ptr[c], col_ptr[c + 1]);
            match row_idx[a..b].binary_search(&r) {
                Ok(k) => slot.push(a + k),
                Err(_) => return Err(format!("sparse Jacobian: entry ({r}, {c}) lost")),
            }
        }
        let dense = match path {
            LinearPath::Auto => m <= DENSE_MAX,
            LinearPath::Dense => true,
            LinearPath::Sparse => false,
        };
        let lu = if dense || m == 0 {
            None
        } else {
            Some(
                SymbolicLu::try_new(symbolic.as_ref())
                    .map_err(|e| format!("sparse LU analysis: {e:?}"))?,
            )
        };
        let vals = vec![0.0; row_idx.len()];
        Ok(NewtonMatrix {
            m,
            symbolic,
            slot,
            vals,
            lu,
        })
    }

    /// Number of rows (and columns).
    pub fn size(&self) -> usize {
        self.m
    }

    /// Set the matrix from values in pattern order, summing duplicates. Missing values
    /// (a short iterator) count as zero.
    pub fn assemble(&mut self, values: impl IntoIterator<Item = f64>) {
        self.vals.fill(0.0);
        for (&s, v) in self.slot.iter().zip(values) {
            self.vals[s] += v;
        }
    }

    /// The largest magnitude in each row (0 for an empty row; NaN entries are skipped).
    pub fn row_max_abs(&self) -> Vec<f64> {
        let mut out = vec![0.0f64; self.m];
        for (&r, v) in self.symbolic.row_idx().iter().zip(&self.vals) {
            out[r] = out[r].max(v.abs());
        }
        out
    }

    /// Solve `J x = rhs` in place (`rhs` becomes `x`).
    pub fn solve(&self, rhs: &mut [f64]) -> Result<(), Singular> {
        let m = self.m;
        if rhs.len() != m {
            return Err(Singular);
        }
        if m == 0 {
            return Ok(());
        }
        match &self.lu {
            None => {
                let jm = self.to_dense();
                let x = MatMut::from_column_major_slice_mut(rhs, m, 1);
                jm.partial_piv_lu().solve_in_place(x);
            }
            Some(symbolic) => {
                let mat = SparseColMatRef::new(self.symbolic.as_ref(), &self.vals);
                // A structurally singular pattern is refused; a zero pivot gives
                // non-finite entries, caught below like the dense path's.
                let lu = Lu::try_new_with_symbolic(symbolic.clone(), mat).map_err(|_| Singular)?;
                let x = MatMut::from_column_major_slice_mut(rhs, m, 1);
                lu.solve_in_place(x);
            }
        }
        if rhs.iter().all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(Singular)
        }
    }

    /// Least-squares solve of `J x = rhs` in place, for a singular `J`: the minimum-norm
    /// `x` of the least residual, from an SVD of `R J C` (rows, then columns scaled to a
    /// largest entry of 1, so the rank does not depend on the equations' units). For a
    /// consistent system this is an exact solution; otherwise `residual` says how far.
    /// `Err` above [`LEAST_SQUARES_MAX`] unknowns or if the SVD does not converge.
    pub fn solve_least_squares(&self, rhs: &mut [f64]) -> Result<RankDeficiency, Singular> {
        let m = self.m;
        if rhs.len() != m || m > LEAST_SQUARES_MAX || rhs.iter().any(|x| !x.is_finite()) {
            return Err(Singular);
        }
        let mut a = self.to_dense();
        if a.col_iter().any(|c| c.iter().any(|x| !x.is_finite())) {
            return Err(Singular);
        }
        let inv = |s: f64| if s > 0.0 { 1.0 / s } else { 1.0 };
        let row_scale: Vec<f64> = self.row_max_abs().into_iter().map(inv).collect();
        for j in 0..m {
            for i in 0..m {
                a[(i, j)] *= row_scale[i];
            }
        }
        let col_scale: Vec<f64> = (0..m)
            .map(|j| inv((0..m).fold(0.0f64, |acc, i| acc.max(a[(i, j)].abs()))))
            .collect();
        for (j, cs) in col_scale.iter().enumerate() {
            for i in 0..m {
                a[(i, j)] *= cs;
            }
        }
        let svd = a.thin_svd().map_err(|_| Singular)?;
        let (u, v, s) = (svd.U(), svd.V(), svd.S().column_vector());
        let s_max = if m > 0 { s[0] } else { 0.0 };
        let cutoff = RANK_TOLERANCE * s_max.max(f64::MIN_POSITIVE);
        let rank = (0..m).filter(|&k| s[k] > cutoff).count();
        let b: Vec<f64> = rhs.iter().zip(&row_scale).map(|(x, r)| x * r).collect();
        // x = C V S⁺ Uᵀ (R b), over the singular values above the cutoff.
        let mut z = vec![0.0; m];
        for k in 0..rank {
            let coef = (0..m).map(|i| u[(i, k)] * b[i]).sum::<f64>() / s[k];
            for (j, zj) in z.iter_mut().enumerate() {
                *zj += coef * v[(j, k)];
            }
        }
        // What is left of R b outside the range of R J C (the null directions of Uᵀ).
        let mut left = b.clone();
        for k in 0..rank {
            let coef = (0..m).map(|i| u[(i, k)] * b[i]).sum::<f64>();
            for (i, li) in left.iter_mut().enumerate() {
                *li -= coef * u[(i, k)];
            }
        }
        let residual = left.iter().map(|x| x * x).sum::<f64>().sqrt();
        for (j, x) in rhs.iter_mut().enumerate() {
            *x = z[j] * col_scale[j];
        }
        // The smallest singular values' vectors: which rows depend on each other, which
        // columns they leave free.
        let significant = |get: &dyn Fn(usize) -> f64| -> Vec<(usize, f64)> {
            let big = (0..m).fold(0.0f64, |acc, i| acc.max(get(i).abs()));
            (0..m)
                .filter(|&i| big > 0.0 && get(i).abs() >= 1e-3 * big)
                .map(|i| (i, get(i) / big))
                .collect()
        };
        let null: Vec<usize> = (rank..m).rev().take(NULL_VECTORS).collect();
        let dependent_rows = null.iter().map(|&k| significant(&|i| u[(i, k)])).collect();
        let free_columns = null.iter().map(|&k| significant(&|j| v[(j, k)])).collect();
        if rhs.iter().all(|x| x.is_finite()) {
            Ok(RankDeficiency {
                rank,
                dependent_rows,
                free_columns,
                residual,
            })
        } else {
            Err(Singular)
        }
    }

    /// The matrix as a dense one (the dense path and tests).
    pub fn to_dense(&self) -> Mat<f64> {
        let mut jm = Mat::<f64>::zeros(self.m, self.m);
        let col_ptr = self.symbolic.col_ptr();
        for c in 0..self.m {
            for k in col_ptr[c]..col_ptr[c + 1] {
                jm[(self.symbolic.row_idx()[k], c)] = self.vals[k];
            }
        }
        jm
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A banded, diagonally weighted test matrix with repeated entries, like a DAE
    /// Jacobian assembled from ∂F/∂y and ∂F/∂y' parts.
    fn banded(m: usize) -> (Vec<(usize, usize)>, Vec<f64>) {
        let mut pattern = Vec::new();
        let mut values = Vec::new();
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        for i in 0..m {
            for j in [i.saturating_sub(2), i, (i + 3).min(m - 1), (i * 7) % m] {
                pattern.push((i, j));
                values.push(next() + if i == j { 4.0 } else { 0.0 });
            }
            pattern.push((i, i)); // a duplicate, summed
            values.push(0.25);
        }
        (pattern, values)
    }

    #[test]
    fn sparse_and_dense_paths_agree() {
        for m in [1, 5, 40, 300] {
            let (pattern, values) = banded(m);
            let rhs: Vec<f64> = (0..m).map(|i| (i as f64).sin() + 1.0).collect();
            let mut x = Vec::new();
            for path in [LinearPath::Dense, LinearPath::Sparse] {
                let mut a = NewtonMatrix::new(m, &pattern, path).expect("analysis");
                a.assemble(values.iter().copied());
                let mut b = rhs.clone();
                a.solve(&mut b).expect("regular");
                // The residual of the solution against the dense matrix is at round-off.
                let jm = a.to_dense();
                for i in 0..m {
                    let r: f64 = (0..m).map(|j| jm[(i, j)] * b[j]).sum::<f64>() - rhs[i];
                    assert!(r.abs() < 1e-12, "m = {m}, {path:?}: residual {r}");
                }
                x.push(b);
            }
            for (i, (d, s)) in x[0].iter().zip(&x[1]).enumerate() {
                let rel = (d - s).abs() / d.abs().max(1e-300);
                assert!(rel < 1e-12, "m = {m}, entry {i}: dense {d}, sparse {s}");
            }
        }
    }

    #[test]
    fn duplicates_are_summed_and_rows_scanned() {
        let pattern = [(0, 0), (0, 0), (1, 0), (1, 1), (0, 1)];
        let mut a = NewtonMatrix::new(2, &pattern, LinearPath::Sparse).expect("analysis");
        a.assemble([1.0, 2.0, -5.0, 0.5, -1.0]);
        let jm = a.to_dense();
        assert_eq!(jm[(0, 0)], 3.0);
        assert_eq!(jm[(0, 1)], -1.0);
        assert_eq!(a.row_max_abs(), vec![3.0, 5.0]);
    }

    #[test]
    fn singular_matrices_are_reported_on_both_paths() {
        // Numerically singular (equal rows) and structurally singular (an empty column).
        type Case<'a> = (&'a [(usize, usize)], &'a [f64]);
        let cases: [Case; 2] = [
            (&[(0, 0), (0, 1), (1, 0), (1, 1)], &[1.0, 1.0, 1.0, 1.0]),
            (&[(0, 0), (1, 0)], &[1.0, 2.0]),
        ];
        for (pattern, values) in cases {
            for path in [LinearPath::Dense, LinearPath::Sparse] {
                let mut a = NewtonMatrix::new(2, pattern, path).expect("analysis");
                a.assemble(values.iter().copied());
                let mut b = vec![1.0, 2.0];
                assert_eq!(a.solve(&mut b), Err(Singular), "{pattern:?} {path:?}");
            }
        }
    }

    #[test]
    fn non_finite_entries_do_not_panic_or_give_a_non_finite_step() {
        // A Jacobian entry can be NaN or inf (sqrt'(0)). NaN spreads into the step, which
        // is refused on both paths; an inf may become a pivot and still give a finite step
        // (as in the dense LU), which is then returned.
        let (pattern, values) = banded(60);
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for path in [LinearPath::Dense, LinearPath::Sparse] {
                let mut a = NewtonMatrix::new(60, &pattern, path).expect("analysis");
                let mut v = values.clone();
                v[17] = bad;
                a.assemble(v);
                let mut b = vec![1.0; 60];
                if a.solve(&mut b).is_ok() {
                    assert!(!bad.is_nan() && b.iter().all(|x| x.is_finite()));
                }
            }
        }
    }

    #[test]
    fn least_squares_gives_the_minimum_norm_solution_of_a_consistent_singular_system() {
        // Rows 0 and 1 are the same equation in different units (x + y = 2, and scaled
        // by 1024, exactly, so the LU meets a zero pivot); row 2 fixes z. The consistent right-hand side has the solution
        // set x + y = 2, z = 3, of least norm x = y = 1.
        let pattern = [(0, 0), (0, 1), (1, 0), (1, 1), (2, 2)];
        let values = [1.0, 1.0, 1024.0, 1024.0, 2.0];
        for path in [LinearPath::Dense, LinearPath::Sparse] {
            let mut a = NewtonMatrix::new(3, &pattern, path).expect("analysis");
            a.assemble(values);
            let mut b = vec![2.0, 2048.0, 6.0];
            assert_eq!(a.solve(&mut b.clone()), Err(Singular));
            let d = a.solve_least_squares(&mut b).expect("least squares");
            assert_eq!(d.rank, 2);
            for (x, e) in b.iter().zip([1.0, 1.0, 3.0]) {
                assert!((x - e).abs() < 1e-12, "{b:?}");
            }
            assert!(d.residual < 1e-12, "consistent: residual {}", d.residual);
            // The dependent rows are 0 and 1; the free direction is x - y.
            let rows: Vec<usize> = d.dependent_rows[0].iter().map(|r| r.0).collect();
            assert_eq!(rows, vec![0, 1]);
            let cols = &d.free_columns[0];
            assert_eq!(cols.len(), 2);
            assert!((cols[0].1 + cols[1].1).abs() < 1e-12, "{cols:?}");
        }
    }

    #[test]
    fn least_squares_measures_an_inconsistent_right_hand_side() {
        // x + y = 1 and 2x + 2y = 3 contradict each other: the scaled rows (x + y = 1,
        // x + y = 1.5) miss by 0.5, of which the least-squares residual is 0.5/sqrt(2).
        let pattern = [(0, 0), (0, 1), (1, 0), (1, 1)];
        let mut a = NewtonMatrix::new(2, &pattern, LinearPath::Dense).expect("analysis");
        a.assemble([1.0, 1.0, 2.0, 2.0]);
        let mut b = vec![1.0, 3.0];
        let d = a.solve_least_squares(&mut b).expect("least squares");
        assert_eq!(d.rank, 1);
        assert!(
            (d.residual - 0.5 / 2f64.sqrt()).abs() < 1e-12,
            "{}",
            d.residual
        );
        // The least-squares point: x = y = 0.625 (x + y = 1.25, the mean).
        assert!(
            (b[0] - 0.625).abs() < 1e-12 && (b[1] - 0.625).abs() < 1e-12,
            "{b:?}"
        );
    }

    #[test]
    fn out_of_range_entries_are_refused() {
        assert!(NewtonMatrix::new(2, &[(0, 2)], LinearPath::Sparse).is_err());
    }
}
