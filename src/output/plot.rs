//! Plots with plotters: time series (`--plot`) and x-y curves (stability maps, sweeps).
//!
//! One style for every plot: white background, light grid, axis labels with units
//! (`time [s]`), tick labels with as many decimals as the tick step needs, a legend placed
//! in the corner with the fewest data points, and up to eight clearly distinct colours
//! (Tableau 10). More series than fit one panel are spread over stacked panels sharing
//! the time axis, one unit per panel.

use super::results::ResultTable;
use super::text;
use super::OutputError;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Series drawn on one panel, at most (one colour each).
pub const MAX_SERIES_PER_PANEL: usize = 8;
/// Panels in one figure, at most.
pub const MAX_PANELS: usize = 6;

const WIDTH: u32 = 1000;
const PANEL_HEIGHT: u32 = 300;
const MIN_HEIGHT: u32 = 600;
const TITLE_HEIGHT: u32 = 40;
/// SVG figures are drawn this many times larger than their displayed size and scaled back
/// by the `viewBox`: plotters' backends work in whole pixels, so coordinates keep a tenth
/// of a pixel. PNGs are drawn at their own size.
const SVG_SCALE: u32 = 10;

/// Pixel sizes of the text (the PNG glyph tables hold exactly these).
const TITLE_PX: f64 = 20.0;
const LABEL_PX: f64 = 16.0;
const TICK_PX: f64 = 14.0;
const LEGEND_PX: f64 = 14.0;

/// Tableau 10 (the first eight are enough for one panel; stacked x-y panels use all ten
/// before repeating).
const PALETTE: [RGBColor; 10] = [
    RGBColor(0x1f, 0x77, 0xb4),
    RGBColor(0xff, 0x7f, 0x0e),
    RGBColor(0x2c, 0xa0, 0x2c),
    RGBColor(0xd6, 0x27, 0x28),
    RGBColor(0x94, 0x67, 0xbd),
    RGBColor(0x8c, 0x56, 0x4b),
    RGBColor(0xe3, 0x77, 0xc2),
    RGBColor(0x7f, 0x7f, 0x7f),
    RGBColor(0xbc, 0xbd, 0x22),
    RGBColor(0x17, 0xbe, 0xcf),
];

/// The file format a plot path asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotFormat {
    Svg,
    Png,
}

impl PlotFormat {
    /// By extension (case-insensitive): `.svg` or `.png`.
    pub fn from_path(path: &Path) -> Result<PlotFormat, OutputError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("svg") => Ok(PlotFormat::Svg),
            Some("png") => Ok(PlotFormat::Png),
            other => Err(OutputError::new(
                path,
                match other {
                    Some(e) => format!("cannot plot to a `.{e}` file"),
                    None => "a plot file needs an extension".to_string(),
                },
            )
            .with_help("name the plot `something.svg` or `something.png`")),
        }
    }
}

/// One series of a time plot: (name, values, unit).
pub type TimeSeries = (String, Vec<f64>, Option<String>);

/// How an x-y curve is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CurveStyle {
    #[default]
    Line,
    /// Filled dots.
    Points,
    LinePoints,
    /// `x` markers, no line (poles of a pole-zero map).
    Crosses,
    /// Hollow `o` markers, no line (zeros of a pole-zero map).
    Rings,
}

impl CurveStyle {
    /// Markers only, no connecting line.
    fn markers_only(self) -> bool {
        matches!(
            self,
            CurveStyle::Points | CurveStyle::Crosses | CurveStyle::Rings
        )
    }

    /// The marker drawn at the points (the legend shows it when there is no line).
    fn marker(self) -> CurveStyle {
        match self {
            CurveStyle::Line | CurveStyle::LinePoints => CurveStyle::Points,
            other => other,
        }
    }
}

/// One curve of an x-y plot.
#[derive(Debug, Clone, PartialEq)]
pub struct XyCurve {
    pub name: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub style: CurveStyle,
}

/// `name [unit]`, or `name` without a unit.
pub fn axis_label(name: &str, unit: Option<&str>) -> String {
    match unit {
        Some(u) if !u.is_empty() => format!("{name} [{u}]"),
        _ => name.to_string(),
    }
}

/// Plot variables against time, to SVG or PNG by the extension of `path`.
///
/// `series` holds (name, values, unit); each `values` has one entry per `time`. Series are
/// grouped by unit, in order of appearance, each group on its own panel (several panels if
/// it has more than [`MAX_SERIES_PER_PANEL`] series); more than [`MAX_PANELS`] panels is an
/// error. Non-finite values leave gaps.
pub fn plot_time_series(
    path: &Path,
    title: &str,
    time: &[f64],
    series: &[TimeSeries],
) -> Result<(), OutputError> {
    let format = PlotFormat::from_path(path)?;
    if series.is_empty() {
        return Err(OutputError::new(path, "nothing to plot: no series given"));
    }
    for (name, values, _) in series {
        if values.len() != time.len() {
            return Err(OutputError::new(
                path,
                format!(
                    "series `{name}` has {} values for {} time points",
                    values.len(),
                    time.len()
                ),
            ));
        }
    }
    // Group by unit, keeping the order in which units first appear.
    let mut groups: Vec<(Option<&str>, Vec<usize>)> = Vec::new();
    for (i, (_, _, unit)) in series.iter().enumerate() {
        let u = unit.as_deref().filter(|u| !u.is_empty());
        match groups.iter_mut().find(|(g, _)| *g == u) {
            Some((_, members)) => members.push(i),
            None => groups.push((u, vec![i])),
        }
    }
    let n_panels: usize = groups
        .iter()
        .map(|(_, m)| m.len().div_ceil(MAX_SERIES_PER_PANEL))
        .sum();
    let panel_h = Figure::height(n_panels) as f64 / n_panels.max(1) as f64;
    // Names joined along the y axis must fit its length (about 0.6 em a character).
    let max_label_chars = ((panel_h - 60.0) * 0.85 / (0.6 * LABEL_PX)) as usize;
    let mut panels = Vec::new();
    for (unit, members) in &groups {
        for chunk in members.chunks(MAX_SERIES_PER_PANEL) {
            let names: Vec<&str> = chunk.iter().map(|&i| series[i].0.as_str()).collect();
            let joined = names.join(", ");
            let what = if names.len() == 1 || joined.chars().count() <= max_label_chars {
                joined
            } else {
                "value".to_string()
            };
            panels.push(Panel {
                x_label: String::new(),
                y_label: axis_label(&what, *unit),
                curves: chunk
                    .iter()
                    .map(|&i| Curve {
                        name: &series[i].0,
                        x: time,
                        y: &series[i].1,
                        style: CurveStyle::Line,
                    })
                    .collect(),
                pad_x: false,
                log_x: false,
                x_range: None,
                colors: (0..chunk.len()).collect(),
            });
        }
    }
    if panels.len() > MAX_PANELS {
        return Err(OutputError::new(
            path,
            format!(
                "{} series need {} panels (one unit per panel, at most {} series each); at most {} fit one plot",
                series.len(),
                panels.len(),
                MAX_SERIES_PER_PANEL,
                MAX_PANELS
            ),
        )
        .with_help("select fewer variables (--vars)"));
    }
    if let Some(last) = panels.last_mut() {
        last.x_label = "time [s]".to_string();
    }
    render_to(path, format, &Figure::new(title, panels))
}

/// Plot curves y(x) on one panel with the same styling as [`plot_time_series`]; the axis
/// labels are used as given (see [`axis_label`]). At most [`MAX_SERIES_PER_PANEL`] curves.
pub fn plot_xy(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    curves: &[XyCurve],
) -> Result<(), OutputError> {
    let axis = XAxis {
        label: x_label.to_string(),
        ..XAxis::default()
    };
    let panel = XyPanel {
        y_label: y_label.to_string(),
        curves: curves.to_vec(),
    };
    plot_panels(path, title, &axis, std::slice::from_ref(&panel))
}

/// One panel of a stacked x-y figure: its y-axis label and its curves.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct XyPanel {
    pub y_label: String,
    pub curves: Vec<XyCurve>,
}

/// The x axis shared by the panels of a stacked figure.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct XAxis {
    /// Shown under the bottom panel only.
    pub label: String,
    /// A log10 axis (decade ticks labelled 1, 10, 100, ...); points with x <= 0 are left out.
    pub log: bool,
    /// Show only `lo <= x <= hi` (default: the data's range).
    pub range: Option<(f64, f64)>,
}

/// Plot panels stacked vertically over one x axis (same styling as [`plot_xy`]). Each
/// curve keeps its own x values, so curves from different grids can share a panel. At most
/// [`MAX_PANELS`] panels of at most [`MAX_SERIES_PER_PANEL`] curves.
pub fn plot_panels(
    path: &Path,
    title: &str,
    axis: &XAxis,
    panels: &[XyPanel],
) -> Result<(), OutputError> {
    let format = PlotFormat::from_path(path)?;
    check_panels(path, axis, panels)?;
    // The x values with the points the axis cannot show replaced by gaps (NaN).
    let shown: Vec<Vec<Vec<f64>>> = panels
        .iter()
        .map(|p| p.curves.iter().map(|c| visible_x(c, axis)).collect())
        .collect();
    let n = panels.len();
    // One colour per curve name across the figure: the same series on several panels
    // (a Bode plot's magnitude and phase) keeps its colour, different ones differ.
    let mut names: Vec<&str> = Vec::new();
    let colors: Vec<Vec<usize>> = panels
        .iter()
        .map(|p| {
            p.curves
                .iter()
                .map(|c| match names.iter().position(|n| *n == c.name) {
                    Some(i) => i,
                    None => {
                        names.push(&c.name);
                        names.len() - 1
                    }
                })
                .collect()
        })
        .collect();
    let panels: Vec<Panel> = panels
        .iter()
        .zip(&shown)
        .enumerate()
        .map(|(k, (p, xs))| Panel {
            x_label: if k + 1 == n {
                axis.label.clone()
            } else {
                String::new()
            },
            y_label: p.y_label.clone(),
            curves: p
                .curves
                .iter()
                .zip(xs)
                .map(|(c, x)| Curve {
                    name: &c.name,
                    x,
                    y: &c.y,
                    style: c.style,
                })
                .collect(),
            pad_x: p.curves.iter().any(|c| c.style != CurveStyle::Line),
            log_x: axis.log,
            x_range: axis.range,
            colors: colors[k].clone(),
        })
        .collect();
    render_to(path, format, &Figure::new(title, panels))
}

/// The limits [`plot_panels`] enforces, as errors naming the plot file.
fn check_panels(path: &Path, axis: &XAxis, panels: &[XyPanel]) -> Result<(), OutputError> {
    if panels.iter().all(|p| p.curves.is_empty()) {
        return Err(OutputError::new(path, "nothing to plot: no curves given"));
    }
    if panels.len() > MAX_PANELS {
        return Err(OutputError::new(
            path,
            format!(
                "{} panels given; one figure holds at most {MAX_PANELS}",
                panels.len()
            ),
        ));
    }
    for (k, p) in panels.iter().enumerate() {
        if p.curves.len() > MAX_SERIES_PER_PANEL {
            return Err(OutputError::new(
                path,
                format!(
                    "{} curves on panel {}; one panel shows at most {MAX_SERIES_PER_PANEL}",
                    p.curves.len(),
                    k + 1
                ),
            ));
        }
        for c in &p.curves {
            if c.x.len() != c.y.len() {
                return Err(OutputError::new(
                    path,
                    format!(
                        "curve `{}` has {} x values and {} y values",
                        c.name,
                        c.x.len(),
                        c.y.len()
                    ),
                ));
            }
        }
    }
    if let Some((lo, hi)) = axis.range {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) || (axis.log && lo <= 0.0) {
            return Err(OutputError::new(
                path,
                format!("the x range {lo}..{hi} is empty or not finite"),
            )
            .with_help(if axis.log {
                "on a log axis both limits must be positive, the first smaller"
            } else {
                "give two finite limits, the first smaller"
            }));
        }
    }
    Ok(())
}

/// A curve's x values with the points outside the axis range, or at x <= 0 on a log axis,
/// made NaN: they are not drawn and do not widen the y range.
fn visible_x(c: &XyCurve, axis: &XAxis) -> Vec<f64> {
    c.x.iter()
        .map(|&x| {
            let inside = axis.range.is_none_or(|(lo, hi)| x >= lo && x <= hi);
            if inside && (!axis.log || x > 0.0) {
                x
            } else {
                f64::NAN
            }
        })
        .collect()
}

/// Plot every column of a results table (other than `time`) against `time`; `unit_of`
/// gives a column's unit, if known.
pub fn plot_table(
    path: &Path,
    title: &str,
    table: &ResultTable,
    unit_of: &dyn Fn(&str) -> Option<String>,
) -> Result<(), OutputError> {
    let Some(time) = table.time() else {
        return Err(OutputError::new(path, "the results have no `time` column"));
    };
    let series: Vec<TimeSeries> = table
        .names
        .iter()
        .zip(&table.columns)
        .filter(|(n, _)| n.as_str() != "time")
        .map(|(n, c)| (n.clone(), c.clone(), unit_of(n)))
        .collect();
    plot_time_series(path, title, time, &series)
}

#[derive(Clone)]
struct Curve<'a> {
    name: &'a str,
    x: &'a [f64],
    y: &'a [f64],
    style: CurveStyle,
}

#[derive(Clone)]
struct Panel<'a> {
    /// Empty: no x label on this panel (stacked panels label only the bottom one).
    x_label: String,
    y_label: String,
    curves: Vec<Curve<'a>>,
    /// Pad the x range (so that markers at the ends are not cut).
    pad_x: bool,
    /// log10 x axis; every x given is positive or NaN.
    log_x: bool,
    /// Fixed x limits instead of the data's range.
    x_range: Option<(f64, f64)>,
    /// Palette index of each curve (on stacked x-y panels one colour per curve name across
    /// the figure; time-series panels each start at 0).
    colors: Vec<usize>,
}

struct Figure<'a> {
    title: &'a str,
    panels: Vec<Panel<'a>>,
    /// Drawing units per displayed pixel (see [`SVG_SCALE`]).
    scale: u32,
}

impl<'a> Figure<'a> {
    fn new(title: &'a str, panels: Vec<Panel<'a>>) -> Figure<'a> {
        Figure {
            title,
            panels,
            scale: 1,
        }
    }

    /// The size drawn on, in drawing units.
    fn size(&self) -> (u32, u32) {
        (
            WIDTH * self.scale,
            Figure::height(self.panels.len()) * self.scale,
        )
    }

    fn height(panels: usize) -> u32 {
        (TITLE_HEIGHT + panels as u32 * PANEL_HEIGHT).max(MIN_HEIGHT)
    }
}

fn render_to(path: &Path, format: PlotFormat, fig: &Figure) -> Result<(), OutputError> {
    let size = fig.size();
    let mut svg = String::new();
    match format {
        PlotFormat::Svg => {
            let big = Figure {
                title: fig.title,
                panels: fig.panels.clone(),
                scale: SVG_SCALE,
            };
            draw_guarded(
                path,
                SVGBackend::with_string(&mut svg, big.size()).into_drawing_area(),
                &big,
                &BLACK.to_rgba(),
            )?;
            let svg = displayed_size(&svg, size);
            std::fs::write(path, svg).map_err(|e| OutputError::io(path, "cannot write", e))
        }
        PlotFormat::Png => {
            // The text is drawn from the SVG's text items, at the PNG's own size.
            draw_guarded(
                path,
                SVGBackend::with_string(&mut svg, size).into_drawing_area(),
                fig,
                &BLACK.to_rgba(),
            )?;
            let (w, h) = size;
            let mut buf = vec![255u8; (w * h * 3) as usize];
            draw_guarded(
                path,
                BitMapBackend::with_buffer(&mut buf, size).into_drawing_area(),
                fig,
                &TRANSPARENT,
            )?;
            for item in text::svg_text_items(&svg) {
                text::draw_text_rgb(&mut buf, w, h, &item);
            }
            let mut png = BitMapBackend::new(path, size);
            png.blit_bitmap((0, 0), size, &buf)
                .and_then(|_| png.present())
                .map_err(|e| OutputError::io(path, "cannot write the PNG", e))
        }
    }
}

/// Draw, turning plotters errors and panics (a font it cannot use) into an `OutputError`.
fn draw_guarded<DB: DrawingBackend>(
    path: &Path,
    root: DrawingArea<DB, Shift>,
    fig: &Figure,
    text_color: &RGBAColor,
) -> Result<(), OutputError> {
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        draw(&root, fig, text_color).and_then(|_| root.present().map_err(|e| e.to_string()))
    }));
    match result {
        Ok(Ok(())) => Ok(()),
        Ok(Err(e)) => Err(OutputError::new(path, format!("cannot draw the plot: {e}"))),
        Err(_) => Err(OutputError::new(
            path,
            "cannot draw the plot: the plotting library panicked",
        )),
    }
}

/// The SVG's root element sized for display (`width`, `height`) while its `viewBox` keeps
/// the drawing units.
fn displayed_size(svg: &str, (w, h): (u32, u32)) -> String {
    let Some(end) = svg.find('>') else {
        return svg.to_string();
    };
    let (head, rest) = svg.split_at(end);
    let Some(view) = head.find("viewBox=") else {
        return svg.to_string();
    };
    format!("<svg width=\"{w}\" height=\"{h}\" {}{rest}", &head[view..])
}

fn font(px: f64, color: &RGBAColor) -> TextStyle<'static> {
    // plotters-svg writes `font-size = size / 1.24`; ask for the size that comes out as px.
    ("sans-serif", px * 1.24).into_font().color(color)
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    tc: &RGBAColor,
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let body = if fig.title.is_empty() {
        root.clone()
    } else {
        root.titled(fig.title, font(TITLE_PX * fig.scale as f64, tc))
            .map_err(e)?
    };
    let areas = body.split_evenly((fig.panels.len(), 1));
    // Stacked panels share their x axis: one y label area, the widest, lines them up.
    let y_area = fig
        .panels
        .iter()
        .zip(&areas)
        .map(|(p, a)| y_label_area(p, a.dim_in_pixel().1 / fig.scale))
        .max()
        .unwrap_or(0);
    for (panel, area) in fig.panels.iter().zip(&areas) {
        draw_panel(area, panel, tc, fig.scale, y_area)?;
    }
    Ok(())
}

/// Ticks on a panel's y axis: fewer on short panels.
fn y_tick_count(height_px: u32) -> usize {
    if height_px < 400 {
        6
    } else {
        8
    }
}

/// Width [displayed px] of a panel's y tick labels and axis label.
fn y_label_area(panel: &Panel, height_px: u32) -> u32 {
    let (y0, y1) = range(panel.curves.iter().flat_map(visible_y), true, true);
    let ticks = RangedCoordf64::from(y0..y1).key_points(y_tick_count(height_px));
    let fmt = TickFormat::new(&ticks);
    let chars = ticks
        .iter()
        .map(|v| fmt.format(*v).chars().count())
        .max()
        .unwrap_or(4);
    (0.64 * TICK_PX * chars as f64 + 1.3 * LABEL_PX + 24.0).ceil() as u32
}

/// Ticks asked of the x axis (and of y on small panels / large ones).
const X_TICKS: usize = 10;

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    tc: &RGBAColor,
    scale: u32,
    y_area: u32,
) -> Result<(), String> {
    let (x0, x1) = x_limits(panel);
    let (y0, y1) = range(panel.curves.iter().flat_map(visible_y), true, true);
    if panel.log_x {
        let ticks = log_ticks(x0, x1);
        let coord = (x0..x1).log_scale().with_key_points(ticks);
        draw_chart(
            area,
            panel,
            tc,
            (scale, y_area),
            coord,
            (x0, x1),
            (y0, y1),
            &|v| log_tick_label(*v),
        )
    } else {
        let x_fmt = TickFormat::new(&RangedCoordf64::from(x0..x1).key_points(X_TICKS));
        let coord = RangedCoordf64::from(x0..x1);
        draw_chart(
            area,
            panel,
            tc,
            (scale, y_area),
            coord,
            (x0, x1),
            (y0, y1),
            &|v| x_fmt.format(*v),
        )
    }
}

/// The x limits of a panel: fixed, or the data's (in log space on a log axis).
fn x_limits(panel: &Panel) -> (f64, f64) {
    if let Some(r) = panel.x_range {
        return r;
    }
    let xs = panel.curves.iter().flat_map(|c| c.x.iter());
    if !panel.log_x {
        return range(xs, panel.pad_x, false);
    }
    let logs: Vec<f64> = xs.filter(|x| **x > 0.0).map(|x| x.log10()).collect();
    let (l0, l1) = range(logs.iter(), panel.pad_x, false);
    (10f64.powf(l0), 10f64.powf(l1))
}

/// The y values of the points that are drawn (x finite).
fn visible_y<'a>(c: &'a Curve<'a>) -> impl Iterator<Item = &'a f64> {
    c.x.iter()
        .zip(c.y)
        .filter(|(x, _)| x.is_finite())
        .map(|(_, y)| y)
}

/// Draw the mesh, the curves and the legend of one panel on x coordinate `coord`.
fn draw_chart<DB: DrawingBackend, X>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    tc: &RGBAColor,
    (scale, y_area): (u32, u32),
    coord: X,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    x_label: &dyn Fn(&f64) -> String,
) -> Result<(), String>
where
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    // Lengths below are in displayed pixels; `k` turns them into drawing units.
    let sk = scale as i32;
    let kf = scale as f64;
    let y_ticks = y_tick_count(area.dim_in_pixel().1 / scale);
    let y_fmt = TickFormat::new(&RangedCoordf64::from(y0..y1).key_points(y_ticks));
    let x_area = if panel.x_label.is_empty() { 30 } else { 52 };

    let mut chart = ChartBuilder::on(area)
        .margin_top(12 * sk)
        .margin_right(24 * sk)
        .margin_left(8 * sk)
        .margin_bottom(4 * sk)
        .x_label_area_size(x_area * scale)
        .y_label_area_size(y_area * scale)
        .build_cartesian_2d(coord, y0..y1)
        .map_err(e)?;
    let yf = |v: &f64| y_fmt.format(*v);
    let mut mesh = chart.configure_mesh();
    mesh.x_labels(X_TICKS)
        .y_labels(y_ticks)
        .x_label_formatter(x_label)
        .y_label_formatter(&yf)
        .label_style(font(TICK_PX * kf, tc))
        .axis_desc_style(font(LABEL_PX * kf, tc))
        .bold_line_style(RGBColor(0xdd, 0xdd, 0xdd).stroke_width(scale))
        .light_line_style(TRANSPARENT)
        .axis_style(RGBColor(0x40, 0x40, 0x40).stroke_width(scale))
        .set_all_tick_mark_size(5 * sk)
        .y_desc(panel.y_label.as_str());
    if !panel.x_label.is_empty() {
        mesh.x_desc(panel.x_label.as_str());
    }
    mesh.draw().map_err(e)?;

    let plot_px = chart.plotting_area().dim_in_pixel();
    let to_u = |x: f64| if panel.log_x { x.log10() } else { x };
    let (u0, u1) = (to_u(x0), to_u(x1));
    for (k, c) in panel.curves.iter().enumerate() {
        let color = PALETTE[panel.colors.get(k).copied().unwrap_or(k) % PALETTE.len()];
        let line = color.stroke_width(2 * scale);
        let mut labelled = false;
        let name = legend_text(c.name);
        let label = |anno: &mut SeriesAnno<'_, DB>, style: CurveStyle| {
            let anno = anno.label(name.as_str());
            match style {
                CurveStyle::Points => {
                    anno.legend(move |(x, y)| {
                        Circle::new((x + 10 * sk, y), 4 * sk, color.filled())
                    });
                }
                CurveStyle::Crosses => {
                    anno.legend(move |(x, y)| {
                        Cross::new((x + 10 * sk, y), 5 * sk, color.stroke_width(2 * scale))
                    });
                }
                CurveStyle::Rings => {
                    anno.legend(move |(x, y)| {
                        Circle::new((x + 10 * sk, y), 5 * sk, color.stroke_width(2 * scale))
                    });
                }
                _ => {
                    anno.legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20 * sk, y)], line)
                    });
                }
            }
        };
        if !c.style.markers_only() {
            for seg in finite_segments(c.x, c.y) {
                let seg = if panel.log_x {
                    seg // decimate() assumes a linear x axis
                } else {
                    decimate(seg, (x0, x1), plot_px.0)
                };
                let anno = chart.draw_series(LineSeries::new(seg, line)).map_err(e)?;
                if !labelled {
                    label(anno, c.style);
                    labelled = true;
                }
            }
        }
        if c.style != CurveStyle::Line {
            let pts =
                c.x.iter()
                    .zip(c.y)
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .map(|(&x, &y)| (x, y));
            let anno = match c.style {
                CurveStyle::Crosses => chart
                    .draw_series(pts.map(|p| Cross::new(p, 5 * sk, color.stroke_width(2 * scale))))
                    .map_err(e)?,
                CurveStyle::Rings => chart
                    .draw_series(pts.map(|p| Circle::new(p, 5 * sk, color.stroke_width(2 * scale))))
                    .map_err(e)?,
                _ => chart
                    .draw_series(pts.map(|p| Circle::new(p, 3 * sk, color.filled())))
                    .map_err(e)?,
            };
            if !labelled {
                label(anno, c.style.marker());
                labelled = true;
            }
        }
        if !labelled {
            // No finite point at all: still list it in the legend.
            let anno = chart
                .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())
                .map_err(e)?;
            label(anno, c.style);
        }
    }

    chart
        .configure_series_labels()
        .position(legend_corner(panel, &to_u, (u0, u1), (y0, y1), plot_px, kf))
        .margin(8 * scale)
        .legend_area_size(28 * scale)
        .border_style(RGBColor(0xaa, 0xaa, 0xaa).stroke_width(scale))
        .background_style(WHITE.mix(0.9))
        .label_font(font(LEGEND_PX * kf, tc))
        .draw()
        .map_err(e)?;
    Ok(())
}

/// Tick positions of a log axis over [x0, x1]: the decades inside it, else 1-2-5 steps,
/// else 1..9 steps, else the two ends (a range too narrow for round numbers).
fn log_ticks(x0: f64, x1: f64) -> Vec<f64> {
    let (d0, d1) = (x0.log10().floor() as i32, x1.log10().ceil() as i32);
    let slack = 1e-9 * (x1 - x0);
    for mantissas in [
        &[1.0][..],
        &[1.0, 2.0, 5.0],
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
    ] {
        let ticks: Vec<f64> = (d0..=d1)
            .flat_map(|d| mantissas.iter().map(move |m| m * 10f64.powi(d)))
            .filter(|v| *v >= x0 - slack && *v <= x1 + slack)
            .collect();
        if ticks.len() >= 2 {
            return ticks;
        }
    }
    vec![x0, x1]
}

/// A log-axis tick label: the number itself (`0.1`, `1`, `20`, `1000`), scientific
/// (`1e6`) outside 1e-4..1e6; six significant digits at most.
fn log_tick_label(v: f64) -> String {
    let v: f64 = format!("{v:.5e}").parse().unwrap_or(v);
    if v != 0.0 && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

type SeriesAnno<'a, DB> = plotters::chart::SeriesAnno<'a, DB>;

/// The legend's name, padded with spaces that plotters counts when it sizes the legend
/// box (it assumes 0.565 px of width per pixel of font size and character; DejaVu Sans is
/// wider) and that neither SVG (blanks collapse) nor the PNG text shows.
fn legend_text(name: &str) -> String {
    let estimate = 0.565 * LEGEND_PX * name.chars().count() as f64;
    let real = text::text_width(name, LEGEND_PX) as f64;
    let pad = ((real - estimate) / (0.565 * LEGEND_PX)).ceil().max(0.0) as usize + 1;
    format!("{name}{}", " ".repeat(pad))
}

/// Thin a line with far more points than pixel columns: per column keep the first, the
/// lowest, the highest and the last point (in their order), which draws the same picture.
/// Only for x that never decreases (time series); anything else is returned unchanged.
fn decimate(seg: Vec<(f64, f64)>, (x0, x1): (f64, f64), width_px: u32) -> Vec<(f64, f64)> {
    let cols = width_px.max(1) as usize;
    if seg.len() <= 8 * cols || seg.windows(2).any(|w| w[1].0 < w[0].0) || x1 <= x0 {
        return seg;
    }
    let col_of = |x: f64| (((x - x0) / (x1 - x0)) * cols as f64).floor() as i64;
    let mut out = Vec::with_capacity(4 * cols + 4);
    let mut i = 0;
    while i < seg.len() {
        let col = col_of(seg[i].0);
        let mut j = i;
        let (mut lo, mut hi) = (i, i);
        while j < seg.len() && col_of(seg[j].0) == col {
            if seg[j].1 < seg[lo].1 {
                lo = j;
            }
            if seg[j].1 > seg[hi].1 {
                hi = j;
            }
            j += 1;
        }
        let mut keep = [i, lo, hi, j - 1];
        keep.sort_unstable();
        let mut last = usize::MAX;
        for k in keep {
            if k != last {
                out.push(seg[k]);
                last = k;
            }
        }
        i = j;
    }
    out
}

/// Runs of consecutive finite points.
fn finite_segments(x: &[f64], y: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for (&a, &b) in x.iter().zip(y) {
        if a.is_finite() && b.is_finite() {
            cur.push((a, b));
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// Finite min..max, padded by 5 % if asked; a constant gets a band around it.
fn range<'a>(values: impl Iterator<Item = &'a f64>, pad: bool, is_y: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &v in values {
        if v.is_finite() {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    if hi - lo <= f64::EPSILON * lo.abs().max(hi.abs()) {
        let d = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        return (lo - d, hi + d);
    }
    let p = if pad {
        if is_y {
            0.05
        } else {
            0.02
        }
    } else {
        0.0
    };
    let d = (hi - lo) * p;
    (lo - d, hi + d)
}

/// The legend corner covering the fewest data points; `to_u` maps x to the axis's
/// linear coordinate (log10 on a log axis), `u0..u1` its range.
fn legend_corner(
    panel: &Panel,
    to_u: &dyn Fn(f64) -> f64,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    (pw, ph): (u32, u32),
    scale: f64,
) -> SeriesLabelPosition {
    let longest = panel
        .curves
        .iter()
        .map(|c| text::text_width(c.name, LEGEND_PX))
        .max()
        .unwrap_or(0) as f64;
    let bw = (scale * (longest + 50.0) / pw.max(1) as f64).min(1.0);
    let bh = (scale * (panel.curves.len() as f64 * (LEGEND_PX + 8.0) + 20.0) / ph.max(1) as f64)
        .min(1.0);
    let corners = [
        (SeriesLabelPosition::UpperRight, 1.0 - bw, 1.0 - bh),
        (SeriesLabelPosition::UpperLeft, 0.0, 1.0 - bh),
        (SeriesLabelPosition::LowerRight, 1.0 - bw, 0.0),
        (SeriesLabelPosition::LowerLeft, 0.0, 0.0),
    ];
    let mut counts = [0usize; 4];
    for c in &panel.curves {
        let step = (c.x.len() / 2000).max(1);
        for (x, y) in c.x.iter().zip(c.y).step_by(step) {
            let u = (to_u(*x) - x0) / (x1 - x0);
            let v = (y - y0) / (y1 - y0);
            for (k, (_, cu, cv)) in corners.iter().enumerate() {
                if u >= *cu && u <= cu + bw && v >= *cv && v <= cv + bh {
                    counts[k] += 1;
                }
            }
        }
    }
    let best = (0..4).min_by_key(|&k| counts[k]).unwrap_or(0);
    corners[best].0.clone()
}

/// Tick labels with one format for the whole axis: fixed with as many decimals as the
/// step needs, or scientific for very large or small magnitudes.
struct TickFormat {
    scientific: bool,
    digits: usize,
    zero: f64,
}

impl TickFormat {
    fn new(ticks: &[f64]) -> TickFormat {
        let step = ticks
            .windows(2)
            .map(|w| (w[1] - w[0]).abs())
            .filter(|d| *d > 0.0)
            .fold(f64::INFINITY, f64::min);
        let step = if step.is_finite() { step } else { 1.0 };
        let mag = ticks.iter().fold(0.0f64, |m, t| m.max(t.abs()));
        let zero = step * 1e-9;
        let scientific = mag >= 1e5 || (mag > 0.0 && mag < 1e-3);
        let fits = |d: usize, t: f64| {
            let s = if scientific {
                format!("{t:.d$e}")
            } else {
                format!("{t:.d$}")
            };
            s.parse::<f64>().is_ok_and(|p| (p - t).abs() <= step * 1e-6)
        };
        let digits = (0..=12)
            .find(|&d| ticks.iter().all(|&t| t.abs() < zero || fits(d, t)))
            .unwrap_or(12);
        TickFormat {
            scientific,
            digits,
            zero,
        }
    }

    fn format(&self, v: f64) -> String {
        let v = if v.abs() < self.zero { 0.0 } else { v };
        let d = self.digits;
        if self.scientific && v != 0.0 {
            format!("{v:.d$e}")
        } else if self.scientific {
            "0".to_string()
        } else {
            format!("{v:.d$}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_formats() {
        let f = TickFormat::new(&[0.0, 0.25, 0.5, 0.75, 1.0]);
        assert_eq!(f.format(0.25), "0.25");
        assert_eq!(f.format(1.0), "1.00");
        let f = TickFormat::new(&[0.0, 0.5, 1.0, 1.5, 2.0]);
        assert_eq!(f.format(2.0), "2.0");
        let f = TickFormat::new(&[-200.0, 0.0, 200.0]);
        assert_eq!(f.format(-200.0), "-200");
        let f = TickFormat::new(&[0.0, 2e-4, 4e-4]);
        assert_eq!(f.format(2e-4), "2e-4");
        assert_eq!(f.format(1e-20), "0");
        let f = TickFormat::new(&[0.0, 2.5e5, 5e5]);
        assert_eq!(f.format(2.5e5), "2.5e5");
        // Rounding noise from the tick generator does not show.
        let f = TickFormat::new(&[0.1, 0.2, 0.30000000000000004]);
        assert_eq!(f.format(0.30000000000000004), "0.3");
    }

    /// A straight line drawn in an SVG stays straight to about a tenth of a pixel: the
    /// drawing units are 1/SVG_SCALE pixel, and the root element shows the figure at its
    /// displayed size.
    #[test]
    fn svg_coordinates_keep_sub_pixel_precision() {
        let dir = std::env::temp_dir().join(format!("oleo-plot-subpixel-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("line.svg");
        let x: Vec<f64> = (0..=200).map(|i| i as f64 / 200.0).collect();
        let y: Vec<f64> = x.iter().map(|v| 0.37 * v).collect();
        let curve = XyCurve {
            name: "line".into(),
            x,
            y,
            style: CurveStyle::Line,
        };
        plot_xy(&path, "", "x", "y", &[curve]).expect("plots");
        let svg = std::fs::read_to_string(&path).expect("written");
        let _ = std::fs::remove_dir_all(&dir);
        let (w, h) = (WIDTH, MIN_HEIGHT);
        assert!(
            svg.starts_with(&format!(
                "<svg width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {} {}\"",
                w * SVG_SCALE,
                h * SVG_SCALE
            )),
            "{}",
            &svg[..120]
        );
        // The data line: the polyline in the curve's colour with the most points.
        let colour = format!(
            "stroke=\"#{:02X}{:02X}{:02X}\"",
            PALETTE[0].0, PALETTE[0].1, PALETTE[0].2
        );
        let points: Vec<(f64, f64)> = svg
            .lines()
            .filter(|l| l.starts_with("<polyline") && l.contains(&colour))
            .filter_map(|l| {
                l.split("points=\"")
                    .nth(1)?
                    .split('"')
                    .next()
                    .map(str::to_string)
            })
            .max_by_key(|p| p.len())
            .expect("a data polyline")
            .split_whitespace()
            .filter_map(|p| {
                let (a, b) = p.split_once(',')?;
                Some((a.parse().ok()?, b.parse().ok()?))
            })
            .collect();
        assert!(points.len() > 100, "{} points", points.len());
        let (a, b) = (points[0], points[points.len() - 1]);
        let worst = points
            .iter()
            .map(|p| {
                let t = (p.0 - a.0) / (b.0 - a.0);
                (p.1 - (a.1 + t * (b.1 - a.1))).abs()
            })
            .fold(0.0f64, f64::max)
            / SVG_SCALE as f64;
        // Rounding x and y to drawing units puts a point off the line by at most about one
        // unit (0.1 px); whole pixels would give up to a pixel.
        assert!(worst <= 0.15, "off the line by {worst} px");
    }

    #[test]
    fn ranges() {
        assert_eq!(range([1.0, 1.0].iter(), true, true), (0.9, 1.1));
        assert_eq!(range([0.0].iter(), true, true), (-1.0, 1.0));
        assert_eq!(range([f64::NAN].iter(), true, true), (-1.0, 1.0));
        assert_eq!(range([0.0, 10.0].iter(), false, false), (0.0, 10.0));
    }

    #[test]
    fn decimation_keeps_the_envelope() {
        let seg: Vec<(f64, f64)> = (0..100_000)
            .map(|k| (k as f64, ((k as f64) * 0.37).sin()))
            .collect();
        let d = decimate(seg.clone(), (0.0, 99_999.0), 500);
        assert!(d.len() <= 4 * 501, "{}", d.len());
        assert_eq!(d.first(), seg.first());
        assert_eq!(d.last(), seg.last());
        let max = d.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        assert!(max > 0.9999);
        assert!(d.windows(2).all(|w| w[1].0 >= w[0].0));
        let short = vec![(0.0, 1.0), (1.0, 2.0)];
        assert_eq!(decimate(short.clone(), (0.0, 1.0), 500), short);
    }

    #[test]
    fn segments_break_at_nan() {
        let s = finite_segments(&[0.0, 1.0, 2.0, 3.0], &[1.0, f64::NAN, 2.0, 3.0]);
        assert_eq!(s, vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 3.0)]]);
    }
}
