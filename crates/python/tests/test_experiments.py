"""reproduce_paper, sweep and scaling from Python: the experiments crate's
functions, checked against independent paths (a single `simulate` of the same
scenario, the closed-form network sizes) and for their files and errors."""

import json

import pytest

import neurobarrier as nb
from conftest import MODELS, PAPER


def paper_with(seed=None, noise=None, duration=None):
    s = nb.load_scenario(PAPER)
    if seed is not None:
        s["seed"] = seed
    if noise is not None:
        s["disturbance"]["noise_sigma"] = noise
    if duration is not None:
        s["duration"] = duration
    return s


def test_reproduce_paper_writes_the_report_and_matches_a_single_simulate(tmp_path):
    out = tmp_path / "paper"
    r = nb.reproduce_paper(out, models=MODELS / "xia2019-2link", jobs=2)
    for f in ["metrics.json", "provenance.json", "report.md", "fig4a.png", "fig5f.svg", "fig6.png"]:
        assert (out / f).is_file(), f
    assert json.loads((out / "metrics.json").read_text()) == r["metrics"]
    runs = r["metrics"]["runs"]
    assert list(runs) == ["dcrbf", "rbf", "no_nn", "log_blf", "dcrbf_smooth_tau2"]
    assert runs["dcrbf"]["nodes"] == 32 and runs["rbf"]["nodes"] == 256
    # the dcrbf run is the unedited paper file: one simulate of it gives the same numbers
    single = nb.simulate(PAPER).metrics
    assert runs["dcrbf"]["rms_e_5_30"] == single["rms_e_window"]
    assert runs["dcrbf"]["violations"] == single["violations"] == 0
    assert "dcrbf" in r["table"]


def test_sweep_records_equal_single_runs_of_the_same_values(tmp_path):
    out = tmp_path / "sweep"
    r = nb.sweep(PAPER, seeds=2, first_seed=7, vary=["disturbance.noise_sigma=0,0.5"], duration=6.0, out=out)
    for f in ["runs.csv", "summary.json", "summary.md"]:
        assert (out / f).is_file(), f
    recs = r["records"]
    assert [(x["combo"], x["seed"]) for x in recs] == [(0, 7), (0, 8), (1, 7), (1, 8)]
    assert all(x["status"] == "completed" for x in recs)
    for x in recs:
        noise = [0.0, 0.5][x["combo"]]
        single = nb.simulate(paper_with(seed=x["seed"], noise=noise, duration=6.0), base_dir=PAPER.parent)
        # the sweep runs on the batched engine, whose lane plant sums in
        # another order than the single run's ABA: equal within 1e-12
        for u, v in zip(x["metrics"]["rms_e_window"], single.metrics["rms_e_window"]):
            assert abs(u - v) <= 1e-12 * (1 + abs(v)), (u, v)
        assert x["metrics"]["violations"] == single.metrics["violations"]
    assert [s["runs"] for s in r["summaries"]] == [2, 2]


def test_sweep_engines_give_the_same_records_and_a_bad_engine_is_named(tmp_path):
    # 5 runs: one full group of four lanes and one lane alone
    # a window over the whole 3 s run, so that its statistics exist
    kw = dict(
        seeds=5, first_seed=3, duration=3.0,
        vary=["disturbance.noise_sigma=0.3", "output.metrics_window=[0.0, 3.0]"],
    )
    b = nb.sweep(PAPER, out=tmp_path / "b", engine="batched", **kw)["records"]
    s = nb.sweep(PAPER, out=tmp_path / "s", engine="single", **kw)["records"]
    assert [(x["combo"], x["seed"]) for x in b] == [(x["combo"], x["seed"]) for x in s]
    for x, y in zip(b, s):
        assert x["status"] == y["status"] == "completed"
        for key in ("rms_e_window", "max_abs_e_window", "min_barrier_margin"):
            assert len(x["metrics"][key]) == len(y["metrics"][key]) == 2, key
            for u, v in zip(x["metrics"][key], y["metrics"][key]):
                assert abs(u - v) <= 1e-12 * (1 + abs(v)), (key, u, v)
        assert x["metrics"]["violations"] == y["metrics"]["violations"]
    with pytest.raises(ValueError, match="engine: expected 'batched' or 'single', not 'simd'"):
        nb.sweep(PAPER, seeds=1, out=tmp_path / "x", engine="simd")


def test_sweep_refuses_too_many_runs_before_running(tmp_path):
    with pytest.raises(nb.NeurobarrierError, match="runs"):
        nb.sweep(PAPER, seeds=10, vary=["disturbance.noise_sigma=0,0.1,0.2"], max_runs=29, out=tmp_path / "s")
    assert not (tmp_path / "s").exists()


def test_sweep_bad_vary_key_names_it(tmp_path):
    with pytest.raises(nb.NeurobarrierError, match="no_such_key"):
        nb.sweep(PAPER, seeds=1, vary=["no_such_key=1,2"], out=tmp_path / "s")


def test_scaling_sizes_follow_the_closed_forms(tmp_path):
    r = nb.scaling(
        out=tmp_path / "scaling",
        max_dof=2,
        repetitions=3,
        repetition_ms=1.0,
        rtf_seconds=0.05,
        urdf=MODELS / "panda" / "panda.urdf",
    )
    assert (tmp_path / "scaling" / "scaling.json").is_file()
    by = {(e["dof"], e["network"]): e for e in r["entries"]}
    m, d = 2, 4
    for n in (1, 2):
        # DCRBF: n·m^d nodes; conventional: (m^d)^n nodes; weights = nodes · n
        assert by[(n, "dcrbf")]["nodes"] == n * m**d
        assert by[(n, "rbf")]["nodes"] == (m**d) ** n
        assert by[(n, "dcrbf")]["weights"] == n * m**d * n
        assert by[(n, "dcrbf")]["step_ns"] > 0
    assert "DCRBF" in r["markdown"] or "dcrbf" in r["markdown"]
