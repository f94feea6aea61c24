//! Drawing primitives shared by the renderer and the rich-text layout: the
//! output scale [`Sc`], device-pixel rounding, line and font styles, and
//! the conversion of plotters' errors.

use anyhow::anyhow;
use plotters::prelude::*;

use crate::figure::FONT;

pub(crate) fn plot_err(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow!("plotting failed: {e}")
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
pub(crate) struct Sc {
    pub(crate) k: f64,
    pub(crate) text_w: f64,
}

/// Rendered/measured text width in SVG output (see [`Sc`]).
pub(crate) const SVG_TEXT_WIDTH: f64 = (1.0 / 1.24) / (2048.0 / 2384.0);

impl std::ops::Mul<Sc> for f64 {
    type Output = f64;
    fn mul(self, s: Sc) -> f64 {
        self * s.k
    }
}

/// Rounds logical pixels at scale `s` to device pixels.
pub(crate) fn px(v: f64, s: Sc) -> i32 {
    (v * s.k).round() as i32
}

pub(crate) fn shape(color: &RGBColor, width: f64, s: Sc) -> ShapeStyle {
    ShapeStyle {
        color: color.to_rgba(),
        filled: false,
        stroke_width: px(width, s).max(1) as u32,
    }
}

pub(crate) fn font(size: f64) -> TextStyle<'static> {
    TextStyle::from((FONT, size).into_font()).color(&BLACK)
}
