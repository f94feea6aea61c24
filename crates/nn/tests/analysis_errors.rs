//! Typed errors of the analysis entry points and the compression matrix.

use neurobarrier_nn::analysis::weight_analysis;
use neurobarrier_nn::size::SizeLimit;
use neurobarrier_nn::{CompressionMatrix, ConventionalRbf, Dcrbf, GridSpec, NnError};

fn spec(levels: &[f64]) -> GridSpec {
    GridSpec::uniform(2, levels, 1.0)
}

#[test]
fn weight_analysis_rejects_bad_arguments() {
    let conv = ConventionalRbf::new(2, &spec(&[-1.0, 1.0])).unwrap();
    let dc = Dcrbf::new(2, &spec(&[-1.0, 1.0]), false).unwrap();
    let z = vec![0.1; 4 * 5];
    let g = vec![1.0; 5];
    assert!(weight_analysis(&conv, &dc, &z, &g).is_ok());

    // Networks that do not describe the same grid / joints.
    let dc3 = Dcrbf::new(3, &spec(&[-1.0, 1.0]), false).unwrap();
    assert!(matches!(
        weight_analysis(&conv, &dc3, &z, &g),
        Err(NnError::Incompatible { .. })
    ));
    let dc_other = Dcrbf::new(2, &spec(&[-1.0, 0.5]), false).unwrap();
    assert!(matches!(
        weight_analysis(&conv, &dc_other, &z, &g),
        Err(NnError::Incompatible { .. })
    ));
    // A normalised DCRBF is not AᵀS.
    let dc_norm = Dcrbf::new(2, &spec(&[-1.0, 1.0]), true).unwrap();
    assert!(matches!(
        weight_analysis(&conv, &dc_norm, &z, &g),
        Err(NnError::Incompatible { .. })
    ));

    // Shapes.
    assert!(matches!(
        weight_analysis(&conv, &dc, &z[..19], &g),
        Err(NnError::InputLength { .. })
    ));
    assert!(matches!(
        weight_analysis(&conv, &dc, &[], &g),
        Err(NnError::InputLength { .. })
    ));
    assert!(matches!(
        weight_analysis(&conv, &dc, &z, &g[..4]),
        Err(NnError::InputLength { .. })
    ));

    // Non-finite data.
    let mut zb = z.clone();
    zb[7] = f64::NAN;
    assert!(matches!(
        weight_analysis(&conv, &dc, &zb, &g),
        Err(NnError::NonFiniteInput {
            what: "z_samples",
            index: 7,
            ..
        })
    ));
    let mut gb = g.clone();
    gb[2] = f64::INFINITY;
    assert!(matches!(
        weight_analysis(&conv, &dc, &z, &gb),
        Err(NnError::NonFiniteInput {
            what: "targets",
            index: 2,
            ..
        })
    ));
}

#[test]
fn compression_matrix_errors() {
    assert_eq!(
        CompressionMatrix::new(0, 4).unwrap_err(),
        NnError::ZeroJoints
    );
    assert!(matches!(
        CompressionMatrix::new(2, 0),
        Err(NnError::InvalidParameter { .. })
    ));
    assert!(matches!(
        CompressionMatrix::new(16, 1 << 20),
        Err(NnError::TooLarge { .. })
    ));
    assert!(matches!(
        CompressionMatrix::new(17, 2),
        Err(NnError::TooManyJoints { n: 17, max: 16 })
    ));
    // Dense A over the limit is refused with its byte count: 2^24 × 96 × 8 B.
    let a = CompressionMatrix::new(6, 16).unwrap();
    match a.to_dense(SizeLimit::default()) {
        Err(NnError::TooLarge { bytes, .. }) => assert_eq!(bytes, (1u128 << 24) * 96 * 8),
        other => panic!("expected TooLarge, got {other:?}"),
    }
    assert!(matches!(
        neurobarrier_nn::analysis::kappa(&a, SizeLimit::default()),
        Err(NnError::TooLarge { .. })
    ));
}

/// Forcing the closed form (as for sizes where `A` cannot be formed) gives the
/// same `W_k*` as the SVD pseudo-inverse path, and `ΔW` is then exactly 0.
#[test]
fn closed_form_path_matches_svd_path() {
    use neurobarrier_nn::analysis::{AnalysisOptions, Projection, weight_analysis_with};
    let spec = GridSpec::uniform(2, &[-1.0, 0.0, 1.0], 1.2);
    let conv = ConventionalRbf::new(2, &spec).unwrap();
    let dc = Dcrbf::new(2, &spec, false).unwrap();
    let z: Vec<f64> = (0..4 * 200)
        .map(|i| (0.37 * i as f64).sin() * 1.3)
        .collect();
    let g: Vec<f64> = z
        .chunks(4)
        .map(|r| (r[0] * r[3]).cos() + r[1] * r[2])
        .collect();
    let svd = weight_analysis(&conv, &dc, &z, &g).unwrap();
    let closed = weight_analysis_with(
        &conv,
        &dc,
        &z,
        &g,
        &AnalysisOptions {
            svd_max_rows: 0,
            ..AnalysisOptions::default()
        },
    )
    .unwrap();
    assert_eq!(svd.projection, Projection::SvdPseudoinverse);
    assert_eq!(closed.projection, Projection::AnovaClosedForm);
    let scale0 = svd
        .w_star
        .as_slice()
        .iter()
        .fold(1.0f64, |m, v| m.max(v.abs()));
    assert!(svd.anova_vs_svd.unwrap() < 1e-10 * scale0);
    assert_eq!(closed.anova_vs_svd, None);
    let scale = svd
        .w_star
        .as_slice()
        .iter()
        .fold(1.0f64, |m, v| m.max(v.abs()));
    for (a, b) in svd
        .w_k_star
        .as_slice()
        .iter()
        .zip(closed.w_k_star.as_slice())
    {
        assert!((a - b).abs() <= 1e-10 * scale);
    }
    assert_eq!(closed.max_abs_delta_w, 0.0);
    assert!(
        (svd.residual_projected - closed.residual_projected).abs()
            <= 1e-8 * (1.0 + svd.residual_projected)
    );
    assert!(closed.residual_direct <= closed.residual_projected + 1e-9);
    // The conventional class contains the DCRBF class (range(φA) ⊆ range(φ)).
    assert!(svd.residual_conventional <= svd.residual_direct + 1e-9 * (1.0 + svd.residual_direct));
    assert!(svd.rank_phi <= 81);
}
