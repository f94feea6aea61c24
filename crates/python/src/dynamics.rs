//! `neurobarrier.Model`: a URDF robot with its own workspace, and the
//! rigid-body algorithms under the names Pinocchio uses.
//!
//! The Python object owns a `robot_model::Model` and its `Data`, so one
//! object is one (model, data) pair of Pinocchio. Every method checks its
//! arguments (float64, shape `(nv,)`, finite) before calling the Rust
//! algorithm, copies them into preallocated buffers and returns new float64
//! arrays. Units are SI: rad, rad/s, rad/s², m, kg, N·m (N, m for prismatic
//! joints). The results are those of the Rust functions, bit for bit.

use std::path::PathBuf;
use std::sync::Arc;

use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use robot_model::{Data, JointKind, LinkId, LoadOptions, Model, ReferenceFrame};

use crate::arrays::{read_vec, row_major_out, vec_out};
use crate::errors::model_error;

/// A robot loaded from URDF together with its workspace (Pinocchio's Model + Data).
#[pyclass(name = "Model", module = "neurobarrier._native")]
pub struct PyModel {
    model: Arc<Model>,
    data: Data,
    q: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    /// `6 × nv` row-major scratch for `frame_jacobian`'s result (copied into
    /// the NumPy array; kept so a call allocates nothing of its own).
    rows: Vec<f64>,
    /// The last frame name `frame_jacobian` resolved and its link: a loop
    /// that passes the same `str` object skips the name search (a Python
    /// `str` is immutable, so the identity check is exact).
    last_frame: Option<(Py<pyo3::types::PyString>, LinkId)>,
}

fn load_options(
    lock: Option<&Bound<'_, PyDict>>,
    gravity: Option<&Bound<'_, PyAny>>,
    strict_inertia: bool,
) -> PyResult<LoadOptions> {
    let mut opts = LoadOptions::default().strict_inertia(strict_inertia);
    if let Some(lock) = lock {
        // a snapshot of the items: a value's __float__ may change the dict
        for item in lock.items().iter() {
            let (k, v): (Bound<'_, PyAny>, Bound<'_, PyAny>) = item.extract()?;
            let joint: String = k
                .extract()
                .map_err(|_| PyValueError::new_err("lock: keys must be joint names (str)"))?;
            let pos: f64 = v.extract().map_err(|cause| {
                let e = PyValueError::new_err(format!(
                    "lock[{:?}]: expected a position (float)",
                    crate::errors::capped(&joint)
                ));
                e.set_cause(v.py(), Some(cause));
                e
            })?;
            opts = opts.lock(&joint, pos);
        }
    }
    if let Some(g) = gravity {
        let mut v = [0.0; 3];
        read_vec(g, "gravity", &mut v)?;
        opts = opts.gravity(nalgebra::Vector3::new(v[0], v[1], v[2]));
    }
    Ok(opts)
}

/// Refuses a result with a NaN or infinite entry computed from finite
/// inputs (they were checked on the way in): `NonFiniteError` (attributes
/// `what` = `"result"`, `joint` = the entry) naming the call, the entry,
/// the input of largest magnitude and why — f64 overflows in the products
/// of the algorithm (`v·v` past about 1.3e154, `M·a` past about 1e308).
fn finite_result(call: &str, result: &[f64], inputs: &[(&str, &[f64])]) -> PyResult<()> {
    let Some(i) = result.iter().position(|x| !x.is_finite()) else {
        return Ok(());
    };
    let (name, k, x) = inputs
        .iter()
        .flat_map(|(name, v)| v.iter().enumerate().map(move |(k, x)| (*name, k, *x)))
        .max_by(|a, b| a.2.abs().total_cmp(&b.2.abs()))
        .unwrap_or(("-", 0, 0.0));
    let err = crate::errors::NonFiniteError::new_err(format!(
        "{call}: the result is not finite (entry {i} is {:e}) although every input is finite: the inputs overflow f64 inside the algorithm (largest input {name}[{k}] = {x:e}; velocities past about 1.3e154 overflow v·v, accelerations or torques past about 1e308 overflow M·a)",
        result[i]
    ));
    Python::attach(|py| {
        let value = err.value(py);
        value.setattr("what", "result")?;
        value.setattr("joint", i)
    })?;
    Err(err)
}

impl PyModel {
    fn wrap(model: Model) -> Self {
        let n = model.nv();
        let data = Data::new(&model);
        Self {
            model: Arc::new(model),
            data,
            q: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
            rows: vec![0.0; 6 * n],
            last_frame: None,
        }
    }

    /// The link named by `frame`: a link name (`str`) or a frame id (`int`,
    /// the link's index in `link_names`). Errors name the argument.
    fn link(&self, frame: &Bound<'_, PyAny>) -> PyResult<LinkId> {
        // a str is read in place (no copy, no failed extraction on the way)
        if let Ok(s) = frame.cast::<pyo3::types::PyString>() {
            let name = s.to_cow()?;
            let name: &str = &name;
            return self.model.link_id(name).ok_or_else(|| {
                PyValueError::new_err(format!(
                    "frame: no link named {:?}; the links are {}",
                    crate::errors::capped(name),
                    self.model.link_names().collect::<Vec<_>>().join(", ")
                ))
            });
        }
        if frame.is_instance_of::<pyo3::types::PyBool>() {
            return Err(pyo3::exceptions::PyTypeError::new_err(
                "frame: expected a link name (str) or a frame id (int), got bool",
            ));
        }
        if let Ok(id) = frame.extract::<i64>() {
            let n = self.model.num_links();
            return usize::try_from(id)
                .ok()
                .and_then(|i| self.model.link_at(i))
                .ok_or_else(|| {
                    PyValueError::new_err(format!(
                        "frame: id {id} is out of range: the frame ids are 0..{n} (the indices of link_names)"
                    ))
                });
        }
        Err(pyo3::exceptions::PyTypeError::new_err(format!(
            "frame: expected a link name (str) or a frame id (int), got {}",
            crate::arrays::type_name(frame)
        )))
    }

    /// One value per moving joint, from its limits, as a `(nv,)` array.
    fn per_joint<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&robot_model::JointLimits) -> f64,
    ) -> Bound<'py, PyArray1<f64>> {
        let v: Vec<f64> = self.model.joints().iter().map(|j| f(&j.limits)).collect();
        vec_out(py, &v)
    }

    fn matrix<'py>(
        py: Python<'py>,
        m: &nalgebra::DMatrix<f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (r, c) = m.shape();
        let mut rows = Vec::with_capacity(r * c);
        for i in 0..r {
            for j in 0..c {
                rows.push(m[(i, j)]);
            }
        }
        row_major_out(py, r, c, &rows)
    }
}

#[pymethods]
impl PyModel {
    /// Loads a URDF file. `lock` maps joint names to the position (rad or m)
    /// they are fixed at; `gravity` is the world-frame gravity (m/s², default
    /// `[0, 0, -9.81]`); `strict_inertia` is `LoadOptions::strict_inertia`
    /// (refuse physically suspect inertias — non-PSD, triangle-violating, a
    /// tensor without mass — that load by default with a `ModelWarning`).
    /// Raises `ModelError` carrying the loader's message; issues one
    /// `ModelWarning` per load warning (`Model::warnings`).
    #[staticmethod]
    #[pyo3(signature = (path, lock=None, gravity=None, strict_inertia=false))]
    fn from_urdf(
        py: Python<'_>,
        path: PathBuf,
        lock: Option<&Bound<'_, PyDict>>,
        gravity: Option<&Bound<'_, PyAny>>,
        strict_inertia: bool,
    ) -> PyResult<Self> {
        let opts = load_options(lock, gravity, strict_inertia)?;
        let model = Model::from_urdf_file(&path, &opts).map_err(|e| model_error(&e))?;
        crate::errors::warn_model(py, &model)?;
        Ok(Self::wrap(model))
    }

    /// Loads a URDF document from a string (errors name the source `<string>`).
    #[staticmethod]
    #[pyo3(signature = (text, lock=None, gravity=None, strict_inertia=false))]
    fn from_urdf_string(
        py: Python<'_>,
        text: &str,
        lock: Option<&Bound<'_, PyDict>>,
        gravity: Option<&Bound<'_, PyAny>>,
        strict_inertia: bool,
    ) -> PyResult<Self> {
        let opts = load_options(lock, gravity, strict_inertia)?;
        let model = Model::from_urdf_str(text, &opts).map_err(|e| model_error(&e))?;
        crate::errors::warn_model(py, &model)?;
        Ok(Self::wrap(model))
    }

    /// The URDF robot name.
    #[getter]
    fn name(&self) -> &str {
        self.model.name()
    }

    /// Number of position coordinates (= nv: one-DOF joints only).
    #[getter]
    fn nq(&self) -> usize {
        self.model.nq()
    }

    /// Number of velocity coordinates (moving joints).
    #[getter]
    fn nv(&self) -> usize {
        self.model.nv()
    }

    /// Moving joint names in `q` order (depth-first order of the URDF tree).
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.model.joint_names().map(str::to_owned).collect()
    }

    /// Every URDF link name (frames for `frame_placement`/`frame_jacobian`).
    #[getter]
    fn link_names(&self) -> Vec<String> {
        self.model.link_names().map(str::to_owned).collect()
    }

    /// The moving joints: a list of dicts with `name`, `kind` ("revolute",
    /// "continuous", "prismatic"), `index`, `lower`, `upper` (rad or m),
    /// `velocity` (rad/s or m/s) and `effort` (N·m or N); `None` where the
    /// URDF gives no limit.
    #[getter]
    fn joints<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let list = PyList::empty(py);
        for j in self.model.joints() {
            let d = PyDict::new(py);
            d.set_item("name", &j.name)?;
            d.set_item("kind", kind_name(j.kind))?;
            d.set_item("index", j.index)?;
            d.set_item("lower", j.limits.position.map(|p| p.0))?;
            d.set_item("upper", j.limits.position.map(|p| p.1))?;
            d.set_item("velocity", j.limits.velocity)?;
            d.set_item("effort", j.limits.effort)?;
            list.append(d)?;
        }
        Ok(list)
    }

    /// The moving joints in Pinocchio's order: entry `k` is the index (into
    /// `joint_names`) of Pinocchio's joint `k + 1` for the same URDF
    /// (`buildModelFromUrdf`, fixed base; locked joints absent as in
    /// `buildReducedModel`). `neurobarrier.pinocchio.Layout` maps states
    /// with it.
    #[getter]
    fn pinocchio_order(&self) -> Vec<usize> {
        self.model.pinocchio_order().to_vec()
    }

    /// The mimic joints (followers, not in `joint_names`): a list of dicts
    /// with `name`, `kind`, `mimicked` (the joint its `<mimic>` names),
    /// `joint` (the index in `q` of the independent joint that drives it),
    /// `ratio` and `offset` (composed along a chain: `q_follower = ratio ·
    /// q[joint] + offset`, rad or m). Empty without mimic joints.
    #[getter]
    fn mimic_joints<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let list = PyList::empty(py);
        for m in self.model.mimic_joints() {
            let d = PyDict::new(py);
            d.set_item("name", &m.name)?;
            d.set_item("kind", kind_name(m.kind))?;
            d.set_item("mimicked", &m.mimicked)?;
            d.set_item("joint", m.joint)?;
            d.set_item("ratio", m.ratio)?;
            d.set_item("offset", m.offset)?;
            list.append(d)?;
        }
        Ok(list)
    }

    /// Lower position limits, shape `(nv,)` (rad or m; `-inf` where none).
    #[getter]
    fn lower_position_limit<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.per_joint(py, |l| l.position.map_or(f64::NEG_INFINITY, |p| p.0))
    }

    /// Upper position limits, shape `(nv,)` (rad or m; `inf` where none).
    #[getter]
    fn upper_position_limit<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.per_joint(py, |l| l.position.map_or(f64::INFINITY, |p| p.1))
    }

    /// Velocity limits, shape `(nv,)` (rad/s or m/s; `inf` where none).
    #[getter]
    fn velocity_limit<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.per_joint(py, |l| l.velocity.unwrap_or(f64::INFINITY))
    }

    /// Effort limits, shape `(nv,)` (N·m or N; `inf` where none).
    #[getter]
    fn effort_limit<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.per_joint(py, |l| l.effort.unwrap_or(f64::INFINITY))
    }

    /// Gravity in the world frame, shape `(3,)`, m/s².
    #[getter]
    fn gravity_vector<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let g = self.model.gravity();
        vec_out(py, &[g[0], g[1], g[2]])
    }

    /// Total mass of the robot (kg), payloads included.
    #[getter]
    fn total_mass(&self) -> f64 {
        self.model.total_mass()
    }

    /// Inverse dynamics `τ = M(q) a + C(q, v) v + g(q)`, shape `(nv,)` (N·m).
    fn rnea<'py>(
        &mut self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
        a: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        if crate::batch::is_batch(q) {
            return crate::batch::eval(
                py,
                &self.model,
                crate::batch::Algorithm::Rnea,
                &[("q", q), ("v", v), ("a", a)],
            );
        }
        read_vec(q, "q", &mut self.q)?;
        read_vec(v, "v", &mut self.v)?;
        read_vec(a, "a", &mut self.a)?;
        let t = robot_model::rnea(&self.model, &mut self.data, &self.q, &self.v, &self.a);
        finite_result(
            "rnea",
            t.as_slice(),
            &[("q", &self.q), ("v", &self.v), ("a", &self.a)],
        )?;
        Ok(vec_out(py, t.as_slice()).into_any())
    }

    /// The joint-torque regressor `Y(q, v, a)`, shape `(nv, 10 nv)`, with
    /// `Y @ dynamic_parameters() == rnea(q, v, a)` (gravity included;
    /// Pinocchio's `computeJointTorqueRegressor`). Columns `10k … 10k+9` are
    /// body k's parameters, in the order of `dynamic_parameters()`.
    fn joint_torque_regressor<'py>(
        &mut self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
        a: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        read_vec(q, "q", &mut self.q)?;
        read_vec(v, "v", &mut self.v)?;
        read_vec(a, "a", &mut self.a)?;
        let y = robot_model::joint_torque_regressor(
            &self.model,
            &mut self.data,
            &self.q,
            &self.v,
            &self.a,
        );
        finite_result(
            "joint_torque_regressor",
            y.as_slice(),
            &[("q", &self.q), ("v", &self.v), ("a", &self.a)],
        )?;
        Self::matrix(py, y)
    }

    /// The 10 standard inertial parameters of every body, shape `(10 nv,)`:
    /// per body `[m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]`
    /// (kg, kg·m, kg·m²), the inertia about the origin of the URDF joint
    /// frame in its axes; links welded through fixed or locked joints and
    /// payloads count in their body (Pinocchio's
    /// `model.inertias[j].toDynamicParameters()`).
    fn dynamic_parameters<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_out(py, &robot_model::dynamic_parameters(&self.model))
    }

    /// The full symmetric joint-space mass matrix `M(q)`, shape `(nv, nv)` (kg·m²).
    fn crba<'py>(&mut self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        if crate::batch::is_batch(q) {
            return crate::batch::eval(py, &self.model, crate::batch::Algorithm::Crba, &[("q", q)]);
        }
        read_vec(q, "q", &mut self.q)?;
        let m = robot_model::crba(&self.model, &mut self.data, &self.q);
        finite_result("crba", m.as_slice(), &[("q", &self.q)])?;
        Self::matrix(py, m).map(Bound::into_any)
    }

    /// `C(q, v) v + g(q)`, shape `(nv,)` (N·m).
    fn nonlinear_effects<'py>(
        &mut self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        if crate::batch::is_batch(q) {
            return crate::batch::eval(
                py,
                &self.model,
                crate::batch::Algorithm::NonlinearEffects,
                &[("q", q), ("v", v)],
            );
        }
        read_vec(q, "q", &mut self.q)?;
        read_vec(v, "v", &mut self.v)?;
        let h = robot_model::nonlinear_effects(&self.model, &mut self.data, &self.q, &self.v);
        finite_result(
            "nonlinear_effects",
            h.as_slice(),
            &[("q", &self.q), ("v", &self.v)],
        )?;
        Ok(vec_out(py, h.as_slice()).into_any())
    }

    /// The generalized gravity `g(q)`, shape `(nv,)` (N·m).
    fn gravity<'py>(
        &mut self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        if crate::batch::is_batch(q) {
            return crate::batch::eval(
                py,
                &self.model,
                crate::batch::Algorithm::Gravity,
                &[("q", q)],
            );
        }
        read_vec(q, "q", &mut self.q)?;
        let g = robot_model::generalized_gravity(&self.model, &mut self.data, &self.q);
        Ok(vec_out(py, g.as_slice()).into_any())
    }

    /// Same as `gravity(q)` (Pinocchio's `computeGeneralizedGravity`).
    fn generalized_gravity<'py>(
        &mut self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.gravity(py, q)
    }

    /// The Coriolis matrix `C(q, v)` with `Ṁ − 2C` skew, shape `(nv, nv)` (N·m·s).
    fn coriolis_matrix<'py>(
        &mut self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        if crate::batch::is_batch(q) {
            return crate::batch::eval(
                py,
                &self.model,
                crate::batch::Algorithm::CoriolisMatrix,
                &[("q", q), ("v", v)],
            );
        }
        read_vec(q, "q", &mut self.q)?;
        read_vec(v, "v", &mut self.v)?;
        let c = robot_model::coriolis_matrix(&self.model, &mut self.data, &self.q, &self.v);
        finite_result(
            "coriolis_matrix",
            c.as_slice(),
            &[("q", &self.q), ("v", &self.v)],
        )?;
        Self::matrix(py, c).map(Bound::into_any)
    }

    /// Forward dynamics by ABA, `q̈ = M⁻¹(τ − C v − g)`, shape `(nv,)` (rad/s²).
    fn aba<'py>(
        &mut self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        if crate::batch::is_batch(q) {
            return crate::batch::eval(
                py,
                &self.model,
                crate::batch::Algorithm::Aba,
                &[("q", q), ("v", v), ("tau", tau)],
            );
        }
        read_vec(q, "q", &mut self.q)?;
        read_vec(v, "v", &mut self.v)?;
        read_vec(tau, "tau", &mut self.a)?;
        let dd =
            robot_model::forward_dynamics(&self.model, &mut self.data, &self.q, &self.v, &self.a);
        finite_result(
            "aba",
            dd.as_slice(),
            &[("q", &self.q), ("v", &self.v), ("tau", &self.a)],
        )?;
        Ok(vec_out(py, dd.as_slice()).into_any())
    }

    /// Same as `aba(q, v, tau)`.
    fn forward_dynamics<'py>(
        &mut self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.aba(py, q, v, tau)
    }

    /// World placement of link `frame` (a link name or a frame id, the
    /// index in `link_names`) as a 4×4 homogeneous transform (m).
    fn frame_placement<'py>(
        &mut self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let link = self.link(frame)?;
        read_vec(q, "q", &mut self.q)?;
        robot_model::forward_kinematics(&self.model, &mut self.data, &self.q);
        let h = self.data.placement(link).to_homogeneous();
        let mut rows = Vec::with_capacity(16);
        for i in 0..4 {
            for j in 0..4 {
                rows.push(h[(i, j)]);
            }
        }
        row_major_out(py, 4, 4, &rows)
    }

    /// The 6 × nv Jacobian of link `frame` (a link name or a frame id, the
    /// index in `link_names`), rows `[v; ω]`, in Pinocchio's
    /// `reference_frame` convention: `"LOCAL_WORLD_ALIGNED"` (default: the
    /// velocity of the link's origin and its angular velocity in world
    /// axes), `"LOCAL"` (both in the link's own axes) or `"WORLD"` (the
    /// spatial velocity at the world origin, `v + p × ω`, in world axes).
    /// `pinocchio.ReferenceFrame` values are accepted too.
    #[pyo3(signature = (q, frame, reference_frame=None))]
    fn frame_jacobian<'py>(
        &mut self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: &Bound<'py, PyAny>,
        reference_frame: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let link = match &self.last_frame {
            Some((name, id)) if frame.is(name) => *id,
            _ => {
                let id = self.link(frame)?;
                self.last_frame = frame
                    .cast::<pyo3::types::PyString>()
                    .ok()
                    .map(|s| (s.clone().unbind(), id));
                id
            }
        };
        let rf = reference_frame_of(reference_frame)?;
        read_vec(q, "q", &mut self.q)?;
        let j = robot_model::frame_jacobian_in(&self.model, &mut self.data, &self.q, link, rf);
        // row-major through the kept scratch into one C-ordered NumPy array
        // (row_major_out copies into a NumPy allocation, with no registered
        // borrow)
        let n = j.ncols();
        for (r, row) in self.rows.chunks_exact_mut(n.max(1)).take(6).enumerate() {
            for (c, x) in row.iter_mut().enumerate() {
                *x = j[(r, c)];
            }
        }
        row_major_out(py, 6, n, &self.rows)
    }

    /// Kinetic energy `½ vᵀ M(q) v` (J).
    fn kinetic_energy(&mut self, q: &Bound<'_, PyAny>, v: &Bound<'_, PyAny>) -> PyResult<f64> {
        read_vec(q, "q", &mut self.q)?;
        read_vec(v, "v", &mut self.v)?;
        let t = robot_model::kinetic_energy(&self.model, &mut self.data, &self.q, &self.v);
        finite_result("kinetic_energy", &[t], &[("q", &self.q), ("v", &self.v)])?;
        Ok(t)
    }

    /// Potential energy `−Σ mᵢ gᵀ cᵢ` (J). By default over every link,
    /// including those welded to the fixed root (a constant);
    /// `convention="pinocchio"` leaves them out, as Pinocchio's
    /// `computePotentialEnergy` does (the two differ by a constant, e.g.
    /// 1.407 J on the Kinova Gen3: its base_link's 1.697 kg at 0.0845 m).
    #[pyo3(signature = (q, convention="all_links"))]
    fn potential_energy(&mut self, q: &Bound<'_, PyAny>, convention: &str) -> PyResult<f64> {
        let without_root = match convention {
            "all_links" => false,
            "pinocchio" => true,
            other => {
                return Err(PyValueError::new_err(format!(
                    "convention: {:?} is not \"all_links\" or \"pinocchio\"",
                    crate::errors::capped(other)
                )));
            }
        };
        read_vec(q, "q", &mut self.q)?;
        let v = robot_model::potential_energy(&self.model, &mut self.data, &self.q);
        Ok(if without_root {
            v - robot_model::root_potential_energy(&self.model)
        } else {
            v
        })
    }

    fn __repr__(&self) -> String {
        format!(
            "Model(name={:?}, nv={})",
            self.model.name(),
            self.model.nv()
        )
    }
}

/// `reference_frame`: `None` (LOCAL_WORLD_ALIGNED), one of the three names
/// (any case), or an object whose `name` is one (`pinocchio.ReferenceFrame`).
fn reference_frame_of(obj: Option<&Bound<'_, PyAny>>) -> PyResult<ReferenceFrame> {
    let Some(obj) = obj else {
        return Ok(ReferenceFrame::LocalWorldAligned);
    };
    if let Ok(s) = obj.cast::<pyo3::types::PyString>()
        && let Ok(name) = s.to_cow()
    {
        return reference_frame_named(&name);
    }
    let name: String = match obj.extract::<String>() {
        Ok(s) => s,
        Err(_) => obj
            .getattr("name")
            .and_then(|n| n.extract::<String>())
            .map_err(|_| {
                pyo3::exceptions::PyTypeError::new_err(format!(
                    "reference_frame: expected \"LOCAL\", \"WORLD\" or \"LOCAL_WORLD_ALIGNED\" (or a pinocchio.ReferenceFrame), got {}",
                    crate::arrays::type_name(obj)
                ))
            })?,
    };
    reference_frame_named(&name)
}

/// `"LOCAL"`, `"WORLD"` or `"LOCAL_WORLD_ALIGNED"` (any case) as a
/// [`ReferenceFrame`].
fn reference_frame_named(name: &str) -> PyResult<ReferenceFrame> {
    let exact = match name {
        "LOCAL" => Some(ReferenceFrame::Local),
        "WORLD" => Some(ReferenceFrame::World),
        "LOCAL_WORLD_ALIGNED" => Some(ReferenceFrame::LocalWorldAligned),
        _ => None,
    };
    if let Some(f) = exact {
        return Ok(f);
    }
    match name.to_ascii_uppercase().as_str() {
        "LOCAL" => Ok(ReferenceFrame::Local),
        "WORLD" => Ok(ReferenceFrame::World),
        "LOCAL_WORLD_ALIGNED" => Ok(ReferenceFrame::LocalWorldAligned),
        _ => Err(PyValueError::new_err(format!(
            "reference_frame: {:?} is not one of \"LOCAL\", \"WORLD\", \"LOCAL_WORLD_ALIGNED\"",
            crate::errors::capped(name)
        ))),
    }
}

/// A joint kind in the URDF's words.
fn kind_name(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Revolute => "revolute",
        JointKind::Continuous => "continuous",
        JointKind::Prismatic => "prismatic",
    }
}
