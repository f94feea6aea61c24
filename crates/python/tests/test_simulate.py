"""simulate(): same metrics as `cargo xtask simulate`, dict scenarios, the GIL
released (two threads overlap), Ctrl-C honoured."""

import concurrent.futures
import json
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import neurobarrier as nb
from conftest import PAPER, PANDA

# Measured, not reproducible: left out of the comparisons.
TIMING = {"step_time_ns_median", "step_time_ns_p90", "wall_time_s", "real_time_factor"}


def short(path, duration):
    s = nb.load_scenario(path)
    s["duration"] = duration
    return s


def comparable(metrics):
    return {k: v for k, v in metrics.items() if k not in TIMING | {"provenance"}}


def test_paper_run_equals_cargo_xtask_simulate(cargo_xtask, tmp_path):
    r = cargo_xtask("simulate", PAPER, "--out", tmp_path, "--no-plots")
    assert r.returncode == 0, r.stderr
    rust = json.loads((tmp_path / "metrics.json").read_text())
    py = nb.simulate(PAPER)
    assert py.completed and py.metrics["violations"] == 0
    assert comparable(py.metrics) == comparable(rust)
    # The trace too, bit for bit (the CSV holds shortest round-trip numbers).
    csv = np.loadtxt(tmp_path / "trace.csv", delimiter=",", skiprows=1)
    np.testing.assert_array_equal(py.trace["t"], csv[:, 0])
    np.testing.assert_array_equal(py.trace["x1"], csv[:, 1:3])
    np.testing.assert_array_equal(py.trace["v1"], csv[:, -1])


def test_trace_shapes_and_dict_round_trip():
    d = short(PAPER, 1.0)
    a = nb.simulate(d)
    rows = len(a.trace["t"])
    assert rows == 101  # every 10th of 1001 samples
    for k in ("x1", "xd", "x2", "alpha", "alpha_dot", "e", "z", "tau", "w_norm"):
        assert a.trace[k].shape == (rows, 2) and a.trace[k].dtype == np.float64
    np.testing.assert_array_equal(a.trace["e"], a.trace["x1"] - a.trace["xd"])
    assert a.final_weights.shape == (32, 2) and a.network == {"nodes": 32, "weights": 64}
    assert a.outcome == {"kind": "completed"}
    # A dict and a file of the same content give the same run.
    text = PAPER.read_text().replace("duration = 30.0", "duration = 1.0")
    path = PAPER.parent / ".pytest-paper-1s.toml"
    path.write_text(text)
    try:
        b = nb.simulate(path)
    finally:
        path.unlink()
    assert comparable(a.metrics) | {"scenario": None} == comparable(b.metrics) | {"scenario": None}
    np.testing.assert_array_equal(a.trace["tau"], b.trace["tau"])


def test_unknown_key_names_the_key():
    d = short(PAPER, 1.0)
    d["controller"]["k3"] = [1.0, 2.0]
    with pytest.raises(nb.ScenarioError, match="k3"):
        nb.simulate(d)


def test_missing_urdf_names_the_file():
    d = short(PAPER, 1.0)
    d["robot"]["urdf"] = "/nonexistent/arm.urdf"
    with pytest.raises(nb.ScenarioError, match="/nonexistent/arm.urdf"):
        nb.simulate(d)


def test_unsupported_value_names_the_key():
    d = short(PAPER, 1.0)
    d["initial"]["x1"] = [0.0, object()]
    with pytest.raises(TypeError, match=r"initial.x1\[1\]"):
        nb.simulate(d)


def test_missing_scenario_file():
    with pytest.raises(nb.ScenarioError, match="nope.toml"):
        nb.simulate("nope.toml")


def test_two_threads_run_in_parallel():
    """The GIL is released while stepping: the two calls' intervals overlap."""
    d = short(PANDA, 40.0)  # 80 000 periods of the 7-DOF arm: long enough to overlap on a loaded machine
    d["output"]["trace_decimation"] = 1000
    barrier = threading.Barrier(2)

    def work(_):
        barrier.wait()
        start = time.perf_counter()
        r = nb.simulate(d)
        end = time.perf_counter()
        return start, end, r

    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        (s1, e1, r1), (s2, e2, r2) = pool.map(work, range(2))
    assert max(s1, s2) < min(e1, e2), f"no overlap: [{s1}, {e1}] and [{s2}, {e2}]"
    assert r1.completed and r2.completed
    np.testing.assert_array_equal(r1.trace["tau"], r2.trace["tau"])


def test_ctrl_c_interrupts_a_long_run(tmp_path):
    script = textwrap.dedent(
        f"""
        import sys
        import threading
        import time
        import neurobarrier as nb
        s = nb.load_scenario({str(PANDA)!r})
        s["duration"] = 100000.0
        s["output"]["trace_decimation"] = 100000
        clock = time.pthread_getcpuclockid(threading.get_ident())

        def announce():
            # Once the main thread has spent 0.5 s of CPU time past this
            # point it is stepping inside nb.simulate (nothing else is left
            # before the call): CPU time, so a loaded machine cannot make the
            # signal arrive early.
            t0 = time.clock_gettime(clock)
            while time.clock_gettime(clock) < t0 + 0.5:
                time.sleep(0.01)
            print("stepping", flush=True)

        threading.Thread(target=announce, daemon=True).start()
        try:
            nb.simulate(s)
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(3)
        print("completed", flush=True)
        """
    )
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    # Waits for the child's word that it is stepping, not for a wall-clock time.
    line = p.stdout.readline().strip()
    assert line == "stepping", (line, p.communicate(timeout=120))
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 3, (out, err)
    assert "interrupted" in out


def test_plant_rollout_is_sims_rk4_of_the_aba_bit_for_bit():
    # plant_rollout advances sim's Integrated<RigidBodyPlant>: the classical
    # RK4 of the ABA, written here in numpy with the same operation order,
    # gives the same bits (no disturbance: q̈ = ABA(q, q̇, τ)).
    m = nb.Model.from_urdf(PAPER.parent / "xia2019-2link.urdf")
    dt, steps = 1e-3, 300
    rng = np.random.default_rng(7)
    tau = rng.uniform(-5.0, 5.0, size=(steps, 2))
    y = np.array([0.3, 1.9, -0.2, 0.4])
    got = nb.plant_rollout(str(PAPER), tau, x1_0=y[:2], x2_0=y[2:])

    def f(y, t):
        return np.concatenate([y[2:], m.aba(y[:2], y[2:], t)])

    ours = [y]
    half, sixth = 0.5 * dt, dt / 6.0
    for k in range(steps):
        k1 = f(y, tau[k])
        k2 = f(y + half * k1, tau[k])
        k3 = f(y + half * k2, tau[k])
        k4 = f(y + dt * k3, tau[k])
        y = y + sixth * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        ours.append(y)
    assert got.shape == (steps + 1, 4)
    assert np.array_equal(got, np.array(ours))


def test_external_loop_takes_x1_x2_and_can_keep_no_model():
    s = str(PAPER)
    for analysis in (True, False):
        lp = nb.ExternalLoop(s, analysis=analysis)
        tau = np.zeros(2)
        assert lp.control(x1=lp.x1_0, x2=lp.x2_0, out=tau)
        r = lp.finish()
        m = r["metrics"]
        absent = m["absent"]
        if analysis:
            assert not any("switched off" in a for a in absent)
            assert m["bounds"]["v2_0"] > 0.0
        else:
            assert any("switched off" in a for a in absent), absent
            assert m["bounds"]["v2_0"] is None
