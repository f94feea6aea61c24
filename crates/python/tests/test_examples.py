"""examples/python/*.py run to completion (short durations), and the README's
Python session runs as written."""

import json
import os
import pathlib
import re
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLES = sorted((ROOT / "examples" / "python").glob("*.py"))


def run(args, cwd, env_extra=None):
    env = dict(os.environ, **(env_extra or {}))
    return subprocess.run([sys.executable, *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=600)


def test_examples_exist():
    names = {p.name for p in EXAMPLES}
    assert {"paper_run.py", "panda_iblf_dcrbf.py", "plant_loop.py", "sweep_ray.py"} <= names


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_example_runs_to_completion(path, tmp_path):
    # the sweep: 3 payloads x 3 noise levels x 1 seed of 1 s on a local Ray
    env = {"NEUROBARRIER_EXAMPLE_DURATION": "1.0", "NEUROBARRIER_EXAMPLE_SEEDS": "1"}
    if path.name == "sweep_ray.py":
        pytest.importorskip("ray", reason="sweep_ray.py needs ray (cargo xtask test installs it)")
    if path.name == "gym_baselines.py":
        pytest.importorskip("gymnasium", reason="gym_baselines.py needs gymnasium (cargo xtask test installs it)")
    # run a copy, from a folder outside the repository: an example needs only
    # the installed package (its models are neurobarrier.models)
    copy = tmp_path / path.name
    copy.write_bytes(path.read_bytes())
    r = run([str(copy)], cwd=tmp_path, env_extra=env)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.strip()
    if path.name == "sweep_ray.py":
        assert "9 runs on Ray" in r.stdout and "9 completed" in r.stdout, r.stdout
        out = tmp_path / "out" / "sweep-ray-panda"
        for f in ["summary.md", "runs.csv", "sweep.png", "sweep.svg", "journal.jsonl"]:
            assert (out / f).stat().st_size > 0, f
    elif path.name == "laws_under_limits.py":
        # 13 laws on the 2-link and 12 on each Panda case (no RBF there), limits off and on
        assert "outcome: 74 runs" in r.stdout, r.stdout
        table = (tmp_path / "laws_under_limits.md").read_text().splitlines()
        assert len(table) == 2 + 74
    elif path.name == "gym_baselines.py":
        # 4 controllers x 2 tasks on the 2-link arm, 2 x 2 on the Panda
        assert "gym baselines: 12 rows" in r.stdout, r.stdout
        rows = json.loads((tmp_path / "gym-baselines.json").read_text())["rows"]
        assert len(rows) == 12
        for row in rows:
            assert 0 <= row["failure_rate"] <= 1 and row["cvar20_rmse"] >= row["average_rmse"] > 0, row
    elif path.name != "plant_loop.py":
        assert "outcome: completed" in r.stdout, r.stdout
    if path.name == "paper_run.py":
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            assert "skipping the plot" in r.stdout
        else:
            assert (tmp_path / "paper_run.png").stat().st_size > 0


def readme_session():
    text = (ROOT / "README.md").read_text()
    section = text.split("\n## Python", 1)[1]
    blocks = re.findall(r"```python\n(.*?)```", section, flags=re.S)
    assert blocks, "the README's Python section has no ```python block"
    return blocks[0]


def test_readme_session_runs_as_written(tmp_path):
    # from a folder outside the repository, as a user who installed the wheel
    code = readme_session()
    lines = [ln for ln in code.splitlines() if ln.strip()]
    assert len(lines) <= 10, f"the README session has {len(lines)} lines"
    r = run(["-c", code], cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "completed" in r.stdout


def test_readme_gym_example_runs_as_written(tmp_path):
    pytest.importorskip("gymnasium", reason="the Gymnasium example needs gymnasium (cargo xtask test installs it)")
    text = (ROOT / "README.md").read_text().split("\n## Python", 1)[1]
    blocks = [b for b in re.findall(r"```python\n(.*?)```", text, flags=re.S) if "neurobarrier.gym" in b]
    assert len(blocks) == 1, "the README's Python section has one Gymnasium example"
    code = blocks[0]
    lines = [ln for ln in code.splitlines() if ln.strip()]
    assert len(lines) <= 10, f"the README's Gymnasium example has {len(lines)} lines"
    r = run(["-c", code], cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "(64, 10)" in r.stdout, r.stdout
