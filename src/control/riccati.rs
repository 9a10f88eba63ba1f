//! The continuous algebraic Riccati equation (CARE)
//!
//! ```text
//! AᵀP + PA − P B R⁻¹ Bᵀ P + Q = 0          (thesis eq. 5.11)
//! ```
//!
//! and the LQR gain K = R⁻¹BᵀP (u = −K x, thesis eq. 5.12) built on it.
//!
//! # Method
//!
//! The stabilising solution spans the stable invariant subspace of the Hamiltonian
//! H = [A, −S; −Q, −Aᵀ] (S = BR⁻¹Bᵀ): H [I; P] = [I; P] (A − SP). The textbook way to get
//! that subspace is an ordered real Schur form, but faer 0.24 keeps its Schur reordering
//! (`schur_swap`) private, so this uses the other well-established route, which needs only
//! LU factorisations:
//!
//! 1. **Matrix sign function** of H by the Newton iteration Z ← (Z/c + c Z⁻¹)/2 with
//!    determinant scaling c = |det Z|^{1/2n} (Byers 1987; Higham, *Functions of Matrices*,
//!    ch. 5). With W = sign(H), (W + I)[I; P] = 0, so P solves the overdetermined system
//!    [W₁₂; W₂₂ + I] P = −[W₁₁ + I; W₂₁], taken by least squares (QR).
//! 2. **Newton–Kleinman refinement** in correction form: with A_c = A − SP solve
//!    A_cᵀΔ + ΔA_c = −Res(P) and set P ← P + Δ, while the residual falls by at least half
//!    per step. The sign
//!    function gives P to about cond·ε; one or two Newton steps (quadratically convergent
//!    from a stabilising start, which the sign function provides) take the residual to
//!    rounding level. Each Lyapunov equation is solved by the sign function too (the
//!    coupled iteration of Roberts 1971 on [A_cᵀ, Res; 0, −A_c]).
//!
//! Before iterating, the problem is checked: (A, B) must be stabilisable (PBH test:
//! every uncontrollable mode strictly stable) and H must have no eigenvalues on the
//! imaginary axis (that happens when a mode on the axis is uncontrollable or not
//! weighted by Q). After, P is symmetrised, the residual is checked and A − SP must be
//! stable.

use super::eigen::{eigenvalues, Mode};
use super::structure::controllability;
use super::util::{
    balance, check_finite, check_shape, check_square, fro, hcat, scale, symmetrise, transpose,
    vcat, EPS,
};
use super::{ControlError, ControlErrorKind, Result, StateSpace};
use faer::linalg::solvers::{DenseSolveCore, Llt, Solve, SolveLstsq};
use faer::{c64, Mat, Side};

/// A solution of the CARE with evidence of its accuracy.
#[derive(Debug, Clone)]
pub struct CareSolution {
    /// The stabilising solution P = Pᵀ ⪰ 0.
    pub p: Mat<f64>,
    /// ‖AᵀP + PA − PSP + Q‖_F / ‖Q‖_F (relative to the largest term when Q = 0).
    pub residual: f64,
    /// ‖AᵀP + PA − PSP + Q‖_F / (‖Q‖_F + ‖AᵀP + PA‖_F + ‖PSP‖_F): the backward-error-like
    /// measure the acceptance test uses (≤ [`CARE_ACCEPT`]).
    pub scaled_residual: f64,
    /// Newton iterations of the Hamiltonian sign function.
    pub sign_iterations: usize,
    /// Newton–Kleinman refinement steps that were accepted.
    pub newton_steps: usize,
}

/// Largest accepted `scaled_residual`. Rounding leaves about n·ε·cond; refinement normally
/// reaches 1e-15, so anything above 1e-9 means the solution cannot be trusted.
pub const CARE_ACCEPT: f64 = 1e-9;

const MAX_SIGN_ITERATIONS: usize = 100;
const MAX_NEWTON_STEPS: usize = 10;

/// Solves AᵀP + PA − PBR⁻¹BᵀP + Q = 0 for the stabilising P (see the module docs).
///
/// Q must be symmetric positive semidefinite and R symmetric positive definite (checked).
pub fn care(a: &Mat<f64>, b: &Mat<f64>, q: &Mat<f64>, r: &Mat<f64>) -> Result<CareSolution> {
    check_square("A", a)?;
    let (n, m) = (a.nrows(), b.ncols());
    check_shape("B", b, n, m)?;
    check_shape("Q", q, n, n)?;
    check_shape("R", r, m, m)?;
    let q = check_symmetric_psd("Q", q, false)?;
    let r = check_symmetric_psd("R", r, true)?;
    if n == 0 {
        return Ok(CareSolution {
            p: Mat::zeros(0, 0),
            residual: 0.0,
            scaled_residual: 0.0,
            sign_iterations: 0,
            newton_steps: 0,
        });
    }
    let problem = Problem::new(a, b, &q, &r)?;
    let s = symmetrise(&(b * &problem.r_inverse_times(&transpose(b))?));

    check_stabilisable(a, b)?;
    let h = vcat(
        &hcat(a, &scale(-1.0, &s)),
        &hcat(&scale(-1.0, &q), &scale(-1.0, &transpose(a))),
    );
    check_hamiltonian(&h)?;

    // The sign function of the balanced H (D⁻¹ H D, D diagonal powers of 2), mapped
    // back: sign(H) = D sign(D⁻¹ H D) D⁻¹. With Q = 1e5 I next to unit S the unbalanced
    // iterates looked singular to the pivot test (thesis Fig. 5.3's q = 1e5).
    let (hb, d) = balance(&h);
    let (wb, sign_iterations) = sign_function(&hb, "the Hamiltonian")?;
    let w = Mat::from_fn(wb.nrows(), wb.ncols(), |i, j| d[i] * wb[(i, j)] / d[j]);
    let mut p = subspace_solution(&w, n)?;

    // Newton–Kleinman refinement while the residual falls.
    let mut res = problem.residual(&p)?;
    let mut newton_steps = 0;
    for _ in 0..MAX_NEWTON_STEPS {
        if res.scaled <= 4.0 * EPS {
            break;
        }
        let ac = problem.closed_loop(&p)?;
        if max_real_part(&ac)? >= 0.0 {
            break;
        }
        let delta = match lyapunov_sign(&transpose(&ac), &res.matrix) {
            Ok((delta, _)) => delta,
            Err(_) => break,
        };
        let candidate = symmetrise(&(&p + &delta));
        let next = problem.residual(&candidate)?;
        if next.scaled.is_nan() || next.scaled >= res.scaled {
            break;
        }
        // Newton converges quadratically; once a step gains less than a factor 2 the
        // residual is at its rounding floor.
        let stalled = next.scaled > 0.5 * res.scaled;
        p = candidate;
        res = next;
        newton_steps += 1;
        if stalled {
            break;
        }
    }

    if res.scaled.is_nan() || res.scaled > CARE_ACCEPT {
        return Err(ControlError::new(
            ControlErrorKind::NoConvergence,
            format!(
                "the Riccati solution failed its residual check (relative residual {:.3e} > \
                 {CARE_ACCEPT:.0e}); the problem is too ill-conditioned (try scaling the \
                 states or other weights)",
                res.scaled
            ),
        ));
    }
    let closed = max_real_part(&problem.closed_loop(&p)?)?;
    if closed >= 0.0 {
        return Err(ControlError::new(
            ControlErrorKind::NotStabilisable,
            format!(
                "the Riccati solution does not stabilise the system (closed-loop max Re λ = \
                 {closed:.6e})"
            ),
        ));
    }
    Ok(CareSolution {
        p,
        residual: res.relative_to_q,
        scaled_residual: res.scaled,
        sign_iterations,
        newton_steps,
    })
}

/// Solves the Lyapunov equation AᵀX + XA + Q = 0 for a stable (Hurwitz) A, by the
/// sign-function iteration. The result is symmetrised when Q is symmetric.
pub fn lyapunov(a: &Mat<f64>, q: &Mat<f64>) -> Result<Mat<f64>> {
    check_square("A", a)?;
    check_shape("Q", q, a.nrows(), a.nrows())?;
    if a.nrows() == 0 {
        return Ok(Mat::zeros(0, 0));
    }
    let worst = max_real_part(a)?;
    if worst >= 0.0 {
        return Err(ControlError::invalid(format!(
            "the Lyapunov solver needs a stable A, but max Re λ(A) = {worst:.6e}"
        )));
    }
    let (x, _) = lyapunov_sign(&transpose(a), q)?;
    let symmetric = fro(&(q - transpose(q))) <= 1e-14 * fro(q);
    Ok(if symmetric { symmetrise(&x) } else { x })
}

/// Result of an LQR design.
#[derive(Debug, Clone)]
pub struct Lqr {
    /// u = −K x; columns in the order of the states.
    pub k: Mat<f64>,
    pub p: Mat<f64>,
    /// Eigenvalues of A − BK, sorted by decreasing real part.
    pub closed_loop_eigenvalues: Vec<c64>,
    /// The weights used.
    pub q: Mat<f64>,
    pub r: Mat<f64>,
    /// See [`CareSolution::residual`] and [`CareSolution::scaled_residual`].
    pub residual: f64,
    pub scaled_residual: f64,
}

impl Lqr {
    pub fn closed_loop_modes(&self) -> Vec<Mode> {
        self.closed_loop_eigenvalues
            .iter()
            .map(|&l| Mode::from_eigenvalue(l))
            .collect()
    }
}

/// LQR gain for ẋ = Ax + Bu minimising ∫ xᵀQx + uᵀRu dt (thesis eq. 5.4).
pub fn lqr(a: &Mat<f64>, b: &Mat<f64>, q: &Mat<f64>, r: &Mat<f64>) -> Result<Lqr> {
    let sol = care(a, b, q, r)?;
    let r_sym = symmetrise(r);
    let k = Problem::new(a, b, q, &r_sym)?.gain(&sol.p)?;
    let closed_loop_eigenvalues = eigenvalues(&(a - b * &k))?;
    Ok(Lqr {
        k,
        p: sol.p,
        closed_loop_eigenvalues,
        q: symmetrise(q),
        r: r_sym,
        residual: sol.residual,
        scaled_residual: sol.scaled_residual,
    })
}

/// How Q and R are chosen (the `oleo lqr` options).
#[derive(Debug, Clone)]
pub enum Weights {
    /// Q = q·I, R = r·I (q ≥ 0, r > 0).
    Scalar { q: f64, r: f64 },
    /// Q and R given in full.
    Matrices { q: Mat<f64>, r: Mat<f64> },
    /// Bryson's rule from the largest acceptable value of named states and inputs; see
    /// [`bryson_weights`].
    Bryson {
        x_max: Vec<(String, f64)>,
        u_max: Vec<(String, f64)>,
    },
}

impl Weights {
    /// The (Q, R) these weights give for `ss`.
    pub fn matrices(&self, ss: &StateSpace) -> Result<(Mat<f64>, Mat<f64>)> {
        let (n, m) = (ss.n_states(), ss.n_inputs());
        match self {
            Weights::Scalar { q, r } => {
                if !(q.is_finite() && *q >= 0.0) {
                    return Err(ControlError::invalid(format!(
                        "q = {q} must be finite and ≥ 0"
                    )));
                }
                if !(r.is_finite() && *r > 0.0) {
                    return Err(ControlError::invalid(format!(
                        "r = {r} must be finite and > 0"
                    )));
                }
                Ok((
                    scale(*q, &Mat::identity(n, n)),
                    scale(*r, &Mat::identity(m, m)),
                ))
            }
            Weights::Matrices { q, r } => Ok((q.clone(), r.clone())),
            Weights::Bryson { x_max, u_max } => {
                bryson_weights(&ss.states, &ss.inputs, x_max, u_max)
            }
        }
    }
}

/// LQR for a named system with the given weights.
pub fn lqr_for(ss: &StateSpace, weights: &Weights) -> Result<Lqr> {
    ss.validate()?;
    let (q, r) = weights.matrices(ss)?;
    lqr(&ss.a, &ss.b, &q, &r)
}

/// Bryson's rule (thesis eqs. 5.13–5.14 with q_i = r_j = 1): Q_ii = 1/x_i,max²,
/// R_jj = 1/u_j,max², diagonal.
///
/// Signals not named: a state without a stated limit gets weight 0 (its x_max is ∞: the
/// design does not care how far it moves); an input without one gets R_jj = 1, which is
/// what the thesis does ("without controlled input constraint, R keeps as a constant 1")
/// and keeps R positive definite. A zero state weight leaves a mode on the imaginary axis
/// unweighted, which [`care`] reports; name such states then.
pub fn bryson_weights(
    states: &[String],
    inputs: &[String],
    x_max: &[(String, f64)],
    u_max: &[(String, f64)],
) -> Result<(Mat<f64>, Mat<f64>)> {
    let q = bryson_diagonal("state", states, x_max, 0.0)?;
    let r = bryson_diagonal("input", inputs, u_max, 1.0)?;
    Ok((q, r))
}

fn bryson_diagonal(
    what: &str,
    names: &[String],
    limits: &[(String, f64)],
    default: f64,
) -> Result<Mat<f64>> {
    let n = names.len();
    let mut diag = vec![None; n];
    for (name, max) in limits {
        let i = names.iter().position(|s| s == name).ok_or_else(|| {
            ControlError::invalid(format!(
                "Bryson's rule names `{name}`, which is not a {what}; the {what}s are: {}",
                names.join(", ")
            ))
        })?;
        if !(max.is_finite() && *max > 0.0) {
            return Err(ControlError::invalid(format!(
                "the limit of {what} `{name}` is {max}; Bryson's rule needs a finite value > 0"
            )));
        }
        if diag[i].is_some() {
            return Err(ControlError::invalid(format!(
                "{what} `{name}` is given two Bryson limits"
            )));
        }
        diag[i] = Some(1.0 / (max * max));
    }
    Ok(Mat::from_fn(n, n, |i, j| {
        if i == j {
            diag[i].unwrap_or(default)
        } else {
            0.0
        }
    }))
}

// ----------------------------------------------------------------------------------------

/// Checks symmetry (‖M − Mᵀ‖_F ≤ 1e-12 ‖M‖_F) and semidefiniteness (every eigenvalue ≥
/// −1e-12 · the largest |eigenvalue|), or definiteness (Cholesky succeeds) when `definite`.
/// Returns the symmetrised matrix.
fn check_symmetric_psd(what: &str, m: &Mat<f64>, definite: bool) -> Result<Mat<f64>> {
    let n = m.nrows();
    if fro(&(m - transpose(m))) > 1e-12 * fro(m) {
        return Err(ControlError::invalid(format!("{what} must be symmetric")));
    }
    let sym = symmetrise(m);
    if n == 0 {
        return Ok(sym);
    }
    if definite {
        if sym.llt(Side::Lower).is_err() {
            return Err(ControlError::invalid(format!(
                "{what} must be positive definite"
            )));
        }
    } else {
        let ev = sym
            .self_adjoint_eigenvalues(Side::Lower)
            .map_err(|_| super::util::no_convergence("symmetric eigen solver"))?;
        let big = ev.iter().map(|x| x.abs()).fold(0.0, f64::max);
        if let Some(low) = ev.iter().copied().find(|&x| x < -1e-12 * big) {
            return Err(ControlError::invalid(format!(
                "{what} must be positive semidefinite, but has the eigenvalue {low:.6e}"
            )));
        }
    }
    Ok(sym)
}

/// The data of one CARE, with R's Cholesky factor, and the products that must be formed
/// in a careful order: P S P is computed as (PB) R⁻¹ (PB)ᵀ and A − SP as A − B K, never
/// through S = BR⁻¹Bᵀ. With cheap control (R small) S is large and P S is formed with
/// cancellation in every entry; (P S) P then leaves a rounding error ‖P‖²‖S‖ε that can
/// exceed the true residual by 10⁴ and stalls the Newton refinement.
struct Problem<'a> {
    a: &'a Mat<f64>,
    b: &'a Mat<f64>,
    q: &'a Mat<f64>,
    r: Llt<f64>,
}

impl<'a> Problem<'a> {
    fn new(a: &'a Mat<f64>, b: &'a Mat<f64>, q: &'a Mat<f64>, r: &Mat<f64>) -> Result<Self> {
        let r = r
            .llt(Side::Lower)
            .map_err(|_| ControlError::invalid("R must be positive definite"))?;
        Ok(Problem { a, b, q, r })
    }

    /// R⁻¹ M through the Cholesky factor.
    fn r_inverse_times(&self, rhs: &Mat<f64>) -> Result<Mat<f64>> {
        let x = self.r.solve(rhs);
        check_finite("R⁻¹Bᵀ", &x)?;
        Ok(x)
    }

    /// K = R⁻¹ (Bᵀ P).
    fn gain(&self, p: &Mat<f64>) -> Result<Mat<f64>> {
        self.r_inverse_times(&(self.b.transpose() * p))
    }

    /// A − B K.
    fn closed_loop(&self, p: &Mat<f64>) -> Result<Mat<f64>> {
        Ok(self.a - self.b * self.gain(p)?)
    }

    fn residual(&self, p: &Mat<f64>) -> Result<Residual> {
        let linear = self.a.transpose() * p + p * self.a;
        let pb = p * self.b;
        let quadratic = &pb * self.r_inverse_times(&transpose(&pb))?;
        let matrix = symmetrise(&(&linear - &quadratic + self.q));
        let norm = fro(&matrix);
        let (nq, nl, nquad) = (fro(self.q), fro(&linear), fro(&quadratic));
        let denominator = nq + nl + nquad;
        let scaled = if denominator > 0.0 {
            norm / denominator
        } else {
            0.0
        };
        let relative_to_q = if nq > 0.0 {
            norm / nq
        } else if denominator > 0.0 {
            norm / nl.max(nquad)
        } else {
            0.0
        };
        Ok(Residual {
            matrix,
            relative_to_q,
            scaled,
        })
    }
}

fn check_stabilisable(a: &Mat<f64>, b: &Mat<f64>) -> Result<()> {
    let test = controllability(a, b)?;
    let bad: Vec<String> = test
        .deficient_modes()
        .iter()
        .filter(|m| m.mode.real >= 0.0)
        .map(|m| format!("{:.6e}{:+.6e}i", m.mode.real, m.mode.imag))
        .collect();
    if bad.is_empty() {
        Ok(())
    } else {
        Err(ControlError::new(
            ControlErrorKind::NotStabilisable,
            format!(
                "(A, B) is not stabilisable: the mode(s) {} are not stable and the inputs \
                 cannot move them (PBH test), so no LQR gain exists",
                bad.join(", ")
            ),
        ))
    }
}

/// A Hamiltonian's eigenvalues come in pairs ±μ; when μ is on the imaginary axis the pair
/// is a double eigenvalue, which the eigen solver moves by O(√ε ‖H‖). Eigenvalues within
/// √ε ‖H‖_F of the axis are therefore treated as on it, with H diagonally balanced first
/// (same eigenvalues): with R = 1/u_max² from Bryson's rule, S = BR⁻¹Bᵀ can be 10⁶ times
/// larger than A, and the unbalanced norm would flag well-damped closed loops.
fn check_hamiltonian(h: &Mat<f64>) -> Result<()> {
    let (h, _) = balance(h);
    let h = &h;
    let tol = EPS.sqrt() * fro(h);
    let on_axis: Vec<String> = eigenvalues(h)?
        .iter()
        .filter(|l| l.re.abs() <= tol && l.im >= 0.0)
        .map(|l| format!("{:.6e}{:+.6e}i", l.re, l.im))
        .collect();
    if on_axis.is_empty() {
        Ok(())
    } else {
        Err(ControlError::new(
            ControlErrorKind::ImaginaryAxis,
            format!(
                "the Hamiltonian has eigenvalue(s) {} on the imaginary axis, so the Riccati \
                 equation has no stabilising solution: a mode on (or within {tol:.1e} of) the \
                 axis is uncontrollable or not weighted by Q; give its states a weight",
                on_axis.join(", ")
            ),
        ))
    }
}

/// Inverse via LU plus |det|^{1/n} from the pivots (in logarithms, so it cannot overflow).
fn inverse_with_det_scale(z: &Mat<f64>, what: &str) -> Result<(Mat<f64>, f64)> {
    let n = z.nrows();
    let lu = z.partial_piv_lu();
    let u = lu.U();
    let mut log_det = 0.0;
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for i in 0..n {
        let d = u[(i, i)].abs();
        lo = lo.min(d);
        hi = hi.max(d);
        log_det += d.ln();
    }
    if hi == 0.0 || lo <= n as f64 * EPS * hi {
        return Err(ControlError::new(
            ControlErrorKind::ImaginaryAxis,
            format!(
                "{what} became singular in the sign-function iteration (an eigenvalue on the \
                 imaginary axis)"
            ),
        ));
    }
    let inv = lu.inverse();
    check_finite(what, &inv)?;
    Ok((inv, (log_det / n as f64).exp()))
}

/// Matrix sign function by the scaled Newton iteration. Determinant scaling is used until
/// the iterates change by less than 1e-2 (then c = 1 for the quadratic end phase); the
/// iteration stops when the relative change is below 1e-14 or stops decreasing once below
/// 1e-8 (rounding floor).
fn sign_function(h: &Mat<f64>, what: &str) -> Result<(Mat<f64>, usize)> {
    let mut z = h.clone();
    let mut scaling = true;
    let mut previous = f64::INFINITY;
    for k in 1..=MAX_SIGN_ITERATIONS {
        let (inv, det_scale) = inverse_with_det_scale(&z, what)?;
        let c = if scaling { det_scale } else { 1.0 };
        let next = Mat::from_fn(z.nrows(), z.ncols(), |i, j| {
            0.5 * (z[(i, j)] / c + c * inv[(i, j)])
        });
        let change = fro(&(&next - &z)) / fro(&next);
        z = next;
        if change < 1e-2 {
            scaling = false;
        }
        if change <= 1e-14 || (change < 1e-8 && change >= previous) {
            return Ok((z, k));
        }
        previous = change;
    }
    Err(super::util::no_convergence(&format!(
        "the sign-function iteration on {what}"
    )))
}

/// P from W = sign(H): least-squares solution of [W₁₂; W₂₂ + I] P = −[W₁₁ + I; W₂₁].
fn subspace_solution(w: &Mat<f64>, n: usize) -> Result<Mat<f64>> {
    let lhs = Mat::from_fn(2 * n, n, |i, j| {
        w[(i, n + j)] + if i == n + j { 1.0 } else { 0.0 }
    });
    let rhs = Mat::from_fn(2 * n, n, |i, j| {
        -(w[(i, j)] + if i == j { 1.0 } else { 0.0 })
    });
    let qr = lhs.qr();
    let r = qr.R();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for i in 0..n {
        lo = lo.min(r[(i, i)].abs());
        hi = hi.max(r[(i, i)].abs());
    }
    if hi == 0.0 || lo <= 2.0 * n as f64 * EPS * hi {
        return Err(ControlError::new(
            ControlErrorKind::NotStabilisable,
            "the stable invariant subspace of the Hamiltonian is not a graph [I; P] \
             ((A, B) is not stabilisable to working precision)",
        ));
    }
    let p = qr.solve_lstsq(&rhs);
    check_finite("P", &p)?;
    Ok(symmetrise(&p))
}

struct Residual {
    matrix: Mat<f64>,
    relative_to_q: f64,
    scaled: f64,
}

fn max_real_part(m: &Mat<f64>) -> Result<f64> {
    Ok(eigenvalues(m)?
        .iter()
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max))
}

/// Solves E X + X Eᵀ + C = 0 for stable E (here E = A_cᵀ) by the sign function of
/// [E, C; 0, −Eᵀ], whose (1,2) block converges to 2X; only the blocks are iterated:
/// E ← (E/c + cE⁻¹)/2, C ← (C/c + c E⁻¹ C E⁻ᵀ)/2, with c = |det E|^{1/n}.
fn lyapunov_sign(e: &Mat<f64>, c0: &Mat<f64>) -> Result<(Mat<f64>, usize)> {
    let n = e.nrows();
    let mut e = e.clone();
    let mut c = c0.clone();
    let mut scaling = true;
    let mut previous = f64::INFINITY;
    for k in 1..=MAX_SIGN_ITERATIONS {
        let (inv, det_scale) = inverse_with_det_scale(&e, "the Lyapunov operator")?;
        let s = if scaling { det_scale } else { 1.0 };
        let next_e = Mat::from_fn(n, n, |i, j| 0.5 * (e[(i, j)] / s + s * inv[(i, j)]));
        let sandwich = &inv * &c * inv.transpose();
        let next_c = Mat::from_fn(n, n, |i, j| 0.5 * (c[(i, j)] / s + s * sandwich[(i, j)]));
        let change = fro(&(&next_e - &e)) / fro(&next_e);
        e = next_e;
        c = next_c;
        if change < 1e-2 {
            scaling = false;
        }
        if change <= 1e-14 || (change < 1e-8 && change >= previous) {
            return Ok((scale(0.5, &c), k));
        }
        previous = change;
    }
    Err(super::util::no_convergence(
        "the sign-function iteration for the Lyapunov equation",
    ))
}
