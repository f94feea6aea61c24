"""neurobarrier: adaptive neural control of robot manipulators under full-state constraints.

The Python front of the neurobarrier Rust workspace (Xia, Zhang, Yang, Wang and
Annamalai 2019: integral barrier Lyapunov functions with a dimension-compressed
RBF network). Everything runs in Rust; this package passes float64 NumPy arrays
in and out.

- ``Model``: a URDF robot with its workspace and Pinocchio's algorithm names
  (``rnea``, ``crba``, ``nonlinear_effects``, ``gravity``, ``coriolis_matrix``,
  ``aba``/``forward_dynamics``, ``frame_placement``, ``frame_jacobian``,
  ``kinetic_energy``, ``potential_energy``), joint names and limits.
- ``Dcrbf``, ``ConventionalRbf``: the networks (regressor, output);
  ``ConstantRegressor``: ``S(Z) ≡ s₀``, the leaky-integral control of issue 23.
- ``IblfController`` (``IblfController.dcrbf`` for the paper's case),
  ``LogBlfController``, ``BacksteppingController``: ``compute(x1, x2, xd,
  xd_dot, xd_ddot) -> tau`` and ``adapt(dt)``, ``diagnostics()``, ``weights``.
- ``simulate(scenario)``: a scenario file or dict, run with the GIL released.
- ``ExternalLoop``, ``plant_rollout``: the closed loop with a plant stepped
  outside (``neurobarrier.mujoco.simulate_mujoco`` runs it on MuJoCo, when
  ``mujoco`` is installed) and the internal plant's open loop under given
  torques.
- ``reproduce_paper(out_dir)``, ``compare(out)``, ``sweep(scenario, seeds,
  vary=[...])``, ``scaling(out)``: the experiments ``cargo xtask`` runs, same defaults, same
  files written (atomically) into the output folder; each returns a dict of
  what it wrote. ``sweep(..., backend="ray")`` runs the same sweep on a Ray
  cluster (docs/sweeps.md). ``python -m neurobarrier`` runs them (and
  ``simulate``, ``dynamics``) from the shell.
- ``neurobarrier.models``: the shipped robots and scenarios inside the
  package, ``models.path("xia2019-2link/paper-dcrbf.toml")``; the
  experiments use them by default, so they run from any directory.

Units are SI throughout: rad, rad/s, rad/s², m, kg, N·m, s. Vectors have shape
``(n,)`` for an n-joint robot. Errors derive from ``NeurobarrierError``, a
``ValueError``; a wrong shape or dtype is a ``ValueError`` naming the argument.
"""

from __future__ import annotations

import dataclasses
import os
from typing import Any, Dict, Mapping, Optional, Union

import numpy as np

from . import _native
from ._paths import fspath
from ._native import (
    BacksteppingController,
    BarrierReached,
    ConfigError,
    ConstantRegressor,
    ConventionalRbf,
    Controller,
    Dcrbf,
    ExternalLoop,
    IblfController,
    LogBlfController,
    Model,
    ModelError,
    ModelWarning,
    NeurobarrierError,
    NonFiniteError,
    ReferenceOutsideBarrier,
    ScenarioError,
    SimulationError,
    StepError,
    controller,
    load_scenario,
    plant_rollout,
    scaling,
)
from . import models
from . import models as _shipped  # the module, where a parameter is named `models`
from ._sweep import sweep

__version__ = _native.__version__

__all__ = [
    "BacksteppingController",
    "BarrierReached",
    "ConfigError",
    "ConstantRegressor",
    "ConventionalRbf",
    "Controller",
    "Dcrbf",
    "ExternalLoop",
    "IblfController",
    "LogBlfController",
    "Model",
    "ModelError",
    "ModelWarning",
    "NeurobarrierError",
    "NonFiniteError",
    "ReferenceOutsideBarrier",
    "ScenarioError",
    "SimulationError",
    "SimulationResult",
    "StepError",
    "controller",
    "load_scenario",
    "compare",
    "models",
    "plant_rollout",
    "reproduce_paper",
    "scaling",
    "simulate",
    "sweep",
]


@dataclasses.dataclass(frozen=True)
class SimulationResult:
    """What ``simulate`` returns.

    Attributes:
        trace: dict of float64 arrays, one row per recorded controller sample:
            ``t`` (rows,) in s; ``x1`` (rad), ``xd`` (rad), ``x2`` (rad/s),
            ``alpha`` (rad/s), ``alpha_dot`` (rad/s²), ``e`` (rad), ``z``
            (rad/s), ``tau`` (N·m), ``w_norm`` (‖Ŵ_γ‖), each (rows, n);
            ``v1`` (rows,), the first-step Lyapunov function; with an
            ``[actuator]`` also ``tau_delivered`` (N·m, what the plant
            received), with ``[sensing]`` ``x1_measured`` (rad) and
            ``x2_measured`` (rad/s), what the controller was given before the
            measurement noise, each (rows, n) (docs/actuators.md).
        metrics: the dict ``metrics.json`` holds (RMS and max of e and z,
            barrier margins, violations, bounds, step times; ``actuator``,
            ``sensing`` and ``velocity_limits``, ``None`` when absent),
            without ``provenance``; NaN values are ``None``.
        outcome: ``{"kind": "completed"}`` or, e.g., ``{"kind":
            "barrier_reached", "t": ..., "joint": ..., "x1": ..., "ka": ...}``.
        final_weights: Ŵ(T), float64 (nodes, n); (0, n) without a network.
        network: ``{"nodes": ..., "weights": ...}``.
    """

    trace: Dict[str, np.ndarray]
    metrics: Dict[str, Any]
    outcome: Dict[str, Any]
    final_weights: np.ndarray
    network: Dict[str, int]

    @property
    def completed(self) -> bool:
        """True when the run lasted its whole duration."""
        return self.outcome.get("kind") == "completed"


def simulate(
    scenario: Union[str, "os.PathLike[str]", Mapping[str, Any]],
    base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
    barrier_fn: Optional[Mapping[str, Any]] = None,
) -> SimulationResult:
    """Runs one closed-loop scenario and returns its trace, metrics and outcome.

    Args:
        scenario: a TOML scenario file (docs/scenario-format.md), or a dict of
            the same shape (``load_scenario`` reads a file into one). Unknown
            keys raise ``ScenarioError`` naming the key.
        base_dir: directory that relative paths in a dict (the URDF) are taken
            from; default the current directory. Ignored for a file, whose own
            directory is used.
        barrier_fn: for a scenario with a ``[barrier]`` section (issue 28,
            docs/barriers.md), ``{joint name: f}``: ``f(t)`` returns the six
            floats ``(k_l, dk_l/dt, d2k_l/dt2, k_u, dk_u/dt, d2k_u/dt2)`` of
            that joint's bounds at ``t`` (s; rad, rad/s, rad/s^2; absolute
            joint coordinates, or of the error with ``on = "error"``),
            replacing the section's bounds of that joint. Checked on the
            sample grid before the run, then called once per control step;
            an exception raised inside ``f`` propagates unchanged.

    The simulation releases the GIL while it steps (other threads run in
    parallel) and checks for Ctrl-C every 2000 controller periods. A run that
    stops at a barrier is an outcome, not an exception.
    """
    if not isinstance(scenario, Mapping):
        scenario = fspath(scenario, "scenario")
    elif not isinstance(scenario, dict):
        scenario = dict(scenario)
    if barrier_fn is not None and not isinstance(barrier_fn, dict):
        barrier_fn = dict(barrier_fn)
    raw = _native.simulate(
        scenario, None if base_dir is None else fspath(base_dir, "base_dir"), barrier_fn
    )
    return SimulationResult(**raw)


PathArg = Union[str, "os.PathLike[str]"]


def reproduce_paper(
    out_dir: PathArg,
    models: Optional[PathArg] = None,
    seed: Optional[int] = None,
    jobs: Optional[int] = None,
) -> Dict[str, Any]:
    """The paper's five Section 4 runs, the Fig. 6 analysis, the figures,
    ``report.md``, ``metrics.json`` and ``provenance.json`` into ``out_dir``, as
    ``cargo xtask reproduce-paper``.

    Args:
        out_dir: the output folder (written atomically).
        models: the folder holding ``paper-dcrbf.toml`` and ``paper-rbf.toml``;
            default the shipped ``neurobarrier.models`` copy of
            ``models/xia2019-2link``, so the call works from any directory.
        seed: replaces every file's noise seed.
        jobs: worker threads; default one per core.

    Returns ``{"out", "table", "metrics"}``: the folder, the report's main
    table (Markdown) and the ``metrics.json`` document.
    """
    base = _shipped.ROOT / "xia2019-2link" if models is None else fspath(models, "models")
    return _native.reproduce_paper(fspath(out_dir, "out_dir"), str(base), seed, jobs)


def compare(
    out: PathArg = "out/compare",
    models: Optional[PathArg] = None,
    robots: Optional[list] = None,
    conditions: Optional[list] = None,
    duration_two_link: Optional[float] = None,
    duration_panda: Optional[float] = None,
    engine: str = "batched",
) -> Dict[str, Any]:
    """The controller comparison study, as ``cargo xtask compare``
    (docs/compare.md): every law tuned on training scenarios drawn from a
    stated distribution, measured on held-out scenarios.

    Args:
        out: the output folder, replaced as a whole (``report.md``,
            ``metrics.json``, figures).
        models: the models folder (holding ``xia2019-2link/`` and ``panda/``);
            default the shipped ``neurobarrier.models``.
        robots: any of ``"2-link"``, ``"panda"``; default both.
        conditions: any of ``"nominal"``, ``"near_barrier"``, ``"impulsive"``,
            ``"actuator_limits"``, ``"stress"``; default all five.
        duration_two_link, duration_panda: simulated time per run (s); default
            12 and 8. Must exceed the metrics window's start (5 s).
        engine: ``"batched"`` (default; each evaluation's scenarios in lane
            groups of four) or ``"single"`` (one run per task), as ``cargo
            xtask compare --engine``; the metrics are the same.

    Returns ``{"out", "markdown", "metrics"}``. An unknown robot, condition
    or engine raises ``ValueError`` naming the valid ones.
    """
    base = _shipped.ROOT if models is None else fspath(models, "models")
    return _native.compare(
        fspath(out, "out"),
        str(base),
        robots,
        conditions,
        duration_two_link,
        duration_panda,
        engine,
    )
