//! `cargo xtask bench-dynamics`: time RNEA, CRBA, forward dynamics and NLE of a URDF.
//!
//! ```text
//! cargo xtask bench-dynamics --urdf FILE [--lock JOINT[=POS]]... [--json]
//! ```
//!
//! Draws `--states` (default 1000, at least 1000) seeded random states
//! ([`experiments::scaling::bench::random_states`]) and times the four algorithms on them
//! ([`experiments::scaling::bench::bench_dynamics`]): after one untimed warm-up repetition over
//! every state, `--reps` (default 15) timed repetitions give `--reps` values of the mean
//! time per call, and the command prints their median (and range) in ns per call for each
//! algorithm.
//!
//! With `--json` the last line of stdout is
//! `{"dof":n,"rnea_ns":…,"crba_ns":…,"aba_ns":…,"nle_ns":…}` (medians; `aba_ns` is
//! `robot_model::forward_dynamics`, whatever method it uses).
//!
//! `cargo xtask` builds with `--release` (see `.cargo/config.toml`), so the times are those of
//! optimised code.

use experiments::scaling::bench::{Timing, bench_dynamics, random_states};
use serde::Serialize;

use crate::dynamics::UrdfArgs;

/// Arguments of `cargo xtask bench-dynamics`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The robot.
    #[command(flatten)]
    pub robot: UrdfArgs,
    /// Print a JSON summary as the last line.
    #[arg(long)]
    pub json: bool,
    /// Number of random states (at least 1000).
    #[arg(long, default_value_t = 1000, value_parser = clap::value_parser!(u32).range(1000..))]
    pub states: u32,
    /// Number of timed repetitions over all states (at least 3).
    #[arg(long, default_value_t = 15, value_parser = clap::value_parser!(u32).range(3..))]
    pub reps: u32,
    /// Seed of the state generator (ChaCha8).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

/// The `--json` summary: medians in ns per call, fields in the documented order.
#[derive(Debug, Serialize)]
struct Summary {
    dof: usize,
    rnea_ns: f64,
    crba_ns: f64,
    aba_ns: f64,
    nle_ns: f64,
}

/// The `--json` summary line, `{"dof":n,"rnea_ns":…,"crba_ns":…,"aba_ns":…,"nle_ns":…}`
/// (medians rounded to 0.1 ns).
fn json_line(dof: usize, timings: &[Timing]) -> String {
    let get = |name: &str| {
        let m = timings
            .iter()
            .find(|t| t.name == name)
            .map_or(f64::NAN, Timing::median);
        (m * 10.0).round() / 10.0
    };
    let summary = Summary {
        dof,
        rnea_ns: get("rnea"),
        crba_ns: get("crba"),
        aba_ns: get("aba"),
        nle_ns: get("nle"),
    };
    serde_json::to_string(&summary).expect("a struct of numbers serialises")
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let model = args.robot.load()?;
    let nv = model.require_dof()?;
    robot_model::input::buffer_bytes(
        &format!("{} states × {nv} joints × 4 vectors of f64", args.states),
        &[u64::from(args.states), nv as u64, 4],
        8,
        robot_model::input::DEFAULT_MAX_BUFFER_BYTES,
    )?;
    let n = args.states as usize;
    let states = random_states(&model, n, args.seed);
    let timings = bench_dynamics(&model, &states, args.reps);

    println!(
        "{} ({} DOF): {} random states (seed {}), {} repetitions",
        args.robot.urdf.display(),
        model.nv(),
        n,
        args.seed,
        args.reps
    );
    println!(
        "{:<26} {:>12} {:>12} {:>12}",
        "algorithm", "median ns", "min ns", "max ns"
    );
    for t in &timings {
        let label = match t.name.as_str() {
            "rnea" => "RNEA (inverse dynamics)",
            "crba" => "CRBA (mass matrix)",
            "aba" => "FD (forward dynamics)",
            _ => "NLE (C(q,q̇)q̇ + g)",
        };
        println!(
            "{label:<26} {:>12.1} {:>12.1} {:>12.1}",
            t.median(),
            t.min(),
            t.max()
        );
    }
    if args.json {
        println!("{}", json_line(model.nv(), &timings));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{load_model, load_options};
    use std::path::Path;

    fn model(rel: &str, locks: &[(String, f64)]) -> robot_model::Model {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(rel);
        load_model(&path, &load_options(locks, false)).expect("model loads")
    }

    #[test]
    fn json_summary_has_the_documented_keys() {
        let m = model("models/xia2019-2link/xia2019-2link.urdf", &[]);
        let s = random_states(&m, 1000, 1);
        let t = bench_dynamics(&m, &s, 3);
        let v: serde_json::Value = serde_json::from_str(&json_line(m.nv(), &t)).unwrap();
        let line = json_line(m.nv(), &t);
        let order: Vec<usize> = [
            "\"dof\"",
            "\"rnea_ns\"",
            "\"crba_ns\"",
            "\"aba_ns\"",
            "\"nle_ns\"",
        ]
        .iter()
        .map(|k| line.find(k).expect("key present"))
        .collect();
        assert!(
            order.windows(2).all(|w| w[0] < w[1]),
            "documented key order: {line}"
        );
        assert_eq!(v.as_object().unwrap().len(), 5);
        assert_eq!(v["dof"], 2);
        for k in ["aba_ns", "crba_ns", "nle_ns", "rnea_ns"] {
            assert!(v[k].as_f64().unwrap() > 0.0, "{k}");
        }
    }
}
