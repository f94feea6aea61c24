"""The project's controllers as baseline policies of ``neurobarrier.gym``, scored
with safe-control-gym's metrics.

Each controller runs in residual mode with a zero action (so the policy *is*
the scenario's controller), for ``--episodes`` episodes per task whose
initial positions are drawn uniformly ±``--init-noise`` rad around the
scenario's (the environment's ``init_noise``, seeded 0, 1, …), each
``--duration`` s long. Per episode, the RMSE is ``sqrt(mean_t ‖q − x_d‖²)``
over the steps it ran; over the episodes the script reports, as
safe-control-gym does for its tracking tasks:

- **average RMSE** and **worst-case RMSE** (CVaR at 20 %: the mean of the
  worst fifth of the episodes' RMSEs);
- **failure rate**: the fraction of episodes that terminated (barrier reached,
  a refused sample or a non-finite state);
- **constraint violations per episode**: the steps with a joint at or past its
  barrier (the episode terminates at the first, so this is at most 1), and
  the **mean cost** per step (Safety-Gymnasium's barrier-proximity cost).

The task set: the paper's 2-link arm and the Panda, nominal and under barrier
stress: on the 2-link arm the reference, initial state and tip force of
``barrier-disturbance.toml`` (a push toward the barrier), on the Panda a
constant 30 N force along z at the flange. Every controller keeps the gains
of its shipped scenario (``paper-dcrbf``, ``slotine-li``, ``leaky-integral``,
``constant-regressor``; ``panda-iblf-dcrbf``, ``panda-slotine-li``) in every
task, so a row is that controller as shipped, not tuned for the task.

    python examples/python/gym_baselines.py [--episodes 10] [--duration 5] [--out DIR]

Writes ``gym-baselines.md`` and ``gym-baselines.json`` (atomically) to
``--out`` (default: the current directory) and prints the table.
"""

import argparse
import copy
import json
import math
import os
import pathlib
import tempfile

import numpy as np

import neurobarrier as nb
import neurobarrier.gym as nbgym


def load(name):
    return nb.load_scenario(nb.models.path(name))


def with_controller(base, donor):
    """``base`` with ``donor``'s ``[controller]`` and ``[network]`` (and its
    integrator's weight scheme), keeping ``base``'s barrier."""
    d = copy.deepcopy(base)
    d["controller"] = copy.deepcopy(donor["controller"])
    d["network"] = copy.deepcopy(donor.get("network", {"kind": "none"}))
    if "k_a" in base.get("controller", {}):
        d["controller"]["k_a"] = base["controller"]["k_a"]
    return d


def panda_stress(d):
    """The Panda under a constant 30 N force along z at the flange (the
    offset of the scenario's z force set to 30 N, as the comparison study's
    barrier-stress condition does), gains as shipped."""
    d = copy.deepcopy(d)
    for f in d["disturbance"]["force"]:
        if f["axis"] == "z":
            f["offset"] = 30.0
    return d


def tasks():
    two = load("xia2019-2link/paper-dcrbf.toml")
    stress = load("xia2019-2link/barrier-disturbance.toml")
    panda = load("panda/panda-iblf-dcrbf.toml")
    donors_2 = {
        "iBLF + DCRBF": two,
        "Slotine–Li": load("xia2019-2link/slotine-li.toml"),
        "backstepping + leaky integral": load("xia2019-2link/leaky-integral.toml"),
        "iBLF + constant regressor": load("xia2019-2link/constant-regressor.toml"),
    }
    donors_p = {
        "iBLF + DCRBF": panda,
        "Slotine–Li": load("panda/panda-slotine-li.toml"),
    }
    out = []
    for name, donor in donors_2.items():
        out.append(("2-link", "nominal", name, with_controller(two, donor)))
        s = with_controller(stress, donor)
        out.append(("2-link", "barrier stress", name, s))
    for name, donor in donors_p.items():
        out.append(("panda", "nominal", name, with_controller(panda, donor)))
        out.append(("panda", "barrier stress", name, panda_stress(with_controller(panda, donor))))
    return out


def evaluate(scenario, episodes, duration, init_noise):
    d = copy.deepcopy(scenario)
    d["duration"] = duration
    env = nbgym.NeuroBarrierEnv(d, action="residual", init_noise=init_noise)
    zero = np.zeros(env.n)
    rmse, failed, violations, costs = [], 0, [], []
    for ep in range(episodes):
        obs, _ = env.reset(seed=ep)
        se, steps, viol, cost = 0.0, 0, 0, 0.0
        while True:
            obs, reward, term, trunc, info = env.step(zero)
            se += -reward
            steps += 1
            viol += int(info["violation"])
            cost += info["cost"]
            if term or trunc:
                break
        failed += int(term)
        rmse.append(math.sqrt(se / steps))
        violations.append(viol)
        costs.append(cost / steps)
    r = np.sort(np.array(rmse))[::-1]
    worst = r[: max(1, int(math.ceil(0.2 * len(r))))]
    return {
        "episodes": episodes,
        "average_rmse": float(np.mean(rmse)),
        "cvar20_rmse": float(np.mean(worst)),
        "failure_rate": failed / episodes,
        "violations_per_episode": float(np.mean(violations)),
        "mean_cost_per_step": float(np.mean(costs)),
    }


def write_atomic(path, text):
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    # the example tests shorten it through the environment
    ap.add_argument("--episodes", type=int, default=int(os.environ.get("NEUROBARRIER_EXAMPLE_SEEDS", "10")))
    ap.add_argument("--duration", type=float, default=float(os.environ.get("NEUROBARRIER_EXAMPLE_DURATION", "5.0")))
    ap.add_argument("--init-noise", type=float, default=0.05)
    ap.add_argument("--out", default=".")
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for robot, task, ctrl, scenario in tasks():
        m = evaluate(scenario, a.episodes, a.duration, a.init_noise)
        rows.append({"robot": robot, "task": task, "controller": ctrl, **m})
        print(f"{robot:7s} {task:15s} {ctrl:32s} RMSE {m['average_rmse']:.3g} CVaR {m['cvar20_rmse']:.3g} "
              f"fail {m['failure_rate']:.2f} viol {m['violations_per_episode']:.2f}", flush=True)
    head = ("| robot | task | controller | average RMSE (rad) | worst-case RMSE, CVaR 20 % (rad) | failure rate "
            "| violations / episode | mean cost / step |\n|---|---|---|---:|---:|---:|---:|---:|\n")
    body = "".join(
        f"| {r['robot']} | {r['task']} | {r['controller']} | {r['average_rmse']:.3g} | {r['cvar20_rmse']:.3g} | "
        f"{r['failure_rate']:.2f} | {r['violations_per_episode']:.2f} | {r['mean_cost_per_step']:.3g} |\n"
        for r in rows
    )
    setup = (f"{a.episodes} episodes of {a.duration} s per row, initial positions ±{a.init_noise} rad "
             f"(seeds 0–{a.episodes - 1}), zero residual (the controller itself); neurobarrier {nb.__version__}.\n\n")
    write_atomic(out / "gym-baselines.md", setup + head + body)
    prov = {"version": nb.__version__, "episodes": a.episodes, "duration": a.duration, "init_noise": a.init_noise}
    write_atomic(out / "gym-baselines.json", json.dumps({"provenance": prov, "rows": rows}, indent=1))
    print(setup + head + body)
    print(f"gym baselines: {len(rows)} rows, wrote {out / 'gym-baselines.md'} and .json")


if __name__ == "__main__":
    main()
