#!/usr/bin/env python3
"""Environment steps per second of neurobarrier.gym's vector environment
from Python (issue 27's target: >= 1e6 steps/s for the 2-link arm on 2
cores; `cargo xtask bench-batch` runs this script).

Usage:
    python vecenv_rate.py [--num-envs 1024] [--seconds 2.0] [--mode torque|residual]
                          [--scenario xia2019-2link/paper-dcrbf.toml] [--repeats 3]

Prints one JSON object on stdout:
    {"steps_per_s": float,        # median over the repeats of num_envs * steps / wall time
     "repeats": [float, ...],     # every repeat's steps/s
     "num_envs": int, "threads": int, "mode": str, "scenario": str,
     "fallback_reason": str | null, "package_version": str,
     "seconds": float}

What is timed: `NeuroBarrierVectorEnv(num_envs, scenario, action=mode)`,
`reset(seed=1)`, then `step(actions)` with a zero action array of shape
(num_envs, n) (in torque mode the arm falls to its barrier quickly, so
episodes end and are autoreset often; in residual mode a zero action is the
scenario's own controller) for at least `seconds` of wall time per repeat,
the whole Python call (argument checks, the Rust step with the GIL released,
the NumPy outputs) included. `threads` is rayon's thread count (the
RAYON_NUM_THREADS environment variable, else the number of CPUs).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--num-envs", type=int, default=1024)
    ap.add_argument("--seconds", type=float, default=2.0)
    ap.add_argument("--mode", choices=["torque", "residual"], default="torque")
    ap.add_argument("--scenario", default="xia2019-2link/paper-dcrbf.toml")
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    if a.num_envs < 1 or a.seconds <= 0 or a.repeats < 1:
        print("vecenv_rate.py: --num-envs, --seconds and --repeats must be positive", file=sys.stderr)
        return 2
    import numpy as np

    import neurobarrier
    import neurobarrier.gym as nbgym

    v = nbgym.NeuroBarrierVectorEnv(num_envs=a.num_envs, scenario=a.scenario, action=a.mode)
    actions = np.zeros((a.num_envs, v.n))
    rates = []
    for r in range(a.repeats):
        v.reset(seed=1 + r)
        for _ in range(3):  # warm-up
            v.step(actions)
        steps = 0
        t0 = time.perf_counter()
        while True:
            v.step(actions)
            steps += a.num_envs
            dt = time.perf_counter() - t0
            if dt >= a.seconds:
                break
        rates.append(steps / dt)
    threads = int(os.environ.get("RAYON_NUM_THREADS") or 0) or (os.cpu_count() or 1)
    out = {
        "steps_per_s": statistics.median(rates),
        "repeats": rates,
        "num_envs": a.num_envs,
        "threads": threads,
        "mode": a.mode,
        "scenario": a.scenario,
        "fallback_reason": getattr(v._env, "fallback_reason", None),
        "package_version": getattr(neurobarrier, "__version__", "unknown"),
        "seconds": a.seconds,
    }
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
