//! Units: Modelica unit strings ([`parse_unit`]) as SI dimension vectors with a scale and
//! an offset ([`Unit`]), the unit check of a flat model ([`check_units`]), and conversion
//! of values to display units ([`Unit::convert`], [`DisplayConversion`]).
//!
//! Boundary: reads `flat` only; reports through `Diagnostic`s (W401-W403, or E401-E403
//! under `--units=strict`). See `docs/units.md`.

mod check;
mod display;
mod parse;
mod unit;

pub use check::{check_units, UnitCheck};
pub use display::DisplayConversion;
pub use parse::{parse_unit, UnitError};
pub use unit::{Ratio, Unit, BASE};
