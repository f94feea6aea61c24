//! Forward dynamics, gravity and the mass matrix of four independent states at once, one
//! per lane, on four models of one structure (issue 27's batched engine): [`LaneModel`],
//! [`LaneData`], [`aba_lanes`], [`gravity_lanes`], [`crba_lanes`], and the
//! shared-configuration variants [`place_lanes`], [`aba_placed`], [`gravity_placed`],
//! [`place_gravity_lanes`].
//!
//! # Layout
//!
//! Every quantity is stored per lane, `x[i][l]` being joint `i` of lane `l` ([`Lanes`], one
//! AVX2 register of `f64`). The four models must share their structure — the same moving
//! bodies in the same order, the same parents, the same kind of motion (revolute or
//! prismatic) and the same links welded to the same bodies ([`LaneModel::new`] checks it and
//! names what differs); every numeric parameter is per lane: the body inertias (mass, centre
//! of mass, rotational inertia, hence payloads and scaled links), the joint placements (hence
//! the joint axes, which the model folds into the placements), the link offsets and gravity.
//!
//! # Algorithm and accuracy
//!
//! [`aba_lanes`] is the world-coordinate articulated-body algorithm of
//! `forward_dynamics_with_forces` (crates/robot-model/src/aba.rs) written once over a small
//! set of lane operations (add, sub, mul, div and fused multiply-adds `a·b ± c` rounded
//! once, one IEEE operation per lane; every sum of products is a chain of fused
//! multiply-adds, about half the instructions of separate products and sums) and run in
//! AVX2 registers through [`pulp`] where the CPU has them, else on plain arrays; both paths
//! give the same bits ([`Backend`]). The symmetric 6 × 6 articulated inertias are stored as
//! their 21 upper-triangle entries. At a root joint the velocity product
//! `c = (V × S) q̇` is exactly 0 (`V = S q̇`) and is not formed; elsewhere it is
//! `(V_parent × S) q̇`. The operation order and the fused roundings differ from
//! nalgebra's, so a lane agrees with the single-run `forward_dynamics_with_forces` on that
//! lane's model to rounding, not bit for bit: `tests/lanes.rs` checks
//! `|q̈_lane − q̈_single| ≤ 1e-12 · (1 + ‖q̈_single‖∞)` on the 2-link arm, the Panda and UR5
//! with random states, torques, forces and per-lane payloads. The sines and cosines are
//! a vectorised Cody–Waite reduction and fdlibm's kernel polynomials, within 2⁻⁵²
//! (absolute) of std's, which the single-run code calls.
//!
//! [`crba_lanes`] is the composite rigid-body algorithm in world coordinates, on the same
//! placements and world inertias as the ABA (`crba.rs`): the composite inertia of a body is
//! the plain sum of its subtree's world inertias (kept as the ten parameters of one rigid
//! body), `F_i = Ic_i S_i`, and `M_ij = S_jᵀ F_i` for every ancestor j of i. It returns the
//! full symmetric matrix, column-major (`out[i + nv·j][l]` = `M_ij` of lane `l`), with
//! `M_ij` and `M_ji` the same bits and exact zeros between joints on different branches.
//! The single-run [`crba`](crate::crba) runs in body frames, so a lane agrees with it on
//! that lane's model to rounding: `tests/crba_lanes.rs` checks
//! `|M_lane − M_single| ≤ 1e-12 · (1 + max |M_single|)` entrywise (measured ≤ 1.2e-15) on
//! the 2-link arm, the Panda, UR5 and the branching tree with per-lane payloads, and
//! `½ q̇ᵀ M q̇` against the body-by-body [`kinetic_energy`](crate::kinetic_energy) within
//! 1e-12 relative.
//!
//! # Sharing the configuration-dependent work
//!
//! Part of both algorithms depends on `q` only: each body's world placement (the sines and
//! cosines of its joint, its world rotation and origin), its world joint column `S` and its
//! world inertia (`R I Rᵀ` and the parallel-axis terms). A caller that needs `G(q)` and
//! `q̈` at the same `q` (a simulation's effort metric at a sample, then the first RK4 stage
//! from that sample) computes them once with [`place_lanes`], which leaves the
//! [`LaneData`] *placed at* `q` ([`LaneData::placed_at`]), and then calls
//! [`gravity_placed`] and [`aba_placed`], in any order and as often as it likes
//! ([`place_gravity_lanes`] places and returns `G(q)` in one pass). These run
//! the same operations on the same values as [`gravity_lanes`] and [`aba_lanes`] at that
//! `q`, so they give the same bits (`tests/lanes.rs` asserts it, both backends). A call of
//! [`aba_lanes`], [`gravity_lanes`] or [`crba_lanes`] overwrites the placement and leaves the
//! data unplaced.
//!
//! Mimic joints are not supported (the single-run code solves those models by a dense
//! Cholesky factorisation, not the ABA): [`LaneModel::new`] refuses them.
//!
//! Everything allocates only in [`LaneModel::new`] and [`LaneData::new`].

use crate::model::{LinkId, Model, Motion1, ROOT};
use layout::{BodyLanes, BodyWs, SYM3};
use ops::Ops;

mod layout;
#[macro_use]
mod ops;
mod crba;
mod kernel;

pub use layout::{LANES, LaneModel, Lanes};

/// Why four models cannot share a [`LaneModel`]: the first difference found between lane 0
/// and lane `lane`, naming both models' sources ([`Model::source`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LaneModelError {
    /// The models have different numbers of moving bodies.
    #[error(
        "lane models: lane {lane} ({file}) has {got} moving joints, lane 0 ({first}) has {expected}"
    )]
    BodyCount {
        /// The lane that differs from lane 0.
        lane: usize,
        /// Lane 0's model source.
        first: String,
        /// Lane `lane`'s model source.
        file: String,
        /// Lane 0's count.
        expected: usize,
        /// Lane `lane`'s count.
        got: usize,
    },
    /// A joint's parent differs.
    #[error(
        "lane models: joint {joint} of lane {lane} ({file}) has parent {got}, in lane 0 {expected}"
    )]
    Parent {
        /// The lane that differs from lane 0.
        lane: usize,
        /// Lane `lane`'s model source.
        file: String,
        /// The joint (lane 0's URDF name).
        joint: String,
        /// Lane 0's parent joint name, or `world`.
        expected: String,
        /// Lane `lane`'s parent joint name, or `world`.
        got: String,
    },
    /// A joint is revolute in one model and prismatic in the other.
    #[error(
        "lane models: joint {joint} of lane {lane} ({file}) is {got}, in lane 0 ({first}) {expected}"
    )]
    JointKind {
        /// The lane that differs from lane 0.
        lane: usize,
        /// Lane 0's model source.
        first: String,
        /// Lane `lane`'s model source.
        file: String,
        /// The joint (lane 0's URDF name).
        joint: String,
        /// `revolute` or `prismatic` (continuous joints are revolute).
        expected: &'static str,
        /// `revolute` or `prismatic`.
        got: &'static str,
    },
    /// The models have different links, or a link is welded to another body.
    #[error(
        "lane models: lane {lane} ({file}) differs from lane 0 ({first}) at link {link}: {what}"
    )]
    Link {
        /// The lane that differs from lane 0.
        lane: usize,
        /// Lane 0's model source.
        first: String,
        /// Lane `lane`'s model source.
        file: String,
        /// The link (lane 0's name, or the index when the counts differ).
        link: String,
        /// What differs.
        what: String,
    },
    /// A model has mimic joints, which the lane ABA does not support (their forward
    /// dynamics is a dense Cholesky solve, not the ABA).
    #[error(
        "lane models: lane {lane} ({file}) has mimic joints ({joints}), which the lane-parallel ABA does not support; lock them (LoadOptions::lock) or use the single-run forward dynamics"
    )]
    Mimic {
        /// The lane with mimic joints.
        lane: usize,
        /// Its model source.
        file: String,
        /// The followers' names, comma-separated.
        joints: String,
    },
}

fn kind_name(m: Motion1) -> &'static str {
    match m {
        Motion1::RevoluteZ => "revolute",
        Motion1::PrismaticZ => "prismatic",
    }
}

fn joint_name(model: &Model, b: usize) -> String {
    if b == ROOT {
        "world".to_owned()
    } else {
        model.body_joint_name(b).to_owned()
    }
}

impl LaneModel {
    /// Packs four models, lane `l` from `models[l]`. The models may be the same one (then
    /// every lane has the same parameters).
    ///
    /// # Errors
    /// [`LaneModelError`] naming the first lane and joint (or link) where the structure
    /// differs from lane 0's, or the first lane with mimic joints.
    pub fn new(models: [&Model; LANES]) -> Result<Self, LaneModelError> {
        let m0 = models[0];
        for (lane, m) in models.iter().enumerate() {
            if m.has_mimic() {
                return Err(LaneModelError::Mimic {
                    lane,
                    file: m.source().to_owned(),
                    joints: m
                        .mimic_joints()
                        .iter()
                        .map(|j| j.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", "),
                });
            }
        }
        for (lane, m) in models.iter().enumerate().skip(1) {
            let err_files = || (m0.source().to_owned(), m.source().to_owned());
            if m.bodies.len() != m0.bodies.len() {
                let (first, file) = err_files();
                return Err(LaneModelError::BodyCount {
                    lane,
                    first,
                    file,
                    expected: m0.bodies.len(),
                    got: m.bodies.len(),
                });
            }
            for (b, (b0, bl)) in m0.bodies.iter().zip(&m.bodies).enumerate() {
                if b0.parent != bl.parent {
                    return Err(LaneModelError::Parent {
                        lane,
                        file: m.source().to_owned(),
                        joint: joint_name(m0, b),
                        expected: joint_name(m0, b0.parent),
                        got: joint_name(m, bl.parent),
                    });
                }
                if b0.motion != bl.motion {
                    let (first, file) = err_files();
                    return Err(LaneModelError::JointKind {
                        lane,
                        first,
                        file,
                        joint: joint_name(m0, b),
                        expected: kind_name(b0.motion),
                        got: kind_name(bl.motion),
                    });
                }
            }
            if m.links.len() != m0.links.len() {
                let (first, file) = err_files();
                return Err(LaneModelError::Link {
                    lane,
                    first,
                    file,
                    link: format!("#{}", m0.links.len().min(m.links.len())),
                    what: format!("{} links, lane 0 has {}", m.links.len(), m0.links.len()),
                });
            }
            for (l0, ll) in m0.links.iter().zip(&m.links) {
                if l0.body != ll.body {
                    let (first, file) = err_files();
                    return Err(LaneModelError::Link {
                        lane,
                        first,
                        file,
                        link: l0.name.clone(),
                        what: format!(
                            "welded to the body of joint {}, in lane 0 to {}",
                            joint_name(m, ll.body),
                            joint_name(m0, l0.body)
                        ),
                    });
                }
            }
        }
        let lanes = |f: &dyn Fn(&Model) -> f64| -> Lanes { std::array::from_fn(|l| f(models[l])) };
        let bodies = (0..m0.bodies.len())
            .map(|b| {
                let b0 = &m0.bodies[b];
                BodyLanes {
                    parent: b0.parent,
                    prismatic: b0.motion == Motion1::PrismaticZ,
                    xrot: std::array::from_fn(|k| {
                        lanes(&|m| m.bodies[b].x_tree.rot[(k / 3, k % 3)])
                    }),
                    xtrans: std::array::from_fn(|k| lanes(&|m| m.bodies[b].x_tree.trans[k])),
                    mass: lanes(&|m| m.bodies[b].inertia.mass),
                    h: std::array::from_fn(|k| lanes(&|m| m.bodies[b].inertia.h[k])),
                    io: std::array::from_fn(|k| {
                        let (r, c) = SYM3[k];
                        lanes(&|m| m.bodies[b].inertia.i_o[(r, c)])
                    }),
                }
            })
            .collect();
        let links = (0..m0.links.len())
            .map(|k| {
                (
                    m0.links[k].body,
                    std::array::from_fn(|a| lanes(&|m| m.links[k].offset.trans[a])),
                )
            })
            .collect();
        Ok(Self {
            bodies,
            links,
            gravity: std::array::from_fn(|a| lanes(&|m| m.gravity[a])),
        })
    }

    /// Number of degrees of freedom (every lane).
    pub fn nv(&self) -> usize {
        self.bodies.len()
    }

    /// Number of URDF links (every lane); a [`LinkId`] of any lane's model addresses the
    /// same link in every lane.
    pub fn num_links(&self) -> usize {
        self.links.len()
    }
}

/// Which kernels [`aba_lanes`], [`gravity_lanes`] and [`crba_lanes`] run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Backend {
    /// AVX2 registers (through [`pulp`]'s run-time detection) where the CPU has them, else
    /// [`Backend::Portable`]. The default.
    #[default]
    Auto,
    /// Plain four-lane arrays on any CPU: the same bits as the AVX2 kernels (every lane is
    /// the same sequence of IEEE additions, subtractions, multiplications, divisions and
    /// fused multiply-adds; the latter are `f64::mul_add`, one instruction where the target
    /// has FMA and a correctly rounded library `fma` call otherwise, which makes this
    /// backend several times slower there — it is the fallback for CPUs without AVX2).
    Portable,
}

/// The results and scratch of [`aba_lanes`], [`gravity_lanes`] and [`crba_lanes`] for one
/// [`LaneModel`], sized once by [`LaneData::new`] (the kernels allocate nothing).
#[derive(Clone, Debug)]
pub struct LaneData {
    ws: Vec<BodyWs>,
    ddq: Vec<Lanes>,
    g: Vec<Lanes>,
    /// `M(q)` of [`crba_lanes`], nv × nv column-major; the entries of joints on different
    /// branches are never written and stay 0.
    m: Vec<Lanes>,
    backend: Backend,
    /// The `q` of the last [`place_lanes`] (length nv), valid while `placed`.
    placed_q: Vec<Lanes>,
    /// Whether `ws` holds the placement at `placed_q` (cleared by the unplaced kernels).
    placed: bool,
}

impl LaneData {
    /// Buffers for `model`, with [`Backend::Auto`].
    pub fn new(model: &LaneModel) -> Self {
        Self::with_backend(model, Backend::Auto)
    }

    /// Buffers for `model`, running the kernels of `backend`.
    pub fn with_backend(model: &LaneModel, backend: Backend) -> Self {
        let n = model.nv();
        Self {
            ws: vec![BodyWs::default(); n],
            ddq: vec![[0.0; LANES]; n],
            g: vec![[0.0; LANES]; n],
            m: vec![[0.0; LANES]; n * n],
            backend,
            placed_q: vec![[0.0; LANES]; n],
            placed: false,
        }
    }

    /// The backend the kernels run.
    pub fn backend(&self) -> Backend {
        self.backend
    }

    /// The last [`aba_lanes`] result `q̈` (rad/s² or m/s², per joint and lane).
    pub fn ddq(&self) -> &[Lanes] {
        &self.ddq
    }

    /// The last [`gravity_lanes`] or [`gravity_placed`] result `G(q)` (N·m or N, per joint
    /// and lane).
    pub fn gravity_torque(&self) -> &[Lanes] {
        &self.g
    }

    /// The last [`crba_lanes`] result `M(q)` (kg·m², kg·m or kg, per entry and lane): the
    /// full symmetric nv × nv matrix, column-major, `[i + nv·j][l]` = `M_ij` of lane `l`.
    pub fn mass_matrix(&self) -> &[Lanes] {
        &self.m
    }

    /// The configuration `q` (rad or m, per joint and lane, length nv) of the last
    /// [`place_lanes`], bit for bit, while the data is placed there; `None` before any
    /// [`place_lanes`] and after an [`aba_lanes`] or [`gravity_lanes`] call (which
    /// overwrite the placement). [`aba_placed`] and [`gravity_placed`] evaluate at this
    /// `q`; a caller compares it (e.g. with `f64::to_bits`, per lane it needs) with the `q`
    /// it wants before using them.
    pub fn placed_at(&self) -> Option<&[Lanes]> {
        self.placed.then_some(&self.placed_q[..])
    }
}

/// One kernel call, as a [`pulp::NullaryFnOnce`] so that the kernel is compiled inside
/// `V3::vectorize`'s target-feature context (a closure would be compiled as baseline code).
enum Call<'a> {
    Place {
        model: &'a LaneModel,
        ws: &'a mut [BodyWs],
        q: &'a [Lanes],
    },
    /// `q = None`: at the placement in `ws`.
    Aba {
        model: &'a LaneModel,
        ws: &'a mut [BodyWs],
        q: Option<&'a [Lanes]>,
        v: &'a [Lanes],
        tau: &'a [Lanes],
        fext: Option<(usize, &'a [Lanes; 3])>,
        out: &'a mut [Lanes],
    },
    Gravity {
        model: &'a LaneModel,
        ws: &'a mut [BodyWs],
        at: kernel::GravityAt<'a>,
        out: &'a mut [Lanes],
    },
    Crba {
        model: &'a LaneModel,
        ws: &'a mut [BodyWs],
        q: &'a [Lanes],
        out: &'a mut [Lanes],
    },
}

impl Call<'_> {
    #[inline(always)]
    fn run<O: Ops>(self, o: O) {
        match self {
            Call::Place { model, ws, q } => kernel::place_kernel(o, model, ws, q),
            Call::Aba {
                model,
                ws,
                q,
                v,
                tau,
                fext,
                out,
            } => kernel::aba_kernel(o, model, ws, q, v, tau, fext, out),
            Call::Gravity { model, ws, at, out } => kernel::gravity_kernel(o, model, ws, at, out),
            Call::Crba { model, ws, q, out } => crba::crba_kernel(o, model, ws, q, out),
        }
    }
}

#[cfg(target_arch = "x86_64")]
struct Avx2Call<'a>(pulp::x86::V3, Call<'a>);

#[cfg(target_arch = "x86_64")]
impl pulp::NullaryFnOnce for Avx2Call<'_> {
    type Output = ();
    #[inline(always)]
    fn call(self) {
        self.1.run(self.0);
    }
}

fn dispatch(backend: Backend, call: Call<'_>) {
    #[cfg(target_arch = "x86_64")]
    if backend == Backend::Auto
        && let Some(v3) = pulp::x86::V3::try_new()
    {
        return v3.vectorize(Avx2Call(v3, call));
    }
    let _ = backend;
    call.run(ops::Portable);
}

/// Panics naming the function `func` unless the slice `what` has the model's length `n`.
#[track_caller]
fn check_len(func: &str, what: &str, x: &[Lanes], n: usize) {
    assert!(
        x.len() == n,
        "{func}: {what} has length {}, the lane model has nv = {n}",
        x.len()
    );
}

/// Forward dynamics of four states at once, lane `l` on lane `l`'s model:
/// `q̈ = M(q)⁻¹ (τ + J_kᵀ w − C(q, q̇) q̇ − g(q))`, the lane-parallel
/// [`forward_dynamics_with_forces`](crate::forward_dynamics_with_forces) (world-frame ABA).
///
/// `q` (rad or m), `v` (rad/s or m/s), `tau` (N·m or N): per joint and lane, length nv.
/// `fext`: an optional force `f` (N, world axes, per lane) exerted **on** the robot at the
/// origin of a link's frame, i.e. the wrench `w = [f; 0]` of
/// `forward_dynamics_with_forces(…, &[(link, w)])` (the plant's disturbance `−Jᵀ f(t)` is
/// `fext = −f`); a link welded to the root does nothing. Returns `q̈` (rad/s² or m/s², per
/// joint and lane), also in [`LaneData::ddq`]. Allocation-free. Lanes never mix: a lane
/// holding NaN leaves the others unaffected.
///
/// # Panics
/// If a slice length differs from the model's nv, or the link index is not below
/// [`LaneModel::num_links`].
#[track_caller]
pub fn aba_lanes<'d>(
    model: &LaneModel,
    data: &'d mut LaneData,
    q: &[Lanes],
    v: &[Lanes],
    tau: &[Lanes],
    fext: Option<(LinkId, &[Lanes; 3])>,
) -> &'d [Lanes] {
    check_len("aba_lanes", "q", q, model.nv());
    aba_at("aba_lanes", model, data, Some(q), v, tau, fext)
}

/// [`aba_lanes`] at the configuration `q` the data is placed at ([`place_lanes`],
/// [`LaneData::placed_at`]): the same bits as `aba_lanes(model, data, q, v, tau, fext)`
/// without recomputing the placements and world inertias. `v`, `tau`, `fext` and the result
/// as [`aba_lanes`]'s; the data stays placed at `q`. Allocation-free.
///
/// # Panics
/// If the data is not placed ([`LaneData::placed_at`] is `None`), a slice length differs
/// from the model's nv, or the link index is not below [`LaneModel::num_links`].
#[track_caller]
pub fn aba_placed<'d>(
    model: &LaneModel,
    data: &'d mut LaneData,
    v: &[Lanes],
    tau: &[Lanes],
    fext: Option<(LinkId, &[Lanes; 3])>,
) -> &'d [Lanes] {
    assert!(
        data.placed,
        "aba_placed: the lane data is not placed (call place_lanes first)"
    );
    aba_at("aba_placed", model, data, None, v, tau, fext)
}

#[track_caller]
fn aba_at<'d>(
    func: &str,
    model: &LaneModel,
    data: &'d mut LaneData,
    q: Option<&[Lanes]>,
    v: &[Lanes],
    tau: &[Lanes],
    fext: Option<(LinkId, &[Lanes; 3])>,
) -> &'d [Lanes] {
    let n = model.nv();
    check_len(func, "v", v, n);
    check_len(func, "tau", tau, n);
    assert!(data.ws.len() == n, "{func}: data of another model");
    let fext = fext.map(|(link, f)| {
        assert!(
            link.0 < model.links.len(),
            "{func}: link #{} of a model with {} links",
            link.0,
            model.links.len()
        );
        (link.0, f)
    });
    if q.is_some() {
        data.placed = false;
    }
    let LaneData {
        ws, ddq, backend, ..
    } = data;
    dispatch(
        *backend,
        Call::Aba {
            model,
            ws,
            q,
            v,
            tau,
            fext,
            out: ddq,
        },
    );
    &data.ddq
}

/// Places the data at `q` (rad or m, per joint and lane, length nv): computes every body's
/// world placement, joint column and world inertia at `q` into the workspace and remembers
/// `q` ([`LaneData::placed_at`]), for [`aba_placed`] and [`gravity_placed`] (module doc,
/// "Sharing the configuration-dependent work"). Allocation-free.
///
/// # Panics
/// If `q`'s length differs from the model's nv, or `data` is of another model.
#[track_caller]
pub fn place_lanes(model: &LaneModel, data: &mut LaneData, q: &[Lanes]) {
    let n = model.nv();
    check_len("place_lanes", "q", q, n);
    assert!(data.ws.len() == n, "place_lanes: data of another model");
    let LaneData {
        ws,
        backend,
        placed_q,
        placed,
        ..
    } = data;
    dispatch(*backend, Call::Place { model, ws, q });
    placed_q.copy_from_slice(q);
    *placed = true;
}

/// The generalized gravity `G(q)` (N·m or N, per joint and lane) of four configurations
/// `q` (rad or m, per joint and lane, length nv), lane `l` on lane `l`'s model: the
/// lane-parallel [`generalized_gravity`](crate::generalized_gravity), for the effort metric.
/// Also in [`LaneData::gravity_torque`]. Allocation-free.
///
/// # Panics
/// If `q`'s length differs from the model's nv.
#[track_caller]
pub fn gravity_lanes<'d>(model: &LaneModel, data: &'d mut LaneData, q: &[Lanes]) -> &'d [Lanes] {
    check_len("gravity_lanes", "q", q, model.nv());
    data.placed = false;
    gravity_at("gravity_lanes", model, data, kernel::GravityAt::Q(q))
}

/// [`gravity_lanes`] at the configuration `q` the data is placed at ([`place_lanes`],
/// [`LaneData::placed_at`]): the same bits as `gravity_lanes(model, data, q)` without
/// recomputing the placements. Also in [`LaneData::gravity_torque`]; the data stays placed
/// at `q`. Allocation-free.
///
/// # Panics
/// If the data is not placed ([`LaneData::placed_at`] is `None`).
#[track_caller]
pub fn gravity_placed<'d>(model: &LaneModel, data: &'d mut LaneData) -> &'d [Lanes] {
    assert!(
        data.placed,
        "gravity_placed: the lane data is not placed (call place_lanes first)"
    );
    gravity_at("gravity_placed", model, data, kernel::GravityAt::Placed)
}

/// [`place_lanes`] then [`gravity_placed`] in one pass over the bodies: places the data
/// at `q` (rad or m, per joint and lane, length nv) for [`aba_placed`] and returns `G(q)`
/// (N·m or N, per joint and lane; also in [`LaneData::gravity_torque`]), the same bits as
/// `gravity_lanes(model, data, q)`. Allocation-free.
///
/// # Panics
/// If `q`'s length differs from the model's nv, or `data` is of another model.
#[track_caller]
pub fn place_gravity_lanes<'d>(
    model: &LaneModel,
    data: &'d mut LaneData,
    q: &[Lanes],
) -> &'d [Lanes] {
    check_len("place_gravity_lanes", "q", q, model.nv());
    gravity_at(
        "place_gravity_lanes",
        model,
        data,
        kernel::GravityAt::Place(q),
    );
    data.placed_q.copy_from_slice(q);
    data.placed = true;
    &data.g
}

#[track_caller]
fn gravity_at<'d>(
    func: &str,
    model: &LaneModel,
    data: &'d mut LaneData,
    at: kernel::GravityAt<'_>,
) -> &'d [Lanes] {
    assert!(data.ws.len() == model.nv(), "{func}: data of another model");
    let LaneData { ws, g, backend, .. } = data;
    dispatch(
        *backend,
        Call::Gravity {
            model,
            ws,
            at,
            out: g,
        },
    );
    &data.g
}

/// The joint-space mass matrix `M(q)` (paper eq. 1; eq. 62 for the 2-link arm) of four
/// configurations `q` (rad or m, per joint and lane, length nv), lane `l` on lane `l`'s
/// model: the lane-parallel [`crba`](crate::crba), for the post-processing of batched runs.
///
/// Returns the full symmetric nv × nv matrix (kg·m² between revolute joints, kg·m between a
/// revolute and a prismatic one, kg between prismatic ones), **column-major**:
/// `out[i + nv·j][l]` = `M_ij` of lane `l` (`M_ij` and `M_ji` have the same bits; the
/// entries of joints on different branches are exactly 0). Also in
/// [`LaneData::mass_matrix`]. The world-frame composite rigid-body algorithm (see the
/// module doc for its accuracy against the single-run [`crba`](crate::crba)).
/// Allocation-free. Lanes never mix.
///
/// # Panics
/// If `q`'s length differs from the model's nv.
#[track_caller]
pub fn crba_lanes<'d>(model: &LaneModel, data: &'d mut LaneData, q: &[Lanes]) -> &'d [Lanes] {
    let n = model.nv();
    check_len("crba_lanes", "q", q, n);
    assert!(
        data.ws.len() == n && data.m.len() == n * n,
        "crba_lanes: data of another model"
    );
    // the kernel overwrites the bodies' placements (module doc)
    data.placed = false;
    let LaneData { ws, m, backend, .. } = data;
    dispatch(
        *backend,
        Call::Crba {
            model,
            ws,
            q,
            out: m,
        },
    );
    &data.m
}
