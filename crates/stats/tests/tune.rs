//! The tuner against test functions with known optima: a shifted quadratic
//! and Rosenbrock's function in log coordinates, an optimum outside the
//! initial box (widening), a hard limit, an unstable region with lower "J",
//! determinism, and the typed errors.

use stats::{Budget, Evaluation, Param, SearchSpace, Side, TuneError, tune};

/// `Σ w_i (ln p_i − ln c_i)²`: minimum 0 at `p = c`.
fn shifted_quadratic(c: &[f64], w: &[f64]) -> impl Fn(&[f64]) -> Evaluation {
    let c = c.to_vec();
    let w = w.to_vec();
    move |p: &[f64]| {
        Evaluation::Finite(
            p.iter()
                .zip(c.iter().zip(&w))
                .map(|(p, (c, w))| w * (p / c).ln().powi(2))
                .sum(),
        )
    }
}

/// Rosenbrock's function of `(x, y) = (ln p_1, ln p_2)`: minimum 0 at
/// `p = (e, e)`.
fn rosenbrock(p: &[f64]) -> Evaluation {
    let (x, y) = (p[0].ln(), p[1].ln());
    Evaluation::Finite((1.0 - x).powi(2) + 100.0 * (y - x * x).powi(2))
}

fn log_err(p: &[f64], c: &[f64]) -> f64 {
    p.iter()
        .zip(c)
        .map(|(p, c)| (p / c).ln().abs())
        .fold(0.0, f64::max)
}

#[test]
fn finds_the_minimum_of_a_shifted_quadratic_in_log_space() {
    let c = [0.3, 2.0, 40.0];
    let space = SearchSpace::new(vec![
        Param::new("a", 0.01, 10.0),
        Param::new("b", 0.1, 100.0),
        Param::new("c", 1.0, 1000.0),
    ]);
    let mut budget = Budget::new(400);
    budget.j_abs_tolerance = 1e-14;
    budget.j_rel_tolerance = 0.0;
    let r = tune(
        &space,
        budget,
        None,
        shifted_quadratic(&c, &[1.0, 3.0, 0.5]),
    )
    .unwrap();
    assert!(log_err(&r.best, &c) < 1e-4, "best {:?}", r.best);
    assert!(r.best_j < 1e-8, "J {}", r.best_j);
    assert!(r.evaluations <= 400);
    assert!(r.widenings.is_empty(), "{:?}", r.widenings);
    assert!(r.on_edge.is_empty());
    assert_eq!(r.unstable, 0);
    assert_eq!(r.history.len(), r.evaluations);
    // The reported best is the minimum of the history.
    let min = r
        .history
        .iter()
        .map(|(_, e)| e.j())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(min, r.best_j);
}

#[test]
fn finds_the_minimum_of_rosenbrock_in_log_space() {
    let space = SearchSpace::new(vec![Param::new("x", 0.5, 20.0), Param::new("y", 0.5, 20.0)]);
    let mut budget = Budget::new(600);
    budget.j_abs_tolerance = 1e-16;
    budget.j_rel_tolerance = 0.0;
    let r = tune(&space, budget, Some(&[0.8, 10.0]), rosenbrock).unwrap();
    let e = std::f64::consts::E;
    assert!(
        log_err(&r.best, &[e, e]) < 1e-3,
        "best {:?}, J {}",
        r.best,
        r.best_j
    );
    assert!(r.best_j < 1e-6);
    assert!(r.on_edge.is_empty());
}

#[test]
fn an_optimum_outside_the_box_is_bracketed_by_widening() {
    // The optimum (50, 0.02) lies above the box in `a` and below it in `b`.
    let c = [50.0, 0.02];
    let space = SearchSpace::new(vec![Param::new("a", 1.0, 10.0), Param::new("b", 0.1, 1.0)]);
    let r = tune(
        &space,
        Budget::new(500),
        Some(&[2.0, 0.5]),
        shifted_quadratic(&c, &[1.0, 1.0]),
    )
    .unwrap();
    assert!(!r.widenings.is_empty());
    assert!(
        r.widenings
            .iter()
            .any(|w| w.param == "a" && w.side == Side::Upper && w.from == 10.0 && w.to > 10.0)
    );
    assert!(
        r.widenings
            .iter()
            .any(|w| w.param == "b" && w.side == Side::Lower && w.to < 0.1)
    );
    // Every widening moves one edge outwards by at most the box's log width
    // at the time (here: by the full width, 10× for the first of each).
    for w in &r.widenings {
        match w.side {
            Side::Upper => assert!(w.to > w.from),
            Side::Lower => assert!(w.to < w.from),
        }
    }
    assert!(r.on_edge.is_empty(), "{:?}", r.on_edge);
    assert!(log_err(&r.best, &c) < 1e-3, "best {:?}", r.best);
    let (lo_a, hi_a) = r.final_box[0];
    let (lo_b, hi_b) = r.final_box[1];
    assert!(lo_a < 50.0 && 50.0 < hi_a && lo_b < 0.02 && 0.02 < hi_b);
    assert!(r.runs >= 2);
}

#[test]
fn a_hard_limit_is_respected_and_reported_on_edge() {
    // The optimum (50) lies beyond the hard limit 20: the box widens to 20
    // and stops; the best point sits on that hard edge.
    let space = SearchSpace::new(vec![
        Param::new("k", 1.0, 10.0).with_hard_hi(20.0),
        Param::new("m", 0.1, 10.0),
    ]);
    let r = tune(
        &space,
        Budget::new(400),
        None,
        shifted_quadratic(&[50.0, 1.0], &[1.0, 1.0]),
    )
    .unwrap();
    assert!(r.history.iter().all(|(p, _)| p[0] <= 20.0));
    assert_eq!(r.widenings.len(), 1, "{:?}", r.widenings);
    assert_eq!(r.widenings[0].to, 20.0);
    assert_eq!(r.on_edge.len(), 1, "{:?}", r.on_edge);
    let c = &r.on_edge[0];
    assert!(c.param == "k" && c.side == Side::Upper && c.hard && c.edge == 20.0);
    assert!((r.best[0] - 20.0).abs() < 1e-9 * 20.0);
    assert!((r.best[1] - 1.0).abs() < 1e-3);
}

#[test]
fn the_widening_limit_leaves_the_edge_reported() {
    let space = SearchSpace::new(vec![Param::new("k", 1.0, 2.0)]);
    let mut budget = Budget::new(300);
    budget.max_widenings = 2;
    let r = tune(&space, budget, None, shifted_quadratic(&[1000.0], &[1.0])).unwrap();
    assert_eq!(r.widenings.len(), 2);
    // 2 → 4 → 16 (each widening adds the current log width).
    assert!((r.widenings[0].to - 4.0).abs() < 1e-12);
    assert!((r.widenings[1].to - 16.0).abs() < 1e-12);
    assert_eq!(r.on_edge.len(), 1);
    assert!(!r.on_edge[0].hard && r.on_edge[0].side == Side::Upper);
}

#[test]
fn never_picks_an_unstable_point_even_where_it_would_be_lower() {
    // Behind the stability bound a > 4 the "J" formula keeps falling towards
    // its minimum at a = 30, but those runs are unstable.
    let space = SearchSpace::new(vec![Param::new("a", 0.1, 10.0), Param::new("b", 0.1, 10.0)]);
    let raw = shifted_quadratic(&[30.0, 1.0], &[1.0, 1.0]);
    let r = tune(&space, Budget::new(400), None, |p| {
        if p[0] > 4.0 {
            Evaluation::Unstable(format!("a = {} diverged", p[0]))
        } else {
            raw(p)
        }
    })
    .unwrap();
    assert!(r.unstable > 0);
    assert!(r.best[0] <= 4.0);
    let unstable_min = r
        .history
        .iter()
        .filter(|(_, e)| e.is_unstable())
        .map(|(p, _)| raw(p).j())
        .fold(f64::INFINITY, f64::min);
    // Some unstable point had a lower raw J than the chosen one.
    assert!(unstable_min < r.best_j, "{unstable_min} vs {}", r.best_j);
    // On the stability wall a → 4, and along it b → 1 (the compass polish
    // keeps Nelder–Mead's collapsed simplex from stalling there).
    assert!((r.best[0] - 4.0).abs() < 1e-3, "best {:?}", r.best);
    assert!(r.best[1].ln().abs() < 1e-3, "best {:?}", r.best);
    assert!(r.best_j.is_finite());
    let n_unstable = r.history.iter().filter(|(_, e)| e.is_unstable()).count();
    assert_eq!(n_unstable, r.unstable);
}

#[test]
fn every_point_unstable_is_a_typed_error() {
    let space = SearchSpace::new(vec![Param::new("a", 0.1, 10.0)]);
    let e = tune(&space, Budget::new(20), None, |_| {
        Evaluation::Unstable("stopped".into())
    })
    .unwrap_err();
    match e {
        TuneError::AllUnstable {
            evaluations,
            first_reason,
        } => {
            assert!(evaluations > 1 && evaluations <= 20);
            assert_eq!(first_reason, "stopped");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_same_inputs_give_the_same_report() {
    let space = SearchSpace::new(vec![Param::new("x", 0.5, 5.0), Param::new("y", 0.5, 5.0)]);
    let run = || {
        tune(&space, Budget::new(200), Some(&[0.6, 4.0]), |p| {
            if p[0] * p[1] > 12.0 {
                Evaluation::Unstable("product".into())
            } else {
                rosenbrock(p)
            }
        })
        .unwrap()
    };
    let (a, b) = (run(), run());
    assert_eq!(a, b);
    assert!(
        a.best
            .iter()
            .zip(&b.best)
            .all(|(x, y)| x.to_bits() == y.to_bits())
    );
}

#[test]
fn the_budget_is_never_exceeded() {
    let space = SearchSpace::new(vec![Param::new("x", 0.5, 20.0), Param::new("y", 0.5, 20.0)]);
    let mut budget = Budget::new(37);
    budget.j_abs_tolerance = 0.0;
    budget.j_rel_tolerance = 0.0;
    let mut calls = 0;
    let r = tune(&space, budget, None, |p| {
        calls += 1;
        rosenbrock(p)
    })
    .unwrap();
    assert_eq!(calls, 37);
    assert_eq!(r.evaluations, 37);
    // Distinct points only.
    for (i, (p, _)) in r.history.iter().enumerate() {
        assert!(r.history[..i].iter().all(|(q, _)| q != p));
    }
}

#[test]
fn bad_input_gets_typed_errors_naming_the_parameter() {
    let f = |_: &[f64]| Evaluation::Finite(1.0);
    let err = |space: SearchSpace| tune(&space, Budget::new(50), None, f).unwrap_err();
    assert_eq!(err(SearchSpace::default()), TuneError::EmptySpace);
    match err(SearchSpace::new(vec![Param::new("k2", 0.0, 1.0)])) {
        TuneError::InvalidBound { param, field, .. } => {
            assert_eq!((param.as_str(), field), ("k2", "lo"))
        }
        e => panic!("{e:?}"),
    }
    match err(SearchSpace::new(vec![Param::new("k2", 2.0, 1.0)])) {
        TuneError::InvalidBound { field, .. } => assert_eq!(field, "hi"),
        e => panic!("{e:?}"),
    }
    match err(SearchSpace::new(vec![
        Param::new("q", 1.0, 2.0).with_hard_lo(1.5),
    ])) {
        TuneError::InvalidBound { param, field, .. } => {
            assert_eq!((param.as_str(), field), ("q", "hard_lo"))
        }
        e => panic!("{e:?}"),
    }
    match err(SearchSpace::new(vec![
        Param::new("q", 1.0, 2.0).with_hard_hi(f64::NAN),
    ])) {
        TuneError::InvalidBound { field, .. } => assert_eq!(field, "hard_hi"),
        e => panic!("{e:?}"),
    }
    assert!(matches!(
        err(SearchSpace::new(vec![
            Param::new("a", 1.0, 2.0),
            Param::new("a", 1.0, 2.0)
        ])),
        TuneError::DuplicateName { .. }
    ));
    let space = SearchSpace::new(vec![Param::new("a", 1.0, 2.0), Param::new("b", 1.0, 2.0)]);
    assert!(matches!(
        tune(&space, Budget::new(2), None, f),
        Err(TuneError::InvalidBudget {
            field: "evaluations",
            ..
        })
    ));
    let mut b = Budget::new(50);
    b.edge_tolerance = 0.5;
    assert!(matches!(
        tune(&space, b, None, f),
        Err(TuneError::InvalidBudget {
            field: "edge_tolerance",
            ..
        })
    ));
    let mut b = Budget::new(50);
    b.polish_step = 0.5;
    assert!(matches!(
        tune(&space, b, None, f),
        Err(TuneError::InvalidBudget {
            field: "polish_step",
            ..
        })
    ));
    assert_eq!(
        tune(&space, Budget::new(50), Some(&[1.0]), f),
        Err(TuneError::StartDimension {
            expected: 2,
            got: 1
        })
    );
    assert!(matches!(
        tune(&space, Budget::new(50), Some(&[1.5, 3.0]), f),
        Err(TuneError::StartOutsideBox { ref param, .. }) if param == "b"
    ));
    assert!(matches!(
        tune(&space, Budget::new(50), None, |_| Evaluation::Finite(
            f64::NAN
        )),
        Err(TuneError::NonFiniteObjective { .. })
    ));
}

#[test]
fn a_converged_run_restarts_as_often_as_the_budget_says() {
    let space = SearchSpace::new(vec![Param::new("a", 0.1, 10.0), Param::new("b", 0.1, 10.0)]);
    let f = shifted_quadratic(&[0.7, 3.0], &[1.0, 1.0]);
    let mut budget = Budget::new(1000);
    budget.polish_step = 0.0;
    budget.restarts = 0;
    let once = tune(&space, budget, None, &f).unwrap();
    assert_eq!(once.runs, 1);
    budget.restarts = 2;
    let more = tune(&space, budget, None, &f).unwrap();
    // A restart that improves nothing ends the search, so 2 or 3 runs.
    assert!(more.runs == 2 || more.runs == 3, "{}", more.runs);
    // The first run's history is a prefix of the restarted search's, so the
    // restarts never lose the point found first.
    assert_eq!(more.history[..once.history.len()], once.history[..]);
    assert!(more.best_j <= once.best_j);
    assert!(more.evaluations > once.evaluations);
}
