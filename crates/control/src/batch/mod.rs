//! Four independent runs' controllers stepped in lockstep, one run per lane
//! (issue 27's batched engine): the interface a batched simulator drives
//! ([`LaneController`]), its structure-of-arrays signals ([`Lanes`], joint
//! `i` of lane `l` at `x[i][l]`), and [`PerLane`], which runs any four
//! [`Controller`]s behind it one lane at a time (the reference every
//! lane-parallel law is tested against, and the fallback for the laws that
//! have no lane-parallel step).
//!
//! # Lanes and masks
//!
//! A group holds [`LANES`] runs that share a structure: the same law, the
//! same number of joints and network size; gains, barriers, references,
//! seeds and plants differ per lane. A run that has ended (a refused sample,
//! a diverged plant) or a padding lane of the last group is *inactive*:
//! every method takes the [`Mask`] of active lanes and leaves an inactive
//! lane's state untouched (its outputs are unspecified and must not be
//! read). Lanes never mix: each lane's results are those of the lane's own
//! [`Controller`] given the same inputs, bit for bit for [`PerLane`] and
//! within the tolerance a lane-parallel law documents.

use alloc::boxed::Box;
use alloc::vec;
use alloc::vec::Vec;

use crate::controller::{Controller, Reference};
use crate::error::StepError;

mod iblf;
mod lane_kernels;
mod lane_ops;
pub use iblf::{IblfLanes, LaneBuildError};

/// Runs per group (one AVX2 register of `f64`).
pub const LANES: usize = 4;

/// One value per lane.
pub type Lanes = [f64; LANES];

/// Which lanes are active (`true`: the lane's run is still going).
pub type Mask = [bool; LANES];

/// Lane `l` of the per-joint lane values `v` (`v[i][l]`: joint `i`) into
/// `out`, one run's values (the same length: `debug_assert`ed).
#[inline]
pub fn gather(v: &[Lanes], l: usize, out: &mut [f64]) {
    debug_assert_eq!(v.len(), out.len(), "gather: lengths differ");
    for (o, x) in out.iter_mut().zip(v) {
        *o = x[l];
    }
}

/// The reference of a group at one sample, per joint and lane (length n
/// each): `x_d` (rad), `ẋ_d` (rad/s), `ẍ_d` (rad/s²), already in the
/// controller's coordinates (a centred barrier's `x_d − c`).
#[derive(Debug, Clone, Copy)]
pub struct LaneReference<'a> {
    /// `x_d`, rad.
    pub xd: &'a [Lanes],
    /// `ẋ_d`, rad/s.
    pub xd_dot: &'a [Lanes],
    /// `ẍ_d`, rad/s².
    pub xd_ddot: &'a [Lanes],
}

/// The quantities of the last [`LaneController::compute`] per joint and
/// lane (length n each), as [`Diagnostics`](crate::Diagnostics) per lane;
/// valid only for the lanes that were active and returned `Ok`.
#[derive(Debug, Clone, PartialEq)]
pub struct LaneDiagnostics {
    /// `e = x1 − x_d`, rad.
    pub e: Vec<Lanes>,
    /// `z = x2 − α`, rad/s.
    pub z: Vec<Lanes>,
    /// Virtual control `α`, rad/s.
    pub alpha: Vec<Lanes>,
    /// `α̇`, rad/s².
    pub alpha_dot: Vec<Lanes>,
    /// Network term `τ1`, N·m (zeros without a network).
    pub tau1: Vec<Lanes>,
    /// Feedback term `τ2`, N·m.
    pub tau2: Vec<Lanes>,
    /// `‖Ŵ_γ‖` per output γ at the time of compute; zeros without a network.
    pub weight_norms: Vec<Lanes>,
    /// First-step Lyapunov function `V1` per lane.
    pub v1: Lanes,
}

impl LaneDiagnostics {
    /// All-zero diagnostics for `n` joints.
    pub fn zeros(n: usize) -> Self {
        let z = vec![[0.0; LANES]; n];
        Self {
            e: z.clone(),
            z: z.clone(),
            alpha: z.clone(),
            alpha_dot: z.clone(),
            tau1: z.clone(),
            tau2: z.clone(),
            weight_norms: z,
            v1: [0.0; LANES],
        }
    }

    /// Copies lane `lane` of every field from one run's diagnostics `d`.
    ///
    /// # Panics
    /// If `lane ≥ LANES` or `d` has another number of joints.
    pub fn set_lane(&mut self, lane: usize, d: &crate::Diagnostics) {
        let put = |dst: &mut [Lanes], src: &[f64]| {
            for (x, s) in dst.iter_mut().zip(src) {
                x[lane] = *s;
            }
        };
        put(&mut self.e, &d.e);
        put(&mut self.z, &d.z);
        put(&mut self.alpha, &d.alpha);
        put(&mut self.alpha_dot, &d.alpha_dot);
        put(&mut self.tau1, &d.tau1);
        put(&mut self.tau2, &d.tau2);
        put(&mut self.weight_norms, &d.weight_norms);
        self.v1[lane] = d.v1;
    }
}

/// [`Controller`] for a group of [`LANES`] runs in lockstep. Signals are
/// per joint, per lane (length n). Every method allocates nothing.
pub trait LaneController {
    /// Number of joints n (every lane).
    fn dof(&self) -> usize;

    /// Short identifier, as [`Controller::name`].
    fn name(&self) -> &'static str;

    /// [`Controller::compute`] for every active lane: the torque `tau`
    /// (N·m) from `x1` (rad), `x2` (rad/s) and the reference. `status[l]`
    /// receives lane `l`'s result (`Ok(())` for an inactive lane, whose
    /// state is untouched and whose `tau` is unspecified).
    fn compute(
        &mut self,
        active: Mask,
        x1: &[Lanes],
        x2: &[Lanes],
        r: &LaneReference<'_>,
        tau: &mut [Lanes],
        status: &mut [Result<(), StepError>; LANES],
    );

    /// [`Controller::observe_applied`] per active lane: the torque (N·m)
    /// the actuator delivered for the last compute. Default: ignored.
    fn observe_applied(&mut self, active: Mask, applied: &[Lanes]) {
        let _ = (active, applied);
    }

    /// [`Controller::adapt`] over `dt ≥ 0` s for every active lane.
    fn adapt(&mut self, active: Mask, dt: f64);

    /// [`Controller::set_time`]: the time (s) of the next compute, the same
    /// for every lane. Default: ignored.
    fn set_time(&mut self, t: f64) {
        let _ = t;
    }

    /// The quantities of the last compute.
    fn diagnostics(&self) -> &LaneDiagnostics;

    /// Adaptive weights per lane ([`Controller::adaptive_len`]).
    fn adaptive_len(&self) -> usize;

    /// Re-initialises lane `lane` in place as the controller of a fresh run
    /// with noise seed `seed` (the scenario's seed: initial weights, zero
    /// held regressor, filters and integrators, measurement-noise streams
    /// restarted), allocating nothing, so that the lane's next steps equal
    /// those of a newly built controller bit for bit; returns `false` (and
    /// leaves the lane unchanged) when the controller cannot, the default.
    /// The lanes of a controller reset this way run at different times (a
    /// vector environment's episodes restart independently), so only a
    /// controller whose step does not depend on
    /// [`set_time`](Self::set_time) may return `true`.
    fn reset_lane(&mut self, lane: usize, seed: u64) -> bool {
        let _ = (lane, seed);
        false
    }

    /// Copies lane `lane`'s column-major `Ŵ` ([`Controller::adaptive_state`])
    /// into `out` (length [`adaptive_len`](Self::adaptive_len)).
    fn adaptive_state(&self, lane: usize, out: &mut [f64]);
}

/// Any four [`Controller`]s behind [`LaneController`], each stepped on its
/// own lane's inputs: every lane's results are its controller's bit for bit.
/// Builds its gather/scatter buffers once.
pub struct PerLane<C: ?Sized> {
    ctrls: [Box<C>; LANES],
    n: usize,
    /// One lane's `x1, x2, x_d, ẋ_d, ẍ_d, τ` (n each), gathered.
    buf: Vec<f64>,
    diag: LaneDiagnostics,
}

impl<C: ?Sized> core::fmt::Debug for PerLane<C> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("PerLane").field("n", &self.n).finish()
    }
}

impl<C: Controller + ?Sized> PerLane<C> {
    /// The four controllers, lane `l` stepped by `ctrls[l]` (e.g. four
    /// `Box<dyn Controller + Send>` built from one spec each).
    ///
    /// # Panics
    /// If the controllers' [`dof`](Controller::dof) differ (a programmer
    /// error: a group shares its structure).
    pub fn new(ctrls: [Box<C>; LANES]) -> Self {
        let n = ctrls[0].dof();
        assert!(
            ctrls.iter().all(|c| c.dof() == n),
            "a lane group's controllers must have the same number of joints"
        );
        Self {
            ctrls,
            n,
            buf: vec![0.0; 6 * n],
            diag: LaneDiagnostics::zeros(n),
        }
    }

    /// Lane `lane`'s controller.
    pub fn lane(&self, lane: usize) -> &C {
        &self.ctrls[lane]
    }

    /// The four controllers.
    pub fn into_inner(self) -> [Box<C>; LANES] {
        self.ctrls
    }
}

impl<C: Controller + ?Sized> LaneController for PerLane<C> {
    fn dof(&self) -> usize {
        self.n
    }

    fn name(&self) -> &'static str {
        self.ctrls[0].name()
    }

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
        for l in 0..LANES {
            status[l] = Ok(());
            if !active[l] {
                continue;
            }
            let (a, rest) = self.buf.split_at_mut(n);
            let (b, rest) = rest.split_at_mut(n);
            let (c, rest) = rest.split_at_mut(n);
            let (d, rest) = rest.split_at_mut(n);
            let (e, t) = rest.split_at_mut(n);
            for i in 0..n {
                a[i] = x1[i][l];
                b[i] = x2[i][l];
                c[i] = r.xd[i][l];
                d[i] = r.xd_dot[i][l];
                e[i] = r.xd_ddot[i][l];
            }
            let rf = Reference {
                xd: c,
                xd_dot: d,
                xd_ddot: e,
            };
            status[l] = self.ctrls[l].compute(a, b, &rf, t);
            for i in 0..n {
                tau[i][l] = t[i];
            }
            if status[l].is_ok() {
                self.diag.set_lane(l, self.ctrls[l].diagnostics());
            }
        }
    }

    fn observe_applied(&mut self, active: Mask, applied: &[Lanes]) {
        let n = self.n;
        for l in 0..LANES {
            if active[l] {
                let a = &mut self.buf[..n];
                for i in 0..n {
                    a[i] = applied[i][l];
                }
                self.ctrls[l].observe_applied(a);
            }
        }
    }

    fn adapt(&mut self, active: Mask, dt: f64) {
        for (c, on) in self.ctrls.iter_mut().zip(active) {
            if on {
                c.adapt(dt);
            }
        }
    }

    fn set_time(&mut self, t: f64) {
        for c in &mut self.ctrls {
            c.set_time(t);
        }
    }

    fn diagnostics(&self) -> &LaneDiagnostics {
        &self.diag
    }

    fn adaptive_len(&self) -> usize {
        self.ctrls[0].adaptive_len()
    }

    fn adaptive_state(&self, lane: usize, out: &mut [f64]) {
        out.copy_from_slice(self.ctrls[lane].adaptive_state());
    }
}
