"""Bad input raises exceptions that name the culprit; no Rust panic ever
reaches Python (pyo3 would raise pyo3_runtime.PanicException, a
BaseException, which the fuzz below would not catch as Exception)."""

import itertools
import math

import numpy as np
import pytest

import neurobarrier as nb
from conftest import ROOT

URDF = ROOT / "models/xia2019-2link/xia2019-2link.urdf"
K1, K2, KA = [35.0, 6.0], [65.0, 15.0], [1.1, 2.1]


@pytest.fixture
def model():
    return nb.Model.from_urdf(URDF)


def test_exception_hierarchy():
    assert issubclass(nb.NeurobarrierError, ValueError)
    for e in (nb.ModelError, nb.ConfigError, nb.ScenarioError, nb.SimulationError, nb.StepError):
        assert issubclass(e, nb.NeurobarrierError)
    for e in (nb.BarrierReached, nb.ReferenceOutsideBarrier, nb.NonFiniteError):
        assert issubclass(e, nb.StepError)


def test_wrong_shape_names_argument_and_shape(model):
    with pytest.raises(ValueError, match=r"v: expected a float64 array of shape \(2,\), got shape \(3,\)"):
        model.rnea(np.zeros(2), np.zeros(3), np.zeros(2))
    with pytest.raises(ValueError, match=r"q: .*shape \(2,\).*shape \(2, 1\)"):
        model.crba(np.zeros((2, 1)))
    with pytest.raises(ValueError, match=r"a: .*sequence of length 1"):
        model.rnea([0.0, 0.0], [0.0, 0.0], [0.0])


def test_wrong_dtype_names_argument(model):
    with pytest.raises(ValueError, match=r"q: expected a float64 array of shape \(2,\), got dtype int64"):
        model.gravity(np.zeros(2, dtype=np.int64))
    with pytest.raises(ValueError, match=r"tau: .*float32"):
        model.aba(np.zeros(2), np.zeros(2), np.zeros(2, dtype=np.float32))
    with pytest.raises(ValueError, match=r"q: .*str"):
        model.gravity("ab")


def test_non_finite_names_argument_and_index(model):
    with pytest.raises(ValueError, match=r"v\[1\] is not finite \(NaN\)"):
        model.nonlinear_effects(np.zeros(2), np.array([0.0, np.nan]))
    with pytest.raises(ValueError, match=r"q\[0\] is not finite \(inf\)"):
        model.potential_energy([math.inf, 0.0])


def test_non_contiguous_arrays_are_read_correctly(model):
    q = np.array([0.3, 9.0, -0.4, 9.0])[::2]
    np.testing.assert_array_equal(model.gravity(q), model.gravity(np.ascontiguousarray(q)))


def test_unknown_frame(model):
    with pytest.raises(ValueError, match='no link named "hand"'):
        model.frame_jacobian(np.zeros(2), "hand")


def test_missing_urdf_is_a_model_error():
    with pytest.raises(nb.ModelError, match="cannot read URDF file /no/such/robot.urdf"):
        nb.Model.from_urdf("/no/such/robot.urdf")


def test_urdf_errors_carry_the_rust_message():
    with pytest.raises(nb.ModelError, match="<string>: malformed XML"):
        nb.Model.from_urdf_string("<robot")
    with pytest.raises(nb.ModelError, match="cannot lock joint `nope`: no such joint"):
        nb.Model.from_urdf(URDF, lock={"nope": 0.0})
    with pytest.raises(ValueError, match=r'lock\["joint1"\]'):
        nb.Model.from_urdf(URDF, lock={"joint1": "x"})


def test_controller_config_errors():
    with pytest.raises(nb.ConfigError, match="k2 of joint 1 must be > 1"):
        nb.IblfController(K1, [65.0, 0.5], KA)
    with pytest.raises(nb.ConfigError, match="theta"):
        nb.IblfController.dcrbf(K1, K2, KA, theta=2.0)
    with pytest.raises(nb.ConfigError, match="expected length"):
        nb.IblfController(K1, K2, KA, nb.Dcrbf(3))
    with pytest.raises(ValueError, match="tau2"):
        nb.IblfController(K1, K2, KA, tau2="fast")
    with pytest.raises(ValueError, match="network"):
        nb.IblfController(K1, K2, KA, network=3)
    with pytest.raises(nb.ConfigError, match="n_joints = 0"):
        nb.Dcrbf(0)


def test_controller_step_input_errors():
    c = nb.IblfController.dcrbf(K1, K2, KA)
    z2 = np.zeros(2)
    with pytest.raises(ValueError, match=r"xd_dot: .*\(2,\)"):
        c.compute(z2, z2, z2, np.zeros(3), z2)
    with pytest.raises(ValueError, match=r"x2\[0\] is not finite"):
        c.compute(z2, [np.nan, 0.0], z2, z2, z2)
    with pytest.raises(ValueError, match="dt"):
        c.adapt(-1e-3)
    with pytest.raises(ValueError, match="dt"):
        c.adapt(float("nan"))
    with pytest.raises(ValueError, match=r"weights: .*\(32, 2\)"):
        c.weights = np.zeros((2, 32))
    with pytest.raises(ValueError, match=r"out: .*\(2,\)"):
        c.compute(z2, z2, z2, z2, z2, out=np.zeros(3))
    ro = np.zeros(2)
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="out: the array is not writeable"):
        c.compute(z2, z2, z2, z2, z2, out=ro)


BAD = [
    None,
    3,
    "x",
    [],
    [1.0],
    [1.0, 2.0, 3.0],
    [float("nan"), 0.0],
    [1e308 * 10, 0.0],
    np.zeros(0),
    np.zeros((2, 2)),
    np.zeros(2, dtype=np.complex128),
    np.zeros(2, dtype=bool),
    np.array(["a", "b"]),
    np.full(2, 1e300),
    np.array([2e0, -2e0]),
    object(),
]


def call_all(obj, calls):
    for name, args in calls:
        try:
            getattr(obj, name)(*args)
        except Exception:
            pass  # any Exception is fine: a PanicException (BaseException) would propagate


def test_fuzz_never_panics(model):
    ok = np.zeros(2)
    calls = []
    for bad in BAD:
        for pos in range(3):
            args = [ok, ok, ok]
            args[pos] = bad
            calls += [("rnea", args), ("aba", args), ("forward_dynamics", args)]
        calls += [
            ("crba", [bad]),
            ("gravity", [bad]),
            ("nonlinear_effects", [bad, ok]),
            ("coriolis_matrix", [ok, bad]),
            ("kinetic_energy", [bad, ok]),
            ("potential_energy", [bad]),
            ("frame_jacobian", [bad, "tool"]),
            ("frame_placement", [ok, bad]),
        ]
    call_all(model, calls)
    ctls = [
        nb.IblfController.dcrbf(K1, K2, KA),
        nb.IblfController(K1, K2, KA, nb.ConventionalRbf(2)),
        nb.LogBlfController(K1, K2, [0.1, 0.1], nb.Dcrbf(2)),
        nb.BacksteppingController(K1, K2),
    ]
    for c in ctls:
        for bad, pos in itertools.product(BAD, range(5)):
            args = [ok] * 5
            args[pos] = bad
            call_all(c, [("compute", args), ("adapt", [bad]), ("adapt", [1e-3])])
            try:
                c.weights = bad
            except Exception:
                pass
        # Huge but finite states: the step either returns finite torques or a typed error.
        try:
            tau = c.compute([0.0, 0.0], [1e300, -1e300], [0.0, 0.0], [1e300, 0.0], [0.0, 1e300])
            assert np.all(np.isfinite(tau))
        except nb.StepError:
            pass
    for net in (nb.Dcrbf(2), nb.ConventionalRbf(2)):
        for bad in BAD:
            call_all(net, [("regressor", [bad]), ("output", [bad, np.zeros(8)]), ("output", [np.zeros((net.num_nodes, 2)), bad])])
    for args in ([0], [1, []], [1, [np.nan]], [1, [1.0], -1.0], [1, [1.0], 1.0, 0], [17], [1, [1.0], 1.0, 40]):
        for cls in (nb.Dcrbf, nb.ConventionalRbf):
            try:
                cls(*args)
            except Exception:
                pass
    for gains in ([], [np.nan], [1.0, 2.0, 3.0], "k", [[1.0]]):
        for ctor in (
            lambda g: nb.IblfController(g, K2, KA),
            lambda g: nb.IblfController.dcrbf(K1, K2, g),
            lambda g: nb.LogBlfController(K1, K2, g),
            lambda g: nb.BacksteppingController(g, g),
        ):
            try:
                ctor(gains)
            except Exception:
                pass


BAD_URDF = ROOT / "tests" / "bad-inputs" / "urdf"


@pytest.mark.parametrize(
    "name, words",
    [
        ("TriangleInequality--moments-0.01-0.01-0.03.urdf", "triangle"),
        ("InertiaNotPositiveSemidefinite--negative-moment.urdf", "positive"),
    ],
)
def test_a_suspect_inertia_loads_with_a_model_warning_and_strict_refuses_it(name, words):
    # Pinocchio loads these files; so do we, saying what is suspect, once per finding.
    path = BAD_URDF / name
    with pytest.warns(nb.ModelWarning) as record:
        m = nb.Model.from_urdf(path)
    assert m.nv >= 1
    texts = [str(w.message) for w in record if issubclass(w.category, nb.ModelWarning)]
    assert any(words in t.lower() for t in texts), texts
    assert issubclass(nb.ModelWarning, UserWarning)
    with pytest.raises(nb.ModelError):
        nb.Model.from_urdf(path, strict_inertia=True)
    # The same from a string.
    with pytest.warns(nb.ModelWarning):
        nb.Model.from_urdf_string(path.read_text())


def test_a_clean_urdf_issues_no_model_warning(recwarn):
    nb.Model.from_urdf(URDF)
    assert not [w for w in recwarn if issubclass(w.category, nb.ModelWarning)]
