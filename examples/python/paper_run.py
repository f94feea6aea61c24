"""The paper's Section 4 run (2-link arm, iBLF + DCRBF, 32 nodes) from Python.

Runs models/xia2019-2link/paper-dcrbf.toml through neurobarrier.simulate,
prints the metrics of the 5-30 s window and plots e_i(t) with the tracking
error's distance to the barrier, k_a - |x1_i|, into paper_run.png (matplotlib
optional: without it the plot is skipped with a message).

    python examples/python/paper_run.py [--duration SECONDS] [--out FILE.png]

The environment variable NEUROBARRIER_EXAMPLE_DURATION overrides the
scenario's 30 s as --duration does (the tests use it to keep runs short).
"""

import argparse
import os
import pathlib

import numpy as np

import neurobarrier as nb

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=os.environ.get("NEUROBARRIER_EXAMPLE_DURATION"))
    ap.add_argument("--out", default="paper_run.png")
    args = ap.parse_args()

    scenario = nb.load_scenario(ROOT / "models/xia2019-2link/paper-dcrbf.toml")
    if args.duration is not None:
        scenario["duration"] = float(args.duration)
        scenario["output"]["metrics_window"] = [0.0, float(args.duration)]
    r = nb.simulate(scenario)
    m = r.metrics
    print(f"outcome: {r.outcome['kind']}, {m['nodes']} nodes, {m['samples']} samples")
    print(f"RMS e over {m['window']} s (rad): {np.round(m['rms_e_window'], 5).tolist()}")
    print(f"max |e| (rad): {np.round(m['max_abs_e_window'], 5).tolist()}")
    print(f"min k_a - |x1| (rad): {np.round(m['min_barrier_margin'], 4).tolist()}, violations: {m['violations']}")

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: skipping the plot (pip install matplotlib)")
        return
    t, ka = r.trace["t"], np.array(m["ka"])
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    for i in range(2):
        axes[0, i].plot(t, r.trace["x1"][:, i], label=f"$x_{{1,{i + 1}}}$")
        axes[0, i].plot(t, r.trace["xd"][:, i], "--", label=f"$x_{{d,{i + 1}}}$")
        for s in (1, -1):
            axes[0, i].axhline(s * ka[i], color="r", lw=0.8)
        axes[0, i].set_ylabel("rad")
        axes[0, i].legend(loc="upper right")
        axes[1, i].plot(t, r.trace["e"][:, i], label=f"$e_{i + 1}$")
        axes[1, i].set_xlabel("t (s)")
        axes[1, i].set_ylabel("rad")
        axes[1, i].legend(loc="upper right")
    fig.suptitle("iBLF + DCRBF (Xia et al. 2019, Fig. 4): barrier $\\pm k_a$ in red")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
