//! What the loader accepted but found physically suspect: [`LoadWarning`], held by the
//! model ([`Model::warnings`](crate::Model::warnings)).
//!
//! Pinocchio loads such files without a word; we load them too (by default) and say what is
//! suspect. [`LoadOptions::strict_inertia`](crate::LoadOptions::strict_inertia) turns the
//! inertia warnings into errors. The crate never prints: the command line and the Python
//! bindings decide how a warning reaches the user.

use std::fmt;

/// A physically suspect value in an accepted URDF. Each variant names the link or joint and
/// the values at fault; `Display` gives a one-line message (without the file name, which
/// [`Model::source`](crate::Model::source) holds).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum LoadWarning {
    /// The inertia tensor (about the centre of mass) has a negative principal moment beyond
    /// rounding: `λ_min < −max(1e-9 · max |λ|, ε · m · 1 m²)`. No mass distribution has such
    /// a tensor (Pinocchio loads it as written; so do we). Refused under `strict_inertia` as
    /// [`ModelError::InertiaNotPositiveSemidefinite`](crate::ModelError::InertiaNotPositiveSemidefinite).
    InertiaNotPositiveSemidefinite {
        /// The link.
        link: String,
        /// Mass (kg).
        mass: f64,
        /// Principal moments (eigenvalues), ascending, kg·m².
        moments: [f64; 3],
    },
    /// The principal moments violate the triangle inequality `I_a + I_b ≥ I_c` (relative
    /// tolerance 1e-6), which every physical mass distribution satisfies. Refused under
    /// `strict_inertia` as [`ModelError::TriangleInequality`](crate::ModelError::TriangleInequality).
    TriangleInequality {
        /// The link.
        link: String,
        /// Mass (kg).
        mass: f64,
        /// Principal moments (eigenvalues), ascending, kg·m².
        moments: [f64; 3],
    },
    /// A link has 0 kg but a non-zero inertia tensor, which no mass distribution has. Kept
    /// as written (a rotational inertia without mass), as Pinocchio keeps it. Refused under
    /// `strict_inertia` as [`ModelError::InertiaWithoutMass`](crate::ModelError::InertiaWithoutMass).
    InertiaWithoutMass {
        /// The link.
        link: String,
        /// Principal moments (eigenvalues), ascending, kg·m².
        moments: [f64; 3],
    },
    /// A moving joint moves no mass or inertia about its axis (mass along it, for a prismatic
    /// joint) at q = 0: the mass matrix is singular there. RNEA and CRBA work; forward
    /// dynamics does not ([`try_forward_dynamics`](crate::try_forward_dynamics) says so,
    /// [`check_regular`](crate::check_regular) refuses the model before a simulation).
    MasslessJoint {
        /// The joint.
        joint: String,
    },
    /// The mass matrix at q = 0 is singular: a vanishing pivot of M(0) = L D Lᵀ at this
    /// joint (a massless link between coaxial joints, …). Same consequences as
    /// [`LoadWarning::MasslessJoint`].
    SingularMassMatrix {
        /// The first joint (in model order) whose pivot vanishes.
        joint: String,
        /// The pivot d_i (kg·m², or kg for a prismatic joint).
        pivot: f64,
        /// The diagonal entry M_ii it is compared with.
        diagonal: f64,
    },
}

impl fmt::Display for LoadWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadWarning::InertiaNotPositiveSemidefinite {
                link,
                mass,
                moments,
            } => write!(
                f,
                "link `{link}` ({mass} kg): inertia tensor is not positive semi-definite (principal moments {moments:?} kg·m²); loaded as written"
            ),
            LoadWarning::TriangleInequality {
                link,
                mass,
                moments,
            } => write!(
                f,
                "link `{link}` ({mass} kg): principal moments {moments:?} kg·m² violate the triangle inequality I_a + I_b ≥ I_c; loaded as written"
            ),
            LoadWarning::InertiaWithoutMass { link, moments } => write!(
                f,
                "link `{link}` has mass 0 kg but a non-zero inertia tensor (principal moments {moments:?} kg·m²); loaded as written"
            ),
            LoadWarning::MasslessJoint { joint } => write!(
                f,
                "joint `{joint}` moves no mass or inertia about its axis at q = 0, so the mass matrix is singular there (forward dynamics and simulation need a regular one)"
            ),
            LoadWarning::SingularMassMatrix {
                joint,
                pivot,
                diagonal,
            } => write!(
                f,
                "joint `{joint}`: the mass matrix at q = 0 is singular (pivot {pivot:e} against diagonal M = {diagonal:e}; forward dynamics and simulation need a regular one)"
            ),
        }
    }
}
