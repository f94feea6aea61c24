"""Property-based fuzzing of the Python boundary with Hypothesis (issue 29).

Hostile but cheap inputs — huge, tiny, NaN and infinite floats, wrong
lengths and shapes, junk types — against the dynamics calls, the networks
and controllers, `simulate` dicts, `sweep` arguments and `ExternalLoop`.
Each property asserts the classes of issue 29: a call either returns a
finite result or raises one of the package's typed exceptions (a
ValueError or TypeError subclass) — never a PanicException (conftest fails
any test a panic passes through), never a NaN without an exception — and a
refused call changes no state, checked against a twin object that never
saw it. Signals, aborts and hangs are the corpus's part
(test_hostile_corpus.py runs each case in its own process); here they
would kill the suite, which also fails.

The case counts (200 a property, 100 simulate dicts, 40 sweeps) keep the
suite to under a minute on a 2-core machine; the
seed is fixed (`derandomize=True`), so CI runs the same cases every time.
"""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import neurobarrier as nb
from conftest import PAPER, ROOT

URDF = ROOT / "models/xia2019-2link/xia2019-2link.urdf"
K1, K2, KA = [35.0, 6.0], [65.0, 15.0], [1.1, 2.1]

#: Exceptions a refused call may raise: the package's (ValueError
#: subclasses) and TypeError for a value of the wrong type.
REFUSED = (ValueError, TypeError, OverflowError)

FAST = settings(
    derandomize=True,
    max_examples=200,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)

floats = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e-308, 5e-324, 1e154, 1e200, 1e308, -1e308]),
)


def vectors(n_max=4):
    """A float vector of any length up to `n_max`, as a list or an array."""
    return st.lists(floats, min_size=0, max_size=n_max).flatmap(
        lambda v: st.sampled_from([v, np.array(v, dtype=np.float64), tuple(v)])
    )


junk = st.one_of(st.none(), st.text(max_size=5), st.integers(), st.booleans(), st.just(object()), st.just({}))


def finite_or_refused(f, *args):
    """Calls `f`; a result must be finite throughout, a refusal typed."""
    try:
        r = f(*args)
    except REFUSED:
        return None
    arr = np.asarray(r, dtype=np.float64)
    assert np.all(np.isfinite(arr)), f"{f.__name__} returned a non-finite result {r!r} without an exception"
    return r


@pytest.fixture(scope="module")
def model():
    return nb.Model.from_urdf(URDF)


@FAST
@given(q=vectors(), v=vectors(), a=st.one_of(vectors(), junk))
def test_dynamics_calls_return_finite_or_refuse(model, q, v, a):
    finite_or_refused(model.rnea, q, v, a)
    finite_or_refused(model.aba, q, v, a)
    finite_or_refused(model.nonlinear_effects, q, v)
    finite_or_refused(model.coriolis_matrix, q, v)
    finite_or_refused(model.kinetic_energy, q, v)
    finite_or_refused(model.crba, q)
    finite_or_refused(model.gravity, q)


@FAST
@given(
    dims=st.one_of(st.integers(min_value=-3, max_value=8), st.sampled_from([2**31, 2**62, 2**64])),
    n=st.integers(min_value=-1, max_value=3),
    z=vectors(8),
    normalise=st.booleans(),
)
def test_networks_build_and_evaluate_or_refuse(dims, n, z, normalise):
    try:
        net = nb.Dcrbf(n, dims=dims, normalise=normalise)
    except REFUSED:
        return
    finite_or_refused(net.regressor, z)


def _step(c, x):
    z = np.zeros(2)
    return c.compute(np.asarray(x[:2]), np.asarray(x[2:]), z, z, z)


@FAST
@given(
    states=st.lists(st.lists(floats, min_size=4, max_size=4), min_size=1, max_size=6),
    bad_out=st.sampled_from([np.zeros(3), np.zeros(2, dtype=np.float32), [0.0, 0.0], np.zeros((2, 1))]),
    dt=st.sampled_from([0.001, 0.0, -1.0, math.nan, math.inf]),
)
def test_a_refused_controller_call_changes_nothing(states, bad_out, dt):
    """One controller sees every call, its twin only the same calls without
    the refused `out=` ones: torques, outcomes and weights stay equal bit
    for bit. (A step refused for its inputs is given to both: a non-finite
    result or overflowed signal clears the held S(Z) and z by design, so
    that adaptation only decays.)"""
    c, twin = nb.IblfController.dcrbf(K1, K2, KA), nb.IblfController.dcrbf(K1, K2, KA)

    def outcome(ctl, x):
        try:
            return _step(ctl, x).tobytes()
        except REFUSED as e:
            return type(e).__name__

    for x in states:
        # a call with a bad out= is refused whole
        with pytest.raises(REFUSED):
            c.compute(np.asarray(x[:2]), np.asarray(x[2:]), np.zeros(2), np.zeros(2), np.zeros(2), out=bad_out)
        a, b = outcome(c, x), outcome(twin, x)
        assert a == b
        if isinstance(a, bytes):
            assert np.all(np.isfinite(np.frombuffer(a))), np.frombuffer(a)
        try:
            c.adapt(dt)
        except REFUSED:
            with pytest.raises(REFUSED):
                twin.adapt(dt)
            continue
        twin.adapt(dt)
        assert c.weights.tobytes() == twin.weights.tobytes()


@settings(derandomize=True, max_examples=100, deadline=None)
@given(
    section=st.sampled_from(["controller", "initial", "disturbance", "reference", "robot", "network"]),
    key=st.sampled_from(["k1", "k2", "k_a", "x1", "x2", "q", "theta", "urdf", "noise_sigma", "amplitude", "unknown"]),
    value=st.one_of(floats, junk, st.lists(st.one_of(floats, junk), max_size=3)),
)
def test_simulate_dicts_run_or_refuse(section, key, value):
    d = nb.load_scenario(PAPER)
    d["duration"] = 0.02
    d.setdefault(section, {})
    if isinstance(d[section], dict):
        d[section][key] = value
    try:
        r = nb.simulate(d)
    except REFUSED:
        return
    m = r["metrics"]
    # every null metric has its reason
    for name in ("rms_e", "max_abs_e", "min_barrier_margin", "max_abs_tau"):
        if any(x is None for x in m[name]):
            assert any(name in a for a in m["absent"]) or r["outcome"] != "completed", (name, m["absent"])


@settings(derandomize=True, max_examples=40, deadline=None)
@given(
    seeds=st.one_of(st.integers(min_value=-2, max_value=3), st.sampled_from([2**40, 2**70]), junk),
    jobs=st.one_of(st.none(), st.integers(min_value=-1, max_value=3), st.sampled_from([2000, 10**6])),
    duration=st.one_of(st.none(), st.sampled_from([0.02, 0.0, -1.0, math.nan, 1e300])),
)
def test_sweep_arguments_run_or_refuse(tmp_path_factory, seeds, jobs, duration):
    out = tmp_path_factory.mktemp("fuzz-sweep") / "s"
    try:
        r = nb.sweep(PAPER, seeds, duration=0.02 if duration is None else duration, out=out, jobs=jobs, max_runs=4)
    except REFUSED:
        return
    assert len(r["records"]) >= 1


@FAST
@given(
    calls=st.lists(
        st.tuples(vectors(3), vectors(3), st.sampled_from(["good", "short", "f32", "list"])),
        min_size=1,
        max_size=5,
    )
)
def test_a_refused_external_loop_call_changes_nothing(calls):
    """As for the controller: a loop that saw the refused calls and a twin
    that saw only the accepted ones give the same torques bit for bit."""
    lp, twin = nb.ExternalLoop(str(PAPER), analysis=False), nb.ExternalLoop(str(PAPER), analysis=False)
    outs = {"good": np.zeros(2), "short": np.zeros(1), "f32": np.zeros(2, dtype=np.float32), "list": [0.0, 0.0]}
    for x1, x2, kind in calls:
        out = outs[kind]
        try:
            going = lp.control(x1, x2, out=out)
        except REFUSED:
            continue
        t = np.zeros(2)
        assert twin.control(x1, x2, out=t) == going
        if going:
            assert out.tobytes() == t.tobytes()
        else:
            break
    try:
        a = lp.finish()
    except REFUSED:
        with pytest.raises(REFUSED):
            twin.finish()
        return
    b = twin.finish()
    assert a["metrics"]["samples"] == b["metrics"]["samples"]
    assert a["outcome"] == b["outcome"]
