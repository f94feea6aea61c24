#!/usr/bin/env python3
"""End-to-end check of `cargo xtask dynamics` against the Pinocchio goldens.

For every crates/robot-model/tests/data/golden_*.json it writes the golden
states as the command's input ({"q","qd","qdd","tau"}), runs
`cargo xtask dynamics --urdf <its URDF> [--lock J=POS]... --states <file>`,
and compares the five outputs with Pinocchio's to 1e-9 relative. Also checks
that a malformed states file fails with a non-zero exit and empty stdout.

Run from the workspace root: python3 scripts/check_dynamics_cli.py
"""

import json
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
DATA = ROOT / "crates" / "robot-model" / "tests" / "data"


def run(urdf, locks, states_path):
    cmd = ["cargo", "xtask", "dynamics", "--urdf", str(ROOT / urdf), "--states", str(states_path)]
    for j, p in locks:
        cmd += ["--lock", f"{j}={p!r}"]
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)


def close(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return a.shape == b.shape and np.max(np.abs(a - b)) <= 1e-9 * max(np.max(np.abs(b)), 1e-3)


def main():
    ok = True
    with tempfile.TemporaryDirectory() as tmp:
        for golden in sorted(DATA.glob("golden_*.json")):
            g = json.loads(golden.read_text())
            states = [{"q": s["q"], "qd": s["v"], "qdd": s["a"], "tau": s["tau"]} for s in g["states"]]
            path = pathlib.Path(tmp) / f"{g['case']}.json"
            path.write_text(json.dumps(states))
            r = run(g["urdf"], g["locks"], path)
            if r.returncode != 0:
                print(f"FAIL {g['case']}: exit {r.returncode}: {r.stderr.strip()}")
                ok = False
                continue
            out = json.loads(r.stdout)
            bad = [] if out["joints"] == g["joint_names"] else ["joints"]
            for s, ref in zip(out["states"], g["states"]):
                for key in ["mass_matrix", "nonlinear_effects", "gravity", "inverse_dynamics", "forward_dynamics"]:
                    if not close(s[key], ref[key]):
                        bad.append(key)
            print(("FAIL " if bad else "ok   ") + f"{g['case']}: {len(out['states'])} states, {len(out['joints'])} joints {sorted(set(bad))}")
            ok &= not bad
        bad_file = pathlib.Path(tmp) / "bad.json"
        bad_file.write_text('[{"q":[0,0],"qd":[0],"qdd":[0,0],"tau":[0,0]}]')
        r = run("models/xia2019-2link/xia2019-2link.urdf", [], bad_file)
        good_error = r.returncode != 0 and r.stdout == "" and "state 0" in r.stderr and "qd" in r.stderr
        print(("ok   " if good_error else "FAIL ") + f"malformed input: exit {r.returncode}, stderr: {r.stderr.strip()}")
        ok &= good_error
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
