//! The classical fourth-order Runge–Kutta step, generic over a
//! state-derivative closure, with preallocated stages.
//!
//! For `ẏ = f(t, y)` and step `h`:
//! `k1 = f(t, y)`, `k2 = f(t + h/2, y + h/2·k1)`, `k3 = f(t + h/2, y + h/2·k2)`,
//! `k4 = f(t + h, y + h·k3)`, `y ← y + h/6·(k1 + 2k2 + 2k3 + k4)`.
//! Local error `O(h⁵)`, global error `O(h⁴)`.

/// Stage buffers for [`Rk4::step`], sized once for a state of length `len`.
#[derive(Debug, Clone)]
pub struct Rk4 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    tmp: Vec<f64>,
}

impl Rk4 {
    /// Workspace for states of length `len` (allocates `5·len` values).
    pub fn new(len: usize) -> Self {
        let v = vec![0.0; len];
        Self {
            k1: v.clone(),
            k2: v.clone(),
            k3: v.clone(),
            k4: v.clone(),
            tmp: v,
        }
    }

    /// State length this workspace was sized for.
    pub fn len(&self) -> usize {
        self.k1.len()
    }

    /// True for a zero-length state.
    pub fn is_empty(&self) -> bool {
        self.k1.is_empty()
    }

    /// Advances `y` (length [`len`](Self::len)) from `t` to `t + h` in place.
    ///
    /// `f(t, y, dy)` must write `ẏ` into `dy`. Allocation-free.
    /// Panics if `y.len() != self.len()`.
    #[track_caller]
    pub fn step<F>(&mut self, mut f: F, t: f64, h: f64, y: &mut [f64])
    where
        F: FnMut(f64, &[f64], &mut [f64]),
    {
        assert_eq!(y.len(), self.k1.len(), "RK4 state length");
        let half = 0.5 * h;
        f(t, y, &mut self.k1);
        for ((tmp, y), k) in self.tmp.iter_mut().zip(y.iter()).zip(&self.k1) {
            *tmp = y + half * k;
        }
        f(t + half, &self.tmp, &mut self.k2);
        for ((tmp, y), k) in self.tmp.iter_mut().zip(y.iter()).zip(&self.k2) {
            *tmp = y + half * k;
        }
        f(t + half, &self.tmp, &mut self.k3);
        for ((tmp, y), k) in self.tmp.iter_mut().zip(y.iter()).zip(&self.k3) {
            *tmp = y + h * k;
        }
        f(t + h, &self.tmp, &mut self.k4);
        let sixth = h / 6.0;
        for (i, yi) in y.iter_mut().enumerate() {
            *yi += sixth * (self.k1[i] + 2.0 * self.k2[i] + 2.0 * self.k3[i] + self.k4[i]);
        }
    }
}

/// Plant steps of `dt` per controller period `period` (both s): `period/dt`
/// when it is an integer ≥ 1 (to 1e-9 relative), else `None`.
pub fn substeps(period: f64, dt: f64) -> Option<usize> {
    let ratio = period / dt;
    let k = ratio.round();
    (k >= 1.0 && (ratio - k).abs() <= 1e-9 * ratio.max(1.0)).then_some(k as usize)
}

/// RK4 steps a plant takes per `period` (s) at `dt` (s): [`substeps`] when
/// `period` is an integer multiple of `dt`, else the nearest integer ≥ 1
/// (`Plant::check_period` rejects such a period before a run).
pub fn steps_per_period(period: f64, dt: f64) -> usize {
    substeps(period, dt).unwrap_or_else(|| ((period / dt).round() as usize).max(1))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Integrates `f` from 0 to `t_end` with `steps` equal steps.
    fn integrate<F: FnMut(f64, &[f64], &mut [f64])>(
        mut f: F,
        y0: &[f64],
        t_end: f64,
        steps: usize,
    ) -> Vec<f64> {
        let mut y = y0.to_vec();
        let mut rk = Rk4::new(y.len());
        let h = t_end / steps as f64;
        for k in 0..steps {
            rk.step(&mut f, k as f64 * h, h, &mut y);
        }
        y
    }

    #[test]
    fn exponential_decay_matches_closed_form() {
        // ẏ = −2y, y(0) = 1 → y(t) = e^{−2t}.
        let y = integrate(|_, y, dy| dy[0] = -2.0 * y[0], &[1.0], 3.0, 3000);
        assert!((y[0] - (-6.0f64).exp()).abs() < 1e-13);
    }

    #[test]
    fn harmonic_oscillator_matches_closed_form() {
        // ẍ = −ω²x, x(0) = 1, ẋ(0) = 0 → x = cos ωt, ẋ = −ω sin ωt.
        let w = 3.0;
        let t = 10.0;
        let y = integrate(
            |_, y, dy| {
                dy[0] = y[1];
                dy[1] = -w * w * y[0];
            },
            &[1.0, 0.0],
            t,
            10_000,
        );
        assert!(
            (y[0] - (w * t).cos()).abs() < 1e-9,
            "{}",
            y[0] - (w * t).cos()
        );
        assert!((y[1] + w * (w * t).sin()).abs() < 3e-9);
    }

    #[test]
    fn time_dependent_forcing_matches_closed_form() {
        // ẏ = cos t − y, y(0) = 0 → y = (cos t + sin t − e^{−t})/2.
        let t = 5.0;
        let y = integrate(|t, y, dy| dy[0] = t.cos() - y[0], &[0.0], t, 500);
        let exact = (t.cos() + t.sin() - (-t).exp()) / 2.0;
        assert!((y[0] - exact).abs() < 1e-9);
    }

    #[test]
    fn global_error_is_fourth_order() {
        // Halving h must divide the error by ≈ 2⁴ = 16.
        let err = |steps| {
            let y = integrate(|t, y, dy| dy[0] = t.cos() - y[0], &[0.0], 5.0, steps);
            (y[0] - (5f64.cos() + 5f64.sin() - (-5f64).exp()) / 2.0).abs()
        };
        let (e1, e2) = (err(20), err(40));
        let ratio = e1 / e2;
        assert!((13.0..19.0).contains(&ratio), "ratio {ratio}");
    }
}
