//! Axis ranges and ticks of a panel: the data extent with padding and the
//! common `×10ⁿ` factor (`Axes`), "nice" tick steps and their labels
//! ([`tick_decimals`], [`format_tick`]), and the per-pixel min/max
//! decimation of long series ([`decimate`]).

use crate::figure::Panel;

/// Data extent and axis scaling of one panel.
pub(crate) struct Axes {
    pub(crate) x: (f64, f64),
    pub(crate) y: (f64, f64),
    /// y values are multiplied by this before drawing (10^-p).
    pub(crate) y_factor: f64,
    /// p of the `×10^p` label suffix, if any.
    pub(crate) y_exponent: Option<i32>,
}

pub(crate) fn finite_extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

pub(crate) fn padded(lo: f64, hi: f64, frac: f64) -> (f64, f64) {
    if hi > lo {
        let pad = (hi - lo) * frac;
        (lo - pad, hi + pad)
    } else {
        let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        (lo - pad, hi + pad)
    }
}

pub(crate) fn axes_for(panel: &Panel, x_window: Option<(f64, f64)>, with_hlines: bool) -> Axes {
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
pub(crate) fn nice_step(raw: f64) -> f64 {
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
pub(crate) fn finite_runs(points: &[(f64, f64)], y_factor: f64) -> Vec<Vec<(f64, f64)>> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figure::{Series, palette};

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
