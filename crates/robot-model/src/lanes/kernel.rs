//! The kernels of [`crate::lanes`], generic over the lane operations: the world
//! placements and joint columns, the world inertias, the world-frame ABA
//! (`aba_core_world` on four lanes) and `G(q)`.
//!
//! The ABA and `G(q)` either compute the q-dependent body quantities (placement, joint
//! column, world inertia) inline, or take them from the workspace, where
//! [`place_kernel`] stored them: the same operations on the same inputs in either case, so
//! the same bits.

use super::layout::{BodyLanes, BodyWs, LaneModel, Lanes, SYM3, p6};
use super::ops::{
    L, Ops, ang, cross, cross_add, dot3, dot6, join, ld, lin, mat_vec, mat_vec_add, sin_cos, st,
    sym_vec,
};
use crate::model::ROOT;

/// The world placement and joint column of body `b` at `q` (its joint's positions), into
/// `ws[i]`; returns `S` (world frame).
#[inline(always)]
pub(super) fn placement<O: Ops>(
    o: O,
    b: &BodyLanes,
    i: usize,
    ws: &mut [BodyWs],
    q: Lanes,
) -> [L<O>; 6] {
    let xr = ld(o, &b.xrot);
    let xt = ld(o, &b.xtrans);
    // the joint placement X_tree · Rz(q) or X_tree · Tz(q)
    let (jr, jt) = if b.prismatic {
        let qv = L(o, o.load(q));
        (
            xr,
            [
                xr[2].mul_add(qv, xt[0]),
                xr[5].mul_add(qv, xt[1]),
                xr[8].mul_add(qv, xt[2]),
            ],
        )
    } else {
        let (s, c) = sin_cos(o, q);
        let mut jr = xr;
        for a in 0..3 {
            jr[3 * a] = c.mul_add(xr[3 * a], s * xr[3 * a + 1]);
            jr[3 * a + 1] = c.mul_sub(xr[3 * a + 1], s * xr[3 * a]);
        }
        (jr, xt)
    };
    let (or, ot) = if b.parent == ROOT {
        (jr, jt)
    } else {
        let p = &ws[b.parent];
        let pr = ld(o, &p.orot);
        let pt = ld(o, &p.otrans);
        let or: [L<O>; 9] = arr!(o, 9, |k| {
            let (r, c) = (k / 3, k % 3);
            pr[3 * r + 2].mul_add(
                jr[6 + c],
                pr[3 * r + 1].mul_add(jr[3 + c], pr[3 * r] * jr[c]),
            )
        });
        (or, mat_vec_add(&pr, &jt, &pt))
    };
    let z = [or[2], or[5], or[8]];
    let s = if b.prismatic {
        let zero = L(o, o.splat(0.0));
        join(z, [zero; 3])
    } else {
        join(cross(&ot, &z), z)
    };
    let w = &mut ws[i];
    w.orot = st(&or);
    w.otrans = st(&ot);
    w.s = st(&s);
    s
}

/// The world inertia of body `b` placed at `(R, p)` = `ws.orot`, `ws.otrans`:
/// `(m, h' = R h + m p, I' = R I Rᵀ − (p h_rᵀ + h_r pᵀ) + (2 h_r·p + m |p|²) 1 − m p pᵀ)`
/// (as `Inertia::transformed`), `I'` as the six entries of [`SYM3`].
#[inline(always)]
pub(super) fn world_inertia<O: Ops>(
    o: O,
    b: &BodyLanes,
    r: &[L<O>; 9],
    p: &[L<O>; 3],
) -> (L<O>, [L<O>; 3], [L<O>; 6]) {
    let m = L(o, o.load(b.mass));
    let h = ld(o, &b.h);
    let i6 = ld(o, &b.io);
    let i = [
        i6[0], i6[1], i6[2], //
        i6[1], i6[3], i6[4], //
        i6[2], i6[4], i6[5],
    ];
    let rh = mat_vec(r, &h);
    // T = R I, then (T Rᵀ)(a, c) = Σ_k T(a, k) R(c, k)
    let t: [L<O>; 9] = arr!(o, 9, |k| {
        let (a, c) = (k / 3, k % 3);
        r[3 * a + 2].mul_add(i[6 + c], r[3 * a + 1].mul_add(i[3 + c], r[3 * a] * i[c]))
    });
    let diag = m.mul_add(dot3(p, p), L(o, o.splat(2.0)) * dot3(&rh, p));
    let mp = [m * p[0], m * p[1], m * p[2]];
    let io: [L<O>; 6] = arr!(o, 6, |k| {
        let (a, c) = SYM3[k];
        let e = t[3 * a + 2].mul_add(
            r[3 * c + 2],
            t[3 * a + 1].mul_add(r[3 * c + 1], t[3 * a] * r[3 * c]),
        );
        let e = if a == c { e + diag } else { e };
        mp[a].neg_mul_add(p[c], rh[a].neg_mul_add(p[c], p[a].neg_mul_add(rh[c], e)))
    });
    let hw = [
        p[0].mul_add(m, rh[0]),
        p[1].mul_add(m, rh[1]),
        p[2].mul_add(m, rh[2]),
    ];
    (m, hw, io)
}

/// The q-dependent quantities of every body at `q` into the workspace: the world
/// placement and joint column ([`placement`]) and the world first moment and rotational
/// inertia ([`world_inertia`]), for [`aba_kernel`] and [`gravity_kernel`] with `q = None`.
#[inline(always)]
pub(super) fn place_kernel<O: Ops>(o: O, model: &LaneModel, ws: &mut [BodyWs], q: &[Lanes]) {
    for (i, b) in model.bodies.iter().enumerate() {
        place_body(o, b, i, ws, q[i]);
    }
}

/// Body `b`'s placement at `q` and its world first moment and rotational inertia into
/// `ws[i]` (one body of [`place_kernel`]); returns the first moment `h'`.
#[inline(always)]
fn place_body<O: Ops>(o: O, b: &BodyLanes, i: usize, ws: &mut [BodyWs], q: Lanes) -> [L<O>; 3] {
    placement(o, b, i, ws, q);
    let w = &ws[i];
    let (_, h, io) = world_inertia(o, b, &ld(o, &w.orot), &ld(o, &w.otrans));
    let w = &mut ws[i];
    w.hw = st(&h);
    w.iw = st(&io);
    h
}

/// A rigid-body spatial inertia `(m, h, I)` (world frame, `I` as the six entries of
/// [`SYM3`]) times a motion `x = [x_lin; x_ang]`: `[m x_lin − h × x_ang; I x_ang + h × x_lin]`
/// (the momentum `Y V` of the ABA, `Ic S` of the CRBA).
#[inline(always)]
pub(super) fn inertia_times<O: Ops>(
    m: L<O>,
    h: &[L<O>; 3],
    io: &[L<O>; 6],
    x: &[L<O>; 6],
) -> ([L<O>; 3], [L<O>; 3]) {
    let (xl, xw) = (lin(x), ang(x));
    let hw = cross(h, &xw);
    let hv = cross(h, &xl);
    let fl = [
        xl[0].mul_sub(m, hw[0]),
        xl[1].mul_sub(m, hw[1]),
        xl[2].mul_sub(m, hw[2]),
    ];
    let fa = [
        io[2].mul_add(xw[2], io[1].mul_add(xw[1], io[0].mul_add(xw[0], hv[0]))),
        io[4].mul_add(xw[2], io[3].mul_add(xw[1], io[1].mul_add(xw[0], hv[1]))),
        io[5].mul_add(xw[2], io[4].mul_add(xw[1], io[2].mul_add(xw[0], hv[2]))),
    ];
    (fl, fa)
}

/// The world-frame ABA of `aba_core_world` on four lanes, at `q` (`Some`), or at the
/// configuration [`place_kernel`] placed the workspace at (`None`).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn aba_kernel<O: Ops>(
    o: O,
    model: &LaneModel,
    ws: &mut [BodyWs],
    q: Option<&[Lanes]>,
    v: &[Lanes],
    tau: &[Lanes],
    fext: Option<(usize, &[Lanes; 3])>,
    out: &mut [Lanes],
) {
    let n = model.bodies.len();
    let zero = L(o, o.splat(0.0));
    for (i, b) in model.bodies.iter().enumerate() {
        let s = match q {
            Some(q) => placement(o, b, i, ws, q[i]),
            None => ld(o, &ws[i].s),
        };
        let qd = L(o, o.load(v[i]));
        let (vi, c): ([L<O>; 6], [L<O>; 6]) = if b.parent == ROOT {
            // V = S q̇, so c = (V × S) q̇ = (S × S) q̇² = 0 exactly
            (arr!(o, 6, |k| s[k] * qd), [zero; 6])
        } else {
            // c = (V × S) q̇ = (V_p × S) q̇ (S × S = 0): lin = ω_p × S_lin + v_p × S_ang,
            // ang = ω_p × S_ang
            let vp = ld(o, &ws[b.parent].v);
            let (pl, pw) = (lin(&vp), ang(&vp));
            let (sl, sw) = (lin(&s), ang(&s));
            let cl = cross_add(&pl, &sw, &cross(&pw, &sl));
            let cw = cross(&pw, &sw);
            let c = join(
                [cl[0] * qd, cl[1] * qd, cl[2] * qd],
                [cw[0] * qd, cw[1] * qd, cw[2] * qd],
            );
            (arr!(o, 6, |k| s[k].mul_add(qd, vp[k])), c)
        };
        let (vl, vw) = (lin(&vi), ang(&vi));
        let w = &ws[i];
        let (m, h, io) = match q {
            Some(_) => world_inertia(o, b, &ld(o, &w.orot), &ld(o, &w.otrans)),
            None => (L(o, o.load(b.mass)), ld(o, &w.hw), ld(o, &w.iw)),
        };
        // momentum Y V: lin = m v − h × ω, ang = I ω + h × v
        let (fl, fa) = inertia_times(m, &h, &io, &vi);
        // bias p = V ×* (Y V): lin = ω × f_lin, ang = ω × f_ang + v × f_lin
        let pl = cross(&vw, &fl);
        let pa = join(pl, cross_add(&vl, &fl, &cross(&vw, &fa)));
        // Y as a packed 6×6: [[m 1, −[h]×], [[h]×, I]]
        let mut ia = [zero; 21];
        ia[p6(0, 0)] = m;
        ia[p6(1, 1)] = m;
        ia[p6(2, 2)] = m;
        ia[p6(0, 4)] = h[2];
        ia[p6(0, 5)] = zero - h[1];
        ia[p6(1, 3)] = zero - h[2];
        ia[p6(1, 5)] = h[0];
        ia[p6(2, 3)] = h[1];
        ia[p6(2, 4)] = zero - h[0];
        for (k, &(r, cc)) in SYM3.iter().enumerate() {
            ia[p6(3 + r, 3 + cc)] = io[k];
        }
        let w = &mut ws[i];
        w.v = st(&vi);
        w.c = st(&c);
        w.pa = st(&pa);
        w.ia = st(&ia);
    }
    if let Some((link, f)) = fext {
        let (b, off) = &model.links[link];
        if *b != ROOT {
            let w = &mut ws[*b];
            let r = ld(o, &w.orot);
            let t = ld(o, &w.otrans);
            let origin = mat_vec_add(&r, &ld(o, off), &t);
            let f = ld(o, f);
            let n = cross(&origin, &f);
            let mut pa = ld(o, &w.pa);
            for a in 0..3 {
                pa[a] = pa[a] - f[a];
                pa[3 + a] = pa[3 + a] - n[a];
            }
            w.pa = st(&pa);
        }
    }
    for i in (0..n).rev() {
        let w = &ws[i];
        let ia = ld(o, &w.ia);
        let s = ld(o, &w.s);
        let pa = ld(o, &w.pa);
        let u = sym_vec(&ia, &s);
        let d_inv = L(o, o.splat(1.0)) / dot6(&s, &u);
        let uu = L(o, o.load(tau[i])) - dot6(&s, &pa);
        let c = ld(o, &w.c);
        let w = &mut ws[i];
        w.u = st(&u);
        w.d_inv = o.store(d_inv.1);
        w.uu = o.store(uu.1);
        let p = model.bodies[i].parent;
        if p != ROOT {
            let ud: [L<O>; 6] = arr!(o, 6, |k| u[k] * d_inv);
            let mut ia_a = ia;
            for r in 0..6 {
                for cc in r..6 {
                    ia_a[p6(r, cc)] = ud[r].neg_mul_add(u[cc], ia[p6(r, cc)]);
                }
            }
            let ic = sym_vec(&ia_a, &c);
            let ud_u = uu * d_inv;
            let wp = &mut ws[p];
            let mut iap = ld(o, &wp.ia);
            for k in 0..21 {
                iap[k] = iap[k] + ia_a[k];
            }
            let mut pap = ld(o, &wp.pa);
            for k in 0..6 {
                pap[k] = pap[k] + u[k].mul_add(ud_u, pa[k] + ic[k]);
            }
            wp.ia = st(&iap);
            wp.pa = st(&pap);
        }
    }
    for (i, b) in model.bodies.iter().enumerate() {
        let w = &ws[i];
        let ai: [L<O>; 6] = if b.parent == ROOT {
            // a₀ = [−g; 0], and c = 0 at the root
            let g = ld(o, &model.gravity);
            [zero - g[0], zero - g[1], zero - g[2], zero, zero, zero]
        } else {
            let ap = ld(o, &ws[b.parent].a);
            let c = ld(o, &w.c);
            arr!(o, 6, |k| ap[k] + c[k])
        };
        let u = ld(o, &w.u);
        let qdd = (L(o, o.load(w.uu)) - dot6(&u, &ai)) * L(o, o.load(w.d_inv));
        let s = ld(o, &w.s);
        let a: [L<O>; 6] = arr!(o, 6, |k| s[k].mul_add(qdd, ai[k]));
        ws[i].a = st(&a);
        out[i] = o.store(qdd.1);
    }
}

/// Where [`gravity_kernel`] takes the q-dependent body quantities from.
#[derive(Clone, Copy)]
pub(super) enum GravityAt<'a> {
    /// Computed at `q`: the placements and the world first moments (what `G` needs).
    Q(&'a [Lanes]),
    /// Computed at `q` and stored as [`place_kernel`] stores them (the world inertias
    /// too), in the same pass: the workspace is placed at `q` afterwards.
    Place(&'a [Lanes]),
    /// Taken from the workspace, placed by [`place_kernel`] or `Place`.
    Placed,
}

/// `G(q)` per lane: the world-frame RNEA at `q̇ = q̈ = 0`, where every body accelerates by
/// `a₀ = [−g; 0]`, so body i's force is `[m a₀; h' × a₀]` (`h'` its world first moment),
/// accumulated towards the root, and `G_i = S_iᵀ f_i`; at the configuration of `at`. `h'`
/// is [`world_inertia`]'s (the same operations), so every `at` gives the same bits.
#[inline(always)]
pub(super) fn gravity_kernel<O: Ops>(
    o: O,
    model: &LaneModel,
    ws: &mut [BodyWs],
    at: GravityAt<'_>,
    out: &mut [Lanes],
) {
    let zero = L(o, o.splat(0.0));
    let g = ld(o, &model.gravity);
    let a0 = [zero - g[0], zero - g[1], zero - g[2]];
    for (i, b) in model.bodies.iter().enumerate() {
        let m = L(o, o.load(b.mass));
        // the world first moment h' = R h + m p, as world_inertia's
        let h = match at {
            GravityAt::Q(q) => {
                placement(o, b, i, ws, q[i]);
                let w = &ws[i];
                let r = ld(o, &w.orot);
                let p = ld(o, &w.otrans);
                let rh = mat_vec(&r, &ld(o, &b.h));
                [
                    p[0].mul_add(m, rh[0]),
                    p[1].mul_add(m, rh[1]),
                    p[2].mul_add(m, rh[2]),
                ]
            }
            GravityAt::Place(q) => place_body(o, b, i, ws, q[i]),
            GravityAt::Placed => ld(o, &ws[i].hw),
        };
        let f = join([a0[0] * m, a0[1] * m, a0[2] * m], cross(&h, &a0));
        ws[i].pa = st(&f);
    }
    for i in (0..model.bodies.len()).rev() {
        let w = &ws[i];
        let f = ld(o, &w.pa);
        out[i] = o.store(dot6(&ld(o, &w.s), &f).1);
        let p = model.bodies[i].parent;
        if p != ROOT {
            let mut fp = ld(o, &ws[p].pa);
            for k in 0..6 {
                fp[k] = fp[k] + f[k];
            }
            ws[p].pa = st(&fp);
        }
    }
}
