//! Barrier forms behind one trait ([`BarrierForm`]): each supplies, per
//! joint, `V1`, the virtual control `α`, its time derivative `α̇` and the
//! coupling `c` (the coefficient of `z` in `V̇1`), so that the second step
//! `V2 = V1 + ½ zᵀMz` gives `τ2 = −c − k2 z` (smooth form, erratum 5) or the
//! paper's Moore–Penrose form (15) with `Σ c_i z_i`. In every form `α` is
//! chosen so that `V̇1 = −k1·(positive definite) + Σ c_i z_i` exactly,
//! including the motion of the bounds. `α̇` is the exact time derivative
//! of `α` along the trajectory (forward-mode [`Dual`] numbers seeded with
//! `x2`, `ẋ_d`, `ẍ_d` and the bounds' derivatives); derivations and sources
//! in docs/barriers.md.
//!
//! Notation per joint: `e = x1 − x_d`; position bounds `k_l(t) < x1 < k_u(t)`;
//! error bounds `−b_l(t) < e < b_u(t)`, `b_u = k_u − x_d`, `b_l = x_d − k_l`
//! (or given directly, [`JointInput::err`]).

use super::dual::{Dual, ell, eta, sinc};
use super::profile::{BoundSample, Jet};
use lanes::math;

/// One joint's inputs to a form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointInput {
    /// Position `x1` (rad).
    pub x1: f64,
    /// Velocity `x2` (rad/s).
    pub x2: f64,
    /// Reference `x_d` (rad).
    pub xd: f64,
    /// `ẋ_d` (rad/s).
    pub xd_dot: f64,
    /// `ẍ_d` (rad/s²).
    pub xd_ddot: f64,
    /// Gain `k1 > 0` (1/s).
    pub k1: f64,
    /// Position bounds `k_l < x1 < k_u` with derivatives.
    pub pos: BoundSample,
    /// Error bounds `−b_l < e < b_u` as `(lower = −b_l, upper = b_u)` with derivatives.
    pub err: BoundSample,
}

/// One joint's outputs of a form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointOutput {
    /// Contribution to `V1` (≥ 0, 0 only at `e = 0`).
    pub v1: f64,
    /// Virtual control `α` (rad/s).
    pub alpha: f64,
    /// `α̇` (rad/s²).
    pub alpha_dot: f64,
    /// Coupling `c` (coefficient of `z` in `V̇1`); `τ2 = −c − k2 z` (smooth).
    pub coupling: f64,
}

/// A barrier form: the first backstepping step of one joint under moving bounds.
pub trait BarrierForm: core::fmt::Debug + Send + Sync {
    /// Short name (`"iblf"`, `"log"`, `"tan"`, `"ppc"`).
    fn name(&self) -> &'static str;

    /// True when the state (and, for the iBLF, the reference) is strictly
    /// inside the bounds, where [`joint`](Self::joint) is finite.
    fn inside(&self, j: &JointInput) -> bool;

    /// `V1`, `α`, `α̇` and the coupling (inside the bounds).
    fn joint(&self, j: &JointInput) -> JointOutput;
}

/// Which form (scenario `[barrier] form`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "snake_case")
)]
pub enum FormKind {
    /// [`IntegralBlf`].
    Iblf,
    /// [`LogBlf`].
    Log,
    /// [`TanBlf`].
    Tan,
    /// [`PrescribedPerformance`].
    Ppc,
}

impl FormKind {
    /// The form.
    pub fn form(self) -> &'static dyn BarrierForm {
        match self {
            FormKind::Iblf => &IntegralBlf,
            FormKind::Log => &LogBlf,
            FormKind::Tan => &TanBlf,
            FormKind::Ppc => &PrescribedPerformance,
        }
    }

    /// `"iblf"`, `"log"`, `"tan"` or `"ppc"`.
    pub fn name(self) -> &'static str {
        self.form().name()
    }
}

impl core::str::FromStr for FormKind {
    type Err = crate::spec::ParseNameError;
    /// `"iblf"`, `"log"`, `"tan"` or `"ppc"`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "iblf" => Ok(FormKind::Iblf),
            "log" => Ok(FormKind::Log),
            "tan" => Ok(FormKind::Tan),
            "ppc" => Ok(FormKind::Ppc),
            _ => Err(crate::spec::ParseNameError {
                what: "barrier form",
                got: alloc::borrow::ToOwned::to_owned(s),
                expected: &["iblf", "log", "tan", "ppc"],
            }),
        }
    }
}

/// A bound as two duals: `(k, k̇)` and `(k̇, k̈)`.
#[inline]
fn jet(j: Jet) -> (Dual, Dual) {
    (Dual::new(j.0, j.1), Dual::new(j.1, j.2))
}

/// The active side of the error bounds (Tee, Ren & Ge 2011's switch
/// `q(e)`): `(b, ḃ, b̈)` of `b_u` for `e > 0`, of `b_l` otherwise.
#[inline]
fn side(j: &JointInput, e: f64) -> Jet {
    if e > 0.0 {
        j.err.upper
    } else {
        (-j.err.lower.0, -j.err.lower.1, -j.err.lower.2)
    }
}

#[inline]
fn inside_err(j: &JointInput) -> bool {
    let e = j.x1 - j.xd;
    j.err.lower.0 < e && e < j.err.upper.0
}

/// The paper's integral BLF (7) generalised to asymmetric time-varying
/// position bounds: `V1 = ∫_0^e σ g(σ + x_d, t) dσ` with
/// `g(s, t) = h²/((k_u − s)(s − k_l))`, `h = (k_u − k_l)/2` (the paper's
/// `k²/(k² − s²)` at `k_l = −k`, `k_u = k`). With `a = k_u − x_d`,
/// `b = x_d − k_l`, `p = −e/a`, `r = e/b`, `η(x) = (x − ln(1+x))/x²`,
/// `ℓ(x) = ln(1+x)/x`, `J(x) = 1/(1+x) − η(x)`:
///
/// * `V1 = (h/2) e² [η(p)/a + η(r)/b]`;
/// * `ρ = (1/e)∫_0^e g dσ = (h/2)[ℓ(p)/a + ℓ(r)/b]` (the paper's (9)/(10));
/// * `∂V1/∂t|_{e, x_d} = e β`, `β = (e/2){ḣ[η(p)/a + η(r)/b] − h[k̇_u J(p)/a² − k̇_l J(r)/b²]}`;
/// * `α = −k1 e + (ρ ẋ_d − β)/g(x1)` (the paper's (11) plus the bound-motion
///   term), so `V̇1 = −k1 g(x1) e² + g(x1) e z` and the coupling is `g(x1) e`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct IntegralBlf;

impl BarrierForm for IntegralBlf {
    fn name(&self) -> &'static str {
        "iblf"
    }

    fn inside(&self, j: &JointInput) -> bool {
        let (l, u) = (j.pos.lower.0, j.pos.upper.0);
        l < j.x1 && j.x1 < u && l < j.xd && j.xd < u
    }

    fn joint(&self, j: &JointInput) -> JointOutput {
        let x1 = Dual::new(j.x1, j.x2);
        let xd = Dual::new(j.xd, j.xd_dot);
        let xdd = Dual::new(j.xd_dot, j.xd_ddot);
        let (ku, kud) = jet(j.pos.upper);
        let (kl, kld) = jet(j.pos.lower);
        let e = x1 - xd;
        let a = ku - xd;
        let b = xd - kl;
        let h = (ku - kl).scale(0.5);
        let hd = (kud - kld).scale(0.5);
        let p = -(e / a);
        let r = e / b;
        let (lp, dlp) = ell(p.v);
        let (lr, dlr) = ell(r.v);
        let (ep, dep) = eta(p.v);
        let (er, der) = eta(r.v);
        let (lp, lr) = (p.chain(lp, dlp), r.chain(lr, dlr));
        let (ep, er) = (p.chain(ep, dep), r.chain(er, der));
        let one = Dual::cst(1.0);
        let jp = (one + p).recip() - ep;
        let jr = (one + r).recip() - er;
        let half_h = h.scale(0.5);
        let rho = half_h * (lp / a + lr / b);
        let etas = ep / a + er / b;
        let v1 = half_h.v * e.v * e.v * etas.v;
        let beta = e.scale(0.5) * (hd * etas - h * (kud * jp / (a * a) - kld * jr / (b * b)));
        let g = h * h / ((ku - x1) * (x1 - kl));
        let alpha = -(e.scale(j.k1)) + (rho * xdd - beta) / g;
        JointOutput {
            v1,
            alpha: alpha.v,
            alpha_dot: alpha.d,
            coupling: g.v * e.v,
        }
    }
}

/// The log BLF of He, Chen & Yin (2016) on the error, with asymmetric
/// time-varying error bounds as in Tee, Ren & Ge (2011): on the active side
/// `b` ([`side`]: `b_u` for `e > 0`, `b_l` otherwise),
/// `V1 = ½ ln(b²/(b² − e²))`, coupling `e/(b² − e²)`,
/// `α = ẋ_d − k1 e + e ḃ/b` (cancels `∂V1/∂b · ḃ = −e²ḃ/(b(b² − e²))`),
/// so `V̇1 = −k1 e²/(b² − e²) + e z/(b² − e²)`. With constant symmetric error
/// bounds `±k_b` it is [`crate::LogBlfController`]'s law, operation for
/// operation (the `ḃ` terms are skipped when `ḃ = b̈ = 0`).
/// `α` is continuous at `e = 0`; `α̇` jumps there by `ė(ḃ_u/b_u − ḃ_l/b_l)`
/// when the two sides move at different relative rates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LogBlf;

impl BarrierForm for LogBlf {
    fn name(&self) -> &'static str {
        "log"
    }

    fn inside(&self, j: &JointInput) -> bool {
        inside_err(j)
    }

    fn joint(&self, j: &JointInput) -> JointOutput {
        let e = j.x1 - j.xd;
        let (kb, kbd, kbdd) = side(j, e);
        let v1 = -0.5 * math::ln_1p(-(e * e) / (kb * kb));
        let coupling = e / ((kb - e) * (kb + e));
        let mut alpha = j.xd_dot - j.k1 * e;
        let e_dot = j.x2 - j.xd_dot;
        let mut alpha_dot = j.xd_ddot - j.k1 * e_dot;
        if kbd != 0.0 || kbdd != 0.0 {
            let nu = kbd / kb;
            let nu_dot = kbdd / kb - nu * nu;
            alpha += e * nu;
            alpha_dot += e_dot * nu + e * nu_dot;
        }
        JointOutput {
            v1,
            alpha,
            alpha_dot,
            coupling,
        }
    }
}

/// The tan-type BLF (Jin 2019, IEEE TAC 64(7), "universal barrier
/// functions"; Xu et al.): on the active side `b`,
/// `V1 = (b²/π) tan(θ)`, `θ = π e²/(2b²) ∈ [0, π/2)`; coupling
/// `∂V1/∂e = e sec²θ`; `∂V1/∂b = e sec²θ · (e/b)(sinc 2θ − 1)`, cancelled by
/// `α = ẋ_d − k1 e + e (ḃ/b)(1 − sinc 2θ)`, so `V̇1 = −k1 e² sec²θ + e sec²θ z`.
/// As `b → ∞` it tends to the quadratic `½ e²` (tan θ ≈ θ).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TanBlf;

impl BarrierForm for TanBlf {
    fn name(&self) -> &'static str {
        "tan"
    }

    fn inside(&self, j: &JointInput) -> bool {
        inside_err(j)
    }

    fn joint(&self, j: &JointInput) -> JointOutput {
        let e = Dual::new(j.x1 - j.xd, j.x2 - j.xd_dot);
        let (b, bd) = jet(side(j, e.v));
        let xdd = Dual::new(j.xd_dot, j.xd_ddot);
        let th = e * e / (b * b) * core::f64::consts::FRAC_PI_2;
        let (s, ds) = sinc(2.0 * th.v);
        let sn = (th.scale(2.0)).chain(s, ds);
        let alpha = xdd - e.scale(j.k1) + e * (bd / b) * (Dual::cst(1.0) - sn);
        let c = libm::cos(th.v);
        let sec2 = 1.0 / (c * c);
        JointOutput {
            v1: b.v * b.v / core::f64::consts::PI * libm::tan(th.v),
            alpha: alpha.v,
            alpha_dot: alpha.d,
            coupling: e.v * sec2,
        }
    }
}

/// Prescribed performance (Bechlioulis & Rovithakis 2008, IEEE TAC 53(9)):
/// the error transformation `ε = ½ ln((1 + e/b_l)/(1 − e/b_u))` (the
/// inverse of `e = S(ε)` with `S` mapping ℝ onto `(−b_l, b_u)`; `atanh(e/ρ)`
/// for the symmetric funnel `b_l = b_u = ρ(t)`, `ρ = (ρ0 − ρ∞)e^{−lt} + ρ∞`
/// as a [`super::Curve::Funnel`]); `V1 = ½ ε²`;
/// `ε̇ = r_e ė + ε_t`, `r_e = ½[1/(b_l + e) + 1/(b_u − e)] > 0`,
/// `ε_t = −(e/2)[ḃ_l/(b_l(b_l + e)) + ḃ_u/(b_u(b_u − e))]`;
/// `α = ẋ_d − (k1 ε + ε_t)/r_e`, so `ε̇ = −k1 ε + r_e z`,
/// `V̇1 = −k1 ε² + ε r_e z`; coupling `ε r_e`. Bounded `ε` is `e` inside the funnel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrescribedPerformance;

impl BarrierForm for PrescribedPerformance {
    fn name(&self) -> &'static str {
        "ppc"
    }

    fn inside(&self, j: &JointInput) -> bool {
        inside_err(j)
    }

    fn joint(&self, j: &JointInput) -> JointOutput {
        let e = Dual::new(j.x1 - j.xd, j.x2 - j.xd_dot);
        let xdd = Dual::new(j.xd_dot, j.xd_ddot);
        let (lo, lod) = jet(j.err.lower);
        let (bu, bud) = jet(j.err.upper);
        let (bl, bld) = (-lo, -lod);
        let ln1p = |x: Dual| x.chain(math::ln_1p(x.v), 1.0 / (1.0 + x.v));
        let eps = (ln1p(e / bl) - ln1p(-(e / bu))).scale(0.5);
        let re = ((bl + e).recip() + (bu - e).recip()).scale(0.5);
        let et = -(e.scale(0.5)) * (bld / (bl * (bl + e)) + bud / (bu * (bu - e)));
        let alpha = xdd - (eps.scale(j.k1) + et) / re;
        JointOutput {
            v1: 0.5 * eps.v * eps.v,
            alpha: alpha.v,
            alpha_dot: alpha.d,
            coupling: eps.v * re.v,
        }
    }
}
