//! The immutable robot description: [`Model`], its joints ([`JointInfo`]), links
//! ([`LinkId`]) and the options it is loaded with ([`LoadOptions`], [`Payload`]).

use crate::spatial::{Inertia, Se3};
use crate::warning::LoadWarning;
use nalgebra::{Matrix3, Vector3};

/// Options for [`Model::from_urdf_file`] / [`Model::from_urdf_str`].
#[derive(Clone, Debug, PartialEq)]
pub struct LoadOptions {
    /// Joints to lock, with the position (rad, or m for prismatic joints) they are fixed at.
    /// A locked joint becomes a fixed joint; its links keep their mass. Default: none.
    ///
    /// Mimic joints (`<mimic joint= multiplier= offset=>`) are modelled by default
    /// ([`Model::mimic_joints`]); locking one instead welds it at the given position and
    /// ignores its relation. A mimic of a locked joint is welded where it follows,
    /// `multiplier · lock + offset` (composed along a chain of mimics). A mimic that cannot
    /// be modelled (of a joint the file does not have, of a fixed joint, in a cycle, or with
    /// a non-finite or implausible multiplier or offset) must be locked:
    /// [`ModelError::UnsupportedMimic`](crate::ModelError::UnsupportedMimic) lists all of
    /// them at once.
    pub locks: Vec<(String, f64)>,
    /// Gravity in the URDF's root (world) frame, m/s². Default `[0, 0, −9.81]`.
    pub gravity: Vector3<f64>,
    /// Point masses added to links (a tool, a grasped object). Default: none.
    pub payloads: Vec<Payload>,
    /// Refuse physically suspect inertias instead of warning about them. Default `false`.
    ///
    /// By default the loader loads what Pinocchio loads, as real URDFs are written: links
    /// without `<inertial>` or with 0 kg and a zero tensor anywhere (roots, frames, massless
    /// intermediate links), point masses (a positive mass with a zero tensor), and tensors
    /// that are positive semi-definite up to rounding
    /// (`λ_min ≥ −max(1e-9 · max |λ|, ε · m · 1 m²)`). Three classes of inertia that no mass
    /// distribution has are loaded as written, each with a
    /// [`LoadWarning`](crate::LoadWarning) in [`Model::warnings`]: a negative principal
    /// moment beyond rounding, principal moments that violate the triangle inequality
    /// `I_a + I_b ≥ I_c` (relative tolerance 1e-6), and a non-zero tensor with 0 kg. A
    /// singular M(0) (a joint moving no inertia) is not a load error either: it is a
    /// warning, and [`check_regular`](crate::check_regular) refuses such a model before a
    /// simulation.
    ///
    /// With `strict_inertia`:
    /// - on every link: a tensor that is not positive semi-definite
    ///   ([`ModelError::InertiaNotPositiveSemidefinite`](crate::ModelError::InertiaNotPositiveSemidefinite)),
    ///   violates the triangle inequality
    ///   ([`ModelError::TriangleInequality`](crate::ModelError::TriangleInequality)) or is
    ///   non-zero with 0 kg
    ///   ([`ModelError::InertiaWithoutMass`](crate::ModelError::InertiaWithoutMass)) is refused;
    /// - on every link that hangs on a moving joint: an `<inertial>` with a positive mass and
    ///   a positive definite tensor is required (set this for hand-written URDFs, where a
    ///   forgotten `<inertial>`, which urdf-rs reads as "no mass", should be an error rather
    ///   than a massless link).
    pub strict_inertia: bool,
    /// Largest URDF accepted, in bytes. Default
    /// [`DEFAULT_MAX_INPUT_BYTES`](crate::input::DEFAULT_MAX_INPUT_BYTES) (64 MiB). A file
    /// is refused before it is read ([`ModelError::Input`](crate::ModelError::Input)); a
    /// string before it is parsed ([`ModelError::TooLarge`](crate::ModelError::TooLarge)).
    pub max_file_bytes: u64,
    /// Deepest element nesting accepted (the `<robot>` element is depth 1; real URDFs stay
    /// below 10). Default [`DEFAULT_MAX_XML_DEPTH`] = 64. Checked by a linear scan of the
    /// text before any XML parser runs ([`ModelError::TooDeep`](crate::ModelError::TooDeep)).
    pub max_xml_depth: usize,
    /// Most moving joints accepted. Default [`DEFAULT_MAX_DOF`] = 1024. The loader checks
    /// M(0) with a dense L D Lᵀ (O(nv³) time, nv² memory), and every [`Data`](crate::Data)
    /// holds nv × nv matrices and the nv × 10 nv regressor, so a hostile file with 10⁵ joints is refused
    /// ([`ModelError::TooManyDof`](crate::ModelError::TooManyDof)) before either is
    /// allocated.
    pub max_dof: usize,
}

/// Default of [`LoadOptions::max_dof`]: 1024 moving joints.
pub const DEFAULT_MAX_DOF: usize = 1024;

/// Default of [`LoadOptions::max_xml_depth`]: 64 nested elements.
pub const DEFAULT_MAX_XML_DEPTH: usize = 64;

/// Plausibility bound on lengths (m): every component of a joint or inertial origin `xyz`
/// (hence every centre of mass), of a payload position, and a prismatic lock position must
/// satisfy |x| ≤ 1e6 m (1000 km). Beyond it, products in the dynamics (m·c², forces times
/// lever arms) can overflow; such a value is a typo or a hostile file, not a robot.
pub const MAX_LENGTH: f64 = 1e6;

/// Plausibility bound on masses (kg): a link's or payload's mass must be ≤ 1e9 kg.
pub const MAX_MASS: f64 = 1e9;

/// Plausibility bound on inertia tensor components (kg·m²): |I_ij| ≤ 1e21 =
/// [`MAX_MASS`] · [`MAX_LENGTH`]².
pub const MAX_INERTIA: f64 = 1e21;

/// Plausibility bound on each gravity component (m/s²): |g_i| ≤ 1e6.
pub const MAX_GRAVITY: f64 = 1e6;

impl Default for LoadOptions {
    fn default() -> Self {
        LoadOptions {
            locks: Vec::new(),
            gravity: Vector3::new(0.0, 0.0, -9.81),
            payloads: Vec::new(),
            strict_inertia: false,
            max_file_bytes: crate::input::DEFAULT_MAX_INPUT_BYTES,
            max_xml_depth: DEFAULT_MAX_XML_DEPTH,
            max_dof: DEFAULT_MAX_DOF,
        }
    }
}

impl LoadOptions {
    /// Adds a lock of `joint` at `pos` (rad, or m for prismatic joints).
    pub fn lock(mut self, joint: &str, pos: f64) -> Self {
        self.locks.push((joint.to_owned(), pos));
        self
    }

    /// Adds a point-mass payload.
    pub fn payload(mut self, p: Payload) -> Self {
        self.payloads.push(p);
        self
    }

    /// Sets gravity (m/s², root frame).
    pub fn gravity(mut self, g: Vector3<f64>) -> Self {
        self.gravity = g;
        self
    }

    /// Sets [`LoadOptions::max_file_bytes`] (bytes).
    pub fn max_file_bytes(mut self, bytes: u64) -> Self {
        self.max_file_bytes = bytes;
        self
    }

    /// Sets [`LoadOptions::max_xml_depth`] (nested elements).
    pub fn max_xml_depth(mut self, depth: usize) -> Self {
        self.max_xml_depth = depth;
        self
    }

    /// Sets [`LoadOptions::max_dof`] (moving joints).
    pub fn max_dof(mut self, dof: usize) -> Self {
        self.max_dof = dof;
        self
    }

    /// Sets [`LoadOptions::strict_inertia`].
    pub fn strict_inertia(mut self, strict: bool) -> Self {
        self.strict_inertia = strict;
        self
    }
}

/// A point mass rigidly attached to a link.
#[derive(Clone, Debug, PartialEq)]
pub struct Payload {
    /// The link's URDF name.
    pub link: String,
    /// Mass (kg), finite and ≥ 0 (0 kg is accepted and changes nothing, so a
    /// sweep over payload masses may include the unloaded arm).
    pub mass: f64,
    /// Position of the mass in the link frame (m).
    pub com: [f64; 3],
}

/// The type of a moving joint (fixed and locked joints are merged away).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// Rotation about the axis, with position limits. q in rad.
    Revolute,
    /// Rotation about the axis without limits; one angle (nq = nv). q in rad.
    Continuous,
    /// Translation along the axis. q in m.
    Prismatic,
}

/// Limits from a joint's `<limit>` element.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointLimits {
    /// `(lower, upper)` (rad or m); `None` for continuous joints or when `<limit>` is absent.
    pub position: Option<(f64, f64)>,
    /// Velocity bound (rad/s or m/s), if given.
    pub velocity: Option<f64>,
    /// Effort bound (N·m or N), if given.
    pub effort: Option<f64>,
}

/// A moving joint of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct JointInfo {
    /// URDF name.
    pub name: String,
    /// Type.
    pub kind: JointKind,
    /// Limits.
    pub limits: JointLimits,
    /// Index of the joint in `q`, `v`, `τ` (depth-first order of the URDF tree).
    pub index: usize,
}

/// A mimic joint of the URDF that the model keeps as a moving body driven by another joint
/// (Pinocchio 3's `JointModelMimic`): `q_follower = ratio · q[joint] + offset`, so it is
/// not a coordinate of `q`. Listed by [`Model::mimic_joints`].
#[derive(Clone, Debug, PartialEq)]
pub struct MimicJoint {
    /// The follower's URDF name.
    pub name: String,
    /// Its type (a follower may have another type than its leader).
    pub kind: JointKind,
    /// The joint its `<mimic joint=…>` names (itself a follower when mimics are chained).
    pub mimicked: String,
    /// Index in `q` of the independent joint that finally drives it (the end of the chain).
    pub joint: usize,
    /// `multiplier` composed along the chain (dimensionless, or m/rad between a prismatic
    /// and a revolute joint). URDF default 1.
    pub ratio: f64,
    /// `offset` composed along the chain (rad or m). URDF default 0.
    pub offset: f64,
}

/// The constant map from the reduced coordinates (`q`, len nv) to the coordinates of every
/// moving body (len nb ≥ nv): `q_body[b] = ratio[b] · q[coord[b]] + offset[b]`, i.e.
/// `q_full = G q + o` with row b of G equal to `ratio[b] · e_coord[b]`.
#[derive(Clone, Debug)]
pub(crate) struct MimicMap {
    /// Per body: the index in `q` that drives it.
    pub coord: Vec<usize>,
    /// Per body: the ratio (1 for an independent joint).
    pub ratio: Vec<f64>,
    /// Per body: the offset (0 for an independent joint).
    pub offset: Vec<f64>,
    /// Per reduced joint: its body.
    pub body_of: Vec<usize>,
    /// Per body: the URDF joint name (for messages and parameter names).
    pub body_names: Vec<String>,
}

/// A handle to a URDF link of a [`Model`] (every link, also those merged through fixed or
/// locked joints). Obtained from [`Model::link_id`]; only meaningful for that model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct LinkId(pub(crate) usize);

impl LinkId {
    /// The link's position in [`Model::link_names`].
    pub fn index(self) -> usize {
        self.0
    }
}

/// No parent body: the fixed root (world).
pub(crate) const ROOT: usize = usize::MAX;

/// How a body moves relative to its parent body, in the body's own frame (built so that the
/// joint axis is the body frame's z axis).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Motion1 {
    /// Rotation about z.
    RevoluteZ,
    /// Translation along z.
    PrismaticZ,
}

/// A moving body: one moving joint plus every link rigidly attached to its child link.
#[derive(Clone, Debug)]
pub(crate) struct Body {
    /// Parent body index, or [`ROOT`].
    pub parent: usize,
    /// Joint motion.
    pub motion: Motion1,
    /// Placement of this body's frame at q = 0 in the parent body's frame.
    pub x_tree: Se3,
    /// Composite inertia of the attached links, in this body's frame.
    pub inertia: Inertia,
    /// Rotation `jR_b` from this body's frame to the URDF joint frame (the frame of the
    /// joint's child link): `x_joint = joint_rot · x_body`. The body frame only differs
    /// from the joint frame by this rotation (its z axis is the joint axis); the inertial
    /// parameters of [`crate::dynamic_parameters`] are expressed in the joint frame, as
    /// Pinocchio's are.
    pub joint_rot: Matrix3<f64>,
    /// One past the last body of this body's subtree (subtrees are contiguous).
    pub subtree_end: usize,
}

/// A URDF link: the body it is welded to, and where.
#[derive(Clone, Debug)]
pub(crate) struct LinkEntry {
    pub name: String,
    /// Body index or [`ROOT`].
    pub body: usize,
    /// Placement of the link frame in the body frame.
    pub offset: Se3,
}

/// An immutable rigid-body model of a fixed-base kinematic tree, loaded from URDF.
///
/// Every moving joint (revolute, continuous, prismatic) that is not a mimic follower is one
/// degree of freedom, so `nq = nv`; fixed and locked joints are merged into composite
/// bodies, and mimic followers are bodies driven by their leader
/// ([`Model::mimic_joints`]). Joint order is the
/// depth-first order of the URDF tree, children visited in file order. Algorithms never
/// modify a `Model`; their results and scratch space live in a [`Data`](crate::Data).
#[derive(Clone, Debug)]
pub struct Model {
    pub(crate) name: String,
    /// Where the model was loaded from: the path, or `"<string>"`.
    pub(crate) source: String,
    /// What the loader accepted but found physically suspect.
    pub(crate) warnings: Vec<LoadWarning>,
    pub(crate) bodies: Vec<Body>,
    pub(crate) joints: Vec<JointInfo>,
    pub(crate) links: Vec<LinkEntry>,
    /// Inertia welded to the root (world), in the root frame.
    pub(crate) root_inertia: Inertia,
    pub(crate) gravity: Vector3<f64>,
    pub(crate) total_mass: f64,
    /// [`Model::pinocchio_order`].
    pub(crate) pinocchio_order: Vec<usize>,
    /// The mimic map, `None` when no moving body follows another (then bodies = joints and
    /// every algorithm runs its mimic-free path).
    pub(crate) mimic: Option<MimicMap>,
    /// [`Model::mimic_joints`].
    pub(crate) mimic_joints: Vec<MimicJoint>,
}

impl Model {
    /// The moving joints in Pinocchio's order (`buildModelFromUrdf` with a
    /// fixed base): entry `k` is the index into [`joints`](Self::joints) of
    /// Pinocchio's joint `k + 1` (its joint 0 is the universe). Pinocchio
    /// visits each link's children by joint name where this model follows the
    /// file, so the two orders differ on trees such as Baxter's (left arm
    /// first there, right arm first here); on a chain they agree. Locked joints
    /// are absent, as in Pinocchio's `buildReducedModel`, and so are mimic
    /// followers, which have no coordinate in Pinocchio 3's mimic model either
    /// (`buildModelFromUrdf(…, mimic=True)`; checked in
    /// `tests/pinocchio_golden_mimic.rs`). Length nv.
    pub fn pinocchio_order(&self) -> &[usize] {
        &self.pinocchio_order
    }

    /// The mimic joints the model keeps as driven bodies, in depth-first order of the tree
    /// (empty when there are none, or when every one was locked or follows a locked joint,
    /// which welds it at `ratio · lock + offset`). They are not in [`joints`](Self::joints)
    /// nor in `q`; each is `q_follower = ratio · q[joint] + offset`, and its inertia is
    /// folded into the driving joint's dynamics through the map: with `q_full = G q + o`,
    /// `τ = Gᵀ τ_full`, `M = Gᵀ M_full G`, `J = J_full G` (as Pinocchio 3 with
    /// `buildModelFromUrdf(…, mimic=True)`).
    pub fn mimic_joints(&self) -> &[MimicJoint] {
        &self.mimic_joints
    }

    /// Whether some moving body is a mimic follower ([`mimic_joints`](Self::mimic_joints)
    /// is not empty). Forward dynamics then solves `M q̈ = τ − h` by a dense Cholesky
    /// factorisation of the reduced M instead of the ABA.
    pub fn has_mimic(&self) -> bool {
        self.mimic.is_some()
    }

    /// Number of moving bodies: [`nv`](Self::nv) plus the mimic followers. The regressors
    /// have 10 columns per body ([`Model::num_dynamic_parameters`]).
    pub fn num_bodies(&self) -> usize {
        self.bodies.len()
    }

    /// The URDF joint name of body `b` (`b < num_bodies()`, depth-first order; equals
    /// `joints()[b].name` on a model without mimic joints).
    pub fn body_joint_name(&self, b: usize) -> &str {
        match &self.mimic {
            Some(m) => &m.body_names[b],
            None => &self.joints[b].name,
        }
    }

    /// The URDF `<robot name>`.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Where the model was loaded from: the path given to
    /// [`Model::from_urdf_file`], or `"<string>"` for [`Model::from_urdf_str`]. Errors of
    /// [`check_regular`](crate::check_regular) name it.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// What the loader accepted but found physically suspect, in the order found: inertia
    /// tensors that are non-zero with 0 kg, not positive semi-definite or violate the
    /// triangle inequality (links in file order), then a singular M(0) (see
    /// [`LoadWarning`]). Empty for a clean file.
    /// The crate never prints them; the caller shows them to the user.
    pub fn warnings(&self) -> &[LoadWarning] {
        &self.warnings
    }

    /// Number of configuration variables (= [`Model::nv`]; mimic followers excluded).
    pub fn nq(&self) -> usize {
        self.joints.len()
    }

    /// The number of degrees of freedom, or [`ModelError::NoDof`](crate::ModelError::NoDof)
    /// if there are none (every joint fixed or locked). For callers that need at least one
    /// moving joint (benchmarks, controllers); loading such a model is not an error.
    pub fn require_dof(&self) -> Result<usize, crate::ModelError> {
        if self.nv() == 0 {
            return Err(crate::ModelError::NoDof {
                robot: self.name.clone(),
            });
        }
        Ok(self.nv())
    }

    /// Number of velocity variables (degrees of freedom): the moving joints that are not
    /// mimic followers.
    pub fn nv(&self) -> usize {
        self.joints.len()
    }

    /// The moving joints that are coordinates of `q`, in model (depth-first) order;
    /// `joints()[i].index == i`. Mimic followers are in [`mimic_joints`](Self::mimic_joints).
    pub fn joints(&self) -> &[JointInfo] {
        &self.joints
    }

    /// Names of the moving joints, in model order.
    pub fn joint_names(&self) -> impl Iterator<Item = &str> {
        self.joints.iter().map(|j| j.name.as_str())
    }

    /// Index in `q` of the moving joint named `name` (`None` if it is unknown, fixed, locked
    /// or a mimic follower).
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// The link named `name` (every URDF link, also those behind fixed or locked joints).
    pub fn link_id(&self, name: &str) -> Option<LinkId> {
        self.links.iter().position(|l| l.name == name).map(LinkId)
    }

    /// The link at position `index` of [`Model::link_names`] (Pinocchio's
    /// frame id is another numbering; `None` when `index ≥ num_links`).
    pub fn link_at(&self, index: usize) -> Option<LinkId> {
        (index < self.links.len()).then_some(LinkId(index))
    }

    /// Names of all URDF links, in the order of [`LinkId::index`] (depth-first).
    pub fn link_names(&self) -> impl Iterator<Item = &str> {
        self.links.iter().map(|l| l.name.as_str())
    }

    /// Name of a link.
    pub fn link_name(&self, link: LinkId) -> &str {
        &self.links[link.0].name
    }

    /// Number of URDF links.
    pub fn num_links(&self) -> usize {
        self.links.len()
    }

    /// Gravity in the root frame (m/s²).
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }

    /// Total mass of all links and payloads (kg), including those welded to the root.
    pub fn total_mass(&self) -> f64 {
        self.total_mass
    }

    /// Index in `q` of the moving joint whose motion carries `link` (`None` if the link is
    /// welded to the root). A link carried by a mimic follower gives the joint that drives
    /// the follower.
    pub fn supporting_joint(&self, link: LinkId) -> Option<usize> {
        let b = self.links[link.0].body;
        if b == ROOT {
            return None;
        }
        Some(match &self.mimic {
            Some(m) => m.coord[b],
            None => b,
        })
    }

    /// Whether moving joint `ancestor` lies on the path from the root to joint `joint`
    /// (indices in `q`; a joint counts as its own ancestor).
    pub fn is_ancestor(&self, ancestor: usize, joint: usize) -> bool {
        let (a, j) = match &self.mimic {
            Some(m) => (m.body_of[ancestor], m.body_of[joint]),
            None => (ancestor, joint),
        };
        a <= j && j < self.bodies[a].subtree_end
    }

    /// Parent moving joint of joint `i` (indices in `q`; `None` if its parent is the root).
    /// Mimic followers on the way are skipped: the result is the nearest ancestor that is a
    /// coordinate of `q`.
    pub fn parent_joint(&self, i: usize) -> Option<usize> {
        match &self.mimic {
            None => {
                let p = self.bodies[i].parent;
                (p != ROOT).then_some(p)
            }
            Some(m) => {
                let mut b = self.bodies[m.body_of[i]].parent;
                while b != ROOT {
                    if m.body_of[m.coord[b]] == b {
                        return Some(m.coord[b]);
                    }
                    b = self.bodies[b].parent;
                }
                None
            }
        }
    }
}
