//! Time-series figures (the paper's Figs 4–6, the ablations, a run's joint
//! figures): line plots with legends, barrier lines, an optional zoom inset,
//! rendered to PNG and SVG. The log-axis panels of [`crate::log`] share this
//! module's font and [`palette`].
//!
//! * **Fonts.** DejaVu Sans ships in `assets/fonts/` (licence beside it) and is
//!   compiled into the binary with `include_bytes!` and registered through
//!   plotters' `ab_glyph` support, so rendering needs no system font,
//!   fontconfig or freetype. The family is registered under the name
//!   `"DejaVu Sans, sans-serif"`, which is also what SVG files name, so an SVG
//!   viewer without DejaVu falls back to its sans-serif font.
//! * **Symbols.** Labels take a small markup: `x_{d1}` is a subscript,
//!   `10^{-3}` a superscript, a single character after `_`/`^` needs no braces
//!   (`k_a`), a backslash makes the next character literal (`no\_nn`).
//!   Everything else is literal Unicode (α, τ, ‖Ŵ‖, ±, ·).
//! * **Fidelity.** Long series are decimated per pixel column by min/max
//!   (every peak of a 30 000-sample trace survives); non-finite samples break
//!   the line instead of being interpolated over. Axes whose values are tiny
//!   or huge get a common `×10ⁿ` factor in their label rather than unreadable
//!   tick labels.
//! * **Output.** [`render`] writes `<stem>.png` (drawn at 2× scale) and
//!   `<stem>.svg` atomically (see [`crate::atomic`]).

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use anyhow::{Result, anyhow};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontStyle, FontTransform, register_font};

/// Font family name used for every text element (see the module docs).
pub const FONT: &str = "DejaVu Sans, sans-serif";

/// DejaVu Sans, compiled in (licence: `assets/fonts/LICENSE-DejaVu.txt`).
static FONT_BYTES: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

/// Registers the shipped font with plotters once per process.
pub(crate) fn ensure_font() -> Result<()> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| register_font(FONT, FontStyle::Normal, FONT_BYTES).is_ok());
    if ok {
        Ok(())
    } else {
        Err(anyhow!(
            "the shipped font assets/fonts/DejaVuSans.ttf could not be parsed"
        ))
    }
}

/// Colour-blind-safe palette (Okabe & Ito 2008) plus the barrier colour.
pub mod palette {
    use plotters::style::RGBColor;
    /// Blue, first series.
    pub const BLUE: RGBColor = RGBColor(0, 114, 178);
    /// Vermilion, second series.
    pub const VERMILION: RGBColor = RGBColor(213, 94, 0);
    /// Bluish green.
    pub const GREEN: RGBColor = RGBColor(0, 158, 115);
    /// Reddish purple.
    pub const PURPLE: RGBColor = RGBColor(204, 121, 167);
    /// Orange.
    pub const ORANGE: RGBColor = RGBColor(230, 159, 0);
    /// Sky blue.
    pub const SKY: RGBColor = RGBColor(86, 180, 233);
    /// Near-black, for references.
    pub const INK: RGBColor = RGBColor(40, 40, 40);
    /// Dark red, for the constraint ±k_a.
    pub const BARRIER: RGBColor = RGBColor(170, 20, 40);
    /// Grey, for secondary text.
    pub const GREY: RGBColor = RGBColor(110, 110, 110);
    /// The series colours in order.
    pub const SERIES: [RGBColor; 6] = [BLUE, VERMILION, GREEN, PURPLE, ORANGE, SKY];
}

/// How a line is stroked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stroke {
    /// Continuous.
    Solid,
    /// Long dashes (references such as x_d, α).
    Dashed,
    /// Short dashes (constraint lines).
    Dotted,
}

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mark {
    /// A polyline of the given stroke and width (logical px).
    Line {
        /// Dash pattern.
        stroke: Stroke,
        /// Width in logical pixels (PNGs are drawn at 2×).
        width: f64,
    },
    /// A filled circle at every sample, radius in logical px.
    Points {
        /// Radius in logical pixels.
        radius: f64,
    },
}

/// One data series of a panel.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend text (markup, see module docs); `None` keeps it out of the legend.
    pub label: Option<String>,
    /// (x, y) samples, x non-decreasing.
    pub points: Vec<(f64, f64)>,
    /// Colour.
    pub color: RGBColor,
    /// Line or markers.
    pub mark: Mark,
}

impl Series {
    /// A solid line of width 1.6 through `(x[k], y[k])`.
    pub fn line(label: &str, x: &[f64], y: &[f64], color: RGBColor) -> Self {
        Self {
            label: Some(label.to_owned()),
            points: x.iter().copied().zip(y.iter().copied()).collect(),
            color,
            mark: Mark::Line {
                stroke: Stroke::Solid,
                width: 1.6,
            },
        }
    }

    /// The same series, dashed (for references).
    pub fn dashed(mut self) -> Self {
        if let Mark::Line { stroke, .. } = &mut self.mark {
            *stroke = Stroke::Dashed;
        }
        self
    }

    /// Markers of radius `radius` (logical px) at `(x[k], y[k])`.
    pub fn points(label: &str, x: &[f64], y: &[f64], color: RGBColor, radius: f64) -> Self {
        Self {
            label: Some(label.to_owned()),
            points: x.iter().copied().zip(y.iter().copied()).collect(),
            color,
            mark: Mark::Points { radius },
        }
    }
}

/// Horizontal lines sharing one legend entry (e.g. the barrier ±k_a).
#[derive(Clone, Debug)]
pub struct HLines {
    /// Legend text (markup).
    pub label: Option<String>,
    /// The y values.
    pub ys: Vec<f64>,
    /// Colour.
    pub color: RGBColor,
    /// Dash pattern.
    pub stroke: Stroke,
}

impl HLines {
    /// The constraint lines `±ka`, labelled `label`, dotted dark red.
    pub fn barrier(label: &str, ka: f64) -> Self {
        Self {
            label: Some(label.to_owned()),
            ys: vec![ka, -ka],
            color: palette::BARRIER,
            stroke: Stroke::Dotted,
        }
    }
}

/// A magnified view of an x window, drawn inside the panel where it hides
/// the fewest samples.
#[derive(Clone, Debug)]
pub struct Inset {
    /// x window shown, e.g. 5–30 s.
    pub x_range: (f64, f64),
    /// Small caption above the inset (markup).
    pub title: Option<String>,
}

/// One set of axes.
#[derive(Clone, Debug, Default)]
pub struct Panel {
    /// Caption at the top left of the axes (markup), e.g. `joint 1`.
    pub subtitle: Option<String>,
    /// x-axis label with unit (markup), e.g. `t (s)`.
    pub x_label: String,
    /// y-axis label with unit (markup), e.g. `e (rad)`.
    pub y_label: String,
    /// Data.
    pub series: Vec<Series>,
    /// Horizontal reference lines.
    pub hlines: Vec<HLines>,
    /// Optional zoom inset.
    pub inset: Option<Inset>,
    /// Fixed x range; default: the data's extent.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range; default: data and lines plus 6 % padding.
    pub y_range: Option<(f64, f64)>,
}

/// A figure: a title, panels stacked vertically sharing the width, a footer.
#[derive(Clone, Debug)]
pub struct Figure {
    /// Title (markup).
    pub title: String,
    /// Panels, top to bottom.
    pub panels: Vec<Panel>,
    /// Small grey provenance line at the bottom (markup).
    pub footer: Option<String>,
    /// Second title line, smaller and grey (markup).
    pub subtitle: Option<String>,
    /// Width in logical pixels (PNG is twice this).
    pub width: u32,
    /// Height of one panel in logical pixels.
    pub panel_height: u32,
}

impl Figure {
    /// A figure of the default size: 900 logical px wide, 380 px per panel.
    pub fn new(title: impl Into<String>, panels: Vec<Panel>) -> Self {
        Self {
            title: title.into(),
            panels,
            footer: None,
            subtitle: None,
            width: 900,
            panel_height: 380,
        }
    }

    /// Sets the footer.
    pub fn footer(mut self, footer: impl Into<String>) -> Self {
        self.footer = Some(footer.into());
        self
    }

    /// Sets the subtitle (second title line).
    pub fn subtitle(mut self, subtitle: impl Into<String>) -> Self {
        self.subtitle = Some(subtitle.into());
        self
    }

    fn title_height(&self) -> u32 {
        TITLE_H
            + if self.subtitle.is_some() {
                SUBTITLE_H
            } else {
                0
            }
    }

    fn height(&self) -> u32 {
        self.title_height() + self.panels.len() as u32 * self.panel_height + FOOTER_H
    }
}

/// Title row height (logical px).
const TITLE_H: u32 = 40;
/// Extra height of a subtitle line (logical px).
const SUBTITLE_H: u32 = 20;
/// Footer row height (logical px).
const FOOTER_H: u32 = 26;
/// Scale of PNG output relative to logical pixels.
const PNG_SCALE: f64 = 2.0;

/// Renders `fig` to `<dir>/<stem>.png` and `<dir>/<stem>.svg`, atomically.
/// Returns the two paths.
pub fn render(fig: &Figure, dir: &Path, stem: &str) -> Result<Vec<PathBuf>> {
    let png = dir.join(format!("{stem}.png"));
    let svg = dir.join(format!("{stem}.svg"));
    render_png(fig, &png)?;
    render_svg(fig, &svg)?;
    Ok(vec![png, svg])
}

/// Renders `fig` as a PNG at 2× scale to `path`, atomically.
pub fn render_png(fig: &Figure, path: &Path) -> Result<()> {
    ensure_font()?;
    let size = (
        (fig.width as f64 * PNG_SCALE) as u32,
        (fig.height() as f64 * PNG_SCALE) as u32,
    );
    crate::atomic::write_with(path, |tmp| {
        let root = BitMapBackend::new(tmp, size).into_drawing_area();
        draw_figure(
            &root,
            fig,
            Sc {
                k: PNG_SCALE,
                text_w: 1.0,
            },
        )?;
        root.present().map_err(plot_err)?;
        Ok(())
    })
}

/// Renders `fig` as an SVG at 1× scale to `path`, atomically.
pub fn render_svg(fig: &Figure, path: &Path) -> Result<()> {
    ensure_font()?;
    let mut text = String::new();
    {
        let root =
            SVGBackend::with_string(&mut text, (fig.width, fig.height())).into_drawing_area();
        draw_figure(
            &root,
            fig,
            Sc {
                k: 1.0,
                text_w: SVG_TEXT_WIDTH,
            },
        )?;
        root.present().map_err(plot_err)?;
    }
    crate::atomic::write(path, text.as_bytes())
}

fn plot_err(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow!("plotting failed: {e}")
}

// ---------------------------------------------------------------- layout --

fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    s: Sc,
) -> Result<()> {
    root.fill(&WHITE).map_err(plot_err)?;
    let (w, _) = root.dim_in_pixel();
    let title_h = px(fig.title_height() as f64, s);
    let avail = w as f64 - 24.0 * s;
    let y = px(TITLE_H as f64, s) / 2 + px(2.0, s);
    let size = fitted_size(root, &fig.title, 19.0 * s, avail, s)?;
    draw_rich(
        root,
        &fig.title,
        (w as i32 / 2, y),
        size,
        &BLACK,
        HPos::Center,
        false,
        s,
    )?;
    if let Some(sub) = &fig.subtitle {
        let size = fitted_size(root, sub, 13.5 * s, avail, s)?;
        let y = px(TITLE_H as f64 + SUBTITLE_H as f64 / 2.0 - 6.0, s);
        draw_rich(
            root,
            sub,
            (w as i32 / 2, y),
            size,
            &palette::GREY,
            HPos::Center,
            false,
            s,
        )?;
    }
    let panel_h = px(fig.panel_height as f64, s);
    for (k, panel) in fig.panels.iter().enumerate() {
        let top = title_h + k as i32 * panel_h;
        let area = root.clone().shrink((0, top), (w, panel_h as u32));
        draw_panel(&area, panel, s)?;
    }
    if let Some(footer) = &fig.footer {
        let y = title_h + fig.panels.len() as i32 * panel_h + px(FOOTER_H as f64, s) / 2;
        draw_rich(
            root,
            footer,
            (px(12.0, s), y),
            11.5 * s,
            &palette::GREY,
            HPos::Left,
            false,
            s,
        )?;
    }
    Ok(())
}

/// Output scale: device pixels per logical pixel, and the ratio of the
/// rendered width of text to the width plotters' ab_glyph layout measures.
///
/// The bitmap back end draws with the same ab_glyph metrics it measures
/// (ratio 1). The SVG back end writes `font-size = size / 1.24` (an em),
/// whereas ab_glyph scales the font so that ascent − descent = size; for
/// DejaVu Sans (units per em 2048, ascent 1901, descent −483) an SVG viewer's
/// text is `(1 / 1.24) / (2048 / 2384) ≈ 0.939` times as wide as measured
/// ([`SVG_TEXT_WIDTH`]), which matters where runs of rich text are placed
/// one after another.
#[derive(Clone, Copy, Debug)]
struct Sc {
    k: f64,
    text_w: f64,
}

/// Rendered/measured text width in SVG output (see [`Sc`]).
const SVG_TEXT_WIDTH: f64 = (1.0 / 1.24) / (2048.0 / 2384.0);

impl std::ops::Mul<Sc> for f64 {
    type Output = f64;
    fn mul(self, s: Sc) -> f64 {
        self * s.k
    }
}

/// `size`, reduced so that `text` fits in `avail` device pixels.
fn fitted_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    size: f64,
    avail: f64,
    s: Sc,
) -> Result<f64> {
    let w = rich_width(area, text, size, s)? as f64;
    Ok(if w > avail { size * avail / w } else { size })
}

/// Rounds logical pixels at scale `s` to device pixels.
fn px(v: f64, s: Sc) -> i32 {
    (v * s.k).round() as i32
}

fn shape(color: &RGBColor, width: f64, s: Sc) -> ShapeStyle {
    ShapeStyle {
        color: color.to_rgba(),
        filled: false,
        stroke_width: px(width, s).max(1) as u32,
    }
}

fn font(size: f64) -> TextStyle<'static> {
    TextStyle::from((FONT, size).into_font()).color(&BLACK)
}

/// Data extent and axis scaling of one panel.
struct Axes {
    x: (f64, f64),
    y: (f64, f64),
    /// y values are multiplied by this before drawing (10^-p).
    y_factor: f64,
    /// p of the `×10^p` label suffix, if any.
    y_exponent: Option<i32>,
}

fn finite_extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

fn padded(lo: f64, hi: f64, frac: f64) -> (f64, f64) {
    if hi > lo {
        let pad = (hi - lo) * frac;
        (lo - pad, hi + pad)
    } else {
        let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        (lo - pad, hi + pad)
    }
}

fn axes_for(panel: &Panel, x_window: Option<(f64, f64)>, with_hlines: bool) -> Axes {
    let x = x_window.or(panel.x_range).unwrap_or_else(|| {
        finite_extent(
            panel
                .series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.0)),
        )
        .unwrap_or((0.0, 1.0))
    });
    let x = if x.1 > x.0 { x } else { padded(x.0, x.1, 0.0) };
    let in_x = |p: &&(f64, f64)| p.0 >= x.0 && p.0 <= x.1;
    let y = match (x_window, panel.y_range) {
        (None, Some(r)) => r,
        _ => {
            let data = panel
                .series
                .iter()
                .flat_map(|s| s.points.iter().filter(in_x).map(|p| p.1));
            let lines = panel
                .hlines
                .iter()
                .filter(|_| with_hlines)
                .flat_map(|h| h.ys.iter().copied());
            let (lo, hi) = finite_extent(data.chain(lines)).unwrap_or((-1.0, 1.0));
            padded(lo, hi, 0.06)
        }
    };
    let max_abs = y.0.abs().max(y.1.abs());
    let (y_factor, y_exponent) = if max_abs > 0.0 && !(1e-3..1e4).contains(&max_abs) {
        let p = max_abs.log10().floor() as i32;
        (10f64.powi(-p), Some(p))
    } else {
        (1.0, None)
    };
    Axes {
        x,
        y: (y.0 * y_factor, y.1 * y_factor),
        y_factor,
        y_exponent,
    }
}

/// A "nice" step (1, 2 or 5 × 10^k) at least `raw`.
fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    let n = if m <= 1.0 {
        1.0
    } else if m <= 2.0 {
        2.0
    } else if m <= 5.0 {
        5.0
    } else {
        10.0
    };
    n * p
}

/// Decimals needed to print ticks over `range` with about `n` labels.
///
/// plotters may choose a step below `span / n`, down to the next smaller
/// 1-2-5 value; the decimals follow that smaller step so that neighbouring
/// labels never print alike.
pub fn tick_decimals(range: (f64, f64), n: usize) -> usize {
    let raw = (range.1 - range.0).abs() / n.max(1) as f64;
    let up = nice_step(raw);
    // The largest 1-2-5 step ≤ raw.
    let down = if up > raw {
        nice_step(up / 2.6).min(raw)
    } else {
        up
    };
    (-(down * 1.0000001).log10().floor()).max(0.0) as usize
}

/// Formats a tick value with at most `decimals` decimals (trailing zeros
/// dropped), a true minus sign and no `-0`.
pub fn format_tick(v: f64, decimals: usize) -> String {
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        s = s.trim_end_matches('0').trim_end_matches('.').to_owned();
    }
    let is_zero = s
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.');
    if is_zero {
        "0".to_owned()
    } else {
        s.replacen('-', "\u{2212}", 1)
    }
}

/// Min/max decimation of `points` restricted to the x window to about
/// `buckets` columns; keeps the first and last sample and, per column, the
/// minimum and the maximum in their original order. Non-finite samples are
/// kept (as line breaks).
pub fn decimate(points: &[(f64, f64)], x: (f64, f64), buckets: usize) -> Vec<(f64, f64)> {
    // Include one sample beyond each end so a line reaches the axis edge.
    let start = points.partition_point(|p| p.0 < x.0).saturating_sub(1);
    let end = (points.partition_point(|p| p.0 <= x.1) + 1).min(points.len());
    let window = &points[start..end];
    if window.len() <= 4 * buckets.max(1) {
        return window.to_vec();
    }
    let width = (x.1 - x.0) / buckets as f64;
    let mut out = Vec::with_capacity(2 * buckets + 4);
    let mut k = 0;
    while k < window.len() {
        let col = ((window[k].0 - x.0) / width).floor();
        let mut j = k;
        let (mut imin, mut imax) = (k, k);
        while j < window.len() && ((window[j].0 - x.0) / width).floor() == col {
            let y = window[j].1;
            if !y.is_finite() {
                // Flush what we have, keep the break, restart after it.
                break;
            }
            if y < window[imin].1 {
                imin = j;
            }
            if y > window[imax].1 {
                imax = j;
            }
            j += 1;
        }
        if j == k {
            out.push(window[k]);
            k += 1;
            continue;
        }
        let (a, b) = if imin <= imax {
            (imin, imax)
        } else {
            (imax, imin)
        };
        out.push(window[a]);
        if b != a {
            out.push(window[b]);
        }
        k = j;
    }
    if let (Some(first), Some(last)) = (window.first(), window.last()) {
        if out.first() != Some(first) {
            out.insert(0, *first);
        }
        if out.last() != Some(last) {
            out.push(*last);
        }
    }
    out
}

/// Splits a polyline at non-finite samples and applies the y factor.
fn finite_runs(points: &[(f64, f64)], y_factor: f64) -> Vec<Vec<(f64, f64)>> {
    let mut runs = vec![];
    let mut cur = vec![];
    for &(x, y) in points {
        if x.is_finite() && y.is_finite() {
            cur.push((x, y * y_factor));
        } else if !cur.is_empty() {
            runs.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        runs.push(cur);
    }
    runs
}

type Chart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

#[allow(clippy::too_many_arguments)]
fn build_chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    axes: &Axes,
    s: Sc,
    margins: (f64, f64, f64, f64),
    label_areas: (f64, f64),
    tick_size: f64,
    n_labels: (usize, usize),
) -> Result<Chart<'a, DB>> {
    let (top, right, bottom, left) = margins;
    let mut chart = ChartBuilder::on(area)
        .margin_top(px(top, s))
        .margin_right(px(right, s))
        .margin_bottom(px(bottom, s))
        .margin_left(px(left, s))
        .x_label_area_size(px(label_areas.0, s))
        .y_label_area_size(px(label_areas.1, s))
        .build_cartesian_2d(axes.x.0..axes.x.1, axes.y.0..axes.y.1)
        .map_err(plot_err)?;
    let xd = tick_decimals(axes.x, n_labels.0);
    let yd = tick_decimals(axes.y, n_labels.1);
    let xf = move |v: &f64| format_tick(*v, xd);
    let yf = move |v: &f64| format_tick(*v, yd);
    chart
        .configure_mesh()
        .x_labels(n_labels.0)
        .y_labels(n_labels.1)
        .max_light_lines(0)
        .bold_line_style(RGBColor(225, 225, 225))
        .axis_style(shape(&BLACK, 1.0, s))
        .set_all_tick_mark_size(px(4.0, s))
        .label_style(font(tick_size * s))
        .x_label_formatter(&xf)
        .y_label_formatter(&yf)
        .draw()
        .map_err(plot_err)?;
    Ok(chart)
}

fn draw_series_into<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    series: &Series,
    axes: &Axes,
    s: Sc,
) -> Result<()> {
    let (xr, _) = chart.plotting_area().get_pixel_range();
    let buckets = (xr.end - xr.start).max(1) as usize;
    let pts = decimate(&series.points, axes.x, buckets);
    match series.mark {
        Mark::Line { stroke, width } => {
            let style = shape(&series.color, width, s);
            for run in finite_runs(&pts, axes.y_factor) {
                draw_polyline(chart, run, style, stroke, s)?;
            }
        }
        Mark::Points { radius } => {
            let style = series.color.filled();
            let r = px(radius, s).max(1);
            chart
                .draw_series(
                    finite_runs(&pts, axes.y_factor)
                        .into_iter()
                        .flatten()
                        .filter(|p| p.0 >= axes.x.0 && p.0 <= axes.x.1)
                        .map(|p| Circle::new(p, r, style)),
                )
                .map_err(plot_err)?;
        }
    }
    Ok(())
}

fn draw_polyline<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    run: Vec<(f64, f64)>,
    style: ShapeStyle,
    stroke: Stroke,
    s: Sc,
) -> Result<()> {
    match stroke {
        Stroke::Solid => {
            chart
                .draw_series(LineSeries::new(run, style))
                .map_err(plot_err)?;
        }
        Stroke::Dashed => {
            chart
                .draw_series(DashedLineSeries::new(run, px(7.0, s), px(4.0, s), style))
                .map_err(plot_err)?;
        }
        Stroke::Dotted => {
            chart
                .draw_series(DashedLineSeries::new(run, px(2.5, s), px(3.0, s), style))
                .map_err(plot_err)?;
        }
    }
    Ok(())
}

/// Legend entries of a panel: (label, colour, mark).
fn legend_entries(panel: &Panel) -> Vec<(String, RGBColor, Mark)> {
    let mut out: Vec<_> = panel
        .series
        .iter()
        .filter_map(|se| se.label.clone().map(|l| (l, se.color, se.mark)))
        .collect();
    out.extend(panel.hlines.iter().filter_map(|h| {
        h.label.clone().map(|l| {
            (
                l,
                h.color,
                Mark::Line {
                    stroke: h.stroke,
                    width: 1.4,
                },
            )
        })
    }));
    out
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    s: Sc,
) -> Result<()> {
    let mut axes = axes_for(panel, None, true);
    let inset_rect = panel.inset.as_ref().map(|_| place_inset(panel, &mut axes));
    // Space: legend row on top, tick labels + axis label below and left.
    let mut chart = build_chart(
        area,
        &axes,
        s,
        (34.0, 22.0, 8.0, 14.0),
        (46.0, 64.0),
        13.0,
        (10, 7),
    )?;
    for h in &panel.hlines {
        let style = shape(&h.color, 1.4, s);
        for &y in &h.ys {
            let y = y * axes.y_factor;
            draw_polyline(
                &mut chart,
                vec![(axes.x.0, y), (axes.x.1, y)],
                style,
                h.stroke,
                s,
            )?;
        }
    }
    for se in &panel.series {
        draw_series_into(&mut chart, se, &axes, s)?;
    }

    let base = area.get_base_pixel();
    let (pxr, pyr) = chart.plotting_area().get_pixel_range();
    let rel = |x: i32, y: i32| (x - base.0, y - base.1);
    // Axis labels.
    let (cx, _) = rel((pxr.start + pxr.end) / 2, 0);
    let (_, ay) = rel(0, pyr.end);
    draw_rich(
        area,
        &panel.x_label,
        (cx, ay + px(34.0, s)),
        15.0 * s,
        &BLACK,
        HPos::Center,
        false,
        s,
    )?;
    let y_label = match axes.y_exponent {
        Some(p) => format!("{} (×10^{{{}}})", panel.y_label, format_tick(p as f64, 0)),
        None => panel.y_label.clone(),
    };
    let (lx, _) = rel(pxr.start, 0);
    let (_, cy) = rel(0, (pyr.start + pyr.end) / 2);
    draw_rich(
        area,
        &y_label,
        (lx - px(56.0, s), cy),
        15.0 * s,
        &BLACK,
        HPos::Center,
        true,
        s,
    )?;
    // Subtitle (left) and legend (right) above the axes.
    let (_, top) = rel(0, pyr.start);
    let row_y = top - px(15.0, s);
    if let Some(sub) = &panel.subtitle {
        draw_rich(
            area,
            sub,
            (rel(pxr.start, 0).0, row_y),
            14.0 * s,
            &BLACK,
            HPos::Left,
            false,
            s,
        )?;
    }
    draw_legend(area, &legend_entries(panel), (rel(pxr.end, 0).0, row_y), s)?;

    if let (Some(inset), Some(rect)) = (&panel.inset, inset_rect) {
        let plot_rect = (rel(pxr.start, pyr.start), rel(pxr.end, pyr.end));
        draw_inset(area, panel, inset, rect, plot_rect, s)?;
    }
    Ok(())
}

/// Draws the legend as one row whose right end is at `right` (relative px).
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(String, RGBColor, Mark)],
    right: (i32, i32),
    s: Sc,
) -> Result<()> {
    let size = 13.5 * s;
    let sample = px(26.0, s);
    let gap = px(6.0, s);
    let spacing = px(18.0, s);
    let widths = entries
        .iter()
        .map(|(l, _, _)| rich_width(area, l, size, s))
        .collect::<Result<Vec<_>>>()?;
    let total: i32 = widths.iter().map(|w| sample + gap + w).sum::<i32>()
        + spacing * (entries.len() as i32 - 1).max(0);
    let mut x = right.0 - total;
    let y = right.1;
    for ((label, color, mark), w) in entries.iter().zip(widths) {
        match *mark {
            Mark::Line { stroke, width } => {
                let style = shape(color, width.max(1.6), s);
                let (dash, space) = match stroke {
                    Stroke::Solid => (sample, 0),
                    Stroke::Dashed => (px(7.0, s), px(4.0, s)),
                    Stroke::Dotted => (px(2.5, s), px(3.0, s)),
                };
                let mut a = x;
                while a < x + sample {
                    let b = (a + dash).min(x + sample);
                    area.draw(&PathElement::new(vec![(a, y), (b, y)], style))
                        .map_err(plot_err)?;
                    a = b + space.max(1);
                    if space == 0 {
                        break;
                    }
                }
            }
            Mark::Points { radius } => {
                area.draw(&Circle::new(
                    (x + sample / 2, y),
                    px(radius + 1.0, s),
                    color.filled(),
                ))
                .map_err(plot_err)?;
            }
        }
        draw_rich(
            area,
            label,
            (x + sample + gap, y),
            size,
            &BLACK,
            HPos::Left,
            false,
            s,
        )?;
        x += sample + gap + w + spacing;
    }
    Ok(())
}

/// Inset size as a fraction of the plot area (width, height) and its
/// distance from the plot's edges.
const INSET_W: f64 = 0.46;
const INSET_H: f64 = 0.46;
const INSET_PAD: f64 = 0.02;

/// Chooses where the inset goes, in plot fractions `(u0, v0)` of its
/// lower-left corner (u right, v up): the candidate position hiding the
/// fewest samples of the main plot. If every position hides some, the main
/// y range is extended upwards so that the data fill the lower half and the
/// inset sits in the empty band above them.
fn place_inset(panel: &Panel, axes: &mut Axes) -> (f64, f64) {
    let (w, h, p) = (INSET_W, INSET_H, INSET_PAD);
    let top = [
        (1.0 - p - w, 1.0 - p - h),
        (p, 1.0 - p - h),
        ((1.0 - w) / 2.0, 1.0 - p - h),
    ];
    let bottom = [(1.0 - p - w, p), (p, p), ((1.0 - w) / 2.0, p)];
    let points: Vec<(f64, f64)> = panel
        .series
        .iter()
        .flat_map(|se| decimate(&se.points, axes.x, 600))
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .map(|(x, y)| {
            let u = (x - axes.x.0) / (axes.x.1 - axes.x.0);
            let v = (y * axes.y_factor - axes.y.0) / (axes.y.1 - axes.y.0);
            (u, v)
        })
        .collect();
    let hidden = |c: &(f64, f64)| {
        points
            .iter()
            .filter(|(u, v)| *u >= c.0 && *u <= c.0 + w && *v >= c.1 && *v <= c.1 + h)
            .count()
    };
    let all: Vec<(f64, f64)> = top.iter().chain(&bottom).copied().collect();
    let best = all.iter().copied().min_by_key(hidden).unwrap_or(top[0]);
    if hidden(&best) == 0 {
        return best;
    }
    // Data may use the fraction below the inset, less a small gap.
    let room = 1.0 - p - h - 0.04;
    let (lo, hi) = axes.y;
    axes.y = (lo, lo + (hi - lo) / room);
    let v_scale = room;
    let hidden_top = |c: &(f64, f64)| {
        points
            .iter()
            .filter(|(u, v)| *u >= c.0 && *u <= c.0 + w && v * v_scale >= c.1)
            .count()
    };
    top.iter().copied().min_by_key(hidden_top).unwrap_or(top[0])
}

/// Draws the inset at plot fractions `at` (lower-left corner).
fn draw_inset<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    inset: &Inset,
    at: (f64, f64),
    plot: ((i32, i32), (i32, i32)),
    s: Sc,
) -> Result<()> {
    let ((x0, y0), (x1, y1)) = plot;
    let (pw, ph) = ((x1 - x0) as f64, (y1 - y0) as f64);
    let (w, h) = ((pw * INSET_W) as i32, (ph * INSET_H) as i32);
    let best = (x0 + (pw * at.0) as i32, y1 - (ph * at.1) as i32 - h);
    let sub = area.clone().shrink(best, (w as u32, h as u32));
    sub.fill(&WHITE).map_err(plot_err)?;
    let axes = axes_for(panel, Some(inset.x_range), false);
    let title_room = if inset.title.is_some() { 20.0 } else { 6.0 };
    let mut chart = build_chart(
        &sub,
        &axes,
        s,
        (title_room, 8.0, 2.0, 4.0),
        (22.0, 50.0),
        10.5,
        (6, 6),
    )?;
    for se in &panel.series {
        if matches!(se.mark, Mark::Line { .. }) {
            draw_series_into(&mut chart, se, &axes, s)?;
        }
    }
    sub.draw(&Rectangle::new(
        [(0, 0), (w - 1, h - 1)],
        shape(&palette::GREY, 1.0, s),
    ))
    .map_err(plot_err)?;
    if let Some(title) = &inset.title {
        let title = match axes.y_exponent {
            Some(p) => format!("{title} (×10^{{{}}})", format_tick(p as f64, 0)),
            None => title.clone(),
        };
        draw_rich(
            &sub,
            &title,
            (w / 2, px(11.0, s)),
            11.5 * s,
            &BLACK,
            HPos::Center,
            false,
            s,
        )?;
    }
    Ok(())
}

// ------------------------------------------------------------- rich text --

/// Vertical placement of a text run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// On the baseline.
    Base,
    /// Subscript.
    Sub,
    /// Superscript.
    Sup,
}

/// Escapes `text` so that [`parse_rich`] renders it literally (for names
/// taken from user files, such as URDF joint names with underscores).
pub fn escape_rich(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if matches!(c, '\\' | '_' | '^') {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

/// Splits label markup into runs: `a_{bc}` / `a_b` subscripts, `a^{bc}` /
/// `a^b` superscripts, everything else literal.
pub fn parse_rich(text: &str) -> Vec<(String, Level)> {
    let mut out: Vec<(String, Level)> = vec![];
    let mut push = |s: String, l: Level| {
        if s.is_empty() {
            return;
        }
        match out.last_mut() {
            Some((prev, pl)) if *pl == l => prev.push_str(&s),
            _ => out.push((s, l)),
        }
    };
    let mut chars = text.chars().peekable();
    let mut base = String::new();
    while let Some(c) = chars.next() {
        let level = match c {
            '\\' => {
                // `\_`, `\^`, `\\`: the character itself.
                base.extend(chars.next());
                continue;
            }
            '_' => Level::Sub,
            '^' => Level::Sup,
            _ => {
                base.push(c);
                continue;
            }
        };
        let mut run = String::new();
        if chars.peek() == Some(&'{') {
            chars.next();
            for d in chars.by_ref() {
                if d == '}' {
                    break;
                }
                run.push(d);
            }
        } else if let Some(d) = chars.next() {
            run.push(d);
        }
        push(std::mem::take(&mut base), Level::Base);
        push(run, level);
    }
    push(base, Level::Base);
    out
}

fn level_metrics(level: Level, size: f64) -> (f64, f64) {
    match level {
        Level::Base => (size, 0.0),
        Level::Sub => (size * 0.72, size * 0.26),
        Level::Sup => (size * 0.72, -size * 0.36),
    }
}

fn rich_width<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    size: f64,
    s: Sc,
) -> Result<i32> {
    let mut w = 0.0;
    for (run, level) in parse_rich(text) {
        w += run_width(area, &run, level_metrics(level, size).0, s)?;
    }
    Ok(w.round() as i32)
}

/// Rendered width of one run of plain text (device px).
fn run_width<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    run: &str,
    size: f64,
    s: Sc,
) -> Result<f64> {
    if run.is_empty() {
        return Ok(0.0);
    }
    let (w, _) = area
        .estimate_text_size(run, &font(size))
        .map_err(plot_err)?;
    Ok(w as f64 * s.text_w)
}

/// Draws markup `text` at `pos` (relative to `area`): `pos` is the left end,
/// centre or right end of the text's middle line; `vertical` turns the text
/// to read bottom to top (y-axis labels), `pos.0` then being its middle line.
#[allow(clippy::too_many_arguments)]
fn draw_rich<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    pos: (i32, i32),
    size: f64,
    color: &RGBColor,
    anchor: HPos,
    vertical: bool,
    s: Sc,
) -> Result<()> {
    let total = rich_width(area, text, size, s)? as f64;
    let mut advance = match anchor {
        HPos::Left => 0.0,
        HPos::Center => -total / 2.0,
        HPos::Right => -total,
    };
    for (run, level) in parse_rich(text) {
        let (sz, shift) = level_metrics(level, size);
        // SVG strips leading white space of a <text>: advance over it here
        // and draw the rest, so both back ends place every run alike.
        let trimmed = run.trim_start();
        advance += run_width(area, &run[..run.len() - trimmed.len()], sz, s)?;
        if trimmed.is_empty() {
            continue;
        }
        let mut style = font(sz)
            .color(color)
            .pos(Pos::new(HPos::Left, VPos::Center));
        let at = if vertical {
            style = style.transform(FontTransform::Rotate270);
            (pos.0 + shift.round() as i32, pos.1 - advance.round() as i32)
        } else {
            (pos.0 + advance.round() as i32, pos.1 + shift.round() as i32)
        };
        area.draw_text(trimmed, &style, at).map_err(plot_err)?;
        advance += run_width(area, trimmed, sz, s)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #[test]
    fn escaped_names_render_literally() {
        let runs = parse_rich(&escape_rich("panda_joint4 a^b \\ c"));
        assert_eq!(
            runs,
            vec![("panda_joint4 a^b \\ c".to_owned(), Level::Base)]
        );
    }

    use super::*;

    fn demo_figure() -> Figure {
        let t: Vec<f64> = (0..=30_000).map(|k| k as f64 * 1e-3).collect();
        let xd: Vec<f64> = t.iter().map(|t| (0.5 * t).sin()).collect();
        let x1: Vec<f64> = t
            .iter()
            .map(|t| (0.5 * t).sin() + 0.3 * (-3.0 * t).exp())
            .collect();
        let e: Vec<f64> = x1.iter().zip(&xd).map(|(a, b)| a - b).collect();
        let e2: Vec<f64> = t
            .iter()
            .map(|t| 0.2 * (-2.0 * t).exp() - 0.004 * (3.0 * t).sin())
            .collect();
        let a = Panel {
            subtitle: Some("joint 1".into()),
            x_label: "t (s)".into(),
            y_label: "x_{11} (rad)".into(),
            series: vec![
                Series::line("x_{11}", &t, &x1, palette::BLUE),
                Series::line("x_{d1}", &t, &xd, palette::INK).dashed(),
            ],
            hlines: vec![HLines::barrier("±k_{a1}", 1.1)],
            ..Panel::default()
        };
        let c = Panel {
            x_label: "t (s)".into(),
            y_label: "e (rad)".into(),
            series: vec![
                Series::line("e_1", &t, &e, palette::BLUE),
                Series::line("e_2", &t, &e2, palette::VERMILION),
            ],
            inset: Some(Inset {
                x_range: (5.0, 30.0),
                title: Some("5–30 s".into()),
            }),
            ..Panel::default()
        };
        let idx: Vec<f64> = (1..=256).map(f64::from).collect();
        let tiny: Vec<f64> = idx.iter().map(|k| (k * 0.7).sin() * 3e-16).collect();
        let f = Panel {
            x_label: "weight index".into(),
            y_label: "ΔW_γ".into(),
            series: vec![Series::points("ΔW_1", &idx, &tiny, palette::BLUE, 1.8)],
            ..Panel::default()
        };
        Figure::new("Fig. 4(a) — DCRBF: x_1 and x_d", vec![a, c, f]).footer("test · seed 1")
    }

    #[test]
    fn renders_png_and_svg() {
        // A directory of this test's own: the entry count below sees only it.
        let tmp = tempfile::Builder::new()
            .prefix("xtask-plot-")
            .tempdir()
            .unwrap();
        let dir = tmp.path();
        let paths = render(&demo_figure(), dir, "demo").unwrap();
        if let Some(keep) = std::env::var_os("XTASK_KEEP_PLOTS") {
            // Lets a developer look at the demo figure.
            render(&demo_figure(), Path::new(&keep), "demo").unwrap();
        }
        for p in &paths {
            let bytes = std::fs::read(p).unwrap();
            assert!(
                bytes.len() > 1000,
                "{} is {} bytes",
                p.display(),
                bytes.len()
            );
        }
        assert_eq!(&std::fs::read(&paths[0]).unwrap()[1..4], b"PNG");
        let svg = std::fs::read_to_string(&paths[1]).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("DejaVu Sans"));
        // Markup is rendered as separate runs, never as literal braces.
        assert!(!svg.contains("_{"), "markup leaked into the SVG");
        // Only the two destinations remain (temporaries were renamed).
        assert_eq!(std::fs::read_dir(dir).unwrap().count(), 2);
        tmp.close().unwrap();
    }

    #[test]
    fn markup_parses_into_runs() {
        assert_eq!(
            parse_rich("x_{d1} (rad)"),
            vec![
                ("x".into(), Level::Base),
                ("d1".into(), Level::Sub),
                (" (rad)".into(), Level::Base)
            ]
        );
        assert_eq!(
            parse_rich("k_a"),
            vec![("k".into(), Level::Base), ("a".into(), Level::Sub)]
        );
        assert_eq!(parse_rich("10^{−3}")[1], ("−3".into(), Level::Sup));
        assert_eq!(parse_rich("no\\_nn"), vec![("no_nn".into(), Level::Base)]);
    }

    #[test]
    fn decimation_keeps_extremes_and_ends() {
        let pts: Vec<(f64, f64)> = (0..100_000)
            .map(|k| (k as f64, if k == 54_321 { 9.0 } else { (k as f64).sin() }))
            .collect();
        let d = decimate(&pts, (0.0, 99_999.0), 500);
        assert!(d.len() <= 2 * 500 + 4);
        assert_eq!(d.first(), pts.first());
        assert_eq!(d.last(), pts.last());
        assert!(d.contains(&(54_321.0, 9.0)), "the spike survives");
        assert!(d.windows(2).all(|w| w[0].0 <= w[1].0), "order kept");
    }

    #[test]
    fn tick_formatting() {
        assert_eq!(format_tick(-0.0001, 2), "0");
        assert_eq!(format_tick(2.0, 1), "2");
        assert_eq!(format_tick(0.25, 3), "0.25");
        assert_eq!(format_tick(-1.5, 1), "\u{2212}1.5");
        assert_eq!(tick_decimals((0.0, 30.0), 10), 0);
        assert_eq!(tick_decimals((-0.05, 0.05), 5), 2);
        // span 3.8 over 7 labels: plotters may step by 0.5, so one decimal.
        assert_eq!(tick_decimals((-1.5, 2.3), 7), 1);
        assert_eq!(tick_decimals((0.0, 257.0), 10), 0);
    }

    #[test]
    fn tiny_axes_get_a_power_of_ten() {
        let p = Panel {
            series: vec![Series::line(
                "a",
                &[0.0, 1.0],
                &[-2e-16, 3e-16],
                palette::BLUE,
            )],
            ..Panel::default()
        };
        let a = axes_for(&p, None, true);
        assert_eq!(a.y_exponent, Some(-16));
        assert!(a.y.1 > 3.0 && a.y.1 < 4.0);
    }
}
