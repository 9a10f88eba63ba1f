//! `oleo plot`: curves from CSV files on stacked panels.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

use oleo::diagnostics::{Diagnostic, SourceMap};

use super::{cli_error, report};

#[derive(Args)]
pub struct PlotArgs {
    /// Curves: FILE:COLUMN[*FACTOR][=LABEL][@PANEL]. FACTOR scales y (`*57.2958` for rad to
    /// deg); LABEL is the legend text (default FILE-stem:COLUMN); PANEL counts from 1 at
    /// the top (default 1). Each curve uses its own file's x column.
    #[arg(required = true, value_name = "SPEC")]
    specs: Vec<String>,
    /// The figure (.svg or .png).
    #[arg(long, short)]
    out: PathBuf,
    /// Title above the panels.
    #[arg(long)]
    title: Option<String>,
    /// The x column of every file (default: each file's first column).
    #[arg(long, value_name = "COLUMN")]
    x: Option<String>,
    /// Label of the x axis (default: the x column's name), under the bottom panel.
    #[arg(long)]
    xlabel: Option<String>,
    /// Label of a panel's y axis (repeatable: one per panel, from the top).
    #[arg(long)]
    ylabel: Vec<String>,
    /// log10 x axis (points at x <= 0 are left out).
    #[arg(long)]
    logx: bool,
    /// Show only A <= x <= B.
    #[arg(long, value_name = "A:B", allow_hyphen_values = true)]
    xlim: Option<String>,
}

/// `oleo plot`: curves from CSV files on stacked panels.
pub fn plot(args: &PlotArgs) -> ExitCode {
    use oleo::output::{
        overlay_panels, parse_limits, plot_panels, CurveSpec, OverlayRequest, XAxis,
    };
    let no_sources = SourceMap::new();
    let specs: Result<Vec<CurveSpec>, Diagnostic> =
        args.specs.iter().map(|s| CurveSpec::parse(s)).collect();
    let specs = match specs {
        Ok(s) => s,
        Err(d) => return report(&no_sources, &[d]),
    };
    let range = match args.xlim.as_deref().map(parse_limits).transpose() {
        Ok(r) => r,
        Err(d) => return report(&no_sources, &[d]),
    };
    if args.logx && range.is_some_and(|(lo, _)| lo <= 0.0) {
        return cli_error(
            format!(
                "`--xlim {}`: a log axis needs positive limits",
                args.xlim.as_deref().unwrap_or_default()
            ),
            "give e.g. --xlim 0.1:100 with --logx",
        );
    }
    let req = OverlayRequest {
        specs,
        x: args.x.clone(),
        y_labels: args.ylabel.clone(),
    };
    let (panels, x_column) = match overlay_panels(&req) {
        Ok(p) => p,
        Err(d) => return report(&no_sources, &[d]),
    };
    if args.logx
        && panels
            .iter()
            .flat_map(|p| &p.curves)
            .any(|c| c.x.iter().any(|x| *x <= 0.0))
    {
        eprintln!("warning: --logx leaves out the points at x <= 0");
    }
    let axis = XAxis {
        label: args.xlabel.clone().unwrap_or(x_column),
        log: args.logx,
        range,
    };
    let title = args.title.clone().unwrap_or_default();
    if let Err(e) = plot_panels(&args.out, &title, &axis, &panels) {
        return report(&no_sources, &[e.into()]);
    }
    let curves: usize = panels.iter().map(|p| p.curves.len()).sum();
    eprintln!(
        "{curves} curve(s) on {} panel(s) -> {}",
        panels.len(),
        args.out.display()
    );
    ExitCode::SUCCESS
}
