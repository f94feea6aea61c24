//! The study's statistics, all from the stats crate: per cell the means
//! with BCa bootstrap 95 % intervals over the held-out scenarios
//! ([`summarise`]); paired comparisons on the same scenarios against a
//! reference law (paired bootstrap interval of the difference, Wilcoxon
//! signed-rank, Holm over the robot and condition's family, TOST with the
//! study's margin: [`compare_pairs`]); the Pareto fronts and their
//! hypervolumes ([`fill_pareto`]).
//!
//! Intervals are over the scenarios whose runs passed the stability
//! screen; a cell with an unstable run says how many (its interval is of
//! the stable ones, and a paired comparison uses the scenarios where both
//! laws are stable).

use serde::Serialize;
use stats::ci::{Bootstrap, Interval, Method, bootstrap_mean, bootstrap_paired_difference};
use stats::pareto::{Point, hypervolume, pareto_front};
use stats::tests::{WilcoxonMethod, holm, tost_paired, wilcoxon};

use crate::compare::design::{Condition, Law, Robot};
use crate::compare::results::{Cell, ParetoLaw, ParetoPoint, Study};
use crate::compare::simulate::RunMetrics;
use crate::harness::format::num;
use crate::harness::timing::median;

/// The bootstrap's settings: 4000 resamples, 95 %, BCa, seed 24.
pub const BOOTSTRAP: Bootstrap = Bootstrap {
    resamples: 4000,
    level: 0.95,
    seed: 24,
    method: Method::Bca,
};

/// A mean and its 95 % interval; a degenerate interval (`lo = hi = mean`)
/// when the sample has no spread (e.g. every violation count 0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Ci {
    /// The mean.
    pub mean: f64,
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
    /// Values the mean is over.
    pub n: usize,
}

impl Ci {
    /// The BCa interval of the mean of `v` (NaN for an empty sample).
    pub fn of(v: &[f64]) -> Self {
        let n = v.len();
        if n == 0 {
            return Self {
                mean: f64::NAN,
                lo: f64::NAN,
                hi: f64::NAN,
                n,
            };
        }
        let mean = v.iter().sum::<f64>() / n as f64;
        match bootstrap_mean(v, &BOOTSTRAP) {
            Ok(Interval { lo, hi, .. }) => Self { mean, lo, hi, n },
            Err(_) => Self {
                mean,
                lo: mean,
                hi: mean,
                n,
            },
        }
    }

    fn from_interval(i: Result<Interval, stats::StatsError>, v: &[f64]) -> Self {
        let n = v.len();
        let mean = v.iter().sum::<f64>() / n.max(1) as f64;
        match i {
            Ok(i) => Self {
                mean: i.estimate,
                lo: i.lo,
                hi: i.hi,
                n,
            },
            Err(_) => Self {
                mean,
                lo: mean,
                hi: mean,
                n,
            },
        }
    }

    /// True when the interval lies below 0.
    pub fn below_zero(&self) -> bool {
        self.hi < 0.0
    }

    /// True when the interval lies above 0.
    pub fn above_zero(&self) -> bool {
        self.lo > 0.0
    }
}

/// `mean [lo, hi]`.
pub fn ci_text(c: &Ci) -> String {
    if !c.mean.is_finite() {
        return "—".into();
    }
    format!("{} [{}, {}]", num(c.mean), num(c.lo), num(c.hi))
}

/// A cell's summary over its held-out scenarios.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Robot.
    pub robot: Robot,
    /// Condition.
    pub condition: Condition,
    /// Law.
    pub law: Law,
    /// Runs.
    pub runs: usize,
    /// Runs the stability screen rejected (stopped, diverged, growing).
    pub unstable: usize,
    /// Runs that stopped early (a subset of `unstable`).
    pub stopped: usize,
    /// Steady-window RMS e (rad), stable runs.
    pub rms_e: Ci,
    /// Transient-window RMS e (rad), stable runs.
    pub rms_e_transient: Ci,
    /// `∫‖τ − G‖² dt` (N²·m²·s), stable runs.
    pub effort_g: Ci,
    /// `∫‖τ̇‖² dt` (N²·m²/s), stable runs.
    pub effort_dot: Ci,
    /// Peak `|τ|` (N·m), stable runs.
    pub peak_tau: Ci,
    /// min over the stable runs of margin / `k_a` (a run that stopped,
    /// diverged or grew is left out: its margin is that of a failure, not
    /// of the law; NaN when no run is stable).
    pub min_margin_ratio: f64,
    /// Mean time within 10 % of the barrier (s), stable runs.
    pub near_barrier_s: Ci,
    /// Total violation samples, every run (an unstable run's included).
    pub violations: u64,
    /// Runs with some violation, every run (an unstable run's included).
    pub runs_violating: usize,
    /// Stable runs with some violation: a barrier crossing of a law that
    /// kept control, not the end of a run that diverged.
    pub stable_runs_violating: usize,
    /// Mean saturated fraction, stable runs.
    pub saturated: Ci,
}

fn stable(runs: &[RunMetrics]) -> Vec<&RunMetrics> {
    runs.iter().filter(|r| r.unstable.is_none()).collect()
}

/// The summary of one cell.
pub fn summarise(c: &Cell) -> Summary {
    let s = stable(&c.runs);
    let of = |f: fn(&RunMetrics) -> f64| Ci::of(&s.iter().map(|r| f(r)).collect::<Vec<_>>());
    Summary {
        robot: c.robot,
        condition: c.condition,
        law: c.law,
        runs: c.runs.len(),
        unstable: c.runs.len() - s.len(),
        stopped: c.runs.iter().filter(|r| !r.completed).count(),
        rms_e: of(|r| r.rms_e),
        rms_e_transient: of(|r| r.rms_e_transient),
        effort_g: of(|r| r.effort_g),
        effort_dot: of(|r| r.effort_dot),
        peak_tau: of(|r| r.peak_tau),
        min_margin_ratio: {
            let m = s
                .iter()
                .map(|r| r.margin_ratio)
                .filter(|x| x.is_finite())
                .fold(f64::INFINITY, f64::min);
            if m.is_finite() { m } else { f64::NAN }
        },
        near_barrier_s: of(|r| r.near_barrier_s),
        violations: c.runs.iter().map(|r| r.violations).sum(),
        runs_violating: c.runs.iter().filter(|r| r.violations > 0).count(),
        stable_runs_violating: s.iter().filter(|r| r.violations > 0).count(),
        saturated: of(|r| r.saturated),
    }
}

/// Fewest pairs (scenarios where both runs passed the stability screen)
/// a paired comparison is made on; with fewer, its sentence says so and
/// states no number.
pub const MIN_PAIRS: usize = 3;

/// A paired comparison of `law` against `reference` on the same scenarios.
#[derive(Debug, Clone, Serialize)]
pub struct Pair {
    /// Robot.
    pub robot: Robot,
    /// Condition.
    pub condition: Condition,
    /// The reference law (`y`).
    pub reference: Law,
    /// The compared law (`x`).
    pub law: Law,
    /// Scenarios where both passed the stability screen (the pairs).
    pub n: usize,
    /// Scenarios dropped because either run stopped, diverged or grew.
    pub dropped: usize,
    /// Mean of `x − y` of the steady RMS e (rad) with its paired BCa 95 % interval.
    pub difference: Ci,
    /// The reference's mean steady RMS e over the paired scenarios (rad).
    pub reference_mean: f64,
    /// The same relative to the reference's mean (`x/y − 1` of the means).
    pub relative: f64,
    /// Wilcoxon signed-rank two-sided p.
    pub p: f64,
    /// Holm-adjusted p over the robot and condition's family.
    pub p_holm: f64,
    /// TOST margin (rad): the study's relative margin × the reference's mean.
    pub margin: f64,
    /// TOST p (the larger one-sided p).
    pub p_tost: f64,
    /// True when TOST shows equivalence at 5 %.
    pub equivalent: bool,
    /// Median over the paired scenarios of each run's peak `|τ|` (N·m, the
    /// largest over joints and time): `[law, reference]`. The objective is
    /// error-only (effort is traded on the Pareto fronts), so a sentence
    /// that one law tracks better states what torque it took.
    #[serde(default)]
    pub peak_tau: [f64; 2],
}

/// Paired comparisons against `reference` of every other law in each robot
/// and condition, Holm-adjusted within the robot and condition.
pub fn compare_pairs(study: &Study, reference: Law, margin: f64) -> Vec<Pair> {
    let mut out = Vec::new();
    let mut keys: Vec<(Robot, Condition)> = Vec::new();
    for c in &study.cells {
        if !keys.contains(&(c.robot, c.condition)) {
            keys.push((c.robot, c.condition));
        }
    }
    for (robot, cond) in keys {
        let Some(refc) = study.cell(robot, cond, reference) else {
            continue;
        };
        let mut family = Vec::new();
        for c in study
            .cells
            .iter()
            .filter(|c| c.robot == robot && c.condition == cond && c.law != reference)
        {
            let (mut x, mut y) = (Vec::new(), Vec::new());
            let (mut tx, mut ty) = (Vec::new(), Vec::new());
            for (a, b) in c.runs.iter().zip(&refc.runs) {
                if a.unstable.is_none() && b.unstable.is_none() {
                    x.push(a.rms_e);
                    y.push(b.rms_e);
                    tx.push(a.peak_tau);
                    ty.push(b.peak_tau);
                }
            }
            let peak_tau = [median(&mut tx), median(&mut ty)];
            let n = x.len();
            let dropped = c.runs.len().min(refc.runs.len()) - n;
            if n < MIN_PAIRS {
                // too few pairs for an interval or a test: no numbers
                family.push(Pair {
                    robot,
                    condition: cond,
                    reference,
                    law: c.law,
                    n,
                    dropped,
                    difference: Ci::of(&[]),
                    reference_mean: f64::NAN,
                    relative: f64::NAN,
                    p: f64::NAN,
                    p_holm: f64::NAN,
                    margin: f64::NAN,
                    p_tost: f64::NAN,
                    equivalent: false,
                    peak_tau,
                });
                continue;
            }
            let ym = y.iter().sum::<f64>() / n as f64;
            let xm = x.iter().sum::<f64>() / n as f64;
            let d: Vec<f64> = x.iter().zip(&y).map(|(a, b)| a - b).collect();
            let difference = Ci::from_interval(bootstrap_paired_difference(&x, &y, &BOOTSTRAP), &d);
            let p = wilcoxon(&x, &y, WilcoxonMethod::Auto, true).map_or(f64::NAN, |w| w.p);
            let m = margin * ym;
            let (p_tost, equivalent) =
                tost_paired(&x, &y, m, 0.05).map_or((f64::NAN, false), |t| (t.p, t.equivalent));
            family.push(Pair {
                robot,
                condition: cond,
                reference,
                law: c.law,
                n,
                dropped,
                difference,
                reference_mean: ym,
                relative: xm / ym - 1.0,
                p,
                p_holm: f64::NAN,
                margin: m,
                p_tost,
                equivalent,
                peak_tau,
            });
        }
        let ps: Vec<f64> = family
            .iter()
            .map(|f| if f.p.is_finite() { f.p } else { 1.0 })
            .collect();
        if let Ok(adj) = holm(&ps) {
            for (f, a) in family.iter_mut().zip(adj) {
                f.p_holm = a;
            }
        }
        out.extend(family);
    }
    out
}

/// Fills every Pareto sweep's front and hypervolume: the front of its
/// stable points; the hypervolume in `(log10 error, log10 effort)` against
/// the reference point `(max + 0.1, max + 0.1)` over every stable point of
/// the same robot and condition (a common reference, so the values compare).
pub fn fill_pareto(pareto: &mut [ParetoLaw]) {
    let log = |p: &ParetoPoint| Point::new(p.error.log10(), p.effort.max(1e-300).log10());
    let mut groups: Vec<(Robot, Condition)> = Vec::new();
    for p in pareto.iter() {
        if !groups.contains(&(p.robot, p.condition)) {
            groups.push((p.robot, p.condition));
        }
    }
    for (r, c) in groups {
        let (mut me, mut mw) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
        for l in pareto.iter().filter(|l| l.robot == r && l.condition == c) {
            for p in l
                .points
                .iter()
                .filter(|p| !p.unstable && p.error.is_finite() && p.effort.is_finite())
            {
                let q = log(p);
                me = me.max(q.error);
                mw = mw.max(q.effort);
            }
        }
        let reference = Point::new(me + 0.1, mw + 0.1);
        for l in pareto
            .iter_mut()
            .filter(|l| l.robot == r && l.condition == c)
        {
            let pts: Vec<Point> = l
                .points
                .iter()
                .map(|p| {
                    if p.unstable {
                        Point::new(f64::NAN, f64::NAN)
                    } else {
                        log(p)
                    }
                })
                .collect();
            l.front = pareto_front(&pts);
            let front: Vec<Point> = l.front.iter().map(|&i| pts[i]).collect();
            l.hypervolume = if front.is_empty() || !reference.error.is_finite() {
                0.0
            } else {
                hypervolume(&front, reference).unwrap_or(f64::NAN)
            };
        }
    }
}
