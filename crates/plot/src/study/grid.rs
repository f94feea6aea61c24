//! The small-multiples grid: layout, title, footer, the shared legend, and
//! writing PNG and SVG.

use std::path::Path;

use anyhow::{Context as _, anyhow};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::common::{colour, cross, err};
use super::fronts::draw_fronts;
use super::intervals::draw_intervals;
use super::types::{Status, StudyPanel};
use crate::figure::{FONT, ensure_font, palette};
use crate::log_axis::{Shape, marker_at, shape};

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

/// Least width (px) of the shared legend strip; it widens for long labels
/// (7 px per character beyond the first 26).
pub const LEGEND_PX: u32 = 220;
const TITLE_PX: u32 = 40;
const FOOTER_PX: u32 = 24;

impl Grid {
    fn layout(&self) -> (usize, usize) {
        let cols = self.columns.max(1);
        let rows = self.panels.len().div_ceil(cols).max(1);
        (cols.min(self.panels.len().max(1)), rows)
    }

    /// The width of the legend strip: [`LEGEND_PX`], or more for labels
    /// longer than 26 characters.
    fn legend_width(&self) -> u32 {
        let longest = legend_entries(self)
            .iter()
            .map(|e| match e {
                Entry::Series(l, _) => l.chars().count(),
                Entry::Stopped | Entry::Unstable => 8,
            })
            .max()
            .unwrap_or(0) as u32;
        LEGEND_PX.max(40 + 7 * longest)
    }

    /// The figure's size in px.
    pub fn size(&self) -> (u32, u32) {
        let (cols, rows) = self.layout();
        (
            cols as u32 * self.panel_size.0 + self.legend_width(),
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

fn draw_grid<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, grid: &Grid) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let (w, h) = grid.size();
    let title_font = (FONT, 20).into_font().color(&BLACK);
    root.draw(&Text::new(
        grid.title.clone(),
        ((w - grid.legend_width()) as i32 / 2, (TITLE_PX / 2) as i32),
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
    let legend = root.clone().shrink(
        (cols as u32 * pw, TITLE_PX),
        (grid.legend_width(), h - TITLE_PX),
    );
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
