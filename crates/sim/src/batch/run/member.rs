//! [`Run`]: one lane's run of a batched group, with the buffers the
//! recorder reads (filled from the group's lanes where it reads them).

use control::batch::{LaneDiagnostics, Lanes, gather};
use control::{Controller, Diagnostics};

use crate::reference::SinusoidReference;
use crate::rigid_body::RigidBodyPlant;
use crate::run::LoopOptions;
use crate::run::record::Recorder;
use crate::scenario::Scenario;

/// One lane's run: its options, reference, recorders, the plant model the
/// observer evaluates, and its per-sample buffers.
pub(super) struct Run {
    pub(super) opts: LoopOptions,
    pub(super) reference: SinusoidReference,
    pub(super) rec: Recorder,
    /// The scenario's plant, for its model only (`M(q)` of the observer,
    /// the bounds report and the stability indicator); never stepped.
    pub(super) model: RigidBodyPlant,
    /// `q` (rad), `q̇` (rad/s), `x1 − c` (rad), `x_d` (rad), `τ` (N·m) and
    /// the diagnostics of a sample the recorder reads (`fill`, `scatter`);
    /// stale in between.
    pub(super) q: Vec<f64>,
    pub(super) v: Vec<f64>,
    pub(super) x1c: Vec<f64>,
    pub(super) xd: Vec<f64>,
    pub(super) tau: Vec<f64>,
    pub(super) diag: Diagnostics,
    /// `ẋ_d` (rad/s), `ẍ_d` (rad/s²): where the run evaluates its own
    /// reference (into `xd` too), before the group copies it into its lanes.
    pub(super) xd_dot: Vec<f64>,
    pub(super) xd_ddot: Vec<f64>,
    /// The sample where the run stopped and its `q` (rad).
    pub(super) stop_k: usize,
    pub(super) stop_q: Vec<f64>,
}

impl Run {
    pub(super) fn new(
        s: &Scenario,
        opts: LoopOptions,
        rec: Recorder,
        model: RigidBodyPlant,
        ctrl: &(dyn Controller + Send),
    ) -> Self {
        let n = s.dof();
        let z = || vec![0.0; n];
        Self {
            opts,
            reference: s.reference().clone(),
            rec,
            model,
            q: z(),
            v: z(),
            x1c: z(),
            xd: z(),
            xd_dot: z(),
            xd_ddot: z(),
            tau: z(),
            diag: ctrl.diagnostics().clone(),
            stop_k: 0,
            stop_q: z(),
        }
    }

    /// The run stopped at sample `k`, its `q` (rad) lane `l` of `x1` (the
    /// sample's `q`, or the plant's state after the advance).
    pub(super) fn stop(&mut self, k: usize, (x1, l): (&[Lanes], usize)) {
        self.stop_k = k;
        gather(x1, l, &mut self.stop_q);
    }

    /// Lane `l` of a sample the recorder reads into the run's buffers: the
    /// sample's state `x = (q, q̇)`, `x1 − c`, `x_d`, the torque, and the
    /// diagnostics' `e`, `z` and `V1`, with `α`, `α̇` and the weight norms
    /// too when the sample is a trace `row`. (`τ₁`, `τ₂` stay as built: no
    /// record reads them; the accumulators read the lanes themselves.)
    pub(super) fn fill(&mut self, l: usize, s: &Signals<'_>, d: &LaneDiagnostics, row: bool) {
        gather(s.x.0, l, &mut self.q);
        gather(s.x.1, l, &mut self.v);
        gather(s.x1c, l, &mut self.x1c);
        gather(s.xd, l, &mut self.xd);
        gather(s.tau, l, &mut self.tau);
        let o = &mut self.diag;
        gather(&d.e, l, &mut o.e);
        gather(&d.z, l, &mut o.z);
        if row {
            gather(&d.alpha, l, &mut o.alpha);
            gather(&d.alpha_dot, l, &mut o.alpha_dot);
            gather(&d.weight_norms, l, &mut o.weight_norms);
        }
        o.v1 = d.v1[l];
    }
}

/// A group's signals at one sample, per joint and lane: the state `x = (q,
/// q̇)` (rad, rad/s), `x1 − c` and `x_d` (rad), the torque `tau` (N·m).
pub(super) struct Signals<'a> {
    pub(super) x: (&'a [Lanes], &'a [Lanes]),
    pub(super) x1c: &'a [Lanes],
    pub(super) xd: &'a [Lanes],
    pub(super) tau: &'a [Lanes],
}
