//! The README's "Batched runs" figures and docs/gym.md's vector-environment
//! figures, generated from the committed `bench-batch` reports
//! (`docs/bench-batch/run{1,2,3}.json`, three consecutive runs): the text
//! between `<!-- bench-batch:begin -->` and `<!-- bench-batch:end -->` in
//! the README and between `<!-- bench-batch-vecenv:begin -->` and
//! `<!-- bench-batch-vecenv:end -->` in docs/gym.md must be, line for
//! line, what [`readme_block`] and [`gym_block`] make of those reports; the
//! test below checks it, and that the reports are of one clean commit and
//! meet every target they state, so no figure or claim there is typed by
//! hand. After three new runs (`cargo xtask bench-batch --out …` on a clean
//! tree), copy their reports over these three files and run this test: on
//! a mismatch it prints the blocks to paste.

use std::fmt::Write as _;

use serde_json::Value;

/// The reports' directory and file names, from the workspace root.
const REPORTS: [&str; 3] = [
    "docs/bench-batch/run1.json",
    "docs/bench-batch/run2.json",
    "docs/bench-batch/run3.json",
];

fn f(v: &Value, path: &[&str]) -> f64 {
    let mut x = v;
    for p in path {
        x = &x[*p];
    }
    x.as_f64()
        .unwrap_or_else(|| panic!("report field {path:?} is not a number: {x}"))
}

fn nums(v: &Value, path: &[&str]) -> Vec<f64> {
    let mut x = v;
    for p in path {
        x = &x[*p];
    }
    x.as_array()
        .unwrap_or_else(|| panic!("report field {path:?} is not an array"))
        .iter()
        .map(|y| y.as_f64().unwrap())
        .collect()
}

fn range(xs: impl IntoIterator<Item = f64>) -> (f64, f64) {
    xs.into_iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        })
}

/// The vector environment's steps/s of `mode` at `envs` environments.
fn vec_rate(r: &Value, mode: &str, envs: u64) -> f64 {
    r["vec_env"]["cases"]
        .as_array()
        .expect("the report measured the vector environment")
        .iter()
        .find(|c| c["mode"] == mode && c["num_envs"] == envs)
        .and_then(|c| c["steps_per_s"].as_f64())
        .unwrap_or_else(|| panic!("no {mode} case at {envs} environments"))
}

/// `hh:mm` of a report's `written_utc` (`YYYY-MM-DDThh:mm:ssZ`).
fn written(r: &Value) -> (&str, &str) {
    let w = r["provenance"]["written_utc"]
        .as_str()
        .expect("written_utc");
    (&w[..10], &w[11..16])
}

/// The README block of the three reports `r` (module doc).
fn readme_block(r: &[Value; 3]) -> String {
    let (day, first) = written(&r[0]);
    let (_, last) = written(&r[2]);
    let commit = &r[0]["provenance"]["git_commit"].as_str().expect("commit")[..8];
    let mujoco = r[0]["plant_panda"]["mujoco"]["output"]["mujoco_version"]
        .as_str()
        .expect("MuJoCo was measured");
    let mujoco = mujoco.rsplit_once('.').map_or(mujoco, |(mm, _)| mm);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Reports written {day} {first}–{last} UTC, commit {commit}:\n"
    );
    s.push_str("| measure | run 1 | run 2 | run 3 | issue 27's target |\n");
    s.push_str("|---|---:|---:|---:|---:|\n");
    let row = |label: &str, cell: &dyn Fn(usize, &Value) -> String, target: &str| {
        let cells: Vec<String> = r.iter().enumerate().map(|(i, x)| cell(i, x)).collect();
        format!("| {label} | {} | {target} |\n", cells.join(" | "))
    };
    s += &row(
        "2-link, 30 s runs: batched / single runs/s",
        &|_, x| {
            let t = &x["two_link"];
            format!(
                "{:.2} ({:.1} / {:.1})",
                f(t, &["ratio"]),
                f(t, &["batched_runs_per_s"]),
                f(t, &["single_runs_per_s"])
            )
        },
        "≥ 3",
    );
    s += &row(
        "Panda, 20 s runs: batched / single runs/s",
        &|_, x| {
            let t = &x["panda"];
            format!(
                "{:.2} ({:.2} / {:.2})",
                f(t, &["ratio"]),
                f(t, &["batched_runs_per_s"]),
                f(t, &["single_runs_per_s"])
            )
        },
        "≥ 2.5",
    );
    s += &row(
        &format!("Panda plant, open loop: batched / MuJoCo {mujoco} `rollout` steps/s"),
        &|i, x| {
            let p = &x["plant_panda"];
            let ratio = f(p, &["ratio_vs_mujoco"]);
            if i == 0 {
                format!(
                    "{ratio:.1} ({:.0} k / {:.1} k)",
                    f(p, &["batched_steps_per_s"]) / 1e3,
                    f(p, &["mujoco", "steps_per_s"]) / 1e3
                )
            } else {
                format!("{ratio:.1}")
            }
        },
        "≥ 1",
    );
    s += &row(
        "2-link vector env, torque mode, 2 threads: best steps/s (of 256, 1 024, 4 096 envs)",
        &|_, x| {
            format!(
                "{:.2} M",
                f(x, &["vec_env", "best_torque_steps_per_s"]) / 1e6
            )
        },
        "≥ 10⁶",
    );
    let rounds = f(&r[0]["two_link"], &["rounds"]);
    let single = range(
        r.iter()
            .flat_map(|x| nums(&x["two_link"], &["single_runs_per_s_rounds"])),
    );
    // each round's batched against its single, measured back to back
    let per_round = |arm: &str| {
        range(r.iter().flat_map(|x| {
            let s = nums(&x[arm], &["single_runs_per_s_rounds"]);
            let b = nums(&x[arm], &["batched_runs_per_s_rounds"]);
            s.into_iter().zip(b).map(|(s, b)| b / s).collect::<Vec<_>>()
        }))
    };
    let (two, panda) = (per_round("two_link"), per_round("panda"));
    let res_big = range(r.iter().map(|x| vec_rate(x, "residual", 4096) / 1e6));
    let res_small = range(
        r.iter()
            .flat_map(|x| [256, 1024].map(|n| vec_rate(x, "residual", n) / 1e6)),
    );
    let _ = write!(
        s,
        "\nEach ratio is of medians over {rounds} rounds that alternate the engines in one \
         process; the single engine's 2-link rounds ranged over {:.1}–{:.1} runs/s in the \
         three runs, and each round's batched runs/s against its single ones, measured back \
         to back, gave {:.2}–{:.2} on the 2-link arm and {:.2}–{:.2} on the Panda. The vector \
         environment's residual mode gave {:.2}–{:.2} M steps/s at 4 096 environments and \
         {:.2}–{:.2} M at 256 and 1 024.\n",
        single.0,
        single.1,
        two.0,
        two.1,
        panda.0,
        panda.1,
        res_big.0,
        res_big.1,
        res_small.0,
        res_small.1
    );
    s
}

/// The docs/gym.md block of the three reports `r` (module doc).
fn gym_block(r: &[Value; 3]) -> String {
    let (day, first) = written(&r[0]);
    let (_, last) = written(&r[2]);
    let commit = &r[0]["provenance"]["git_commit"].as_str().expect("commit")[..8];
    let per_mode = |mode: &str| -> String {
        [256, 1024, 4096]
            .map(|n| {
                let (lo, hi) = range(r.iter().map(|x| vec_rate(x, mode, n) / 1e6));
                format!("{lo:.2}–{hi:.2}")
            })
            .join(" / ")
    };
    let below = |mode: &str, n: u64| r.iter().filter(|x| vec_rate(x, mode, n) < 1e6).count();
    let below: Vec<String> = [("torque", 4096), ("residual", 1024), ("residual", 4096)]
        .into_iter()
        .filter(|&(m, n)| below(m, n) > 0)
        .map(|(m, n)| {
            let envs = if n == 4096 { "4 096" } else { "1 024" };
            format!(
                "the {m} mode at {envs} environments in {} of them",
                below(m, n)
            )
        })
        .collect();
    let below = if below.is_empty() {
        "Every figure is above 10⁶ steps/s.".to_owned()
    } else {
        format!(
            "Below 10⁶ steps/s (the target is the best torque-mode figure of a run): {}.",
            below.join(", ")
        )
    };
    format!(
        "In the three runs of the README's table ({day}, reports written {first}–{last} UTC, \
         commit {commit}, `docs/bench-batch/`) the torque mode gave {} M steps/s and the \
         residual mode {} M at 256 / 1 024 / 4 096 environments. {below}\n",
        per_mode("torque"),
        per_mode("residual")
    )
}

/// The text between `<!-- {tag}:begin -->` and `<!-- {tag}:end -->`, trimmed of
/// the blank lines around it.
fn block<'a>(text: &'a str, tag: &str) -> &'a str {
    let (_, rest) = text
        .split_once(&format!("<!-- {tag}:begin -->"))
        .unwrap_or_else(|| panic!("no {tag} block"));
    let (b, _) = rest
        .split_once(&format!("<!-- {tag}:end -->"))
        .unwrap_or_else(|| panic!("the {tag} block is not closed"));
    b.trim_matches('\n')
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reports() -> [Value; 3] {
        let root = crate::reproduce::workspace_root();
        REPORTS.map(|p| {
            let text = std::fs::read_to_string(root.join(p)).unwrap_or_else(|e| panic!("{p}: {e}"));
            serde_json::from_str(&text).unwrap_or_else(|e| panic!("{p}: {e}"))
        })
    }

    #[test]
    fn the_reports_are_three_consecutive_clean_runs_that_meet_every_target() {
        let r = reports();
        let commit = r[0]["provenance"]["git_commit"].as_str().unwrap();
        let mut last = String::new();
        for (i, x) in r.iter().enumerate() {
            let p = &x["provenance"];
            assert_eq!(p["git_commit"].as_str(), Some(commit), "run {}", i + 1);
            assert_eq!(p["git_dirty"], Value::Bool(false), "run {}", i + 1);
            let w = p["written_utc"].as_str().unwrap().to_owned();
            assert!(w > last, "run {} is not after run {i}", i + 1);
            last = w;
            for (name, t) in x["targets"].as_object().unwrap() {
                let (m, target) = (t["measured"].as_f64(), t["target"].as_f64().unwrap());
                assert!(
                    m.is_some_and(|m| m >= target),
                    "run {}: {name} = {m:?} misses its target {target}",
                    i + 1
                );
            }
            for arm in ["two_link", "panda"] {
                assert_eq!(x[arm]["records_agree"], Value::Bool(true), "run {}", i + 1);
            }
        }
    }

    #[test]
    fn the_readme_and_gym_blocks_are_generated_from_the_reports() {
        let root = crate::reproduce::workspace_root();
        let r = reports();
        let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
        let want = readme_block(&r);
        assert_eq!(
            block(&readme, "bench-batch"),
            want.trim_matches('\n'),
            "README's bench-batch block differs from the reports; it should read:\n{want}"
        );
        let gym = std::fs::read_to_string(root.join("docs/gym.md")).unwrap();
        let want = gym_block(&r);
        assert_eq!(
            block(&gym, "bench-batch-vecenv"),
            want.trim_matches('\n'),
            "docs/gym.md's block differs from the reports; it should read:\n{want}"
        );
    }
}
