//! Somieski's shimmy model (`models/ShimmySomieski.mo`) written by hand in Rust: the
//! baseline oleo's compiled tapes and `oleo simulate` are measured against
//! (BENCHMARKS.md). Shared by `benches/tape.rs`, `benches/simulate.rs` and
//! `examples/somieski_ida.rs` through `#[path]`.
//!
//! Two forms:
//! - [`Ode3`]: what one would write by hand for IDA, the 3-state ODE
//!   `x' = f(x)` as `F = x' - f(x)` with an analytic dense Jacobian (the practical limit).
//! - [`dae10_residual`] / [`dae10_iteration_matrix`]: the same 10 equations oleo
//!   integrates (states psi, omega, y and the 7 algebraic variables), in the model's
//!   equation order and `lhs - rhs` form, for a like-for-like residual/Jacobian timing
//!   against the tape.

#![allow(dead_code)]

use oleo::solve::ida::{
    AbsTol, DaeSystem, Ida, IdaError, IdaOptions, JacobianSink, LinearSolver, ResidualError, Step,
    TaskMode,
};

/// Parameters (the model's defaults, Table 2.1).
#[derive(Clone, Copy, Debug)]
pub struct Params {
    pub a: f64,
    pub e: f64,
    pub i_z: f64,
    pub f_z: f64,
    pub c: f64,
    pub k: f64,
    pub c_fa: f64,
    pub c_ma: f64,
    pub kappa: f64,
    pub sigma: f64,
    pub alpha_g: f64,
    pub zeta: f64,
    pub v: f64,
    pub u: f64,
}

impl Default for Params {
    fn default() -> Self {
        let pi = std::f64::consts::PI;
        let (a, c_fa, f_z) = (0.1, 20.0, 9000.0);
        Params {
            a,
            e: 0.1,
            i_z: 1.0,
            f_z,
            c: -1e4,
            k: -40.0,
            c_fa,
            c_ma: -2.0,
            kappa: -0.15 * a * a * c_fa * f_z,
            sigma: 0.3,
            alpha_g: 10.0 * pi / 180.0,
            zeta: 5.0 * pi / 180.0,
            v: 100.0,
            u: 0.0,
        }
    }
}

/// Start values (psi, omega, y).
pub const X0: [f64; 3] = [0.0, 0.0, 1e-3];

/// Output columns, as `oleo simulate` writes them (after `time`).
pub const COLUMNS: [&str; 11] = [
    "u", "psi", "omega", "y", "alpha", "F_y", "M_z", "M_1", "M_2", "M_3", "M_4",
];

/// Side force F_y and self-aligning moment M_z at slip angle alpha, with their slopes.
#[inline]
fn tyre(p: &Params, alpha: f64) -> (f64, f64, f64, f64) {
    let pi = std::f64::consts::PI;
    let (fy, dfy) = if alpha > p.zeta {
        (p.c_fa * p.f_z * p.zeta, 0.0)
    } else if alpha < -p.zeta {
        (-p.c_fa * p.f_z * p.zeta, 0.0)
    } else {
        (p.c_fa * p.f_z * alpha, p.c_fa * p.f_z)
    };
    let amp = p.c_ma * p.f_z * p.alpha_g / pi;
    let (mz, dmz) = if alpha.abs() < p.alpha_g {
        let w = pi / p.alpha_g;
        (amp * (w * alpha).sin(), amp * w * (w * alpha).cos())
    } else {
        (0.0, 0.0)
    };
    (fy, dfy, mz, dmz)
}

/// All 11 output values at state x.
pub fn outputs(p: &Params, x: &[f64], out: &mut [f64]) {
    let (psi, omega, y) = (x[0], x[1], x[2]);
    let alpha = y / p.sigma;
    let (fy, _, mz, _) = tyre(p, alpha);
    let m1 = p.c * psi;
    let m2 = p.k * omega;
    let m3 = mz - p.e * fy;
    let m4 = p.kappa / p.v * omega;
    out.copy_from_slice(&[p.u, psi, omega, y, alpha, fy, mz, m1, m2, m3, m4]);
}

/// The 3-state ODE in IDA's implicit form, with an analytic dense Jacobian.
pub struct Ode3 {
    pub p: Params,
}

impl Ode3 {
    #[inline]
    pub fn rhs(&self, x: &[f64], f: &mut [f64]) {
        let p = &self.p;
        let (psi, omega, y) = (x[0], x[1], x[2]);
        let (fy, _, mz, _) = tyre(p, y / p.sigma);
        let m = p.c * psi + p.k * omega + (mz - p.e * fy) + p.kappa / p.v * omega + p.u;
        f[0] = omega;
        f[1] = m / p.i_z;
        f[2] = p.v * psi + (p.e - p.a) * omega - p.v / p.sigma * y;
    }
}

impl DaeSystem for Ode3 {
    fn size(&self) -> usize {
        3
    }

    fn residual(
        &mut self,
        _t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError> {
        let mut f = [0.0; 3];
        self.rhs(y, &mut f);
        for i in 0..3 {
            r[i] = yp[i] - f[i];
        }
        Ok(())
    }

    fn jacobian(
        &mut self,
        _t: f64,
        cj: f64,
        y: &[f64],
        _yp: &[f64],
        jac: &mut JacobianSink,
    ) -> Result<(), ResidualError> {
        let p = &self.p;
        let (_, dfy, _, dmz) = tyre(p, y[2] / p.sigma);
        // J = cj I - df/dx
        jac.set(0, 0, cj);
        jac.set(0, 1, -1.0);
        jac.set(1, 0, -p.c / p.i_z);
        jac.set(1, 1, cj - (p.k + p.kappa / p.v) / p.i_z);
        jac.set(1, 2, -(dmz - p.e * dfy) / (p.sigma * p.i_z));
        jac.set(2, 0, -p.v);
        jac.set(2, 1, -(p.e - p.a));
        jac.set(2, 2, cj + p.v / p.sigma);
        Ok(())
    }
}

/// Integrate the hand-written ODE with IDA (dense LU) over the output grid
/// `0, interval, ..., stop`, handing every row to `row(t, outputs)`. Returns the steps.
pub fn simulate(
    stop: f64,
    interval: f64,
    rtol: f64,
    atol: f64,
    row: &mut dyn FnMut(f64, &[f64]),
) -> Result<i64, IdaError> {
    let sys = Ode3 {
        p: Params::default(),
    };
    let mut yp0 = [0.0; 3];
    sys.rhs(&X0, &mut yp0);
    let opts = IdaOptions {
        rtol,
        atol: AbsTol::Scalar(atol),
        max_steps: 200_000,
        linear_solver: LinearSolver::Dense,
        id: Some(vec![true; 3]),
        stop_time: Some(stop),
        ..IdaOptions::default()
    };
    let mut ida = Ida::new(sys, 0.0, &X0, &yp0, &opts)?;
    let mut out = [0.0; 11];
    outputs(&ida.system().p, &X0, &mut out);
    row(0.0, &out);
    let n_out = (stop / interval + 1e-9).floor() as usize;
    for k in 1..=n_out {
        let target = (k as f64 * interval).min(stop);
        match ida.solve(target, TaskMode::Normal)? {
            Step::Reached(t) | Step::Stopped(t) | Step::Root(t, _) => {
                let p = ida.system().p;
                outputs(&p, ida.y(), &mut out);
                row(t, &out);
            }
        }
    }
    Ok(ida.stats().steps)
}

/// Indices of (psi, omega, y, alpha, F_y, M_z, M_1, M_2, M_3, M_4) in a DAE's y vector.
pub type Layout10 = [usize; 10];

/// The names of [`Layout10`]'s entries, in order.
pub const DAE10_NAMES: [&str; 10] = [
    "psi", "omega", "y", "alpha", "F_y", "M_z", "M_1", "M_2", "M_3", "M_4",
];

/// The model's 10 residuals, `lhs - rhs` in equation order, with y and y' in oleo's
/// layout `l`.
#[inline]
pub fn dae10_residual(p: &Params, l: &Layout10, y: &[f64], yp: &[f64], r: &mut [f64]) {
    let pi = std::f64::consts::PI;
    let [psi, omega, yy, alpha, fy, mz, m1, m2, m3, m4] = l.map(|i| y[i]);
    let (dpsi, domega, dy) = (yp[l[0]], yp[l[1]], yp[l[2]]);
    r[0] = dpsi - omega;
    r[1] = p.i_z * domega - (m1 + m2 + m3 + m4 + p.u);
    r[2] = m1 - p.c * psi;
    r[3] = m2 - p.k * omega;
    r[4] = m3 - (mz - p.e * fy);
    r[5] = m4 - p.kappa / p.v * omega;
    r[6] = dy + p.v / p.sigma * yy - (p.v * psi + (p.e - p.a) * omega);
    r[7] = alpha - yy / p.sigma;
    let clamp = if alpha > p.zeta {
        p.zeta
    } else if alpha < -p.zeta {
        -p.zeta
    } else {
        alpha
    };
    r[8] = fy - p.c_fa * p.f_z * clamp;
    let arch = if alpha.abs() < p.alpha_g {
        (pi * alpha / p.alpha_g).sin()
    } else {
        0.0
    };
    r[9] = mz - p.c_ma * p.f_z * p.alpha_g / pi * arch;
}

/// The iteration matrix `dF/dy + cj dF/dy'` of [`dae10_residual`], dense row-major
/// (`j[row * 10 + col]`), rows in equation order, columns in layout `l`.
#[inline]
pub fn dae10_iteration_matrix(p: &Params, l: &Layout10, y: &[f64], cj: f64, j: &mut [f64]) {
    let pi = std::f64::consts::PI;
    j[..100].fill(0.0);
    let alpha = y[l[3]];
    let [psi, omega, yy, alpha_c, fy, mz, m1, m2, m3, m4] = *l;
    let mut set = |r: usize, c: usize, v: f64| j[r * 10 + c] = v;
    set(0, psi, cj);
    set(0, omega, -1.0);
    set(1, omega, p.i_z * cj);
    for m in [m1, m2, m3, m4] {
        set(1, m, -1.0);
    }
    set(2, m1, 1.0);
    set(2, psi, -p.c);
    set(3, m2, 1.0);
    set(3, omega, -p.k);
    set(4, m3, 1.0);
    set(4, mz, -1.0);
    set(4, fy, p.e);
    set(5, m4, 1.0);
    set(5, omega, -p.kappa / p.v);
    set(6, yy, cj + p.v / p.sigma);
    set(6, psi, -p.v);
    set(6, omega, -(p.e - p.a));
    set(7, alpha_c, 1.0);
    set(7, yy, -1.0 / p.sigma);
    let dclamp = if alpha > p.zeta || alpha < -p.zeta {
        0.0
    } else {
        1.0
    };
    set(8, fy, 1.0);
    set(8, alpha_c, -p.c_fa * p.f_z * dclamp);
    let darch = if alpha.abs() < p.alpha_g {
        pi / p.alpha_g * (pi * alpha / p.alpha_g).cos()
    } else {
        0.0
    };
    set(9, mz, 1.0);
    set(9, alpha_c, -p.c_ma * p.f_z * p.alpha_g / pi * darch);
}
