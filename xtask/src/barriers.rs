//! `cargo xtask barriers [--out docs/img] [--table docs/barriers-table.md]`:
//! issue 28's figures and table. Runs the three shipped moving-barrier
//! scenarios in full (`models/xia2019-2link/asymmetric-narrowing.toml`,
//! `models/xia2019-2link/prescribed-performance.toml`,
//! `models/panda/panda-workspace-band.toml`) and draws each constrained
//! joint's state against its moving bounds (the bounds evaluated from the
//! scenario's own profiles at the trace times; for the prescribed-
//! performance run the error `e` against the funnel `±ρ(t)`), then runs
//! every barrier form on the asymmetric-narrowing scenario and prints the
//! table (RMS e, min margin to the nearer moving bound, violations, max |τ|)
//! as Markdown. Fails unless every shipped run completes with 0 violations.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow};
use plot::{Figure, Mark, Panel, Series, Stroke, palette};
use sim::{Scenario, Signal};

/// Arguments of `barriers`.
#[derive(clap::Args)]
pub struct Args {
    /// Directory of the figures (`barrier-<scenario>.png` / `.svg`).
    #[arg(long, default_value = "docs/img")]
    pub out: PathBuf,
    /// Also write the table (Markdown) to this file.
    #[arg(long)]
    pub table: Option<PathBuf>,
}

const SCENARIOS: [&str; 3] = [
    "models/xia2019-2link/asymmetric-narrowing.toml",
    "models/xia2019-2link/prescribed-performance.toml",
    "models/panda/panda-workspace-band.toml",
];

/// Runs `barriers`.
pub fn run(args: Args) -> Result<()> {
    std::fs::create_dir_all(&args.out).with_context(|| args.out.display().to_string())?;
    for path in SCENARIOS {
        let s = Scenario::from_file(Path::new(path)).map_err(|e| anyhow!("{e}"))?;
        let out = sim::run(&s)?;
        let m = &out.metrics;
        println!(
            "{path}: {:?}, violations {}, min margin {:?} rad",
            out.outcome, m.violations, m.min_barrier_margin
        );
        // the closed-loop claim of the shipped files, at full length
        if !matches!(out.outcome, sim::Outcome::Completed) || m.violations != 0 {
            anyhow::bail!(
                "{path}: expected a completed run with 0 violations, got {:?} with {}",
                out.outcome,
                m.violations
            );
        }
        let fig = figure(&s, &out)?;
        let files = plot::render(&fig, &args.out, &format!("barrier-{}", s.name()))?;
        for f in files {
            println!("  wrote {}", f.display());
        }
    }
    let table = forms_table(Path::new(SCENARIOS[0]))?;
    println!("\n{table}");
    if let Some(t) = &args.table {
        plot::atomic::write(t, table.as_bytes())?;
        println!("wrote {}", t.display());
    }
    Ok(())
}

/// The joints whose bounds `[barrier]` lists, in model order.
fn constrained(s: &Scenario) -> Vec<usize> {
    let names = s.joint_names();
    let cfg = s.config().barrier.as_ref();
    (0..names.len())
        .filter(|&i| cfg.is_some_and(|b| b.joints.iter().any(|j| j.joint == names[i])))
        .collect()
}

fn figure(s: &Scenario, out: &sim::RunOutput) -> Result<Figure> {
    let spec = s
        .moving_barrier()
        .ok_or_else(|| anyhow!("{}: no [barrier] section", s.name()))?;
    let tr = &out.trace;
    let t = &tr.t;
    let mut barrier = spec.absolute.clone();
    let joints = constrained(s);
    let names = s.joint_names();
    let mut lo = vec![Vec::with_capacity(t.len()); joints.len()];
    let mut hi = vec![Vec::with_capacity(t.len()); joints.len()];
    for &tk in t {
        let b = barrier.eval(tk).map_err(|e| anyhow!("{e}"))?;
        for (k, &j) in joints.iter().enumerate() {
            lo[k].push(b[j].lower.0);
            hi[k].push(b[j].upper.0);
        }
    }
    let dotted = |label: &str, y: &[f64]| Series {
        label: Some(label.to_owned()),
        points: t.iter().copied().zip(y.iter().copied()).collect(),
        color: palette::BARRIER,
        mark: Mark::Line {
            stroke: Stroke::Dotted,
            width: 1.4,
        },
    };
    let mut panels = Vec::new();
    for (k, &j) in joints.iter().enumerate() {
        let (state, sig, ylab) = if spec.on_error {
            (tr.series(Signal::E, j), "e", "e (rad)")
        } else {
            (tr.series(Signal::X1, j), "q", "q (rad)")
        };
        let mut series = vec![Series::line(sig, t, &state, palette::BLUE)];
        if !spec.on_error {
            series
                .push(Series::line("x_{d}", t, &tr.series(Signal::Xd, j), palette::GREY).dashed());
        }
        series.push(dotted("k_{l}(t)", &lo[k]));
        series.push(dotted("k_{u}(t)", &hi[k]));
        panels.push(Panel {
            subtitle: Some(plot::escape_rich(&names[j])),
            x_label: "t (s)".into(),
            y_label: ylab.into(),
            series,
            ..Panel::default()
        });
        if spec.on_error {
            // the funnel at its own scale: (2e − k_u − k_l)/(k_u − k_l) ∈ (−1, 1)
            let zeta: Vec<f64> = (0..t.len())
                .map(|r| (2.0 * state[r] - hi[k][r] - lo[k][r]) / (hi[k][r] - lo[k][r]))
                .collect();
            panels.push(Panel {
                subtitle: Some(format!(
                    "{}: e normalised by the funnel",
                    plot::escape_rich(&names[j])
                )),
                x_label: "t (s)".into(),
                y_label: "(2e − k_{u} − k_{l})/(k_{u} − k_{l})".into(),
                series: vec![Series::line("e/ρ", t, &zeta, palette::BLUE)],
                hlines: vec![plot::HLines::barrier("funnel ±1", 1.0)],
                y_range: Some((-1.1, 1.1)),
                ..Panel::default()
            });
        }
    }
    let m = &out.metrics;
    let title = format!(
        "{}: {} form, bounds on {}",
        s.name(),
        spec.form.name(),
        if spec.on_error { "e" } else { "q" }
    );
    let margins: Vec<String> = joints
        .iter()
        .map(|&j| {
            format!(
                "{}: {:.3e} rad",
                plot::escape_rich(&names[j]),
                m.min_barrier_margin[j]
            )
        })
        .collect();
    Ok(Figure::new(title, panels)
        .subtitle(format!(
            "violations {}; min margin to the nearer bound {}",
            m.violations,
            margins.join(", ")
        ))
        .footer(format!("cargo xtask barriers · {}", s.source_name())))
}

/// Every form on the scenario at `path` (its bounds, gains, network and
/// disturbance unchanged; only `[barrier] form`): the Markdown table.
pub fn forms_table(path: &Path) -> Result<String> {
    let base = Scenario::from_file(path).map_err(|e| anyhow!("{e}"))?;
    let mut t = String::new();
    writeln!(
        t,
        "| form | RMS e (rad) | min margin (rad) | min margin / width | violations | max abs τ (N·m) | outcome |"
    )?;
    writeln!(t, "|---|---|---|---|---|---|---|")?;
    for form in ["iblf", "log", "tan", "ppc"] {
        let mut c = base.config().clone();
        if let Some(b) = c.barrier.as_mut() {
            b.form = form.into();
        }
        let s = Scenario::from_config(c, path.parent().unwrap_or(Path::new(".")), form)
            .map_err(|e| anyhow!("{e}"))?;
        let out = sim::run(&s)?;
        let m = &out.metrics;
        let v = |x: &[f64]| {
            x.iter()
                .map(|v| format!("{v:.3e}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let ratio = m
            .moving_barrier
            .as_ref()
            .map(|b| v(&b.min_margin_ratio))
            .unwrap_or_default();
        writeln!(
            t,
            "| {form} | {} | {} | {ratio} | {} | {} | {:?} |",
            v(&m.rms_e),
            v(&m.min_barrier_margin),
            m.violations,
            v(&m.max_abs_tau),
            out.outcome
        )?;
    }
    Ok(t)
}
