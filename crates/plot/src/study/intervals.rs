//! Interval bars at categorical positions: a marker and a whisker per
//! series and category, dodged, with nothing joining the categories.

use plotters::coord::Shift;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::common::{colour, cross, err, value_range};
use super::types::{IntervalPanel, Orientation, Status};
use crate::figure::{FONT, palette};
use crate::log_axis::{marker_path, shape};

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

pub(super) fn draw_intervals<DB: DrawingBackend>(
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
