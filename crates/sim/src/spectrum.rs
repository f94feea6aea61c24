//! Certified pruning of the post-processing's eigenvalue problems: the
//! bounds report's `λ_min(M)`, `λ_max(M)` and the stability indicator's
//! `λ_max(M⁻¹K)` are running extremes over every recorded state, and a
//! state whose eigenvalues provably cannot move the extreme need not be
//! solved.
//!
//! **The certificate.** A Cholesky factorisation that runs to completion
//! proves a symmetric matrix positive definite, at a fraction of the cost
//! of its eigenvalues. With `lo`, `hi` the extremes of `λ(M)` so far and
//! `t = tr M ≥ ‖M‖₂`: if `M − (lo + s t) I` and `(hi − s t) I − M` both
//! factor, every eigenvalue of `M` lies strictly inside `(lo, hi)` and the
//! state is skipped. For the indicator, with `b = best·(1 − s)`: if
//! `b M − K` and `b M + K` both factor (`K` symmetric), every generalised
//! eigenvalue of `K v = λ M v` has `|λ| < best`, so `λ_max(M⁻¹K) < best`
//! and the state cannot raise the running maximum. Otherwise the state is
//! solved exactly as before. Only states within the slack of an extreme
//! (near-ties) and the states that set a new extreme are solved; the pass
//! visits every sixteenth state first ([`visiting_order`]), so that the
//! extremes are nearly final before most states are met (on the unit
//! tests' trajectories 13 to 159 of 6000 states are solved).
//!
//! **Exactness.** The result is the one the exhaustive loop gives, bit for
//! bit: a skipped state's computed value could only have changed a running
//! `min`/`max` (or the `>` of the indicator's running maximum) if it lay at
//! or beyond the extreme, and the certificate excludes that with the
//! relative slack `s` = [`SLACK`] (1e-7). A Cholesky factorisation that
//! completes in floating point factors `H + E` with `‖E‖ ≲ n·ε·‖H‖`, and
//! the eigenvalue solvers err by `n·ε·‖M‖` (and `n·ε·κ(M)` relative for
//! `λ_max(M⁻¹K)`, the margin being `s·best·λ_min(M)` against rounding of
//! order `n·ε·(best‖M‖ + ‖K‖) ≤ 2n·ε·best·‖M‖`): the slack exceeds both
//! by more than two orders of magnitude for `κ(M) < 10⁶` (the arms here:
//! `κ(M)` of order 10²–10³). Non-finite matrices never certify (the
//! factorisation fails). Unit tests compare the pruned trackers with the
//! exhaustive loop on trajectories of the 2-link arm and the Panda.

use control::batch::{LANES, Lanes, Mask};
use nalgebra::DMatrix;

/// The relative slack of every certificate (module doc).
pub(crate) const SLACK: f64 = 1e-7;

/// The stride of [`visiting_order`].
const STRIDE: usize = 16;

/// The order in which a pass visits `len` recorded states: every
/// [`STRIDE`]-th state first, then the rest. The first sweep, a sixteenth of
/// the states spread over the whole run, finds extremes close to the final
/// ones, so that the second certifies nearly every state; an in-order pass
/// solves every state of the opening transient, where the extremes grow.
/// Both trackers give the in-order result whatever the order (min/max, and
/// the scan's tie rule).
pub(crate) fn visiting_order(len: usize) -> impl Iterator<Item = usize> {
    (0..len)
        .step_by(STRIDE)
        .chain((0..len).filter(|i| i % STRIDE != 0))
}

/// Whether the lower triangle of `h` (n × n) is positive definite: an
/// in-place Cholesky factorisation (destroys `h`) that completes with
/// positive, finite pivots.
pub(crate) fn factors(h: &mut DMatrix<f64>) -> bool {
    let n = h.nrows();
    // right-looking, on contiguous column slices (column-major storage):
    // column j of L, then the trailing lower triangle updated by it
    let a = h.as_mut_slice();
    for j in 0..n {
        let (head, tail) = a.split_at_mut((j + 1) * n);
        let col = &mut head[j * n..];
        let d = col[j];
        if !(d > 0.0 && d.is_finite()) {
            return false;
        }
        let d = d.sqrt();
        col[j] = d;
        for x in &mut col[j + 1..] {
            *x /= d;
        }
        for (k, dst) in tail.chunks_exact_mut(n).enumerate() {
            let k = j + 1 + k;
            let lkj = col[k];
            for (x, l) in dst[k..].iter_mut().zip(&col[k..]) {
                *x -= l * lkj;
            }
        }
    }
    true
}

/// `Σ |M_ii|` (≥ `‖M‖₂` for a positive semidefinite `M`), the scale of the
/// slack.
pub(crate) fn trace_abs(m: &DMatrix<f64>) -> f64 {
    (0..m.nrows()).map(|i| m[(i, i)].abs()).sum()
}

/// [`trace_abs`] of each lane's matrix (`m`: n × n column-major per lane,
/// entry `(i, j)` at `i + n·j`), summed in the same order.
pub(crate) fn trace_abs_lanes(m: &[Lanes], n: usize) -> Lanes {
    let mut tr = [0.0; LANES];
    for i in 0..n {
        for (t, x) in tr.iter_mut().zip(m[i + n * i]) {
            *t += x.abs();
        }
    }
    tr
}

/// [`factors`] on four lanes at once (`h`: n × n column-major per lane,
/// destroyed): per lane, whether its lower triangle is positive definite.
/// The same operations in the same order as [`factors`], so each lane's
/// answer is [`factors`]'s on that lane's matrix; a lane that fails keeps
/// being computed (its values unused).
pub(crate) fn factors_lanes(h: &mut [Lanes], n: usize) -> Mask {
    let mut ok = [true; LANES];
    for j in 0..n {
        let (head, tail) = h.split_at_mut((j + 1) * n);
        let col = &mut head[j * n..];
        let mut d = col[j];
        for l in 0..LANES {
            ok[l] &= d[l] > 0.0 && d[l].is_finite();
            // a failed lane continues on 1 (no NaN spreads to the others:
            // the lanes never mix)
            d[l] = if ok[l] { d[l].sqrt() } else { 1.0 };
        }
        col[j] = d;
        for x in &mut col[j + 1..] {
            for l in 0..LANES {
                x[l] /= d[l];
            }
        }
        for (k, dst) in tail.chunks_exact_mut(n).enumerate() {
            let k = j + 1 + k;
            let lkj = col[k];
            for (x, c) in dst[k..].iter_mut().zip(&col[k..]) {
                for l in 0..LANES {
                    x[l] -= c[l] * lkj[l];
                }
            }
        }
    }
    ok
}

/// The joint certificate of [`crate::stability::Pass`] over four lanes'
/// mass matrices `m` (n × n column-major per lane, symmetric): per lane
/// `l` with `on[l]`, whether `λ_max(M) < upper[l]` (Gershgorin's bound on
/// the lower triangle mirrored, else `upper·I − M ≻ 0`; the first mask)
/// and, besides, `M − diag(shift[·][l]) ≻ 0` (the second), the tests and
/// arithmetic of [`SpectrumRange::upper_holds`] and [`factors_shifted`]
/// lane by lane. `buf` is n² lanes of work.
pub(crate) fn certify_lanes(
    m: &[Lanes],
    n: usize,
    shift: &[Lanes],
    upper: Lanes,
    on: Mask,
    buf: &mut [Lanes],
) -> (Mask, Mask) {
    let mut up = [false; LANES];
    let mut gersh = [f64::NEG_INFINITY; LANES];
    for i in 0..n {
        let mut off = [0.0; LANES];
        for j in (0..n).filter(|&j| j != i) {
            let x = m[i.max(j) + n * i.min(j)];
            for l in 0..LANES {
                off[l] += x[l].abs();
            }
        }
        for l in 0..LANES {
            gersh[l] = gersh[l].max(m[i + n * i][l] + off[l]);
        }
    }
    for l in 0..LANES {
        up[l] = on[l] && gersh[l] < upper[l];
    }
    if (0..LANES).any(|l| on[l] && !up[l]) {
        for (b, x) in buf.iter_mut().zip(m) {
            *b = x.map(|x| -x);
        }
        for i in 0..n {
            for l in 0..LANES {
                buf[i + n * i][l] += upper[l];
            }
        }
        let f = factors_lanes(buf, n);
        for l in 0..LANES {
            up[l] |= on[l] && f[l];
        }
    }
    if !up.contains(&true) {
        return (up, up);
    }
    let f = factors_shifted_lanes(m, n, |i| shift[i], buf);
    (up, std::array::from_fn(|l| up[l] && f[l]))
}

/// Per lane, whether `M − diag(shift(i))` is positive definite ([`factors_shifted`]'s
/// arithmetic lane by lane; `m` n × n column-major per lane, `buf` n² lanes of work).
pub(crate) fn factors_shifted_lanes(
    m: &[Lanes],
    n: usize,
    shift: impl Fn(usize) -> Lanes,
    buf: &mut [Lanes],
) -> Mask {
    buf.copy_from_slice(m);
    for i in 0..n {
        let d = shift(i);
        for l in 0..LANES {
            buf[i + n * i][l] -= d[l];
        }
    }
    factors_lanes(buf, n)
}

/// Whether `M − diag(d) ≻ 0` (lower triangle; `buf` n × n work).
pub(crate) fn factors_shifted(m: &DMatrix<f64>, d: &[f64], buf: &mut DMatrix<f64>) -> bool {
    if buf.shape() != m.shape() || d.len() != m.nrows() {
        return false;
    }
    buf.copy_from(m);
    for (i, d) in d.iter().enumerate() {
        buf[(i, i)] -= d;
    }
    factors(buf)
}

/// `λ_min` and `λ_max` of a symmetric `M` over a sequence of states, as the
/// exhaustive `min`/`max` over `M.symmetric_eigenvalues()` gives them, with
/// the states that cannot change them skipped (module doc).
#[derive(Debug)]
pub(crate) struct SpectrumRange {
    lo: f64,
    hi: f64,
    buf: DMatrix<f64>,
    /// Solve every state (the reference the tests compare with).
    exhaustive: bool,
    /// States solved.
    pub(crate) solved: usize,
    /// States visited.
    pub(crate) visited: usize,
}

impl SpectrumRange {
    /// No state yet: `(+∞, −∞)`.
    pub(crate) fn new() -> Self {
        Self {
            lo: f64::INFINITY,
            hi: f64::NEG_INFINITY,
            buf: DMatrix::zeros(0, 0),
            exhaustive: false,
            solved: 0,
            visited: 0,
        }
    }

    /// As [`SpectrumRange::new`], solving every state.
    #[cfg(test)]
    pub(crate) fn exhaustive() -> Self {
        Self {
            exhaustive: true,
            ..Self::new()
        }
    }

    /// `lo + s·tr`, the shift whose `M − shift·I ≻ 0` certifies the lower
    /// side, once both extremes exist, for `tr = Σ |M_ii|` (as
    /// [`trace_abs`] sums it).
    pub(crate) fn lower_shift_at(&self, tr: f64) -> Option<f64> {
        (!self.exhaustive && self.lo.is_finite() && self.hi.is_finite())
            .then_some(self.lo + SLACK * tr)
    }

    /// `hi − s·tr`, below which `λ_max(M)` certifies the upper side, for
    /// `tr = Σ |M_ii|`.
    pub(crate) fn upper_bound_at(&self, tr: f64) -> f64 {
        self.hi - SLACK * tr
    }

    /// Whether `λ_max(M) < b` provably, for the bound `b` =
    /// [`upper_bound_at`](Self::upper_bound_at)`(Σ |M_ii|)` (`hi − s·tr M`):
    /// Gershgorin's bound on the lower triangle mirrored, else `b I − M ≻ 0`.
    pub(crate) fn upper_holds(&mut self, m: &DMatrix<f64>, b: f64) -> bool {
        let n = m.nrows();
        let gershgorin = (0..n)
            .map(|i| {
                m[(i, i)]
                    + (0..n)
                        .filter(|&j| j != i)
                        .map(|j| m[(i.max(j), i.min(j))].abs())
                        .sum::<f64>()
            })
            .fold(f64::NEG_INFINITY, f64::max);
        if gershgorin < b {
            return true;
        }
        self.fit(m);
        self.buf.copy_from(m);
        self.buf.neg_mut();
        for i in 0..n {
            self.buf[(i, i)] += b;
        }
        factors(&mut self.buf)
    }

    fn fit(&mut self, m: &DMatrix<f64>) {
        if self.buf.shape() != m.shape() {
            self.buf = DMatrix::zeros(m.nrows(), m.ncols());
        }
    }

    /// Whether every eigenvalue of `m` lies strictly inside `(lo, hi)`.
    fn inside(&mut self, m: &DMatrix<f64>) -> bool {
        let tr = trace_abs(m);
        let Some(a) = self.lower_shift_at(tr) else {
            return false;
        };
        if !self.upper_holds(m, self.upper_bound_at(tr)) {
            return false;
        }
        self.fit(m);
        self.buf.copy_from(m);
        for i in 0..m.nrows() {
            self.buf[(i, i)] -= a;
        }
        factors(&mut self.buf)
    }

    /// A state certified by the caller (as [`SpectrumRange::visit`] would
    /// have skipped it).
    pub(crate) fn skipped(&mut self) {
        self.visited += 1;
    }

    /// One state's `M` (n × n, symmetric).
    pub(crate) fn visit(&mut self, m: &DMatrix<f64>) {
        self.visited += 1;
        if self.inside(m) {
            return;
        }
        let eig = m.symmetric_eigenvalues();
        self.lo = self.lo.min(eig.min());
        self.hi = self.hi.max(eig.max());
        self.solved += 1;
    }

    /// `(λ_min, λ_max)` over the states visited (kg·m²).
    pub(crate) fn range(&self) -> (f64, f64) {
        (self.lo, self.hi)
    }
}

/// Whether `λ_max(M⁻¹K) < best` (1/s) provably, as the solver would
/// compute it, for `K` symmetric (module doc); `buf` is an n × n work
/// matrix. `psd`: `K` is known positive semidefinite, so `b M + K` is
/// definite whenever `b M − K` is and only the latter is factored.
pub(crate) fn gain_below(
    m: &DMatrix<f64>,
    k: &DMatrix<f64>,
    best: f64,
    buf: &mut DMatrix<f64>,
    psd: bool,
) -> bool {
    if !(best.is_finite() && best > 0.0) || buf.shape() != m.shape() {
        return false;
    }
    let b = best * (1.0 - SLACK);
    let n = m.nrows();
    let signs: &[f64] = if psd { &[-1.0] } else { &[-1.0, 1.0] };
    for &sign in signs {
        for j in 0..n {
            for i in j..n {
                buf[(i, j)] = b * m[(i, j)] + sign * k[(i, j)];
            }
        }
        if !factors(buf) {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use std::path::PathBuf;
    use std::sync::Arc;

    use rand::{Rng, SeedableRng};
    use robot_model::{Data, LoadOptions, Model};

    use super::*;
    use crate::stability::{Scan, VelocityGain};

    fn model(rel: &str) -> Model {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../models")
            .join(rel);
        Model::from_urdf_file(&p, &LoadOptions::default()).unwrap()
    }

    /// `M(q)` along a smooth multi-sine trajectory of `rows` states, one
    /// every `dt` s (as trace rows), with a few jumps (restarts of a run).
    fn trajectory(m: &Model, rows: usize, dt: f64, seed: u64) -> Vec<DMatrix<f64>> {
        let n = m.nv();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let amp: Vec<f64> = (0..n).map(|_| rng.random_range(0.2..1.2)).collect();
        let w: Vec<f64> = (0..n).map(|_| rng.random_range(0.5..3.0)).collect();
        let ph: Vec<f64> = (0..n).map(|_| rng.random_range(0.0..6.3)).collect();
        let mut data = Data::new(m);
        let mut q = vec![0.0; n];
        (0..rows)
            .map(|r| {
                // a jump every 1500 rows
                let t = r as f64 * dt + (r / 1500) as f64 * 7.3;
                for i in 0..n {
                    q[i] = amp[i] * (w[i] * t + ph[i]).sin();
                }
                robot_model::crba(m, &mut data, &q).clone()
            })
            .collect()
    }

    fn range_matches_the_exhaustive_loop(rel: &str, dt: f64) -> (usize, usize) {
        let m = model(rel);
        let ms = trajectory(&m, 6000, dt, 7);
        let (mut pruned, mut all) = (SpectrumRange::new(), SpectrumRange::exhaustive());
        for x in &ms {
            all.visit(x);
        }
        for r in visiting_order(ms.len()) {
            pruned.visit(&ms[r]);
        }
        // the definition, written out
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for x in &ms {
            let e = x.symmetric_eigenvalues();
            lo = lo.min(e.min());
            hi = hi.max(e.max());
        }
        assert_eq!(all.range(), (lo, hi));
        assert_eq!(pruned.range().0.to_bits(), lo.to_bits(), "{rel}: λ_min");
        assert_eq!(pruned.range().1.to_bits(), hi.to_bits(), "{rel}: λ_max");
        (pruned.solved, pruned.visited)
    }

    #[test]
    fn the_pruned_mass_matrix_range_is_the_exhaustive_one_bit_for_bit() {
        let (s2, v2) = range_matches_the_exhaustive_loop("xia2019-2link/xia2019-2link.urdf", 0.01);
        let (s7, v7) = range_matches_the_exhaustive_loop("panda/panda.urdf", 0.001);
        // the certificate is what saves the work: on these smooth
        // trajectories nearly every state is certified (measured: 35 and
        // 159 of 6000 solved)
        assert!(s2 * 20 < v2, "2-link: {s2} of {v2} solved");
        assert!(s7 * 20 < v7, "panda: {s7} of {v7} solved");
    }

    /// A non-uniform diagonal gain, as `k2` is per joint: `k·(1 + 0.3 i)`.
    fn diag_gain(n: usize, k: f64) -> VelocityGain {
        VelocityGain {
            form: "diag(k2)".into(),
            direct: (0..n).map(|i| k * (1.0 + 0.3 * i as f64)).collect(),
            scaled: None,
        }
    }

    fn scan_matches_the_exhaustive_scan(rel: &str, dt: f64, k: f64) -> (usize, usize) {
        let m = model(rel);
        let n = m.nv();
        let ms = trajectory(&m, 6000, dt, 11);
        let gain = || diag_gain(n, k);
        let (mut pruned, mut all) = (Scan::new(gain()), Scan::exhaustive(gain()));
        let q = vec![0.0; n];
        for (r, x) in ms.iter().enumerate() {
            all.visit(x, &q, r as f64 * dt, r);
        }
        // the pruned scan visits out of order, as the model pass does
        for r in visiting_order(ms.len()) {
            pruned.visit(&ms[r], &q, r as f64 * dt, r);
        }
        let (a, b) = (pruned.best.unwrap(), all.best.unwrap());
        assert_eq!(a.0.to_bits(), b.0.to_bits(), "{rel}: λ_max");
        assert_eq!(a.1.to_bits(), b.1.to_bits(), "{rel}: its time");
        assert_eq!(pruned.failed, all.failed);
        assert_eq!(all.solved, ms.len());
        (pruned.solved, ms.len())
    }

    #[test]
    fn the_pruned_stability_scan_is_the_exhaustive_one_bit_for_bit() {
        let (s2, v2) =
            scan_matches_the_exhaustive_scan("xia2019-2link/xia2019-2link.urdf", 0.01, 50.0);
        let (s7, v7) = scan_matches_the_exhaustive_scan("panda/panda.urdf", 0.001, 20.0);
        // measured: 13 and 45 of 6000 solved
        assert!(s2 * 20 < v2, "2-link: {s2} of {v2} solved");
        assert!(s7 * 20 < v7, "panda: {s7} of {v7} solved");
    }

    #[test]
    fn the_joint_pass_is_the_exhaustive_one_bit_for_bit() {
        use crate::stability::Pass;
        for (rel, dt, k) in [
            ("xia2019-2link/xia2019-2link.urdf", 0.01, 50.0),
            ("panda/panda.urdf", 0.001, 20.0),
        ] {
            let m = model(rel);
            let n = m.nv();
            let ms = trajectory(&m, 6000, dt, 23);
            let gain = || diag_gain(n, k);
            let (mut scan, mut all) = (Scan::new(gain()), Scan::exhaustive(gain()));
            let (mut range, mut every) = (SpectrumRange::new(), SpectrumRange::exhaustive());
            let q = vec![0.0; n];
            for (r, x) in ms.iter().enumerate() {
                all.visit(x, &q, r as f64 * dt, r);
                every.visit(x);
            }
            let mut pass = Pass::new(n);
            for r in visiting_order(ms.len()) {
                pass.visit(&mut range, Some(&mut scan), &ms[r], &q, r as f64 * dt, r);
            }
            let (a, b) = (scan.best.unwrap(), all.best.unwrap());
            assert_eq!(
                (a.0.to_bits(), a.1.to_bits()),
                (b.0.to_bits(), b.1.to_bits()),
                "{rel}"
            );
            let (x, y) = (range.range(), every.range());
            assert_eq!(
                (x.0.to_bits(), x.1.to_bits()),
                (y.0.to_bits(), y.1.to_bits()),
                "{rel}"
            );
            assert_eq!(range.visited, ms.len());
            assert!(
                range.solved * 20 < ms.len(),
                "{rel}: {} solved",
                range.solved
            );
        }
    }

    #[test]
    fn of_equal_maxima_out_of_order_the_earliest_is_kept() {
        // a run that holds still: the same state at rows 3, 16 and 40
        let m = model("xia2019-2link/xia2019-2link.urdf");
        let mut ms = trajectory(&m, 64, 0.01, 5);
        let top = DMatrix::from_row_slice(2, 2, &[0.05, 0.0, 0.0, 0.05]);
        for r in [3, 16, 40] {
            ms[r] = top.clone();
        }
        let gain = || VelocityGain {
            form: "diag(k2)".into(),
            direct: vec![40.0, 40.0],
            scaled: None,
        };
        let (mut pruned, mut all) = (Scan::new(gain()), Scan::exhaustive(gain()));
        let q = [0.0, 0.0];
        for (r, x) in ms.iter().enumerate() {
            all.visit(x, &q, r as f64, r);
        }
        for r in visiting_order(ms.len()) {
            pruned.visit(&ms[r], &q, r as f64, r);
        }
        // λ_max(M⁻¹K) = 40/0.05 = 800 1/s, first reached at row 3
        let b = all.best.unwrap();
        assert!((b.0 - 800.0).abs() < 1e-9 && b.1 == 3.0, "{b:?}");
        assert_eq!(pruned.best, all.best);
    }

    #[test]
    fn a_non_symmetric_gain_is_never_certified_and_a_state_dependent_one_is_exact() {
        let m = Arc::new(model("xia2019-2link/xia2019-2link.urdf"));
        let mut ms = trajectory(&m, 600, 0.01, 3);
        ms[150].fill(f64::NAN);
        let gain = |v: [f64; 2]| VelocityGain {
            form: "M̂(q)·diag(kd)".into(),
            direct: vec![0.0; 2],
            scaled: Some((Arc::clone(&m), v.to_vec())),
        };
        let q = [0.1, -0.2];
        // M̂·diag(30, 45) is not symmetric: the complex-eigenvalue path,
        // never certified; M̂·diag(30, 30) is: certified, and exact
        for (v, all_solved) in [([30.0, 45.0], true), ([30.0, 30.0], false)] {
            let (mut scan, mut all) = (Scan::new(gain(v)), Scan::exhaustive(gain(v)));
            for (r, x) in ms.iter().enumerate() {
                all.visit(x, &q, r as f64, r);
            }
            for r in visiting_order(ms.len()) {
                scan.visit(&ms[r], &q, r as f64, r);
            }
            assert_eq!(
                scan.solved == all.solved,
                all_solved,
                "{v:?}: {}",
                scan.solved
            );
            assert_eq!(scan.failed, 1, "the NaN state");
            assert_eq!(all.failed, 1);
            let (a, b) = (scan.best.unwrap(), all.best.unwrap());
            assert_eq!(
                (a.0.to_bits(), a.1.to_bits()),
                (b.0.to_bits(), b.1.to_bits())
            );
        }
        // a NaN state never certifies, and f64::min/max pass over its NaN
        // eigenvalues as in the exhaustive loop
        let (mut range, mut all) = (SpectrumRange::new(), SpectrumRange::exhaustive());
        for x in &ms {
            range.visit(x);
            all.visit(x);
        }
        assert_eq!(range.range(), all.range());
        assert!(range.range().0.is_finite());
    }

    #[test]
    fn the_factorisation_agrees_with_the_spectrum_on_random_matrices() {
        // A = Q diag(λ) Qᵀ with Q from a QR of a random matrix, λ of either
        // sign (|λ| ≥ 0.05): definite iff λ_min > 0
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
        for case in 0..400 {
            let n = 1 + case % 7;
            let g = DMatrix::from_fn(n, n, |_, _| rng.random_range(-1.0..1.0));
            let q = g.qr().q();
            let lam: Vec<f64> = (0..n)
                .map(|_| {
                    let x: f64 = rng.random_range(0.05..3.0);
                    if rng.random_range(0.0..1.0) < 0.15 {
                        -x
                    } else {
                        x
                    }
                })
                .collect();
            let a = &q
                * DMatrix::from_diagonal(&nalgebra::DVector::from_vec(lam.clone()))
                * q.transpose();
            let mut h = a.clone();
            let definite = lam.iter().all(|&l| l > 0.0);
            assert_eq!(factors(&mut h), definite, "case {case}: λ = {lam:?}");
        }
    }

    /// Four matrices (n × n) into lanes, column-major.
    fn to_lanes(ms: [&DMatrix<f64>; LANES]) -> Vec<Lanes> {
        let n = ms[0].nrows();
        (0..n * n)
            .map(|k| std::array::from_fn(|l| ms[l].as_slice()[k]))
            .collect()
    }

    #[test]
    fn the_lane_factorisation_and_certificate_are_the_scalar_ones_lane_by_lane() {
        // random symmetric matrices of either definiteness (as above), four
        // per case, one of them sometimes NaN
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(29);
        let mut definite = 0;
        for case in 0..200 {
            let n = 1 + case % 7;
            let mut ms: Vec<DMatrix<f64>> = (0..LANES)
                .map(|_| {
                    let g = DMatrix::from_fn(n, n, |_, _| rng.random_range(-1.0..1.0));
                    let q = g.qr().q();
                    let lam = nalgebra::DVector::from_fn(n, |_, _| {
                        let x: f64 = rng.random_range(0.05..3.0);
                        if rng.random_range(0.0..1.0) < 0.15 {
                            -x
                        } else {
                            x
                        }
                    });
                    &q * DMatrix::from_diagonal(&lam) * q.transpose()
                })
                .collect();
            if case % 5 == 0 {
                ms[case % LANES][(n - 1, 0)] = f64::NAN;
            }
            let lanes = to_lanes(std::array::from_fn(|l| &ms[l]));
            let mut h = lanes.clone();
            let got = factors_lanes(&mut h, n);
            for l in 0..LANES {
                let want = factors(&mut ms[l].clone());
                definite += usize::from(want);
                assert_eq!(got[l], want, "case {case}, lane {l}");
            }
            // the joint certificate at random bounds against its scalar parts
            // the bound a range of maximum `hi` asks for (upper_bound_at)
            let his: Lanes = std::array::from_fn(|_| rng.random_range(0.5..4.0));
            let tr = trace_abs_lanes(&lanes, n);
            for l in 0..LANES {
                assert_eq!(tr[l].to_bits(), trace_abs(&ms[l]).to_bits());
            }
            let upper: Lanes = std::array::from_fn(|l| his[l] - SLACK * tr[l]);
            let shift: Vec<Lanes> = (0..n)
                .map(|_| std::array::from_fn(|_| rng.random_range(-3.0..0.5)))
                .collect();
            let on: Mask = std::array::from_fn(|l| l != case % LANES || case % 3 != 0);
            let mut buf = vec![[0.0; LANES]; n * n];
            let (up, got) = certify_lanes(&lanes, n, &shift, upper, on, &mut buf);
            for l in 0..LANES {
                let m = &ms[l];
                let mut range = SpectrumRange::new();
                range.hi = his[l];
                range.lo = 0.0;
                let d: Vec<f64> = shift.iter().map(|x| x[l]).collect();
                let mut b = DMatrix::zeros(n, n);
                let holds = on[l] && range.upper_holds(m, range.upper_bound_at(trace_abs(m)));
                assert_eq!(up[l], holds, "case {case}, lane {l}: upper side");
                let want = holds && factors_shifted(m, &d, &mut b);
                assert_eq!(got[l], want, "case {case}, lane {l}: certificate");
            }
        }
        assert!(
            (200..700).contains(&definite),
            "{definite} definite of 800: both outcomes tested"
        );
    }

    #[test]
    fn the_lane_pass_is_the_exhaustive_one_bit_for_bit() {
        use crate::run::indicator::{LaneWork, PassState, visit_lanes};
        for (rel, dt, k, rows) in [
            (
                "xia2019-2link/xia2019-2link.urdf",
                0.01,
                50.0,
                [3000, 2999, 1700, 1],
            ),
            ("panda/panda.urdf", 0.001, 20.0, [3000, 3000, 2100, 16]),
        ] {
            let m = model(rel);
            let n = m.nv();
            // four runs of different lengths (one stopped at once)
            let trajs: Vec<Vec<DMatrix<f64>>> = (0..LANES)
                .map(|l| trajectory(&m, rows[l], dt, 31 + l as u64))
                .collect();
            let gain = || diag_gain(n, k);
            let q = vec![0.0; n];
            let mut passes: Vec<PassState> = (0..LANES)
                .map(|_| PassState::new(Some(Scan::new(gain())), n))
                .collect();
            let mut w = LaneWork::new(n);
            let longest = rows.iter().copied().max().unwrap();
            for i in visiting_order(longest) {
                let ms = to_lanes(std::array::from_fn(|l| {
                    trajs[l].get(i).unwrap_or(&trajs[l][0])
                }));
                let mut at: [Option<(&mut PassState, &[f64], f64)>; LANES] =
                    std::array::from_fn(|_| None);
                for (l, (a, p)) in at.iter_mut().zip(passes.iter_mut()).enumerate() {
                    if i < rows[l] {
                        *a = Some((p, &q, i as f64 * dt));
                    }
                }
                visit_lanes(&mut at, i, &ms, &mut w);
            }
            let total: usize = rows.iter().sum();
            assert!(
                w.certified * 4 > total * 3,
                "{rel}: {} of {total} states certified over the lanes",
                w.certified
            );
            for (l, p) in passes.iter().enumerate() {
                let (mut scan, mut range) = (Scan::exhaustive(gain()), SpectrumRange::exhaustive());
                for (r, x) in trajs[l].iter().enumerate() {
                    scan.visit(x, &q, r as f64 * dt, r);
                    range.visit(x);
                }
                let ((lo, hi), best) = p.results();
                let (x, y) = (range.range(), scan.best.unwrap());
                let b = best.unwrap();
                assert_eq!(
                    (lo.to_bits(), hi.to_bits(), b.0.to_bits(), b.1.to_bits()),
                    (x.0.to_bits(), x.1.to_bits(), y.0.to_bits(), y.1.to_bits()),
                    "{rel}, lane {l}"
                );
            }
        }
    }

    #[test]
    fn the_factorisation_decides_definiteness() {
        let mut a = DMatrix::from_row_slice(2, 2, &[2.0, 9.0, 1.0, 3.0]);
        assert!(
            factors(&mut a),
            "[[2, 1], [1, 3]] (lower triangle) is definite"
        );
        let mut b = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 2.0, 1.0]);
        assert!(!factors(&mut b), "[[1, 2], [2, 1]] has eigenvalue −1");
        let mut c = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, f64::NAN]);
        assert!(!factors(&mut c));
        // semidefinite is not definite
        let mut d = DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 1.0]);
        assert!(!factors(&mut d));
    }
}
