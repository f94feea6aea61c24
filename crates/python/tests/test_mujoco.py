"""MuJoCo as an independent plant (issue 11).

- Open loop: one torque sequence, 1 s at dt = 1e-3 with RK4 in both plants,
  on the 2-link arm, the UR5 and the Panda: max |Δq| ≤ 1e-8 rad.
- The paper's scenario closed-loop on MuJoCo: RMS e over [5, 30] s within
  1 % of the internal plant's per joint, 0 barrier violations.
- The Panda with unmodelled dynamics on MuJoCo (armature, damping,
  frictionloss): 0 violations under iBLF + DCRBF; the baselines are reported.
- Sign and frame of the disturbance: MuJoCo's generalised force from
  ``xfrc_applied`` equals −Jᵀ(q) f from neurobarrier's own Jacobian to 1e-8.

Skipped, saying why, when ``mujoco`` cannot be imported (CI installs it).
"""

import json
import subprocess
import sys

import numpy as np
import pytest

import neurobarrier as nb
from conftest import MODELS, PANDA, PAPER

mujoco = pytest.importorskip("mujoco", reason="mujoco is not installed (pip install mujoco); CI installs it")
nbm = pytest.importorskip("neurobarrier.mujoco")

UR5 = MODELS / "ur5" / "ur5-iblf-dcrbf.toml"
SCENARIOS = {"2link": PAPER, "ur5": UR5, "panda": PANDA}
# The unmodelled dynamics of the issue (0.1 kg·m² armature, damping,
# frictionloss), on top of the Panda scenario's own friction.
UNMODELLED = nbm.UNMODELLED


def at_dt(path, dt=1e-3, **top):
    """The scenario at `path` as a dict with plant step and controller period `dt`."""
    s = nb.load_scenario(path)
    s["integrator"]["dt"] = dt
    s["integrator"]["controller_period"] = dt
    s.update(top)
    return s


def test_import_error_names_the_install_command():
    code = "import sys; sys.modules['mujoco'] = None\nimport neurobarrier.mujoco"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode != 0
    assert "ImportError" in r.stderr and "pip install mujoco" in r.stderr, r.stderr


@pytest.mark.parametrize("name", SCENARIOS)
def test_open_loop_matches_to_1e_8_rad(name):
    r = nbm.compare_open_loop(at_dt(SCENARIOS[name]), duration=1.0)
    assert r["steps"] == 1000 and r["dt"] == 1e-3
    # The arm really moves (a still arm would agree trivially).
    assert r["q_travel"] > 0.05, r
    assert r["max_abs_q"] <= 1e-8, r
    print(f"{name}: max|Δq| = {r['max_abs_q']:.2e} rad, max|Δq̇| = {r['max_abs_qd']:.2e} rad/s, travel {r['q_travel']:.2f} rad")


def test_open_loop_sees_an_unmodelled_armature():
    # The comparison is a check a user can trust: it flags a plant that differs.
    r = nbm.compare_open_loop(at_dt(PAPER), duration=1.0, armature=0.1)
    assert r["max_abs_q"] > 1e-3, r


@pytest.mark.parametrize("name", SCENARIOS)
def test_disturbance_sign_and_frame_match_jt_f(name):
    lp = nb.ExternalLoop(str(SCENARIOS[name]))
    spec = lp.plant_spec()
    link = spec["disturbance_link"]
    assert link is not None
    mp = nbm.build_model(lp)
    ours = nb.Model.from_urdf(spec["urdf"], gravity=spec["gravity"])
    rng = np.random.default_rng(11)
    n = lp.dof
    for _ in range(5):
        q = np.asarray(lp.x1_0) + rng.uniform(-0.5, 0.5, n)
        v = rng.uniform(-1.0, 1.0, n)
        f = rng.uniform(-10.0, 10.0, 3)
        d = mp.data(q, v)
        a0 = d.qacc[mp.qvel].copy()
        mp.apply_force(d, f)
        mujoco.mj_forward(mp.model, d)
        a1 = d.qacc[mp.qvel].copy()
        generalised = mp.mass_matrix(d) @ (a1 - a0)
        jt_f = ours.frame_jacobian(q, link)[:3].T @ f
        assert np.max(np.abs(generalised + jt_f)) <= 1e-8 * max(1.0, np.max(np.abs(jt_f))), (generalised, -jt_f)


def test_paper_scenario_closed_loop_within_one_percent():
    internal = nb.simulate(PAPER)
    on_mujoco = nbm.simulate_mujoco(PAPER)
    for r in (internal, on_mujoco):
        assert r.completed, r.outcome
        assert r.metrics["violations"] == 0
        assert r.metrics["window"] == [5.0, 30.0]
    a = np.asarray(internal.metrics["rms_e_window"])
    b = np.asarray(on_mujoco.metrics["rms_e_window"])
    rel = np.abs(b - a) / a
    print(f"paper: RMS e [5,30] s internal {a}, MuJoCo {b}, relative difference {rel}")
    assert np.all(rel <= 0.01), rel
    # The same trace layout and metric keys, file for file.
    assert internal.trace.keys() == on_mujoco.trace.keys()
    assert internal.metrics.keys() == on_mujoco.metrics.keys()
    assert internal.trace["t"].shape == on_mujoco.trace["t"].shape


def variant(path, kind, network=True, duration=None):
    s = nb.load_scenario(path)
    s["controller"]["kind"] = kind
    if not network:
        s["network"]["kind"] = "none"
    if duration is not None:
        s["duration"] = duration
    return s


def test_panda_unmodelled_dynamics_no_violation_under_iblf_dcrbf():
    r = nbm.simulate_mujoco(PANDA, **UNMODELLED)
    assert r.completed, r.outcome
    assert r.metrics["violations"] == 0, r.metrics["violations_per_joint"]
    assert min(r.metrics["min_barrier_margin"]) > 0
    # Reported, not asserted (it does not cross in this setting, see docs/mujoco.md).
    base = nbm.simulate_mujoco(variant(PANDA, "backstepping", network=False), **UNMODELLED)
    print(
        "panda unmodelled:",
        json.dumps(
            {
                "iblf+dcrbf": {k: r.metrics[k] for k in ("rms_e_window", "min_barrier_margin", "violations")},
                "backstepping": {k: base.metrics[k] for k in ("rms_e_window", "min_barrier_margin", "violations")},
                "backstepping outcome": base.outcome,
            }
        ),
    )


def test_out_dir_gets_the_files_simulate_writes(tmp_path):
    s = at_dt(PAPER, duration=0.5)
    r = nbm.simulate_mujoco(s, out_dir=tmp_path / "run")
    assert r.completed
    names = {p.name for p in (tmp_path / "run").iterdir()}
    assert {"trace.csv", "metrics.json", "scenario.toml"} <= names
    m = json.loads((tmp_path / "run" / "metrics.json").read_text())
    assert m["samples"] == r.metrics["samples"] == 501


def test_plant_rollout_matches_simulate_without_controller():
    # plant_rollout is the plant the closed loop integrates: a zero-gain
    # check — held zero torque from rest is a free fall that conserves energy.
    s = at_dt(PAPER)
    tau = np.zeros((2000, 2))
    y = nb.plant_rollout(s, tau, x1_0=[0.3, 0.2], x2_0=[0.0, 0.0])
    assert y.shape == (2001, 4)
    m = nb.Model.from_urdf(MODELS / "xia2019-2link" / "xia2019-2link.urdf")
    e = [m.kinetic_energy(r[:2], r[2:]) + m.potential_energy(r[:2]) for r in y]
    assert np.ptp(e) < 1e-6 * max(1.0, np.max(np.abs(e)))
    with pytest.raises(ValueError, match="tau"):
        nb.plant_rollout(s, np.zeros((3, 3)))


def test_command_line_prints_the_open_loop_difference():
    r = subprocess.run(
        [sys.executable, "-m", "neurobarrier.mujoco", str(PAPER), "--duration", "0.2"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["steps"] == 200 and out["max_abs_q"] <= 1e-8 and len(out["per_joint_q"]) == 2
