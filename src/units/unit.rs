//! A physical unit as the checker sees it: a vector of rational exponents over the seven
//! SI base dimensions, a scale to SI and an offset (for `degC`, `degF`).
//!
//! Radians and steradians are dimensionless, as in SI since 2019 and in OpenModelica's
//! unit check: `v = r*w` (m/s = m * rad/s) and `P = tau*w` (W = N.m * rad/s) are
//! consistent, and an angle equated with an angular speed still fails on the s^-1.

use std::fmt;

/// The SI base dimensions, in the order of [`Unit::dims`] and of the canonical text.
pub const BASE: [&str; 7] = ["kg", "m", "s", "A", "K", "mol", "cd"];

/// Index of each base dimension in [`Unit::dims`].
pub const KG: usize = 0;
pub const M: usize = 1;
pub const S: usize = 2;
pub const A: usize = 3;
pub const K: usize = 4;
pub const MOL: usize = 5;
pub const CD: usize = 6;

/// A reduced fraction with a positive denominator: exponents such as 2, -1 or 1/2.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Ratio {
    num: i32,
    den: i32,
}

fn gcd(a: i64, b: i64) -> i64 {
    let (mut a, mut b) = (a.abs(), b.abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

impl Ratio {
    pub const ZERO: Ratio = Ratio { num: 0, den: 1 };
    pub const ONE: Ratio = Ratio { num: 1, den: 1 };

    /// `num/den` reduced; `None` for a zero denominator or a result outside `i32`.
    pub fn new(num: i64, den: i64) -> Option<Ratio> {
        if den == 0 {
            return None;
        }
        let g = gcd(num, den).max(1);
        let (mut n, mut d) = (num / g, den / g);
        if d < 0 {
            (n, d) = (-n, -d);
        }
        Some(Ratio {
            num: i32::try_from(n).ok()?,
            den: i32::try_from(d).ok()?,
        })
    }

    pub fn int(n: i32) -> Ratio {
        Ratio { num: n, den: 1 }
    }

    pub fn num(self) -> i32 {
        self.num
    }

    pub fn den(self) -> i32 {
        self.den
    }

    pub fn is_zero(self) -> bool {
        self.num == 0
    }

    pub fn checked_add(self, o: Ratio) -> Option<Ratio> {
        Ratio::new(
            i64::from(self.num) * i64::from(o.den) + i64::from(o.num) * i64::from(self.den),
            i64::from(self.den) * i64::from(o.den),
        )
    }

    pub fn checked_mul(self, o: Ratio) -> Option<Ratio> {
        Ratio::new(
            i64::from(self.num) * i64::from(o.num),
            i64::from(self.den) * i64::from(o.den),
        )
    }

    pub fn recip(self) -> Option<Ratio> {
        Ratio::new(i64::from(self.den), i64::from(self.num))
    }

    pub fn to_f64(self) -> f64 {
        f64::from(self.num) / f64::from(self.den)
    }

    /// The fraction with a denominator of at most 100 equal to `x` (to 1e-9), if any:
    /// `0.5` is 1/2, `1/3.0` is 1/3, `0.4142` is none.
    pub fn from_f64(x: f64) -> Option<Ratio> {
        if !x.is_finite() || x.abs() > 1e6 {
            return None;
        }
        (1..=100i64).find_map(|d| {
            let n = (x * d as f64).round();
            ((n / d as f64 - x).abs() <= 1e-9 * x.abs().max(1.0))
                .then(|| Ratio::new(n as i64, d))
                .flatten()
        })
    }
}

impl std::ops::Neg for Ratio {
    type Output = Ratio;

    fn neg(self) -> Ratio {
        Ratio {
            num: -self.num,
            den: self.den,
        }
    }
}

impl fmt::Display for Ratio {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.den == 1 {
            write!(f, "{}", self.num)
        } else {
            write!(f, "({}/{})", self.num, self.den)
        }
    }
}

/// A unit: `value_in_SI = value * scale + offset`, dimension `prod(BASE[i]^dims[i])`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub dims: [Ratio; 7],
    pub scale: f64,
    pub offset: f64,
}

impl Unit {
    /// The unit `"1"`.
    pub const ONE: Unit = Unit {
        dims: [Ratio::ZERO; 7],
        scale: 1.0,
        offset: 0.0,
    };

    /// A base dimension to the power 1.
    pub fn base(i: usize) -> Unit {
        let mut u = Unit::ONE;
        u.dims[i] = Ratio::ONE;
        u
    }

    /// `prod(BASE[i]^e[i]) * scale` from integer exponents (for the symbol table).
    pub fn si(e: [i32; 7], scale: f64) -> Unit {
        Unit {
            dims: e.map(Ratio::int),
            scale,
            offset: 0.0,
        }
    }

    pub fn is_dimensionless(&self) -> bool {
        self.dims.iter().all(|d| d.is_zero())
    }

    pub fn has_offset(&self) -> bool {
        self.offset != 0.0
    }

    /// The same unit without its offset: a temperature difference in degC is one in K.
    pub fn without_offset(self) -> Unit {
        Unit {
            offset: 0.0,
            ..self
        }
    }

    /// Product (offsets dropped: a product of offset quantities has no offset).
    pub fn mul(&self, o: &Unit) -> Option<Unit> {
        let mut dims = self.dims;
        for (d, e) in dims.iter_mut().zip(&o.dims) {
            *d = d.checked_add(*e)?;
        }
        Some(Unit {
            dims,
            scale: self.scale * o.scale,
            offset: 0.0,
        })
    }

    pub fn div(&self, o: &Unit) -> Option<Unit> {
        self.mul(&o.powr(Ratio::int(-1))?)
    }

    /// The unit to a rational power (offset dropped unless the power is 1).
    pub fn powr(&self, p: Ratio) -> Option<Unit> {
        if p == Ratio::ONE {
            return Some(*self);
        }
        let mut dims = self.dims;
        for d in &mut dims {
            *d = d.checked_mul(p)?;
        }
        Some(Unit {
            dims,
            scale: self.scale.powf(p.to_f64()),
            offset: 0.0,
        })
    }

    /// Same dimension (what a display unit needs: it can show the quantity).
    pub fn same_dimension(&self, o: &Unit) -> bool {
        self.dims == o.dims
    }

    /// Equivalent for the check: same dimension, scale and offset (`"mm"` is not `"m"`,
    /// `"degC"` is not `"K"`: an equation mixing them is off by a factor or a shift).
    pub fn equivalent(&self, o: &Unit) -> bool {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1e-300);
        self.dims == o.dims
            && close(self.scale, o.scale)
            && (self.offset - o.offset).abs() <= 1e-9 * self.offset.abs().max(1.0)
    }

    /// A value in this unit expressed in `to` (`None` if the dimensions differ):
    /// through SI, `x * scale + offset`, so K to degC shifts and rad to deg scales.
    pub fn convert(&self, x: f64, to: &Unit) -> Option<f64> {
        self.same_dimension(to)
            .then(|| (x * self.scale + self.offset - to.offset) / to.scale)
    }
}

/// Named units the canonical text uses for SI-scaled dimensions (a torque and an energy
/// both print as `N.m`; `J`, `Hz` and `Bq` would mislead for one of their uses).
const NAMED: [(&str, [i32; 7]); 11] = [
    ("N", [1, 1, -2, 0, 0, 0, 0]),
    ("N.m", [1, 2, -2, 0, 0, 0, 0]),
    ("Pa", [1, -1, -2, 0, 0, 0, 0]),
    ("W", [1, 2, -3, 0, 0, 0, 0]),
    ("C", [0, 0, 1, 1, 0, 0, 0]),
    ("V", [1, 2, -3, -1, 0, 0, 0]),
    ("Ohm", [1, 2, -3, -2, 0, 0, 0]),
    ("F", [-1, -2, 4, 2, 0, 0, 0]),
    ("H", [1, 2, -2, -2, 0, 0, 0]),
    ("Wb", [1, 2, -2, -1, 0, 0, 0]),
    ("T", [1, 0, -2, -1, 0, 0, 0]),
];

impl fmt::Display for Unit {
    /// Canonical text in Modelica syntax over the base units (`kg.m/s2`, `1/s`), a named
    /// unit where one fits exactly (`N`, `Pa`), `degC`/`degF` for those offsets, and a
    /// scale factor in front when it is not 1 (`0.001*m`).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs();
        if !close(self.scale, 1.0) || self.offset != 0.0 {
            if let Some(name) = self.scaled_name() {
                return f.write_str(name);
            }
        }
        if self.offset != 0.0 {
            write!(f, "{}+", crate::flat::format_real(self.offset))?;
        }
        if !close(self.scale, 1.0) {
            write!(f, "{}*", crate::flat::format_real(self.scale))?;
        }
        if let Some((name, _)) = NAMED.iter().find(|(_, e)| self.dims == e.map(Ratio::int)) {
            return f.write_str(name);
        }
        let factor = |i: usize, e: Ratio| {
            if e == Ratio::ONE {
                BASE[i].to_string()
            } else {
                format!("{}{e}", BASE[i])
            }
        };
        let num: Vec<String> = (0..7)
            .filter(|&i| self.dims[i].num() > 0)
            .map(|i| factor(i, self.dims[i]))
            .collect();
        let den: Vec<String> = (0..7)
            .filter(|&i| self.dims[i].num() < 0)
            .map(|i| factor(i, -self.dims[i]))
            .collect();
        let num = if num.is_empty() {
            "1".to_string()
        } else {
            num.join(".")
        };
        match den.len() {
            0 => f.write_str(&num),
            1 => write!(f, "{num}/{}", den[0]),
            _ => write!(f, "{num}/({})", den.join(".")),
        }
    }
}

/// Scaled and offset units messages name rather than print as a factor.
const SCALED: [&str; 34] = [
    "degC", "degF", "degRk", "deg", "deg/s", "rev", "rev/min", "bar", "mbar", "kPa", "MPa", "GPa",
    "mm", "cm", "km", "mm/s", "km/h", "mm2", "cm2", "cm3", "l", "l/min", "g", "ms", "min", "h",
    "d", "kN", "kN.m", "kW", "kJ", "kHz", "mA", "kV",
];

impl Unit {
    fn scaled_name(&self) -> Option<&'static str> {
        SCALED.into_iter().find(|n| {
            super::parse::parse_unit(n)
                .ok()
                .flatten()
                .is_some_and(|u| u.equivalent(self))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratios_reduce_and_round_trip() {
        assert_eq!(Ratio::new(2, 4), Some(Ratio::new(1, 2).unwrap()));
        assert_eq!(Ratio::new(1, -2).unwrap().to_string(), "(-1/2)");
        assert_eq!(Ratio::new(1, 0), None);
        assert_eq!(Ratio::from_f64(0.5), Ratio::new(1, 2));
        assert_eq!(Ratio::from_f64(1.0 / 3.0), Ratio::new(1, 3));
        assert_eq!(Ratio::from_f64(-2.0), Some(Ratio::int(-2)));
        assert_eq!(Ratio::from_f64(std::f64::consts::SQRT_2), None);
    }

    #[test]
    fn canonical_text() {
        let n = Unit::si([1, 1, -2, 0, 0, 0, 0], 1.0);
        assert_eq!(n.to_string(), "N");
        assert_eq!(Unit::si([0, 1, -1, 0, 0, 0, 0], 1.0).to_string(), "m/s");
        assert_eq!(Unit::si([0, 0, -1, 0, 0, 0, 0], 1.0).to_string(), "1/s");
        assert_eq!(
            Unit::si([1, -3, -1, 0, 0, 0, 0], 1.0).to_string(),
            "kg/(m3.s)"
        );
        assert_eq!(Unit::si([0, 1, 0, 0, 0, 0, 0], 1e-3).to_string(), "mm");
        assert_eq!(Unit::si([0, 1, 0, 0, 0, 0, 0], 2e-3).to_string(), "0.002*m");
        let rpm = Unit::si([0, 0, -1, 0, 0, 0, 0], std::f64::consts::PI / 30.0);
        assert_eq!(rpm.to_string(), "rev/min");
        assert_eq!(Unit::ONE.to_string(), "1");
        let root = Unit::base(M).powr(Ratio::new(1, 2).unwrap()).unwrap();
        assert_eq!(root.to_string(), "m(1/2)");
    }

    #[test]
    fn conversion_goes_through_si() {
        let k = Unit::base(K);
        let c = Unit {
            offset: 273.15,
            ..k
        };
        assert!((k.convert(300.0, &c).unwrap() - 26.85).abs() < 1e-12);
        assert!((c.convert(0.0, &k).unwrap() - 273.15).abs() < 1e-12);
        assert_eq!(k.convert(1.0, &Unit::base(M)), None);
    }
}
