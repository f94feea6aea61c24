//! Network values against the direct formulas, the adaptive law against hand
//! computations, and every construction / hot-path error kind.

use neurobarrier_nn::size::SizeLimit;
use neurobarrier_nn::{
    ConventionalRbf, Dcrbf, GridSpec, LearningGain, NnError, RbfNetwork, SigmaModification,
    Weights, WidthConvention,
};

fn paper_spec(width: f64) -> GridSpec {
    GridSpec::uniform(4, &[-1.0, 1.0], width)
}

/// Direct `exp(−‖x − c‖²/den)`, written out independently of the crate.
fn gauss(x: &[f64], c: &[f64], den: f64) -> f64 {
    (-x.iter().zip(c).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / den).exp()
}

/// Centre of sub-node `c` for per-dimension levels, first dimension fastest
/// (the documented ordering), decoded here by hand.
fn sub_centre(levels: &[Vec<f64>], c: usize) -> Vec<f64> {
    let mut rest = c;
    levels
        .iter()
        .map(|l| {
            let v = l[rest % l.len()];
            rest /= l.len();
            v
        })
        .collect()
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn gaussian_matches_direct_formula_and_width_conventions() {
    let x = [0.3, -0.7, 1.2];
    let c = [1.0, -1.0, 0.5];
    let r2: f64 = 0.7f64.powi(2) + 0.3f64.powi(2) + 0.7f64.powi(2);
    assert!(close(
        neurobarrier_nn::gaussian(&x, &c, 2.0),
        (-r2 / 2.0).exp(),
        1e-15
    ));
    // Δ = √2 and b = 1 (2b² = 2) are the same basis.
    let mut a = GridSpec::uniform(1, &[-1.0, 1.0], 2f64.sqrt());
    let mut b = a.clone();
    b.width = 1.0;
    b.width_convention = WidthConvention::TwoBSquared;
    assert!(close(a.denominator(), b.denominator(), 1e-15));
    a.width = 3.0;
    assert_eq!(a.denominator(), 9.0);
}

#[test]
fn conventional_nodes_are_gaussians_of_the_whole_input_in_eq65_order() {
    // n = 2, d = 2, unequal level counts to pin the ordering.
    let levels = vec![vec![-1.0, 0.5, 1.0], vec![-0.5, 2.0]];
    let spec = GridSpec {
        levels: levels.clone(),
        width: 1.3,
        width_convention: WidthConvention::Delta,
    };
    let net = ConventionalRbf::new(2, &spec).unwrap();
    assert_eq!(net.num_nodes(), 36);
    assert_eq!(net.input_dim(), 4);
    let z = [0.2, -0.4, 0.9, 1.5];
    let mut s = vec![0.0; 36];
    net.regressor(&z, &mut s);
    for k1 in 0..6 {
        for k2 in 0..6 {
            // Joint 1's sub-index fastest (65).
            let k = k1 + 6 * k2;
            let mut c = sub_centre(&levels, k1);
            c.extend(sub_centre(&levels, k2));
            assert!(close(s[k], gauss(&z, &c, 1.3 * 1.3), 1e-14), "node {k}");
        }
    }
    let mut f = vec![0.0; 36];
    net.regressor_factored(&z, &mut f);
    for (a, b) in s.iter().zip(&f) {
        assert!(close(*a, *b, 1e-13));
    }
}

#[test]
fn dcrbf_regressor_matches_eq36_by_hand() {
    let spec = paper_spec(2f64.sqrt());
    let levels = spec.levels.clone();
    let net = Dcrbf::new(3, &spec, false).unwrap();
    assert_eq!(net.num_nodes(), 48);
    let z: Vec<f64> = (0..12).map(|i| ((i as f64) * 0.37).sin()).collect();
    let mut s = vec![0.0; 48];
    net.regressor(&z, &mut s);
    let f = |j: usize, c: usize| gauss(&z[4 * j..4 * j + 4], &sub_centre(&levels, c), 2.0);
    let sig = |j: usize| (0..16).map(|c| f(j, c)).sum::<f64>();
    for j in 0..3 {
        let others: f64 = (0..3).filter(|&l| l != j).map(sig).product();
        for c in 0..16 {
            assert!(close(s[16 * j + c], f(j, c) * others, 1e-13), "({j},{c})");
        }
    }
    let p: f64 = (0..3).map(sig).product();
    assert!(close(net.regressor_scale(&z), p, 1e-13));
    let mut sums = [0.0; 3];
    net.block_sums(&z, &mut sums);
    for (j, v) in sums.iter().enumerate() {
        assert!(close(*v, sig(j), 1e-13));
    }
}

#[test]
fn dcrbf_underflowing_block_gives_zeros_not_nan() {
    // Joint 2 is so far from every centre that all its Gaussians underflow:
    // σ_2 = 0, so every entry is exactly 0 (dividing P by σ_2 would be 0/0).
    let net = Dcrbf::new(3, &paper_spec(1.0), false).unwrap();
    let mut z = vec![0.1; 12];
    for v in &mut z[4..8] {
        *v = 1e3;
    }
    let mut s = vec![1.0; 48];
    net.regressor(&z, &mut s);
    assert!(s.iter().all(|&v| v == 0.0));
    assert_eq!(net.regressor_scale(&z), 0.0);
}

#[test]
fn normalised_dcrbf_is_printed_regressor_over_scale_and_sums_to_one() {
    let spec = paper_spec(1.5);
    let plain = Dcrbf::new(2, &spec, false).unwrap();
    let norm = Dcrbf::new(2, &spec, true).unwrap();
    assert!(norm.normalised() && !plain.normalised());
    let z = [0.3, -0.2, 0.8, -1.1, 0.0, 0.4, -0.6, 0.9];
    let (mut a, mut b) = (vec![0.0; 32], vec![0.0; 32]);
    plain.regressor(&z, &mut a);
    norm.regressor(&z, &mut b);
    let p = plain.regressor_scale(&z);
    for (x, y) in a.iter().zip(&b) {
        assert!(close(x / p, *y, 1e-13));
    }
    for block in b.chunks(16) {
        assert!(close(block.iter().sum::<f64>(), 1.0, 1e-14));
    }
    // Far away: the printed regressor is 0, the normalised one still sums to 1.
    let far = [50.0; 8];
    norm.regressor(&far, &mut b);
    for block in b.chunks(16) {
        assert!(close(block.iter().sum::<f64>(), 1.0, 1e-14));
    }
}

#[test]
fn gradient_step_and_weight_derivative_match_hand_computation() {
    // n = 1, d = 1, levels {−1, 1}, Δ = 1: at z = 0 both nodes are e^{−1}.
    let net = Dcrbf::new(1, &GridSpec::uniform(1, &[-1.0, 1.0], 1.0), false).unwrap();
    let mut s = [0.0; 2];
    net.regressor(&[0.0], &mut s);
    let e1 = (-1.0f64).exp();
    assert!(close(s[0], e1, 1e-15) && close(s[1], e1, 1e-15));
    // Two outputs: γ = 0 scalar Q = 10, θ = 0.1; γ = 1 diagonal Q = (2, 4), θ = 0.5.
    let law = SigmaModification {
        q: vec![
            LearningGain::Scalar(10.0),
            LearningGain::Diagonal(vec![2.0, 4.0]),
        ],
        theta: vec![0.1, 0.5],
    };
    let w0 = Weights::from_col_major(2, 2, vec![0.5, -0.25, 1.0, 2.0]).unwrap();
    let err = [2.0, -1.0];
    let hand_dot = [
        10.0 * (e1 * 2.0 - 0.1 * 0.5),
        10.0 * (e1 * 2.0 - 0.1 * -0.25),
        2.0 * (-e1 - 0.5 * 1.0),
        4.0 * (-e1 - 0.5 * 2.0),
    ];
    let mut dw = Weights::zeros(2, 2);
    net.weight_derivative(&w0, &s, &err, &law, &mut dw);
    for (a, b) in dw.as_slice().iter().zip(&hand_dot) {
        assert!(close(*a, *b, 1e-15));
    }
    let mut w = w0.clone();
    net.gradient_step(&mut w, &s, &err, &law, 0.01);
    for ((a, w0), d) in w.as_slice().iter().zip(w0.as_slice()).zip(&hand_dot) {
        assert!(close(*a, w0 + 0.01 * d, 1e-15));
    }
    let mut y = [0.0; 2];
    net.output(&w0, &s, &mut y);
    assert!(close(y[0], e1 * 0.25, 1e-15) && close(y[1], e1 * 3.0, 1e-15));
}

#[test]
fn construction_errors_are_typed() {
    let good = paper_spec(1.0);
    assert_eq!(
        Dcrbf::new(0, &good, false).unwrap_err(),
        NnError::ZeroJoints
    );
    assert_eq!(
        ConventionalRbf::new(0, &good).unwrap_err(),
        NnError::ZeroJoints
    );
    assert!(matches!(
        Dcrbf::new(17, &good, false),
        Err(NnError::TooManyJoints { n: 17, max: 16 })
    ));
    for w in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let spec = GridSpec {
            width: w,
            ..good.clone()
        };
        assert!(
            matches!(
                Dcrbf::new(2, &spec, false),
                Err(NnError::InvalidWidth { .. })
            ),
            "{w}"
        );
        assert!(matches!(
            ConventionalRbf::new(2, &spec),
            Err(NnError::InvalidWidth { .. })
        ));
    }
    let no_dims = GridSpec {
        levels: vec![],
        ..good.clone()
    };
    assert_eq!(
        Dcrbf::new(2, &no_dims, false).unwrap_err(),
        NnError::NoInputDims
    );
    let too_many = GridSpec::uniform(17, &[0.0], 1.0);
    assert!(matches!(
        Dcrbf::new(1, &too_many, false),
        Err(NnError::TooManyInputDims { d: 17, .. })
    ));
    let mut empty = good.clone();
    empty.levels[2].clear();
    assert_eq!(
        ConventionalRbf::new(2, &empty).unwrap_err(),
        NnError::EmptyLevels { dim: 2 }
    );
    let mut nonfinite = good.clone();
    nonfinite.levels[1][1] = f64::NAN;
    assert!(matches!(
        Dcrbf::new(2, &nonfinite, false),
        Err(NnError::NonFiniteLevel {
            dim: 1,
            index: 1,
            ..
        })
    ));
}

#[test]
fn conventional_n7_is_too_large_with_the_byte_figure() {
    let err = ConventionalRbf::new(7, &paper_spec(1.0)).unwrap_err();
    // 2^28 nodes; weights 7·2^28·8 B = 15 032 385 536 B; plus the regressor 2^31 B.
    let weights = 7u128 * (1 << 28) * 8;
    let total = 8u128 * (1 << 28) * 8;
    match &err {
        NnError::TooLarge { bytes, limit, .. } => {
            assert_eq!(*bytes, total);
            assert_eq!(*limit, 1 << 30);
        }
        e => panic!("expected TooLarge, got {e:?}"),
    }
    let msg = err.to_string();
    assert!(msg.contains(&weights.to_string()), "{msg}");
    assert!(msg.contains(&total.to_string()), "{msg}");
    // n = 6 fits the default 1 GiB policy; n = 7 fits a 20 GB limit (not built here).
    assert!(
        ConventionalRbf::with_limit(7, &paper_spec(1.0), 7, SizeLimit::new(20_000_000_000)).is_ok()
    );
    // DCRBF at n = 7 is tiny.
    let dc = Dcrbf::new(7, &paper_spec(1.0), false).unwrap();
    assert_eq!(dc.num_nodes(), 112);
    // Counts that overflow u128 are still a typed error.
    let huge = GridSpec::uniform(16, &[0.0; 64], 1.0);
    assert!(matches!(
        ConventionalRbf::new(16, &huge),
        Err(NnError::TooLarge {
            bytes: u128::MAX,
            ..
        })
    ));
    // Weights::try_zeros refuses sizes over the limit instead of aborting.
    assert!(matches!(
        Weights::try_zeros(1 << 40, 7, SizeLimit::default()),
        Err(NnError::TooLarge { .. })
    ));
}

#[test]
fn hot_path_errors_via_try_regressor() {
    let dc = Dcrbf::new(2, &paper_spec(1.0), false).unwrap();
    let conv = ConventionalRbf::new(2, &paper_spec(1.0)).unwrap();
    let mut s = vec![0.0; 32];
    assert_eq!(
        dc.try_regressor(&[0.0; 7], &mut s).unwrap_err(),
        NnError::InputLength {
            what: "input Z",
            expected: 8,
            got: 7
        }
    );
    assert_eq!(
        dc.try_regressor(&[0.0; 8], &mut s[..31]).unwrap_err(),
        NnError::InputLength {
            what: "regressor buffer",
            expected: 32,
            got: 31
        }
    );
    let mut z = [0.0; 8];
    z[5] = f64::NAN;
    assert!(matches!(
        dc.try_regressor(&z, &mut s),
        Err(NnError::NonFiniteInput { index: 5, .. })
    ));
    let mut big = vec![0.0; 256];
    z[5] = f64::NEG_INFINITY;
    assert!(matches!(
        conv.try_regressor(&z, &mut big),
        Err(NnError::NonFiniteInput { index: 5, .. })
    ));
    z[5] = 0.0;
    conv.try_regressor(&z, &mut big).unwrap();
    dc.try_regressor(&z, &mut s).unwrap();
    assert!(s.iter().chain(&big).all(|v| v.is_finite() && *v > 0.0));
}

#[test]
fn two_b_squared_convention_is_delta_sqrt2_b() {
    // exp(−r²/(2b²)) with b = 0.8 is exp(−r²/Δ²) with Δ = √2·0.8.
    let b = GridSpec {
        levels: vec![vec![-1.0, 0.0, 1.0]; 3],
        width: 0.8,
        width_convention: WidthConvention::TwoBSquared,
    };
    let d = GridSpec {
        width: 0.8 * 2f64.sqrt(),
        width_convention: WidthConvention::Delta,
        ..b.clone()
    };
    let (nb, nd) = (
        Dcrbf::new(2, &b, false).unwrap(),
        Dcrbf::new(2, &d, false).unwrap(),
    );
    let z = [0.1, 0.2, -0.3, 0.4, -0.5, 0.6];
    let (mut sb, mut sd) = (vec![0.0; 54], vec![0.0; 54]);
    nb.regressor(&z, &mut sb);
    nd.regressor(&z, &mut sd);
    for (x, y) in sb.iter().zip(&sd) {
        assert!(close(*x, *y, 1e-13));
    }
    // And against the direct formula with 2b² for the first node of joint 1
    // (centre (−1, −1, −1)), times σ_2 computed by hand.
    let sigma2: f64 = (0..27)
        .map(|c| gauss(&z[3..], &sub_centre(&b.levels, c), 2.0 * 0.64))
        .sum();
    assert!(close(
        sb[0],
        gauss(&z[..3], &[-1.0; 3], 2.0 * 0.64) * sigma2,
        1e-13
    ));
}

#[test]
fn conventional_fast_path_agrees_at_n4() {
    // 2^16 nodes, beyond the proptest range.
    let net = ConventionalRbf::new(4, &paper_spec(1.2)).unwrap();
    let z: Vec<f64> = (0..16).map(|i| (0.9 * i as f64).cos()).collect();
    let (mut s, mut f) = (vec![0.0; 1 << 16], vec![0.0; 1 << 16]);
    net.regressor(&z, &mut s);
    net.regressor_factored(&z, &mut f);
    for (a, b) in s.iter().zip(&f) {
        assert!(close(*a, *b, 1e-13));
    }
    // Spot-check one node against the direct formula with its hand-built centre.
    let k = 40_000usize;
    let mut c = Vec::new();
    let mut rest = k;
    for _ in 0..4 {
        c.extend(sub_centre(&paper_spec(1.0).levels, rest % 16));
        rest /= 16;
    }
    assert!(close(s[k], gauss(&z, &c, 1.44), 1e-13));
}
