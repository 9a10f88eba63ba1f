//! The expression compiler on arbitrary expressions: parse the input as an expression,
//! flatten it as the right-hand side of `w = <input>` in a small model (so names, calls
//! and array operations are translated as in a real model), then build the expression
//! graph, differentiate it (partials by every leaf, total time derivative), find its zero
//! crossings, compile residual, Jacobian and crossing tapes and evaluate them at a few
//! points. Oracle: no panic, the tape agrees with the graph evaluator bit for bit (NaN as
//! NaN), as `docs/ARCHITECTURE.md` promises, and its native code with its interpreter.
//! Last, the whole model goes through DAE assembly and initialisation as `oleo simulate`
//! would.
#![no_main]

use std::path::PathBuf;
use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;
use oleo::diagnostics::SourceMap;
use oleo::driver::{flatten_request, ModelRequest};
use oleo::expr::{
    BinaryOp, CrossingTape, Env, EvalOptions, ExprGraph, JacobianTape, Leaf, NodeId, Sym, Tape,
};
use oleo::flat::Equation;

fn scratch() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("oleo-fuzz-expr-{}", std::process::id()));
        std::fs::create_dir_all(&d).expect("scratch folder");
        d
    })
}

const POINTS: [[f64; 5]; 3] = [
    [0.5, -0.25, 1.5, 2.0, 0.0],
    [-3.0, 7.0, 0.0, 1e-3, 1.0],
    [1e8, -1e-8, 2.5, -2.0, 0.25],
];

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // Only a single expression: no statement or class may leak into the model.
    let mut sources = SourceMap::new();
    let id = sources.add("expr".to_string(), text.to_string());
    if oleo::syntax::parse_expression(id, text).is_err() || text.contains("//") {
        return;
    }
    let model = format!(
        "model F\n  parameter Real p = 1.5;\n  parameter Real v[3] = {{1, 2, 3}};\n  \
         Real x(start = 0.5);\n  Real y(start = -0.25);\n  Real w;\n\
         equation\n  der(x) = y;\n  der(y) = -x;\n  w = ({text}\n);\nend F;\n"
    );
    let file = scratch().join("F.mo");
    std::fs::write(&file, model).expect("write scratch file");
    let req = ModelRequest {
        file,
        ignore_env: true,
        ..Default::default()
    };
    let (_lib, flat) = flatten_request(&req);
    let Ok(flat) = flat else {
        return;
    };
    let Some((lhs, rhs)) = flat.equations.iter().rev().find_map(|e| match e {
        Equation::Equal { lhs, rhs, .. } => Some((lhs, rhs)),
        _ => None,
    }) else {
        return;
    };

    // Graph: every variable (parameters too) is a symbol numbered by its VarId.
    let n = flat.variables.len();
    let mut g = ExprGraph::new();
    let syms: Vec<NodeId> = (0..n).map(|v| g.sym(Sym(v as u32))).collect();
    let zero = g.zero();
    let mut var = |v: usize| syms.get(v).copied().unwrap_or(zero);
    let (Ok(l), Ok(r)) = (g.from_flat(lhs, &mut var), g.from_flat(rhs, &mut var)) else {
        return;
    };
    let res = g.binary(BinaryOp::Sub, l, r);
    g.find_crossings(&[res], &mut |_| true);

    // Partials by every leaf the residual uses, and the total time derivative.
    let support = g.support(res);
    let mut outputs = vec![res];
    for &leaf in &support {
        if let Ok(d) = g.diff(res, leaf) {
            outputs.push(d);
        }
    }
    if !support.iter().any(|l| matches!(l, Leaf::Der(_))) {
        if let Ok(d) = g.time_derivative_der(res, &|_| false) {
            outputs.push(d);
        }
    }
    // Inputs: every symbol, its derivative and pre value.
    let mut inputs: Vec<Leaf> = Vec::new();
    for v in 0..n as u32 {
        inputs.extend([Leaf::Sym(Sym(v)), Leaf::Der(Sym(v)), Leaf::Pre(Sym(v))]);
    }
    let Ok(tape) = Tape::compile(&g, &outputs, &inputs) else {
        return;
    };
    let jac = JacobianTape::compile(&mut g, &[res], &support, &inputs);
    let crossings = CrossingTape::compile(&g, &inputs);
    let held = vec![false; g.crossings().len()];

    for p in POINTS {
        let value = |k: usize| p[k % p.len()] + k as f64 * 0.125;
        let syms_v: Vec<f64> = (0..n).map(value).collect();
        let ders_v: Vec<f64> = (0..n).map(|k| value(k + 1)).collect();
        let pres_v: Vec<f64> = (0..n).map(|k| value(k + 2)).collect();
        let mut in_v = Vec::with_capacity(3 * n);
        for k in 0..n {
            in_v.extend([syms_v[k], ders_v[k], pres_v[k]]);
        }
        let t = p[4];
        let opts = EvalOptions {
            held: Some(&held),
            lambda: Some(0.5),
            ..EvalOptions::default()
        };
        let mut out_tape = vec![0.0; outputs.len()];
        let mut scratch = Vec::new();
        let r_tape = tape.eval_with(&in_v, t, &opts, &mut out_tape, &mut scratch);
        let env = Env {
            syms: &syms_v,
            ders: &ders_v,
            pres: &pres_v,
            time: t,
            options: opts,
        };
        let mut out_graph = vec![0.0; outputs.len()];
        let r_graph = g.eval_many(&outputs, &env, &mut out_graph);
        // Functions are not in scope here (no table): both must then fail alike.
        if r_tape.is_ok() || r_graph.is_ok() {
            for (k, (a, b)) in out_tape.iter().zip(&out_graph).enumerate() {
                assert!(
                    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                    "tape and graph disagree on output {k}: {a} vs {b} for {text:?}"
                );
            }
        }
        // Native code (when the tape has it) against the interpreter, errors included.
        let mut out_int = vec![0.0; outputs.len()];
        let r_int = tape.eval_interpreted(&in_v, t, &opts, &mut out_int, &mut scratch);
        assert_eq!(
            r_tape.is_ok(),
            r_int.is_ok(),
            "native {r_tape:?} vs interpreter {r_int:?} for {text:?}"
        );
        for (k, (a, b)) in out_tape.iter().zip(&out_int).enumerate() {
            assert!(
                a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                "native and interpreted tape disagree on output {k}: {a} vs {b} for {text:?}"
            );
        }
        if let Ok(j) = &jac {
            let mut vals = vec![0.0; j.entries.len()];
            let _ = j.eval(&in_v, t, &held, &mut vals, &mut scratch);
        }
        if let Ok(c) = &crossings {
            let mut gv = vec![0.0; c.len()];
            let _ = c.eval_functions(&in_v, t, &opts, &mut gv, &mut scratch);
            let mut live = vec![false; c.len()];
            let _ = c.relations_live(&in_v, t, &opts, &mut live, &mut scratch);
        }
    }

    // The whole model as the simulator sees it.
    if oleo::flatten::check_balance(&flat).is_ok() {
        if let Ok(mut sim) = oleo::solve::simulate::Simulation::new(&flat) {
            let _ = sim.initialize(0.0);
        }
    }
});
