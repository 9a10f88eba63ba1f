//! Oleo.Hydraulics (components/Oleo/Hydraulics) against independent references: each
//! component's documented law evaluated here in Rust (orifice, pump, 4/3 valve, check
//! valve), steady states solved here by bisection (relief valve) or in closed form
//! (cylinder speed Q/A and force balance), and closed-form integrals of the capacitive
//! components (volume pressure ramp, accumulator filling with the polytropic gas law).
//! Test rigs: `tests/hydraulics/*.mo`; the two units of thesis section 3.3:
//! `models/HydraulicSupply.mo`, `models/ValveCylinder.mo`. Each tolerance is stated and
//! justified where it is used; every measured error is printed (`--nocapture`).

use std::f64::consts::PI;

use oleo::diagnostics::Diagnostic;
use oleo::driver::{flatten_request, ModelRequest};
use oleo::solve::simulate::{SimOptions, Simulation};

mod components_common;
use components_common::{root, Memory};

/// Simulate `model` of `file` (None: the file's last model) with `params` overrides and
/// the experiment annotation's settings.
fn run(file: &str, model: Option<&str>, params: &[&str]) -> Memory {
    let req = ModelRequest {
        file: root().join(file),
        model: model.map(str::to_string),
        params: params.iter().map(|s| s.to_string()).collect(),
        ignore_env: true,
        ..Default::default()
    };
    let (lib, flat) = flatten_request(&req);
    let render = |e: Vec<Diagnostic>| {
        e.iter()
            .map(|d| d.render_plain(&lib.sources))
            .collect::<Vec<_>>()
            .join("\n")
    };
    let flat = flat.unwrap_or_else(|e| panic!("{}", render(e)));
    let mut sim = Simulation::new(&flat).unwrap_or_else(|e| panic!("{}", render(e)));
    let opts = SimOptions::from_experiment(&flat.experiment, None, None, None);
    let mut mem = Memory::default();
    sim.run(&opts, &mut mem)
        .unwrap_or_else(|e| panic!("{}", render(e)));
    mem
}

// ---- the documented laws, written out independently of the .mo files ----------------

/// ISO VG 46 defaults of `Oleo.Hydraulics.Interfaces.defaultFluid`.
const RHO: f64 = 870.0;
const NU: f64 = 46e-6;
/// Component defaults: discharge coefficient and critical Reynolds number.
const CD: f64 = 0.61;
const RE_CR: f64 = 12.0;
/// `Oleo.Hydraulics.Interfaces.p_ambient`.
const P_AMB: f64 = 101_325.0;

/// Transition pressure of an orifice of nominal area `a_nom`: the pressure drop at which
/// the turbulent law's Reynolds number (q/A)·D_h/ν, D_h = sqrt(4A/π), equals Re_cr.
fn dp_transition(a_nom: f64) -> f64 {
    let d_h = (4.0 * a_nom / PI).sqrt();
    RHO / 2.0 * (RE_CR * NU / (CD * d_h)).powi(2)
}

/// Turbulent orifice q = Cd·A·sqrt(2|dp|/ρ)·sign(dp) above `dp_tr`, the C1 laminar cubic
/// Cd·A·sqrt(2/ρ)·sqrt(dp_tr)·ξ(5 − ξ²)/4 (ξ = dp/dp_tr) below.
fn orifice(a: f64, dp: f64, dp_tr: f64) -> f64 {
    let k = CD * a * (2.0 / RHO).sqrt();
    if dp.abs() >= dp_tr {
        k * dp.signum() * dp.abs().sqrt()
    } else {
        let xi = dp / dp_tr;
        k * dp_tr.sqrt() * xi * (5.0 - xi * xi) / 4.0
    }
}

/// C1 ramp of `Utilities.smoothRamp`: 0 below 0, x above eps, 2x²/eps − x³/eps² between.
fn smooth_ramp(x: f64, eps: f64) -> f64 {
    if x <= 0.0 {
        0.0
    } else if x >= eps {
        x
    } else {
        x * x * (2.0 * eps - x) / (eps * eps)
    }
}

/// Root of the increasing function `f` on [lo, hi] by bisection (to machine precision).
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    assert!(f(lo) < 0.0 && f(hi) > 0.0, "root not bracketed");
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

// ---- one test per component ------------------------------------------------------------

#[test]
fn orifice_flow_matches_turbulent_and_laminar_law() {
    // OrificeFlow.mo: 2 mm orifice, dp(t) = 20 bar·(2t − 1)³ sweeps both regimes, finely
    // near zero (dp_tr is about 89 Pa for this area).
    let r = run("tests/hydraulics/OrificeFlow.mo", None, &[]);
    let a = PI / 4.0 * 2e-3f64.powi(2);
    let dp_tr = dp_transition(a);
    let (dp, q) = (r.col("orifice.dp"), r.col("orifice.q"));
    let (mut n_lam, mut n_turb, mut e_lam, mut e_turb) = (0, 0, 0.0f64, 0.0f64);
    for (&t, &q) in r.time.iter().zip(&q) {
        let dp_exact = 20e5 * (2.0 * t - 1.0f64).powi(3);
        if dp_exact == 0.0 {
            continue;
        }
        let q_ref = orifice(a, dp_exact, dp_tr);
        if dp_exact.abs() < dp_tr {
            n_lam += 1;
            e_lam = e_lam.max(rel(q, q_ref));
        } else {
            n_turb += 1;
            e_turb = e_turb.max(rel(q, q_ref));
        }
    }
    // The source pressure is set exactly: the solved drop equals the prescribed one.
    let e_dp = r.time.iter().zip(&dp).fold(0.0f64, |m, (&t, &d)| {
        m.max((d - 20e5 * (2.0 * t - 1.0f64).powi(3)).abs())
    });
    eprintln!(
        "orifice: dp_tr = {dp_tr:.2} Pa; turbulent {n_turb} rows, max rel err {e_turb:.2e}; \
         laminar {n_lam} rows, max rel err {e_lam:.2e}; max |dp error| {e_dp:.2e} Pa"
    );
    assert!(
        n_lam >= 20 && n_turb >= 900,
        "sweep must cover both regimes"
    );
    // The flows are algebraic variables read from IDA's interpolant at the output instants
    // (rtol 1e-8, flow nominal 1e-5 m3/s): 1e-6 relative leaves a factor of about 10 above
    // the largest interpolation error seen, in the laminar region (1.1e-7), and is 2e5
    // times below the 20 % by which a laminar line through the joint (slope 1 instead of
    // 5/4 at dp = 0) would differ there.
    assert!(e_turb < 1e-6, "turbulent region: max rel err {e_turb:e}");
    assert!(e_lam < 1e-6, "laminar region: max rel err {e_lam:e}");
    assert!(e_dp < 1e-3, "pressure drop off by {e_dp} Pa");
}

#[test]
fn pump_delivers_displacement_times_speed_minus_leakage() {
    // PumpFlow.mo: D = 12 cm3/rev at 3000 rpm (D·ω = 0.6 l/s), G_leak = 2e-12 m3/(s·Pa),
    // discharge pressure rise ramping from 10 to 200 bar.
    let r = run("tests/hydraulics/PumpFlow.mo", None, &[]);
    let (d, w, g) = (12e-6 / (2.0 * PI), 2.0 * PI * 3000.0 / 60.0, 2e-12);
    let (q, dp, tau) = (r.col("pump.q"), r.col("pump.dp"), r.col("pump.tau"));
    let mut err = 0.0f64;
    let mut err_tau = 0.0f64;
    for ((&t, &q), (&dp_sim, &tau)) in r.time.iter().zip(&q).zip(dp.iter().zip(&tau)) {
        let dp_exact = 10e5 + 190e5 * t;
        err = err.max((q - (d * w - g * dp_exact)).abs() / (d * w));
        err_tau = err_tau.max(rel(tau, d * dp_sim));
    }
    let leak_end = g * 200e5 / (d * w);
    eprintln!(
        "pump: max |q - (D w - G dp)|/(D w) = {err:.2e}; torque rel err {err_tau:.2e}; \
         leakage at 200 bar = {:.2} % of D w",
        100.0 * leak_end
    );
    // Purely algebraic (rtol 1e-8): rounding-level agreement is expected; 1e-9 relative to
    // D·ω is 1e-7 of the 6.7 % leakage term it checks.
    assert!(err < 1e-9, "pump flow off by {err:e} of D*w");
    assert!(err_tau < 1e-9, "pump torque off by {err_tau:e}");
}

#[test]
fn relief_valve_holds_cracking_pressure_plus_regulation_gradient() {
    // ReliefValveFlow.mo: Q into a 1 l line relieved by a valve cracking at 200 bar, fully
    // open 10 bar later, sized for Q_nom = 1 l/s there. Steady state: the flow balance
    //   Q = G_leak·dp + Cd·A_max·x·sqrt(2 dp/ρ),  x = (dp − p_crack)/dp_open
    // (the linear part of the opening; turbulent: dp·A ≫ c_tr here), solved by bisection.
    let (p_crack, dp_open, q_nom, g_leak) = (200e5, 10e5, 1e-3, 1e-14);
    let a_max = q_nom / (CD * (2.0 * (p_crack + dp_open) / RHO).sqrt());
    let mut prev: Option<(f64, f64, f64)> = None;
    for frac in [0.25, 0.5, 0.75] {
        let q = frac * q_nom;
        let r = run(
            "tests/hydraulics/ReliefValveFlow.mo",
            None,
            &[&format!("Q={q}")],
        );
        let balance = |dp: f64| {
            let x = (dp - p_crack) / dp_open;
            g_leak * dp + CD * a_max * x * (2.0 * dp / RHO).sqrt() - q
        };
        let dp_ref = bisect(balance, p_crack + 0.01 * dp_open, p_crack + 0.99 * dp_open);
        let x_ref = (dp_ref - p_crack) / dp_open;
        assert!(
            (0.01..=0.99).contains(&x_ref),
            "reference must lie on the linear part of the opening"
        );
        let p = r.last("line.p");
        let x = r.last("relief.x");
        let err = (p - (P_AMB + dp_ref)).abs();
        eprintln!(
            "relief: Q = {:.2} l/s: p - p_tank = {:.4} bar (reference {:.4} bar, error {err:.2e} Pa), \
             opening {x:.5} (reference {x_ref:.5})",
            q * 1e3,
            (p - P_AMB) / 1e5,
            dp_ref / 1e5
        );
        // After 1 s the poppet lag (2 ms) and the line's time constant (under 0.1 ms) have
        // decayed by far more than e^-100; what is left is the integrator's tolerance
        // (rtol 1e-8 of 2e7 Pa = 0.2 Pa). 10 Pa = 1e-5 of the 10 bar regulation range.
        assert!(err < 10.0, "steady pressure off by {err} Pa at Q = {q}");
        assert!((x - x_ref).abs() < 1e-5, "opening {x} vs {x_ref}");
        if let Some((q0, p0, dp_ref0)) = prev {
            // Regulation gradient between neighbouring flows, against the reference's.
            let grad = (p - p0) / (q - q0);
            let grad_ref = (dp_ref - dp_ref0) / (q - q0);
            eprintln!(
                "relief: regulation gradient {:.5} bar per l/s (reference {:.5}), rel err {:.2e}",
                grad * 1e-3 / 1e5,
                grad_ref * 1e-3 / 1e5,
                rel(grad, grad_ref)
            );
            // Two pressures each within 10 Pa over a difference of about 3 bar.
            assert!(rel(grad, grad_ref) < 1e-4, "gradient {grad} vs {grad_ref}");
        }
        prev = Some((q, p, dp_ref));
    }
}

#[test]
fn check_valve_blocks_reverse_flow_and_opens_above_cracking() {
    // CheckValveFlow.mo: dp = port_a.p − port_b.p sweeps −10 .. +10 bar; crack 0.5 bar,
    // full opening 2 bar later, A_max = 10 mm2, leakage 1e-14 m3/(s·Pa).
    let r = run("tests/hydraulics/CheckValveFlow.mo", None, &[]);
    let (p_crack, dp_open, a_max, g_leak, eps) = (0.5e5, 2e5, 1e-5, 1e-14, 0.01);
    let dp_tr = dp_transition(a_max);
    let (dp, q) = (r.col("check.dp"), r.col("check.q"));
    let (mut e_rev, mut e_fwd, mut n_rev, mut n_fwd) = (0.0f64, 0.0f64, 0, 0);
    let mut worst_reverse = 0.0f64;
    for (&dp, &q) in dp.iter().zip(&q) {
        let xi = (dp - p_crack) / dp_open;
        if dp < -1.0 {
            // Reverse: closed seat, leakage only (rows within 1 Pa of dp = 0, where the
            // leakage is below 1e-14 m3/s and relative errors are rounding, are skipped).
            n_rev += 1;
            e_rev = e_rev.max(rel(q, g_leak * dp));
            worst_reverse = worst_reverse.max(-q);
        } else if (eps..=1.0 - eps).contains(&xi) || xi >= 1.0 {
            // Forward, on the exactly linear part of the opening, or fully open.
            n_fwd += 1;
            let x = xi.min(1.0);
            let q_ref = g_leak * dp + orifice(a_max * x, dp, dp_tr);
            e_fwd = e_fwd.max(rel(q, q_ref));
        }
    }
    let q_full = r.col("check.q").iter().cloned().fold(0.0f64, f64::max);
    eprintln!(
        "check valve: reverse {n_rev} rows, max rel err to G_leak*dp {e_rev:.2e}, \
         largest back flow {:.3e} m3/s (at -10 bar) vs {:.3e} m3/s forward at +10 bar; \
         forward {n_fwd} rows, max rel err {e_fwd:.2e}",
        worst_reverse, q_full
    );
    assert!(n_rev >= 400 && n_fwd >= 400);
    // Both laws are algebraic (rtol 1e-8, flow nominal 1e-5): 1e-6 relative, as for the
    // orifice. The reverse flow is the leakage itself, 1e-8 m3/s at 10 bar: over four
    // orders below the forward flow at the same pressure difference.
    assert!(e_rev < 1e-6, "reverse flow is not the leakage: {e_rev:e}");
    assert!(e_fwd < 1e-6, "forward flow off by {e_fwd:e}");
    assert!(worst_reverse <= g_leak * 10e5 * (1.0 + 1e-6));
    assert!(
        q_full > 1e4 * worst_reverse,
        "the valve must block reverse flow"
    );
}

#[test]
fn check_valve_seat_flow_is_laminar_below_its_transition_pressure() {
    // CheckValveLaminar.mo: crack at 0, fully open at 1 Pa, dp swept -80 .. +80 Pa, so the
    // open seat (A_max = 10 mm2) sees its laminar region |dp| < dp_tr. dp_tr from the
    // Reynolds number of the turbulent law, (q/A) D_h / nu = Re_cr with D_h = sqrt(4 A/pi):
    // dp_tr = rho/2 (Re_cr nu/(Cd D_h))^2 = 28.0 Pa (the component writes it as
    // pi/8 rho (Re_cr nu/Cd)^2 / A_max; a pi/4 there doubles it and fails here).
    let r = run("tests/hydraulics/CheckValveLaminar.mo", None, &[]);
    let (a_max, g_leak) = (1e-5, 1e-14);
    let dp_tr = dp_transition(a_max);
    assert!((dp_tr - 28.0).abs() < 0.1, "dp_tr = {dp_tr}");
    let (dp, q) = (r.col("check.dp"), r.col("check.q"));
    assert_eq!(dp.len(), 1001);
    let (mut n_lam, mut n_turb, mut n_closed, mut worst) = (0, 0, 0, 0.0f64);
    for (&dp, &q) in dp.iter().zip(&q) {
        let q_ref = if dp <= 0.0 {
            n_closed += 1;
            g_leak * dp
        } else if dp >= 1.0 {
            // Fully open (the opening's upper corner ends at (1 - eps) dp_open < 1 Pa).
            if dp < dp_tr {
                n_lam += 1;
            } else {
                n_turb += 1;
            }
            g_leak * dp + orifice(a_max, dp, dp_tr)
        } else {
            continue;
        };
        // Flows down to 1e-13 m3/s (the leakage at 10 Pa): scale by the sweep's largest
        // flow, 2.6e-6 m3/s at 80 Pa, not by each value.
        worst = worst.max((q - q_ref).abs());
    }
    let q_max = orifice(a_max, 80.0, dp_tr);
    eprintln!(
        "check valve, laminar seat: {n_lam} laminar, {n_turb} turbulent, {n_closed} closed rows; \
         largest |q - law| {worst:.2e} m3/s of {q_max:.2e}"
    );
    assert!(n_lam >= 150 && n_turb >= 300 && n_closed >= 450);
    // Algebraic at rtol 1e-8: 1e-7 of the largest flow.
    assert!(worst < 1e-7 * q_max, "seat flow off by {worst:e} m3/s");
}

#[test]
fn sealed_cylinder_chambers_compress_by_their_own_volumes() {
    // CylinderSealed.mo: ports closed, housing at s = 0.5 m (so x = flange_b.s - flange_a.s
    // is a difference), rod driven from x = 30 mm at 0.4 mm/s for 0.5 s (far from mid-stroke, where V_B = V_B0 + A_B (stroke - x) and a wrong V_B0 + A_B x differ
    // by a factor 3.7). V/E der(p) = -+A v integrates to p = p0 + E ln(V(0)/V(t)) per
    // chamber, E = 1.5 GPa: p_A falls by 65 bar, p_B rises by 16 bar. The rod force is
    // f = p_A A_A - p_B A_B - p_amb (A_A - A_B) - d v.
    let r = run("tests/hydraulics/CylinderSealed.mo", None, &[]);
    let (e, p0, d, v, x0) = (1.5e9, 100e5, 2000.0, 4e-4, 0.03);
    let a_a = PI / 4.0 * 0.04f64.powi(2);
    let a_b = PI / 4.0 * (0.04f64.powi(2) - 0.02f64.powi(2));
    let v_a = |x: f64| 2e-5 + a_a * x;
    let v_b = |x: f64| 2e-5 + a_b * (0.2 - x);
    let (p_a, p_b, f) = (r.col("cyl.p_A"), r.col("cyl.p_B"), r.col("cyl.f"));
    let (vol_a, vol_b) = (r.col("cyl.V_A"), r.col("cyl.V_B"));
    assert_eq!(r.time.len(), 501);
    let (mut e_a, mut e_b, mut e_f) = (0.0f64, 0.0f64, 0.0f64);
    for (k, &t) in r.time.iter().enumerate() {
        let x = x0 + v * t;
        // The volumes the model reports are the ones its pressures follow.
        assert!((vol_a[k] - v_a(x)).abs() < 1e-12 * v_a(x), "V_A at t = {t}");
        assert!((vol_b[k] - v_b(x)).abs() < 1e-12 * v_b(x), "V_B at t = {t}");
        let pa = p0 + e * (v_a(x0) / v_a(x)).ln();
        let pb = p0 + e * (v_b(x0) / v_b(x)).ln();
        let force = pa * a_a - pb * a_b - P_AMB * (a_a - a_b) - d * v;
        e_a = e_a.max((p_a[k] - pa).abs());
        e_b = e_b.max((p_b[k] - pb).abs());
        e_f = e_f.max((f[k] - force).abs());
    }
    let (drop_a, rise_b) = (p0 - p_a[500], p_b[500] - p0);
    eprintln!(
        "sealed cylinder: p_A -{:.2} bar, p_B +{:.2} bar; largest errors {e_a:.2e} Pa, \
         {e_b:.2e} Pa, force {e_f:.2e} N",
        drop_a / 1e5,
        rise_b / 1e5
    );
    assert!(drop_a > 60e5 && rise_b > 15e5, "{drop_a} {rise_b}");
    // States at rtol 1e-9: 1e-6 of each pressure change; the force follows.
    assert!(e_a < 1e-6 * drop_a && e_b < 1e-6 * rise_b, "{e_a} {e_b}");
    assert!(e_f < 1e-6 * (drop_a * a_a + rise_b * a_b), "{e_f}");
}

#[test]
fn accumulator_pressure_follows_polytropic_law() {
    // AccumulatorFill.mo: p0 = 50 bar, V0 = 1 l, n = 1.4, V_dead = 10 cm3, E = 1.5 GPa;
    // starts at 60 bar and takes Q = 0.1 l/s for 4 s (0.4 l). Stored volume above the
    // start, integrated in closed form from C(p) = dV_oil/dp + (V_dead + V_oil)/E:
    //   S(p) = V_oil(p) + (V_dead·p + V0·p − V0·p0^(1/n)·p^(1−1/n)/(1 − 1/n))/E,
    //   V_oil(p) = V0·(1 − (p0/p)^(1/n)),
    // and p(t) solves S(p) = S(p_start) + Q·t (bisection).
    let r = run("tests/hydraulics/AccumulatorFill.mo", None, &[]);
    let (p0, v0, n, v_dead, e, p_start, q) = (50e5, 1e-3, 1.4, 1e-5, 1.5e9, 60e5, 1e-4);
    let v_oil = |p: f64| v0 * (1.0 - (p0 / p).powf(1.0 / n));
    let int_v_oil =
        |p: f64| v0 * p - v0 * p0.powf(1.0 / n) * p.powf(1.0 - 1.0 / n) / (1.0 - 1.0 / n);
    let stored = |p: f64| v_oil(p) + (v_dead * p + int_v_oil(p)) / e;
    let (p, p_gas, v_gas) = (r.col("acc.p"), r.col("acc.p_gas"), r.col("acc.V_gas"));
    let (mut err, mut err_law) = (0.0f64, 0.0f64);
    for (i, &t) in r.time.iter().enumerate() {
        let target = stored(p_start) + q * t;
        let p_ref = bisect(|x| stored(x) - target, p_start * 0.999, 1e9);
        err = err.max(rel(p[i], p_ref));
        err_law = err_law.max(rel(p_gas[i] * v_gas[i].powf(n), p0 * v0.powf(n)));
    }
    // The same filling with incompressible oil: the gas law alone.
    let v_gas_end = v0 * (p0 / p_start).powf(1.0 / n) - q * 4.0;
    let p_gas_only = p0 * (v0 / v_gas_end).powf(n);
    eprintln!(
        "accumulator: p(4 s) = {:.4} bar (reference {:.4} bar; gas law alone {:.4} bar), \
         max rel err {err:.2e}; max |p_gas V_gas^n / (p0 V0^n) - 1| = {err_law:.2e}",
        r.last("acc.p") / 1e5,
        bisect(|x| stored(x) - stored(p_start) - q * 4.0, p_start, 1e9) / 1e5,
        p_gas_only / 1e5
    );
    // rtol 1e-9 (annotation) on the one state; 1e-6 relative is 0.14 bar at 140 bar,
    // and 1/40 of the 0.6 % the oil compressibility contributes (so the test would fail
    // if that term were dropped or doubled).
    assert!(err < 1e-6, "accumulator pressure off by {err:e}");
    // Above p0 + dp_smooth the model's gas state obeys the polytropic law identically;
    // the outputs are read back from the integrator (rtol 1e-9): 1e-6 relative.
    assert!(err_law < 1e-6, "p V^n not constant: {err_law:e}");
}

#[test]
fn volume_pressure_rises_by_e_over_v_times_q_t() {
    // VolumeCharge.mo: V = 0.1 l, E = 1.5 GPa, Q = 2 cm3/s from 1 bar: p = p0 + E/V·Q·t
    // (150 bar after 0.5 s).
    let r = run("tests/hydraulics/VolumeCharge.mo", None, &[]);
    let (v, e, q, p0) = (1e-4, 1.5e9, 2e-6, 1e5);
    let err = r
        .time
        .iter()
        .zip(r.col("vol.p"))
        .fold(0.0f64, |m, (&t, p)| m.max((p - (p0 + e / v * q * t)).abs()));
    eprintln!(
        "volume: p(0.5 s) = {:.6} bar, max |p - (p0 + E/V Q t)| = {err:.2e} Pa",
        r.last("vol.p") / 1e5
    );
    // A linear solution is reproduced exactly by BDF; the residue is the Newton/rounding
    // level (rtol 1e-8 of 1.5e7 Pa = 0.15 Pa). 1 Pa = 7e-8 of the rise.
    assert!(err < 1.0, "volume pressure off by {err} Pa");
}

#[test]
fn cylinder_moves_at_q_over_a_with_force_balance_at_steady_state() {
    // CylinderSteady.mo: bore 40 mm, rod 20 mm, Q = 10 l/min into one chamber, the other
    // drains through a 2.5 mm orifice to the 1 bar tank; a 10 kg mass with a constant load
    // force (5 kN against extension; 3 kN pulling outwards while retracting); viscous
    // friction 2000 N·s/m. Steady state (inflow side: v = Q/A; outflow side through the
    // orifice, turbulent: dp = ρ/2·(q/(Cd·A_o))²; force balance on the rod):
    //   p_A·A_A − p_B·A_B − p_amb·(A_A − A_B) − d·v = F_load.
    let (a_a, a_b) = (
        PI / 4.0 * 0.04f64.powi(2),
        PI / 4.0 * (0.04f64.powi(2) - 0.02f64.powi(2)),
    );
    let (q, d, p_t) = (10e-3 / 60.0, 2000.0, 1e5);
    let a_o = PI / 4.0 * 2.5e-3f64.powi(2);
    let drop = |flow: f64| {
        assert!(flow / (CD * a_o) * (RHO / 2.0).sqrt() > dp_transition(a_o).sqrt());
        RHO / 2.0 * (flow / (CD * a_o)).powi(2)
    };
    for (model, f_load, extend) in [
        ("CylinderSteady.Extend", 5000.0, true),
        ("CylinderSteady.Retract", -3000.0, false),
    ] {
        let r = run("tests/hydraulics/CylinderSteady.mo", Some(model), &[]);
        let (v_ref, p_a_ref, p_b_ref, q_a_ref, q_b_ref);
        if extend {
            v_ref = q / a_a;
            p_b_ref = p_t + drop(a_b * v_ref);
            p_a_ref = (f_load + d * v_ref + p_b_ref * a_b + P_AMB * (a_a - a_b)) / a_a;
            (q_a_ref, q_b_ref) = (q, -a_b * v_ref);
        } else {
            v_ref = -q / a_b;
            p_a_ref = p_t + drop(-a_a * v_ref);
            p_b_ref = (p_a_ref * a_a - P_AMB * (a_a - a_b) - d * v_ref - f_load) / a_b;
            (q_a_ref, q_b_ref) = (a_a * v_ref, q);
        }
        let (v, p_a, p_b) = (r.last("cyl.v"), r.last("cyl.p_A"), r.last("cyl.p_B"));
        let (q_a, q_b, f) = (r.last("cyl.A.q"), r.last("cyl.B.q"), r.last("cyl.f"));
        let errs = [
            rel(v, v_ref),
            rel(p_a, p_a_ref),
            rel(p_b, p_b_ref),
            rel(q_a, q_a_ref),
            rel(q_b, q_b_ref),
            rel(f, f_load),
        ];
        let worst = errs.iter().cloned().fold(0.0f64, f64::max);
        eprintln!(
            "cylinder {model}: v = {v:.6} m/s (Q/A: {v_ref:.6}), p_A = {:.4} bar (ref {:.4}), \
             p_B = {:.4} bar (ref {:.4}), rod force {f:.2} N; max rel err {worst:.2e}; \
             speed halfway {:.6} m/s",
            p_a / 1e5,
            p_a_ref / 1e5,
            p_b / 1e5,
            p_b_ref / 1e5,
            r.at("cyl.v", 0.15)
        );
        // The slowest mode (mass on the oil columns, damped by friction and the orifice)
        // decays within about 0.1 s; at 0.3 s the residual transient is far below the
        // integrator's rtol 1e-8. 1e-6 relative: 0.1 mbar on the 25 to 70 bar pressures.
        assert!(worst < 1e-6, "{model}: steady state off: {errs:?}");
    }
}

#[test]
fn directional_valve_flows_at_plus_and_minus_spool() {
    // DirectionalValveFlows.mo: P = 200 bar, T = 1 bar, A = 120 bar, B = 60 bar; spool
    // u = 2t − 1; 20 l/min per edge at 35 bar, overlap 5 %, leakage 1e-13 per path.
    let r = run("tests/hydraulics/DirectionalValveFlows.mo", None, &[]);
    let (q_nom, dp_nom, u_lap, g, eps) = (20e-3 / 60.0, 35e5, 0.05, 1e-13, 0.005);
    let a_max = q_nom / (CD * (2.0 * dp_nom / RHO).sqrt());
    let dp_tr = dp_transition(a_max);
    let (p_p, p_t, p_a, p_b) = (200e5, 1e5, 120e5, 60e5);
    let flows = |u: f64| {
        let o_pa = smooth_ramp(u - u_lap, eps) / (1.0 - u_lap);
        let o_pb = smooth_ramp(-u - u_lap, eps) / (1.0 - u_lap);
        let path = |o: f64, dp: f64| g * dp + orifice(a_max * o, dp, dp_tr);
        let (pa, bt) = (path(o_pa, p_p - p_a), path(o_pa, p_b - p_t));
        let (pb, at) = (path(o_pb, p_p - p_b), path(o_pb, p_a - p_t));
        [pa + pb, at - pa, bt - pb, -at - bt]
    };
    let cols = ["valve.P.q", "valve.A.q", "valve.B.q", "valve.T.q"].map(|c| r.col(c));
    let u = r.col("valve.u");
    let mut err = 0.0f64;
    for (i, &u) in u.iter().enumerate() {
        let reference = flows(u);
        for (c, q_ref) in cols.iter().zip(reference) {
            // Relative to the larger of the flow and the closed-centre leakage (1e-6 m3/s).
            err = err.max((c[i] - q_ref).abs() / q_ref.abs().max(1e-6));
        }
    }
    for u_probe in [-0.5, 0.0, 0.5] {
        let i = u
            .iter()
            .position(|&x| (x - u_probe).abs() < 1e-9)
            .expect("probe on the output grid");
        let reference = flows(u_probe);
        eprintln!(
            "4/3 valve u = {u_probe:+.1}: P.q = {:.4e}, A.q = {:.4e}, B.q = {:.4e}, T.q = {:.4e} m3/s \
             (reference {:.4e}, {:.4e}, {:.4e}, {:.4e})",
            cols[0][i], cols[1][i], cols[2][i], cols[3][i], reference[0], reference[1], reference[2], reference[3]
        );
    }
    eprintln!("4/3 valve: max rel err over the sweep {err:.2e}");
    // Sign checks: +u feeds A from P and drains B to T; -u the reverse; centre: leakage.
    let i_plus = u.iter().position(|&x| (x - 0.5).abs() < 1e-9).unwrap();
    let i_minus = u.iter().position(|&x| (x + 0.5).abs() < 1e-9).unwrap();
    let i_zero = u.iter().position(|&x| x.abs() < 1e-9).unwrap();
    assert!(cols[1][i_plus] < 0.0 && cols[2][i_plus] > 0.0);
    assert!(cols[1][i_minus] > 0.0 && cols[2][i_minus] < 0.0);
    let leak = g * ((p_p - p_a) + (p_p - p_b));
    assert!(
        rel(cols[0][i_zero], leak) < 1e-6,
        "closed centre passes only leakage"
    );
    // Algebraic (rtol 1e-8, flow nominal 1e-5): 1e-6 relative, as for the orifice.
    assert!(err < 1e-6, "valve flows off by {err:e}");
    // Flow conservation through the valve.
    for i in 0..u.len() {
        let sum: f64 = cols.iter().map(|c| c[i]).sum();
        assert!(sum.abs() < 1e-12, "valve flows do not sum to zero: {sum}");
    }
}

// ---- the two units of thesis section 3.3 -------------------------------------------------

#[test]
fn hydraulic_supply_unit_settles_at_the_system_relief_setting() {
    // models/HydraulicSupply.mo: pump 45 l/min from rest; the system relief valve cracks
    // at 200 bar (differential), full at 210 bar for 60 l/min. A consumer draws about
    // 70 l/min from 2 s to 2.5 s; the accumulator covers the deficit.
    let r = run("models/HydraulicSupply.mo", None, &[]);
    let p_sys = r.at("supply.systemLine.p", 1.9);
    let q_pump = r.at("supply.pump.q", 1.9);
    let q_relief = r.at("supply.reliefSystem.q", 1.9);
    let q_protect = r.at("supply.reliefProtect.q", 1.9);
    let p_min = r
        .col("supply.systemLine.p")
        .iter()
        .zip(&r.time)
        .filter(|(_, &t)| t > 1.5)
        .fold(f64::INFINITY, |m, (&p, _)| m.min(p));
    let v_oil = r.at("supply.accumulator.V_oil", 1.9);
    eprintln!(
        "supply: system {:.2} bar, pump line {:.2} bar; pump {:.2} l/min = system relief {:.2} \
         + protecting relief {:.2e} l/min; accumulator {:.3} l; lowest pressure in the \
         consumer pulse {:.2} bar; consumer {:.2} l/min; back at {:.2} bar at 4 s",
        p_sys / 1e5,
        r.at("supply.pumpLine.p", 1.9) / 1e5,
        q_pump * 6e4,
        q_relief * 6e4,
        q_protect * 6e4,
        v_oil * 1e3,
        p_min / 1e5,
        r.at("consumerFlow.q", 2.25) * 6e4,
        r.last("supply.systemLine.p") / 1e5
    );
    // The relief valve holds the pressure inside its regulation range.
    assert!(
        p_sys - P_AMB > 200e5 && p_sys - P_AMB < 210e5,
        "system pressure {p_sys}"
    );
    // At steady state the whole pump flow leaves through the relief valves (mass balance;
    // all capacitances at rest). 1e-6: the steady state is reached to rtol 1e-6.
    assert!(rel(q_relief + q_protect, q_pump) < 1e-6);
    // The protecting valve stays closed: its flow is its seat leakage 1e-14 m3/(s.Pa) times
    // its pressure drop (0.013 l/min), to the integrator's 1e-6.
    let dp_protect = r.at("supply.pumpLine.p", 1.9) - P_AMB;
    assert!(
        rel(q_protect, 1e-14 * dp_protect) < 1e-6,
        "protecting valve open"
    );
    // The accumulator holds the system above its 100 bar precharge during the pulse and
    // the pressure recovers afterwards.
    assert!(p_min > 100e5 && p_min < p_sys);
    assert!(rel(r.last("supply.systemLine.p"), p_sys) < 1e-6);
}

#[test]
fn valve_controlled_cylinder_follows_position_steps() {
    // models/ValveCylinder.mo: steps of the command 0.05 -> 0.15 m (0.2 s) -> 0.08 m (1.2 s)
    // against a 100 kg / 1e5 N/m load with a 206 bar supply.
    let r = run("models/ValveCylinder.mo", None, &[]);
    let x_up = r.at("cylinder.x", 1.2);
    let x_end = r.last("cylinder.x");
    let (p_a, p_b) = (r.col("cylinder.p_A"), r.col("cylinder.p_B"));
    let p_max = p_a.iter().chain(&p_b).cloned().fold(0.0f64, f64::max);
    let p_lo = p_a
        .iter()
        .chain(&p_b)
        .cloned()
        .fold(f64::INFINITY, f64::min);
    let v = r.col("cylinder.v");
    let v_max = v.iter().cloned().fold(0.0f64, |m, x| m.max(x.abs()));
    let q_max = r.col("valve.P.q").iter().cloned().fold(0.0f64, f64::max);
    // Force balance at the held position: hydraulic force = spring force.
    let f_hyd = r.at("cylinder.f", 1.2);
    let f_spring = 1e5 * (x_up - 0.05);
    eprintln!(
        "valve-cylinder: x(1.2 s) = {x_up:.5} m (command 0.15), x(2 s) = {x_end:.5} m \
         (command 0.08); chamber pressures {:.1} .. {:.1} bar; peak speed {v_max:.3} m/s; \
         peak supply flow {:.2} l/min; held force {f_hyd:.1} N vs spring {f_spring:.1} N; \
         p_A = {:.2} bar, p_B = {:.2} bar at 1.2 s",
        p_lo / 1e5,
        p_max / 1e5,
        q_max * 6e4,
        r.at("cylinder.p_A", 1.2) / 1e5,
        r.at("cylinder.p_B", 1.2) / 1e5
    );
    // Proportional position control settles exponentially (time constant about 70 ms);
    // 1 mm after 1 s and after 0.8 s is a loose but meaningful bound (2 % of the steps).
    assert!((x_up - 0.15).abs() < 1e-3, "x = {x_up} after the step up");
    assert!(
        (x_end - 0.08).abs() < 1e-3,
        "x = {x_end} after the step down"
    );
    // Physically sensible: pressures between tank and supply, no cavitation.
    assert!(p_lo > 1e5 && p_max < 206e5, "pressures {p_lo} .. {p_max}");
    // Nearly at rest (v ~ 2e-4 m/s): the rod force balances the spring to within the
    // friction d·v plus the mass's m·a (a few N); 0.5 % of 10 kN.
    assert!(
        rel(f_hyd, f_spring) < 5e-3,
        "rod force {f_hyd} vs spring {f_spring}"
    );
}

#[test]
fn flange_pump_prescribed_pump_signal_source_and_sensors() {
    // OtherComponents.mo: the components no other rig uses. D = 10 cm3/rev, G_leak = 1e-12.
    let r = run("tests/hydraulics/OtherComponents.mo", None, &[]);
    let (d, g) = (10e-6 / (2.0 * PI), 1e-12);
    // Flange pump at 300 rad/s into a 2.5 mm orifice: shaft power = hydraulic power +
    // leakage loss, i.e. tau*w = q*dp + G*dp^2, at every row; and the steady pressure
    // solves D*w - G*dp = orifice(dp).
    let (tau, q, dp) = (r.col("pump.flange.tau"), r.col("pump.q"), r.col("pump.dp"));
    let w = 300.0;
    let mut e_power = 0.0f64;
    for i in 0..r.time.len() {
        let p_shaft = tau[i] * w;
        let p_hyd = q[i] * dp[i] + g * dp[i] * dp[i];
        e_power = e_power.max((p_shaft - p_hyd).abs() / (d * w * 200e5));
    }
    let a_o = PI / 4.0 * 2.5e-3f64.powi(2);
    let dp_ref = bisect(
        |x| orifice(a_o, x, dp_transition(a_o)) - (d * w - g * x),
        1.0,
        1e9,
    );
    let e_dp = rel(r.last("pump.dp"), dp_ref);
    let e_sensor = rel(r.last("dpPump.dp"), r.last("pump.dp"));
    // Prescribed-speed pump, w = 200 + 100 t, against 150 bar absolute.
    let (q2, t) = (r.col("pump2.q"), &r.time);
    let e_q2 = q2.iter().zip(t).fold(0.0f64, |m, (&q, &t)| {
        m.max(rel(q, d * (200.0 + 100.0 * t) - g * (150e5 - P_AMB)))
    });
    // Signal flow source 0.05 l/s through the flow sensor and the variable orifice (half
    // of 2 mm2 open): steady drop rho/2*(q/(Cd*A))^2.
    let q_feed = r.last("flowSensor.q");
    let a_v = 0.5 * 2e-6;
    let dp_valve_ref = RHO / 2.0 * (5e-5 / (CD * a_v)).powi(2);
    let e_valve = rel(r.last("feedLine.p") - P_AMB, dp_valve_ref);
    eprintln!(
        "flange pump: max power-balance error {e_power:.2e} of 200 bar*D*w; steady dp {:.3} bar \
         (reference {:.3} bar, rel err {e_dp:.2e}); relative pressure sensor rel err {e_sensor:.1e}; \
         prescribed-speed pump max rel err {e_q2:.2e}; flow sensor {q_feed:e} m3/s; variable \
         orifice drop {:.4} bar (reference {:.4} bar, rel err {e_valve:.2e})",
        r.last("pump.dp") / 1e5,
        dp_ref / 1e5,
        (r.last("feedLine.p") - P_AMB) / 1e5,
        dp_valve_ref / 1e5
    );
    // Algebraic identities (rtol 1e-8): rounding level, 1e-9.
    assert!(e_power < 1e-9, "pump power balance off by {e_power:e}");
    assert!(e_sensor < 1e-12 && e_q2 < 1e-9);
    assert!(rel(q_feed, 5e-5) < 1e-12);
    // Steady states after 1 s; the slowest time constant, the feed line's
    // (V/E)/(dq/dp) = 6.7e-14/(q/(2 dp)) ~ 80 ms for 30 bar, has decayed by e^-12: 1e-4.
    assert!(e_dp < 1e-4, "pump line pressure off by {e_dp:e}");
    assert!(e_valve < 1e-4, "variable orifice drop off by {e_valve:e}");
}
