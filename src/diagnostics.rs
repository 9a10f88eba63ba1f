//! Source files, spans and the one `Diagnostic` type every stage reports through.
//!
//! Stages never print: they return `Diagnostic`s carrying a stable code (E0xx parse,
//! E1xx names and lookup, E2xx types, modifiers and balance, E3xx numerics, E4xx units,
//! E9xx CLI and I/O) and a primary span. Warnings carry `W` codes with the same digits'
//! meaning; a warning that an option turns into an error (`--units=strict`,
//! `--check-bounds=error`) is reported with its own `E` code. Only the CLI renders them (with miette), so the library stays
//! free of terminal concerns.

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Index of a file in a [`SourceMap`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct FileId(pub u32);

/// A byte range in one source file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Span {
    pub file: FileId,
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(file: FileId, start: usize, end: usize) -> Span {
        Span {
            file,
            start: start as u32,
            end: end as u32,
        }
    }

    /// The smallest span covering both (assumes the same file).
    pub fn to(self, other: Span) -> Span {
        Span {
            file: self.file,
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    pub fn len(&self) -> usize {
        (self.end - self.start) as usize
    }

    pub fn is_empty(&self) -> bool {
        self.end == self.start
    }
}

/// One loaded source text.
#[derive(Debug, Clone)]
pub struct SourceFile {
    pub path: PathBuf,
    pub text: Arc<str>,
    /// Byte offsets of line starts, for line/column lookup.
    line_starts: Vec<usize>,
}

impl SourceFile {
    pub fn new(path: PathBuf, text: impl Into<Arc<str>>) -> SourceFile {
        let text: Arc<str> = text.into();
        let mut line_starts = vec![0];
        for (i, b) in text.bytes().enumerate() {
            if b == b'\n' {
                line_starts.push(i + 1);
            }
        }
        SourceFile {
            path,
            text,
            line_starts,
        }
    }

    /// 1-based line and column (columns count characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line = match self.line_starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i.saturating_sub(1),
        };
        let start = self.line_starts.get(line).copied().unwrap_or(0);
        let col = self
            .text
            .get(start..offset)
            .map(|s| s.chars().count())
            .unwrap_or(offset - start);
        (line + 1, col + 1)
    }

    /// Source text under a span, or "" if it is out of range.
    pub fn snippet(&self, span: Span) -> &str {
        self.text
            .get(span.start as usize..span.end as usize)
            .unwrap_or("")
    }
}

/// All source files of one run; spans index into it.
#[derive(Debug, Default, Clone)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    pub fn new() -> SourceMap {
        SourceMap::default()
    }

    pub fn add(&mut self, path: impl Into<PathBuf>, text: impl Into<Arc<str>>) -> FileId {
        let id = FileId(self.files.len() as u32);
        self.files.push(SourceFile::new(path.into(), text));
        id
    }

    pub fn get(&self, id: FileId) -> Option<&SourceFile> {
        self.files.get(id.0 as usize)
    }

    /// Find an already loaded file by path.
    pub fn find(&self, path: &Path) -> Option<FileId> {
        self.files
            .iter()
            .position(|f| f.path == path)
            .map(|i| FileId(i as u32))
    }

    /// "file:line:col" of a span's start.
    pub fn location(&self, span: Span) -> String {
        match self.get(span.file) {
            Some(f) => {
                let (l, c) = f.line_col(span.start as usize);
                format!("{}:{}:{}", f.path.display(), l, c)
            }
            None => "<unknown>".to_string(),
        }
    }

    pub fn snippet(&self, span: Span) -> &str {
        self.get(span.file).map(|f| f.snippet(span)).unwrap_or("")
    }
}

/// A labelled secondary location.
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    pub span: Span,
    pub message: String,
}

/// One error or warning, with a stable code and a primary span.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    pub code: Code,
    pub message: String,
    pub span: Option<Span>,
    /// Text shown under the primary span.
    pub label: Option<String>,
    pub secondary: Vec<Label>,
    /// What would fix it.
    pub help: Option<String>,
    pub notes: Vec<String>,
    /// A consequence of another error (e.g. a reference to a component that failed):
    /// dropped when that error is reported.
    pub follow_on: bool,
}

impl Diagnostic {
    pub fn new(code: Code, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            code,
            message: message.into(),
            span: None,
            label: None,
            secondary: Vec::new(),
            help: None,
            notes: Vec::new(),
            follow_on: false,
        }
    }

    /// Mark as a consequence of another error.
    pub fn follow_on(mut self) -> Diagnostic {
        self.follow_on = true;
        self
    }

    pub fn at(mut self, span: Span) -> Diagnostic {
        self.span = Some(span);
        self
    }

    pub fn label(mut self, label: impl Into<String>) -> Diagnostic {
        self.label = Some(label.into());
        self
    }

    pub fn with_help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }

    pub fn note(mut self, note: impl Into<String>) -> Diagnostic {
        self.notes.push(note.into());
        self
    }

    pub fn also(mut self, span: Span, message: impl Into<String>) -> Diagnostic {
        self.secondary.push(Label {
            span,
            message: message.into(),
        });
        self
    }

    /// Is this a numerical failure (exit code 2) rather than a user error (exit code 1)?
    pub fn is_numerical(&self) -> bool {
        self.code.is_numerical()
    }

    /// A warning (its code starts with `W`): shown, never the reason a command fails.
    pub fn is_warning(&self) -> bool {
        self.code.is_warning()
    }

    /// "error" or "warning", as the message starts.
    pub fn severity(&self) -> &'static str {
        if self.is_warning() {
            "warning"
        } else {
            "error"
        }
    }

    /// Plain one-line-per-item rendering, for tests and logs.
    pub fn render_plain(&self, sources: &SourceMap) -> String {
        let mut out = format!("{}[{}]: {}", self.severity(), self.code, self.message);
        if let Some(span) = self.span {
            out.push_str(&format!("\n  --> {}", sources.location(span)));
            let snip = sources.snippet(span);
            if !snip.is_empty() {
                let first = snip.lines().next().unwrap_or("");
                out.push_str(&format!("\n   | {first}"));
            }
            if let Some(l) = &self.label {
                out.push_str(&format!("\n   = {l}"));
            }
        }
        for s in &self.secondary {
            out.push_str(&format!(
                "\n  --> {}: {}",
                sources.location(s.span),
                s.message
            ));
        }
        for n in &self.notes {
            out.push_str(&format!("\n  note: {n}"));
        }
        if let Some(h) = &self.help {
            out.push_str(&format!("\n  help: {h}"));
        }
        out
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}[{}]: {}", self.severity(), self.code, self.message)
    }
}

macro_rules! codes {
    ($( $(#[$doc:meta])* $name:ident = $num:literal ),* $(,)?) => {
        /// Stable error codes. The number never changes meaning once released.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum Code { $( $(#[$doc])* $name ),* }
        impl Code {
            pub fn as_str(self) -> &'static str {
                match self { $( Code::$name => $num ),* }
            }
            pub fn all() -> &'static [Code] { &[ $( Code::$name ),* ] }
        }
    };
}

codes! {
    /// Syntax error: unexpected token.
    Syntax = "E001",
    /// Nesting deeper than the parser allows.
    TooDeep = "E002",
    /// `end X;` does not match the class name.
    EndNameMismatch = "E003",
    /// Invalid literal (number out of range, bad escape).
    BadLiteral = "E004",
    /// A construct that is valid Modelica but not supported by oleo yet.
    Unsupported = "E005",
    /// File is not UTF-8 text.
    NotText = "E006",
    /// Unknown class or type name.
    UnknownClass = "E101",
    /// Unknown component or variable name.
    UnknownName = "E102",
    /// A name found more than once where it must be unique (e.g. two imports).
    AmbiguousName = "E103",
    /// A name declared twice in one scope.
    Duplicate = "E104",
    /// Cyclic `extends` or recursive instantiation.
    Cycle = "E105",
    /// Requested model not found / not a model.
    NoModel = "E106",
    /// Library file layout problem (within mismatch, missing package.mo).
    Library = "E107",
    /// Type mismatch (e.g. Boolean where Real expected, wrong array shape).
    TypeMismatch = "E201",
    /// Modifier names an element that does not exist.
    UnknownModifier = "E202",
    /// Modifier applied twice to the same element.
    DuplicateModifier = "E203",
    /// Connector types do not match in `connect`.
    IncompatibleConnectors = "E204",
    /// More equations than unknowns.
    OverDetermined = "E205",
    /// Fewer equations than unknowns.
    UnderDetermined = "E206",
    /// A parameter or structural expression could not be evaluated.
    NotConstant = "E207",
    /// Invalid use of a construct (e.g. connect on non-connector, der of parameter).
    InvalidUse = "E208",
    /// Array index out of bounds or bad subscript.
    BadSubscript = "E209",
    /// Wrong arguments to a function or built-in.
    BadArguments = "E210",
    /// Parameter with no value.
    MissingValue = "E211",
    /// Structurally singular system.
    Singular = "E212",
    /// A parameter's value lies outside its declared `min`/`max`.
    ParameterOutOfBounds = "E213",
    /// Numerical failure during evaluation (division by zero, domain error).
    Evaluation = "E301",
    /// Initialisation did not converge.
    Initialization = "E302",
    /// Integrator failure.
    Solver = "E303",
    /// `assert` violated.
    Assertion = "E304",
    /// A variable became non-finite or exceeded `--max-abs` (the run diverged).
    Divergence = "E305",
    /// A variable left its `min`/`max` during a run, with `--check-bounds=error`.
    VariableOutOfBounds = "E306",
    /// The units of an equation's sides disagree (with `--units=strict`).
    UnitMismatch = "E401",
    /// A `unit` string that is not a Modelica unit expression (with `--units=strict`).
    UnitSyntax = "E402",
    /// An offset unit (`degC`, `degF`) used in arithmetic (with `--units=strict`).
    UnitOffset = "E403",
    /// Bad command-line arguments.
    Cli = "E901",
    /// File could not be read or written.
    Io = "E902",
    /// Warning: a connector of a component is connected to nothing.
    UnconnectedConnector = "W201",
    /// Warning: the initial system has fewer equations than it needs; start values of
    /// the named variables were used as initial conditions.
    InitialUnderSpecified = "W202",
    /// Warning: the initial system has more equations than it needs; the named ones were
    /// left out because they are consistent with the rest.
    InitialOverSpecified = "W203",
    /// Warning: a variable left its `min`/`max` during a run (`--check-bounds=warn`).
    VariableOutOfBoundsWarning = "W301",
    /// Warning: the integrator or the initialisation reported a problem it recovered from.
    SolverWarning = "W302",
    /// Warning: a sweep grid point failed; its row holds NaN and its error code.
    SweepPointFailed = "W303",
    /// Warning: an `assert(..., level = AssertionLevel.warning)` whose condition is false.
    AssertionWarning = "W304",
    /// Warning: the units of an equation's sides disagree.
    UnitMismatchWarning = "W401",
    /// Warning: a `unit` string that is not a Modelica unit expression.
    UnitSyntaxWarning = "W402",
    /// Warning: an offset unit (`degC`, `degF`) used in arithmetic.
    UnitOffsetWarning = "W403",
}

impl Code {
    pub fn is_numerical(self) -> bool {
        self.as_str().starts_with("E3")
    }

    /// A `W` code: reported, but never the reason a command fails.
    pub fn is_warning(self) -> bool {
        self.as_str().starts_with('W')
    }
}

impl fmt::Display for Code {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A stage result that may fail with several diagnostics.
pub type Result<T> = std::result::Result<T, Vec<Diagnostic>>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_from_one() {
        let f = SourceFile::new("a.mo".into(), "ab\ncd\n\nx");
        assert_eq!(f.line_col(0), (1, 1));
        assert_eq!(f.line_col(1), (1, 2));
        assert_eq!(f.line_col(3), (2, 1));
        assert_eq!(f.line_col(7), (4, 1));
        assert_eq!(f.line_col(100), (4, 2));
    }

    #[test]
    fn warnings_are_told_apart_by_their_code() {
        let w = Diagnostic::new(Code::UnconnectedConnector, "x");
        let e = Diagnostic::new(Code::UnitMismatch, "x");
        assert!(w.is_warning() && !w.is_numerical());
        assert!(!e.is_warning());
        assert_eq!(w.to_string(), "warning[W201]: x");
        assert_eq!(e.to_string(), "error[E401]: x");
        assert!(Diagnostic::new(Code::Divergence, "x").is_numerical());
    }

    #[test]
    fn codes_are_unique() {
        let mut seen = std::collections::HashSet::new();
        for c in Code::all() {
            assert!(seen.insert(c.as_str()), "duplicate code {c}");
        }
    }
}
