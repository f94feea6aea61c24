//! The adaptive network part shared by all controllers: the network structure,
//! its weights (the adaptive state) and the adaptive law (50), plus the
//! discrete update schemes.

use crate::error::ConfigError;
use crate::network_input::InputFill;
pub(crate) use crate::network_input::{D_PER_JOINT, InputSignals};
use crate::validation::{check_finite, check_len, check_positive};
use alloc::{vec, vec::Vec};
use lanes::math;
use nn::{LearningGain, RbfNetwork, SigmaModification, Weights};

/// A network with its weights and adaptive law, handed to a controller.
///
/// * `network`: structure only (centres, width); input dimension must be `4n`.
/// * `weights`: `Ŵ`, `num_nodes × n` (column γ drives joint γ); the initial weights.
/// * `law`: `Q_γ`, `θ_γ` of (50), one per joint; validated: `Q_γ > 0` (every
///   diagonal entry, `Diagonal` of length `num_nodes`), `0 < θ_γ < √2` (58).
#[derive(Debug, Clone)]
pub struct NetworkPart<N> {
    /// Network structure (an [`RbfNetwork`]).
    pub network: N,
    /// Initial weights `Ŵ(0)`, `num_nodes × n`.
    pub weights: Weights,
    /// Gains `Q_γ`, `θ_γ` of (50).
    pub law: SigmaModification,
}

/// How [`Controller::adapt`](crate::Controller::adapt) advances the weights over
/// one controller period `dt`, with `S` and `z` of the last compute held.
/// Names ([`core::str::FromStr`], Python): `"zoh_exact"`, `"explicit_euler"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "snake_case")
)]
pub enum AdaptScheme {
    /// Exact solution of the linear ODE `Ŵ̇ = Q(S z − θŴ)` with `S`, `z` held
    /// (zero-order hold), per diagonal entry `q` of `Q_γ`:
    /// `Ŵ⁺ = e^{−qθdt} Ŵ + (1 − e^{−qθdt})/θ · S z`. Unconditionally stable;
    /// the factors are cached while `dt` does not change. The default.
    #[default]
    #[cfg_attr(feature = "serde", serde(rename = "zoh_exact"))]
    ExactZoh,
    /// Explicit Euler, `Ŵ⁺ = Ŵ + dt·Q(S z − θŴ)` (stable for `qθdt < 2`).
    ExplicitEuler,
}

/// A network with no nodes: the type to name for a controller without a
/// network (`IblfController::<NoNetwork>::new(params, None, …)`).
#[derive(Debug, Clone, Copy, Default)]
pub struct NoNetwork;

impl RbfNetwork for NoNetwork {
    fn input_dim(&self) -> usize {
        0
    }
    fn num_nodes(&self) -> usize {
        0
    }
    fn regressor(&self, _z: &[f64], _s: &mut [f64]) {}
}

/// Controller-side state of a network part: the part (structure, weights, law),
/// the input scaling and scratch buffers. The update scheme is the
/// controller's ([`Core`](crate::law::Core) holds it; `eval` and `adapt` take it).
#[derive(Debug, Clone)]
pub(crate) struct NnState<N> {
    pub(crate) part: NetworkPart<N>,
    /// Per-dimension input scale, length `4n` (identity by default).
    pub(crate) scale: Vec<f64>,
    /// Held regressor `S(Z)` of the last compute (scratch).
    pub(crate) s: Vec<f64>,
    /// dt for which `decay`/`gain` are valid (NaN: none yet).
    zoh_dt: f64,
    /// Per-entry ZOH factors `e^{−qθdt}`, `(1 − e^{−qθdt})/θ` (diagonal `Q_γ`).
    decay: Vec<f64>,
    gain: Vec<f64>,
    /// Per-column ZOH factors (scalar `Q_γ`).
    col_decay: Vec<f64>,
    col_gain: Vec<f64>,
    /// `Ŵ⁺` of the ZOH update at `zoh_dt`, written by the fused pass of
    /// [`eval`](Self::eval) while it reads `Ŵ` for `τ1`; valid while `pending`.
    next: Weights,
    /// `next` is the update of the current weights with the held `S`, `z`
    /// over `zoh_dt`: [`adapt`](Self::adapt) at that `dt` swaps it in.
    pub(crate) pending: bool,
    /// The instruction set of the fused pass, detected once at construction
    /// (AVX2 where the CPU has it and the `std` feature is on, else the
    /// baseline; [`crate::Core::use_portable_path`]).
    arch: pulp::Arch,
    /// The ZOH factors from `libm` instead of std ([`crate::Core::use_portable_path`]).
    libm: bool,
}

/// `(Σ w_i s_i, Σ w_i²)` over one column, four partial sums each
/// (`((p0 + p1) + (p2 + p3)) + tail`, lane `k` summing the entries `4j + k`,
/// the tail of `len mod 4` entries summed in order). With `next = Some(..)`
/// the same pass writes `next_i = upd(w_i, s_i, a_i, b_i)` (`a`, `b`:
/// per-entry factors, ignored by a scalar update), so `Ŵ` is read once for
/// `τ1`, `‖Ŵ_γ‖` and the ZOH update. Every lane is the sequential sum of its
/// own entries, so the result is the same bit for bit whether the compiler
/// keeps the four lanes in one AVX2 register, two SSE2 registers or four
/// scalars (no contraction into FMA: Rust does not fuse `a*b + c`). All
/// slices have the length of `w`.
#[inline(always)]
fn fused_column(
    w: &[f64],
    s: &[f64],
    (a, b): (&[f64], &[f64]),
    next: Option<&mut [f64]>,
    upd: impl Fn(f64, f64, f64, f64) -> f64,
) -> (f64, f64) {
    let len = w.len();
    let (s, a, b) = (&s[..len], &a[..len], &b[..len]);
    let (w4, wt) = w.as_chunks::<4>();
    let (s4, st) = s.as_chunks::<4>();
    let mut dot = [0.0f64; 4];
    let mut sq = [0.0f64; 4];
    if let Some(next) = next {
        let (n4, nt) = next[..len].as_chunks_mut::<4>();
        let (a4, at) = a.as_chunks::<4>();
        let (b4, bt) = b.as_chunks::<4>();
        for (((nc, wc), sc), (ac, bc)) in n4.iter_mut().zip(w4).zip(s4).zip(a4.iter().zip(b4)) {
            for k in 0..4 {
                nc[k] = upd(wc[k], sc[k], ac[k], bc[k]);
                dot[k] = math::mul_add(wc[k], sc[k], dot[k]);
                sq[k] = math::mul_add(wc[k], wc[k], sq[k]);
            }
        }
        for ((o, (&wi, &si)), (&ai, &bi)) in
            nt.iter_mut().zip(wt.iter().zip(st)).zip(at.iter().zip(bt))
        {
            *o = upd(wi, si, ai, bi);
        }
    } else {
        for (wc, sc) in w4.iter().zip(s4) {
            for k in 0..4 {
                dot[k] = math::mul_add(wc[k], sc[k], dot[k]);
                sq[k] = math::mul_add(wc[k], wc[k], sq[k]);
            }
        }
    }
    let (tail_dot, tail_sq) = tail_sums(wt, st);
    (
        (dot[0] + dot[1]) + (dot[2] + dot[3]) + tail_dot,
        (sq[0] + sq[1]) + (sq[2] + sq[3]) + tail_sq,
    )
}

/// `(Σ w_i s_i, Σ w_i²)` of a column's tail (fewer than four entries), in
/// order, with fused multiply-adds as the four-lane sums.
#[inline(always)]
fn tail_sums(wt: &[f64], st: &[f64]) -> (f64, f64) {
    let (mut d, mut q) = (0.0f64, 0.0f64);
    for (&x, &y) in wt.iter().zip(st) {
        d = math::mul_add(x, y, d);
        q = math::mul_add(x, x, q);
    }
    (d, q)
}

/// The update [`fused_column_simd`] writes into `Ŵ⁺` (none: only the sums).
#[derive(Clone, Copy)]
enum Update<'a> {
    None,
    /// `Ŵ⁺_i = d·w_i + kz·s_i` (scalar `Q_γ`).
    Scalar {
        d: f64,
        kz: f64,
    },
    /// `Ŵ⁺_i = d_i·w_i + (k_i·z)·s_i` (diagonal `Q_γ`).
    Diagonal {
        d: &'a [f64],
        k: &'a [f64],
        z: f64,
    },
}

/// [`fused_column`] with explicit four-lane vectors (`S::F64_LANES == 4`,
/// AVX2): the same lanes, the same sums and updates, bit for bit.
#[inline(always)]
fn fused_column_simd<S: pulp::Simd>(
    simd: S,
    w: &[f64],
    s: &[f64],
    update: Update<'_>,
    next: Option<&mut [f64]>,
) -> (f64, f64) {
    use pulp::bytemuck::{cast_slice, cast_slice_mut};
    debug_assert_eq!(S::F64_LANES, 4);
    let len = w.len();
    let main = len - len % 4;
    let s = &s[..len];
    let (wv, sv): (&[S::f64s], &[S::f64s]) = (cast_slice(&w[..main]), cast_slice(&s[..main]));
    let mut dot = simd.splat_f64s(0.0);
    let mut sq = dot;
    let mut sums = |wi: S::f64s, si: S::f64s| {
        dot = simd.mul_add_f64s(wi, si, dot);
        sq = simd.mul_add_f64s(wi, wi, sq);
    };
    match (update, next) {
        (Update::Scalar { d, kz }, Some(next)) => {
            let next = &mut next[..len];
            let (dv, kv) = (simd.splat_f64s(d), simd.splat_f64s(kz));
            let nv: &mut [S::f64s] = cast_slice_mut(&mut next[..main]);
            for ((o, &wi), &si) in nv.iter_mut().zip(wv).zip(sv) {
                *o = simd.mul_add_f64s(dv, wi, simd.mul_f64s(kv, si));
                sums(wi, si);
            }
            for i in main..len {
                next[i] = math::mul_add(d, w[i], kz * s[i]);
            }
        }
        (Update::Diagonal { d, k, z }, Some(next)) => {
            let (next, d, k) = (&mut next[..len], &d[..len], &k[..len]);
            let (dv, kv): (&[S::f64s], &[S::f64s]) =
                (cast_slice(&d[..main]), cast_slice(&k[..main]));
            let zv = simd.splat_f64s(z);
            let nv: &mut [S::f64s] = cast_slice_mut(&mut next[..main]);
            for ((o, (&wi, &si)), (&di, &ki)) in
                nv.iter_mut().zip(wv.iter().zip(sv)).zip(dv.iter().zip(kv))
            {
                let kz = simd.mul_f64s(ki, zv);
                *o = simd.mul_add_f64s(di, wi, simd.mul_f64s(kz, si));
                sums(wi, si);
            }
            for i in main..len {
                next[i] = math::mul_add(d[i], w[i], k[i] * z * s[i]);
            }
        }
        _ => {
            for (&wi, &si) in wv.iter().zip(sv) {
                sums(wi, si);
            }
        }
    }
    lane_sums::<S>(dot, sq, &w[main..], &s[main..])
}

/// The column sums of [`fused_column`] from the four-lane partial sums `dot`
/// (of `w s`) and `sq` (of `w²`) and the tail entries `wt`, `st`:
/// `((p0 + p1) + (p2 + p3)) + tail`.
#[inline(always)]
fn lane_sums<S: pulp::Simd>(dot: S::f64s, sq: S::f64s, wt: &[f64], st: &[f64]) -> (f64, f64) {
    use pulp::bytemuck::cast_slice;
    let (d4, q4): (&[f64], &[f64]) = (
        cast_slice(core::slice::from_ref(&dot)),
        cast_slice(core::slice::from_ref(&sq)),
    );
    let (tail_dot, tail_sq) = tail_sums(wt, st);
    (
        (d4[0] + d4[1]) + (d4[2] + d4[3]) + tail_dot,
        (q4[0] + q4[1]) + (q4[2] + q4[3]) + tail_sq,
    )
}

/// The scalar-`Q_γ` ZOH factors `(d, kz)` of two columns and their two
/// columns of `Ŵ⁺` ([`fused_pair_simd`]).
type PairUpdate<'a> = ([(f64, f64); 2], [&'a mut [f64]; 2]);

/// [`fused_column_simd`] of two columns `w[0]`, `w[1]` (same length) with
/// the same regressor `s` in one loop: each column keeps its own four lanes
/// and its own order, so both results are [`fused_column_simd`]'s bit for
/// bit; `S′` is loaded once per four rows for both, and the two columns'
/// sums are two independent chains each. `upd`: the scalar-`Q_γ` factors
/// `(d, kz)` of each column, with `next` the two columns of `Ŵ⁺`.
#[inline(always)]
fn fused_pair_simd<S: pulp::Simd>(
    simd: S,
    w: [&[f64]; 2],
    s: &[f64],
    upd: Option<PairUpdate<'_>>,
) -> [(f64, f64); 2] {
    use pulp::bytemuck::{cast_slice, cast_slice_mut};
    debug_assert_eq!(S::F64_LANES, 4);
    let len = w[0].len();
    let main = len - len % 4;
    let (w0, w1, s) = (&w[0][..len], &w[1][..len], &s[..len]);
    let w0v: &[S::f64s] = cast_slice(&w0[..main]);
    let w1v: &[S::f64s] = cast_slice(&w1[..main]);
    let sv: &[S::f64s] = cast_slice(&s[..main]);
    let zero = simd.splat_f64s(0.0);
    let (mut dot0, mut sq0, mut dot1, mut sq1) = (zero, zero, zero, zero);
    match upd {
        Some(([(d0, kz0), (d1, kz1)], [n0, n1])) => {
            let (n0, n1) = (&mut n0[..len], &mut n1[..len]);
            let (dv0, kv0) = (simd.splat_f64s(d0), simd.splat_f64s(kz0));
            let (dv1, kv1) = (simd.splat_f64s(d1), simd.splat_f64s(kz1));
            let n0v: &mut [S::f64s] = cast_slice_mut(&mut n0[..main]);
            let n1v: &mut [S::f64s] = cast_slice_mut(&mut n1[..main]);
            for (((o0, o1), (&a, &b)), &si) in
                n0v.iter_mut().zip(n1v).zip(w0v.iter().zip(w1v)).zip(sv)
            {
                *o0 = simd.mul_add_f64s(dv0, a, simd.mul_f64s(kv0, si));
                *o1 = simd.mul_add_f64s(dv1, b, simd.mul_f64s(kv1, si));
                dot0 = simd.mul_add_f64s(a, si, dot0);
                sq0 = simd.mul_add_f64s(a, a, sq0);
                dot1 = simd.mul_add_f64s(b, si, dot1);
                sq1 = simd.mul_add_f64s(b, b, sq1);
            }
            for i in main..len {
                n0[i] = math::mul_add(d0, w0[i], kz0 * s[i]);
                n1[i] = math::mul_add(d1, w1[i], kz1 * s[i]);
            }
        }
        None => {
            for ((&a, &b), &si) in w0v.iter().zip(w1v).zip(sv) {
                dot0 = simd.mul_add_f64s(a, si, dot0);
                sq0 = simd.mul_add_f64s(a, a, sq0);
                dot1 = simd.mul_add_f64s(b, si, dot1);
                sq1 = simd.mul_add_f64s(b, b, sq1);
            }
        }
    }
    let st = &s[main..];
    [
        lane_sums::<S>(dot0, sq0, &w0[main..], st),
        lane_sums::<S>(dot1, sq1, &w1[main..], st),
    ]
}

/// The regressor and the column loop of [`NnState::eval`] as one
/// [`pulp::WithSimd`] operation, so that [`pulp::Arch::dispatch`] compiles
/// it (inlined) once for the baseline target and once with AVX2 and picks
/// one at run time; the arithmetic is the same (see [`fused_column`]), only
/// the register width differs. The regressor's own dispatch (nn's AVX2
/// path) then nests in this context, which measured ≈ 2–3 % off the n = 2
/// step (one context switch fewer per step).
struct FusedPass<'a, N> {
    /// The network and its input `Z` (filled first, [`InputFill`]): the
    /// regressor is evaluated first, in the same AVX2 context (one dispatch
    /// for the network half of a step).
    network: &'a N,
    input: InputFill<'a>,
    w: &'a [f64],
    s: &'a mut [f64],
    z: &'a [f64],
    q: &'a [LearningGain],
    /// Per-column ZOH factors (scalar `Q_γ`).
    col: (&'a [f64], &'a [f64]),
    /// Per-entry ZOH factors (diagonal `Q_γ`).
    entry: (&'a [f64], &'a [f64]),
    /// `Ŵ⁺`, written when the ZOH factors are cached.
    next: Option<&'a mut [f64]>,
    tau1: &'a mut [f64],
    norms: &'a mut [f64],
}

/// The dispatched operation of [`NnState::eval`]: only references (a few
/// words), so that moving it through `pulp`'s dispatch into the AVX2
/// function is cheap; the slices of [`FusedPass`] are taken inside.
struct FusedOp<'a, 'b, N> {
    st: &'a mut NnState<N>,
    sig: &'a InputSignals<'b>,
    zin: &'a mut [f64],
    tau1: &'a mut [f64],
    norms: &'a mut [f64],
    speculate: bool,
}

impl<N: RbfNetwork> pulp::WithSimd for FusedOp<'_, '_, N> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) {
        let Self {
            st,
            sig,
            zin,
            tau1,
            norms,
            speculate,
        } = self;
        let NnState {
            part,
            scale,
            s,
            decay,
            gain,
            col_decay,
            col_gain,
            next,
            ..
        } = st;
        FusedPass {
            network: &part.network,
            input: InputFill { sig, scale, zin },
            w: part.weights.as_slice(),
            s,
            z: sig.z,
            q: &part.law.q,
            col: (col_decay, col_gain),
            entry: (decay, gain),
            next: speculate.then_some(next.as_mut_slice()),
            tau1,
            norms,
        }
        .run(simd);
    }
}

impl<N: RbfNetwork> FusedPass<'_, N> {
    #[inline(always)]
    fn run<S: pulp::Simd>(self, simd: S) {
        let Self {
            network,
            input,
            w,
            s,
            z,
            q,
            col,
            entry,
            mut next,
            tau1,
            norms,
        } = self;
        let zin = input.fill(simd);
        network.regressor(zin, s);
        let s: &[f64] = s;
        let rows = s.len();
        let cols = tau1.len();
        if S::F64_LANES == 4 {
            let diagonal = q.iter().any(|q| matches!(q, LearningGain::Diagonal(_)));
            match next {
                // an update with a diagonal `Q_γ` somewhere: column by column
                Some(next) if diagonal => {
                    for g in 0..cols {
                        let r = g * rows..(g + 1) * rows;
                        let update = match &q[g] {
                            LearningGain::Scalar(_) => Update::Scalar {
                                d: col.0[g],
                                kz: col.1[g] * z[g],
                            },
                            LearningGain::Diagonal(_) => Update::Diagonal {
                                d: &entry.0[r.clone()],
                                k: &entry.1[r.clone()],
                                z: z[g],
                            },
                        };
                        let wg = &w[r.clone()];
                        let (dot, sq) = fused_column_simd(simd, wg, s, update, Some(&mut next[r]));
                        tau1[g] = -dot;
                        norms[g] = math::sqrt(sq);
                    }
                }
                next => scalar_pass_simd(simd, w, s, z, col, next, tau1, norms),
            }
            return;
        }
        for (g, (t, nrm)) in tau1.iter_mut().zip(norms.iter_mut()).enumerate() {
            let r = g * rows..(g + 1) * rows;
            let wg = &w[r.clone()];
            let (dot, sq) = match next.as_deref_mut() {
                None => fused_column(wg, s, (s, s), None, |_, _, _, _| 0.0),
                Some(next) => {
                    let zg = z[g];
                    match &q[g] {
                        LearningGain::Scalar(_) => {
                            let (d, kz) = (col.0[g], col.1[g] * zg);
                            let upd =
                                |wi: f64, si: f64, _: f64, _: f64| math::mul_add(d, wi, kz * si);
                            fused_column(wg, s, (s, s), Some(&mut next[r]), upd)
                        }
                        LearningGain::Diagonal(_) => {
                            let factors = (&entry.0[r.clone()], &entry.1[r.clone()]);
                            let upd = |wi: f64, si: f64, d: f64, k: f64| {
                                math::mul_add(d, wi, k * zg * si)
                            };
                            fused_column(wg, s, factors, Some(&mut next[r]), upd)
                        }
                    }
                }
            };
            *t = -dot;
            *nrm = math::sqrt(sq);
        }
    }
}

/// The four-lane column loop of [`FusedPass`] when every `Q_γ` is scalar
/// (or nothing is updated; with a diagonal `Q_γ` the pass goes column by
/// column): the columns two at a time ([`fused_pair_simd`], each column's
/// [`fused_column_simd`] bit for bit), the last one alone if `n` is odd,
/// walked as chunks so that no column range is recomputed or
/// bounds-checked per column.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn scalar_pass_simd<S: pulp::Simd>(
    simd: S,
    w: &[f64],
    s: &[f64],
    z: &[f64],
    (decay, gain): (&[f64], &[f64]),
    next: Option<&mut [f64]>,
    tau1: &mut [f64],
    norms: &mut [f64],
) {
    let rows = s.len();
    let cols = tau1.len();
    let (z, decay, gain, norms) = (
        &z[..cols],
        &decay[..cols],
        &gain[..cols],
        &mut norms[..cols],
    );
    let mut out = |g: usize, (dot, sq): (f64, f64)| {
        tau1[g] = -dot;
        norms[g] = math::sqrt(sq);
    };
    let f = |g: usize| (decay[g], gain[g] * z[g]);
    let pairs = w[..cols * rows].chunks_exact(2 * rows);
    let last = pairs.remainder();
    match next {
        Some(next) => {
            let next = &mut next[..cols * rows];
            let mut next_pairs = next.chunks_exact_mut(2 * rows);
            for (k, (wp, np)) in pairs.zip(&mut next_pairs).enumerate() {
                let (g0, g1) = (2 * k, 2 * k + 1);
                let (w0, w1) = wp.split_at(rows);
                let (n0, n1) = np.split_at_mut(rows);
                let sums = fused_pair_simd(simd, [w0, w1], s, Some(([f(g0), f(g1)], [n0, n1])));
                out(g0, sums[0]);
                out(g1, sums[1]);
            }
            if !last.is_empty() {
                let (d, kz) = f(cols - 1);
                let update = Update::Scalar { d, kz };
                let nx = next_pairs.into_remainder();
                out(cols - 1, fused_column_simd(simd, last, s, update, Some(nx)));
            }
        }
        None => {
            for (k, wp) in pairs.enumerate() {
                let (w0, w1) = wp.split_at(rows);
                let sums = fused_pair_simd(simd, [w0, w1], s, None);
                out(2 * k, sums[0]);
                out(2 * k + 1, sums[1]);
            }
            if !last.is_empty() {
                out(
                    cols - 1,
                    fused_column_simd(simd, last, s, Update::None, None),
                );
            }
        }
    }
}

impl<N: RbfNetwork> NnState<N> {
    pub(crate) fn new(part: NetworkPart<N>, n: usize) -> Result<Self, ConfigError> {
        check_len(
            "network input dimension (4n)",
            D_PER_JOINT * n,
            part.network.input_dim(),
        )?;
        let rows = part.network.num_nodes();
        check_len("weight rows (network nodes)", rows, part.weights.rows())?;
        check_len("weight columns (joints)", n, part.weights.cols())?;
        check_len("adaptive law Q (one per joint)", n, part.law.q.len())?;
        check_len(
            "adaptive law theta (one per joint)",
            n,
            part.law.theta.len(),
        )?;
        for (g, q) in part.law.q.iter().enumerate() {
            match q {
                LearningGain::Scalar(v) => check_positive("Q", g, *v)?,
                LearningGain::Diagonal(d) => {
                    check_len("adaptive law Q diagonal (nodes)", rows, d.len())?;
                    for v in d {
                        check_positive("Q", g, *v)?;
                    }
                }
            }
        }
        for (g, &th) in part.law.theta.iter().enumerate() {
            check_finite("theta", g, th)?;
            if !(th > 0.0 && th < core::f64::consts::SQRT_2) {
                return Err(ConfigError::ThetaOutOfRange {
                    joint: g,
                    value: th,
                });
            }
        }
        for (i, &w) in part.weights.as_slice().iter().enumerate() {
            check_finite("initial weight", i, w)?;
        }
        let nw = rows * n;
        Ok(Self {
            part,
            scale: vec![1.0; D_PER_JOINT * n],
            s: vec![0.0; rows],
            zoh_dt: f64::NAN,
            decay: vec![0.0; nw],
            gain: vec![0.0; nw],
            col_decay: vec![0.0; n],
            col_gain: vec![0.0; n],
            next: Weights::zeros(rows, n),
            pending: false,
            arch: crate::detected_arch(),
            libm: false,
        })
    }

    pub(crate) fn set_scale(&mut self, scale: &[f64]) -> Result<(), ConfigError> {
        check_len("input scale (4n)", self.scale.len(), scale.len())?;
        for (i, &c) in scale.iter().enumerate() {
            check_finite("input scale", i, c)?;
            if c == 0.0 {
                return Err(ConfigError::NotPositive {
                    what: "|input scale|",
                    joint: i,
                    value: c,
                });
            }
        }
        self.scale.copy_from_slice(scale);
        Ok(())
    }

    /// Input `Z` into `zin` (from `sig`), regressor at `Z`, `τ1 = −Ŵᵀ S` into `tau1`, `‖Ŵ_γ‖` into `norms`, in
    /// one pass over `Ŵ`. When the ZOH factors of a previous
    /// [`adapt`](Self::adapt) are cached, the same pass writes the update
    /// `Ŵ⁺ = e^{−qθdt} Ŵ + (1 − e^{−qθdt})/θ · S z` with this `S` and `z`
    /// (the error `z` of the step, length n) into `next` and marks it
    /// `pending` (`scheme` [`AdaptScheme::ExactZoh`] only); `adapt` at that
    /// `dt` then only swaps it in.
    #[inline]
    pub(crate) fn eval(
        &mut self,
        scheme: AdaptScheme,
        sig: InputSignals<'_>,
        zin: &mut [f64],
        tau1: &mut [f64],
        norms: &mut [f64],
    ) {
        let rows = self.s.len();
        assert_eq!(
            self.part.weights.as_slice().len(),
            rows * tau1.len(),
            "weights vs regressor"
        );
        let speculate = scheme == AdaptScheme::ExactZoh && !self.zoh_dt.is_nan();
        let arch = self.arch;
        arch.dispatch(FusedOp {
            st: self,
            sig: &sig,
            zin,
            tau1,
            norms,
            speculate,
        });
        self.pending = speculate;
    }

    /// From now on the fused pass runs on the portable kernels and the ZOH
    /// factors come from `libm` (recomputed at the next `adapt`).
    pub(crate) fn use_portable_path(&mut self) {
        self.arch = pulp::Arch::Scalar;
        self.libm = true;
        self.zoh_dt = f64::NAN;
        self.pending = false;
    }

    pub(crate) fn clear_held(&mut self) {
        self.pending = false;
        self.s.iter_mut().for_each(|v| *v = 0.0);
    }

    /// One discrete step of (50) by `scheme` over `dt` with `S` (held) and `z`.
    #[track_caller]
    pub(crate) fn adapt(&mut self, scheme: AdaptScheme, dt: f64, z: &[f64]) {
        assert!(
            dt.is_finite() && dt >= 0.0,
            "adapt: dt must be finite and >= 0, got {dt}"
        );
        let pending = core::mem::replace(&mut self.pending, false);
        if pending && dt == self.zoh_dt && scheme == AdaptScheme::ExactZoh {
            // Computed by `eval` from these weights, this S and z, bit for bit
            // the update below.
            core::mem::swap(&mut self.part.weights, &mut self.next);
            return;
        }
        match scheme {
            AdaptScheme::ExplicitEuler => {
                let p = &mut self.part;
                p.network
                    .gradient_step(&mut p.weights, &self.s, z, &p.law, dt);
            }
            AdaptScheme::ExactZoh => {
                let rows = self.s.len();
                let law = &self.part.law;
                if dt != self.zoh_dt {
                    for g in 0..z.len() {
                        let th = law.theta[g];
                        let r = g * rows..(g + 1) * rows;
                        match &law.q[g] {
                            LearningGain::Scalar(q) => {
                                let x = q * th * dt;
                                let (d, m1) = zoh_factors(-x, self.libm);
                                self.col_decay[g] = d;
                                self.col_gain[g] = -m1 / th;
                            }
                            LearningGain::Diagonal(qd) => {
                                for ((d, k), q) in self.decay[r.clone()]
                                    .iter_mut()
                                    .zip(&mut self.gain[r])
                                    .zip(qd)
                                {
                                    let x = q * th * dt;
                                    let (e, m1) = zoh_factors(-x, self.libm);
                                    *d = e;
                                    *k = -m1 / th;
                                }
                            }
                        }
                    }
                    self.zoh_dt = dt;
                }
                let w = self.part.weights.as_mut_slice();
                for (g, &zg) in z.iter().enumerate() {
                    let r = g * rows..(g + 1) * rows;
                    match &law.q[g] {
                        LearningGain::Scalar(_) => {
                            let (d, kz) = (self.col_decay[g], self.col_gain[g] * zg);
                            for (wi, si) in w[r].iter_mut().zip(&self.s) {
                                *wi = math::mul_add(d, *wi, kz * si);
                            }
                        }
                        LearningGain::Diagonal(_) => {
                            for (((wi, si), d), k) in w[r.clone()]
                                .iter_mut()
                                .zip(&self.s)
                                .zip(&self.decay[r.clone()])
                                .zip(&self.gain[r])
                            {
                                *wi = math::mul_add(*d, *wi, k * zg * si);
                            }
                        }
                    }
                }
            }
        }
    }

    /// `out = Q_γ[S z_γ − θ_γ w_γ]` (50) at weights `w` (column-major).
    #[track_caller]
    pub(crate) fn derivative(&self, w: &[f64], z: &[f64], out: &mut [f64]) {
        let rows = self.s.len();
        let nw = rows * z.len();
        assert_eq!(w.len(), nw, "adaptive_derivative: weight length");
        assert_eq!(out.len(), nw, "adaptive_derivative: output length");
        let law = &self.part.law;
        for (g, &zg) in z.iter().enumerate() {
            let (q, th) = (&law.q[g], law.theta[g]);
            let r = g * rows..(g + 1) * rows;
            for (i, ((o, wi), si)) in out[r.clone()]
                .iter_mut()
                .zip(&w[r])
                .zip(&self.s)
                .enumerate()
            {
                *o = q.at(i) * (si * zg - th * wi);
            }
        }
    }
}

/// `(e^x, e^x − 1)`, from `libm` or from std (the same functions without std).
#[inline]
fn zoh_factors(x: f64, libm: bool) -> (f64, f64) {
    if libm {
        (libm::exp(x), libm::expm1(x))
    } else {
        (math::exp(x), math::exp_m1(x))
    }
}

#[cfg(test)]
mod tests;
