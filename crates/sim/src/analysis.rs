//! The model-dependent analysis of a run, an observer beside the loop: it
//! evaluates a [`PlantModel`] on the states the loop saw and never feeds
//! anything back, so a run's trace and its model-free metrics are the same
//! with it on or off.
//!
//! What it computes (all from the plant's model, [`Plant::model`](crate::plant::Plant::model)):
//! * the approximation samples `(Z, F(Z))` (the paper's Fig. 6): eq. (47)'s
//!   unknown term `F(Z)` at every `approximation_stride`-th sample;
//! * `V2(0) = V1(0) + ½ z(0)ᵀ M(x1(0)) z(0)` (13);
//! * for the bounds report (55)–(60): `λ_min`, `λ_max` of `M(x1)` over
//!   `x1(0)` and every trace row, `p`'s second term
//!   `2(min k2 − 1)/λ_max(M)`, and `omega_*_lower` (which need `V2(0)`).
//!
//! It is switched on by
//! [`LoopOptions::model_analysis`](crate::run::LoopOptions::model_analysis)
//! (`Simulation::new` switches it on). Switched off, or on with a plant
//! that has no model, those quantities are absent (NaN / `None` / empty,
//! `null` in `metrics.json`) and `Metrics::absent` says which and why; the
//! approximation samples are not collected. Allocation-free per sample.

use control::{Diagnostics, InputLayout};

use crate::metrics::{BoundsReport, omega_e, omega_z};
use crate::plant::PlantModel;
use crate::trace::ApproximationSamples;

/// The gains the run's bounds report (eqs 55–60) needs, when the controller
/// is one of this workspace's laws.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundGains {
    /// True for the iBLF law (the theorem's sets only apply to it).
    pub iblf: bool,
    /// `k1` per joint (1/s).
    pub k1: Vec<f64>,
    /// `k2` per joint (N·m·s/rad).
    pub k2: Vec<f64>,
    /// `(Q_γ, θ_γ)` per joint when a network adapts; `None` without one.
    pub sigma: Option<(Vec<f64>, Vec<f64>)>,
}

/// Whether the analysis runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Status {
    /// On, with a model.
    On,
    /// Switched off by the options.
    Off,
    /// Switched on, but the plant has no model.
    NoModel,
}

/// The observer's state: `V2(0)` and the approximation samples.
#[derive(Debug)]
pub(crate) struct Analysis {
    status: Status,
    /// The samples were asked for (`approximation_stride` is `Some`).
    requested: bool,
    v2_0: f64,
    samples: Option<ApproximationSamples>,
    stride: usize,
    zbuf: Vec<f64>,
    fbuf: Vec<f64>,
}

/// The inputs of one sample the observer reads.
pub(crate) struct SampleView<'a> {
    /// Controller sample index `k`.
    pub(crate) k: usize,
    /// `t_k` (s).
    pub(crate) t: f64,
    /// `x1 − c` (rad), what the controller saw.
    pub(crate) x1c: &'a [f64],
    /// `x1 = q` (rad), joint coordinates.
    pub(crate) x1: &'a [f64],
    /// `x2 = q̇` (rad/s).
    pub(crate) x2: &'a [f64],
    /// The controller's diagnostics after `compute`.
    pub(crate) d: &'a Diagnostics,
    /// Which `Z` to record when the controller reports no network input.
    pub(crate) layout: InputLayout,
}

impl Analysis {
    /// The observer for a loop of `n` joints and `periods` periods:
    /// `on` from the options, `has_model` from the plant, approximation
    /// samples every `stride`-th sample when `Some` (allocated only when the
    /// analysis runs).
    pub(crate) fn new(
        on: bool,
        has_model: bool,
        n: usize,
        stride: Option<usize>,
        periods: usize,
    ) -> Self {
        let status = match (on, has_model) {
            (false, _) => Status::Off,
            (true, false) => Status::NoModel,
            (true, true) => Status::On,
        };
        let run = status == Status::On;
        let every = stride.unwrap_or(1);
        Self {
            status,
            requested: stride.is_some(),
            v2_0: f64::NAN,
            samples: stride
                .filter(|_| run)
                .map(|_| ApproximationSamples::with_capacity(4 * n, n, periods / every + 2)),
            stride: every,
            zbuf: vec![0.0; if run { 4 * n } else { 0 }],
            fbuf: vec![0.0; if run { n } else { 0 }],
        }
    }

    /// True when the observer runs (on, with a model).
    pub(crate) fn is_on(&self) -> bool {
        self.status == Status::On
    }

    /// Whether [`sample`](Self::sample) takes an approximation sample at `k`
    /// (the analysis is on, the samples were asked for, `k` is a multiple
    /// of the stride).
    pub(crate) fn samples_at(&self, k: usize) -> bool {
        self.is_on() && self.samples.is_some() && k.is_multiple_of(self.stride)
    }

    /// The plant stopped offering a model during the run: the analysis is
    /// reported absent (never half-filled).
    pub(crate) fn lost_model(&mut self) {
        self.status = Status::NoModel;
        self.samples = None;
        self.v2_0 = f64::NAN;
    }

    /// Records sample `s`: `V2(0)` at `k = 0`, and an approximation sample at
    /// every `stride`-th `k`. Allocation-free.
    pub(crate) fn sample(&mut self, model: &mut dyn PlantModel, s: &SampleView<'_>) {
        let n = s.x1.len();
        let d = s.d;
        if s.k == 0 {
            let m = model.mass_matrix(s.x1);
            let mut q = 0.0;
            for i in 0..n {
                for j in 0..n {
                    q += d.z[i] * m[(i, j)] * d.z[j];
                }
            }
            self.v2_0 = d.v1 + 0.5 * q;
        }
        if let Some(f6) = &mut self.samples
            && s.k.is_multiple_of(self.stride)
        {
            if d.nn_input.len() == 4 * n {
                self.zbuf.copy_from_slice(&d.nn_input);
            } else {
                let state = s.layout == InputLayout::State;
                for i in 0..n {
                    let (a, b) = if state {
                        (s.x1c[i], s.x2[i])
                    } else {
                        (d.e[i], d.z[i])
                    };
                    self.zbuf[4 * i..4 * i + 4].copy_from_slice(&[
                        a,
                        b,
                        d.alpha[i],
                        d.alpha_dot[i],
                    ]);
                }
            }
            model.unknown_term(s.t, s.x1, s.x2, &d.alpha_dot, &mut self.fbuf);
            f6.t.push(s.t);
            f6.z.extend_from_slice(&self.zbuf);
            f6.f.extend_from_slice(&self.fbuf);
        }
    }

    /// The approximation samples (`None` when not asked for or the analysis
    /// did not run).
    pub(crate) fn take_samples(&mut self) -> Option<ApproximationSamples> {
        self.samples.take()
    }

    /// Why the analysis's quantities are absent, one line per group, for
    /// `Metrics::absent`; empty when it ran.
    pub(crate) fn notes(&self) -> Vec<String> {
        let why = match self.status {
            Status::On => return Vec::new(),
            Status::Off => {
                "the model-dependent analysis is switched off (LoopOptions::model_analysis = false)"
            }
            Status::NoModel => {
                "the plant provides no model (Plant::model is None), so M(q) and eq. 47's F(Z) \
                 cannot be evaluated"
            }
        };
        let mut notes = vec![format!(
            "bounds.v2_0, bounds.lambda_m_min, bounds.lambda_m_max, bounds.p, bounds.p_terms[1], \
             bounds.omega_e_lower, bounds.omega_z_lower: absent, {why}"
        )];
        if self.requested {
            notes.push(format!(
                "approximation samples (Z, F(Z)) of eq. 47: not collected, {why}"
            ));
        }
        notes
    }

    /// The bounds report (55)–(60) (see [`BoundsReport`]) from `range`,
    /// `(λ_min, λ_max)` of `M(x1)` (kg·m²) over `x1(0)` and every trace row
    /// (`None` when the plant has no model or the analysis did not run),
    /// with the loop's `k_a`, `k_c1`, gains and `V1(0)`.
    pub(crate) fn bounds(
        &self,
        range: Option<(f64, f64)>,
        ka: &[f64],
        kc1: &[f64],
        gains: Option<&BoundGains>,
        v1_0: f64,
    ) -> BoundsReport {
        let range = range.filter(|_| self.is_on());
        let has_model = range.is_some();
        let (lmin, lmax) = range.unwrap_or((f64::NAN, f64::NAN));
        let iblf = gains.is_some_and(|g| g.iblf);
        let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
        let k1min = gains.map(|g| min(&g.k1));
        let t2 = gains
            .filter(|_| has_model)
            .map(|g| 2.0 * (min(&g.k2) - 1.0) / lmax);
        let t3 = gains.and_then(|g| g.sigma.as_ref()).map(|(q, theta)| {
            theta
                .iter()
                .zip(q)
                .map(|(th, q)| 2.0 * (th - 0.5 * th * th) * q)
                .fold(f64::INFINITY, f64::min)
        });
        let inf = f64::INFINITY;
        let p = (iblf && has_model).then(|| {
            k1min
                .unwrap_or(inf)
                .min(t2.unwrap_or(inf))
                .min(t3.unwrap_or(inf))
        });
        let v2_0 = if has_model { self.v2_0 } else { f64::NAN };
        let d = 2.0 * v2_0;
        BoundsReport {
            p,
            p_terms: [k1min, t2, t3],
            lambda_m_min: lmin,
            lambda_m_max: lmax,
            v1_0,
            v2_0,
            c: None,
            omega_e_lower: if iblf && has_model {
                omega_e(d, ka, kc1)
            } else {
                Vec::new()
            },
            omega_z_lower: (iblf && has_model).then(|| omega_z(d, lmax)),
            omega_e_sup: ka.iter().zip(kc1).map(|(a, c)| a - c).collect(),
            note: "p uses max λ_max(M) over the trajectory; C (56) needs μ̄, η̄, ‖W_k*‖ which are unknown, and V3(0) needs W̃(0) = Ŵ(0) − W*, also unknown: omega_*_lower use C = 0, W̃(0) = 0 (D = 2V2(0)) and are lower bounds of the theorem's sets; omega_e_sup = k_a − k_c1 bounds (59) for any D. Use neurobarrier_sim::ultimate_bounds with estimates from the Fig. 6 analysis for labelled estimates.",
        }
    }
}
