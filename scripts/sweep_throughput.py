"""Throughput of the sweep backends on this machine (docs/sweeps.md).

Runs the same sweep (the paper's 2-link arm, SEEDS seeds x 2 noise levels of
DURATION s each, the release wheel) on the local backend (rayon, 2 threads)
and on a local Ray of 2 CPUs with several batch sizes, and prints runs/s and
Ray's overhead per run, (1/ray − 1/local) x CPUs, i.e. the CPU-seconds Ray adds
to each run. Every Ray result is checked equal to the local one.

    python scripts/sweep_throughput.py [--seeds 32] [--duration 30] [--repeat 2]

Timing depends on the machine's load: report the load average with the numbers.
"""

import argparse
import os
import pathlib
import tempfile
import time

import ray

import neurobarrier as nb

ROOT = pathlib.Path(__file__).resolve().parents[1]
PAPER = ROOT / "models/xia2019-2link/paper-dcrbf.toml"


def strip(records):
    return [(r["combo"], r["seed"], r["status"], {k: v for k, v in (r["metrics"] or {}).items() if k != "real_time_factor"}) for r in records]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=32)
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--repeat", type=int, default=2, help="best of N per configuration")
    ap.add_argument("--batches", default="1,4,16,auto")
    args = ap.parse_args()
    vary = ["disturbance.noise_sigma=0.1,1"]
    n = 2 * args.seeds
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="nb-throughput-"))
    print(f"load average at start: {os.getloadavg()}")

    def timed(**kw):
        best, r = float("inf"), None
        for k in range(args.repeat):
            t0 = time.perf_counter()
            r = nb.sweep(PAPER, args.seeds, vary, duration=args.duration, out=tmp / f"s{k}", **kw)
            best = min(best, time.perf_counter() - t0)
        return best, r

    t_local, ref = timed(backend="local", jobs=2)
    print(f"local (rayon, 2 threads): {n} runs in {t_local:.2f} s = {n / t_local:.1f} runs/s")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    # warm the workers (process start, package import, plan build) once
    nb.sweep(PAPER, 2, vary, duration=0.1, out=tmp / "warm", backend="ray")
    for b in args.batches.split(","):
        bs = None if b == "auto" else int(b)
        t, r = timed(backend="ray", batch_size=bs)
        assert strip(r["records"]) == strip(ref["records"]), "ray results differ from local"
        shown = f"auto ({nb._sweep.auto_batch_size(n, 2)})" if bs is None else str(bs)
        overhead = (t - t_local) / n * 2
        print(f"ray, batch {shown:>8}: {n} runs in {t:.2f} s = {n / t:.1f} runs/s; "
              f"overhead {overhead * 1e3:+.1f} ms CPU per run ({n / (bs or nb._sweep.auto_batch_size(n, 2)):.0f} tasks)")
    ray.shutdown()
    print(f"load average at end: {os.getloadavg()}")


if __name__ == "__main__":
    main()
