//! Shared helpers of the integration tests: the in-crate test robots, seeded random states,
//! and what the Pinocchio golden tests share (the workspace root, the URDF checksum).
#![allow(dead_code)]

use neurobarrier_robot_model::lanes::{LANES, Lanes};
use neurobarrier_robot_model::{LaneModel, LoadOptions, Model, Payload};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::{Path, PathBuf};

/// The workspace root (the golden files name their URDFs relative to it).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// FNV-1a, 64 bit: the golden scripts (`scripts/pinocchio_golden*.py`) store it for their
/// URDF, so a URDF edited after generation is caught.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Path of a test URDF in tests/urdf/.
pub fn urdf_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/urdf")
        .join(name)
}

/// Loads a test URDF with options.
pub fn load_with(name: &str, opts: &LoadOptions) -> Model {
    Model::from_urdf_file(urdf_path(name), opts).unwrap_or_else(|e| panic!("{name}: {e}"))
}

pub fn two_link() -> Model {
    load_with("two_link.urdf", &LoadOptions::default())
}

pub fn chain6() -> Model {
    load_with("chain6.urdf", &LoadOptions::default())
}

pub fn chain7() -> Model {
    load_with("chain7.urdf", &LoadOptions::default())
}

/// The branching tree with its mimic finger locked half open.
pub fn tree() -> Model {
    load_with(
        "tree.urdf",
        &LoadOptions::default().lock("finger_right_joint", 0.02),
    )
}

/// The branching tree with its mimic finger modelled (a follower of `finger_left_joint`).
pub fn tree_mimic() -> Model {
    load_with("tree.urdf", &LoadOptions::default())
}

/// A tree that exercises every mimic arrangement (`mimic_zoo.urdf`): a chain of followers
/// with multipliers and offsets (`f1` follows `a1` by 0.5 q + 0.2, `f2` follows `f1`), an
/// independent joint (`a2`) below a follower, a prismatic follower of a revolute joint
/// (`slide`), and a follower (`early`) visited before its leader (`late`, another branch).
pub fn mimic_zoo() -> Model {
    load_with("mimic_zoo.urdf", &LoadOptions::default())
}

/// `mimic_zoo.urdf` with every `<mimic>` element removed: each follower an independent
/// joint, the full tree that the mimic model maps into.
pub fn mimic_zoo_full() -> Model {
    let text = std::fs::read_to_string(urdf_path("mimic_zoo.urdf")).unwrap();
    Model::from_urdf_str(&strip_mimic(&text), &LoadOptions::default()).unwrap()
}

/// The URDF text without its `<mimic …/>` elements.
pub fn strip_mimic(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find("<mimic") {
        out.push_str(&rest[..i]);
        let end = rest[i..].find("/>").expect("a <mimic …/> element") + i + 2;
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

/// Every model the identity tests run on, with a label.
pub fn all_models() -> Vec<(&'static str, Model)> {
    vec![
        ("two_link", two_link()),
        ("chain6", chain6()),
        ("chain7", chain7()),
        ("tree", tree()),
        ("tree_mimic", tree_mimic()),
        ("mimic_zoo", mimic_zoo()),
    ]
}

pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// A vector of `n` uniform samples in [-scale, scale].
pub fn random_vec(rng: &mut ChaCha8Rng, n: usize, scale: f64) -> Vec<f64> {
    (0..n).map(|_| rng.random_range(-scale..=scale)).collect()
}

pub fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// `models/<rel>` of the workspace (the shipped robots).
pub fn model_urdf(rel: &str) -> PathBuf {
    workspace_root().join("models").join(rel)
}

/// The shipped Panda.
pub fn panda() -> Model {
    Model::from_urdf_file(model_urdf("panda/panda.urdf"), &LoadOptions::default()).unwrap()
}

/// The robots of the lane tests (`tests/lanes.rs`, `tests/crba_lanes.rs`), as paths: the
/// paper's 2-link arm, the Panda, the UR5 and the in-crate branching tree (a prismatic
/// finger locked).
pub fn lane_robots() -> Vec<(&'static str, PathBuf, LoadOptions)> {
    vec![
        (
            "xia2019-2link",
            model_urdf("xia2019-2link/xia2019-2link.urdf"),
            LoadOptions::default(),
        ),
        (
            "panda",
            model_urdf("panda/panda.urdf"),
            LoadOptions::default(),
        ),
        ("ur5", model_urdf("ur5/ur5.urdf"), LoadOptions::default()),
        (
            "tree",
            urdf_path("tree.urdf"),
            LoadOptions::default().lock("finger_right_joint", 0.02),
        ),
    ]
}

/// Four models of one URDF: lane 0 as loaded, lanes 1–3 with a random point mass (0–3 kg,
/// within 0.2 m of the link origin) on every link, so every body's mass, centre of mass
/// and rotational inertia differ per lane.
pub fn lane_models(path: &Path, opts: &LoadOptions, r: &mut ChaCha8Rng) -> [Model; LANES] {
    let base = Model::from_urdf_file(path, opts).unwrap();
    let names: Vec<String> = base.link_names().map(str::to_owned).collect();
    std::array::from_fn(|l| {
        if l == 0 {
            return base.clone();
        }
        let mut o = opts.clone();
        for name in &names {
            o = o.payload(Payload {
                link: name.clone(),
                mass: r.random_range(0.0..3.0),
                com: std::array::from_fn(|_| r.random_range(-0.2..0.2)),
            });
        }
        Model::from_urdf_file(path, &o).unwrap()
    })
}

/// The packed lane model of four models.
pub fn lane_model(models: &[Model; LANES]) -> LaneModel {
    LaneModel::new(std::array::from_fn(|l| &models[l])).unwrap()
}

/// Per joint, per lane, from per-lane vectors.
pub fn pack(per_lane: &[Vec<f64>; LANES]) -> Vec<Lanes> {
    (0..per_lane[0].len())
        .map(|i| std::array::from_fn(|l| per_lane[l][i]))
        .collect()
}

/// Lane `l` of per-joint lane values.
pub fn lane(x: &[Lanes], l: usize) -> Vec<f64> {
    x.iter().map(|v| v[l]).collect()
}

/// The bits of lane `l` of per-joint lane values.
pub fn lane_bits(x: &[Lanes], l: usize) -> Vec<u64> {
    x.iter().map(|v| v[l].to_bits()).collect()
}

/// The message of the panic `f` raises (a `&str` or `String` payload).
///
/// # Panics
/// If `f` returns without panicking (`what` says what should have panicked).
pub fn panic_message(what: &str, f: impl FnOnce()) -> String {
    let err = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).expect_err(what);
    err.downcast_ref::<&str>()
        .map(|m| (*m).to_owned())
        .or_else(|| err.downcast_ref::<String>().cloned())
        .unwrap_or_default()
}

/// The bits of every lane value.
pub fn bits(x: &[Lanes]) -> Vec<[u64; LANES]> {
    x.iter().map(|v| v.map(f64::to_bits)).collect()
}
