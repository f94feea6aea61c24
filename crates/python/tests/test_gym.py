"""neurobarrier.gym: Gymnasium's env checker passes, seeding reproduces
episodes, a zero residual is the scenario's own closed loop (the trace of
`simulate`), bad actions raise clear errors, reset after termination works,
and the vector environment equals its single environments."""

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium", reason="gymnasium is not installed (the test command installs it)")

import neurobarrier as nb  # noqa: E402
import neurobarrier.gym as nbgym  # noqa: E402
from gymnasium.utils.env_checker import check_env  # noqa: E402

SHORT = "xia2019-2link/paper-dcrbf.toml"


def short_scenario(duration=0.2, noise=False):
    d = nb.load_scenario(nb.models.path(SHORT))
    d["duration"] = duration
    if noise:
        d.setdefault("disturbance", {})["measurement_noise_x1"] = 1e-4
    return d


@pytest.mark.parametrize("action", ["torque", "residual"])
def test_env_checker_passes(action):
    env = nbgym.NeuroBarrierEnv(short_scenario(), action=action)
    check_env(env, skip_render_check=True)


def test_registered_ids_make_environments():
    for env_id in ("neurobarrier/TwoLink-v0", "neurobarrier/TwoLinkBarrierStress-v0", "neurobarrier/Panda-v0"):
        env = gymnasium.make(env_id)
        n = env.unwrapped.n
        obs, info = env.reset(seed=0)
        assert obs.shape == (5 * n,)
        obs, r, term, trunc, info = env.step(np.zeros(n))
        assert {"cost", "violation"} <= set(info)
        env.close()
    v = gymnasium.make_vec("neurobarrier/TwoLink-v0", num_envs=3, vectorization_mode="vector_entry_point")
    obs, _ = v.reset(seed=1)
    assert obs.shape == (3, 10)


def test_a_zero_residual_reproduces_simulate():
    d = short_scenario(0.2)
    run = nb.simulate(d)
    env = nbgym.NeuroBarrierEnv(d, action="residual")
    # the scenario's own seed: its disturbance noise d(t) is seeded
    obs, _ = env.reset(seed=d["seed"])
    t = run.trace["t"]
    x1 = run.trace["x1"]
    qs = [obs[:2].copy()]
    while True:
        obs, r, term, trunc, info = env.step(np.zeros(2))
        qs.append(obs[:2].copy())
        assert not term
        if trunc:
            break
    qs = np.array(qs)
    # the trace's rows are samples k·T_c (every `trace_decimation`-th)
    period = env.period
    checked = 0
    for i, tk in enumerate(t):
        k = int(round(tk / period))
        if k < len(qs):
            np.testing.assert_array_equal(qs[k], x1[i])
            checked += 1
    assert checked >= 10


def test_seeding_reproduces_episodes_with_noise():
    d = short_scenario(0.1, noise=True)

    def episode(seed):
        env = nbgym.NeuroBarrierEnv(d, action="residual")
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for _ in range(50):
            obs, *_ = env.step(np.zeros(2))
            out.append(obs)
        return np.array(out)

    a, b, c = episode(3), episode(3), episode(4)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c), "another noise seed gives another episode"


def test_bad_actions_raise_clear_errors():
    env = nbgym.NeuroBarrierEnv(short_scenario())
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"action: expected shape \(2,\)"):
        env.step(np.zeros(3))
    with pytest.raises(ValueError, match="not finite"):
        env.step(np.array([0.0, np.nan]))
    with pytest.raises(ValueError):
        env.step("push")
    with pytest.raises(ValueError, match="action"):
        nbgym.NeuroBarrierEnv(short_scenario(), action="velocity")
    with pytest.raises(ValueError, match="proximity"):
        nbgym.NeuroBarrierEnv(short_scenario(), proximity=0.0)
    with pytest.raises(ValueError, match="action_limit"):
        nbgym.NeuroBarrierEnv(short_scenario(), action_limit=-1.0)
    v = nbgym.NeuroBarrierVectorEnv(2, short_scenario())
    v.reset(seed=0)
    with pytest.raises(ValueError, match=r"actions: expected shape \(2, 2\)"):
        v.step(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="finite"):
        v.step(np.array([[0.0, 0.0], [np.inf, 0.0]]))


def test_reset_after_termination_works():
    env = nbgym.NeuroBarrierEnv(short_scenario(2.0), action="torque")
    env.reset(seed=0)
    push = np.array([2000.0, 0.0])
    for _ in range(env.episode_steps):
        obs, r, term, trunc, info = env.step(push)
        if term:
            break
    assert term and info["violation"] and info["cost"] >= 1.0
    assert obs[8] <= 0.0, "joint 0's margin is at or past the barrier"
    with pytest.raises(ValueError, match="reset"):
        env.step(push)
    obs, _ = env.reset(seed=1)
    assert obs[8] > 0.0
    env.step(np.zeros(2))


def test_vector_env_equals_single_envs_and_autoresets():
    d = short_scenario(0.05)
    B = 5
    v = nbgym.NeuroBarrierVectorEnv(B, d, action="residual")
    obs, _ = v.reset(seed=10)
    singles = [nbgym.NeuroBarrierEnv(d, action="residual") for _ in range(B)]
    sobs = [e.reset(seed=10 + i)[0] for i, e in enumerate(singles)]
    np.testing.assert_array_equal(obs, np.array(sobs))
    rng = np.random.default_rng(0)
    steps = v.episode_steps
    for k in range(steps):
        a = rng.normal(0, 1.0, (B, 2))
        obs, r, term, trunc, info = v.step(a)
        for i, e in enumerate(singles):
            o, ri, ti, tri, ii = e.step(a[i])
            # the vector env's lane plant orders the ABA's operations unlike
            # the single plant's (≈ 1e-13 relative, sim/tests/batch_env.rs)
            np.testing.assert_allclose(obs[i], o, rtol=1e-11, atol=1e-11)
            np.testing.assert_allclose([r[i], info["cost"][i]], [ri, ii["cost"]], rtol=1e-11, atol=1e-11)
            assert term[i] == ti and trunc[i] == tri
    assert trunc.all(), "every environment reaches the duration at the last step"
    # NEXT_STEP autoreset: the following step ignores the action and resets
    obs, r, term, trunc, info = v.step(np.full((B, 2), 1e3))
    assert not term.any() and not trunc.any() and (r == 0).all()
    x0 = np.array(d["initial"]["x1"])
    np.testing.assert_array_equal(obs[:, :2], np.tile(x0, (B, 1)))


def test_initial_state_noise_is_seeded_and_stays_inside():
    d = short_scenario(0.05)
    env = nbgym.NeuroBarrierEnv(d, action="residual", init_noise=0.3)
    x0 = np.array(d["initial"]["x1"])
    ka = env.ka
    starts = []
    for s in range(20):
        obs, info = env.reset(seed=s)
        assert info["seed"] == s
        starts.append(obs[:2].copy())
        assert np.all(np.abs(obs[:2] - x0) <= 0.3 + 1e-15)
        assert np.all(obs[8:10] >= 0.1 * ka - 1e-12), "kept 10 % of k_a inside the barrier"
    starts = np.array(starts)
    assert len({tuple(s) for s in starts}) == 20, "each seed its own start"
    again = np.array([env.reset(seed=s)[0][:2] for s in range(20)])
    np.testing.assert_array_equal(starts, again)
    # an unseeded sequence after a seeded reset repeats too
    env.reset(seed=99)
    seq1 = [env.reset()[0][:2].copy() for _ in range(3)]
    env.reset(seed=99)
    seq2 = [env.reset()[0][:2].copy() for _ in range(3)]
    np.testing.assert_array_equal(seq1, seq2)
    with pytest.raises(ValueError, match="init_noise"):
        nbgym.NeuroBarrierEnv(d, init_noise=-0.1)


def test_reset_options_give_the_initial_state():
    d = short_scenario(0.05)
    env = nbgym.NeuroBarrierEnv(d)
    obs, _ = env.reset(seed=0, options={"x1": [0.1, 0.2], "x2": [0.5, -0.5]})
    np.testing.assert_array_equal(obs[:4], [0.1, 0.2, 0.5, -0.5])
    np.testing.assert_allclose(obs[8:10], env.ka - np.abs([0.1, 0.2]), rtol=0, atol=1e-15)
    with pytest.raises(ValueError, match=r"x1_0: .*joint 0.*inside the barrier"):
        env.reset(options={"x1": [env.ka[0] + 0.01, 0.0]})
    with pytest.raises(ValueError, match="x1"):
        env.reset(options={"x1": [0.0]})
    with pytest.raises(ValueError, match="reset options"):
        env.reset(options={"q0": [0.0, 0.0]})
