//! The lane kernel of [`crba_lanes`](super::crba_lanes): the world-frame composite
//! rigid-body algorithm, `M(q)` of four states at once, generic over the lane operations.
//!
//! In world coordinates every body's spatial inertia `Y_i` and joint column `S_i` are
//! expressed in one frame, so the composite inertia of body i is the plain sum
//! `Ic_i = Σ_{k ∈ subtree(i)} Y_k` (no transforms), its force `F_i = Ic_i S_i`, and
//! `M_ij = S_jᵀ F_i` for every ancestor j of i (j = i included; Featherstone, *Rigid Body
//! Dynamics Algorithms*, §6.2, in a fixed frame). A sum of rigid-body inertias in one frame
//! is again one: `Ic` is stored as its ten parameters (mass, first moment `h`, rotational
//! inertia about the world origin `I`, the six entries of [`SYM3`](super::layout::SYM3)) in
//! the first ten entries of `BodyWs::ia`, so the accumulation is ten additions per body and
//! `Ic S = [m s_lin − h × s_ang; I s_ang + h × s_lin]` (the ABA's momentum `Y V`) needs no
//! packed 6 × 6 product.

use super::kernel::{inertia_times, placement, world_inertia};
use super::layout::{BodyWs, LaneModel, Lanes};
use super::ops::{L, Ops, dot6, join, ld};
use crate::model::ROOT;

/// The ten parameters of a rigid-body inertia in `BodyWs::ia`: mass at 0, first moment at
/// 1..4, rotational inertia (xx, xy, xz, yy, yz, zz) at 4..10.
const M: usize = 0;
const H: usize = 1;
const I: usize = 4;

/// `M(q)` per lane into `out` (nv × nv, column-major, `out[i + nv j]` = `M_ij`). Writes the
/// entries of joint pairs where one is an ancestor of the other (both triangles, the same
/// value); the others are structurally zero and keep the zeros `LaneData::new` put there.
#[inline(always)]
pub(super) fn crba_kernel<O: Ops>(
    o: O,
    model: &LaneModel,
    ws: &mut [BodyWs],
    q: &[Lanes],
    out: &mut [Lanes],
) {
    let n = model.bodies.len();
    for (i, b) in model.bodies.iter().enumerate() {
        placement(o, b, i, ws, q[i]);
        let w = &ws[i];
        let (m, h, io) = world_inertia(o, b, &ld(o, &w.orot), &ld(o, &w.otrans));
        let ic = &mut ws[i].ia;
        ic[M] = o.store(m.1);
        for a in 0..3 {
            ic[H + a] = o.store(h[a].1);
        }
        for k in 0..6 {
            ic[I + k] = o.store(io[k].1);
        }
    }
    for i in (0..n).rev() {
        let w = &ws[i];
        let s = ld(o, &w.s);
        let m = L(o, o.load(w.ia[M]));
        let h: [L<O>; 3] = arr!(o, 3, |a| L(o, o.load(w.ia[H + a])));
        let io: [L<O>; 6] = arr!(o, 6, |k| L(o, o.load(w.ia[I + k])));
        // F = Ic S: lin = m s_lin − h × s_ang, ang = I s_ang + h × s_lin (as the ABA's Y V)
        let (fl, fa) = inertia_times(m, &h, &io, &s);
        let f = join(fl, fa);
        out[i + n * i] = o.store(dot6(&s, &f).1);
        let mut j = model.bodies[i].parent;
        while j != ROOT {
            let mij = o.store(dot6(&ld(o, &ws[j].s), &f).1);
            out[i + n * j] = mij;
            out[j + n * i] = mij;
            j = model.bodies[j].parent;
        }
        let p = model.bodies[i].parent;
        if p != ROOT {
            let pc = &mut ws[p].ia;
            pc[M] = o.store((L(o, o.load(pc[M])) + m).1);
            for a in 0..3 {
                pc[H + a] = o.store((L(o, o.load(pc[H + a])) + h[a]).1);
            }
            for k in 0..6 {
                pc[I + k] = o.store((L(o, o.load(pc[I + k])) + io[k]).1);
            }
        }
    }
}
