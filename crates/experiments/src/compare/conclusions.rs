//! The study's conclusions, generated from its statistics ([`conclude`]):
//! the answers to issue 24's three questions, each sentence naming its test
//! and its interval, and a claim made only where the interval supports it
//! (a difference where the paired 95 % BCa interval excludes 0 *and* the
//! Holm-adjusted Wilcoxon p is below 0.05; "alike" only where TOST shows
//! equivalence at 5 % within the stated margin; otherwise the sentence says
//! that neither was shown).

use serde::Serialize;
use stats::ci::bootstrap_paired_difference;

use crate::compare::analysis::{BOOTSTRAP, Ci, MIN_PAIRS, Pair, Summary, ci_text};
use crate::compare::design::{Condition, Law, Robot};
use crate::compare::results::Study;
use crate::harness::format::num;

/// The verdict of one paired comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// The reference law (`y`) has the lower error: interval above 0, Holm p < 0.05.
    ReferenceBetter,
    /// The compared law (`x`) has the lower error: interval below 0, Holm p < 0.05.
    OtherBetter,
    /// TOST shows equivalence within the margin.
    Equivalent,
    /// Neither a difference nor equivalence shown.
    Inconclusive,
}

/// The verdict of `p`.
pub fn verdict(p: &Pair) -> Verdict {
    if p.difference.above_zero() && p.p_holm < 0.05 {
        Verdict::ReferenceBetter
    } else if p.difference.below_zero() && p.p_holm < 0.05 {
        Verdict::OtherBetter
    } else if p.equivalent {
        Verdict::Equivalent
    } else {
        Verdict::Inconclusive
    }
}

/// One generated sentence with the data it rests on.
#[derive(Debug, Clone, Serialize)]
pub struct Claim {
    /// Robot.
    pub robot: Robot,
    /// Condition.
    pub condition: Condition,
    /// The sentence.
    pub text: String,
    /// The verdict (for a paired comparison).
    pub verdict: Option<Verdict>,
}

/// The answers to issue 24's three questions.
#[derive(Debug, Clone, Serialize)]
pub struct Conclusions {
    /// 1. Does the DCRBF beat the leaky integral and the constant-regressor
    ///    network, and by how much?
    pub dcrbf_vs_baselines: Vec<Claim>,
    /// 2. Where does the iBLF's barrier matter?
    pub barrier: Vec<Claim>,
    /// 3. Where do model-based laws win?
    pub model_based: Vec<Claim>,
}

impl Conclusions {
    /// Every sentence, questions in order, each prefixed by its question.
    pub fn lines(&self) -> Vec<String> {
        let mut v = Vec::new();
        for (q, cs) in [
            (
                "Q1 (DCRBF against the leaky integral and the constant regressor)",
                &self.dcrbf_vs_baselines,
            ),
            ("Q2 (where the iBLF's barrier matters)", &self.barrier),
            ("Q3 (where model-based laws win)", &self.model_based),
        ] {
            for c in cs {
                v.push(format!("{q}: {}", c.text));
            }
        }
        v
    }
}

/// The sentence of a paired comparison of `p.law` against `p.reference`.
/// Only runs that passed the stability screen on both sides are paired;
/// the sentence states the pairs `n` and how many scenarios were dropped,
/// and with fewer than [`MIN_PAIRS`] pairs it states no number.
pub fn pair_sentence(p: &Pair) -> String {
    let head = format!("{}, {}:", p.robot.name(), p.condition.name());
    if p.n < MIN_PAIRS {
        return format!(
            "{head} {} and {} are not compared: only {} scenarios completed stably on both sides, {} dropped as stopped, diverged, lost or growing (a paired 95 % BCa interval and a Wilcoxon signed-rank test need at least {MIN_PAIRS} pairs).",
            p.law.name(),
            p.reference.name(),
            p.n,
            p.dropped
        );
    }
    let stats = format!(
        "paired difference of steady RMS e {} − {} = {} rad (95 % BCa, n = {} pairs{}), Wilcoxon signed-rank Holm p = {}; median peak |τ| {} N·m against {} N·m",
        p.law.name(),
        p.reference.name(),
        ci_text(&p.difference),
        p.n,
        dropped_text(p.dropped),
        num(p.p_holm),
        num(p.peak_tau[0]),
        num(p.peak_tau[1])
    );
    match verdict(p) {
        Verdict::ReferenceBetter => format!(
            "{head} {} tracks better than {} by {} % ({stats}).",
            p.reference.name(),
            p.law.name(),
            percent(100.0 * p.relative / (1.0 + p.relative))
        ),
        Verdict::OtherBetter => format!(
            "{head} {} tracks better than {} by {} % ({stats}).",
            p.law.name(),
            p.reference.name(),
            percent(-100.0 * p.relative)
        ),
        Verdict::Equivalent => format!(
            "{head} {} and {} track alike: TOST equivalence within ±{} rad (±{:.0} % of the reference's mean), p = {} ({stats}).",
            p.law.name(),
            p.reference.name(),
            num(p.margin),
            100.0 * p.margin / p.reference_mean,
            num(p.p_tost)
        ),
        Verdict::Inconclusive => format!(
            "{head} no difference between {} and {} is shown, nor equivalence within ±{} rad (TOST p = {}) ({stats}).",
            p.law.name(),
            p.reference.name(),
            num(p.margin),
            num(p.p_tost)
        ),
    }
}

/// A percentage for a sentence: whole percent from 1 % up, two significant
/// digits below (a significant difference of 0.4 % must not read "0 %").
fn percent(x: f64) -> String {
    if x.abs() >= 1.0 {
        format!("{x:.0}")
    } else {
        num(x)
    }
}

/// `, k dropped as unstable on either side` (empty for 0).
fn dropped_text(k: usize) -> String {
    if k == 0 {
        String::new()
    } else {
        format!(", {k} dropped as unstable on either side")
    }
}

fn find(pairs: &[Pair], r: Robot, c: Condition, l: Law) -> Option<&Pair> {
    pairs
        .iter()
        .find(|p| p.robot == r && p.condition == c && p.law == l)
}

fn keys(sums: &[Summary]) -> Vec<(Robot, Condition)> {
    let mut v = Vec::new();
    for s in sums {
        if !v.contains(&(s.robot, s.condition)) {
            v.push((s.robot, s.condition));
        }
    }
    v
}

/// Q2 for one robot and condition: iBLF + DCRBF against backstepping +
/// DCRBF (the same network without a barrier), paired over the scenarios
/// where both runs passed the stability screen (a stopped or diverged
/// run's margin is that of the failure): the paired difference of the
/// fraction of runs with a violation and of the min margin / k_a; the
/// unstable runs of each law are counted beside.
fn barrier_claim(s: &Study, r: Robot, c: Condition) -> Option<Claim> {
    let a = s.cell(r, c, Law::IblfDcrbf)?;
    let b = s.cell(r, c, Law::BacksteppingDcrbf)?;
    let total = a.runs.len().min(b.runs.len());
    let (mut va, mut vb, mut ma, mut mb) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (x, y) in a.runs.iter().zip(&b.runs) {
        if x.unstable.is_none()
            && y.unstable.is_none()
            && x.margin_ratio.is_finite()
            && y.margin_ratio.is_finite()
        {
            va.push(f64::from(u8::from(x.violations > 0)));
            vb.push(f64::from(u8::from(y.violations > 0)));
            ma.push(x.margin_ratio);
            mb.push(y.margin_ratio);
        }
    }
    let n = ma.len();
    let unstable = |runs: &[crate::compare::simulate::RunMetrics]| {
        runs.iter().filter(|m| m.unstable.is_some()).count()
    };
    let (ua, ub) = (unstable(&a.runs), unstable(&b.runs));
    let head = format!("{}, {}:", r.name(), c.name());
    let violators: Vec<String> = s
        .cells
        .iter()
        .filter(|x| x.robot == r && x.condition == c)
        .filter_map(|x| {
            let k = x
                .runs
                .iter()
                .filter(|m| m.unstable.is_none() && m.violations > 0)
                .count();
            (k > 0).then(|| format!("{} {k} of {}", x.law.name(), x.runs.len()))
        })
        .collect();
    let others = if violators.is_empty() {
        "no stable run of any law violates the constraint".to_owned()
    } else {
        format!(
            "laws with stable runs that violate: {}",
            violators.join(", ")
        )
    };
    let screened = format!(
        "runs screened unstable (stopped, diverged, lost or growing): backstepping + DCRBF {ub} of {total}, iBLF + DCRBF {ua} of {total}"
    );
    if n < MIN_PAIRS {
        return Some(Claim {
            robot: r,
            condition: c,
            text: format!(
                "{head} the barrier's effect is not compared: only {n} scenarios completed stably on both sides, {} dropped (a paired 95 % BCa interval needs at least {MIN_PAIRS} pairs); {screened}; {others}.",
                total - n
            ),
            verdict: None,
        });
    }
    let dv: Vec<f64> = vb.iter().zip(&va).map(|(x, y)| x - y).collect();
    let viol = ci_from(bootstrap_paired_difference(&vb, &va, &BOOTSTRAP), &dv);
    let dm: Vec<f64> = ma.iter().zip(&mb).map(|(x, y)| x - y).collect();
    let marg = ci_from(bootstrap_paired_difference(&ma, &mb, &BOOTSTRAP), &dm);
    let (ka, kb) = (
        va.iter().filter(|x| **x > 0.0).count(),
        vb.iter().filter(|x| **x > 0.0).count(),
    );
    let facts = format!(
        "over the {n} scenarios both completed stably ({} dropped): runs with a violation backstepping + DCRBF {kb}, iBLF + DCRBF {ka}, paired difference of the violating fraction backstepping − iBLF {} (95 % BCa, n = {n} pairs); min margin/k_a iBLF − backstepping {} (95 % BCa, n = {n} pairs); {screened}; {others}",
        total - n,
        ci_text(&viol),
        ci_text(&marg),
    );
    let text = if viol.above_zero() {
        format!(
            "{head} the barrier matters: without it the same network violates the constraint in more runs ({facts})."
        )
    } else if marg.above_zero() {
        format!(
            "{head} the barrier keeps the arm further from the constraint, though neither violates more often ({facts})."
        )
    } else if marg.below_zero() {
        format!(
            "{head} the barrier brings no extra margin here; backstepping keeps more ({facts})."
        )
    } else {
        format!("{head} no effect of the barrier is shown ({facts}).")
    };
    Some(Claim {
        robot: r,
        condition: c,
        text,
        verdict: None,
    })
}

fn ci_from(i: Result<stats::ci::Interval, stats::StatsError>, d: &[f64]) -> Ci {
    let mean = d.iter().sum::<f64>() / d.len().max(1) as f64;
    match i {
        Ok(i) => Ci {
            mean: i.estimate,
            lo: i.lo,
            hi: i.hi,
            n: d.len(),
        },
        Err(_) => Ci {
            mean,
            lo: mean,
            hi: mean,
            n: d.len(),
        },
    }
}

/// The model-error sweep's crossover sentence for `r`: at each point,
/// computed torque (retuned) against iBLF + DCRBF, paired over the sweep
/// scenarios.
fn crossover(s: &Study, r: Robot) -> Vec<Claim> {
    let mut out = Vec::new();
    let pts: Vec<(f64, f64)> = {
        let mut v: Vec<(f64, f64)> = Vec::new();
        for m in s.model_error.iter().filter(|m| m.robot == r) {
            if !v.contains(&(m.payload, m.inertia)) {
                v.push((m.payload, m.inertia));
            }
        }
        v
    };
    for (pl, inr) in pts {
        let get = |l: Law| {
            s.model_error
                .iter()
                .find(|m| m.robot == r && m.law == l && m.payload == pl && m.inertia == inr)
        };
        let (Some(ct), Some(nn)) = (get(Law::ComputedTorque), get(Law::IblfDcrbf)) else {
            continue;
        };
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for (a, b) in ct.runs.iter().zip(&nn.runs) {
            if a.unstable.is_none() && b.unstable.is_none() {
                x.push(a.rms_e);
                y.push(b.rms_e);
            }
        }
        let d: Vec<f64> = x.iter().zip(&y).map(|(a, b)| a - b).collect();
        let ci = ci_from(bootstrap_paired_difference(&x, &y, &BOOTSTRAP), &d);
        let unstable = ct.runs.len().min(nn.runs.len()) - x.len();
        if x.len() < MIN_PAIRS {
            out.push(Claim {
                robot: r,
                condition: Condition::Nominal,
                text: format!(
                    "{}, model error (payload {} × arm mass, inertia × {}): computed torque (ω retuned) and iBLF + DCRBF are not compared: only {} scenarios completed stably on both sides, {unstable} dropped (a paired 95 % BCa interval needs at least {MIN_PAIRS} pairs).",
                    r.name(),
                    num(pl),
                    num(inr),
                    x.len()
                ),
                verdict: None,
            });
            continue;
        }
        let what = if ci.below_zero() {
            "computed torque (ω retuned) tracks better than iBLF + DCRBF"
        } else if ci.above_zero() {
            "iBLF + DCRBF tracks better than computed torque (ω retuned)"
        } else {
            "no difference between computed torque (ω retuned) and iBLF + DCRBF is shown"
        };
        out.push(Claim {
            robot: r,
            condition: Condition::Nominal,
            text: format!(
                "{}, model error (payload {} × arm mass, inertia × {}): {what}: paired difference of steady RMS e CT − DCRBF {} rad (95 % BCa, n = {} pairs{}).",
                r.name(),
                num(pl),
                num(inr),
                ci_text(&ci),
                x.len(),
                dropped_text(unstable)
            ),
            verdict: None,
        });
    }
    out
}

/// The conclusions of the study from its summaries and pairs (against
/// iBLF + DCRBF).
pub fn conclude(s: &Study, sums: &[Summary], pairs: &[Pair]) -> Conclusions {
    let mut q1 = Vec::new();
    let mut q2 = Vec::new();
    let mut q3 = Vec::new();
    for (r, c) in keys(sums) {
        for l in [Law::LeakyIntegral, Law::IblfConstant] {
            if let Some(p) = find(pairs, r, c, l) {
                q1.push(Claim {
                    robot: r,
                    condition: c,
                    text: pair_sentence(p),
                    verdict: Some(verdict(p)),
                });
            }
        }
        if let Some(cl) = barrier_claim(s, r, c) {
            q2.push(cl);
        }
        if c == Condition::Nominal
            && let Some(p) = find(pairs, r, c, Law::LogBlfDcrbf)
        {
            q2.push(Claim {
                robot: r,
                condition: c,
                text: format!("log-BLF against iBLF (both + DCRBF): {}", pair_sentence(p)),
                verdict: Some(verdict(p)),
            });
        }
        // the best model-based law of this cell by mean steady RMS e
        let best = [
            Law::ComputedTorque,
            Law::CtIntegral,
            Law::SlotineLi,
            Law::PdGravity,
        ]
        .into_iter()
        .filter_map(|l| find(pairs, r, c, l))
        .filter(|p| p.n >= MIN_PAIRS)
        .min_by(|a, b| a.difference.mean.total_cmp(&b.difference.mean));
        if let Some(p) = best {
            q3.push(Claim {
                robot: r,
                condition: c,
                text: format!("best model-based law by mean: {}", pair_sentence(p)),
                verdict: Some(verdict(p)),
            });
        }
    }
    for r in Robot::ALL {
        q3.extend(crossover(s, r));
    }
    Conclusions {
        dcrbf_vs_baselines: q1,
        barrier: q2,
        model_based: q3,
    }
}
