//! The outputs of the comparison study: `report.md` (the design, the
//! tuning, per robot and condition the summaries with intervals, the paired
//! comparisons, the Pareto hypervolumes, the frontier, the model-error
//! sweep and the generated conclusions), `metrics.json` (the whole
//! [`Study`] plus the summaries, pairs and conclusions, with provenance)
//! and the figures. Pure functions of the results except [`figures`].

use std::fmt::Write as _;
use std::path::Path;

use anyhow::Result;
use plot::study::{
    FrontPanel, FrontPoint, FrontSeries, Grid, Interval, IntervalPanel, IntervalSeries,
    Orientation, Status, StudyPanel, write_grid,
};

use crate::compare::analysis::{Ci, Pair, Summary, ci_text, compare_pairs, summarise};
use crate::compare::conclusions::{Conclusions, conclude};
use crate::compare::design::{Condition, Law, Robot};
use crate::compare::results::Study;
use crate::harness::format::{markdown_table, num};

/// The robots of the study, in order.
pub fn robots(s: &Study) -> Vec<Robot> {
    let mut v = Vec::new();
    for c in &s.cells {
        if !v.contains(&c.robot) {
            v.push(c.robot);
        }
    }
    v
}

/// The conditions of `r`, in order.
pub fn conditions(s: &Study, r: Robot) -> Vec<Condition> {
    let mut v = Vec::new();
    for c in s.cells.iter().filter(|c| c.robot == r) {
        if !v.contains(&c.condition) {
            v.push(c.condition);
        }
    }
    v
}

/// Every cell's summary.
pub fn summaries(s: &Study) -> Vec<Summary> {
    s.cells.iter().map(summarise).collect()
}

fn summary_table(sums: &[&Summary]) -> String {
    let rows: Vec<Vec<String>> = sums
        .iter()
        .map(|m| {
            let name = if m.unstable > 0 {
                format!(
                    "{} (**{} of {} unstable**, {} stopped)",
                    m.law.name(),
                    m.unstable,
                    m.runs,
                    m.stopped
                )
            } else {
                m.law.name().into()
            };
            vec![
                name,
                ci_text(&m.rms_e),
                ci_text(&m.rms_e_transient),
                ci_text(&m.effort_g),
                ci_text(&m.effort_dot),
                ci_text(&m.peak_tau),
                num(m.min_margin_ratio),
                ci_text(&m.near_barrier_s),
                format!(
                    "{} ({} runs, {} of them stable)",
                    m.violations, m.runs_violating, m.stable_runs_violating
                ),
                ci_text(&m.saturated),
            ]
        })
        .collect();
    markdown_table(
        &[
            "law",
            "RMS e steady (rad)",
            "RMS e 0–t0 (rad)",
            "∫‖τ−G‖² dt",
            "∫‖τ̇‖² dt",
            "peak |τ| (N·m)",
            "min margin/k_a",
            "near barrier (s)",
            "violations",
            "saturated",
        ],
        &rows,
    )
}

fn pair_table(pairs: &[&Pair]) -> String {
    let rows: Vec<Vec<String>> = pairs
        .iter()
        .map(|p| {
            vec![
                p.law.name().into(),
                format!("{} ({} dropped)", p.n, p.dropped),
                ci_text(&p.difference),
                format!("{:+.1} %", 100.0 * p.relative),
                num(p.p),
                num(p.p_holm),
                format!(
                    "{} (p = {}, ±{})",
                    if p.equivalent {
                        "equivalent"
                    } else {
                        "not shown"
                    },
                    num(p.p_tost),
                    num(p.margin)
                ),
            ]
        })
        .collect();
    markdown_table(
        &[
            "law (x) − iBLF + DCRBF (y)",
            "paired n",
            "mean x − y (rad) [95 % BCa]",
            "relative",
            "Wilcoxon p",
            "Holm p",
            "TOST",
        ],
        &rows,
    )
}

/// `report.md`.
pub fn markdown(s: &Study) -> String {
    let sums = summaries(s);
    let pairs = compare_pairs(s, Law::IblfDcrbf, s.tost_margin);
    let concl = conclude(s, &sums, &pairs);
    let mut o = String::new();
    let sz = &s.sizes;
    let _ = writeln!(o, "# Controller comparison (issue 24)\n");
    let _ = writeln!(
        o,
        "Every number below is measured on the **held-out** scenarios ({} per robot, drawn from the distribution of docs/compare.md, one noise seed each), except the tuning table's J (training scenarios, {} per robot). Runs: {} s (2-link), {} s (Panda); steady window [{}, end] s, transient window [0, {}) s. {} simulations in {:.0} s on {} threads.\n",
        sz.held_out,
        sz.training,
        sz.duration_two_link,
        sz.duration_panda,
        s.window_start,
        s.window_start,
        s.runs,
        s.wall_s,
        s.threads
    );
    let _ = writeln!(o, "## Conclusions (generated from the statistics)\n");
    for line in concl.lines() {
        let _ = writeln!(o, "- {line}");
    }
    let _ = writeln!(o);
    let _ = writeln!(o, "## Tuning\n");
    let (on_edge, soft) = edge_counts(s);
    let widenings: usize = s.tuned.iter().map(|t| t.widenings.len()).sum();
    let _ = writeln!(
        o,
        "Every law: the stats crate's Nelder–Mead on log-scaled parameters, {} evaluations of J = mean over the training scenarios of ½(RMS e steady + RMS e transient) (mean over joints), nominal condition; a point where any training run stops, diverges (mean RMS e > 0.5 rad), is lost (min margin/k_a < −1) or has |e| growing at the end is unstable (J = ∞, never chosen), and a point that would be chosen must pass the same screen with the training references moved within 5 % of k_a. **Tuned cells on an edge: {on_edge} of {} ({soft} on a soft edge, {} on a hard limit). Widenings: {widenings}.**\n",
        sz.budget,
        s.tuned.len(),
        on_edge - soft
    );
    for e in edge_list(s) {
        let _ = writeln!(o, "- on an edge: {e}");
    }
    let _ = writeln!(o);
    let rows: Vec<Vec<String>> = s
        .tuned
        .iter()
        .map(|t| {
            vec![
                t.robot.name().into(),
                t.law.name().into(),
                t.names
                    .iter()
                    .zip(&t.best)
                    .map(|(n, v)| format!("{n} = {}", num(*v)))
                    .collect::<Vec<_>>()
                    .join(", "),
                num(t.j),
                format!("{} ({} unstable)", t.evaluations, t.unstable),
                if t.widenings.is_empty() {
                    "none".into()
                } else {
                    t.widenings.join("; ")
                },
                if t.on_edge.is_empty() {
                    "inside".into()
                } else {
                    t.on_edge.join("; ")
                },
            ]
        })
        .collect();
    o.push_str(&markdown_table(
        &[
            "robot",
            "law",
            "chosen",
            "training J (rad)",
            "evaluations",
            "widenings",
            "edge",
        ],
        &rows,
    ));
    for r in robots(s) {
        for c in conditions(s, r) {
            let _ = writeln!(o, "\n## {} — {}\n", r.name(), c.name());
            let cs: Vec<&Summary> = sums
                .iter()
                .filter(|m| m.robot == r && m.condition == c)
                .collect();
            o.push_str(&summary_table(&cs));
            let ps: Vec<&Pair> = pairs
                .iter()
                .filter(|p| p.robot == r && p.condition == c)
                .collect();
            if !ps.is_empty() {
                let _ = writeln!(
                    o,
                    "\nPaired against iBLF + DCRBF on the same scenarios (steady RMS e; Holm within this table; TOST margin ±{} % of iBLF + DCRBF's mean):\n",
                    100.0 * s.tost_margin
                );
                o.push_str(&pair_table(&ps));
            }
        }
    }
    if !s.pareto.is_empty() {
        let _ = writeln!(
            o,
            "\n## Pareto fronts\n\nEach law's main gain (the first tuned parameter) times {:?} of its tuned value, on the first {} held-out scenarios; error = ½(steady + transient RMS e), effort = ∫‖τ − G(q)‖² dt. Hypervolume in (log10 error, log10 effort) against a reference point common to the robot and condition (larger is better); points with an unstable run are excluded.\n",
            sz.pareto_factors, sz.sweep_scenarios
        );
        let rows: Vec<Vec<String>> = s
            .pareto
            .iter()
            .map(|p| {
                vec![
                    p.robot.name().into(),
                    p.condition.key().into(),
                    p.law.name().into(),
                    num(p.hypervolume),
                    format!("{} of {}", p.front.len(), p.points.len()),
                    p.points.iter().filter(|q| q.unstable).count().to_string(),
                ]
            })
            .collect();
        o.push_str(&markdown_table(
            &[
                "robot",
                "condition",
                "law",
                "hypervolume",
                "front points",
                "unstable points",
            ],
            &rows,
        ));
    }
    if !s.frontier.is_empty() {
        let _ = writeln!(
            o,
            "\n## Sampling-rate and delay frontier\n\nEach law at its *base (shipped) gains* (every factor 1; computed torque ω = 30 rad/s, κ = 0.3), not at its tuned point (a law tuned to the sampled-stability wall has no margin by construction). Its scenarios: the first {} of the sweep's held-out scenarios on which it passes at the base period without delay (the others are listed as failing at the base period). Largest controller period on the 0.5 ms grid in [0.5, 10] ms, and largest measurement delay (samples at the scenario's period, [0, 64]), at which it completes, passes the stability screen and has 0 violations on every one of them (bisection, monotonicity assumed).\n",
            crate::compare::run::FRONTIER_SCENARIOS
        );
        let rows: Vec<Vec<String>> = s
            .frontier
            .iter()
            .map(|f| {
                let list = |v: &[usize]| {
                    if v.is_empty() {
                        "none".to_owned()
                    } else {
                        v.iter()
                            .map(usize::to_string)
                            .collect::<Vec<_>>()
                            .join(", ")
                    }
                };
                let none = f.scenarios.is_empty();
                vec![
                    f.robot.name().into(),
                    f.law.name().into(),
                    if none {
                        "— (fails at the base period)".into()
                    } else {
                        f.max_period_ms.map_or("< 0.5".into(), num)
                    },
                    if none {
                        "—".into()
                    } else {
                        f.max_delay.map_or("none".into(), |d| d.to_string())
                    },
                    list(&f.scenarios),
                    list(&f.failed_at_base),
                ]
            })
            .collect();
        o.push_str(&markdown_table(
            &[
                "robot",
                "law",
                "max period (ms)",
                "max delay (samples)",
                "scenarios",
                "failing at the base period",
            ],
            &rows,
        ));
    }
    if !s.model_error.is_empty() {
        let _ = writeln!(
            o,
            "\n## Model-error sweep\n\nPlant only: an extra payload (fraction of the arm's mass, at the tool) and every link's mass and inertia scaled; the model-based laws keep the nominal model; computed torque's ω retuned at each point on the training scenarios ({} evaluations). Mean steady RMS e [95 % BCa] over the first {} held-out scenarios.\n",
            sz.ct_budget, sz.sweep_scenarios
        );
        let rows: Vec<Vec<String>> = s
            .model_error
            .iter()
            .map(|m| {
                let st: Vec<f64> = m
                    .runs
                    .iter()
                    .filter(|r| r.unstable.is_none())
                    .map(|r| r.rms_e)
                    .collect();
                let un = m.runs.len() - st.len();
                vec![
                    m.robot.name().into(),
                    num(m.payload),
                    num(m.inertia),
                    m.law.name().into(),
                    m.params
                        .iter()
                        .map(|x| num(*x))
                        .collect::<Vec<_>>()
                        .join(", "),
                    ci_text(&Ci::of(&st)),
                    un.to_string(),
                ]
            })
            .collect();
        o.push_str(&markdown_table(
            &[
                "robot",
                "payload",
                "inertia",
                "law",
                "parameters",
                "RMS e (rad)",
                "unstable",
            ],
            &rows,
        ));
    }
    o
}

/// `metrics.json`: provenance, the study, the summaries, the pairs and the
/// conclusions.
///
/// # Errors
/// If serialisation fails.
pub fn metrics_json(s: &Study, models_dir: &Path) -> Result<String> {
    let sums = summaries(s);
    let pairs = compare_pairs(s, Law::IblfDcrbf, s.tost_margin);
    let concl: Conclusions = conclude(s, &sums, &pairs);
    let v = serde_json::json!({
        "provenance": {
            "command": "cargo xtask compare",
            "neurobarrier_version": env!("CARGO_PKG_VERSION"),
            "git_commit": sim::output::git_commit(models_dir),
            "git_dirty": sim::output::git_dirty(models_dir),
            "written_utc": sim::output::utc_now(),
        },
        "study": s,
        "summaries": sums,
        "pairs": pairs,
        "conclusions": concl,
    });
    Ok(serde_json::to_string_pretty(&v)? + "\n")
}

/// The law's fixed colour and marker index (plot's 14-entry palette):
/// the same in every panel and figure.
fn colour(l: Law) -> usize {
    Law::ALL.iter().position(|x| *x == l).unwrap_or(0)
}

/// The status a cell is drawn with: every run stopped → stopped (hollow);
/// some run unstable → unstable (a cross, at the stable runs' mean).
fn status(m: &Summary) -> Status {
    if m.stopped == m.runs {
        Status::Stopped
    } else if m.unstable > 0 {
        Status::Unstable
    } else {
        Status::Completed
    }
}

/// The figures (plot's study module):
/// `compare-<robot>-metrics.{png,svg}`, small multiples of interval bars,
/// one panel per metric (steady and transient RMS e, `∫‖τ − G‖²`, peak
/// `|τ|`, time near the barrier, saturated fraction), the conditions as
/// categories and one colour + marker per law (dodged, no line across
/// conditions; unstable cells as crosses, all-stopped cells hollow); and
/// `compare-<robot>-pareto.{png,svg}`, one panel per swept condition, each
/// law's main-gain sweep as error against effort with its non-dominated
/// staircase (unstable points left out and counted in the legend).
///
/// # Errors
/// If a file cannot be written.
pub fn figures(dir: &Path, s: &Study) -> Result<()> {
    let sums = summaries(s);
    for r in robots(s) {
        let conds = conditions(s, r);
        let categories: Vec<String> = conds.iter().map(|c| c.key().replace('_', " ")).collect();
        type Pick = fn(&Summary) -> Ci;
        let metrics: [(&str, bool, Pick); 6] = [
            ("steady RMS e (rad)", true, |m| m.rms_e),
            ("transient RMS e, 0–t0 (rad)", true, |m| m.rms_e_transient),
            ("∫‖τ − G(q)‖² dt (N²·m²·s)", true, |m| {
                m.effort_g
            }),
            ("peak |τ| (N·m)", true, |m| m.peak_tau),
            ("time within 10 % of the barrier (s)", false, |m| {
                m.near_barrier_s
            }),
            ("saturated fraction", false, |m| m.saturated),
        ];
        let mut panels = Vec::new();
        for (label, log, pick) in metrics {
            let mut series = Vec::new();
            for l in Law::ALL {
                let values: Vec<Interval> = conds
                    .iter()
                    .enumerate()
                    .filter_map(|(k, c)| {
                        let m = sums
                            .iter()
                            .find(|m| m.robot == r && m.condition == *c && m.law == l)?;
                        let v = pick(m);
                        let (lo, hi) = if status(m) == Status::Completed {
                            (v.lo, v.hi)
                        } else {
                            (f64::NAN, f64::NAN)
                        };
                        let finite = v.mean.is_finite() && (!log || v.mean > 0.0);
                        finite.then(|| Interval::new(k, v.mean, lo, hi).with_status(status(m)))
                    })
                    .collect();
                if !values.is_empty() {
                    series.push(IntervalSeries {
                        label: l.name().into(),
                        colour: colour(l),
                        values,
                    });
                }
            }
            panels.push(StudyPanel::Intervals(IntervalPanel {
                title: format!("{label}: mean, 95 % BCa"),
                categories: categories.clone(),
                value_label: label.into(),
                log_value: log,
                orientation: Orientation::Vertical,
                series,
                reference_lines: Vec::new(),
            }));
        }
        let grid = Grid::new(
            format!(
                "{}: held-out scenarios per condition (cross: some run unstable; hollow: every run stopped)",
                r.name()
            ),
            3,
            panels,
        );
        write_grid(dir, &format!("compare-{}-metrics", r.name()), &grid)?;
        let mut panels = Vec::new();
        for c in Condition::ALL {
            let ls: Vec<_> = s
                .pareto
                .iter()
                .filter(|p| p.robot == r && p.condition == c)
                .collect();
            if ls.is_empty() {
                continue;
            }
            let series = ls
                .iter()
                .map(|p| {
                    let un = p.points.iter().filter(|q| q.unstable).count();
                    FrontSeries {
                        label: if un > 0 {
                            format!("{} ({un} unstable)", p.law.name())
                        } else {
                            p.law.name().into()
                        },
                        colour: colour(p.law),
                        points: p
                            .points
                            .iter()
                            .filter(|q| !q.unstable && q.error > 0.0 && q.effort > 0.0)
                            .map(|q| FrontPoint::new(q.error, q.effort))
                            .collect(),
                    }
                })
                .collect();
            panels.push(StudyPanel::Fronts(FrontPanel {
                title: format!("{}: main-gain sweep", c.name()),
                x_label: "½(steady + transient RMS e) (rad)".into(),
                y_label: "∫‖τ − G(q)‖² dt (N²·m²·s)".into(),
                log_x: true,
                log_y: true,
                series,
            }));
        }
        if !panels.is_empty() {
            let grid = Grid::new(format!("{}: error against effort", r.name()), 2, panels);
            write_grid(dir, &format!("compare-{}-pareto", r.name()), &grid)?;
        }
    }
    Ok(())
}

/// `(cells on an edge, cells on a soft edge)`: a cell touching any edge
/// of its final box, and one touching an edge that is not a hard limit
/// (an optimum the tuner did not bracket).
pub fn edge_counts(s: &Study) -> (usize, usize) {
    (
        s.tuned.iter().filter(|t| !t.on_edge.is_empty()).count(),
        s.tuned.iter().filter(|t| t.soft_edges > 0).count(),
    )
}

/// Every tuned cell on an edge, `robot law: edge (why)`.
pub fn edge_list(s: &Study) -> Vec<String> {
    s.tuned
        .iter()
        .filter(|t| !t.on_edge.is_empty())
        .map(|t| {
            format!(
                "{} {}: {}",
                t.robot.name(),
                t.law.name(),
                t.on_edge.join("; ")
            )
        })
        .collect()
}

/// The README's generated summary of the study: one line per sentence,
/// from the study's own statistics (the README's block between
/// `<!-- compare-summary:begin -->` and `<!-- compare-summary:end -->` is
/// these lines, checked by `crates/experiments/tests/readme_summary.rs`
/// against the committed `docs/compare-summary.json`).
pub fn readme_lines(s: &Study, c: &Conclusions) -> Vec<String> {
    let (on_edge, soft) = edge_counts(s);
    let widenings: usize = s.tuned.iter().map(|t| t.widenings.len()).sum();
    let edges = if on_edge == 0 {
        String::new()
    } else {
        let (soft_l, hard_l): (Vec<String>, Vec<String>) = edge_list(s)
            .into_iter()
            .partition(|e| e.contains("soft edge"));
        let list = |v: &[String]| {
            if v.is_empty() {
                String::new()
            } else {
                format!(": {}", v.join("; "))
            }
        };
        format!(
            " ({soft} on a soft edge{}; {} on a hard limit{})",
            list(&soft_l),
            on_edge - soft,
            list(&hard_l)
        )
    };
    let mut v = vec![format!(
        "The study tuned {} laws × robots on {} training scenarios each ({} evaluations per law), {on_edge} tuned cells on an edge{edges}, {widenings} widenings; it measured them on {} held-out scenarios per robot under {} conditions ({} simulations, {:.0} min on {} threads).",
        s.tuned.len(),
        s.sizes.training,
        s.sizes.budget,
        s.sizes.held_out,
        {
            let mut k: Vec<Condition> = Vec::new();
            for x in &s.cells {
                if !k.contains(&x.condition) {
                    k.push(x.condition);
                }
            }
            k.len()
        },
        s.runs,
        s.wall_s / 60.0,
        s.threads
    )];
    for cl in &c.dcrbf_vs_baselines {
        if cl.condition == Condition::Nominal {
            v.push(cl.text.clone());
        }
    }
    for cl in &c.barrier {
        if cl.condition == Condition::Stress || cl.text.starts_with("log-BLF") {
            v.push(cl.text.clone());
        }
    }
    for cl in &c.model_based {
        if cl.condition == Condition::Nominal && cl.text.starts_with("best model-based") {
            v.push(cl.text.clone());
        }
    }
    for r in robots(s) {
        let (mut ct, mut nn, mut none, mut skipped) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for cl in c
            .model_based
            .iter()
            .filter(|x| x.robot == r && x.text.contains("model error"))
        {
            let at = cl
                .text
                .split_once("model error (")
                .and_then(|(_, t)| t.split_once(')'))
                .map_or(String::new(), |(a, _)| a.to_owned());
            if cl
                .text
                .contains("computed torque (ω retuned) tracks better")
            {
                ct.push(at);
            } else if cl.text.contains("iBLF + DCRBF tracks better") {
                nn.push(at);
            } else if cl.text.contains("not compared") {
                skipped.push(at);
            } else {
                none.push(at);
            }
        }
        if ct.len() + nn.len() + none.len() + skipped.len() > 0 {
            let list = |x: &[String]| {
                if x.is_empty() {
                    "none".to_owned()
                } else {
                    x.join("; ")
                }
            };
            v.push(format!(
                "{}, model-error sweep (paired 95 % BCa intervals of CT − DCRBF steady RMS e over the scenarios both completed stably): computed torque with ω retuned tracks better at [{}], iBLF + DCRBF at [{}], no difference shown at [{}], not compared (fewer than {} stable pairs) at [{}].",
                r.name(),
                list(&ct),
                list(&nn),
                list(&none),
                crate::compare::analysis::MIN_PAIRS,
                list(&skipped)
            ));
        }
    }
    v
}

/// `summary.json`: the small record of the study the README's block is
/// checked against (provenance, sizes, tuning outcome, conclusions, the
/// README lines).
///
/// # Errors
/// If serialisation fails.
pub fn summary_json(s: &Study, models_dir: &Path) -> Result<String> {
    let sums = summaries(s);
    let pairs = compare_pairs(s, Law::IblfDcrbf, s.tost_margin);
    let concl = conclude(s, &sums, &pairs);
    let v = serde_json::json!({
        "provenance": {
            "command": "cargo xtask compare",
            "git_commit": sim::output::git_commit(models_dir),
            "git_dirty": sim::output::git_dirty(models_dir),
            "written_utc": sim::output::utc_now(),
        },
        "sizes": s.sizes,
        "runs": s.runs,
        "wall_s": s.wall_s,
        "threads": s.threads,
        "tuned_cells": s.tuned.len(),
        "tuned_cells_on_edge": edge_counts(s).0,
        "tuned_cells_on_soft_edge": edge_counts(s).1,
        "edges": edge_list(s),
        "widenings": s.tuned.iter().map(|t| t.widenings.len()).sum::<usize>(),
        "conclusions": concl.lines(),
        "readme": readme_lines(s, &concl),
    });
    Ok(serde_json::to_string_pretty(&v)? + "\n")
}
