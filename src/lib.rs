//! oleo: an equation-based, acausal modelling toolkit for landing-gear dynamics.
//!
//! The pipeline (see `docs/ARCHITECTURE.md`): [`syntax`] parses `.mo` text into the
//! [`ast`]; [`library`] finds classes on disk and resolves names; [`flatten`]
//! instantiates a model into a [`flat::FlatModel`]. Every stage reports through
//! [`diagnostics::Diagnostic`]; only the CLI renders them.

pub mod ast;
pub mod bundled;
pub mod control;
pub mod diagnostics;
pub mod driver;
pub mod eval;
pub mod expr;
pub mod flat;
pub mod flatten;
pub mod library;
pub mod linearize;
pub mod output;
pub mod sampling;
pub mod solve;
pub mod structure;
pub mod sweep;
pub mod syntax;
pub mod timing;
pub mod units;
