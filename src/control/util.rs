//! Small dense-matrix helpers shared by the control modules. faer panics on shape
//! mismatches and may loop or return NaN on non-finite input, so every public function
//! checks its arguments with these before calling faer.

use super::{ControlError, ControlErrorKind, Result};
use faer::linalg::solvers::{DenseSolveCore, PartialPivLu, Solve};
use faer::{c64, Mat};

/// Machine epsilon of f64.
pub(crate) const EPS: f64 = f64::EPSILON;

pub(crate) fn check_finite(what: &str, m: &Mat<f64>) -> Result<()> {
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            if !m[(i, j)].is_finite() {
                return Err(ControlError::invalid(format!(
                    "{what}[{}, {}] = {} is not finite",
                    i + 1,
                    j + 1,
                    m[(i, j)]
                )));
            }
        }
    }
    Ok(())
}

pub(crate) fn check_square(what: &str, m: &Mat<f64>) -> Result<()> {
    if m.nrows() != m.ncols() {
        return Err(ControlError::invalid(format!(
            "{what} must be square but is {}×{}",
            m.nrows(),
            m.ncols()
        )));
    }
    check_finite(what, m)
}

pub(crate) fn check_shape(what: &str, m: &Mat<f64>, rows: usize, cols: usize) -> Result<()> {
    if m.nrows() != rows || m.ncols() != cols {
        return Err(ControlError::invalid(format!(
            "{what} is {}×{} but must be {rows}×{cols}",
            m.nrows(),
            m.ncols()
        )));
    }
    check_finite(what, m)
}

/// Frobenius norm.
pub(crate) fn fro(m: &Mat<f64>) -> f64 {
    if m.nrows() == 0 || m.ncols() == 0 {
        0.0
    } else {
        m.norm_l2()
    }
}

pub(crate) fn transpose(m: &Mat<f64>) -> Mat<f64> {
    m.transpose().to_owned()
}

pub(crate) fn scale(s: f64, m: &Mat<f64>) -> Mat<f64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| s * m[(i, j)])
}

/// (M + Mᵀ)/2: Riccati and Lyapunov solutions are symmetric in exact arithmetic.
pub(crate) fn symmetrise(m: &Mat<f64>) -> Mat<f64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| 0.5 * (m[(i, j)] + m[(j, i)]))
}

pub(crate) fn to_complex(m: &Mat<f64>) -> Mat<c64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| c64::new(m[(i, j)], 0.0))
}

/// Horizontal concatenation [X Y].
pub(crate) fn hcat(x: &Mat<f64>, y: &Mat<f64>) -> Mat<f64> {
    let n = x.ncols();
    Mat::from_fn(x.nrows(), n + y.ncols(), |i, j| {
        if j < n {
            x[(i, j)]
        } else {
            y[(i, j - n)]
        }
    })
}

/// Vertical concatenation [X; Y].
pub(crate) fn vcat(x: &Mat<f64>, y: &Mat<f64>) -> Mat<f64> {
    let n = x.nrows();
    Mat::from_fn(n + y.nrows(), x.ncols(), |i, j| {
        if i < n {
            x[(i, j)]
        } else {
            y[(i - n, j)]
        }
    })
}

/// Singular values (non-increasing); empty for a matrix with no rows or columns.
pub(crate) fn singular_values(m: &Mat<f64>) -> Result<Vec<f64>> {
    if m.nrows() == 0 || m.ncols() == 0 {
        return Ok(Vec::new());
    }
    m.singular_values().map_err(|_| no_convergence("SVD"))
}

pub(crate) fn singular_values_c(m: &Mat<c64>) -> Result<Vec<f64>> {
    if m.nrows() == 0 || m.ncols() == 0 {
        return Ok(Vec::new());
    }
    m.singular_values()
        .map_err(|_| no_convergence("complex SVD"))
}

/// The rank tolerance used throughout: max(rows, cols) · ε · σ_max (as NumPy's
/// `matrix_rank` and MATLAB's `rank`).
pub(crate) fn rank_tolerance(rows: usize, cols: usize, sigma_max: f64) -> f64 {
    rows.max(cols) as f64 * EPS * sigma_max
}

/// Moore–Penrose pseudo-inverse from the thin SVD, dropping singular values at or below
/// [`rank_tolerance`]. Returns the pseudo-inverse and the numerical rank.
pub(crate) fn pinv(m: &Mat<f64>) -> Result<(Mat<f64>, usize)> {
    let (r, c) = (m.nrows(), m.ncols());
    if r == 0 || c == 0 {
        return Ok((Mat::zeros(c, r), 0));
    }
    let svd = m.thin_svd().map_err(|_| no_convergence("SVD"))?;
    let s = svd.S().column_vector();
    let k = s.nrows();
    let sigma_max = if k > 0 { s[0] } else { 0.0 };
    let tol = rank_tolerance(r, c, sigma_max);
    let (u, v) = (svd.U(), svd.V());
    let mut out = Mat::<f64>::zeros(c, r);
    let mut rank = 0;
    for l in 0..k {
        if s[l] <= tol || s[l] == 0.0 {
            continue;
        }
        rank += 1;
        let inv = 1.0 / s[l];
        for j in 0..r {
            let ujl = u[(j, l)] * inv;
            for i in 0..c {
                out[(i, j)] += v[(i, l)] * ujl;
            }
        }
    }
    Ok((out, rank))
}

/// Orthonormal basis of the null space of `m` (columns), from the full SVD with the
/// standard rank tolerance.
pub(crate) fn null_space(m: &Mat<f64>) -> Result<Mat<f64>> {
    let n = m.ncols();
    if m.nrows() == 0 {
        return Ok(Mat::identity(n, n));
    }
    let svd = m.svd().map_err(|_| no_convergence("SVD"))?;
    let s = svd.S().column_vector();
    let sigma_max = if s.nrows() > 0 { s[0] } else { 0.0 };
    let tol = rank_tolerance(m.nrows(), n, sigma_max);
    let rank = (0..s.nrows()).filter(|&l| s[l] > tol).count();
    let v = svd.V();
    Ok(Mat::from_fn(n, n - rank, |i, j| v[(i, rank + j)]))
}

/// Partially pivoted LU, refusing matrices whose pivots show them to be numerically
/// singular (smallest/largest |pivot| ≤ n·ε).
fn checked_lu(what: &str, m: &Mat<f64>) -> Result<PartialPivLu<f64>> {
    let n = m.nrows();
    let lu = m.partial_piv_lu();
    let u = lu.U();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for i in 0..n {
        let p = u[(i, i)].abs();
        lo = lo.min(p);
        hi = hi.max(p);
    }
    if hi == 0.0 || lo <= n as f64 * EPS * hi {
        return Err(singular(what));
    }
    Ok(lu)
}

fn singular(what: &str) -> ControlError {
    ControlError::new(
        ControlErrorKind::Singular,
        format!("{what} is singular to working precision"),
    )
}

/// Inverse through [`checked_lu`], also refusing a non-finite result.
pub(crate) fn inverse(what: &str, m: &Mat<f64>) -> Result<Mat<f64>> {
    if m.nrows() == 0 {
        return Ok(Mat::zeros(0, 0));
    }
    let inv = checked_lu(what, m)?.inverse();
    check_finite(what, &inv).map_err(|_| singular(what))?;
    Ok(inv)
}

/// Solves M X = R for square M through [`checked_lu`].
pub(crate) fn solve(what: &str, m: &Mat<f64>, rhs: &Mat<f64>) -> Result<Mat<f64>> {
    if m.nrows() == 0 {
        return Ok(Mat::zeros(0, rhs.ncols()));
    }
    let x = checked_lu(what, m)?.solve(rhs);
    check_finite(what, &x).map_err(|_| singular(what))?;
    Ok(x)
}

/// Eigenvalues of `m`, balanced first: faer's solver does not balance, and on a badly
/// scaled matrix (a hydraulic gear: 1e9 Pa/rad next to 1e-4 m2) it loses digits that
/// LAPACK's `geev` keeps (5e-5 relative on a shimmy pair, seen in tests/shimmy_study.rs).
pub(crate) fn eigenvalues_of(what: &str, m: &Mat<f64>) -> Result<Vec<c64>> {
    if m.nrows() == 0 {
        return Ok(Vec::new());
    }
    let (balanced, _) = balance(m);
    balanced
        .eigenvalues()
        .map_err(|_| no_convergence(&format!("eigenvalue solver on {what}")))
}

pub(crate) fn no_convergence(what: &str) -> ControlError {
    ControlError::new(
        ControlErrorKind::NoConvergence,
        format!("{what} did not converge"),
    )
}

/// Diagonal balancing (Parlett & Reinsch, as LAPACK's `gebal` without permutations):
/// returns d with D⁻¹ A D, D = diag(d), having rows and columns of similar norm. The
/// factors are powers of 2, so the similarity is exact in floating point. Solves with
/// jωI − A of badly scaled models (stiffness 1e4 next to unit masses, positions next to
/// velocities) are then far better conditioned.
pub(crate) fn balance(a: &Mat<f64>) -> (Mat<f64>, Vec<f64>) {
    let n = a.nrows();
    let mut m = a.clone();
    let mut d = vec![1.0; n];
    for _sweep in 0..100 {
        let mut done = true;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in 0..n {
                if j != i {
                    c += m[(j, i)].abs();
                    r += m[(i, j)].abs();
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            while c < r / 2.0 {
                f *= 2.0;
                c *= 4.0;
            }
            while c > r * 2.0 {
                f /= 2.0;
                c /= 4.0;
            }
            if (c + r) / f < 0.95 * s {
                done = false;
                d[i] *= f;
                for j in 0..n {
                    m[(i, j)] /= f;
                    m[(j, i)] *= f;
                }
            }
        }
        if done {
            break;
        }
    }
    (m, d)
}
