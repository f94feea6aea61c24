#!/usr/bin/env python3
"""Golden dynamics values from Pinocchio for the example-robot-data URDFs vendored in
models/vendor/example-robot-data/ (the files that robot-model refused before issue 25).

crates/robot-model/tests/pinocchio_golden_erd.rs reads the JSON files this script writes
(crates/robot-model/tests/data/erd/golden_erd_*.json); the Rust test never calls Python.

Regenerate (from the workspace root):

    python3 -m venv target/pyvenv && target/pyvenv/bin/pip install pin==4.1.0 numpy
    target/pyvenv/bin/python scripts/pinocchio_golden_erd.py

The format is that of scripts/pinocchio_golden.py (whose helpers this script imports:
the URDF's depth-first joint order, its limits, the locked Pinocchio model and its
permutation into that order, the (cos, sin) form of continuous joints, FNV-1a of the
file), restricted to what issue 25 asks: at N_STATES seeded random states of
the fixed-base model (pinocchio.buildModelFromUrdf without a root joint), with q within the
position limits ([-pi, pi] where a joint has none), v within +-velocity limit (+-2 where
none or 0), a in [-3, 3], tau within +-effort/4 (+-10 where none or 0):
  * mass_matrix        M(q), pinocchio.crba, upper triangle mirrored;
  * nonlinear_effects  C(q, v) v + g(q), pinocchio.nonLinearEffects;
  * gravity            g(q), pinocchio.computeGeneralizedGravity;
  * inverse_dynamics   pinocchio.rnea(q, v, a);
  * forward_dynamics   pinocchio.aba(q, v, tau), omitted (null) when the case is
                       singular (M(q) has a zero eigenvalue: romeo's massless links).
Pinocchio's results are permuted into robot-model's joint order (URDF depth-first,
children in file order) by joint name, as in scripts/pinocchio_golden.py.

Mimic joints: Pinocchio 4.1's buildModelFromUrdf (mimic=False) reads a mimic joint as an
independent joint; robot-model refuses unlocked mimic joints, so both sides lock them
(pinocchio.buildReducedModel / LoadOptions::lock) at the position recorded in `locks`.
"""

import hashlib
import json
import pathlib
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import pinocchio_golden as base  # noqa: E402  (the helpers of the established format)

ROOT = base.ROOT
OUT_DIR = base.OUT_DIR / "erd"  # apart from the golden files pinocchio_golden.rs lists
VENDOR = "models/vendor/example-robot-data"
N_STATES = 8
GRAVITY = base.GRAVITY

# name, URDF (relative to the workspace root), lock every mimic joint?, singular?, seed,
# and the class of file it stands for (see models/vendor/example-robot-data/README.md).
CASES = [
    # <xacro:...> only inside comments; two 0 kg feet with a non-zero tensor
    ("erd_bolt", f"{VENDOR}/bolt_description/robots/bolt.urdf", False, False, 2501),
    # base moments [-2.2e-22, 0, 3e-6]: negative at rounding level, triangle violated
    ("erd_anymal_b", f"{VENDOR}/anymal_b_simple_description/robots/anymal.urdf", False, False, 2502),
    # principal moments that violate the triangle inequality on four finger links
    (
        "erd_allegro_right_hand",
        f"{VENDOR}/allegro_hand_description/urdf/allegro_right_hand.urdf",
        False,
        False,
        2503,
    ),
    # <texture/> without filename in <material>; tensors that are not PSD (`body`, the hip
    # pitch links); massless moving links make M singular (Pinocchio's ABA gives NaN)
    ("erd_romeo_laas_small", f"{VENDOR}/romeo_description/urdf/romeo_laas_small.urdf", False, True, 2504),
    # massless moving finger subtrees: M is singular; 22 mimic joints (locked)
    ("erd_romeo", f"{VENDOR}/romeo_description/urdf/romeo.urdf", True, True, 2505),
]


def mimic_locks(path):
    """Every mimic joint, locked at 0 clamped into its position limits."""
    locks = []
    for j in ET.parse(path).getroot().findall("joint"):
        if j.find("mimic") is None:
            continue
        lim = j.find("limit")
        pos = 0.0
        if lim is not None and lim.get("lower") is not None:
            pos = min(max(0.0, float(lim.get("lower"))), float(lim.get("upper")))
        locks.append((j.get("name"), pos))
    return locks


def run_case(name, urdf_rel, lock_mimics, singular, seed):
    path = ROOT / urdf_rel
    raw = path.read_bytes()
    _root, dfs_order, jinfo, _masses, _links, _children = base.urdf_facts(path)
    locks = mimic_locks(path) if lock_mimics else []

    model, data, names, pin_names, perm, ix = base.reduced_model(name, path, locks, dfs_order)
    nv = model.nv

    rng = np.random.default_rng(seed)
    lims = []
    for j in names:
        kind, lo, hi, vel, eff = base.limits(jinfo[j])
        if lo is None or hi is None or lo >= hi:
            lo, hi = -np.pi, np.pi
        lims.append((lo, hi, vel or 2.0, eff or 40.0))
    states = []
    min_eig = np.inf
    for _ in range(N_STATES):
        q = np.array([rng.uniform(lo, hi) for (lo, hi, _, _) in lims])
        v = np.array([rng.uniform(-vel, vel) for (_, _, vel, _) in lims])
        a = rng.uniform(-3.0, 3.0, nv)
        tau = np.array([rng.uniform(-eff / 4, eff / 4) for (_, _, _, eff) in lims])
        q_pin, v_pin, a_pin, tau_pin = (np.zeros(nv) for _ in range(4))
        q_pin[perm], v_pin[perm], a_pin[perm], tau_pin[perm] = q, v, a, tau
        qp = base.to_pin_q(model, q_pin)

        mass = pin.crba(model, data, qp).copy()
        mass = (np.triu(mass) + np.triu(mass, 1).T)[ix]
        nle = pin.nonLinearEffects(model, data, qp, v_pin)[perm]
        grav = pin.computeGeneralizedGravity(model, data, qp)[perm]
        tau_id = pin.rnea(model, data, qp, v_pin, a_pin)[perm]
        eig = np.linalg.eigvalsh(mass)
        min_eig = min(min_eig, eig[0] / eig[-1])
        # self-check of the reference itself (an identity, not our code)
        assert np.allclose(mass @ a + nle, tau_id, rtol=1e-10, atol=1e-9), name
        if singular:
            qdd = None
        else:
            qdd = pin.aba(model, data, qp, v_pin, tau_pin)[perm]
            assert np.allclose(mass @ qdd + nle, tau, rtol=1e-7, atol=1e-7), name
        states.append(
            {
                "q": base.tolist(q),
                "v": base.tolist(v),
                "a": base.tolist(a),
                "tau": base.tolist(tau),
                "mass_matrix": base.tolist(mass),
                "nonlinear_effects": base.tolist(nle),
                "gravity": base.tolist(grav),
                "inverse_dynamics": base.tolist(tau_id),
                "forward_dynamics": None if qdd is None else base.tolist(qdd),
            }
        )
    # the singular flag must describe the reference: relative smallest eigenvalue of M
    assert (min_eig < 1e-12) == singular, (name, min_eig)

    doc = {
        "generator": "scripts/pinocchio_golden_erd.py",
        "pinocchio_version": pin.__version__,
        "numpy_version": np.__version__,
        "case": name,
        "urdf": urdf_rel,
        "urdf_sha256": hashlib.sha256(raw).hexdigest(),
        "urdf_fnv1a64": f"{base.fnv1a64(raw):016x}",
        "gravity": GRAVITY,
        "locks": [[j, p] for j, p in locks],
        "seed": seed,
        "singular": singular,
        "min_relative_eigenvalue": float(min_eig),
        "nv": nv,
        "joint_names": names,
        "pinocchio_joint_names": pin_names,
        "states": states,
    }
    OUT_DIR.mkdir(parents=True, exist_ok=True)
    out = OUT_DIR / f"golden_{name}.json"
    out.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"{out.relative_to(ROOT)}: {nv} DOF, {len(states)} states, min eig(M)/max {min_eig:.3e}")


def main():
    for case in CASES:
        run_case(*case)


if __name__ == "__main__":
    main()
