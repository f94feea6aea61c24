//! The sampled loop's stability indicator `T·λ_max(M(q)⁻¹K(q))` (issue 25):
//! what tells a run that stops because the gains are too high for the
//! controller period from a run that stops because the law met its barrier.
//!
//! **The bound.** Every law here feeds the joint velocity back through a
//! gain `K` (N·m·s/rad): `τ ≈ −K(q) q̇ + (terms in q, x_d, Ŵ)`. Under the
//! zero-order hold of period `T` the fast part of the loop is
//! `M(q) q̈ = −K q̇` with `q̇` held over `T`; along an eigenvector of
//! `M⁻¹K` (eigenvalue `λ`, 1/s) a held first-order mode `ẋ = −λx` gives
//! `x⁺ = (1 − λT) x`, which grows iff `|1 − λT| > 1`, i.e. (λ real,
//! positive) iff `λT > 2`. `max_lambda_dt` is the largest `T·|λ|` of
//! `M(q)⁻¹K(q)` over the states the run visited (`x1(0)`, every trace row
//! and the state where the run stopped). It is an indicator, not a proof:
//! the position feedback and the laws' nonlinear terms are not in it, so a
//! loop can be unstable below 2 (rarely, with a very stiff position gain)
//! and the bound is conservative for the RK4 plant step `dt` (RK4 alone is
//! stable up to `λ·dt ≈ 2.785`).
//!
//! **`K` per law** ([`velocity_gain`], read from the
//! [`ControllerSpec`]; no law's numerics are touched):
//! * the backstepping family (`iblf`, `log_blf`, `backstepping`, the laws
//!   crate's leaky integral and saturation-aware iBLF, any law that declares
//!   it uses `k1`, `k2`): `τ2 = … − k2 z` with `z = x2 − α(x1, x_d, ẋ_d)`
//!   (eqs 11, 15, 48), so `∂τ2/∂x2 = −diag(k2)` at fixed `e` (`α` does not
//!   depend on `x2`): `K = diag(k2)`. The network term `Ŵᵀ S(Z)` and the
//!   Moore–Penrose coupling `−c z` of (15) are not counted;
//! * computed torque and computed torque + integral: `τ = M̂(q)(ẍ_d − K_d ė −
//!   …) + …`, so `K = M̂(q)·diag(K_d)` (`M̂` the controller's model: with the
//!   plant's own model `M⁻¹K = K_d` exactly);
//! * PD + gravity: `K = diag(K_d)`;
//! * Slotine–Li: `τ = Y θ̂ − K_D s` with `Y θ̂ ∋ M̂ q̈_r`, `q̈_r = ẍ_d − Λ ė`,
//!   `s = ė + Λ e`: `K = diag(K_D) + M̂(q)·diag(Λ)` (at `θ̂ = θ̂(0)`, the
//!   controller model's parameters).
//!
//! Other laws declare no gain: `max_lambda_dt` is then `null` and
//! `Metrics::absent` says why.
//!
//! Computing it allocates; it runs in [`Simulation::finish`]
//! (post-processing, on the recorded states), never in the loop.
//!
//! [`Simulation::finish`]: crate::Simulation::finish

use std::sync::Arc;

use control::spec::ControllerSpec;
use nalgebra::DMatrix;
use serde::Serialize;

use crate::build::{
    CT_INTEGRAL, ComputedTorqueIntegralSpec, ModelBasedSpec, SLOTINE_LI, SlotineLiSpec,
};
use crate::model_based::ModelBasedKind;
use crate::spectrum::{SpectrumRange, factors_shifted, gain_below, trace_abs};

/// The threshold of `T·λ_max(M⁻¹K)` above which a sampled velocity
/// feedback is unstable (module doc): 2.
pub const LAMBDA_DT_LIMIT: f64 = 2.0;

/// A loop's velocity-feedback gain `K(q) = diag(direct) + M̂(q)·diag(scaled)`
/// (N·m·s/rad), `n × n`.
#[derive(Debug, Clone)]
pub struct VelocityGain {
    /// How `K` is made, in the law's terms (e.g. `"diag(k2)"`,
    /// `"M̂(q)·diag(kd)"`), for `metrics.velocity_gain.form`.
    pub form: String,
    /// The diagonal part (N·m·s/rad) per joint; zeros when there is none.
    pub direct: Vec<f64>,
    /// The part through the controller's model, `M̂(q)·diag(v)` with `v`
    /// in 1/s per joint; `None` when there is none.
    pub scaled: Option<(Arc<robot_model::Model>, Vec<f64>)>,
}

/// What the metrics say of the gain used for `max_lambda_dt`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VelocityGainReport {
    /// How `K` is made (e.g. `"diag(k2)"`, `"M̂(q)·diag(kd)"`).
    pub form: String,
    /// The diagonal part (N·m·s/rad) per joint.
    pub diag: Vec<f64>,
    /// The per-joint factor of `M̂(q)` (1/s); `null` when `K` has no model part.
    pub model_scaled: Option<Vec<f64>>,
    /// The controller period `T` (s) the indicator is taken with.
    pub period: f64,
    /// `λ_max(M(q)⁻¹K(q))` (1/s) at the state where `max_lambda_dt` was found.
    pub lambda_max: f64,
    /// The time (s) of that state.
    pub at_t: f64,
}

/// The velocity gain `K` of the law `spec` describes (module doc), or why
/// it has none.
///
/// # Errors
/// A plain sentence naming the law when it declares no velocity gain.
pub fn velocity_gain(spec: &ControllerSpec) -> Result<VelocityGain, String> {
    let law = spec.law.kind();
    if let Some(m) = spec.law.custom::<ModelBasedSpec>() {
        return Ok(match m.kind {
            ModelBasedKind::ComputedTorque => VelocityGain {
                form: "M̂(q)·diag(kd)".into(),
                direct: vec![0.0; m.kd.len()],
                scaled: Some((Arc::clone(&m.model), m.kd.clone())),
            },
            ModelBasedKind::PdGravity => VelocityGain {
                form: "diag(kd)".into(),
                direct: m.kd.clone(),
                scaled: None,
            },
        });
    }
    if let Some(c) = spec.law.custom::<ComputedTorqueIntegralSpec>() {
        debug_assert_eq!(law, CT_INTEGRAL);
        return Ok(VelocityGain {
            form: "M̂(q)·diag(kd)".into(),
            direct: vec![0.0; c.kd.len()],
            scaled: Some((Arc::clone(&c.model), c.kd.clone())),
        });
    }
    if let Some(s) = spec.law.custom::<SlotineLiSpec>() {
        debug_assert_eq!(law, SLOTINE_LI);
        return Ok(VelocityGain {
            form: "diag(kd) + M̂(q)·diag(lambda)".into(),
            direct: s.kd.clone(),
            scaled: Some((Arc::clone(&s.model), s.lambda.clone())),
        });
    }
    if spec.law.uses_gains() && !spec.k2.is_empty() {
        return Ok(VelocityGain {
            form: "diag(k2)".into(),
            direct: spec.k2.clone(),
            scaled: None,
        });
    }
    Err(format!(
        "max_lambda_dt, velocity_gain: absent, the law '{law}' declares no velocity-feedback gain K"
    ))
}

/// `λ_max(M⁻¹K)` (1/s): the largest modulus of an eigenvalue of `M⁻¹K` for
/// `M` symmetric positive definite (kg·m²) and `K` (N·m·s/rad), both
/// `n × n`. For a symmetric `K` it is the largest eigenvalue of the
/// generalised symmetric problem `K v = λ M v`, computed as that of
/// `L⁻¹ K L⁻ᵀ` with `M = L Lᵀ`; otherwise the spectral radius of `M⁻¹K`
/// (real Schur form). `None` when `M` is not positive definite or a result
/// is not finite.
pub fn lambda_max(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Option<f64> {
    let n = m.nrows();
    if n == 0 || m.ncols() != n || k.nrows() != n || k.ncols() != n {
        return None;
    }
    let chol = m.clone().cholesky()?;
    let symmetric = (0..n).all(|i| (0..i).all(|j| k[(i, j)] == k[(j, i)]));
    let lambda = if symmetric {
        let l = chol.l();
        // A = L⁻¹ K L⁻ᵀ: solve L X = K, then L Y = Xᵀ (A is symmetric).
        let x = l.solve_lower_triangular(k)?;
        let a = l.solve_lower_triangular(&x.transpose())?;
        let a = (&a + a.transpose()) * 0.5;
        a.symmetric_eigenvalues()
            .iter()
            .fold(f64::NEG_INFINITY, |acc, v| acc.max(v.abs()))
    } else {
        let a = chol.solve(k);
        a.complex_eigenvalues()
            .iter()
            .fold(f64::NEG_INFINITY, |acc, v| acc.max(v.norm()))
    };
    lambda.is_finite().then_some(lambda)
}

/// The running maximum of `T·λ_max(M⁻¹K)` over a run's states.
pub(crate) struct Scan {
    gain: VelocityGain,
    data: Option<robot_model::Data>,
    k: DMatrix<f64>,
    /// Largest `λ_max` (1/s) so far, and the time (s) of its state.
    pub(crate) best: Option<(f64, f64)>,
    /// The position of that state in the run's order (the states may be
    /// visited out of order: of equal maxima the earliest is kept, as an
    /// in-order scan keeps the first).
    best_order: usize,
    /// `K` is a constant diagonal with non-negative entries, so
    /// `b M + K` is definite whenever `b M − K` is.
    psd_diagonal: bool,
    /// States where `M` was not positive definite or `λ` not finite.
    pub(crate) failed: usize,
    /// Skip the states that provably cannot raise `best`
    /// ([`crate::spectrum`]; the result is the exhaustive scan's).
    certify: bool,
    /// The certificate's work matrix (n × n).
    buf: DMatrix<f64>,
    /// States solved (the rest were skipped by the certificate).
    pub(crate) solved: usize,
}

impl Scan {
    pub(crate) fn new(gain: VelocityGain) -> Self {
        let n = gain.direct.len();
        let data = gain
            .scaled
            .as_ref()
            .map(|(model, _)| robot_model::Data::new(model));
        let psd_diagonal =
            gain.scaled.is_none() && gain.direct.iter().all(|k| k.is_finite() && *k >= 0.0);
        Self {
            gain,
            data,
            k: DMatrix::zeros(n, n),
            best: None,
            best_order: 0,
            psd_diagonal,
            failed: 0,
            certify: true,
            buf: DMatrix::zeros(n, n),
            solved: 0,
        }
    }

    /// As [`Scan::new`], solving every state (the reference of the tests).
    #[cfg(test)]
    pub(crate) fn exhaustive(gain: VelocityGain) -> Self {
        Self {
            certify: false,
            ..Self::new(gain)
        }
    }

    /// For a constant diagonal `K = diag(k) ≥ 0` and a running maximum
    /// `best`: `out_i = k_i / b`, `b = best·(1 − s)`, so that
    /// `M − diag(out) ≻ 0` certifies `λ_max(M⁻¹K) < best` as
    /// [`crate::spectrum::gain_below`] does; false (and `out` untouched)
    /// otherwise, or for a non-finite `q`.
    pub(crate) fn joint_shifts(&self, q: &[f64], out: &mut [f64]) -> bool {
        let Some((best, _)) = self.best else {
            return false;
        };
        let b = best * (1.0 - crate::spectrum::SLACK);
        if !(self.certify && self.psd_diagonal && b > 0.0 && b.is_finite())
            || q.len() != self.dof()
            || out.len() != self.dof()
            || q.iter().any(|x| !x.is_finite())
        {
            return false;
        }
        for (o, k) in out.iter_mut().zip(&self.gain.direct) {
            *o = k / b;
        }
        true
    }

    /// The joint count of the gain.
    pub(crate) fn dof(&self) -> usize {
        self.gain.direct.len()
    }

    /// One state: `M = M(q)` of the plant, `q` (rad) the joint positions at
    /// time `t` (s), `order` its position in the run's sequence of states
    /// (the result does not depend on the order of the visits).
    pub(crate) fn visit(&mut self, m: &DMatrix<f64>, q: &[f64], t: f64, order: usize) {
        let n = self.dof();
        if m.nrows() != n || q.len() != n || q.iter().any(|x| !x.is_finite()) {
            self.failed += 1;
            return;
        }
        self.k.fill(0.0);
        for i in 0..n {
            self.k[(i, i)] = self.gain.direct[i];
        }
        if let (Some((model, v)), Some(data)) = (&self.gain.scaled, &mut self.data) {
            let mh = robot_model::crba(model, data, q);
            for j in 0..n {
                for i in 0..n {
                    self.k[(i, j)] += mh[(i, j)] * v[j];
                }
            }
        }
        if let (true, Some((best, _))) = (self.certify, self.best) {
            let k = &self.k;
            if (0..n).all(|i| (0..i).all(|j| k[(i, j)] == k[(j, i)]))
                && gain_below(m, k, best, &mut self.buf, self.psd_diagonal)
            {
                return;
            }
        }
        self.solved += 1;
        match lambda_max(m, &self.k) {
            Some(l) => {
                if self
                    .best
                    .is_none_or(|(b, _)| l > b || (l == b && order < self.best_order))
                {
                    self.best = Some((l, t));
                    self.best_order = order;
                }
            }
            None => self.failed += 1,
        }
    }

    /// The report for period `T` (s), when some state was evaluated.
    pub(crate) fn report(&self, period: f64) -> Option<VelocityGainReport> {
        let (lambda_max, at_t) = self.best?;
        Some(VelocityGainReport {
            form: self.gain.form.clone(),
            diag: self.gain.direct.clone(),
            model_scaled: self.gain.scaled.as_ref().map(|(_, v)| v.clone()),
            period,
            lambda_max,
            at_t,
        })
    }
}

/// One state of the post-processing's model pass through both trackers:
/// the bounds report's `λ(M)` range and the indicator's scan, with one
/// factorisation for both lower sides when `K` is a constant diagonal:
/// `M − diag(max(lo + s·tr M, k_i/b)) ≻ 0` certifies `λ_min(M) > lo` and
/// `λ_max(M⁻¹K) < best` at once ([`crate::spectrum`]); otherwise each
/// tracker's own visit.
pub(crate) struct Pass {
    shifts: Vec<f64>,
    buf: DMatrix<f64>,
}

impl Pass {
    /// The joint certificate's inputs for the state `q` (rad) whose `M` has
    /// `tr = Σ |M_ii|`: the indicator's shifts `k_i/b` into `shifts` (n),
    /// and the range's lower shift `lo + s·tr` and upper bound `hi − s·tr`
    /// (the joint shift is `max(lo + s·tr, k_i/b)`); `None` when the joint
    /// certificate does not apply (no scan, no extremes yet, a gain that is
    /// not a constant non-negative diagonal, a non-finite `q`).
    pub(crate) fn inputs(
        range: &SpectrumRange,
        scan: Option<&Scan>,
        q: &[f64],
        tr: f64,
        shifts: &mut [f64],
    ) -> Option<(f64, f64)> {
        let a = range.lower_shift_at(tr)?;
        scan?
            .joint_shifts(q, shifts)
            .then(|| (a, range.upper_bound_at(tr)))
    }

    /// For `n` joints.
    pub(crate) fn new(n: usize) -> Self {
        Self {
            shifts: vec![0.0; n],
            buf: DMatrix::zeros(n, n),
        }
    }

    /// The state `q` (rad) at `t` (s), position `order` in the run, with
    /// mass matrix `m`.
    pub(crate) fn visit(
        &mut self,
        range: &mut SpectrumRange,
        scan: Option<&mut Scan>,
        m: &DMatrix<f64>,
        q: &[f64],
        t: f64,
        order: usize,
    ) {
        if let Some((a, b)) =
            Self::inputs(range, scan.as_deref(), q, trace_abs(m), &mut self.shifts)
        {
            self.shifts.iter_mut().for_each(|s| *s = s.max(a));
            if range.upper_holds(m, b) && factors_shifted(m, &self.shifts, &mut self.buf) {
                range.skipped();
                return;
            }
        }
        range.visit(m);
        if let Some(sc) = scan {
            sc.visit(m, q, t, order);
        }
    }
}

/// Why a loop built with [`Simulation::from_parts`](crate::Simulation::from_parts) has no `max_lambda_dt`.
pub(crate) const NO_GAIN: &str = "max_lambda_dt, velocity_gain: absent, the loop was built without the law's velocity \
                       gain K (Simulation::with_velocity_gain)";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diagonal_case_is_the_ratio_of_gain_to_inertia() {
        // M = diag(2, 0.5), K = diag(10, 10): λ = 5 and 20.
        let m = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![2.0, 0.5]));
        let k = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![10.0, 10.0]));
        assert!((lambda_max(&m, &k).unwrap() - 20.0).abs() < 1e-12);
        // a non-symmetric K = M·diag(3, 7): M⁻¹K = diag(3, 7)
        let kd = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![3.0, 7.0]));
        let full = DMatrix::from_row_slice(2, 2, &[2.0, 0.3, 0.3, 0.5]);
        let k = &full * &kd;
        assert!((lambda_max(&full, &k).unwrap() - 7.0).abs() < 1e-12);
        // not positive definite
        let bad = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
        assert!(lambda_max(&bad, &kd).is_none());
    }
}
