"""Throughput of the sweep backends on this machine (docs/sweeps.md).

Runs the same sweep (the paper's 2-link arm, SEEDS seeds x 2 noise levels of
DURATION s each, the release wheel) on the local backend (rayon, 2 threads)
and on a local Ray of 2 CPUs with several batch sizes, and prints, per
configuration, runs per wall-clock second and the CPU time of this process
tree (driver, Ray's GCS and raylet, the workers; from /proc) per run: the
CPU-time difference to the local backend is Ray's overhead per run, and it
does not depend on how busy the machine is, unlike the wall time. Every Ray
result is checked equal to the local one.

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


def tree_cpu():
    """CPU seconds (user + system) of this process and all its descendants (Linux /proc)."""
    tick = os.sysconf("SC_CLK_TCK")
    parent, cpu = {}, {}
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        parent[int(d)] = int(fields[1])
        cpu[int(d)] = (int(fields[11]) + int(fields[12])) / tick
    me, total = os.getpid(), 0.0
    for pid in cpu:
        p = pid
        while p > 1 and p != me:
            p = parent.get(p, 0)
        if p == me:
            total += cpu[pid]
    return total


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
        best, cpu, r = float("inf"), float("inf"), None
        for k in range(args.repeat):
            c0, t0 = tree_cpu(), time.perf_counter()
            r = nb.sweep(PAPER, args.seeds, vary, duration=args.duration, out=tmp / f"s{k}", **kw)
            best = min(best, time.perf_counter() - t0)
            cpu = min(cpu, tree_cpu() - c0)
        return best, cpu, r

    t_local, c_local, ref = timed(backend="local", jobs=2)
    print(f"local (rayon, 2 threads): {n} runs in {t_local:.2f} s = {n / t_local:.1f} runs/s; "
          f"{c_local / n * 1e3:.1f} ms CPU per run")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    # warm the workers (process start, package import, plan build) once
    nb.sweep(PAPER, 2, vary, duration=0.1, out=tmp / "warm", backend="ray")
    for b in args.batches.split(","):
        bs = None if b == "auto" else int(b)
        t, c, r = timed(backend="ray", batch_size=bs)
        assert strip(r["records"]) == strip(ref["records"]), "ray results differ from local"
        size = bs or nb._sweep.auto_batch_size(n, 2)
        shown = f"auto ({size})" if bs is None else str(bs)
        tasks = -(-n // size)
        print(f"ray, batch {shown:>8}: {n} runs in {t:.2f} s = {n / t:.1f} runs/s; {c / n * 1e3:.1f} ms CPU per run, "
              f"overhead {(c - c_local) / n * 1e3:+.1f} ms per run = {(c - c_local) / tasks * 1e3:+.1f} ms per task ({tasks} tasks)")
    ray.shutdown()
    print(f"load average at end: {os.getloadavg()}")


if __name__ == "__main__":
    main()
