//! Whole Somieski simulation in-process (3 s, rtol 1e-8, rows every 1 ms): oleo's
//! library (build + compile + initialise + integrate, the flat model prepared once)
//! against the hand-written Rust + IDA program (BENCHMARKS.md, "Simulate").
//!
//! `cargo bench --bench simulate`

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

use oleo::diagnostics::Diagnostic;
use oleo::driver::{flatten_request, ModelRequest};
use oleo::solve::simulate::{SimOptions, Simulation, Sink};

#[path = "common/somieski_hand.rs"]
mod hand;

/// Keeps a checksum of the rows, so nothing is optimised away.
struct Sum(f64);

impl Sink for Sum {
    fn header(&mut self, _: &[String]) -> Result<(), Diagnostic> {
        Ok(())
    }
    fn row(&mut self, t: f64, values: &[f64]) -> Result<(), Diagnostic> {
        self.0 += t + values.iter().sum::<f64>();
        Ok(())
    }
}

fn bench(c: &mut Criterion) {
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
    let mut opts = SimOptions::from_experiment(&flat.experiment, Some(3.0), Some(1e-3), Some(1e-8));
    opts.linear_solver = oleo::solve::ida::LinearSolver::Dense;

    let mut g = c.benchmark_group("somieski_simulate_3s_rtol1e-8");
    g.sample_size(10);
    g.bench_function("oleo_library", |b| {
        b.iter(|| {
            let Ok(mut sim) = Simulation::new(&flat) else {
                panic!("build failed")
            };
            let mut sink = Sum(0.0);
            let Ok(stats) = sim.run(&opts, &mut sink) else {
                panic!("run failed")
            };
            black_box((sink.0, stats.steps))
        })
    });
    g.bench_function("oleo_library_from_file", |b| {
        b.iter(|| {
            let (_, flat) = flatten_request(&req);
            let Ok(flat) = flat else {
                panic!("flatten failed")
            };
            let Ok(mut sim) = Simulation::new(&flat) else {
                panic!("build failed")
            };
            let mut sink = Sum(0.0);
            let Ok(stats) = sim.run(&opts, &mut sink) else {
                panic!("run failed")
            };
            black_box((sink.0, stats.steps))
        })
    });
    g.bench_function("hand_rust_ida", |b| {
        b.iter(|| {
            let mut s = 0.0;
            let mut row = |t: f64, v: &[f64]| s += t + v.iter().sum::<f64>();
            let Ok(steps) = hand::simulate(3.0, 1e-3, 1e-8, 1e-10, &mut row) else {
                panic!("IDA failed")
            };
            black_box((s, steps))
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
