//! The network input `Z` (eq. 65 / Fig. 2): the per-joint signals it is made
//! of ([`InputSignals`]) and the scaled, joint-major fill of `Z`
//! ([`InputFill`]), used by the network part's fused pass.

use crate::controller::InputLayout;

/// The per-joint signals the network input `Z` is made of (length n each):
/// `ξ_j = c ⊙ [a_j, b_j, α_j, α̇_j]` (eq. 65 / Fig. 2), `(a, b) = (x1, x2)`
/// for [`InputLayout::State`] or `(e, z)` for [`InputLayout::Error`], `c`
/// the per-dimension scale.
pub(crate) struct InputSignals<'a> {
    pub(crate) layout: InputLayout,
    pub(crate) x1: &'a [f64],
    pub(crate) x2: &'a [f64],
    pub(crate) e: &'a [f64],
    pub(crate) z: &'a [f64],
    pub(crate) alpha: &'a [f64],
    pub(crate) alpha_dot: &'a [f64],
}

/// [`InputSignals`] with the scale `c` (length 4n) and the output `Z`.
pub(crate) struct InputFill<'a> {
    pub(crate) sig: &'a InputSignals<'a>,
    pub(crate) scale: &'a [f64],
    pub(crate) zin: &'a mut [f64],
}

impl<'a> InputFill<'a> {
    /// Writes `Z` and returns it. With four-lane vectors each joint's `ξ_j`
    /// is one vector store: the regressor reads `ξ_j` as one vector, and a
    /// vector load of four separate scalar stores cannot be forwarded from
    /// the store buffer (it waits for them to reach the cache, ≈ 8 % of the
    /// n = 2 step in `perf`). The products are the same either way.
    #[inline(always)]
    pub(crate) fn fill<S: pulp::Simd>(self, simd: S) -> &'a [f64] {
        use pulp::bytemuck::{cast, cast_slice, cast_slice_mut};
        let Self { sig, scale, zin } = self;
        let InputSignals {
            layout,
            x1,
            x2,
            e,
            z,
            alpha,
            alpha_dot,
        } = *sig;
        let (a, b) = match layout {
            InputLayout::State => (x1, x2),
            InputLayout::Error => (e, z),
        };
        let n = zin.len() / D_PER_JOINT;
        let (a, b, alpha, alpha_dot) = (&a[..n], &b[..n], &alpha[..n], &alpha_dot[..n]);
        if S::F64_LANES == 4 && D_PER_JOINT == 4 {
            let c: &[S::f64s] = cast_slice(&scale[..4 * n]);
            let out: &mut [S::f64s] = cast_slice_mut(&mut zin[..4 * n]);
            for (j, (o, &cj)) in out.iter_mut().zip(c).enumerate() {
                let xi: S::f64s = cast([a[j], b[j], alpha[j], alpha_dot[j]]);
                *o = simd.mul_f64s(cj, xi);
            }
        } else {
            for j in 0..n {
                let o = D_PER_JOINT * j;
                zin[o] = scale[o] * a[j];
                zin[o + 1] = scale[o + 1] * b[j];
                zin[o + 2] = scale[o + 2] * alpha[j];
                zin[o + 3] = scale[o + 3] * alpha_dot[j];
            }
        }
        zin
    }
}

/// Input dimension per joint (`ξ_i` has 4 entries).
pub(crate) const D_PER_JOINT: usize = crate::INPUTS_PER_JOINT;
