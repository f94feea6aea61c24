//! The description of the study figures: statuses, interval and front
//! series, panels.

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Status {
    /// Ran to the end: drawn with a filled marker (and its interval).
    #[default]
    Completed,
    /// Stopped early (e.g. at the barrier): a hollow marker, no interval.
    Stopped,
    /// Diverged or judged unstable: a cross.
    Unstable,
}

/// One estimate with its interval, in category `category` of an
/// [`IntervalPanel`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Index into [`IntervalPanel::categories`].
    pub category: usize,
    /// The point estimate (units of the value axis).
    pub estimate: f64,
    /// Lower end of the interval; NaN: no whisker.
    pub lo: f64,
    /// Upper end of the interval; NaN: no whisker.
    pub hi: f64,
    /// How the run(s) ended.
    pub status: Status,
}

impl Interval {
    /// A completed estimate with interval `[lo, hi]`.
    pub fn new(category: usize, estimate: f64, lo: f64, hi: f64) -> Self {
        Self {
            category,
            estimate,
            lo,
            hi,
            status: Status::Completed,
        }
    }

    /// The same value with status `status`.
    pub fn with_status(mut self, status: Status) -> Self {
        self.status = status;
        self
    }
}

/// One series (a controller) of an [`IntervalPanel`].
#[derive(Debug, Clone, PartialEq)]
pub struct IntervalSeries {
    /// Legend label (plain text).
    pub label: String,
    /// Colour and marker index (see the module docs).
    pub colour: usize,
    /// At most one value per category (a second one in the same category is
    /// drawn at the same position).
    pub values: Vec<Interval>,
}

/// Which way the categories run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Orientation {
    /// Categories along x, values up y, vertical whiskers.
    #[default]
    Vertical,
    /// Categories down y (first on top), values along x, horizontal whiskers.
    Horizontal,
}

/// A panel of interval bars at categorical positions.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct IntervalPanel {
    /// Caption.
    pub title: String,
    /// The category names, in axis order.
    pub categories: Vec<String>,
    /// The value axis' label with unit, e.g. "RMS e (rad)".
    pub value_label: String,
    /// Logarithmic value axis (values ≤ 0 are then not drawn).
    pub log_value: bool,
    /// Which way the categories run.
    pub orientation: Orientation,
    /// The series, dodged in this order within each category.
    pub series: Vec<IntervalSeries>,
    /// Reference lines across the whole value axis, `(value, label)`, drawn
    /// dashed grey (e.g. 0 for a difference, 1 for margin / k_a).
    pub reference_lines: Vec<(f64, String)>,
}

/// One point of a front sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrontPoint {
    /// The error coordinate (x).
    pub x: f64,
    /// The effort coordinate (y).
    pub y: f64,
    /// How the run ended; only completed points can be on the front.
    pub status: Status,
}

impl FrontPoint {
    /// A completed point.
    pub fn new(x: f64, y: f64) -> Self {
        Self {
            x,
            y,
            status: Status::Completed,
        }
    }
}

/// One series (a controller's gain sweep) of a [`FrontPanel`].
#[derive(Debug, Clone, PartialEq)]
pub struct FrontSeries {
    /// Legend label.
    pub label: String,
    /// Colour and marker index.
    pub colour: usize,
    /// The sweep's points, any order.
    pub points: Vec<FrontPoint>,
}

/// A panel of error–effort Pareto fronts, both coordinates minimised.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FrontPanel {
    /// Caption.
    pub title: String,
    /// x-axis label with unit (the error).
    pub x_label: String,
    /// y-axis label with unit (the effort).
    pub y_label: String,
    /// Logarithmic x.
    pub log_x: bool,
    /// Logarithmic y.
    pub log_y: bool,
    /// The series.
    pub series: Vec<FrontSeries>,
}

/// One panel of a [`Grid`](super::Grid).
#[derive(Debug, Clone, PartialEq)]
pub enum StudyPanel {
    /// Interval bars.
    Intervals(IntervalPanel),
    /// Pareto fronts.
    Fronts(FrontPanel),
}
