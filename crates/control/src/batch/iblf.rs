//! [`IblfLanes`]: the paper's iBLF adaptive neural controller (48) for a
//! group of [`LANES`] runs in lockstep, one run per lane of a four-lane
//! vector (structure-of-arrays over the runs: joint `i` of lane `l` at
//! `x[i][l]`, weight `k` of column `γ` of lane `l` at `w[γ·N + k][l]`).
//!
//! # Bit for bit with the single-run controller
//!
//! Lane `l` performs exactly the operations, in exactly the order, of the
//! [`IblfController`](crate::IblfController) built from the lane's spec, so
//! its results are that controller's bit for bit (IEEE-754 `+ − × ÷ √` are
//! correctly rounded whatever the register width, and every fused
//! multiply-add of the single-run path is a fused multiply-add here, and no
//! other `a·b + c` is fused):
//!
//! * the first step (11), `α̇`, the iBLF terms of §3.1 and `V1` (7) are
//!   [`JointTerms::new`](crate::iblf::JointTerms::new) and
//!   [`virtual_control_from_terms`](crate::virtual_control::virtual_control_from_terms)
//!   per lane (the order `crate::iblf_lanes` documents), the `ln(1 + x)`
//!   parts from the same degree-19 polynomials (fused multiply-adds) inside
//!   the series radius and from `ln_1p` outside it, lane by lane;
//! * `τ2` (15) is [`tau2`](crate::tau2::tau2) per lane (joint sums in joint order);
//! * the network input `Z` (Fig. 2 / eq. 65) is the scaled `ξ_j`; the
//!   DCRBF regressor (36) on the paper's two-level grid is nn's (the
//!   squared distances, one batched four-lane `exp` of `lanes` for the whole
//!   group, the tensor expansion `((e_0·e_1)·e_2)·e_3`, the prefix/suffix
//!   scale, or the normalised factors); any other network (a grid with
//!   other level counts, the conventional RBF (29), the constant regressor)
//!   runs nn's own `regressor` lane by lane on the gathered input;
//! * `τ1 = −Ŵᵀ S′` and `‖Ŵ_γ‖` are the single run's four partial sums
//!   (entries `4j + k` in partial sum `k`, fused multiply-adds, combined as
//!   `((p0 + p1) + (p2 + p3)) + tail`);
//! * the adaptive law (50) is the exact zero-order-hold update
//!   `Ŵ⁺ = e^{−qθdt} Ŵ + (1 − e^{−qθdt})/θ · S′ z` (one fused multiply-add
//!   per weight, the factors from std's `exp`, `exp_m1` per lane) or the
//!   explicit Euler step of nn's `gradient_step`.
//!
//! tests/batch_iblf.rs checks it against four single-run controllers in a
//! closed loop, every output and weight bit for bit.
//!
//! # Errors and masks
//!
//! An inactive lane (mask `false`) is never read into the state or
//! written. An active lane whose inputs fail the single run's checks gets
//! the same [`StepError`] (the first non-finite input, then the barrier:
//! `BarrierReached`, `ReferenceOutsideBarrier`, with the same joint) and
//! nothing of it is modified; a lane whose first-step signals or torque are
//! non-finite gets the same `NonFinite` error and its held `S′` and `z` are
//! zeroed, as in the single run (so a later `adapt` only decays).

use alloc::string::{String, ToString};
use alloc::vec;
use alloc::vec::Vec;

use lanes::math;
use nn::RbfNetwork;
use pulp::bytemuck::cast;

use super::{LANES, LaneController, LaneDiagnostics, LaneReference, Lanes, Mask};
use crate::controller::{InputLayout, Reference};
use crate::error::{ConfigError, StepError};
use crate::iblf::{SERIES_RADIUS, log1p_parts};
use crate::network_part::AdaptScheme;
use crate::spec::{ControllerSpec, LawSpec, Network};
use crate::tau2::Tau2Form;
use crate::validation::{check_signals_finite, check_step_finite, check_tau};

/// Why [`IblfLanes::new`] cannot step the four specs as one group; the
/// batched simulator then falls back to [`PerLane`](super::PerLane).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LaneBuildError {
    /// Lane `lane`'s law is not the iBLF (48) (e.g. `"log_blf"`,
    /// `"backstepping"` or a custom law): [`IblfLanes`] covers only the iBLF.
    #[error("lane {lane}: law {kind:?} is not the iBLF law this lane-parallel controller covers")]
    UnsupportedLaw {
        /// Lane index (0..4).
        lane: usize,
        /// The law's registry name.
        kind: String,
    },
    /// Lane `lane` does not share the group's structure in `what`
    /// (`"number of joints"`, `"tau2 form"`, `"input layout"`,
    /// `"adapt scheme"`, `"network"`): lane 0's setting is the group's.
    #[error("lane {lane}: {what} differs from lane 0's (a lane group shares its structure)")]
    Mismatch {
        /// Lane index (1..4).
        lane: usize,
        /// Which setting.
        what: &'static str,
    },
    /// Lane `lane`'s spec is invalid ([`ControllerSpec::check`]).
    #[error("lane {lane}: {source}")]
    Config {
        /// Lane index (0..4).
        lane: usize,
        /// The validation error (names the quantity and the joint).
        source: ConfigError,
    },
}

// ---------------------------------------------------------------------------
// Four-lane arithmetic, written once for plain arrays (any CPU) and once for
// four-lane registers (`pulp`'s AVX2 `Simd`): every operation is one IEEE
// operation per lane (or an exact bit manipulation), so both give the same bits.

/// The operations the lane kernels are written in.
trait Ops: Copy {
    type V: Copy;
    type M: Copy;
    fn load(self, x: Lanes) -> Self::V;
    fn store(self, v: Self::V) -> Lanes;
    fn splat(self, x: f64) -> Self::V;
    fn add(self, a: Self::V, b: Self::V) -> Self::V;
    fn sub(self, a: Self::V, b: Self::V) -> Self::V;
    fn mul(self, a: Self::V, b: Self::V) -> Self::V;
    fn div(self, a: Self::V, b: Self::V) -> Self::V;
    fn neg(self, a: Self::V) -> Self::V;
    /// `a·b + c` rounded once.
    fn fma(self, a: Self::V, b: Self::V, c: Self::V) -> Self::V;
    fn sqrt(self, a: Self::V) -> Self::V;
    /// `m ? a : b` per lane.
    fn select(self, m: Self::M, a: Self::V, b: Self::V) -> Self::V;
    /// `|a| < b` per lane (false for NaN).
    fn abs_lt(self, a: Self::V, b: Self::V) -> Self::M;
    fn lt(self, a: Self::V, b: Self::V) -> Self::M;
    fn le(self, a: Self::V, b: Self::V) -> Self::M;
    fn and(self, a: Self::M, b: Self::M) -> Self::M;
    fn mask(self, m: Mask) -> Self::M;
    fn unmask(self, m: Self::M) -> Mask;
}

/// Plain arrays, lane by lane (the portable path).
#[derive(Clone, Copy)]
struct Portable;

impl Ops for Portable {
    type V = Lanes;
    type M = Mask;
    #[inline(always)]
    fn load(self, x: Lanes) -> Lanes {
        x
    }
    #[inline(always)]
    fn store(self, v: Lanes) -> Lanes {
        v
    }
    #[inline(always)]
    fn splat(self, x: f64) -> Lanes {
        [x; LANES]
    }
    #[inline(always)]
    fn add(self, a: Lanes, b: Lanes) -> Lanes {
        core::array::from_fn(|l| a[l] + b[l])
    }
    #[inline(always)]
    fn sub(self, a: Lanes, b: Lanes) -> Lanes {
        core::array::from_fn(|l| a[l] - b[l])
    }
    #[inline(always)]
    fn mul(self, a: Lanes, b: Lanes) -> Lanes {
        core::array::from_fn(|l| a[l] * b[l])
    }
    #[inline(always)]
    fn div(self, a: Lanes, b: Lanes) -> Lanes {
        core::array::from_fn(|l| a[l] / b[l])
    }
    #[inline(always)]
    fn neg(self, a: Lanes) -> Lanes {
        core::array::from_fn(|l| -a[l])
    }
    #[inline(always)]
    fn fma(self, a: Lanes, b: Lanes, c: Lanes) -> Lanes {
        core::array::from_fn(|l| math::mul_add(a[l], b[l], c[l]))
    }
    #[inline(always)]
    fn sqrt(self, a: Lanes) -> Lanes {
        core::array::from_fn(|l| math::sqrt(a[l]))
    }
    #[inline(always)]
    fn select(self, m: Mask, a: Lanes, b: Lanes) -> Lanes {
        core::array::from_fn(|l| if m[l] { a[l] } else { b[l] })
    }
    #[inline(always)]
    fn abs_lt(self, a: Lanes, b: Lanes) -> Mask {
        core::array::from_fn(|l| a[l].abs() < b[l])
    }
    #[inline(always)]
    fn lt(self, a: Lanes, b: Lanes) -> Mask {
        core::array::from_fn(|l| a[l] < b[l])
    }
    #[inline(always)]
    fn le(self, a: Lanes, b: Lanes) -> Mask {
        core::array::from_fn(|l| a[l] <= b[l])
    }
    #[inline(always)]
    fn and(self, a: Mask, b: Mask) -> Mask {
        core::array::from_fn(|l| a[l] & b[l])
    }
    #[inline(always)]
    fn mask(self, m: Mask) -> Mask {
        m
    }
    #[inline(always)]
    fn unmask(self, m: Mask) -> Mask {
        m
    }
}

/// Four-lane registers of a `pulp` SIMD context with `F64_LANES == 4`
/// (AVX2): one instruction per operation.
#[derive(Clone, Copy)]
struct Wide<S>(S);

impl<S: pulp::Simd> Ops for Wide<S> {
    type V = S::f64s;
    type M = S::m64s;
    #[inline(always)]
    fn load(self, x: Lanes) -> S::f64s {
        cast(x)
    }
    #[inline(always)]
    fn store(self, v: S::f64s) -> Lanes {
        cast(v)
    }
    #[inline(always)]
    fn splat(self, x: f64) -> S::f64s {
        self.0.splat_f64s(x)
    }
    #[inline(always)]
    fn add(self, a: S::f64s, b: S::f64s) -> S::f64s {
        self.0.add_f64s(a, b)
    }
    #[inline(always)]
    fn sub(self, a: S::f64s, b: S::f64s) -> S::f64s {
        self.0.sub_f64s(a, b)
    }
    #[inline(always)]
    fn mul(self, a: S::f64s, b: S::f64s) -> S::f64s {
        self.0.mul_f64s(a, b)
    }
    #[inline(always)]
    fn div(self, a: S::f64s, b: S::f64s) -> S::f64s {
        self.0.div_f64s(a, b)
    }
    #[inline(always)]
    fn neg(self, a: S::f64s) -> S::f64s {
        self.0.neg_f64s(a)
    }
    #[inline(always)]
    fn fma(self, a: S::f64s, b: S::f64s, c: S::f64s) -> S::f64s {
        self.0.mul_add_f64s(a, b, c)
    }
    #[inline(always)]
    fn sqrt(self, a: S::f64s) -> S::f64s {
        self.0.sqrt_f64s(a)
    }
    #[inline(always)]
    fn select(self, m: S::m64s, a: S::f64s, b: S::f64s) -> S::f64s {
        self.0.select_f64s(m, a, b)
    }
    #[inline(always)]
    fn abs_lt(self, a: S::f64s, b: S::f64s) -> S::m64s {
        self.0.less_than_f64s(self.0.abs_f64s(a), b)
    }
    #[inline(always)]
    fn lt(self, a: S::f64s, b: S::f64s) -> S::m64s {
        self.0.less_than_f64s(a, b)
    }
    #[inline(always)]
    fn le(self, a: S::f64s, b: S::f64s) -> S::m64s {
        self.0.less_than_or_equal_f64s(a, b)
    }
    #[inline(always)]
    fn and(self, a: S::m64s, b: S::m64s) -> S::m64s {
        self.0.and_m64s(a, b)
    }
    #[inline(always)]
    fn mask(self, m: Mask) -> S::m64s {
        let v: Lanes = m.map(|b| if b { 1.0 } else { 0.0 });
        self.0.less_than_f64s(self.0.splat_f64s(0.5), cast(v))
    }
    #[inline(always)]
    fn unmask(self, m: S::m64s) -> Mask {
        let v: [u64; 4] = cast(m);
        v.map(|x| x != 0)
    }
}

/// `m ? a : b` per lane of plain arrays.
#[inline(always)]
fn select(m: Mask, a: Lanes, b: Lanes) -> Lanes {
    Portable.select(m, a, b)
}

#[inline(always)]
fn all(m: Mask) -> bool {
    m[0] & m[1] & m[2] & m[3]
}

/// `[ℓ(x), h(x)/x², φ(x)]` of four lanes from the degree-19 polynomials:
/// `crate::iblf`'s `poly_parts` per lane, the same fused steps in the same order.
#[inline(always)]
fn poly_parts4<O: Ops>(o: O, x: O::V) -> [O::V; 3] {
    use crate::log1p_poly::LOG1P_POLY as C;
    let x2 = o.mul(x, x);
    let x4 = o.mul(x2, x2);
    let mut out = [x; 3];
    for (i, out_i) in out.iter_mut().enumerate() {
        let mut q = [x; 4];
        for (k, qk) in q.iter_mut().enumerate() {
            let mut acc = o.splat(C[16 + k][i]);
            for m in (0..4).rev() {
                acc = o.fma(acc, x4, o.splat(C[4 * m + k][i]));
            }
            *qk = acc;
        }
        let lo = o.fma(x, q[1], q[0]);
        let hi = o.fma(x, q[3], q[2]);
        *out_i = o.fma(x2, hi, lo);
    }
    out
}

/// `(ℓ, h, φ)` of [`log1p_parts`] for four lanes: the polynomials where
/// `|x| <` [`SERIES_RADIUS`], `ln_1p` lane by lane elsewhere.
#[inline(always)]
fn log1p_parts4<O: Ops>(o: O, x: O::V) -> [O::V; 3] {
    let inside = o.abs_lt(x, o.splat(SERIES_RADIUS));
    let xs = o.select(inside, x, o.splat(0.0));
    let [ell, hs, phi] = poly_parts4(o, xs);
    let h = o.mul(o.mul(x, x), hs);
    let m = o.unmask(inside);
    if all(m) {
        return [ell, h, phi];
    }
    let (xl, mut el, mut hl, mut fl) = (o.store(x), o.store(ell), o.store(h), o.store(phi));
    for l in 0..LANES {
        if !m[l] {
            (el[l], hl[l], fl[l]) = log1p_parts(xl[l]);
        }
    }
    [o.load(el), o.load(hl), o.load(fl)]
}

// ---------------------------------------------------------------------------

/// The two-level DCRBF grid (every input dimension has two centres, the
/// paper's `{−1, 1}`), flattened for the lane kernel.
#[derive(Debug, Clone)]
struct TwoLevel {
    /// Centres `(c_0, c_1)` of each of the four input dimensions.
    c: [(f64, f64); 4],
    /// `1/Δ²` (or `1/(2b²)`).
    inv: f64,
    /// The normalised regressor `S′/P` (nn's `Dcrbf::normalised`).
    normalise: bool,
}

/// The network half of the group: structure, per-lane weights and gains,
/// held regressor, scratch.
#[derive(Debug, Clone)]
struct LaneNet {
    network: Network,
    /// The lane kernel's grid (a two-level DCRBF), else nn's regressor per lane.
    two_level: Option<TwoLevel>,
    /// Regressor length `N`.
    rows: usize,
    /// `Ŵ`, column-major (`w[γ·N + k]`), per lane.
    w: Vec<Lanes>,
    /// Held regressor `S′(Z)` of the last compute, per lane.
    s: Vec<Lanes>,
    /// The regressor of the step being computed (swapped into `s`).
    s_new: Vec<Lanes>,
    /// `Q_γ = q_γ·I` and `θ_γ` of (50), per joint and lane.
    q: Vec<Lanes>,
    theta: Vec<Lanes>,
    /// Input scale `c_j` (length 4n), per lane.
    scale: Vec<Lanes>,
    /// Network input `Z` (length 4n), per lane.
    zin: Vec<Lanes>,
    /// Exponent arguments, then exponentials, of the two-level regressor
    /// (`n·4·k`, `k` = 2, or 1 normalised), per lane.
    exps: Vec<Lanes>,
    /// `σ_j` and the suffix products of the scale (n each), per lane.
    sums: Vec<Lanes>,
    suffix: Vec<Lanes>,
    /// `dt` of the cached ZOH factors (NaN: none yet).
    zoh_dt: f64,
    /// ZOH factors `e^{−qθdt}`, `(1 − e^{−qθdt})/θ` per column and lane.
    decay: Vec<Lanes>,
    gain: Vec<Lanes>,
    /// `Ŵ⁺` of the ZOH update at `zoh_dt` with the held `S′`, `z`, written
    /// by the compute pass while it reads `Ŵ` for `τ1` (as the single run's
    /// fused pass); valid while `pending`.
    next: Vec<Lanes>,
    /// `next` is the update of the current weights over `zoh_dt` for every lane.
    pending: bool,
    /// One lane's `Z` and `S′` for nn's own regressor.
    z_lane: Vec<f64>,
    s_lane: Vec<f64>,
}

/// The paper's iBLF + network controller for four runs in lockstep
/// (see the module docs): per-lane gains `k1` (1/s), `k2` (N·m·s/rad),
/// barrier `k_a` (rad), `Q_γ`, `θ_γ` and initial weights of (50), input
/// scale; shared structure: `n`, the τ2 form (15), the input layout
/// (Fig. 2 / eq. 24), the network (kind, grid, width, normalisation) and
/// the adaptation scheme. Lane `l`'s results are those of
/// `specs[l].build()` bit for bit. Allocation-free after construction.
#[derive(Debug, Clone)]
pub struct IblfLanes {
    n: usize,
    tau2: Tau2Form,
    layout: InputLayout,
    scheme: AdaptScheme,
    k1: Vec<Lanes>,
    k2: Vec<Lanes>,
    ka: Vec<Lanes>,
    net: Option<LaneNet>,
    diag: LaneDiagnostics,
    /// The diagnostics of the step being computed (swapped or blended into `diag`).
    next: LaneDiagnostics,
    /// Barrier gains `g_i` of the step (scratch for τ2).
    g: Vec<Lanes>,
    /// One lane's `x1, x2, x_d, ẋ_d, ẍ_d, ·` (n each) for the error paths.
    buf: Vec<f64>,
    arch: pulp::Arch,
}

/// Lane `l` of `v` into `out` (same length).
fn gather(v: &[Lanes], l: usize, out: &mut [f64]) {
    for (o, x) in out.iter_mut().zip(v) {
        *o = x[l];
    }
}

impl IblfLanes {
    /// The group of the four specs, lane `l` from `specs[l]`.
    ///
    /// # Errors
    /// [`LaneBuildError::UnsupportedLaw`] if a law is not
    /// [`LawSpec::Iblf`]; [`LaneBuildError::Config`] if a spec fails
    /// [`ControllerSpec::check`]; [`LaneBuildError::Mismatch`] if a lane's
    /// number of joints, τ2 form, input layout, adaptation scheme or
    /// network structure differs from lane 0's.
    pub fn new(specs: [&ControllerSpec; LANES]) -> Result<Self, LaneBuildError> {
        let s0 = specs[0];
        let mut tau2 = Tau2Form::paper();
        for (lane, s) in specs.iter().enumerate() {
            let LawSpec::Iblf { tau2: t } = s.law else {
                return Err(LaneBuildError::UnsupportedLaw {
                    lane,
                    kind: s.law.kind().to_string(),
                });
            };
            if lane == 0 {
                tau2 = t;
            }
            s.check()
                .map_err(|source| LaneBuildError::Config { lane, source })?;
            let mismatch = |what| Err(LaneBuildError::Mismatch { lane, what });
            if s.dof() != s0.dof() {
                return mismatch("number of joints");
            }
            if t != tau2 {
                return mismatch("tau2 form");
            }
            if s.layout != s0.layout {
                return mismatch("input layout");
            }
            if s.adapt_scheme != s0.adapt_scheme {
                return mismatch("adapt scheme");
            }
            let net = |s: &ControllerSpec| s.network.as_ref().map(|x| x.network.clone());
            if net(s) != net(s0) {
                return mismatch("network");
            }
        }
        let n = s0.dof();
        let per_lane = |f: &dyn Fn(&ControllerSpec, usize) -> f64, len: usize| -> Vec<Lanes> {
            (0..len)
                .map(|i| core::array::from_fn(|l| f(specs[l], i)))
                .collect()
        };
        let net = s0.network.as_ref().map(|ns0| {
            let rows = ns0.network.num_nodes();
            let two_level = match &ns0.network {
                Network::Dcrbf(d)
                    if d.grid().dims() == 4 && (0..4).all(|i| d.grid().count(i) == 2) =>
                {
                    let g = d.grid();
                    Some(TwoLevel {
                        c: core::array::from_fn(|i| (g.levels(i)[0], g.levels(i)[1])),
                        inv: g.inv_denominator(),
                        normalise: d.normalised(),
                    })
                }
                _ => None,
            };
            let k = match &two_level {
                Some(t) if t.normalise => 1,
                _ => 2,
            };
            let ns = |s: &ControllerSpec| s.network.as_ref().expect("same network kind").clone();
            let w0: Lanes = core::array::from_fn(|l| ns(specs[l]).initial_weight);
            LaneNet {
                network: ns0.network.clone(),
                two_level,
                rows,
                w: vec![w0; rows * n],
                s: vec![[0.0; LANES]; rows],
                s_new: vec![[0.0; LANES]; rows],
                q: per_lane(&|s, i| ns(s).q[i], n),
                theta: per_lane(&|s, i| ns(s).theta[i], n),
                scale: per_lane(
                    &|s, i| {
                        if s.input_scale.is_empty() {
                            1.0
                        } else {
                            s.input_scale[i]
                        }
                    },
                    4 * n,
                ),
                zin: vec![[0.0; LANES]; 4 * n],
                exps: vec![[0.0; LANES]; 4 * k * n],
                sums: vec![[0.0; LANES]; n],
                suffix: vec![[0.0; LANES]; n],
                zoh_dt: f64::NAN,
                decay: vec![[0.0; LANES]; n],
                gain: vec![[0.0; LANES]; n],
                next: vec![[0.0; LANES]; rows * n],
                pending: false,
                z_lane: vec![0.0; 4 * n],
                s_lane: vec![0.0; rows],
            }
        });
        Ok(Self {
            n,
            tau2,
            layout: s0.layout,
            scheme: s0.adapt_scheme,
            k1: per_lane(&|s, i| s.k1[i], n),
            k2: per_lane(&|s, i| s.k2[i], n),
            ka: per_lane(&|s, i| s.ka[i], n),
            net,
            diag: LaneDiagnostics::zeros(n),
            next: LaneDiagnostics::zeros(n),
            g: vec![[0.0; LANES]; n],
            buf: vec![0.0; 6 * n],
            arch: crate::detected_arch(),
        })
    }

    /// Runs every later step on the portable kernels (plain four-lane
    /// arrays, one `f64` per operation: the path of a CPU without AVX2 and of
    /// the no_std build) instead of the AVX2 ones detected at construction:
    /// the same operations in the same order, so the same bits (tested).
    /// The elementary functions stay std's (`ln_1p` outside the series,
    /// `exp`, `exp_m1` of the ZOH factors), as the single run's default path.
    /// Allocation-free.
    pub fn use_portable_kernels(&mut self) {
        self.arch = pulp::Arch::Scalar;
    }

    /// The τ2 form (15) of every lane.
    pub fn tau2_form(&self) -> Tau2Form {
        self.tau2
    }

    /// The network, if any (the same structure in every lane).
    pub fn network(&self) -> Option<&Network> {
        self.net.as_ref().map(|n| &n.network)
    }

    /// Lane `lane`'s held regressor `S′(Z)` of the last compute into `out`
    /// (length: the network's nodes; empty without a network).
    ///
    /// # Panics
    /// If `lane ≥ LANES` or `out` has another length.
    pub fn regressor(&self, lane: usize, out: &mut [f64]) {
        match &self.net {
            Some(nn) => {
                assert_eq!(out.len(), nn.rows, "regressor length");
                gather(&nn.s, lane, out);
            }
            None => assert!(out.is_empty(), "no network: the regressor is empty"),
        }
    }

    /// The input checks of the single run for lane `l` (the first
    /// non-finite input, then the barrier: `BarrierReached` before
    /// `ReferenceOutsideBarrier` per joint, joint by joint).
    fn lane_input_error(
        &mut self,
        l: usize,
        x1: &[Lanes],
        x2: &[Lanes],
        r: &LaneReference<'_>,
    ) -> Result<(), StepError> {
        let n = self.n;
        let (a, rest) = self.buf.split_at_mut(n);
        let (b, rest) = rest.split_at_mut(n);
        let (c, rest) = rest.split_at_mut(n);
        let (d, rest) = rest.split_at_mut(n);
        let (e, _) = rest.split_at_mut(n);
        gather(x1, l, a);
        gather(x2, l, b);
        gather(r.xd, l, c);
        gather(r.xd_dot, l, d);
        gather(r.xd_ddot, l, e);
        let rf = Reference {
            xd: c,
            xd_dot: d,
            xd_ddot: e,
        };
        check_step_finite(a, b, &rf)?;
        for i in 0..n {
            let ka = self.ka[i][l];
            if a[i].abs() >= ka {
                return Err(StepError::BarrierReached {
                    joint: i,
                    x1: a[i],
                    ka,
                });
            }
            if c[i].abs() >= ka {
                return Err(StepError::ReferenceOutsideBarrier {
                    joint: i,
                    xd: c[i],
                    ka,
                });
            }
        }
        Ok(())
    }
}

/// The first step, τ2 and the network half of all four lanes in one
/// dispatched pass (AVX2 where the CPU has it; the same bits either way).
struct Step<'a, 'b> {
    n: usize,
    tau2: Tau2Form,
    scheme: AdaptScheme,
    layout: InputLayout,
    k1: &'a [Lanes],
    k2: &'a [Lanes],
    ka: &'a [Lanes],
    x1: &'a [Lanes],
    x2: &'a [Lanes],
    r: &'a LaneReference<'b>,
    d: &'a mut LaneDiagnostics,
    g: &'a mut [Lanes],
    net: Option<&'a mut LaneNet>,
    tau: &'a mut [Lanes],
    /// The active lanes.
    active: Mask,
}

/// What [`Step`] found per lane.
struct StepOut {
    /// Active, with every input finite and inside the barrier (the single
    /// run's fused check: `|x1| < k_a`, `|x_d| < k_a`, `x2`, `ẋ_d`, `ẍ_d` finite).
    ok_in: Mask,
    /// First-step signals `e, z, α, α̇` finite (always with no network).
    sig_ok: Mask,
    /// `τ` finite.
    tau_ok: Mask,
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
            let ka = o.load(ka[i]);
            let inside = o.and(o.abs_lt(o.load(x1[i]), ka), o.abs_lt(o.load(r.xd[i]), ka));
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
fn network_step<O: Ops>(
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
fn two_level_regressor<O: Ops>(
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
fn sq_dist<O: Ops>(o: O, t: &TwoLevel, inv: O::V, x: Lanes, i: usize) -> (O::V, O::V) {
    let x = o.load(x);
    let (c0, c1) = t.c[i];
    let (d0, d1) = (o.sub(x, o.splat(c0)), o.sub(x, o.splat(c1)));
    (o.mul(o.mul(d0, d0), inv), o.mul(o.mul(d1, d1), inv))
}

/// `v` where `m`, else 0.
#[inline(always)]
fn safe<O: Ops>(o: O, m: O::M, v: Lanes) -> O::V {
    o.select(m, o.load(v), o.splat(0.0))
}

/// [`LaneController::adapt`]'s update of (50) as one dispatched pass.
struct Adapt<'a> {
    nn: &'a mut LaneNet,
    scheme: AdaptScheme,
    dt: f64,
    z: &'a [Lanes],
    active: Mask,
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
fn blend(m: Mask, dst: &mut [Lanes], src: &[Lanes]) {
    for (d, s) in dst.iter_mut().zip(src) {
        *d = select(m, *s, *d);
    }
}

impl LaneController for IblfLanes {
    fn dof(&self) -> usize {
        self.n
    }

    fn name(&self) -> &'static str {
        if self.net.is_some() {
            "iblf"
        } else {
            "iblf-no-nn"
        }
    }

    /// # Panics
    /// If a slice's length is not n (a programmer error, as the single run's).
    fn compute(
        &mut self,
        active: Mask,
        x1: &[Lanes],
        x2: &[Lanes],
        r: &LaneReference<'_>,
        tau: &mut [Lanes],
        status: &mut [Result<(), StepError>; LANES],
    ) {
        let n = self.n;
        assert!(
            x1.len() == n
                && x2.len() == n
                && r.xd.len() == n
                && r.xd_dot.len() == n
                && r.xd_ddot.len() == n
                && tau.len() == n,
            "compute: every slice must have length n = {n}"
        );
        *status = [Ok(()); LANES];
        if let Some(nn) = &mut self.net {
            nn.pending = false;
        }
        let out = self.arch.dispatch(Step {
            n,
            tau2: self.tau2,
            scheme: self.scheme,
            layout: self.layout,
            k1: &self.k1,
            k2: &self.k2,
            ka: &self.ka,
            x1,
            x2,
            r,
            d: &mut self.next,
            g: &mut self.g,
            net: self.net.as_mut(),
            tau,
            active,
        });
        let StepOut {
            ok_in,
            sig_ok,
            tau_ok,
        } = out;
        // the typed errors of the lanes the fused check refused (the per-joint
        // checks fail where the fused one does)
        for l in 0..LANES {
            if active[l] && !ok_in[l] {
                status[l] = self.lane_input_error(l, x1, x2, r);
                debug_assert!(status[l].is_err());
            }
        }
        if let Some(nn) = &mut self.net {
            // the speculated update holds only if every lane's S′, z are this step's
            nn.pending = all(tau_ok) && self.scheme == AdaptScheme::ExactZoh && !nn.zoh_dt.is_nan();
        }
        // the errors of the lanes whose signals or torque are not finite,
        // from the step's own values (as the single run, before z is zeroed)
        for l in 0..LANES {
            if !ok_in[l] || tau_ok[l] {
                continue;
            }
            let nx = &self.next;
            let (a, rest) = self.buf.split_at_mut(n);
            let (b, rest) = rest.split_at_mut(n);
            let (c, rest) = rest.split_at_mut(n);
            let (e, _) = rest.split_at_mut(n);
            status[l] = if !sig_ok[l] {
                gather(&nx.e, l, a);
                gather(&nx.z, l, b);
                gather(&nx.alpha, l, c);
                gather(&nx.alpha_dot, l, e);
                check_signals_finite([
                    ("e", &a[..]),
                    ("z", &b[..]),
                    ("alpha", &c[..]),
                    ("alpha_dot", &e[..]),
                ])
            } else {
                gather(tau, l, a);
                check_tau(a)
            };
        }
        // the state: e, α, α̇, τ2, V1 of every checked lane; z, S′ zeroed
        // where a signal or τ is not finite (so adaptation only decays)
        let nx = &mut self.next;
        let zero = [0.0; LANES];
        for zi in &mut nx.z {
            *zi = select(tau_ok, *zi, zero);
        }
        if all(tau_ok) {
            core::mem::swap(&mut self.diag, &mut self.next);
            if let Some(nn) = &mut self.net {
                core::mem::swap(&mut nn.s, &mut nn.s_new);
            }
        } else {
            let d = &mut self.diag;
            blend(ok_in, &mut d.e, &nx.e);
            blend(ok_in, &mut d.z, &nx.z);
            blend(ok_in, &mut d.alpha, &nx.alpha);
            blend(ok_in, &mut d.alpha_dot, &nx.alpha_dot);
            blend(ok_in, &mut d.tau2, &nx.tau2);
            d.v1 = select(ok_in, nx.v1, d.v1);
            if let Some(nn) = &mut self.net {
                blend(sig_ok, &mut d.tau1, &nx.tau1);
                blend(sig_ok, &mut d.weight_norms, &nx.weight_norms);
                for (s, sn) in nn.s.iter_mut().zip(&nn.s_new) {
                    *s = select(tau_ok, *sn, select(ok_in, zero, *s));
                }
            }
        }
    }

    fn adapt(&mut self, active: Mask, dt: f64) {
        assert!(
            dt.is_finite() && dt >= 0.0,
            "adapt: dt must be finite and >= 0, got {dt}"
        );
        if let Some(nn) = &mut self.net {
            if nn.pending && dt == nn.zoh_dt && all(active) && self.scheme == AdaptScheme::ExactZoh
            {
                // the compute pass's update (see `Adapt`), without a dispatch
                nn.pending = false;
                core::mem::swap(&mut nn.w, &mut nn.next);
                return;
            }
            self.arch.dispatch(Adapt {
                nn,
                scheme: self.scheme,
                dt,
                z: &self.diag.z,
                active,
            });
        }
    }

    fn diagnostics(&self) -> &LaneDiagnostics {
        &self.diag
    }

    fn adaptive_len(&self) -> usize {
        self.net.as_ref().map_or(0, |nn| nn.w.len())
    }

    fn adaptive_state(&self, lane: usize, out: &mut [f64]) {
        match &self.net {
            Some(nn) => {
                assert_eq!(out.len(), nn.w.len(), "adaptive_state length");
                gather(&nn.w, lane, out);
            }
            None => assert!(out.is_empty(), "no network: no adaptive state"),
        }
    }
}

impl IblfLanes {
    /// Sets lane `lane`'s adaptive weights (column-major, as
    /// [`LaneController::adaptive_state`]), e.g. to start a run from trained
    /// weights.
    ///
    /// # Errors
    /// [`ConfigError::Length`] for a wrong length, [`ConfigError::NonFinite`]
    /// for a non-finite weight (naming its index).
    pub fn set_adaptive_state(&mut self, lane: usize, w: &[f64]) -> Result<(), ConfigError> {
        let Some(nn) = &mut self.net else {
            return crate::validation::check_len("adaptive state", 0, w.len());
        };
        crate::validation::check_len("adaptive state", nn.w.len(), w.len())?;
        for (i, &v) in w.iter().enumerate() {
            crate::validation::check_finite("initial weight", i, v)?;
        }
        for (o, &v) in nn.w.iter_mut().zip(w) {
            o[lane] = v;
        }
        // the caller changed Ŵ: the update the compute pass prepared is stale
        nn.pending = false;
        Ok(())
    }
}
