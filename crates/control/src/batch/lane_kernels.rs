//! The kernels of [`IblfLanes`](super::IblfLanes): its network state
//! ([`LaneNet`]), the dispatched step (first step (11), `α̇`, `V1` (7), τ2
//! (15), the network input (Fig. 2 / eq. 65), the DCRBF regressor (36),
//! `τ1 = −Ŵᵀ S′` (48), `‖Ŵ_γ‖` and the fused ZOH update of (50)) and the
//! dispatched update of (50); see [`IblfLanes`](super::IblfLanes)' module
//! for how each matches the single run bit for bit.

use alloc::vec::Vec;

use lanes::math;
use nn::RbfNetwork;

use super::lane_ops::{Ops, Portable, Wide, all, log1p_parts4, select};
use super::{LANES, LaneDiagnostics, LaneReference, Lanes, Mask, gather};
use crate::controller::InputLayout;
use crate::network_part::AdaptScheme;
use crate::spec::Network;
use crate::tau2::Tau2Form;

/// The two-level DCRBF grid (every input dimension has two centres, the
/// paper's `{−1, 1}`), flattened for the lane kernel.
#[derive(Debug, Clone)]
pub(super) struct TwoLevel {
    /// Centres `(c_0, c_1)` of each of the four input dimensions.
    pub(super) c: [(f64, f64); 4],
    /// `1/Δ²` (or `1/(2b²)`).
    pub(super) inv: f64,
    /// The normalised regressor `S′/P` (nn's `Dcrbf::normalised`).
    pub(super) normalise: bool,
}

/// The network half of the group: structure, per-lane weights and gains,
/// held regressor, scratch.
#[derive(Debug, Clone)]
pub(super) struct LaneNet {
    pub(super) network: Network,
    /// The lane kernel's grid (a two-level DCRBF), else nn's regressor per lane.
    pub(super) two_level: Option<TwoLevel>,
    /// Regressor length `N`.
    pub(super) rows: usize,
    /// `Ŵ`, column-major (`w[γ·N + k]`), per lane.
    pub(super) w: Vec<Lanes>,
    /// Held regressor `S′(Z)` of the last compute, per lane.
    pub(super) s: Vec<Lanes>,
    /// The regressor of the step being computed (swapped into `s`).
    pub(super) s_new: Vec<Lanes>,
    /// `Q_γ = q_γ·I` and `θ_γ` of (50), per joint and lane.
    pub(super) q: Vec<Lanes>,
    pub(super) theta: Vec<Lanes>,
    /// Input scale `c_j` (length 4n), per lane.
    pub(super) scale: Vec<Lanes>,
    /// Network input `Z` (length 4n), per lane.
    pub(super) zin: Vec<Lanes>,
    /// Exponent arguments, then exponentials, of the two-level regressor
    /// (`n·4·k`, `k` = 2, or 1 normalised), per lane.
    pub(super) exps: Vec<Lanes>,
    /// `σ_j` and the suffix products of the scale (n each), per lane.
    pub(super) sums: Vec<Lanes>,
    pub(super) suffix: Vec<Lanes>,
    /// `dt` of the cached ZOH factors (NaN: none yet).
    pub(super) zoh_dt: f64,
    /// ZOH factors `e^{−qθdt}`, `(1 − e^{−qθdt})/θ` per column and lane.
    pub(super) decay: Vec<Lanes>,
    pub(super) gain: Vec<Lanes>,
    /// `Ŵ⁺` of the ZOH update at `zoh_dt` with the held `S′`, `z`, written
    /// by the compute pass while it reads `Ŵ` for `τ1` (as the single run's
    /// fused pass); valid while `pending`.
    pub(super) next: Vec<Lanes>,
    /// `next` is the update of the current weights over `zoh_dt` for every lane.
    pub(super) pending: bool,
    /// One lane's `Z` and `S′` for nn's own regressor.
    pub(super) z_lane: Vec<f64>,
    pub(super) s_lane: Vec<f64>,
}

/// The first step, τ2 and the network half of all four lanes in one
/// dispatched pass (AVX2 where the CPU has it; the same bits either way).
pub(super) struct Step<'a, 'b> {
    pub(super) n: usize,
    pub(super) tau2: Tau2Form,
    /// The log-BLF baseline's error barrier `k_b` (rad) per joint and lane
    /// (`None`: the iBLF, with `tau2`).
    pub(super) kb: Option<&'a [Lanes]>,
    pub(super) scheme: AdaptScheme,
    pub(super) layout: InputLayout,
    pub(super) k1: &'a [Lanes],
    pub(super) k2: &'a [Lanes],
    pub(super) ka: &'a [Lanes],
    pub(super) x1: &'a [Lanes],
    pub(super) x2: &'a [Lanes],
    pub(super) r: &'a LaneReference<'b>,
    pub(super) d: &'a mut LaneDiagnostics,
    pub(super) g: &'a mut [Lanes],
    pub(super) net: Option<&'a mut LaneNet>,
    pub(super) tau: &'a mut [Lanes],
    /// The active lanes.
    pub(super) active: Mask,
}

/// What [`Step`] found per lane.
pub(super) struct StepOut {
    /// Active, with every input finite and inside the barrier (the single
    /// run's fused check: `|x1| < k_a`, `|x_d| < k_a`, `x2`, `ẋ_d`, `ẍ_d` finite).
    pub(super) ok_in: Mask,
    /// First-step signals `e, z, α, α̇` finite (always with no network).
    pub(super) sig_ok: Mask,
    /// `τ` finite.
    pub(super) tau_ok: Mask,
}

impl pulp::WithSimd for Step<'_, '_> {
    type Output = StepOut;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) -> StepOut {
        if S::F64_LANES == 4 {
            self.run(Wide(simd))
        } else {
            self.run(Portable)
        }
    }
}

impl Step<'_, '_> {
    #[inline(always)]
    fn run<O: Ops>(self, o: O) -> StepOut {
        let Self {
            n,
            tau2,
            kb,
            scheme,
            layout,
            k1,
            k2,
            ka,
            x1,
            x2,
            r,
            d,
            g,
            net,
            tau,
            active,
        } = self;
        let zero = o.splat(0.0);
        let inf = o.splat(f64::INFINITY);
        let mut okm = o.mask(active);
        for i in 0..n {
            let inside = match kb {
                // the log-BLF: |x1 − x_d| < k_b (false for NaN)
                Some(kb) => o.abs_lt(o.sub(o.load(x1[i]), o.load(r.xd[i])), o.load(kb[i])),
                None => {
                    let ka = o.load(ka[i]);
                    o.and(o.abs_lt(o.load(x1[i]), ka), o.abs_lt(o.load(r.xd[i]), ka))
                }
            };
            let fin = o.and(
                o.abs_lt(o.load(x2[i]), inf),
                o.and(
                    o.abs_lt(o.load(r.xd_dot[i]), inf),
                    o.abs_lt(o.load(r.xd_ddot[i]), inf),
                ),
            );
            okm = o.and(okm, o.and(inside, fin));
        }
        // Lanes that failed the checks (or are inactive) compute on harmless
        // inputs (x = 0 inside every barrier); their results are dropped.
        let one = o.splat(1.0);
        let half = o.splat(0.5);
        let two = o.splat(2.0);
        let neg_two = o.splat(-2.0);
        let mut v1 = zero;
        let mut sig = okm;
        if let Some(kb) = kb {
            // the log-BLF baseline (He, Chen & Yin 2016; crate::log_blf):
            // `law::plain_first_step` with V1_i = −½ ln(1 − e²/k_b²) and the
            // coupling e/(k_b² − e²), per lane
            let neg_half = o.splat(-0.5);
            for i in 0..n {
                let (k1, kb) = (o.load(k1[i]), o.load(kb[i]));
                let (x1i, xd) = (safe(o, okm, x1[i]), safe(o, okm, r.xd[i]));
                let x2i = safe(o, okm, x2[i]);
                let xd_dot = safe(o, okm, r.xd_dot[i]);
                let xd_ddot = safe(o, okm, r.xd_ddot[i]);
                let e = o.sub(x1i, xd);
                let alpha = o.sub(xd_dot, o.mul(k1, e));
                let alpha_dot = o.sub(xd_ddot, o.mul(k1, o.sub(x2i, xd_dot)));
                let z = o.sub(x2i, alpha);
                let arg = o.store(o.div(o.neg(o.mul(e, e)), o.mul(kb, kb)));
                let l = o.load(arg.map(math::ln_1p));
                let v = o.mul(neg_half, l);
                let c = o.div(e, o.mul(o.sub(kb, e), o.add(kb, e)));
                v1 = o.add(v1, v);
                d.e[i] = o.store(e);
                d.alpha[i] = o.store(alpha);
                d.alpha_dot[i] = o.store(alpha_dot);
                d.z[i] = o.store(z);
                d.tau2[i] = o.store(o.sub(o.neg(c), o.mul(o.load(k2[i]), z)));
                if net.is_some() {
                    let f = o.and(
                        o.and(o.abs_lt(e, inf), o.abs_lt(z, inf)),
                        o.and(o.abs_lt(alpha, inf), o.abs_lt(alpha_dot, inf)),
                    );
                    sig = o.and(sig, f);
                }
            }
            d.v1 = o.store(v1);
        } else {
            for i in 0..n {
                let (ka, k1) = (o.load(ka[i]), o.load(k1[i]));
                let (x1i, xd) = (safe(o, okm, x1[i]), safe(o, okm, r.xd[i]));
                // JointTerms::inverses / arguments: 1/(k − x_d), 1/(k + x_d); p = −e/a, r = e/b
                let a = o.sub(ka, xd);
                let b = o.add(ka, xd);
                let ia = o.div(one, a);
                let ib = o.div(one, b);
                let e = o.sub(x1i, xd);
                let [lp, hp, phi_p] = log1p_parts4(o, o.mul(o.neg(e), ia));
                let [lr, hr, phi_r] = log1p_parts4(o, o.mul(e, ib));
                // JointTerms::from_parts
                let hk = o.mul(half, ka);
                let x1e = o.add(e, xd);
                let kk = o.mul(ka, ka);
                let gi = o.div(kk, o.mul(o.sub(ka, x1e), o.add(ka, x1e)));
                let v1i = o.mul(hk, o.add(o.mul(a, hp), o.mul(b, hr)));
                let rho = o.mul(hk, o.add(o.mul(lp, ia), o.mul(lr, ib)));
                let (ia2, ib2) = (o.mul(ia, ia), o.mul(ib, ib));
                let lead = o.mul(o.mul(o.mul(o.mul(two, ka), xd), ia2), ib2);
                let tail = o.add(o.mul(o.mul(phi_r, ib2), ib), o.mul(o.mul(phi_p, ia2), ia));
                let drho_de = o.mul(hk, o.add(lead, o.mul(e, tail)));
                let e2xd = o.add(e, o.mul(two, xd));
                let drho_dxd = o.mul(o.mul(o.mul(e2xd, gi), ia), ib);
                // virtual_control_from_terms (11) and α̇
                let x2i = safe(o, okm, x2[i]);
                let xd_dot = safe(o, okm, r.xd_dot[i]);
                let xd_ddot = safe(o, okm, r.xd_ddot[i]);
                let e_dot = o.sub(x2i, xd_dot);
                let q = o.div(o.mul(o.sub(ka, x1i), o.add(ka, x1i)), kk);
                let q_dot = o.div(o.mul(o.mul(neg_two, x1i), x2i), kk);
                let rho_dot = o.add(o.mul(drho_de, e_dot), o.mul(drho_dxd, xd_dot));
                let nk1 = o.neg(k1);
                let alpha = o.add(o.mul(nk1, e), o.mul(o.mul(q, xd_dot), rho));
                let alpha_dot = o.add(
                    o.add(o.mul(nk1, e_dot), o.mul(o.mul(xd_ddot, q), rho)),
                    o.mul(xd_dot, o.add(o.mul(q_dot, rho), o.mul(q, rho_dot))),
                );
                let z = o.sub(x2i, alpha);
                v1 = o.add(v1, v1i);
                d.e[i] = o.store(e);
                d.alpha[i] = o.store(alpha);
                d.alpha_dot[i] = o.store(alpha_dot);
                d.z[i] = o.store(z);
                g[i] = o.store(gi);
                if net.is_some() {
                    let f = o.and(
                        o.and(o.abs_lt(e, inf), o.abs_lt(z, inf)),
                        o.and(o.abs_lt(alpha, inf), o.abs_lt(alpha_dot, inf)),
                    );
                    sig = o.and(sig, f);
                }
            }
            d.v1 = o.store(v1);
            // τ2 (15) or the smooth form (erratum 5)
            match tau2 {
                Tau2Form::Smooth => {
                    for i in 0..n {
                        let (gi, e, z) = (o.load(g[i]), o.load(d.e[i]), o.load(d.z[i]));
                        d.tau2[i] = o.store(o.sub(o.mul(o.neg(gi), e), o.mul(o.load(k2[i]), z)));
                    }
                }
                Tau2Form::MoorePenrose { z_threshold } => {
                    let (mut zz, mut cross) = (zero, zero);
                    for i in 0..n {
                        let (gi, e, z) = (o.load(g[i]), o.load(d.e[i]), o.load(d.z[i]));
                        zz = o.add(zz, o.mul(z, z));
                        cross = o.add(cross, o.mul(o.mul(gi, e), z));
                    }
                    let big = o.lt(o.splat(z_threshold), o.sqrt(zz));
                    let c = o.select(big, o.div(cross, zz), zero);
                    for i in 0..n {
                        let z = o.load(d.z[i]);
                        d.tau2[i] = o.store(o.sub(o.mul(o.neg(c), z), o.mul(o.load(k2[i]), z)));
                    }
                }
            }
        }
        let mut tau_ok = sig;
        match net {
            None => {
                for i in 0..n {
                    let t = o.load(d.tau2[i]);
                    tau[i] = o.store(o.select(okm, t, o.load(tau[i])));
                    tau_ok = o.and(tau_ok, o.abs_lt(t, inf));
                }
            }
            Some(nn) => {
                network_step(o, nn, scheme, layout, n, x1, x2, d, sig);
                for i in 0..n {
                    let t = o.add(o.load(d.tau2[i]), o.load(d.tau1[i]));
                    tau[i] = o.store(o.select(sig, t, o.load(tau[i])));
                    tau_ok = o.and(tau_ok, o.abs_lt(t, inf));
                }
            }
        }
        StepOut {
            ok_in: o.unmask(okm),
            sig_ok: o.unmask(sig),
            tau_ok: o.unmask(tau_ok),
        }
    }
}

/// Input `Z`, regressor `S′(Z)` into `nn.s_new`, `τ1 = −Ŵᵀ S′` and `‖Ŵ_γ‖`
/// into `d` for the lanes of `sig` (the others compute on zeros).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn network_step<O: Ops>(
    o: O,
    nn: &mut LaneNet,
    scheme: AdaptScheme,
    layout: InputLayout,
    n: usize,
    x1: &[Lanes],
    x2: &[Lanes],
    d: &mut LaneDiagnostics,
    sig: O::M,
) {
    let zero = o.splat(0.0);
    // Z (eq. 65 / Fig. 2): ξ_j = c ⊙ [a_j, b_j, α_j, α̇_j]
    for j in 0..n {
        let (a, b) = match layout {
            InputLayout::State => (x1[j], x2[j]),
            InputLayout::Error => (d.e[j], d.z[j]),
        };
        let xi = [a, b, d.alpha[j], d.alpha_dot[j]];
        for k in 0..4 {
            let v = o.select(sig, o.load(xi[k]), zero);
            nn.zin[4 * j + k] = o.store(o.mul(o.load(nn.scale[4 * j + k]), v));
        }
    }
    let rows = nn.rows;
    match &nn.two_level {
        Some(t) => two_level_regressor(
            o,
            t,
            n,
            &nn.zin,
            &mut nn.exps,
            &mut nn.sums,
            &mut nn.suffix,
            &mut nn.s_new,
        ),
        None => {
            let sig = o.unmask(sig);
            for l in 0..LANES {
                if !sig[l] {
                    continue;
                }
                gather(&nn.zin, l, &mut nn.z_lane);
                match &nn.network {
                    Network::Dcrbf(x) => x.regressor(&nn.z_lane, &mut nn.s_lane),
                    Network::Rbf(x) => x.regressor(&nn.z_lane, &mut nn.s_lane),
                    Network::Constant(x) => x.regressor(&nn.z_lane, &mut nn.s_lane),
                }
                for (out, v) in nn.s_new.iter_mut().zip(&nn.s_lane) {
                    out[l] = *v;
                }
            }
        }
    }
    // τ1 = −Ŵ_γᵀ S′ and ‖Ŵ_γ‖: four partial sums per lane (entries 4j + k in
    // sum k), then ((p0 + p1) + (p2 + p3)) + tail, as the single run
    // With the ZOH factors cached, the same pass writes the update
    // Ŵ⁺ = e^{−qθdt} Ŵ + (1 − e^{−qθdt})/θ · S′ z of (50) with this step's
    // S′ and z (bit for bit `adapt`'s), so `adapt` at that dt only swaps it in.
    let speculate = scheme == AdaptScheme::ExactZoh && !nn.zoh_dt.is_nan();
    let main = rows - rows % 4;
    let s = &nn.s_new[..rows];
    for gc in 0..n {
        let w = &nn.w[gc * rows..(gc + 1) * rows];
        let (mut dot, mut sq) = ([zero; 4], [zero; 4]);
        if speculate {
            let dcy = o.load(nn.decay[gc]);
            let kz = o.mul(o.load(nn.gain[gc]), o.load(d.z[gc]));
            let next = &mut nn.next[gc * rows..(gc + 1) * rows];
            for ((wc, sc), nc) in w[..main]
                .chunks_exact(4)
                .zip(s[..main].chunks_exact(4))
                .zip(next[..main].chunks_exact_mut(4))
            {
                for k in 0..4 {
                    let (wk, sk) = (o.load(wc[k]), o.load(sc[k]));
                    nc[k] = o.store(o.fma(dcy, wk, o.mul(kz, sk)));
                    dot[k] = o.fma(wk, sk, dot[k]);
                    sq[k] = o.fma(wk, wk, sq[k]);
                }
            }
            for ((wi, si), ni) in w[main..].iter().zip(&s[main..]).zip(&mut next[main..]) {
                *ni = o.store(o.fma(dcy, o.load(*wi), o.mul(kz, o.load(*si))));
            }
        } else {
            for (wc, sc) in w[..main].chunks_exact(4).zip(s[..main].chunks_exact(4)) {
                for k in 0..4 {
                    let (wk, sk) = (o.load(wc[k]), o.load(sc[k]));
                    dot[k] = o.fma(wk, sk, dot[k]);
                    sq[k] = o.fma(wk, wk, sq[k]);
                }
            }
        }
        let (mut td, mut tq) = (zero, zero);
        for (wi, si) in w[main..].iter().zip(&s[main..]) {
            let (wi, si) = (o.load(*wi), o.load(*si));
            td = o.fma(wi, si, td);
            tq = o.fma(wi, wi, tq);
        }
        let dsum = o.add(o.add(o.add(dot[0], dot[1]), o.add(dot[2], dot[3])), td);
        let qsum = o.add(o.add(o.add(sq[0], sq[1]), o.add(sq[2], sq[3])), tq);
        d.tau1[gc] = o.store(o.neg(dsum));
        d.weight_norms[gc] = o.store(o.sqrt(qsum));
    }
}

/// nn's DCRBF regressor (36) on the two-level grid (`d = 4`) for four
/// lanes: per joint and dimension the squared distances
/// `r_l = (ξ − c_l)²/Δ²`, the exponentials of the whole group in one
/// [`lanes::exp_in_place`], the factors (normalised: the nearer level's
/// `exp(−0) = 1` and the far one's, divided by their sum), the tensor
/// expansion `((e_0·e_1)·e_2)·e_3` (first dimension fastest), and without
/// normalisation block `j` times `Π_{l≠j} σ_l` from prefix/suffix products.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn two_level_regressor<O: Ops>(
    o: O,
    t: &TwoLevel,
    n: usize,
    zin: &[Lanes],
    exps: &mut [Lanes],
    sums: &mut [Lanes],
    suffix: &mut [Lanes],
    s: &mut [Lanes],
) {
    let inv = o.splat(t.inv);
    for j in 0..n {
        for i in 0..4 {
            let (r0, r1) = sq_dist(o, t, inv, zin[4 * j + i], i);
            if t.normalise {
                let m = o.le(r0, r1);
                exps[4 * j + i] = o.store(o.select(m, o.neg(o.sub(r1, r0)), o.neg(o.sub(r0, r1))));
            } else {
                exps[8 * j + 2 * i] = o.store(o.neg(r0));
                exps[8 * j + 2 * i + 1] = o.store(o.neg(r1));
            }
        }
    }
    lanes::exp_in_place(exps.as_flattened_mut());
    let one = o.splat(1.0);
    for j in 0..n {
        let mut f = [(one, one); 4];
        let mut sigma = one;
        for (i, fi) in f.iter_mut().enumerate() {
            *fi = if t.normalise {
                let (r0, r1) = sq_dist(o, t, inv, zin[4 * j + i], i);
                let m = o.le(r0, r1);
                let x = o.load(exps[4 * j + i]);
                let (e0, e1) = (o.select(m, one, x), o.select(m, x, one));
                let scale = o.div(one, o.add(e0, e1));
                (o.mul(e0, scale), o.mul(e1, scale))
            } else {
                let (e0, e1) = (o.load(exps[8 * j + 2 * i]), o.load(exps[8 * j + 2 * i + 1]));
                sigma = o.mul(sigma, o.add(e0, e1));
                (e0, e1)
            };
        }
        sums[j] = o.store(sigma);
        let pick = |i: usize, c: usize| if c == 0 { f[i].0 } else { f[i].1 };
        let ab = [
            o.mul(pick(0, 0), pick(1, 0)),
            o.mul(pick(0, 1), pick(1, 0)),
            o.mul(pick(0, 0), pick(1, 1)),
            o.mul(pick(0, 1), pick(1, 1)),
        ];
        let block = &mut s[16 * j..16 * (j + 1)];
        for (c, out) in block.iter_mut().enumerate() {
            *out = o.store(o.mul(o.mul(ab[c & 3], pick(2, (c >> 2) & 1)), pick(3, c >> 3)));
        }
    }
    if !t.normalise {
        // suffix[j] = Π_{l>j} σ_l; the prefix product runs alongside
        suffix[n - 1] = o.store(one);
        for j in (0..n - 1).rev() {
            suffix[j] = o.store(o.mul(o.load(suffix[j + 1]), o.load(sums[j + 1])));
        }
        let mut prefix = one;
        for j in 0..n {
            let scale = o.mul(prefix, o.load(suffix[j]));
            for v in &mut s[16 * j..16 * (j + 1)] {
                *v = o.store(o.mul(o.load(*v), scale));
            }
            prefix = o.mul(prefix, o.load(sums[j]));
        }
    }
}

/// The squared distances `((ξ_i − c_0)²/Δ², (ξ_i − c_1)²/Δ²)` of input
/// dimension `i` (a function, not a closure: a closure would not inherit the
/// AVX2 context of the dispatch, and its intrinsics would not inline).
#[inline(always)]
pub(super) fn sq_dist<O: Ops>(o: O, t: &TwoLevel, inv: O::V, x: Lanes, i: usize) -> (O::V, O::V) {
    let x = o.load(x);
    let (c0, c1) = t.c[i];
    let (d0, d1) = (o.sub(x, o.splat(c0)), o.sub(x, o.splat(c1)));
    (o.mul(o.mul(d0, d0), inv), o.mul(o.mul(d1, d1), inv))
}

/// `v` where `m`, else 0.
#[inline(always)]
pub(super) fn safe<O: Ops>(o: O, m: O::M, v: Lanes) -> O::V {
    o.select(m, o.load(v), o.splat(0.0))
}

/// [`LaneController::adapt`]'s update of (50) as one dispatched pass.
pub(super) struct Adapt<'a> {
    pub(super) nn: &'a mut LaneNet,
    pub(super) scheme: AdaptScheme,
    pub(super) dt: f64,
    pub(super) z: &'a [Lanes],
    pub(super) active: Mask,
}

impl pulp::WithSimd for Adapt<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) {
        if S::F64_LANES == 4 {
            self.run(Wide(simd));
        } else {
            self.run(Portable);
        }
    }
}

impl Adapt<'_> {
    #[inline(always)]
    fn run<O: Ops>(self, o: O) {
        let Self {
            nn,
            scheme,
            dt,
            z,
            active,
        } = self;
        let rows = nn.rows;
        let every = all(active);
        let on = o.mask(active);
        let pending = core::mem::replace(&mut nn.pending, false);
        if pending && dt == nn.zoh_dt && scheme == AdaptScheme::ExactZoh {
            // computed by the compute pass from these weights and the held
            // S′, z of every lane: bit for bit the update below
            if every {
                core::mem::swap(&mut nn.w, &mut nn.next);
            } else {
                for (wi, ni) in nn.w.iter_mut().zip(&nn.next) {
                    *wi = o.store(o.select(on, o.load(*ni), o.load(*wi)));
                }
            }
            return;
        }
        match scheme {
            AdaptScheme::ExactZoh => {
                if dt != nn.zoh_dt {
                    for gc in 0..z.len() {
                        for l in 0..LANES {
                            let th = nn.theta[gc][l];
                            let x = nn.q[gc][l] * th * dt;
                            nn.decay[gc][l] = math::exp(-x);
                            nn.gain[gc][l] = -math::exp_m1(-x) / th;
                        }
                    }
                    nn.zoh_dt = dt;
                }
                for gc in 0..z.len() {
                    let dcy = o.load(nn.decay[gc]);
                    let kz = o.mul(o.load(nn.gain[gc]), o.load(z[gc]));
                    let w = &mut nn.w[gc * rows..(gc + 1) * rows];
                    for (wi, si) in w.iter_mut().zip(&nn.s) {
                        let old = o.load(*wi);
                        let upd = o.fma(dcy, old, o.mul(kz, o.load(*si)));
                        *wi = o.store(if every { upd } else { o.select(on, upd, old) });
                    }
                }
            }
            AdaptScheme::ExplicitEuler => {
                for gc in 0..z.len() {
                    let k = o.mul(o.splat(dt), o.load(nn.q[gc]));
                    let (th, e) = (o.load(nn.theta[gc]), o.load(z[gc]));
                    let w = &mut nn.w[gc * rows..(gc + 1) * rows];
                    for (wi, si) in w.iter_mut().zip(&nn.s) {
                        let old = o.load(*wi);
                        let upd =
                            o.add(old, o.mul(k, o.sub(o.mul(o.load(*si), e), o.mul(th, old))));
                        *wi = o.store(if every { upd } else { o.select(on, upd, old) });
                    }
                }
            }
        }
    }
}

/// `dst[i] = m ? src[i] : dst[i]` per lane.
pub(super) fn blend(m: Mask, dst: &mut [Lanes], src: &[Lanes]) {
    for (d, s) in dst.iter_mut().zip(src) {
        *d = select(m, *s, *d);
    }
}
