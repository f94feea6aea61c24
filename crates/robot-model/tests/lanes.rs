//! The lane-parallel ABA and gravity (`aba_lanes`, `gravity_lanes`) against the single-run
//! algorithms on each lane's own model: four different states, torques, forces and per-lane
//! inertias (a payload on every link, different per lane) on the paper's 2-link arm, the
//! Panda, the UR5 and the in-crate branching tree (with prismatic joints); the identity
//! `RNEA(q, q̇, ABA(q, q̇, τ)) = τ` per lane; the same bits from the portable and the AVX2
//! kernels; the shared-configuration path (`place_lanes`, then `gravity_placed` and
//! `aba_placed`) giving the unshared calls' bits; lanes that never mix; and the typed
//! errors of `LaneModel::new`.

mod common;

use common::{bits, lane, lane_bits, lane_model, pack, random_vec, rng};
use nalgebra::Vector6;
use neurobarrier_robot_model::lanes::{
    LANES, Lanes, aba_placed, gravity_placed, place_gravity_lanes, place_lanes,
};
use neurobarrier_robot_model::{
    Backend, Data, LaneData, LaneModel, LaneModelError, LoadOptions, Model, aba_lanes,
    forward_dynamics, forward_dynamics_with_forces, generalized_gravity, gravity_lanes, rnea,
};
use rand::Rng;
use std::path::Path;

/// Relative tolerance of a lane against the single-run result: the two evaluate the same
/// world-frame ABA in another operation order, so they differ by rounding, amplified by the
/// conditioning of M(q) (measured: at most 1e-13 on these robots).
const TOL: f64 = 1e-12;

fn inf(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| f64::max(m, v.abs()))
}

fn rel_err(got: &[f64], want: &[f64]) -> f64 {
    let d = got
        .iter()
        .zip(want)
        .fold(0.0, |m, (a, b)| f64::max(m, (a - b).abs()));
    d / (1.0 + inf(want))
}

struct Case {
    models: [Model; LANES],
    q: Vec<Lanes>,
    v: Vec<Lanes>,
    tau: Vec<Lanes>,
    f: [Lanes; 3],
    link: neurobarrier_robot_model::LinkId,
}

fn case(path: &Path, opts: &LoadOptions, seed: u64) -> Case {
    let mut r = rng(seed);
    let models = common::lane_models(path, opts, &mut r);
    let n = models[0].nv();
    let q = pack(&std::array::from_fn(|_| random_vec(&mut r, n, 1.5)));
    let v = pack(&std::array::from_fn(|_| random_vec(&mut r, n, 2.0)));
    let tau = pack(&std::array::from_fn(|_| random_vec(&mut r, n, 20.0)));
    let f = std::array::from_fn(|_| std::array::from_fn(|_| r.random_range(-30.0..30.0)));
    let last = models[0].link_names().last().unwrap().to_owned();
    let link = models[0].link_id(&last).unwrap();
    Case {
        models,
        q,
        v,
        tau,
        f,
        link,
    }
}

#[test]
fn each_lane_equals_the_single_run_forward_dynamics_on_its_model() {
    for (name, path, opts) in common::lane_robots() {
        let mut worst = 0.0f64;
        for seed in 0..8 {
            let c = case(&path, &opts, seed);
            let refs = std::array::from_fn(|l| &c.models[l]);
            let lm = LaneModel::new(refs).unwrap();
            let mut ld = LaneData::new(&lm);
            let with = aba_lanes(&lm, &mut ld, &c.q, &c.v, &c.tau, Some((c.link, &c.f))).to_vec();
            let without = aba_lanes(&lm, &mut ld, &c.q, &c.v, &c.tau, None).to_vec();
            for (l, m) in c.models.iter().enumerate() {
                let mut d = Data::new(m);
                let (q, v, tau) = (lane(&c.q, l), lane(&c.v, l), lane(&c.tau, l));
                let w = Vector6::new(c.f[0][l], c.f[1][l], c.f[2][l], 0.0, 0.0, 0.0);
                let want = forward_dynamics_with_forces(m, &mut d, &q, &v, &tau, &[(c.link, w)])
                    .as_slice()
                    .to_vec();
                let e = rel_err(&lane(&with, l), &want);
                assert!(e < TOL, "{name} seed {seed} lane {l}: fext error {e:e}");
                let want = forward_dynamics(m, &mut d, &q, &v, &tau)
                    .as_slice()
                    .to_vec();
                let e = rel_err(&lane(&without, l), &want);
                assert!(e < TOL, "{name} seed {seed} lane {l}: error {e:e}");
                worst = worst.max(e);
                // the force is not nothing: it moves the accelerations
                assert!(
                    rel_err(&lane(&with, l), &want) > 1e-6,
                    "{name}: force ignored"
                );
            }
        }
        eprintln!("{name}: largest relative difference {worst:e}");
    }
}

#[test]
fn rnea_of_the_lane_accelerations_gives_back_the_torques() {
    for (name, path, opts) in common::lane_robots() {
        for seed in 10..14 {
            let c = case(&path, &opts, seed);
            let lm = lane_model(&c.models);
            let mut ld = LaneData::new(&lm);
            let qdd = aba_lanes(&lm, &mut ld, &c.q, &c.v, &c.tau, None).to_vec();
            for (l, m) in c.models.iter().enumerate() {
                let mut d = Data::new(m);
                let tau = lane(&c.tau, l);
                let back = rnea(m, &mut d, &lane(&c.q, l), &lane(&c.v, l), &lane(&qdd, l));
                let e = rel_err(back.as_slice(), &tau);
                assert!(
                    e < TOL,
                    "{name} seed {seed} lane {l}: RNEA(ABA(τ)) − τ: {e:e}"
                );
            }
        }
    }
}

#[test]
fn gravity_lanes_equals_generalized_gravity() {
    for (name, path, opts) in common::lane_robots() {
        let c = case(&path, &opts, 21);
        let lm = lane_model(&c.models);
        let mut ld = LaneData::new(&lm);
        let g = gravity_lanes(&lm, &mut ld, &c.q).to_vec();
        for (l, m) in c.models.iter().enumerate() {
            let mut d = Data::new(m);
            let want = generalized_gravity(m, &mut d, &lane(&c.q, l))
                .as_slice()
                .to_vec();
            let e = rel_err(&lane(&g, l), &want);
            assert!(e < 1e-13, "{name} lane {l}: G error {e:e}");
            assert!(inf(&want) > 0.1, "{name}: gravity is not trivial");
        }
    }
}

#[test]
fn portable_and_simd_kernels_give_the_same_bits() {
    for (name, path, opts) in common::lane_robots() {
        let c = case(&path, &opts, 31);
        let lm = lane_model(&c.models);
        let mut auto = LaneData::new(&lm);
        let mut port = LaneData::with_backend(&lm, Backend::Portable);
        assert_eq!(port.backend(), Backend::Portable);
        let a = bits(aba_lanes(
            &lm,
            &mut auto,
            &c.q,
            &c.v,
            &c.tau,
            Some((c.link, &c.f)),
        ));
        let p = bits(aba_lanes(
            &lm,
            &mut port,
            &c.q,
            &c.v,
            &c.tau,
            Some((c.link, &c.f)),
        ));
        assert_eq!(a, p, "{name}: ABA");
        let a = bits(gravity_lanes(&lm, &mut auto, &c.q));
        let p = bits(gravity_lanes(&lm, &mut port, &c.q));
        assert_eq!(a, p, "{name}: gravity");
    }
}

#[test]
fn the_placed_path_gives_the_unshared_bits() {
    // per robot and backend, random states, torques and forces on per-lane payloads: G and
    // q̈ from one placement equal gravity_lanes' and aba_lanes' bit for bit, in either
    // order and repeatedly (the placement survives both placed kernels)
    for (name, path, opts) in common::lane_robots() {
        for seed in 50..54 {
            let c = case(&path, &opts, seed);
            let lm = lane_model(&c.models);
            let n = lm.nv();
            for backend in [Backend::Auto, Backend::Portable] {
                let mut plain = LaneData::with_backend(&lm, backend);
                let g_want = bits(gravity_lanes(&lm, &mut plain, &c.q));
                let fext = Some((c.link, &c.f));
                let with_want = bits(aba_lanes(&lm, &mut plain, &c.q, &c.v, &c.tau, fext));
                let without_want = bits(aba_lanes(&lm, &mut plain, &c.q, &c.v, &c.tau, None));

                let mut shared = LaneData::with_backend(&lm, backend);
                assert!(
                    shared.placed_at().is_none(),
                    "{name}: placed before any call"
                );
                place_lanes(&lm, &mut shared, &c.q);
                assert_eq!(bits(shared.placed_at().unwrap()), bits(&c.q));
                let at = format!("{name} seed {seed} {backend:?}");
                assert_eq!(bits(gravity_placed(&lm, &mut shared)), g_want, "{at}: G");
                assert_eq!(
                    bits(aba_placed(&lm, &mut shared, &c.v, &c.tau, fext)),
                    with_want,
                    "{at}: q̈ with the force"
                );
                assert_eq!(
                    bits(aba_placed(&lm, &mut shared, &c.v, &c.tau, None)),
                    without_want,
                    "{at}: q̈"
                );
                assert_eq!(
                    bits(gravity_placed(&lm, &mut shared)),
                    g_want,
                    "{at}: G after q̈"
                );
                assert_eq!(bits(shared.gravity_torque()), g_want);

                // placing in the gravity pass: the same G, the same placement
                let mut fused = LaneData::with_backend(&lm, backend);
                assert_eq!(
                    bits(place_gravity_lanes(&lm, &mut fused, &c.q)),
                    g_want,
                    "{at}: G fused"
                );
                assert_eq!(bits(fused.placed_at().unwrap()), bits(&c.q));
                assert_eq!(
                    bits(aba_placed(&lm, &mut fused, &c.v, &c.tau, fext)),
                    with_want,
                    "{at}: q̈ after the fused placement"
                );

                // another configuration through the unplaced kernels unplaces the data, and
                // a new placement follows the new q
                let q2: Vec<Lanes> = c.q.iter().map(|x| x.map(|v| 0.5 - v)).collect();
                aba_lanes(&lm, &mut shared, &q2, &c.v, &c.tau, None);
                assert!(
                    shared.placed_at().is_none(),
                    "{at}: aba_lanes keeps the placement"
                );
                place_lanes(&lm, &mut shared, &q2);
                let g2 = bits(gravity_placed(&lm, &mut shared));
                assert_eq!(
                    g2,
                    bits(gravity_lanes(&lm, &mut plain, &q2)),
                    "{at}: G at q2"
                );
                assert!(shared.placed_at().is_some());
                gravity_lanes(&lm, &mut shared, &q2);
                assert!(shared.placed_at().is_none(), "{at}: gravity_lanes keeps it");
                assert_ne!(g2, g_want, "{at}: G does not depend on q");
                assert_eq!(n, c.q.len());
            }
        }
    }
}

#[test]
fn aba_placed_refuses_unplaced_data() {
    let (_, path, opts) = common::lane_robots().swap_remove(0);
    let c = case(&path, &opts, 60);
    let lm = lane_model(&c.models);
    let mut d = LaneData::new(&lm);
    aba_lanes(&lm, &mut d, &c.q, &c.v, &c.tau, None);
    let msg = common::panic_message("aba_placed ran on unplaced data", || {
        aba_placed(&lm, &mut d, &c.v, &c.tau, None);
    });
    assert!(msg.contains("not placed"), "panic message: {msg:?}");
}

#[test]
fn lanes_never_mix() {
    // a NaN state in lane 2 leaves the other lanes' bits unchanged
    for (name, path, opts) in common::lane_robots() {
        let c = case(&path, &opts, 41);
        let lm = lane_model(&c.models);
        let mut ld = LaneData::new(&lm);
        let clean = aba_lanes(&lm, &mut ld, &c.q, &c.v, &c.tau, Some((c.link, &c.f))).to_vec();
        let mut q = c.q.clone();
        let mut v = c.v.clone();
        q[0][2] = f64::NAN;
        v[q.len() - 1][2] = f64::INFINITY;
        let dirty = aba_lanes(&lm, &mut ld, &q, &v, &c.tau, Some((c.link, &c.f))).to_vec();
        for l in [0, 1, 3] {
            assert_eq!(
                lane_bits(&clean, l),
                lane_bits(&dirty, l),
                "{name}: lane {l} changed"
            );
        }
        assert!(lane(&dirty, 2).iter().any(|x| !x.is_finite()));
    }
}

/// A chain of three revolute joints about z, or with `tree` the third hung on the first
/// link, or with `prismatic` the second a slider.
fn three_joints(tree: bool, prismatic: bool) -> Model {
    let link = |n: &str| {
        format!(
            r#"<link name="{n}"><inertial><mass value="1"/><origin xyz="0.1 0 0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>"#
        )
    };
    let joint = |n: &str, kind: &str, p: &str, c: &str| {
        format!(
            r#"<joint name="{n}" type="{kind}"><parent link="{p}"/><child link="{c}"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#
        )
    };
    let urdf = format!(
        r#"<robot name="three"><link name="base"/>{}{}{}{}{}{}</robot>"#,
        link("l1"),
        link("l2"),
        link("l3"),
        joint("j1", "revolute", "base", "l1"),
        joint(
            "j2",
            if prismatic { "prismatic" } else { "revolute" },
            "l1",
            "l2"
        ),
        joint("j3", "revolute", if tree { "l1" } else { "l2" }, "l3"),
    );
    Model::from_urdf_str(&urdf, &LoadOptions::default()).unwrap()
}

#[test]
fn models_of_another_structure_are_refused_with_what_differs() {
    let chain = three_joints(false, false);
    let tree = three_joints(true, false);
    let slider = three_joints(false, true);
    let two = Model::from_urdf_file(
        common::model_urdf("xia2019-2link/xia2019-2link.urdf"),
        &LoadOptions::default(),
    )
    .unwrap();
    let e = LaneModel::new([&chain, &chain, &two, &chain]).unwrap_err();
    assert!(
        matches!(
            e,
            LaneModelError::BodyCount {
                lane: 2,
                expected: 3,
                got: 2,
                ..
            }
        ),
        "{e}"
    );
    let e = LaneModel::new([&chain, &tree, &chain, &chain]).unwrap_err();
    match &e {
        LaneModelError::Parent {
            lane: 1,
            joint,
            expected,
            got,
            ..
        } => {
            assert_eq!(
                (joint.as_str(), expected.as_str(), got.as_str()),
                ("j3", "j2", "j1")
            );
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("j3"), "{e}");
    let e = LaneModel::new([&chain, &chain, &chain, &slider]).unwrap_err();
    assert!(
        matches!(
            &e,
            LaneModelError::JointKind { lane: 3, joint, expected: "revolute", got: "prismatic", .. }
                if joint == "j2"
        ),
        "{e}"
    );
    let mimic = common::tree_mimic();
    let e = LaneModel::new([&mimic, &mimic, &mimic, &mimic]).unwrap_err();
    assert!(
        matches!(&e, LaneModelError::Mimic { lane: 0, joints, .. } if joints.contains("finger_right_joint")),
        "{e}"
    );
    assert!(e.to_string().contains("does not support"), "{e}");
    // the same structure with other numbers is accepted
    assert!(LaneModel::new([&chain, &chain, &chain, &chain]).is_ok());
}
