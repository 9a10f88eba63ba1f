//! Residual and Jacobian of the compiled Somieski tape against hand-written Rust of the
//! same 10 equations, at the same inputs (BENCHMARKS.md, "Tape").
//!
//! `cargo bench --bench tape`

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

use oleo::driver::{flatten_request, ModelRequest};
use oleo::solve::dae::Dae;
use oleo::solve::runtime::{Compiled, Frozen, System};

#[path = "common/somieski_hand.rs"]
mod hand;

/// The Somieski model's compiled system (as `Simulation::new` builds it, without the
/// extra output tapes) and the hand-written layout of its y vector.
fn somieski() -> (System, hand::Layout10) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/ShimmySomieski.mo");
    let req = ModelRequest {
        file: path.into(),
        model: None,
        libs: Vec::new(),
        params: Vec::new(),
        ignore_env: true,
        units: oleo::units::UnitCheck::Off,
    };
    let (_, flat) = flatten_request(&req);
    let Ok(flat) = flat else {
        panic!("ShimmySomieski.mo does not flatten")
    };
    let Ok(mut dae) = Dae::build(&flat) else {
        panic!("ShimmySomieski.mo does not build")
    };
    let Ok(compiled) = Compiled::new(&mut dae, &[]) else {
        panic!("ShimmySomieski.mo does not compile")
    };
    let known = compiled.known_from(&dae.known_start);
    let held = vec![false; compiled.crossings.len()];
    let sys = System::new(
        compiled,
        known,
        Vec::new(),
        Frozen {
            held,
            initial: false,
            lambda: None,
        },
    );
    let mut layout = [0; 10];
    for (k, name) in hand::DAE10_NAMES.iter().enumerate() {
        let Some(i) = dae.y.iter().position(|e| e.name == *name) else {
            panic!("no `{name}` in the DAE's y")
        };
        layout[k] = i;
    }
    (sys, layout)
}

/// A consistent point on the limit cycle (alpha inside the linear range of both laws).
fn point(l: &hand::Layout10) -> (Vec<f64>, Vec<f64>) {
    let p = hand::Params::default();
    let x = [0.05, -3.0, 2e-3];
    let mut v = [0.0; 11];
    hand::outputs(&p, &x, &mut v);
    let mut y = vec![0.0; 10];
    for k in 0..10 {
        y[l[k]] = v[k + 1];
    }
    let mut f = [0.0; 3];
    hand::Ode3 { p }.rhs(&x, &mut f);
    let mut yp = vec![0.0; 10];
    for k in 0..3 {
        yp[l[k]] = f[k];
    }
    (y, yp)
}

/// The tape's iteration matrix `dF/dy + cj dF/dy'`, dense row-major with the rows in the
/// hand-written order, as IDA receives it: `System::eval_iteration_into` (the Jacobian
/// callback's values, one per pattern slot), then copied to the dense positions as the
/// sink does (from [`dense_positions`]).
fn tape_iteration_matrix(
    sys: &mut System,
    y: &[f64],
    yp: &[f64],
    cj: f64,
    positions: &[usize],
    values: &mut [f64],
    j: &mut [f64],
) {
    j[..100].fill(0.0);
    if let Err(e) = sys.eval_iteration_into(0.0, cj, y, yp, values) {
        panic!("iteration matrix failed: {e}")
    }
    for (v, &pos) in values.iter().zip(positions) {
        j[pos] = *v;
    }
}

/// Dense row-major position of each pattern slot, rows in hand-written order `row_of`.
fn dense_positions(row_of: &[usize; 10], pattern: &[(usize, usize)]) -> Vec<usize> {
    pattern.iter().map(|&(r, c)| row_of[r] * 10 + c).collect()
}

fn bench(c: &mut Criterion) {
    let (mut sys, l) = somieski();
    let p = hand::Params::default();
    let (y, yp) = point(&l);
    // Match the tape's residual rows to the hand-written ones by value at a point where
    // all ten differ, then check they agree.
    let mut r_tape = vec![0.0; 10];
    let mut r_hand = vec![0.0; 10];
    let (yq, ypq): (Vec<f64>, Vec<f64>) = (
        y.iter()
            .enumerate()
            .map(|(i, v)| v + 0.37 * (i as f64 + 1.0).sqrt())
            .collect(),
        yp.iter()
            .enumerate()
            .map(|(i, v)| v - 0.21 * (i as f64 + 2.0).ln())
            .collect(),
    );
    sys.eval_residual(0.0, &yq, &ypq, &mut r_tape)
        .unwrap_or_else(|e| panic!("{e}"));
    hand::dae10_residual(&p, &l, &yq, &ypq, &mut r_hand);
    let mut row_of = [usize::MAX; 10];
    for (i, rt) in r_tape.iter().enumerate() {
        let Some(k) = r_hand.iter().position(|rh| {
            (rh - rt).abs() <= 1e-9 * rt.abs().max(1.0)
                || (rh + rt).abs() <= 1e-9 * rt.abs().max(1.0)
        }) else {
            panic!("tape residual {i} = {rt} has no hand-written match in {r_hand:?}")
        };
        row_of[i] = k;
    }
    let cj = 1234.5;
    let (mut jt, mut jh) = (vec![0.0; 100], vec![0.0; 100]);
    let positions = dense_positions(&row_of, &sys.compiled.pattern);
    let mut values = vec![0.0; positions.len()];
    tape_iteration_matrix(&mut sys, &y, &yp, cj, &positions, &mut values, &mut jt);
    hand::dae10_iteration_matrix(&p, &l, &y, cj, &mut jh);
    for (i, (a, b)) in jt.iter().zip(&jh).enumerate() {
        // Rows may differ in sign (lhs - rhs written the other way round).
        assert!(
            (a.abs() - b.abs()).abs() <= 1e-9 * a.abs().max(1.0),
            "iteration matrix entry ({}, {}): tape {a}, hand {b}",
            i / 10,
            i % 10
        );
    }

    let mut g = c.benchmark_group("somieski_residual");
    g.bench_function("tape", |b| {
        b.iter(|| {
            let _ = sys.eval_residual(0.0, black_box(&y), black_box(&yp), &mut r_tape);
            black_box(&r_tape);
        })
    });
    g.bench_function("hand", |b| {
        b.iter(|| {
            hand::dae10_residual(
                black_box(&p),
                &l,
                black_box(&y),
                black_box(&yp),
                &mut r_hand,
            );
            black_box(&r_hand);
        })
    });
    g.finish();
    let mut g = c.benchmark_group("somieski_iteration_matrix");
    g.bench_function("tape", |b| {
        b.iter(|| {
            tape_iteration_matrix(
                &mut sys,
                black_box(&y),
                black_box(&yp),
                black_box(cj),
                &positions,
                &mut values,
                &mut jt,
            );
            black_box(&jt);
        })
    });
    g.bench_function("hand", |b| {
        b.iter(|| {
            hand::dae10_iteration_matrix(black_box(&p), &l, black_box(&y), black_box(cj), &mut jh);
            black_box(&jh);
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
