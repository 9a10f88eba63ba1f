//! Modelica language features the MSL needs (issue 14), each simulated and compared with
//! a closed form computed here.

mod components_common;
use components_common::{check, max_err_away_from, simulate, Run};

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
