//! The tuner: minimise a black-box objective `J(p)` over a box of positive
//! parameters, searched in log scale with argmin's Nelder–Mead, with a
//! stability screen (an [`Evaluation::Unstable`] run is never chosen) and a
//! bracket check that widens a box edge the best point touches.
//!
//! # The search
//!
//! Each parameter `p_i` is searched as `u_i = (ln p_i − ln lo_i) / (ln hi_i − ln lo_i)`,
//! so the box `[lo, hi]` is the unit cube and every parameter moves in
//! relative (log) steps. Nelder–Mead (argmin's [`NelderMead`], its default
//! coefficients α = 1, γ = 2, ρ = ½, σ = ½) runs on `u`; a vertex outside the
//! cube is evaluated at its projection onto the cube (so `J` is flat outside
//! the box and the simplex piles up on an edge when the optimum lies beyond
//! it). Evaluations are cached by their exact (projected) point, so a point
//! is never run twice and the budget counts distinct runs only.
//!
//! The initial simplex is the start point (the given `start`, else the box's
//! log-centre) and one vertex per parameter, a quarter of the box's log width
//! away along that axis (towards the inside of the box). A run stops when the
//! standard deviation of `J` over the simplex falls below
//! `j_abs_tolerance + j_rel_tolerance · |J_best|` ([`Budget`]), or when the
//! evaluation budget is spent.
//!
//! # The stability screen
//!
//! The objective returns [`Evaluation::Unstable`] for a run that stopped,
//! diverged, or whose error grows at the end. Such a point has `J = ∞`: it is
//! counted ([`TuneReport::unstable`]), kept in the history, and never chosen
//! as the best point. Internally Nelder–Mead sees it as the penalty
//! [`f64::MAX`] (argmin's simplex statistics need finite costs); that value is
//! never reported. If every evaluation is unstable, [`tune`] returns
//! [`TuneError::AllUnstable`].
//!
//! # The bracket check
//!
//! When a run ends (converged or out of budget), the best point is compared
//! with the current box: if its `u_i` is within `edge_tolerance` of 0 or 1
//! (log distance relative to the box's log width) on a side that is not a
//! hard limit, that side widens by the box's log width (`lo → lo²/hi`, or
//! `hi → hi²/lo`), stopping at the hard limit if there is one, the widening is
//! recorded ([`Widening`]), and Nelder–Mead starts again from the best point
//! in the new box. This repeats up to `max_widenings` times in total, and
//! while the budget allows a new simplex. The sides the best point still
//! touches at the end, hard or not, are listed in [`TuneReport::on_edge`]: a
//! bracketed optimum has it empty.
//!
//! The tuner is sequential and deterministic: the same space, budget, start
//! and (deterministic) objective give the same report, bit for bit. The
//! objective itself may run many scenarios in parallel.

use std::cell::RefCell;
use std::collections::HashMap;
use std::fmt;

use argmin::core::{CostFunction, Executor};
use argmin::solver::neldermead::NelderMead;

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
}

impl Budget {
    /// `evaluations` distinct runs, with the defaults: 4 widenings, an edge
    /// tolerance of 1 % of the box's log width, `j_abs_tolerance = 1e-12`,
    /// `j_rel_tolerance = 1e-6`.
    pub fn new(evaluations: usize) -> Self {
        Self {
            evaluations,
            max_widenings: 4,
            edge_tolerance: 0.01,
            j_abs_tolerance: 1e-12,
            j_rel_tolerance: 1e-6,
        }
    }

    fn validate(&self, dim: usize) -> Result<(), TuneError> {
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

/// What [`tune`] found.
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
    /// The number of Nelder–Mead runs (1 + the restarts after widenings).
    pub runs: usize,
    /// Every evaluation in order: the point (parameter units) and its result.
    pub history: Vec<(Vec<f64>, Evaluation)>,
}

/// Why [`tune`] failed.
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

/// Why the cost function stopped argmin (never escapes [`tune`]).
#[derive(Debug, thiserror::Error)]
enum Abort {
    #[error("evaluation budget spent")]
    Budget,
    #[error("objective failed")]
    Objective,
}

/// The penalty Nelder–Mead sees for an unstable point (finite, above every
/// finite `J`); never reported.
const UNSTABLE_PENALTY: f64 = f64::MAX;

/// The distance of a simplex vertex from the start, per axis, as a fraction
/// of the box's log width.
const SIMPLEX_STEP: f64 = 0.25;

/// The evaluation state shared by every Nelder–Mead run.
struct Evaluator<F> {
    objective: F,
    limit: usize,
    cache: HashMap<Vec<u64>, usize>,
    history: Vec<(Vec<f64>, Evaluation)>,
    unstable: usize,
    /// Index into `history` of the best finite evaluation.
    best: Option<usize>,
    error: Option<TuneError>,
}

impl<F: FnMut(&[f64]) -> Evaluation> Evaluator<F> {
    /// `J` at `p` (parameter units), from the cache or a new evaluation;
    /// `Err` when the budget is spent or the objective failed.
    fn eval(&mut self, p: Vec<f64>) -> Result<f64, Abort> {
        let key: Vec<u64> = p.iter().map(|x| x.to_bits()).collect();
        if let Some(&k) = self.cache.get(&key) {
            return Ok(self.history[k].1.j());
        }
        if self.error.is_some() {
            return Err(Abort::Objective);
        }
        if self.history.len() >= self.limit {
            return Err(Abort::Budget);
        }
        let e = (self.objective)(&p);
        if let Evaluation::Finite(j) = e
            && !j.is_finite()
        {
            self.error = Some(TuneError::NonFiniteObjective { point: p, value: j });
            return Err(Abort::Objective);
        }
        let j = e.j();
        let k = self.history.len();
        if e.is_unstable() {
            self.unstable += 1;
        } else if self.best.is_none_or(|b| j < self.history[b].1.j()) {
            self.best = Some(k);
        }
        self.cache.insert(key, k);
        self.history.push((p, e));
        Ok(j)
    }

    fn best_j(&self) -> Option<f64> {
        self.best.map(|b| self.history[b].1.j())
    }
}

/// The current box in log coordinates.
#[derive(Debug, Clone)]
struct LogBox {
    /// `ln lo` per parameter.
    lo: Vec<f64>,
    /// `ln hi` per parameter.
    hi: Vec<f64>,
    /// `lo` per parameter (exact, so that an edge point is the edge's value).
    lo_p: Vec<f64>,
    /// `hi` per parameter.
    hi_p: Vec<f64>,
}

impl LogBox {
    /// The parameter point of the unit-cube coordinates `u` (projected onto
    /// the cube first).
    fn point(&self, u: &[f64]) -> Vec<f64> {
        u.iter()
            .enumerate()
            .map(|(k, &u)| {
                let u = if u.is_nan() { 0.5 } else { u.clamp(0.0, 1.0) };
                if u == 0.0 {
                    self.lo_p[k]
                } else if u == 1.0 {
                    self.hi_p[k]
                } else {
                    (self.lo[k] + u * (self.hi[k] - self.lo[k]))
                        .exp()
                        .clamp(self.lo_p[k], self.hi_p[k])
                }
            })
            .collect()
    }

    /// Moves one edge to `value` (parameter units).
    fn set(&mut self, k: usize, side: Side, value: f64) {
        match side {
            Side::Lower => {
                self.lo_p[k] = value;
                self.lo[k] = value.ln();
            }
            Side::Upper => {
                self.hi_p[k] = value;
                self.hi[k] = value.ln();
            }
        }
    }

    /// The unit-cube coordinates of the parameter point `p`.
    fn unit(&self, p: &[f64]) -> Vec<f64> {
        p.iter()
            .zip(self.lo.iter().zip(&self.hi))
            .map(|(&p, (&lo, &hi))| ((p.ln() - lo) / (hi - lo)).clamp(0.0, 1.0))
            .collect()
    }
}

/// The Nelder–Mead problem: `J` on the unit cube.
struct Problem<'a, F> {
    evaluator: &'a RefCell<Evaluator<F>>,
    bx: &'a LogBox,
}

impl<F: FnMut(&[f64]) -> Evaluation> CostFunction for Problem<'_, F> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, u: &Self::Param) -> Result<f64, argmin::core::Error> {
        let p = self.bx.point(u);
        let j = self.evaluator.borrow_mut().eval(p)?;
        Ok(if j.is_finite() { j } else { UNSTABLE_PENALTY })
    }
}

/// Minimises `objective` over `space` within `budget` (see the [module
/// docs](self) for the search, the stability screen and the bracket check).
///
/// `start` (parameter units, one value per parameter, inside the initial
/// box) is the first point evaluated; `None` starts at the box's log-centre.
/// `objective` is called once per distinct point, sequentially, with the
/// point in parameter units.
///
/// # Errors
/// A [`TuneError`] naming the bad parameter or budget field; the objective
/// returning a non-finite `Finite` value; every evaluation unstable.
pub fn tune(
    space: &SearchSpace,
    budget: Budget,
    start: Option<&[f64]>,
    objective: impl FnMut(&[f64]) -> Evaluation,
) -> Result<TuneReport, TuneError> {
    space.validate()?;
    let dim = space.params.len();
    budget.validate(dim)?;
    let mut bx = LogBox {
        lo: space.params.iter().map(|p| p.lo.ln()).collect(),
        hi: space.params.iter().map(|p| p.hi.ln()).collect(),
        lo_p: space.params.iter().map(|p| p.lo).collect(),
        hi_p: space.params.iter().map(|p| p.hi).collect(),
    };
    let mut start_u = match start {
        None => vec![0.5; dim],
        Some(s) => {
            if s.len() != dim {
                return Err(TuneError::StartDimension {
                    expected: dim,
                    got: s.len(),
                });
            }
            for (p, &v) in space.params.iter().zip(s) {
                if !(v >= p.lo && v <= p.hi) {
                    return Err(TuneError::StartOutsideBox {
                        param: p.name.clone(),
                        value: v,
                        lo: p.lo,
                        hi: p.hi,
                    });
                }
            }
            bx.unit(s)
        }
    };
    let evaluator = RefCell::new(Evaluator {
        objective,
        limit: budget.evaluations,
        cache: HashMap::new(),
        history: Vec::new(),
        unstable: 0,
        best: None,
        error: None,
    });
    let mut widenings = Vec::new();
    let mut runs = 0;
    loop {
        // The initial simplex, evaluated here so that argmin's `init` (which
        // unwraps the cost) only ever hits the cache.
        let simplex = initial_simplex(&start_u);
        let mut complete = true;
        for u in &simplex {
            if evaluator.borrow_mut().eval(bx.point(u)).is_err() {
                complete = false;
                break;
            }
        }
        if let Some(e) = evaluator.borrow_mut().error.take() {
            return Err(e);
        }
        if !complete {
            break;
        }
        runs += 1;
        let tol = budget.j_abs_tolerance
            + budget.j_rel_tolerance * evaluator.borrow().best_j().map_or(0.0, f64::abs);
        let solver = NelderMead::new(simplex)
            .with_sd_tolerance(tol)
            .map_err(|e| TuneError::Optimiser(e.to_string()))?;
        let problem = Problem {
            evaluator: &evaluator,
            bx: &bx,
        };
        let result = Executor::new(problem, solver).run();
        if let Some(e) = evaluator.borrow_mut().error.take() {
            return Err(e);
        }
        let spent = match result {
            Ok(_) => false,
            Err(e) => match e.downcast_ref::<Abort>() {
                Some(Abort::Budget) => true,
                Some(Abort::Objective) => {
                    return Err(TuneError::Optimiser(
                        "the objective aborted without an error".into(),
                    ));
                }
                None => return Err(TuneError::Optimiser(e.to_string())),
            },
        };
        let ev = evaluator.borrow();
        let Some(b) = ev.best else { break };
        let best = ev.history[b].0.clone();
        drop(ev);
        // A new run needs `dim` new evaluations (the best point is cached).
        if spent || evaluator.borrow().history.len() + dim > budget.evaluations {
            break;
        }
        // The bracket check.
        let touched = touched_sides(space, &bx, &best, budget.edge_tolerance);
        let mut widened = false;
        for (k, c) in touched.iter().filter(|(_, c)| !c.hard) {
            if widenings.len() >= budget.max_widenings {
                break;
            }
            let k = *k;
            let p = &space.params[k];
            // Widen by the box's log width: lo → lo²/hi, hi → hi²/lo, not
            // past a hard limit.
            let ratio = bx.hi_p[k] / bx.lo_p[k];
            let (from, to) = match c.side {
                Side::Lower => {
                    let to = bx.lo_p[k] / ratio;
                    (bx.lo_p[k], p.hard_lo.map_or(to, |h| to.max(h)))
                }
                Side::Upper => {
                    let to = bx.hi_p[k] * ratio;
                    (bx.hi_p[k], p.hard_hi.map_or(to, |h| to.min(h)))
                }
            };
            bx.set(k, c.side, to);
            widenings.push(Widening {
                param: p.name.clone(),
                side: c.side,
                from,
                to,
            });
            widened = true;
        }
        if !widened {
            break;
        }
        start_u = bx.unit(&best);
    }
    let ev = evaluator.into_inner();
    let Some(b) = ev.best else {
        let first_reason = ev
            .history
            .iter()
            .find_map(|(_, e)| match e {
                Evaluation::Unstable(r) => Some(r.clone()),
                Evaluation::Finite(_) => None,
            })
            .unwrap_or_default();
        return Err(TuneError::AllUnstable {
            evaluations: ev.history.len(),
            first_reason,
        });
    };
    let best = ev.history[b].0.clone();
    let best_j = ev.history[b].1.j();
    let on_edge = touched_sides(space, &bx, &best, budget.edge_tolerance)
        .into_iter()
        .map(|(_, c)| c)
        .collect();
    Ok(TuneReport {
        best,
        best_j,
        evaluations: ev.history.len(),
        unstable: ev.unstable,
        widenings,
        on_edge,
        final_box: bx
            .lo_p
            .iter()
            .copied()
            .zip(bx.hi_p.iter().copied())
            .collect(),
        runs,
        history: ev.history,
    })
}

/// The start vertex and one vertex per axis, [`SIMPLEX_STEP`] away towards
/// the inside of the unit cube.
fn initial_simplex(u0: &[f64]) -> Vec<Vec<f64>> {
    let mut simplex = vec![u0.to_vec()];
    for i in 0..u0.len() {
        let mut v = u0.to_vec();
        v[i] = if u0[i] + SIMPLEX_STEP <= 1.0 {
            u0[i] + SIMPLEX_STEP
        } else {
            u0[i] - SIMPLEX_STEP
        };
        simplex.push(v);
    }
    simplex
}

/// The sides of `bx` that the point `p` lies within `tol` (fraction of the
/// log width) of, with the parameter's index.
fn touched_sides(
    space: &SearchSpace,
    bx: &LogBox,
    p: &[f64],
    tol: f64,
) -> Vec<(usize, EdgeContact)> {
    let u = bx.unit(p);
    let mut out = Vec::new();
    for (k, param) in space.params.iter().enumerate() {
        let lo_hard = param.hard_lo.is_some_and(|h| bx.lo_p[k] <= h);
        let hi_hard = param.hard_hi.is_some_and(|h| bx.hi_p[k] >= h);
        if u[k] <= tol {
            out.push((
                k,
                EdgeContact {
                    param: param.name.clone(),
                    side: Side::Lower,
                    hard: lo_hard,
                    edge: bx.lo_p[k],
                },
            ));
        }
        if u[k] >= 1.0 - tol {
            out.push((
                k,
                EdgeContact {
                    param: param.name.clone(),
                    side: Side::Upper,
                    hard: hi_hard,
                    edge: bx.hi_p[k],
                },
            ));
        }
    }
    out
}
