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
//! The log-BLF baseline ([`LogBlfController`](crate::LogBlfController),
//! He, Chen & Yin 2016) is covered the same way: `law::plain_first_step`
//! with its barrier terms per lane (`ln_1p` lane by lane), the same network half.
//!
//! The step is one `pulp` dispatch (AVX2 where the CPU has it, chosen at
//! construction; [`IblfLanes::use_portable_kernels`] forces the portable
//! arrays, the same bits): the kernels are in `lane_kernels.rs`, the
//! four-lane arithmetic in `lane_ops.rs`. The single run is itself four
//! lanes wide across joints and network rows, so a group step costs about
//! 0.43 (n = 2) to 0.58 (n = 7) of four single-run steps (benches/batch.rs),
//! not one quarter.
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

use super::gather;
use super::lane_kernels::{Adapt, LaneNet, Step, StepOut, TwoLevel, blend};
use super::lane_ops::{all, select};
use super::{LANES, LaneController, LaneDiagnostics, LaneReference, Lanes, Mask};
use crate::controller::{InputLayout, Reference};
use crate::error::{ConfigError, StepError};
use crate::network_part::AdaptScheme;
use crate::spec::{ControllerSpec, LawSpec, Network};
use crate::tau2::Tau2Form;
use crate::validation::{check_signals_finite, check_step_finite, check_tau};

/// Why [`IblfLanes::new`] cannot step the four specs as one group; the
/// batched simulator then falls back to [`PerLane`](super::PerLane).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LaneBuildError {
    /// Lane `lane`'s law is neither the iBLF (48) nor the log-BLF baseline
    /// (e.g. `"backstepping"` or a custom law).
    #[error(
        "lane {lane}: law {kind:?} is not one this lane-parallel controller covers (iblf, log_blf)"
    )]
    UnsupportedLaw {
        /// Lane index (0..4).
        lane: usize,
        /// The law's registry name.
        kind: String,
    },
    /// Lane `lane` does not share the group's structure in `what`
    /// (`"number of joints"`, `"law"`, `"tau2 form"`, `"input layout"`,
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

/// The paper's iBLF + network controller for four runs in lockstep
/// (see the module docs): per-lane gains `k1` (1/s), `k2` (N·m·s/rad),
/// barrier `k_a` (rad), `Q_γ`, `θ_γ` and initial weights of (50), input
/// scale; shared structure: `n`, the τ2 form (15), the input layout
/// (Fig. 2 / eq. 24), the network (kind, grid, width, normalisation) and
/// the adaptation scheme. The same type runs the log-BLF baseline
/// ([`LogBlfController`](crate::LogBlfController): per-lane error barrier
/// `k_b`, rad) when the specs say [`LawSpec::LogBlf`]. Lane `l`'s results are those of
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
    /// The log-BLF baseline's error barrier `k_b` (rad; `None`: the iBLF).
    kb: Option<Vec<Lanes>>,
    net: Option<LaneNet>,
    /// Each lane's initial weight `Ŵ(0)` (every entry), for
    /// [`LaneController::reset_lane`].
    w0: Lanes,
    diag: LaneDiagnostics,
    /// The diagnostics of the step being computed (swapped or blended into `diag`).
    next: LaneDiagnostics,
    /// Barrier gains `g_i` of the step (scratch for τ2).
    g: Vec<Lanes>,
    /// One lane's `x1, x2, x_d, ẋ_d, ẍ_d, ·` (n each) for the error paths.
    buf: Vec<f64>,
    arch: pulp::Arch,
}

impl IblfLanes {
    /// The group of the four specs, lane `l` from `specs[l]`.
    ///
    /// # Errors
    /// [`LaneBuildError::UnsupportedLaw`] if a law is neither
    /// [`LawSpec::Iblf`] nor [`LawSpec::LogBlf`]; [`LaneBuildError::Config`]
    /// if a spec fails [`ControllerSpec::check`]; [`LaneBuildError::Mismatch`]
    /// if a lane's number of joints, law, τ2 form, input layout, adaptation
    /// scheme or network structure differs from lane 0's.
    pub fn new(specs: [&ControllerSpec; LANES]) -> Result<Self, LaneBuildError> {
        let s0 = specs[0];
        // the iBLF with its τ2 form, or the log-BLF baseline (None)
        let law = |s: &ControllerSpec| match s.law {
            LawSpec::Iblf { tau2 } => Some(Some(tau2)),
            LawSpec::LogBlf { .. } => Some(None),
            _ => None,
        };
        let mut tau2 = None;
        for (lane, s) in specs.iter().enumerate() {
            let Some(t) = law(s) else {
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
            if t.is_some() != tau2.is_some() {
                return mismatch("law");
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
        let w0: Lanes = core::array::from_fn(|l| {
            specs[l]
                .network
                .as_ref()
                .map_or(0.0, |ns| ns.initial_weight)
        });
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
            tau2: tau2.unwrap_or(Tau2Form::paper()),
            layout: s0.layout,
            scheme: s0.adapt_scheme,
            kb: tau2.is_none().then(|| {
                per_lane(
                    &|s, i| match &s.law {
                        LawSpec::LogBlf { kb } => kb[i],
                        _ => unreachable!("every lane is the log-BLF (checked above)"),
                    },
                    n,
                )
            }),
            k1: per_lane(&|s, i| s.k1[i], n),
            k2: per_lane(&|s, i| s.k2[i], n),
            ka: per_lane(&|s, i| s.ka[i], n),
            net,
            w0,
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

    /// The τ2 form (15) of every lane (the iBLF; [`Tau2Form::paper`],
    /// unused, for the log-BLF).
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
        if let Some(kb) = &self.kb {
            // crate::log_blf's barrier on the error, ka = x_d ± k_b on the side crossed
            for i in 0..n {
                let (e, kb) = (a[i] - c[i], kb[i][l]);
                if e.abs() >= kb {
                    return Err(StepError::BarrierReached {
                        joint: i,
                        x1: a[i],
                        ka: c[i] + kb.copysign(e),
                    });
                }
            }
            return Ok(());
        }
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

impl LaneController for IblfLanes {
    fn dof(&self) -> usize {
        self.n
    }

    fn name(&self) -> &'static str {
        match (self.kb.is_some(), self.net.is_some()) {
            (false, true) => "iblf",
            (false, false) => "iblf-no-nn",
            (true, true) => "log-blf",
            (true, false) => "log-blf-no-nn",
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
            kb: self.kb.as_deref(),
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

    /// The lane as [`IblfLanes::new`] built it: `Ŵ = Ŵ(0)`, the held `S′`,
    /// the diagnostics and the lane's scratch zero, no speculated update
    /// pending (the law has no noise stream and ignores the time).
    fn reset_lane(&mut self, lane: usize, _seed: u64) -> bool {
        let zero = |v: &mut [Lanes]| v.iter_mut().for_each(|x| x[lane] = 0.0);
        for d in [&mut self.diag, &mut self.next] {
            for f in [
                &mut d.e,
                &mut d.z,
                &mut d.alpha,
                &mut d.alpha_dot,
                &mut d.tau1,
                &mut d.tau2,
                &mut d.weight_norms,
            ] {
                zero(f);
            }
            d.v1[lane] = 0.0;
        }
        zero(&mut self.g);
        if let Some(nn) = &mut self.net {
            nn.w.iter_mut().for_each(|w| w[lane] = self.w0[lane]);
            for f in [
                &mut nn.s,
                &mut nn.s_new,
                &mut nn.zin,
                &mut nn.exps,
                &mut nn.sums,
                &mut nn.suffix,
                &mut nn.next,
            ] {
                zero(f);
            }
            nn.pending = false;
        }
        true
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
