//! The comparison study's figures: interval bars at categorical positions,
//! Pareto fronts on log–log axes, and small multiples of either sharing one
//! legend, with runs that stopped or were unstable drawn as such.
//!
//! * **One style per controller.** A series' `colour` index picks a colour of
//!   [`palette::DISTINCT`] (14 distinct
//!   colours) and a marker shape (circle, triangle, square, diamond), as in
//!   [`crate::log_axis`]: pass the same index for the same controller in
//!   every panel and every figure.
//! * **Interval bars** ([`IntervalPanel`]): per category (a condition, an
//!   arm) and per series, a marker at the estimate and a whisker from `lo`
//!   to `hi` (e.g. a bootstrap 95 % interval), the series dodged side by side
//!   within the category. Nothing joins one category to the next; light
//!   separators mark the category boundaries. Vertical (categories along x)
//!   or horizontal (categories down y, for long names); the value axis may
//!   be logarithmic.
//! * **Pareto fronts** ([`FrontPanel`]): per series, the sweep's points
//!   (dominated ones faded) and the non-dominated ones joined by the
//!   attainment staircase (horizontal, then vertical), both axes optionally
//!   logarithmic, both minimised.
//! * **Stopped and unstable runs** ([`Status`]): a stopped run is drawn as a
//!   hollow marker of its series' shape, without a whisker; an unstable one
//!   as a cross in the series colour. A run whose value is not finite sits
//!   on the low end of the value axis of its category (interval bars) or is
//!   counted in the panel's caption (fronts: "2 unstable not drawn"). The
//!   shared legend has a "stopped" and an "unstable" entry whenever such a
//!   run is drawn.
//! * **Small multiples** ([`Grid`]): panels in a grid of `columns`, one title,
//!   one legend strip to the right listing every series once.
//!
//! Empty series, NaN values and single points draw without error. Files are
//! written atomically ([`crate::atomic`]): `<stem>.png` and `<stem>.svg`.

use std::path::Path;

use anyhow::{Context as _, anyhow};
use plotters::coord::Shift;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::figure::{FONT, ensure_font, palette};
use crate::log_axis::{Shape, marker_at, marker_path, shape};

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Status {
    /// Ran to the end: drawn with a filled marker (and its interval).
    #[default]
    Completed,
    /// Stopped early (e.g. at the barrier): a hollow marker, no interval.
    Stopped,
    /// Diverged or judged unstable: a cross.
    Unstable,
}

/// One estimate with its interval, in category `category` of an
/// [`IntervalPanel`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Index into [`IntervalPanel::categories`].
    pub category: usize,
    /// The point estimate (units of the value axis).
    pub estimate: f64,
    /// Lower end of the interval; NaN: no whisker.
    pub lo: f64,
    /// Upper end of the interval; NaN: no whisker.
    pub hi: f64,
    /// How the run(s) ended.
    pub status: Status,
}

impl Interval {
    /// A completed estimate with interval `[lo, hi]`.
    pub fn new(category: usize, estimate: f64, lo: f64, hi: f64) -> Self {
        Self {
            category,
            estimate,
            lo,
            hi,
            status: Status::Completed,
        }
    }

    /// The same value with status `status`.
    pub fn with_status(mut self, status: Status) -> Self {
        self.status = status;
        self
    }
}

/// One series (a controller) of an [`IntervalPanel`].
#[derive(Debug, Clone, PartialEq)]
pub struct IntervalSeries {
    /// Legend label (plain text).
    pub label: String,
    /// Colour and marker index (see the module docs).
    pub colour: usize,
    /// At most one value per category (a second one in the same category is
    /// drawn at the same position).
    pub values: Vec<Interval>,
}

/// Which way the categories run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Orientation {
    /// Categories along x, values up y, vertical whiskers.
    #[default]
    Vertical,
    /// Categories down y (first on top), values along x, horizontal whiskers.
    Horizontal,
}

/// A panel of interval bars at categorical positions.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct IntervalPanel {
    /// Caption.
    pub title: String,
    /// The category names, in axis order.
    pub categories: Vec<String>,
    /// The value axis' label with unit, e.g. "RMS e (rad)".
    pub value_label: String,
    /// Logarithmic value axis (values ≤ 0 are then not drawn).
    pub log_value: bool,
    /// Which way the categories run.
    pub orientation: Orientation,
    /// The series, dodged in this order within each category.
    pub series: Vec<IntervalSeries>,
    /// Reference lines across the whole value axis, `(value, label)`, drawn
    /// dashed grey (e.g. 0 for a difference, 1 for margin / k_a).
    pub reference_lines: Vec<(f64, String)>,
}

/// One point of a front sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrontPoint {
    /// The error coordinate (x).
    pub x: f64,
    /// The effort coordinate (y).
    pub y: f64,
    /// How the run ended; only completed points can be on the front.
    pub status: Status,
}

impl FrontPoint {
    /// A completed point.
    pub fn new(x: f64, y: f64) -> Self {
        Self {
            x,
            y,
            status: Status::Completed,
        }
    }
}

/// One series (a controller's gain sweep) of a [`FrontPanel`].
#[derive(Debug, Clone, PartialEq)]
pub struct FrontSeries {
    /// Legend label.
    pub label: String,
    /// Colour and marker index.
    pub colour: usize,
    /// The sweep's points, any order.
    pub points: Vec<FrontPoint>,
}

/// A panel of error–effort Pareto fronts, both coordinates minimised.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FrontPanel {
    /// Caption.
    pub title: String,
    /// x-axis label with unit (the error).
    pub x_label: String,
    /// y-axis label with unit (the effort).
    pub y_label: String,
    /// Logarithmic x.
    pub log_x: bool,
    /// Logarithmic y.
    pub log_y: bool,
    /// The series.
    pub series: Vec<FrontSeries>,
}

/// One panel of a [`Grid`].
#[derive(Debug, Clone, PartialEq)]
pub enum StudyPanel {
    /// Interval bars.
    Intervals(IntervalPanel),
    /// Pareto fronts.
    Fronts(FrontPanel),
}

/// Small multiples: panels in rows of `columns`, one title, one legend.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Figure title.
    pub title: String,
    /// Panels per row (≥ 1; 0 is taken as 1).
    pub columns: usize,
    /// The panels, row by row.
    pub panels: Vec<StudyPanel>,
    /// Size of one panel in px (SVG; the PNG is drawn at the same size).
    pub panel_size: (u32, u32),
    /// Grey provenance line at the bottom.
    pub footer: Option<String>,
}

impl Grid {
    /// A grid with panels of 520 × 400 px and no footer.
    pub fn new(title: impl Into<String>, columns: usize, panels: Vec<StudyPanel>) -> Self {
        Self {
            title: title.into(),
            columns,
            panels,
            panel_size: (520, 400),
            footer: None,
        }
    }
}

/// Width (px) of the shared legend strip.
pub const LEGEND_PX: u32 = 220;
const TITLE_PX: u32 = 40;
const FOOTER_PX: u32 = 24;

impl Grid {
    fn layout(&self) -> (usize, usize) {
        let cols = self.columns.max(1);
        let rows = self.panels.len().div_ceil(cols).max(1);
        (cols.min(self.panels.len().max(1)), rows)
    }

    /// The figure's size in px.
    pub fn size(&self) -> (u32, u32) {
        let (cols, rows) = self.layout();
        (
            cols as u32 * self.panel_size.0 + LEGEND_PX,
            TITLE_PX
                + rows as u32 * self.panel_size.1
                + if self.footer.is_some() { FOOTER_PX } else { 0 },
        )
    }
}

/// Writes `grid` to `<dir>/<stem>.png` and `<dir>/<stem>.svg`, atomically
/// (creating `dir`).
pub fn write_grid(dir: &Path, stem: &str, grid: &Grid) -> anyhow::Result<()> {
    ensure_font()?;
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let size = grid.size();
    crate::atomic::write_with(&dir.join(format!("{stem}.png")), |tmp| {
        let root = BitMapBackend::new(tmp, size).into_drawing_area();
        draw_grid(&root, grid)?;
        root.present().map_err(|e| anyhow!("{e}"))
    })?;
    crate::atomic::write(
        &dir.join(format!("{stem}.svg")),
        svg_string(grid)?.as_bytes(),
    )
}

/// `grid` as SVG text (what [`write_grid`] writes to `<stem>.svg`).
pub fn svg_string(grid: &Grid) -> anyhow::Result<String> {
    ensure_font()?;
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, grid.size()).into_drawing_area();
        draw_grid(&root, grid)?;
        root.present().map_err(|e| anyhow!("{e}"))?;
    }
    Ok(text)
}

fn colour(i: usize) -> RGBColor {
    let p = palette::DISTINCT;
    p[i % p.len()]
}

fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("plotting failed: {e}")
}

/// A legend row: a series (label, colour index) or a status.
#[derive(Debug, Clone, PartialEq)]
enum Entry {
    Series(String, usize),
    Stopped,
    Unstable,
}

/// The shared legend: every labelled series once (first appearance order),
/// then "stopped" and "unstable" if any such run is drawn.
fn legend_entries(grid: &Grid) -> Vec<Entry> {
    let mut out: Vec<Entry> = Vec::new();
    let (mut stopped, mut unstable) = (false, false);
    let mut note = |label: &str, c: usize, statuses: &mut dyn Iterator<Item = Status>| {
        let e = Entry::Series(label.to_owned(), c);
        if !label.is_empty() && !out.contains(&e) {
            out.push(e);
        }
        for s in statuses {
            stopped |= s == Status::Stopped;
            unstable |= s == Status::Unstable;
        }
    };
    for p in &grid.panels {
        match p {
            StudyPanel::Intervals(p) => {
                for s in &p.series {
                    note(&s.label, s.colour, &mut s.values.iter().map(|v| v.status));
                }
            }
            StudyPanel::Fronts(p) => {
                for s in &p.series {
                    note(&s.label, s.colour, &mut s.points.iter().map(|v| v.status));
                }
            }
        }
    }
    if stopped {
        out.push(Entry::Stopped);
    }
    if unstable {
        out.push(Entry::Unstable);
    }
    out
}

/// The two strokes of a cross of half-size `r` at pixel offset 0.
fn cross(r: i32) -> [Vec<(i32, i32)>; 2] {
    [vec![(-r, -r), (r, r)], vec![(-r, r), (r, -r)]]
}

fn draw_grid<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, grid: &Grid) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let (w, h) = grid.size();
    let title_font = (FONT, 20).into_font().color(&BLACK);
    root.draw(&Text::new(
        grid.title.clone(),
        ((w - LEGEND_PX) as i32 / 2, (TITLE_PX / 2) as i32),
        title_font.pos(Pos::new(HPos::Center, VPos::Center)),
    ))
    .map_err(err)?;
    let (cols, _) = grid.layout();
    let (pw, ph) = grid.panel_size;
    for (k, panel) in grid.panels.iter().enumerate() {
        let (r, c) = (k / cols, k % cols);
        let area = root
            .clone()
            .shrink((c as u32 * pw, TITLE_PX + r as u32 * ph), (pw, ph));
        match panel {
            StudyPanel::Intervals(p) => draw_intervals(&area, p)?,
            StudyPanel::Fronts(p) => draw_fronts(&area, p)?,
        }
    }
    let legend = root
        .clone()
        .shrink((cols as u32 * pw, TITLE_PX), (LEGEND_PX, h - TITLE_PX));
    draw_legend(&legend, &legend_entries(grid))?;
    if let Some(footer) = &grid.footer {
        let font = (FONT, 11).into_font().color(&palette::GREY);
        root.draw(&Text::new(
            footer.clone(),
            (10, (h - FOOTER_PX / 2) as i32),
            font.pos(Pos::new(HPos::Left, VPos::Center)),
        ))
        .map_err(err)?;
    }
    Ok(())
}

fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let font = (FONT, 12).into_font().color(&BLACK);
    let row = 19;
    let mut y = 30;
    let grey = palette::GREY;
    for e in entries {
        let (label, at) = (
            match e {
                Entry::Series(l, _) => l.clone(),
                Entry::Stopped => "stopped".to_owned(),
                Entry::Unstable => "unstable".to_owned(),
            },
            (18, y),
        );
        match e {
            Entry::Series(_, c) => {
                let kind = shape(*c);
                area.draw(&Polygon::new(marker_at(kind, 5, at), colour(*c).filled()))
                    .map_err(err)?;
            }
            Entry::Stopped => {
                area.draw(&PathElement::new(
                    marker_at(Shape::Circle, 5, at),
                    grey.stroke_width(2),
                ))
                .map_err(err)?;
            }
            Entry::Unstable => {
                for stroke in cross(5) {
                    area.draw(&PathElement::new(
                        stroke
                            .into_iter()
                            .map(|(dx, dy)| (at.0 + dx, at.1 + dy))
                            .collect::<Vec<_>>(),
                        grey.stroke_width(2),
                    ))
                    .map_err(err)?;
                }
            }
        }
        area.draw(&Text::new(
            label,
            (32, y),
            font.clone().pos(Pos::new(HPos::Left, VPos::Center)),
        ))
        .map_err(err)?;
        y += row;
    }
    Ok(())
}

// ------------------------------------------------------------ intervals --

/// The finite values of an interval panel (estimates and interval ends, and
/// the reference lines) that its value axis must show.
fn interval_values(p: &IntervalPanel) -> impl Iterator<Item = f64> + '_ {
    let ok = move |v: &f64| v.is_finite() && (!p.log_value || *v > 0.0);
    p.series
        .iter()
        .flat_map(|s| s.values.iter())
        .flat_map(|v| [v.estimate, v.lo, v.hi])
        .chain(p.reference_lines.iter().map(|r| r.0))
        .filter(ok)
}

/// A padded axis range of `values`: ×/÷ 1.6 on a log axis, 8 % of the span
/// on a linear one; a default when there are none.
fn value_range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !lo.is_finite() {
        return if log { (1.0, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        (lo / 1.6, hi * 1.6)
    } else {
        let span = (hi - lo).max(hi.abs().max(lo.abs()) * 1e-3).max(1e-12);
        (lo - 0.08 * span, hi + 0.08 * span)
    }
}

fn draw_intervals<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &IntervalPanel,
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let n = p.categories.len().max(1) as f64;
    let c = (-0.5, n - 0.5);
    let v = value_range(interval_values(p), p.log_value);
    let longest = p
        .categories
        .iter()
        .map(|s| s.chars().count())
        .max()
        .unwrap_or(0) as u32;
    let mut b = ChartBuilder::on(area);
    b.caption(&p.title, (FONT, 16)).margin(10);
    match p.orientation {
        Orientation::Vertical => {
            b.x_label_area_size(40).y_label_area_size(72);
        }
        Orientation::Horizontal => {
            b.x_label_area_size(44)
                .y_label_area_size((longest * 7 + 16).clamp(50, 230));
        }
    }
    match (p.orientation, p.log_value) {
        (Orientation::Vertical, false) => {
            let mut ch = b.build_cartesian_2d(c.0..c.1, v.0..v.1).map_err(err)?;
            intervals_body(area, &mut ch, p, v)
        }
        (Orientation::Vertical, true) => {
            let mut ch = b
                .build_cartesian_2d(c.0..c.1, (v.0..v.1).log_scale())
                .map_err(err)?;
            intervals_body(area, &mut ch, p, v)
        }
        (Orientation::Horizontal, false) => {
            let mut ch = b.build_cartesian_2d(v.0..v.1, c.0..c.1).map_err(err)?;
            intervals_body(area, &mut ch, p, v)
        }
        (Orientation::Horizontal, true) => {
            let mut ch = b
                .build_cartesian_2d((v.0..v.1).log_scale(), c.0..c.1)
                .map_err(err)?;
            intervals_body(area, &mut ch, p, v)
        }
    }
}

/// The width of a category taken by its dodged series.
const DODGE: f64 = 0.72;

fn intervals_body<DB, X, Y>(
    area: &DrawingArea<DB, Shift>,
    chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    p: &IntervalPanel,
    v: (f64, f64),
) -> anyhow::Result<()>
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let vertical = p.orientation == Orientation::Vertical;
    let ncat = p.categories.len();
    // (category position, value) → chart coordinates; category k sits at k
    // (vertical) or at ncat − 1 − k (horizontal: first on top).
    let at = |cat: f64, val: f64| -> (f64, f64) {
        if vertical {
            (cat, val)
        } else {
            (val, ncat as f64 - 1.0 - cat)
        }
    };
    let fmt = |x: &f64| crate::axes::format_tick(*x, crate::axes::tick_decimals((v.0, v.1), 6));
    let log_fmt = |x: &f64| format!("{x:.0e}");
    {
        let mut mesh = chart.configure_mesh();
        mesh.label_style((FONT, 12))
            .bold_line_style(RGBColor(228, 228, 228))
            .max_light_lines(0);
        if vertical {
            mesh.disable_x_mesh()
                .x_labels(0)
                .y_desc(&p.value_label)
                .y_labels(7);
            if p.log_value {
                mesh.y_label_formatter(&log_fmt);
            } else {
                mesh.y_label_formatter(&fmt);
            }
        } else {
            mesh.disable_y_mesh()
                .y_labels(0)
                .x_desc(&p.value_label)
                .x_labels(7);
            if p.log_value {
                mesh.x_label_formatter(&log_fmt);
            } else {
                mesh.x_label_formatter(&fmt);
            }
        }
        mesh.draw().map_err(err)?;
    }
    let ok = |x: f64| x.is_finite() && (!p.log_value || x > 0.0);
    let sep = RGBColor(200, 200, 200);
    // Category separators (not data): light dashed lines between categories.
    for k in 1..ncat {
        let pos = k as f64 - 0.5;
        let a = at(pos, v.0);
        let b = at(pos, v.1);
        // In horizontal mode the separator between k−1 and k sits at
        // ncat − 1 − (k − 0.5).
        chart
            .draw_series(DashedLineSeries::new(vec![a, b], 3, 4, sep.stroke_width(1)))
            .map_err(err)?;
    }
    for (y, _) in p.reference_lines.iter().filter(|r| ok(r.0)) {
        chart
            .draw_series(DashedLineSeries::new(
                vec![at(-0.5, *y), at(ncat as f64 - 0.5, *y)],
                6,
                4,
                palette::GREY.stroke_width(1),
            ))
            .map_err(err)?;
    }
    let m = p.series.len().max(1) as f64;
    let low_end = if p.log_value {
        v.0 * 1.15
    } else {
        v.0 + 0.03 * (v.1 - v.0)
    };
    for (k, s) in p.series.iter().enumerate() {
        let c = colour(s.colour);
        let kind = shape(s.colour);
        let offset = (k as f64 - (m - 1.0) / 2.0) * DODGE / m;
        for val in s.values.iter().filter(|v| v.category < ncat) {
            let pos = val.category as f64 + offset;
            match val.status {
                Status::Completed => {
                    if ok(val.lo) && ok(val.hi) {
                        chart
                            .draw_series(std::iter::once(PathElement::new(
                                vec![at(pos, val.lo), at(pos, val.hi)],
                                c.stroke_width(2),
                            )))
                            .map_err(err)?;
                    }
                    if ok(val.estimate) {
                        chart
                            .draw_series(std::iter::once(
                                EmptyElement::at(at(pos, val.estimate))
                                    + Polygon::new(marker_path(kind, 4), c.filled()),
                            ))
                            .map_err(err)?;
                    }
                }
                Status::Stopped => {
                    let y = if ok(val.estimate) {
                        val.estimate
                    } else {
                        low_end
                    };
                    chart
                        .draw_series(std::iter::once(
                            EmptyElement::at(at(pos, y))
                                + PathElement::new(marker_path(kind, 5), c.stroke_width(2)),
                        ))
                        .map_err(err)?;
                }
                Status::Unstable => {
                    let y = if ok(val.estimate) {
                        val.estimate
                    } else {
                        low_end
                    };
                    let [a, b] = cross(5);
                    chart
                        .draw_series(std::iter::once(
                            EmptyElement::at(at(pos, y))
                                + PathElement::new(a, c.stroke_width(2))
                                + PathElement::new(b, c.stroke_width(2)),
                        ))
                        .map_err(err)?;
                }
            }
        }
    }
    // Category names beside the category axis.
    let base = area.get_base_pixel();
    let font = (FONT, 12).into_font().color(&BLACK);
    for (k, name) in p.categories.iter().enumerate() {
        let (x, y) = chart.backend_coord(&at(k as f64, v.0));
        let (x, y) = (x - base.0, y - base.1);
        let (pos, anchor) = if vertical {
            ((x, y + 8), Pos::new(HPos::Center, VPos::Top))
        } else {
            ((x - 8, y), Pos::new(HPos::Right, VPos::Center))
        };
        area.draw(&Text::new(name.clone(), pos, font.clone().pos(anchor)))
            .map_err(err)?;
    }
    Ok(())
}

// ---------------------------------------------------------------- fronts --

/// The indices of the non-dominated completed finite points (both
/// coordinates minimised), by increasing x.
fn front_indices(points: &[FrontPoint], ok: impl Fn(&FrontPoint) -> bool) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..points.len())
        .filter(|&i| points[i].status == Status::Completed && ok(&points[i]))
        .collect();
    idx.sort_by(|&a, &b| {
        points[a]
            .x
            .total_cmp(&points[b].x)
            .then(points[a].y.total_cmp(&points[b].y))
    });
    let mut best = f64::INFINITY;
    idx.into_iter()
        .filter(|&i| {
            let keep = points[i].y < best;
            if keep {
                best = points[i].y;
            }
            keep
        })
        .collect()
}

fn draw_fronts<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &FrontPanel,
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let okx = |x: f64| x.is_finite() && (!p.log_x || x > 0.0);
    let oky = |y: f64| y.is_finite() && (!p.log_y || y > 0.0);
    let pts = || p.series.iter().flat_map(|s| s.points.iter());
    let drawable = |q: &&FrontPoint| okx(q.x) && oky(q.y);
    let xr = value_range(pts().filter(drawable).map(|q| q.x), p.log_x);
    let yr = value_range(pts().filter(drawable).map(|q| q.y), p.log_y);
    let hidden = pts().filter(|q| !drawable(q)).count();
    let title = if hidden > 0 {
        format!(
            "{} ({hidden} run{} not drawn: unplaceable value)",
            p.title,
            if hidden == 1 { "" } else { "s" }
        )
    } else {
        p.title.clone()
    };
    let mut b = ChartBuilder::on(area);
    b.caption(&title, (FONT, 16))
        .margin(10)
        .x_label_area_size(44)
        .y_label_area_size(72);
    match (p.log_x, p.log_y) {
        (false, false) => {
            let mut ch = b.build_cartesian_2d(xr.0..xr.1, yr.0..yr.1).map_err(err)?;
            fronts_body(&mut ch, p, xr, yr)
        }
        (true, false) => {
            let mut ch = b
                .build_cartesian_2d((xr.0..xr.1).log_scale(), yr.0..yr.1)
                .map_err(err)?;
            fronts_body(&mut ch, p, xr, yr)
        }
        (false, true) => {
            let mut ch = b
                .build_cartesian_2d(xr.0..xr.1, (yr.0..yr.1).log_scale())
                .map_err(err)?;
            fronts_body(&mut ch, p, xr, yr)
        }
        (true, true) => {
            let mut ch = b
                .build_cartesian_2d((xr.0..xr.1).log_scale(), (yr.0..yr.1).log_scale())
                .map_err(err)?;
            fronts_body(&mut ch, p, xr, yr)
        }
    }
}

fn fronts_body<DB, X, Y>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    p: &FrontPanel,
    xr: (f64, f64),
    yr: (f64, f64),
) -> anyhow::Result<()>
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let okx = |x: f64| x.is_finite() && (!p.log_x || x > 0.0);
    let oky = |y: f64| y.is_finite() && (!p.log_y || y > 0.0);
    let xf = |x: &f64| crate::axes::format_tick(*x, crate::axes::tick_decimals(xr, 6));
    let yf = |y: &f64| crate::axes::format_tick(*y, crate::axes::tick_decimals(yr, 6));
    let lf = |v: &f64| format!("{v:.0e}");
    {
        let mut mesh = chart.configure_mesh();
        mesh.label_style((FONT, 12))
            .bold_line_style(RGBColor(228, 228, 228))
            .max_light_lines(0)
            .x_desc(&p.x_label)
            .y_desc(&p.y_label)
            .x_labels(7)
            .y_labels(7);
        if p.log_x {
            mesh.x_label_formatter(&lf);
        } else {
            mesh.x_label_formatter(&xf);
        }
        if p.log_y {
            mesh.y_label_formatter(&lf);
        } else {
            mesh.y_label_formatter(&yf);
        }
        mesh.draw().map_err(err)?;
    }
    for s in &p.series {
        let c = colour(s.colour);
        let kind = shape(s.colour);
        let front = front_indices(&s.points, |q| okx(q.x) && oky(q.y));
        // The attainment staircase through the front: right, then down.
        if front.len() > 1 {
            let mut stairs = Vec::with_capacity(2 * front.len());
            for (k, &i) in front.iter().enumerate() {
                let q = s.points[i];
                if k > 0 {
                    let prev = s.points[front[k - 1]];
                    stairs.push((q.x, prev.y));
                }
                stairs.push((q.x, q.y));
            }
            chart
                .draw_series(std::iter::once(PathElement::new(stairs, c.stroke_width(2))))
                .map_err(err)?;
        }
        for (i, q) in s.points.iter().enumerate() {
            if !(okx(q.x) && oky(q.y)) {
                continue;
            }
            let pt = (q.x, q.y);
            match q.status {
                Status::Completed => {
                    let fill = if front.contains(&i) {
                        c.filled()
                    } else {
                        c.mix(0.35).filled()
                    };
                    chart
                        .draw_series(std::iter::once(
                            EmptyElement::at(pt) + Polygon::new(marker_path(kind, 4), fill),
                        ))
                        .map_err(err)?;
                }
                Status::Stopped => {
                    chart
                        .draw_series(std::iter::once(
                            EmptyElement::at(pt)
                                + PathElement::new(marker_path(kind, 5), c.stroke_width(2)),
                        ))
                        .map_err(err)?;
                }
                Status::Unstable => {
                    let [a, b] = cross(5);
                    chart
                        .draw_series(std::iter::once(
                            EmptyElement::at(pt)
                                + PathElement::new(a, c.stroke_width(2))
                                + PathElement::new(b, c.stroke_width(2)),
                        ))
                        .map_err(err)?;
                }
            }
        }
    }
    Ok(())
}
