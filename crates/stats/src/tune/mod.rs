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
//! evaluation budget is spent. A run that converges inside the box (no edge
//! to widen) is followed by up to [`Budget::restarts`] fresh runs from the
//! best point, the usual guard against a collapsed simplex (a restart that
//! finds nothing better ends the search).
//!
//! Each Nelder–Mead run is followed by a compass polish from the best point
//! (poll `u ± h e_i` along every axis, move on the first improvement, halve
//! `h` when none, from `h = 1/16` down to [`Budget::polish_step`]). Nelder–Mead
//! alone stalls where the optimum lies on the boundary of the unstable
//! region (its simplex collapses against the wall of `J = ∞`, a known
//! weakness with an extreme barrier); the axis polls keep moving along it.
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
//! When a run has converged (and been polished) with budget left for a new
//! simplex, the best point is compared with the current box: if its `u_i` is within `edge_tolerance` of 0 or 1
//! (log distance relative to the box's log width) on a side that is not a
//! hard limit, that side widens by the box's log width (`lo → lo²/hi`, or
//! `hi → hi²/lo`), stopping at the hard limit if there is one, the widening is
//! recorded ([`Widening`]), and Nelder–Mead starts again from the best point
//! in the new box. This repeats up to `max_widenings` times in total, and
//! while the budget allows a new simplex. The sides the best point still
//! touches at the end, hard or not, are listed in [`TuneReport::on_edge`]: a
//! bracketed optimum has it empty. An edge beyond which every run is
//! unstable still widens once: the best point then lies inside the wider
//! box, bracketed by the stability boundary rather than by the box.
//!
//! The tuner is sequential and deterministic: the same space, budget, start
//! and (deterministic) objective give the same report, bit for bit. The
//! objective itself may run many scenarios in parallel.

mod types;

use std::cell::RefCell;
use std::collections::HashMap;

use argmin::core::{CostFunction, Executor};
use argmin::solver::neldermead::NelderMead;

pub use types::{
    Budget, EdgeContact, Evaluation, Param, SearchSpace, Side, TuneError, TuneReport, Widening,
};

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
    let mut restarts = 0;
    loop {
        // The initial simplex, evaluated here so that argmin's `init` (which
        // unwraps the cost) only ever hits the cache.
        let j_before = evaluator.borrow().best_j().unwrap_or(f64::INFINITY);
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
        let mut spent = match result {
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
        // The compass polish from the best point (see the module docs).
        if !spent && budget.polish_step > 0.0 {
            let from = evaluator
                .borrow()
                .best
                .map(|b| evaluator.borrow().history[b].0.clone());
            if let Some(from) = from {
                match polish(&evaluator, &bx, &bx.unit(&from), budget.polish_step) {
                    Ok(()) => {}
                    Err(Abort::Budget) => spent = true,
                    Err(Abort::Objective) => {
                        let e = evaluator.borrow_mut().error.take();
                        return Err(e.unwrap_or_else(|| {
                            TuneError::Optimiser("the objective aborted without an error".into())
                        }));
                    }
                }
            }
        }
        let ev = evaluator.borrow();
        let Some(b) = ev.best else { break };
        let best = ev.history[b].0.clone();
        let improved = ev.history[b].1.j() < j_before;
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
            // A restart that found nothing better would only replay itself.
            if restarts >= budget.restarts || !improved {
                break;
            }
            restarts += 1;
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

/// The first step of the compass polish, as a fraction of the box's log
/// width.
const POLISH_START: f64 = 1.0 / 16.0;

/// Compass search from `u0` on the unit cube: poll `u ± h e_i` axis by axis,
/// move to the first point that lowers `J`, halve `h` after a poll that
/// finds none, stop when `h < h_min`. Unstable points (`J = ∞`) never
/// improve. Errs when the budget is spent or the objective failed.
fn polish<F: FnMut(&[f64]) -> Evaluation>(
    evaluator: &RefCell<Evaluator<F>>,
    bx: &LogBox,
    u0: &[f64],
    h_min: f64,
) -> Result<(), Abort> {
    let mut u = u0.to_vec();
    let mut j = evaluator.borrow_mut().eval(bx.point(&u))?;
    let mut h = POLISH_START.max(h_min);
    while h >= h_min {
        let mut moved = false;
        for i in 0..u.len() {
            for sign in [1.0, -1.0] {
                let mut v = u.clone();
                v[i] = (v[i] + sign * h).clamp(0.0, 1.0);
                if v[i] == u[i] {
                    continue;
                }
                let jv = evaluator.borrow_mut().eval(bx.point(&v))?;
                if jv < j {
                    (u, j) = (v, jv);
                    moved = true;
                    break;
                }
            }
        }
        if !moved {
            h /= 2.0;
        }
    }
    Ok(())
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
