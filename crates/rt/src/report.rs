//! The rehearsal's output folder: `report.json` (provenance and every
//! run's figures), `report.md` (the same as tables) and `histogram.{png,svg}`
//! (the step-latency and wake-jitter histograms of every run), written as a
//! whole through [`fileio::staged::StagedDir`] (a failure leaves the previous folder).

use std::path::{Path, PathBuf};

use plot::log_axis::{LegendCorner, Panel, Series, write_panels};
use serde::Serialize;

use crate::error::RtError;
use crate::rehearsal::{RtOptions, RunResult};
use crate::stats::{LogHistogram, Summary};

/// Where and on what a rehearsal ran.
#[derive(Debug, Clone, Serialize)]
pub struct Provenance {
    /// The scenario's `name`.
    pub scenario: String,
    /// The scenario file as given.
    pub scenario_path: PathBuf,
    /// Joints `n`.
    pub dof: usize,
    /// The plant's RK4 step `dt`, s.
    pub plant_dt_s: f64,
    /// The scenario's own controller period, s (the rehearsal runs at its
    /// own period, [`RtOptions::period_s`]).
    pub scenario_controller_period_s: f64,
    /// `neurobarrier-rt`'s version.
    pub version: String,
    /// `git rev-parse HEAD` of the scenario's repository, if any.
    pub git_commit: Option<String>,
    /// Uncommitted changes in it, if known.
    pub git_dirty: Option<bool>,
    /// Host name.
    pub host: String,
    /// Kernel release.
    pub kernel: String,
    /// CPU model.
    pub cpu: String,
    /// CPUs available to the process.
    pub cpus: usize,
    /// Whether the build is optimised (`cfg!(not(debug_assertions))`).
    pub optimised_build: bool,
    /// `"locked"`, the refusal, or `"not requested"`.
    pub mlockall: String,
    /// UTC time the report was written.
    pub written_utc: Option<String>,
}

/// One run with its label.
#[derive(Debug, Clone, Serialize)]
pub struct LabelledRun {
    /// `"no load"` or `"load N"`.
    pub label: String,
    /// The run's figures.
    #[serde(flatten)]
    pub result: RunResult,
}

/// Everything `report.json` holds.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// Where and on what.
    pub provenance: Provenance,
    /// The settings.
    pub options: RtOptions,
    /// The runs, in the order they ran.
    pub runs: Vec<LabelledRun>,
}

impl Report {
    /// One line per failed check (allocations in a loop, a controller
    /// refusal, a diverged plant); empty when every run is clean.
    pub fn failures(&self) -> Vec<String> {
        let mut f = Vec::new();
        for r in &self.runs {
            let (l, x) = (&r.label, &r.result);
            if x.allocations != 0 {
                f.push(format!(
                    "{l}: {} allocation calls in the control loop (must be 0)",
                    x.allocations
                ));
            }
            if x.plant.allocations != 0 {
                f.push(format!(
                    "{l}: {} allocation calls in the plant loop (must be 0)",
                    x.plant.allocations
                ));
            }
            if x.outcome != "completed" {
                f.push(format!("{l}: {}", x.outcome));
            }
            if let Some(d) = &x.plant.diverged {
                f.push(format!("{l}: the plant diverged: {d}"));
            }
        }
        f
    }
}

fn fmt_summary(s: &Option<Summary>) -> [String; 5] {
    match s {
        Some(s) => [s.p50_us, s.p99_us, s.p999_us, s.max_us, s.mean_us].map(|v| format!("{v:.1}")),
        None => std::array::from_fn(|_| "–".to_owned()),
    }
}

/// `report.md`: provenance, one table of latency and jitter per run, the
/// misses, the plant, the allocation check.
pub fn markdown(r: &Report) -> String {
    use std::fmt::Write as _;
    let p = &r.provenance;
    let o = &r.options;
    let mut m = String::new();
    let _ = writeln!(m, "# Real-time rehearsal: {}\n", p.scenario);
    let _ = writeln!(
        m,
        "`{}` ({} joints, plant RK4 at dt = {} ms), controller at {:.0} Hz for {} s per run, \
         control phase {:.0} µs, compute budget {:.0} µs, spin tail {:.0} µs.\n",
        p.scenario_path.display(),
        p.dof,
        p.plant_dt_s * 1e3,
        1.0 / o.period_s,
        o.duration_s,
        o.phase_s * 1e6,
        o.budget_s * 1e6,
        o.spin_s * 1e6,
    );
    let _ = writeln!(
        m,
        "Host `{}` ({}, {} CPUs, kernel {}), {} build, neurobarrier-rt {}, commit {}{}, \
         written {}. mlockall: {}.\n",
        p.host,
        p.cpu,
        p.cpus,
        p.kernel,
        if p.optimised_build {
            "optimised"
        } else {
            "debug (unoptimised)"
        },
        p.version,
        p.git_commit.as_deref().unwrap_or("unknown"),
        if p.git_dirty == Some(true) {
            " (dirty)"
        } else {
            ""
        },
        p.written_utc.as_deref().unwrap_or("unknown"),
        p.mlockall,
    );
    m.push_str("## Step latency and wake-up jitter (µs)\n\n");
    m.push_str(
        "| run | quantity | p50 | p99 | p99.9 | max | mean |\n|---|---|---:|---:|---:|---:|---:|\n",
    );
    for run in &r.runs {
        let x = &run.result;
        for (what, s) in [
            ("step latency", &x.latency),
            ("wake jitter", &x.jitter),
            ("plant wake jitter", &x.plant.wake_jitter),
            ("plant integration", &x.plant.step),
        ] {
            let [a, b, c, d, e] = fmt_summary(s);
            let _ = writeln!(
                m,
                "| {} | {what} | {a} | {b} | {c} | {d} | {e} |",
                run.label
            );
        }
    }
    m.push_str("\n## Cycles, misses, scheduling, allocations\n\n");
    m.push_str(
        "| run | priority (control / plant) | cycles run / scheduled | skipped | deadline misses (1 period) | \
         budget misses | stale states | stale τ | plant RTF | plant late wakes | preemptions (control / plant) | host steal (s) | max abs e (rad) | allocations (control / plant) | outcome |\n\
         |---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n",
    );
    let prio = |p: &crate::sys::Priority| {
        if p.is_fifo() {
            format!("SCHED_FIFO {}", p.priority)
        } else {
            format!("{} (normal)", p.policy)
        }
    };
    for run in &r.runs {
        let x = &run.result;
        let _ = writeln!(
            m,
            "| {} | {} / {} | {} / {} | {} | {} | {} (> {:.0} µs) | {} | {} | {:.6} | {} | {} / {} | {} | {:.2e} | {} / {} | {} |",
            run.label,
            prio(&x.priority),
            prio(&x.plant.priority),
            x.cycles_run,
            x.cycles_scheduled,
            x.cycles_skipped,
            x.deadline_misses,
            x.budget_misses,
            x.budget_us,
            x.stale_states,
            x.stale_taus,
            x.plant.real_time_factor,
            x.plant.late_wakes,
            x.involuntary_switches,
            x.plant.involuntary_switches,
            x.host_steal_s.map_or("–".to_owned(), |s| format!("{s:.2}")),
            x.max_abs_error_rad,
            x.allocations,
            x.plant.allocations,
            x.outcome,
        );
    }
    let refusals: Vec<String> = r
        .runs
        .iter()
        .flat_map(|run| {
            [&run.result.priority, &run.result.plant.priority]
                .into_iter()
                .filter(|p| !p.is_fifo())
                .filter_map(|p| p.refused.clone())
        })
        .collect();
    if let Some(first) = refusals.first() {
        let _ = writeln!(
            m,
            "\n**Not real-time:** SCHED_FIFO was not obtained ({first}); the threads ran at \
             normal priority, so the figures include time-sharing preemption."
        );
    }
    let failures = r.failures();
    if failures.is_empty() {
        m.push_str("\nAll checks passed: every run completed, with 0 allocation calls in both timed loops.\n");
    } else {
        m.push_str("\n**Failed checks:**\n\n");
        for f in failures {
            let _ = writeln!(m, "- {f}");
        }
    }
    m.push_str(
        "\nDefinitions (docs/rt-loop.md): step latency = wake-up to publication of τ; \
         jitter = actual minus scheduled wake-up; deadline miss = a step that ended after the \
         next cycle's scheduled wake-up, or a skipped cycle; stale τ = a plant period \
         integrated under a torque older than the previous state's; preemptions = involuntary context switches \
         of the timed thread; host steal = CPU time the hypervisor gave to other guests during \
         the run (a vCPU that is not running delays every thread on it, whatever its priority).\n",
    );
    m
}

/// The bins of `h` as figure points `(log10 of the bin's geometric centre
/// in µs, count)`.
fn points(h: &LogHistogram) -> Vec<(f64, f64)> {
    h.nonempty_us()
        .into_iter()
        .map(|(lo, hi, c)| ((lo * hi).sqrt().log10(), c as f64))
        .collect()
}

/// Writes `report.json`, `report.md` and the histogram figure into the
/// folder `out`, replacing it as a whole.
///
/// # Errors
/// [`RtError::Io`] if the folder cannot be staged or written,
/// [`RtError::Figure`] if the figure cannot be drawn.
pub fn write(out: &Path, r: &Report) -> Result<(), RtError> {
    let stage = fileio::staged::StagedDir::begin(out)?;
    let json = serde_json::to_string_pretty(r).map_err(|e| RtError::Figure {
        path: out.join("report.json"),
        reason: e.to_string(),
    })?;
    stage.write_file("report.json", json.as_bytes())?;
    stage.write_file("report.md", markdown(r).as_bytes())?;
    let panel = |title: &str, x_label: &str, pick: fn(&RunResult) -> &LogHistogram| Panel {
        title: title.to_owned(),
        x_label: x_label.to_owned(),
        y_label: "cycles per bin (10 bins per decade)".to_owned(),
        log_y: true,
        series: r
            .runs
            .iter()
            .enumerate()
            .map(|(i, run)| Series {
                label: run.label.clone(),
                colour: i,
                points: points(pick(&run.result)),
                hollow: false,
            })
            .collect(),
        hlines: Vec::new(),
        integer_x: false,
        legend: LegendCorner::UpperRight,
    };
    let panels = [
        panel(
            &format!("{}: step latency", r.provenance.scenario),
            "log10(step latency / µs)",
            |x| &x.latency_histogram,
        ),
        panel(
            &format!("{}: wake-up jitter", r.provenance.scenario),
            "log10(wake-up jitter / µs)",
            |x| &x.jitter_histogram,
        ),
    ];
    write_panels(stage.path(), "histogram", &panels).map_err(|e| RtError::Figure {
        path: out.to_path_buf(),
        reason: format!("{e:#}"),
    })?;
    stage.commit()?;
    Ok(())
}
