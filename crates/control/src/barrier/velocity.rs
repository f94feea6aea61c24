//! The feasibility condition of a velocity constraint `|x2_i| < k_c,i`
//! imposed through the virtual control (full-state constraints, e.g. He,
//! Chen & Yin 2016; Liu & Tong): `x2 = z + α`, so `|x2_i| < k_c,i` needs
//! `sup|α_i| < k_c,i` over the position constraint set, and then
//! `|z_i| < k_c,i − sup|α_i|`. [`velocity_feasibility`] computes the
//! supremum of `|α_i|` over the sample grid of a run and a grid of
//! positions inside the bounds, for the form and gains of the law, and
//! refuses an infeasible `k_c` with [`BarrierError::VelocityInfeasible`]
//! naming the joint, the time and both values.
//!
//! The second condition (`z` bounded by `k_c − sup|α|`) is not enforced by
//! the paper's second step `½ zᵀMz` (model-free: `z` is ultimately bounded,
//! eq. 60, not barrier-bounded); a simulator reports the samples with
//! `|x2_i| ≥ k_c,i`.

use alloc::vec;
use alloc::vec::Vec;

use super::BarrierError;
use super::forms::{FormKind, JointInput};
use super::profile::{Barrier, BoundSample};

/// Positions per joint and time at which `|α|` is evaluated: the open
/// interval of the bounds at fractions `s ∈ {1e−9, 1e−6, 1e−3, k/64 …, 1 − 1e−9}`.
pub const POSITIONS: usize = 69;

fn fractions() -> [f64; POSITIONS] {
    let mut s = [0.0; POSITIONS];
    let ends = [1e-9, 1e-6, 1e-3];
    for (k, e) in ends.iter().enumerate() {
        s[k] = *e;
        s[POSITIONS - 1 - k] = 1.0 - e;
    }
    for k in 1..=63 {
        s[2 + k] = k as f64 / 64.0;
    }
    s
}

/// `sup |α_i|` (rad/s) per joint of `form` with gains `k1` over the times
/// `times` (s) and [`POSITIONS`] positions strictly inside the bounds (of
/// `x1` with `on_error = false`, of `e` otherwise), the reference from
/// `reference(t, x_d, ẋ_d, ẍ_d)`; with `kc` (rad/s per joint) each
/// supremum must be below `kc`.
///
/// # Errors
/// The barrier's [`BarrierError`] at a time of the grid, or
/// [`BarrierError::VelocityInfeasible`] for the first joint whose supremum
/// reaches its `kc` (with the time of the supremum).
#[allow(clippy::too_many_arguments)]
pub fn velocity_feasibility(
    form: FormKind,
    barrier: &mut Barrier,
    on_error: bool,
    k1: &[f64],
    kc: Option<&[f64]>,
    times: impl IntoIterator<Item = f64>,
    mut reference: impl FnMut(f64, &mut [f64], &mut [f64], &mut [f64]),
) -> Result<Vec<f64>, BarrierError> {
    let n = k1.len();
    let f = form.form();
    let fr = fractions();
    let (mut xd, mut v, mut a) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut sup = vec![0.0f64; n];
    let mut at = vec![0.0f64; n];
    for t in times {
        let s = barrier.eval(t)?;
        reference(t, &mut xd, &mut v, &mut a);
        for i in 0..n {
            let b = s[i];
            let sh = |(x, d, dd): (f64, f64, f64), sg: f64| {
                (x + sg * xd[i], d + sg * v[i], dd + sg * a[i])
            };
            let (pos, err) = if on_error {
                (
                    BoundSample {
                        lower: sh(b.lower, 1.0),
                        upper: sh(b.upper, 1.0),
                    },
                    b,
                )
            } else {
                (
                    b,
                    BoundSample {
                        lower: sh(b.lower, -1.0),
                        upper: sh(b.upper, -1.0),
                    },
                )
            };
            let (lo, hi) = (pos.lower.0, pos.upper.0);
            for &q in &fr {
                let j = JointInput {
                    x1: lo + (hi - lo) * q,
                    x2: 0.0,
                    xd: xd[i],
                    xd_dot: v[i],
                    xd_ddot: a[i],
                    k1: k1[i],
                    pos,
                    err,
                };
                if !f.inside(&j) {
                    continue;
                }
                let al = f.joint(&j).alpha.abs();
                if al > sup[i] || al.is_nan() {
                    sup[i] = al;
                    at[i] = t;
                }
            }
        }
    }
    if let Some(kc) = kc {
        for i in 0..n {
            // NaN (a non-finite α) is infeasible too
            if sup[i].is_nan() || sup[i] >= kc[i] {
                return Err(BarrierError::VelocityInfeasible {
                    joint: i,
                    t: at[i],
                    alpha_sup: sup[i],
                    kc: kc[i],
                });
            }
        }
    }
    Ok(sup)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::barrier::Profile;

    /// For the log form on constant symmetric error bounds `±b` with a
    /// constant reference velocity `v`, `α = v − k1 e` on `|e| < b`: the
    /// supremum is `|v| + k1 b` (approached at the bounds, the grid's last
    /// fraction is 1e−9 from them), and `k_c` just above it is feasible,
    /// just below it is not.
    #[test]
    fn supremum_of_the_plain_virtual_control_is_the_closed_form() {
        let (b, k1, v) = (0.3, 5.0, 0.7);
        let mut bar = Barrier::new(vec![Profile::symmetric(b)]).unwrap();
        let refr = |t: f64, xd: &mut [f64], xdd: &mut [f64], a: &mut [f64]| {
            xd[0] = v * t;
            xdd[0] = v;
            a[0] = 0.0;
        };
        let times = || (0..10).map(|k| k as f64 * 0.1);
        let want = v + k1 * b;
        let sup = velocity_feasibility(FormKind::Log, &mut bar, true, &[k1], None, times(), refr)
            .unwrap();
        assert!((sup[0] - want).abs() < 1e-7 * want, "{} vs {want}", sup[0]);
        assert!(
            velocity_feasibility(
                FormKind::Log,
                &mut bar,
                true,
                &[k1],
                Some(&[want * 1.001]),
                times(),
                refr
            )
            .is_ok()
        );
        match velocity_feasibility(
            FormKind::Log,
            &mut bar,
            true,
            &[k1],
            Some(&[want * 0.999]),
            times(),
            refr,
        ) {
            Err(BarrierError::VelocityInfeasible {
                joint: 0,
                alpha_sup,
                kc,
                ..
            }) => {
                assert!(alpha_sup >= kc);
            }
            other => panic!("{other:?}"),
        }
    }
}
