//! Physical checks: masses and inertia tensors of links, joint limits and payloads. (The
//! regularity of the built model's mass matrix is [`crate::check_regular`], which the
//! loader calls at q = 0 for its warnings.)
//!
//! Uses [`super::scan`] (the raw joint limits).

use super::scan::RawJoint;
use crate::error::ModelError;
use crate::model::{JointKind, MAX_LENGTH, MAX_MASS, Payload};
use crate::spatial::{Inertia, rpy_to_matrix};
use crate::warning::LoadWarning;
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

/// Relative tolerance below zero for the smallest principal moment: a moment
/// `λ_min ≥ −1e-9 · max |λ|` is rounding and counts as zero (as does one within the
/// absolute floor [`MOMENT_FLOOR_PER_KG`] · m).
///
/// Why 1e-9: the symmetric eigen-solver is backward stable, so its moments are exact for a
/// tensor within a few ε · ‖I‖ (ε = 2.2e-16) of the one written; a tensor that is exactly
/// positive semi-definite but singular (a rod, the `[0, 0, 3e-6]` bases of anymal, go1 and
/// hyq, which come out as `[−2.2e-22, 0, 3e-6]`, −7e-17 relative) thus shows a negative
/// moment of order 1e-16 relative. 1e-9 leaves six orders of margin over that and still
/// flags every negative moment that is in the data rather than in the arithmetic (tiago's
/// antennas: −3.5e-8 against 9.1e-8, −0.39 relative).
const PSD_TOL: f64 = 1e-9;

/// A moment of this size per kilogram (kg·m² / kg) is rounding: ε · (1 m)², ε = 2.2e-16.
///
/// Why: a link of mass m moves, through any lever arm d of the order of a robot's size
/// (1 m), an inertia m · d² into its parents' composites, whose rounding is ε · m · d².
/// A moment below ε · m · (1 m)² is below that rounding, so numerically zero. It is the
/// floor that the relative [`PSD_TOL`] lacks for tensors that are zero up to noise, as
/// written in icub's URDF (`[−2.4e-35, 0, 2.4e-35]` kg·m² on the 1.34 kg head).
const MOMENT_FLOOR_PER_KG: f64 = f64::EPSILON;

/// What counts as zero for a principal moment of a link of `mass` kg with principal moments
/// `moments` (kg·m²): `max(1e-9 · max |λ|, ε · m · 1 m²)`.
fn moment_floor(mass: f64, moments: &[f64; 3]) -> f64 {
    let largest = moments.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    (PSD_TOL * largest).max(MOMENT_FLOOR_PER_KG * mass)
}

/// Link inertia in the link frame, or `None` if massless. Validates mass and tensor.
///
/// Default policy: no `<inertial>`, or 0 kg with a zero tensor, is massless; a zero tensor
/// with a positive mass is a point mass. A non-zero tensor with 0 kg, a tensor that is not
/// positive semi-definite (beyond [`moment_floor`]) or one that violates the triangle
/// inequality (beyond [`TRIANGLE_TOL`] and the floor) is
/// kept as written with a [`LoadWarning`] pushed to `warnings`; `strict_inertia`
/// ([`LoadOptions::strict_inertia`](crate::LoadOptions::strict_inertia), on every link)
/// refuses it instead. `strict_moving` (that option, for a link on a moving joint) also
/// requires an `<inertial>` with a positive mass and a positive definite tensor.
pub(super) fn link_inertia(
    file: &str,
    link: &urdf_rs::Link,
    has_inertial: bool,
    strict_inertia: bool,
    strict_moving: bool,
    warnings: &mut Vec<LoadWarning>,
) -> Result<Option<Inertia>, ModelError> {
    if !has_inertial {
        if strict_moving {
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
    if !(mass.is_finite() && mass >= 0.0) || (strict_moving && mass <= 0.0) {
        return Err(invalid_mass());
    }
    if mass == 0.0 && tensor.iter().all(|x| *x == 0.0) {
        return Ok(None);
    }
    let moments = principal_moments(&tensor);
    if mass == 0.0 {
        if strict_inertia {
            return Err(ModelError::InertiaWithoutMass {
                file: file.into(),
                link: link.name.clone(),
                moments,
            });
        }
        // kept as written (a rotational inertia without mass), as Pinocchio keeps it
        warnings.push(LoadWarning::InertiaWithoutMass {
            link: link.name.clone(),
            moments,
        });
    }
    let [a, b, c] = moments;
    let floor = moment_floor(mass, &moments);
    let not_psd = || ModelError::InertiaNotPositiveSemidefinite {
        file: file.into(),
        link: link.name.clone(),
        moments,
    };
    // a failed eigen-decomposition is an error either way: there are no moments to report
    if !moments.iter().all(|m| m.is_finite()) {
        return Err(not_psd());
    }
    let psd = a >= -floor;
    if !psd {
        if strict_inertia {
            return Err(not_psd());
        }
        warnings.push(LoadWarning::InertiaNotPositiveSemidefinite {
            link: link.name.clone(),
            mass,
            moments,
        });
    }
    if strict_moving && !moments.iter().all(|m| *m > 0.0) {
        return Err(ModelError::InertiaNotPositiveDefinite {
            file: file.into(),
            link: link.name.clone(),
            moments,
        });
    }
    // the triangle inequality is only meaningful for moments that are ≥ 0: a tensor that
    // is not positive semi-definite has its own warning
    if psd && a + b < c * (1.0 - TRIANGLE_TOL) - floor {
        if strict_inertia {
            return Err(ModelError::TriangleInequality {
                file: file.into(),
                link: link.name.clone(),
                moments,
            });
        }
        warnings.push(LoadWarning::TriangleInequality {
            link: link.name.clone(),
            mass,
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
