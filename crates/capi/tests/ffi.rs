//! The C ABI from Rust, on scenarios the C tests do not use: the 7-DOF
//! Panda with a centred barrier (the step applies `q − c`, `q_d − c` exactly
//! as sim does: same torque bits as control on the centred states; a state
//! at `c + k_a` is refused although `|q| < k_a` would not be), text and path
//! creation agree, and the leaky-integral law reports its own diagnostics
//! (`w_hat`, `tau_i`) by name.

use std::ffi::{CStr, CString};
use std::path::Path;
use std::ptr;

use neurobarrier_capi::*;
use sim::Scenario;

fn model(rel: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../models")
        .join(rel)
}

/// Creates from the file's text with its directory as `base_dir`.
fn from_text(rel: &str) -> *mut NbController {
    let path = model(rel);
    let text = CString::new(std::fs::read_to_string(&path).expect("scenario")).expect("no NUL");
    let dir = CString::new(path.parent().expect("dir").to_str().expect("UTF-8")).expect("no NUL");
    let mut c = ptr::null_mut();
    // SAFETY: NUL-terminated strings, writable out pointer.
    let s = unsafe { nb_controller_create_from_toml(text.as_ptr(), dir.as_ptr(), &mut c) };
    assert_eq!(s, NbStatus::Ok, "{}", last_message_string());
    c
}

fn from_path(rel: &str) -> *mut NbController {
    let path = CString::new(model(rel).to_str().expect("UTF-8")).expect("no NUL");
    let mut c = ptr::null_mut();
    // SAFETY: NUL-terminated string, writable out pointer.
    let s = unsafe { nb_controller_create_from_path(path.as_ptr(), &mut c) };
    assert_eq!(s, NbStatus::Ok, "{}", last_message_string());
    c
}

/// One FFI step; `tau` is written on success.
fn step(c: *mut NbController, x: &[&[f64]; 5], tau: &mut [f64]) -> NbStatus {
    let n = tau.len();
    // SAFETY: a live handle; every array has `n` entries; `tau` is separate.
    unsafe {
        nb_controller_step(
            c,
            x[0].as_ptr(),
            x[1].as_ptr(),
            x[2].as_ptr(),
            x[3].as_ptr(),
            x[4].as_ptr(),
            n,
            tau.as_mut_ptr(),
        )
    }
}

#[test]
fn centred_panda_steps_on_q_minus_c_bit_for_bit() {
    let rel = "panda/panda-iblf-dcrbf.toml";
    let s = Scenario::from_file(&model(rel)).expect("panda scenario");
    assert!(s.is_centred(), "the Panda scenario has a centred barrier");
    let n = s.dof();
    let (c, ka) = (s.barrier_centre(), s.ka());
    let mut rust = s.controller_spec().build().expect("builds");
    let (a, b) = (from_text(rel), from_path(rel));
    // SAFETY: live handles.
    assert_eq!(unsafe { nb_controller_dof(a) }, 7);
    let (mut ta, mut tb, mut tr) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut reported = (vec![0.0; n], vec![0.0; n]);
    // SAFETY: live handle, `n` writable doubles each.
    let st =
        unsafe { nb_controller_barrier(a, reported.0.as_mut_ptr(), reported.1.as_mut_ptr(), n) };
    assert_eq!(st, NbStatus::Ok);
    assert_eq!((reported.0.as_slice(), reported.1.as_slice()), (ka, c));
    for k in 0..200 {
        let t = k as f64 * s.controller_period();
        let mut xd = vec![0.0; n];
        let mut xdd = vec![0.0; n];
        let mut xddd = vec![0.0; n];
        s.reference().eval_into(t, &mut xd, &mut xdd, &mut xddd);
        let q: Vec<f64> = (0..n)
            .map(|i| xd[i] + 0.02 * (3.0 * t + i as f64).sin())
            .collect();
        let dq: Vec<f64> = (0..n)
            .map(|i| xdd[i] + 0.06 * (3.0 * t + i as f64).cos())
            .collect();
        let x = [&q[..], &dq, &xd, &xdd, &xddd];
        assert_eq!(
            step(a, &x, &mut ta),
            NbStatus::Ok,
            "{}",
            last_message_string()
        );
        assert_eq!(step(b, &x, &mut tb), NbStatus::Ok);
        let x1: Vec<f64> = (0..n).map(|i| q[i] - c[i]).collect();
        let xdc: Vec<f64> = (0..n).map(|i| xd[i] - c[i]).collect();
        let r = control::Reference {
            xd: &xdc,
            xd_dot: &xdd,
            xd_ddot: &xddd,
        };
        rust.compute(&x1, &dq, &r, &mut tr)
            .expect("inside the barrier");
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&ta), bits(&tr), "sample {k}: text-created vs Rust");
        assert_eq!(bits(&tb), bits(&tr), "sample {k}: path-created vs Rust");
        // SAFETY: live handles.
        unsafe {
            assert_eq!(nb_controller_adapt(a, s.controller_period()), NbStatus::Ok);
            assert_eq!(nb_controller_adapt(b, s.controller_period()), NbStatus::Ok);
        }
        rust.adapt(s.controller_period());
    }
    // Joint 3 (index 3, c ≈ −1.571) at c + k_a: refused, naming joint 3.
    let j = 3;
    assert!(c[j] != 0.0);
    let mut q = c.to_vec();
    q[j] = c[j] + ka[j];
    let zeros = vec![0.0; n];
    let xd = c.to_vec();
    let x = [&q[..], &zeros, &xd, &zeros, &zeros];
    assert_eq!(step(a, &x, &mut ta), NbStatus::Barrier);
    assert!(
        last_message_string().contains("joint 3"),
        "{}",
        last_message_string()
    );
    // SAFETY: live handles, not used again.
    unsafe {
        nb_controller_destroy(a);
        nb_controller_destroy(b);
    }
}

#[test]
fn leaky_integral_law_reports_its_own_quantities() {
    let c = from_path("xia2019-2link/leaky-integral.toml");
    // SAFETY: live handle; the names are valid while it lives.
    let (law, names) = unsafe {
        let law = CStr::from_ptr(nb_controller_law(c))
            .to_str()
            .expect("UTF-8")
            .to_owned();
        let names: Vec<String> = (0..2)
            .map(|k| {
                CStr::from_ptr(nb_controller_extra_name(c, k))
                    .to_string_lossy()
                    .into_owned()
            })
            .collect();
        assert!(nb_controller_extra_name(c, 2).is_null());
        (law, names)
    };
    assert_eq!(law, "backstepping_leaky_integral");
    assert_eq!(names, ["w_hat", "tau_i"]);
    let x = [
        &[0.1, 1.9][..],
        &[0.0, 0.0],
        &[0.0, 2.0],
        &[0.5, 0.0],
        &[0.0, -0.5],
    ];
    let mut tau = [0.0; 2];
    assert_eq!(
        step(c, &x, &mut tau),
        NbStatus::Ok,
        "{}",
        last_message_string()
    );
    let mut d = std::mem::MaybeUninit::<NbDiagnostics>::uninit();
    // SAFETY: live handle, writable out; the views live until the next step.
    let d = unsafe {
        assert_eq!(nb_controller_diagnostics(c, d.as_mut_ptr()), NbStatus::Ok);
        d.assume_init()
    };
    assert!(d.valid);
    assert_eq!((d.n, d.extra_count), (2, 2));
    // SAFETY: `extra` has extra_count·n entries while the controller lives.
    let extra = unsafe { std::slice::from_raw_parts(d.extra, d.extra_count * d.n) };
    assert!(extra.iter().all(|x| x.is_finite()));
    // SAFETY: `tau1`, `tau2` have n entries.
    let (t1, t2) = unsafe {
        (
            std::slice::from_raw_parts(d.tau1, 2),
            std::slice::from_raw_parts(d.tau2, 2),
        )
    };
    for i in 0..2 {
        assert!((t1[i] + t2[i] - tau[i]).abs() <= 1e-12 * (1.0 + tau[i].abs()));
    }
    // SAFETY: live handle, not used again.
    unsafe { nb_controller_destroy(c) };
}
