//! Seeded random kinematic trees, written as URDF text: random parents, joint types
//! (revolute, continuous, prismatic, fixed), origins, unnormalised axes and valid inertias,
//! with the `<link>`/`<joint>` elements in shuffled file order. On each: the loader's
//! structure (nv, depth-first joint order) and the algorithm identities
//! (CRBA = RNEA columns, FD ∘ RNEA = id for both FD variants, Ṁ = C + Cᵀ, C q̇ + g = NLE,
//! Jacobian = finite differences of forward kinematics).

mod common;

use nalgebra::{DVector, Vector6};
use neurobarrier_robot_model::{
    Data, LoadOptions, Model, coriolis_matrix, crba, forward_dynamics_aba,
    forward_dynamics_cholesky, forward_kinematics, frame_jacobian, generalized_gravity,
    nonlinear_effects, rnea,
};
use rand::Rng;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;

const ROBOTS: usize = 40;

fn uniform(r: &mut ChaCha8Rng, a: f64) -> f64 {
    r.random_range(-a..=a)
}

/// A valid inertial: principal moments satisfying the triangle inequality, rotated by the
/// inertial origin's random rpy.
fn inertial(r: &mut ChaCha8Rng) -> String {
    let a: f64 = r.random_range(0.01..0.05);
    let b = r.random_range(0.01..0.05);
    let c = r.random_range((a - b).abs() + 0.002..a + b - 0.002);
    format!(
        r#"<inertial><origin xyz="{} {} {}" rpy="{} {} {}"/><mass value="{}"/>
        <inertia ixx="{a}" ixy="0" ixz="0" iyy="{b}" iyz="0" izz="{c}"/></inertial>"#,
        uniform(r, 0.1),
        uniform(r, 0.1),
        uniform(r, 0.1),
        uniform(r, 3.0),
        uniform(r, 1.5),
        uniform(r, 3.0),
        r.random_range(0.3..3.0)
    )
}

struct RandomTree {
    xml: String,
    /// Expected moving-joint names in depth-first order (children in file order).
    dfs_moving: Vec<String>,
}

fn random_tree(r: &mut ChaCha8Rng) -> RandomTree {
    let n_links = r.random_range(2..10);
    let parent: Vec<usize> = (1..n_links).map(|i| r.random_range(0..i)).collect();
    let kinds = ["revolute", "continuous", "prismatic", "fixed"];
    let kind: Vec<&str> = (1..n_links).map(|_| kinds[r.random_range(0..4)]).collect();
    let mut elements: Vec<String> = (0..n_links)
        .map(|i| format!(r#"<link name="L{i}">{}</link>"#, inertial(r)))
        .collect();
    let mut joints = Vec::new();
    for i in 1..n_links {
        let k = kind[i - 1];
        let mut axis = [uniform(r, 2.0), uniform(r, 2.0), uniform(r, 2.0)];
        if axis.iter().map(|x| x * x).sum::<f64>() < 0.01 {
            axis = [0.0, 0.0, 1.0];
        }
        let limit = match k {
            "revolute" => r#"<limit lower="-3" upper="3" effort="10" velocity="1"/>"#,
            "prismatic" => r#"<limit lower="-0.5" upper="0.5" effort="10" velocity="1"/>"#,
            _ => "",
        };
        joints.push(format!(
            r#"<joint name="J{i}" type="{k}"><parent link="L{}"/><child link="L{i}"/>
            <origin xyz="{} {} {}" rpy="{} {} {}"/><axis xyz="{} {} {}"/>{limit}</joint>"#,
            parent[i - 1],
            uniform(r, 0.3),
            uniform(r, 0.3),
            uniform(r, 0.3),
            uniform(r, 3.0),
            uniform(r, 1.5),
            uniform(r, 3.0),
            axis[0],
            axis[1],
            axis[2]
        ));
    }
    // shuffled file order: it decides the order of siblings in the depth-first traversal
    elements.extend(joints);
    elements.shuffle(r);
    let mut joint_pos: Vec<(usize, usize)> = Vec::new();
    for (pos, e) in elements.iter().enumerate() {
        if let Some(rest) = e.strip_prefix("<joint name=\"J") {
            let i: usize = rest[..rest.find('"').unwrap()].parse().unwrap();
            joint_pos.push((pos, i));
        }
    }
    joint_pos.sort();
    let file_order: Vec<usize> = joint_pos.iter().map(|&(_, i)| i).collect();
    // expected DFS: from L0, children in file order
    let mut dfs_moving = Vec::new();
    let mut stack = vec![0usize];
    while let Some(l) = stack.pop() {
        let kids: Vec<usize> = file_order
            .iter()
            .copied()
            .filter(|&c| parent[c - 1] == l)
            .collect();
        for &c in kids.iter().rev() {
            stack.push(c);
        }
        if l > 0 && kind[l - 1] != "fixed" {
            dfs_moving.push(format!("J{l}"));
        }
    }
    RandomTree {
        xml: format!("<robot name=\"random\">{}</robot>", elements.concat()),
        dfs_moving,
    }
}

#[test]
fn random_trees_load_in_depth_first_order_and_satisfy_the_identities() {
    let mut r = common::rng(2026);
    let mut total_dof = 0;
    for k in 0..ROBOTS {
        let t = random_tree(&mut r);
        let model = Model::from_urdf_str(&t.xml, &LoadOptions::default())
            .unwrap_or_else(|e| panic!("robot {k}: {e}\n{}", t.xml));
        assert_eq!(
            model.joint_names().collect::<Vec<_>>(),
            t.dfs_moving,
            "robot {k}"
        );
        let n = model.nv();
        total_dof += n;
        let mut d = Data::new(&model);
        let q = common::random_vec(&mut r, n, 0.5);
        let v = common::random_vec(&mut r, n, 1.5);
        let a = common::random_vec(&mut r, n, 3.0);
        let m = crba(&model, &mut d, &q).clone();
        let g = generalized_gravity(&model, &mut d, &q).clone();
        let zero = vec![0.0; n];
        for i in 0..n {
            let mut e = zero.clone();
            e[i] = 1.0;
            let col = rnea(&model, &mut d, &q, &zero, &e).clone() - &g;
            assert!(
                (col - m.column(i)).amax() <= 1e-9 * (1.0 + m.amax()),
                "robot {k}: CRBA column {i}"
            );
        }
        let tau = rnea(&model, &mut d, &q, &v, &a).clone();
        for fd in [forward_dynamics_aba, forward_dynamics_cholesky] {
            let qdd = fd(&model, &mut d, &q, &v, tau.as_slice());
            let err = common::max_abs_diff(qdd.as_slice(), &a);
            assert!(
                err <= 1e-8 * (1.0 + a.iter().fold(0.0_f64, |x, y| x.max(y.abs()))),
                "robot {k}: FD error {err}"
            );
        }
        let c = coriolis_matrix(&model, &mut d, &q, &v).clone();
        let nle = nonlinear_effects(&model, &mut d, &q, &v).clone();
        assert!(
            (&c * DVector::from_column_slice(&v) + &g - &nle).amax() <= 1e-9 * (1.0 + nle.amax()),
            "robot {k}: C q̇ + g"
        );
        let h = 1e-6;
        let qp: Vec<f64> = (0..n).map(|i| q[i] + h * v[i]).collect();
        let qm: Vec<f64> = (0..n).map(|i| q[i] - h * v[i]).collect();
        let mdot = (crba(&model, &mut d, &qp).clone() - crba(&model, &mut d, &qm)) / (2.0 * h);
        assert!(
            (&mdot - (&c + c.transpose())).amax() <= 1e-6 * (1.0 + mdot.amax()),
            "robot {k}: Ṁ = C + Cᵀ"
        );
        for name in model.link_names().map(str::to_owned).collect::<Vec<_>>() {
            let link = model.link_id(&name).unwrap();
            let j = frame_jacobian(&model, &mut d, &q, link).clone();
            for i in 0..n {
                let (mut a1, mut b1) = (q.clone(), q.clone());
                a1[i] += h;
                b1[i] -= h;
                forward_kinematics(&model, &mut d, &a1);
                let xp = *d.placement(link);
                forward_kinematics(&model, &mut d, &b1);
                let xm = *d.placement(link);
                let dp = (xp.translation.vector - xm.translation.vector) / (2.0 * h);
                let dw = (xp.rotation * xm.rotation.inverse()).scaled_axis() / (2.0 * h);
                let fd = Vector6::new(dp.x, dp.y, dp.z, dw.x, dw.y, dw.z);
                assert!(
                    (fd - j.column(i)).amax() <= 1e-6,
                    "robot {k}: Jacobian of {name}, column {i}"
                );
            }
        }
    }
    assert!(
        total_dof > 2 * ROBOTS,
        "the random trees should have several moving joints ({total_dof})"
    );
}
