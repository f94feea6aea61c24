//! Loader semantics: joint order, names, limits, origins (xyz + rpy), unnormalised axes,
//! inertial rpy, prismatic and continuous joints, fixed-joint merging, locks and payloads —
//! each checked against values computed independently (nalgebra rotations, hand formulas).

mod common;

use common::{load_with, random_vec, rng};
use nalgebra::{DMatrix, Matrix3, Rotation3, Unit, Vector3};
use neurobarrier_robot_model::{
    Data, JointKind, LoadOptions, Model, Payload, crba, forward_kinematics, generalized_gravity,
    rnea,
};

fn sum_of_masses(file: &str) -> f64 {
    let text = std::fs::read_to_string(common::urdf_path(file)).unwrap();
    text.split("<mass value=\"")
        .skip(1)
        .map(|s| s[..s.find('"').unwrap()].parse::<f64>().unwrap())
        .sum()
}

#[test]
fn joint_order_is_depth_first_in_file_order() {
    let m = common::tree();
    assert_eq!(
        m.joint_names().collect::<Vec<_>>(),
        ["ja1", "ja2", "ja3", "jw", "finger_left_joint", "jb1", "jb2"]
    );
    for (i, j) in m.joints().iter().enumerate() {
        assert_eq!(j.index, i);
        assert_eq!(m.joint_index(&j.name), Some(i));
    }
    assert_eq!(
        m.joint_index("finger_right_joint"),
        None,
        "locked joints are not in q"
    );
    assert_eq!(m.joint_index("hand_fixed"), None);
    // every URDF link stays addressable, root first
    let links: Vec<&str> = m.link_names().collect();
    assert_eq!(links.len(), 11);
    assert_eq!(links[0], "base");
    for name in ["finger_right", "tcp", "hand", "b2"] {
        assert!(m.link_id(name).is_some(), "{name}");
    }
    assert!(m.link_id("nope").is_none());
    assert_eq!(
        m.parent_joint(m.joint_index("jb2").unwrap()),
        m.joint_index("jb1")
    );
    assert_eq!(m.parent_joint(0), None);
}

#[test]
fn kinds_and_limits_are_exposed() {
    let m = common::tree();
    let kind = |n: &str| m.joints()[m.joint_index(n).unwrap()].kind;
    assert_eq!(kind("ja1"), JointKind::Revolute);
    assert_eq!(kind("ja3"), JointKind::Prismatic);
    assert_eq!(kind("jw"), JointKind::Continuous);
    let c7 = common::chain7();
    let j4 = &c7.joints()[3];
    assert_eq!(j4.name, "joint4");
    assert_eq!(j4.limits.position, Some((-3.07, -0.07)));
    assert_eq!(j4.limits.velocity, Some(2.6));
    assert_eq!(j4.limits.effort, Some(87.0));
    let c6 = common::chain6();
    let j6 = &c6.joints()[5];
    assert_eq!(j6.kind, JointKind::Continuous);
    assert_eq!(j6.limits.position, None);
}

fn single_joint(kind: &str, origin: &str, axis: &str, inertial: &str) -> String {
    format!(
        r#"<robot name="one"><link name="base"/><link name="l">{inertial}</link><link name="tip"/>
        <joint name="j" type="{kind}"><parent link="base"/><child link="l"/>{origin}<axis xyz="{axis}"/>
        <limit lower="-10" upper="10" effort="1" velocity="1"/></joint>
        <joint name="f" type="fixed"><parent link="l"/><child link="tip"/><origin xyz="0.3 -0.2 0.1" rpy="0.1 0.2 0.3"/></joint>
        </robot>"#
    )
}

const UNIT_INERTIAL: &str = r#"<inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>"#;

#[test]
fn joint_origin_rpy_and_unnormalised_axis() {
    let xml = single_joint(
        "revolute",
        r#"<origin xyz="0.1 0.2 0.3" rpy="0.3 -0.5 0.7"/>"#,
        "1 2 2",
        UNIT_INERTIAL,
    );
    let m = Model::from_urdf_str(&xml, &LoadOptions::default()).unwrap();
    let mut d = Data::new(&m);
    for q in [0.0, 0.4, -1.3, 2.9] {
        forward_kinematics(&m, &mut d, &[q]);
        // URDF: child = T(xyz) · Rz(y) Ry(p) Rx(r) · Rot(axis/|axis|, q)
        let r0 = Rotation3::from_euler_angles(0.3, -0.5, 0.7);
        let axis = Unit::new_normalize(Vector3::new(1.0, 2.0, 2.0));
        let rot = r0 * Rotation3::from_axis_angle(&axis, q);
        let x = d.placement(m.link_id("l").unwrap());
        assert!((x.translation.vector - Vector3::new(0.1, 0.2, 0.3)).amax() < 1e-15);
        assert!((x.rotation.to_rotation_matrix().matrix() - rot.matrix()).amax() < 1e-14);
        // the fixed child: composed with its own origin
        let rf = Rotation3::from_euler_angles(0.1, 0.2, 0.3);
        let tip = d.placement(m.link_id("tip").unwrap());
        let expect_p = Vector3::new(0.1, 0.2, 0.3) + rot * Vector3::new(0.3, -0.2, 0.1);
        assert!((tip.translation.vector - expect_p).amax() < 1e-14);
        assert!((tip.rotation.to_rotation_matrix().matrix() - (rot * rf).matrix()).amax() < 1e-14);
    }
}

#[test]
fn inertial_origin_rotates_the_tensor() {
    // revolute about z through the origin: M = e_zᵀ R I Rᵀ e_z + m (cx² + cy²)
    let (mass, c, rpy) = (1.7, Vector3::new(0.2, -0.1, 0.3), [0.4, 0.9, -0.6]);
    let i_urdf = Matrix3::new(
        0.03, 0.004, -0.002, 0.004, 0.02, 0.001, -0.002, 0.001, 0.025,
    );
    let inertial = format!(
        r#"<inertial><origin xyz="{} {} {}" rpy="{} {} {}"/><mass value="{mass}"/>
        <inertia ixx="{}" ixy="{}" ixz="{}" iyy="{}" iyz="{}" izz="{}"/></inertial>"#,
        c.x,
        c.y,
        c.z,
        rpy[0],
        rpy[1],
        rpy[2],
        i_urdf[(0, 0)],
        i_urdf[(0, 1)],
        i_urdf[(0, 2)],
        i_urdf[(1, 1)],
        i_urdf[(1, 2)],
        i_urdf[(2, 2)]
    );
    let xml = single_joint("continuous", "", "0 0 1", &inertial);
    let m = Model::from_urdf_str(&xml, &LoadOptions::default()).unwrap();
    let mut d = Data::new(&m);
    let r = Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]);
    let i_link = r.matrix() * i_urdf * r.matrix().transpose();
    let expect = i_link[(2, 2)] + mass * (c.x * c.x + c.y * c.y);
    for q in [0.0, 1.0, -2.0] {
        assert!((crba(&m, &mut d, &[q])[(0, 0)] - expect).abs() < 1e-14);
    }
    // and about x: the (0,0) entry of the rotated tensor
    let xml = single_joint("continuous", "", "1 0 0", &inertial);
    let m = Model::from_urdf_str(&xml, &LoadOptions::default()).unwrap();
    let mut d = Data::new(&m);
    let expect = i_link[(0, 0)] + mass * (c.y * c.y + c.z * c.z);
    assert!((crba(&m, &mut d, &[0.3])[(0, 0)] - expect).abs() < 1e-14);
}

#[test]
fn prismatic_joint_moves_the_whole_mass() {
    let xml = single_joint(
        "prismatic",
        r#"<origin xyz="0 0 0" rpy="0 0.5 0"/>"#,
        "0 0 3",
        UNIT_INERTIAL,
    );
    let m = Model::from_urdf_str(&xml, &LoadOptions::default()).unwrap();
    let mut d = Data::new(&m);
    let axis = Rotation3::from_euler_angles(0.0, 0.5, 0.0) * Vector3::z();
    for q in [0.0, 0.2] {
        assert!((crba(&m, &mut d, &[q])[(0, 0)] - 1.0).abs() < 1e-15);
        let g = generalized_gravity(&m, &mut d, &[q])[0];
        assert!((g - 9.81 * axis.z).abs() < 1e-14, "{g}");
        forward_kinematics(&m, &mut d, &[q]);
        assert!(
            (d.placement(m.link_id("l").unwrap()).translation.vector - axis * q).amax() < 1e-15
        );
    }
}

#[test]
fn world_link_with_fixed_joint() {
    let m = common::chain6();
    let mut d = Data::new(&m);
    forward_kinematics(&m, &mut d, &[0.0; 6]);
    let base = d.placement(m.link_id("base").unwrap());
    assert!((base.translation.vector - Vector3::new(0.0, 0.0, 0.1)).amax() < 1e-15);
    assert!((base.rotation.angle() - 0.3).abs() < 1e-14);
    let world = d.placement(m.link_id("world").unwrap());
    assert_eq!(world.translation.vector, Vector3::zeros());
}

#[test]
fn total_mass_is_conserved_by_merging_and_locking() {
    for file in ["two_link.urdf", "chain6.urdf", "chain7.urdf"] {
        let m = load_with(file, &LoadOptions::default());
        assert!(
            (m.total_mass() - sum_of_masses(file)).abs() < 1e-12,
            "{file}"
        );
    }
    let expect = sum_of_masses("tree.urdf");
    let a = common::tree();
    let b = load_with(
        "tree.urdf",
        &LoadOptions::default()
            .lock("finger_right_joint", 0.0)
            .lock("ja2", 0.3)
            .lock("jw", 1.0),
    );
    assert!((a.total_mass() - expect).abs() < 1e-12);
    assert!((b.total_mass() - expect).abs() < 1e-12);
    assert_eq!(b.nv(), a.nv() - 2);
}

/// Removes row/column `k` of a matrix.
fn without(m: &DMatrix<f64>, k: usize) -> DMatrix<f64> {
    m.clone().remove_row(k).remove_column(k)
}

#[test]
fn locked_model_is_the_full_model_restricted() {
    for (file, base_opts, lock, pos) in [
        (
            "tree.urdf",
            LoadOptions::default().lock("finger_right_joint", 0.02),
            "ja3",
            0.05,
        ),
        (
            "tree.urdf",
            LoadOptions::default().lock("finger_right_joint", 0.02),
            "ja2",
            -0.7,
        ),
        ("chain7.urdf", LoadOptions::default(), "joint4", -1.2),
        ("chain6.urdf", LoadOptions::default(), "j1", 0.4),
    ] {
        let full = load_with(file, &base_opts);
        let locked = load_with(file, &base_opts.clone().lock(lock, pos));
        let k = full.joint_index(lock).unwrap();
        assert_eq!(locked.nv(), full.nv() - 1);
        let (mut df, mut dl) = (Data::new(&full), Data::new(&locked));
        let mut r = rng(5);
        for _ in 0..10 {
            let ql = random_vec(&mut r, locked.nv(), 1.5);
            let vl = random_vec(&mut r, locked.nv(), 1.5);
            let al = random_vec(&mut r, locked.nv(), 3.0);
            let insert = |x: &[f64], val: f64| {
                let mut y = x.to_vec();
                y.insert(k, val);
                y
            };
            let (qf, vf, af) = (insert(&ql, pos), insert(&vl, 0.0), insert(&al, 0.0));
            let mf = without(crba(&full, &mut df, &qf), k);
            let ml = crba(&locked, &mut dl, &ql).clone();
            assert!((&mf - &ml).amax() < 1e-12, "{file} lock {lock}: M");
            let tf = rnea(&full, &mut df, &qf, &vf, &af).clone().remove_row(k);
            let tl = rnea(&locked, &mut dl, &ql, &vl, &al);
            assert!((&tf - tl).amax() < 1e-11, "{file} lock {lock}: τ");
            // every link keeps its place
            forward_kinematics(&full, &mut df, &qf);
            forward_kinematics(&locked, &mut dl, &ql);
            for name in full.link_names() {
                let (xf, xl) = (
                    df.placement(full.link_id(name).unwrap()),
                    dl.placement(locked.link_id(name).unwrap()),
                );
                assert!(
                    (xf.translation.vector - xl.translation.vector).amax() < 1e-13,
                    "{name}"
                );
                assert!(xf.rotation.angle_to(&xl.rotation) < 1e-12, "{name}");
            }
        }
    }
}

#[test]
fn lock_position_moves_the_locked_link() {
    let a = load_with(
        "tree.urdf",
        &LoadOptions::default().lock("finger_right_joint", 0.0),
    );
    let b = load_with(
        "tree.urdf",
        &LoadOptions::default().lock("finger_right_joint", 0.03),
    );
    let (mut da, mut db) = (Data::new(&a), Data::new(&b));
    let q = vec![0.1; a.nv()];
    forward_kinematics(&a, &mut da, &q);
    forward_kinematics(&b, &mut db, &q);
    let fa = da.placement(a.link_id("finger_right").unwrap());
    let fb = db.placement(b.link_id("finger_right").unwrap());
    let hand = da.placement(a.link_id("hand").unwrap());
    // finger axis is -y of the hand frame
    let expect = fa.translation.vector + hand.rotation * Vector3::new(0.0, -0.03, 0.0);
    assert!((fb.translation.vector - expect).amax() < 1e-14);
}

#[test]
fn payload_adds_a_point_mass() {
    let base = common::two_link();
    let p = 0.8;
    let with = load_with(
        "two_link.urdf",
        &LoadOptions::default().payload(Payload {
            link: "tip".into(),
            mass: p,
            com: [0.0; 3],
        }),
    );
    assert!((with.total_mass() - base.total_mass() - p).abs() < 1e-15);
    let (mut d0, mut d1) = (Data::new(&base), Data::new(&with));
    for q in [[0.0, 0.0], [0.3, -0.8], [1.2, 0.4]] {
        let g0 = generalized_gravity(&base, &mut d0, &q).clone();
        let g1 = generalized_gravity(&with, &mut d1, &q);
        // point mass at the tip (l1 + l2 along the arm): extra p g x_tip, p g l2 cos(q1+q2)
        let (l1, l2) = (0.75, 0.45);
        let extra1 = p * 9.81 * (l1 * q[0].cos() + l2 * (q[0] + q[1]).cos());
        let extra2 = p * 9.81 * l2 * (q[0] + q[1]).cos();
        assert!((g1[0] - g0[0] - extra1).abs() < 1e-12);
        assert!((g1[1] - g0[1] - extra2).abs() < 1e-12);
        let m0 = crba(&base, &mut d0, &q).clone();
        let m1 = crba(&with, &mut d1, &q);
        let r2 = l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * q[1].cos();
        assert!((m1[(1, 1)] - m0[(1, 1)] - p * l2 * l2).abs() < 1e-12);
        assert!((m1[(0, 0)] - m0[(0, 0)] - p * r2).abs() < 1e-12);
    }
}

#[test]
fn zero_payload_changes_nothing() {
    let base = common::two_link();
    let with = load_with(
        "two_link.urdf",
        &LoadOptions::default().payload(Payload {
            link: "tip".into(),
            mass: 0.0,
            com: [0.1, 0.0, 0.0],
        }),
    );
    assert_eq!(with.total_mass(), base.total_mass());
    let (mut d0, mut d1) = (Data::new(&base), Data::new(&with));
    let q = [0.3, -0.8];
    let m0 = crba(&base, &mut d0, &q).clone();
    assert_eq!(&m0, crba(&with, &mut d1, &q));
}

#[test]
fn gravity_option_is_used() {
    let m = load_with(
        "two_link.urdf",
        &LoadOptions::default().gravity(Vector3::new(0.0, 0.0, -1.62)),
    );
    assert_eq!(m.gravity(), Vector3::new(0.0, 0.0, -1.62));
    let mut d = Data::new(&m);
    let g = generalized_gravity(&m, &mut d, &[0.0, 0.0]);
    let expect = (2.5 * 0.375 + 1.2 * 0.75 + 1.2 * 0.225) * 1.62;
    assert!((g[0] - expect).abs() < 1e-12);
}

#[test]
fn a_robot_without_moving_joints_has_nv_zero() {
    let xml = r#"<robot name="statue"><link name="base"/>
      <link name="body"><inertial><origin xyz="0 0 1"/><mass value="3"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
      <joint name="weld" type="fixed"><parent link="base"/><child link="body"/></joint></robot>"#;
    let m = Model::from_urdf_str(xml, &LoadOptions::default()).unwrap();
    assert_eq!(m.nv(), 0);
    assert_eq!(m.total_mass(), 3.0);
    let mut d = Data::new(&m);
    assert_eq!(rnea(&m, &mut d, &[], &[], &[]).len(), 0);
    assert_eq!(crba(&m, &mut d, &[]).len(), 0);
    // the welded mass still has potential energy: V = m g z = 3 · 9.81 · 1
    assert!(
        (neurobarrier_robot_model::potential_energy(&m, &mut d, &[]) - 3.0 * 9.81).abs() < 1e-12
    );
    forward_kinematics(&m, &mut d, &[]);
    assert_eq!(
        d.placement(m.link_id("body").unwrap()).translation.vector,
        Vector3::zeros()
    );
}

#[test]
fn tree_queries() {
    let m = common::tree();
    let j = |n: &str| m.joint_index(n).unwrap();
    assert!(m.is_ancestor(j("ja1"), j("finger_left_joint")));
    assert!(m.is_ancestor(j("jw"), j("jw")));
    assert!(!m.is_ancestor(j("finger_left_joint"), j("jw")));
    assert!(!m.is_ancestor(j("ja1"), j("jb2")));
    assert!(m.is_ancestor(j("jb1"), j("jb2")));
    // links carried by joints: welded ones report the joint that moves them
    let l = |n: &str| m.link_id(n).unwrap();
    assert_eq!(m.supporting_joint(l("base")), None);
    assert_eq!(m.supporting_joint(l("hand")), Some(j("jw")));
    assert_eq!(m.supporting_joint(l("tcp")), Some(j("jw")));
    assert_eq!(
        m.supporting_joint(l("finger_right")),
        Some(j("jw")),
        "locked finger rides on the wrist"
    );
    assert_eq!(
        m.supporting_joint(l("finger_left")),
        Some(j("finger_left_joint"))
    );
    for (i, name) in m.link_names().enumerate() {
        assert_eq!(m.link_id(name).unwrap().index(), i);
        assert_eq!(m.link_name(m.link_id(name).unwrap()), name);
    }
    assert_eq!(m.num_links(), m.link_names().count());
    assert_eq!(m.name(), "tree");
}
