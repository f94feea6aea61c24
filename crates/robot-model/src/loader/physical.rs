//! Physical checks: masses and inertia tensors of links, joint limits, payloads, and the
//! regularity of the mass matrix of the built model.
//!
//! Uses [`super::scan`] (the raw joint limits).

use super::scan::RawJoint;
use crate::error::ModelError;
use crate::model::{
    Body, JointInfo, JointKind, MAX_LENGTH, MAX_MASS, Model, Motion1, Payload, ROOT,
};
use crate::spatial::{Inertia, rpy_to_matrix};
use nalgebra::{Matrix3, Vector3};

/// Relative tolerance of the triangle-inequality check (`I_a + I_b ≥ I_c (1 − tol)`).
const TRIANGLE_TOL: f64 = 1e-6;

/// Principal moments, ascending (NaN if not finite).
fn principal_moments(i: &Matrix3<f64>) -> [f64; 3] {
    if i.iter().any(|x| !x.is_finite()) {
        return [f64::NAN; 3];
    }
    // bounded iterations: absurd magnitudes report NaN moments instead of looping
    let Some(eig) = nalgebra::SymmetricEigen::try_new(*i, f64::EPSILON, 1000) else {
        return [f64::NAN; 3];
    };
    let mut m = [eig.eigenvalues[0], eig.eigenvalues[1], eig.eigenvalues[2]];
    m.sort_by(f64::total_cmp);
    m
}

/// Relative tolerance below zero for the smallest principal moment (rounding in published
/// tables): a moment ≥ −1e-6 · (largest moment) counts as zero.
const PSD_TOL: f64 = 1e-6;

/// Link inertia in the link frame, or `None` if massless. Validates mass and tensor.
///
/// Default policy: no `<inertial>`, or 0 kg with a zero tensor, is massless; a positive mass
/// needs a positive semi-definite tensor obeying the triangle inequality (a zero tensor is a
/// point mass). `strict` (for links on moving joints with [`LoadOptions::strict_inertia`])
/// requires an `<inertial>` with a positive mass and a positive definite tensor.
pub(super) fn link_inertia(
    file: &str,
    link: &urdf_rs::Link,
    has_inertial: bool,
    strict: bool,
) -> Result<Option<Inertia>, ModelError> {
    if !has_inertial {
        if strict {
            return Err(ModelError::MissingInertial {
                file: file.into(),
                link: link.name.clone(),
            });
        }
        return Ok(None);
    }
    let inl = &link.inertial;
    let t = &inl.inertia;
    let mass = inl.mass.value;
    let tensor = Matrix3::new(
        t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz,
    );
    let invalid_mass = || ModelError::InvalidMass {
        file: file.into(),
        link: link.name.clone(),
        mass,
    };
    if !(mass.is_finite() && mass >= 0.0) || (strict && mass <= 0.0) {
        return Err(invalid_mass());
    }
    let zero_tensor = tensor.iter().all(|x| *x == 0.0);
    if mass == 0.0 {
        if zero_tensor {
            return Ok(None);
        }
        return Err(ModelError::InertiaWithoutMass {
            file: file.into(),
            link: link.name.clone(),
            moments: principal_moments(&tensor),
        });
    }
    let moments = principal_moments(&tensor);
    let [a, b, c] = moments;
    if strict && !moments.iter().all(|m| m.is_finite() && *m > 0.0) {
        return Err(ModelError::InertiaNotPositiveDefinite {
            file: file.into(),
            link: link.name.clone(),
            moments,
        });
    }
    if !moments.iter().all(|m| m.is_finite()) || a < -PSD_TOL * c.abs() {
        return Err(ModelError::InertiaNotPositiveSemidefinite {
            file: file.into(),
            link: link.name.clone(),
            moments,
        });
    }
    if a + b < c * (1.0 - TRIANGLE_TOL) {
        return Err(ModelError::TriangleInequality {
            file: file.into(),
            link: link.name.clone(),
            moments,
        });
    }
    let r = rpy_to_matrix(inl.origin.rpy.0);
    let com = Vector3::from(inl.origin.xyz.0);
    Ok(Some(Inertia::from_com(
        mass,
        com,
        r * tensor * r.transpose(),
    )))
}

/// Relative pivot tolerance of [`check_mass_matrix_regular`]: a pivot `d_i ≤ 1e-12 · M_ii`
/// (or ≤ [`MIN_PIVOT`]) counts as zero.
const PIVOT_TOL: f64 = 1e-12;

/// Absolute pivot floor of [`check_mass_matrix_regular`], kg·m² (kg for prismatic joints).
const MIN_PIVOT: f64 = 1e-20;

/// Stage 7: M(0) must be positive definite. Its L D Lᵀ factorisation (dense, in model
/// order) names the first joint whose pivot vanishes; this catches every massless
/// arrangement [`check_joints_move_mass`] cannot see, such as a massless link between two
/// coaxial joints.
pub(super) fn check_mass_matrix_regular(file: &str, model: &Model) -> Result<(), ModelError> {
    let n = model.nv();
    if n == 0 {
        return Ok(());
    }
    let mut data = crate::Data::new(model);
    let mut l = crate::crba(model, &mut data, &vec![0.0; n]).clone();
    // in place: lower triangle becomes L (unit diagonal implied), diagonal becomes D
    for i in 0..n {
        let diagonal = l[(i, i)];
        for k in 0..i {
            let lik = l[(i, k)];
            l[(i, i)] -= lik * lik * l[(k, k)];
        }
        let d = l[(i, i)];
        if !(d.is_finite() && d > PIVOT_TOL * diagonal && d > MIN_PIVOT) {
            return Err(ModelError::SingularMassMatrix {
                file: file.to_owned(),
                joint: model.joints[i].name.clone(),
                pivot: d,
                diagonal,
            });
        }
        for r in i + 1..n {
            let mut x = l[(r, i)];
            for k in 0..i {
                x -= l[(r, k)] * l[(i, k)] * l[(k, k)];
            }
            l[(r, i)] = x / d;
        }
    }
    Ok(())
}

/// Stage 6: every moving joint must move something with inertia about its axis (mass along
/// it, for a prismatic joint), else M(q) is singular. Composite inertias at q = 0.
pub(super) fn check_joints_move_mass(
    file: &str,
    bodies: &[Body],
    joints: &[JointInfo],
) -> Result<(), ModelError> {
    let mut composite: Vec<Inertia> = bodies.iter().map(|b| b.inertia).collect();
    for i in (0..bodies.len()).rev() {
        let resist = match bodies[i].motion {
            Motion1::RevoluteZ => composite[i].i_o[(2, 2)],
            Motion1::PrismaticZ => composite[i].mass,
        };
        if resist.is_nan() || resist <= 0.0 {
            return Err(ModelError::MasslessJoint {
                file: file.to_owned(),
                joint: joints[i].name.clone(),
            });
        }
        let p = bodies[i].parent;
        if p != ROOT {
            let c = composite[i].transformed(&bodies[i].x_tree);
            composite[p].add_assign(&c);
        }
    }

    Ok(())
}

/// A moving joint's `<limit>`: lower ≤ upper (not for continuous joints, whose position
/// limits URDF ignores), velocity and effort bounds ≥ 0.
pub(super) fn check_joint_limits(
    file: &str,
    joint: &str,
    kind: JointKind,
    raw: &RawJoint,
) -> Result<(), ModelError> {
    let limit_err = |reason: String| ModelError::InvalidLimit {
        file: file.to_owned(),
        joint: joint.to_owned(),
        reason,
    };
    if kind != JointKind::Continuous && raw.has_limit {
        let (lo, hi) = raw.range();
        if lo > hi {
            return Err(limit_err(format!("lower {lo} > upper {hi}")));
        }
    }
    if let Some(v) = raw.velocity.filter(|v| *v < 0.0) {
        return Err(limit_err(format!("negative velocity limit {v}")));
    }
    if let Some(e) = raw.effort.filter(|e| *e < 0.0) {
        return Err(limit_err(format!("negative effort limit {e}")));
    }
    Ok(())
}

/// A payload's mass (finite, in [0, [`MAX_MASS`]] kg) and centre of mass (finite, within
/// ±[`MAX_LENGTH`] m per component).
pub(super) fn check_payload(file: &str, p: &Payload) -> Result<(), ModelError> {
    if !(p.mass.is_finite() && (0.0..=MAX_MASS).contains(&p.mass)) {
        return Err(ModelError::InvalidPayload {
            file: file.to_owned(),
            link: p.link.clone(),
            reason: format!(
                "mass {} kg is negative, not finite or beyond the bound {MAX_MASS:e} kg",
                p.mass
            ),
        });
    }
    if !p.com.iter().all(|x| x.is_finite() && x.abs() <= MAX_LENGTH) {
        return Err(ModelError::InvalidPayload {
            file: file.to_owned(),
            link: p.link.clone(),
            reason: format!(
                "centre of mass {:?} m is not finite or beyond the bound ±{MAX_LENGTH:e} m",
                p.com
            ),
        });
    }
    Ok(())
}
