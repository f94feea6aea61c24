//! The tuner's inputs and outputs: the search space, the budget, an
//! evaluation's result, the report and the typed errors.

use std::fmt;

/// One tuned parameter: its name, the initial search box `[lo, hi]` and the
/// optional hard limits the box may never widen past.
///
/// Units are the parameter's own (a gain, a rate, …); the search is in
/// `ln p`. Defaults: no hard limits.
#[derive(Debug, Clone, PartialEq)]
pub struct Param {
    /// The parameter's name, used in errors and reports (unique in a
    /// [`SearchSpace`]).
    pub name: String,
    /// Lower edge of the initial box, `> 0`.
    pub lo: f64,
    /// Upper edge of the initial box, `> lo`.
    pub hi: f64,
    /// A lower bound the box may not widen past (e.g. a stability bound),
    /// `0 < hard_lo ≤ lo`; `None`: the lower side may widen freely.
    pub hard_lo: Option<f64>,
    /// An upper bound the box may not widen past, `hard_hi ≥ hi`; `None`: the
    /// upper side may widen freely.
    pub hard_hi: Option<f64>,
}

impl Param {
    /// A parameter searched in `[lo, hi]`, with no hard limits.
    pub fn new(name: impl Into<String>, lo: f64, hi: f64) -> Self {
        Self {
            name: name.into(),
            lo,
            hi,
            hard_lo: None,
            hard_hi: None,
        }
    }

    /// The same parameter with the hard lower limit `hard_lo`.
    #[must_use]
    pub fn with_hard_lo(mut self, hard_lo: f64) -> Self {
        self.hard_lo = Some(hard_lo);
        self
    }

    /// The same parameter with the hard upper limit `hard_hi`.
    #[must_use]
    pub fn with_hard_hi(mut self, hard_hi: f64) -> Self {
        self.hard_hi = Some(hard_hi);
        self
    }
}

/// The parameters tuned together; a point is a `&[f64]` in this order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SearchSpace {
    /// The parameters, in the order of a point's coordinates.
    pub params: Vec<Param>,
}

impl SearchSpace {
    /// A space of the given parameters.
    pub fn new(params: Vec<Param>) -> Self {
        Self { params }
    }

    /// Checks every bound, naming the first bad parameter: no parameters,
    /// duplicate names, non-finite or non-positive edges, `lo ≥ hi`, a hard
    /// limit inside the box.
    pub fn validate(&self) -> Result<(), TuneError> {
        if self.params.is_empty() {
            return Err(TuneError::EmptySpace);
        }
        for (k, p) in self.params.iter().enumerate() {
            if self.params[..k].iter().any(|q| q.name == p.name) {
                return Err(TuneError::DuplicateName {
                    param: p.name.clone(),
                });
            }
            let bad = |field: &'static str, value: f64, reason: &'static str| {
                Err(TuneError::InvalidBound {
                    param: p.name.clone(),
                    field,
                    value,
                    reason,
                })
            };
            if !(p.lo.is_finite() && p.lo > 0.0) {
                return bad("lo", p.lo, "must be finite and > 0");
            }
            if !(p.hi.is_finite() && p.hi > p.lo) {
                return bad("hi", p.hi, "must be finite and > lo");
            }
            if let Some(h) = p.hard_lo
                && !(h.is_finite() && h > 0.0 && h <= p.lo)
            {
                return bad("hard_lo", h, "must be finite, > 0 and <= lo");
            }
            if let Some(h) = p.hard_hi
                && !(h.is_finite() && h >= p.hi)
            {
                return bad("hard_hi", h, "must be finite and >= hi");
            }
        }
        Ok(())
    }
}

/// The evaluation budget and stopping rules, the same for every law compared.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Budget {
    /// The number of distinct objective evaluations allowed in total (all
    /// runs and widenings together); at least `d + 1` for `d` parameters.
    pub evaluations: usize,
    /// The number of box widenings allowed in total (each side of each
    /// parameter widened once counts one).
    pub max_widenings: usize,
    /// How close to an edge the best point may come before that edge counts
    /// as touched: a fraction of the box's log width, in `[0, 0.5)`.
    pub edge_tolerance: f64,
    /// Absolute part of the convergence test: a run stops when the standard
    /// deviation of `J` over the simplex is below
    /// `j_abs_tolerance + j_rel_tolerance · |J_best|` (units of `J`), `≥ 0`.
    pub j_abs_tolerance: f64,
    /// Relative part of the convergence test (dimensionless), `≥ 0`.
    pub j_rel_tolerance: f64,
    /// How many times Nelder–Mead restarts, with a fresh simplex around the
    /// best point, after a run converges inside the box (a guard against
    /// its premature collapse); restarts after widenings are not counted.
    pub restarts: usize,
    /// The smallest step of the compass polish after each run, as a fraction
    /// of the box's log width, in `[0, 1/16]`; 0 turns the polish off.
    pub polish_step: f64,
}

impl Budget {
    /// `evaluations` distinct runs, with the defaults: 4 widenings, an edge
    /// tolerance of 1 % of the box's log width, `j_abs_tolerance = 1e-12`,
    /// `j_rel_tolerance = 1e-6`, no restart, a polish down to `1e-4` of the
    /// box's log width.
    pub fn new(evaluations: usize) -> Self {
        Self {
            evaluations,
            max_widenings: 4,
            edge_tolerance: 0.01,
            j_abs_tolerance: 1e-12,
            j_rel_tolerance: 1e-6,
            restarts: 0,
            polish_step: 1e-4,
        }
    }

    pub(super) fn validate(&self, dim: usize) -> Result<(), TuneError> {
        if self.evaluations < dim + 1 {
            return Err(TuneError::InvalidBudget {
                field: "evaluations",
                value: self.evaluations as f64,
                reason: "must be at least the number of parameters + 1",
            });
        }
        if !(self.edge_tolerance >= 0.0 && self.edge_tolerance < 0.5) {
            return Err(TuneError::InvalidBudget {
                field: "edge_tolerance",
                value: self.edge_tolerance,
                reason: "must be in [0, 0.5)",
            });
        }
        if !(0.0..=1.0 / 16.0).contains(&self.polish_step) {
            return Err(TuneError::InvalidBudget {
                field: "polish_step",
                value: self.polish_step,
                reason: "must be in [0, 1/16]",
            });
        }
        for (field, value) in [
            ("j_abs_tolerance", self.j_abs_tolerance),
            ("j_rel_tolerance", self.j_rel_tolerance),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(TuneError::InvalidBudget {
                    field,
                    value,
                    reason: "must be finite and >= 0",
                });
            }
        }
        Ok(())
    }
}

/// What one evaluation of the objective found.
#[derive(Debug, Clone, PartialEq)]
pub enum Evaluation {
    /// A completed, stable run with the finite objective value `J` (units of
    /// the objective).
    Finite(f64),
    /// A run that stopped, diverged, or whose error grows at the end, with
    /// the reason: `J = ∞`, never chosen, counted in [`TuneReport::unstable`].
    Unstable(String),
}

impl Evaluation {
    /// `J`: the value of a finite run, `+∞` for an unstable one.
    pub fn j(&self) -> f64 {
        match self {
            Self::Finite(j) => *j,
            Self::Unstable(_) => f64::INFINITY,
        }
    }

    /// Whether the run was unstable.
    pub fn is_unstable(&self) -> bool {
        matches!(self, Self::Unstable(_))
    }
}

/// A side of a parameter's box.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    /// The lower edge, `lo`.
    Lower,
    /// The upper edge, `hi`.
    Upper,
}

impl fmt::Display for Side {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Lower => "lower",
            Self::Upper => "upper",
        })
    }
}

/// One widening of the box by the bracket check.
#[derive(Debug, Clone, PartialEq)]
pub struct Widening {
    /// The parameter's name.
    pub param: String,
    /// The side that moved.
    pub side: Side,
    /// The edge before (parameter units).
    pub from: f64,
    /// The edge after (parameter units).
    pub to: f64,
}

/// A box edge the best point touches at the end of the search.
#[derive(Debug, Clone, PartialEq)]
pub struct EdgeContact {
    /// The parameter's name.
    pub param: String,
    /// The side touched.
    pub side: Side,
    /// Whether that edge is a hard limit (it could not widen); `false`: the
    /// widening or evaluation budget ran out.
    pub hard: bool,
    /// The edge's value (parameter units).
    pub edge: f64,
}

/// What [`tune`](super::tune) found.
#[derive(Debug, Clone, PartialEq)]
pub struct TuneReport {
    /// The best point (parameter units, in the order of
    /// [`SearchSpace::params`]): the finite evaluation with the lowest `J`
    /// (the first such one in evaluation order on a tie).
    pub best: Vec<f64>,
    /// `J` at [`best`](Self::best), finite.
    pub best_j: f64,
    /// The number of distinct evaluations made (≤ [`Budget::evaluations`]).
    pub evaluations: usize,
    /// How many of them were [`Evaluation::Unstable`].
    pub unstable: usize,
    /// Every widening of the box, in order.
    pub widenings: Vec<Widening>,
    /// The sides of the final box that the best point touches (within
    /// [`Budget::edge_tolerance`]), hard limits included: empty when the
    /// optimum is bracketed.
    pub on_edge: Vec<EdgeContact>,
    /// The final box, `(lo, hi)` per parameter.
    pub final_box: Vec<(f64, f64)>,
    /// The number of Nelder–Mead runs (1 + the restarts after widenings
    /// and the [`Budget::restarts`] made).
    pub runs: usize,
    /// Every evaluation in order: the point (parameter units) and its result.
    pub history: Vec<(Vec<f64>, Evaluation)>,
}

/// Why [`tune`](super::tune) failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TuneError {
    /// The search space has no parameters.
    #[error("the search space has no parameters")]
    EmptySpace,
    /// Two parameters share a name.
    #[error("parameter `{param}` appears twice in the search space")]
    DuplicateName {
        /// The repeated name.
        param: String,
    },
    /// A bound of a parameter is invalid.
    #[error("parameter `{param}`: {field} = {value} {reason}")]
    InvalidBound {
        /// The parameter's name.
        param: String,
        /// `lo`, `hi`, `hard_lo` or `hard_hi`.
        field: &'static str,
        /// The bad value.
        value: f64,
        /// What it must be.
        reason: &'static str,
    },
    /// A field of the budget is invalid.
    #[error("budget: {field} = {value} {reason}")]
    InvalidBudget {
        /// The field's name.
        field: &'static str,
        /// The bad value.
        value: f64,
        /// What it must be.
        reason: &'static str,
    },
    /// The start point has the wrong number of coordinates.
    #[error("the start point has {got} coordinates, the search space {expected} parameters")]
    StartDimension {
        /// The number of parameters.
        expected: usize,
        /// The start point's length.
        got: usize,
    },
    /// A coordinate of the start point lies outside the initial box.
    #[error("start point: parameter `{param}` = {value} lies outside its box [{lo}, {hi}]")]
    StartOutsideBox {
        /// The parameter's name.
        param: String,
        /// The start value.
        value: f64,
        /// The box's lower edge.
        lo: f64,
        /// The box's upper edge.
        hi: f64,
    },
    /// The objective returned `Finite` with a NaN or infinite value (an
    /// unstable run must be reported as [`Evaluation::Unstable`]).
    #[error(
        "the objective returned the non-finite value {value} at {point:?}; report such a run as Evaluation::Unstable"
    )]
    NonFiniteObjective {
        /// The point (parameter units).
        point: Vec<f64>,
        /// The value returned.
        value: f64,
    },
    /// Every evaluation was unstable: there is no point to choose.
    #[error("all {evaluations} evaluations were unstable (first reason: {first_reason})")]
    AllUnstable {
        /// The number of evaluations made.
        evaluations: usize,
        /// The reason the first one gave.
        first_reason: String,
    },
    /// argmin reported an internal error.
    #[error("Nelder–Mead failed: {0}")]
    Optimiser(String),
}
