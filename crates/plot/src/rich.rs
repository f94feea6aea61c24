//! Rich-text labels: the `x_{d1}` / `10^{-3}` markup ([`parse_rich`],
//! [`escape_rich`]), its measured width and its drawing, runs placed one
//! after another with sub- and superscripts.

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontTransform;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::style::{Sc, font, plot_err};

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

pub(crate) fn level_metrics(level: Level, size: f64) -> (f64, f64) {
    match level {
        Level::Base => (size, 0.0),
        Level::Sub => (size * 0.72, size * 0.26),
        Level::Sup => (size * 0.72, -size * 0.36),
    }
}

pub(crate) fn rich_width<DB: DrawingBackend>(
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
pub(crate) fn run_width<DB: DrawingBackend>(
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
pub(crate) fn draw_rich<DB: DrawingBackend>(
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

/// `size`, reduced so that `text` fits in `avail` device pixels.
pub(crate) fn fitted_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    size: f64,
    avail: f64,
    s: Sc,
) -> Result<f64> {
    let w = rich_width(area, text, size, s)? as f64;
    Ok(if w > avail { size * avail / w } else { size })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaped_names_render_literally() {
        let runs = parse_rich(&escape_rich("panda_joint4 a^b \\ c"));
        assert_eq!(
            runs,
            vec![("panda_joint4 a^b \\ c".to_owned(), Level::Base)]
        );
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
}
