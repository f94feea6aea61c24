//! The iBLF controller's first backstepping step (11), its `α̇` and the iBLF
//! terms of §3.1, laid out across joints: four joints per four-lane vector
//! (AVX2), up to eight joints per block, the `ln(1 + x)` parts of the
//! block's `2·8` arguments four at a time ([`poly_parts_simd`]).
//!
//! Every lane performs exactly the operations, in exactly the order, of the
//! per-joint path — [`JointTerms::new`](crate::iblf::JointTerms::new) and
//! [`virtual_control_from_terms`](crate::virtual_control::virtual_control_from_terms)
//! — so the results are theirs bit for bit (IEEE-754 `+ − × ÷` are correctly
//! rounded whatever the register width; the polynomials' fused multiply-adds
//! are `f64::mul_add` in the per-joint path, and Rust contracts no other
//! `a*b + c`). Arguments outside the polynomials' radius take the scalar `ln_1p`
//! branch of [`log1p_parts`] lane by lane. Unused lanes of the last vector
//! carry a harmless joint (`x = 0`, `k_a = k_1 = 1`) whose results are
//! dropped.

use crate::iblf::{SERIES_RADIUS, log1p_parts, poly_parts_simd};
use alloc::vec::Vec;
use pulp::bytemuck::{cast, cast_slice, cast_slice_mut};

/// Joints per block of [`first_step_lanes`]: two four-lane vectors, so the
/// block's `2·8` arguments of the `ln(1 + x)` parts fill four vectors.
const BLOCK: usize = 8;

/// Per-joint parameters padded to whole four-lane vectors (`⌈n/4⌉` of them;
/// unused lanes `k_a = k_1 = 1`), built once with the controller.
#[derive(Debug, Clone)]
pub(crate) struct LaneParams {
    /// Barrier `k_a` (rad).
    ka: Vec<[f64; 4]>,
    /// Gain `k_1` (1/s).
    k1: Vec<[f64; 4]>,
}

impl LaneParams {
    /// From the gains (length n each).
    pub(crate) fn new(ka: &[f64], k1: &[f64]) -> Self {
        let pad = |v: &[f64]| -> Vec<[f64; 4]> {
            v.chunks(4)
                .map(|c| {
                    let mut a = [1.0; 4];
                    a[..c.len()].copy_from_slice(c);
                    a
                })
                .collect()
        };
        Self {
            ka: pad(ka),
            k1: pad(k1),
        }
    }
}

/// The per-joint signals of one step, all of length n: inputs `x1, x2` and
/// the reference, outputs `e, z, α, α̇, g = k_a²/(k_a² − x1²)`.
pub(crate) struct JointSignals<'a> {
    pub(crate) x1: &'a [f64],
    pub(crate) x2: &'a [f64],
    pub(crate) xd: &'a [f64],
    pub(crate) xd_dot: &'a [f64],
    pub(crate) xd_ddot: &'a [f64],
    pub(crate) e: &'a mut [f64],
    pub(crate) z: &'a mut [f64],
    pub(crate) alpha: &'a mut [f64],
    pub(crate) alpha_dot: &'a mut [f64],
    pub(crate) g: &'a mut [f64],
}

/// `e`, `z`, `α`, `α̇`, `g` of every joint into `sig` and `V1 = Σ_i V1_i` (7)
/// (summed in joint order) as the return value, with four-lane vectors
/// (`S::F64_LANES == 4`); see the module docs.
#[inline(always)]
pub(crate) fn first_step_lanes<S: pulp::Simd>(
    simd: S,
    p: &LaneParams,
    sig: &mut JointSignals<'_>,
) -> f64 {
    debug_assert_eq!(S::F64_LANES, 4);
    let n = sig.x1.len();
    let mut v1 = 0.0;
    let mut j0 = 0;
    while j0 < n {
        let m = (n - j0).min(BLOCK);
        v1 = if m > 4 {
            block::<S, 2, 4>(simd, p, sig, j0, m, v1)
        } else {
            block::<S, 1, 2>(simd, p, sig, j0, m, v1)
        };
        j0 += m;
    }
    v1
}

/// Every joint's inputs are finite and inside the barrier: `|x_1i| < k_ai`
/// and `|x_di| < k_ai` (false for NaN; `k_a` is finite), `x_2i`, `ẋ_di`,
/// `ẍ_di` finite (`|v| < ∞`), four joints per vector (padding lanes are 0
/// against `k_a = 1`, inside).
#[inline(always)]
pub(crate) fn inputs_inside_lanes<S: pulp::Simd>(
    simd: S,
    p: &LaneParams,
    sig: &JointSignals<'_>,
) -> bool {
    let s = simd;
    let inf = s.splat_f64s(f64::INFINITY);
    let mut all = !0u64;
    for j0 in (0..sig.x1.len()).step_by(4) {
        let ka: S::f64s = cast(p.ka[j0 / 4]);
        // (no closure around the `simd` calls, see `block`)
        let m = s.and_m64s(
            s.and_m64s(below(s, sig.x1, j0, ka), below(s, sig.xd, j0, ka)),
            s.and_m64s(
                below(s, sig.x2, j0, inf),
                s.and_m64s(
                    below(s, sig.xd_dot, j0, inf),
                    below(s, sig.xd_ddot, j0, inf),
                ),
            ),
        );
        all &= lanes_all::<S>(m);
    }
    all != 0
}

/// All four lanes of the mask `m` as one word: all ones if every lane is
/// set, else 0 in at least one bit position per unset lane (`!= 0` iff all).
#[inline(always)]
fn lanes_all<S: pulp::Simd>(m: S::m64s) -> u64 {
    let l: [u64; 4] = cast(m);
    (l[0] & l[1]) & (l[2] & l[3])
}

/// `|v_j| < bound_j` for the lanes `j0 .. j0 + 4` of `v` (0 beyond its end).
#[inline(always)]
fn below<S: pulp::Simd>(simd: S, v: &[f64], j0: usize, bound: S::f64s) -> S::m64s {
    simd.less_than_f64s(simd.abs_f64s(load::<S>(v, j0, 0.0)), bound)
}

/// Lanes `j0 .. j0 + 4` of `s` as a vector (`pad` beyond the end of `s`).
#[inline(always)]
fn load<S: pulp::Simd>(s: &[f64], j0: usize, pad: f64) -> S::f64s {
    match s.get(j0..j0 + 4) {
        Some(c) => cast_slice::<f64, S::f64s>(c)[0],
        // the last one to three lanes by their count (a `copy_from_slice` of
        // a variable length is a `memcpy` call)
        None => cast(match *s.get(j0..).unwrap_or(&[]) {
            [a] => [a, pad, pad, pad],
            [a, b] => [a, b, pad, pad],
            [a, b, c] => [a, b, c, pad],
            _ => [pad; 4],
        }),
    }
}

/// Writes the lanes of `v` to `s[j0 ..]` (as many as fit).
#[inline(always)]
fn store<S: pulp::Simd>(s: &mut [f64], j0: usize, v: S::f64s) {
    match s.get_mut(j0..j0 + 4) {
        Some(c) => cast_slice_mut::<f64, S::f64s>(c)[0] = v,
        None => {
            let a: [f64; 4] = cast(v);
            match s.get_mut(j0..) {
                Some([x]) => *x = a[0],
                Some([x, y]) => (*x, *y) = (a[0], a[1]),
                Some([x, y, z]) => (*x, *y, *z) = (a[0], a[1], a[2]),
                _ => {}
            }
        }
    }
}

/// One block of `m ≤ 4V` joints from `j0` (`V` vectors; `W = 2V` argument
/// vectors: the `p = −e/a` of the block, then its `r = e/b`). Returns `v1`
/// plus the block's `V1_i` in joint order.
///
/// No closures around the `simd` calls: a closure does not inherit the AVX2
/// context of `pulp`'s dispatch, and its intrinsics would not inline.
#[inline(always)]
fn block<S: pulp::Simd, const V: usize, const W: usize>(
    simd: S,
    p: &LaneParams,
    sig: &mut JointSignals<'_>,
    j0: usize,
    m: usize,
    mut v1: f64,
) -> f64 {
    debug_assert_eq!(W, 2 * V);
    let s = simd;
    let zero = s.splat_f64s(0.0);
    let one = s.splat_f64s(1.0);
    let (mut ka, mut x1, mut xd, mut e) = ([zero; V], [zero; V], [zero; V], [zero; V]);
    let (mut a, mut b, mut ia, mut ib) = ([zero; V], [zero; V], [zero; V], [zero; V]);
    let mut args = [zero; W];
    for k in 0..V {
        let jk = j0 + 4 * k;
        ka[k] = cast(p.ka[jk / 4]);
        x1[k] = load::<S>(sig.x1, jk, 0.0);
        xd[k] = load::<S>(sig.xd, jk, 0.0);
        // JointTerms::inverses / arguments: 1/(k − x_d), 1/(k + x_d); p = −e/a, r = e/b
        a[k] = s.sub_f64s(ka[k], xd[k]);
        b[k] = s.add_f64s(ka[k], xd[k]);
        ia[k] = s.div_f64s(one, a[k]);
        ib[k] = s.div_f64s(one, b[k]);
        e[k] = s.sub_f64s(x1[k], xd[k]);
        args[k] = s.mul_f64s(s.neg_f64s(e[k]), ia[k]);
        args[V + k] = s.mul_f64s(e[k], ib[k]);
    }
    // polynomial lanes: x inside the radius, 0 outside (ln_1p below)
    let radius = s.splat_f64s(SERIES_RADIUS);
    let mut xs = [zero; W];
    let mut all_inside = !0u64;
    for w in 0..W {
        let inside = s.less_than_f64s(s.abs_f64s(args[w]), radius);
        xs[w] = s.select_f64s(inside, args[w], zero);
        all_inside &= lanes_all::<S>(inside);
    }
    let [mut ell, hsum, mut phi] = if W == 2 && m <= 2 {
        // one or two joints: p and r share one vector, [p0, p1, r0, r1]
        let (p, r): ([f64; 4], [f64; 4]) = (cast(xs[0]), cast(xs[1]));
        let [l, hs, f] = poly_parts_simd(s, cast([p[0], p[1], r[0], r[1]]));
        let split = |v: S::f64s| -> [S::f64s; W] {
            let a: [f64; 4] = cast(v);
            let mut out = [zero; W];
            out[0] = cast([a[0], a[1], a[0], a[1]]);
            out[1] = cast([a[2], a[3], a[2], a[3]]);
            out
        };
        [split(l), split(hs), split(f)]
    } else {
        let mut out = [[zero; W]; 3];
        for w in 0..W {
            [out[0][w], out[1][w], out[2][w]] = poly_parts_simd(s, xs[w]);
        }
        out
    };
    let mut h = [zero; W];
    for w in 0..W {
        h[w] = s.mul_f64s(s.mul_f64s(args[w], args[w]), hsum[w]);
    }
    if all_inside == 0 {
        // lanes outside the radius (real joints only; padding is x = 0): ln_1p
        for w in 0..W {
            let live = m.saturating_sub(4 * (w % V)).min(4);
            let x: [f64; 4] = cast(args[w]);
            let (mut l, mut hh, mut f): ([f64; 4], [f64; 4], [f64; 4]) =
                (cast(ell[w]), cast(h[w]), cast(phi[w]));
            for i in 0..live {
                let inside = x[i].abs() < SERIES_RADIUS;
                if !inside {
                    (l[i], hh[i], f[i]) = log1p_parts(x[i]);
                }
            }
            (ell[w], h[w], phi[w]) = (cast(l), cast(hh), cast(f));
        }
    }
    let half = s.splat_f64s(0.5);
    let two = s.splat_f64s(2.0);
    let neg_two = s.splat_f64s(-2.0);
    let mut v1_lanes = [[0.0f64; 4]; V];
    for k in 0..V {
        let (ka, xd, e, x1) = (ka[k], xd[k], e[k], x1[k]);
        let (a, b, ia, ib) = (a[k], b[k], ia[k], ib[k]);
        let (lp, hp, phi_p) = (ell[k], h[k], phi[k]);
        let (lr, hr, phi_r) = (ell[V + k], h[V + k], phi[V + k]);
        let jk = j0 + 4 * k;
        // JointTerms::from_parts
        let hk = s.mul_f64s(half, ka);
        let x1e = s.add_f64s(e, xd);
        let kk = s.mul_f64s(ka, ka);
        let g = s.div_f64s(kk, s.mul_f64s(s.sub_f64s(ka, x1e), s.add_f64s(ka, x1e)));
        let v1k = s.mul_f64s(hk, s.add_f64s(s.mul_f64s(a, hp), s.mul_f64s(b, hr)));
        let rho = s.mul_f64s(hk, s.add_f64s(s.mul_f64s(lp, ia), s.mul_f64s(lr, ib)));
        let (ia2, ib2) = (s.mul_f64s(ia, ia), s.mul_f64s(ib, ib));
        let lead = s.mul_f64s(s.mul_f64s(s.mul_f64s(s.mul_f64s(two, ka), xd), ia2), ib2);
        let tail = s.add_f64s(
            s.mul_f64s(s.mul_f64s(phi_r, ib2), ib),
            s.mul_f64s(s.mul_f64s(phi_p, ia2), ia),
        );
        let drho_de = s.mul_f64s(hk, s.add_f64s(lead, s.mul_f64s(e, tail)));
        let e2xd = s.add_f64s(e, s.mul_f64s(two, xd));
        let drho_dxd = s.mul_f64s(s.mul_f64s(s.mul_f64s(e2xd, g), ia), ib);
        // virtual_control_from_terms
        let x2 = load::<S>(sig.x2, jk, 0.0);
        let xd_dot = load::<S>(sig.xd_dot, jk, 0.0);
        let xd_ddot = load::<S>(sig.xd_ddot, jk, 0.0);
        let e_dot = s.sub_f64s(x2, xd_dot);
        let q = s.div_f64s(s.mul_f64s(s.sub_f64s(ka, x1), s.add_f64s(ka, x1)), kk);
        let q_dot = s.div_f64s(s.mul_f64s(s.mul_f64s(neg_two, x1), x2), kk);
        let rho_dot = s.add_f64s(s.mul_f64s(drho_de, e_dot), s.mul_f64s(drho_dxd, xd_dot));
        let nk1 = s.neg_f64s(cast(p.k1[jk / 4]));
        let alpha = s.add_f64s(s.mul_f64s(nk1, e), s.mul_f64s(s.mul_f64s(q, xd_dot), rho));
        let alpha_dot = s.add_f64s(
            s.add_f64s(
                s.mul_f64s(nk1, e_dot),
                s.mul_f64s(s.mul_f64s(xd_ddot, q), rho),
            ),
            s.mul_f64s(
                xd_dot,
                s.add_f64s(s.mul_f64s(q_dot, rho), s.mul_f64s(q, rho_dot)),
            ),
        );
        store::<S>(sig.e, jk, e);
        store::<S>(sig.alpha, jk, alpha);
        store::<S>(sig.alpha_dot, jk, alpha_dot);
        store::<S>(sig.z, jk, s.sub_f64s(x2, alpha));
        store::<S>(sig.g, jk, g);
        v1_lanes[k] = cast(v1k);
    }
    for i in 0..m {
        v1 += v1_lanes[i / 4][i % 4];
    }
    v1
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::iblf::JointTerms;
    use crate::virtual_control::virtual_control_from_terms;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The four-lane first step (AVX2, where the CPU has it) is the per-joint
    /// `JointTerms::new` + `virtual_control_from_terms` bit for bit, for
    /// n = 1…19 (one and two joints sharing a polynomial vector, partial and full
    /// vectors, one to three blocks), with errors that put arguments inside
    /// and outside the polynomials' radius (`ln_1p` lanes), `e = 0` and tiny errors.
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn lanes_are_the_per_joint_terms_bit_for_bit() {
        let Some(v3) = pulp::x86::V3::try_new() else {
            return;
        };
        let mut rng = ChaCha8Rng::seed_from_u64(15);
        for n in 1..=19 {
            for case in 0..40 {
                let ka: Vec<f64> = (0..n).map(|_| rng.random_range(0.3..3.0)).collect();
                let k1: Vec<f64> = (0..n).map(|_| rng.random_range(0.5..50.0)).collect();
                let xd: Vec<f64> = ka
                    .iter()
                    .map(|k| k * rng.random_range(-0.95..0.95))
                    .collect();
                // x1 inside the barrier; the error's size spans the polynomials, the
                // ln_1p branch (|e| ≥ (k ∓ x_d)/4), tiny values and exact zeros
                let x1: Vec<f64> = (0..n)
                    .map(|i| {
                        let room = (ka[i] - xd[i].abs()) * 0.999;
                        let e = match (case + i) % 5 {
                            0 => 0.0,
                            1 => room * rng.random_range(-1e-9..1e-9),
                            2 => room * rng.random_range(-0.2..0.2),
                            _ => room * rng.random_range(-1.0..1.0),
                        };
                        xd[i] + e
                    })
                    .collect();
                let mut sig =
                    |_| -> Vec<f64> { (0..n).map(|_| rng.random_range(-2.0..2.0)).collect() };
                let (x2, xd_dot, xd_ddot) = (sig(()), sig(()), sig(()));
                let (mut e, mut z, mut al, mut ad, mut g) = (
                    vec![0.0; n],
                    vec![0.0; n],
                    vec![0.0; n],
                    vec![0.0; n],
                    vec![0.0; n],
                );
                let lanes = LaneParams::new(&ka, &k1);
                let v1 = v3.vectorize(|| {
                    first_step_lanes(
                        v3,
                        &lanes,
                        &mut JointSignals {
                            x1: &x1,
                            x2: &x2,
                            xd: &xd,
                            xd_dot: &xd_dot,
                            xd_ddot: &xd_ddot,
                            e: &mut e,
                            z: &mut z,
                            alpha: &mut al,
                            alpha_dot: &mut ad,
                            g: &mut g,
                        },
                    )
                });
                let mut v1_ref = 0.0;
                for i in 0..n {
                    let ei = x1[i] - xd[i];
                    let t = JointTerms::new(ei, xd[i], ka[i]);
                    let vc = virtual_control_from_terms(
                        &t, x1[i], x2[i], xd[i], xd_dot[i], xd_ddot[i], k1[i], ka[i],
                    );
                    v1_ref += t.v1;
                    let got = [e[i], al[i], ad[i], z[i], g[i]].map(f64::to_bits);
                    let want =
                        [ei, vc.alpha, vc.alpha_dot, x2[i] - vc.alpha, t.g].map(f64::to_bits);
                    assert_eq!(got, want, "n = {n}, case {case}, joint {i}");
                }
                assert_eq!(v1.to_bits(), v1_ref.to_bits(), "V1, n = {n}, case {case}");
            }
        }
    }
}
