"""`python -m neurobarrier`: help without a command, --version, the shipped
models, and the simulate / dynamics / compare / reproduce-paper commands, run
as a user runs them (a subprocess in a directory outside the repository).

The sweep command has its own tests in test_sweep_ray.py.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import neurobarrier as nb
from conftest import MODELS, ROOT


def cli(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "neurobarrier", *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=600
    )


def test_no_command_prints_the_help_and_exits_0(tmp_path):
    r = cli(cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    for command in ("simulate", "dynamics", "sweep", "compare", "reproduce-paper", "models"):
        assert command in r.stdout
    assert cli("--help", cwd=tmp_path).stdout == r.stdout


def test_version_is_the_package_version(tmp_path):
    r = cli("--version", cwd=tmp_path)
    assert r.returncode == 0
    assert r.stdout.strip() == f"neurobarrier {nb.__version__}"


def test_an_unknown_command_is_a_usage_error(tmp_path):
    r = cli("simulat", cwd=tmp_path)
    assert r.returncode == 2
    assert "invalid choice" in r.stderr and "simulate" in r.stderr


def test_models_lists_the_shipped_files(tmp_path):
    r = cli("models", cwd=tmp_path)
    assert r.returncode == 0
    listed = [ln for ln in r.stdout.splitlines() if not ln.startswith("#")]
    assert listed == nb.models.names()
    assert "xia2019-2link/paper-dcrbf.toml" in listed and "panda/panda.urdf" in listed


def test_shipped_models_equal_the_repository_files():
    # Every file of the repository's models/{xia2019-2link,panda,ur5} is shipped,
    # byte for byte (the source tree links them; the wheel copies them).
    for d in ("xia2019-2link", "panda", "ur5"):
        for f in sorted((MODELS / d).iterdir()):
            shipped = nb.models.path(f"{d}/{f.name}")
            assert shipped.read_bytes() == f.read_bytes(), f
            assert ROOT not in shipped.resolve().parents or "site-packages" in str(shipped), shipped


def test_models_path_refuses_what_is_not_shipped():
    with pytest.raises(FileNotFoundError, match="paper-dcrbf.toml"):
        nb.models.path("xia2019-2link/nope.toml")
    with pytest.raises(ValueError, match="inside neurobarrier.models"):
        nb.models.path("../__init__.py")
    with pytest.raises(ValueError):
        nb.models.path("/etc/passwd")
    with pytest.raises(TypeError, match="name"):
        nb.models.path(3)


def test_simulate_a_shipped_scenario_by_name_outside_the_repository(tmp_path):
    r = cli("simulate", "xia2019-2link/paper-dcrbf.toml", "--duration", "0.5", "--json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["outcome"] == {"kind": "completed"}
    # the same run through the API: same metrics (times excepted)
    sc = nb.load_scenario(nb.models.path("xia2019-2link/paper-dcrbf.toml"))
    sc["duration"] = 0.5
    api = nb.simulate(sc)
    for key in ("rms_e", "max_abs_e", "max_abs_tau", "min_barrier_margin", "violations"):
        assert doc["metrics"][key] == api.metrics[key], key


def test_simulate_names_a_missing_scenario_and_lists_the_shipped_ones(tmp_path):
    r = cli("simulate", "nope.toml", cwd=tmp_path)
    assert r.returncode == 1
    assert "nope.toml" in r.stderr and "xia2019-2link/paper-dcrbf.toml" in r.stderr
    assert "Traceback" not in r.stderr


def test_simulate_reports_a_bad_key_with_its_name(tmp_path):
    bad = tmp_path / "bad.toml"
    text = nb.models.path("xia2019-2link/paper-dcrbf.toml").read_text()
    bad.write_text(text.replace("[controller]", "[controller]\nk9 = 1.0", 1))
    (tmp_path / "xia2019-2link.urdf").write_bytes(nb.models.path("xia2019-2link/xia2019-2link.urdf").read_bytes())
    r = cli("simulate", bad, cwd=tmp_path)
    assert r.returncode == 1
    assert "k9" in r.stderr and "Traceback" not in r.stderr


def test_dynamics_equals_the_model_api(tmp_path):
    urdf = nb.models.path("panda/panda.urdf")
    m = nb.Model.from_urdf(urdf)
    rng = np.random.default_rng(7)
    states = [{k: rng.uniform(-1, 1, m.nv).tolist() for k in ("q", "v", "a", "tau")} for _ in range(3)]
    (tmp_path / "states.json").write_text(json.dumps(states))
    r = cli("dynamics", urdf, "--states", "states.json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["joints"] == m.joint_names
    for st, out in zip(states, doc["states"]):
        q, v, a, tau = (np.array(st[k]) for k in ("q", "v", "a", "tau"))
        # JSON carries repr-exact floats: bit-for-bit equality
        assert np.array_equal(np.array(out["mass_matrix"]), m.crba(q))
        assert np.array_equal(np.array(out["nonlinear_effects"]), m.nonlinear_effects(q, v))
        assert np.array_equal(np.array(out["gravity"]), m.gravity(q))
        assert np.array_equal(np.array(out["rnea"]), m.rnea(q, v, a))
        assert np.array_equal(np.array(out["forward_dynamics"]), m.aba(q, v, tau))


def test_dynamics_bad_states_are_named(tmp_path):
    urdf = nb.models.path("xia2019-2link/xia2019-2link.urdf")
    (tmp_path / "s.json").write_text('[{"q": [0, 0], "v": [0, 0]}]')
    r = cli("dynamics", urdf, "--states", "s.json", cwd=tmp_path)
    assert r.returncode == 1 and "state 0" in r.stderr and "Traceback" not in r.stderr
    (tmp_path / "t.json").write_text('[{"q": [0, 0, 0], "v": [0, 0], "a": [0, 0], "tau": [0, 0]}]')
    r = cli("dynamics", urdf, "--states", "t.json", cwd=tmp_path)
    assert r.returncode == 1 and "q" in r.stderr and "Traceback" not in r.stderr
    r = cli("dynamics", urdf, "--states", "t.json", "--lock", "joint1=x", cwd=tmp_path)
    assert r.returncode == 1 and "--lock 'joint1=x'" in r.stderr
    # an object where the numbers go is named too, not a traceback
    (tmp_path / "u.json").write_text('[{"q": {"x": 1}, "v": [0, 0], "a": [0, 0], "tau": [0, 0]}]')
    r = cli("dynamics", urdf, "--states", "u.json", cwd=tmp_path)
    assert r.returncode == 1 and "state 0: q" in r.stderr and "Traceback" not in r.stderr


def test_compare_refuses_an_unknown_condition_listing_the_valid_ones(tmp_path):
    with pytest.raises(ValueError, match="near_barrier"):
        nb.compare(tmp_path / "c", conditions=["near-barier"])
    with pytest.raises(ValueError, match="2-link"):
        nb.compare(tmp_path / "c", robots=["ur5"])
    with pytest.raises(ValueError, match="duration_two_link"):
        nb.compare(tmp_path / "c", duration_two_link=1.0)
    with pytest.raises(ValueError, match="engine.*turbo"):
        nb.compare(tmp_path / "c", engine="turbo")
    assert not (tmp_path / "c").exists()


def _without_times(x):
    """`x` with every measured time (wall and step times, provenance) removed."""
    if isinstance(x, dict):
        return {k: _without_times(v) for k, v in x.items() if "time" not in k and k not in ("provenance", "wall_s")}
    if isinstance(x, list):
        return [_without_times(v) for v in x]
    return x


def test_reproduce_paper_from_any_directory_equals_the_repository_models(tmp_path, monkeypatch):
    # The shipped models are the default, so nothing is read from the working
    # directory; the results equal those of the repository's own files.
    monkeypatch.chdir(tmp_path)
    shipped = nb.reproduce_paper(tmp_path / "a", jobs=2)
    repo = nb.reproduce_paper(tmp_path / "b", models=MODELS / "xia2019-2link", jobs=2)
    assert _without_times(shipped["metrics"]) == _without_times(repo["metrics"])
    for run in ("dcrbf", "rbf", "no_nn", "log_blf", "dcrbf_smooth_tau2"):
        assert (tmp_path / "a" / run / "trace.csv").read_bytes() == (tmp_path / "b" / run / "trace.csv").read_bytes()


def test_python_m_neurobarrier_reproduce_paper(tmp_path):
    r = cli("reproduce-paper", "--out", "p", "--jobs", "2", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "| dcrbf" in r.stdout or "dcrbf" in r.stdout
    assert (tmp_path / "p" / "report.md").is_file() and (tmp_path / "p" / "metrics.json").is_file()
