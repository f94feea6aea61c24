//! Forward dynamics `q̈ = FD(q, q̇, τ) = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q))`: the articulated-body
//! algorithm (ABA) and a variant that factorises the CRBA mass matrix (tree-sparse LᵀDL).

use crate::crba::crba_core;
use crate::data::{Data, Workspace};
use crate::kinematics::{add_joint_velocity, cross_joint_velocity, joint_placement};
use crate::model::{Model, Motion1, ROOT};
use crate::rnea::{check_len, rnea_core};
use crate::spatial::{Force, Motion, transform_inertia_matrix};
use nalgebra::{DMatrix, DVector, Vector3, Vector6};

/// Forward dynamics `q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q))` (paper eq. 1 solved for q̈).
///
/// This is [`forward_dynamics_aba`], the faster of the two variants on the 6- and 7-DOF
/// benchmarks and level with [`forward_dynamics_cholesky`] on the 2-link arm (see the crate
/// README for the numbers). `q`, `v`, `tau` (len nv). The result
/// (rad/s² or m/s²) lands in [`Data::ddq`]. Allocation-free.
///
/// # Panics
/// If a slice length differs from `model.nv()`.
#[track_caller]
pub fn forward_dynamics<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> &'d DVector<f64> {
    forward_dynamics_aba(model, data, q, v, tau)
}

#[inline(always)]
fn s_col(m: Motion1, y: &nalgebra::Matrix6<f64>) -> Vector6<f64> {
    match m {
        Motion1::RevoluteZ => y.column(5).into_owned(),
        Motion1::PrismaticZ => y.column(2).into_owned(),
    }
}

#[inline(always)]
fn s_comp(m: Motion1, x: &Vector6<f64>) -> f64 {
    match m {
        Motion1::RevoluteZ => x[5],
        Motion1::PrismaticZ => x[2],
    }
}

#[inline(always)]
pub(crate) fn aba_core(
    model: &Model,
    ws: &mut Workspace,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    out: &mut DVector<f64>,
) {
    let n = model.nv();
    // pass 1: kinematics, bias terms
    for (i, body) in model.bodies.iter().enumerate() {
        let x = joint_placement(body, q[i]);
        let p = body.parent;
        let mut vi = if p == ROOT {
            Motion::zero()
        } else {
            x.act_inv_motion(&ws.v[p])
        };
        add_joint_velocity(body.motion, &mut vi, v[i]);
        ws.c[i] = cross_joint_velocity(body.motion, &vi, v[i]);
        let h = body.inertia.mul_motion(&vi);
        ws.pa[i] = vi.cross_force(&h);
        ws.ia[i] = body.inertia.to_matrix();
        ws.v[i] = vi;
        ws.li_m[i] = x;
    }
    // pass 2: articulated inertias
    for i in (0..n).rev() {
        let body = &model.bodies[i];
        let ia = ws.ia[i];
        let u = s_col(body.motion, &ia);
        let d_inv = 1.0 / s_comp(body.motion, &u);
        let pa = ws.pa[i];
        let uu = tau[i]
            - match body.motion {
                Motion1::RevoluteZ => pa.ang.z,
                Motion1::PrismaticZ => pa.lin.z,
            };
        ws.u[i] = u;
        ws.d_inv[i] = d_inv;
        ws.uu[i] = uu;
        let p = body.parent;
        if p != ROOT {
            let ia_a = ia - (u * d_inv) * u.transpose();
            let c = ws.c[i].to_vector();
            let pa_a = pa.to_vector() + ia_a * c + u * (uu * d_inv);
            let x = &ws.li_m[i];
            ws.ia[p] += transform_inertia_matrix(x, &ia_a);
            let fp = x.act_force(&Force::from_vector(&pa_a));
            ws.pa[p].add_assign(&fp);
        }
    }
    // pass 3: accelerations
    let a0 = Motion {
        lin: -model.gravity,
        ang: Vector3::zeros(),
    };
    for (i, body) in model.bodies.iter().enumerate() {
        let p = body.parent;
        let ap = if p == ROOT { a0 } else { ws.a[p] };
        let ai = ws.li_m[i].act_inv_motion(&ap).add(&ws.c[i]);
        let av = ai.to_vector();
        let qdd = (ws.uu[i] - ws.u[i].dot(&av)) * ws.d_inv[i];
        let mut ai = ai;
        add_joint_velocity(body.motion, &mut ai, qdd);
        ws.a[i] = ai;
        out[i] = qdd;
    }
}

/// Forward dynamics by the articulated-body algorithm (Featherstone), O(nv).
///
/// `q`, `v`, `tau` (len nv). The result (rad/s² or m/s²) lands in [`Data::ddq`].
/// Allocation-free.
///
/// # Panics
/// If a slice length differs from `model.nv()`.
#[track_caller]
pub fn forward_dynamics_aba<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> &'d DVector<f64> {
    let n = model.nv();
    check_len("forward_dynamics: q", q, n);
    data.check_model(model);
    check_len("forward_dynamics: v", v, n);
    check_len("forward_dynamics: tau", tau, n);
    aba_core(model, &mut data.ws, q, v, tau, &mut data.ddq);
    &data.ddq
}

/// In-place tree-sparse LᵀDL factorisation `H = Lᵀ D L` (Featherstone, RBDA §6.5): only
/// entries (i, j) with j an ancestor of i are touched. `H`'s strict lower triangle receives L,
/// its diagonal D.
fn ltdl_in_place(model: &Model, h: &mut DMatrix<f64>) {
    for k in (0..model.nv()).rev() {
        let mut i = model.bodies[k].parent;
        while i != ROOT {
            let a = h[(k, i)] / h[(k, k)];
            let mut j = i;
            while j != ROOT {
                h[(i, j)] -= a * h[(k, j)];
                j = model.bodies[j].parent;
            }
            h[(k, i)] = a;
            i = model.bodies[i].parent;
        }
    }
}

/// Solves `Lᵀ D L x = b` in place with the factor of [`ltdl_in_place`].
fn ltdl_solve(model: &Model, h: &DMatrix<f64>, x: &mut DVector<f64>) {
    let n = model.nv();
    for i in (0..n).rev() {
        let xi = x[i];
        let mut j = model.bodies[i].parent;
        while j != ROOT {
            x[j] -= h[(i, j)] * xi;
            j = model.bodies[j].parent;
        }
    }
    for i in 0..n {
        x[i] /= h[(i, i)];
    }
    for i in 0..n {
        let mut j = model.bodies[i].parent;
        let mut xi = x[i];
        while j != ROOT {
            xi -= h[(i, j)] * x[j];
            j = model.bodies[j].parent;
        }
        x[i] = xi;
    }
}

/// Forward dynamics by factorising the mass matrix: CRBA for M(q), RNEA for
/// `C(q, q̇) q̇ + g(q)`, then a tree-sparse LᵀDL solve.
///
/// Same contract as [`forward_dynamics_aba`]. Also fills [`Data::mass_matrix`] and
/// [`Data::nle`]. Allocation-free.
///
/// # Panics
/// If a slice length differs from `model.nv()`.
#[track_caller]
pub fn forward_dynamics_cholesky<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> &'d DVector<f64> {
    let n = model.nv();
    check_len("forward_dynamics: q", q, n);
    data.check_model(model);
    check_len("forward_dynamics: v", v, n);
    check_len("forward_dynamics: tau", tau, n);
    crba_core(model, &mut data.ws, q, &mut data.m);
    rnea_core::<true, false>(model, &mut data.ws, q, v, &[], &[], &mut data.nle);
    data.ws.chol.copy_from(&data.m);
    ltdl_in_place(model, &mut data.ws.chol);
    for ((d, t), h) in data.ddq.iter_mut().zip(tau).zip(data.nle.iter()) {
        *d = t - h;
    }
    ltdl_solve(model, &data.ws.chol, &mut data.ddq);
    &data.ddq
}
