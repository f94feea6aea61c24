//! The scaling study ([`scaling`]; the runner's `cargo xtask scaling`): how
//! the DCRBF and the conventional RBF scale with the number of joints `n`,
//! measured rather than asserted.
//!
//! For `n = 1..=N` (default 7) and both networks (`m = 2` levels per input,
//! `d = 4` inputs per joint, the paper's grid) it reports
//!
//! * **nodes** (`n·m^d` for the DCRBF, eq. 34–36; `m^{dn}` for the
//!   conventional RBF, eq. 23–29), **weights** (`nodes × n` outputs) and
//!   **bytes** (`8·(weights + one regressor)`), all in overflow-checked `u128`;
//! * the **median control-step time**: one [`control::Controller::compute`]
//!   (regressor + τ) plus one [`control::Controller::adapt`] (weight update)
//!   of an [`control::IblfController`], timed over batches of steps cycling
//!   through precomputed in-barrier states, median over several repetitions;
//! * the **closed-loop real-time factor**: the same controller (fresh
//!   weights) at 1 kHz on an `n`-joint chain in sim's [`sim::Simulation`]
//!   (RK4 plant at 1 ms, zero-order hold, no disturbance; the same loop as a
//!   scenario run, trace and metrics included), `RTF = simulated time / wall
//!   time`. The chain is the first `n` joints of the
//!   7-DOF Panda (`models/panda/panda.urdf`, the other joints locked at
//!   their nominal pose, see below) or, with `--generated-chain` or when that file is missing, a
//!   generated spatial chain of `n` 1 kg links with alternating axes.
//!
//! A conventional entry whose bytes exceed `--max-bytes` (default 1 GiB, nn's
//! default limit) is reported as infeasible with the bytes it would need; nn's
//! own [`nn::NnError::TooLarge`] is reported the same way. A closed loop whose
//! estimated wall time exceeds `--rtf-budget` seconds is skipped with its
//! estimate.
//!
//! Outputs (the folder replaced as a whole, [`crate::harness::output`]):
//! `<out>/scaling.md`, `<out>/scaling.json` (entries with an
//! extra `rtf` field, plus the machine notes) and `<out>/scaling.{png,svg}`.
//! With `--json` the last stdout line is exactly
//! `[{"dof":n,"network":"dcrbf"|"rbf","nodes":…,"weights":…,"bytes":…,"step_ns":…|null,"infeasible":null|"reason"},…]`.
//!
//! The joint barrier is centred on each joint's range: the controller sees
//! `x1 = q − c` with `c` the mid-range, and `k_a` is 90 % of the half-range,
//! so the symmetric iBLF constraint `|x1| < k_a` is the URDF range shrunk by
//! 10 % (the Panda's joints 4 and 6 have ranges that exclude 0). The nominal
//! pose puts each joint a quarter of `k_a` off mid-range, alternating in sign
//! (so that the Panda's joints 1 and 3 are not collinear); the reference is
//! that pose plus `a_i sin(ω_i t)`, `a_i = min(0.1 k_a, 0.2)` rad. Gains:
//! `k1 = 10`, `k2_i = max(2, 50/(M⁻¹)_ii)` at the nominal pose, `Q = 10`,
//! `θ = 0.1`, smooth τ2, Fig. 2 input layout, zero initial weights; the
//! DCRBF is normalised unless `--normalise false`.
//!
//! Modules: [`types`] (options, results, sizes), [`chain`] (the plant and
//! its controller), [`measure`] (one entry), [`report`] (the outputs) and
//! [`bench`](mod@bench) (the `bench-dynamics` and `bench-step` timing studies).

use anyhow::{Context as _, bail};
use robot_model::{LoadOptions, Model};

use crate::harness::Progress;
use crate::harness::output;

pub mod bench;
pub mod chain;
pub mod measure;
pub mod report;
pub mod types;

pub use chain::generated_chain;
pub use report::{human_bytes, json_line};
pub use types::{D, DT, Entry, LEVELS, Network, ScalingOptions, ScalingResult, Sizes, sizes};

/// Measures every (n, network) pair for `n = 1..=max_dof` and writes
/// `scaling.md`, `scaling.json` and `scaling.{png,svg}` into `args.out`.
/// `progress("n = …, dcrbf|rbf", entries done, total)` is called after each
/// entry.
///
/// # Errors
/// Out-of-range options, a URDF that cannot be loaded or has too few
/// joints, or a failed write.
pub fn scaling(
    args: &ScalingOptions,
    progress: Option<Progress<'_>>,
) -> anyhow::Result<ScalingResult> {
    let mut notes = Vec::new();
    if args.max_dof == 0 || args.max_dof > nn::MAX_JOINTS {
        bail!(
            "--max-dof must be in 1..={}, got {}",
            nn::MAX_JOINTS,
            args.max_dof
        );
    }
    if !(args.rtf_seconds > 0.0 && args.rtf_seconds.is_finite()) {
        bail!("--rtf-seconds must be > 0, got {}", args.rtf_seconds);
    }
    if !(args.repetition_ms > 0.0 && args.repetition_ms.is_finite()) {
        bail!("--repetition-ms must be > 0, got {}", args.repetition_ms);
    }
    // The folder is checked (and locked) before the measurements.
    let stage = output::begin(&args.out, &["scaling.md", "scaling.json"])?;
    let urdf = args
        .urdf
        .clone()
        .unwrap_or_else(|| chain::crate_root().join("models/panda/panda.urdf"));
    let arm = if args.generated_chain {
        None
    } else if urdf.exists() {
        let full = Model::from_urdf_file(&urdf, &LoadOptions::default())
            .with_context(|| format!("loading {}", urdf.display()))?;
        Some(chain::Arm {
            path: urdf.clone(),
            full,
        })
    } else if args.urdf.is_some() {
        bail!("{} not found", urdf.display());
    } else {
        notes.push(format!(
            "{} not found, using a generated chain",
            urdf.display()
        ));
        None
    };
    if let Some(a) = arm.as_ref().filter(|a| a.full.nv() < args.max_dof) {
        bail!(
            "{} has {} joints, fewer than --max-dof {}",
            urdf.display(),
            a.full.nv(),
            args.max_dof
        );
    }
    let chain_desc = match &arm {
        Some(_) => format!(
            "first n joints of {} (the others locked at their nominal pose)",
            urdf.strip_prefix(chain::crate_root())
                .unwrap_or(&urdf)
                .display()
        ),
        None => {
            "generated n-link chain (1 kg, 0.3 m links along x, alternating z/y axes)".to_string()
        }
    };
    let mut entries = Vec::new();
    for n in 1..=args.max_dof {
        for net in [Network::Dcrbf, Network::Rbf] {
            let e = measure::measure(args, arm.as_ref(), n, net)?;
            if let Some(p) = progress {
                let what = format!(
                    "n = {n}, {net:?}: step {}, RTF {}{}",
                    report::fmt_ns(e.step_ns),
                    report::fmt_rtf(e.rtf),
                    e.infeasible
                        .as_ref()
                        .or(e.rtf_note.as_ref())
                        .map_or_else(String::new, |n| format!(" ({n})"))
                );
                p(&what, entries.len() as u64 + 1, 2 * args.max_dof as u64);
            }
            entries.push(e);
        }
    }
    let machine = report::machine_notes();
    let md = report::markdown(&entries, &chain_desc, &machine, args.normalise);
    output::write_file(&stage, "scaling.md", md.as_bytes())?;
    let json = serde_json::json!({
        "levels_per_input": LEVELS.len(),
        "inputs_per_joint": D,
        "chain": chain_desc,
        "normalised_dcrbf": args.normalise,
        "dt_s": DT,
        "rtf_seconds": args.rtf_seconds,
        "machine": machine,
        "entries": entries,
    });
    output::write_file(
        &stage,
        "scaling.json",
        (serde_json::to_string_pretty(&json)? + "\n").as_bytes(),
    )?;
    report::plot(stage.path(), &entries)?;
    output::commit(stage)?;
    Ok(ScalingResult {
        entries,
        markdown: md,
        notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scaling::chain::Chain;
    use robot_model::Data;

    #[test]
    fn sizes_match_the_closed_forms_and_notes_figures() {
        // NOTES.md: conventional weights n·m^{4n}·8 B = 4 KB at n = 2, 42 MB at
        // n = 5, 0.8 GB at n = 6, 15 GB at n = 7; DCRBF n = 7: n²m⁴ = 784 weights.
        let w_bytes = |n| {
            let s = sizes(Network::Rbf, n, 2, 4).unwrap();
            s.weights * 8
        };
        assert_eq!(w_bytes(2), 4096);
        assert_eq!(w_bytes(5), 5 * (1 << 20) * 8);
        assert!((w_bytes(5) as f64 / 1e6 - 42.0).abs() < 0.5);
        assert!((w_bytes(6) as f64 / 1e9 - 0.805).abs() < 0.001);
        assert!((w_bytes(7) as f64 / 1e9 - 15.03).abs() < 0.01);
        let d7 = sizes(Network::Dcrbf, 7, 2, 4).unwrap();
        assert_eq!(
            (d7.nodes, d7.weights, d7.bytes),
            (112, 784, (784 + 112) * 8)
        );
        let c2 = sizes(Network::Rbf, 2, 2, 4).unwrap();
        assert_eq!((c2.nodes, c2.weights, c2.bytes), (256, 512, 768 * 8));
        // The paper's 2-joint DCRBF: 32 nodes.
        assert_eq!(sizes(Network::Dcrbf, 2, 2, 4).unwrap().nodes, 32);
    }

    #[test]
    fn sizes_agree_with_nn_size_module() {
        for n in 1..=7 {
            let c = sizes(Network::Rbf, n, 2, 4).unwrap();
            let nodes = nn::size::conventional_nodes(n, &[2; 4]).unwrap();
            assert_eq!(c.nodes, nodes);
            assert_eq!(Some(c.bytes), nn::size::network_bytes(nodes, n));
            let d = sizes(Network::Dcrbf, n, 2, 4).unwrap();
            assert_eq!(Some(d.nodes), nn::size::dcrbf_nodes(n, &[2; 4]));
        }
    }

    #[test]
    fn sizes_overflow_is_none_not_a_wrap() {
        assert!(sizes(Network::Rbf, 16, 10, 16).is_none());
        assert!(sizes(Network::Rbf, 8, 16, 4).is_none()); // 2^128 nodes
        assert!(sizes(Network::Rbf, 7, 16, 4).is_some()); // 2^112 nodes ·8·8 fits
    }

    #[test]
    fn json_line_has_exactly_the_issue_keys() {
        let e = |net, step: Option<f64>, inf: Option<&str>| Entry {
            dof: 3,
            network: net,
            nodes: 4096,
            weights: 12288,
            bytes: 131072,
            step_ns: step,
            infeasible: inf.map(str::to_string),
            rtf: Some(500.0),
            rtf_note: Some("x".into()),
            regressor_ns: Some(5.0),
            plant_step_ns: Some(6.0),
        };
        let line = json_line(&[
            e(Network::Dcrbf, Some(12.5), None),
            e(Network::Rbf, None, Some("too big")),
        ])
        .unwrap();
        assert!(!line.contains('\n'));
        let v: serde_json::Value = serde_json::from_str(&line).unwrap();
        let arr = v.as_array().unwrap();
        assert_eq!(arr.len(), 2);
        for row in arr {
            let mut keys: Vec<&str> = row
                .as_object()
                .unwrap()
                .keys()
                .map(String::as_str)
                .collect();
            keys.sort_unstable();
            assert_eq!(
                keys,
                [
                    "bytes",
                    "dof",
                    "infeasible",
                    "network",
                    "nodes",
                    "step_ns",
                    "weights"
                ]
            );
        }
        assert_eq!(arr[0]["network"], "dcrbf");
        assert_eq!(arr[0]["step_ns"], 12.5);
        assert!(arr[0]["infeasible"].is_null());
        assert_eq!(arr[1]["network"], "rbf");
        assert!(arr[1]["step_ns"].is_null());
        assert_eq!(arr[1]["infeasible"], "too big");
        assert_eq!(arr[1]["nodes"], 4096);
    }

    #[test]
    fn bytes_beyond_u64_serialise_as_json_integers() {
        let s = sizes(Network::Rbf, 7, 16, 4).unwrap();
        let e = Entry {
            dof: 7,
            network: Network::Rbf,
            nodes: s.nodes,
            weights: s.weights,
            bytes: s.bytes,
            step_ns: None,
            infeasible: Some("x".into()),
            rtf: None,
            rtf_note: None,
            regressor_ns: None,
            plant_step_ns: None,
        };
        let line = json_line(&[e]).unwrap();
        assert!(line.contains(&format!("\"bytes\":{}", s.bytes)), "{line}");
    }

    #[test]
    fn human_bytes_units() {
        assert_eq!(human_bytes(999), "999 B");
        assert_eq!(human_bytes(6144), "6.144 kB");
        assert_eq!(human_bytes(15_032_385_536), "15.032 GB");
    }

    #[test]
    fn generated_chain_loads_with_n_joints() {
        for n in [1, 4, 7] {
            let m = Model::from_urdf_str(&generated_chain(n), &LoadOptions::default()).unwrap();
            assert_eq!(m.nv(), n);
            assert!((m.total_mass() - n as f64).abs() < 1e-12);
        }
        // One link: a uniform rod about its end, M = m l²/3 (closed form).
        let one = Model::from_urdf_str(&generated_chain(1), &LoadOptions::default()).unwrap();
        let mut data = Data::new(&one);
        let m = robot_model::crba(&one, &mut data, &[0.3]);
        assert!((m[(0, 0)] - 0.3 * 0.3 / 3.0).abs() < 1e-12, "{}", m[(0, 0)]);
    }

    #[test]
    fn chain_reference_is_the_documented_sinusoid_in_controller_coordinates() {
        // Generated chain: ranges ±2.5 rad, so c = 0, k_a = 0.45·5 = 2.25 rad,
        // o_i = ±k_a/4 = ±0.5625 rad (+ for even i), a_i = min(0.225, 0.2) = 0.2 rad,
        // ω_i = 0.8 + 0.15 i rad/s.
        let chain = Chain::new(None, 3).unwrap();
        let t = 0.7;
        let (mut xd, mut xdd, mut xddd) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        chain.reference(t, &mut xd, &mut xdd, &mut xddd);
        for i in 0..3 {
            let o = if i % 2 == 0 { 0.5625 } else { -0.5625 };
            let w = 0.8 + 0.15 * i as f64;
            assert!((xd[i] - (o + 0.2 * (w * t).sin())).abs() < 1e-15, "x_d {i}");
            assert!((xdd[i] - 0.2 * w * (w * t).cos()).abs() < 1e-15, "ẋ_d {i}");
            assert!(
                (xddd[i] + 0.2 * w * w * (w * t).sin()).abs() < 1e-15,
                "ẍ_d {i}"
            );
        }
        assert_eq!(chain.centre, [0.0; 3]);
        assert_eq!(chain.ka, [2.25; 3]);
    }

    #[test]
    fn end_to_end_on_a_generated_chain_writes_every_output() {
        let out_tmp = tempfile::Builder::new()
            .prefix("nb-scaling-e2e-")
            .tempdir()
            .unwrap();
        let out = out_tmp.path().join("e2e");
        let args = ScalingOptions {
            max_dof: 2,
            out: out.clone(),
            max_bytes: 4096,
            repetitions: 3,
            repetition_ms: 0.2,
            rtf_seconds: 0.02,
            // No wall-clock budget: the closed loop always runs, however slow a
            // loaded machine makes the measured step.
            rtf_budget: f64::INFINITY,
            urdf: None,
            generated_chain: true,
            normalise: true,
        };
        scaling(&args, None).unwrap();
        let j: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("scaling.json")).unwrap())
                .unwrap();
        let e = j["entries"].as_array().unwrap();
        assert_eq!(e.len(), 4);
        // n = 2 conventional: 6144 B > 4096 B budget, reported, not built.
        assert_eq!(e[3]["bytes"], 6144);
        assert!(e[3]["step_ns"].is_null());
        assert!(e[3]["infeasible"].as_str().unwrap().contains("6144 B"));
        for entry in &e[..3] {
            assert!(entry["step_ns"].as_f64().unwrap() > 0.0);
            assert!(
                entry["rtf"].as_f64().unwrap() > 0.0,
                "closed loop ran: {entry}"
            );
        }
        for f in ["scaling.md", "scaling.png", "scaling.svg"] {
            assert!(out.join(f).is_file(), "{f}");
        }
        std::fs::remove_dir_all(&out).unwrap();
    }
}
