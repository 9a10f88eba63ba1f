//! `oleo plot`: curves picked from CSV files by `FILE:COLUMN[*FACTOR][=LABEL][@PANEL]`
//! specs, turned into the panels that [`super::plot_panels`] draws.
//!
//! Any CSV with a header row works (results, `bode`, `sweep`, `spectrum` files). Each curve
//! uses the x column of its own file, so files on different grids can share a panel.
//! Errors are `E901` diagnostics naming the offending text, with help.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use super::plot::{CurveStyle, XyCurve, XyPanel};
use super::results::{read_csv, ResultTable};
use crate::diagnostics::{Code, Diagnostic};

/// One `FILE:COLUMN[*FACTOR][=LABEL][@PANEL]` argument.
#[derive(Debug, Clone, PartialEq)]
pub struct CurveSpec {
    pub file: PathBuf,
    pub column: String,
    /// Multiplies y (`*57.2958` for rad -> deg); 1 when not given.
    pub factor: f64,
    /// Legend text; default `FILE-stem:COLUMN`.
    pub label: Option<String>,
    /// 1-based panel, counted from the top.
    pub panel: usize,
}

fn cli(msg: String, help: &str) -> Diagnostic {
    Diagnostic::new(Code::Cli, msg).with_help(help)
}

const SPEC_HELP: &str =
    "write FILE:COLUMN[*FACTOR][=LABEL][@PANEL], e.g. out/sim.csv:gear.psi*57.2958=psi@2";

impl CurveSpec {
    /// Parse a spec. The file is what comes before the first `:` that ends an existing
    /// file's path (else before the first `:`), so a label may contain `:`.
    pub fn parse(text: &str) -> Result<CurveSpec, Diagnostic> {
        let colons: Vec<usize> = text.match_indices(':').map(|(i, _)| i).collect();
        let split = colons
            .iter()
            .copied()
            .find(|&i| Path::new(&text[..i]).is_file())
            .or(colons.first().copied());
        let Some(i) = split.filter(|&i| i > 0) else {
            return Err(cli(
                format!("`{text}` names no column: FILE:COLUMN expected"),
                SPEC_HELP,
            ));
        };
        let (file, rest) = (&text[..i], &text[i + 1..]);
        let (rest, panel) = split_panel(text, rest)?;
        let (rest, label) = match rest.split_once('=') {
            Some((_, "")) => {
                return Err(cli(
                    format!("`{text}`: the label after `=` is empty"),
                    SPEC_HELP,
                ))
            }
            Some((r, l)) => (r, Some(l.to_string())),
            None => (rest, None),
        };
        let (column, factor) = match rest.split_once('*') {
            Some((c, f)) => (c, parse_factor(text, f)?),
            None => (rest, 1.0),
        };
        if column.is_empty() {
            return Err(cli(format!("`{text}` names no column"), SPEC_HELP));
        }
        Ok(CurveSpec {
            file: PathBuf::from(file),
            column: column.to_string(),
            factor,
            label,
            panel,
        })
    }

    /// The legend text.
    pub fn legend(&self) -> String {
        self.label.clone().unwrap_or_else(|| {
            let stem = self
                .file
                .file_stem()
                .map(|s| s.to_string_lossy().to_string())
                .unwrap_or_default();
            format!("{stem}:{}", self.column)
        })
    }
}

/// Split a trailing `@PANEL` off. An `@` inside the label (after `=`) that is not followed
/// by a number stays part of the label.
fn split_panel<'a>(text: &str, rest: &'a str) -> Result<(&'a str, usize), Diagnostic> {
    let Some((head, tail)) = rest.rsplit_once('@') else {
        return Ok((rest, 1));
    };
    match tail.parse::<usize>() {
        Ok(0) => Err(cli(
            format!("`{text}`: panels are counted from 1, not `@0`"),
            SPEC_HELP,
        )),
        Ok(p) if tail.bytes().all(|b| b.is_ascii_digit()) => Ok((head, p)),
        _ if head.contains('=') => Ok((rest, 1)),
        _ => Err(cli(
            format!("`{text}`: `@{tail}` is not a panel number"),
            SPEC_HELP,
        )),
    }
}

fn parse_factor(text: &str, f: &str) -> Result<f64, Diagnostic> {
    match f.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(cli(
            format!("`{text}`: the factor `{f}` is not a finite number"),
            "write the factor as a number, e.g. `*57.2958` (rad -> deg) or `*1e-3`",
        )),
    }
}

/// Parse `--xlim A:B` (finite, A < B).
pub fn parse_limits(text: &str) -> Result<(f64, f64), Diagnostic> {
    let parsed = text.split_once(':').and_then(|(a, b)| {
        let a = a.trim().parse::<f64>().ok()?;
        let b = b.trim().parse::<f64>().ok()?;
        Some((a, b))
    });
    match parsed {
        Some((a, b)) if a.is_finite() && b.is_finite() && a < b => Ok((a, b)),
        Some(_) => Err(cli(
            format!("`--xlim {text}`: the limits must be finite, the first smaller"),
            "write e.g. --xlim 0:2.5",
        )),
        None => Err(cli(
            format!("`--xlim {text}` is not of the form A:B"),
            "write e.g. --xlim 0:2.5 (or --xlim -1:1)",
        )),
    }
}

/// What to build the panels from.
#[derive(Debug, Clone, Default)]
pub struct OverlayRequest {
    pub specs: Vec<CurveSpec>,
    /// The x column of every file (default: each file's first column).
    pub x: Option<String>,
    /// y labels, one per panel from the top (default: the column, if the panel has one).
    pub y_labels: Vec<String>,
}

/// The panels of the figure and the default x label (the first file's x column).
pub fn overlay_panels(req: &OverlayRequest) -> Result<(Vec<XyPanel>, String), Diagnostic> {
    let mut tables: HashMap<PathBuf, ResultTable> = HashMap::new();
    let n_panels = req.specs.iter().map(|s| s.panel).max().unwrap_or(0);
    if n_panels == 0 {
        return Err(cli(
            "nothing to plot: give at least one FILE:COLUMN".into(),
            SPEC_HELP,
        ));
    }
    let mut panels = vec![XyPanel::default(); n_panels];
    let mut columns: Vec<Vec<String>> = vec![Vec::new(); n_panels];
    let mut x_label = String::new();
    for spec in &req.specs {
        if !tables.contains_key(&spec.file) {
            let t = read_csv(&spec.file).map_err(Diagnostic::from)?;
            tables.insert(spec.file.clone(), t);
        }
        let Some(table) = tables.get(&spec.file) else {
            continue;
        };
        let x_name = req
            .x
            .clone()
            .unwrap_or_else(|| table.names.first().cloned().unwrap_or_default());
        let x = column(table, &spec.file, &x_name, "--x")?;
        let y = column(table, &spec.file, &spec.column, "the spec")?;
        if x_label.is_empty() {
            x_label = x_name;
        }
        panels[spec.panel - 1].curves.push(XyCurve {
            name: spec.legend(),
            x: x.to_vec(),
            y: y.iter().map(|v| v * spec.factor).collect(),
            style: CurveStyle::Line,
        });
        columns[spec.panel - 1].push(spec.column.clone());
    }
    if let Some(k) = panels.iter().position(|p| p.curves.is_empty()) {
        return Err(cli(
            format!(
                "panel {} has no curves (the highest panel is {n_panels})",
                k + 1
            ),
            "number the panels 1, 2, ... without gaps (`@PANEL` at the end of a spec)",
        ));
    }
    if req.y_labels.len() > n_panels {
        return Err(cli(
            format!(
                "{} --ylabel values for {n_panels} panel(s); the first extra is `{}`",
                req.y_labels.len(),
                req.y_labels[n_panels]
            ),
            "give one --ylabel per panel, from the top",
        ));
    }
    for (k, p) in panels.iter_mut().enumerate() {
        p.y_label = match req.y_labels.get(k) {
            Some(l) => l.clone(),
            None if columns[k].len() == 1 => columns[k][0].clone(),
            None => String::new(),
        };
    }
    Ok((panels, x_label))
}

/// A column of a table, or an error listing the columns there are.
fn column<'a>(
    table: &'a ResultTable,
    file: &Path,
    name: &str,
    from: &str,
) -> Result<&'a [f64], Diagnostic> {
    if table.is_text(name) {
        return Err(Diagnostic::new(
            Code::Cli,
            format!(
                "column `{name}` of `{}` holds text, not numbers (from {from})",
                file.display()
            ),
        )
        .with_help(
            "plot a numeric column (a sweep's `error` column holds the failed points' codes)",
        ));
    }
    if let Some(c) = table.column(name) {
        return Ok(c);
    }
    let lower = name.to_lowercase();
    let guess = crate::library::closest(name, table.names.iter().cloned()).or_else(|| {
        // A prefix or part of a name (`magn` for `magnitude_db`).
        table
            .names
            .iter()
            .find(|n| !lower.is_empty() && n.to_lowercase().contains(&lower))
            .cloned()
    });
    let shown: Vec<&str> = table.names.iter().take(30).map(String::as_str).collect();
    let more = if table.names.len() > 30 { ", ..." } else { "" };
    let help = match guess {
        Some(g) => format!("did you mean `{g}`? columns: {}{more}", shown.join(", ")),
        None => format!("did you mean one of: {}{more}?", shown.join(", ")),
    };
    Err(Diagnostic::new(
        Code::Cli,
        format!("`{}` has no column `{name}` (from {from})", file.display()),
    )
    .with_help(help))
}
