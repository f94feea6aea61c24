#!/usr/bin/env python3
"""MuJoCo's open-loop rollout throughput on a URDF, per core (issue 27's
`cargo xtask bench-batch` compares the batched plant against it).

Usage:
    python mujoco_rollout.py --urdf PATH [--dt 0.001] [--steps 2000] [--runs 16]
                             [--seed 0] [--amplitude 1.0] [--repeats 5]

Prints one JSON object on stdout:
    {"plant_steps_per_s": float,   # runs * steps / best wall time of one rollout call
     "per_core": true, "nthread": 1, "mujoco_version": str,
     "urdf": str, "dt": float, "steps": int, "runs": int, "nv": int,
     "integrator": "RK4", "seconds": [float, ...]}   # every repeat's wall time

The model (the same conventions as neurobarrier.mujoco.build_model, done here
without the native extension so the script runs in any Python with mujoco and
numpy): MuJoCo's URDF import with `fusestatic` off, inertias only from
`<inertial>` (every `<visual>` and `<collision>` element removed, so no geoms
and no contacts; contacts are also disabled by flag), joint limits not
enforced, armature, damping and frictionloss 0, one unbounded torque motor of
gain 1 per moving joint in the joints' order, gravity (0, 0, -9.81), the RK4
integrator at the timestep `dt`.

The torque sequence (open loop, the same for any implementation that wants to
reproduce it; no random generator involved): for run r = 0..runs-1, step
k = 0..steps-1 and joint i = 0..nv-1 (MuJoCo's joint order, the URDF's
depth-first order as neurobarrier's),

    tau[r, k, i] = amplitude * sin((1 + i) * k * dt + 0.5 * r + 0.3 * i + 0.1 * seed)

(N·m), held over step k. Every run starts at rest at q = 0.

`mujoco.rollout.rollout` runs the `runs` rollouts of `steps` steps in one call
on one thread (one MjData), writing the states into a preallocated array; the
figure is the best of `repeats` timed calls after one untimed warm-up call.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import xml.etree.ElementTree as ET

import numpy as np


def build_model(urdf_path: str, dt: float):
    """The MjModel of the URDF as described in the module docstring."""
    import mujoco

    tree = ET.parse(urdf_path)
    root = tree.getroot()
    for link in root.iter("link"):
        for tag in ("visual", "collision"):
            for el in list(link.findall(tag)):
                link.remove(el)
    spec = mujoco.MjSpec.from_string(ET.tostring(root, encoding="unicode"))
    spec.compiler.fusestatic = False
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.compiler.autolimits = True
    spec.option.timestep = dt
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_RK4
    spec.option.gravity = [0.0, 0.0, -9.81]
    spec.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    for j in spec.joints:
        j.damping = np.zeros_like(np.asarray(j.damping))
        j.frictionloss = 0.0
        j.armature = 0.0
        j.limited = mujoco.mjtLimited.mjLIMITED_FALSE
        a = spec.add_actuator()
        a.name = f"motor_{j.name}"
        a.target = j.name
        a.trntype = mujoco.mjtTrn.mjTRN_JOINT
        a.gainprm[0] = 1.0
        a.ctrllimited = mujoco.mjtLimited.mjLIMITED_FALSE
    return spec.compile()


def torques(runs: int, steps: int, nv: int, dt: float, seed: int, amplitude: float):
    """The documented open-loop torque sequence, (runs, steps, nv)."""
    k = np.arange(steps, dtype=np.float64)[None, :, None]
    r = np.arange(runs, dtype=np.float64)[:, None, None]
    i = np.arange(nv, dtype=np.float64)[None, None, :]
    return amplitude * np.sin((1.0 + i) * k * dt + 0.5 * r + 0.3 * i + 0.1 * seed)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--urdf", required=True)
    p.add_argument("--dt", type=float, default=1e-3)
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--runs", type=int, default=16)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--amplitude", type=float, default=1.0)
    p.add_argument("--repeats", type=int, default=5)
    a = p.parse_args(argv)
    if not (a.dt > 0 and np.isfinite(a.dt)):
        p.error(f"--dt {a.dt}: must be finite and > 0")
    for name in ("steps", "runs", "repeats"):
        if getattr(a, name) < 1:
            p.error(f"--{name} {getattr(a, name)}: must be ≥ 1")
    try:
        import mujoco
        from mujoco import rollout
    except ImportError as e:
        print(f"mujoco_rollout.py: MuJoCo is not installed ({e})", file=sys.stderr)
        return 2
    try:
        model = build_model(a.urdf, a.dt)
    except (OSError, ET.ParseError, ValueError) as e:
        print(f"mujoco_rollout.py: cannot load {a.urdf}: {e}", file=sys.stderr)
        return 2
    if model.nu != model.nv:
        print(
            f"mujoco_rollout.py: {a.urdf}: {model.nu} motors for nv = {model.nv}",
            file=sys.stderr,
        )
        return 2
    data = mujoco.MjData(model)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    mujoco.mj_resetData(model, data)
    x0 = np.empty(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, x0, spec)
    x0 = np.tile(x0, (a.runs, 1))
    ctrl = torques(a.runs, a.steps, model.nv, a.dt, a.seed, a.amplitude)
    state = np.empty((a.runs, a.steps, x0.shape[1]))
    sensordata = np.empty((a.runs, a.steps, model.nsensordata))
    kw = dict(state=state, sensordata=sensordata, nstep=a.steps)
    rollout.rollout(model, data, x0, ctrl, **kw)
    seconds = []
    for _ in range(a.repeats):
        t0 = time.perf_counter()
        rollout.rollout(model, data, x0, ctrl, **kw)
        seconds.append(time.perf_counter() - t0)
    if not np.all(np.isfinite(state[:, -1, :])):
        print("mujoco_rollout.py: the rollout diverged", file=sys.stderr)
        return 1
    out = {
        "plant_steps_per_s": a.runs * a.steps / min(seconds),
        "per_core": True,
        "nthread": 1,
        "mujoco_version": mujoco.__version__,
        "urdf": a.urdf,
        "dt": a.dt,
        "steps": a.steps,
        "runs": a.runs,
        "nv": int(model.nv),
        "integrator": "RK4",
        "seconds": seconds,
    }
    json.dump(out, sys.stdout)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
