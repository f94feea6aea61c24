//! Side-by-side scatter/line panels with optional log axes (the scaling
//! study and the sweep), drawn with plotters into PNG and SVG with the same
//! shipped font and palette as [`crate::figure`].
//!
//! Both files are written atomically (temporary sibling + rename, see
//! [`crate::atomic`]).

use anyhow::{Context as _, anyhow};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// One series of a log-scale line plot: a label, a colour index and points;
/// `hollow` draws open markers without a line (e.g. sizes that were not built).
///
/// The colour index picks both a colour of
/// [`palette::DISTINCT`](crate::figure::palette::DISTINCT) (14 distinct
/// colours, cycled beyond) and a marker shape (circle, triangle, square,
/// diamond, cycled by index), so series stay apart in grey print and for
/// colour-blind readers.
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Index into a fixed palette.
    pub colour: usize,
    /// `(x, y)` points, `y > 0` (log axis); non-positive or non-finite `y` are skipped.
    pub points: Vec<(f64, f64)>,
    /// Open markers, no connecting line.
    pub hollow: bool,
}

/// One panel: title, axis labels, whether y is logarithmic, series and
/// optional horizontal reference lines `(y, label)`.
pub struct Panel {
    /// Panel caption.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// Logarithmic y axis (all y must be > 0).
    pub log_y: bool,
    /// The data.
    pub series: Vec<Series>,
    /// Horizontal reference lines `(y, label)`, drawn dashed-grey.
    pub hlines: Vec<(f64, String)>,
    /// Label the x axis with integers only (e.g. a joint count).
    pub integer_x: bool,
    /// Where the legend goes: a corner of the plot area (default upper left)
    /// or [`LegendCorner::Outside`], a strip right of it that covers no data.
    pub legend: LegendCorner,
}

/// The corner of a panel's plot area that holds its legend.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum LegendCorner {
    /// Upper left (the default).
    #[default]
    UpperLeft,
    /// Upper right.
    UpperRight,
    /// Lower left.
    LowerLeft,
    /// Lower right.
    LowerRight,
    /// Outside the plot area: a strip of [`OUTSIDE_LEGEND_PX`] pixels to its
    /// right (the panel widens by as much), so the legend never covers data.
    Outside,
}

/// Width (px) of the strip an [`LegendCorner::Outside`] legend takes.
pub const OUTSIDE_LEGEND_PX: u32 = 200;

/// Width (px) of a panel without an outside legend.
const PANEL_PX: u32 = 600;

impl LegendCorner {
    fn position(self) -> Option<SeriesLabelPosition> {
        match self {
            LegendCorner::UpperLeft => Some(SeriesLabelPosition::UpperLeft),
            LegendCorner::UpperRight => Some(SeriesLabelPosition::UpperRight),
            LegendCorner::LowerLeft => Some(SeriesLabelPosition::LowerLeft),
            LegendCorner::LowerRight => Some(SeriesLabelPosition::LowerRight),
            LegendCorner::Outside => None,
        }
    }
}

/// The marker shapes, cycled by a series' colour index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Shape {
    Circle,
    Triangle,
    Square,
    Diamond,
}

pub(crate) fn shape(i: usize) -> Shape {
    [
        Shape::Circle,
        Shape::Triangle,
        Shape::Square,
        Shape::Diamond,
    ][i % 4]
}

/// The closed outline of a marker of `shape`, `size` px from its centre, in
/// pixel offsets from the centre (composed with [`EmptyElement`] at a data
/// point, plotters' marker idiom).
pub(crate) fn marker_path(shape: Shape, size: i32) -> Vec<(i32, i32)> {
    let s = size;
    match shape {
        Shape::Circle => (0..=16)
            .map(|k| {
                let a = std::f64::consts::TAU * f64::from(k) / 16.0;
                (
                    (f64::from(s) * a.cos()).round() as i32,
                    (f64::from(s) * a.sin()).round() as i32,
                )
            })
            .collect(),
        Shape::Triangle => vec![(0, -s), (s, s), (-s, s), (0, -s)],
        Shape::Square => vec![(-s, -s), (s, -s), (s, s), (-s, s), (-s, -s)],
        Shape::Diamond => vec![
            (0, -s - 1),
            (s + 1, 0),
            (0, s + 1),
            (-s - 1, 0),
            (0, -s - 1),
        ],
    }
}

/// [`marker_path`] moved to pixel `(x, y)` (for legends, drawn in pixels).
pub(crate) fn marker_at(shape: Shape, size: i32, (x, y): (i32, i32)) -> Vec<(i32, i32)> {
    marker_path(shape, size)
        .into_iter()
        .map(|(dx, dy)| (x + dx, y + dy))
        .collect()
}

/// Draws the series, reference lines and legend of a panel on a built chart
/// (a macro because the linear and log coordinate types differ).
macro_rules! series {
    ($chart:ident, $p:ident, $x0:ident, $x1:ident, $e:ident) => {{
        let ok = |y: f64| y.is_finite() && (!$p.log_y || y > 0.0);
        for (y, label) in &$p.hlines {
            if ok(*y) {
                let grey = RGBColor(110, 110, 110);
                $chart
                    .draw_series(DashedLineSeries::new(
                        vec![($x0, *y), ($x1, *y)],
                        6,
                        4,
                        grey.stroke_width(1),
                    ))
                    .map_err($e)?
                    .label(label.clone())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], grey));
            }
        }
        for s in &$p.series {
            let c = palette(s.colour);
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && ok(*y))
                .collect();
            if pts.is_empty() {
                continue;
            }
            let kind = shape(s.colour);
            if s.hollow {
                $chart
                    .draw_series(pts.iter().map(|&pt| {
                        EmptyElement::at(pt)
                            + PathElement::new(marker_path(kind, 5), c.stroke_width(2))
                    }))
                    .map_err($e)?
                    .label(s.label.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(marker_at(kind, 5, (x + 9, y)), c.stroke_width(2))
                    });
            } else {
                $chart
                    .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))
                    .map_err($e)?;
                $chart
                    .draw_series(pts.iter().map(|&pt| {
                        EmptyElement::at(pt) + Polygon::new(marker_path(kind, 4), c.filled())
                    }))
                    .map_err($e)?
                    .label(s.label.clone())
                    .legend(move |(x, y)| Polygon::new(marker_at(kind, 5, (x + 9, y)), c.filled()));
            }
        }
        if let Some(position) = $p.legend.position() {
            $chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .label_font((crate::figure::FONT, 12))
                .position(position)
                .draw()
                .map_err($e)?;
        }
    }};
}

fn palette(i: usize) -> RGBColor {
    let p = crate::figure::palette::DISTINCT;
    p[i % p.len()]
}

/// The legend of `p` drawn into its own strip `area` (an
/// [`LegendCorner::Outside`] legend): one row per reference line and
/// labelled series, top down, with the marker and line the plot uses.
fn outside_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &Panel,
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("{e}");
    let font = (crate::figure::FONT, 12).into_font().color(&BLACK);
    let row = 18;
    let mut y = 50;
    let grey = crate::figure::palette::GREY;
    for (_, label) in &p.hlines {
        area.draw(&PathElement::new(
            vec![(8, y), (26, y)],
            grey.stroke_width(1),
        ))
        .map_err(e)?;
        area.draw(&Text::new(label.clone(), (32, y - 7), font.clone()))
            .map_err(e)?;
        y += row;
    }
    for s in p.series.iter().filter(|s| !s.label.is_empty()) {
        let c = palette(s.colour);
        let kind = shape(s.colour);
        if !s.hollow {
            area.draw(&PathElement::new(vec![(8, y), (26, y)], c.stroke_width(2)))
                .map_err(e)?;
        }
        if s.hollow {
            area.draw(&PathElement::new(
                marker_at(kind, 5, (17, y)),
                c.stroke_width(2),
            ))
            .map_err(e)?;
        } else {
            area.draw(&Polygon::new(marker_at(kind, 4, (17, y)), c.filled()))
                .map_err(e)?;
        }
        area.draw(&Text::new(s.label.clone(), (32, y - 7), font.clone()))
            .map_err(e)?;
        y += row;
    }
    Ok(())
}

/// Pixel width of panel `p`.
fn panel_width(p: &Panel) -> u32 {
    PANEL_PX
        + if p.legend == LegendCorner::Outside {
            OUTSIDE_LEGEND_PX
        } else {
            0
        }
}

/// Writes `panels` side by side into `<dir>/<stem>.png` and `<dir>/<stem>.svg`
/// (each panel 600×450 px, plus [`OUTSIDE_LEGEND_PX`] for an outside
/// legend), atomically.
pub fn write_panels(dir: &Path, stem: &str, panels: &[Panel]) -> anyhow::Result<()> {
    crate::figure::ensure_font()?;
    let width = panels.iter().map(panel_width).sum::<u32>().max(PANEL_PX);
    let size = (width, 450);
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    crate::atomic::write_with(&dir.join(format!("{stem}.png")), |tmp| {
        let root = BitMapBackend::new(tmp, size).into_drawing_area();
        draw(&root, panels)?;
        root.present().map_err(|e| anyhow!("{e}"))
    })?;
    crate::atomic::write_with(&dir.join(format!("{stem}.svg")), |tmp| {
        let root = SVGBackend::new(tmp, size).into_drawing_area();
        draw(&root, panels)?;
        root.present().map_err(|e| anyhow!("{e}"))
    })
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, panels: &[Panel]) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
    let mut rest = root.clone();
    for p in panels {
        let (area, right) = rest.split_horizontally(panel_width(p));
        if p.legend == LegendCorner::Outside {
            let (plot, legend) = area.split_horizontally(PANEL_PX);
            draw_panel(&plot, p)?;
            outside_legend(&legend, p)?;
        } else {
            draw_panel(&area, p)?;
        }
        rest = right;
    }
    Ok(())
}

fn bounds(p: &Panel) -> (f64, f64, f64, f64) {
    let ok = |y: f64| y.is_finite() && (!p.log_y || y > 0.0);
    let pts = p
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|(x, y)| x.is_finite() && ok(*y));
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    for &(y, _) in p.hlines.iter().filter(|(y, _)| ok(*y)) {
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if !x0.is_finite() {
        (x0, x1) = (0.0, 1.0);
    }
    if !y0.is_finite() {
        (y0, y1) = if p.log_y { (1.0, 10.0) } else { (0.0, 1.0) };
    }
    // half a unit around integer axes (a joint count, an index); 5 % of the
    // span around continuous ones (a swept value in [0, 1] keeps its scale)
    let pad = if p.integer_x {
        0.5
    } else {
        0.05 * (x1 - x0).max(x1.abs() * 1e-3).max(1e-12)
    };
    if p.log_y {
        (x0 - pad, x1 + pad, y0 / 3.0, y1 * 3.0)
    } else {
        let span = (y1 - y0).max(y1.abs() * 1e-3).max(1e-12);
        (x0 - pad, x1 + pad, y0 - 0.08 * span, y1 + 0.08 * span)
    }
}

/// Number of x labels: one per integer with `integer_x`, else plotters' default.
fn x_labels(p: &Panel, x0: f64, x1: f64) -> usize {
    if p.integer_x {
        ((x1 - x0).round() as usize + 1).clamp(2, 20)
    } else {
        10
    }
}

/// A tick label: integers only with `integer_x`; otherwise at most four
/// significant digits, without trailing zeros (`0.25`, not
/// `0.25000000000000006`).
fn x_fmt(p: &Panel, v: f64) -> String {
    if !p.integer_x {
        if v == 0.0 || !v.is_finite() {
            return if v.is_finite() {
                "0".into()
            } else {
                format!("{v}")
            };
        }
        let digits = (3 - v.abs().log10().floor() as i32).clamp(0, 12) as usize;
        let t = format!("{v:.digits$}");
        let t = if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        };
        return if t == "-0" { "0".into() } else { t };
    }
    if (v - v.round()).abs() < 1e-9 {
        format!("{}", v.round())
    } else {
        String::new()
    }
}

fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, p: &Panel) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let (x0, x1, y0, y1) = bounds(p);
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("{e}");
    let mut b = ChartBuilder::on(area);
    b.caption(&p.title, (crate::figure::FONT, 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70);
    if p.log_y {
        let mut chart = b
            .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc(&p.x_label)
            .y_desc(&p.y_label)
            .label_style((crate::figure::FONT, 13))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .x_labels(x_labels(p, x0, x1))
            .x_label_formatter(&|v| x_fmt(p, *v))
            .draw()
            .map_err(e)?;
        series!(chart, p, x0, x1, e);
    } else {
        let mut chart = b.build_cartesian_2d(x0..x1, y0..y1).map_err(e)?;
        chart
            .configure_mesh()
            .x_desc(&p.x_label)
            .y_desc(&p.y_label)
            .label_style((crate::figure::FONT, 13))
            .x_labels(x_labels(p, x0, x1))
            .x_label_formatter(&|v| x_fmt(p, *v))
            .draw()
            .map_err(e)?;
        series!(chart, p, x0, x1, e);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn continuous_tick_labels_are_short() {
        let p = Panel {
            title: String::new(),
            x_label: String::new(),
            y_label: String::new(),
            log_y: false,
            series: vec![],
            hlines: vec![],
            integer_x: false,
            legend: LegendCorner::Outside,
        };
        assert_eq!(x_fmt(&p, 0.1 + 0.2), "0.3");
        assert_eq!(x_fmt(&p, -0.39999999999999997), "-0.4");
        assert_eq!(x_fmt(&p, 1234.5678), "1235");
        assert_eq!(x_fmt(&p, 2.5e-5), "0.000025");
        assert_eq!(x_fmt(&p, -1e-17), "0");
        assert_eq!(x_fmt(&p, 0.0), "0");
    }

    #[test]
    fn the_fourteen_colours_and_their_markers_are_distinct() {
        let p = crate::figure::palette::DISTINCT;
        for i in 0..p.len() {
            for j in 0..i {
                let (a, b) = (p[i], p[j]);
                let d = [a.0.abs_diff(b.0), a.1.abs_diff(b.1), a.2.abs_diff(b.2)];
                assert!(
                    d.iter().copied().max().unwrap() >= 60,
                    "colours {j} and {i} are too close: {d:?}"
                );
            }
        }
        // neighbours differ in shape as well as colour
        for i in 0..p.len() {
            assert_ne!(shape(i), shape(i + 1));
        }
        // the first six are the figures' SERIES, so existing figures keep their colours
        assert_eq!(p[..6], crate::figure::palette::SERIES);
    }

    #[test]
    fn an_outside_legend_sits_right_of_the_plot_area() {
        let tmp = tempfile::Builder::new()
            .prefix("nb-plot-")
            .tempdir()
            .unwrap();
        let series = (0..7)
            .map(|j| Series {
                label: format!("joint{j}"),
                colour: j,
                points: vec![(0.0, j as f64), (1.0, j as f64 + 0.5)],
                hollow: j % 2 == 0,
            })
            .collect();
        let panel = Panel {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            log_y: false,
            series,
            hlines: vec![(0.0, "barrier".into())],
            integer_x: false,
            legend: LegendCorner::Outside,
        };
        write_panels(tmp.path(), "o", &[panel]).unwrap();
        let svg = std::fs::read_to_string(tmp.path().join("o.svg")).unwrap();
        let width = PANEL_PX + OUTSIDE_LEGEND_PX;
        assert!(
            svg.contains(&format!("width=\"{width}\"")),
            "{}",
            &svg[..200]
        );
        // every legend label is a text element whose x lies in the strip
        for label in (0..7)
            .map(|j| format!("joint{j}"))
            .chain(["barrier".to_string()])
        {
            let at = svg
                .find(&label)
                .unwrap_or_else(|| panic!("no text {label}"));
            let open = svg[..at].rfind("<text").unwrap();
            let tag = &svg[open..at];
            let x: f64 = tag
                .split("x=\"")
                .nth(1)
                .and_then(|r| r.split('"').next())
                .and_then(|v| v.parse().ok())
                .unwrap_or_else(|| panic!("no x in {tag}"));
            assert!(x >= f64::from(PANEL_PX), "{label} at x = {x}");
        }
    }

    #[test]
    fn writes_png_and_svg_with_the_shipped_font() {
        let tmp = tempfile::Builder::new()
            .prefix("nb-plot-")
            .tempdir()
            .unwrap();
        let dir = tmp.path().join("plots");
        let panel = Panel {
            title: "t".into(),
            x_label: "n".into(),
            y_label: "bytes".into(),
            log_y: true,
            series: vec![
                Series {
                    label: "a".into(),
                    colour: 0,
                    points: vec![(1.0, 10.0), (2.0, 1e4)],
                    hollow: false,
                },
                Series {
                    label: "b".into(),
                    colour: 1,
                    points: vec![(3.0, 1e9)],
                    hollow: true,
                },
            ],
            hlines: vec![(1e3, "ref".into())],
            integer_x: true,
            legend: Default::default(),
        };
        write_panels(&dir, "p", &[panel]).unwrap();
        let png = std::fs::read(dir.join("p.png")).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let svg = std::fs::read_to_string(dir.join("p.svg")).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("bytes"));
        tmp.close().unwrap();
    }
}
