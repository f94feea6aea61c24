//! What the groups of a batch evaluate once ([`super`]'s module doc): the
//! reference tape and the force tapes the groups share.

use std::sync::Arc;

use crate::batch::rigid_lanes::{ForceTape, LaneRigidBodyPlant};
use crate::reference::SinusoidReference;

/// `x_d`, `ẋ_d`, `ẍ_d` of one reference at every controller sample
/// `t_k = k·T` (`k ≤ periods`), evaluated once for all the groups of a
/// batch that follow it: the groups step the same samples, so each copies
/// the row its reference evaluation would give, bit for bit (the same
/// `eval_into` at the same `t_k`).
#[derive(Debug)]
pub(super) struct ReferenceTape {
    /// Per sample `k`, `[x_d; ẋ_d; ẍ_d]` (3n).
    rows: Vec<f64>,
    n: usize,
}

impl ReferenceTape {
    pub(super) fn new(
        reference: &SinusoidReference,
        n: usize,
        period: f64,
        periods: usize,
    ) -> Self {
        let mut rows = vec![0.0; 3 * n * (periods + 1)];
        for (k, row) in rows.chunks_exact_mut(3 * n).enumerate() {
            let (xd, rest) = row.split_at_mut(n);
            let (xd_dot, xd_ddot) = rest.split_at_mut(n);
            reference.eval_into(k as f64 * period, xd, xd_dot, xd_ddot);
        }
        Self { rows, n }
    }

    /// Sample `k`'s `(x_d, ẋ_d, ẍ_d)`, when the tape has it.
    pub(super) fn row(&self, k: usize) -> Option<(&[f64], &[f64], &[f64])> {
        let n = self.n;
        let row = self.rows.get(3 * n * k..3 * n * (k + 1))?;
        let (xd, rest) = row.split_at(n);
        let (xd_dot, xd_ddot) = rest.split_at(n);
        Some((xd, xd_dot, xd_ddot))
    }
}

/// The force tapes of a batch's groups ([`ForceTape`]): one per
/// deterministic force met, over the longest run, shared by every group
/// whose lanes have it (when the batch has two groups or more).
pub(super) struct ForceShare {
    pub(super) on: bool,
    pub(super) periods: usize,
    pub(super) tapes: Vec<Arc<ForceTape>>,
}

impl ForceShare {
    /// Shares lane 0's force of `p`, stepped at `period` and `dt` (s), with
    /// the groups before and after it.
    pub(super) fn attach(&mut self, p: &mut LaneRigidBodyPlant, period: f64, dt: f64) {
        if !self.on || p.disturbance_link().is_none() {
            return;
        }
        let force = p.force(0);
        let tape = match self.tapes.iter().find(|t| t.serves(force)) {
            Some(t) => Arc::clone(t),
            None => {
                let t = Arc::new(ForceTape::new(force, period, self.periods, dt));
                self.tapes.push(Arc::clone(&t));
                t
            }
        };
        p.share_force(tape);
    }
}
