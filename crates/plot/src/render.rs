//! Rendering a [`Figure`] to PNG (2× scale) and SVG ([`render`]): the title
//! and footer, each panel's chart, series, barrier lines, legend and inset,
//! written atomically ([`crate::atomic`]).

use std::path::{Path, PathBuf};

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::HPos;

use crate::axes::{Axes, axes_for, decimate, finite_runs, format_tick, tick_decimals};
use crate::figure::{
    FOOTER_H, Figure, Inset, Mark, PNG_SCALE, Panel, SUBTITLE_H, Series, Stroke, TITLE_H,
    ensure_font, palette,
};
use crate::rich::{draw_rich, fitted_size, rich_width};
use crate::style::{SVG_TEXT_WIDTH, Sc, font, plot_err, px, shape};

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figure::HLines;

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
        let dir_tmp = tempfile::Builder::new()
            .prefix("xtask-plot-")
            .tempdir()
            .unwrap();
        let dir = dir_tmp.path().join("plot");
        std::fs::create_dir_all(&dir).unwrap();
        let paths = render(&demo_figure(), &dir, "demo").unwrap();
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
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
