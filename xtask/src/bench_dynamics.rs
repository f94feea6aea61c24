//! `cargo xtask bench-dynamics`: time RNEA, CRBA, forward dynamics and NLE of a URDF.
//!
//! ```text
//! cargo xtask bench-dynamics --urdf FILE [--lock JOINT[=POS]]... [--json]
//! ```
//!
//! Draws `--states` (default 1000, at least 1000) seeded random states: q uniform within each
//! joint's position limits (±π for continuous joints or joints without limits), q̇ uniform
//! within ±velocity limit (±2 rad/s if none), q̈ uniform in ±3 rad/s², τ uniform within ±¼ of
//! the effort limit (±10 N·m if none). One repetition calls an algorithm once on every state,
//! in order; after one untimed warm-up repetition, `--reps` (default 15) timed repetitions
//! give `--reps` values of the mean time per call, and the command prints their median (and
//! range) in ns per call for each algorithm. Inputs and results pass through
//! [`std::hint::black_box`] so the optimiser cannot drop or hoist the calls.
//!
//! With `--json` the last line of stdout is
//! `{"dof":n,"rnea_ns":…,"crba_ns":…,"aba_ns":…,"nle_ns":…}` (medians; `aba_ns` is
//! `robot_model::forward_dynamics`, whatever method it uses).
//!
//! `cargo xtask` builds with `--release` (see `.cargo/config.toml`), so the times are those of
//! optimised code.

use std::hint::black_box;
use std::time::Instant;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot_model::{Data, JointKind, Model};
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

/// Random states, stored flat (`n × nv`, state-major) so one state is a contiguous slice.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct States {
    /// Degrees of freedom.
    pub nv: usize,
    /// Positions (rad or m).
    pub q: Vec<f64>,
    /// Velocities.
    pub v: Vec<f64>,
    /// Accelerations (for RNEA).
    pub a: Vec<f64>,
    /// Torques (for forward dynamics).
    pub tau: Vec<f64>,
}

impl States {
    /// Number of states.
    pub fn len(&self) -> usize {
        self.q.len() / self.nv.max(1)
    }

    fn slice<'a>(&self, x: &'a [f64], i: usize) -> &'a [f64] {
        &x[i * self.nv..(i + 1) * self.nv]
    }
}

/// Draws `n` states for `model` (see the module docs for the distributions).
pub(crate) fn random_states(model: &Model, n: usize, seed: u64) -> States {
    let nv = model.nv();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut s = States {
        nv,
        q: Vec::with_capacity(n * nv),
        v: Vec::with_capacity(n * nv),
        a: Vec::with_capacity(n * nv),
        tau: Vec::with_capacity(n * nv),
    };
    for _ in 0..n {
        for j in model.joints() {
            let (lo, hi) = match (j.kind, j.limits.position) {
                (JointKind::Continuous, _) | (_, None) => {
                    (-std::f64::consts::PI, std::f64::consts::PI)
                }
                (_, Some((lo, hi))) => (lo, hi),
            };
            let vel = j.limits.velocity.filter(|v| *v > 0.0).unwrap_or(2.0);
            let eff = j
                .limits
                .effort
                .filter(|e| *e > 0.0)
                .map_or(10.0, |e| e / 4.0);
            s.q.push(if hi > lo {
                rng.random_range(lo..=hi)
            } else {
                lo
            });
            s.v.push(rng.random_range(-vel..=vel));
            s.a.push(rng.random_range(-3.0..=3.0));
            s.tau.push(rng.random_range(-eff..=eff));
        }
    }
    s
}

/// Median of a non-empty list.
pub(crate) fn median(xs: &[f64]) -> f64 {
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Timing of one algorithm: mean ns per call of each timed repetition.
#[derive(Debug, Clone)]
pub(crate) struct Timing {
    /// Algorithm name.
    pub name: &'static str,
    /// ns per call, one value per repetition.
    pub per_rep_ns: Vec<f64>,
}

impl Timing {
    fn median(&self) -> f64 {
        median(&self.per_rep_ns)
    }
}

/// Times `f(i)` over every state index `i`, one warm-up plus `reps` timed repetitions.
fn time_it(name: &'static str, n: usize, reps: u32, mut f: impl FnMut(usize)) -> Timing {
    for i in 0..n {
        f(i);
    }
    let per_rep_ns = (0..reps)
        .map(|_| {
            let t0 = Instant::now();
            for i in 0..n {
                f(black_box(i));
            }
            t0.elapsed().as_secs_f64() * 1e9 / n as f64
        })
        .collect();
    Timing { name, per_rep_ns }
}

/// Times the four algorithms on `states`.
pub(crate) fn bench(model: &Model, states: &States, reps: u32) -> Vec<Timing> {
    let mut data = Data::new(model);
    let n = states.len();
    let (q, v, a, tau) = (&states.q, &states.v, &states.a, &states.tau);
    let s = states;
    vec![
        time_it("rnea", n, reps, |i| {
            black_box(robot_model::rnea(
                model,
                &mut data,
                black_box(s.slice(q, i)),
                black_box(s.slice(v, i)),
                black_box(s.slice(a, i)),
            ));
        }),
        time_it("crba", n, reps, |i| {
            black_box(robot_model::crba(
                model,
                &mut data,
                black_box(s.slice(q, i)),
            ));
        }),
        time_it("aba", n, reps, |i| {
            black_box(robot_model::forward_dynamics(
                model,
                &mut data,
                black_box(s.slice(q, i)),
                black_box(s.slice(v, i)),
                black_box(s.slice(tau, i)),
            ));
        }),
        time_it("nle", n, reps, |i| {
            black_box(robot_model::nonlinear_effects(
                model,
                &mut data,
                black_box(s.slice(q, i)),
                black_box(s.slice(v, i)),
            ));
        }),
    ]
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
pub(crate) fn json_line(dof: usize, timings: &[Timing]) -> String {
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
    let timings = bench(&model, &states, args.reps);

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
        let min = t.per_rep_ns.iter().copied().fold(f64::INFINITY, f64::min);
        let max = t
            .per_rep_ns
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let label = match t.name {
            "rnea" => "RNEA (inverse dynamics)",
            "crba" => "CRBA (mass matrix)",
            "aba" => "FD (forward dynamics)",
            _ => "NLE (C(q,q̇)q̇ + g)",
        };
        println!("{label:<26} {:>12.1} {min:>12.1} {max:>12.1}", t.median());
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

    fn model(rel: &str, locks: &[(String, f64)]) -> Model {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(rel);
        load_model(&path, &load_options(locks, false)).expect("model loads")
    }

    #[test]
    fn median_of_odd_and_even_lists() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), 2.5);
        assert_eq!(median(&[7.0]), 7.0);
    }

    #[test]
    fn states_respect_limits_and_are_deterministic() {
        let m = model("models/panda/panda.urdf", &[]);
        let s = random_states(&m, 1000, 9);
        assert_eq!(s.len(), 1000);
        assert_eq!(s, random_states(&m, 1000, 9));
        assert_ne!(s.q, random_states(&m, 1000, 10).q);
        for i in 0..s.len() {
            for (k, j) in m.joints().iter().enumerate() {
                let (lo, hi) = j.limits.position.unwrap();
                let vel = j.limits.velocity.unwrap();
                let eff = j.limits.effort.unwrap() / 4.0;
                let idx = i * s.nv + k;
                assert!((lo..=hi).contains(&s.q[idx]), "q out of limits");
                assert!(s.v[idx].abs() <= vel && s.a[idx].abs() <= 3.0 && s.tau[idx].abs() <= eff);
            }
        }
    }

    #[test]
    fn continuous_joint_samples_one_turn() {
        // A continuous joint without <limit>: positions in ±π, velocities in ±2 rad/s and
        // torques in ±10 N·m.
        let urdf = r#"<robot name="t">
          <link name="base"/>
          <joint name="spin" type="continuous">
            <parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
          </joint>
          <link name="a"><inertial><mass value="1"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
        </robot>"#;
        let m = Model::from_urdf_str(urdf, &load_options(&[], false)).expect("loads");
        let s = random_states(&m, 1000, 3);
        let pi = std::f64::consts::PI;
        assert!(s.q.iter().all(|q| q.abs() <= pi));
        assert!(
            s.q.iter().any(|q| q.abs() > 3.0),
            "the whole turn is sampled"
        );
        assert!(s.v.iter().all(|v| v.abs() <= 2.0) && s.tau.iter().all(|t| t.abs() <= 10.0));
    }

    #[test]
    fn json_summary_has_the_documented_keys() {
        let m = model("models/xia2019-2link/xia2019-2link.urdf", &[]);
        let s = random_states(&m, 1000, 1);
        let t = bench(&m, &s, 3);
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
