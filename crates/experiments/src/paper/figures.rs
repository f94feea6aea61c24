//! The figures themselves: which signals go into which panel, with the
//! paper's symbols and units. neurobarrier-plot draws them.
//!
//! * [`paper_figure`]: the six panels (a)–(f) of the paper's Figs 4 and 5.
//! * [`fig6`], [`fig6_eps`]: the weight-approximation error of Fig. 6 and the
//!   informative quantity beside it (NOTES erratum 4).
//! * [`joint_figure`]: the per-joint overview `cargo xtask simulate` writes.
//!
//! Notation (the paper's): `x_1 = q`, `x_2 = q̇`, joint `i` of a vector by a
//! second subscript (`x_{11}` is joint 1 of `x_1`), `x_d` the reference,
//! `α` the virtual control (11) — the paper's Fig. 5(b) caption calls it
//! `x_{2d}` —, `e = x_1 − x_d`, `z = x_2 − α`, `τ` the applied torque and
//! `Ŵ_γ` (conventional) or `Ŵ_{k,γ}` (DCRBF) the weights of output `γ`.

use sim::{Signal, Trace};

use plot::{Figure, HLines, Inset, Panel, Series, palette};

/// Which of the paper's figures a run stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PaperFigure {
    /// Fig. 4: DCRBF with iBLF.
    Fig4,
    /// Fig. 5: conventional RBF with iBLF.
    Fig5,
}

impl PaperFigure {
    /// `4` or `5`.
    pub fn number(self) -> u32 {
        match self {
            PaperFigure::Fig4 => 4,
            PaperFigure::Fig5 => 5,
        }
    }

    /// Weight symbol: `Ŵ_{k,γ}` for the DCRBF (eq. 36), `Ŵ_γ` otherwise.
    fn weight_symbol(self, gamma: &str) -> String {
        match self {
            PaperFigure::Fig4 => format!("‖Ŵ_{{k,{gamma}}}‖"),
            PaperFigure::Fig5 => format!("‖Ŵ_{{{gamma}}}‖"),
        }
    }
}

/// What a figure is drawn from, for titles and footers.
#[derive(Clone, Debug)]
pub struct RunLabel {
    /// Short description, e.g. `DCRBF (32 nodes) + iBLF`.
    pub description: String,
    /// Provenance line for the footer.
    pub provenance: String,
}

const T_LABEL: &str = "t (s)";

fn colour(j: usize) -> plot::RGBColor {
    palette::SERIES[j % palette::SERIES.len()]
}

/// One panel per joint of `sig` (symbol `a(i)`) against `reference`
/// (symbol `b(i)`), with `±k_a` when given; `i` is the 1-based joint.
fn tracking_panels(
    trace: &Trace,
    (sig, a): (Signal, &dyn Fn(usize) -> String),
    (reference, b): (Signal, &dyn Fn(usize) -> String),
    unit: &str,
    ka: Option<&[f64]>,
) -> Vec<Panel> {
    (0..trace.dof())
        .map(|j| {
            let i = j + 1;
            let (a, b) = (a(i), b(i));
            let mut p = Panel {
                subtitle: Some(format!("joint {i}")),
                x_label: T_LABEL.into(),
                y_label: format!("{a}, {b} ({unit})"),
                series: vec![
                    Series::line(&a, &trace.t, &trace.series(sig, j), colour(0)),
                    Series::line(&b, &trace.t, &trace.series(reference, j), palette::INK).dashed(),
                ],
                ..Panel::default()
            };
            if let Some(ka) = ka {
                p.hlines
                    .push(HLines::barrier(&format!("±k_{{a{i}}}"), ka[j]));
            }
            p
        })
        .collect()
}

/// One panel with `sig` of every joint.
fn all_joints_panel(trace: &Trace, sig: Signal, sym: &str, y_label: &str) -> Panel {
    Panel {
        x_label: T_LABEL.into(),
        y_label: y_label.into(),
        series: (0..trace.dof())
            .map(|j| {
                Series::line(
                    &format!("{sym}_{{{}}}", j + 1),
                    &trace.t,
                    &trace.series(sig, j),
                    colour(j),
                )
            })
            .collect(),
        ..Panel::default()
    }
}

/// The panels (a)–(f) of the paper's Fig. 4 or 5, as `(stem, figure)` with
/// stems `fig4a` … `fig4f` (or `fig5…`).
///
/// (a) `x_1` against `x_d` with `±k_a`, one panel per joint; (b) `x_2`
/// against `α`, one panel per joint; (c) `e` with a 5–30 s inset; (d) `z`;
/// (e) `τ`; (f) `‖Ŵ_γ‖` (`‖Ŵ_{k,γ}‖` for the DCRBF).
pub fn paper_figure(
    which: PaperFigure,
    trace: &Trace,
    ka: &[f64],
    label: &RunLabel,
) -> Vec<(String, Figure)> {
    let n = which.number();
    let title =
        |panel: char, what: &str| format!("Fig. {n}({panel}) — {}: {what}", label.description);
    let x1 = tracking_panels(
        trace,
        (Signal::X1, &|i| format!("x_{{1{i}}}")),
        (Signal::Xd, &|i| format!("x_{{d{i}}}")),
        "rad",
        Some(ka),
    );
    let x2 = tracking_panels(
        trace,
        (Signal::X2, &|i| format!("x_{{2{i}}}")),
        (Signal::Alpha, &|i| format!("α_{{{i}}}")),
        "rad/s",
        None,
    );
    let mut e = all_joints_panel(trace, Signal::E, "e", "e (rad)");
    e.inset = Some(Inset {
        x_range: (5.0, 30.0),
        title: Some("5–30 s".into()),
    });
    let z = all_joints_panel(trace, Signal::Z, "z", "z (rad/s)");
    let tau = all_joints_panel(trace, Signal::Tau, "τ", "τ (N·m)");
    let w = Panel {
        x_label: T_LABEL.into(),
        y_label: format!("{} (N·m)", which.weight_symbol("γ")),
        series: (0..trace.dof())
            .map(|j| {
                Series::line(
                    &which.weight_symbol(&(j + 1).to_string()),
                    &trace.t,
                    &trace.series(Signal::WeightNorm, j),
                    colour(j),
                )
            })
            .collect(),
        ..Panel::default()
    };
    let figs = vec![
        ('a', "x_1 and x_d".to_owned(), x1),
        ('b', "x_2 and α".to_owned(), x2),
        ('c', "tracking errors e".to_owned(), vec![e]),
        ('d', "tracking errors z".to_owned(), vec![z]),
        ('e', "control torques τ".to_owned(), vec![tau]),
        (
            'f',
            format!("weight norms {}", which.weight_symbol("γ")),
            vec![w],
        ),
    ];
    figs.into_iter()
        .map(|(p, what, panels)| {
            let stacked = panels.len() > 1;
            let mut f = Figure::new(title(p, &what), panels).footer(label.provenance.clone());
            if stacked {
                f.panel_height = 320;
            }
            (format!("fig{n}{p}"), f)
        })
        .collect()
}

/// One panel per output `γ` over the weight index (1-based, as the paper
/// numbers weights), for a column-major `nodes × outputs` layout: `panel(γ,
/// x, rows)` gives the y label and the series of output `γ` from the index
/// axis `x` and the rows `rows` of its column.
fn per_output_panels(
    outputs: usize,
    nodes: usize,
    panel: impl Fn(usize, &[f64], std::ops::Range<usize>) -> (String, Vec<Series>),
) -> Vec<Panel> {
    let x: Vec<f64> = (1..=nodes).map(|k| k as f64).collect();
    (0..outputs)
        .map(|g| {
            let (y_label, series) = panel(g, &x, g * nodes..(g + 1) * nodes);
            Panel {
                subtitle: Some(format!("γ = {}", g + 1)),
                x_label: "weight index".into(),
                y_label,
                series,
                x_range: Some((0.0, nodes as f64 + 1.0)),
                ..Panel::default()
            }
        })
        .collect()
}

/// Fig. 6: `ΔW_γ = W*_γ − A W*_{k,γ} − ε_γ` over the weight index, one panel
/// per output `γ`. `delta_w` is column-major `nodes × outputs`.
pub fn fig6(delta_w: &[f64], nodes: usize, label: &RunLabel) -> Figure {
    let outputs = delta_w.len() / nodes.max(1);
    let panels = per_output_panels(outputs, nodes, |g, x, r| {
        let name = format!("ΔW_{{{}}}", g + 1);
        let series = vec![Series::points(&name, x, &delta_w[r], colour(g), 2.0)];
        (name, series)
    });
    Figure::new(
        "Fig. 6 — weight approximation error ΔW_γ = W*_γ − AW*_{k,γ} − ε_γ",
        panels,
    )
    .subtitle(format!(
        "{} · zero by construction: rounding only (NOTES erratum 4)",
        label.description
    ))
    .footer(label.provenance.clone())
}

/// Companion of Fig. 6: `ε_γ = κW*_γ` (the part of the conventional weights
/// the DCRBF cannot represent) beside `W*_γ`, per output `γ`.
pub fn fig6_eps(w_star: &[f64], eps: &[f64], nodes: usize, label: &RunLabel) -> Figure {
    let outputs = eps.len() / nodes.max(1);
    let panels = per_output_panels(outputs, nodes, |g, x, r| {
        let series = vec![
            Series::points(
                &format!("W*_{{{}}} = (φ^†g)_{{{}}}", g + 1, g + 1),
                x,
                &w_star[r.clone()],
                palette::GREY,
                1.6,
            ),
            Series::points(
                &format!("ε_{{{0}}} = κW*_{{{0}}}", g + 1),
                x,
                &eps[r],
                colour(g),
                2.0,
            ),
        ];
        (format!("W*_{{{0}}}, ε_{{{0}}} (N·m)", g + 1), series)
    });
    Figure::new(
        "Fig. 6, companion — ε_γ = κW*_γ beside W*_γ = (φ^†g)_γ, κ = E − AA^†",
        panels,
    )
    .subtitle(format!(
        "{} · ε_γ is the part of W*_γ the DCRBF cannot represent",
        label.description
    ))
    .footer(label.provenance.clone())
}

/// Overview of joint `j` for `cargo xtask simulate`: `x_1` against `x_d`
/// with `±k_a`, `e`, `z`, `τ` and, with a network, `‖Ŵ_j‖`.
pub fn joint_figure(
    trace: &Trace,
    j: usize,
    joint_name: &str,
    ka: &[f64],
    with_network: bool,
    label: &RunLabel,
) -> Figure {
    let i = j + 1;
    let t = &trace.t;
    let one = |sig: Signal, sym: String, unit: &str, c| Panel {
        x_label: T_LABEL.into(),
        y_label: format!("{sym} ({unit})"),
        series: vec![Series::line(&sym, t, &trace.series(sig, j), c)],
        ..Panel::default()
    };
    let mut panels = vec![Panel {
        x_label: T_LABEL.into(),
        y_label: format!("x_{{1{i}}}, x_{{d{i}}} (rad)"),
        series: vec![
            Series::line(
                &format!("x_{{1{i}}}"),
                t,
                &trace.series(Signal::X1, j),
                colour(0),
            ),
            Series::line(
                &format!("x_{{d{i}}}"),
                t,
                &trace.series(Signal::Xd, j),
                palette::INK,
            )
            .dashed(),
        ],
        hlines: vec![HLines::barrier(&format!("±k_{{a{i}}}"), ka[j])],
        ..Panel::default()
    }];
    panels.push(one(Signal::E, format!("e_{{{i}}}"), "rad", colour(0)));
    panels.push(one(Signal::Z, format!("z_{{{i}}}"), "rad/s", colour(1)));
    panels.push(one(Signal::Tau, format!("τ_{{{i}}}"), "N·m", colour(2)));
    if with_network {
        panels.push(one(
            Signal::WeightNorm,
            format!("‖Ŵ_{{{i}}}‖"),
            "N·m",
            colour(3),
        ));
    }
    let mut f = Figure::new(
        format!(
            "{} — joint {i} ({})",
            label.description,
            plot::escape_rich(joint_name)
        ),
        panels,
    )
    .footer(label.provenance.clone());
    f.panel_height = 250;
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's DCRBF scenario, shortened to 6 s.
    fn short_run() -> (sim::Scenario, sim::RunOutput) {
        let path = crate::harness::models_dir().join("xia2019-2link/paper-dcrbf.toml");
        let text = std::fs::read_to_string(&path).unwrap();
        let mut v: toml::Value = toml::from_str(&text).unwrap();
        v.as_table_mut()
            .unwrap()
            .insert("duration".into(), toml::Value::Float(6.0));
        let s = sim::Scenario::from_toml_value(v, path.parent().unwrap(), "short").unwrap();
        let out = sim::run(&s).unwrap();
        (s, out)
    }

    fn label() -> RunLabel {
        RunLabel {
            description: "DCRBF (32 nodes) + iBLF".into(),
            provenance: "test".into(),
        }
    }

    fn assert_rendered(dir: &std::path::Path, stem: &str) {
        for ext in ["png", "svg"] {
            let p = dir.join(format!("{stem}.{ext}"));
            let len = std::fs::metadata(&p).unwrap().len();
            assert!(len > 2000, "{} is only {len} bytes", p.display());
        }
    }

    #[test]
    fn paper_and_joint_figures_render() {
        let (s, out) = short_run();
        let tmp = tempfile::Builder::new()
            .prefix("xtask-figures-")
            .tempdir()
            .unwrap();
        let dir = tmp.path().to_path_buf();
        let figs = paper_figure(PaperFigure::Fig4, &out.trace, s.ka(), &label());
        let stems: Vec<_> = figs.iter().map(|(s, _)| s.clone()).collect();
        assert_eq!(
            stems,
            ["fig4a", "fig4b", "fig4c", "fig4d", "fig4e", "fig4f"]
        );
        // (a) and (b) have one panel per joint; (a) draws ±k_a.
        assert_eq!(figs[0].1.panels.len(), 2);
        assert_eq!(
            figs[0].1.panels[1].hlines[0].ys,
            vec![s.ka()[1], -s.ka()[1]]
        );
        assert!(
            figs[2].1.panels[0].inset.is_some(),
            "(c) has the 5–30 s inset"
        );
        for (stem, fig) in &figs {
            plot::render(fig, &dir, stem).unwrap();
            assert_rendered(&dir, stem);
        }
        let jf = joint_figure(&out.trace, 1, "joint2", s.ka(), true, &label());
        assert_eq!(jf.panels.len(), 5);
        plot::render(&jf, &dir, "joint2").unwrap();
        assert_rendered(&dir, "joint2");
        tmp.close().unwrap();
    }

    #[test]
    fn fig6_figures_render_per_output() {
        let nodes = 256;
        let w: Vec<f64> = (0..2 * nodes)
            .map(|k| ((k as f64) * 0.37).sin() * 1e3)
            .collect();
        let eps: Vec<f64> = w.iter().map(|x| 0.9 * x).collect();
        let dw: Vec<f64> = (0..2 * nodes)
            .map(|k| ((k as f64) * 1.1).cos() * 1e-13)
            .collect();
        let f = fig6(&dw, nodes, &label());
        assert_eq!(f.panels.len(), 2);
        assert_eq!(f.panels[1].series[0].points.len(), nodes);
        assert_eq!(
            f.panels[1].series[0].points[0],
            (1.0, dw[nodes]),
            "γ = 2 is the second column"
        );
        let e = fig6_eps(&w, &eps, nodes, &label());
        assert_eq!(e.panels[0].series.len(), 2);
        let tmp = tempfile::Builder::new()
            .prefix("xtask-fig6-")
            .tempdir()
            .unwrap();
        let dir = tmp.path().to_path_buf();
        plot::render(&f, &dir, "fig6").unwrap();
        plot::render(&e, &dir, "fig6_eps").unwrap();
        assert_rendered(&dir, "fig6");
        assert_rendered(&dir, "fig6_eps");
        tmp.close().unwrap();
    }
}
