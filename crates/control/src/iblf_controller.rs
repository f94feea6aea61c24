//! The iBLF adaptive neural controller (48): `τ = τ1 + τ2`, `τ1 = −Ŵ_kᵀ S′(Z)`,
//! `τ2` from (15), virtual control (11), adaptive law (50).

use crate::controller::{InputLayout, Reference};
use crate::error::{ConfigError, StepError};
use crate::iblf::{JointTerms, log1p_parts_batch};
use crate::iblf_lanes::{JointSignals, LaneParams, first_step_lanes, inputs_inside_lanes};
use crate::law::{Core, Law};
use crate::network_part::NetworkPart;
use crate::tau2::{Tau2Form, tau2};
use crate::validation::{check_finite, check_k1_k2, check_positive};
use crate::virtual_control::virtual_control_from_terms;
use alloc::{vec, vec::Vec};
use nn::RbfNetwork;

/// Gains of the iBLF law, per joint (length n each). No defaults: every value
/// is a design choice (the paper's §4: `k1 = [35, 6]`, `k2 = [65, 15]`,
/// `k_a = [1.1, 2.1]`).
#[derive(Debug, Clone, PartialEq)]
pub struct IblfParams {
    /// `k_1i > 0` of the virtual control (11), 1/s.
    pub k1: Vec<f64>,
    /// `k_2i > 1` of `τ2` (15), condition (57); N·m·s/rad.
    pub k2: Vec<f64>,
    /// Barrier `k_ai > 0` on `|x_1i|` (rad), Assumption 1 (6).
    pub ka: Vec<f64>,
}

impl IblfParams {
    /// Checks lengths, finiteness, `k1 > 0`, `k2 > 1` (57), `k_a > 0`.
    ///
    /// # Errors
    /// The first violated condition as a [`ConfigError`] naming joint and value.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let n = self.ka.len();
        check_k1_k2(&self.k1, &self.k2, n)?;
        for (i, &a) in self.ka.iter().enumerate() {
            check_positive("k_a", i, a)?;
        }
        Ok(())
    }
}

/// The iBLF adaptive neural controller of §3, generic over the network
/// (DCRBF or conventional RBF). With `network = None` it is the
/// "network off" baseline (`τ1 = 0`).
/// Implements [`Controller`](crate::Controller); the builder methods
/// (`with_adapt_scheme`, `with_input_scale`, `network_part`, …) are
/// [`Law`](crate::law::Law)'s.
///
/// Parameters ([`IblfParams`], [`Tau2Form`], [`InputLayout`]) are fixed at
/// construction; the weights are the adaptive state; all buffers are
/// preallocated, so [`Controller::compute`], [`Controller::adapt`] and
/// [`Controller::adaptive_derivative`] allocate nothing.
///
/// [`Controller::compute`]: crate::Controller::compute
/// [`Controller::adapt`]: crate::Controller::adapt
/// [`Controller::adaptive_derivative`]: crate::Controller::adaptive_derivative
#[derive(Debug, Clone)]
pub struct IblfController<N: RbfNetwork> {
    params: IblfParams,
    tau2_form: Tau2Form,
    /// Barrier gains `g_i` of the last step (scratch for `τ2`).
    g: Vec<f64>,
    /// Per joint `(1/(k_a − x_d), 1/(k_a + x_d))` of the last step (scratch).
    inv: Vec<(f64, f64)>,
    /// The `2n` arguments `(−e/a, e/b)` of the `ln(1 + x)` parts and the
    /// parts themselves (scratch, joint-major).
    args: Vec<f64>,
    parts: Vec<(f64, f64, f64)>,
    /// `k_a`, `k_1` padded to four-lane vectors (for [`first_step_lanes`]).
    lanes: LaneParams,
    /// Instruction set of the first step, detected at construction.
    arch: pulp::Arch,
    /// `ln(1 + x)` from `libm` ([`IblfController::use_portable_path`]).
    libm: bool,
    core: Core<N>,
}

/// The first step of all joints ([`Law::first_step`] without `τ2`) as a
/// [`pulp::WithSimd`] operation, compiled for the baseline and for AVX2 and
/// picked at run time: four-lane vectors across joints
/// ([`first_step_lanes`]) where the CPU has them, else per joint with the
/// `ln(1 + x)` parts of all joints in one batch ([`log1p_parts_batch`]).
/// The same arithmetic either way, bit for bit. Returns `V1`.
///
/// With `check`, it first checks in the same pass that every input is
/// finite and inside the barrier (`|x_1i| < k_ai`, `|x_di| < k_ai`) and
/// returns `None`, with nothing written, if one is not; the caller then
/// finds the typed error with the per-joint checks.
struct FirstStep<'a, 'b> {
    check: bool,
    params: &'a IblfParams,
    lanes: &'a LaneParams,
    /// Scratch of the per-joint path: `(1/a, 1/b)` per joint, the `2n`
    /// arguments `(−e/a, e/b)` and their parts (joint-major).
    inv: &'a mut [(f64, f64)],
    args: &'a mut [f64],
    parts: &'a mut [(f64, f64, f64)],
    /// `ln(1 + x)` of the per-joint path from `libm` (the no_std build's)
    /// instead of std's ([`IblfController::use_portable_path`]).
    libm: bool,
    sig: JointSignals<'b>,
}

impl pulp::WithSimd for FirstStep<'_, '_> {
    type Output = Option<f64>;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) -> Option<f64> {
        let Self {
            check,
            params: p,
            lanes,
            inv,
            args,
            parts,
            libm,
            mut sig,
        } = self;
        if S::F64_LANES == 4 {
            if check && !inputs_inside_lanes(simd, lanes, &sig) {
                return None;
            }
            return Some(first_step_lanes(simd, lanes, &mut sig));
        }
        let s = &mut sig;
        if check && !(0..s.x1.len()).all(|i| inputs_inside(p.ka[i], s, i)) {
            return None;
        }
        for i in 0..s.x1.len() {
            let (ka, xd) = (p.ka[i], s.xd[i]);
            let iv = JointTerms::inverses(xd, ka);
            let (pa, ra) = JointTerms::arguments(s.x1[i] - xd, iv.0, iv.1);
            inv[i] = iv;
            args[2 * i] = pa;
            args[2 * i + 1] = ra;
        }
        log1p_parts_batch(args, parts, libm);
        let mut v1 = 0.0;
        for i in 0..s.x1.len() {
            let (ka, xd) = (p.ka[i], s.xd[i]);
            let e = s.x1[i] - xd;
            let t = JointTerms::from_parts(e, xd, ka, inv[i], parts[2 * i], parts[2 * i + 1]);
            let vc = virtual_control_from_terms(
                &t,
                s.x1[i],
                s.x2[i],
                xd,
                s.xd_dot[i],
                s.xd_ddot[i],
                p.k1[i],
                ka,
            );
            v1 += t.v1;
            s.e[i] = e;
            s.alpha[i] = vc.alpha;
            s.alpha_dot[i] = vc.alpha_dot;
            s.z[i] = s.x2[i] - vc.alpha;
            s.g[i] = t.g;
        }
        Some(v1)
    }
}

/// Joint `i`'s inputs are finite and inside the barrier `k_a`: `|x1| < k_a`,
/// `|x_d| < k_a` (false for NaN, and `k_a` is finite) and `x2`, `ẋ_d`, `ẍ_d`
/// finite — what [`check_step_finite`](crate::validation::check_step_finite)
/// and [`Law::check_barrier`] accept, per joint.
#[inline(always)]
fn inputs_inside(ka: f64, s: &JointSignals<'_>, i: usize) -> bool {
    s.x1[i].abs() < ka
        && s.xd[i].abs() < ka
        && s.x2[i].is_finite()
        && s.xd_dot[i].is_finite()
        && s.xd_ddot[i].is_finite()
}

impl<N: RbfNetwork> IblfController<N> {
    /// Builds the controller; `n = params.ka.len()`.
    ///
    /// # Errors
    /// [`ConfigError`] for invalid gains ([`IblfParams::validate`]), a negative or
    /// non-finite `z_threshold`, or a network part whose sizes do not match
    /// (`input_dim = 4n`, weights `num_nodes × n`, one `Q_γ`/`θ_γ` per joint),
    /// `Q_γ ≤ 0`, `θ_γ ∉ (0, √2)` (58), or non-finite initial weights.
    pub fn new(
        params: IblfParams,
        network: Option<NetworkPart<N>>,
        tau2: Tau2Form,
        layout: InputLayout,
    ) -> Result<Self, ConfigError> {
        params.validate()?;
        let n = params.ka.len();
        check_tau2_form(tau2)?;
        let core = Core::new(n, network, layout)?;
        let lanes = LaneParams::new(&params.ka, &params.k1);
        Ok(Self {
            params,
            tau2_form: tau2,
            g: vec![0.0; n],
            inv: vec![(0.0, 0.0); n],
            args: vec![0.0; 2 * n],
            parts: vec![(0.0, 0.0, 0.0); 2 * n],
            lanes,
            arch: crate::detected_arch(),
            libm: false,
            core,
        })
    }

    /// Runs every later step on the no_std build's arithmetic: the portable
    /// kernels (the barrier terms per joint instead of four joints per AVX2
    /// register, the network half as [`Core::use_portable_path`]) and
    /// `libm`'s `log1p`, `exp`, `expm1` instead of std's (glibc's on Linux).
    ///
    /// The kernels alone would not change a bit (the AVX2 and portable ones
    /// are the same arithmetic, tested), but glibc and `libm` round some
    /// arguments differently (on x86-64 with glibc 2.4x, measured on random
    /// arguments: `log1p` on about 0.04 %, `exp` on about 10 %, last bit only),
    /// so this is what makes a std build reproduce a no_std (embedded) build
    /// of the controller bit for bit (tests/tests/nostd.rs on the paper's
    /// controller). The default path is unchanged by it; a CPU without AVX2
    /// runs the portable kernels with std's functions. Allocation-free.
    ///
    /// [`Core::use_portable_path`]: crate::Core::use_portable_path
    pub fn use_portable_path(&mut self) {
        self.arch = pulp::Arch::Scalar;
        self.libm = true;
        self.core.use_portable_path();
    }

    /// The gains.
    pub fn params(&self) -> &IblfParams {
        &self.params
    }

    /// The `τ2` form.
    pub fn tau2_form(&self) -> Tau2Form {
        self.tau2_form
    }
}

/// Why [`IblfController::dcrbf`] could not build: the network's grid or size
/// (nn), or a gain (control).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DcrbfError {
    /// The DCRBF could not be built (grid or size).
    #[error("DCRBF: {0}")]
    Network(nn::NnError),
    /// A gain, `Q`, `θ` or the barrier is out of range.
    #[error("{0}")]
    Config(ConfigError),
}

impl IblfController<nn::Dcrbf> {
    /// The paper's controller in one call: a DCRBF (eq. 36) with the same
    /// centre `levels` (rad, rad/s — the grid of §4 is `[-1, 1]`) in each of
    /// the [`INPUTS_PER_JOINT`](crate::INPUTS_PER_JOINT) inputs of every
    /// joint, Gaussian width `width` (`Δ` of `exp(−‖x − c‖²/Δ²)`), zero
    /// initial weights, `Q_γ = q·I` and `θ_γ = theta` for every joint in the
    /// adaptive law (50), τ2 of (15) ([`Tau2Form::paper`]) and the Fig. 2
    /// input layout ([`InputLayout::State`]); `n = params.ka.len()`.
    ///
    /// # Errors
    /// [`DcrbfError::Network`] for a bad grid, [`DcrbfError::Config`] as
    /// [`IblfController::new`] (e.g. `θ ∉ (0, √2)`, eq. 58).
    pub fn dcrbf(
        params: IblfParams,
        levels: &[f64],
        width: f64,
        q: f64,
        theta: f64,
    ) -> Result<Self, DcrbfError> {
        let n = params.ka.len();
        let spec = nn::GridSpec::uniform(crate::INPUTS_PER_JOINT, levels, width);
        let network = nn::Dcrbf::new(n, &spec, false).map_err(DcrbfError::Network)?;
        let part = NetworkPart {
            weights: nn::Weights::zeros(network.num_nodes(), n),
            network,
            law: nn::SigmaModification {
                q: vec![nn::LearningGain::Scalar(q); n],
                theta: vec![theta; n],
            },
        };
        Self::new(params, Some(part), Tau2Form::paper(), InputLayout::State)
            .map_err(DcrbfError::Config)
    }
}

pub(crate) fn check_tau2_form(f: Tau2Form) -> Result<(), ConfigError> {
    if let Tau2Form::MoorePenrose { z_threshold } = f {
        check_finite("z_threshold", 0, z_threshold)?;
        if z_threshold < 0.0 {
            return Err(ConfigError::NotPositive {
                what: "z_threshold (must be >= 0)",
                joint: 0,
                value: z_threshold,
            });
        }
    }
    Ok(())
}

impl<N: RbfNetwork> Law for IblfController<N> {
    type Net = N;
    const NAME: &'static str = "iblf";
    const NAME_NO_NN: &'static str = "iblf-no-nn";

    fn core(&self) -> &Core<N> {
        &self.core
    }

    fn core_mut(&mut self) -> &mut Core<N> {
        &mut self.core
    }

    fn check_barrier(&self, x1: &[f64], r: &Reference<'_>) -> Result<(), StepError> {
        for (i, &ka) in self.params.ka.iter().enumerate() {
            if x1[i].abs() >= ka {
                return Err(StepError::BarrierReached {
                    joint: i,
                    x1: x1[i],
                    ka,
                });
            }
            if r.xd[i].abs() >= ka {
                return Err(StepError::ReferenceOutsideBarrier {
                    joint: i,
                    xd: r.xd[i],
                    ka,
                });
            }
        }
        Ok(())
    }

    /// `α`, `α̇` from (11) with the iBLF terms of each joint, `V1` (7), then `τ2` (15).
    /// The terms are [`JointTerms::new`]'s, bit for bit, evaluated four
    /// joints at a time ([`FirstStep`]).
    fn first_step(&mut self, x1: &[f64], x2: &[f64], r: &Reference<'_>) {
        self.first_step_with(false, x1, x2, r);
    }

    /// The default's checks fused into the first step's pass ([`FirstStep`]
    /// with `check`); only when an input fails them do the per-joint checks
    /// run, to name the first one (the same error as the default).
    fn checked_first_step(
        &mut self,
        x1: &[f64],
        x2: &[f64],
        r: &Reference<'_>,
    ) -> Result<(), StepError> {
        if self.first_step_with(true, x1, x2, r) {
            return Ok(());
        }
        // the error (the fused check fails only where these do)
        crate::law::checks_then_first_step(self, x1, x2, r)
    }
}

impl<N: RbfNetwork> IblfController<N> {
    /// [`Law::first_step`]; with `check`, only if every input is finite and
    /// inside the barrier (else nothing is written and it returns false).
    fn first_step_with(&mut self, check: bool, x1: &[f64], x2: &[f64], r: &Reference<'_>) -> bool {
        let d = &mut self.core.diag;
        let v1 = self.arch.dispatch(FirstStep {
            check,
            params: &self.params,
            lanes: &self.lanes,
            inv: &mut self.inv,
            args: &mut self.args,
            parts: &mut self.parts,
            libm: self.libm,
            sig: JointSignals {
                x1,
                x2,
                xd: r.xd,
                xd_dot: r.xd_dot,
                xd_ddot: r.xd_ddot,
                e: &mut d.e,
                z: &mut d.z,
                alpha: &mut d.alpha,
                alpha_dot: &mut d.alpha_dot,
                g: &mut self.g,
            },
        });
        let Some(v1) = v1 else {
            return false;
        };
        d.v1 = v1;
        let p = &self.params;
        tau2(self.tau2_form, &self.g, &d.e, &d.z, &p.k2, &mut d.tau2);
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pulp::WithSimd;
    use rand::{Rng, SeedableRng};

    /// The first step's portable path (one-lane `pulp::Scalar`: per joint,
    /// with the batched series) and its four-lane path (AVX2, where the CPU
    /// has it) agree bit for bit, n = 1…10, errors on both sides of the
    /// series radius.
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn first_step_portable_and_four_lane_paths_agree_bit_for_bit() {
        let Some(v3) = pulp::x86::V3::try_new() else {
            return;
        };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
        for n in 1..=10 {
            for _ in 0..30 {
                let params = IblfParams {
                    k1: (0..n).map(|_| rng.random_range(0.5..50.0)).collect(),
                    k2: vec![2.0; n],
                    ka: (0..n).map(|_| rng.random_range(0.3..3.0)).collect(),
                };
                let xd: Vec<f64> = params
                    .ka
                    .iter()
                    .map(|k| k * rng.random_range(-0.9..0.9))
                    .collect();
                let x1: Vec<f64> = (0..n)
                    .map(|i| {
                        let room = params.ka[i] - xd[i].abs();
                        xd[i] + room * rng.random_range(-0.99..0.99) * rng.random_range(0.0..1.0)
                    })
                    .collect();
                let mut draw =
                    || -> Vec<f64> { (0..n).map(|_| rng.random_range(-2.0..2.0)).collect() };
                let (x2, xd_dot, xd_ddot) = (draw(), draw(), draw());
                let lanes = LaneParams::new(&params.ka, &params.k1);
                let run = |four: bool| {
                    let mut out = vec![vec![0.0; n]; 5];
                    let (mut inv, mut args, mut parts) = (
                        vec![(0.0, 0.0); n],
                        vec![0.0; 2 * n],
                        vec![(0.0, 0.0, 0.0); 2 * n],
                    );
                    let [e, z, alpha, alpha_dot, g] = &mut out[..] else {
                        unreachable!()
                    };
                    let op = FirstStep {
                        check: true,
                        params: &params,
                        lanes: &lanes,
                        inv: &mut inv,
                        args: &mut args,
                        parts: &mut parts,
                        libm: false,
                        sig: JointSignals {
                            x1: &x1,
                            x2: &x2,
                            xd: &xd,
                            xd_dot: &xd_dot,
                            xd_ddot: &xd_ddot,
                            e,
                            z,
                            alpha,
                            alpha_dot,
                            g,
                        },
                    };
                    let v1 = if four {
                        v3.vectorize(|| op.with_simd(v3))
                    } else {
                        op.with_simd(pulp::Scalar::new())
                    }
                    .expect("inputs inside the barrier");
                    let mut bits: Vec<u64> = out.iter().flatten().map(|v| v.to_bits()).collect();
                    bits.push(v1.to_bits());
                    bits
                };
                assert_eq!(run(false), run(true), "n = {n}, x1 = {x1:?}, xd = {xd:?}");
            }
        }
    }
}
