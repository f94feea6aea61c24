//! Pareto fronts of (error, effort) points, both minimised, and the 2-D
//! hypervolume they dominate up to a reference point.
//!
//! A point `a` dominates `b` when `a.error ≤ b.error` and
//! `a.effort ≤ b.effort` with at least one inequality strict. Points with a
//! NaN or infinite coordinate (an unstable run) are never on a front and add
//! no hypervolume.

use crate::error::StatsError;

/// One (error, effort) point, both minimised (units of the study's metrics,
/// e.g. RMS e in rad and ∫‖τ − G‖² dt in N²·m²·s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// The error coordinate.
    pub error: f64,
    /// The effort coordinate.
    pub effort: f64,
}

impl Point {
    /// A point.
    pub fn new(error: f64, effort: f64) -> Self {
        Self { error, effort }
    }

    fn finite(&self) -> bool {
        self.error.is_finite() && self.effort.is_finite()
    }

    /// Whether `self` dominates `other` (no worse in both, better in one).
    pub fn dominates(&self, other: &Point) -> bool {
        self.error <= other.error
            && self.effort <= other.effort
            && (self.error < other.error || self.effort < other.effort)
    }
}

/// The indices of the non-dominated finite points, ordered by increasing
/// error (so decreasing effort). Of exact duplicates only the first index is
/// kept. Empty input gives an empty front.
pub fn pareto_front(points: &[Point]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..points.len()).filter(|&i| points[i].finite()).collect();
    idx.sort_by(|&a, &b| {
        points[a]
            .error
            .total_cmp(&points[b].error)
            .then(points[a].effort.total_cmp(&points[b].effort))
            .then(a.cmp(&b))
    });
    let mut front = Vec::new();
    let mut best_effort = f64::INFINITY;
    for i in idx {
        // Sorted by error then effort: a point is on the front iff its
        // effort is strictly below every effort seen so far.
        if points[i].effort < best_effort {
            best_effort = points[i].effort;
            front.push(i);
        }
    }
    front
}

/// The area dominated by the finite points and bounded by `reference`
/// (units: error × effort): the measure of
/// `∪_i [error_i, r.error] × [effort_i, r.effort]`. Points not strictly
/// better than the reference in both coordinates add nothing.
///
/// # Errors
/// A reference with a NaN or infinite coordinate.
pub fn hypervolume(points: &[Point], reference: Point) -> Result<f64, StatsError> {
    for (name, value) in [
        ("reference.error", reference.error),
        ("reference.effort", reference.effort),
    ] {
        if !value.is_finite() {
            return Err(StatsError::InvalidParameter {
                name,
                value,
                reason: "must be finite",
            });
        }
    }
    let inside: Vec<Point> = points
        .iter()
        .filter(|p| p.finite() && p.error < reference.error && p.effort < reference.effort)
        .copied()
        .collect();
    let front = pareto_front(&inside);
    // Sweep in increasing error: each front point adds the strip from its
    // error to the next point's error (or the reference), down to its effort.
    let mut area = 0.0;
    for (k, &i) in front.iter().enumerate() {
        let next = front
            .get(k + 1)
            .map_or(reference.error, |&j| inside[j].error);
        area += (next - inside[i].error) * (reference.effort - inside[i].effort);
    }
    Ok(area)
}
