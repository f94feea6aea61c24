"""Pinocchio's conventions from Python, checked against `pin` itself:
joint order and (cos, sin) continuous joints (`neurobarrier.pinocchio.Layout`),
frame ids and the three reference frames of `frame_jacobian`, Pinocchio's
potential energy, batched calls, and the example-robot-data collection.

`cargo xtask test` installs `pin` and `example-robot-data`; without them the
tests that need them skip, saying so.
"""

import pathlib
import sys
import warnings
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import neurobarrier as nb
from neurobarrier.pinocchio import Layout
from conftest import MODELS

pin = pytest.importorskip("pinocchio", reason="pin (Pinocchio) is not installed; cargo xtask test installs it")

VENDOR = MODELS / "vendor"
BAXTER = VENDOR / "baxter.urdf"
BAXTER_MIMIC = ["l_gripper_r_finger_joint", "r_gripper_r_finger_joint"]
UR5_CONTINUOUS = MODELS / "fixtures" / "ur5_robot_continuous.urdf"


def load(path, lock=None):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", nb.ModelWarning)
        return nb.Model.from_urdf(path, lock=lock or {})


def pin_model(path, lock=()):
    pm = pin.buildModelFromUrdf(str(path))
    if lock:
        ids = [pm.getJointId(j) for j in lock]
        pm = pin.buildReducedModel(pm, ids, pin.neutral(pm))
    return pm


def random_state(layout, m, rng):
    lo = np.where(np.isfinite(m.lower_position_limit), m.lower_position_limit, -np.pi)
    hi = np.where(np.isfinite(m.upper_position_limit), m.upper_position_limit, np.pi)
    q = rng.uniform(lo, hi)
    return q, rng.uniform(-1, 1, m.nv), rng.uniform(-1, 1, m.nv), rng.uniform(-1, 1, m.nv)


def close(ours, ref, what, tol=1e-10):
    scale = max(1.0, float(np.max(np.abs(ref)))) if np.size(ref) else 1.0
    err = float(np.max(np.abs(ours - ref))) if np.size(ref) else 0.0
    assert err <= tol * scale, f"{what}: max |ours − pin| = {err:.3e} (scale {scale:.3e})"


def check_against_pin(m, pm, rng, states=3, what=""):
    L = Layout(m)
    assert L.joint_names == list(pm.names)[1:], what
    assert (L.nq, L.nv) == (pm.nq, pm.nv), what
    if m.nv == 0:
        return  # no moving joint (e.g. an empty robot): nothing to evaluate
    pd = pm.createData()
    for _ in range(states):
        q, v, a, tau = random_state(L, m, rng)
        qp, vp, ap, taup = L.q_to_pinocchio(q), L.v_to_pinocchio(v), L.v_to_pinocchio(a), L.v_to_pinocchio(tau)
        close(L.v_to_pinocchio(m.rnea(q, v, a)), pin.rnea(pm, pd, qp, vp, ap), f"{what} rnea")
        M = m.crba(q)
        Mp = pin.crba(pm, pd, qp)
        Mp = np.triu(Mp) + np.triu(Mp, 1).T
        close(L.matrix_to_pinocchio(M), Mp, f"{what} crba")
        close(L.v_to_pinocchio(m.nonlinear_effects(q, v)), pin.nonLinearEffects(pm, pd, qp, vp), f"{what} nle")
        close(L.v_to_pinocchio(m.gravity(q)), pin.computeGeneralizedGravity(pm, pd, qp), f"{what} g")
        ref = pin.aba(pm, pd, qp, vp, taup)
        if np.all(np.isfinite(ref)) and np.linalg.cond(Mp) < 1e8:
            close(L.v_to_pinocchio(m.aba(q, v, tau)), ref, f"{what} aba", tol=1e-10 * np.linalg.cond(Mp))


def test_baxter_in_pinocchio_order_equals_pin():
    m = load(BAXTER, {j: 0.0 for j in BAXTER_MIMIC})
    pm = pin_model(BAXTER, BAXTER_MIMIC)
    # the orders really differ here: the right arm first in this package
    assert m.joint_names != list(pm.names)[1:]
    check_against_pin(m, pm, np.random.default_rng(1), what="baxter")


def test_continuous_joints_in_cos_sin_form_equal_pin():
    m = load(UR5_CONTINUOUS)
    pm = pin_model(UR5_CONTINUOUS)
    L = Layout(m)
    assert any(L.continuous) and L.nq == pm.nq > L.nv == pm.nv
    check_against_pin(m, pm, np.random.default_rng(2), what="ur5 continuous")


def test_round_trips():
    m = load(UR5_CONTINUOUS)
    L = Layout(m)
    rng = np.random.default_rng(3)
    v = rng.normal(size=(5, m.nv))
    # permutations are exact
    assert np.array_equal(L.v_from_pinocchio(L.v_to_pinocchio(v)), v)
    M = rng.normal(size=(5, m.nv, m.nv))
    assert np.array_equal(L.matrix_from_pinocchio(L.matrix_to_pinocchio(M)), M)
    # an angle through (cos, sin): the same angle in (−π, π], to a few ulp
    q = rng.uniform(-np.pi, np.pi, size=(5, m.nv))
    back = L.q_from_pinocchio(L.q_to_pinocchio(q))
    assert np.max(np.abs(back - q)) <= 4 * np.spacing(np.pi)
    qp = L.q_to_pinocchio(q)
    assert np.max(np.abs(L.q_to_pinocchio(L.q_from_pinocchio(qp)) - qp)) <= 4 * np.spacing(1.0)
    # a chain without continuous joints: q maps exactly
    p = load(MODELS / "panda" / "panda.urdf")
    Lp = Layout(p)
    qq = rng.uniform(-1, 1, size=(3, p.nv))
    assert np.array_equal(Lp.q_from_pinocchio(Lp.q_to_pinocchio(qq)), qq)


def test_layout_refuses_bad_shapes_and_pairs():
    L = Layout(load(UR5_CONTINUOUS))
    with pytest.raises(ValueError, match="q_pin"):
        L.q_from_pinocchio(np.zeros(L.nv))
    with pytest.raises(ValueError, match=r"\(0, 0\)"):
        L.q_from_pinocchio(np.zeros(L.nq))
    with pytest.raises(ValueError, match="finite"):
        L.q_from_pinocchio(np.full(L.nq, np.nan))
    with pytest.raises(ValueError, match="v"):
        L.v_to_pinocchio(np.zeros(L.nv + 1))


@pytest.mark.parametrize("urdf", [MODELS / "panda" / "panda.urdf", VENDOR / "ur5_robot.urdf", VENDOR / "GEN3-7DOF-VISION_ARM_URDF_V12.urdf"])
@pytest.mark.parametrize("rf", ["LOCAL", "WORLD", "LOCAL_WORLD_ALIGNED"])
def test_frame_jacobian_in_each_reference_frame_equals_pin(urdf, rf):
    m = load(urdf)
    pm = pin_model(urdf)
    pd = pm.createData()
    L = Layout(m)
    rng = np.random.default_rng(4)
    ref = getattr(pin.ReferenceFrame, rf)
    for link in [m.link_names[-1], m.link_names[len(m.link_names) // 2]]:
        fid = pm.getFrameId(link)
        for _ in range(2):
            q = rng.uniform(-1, 1, m.nv)
            J = m.frame_jacobian(q, link, rf)
            Jp = pin.computeFrameJacobian(pm, pd, L.q_to_pinocchio(q), fid, ref)
            close(J[:, L.order], Jp, f"{urdf.name} {link} {rf}", tol=1e-12)
            # the pinocchio enum is accepted, and so is the frame id
            assert np.array_equal(m.frame_jacobian(q, m.link_names.index(link), ref), J)


def test_frame_ids_and_bad_frames():
    m = load(MODELS / "panda" / "panda.urdf")
    q = np.zeros(m.nv)
    for i, name in enumerate(m.link_names):
        assert np.array_equal(m.frame_placement(q, i), m.frame_placement(q, name))
    with pytest.raises(ValueError, match=r"0\.\.\d+"):
        m.frame_jacobian(q, len(m.link_names))
    with pytest.raises(ValueError, match="out of range"):
        m.frame_placement(q, -1)
    with pytest.raises(TypeError, match="frame: expected a link name"):
        m.frame_jacobian(q, 1.5)
    with pytest.raises(TypeError, match="frame"):
        m.frame_jacobian(q, True)
    with pytest.raises(ValueError, match="reference_frame"):
        m.frame_jacobian(q, 0, "GLOBAL")


def test_frame_jacobian_name_cache_follows_the_frame():
    """`frame_jacobian` remembers the last frame name it resolved (by object
    identity); alternating names, equal strings that are other objects, ids
    and a bad name in between must each give that frame's own Jacobian, the
    one `frame_placement`'s finite difference gives (independent of the
    cache: its origin velocity is the Jacobian's linear rows)."""
    m = load(MODELS / "panda" / "panda.urdf")
    rng = np.random.default_rng(11)
    q = rng.uniform(-1, 1, m.nv)
    names = [m.link_names[-1], m.link_names[3], m.link_names[-1]]
    h = 1e-6

    def fd_linear(link):
        cols = []
        for i in range(m.nv):
            e = np.zeros(m.nv)
            e[i] = h
            cols.append((m.frame_placement(q + e, link)[:3, 3] - m.frame_placement(q - e, link)[:3, 3]) / (2 * h))
        return np.array(cols).T

    expected = {n: fd_linear(n) for n in set(names)}
    for name in names + ["".join(list(names[1])), names[0]]:
        J = m.frame_jacobian(q, name)
        np.testing.assert_allclose(J[:3], expected[name], atol=1e-8)
        assert np.array_equal(J, m.frame_jacobian(q, m.link_names.index(name)))
        with pytest.raises(ValueError, match="no link named"):
            m.frame_jacobian(q, name + "_typo")
        assert np.array_equal(m.frame_jacobian(q, name), J)


def test_potential_energy_in_pinocchios_convention():
    urdf = VENDOR / "GEN3-7DOF-VISION_ARM_URDF_V12.urdf"
    m = load(urdf)
    pm = pin_model(urdf)
    pd = pm.createData()
    L = Layout(m)
    rng = np.random.default_rng(5)
    for _ in range(3):
        q = rng.uniform(-1, 1, m.nv)
        ref = pin.computePotentialEnergy(pm, pd, L.q_to_pinocchio(q))
        ours = m.potential_energy(q, convention="pinocchio")
        assert abs(ours - ref) <= 1e-10 * max(1.0, abs(ref))
        # the default counts the fixed root link too: a constant offset
        assert m.potential_energy(q) - ours == pytest.approx(m.potential_energy(np.zeros(m.nv)) - m.potential_energy(np.zeros(m.nv), "pinocchio"), abs=1e-12)
    # the offset is the root link's m g z_c, read from the URDF itself (base_link,
    # the only link welded to the root; no fixed joint hangs off it)
    root = ET.parse(urdf).getroot()
    base = next(l for l in root.iter("link") if l.get("name") == "base_link")
    assert not [j for j in root.iter("joint") if j.find("parent").get("link") == "base_link" and j.get("type") == "fixed"]
    mass = float(base.find("inertial/mass").get("value"))
    z_c = float(base.find("inertial/origin").get("xyz").split()[2])
    offset = m.potential_energy(np.zeros(m.nv)) - m.potential_energy(np.zeros(m.nv), "pinocchio")
    assert offset == pytest.approx(mass * 9.81 * z_c, rel=1e-12)
    assert offset > 0.1
    with pytest.raises(ValueError, match="convention"):
        m.potential_energy(np.zeros(m.nv), convention="urdf")


# --- the example-robot-data collection ---------------------------------------

def erd_urdfs():
    for p in map(pathlib.Path, sys.path):
        d = p / "cmeel.prefix" / "share" / "example-robot-data" / "robots"
        if d.is_dir():
            return sorted(d.rglob("*.urdf"))
    return []


def mimic_relations(path):
    """{follower: (leader, multiplier, offset)} of the moving joints with a <mimic>."""
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError:
        return {}
    out = {}
    for j in root.iter("joint"):
        mm = j.find("mimic")
        # a <mimic> on a fixed joint means nothing (talos' grippers carry some)
        if mm is not None and j.get("type") != "fixed":
            out[j.get("name")] = (mm.get("joint"), float(mm.get("multiplier", "1")), float(mm.get("offset", "0")))
    return out


def joint_names_of(path):
    return {j.get("name") for j in ET.parse(path).getroot().iter("joint")}


def check_mimic_against_pin(m, path, followers, lock, rng, states=2, what=""):
    """The mimic model against Pinocchio's model with every follower an independent joint
    (mimic=False, the `lock`ed joints reduced away), at q_full = G q + o and projected:
    M = G^T M_full G, h = G^T h_full, g = G^T g_full, tau = G^T rnea_full, and
    aba = M^-1 (tau - h). G is built here from the XML (chains composed)."""
    pf = pin_model(path, list(lock))
    pfd = pf.createData()
    names = m.joint_names
    col = {j: k for k, j in enumerate(names)}
    chains = {}
    for f in followers:
        k, o, cur = 1.0, 0.0, f
        while cur in followers:
            leader, mult, off = followers[cur]
            o, k, cur = o + k * off, k * mult, leader
        chains[f] = (cur, k, o)
    G, off = np.zeros((pf.nv, m.nv)), np.zeros(pf.nv)
    for jid in range(1, pf.njoints):
        jn, iv = pf.names[jid], pf.joints[jid].idx_v
        if jn in chains:
            leader, k, o = chains[jn]
            G[iv, col[leader]], off[iv] = k, o
        else:
            G[iv, col[jn]] = 1.0

    def to_pin_q(qf):
        q = np.zeros(pf.nq)
        for jid in range(1, pf.njoints):
            j = pf.joints[jid]
            x = qf[j.idx_v]
            if j.nq == 2:
                q[j.idx_q], q[j.idx_q + 1] = np.cos(x), np.sin(x)
            else:
                q[j.idx_q] = x
        return q

    for _ in range(states):
        q, v, a, tau = random_state(None, m, rng)
        qp, vp, ap = to_pin_q(G @ q + off), G @ v, G @ a
        Mp = pin.crba(pf, pfd, qp)
        Mp = G.T @ (np.triu(Mp) + np.triu(Mp, 1).T) @ G
        close(m.crba(q), Mp, f"{what} crba")
        hp = G.T @ pin.nonLinearEffects(pf, pfd, qp, vp)
        close(m.nonlinear_effects(q, v), hp, f"{what} nle")
        close(m.gravity(q), G.T @ pin.computeGeneralizedGravity(pf, pfd, qp), f"{what} g")
        close(m.rnea(q, v, a), G.T @ pin.rnea(pf, pfd, qp, vp, ap), f"{what} rnea")
        cond = np.linalg.cond(Mp)
        if cond < 1e8:
            close(m.aba(q, v, tau), np.linalg.solve(Mp, tau - hp), f"{what} aba", tol=1e-10 * cond)


def check_pin_mimic_model(m, path, rng, states=2, what=""):
    """Against Pinocchio's own mimic model (buildModelFromUrdf(path, mimic=True)), where
    Pinocchio builds one: its independent joints in Model.pinocchio_order, M, h, g, RNEA
    (Pinocchio 4.1's aba refuses mimic joints, so FD is checked by the projection above)."""
    pm = pin.buildModelFromUrdf(str(path), mimic=True)
    pd = pm.createData()
    L = Layout(m)
    independent = [pm.names[i] for i in range(1, pm.njoints) if pm.joints[i].shortname() != "JointModelMimic"]
    assert L.joint_names == independent, what
    assert (L.nq, L.nv) == (pm.nq, pm.nv), what
    for _ in range(states):
        q, v, a, _tau = random_state(L, m, rng)
        qp, vp, ap = L.q_to_pinocchio(q), L.v_to_pinocchio(v), L.v_to_pinocchio(a)
        close(L.v_to_pinocchio(m.rnea(q, v, a)), pin.rnea(pm, pd, qp, vp, ap), f"{what} rnea (mimic=True)")
        Mp = pin.crba(pm, pd, qp)
        close(L.matrix_to_pinocchio(m.crba(q)), np.triu(Mp) + np.triu(Mp, 1).T, f"{what} crba (mimic=True)")
        close(L.v_to_pinocchio(m.nonlinear_effects(q, v)), pin.nonLinearEffects(pm, pd, qp, vp), f"{what} nle (mimic=True)")
        close(L.v_to_pinocchio(m.gravity(q)), pin.computeGeneralizedGravity(pm, pd, qp), f"{what} g (mimic=True)")


ERD = erd_urdfs()


@pytest.mark.skipif(not ERD, reason="example-robot-data is not installed; cargo xtask test installs it")
def test_every_example_robot_data_urdf_pinocchio_loads_agrees_with_pin():
    rng = np.random.default_rng(6)
    loaded, mimic_modelled, mimic_locked, report = 0, [], [], []
    for f in ERD:
        try:
            pin.buildModelFromUrdf(str(f))
        except Exception:  # noqa: BLE001 - Pinocchio refuses it: not in the corpus
            report.append(f"{f.name}: Pinocchio refuses it")
            continue
        followers = mimic_relations(f)
        if not followers:
            m, pm = load(f), pin_model(f)
            check_against_pin(m, pm, rng, states=2, what=f.name)
            loaded += 1
            continue
        # mimic joints load by default, modelled; only a mimic of a joint the file does
        # not have (alex_psyonic_hands) is refused, in one error naming every such joint
        # and the `lock=` that loads them instead
        absent = sorted(j for j, (leader, _, _) in followers.items() if leader not in joint_names_of(f))
        lock = {}
        if absent:
            with pytest.raises(nb.ModelError, match="lock=") as e:
                load(f)
            assert all(f"`{j}`" in str(e.value) for j in absent), str(e.value)
            lock = {j: 0.0 for j in absent}
            mimic_locked.append(f"{f.name} ({len(absent)} locked)")
        m = load(f, lock)
        modelled = {j: r for j, r in followers.items() if j not in lock}
        # the followers are not coordinates: Pinocchio's independent-joint model less them
        assert m.nv == pin_model(f, list(lock)).nv - len(modelled), f.name
        assert not set(modelled) & set(m.joint_names), f.name
        check_mimic_against_pin(m, f, modelled, lock, rng, what=f.name)
        try:
            pin.buildModelFromUrdf(str(f), mimic=True)
            builds = True
        except ValueError:  # "The parent joint of the mimic joint is not in the kinematic tree"
            builds = False
        if builds and not lock:
            check_pin_mimic_model(m, f, rng, what=f.name)
        mimic_modelled.append(f.name + ("" if builds else " (projected only)"))
        loaded += 1
    print(
        f"example-robot-data: {loaded} files agree with pin ({len(mimic_modelled)} with their mimic joints modelled: "
        f"{', '.join(mimic_modelled)}; locked by the test: {', '.join(mimic_locked) or 'none'}); {'; '.join(report)}"
    )
    assert loaded >= 60


# --- batched calls -------------------------------------------------------------

@pytest.mark.parametrize("n_rows", [0, 1, 13, 200])
def test_batched_calls_equal_the_single_calls_bit_for_bit(n_rows):
    m = load(MODELS / "panda" / "panda.urdf")
    rng = np.random.default_rng(7)
    Q, V, A = (rng.uniform(-1, 1, (n_rows, m.nv)) for _ in range(3))
    cases = {
        "rnea": ((Q, V, A), (n_rows, m.nv)),
        "crba": ((Q,), (n_rows, m.nv, m.nv)),
        "nonlinear_effects": ((Q, V), (n_rows, m.nv)),
        "gravity": ((Q,), (n_rows, m.nv)),
        "coriolis_matrix": ((Q, V), (n_rows, m.nv, m.nv)),
        "aba": ((Q, V, A), (n_rows, m.nv)),
    }
    for name, (args, shape) in cases.items():
        out = getattr(m, name)(*args)
        assert out.shape == shape and out.dtype == np.float64, name
        for k in range(n_rows):
            assert np.array_equal(out[k], getattr(m, name)(*(x[k] for x in args))), (name, k)
    # a Fortran-ordered view is read correctly too
    F = np.asfortranarray(Q)
    assert np.array_equal(m.gravity(F), m.gravity(Q))


def test_batched_calls_refuse_bad_batches_naming_the_argument():
    m = load(MODELS / "xia2019-2link" / "xia2019-2link.urdf")
    Q = np.zeros((4, 2))
    with pytest.raises(ValueError, match=r"v: expected a float64 array of shape \(4, 2\)"):
        m.rnea(Q, np.zeros((3, 2)), Q)
    with pytest.raises(ValueError, match="q: expected .*shape \\(2,\\), or a batch of shape \\(N, 2\\).*shape \\(4, 3\\)"):
        m.crba(np.zeros((4, 3)))
    with pytest.raises(ValueError, match="dtype"):
        m.gravity(np.zeros((4, 2), dtype=np.float32))
    bad = Q.copy()
    bad[2, 1] = np.nan
    with pytest.raises(ValueError, match=r"q\[2, 1\] is not finite"):
        m.rnea(bad, Q, Q)
    with pytest.raises(ValueError, match="a"):
        m.rnea(Q, Q, [0.0, 0.0])


def test_mimic_joints_are_listed_with_their_leader_ratio_and_offset():
    m = load(BAXTER)
    mim = {d["name"]: d for d in m.mimic_joints}
    assert set(mim) == set(BAXTER_MIMIC)
    root = ET.parse(BAXTER).getroot()
    for j in root.iter("joint"):
        el = j.find("mimic")
        if el is None or j.get("name") not in mim:
            continue
        d = mim[j.get("name")]
        assert d["mimicked"] == el.get("joint")
        assert d["ratio"] == float(el.get("multiplier", 1.0))
        assert d["offset"] == float(el.get("offset", 0.0))
        assert m.joint_names[d["joint"]] == el.get("joint")
    assert load(MODELS / "xia2019-2link" / "xia2019-2link.urdf").mimic_joints == []
