#![doc = include_str!("../README.md")]

pub mod atomic;
pub mod figure;
pub mod log;

pub use figure::{
    FONT, Figure, HLines, Inset, Mark, Panel, Series, Stroke, escape_rich, palette, render,
};
/// plotters' colour type, as [`palette`] and [`Series`] take it.
pub use plotters::style::RGBColor;
