//! Accuracy of the four-lane `exp`, `expm1` and `tanh` against the platform
//! libm (glibc: `exp` correctly rounded in nearly all cases, `expm1` and
//! `tanh` within 1 ulp), in units in the last place, over seeded random
//! arguments in every range the functions treat differently, plus the
//! special values. An error of our function of `a` ulp and of the
//! reference of `b` ulp can show as up to `a + b` here, so each bound is
//! the documented accuracy plus the reference's.

use neurobarrier_lanes::{
    exp_in_place, exp_lanes, expm1_in_place, expm1_lanes, tanh_in_place, tanh_lanes,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Distance in ulp between two finite doubles (0 for equal values,
/// including `+0` and `−0`).
fn ulps(a: f64, b: f64) -> u64 {
    let key = |x: f64| {
        let i = x.to_bits() as i64;
        if i < 0 { i64::MIN - i } else { i }
    };
    key(a).abs_diff(key(b))
}

fn worst(
    f: fn([f64; 4]) -> [f64; 4],
    reference: fn(f64) -> f64,
    lo: f64,
    hi: f64,
    seed: u64,
) -> (u64, f64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut worst, mut at) = (0, f64::NAN);
    for _ in 0..250_000 {
        let x: [f64; 4] = std::array::from_fn(|_| rng.random_range(lo..hi));
        let y = f(x);
        for l in 0..4 {
            let d = ulps(y[l], reference(x[l]));
            if d > worst {
                (worst, at) = (d, x[l]);
            }
        }
    }
    (worst, at)
}

/// Asserts that `f` is within `bound` ulp of `reference` on every range.
fn check(
    name: &str,
    f: fn([f64; 4]) -> [f64; 4],
    reference: fn(f64) -> f64,
    ranges: &[(f64, f64)],
    bound: u64,
    seed: u64,
) {
    for (i, &(lo, hi)) in ranges.iter().enumerate() {
        let (w, at) = worst(f, reference, lo, hi, seed + i as u64);
        assert!(w <= bound, "{name} on [{lo}, {hi}]: {w} ulp at {at}");
    }
}

#[test]
fn exp_is_within_one_ulp_of_libm() {
    let ranges = [
        (-745.0, 709.7),
        (-1.0, 1.0),
        (-0.35, 0.35),
        (-1e-9, 1e-9),
        (-745.13, -708.0), // subnormal results
        (700.0, 709.78),
        (-60.0, 0.0), // the regressor's arguments −(ξ − c)²/Δ²
    ];
    check("exp", exp_lanes, f64::exp, &ranges, 1, 0);
}

#[test]
fn expm1_is_within_two_ulp_of_libm() {
    let ranges = [
        (-40.0, 40.0),
        (-0.35, 0.35),
        (-1e-12, 1e-12),
        (-3.0, 3.0),
        (-700.0, 709.7),
    ];
    check("expm1", expm1_lanes, f64::exp_m1, &ranges, 2, 10);
}

#[test]
fn tanh_is_within_three_ulp_of_libm() {
    let ranges = [
        (-25.0, 25.0),
        (-1.0, 1.0),
        (-0.1, 0.1),
        (-1e-9, 1e-9),
        (-1e-300, 1e-300),
    ];
    check("tanh", tanh_lanes, f64::tanh, &ranges, 3, 20);
}

#[test]
fn special_values() {
    let inf = f64::INFINITY;
    let e = exp_lanes([0.0, -0.0, inf, -inf]);
    assert_eq!(e, [1.0, 1.0, inf, 0.0]);
    let e = exp_lanes([710.0, 709.78, -745.2, -745.13]);
    assert_eq!(e[0], inf);
    assert!(e[1].is_finite() && e[1] > 1.7e308);
    assert_eq!(e[2], 0.0);
    assert_eq!(e[3], f64::from_bits(1), "the smallest subnormal");
    let m = expm1_lanes([0.0, -0.0, inf, -inf]);
    assert_eq!(
        m.map(f64::to_bits),
        [0.0f64, -0.0, inf, -1.0].map(f64::to_bits)
    );
    assert_eq!(
        expm1_lanes([-40.0, 1e-310, 800.0, -1e-310])[..3],
        [-1.0, 1e-310, inf]
    );
    let t = tanh_lanes([0.0, -0.0, inf, -inf]);
    assert_eq!(
        t.map(f64::to_bits),
        [0.0f64, -0.0, 1.0, -1.0].map(f64::to_bits)
    );
    assert_eq!(
        tanh_lanes([30.0, -30.0, 5e-324, -5e-324]),
        [1.0, -1.0, 5e-324, -5e-324]
    );
    for f in [exp_lanes, expm1_lanes, tanh_lanes] {
        let y = f([f64::NAN, 1.0, -f64::NAN, 2.0]);
        assert!(y[0].is_nan() && y[2].is_nan() && y[1].is_finite() && y[3].is_finite());
    }
}

#[test]
fn tanh_is_odd_and_monotone_on_a_fine_grid() {
    let mut prev = -1.0;
    for i in -40_000..=40_000 {
        let x = i as f64 * 5e-4;
        let [a, b, _, _] = tanh_lanes([x, -x, 0.0, 0.0]);
        assert_eq!(a.to_bits(), (-b).to_bits(), "odd at {x}");
        assert!(a >= prev, "monotone at {x}");
        assert!(a.abs() <= 1.0);
        prev = a;
    }
}

/// Each slice function with its four-lane function.
type Pair = (fn(&mut [f64]), fn([f64; 4]) -> [f64; 4]);
const PAIRS: [Pair; 3] = [
    (exp_in_place, exp_lanes),
    (expm1_in_place, expm1_lanes),
    (tanh_in_place, tanh_lanes),
];

#[test]
fn slices_match_the_lane_functions_for_every_length() {
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    for len in 0..=13 {
        let xs: Vec<f64> = (0..len).map(|_| rng.random_range(-5.0..5.0)).collect();
        for (slice_fn, lane_fn) in PAIRS {
            let mut ys = xs.clone();
            slice_fn(&mut ys);
            for (i, (&x, &y)) in xs.iter().zip(&ys).enumerate() {
                // the lane function, with this entry in lane i % 4
                let mut v = [0.0; 4];
                v[i % 4] = x;
                assert_eq!(
                    y.to_bits(),
                    lane_fn(v)[i % 4].to_bits(),
                    "len {len}, entry {i}"
                );
            }
        }
    }
}

/// The dispatched slice functions (AVX2 registers on a CPU that has them)
/// give the portable lane functions' bits on every argument class:
/// ordinary, tiny, subnormal, huge, overflowing, ±0, ±∞ and NaN.
#[test]
fn dispatched_kernels_are_the_portable_ones_bit_for_bit() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut xs: Vec<f64> = (0..40_000)
        .map(|i| {
            let m: f64 = rng.random_range(-1.0..1.0);
            m * [1e-300, 1e-12, 0.3, 2.0, 40.0, 700.0, 750.0, 1e5][i % 8]
        })
        .collect();
    xs.extend([
        0.0,
        -0.0,
        f64::INFINITY,
        -f64::INFINITY,
        f64::NAN,
        5e-324,
        -5e-324,
    ]);
    for (slice_fn, lane_fn) in PAIRS {
        let mut ys = xs.clone();
        slice_fn(&mut ys);
        for (c, y) in xs.chunks(4).zip(ys.chunks(4)) {
            let mut v = [0.0; 4];
            v[..c.len()].copy_from_slice(c);
            let p = lane_fn(v);
            for l in 0..c.len() {
                // NaN in, NaN out (its sign and payload carry no meaning)
                if y[l].is_nan() && p[l].is_nan() {
                    continue;
                }
                assert_eq!(y[l].to_bits(), p[l].to_bits(), "x = {:e}", c[l]);
            }
        }
    }
}
