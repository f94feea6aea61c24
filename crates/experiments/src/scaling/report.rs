//! The scaling study's outputs: `scaling.md`, the `--json`
//! line ([`json_line`]), the machine notes and `scaling.{png,svg}`.

use plot::log_axis::{Panel, Series, write_panels};
use serde::Serialize;
use std::path::Path;

use crate::scaling::types::{D, Entry, LEVELS, Network, find};

/// One forward-dynamics call (ABA) on the `n`-joint chain, measured in this
/// run: a quarter of the plant's RK4 step (four ABAs plus a few vector
/// operations), ns. The yardstick of the step's cost; Pinocchio is not timed
/// here (a figure from another run is no comparison, docs/performance.md).
pub(crate) fn aba_ns(entries: &[Entry], n: usize) -> Option<f64> {
    find(entries, n, Network::Dcrbf)
        .and_then(|e| e.plant_step_ns)
        .map(|t| t / 4.0)
}

/// The exact shape of one element of the `--json` line.
#[derive(Serialize)]
struct JsonRow<'a> {
    dof: usize,
    network: Network,
    nodes: u128,
    weights: u128,
    bytes: u128,
    step_ns: Option<f64>,
    infeasible: Option<&'a str>,
}

/// The `--json` line: the entries with exactly the keys of issue 6.
pub fn json_line(entries: &[Entry]) -> anyhow::Result<String> {
    let rows: Vec<JsonRow<'_>> = entries
        .iter()
        .map(|e| JsonRow {
            dof: e.dof,
            network: e.network,
            nodes: e.nodes,
            weights: e.weights,
            bytes: e.bytes,
            step_ns: e.step_ns,
            infeasible: e.infeasible.as_deref(),
        })
        .collect();
    Ok(serde_json::to_string(&rows)?)
}

/// `1234567` → `"1.23 MB"` (decimal units, B … EB).
pub fn human_bytes(b: u128) -> String {
    const U: [&str; 7] = ["B", "kB", "MB", "GB", "TB", "PB", "EB"];
    let mut v = b as f64;
    let mut u = 0;
    while v >= 1000.0 && u + 1 < U.len() {
        v /= 1000.0;
        u += 1;
    }
    if u == 0 {
        format!("{b} B")
    } else {
        format!("{v:.3} {}", U[u])
    }
}

pub(crate) fn fmt_rtf(r: Option<f64>) -> String {
    match r {
        None => "—".into(),
        Some(r) if r < 10.0 => format!("{r:.2}×"),
        Some(r) => format!("{r:.0}×"),
    }
}

pub(crate) fn fmt_ns(ns: Option<f64>) -> String {
    match ns {
        None => "—".into(),
        Some(v) if v < 1e3 => format!("{v:.0} ns"),
        Some(v) if v < 1e6 => format!("{:.2} µs", v / 1e3),
        Some(v) if v < 1e9 => format!("{:.2} ms", v / 1e6),
        Some(v) => format!("{:.2} s", v / 1e9),
    }
}

/// CPU, core count and build notes for the report.
pub(crate) fn machine_notes() -> serde_json::Value {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into());
    let cores = std::thread::available_parallelism().map_or(0, |c| c.get());
    serde_json::json!({
        "cpu": cpu,
        "available_parallelism": cores,
        "os": std::env::consts::OS,
        "arch": std::env::consts::ARCH,
        "profile": if cfg!(debug_assertions) { "debug" } else { "release" },
    })
}

/// The Markdown report: the table, the ratio per n and the speed goals.
pub(crate) fn markdown(
    entries: &[Entry],
    chain: &str,
    machine: &serde_json::Value,
    normalise: bool,
) -> String {
    let mut s = String::from("# DCRBF vs conventional RBF: scaling with the number of joints\n\n");
    s += &format!(
        "Grid: m = {} levels per input, d = {D} inputs per joint; outputs = n; DCRBF regressor normalised: {normalise}.\n\
         Step = `IblfController::compute` + `adapt` (median over repetitions). RTF = simulated / wall time of the closed loop \
         (sim's `Simulation`: RK4 at 1 ms, controller at 1 kHz, trace and metrics) on the {chain}.\n\
         Machine: {}, {} hardware threads, {} profile.\n\n",
        LEVELS.len(),
        machine["cpu"].as_str().unwrap_or("?"),
        machine["available_parallelism"],
        machine["profile"].as_str().unwrap_or("?"),
    );
    s += "| n | network | nodes | weights | bytes | step (median) | of which regressor | RBF/DCRBF step | plant RK4 step | RTF | note |\n";
    s += "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for e in entries {
        let ratio = match (
            e.network,
            find(entries, e.dof, Network::Dcrbf).and_then(|d| d.step_ns),
        ) {
            (Network::Rbf, Some(d)) => e
                .step_ns
                .map_or_else(|| "—".into(), |r| format!("{:.1}", r / d)),
            _ => String::new(),
        };
        let note = e
            .infeasible
            .clone()
            .or_else(|| e.rtf_note.clone())
            .unwrap_or_default();
        s += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            e.dof,
            match e.network {
                Network::Dcrbf => "DCRBF",
                Network::Rbf => "RBF",
            },
            e.nodes,
            e.weights,
            human_bytes(e.bytes),
            fmt_ns(e.step_ns),
            fmt_ns(e.regressor_ns),
            ratio,
            fmt_ns(e.plant_step_ns),
            fmt_rtf(e.rtf),
            note.replace('|', "\\|"),
        );
    }
    s += "\n## Speed goals (issue 6)\n\n";
    let dc = |n| find(entries, n, Network::Dcrbf).and_then(|e| e.step_ns);
    let rb = |n| find(entries, n, Network::Rbf).and_then(|e| e.step_ns);
    let verdict = |ok: bool| if ok { "met" } else { "NOT met" };
    if let (Some(d7), Some(a7)) = (dc(7), aba_ns(entries, 7)) {
        s += &format!(
            "- DCRBF control step, 7 joints: {} against {} for one robot-model ABA on the same chain \
             (a quarter of the plant's RK4 step, measured in this run): {:.2} ABAs. The same-run \
             ratios of issue 15 are `cargo xtask bench-step`'s (docs/performance.md).\n",
            fmt_ns(Some(d7)),
            fmt_ns(Some(a7)),
            d7 / a7
        );
    }
    for (n, goal) in [(2, 8.0), (3, 100.0)] {
        if let (Some(d), Some(r)) = (dc(n), rb(n)) {
            s += &format!(
                "- Conventional/DCRBF step-cost ratio at n = {n}: {:.1} (goal ≥ {goal}) — {}.\n",
                r / d,
                verdict(r / d >= goal)
            );
        }
    }
    if let Some(r) = find(entries, 7, Network::Dcrbf).and_then(|e| e.rtf) {
        s += &format!(
            "- 7-DOF closed loop (DCRBF): {r:.0}× real time (goal ≥ 100×) — {}.\n",
            verdict(r >= 100.0)
        );
    }
    s
}

/// Writes `scaling.{png,svg}` into `dir`: step time and RTF against n.
pub(crate) fn plot(dir: &Path, entries: &[Entry]) -> anyhow::Result<()> {
    let pts = |net: Network, f: &dyn Fn(&Entry) -> Option<f64>, built: bool| -> Vec<(f64, f64)> {
        entries
            .iter()
            .filter(|e| e.network == net && (e.infeasible.is_none()) == built)
            .filter_map(|e| f(e).map(|y| (e.dof as f64, y)))
            .collect()
    };
    let bytes = |e: &Entry| Some(e.bytes as f64);
    let step = |e: &Entry| e.step_ns;
    let mem = Panel {
        title: "Memory: weights + regressor".into(),
        x_label: "joints n".into(),
        y_label: "bytes".into(),
        log_y: true,
        series: vec![
            Series {
                label: "DCRBF".into(),
                colour: 0,
                points: pts(Network::Dcrbf, &bytes, true),
                hollow: false,
            },
            Series {
                label: "conventional RBF".into(),
                colour: 1,
                points: pts(Network::Rbf, &bytes, true),
                hollow: false,
            },
            Series {
                label: "conventional RBF (not allocated)".into(),
                colour: 1,
                points: pts(Network::Rbf, &bytes, false),
                hollow: true,
            },
        ],
        hlines: vec![],
        integer_x: true,
        legend: Default::default(),
    };
    let time = Panel {
        title: "Median control step (compute + adapt)".into(),
        x_label: "joints n".into(),
        y_label: "ns".into(),
        log_y: true,
        series: vec![
            Series {
                label: "DCRBF".into(),
                colour: 0,
                points: pts(Network::Dcrbf, &step, true),
                hollow: false,
            },
            Series {
                label: "conventional RBF".into(),
                colour: 1,
                points: pts(Network::Rbf, &step, true),
                hollow: false,
            },
        ],
        hlines: aba_ns(entries, 7)
            .map(|a| (a, "robot-model ABA, 7-DOF (this run)".into()))
            .into_iter()
            .collect(),
        integer_x: true,
        legend: Default::default(),
    };
    write_panels(dir, "scaling", &[mem, time])
}
