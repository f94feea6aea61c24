#!/usr/bin/env python3
"""Compare two metrics.json files of `cargo xtask reproduce-paper` numerically.

Usage: compare_metrics.py BEFORE.json AFTER.json [--rel 1e-9] [--skip KEY ...]

Walks both JSON trees in parallel; every pair of numbers must agree within
`rel` relative (|a - b| <= rel * max(|a|, |b|), exact for zeros), strings and
booleans must be equal, and the shapes must match. Keys named in --skip (by
default the wall-clock ones: step_time_ns_*, wall_s, rtf) are not compared.
Prints the largest relative difference and the path where it occurs; exits 1
on any violation.
"""
import json
import sys

DEFAULT_SKIP = ("step_time_ns", "wall", "rtf", "elapsed")


def walk(a, b, path, rel, skip, out):
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            out["errors"].append(f"{path}: keys differ: {sorted(set(a) ^ set(b))}")
        for k in sorted(set(a) & set(b)):
            if any(s in k for s in skip):
                continue
            walk(a[k], b[k], f"{path}.{k}", rel, skip, out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out["errors"].append(f"{path}: lengths {len(a)} vs {len(b)}")
        for i, (x, y) in enumerate(zip(a, b)):
            walk(x, y, f"{path}[{i}]", rel, skip, out)
    elif isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or a is None:
        if a != b:
            out["errors"].append(f"{path}: {a!r} vs {b!r}")
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)):
        out["numbers"] += 1
        scale = max(abs(a), abs(b))
        d = 0.0 if scale == 0 else abs(a - b) / scale
        if d > out["max"][0]:
            out["max"] = (d, path, a, b)
        if d > rel:
            out["errors"].append(f"{path}: {a!r} vs {b!r} (relative {d:.3e})")
    else:
        out["errors"].append(f"{path}: types {type(a).__name__} vs {type(b).__name__}")


def main(argv):
    args = argv[1:]
    rel = 1e-9
    skip = list(DEFAULT_SKIP)
    if "--rel" in args:
        i = args.index("--rel")
        rel = float(args[i + 1])
        del args[i : i + 2]
    if "--skip" in args:
        i = args.index("--skip")
        skip += args[i + 1 :]
        args = args[:i]
    if len(args) != 2:
        print(__doc__)
        return 2
    with open(args[0]) as f:
        a = json.load(f)
    with open(args[1]) as f:
        b = json.load(f)
    out = {"errors": [], "numbers": 0, "max": (0.0, "", None, None)}
    walk(a, b, "$", rel, skip, out)
    d, p, x, y = out["max"]
    print(f"{out['numbers']} numbers compared; largest relative difference {d:.3e} at {p} ({x!r} vs {y!r})")
    for e in out["errors"]:
        print("VIOLATION", e)
    return 1 if out["errors"] else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
