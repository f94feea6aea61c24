"""Hostile calls into the neurobarrier Python package, one per case (issue 29).

Each case is a function decorated with ``@case(failure_class, expected, match)``:

* ``failure_class``: the class of failure the call once caused (``segfault``,
  ``panic``, ``abort``, ``hang``, ``nan``, ``state``, ``null``, ``message``);
* ``expected``: the exception class name the call must raise now, or ``None``
  when it must return normally (what it returns is checked by the case);
* ``match``: a regular expression the message must match (``re.search``).

``crates/python/tests/test_hostile_corpus.py`` runs every case in its own
interpreter with a time limit and an address-space cap, so a segfault, an
abort, a hang or an allocation failure shows as what it is, and checks the
exception class, the message, that no Rust panic text reached stderr and
that the interpreter exited normally. Run one case by hand with
``python cases.py NAME``. Add a case by adding a function here.
"""

from __future__ import annotations

import json
import os
import pathlib
import sys
import tempfile

ROOT = pathlib.Path(os.environ.get("NEUROBARRIER_ROOT", pathlib.Path(__file__).resolve().parents[3]))
PAPER = ROOT / "models" / "xia2019-2link" / "paper-dcrbf.toml"
URDF = ROOT / "models" / "xia2019-2link" / "xia2019-2link.urdf"
K1, K2, KA = [35.0, 6.0], [65.0, 15.0], [1.1, 2.1]

CASES: dict = {}


def case(failure_class: str, expected, match: str):
    def register(fn):
        CASES[fn.__name__] = (failure_class, expected, match, fn)
        return fn

    return register


def scenario(duration=0.05):
    import neurobarrier as nb

    d = nb.load_scenario(PAPER)
    d["duration"] = duration
    return d


class LyingSequence:
    """A sequence whose ``__len__`` claims ``claimed`` entries and whose iteration yields ``items``."""

    def __init__(self, items, claimed):
        self.items, self.claimed = list(items), claimed

    def __len__(self):
        return self.claimed

    def __iter__(self):
        return iter(self.items)

    def __getitem__(self, i):
        return self.items[i]


# --- segfault: unbounded recursion in the dict → TOML conversion -------------


@case("segfault", "ScenarioError", r"contains itself")
def dict_that_contains_itself():
    import neurobarrier as nb

    d = scenario()
    d["disturbance"]["again"] = d
    nb.simulate(d)


@case("segfault", "ScenarioError", r"controller\.k1\[1\]: the list contains itself")
def list_that_contains_itself():
    import neurobarrier as nb

    d = scenario()
    k1 = [35.0]
    k1.append(k1)
    d["controller"]["k1"] = k1
    nb.simulate(d)


@case("segfault", "ScenarioError", r"nested deeper than 32 levels")
def dict_nested_100000_deep():
    import neurobarrier as nb

    d = scenario()
    deep = cur = {}
    for _ in range(100_000):
        cur["a"] = {}
        cur = cur["a"]
    d["disturbance"]["deep"] = deep
    nb.simulate(d)


@case("segfault", "TypeError", r"duration: unsupported value of type SelfList \(returned by tolist\(\)\)")
def tolist_returns_itself():
    import neurobarrier as nb

    class SelfList:
        def tolist(self):
            return self

    d = scenario()
    d["duration"] = SelfList()
    nb.simulate(d)


# --- panic: a Rust assertion or capacity overflow reaching Python ------------


@case("panic", "ConfigError", r"dims = 4\.6\d*e18: expected 1 to 1024 inputs")
def network_dims_2_pow_62():
    import neurobarrier as nb

    nb.Dcrbf(2, dims=2**62)


@case("panic", None, "")
def sequence_whose_len_lies():
    import neurobarrier as nb

    m = nb.Model.from_urdf(URDF)
    g = m.gravity(LyingSequence([0.1, 0.2], 2**62))
    assert list(g) == list(m.gravity([0.1, 0.2])), g


@case("panic", None, "")
def float_that_mutates_the_lock_dict():
    import neurobarrier as nb

    lock = {}

    class Mutating:
        def __float__(self):
            lock["joint1"] = 0.0  # the dict grows while it is read
            return 0.25

    lock["joint2"] = Mutating()
    m = nb.Model.from_urdf(URDF, lock=lock)
    assert m.nv == 1, m.nv  # joint2 locked; joint1, added while the dict was read, not


@case("panic", "NonFiniteError", r"non-finite")
def finite_but_huge_velocity_into_the_controller():
    import numpy as np

    import neurobarrier as nb

    c = nb.IblfController.dcrbf(K1, K2, KA)
    z = np.zeros(2)
    c.compute(np.zeros(2), np.array([1e308, 1e308]), z, z, z)


# --- abort: an allocation sized by the caller --------------------------------


@case("abort", "ValueError", r"weights: .*would need 25600000000000 bytes, more than the limit")
def zero_stride_weights_of_32e12_entries():
    import numpy as np

    import neurobarrier as nb

    net = nb.Dcrbf(2)
    w = np.broadcast_to(np.zeros(1), (32, 100_000_000_000))
    net.output(w, np.zeros(net.input_dim))


@case("abort", "ValueError", r"weights: expected a float64 array of shape \(32, 1\)")
def object_whose_shape_claims_1e15_columns():
    import numpy as np

    import neurobarrier as nb

    class Claims:
        shape = (32, 10**15)

    net = nb.Dcrbf(2)
    net.output(Claims(), np.zeros(net.input_dim))


@case("abort", None, "")
def levels_whose_len_says_2_pow_40():
    import neurobarrier as nb

    net = nb.Dcrbf(2, levels=LyingSequence([-1.0, 1.0], 2**40))
    assert net.num_nodes == 32, net.num_nodes


@case("abort", "NeurobarrierError", r"journal\.jsonl: a character device, not a regular file")
def sweep_journal_symlinked_to_dev_zero():
    import neurobarrier as nb

    out = pathlib.Path(tempfile.mkdtemp(prefix="nb-hostile-")) / "sweep"
    nb.sweep(PAPER, 1, duration=0.05, out=out, backend="local")
    (out / "journal.jsonl").unlink()
    (out / "journal.jsonl").symlink_to("/dev/zero")
    nb.sweep(PAPER, 1, duration=0.05, out=out, backend="local", resume=True)


# --- hang: a blocking open, an unreachable cluster, a huge pool ---------------


def fifo(name):
    p = pathlib.Path(tempfile.mkdtemp(prefix="nb-hostile-")) / name
    os.mkfifo(p)
    return p


@case("hang", "ModelError", r"robot\.urdf: a FIFO \(named pipe\), not a regular file")
def urdf_path_is_a_fifo_without_writer():
    import neurobarrier as nb

    nb.Model.from_urdf(fifo("robot.urdf"))


@case("hang", "ScenarioError", r"scenario\.toml.*a FIFO \(named pipe\), not a regular file")
def scenario_path_is_a_fifo_without_writer():
    import neurobarrier as nb

    nb.simulate(fifo("scenario.toml"))


@case("hang", "ConnectionError", r"nothing accepted a connection at address='127\.0\.0\.1:1'")
def ray_address_where_nothing_listens():
    import neurobarrier as nb

    out = pathlib.Path(tempfile.mkdtemp(prefix="nb-hostile-")) / "sweep"
    try:
        nb.sweep(PAPER, 1, duration=0.05, out=out, backend="ray", address="127.0.0.1:1")
    finally:
        assert not out.exists(), "a refused call created the output folder"


@case("hang", "ConnectionError", r"address='no-such-host\.invalid:6379': the host cannot be resolved")
def ray_address_that_cannot_be_resolved():
    import neurobarrier as nb

    nb.sweep(PAPER, 1, duration=0.05, backend="ray", address="no-such-host.invalid:6379")


@case("hang", "NeurobarrierError", r"jobs = 1000000 is more than the limit of 1024 worker threads")
def sweep_with_a_million_jobs():
    import neurobarrier as nb

    out = pathlib.Path(tempfile.mkdtemp(prefix="nb-hostile-")) / "sweep"
    try:
        nb.sweep(PAPER, 1, duration=0.05, out=out, backend="local", jobs=10**6)
    finally:
        assert not out.exists(), "a refused call created the output folder"


# --- nan: a finite input, a NaN result without a word -------------------------


@case("nan", "NonFiniteError", r"rnea: the result is not finite .*largest input v\[\d\] = 1e200")
def rnea_at_velocity_1e200():
    import neurobarrier as nb

    m = nb.Model.from_urdf(URDF)
    m.rnea([0.0, 0.0], [1e200, 1e200], [0.0, 0.0])


@case("nan", "NonFiniteError", r"kinetic_energy: the result is not finite")
def kinetic_energy_at_velocity_1e160():
    import neurobarrier as nb

    m = nb.Model.from_urdf(URDF)
    m.kinetic_energy([0.0, 0.0], [1e160, 1e160])


@case("nan", "NonFiniteError", r"nonlinear_effects: the result is not finite")
def nonlinear_effects_at_velocity_1e200():
    import neurobarrier as nb

    m = nb.Model.from_urdf(URDF)
    m.nonlinear_effects([0.0, 0.0], [1e200, 1e200])


@case("nan", "SimulationError", r"plant_rollout: the state became non-finite at step \d+")
def plant_rollout_with_torques_of_1e300():
    import numpy as np

    import neurobarrier as nb

    nb.plant_rollout(PAPER, np.full((50, 2), 1e300))


# --- state: a refused call that had already changed state ---------------------


@case("state", None, "")
def external_loop_control_with_a_bad_out_keeps_the_loop():
    import numpy as np

    import neurobarrier as nb

    lp = nb.ExternalLoop(PAPER)
    try:
        lp.control(lp.x1_0, lp.x2_0, out=np.zeros(3))
        raise AssertionError("a bad out= was accepted")
    except ValueError as e:
        assert "out" in str(e), e
    ref = nb.ExternalLoop(PAPER)
    a, b = np.zeros(2), np.zeros(2)
    assert lp.control(lp.x1_0, lp.x2_0, out=a) and ref.control(ref.x1_0, ref.x2_0, out=b)
    assert a.tobytes() == b.tobytes(), (a, b)  # the same first sample: time did not advance
    assert lp.finish()["metrics"]["samples"] == ref.finish()["metrics"]["samples"] == 1


@case("state", None, "")
def compute_with_a_bad_out_leaves_nothing_for_adapt():
    import numpy as np

    import neurobarrier as nb

    c = nb.IblfController.dcrbf(K1, K2, KA)
    w0 = c.weights.copy()
    z = np.zeros(2)
    try:
        c.compute(np.array([0.5, 0.5]), z, z, z, z, out=np.zeros(2, dtype=np.float32))
        raise AssertionError("a bad out= was accepted")
    except ValueError as e:
        assert "out" in str(e), e
    c.adapt(0.001)
    assert c.weights.tobytes() == w0.tobytes(), "adapt moved the weights after a refused compute"


@case("state", "SimulationError", r"finish: no control\(\) call has taken a sample yet")
def finish_before_any_control():
    import neurobarrier as nb

    lp = nb.ExternalLoop(PAPER)
    try:
        lp.finish()
    finally:
        import numpy as np

        out = np.zeros(2)
        assert lp.control(lp.x1_0, lp.x2_0, out=out), "the loop was not kept"


# --- null: a null without a reason ---------------------------------------------


@case("null", None, "")
def min_barrier_margin_after_nan_states_has_a_reason():
    import numpy as np

    import neurobarrier as nb

    lp = nb.ExternalLoop(PAPER)
    assert not lp.control(np.array([np.nan, np.nan]), lp.x2_0, out=np.zeros(2))
    m = lp.finish()["metrics"]
    assert m["min_barrier_margin"] == [None, None], m["min_barrier_margin"]
    assert any(a.startswith("min_barrier_margin") for a in m["absent"]), m["absent"]


@case("null", "NeurobarrierError", r"line 2 .* has a null \w+\[0\] but no recorded reason")
def journal_record_edited_to_null_metrics():
    import neurobarrier as nb

    out = pathlib.Path(tempfile.mkdtemp(prefix="nb-hostile-")) / "sweep"
    nb.sweep(PAPER, 1, duration=0.05, out=out, backend="local")
    j = out / "journal.jsonl"
    lines = j.read_text().splitlines()
    rec = json.loads(lines[1])
    rec["metrics"]["min_barrier_margin"] = [None, None]
    rec["message"] = ""
    lines[1] = json.dumps(rec)
    j.write_text("\n".join(lines) + "\n")
    nb.sweep(PAPER, 1, duration=0.05, out=out, backend="local", resume=True)


# --- message: vague messages -----------------------------------------------------


@case("message", "ScenarioError", r"`controller\.k1`: invalid type: string \"x\"")
def dict_type_error_names_the_key():
    import neurobarrier as nb

    d = scenario()
    d["controller"]["k1"] = "x"
    nb.simulate(d)


@case("message", "ValueError", r"x2\[0\]: expected a float, got an object of type Bad")
def element_exception_is_kept_as_the_cause():
    import numpy as np

    import neurobarrier as nb

    class Bad:
        def __float__(self):
            raise ArithmeticError("no float for you")

    c = nb.IblfController.dcrbf(K1, K2, KA)
    z = np.zeros(2)
    try:
        c.compute(z, [Bad(), 0.0], z, z, z)
    except ValueError as e:
        assert isinstance(e.__cause__, ArithmeticError), repr(e.__cause__)
        raise


@case("message", "ModelError", r"… \(1000\d+ characters\) …")
def megabyte_path_is_not_echoed_whole():
    import neurobarrier as nb

    try:
        nb.Model.from_urdf("/no/such/" + "x" * 1_000_000 + ".urdf")
    except nb.ModelError as e:
        assert len(str(e)) < 2000, len(str(e))
        raise


@case("message", "ConfigError", r"-1e300")
def huge_float_is_printed_in_exponent_form():
    import neurobarrier as nb

    try:
        nb.IblfController([-1e300, 35.0], K2, KA)
    except nb.ConfigError as e:
        assert "0000000000" not in str(e), str(e)
        raise


@case("message", "TypeError", r"^scenario: expected a path \(str or os\.PathLike\), got int")
def fspath_error_names_the_argument():
    import neurobarrier as nb

    nb.sweep(123, 1)


@case("message", "TypeError", r"^out: expected a path .*got Broken \(no path today\)")
def fspath_raising_its_own_error_names_the_argument():
    import neurobarrier as nb

    class Broken:
        def __fspath__(self):
            raise RuntimeError("no path today")

    try:
        nb.sweep(PAPER, 1, out=Broken())
    except TypeError as e:
        assert isinstance(e.__cause__, RuntimeError), repr(e.__cause__)
        raise


@case("message", "ScenarioError", r"`output\.fig6_stride` = 0: must be ≥ 1 \(`output\.fig6_stride` is the old name of `output\.approximation_stride`\)")
def a_renamed_key_is_reported_as_written():
    import neurobarrier as nb

    d = scenario()
    assert "fig6_stride" in d["output"], d["output"]  # the paper's file writes the old name
    d["output"]["fig6_stride"] = 0
    nb.simulate(d)


def run(name: str) -> dict:
    """Runs case `name`; the result as a JSON-able dict."""
    fn = CASES[name][3]
    try:
        fn()
    except BaseException as e:  # noqa: BLE001 - the runner reports every class
        return {
            "raised": type(e).__name__,
            "mro": [c.__name__ for c in type(e).__mro__],
            "message": str(e)[:4000],
            "cause": type(e.__cause__).__name__ if e.__cause__ is not None else None,
        }
    return {"raised": None}


if __name__ == "__main__":
    print(json.dumps(run(sys.argv[1])))
