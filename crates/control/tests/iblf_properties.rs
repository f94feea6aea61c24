//! Property tests of the iBLF (7)–(22): bounds of Properties 2–4, the forms of ρ,
//! its partial derivatives, and the Lyapunov derivatives (8), (12).
//!
//! Every property runs `CASES` = 64 random cases, states strictly inside the barrier.

#![allow(clippy::needless_range_loop)]

mod common;

use common::integrate;
use neurobarrier_control::iblf::{
    JointTerms, barrier_gain, dp_dsigma, drho_de, drho_dxd, rho, rho_limit, rho_printed, v1,
    v1_integrand, v1_upper_bound_17,
};
use neurobarrier_control::virtual_control::{alpha, virtual_control};
use proptest::prelude::*;

const CASES: u32 = 64;

/// `(k_a, x_d, x1)` strictly inside the barrier: `|x_d| ≤ 0.95 k`, `|x1| ≤ 0.98 k`.
fn joint() -> impl Strategy<Value = (f64, f64, f64)> {
    (0.3f64..3.0, -0.95f64..0.95, -0.98f64..0.98).prop_map(|(k, a, b)| (k, a * k, b * k))
}

/// Five-point central difference of `f` at 0 with step `h`.
fn fd(f: &dyn Fn(f64) -> f64, h: f64) -> f64 {
    (-f(2.0 * h) + 8.0 * f(h) - 8.0 * f(-h) + f(-2.0 * h)) / (12.0 * h)
}

fn close(a: f64, b: f64, rel: f64, abs: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()) + abs
}

proptest! {
    #![proptest_config(common::proptest_config(CASES))]

    /// V1 ≥ 0, V1 = 0 iff e = 0; closed form = quadrature of (7).
    #[test]
    fn v1_positive_definite_and_closed_form((k, xd, x1) in joint()) {
        let e = x1 - xd;
        let v = v1(e, xd, k);
        prop_assert!(v >= 0.0);
        prop_assert_eq!(v1(0.0, xd, k), 0.0);
        if e != 0.0 { prop_assert!(v > 0.0, "V1 = {v} at e = {e}"); }
        let q = integrate(&|s| v1_integrand(s, xd, k), 0.0, e, 1e-14);
        prop_assert!(close(v, q, 1e-11, 1e-300), "closed {v} vs quadrature {q}");
        prop_assert!(close(JointTerms::new(e, xd, k).v1, v, 1e-14, 0.0));
        // tiny errors: still the exact quadratic leading term k²e²/(2(k² − x_d²))
        let et = e * 1e-7;
        let lead = 0.5 * et * et * barrier_gain(xd, k);
        let next = 4.0 * et.abs() / (k - xd.abs());
        prop_assert!(close(v1(et, xd, k), lead, next + 1e-13, 0.0));
    }

    /// Lower part of Property 3 (20) and Property 2 (17), summed over 3 joints.
    #[test]
    fn property2_and_lower_property3(js in proptest::collection::vec(joint(), 3)) {
        let (mut lo, mut v, mut hi) = (0.0, 0.0, 0.0);
        for &(k, xd, x1) in &js {
            let e = x1 - xd;
            lo += 0.5 * e * e;
            v += v1(e, xd, k);
            hi += v1_upper_bound_17(e, xd, k);
        }
        prop_assert!(lo <= v * (1.0 + 1e-14), "Σe²/2 = {lo} > V1 = {v}");
        prop_assert!(v <= hi * (1.0 + 1e-14), "V1 = {v} > (17) {hi}");
    }

    /// Upper bound of Property 3 (20): V1 ≤ Σ e² ∫_0^1 βk²/(k² − (eβ + sgn(e)k_c1)²) dβ,
    /// with |x_d| ≤ k_c1 and |e| + k_c1 < k (else the bound's integral diverges).
    #[test]
    fn property3_upper_bound(k in 0.3f64..3.0, c in 0.0f64..0.9, s in -1.0f64..1.0, f in -0.98f64..0.98) {
        let kc1 = c * k;
        let xd = s * kc1;
        let e = f * (k - kc1);
        let v = v1(e, xd, k);
        let sg = if e >= 0.0 { 1.0 } else { -1.0 };
        let integrand = |b: f64| b * k * k / (k * k - (e * b + sg * kc1).powi(2));
        let bound = e * e * integrate(&integrand, 0.0, 1.0, 1e-13);
        prop_assert!(v <= bound * (1.0 + 1e-12), "V1 = {v} > (20) {bound}");
    }

    /// ∂p/∂σ > 0 in the set (18); the corrected formula equals the FD of p.
    #[test]
    fn dp_dsigma_positive_and_correct((k, xd, x1) in joint()) {
        let sigma = x1 - xd;
        let d = dp_dsigma(sigma, xd, k);
        prop_assert!(d > 0.0);
        let h = 1e-4 * (k - x1.abs());
        let num = fd(&|t| v1_integrand(sigma + t, xd, k), h);
        prop_assert!(close(d, num, 1e-7, 0.0), "dp/dσ {d} vs FD {num}");
    }

    /// ρ: stable form = integral (9) by quadrature = printed (10) (|e| not tiny)
    /// = the fused evaluation; and the mean-value bound min g ≤ ρ ≤ max g on [x_d, x1].
    #[test]
    fn rho_forms_agree((k, xd, x1) in joint()) {
        let e = x1 - xd;
        let r = rho(e, xd, k);
        let q = integrate(&|b| k * k / (k * k - (b * e + xd).powi(2)), 0.0, 1.0, 1e-14);
        prop_assert!(close(r, q, 1e-12, 0.0), "stable {r} vs (9) {q}");
        prop_assert!(close(JointTerms::new(e, xd, k).rho, r, 1e-13, 0.0));
        if e.abs() > 1e-3 * k {
            let p = rho_printed(e, xd, k);
            prop_assert!(close(p, r, 1e-9, 0.0), "printed (10) {p} vs stable {r}");
        }
        let (ga, gb) = (barrier_gain(xd, k), barrier_gain(x1, k));
        let gmin = if xd * x1 <= 0.0 { 1.0 } else { ga.min(gb) };
        prop_assert!(r >= gmin * (1.0 - 1e-14) && r <= ga.max(gb) * (1.0 + 1e-14));
    }

    /// Property 4: ρ → k²/(k² − x_d²) (22) as e → 0, at rate O(e), bounded near 0.
    #[test]
    fn rho_limit_22((k, xd, _x1) in joint(), ex in -12i32..-2) {
        let lim = rho_limit(xd, k);
        prop_assert!(close(rho(0.0, xd, k), lim, 1e-15, 0.0));
        let e = 10f64.powi(ex) * k;
        let slope = k * k * xd.abs() / ((k * k - xd * xd).powi(2)) + 1.0;
        for s in [e, -e] {
            let r = rho(s, xd, k);
            prop_assert!(r.is_finite());
            prop_assert!((r - lim).abs() <= 2.0 * slope * s.abs() + 1e-15 * lim,
                "|ρ({s}) − (22)| = {}", (r - lim).abs());
        }
    }

    /// ∂ρ/∂x_d (fixed e) and ∂ρ/∂e against five-point finite differences of ρ,
    /// and ∂ρ/∂e against the quotient (g(x1) − ρ)/e.
    #[test]
    fn rho_partials((k, xd, x1) in joint()) {
        let e = x1 - xd;
        let m = (k - x1.abs()).min(k - xd.abs());
        let h = 1e-3 * m;
        let fd_xd = fd(&|t| rho(e, xd + t, k), h / 2.0);
        let fd_e = fd(&|t| rho(e + t, xd, k), h);
        let scale = barrier_gain(x1, k).max(barrier_gain(xd, k)) / m;
        prop_assert!(close(drho_dxd(e, xd, k), fd_xd, 1e-7, 1e-9 * scale), "∂ρ/∂x_d {} vs FD {fd_xd}", drho_dxd(e, xd, k));
        prop_assert!(close(drho_de(e, xd, k), fd_e, 1e-7, 1e-9 * scale), "∂ρ/∂e {} vs FD {fd_e}", drho_de(e, xd, k));
        if e.abs() > 1e-2 * k {
            let quot = (barrier_gain(x1, k) - rho(e, xd, k)) / e;
            prop_assert!(close(drho_de(e, xd, k), quot, 1e-10, 1e-12 * scale));
        }
        let t = JointTerms::new(e, xd, k);
        prop_assert!(close(t.drho_de, drho_de(e, xd, k), 1e-14, 0.0));
        // limit at e = 0
        let lim = k * k * xd / (k * k - xd * xd).powi(2);
        prop_assert!(close(drho_de(0.0, xd, k), lim, 1e-13, 1e-14 * scale));
    }

    /// dV1/dt from (8) equals the FD derivative of V1 along random smooth
    /// trajectories (ẋ1 = x2), and with α from (11) and z = x2 − α, (12) holds.
    #[test]
    fn v1_dot_8_and_12(
        js in proptest::collection::vec((joint(), -1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, 0.1f64..40.0), 2)
    ) {
        // per joint: x1(t) = x1 + v t + a t²/2, x_d(t) = xd + w t + b t²/2 (inside the barrier near t = 0)
        let traj = |t: f64| -> f64 {
            js.iter().map(|&((k, xd, x1), v, a, w, b, _)| {
                let (x, r) = (x1 + v * t + 0.5 * a * t * t, xd + w * t + 0.5 * b * t * t);
                v1(x - r, r, k)
            }).sum()
        };
        let h = 1e-4 * js.iter().map(|&((k, xd, x1), ..)| (k - x1.abs()).min(k - xd.abs())).fold(1.0, f64::min);
        let num = fd(&traj, h);
        let (mut eq8, mut eq12) = (0.0, 0.0);
        for &((k, xd, x1), v, _a, w, b, k1) in &js {
            let e = x1 - xd;
            let g = barrier_gain(x1, k);
            eq8 += g * e * v - rho(e, xd, k) * e * w;
            let al = alpha(x1, xd, w, k1, k);
            let z = v - al;
            eq12 += -g * k1 * e * e + g * e * z;
            // the fused evaluation gives the same α
            let vc = virtual_control(x1, v, xd, w, b, k1, k);
            prop_assert!(close(vc.alpha, al, 1e-13, 1e-15));
        }
        let scale = eq8.abs() + js.iter().map(|&((k, _, x1), v, ..)| barrier_gain(x1, k) * v.abs()).sum::<f64>();
        prop_assert!(close(eq8, num, 1e-6, 1e-8 * scale + 1e-12), "(8) {eq8} vs FD {num}");
        prop_assert!(close(eq12, eq8, 1e-10, 1e-12 * scale), "(12) {eq12} vs (8) {eq8}");
    }

    /// α̇ (analytic) equals the FD of α(x1(t), x_d(t), ẋ_d(t)) along smooth trajectories.
    #[test]
    fn alpha_dot_matches_fd((k, xd, x1) in joint(), v in -2.0f64..2.0, a in -2.0f64..2.0,
                            w in -2.0f64..2.0, b in -2.0f64..2.0, jerk in -2.0f64..2.0, k1 in 0.1f64..40.0) {
        // x_d(t) = xd + w t + b t²/2 + jerk t³/6, ẋ_d, ẍ_d consistently
        let xd_t = |t: f64| xd + w * t + 0.5 * b * t * t + jerk * t * t * t / 6.0;
        let xdd_t = |t: f64| w + b * t + 0.5 * jerk * t * t;
        let x1_t = |t: f64| x1 + v * t + 0.5 * a * t * t;
        let f = |t: f64| alpha(x1_t(t), xd_t(t), xdd_t(t), k1, k);
        let h = 1e-4 * (k - x1.abs()).min(k - xd.abs()) / (1.0 + v.abs() + w.abs());
        let num = fd(&f, h);
        let vc = virtual_control(x1, v, xd, w, b, k1, k);
        let scale = k1 * (v.abs() + w.abs()) + barrier_gain(x1, k).powi(2) * (1.0 + w * w + b.abs());
        prop_assert!(close(vc.alpha_dot, num, 1e-6, 1e-8 * scale), "α̇ {} vs FD {num}", vc.alpha_dot);
    }
}
