//! Render tests of the study figures (interval bars, Pareto fronts, small
//! multiples, stopped/unstable runs): the SVG holds the expected markers,
//! whiskers and legend entries, nothing joins categories, and empty, NaN and
//! single-point inputs draw without error.

use neurobarrier_plot::palette;
use neurobarrier_plot::study::{
    FrontPanel, FrontPoint, FrontSeries, Grid, Interval, IntervalPanel, IntervalSeries,
    Orientation, Status, StudyPanel, svg_string, write_grid,
};

fn hex(c: neurobarrier_plot::RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// The SVG elements (`<polygon …/>`, `<polyline …/>`) whose attributes
/// contain `needle`.
fn elements<'a>(svg: &'a str, tag: &str, needle: &str) -> Vec<&'a str> {
    svg.split('<')
        .filter(|e| e.starts_with(tag) && e.contains(needle))
        .collect()
}

/// Whether the SVG has a text element whose content is exactly `text`.
fn has_text(svg: &str, text: &str) -> bool {
    svg.contains(&format!(">\n{text}\n</text>"))
}

/// The points of a `points="x,y x,y"` attribute.
fn points(e: &str) -> Vec<(f64, f64)> {
    let Some(rest) = e.split("points=\"").nth(1) else {
        return vec![];
    };
    rest.split('"')
        .next()
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

fn three_conditions() -> IntervalPanel {
    IntervalPanel {
        title: "RMS e".into(),
        categories: vec!["nominal".into(), "payload".into(), "barrier".into()],
        value_label: "RMS e (rad)".into(),
        log_value: false,
        orientation: Orientation::Vertical,
        series: vec![
            IntervalSeries {
                label: "DCRBF".into(),
                colour: 0,
                values: vec![
                    Interval::new(0, 0.010, 0.008, 0.012),
                    Interval::new(1, 0.015, 0.012, 0.019),
                    Interval::new(2, 0.020, 0.017, 0.024),
                ],
            },
            IntervalSeries {
                label: "leaky integral".into(),
                colour: 1,
                values: vec![
                    Interval::new(0, 0.011, 0.009, 0.013),
                    Interval::new(1, 0.018, 0.015, 0.022),
                    Interval::new(2, 0.40, f64::NAN, f64::NAN).with_status(Status::Stopped),
                ],
            },
            IntervalSeries {
                label: "PD + gravity".into(),
                colour: 7,
                values: vec![
                    Interval::new(0, 0.012, 0.010, 0.014),
                    Interval::new(1, f64::NAN, f64::NAN, f64::NAN).with_status(Status::Unstable),
                ],
            },
        ],
        reference_lines: vec![],
    }
}

#[test]
fn interval_bars_draw_one_marker_and_one_whisker_per_completed_value() {
    let grid = Grid::new("study", 1, vec![StudyPanel::Intervals(three_conditions())]);
    let svg = svg_string(&grid).unwrap();
    // Series 0: three filled markers in the plot plus one in the legend, and
    // three whiskers, each a vertical segment of two points.
    let blue = hex(palette::DISTINCT[0]);
    assert_eq!(
        elements(&svg, "polygon", &format!("fill=\"{blue}\"")).len(),
        3 + 1
    );
    let whiskers = elements(&svg, "polyline", &format!("stroke=\"{blue}\""));
    assert_eq!(whiskers.len(), 3);
    let mut xs = Vec::new();
    for w in &whiskers {
        let p = points(w);
        assert_eq!(p.len(), 2, "a whisker is one segment: {w}");
        assert_eq!(p[0].0, p[1].0, "vertical: {w}");
        xs.push(p[0].0);
    }
    // Categories apart by a whole slot, never joined.
    xs.sort_by(f64::total_cmp);
    assert!(xs[1] - xs[0] > 50.0 && xs[2] - xs[1] > 50.0);
    // Series 1: two completed (2 markers + 2 whiskers), one stopped: a
    // hollow marker (a closed polyline) and no whisker.
    let red = hex(palette::DISTINCT[1]);
    assert_eq!(
        elements(&svg, "polygon", &format!("fill=\"{red}\"")).len(),
        2 + 1
    );
    let red_lines = elements(&svg, "polyline", &format!("stroke=\"{red}\""));
    let hollow: Vec<_> = red_lines.iter().filter(|e| points(e).len() > 2).collect();
    assert_eq!(hollow.len(), 1);
    let h = points(hollow[0]);
    assert_eq!(h.first(), h.last(), "the hollow marker is closed");
    assert_eq!(red_lines.len() - hollow.len(), 2);
    // Series 2: one completed, one unstable drawn as a cross (two strokes).
    let indigo = hex(palette::DISTINCT[7]);
    let lines = elements(&svg, "polyline", &format!("stroke=\"{indigo}\""));
    assert_eq!(lines.len(), 1 + 2);
    // The dodge: within a category the series sit side by side.
    let blue_x = points(whiskers[0])[0].0;
    let red_x = points(red_lines.iter().find(|e| points(e).len() == 2).unwrap())[0].0;
    assert!((blue_x - red_x).abs() > 5.0 && (blue_x - red_x).abs() < 60.0);
    // The shared legend names every series and both statuses.
    for label in [
        "DCRBF",
        "leaky integral",
        "PD + gravity",
        "stopped",
        "unstable",
    ] {
        assert!(has_text(&svg, label), "no {label}");
    }
    for name in ["nominal", "payload", "barrier"] {
        assert!(has_text(&svg, name), "no category {name}");
    }
}

#[test]
fn no_status_entries_without_such_runs_and_horizontal_log_bars() {
    let mut p = three_conditions();
    p.series.truncate(1);
    p.orientation = Orientation::Horizontal;
    p.log_value = true;
    p.reference_lines = vec![(0.015, "target".into())];
    let svg = svg_string(&Grid::new("h", 1, vec![StudyPanel::Intervals(p)])).unwrap();
    assert!(has_text(&svg, "DCRBF"));
    assert!(!has_text(&svg, "stopped") && !has_text(&svg, "unstable"));
    let blue = hex(palette::DISTINCT[0]);
    let whiskers = elements(&svg, "polyline", &format!("stroke=\"{blue}\""));
    assert_eq!(whiskers.len(), 3);
    for w in whiskers {
        let p = points(w);
        assert_eq!(p.len(), 2);
        assert_eq!(p[0].1, p[1].1, "horizontal: {w}");
    }
}

#[test]
fn fronts_join_only_non_dominated_points_with_a_staircase() {
    let pts = vec![
        FrontPoint::new(1e-3, 50.0),
        FrontPoint::new(2e-3, 20.0),
        FrontPoint::new(3e-3, 30.0), // dominated by (2e-3, 20)
        FrontPoint::new(5e-3, 5.0),
        FrontPoint {
            x: 4e-4,
            y: 900.0,
            status: Status::Unstable,
        },
        FrontPoint {
            x: f64::NAN,
            y: 1.0,
            status: Status::Unstable,
        },
    ];
    let panel = FrontPanel {
        title: "2-link, nominal".into(),
        x_label: "RMS e (rad)".into(),
        y_label: "∫‖τ − G‖² dt".into(),
        log_x: true,
        log_y: true,
        series: vec![FrontSeries {
            label: "DCRBF".into(),
            colour: 2,
            points: pts,
        }],
    };
    let svg = svg_string(&Grid::new("fronts", 1, vec![StudyPanel::Fronts(panel)])).unwrap();
    let green = hex(palette::DISTINCT[2]);
    // 4 completed markers + 1 legend marker (the dominated one faded, same fill).
    assert_eq!(
        elements(&svg, "polygon", &format!("fill=\"{green}\"")).len(),
        4 + 1
    );
    let lines = elements(&svg, "polyline", &format!("stroke=\"{green}\""));
    // One staircase (3 front points: 5 vertices) and one cross (2 strokes).
    let stairs: Vec<_> = lines.iter().filter(|e| points(e).len() == 5).collect();
    assert_eq!(stairs.len(), 1, "{lines:?}");
    let s = points(stairs[0]);
    for w in s.windows(2) {
        // Each step is horizontal or vertical, moving right or down (SVG y
        // grows downwards).
        assert!(w[0].0 == w[1].0 || w[0].1 == w[1].1);
        assert!(w[1].0 >= w[0].0 && w[1].1 >= w[0].1);
    }
    assert_eq!(lines.len(), 1 + 2);
    // The NaN point is counted, not drawn.
    assert!(svg.contains("1 run not drawn"));
    assert!(has_text(&svg, "unstable") && !has_text(&svg, "stopped"));
}

#[test]
fn small_multiples_share_one_legend() {
    let panels: Vec<StudyPanel> = (0..5)
        .map(|k| {
            let mut p = three_conditions();
            p.title = format!("arm {k}");
            StudyPanel::Intervals(p)
        })
        .collect();
    let grid = Grid::new("grid", 3, panels);
    assert_eq!(
        grid.size(),
        (3 * 520 + neurobarrier_plot::study::LEGEND_PX, 40 + 2 * 400)
    );
    // A long label widens the legend strip so that it is not cut.
    let mut long = grid.clone();
    if let StudyPanel::Intervals(p) = &mut long.panels[0] {
        p.series[0].label = "iBLF + DCRBF, saturation-aware, tuned on 10 scenarios".to_owned();
    }
    let label = "iBLF + DCRBF, saturation-aware, tuned on 10 scenarios";
    let (w, _) = long.size();
    assert!(w > 3 * 520 + neurobarrier_plot::study::LEGEND_PX, "{w}");
    // The label's text starts in the strip and, at DejaVu Sans 12 px
    // (≈ 6.6 px per character on average), ends inside the figure.
    let svg = svg_string(&long).unwrap();
    let at = svg.find(label).unwrap();
    let tag = &svg[svg[..at].rfind("<text").unwrap()..at];
    let x: f64 = tag
        .split("x=\"")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        x >= 3.0 * 520.0 && x + 6.6 * label.chars().count() as f64 <= f64::from(w),
        "x {x}, w {w}"
    );
    let svg = svg_string(&grid).unwrap();
    // Each label once in the legend (and nowhere else).
    assert_eq!(svg.matches(">\nDCRBF\n<").count(), 1);
    assert_eq!(svg.matches("leaky integral").count(), 1);
    for k in 0..5 {
        assert!(has_text(&svg, &format!("arm {k}")));
    }
    let blue = hex(palette::DISTINCT[0]);
    assert_eq!(
        elements(&svg, "polygon", &format!("fill=\"{blue}\"")).len(),
        5 * 3 + 1
    );
}

#[test]
fn empty_nan_and_single_point_inputs_draw() {
    let empty = IntervalPanel::default();
    let nan = IntervalPanel {
        categories: vec!["a".into()],
        series: vec![IntervalSeries {
            label: "x".into(),
            colour: 13,
            values: vec![
                Interval::new(0, f64::NAN, f64::NAN, f64::NAN),
                Interval::new(5, 1.0, 0.0, 2.0),
            ],
        }],
        log_value: true,
        ..IntervalPanel::default()
    };
    let single = FrontPanel {
        series: vec![FrontSeries {
            label: "one".into(),
            colour: 3,
            points: vec![FrontPoint::new(1.0, 1.0)],
        }],
        log_x: true,
        log_y: false,
        ..FrontPanel::default()
    };
    let none = FrontPanel {
        series: vec![FrontSeries {
            label: String::new(),
            colour: 0,
            points: vec![],
        }],
        ..FrontPanel::default()
    };
    for panels in [
        vec![],
        vec![StudyPanel::Intervals(empty)],
        vec![
            StudyPanel::Intervals(nan),
            StudyPanel::Fronts(single),
            StudyPanel::Fronts(none),
        ],
    ] {
        let grid = Grid::new("edge cases", 2, panels);
        let svg = svg_string(&grid).unwrap();
        assert!(svg.starts_with("<svg"));
    }
    let tmp = tempfile::Builder::new()
        .prefix("nb-study-")
        .tempdir()
        .unwrap();
    write_grid(
        tmp.path(),
        "g",
        &Grid::new("g", 1, vec![StudyPanel::Intervals(three_conditions())]),
    )
    .unwrap();
    assert_eq!(
        &std::fs::read(tmp.path().join("g.png")).unwrap()[1..4],
        b"PNG"
    );
    assert!(
        std::fs::read_to_string(tmp.path().join("g.svg"))
            .unwrap()
            .starts_with("<svg")
    );
}
