//! The paper's controller on a fixed state sequence, shared word for word by
//! the no_std program (src/main.rs) and the std test that compares the two
//! builds (tests/tests/nostd.rs includes this file with `#[path]`): whatever
//! differs between their torques is the build of control and nn, not this code.
//!
//! Controller: Xia et al. 2019 §4 (models/xia2019-2link/paper-dcrbf.toml):
//! iBLF (48) with τ2 of (15), `k1 = [35, 6]` 1/s, `k2 = [65, 15]` N·m·s/rad,
//! `k_a = [1.1, 2.1]` rad, DCRBF (36) with levels `[−1, 1]`, `Δ = √2`, 2 × 16
//! nodes, `Q_γ = 10·I`, `θ_γ = 0.1`, `Ŵ(0) = 0`, adapted by the exact ZOH
//! of (50) every `DT`.
//!
//! States: the paper's reference `x_d = [sin(t/2), 2 cos(t/2)]` rad with a
//! tracking error that sweeps close to both barriers (`|x_1i| ≤ 1.08 < 1.1`,
//! `≤ 2.06 < 2.1`), so the barrier terms leave their polynomial range
//! (`ln_1p`), and velocities off the reference's. sin and cos come from
//! `libm` in both builds, so both see the same input bits.

use control::{Controller, DcrbfError, IblfController, IblfParams, Reference, StepError};

/// Controller period (s).
pub const DT: f64 = 1e-3;
/// Steps of the sequence (5 s at 1 kHz).
pub const STEPS: usize = 5000;
/// Joints.
pub const N: usize = 2;

/// The paper's controller (see the module doc).
///
/// # Errors
/// Never for these constants; a [`DcrbfError`] would name the bad value.
pub fn controller() -> Result<IblfController<nn::Dcrbf>, DcrbfError> {
    let params = IblfParams {
        k1: [35.0, 6.0].into(),
        k2: [65.0, 15.0].into(),
        ka: [1.1, 2.1].into(),
    };
    IblfController::dcrbf(params, &[-1.0, 1.0], core::f64::consts::SQRT_2, 10.0, 0.1)
}

/// The state at step `k`: `(x1, x2, x_d, ẋ_d, ẍ_d)`, each of length `N`.
pub fn state(k: usize) -> [[f64; N]; 5] {
    let t = k as f64 * DT;
    let (s, c) = (libm::sin(0.5 * t), libm::cos(0.5 * t));
    let xd = [s, 2.0 * c];
    let xd_dot = [0.5 * c, -s];
    let xd_ddot = [-0.25 * s, -0.5 * c];
    let e = [0.08 * libm::sin(7.0 * t), 0.06 * libm::cos(5.0 * t)];
    let e_dot = [0.56 * libm::cos(7.0 * t), -0.3 * libm::sin(5.0 * t)];
    let x1 = [xd[0] + e[0], xd[1] + e[1]];
    let x2 = [
        xd_dot[0] + e_dot[0] + 0.2 * libm::sin(11.0 * t),
        xd_dot[1] + e_dot[1] - 0.1 * libm::cos(13.0 * t),
    ];
    [x1, x2, xd, xd_dot, xd_ddot]
}

/// Runs the sequence: per step `compute` at [`state`], then `adapt(DT)`;
/// hands each step's torque to `each(k, τ)`. Allocation-free.
///
/// # Errors
/// The first [`StepError`] of a step (none for this sequence: every state is
/// inside the barrier).
pub fn run(
    ctrl: &mut IblfController<nn::Dcrbf>,
    mut each: impl FnMut(usize, &[f64; N]),
) -> Result<(), StepError> {
    let mut tau = [0.0; N];
    for k in 0..STEPS {
        let [x1, x2, xd, xd_dot, xd_ddot] = state(k);
        let r = Reference {
            xd: &xd,
            xd_dot: &xd_dot,
            xd_ddot: &xd_ddot,
        };
        ctrl.compute(&x1, &x2, &r, &mut tau)?;
        ctrl.adapt(DT);
        each(k, &tau);
    }
    Ok(())
}
