//! The frame Jacobian of a link, world-aligned at the link origin.

use crate::data::Data;
use crate::kinematics::forward_kinematics;
use crate::model::{LinkId, Model, Motion1, ROOT};
use nalgebra::Matrix6xX;

/// The 6 × nv Jacobian of link `link` at configuration `q` (len nq, rad or m).
///
/// Rows are `[v (3); ω (3)]`: the linear velocity (m/s) of the link frame's origin and the
/// link's angular velocity (rad/s), both in world-aligned axes (Pinocchio's
/// `LOCAL_WORLD_ALIGNED`), so `[v; ω] = J q̇`. Columns of joints that do not move the link are
/// zero. Also runs [`forward_kinematics`], so [`Data::placement`] is updated. The result lands
/// in [`Data::jacobian`]. Allocation-free.
///
/// # Panics
/// If `q.len() != model.nq()` or `link` is not a link of `model`.
#[track_caller]
pub fn frame_jacobian<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    link: LinkId,
) -> &'d Matrix6xX<f64> {
    forward_kinematics(model, data, q);
    let p = data.link_se3[link.0].trans;
    data.jacobian.fill(0.0);
    let mut j = model.links[link.0].body;
    while j != ROOT {
        let o = &data.ws.o_m[j];
        let z = o.rot.column(2).into_owned();
        let mut col = data.jacobian.column_mut(j);
        match model.bodies[j].motion {
            Motion1::RevoluteZ => {
                let lin = z.cross(&(p - o.trans));
                col.fixed_rows_mut::<3>(0).copy_from(&lin);
                col.fixed_rows_mut::<3>(3).copy_from(&z);
            }
            Motion1::PrismaticZ => col.fixed_rows_mut::<3>(0).copy_from(&z),
        }
        j = model.bodies[j].parent;
    }
    &data.jacobian
}
