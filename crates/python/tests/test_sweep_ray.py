"""The sweep engine on Ray (issue 12): equivalence with the local backend and
with `cargo xtask sweep`, a worker killed mid-sweep, resume after an
interruption, the run-count guard, the journal of another plan, and the
`python -m neurobarrier sweep` command line.

One local Ray (num_cpus=2) serves the module; runs are 0.5 s of the paper's
2-link arm with the metrics window moved onto them, so the whole module costs
a few seconds of simulation plus Ray's start-up.
"""

import csv
import json
import pathlib

import pytest

import neurobarrier as nb
from neurobarrier import _sweep as nbsweep
from neurobarrier.__main__ import main as cli_main
from conftest import PAPER

ray = pytest.importorskip("ray", reason="the Ray backend needs ray (cargo xtask test installs it)")

DURATION = 0.5
# Two varied keys (4 noise levels x 2 gain pairs) and the window over the run.
VARY = [
    "disturbance.noise_sigma=0,0.2,0.5,1",
    "controller.k1=[35,6],[30,8]",
    "output.metrics_window=[0.0, 0.5]",
]
SEEDS = 8  # 4 x 2 x 8 = 64 runs


@pytest.fixture(scope="module")
def local_ray():
    """One local Ray of 2 CPUs for the module (the sweeps attach to it)."""
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, configure_logging=False)
    yield
    ray.shutdown()


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The 64-run sweep on the local backend: the reference of every comparison."""
    out = tmp_path_factory.mktemp("ref") / "sweep"
    return nb.sweep(PAPER, SEEDS, VARY, first_seed=3, duration=DURATION, out=out, backend="local")


def results(records):
    """Every field of every record except the timing (real_time_factor)."""
    out = []
    for r in records:
        m = dict(r["metrics"]) if r["metrics"] is not None else None
        if m is not None:
            m.pop("real_time_factor")
        out.append((r["combo"], r["seed"], r["status"], r["message"], m))
    return out


def csv_without_timing(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    k = rows[0].index("real_time_factor")
    return [row[:k] + row[k + 1 :] for row in rows]


def test_reference_is_canonical_and_every_run_has_window_metrics(reference):
    recs = reference["records"]
    assert len(recs) == 64
    assert [(r["combo"], r["seed"]) for r in recs] == [(c, s) for c in range(8) for s in range(3, 11)]
    assert all(r["status"] == "completed" for r in recs)
    assert all(x is not None and x > 0 for r in recs for x in r["metrics"]["rms_e_window"])
    # noise enters: two seeds of a noisy combination (2: sigma = 0.2) differ, of the noiseless (0) not
    assert recs[16]["metrics"]["rms_e_window"] != recs[17]["metrics"]["rms_e_window"]
    assert recs[0]["metrics"]["rms_e_window"] == recs[1]["metrics"]["rms_e_window"]


def test_ray_equals_local_bit_for_bit_and_writes_the_same_files(local_ray, reference, tmp_path):
    out = tmp_path / "ray"
    seen = []
    r = nb.sweep(
        PAPER, SEEDS, VARY, first_seed=3, duration=DURATION, out=out, backend="ray", batch_size=5,
        progress=lambda d, t: seen.append((d, t)),
    )
    assert results(r["records"]) == results(reference["records"])
    assert r["summaries"] == reference["summaries"]
    assert seen[-1] == (64, 64) and all(t == 64 for _, t in seen)
    ref_out = pathlib.Path(reference["out"])
    files = {"summary.md", "summary.json", "runs.csv", "sweep.png", "sweep.svg", "journal.jsonl"}
    assert files <= {p.name for p in out.iterdir()}
    assert csv_without_timing(out / "runs.csv") == csv_without_timing(ref_out / "runs.csv")
    js, jl = (json.loads((d / "summary.json").read_text()) for d in (out, ref_out))
    assert (js["backend"], jl["backend"]) == ("ray", "local")
    assert js["combinations"] == jl["combinations"] and js["plan_hash"] == jl["plan_hash"]
    # the journal holds every run once, after its header
    lines = (out / "journal.jsonl").read_text().splitlines()
    assert json.loads(lines[0])["plan_hash"] == js["plan_hash"] and len(lines) == 65


def test_local_and_ray_equal_cargo_xtask_sweep(cargo_xtask, reference, tmp_path):
    out = tmp_path / "xtask"
    args = ["sweep", PAPER, "--seeds", SEEDS, "--first-seed", 3, "--duration", DURATION, "--out", out]
    for v in VARY:
        args += ["--vary", v]
    p = cargo_xtask(*args)
    assert p.returncode == 0, p.stderr
    runs = json.loads((out / "summary.json").read_text())["runs"]
    assert results(runs) == results(reference["records"])
    assert csv_without_timing(out / "runs.csv") == csv_without_timing(pathlib.Path(reference["out"]) / "runs.csv")


def test_a_worker_killed_mid_batch_is_retried_with_the_same_results(local_ray, reference, tmp_path, monkeypatch):
    marks = tmp_path / "marks"
    marks.mkdir()
    # batch 2 of 8 runs each: its worker process exits after its first run
    monkeypatch.setenv(nbsweep.KILL_ENV, f"{marks}:2")
    r = nb.sweep(PAPER, SEEDS, VARY, first_seed=3, duration=DURATION, out=tmp_path / "s", backend="ray", batch_size=8, max_retries=2)
    assert (marks / "killed-batch-2").is_file(), "the worker was not killed"
    assert results(r["records"]) == results(reference["records"])


def test_without_retries_the_killed_batch_fails_the_sweep_and_resume_finishes_it(local_ray, reference, tmp_path, monkeypatch):
    marks = tmp_path / "marks"
    marks.mkdir()
    monkeypatch.setenv(nbsweep.KILL_ENV, f"{marks}:0")
    out = tmp_path / "s"
    kw = dict(first_seed=3, duration=DURATION, out=out, backend="ray", batch_size=8)
    with pytest.raises(nb.NeurobarrierError, match="resume"):
        nb.sweep(PAPER, SEEDS, VARY, max_retries=0, **kw)
    assert not (out / "summary.json").exists()
    monkeypatch.delenv(nbsweep.KILL_ENV)
    r = nb.sweep(PAPER, SEEDS, VARY, resume=True, **kw)
    assert results(r["records"]) == results(reference["records"])


def test_an_interrupted_sweep_resumes_to_the_uninterrupted_result(local_ray, reference, tmp_path):
    out = tmp_path / "s"

    def stop(done, total):
        if done >= 16:
            raise KeyboardInterrupt

    kw = dict(first_seed=3, duration=DURATION, out=out)
    with pytest.raises(KeyboardInterrupt):
        nb.sweep(PAPER, SEEDS, VARY, backend="ray", batch_size=4, progress=stop, **kw)
    lines = (out / "journal.jsonl").read_text().splitlines()
    done = len(lines) - 1
    assert 16 <= done < 64, done
    assert not (out / "summary.json").exists()
    # resumed on the other backend: the plan, not the backend, names the runs
    seen = []
    r = nb.sweep(PAPER, SEEDS, VARY, backend="local", resume=True, jobs=1, progress=lambda d, t: seen.append(d), **kw)
    assert results(r["records"]) == results(reference["records"])
    assert r["summaries"] == reference["summaries"]
    assert seen[0] >= done and seen[-1] == 64
    assert len((out / "journal.jsonl").read_text().splitlines()) == 65
    # resuming a finished sweep runs nothing and writes the same results
    again = nb.sweep(PAPER, SEEDS, VARY, backend="ray", resume=True, **kw)
    assert results(again["records"]) == results(reference["records"])


def test_a_torn_last_journal_line_is_dropped_on_resume(reference, tmp_path):
    out = tmp_path / "s"
    kw = dict(first_seed=3, duration=DURATION, out=out)
    nb.sweep(PAPER, 2, ["disturbance.noise_sigma=0,0.5", "output.metrics_window=[0.0, 0.5]"], **kw)
    j = out / "journal.jsonl"
    lines = j.read_text().splitlines(keepends=True)
    j.write_text("".join(lines[:3]) + lines[3][:20])  # header, 2 runs, a torn third
    r = nb.sweep(PAPER, 2, ["disturbance.noise_sigma=0,0.5", "output.metrics_window=[0.0, 0.5]"], resume=True, **kw)
    assert [(x["combo"], x["seed"]) for x in r["records"]] == [(0, 3), (0, 4), (1, 3), (1, 4)]
    assert len(j.read_text().splitlines()) == 5


def test_a_journal_of_another_sweep_is_refused(tmp_path):
    out = tmp_path / "s"
    nb.sweep(PAPER, 2, ["disturbance.noise_sigma=0,0.5"], duration=0.2, out=out)
    for backend in ("local", "ray"):
        with pytest.raises(nb.NeurobarrierError, match="different sweep"):
            nb.sweep(PAPER, 3, ["disturbance.noise_sigma=0,0.5"], duration=0.2, out=out, resume=True, backend=backend)


def test_the_run_count_guard_refuses_before_anything_starts(tmp_path):
    values = ",".join(str(i) for i in range(1000))
    out = tmp_path / "big"
    for backend in ("local", "ray"):
        with pytest.raises(nb.NeurobarrierError, match=r"1000000000 runs exceeds the limit of 100000 runs \(raise it with --max-runs\)"):
            nb.sweep(PAPER, 10**6, [f"disturbance.noise_sigma={values}"], out=out, backend=backend)
    assert not out.exists()
    with pytest.raises(nb.NeurobarrierError, match="30 runs exceeds the limit of 29"):
        nb.sweep(PAPER, 10, {"disturbance.noise_sigma": [0, 0.1, 0.2]}, max_runs=29, out=out, backend="ray")


def test_vary_as_a_mapping_equals_the_strings():
    assert nbsweep.vary_specs({"disturbance.noise_sigma": [0, 0.25], "controller.k1": [[35, 6.5]], "robot.urdf": ["a b.urdf"], "x": "1,2"}) == [
        "disturbance.noise_sigma=0,0.25",
        "controller.k1=[35, 6.5]",
        'robot.urdf="a b.urdf"',
        "x=1,2",
    ]


def test_python_m_neurobarrier_sweep_on_ray(local_ray, tmp_path, capsys):
    out = tmp_path / "cli"
    argv = ["sweep", str(PAPER), "--seeds", "2", "--vary", "disturbance.noise_sigma=0,0.5", "--duration", "0.2", "--out", str(out), "--backend", "ray"]
    assert cli_main(argv) == 0
    o = capsys.readouterr()
    assert o.out.startswith("# Sweep:") and "ray (2 CPUs)" in o.out
    assert "4 runs" in o.err
    assert cli_main(argv[:4] + ["--vary", "disturbance.noise_sigma=0,0.5", "--max-runs", "3", "--out", str(tmp_path / "x")]) == 1
    assert "exceeds the limit of 3 runs" in capsys.readouterr().err
