//! The data layout of [`crate::lanes`], shared by its kernels: the lane types, the packed
//! per-lane body parameters of a [`LaneModel`], the per-body scratch, and the packing of
//! symmetric matrices.

/// Lanes per call: one AVX2 register of `f64`.
pub const LANES: usize = 4;

/// One value per lane.
pub type Lanes = [f64; LANES];

/// The numeric parameters of one moving body, per lane.
#[derive(Clone, Debug)]
pub(crate) struct BodyLanes {
    /// Parent body, or `ROOT` (shared).
    pub(crate) parent: usize,
    /// Prismatic (true) or revolute joint (shared).
    pub(crate) prismatic: bool,
    /// `X_tree` rotation, row-major: entry `(r, c)` at `3 r + c`.
    pub(crate) xrot: [Lanes; 9],
    /// `X_tree` translation (m).
    pub(crate) xtrans: [Lanes; 3],
    /// Mass (kg).
    pub(crate) mass: Lanes,
    /// First moment `m c` (kg·m), body frame.
    pub(crate) h: [Lanes; 3],
    /// Rotational inertia about the body origin (kg·m²): xx, xy, xz, yy, yz, zz.
    pub(crate) io: [Lanes; 6],
}

/// Four models of one structure, their parameters packed per lane for
/// [`aba_lanes`](super::aba_lanes), [`gravity_lanes`](super::gravity_lanes) and
/// [`crba_lanes`](super::crba_lanes). Built once; immutable.
#[derive(Clone, Debug)]
pub struct LaneModel {
    pub(crate) bodies: Vec<BodyLanes>,
    /// Per link: its body (or `ROOT`) and its origin in the body frame (m), per lane.
    pub(crate) links: Vec<(usize, [Lanes; 3])>,
    /// Gravity in the root frame (m/s²), per lane.
    pub(crate) gravity: [Lanes; 3],
}

/// The `(row, column)` of the six unique entries of a symmetric 3 × 3 matrix, in the order
/// of [`BodyLanes::io`].
pub(crate) const SYM3: [(usize, usize); 6] = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];

/// Index of entry `(r, c)` (`r ≤ c`) of a symmetric 6 × 6 matrix packed as its upper
/// triangle, row by row (21 entries).
pub(crate) const fn p6(r: usize, c: usize) -> usize {
    // rows 0..r hold 6 + 5 + … + (6 − r + 1) entries
    r * 6 - r * (r.saturating_sub(1)) / 2 + (c - r)
}

/// Index of entry `(r, c)` of a packed symmetric 6 × 6 matrix, either order.
pub(crate) const fn s6(r: usize, c: usize) -> usize {
    if r <= c { p6(r, c) } else { p6(c, r) }
}

/// The per-body scratch of the recursions, per lane (world frame).
#[derive(Clone, Debug, Default)]
pub(crate) struct BodyWs {
    /// World rotation of the body frame, row-major.
    pub(crate) orot: [Lanes; 9],
    /// World position of the body origin (m).
    pub(crate) otrans: [Lanes; 3],
    /// World joint column `S = [p × z; z]` or `[z; 0]`.
    pub(crate) s: [Lanes; 6],
    /// World first moment `h' = R h + m p` (kg·m), stored by the placing kernel only.
    pub(crate) hw: [Lanes; 3],
    /// World rotational inertia about the world origin (kg·m²), the six entries of
    /// [`SYM3`], stored by the placing kernel only.
    pub(crate) iw: [Lanes; 6],
    /// Twist at the world origin.
    pub(crate) v: [Lanes; 6],
    /// `c = (V × S) q̇`.
    pub(crate) c: [Lanes; 6],
    /// Articulated bias force.
    pub(crate) pa: [Lanes; 6],
    /// Articulated inertia, packed upper triangle (in `crba_lanes`: the composite inertia's
    /// ten rigid-body parameters in its first ten entries).
    pub(crate) ia: [Lanes; 21],
    /// `U = Iᴬ S`.
    pub(crate) u: [Lanes; 6],
    /// `1 / D`, `D = Sᵀ U`.
    pub(crate) d_inv: Lanes,
    /// `τ − Sᵀ pᴬ`.
    pub(crate) uu: Lanes,
    /// Spatial acceleration at the world origin.
    pub(crate) a: [Lanes; 6],
}

#[cfg(test)]
mod tests {
    use super::*;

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
