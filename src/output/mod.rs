//! Results at the edge: streamed CSV, variable selection, plots and a progress bar.
//!
//! Invariant: this module knows nothing of models or solvers. It takes names and numbers
//! and turns them into files (or a terminal bar); the solver hands it one row per output
//! instant, the CLI hands it `--vars` patterns and a `--plot` path.
//!
//! - [`CsvWriter`]: the `simulate` results file (`time,<name>,...`), streamed and flushed so
//!   that a failure or a crash keeps every row written so far as a valid CSV; numbers are
//!   written in their shortest round-trip form, so reading back gives the same `f64` bits.
//! - [`read_csv`] / [`ResultTable`]: the same files read back into columns (tests, `--plot`
//!   from a CSV).
//! - [`select_vars`]: `--vars` glob patterns (`gear.*`, `*.phi`, `m[2].*`; `[` is literal,
//!   so Modelica array names such as `x[1]` need no escaping) to column indices; a pattern
//!   matching nothing is an [`UnknownPattern`] error with close names suggested.
//! - [`plot_time_series`], [`plot_xy`], [`plot_table`]: SVG (`.svg`) or PNG (`.png`) plots
//!   with plotters. PNG text is drawn from pre-rasterised DejaVu Sans glyphs (`text.rs`),
//!   because plotters is built without a font engine.
//! - [`plot_panels`]: stacked x-y panels over one (linear or log10) x axis; with
//!   [`overlay_panels`] (`overlay.rs`) the curves of `oleo plot FILE:COLUMN...` specs.
//! - [`amplitude_spectrum`] (`spectrum.rs`): Hann-windowed single-sided amplitude spectra
//!   of uniformly sampled columns (`oleo spectrum`), with interpolated peaks.
//! - [`Progress`]: an indicatif bar in simulated-time units, hidden off a terminal.
//!
//! Every failure is an [`OutputError`] (the path and the reason), which converts into a
//! [`Diagnostic`] with [`Code::Io`].

pub mod export;
mod overlay;
mod plot;
mod progress;
mod results;
mod select;
pub mod spectrum;
mod text;

pub use self::export::{
    json_string, m_script, mat_bytes, parse_json, read_json, write_json, write_m, write_mat,
    ExportError, ExportFormat, InvalidLinearModel, LinearModel,
};
pub use self::overlay::{overlay_panels, parse_limits, CurveSpec, OverlayRequest};
pub use self::plot::{
    axis_label, plot_panels, plot_table, plot_time_series, plot_xy, CurveStyle, PlotFormat,
    TimeSeries, XAxis, XyCurve, XyPanel, MAX_PANELS, MAX_SERIES_PER_PANEL,
};
pub use self::progress::Progress;
pub use self::results::{format_f64, read_csv, CsvWriter, FlushPolicy, ResultTable};
pub use self::select::{select_vars, split_var_list, UnknownPattern};
pub use self::spectrum::{amplitude_spectrum, Peak, Spectrum, SpectrumError};

use crate::diagnostics::{Code, Diagnostic};
use std::fmt;
use std::path::{Path, PathBuf};

/// A results or plot file that could not be written or read: which file, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputError {
    pub path: PathBuf,
    pub reason: String,
    /// What would fix it, when known (shown as the diagnostic's help).
    pub help: Option<String>,
}

impl OutputError {
    pub fn new(path: impl AsRef<Path>, reason: impl Into<String>) -> OutputError {
        OutputError {
            path: path.as_ref().to_path_buf(),
            reason: reason.into(),
            help: None,
        }
    }

    pub fn with_help(mut self, help: impl Into<String>) -> OutputError {
        self.help = Some(help.into());
        self
    }

    /// An I/O error while doing `what` (e.g. "cannot create") to `path`.
    pub(crate) fn io(path: &Path, what: &str, err: impl fmt::Display) -> OutputError {
        OutputError::new(path, format!("{what}: {err}"))
    }
}

impl fmt::Display for OutputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.path.display(), self.reason)
    }
}

impl std::error::Error for OutputError {}

impl From<OutputError> for Diagnostic {
    fn from(e: OutputError) -> Diagnostic {
        let mut d = Diagnostic::new(Code::Io, e.to_string());
        if let Some(h) = e.help {
            d = d.with_help(h);
        }
        d
    }
}

impl From<UnknownPattern> for Diagnostic {
    fn from(e: UnknownPattern) -> Diagnostic {
        let mut d = Diagnostic::new(Code::UnknownName, e.to_string());
        if !e.suggestions.is_empty() {
            d = d.with_help(format!("did you mean {}?", e.suggestion_list()));
        }
        d.note("patterns: `*` matches any characters (dots included), `?` one character; `[` and `]` are literal")
    }
}
