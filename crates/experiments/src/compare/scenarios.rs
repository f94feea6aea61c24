//! Scenarios that vary (issue 24): a seeded sampler of scenario variants
//! from a stated distribution ([`Distribution`]), split into training and
//! held-out sets ([`ScenarioSets`]) so that the tuner can only ever be given
//! the training set ([`TrainingScenarios`], type-level as the seed sets of
//! the earlier study).
//!
//! A [`Variant`] is two scenario configurations:
//!
//! * the **controller's** (`control`): the robot's base scenario with the
//!   sampled reference, initial state and disturbance level, on the nominal
//!   URDF with the nominal payload. A model-based law (`controller.model =
//!   "plant"`) knows exactly this model and nothing else;
//! * the **plant's** (`plant`): the same, on a URDF whose link masses and
//!   rotational inertias are scaled ([`scaled_urdf`]), with the sampled
//!   payload and friction. The simulation runs the controller's scenario on
//!   the plant's rigid body ([`crate::compare::simulate`]).
//!
//! The distribution ([`Distribution::for_robot`]; every draw independent,
//! uniform on the stated interval, one ChaCha8 stream per
//! `(robot, set, index)`):
//!
//! | quantity | draw |
//! |---|---|
//! | each reference harmonic's amplitude | base × U[0.5, 1.0] |
//! | each reference harmonic's frequency | base × U[0.6, 1.6] |
//! | `x1(0)` | `x_d(0)` + U[−δ, δ] per joint (δ = 0.05 rad) |
//! | `x2(0)` | `ẋ_d(0)` + U[−0.1, 0.1] rad/s per joint |
//! | each link's mass | nominal × U[0.7, 1.3] |
//! | each link's rotational inertia (all six entries) | nominal × U[0.7, 1.3] |
//! | viscous and Coulomb friction per joint | nominal × U[0.7, 1.3] |
//! | payload mass at the tool link | nominal × U[0.7, 1.3] |
//! | tool-force offsets and amplitudes, force noise σ | base × U[0.5, 1.5] |
//! | measurement noise σ on `x1`, `x2` | U[0, 2e-4] rad, U[0, 2e-2] rad/s |
//!
//! The 2-link arm's nominal payload is 10 % of its mass at the tool and its
//! nominal friction 0.1 N·m·s/rad viscous, 0.2 N·m Coulomb (its paper
//! scenario has neither); the Panda's are its scenario's (1 kg, its
//! friction). Each variant also carries its own noise seed.
//!
//! **The barrier check.** Every sampled reference must lie inside the
//! barrier: `|offset_i − c_i| + Σ|a_ij| < k_a,i` (the exact maximum of one
//! harmonic, an upper bound of several), and `|x1(0) − c| < k_a`. A draw that
//! fails is drawn again (from the same stream, so the set stays
//! deterministic), at most [`MAX_DRAWS`] times; then
//! [`ScenarioError::ReferenceOutsideBarrier`] names the robot, the set, the
//! index and the joint.

use std::path::{Path, PathBuf};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use sim::config::{FrictionConfig, PayloadConfig, PerJoint, ScenarioConfig};

use crate::compare::design::Robot;

/// Draws per variant before the barrier check gives up.
pub const MAX_DRAWS: usize = 200;

/// Why a scenario set could not be sampled or written.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The robot's base scenario could not be loaded.
    #[error("{robot}: the base scenario {path} could not be loaded: {source}")]
    Base {
        /// Robot name.
        robot: &'static str,
        /// The file.
        path: PathBuf,
        /// What went wrong.
        source: Box<sim::ScenarioError>,
    },
    /// No draw in [`MAX_DRAWS`] put the reference inside the barrier.
    #[error(
        "{robot}, {set} scenario {index}: no draw in {MAX_DRAWS} kept the reference of joint {joint} inside its barrier (last bound {bound} rad ≥ k_a = {ka} rad)"
    )]
    ReferenceOutsideBarrier {
        /// Robot name.
        robot: &'static str,
        /// `training` or `held-out`.
        set: &'static str,
        /// Variant index.
        index: usize,
        /// Joint name.
        joint: String,
        /// `|offset − c| + Σ|a|` of the last draw (rad).
        bound: f64,
        /// The barrier (rad).
        ka: f64,
    },
    /// The URDF could not be read or has an inertial that cannot be scaled.
    #[error("{path}: {message}")]
    Urdf {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A scaled URDF could not be written.
    #[error("writing {path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

/// A uniform interval `[lo, hi]` of a factor or a value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Uniform {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

impl Uniform {
    const fn new(lo: f64, hi: f64) -> Self {
        Self { lo, hi }
    }

    fn draw(&self, rng: &mut ChaCha8Rng) -> f64 {
        self.lo + (self.hi - self.lo) * rng.random::<f64>()
    }
}

/// The stated distribution of the scenario variants (module docs' table).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Distribution {
    /// Factor on each reference amplitude.
    pub amplitude: Uniform,
    /// Factor on each reference frequency.
    pub frequency: Uniform,
    /// Offset of `x1(0)` from `x_d(0)` per joint (rad).
    pub initial_position: Uniform,
    /// Offset of `x2(0)` from `ẋ_d(0)` per joint (rad/s).
    pub initial_velocity: Uniform,
    /// Factor on each link's mass.
    pub link_mass: Uniform,
    /// Factor on each link's rotational inertia.
    pub link_inertia: Uniform,
    /// Factor on the friction coefficients.
    pub friction: Uniform,
    /// Factor on the payload mass.
    pub payload: Uniform,
    /// Factor on the tool force (offsets, amplitudes, noise σ).
    pub disturbance: Uniform,
    /// Measurement noise σ on `x1` (rad).
    pub noise_x1: Uniform,
    /// Measurement noise σ on `x2` (rad/s).
    pub noise_x2: Uniform,
    /// Nominal payload mass at the tool link (kg).
    pub nominal_payload: f64,
    /// Nominal viscous friction per joint (N·m·s/rad), when the base
    /// scenario has none.
    pub nominal_viscous: f64,
    /// Nominal Coulomb friction per joint (N·m), when the base has none.
    pub nominal_coulomb: f64,
}

impl Distribution {
    /// The study's distribution for `robot` (module docs); `arm_mass` is
    /// the robot's total mass (kg), for the 2-link arm's nominal payload.
    pub fn for_robot(robot: Robot, arm_mass: f64) -> Self {
        Self {
            amplitude: Uniform::new(0.5, 1.0),
            frequency: Uniform::new(0.6, 1.6),
            initial_position: Uniform::new(-0.05, 0.05),
            initial_velocity: Uniform::new(-0.1, 0.1),
            link_mass: Uniform::new(0.7, 1.3),
            link_inertia: Uniform::new(0.7, 1.3),
            friction: Uniform::new(0.7, 1.3),
            payload: Uniform::new(0.7, 1.3),
            disturbance: Uniform::new(0.5, 1.5),
            noise_x1: Uniform::new(0.0, 2e-4),
            noise_x2: Uniform::new(0.0, 2e-2),
            nominal_payload: match robot {
                Robot::TwoLink => 0.1 * arm_mass,
                Robot::Panda => 1.0,
            },
            nominal_viscous: 0.1,
            nominal_coulomb: 0.2,
        }
    }
}

/// What one variant drew (for the report and `metrics.json`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Draw {
    /// Factors on the reference amplitudes, per joint then harmonic.
    pub amplitude: Vec<f64>,
    /// Factors on the reference frequencies, same order.
    pub frequency: Vec<f64>,
    /// Factors on the link masses, in URDF `<inertial>` order.
    pub link_mass: Vec<f64>,
    /// Factors on the link inertias, same order.
    pub link_inertia: Vec<f64>,
    /// Factor on friction.
    pub friction: f64,
    /// Payload mass (kg).
    pub payload_kg: f64,
    /// Factor on the tool force.
    pub disturbance: f64,
    /// Measurement noise σ on `x1` (rad), `x2` (rad/s).
    pub measurement_noise: [f64; 2],
    /// Draws rejected by the barrier check before this one.
    pub rejected: usize,
}

/// One sampled scenario: the controller's and the plant's configuration
/// (module docs), their directory, and the noise seed.
#[derive(Debug, Clone)]
pub struct Variant {
    /// Robot.
    pub robot: Robot,
    /// Index in its set.
    pub index: usize,
    /// The controller's scenario (nominal model).
    pub control: ScenarioConfig,
    /// The plant's scenario (scaled URDF, sampled payload and friction).
    pub plant: ScenarioConfig,
    /// The directory the configurations' relative paths resolve against.
    pub dir: PathBuf,
    /// The noise seed (tool-force and measurement noise).
    pub seed: u64,
    /// What was drawn.
    pub draw: Draw,
}

/// The training scenarios: only [`ScenarioSets::training`] makes one, so a
/// function taking `&TrainingScenarios` (the tuner) never sees a held-out
/// scenario.
#[derive(Debug, Clone)]
pub struct TrainingScenarios(Vec<Variant>);

impl TrainingScenarios {
    /// The variants.
    pub fn variants(&self) -> &[Variant] {
        &self.0
    }

    /// The first `k` of them (still training scenarios only).
    pub fn first(&self, k: usize) -> TrainingScenarios {
        TrainingScenarios(self.0[..k.min(self.0.len())].to_vec())
    }
}

/// The training and held-out scenarios of one robot, drawn from disjoint
/// streams (`set` is part of every stream's seed), so no variant is in both.
#[derive(Debug, Clone)]
pub struct ScenarioSets {
    training: Vec<Variant>,
    held_out: Vec<Variant>,
    /// The distribution they were drawn from.
    pub distribution: Distribution,
}

impl ScenarioSets {
    /// The scenarios the tuner may use.
    pub fn training(&self) -> TrainingScenarios {
        TrainingScenarios(self.training.clone())
    }

    /// The scenarios the results are reported on.
    pub fn held_out(&self) -> &[Variant] {
        &self.held_out
    }
}

/// Scales every `<inertial>`'s `<mass value>` by `mass[k]` and its
/// `<inertia>` entries by `inertia[k]` (`k` the inertial's index in file
/// order); returns the text and the number of inertials. Factors missing at
/// the end are 1.
///
/// # Errors
/// A message naming the inertial whose mass or inertia cannot be parsed.
pub fn scale_inertials(
    urdf: &str,
    mass: &[f64],
    inertia: &[f64],
) -> Result<(String, usize), String> {
    let mut out = String::with_capacity(urdf.len());
    let mut rest = urdf;
    let mut k = 0usize;
    while let Some(start) = rest.find("<inertial") {
        let end = rest[start..]
            .find("</inertial>")
            .ok_or_else(|| format!("inertial {k} has no </inertial>"))?
            + start;
        out.push_str(&rest[..start]);
        let block = &rest[start..end];
        let fm = mass.get(k).copied().unwrap_or(1.0);
        let fi = inertia.get(k).copied().unwrap_or(1.0);
        let block = scale_attrs(block, "<mass", &["value"], fm)
            .map_err(|e| format!("inertial {k}: mass: {e}"))?;
        let block = scale_attrs(
            &block,
            "<inertia",
            &["ixx", "ixy", "ixz", "iyy", "iyz", "izz"],
            fi,
        )
        .map_err(|e| format!("inertial {k}: inertia: {e}"))?;
        out.push_str(&block);
        rest = &rest[end..];
        k += 1;
    }
    out.push_str(rest);
    Ok((out, k))
}

/// In the first element `tag` of `block`, multiplies the attributes `names`
/// by `f`.
fn scale_attrs(block: &str, tag: &str, names: &[&str], f: f64) -> Result<String, String> {
    let Some(s) = block.find(&format!("{tag} ")) else {
        return Ok(block.to_owned());
    };
    let e = block[s..].find('>').ok_or("unterminated element")? + s;
    let mut el = block[s..e].to_owned();
    for name in names {
        let key = format!(" {name}=\"");
        let Some(a) = el.find(&key) else { continue };
        let v0 = a + key.len();
        let v1 = el[v0..].find('"').ok_or("unterminated attribute")? + v0;
        let v: f64 = el[v0..v1]
            .trim()
            .parse()
            .map_err(|_| format!("{name} = {:?} is not a number", &el[v0..v1]))?;
        el.replace_range(v0..v1, &format!("{:e}", v * f));
    }
    Ok(format!("{}{}{}", &block[..s], el, &block[e..]))
}

/// Writes the plant's URDF (masses and inertias scaled) into `dir` and
/// returns its path.
///
/// # Errors
/// If the URDF cannot be read, scaled, or written.
pub fn scaled_urdf(
    src: &Path,
    dir: &Path,
    name: &str,
    mass: &[f64],
    inertia: &[f64],
) -> Result<PathBuf, ScenarioError> {
    let text = std::fs::read_to_string(src).map_err(|e| ScenarioError::Urdf {
        path: src.to_path_buf(),
        message: e.to_string(),
    })?;
    let (scaled, _) =
        scale_inertials(&text, mass, inertia).map_err(|message| ScenarioError::Urdf {
            path: src.to_path_buf(),
            message,
        })?;
    std::fs::create_dir_all(dir).map_err(|source| ScenarioError::Write {
        path: dir.to_path_buf(),
        source,
    })?;
    let path = dir.join(format!("{name}.urdf"));
    std::fs::write(&path, scaled).map_err(|source| ScenarioError::Write {
        path: path.clone(),
        source,
    })?;
    Ok(path)
}

/// The number of `<inertial>` elements of a URDF text.
fn inertial_count(urdf: &str) -> usize {
    urdf.matches("<inertial").count()
}

fn scale_per_joint(p: &mut Option<PerJoint>, f: f64) {
    match p {
        Some(PerJoint::All(v)) => *v *= f,
        Some(PerJoint::Each(v)) => v.iter_mut().for_each(|x| *x *= f),
        None => {}
    }
}

/// The seed of the stream of `(robot, set, index)`.
fn stream(base: u64, robot: Robot, set: u64, index: usize) -> u64 {
    let r = match robot {
        Robot::TwoLink => 1,
        Robot::Panda => 2,
    };
    base ^ (r << 56) ^ (set << 48) ^ (index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
}

/// One variant of `base` (in `dir`; the robot's barrier `ka`, `centre`
/// and joint names from its validated scenario), drawn from `rng`.
#[allow(clippy::too_many_arguments)]
fn draw_variant(
    robot: Robot,
    base: &ScenarioConfig,
    dir: &Path,
    geometry: &Geometry,
    dist: &Distribution,
    set: &'static str,
    index: usize,
    rng: &mut ChaCha8Rng,
    urdf_dir: &Path,
) -> Result<Variant, ScenarioError> {
    let n = base.initial.x1.len();
    let mut rejected = 0usize;
    loop {
        let mut c = base.clone();
        let (mut amp, mut freq) = (Vec::new(), Vec::new());
        for j in &mut c.reference.joints {
            for h in &mut j.terms {
                let fa = dist.amplitude.draw(rng);
                let fw = dist.frequency.draw(rng);
                h.amplitude *= fa;
                h.omega *= fw;
                amp.push(fa);
                freq.push(fw);
            }
        }
        let mut outside = None;
        for (i, j) in c.reference.joints.iter().enumerate() {
            let bound = (j.offset - geometry.centre[i]).abs()
                + j.terms.iter().map(|h| h.amplitude.abs()).sum::<f64>();
            if bound >= geometry.ka[i] {
                outside = Some((i, bound));
            }
        }
        let mut x1 = vec![0.0; n];
        let mut x2 = vec![0.0; n];
        for (i, j) in c.reference.joints.iter().enumerate() {
            let (xd, dxd, _) = j.eval(0.0);
            x1[i] = xd + dist.initial_position.draw(rng);
            x2[i] = dxd + dist.initial_velocity.draw(rng);
            if outside.is_none() && (x1[i] - geometry.centre[i]).abs() >= geometry.ka[i] {
                outside = Some((i, (x1[i] - geometry.centre[i]).abs()));
            }
        }
        let lm: Vec<f64> = (0..geometry.inertials)
            .map(|_| dist.link_mass.draw(rng))
            .collect();
        let li: Vec<f64> = (0..geometry.inertials)
            .map(|_| dist.link_inertia.draw(rng))
            .collect();
        let ff = dist.friction.draw(rng);
        let payload_kg = dist.nominal_payload * dist.payload.draw(rng);
        let fd = dist.disturbance.draw(rng);
        let noise = [dist.noise_x1.draw(rng), dist.noise_x2.draw(rng)];
        let seed = rng.random::<u64>() >> 1;
        if let Some((i, bound)) = outside {
            rejected += 1;
            if rejected >= MAX_DRAWS {
                return Err(ScenarioError::ReferenceOutsideBarrier {
                    robot: robot.name(),
                    set,
                    index,
                    joint: geometry.joints[i].clone(),
                    bound,
                    ka: geometry.ka[i],
                });
            }
            continue;
        }
        c.initial.x1 = x1;
        c.initial.x2 = Some(x2);
        for f in &mut c.disturbance.force {
            f.offset *= fd;
            for h in &mut f.terms {
                h.amplitude *= fd;
            }
        }
        c.disturbance.noise_sigma *= fd;
        c.disturbance.measurement_noise_x1 = noise[0];
        c.disturbance.measurement_noise_x2 = noise[1];
        c.seed = seed;
        // the controller's model: the nominal payload at the tool
        let tool = robot.tool_link();
        c.robot.payloads.retain(|p| p.link != tool);
        let com = base
            .robot
            .payloads
            .iter()
            .find(|p| p.link == tool)
            .map_or([0.0; 3], |p| p.com);
        c.robot.payloads.push(PayloadConfig {
            link: tool.into(),
            mass: dist.nominal_payload,
            com,
        });
        let mut p = c.clone();
        p.robot.payloads.retain(|q| q.link != tool);
        p.robot.payloads.push(PayloadConfig {
            link: tool.into(),
            mass: payload_kg,
            com,
        });
        let name = format!("{}-{set}-{index}", robot.name());
        let urdf = scaled_urdf(&dir.join(&base.robot.urdf), urdf_dir, &name, &lm, &li)?;
        p.robot.urdf = urdf.display().to_string();
        let friction = p.disturbance.friction.get_or_insert(FrictionConfig {
            viscous: Some(PerJoint::All(dist.nominal_viscous)),
            coulomb: Some(PerJoint::All(dist.nominal_coulomb)),
            smoothing_velocity: 0.1,
        });
        scale_per_joint(&mut friction.viscous, ff);
        scale_per_joint(&mut friction.coulomb, ff);
        return Ok(Variant {
            robot,
            index,
            control: c,
            plant: p,
            dir: dir.to_path_buf(),
            seed,
            draw: Draw {
                amplitude: amp,
                frequency: freq,
                link_mass: lm,
                link_inertia: li,
                friction: ff,
                payload_kg,
                disturbance: fd,
                measurement_noise: noise,
                rejected,
            },
        });
    }
}

/// The barrier and joints of a robot's base scenario.
#[derive(Debug, Clone)]
pub(crate) struct Geometry {
    pub(crate) ka: Vec<f64>,
    pub(crate) centre: Vec<f64>,
    pub(crate) joints: Vec<String>,
    pub(crate) inertials: usize,
    pub(crate) arm_mass: f64,
}

impl Geometry {
    pub(crate) fn of(s: &sim::Scenario) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(s.urdf_path()).map_err(|e| ScenarioError::Urdf {
            path: s.urdf_path().to_path_buf(),
            message: e.to_string(),
        })?;
        Ok(Self {
            ka: s.ka().to_vec(),
            centre: s.barrier_centre().to_vec(),
            joints: s.joint_names(),
            inertials: inertial_count(&text),
            arm_mass: s.model().total_mass(),
        })
    }
}

/// Samples `training` and `held_out` variants of `robot`'s base scenario
/// `base` (in `dir`) with stream seed `seed`, writing the plants' URDFs to
/// `urdf_dir`.
///
/// # Errors
/// [`ScenarioError`] as described in the module docs.
#[allow(clippy::too_many_arguments)]
pub fn sample(
    robot: Robot,
    base: &ScenarioConfig,
    dir: &Path,
    seed: u64,
    training: usize,
    held_out: usize,
    urdf_dir: &Path,
) -> Result<ScenarioSets, ScenarioError> {
    let s = sim::Scenario::from_config(base.clone(), dir, robot.name()).map_err(|e| {
        ScenarioError::Base {
            robot: robot.name(),
            path: dir.to_path_buf(),
            source: Box::new(e),
        }
    })?;
    let g = Geometry::of(&s)?;
    let dist = Distribution::for_robot(robot, g.arm_mass);
    let mut sets = [Vec::new(), Vec::new()];
    for (k, (name, count)) in [("training", training), ("held-out", held_out)]
        .into_iter()
        .enumerate()
    {
        for i in 0..count {
            let mut rng = ChaCha8Rng::seed_from_u64(stream(seed, robot, k as u64 + 1, i));
            sets[k].push(draw_variant(
                robot, base, dir, &g, &dist, name, i, &mut rng, urdf_dir,
            )?);
        }
    }
    let [training, held_out] = sets;
    Ok(ScenarioSets {
        training,
        held_out,
        distribution: dist,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inertials_scale_by_their_factors() {
        let urdf = r#"<robot><link name="a"><inertial><mass value="2.5"/>
<inertia ixx="1.0e-4" ixy="0" ixz="0" iyy="0.35" iyz="0" izz="0.35"/></inertial></link>
<link name="b"><inertial><mass value="1.2"/><inertia ixx="2" ixy="0" ixz="0" iyy="3" iyz="0" izz="4"/></inertial></link></robot>"#;
        let (s, k) = scale_inertials(urdf, &[2.0, 0.5], &[1.0, 0.1]).unwrap();
        assert_eq!(k, 2);
        let num = |key: &str, nth: usize| -> f64 {
            let i = s.match_indices(key).nth(nth).unwrap().0 + key.len();
            let j = s[i..].find('"').unwrap() + i;
            s[i..j].parse().unwrap()
        };
        assert_eq!(num("<mass value=\"", 0), 5.0);
        assert_eq!(num("<mass value=\"", 1), 0.6);
        assert!((num(" iyy=\"", 0) - 0.35).abs() < 1e-15);
        assert!((num(" izz=\"", 1) - 0.4).abs() < 1e-15);
        assert_eq!(num(" ixy=\"", 1), 0.0);
        assert!(scale_inertials("<inertial><mass value=\"x\"/></inertial>", &[2.0], &[]).is_err());
    }
}
