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

/// Record bindings: `R(...)` binds fields by position and name, `r = other` field by field.
#[test]
fn records_bound_by_constructors_and_by_other_records_take_each_field() {
    let r = simulate("tests/sim/RecordBindings.mo", Run::default());
    // d2 = d1 = (10, 2, 30); d3 = (t, 2t, 3).
    check(
        "s",
        max_err(&r.time, &r.col("s"), |t| 42.0 + 3.0 * t + 3.0),
        1e-12,
    );
    check("d3.b", max_err(&r.time, &r.col("d3.b"), |t| 2.0 * t), 1e-12);
}

/// Functions evaluated while flattening: a parameter's value and an array's size come from
/// calls, an Integer input sizes the outputs, an algorithm assigns a tuple of outputs.
#[test]
fn functions_called_in_parameters_and_sizes_are_evaluated_before_the_run() {
    let r = simulate("tests/sim/FlattenTimeFunctions.mo", Run::default());
    // n = 4 (1, 3, 6, 10 below 12), t = triangular numbers, x[i] = exp(-t[i] time).
    let cases: [Case; 11] = [
        ("x[1]", |t| (-t).exp()),
        ("x[2]", |t| (-3.0 * t).exp()),
        ("x[3]", |t| (-6.0 * t).exp()),
        ("x[4]", |t| (-10.0 * t).exp()),
        ("q[1,1]", |_| 1.0),
        ("q[1,2]", |_| 2.0),
        ("q[2,1]", |_| 2.0),
        ("q[2,2]", |_| 4.0),
        ("s", |_| 10.0),
        ("y[2]", |_| 3.0),
        ("y[3]", |_| 6.0),
    ];
    for (name, exact) in cases {
        // The states at the solver's tolerance (1e-6 relative by default).
        check(name, max_err(&r.time, &r.col(name), exact), 1e-5);
    }
}

/// A closed form that captures other closed forms.
type Exact = Box<dyn Fn(f64) -> f64>;

/// Algorithm sections in a model: statements in order, `if` branches as if-expressions,
/// a `for` loop, a `when` statement counting samples, an assert guarded by its branch.
#[test]
fn model_algorithms_compute_their_assignments_in_statement_order() {
    let r = simulate("tests/sim/ModelAlgorithms.mo", Run::default());
    let x = |t: f64| (-t).exp();
    let b = move |t: f64| 2.0 * x(t) + 0.5;
    let cases: [(&str, Exact); 5] = [
        ("a", Box::new(move |t| 2.0 * x(t))),
        ("b", Box::new(b)),
        ("c", Box::new(move |t| if t > 0.5 { -b(t) } else { b(t) })),
        ("total", Box::new(move |t| 10.0 * 2.0 * x(t))),
        // Ticks at 0.25, 0.5, 0.75, 1.0; held = 10 ticks.
        (
            "held",
            Box::new(|t| 10.0 * ((t / 0.25 + 1e-9).floor()).min(4.0)),
        ),
    ];
    for (name, exact) in cases {
        let col = r.col(name);
        let err = r
            .time
            .iter()
            .zip(&col)
            .filter(|(t, _)| [0.25, 0.5, 0.75, 1.0].iter().all(|e| (*t - e).abs() > 1e-3))
            .map(|(t, y)| (y - exact(*t)).abs())
            .fold(0.0, f64::max);
        // Tolerance 1e-9 in the annotation: x to about 1e-8, total = 20 x.
        check(name, err, 1e-6);
    }
}

/// An edge of a Boolean defined by an equation fires its `when` at that event.
#[test]
fn an_edge_of_a_defined_boolean_fires_at_its_event() {
    let r = simulate("tests/sim/EdgeOfDefinedBoolean.mo", Run::default());
    let since = |t: f64| if t > 0.3 { t - 0.3 } else { 0.0 };
    // The switch is a time event, located to rounding.
    check(
        "sinceOff",
        max_err_away_from(&r.time, &r.col("sinceOff"), &[0.3], 1e-3, since),
        1e-9,
    );
}

/// Iterators without a range take the size of the dimension they index.
#[test]
fn iterators_without_a_range_span_the_arrays_they_index() {
    let r = simulate("tests/sim/ImplicitRanges.mo", Run::default());
    let cases: [Case; 9] = [
        ("pairSum", |_| 4.0),
        ("x[1]", |t| (-t).exp()),
        ("x[2]", |t| (-2.0 * t).exp()),
        ("x[3]", |t| (-3.0 * t).exp()),
        ("x[4]", |t| (-4.0 * t).exp()),
        ("total", |_| 10.0),
        ("rowSums[1]", |_| 6.0),
        ("rowSums[2]", |_| 15.0),
        ("weighted", |_| 30.0),
    ];
    for (name, exact) in cases {
        // Tolerance 1e-9 in the annotation.
        check(name, max_err(&r.time, &r.col(name), exact), 1e-7);
    }
}

/// `cat(k, ...)` joins arrays along dimension k, row-major; `matrix`; matrix powers.
#[test]
fn cat_joins_arrays_along_any_dimension() {
    let r = simulate("tests/sim/ArrayConcatenation.mo", Run::default());
    let cases: [Case; 14] = [
        ("col[1,1]", |t| t),
        ("col[2,1]", |_| 2.0),
        ("cube[1,2]", |t| 3.0 * t),
        ("cube[2,1]", |_| 0.0),
        ("none[1,2]", |_| 0.0),
        ("c[1,2]", |t| 2.0 * t),
        ("c[1,3]", |_| 5.0),
        ("c[2,1]", |t| 3.0 * t),
        ("c[2,3]", |_| 6.0),
        ("d[2,2]", |t| 4.0 * t),
        ("d[3,1]", |_| 7.0),
        ("d[3,2]", |_| 8.0),
        ("e[3]", |_| 3.0),
        ("e[5]", |_| 5.0),
    ];
    for (name, exact) in cases {
        check(name, max_err(&r.time, &r.col(name), exact), 1e-12);
    }
}

/// Boolean as an index type: the range `Boolean` and Boolean subscripts.
#[test]
fn boolean_indices_select_false_then_true() {
    let r = simulate("tests/sim/BooleanIndices.mo", Run::default());
    // Elements are named by position: y[1] is y[false].
    check("y[1]", max_err(&r.time, &r.col("y[1]"), |t| -t), 1e-12);
    check("y[2]", max_err(&r.time, &r.col("y[2]"), |t| 2.0 * t), 1e-12);
    check(
        "selected",
        max_err_away_from(&r.time, &r.col("selected"), &[0.5], 1e-3, |t| {
            if t > 0.5 {
                10.0 * t
            } else {
                t
            }
        }),
        1e-12,
    );
}
