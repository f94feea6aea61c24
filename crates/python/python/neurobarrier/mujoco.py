"""MuJoCo as an independent plant for neurobarrier's controllers.

Importable only when MuJoCo is installed (``pip install mujoco``). Three
functions:

- ``build_model(scenario)``: an ``mujoco.MjModel`` of a scenario's URDF that
  matches neurobarrier's own plant (robot-model dynamics, RK4): built with
  ``MjSpec`` from the URDF with ``fusestatic`` off (every URDF link stays a
  body, so the disturbance link exists), ``<collision>``/``<visual>`` meshes
  whose files are absent stripped, inertia only from ``<inertial>`` (never
  from geoms), joint limits not enforced (the barrier is the controller's
  job) unless ``enforce_limits=True``, contacts off unless ``contacts=True``,
  one torque motor per moving joint (gain 1, unbounded), locked joints
  removed and their child frames turned/shifted to the lock position, the
  scenario's payloads as point-mass bodies, its gravity, its step ``dt`` and
  MuJoCo's RK4 integrator. Joint armature, viscous damping and
  ``frictionloss`` are 0 (MuJoCo's URDF import would read ``damping`` and
  ``friction`` from ``<dynamics>``), unless ``urdf_dynamics=True`` keeps the
  URDF's values or ``armature``/``damping``/``frictionloss`` give them
  (a scalar for every joint or one value per moving joint); these are the
  dynamics the controller is not told about.
- ``simulate_mujoco(scenario, ...)``: the scenario's closed loop with MuJoCo
  as the plant and neurobarrier's controller (``neurobarrier.ExternalLoop``:
  the same controller, reference, seeded noise, trace and metrics as
  ``simulate``). The controller samples MuJoCo's state every controller
  period; its torque is held (zero-order hold) over the ``substeps`` MuJoCo
  steps of ``dt`` in between. Returns the same ``SimulationResult`` as
  ``neurobarrier.simulate``; ``out_dir`` writes the same files.
- ``compare_open_loop(scenario, tau=None, duration=1.0)``: one torque
  sequence through both plants (neurobarrier's RK4 on the ABA,
  ``neurobarrier.plant_rollout``, and MuJoCo's RK4), both at the scenario's
  ``dt`` with each torque held over one step; reports the largest state
  difference. ``python -m neurobarrier.mujoco SCENARIO`` prints it, to check
  a new URDF.

Conventions. neurobarrier's plant is ``M q̈ + C q̇ + G = τ − Jᵀ(q) f(t) −
τ_f(q̇)``: the world-frame force ``f`` (N) acts on the robot as ``−f`` at the
origin of the disturbance link. MuJoCo's ``xfrc_applied`` is a world-frame
wrench ``[force, torque]`` at the body's centre of mass, so the loop applies
``[−f, (p − c) × (−f)]`` with ``p`` the link origin and ``c`` its centre of
mass (``xpos``, ``xipos``). The scenario's friction ``τ_f = b q̇ + c
tanh(q̇/v_s)`` is applied on MuJoCo as joint damping ``b`` (evaluated at
every RK4 stage, as ours) plus ``−c tanh(q̇/v_s)`` in ``qfrc_applied``.

Where the plants differ by construction (both documented in docs/mujoco.md):
MuJoCo holds ``xfrc_applied`` and ``qfrc_applied`` over each RK4 step (the
force at the step's midpoint time, the lever arm and the Coulomb term at its
start state),
while neurobarrier evaluates ``f(t)``, ``J(q)`` and ``τ_f(q̇)`` at every RK4
stage; the difference is O(dt) per step and vanishes with no disturbance
and no Coulomb friction (the open-loop comparison).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import Any, Dict, Mapping, Optional, Sequence, Union

import numpy as np

try:
    import mujoco
except ImportError as _e:  # pragma: no cover - exercised only without mujoco
    raise ImportError(
        "neurobarrier.mujoco needs MuJoCo: install it with `pip install mujoco` "
        f"(import failed: {_e})"
    ) from _e

from . import SimulationResult, _native
from ._paths import fspath

__all__ = [
    "UNMODELLED",
    "MujocoPlant",
    "build_model",
    "compare_open_loop",
    "simulate_mujoco",
]

Scenario = Union[str, "os.PathLike[str]", Mapping[str, Any]]
PerJoint = Union[None, float, Sequence[float]]

#: The unmodelled dynamics of docs/mujoco.md (``build_model``'s options): joint
#: armature 0.1 kg·m² (a rotor inertia about the size of a Panda link's),
#: viscous damping 0.5 N·m·s/rad and MuJoCo's dry friction (``frictionloss``)
#: 0.5 N·m on every joint, none of which the controller is told about.
UNMODELLED: Dict[str, float] = {"armature": 0.1, "damping": 0.5, "frictionloss": 0.5}

#: Amplitude (rad/s²) of the default open-loop excitation, per unit of M_ii.
ACCELERATION = 5.0


@dataclass
class MujocoPlant:
    """A compiled MuJoCo model and the index maps to neurobarrier's joint order.

    Attributes:
        model: the ``mujoco.MjModel``.
        joint_names: neurobarrier's moving joints, model order (n,).
        qpos: ``qpos`` address of each joint (n,) int.
        qvel: ``qvel`` (dof) address of each joint (n,) int.
        actuators: actuator id of each joint's motor (n,) int.
        body: body id of the disturbance link, or -1 without one.
        coulomb: scenario Coulomb levels ``c`` (n,) N·m, or None.
        smoothing_velocity: ``v_s`` (rad/s) of the scenario's friction.
    """

    model: Any
    joint_names: Sequence[str]
    qpos: np.ndarray
    qvel: np.ndarray
    actuators: np.ndarray
    body: int
    coulomb: Optional[np.ndarray]
    smoothing_velocity: float

    def data(self, q: np.ndarray, qd: np.ndarray) -> Any:
        """A fresh ``MjData`` at joint positions ``q`` (rad) and velocities ``qd`` (rad/s)."""
        d = mujoco.MjData(self.model)
        d.qpos[self.qpos] = q
        d.qvel[self.qvel] = qd
        mujoco.mj_forward(self.model, d)
        return d

    def mass_matrix(self, d: Any) -> np.ndarray:
        """MuJoCo's joint-space inertia M(q) (n, n) at ``d`` (after
        ``mj_forward``), in neurobarrier's joint order; armature included."""
        nv = self.model.nv
        full = np.zeros((nv, nv))
        try:
            mujoco.mj_fullM(self.model, d, full)  # MuJoCo ≥ 3.5 / 4.x
        except TypeError:
            mujoco.mj_fullM(self.model, full, d.qM)  # MuJoCo 3.3–3.4
        return full[np.ix_(self.qvel, self.qvel)]

    def apply_force(self, d: Any, f: Sequence[float]) -> None:
        """Sets ``xfrc_applied`` for the world force ``f`` (N) acting as ``−f``
        at the disturbance link's origin, at ``d``'s current positions."""
        if self.body < 0:
            return
        mujoco.mj_kinematics(self.model, d)
        b = self.body
        fx, fy, fz = -f[0], -f[1], -f[2]
        # The lever arm from the centre of mass to the link origin (m, world).
        ax, ay, az = (d.xpos[b] - d.xipos[b]).tolist()
        d.xfrc_applied[b] = (fx, fy, fz, ay * fz - az * fy, az * fx - ax * fz, ax * fy - ay * fx)

    def apply_coulomb(self, d: Any) -> None:
        """Sets ``qfrc_applied`` to the scenario's ``−c tanh(q̇/v_s)`` at ``d``'s velocities."""
        if self.coulomb is None:
            return
        v = d.qvel[self.qvel]
        d.qfrc_applied[self.qvel] = -self.coulomb * np.tanh(v / self.smoothing_velocity)


def _per_joint(value: PerJoint, n: int, what: str) -> Optional[np.ndarray]:
    if value is None:
        return None
    a = np.asarray(value, dtype=np.float64)
    if a.ndim == 0:
        a = np.full(n, float(a))
    if a.shape != (n,) or not np.all(np.isfinite(a)) or np.any(a < 0):
        raise ValueError(f"{what}: expected a finite value ≥ 0 or {n} of them, got {value!r}")
    return a


def _strip_absent_meshes(urdf: str) -> str:
    """The URDF text with every ``<visual>``/``<collision>`` whose mesh file
    is absent removed (``package://`` paths and relative paths are looked up
    next to the URDF, also by their file name alone, as MuJoCo does)."""
    base = os.path.dirname(urdf)
    tree = ET.parse(urdf)
    root = tree.getroot()

    def present(name: str) -> bool:
        if name.startswith("file://"):
            name = name[len("file://") :]
        if name.startswith("package://"):
            name = name[len("package://") :]
        cands = [name, os.path.join(base, name), os.path.join(base, os.path.basename(name))]
        return any(os.path.isfile(c) for c in cands)

    for link in root.iter("link"):
        for tag in ("visual", "collision"):
            for el in list(link.findall(tag)):
                mesh = el.find("geometry/mesh")
                if mesh is not None and not present(mesh.get("filename", "")):
                    link.remove(el)
    return ET.tostring(root, encoding="unicode")


def _lock(spec: Any, joint: str, position: float) -> None:
    """Removes ``joint`` and moves its child frame to ``position`` (rad or m)."""
    j = spec.joint(joint)
    if j is None:
        raise ValueError(f"robot.locks: the URDF has no joint {joint!r}")
    body = j.parent
    axis = np.asarray(j.axis, dtype=np.float64)
    axis = axis / np.linalg.norm(axis)
    quat = np.asarray(body.quat, dtype=np.float64)
    if j.type == mujoco.mjtJoint.mjJNT_HINGE:
        # Rotation about the joint axis through the joint position (body frame).
        dq = np.zeros(4)
        mujoco.mju_axisAngle2Quat(dq, axis, position)
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, quat)
        rot = rot.reshape(3, 3)
        dr = np.zeros(9)
        mujoco.mju_quat2Mat(dr, dq)
        dr = dr.reshape(3, 3)
        p = np.asarray(j.pos, dtype=np.float64)
        body.pos = np.asarray(body.pos) + rot @ (p - dr @ p)
        out = np.zeros(4)
        mujoco.mju_mulQuat(out, quat, dq)
        body.quat = out
    elif j.type == mujoco.mjtJoint.mjJNT_SLIDE:
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, quat)
        body.pos = np.asarray(body.pos) + rot.reshape(3, 3) @ (axis * position)
    else:
        raise ValueError(f"robot.locks: joint {joint!r} is neither revolute nor prismatic")
    spec.delete(j)


def _loop(scenario: Scenario, base_dir: Optional[Union[str, "os.PathLike[str]"]]) -> Any:
    if not isinstance(scenario, Mapping):
        scenario = fspath(scenario, "scenario")
    elif not isinstance(scenario, dict):
        scenario = dict(scenario)
    return _native.ExternalLoop(scenario, None if base_dir is None else fspath(base_dir, "base_dir"))


def build_model(
    scenario: Union[Scenario, Any],
    base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
    *,
    armature: PerJoint = None,
    damping: PerJoint = None,
    frictionloss: PerJoint = None,
    urdf_dynamics: bool = False,
    enforce_limits: bool = False,
    contacts: bool = False,
    scenario_friction: bool = True,
) -> MujocoPlant:
    """The MuJoCo plant of a scenario (a path, a dict, or an ``ExternalLoop``).

    Args:
        scenario: as ``neurobarrier.simulate``, or an ``ExternalLoop``.
        base_dir: as ``neurobarrier.simulate``.
        armature: joint armature (kg·m²; kg for a slide joint), added to the
            diagonal of MuJoCo's M; a scalar or (n,). Default 0.
        damping: viscous joint damping (N·m·s/rad), added to the scenario's
            viscous friction; a scalar or (n,). Default 0.
        frictionloss: MuJoCo's dry joint friction (N·m), a constraint force
            up to this level; a scalar or (n,). Default 0.
        urdf_dynamics: keep the URDF's ``<dynamics damping friction>`` as
            MuJoCo reads them (an explicit argument above still wins).
        enforce_limits: let MuJoCo enforce the URDF joint limits.
        contacts: keep MuJoCo's contacts (off by default: neurobarrier's
            plant has none).
        scenario_friction: apply the scenario's ``[disturbance.friction]``
            (viscous as damping, Coulomb through ``qfrc_applied``); False for
            the rigid bodies alone.
    """
    lp = scenario if isinstance(scenario, _native.ExternalLoop) else _loop(scenario, base_dir)
    ps = lp.plant_spec()
    names = list(lp.joint_names)
    n = len(names)
    spec = mujoco.MjSpec.from_string(_strip_absent_meshes(ps["urdf"]))
    # Meshes that are present are found next to the URDF.
    spec.meshdir = os.path.dirname(ps["urdf"])
    spec.compiler.fusestatic = False
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.compiler.autolimits = True
    for joint, pos in ps["locks"]:
        _lock(spec, joint, float(pos))
    present = {j.name for j in spec.joints}
    missing = [j for j in names if j not in present]
    if missing:
        raise ValueError(f"MuJoCo's import of {ps['urdf']} has no joints {missing}")
    arm = _per_joint(armature, n, "armature")
    damp = _per_joint(damping, n, "damping")
    fric = _per_joint(frictionloss, n, "frictionloss")
    fr = ps["friction"] if scenario_friction else None
    viscous = None if fr is None else np.asarray(fr["viscous"], dtype=np.float64)
    for i, name in enumerate(names):
        j = spec.joint(name)
        if not urdf_dynamics:
            j.damping = np.zeros_like(np.asarray(j.damping))
            j.frictionloss = 0.0
            j.armature = 0.0
        if arm is not None:
            j.armature = arm[i]
        d = np.array(j.damping, dtype=np.float64, ndmin=1)
        if damp is not None:
            d[0] = damp[i]
        if viscous is not None:
            d[0] += viscous[i]
        j.damping = d if np.ndim(j.damping) else float(d[0])
        if fric is not None:
            j.frictionloss = fric[i]
        j.limited = mujoco.mjtLimited.mjLIMITED_TRUE if enforce_limits else mujoco.mjtLimited.mjLIMITED_FALSE
        a = spec.add_actuator()
        a.name = f"motor_{name}"
        a.target = name
        a.trntype = mujoco.mjtTrn.mjTRN_JOINT
        a.dyntype = mujoco.mjtDyn.mjDYN_NONE
        a.gaintype = mujoco.mjtGain.mjGAIN_FIXED
        a.biastype = mujoco.mjtBias.mjBIAS_NONE
        gain = np.zeros_like(np.asarray(a.gainprm))
        gain[0] = 1.0
        a.gainprm = gain
        a.ctrllimited = mujoco.mjtLimited.mjLIMITED_FALSE
        a.forcelimited = mujoco.mjtLimited.mjLIMITED_FALSE
    for k, (link, mass, com) in enumerate(ps["payloads"]):
        body = spec.body(link)
        if body is None:
            raise ValueError(f"robot.payloads: the URDF has no link {link!r}")
        p = body.add_body()
        p.name = f"neurobarrier_payload_{k}"
        p.mass = float(mass)
        p.ipos = np.asarray(com, dtype=np.float64)
        p.inertia = np.zeros(3)
        p.explicitinertial = True
    spec.option.gravity = np.asarray(ps["gravity"], dtype=np.float64)
    spec.option.timestep = lp.dt
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_RK4
    if not contacts:
        spec.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    model = spec.compile()
    qpos = np.array([model.jnt_qposadr[model.joint(nm).id] for nm in names], dtype=np.intp)
    qvel = np.array([model.jnt_dofadr[model.joint(nm).id] for nm in names], dtype=np.intp)
    acts = np.array([model.actuator(f"motor_{nm}").id for nm in names], dtype=np.intp)
    link = ps["disturbance_link"]
    body = -1 if link is None else model.body(link).id
    coulomb = None
    vs = 1.0
    if fr is not None and any(c != 0.0 for c in fr["coulomb"]):
        coulomb = np.asarray(fr["coulomb"], dtype=np.float64)
        vs = float(fr["smoothing_velocity"])
    return MujocoPlant(model, names, qpos, qvel, acts, body, coulomb, vs)


def simulate_mujoco(
    scenario: Scenario,
    base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
    *,
    out_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
    **plant: Any,
) -> SimulationResult:
    """Runs a scenario's closed loop with MuJoCo as the plant.

    Args:
        scenario, base_dir: as ``neurobarrier.simulate``.
        out_dir: if given, the run's files (trace.csv, metrics.json,
            scenario.toml, approximation_samples.csv) replace this folder as a whole,
            as ``cargo xtask simulate`` writes them.
        **plant: ``build_model``'s options (``armature``, ``damping``,
            ``frictionloss``, ``urdf_dynamics``, ``enforce_limits``,
            ``contacts``): the dynamics MuJoCo adds that the controller does
            not know.

    Returns the ``SimulationResult`` of ``neurobarrier.simulate``: the same
    trace, metrics (wall time: the whole loop, MuJoCo included) and outcome.
    ``metrics["bounds"]`` and the Fig. 6 samples use neurobarrier's model
    (M(q), F(Z) of eq. 47) on MuJoCo's states.
    """
    lp = _loop(scenario, base_dir)
    mp = build_model(lp, **plant)
    m = mp.model
    d = mp.data(lp.x1_0, lp.x2_0)
    tau = np.zeros(lp.dof)
    dt, period, sub = lp.dt, lp.controller_period, lp.substeps
    k = 0
    clock = time.perf_counter()
    while lp.control(d.qpos[mp.qpos], d.qvel[mp.qvel], tau):
        d.ctrl[mp.actuators] = tau
        t0 = k * period
        for j in range(sub):
            # f at the step's midpoint: MuJoCo holds xfrc_applied over the
            # step, and RK4's stage weights average f(t) to f(t + dt/2) + O(dt²).
            mp.apply_force(d, lp.force(t0 + (j + 0.5) * dt))
            mp.apply_coulomb(d)
            mujoco.mj_step(m, d)
        k += 1
    wall = time.perf_counter() - clock
    raw = lp.finish(wall, None if out_dir is None else fspath(out_dir, "out_dir"))
    return SimulationResult(**raw)


def compare_open_loop(
    scenario: Scenario,
    tau: Optional[np.ndarray] = None,
    duration: float = 1.0,
    base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
    seed: int = 0,
    **plant: Any,
) -> Dict[str, Any]:
    """One torque sequence through neurobarrier's plant and MuJoCo's.

    Both integrate with RK4 at the scenario's ``dt`` from its ``x1(0)``,
    ``x2(0)``, each torque row held over one step, without the disturbance
    force and friction (the rigid body, payloads, gravity and locks only).

    Args:
        scenario, base_dir: as ``neurobarrier.simulate``.
        tau: torques (steps, n) in N·m; default ``duration/dt`` steps of
            the gravity torque at ``x1(0)`` plus, per joint, a seeded
            sinusoid (0.5–2 Hz) of amplitude ``ACCELERATION`` × the joint's
            ``M_ii(x1(0))``. Away from ``x1(0)`` gravity is not compensated,
            so the arm falls and swings through large angles (``q_travel``
            reports how far): a demanding trajectory, not a still arm. (The
            sequence is computed on MuJoCo's model; both plants then get the
            same numbers.)
        duration: simulated time (s) of the default torque sequence.
        seed: seed of the default sequence's frequencies and phases.
        **plant: ``build_model``'s options (default: the comparable model).

    Returns a dict: ``max_abs_q`` (rad), ``max_abs_qd`` (rad/s), the largest
    difference over every step and joint; ``per_joint_q`` (n,),
    ``per_joint_qd`` (n,); ``steps``; ``dt``; ``q_travel`` (rad), the
    largest ``|q(t) − q(0)|`` (so a small difference is not a still arm).
    """
    lp = _loop(scenario, base_dir)
    n, dt = lp.dof, lp.dt
    q0, v0 = np.asarray(lp.x1_0), np.asarray(lp.x2_0)
    # The rigid bodies alone, as plant_rollout integrates them.
    mp = build_model(lp, scenario_friction=False, **plant)
    m = mp.model
    if tau is None:
        steps = int(round(duration / dt))
        d = mp.data(q0, np.zeros(n))
        g = d.qfrc_bias[mp.qvel].copy()
        inertia = np.diag(mp.mass_matrix(d))
        rng = np.random.default_rng(seed)
        t = np.arange(steps)[:, None] * dt
        w = 2 * np.pi * rng.uniform(0.5, 2.0, size=(1, n))
        ph = rng.uniform(0, 2 * np.pi, size=(1, n))
        tau = g[None, :] + ACCELERATION * inertia[None, :] * np.sin(w * t + ph)
    tau = np.ascontiguousarray(tau, dtype=np.float64)
    if tau.ndim != 2 or tau.shape[1] != n:
        raise ValueError(f"tau: expected shape (steps, {n}), got {tau.shape}")
    ours = _native.plant_rollout(
        scenario if isinstance(scenario, Mapping) else fspath(scenario, "scenario"),
        tau,
        base_dir=None if base_dir is None else fspath(base_dir, "base_dir"),
    )
    d = mp.data(q0, v0)
    theirs = np.empty_like(ours)
    theirs[0, :n] = d.qpos[mp.qpos]
    theirs[0, n:] = d.qvel[mp.qvel]
    for k in range(tau.shape[0]):
        d.ctrl[mp.actuators] = tau[k]
        mujoco.mj_step(m, d)
        theirs[k + 1, :n] = d.qpos[mp.qpos]
        theirs[k + 1, n:] = d.qvel[mp.qvel]
    diff = np.abs(ours - theirs)
    return {
        "max_abs_q": float(diff[:, :n].max()),
        "max_abs_qd": float(diff[:, n:].max()),
        "per_joint_q": diff[:, :n].max(axis=0),
        "per_joint_qd": diff[:, n:].max(axis=0),
        "steps": int(tau.shape[0]),
        "dt": dt,
        "q_travel": float(np.abs(ours[:, :n] - ours[0, :n]).max()),
    }


def main(argv: Optional[Sequence[str]] = None) -> int:
    """``python -m neurobarrier.mujoco SCENARIO [--duration S]``: prints the
    open-loop comparison as JSON."""
    ap = argparse.ArgumentParser(
        prog="python -m neurobarrier.mujoco",
        description="Largest state difference between neurobarrier's plant and MuJoCo's "
        "for one torque sequence (RK4 at the scenario's dt, no disturbance, no friction).",
    )
    ap.add_argument("scenario", help="a scenario TOML file")
    ap.add_argument("--duration", type=float, default=1.0, help="simulated time, s (default 1)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the torque sequence")
    a = ap.parse_args(argv)
    r = compare_open_loop(a.scenario, duration=a.duration, seed=a.seed)
    r = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in r.items()}
    json.dump(r, sys.stdout, indent=2)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
