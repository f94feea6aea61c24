//! The controllers of the `control` crate for Python: `IblfController`
//! (eq. 48 with the adaptive law 50), `LogBlfController` and
//! `BacksteppingController`, each with an optional DCRBF or conventional
//! RBF network (none is the "network off" baseline).
//!
//! The base class `Controller` holds any of them behind the Rust `Controller`
//! trait and has the methods; `IblfController`, `LogBlfController` and
//! `BacksteppingController` are its subclasses with the constructors
//! (`IblfController.dcrbf(...)` is the short one for the paper's case). `compute` copies the five inputs into preallocated buffers and runs
//! the Rust step, which allocates nothing; with `out=` the torque is written
//! into the caller's array, so a step allocates nothing on the Rust side.

use control::{
    AdaptScheme, BacksteppingController, BacksteppingParams, Controller, IblfController,
    IblfParams, InputLayout, LogBlfController, LogBlfParams, NetworkPart, NoNetwork, Reference,
    Tau2Form,
};
use nn::{ConventionalRbf, Dcrbf, LearningGain, RbfNetwork, SigmaModification, Weights};
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{
    check_scalar, col_major_out, read_any_vec, read_matrix_col_major, read_vec, vec_out, write_out,
};
use crate::errors::{config_error, step_error};
use crate::networks::{PyConventionalRbf, PyDcrbf};

/// Any controller of this crate, thread-safe so that the Python object may
/// move between threads.
type DynController = Box<dyn Controller + Send + Sync>;

/// A joint-space torque controller (see the module docs of `neurobarrier`).
#[pyclass(name = "Controller", module = "neurobarrier._native", subclass)]
pub struct PyController {
    ctl: DynController,
    /// `x1, x2, xd, xd_dot, xd_ddot`, each of length n.
    inputs: [Vec<f64>; 5],
    tau: Vec<f64>,
    nodes: usize,
    /// The weights' shape `(nodes, n)` as column-major scratch for the setter.
    wbuf: Vec<f64>,
}

/// Which network a controller gets.
enum Net {
    None,
    Dcrbf(Dcrbf),
    Rbf(ConventionalRbf),
}

/// The adaptive law (50) and the options every controller shares.
struct Options {
    q: f64,
    theta: f64,
    initial_weight: f64,
    layout: InputLayout,
    scheme: AdaptScheme,
}

fn net_of(network: Option<&Bound<'_, PyAny>>) -> PyResult<Net> {
    let Some(obj) = network else {
        return Ok(Net::None);
    };
    if obj.is_none() {
        return Ok(Net::None);
    }
    if let Ok(d) = obj.cast::<PyDcrbf>() {
        return Ok(Net::Dcrbf(d.borrow().net.clone()));
    }
    if let Ok(r) = obj.cast::<PyConventionalRbf>() {
        return Ok(Net::Rbf(r.borrow().net.clone()));
    }
    Err(PyValueError::new_err(
        "network: expected None, a Dcrbf or a ConventionalRbf",
    ))
}

fn part<N: RbfNetwork>(network: N, n: usize, o: &Options) -> NetworkPart<N> {
    let nodes = network.num_nodes();
    NetworkPart {
        network,
        weights: Weights::filled(nodes, n, o.initial_weight),
        law: SigmaModification {
            q: vec![LearningGain::Scalar(o.q); n],
            theta: vec![o.theta; n],
        },
    }
}

/// Builds `$make(Option<NetworkPart<N>>)` for the network in `$net`, boxed.
macro_rules! with_network {
    ($net:expr, $n:expr, $opts:expr, $make:expr) => {{
        let r: Result<DynController, control::ConfigError> = match $net {
            Net::None => {
                $make(None::<NetworkPart<NoNetwork>>).map(|c| Box::new(c) as DynController)
            }
            Net::Dcrbf(d) => $make(Some(part(d, $n, $opts))).map(|c| Box::new(c) as DynController),
            Net::Rbf(r) => $make(Some(part(r, $n, $opts))).map(|c| Box::new(c) as DynController),
        };
        r.map_err(|e| config_error(&e))
    }};
}

fn layout_of(s: &str) -> PyResult<InputLayout> {
    match s {
        // The scenario TOML's spellings; the older paper-numbered ones are aliases.
        "state" | "state_fig2" => Ok(InputLayout::State),
        "error" | "error_eq24" => Ok(InputLayout::Error),
        _ => Err(PyValueError::new_err(format!(
            "input_layout: expected \"state\" or \"error\", got {s:?}"
        ))),
    }
}

fn scheme_of(s: &str) -> PyResult<AdaptScheme> {
    match s {
        "zoh_exact" => Ok(AdaptScheme::ExactZoh),
        "explicit_euler" => Ok(AdaptScheme::ExplicitEuler),
        _ => Err(PyValueError::new_err(format!(
            "adapt_scheme: expected \"zoh_exact\" or \"explicit_euler\", got {s:?}"
        ))),
    }
}

fn tau2_of(s: &str, z_threshold: f64) -> PyResult<Tau2Form> {
    match s {
        "moore_penrose" => Ok(Tau2Form::MoorePenrose { z_threshold }),
        "smooth" => Ok(Tau2Form::Smooth),
        _ => Err(PyValueError::new_err(format!(
            "tau2: expected \"moore_penrose\" or \"smooth\", got {s:?}"
        ))),
    }
}

#[allow(clippy::too_many_arguments)]
fn options(
    q: f64,
    theta: f64,
    initial_weight: f64,
    input_layout: &str,
    adapt_scheme: &str,
) -> PyResult<Options> {
    check_scalar("q", q)?;
    check_scalar("theta", theta)?;
    check_scalar("initial_weight", initial_weight)?;
    Ok(Options {
        q,
        theta,
        initial_weight,
        layout: layout_of(input_layout)?,
        scheme: scheme_of(adapt_scheme)?,
    })
}

impl PyController {
    fn wrap(ctl: DynController) -> Self {
        let n = ctl.dof();
        let wlen = ctl.adaptive_len();
        Self {
            nodes: wlen.checked_div(n).unwrap_or(0),
            inputs: std::array::from_fn(|_| vec![0.0; n]),
            tau: vec![0.0; n],
            wbuf: vec![0.0; wlen],
            ctl,
        }
    }
}

/// The iBLF controller (48): `τ = −Ŵᵀ S(Z) + τ2`, barrier `|x1_i| < ka_i`.
#[allow(clippy::too_many_arguments)]
fn iblf_controller(
    k1: &Bound<'_, PyAny>,
    k2: &Bound<'_, PyAny>,
    ka: &Bound<'_, PyAny>,
    network: Option<&Bound<'_, PyAny>>,
    q: f64,
    theta: f64,
    initial_weight: f64,
    tau2: &str,
    z_threshold: f64,
    input_layout: &str,
    adapt_scheme: &str,
) -> PyResult<PyController> {
    let params = IblfParams {
        k1: read_any_vec(k1, "k1")?,
        k2: read_any_vec(k2, "k2")?,
        ka: read_any_vec(ka, "ka")?,
    };
    let n = params.ka.len();
    let form = tau2_of(tau2, z_threshold)?;
    let o = options(q, theta, initial_weight, input_layout, adapt_scheme)?;
    let ctl = with_network!(net_of(network)?, n, &o, |p| {
        IblfController::new(params.clone(), p, form, o.layout)
            .map(|c| c.with_adapt_scheme(o.scheme))
    })?;
    Ok(PyController::wrap(ctl))
}

#[pymethods]
impl PyController {
    /// Number of joints n.
    #[getter]
    fn dof(&self) -> usize {
        self.ctl.dof()
    }

    /// The law's identifier: "iblf", "iblf-no-nn", "log-blf", "backstepping", …
    #[getter]
    fn name(&self) -> &'static str {
        self.ctl.name()
    }

    /// Network nodes (regressor length; 0 without a network).
    #[getter]
    fn nodes(&self) -> usize {
        self.nodes
    }

    /// Torque `τ` (N·m, shape `(n,)`) at one sample from `x1` (rad), `x2`
    /// (rad/s) and the reference `xd` (rad), `xd_dot` (rad/s), `xd_ddot`
    /// (rad/s²), each float64 of shape `(n,)`. With `out` (float64 `(n,)`)
    /// the torque is written there and `out` is returned. Holds `S(Z)` and
    /// `z` for `adapt`. Raises `BarrierReached`, `ReferenceOutsideBarrier`
    /// or `NonFiniteError` instead of returning NaN.
    #[pyo3(signature = (x1, x2, xd, xd_dot, xd_ddot, out=None))]
    #[allow(clippy::too_many_arguments)]
    fn compute<'py>(
        &mut self,
        py: Python<'py>,
        x1: &Bound<'py, PyAny>,
        x2: &Bound<'py, PyAny>,
        xd: &Bound<'py, PyAny>,
        xd_dot: &Bound<'py, PyAny>,
        xd_ddot: &Bound<'py, PyAny>,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let [b1, b2, bd, bdd, bddd] = &mut self.inputs;
        read_vec(x1, "x1", b1)?;
        read_vec(x2, "x2", b2)?;
        read_vec(xd, "xd", bd)?;
        read_vec(xd_dot, "xd_dot", bdd)?;
        read_vec(xd_ddot, "xd_ddot", bddd)?;
        let r = Reference {
            xd: bd,
            xd_dot: bdd,
            xd_ddot: bddd,
        };
        self.ctl
            .compute(b1, b2, &r, &mut self.tau)
            .map_err(|e| step_error(py, &e))?;
        match out {
            Some(o) => write_out(o, &self.tau),
            None => Ok(vec_out(py, &self.tau)),
        }
    }

    /// Advances the weights by one controller period `dt ≥ 0` (s) by the
    /// adaptive law (50) with `S(Z)` and `z` of the last `compute` held.
    fn adapt(&mut self, dt: f64) -> PyResult<()> {
        if !(dt.is_finite() && dt >= 0.0) {
            return Err(PyValueError::new_err(format!(
                "dt: expected a finite period >= 0 s, got {dt}"
            )));
        }
        self.ctl.adapt(dt);
        Ok(())
    }

    /// Quantities of the last successful compute: `e` (rad), `z` (rad/s),
    /// `alpha` (rad/s), `alpha_dot` (rad/s²), `tau1`, `tau2` (N·m),
    /// `weight_norms` (‖Ŵ_γ‖), each shape `(n,)`; `nn_input` (shape `(4n,)`,
    /// empty without a network) and `v1` (float).
    fn diagnostics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = self.ctl.diagnostics();
        let out = PyDict::new(py);
        out.set_item("e", vec_out(py, &d.e))?;
        out.set_item("z", vec_out(py, &d.z))?;
        out.set_item("alpha", vec_out(py, &d.alpha))?;
        out.set_item("alpha_dot", vec_out(py, &d.alpha_dot))?;
        out.set_item("tau1", vec_out(py, &d.tau1))?;
        out.set_item("tau2", vec_out(py, &d.tau2))?;
        out.set_item("v1", d.v1)?;
        out.set_item("weight_norms", vec_out(py, &d.weight_norms))?;
        out.set_item("nn_input", vec_out(py, &d.nn_input))?;
        Ok(out)
    }

    /// The weights `Ŵ` as a new float64 array of shape `(nodes, n)`;
    /// column γ drives joint γ. Assign an array of the same shape to set them.
    #[getter]
    fn weights<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        col_major_out(py, self.nodes, self.ctl.dof(), self.ctl.adaptive_state())
    }

    #[setter]
    fn set_weights(&mut self, w: &Bound<'_, PyAny>) -> PyResult<()> {
        read_matrix_col_major(w, "weights", self.nodes, self.ctl.dof(), &mut self.wbuf)?;
        self.ctl.adaptive_state_mut().copy_from_slice(&self.wbuf);
        Ok(())
    }

    fn __repr__(&self) -> String {
        format!(
            "Controller(name={:?}, dof={}, nodes={})",
            self.ctl.name(),
            self.ctl.dof(),
            self.nodes
        )
    }
}

/// The iBLF adaptive neural controller of Xia et al. (2019), eq. (48):
/// `τ = −Ŵᵀ S(Z) + τ2` with the virtual control (11), `τ2` (15) and the
/// adaptive law (50); the barrier is `|x1_i| < ka_i`.
#[pyclass(name = "IblfController", module = "neurobarrier._native", extends = PyController)]
pub struct PyIblfController;

#[pymethods]
impl PyIblfController {
    /// Gains `k1` (1/s, > 0), `k2` (> 1, condition 57), barrier `ka` (rad),
    /// each of length n; `network` a `Dcrbf`, a `ConventionalRbf` (input
    /// dimension 4n) or `None` (no network: `τ1 = 0`). Law (50): `Q = q·I`,
    /// `θ = theta ∈ (0, √2)` (58), `Ŵ(0) = initial_weight`. `tau2`:
    /// "moore_penrose" (15) or "smooth" (erratum 5); `input_layout`:
    /// "state" (`ξ_i = [x1, x2, α, α̇]`, Fig. 2) or "error" (`[e, z, α, α̇]`, eqs 24–26);
    /// `adapt_scheme`: "zoh_exact" or "explicit_euler".
    #[new]
    #[pyo3(signature = (k1, k2, ka, network=None, *, q=10.0, theta=0.1, initial_weight=0.0,
        tau2="moore_penrose", z_threshold=control::DEFAULT_Z_THRESHOLD,
        input_layout="state", adapt_scheme="zoh_exact"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        k1: &Bound<'_, PyAny>,
        k2: &Bound<'_, PyAny>,
        ka: &Bound<'_, PyAny>,
        network: Option<&Bound<'_, PyAny>>,
        q: f64,
        theta: f64,
        initial_weight: f64,
        tau2: &str,
        z_threshold: f64,
        input_layout: &str,
        adapt_scheme: &str,
    ) -> PyResult<PyClassInitializer<Self>> {
        let c = iblf_controller(
            k1,
            k2,
            ka,
            network,
            q,
            theta,
            initial_weight,
            tau2,
            z_threshold,
            input_layout,
            adapt_scheme,
        )?;
        Ok(PyClassInitializer::from(c).add_subclass(Self))
    }

    /// The paper's case in one call: iBLF with a DCRBF of `n·m⁴` nodes
    /// (centres `levels` per input, width `Δ`; the paper: `(-1, 1)`, `√2`,
    /// 32 nodes for n = 2), `Q = q·I`, `θ`, the paper's `τ2` (15).
    #[staticmethod]
    #[pyo3(signature = (k1, k2, ka, *, levels=None, width=std::f64::consts::SQRT_2,
        normalise=false, q=10.0, theta=0.1, initial_weight=0.0, tau2="moore_penrose"))]
    #[allow(clippy::too_many_arguments)]
    fn dcrbf(
        py: Python<'_>,
        k1: &Bound<'_, PyAny>,
        k2: &Bound<'_, PyAny>,
        ka: &Bound<'_, PyAny>,
        levels: Option<&Bound<'_, PyAny>>,
        width: f64,
        normalise: bool,
        q: f64,
        theta: f64,
        initial_weight: f64,
        tau2: &str,
    ) -> PyResult<Py<Self>> {
        let n = read_any_vec(ka, "ka")?.len();
        let net = Bound::new(py, PyDcrbf::build(n, levels, width, 4, normalise)?)?;
        let c = iblf_controller(
            k1,
            k2,
            ka,
            Some(net.as_any()),
            q,
            theta,
            initial_weight,
            tau2,
            control::DEFAULT_Z_THRESHOLD,
            "state",
            "zoh_exact",
        )?;
        Py::new(py, PyClassInitializer::from(c).add_subclass(Self))
    }
}

/// The log-type barrier baseline (He, Chen & Yin 2016): barrier `|e_i| < kb_i`,
/// `τ_i = −e_i/(kb_i² − e_i²) − k2_i z_i − Ŵ_iᵀ S(Z)`.
#[pyclass(name = "LogBlfController", module = "neurobarrier._native", extends = PyController)]
pub struct PyLogBlfController;

#[pymethods]
impl PyLogBlfController {
    /// Gains `k1` (1/s), `k2` (> 1), error barrier `kb` (rad; suggested
    /// `ka − k_c1`), each of length n; the other arguments as for `IblfController`.
    #[new]
    #[pyo3(signature = (k1, k2, kb, network=None, *, q=10.0, theta=0.1, initial_weight=0.0,
        input_layout="state", adapt_scheme="zoh_exact"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        k1: &Bound<'_, PyAny>,
        k2: &Bound<'_, PyAny>,
        kb: &Bound<'_, PyAny>,
        network: Option<&Bound<'_, PyAny>>,
        q: f64,
        theta: f64,
        initial_weight: f64,
        input_layout: &str,
        adapt_scheme: &str,
    ) -> PyResult<PyClassInitializer<Self>> {
        let params = LogBlfParams {
            k1: read_any_vec(k1, "k1")?,
            k2: read_any_vec(k2, "k2")?,
            kb: read_any_vec(kb, "kb")?,
        };
        let n = params.kb.len();
        let o = options(q, theta, initial_weight, input_layout, adapt_scheme)?;
        let ctl = with_network!(net_of(network)?, n, &o, |p| {
            LogBlfController::new(params.clone(), p, o.layout)
                .map(|c| c.with_adapt_scheme(o.scheme))
        })?;
        Ok(PyClassInitializer::from(PyController::wrap(ctl)).add_subclass(Self))
    }
}

/// Backstepping without a barrier: `τ_i = −e_i − k2_i z_i − Ŵ_iᵀ S(Z)`.
#[pyclass(name = "BacksteppingController", module = "neurobarrier._native", extends = PyController)]
pub struct PyBacksteppingController;

#[pymethods]
impl PyBacksteppingController {
    /// Gains `k1` (1/s), `k2` (> 1), each of length n; the other arguments
    /// as for `IblfController`.
    #[new]
    #[pyo3(signature = (k1, k2, network=None, *, q=10.0, theta=0.1, initial_weight=0.0,
        input_layout="state", adapt_scheme="zoh_exact"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        k1: &Bound<'_, PyAny>,
        k2: &Bound<'_, PyAny>,
        network: Option<&Bound<'_, PyAny>>,
        q: f64,
        theta: f64,
        initial_weight: f64,
        input_layout: &str,
        adapt_scheme: &str,
    ) -> PyResult<PyClassInitializer<Self>> {
        let params = BacksteppingParams {
            k1: read_any_vec(k1, "k1")?,
            k2: read_any_vec(k2, "k2")?,
        };
        let n = params.k1.len();
        let o = options(q, theta, initial_weight, input_layout, adapt_scheme)?;
        let ctl = with_network!(net_of(network)?, n, &o, |p| {
            BacksteppingController::new(params.clone(), p, o.layout)
                .map(|c| c.with_adapt_scheme(o.scheme))
        })?;
        Ok(PyClassInitializer::from(PyController::wrap(ctl)).add_subclass(Self))
    }
}
