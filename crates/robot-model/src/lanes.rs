//! Forward dynamics and gravity of four independent states at once, one per lane, on four
//! models of one structure (issue 27's batched engine): [`LaneModel`], [`LaneData`],
//! [`aba_lanes`], [`gravity_lanes`].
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
//! set of lane operations (add, sub, mul, div, one IEEE operation per lane, no fused
//! multiply-add) and run in AVX2 registers through [`pulp`] where the CPU has them, else on
//! plain arrays; both paths give the same bits ([`Backend`]). The symmetric 6 × 6 articulated
//! inertias are stored as their 21 upper-triangle entries. The operation order differs from
//! nalgebra's, so a lane agrees with the single-run `forward_dynamics_with_forces` on that
//! lane's model to rounding, not bit for bit: `tests/lanes.rs` checks
//! `|q̈_lane − q̈_single| ≤ 1e-12 · (1 + ‖q̈_single‖∞)` on the 2-link arm, the Panda and UR5
//! with random states, torques, forces and per-lane payloads. The sines and cosines are
//! a vectorised Cody–Waite reduction and fdlibm's kernel polynomials, within
//! 2 ulp of std's (the single-run code's).
//!
//! Mimic joints are not supported (the single-run code solves those models by a dense
//! Cholesky factorisation, not the ABA): [`LaneModel::new`] refuses them.
//!
//! Everything allocates only in [`LaneModel::new`] and [`LaneData::new`].

use crate::model::{LinkId, Model, Motion1, ROOT};

/// Lanes per call: one AVX2 register of `f64`.
pub const LANES: usize = 4;

/// One value per lane.
pub type Lanes = [f64; LANES];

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

/// The numeric parameters of one moving body, per lane.
#[derive(Clone, Debug)]
struct BodyLanes {
    /// Parent body, or [`ROOT`] (shared).
    parent: usize,
    /// Prismatic (true) or revolute joint (shared).
    prismatic: bool,
    /// `X_tree` rotation, row-major: entry `(r, c)` at `3 r + c`.
    xrot: [Lanes; 9],
    /// `X_tree` translation (m).
    xtrans: [Lanes; 3],
    /// Mass (kg).
    mass: Lanes,
    /// First moment `m c` (kg·m), body frame.
    h: [Lanes; 3],
    /// Rotational inertia about the body origin (kg·m²): xx, xy, xz, yy, yz, zz.
    io: [Lanes; 6],
}

/// Four models of one structure, their parameters packed per lane for [`aba_lanes`] and
/// [`gravity_lanes`]. Built once; immutable.
#[derive(Clone, Debug)]
pub struct LaneModel {
    bodies: Vec<BodyLanes>,
    /// Per link: its body (or [`ROOT`]) and its origin in the body frame (m), per lane.
    links: Vec<(usize, [Lanes; 3])>,
    /// Gravity in the root frame (m/s²), per lane.
    gravity: [Lanes; 3],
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

/// The `(row, column)` of the six unique entries of a symmetric 3 × 3 matrix, in the order
/// of [`BodyLanes::io`].
const SYM3: [(usize, usize); 6] = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];

/// Index of entry `(r, c)` (`r ≤ c`) of a symmetric 6 × 6 matrix packed as its upper
/// triangle, row by row (21 entries).
const fn p6(r: usize, c: usize) -> usize {
    // rows 0..r hold 6 + 5 + … + (6 − r + 1) entries
    r * 6 - r * (r.saturating_sub(1)) / 2 + (c - r)
}

/// Index of entry `(r, c)` of a packed symmetric 6 × 6 matrix, either order.
const fn s6(r: usize, c: usize) -> usize {
    if r <= c { p6(r, c) } else { p6(c, r) }
}

/// Which kernels [`aba_lanes`] and [`gravity_lanes`] run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Backend {
    /// AVX2 registers (through [`pulp`]'s run-time detection) where the CPU has them, else
    /// [`Backend::Portable`]. The default.
    #[default]
    Auto,
    /// Plain four-lane arrays on any CPU: the same bits as the AVX2 kernels (every lane is
    /// the same sequence of IEEE additions, subtractions, multiplications and divisions).
    Portable,
}

/// The per-body scratch of the recursions, per lane (world frame).
#[derive(Clone, Debug, Default)]
struct BodyWs {
    /// World rotation of the body frame, row-major.
    orot: [Lanes; 9],
    /// World position of the body origin (m).
    otrans: [Lanes; 3],
    /// World joint column `S = [p × z; z]` or `[z; 0]`.
    s: [Lanes; 6],
    /// Twist at the world origin.
    v: [Lanes; 6],
    /// `c = (V × S) q̇`.
    c: [Lanes; 6],
    /// Articulated bias force.
    pa: [Lanes; 6],
    /// Articulated inertia, packed upper triangle.
    ia: [Lanes; 21],
    /// `U = Iᴬ S`.
    u: [Lanes; 6],
    /// `1 / D`, `D = Sᵀ U`.
    d_inv: Lanes,
    /// `τ − Sᵀ pᴬ`.
    uu: Lanes,
    /// Spatial acceleration at the world origin.
    a: [Lanes; 6],
}

/// The results and scratch of [`aba_lanes`] and [`gravity_lanes`] for one [`LaneModel`],
/// sized once.
#[derive(Clone, Debug)]
pub struct LaneData {
    ws: Vec<BodyWs>,
    ddq: Vec<Lanes>,
    g: Vec<Lanes>,
    backend: Backend,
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
            backend,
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

    /// The last [`gravity_lanes`] result `G(q)` (N·m or N, per joint and lane).
    pub fn gravity_torque(&self) -> &[Lanes] {
        &self.g
    }
}

// ---------------------------------------------------------------------------------------
// lane operations

/// The operations the kernels are written in: once on plain arrays, once on AVX2 registers.
/// Each is one IEEE operation per lane, so both give the same bits.
trait Ops: Copy {
    type V: Copy;
    fn splat(self, x: f64) -> Self::V;
    fn add(self, a: Self::V, b: Self::V) -> Self::V;
    fn sub(self, a: Self::V, b: Self::V) -> Self::V;
    fn mul(self, a: Self::V, b: Self::V) -> Self::V;
    fn div(self, a: Self::V, b: Self::V) -> Self::V;
    fn load(self, x: Lanes) -> Self::V;
    fn store(self, v: Self::V) -> Lanes;
}

#[derive(Clone, Copy)]
struct Portable;

impl Ops for Portable {
    type V = Lanes;
    #[inline(always)]
    fn splat(self, x: f64) -> Lanes {
        [x; LANES]
    }
    #[inline(always)]
    fn add(self, a: Lanes, b: Lanes) -> Lanes {
        [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]
    }
    #[inline(always)]
    fn sub(self, a: Lanes, b: Lanes) -> Lanes {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]
    }
    #[inline(always)]
    fn mul(self, a: Lanes, b: Lanes) -> Lanes {
        [a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]]
    }
    #[inline(always)]
    fn div(self, a: Lanes, b: Lanes) -> Lanes {
        [a[0] / b[0], a[1] / b[1], a[2] / b[2], a[3] / b[3]]
    }
    #[inline(always)]
    fn load(self, x: Lanes) -> Lanes {
        x
    }
    #[inline(always)]
    fn store(self, v: Lanes) -> Lanes {
        v
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::Lanes;
    use pulp::f64x4;
    use pulp::x86::V3;

    impl super::Ops for V3 {
        type V = f64x4;
        #[inline(always)]
        fn splat(self, x: f64) -> f64x4 {
            self.splat_f64x4(x)
        }
        #[inline(always)]
        fn add(self, a: f64x4, b: f64x4) -> f64x4 {
            self.add_f64x4(a, b)
        }
        #[inline(always)]
        fn sub(self, a: f64x4, b: f64x4) -> f64x4 {
            self.sub_f64x4(a, b)
        }
        #[inline(always)]
        fn mul(self, a: f64x4, b: f64x4) -> f64x4 {
            self.mul_f64x4(a, b)
        }
        #[inline(always)]
        fn div(self, a: f64x4, b: f64x4) -> f64x4 {
            self.div_f64x4(a, b)
        }
        #[inline(always)]
        fn load(self, x: Lanes) -> f64x4 {
            pulp::cast(x)
        }
        #[inline(always)]
        fn store(self, v: f64x4) -> Lanes {
            pulp::cast(v)
        }
    }
}

/// `[e(0), e(1), …, e(n − 1)]` of lane vectors by a loop, not `std::array::from_fn`: a
/// closure would be compiled outside the AVX2 target-feature context of the kernel (every
/// lane operation in it a call).
macro_rules! arr {
    ($o:expr, $n:expr, |$k:ident| $e:expr) => {{
        let mut out = [L($o, $o.splat(0.0)); $n];
        for $k in 0..$n {
            out[$k] = $e;
        }
        out
    }};
}

/// One lane vector with its operations, so the kernel reads as arithmetic.
#[derive(Clone, Copy)]
struct L<O: Ops>(O, O::V);

impl<O: Ops> core::ops::Add for L<O> {
    type Output = Self;
    #[inline(always)]
    fn add(self, b: Self) -> Self {
        L(self.0, self.0.add(self.1, b.1))
    }
}
impl<O: Ops> core::ops::Sub for L<O> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, b: Self) -> Self {
        L(self.0, self.0.sub(self.1, b.1))
    }
}
impl<O: Ops> core::ops::Mul for L<O> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, b: Self) -> Self {
        L(self.0, self.0.mul(self.1, b.1))
    }
}
impl<O: Ops> core::ops::Div for L<O> {
    type Output = Self;
    #[inline(always)]
    fn div(self, b: Self) -> Self {
        L(self.0, self.0.div(self.1, b.1))
    }
}

#[inline(always)]
fn ld<O: Ops, const K: usize>(o: O, x: &[Lanes; K]) -> [L<O>; K] {
    let mut out = [L(o, o.splat(0.0)); K];
    for k in 0..K {
        out[k] = L(o, o.load(x[k]));
    }
    out
}

#[inline(always)]
fn st<O: Ops, const K: usize>(x: &[L<O>; K]) -> [Lanes; K] {
    let mut out = [[0.0; LANES]; K];
    for k in 0..K {
        out[k] = x[k].0.store(x[k].1);
    }
    out
}

#[inline(always)]
fn cross<O: Ops>(a: &[L<O>; 3], b: &[L<O>; 3]) -> [L<O>; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline(always)]
fn dot3<O: Ops>(a: &[L<O>; 3], b: &[L<O>; 3]) -> L<O> {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline(always)]
fn dot6<O: Ops>(a: &[L<O>; 6], b: &[L<O>; 6]) -> L<O> {
    (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) + (a[3] * b[3] + a[4] * b[4] + a[5] * b[5])
}

#[inline(always)]
fn lin<O: Ops>(x: &[L<O>; 6]) -> [L<O>; 3] {
    [x[0], x[1], x[2]]
}

#[inline(always)]
fn ang<O: Ops>(x: &[L<O>; 6]) -> [L<O>; 3] {
    [x[3], x[4], x[5]]
}

#[inline(always)]
fn join<O: Ops>(a: [L<O>; 3], b: [L<O>; 3]) -> [L<O>; 6] {
    [a[0], a[1], a[2], b[0], b[1], b[2]]
}

/// `R x` for a row-major 3 × 3 `R`.
#[inline(always)]
fn mat_vec<O: Ops>(r: &[L<O>; 9], x: &[L<O>; 3]) -> [L<O>; 3] {
    let o = r[0].0;
    arr!(o, 3, |a| r[3 * a] * x[0]
        + r[3 * a + 1] * x[1]
        + r[3 * a + 2] * x[2])
}

/// Symmetric packed 6 × 6 times a 6-vector.
#[inline(always)]
fn sym_vec<O: Ops>(m: &[L<O>; 21], x: &[L<O>; 6]) -> [L<O>; 6] {
    let o = m[0].0;
    arr!(o, 6, |r| {
        (m[s6(r, 0)] * x[0] + m[s6(r, 1)] * x[1] + m[s6(r, 2)] * x[2])
            + (m[s6(r, 3)] * x[3] + m[s6(r, 4)] * x[4] + m[s6(r, 5)] * x[5])
    })
}

/// `1.5·2^52`: adding it rounds a double of magnitude `< 2^51` to an integer.
const SHIFT: f64 = 6_755_399_441_055_744.0;
/// `2/π`.
const TWO_OVER_PI: f64 = core::f64::consts::FRAC_2_PI;
/// π/2 in three parts (fdlibm's `pio2_1`, `pio2_2`, `pio2_2t`): the first two have 33
/// significant bits, so `k·P1` and `k·P2` are exact for `|k| < 2^20`.
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_2T: f64 = 2.0222662487959506e-21;
/// Beyond this |q| (rad) a lane takes std's `sin_cos` (the three-part reduction stays
/// within an ulp far beyond it; joint angles are a few rad).
const SINCOS_MAX: f64 = 100000.0;
/// fdlibm's `__kernel_sin` coefficients on `|r| ≤ π/4`.
const S: [f64; 6] = [
    -0.16666666666666632,
    0.00833333333332249,
    -0.0001984126982985795,
    2.7557313707070068e-06,
    -2.5050760253406863e-08,
    1.58969099521155e-10,
];
/// fdlibm's `__kernel_cos` coefficients on `|r| ≤ π/4`.
const C: [f64; 6] = [
    0.0416666666666666,
    -0.001388888888887411,
    2.480158728947673e-05,
    -2.7557314351390663e-07,
    2.087572321298175e-09,
    -1.1359647557788195e-11,
];

/// The sines and cosines of four angles (rad): `q = k·π/2 + r` (three-part Cody–Waite
/// reduction), fdlibm's kernel polynomials for `sin r`, `cos r` on the lane vector, then the
/// quadrant `k mod 4` per lane. Within 2 ulp of the exact values for `|q| ≤ 1e5` (tested
/// against std); other lanes (larger, or not finite) take std's `sin_cos`. Only additions,
/// subtractions and multiplications, so both kernels give the same bits.
#[inline(always)]
fn sin_cos<O: Ops>(o: O, q: Lanes) -> (L<O>, L<O>) {
    let x = L(o, o.load(q));
    let shift = L(o, o.splat(SHIFT));
    let k = (x * L(o, o.splat(TWO_OVER_PI)) + shift) - shift;
    let r =
        ((x - k * L(o, o.splat(PIO2_1))) - k * L(o, o.splat(PIO2_2))) - k * L(o, o.splat(PIO2_2T));
    let z = r * r;
    let ps = L(o, o.splat(S[1]))
        + z * (L(o, o.splat(S[2]))
            + z * (L(o, o.splat(S[3])) + z * (L(o, o.splat(S[4])) + z * L(o, o.splat(S[5])))));
    let s = r + (z * r) * (L(o, o.splat(S[0])) + z * ps);
    let pc = z
        * (L(o, o.splat(C[0]))
            + z * (L(o, o.splat(C[1]))
                + z * (L(o, o.splat(C[2]))
                    + z * (L(o, o.splat(C[3]))
                        + z * (L(o, o.splat(C[4])) + z * L(o, o.splat(C[5])))))));
    let hz = L(o, o.splat(0.5)) * z;
    let w = L(o, o.splat(1.0)) - hz;
    let c = w + (((L(o, o.splat(1.0)) - w) - hz) + z * pc);
    let (s, c, k) = (o.store(s.1), o.store(c.1), o.store(k.1));
    let mut so = [0.0; LANES];
    let mut co = [0.0; LANES];
    for l in 0..LANES {
        if q[l].abs() <= SINCOS_MAX {
            // k is an integer-valued double of magnitude < 2^17
            (so[l], co[l]) = match (k[l] as i64) & 3 {
                0 => (s[l], c[l]),
                1 => (c[l], -s[l]),
                2 => (-s[l], -c[l]),
                _ => (-c[l], s[l]),
            };
        } else {
            (so[l], co[l]) = q[l].sin_cos();
        }
    }
    (L(o, o.load(so)), L(o, o.load(co)))
}

/// The world placement and joint column of body `b` at `q` (its joint's positions), into
/// `ws[i]`; returns `S` (world frame).
#[inline(always)]
fn placement<O: Ops>(o: O, b: &BodyLanes, i: usize, ws: &mut [BodyWs], q: Lanes) -> [L<O>; 6] {
    let xr = ld(o, &b.xrot);
    let xt = ld(o, &b.xtrans);
    // the joint placement X_tree · Rz(q) or X_tree · Tz(q)
    let (jr, jt) = if b.prismatic {
        let qv = L(o, o.load(q));
        (
            xr,
            [xt[0] + xr[2] * qv, xt[1] + xr[5] * qv, xt[2] + xr[8] * qv],
        )
    } else {
        let (s, c) = sin_cos(o, q);
        let mut jr = xr;
        for a in 0..3 {
            jr[3 * a] = c * xr[3 * a] + s * xr[3 * a + 1];
            jr[3 * a + 1] = c * xr[3 * a + 1] - s * xr[3 * a];
        }
        (jr, xt)
    };
    let (or, ot) = if b.parent == ROOT {
        (jr, jt)
    } else {
        let p = &ws[b.parent];
        let pr = ld(o, &p.orot);
        let pt = ld(o, &p.otrans);
        let or: [L<O>; 9] = arr!(o, 9, |k| {
            let (r, c) = (k / 3, k % 3);
            pr[3 * r] * jr[c] + pr[3 * r + 1] * jr[3 + c] + pr[3 * r + 2] * jr[6 + c]
        });
        let rt = mat_vec(&pr, &jt);
        (or, [rt[0] + pt[0], rt[1] + pt[1], rt[2] + pt[2]])
    };
    let z = [or[2], or[5], or[8]];
    let s = if b.prismatic {
        let zero = L(o, o.splat(0.0));
        join(z, [zero; 3])
    } else {
        join(cross(&ot, &z), z)
    };
    let w = &mut ws[i];
    w.orot = st(&or);
    w.otrans = st(&ot);
    w.s = st(&s);
    s
}

/// The world inertia of body `b` placed at `(R, p)` = `ws.orot`, `ws.otrans`:
/// `(m, h' = R h + m p, I' = R I Rᵀ − (p h_rᵀ + h_r pᵀ) + (2 h_r·p + m |p|²) 1 − m p pᵀ)`
/// (as `Inertia::transformed`), `I'` as the six entries of [`SYM3`].
#[inline(always)]
fn world_inertia<O: Ops>(
    o: O,
    b: &BodyLanes,
    r: &[L<O>; 9],
    p: &[L<O>; 3],
) -> (L<O>, [L<O>; 3], [L<O>; 6]) {
    let m = L(o, o.load(b.mass));
    let h = ld(o, &b.h);
    let i6 = ld(o, &b.io);
    let i = [
        i6[0], i6[1], i6[2], //
        i6[1], i6[3], i6[4], //
        i6[2], i6[4], i6[5],
    ];
    let rh = mat_vec(r, &h);
    // T = R I, then (T Rᵀ)(a, c) = Σ_k T(a, k) R(c, k)
    let t: [L<O>; 9] = arr!(o, 9, |k| {
        let (a, c) = (k / 3, k % 3);
        r[3 * a] * i[c] + r[3 * a + 1] * i[3 + c] + r[3 * a + 2] * i[6 + c]
    });
    let diag = L(o, o.splat(2.0)) * dot3(&rh, p) + m * dot3(p, p);
    let io: [L<O>; 6] = arr!(o, 6, |k| {
        let (a, c) = SYM3[k];
        let e = t[3 * a] * r[3 * c] + t[3 * a + 1] * r[3 * c + 1] + t[3 * a + 2] * r[3 * c + 2];
        let off = L(o, o.splat(0.0)) - (p[a] * rh[c] + rh[a] * p[c]) - m * p[a] * p[c];
        if a == c { e + off + diag } else { e + off }
    });
    let hw = [rh[0] + p[0] * m, rh[1] + p[1] * m, rh[2] + p[2] * m];
    (m, hw, io)
}

/// The world-frame ABA of `aba_core_world` on four lanes.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn aba_kernel<O: Ops>(
    o: O,
    model: &LaneModel,
    ws: &mut [BodyWs],
    q: &[Lanes],
    v: &[Lanes],
    tau: &[Lanes],
    fext: Option<(usize, &[Lanes; 3])>,
    out: &mut [Lanes],
) {
    let n = model.bodies.len();
    let zero = L(o, o.splat(0.0));
    for (i, b) in model.bodies.iter().enumerate() {
        let s = placement(o, b, i, ws, q[i]);
        let qd = L(o, o.load(v[i]));
        let sq: [L<O>; 6] = arr!(o, 6, |k| s[k] * qd);
        let vi = if b.parent == ROOT {
            sq
        } else {
            let vp = ld(o, &ws[b.parent].v);
            arr!(o, 6, |k| vp[k] + sq[k])
        };
        // c = (V × S) q̇: lin = ω × S_lin + v × S_ang, ang = ω × S_ang
        let (vl, vw) = (lin(&vi), ang(&vi));
        let (sl, sw) = (lin(&s), ang(&s));
        let cl = {
            let a = cross(&vw, &sl);
            let bb = cross(&vl, &sw);
            [a[0] + bb[0], a[1] + bb[1], a[2] + bb[2]]
        };
        let cw = cross(&vw, &sw);
        let c = join(
            [cl[0] * qd, cl[1] * qd, cl[2] * qd],
            [cw[0] * qd, cw[1] * qd, cw[2] * qd],
        );
        let w = &ws[i];
        let (m, h, io) = world_inertia(o, b, &ld(o, &w.orot), &ld(o, &w.otrans));
        // momentum Y V: lin = m v − h × ω, ang = I ω + h × v
        let hw = cross(&h, &vw);
        let hv = cross(&h, &vl);
        let fl = [vl[0] * m - hw[0], vl[1] * m - hw[1], vl[2] * m - hw[2]];
        let iw = [
            io[0] * vw[0] + io[1] * vw[1] + io[2] * vw[2],
            io[1] * vw[0] + io[3] * vw[1] + io[4] * vw[2],
            io[2] * vw[0] + io[4] * vw[1] + io[5] * vw[2],
        ];
        let fa = [iw[0] + hv[0], iw[1] + hv[1], iw[2] + hv[2]];
        // bias p = V ×* (Y V): lin = ω × f_lin, ang = ω × f_ang + v × f_lin
        let pl = cross(&vw, &fl);
        let pa1 = cross(&vw, &fa);
        let pa2 = cross(&vl, &fl);
        let pa = join(pl, [pa1[0] + pa2[0], pa1[1] + pa2[1], pa1[2] + pa2[2]]);
        // Y as a packed 6×6: [[m 1, −[h]×], [[h]×, I]]
        let mut ia = [zero; 21];
        ia[p6(0, 0)] = m;
        ia[p6(1, 1)] = m;
        ia[p6(2, 2)] = m;
        ia[p6(0, 4)] = h[2];
        ia[p6(0, 5)] = zero - h[1];
        ia[p6(1, 3)] = zero - h[2];
        ia[p6(1, 5)] = h[0];
        ia[p6(2, 3)] = h[1];
        ia[p6(2, 4)] = zero - h[0];
        for (k, &(r, cc)) in SYM3.iter().enumerate() {
            ia[p6(3 + r, 3 + cc)] = io[k];
        }
        let w = &mut ws[i];
        w.v = st(&vi);
        w.c = st(&c);
        w.pa = st(&pa);
        w.ia = st(&ia);
    }
    if let Some((link, f)) = fext {
        let (b, off) = &model.links[link];
        if *b != ROOT {
            let w = &mut ws[*b];
            let r = ld(o, &w.orot);
            let t = ld(o, &w.otrans);
            let ro = mat_vec(&r, &ld(o, off));
            let origin = [ro[0] + t[0], ro[1] + t[1], ro[2] + t[2]];
            let f = ld(o, f);
            let n = cross(&origin, &f);
            let mut pa = ld(o, &w.pa);
            for a in 0..3 {
                pa[a] = pa[a] - f[a];
                pa[3 + a] = pa[3 + a] - n[a];
            }
            w.pa = st(&pa);
        }
    }
    for i in (0..n).rev() {
        let w = &ws[i];
        let ia = ld(o, &w.ia);
        let s = ld(o, &w.s);
        let pa = ld(o, &w.pa);
        let u = sym_vec(&ia, &s);
        let d_inv = L(o, o.splat(1.0)) / dot6(&s, &u);
        let uu = L(o, o.load(tau[i])) - dot6(&s, &pa);
        let c = ld(o, &w.c);
        let w = &mut ws[i];
        w.u = st(&u);
        w.d_inv = o.store(d_inv.1);
        w.uu = o.store(uu.1);
        let p = model.bodies[i].parent;
        if p != ROOT {
            let ud: [L<O>; 6] = arr!(o, 6, |k| u[k] * d_inv);
            let mut ia_a = ia;
            for r in 0..6 {
                for cc in r..6 {
                    ia_a[p6(r, cc)] = ia[p6(r, cc)] - ud[r] * u[cc];
                }
            }
            let ic = sym_vec(&ia_a, &c);
            let ud_u = uu * d_inv;
            let wp = &mut ws[p];
            let mut iap = ld(o, &wp.ia);
            for k in 0..21 {
                iap[k] = iap[k] + ia_a[k];
            }
            let mut pap = ld(o, &wp.pa);
            for k in 0..6 {
                pap[k] = pap[k] + (pa[k] + ic[k] + u[k] * ud_u);
            }
            wp.ia = st(&iap);
            wp.pa = st(&pap);
        }
    }
    for (i, b) in model.bodies.iter().enumerate() {
        let ap: [L<O>; 6] = if b.parent == ROOT {
            let g = ld(o, &model.gravity);
            [zero - g[0], zero - g[1], zero - g[2], zero, zero, zero]
        } else {
            ld(o, &ws[b.parent].a)
        };
        let w = &ws[i];
        let c = ld(o, &w.c);
        let ai: [L<O>; 6] = arr!(o, 6, |k| ap[k] + c[k]);
        let u = ld(o, &w.u);
        let qdd = (L(o, o.load(w.uu)) - dot6(&u, &ai)) * L(o, o.load(w.d_inv));
        let s = ld(o, &w.s);
        let a: [L<O>; 6] = arr!(o, 6, |k| ai[k] + s[k] * qdd);
        ws[i].a = st(&a);
        out[i] = o.store(qdd.1);
    }
}

/// `G(q)` per lane: the world-frame RNEA at `q̇ = q̈ = 0`, where every body accelerates by
/// `a₀ = [−g; 0]`, so body i's force is `[m a₀; h' × a₀]` (`h'` its world first moment),
/// accumulated towards the root, and `G_i = S_iᵀ f_i`.
#[inline(always)]
fn gravity_kernel<O: Ops>(
    o: O,
    model: &LaneModel,
    ws: &mut [BodyWs],
    q: &[Lanes],
    out: &mut [Lanes],
) {
    let zero = L(o, o.splat(0.0));
    let g = ld(o, &model.gravity);
    let a0 = [zero - g[0], zero - g[1], zero - g[2]];
    for (i, b) in model.bodies.iter().enumerate() {
        placement(o, b, i, ws, q[i]);
        let w = &ws[i];
        let r = ld(o, &w.orot);
        let p = ld(o, &w.otrans);
        let m = L(o, o.load(b.mass));
        let rh = mat_vec(&r, &ld(o, &b.h));
        let h = [rh[0] + p[0] * m, rh[1] + p[1] * m, rh[2] + p[2] * m];
        let f = join([a0[0] * m, a0[1] * m, a0[2] * m], cross(&h, &a0));
        ws[i].pa = st(&f);
    }
    for i in (0..model.bodies.len()).rev() {
        let w = &ws[i];
        let f = ld(o, &w.pa);
        out[i] = o.store(dot6(&ld(o, &w.s), &f).1);
        let p = model.bodies[i].parent;
        if p != ROOT {
            let mut fp = ld(o, &ws[p].pa);
            for k in 0..6 {
                fp[k] = fp[k] + f[k];
            }
            ws[p].pa = st(&fp);
        }
    }
}

/// One kernel call, as a [`pulp::NullaryFnOnce`] so that the kernel is compiled inside
/// `V3::vectorize`'s target-feature context (a closure would be compiled as baseline code).
enum Call<'a> {
    Aba {
        model: &'a LaneModel,
        ws: &'a mut [BodyWs],
        q: &'a [Lanes],
        v: &'a [Lanes],
        tau: &'a [Lanes],
        fext: Option<(usize, &'a [Lanes; 3])>,
        out: &'a mut [Lanes],
    },
    Gravity {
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
            Call::Aba {
                model,
                ws,
                q,
                v,
                tau,
                fext,
                out,
            } => aba_kernel(o, model, ws, q, v, tau, fext, out),
            Call::Gravity { model, ws, q, out } => gravity_kernel(o, model, ws, q, out),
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
    call.run(Portable);
}

#[track_caller]
fn check_len(what: &str, x: &[Lanes], n: usize) {
    assert!(
        x.len() == n,
        "aba_lanes: {what} has length {}, the lane model has nv = {n}",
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
    let n = model.nv();
    check_len("q", q, n);
    check_len("v", v, n);
    check_len("tau", tau, n);
    assert!(data.ws.len() == n, "aba_lanes: data of another model");
    let fext = fext.map(|(link, f)| {
        assert!(
            link.0 < model.links.len(),
            "aba_lanes: link #{} of a model with {} links",
            link.0,
            model.links.len()
        );
        (link.0, f)
    });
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

/// The generalized gravity `G(q)` (N·m or N, per joint and lane) of four configurations
/// `q` (rad or m, per joint and lane, length nv), lane `l` on lane `l`'s model: the
/// lane-parallel [`generalized_gravity`](crate::generalized_gravity), for the effort metric.
/// Also in [`LaneData::gravity_torque`]. Allocation-free.
///
/// # Panics
/// If `q`'s length differs from the model's nv.
#[track_caller]
pub fn gravity_lanes<'d>(model: &LaneModel, data: &'d mut LaneData, q: &[Lanes]) -> &'d [Lanes] {
    let n = model.nv();
    check_len("q", q, n);
    assert!(data.ws.len() == n, "gravity_lanes: data of another model");
    let LaneData { ws, g, backend, .. } = data;
    dispatch(
        *backend,
        Call::Gravity {
            model,
            ws,
            q,
            out: g,
        },
    );
    &data.g
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lane_sines_and_cosines_are_within_two_ulp_of_std() {
        let mut worst = 0.0f64;
        let mut x = -50.0f64;
        while x < 50.0 {
            let q = [x, x + 1e-3, -x * 1e-7, x * 1e3];
            let (s, c) = sin_cos(Portable, q);
            for (l, ql) in q.iter().enumerate() {
                let (es, ec) = ql.sin_cos();
                // in ulp of 1 (the functions' scale): absolute error / 2^-52
                worst = worst.max((s.1[l] - es).abs() / f64::EPSILON);
                worst = worst.max((c.1[l] - ec).abs() / f64::EPSILON);
            }
            x += 0.000_937;
        }
        assert!(worst <= 1.0, "{worst} ulp of 1");
        // tiny arguments keep relative accuracy, and the large-argument lanes are std's
        let (s, c) = sin_cos(Portable, [1e-300, -3e-9, 2e6, f64::NAN]);
        assert_eq!(s.1[0], 1e-300);
        assert!((s.1[1] + 3e-9).abs() <= 3e-9 * f64::EPSILON);
        assert_eq!((s.1[2], c.1[2]), 2e6f64.sin_cos());
        assert!(s.1[3].is_nan() && c.1[3].is_nan());
    }

    #[test]
    fn packed_indices_cover_the_upper_triangle_once() {
        let mut seen = [false; 21];
        for r in 0..6 {
            for c in r..6 {
                let k = p6(r, c);
                assert!(!seen[k], "({r}, {c}) → {k} twice");
                seen[k] = true;
                assert_eq!(s6(c, r), k);
            }
        }
        assert!(seen.iter().all(|&s| s));
    }
}
