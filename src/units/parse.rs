//! Modelica unit strings (Modelica 3.6 §19.1) into [`Unit`]s.
//!
//! ```text
//! unit-expression  = unit-numerator [ "/" unit-denominator ]
//! unit-numerator   = "1" | unit-factors | "(" unit-expression ")"
//! unit-denominator = unit-factor | "(" unit-expression ")"
//! unit-factors     = unit-factor [ "." unit-factors ]
//! unit-factor      = unit-operand [ unit-exponent ]
//! unit-exponent    = [ "+" | "-" ] ( UNSIGNED-INTEGER | "(" UNSIGNED-INTEGER "/" UNSIGNED-INTEGER ")" )
//! unit-operand     = unit-symbol | unit-prefix unit-symbol
//! ```
//!
//! No spaces, one factor (or a parenthesised expression) after `/`: `"m/s/s"` and
//! `"J/kg.K"` are not unit expressions (`"m/s2"`, `"J/(kg.K)"` are). An operand is
//! first read as a symbol, then as prefix + symbol (`"min"` is minutes, `"mm"`
//! millimetres, `"T"` tesla); the exponent applies to the prefixed unit (`"mm2"` is
//! 1e-6 m2).

use super::unit::{Ratio, Unit, A, CD, K, KG, M, MOL, S};

/// Why a unit string is not a unit expression: the message, the character offset in the
/// string where it goes wrong, and what to write instead.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitError {
    pub message: String,
    pub at: usize,
    pub help: String,
}

/// Parse a `unit` or `displayUnit` string: `Ok(None)` for `""` (no unit given).
pub fn parse_unit(text: &str) -> Result<Option<Unit>, UnitError> {
    if text.is_empty() {
        return Ok(None);
    }
    let mut p = Parser {
        s: text.as_bytes(),
        text,
        i: 0,
    };
    let u = p.expression()?;
    if p.i < p.s.len() {
        return Err(p.unexpected());
    }
    Ok(Some(u))
}

/// The symbols oleo knows: the SI base and derived units, the units Modelica requires
/// beside them (min, h, d, l/L, eV, deg, debye) and those the MSL uses (bar, rev, rpm,
/// offset temperatures). `true`: takes an SI prefix.
fn symbol(name: &str) -> Option<(Unit, bool)> {
    use std::f64::consts::PI;
    let e = |kg, m, s, a, k, mol, cd| [kg, m, s, a, k, mol, cd];
    let si = |d: [i32; 7], scale: f64| Unit::si(d, scale);
    let base = |i: usize| Unit::base(i);
    Some(match name {
        "kg" => (base(KG), false),
        "g" => (si(e(1, 0, 0, 0, 0, 0, 0), 1e-3), true),
        "m" => (base(M), true),
        "s" => (base(S), true),
        "A" => (base(A), true),
        "K" => (base(K), true),
        "mol" => (base(MOL), true),
        "cd" => (base(CD), true),
        // Plane and solid angle are dimensionless (SI 2019; see unit.rs).
        "rad" | "sr" => (Unit::ONE, true),
        "Hz" | "Bq" => (si(e(0, 0, -1, 0, 0, 0, 0), 1.0), true),
        "N" => (si(e(1, 1, -2, 0, 0, 0, 0), 1.0), true),
        "Pa" => (si(e(1, -1, -2, 0, 0, 0, 0), 1.0), true),
        "J" => (si(e(1, 2, -2, 0, 0, 0, 0), 1.0), true),
        "W" | "var" => (si(e(1, 2, -3, 0, 0, 0, 0), 1.0), true),
        "C" => (si(e(0, 0, 1, 1, 0, 0, 0), 1.0), true),
        "V" => (si(e(1, 2, -3, -1, 0, 0, 0), 1.0), true),
        "F" => (si(e(-1, -2, 4, 2, 0, 0, 0), 1.0), true),
        "Ohm" => (si(e(1, 2, -3, -2, 0, 0, 0), 1.0), true),
        "S" => (si(e(-1, -2, 3, 2, 0, 0, 0), 1.0), true),
        "Wb" => (si(e(1, 2, -2, -1, 0, 0, 0), 1.0), true),
        "T" => (si(e(1, 0, -2, -1, 0, 0, 0), 1.0), true),
        "H" => (si(e(1, 2, -2, -2, 0, 0, 0), 1.0), true),
        "lm" => (base(CD), true),
        "lx" => (si(e(0, -2, 0, 0, 0, 0, 1), 1.0), true),
        "Gy" | "Sv" => (si(e(0, 2, -2, 0, 0, 0, 0), 1.0), true),
        "kat" => (si(e(0, 0, -1, 0, 0, 1, 0), 1.0), true),
        "min" => (si(e(0, 0, 1, 0, 0, 0, 0), 60.0), false),
        "h" => (si(e(0, 0, 1, 0, 0, 0, 0), 3600.0), false),
        "d" => (si(e(0, 0, 1, 0, 0, 0, 0), 86400.0), false),
        "l" | "L" => (si(e(0, 3, 0, 0, 0, 0, 0), 1e-3), true),
        "bar" => (si(e(1, -1, -2, 0, 0, 0, 0), 1e5), true),
        "eV" => (si(e(1, 2, -2, 0, 0, 0, 0), 1.602176634e-19), true),
        "debye" => (si(e(0, 1, 1, 1, 0, 0, 0), 1e-21 / 299792458.0), false),
        "deg" => (si(e(0, 0, 0, 0, 0, 0, 0), PI / 180.0), false),
        "rev" => (si(e(0, 0, 0, 0, 0, 0, 0), 2.0 * PI), false),
        "rpm" => (si(e(0, 0, -1, 0, 0, 0, 0), 2.0 * PI / 60.0), false),
        // Logarithmic and perceptual ratios (MSL: dB, phon, sone) are numbers.
        "dB" | "phon" | "sone" => (Unit::ONE, false),
        "degC" => (
            Unit {
                offset: 273.15,
                ..base(K)
            },
            false,
        ),
        "degF" => (
            Unit {
                scale: 5.0 / 9.0,
                offset: 459.67 * 5.0 / 9.0,
                ..base(K)
            },
            false,
        ),
        "degRk" => (si(e(0, 0, 0, 0, 1, 0, 0), 5.0 / 9.0), false),
        _ => return None,
    })
}

/// The SI prefixes (Modelica 3.6 list), two-letter `da` first.
const PREFIXES: [(&str, f64); 24] = [
    ("da", 1e1),
    ("Q", 1e30),
    ("R", 1e27),
    ("Y", 1e24),
    ("Z", 1e21),
    ("E", 1e18),
    ("P", 1e15),
    ("T", 1e12),
    ("G", 1e9),
    ("M", 1e6),
    ("k", 1e3),
    ("h", 1e2),
    ("d", 1e-1),
    ("c", 1e-2),
    ("m", 1e-3),
    ("u", 1e-6),
    ("n", 1e-9),
    ("p", 1e-12),
    ("f", 1e-15),
    ("a", 1e-18),
    ("z", 1e-21),
    ("y", 1e-24),
    ("r", 1e-27),
    ("q", 1e-30),
];

/// A symbol, or a prefix and a prefixable symbol.
fn operand(name: &str) -> Option<Unit> {
    if let Some((u, _)) = symbol(name) {
        return Some(u);
    }
    PREFIXES.iter().find_map(|(p, f)| {
        let rest = name.strip_prefix(p)?;
        match symbol(rest)? {
            (u, true) => Some(Unit {
                scale: u.scale * f,
                ..u
            }),
            _ => None,
        }
    })
}

/// Spelled-out or mis-cased names users write, with the symbol Modelica uses.
fn suggestion(name: &str) -> Option<String> {
    let lower = name.to_ascii_lowercase();
    let spelled = [
        ("meter", "m"),
        ("meters", "m"),
        ("metre", "m"),
        ("metres", "m"),
        ("second", "s"),
        ("seconds", "s"),
        ("sec", "s"),
        ("kilogram", "kg"),
        ("gram", "g"),
        ("newton", "N"),
        ("pascal", "Pa"),
        ("joule", "J"),
        ("watt", "W"),
        ("volt", "V"),
        ("ampere", "A"),
        ("amp", "A"),
        ("kelvin", "K"),
        ("radian", "rad"),
        ("radians", "rad"),
        ("degree", "deg"),
        ("degrees", "deg"),
        ("hertz", "Hz"),
        ("liter", "l"),
        ("litre", "l"),
        ("celsius", "degC"),
        ("hour", "h"),
        ("minute", "min"),
    ];
    if let Some((_, s)) = spelled.iter().find(|(w, _)| *w == lower) {
        return Some(format!("`{s}`"));
    }
    if let Some(s) = [
        "Pa", "Hz", "Ohm", "Wb", "mol", "rad", "deg", "degC", "bar", "kg",
    ]
    .iter()
    .find(|s| s.eq_ignore_ascii_case(name))
    {
        return Some(format!("`{s}`"));
    }
    // Two operands run together: `Nm` is `N.m`.
    (1..name.len()).find_map(|k| {
        let (a, b) = name.split_at(k);
        (operand(a).is_some() && operand(b).is_some()).then(|| format!("`{a}.{b}` (a product)"))
    })
}

struct Parser<'a> {
    s: &'a [u8],
    text: &'a str,
    i: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn error(&self, at: usize, message: impl Into<String>, help: impl Into<String>) -> UnitError {
        UnitError {
            message: message.into(),
            at,
            help: help.into(),
        }
    }

    /// What is wrong with the character at the cursor.
    fn unexpected(&self) -> UnitError {
        let at = self.i;
        let rest = self.text.get(at..).unwrap_or("");
        let Some(c) = rest.chars().next() else {
            return self.error(at, "the unit ends too early", "finish the unit expression");
        };
        let (what, help) = match c {
            '*' => (
                "`*` is not a unit operator".to_string(),
                "write products with a dot: `N.m`, `kg.m2`".to_string(),
            ),
            '^' => (
                "`^` is not a unit operator".to_string(),
                "write the exponent right after the symbol: `m2`, `s-1`".to_string(),
            ),
            ' ' | '\t' => (
                "a unit string has no spaces".to_string(),
                "write products with a dot: `N.m`".to_string(),
            ),
            '/' => (
                "only one factor may follow `/`".to_string(),
                "use an exponent or parentheses: `m/s2`, `J/(kg.K)`".to_string(),
            ),
            '.' if self.text[..at].contains('/') => (
                "a product after `/` needs parentheses".to_string(),
                "write `J/(kg.K)` or `J.kg-1.K-1`".to_string(),
            ),
            '.' => (
                "`1` stands alone: it cannot be a factor of a product".to_string(),
                "leave it out: `m`, or `1/s` for a reciprocal".to_string(),
            ),
            c if c.is_ascii_digit() => (
                format!("unexpected number `{c}`"),
                "an exponent follows a symbol (`m2`); a number alone may only be `1`".to_string(),
            ),
            c => (
                format!("unexpected `{c}`"),
                "unit expressions use symbols, `.`, `/`, exponents and parentheses".to_string(),
            ),
        };
        self.error(at, what, help)
    }

    fn eat(&mut self, c: u8) -> bool {
        if self.peek() == Some(c) {
            self.i += 1;
            true
        } else {
            false
        }
    }

    fn expression(&mut self) -> Result<Unit, UnitError> {
        let num = self.numerator()?;
        if !self.eat(b'/') {
            return Ok(num);
        }
        let den = if self.eat(b'(') {
            self.parenthesised()?
        } else {
            self.factor()?
        };
        num.div(&den).ok_or_else(|| self.overflow())
    }

    fn parenthesised(&mut self) -> Result<Unit, UnitError> {
        let u = self.expression()?;
        if !self.eat(b')') {
            return Err(if self.i >= self.s.len() {
                self.error(self.i, "`(` is not closed", "add the `)`")
            } else {
                self.unexpected()
            });
        }
        Ok(u)
    }

    fn numerator(&mut self) -> Result<Unit, UnitError> {
        if self.eat(b'(') {
            return self.parenthesised();
        }
        if self.peek() == Some(b'1') {
            self.i += 1;
            return Ok(Unit::ONE);
        }
        let mut u = self.factor()?;
        while self.eat(b'.') {
            let f = self.factor()?;
            u = u.mul(&f).ok_or_else(|| self.overflow())?;
        }
        Ok(u)
    }

    fn factor(&mut self) -> Result<Unit, UnitError> {
        let start = self.i;
        while self
            .peek()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == b'_')
        {
            self.i += 1;
        }
        if self.i == start {
            return Err(self.unexpected());
        }
        let name = &self.text[start..self.i];
        let Some(u) = operand(name) else {
            let help = match suggestion(name) {
                Some(s) => format!("did you mean {s}?"),
                None => "use an SI symbol (m, kg, s, A, K, mol, cd, N, Pa, J, W, V, rad, ...), \
                         optionally with a prefix (mm, kN, MPa)"
                    .to_string(),
            };
            return Err(self.error(start, format!("unknown unit `{name}`"), help));
        };
        match self.exponent()? {
            Some(e) => u.powr(e).ok_or_else(|| self.overflow()),
            None => Ok(u),
        }
    }

    fn exponent(&mut self) -> Result<Option<Ratio>, UnitError> {
        let start = self.i;
        let negative = match self.peek() {
            Some(b'-') => {
                self.i += 1;
                true
            }
            Some(b'+') => {
                self.i += 1;
                false
            }
            _ => false,
        };
        let r = if self.eat(b'(') {
            let n = self.integer()?;
            if !self.eat(b'/') {
                return Err(self.unexpected());
            }
            let d = self.integer()?;
            if !self.eat(b')') {
                return Err(self.unexpected());
            }
            Ratio::new(n, d).ok_or_else(|| {
                self.error(
                    start,
                    "an exponent's denominator is 0",
                    "write e.g. `m(1/2)`",
                )
            })?
        } else if self.peek().is_some_and(|c| c.is_ascii_digit()) {
            Ratio::new(self.integer()?, 1).ok_or_else(|| self.overflow())?
        } else if self.i > start {
            return Err(self.error(
                start,
                "a sign must be followed by an exponent",
                "write e.g. `s-1`",
            ));
        } else {
            return Ok(None);
        };
        Ok(Some(if negative { -r } else { r }))
    }

    fn integer(&mut self) -> Result<i64, UnitError> {
        let start = self.i;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.i += 1;
        }
        if self.i == start {
            return Err(self.unexpected());
        }
        self.text[start..self.i]
            .parse::<i64>()
            .ok()
            .filter(|n| *n <= 1_000_000)
            .ok_or_else(|| self.error(start, "the exponent is too large", "use a small exponent"))
    }

    fn overflow(&self) -> UnitError {
        self.error(self.i, "the exponents are too large", "use small exponents")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exponents (kg, m, s, A, K, mol, cd) and scale of a parsed unit.
    fn dims(text: &str) -> ([i32; 7], f64) {
        let u = parse_unit(text)
            .unwrap_or_else(|e| panic!("{text}: {e:?}"))
            .unwrap();
        for d in u.dims {
            assert_eq!(d.den(), 1, "{text}: rational exponent");
        }
        (u.dims.map(|d| d.num()), u.scale)
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs()
    }

    /// Hand-derived dimension vectors: N.m/rad = kg m2 s-2, rad dimensionless.
    #[test]
    fn derived_units_by_hand() {
        assert_eq!(dims("N.m/rad"), ([1, 2, -2, 0, 0, 0, 0], 1.0));
        assert_eq!(dims("m/s2"), ([0, 1, -2, 0, 0, 0, 0], 1.0));
        assert_eq!(dims("kg.m2"), ([1, 2, 0, 0, 0, 0, 0], 1.0));
        assert_eq!(dims("1"), ([0; 7], 1.0));
        assert_eq!(dims("rad"), ([0; 7], 1.0));
        assert_eq!(dims("rad/s"), ([0, 0, -1, 0, 0, 0, 0], 1.0));
        assert_eq!(dims("Pa"), ([1, -1, -2, 0, 0, 0, 0], 1.0));
        assert_eq!(dims("Pa.s"), ([1, -1, -1, 0, 0, 0, 0], 1.0));
        assert_eq!(dims("J/(kg.K)"), ([0, 2, -2, 0, -1, 0, 0], 1.0));
        assert_eq!(dims("J.kg-1.K-1"), dims("J/(kg.K)"));
        assert_eq!(dims("W/(m2.K)"), ([1, 0, -3, 0, -1, 0, 0], 1.0));
        assert_eq!(dims("V"), ([1, 2, -3, -1, 0, 0, 0], 1.0));
        assert_eq!(dims("Ohm"), ([1, 2, -3, -2, 0, 0, 0], 1.0));
        assert_eq!(dims("F"), ([-1, -2, 4, 2, 0, 0, 0], 1.0));
        assert_eq!(dims("H"), ([1, 2, -2, -2, 0, 0, 0], 1.0));
        assert_eq!(dims("S"), ([-1, -2, 3, 2, 0, 0, 0], 1.0));
        assert_eq!(dims("Wb"), ([1, 2, -2, -1, 0, 0, 0], 1.0));
        assert_eq!(dims("T"), ([1, 0, -2, -1, 0, 0, 0], 1.0));
        assert_eq!(dims("C"), ([0, 0, 1, 1, 0, 0, 0], 1.0));
        assert_eq!(dims("Hz"), ([0, 0, -1, 0, 0, 0, 0], 1.0));
        assert_eq!(dims("mol/s"), ([0, 0, -1, 0, 0, 1, 0], 1.0));
        assert_eq!(dims("cd"), ([0, 0, 0, 0, 0, 0, 1], 1.0));
        assert_eq!(dims("1/s"), ([0, 0, -1, 0, 0, 0, 0], 1.0));
        assert_eq!(dims("s-1"), dims("1/s"));
        assert_eq!(dims("m3/s"), ([0, 3, -1, 0, 0, 0, 0], 1.0));
        assert_eq!(dims("N.m.s/rad"), ([1, 2, -1, 0, 0, 0, 0], 1.0));
        assert_eq!(dims("(m/s)/s"), dims("m/s2"));
        assert_eq!(dims("m+2"), dims("m2"));
        assert_eq!(dims("kg.m.s-2"), dims("N"));
    }

    #[test]
    fn prefixes_and_scaled_units() {
        let (d, s) = dims("mm2");
        assert_eq!(d, [0, 2, 0, 0, 0, 0, 0]);
        assert!(close(s, 1e-6), "mm2 is (1e-3 m)^2");
        let (d, s) = dims("kN");
        assert_eq!(d, dims("N").0);
        assert!(close(s, 1e3));
        assert!(close(dims("MPa").1, 1e6));
        assert!(close(dims("GPa").1, 1e9));
        assert!(close(dims("uF").1, 1e-6));
        assert!(close(dims("g").1, 1e-3));
        assert!(close(dims("mg").1, 1e-6));
        assert!(close(dims("dam").1, 10.0));
        let (d, s) = dims("bar");
        assert_eq!(d, dims("Pa").0);
        assert!(close(s, 1e5));
        assert!(close(dims("mbar").1, 100.0));
        let (d, s) = dims("l/min");
        assert_eq!(d, dims("m3/s").0);
        assert!(close(s, 1e-3 / 60.0));
        assert_eq!(dims("min"), ([0, 0, 1, 0, 0, 0, 0], 60.0));
        assert_eq!(dims("h"), ([0, 0, 1, 0, 0, 0, 0], 3600.0));
        assert_eq!(dims("d"), ([0, 0, 1, 0, 0, 0, 0], 86400.0));
        assert!(close(dims("deg").1, std::f64::consts::PI / 180.0));
        let (d, s) = dims("rpm");
        assert_eq!(d, dims("rad/s").0);
        assert!(close(s, 2.0 * std::f64::consts::PI / 60.0));
        assert_eq!(dims("rev/min"), dims("rpm"));
        let (d, s) = dims("km/h");
        assert_eq!(d, dims("m/s").0);
        assert!(close(s, 1000.0 / 3600.0));
        assert!(
            close(dims("ms").1, 1e-3),
            "ms is milli-second, not metre-second"
        );
        assert!(close(dims("mN.m").1, 1e-3));
        // T is tesla on its own, tera as a prefix.
        assert_eq!(dims("T").0, [1, 0, -2, -1, 0, 0, 0]);
        assert!(close(dims("THz").1, 1e12));
    }

    #[test]
    fn offset_and_rational_units() {
        let c = parse_unit("degC").unwrap().unwrap();
        assert_eq!(c.dims.map(|d| d.num()), [0, 0, 0, 0, 1, 0, 0]);
        assert!(c.has_offset() && close(c.offset, 273.15));
        let f = parse_unit("degF").unwrap().unwrap();
        // 32 degF = 273.15 K, 212 degF = 373.15 K.
        assert!(close(32.0 * f.scale + f.offset, 273.15));
        assert!(close(212.0 * f.scale + f.offset, 373.15));
        assert!(!parse_unit("degRk").unwrap().unwrap().has_offset());
        let r = parse_unit("m(1/2)").unwrap().unwrap();
        assert_eq!(r.dims[M], Ratio::new(1, 2).unwrap());
        // The sign stands before the parenthesis (`Pa-(1/2)`), not inside.
        assert!(parse_unit("Pa(-1/2)").is_err());
        let r = parse_unit("Pa-(1/2)").unwrap().unwrap();
        assert_eq!(r.dims[S], Ratio::int(1));
        assert_eq!(r.dims[M], Ratio::new(1, 2).unwrap());
        assert_eq!(parse_unit(""), Ok(None));
    }

    fn err(text: &str) -> UnitError {
        parse_unit(text).expect_err(text)
    }

    #[test]
    fn invalid_unit_strings() {
        let e = err("N*m");
        assert_eq!(e.at, 1);
        assert!(e.message.contains('*') && e.help.contains("N.m"), "{e:?}");
        let e = err("meter");
        assert_eq!(e.at, 0);
        assert!(
            e.message.contains("meter") && e.help.contains("`m`"),
            "{e:?}"
        );
        // Only one factor after `/` (the SI rule the grammar encodes).
        let e = err("m/s/s");
        assert_eq!(e.at, 3);
        assert!(e.help.contains("m/s2"), "{e:?}");
        let e = err("J/kg.K");
        assert_eq!(e.at, 4);
        assert!(e.help.contains("J/(kg.K)"), "{e:?}");
        assert!(err("Nm").help.contains("N.m"));
        assert!(err("m^2").message.contains('^'));
        assert!(err("N m").message.contains("spaces"));
        assert_eq!(err("(m/s").message, "`(` is not closed");
        assert!(err("2").message.contains("number"));
        assert!(err("1.m").message.contains("stands alone"));
        assert!(err("m-").message.contains("sign"));
        assert!(err("pa").help.contains("`Pa`"));
        assert!(err("kkg").message.contains("kkg"), "kg takes no prefix");
        assert!(err("kmin").message.contains("kmin"));
        assert!(err("m/").message.contains("early"));
        assert!(err("m(1/0)").message.contains("denominator"));
        assert!(err("m99999999999").message.contains("large"));
    }

    /// Every unit string of Modelica.Units 4.0.0 (the SI, NonSI and Conversions types)
    /// is a unit expression oleo reads.
    #[test]
    fn every_msl_unit_parses() {
        let msl = [
            "1",
            "1/(A.s)",
            "1/K",
            "1/K2",
            "1/S",
            "1/cm2",
            "1/s",
            "A",
            "A.h",
            "A.m2",
            "A.m2/(J.s)",
            "A/m",
            "A/s",
            "Bq",
            "C",
            "C.m",
            "C.m2/V",
            "C/kg",
            "C/m2",
            "C/m3",
            "F",
            "F/m",
            "F/m2",
            "Gy",
            "Gy/s",
            "H",
            "H-1",
            "H/m",
            "Hz",
            "J",
            "J.m.s2/kg",
            "J.m.s2/kg2",
            "J.m2",
            "J.m2/kg",
            "J.m3/kg",
            "J/(K.s)",
            "J/(kg.K)",
            "J/(mol.K)",
            "J/K",
            "J/kg",
            "J/m",
            "J/m2",
            "J/m3",
            "J/m4",
            "J/mol",
            "K",
            "K/s",
            "N",
            "N.m",
            "N.m.s/rad",
            "N.m/A",
            "N.m/rad",
            "N.s",
            "N.s/m",
            "N/A",
            "N/m",
            "Ohm",
            "Ohm.m",
            "Ohm/K",
            "Ohm/K2",
            "Pa",
            "Pa.m3/kg",
            "Pa.s",
            "Pa.s/m",
            "Pa/K",
            "S",
            "S/m",
            "Sv",
            "T",
            "V",
            "V.A",
            "V.s",
            "V/m",
            "V/s",
            "W",
            "W.h",
            "W/(m2.K)",
            "W/(sr.m2)",
            "W/m2",
            "Wb",
            "Wb.m",
            "Wb/m",
            "bar",
            "cd/m2",
            "cm2",
            "cm2/(V.s)",
            "d",
            "dB",
            "deg",
            "degC",
            "degF",
            "degRk",
            "eV",
            "h",
            "kW.h",
            "kg",
            "kg.m/s",
            "kg.s2/m5",
            "kg/(m3.K)",
            "kg/m",
            "kg/m2",
            "kg/m3",
            "kg/mol",
            "kg/s",
            "km/h",
            "l",
            "lm",
            "lm/W",
            "lx",
            "lx.s",
            "m",
            "m-1",
            "m-2.s-1",
            "m-3",
            "m/s",
            "m/s2",
            "m/s3",
            "m2",
            "m2/(V.s)",
            "m2/(sr.J)",
            "m2/J",
            "m2/kg",
            "m2/mol",
            "m2/s",
            "m3",
            "m3/kg",
            "m3/mol",
            "m3/s",
            "min",
            "mol",
            "mol/kg",
            "mol/m3",
            "mol/s",
            "phon",
            "rad",
            "rad/s",
            "rad/s2",
            "rad/s3",
            "s",
            "s-1",
            "s-1.m-3",
            "s/m3",
            "s2/m2",
            "sone",
            "sr",
            "var",
        ];
        for u in msl {
            assert!(parse_unit(u).is_ok(), "{u}: {:?}", parse_unit(u));
        }
    }
}
