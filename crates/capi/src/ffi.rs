//! The `extern "C"` functions of `neurobarrier.h`. Each checks its pointers
//! (NULL, alignment, overlap of the output with the inputs) and lengths,
//! turns them into slices, and runs the body of [`crate::handle`] inside
//! [`guard`] (`catch_unwind`), so no panic crosses into C.
//!
//! Units everywhere: rad, rad/s, rad/s², N·m, s. Joint order: the scenario
//! robot model's (`nb_controller_joint_name`). Lengths count joints (or
//! weights), never bytes.

use std::ffi::{CStr, c_char};
use std::path::Path;

use crate::handle::NbController;
use crate::status::{NbStatus, fail, guard, last_message};

/// The last successful step's quantities, as views into the controller's
/// own memory (no copy). Every pointer is valid until the next
/// `nb_controller_step`, `nb_controller_reset` or `nb_controller_destroy`
/// on the same controller; per-joint arrays have `n` entries, in the
/// scenario model's joint order.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct NbDiagnostics {
    /// Number of joints `n`.
    pub n: usize,
    /// True when the values come from a successful step (false after
    /// create, reset or a refused step: the values are then those of the
    /// last successful step, or zeros).
    pub valid: bool,
    /// First-step Lyapunov function `V1` (the iBLF (7) for `iblf`; law-specific otherwise).
    pub v1: f64,
    /// Tracking error `e = q − q_d` (rad), `n`.
    pub e: *const f64,
    /// `z = q̇ − α` (rad/s), `n`.
    pub z: *const f64,
    /// Virtual control `α` (rad/s), `n`.
    pub alpha: *const f64,
    /// `α̇` (rad/s²), `n`.
    pub alpha_dot: *const f64,
    /// Network torque `τ1 = −Ŵᵀ S(Z)` (N·m), `n` (zeros without a network).
    pub tau1: *const f64,
    /// Feedback torque `τ2` (N·m), `n`.
    pub tau2: *const f64,
    /// `‖Ŵ_γ‖` per output γ at the step, `n`.
    pub weight_norms: *const f64,
    /// Network input `Z` (after input scaling), `nn_input_len` = `4n` (0 without a network).
    pub nn_input: *const f64,
    /// Length of `nn_input`.
    pub nn_input_len: usize,
    /// The law's own quantities, name-major: quantity `k`
    /// (`nb_controller_extra_name(ctrl, k)`) of joint `i` at `k·n + i`.
    pub extra: *const f64,
    /// Number of the law's own quantities (`extra` has `extra_count·n` entries).
    pub extra_count: usize,
}

/// `p` as a `&str`, or the status for NULL / non-UTF-8 (`what` names the argument).
///
/// # Safety
/// `p` is NULL or points at a NUL-terminated string alive for `'a`.
unsafe fn str_arg<'a>(p: *const c_char, what: &str) -> Result<&'a str, NbStatus> {
    if p.is_null() {
        return Err(fail(NbStatus::NullPointer, format_args!("{what} is NULL")));
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    let c = unsafe { CStr::from_ptr(p) };
    c.to_str()
        .map_err(|e| fail(NbStatus::Utf8, format_args!("{what} is not UTF-8: {e}")))
}

/// `p` as a slice of `len` doubles, after the NULL and alignment checks.
///
/// # Safety
/// `p` is NULL or points at `len` readable doubles alive for `'a`.
unsafe fn in_slice<'a>(p: *const f64, len: usize, what: &str) -> Result<&'a [f64], NbStatus> {
    if p.is_null() {
        return Err(fail(NbStatus::NullPointer, format_args!("{what} is NULL")));
    }
    if !p.is_aligned() {
        return Err(fail(
            NbStatus::InvalidArgument,
            format_args!("{what} is not aligned for double"),
        ));
    }
    // SAFETY: non-NULL, aligned, and `len` readable doubles by the contract.
    Ok(unsafe { std::slice::from_raw_parts(p, len) })
}

/// The controller behind a handle (`Err` for NULL or a poisoned one).
///
/// # Safety
/// `ctrl` is NULL or a live handle from `nb_controller_create_*`.
unsafe fn handle<'a>(ctrl: *mut NbController) -> Result<&'a mut NbController, NbStatus> {
    // SAFETY: NULL or a live, exclusively used handle by the contract.
    let Some(c) = (unsafe { ctrl.as_mut() }) else {
        return Err(fail(NbStatus::NullPointer, format_args!("ctrl is NULL")));
    };
    if c.poisoned {
        return Err(fail(
            NbStatus::Panic,
            format_args!("the controller is poisoned by an earlier panic; reset or destroy it"),
        ));
    }
    Ok(c)
}

/// The controller behind a handle, shared (`Err` for NULL or a poisoned one).
///
/// # Safety
/// `ctrl` is NULL or a live handle from `nb_controller_create_*`.
unsafe fn handle_ref<'a>(ctrl: *const NbController) -> Result<&'a NbController, NbStatus> {
    // SAFETY: NULL or a live handle by the contract; only read.
    let Some(c) = (unsafe { ctrl.as_ref() }) else {
        return Err(fail(NbStatus::NullPointer, format_args!("ctrl is NULL")));
    };
    if c.poisoned {
        return Err(fail(
            NbStatus::Panic,
            format_args!("the controller is poisoned by an earlier panic; reset or destroy it"),
        ));
    }
    Ok(c)
}

/// `Result<(), NbStatus>` as the status.
fn code(r: Result<(), NbStatus>) -> NbStatus {
    r.err().unwrap_or(NbStatus::Ok)
}

/// Marks `ctrl` poisoned after a caught panic (if it is a handle).
fn poison(ctrl: *mut NbController) {
    // SAFETY: the entry point that calls this received `ctrl` under the
    // contract "NULL or a live handle"; no other reference to it is alive
    // once the panicking body has unwound.
    if let Some(c) = unsafe { ctrl.as_mut() } {
        c.poisoned = true;
    }
}

/// The library version, e.g. `"0.1.0"` (static string).
#[unsafe(no_mangle)]
pub extern "C" fn nb_version() -> *const c_char {
    const V: &CStr =
        match CStr::from_bytes_with_nul(concat!(env!("CARGO_PKG_VERSION"), "\0").as_bytes()) {
            Ok(v) => v,
            Err(_) => c"unknown",
        };
    V.as_ptr()
}

/// The C name of a status code (`"NB_STATUS_OK"`, …; `"NB_STATUS_UNKNOWN"`
/// for a value that is not one). Static string.
#[unsafe(no_mangle)]
pub extern "C" fn nb_status_name(status: i32) -> *const c_char {
    use NbStatus::*;
    let all = [
        Ok,
        NullPointer,
        Length,
        NonFinite,
        Barrier,
        ReferenceOutsideBarrier,
        InvalidArgument,
        NoSample,
        Utf8,
        Scenario,
        Config,
        Panic,
    ];
    all.iter()
        .find(|s| **s as i32 == status)
        .map_or(c"NB_STATUS_UNKNOWN".as_ptr(), |s| s.c_name().as_ptr())
}

/// The message of the last call on this thread that returned an error
/// (`""` if none): it starts with the code's name and names the argument,
/// joint, key or value. Successful calls leave it unchanged. The pointer is
/// valid until the next failing call on this thread; copy it to keep it.
#[unsafe(no_mangle)]
pub extern "C" fn nb_last_error() -> *const c_char {
    last_message()
}

/// Creates a controller from scenario TOML text (the format of
/// `docs/scenario-format.md`); `base_dir` resolves the relative URDF path
/// (NULL: the current directory). On success `*out` is the new handle; on
/// error `*out` is NULL. All of the controller's memory is allocated here.
///
/// # Safety
/// `toml` (and `base_dir` unless NULL) are NUL-terminated strings; `out`
/// is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_create_from_toml(
    toml: *const c_char,
    base_dir: *const c_char,
    out: *mut *mut NbController,
) -> NbStatus {
    let make = || {
        // SAFETY: NUL-terminated strings by the contract.
        let text = unsafe { str_arg(toml, "toml") }?;
        let dir = if base_dir.is_null() {
            "."
        } else {
            // SAFETY: as above.
            unsafe { str_arg(base_dir, "base_dir") }?
        };
        NbController::from_toml(text, Path::new(dir))
    };
    // SAFETY: `out` is NULL or writable by the contract.
    unsafe { create_into(out, make) }
}

/// The creation entry points' shared part, inside [`guard`]: refuses a NULL
/// `out`, sets `*out` to NULL, then to the boxed controller `make` returns
/// (its error status otherwise).
///
/// # Safety
/// `out` is NULL or writable.
unsafe fn create_into(
    out: *mut *mut NbController,
    make: impl FnOnce() -> Result<NbController, NbStatus>,
) -> NbStatus {
    guard(
        || {
            if out.is_null() {
                return fail(NbStatus::NullPointer, format_args!("out is NULL"));
            }
            // SAFETY: `out` is non-NULL and writable by the contract.
            unsafe { out.write(std::ptr::null_mut()) };
            match make() {
                Ok(c) => {
                    // SAFETY: `out` is non-NULL and writable.
                    unsafe { out.write(Box::into_raw(Box::new(c))) };
                    NbStatus::Ok
                }
                Err(s) => s,
            }
        },
        || {},
    )
}

/// Creates a controller from a scenario file (relative paths inside it are
/// taken from the file's directory). As `nb_controller_create_from_toml`.
///
/// # Safety
/// `path` is a NUL-terminated string; `out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_create_from_path(
    path: *const c_char,
    out: *mut *mut NbController,
) -> NbStatus {
    let make = || {
        // SAFETY: NUL-terminated by the contract.
        let p = unsafe { str_arg(path, "path") }?;
        NbController::from_path(Path::new(p))
    };
    // SAFETY: `out` is NULL or writable by the contract.
    unsafe { create_into(out, make) }
}

/// Frees a controller (NULL: no-op). The handle is invalid afterwards.
///
/// # Safety
/// `ctrl` is NULL or a live handle not used again.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_destroy(ctrl: *mut NbController) {
    if ctrl.is_null() {
        return;
    }
    let _ = guard(
        || {
            // SAFETY: a live handle from `Box::into_raw`, never used again.
            drop(unsafe { Box::from_raw(ctrl) });
            NbStatus::Ok
        },
        || {},
    );
}

/// Rebuilds the controller from its scenario: weights back to `Ŵ(0)`, no
/// held sample, diagnostics zero, a poisoned controller usable again.
/// Allocates: call it outside the real-time loop (e.g. `on_activate`).
///
/// # Safety
/// `ctrl` is NULL or a live handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_reset(ctrl: *mut NbController) -> NbStatus {
    guard(
        || {
            // SAFETY: NULL or a live handle by the contract.
            match unsafe { ctrl.as_mut() } {
                None => fail(NbStatus::NullPointer, format_args!("ctrl is NULL")),
                Some(c) => code(c.reset()),
            }
        },
        || poison(ctrl),
    )
}

/// One control step, allocation-free: writes the torque `tau_out` (N·m, `n`)
/// from the measured position `q` (rad), velocity `dq` (rad/s) and the
/// reference `qd` (rad), `dqd` (rad/s), `ddqd` (rad/s²), each of `n` =
/// `nb_controller_dof` joints in the scenario model's order. `tau_out` is
/// written only when `NB_STATUS_OK` is returned, and must not overlap the
/// inputs. Errors: NULL pointers, `n` ≠ dof, NaN/∞ inputs or result, a joint
/// at or past its barrier, the reference at or past the barrier.
///
/// # Safety
/// Each pointer is NULL or points at `n` doubles (`tau_out` writable).
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn nb_controller_step(
    ctrl: *mut NbController,
    q: *const f64,
    dq: *const f64,
    qd: *const f64,
    dqd: *const f64,
    ddqd: *const f64,
    n: usize,
    tau_out: *mut f64,
) -> NbStatus {
    guard(
        || {
            // SAFETY: NULL or a live handle by the contract.
            let c = match unsafe { handle(ctrl) } {
                Ok(c) => c,
                Err(s) => return s,
            };
            if n != c.dof() {
                return fail(
                    NbStatus::Length,
                    format_args!("n: the controller has {} joints, got {n}", c.dof()),
                );
            }
            let r = (|| {
                // SAFETY: each is NULL or `n` readable doubles by the contract.
                let q = unsafe { in_slice(q, n, "q") }?;
                // SAFETY: as above.
                let dq = unsafe { in_slice(dq, n, "dq") }?;
                // SAFETY: as above.
                let qd = unsafe { in_slice(qd, n, "qd") }?;
                // SAFETY: as above.
                let dqd = unsafe { in_slice(dqd, n, "dqd") }?;
                // SAFETY: as above.
                let ddqd = unsafe { in_slice(ddqd, n, "ddqd") }?;
                // SAFETY: as above (the output is checked like an input first).
                let out = unsafe { in_slice(tau_out, n, "tau_out") }?;
                let range = out.as_ptr_range();
                let overlaps = |s: &[f64]| {
                    let r = s.as_ptr_range();
                    n > 0 && r.start < range.end && range.start < r.end
                };
                if [q, dq, qd, dqd, ddqd].into_iter().any(overlaps) {
                    return Err(fail(
                        NbStatus::InvalidArgument,
                        format_args!("tau_out overlaps an input array"),
                    ));
                }
                // SAFETY: `n` writable doubles by the contract, not aliased
                // by any input (checked above); `out` is not used again.
                let tau = unsafe { std::slice::from_raw_parts_mut(tau_out, n) };
                c.step(q, dq, qd, dqd, ddqd, tau)
            })();
            code(r)
        },
        || poison(ctrl),
    )
}

/// Advances the adaptive weights over `dt` seconds (≥ 0, finite; usually
/// `nb_controller_period`) with the last successful step's `S(Z)` and `z`
/// held, by the scenario's scheme (exact zero-order hold by default).
/// Allocation-free. `NB_STATUS_NO_SAMPLE` without such a step.
///
/// # Safety
/// `ctrl` is NULL or a live handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_adapt(ctrl: *mut NbController, dt: f64) -> NbStatus {
    guard(
        || {
            // SAFETY: NULL or a live handle by the contract.
            match unsafe { handle(ctrl) } {
                Ok(c) => code(c.adapt(dt)),
                Err(s) => s,
            }
        },
        || poison(ctrl),
    )
}

/// Fills `*out` with views of the last step's quantities (see
/// `NbDiagnostics` for their lifetime). Allocation-free.
///
/// # Safety
/// `ctrl` is NULL or a live handle; `out` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_diagnostics(
    ctrl: *const NbController,
    out: *mut NbDiagnostics,
) -> NbStatus {
    guard(
        || {
            // SAFETY: NULL or a live handle by the contract (only read here).
            let c = match unsafe { handle_ref(ctrl) } {
                Ok(c) => c,
                Err(s) => return s,
            };
            if out.is_null() {
                return fail(NbStatus::NullPointer, format_args!("out is NULL"));
            }
            let d = c.controller().diagnostics();
            let view = NbDiagnostics {
                n: c.dof(),
                valid: c.has_sample(),
                v1: d.v1,
                e: d.e.as_ptr(),
                z: d.z.as_ptr(),
                alpha: d.alpha.as_ptr(),
                alpha_dot: d.alpha_dot.as_ptr(),
                tau1: d.tau1.as_ptr(),
                tau2: d.tau2.as_ptr(),
                weight_norms: d.weight_norms.as_ptr(),
                nn_input: d.nn_input.as_ptr(),
                nn_input_len: d.nn_input.len(),
                extra: d.extra.as_ptr(),
                extra_count: d.extra_names.len(),
            };
            // SAFETY: `out` is non-NULL and writable by the contract.
            unsafe { out.write(view) };
            NbStatus::Ok
        },
        || {},
    )
}

/// Name of the law's own diagnostic quantity `k` (`k < extra_count`), or
/// NULL. Valid while the controller lives.
///
/// # Safety
/// `ctrl` is NULL or a live handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_extra_name(
    ctrl: *const NbController,
    k: usize,
) -> *const c_char {
    // SAFETY: NULL or a live handle by the contract (only read).
    unsafe { ctrl.as_ref() }
        .and_then(|c| c.extra_name(k))
        .map_or(std::ptr::null(), CStr::as_ptr)
}

/// Number of joints `n` (0 for NULL).
///
/// # Safety
/// `ctrl` is NULL or a live handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_dof(ctrl: *const NbController) -> usize {
    // SAFETY: NULL or a live handle by the contract (only read).
    unsafe { ctrl.as_ref() }.map_or(0, NbController::dof)
}

/// Regressor length of the network, nodes (0 without a network or for NULL).
///
/// # Safety
/// `ctrl` is NULL or a live handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_num_nodes(ctrl: *const NbController) -> usize {
    // SAFETY: NULL or a live handle by the contract (only read).
    unsafe { ctrl.as_ref() }.map_or(0, NbController::num_nodes)
}

/// The scenario's controller period `T_c` (s) (NaN for NULL).
///
/// # Safety
/// `ctrl` is NULL or a live handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_period(ctrl: *const NbController) -> f64 {
    // SAFETY: NULL or a live handle by the contract (only read).
    unsafe { ctrl.as_ref() }.map_or(f64::NAN, NbController::period)
}

/// The law's name, e.g. `"iblf"` (NULL for NULL). Valid while the controller lives.
///
/// # Safety
/// `ctrl` is NULL or a live handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_law(ctrl: *const NbController) -> *const c_char {
    // SAFETY: NULL or a live handle by the contract (only read).
    unsafe { ctrl.as_ref() }.map_or(std::ptr::null(), |c| c.law().as_ptr())
}

/// Name of joint `i` in the scenario's model (the order of every per-joint
/// array), or NULL when `i ≥ n`. Valid while the controller lives.
///
/// # Safety
/// `ctrl` is NULL or a live handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_joint_name(
    ctrl: *const NbController,
    i: usize,
) -> *const c_char {
    // SAFETY: NULL or a live handle by the contract (only read).
    unsafe { ctrl.as_ref() }
        .and_then(|c| c.joint_name(i))
        .map_or(std::ptr::null(), CStr::as_ptr)
}

/// Copies the barrier `k_a` (rad) and its centre `c` (rad) per joint into
/// `ka_out` and `centre_out` (each `n` = dof; either may be NULL to skip
/// it): the constraint is `|q_i − c_i| < k_a,i`.
///
/// # Safety
/// `ctrl` is NULL or a live handle; the outputs NULL or `n` writable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_barrier(
    ctrl: *const NbController,
    ka_out: *mut f64,
    centre_out: *mut f64,
    n: usize,
) -> NbStatus {
    guard(
        || {
            // SAFETY: NULL or a live handle by the contract (only read).
            let c = match unsafe { handle_ref(ctrl) } {
                Ok(c) => c,
                Err(s) => return s,
            };
            if n != c.dof() {
                return fail(
                    NbStatus::Length,
                    format_args!("n: the controller has {} joints, got {n}", c.dof()),
                );
            }
            for (p, src) in [(ka_out, c.ka()), (centre_out, c.centre())] {
                if !p.is_null() {
                    if !p.is_aligned() {
                        return fail(
                            NbStatus::InvalidArgument,
                            format_args!("output is not aligned for double"),
                        );
                    }
                    // SAFETY: non-NULL, aligned, `n` writable doubles by the contract.
                    unsafe { std::slice::from_raw_parts_mut(p, n) }.copy_from_slice(src);
                }
            }
            NbStatus::Ok
        },
        || {},
    )
}

/// Number of adaptive weights (`nodes·n` for a network law, column-major
/// `Ŵ`, column γ = `Ŵ_γ`; 0 without adaptive state or for NULL).
///
/// # Safety
/// `ctrl` is NULL or a live handle.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_weights_len(ctrl: *const NbController) -> usize {
    // SAFETY: NULL or a live handle by the contract (only read).
    unsafe { ctrl.as_ref() }.map_or(0, NbController::weights_len)
}

/// Copies the adaptive weights into `out` (`len` must equal
/// `nb_controller_weights_len`). Allocation-free.
///
/// # Safety
/// `ctrl` is NULL or a live handle; `out` NULL or `len` writable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_get_weights(
    ctrl: *const NbController,
    out: *mut f64,
    len: usize,
) -> NbStatus {
    guard(
        || {
            // SAFETY: NULL or a live handle by the contract (only read).
            let c = match unsafe { handle_ref(ctrl) } {
                Ok(c) => c,
                Err(s) => return s,
            };
            // SAFETY: NULL or `len` doubles by the contract (checked first as input).
            if let Err(s) = unsafe { in_slice(out, len, "out") } {
                return s;
            }
            // SAFETY: non-NULL, aligned, `len` writable doubles by the contract.
            let out = unsafe { std::slice::from_raw_parts_mut(out, len) };
            code(c.get_weights(out))
        },
        || {},
    )
}

/// Overwrites the adaptive weights with `w` (`len` = `nb_controller_weights_len`,
/// all finite; on error nothing changes), e.g. weights learnt in an earlier run.
///
/// # Safety
/// `ctrl` is NULL or a live handle; `w` NULL or `len` readable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nb_controller_set_weights(
    ctrl: *mut NbController,
    w: *const f64,
    len: usize,
) -> NbStatus {
    guard(
        || {
            // SAFETY: NULL or a live handle by the contract.
            let c = match unsafe { handle(ctrl) } {
                Ok(c) => c,
                Err(s) => return s,
            };
            // SAFETY: NULL or `len` readable doubles by the contract.
            match unsafe { in_slice(w, len, "w") } {
                Ok(w) => code(c.set_weights(w)),
                Err(s) => s,
            }
        },
        || poison(ctrl),
    )
}
