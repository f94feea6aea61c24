//! Pareto fronts and the 2-D hypervolume against brute force: the
//! O(n²) dominance definition and the area of a union of rectangles on the
//! grid of their coordinates (inclusion of each grid cell), on random point
//! sets, plus closed-form cases.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use stats::StatsError;
use stats::pareto::{Point, hypervolume, pareto_front};

/// The area of `∪ [e_i, r.e] × [f_i, r.f]` by summing the grid cells (of
/// the distinct coordinates) that some rectangle covers.
fn union_area(points: &[Point], r: Point) -> f64 {
    let inside: Vec<Point> = points
        .iter()
        .filter(|p| {
            p.error.is_finite() && p.effort.is_finite() && p.error < r.error && p.effort < r.effort
        })
        .copied()
        .collect();
    let mut xs: Vec<f64> = inside.iter().map(|p| p.error).chain([r.error]).collect();
    let mut ys: Vec<f64> = inside.iter().map(|p| p.effort).chain([r.effort]).collect();
    xs.sort_by(f64::total_cmp);
    ys.sort_by(f64::total_cmp);
    xs.dedup();
    ys.dedup();
    let mut area = 0.0;
    for i in 0..xs.len() - 1 {
        for j in 0..ys.len() - 1 {
            let (cx, cy) = (0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1]));
            if inside.iter().any(|p| p.error <= cx && p.effort <= cy) {
                area += (xs[i + 1] - xs[i]) * (ys[j + 1] - ys[j]);
            }
        }
    }
    area
}

#[test]
fn front_and_hypervolume_match_brute_force_on_random_sets() {
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for trial in 0..200 {
        let n = rng.random_range(0..25);
        let mut pts: Vec<Point> = (0..n)
            .map(|_| {
                // Coarse values so that ties and duplicates occur.
                Point::new(
                    f64::from(rng.random_range(0..12u8)) * 0.1,
                    f64::from(rng.random_range(0..12u8)) * 10.0,
                )
            })
            .collect();
        if trial % 5 == 0 && n > 0 {
            pts[0] = Point::new(f64::NAN, 1.0);
        }
        let front = pareto_front(&pts);
        // Brute force: finite, dominated by none, first of its duplicates.
        let want: Vec<usize> = (0..pts.len())
            .filter(|&i| {
                let p = pts[i];
                p.error.is_finite()
                    && p.effort.is_finite()
                    && !pts.iter().any(|q| q.dominates(&p))
                    && !pts[..i].contains(&p)
            })
            .collect();
        let mut sorted = front.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, want, "trial {trial}");
        // Ordered by increasing error, strictly decreasing effort.
        for w in front.windows(2) {
            assert!(pts[w[0]].error < pts[w[1]].error);
            assert!(pts[w[0]].effort > pts[w[1]].effort);
        }
        let r = Point::new(1.0, 100.0);
        let hv = hypervolume(&pts, r).unwrap();
        let bf = union_area(&pts, r);
        assert!(
            (hv - bf).abs() <= 1e-9 * bf.max(1.0),
            "trial {trial}: {hv} vs {bf}"
        );
    }
}

#[test]
fn closed_form_cases() {
    let r = Point::new(4.0, 4.0);
    // One point: a rectangle.
    assert_eq!(hypervolume(&[Point::new(1.0, 2.0)], r).unwrap(), 3.0 * 2.0);
    // A staircase (1,3), (2,2), (3,1): strips of width 1 and heights 1, 2, 3.
    let stairs = [
        Point::new(3.0, 1.0),
        Point::new(1.0, 3.0),
        Point::new(2.0, 2.0),
    ];
    assert_eq!(hypervolume(&stairs, r).unwrap(), 6.0);
    assert_eq!(pareto_front(&stairs), vec![1, 2, 0]);
    // A dominated point adds nothing; a point beyond the reference neither.
    let more = [
        stairs[0],
        stairs[1],
        stairs[2],
        Point::new(3.0, 3.0),
        Point::new(0.5, 5.0),
    ];
    assert_eq!(hypervolume(&more, r).unwrap(), 6.0);
    assert_eq!(pareto_front(&more), vec![4, 1, 2, 0]);
    // Empty, single and non-finite inputs.
    assert!(pareto_front(&[]).is_empty());
    assert_eq!(hypervolume(&[], r).unwrap(), 0.0);
    assert_eq!(pareto_front(&[Point::new(1.0, 1.0)]), vec![0]);
    let bad = [Point::new(f64::INFINITY, 0.0), Point::new(1.0, f64::NAN)];
    assert!(pareto_front(&bad).is_empty());
    assert_eq!(hypervolume(&bad, r).unwrap(), 0.0);
    assert!(matches!(
        hypervolume(&stairs, Point::new(f64::NAN, 1.0)),
        Err(StatsError::InvalidParameter {
            name: "reference.error",
            ..
        })
    ));
}
