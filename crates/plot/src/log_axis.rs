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
    /// Which corner of the plot area holds the legend; default upper left.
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
}

impl LegendCorner {
    fn position(self) -> SeriesLabelPosition {
        match self {
            LegendCorner::UpperLeft => SeriesLabelPosition::UpperLeft,
            LegendCorner::UpperRight => SeriesLabelPosition::UpperRight,
            LegendCorner::LowerLeft => SeriesLabelPosition::LowerLeft,
            LegendCorner::LowerRight => SeriesLabelPosition::LowerRight,
        }
    }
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
            if s.hollow {
                $chart
                    .draw_series(pts.iter().map(|&pt| Circle::new(pt, 5, c.stroke_width(2))))
                    .map_err($e)?
                    .label(s.label.clone())
                    .legend(move |(x, y)| Circle::new((x + 9, y), 5, c.stroke_width(2)));
            } else {
                $chart
                    .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))
                    .map_err($e)?;
                $chart
                    .draw_series(pts.iter().map(|&pt| Circle::new(pt, 4, c.filled())))
                    .map_err($e)?
                    .label(s.label.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
                    });
            }
        }
        $chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((crate::figure::FONT, 12))
            .position($p.legend.position())
            .draw()
            .map_err($e)?;
    }};
}

fn palette(i: usize) -> RGBColor {
    let p = crate::figure::palette::SERIES;
    p[i % p.len()]
}

/// Writes `panels` side by side into `<dir>/<stem>.png` and `<dir>/<stem>.svg`
/// (each panel 600×450 px), atomically.
pub fn write_panels(dir: &Path, stem: &str, panels: &[Panel]) -> anyhow::Result<()> {
    crate::figure::ensure_font()?;
    let size = (600 * panels.len().max(1) as u32, 450);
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
    let areas = root.split_evenly((1, panels.len().max(1)));
    for (area, p) in areas.iter().zip(panels) {
        draw_panel(area, p)?;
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
    let pad = 0.5;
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

fn x_fmt(p: &Panel, v: f64) -> String {
    if !p.integer_x {
        return format!("{v}");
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
