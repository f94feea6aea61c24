"""Type stubs of the Rust extension ``neurobarrier._native``.

Arrays are float64 NumPy arrays; ``n`` is the number of joints (``nv``).
Any argument typed ``ArrayLike`` accepts a float64 ndarray of the stated
shape or a list/tuple of floats; other dtypes or shapes raise ``ValueError``
naming the argument and the expected shape; NaN/inf entries raise
``ValueError`` naming the index. Units: SI (rad, rad/s, rad/s², m, kg, N·m, s).
"""

import os
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

ArrayLike = Union[npt.NDArray[np.float64], Sequence[float]]
Vector = npt.NDArray[np.float64]
Matrix = npt.NDArray[np.float64]

__version__: str

class NeurobarrierError(ValueError):
    """Base class of every neurobarrier error (a ValueError)."""

class ModelError(NeurobarrierError):
    """A URDF could not be loaded; the message is the loader's (file, joint, link, attribute)."""

class ModelWarning(UserWarning):
    """A URDF loaded but is physically suspect (non-PSD or triangle-violating inertia,
    a tensor without mass, a singular M(0), ...); one ``warnings.warn`` per finding,
    naming the link or joint. ``strict_inertia=True`` refuses the inertia classes."""

class ConfigError(NeurobarrierError):
    """Invalid controller gains or network settings (quantity, joint, value)."""

class ScenarioError(NeurobarrierError):
    """An invalid scenario: unknown or missing key, bad value, missing URDF."""

class SimulationError(NeurobarrierError):
    """A simulation could not be set up or its output not written."""

class StepError(NeurobarrierError):
    """A control step was refused."""

class BarrierReached(StepError):
    """``|x1[joint]| >= ka``: the joint is at or past its barrier."""

    joint: int
    x1: float
    ka: float

class ReferenceOutsideBarrier(StepError):
    """``|xd[joint]| >= ka``: the reference is at or past the barrier."""

    joint: int
    xd: float
    ka: float

class NonFiniteError(StepError):
    """A NaN/inf input (``what`` = "x1", "x2", "xd", "xd_dot", "xd_ddot") or result ("tau")."""

    what: str
    joint: int

class Model:
    """A URDF robot and its workspace (Pinocchio's Model + Data in one object).

    Joint order: depth-first order of the URDF tree (``joint_names``). Frames
    are URDF links (``link_names``); the world frame is the root link's.
    """

    @staticmethod
    def from_urdf(
        path: Union[str, os.PathLike[str]],
        lock: Optional[Mapping[str, float]] = None,
        gravity: Optional[ArrayLike] = None,
        strict_inertia: bool = False,
    ) -> "Model":
        """Loads a URDF file; ``lock`` fixes joints at positions (rad or m);
        ``gravity`` (3,) m/s² in the world frame, default [0, 0, -9.81];
        ``strict_inertia`` refuses physically suspect inertias that otherwise load
        with a ``ModelWarning`` (robot-model's ``LoadOptions::strict_inertia``).
        Raises ``ModelError``; issues one ``ModelWarning`` per load warning."""
    @staticmethod
    def from_urdf_string(
        text: str,
        lock: Optional[Mapping[str, float]] = None,
        gravity: Optional[ArrayLike] = None,
        strict_inertia: bool = False,
    ) -> "Model":
        """Loads a URDF document from a string. Raises ``ModelError``."""
    @property
    def name(self) -> str: ...
    @property
    def nq(self) -> int: ...
    @property
    def nv(self) -> int: ...
    @property
    def joint_names(self) -> List[str]: ...
    @property
    def link_names(self) -> List[str]: ...
    @property
    def joints(self) -> List[Dict[str, Any]]:
        """Per joint: name, kind, index, lower, upper (rad or m), velocity, effort (None if absent)."""
    @property
    def lower_position_limit(self) -> Vector:
        """(n,) rad or m; -inf where the URDF gives none."""
    @property
    def upper_position_limit(self) -> Vector:
        """(n,) rad or m; inf where the URDF gives none."""
    @property
    def velocity_limit(self) -> Vector:
        """(n,) rad/s or m/s; inf where none."""
    @property
    def effort_limit(self) -> Vector:
        """(n,) N·m or N; inf where none."""
    @property
    def gravity_vector(self) -> Vector:
        """(3,) m/s², world frame."""
    @property
    def total_mass(self) -> float:
        """kg, payloads included."""
    @property
    def mimic_joints(self) -> List[Dict[str, Any]]:
        """The mimic followers: name, kind, mimicked, joint (driving index in q), ratio, offset."""
    @property
    def pinocchio_order(self) -> List[int]:
        """This model's joint index of each of Pinocchio's joints 1..nv (``neurobarrier.pinocchio.Layout``)."""
    # The dynamics calls below take one state, (n,) arrays, or a batch, (N, n)
    # float64 arrays (every argument with the same N): a batch returns (N, n)
    # or (N, n, n), computed with the GIL released over the threads, each row
    # equal to the single call's result bit for bit.
    def rnea(self, q: ArrayLike, v: ArrayLike, a: ArrayLike) -> Vector:
        """Inverse dynamics τ = M(q)a + C(q,v)v + g(q), (n,) N·m (or (N, n))."""
    def joint_torque_regressor(self, q: ArrayLike, v: ArrayLike, a: ArrayLike) -> Matrix:
        """Y(q, v, a), (n, 10n), with Y @ dynamic_parameters() == rnea(q, v, a)
        (Pinocchio's computeJointTorqueRegressor; gravity included)."""
    def dynamic_parameters(self) -> Vector:
        """(10n,) per body [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]
        (kg, kg·m, kg·m²), about the URDF joint frame's origin (Pinocchio's
        toDynamicParameters)."""
    def crba(self, q: ArrayLike) -> Matrix:
        """The full symmetric mass matrix M(q), (n, n) kg·m² (or (N, n, n))."""
    def nonlinear_effects(self, q: ArrayLike, v: ArrayLike) -> Vector:
        """C(q,v)v + g(q), (n,) N·m."""
    def gravity(self, q: ArrayLike) -> Vector:
        """Generalized gravity g(q), (n,) N·m."""
    def generalized_gravity(self, q: ArrayLike) -> Vector:
        """Same as ``gravity``."""
    def coriolis_matrix(self, q: ArrayLike, v: ArrayLike) -> Matrix:
        """C(q, v) with Ṁ − 2C skew, (n, n)."""
    def aba(self, q: ArrayLike, v: ArrayLike, tau: ArrayLike) -> Vector:
        """Forward dynamics q̈ = M⁻¹(τ − Cv − g) by ABA, (n,) rad/s²."""
    def forward_dynamics(self, q: ArrayLike, v: ArrayLike, tau: ArrayLike) -> Vector:
        """Same as ``aba``."""
    def frame_placement(self, q: ArrayLike, frame: Union[str, int]) -> Matrix:
        """World pose of link ``frame`` (a name or its index in ``link_names``), 4×4 homogeneous (m)."""
    def frame_jacobian(self, q: ArrayLike, frame: Union[str, int], reference_frame: Any = None) -> Matrix:
        """(6, n) Jacobian, rows [v; ω], in ``reference_frame``: "LOCAL_WORLD_ALIGNED"
        (default), "LOCAL" or "WORLD" (or a ``pinocchio.ReferenceFrame``)."""
    def kinetic_energy(self, q: ArrayLike, v: ArrayLike) -> float:
        """½ vᵀ M(q) v, J."""
    def potential_energy(self, q: ArrayLike, convention: str = "all_links") -> float:
        """−Σ mᵢ gᵀ cᵢ over every link, J; ``convention="pinocchio"`` leaves out the links welded to the root."""

class Dcrbf:
    """Dimension-compressed RBF network (eq. 36), n·m^d nodes."""

    def __init__(
        self,
        n_joints: int,
        levels: Optional[ArrayLike] = None,
        width: float = ...,
        dims: int = 4,
        normalise: bool = False,
    ) -> None:
        """Centres ``levels`` (default (-1, 1)) per input, width Δ (default √2). Raises ``ConfigError``."""
    @property
    def input_dim(self) -> int: ...
    @property
    def num_nodes(self) -> int: ...
    @property
    def n_joints(self) -> int: ...
    def regressor(self, z: ArrayLike) -> Vector:
        """S'(Z), (num_nodes,), for z of shape (input_dim,)."""
    def output(self, weights: Matrix, z: ArrayLike) -> Vector:
        """Ŵᵀ S'(Z), (outputs,), for weights (num_nodes, outputs)."""

class ConventionalRbf:
    """Conventional tensor-grid RBF network (eq. 29), m^(d·n) nodes."""

    def __init__(
        self,
        n_joints: int,
        levels: Optional[ArrayLike] = None,
        width: float = ...,
        dims: int = 4,
    ) -> None:
        """As ``Dcrbf``; too large a grid raises ``ConfigError`` stating the bytes."""
    @property
    def input_dim(self) -> int: ...
    @property
    def num_nodes(self) -> int: ...
    @property
    def n_joints(self) -> int: ...
    def regressor(self, z: ArrayLike) -> Vector:
        """S(Z), (num_nodes,), for z of shape (input_dim,)."""
    def output(self, weights: Matrix, z: ArrayLike) -> Vector:
        """Ŵᵀ S(Z), (outputs,), for weights (num_nodes, outputs)."""

class ConstantRegressor:
    """Constant regressor S(Z) ≡ s₀ (issue 23's mechanism control): with law (50)
    the output Ŵᵀs₀ is a leaky integral of z."""

    def __init__(
        self,
        n_joints: int,
        nodes: Optional[int] = None,
        target_norm2: Optional[float] = None,
        *,
        levels: Optional[ArrayLike] = None,
        width: float = ...,
        dims: int = 4,
        normalise: bool = False,
    ) -> None:
        """``nodes`` equal entries √(target_norm2/nodes); by default the node count
        and ‖S′(0)‖² of ``Dcrbf(n_joints, levels, width, dims, normalise)``.
        Raises ``ConfigError``."""
    @property
    def input_dim(self) -> int: ...
    @property
    def num_nodes(self) -> int: ...
    @property
    def n_joints(self) -> int: ...
    @property
    def target_norm2(self) -> float:
        """‖s₀‖²."""
    def regressor(self, z: ArrayLike) -> Vector:
        """s₀, (num_nodes,), for a finite z of shape (input_dim,)."""
    def output(self, weights: Matrix, z: ArrayLike) -> Vector:
        """Ŵᵀ s₀, (outputs,), for weights (num_nodes, outputs)."""

class Controller:
    """A joint-space torque controller (base of the three laws)."""

    @property
    def dof(self) -> int: ...
    @property
    def name(self) -> str:
        """"iblf", "iblf-no-nn", "log-blf", "log-blf-no-nn", "backstepping", …"""
    @property
    def nodes(self) -> int:
        """Regressor length (0 without a network)."""
    def compute(
        self,
        x1: ArrayLike,
        x2: ArrayLike,
        xd: ArrayLike,
        xd_dot: ArrayLike,
        xd_ddot: ArrayLike,
        out: Optional[Vector] = None,
    ) -> Vector:
        """τ (n,) N·m from x1 (rad), x2 (rad/s), xd (rad), xd_dot (rad/s), xd_ddot (rad/s²).

        With ``out`` (float64 (n,)) the torque is written there and returned.
        Raises ``BarrierReached``, ``ReferenceOutsideBarrier``, ``NonFiniteError``."""
    def adapt(self, dt: float) -> None:
        """Advances the weights over dt ≥ 0 s by the adaptive law (50), S and z held."""
    def observe_applied(self, applied: ArrayLike) -> None:
        """The torque (n,) N·m the actuator delivered for the last compute (after
        saturation); call between compute and adapt. Read by the saturation-aware
        iBLF ("iblf_saturation_aware"), ignored by the other laws."""
    def diagnostics(self) -> Dict[str, Any]:
        """e, z, alpha, alpha_dot, tau1, tau2, weight_norms (n,); nn_input (4n,); v1 (float)."""
    @property
    def weights(self) -> Matrix:
        """Ŵ, (nodes, n); assign an array of that shape to set it."""
    @weights.setter
    def weights(self, w: Matrix) -> None: ...

class IblfController(Controller):
    """iBLF adaptive neural controller, eq. (48); barrier |x1_i| < ka_i."""

    def __init__(
        self,
        k1: ArrayLike,
        k2: ArrayLike,
        ka: ArrayLike,
        network: Optional[Union[Dcrbf, ConventionalRbf, ConstantRegressor]] = None,
        *,
        q: float = 10.0,
        theta: float = 0.1,
        initial_weight: float = 0.0,
        tau2: str = "moore_penrose",
        z_threshold: float = 1e-9,
        input_layout: str = "state",
        adapt_scheme: str = "zoh_exact",
    ) -> None: ...
    @staticmethod
    def dcrbf(
        k1: ArrayLike,
        k2: ArrayLike,
        ka: ArrayLike,
        *,
        levels: Optional[ArrayLike] = None,
        width: float = ...,
        normalise: bool = False,
        q: float = 10.0,
        theta: float = 0.1,
        initial_weight: float = 0.0,
        tau2: str = "moore_penrose",
    ) -> "IblfController":
        """The paper's case: iBLF with a DCRBF of n·2⁴ nodes (levels (-1, 1), Δ = √2)."""

class LogBlfController(Controller):
    """Log-type BLF baseline (He, Chen & Yin 2016); barrier |e_i| < kb_i."""

    def __init__(
        self,
        k1: ArrayLike,
        k2: ArrayLike,
        kb: ArrayLike,
        network: Optional[Union[Dcrbf, ConventionalRbf, ConstantRegressor]] = None,
        *,
        q: float = 10.0,
        theta: float = 0.1,
        initial_weight: float = 0.0,
        input_layout: str = "state",
        adapt_scheme: str = "zoh_exact",
    ) -> None: ...

class BacksteppingController(Controller):
    """Backstepping without a barrier (baseline)."""

    def __init__(
        self,
        k1: ArrayLike,
        k2: ArrayLike,
        network: Optional[Union[Dcrbf, ConventionalRbf, ConstantRegressor]] = None,
        *,
        q: float = 10.0,
        theta: float = 0.1,
        initial_weight: float = 0.0,
        input_layout: str = "state",
        adapt_scheme: str = "zoh_exact",
    ) -> None: ...

def controller(
    kind: str,
    k1: ArrayLike,
    k2: ArrayLike,
    ka: ArrayLike,
    network: Optional[Union[Dcrbf, ConventionalRbf, ConstantRegressor]] = None,
    *,
    q: float = 10.0,
    theta: float = 0.1,
    initial_weight: float = 0.0,
    input_layout: str = "state",
    adapt_scheme: str = "zoh_exact",
    kc1: Optional[ArrayLike] = None,
    **params: Any,
) -> Controller:
    """Any registered law by name ("iblf", "log_blf", "backstepping",
    "backstepping_leaky_integral", "iblf_saturation_aware", ...) with its own
    keys as keyword arguments (e.g. ``q_i``, ``theta_i``; ``k_xi``, ``b_xi``,
    ``tau2``); raises ``ConfigError`` for an
    unknown name (listing the known ones) or a bad key."""

def simulate(
    scenario: Union[str, Dict[str, Any]],
    base_dir: Optional[str] = None,
    barrier_fn: Optional[Dict[str, Any]] = None,
) -> Dict[str, Any]:
    """Runs a scenario; see ``neurobarrier.simulate`` (which wraps the dict in SimulationResult)."""

def load_scenario(path: Union[str, os.PathLike[str]]) -> Dict[str, Any]:
    """A scenario TOML file as a dict, ``robot.urdf`` made absolute."""

def reproduce_paper(
    out_dir: Union[str, os.PathLike[str]],
    models: Optional[Union[str, os.PathLike[str]]] = None,
    seed: Optional[int] = None,
    jobs: Optional[int] = None,
) -> Dict[str, Any]:
    """The paper's five runs + Fig. 6 analysis into ``out_dir``; see ``neurobarrier.reproduce_paper``."""

def compare(
    out: Union[str, os.PathLike[str]] = "out/compare",
    models: Optional[Union[str, os.PathLike[str]]] = None,
    robots: Optional[List[str]] = None,
    conditions: Optional[List[str]] = None,
    duration_two_link: Optional[float] = None,
    duration_panda: Optional[float] = None,
    engine: str = "batched",
) -> Dict[str, Any]:
    """The controller comparison study into ``out``; see ``neurobarrier.compare``."""

def sweep(
    scenario: Union[str, os.PathLike[str]],
    seeds: int,
    vary: List[str] = ...,
    first_seed: Optional[int] = None,
    duration: Optional[float] = None,
    out: Optional[Union[str, os.PathLike[str]]] = None,
    max_runs: int = ...,
    resume: bool = False,
    jobs: Optional[int] = None,
    progress: Optional[Callable[[int, int], Any]] = None,
) -> Dict[str, Any]:
    """The local (rayon) sweep; see ``neurobarrier.sweep``."""

class SweepSession:
    """The driver of a distributed sweep (plan, output folder, journal); see ``neurobarrier.sweep``."""

    def __init__(
        self,
        scenario: Union[str, os.PathLike[str]],
        seeds: int,
        vary: List[str] = ...,
        first_seed: Optional[int] = None,
        duration: Optional[float] = None,
        out: Optional[Union[str, os.PathLike[str]]] = None,
        max_runs: int = ...,
        resume: bool = False,
    ) -> None: ...
    @property
    def plan_json(self) -> str: ...
    @property
    def plan_hash(self) -> str: ...
    @property
    def total(self) -> int: ...
    @property
    def done(self) -> int: ...
    @property
    def journal(self) -> str: ...
    def pending(self) -> List[int]: ...
    def record(self, lines: List[str]) -> None: ...
    def finish(self, backend: str, workers: int, wall_s: float) -> Dict[str, Any]: ...
    def close(self) -> None: ...
    def interrupted_message(self) -> str: ...

def sweep_run_batch(plan_json: str, plan_hash: str, indices: List[int]) -> List[str]:
    """Runs a batch of a plan's runs (a Ray task's work); JSON lines of the records."""

def scaling(
    out: Union[str, os.PathLike[str]] = "out/scaling",
    max_dof: int = 7,
    max_bytes: int = 1 << 30,
    repetitions: int = 7,
    repetition_ms: float = 100.0,
    rtf_seconds: float = 2.0,
    rtf_budget: float = 60.0,
    urdf: Optional[Union[str, os.PathLike[str]]] = None,
    generated_chain: bool = False,
    normalise: bool = True,
) -> Dict[str, Any]:
    """The DCRBF-vs-RBF scaling study; see ``neurobarrier.scaling``."""

class ExternalLoop:
    """A scenario's closed loop whose plant is stepped by the caller (e.g. MuJoCo).

    The controller, reference, seeded disturbance noise, trace and metrics of
    ``simulate``; the state at each controller sample ``t_k`` comes from outside.
    See ``neurobarrier.mujoco`` for the MuJoCo plant built on it.
    """

    def __init__(
        self,
        scenario: Union[str, Dict[str, Any]],
        base_dir: Optional[str] = None,
        analysis: bool = True,
    ) -> None:
        """``analysis=False`` keeps no URDF model: V2(0), λ(M), p, the lower
        bounds and the approximation samples are absent (None), with the reason
        in ``metrics["absent"]``."""
    @property
    def dof(self) -> int:
        """Number of joints n."""
    @property
    def dt(self) -> float:
        """The scenario's plant step (s)."""
    @property
    def controller_period(self) -> float:
        """Controller period T_c (s); τ is held over it."""
    @property
    def substeps(self) -> int:
        """Plant steps of dt per controller period."""
    @property
    def periods(self) -> int:
        """Controller periods of the run (periods + 1 samples)."""
    @property
    def time(self) -> float:
        """t_k (s): the time of the state the next ``control`` call expects."""
    @property
    def done(self) -> bool:
        """True once the run has ended."""
    @property
    def x1_0(self) -> Vector:
        """x1(0) (rad), (n,)."""
    @property
    def x2_0(self) -> Vector:
        """x2(0) (rad/s), (n,)."""
    @property
    def joint_names(self) -> List[str]:
        """Moving joints, model order."""
    @property
    def disturbance_link(self) -> Optional[str]:
        """The URDF link the disturbance force acts on, or None."""
    def plant_spec(self) -> Dict[str, Any]:
        """``urdf`` (absolute path), ``locks`` [(joint, position)], ``payloads``
        [(link, mass kg, com (3,) m)], ``gravity`` (3,) m/s², ``friction`` (None
        or ``viscous``, ``coulomb``, ``smoothing_velocity``), ``disturbance_link``."""
    def force(self, t: float) -> Tuple[float, float, float]:
        """f(t) (N, world axes) with the noise held since the last sample; it acts
        on the robot as −f at the disturbance link's origin."""
    def control(self, x1: ArrayLike, x2: ArrayLike, out: Vector) -> bool:
        """The sample at ``time`` from x1 = q (rad), x2 = q̇ (rad/s): writes τ (N·m) into
        ``out`` (float64 (n,)) and returns True, or returns False once the run
        has ended (last sample, barrier refusal, non-finite state)."""
    def finish(
        self, wall_time_s: Optional[float] = None, out_dir: Optional[str] = None
    ) -> Dict[str, Any]:
        """The dict ``simulate`` returns; with ``out_dir``, the run's files too."""

def plant_rollout(
    scenario: Union[str, Dict[str, Any]],
    tau: Matrix,
    x1_0: Optional[ArrayLike] = None,
    x2_0: Optional[ArrayLike] = None,
    disturbance: bool = False,
    base_dir: Optional[str] = None,
) -> Matrix:
    """neurobarrier's plant under held torques: sim's RK4 (``sim::Integrated`` of the
    ``RigidBodyPlant``) at the scenario's dt, row k of
    ``tau`` (steps, n) held over [k·dt, (k+1)·dt); returns the states (steps + 1, 2n)."""

class Env:
    """A scenario's closed loop stepped by an agent, one controller period per
    step (the native half of ``neurobarrier.gym.NeuroBarrierEnv``)."""

    def __init__(
        self,
        scenario: Union[str, Dict[str, Any]],
        action: str = "torque",
        proximity: float = 0.1,
        init_noise: float = 0.0,
        base_dir: Optional[str] = None,
    ) -> None:
        """``action``: ``"torque"`` or ``"residual"`` (added to the scenario's
        controller); ``proximity``: the cost's band as a fraction of ``k_a``;
        ``init_noise``: half-width (rad) of the initial position's uniform
        perturbation at each reset."""
    @property
    def dof(self) -> int:
        """Number of joints n."""
    @property
    def episode_steps(self) -> int:
        """Steps per episode (duration / controller period)."""
    @property
    def period(self) -> float:
        """The controller period (s) one step advances."""
    @property
    def ka(self) -> np.ndarray:
        """``k_a`` per joint (rad), shape ``(n,)``."""
    @property
    def effort_limits(self) -> np.ndarray:
        """The URDF's effort limits (N·m or N; NaN where none), shape ``(n,)``."""
    @property
    def observation(self) -> np.ndarray:
        """``[q, q̇, x_d, ẋ_d, margin]``, shape ``(5n,)``."""
    def reset(
        self, seed: Optional[int] = None, x1: Optional[np.ndarray] = None, x2: Optional[np.ndarray] = None
    ) -> np.ndarray:
        """A new episode (noise seed ``seed``; from ``x1``, ``x2`` when given); returns the observation."""
    def step(self, action: np.ndarray) -> Tuple[np.ndarray, float, float, bool, bool, bool]:
        """``(observation, reward, cost, terminated, truncated, violation)``."""

class VecEnv:
    """``num_envs`` environments of one scenario stepped in one call (GIL
    released, threads; ``NEXT_STEP`` autoreset)."""

    def __init__(
        self,
        scenario: Union[str, Dict[str, Any]],
        num_envs: int,
        action: str = "torque",
        proximity: float = 0.1,
        init_noise: float = 0.0,
        base_dir: Optional[str] = None,
    ) -> None: ...
    @property
    def num_envs(self) -> int:
        """Number of environments."""
    @property
    def dof(self) -> int:
        """Number of joints n."""
    @property
    def episode_steps(self) -> int:
        """Steps per episode."""
    @property
    def ka(self) -> np.ndarray:
        """``k_a`` per joint (rad), shape ``(n,)``."""
    @property
    def effort_limits(self) -> np.ndarray:
        """The URDF's effort limits (N·m or N; NaN where none), shape ``(n,)``."""
    def reset(self, seed: Optional[int] = None) -> np.ndarray:
        """Resets every environment (environment i: seed + i); ``(num_envs, 5n)``."""
    def step(
        self, actions: np.ndarray
    ) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(observations (B, 5n), rewards, costs, terminated, truncated, violation)``."""
