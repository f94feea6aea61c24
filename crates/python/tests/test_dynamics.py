"""Dynamics from Python against the Rust results and Pinocchio.

1. Every committed Pinocchio golden (crates/robot-model/tests/data) agrees
   with neurobarrier.Model to the tolerance of the Rust test
   pinocchio_golden.rs: max|ours - pin| <= 1e-10 * max(max|pin|, 1e-3).
2. Bit for bit: `cargo xtask dynamics` (the Rust CLI, serde_json's shortest
   round-trip numbers) at the golden states (rounded to 12 significant digits,
   which both JSON parsers read exactly) equals the Python results exactly.
3. Where `pinocchio` (PyPI `pin`) is importable: agreement to 1e-10 at the
   golden states and the URDFs' own models, computed live; skipped otherwise.
"""

import json

import numpy as np
import pytest

import neurobarrier as nb
from conftest import GOLDEN, ROOT

GOLDENS = sorted(GOLDEN.glob("golden_*.json"))
REL_TOL = 1e-10


def load(path):
    with open(path) as f:
        return json.load(f)


def model_of(g):
    return nb.Model.from_urdf(ROOT / g["urdf"], lock=dict(g["locks"]), gravity=g["gravity"])


def close(name, ours, ref, tol=REL_TOL):
    ours, ref = np.asarray(ours, float), np.asarray(ref, float)
    assert ours.shape == ref.shape, name
    scale = max(np.max(np.abs(ref)), 1e-3)
    err = np.max(np.abs(ours - ref))
    assert err <= tol * scale, f"{name}: max error {err:.3e} > {tol:g} * {scale:.3e}"


def test_goldens_present():
    assert len(GOLDENS) >= 10, "the Pinocchio goldens of robot-model are missing"


@pytest.mark.parametrize("path", GOLDENS, ids=lambda p: p.stem)
def test_matches_pinocchio_goldens(path):
    g = load(path)
    m = model_of(g)
    assert m.nv == g["nv"] and m.nq == g["nv"]
    assert m.joint_names == g["joint_names"]
    assert abs(m.total_mass - g["total_mass_urdf"]) <= 1e-12 * g["total_mass_urdf"]
    for i, s in enumerate(g["states"]):
        q, v, a, tau = (np.array(s[k]) for k in ("q", "v", "a", "tau"))
        M = m.crba(q)
        np.testing.assert_array_equal(M, M.T)  # the full symmetric matrix
        close(f"{i} crba", M, s["mass_matrix"])
        close(f"{i} nle", m.nonlinear_effects(q, v), s["nonlinear_effects"])
        close(f"{i} gravity", m.gravity(q), s["gravity"])
        close(f"{i} rnea", m.rnea(q, v, a), s["inverse_dynamics"])
        close(f"{i} aba", m.aba(q, v, tau), s["forward_dynamics"])
        close(f"{i} forward_dynamics", m.forward_dynamics(q, v, tau), s["forward_dynamics"])
        close(f"{i} coriolis", m.coriolis_matrix(q, v), s["coriolis_matrix"])
        close(f"{i} kinetic", m.kinetic_energy(q, v), s["kinetic_energy"])
        close(
            f"{i} potential",
            m.potential_energy(q),
            s["potential_energy"] + g["potential_energy_root_links"],
        )
        close(f"{i} jacobian", m.frame_jacobian(q, g["frame"]), s["frame_jacobian"])
        H = m.frame_placement(q, g["frame"])
        close(f"{i} translation", H[:3, 3], s["frame_translation"])
        close(f"{i} rotation", H[:3, :3], s["frame_rotation"])
        np.testing.assert_array_equal(H[3], [0.0, 0.0, 0.0, 1.0])


@pytest.mark.parametrize("path", GOLDENS, ids=lambda p: p.stem)
def test_bit_for_bit_with_rust_cli(path, cargo_xtask, tmp_path):
    g = load(path)
    # serde_json (without its float_roundtrip feature) parses long decimals to within an
    # ulp, not always to the nearest double; with 12 significant digits its exact fast path
    # applies, so the CLI and Python evaluate the very same doubles.
    def q12(x):
        return [float(f"{v:.12g}") for v in x]

    states = [{"q": q12(s["q"]), "qd": q12(s["v"]), "qdd": q12(s["a"]), "tau": q12(s["tau"])} for s in g["states"]]
    sf = tmp_path / "states.json"
    sf.write_text(json.dumps(states))
    args = ["dynamics", "--urdf", ROOT / g["urdf"], "--states", sf]
    for j, p in g["locks"]:
        args += ["--lock", f"{j}={p!r}"]
    r = cargo_xtask(*args)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    m = model_of(g)
    assert out["joints"] == m.joint_names
    assert len(out["states"]) == len(states)
    for st, rust in zip(states, out["states"]):
        q, v, a, tau = (np.array(st[k]) for k in ("q", "qd", "qdd", "tau"))
        np.testing.assert_array_equal(m.crba(q), np.array(rust["mass_matrix"]))
        np.testing.assert_array_equal(m.nonlinear_effects(q, v), rust["nonlinear_effects"])
        np.testing.assert_array_equal(m.gravity(q), rust["gravity"])
        np.testing.assert_array_equal(m.rnea(q, v, a), rust["inverse_dynamics"])
        np.testing.assert_array_equal(m.aba(q, v, tau), rust["forward_dynamics"])


def test_limits_and_names_of_the_paper_arm():
    m = nb.Model.from_urdf(ROOT / "models/xia2019-2link/xia2019-2link.urdf")
    assert m.nv == 2
    assert [j["index"] for j in m.joints] == [0, 1]
    assert m.joint_names == [j["name"] for j in m.joints]
    for key, arr in (("lower", m.lower_position_limit), ("upper", m.upper_position_limit)):
        for j, x in zip(m.joints, arr):
            assert (j[key] is None and np.isinf(x)) or j[key] == x
    assert m.gravity_vector.tolist() == [0.0, 0.0, -9.81]
    assert "tool" in m.link_names


def test_lock_removes_the_joint():
    full = nb.Model.from_urdf(ROOT / "models/panda/panda.urdf")
    locked = nb.Model.from_urdf(ROOT / "models/panda/panda.urdf", lock={"panda_joint7": 0.3})
    assert locked.nv == full.nv - 1
    assert "panda_joint7" not in locked.joint_names
    # The locked model's M is the full M restricted to the remaining joints at q7 = 0.3.
    q = np.linspace(-0.5, 0.5, 7)
    q[6] = 0.3
    np.testing.assert_allclose(locked.crba(q[:6]), full.crba(q)[:6, :6], rtol=0, atol=1e-12)


try:
    import pinocchio as pin
except ImportError:  # the optional `pin` wheel is not installed
    pin = None


def to_pin_q(pm, q):
    """Angles in Pinocchio's joint order -> Pinocchio's q, where a continuous joint is (cos, sin)."""
    out = np.zeros(pm.nq)
    for jid in range(1, pm.njoints):
        j = pm.joints[jid]
        if j.nq == 2:
            out[j.idx_q], out[j.idx_q + 1] = np.cos(q[j.idx_v]), np.sin(q[j.idx_v])
        else:
            out[j.idx_q] = q[j.idx_v]
    return out


@pytest.mark.skipif(pin is None, reason="pinocchio (PyPI `pin`) is not installed: live 1e-10 comparison skipped")
@pytest.mark.parametrize("path", GOLDENS, ids=lambda p: p.stem)
def test_matches_live_pinocchio(path):
    g = load(path)
    pm = pin.buildModelFromUrdf(str(ROOT / g["urdf"]))
    if g["locks"]:
        q_ref = pin.neutral(pm)
        for j, p in g["locks"]:
            q_ref[pm.joints[pm.getJointId(j)].idx_q] = p
        pm = pin.buildReducedModel(pm, [pm.getJointId(j) for j, _ in g["locks"]], q_ref)
    pm.gravity.linear = np.array(g["gravity"])
    pd = pm.createData()
    m = model_of(g)
    # Pinocchio may order joints differently (children by name): P maps ours to its order.
    P = np.zeros((m.nv, m.nv))
    for jid in range(1, pm.njoints):
        P[pm.joints[jid].idx_v, m.joint_names.index(pm.names[jid])] = 1.0
    for s in g["states"]:
        q, v, a, tau = (np.array(s[k]) for k in ("q", "v", "a", "tau"))
        pq, pv, pa, pt = to_pin_q(pm, P @ q), P @ v, P @ a, P @ tau
        close("rnea", m.rnea(q, v, a), P.T @ pin.rnea(pm, pd, pq, pv, pa), 1e-10)
        M = pin.crba(pm, pd, pq)
        M = np.triu(M) + np.triu(M, 1).T
        close("crba", m.crba(q), P.T @ M @ P, 1e-10)
        close("nle", m.nonlinear_effects(q, v), P.T @ pin.nonLinearEffects(pm, pd, pq, pv), 1e-10)
        close("gravity", m.gravity(q), P.T @ pin.computeGeneralizedGravity(pm, pd, pq), 1e-10)
        close("aba", m.aba(q, v, tau), P.T @ pin.aba(pm, pd, pq, pv, pt), 1e-10)
        C = pin.computeCoriolisMatrix(pm, pd, pq, pv)
        close("coriolis", m.coriolis_matrix(q, v), P.T @ C @ P, 1e-10)
        close("kinetic", m.kinetic_energy(q, v), pin.computeKineticEnergy(pm, pd, pq, pv), 1e-10)
