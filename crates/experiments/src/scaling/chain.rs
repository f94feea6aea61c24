//! The `n`-joint chain the scaling study controls: a prefix of a 7-DOF arm
//! (the other joints locked) or a generated chain ([`generated_chain`]),
//! with its centred barrier, reference and gains, and the iBLF controller
//! built for it.

use anyhow::Context as _;
use control::{BoxedController, ControllerSpec, LawSpec, NetworkSpec, Tau2Form};
use robot_model::{Data, LoadOptions, Model};
use sim::SinusoidReference;
use sim::reference::{Harmonic, SinusoidSum, Trig};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The workspace root (the crate's grandparent), for default model paths.
pub(crate) fn crate_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The URDF a chain is cut from, and its full model (for names and limits).
pub struct Arm {
    /// The URDF file.
    pub path: PathBuf,
    /// Its full model (every joint free).
    pub full: Model,
}

/// An n-joint chain with its reference and barrier, in controller coordinates.
pub struct Chain {
    /// The chain's model (the joints past `n` locked).
    pub model: Arc<Model>,
    /// Joint centre `c_i` (mid-range), rad: the controller sees `q − c`.
    pub centre: Vec<f64>,
    /// Barrier `k_a`, rad (90 % of the half-range).
    pub ka: Vec<f64>,
    /// The reference in joint coordinates, `x_d,i = c_i + o_i + a_i sin(ω_i t)`
    /// (rad): offset `o_i = ±k_a/4` off mid-range, amplitude
    /// `a_i = min(0.1 k_a, 0.2)`, `ω_i = 0.8 + 0.15 i` rad/s.
    pub reference: SinusoidReference,
    /// `k2_i = max(2, 50 s⁻¹ / (M⁻¹(q0))_ii)` (N·m·s/rad): a 50 rad/s velocity
    /// loop on the apparent inertia of every joint, so the spectral radius of
    /// `dt·M⁻¹K2` (≤ its trace) keeps the 1 kHz zero-order-hold loop stable.
    pub k2: Vec<f64>,
}

impl Chain {
    /// Nominal position of joint `i` with range `(lo, hi)`: a quarter of the
    /// barrier away from mid-range, alternating in sign along the chain, so
    /// that no two consecutive axes line up (the Panda's joints 1 and 3 are
    /// collinear at mid-range of joint 2).
    fn nominal(i: usize, (lo, hi): (f64, f64)) -> f64 {
        let sign = if i.is_multiple_of(2) { 1.0 } else { -1.0 };
        0.5 * (lo + hi) + sign * 0.25 * 0.45 * (hi - lo)
    }

    /// The first `n` joints of `arm` (the others locked at their nominal
    /// pose), or a generated `n`-link chain when `arm` is `None`.
    ///
    /// # Errors
    /// The URDF does not load, or the mass matrix at the nominal pose is
    /// singular.
    pub fn new(arm: Option<&Arm>, n: usize) -> anyhow::Result<Self> {
        let unlimited = (-std::f64::consts::PI, std::f64::consts::PI);
        let (model, ranges) = match arm {
            Some(Arm { path, full }) => {
                let mut opts = LoadOptions::default();
                let mut ranges = Vec::new();
                for (i, j) in full.joints().iter().enumerate() {
                    let r = j.limits.position.unwrap_or(unlimited);
                    if i < n {
                        ranges.push(r);
                    } else {
                        opts = opts.lock(&j.name, Self::nominal(i, r));
                    }
                }
                (Model::from_urdf_file(path, &opts)?, ranges)
            }
            None => (
                Model::from_urdf_str(&generated_chain(n), &LoadOptions::default())?,
                vec![(-2.5, 2.5); n],
            ),
        };
        anyhow::ensure!(
            model.nv() == n,
            "chain has {} joints, expected {n}",
            model.nv()
        );
        let centre: Vec<f64> = ranges.iter().map(|(lo, hi)| 0.5 * (lo + hi)).collect();
        let ka: Vec<f64> = ranges.iter().map(|(lo, hi)| 0.45 * (hi - lo)).collect();
        let offset: Vec<f64> = ranges
            .iter()
            .enumerate()
            .map(|(i, &r)| Self::nominal(i, r) - 0.5 * (r.0 + r.1))
            .collect();
        let reference = SinusoidReference::new(
            (0..n)
                .map(|i| SinusoidSum {
                    offset: centre[i] + offset[i],
                    terms: vec![Harmonic {
                        kind: Trig::Sin,
                        amplitude: (0.1 * ka[i]).min(0.2),
                        omega: 0.8 + 0.15 * i as f64,
                        phase: 0.0,
                    }],
                })
                .collect(),
        );
        let q0: Vec<f64> = centre.iter().zip(&offset).map(|(c, o)| c + o).collect();
        let mut data = Data::new(&model);
        let m = robot_model::crba(&model, &mut data, &q0).clone();
        let minv = m
            .try_inverse()
            .context("singular mass matrix at the nominal pose")?;
        let k2 = (0..n).map(|i| (50.0 / minv[(i, i)]).max(2.0)).collect();
        Ok(Self {
            model: Arc::new(model),
            centre,
            ka,
            reference,
            k2,
        })
    }

    /// Number of joints.
    pub fn n(&self) -> usize {
        self.ka.len()
    }

    /// Reference in controller coordinates at time `t`: `x_d − c`, `ẋ_d`, `ẍ_d`.
    pub fn reference(&self, t: f64, xd: &mut [f64], xdd: &mut [f64], xddd: &mut [f64]) {
        self.reference.eval_into(t, xd, xdd, xddd);
        for (x, c) in xd.iter_mut().zip(&self.centre) {
            *x -= c;
        }
    }

    /// The study's iBLF controller with `network` (zero weights) for this
    /// chain, through control's one builder; the weights' bytes are checked
    /// against `limit` first.
    ///
    /// # Errors
    /// The weights do not fit `limit`, or the controller does not build.
    pub fn controller(
        &self,
        network: control::Network,
        limit: nn::size::SizeLimit,
    ) -> anyhow::Result<BoxedController> {
        let n = self.n();
        let len = network
            .num_nodes()
            .checked_mul(n)
            .context("weight count overflows usize")?;
        limit.check(|| "weights".into(), nn::size::checked_bytes(len as u128))?;
        let law = LawSpec::Iblf {
            tau2: Tau2Form::Smooth,
        };
        let mut spec = ControllerSpec::new(law, vec![10.0; n], self.k2.clone(), self.ka.clone());
        spec.network = Some(NetworkSpec {
            network,
            q: vec![10.0; n],
            theta: vec![0.1; n],
            initial_weight: 0.0,
        });
        Ok(spec.build()?)
    }
}

/// URDF of a spatial chain of `n` revolute joints: 0.3 m, 1 kg links along
/// the local x axis (COM at mid-link, uniform-rod inertia), axes alternating
/// z, y (both perpendicular to the links, so every joint moves at least
/// `m l²/3` of inertia), limits ±2.5 rad.
pub fn generated_chain(n: usize) -> String {
    let mut x =
        String::from("<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n  <link name=\"base\"/>\n");
    let (m, l) = (1.0_f64, 0.3_f64);
    let i_rod = m * l * l / 12.0;
    for i in 0..n {
        let parent = if i == 0 {
            "base".to_string()
        } else {
            format!("link{i}")
        };
        let axis = if i.is_multiple_of(2) {
            "0 0 1"
        } else {
            "0 1 0"
        };
        let x0 = if i == 0 { 0.0 } else { l };
        x += &format!(
            "  <joint name=\"joint{}\" type=\"revolute\">\n    <parent link=\"{parent}\"/><child link=\"link{}\"/>\n    \
             <origin xyz=\"{x0} 0 0\" rpy=\"0 0 0\"/><axis xyz=\"{axis}\"/>\n    \
             <limit lower=\"-2.5\" upper=\"2.5\" effort=\"100\" velocity=\"3\"/>\n  </joint>\n",
            i + 1,
            i + 1
        );
        x += &format!(
            "  <link name=\"link{}\">\n    <inertial><origin xyz=\"{} 0 0\"/><mass value=\"{m}\"/>\n      \
             <inertia ixx=\"1e-4\" iyy=\"{i_rod}\" izz=\"{i_rod}\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n  </link>\n",
            i + 1,
            l / 2.0
        );
    }
    x + "</robot>\n"
}
