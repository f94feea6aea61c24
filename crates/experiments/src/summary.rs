//! One-line and few-line descriptions of a run for terminals, figure
//! footers and reports: [`describe`], [`provenance_line`], [`summary`].

use std::path::Path;

use sim::{Metrics, Scenario};

use crate::harness::format::{num, outcome_text, per_joint};

/// `DCRBF (32 nodes) + iBLF` style description of a run.
pub fn describe(m: &Metrics) -> String {
    // control's names: `iblf`, `log-blf`, `backstepping`, with `-no-nn`
    // appended when the network is off.
    let base = m.controller.trim_end_matches("-no-nn").replace('-', "_");
    let law = match base.as_str() {
        "iblf" => "iBLF",
        "log_blf" => "log-BLF",
        "backstepping" => "backstepping",
        _ => m.controller.as_str(),
    };
    match m.network.as_str() {
        "none" => format!("{law}, no network"),
        "dcrbf" => format!("DCRBF ({} nodes) + {law}", m.nodes),
        "rbf" => format!("conventional RBF ({} nodes) + {law}", m.nodes),
        other => format!("{other} ({} nodes) + {law}", m.nodes),
    }
}

/// Footer line: scenario, seed, version, commit.
pub fn provenance_line(s: &Scenario) -> String {
    let p = sim::Provenance::of(s);
    let file = Path::new(&p.scenario_source)
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_else(|| p.scenario_source.clone());
    let commit = p
        .git_commit
        .as_deref()
        .map(|c| &c[..c.len().min(10)])
        .unwrap_or("unknown");
    format!(
        "neurobarrier {} · commit {commit} · scenario {file} · seed {}",
        p.neurobarrier_version, p.seed
    )
}

/// A few lines of metrics for the terminal.
pub fn summary(m: &Metrics) -> String {
    let w = format!("{}–{} s", m.window[0], m.window[1]);
    let rows = [
        ("joints".to_owned(), m.joints.join(" / ")),
        (format!("RMS e, {w} (rad)"), per_joint(&m.rms_e_window)),
        (
            format!("max |e|, {w} (rad)"),
            per_joint(&m.max_abs_e_window),
        ),
        (format!("RMS z, {w} (rad/s)"), per_joint(&m.rms_z_window)),
        (
            if m.barrier_centre.iter().any(|&c| c != 0.0) {
                "min k_a − |x1 − c| (rad)".to_owned()
            } else {
                "min k_a − |x1| (rad)".to_owned()
            },
            per_joint(&m.min_barrier_margin),
        ),
        ("violations (samples)".to_owned(), m.violations.to_string()),
        ("max |τ| (N·m)".to_owned(), per_joint(&m.max_abs_tau)),
        (
            "step time median/p90 (µs)".to_owned(),
            format!(
                "{} / {}",
                num(m.step_time_ns_median / 1e3),
                num(m.step_time_ns_p90 / 1e3)
            ),
        ),
        (
            "wall time (s)".to_owned(),
            format!(
                "{} (× {} real time)",
                num(m.wall_time_s),
                num(m.real_time_factor)
            ),
        ),
    ];
    let width = rows
        .iter()
        .map(|(k, _)| k.chars().count())
        .max()
        .unwrap_or(0);
    let mut s = format!("{} — {}: {}\n", m.scenario, describe(m), outcome_text(m));
    for (k, v) in rows {
        let pad = width - k.chars().count();
        s.push_str(&format!("  {k}{}  {v}\n", " ".repeat(pad)));
    }
    s
}
