#!/usr/bin/env python3
"""Reference values for crates/stats/tests/stats.rs, computed with scipy.

Run from the repository root (scipy >= 1.11 and numpy in the interpreter):

    python crates/stats/tests/golden/make_golden.py

It writes crates/stats/tests/golden/scipy.json: the datasets themselves and,
per dataset, scipy.stats.ttest_rel, scipy.stats.wilcoxon (exact and
asymptotic, with and without continuity correction), the TOST from two
one-sided scipy.stats.ttest_1samp calls and its (1 - 2 alpha) interval,
Holm-adjusted p-values computed by hand from the closed form, t.cdf / t.sf /
t.ppf and norm.cdf / norm.ppf at fixed points, scipy.stats.bootstrap
(percentile and BCa, many resamples: compared only within Monte Carlo
error, since scipy's resampling stream differs from ours), the BCa
acceleration from its closed form for the mean (a = m3 / (6 sqrt(n) m2^1.5)),
and the exact bootstrap bias correction z0 = Phi^-1(P*(mean* < mean)) of a
6-point sample by enumerating all 6^6 resamples.

The Rust tests read the JSON; they never run Python.
"""

import itertools
import json
import math
import os

import numpy as np
import scipy
from scipy import stats

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scipy.json")

# Fixed datasets (paired x, y). `small`: 12 pairs, no ties, no zeros.
# `ties`: 25 pairs rounded to 0.1 (ties in |d|) with one zero difference.
# `large`: 60 pairs from a fixed generator. `skewed`: 15 exponential
# differences (for BCa). `tiny`: 6 values for the exact bootstrap.
rng = np.random.default_rng(20241224)
small_x = [0.512, 0.347, 0.871, 0.233, 0.645, 0.918, 0.402, 0.766, 0.129, 0.588, 0.691, 0.304]
small_y = [0.401, 0.362, 0.702, 0.251, 0.523, 0.787, 0.455, 0.614, 0.173, 0.432, 0.567, 0.216]
ties_x = list(np.round(rng.normal(1.0, 0.5, 25), 1))
ties_y = list(np.round(np.array(ties_x) - np.round(rng.normal(0.1, 0.3, 25), 1), 1))
ties_y[7] = ties_x[7]  # one zero difference
large_x = list(rng.normal(0.02, 0.01, 60))
large_y = list(np.array(large_x) + rng.normal(-0.001, 0.004, 60))
skewed = list(rng.exponential(1.0, 15))
tiny = [0.3, 1.1, 0.2, 2.7, 0.9, 0.5]

datasets = {
    "small": (small_x, small_y),
    "ties": (ties_x, ties_y),
    "large": (large_x, large_y),
}


def f(v):
    return float(v)


out = {
    "scipy_version": scipy.__version__,
    "numpy_version": np.__version__,
    "paired": {},
    "dist": {},
    "holm": [],
    "bootstrap": [],
    "acceleration": [],
    "exact_z0": {},
}

for name, (x, y) in datasets.items():
    x = np.array(x, dtype=float)
    y = np.array(y, dtype=float)
    d = x - y
    entry = {"x": [f(v) for v in x], "y": [f(v) for v in y]}
    t = stats.ttest_rel(x, y)
    entry["ttest_rel"] = {"statistic": f(t.statistic), "pvalue": f(t.pvalue), "df": f(t.df)}
    w = {}
    has_ties = len(np.unique(np.abs(d[d != 0]))) < np.count_nonzero(d)
    if not has_ties and np.all(d != 0):
        r = stats.wilcoxon(x, y, method="exact")
        w["exact"] = {"statistic": f(r.statistic), "pvalue": f(r.pvalue)}
    for corr in (False, True):
        r = stats.wilcoxon(x, y, method="asymptotic", correction=corr)
        w["asymptotic_correction" if corr else "asymptotic"] = {
            "statistic": f(r.statistic),
            "pvalue": f(r.pvalue),
        }
    entry["wilcoxon"] = w
    # TOST with margin = 0.5 * sd(d) around 0, alpha = 0.05, and a second
    # margin that fails.
    tosts = []
    for margin in (0.5 * np.std(d, ddof=1), 0.05 * np.std(d, ddof=1), 2.0 * abs(np.mean(d)) + 1e-3):
        alpha = 0.05
        lower = stats.ttest_1samp(d, -margin, alternative="greater")
        upper = stats.ttest_1samp(d, margin, alternative="less")
        ci = stats.ttest_1samp(d, 0.0).confidence_interval(confidence_level=1 - 2 * alpha)
        p = max(lower.pvalue, upper.pvalue)
        tosts.append(
            {
                "margin": f(margin),
                "alpha": alpha,
                "t_lower": f(lower.statistic),
                "p_lower": f(lower.pvalue),
                "t_upper": f(upper.statistic),
                "p_upper": f(upper.pvalue),
                "p": f(p),
                "equivalent": bool(p < alpha),
                "ci": [f(ci.low), f(ci.high)],
            }
        )
    entry["tost"] = tosts
    out["paired"][name] = entry

# Student t and normal at fixed points (real df included).
t_points = []
for df in (1.0, 2.0, 3.0, 4.5, 11.0, 29.0, 100.0):
    for t in (-30.0, -3.2, -1.0, -0.1, 0.0, 0.7, 2.1, 5.0, 12.0):
        t_points.append({"t": t, "df": df, "cdf": f(stats.t.cdf(t, df)), "sf": f(stats.t.sf(t, df))})
t_quant = []
for df in (1.0, 2.0, 3.0, 4.5, 11.0, 29.0, 100.0):
    for p in (1e-6, 0.001, 0.025, 0.05, 0.3, 0.5, 0.8, 0.95, 0.975, 0.999):
        t_quant.append({"p": p, "df": df, "ppf": f(stats.t.ppf(p, df))})
norm_points = []
for p in (1e-10, 1e-4, 0.01, 0.025, 0.1, 0.5, 0.7, 0.975, 0.999999):
    norm_points.append({"p": p, "ppf": f(stats.norm.ppf(p))})
norm_cdf = []
for x in (-8.0, -3.0, -1.96, -0.5, 0.0, 0.3, 1.0, 2.5, 6.0):
    norm_cdf.append({"x": x, "cdf": f(stats.norm.cdf(x)), "sf": f(stats.norm.sf(x))})
out["dist"] = {"t": t_points, "t_ppf": t_quant, "norm_ppf": norm_points, "norm_cdf": norm_cdf}


# Holm by hand from the closed form: sort ascending, multiply the j-th
# smallest (1-based) by m - j + 1, cap at 1, running maximum.
def holm(p):
    m = len(p)
    order = sorted(range(m), key=lambda i: (p[i], i))
    adj = [0.0] * m
    run = 0.0
    for j, i in enumerate(order):
        run = max(run, min(1.0, (m - j) * p[i]))
        adj[i] = run
    return adj


for fam in (
    [0.01, 0.04, 0.03, 0.005],
    [0.2, 0.0001, 0.049, 0.051, 0.5, 0.9, 0.012],
    [0.3, 0.3, 0.01, 0.6],
    [0.02],
):
    out["holm"].append({"p": fam, "adjusted": holm(fam)})

# Bootstrap of the mean: percentile and BCa, many resamples.
B = 100_000
for name, data in (
    ("small_d", list(np.array(small_x) - np.array(small_y))),
    ("skewed", skewed),
):
    arr = np.array(data, dtype=float)
    for method in ("percentile", "BCa"):
        r = stats.bootstrap(
            (arr,), np.mean, n_resamples=B, confidence_level=0.95, method=method,
            rng=np.random.default_rng(7),
        )
        out["bootstrap"].append(
            {
                "name": name,
                "data": [f(v) for v in arr],
                "method": method,
                "resamples": B,
                "level": 0.95,
                "lo": f(r.confidence_interval.low),
                "hi": f(r.confidence_interval.high),
                "standard_error": f(r.standard_error),
            }
        )
    n = len(arr)
    dev = arr - arr.mean()
    m2 = np.mean(dev**2)
    m3 = np.mean(dev**3)
    out["acceleration"].append({"name": name, "data": [f(v) for v in arr], "a": f(m3 / (6.0 * math.sqrt(n) * m2**1.5))})

# Exact bootstrap z0 of the 6-point sample: all 6^6 equally likely resamples.
tiny_arr = np.array(tiny)
theta = tiny_arr.mean()
below = 0
total = 0
for idx in itertools.product(range(len(tiny)), repeat=len(tiny)):
    total += 1
    if tiny_arr[list(idx)].mean() < theta:
        below += 1
out["exact_z0"] = {"data": tiny, "below": below, "total": total, "z0": f(stats.norm.ppf(below / total))}

with open(OUT, "w") as fh:
    json.dump(out, fh, indent=1)
    fh.write("\n")
print("wrote", OUT)
