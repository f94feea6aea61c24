//! `cargo xtask test`: every test of the project, Rust and Python, in one command.
//!
//! 1. `cargo test --workspace --locked` (the Rust-only path, which needs no Python;
//!    its `tests/nostd.rs` also builds and runs the `#![no_std]` program
//!    `tests/nostd-consumer`, its own workspace, into `target/tmp/nostd-consumer`);
//! 2. a virtualenv at `target/python-venv` (`python3 -m venv`, made once and reused) with
//!    maturin, numpy, pytest, MuJoCo (`mujoco`, the independent plant), Ray (`ray`, the
//!    distributed sweep engine), auditwheel (the wheel's tag check), Pinocchio (`pin`) and
//!    `example-robot-data` and Gymnasium (`gymnasium`, the environment checker of
//!    `neurobarrier.gym`) from PyPI, plus matplotlib when it installs (optional: the tests
//!    that need it skip, saying so, without it);
//! 3. the wheel of `crates/python`, built by maturin with the release profile into this
//!    workspace's `target/` (the same directory and profile as the `cargo xtask` runner, so
//!    the workspace crates are compiled once for both), then installed into the venv;
//! 4. pytest on `crates/python/tests` with `NEUROBARRIER_ROOT` set to the workspace root.
//!
//! Any failing step fails the command; pytest's exit status 5 ("no tests collected")
//! counts as a failure, since it means the suite was not found. `--python` chooses the
//! interpreter that makes the venv (default `python3`); `--skip-rust` runs steps 2–4 only;
//! `--no-optional` skips matplotlib.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail};

/// Arguments of `cargo xtask test`.
#[derive(clap::Args)]
pub struct Args {
    /// Interpreter used to create the virtualenv.
    #[arg(long, default_value = "python3")]
    pub python: String,
    /// Skip `cargo test --workspace` (run only the Python part).
    #[arg(long)]
    pub skip_rust: bool,
    /// Do not try to install the optional matplotlib.
    #[arg(long)]
    pub no_optional: bool,
    /// Extra arguments for pytest (e.g. `-k dynamics`).
    #[arg(last = true)]
    pub pytest_args: Vec<String>,
}

/// The packages the Python suite needs, from PyPI.
const REQUIRED: &[&str] = &[
    "maturin>=1.16,<2",
    "numpy",
    "pytest",
    // the property-based fuzz suite of the Python boundary (issue 29)
    "hypothesis",
    "mujoco>=3.3",
    "ray>=2.40",
    // `auditwheel show`: the wheel's manylinux tag checked against its symbols (issue 25)
    "auditwheel",
    // Pinocchio and the example-robot-data collection: the live comparisons, the
    // Pinocchio-convention helpers and the corpus test (issue 25)
    "pin",
    "example-robot-data",
    // neurobarrier.gym: the Gymnasium environments and their env checker (issue 27)
    "gymnasium>=1.0",
];
/// Packages some tests use when present (the plot of the paper example); each is
/// installed on its own and may fail.
const OPTIONAL: &[&str] = &["matplotlib"];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// Runs `cmd`, failing with `what` and the exit status unless it succeeds.
fn run(cmd: &mut Command, what: &str) -> Result<()> {
    eprintln!("== {what}");
    let status = cmd
        .status()
        .with_context(|| format!("{what}: cannot start {:?}", cmd.get_program()))?;
    if !status.success() {
        bail!("{what} failed ({status})");
    }
    Ok(())
}

/// Runs `cargo xtask test`.
pub fn run_tests(args: Args) -> Result<()> {
    let root = root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    if !args.skip_rust {
        run(
            Command::new(&cargo)
                .args(["test", "--workspace", "--locked"])
                .current_dir(&root),
            "cargo test --workspace",
        )?;
    }

    let venv = root.join("target").join("python-venv");
    let bin = venv.join("bin");
    let py = bin.join("python");
    if !py.is_file() {
        run(
            Command::new(&args.python).arg("-m").arg("venv").arg(&venv),
            &format!("{} -m venv {}", args.python, venv.display()),
        )?;
    }
    let pip = |pkgs: &[&str]| {
        let mut c = Command::new(&py);
        c.args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
        ])
        .args(pkgs);
        c
    };
    // the step's label names the packages from the list itself (without
    // their version bounds), so it cannot fall out of date
    let names: Vec<&str> = REQUIRED
        .iter()
        .map(|p| p.split(['>', '<', '=', '!', '~']).next().unwrap_or(p))
        .collect();
    run(
        &mut pip(REQUIRED),
        &format!("pip install {}", names.join(" ")),
    )?;
    if !args.no_optional {
        for p in OPTIONAL {
            if let Err(e) = run(&mut pip(&[p]), &format!("pip install {p} (optional)")) {
                eprintln!("   {e:#}; the tests that need {p} will be skipped");
            }
        }
    }

    let wheels = root.join("target").join("wheels");
    // Old wheels of other versions would make the install ambiguous.
    if wheels.is_dir() {
        for entry in std::fs::read_dir(&wheels).context("listing target/wheels")? {
            let path = entry?.path();
            if path.extension().is_some_and(|e| e == "whl") {
                std::fs::remove_file(&path)
                    .with_context(|| format!("removing {}", path.display()))?;
            }
        }
    }
    run(
        Command::new(bin.join("maturin"))
            .args(["build", "--release", "--locked", "--interpreter"])
            .arg(&py)
            .arg("--manifest-path")
            .arg(root.join("crates/python/Cargo.toml"))
            .arg("--out")
            .arg(&wheels)
            .current_dir(&root),
        "maturin build --release (crates/python)",
    )?;
    let wheel = std::fs::read_dir(&wheels)
        .context("listing target/wheels")?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.extension().is_some_and(|e| e == "whl"))
        .context("maturin wrote no wheel into target/wheels")?;
    run(
        Command::new(&py)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                "--force-reinstall",
                "--no-deps",
            ])
            .arg(&wheel),
        &format!("pip install {}", wheel.display()),
    )?;

    eprintln!("== pytest crates/python/tests");
    let status = Command::new(&py)
        .args(["-m", "pytest", "-q", "crates/python/tests"])
        .args(&args.pytest_args)
        .env("NEUROBARRIER_ROOT", &root)
        .current_dir(&root)
        .status()
        .context("cannot start pytest")?;
    match status.code() {
        Some(0) => Ok(()),
        Some(5) => bail!("pytest collected no tests: crates/python/tests is missing or empty"),
        _ => bail!("pytest failed ({status})"),
    }
}
