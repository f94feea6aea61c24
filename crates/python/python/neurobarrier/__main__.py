"""``python -m neurobarrier COMMAND …``: neurobarrier from the shell.

Commands (``python -m neurobarrier COMMAND --help`` for each one's options):

- ``simulate SCENARIO``: one closed-loop run (a TOML file, or the name of a
  shipped scenario such as ``xia2019-2link/paper-dcrbf.toml``); prints the
  outcome and the RMS error per joint, or the whole metrics document with
  ``--json``.
- ``dynamics URDF --states FILE.json``: M, the nonlinear effects, gravity,
  RNEA and forward dynamics at the given states, as ``cargo xtask dynamics``.
- ``sweep SCENARIO --seeds N``: Monte Carlo over seeds and values, on this
  machine or on Ray (as ``cargo xtask sweep``).
- ``compare``: the controller comparison study (as ``cargo xtask compare``).
- ``reproduce-paper``: the paper's runs and figures (as ``cargo xtask
  reproduce-paper``).
- ``models``: the shipped robots and scenarios (``neurobarrier.models``).

Without a command it prints this help and exits 0; ``--version`` prints the
package's version. A command exits 1 with the error's message on failure
(the message names the file, key or joint), 2 on a usage error, and 130 on
Ctrl-C.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from typing import Any, Dict, List, Optional

from . import NeurobarrierError, __version__, models
from ._sweep import DEFAULT_MAX_RUNS


def _scenario_path(name: str) -> str:
    """A scenario argument: an existing file, else a shipped scenario's name."""
    if os.path.exists(name):
        return name
    try:
        return str(models.path(name))
    except (FileNotFoundError, ValueError):
        raise NeurobarrierError(
            f"scenario: no file {name!r}, and no shipped scenario of that name; "
            f"the shipped ones are: {', '.join(models.names('.toml'))}"
        ) from None


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m neurobarrier",
        description="neurobarrier from the shell: adaptive neural control of manipulators under barrier constraints.",
        epilog="Run 'python -m neurobarrier COMMAND --help' for a command's options.",
    )
    p.add_argument("--version", action="version", version=f"neurobarrier {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    s = sub.add_parser("simulate", help="one closed-loop run of a scenario", description="One closed-loop run of a scenario (docs/scenario-format.md).")
    s.add_argument("scenario", help="a scenario TOML file, or a shipped scenario's name (see 'models')")
    s.add_argument("--duration", type=float, default=None, help="override the scenario's duration (s)")
    s.add_argument("--seed", type=int, default=None, help="override the scenario's noise seed")
    s.add_argument("--json", action="store_true", help="print the outcome and the whole metrics document as JSON")

    d = sub.add_parser(
        "dynamics",
        help="M, nonlinear effects, gravity, RNEA and forward dynamics of a URDF at given states",
        description="Evaluates a URDF's dynamics at the states of a JSON file: an array of objects with q, v, a, tau (one entry per joint each), as cargo xtask dynamics.",
    )
    d.add_argument("urdf", help="the URDF file")
    d.add_argument("--states", required=True, metavar="FILE.json", help="JSON array of {q, v, a, tau}")
    d.add_argument("--lock", action="append", default=[], metavar="JOINT[=POS]", help="lock a joint at a position (rad or m; default 0); repeat for several")
    d.add_argument("--strict-inertia", action="store_true", help="refuse physically suspect inertias instead of warning")

    w = sub.add_parser(
        "sweep",
        help="Monte Carlo over noise seeds and scenario values, on this machine or on Ray",
        description="Monte Carlo over noise seeds and scenario values (as cargo xtask sweep), on this machine or on Ray.",
    )
    w.add_argument("scenario", help="a scenario TOML file, or a shipped scenario's name")
    w.add_argument("--seeds", type=int, required=True, help="number of noise seeds per value combination (>= 1)")
    w.add_argument("--first-seed", type=int, default=None, help="first seed; default: the scenario's seed")
    w.add_argument(
        "--vary",
        action="append",
        default=[],
        metavar="KEY=V1,V2,...",
        help="a dotted key path into the scenario TOML and its values (e.g. disturbance.noise_sigma=0,0.1,0.5); repeat for a Cartesian product",
    )
    w.add_argument("--duration", type=float, default=None, help="override the scenario's duration (s) in every run")
    w.add_argument("--out", default=None, help="output directory; default out/sweep/<scenario name>")
    w.add_argument("--max-runs", type=int, default=DEFAULT_MAX_RUNS, help="largest number of runs (combinations x seeds) accepted")
    w.add_argument("--resume", action="store_true", help="skip the runs already in the output folder's journal.jsonl")
    w.add_argument("--jobs", type=int, default=None, help="worker threads of the local backend; default one per core")
    w.add_argument("--backend", choices=["local", "ray"], default="local", help="local (rayon, this process) or ray")
    w.add_argument("--address", default=None, help="Ray cluster address; default RAY_ADDRESS, else a new local Ray")
    w.add_argument("--batch-size", type=int, default=None, help="runs per Ray task; default automatic")
    w.add_argument("--max-retries", type=int, default=3, help="times Ray reruns a task whose worker died")

    c = sub.add_parser("compare", help="the controller comparison study", description="The controller comparison study (as cargo xtask compare, docs/compare.md).")
    c.add_argument("--out", default="out/compare", help="output directory (replaced as a whole); default out/compare")
    c.add_argument("--models", default=None, help="the models directory; default the shipped models")
    c.add_argument("--engine", choices=["batched", "single"], default="batched", help="batched (default: lane groups of four) or single (one run per task); the metrics are the same")

    r = sub.add_parser("reproduce-paper", help="the paper's runs, figures and report", description="The paper's five runs and the Fig. 6 analysis (as cargo xtask reproduce-paper).")
    r.add_argument("--out", default="out/paper", help="output directory; default out/paper")
    r.add_argument("--seed", type=int, default=None, help="replace every run's noise seed")
    r.add_argument("--jobs", type=int, default=None, help="worker threads; default one per core")

    sub.add_parser("models", help="list the shipped robots and scenarios", description="Lists the files of neurobarrier.models.")
    return p


def _fmt(x: Any) -> str:
    return "null" if x is None else (f"{x:.4g}" if isinstance(x, float) and math.isfinite(x) else str(x))


def _simulate(a: argparse.Namespace) -> int:
    from . import load_scenario, simulate

    path = _scenario_path(a.scenario)
    sc: Dict[str, Any] = load_scenario(path)
    if a.duration is not None:
        sc["duration"] = a.duration
    if a.seed is not None:
        sc["seed"] = a.seed
    r = simulate(sc, base_dir=os.path.dirname(os.path.abspath(path)))
    if a.json:
        json.dump({"scenario": path, "outcome": r.outcome, "metrics": r.metrics}, sys.stdout, indent=2, allow_nan=False, default=str)
        sys.stdout.write("\n")
        return 0 if r.completed else 1
    out = r.outcome
    line = f"outcome: {out.get('kind')}"
    extra = {k: v for k, v in out.items() if k != "kind"}
    if extra:
        line += " (" + ", ".join(f"{k} = {_fmt(v)}" for k, v in extra.items()) + ")"
    print(line)
    for key in ("rms_e", "max_abs_e", "max_abs_tau", "min_barrier_margin", "violations"):
        if key in r.metrics:
            v = r.metrics[key]
            text = ", ".join(_fmt(x) for x in v) if isinstance(v, list) else _fmt(v)
            print(f"{key}: {text}")
    return 0 if r.completed else 1


def _dynamics(a: argparse.Namespace) -> int:
    import numpy as np

    from . import Model

    locks: Dict[str, float] = {}
    for item in a.lock:
        name, _, pos = item.partition("=")
        try:
            locks[name] = float(pos) if pos else 0.0
        except ValueError:
            raise NeurobarrierError(f"--lock {item!r}: the position after '=' is not a number") from None
    m = Model.from_urdf(a.urdf, lock=locks, strict_inertia=a.strict_inertia)
    try:
        with open(a.states, encoding="utf-8") as f:
            states = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        raise NeurobarrierError(f"{a.states}: {e}") from None
    if not isinstance(states, list):
        raise NeurobarrierError(f"{a.states}: expected a JSON array of states, got {type(states).__name__}")
    results: List[Dict[str, Any]] = []
    for i, st in enumerate(states):
        if not isinstance(st, dict) or set(st) != {"q", "v", "a", "tau"}:
            raise NeurobarrierError(f"{a.states}: state {i}: expected an object with exactly q, v, a and tau")
        vals = []
        for k in ("q", "v", "a", "tau"):
            try:
                vals.append(np.asarray(st[k], dtype=np.float64))
            except (TypeError, ValueError) as e:
                # e.g. an object or a string where the numbers go
                raise NeurobarrierError(f"{a.states}: state {i}: {k}: not an array of numbers ({e})") from None
        q, v, acc, tau = vals
        results.append(
            {
                "mass_matrix": m.crba(q).tolist(),
                "nonlinear_effects": m.nonlinear_effects(q, v).tolist(),
                "gravity": m.gravity(q).tolist(),
                "rnea": m.rnea(q, v, acc).tolist(),
                "forward_dynamics": m.aba(q, v, tau).tolist(),
            }
        )
    json.dump({"urdf": a.urdf, "joints": m.joint_names, "states": results}, sys.stdout, indent=2, allow_nan=False)
    sys.stdout.write("\n")
    return 0


def _sweep(a: argparse.Namespace) -> int:
    from ._sweep import sweep

    r = sweep(
        _scenario_path(a.scenario),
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
    sys.stdout.write(r["markdown"])
    print(
        f"sweep ({a.backend}): {len(r['records'])} runs in {r['wall_s']:.1f} s; wrote {r['out']}/summary.{{md,json}}, runs.csv, sweep.{{png,svg}}, journal.jsonl",
        file=sys.stderr,
    )
    return 0


def _compare(a: argparse.Namespace) -> int:
    from . import compare

    r = compare(a.out, models=a.models, engine=a.engine)
    sys.stdout.write(r["markdown"])
    print(f"compare: wrote {r['out']}/{{report.md,metrics.json,compare-*.png,svg}}", file=sys.stderr)
    return 0


def _reproduce(a: argparse.Namespace) -> int:
    from . import reproduce_paper

    r = reproduce_paper(a.out, seed=a.seed, jobs=a.jobs)
    sys.stdout.write(r["table"])
    print(f"reproduce-paper: wrote {r['out']}", file=sys.stderr)
    return 0


def _models(_: argparse.Namespace) -> int:
    print(f"# {models.ROOT}")
    for n in models.names():
        print(n)
    return 0


_COMMANDS = {
    "simulate": _simulate,
    "dynamics": _dynamics,
    "sweep": _sweep,
    "compare": _compare,
    "reproduce-paper": _reproduce,
    "models": _models,
}


def main(argv: Optional[List[str]] = None) -> int:
    """Runs the command line ``argv`` (default ``sys.argv[1:]``); returns the exit status."""
    p = _parser()
    a = p.parse_args(argv)
    if a.command is None:
        p.print_help()
        return 0
    try:
        return _COMMANDS[a.command](a)
    except BrokenPipeError:
        # the reader (e.g. `| head`) went away: nothing left to say to it
        sys.stderr.close()
        return 141
    except (NeurobarrierError, ValueError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        if a.command == "sweep":
            print("interrupted: the finished runs are in the journal; rerun with --resume", file=sys.stderr)
        else:
            print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
