//! The adaptive network part shared by all controllers: the network structure,
//! its weights (the adaptive state) and the adaptive law (50), plus the
//! discrete update schemes.

use crate::controller::InputLayout;
use crate::error::ConfigError;
use crate::validation::{check_finite, check_len, check_positive};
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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AdaptScheme {
    /// Exact solution of the linear ODE `Ŵ̇ = Q(S z − θŴ)` with `S`, `z` held
    /// (zero-order hold), per diagonal entry `q` of `Q_γ`:
    /// `Ŵ⁺ = e^{−qθdt} Ŵ + (1 − e^{−qθdt})/θ · S z`. Unconditionally stable;
    /// the factors are cached while `dt` does not change. The default.
    #[default]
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
/// the update scheme, the input scaling and scratch buffers.
#[derive(Debug, Clone)]
pub(crate) struct NnState<N> {
    pub(crate) part: NetworkPart<N>,
    pub(crate) scheme: AdaptScheme,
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
}

/// `(Σ w_i s_i, Σ w_i²)` over one column, four partial sums each. With
/// `next = Some(..)` it first writes `next_i = upd(w_i, s_i, a_i, b_i)` (`a`,
/// `b`: per-entry factors, ignored by a scalar update). The three loops run
/// over one column of `Ŵ` while it sits in L1, so `Ŵ` is fetched once for
/// `τ1`, `‖Ŵ_γ‖` and the ZOH update; each loop has one kind of lane, which the
/// compiler vectorises (a loop mixing them is not). All slices have the
/// length of `w`.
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
    if let Some(next) = next {
        for ((o, (&wi, &si)), (&ai, &bi)) in next[..len]
            .iter_mut()
            .zip(w.iter().zip(s))
            .zip(a.iter().zip(b))
        {
            *o = upd(wi, si, ai, bi);
        }
    }
    (partial_sums(w, s), partial_sums(w, w))
}

/// `Σ x_i y_i` with four partial sums, `((p0 + p1) + (p2 + p3)) + tail`.
#[inline(always)]
fn partial_sums(x: &[f64], y: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (x4, y4) = (x.chunks_exact(4), y.chunks_exact(4));
    let tail: f64 = x4
        .remainder()
        .iter()
        .zip(y4.remainder())
        .map(|(a, b)| a * b)
        .sum();
    for (xc, yc) in x4.zip(y4) {
        for k in 0..4 {
            acc[k] += xc[k] * yc[k];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// Input dimension per joint (`ξ_i` has 4 entries).
pub(crate) const D_PER_JOINT: usize = crate::INPUTS_PER_JOINT;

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
            if !(th > 0.0 && th < std::f64::consts::SQRT_2) {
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
            scheme: AdaptScheme::default(),
            scale: vec![1.0; D_PER_JOINT * n],
            s: vec![0.0; rows],
            zoh_dt: f64::NAN,
            decay: vec![0.0; nw],
            gain: vec![0.0; nw],
            col_decay: vec![0.0; n],
            col_gain: vec![0.0; n],
            next: Weights::zeros(rows, n),
            pending: false,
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

    /// Fills `zin` (length 4n) from the per-joint signals, applying the scale.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(crate) fn fill_input(
        &self,
        layout: InputLayout,
        x1: &[f64],
        x2: &[f64],
        e: &[f64],
        z: &[f64],
        alpha: &[f64],
        alpha_dot: &[f64],
        zin: &mut [f64],
    ) {
        for j in 0..x1.len() {
            let (a, b) = match layout {
                InputLayout::State => (x1[j], x2[j]),
                InputLayout::Error => (e[j], z[j]),
            };
            let o = D_PER_JOINT * j;
            zin[o] = self.scale[o] * a;
            zin[o + 1] = self.scale[o + 1] * b;
            zin[o + 2] = self.scale[o + 2] * alpha[j];
            zin[o + 3] = self.scale[o + 3] * alpha_dot[j];
        }
    }

    /// Regressor at `zin`, `τ1 = −Ŵᵀ S` into `tau1`, `‖Ŵ_γ‖` into `norms`, in
    /// one pass over `Ŵ`. When the ZOH factors of a previous
    /// [`adapt`](Self::adapt) are cached, the same pass writes the update
    /// `Ŵ⁺ = e^{−qθdt} Ŵ + (1 − e^{−qθdt})/θ · S z` with this `S` and `z`
    /// (the error `z` of the step, length n) into `next` and marks it
    /// `pending`; `adapt` at that `dt` then only swaps it in.
    #[inline]
    pub(crate) fn eval(&mut self, zin: &[f64], z: &[f64], tau1: &mut [f64], norms: &mut [f64]) {
        self.part.network.regressor(zin, &mut self.s);
        let rows = self.s.len();
        let w = self.part.weights.as_slice();
        assert_eq!(w.len(), rows * tau1.len(), "weights vs regressor");
        let speculate = self.scheme == AdaptScheme::ExactZoh && !self.zoh_dt.is_nan();
        let next = self.next.as_mut_slice();
        for (g, (t, nrm)) in tau1.iter_mut().zip(norms.iter_mut()).enumerate() {
            let r = g * rows..(g + 1) * rows;
            let (wg, s) = (&w[r.clone()], &self.s[..]);
            let (dot, sq) = if !speculate {
                fused_column(wg, s, (s, s), None, |_, _, _, _| 0.0)
            } else {
                let zg = z[g];
                match &self.part.law.q[g] {
                    LearningGain::Scalar(_) => {
                        let (d, kz) = (self.col_decay[g], self.col_gain[g] * zg);
                        let upd = |wi: f64, si: f64, _: f64, _: f64| d * wi + kz * si;
                        fused_column(wg, s, (s, s), Some(&mut next[r]), upd)
                    }
                    LearningGain::Diagonal(_) => {
                        let factors = (&self.decay[r.clone()], &self.gain[r.clone()]);
                        let upd = |wi: f64, si: f64, d: f64, k: f64| d * wi + k * zg * si;
                        fused_column(wg, s, factors, Some(&mut next[r]), upd)
                    }
                }
            };
            *t = -dot;
            *nrm = sq.sqrt();
        }
        self.pending = speculate;
    }

    pub(crate) fn clear_held(&mut self) {
        self.pending = false;
        self.s.iter_mut().for_each(|v| *v = 0.0);
    }

    /// One discrete step of (50) over `dt` with `S` (held) and `z`.
    #[track_caller]
    pub(crate) fn adapt(&mut self, dt: f64, z: &[f64]) {
        assert!(
            dt.is_finite() && dt >= 0.0,
            "adapt: dt must be finite and >= 0, got {dt}"
        );
        let pending = std::mem::replace(&mut self.pending, false);
        if pending && dt == self.zoh_dt && self.scheme == AdaptScheme::ExactZoh {
            // Computed by `eval` from these weights, this S and z, bit for bit
            // the update below.
            std::mem::swap(&mut self.part.weights, &mut self.next);
            return;
        }
        match self.scheme {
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
                                self.col_decay[g] = (-x).exp();
                                self.col_gain[g] = -(-x).exp_m1() / th;
                            }
                            LearningGain::Diagonal(qd) => {
                                for ((d, k), q) in self.decay[r.clone()]
                                    .iter_mut()
                                    .zip(&mut self.gain[r])
                                    .zip(qd)
                                {
                                    let x = q * th * dt;
                                    *d = (-x).exp();
                                    *k = -(-x).exp_m1() / th;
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
                                *wi = d * *wi + kz * si;
                            }
                        }
                        LearningGain::Diagonal(_) => {
                            for (((wi, si), d), k) in w[r.clone()]
                                .iter_mut()
                                .zip(&self.s)
                                .zip(&self.decay[r.clone()])
                                .zip(&self.gain[r])
                            {
                                *wi = d * *wi + k * zg * si;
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
