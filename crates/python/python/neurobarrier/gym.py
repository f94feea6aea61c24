"""Gymnasium environments over neurobarrier's closed loop (``pip install gymnasium``).

Joint-space tracking of a manipulator inside its barrier, in Gymnasium's API
with Safety-Gymnasium's cost::

    import gymnasium as gym
    import neurobarrier.gym  # registers the environments

    env = gym.make("neurobarrier/TwoLink-v0", action="residual")
    obs, info = env.reset(seed=0)
    for _ in range(1000):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample() * 0.0)
        cost = info["cost"]
        if terminated or truncated:
            obs, info = env.reset()

One step is one controller period of the scenario (its plant, disturbance,
friction, actuator and sensing models, and RK4 integration, all in Rust):

- **observation** ``[q, q̇, x_d, ẋ_d, margin]`` (shape ``(5n,)``, float64;
  rad, rad/s, and the barrier margin ``k_a − |q − c|`` in rad);
- **action** (N·m, shape ``(n,)``): the torque (``action="torque"``), or a
  residual added to the scenario's own controller (``action="residual"``;
  a zero action *is* that controller, e.g. the paper's iBLF + DCRBF, so the
  project's controllers are baseline policies and a policy learns a
  correction to them). The action space is the URDF's effort limits (or
  ``action_limit``); actions outside it are applied as given (the
  scenario's ``[actuator]`` saturates, if it has one);
- **reward** ``−‖q − x_d‖²`` (rad²);
- **cost** (``info["cost"]``, Safety-Gymnasium's convention): per joint a
  ramp from 0 at a margin of ``proximity·k_a`` (default 10 %) to 1 at the
  barrier, plus 1 past it; ``info["violation"]``: a joint reached its barrier;
- **terminated** at the barrier (or when the controller refuses a sample or
  the state stops being finite); **truncated** at the scenario's duration.

:class:`NeuroBarrierEnv` is one environment; :class:`NeuroBarrierVectorEnv`
steps ``num_envs`` of them in one Rust call with the GIL released, spread
over threads (``NEXT_STEP`` autoreset). ``safety_step`` returns
Safety-Gymnasium's 6-tuple ``(obs, reward, cost, terminated, truncated,
info)``.

Registered ids: ``neurobarrier/TwoLink-v0`` (the paper's arm,
``xia2019-2link/paper-dcrbf.toml``), ``neurobarrier/TwoLinkBarrierStress-v0``
(``xia2019-2link/barrier-disturbance.toml``) and ``neurobarrier/Panda-v0``
(``panda/panda-iblf-dcrbf.toml``); ``gym.make(id, scenario=...)`` takes any
scenario path (a shipped name, relative to :mod:`neurobarrier.models`, or a
file) or dict.
"""

from __future__ import annotations

import os
from typing import Any, Dict, Optional, Tuple

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv

from . import _native, models

__all__ = ["NeuroBarrierEnv", "NeuroBarrierVectorEnv", "DEFAULT_ACTION_LIMIT"]

#: Action bound (N·m or N) of a joint whose URDF gives no effort limit.
DEFAULT_ACTION_LIMIT = 1000.0


def _scenario(scenario: Any) -> Any:
    """A shipped scenario name (``"panda/panda-iblf-dcrbf.toml"``) as its
    path; paths that exist and dicts as given."""
    if isinstance(scenario, dict):
        return scenario
    p = os.fspath(scenario)
    if not os.path.exists(p) and p in models.names():
        return str(models.path(p))
    return p


def _action_bounds(effort: np.ndarray, action_limit: Any) -> np.ndarray:
    if action_limit is None:
        lim = np.where(np.isfinite(effort), effort, DEFAULT_ACTION_LIMIT)
    else:
        lim = np.broadcast_to(np.asarray(action_limit, dtype=np.float64), effort.shape).copy()
        if not np.all(np.isfinite(lim) & (lim > 0)):
            raise ValueError(f"action_limit: {action_limit!r} must be positive and finite (N·m), one or per joint")
    return lim


def _check_action(action: Any, n: int, what: str = "action") -> np.ndarray:
    a = np.asarray(action, dtype=np.float64)
    if a.shape != (n,):
        raise ValueError(f"{what}: expected shape ({n},), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{what}: {a.tolist()} is not finite")
    return a


class NeuroBarrierEnv(gymnasium.Env):
    """One environment over a scenario (module doc).

    ``scenario``: a shipped name, a TOML path or a dict; ``action``:
    ``"torque"`` or ``"residual"``; ``proximity``: the cost's band as a
    fraction of ``k_a`` (0, 1]; ``init_noise``: half-width (rad) of a
    uniform perturbation of the initial position at every reset (kept 10 %
    of ``k_a`` inside the barrier; default 0); ``action_limit``: the action
    space's bound (N·m, one or per joint; default the URDF's effort limits).

    ``reset(seed=s)`` seeds the episode (noise and initial perturbation);
    ``reset()`` without a seed draws the next episode's seed from the
    environment's generator, so a seeded sequence of episodes repeats;
    ``reset(options={"x1": ..., "x2": ...})`` starts from a given state.
    """

    metadata = {"render_modes": []}

    def __init__(
        self,
        scenario: Any = "xia2019-2link/paper-dcrbf.toml",
        action: str = "torque",
        proximity: float = 0.1,
        action_limit: Any = None,
        init_noise: float = 0.0,
        render_mode: Optional[str] = None,
    ) -> None:
        if render_mode is not None:
            raise ValueError(f"render_mode: {render_mode!r}: this environment does not render")
        self._env = _native.Env(_scenario(scenario), action, proximity, init_noise)
        n = self._env.dof
        self.n = n
        self.ka = self._env.ka
        self.observation_space = spaces.Box(-np.inf, np.inf, (5 * n,), np.float64)
        lim = _action_bounds(self._env.effort_limits, action_limit)
        self.action_space = spaces.Box(-lim, lim, (n,), np.float64)
        self.episode_steps = self._env.episode_steps
        self.period = self._env.period

    def reset(self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None):
        if seed is not None and (not isinstance(seed, (int, np.integer)) or seed < 0):
            raise ValueError(f"seed: {seed!r}: give a non-negative int")
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = sorted(set(options) - {"x1", "x2"})
        if unknown:
            raise ValueError(f"options: {unknown}: the reset options are 'x1' (rad) and 'x2' (rad/s)")
        episode_seed = int(seed) if seed is not None else int(self.np_random.integers(0, 2**63))
        if "x1" in options:
            obs = self._env.reset(episode_seed, np.asarray(options["x1"], dtype=np.float64),
                                  None if options.get("x2") is None else np.asarray(options["x2"], dtype=np.float64))
        elif "x2" in options:
            raise ValueError("options: 'x2' needs 'x1' (the initial position, rad)")
        else:
            obs = self._env.reset(episode_seed)
        return obs, {"seed": episode_seed}

    def safety_step(self, action: Any) -> Tuple[np.ndarray, float, float, bool, bool, Dict[str, Any]]:
        """Safety-Gymnasium's step: ``(obs, reward, cost, terminated, truncated, info)``."""
        a = _check_action(action, self.n)
        obs, reward, cost, terminated, truncated, violation = self._env.step(a)
        return obs, reward, cost, terminated, truncated, {"cost": cost, "violation": violation}

    def step(self, action: Any):
        obs, reward, cost, terminated, truncated, info = self.safety_step(action)
        return obs, reward, terminated, truncated, info


class NeuroBarrierVectorEnv(VectorEnv):
    """``num_envs`` environments of one scenario stepped in one Rust call
    (GIL released, threads), ``NEXT_STEP`` autoreset; arguments as
    :class:`NeuroBarrierEnv`. ``reset(seed=s)`` gives environment ``i``
    noise seed ``s + i``."""

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(
        self,
        num_envs: int = 1,
        scenario: Any = "xia2019-2link/paper-dcrbf.toml",
        action: str = "torque",
        proximity: float = 0.1,
        action_limit: Any = None,
        init_noise: float = 0.0,
        render_mode: Optional[str] = None,
    ) -> None:
        if render_mode is not None:
            raise ValueError(f"render_mode: {render_mode!r}: this environment does not render")
        self._env = _native.VecEnv(_scenario(scenario), int(num_envs), action, proximity, init_noise)
        n = self._env.dof
        self.n = n
        self.num_envs = self._env.num_envs
        self.ka = self._env.ka
        self.single_observation_space = spaces.Box(-np.inf, np.inf, (5 * n,), np.float64)
        lim = _action_bounds(self._env.effort_limits, action_limit)
        self.single_action_space = spaces.Box(-lim, lim, (n,), np.float64)
        self.observation_space = gymnasium.vector.utils.batch_space(self.single_observation_space, self.num_envs)
        self.action_space = gymnasium.vector.utils.batch_space(self.single_action_space, self.num_envs)
        self.episode_steps = self._env.episode_steps

    def reset(self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None):
        if options:
            raise ValueError(f"options: {sorted(options)}: this environment takes no reset options")
        if seed is not None and (not isinstance(seed, (int, np.integer)) or seed < 0):
            raise ValueError(f"seed: {seed!r}: give one non-negative int (environment i gets seed + i)")
        self._np_random_seed = seed
        return self._env.reset(None if seed is None else int(seed)), {}

    def safety_step(self, actions: Any):
        """Safety-Gymnasium's vector step: ``(obs, rewards, costs,
        terminated, truncated, infos)``."""
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != (self.num_envs, self.n):
            raise ValueError(f"actions: expected shape ({self.num_envs}, {self.n}), got {a.shape}")
        obs, reward, cost, terminated, truncated, violation = self._env.step(np.ascontiguousarray(a))
        return obs, reward, cost, terminated, truncated, {"cost": cost, "violation": violation}

    def step(self, actions: Any):
        obs, reward, cost, terminated, truncated, info = self.safety_step(actions)
        return obs, reward, terminated, truncated, info


def _register() -> None:
    for env_id, scenario in (
        ("neurobarrier/TwoLink-v0", "xia2019-2link/paper-dcrbf.toml"),
        ("neurobarrier/TwoLinkBarrierStress-v0", "xia2019-2link/barrier-disturbance.toml"),
        ("neurobarrier/Panda-v0", "panda/panda-iblf-dcrbf.toml"),
    ):
        if env_id not in gymnasium.registry:
            gymnasium.register(
                id=env_id,
                entry_point="neurobarrier.gym:NeuroBarrierEnv",
                vector_entry_point="neurobarrier.gym:NeuroBarrierVectorEnv",
                kwargs={"scenario": scenario},
                disable_env_checker=False,
            )


_register()
