//! The front half of every model command: search path, load, choose the model, flatten.
//!
//! The CLI and the integration tests both go through here, so what `oleo check` does is
//! what the tests check.

use std::path::{Path, PathBuf};

use crate::ast::ClassKind;
use crate::diagnostics::{Code, Diagnostic};
use crate::flat::FlatModel;
use crate::flatten::{self, Override};
use crate::library::{ClassId, Library};
use crate::syntax;
use crate::units::{check_units, UnitCheck};

/// What to load and flatten.
#[derive(Debug, Clone, Default)]
pub struct ModelRequest {
    /// The model file; empty when `model` names a class on the library path.
    pub file: PathBuf,
    /// Qualified model name; default: the file's only or last model.
    pub model: Option<String>,
    /// `--lib DIR` entries, searched before `OLEO_PATH` and the bundled components.
    pub libs: Vec<PathBuf>,
    /// `--param NAME=VALUE` texts.
    pub params: Vec<String>,
    /// Do not read `OLEO_PATH` (tests use this for reproducibility).
    pub ignore_env: bool,
    /// Check the flat model's units (`--units`): warnings in `FlatModel.warnings`, or
    /// errors that fail the request with `Strict`.
    pub units: UnitCheck,
}

/// The bundled component library folder (see `bundled::locate`: `OLEO_COMPONENTS`, the
/// source tree of a development build, a folder beside the binary, else the embedded
/// copy), or `None` if even the embedded copy cannot be written anywhere.
pub fn bundled_components() -> Option<PathBuf> {
    crate::bundled::locate().ok().map(|l| l.path)
}

/// A loaded library with the chosen model (or the errors that prevented it).
pub struct Loaded {
    pub lib: Library,
    pub model: Option<ClassId>,
}

/// Set up the search path and load the user's file.
pub fn load(req: &ModelRequest) -> (Library, Result<ClassId, Vec<Diagnostic>>) {
    let mut lib = Library::new();
    for l in &req.libs {
        lib.add_path(l);
    }
    if !req.ignore_env {
        if let Some(p) = std::env::var_os("OLEO_PATH") {
            for d in std::env::split_paths(&p) {
                if !d.as_os_str().is_empty() {
                    lib.add_path(&d);
                }
            }
        }
    }
    if let Some(c) = bundled_components() {
        lib.add_path(&c);
    }
    // No file: `--model` names a class on the library path.
    if req.file.as_os_str().is_empty() {
        let chosen = match req.model.as_deref() {
            Some(name) => choose_model(&mut lib, &[], Some(name)),
            None => Err(vec![Diagnostic::new(
                Code::Cli,
                "no model given: name a model file, or a class on the library path with `--model`",
            )
            .with_help(
                "e.g. `oleo check model.mo`, or `oleo check --lib DIR --model Pkg.Examples.First`",
            )]),
        };
        return (lib, chosen);
    }
    // As in Dymola, the model file's own folder is searched last: a model can use the
    // classes of its sibling files (models/ShimmyLqr.mo extends models/ShimmyStringTyre.mo)
    // without --lib. A package's package.mo is loaded as its package instead.
    let is_package_file = req.file.file_name().is_some_and(|n| n == "package.mo");
    if let Some(dir) = req.file.parent().filter(|_| !is_package_file) {
        let dir = if dir.as_os_str().is_empty() {
            Path::new(".")
        } else {
            dir
        };
        if dir.is_dir() && !dir.join("package.mo").is_file() {
            lib.add_path(dir);
        }
    }
    if !req.file.exists() {
        let d = Diagnostic::new(Code::Io, format!("no such file: `{}`", req.file.display()))
            .with_help("check the path; model files end in `.mo`");
        return (lib, Err(vec![d]));
    }
    if req.file.is_dir() {
        let d = Diagnostic::new(
            Code::Io,
            format!("`{}` is a folder, not a file", req.file.display()),
        )
        .with_help("give the package's `package.mo`, or add the folder with `--lib`");
        return (lib, Err(vec![d]));
    }
    let classes = match lib.load_file(&req.file) {
        Ok(c) => c,
        Err(e) => return (lib, Err(e)),
    };
    let chosen = choose_model(&mut lib, &classes, req.model.as_deref());
    (lib, chosen)
}

/// Load, choose and flatten, then check the parameters against their `min`/`max`
/// (E213). The library is returned for rendering diagnostics.
pub fn flatten_request(req: &ModelRequest) -> (Library, Result<FlatModel, Vec<Diagnostic>>) {
    let start = std::time::Instant::now();
    let (mut lib, chosen) = load(req);
    let model = match chosen {
        Ok(m) => m,
        Err(e) => return (lib, Err(e)),
    };
    let overrides = match parse_overrides(&mut lib, &req.params) {
        Ok(o) => o,
        Err(e) => return (lib, Err(e)),
    };
    let start = crate::timing::record("parse", start);
    let flat = flatten::flatten(&mut lib, model, &overrides);
    let start = crate::timing::record("flatten", start);
    let flat = match flat {
        Ok(mut f) if lib.load_errors.is_empty() => {
            // Values outside their declared min/max are user errors, whatever runs next.
            let out_of_bounds = flatten::check_parameter_bounds(&f);
            let found = check_units(&f, req.units);
            crate::timing::record("units", start);
            if !out_of_bounds.is_empty() {
                Err(out_of_bounds)
            } else if found.iter().any(|d| !d.is_warning()) {
                Err(found)
            } else {
                f.warnings.extend(found);
                Ok(f)
            }
        }
        Ok(_) => Err(std::mem::take(&mut lib.load_errors)),
        Err(mut e) => {
            // Parse errors in library files explain many lookup failures: show them first.
            let mut all = std::mem::take(&mut lib.load_errors);
            all.append(&mut e);
            Err(all)
        }
    };
    (lib, flat)
}

/// Parse `NAME=VALUE` overrides; each value is a Modelica expression.
pub fn parse_overrides(
    lib: &mut Library,
    params: &[String],
) -> Result<Vec<Override>, Vec<Diagnostic>> {
    let mut out = Vec::new();
    let mut errors = Vec::new();
    for p in params {
        let Some((name, value)) = p.split_once('=') else {
            errors.push(
                Diagnostic::new(
                    Code::Cli,
                    format!("`--param {p}` is not of the form NAME=VALUE"),
                )
                .with_help("write e.g. `--param gear.c=-1e5`"),
            );
            continue;
        };
        let name = name.trim();
        let valid_name = !name.is_empty()
            && name.split('.').all(|s| {
                !s.is_empty()
                    && s.chars().all(|c| c.is_alphanumeric() || c == '_')
                    && !s.starts_with(|c: char| c.is_ascii_digit())
            });
        if !valid_name {
            errors.push(
                Diagnostic::new(Code::Cli, format!("`{name}` is not a parameter name"))
                    .with_help("use a dotted name such as `gear.c`"),
            );
            continue;
        }
        let file = lib
            .sources
            .add(format!("--param {name}"), value.to_string());
        match syntax::parse_expression(file, value) {
            Ok(e) => out.push(Override {
                name: name.to_string(),
                value: e,
            }),
            Err(mut d) => {
                for x in &mut d {
                    x.message = format!(
                        "the value of `--param {name}` is not a valid expression: {}",
                        x.message
                    );
                }
                errors.extend(d);
            }
        }
    }
    if errors.is_empty() {
        Ok(out)
    } else {
        Err(errors)
    }
}

/// Pick the requested model, or the file's only/last model.
fn choose_model(
    lib: &mut Library,
    classes: &[ClassId],
    name: Option<&str>,
) -> Result<ClassId, Vec<Diagnostic>> {
    if let Some(name) = name {
        let parts: Vec<String> = name.split('.').map(str::to_string).collect();
        if parts.iter().any(|p| p.is_empty()) {
            return Err(vec![Diagnostic::new(
                Code::Cli,
                format!("`{name}` is not a class name"),
            )]);
        }
        // Relative to the file's classes first (`--model SeriesRLC` in package `Pkg`),
        // then from the top level.
        let mut found = lib.lookup_in(None, true, &parts, 0).ok();
        if found.is_none() {
            for c in classes {
                if let Ok(f) = lib.lookup_in(Some(*c), false, &parts, 0) {
                    found = Some(f);
                    break;
                }
            }
        }
        return match found {
            Some(crate::library::Found::Class(c)) => Ok(c),
            _ => {
                let mut d = Diagnostic::new(
                    Code::NoModel,
                    format!("no model `{name}` in the file or on the library path"),
                );
                let models = all_models(lib, classes, false);
                if !models.is_empty() {
                    let names: Vec<String> = models
                        .iter()
                        .map(|m| lib.get(*m).full_name.clone())
                        .collect();
                    d = d.with_help(format!("models in the file: {}", names.join(", ")));
                }
                Err(vec![d])
            }
        };
    }
    match default_model(lib, classes) {
        Some(m) => Ok(m),
        None => Err(vec![Diagnostic::new(
            Code::NoModel,
            "the file defines no model",
        )
        .with_help(
            "write a `model ... end ...;` or choose one with `--model NAME`",
        )]),
    }
}

/// The model a file stands for without `--model`: its last top-level model or block;
/// for a file of packages, the only (else the last) model inside them. Classes nested
/// in a model are its parts, never the default. Non-partial models first; a file with
/// only partial ones gets one, so that flattening says why it cannot run.
fn default_model(lib: &mut Library, classes: &[ClassId]) -> Option<ClassId> {
    for partial in [false, true] {
        let top: Vec<ClassId> = classes
            .iter()
            .copied()
            .filter(|c| is_model(lib, *c, partial))
            .collect();
        if let Some(m) = top.last() {
            return Some(*m);
        }
        let inside = all_models(lib, classes, partial);
        if let Some(m) = inside.last() {
            return Some(*m);
        }
    }
    None
}

fn is_model(lib: &Library, c: ClassId, partial: bool) -> bool {
    let def = &lib.get(c).def;
    matches!(def.kind, ClassKind::Model | ClassKind::Block) && def.partial == partial
}

/// Models and blocks of the file's packages (non-partial unless `partial`), depth first
/// in source order; the search enters packages only, not models.
fn all_models(lib: &mut Library, classes: &[ClassId], partial: bool) -> Vec<ClassId> {
    let mut out = Vec::new();
    let mut todo: Vec<ClassId> = classes.iter().rev().copied().collect();
    while let Some(c) = todo.pop() {
        if is_model(lib, c, partial) {
            out.push(c);
        }
        if lib.get(c).def.kind == ClassKind::Package {
            let names = lib.child_names(c);
            let mut kids = Vec::new();
            for n in names.iter() {
                if let Some(k) = lib.local_class(c, n) {
                    kids.push(k);
                }
            }
            todo.extend(kids.into_iter().rev());
        }
    }
    out
}

/// Re-exported for the CLI: the loaded library and model of a request.
pub fn loaded(req: &ModelRequest) -> Loaded {
    let (lib, m) = load(req);
    Loaded { lib, model: m.ok() }
}
