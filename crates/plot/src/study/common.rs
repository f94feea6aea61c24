//! Helpers shared by the study panels: the colour of an index, the cross
//! marker, axis ranges, and plotters' error conversion.

use anyhow::anyhow;
use plotters::style::RGBColor;

use crate::figure::palette;

/// The colour of series index `i` (cycled through the 14 distinct colours).
pub(super) fn colour(i: usize) -> RGBColor {
    let p = palette::DISTINCT;
    p[i % p.len()]
}

/// A plotters error as an `anyhow` error.
pub(super) fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("plotting failed: {e}")
}

/// The two strokes of a cross of half-size `r` at pixel offset 0.
pub(super) fn cross(r: i32) -> [Vec<(i32, i32)>; 2] {
    [vec![(-r, -r), (r, r)], vec![(-r, r), (r, -r)]]
}

/// A padded axis range of `values`: ×/÷ 1.6 on a log axis, 8 % of the span
/// on a linear one; a default when there are none.
pub(super) fn value_range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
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
