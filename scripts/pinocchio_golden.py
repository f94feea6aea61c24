#!/usr/bin/env python3
"""Golden rigid-body dynamics values from Pinocchio for every URDF in models/.

robot-model's integration test crates/robot-model/tests/pinocchio_golden.rs
reads the JSON files this script writes and compares robot-model against them;
the Rust test never calls Python.

Regenerate (from the workspace root, after changing a URDF in models/):

    python3 -m venv target/venv && target/venv/bin/pip install pin==4.1.0
    target/venv/bin/python scripts/pinocchio_golden.py   # rewrites tests/data/golden_*.json

(PyPI package `pin` imports as `pinocchio`.)

The output is deterministic: a fixed seed per case, numpy's PCG64 generator,
and floats written with repr (shortest round-trip form). Each file records
the Pinocchio version, the URDF's SHA-256 and FNV-1a-64 (the Rust test checks
the latter, so a URDF edited after generation fails loudly instead of
producing confusing mismatches), the gravity, the locks, and the joint names
in Pinocchio's order.

What is computed, for the fixed-base model (pinocchio.buildModelFromUrdf
without a root joint), at N_STATES seeded random states per case:
  q within the joint's position limits ([-pi, pi] for continuous joints),
  v within +-velocity limit, a in [-3, 3], tau within +-effort/4:
  * mass_matrix      M(q), pinocchio.crba, upper triangle mirrored;
  * nonlinear_effects C(q, v) v + g(q), pinocchio.nonLinearEffects;
  * gravity          g(q), pinocchio.computeGeneralizedGravity;
  * inverse_dynamics  pinocchio.rnea(q, v, a);
  * forward_dynamics  pinocchio.aba(q, v, tau);
  * coriolis_matrix   pinocchio.computeCoriolisMatrix(q, v) (the Christoffel
                      form: Mdot - 2C is skew-symmetric);
  * kinetic_energy / potential_energy  pinocchio.computeKineticEnergy /
                      computePotentialEnergy (J). Pinocchio's potential energy
                      sums -m g^T c over the MOVING bodies only; links welded
                      to the fixed root add a constant, recorded separately
                      per case as `potential_energy_root_links` (J) so the
                      Rust test can compare either convention exactly;
  * frame_jacobian    6 x nv, rows [v; w], pinocchio.getFrameJacobian in
                      LOCAL_WORLD_ALIGNED (origin of the frame, world axes);
  * frame_placement   world pose of the frame: translation (3) and rotation
                      (3 x 3, row-major nested lists).
Continuous joints have one angle in robot-model (nq = nv) but (cos, sin) in
Pinocchio (nq = 2, nv = 1); the script converts, and writes the angle.

Joint order: robot-model orders moving joints depth-first through the URDF
tree, a link's children in the order their joints appear in the file. This
script computes that order from the XML itself and writes every vector and
matrix in it. Pinocchio's URDF parser (urdfdom) also walks depth-first, but
visits a link's children sorted by joint name; where the two differ (Baxter:
the right arm comes first in the file, `left_*` sorts first) Pinocchio's
inputs and outputs are permuted by joint name (`perm`), and both orders are
recorded (`joint_names`, `pinocchio_joint_names`).

Locked joints (the Panda-with-hand fixture): the full model is reduced with
pinocchio.buildReducedModel at the lock positions; the locked joints vanish
from q and their links keep their mass, as in robot-model's LoadOptions::lock.
"""

import hashlib
import json
import math
import pathlib
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT_DIR = ROOT / "crates" / "robot-model" / "tests" / "data"
N_STATES = 10
GRAVITY = [0.0, 0.0, -9.81]

# name, URDF (relative to the workspace root), locks [(joint, position)],
# frame (a URDF link) for the Jacobian and placement, seed.
CASES = [
    ("xia2019-2link", "models/xia2019-2link/xia2019-2link.urdf", [], "tool", 20190261),
    ("ur5", "models/ur5/ur5.urdf", [], "tool0", 5),
    ("panda", "models/panda/panda.urdf", [], "panda_link8", 7),
    ("ur5_robot_continuous", "models/fixtures/ur5_robot_continuous.urdf", [], "ee_link", 55),
    (
        "franka_panda_hand_gazebo",
        "models/fixtures/franka_panda_hand_gazebo.urdf",
        [("panda_finger_joint1", 0.02), ("panda_finger_joint2", 0.02)],
        "panda_hand_tcp",
        77,
    ),
    # Only the mimic finger locked: finger_joint1 stays a moving prismatic
    # joint (8 DOF), which puts a prismatic joint under the golden test.
    (
        "franka_panda_hand_gazebo_prismatic",
        "models/fixtures/franka_panda_hand_gazebo.urdf",
        [("panda_finger_joint2", 0.01)],
        "panda_leftfinger",
        78,
    ),
    # Unmodified manufacturer URDFs (models/vendor/, provenance in
    # models/README.md): zero-mass frames, zero-mass roots and point masses.
    # Kinova Gen3: zero-mass `end_effector_link`, camera frames without
    # <inertial>, four continuous joints.
    (
        "vendor_kinova_gen3_7dof_vision",
        "models/vendor/GEN3-7DOF-VISION_ARM_URDF_V12.urdf",
        [],
        "end_effector_link",
        1407,
    ),
    # UR5: root `world` without <inertial>, then `base` with an explicit
    # 0 kg / zero tensor, zero-mass `ee_link` and `tool0`.
    ("vendor_ur5_robot", "models/vendor/ur5_robot.urdf", [], "tool0", 1405),
    # Panda: zero-mass `panda_link8` and `panda_hand_tcp`; the mimic finger
    # (and its twin) locked.
    (
        "vendor_panda",
        "models/vendor/panda.urdf",
        [("panda_finger_joint1", 0.02), ("panda_finger_joint2", 0.02)],
        "panda_hand_tcp",
        1408,
    ),
    # Baxter: a 57-link tree (torso, head, two arms), `base` without
    # <inertial>, 1e-4 kg point masses with a zero tensor (`left_gripper`,
    # `right_gripper`) and 1e-4 kg / 1e-8 kg m^2 sensor frames; the two mimic
    # fingers locked, the other two stay prismatic (17 DOF).
    (
        "vendor_baxter",
        "models/vendor/baxter.urdf",
        [("l_gripper_r_finger_joint", -0.01), ("r_gripper_r_finger_joint", -0.01)],
        "left_gripper",
        1409,
    ),
]


def fnv1a64(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for b in data:
        h ^= b
        h = (h * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def parse_floats(s, n):
    vals = [float(x) for x in (s or "").split()]
    if not vals:
        return [0.0] * n
    assert len(vals) == n, s
    return vals


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def origin_of(elem):
    o = elem.find("origin")
    if o is None:
        return np.eye(3), np.zeros(3)
    return rpy_matrix(*parse_floats(o.get("rpy"), 3)), np.array(parse_floats(o.get("xyz"), 3))


def urdf_facts(path):
    """Depth-first moving-joint order, joint types/limits, link masses and the
    potential energy constant of the links welded to the root, from the XML."""
    tree = ET.parse(path).getroot()
    links = {l.get("name"): l for l in tree.findall("link")}
    joints = tree.findall("joint")
    children = {}
    child_links = set()
    for j in joints:
        parent = j.find("parent").get("link")
        children.setdefault(parent, []).append(j)
        child_links.add(j.find("child").get("link"))
    roots = [n for n in links if n not in child_links]
    assert len(roots) == 1, roots
    order = []
    info = {}

    def dfs(link):
        for j in children.get(link, []):
            if j.get("type") != "fixed":
                order.append(j.get("name"))
            info[j.get("name")] = j
            dfs(j.find("child").get("link"))

    dfs(roots[0])
    masses = {}
    for name, l in links.items():
        inertial = l.find("inertial")
        masses[name] = float(inertial.find("mass").get("value")) if inertial is not None else 0.0
    return roots[0], order, info, masses, links, children


def root_links_potential(root, children, links):
    """-sum m g^T c (J) over the links welded to the root through fixed joints
    only (none of the models here locks a joint next to the root)."""
    g = np.array(GRAVITY)
    total = 0.0

    def visit(link, rot, pos):
        nonlocal total
        l = links[link]
        inertial = l.find("inertial")
        if inertial is not None:
            m = float(inertial.find("mass").get("value"))
            r_i, p_i = origin_of(inertial)
            c = pos + rot @ p_i
            total += -m * float(g @ c)
        for j in children.get(link, []):
            if j.get("type") == "fixed":
                r_j, p_j = origin_of(j)
                visit(j.find("child").get("link"), rot @ r_j, pos + rot @ p_j)

    visit(root, np.eye(3), np.zeros(3))
    return total


def limits(joint_elem):
    lim = joint_elem.find("limit")
    kind = joint_elem.get("type")
    lo = hi = vel = eff = None
    if lim is not None:
        if kind != "continuous" and lim.get("lower") is not None:
            lo, hi = float(lim.get("lower")), float(lim.get("upper"))
        vel = float(lim.get("velocity")) if lim.get("velocity") is not None else None
        eff = float(lim.get("effort")) if lim.get("effort") is not None else None
    if kind == "continuous":
        lo, hi = -math.pi, math.pi
    return kind, lo, hi, vel, eff


def to_pin_q(model, q_angles):
    """robot-model's q (one coordinate per joint) -> Pinocchio's q."""
    q = np.zeros(model.nq)
    for jid in range(1, model.njoints):
        j = model.joints[jid]
        x = q_angles[j.idx_v]
        if j.nq == 2:  # continuous (revolute unbounded): (cos, sin)
            q[j.idx_q], q[j.idx_q + 1] = math.cos(x), math.sin(x)
        else:
            q[j.idx_q] = x
    return q


def tolist(a):
    return np.asarray(a, dtype=float).tolist()


def reduced_model(name, path, locks, dfs_order):
    """Pinocchio's fixed-base model of the URDF at `path` with gravity GRAVITY,
    reduced by pinocchio.buildReducedModel at the lock positions (the locked
    joints vanish from q; their links keep their mass, as in robot-model's
    LoadOptions::lock). Returns (model, data, names, pin_names, perm, ix):
    robot-model's joint order `names` (`dfs_order` without the locked joints),
    Pinocchio's `pin_names`, and the permutation between them.

    Every joint here has nv = 1, so joint k of robot-model's order is
    velocity index perm[k] of Pinocchio's (ix = np.ix_(perm, perm) for
    matrices). Pinocchio (urdfdom) visits a link's children sorted by joint
    NAME, robot-model in FILE order; they differ for Baxter (right arm first
    in the file, `left_*` first by name)."""
    full = pin.buildModelFromUrdf(str(path))
    full.gravity.linear = np.array(GRAVITY)
    lock_names = [j for j, _ in locks]
    if locks:
        q_ref = pin.neutral(full)
        for jname, pos in locks:
            jid = full.getJointId(jname)
            assert full.joints[jid].nq == 1, jname
            q_ref[full.joints[jid].idx_q] = pos
        model = pin.buildReducedModel(full, [full.getJointId(j) for j in lock_names], q_ref)
    else:
        model = full
    model.gravity.linear = np.array(GRAVITY)
    data = model.createData()

    pin_names = [model.names[i] for i in range(1, model.njoints)]
    names = [j for j in dfs_order if j not in lock_names]
    if sorted(pin_names) != sorted(names):
        sys.exit(f"{name}: Pinocchio joints {pin_names} != URDF moving joints {names}")
    assert all(model.joints[i].nv == 1 for i in range(1, model.njoints)), name
    perm = np.array([model.joints[model.getJointId(j)].idx_v for j in names])
    ix = np.ix_(perm, perm)
    return model, data, names, pin_names, perm, ix


def run_case(name, urdf_rel, locks, frame, seed):
    path = ROOT / urdf_rel
    raw = path.read_bytes()
    root, dfs_order, jinfo, masses, links, children = urdf_facts(path)

    model, data, names, pin_names, perm, ix = reduced_model(name, path, locks, dfs_order)
    nv = model.nv

    fid = model.getFrameId(frame, pin.BODY)
    assert fid < len(model.frames), f"{name}: no body frame {frame}"

    rng = np.random.default_rng(seed)
    lims = [limits(jinfo[j]) for j in names]
    states = []
    for _ in range(N_STATES):
        q = np.array([rng.uniform(lo, hi) for (_, lo, hi, _, _) in lims])
        v = np.array([rng.uniform(-(vel or 2.0), vel or 2.0) for (_, _, _, vel, _) in lims])
        a = rng.uniform(-3.0, 3.0, nv)
        tau = np.array([rng.uniform(-(eff or 40.0) / 4, (eff or 40.0) / 4) for (_, _, _, _, eff) in lims])
        q_pin, v_pin, a_pin, tau_pin = (np.zeros(nv) for _ in range(4))
        q_pin[perm], v_pin[perm], a_pin[perm], tau_pin[perm] = q, v, a, tau
        qp = to_pin_q(model, q_pin)

        mass = pin.crba(model, data, qp).copy()
        mass = (np.triu(mass) + np.triu(mass, 1).T)[ix]
        nle = pin.nonLinearEffects(model, data, qp, v_pin)[perm]
        grav = pin.computeGeneralizedGravity(model, data, qp)[perm]
        tau_id = pin.rnea(model, data, qp, v_pin, a_pin)[perm]
        qdd = pin.aba(model, data, qp, v_pin, tau_pin)[perm]
        cor = pin.computeCoriolisMatrix(model, data, qp, v_pin)[ix]
        ke = float(pin.computeKineticEnergy(model, data, qp, v_pin))
        pe = float(pin.computePotentialEnergy(model, data, qp))
        jac = pin.computeFrameJacobian(model, data, qp, fid, pin.LOCAL_WORLD_ALIGNED)[:, perm]
        pin.framesForwardKinematics(model, data, qp)
        place = data.oMf[fid]

        # Cheap self-checks of the reference itself (identities, not our code).
        assert np.allclose(mass @ a + nle, tau_id, rtol=1e-10, atol=1e-9), name
        assert np.allclose(cor @ v + grav, nle, rtol=1e-10, atol=1e-9), name
        assert np.allclose(mass @ qdd + nle, tau, rtol=1e-8, atol=1e-8), name
        assert abs(ke - 0.5 * v @ mass @ v) <= 1e-10 * max(1.0, ke), name

        states.append(
            {
                "q": tolist(q),
                "v": tolist(v),
                "a": tolist(a),
                "tau": tolist(tau),
                "mass_matrix": tolist(mass),
                "nonlinear_effects": tolist(nle),
                "gravity": tolist(grav),
                "inverse_dynamics": tolist(tau_id),
                "forward_dynamics": tolist(qdd),
                "coriolis_matrix": tolist(cor),
                "kinetic_energy": ke,
                "potential_energy": pe,
                "frame_jacobian": tolist(jac),
                "frame_translation": tolist(place.translation),
                "frame_rotation": tolist(place.rotation),
            }
        )

    doc = {
        "generator": "scripts/pinocchio_golden.py",
        "pinocchio_version": pin.__version__,
        "numpy_version": np.__version__,
        "case": name,
        "urdf": urdf_rel,
        "urdf_sha256": hashlib.sha256(raw).hexdigest(),
        "urdf_fnv1a64": f"{fnv1a64(raw):016x}",
        "gravity": GRAVITY,
        "locks": [[j, p] for j, p in locks],
        "seed": seed,
        "frame": frame,
        "nq": nv,
        "nv": nv,
        "joint_names": names,
        "pinocchio_joint_names": pin_names,
        "joint_order_note": "robot-model's order (URDF depth-first, children in file order); "
        "Pinocchio's results are permuted into it (its own order is pinocchio_joint_names)",
        "total_mass_urdf": sum(masses.values()),
        "potential_energy_root_links": root_links_potential(root, children, links),
        "states": states,
    }
    OUT_DIR.mkdir(parents=True, exist_ok=True)
    out = OUT_DIR / f"golden_{name}.json"
    out.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"{out.relative_to(ROOT)}: {nv} DOF, {len(states)} states, joints {names}")


def main():
    for case in CASES:
        run_case(*case)


if __name__ == "__main__":
    main()
