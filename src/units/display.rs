//! Values in a variable's `displayUnit`: what `simulate --plot` draws and
//! `--display-units` writes (rad shown in deg, Pa in bar, K in degC, m3/s in l/min).

use crate::flat::Variable;

use super::parse::parse_unit;
use super::unit::Unit;

/// From a unit to a display unit of the same dimension: `y = (x*scale + offset -
/// offset_d)/scale_d`, an offset shift included (K to degC is fine for showing a value).
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayConversion {
    /// The unit the values are in, as declared.
    pub unit: String,
    /// The unit they are shown in.
    pub display: String,
    from: Unit,
    to: Unit,
}

impl DisplayConversion {
    /// From `unit` to `display`; `None` if either is not a unit expression or their
    /// dimensions differ (the unit check reports those, W402).
    pub fn new(unit: &str, display: &str) -> Option<DisplayConversion> {
        let from = parse_unit(unit).ok()??;
        let to = parse_unit(display).ok()??;
        from.same_dimension(&to).then(|| DisplayConversion {
            unit: unit.to_string(),
            display: display.to_string(),
            from,
            to,
        })
    }

    /// A variable's conversion to its `displayUnit`, if it declares both and they fit.
    pub fn of(v: &Variable) -> Option<DisplayConversion> {
        DisplayConversion::new(v.unit.as_deref()?, v.display_unit.as_deref()?)
    }

    /// A value in the unit, in the display unit.
    pub fn apply(&self, x: f64) -> f64 {
        self.from.convert(x, &self.to).unwrap_or(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn conv(u: &str, d: &str, x: f64) -> f64 {
        DisplayConversion::new(u, d).unwrap().apply(x)
    }

    /// Hand-computed: pi rad = 180 deg, 2.5e5 Pa = 2.5 bar, 300 K = 26.85 degC,
    /// 1e-3 m3/s = 60 l/min, 100 rad/s = 954.93 rpm, 0 degC = 32 degF.
    #[test]
    fn conversions_by_hand() {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
        assert!(close(conv("rad", "deg", std::f64::consts::PI), 180.0));
        assert!(close(conv("Pa", "bar", 2.5e5), 2.5));
        assert!(close(conv("K", "degC", 300.0), 26.85));
        assert!(close(conv("degC", "K", -273.15), 0.0));
        assert!(close(conv("m3/s", "l/min", 1e-3), 60.0));
        assert!(close(
            conv("rad/s", "rpm", 100.0),
            100.0 * 60.0 / (2.0 * std::f64::consts::PI)
        ));
        assert!(close(conv("degC", "degF", 0.0), 32.0));
        assert!(close(conv("degC", "degF", 100.0), 212.0));
        assert!(close(conv("m", "mm", 0.25), 250.0));
        assert_eq!(DisplayConversion::new("N", "bar"), None);
        assert_eq!(DisplayConversion::new("N", "N*m"), None);
    }
}
