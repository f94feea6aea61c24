"""neurobarrier.gym's vector environment on the batched engine: its
transitions equal single environments' (the same seeds s + i, NEXT_STEP
autoreset advancing a seed by num_envs) over episodes that end at the
barrier, by truncation and restart, in torque and residual mode; a scenario
the lanes do not cover falls back to single environments bit for bit; each
step returns new arrays."""

import numpy as np
import pytest

pytest.importorskip("gymnasium", reason="gymnasium is not installed (the test command installs it)")

import neurobarrier as nb  # noqa: E402
import neurobarrier.gym as nbgym  # noqa: E402

SHORT = "xia2019-2link/paper-dcrbf.toml"
# the lane plant's ABA orders its operations unlike the single plant's
# (≈ 1e-13 relative per step; crates/sim/tests/batch_env.rs)
TOL = 1e-11


def scenario(duration, **integrator):
    d = nb.load_scenario(nb.models.path(SHORT))
    d["duration"] = duration
    d.get("output", {}).pop("fig6_samples", None)
    d.setdefault("integrator", {}).update(integrator)
    return d


class Singles:
    """num_envs single environments with the vector env's seeds and autoreset."""

    def __init__(self, d, b, seed, **kw):
        self.envs = [nbgym.NeuroBarrierEnv(d, **kw) for _ in range(b)]
        self.seeds = [seed + i for i in range(b)]
        self.obs = np.array([e.reset(seed=s)[0] for e, s in zip(self.envs, self.seeds)])
        self.ended = [False] * b

    def step(self, a):
        b = len(self.envs)
        rows = []
        for i, e in enumerate(self.envs):
            if self.ended[i]:
                self.seeds[i] += b
                o, _ = e.reset(seed=self.seeds[i])
                rows.append((o, 0.0, 0.0, False, False, False))
                self.ended[i] = False
            else:
                o, r, c, te, tr, info = e.safety_step(a[i])
                self.ended[i] = te or tr
                rows.append((o, r, c, te, tr, info["violation"]))
        return rows


def run(d, b, mode, steps, scale, init_noise, exact=False):
    v = nbgym.NeuroBarrierVectorEnv(b, d, action=mode, init_noise=init_noise)
    obs, _ = v.reset(seed=7)
    singles = Singles(d, b, 7, action=mode, init_noise=init_noise)
    np.testing.assert_array_equal(obs, singles.obs)
    ends = {"terminated": 0, "truncated": 0}
    for k in range(steps):
        a = scale * np.sin(0.013 * k + np.arange(b)[:, None] * 0.3 + np.arange(2)[None, :] * 0.7)
        a *= (0.2 + 0.15 * np.arange(b))[:, None]
        obs, r, c, te, tr, info = v.safety_step(a)
        for i, (o, ri, ci, tei, tri, vi) in enumerate(singles.step(a)):
            if exact:
                np.testing.assert_array_equal(obs[i], o)
                assert (r[i], c[i]) == (ri, ci)
            else:
                np.testing.assert_allclose(obs[i], o, rtol=TOL, atol=TOL, err_msg=f"step {k} env {i}")
                np.testing.assert_allclose([r[i], c[i]], [ri, ci], rtol=TOL, atol=TOL)
            assert (te[i], tr[i], info["violation"][i]) == (tei, tri, vi), f"step {k} env {i}"
        ends["terminated"] += int(te.sum())
        ends["truncated"] += int(tr.sum())
    return v, ends


def test_torque_mode_equals_single_envs_through_barrier_hits_and_resets():
    v, ends = run(scenario(0.25), 13, "torque", 600, 30.0, 0.3)
    assert v._env.fallback_reason is None, "on the lanes"
    assert ends["terminated"] >= 13 and ends["truncated"] >= 1, ends


def test_residual_mode_equals_single_envs():
    v, ends = run(scenario(0.1), 13, "residual", 250, 1.0, 0.2)
    assert v._env.fallback_reason is None
    assert ends["truncated"] >= 13, ends


def test_a_scenario_the_lanes_do_not_cover_falls_back_bit_for_bit():
    v, ends = run(scenario(0.05, weights="rk4"), 5, "residual", 120, 1.0, 0.1, exact=True)
    assert "RK4" in v._env.fallback_reason
    assert ends["truncated"] >= 5


def test_each_step_returns_new_arrays():
    v = nbgym.NeuroBarrierVectorEnv(6, scenario(0.05))
    o0, _ = v.reset(seed=0)
    kept = o0.copy()
    o1, r1, *_ = v.step(np.zeros((6, 2)))
    o2, r2, *_ = v.step(np.zeros((6, 2)))
    np.testing.assert_array_equal(o0, kept)
    assert o1 is not o2 and not np.shares_memory(o1, o2) and not np.shares_memory(r1, r2)
    assert o1.shape == (6, 10) and o1.dtype == np.float64 and r1.shape == (6,)
