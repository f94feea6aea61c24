//! Unit tests of the network part's fused passes (private kernels).

use super::*;

/// The explicit four-lane pass (AVX2, where the CPU has it) gives the
/// portable pass's sums and updates bit for bit, for lengths with and
/// without a tail and all three kinds of update; the two-column pass
/// gives the one-column pass's, column by column.
#[test]
#[cfg(target_arch = "x86_64")]
fn simd_pass_is_the_portable_pass_bit_for_bit() {
    let Some(v3) = pulp::x86::V3::try_new() else {
        return;
    };
    // deterministic, irregular values of both signs and mixed magnitudes
    let v = |i: usize, k: f64| (i as f64 * k).sin() * 10f64.powi((i % 7) as i32 - 3);
    for len in [1, 3, 4, 5, 16, 31, 32, 113] {
        let w: Vec<f64> = (0..len).map(|i| v(i, 1.3)).collect();
        let s: Vec<f64> = (0..len).map(|i| v(i, 0.7).abs()).collect();
        let d: Vec<f64> = (0..len).map(|i| 1.0 - 1e-3 * v(i, 2.1).abs()).collect();
        let k: Vec<f64> = (0..len).map(|i| 1e-2 * v(i, 0.3).abs()).collect();
        let (dc, kz, z) = (0.999, 0.37, -1.7);
        let cases: [(Update<'_>, bool); 3] = [
            (Update::None, false),
            (Update::Scalar { d: dc, kz }, true),
            (Update::Diagonal { d: &d, k: &k, z }, true),
        ];
        for (update, writes) in cases {
            let (mut a, mut b) = (vec![0.0; len], vec![0.0; len]);
            let wide = fused_column_simd(v3, &w, &s, update, writes.then_some(&mut a[..]));
            let port = match update {
                Update::None => fused_column(&w, &s, (&s, &s), None, |_, _, _, _| 0.0),
                Update::Scalar { d, kz } => {
                    let upd = |wi: f64, si: f64, _: f64, _: f64| d.mul_add(wi, kz * si);
                    fused_column(&w, &s, (&s, &s), Some(&mut b), upd)
                }
                Update::Diagonal { d, k, z } => {
                    let upd = |wi: f64, si: f64, d: f64, k: f64| d.mul_add(wi, k * z * si);
                    fused_column(&w, &s, (d, k), Some(&mut b), upd)
                }
            };
            assert_eq!(wide.0.to_bits(), port.0.to_bits(), "dot, len {len}");
            assert_eq!(wide.1.to_bits(), port.1.to_bits(), "norm², len {len}");
            let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&a), bits(&b), "update, len {len}");
        }
        // two columns in one loop: each column's single-column pass, bit for bit
        let w1: Vec<f64> = (0..len).map(|i| v(i, 0.9) - 0.3).collect();
        let (dc1, kz1) = (0.998, -2.1);
        for writes in [false, true] {
            let (mut a0, mut a1) = (vec![0.0; len], vec![0.0; len]);
            let upd = writes.then(|| ([(dc, kz), (dc1, kz1)], [&mut a0[..], &mut a1[..]]));
            let pair = fused_pair_simd(v3, [&w, &w1], &s, upd);
            let (mut b0, mut b1) = (vec![0.0; len], vec![0.0; len]);
            let (u0, u1) = match writes {
                false => (Update::None, Update::None),
                true => (
                    Update::Scalar { d: dc, kz },
                    Update::Scalar { d: dc1, kz: kz1 },
                ),
            };
            let one = [
                fused_column_simd(v3, &w, &s, u0, writes.then_some(&mut b0[..])),
                fused_column_simd(v3, &w1, &s, u1, writes.then_some(&mut b1[..])),
            ];
            for k in 0..2 {
                assert_eq!(
                    pair[k].0.to_bits(),
                    one[k].0.to_bits(),
                    "pair dot {k}, len {len}"
                );
                assert_eq!(
                    pair[k].1.to_bits(),
                    one[k].1.to_bits(),
                    "pair norm² {k}, len {len}"
                );
            }
            let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(
                (bits(&a0), bits(&a1)),
                (bits(&b0), bits(&b1)),
                "pair update, len {len}"
            );
        }
    }
}
