"""Cost of one Python `compute` + `adapt` call, next to the Rust criterion bench.

The setup mirrors crates/control/benches/step.rs (`control_step/iblf_dcrbf/n`):
k1 = 10, k2 = 20, ka = 2 per joint, DCRBF with levels (-1, 1), d = 4, Δ = √2,
Q = 10·I, θ = 0.1, Ŵ(0) = 0.01, the same inputs, dt = 1 ms. Two Python forms
are timed: with `out=` (no new array per call) and returning a new array.
Reported: the median over `--repeats` timeit runs of `--number` calls, in µs
per call. Compare with `cargo bench -p neurobarrier-control --bench step`.

    python crates/python/bench/call_cost.py [--number 20000] [--repeats 15]
"""

import argparse
import statistics
import timeit

import numpy as np

import neurobarrier as nb


def setup(n):
    c = nb.IblfController(np.full(n, 10.0), np.full(n, 20.0), np.full(n, 2.0), nb.Dcrbf(n), q=10.0, theta=0.1, initial_weight=0.01)
    i = np.arange(n, dtype=float)
    xd = 0.5 * np.sin(i)
    args = (xd + 0.01, 0.1 * np.cos(i), xd, 0.5 * np.cos(i), -xd)
    return c, args, np.empty(n)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--number", type=int, default=20000)
    ap.add_argument("--repeats", type=int, default=15)
    a = ap.parse_args()
    for n in (2, 7):
        c, args, out = setup(n)
        forms = {
            "compute(..., out=tau) + adapt": lambda: (c.compute(*args, out=out), c.adapt(1e-3)),
            "tau = compute(...) + adapt": lambda: (c.compute(*args), c.adapt(1e-3)),
        }
        for name, f in forms.items():
            runs = timeit.repeat(f, number=a.number, repeat=a.repeats)
            us = [r / a.number * 1e6 for r in runs]
            print(f"n = {n}: {name:32s} median {statistics.median(us):.3f} µs, min {min(us):.3f} µs per call")


if __name__ == "__main__":
    main()
