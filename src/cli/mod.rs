//! The subcommands, one module each, and what they share: the model arguments, parameter
//! files, the rendering of diagnostics (the only place that renders them) and exit codes.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use miette::{
    GraphicalReportHandler, GraphicalTheme, LabeledSpan, MietteDiagnostic, NamedSource, Report,
};

use oleo::diagnostics::{Diagnostic, SourceMap};
use oleo::driver::{self, ModelRequest};
use oleo::flat::FlatModel;
use oleo::library::Library;

pub mod bode;
pub mod check;
pub mod linearize;
pub mod lqr;
pub mod plot;
pub mod simulate;
pub mod spectrum;
pub mod sweep;

/// Print a line to stdout; a closed pipe (`oleo check m.mo | head -1`) is not an error.
macro_rules! out {
    ($($t:tt)*) => {{
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}
pub(crate) use out;

/// The request of a model command, or the exit code of a bad `--params` file.
macro_rules! request {
    ($args:expr) => {
        match $args.request() {
            Ok(r) => r,
            Err(code) => return code,
        }
    };
}
pub(crate) use request;

#[derive(Args)]
pub struct ModelArgs {
    /// The model file (`.mo`), or a package's `package.mo`; optional when `--model` names
    /// a class on the library path (`--lib DIR --model Modelica.Blocks.Examples.PID_Controller`).
    pub file: Option<PathBuf>,
    /// Qualified name of the model (default: the file's only or last model).
    #[arg(long)]
    pub model: Option<String>,
    /// Extra library folder (repeatable), searched before OLEO_PATH and the bundled components.
    #[arg(long = "lib", value_name = "DIR")]
    pub libs: Vec<PathBuf>,
    /// Override a parameter: NAME=VALUE (repeatable; dotted names reach into components).
    #[arg(long = "param", value_name = "NAME=VALUE")]
    pub params: Vec<String>,
    /// Read overrides from a file (repeatable): one NAME=VALUE a line as --param takes it;
    /// blank lines and lines starting with `#` or `//` are skipped; --param wins.
    #[arg(long = "params", value_name = "FILE")]
    pub param_files: Vec<PathBuf>,
    /// Unit check: `warn` (W401-W403, the default), `strict` (E401-E403, exit 1) or `off`.
    #[arg(long, value_enum, default_value = "warn", value_name = "MODE")]
    pub units: UnitsMode,
}

/// `--units`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum UnitsMode {
    Warn,
    Strict,
    Off,
}

impl From<UnitsMode> for oleo::units::UnitCheck {
    fn from(m: UnitsMode) -> Self {
        match m {
            UnitsMode::Warn => oleo::units::UnitCheck::Warn,
            UnitsMode::Strict => oleo::units::UnitCheck::Strict,
            UnitsMode::Off => oleo::units::UnitCheck::Off,
        }
    }
}

impl ModelArgs {
    /// The request, with the `--params` files' lines before the `--param` values (the
    /// flattener applies overrides in order, so the command line wins).
    pub fn request(&self) -> Result<ModelRequest, ExitCode> {
        let mut params = Vec::new();
        for f in &self.param_files {
            params.extend(read_param_file(f)?);
        }
        params.extend(self.params.iter().cloned());
        Ok(ModelRequest {
            file: self.file.clone().unwrap_or_default(),
            model: self.model.clone(),
            libs: self.libs.clone(),
            params,
            ignore_env: false,
            units: self.units.into(),
        })
    }
}

/// The `NAME=VALUE` lines of a `--params` file. Each is checked here so that an error
/// names `FILE:LINE` and the line, not a `--param` the user never typed.
fn read_param_file(path: &std::path::Path) -> Result<Vec<String>, ExitCode> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        cli_error(
            format!("cannot read the parameter file `{}`: {e}", path.display()),
            "check the path given to --params",
        )
    })?;
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.is_empty() || t.starts_with('#') || t.starts_with("//") {
            continue;
        }
        let at = format!("{}:{}", path.display(), k + 1);
        let Some((name, value)) = t.split_once('=') else {
            return Err(cli_error(
                format!("{at}: `{t}` is not of the form NAME=VALUE"),
                "write one override a line, e.g. `gear.c = -1e5`",
            ));
        };
        if !is_dotted_name(name.trim()) {
            return Err(cli_error(
                format!("{at}: `{}` is not a parameter name", name.trim()),
                "use a dotted name such as `gear.c` or `lqr.K`",
            ));
        }
        let mut sources = SourceMap::new();
        let file = sources.add(at.clone(), value.to_string());
        if let Err(mut errs) = oleo::syntax::parse_expression(file, value) {
            for d in &mut errs {
                d.message = format!(
                    "{at}: the value of `{}` is not a valid expression: {}",
                    name.trim(),
                    d.message
                );
            }
            return Err(report(&sources, &errs));
        }
        out.push(t.to_string());
    }
    Ok(out)
}

/// `a.b_2.c`: dot-separated identifiers (what `--param` accepts as a name).
pub fn is_dotted_name(name: &str) -> bool {
    !name.is_empty()
        && name.split('.').all(|s| {
            !s.is_empty()
                && s.chars().all(|c| c.is_alphanumeric() || c == '_')
                && !s.starts_with(|c: char| c.is_ascii_digit())
        })
}

/// `--timings`: one `timing PHASE SECONDS s` line per recorded phase, then the sizes
/// (`timing NAME COUNT`) and the peak resident memory (`timing peak_rss KB kB`, Linux).
pub fn print_timings(started: std::time::Instant, counts: &[(&str, usize)]) {
    for (phase, secs) in oleo::timing::take() {
        eprintln!("timing {phase} {secs:.6} s");
    }
    eprintln!("timing total {:.6} s", started.elapsed().as_secs_f64());
    for (name, n) in counts {
        eprintln!("timing {name} {n}");
    }
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let hwm = status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok());
    if let Some(kb) = hwm {
        eprintln!("timing peak_rss {kb} kB");
    }
}

/// No rows kept: for simulating to an operating point.
pub struct NullSink;

impl oleo::solve::simulate::Sink for NullSink {
    fn header(&mut self, _: &[String]) -> Result<(), Diagnostic> {
        Ok(())
    }
    fn row(&mut self, _: f64, _: &[f64]) -> Result<(), Diagnostic> {
        Ok(())
    }
}

pub fn cli_error(msg: impl Into<String>, help: &str) -> ExitCode {
    let d = Diagnostic::new(oleo::diagnostics::Code::Cli, msg).with_help(help);
    report(&oleo::diagnostics::SourceMap::new(), &[d])
}

/// Read a linearisation JSON into a named state-space system.
pub fn read_state_space(
    path: &std::path::Path,
) -> Result<(oleo::output::export::LinearModel, oleo::control::StateSpace), ExitCode> {
    let lin = oleo::output::export::read_json(path)
        .map_err(|e| report(&oleo::diagnostics::SourceMap::new(), &[e.into()]))?;
    let ss = oleo::control::StateSpace::from_rows(
        &lin.a,
        &lin.b,
        &lin.c,
        &lin.d,
        lin.states.clone(),
        lin.inputs.clone(),
        lin.outputs.clone(),
    )
    .map_err(|e| {
        cli_error(
            format!("`{}`: {e}", path.display()),
            "write the file with `oleo linearize`",
        )
    })?;
    Ok((lin, ss))
}

/// Load and flatten a model command's model; its warnings are shown here, its errors
/// rendered into the exit code.
pub fn flatten_model(req: &ModelRequest) -> Result<(Library, FlatModel), ExitCode> {
    let (lib, flat) = driver::flatten_request(req);
    match flat {
        Ok(f) => {
            warn(&lib.sources, &f.warnings);
            Ok((lib, f))
        }
        Err(errs) => Err(report(&lib.sources, &errs)),
    }
}

/// Render diagnostics to stderr and return the exit code they call for: 2 when an error
/// is numerical (E3xx), else 1. Warnings among them are shown and do not count.
pub fn report(sources: &SourceMap, diags: &[Diagnostic]) -> ExitCode {
    let mut numerical = false;
    let mut errors = 0;
    for d in diags {
        if !d.is_warning() {
            errors += 1;
            numerical |= d.is_numerical();
        }
        render(sources, d);
    }
    if errors > 1 {
        eprintln!("{errors} errors");
    }
    ExitCode::from(if numerical { 2 } else { 1 })
}

/// Render warnings to stderr (a run that goes on, or has succeeded).
pub fn warn(sources: &SourceMap, warnings: &[Diagnostic]) {
    for d in warnings {
        render(sources, d);
    }
}

/// One diagnostic on stderr, through miette (plain text if that fails).
fn render(sources: &SourceMap, d: &Diagnostic) {
    let handler = GraphicalReportHandler::new_themed(
        if std::env::var_os("NO_COLOR").is_some() || !is_tty() {
            GraphicalTheme::unicode_nocolor()
        } else {
            GraphicalTheme::unicode()
        },
    );
    let mut text = String::new();
    let rendered = render_one(sources, d);
    if handler.render_report(&mut text, rendered.as_ref()).is_err() {
        text = d.render_plain(sources);
    }
    eprintln!("{text}");
}

fn is_tty() -> bool {
    use std::io::IsTerminal;
    std::io::stderr().is_terminal()
}

/// A miette report for one diagnostic, with its source file and labels.
fn render_one(sources: &SourceMap, d: &Diagnostic) -> Report {
    let severity = if d.is_warning() {
        miette::Severity::Warning
    } else {
        miette::Severity::Error
    };
    let mut md = MietteDiagnostic::new(d.message.clone())
        .with_code(d.code.as_str())
        .with_severity(severity);
    let mut help = d.help.clone().unwrap_or_default();
    for n in &d.notes {
        if !help.is_empty() {
            help.push('\n');
        }
        help.push_str(&format!("note: {n}"));
    }
    let Some(span) = d.span else {
        if !help.is_empty() {
            md = md.with_help(help);
        }
        return Report::new(md);
    };
    let Some(file) = sources.get(span.file) else {
        return Report::new(md);
    };
    let location = sources.location(span);
    let mut labels = vec![LabeledSpan::new_primary_with_span(
        Some(d.label.clone().unwrap_or_else(|| location.clone())),
        (span.start as usize, span.len().max(1)),
    )];
    for s in &d.secondary {
        if s.span.file == span.file {
            labels.push(LabeledSpan::new_with_span(
                Some(s.message.clone()),
                (s.span.start as usize, s.span.len().max(1)),
            ));
        } else {
            if !help.is_empty() {
                help.push('\n');
            }
            help.push_str(&format!("{}: {}", sources.location(s.span), s.message));
        }
    }
    md = md.with_labels(labels);
    if !help.is_empty() {
        md = md.with_help(help);
    }
    Report::new(md).with_source_code(NamedSource::new(
        file.path.display().to_string(),
        file.text.to_string(),
    ))
}
