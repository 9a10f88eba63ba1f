//! Modelica language features the MSL needs (issue 14), each simulated and compared with
//! a closed form computed here.

mod components_common;
use components_common::{check, max_err, max_err_away_from, simulate, Run};

/// Enumerations: an enumeration parameter and an enumeration-valued variable select an
/// element of an array indexed by the enumeration type.
#[test]
fn enumeration_mode_selects_the_rate_of_an_array_indexed_by_the_type() {
    let r = simulate("tests/sim/EnumerationModes.mo", Run::default());
    let exact = |t: f64| {
        if t < 0.5 {
            (-t).exp()
        } else {
            (-0.5 - 4.0 * (t - 0.5)).exp()
        }
    };
    // Tolerance 1e-9 in the annotation; the switch is a time event, located exactly.
    check(
        "x",
        max_err_away_from(&r.time, &r.col("x"), &[0.5], 1e-3, exact),
        1e-7,
    );
    // The literal values are 1-based: slow = 1, fast = 2.
    check(
        "code",
        max_err_away_from(&r.time, &r.col("code"), &[0.5], 1e-3, |t| {
            if t < 0.5 {
                1.0
            } else {
                2.0
            }
        }),
        0.0,
    );
}

/// A signal's name and its closed form in time.
type Case = (&'static str, fn(f64) -> f64);

/// Redeclarations (spec 7.3): a component's new type keeps the declaration's modifiers
/// when it has no constraining clause and only the clause's otherwise; a redeclared package
/// changes both a constant and a function; in an extends clause and in a class body too.
#[test]
fn redeclared_components_and_classes_take_their_new_types_and_modifiers() {
    let r = simulate(
        "tests/sim/Redeclarations.mo",
        Run {
            model: Some("Redeclarations.Top"),
            ..Run::default()
        },
    );
    // Each pair: a signal and its closed form (offset + ramp or constant, times the
    // package's constant c or through its function f).
    let cases: [Case; 9] = [
        ("plain.z", |_| 1.0 * (0.5 + 1.0)),
        ("plain.w", |_| 7.0 + 1.0),
        ("swapped.kept.y", |t| 0.5 + 2.0 * t),
        ("swapped.z", |t| 10.0 * (0.5 + 2.0 * t)),
        ("swapped.dropped.y", |t| 2.0 + t),
        ("swapped.w", |t| 3.0 * (2.0 + t)),
        ("ext.kept.y", |t| 0.5 + 4.0 * t),
        ("ext.dropped.y", |t| 2.0 + 5.0 * t),
        ("ext.w", |t| 2.0 + 5.0 * t),
    ];
    for (name, exact) in cases {
        // Algebraic in time: exact up to rounding.
        check(name, max_err(&r.time, &r.col(name), exact), 1e-12);
    }
}

/// inner/outer (spec 5.4): each `outer` is the nearest enclosing `inner`, one instance.
#[test]
fn outer_elements_are_the_nearest_enclosing_inner_ones() {
    let r = simulate("tests/sim/InnerOuter.mo", Run::default());
    let cases: [Case; 3] = [
        ("top_body.f", |t| 2.0 * 9.81 * (1.0 + t)),
        ("moon.b1.f", |t| 3.0 * 1.62 * (1.0 + t)),
        ("moon.b2.f", |t| 2.0 * 1.62 * (1.0 + t)),
    ];
    for (name, exact) in cases {
        check(name, max_err(&r.time, &r.col(name), exact), 1e-12);
    }
    // Shared, not copied: the bodies add no world variables of their own.
    assert!(r.names.iter().all(|n| !n.starts_with("moon.b1.world")));
}

/// Functions over arrays of unknown size: each call's sizes give the function's sizes.
#[test]
fn functions_with_unsized_array_inputs_and_outputs_compute_their_closed_forms() {
    let r = simulate("tests/sim/ArrayFunctions.mo", Run::default());
    let cases: [Case; 9] = [
        ("a", |t| 6.0 * t),
        ("b", |_| 15.0),
        ("c[1]", |t| 2.0 * t),
        ("c[2]", |t| 4.0 * t),
        ("c[3]", |t| 6.0 * t),
        ("d[1]", |t| 3.0 * t),
        ("d[2]", |_| 3.0),
        ("m", |_| 2.0),
        // The first table entry not below 2.5.
        ("e", |_| 3.0),
    ];
    for (name, exact) in cases {
        check(name, max_err(&r.time, &r.col(name), exact), 1e-12);
    }
}
