//! Input limits of the sim crate, checked before any work starts: the
//! scenario file's size ([`read_scenario_text`]), the ranges of scenario
//! values ([`check_ranges`]), the memory a run will allocate
//! ([`run_memory_bytes`], overflow-checked), and the run count and seed range
//! of a sweep ([`sweep_runs`], [`seed_range`]). Every refusal is a typed
//! error that states the value and the limit. `docs/limits.md` lists them.

use std::path::Path;

use crate::config::{PerJoint, ScenarioConfig};
use crate::error::ScenarioError;
use crate::reference::SinusoidSum;

/// Largest scenario file read (bytes): 64 MiB. A longer file is refused from
/// its size (one that grows, after reading this much plus one byte); a
/// device such as `/dev/zero` or a FIFO is refused before it is opened.
pub const MAX_SCENARIO_BYTES: u64 = 64 << 20;

/// Largest memory (bytes) a run may preallocate for its trace, Fig. 6
/// samples and step-time record: 2 GiB.
pub const MAX_RUN_BYTES: u64 = 2 << 30;

/// Smallest plant step `integrator.dt` (s).
pub const MIN_DT: f64 = 1e-9;

/// Largest magnitude of a gain (`k1` 1/s, `k2` N·m·s/rad, `q`, friction
/// coefficients, `tau2_z_threshold`), of a network level or width, and of an
/// initial weight.
pub const MAX_GAIN: f64 = 1e6;

/// Largest magnitude of a PD gain of the model-based laws (`controller.kp`,
/// `controller.kd`): 1e8. A sanity bound, not a physical one: computed
/// torque's `K_p = ω²` reaches 1e6 at `ω` = 1000 rad/s, which a stiff arm
/// sampled fast still tolerates, so a tuner must be able to go past it and
/// meet the sampled-stability wall (ω up to 1e4 rad/s) rather than this bound.
pub const MAX_PD_GAIN: f64 = 1e8;

/// Largest magnitude of a force value (N): offsets, amplitudes, noise σ.
pub const MAX_FORCE: f64 = 1e6;

/// Largest magnitude of a gravity component (m/s²).
pub const MAX_GRAVITY: f64 = 1e3;

/// Largest payload mass (kg).
pub const MAX_PAYLOAD_MASS: f64 = 1e4;

/// Largest magnitude of a length (m: payload centre of mass) and of a joint
/// position (rad or m: `k_a`, barrier centre, `k_b`, margin, reference
/// offsets and amplitudes, `x1(0)`, lock positions).
pub const MAX_POSITION: f64 = 1e3;

/// Largest magnitude of an angular frequency (rad/s) or velocity
/// (`x2(0)`, rad/s; friction smoothing velocity).
pub const MAX_RATE: f64 = 1e4;

/// Largest magnitude of a phase (rad): beyond it `sin` loses all precision.
pub const MAX_PHASE: f64 = 1e6;

/// Largest number of harmonic terms in one signal.
pub const MAX_TERMS: usize = 1000;

/// Default largest number of runs of a sweep (`--max-runs` overrides it).
pub const DEFAULT_MAX_SWEEP_RUNS: u64 = 100_000;

/// Most worker threads a sweep may ask for: 1024. A thread costs a stack
/// (2 MiB reserved, by rayon's default) and the runs are CPU-bound, so more
/// threads than cores only add memory; a larger `jobs` is refused before
/// the sweep opens its folder, not after the operating system runs out of
/// threads.
pub const MAX_SWEEP_JOBS: usize = 1024;

/// Checks a sweep's `jobs` (worker threads): at least 1, at most
/// [`MAX_SWEEP_JOBS`].
///
/// # Errors
/// A message naming `jobs`, its value and the bound.
pub fn check_jobs(jobs: usize) -> Result<(), String> {
    if jobs == 0 {
        Err("jobs = 0: a sweep needs at least 1 worker thread".to_owned())
    } else if jobs > MAX_SWEEP_JOBS {
        Err(format!(
            "jobs = {jobs} is more than the limit of {MAX_SWEEP_JOBS} worker threads (a sweep is CPU-bound: one per core is the default)"
        ))
    } else {
        Ok(())
    }
}

/// Reads a scenario file as UTF-8 text, refusing more than `limit` bytes
/// ([`MAX_SCENARIO_BYTES`] for [`crate::Scenario::from_file`]) before it is
/// all in memory, with the workspace's one bounded reader
/// (`fileio::read::read_to_string_limited`: a FIFO, a device or a directory
/// is refused unopened, a file from its size, one that grows after
/// `limit + 1` bytes).
///
/// # Errors
/// [`ScenarioError::TooLarge`] (size — `limit + 1` for a growing file — and
/// limit), [`ScenarioError::Io`] (unreadable, not a regular file, or not
/// UTF-8).
pub fn read_scenario_text(path: &Path, limit: u64) -> Result<String, ScenarioError> {
    use fileio::read::{InputError, read_to_string_limited};
    let source_name = path.display().to_string();
    read_to_string_limited(path, limit).map_err(|e| match e {
        InputError::TooLarge { size, limit, .. } => ScenarioError::TooLarge {
            source_name,
            what: "scenario file".into(),
            bytes: size.unwrap_or(limit.saturating_add(1)),
            limit,
        },
        InputError::Io { error, .. } => ScenarioError::Io { source_name, error },
        other => ScenarioError::Io {
            source_name,
            error: std::io::Error::new(std::io::ErrorKind::InvalidData, other.to_string()),
        },
    })
}

/// Refuses an input of `bytes` over `limit`.
///
/// # Errors
/// [`ScenarioError::TooLarge`] stating both.
pub fn check_size(
    source_name: &str,
    what: &str,
    bytes: usize,
    limit: u64,
) -> Result<(), ScenarioError> {
    if bytes as u64 > limit {
        return Err(ScenarioError::TooLarge {
            source_name: source_name.to_owned(),
            what: what.to_owned(),
            bytes: bytes as u64,
            limit,
        });
    }
    Ok(())
}

/// Bytes a run of `n` joints and `periods` controller periods preallocates:
/// the trace (`periods/decimation + 2` rows of `9n + 2` f64), the
/// approximation samples (the paper's Fig. 6) when collected (`periods/stride + 2` rows of `4n + n + 1` f64),
/// and one `u64` step time per sample (`periods + 1`). Computed in checked
/// `u64` arithmetic.
///
/// # Errors
/// The item whose size overflowed `u64`, as text.
pub fn run_memory_bytes(
    n: usize,
    periods: usize,
    decimation: usize,
    approximation_stride: Option<usize>,
) -> Result<u64, &'static str> {
    let (n, p) = (n as u64, periods as u64);
    let rows = |per: usize| -> Option<u64> { (p / (per.max(1) as u64)).checked_add(2) };
    let trace = rows(decimation)
        .and_then(|r| r.checked_mul(n.checked_mul(9)?.checked_add(2)?))
        .and_then(|c| c.checked_mul(8))
        .ok_or("trace")?;
    let approximation = match approximation_stride {
        Some(st) => rows(st)
            .and_then(|r| r.checked_mul(n.checked_mul(5)?.checked_add(1)?))
            .and_then(|c| c.checked_mul(8))
            .ok_or("approximation samples")?,
        None => 0,
    };
    let steps = p
        .checked_add(1)
        .and_then(|s| s.checked_mul(8))
        .ok_or("step times")?;
    trace
        .checked_add(approximation)
        .and_then(|b| b.checked_add(steps))
        .ok_or("total")
}

/// A sweep guard that failed: too many runs, or a seed range past `u64::MAX`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum SweepLimitError {
    /// `combinations × seeds` exceeds the limit (or `u64`).
    #[error(
        "{combinations} value combination(s) × {seeds} seeds = {runs} runs exceeds the limit of {limit} runs (raise it with --max-runs)"
    )]
    TooManyRuns {
        /// Value combinations.
        combinations: u64,
        /// Seeds per combination.
        seeds: u64,
        /// The product, as text (it may not fit `u64`).
        runs: String,
        /// The limit.
        limit: u64,
    },
    /// `first + count − 1` passes `u64::MAX`.
    #[error(
        "seeds {first} … {first} + {count} − 1 pass the largest seed {max} (u64); lower --first-seed or --seeds"
    )]
    SeedOverflow {
        /// First seed.
        first: u64,
        /// Number of seeds.
        count: u64,
        /// `u64::MAX`.
        max: u64,
    },
    /// Zero seeds.
    #[error("--seeds must be at least 1")]
    NoSeeds,
}

/// The number of runs of a sweep, `combinations × seeds`, if it is at most
/// `max_runs`.
///
/// # Errors
/// [`SweepLimitError::TooManyRuns`] (with the product, computed in `u128`).
pub fn sweep_runs(combinations: u64, seeds: u64, max_runs: u64) -> Result<u64, SweepLimitError> {
    let runs = u128::from(combinations) * u128::from(seeds);
    if runs > u128::from(max_runs) {
        return Err(SweepLimitError::TooManyRuns {
            combinations,
            seeds,
            runs: runs.to_string(),
            limit: max_runs,
        });
    }
    Ok(runs as u64)
}

/// The seeds `first, first + 1, …, first + count − 1`, refusing a range
/// that would wrap past `u64::MAX`.
///
/// # Errors
/// [`SweepLimitError::NoSeeds`], [`SweepLimitError::SeedOverflow`].
pub fn seed_range(
    first: u64,
    count: u64,
) -> Result<std::ops::RangeInclusive<u64>, SweepLimitError> {
    if count == 0 {
        return Err(SweepLimitError::NoSeeds);
    }
    let last = first
        .checked_add(count - 1)
        .ok_or(SweepLimitError::SeedOverflow {
            first,
            count,
            max: u64::MAX,
        })?;
    Ok(first..=last)
}

/// `x` for a message: plain for 1e-3 ≤ |x| < 1e4 (and 0), else `1e6` style.
fn short(x: f64) -> String {
    if x == 0.0 || x.is_infinite() || (1e-3..1e4).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The result of one value check.
type Res = Result<(), ScenarioError>;

/// Value checks of one scenario: each refusal names the field and value.
struct Check<'a> {
    source: &'a str,
}

impl Check<'_> {
    fn err(&self, field: String, value: f64, lo: f64, hi: f64, unit: &str) -> ScenarioError {
        ScenarioError::Invalid {
            source_name: self.source.to_owned(),
            field,
            value: format!("{value:?}"),
            reason: format!(
                "must be finite and in [{}, {}] {unit}",
                short(lo),
                short(hi)
            )
            .trim_end()
            .to_owned(),
        }
    }

    /// Every value finite and in `[lo, hi]`; with `indexed` the field of
    /// the first bad one gets `[i]`.
    fn check(&self, field: &str, v: &[f64], lo: f64, hi: f64, unit: &str, idx: bool) -> Res {
        let Some(i) = v
            .iter()
            .position(|x| !(x.is_finite() && *x >= lo && *x <= hi))
        else {
            return Ok(());
        };
        let field = if idx {
            format!("{field}[{i}]")
        } else {
            field.to_owned()
        };
        Err(self.err(field, v[i], lo, hi, unit))
    }

    /// A scalar field.
    fn range(&self, field: &str, v: &[f64], lo: f64, hi: f64, unit: &str) -> Res {
        self.check(field, v, lo, hi, unit, false)
    }

    /// A list field.
    fn list(&self, field: &str, v: &[f64], lo: f64, hi: f64, unit: &str) -> Res {
        self.check(field, v, lo, hi, unit, true)
    }

    fn sym(&self, field: &str, v: &[f64], max: f64, unit: &str) -> Result<(), ScenarioError> {
        self.list(field, v, -max, max, unit)
    }

    fn per_joint(
        &self,
        field: &str,
        v: &Option<PerJoint>,
        lo: f64,
        hi: f64,
        unit: &str,
    ) -> Result<(), ScenarioError> {
        match v {
            None => Ok(()),
            Some(PerJoint::All(x)) => self.range(field, &[*x], lo, hi, unit),
            Some(PerJoint::Each(xs)) => self.list(field, xs, lo, hi, unit),
        }
    }

    fn signal(
        &self,
        field: &str,
        s: &SinusoidSum,
        amp: f64,
        unit: &str,
    ) -> Result<(), ScenarioError> {
        if s.terms.len() > MAX_TERMS {
            return Err(ScenarioError::Invalid {
                source_name: self.source.to_owned(),
                field: format!("{field}.terms"),
                value: format!("{} terms", s.terms.len()),
                reason: format!("at most {MAX_TERMS} harmonic terms"),
            });
        }
        self.range(&format!("{field}.offset"), &[s.offset], -amp, amp, unit)?;
        for (k, h) in s.terms.iter().enumerate() {
            let f = format!("{field}.terms[{k}]");
            self.range(&format!("{f}.amplitude"), &[h.amplitude], -amp, amp, unit)?;
            self.range(
                &format!("{f}.omega"),
                &[h.omega],
                -MAX_RATE,
                MAX_RATE,
                "rad/s",
            )?;
            self.range(
                &format!("{f}.phase"),
                &[h.phase],
                -MAX_PHASE,
                MAX_PHASE,
                "rad",
            )?;
        }
        Ok(())
    }
}

/// Checks the ranges of every number of a parsed scenario that can be
/// checked without the robot model (see the constants of this module), the
/// `name` (one path component, [`crate::output::check_component`]), and the
/// time axis: `MIN_DT ≤ dt`, `controller_period ≤ duration`, metrics window
/// `0 ≤ t0 ≤ t1`. Dimensions against the model, signs and the paper's
/// conditions ((57), (58), Assumption 1) are checked by
/// [`crate::Scenario`]'s validation and the control crate.
///
/// # Errors
/// [`ScenarioError::Invalid`] naming the field and value.
pub fn check_ranges(c: &ScenarioConfig, source: &str) -> Result<(), ScenarioError> {
    let k = Check { source };
    if let Some(name) = &c.name {
        crate::output::check_component(name).map_err(|reason| ScenarioError::Invalid {
            source_name: source.to_owned(),
            field: "name".into(),
            value: format!("{name:?}"),
            reason: format!(
                "must be one safe path component (it names output folders): it {reason}"
            ),
        })?;
    }
    let dt = c.integrator.dt;
    k.range("integrator.dt", &[dt], MIN_DT, c.duration, "s (≤ duration)")?;
    if let Some(p) = c.integrator.controller_period {
        k.range(
            "integrator.controller_period",
            &[p],
            dt,
            c.duration,
            "s (dt ≤ controller_period ≤ duration)",
        )?;
    }
    let [w0, _] = c.output.metrics_window;
    k.range("output.metrics_window[0]", &[w0], 0.0, f64::INFINITY, "s")?;

    let r = &c.robot;
    if let Some(g) = r.gravity {
        k.sym("robot.gravity", &g, MAX_GRAVITY, "m/s²")?;
    }
    for (i, l) in r.locks.iter().enumerate() {
        k.range(
            &format!("robot.locks[{i}].position"),
            &[l.position],
            -MAX_POSITION,
            MAX_POSITION,
            "rad or m",
        )?;
    }
    for (i, p) in r.payloads.iter().enumerate() {
        k.range(
            &format!("robot.payloads[{i}].mass"),
            &[p.mass],
            0.0,
            MAX_PAYLOAD_MASS,
            "kg",
        )?;
        k.sym(
            &format!("robot.payloads[{i}].com"),
            &p.com,
            MAX_POSITION,
            "m",
        )?;
    }
    for (i, j) in c.reference.joints.iter().enumerate() {
        k.signal(&format!("reference.joints[{i}]"), j, MAX_POSITION, "rad")?;
    }
    k.sym("initial.x1", &c.initial.x1, MAX_POSITION, "rad")?;
    if let Some(x2) = &c.initial.x2 {
        k.sym("initial.x2", x2, MAX_RATE, "rad/s")?;
    }
    let ct = &c.controller;
    k.sym("controller.k1", &ct.k1, MAX_GAIN, "1/s")?;
    k.sym("controller.k2", &ct.k2, MAX_GAIN, "N·m·s/rad")?;
    for (f, v) in [("controller.kp", &ct.kp), ("controller.kd", &ct.kd)] {
        if let Some(v) = v {
            k.list(f, v, 0.0, MAX_PD_GAIN, "")?;
        }
    }
    k.range(
        "disturbance.measurement_noise_x1",
        &[c.disturbance.measurement_noise_x1],
        0.0,
        MAX_POSITION,
        "rad",
    )?;
    k.range(
        "disturbance.measurement_noise_x2",
        &[c.disturbance.measurement_noise_x2],
        0.0,
        MAX_RATE,
        "rad/s",
    )?;
    for (f, v) in [
        ("controller.k_a", &ct.k_a),
        ("controller.barrier_centre", &ct.barrier_centre),
        ("controller.k_b", &ct.k_b),
    ] {
        if let Some(v) = v {
            k.sym(f, v, MAX_POSITION, "rad")?;
        }
    }
    if let Some(l) = &ct.k_a_from_urdf_limits {
        k.range(
            "controller.k_a_from_urdf_limits.margin",
            &[l.margin],
            0.0,
            MAX_POSITION,
            "rad",
        )?;
    }
    if let Some(t) = ct.tau2_z_threshold {
        k.range("controller.tau2_z_threshold", &[t], 0.0, MAX_GAIN, "rad/s")?;
    }
    let nw = &c.network;
    if let Some(l) = &nw.levels {
        k.sym("network.levels", l, MAX_GAIN, "")?;
    }
    if let Some(w) = nw.width {
        k.range("network.width", &[w], f64::MIN_POSITIVE, MAX_GAIN, "")?;
    }
    k.per_joint("network.q", &nw.q, f64::MIN_POSITIVE, MAX_GAIN, "")?;
    k.range(
        "network.initial_weight",
        &[nw.initial_weight],
        -MAX_GAIN,
        MAX_GAIN,
        "",
    )?;
    let d = &c.disturbance;
    k.range(
        "disturbance.noise_sigma",
        &[d.noise_sigma],
        0.0,
        MAX_FORCE,
        "N",
    )?;
    for (i, f) in d.force.iter().enumerate() {
        let s = SinusoidSum {
            offset: f.offset,
            terms: f.terms.clone(),
        };
        k.signal(&format!("disturbance.force[{i}]"), &s, MAX_FORCE, "N")?;
    }
    if let Some(fr) = &d.friction {
        k.per_joint(
            "disturbance.friction.viscous",
            &fr.viscous,
            0.0,
            MAX_GAIN,
            "N·m·s/rad",
        )?;
        k.per_joint(
            "disturbance.friction.coulomb",
            &fr.coulomb,
            0.0,
            MAX_GAIN,
            "N·m",
        )?;
        k.range(
            "disturbance.friction.smoothing_velocity",
            &[fr.smoothing_velocity],
            f64::MIN_POSITIVE,
            MAX_RATE,
            "rad/s",
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memory_is_computed_and_overflow_is_caught() {
        // 2 joints, 30 000 periods, decimation 10, stride 10 (the paper run):
        // trace 3002 × 20, Fig. 6 3002 × 11, step times 30 001, × 8 bytes.
        let b = run_memory_bytes(2, 30_000, 10, Some(10)).unwrap();
        assert_eq!(b, (3002 * 20 + 3002 * 11 + 30_001) * 8);
        assert_eq!(
            run_memory_bytes(2, 30_000, 10, None).unwrap(),
            (3002 * 20 + 30_001) * 8
        );
        assert!(run_memory_bytes(usize::MAX, usize::MAX, 1, Some(1)).is_err());
        // 5e5 s at 1 ms (the case) is far over the limit.
        assert!(run_memory_bytes(2, 500_000_000, 10, Some(10)).unwrap() > MAX_RUN_BYTES);
    }

    #[test]
    fn sweep_guards() {
        assert_eq!(sweep_runs(10, 100, 1000), Ok(1000));
        let e = sweep_runs(1_000_000, 1000, DEFAULT_MAX_SWEEP_RUNS).unwrap_err();
        assert!(e.to_string().contains("1000000000 runs"), "{e}");
        assert!(sweep_runs(u64::MAX, u64::MAX, u64::MAX).is_err());
        assert_eq!(seed_range(5, 3), Ok(5..=7));
        assert_eq!(seed_range(u64::MAX, 1), Ok(u64::MAX..=u64::MAX));
        assert!(matches!(
            seed_range(u64::MAX - 1, 3),
            Err(SweepLimitError::SeedOverflow { .. })
        ));
        assert_eq!(seed_range(0, 0), Err(SweepLimitError::NoSeeds));
    }

    #[test]
    fn bounded_read_refuses_long_and_endless_input() {
        let dir = tempfile::Builder::new()
            .prefix("nb-limits-")
            .tempdir()
            .unwrap();
        let p = dir.path().join("big.toml");
        std::fs::write(&p, vec![b'#'; 101]).unwrap();
        match read_scenario_text(&p, 100) {
            Err(ScenarioError::TooLarge { bytes, limit, .. }) => {
                assert_eq!((bytes, limit), (101, 100))
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(read_scenario_text(&p, 101).unwrap().len(), 101);
        #[cfg(unix)]
        match read_scenario_text(Path::new("/dev/zero"), 1 << 20) {
            Err(e @ ScenarioError::Io { .. }) => {
                assert!(e.to_string().contains("not a regular file"), "{e}")
            }
            other => panic!("{other:?}"),
        }
        std::fs::write(&p, [0xff, 0xfe]).unwrap();
        assert!(matches!(
            read_scenario_text(&p, 100),
            Err(ScenarioError::Io { .. })
        ));
        dir.close().unwrap();
    }
}
