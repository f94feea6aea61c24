//! The comparison study's figures: interval bars at categorical positions,
//! Pareto fronts on log–log axes, and small multiples of either sharing one
//! legend, with runs that stopped or were unstable drawn as such.
//!
//! * **One style per controller.** A series' `colour` index picks a colour of
//!   [`palette::DISTINCT`](crate::figure::palette::DISTINCT) (14 distinct
//!   colours) and a marker shape (circle, triangle, square, diamond), as in
//!   [`crate::log_axis`]: pass the same index for the same controller in
//!   every panel and every figure.
//! * **Interval bars** ([`IntervalPanel`]): per category (a condition, an
//!   arm) and per series, a marker at the estimate and a whisker from `lo`
//!   to `hi` (e.g. a bootstrap 95 % interval), the series dodged side by side
//!   within the category. Nothing joins one category to the next; light
//!   separators mark the category boundaries. Vertical (categories along x)
//!   or horizontal (categories down y, for long names); the value axis may
//!   be logarithmic.
//! * **Pareto fronts** ([`FrontPanel`]): per series, the sweep's points
//!   (dominated ones faded) and the non-dominated ones joined by the
//!   attainment staircase (horizontal, then vertical), both axes optionally
//!   logarithmic, both minimised.
//! * **Stopped and unstable runs** ([`Status`]): a stopped run is drawn as a
//!   hollow marker of its series' shape, without a whisker; an unstable one
//!   as a cross in the series colour. A run whose value is not finite sits
//!   on the low end of the value axis of its category (interval bars) or is
//!   counted in the panel's caption (fronts: "2 unstable not drawn"). The
//!   shared legend has a "stopped" and an "unstable" entry whenever such a
//!   run is drawn.
//! * **Small multiples** ([`Grid`]): panels in a grid of `columns`, one title,
//!   one legend strip to the right listing every series once.
//!
//! Empty series, NaN values and single points draw without error. Files are
//! written atomically ([`crate::atomic`]): `<stem>.png` and `<stem>.svg`.

mod common;
mod fronts;
mod grid;
mod intervals;
mod types;

pub use grid::{Grid, LEGEND_PX, svg_string, write_grid};
pub use types::{
    FrontPanel, FrontPoint, FrontSeries, Interval, IntervalPanel, IntervalSeries, Orientation,
    Status, StudyPanel,
};
