//! The C ABI's real-time calls allocate nothing once the controller is
//! created: the workspace's per-thread counting allocator around 2000
//! `nb_controller_step` + `nb_controller_adapt` calls on the paper scenario,
//! with the error paths (barrier, NaN, wrong `n`, NULL, aliasing, adapt
//! without a sample, bad weights, whose messages go to the fixed per-thread
//! buffer) and the diagnostics and weight reads and writes in between.

use std::ffi::CString;
use std::ptr;

use alloc_count::{CountingAllocator, count_allocations};
use neurobarrier_capi::*;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn step_adapt_and_their_errors_allocate_nothing() {
    let path = CString::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/xia2019-2link/paper-dcrbf.toml"
    ))
    .expect("path");
    let mut ctrl: *mut NbController = ptr::null_mut();
    // Creation allocates (and the counter sees it: the guard is live).
    let (status, created) =
        // SAFETY: a NUL-terminated path and a writable out pointer.
        count_allocations(|| unsafe { nb_controller_create_from_path(path.as_ptr(), &mut ctrl) });
    assert_eq!(status, NbStatus::Ok, "{}", last_message_string());
    assert!(
        created > 0,
        "creation must allocate: the counter is not armed"
    );

    // SAFETY: `ctrl` is the live handle created above.
    let n = unsafe { nb_controller_dof(ctrl) };
    // SAFETY: as above.
    let wlen = unsafe { nb_controller_weights_len(ctrl) };
    let mut q = vec![0.0; n];
    let mut dq = vec![0.0; n];
    let mut qd = vec![0.0; n];
    let mut dqd = vec![0.0; n];
    let mut ddqd = vec![0.0; n];
    let mut tau = vec![0.0; n];
    let mut w = vec![0.0; wlen];
    let mut bad_w = vec![0.0; wlen];
    bad_w[3] = f64::NAN;
    let mut diag = std::mem::MaybeUninit::<NbDiagnostics>::uninit();
    let mut ok = 0usize;
    let mut refused = 0usize;

    let ((), count) = count_allocations(|| {
        for k in 0..2000 {
            let t = k as f64 * 1e-3;
            qd[0] = t.mul_add(0.5, 0.0).sin();
            qd[1] = 2.0 * (0.5 * t).cos();
            dqd[0] = 0.5 * (0.5 * t).cos();
            dqd[1] = -(0.5 * t).sin();
            ddqd[0] = -0.25 * qd[0];
            ddqd[1] = -0.25 * qd[1];
            q[0] = qd[0] + 0.05 * (7.0 * t).cos();
            q[1] = qd[1] - 0.05 * (5.0 * t).sin().abs();
            dq[0] = dqd[0] + 0.1;
            dq[1] = dqd[1];
            match k % 100 {
                10 => q[0] = 1.1,       // at the barrier k_a,0
                20 => dq[1] = f64::NAN, // non-finite input
                30 => qd[1] = 2.2,      // reference past k_a,1 = 2.1
                _ => {}
            }
            // SAFETY: every array holds `n` doubles; `tau` does not overlap them.
            let s = unsafe {
                nb_controller_step(
                    ctrl,
                    q.as_ptr(),
                    dq.as_ptr(),
                    qd.as_ptr(),
                    dqd.as_ptr(),
                    ddqd.as_ptr(),
                    n,
                    tau.as_mut_ptr(),
                )
            };
            if s == NbStatus::Ok {
                ok += 1;
            } else {
                refused += 1;
            }
            // SAFETY: live handle.
            let a = unsafe { nb_controller_adapt(ctrl, 1e-3) };
            assert_eq!(a == NbStatus::Ok, s == NbStatus::Ok);
            if k % 50 == 0 {
                // SAFETY: live handle, writable out pointers of the stated lengths;
                // the deliberately wrong calls pass NULL or a wrong length.
                unsafe {
                    assert_eq!(
                        nb_controller_diagnostics(ctrl, diag.as_mut_ptr()),
                        NbStatus::Ok
                    );
                    assert_eq!(
                        nb_controller_get_weights(ctrl, w.as_mut_ptr(), wlen),
                        NbStatus::Ok
                    );
                    assert_eq!(
                        nb_controller_set_weights(ctrl, w.as_ptr(), wlen),
                        NbStatus::Ok
                    );
                    assert_eq!(
                        nb_controller_set_weights(ctrl, bad_w.as_ptr(), wlen),
                        NbStatus::NonFinite
                    );
                    assert_eq!(
                        nb_controller_get_weights(ctrl, w.as_mut_ptr(), wlen - 1),
                        NbStatus::Length
                    );
                    assert_eq!(
                        nb_controller_step(
                            ctrl,
                            q.as_ptr(),
                            dq.as_ptr(),
                            qd.as_ptr(),
                            dqd.as_ptr(),
                            ddqd.as_ptr(),
                            n + 1,
                            tau.as_mut_ptr()
                        ),
                        NbStatus::Length
                    );
                    assert_eq!(
                        nb_controller_step(
                            ctrl,
                            ptr::null(),
                            dq.as_ptr(),
                            qd.as_ptr(),
                            dqd.as_ptr(),
                            ddqd.as_ptr(),
                            n,
                            tau.as_mut_ptr()
                        ),
                        NbStatus::NullPointer
                    );
                    assert_eq!(
                        nb_controller_step(
                            ctrl,
                            q.as_ptr(),
                            dq.as_ptr(),
                            qd.as_ptr(),
                            dqd.as_ptr(),
                            ddqd.as_ptr(),
                            n,
                            q.as_mut_ptr()
                        ),
                        NbStatus::InvalidArgument
                    );
                    assert_eq!(nb_controller_adapt(ctrl, -1.0), NbStatus::InvalidArgument);
                    let _ = nb_last_error();
                }
            }
        }
    });
    assert_eq!(refused, 60, "three injected refusals per 100 samples");
    assert_eq!(ok, 1940);
    assert_eq!(count, 0, "the real-time calls allocated {count} times");
    // SAFETY: live handle, not used again.
    unsafe { nb_controller_destroy(ctrl) };
}
