//! Newton steps on a square system with a fixed sparsity pattern: the consistent
//! initialisation and the projection of output rows onto the equations.
//!
//! The pattern `(row, col)` is given once and the values come in the same order at every
//! iteration (duplicates are summed). Large systems use faer's sparse LU, with the
//! symbolic analysis (fill-reducing column order, elimination tree) done once for the
//! pattern; a dense matrix of 1e4 unknowns is 800 MB and its LU minutes. Small systems are
//! solved dense, which is faster below [`DENSE_MAX`].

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
    fn out_of_range_entries_are_refused() {
        assert!(NewtonMatrix::new(2, &[(0, 2)], LinearPath::Sparse).is_err());
    }
}
