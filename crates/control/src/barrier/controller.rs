//! [`BarrierController`]: the backstepping law of the paper (first step,
//! `τ = τ1 + τ2`, adaptive law (50)) with any [`BarrierForm`] under moving
//! bounds, and [`BarrierLaw`], its description for a
//! [`ControllerSpec`](crate::ControllerSpec).
//!
//! With the iBLF form and the paper's constant symmetric barrier (position
//! bounds `(−k_a, k_a)` on every joint), [`BarrierLaw`] builds today's
//! [`IblfController`](crate::IblfController) itself: the same code path,
//! hence the same torque bits (tested).

use alloc::{boxed::Box, vec, vec::Vec};

use super::BarrierError;
use super::forms::{FormKind, JointInput};
use super::profile::{Barrier, BoundSample};
use crate::controller::{InputLayout, Reference};
use crate::error::{ConfigError, StepError};
use crate::law::{Core, Law};
use crate::network_part::NetworkPart;
use crate::spec::{BoxedController, ControllerSpec, CustomLaw, IblfLaw, MakeLaw};
use crate::tau2::{Tau2Form, tau2};
use crate::validation::{check_k1_k2, check_step_finite};
use nn::RbfNetwork;

/// Settings of a [`BarrierController`]: gains per joint, the bounds, the
/// form, whether the bounds are on the error, and the `τ2` form.
#[derive(Debug, Clone, PartialEq)]
pub struct BarrierParams {
    /// `k_1i > 0` (1/s).
    pub k1: Vec<f64>,
    /// `k_2i > 1` (condition 57).
    pub k2: Vec<f64>,
    /// The bounds (one profile per joint).
    pub barrier: Barrier,
    /// The form.
    pub form: FormKind,
    /// True: the profiles bound the error `e = x1 − x_d` (lower `< 0 <`
    /// upper, e.g. a prescribed-performance funnel `±ρ(t)`); false: they
    /// bound the position `x1`.
    pub on_error: bool,
    /// `τ2` (15): [`Tau2Form::MoorePenrose`] with `Σ c_i z_i` or per joint
    /// `−c_i − k2_i z_i` ([`Tau2Form::Smooth`]).
    pub tau2: Tau2Form,
    /// Weight `γ > 0` of the barrier in `V2 = γ V1 + ½ zᵀMz` (default 1,
    /// the paper's): the coupling in `τ2` is `γ c_i` and `V̇2` keeps its
    /// sign structure for any `γ`. A small `γ` softens the stiffness
    /// `γ ∂c/∂e` of a narrow barrier (a funnel of 1e−3 rad has
    /// `∂c/∂e ≈ 1/ρ²`), which a sampled loop needs below `≈ (2/T)² M`.
    pub weight: f64,
}

/// The law of [`BarrierParams`] (module docs), optionally with a network.
#[derive(Debug, Clone)]
pub struct BarrierController<N: RbfNetwork> {
    params: BarrierParams,
    /// Time (s) of the next compute ([`crate::Controller::set_time`]).
    t: f64,
    /// Per joint input of the last step (bounds in both coordinates).
    inputs: Vec<JointInput>,
    coupling: Vec<f64>,
    ones: Vec<f64>,
    /// The last barrier failure at run time (crossing, non-finite value, a
    /// user function's error), with joint and time.
    last_error: Option<BarrierError>,
    core: Core<N>,
}

impl<N: RbfNetwork> BarrierController<N> {
    /// Builds the controller; `n = params.k1.len()`.
    ///
    /// # Errors
    /// [`ConfigError`] for `k1 ≤ 0`, `k2 ≤ 1`, non-finite gains, a profile
    /// count other than `n`, a bad `z_threshold` or network part.
    pub fn new(
        params: BarrierParams,
        network: Option<NetworkPart<N>>,
        layout: InputLayout,
    ) -> Result<Self, ConfigError> {
        let n = params.k1.len();
        check_k1_k2(&params.k1, &params.k2, n)?;
        crate::validation::check_len("barrier profiles", n, params.barrier.dof())?;
        crate::iblf_controller::check_tau2_form(params.tau2)?;
        crate::validation::check_positive("barrier weight", 0, params.weight)?;
        let core = Core::new(n, network, layout)?;
        let zero = BoundSample::default();
        let input = JointInput {
            x1: 0.0,
            x2: 0.0,
            xd: 0.0,
            xd_dot: 0.0,
            xd_ddot: 0.0,
            k1: 0.0,
            pos: zero,
            err: zero,
        };
        Ok(Self {
            params,
            t: 0.0,
            inputs: vec![input; n],
            coupling: vec![0.0; n],
            ones: vec![1.0; n],
            last_error: None,
            core,
        })
    }

    /// The settings.
    pub fn params(&self) -> &BarrierParams {
        &self.params
    }

    /// The time (s) the next compute evaluates the bounds at.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The bounds of the last compute (in the coordinates of
    /// [`BarrierParams::on_error`]).
    pub fn bounds(&self) -> &[BoundSample] {
        self.params.barrier.samples()
    }

    /// The barrier failure (with joint and time) behind the last
    /// [`StepError::BarrierReached`] / [`StepError::NonFinite`] that came
    /// from the bounds themselves, if any.
    pub fn barrier_error(&self) -> Option<&BarrierError> {
        self.last_error.as_ref()
    }

    /// Evaluates the bounds at the current time and fills the per-joint
    /// inputs; a barrier failure is kept in `last_error` and mapped to a
    /// [`StepError`] (non-finite → `NonFinite { what: "barrier" }`, a failing
    /// user function → `NonFinite { what: "barrier function" }`, crossing →
    /// `BarrierReached` at the joint with `ka = k_l`).
    fn prepare(&mut self, x1: &[f64], x2: &[f64], r: &Reference<'_>) -> Result<(), StepError> {
        let p = &mut self.params;
        let samples = match p.barrier.eval(self.t) {
            Ok(s) => s,
            Err(err) => {
                let step = match &err {
                    BarrierError::NonFinite { joint, .. } => StepError::NonFinite {
                        what: "barrier",
                        joint: *joint,
                    },
                    BarrierError::Crossed { joint, lower, .. } => StepError::BarrierReached {
                        joint: *joint,
                        x1: x1[*joint],
                        ka: *lower,
                    },
                    BarrierError::Profile { joint, .. } => StepError::NonFinite {
                        what: "barrier function",
                        joint: *joint,
                    },
                    _ => StepError::NonFinite {
                        what: "barrier",
                        joint: 0,
                    },
                };
                self.last_error = Some(err);
                return Err(step);
            }
        };
        for (i, s) in samples.iter().enumerate() {
            let shift = |(v, d, dd): (f64, f64, f64), sign: f64| {
                (
                    v + sign * r.xd[i],
                    d + sign * r.xd_dot[i],
                    dd + sign * r.xd_ddot[i],
                )
            };
            let (pos, err) = if p.on_error {
                let pos = BoundSample {
                    lower: shift(s.lower, 1.0),
                    upper: shift(s.upper, 1.0),
                };
                (pos, *s)
            } else {
                let err = BoundSample {
                    lower: shift(s.lower, -1.0),
                    upper: shift(s.upper, -1.0),
                };
                (*s, err)
            };
            self.inputs[i] = JointInput {
                x1: x1[i],
                x2: x2[i],
                xd: r.xd[i],
                xd_dot: r.xd_dot[i],
                xd_ddot: r.xd_ddot[i],
                k1: p.k1[i],
                pos,
                err,
            };
        }
        Ok(())
    }

    /// The first joint outside its bounds, as a [`StepError`].
    fn outside(&self) -> Result<(), StepError> {
        let form = self.params.form.form();
        for (i, j) in self.inputs.iter().enumerate() {
            if form.inside(j) {
                continue;
            }
            let (l, u) = (j.pos.lower.0, j.pos.upper.0);
            if self.params.form == FormKind::Iblf && !(l < j.xd && j.xd < u) {
                let ka = if j.xd >= u { u } else { l };
                return Err(StepError::ReferenceOutsideBarrier {
                    joint: i,
                    xd: j.xd,
                    ka,
                });
            }
            let ka = if (j.x1 - u).abs() < (j.x1 - l).abs() {
                u
            } else {
                l
            };
            return Err(StepError::BarrierReached {
                joint: i,
                x1: j.x1,
                ka,
            });
        }
        Ok(())
    }

    fn compute_first_step(&mut self) {
        let form = self.params.form.form();
        let d = &mut self.core.diag;
        let mut v1 = 0.0;
        for (i, j) in self.inputs.iter().enumerate() {
            let o = form.joint(j);
            v1 += o.v1;
            d.e[i] = j.x1 - j.xd;
            d.alpha[i] = o.alpha;
            d.alpha_dot[i] = o.alpha_dot;
            d.z[i] = j.x2 - o.alpha;
            self.coupling[i] = self.params.weight * o.coupling;
        }
        d.v1 = self.params.weight * v1;
        tau2(
            self.params.tau2,
            &self.coupling,
            &self.ones,
            &d.z,
            &self.params.k2,
            &mut d.tau2,
        );
    }
}

impl<N: RbfNetwork> Law for BarrierController<N> {
    type Net = N;
    const NAME: &'static str = "barrier";
    const NAME_NO_NN: &'static str = "barrier-no-nn";

    fn core(&self) -> &Core<N> {
        &self.core
    }

    fn core_mut(&mut self) -> &mut Core<N> {
        &mut self.core
    }

    fn set_time(&mut self, t: f64) {
        self.t = t;
    }

    /// Evaluates the bounds at the current time (keeping the last good
    /// samples if that fails) and runs the form on every joint.
    fn first_step(&mut self, x1: &[f64], x2: &[f64], r: &Reference<'_>) {
        let _ = self.prepare(x1, x2, r);
        self.compute_first_step();
    }

    /// Finite inputs ([`StepError::NonFinite`]), the bounds at the current
    /// time (a failure: see [`BarrierController::barrier_error`]), every
    /// joint strictly inside them ([`StepError::BarrierReached`] with the
    /// nearer bound, [`StepError::ReferenceOutsideBarrier`] for the iBLF's
    /// reference), then the first step.
    fn checked_first_step(
        &mut self,
        x1: &[f64],
        x2: &[f64],
        r: &Reference<'_>,
    ) -> Result<(), StepError> {
        check_step_finite(x1, x2, r)?;
        self.prepare(x1, x2, r)?;
        self.outside()?;
        self.compute_first_step();
        Ok(())
    }
}

/// [`BarrierController`] as a law of a [`ControllerSpec`] (its `k1`, `k2`,
/// layout, network, scheme and input scale). Wrap it with
/// [`crate::LawSpec::Custom`] (an `Arc`): its [`CustomLaw::build`] builds
/// today's [`IblfController`](crate::IblfController) for the iBLF form on
/// the paper's constant symmetric position barrier.
#[derive(Debug, Clone, PartialEq)]
pub struct BarrierLaw {
    /// The bounds.
    pub barrier: Barrier,
    /// The form.
    pub form: FormKind,
    /// Bounds on the error instead of the position ([`BarrierParams::on_error`]).
    pub on_error: bool,
    /// The `τ2` form.
    pub tau2: Tau2Form,
    /// [`BarrierParams::weight`] (1 for the paper's law).
    pub weight: f64,
}

impl BarrierLaw {
    /// `Some(k_a)` when this is the paper's case: iBLF, position bounds,
    /// constant symmetric on every joint.
    pub fn paper_barrier(&self) -> Option<Vec<f64>> {
        if self.form == FormKind::Iblf && !self.on_error && self.weight == 1.0 {
            self.barrier.as_symmetric_constant()
        } else {
            None
        }
    }
}

impl MakeLaw for BarrierLaw {
    const KIND: &'static str = "barrier";
    type Output<N: RbfNetwork + Send + Sync + 'static> = BarrierController<N>;
    fn make<N: RbfNetwork + Send + Sync + 'static>(
        &self,
        spec: &ControllerSpec,
        network: Option<NetworkPart<N>>,
    ) -> Result<BarrierController<N>, ConfigError> {
        let p = BarrierParams {
            k1: spec.k1.clone(),
            k2: spec.k2.clone(),
            barrier: self.barrier.clone(),
            form: self.form,
            on_error: self.on_error,
            tau2: self.tau2,
            weight: self.weight,
        };
        BarrierController::new(p, network, spec.layout)
    }
}

impl CustomLaw for BarrierLaw {
    fn kind(&self) -> &str {
        "barrier"
    }

    fn check(&self, spec: &ControllerSpec) -> Result<(), ConfigError> {
        match self.paper_barrier() {
            Some(ka) => paper_spec(spec, ka).check_with(&IblfLaw { tau2: self.tau2 }),
            None => spec.check_with(self),
        }
    }

    fn build(&self, spec: &ControllerSpec) -> Result<BoxedController, ConfigError> {
        match self.paper_barrier() {
            Some(ka) => paper_spec(spec, ka).build_with(&IblfLaw { tau2: self.tau2 }),
            None => spec.build_with(self),
        }
    }

    fn as_any(&self) -> &dyn core::any::Any {
        self
    }
}

/// `spec` with `k_a` replaced by the barrier's.
fn paper_spec(spec: &ControllerSpec, ka: Vec<f64>) -> Box<ControllerSpec> {
    let mut s = Box::new(spec.clone());
    s.ka = ka;
    s
}
