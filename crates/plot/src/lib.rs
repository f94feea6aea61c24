#![doc = include_str!("../README.md")]

pub mod atomic;
pub mod axes;
pub mod figure;
pub mod log_axis;
pub mod render;
pub mod rich;
pub mod study;
mod style;

pub use axes::{decimate, format_tick, tick_decimals};
pub use figure::{FONT, Figure, HLines, Inset, Mark, Panel, Series, Stroke, palette};
/// plotters' colour type, as [`palette`] and [`Series`] take it.
pub use plotters::style::RGBColor;
pub use render::{render, render_png, render_svg};
pub use rich::{Level, escape_rich, parse_rich};
