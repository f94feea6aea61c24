//! Typed errors of the analysis entry points and the compression matrix.

use nn::analysis::weight_analysis;
use nn::size::SizeLimit;
use nn::{CompressionMatrix, ConventionalRbf, Dcrbf, GridSpec, NnError};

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
        nn::analysis::kappa(&a, SizeLimit::default()),
        Err(NnError::TooLarge { .. })
    ));
}
