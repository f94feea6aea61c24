//! Deterministic numerical checks of the iBLF functions: the printed forms'
//! defects (10), (18), the series/`ln_1p` switch, and the stable forms near e = 0.

#![allow(clippy::needless_range_loop)]

mod common;

use common::integrate;
use neurobarrier_control::iblf::{
    JointTerms, SERIES_RADIUS, barrier_gain, dp_dsigma, dp_dsigma_printed, drho_de, rho,
    rho_printed, v1, v1_integrand,
};

fn rho_quad(e: f64, xd: f64, k: f64) -> f64 {
    integrate(&|b| k * k / (k * k - (b * e + xd).powi(2)), 0.0, 1.0, 1e-15)
}

/// The printed (10) loses precision as e → 0; the stable form does not.
#[test]
fn printed_rho_10_is_unstable_near_zero() {
    let (k, xd) = (1.1, 0.7);
    for e in [1e-6, 1e-9, 1e-12] {
        let exact = rho_quad(e, xd, k);
        let stable = rho(e, xd, k);
        assert!(
            (stable - exact).abs() <= 1e-14 * exact,
            "stable ρ at e = {e}"
        );
        let _ = rho_printed(e, xd, k);
    }
    let e = 1e-12;
    let rel = (rho_printed(e, xd, k) - rho_quad(e, xd, k)).abs() / rho_quad(e, xd, k);
    assert!(
        rel > 1e-7,
        "printed (10) expected to lose precision at e = 1e-12, rel err {rel}"
    );
    assert!(rho_printed(0.0, xd, k).is_nan());
}

/// (18) as printed is not ∂p/∂σ: it misses the factor k²/(k² − (σ + x_d)²).
#[test]
fn printed_18_misses_a_factor() {
    let (k, xd, sigma) = (2.1, 0.9, 0.4);
    let h = 1e-5;
    let fd = (v1_integrand(sigma + h, xd, k) - v1_integrand(sigma - h, xd, k)) / (2.0 * h);
    assert!((dp_dsigma(sigma, xd, k) - fd).abs() < 1e-8 * fd.abs());
    let printed = dp_dsigma_printed(sigma, xd, k);
    assert!(
        (printed - fd).abs() > 0.1 * fd.abs(),
        "printed {printed} vs FD {fd}"
    );
    let factor = barrier_gain(sigma + xd, k);
    assert!((printed * factor - fd).abs() < 1e-8 * fd.abs());
}

/// Both branches of the series / ln_1p switch (|x| = SERIES_RADIUS with x = −e/a or e/b)
/// agree with quadrature.
#[test]
fn series_switch_is_seamless() {
    let (k, xd) = (1.3, 0.4);
    let (a, b) = (k - xd, k + xd);
    for base in [
        SERIES_RADIUS * a,
        -SERIES_RADIUS * a,
        SERIES_RADIUS * b,
        -SERIES_RADIUS * b,
    ] {
        for f in [1.0 - 1e-9, 1.0 + 1e-9] {
            let e = base * f;
            let vq = integrate(&|s| v1_integrand(s, xd, k), 0.0, e, 1e-15);
            assert!((v1(e, xd, k) - vq).abs() <= 1e-13 * vq, "V1 at e = {e}");
            let rq = rho_quad(e, xd, k);
            assert!(
                (JointTerms::new(e, xd, k).rho - rq).abs() <= 1e-14 * rq,
                "ρ at e = {e}"
            );
        }
        // ∂ρ/∂e on both sides of the switch equals the quotient (g(x1) − ρ)/e
        // (well conditioned at this |e|) with ρ from quadrature
        for f in [1.0 - 1e-9, 1.0 + 1e-9] {
            let e = base * f;
            let quot = (barrier_gain(e + xd, k) - rho_quad(e, xd, k)) / e;
            let d = drho_de(e, xd, k);
            assert!(
                (d - quot).abs() <= 1e-13 * quot.abs().max(1.0),
                "∂ρ/∂e {d} vs {quot}"
            );
        }
    }
}

/// V1 near e = 0 keeps full relative precision (no O(e) cancellation).
#[test]
fn v1_small_e_relative_precision() {
    let (k, xd) = (2.1, -1.5);
    for e in [1e-4, 1e-8, 1e-12, 1e-200] {
        let g0 = barrier_gain(xd, k);
        let gp = 2.0 * xd * k * k / (k * k - xd * xd).powi(2);
        // Taylor: V1 = g e²/2 + g' e³/3 + O(e⁴)
        let t = 0.5 * g0 * e * e + gp * e * e * e / 3.0;
        let v = v1(e, xd, k);
        assert!(
            (v - t).abs() <= 1e-14 * t + 10.0 * e.powi(4),
            "e = {e}: {v} vs {t}"
        );
    }
}

/// Close to the barrier everything stays finite and V1 grows without bound.
#[test]
fn near_barrier_finite_and_growing() {
    let (k, xd) = (1.1, 1.0);
    let mut last = 0.0;
    for d in [1e-2, 1e-4, 1e-8, 1e-12] {
        let e = k - d - xd;
        let t = JointTerms::new(e, xd, k);
        assert!(
            t.v1.is_finite()
                && t.rho.is_finite()
                && t.drho_de.is_finite()
                && t.drho_dxd.is_finite()
        );
        assert!(t.v1 > last);
        last = t.v1;
    }
}
