"""``python -m neurobarrier sweep SCENARIO.toml --seeds N [--vary KEY=V1,V2,…]… [--backend ray]``.

The same arguments as ``cargo xtask sweep`` (``--first-seed``, ``--duration``,
``--out``, ``--max-runs``, ``--resume``, ``--jobs``), plus the Ray backend's
``--backend``, ``--address``, ``--batch-size`` and ``--max-retries``, so that a
cluster job needs no Python code. Prints ``summary.md`` on stdout and one line
of totals on stderr; exits 1 with the error's message on failure, 130 on
Ctrl-C (the finished runs are journaled: rerun with ``--resume``).
"""

from __future__ import annotations

import argparse
import sys
from typing import List, Optional

from . import NeurobarrierError
from ._sweep import DEFAULT_MAX_RUNS, sweep


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m neurobarrier", description="neurobarrier from the shell.")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser(
        "sweep",
        help="Monte Carlo over noise seeds and scenario values, on this machine or on Ray.",
        description="Monte Carlo over noise seeds and scenario values (as cargo xtask sweep), on this machine or on Ray.",
    )
    s.add_argument("scenario", help="the scenario file (TOML, docs/scenario-format.md)")
    s.add_argument("--seeds", type=int, required=True, help="number of noise seeds per value combination (>= 1)")
    s.add_argument("--first-seed", type=int, default=None, help="first seed; default: the scenario's seed")
    s.add_argument(
        "--vary",
        action="append",
        default=[],
        metavar="KEY=V1,V2,...",
        help="a dotted key path into the scenario TOML and its values (e.g. disturbance.noise_sigma=0,0.1,0.5); repeat for a Cartesian product",
    )
    s.add_argument("--duration", type=float, default=None, help="override the scenario's duration (s) in every run")
    s.add_argument("--out", default=None, help="output directory; default out/sweep/<scenario name>")
    s.add_argument("--max-runs", type=int, default=DEFAULT_MAX_RUNS, help="largest number of runs (combinations x seeds) accepted")
    s.add_argument("--resume", action="store_true", help="skip the runs already in the output folder's journal.jsonl")
    s.add_argument("--jobs", type=int, default=None, help="worker threads of the local backend; default one per core")
    s.add_argument("--backend", choices=["local", "ray"], default="local", help="local (rayon, this process) or ray")
    s.add_argument("--address", default=None, help="Ray cluster address; default RAY_ADDRESS, else a new local Ray")
    s.add_argument("--batch-size", type=int, default=None, help="runs per Ray task; default automatic")
    s.add_argument("--max-retries", type=int, default=3, help="times Ray reruns a task whose worker died")
    return p


def main(argv: Optional[List[str]] = None) -> int:
    """Runs the command line ``argv`` (default ``sys.argv[1:]``); returns the exit status."""
    a = _parser().parse_args(argv)
    try:
        r = sweep(
            a.scenario,
            a.seeds,
            a.vary,
            first_seed=a.first_seed,
            duration=a.duration,
            out=a.out,
            max_runs=a.max_runs,
            backend=a.backend,
            address=a.address,
            batch_size=a.batch_size,
            max_retries=a.max_retries,
            resume=a.resume,
            jobs=a.jobs,
            progress=sys.stderr.isatty(),
        )
    except (NeurobarrierError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("interrupted: the finished runs are in the journal; rerun with --resume", file=sys.stderr)
        return 130
    sys.stdout.write(r["markdown"])
    print(
        f"sweep ({a.backend}): {len(r['records'])} runs in {r['wall_s']:.1f} s; wrote {r['out']}/summary.{{md,json}}, runs.csv, sweep.{{png,svg}}, journal.jsonl",
        file=sys.stderr,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
