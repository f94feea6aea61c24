//! The C and C++ programs of `tests/c` and `tests/cpp`, compiled against
//! the library cargo just built (the cdylib `libneurobarrier_capi.so`
//! through the pkg-config file `neurobarrier.pc.in`, and the staticlib
//! `libneurobarrier_capi.a` for the C++ wrapper) and run:
//!
//! * bit for bit: the paper scenario (`models/xia2019-2link/paper-dcrbf.toml`)
//!   driven from C, and from C++ through `neurobarrier.hpp`, fed a state
//!   sequence written here, gives the torques, `V1` and final weights of a
//!   Rust run of the same controller (sim's scenario → control's
//!   `ControllerSpec::build`, the same states) to the last bit, and refuses
//!   the same three injected samples with the documented codes;
//! * bad input: `tests/c/bad_input.c` checks every error path's code;
//! * clean: both C programs under `valgrind --error-exitcode=1 --leak-check=full`;
//! * the README's C++ example and a C++20 `std::span` use compile.
//!
//! Without a C compiler (or valgrind, or pkg-config) a test prints why it
//! skipped — unless the environment variable `CI` is set, when a missing
//! tool is a failure (.ci/run installs them).

use std::path::{Path, PathBuf};
use std::process::Command;

use control::StepError;
use sim::Scenario;

/// Bits the C programs pre-fill `tau_out` with; a refused step must leave them.
const MARKER: u64 = 0x7ff8_dead_0000_0000;

fn manifest() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn scenario_path() -> PathBuf {
    manifest().join("../../models/xia2019-2link/paper-dcrbf.toml")
}

/// True when `prog --version` runs.
fn available(prog: &str) -> bool {
    Command::new(prog)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// `Some(())` when `prog` is present; otherwise prints the skip reason, or
/// panics under CI.
fn require(prog: &str, test: &str) -> Option<()> {
    if available(prog) {
        return Some(());
    }
    assert!(
        std::env::var_os("CI").is_none(),
        "{test}: `{prog}` is not installed, and CI must not skip (.ci/run installs it)"
    );
    println!("{test}: SKIPPED: `{prog}` is not installed (set CI=1 to make this a failure)");
    None
}

fn cc() -> String {
    std::env::var("CC").unwrap_or_else(|_| "cc".into())
}

fn cxx() -> String {
    std::env::var("CXX").unwrap_or_else(|_| "c++".into())
}

/// The directory of the library cargo built for this test (`target/<profile>/deps`).
fn lib_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    let dir = exe.parent().expect("deps directory").to_path_buf();
    for lib in ["libneurobarrier_capi.so", "libneurobarrier_capi.a"] {
        assert!(
            dir.join(lib).is_file(),
            "{lib} not found in {} (cargo builds it with the test)",
            dir.display()
        );
    }
    dir
}

/// Runs `cmd`, panicking with its output unless it succeeds.
fn run(cmd: &mut Command, what: &str) -> std::process::Output {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("{what}: cannot start: {e}"));
    assert!(
        out.status.success(),
        "{what} failed ({}):\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Compiler and linker flags of the cdylib from the pkg-config file made
/// from `neurobarrier.pc.in` (or the same flags by hand without pkg-config,
/// outside CI).
fn c_flags(tmp: &Path) -> Vec<String> {
    let lib = lib_dir();
    let template =
        std::fs::read_to_string(manifest().join("neurobarrier.pc.in")).expect("neurobarrier.pc.in");
    let pc = template
        .replace("@LIBDIR@", &lib.display().to_string())
        .replace(
            "@INCLUDEDIR@",
            &manifest().join("include").display().to_string(),
        )
        .replace("@VERSION@", env!("CARGO_PKG_VERSION"));
    std::fs::write(tmp.join("neurobarrier.pc"), pc).expect("write neurobarrier.pc");
    let mut flags: Vec<String> = if require("pkg-config", "pkg-config file").is_some() {
        let out = run(
            Command::new("pkg-config")
                .args(["--cflags", "--libs", "neurobarrier"])
                .env("PKG_CONFIG_PATH", tmp),
            "pkg-config --cflags --libs neurobarrier",
        );
        String::from_utf8(out.stdout)
            .expect("UTF-8")
            .split_whitespace()
            .map(str::to_owned)
            .collect()
    } else {
        vec![
            format!("-I{}", manifest().join("include").display()),
            format!("-L{}", lib.display()),
            "-lneurobarrier_capi".into(),
        ]
    };
    flags.push(format!("-Wl,-rpath,{}", lib.display()));
    flags.push("-lm".into());
    flags
}

/// Compiles the C program `name` (`tests/c/<name>.c`) into `tmp`.
fn build_c(name: &str, tmp: &Path) -> PathBuf {
    let exe = tmp.join(name);
    let src = manifest().join("tests/c").join(format!("{name}.c"));
    run(
        Command::new(cc())
            .args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-g", "-O1"])
            .arg(&src)
            .args(c_flags(tmp))
            .arg("-o")
            .arg(&exe),
        &format!("compiling {}", src.display()),
    );
    exe
}

/// Compiles `tests/cpp/wrapper.cpp` (C++17, no exceptions) against the staticlib.
fn build_cpp(tmp: &Path) -> PathBuf {
    let exe = tmp.join("wrapper");
    let src = manifest().join("tests/cpp/wrapper.cpp");
    run(
        Command::new(cxx())
            .args([
                "-std=c++17",
                "-fno-exceptions",
                "-Wall",
                "-Wextra",
                "-Werror",
                "-O1",
            ])
            .arg(format!("-I{}", manifest().join("include").display()))
            .arg(&src)
            .arg(lib_dir().join("libneurobarrier_capi.a"))
            // rustc --print native-static-libs for this target
            .args([
                "-lgcc_s",
                "-lutil",
                "-lrt",
                "-lpthread",
                "-lm",
                "-ldl",
                "-lc",
            ])
            .arg("-o")
            .arg(&exe),
        &format!("compiling {}", src.display()),
    );
    exe
}

/// `k` samples of `[q, dq, qd, dqd, ddqd]` (each `n`): the scenario's
/// reference at `t = k·T_c` plus a decaying tracking error, and three
/// injected bad samples: at 1000 joint 0 at its barrier, at 1001 a NaN
/// velocity, at 1002 the reference past joint 1's barrier.
fn states(s: &Scenario, k: usize) -> Vec<[Vec<f64>; 5]> {
    let n = s.dof();
    let ka = s.ka();
    (0..k)
        .map(|j| {
            let t = j as f64 * s.controller_period();
            let (mut xd, mut xdd, mut xddd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            s.reference().eval_into(t, &mut xd, &mut xdd, &mut xddd);
            let mut q = vec![0.0; n];
            let mut dq = vec![0.0; n];
            for i in 0..n {
                let p = 7.0 * t + i as f64;
                let r = 13.0 * t + 0.5 * i as f64;
                q[i] = xd[i] + 0.08 * (-t).exp() * p.cos() + 0.01 * r.sin();
                dq[i] = xdd[i] + 0.08 * (-t).exp() * (-p.cos() - 7.0 * p.sin()) + 0.13 * r.cos();
            }
            match j {
                1000 => q[0] = ka[0],
                1001 => dq[1] = f64::NAN,
                1002 => xd[1] = ka[1] + 0.01,
                _ => {}
            }
            [q, dq, xd, xdd, xddd]
        })
        .collect()
}

/// What a replay produced: per sample the status, `τ` bits and `V1` bits; the final weights.
#[derive(Debug, PartialEq)]
struct Results {
    samples: Vec<(i32, Vec<u64>, u64)>,
    weights: Vec<u64>,
}

/// The Rust run: sim's scenario → control's builder, the barrier centre's
/// change of coordinates, `compute`, `adapt(T_c)` after each good step.
fn rust_reference(s: &Scenario, xs: &[[Vec<f64>; 5]]) -> Results {
    let mut c = s
        .controller_spec()
        .build()
        .expect("paper controller builds");
    let n = s.dof();
    let centre = s.barrier_centre();
    let mut tau = vec![0.0; n];
    let samples = xs
        .iter()
        .map(|[q, dq, qd, dqd, ddqd]| {
            let x1: Vec<f64> = (0..n).map(|i| q[i] - centre[i]).collect();
            let xd: Vec<f64> = (0..n).map(|i| qd[i] - centre[i]).collect();
            let r = control::Reference {
                xd: &xd,
                xd_dot: dqd,
                xd_ddot: ddqd,
            };
            match c.compute(&x1, dq, &r, &mut tau) {
                Ok(()) => {
                    let v1 = c.diagnostics().v1.to_bits();
                    c.adapt(s.controller_period());
                    (0, tau.iter().map(|x| x.to_bits()).collect(), v1)
                }
                Err(e) => {
                    // The documented codes of neurobarrier.h.
                    let code = match e {
                        StepError::NonFinite { .. } => 3,
                        StepError::BarrierReached { .. } => 4,
                        StepError::ReferenceOutsideBarrier { .. } => 5,
                    };
                    (code, vec![MARKER; n], f64::NAN.to_bits())
                }
            }
        })
        .collect();
    Results {
        samples,
        weights: c.adaptive_state().iter().map(|x| x.to_bits()).collect(),
    }
}

fn write_states(path: &Path, n: usize, xs: &[[Vec<f64>; 5]]) {
    let mut b = Vec::new();
    b.extend_from_slice(&(n as u64).to_ne_bytes());
    b.extend_from_slice(&(xs.len() as u64).to_ne_bytes());
    for sample in xs {
        for v in sample.iter().flatten() {
            b.extend_from_slice(&v.to_ne_bytes());
        }
    }
    std::fs::write(path, b).expect("write states");
}

fn read_results(path: &Path, n: usize, k: usize) -> Results {
    let b = std::fs::read(path).expect("read results");
    let mut at = 0;
    let mut take = |len: usize| {
        let s = &b[at..at + len];
        at += len;
        s
    };
    let u64_at = |s: &[u8]| u64::from_ne_bytes(s.try_into().expect("8 bytes"));
    let samples = (0..k)
        .map(|_| {
            let code = i32::from_ne_bytes(take(4).try_into().expect("4 bytes"));
            let tau = (0..n).map(|_| u64_at(take(8))).collect();
            (code, tau, u64_at(take(8)))
        })
        .collect();
    let wlen = u64_at(take(8)) as usize;
    let weights = (0..wlen).map(|_| u64_at(take(8))).collect();
    assert_eq!(at, b.len(), "trailing bytes in the results");
    Results { samples, weights }
}

/// Replays `k` samples through `exe` and compares with the Rust run.
fn compare_with_rust(exe: &Path, tmp: &Path, k: usize) {
    let s = Scenario::from_file(&scenario_path()).expect("paper scenario");
    let n = s.dof();
    let xs = states(&s, k);
    let (input, output) = (tmp.join("states.bin"), tmp.join("results.bin"));
    write_states(&input, n, &xs);
    run(
        Command::new(exe)
            .arg(scenario_path())
            .arg(&input)
            .arg(&output),
        &format!("{}", exe.display()),
    );
    let got = read_results(&output, n, k);
    let want = rust_reference(&s, &xs);
    // Independent of both runs: the three injected samples are refused with
    // the documented codes, every other sample is accepted.
    for (j, (code, ..)) in want.samples.iter().enumerate() {
        let expected = match j {
            1000 => 4,
            1001 => 3,
            1002 => 5,
            _ => 0,
        };
        assert_eq!(*code, expected, "Rust run, sample {j}");
    }
    assert!(
        want.weights.iter().any(|w| f64::from_bits(*w).abs() > 1e-6),
        "the weights learnt something (else the comparison is weak)"
    );
    for (j, (g, w)) in got.samples.iter().zip(&want.samples).enumerate() {
        assert_eq!(
            g, w,
            "sample {j}: (status, tau bits, V1 bits) differ from Rust"
        );
    }
    assert_eq!(got.weights, want.weights, "final weights differ from Rust");
}

#[test]
fn c_replay_matches_rust_bit_for_bit() {
    let Some(()) = require(&cc(), "c_replay_matches_rust_bit_for_bit") else {
        return;
    };
    let tmp = tempfile::tempdir().expect("temp dir");
    let exe = build_c("replay", tmp.path());
    compare_with_rust(&exe, tmp.path(), 3000);
}

#[test]
fn cpp_wrapper_matches_rust_bit_for_bit() {
    let Some(()) = require(&cxx(), "cpp_wrapper_matches_rust_bit_for_bit") else {
        return;
    };
    let tmp = tempfile::tempdir().expect("temp dir");
    let exe = build_cpp(tmp.path());
    compare_with_rust(&exe, tmp.path(), 3000);
}

#[test]
fn cpp20_span_converts() {
    let Some(()) = require(&cxx(), "cpp20_span_converts") else {
        return;
    };
    run(
        Command::new(cxx())
            .args(["-std=c++20", "-fsyntax-only", "-Wall", "-Wextra", "-Werror"])
            .arg(format!("-I{}", manifest().join("include").display()))
            .arg(manifest().join("tests/cpp/span20.cpp")),
        "compiling tests/cpp/span20.cpp as C++20",
    );
}

#[test]
fn readme_cpp_example_compiles() {
    let Some(()) = require(&cxx(), "readme_cpp_example_compiles") else {
        return;
    };
    let readme = std::fs::read_to_string(manifest().join("README.md")).expect("README.md");
    let start = readme
        .find("```cpp\n")
        .expect("a ```cpp block in README.md")
        + 7;
    let len = readme[start..].find("```").expect("closing fence");
    let tmp = tempfile::tempdir().expect("temp dir");
    let src = tmp.path().join("readme.cpp");
    std::fs::write(&src, &readme[start..start + len]).expect("write readme.cpp");
    run(
        Command::new(cxx())
            .args([
                "-std=c++17",
                "-fno-exceptions",
                "-fsyntax-only",
                "-Wall",
                "-Werror",
            ])
            .arg(format!("-I{}", manifest().join("include").display()))
            .arg(&src),
        "compiling the README's C++ example",
    );
}

#[test]
fn c_bad_input_returns_documented_codes() {
    let Some(()) = require(&cc(), "c_bad_input_returns_documented_codes") else {
        return;
    };
    let tmp = tempfile::tempdir().expect("temp dir");
    let exe = build_c("bad_input", tmp.path());
    let out = run(Command::new(&exe).arg(scenario_path()), "bad_input");
    let text = String::from_utf8_lossy(&out.stdout);
    println!("{text}");
    assert!(text.contains(" 0 failed"), "bad_input: {text}");
}

#[test]
fn c_programs_are_valgrind_clean() {
    let test = "c_programs_are_valgrind_clean";
    let (Some(()), Some(())) = (require(&cc(), test), require("valgrind", test)) else {
        return;
    };
    let tmp = tempfile::tempdir().expect("temp dir");
    let valgrind = || {
        let mut c = Command::new("valgrind");
        c.args([
            "--error-exitcode=1",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect,possible",
            "--quiet",
        ]);
        c
    };
    let bad = build_c("bad_input", tmp.path());
    run(
        valgrind().arg(&bad).arg(scenario_path()),
        "valgrind bad_input",
    );
    let replay = build_c("replay", tmp.path());
    let s = Scenario::from_file(&scenario_path()).expect("paper scenario");
    let xs = states(&s, 1100);
    let (input, output) = (
        tmp.path().join("states.bin"),
        tmp.path().join("results.bin"),
    );
    write_states(&input, s.dof(), &xs);
    run(
        valgrind()
            .arg(&replay)
            .arg(scenario_path())
            .arg(&input)
            .arg(&output),
        "valgrind replay",
    );
}
