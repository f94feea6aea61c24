//! A SIGKILL at any point of writing a run's outputs into a used folder
//! leaves either the complete old set or the complete new set (issue 14).
//!
//! The writer is the helper binary `nb-write-child` (tests/src/bin), which
//! pauses at a named point (stage created, after each file, before the
//! commit, between the two renames of the swap, after the swap) and is
//! killed there with `Child::kill` (SIGKILL on Unix). The next writer's
//! recovery (`sim::output::recover`, which `StagedDir::begin` runs) must
//! then find a whole set: the old one for every point before the new set is
//! renamed into place, the new one after.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The paper's DCRBF scenario cut to 0.1 s with the given seed; `fig6`
/// switches the Fig. 6 samples on, so the new set has one file more than the
/// old (a stale file would show). Written into `dir` (the URDF path made
/// absolute).
fn scenario(dir: &Path, tag: &str, seed: u64, fig6: bool) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../models/xia2019-2link/paper-dcrbf.toml")
        .canonicalize()
        .unwrap();
    let mut t: toml::Table = std::fs::read_to_string(&src).unwrap().parse().unwrap();
    t.insert("duration".into(), 0.1.into());
    t.insert("seed".into(), toml::Value::Integer(seed as i64));
    let urdf = src.parent().unwrap().join("xia2019-2link.urdf");
    let mut robot = t["robot"].as_table().unwrap().clone();
    robot.insert("urdf".into(), urdf.display().to_string().into());
    t.insert("robot".into(), robot.into());
    let mut output = t["output"].as_table().unwrap().clone();
    output.insert("fig6_samples".into(), fig6.into());
    output.insert(
        "metrics_window".into(),
        toml::Value::Array(vec![0.0.into(), 0.1.into()]),
    );
    t.insert("output".into(), output.into());
    let p = dir.join(format!("{tag}.toml"));
    std::fs::write(&p, toml::to_string(&t).unwrap()).unwrap();
    p
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// A complete output set: its file names and `trace.csv`; `metrics.json`
/// must parse and carry the set's seed.
#[derive(Debug, PartialEq)]
struct Set {
    names: Vec<String>,
    trace: Vec<u8>,
    seed: u64,
}

fn read_set(dir: &Path) -> Set {
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("metrics.json")).unwrap()).unwrap();
    Set {
        names: names(dir),
        trace: std::fs::read(dir.join("trace.csv")).unwrap(),
        seed: m["provenance"]["seed"].as_u64().unwrap(),
    }
}

fn child(scenario: &Path, target: &Path, point: &str) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_nb-write-child"))
        .arg(scenario)
        .arg(target)
        .arg(point)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .unwrap()
}

#[test]
fn sigkill_at_every_point_leaves_the_old_or_the_new_set_whole() {
    // A directory of this test's own (a unique name: no other process's run
    // of this test can remove or write into it).
    let tmp = tempfile::Builder::new()
        .prefix("nb-kill-")
        .tempdir()
        .unwrap();
    let root = tmp.path().to_path_buf();
    std::fs::create_dir_all(root.join("outs")).unwrap();
    let old_s = scenario(&root, "old", 1, false);
    let new_s = scenario(&root, "new", 2, true);
    // The two reference sets, each written by an uninterrupted writer.
    let reference = |s: &PathBuf, tag: &str| -> Set {
        let dir = root.join(tag);
        let st = child(s, &dir, "none").wait_with_output().unwrap();
        assert!(st.status.success());
        read_set(&dir)
    };
    let old = reference(&old_s, "ref-old");
    let new = reference(&new_s, "ref-new");
    assert_ne!(old.trace, new.trace);
    assert!(new.names.contains(&"approximation_samples.csv".to_owned()));
    assert!(!old.names.contains(&"approximation_samples.csv".to_owned()));

    let target = root.join("outs/run");
    let points = [
        ("staged", false),
        ("file:trace.csv", false),
        ("file:metrics.json", false),
        ("file:scenario.toml", false),
        ("written", false),
        ("backup", false),
        ("in-place", true),
    ];
    for (point, expect_new) in points {
        // The used folder: the old set, written completely.
        let _ = std::fs::remove_dir_all(&target);
        assert!(child(&old_s, &target, "none").wait().unwrap().success());
        assert_eq!(read_set(&target), old);

        let mut c = child(&new_s, &target, point);
        let mut line = String::new();
        BufReader::new(c.stdout.take().unwrap())
            .read_line(&mut line)
            .unwrap();
        assert_eq!(line.trim(), format!("paused {point}"));
        c.kill().unwrap();
        let status = c.wait().unwrap();
        assert!(
            !status.success(),
            "{point}: the writer must have been killed"
        );

        // Before any recovery the target is whole, except between the two
        // renames, where it is absent and the backup holds the old set.
        if point == "backup" {
            assert!(!target.exists(), "{point}");
        } else {
            assert_eq!(
                &read_set(&target),
                if expect_new { &new } else { &old },
                "{point}"
            );
        }
        sim::output::recover(&target).unwrap();
        let got = read_set(&target);
        assert_eq!(&got, if expect_new { &new } else { &old }, "{point}");
        // Nothing else is left beside the target but its lock file.
        assert_eq!(
            names(&root.join("outs")),
            [".run.nb-lock", "run"],
            "{point}"
        );
        // And the next writer replaces it with the new set.
        assert!(child(&new_s, &target, "none").wait().unwrap().success());
        assert_eq!(read_set(&target), new, "{point}: rerun");
    }
    tmp.close().unwrap();
}
