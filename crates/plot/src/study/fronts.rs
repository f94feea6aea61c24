//! Error–effort Pareto fronts: every sweep point, the non-dominated ones
//! joined by the attainment staircase.

use plotters::coord::Shift;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::prelude::*;

use super::common::{colour, cross, err, value_range};
use super::types::{FrontPanel, FrontPoint, Status};
use crate::figure::FONT;
use crate::log_axis::{marker_path, shape};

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

pub(super) fn draw_fronts<DB: DrawingBackend>(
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
