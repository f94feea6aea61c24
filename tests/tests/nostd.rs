//! The no_std build of control and nn against the std build, bit for bit.
//!
//! tests/nostd-consumer is a `#![no_std]` + `alloc` program with its own
//! panic handler and global allocator, on control and nn at `default-features
//! = false` (portable kernels, `libm` for the scalar math). This test builds
//! it with cargo (it is its own workspace: in this one, feature unification
//! would turn std on), runs it, and checks that its torques at every step
//! and its final weights are bit for bit those of the std build's portable
//! path ([`IblfController::use_portable_path`]: portable kernels, `libm`'s
//! `log1p`, `exp`, `expm1`) on the same state sequence (the same file,
//! `scenario.rs`, compiled here), and within rounding of the std build's
//! default path (AVX2 kernels where the CPU has them, which are the portable
//! ones bit for bit, and glibc's elementary functions, which round some
//! arguments differently from libm's).
//!
//! [`IblfController::use_portable_path`]: control::IblfController::use_portable_path

use std::path::{Path, PathBuf};
use std::process::Command;

use control::Controller;

#[path = "../nostd-consumer/src/scenario.rs"]
#[allow(dead_code)]
mod scenario;

/// The workspace root.
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ has a parent")
        .to_path_buf()
}

/// The no_std program's output: the torque bits per step, the weight bits,
/// the allocations its steps made.
struct NoStdRun {
    tau: Vec<[u64; 2]>,
    weights: Vec<u64>,
    allocations: usize,
}

fn hex(s: &str) -> u64 {
    u64::from_str_radix(s, 16).unwrap_or_else(|e| panic!("not 16 hex digits: {s:?}: {e}"))
}

/// Builds (cargo, dev profile, into this test's temporary target dir) and
/// runs tests/nostd-consumer, and parses what it prints.
fn run_nostd_consumer() -> NoStdRun {
    let cargo = option_env!("CARGO").unwrap_or("cargo");
    let manifest = root().join("tests/nostd-consumer/Cargo.toml");
    let target = Path::new(env!("CARGO_TARGET_TMPDIR")).join("nostd-consumer");
    let out = Command::new(cargo)
        .args(["build", "--locked", "--quiet", "--manifest-path"])
        .arg(&manifest)
        .env("CARGO_TARGET_DIR", &target)
        .output()
        .expect("cannot start cargo");
    assert!(
        out.status.success(),
        "building the no_std consumer failed ({}):\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let exe = target.join("debug").join("nostd-consumer");
    let out = Command::new(&exe)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", exe.display()));
    assert!(
        out.status.success(),
        "the no_std consumer failed ({}):\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).expect("ASCII output");
    let mut lines = text.lines();
    let mut tau = Vec::new();
    for k in 0..scenario::STEPS {
        let line = lines.next().expect("a line per step");
        let f: Vec<&str> = line.split(' ').collect();
        assert_eq!(f.len(), 3, "step line {line:?}");
        assert_eq!(f[0].parse::<usize>().expect("step index"), k);
        tau.push([hex(f[1]), hex(f[2])]);
    }
    let w = lines.next().expect("the weights line");
    let weights = w
        .strip_prefix("W ")
        .expect("W line")
        .split(' ')
        .map(hex)
        .collect();
    let allocations = lines
        .next()
        .and_then(|l| l.strip_prefix("allocations-in-steps "))
        .expect("allocations line")
        .parse()
        .expect("a count");
    assert_eq!(lines.next(), None, "nothing after the allocations line");
    NoStdRun {
        tau,
        weights,
        allocations,
    }
}

/// The std build's run of the same sequence, portable kernels forced or not.
fn std_run(portable: bool) -> (Vec<[u64; 2]>, Vec<u64>) {
    let mut ctrl = scenario::controller().expect("the paper's controller builds");
    if portable {
        ctrl.use_portable_path();
    }
    let mut tau = Vec::with_capacity(scenario::STEPS);
    scenario::run(&mut ctrl, |_, t| tau.push(t.map(f64::to_bits))).expect("every step succeeds");
    let w = ctrl.adaptive_state().iter().map(|w| w.to_bits()).collect();
    (tau, w)
}

fn assert_same_bits(what: &str, nostd: &NoStdRun, (tau, w): &(Vec<[u64; 2]>, Vec<u64>)) {
    assert_eq!(nostd.tau.len(), tau.len());
    for (k, (a, b)) in nostd.tau.iter().zip(tau).enumerate() {
        assert_eq!(
            a,
            b,
            "{what}: step {k}: no_std τ = {:?}, std τ = {:?}",
            a.map(f64::from_bits),
            b.map(f64::from_bits)
        );
    }
    assert_eq!(&nostd.weights, w, "{what}: final weights");
}

#[test]
fn nostd_build_gives_the_std_builds_bits_on_the_paper_controller() {
    let nostd = run_nostd_consumer();
    assert_eq!(nostd.allocations, 0, "the no_std steps allocated");
    // the run is a real one: finite torques, weights that adapted away from 0
    assert!(
        nostd
            .tau
            .iter()
            .flatten()
            .all(|&b| f64::from_bits(b).is_finite())
    );
    assert_eq!(nostd.weights.len(), 2 * 2 * 16, "n·m^d nodes × n joints");
    let moved = nostd
        .weights
        .iter()
        .filter(|&&b| f64::from_bits(b) != 0.0)
        .count();
    assert!(moved > 50, "only {moved} of 64 weights adapted");

    assert_same_bits("std portable path", &nostd, &std_run(true));

    // The default path computes the same quantities: the torques agree to
    // rounding (last-bit differences of exp and log1p, carried by the weights).
    let (tau, w) = std_run(false);
    let close = |a: u64, b: u64| {
        let (a, b) = (f64::from_bits(a), f64::from_bits(b));
        (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
    };
    for (k, (a, b)) in nostd.tau.iter().zip(&tau).enumerate() {
        assert!(
            close(a[0], b[0]) && close(a[1], b[1]),
            "step {k}: no_std τ = {:?}, std default τ = {:?}",
            a.map(f64::from_bits),
            b.map(f64::from_bits)
        );
    }
    assert!(nostd.weights.iter().zip(&w).all(|(&a, &b)| close(a, b)));
}
