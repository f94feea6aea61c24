//! Property-based mutation fuzzing of the URDF loader on real files.
//!
//! Each case takes one real URDF (the unmodified vendor files of `models/vendor/`, the UR5
//! and Panda models of `models/`, the test tree) and applies one to four mutations chosen by
//! proptest: delete, duplicate or swap whole elements (found with roxmltree in the current
//! text), replace a number with an extreme (`1e308`, `nan`, `5e-324`, just past a
//! plausibility bound, …), insert XML fragments, and truncate. The properties:
//!
//! - the loader never panics (a panic fails the proptest case);
//! - it returns `Ok` or a typed [`ModelError`] whose message names the source (`<string>`);
//! - on `Ok`, every dynamics output is finite: RNEA, CRBA, NLE, the frame Jacobian and
//!   the energies at q = 0 and at a seeded random q, and forward dynamics at q = 0 when
//!   `check_regular` certifies M(0) positive definite; when it does not (a singular M is a
//!   load warning, not an error), `try_forward_dynamics` returns a typed error or finite
//!   accelerations, never a panic. (At an arbitrary q a model can be genuinely singular,
//!   e.g. a point mass swung onto a joint axis; that is physics, not a loader fault, so FD
//!   is checked at q = 0 only.)
//!
//! Case count: `NEUROBARRIER_FUZZ_CASES` sets the total number of cases of this file
//! (default 2 400, split evenly over the files; CI runs the default). For a long local run:
//! `NEUROBARRIER_FUZZ_CASES=1000000 cargo test --release -p neurobarrier-robot-model --test
//! fuzz_urdf -- --nocapture`. The test prints the number of cases it ran and how many loaded.

use neurobarrier_robot_model::{
    Data, LoadOptions, Model, ModelError, check_regular, crba, forward_dynamics, frame_jacobian,
    kinetic_energy, nonlinear_effects, potential_energy, rnea, try_forward_dynamics,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use std::path::PathBuf;

/// Default total number of cases over all files.
const DEFAULT_CASES: u32 = 2_400;

/// The real URDFs mutated, with the locks their mimic joints need.
fn corpus() -> Vec<(&'static str, String, LoadOptions)> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let read =
        |p: &str| std::fs::read_to_string(root.join(p)).unwrap_or_else(|e| panic!("{p}: {e}"));
    vec![
        (
            "kinova",
            read("models/vendor/GEN3-7DOF-VISION_ARM_URDF_V12.urdf"),
            LoadOptions::default(),
        ),
        (
            "ur5_robot",
            read("models/vendor/ur5_robot.urdf"),
            LoadOptions::default(),
        ),
        (
            "panda",
            read("models/vendor/panda.urdf"),
            LoadOptions::default()
                .lock("panda_finger_joint1", 0.02)
                .lock("panda_finger_joint2", 0.02),
        ),
        (
            "baxter",
            read("models/vendor/baxter.urdf"),
            LoadOptions::default()
                .lock("l_gripper_r_finger_joint", -0.01)
                .lock("r_gripper_r_finger_joint", -0.01),
        ),
        ("ur5", read("models/ur5/ur5.urdf"), LoadOptions::default()),
        (
            "tree",
            read("crates/robot-model/tests/urdf/tree.urdf"),
            LoadOptions::default().lock("finger_right_joint", 0.02),
        ),
    ]
}

/// Replacement numbers: extremes, non-numbers, and values just inside and outside the
/// plausibility bounds.
const EXTREMES: &[&str] = &[
    "1e308", "-1e308", "1e-308", "5e-324", "0", "-0", "nan", "inf", "-inf", "1e150", "1e6",
    "1000001", "1e9", "1.1e9", "1e21", "2e21", "-1", "1e-12", "", "1 2", "0x10",
];

/// Fragments inserted at random byte offsets.
const FRAGMENTS: &[&str] = &[
    "<",
    ">",
    "\"",
    "<axis xyz=\"1 0 0\"/>",
    "<origin xyz=\"0 0 1\"/>",
    "<link name=\"extra\"/>",
    "</joint>",
    "<inertial><mass value=\"0\"/></inertial>",
    "&amp;",
    "<!--",
    "<xacro:if>",
    "${x}",
];

/// One mutation; indices are taken modulo what the current text offers.
#[derive(Clone, Debug)]
enum Mutation {
    DeleteElement(usize),
    DuplicateElement(usize),
    SwapElements(usize, usize),
    ReplaceNumber(usize, usize),
    Insert(usize, usize),
    Truncate(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let i = any::<usize>();
    prop_oneof![
        3 => i.prop_map(Mutation::DeleteElement),
        2 => i.prop_map(Mutation::DuplicateElement),
        2 => (i, i).prop_map(|(a, b)| Mutation::SwapElements(a, b)),
        4 => (i, 0..EXTREMES.len()).prop_map(|(a, b)| Mutation::ReplaceNumber(a, b)),
        1 => (i, 0..FRAGMENTS.len()).prop_map(|(a, b)| Mutation::Insert(a, b)),
        1 => i.prop_map(Mutation::Truncate),
    ]
}

/// Byte ranges of every element below the root, if the text parses.
fn element_ranges(text: &str) -> Vec<std::ops::Range<usize>> {
    let opts = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    match roxmltree::Document::parse_with_options(text, opts) {
        Ok(doc) => doc
            .descendants()
            .filter(|n| n.is_element() && n.parent_element().is_some())
            .map(|n| n.range())
            .collect(),
        Err(_) => Vec::new(),
    }
}

/// Byte ranges of number-like tokens inside attribute values (after `"` or a space).
fn number_ranges(text: &str) -> Vec<std::ops::Range<usize>> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts = (b[i].is_ascii_digit() || b[i] == b'-' || b[i] == b'.')
            && i > 0
            && (b[i - 1] == b'"' || b[i - 1] == b' ');
        if starts {
            let mut k = i;
            while k < b.len() && (b[k].is_ascii_alphanumeric() || b"+-.".contains(&b[k])) {
                k += 1;
            }
            if text[i..k].parse::<f64>().is_ok() {
                out.push(i..k);
            }
            i = k.max(i + 1);
        } else {
            i += 1;
        }
    }
    out
}

/// The nearest char boundary at or below `i`.
fn floor_boundary(text: &str, mut i: usize) -> usize {
    i = i.min(text.len());
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

fn apply(text: &str, m: &Mutation) -> String {
    let mut t = text.to_owned();
    match *m {
        Mutation::DeleteElement(i) => {
            let r = element_ranges(text);
            if !r.is_empty() {
                t.replace_range(r[i % r.len()].clone(), "");
            }
        }
        Mutation::DuplicateElement(i) => {
            let r = element_ranges(text);
            if !r.is_empty() {
                let e = r[i % r.len()].clone();
                let copy = text[e.clone()].to_owned();
                t.insert_str(e.end, &copy);
            }
        }
        Mutation::SwapElements(a, b) => {
            let r = element_ranges(text);
            if !r.is_empty() {
                let (x, y) = (r[a % r.len()].clone(), r[b % r.len()].clone());
                // only disjoint ranges can be swapped
                let (x, y) = if x.start <= y.start { (x, y) } else { (y, x) };
                if x.end <= y.start {
                    t = format!(
                        "{}{}{}{}{}",
                        &text[..x.start],
                        &text[y.clone()],
                        &text[x.end..y.start],
                        &text[x.clone()],
                        &text[y.end..]
                    );
                }
            }
        }
        Mutation::ReplaceNumber(i, e) => {
            let r = number_ranges(text);
            if !r.is_empty() {
                t.replace_range(r[i % r.len()].clone(), EXTREMES[e]);
            }
        }
        Mutation::Insert(pos, f) => {
            let p = floor_boundary(text, pos % (text.len() + 1));
            t.insert_str(p, FRAGMENTS[f]);
        }
        Mutation::Truncate(pos) => {
            let p = floor_boundary(text, pos % (text.len() + 1));
            t.truncate(p);
        }
    }
    t
}

/// Every dynamics output of `model` is finite at q = 0 (including FD) and at a random q.
fn check_finite(model: &Model, q_rand: &[f64]) -> Result<(), TestCaseError> {
    let n = model.nv();
    let mut data = Data::new(model);
    let finite = |what: &str, xs: &[f64]| -> Result<(), TestCaseError> {
        prop_assert!(
            xs.iter().all(|x| x.is_finite()),
            "{what} is not finite: {xs:?}"
        );
        Ok(())
    };
    let v: Vec<f64> = (0..n).map(|i| 1.0 - 0.3 * i as f64).collect();
    let a: Vec<f64> = (0..n).map(|i| 0.5 + 0.1 * i as f64).collect();
    let tau = vec![1.0; n];
    let zero = vec![0.0; n];
    let q_rand: Vec<f64> = q_rand.iter().copied().cycle().take(n).collect();
    for (label, q) in [("q = 0", &zero), ("random q", &q_rand)] {
        finite(
            &format!("RNEA at {label}"),
            rnea(model, &mut data, q, &v, &a).as_slice(),
        )?;
        finite(
            &format!("CRBA at {label}"),
            crba(model, &mut data, q).as_slice(),
        )?;
        finite(
            &format!("NLE at {label}"),
            nonlinear_effects(model, &mut data, q, &v).as_slice(),
        )?;
        let ke = kinetic_energy(model, &mut data, q, &v);
        let pe = potential_energy(model, &mut data, q);
        finite(&format!("energies at {label}"), &[ke, pe])?;
        if let Some(last) = model.link_names().last() {
            let id = model.link_id(last).expect("a listed link has an id");
            finite(
                &format!("Jacobian at {label}"),
                frame_jacobian(model, &mut data, q, id).as_slice(),
            )?;
        }
    }
    if check_regular(model, &zero).is_err() {
        if let Ok(ddq) = try_forward_dynamics(model, &mut data, &zero, &v, &tau) {
            finite("FD at q = 0 (checked)", ddq.as_slice())?;
        }
        return Ok(());
    }
    finite(
        "FD at q = 0",
        forward_dynamics(model, &mut data, &zero, &v, &tau).as_slice(),
    )?;
    Ok(())
}

#[test]
fn mutated_real_urdfs_give_ok_with_finite_dynamics_or_a_typed_error() {
    let total: u32 = std::env::var("NEUROBARRIER_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(DEFAULT_CASES);
    let files = corpus();
    let per_file = (total / files.len() as u32).max(1);
    let mut ran = 0u64;
    let mut loaded = 0u64;
    for (seed, (name, text, opts)) in files.iter().enumerate() {
        // each file's reference loads unmutated
        Model::from_urdf_str(text, opts).unwrap_or_else(|e| panic!("{name}: {e}"));
        let config = Config {
            cases: per_file,
            failure_persistence: None,
            ..Config::default()
        };
        let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[seed as u8 + 1; 32]);
        let mut runner = TestRunner::new_with_rng(config, rng);
        let counts = std::cell::Cell::new((0u64, 0u64));
        let strategy = (
            proptest::collection::vec(mutation(), 1..=4),
            proptest::collection::vec(-3.0f64..3.0, 1..8),
        );
        let result = runner.run(&strategy, |(mutations, q)| {
            let mut t = text.clone();
            for m in &mutations {
                t = apply(&t, m);
            }
            let (r, l) = counts.get();
            match Model::from_urdf_str(&t, opts) {
                Ok(model) => {
                    counts.set((r + 1, l + 1));
                    check_finite(&model, &q)?;
                }
                Err(e) => {
                    counts.set((r + 1, l));
                    let msg = e.to_string();
                    prop_assert!(
                        msg.contains("<string>"),
                        "the error does not name its source: {msg}"
                    );
                    prop_assert!(
                        !matches!(e, ModelError::Io { .. }),
                        "a string input gave an I/O error: {}",
                        msg
                    );
                }
            }
            Ok(())
        });
        if let Err(e) = result {
            panic!("{name}: {e}");
        }
        let (r, l) = counts.get();
        ran += r;
        loaded += l;
    }
    println!(
        "fuzz_urdf: {ran} cases over {} real URDFs ({per_file} per file), {loaded} loaded, {} refused with a typed error",
        files.len(),
        ran - loaded
    );
    assert!(ran >= u64::from(per_file) * files.len() as u64);
    assert!(
        loaded > 0 && loaded < ran,
        "the mutations should both keep and break files"
    );
}
