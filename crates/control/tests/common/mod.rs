//! Test support: independent quadrature, a tiny reference network, and a
//! closed-form 2-DOF arm (no robot-model dependency).
#![allow(dead_code)]

use nn::RbfNetwork;

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n).
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n {
        let mut t = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, t);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * t * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            let dp = n as f64 * (t * p1 - p0) / (t * t - 1.0);
            let dt = p1 / dp;
            t -= dt;
            if dt.abs() < 1e-16 {
                let (mut q0, mut q1) = (1.0, t);
                for k in 2..=n {
                    let q2 = ((2 * k - 1) as f64 * t * q1 - (k - 1) as f64 * q0) / k as f64;
                    q0 = q1;
                    q1 = q2;
                }
                let dq = n as f64 * (t * q1 - q0) / (t * t - 1.0);
                x[i] = t;
                w[i] = 2.0 / ((1.0 - t * t) * dq * dq);
                break;
            }
        }
    }
    (x, w)
}

fn gl_panel(f: &dyn Fn(f64) -> f64, a: f64, b: f64, x: &[f64], w: &[f64]) -> f64 {
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    x.iter()
        .zip(w)
        .map(|(xi, wi)| wi * f(c + h * xi))
        .sum::<f64>()
        * h
}

/// Adaptive Gauss–Legendre (20-point panels, bisection until two halves agree
/// with the whole to `tol` relative).
pub fn integrate(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    let (x, w) = gauss_legendre(20);
    #[allow(clippy::too_many_arguments)]
    fn rec(
        f: &dyn Fn(f64) -> f64,
        a: f64,
        b: f64,
        whole: f64,
        tol: f64,
        depth: u32,
        x: &[f64],
        w: &[f64],
    ) -> f64 {
        let m = 0.5 * (a + b);
        let l = gl_panel(f, a, m, x, w);
        let r = gl_panel(f, m, b, x, w);
        if depth > 40 || (l + r - whole).abs() <= tol * (l + r).abs().max(1e-300) {
            l + r
        } else {
            rec(f, a, m, l, tol, depth + 1, x, w) + rec(f, m, b, r, tol, depth + 1, x, w)
        }
    }
    if a == b {
        return 0.0;
    }
    let whole = gl_panel(f, a, b, &x, &w);
    rec(f, a, b, whole, tol, 0, &x, &w)
}

/// A small reference network for the tests: per joint j, two Gaussian nodes
/// `exp(−‖ξ_j ∓ 1‖²/2)` (input `4n`, `2n` nodes). Independent of nn's networks.
#[derive(Debug, Clone)]
pub struct TinyNet {
    pub n: usize,
}

impl RbfNetwork for TinyNet {
    fn input_dim(&self) -> usize {
        4 * self.n
    }
    fn num_nodes(&self) -> usize {
        2 * self.n
    }
    fn regressor(&self, z: &[f64], s: &mut [f64]) {
        assert_eq!(z.len(), 4 * self.n);
        assert_eq!(s.len(), 2 * self.n);
        for j in 0..self.n {
            let xi = &z[4 * j..4 * j + 4];
            let dp: f64 = xi.iter().map(|v| (v - 1.0) * (v - 1.0)).sum();
            let dm: f64 = xi.iter().map(|v| (v + 1.0) * (v + 1.0)).sum();
            s[2 * j] = (-dp / 2.0).exp();
            s[2 * j + 1] = (-dm / 2.0).exp();
        }
    }
}

/// Closed-form 2-link planar arm in a vertical plane (standard Christoffel
/// form; link masses m, lengths l, centres of mass at lc, inertias about the
/// centre of mass I). Independent of the crate under test.
#[derive(Debug, Clone, Copy)]
pub struct Arm2 {
    pub m: [f64; 2],
    pub l: [f64; 2],
    pub lc: [f64; 2],
    pub i: [f64; 2],
    pub g: f64,
}

impl Arm2 {
    /// The paper's §4 arm (Table 1; centres at l/2).
    pub fn paper() -> Self {
        Arm2 {
            m: [2.5, 1.2],
            l: [0.75, 0.45],
            lc: [0.375, 0.225],
            i: [0.35156, 0.06075],
            g: 9.81,
        }
    }
    pub fn mass(&self, q: [f64; 2]) -> [[f64; 2]; 2] {
        let [m1, m2] = self.m;
        let [l1, _] = self.l;
        let [c1, c2] = self.lc;
        let [i1, i2] = self.i;
        let c = q[1].cos();
        let m11 = m1 * c1 * c1 + i1 + i2 + m2 * (l1 * l1 + c2 * c2 + 2.0 * l1 * c2 * c);
        let m12 = m2 * (c2 * c2 + l1 * c2 * c) + i2;
        let m22 = m2 * c2 * c2 + i2;
        [[m11, m12], [m12, m22]]
    }
    /// `Ṁ(q, q̇)`.
    pub fn mass_dot(&self, q: [f64; 2], v: [f64; 2]) -> [[f64; 2]; 2] {
        let h = self.m[1] * self.l[0] * self.lc[1] * q[1].sin();
        let a = -2.0 * h * v[1];
        let b = -h * v[1];
        [[a, b], [b, 0.0]]
    }
    pub fn coriolis(&self, q: [f64; 2], v: [f64; 2]) -> [[f64; 2]; 2] {
        let h = self.m[1] * self.l[0] * self.lc[1] * q[1].sin();
        [[-h * v[1], -h * (v[0] + v[1])], [h * v[0], 0.0]]
    }
    pub fn gravity(&self, q: [f64; 2]) -> [f64; 2] {
        let [m1, m2] = self.m;
        let [l1, _] = self.l;
        let [c1, c2] = self.lc;
        [
            (m1 * c1 + m2 * l1) * self.g * q[0].cos() + m2 * c2 * self.g * (q[0] + q[1]).cos(),
            m2 * c2 * self.g * (q[0] + q[1]).cos(),
        ]
    }
    pub fn jacobian(&self, q: [f64; 2]) -> [[f64; 2]; 2] {
        let [l1, l2] = self.l;
        let (s1, s12) = (q[0].sin(), (q[0] + q[1]).sin());
        let (c1, c12) = (q[0].cos(), (q[0] + q[1]).cos());
        [
            [-l1 * s1 - l2 * s12, -l2 * s12],
            [l1 * c1 + l2 * c12, l2 * c12],
        ]
    }
    /// `q̈ = M⁻¹(τ − C q̇ − G − Jᵀ f)`.
    pub fn accel(&self, q: [f64; 2], v: [f64; 2], tau: [f64; 2], f: [f64; 2]) -> [f64; 2] {
        let m = self.mass(q);
        let c = self.coriolis(q, v);
        let g = self.gravity(q);
        let j = self.jacobian(q);
        let mut r = [0.0; 2];
        for a in 0..2 {
            r[a] = tau[a]
                - (c[a][0] * v[0] + c[a][1] * v[1])
                - g[a]
                - (j[0][a] * f[0] + j[1][a] * f[1]);
        }
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        [
            (m[1][1] * r[0] - m[0][1] * r[1]) / det,
            (-m[1][0] * r[0] + m[0][0] * r[1]) / det,
        ]
    }
}

pub fn mat_vec(m: [[f64; 2]; 2], v: [f64; 2]) -> [f64; 2] {
    [
        m[0][0] * v[0] + m[0][1] * v[1],
        m[1][0] * v[0] + m[1][1] * v[1],
    ]
}

/// A smooth reference `x_d(t) = c + A sin(ω t + φ)` per joint, with derivatives.
#[derive(Debug, Clone)]
pub struct SineRef {
    pub c: Vec<f64>,
    pub a: Vec<f64>,
    pub w: Vec<f64>,
    pub ph: Vec<f64>,
}

impl SineRef {
    pub fn at(&self, t: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let n = self.c.len();
        let mut x = vec![0.0; n];
        let mut xd = vec![0.0; n];
        let mut xdd = vec![0.0; n];
        for i in 0..n {
            let arg = self.w[i] * t + self.ph[i];
            x[i] = self.c[i] + self.a[i] * arg.sin();
            xd[i] = self.a[i] * self.w[i] * arg.cos();
            xdd[i] = -self.a[i] * self.w[i] * self.w[i] * arg.sin();
        }
        (x, xd, xdd)
    }
}

/// proptest configuration of this crate's tests: `cases` cases, a fixed seed
/// (deterministic CI), no failure-persistence files.
pub fn proptest_config(cases: u32) -> proptest::test_runner::Config {
    proptest::test_runner::Config {
        cases,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x1b1f_2019),
        failure_persistence: None,
        ..proptest::test_runner::Config::default()
    }
}
