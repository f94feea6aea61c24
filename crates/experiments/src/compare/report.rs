//! The outputs of the comparison study ([`crate::compare`](mod@crate::compare)): `report.md`
//! (one table per robot and condition, the tuned parameters, the regressor
//! scale and a conclusions section whose every sentence is chosen by
//! comparing the measured values, [`conclusions`]), `metrics.json` (the
//! whole [`Comparison`] with provenance) and the figures (tracking error
//! against torque effort per controller; minimum barrier margin per
//! condition). Pure functions of the results except [`figures`], which
//! writes through `plot::log_axis::write_panels` (atomic).

use std::path::Path;

use anyhow::Result;
use plot::log_axis::{Panel, Series, write_panels};

use crate::compare::study::{Comparison, Condition, ControllerId, Entry, Robot};
use crate::harness::format::{markdown_table, num, per_joint};

fn robots(c: &Comparison) -> Vec<Robot> {
    c.durations.iter().map(|(r, _)| *r).collect()
}

fn conditions(c: &Comparison, r: Robot) -> Vec<Condition> {
    let mut v: Vec<Condition> = Vec::new();
    for e in c.entries.iter().filter(|e| e.robot == r) {
        if !v.contains(&e.condition) {
            v.push(e.condition);
        }
    }
    v
}

fn entries(c: &Comparison, r: Robot, k: Condition) -> Vec<&Entry> {
    c.entries
        .iter()
        .filter(|e| e.robot == r && e.condition == k)
        .collect()
}

/// The table of one robot in one condition (held-out seeds).
pub fn condition_table(c: &Comparison, r: Robot, k: Condition) -> String {
    let rows: Vec<Vec<String>> = entries(c, r, k)
        .iter()
        .map(|e| {
            let a = &e.aggregate;
            let stopped = if a.stopped > 0 {
                format!(" ({} of {} stopped)", a.stopped, a.runs)
            } else {
                String::new()
            };
            vec![
                format!("{}{stopped}", e.controller.name()),
                per_joint(&a.rms_e),
                per_joint(&a.max_abs_e),
                a.violations.to_string(),
                per_joint(&a.min_margin),
                per_joint(&a.max_abs_tau),
                num(a.int_tau2),
                num(a.step_ns / 1e3),
                num(a.objective),
            ]
        })
        .collect();
    markdown_table(
        &[
            "controller",
            "RMS e (rad)",
            "max |e| (rad)",
            "violations",
            "min margin (rad)",
            "max |τ| (N·m)",
            "∫Στ² dt (N²m²s)",
            "step (µs, median)",
            "J",
        ],
        &rows,
    )
}

/// The tuned parameters of every entry, with the training objective of
/// every grid point.
pub fn tuning_table(c: &Comparison) -> String {
    let rows: Vec<Vec<String>> = c
        .entries
        .iter()
        .map(|e| {
            vec![
                e.robot.name().into(),
                e.condition.name().into(),
                e.controller.name().into(),
                e.parameters.clone(),
                if e.training_objective.is_empty() {
                    "not tuned".into()
                } else {
                    e.training_objective
                        .iter()
                        .map(|x| num(*x))
                        .collect::<Vec<_>>()
                        .join(", ")
                },
            ]
        })
        .collect();
    markdown_table(
        &[
            "robot",
            "condition",
            "controller",
            "chosen parameters",
            "training J per grid point",
        ],
        &rows,
    )
}

fn rms(e: &Entry) -> f64 {
    if e.aggregate.stopped > 0 {
        f64::INFINITY
    } else {
        e.aggregate.mean_rms_e()
    }
}

/// The conclusions, one sentence per finding, each chosen by comparing the
/// measured values of `c` (so the text cannot drift from the numbers).
pub fn conclusions(c: &Comparison) -> Vec<String> {
    let mut out = Vec::new();
    let get = |r, k, id| c.entry(r, k, id);
    for r in robots(c) {
        for k in conditions(c, r) {
            let es = entries(c, r, k);
            if let Some(best) = es
                .iter()
                .filter(|e| rms(e).is_finite())
                .min_by(|a, b| rms(a).total_cmp(&rms(b)))
            {
                out.push(format!(
                    "{} / {}: the lowest mean RMS e is {}'s, {} rad.",
                    r.name(),
                    k.name(),
                    best.controller.name(),
                    num(rms(best))
                ));
            }
        }
    }
    {
        use crate::compare::study::on_aggressive_edge;
        let tuned: Vec<&Entry> = c
            .entries
            .iter()
            .filter(|e| crate::compare::study::grid(e.controller).len() > 1)
            .collect();
        let edge = tuned
            .iter()
            .filter(|e| on_aggressive_edge(e.controller, &e.tuning))
            .count();
        if edge > 0 {
            out.push(format!(
                "In {edge} of {} tuned (robot, condition, controller) cells the chosen point lies on the grid's \
                 aggressive edge (largest Q or k2, smallest θ, or largest model-based gain): there the grid did not \
                 bracket the optimum, and the tuned rows are what this grid reaches, not the best each law can do.",
                tuned.len()
            ));
        }
    }
    let r = Robot::TwoLink;
    let pg = Condition::PaperGains;
    if let (Some(d), Some(b)) = (
        get(r, pg, ControllerId::IblfDcrbf),
        get(r, pg, ControllerId::IblfRbf),
    ) {
        out.push(format!(
            "2-link, paper gains: the tuned DCRBF's mean RMS e ({} rad) is {} the tuned conventional RBF's ({} rad).",
            num(rms(d)),
            cmp_word(rms(d), rms(b)),
            num(rms(b))
        ));
    }
    if let (Some(d), Some(m), Some(s)) = (
        get(r, pg, ControllerId::IblfDcrbfPaper),
        get(r, pg, ControllerId::IblfRbfMatched),
        c.regressor_scale.as_ref(),
    ) {
        let verdict = if rms(d) < 0.9 * rms(m) {
            "the DCRBF still beats the conventional RBF by more than 10 %"
        } else {
            "the DCRBF does not beat the conventional RBF (less than 10 % apart or worse)"
        };
        out.push(format!(
            "At the paper's Q, θ, with the RBF's gain scaled by the measured regressor scale ‖S′‖²/‖S‖² = {} (Q × r, θ / r), its mean RMS e is {} rad against the DCRBF's {} rad: {verdict} once the regressor scale is matched.",
            num(s.ratio),
            num(rms(m)),
            num(rms(d))
        ));
    }
    for r in robots(c) {
        for k in [Condition::PaperGains, Condition::LowGains] {
            if let (Some(d), Some(n)) = (
                get(r, k, ControllerId::IblfDcrbf),
                get(r, k, ControllerId::IblfNone),
            ) {
                let joints = d
                    .aggregate
                    .rms_e
                    .iter()
                    .zip(&n.aggregate.rms_e)
                    .filter(|(a, b)| a < b)
                    .count();
                out.push(format!(
                    "{} / {}: the tuned DCRBF's RMS e is below the tuned no-network iBLF's on {} of {} joints (mean {} vs {} rad).",
                    r.name(),
                    k.name(),
                    joints,
                    d.aggregate.rms_e.len(),
                    num(rms(d)),
                    num(rms(n))
                ));
            }
        }
        let k = Condition::BarrierStress;
        let es = entries(c, r, k);
        if !es.is_empty() {
            let margin = |e: &Entry| {
                e.aggregate
                    .min_margin
                    .iter()
                    .copied()
                    .fold(f64::INFINITY, f64::min)
            };
            let names = |f: &dyn Fn(&Entry) -> bool| {
                let v: Vec<&str> = es
                    .iter()
                    .filter(|e| f(e))
                    .map(|e| e.controller.name())
                    .collect();
                if v.is_empty() {
                    "none".to_owned()
                } else {
                    v.join(", ")
                }
            };
            let crossed = names(&|e| margin(e) <= 0.0);
            let refused = names(&|e| e.aggregate.stopped > 0);
            let iblf_ok = es
                .iter()
                .filter(|e| e.controller.has_barrier() && e.controller != ControllerId::LogBlfDcrbf)
                .all(|e| e.aggregate.violations == 0 && e.aggregate.stopped == 0);
            out.push(format!(
                "{} / barrier stress: the position crossed k_a under {crossed}; runs stopped by a controller's barrier refusal: {refused}; every iBLF variant {}.",
                r.name(),
                if iblf_ok {
                    "completed with 0 violations"
                } else {
                    "did not complete inside the barrier"
                }
            ));
        }
        let k = Condition::Mismatch;
        if let (Some(ct), Some(d)) = (
            get(r, k, ControllerId::ComputedTorque),
            get(r, k, ControllerId::IblfDcrbf),
        ) {
            out.push(format!(
                "{} / 30 % payload mismatch: computed torque on the nominal model reaches a mean RMS e of {} rad, {} the adaptive iBLF + DCRBF's {} rad.",
                r.name(),
                num(rms(ct)),
                cmp_word(rms(ct), rms(d)),
                num(rms(d))
            ));
        }
    }
    out
}

fn cmp_word(a: f64, b: f64) -> &'static str {
    if a < b {
        "below"
    } else if a > b {
        "above"
    } else {
        "equal to"
    }
}

/// `report.md`.
pub fn markdown(c: &Comparison) -> String {
    let mut s = String::from("# Controller comparison study\n\n");
    s.push_str(
        "Generated by `cargo xtask compare` (design: docs/compare.md). Every number below is \
         measured on the **held-out** seeds; the learning parameters were chosen on the \
         training seeds only.\n\n",
    );
    let dur: Vec<String> = c
        .durations
        .iter()
        .map(|(r, d)| format!("{} {} s", r.name(), num(*d)))
        .collect();
    s.push_str(&format!(
        "- Sizes: {} simulations in {} s wall time on {} threads; durations {}; metrics window from {} s to the end.\n",
        c.runs,
        num(c.wall_s),
        c.threads,
        dur.join(", "),
        num(c.window_start)
    ));
    s.push_str(&format!(
        "- Seeds: training {:?}, held out {:?} (disjoint).\n",
        c.seeds.training().seeds(),
        c.seeds.held_out()
    ));
    s.push_str(&format!(
        "- Objective: J = mean over joints of RMS e (window) + λ ∫Σ τ² dt with λ = {} rad/(N²·m²·s); a run that stops early has J = ∞.\n",
        num(c.effort_penalty)
    ));
    {
        use crate::compare::study::{
            CT_OMEGAS, K2_FACTORS, PD_FACTORS, Q_FACTORS, THETA_FACTORS, set_text,
        };
        s.push_str(&format!(
            "- Grid (training seeds): network controllers Q × {} × θ × {}; laws without a network k2 × {}; \
             computed torque ω ∈ {} rad/s (Kp = ω², Kd = 2ω); PD + gravity f·(Kp, Kd) = f·(k1·k2, k2), \
             f ∈ {}; the matched RBF and the paper's DCRBF are not tuned.\n",
            set_text(&Q_FACTORS),
            set_text(&THETA_FACTORS),
            set_text(&K2_FACTORS),
            set_text(&CT_OMEGAS),
            set_text(&PD_FACTORS)
        ));
    }
    if let Some(r) = &c.regressor_scale {
        s.push_str(&format!(
            "- Regressor scale (2-link, paper settings): ‖S′‖²/‖S‖² = {} over {} samples of the iBLF + DCRBF run (training seed {}); the matched RBF uses Q × {} and θ / {}.\n",
            num(r.ratio),
            r.samples,
            r.seed,
            num(r.ratio),
            num(r.ratio)
        ));
    }
    s.push_str(
        "\nColumns: RMS e is the mean over seeds per joint (j1 / j2 / …) over the window; max |e|, \
         min margin (k_a − |x1 − c|) and max |τ| are extremes over the whole runs and seeds; \
         violations count samples at or past k_a summed over seeds; ∫Στ² dt and the median step \
         time are means over seeds.\n\n## Conclusions\n\n",
    );
    for line in conclusions(c) {
        s.push_str(&format!("- {line}\n"));
    }
    for r in robots(c) {
        for k in conditions(c, r) {
            s.push_str(&format!("\n## {} — {}\n\n", r.name(), k.name()));
            s.push_str(&condition_table(c, r, k));
        }
    }
    s.push_str("\n## Tuned parameters\n\n");
    s.push_str(&tuning_table(c));
    s
}

/// `metrics.json`: the whole comparison plus provenance (command, version,
/// git commit and dirty state of `models_dir`'s repository, time).
///
/// # Errors
/// If serialisation fails.
pub fn metrics_json(c: &Comparison, models_dir: &Path) -> Result<String> {
    let v = serde_json::json!({
        "provenance": {
            "command": "cargo xtask compare",
            "neurobarrier_version": env!("CARGO_PKG_VERSION"),
            "git_commit": sim::output::git_commit(models_dir),
            "git_dirty": sim::output::git_dirty(models_dir),
            "written_utc": sim::output::utc_now(),
        },
        "comparison": c,
    });
    Ok(serde_json::to_string_pretty(&v)? + "\n")
}

/// The figures `compare-<robot>.{png,svg}`: left, mean RMS e against mean
/// ∫Στ² dt, one series per controller (one point per condition); right,
/// the minimum barrier margin (min over joints) per condition index.
///
/// # Errors
/// If a file cannot be written.
pub fn figures(dir: &Path, c: &Comparison) -> Result<()> {
    for r in robots(c) {
        let conds = conditions(c, r);
        let mut effort = Vec::new();
        let mut margin = Vec::new();
        for (i, id) in ControllerId::ALL.iter().enumerate() {
            let es: Vec<&Entry> = c
                .entries
                .iter()
                .filter(|e| e.robot == r && e.controller == *id)
                .collect();
            if es.is_empty() {
                continue;
            }
            effort.push(Series {
                label: id.name().into(),
                colour: i,
                points: es
                    .iter()
                    .map(|e| (e.aggregate.int_tau2, e.aggregate.mean_rms_e()))
                    .collect(),
                hollow: true,
            });
            margin.push(Series {
                label: id.name().into(),
                colour: i,
                points: es
                    .iter()
                    .filter_map(|e| {
                        let k = conds.iter().position(|k| *k == e.condition)?;
                        let m = e
                            .aggregate
                            .min_margin
                            .iter()
                            .copied()
                            .fold(f64::INFINITY, f64::min);
                        Some((k as f64, m))
                    })
                    .collect(),
                hollow: false,
            });
        }
        let names: Vec<String> = conds
            .iter()
            .enumerate()
            .map(|(i, k)| format!("{i} {}", k.short_name()))
            .collect();
        write_panels(
            dir,
            &format!("compare-{}", r.name()),
            &[
                Panel {
                    title: format!("{}: tracking vs torque effort (held-out mean)", r.name()),
                    x_label: "∫Στ² dt (N²·m²·s)".into(),
                    y_label: "mean RMS e (rad)".into(),
                    log_y: true,
                    series: effort,
                    hlines: Vec::new(),
                    integer_x: false,
                    legend: plot::log_axis::LegendCorner::LowerRight,
                },
                Panel {
                    title: format!("{}: min barrier margin per condition", r.name()),
                    x_label: format!("condition ({})", names.join(", ")),
                    y_label: "min k_a − |x1 − c| (rad)".into(),
                    log_y: false,
                    series: margin,
                    hlines: vec![(0.0, "barrier".into())],
                    integer_x: true,
                    legend: plot::log_axis::LegendCorner::UpperLeft,
                },
            ],
        )?;
    }
    Ok(())
}
