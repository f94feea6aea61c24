//! [`NbController`], the object behind the C handle, in safe Rust: built
//! from a scenario through sim's validation into control's one
//! [`ControllerSpec`] and its `build`; the step with the barrier centre's
//! change of coordinates in preallocated buffers; the held-sample rule of
//! `adapt`. The `extern "C"` layer ([`crate::ffi`]) only turns pointers
//! into slices and calls these.

use std::ffi::CString;
use std::path::Path;

use control::spec::{BoxedController, ControllerSpec};
use control::{Reference, StepError};
use sim::Scenario;

use crate::status::{NbStatus, fail};

/// A controller built from a scenario, with everything its step needs
/// preallocated. Opaque to C (`NbController*`); not safe for concurrent
/// calls from several threads, but may be moved between threads.
pub struct NbController {
    /// The validated description (kept for `reset`, which rebuilds from it).
    spec: ControllerSpec,
    ctrl: BoxedController,
    n: usize,
    /// Barrier `k_a` per joint (rad).
    ka: Vec<f64>,
    /// Barrier centre `c` per joint (rad): the controller sees `q − c`, `q_d − c`.
    centre: Vec<f64>,
    /// Scenario controller period `T_c` (s).
    period: f64,
    x1c: Vec<f64>,
    xdc: Vec<f64>,
    tau: Vec<f64>,
    law: CString,
    joint_names: Vec<CString>,
    extra_names: Vec<CString>,
    /// A successful step since create / reset and no refused step after it.
    has_sample: bool,
    /// A panic was caught inside a call on this controller.
    pub(crate) poisoned: bool,
}

impl std::fmt::Debug for NbController {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NbController")
            .field("law", &self.law)
            .field("n", &self.n)
            .field("has_sample", &self.has_sample)
            .field("poisoned", &self.poisoned)
            .finish_non_exhaustive()
    }
}

/// A C string of `s` (a NUL inside becomes U+FFFD: names come from the URDF).
fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{fffd}")).unwrap_or_default()
}

impl NbController {
    /// Builds the controller of a validated scenario (allocates everything).
    ///
    /// # Errors
    /// [`NbStatus::Config`] if the scenario's controller does not build or
    /// its size disagrees with the scenario's robot.
    pub fn from_scenario(s: &Scenario) -> Result<Self, NbStatus> {
        let spec = s.controller_spec().clone();
        let ctrl = build(&spec)?;
        let n = s.dof();
        if ctrl.dof() != n || s.ka().len() != n || s.barrier_centre().len() != n {
            return Err(fail(
                NbStatus::Config,
                format_args!(
                    "the controller has {} joints, the scenario's robot {n}",
                    ctrl.dof()
                ),
            ));
        }
        let extra_names = ctrl
            .diagnostics()
            .extra_names
            .iter()
            .map(|x| c_string(x))
            .collect();
        Ok(Self {
            law: c_string(spec.law.kind()),
            spec,
            n,
            ka: s.ka().to_vec(),
            centre: s.barrier_centre().to_vec(),
            period: s.controller_period(),
            x1c: vec![0.0; n],
            xdc: vec![0.0; n],
            tau: vec![0.0; n],
            joint_names: s.joint_names().iter().map(|j| c_string(j)).collect(),
            extra_names,
            ctrl,
            has_sample: false,
            poisoned: false,
        })
    }

    /// Parses and validates scenario text (`base_dir` resolves the URDF).
    ///
    /// # Errors
    /// [`NbStatus::Scenario`] with sim's message, or as [`Self::from_scenario`].
    pub fn from_toml(text: &str, base_dir: &Path) -> Result<Self, NbStatus> {
        let s = Scenario::from_toml_str(text, base_dir, "<scenario text>", None)
            .map_err(|e| fail(NbStatus::Scenario, format_args!("{e}")))?;
        Self::from_scenario(&s)
    }

    /// Reads, parses and validates a scenario file.
    ///
    /// # Errors
    /// As [`Self::from_toml`].
    pub fn from_path(path: &Path) -> Result<Self, NbStatus> {
        let s =
            Scenario::from_file(path).map_err(|e| fail(NbStatus::Scenario, format_args!("{e}")))?;
        Self::from_scenario(&s)
    }

    /// Number of joints `n`.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// Regressor length of the network (0 without one).
    pub fn num_nodes(&self) -> usize {
        self.spec.size().nodes
    }

    /// The scenario's controller period (s).
    pub fn period(&self) -> f64 {
        self.period
    }

    /// `k_a` per joint (rad).
    pub fn ka(&self) -> &[f64] {
        &self.ka
    }

    /// Barrier centre per joint (rad).
    pub fn centre(&self) -> &[f64] {
        &self.centre
    }

    /// The law's registry name (`"iblf"`, …), NUL-terminated.
    pub fn law(&self) -> &std::ffi::CStr {
        &self.law
    }

    /// Joint `i`'s name in the scenario's model, if `i < n`.
    pub fn joint_name(&self, i: usize) -> Option<&std::ffi::CStr> {
        self.joint_names.get(i).map(CString::as_c_str)
    }

    /// Name of the law's own diagnostic quantity `k`, if any.
    pub fn extra_name(&self, k: usize) -> Option<&std::ffi::CStr> {
        self.extra_names.get(k).map(CString::as_c_str)
    }

    /// True when `adapt` has a held sample.
    pub fn has_sample(&self) -> bool {
        self.has_sample
    }

    /// The built controller (diagnostics, adaptive state).
    pub fn controller(&self) -> &BoxedController {
        &self.ctrl
    }

    /// Rebuilds the controller from the scenario's description: weights back
    /// to `Ŵ(0)`, no held sample, zero diagnostics, not poisoned. Allocates.
    ///
    /// # Errors
    /// [`NbStatus::Config`] (cannot happen for a description that built once);
    /// the old controller is kept then.
    pub fn reset(&mut self) -> Result<(), NbStatus> {
        self.ctrl = build(&self.spec)?;
        self.has_sample = false;
        self.poisoned = false;
        Ok(())
    }

    /// One control step (allocation-free): `τ` (N·m) from `q` (rad), `q̇`
    /// (rad/s) and the reference `q_d` (rad), `q̇_d` (rad/s), `q̈_d`
    /// (rad/s²), all of length `n`. `tau` is written only on success.
    ///
    /// # Errors
    /// [`NbStatus::Length`], [`NbStatus::NonFinite`], [`NbStatus::Barrier`],
    /// [`NbStatus::ReferenceOutsideBarrier`], with the message recorded.
    pub fn step(
        &mut self,
        q: &[f64],
        dq: &[f64],
        qd: &[f64],
        dqd: &[f64],
        ddqd: &[f64],
        tau: &mut [f64],
    ) -> Result<(), NbStatus> {
        let n = self.n;
        for (what, len) in [
            ("q", q.len()),
            ("dq", dq.len()),
            ("qd", qd.len()),
            ("dqd", dqd.len()),
            ("ddqd", ddqd.len()),
            ("tau_out", tau.len()),
        ] {
            if len != n {
                return Err(fail(
                    NbStatus::Length,
                    format_args!("{what}: expected {n} joints, got {len}"),
                ));
            }
        }
        // The centred barrier's change of coordinates, as sim's loop does
        // it: the controller sees q − c and q_d − c (exact for c = 0).
        for i in 0..n {
            self.x1c[i] = q[i] - self.centre[i];
            self.xdc[i] = qd[i] - self.centre[i];
        }
        let r = Reference {
            xd: &self.xdc,
            xd_dot: dqd,
            xd_ddot: ddqd,
        };
        match self.ctrl.compute(&self.x1c, dq, &r, &mut self.tau) {
            Ok(()) => {
                tau.copy_from_slice(&self.tau);
                self.has_sample = true;
                Ok(())
            }
            Err(e) => {
                self.has_sample = false;
                let status = match e {
                    StepError::BarrierReached { .. } => NbStatus::Barrier,
                    StepError::NonFinite { .. } => NbStatus::NonFinite,
                    StepError::ReferenceOutsideBarrier { .. } => NbStatus::ReferenceOutsideBarrier,
                };
                Err(fail(status, format_args!("{e}")))
            }
        }
    }

    /// Advances the adaptive state over `dt` seconds with the held sample
    /// (allocation-free).
    ///
    /// # Errors
    /// [`NbStatus::InvalidArgument`] for `dt` < 0 or not finite,
    /// [`NbStatus::NoSample`] without a held sample.
    pub fn adapt(&mut self, dt: f64) -> Result<(), NbStatus> {
        if !(dt.is_finite() && dt >= 0.0) {
            return Err(fail(
                NbStatus::InvalidArgument,
                format_args!("dt must be finite and >= 0 s, got {dt}"),
            ));
        }
        if !self.has_sample {
            return Err(fail(
                NbStatus::NoSample,
                format_args!(
                    "adapt needs a successful step since create, reset or the last refused step"
                ),
            ));
        }
        self.ctrl.adapt(dt);
        Ok(())
    }

    /// Length of the adaptive state.
    pub fn weights_len(&self) -> usize {
        self.ctrl.adaptive_len()
    }

    /// Copies the adaptive state into `out`.
    ///
    /// # Errors
    /// [`NbStatus::Length`] if `out` is not [`Self::weights_len`] long.
    pub fn get_weights(&self, out: &mut [f64]) -> Result<(), NbStatus> {
        let w = self.ctrl.adaptive_state();
        if out.len() != w.len() {
            return Err(fail(
                NbStatus::Length,
                format_args!("weights: expected length {}, got {}", w.len(), out.len()),
            ));
        }
        out.copy_from_slice(w);
        Ok(())
    }

    /// Overwrites the adaptive state with `w` (all finite); on error nothing changes.
    ///
    /// # Errors
    /// [`NbStatus::Length`], or [`NbStatus::NonFinite`] naming the index.
    pub fn set_weights(&mut self, w: &[f64]) -> Result<(), NbStatus> {
        let len = self.ctrl.adaptive_len();
        if w.len() != len {
            return Err(fail(
                NbStatus::Length,
                format_args!("weights: expected length {len}, got {}", w.len()),
            ));
        }
        if let Some(i) = w.iter().position(|x| !x.is_finite()) {
            return Err(fail(
                NbStatus::NonFinite,
                format_args!("weights: entry {i} is not finite: {}", w[i]),
            ));
        }
        self.ctrl.adaptive_state_mut().copy_from_slice(w);
        Ok(())
    }
}

/// `spec.build()` with its error recorded.
fn build(spec: &ControllerSpec) -> Result<BoxedController, NbStatus> {
    spec.build()
        .map_err(|e| fail(NbStatus::Config, format_args!("controller: {e}")))
}
