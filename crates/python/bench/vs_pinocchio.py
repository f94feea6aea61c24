"""neurobarrier against Pinocchio from Python, measured side by side in one run.

For each robot (the Panda, the vendored UR5 and, when example-robot-data is
installed, the UR10 of that collection): the median time per state of

- single calls, a Python loop over N states: ``m.rnea(q, v, a)`` against
  ``pin.rnea(model, data, q, v, a)``, and the same for ``crba``, ``aba`` and
  ``frame_jacobian`` (LOCAL_WORLD_ALIGNED, the last link);
- batched calls: ``m.rnea(Q, V, A)`` with ``(N, nv)`` arrays (GIL released,
  rows spread over the threads), against the Python loop of Pinocchio calls.

Both libraries get the same states (Pinocchio's in its own order and (cos, sin)
form, through ``neurobarrier.pinocchio.Layout``, converted before timing).
Reported in µs per state, medians of ``--repeats`` rounds in which the two
libraries (and the batched call) run one after the other, so a change of the
machine's load falls on both; the loop ratio is the median of the rounds'
ratios, and the ratios are what to compare.

    python crates/python/bench/vs_pinocchio.py [--states 2000] [--repeats 7] [--json FILE]
"""

import argparse
import json
import pathlib
import statistics
import sys
import time
import warnings

import numpy as np
import pinocchio as pin

import neurobarrier as nb
from neurobarrier.pinocchio import Layout

ROOT = pathlib.Path(__file__).resolve().parents[3]


def robots():
    yield "panda", nb.models.path("panda/panda.urdf")
    yield "ur5", ROOT / "models" / "vendor" / "ur5_robot.urdf"
    for p in map(pathlib.Path, sys.path):
        f = p / "cmeel.prefix" / "share" / "example-robot-data" / "robots" / "ur_description" / "urdf" / "ur10_robot.urdf"
        if f.is_file():
            yield "ur10", f
            return


def median_us(fn, n_states, repeats):
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        ts.append((time.perf_counter() - t0) / n_states * 1e6)
    return statistics.median(ts)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--states", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    rows = []
    for name, urdf in robots():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            m = nb.Model.from_urdf(urdf)
        pm = pin.buildModelFromUrdf(str(urdf))
        pd = pm.createData()
        L = Layout(m)
        rng = np.random.default_rng(0)
        N = a.states
        Q, V, A = (rng.uniform(-1, 1, (N, m.nv)) for _ in range(3))
        Qp, Vp, Ap = L.q_to_pinocchio(Q), L.v_to_pinocchio(V), L.v_to_pinocchio(A)
        link = m.link_names[-1]
        fid = pm.getFrameId(link)
        lwa = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        res = {"robot": name, "nv": m.nv, "states": N}
        calls = {
            "rnea": (
                lambda: [m.rnea(Q[k], V[k], A[k]) for k in range(N)],
                lambda: [pin.rnea(pm, pd, Qp[k], Vp[k], Ap[k]) for k in range(N)],
                lambda: m.rnea(Q, V, A),
            ),
            "crba": (
                lambda: [m.crba(Q[k]) for k in range(N)],
                lambda: [pin.crba(pm, pd, Qp[k]) for k in range(N)],
                lambda: m.crba(Q),
            ),
            "aba": (
                lambda: [m.aba(Q[k], V[k], A[k]) for k in range(N)],
                lambda: [pin.aba(pm, pd, Qp[k], Vp[k], Ap[k]) for k in range(N)],
                lambda: m.aba(Q, V, A),
            ),
            "jacobian": (
                lambda: [m.frame_jacobian(Q[k], link) for k in range(N)],
                lambda: [pin.computeFrameJacobian(pm, pd, Qp[k], fid, lwa) for k in range(N)],
                None,
            ),
        }
        for call, (ours, theirs, batch) in calls.items():
            # interleaved rounds (ours, Pinocchio's, batched), so that a change
            # of the machine's load falls on both sides; the ratio is the
            # median of the rounds' ratios
            t_o, t_p, t_b, ratios = [], [], [], []
            for _ in range(a.repeats):
                t_o.append(median_us(ours, N, 1))
                t_p.append(median_us(theirs, N, 1))
                ratios.append(t_p[-1] / t_o[-1])
                if batch is not None:
                    t_b.append(median_us(batch, N, 1))
            res[f"{call}_loop"] = statistics.median(t_o)
            res[f"pin_{call}_loop"] = statistics.median(t_p)
            res[f"{call}_loop_ratio"] = statistics.median(ratios)
            if batch is not None:
                res[f"{call}_batch"] = statistics.median(t_b)
        rows.append(res)
    head = "| robot | nv | call | neurobarrier loop (µs) | neurobarrier batched (µs) | Pinocchio loop (µs) | loop ratio | batched ratio |"
    print(head)
    print("|---|---:|---|---:|---:|---:|---:|---:|")
    for r in rows:
        for call in ("rnea", "crba", "aba", "jacobian"):
            ours, p = r[f"{call}_loop"], r[f"pin_{call}_loop"]
            b = r.get(f"{call}_batch")
            bt = f"{b:.3f}" if b is not None else "—"
            br = f"{p / b:.1f}×" if b is not None else "—"
            lr = r[f"{call}_loop_ratio"]
            print(f"| {r['robot']} | {r['nv']} | {call} | {ours:.3f} | {bt} | {p:.3f} | {lr:.2f}× | {br} |")
    print(
        f"(ratios: Pinocchio's time over neurobarrier's, > 1 = neurobarrier faster; {a.states} states; "
        f"medians of {a.repeats} interleaved rounds, the loop ratio the median of the rounds' ratios)"
    )
    if a.json:
        pathlib.Path(a.json).write_text(json.dumps(rows, indent=2) + "\n")


if __name__ == "__main__":
    main()
