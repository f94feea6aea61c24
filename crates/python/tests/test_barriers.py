"""Issue 28 from Python: the ``[barrier]`` keys in a scenario dict, a Python
callable as a joint's bounds, and its exception surfacing unchanged."""

import math

import pytest

import neurobarrier as nb
from neurobarrier import models as _shipped


def narrowing(duration=3.0):
    path = _shipped.ROOT / "xia2019-2link" / "asymmetric-narrowing.toml"
    d = nb.load_scenario(path)
    d["duration"] = duration
    d["output"]["metrics_window"] = [0.0, duration]
    return d


def test_barrier_keys_in_a_dict_run_every_form_inside_the_bounds():
    for form in ["iblf", "log", "tan", "ppc"]:
        d = narrowing()
        d["barrier"]["form"] = form
        r = nb.simulate(d)
        assert r.completed, (form, r.outcome)
        m = r.metrics
        assert m["violations"] == 0
        assert m["moving_barrier"]["form"] == form
        assert all(x > 0 for x in m["min_barrier_margin"])


def test_unknown_barrier_key_is_named():
    d = narrowing()
    d["barrier"]["shape"] = 1
    with pytest.raises(nb.ScenarioError, match="shape"):
        nb.simulate(d)


def test_a_callable_profile_bounds_the_joint():
    # joint1's band: ±(1.05 + 0.3 e^{-t}) about 0, with its derivatives
    calls = []

    def band(t):
        calls.append(t)
        w = 1.05 + 0.3 * math.exp(-t)
        dw = -0.3 * math.exp(-t)
        return (-w, -dw, dw, w, dw, -dw)

    r = nb.simulate(narrowing(), barrier_fn={"joint1": band})
    assert r.completed, r.outcome
    assert r.metrics["violations"] == 0
    # checked on the grid (3001 samples) then called once per step
    assert len(calls) >= 2 * 3001
    # the margin is against the callable's band: at most 1.35 − max|x_d| = 0.35
    assert 0 < r.metrics["min_barrier_margin"][0] < 0.36


def test_an_exception_in_the_callable_surfaces_as_itself():
    class Boom(RuntimeError):
        pass

    def band(t):
        if t > 1.0:
            raise Boom(f"no bound at {t}")
        return (-1.2, 0.0, 0.0, 1.2, 0.0, 0.0)

    with pytest.raises(Boom, match="no bound at"):
        nb.simulate(narrowing(), barrier_fn={"joint1": band})


def test_crossing_bounds_from_a_callable_are_a_typed_error_naming_joint_and_time():
    def band(t):
        return (-1.2, 0.0, 0.0, 1.2 - t, -1.0, 0.0)

    with pytest.raises(nb.ScenarioError, match=r"joint1.*t = "):
        nb.simulate(narrowing(), barrier_fn={"joint1": band})


def test_a_wrong_return_is_the_conversion_error_itself():
    with pytest.raises(ValueError, match="length 6"):
        nb.simulate(narrowing(), barrier_fn={"joint1": lambda t: (1.0, 2.0)})
    with pytest.raises(TypeError):
        nb.simulate(narrowing(), barrier_fn={"joint1": lambda t: "wide"})


def test_barrier_fn_needs_callables_and_a_barrier_section():
    with pytest.raises(TypeError, match="callable"):
        nb.simulate(narrowing(), barrier_fn={"joint1": 1.0})
    d = narrowing()
    del d["barrier"]
    with pytest.raises(nb.ScenarioError, match="barrier"):
        nb.simulate(d, barrier_fn={"joint1": lambda t: (-1.2, 0, 0, 1.2, 0, 0)})
