"""Networks and controllers from Python against independent NumPy forms.

Each expected value is computed here from the paper's equations, not taken
from the Rust code: the DCRBF regressor (36) and conventional RBF (24)/(29)
from their definitions, the virtual control (11) with ρ (9) by Gauss-Legendre
quadrature, α̇ by a central difference along a trajectory, τ of plain
backstepping and of the smooth iBLF (erratum 5) in closed form, and the
exact ZOH update of the adaptive law (50).
"""

import itertools

import numpy as np
import pytest

import neurobarrier as nb

K1, K2, KA = [35.0, 6.0], [65.0, 15.0], [1.1, 2.1]
DELTA = np.sqrt(2.0)


def centres(levels, d):
    """Grid centres, first input dimension fastest (nn::grid)."""
    return np.array([c[::-1] for c in itertools.product(levels, repeat=d)])


def gauss(xi, cs, delta=DELTA):
    return np.exp(-np.sum((xi - cs) ** 2, axis=1) / delta**2)


def dcrbf_regressor(z, n, levels=(-1.0, 1.0), d=4):
    """Eq. (36): S'_(j,c) = f_c(xi_j) * prod_{l != j} sigma_l."""
    cs = centres(levels, d)
    f = [gauss(z[d * j : d * j + d], cs) for j in range(n)]
    sig = [fj.sum() for fj in f]
    return np.concatenate([f[j] * np.prod([sig[l] for l in range(n) if l != j]) for j in range(n)])


def rho_quadrature(e, xd, ka, points=64):
    """Eq. (9): rho = int_0^1 ka^2 / (ka^2 - (beta e + xd)^2) dbeta."""
    x, w = np.polynomial.legendre.leggauss(points)
    beta = 0.5 * (x + 1.0)
    return 0.5 * np.sum(w * ka**2 / (ka**2 - (beta * e + xd) ** 2))


def alpha_11(x1, xd, xd_dot, k1, ka):
    """Eq. (11): alpha = -k1 e + (ka^2 - x1^2) xd_dot rho / ka^2."""
    e = x1 - xd
    return np.array(
        [-k1[i] * e[i] + (ka[i] ** 2 - x1[i] ** 2) * xd_dot[i] * rho_quadrature(e[i], xd[i], ka[i]) / ka[i] ** 2 for i in range(len(x1))]
    )


def ref(t):
    """The paper's reference x_d = [sin(0.5 t), 2 cos(0.5 t)] and its derivatives."""
    return (
        np.array([np.sin(0.5 * t), 2 * np.cos(0.5 * t)]),
        np.array([0.5 * np.cos(0.5 * t), -np.sin(0.5 * t)]),
        np.array([-0.25 * np.sin(0.5 * t), -0.5 * np.cos(0.5 * t)]),
    )


X1, X2 = np.array([0.3, 1.7]), np.array([0.4, -0.2])


def test_dcrbf_regressor_is_eq_36():
    net = nb.Dcrbf(2)
    assert (net.input_dim, net.num_nodes) == (8, 32)
    z = np.array([0.3, -0.2, 0.5, 1.2, -0.7, 0.1, 0.9, -1.4])
    np.testing.assert_allclose(net.regressor(z), dcrbf_regressor(z, 2), rtol=1e-13, atol=0)
    w = np.random.default_rng(1).normal(size=(32, 2))
    np.testing.assert_allclose(net.output(w, z), w.T @ dcrbf_regressor(z, 2), rtol=1e-12)


def test_normalised_dcrbf_blocks_sum_to_one():
    net = nb.Dcrbf(3, normalise=True)
    s = net.regressor(np.linspace(-2, 2, 12))
    np.testing.assert_allclose(s.reshape(3, 16).sum(axis=1), 1.0, rtol=1e-14)


def test_conventional_rbf_is_eq_24():
    net = nb.ConventionalRbf(2)
    assert net.num_nodes == 256
    z = np.array([0.3, -0.2, 0.5, 1.2, -0.7, 0.1, 0.9, -1.4])
    expected = gauss(z, centres((-1.0, 1.0), 8))  # all 8 coordinates, the first fastest
    np.testing.assert_allclose(net.regressor(z), expected, rtol=1e-13)
    # The DCRBF is the compression of the conventional network: block sums agree (eq. 39).
    assert np.isclose(net.regressor(z).sum() * 2, nb.Dcrbf(2).regressor(z).sum(), rtol=1e-12)


def test_conventional_rbf_too_large_is_a_config_error():
    with pytest.raises(nb.ConfigError, match="bytes"):
        nb.ConventionalRbf(7)


def test_backstepping_closed_form():
    c = nb.BacksteppingController(K1, K2)
    xd, xdd, xddd = ref(0.7)
    tau = c.compute(X1, X2, xd, xdd, xddd)
    e = X1 - xd
    alpha = xdd - np.array(K1) * e
    z = X2 - alpha
    np.testing.assert_allclose(tau, -e - np.array(K2) * z, rtol=1e-14, atol=1e-14)
    assert c.name == "backstepping-no-nn" and c.nodes == 0


def test_iblf_smooth_no_network_closed_form():
    c = nb.IblfController(K1, K2, KA, tau2="smooth")
    assert c.name == "iblf-no-nn"
    xd, xdd, xddd = ref(0.7)
    tau = c.compute(X1, X2, xd, xdd, xddd)
    d = c.diagnostics()
    alpha = alpha_11(X1, xd, xdd, K1, KA)
    np.testing.assert_allclose(d["alpha"], alpha, rtol=1e-12)
    z = X2 - alpha
    ka = np.array(KA)
    g = ka**2 / (ka**2 - X1**2)
    np.testing.assert_allclose(tau, -g * (X1 - xd) - np.array(K2) * z, rtol=1e-12)
    np.testing.assert_array_equal(d["tau1"], [0.0, 0.0])


def test_iblf_paper_tau2_is_eq_15():
    c = nb.IblfController(K1, K2, KA)
    xd, xdd, xddd = ref(0.7)
    tau = c.compute(X1, X2, xd, xdd, xddd)
    z = X2 - alpha_11(X1, xd, xdd, K1, KA)
    ka = np.array(KA)
    g = ka**2 / (ka**2 - X1**2)
    expected = -z / (z @ z) * np.sum(g * (X1 - xd) * z) - np.array(K2) * z
    np.testing.assert_allclose(tau, expected, rtol=1e-11)


def test_alpha_dot_is_the_time_derivative_of_alpha():
    c = nb.IblfController(K1, K2, KA)
    t, h = 0.7, 1e-5
    xd, xdd, xddd = ref(t)
    c.compute(X1, X2, xd, xdd, xddd)
    adot = c.diagnostics()["alpha_dot"]
    a = []
    for s in (-h, h):
        xd_s, xdd_s, xddd_s = ref(t + s)
        c.compute(X1 + s * X2, X2, xd_s, xdd_s, xddd_s)
        a.append(c.diagnostics()["alpha"])
    np.testing.assert_allclose(adot, (a[1] - a[0]) / (2 * h), rtol=1e-6)


def test_dcrbf_controller_tau1_and_zoh_adaptation():
    c = nb.IblfController.dcrbf(K1, K2, KA, q=10.0, theta=0.1)
    assert isinstance(c, nb.IblfController) and isinstance(c, nb.Controller)
    assert c.nodes == 32 and c.weights.shape == (32, 2)
    w0 = np.random.default_rng(7).normal(scale=0.1, size=(32, 2))
    c.weights = w0
    np.testing.assert_array_equal(c.weights, w0)
    xd, xdd, xddd = ref(0.7)
    c.compute(X1, X2, xd, xdd, xddd)
    d = c.diagnostics()
    Z = np.ravel(np.column_stack([X1, X2, d["alpha"], d["alpha_dot"]]))  # xi_i = [x1, x2, alpha, alpha_dot]
    np.testing.assert_array_equal(d["nn_input"], Z)
    S = dcrbf_regressor(Z, 2)
    np.testing.assert_allclose(d["tau1"], -(w0.T @ S), rtol=1e-12)
    np.testing.assert_allclose(d["weight_norms"], np.linalg.norm(w0, axis=0), rtol=1e-14)
    dt, q, theta = 1e-3, 10.0, 0.1
    c.adapt(dt)
    decay = np.exp(-q * theta * dt)
    expected = decay * w0 + (1 - decay) / theta * np.outer(S, d["z"])  # exact ZOH of (50)
    np.testing.assert_allclose(c.weights, expected, rtol=1e-12, atol=1e-15)


def test_explicit_euler_adaptation():
    c = nb.IblfController(K1, K2, KA, nb.Dcrbf(2), q=5.0, theta=0.2, adapt_scheme="explicit_euler")
    xd, xdd, xddd = ref(0.2)
    c.compute(X1, X2, xd, xdd, xddd)
    d = c.diagnostics()
    S = dcrbf_regressor(d["nn_input"], 2)
    c.adapt(1e-3)
    np.testing.assert_allclose(c.weights, 1e-3 * 5.0 * np.outer(S, d["z"]), rtol=1e-12)


def test_log_blf_closed_form():
    kb = np.array([0.1, 0.1])
    c = nb.LogBlfController(K1, K2, kb)
    xd, xdd, xddd = ref(0.7)
    x1 = xd + np.array([0.05, -0.03])
    tau = c.compute(x1, X2, xd, xdd, xddd)
    e = x1 - xd
    z = X2 - (xdd - np.array(K1) * e)
    np.testing.assert_allclose(tau, -e / (kb**2 - e**2) - np.array(K2) * z, rtol=1e-13)
    with pytest.raises(nb.BarrierReached):
        c.compute(xd + 0.2, X2, xd, xdd, xddd)


def test_out_array_is_written_and_returned():
    c = nb.IblfController.dcrbf(K1, K2, KA)
    xd, xdd, xddd = ref(0.7)
    out = np.empty(2)
    r = c.compute(X1, X2, xd, xdd, xddd, out=out)
    assert r is out
    np.testing.assert_array_equal(out, c.compute(X1, X2, xd, xdd, xddd))


def test_leaving_the_barrier_is_a_typed_exception():
    c = nb.IblfController.dcrbf(K1, K2, KA)
    xd, xdd, xddd = ref(0.0)
    with pytest.raises(nb.BarrierReached) as info:
        c.compute([1.2, 0.0], X2, xd, xdd, xddd)
    err = info.value
    assert (err.joint, err.x1, err.ka) == (0, 1.2, 1.1)
    assert isinstance(err, nb.StepError) and isinstance(err, nb.NeurobarrierError)
    assert isinstance(err, ValueError)
    with pytest.raises(nb.ReferenceOutsideBarrier) as info:
        c.compute(X1, X2, [0.0, 2.5], xdd, xddd)
    assert info.value.joint == 1 and info.value.xd == 2.5


def test_paper_loop_in_python_tracks_inside_the_barrier():
    """The README's plant loop: a double integrator with a gravity-like bias."""
    c = nb.IblfController.dcrbf(K1, K2, KA)
    x1, x2, dt = np.array([0.0, 2.0]), np.zeros(2), 1e-3
    tau = np.empty(2)
    for k in range(2000):
        xd, xdd, xddd = ref(k * dt)
        c.compute(x1, x2, xd, xdd, xddd, out=tau)
        c.adapt(dt)
        x1, x2 = x1 + dt * x2, x2 + dt * (tau - 3.0 * np.cos(x1))
        assert np.all(np.abs(x1) < KA)
    assert np.all(np.abs(c.diagnostics()["e"]) < 0.05)


def test_leaky_integral_law_by_name_closed_form():
    """The laws crate's backstepping + leaky integral through the registry:
    tau = -e - k2 z - w, w' = q (z - theta w) with the exact ZOH update."""
    q, theta, dt = 20.0, 0.05, 1e-3
    c = nb.controller("backstepping_leaky_integral", K1, K2, KA, q_i=q, theta_i=theta)
    assert c.name == "backstepping-leaky-integral"
    assert c.weights.shape == (1, 2)  # the integral reads as one node per joint
    x1, x2 = np.array([0.2, 1.0]), np.array([0.1, -0.3])
    xd, xdd, xddd = np.array([0.1, 1.2]), np.array([0.4, 0.0]), np.array([0.0, -0.5])
    e = x1 - xd
    z = x2 - (xdd - np.array(K1) * e)
    tau = c.compute(x1, x2, xd, xdd, xddd)
    np.testing.assert_allclose(tau, -e - np.array(K2) * z, rtol=0, atol=1e-12)
    c.adapt(dt)
    w = z / theta * (1.0 - np.exp(-q * theta * dt))
    np.testing.assert_allclose(c.weights[0], w, rtol=1e-14, atol=0)
    tau = c.compute(x1, x2, xd, xdd, xddd)
    np.testing.assert_allclose(tau, -e - np.array(K2) * z - w, rtol=0, atol=1e-12)
    np.testing.assert_allclose(c.diagnostics()["tau_i"], -w, rtol=1e-14, atol=0)


def test_controller_by_name_errors():
    with pytest.raises(nb.ConfigError, match="known laws: iblf, log_blf, backstepping"):
        nb.controller("lqr", K1, K2, KA)
    with pytest.raises(nb.ConfigError, match="theta_i"):
        nb.controller("backstepping_leaky_integral", K1, K2, KA, q_i=1.0)
    with pytest.raises(nb.ConfigError, match=r"q_i`\[1\]"):
        nb.controller("backstepping_leaky_integral", K1, K2, KA, q_i=[1.0, -1.0], theta_i=0.1)
    with pytest.raises(nb.ConfigError, match="only used by kind = \"log_blf\""):
        nb.controller("iblf", K1, K2, KA, k_b=[0.1, 0.1])
    # the built-in laws by name equal their classes
    a = nb.controller("backstepping", K1, K2, KA)
    b = nb.BacksteppingController(K1, K2)
    args = [np.array(v) for v in ([0.2, 1.0], [0.1, -0.3], [0.1, 1.2], [0.4, 0.0], [0.0, -0.5])]
    np.testing.assert_array_equal(a.compute(*args), b.compute(*args))
