//! `cargo xtask dynamics`: evaluate a URDF's rigid-body dynamics at given states.
//!
//! ```text
//! cargo xtask dynamics --urdf FILE [--lock JOINT[=POS]]... --states FILE.json
//! ```
//!
//! Input: a JSON array of states `{"q":[…],"qd":[…],"qdd":[…],"tau":[…]}` in the model's
//! joint order (the URDF tree's depth-first order, printed as `joints` in the output), in rad,
//! rad/s, rad/s² and N·m (m, m/s, m/s², N for prismatic joints). Every field is required, every
//! vector has one entry per moving joint, and unknown fields are rejected.
//!
//! Output on stdout, one JSON object:
//! `{"joints":[names],"states":[{"mass_matrix":[[…],…],"nonlinear_effects":[…],"gravity":[…],
//! "inverse_dynamics":[…],"forward_dynamics":[…]},…]}` with, per state,
//! `mass_matrix` = M(q) (row-major rows, kg·m²), `nonlinear_effects` = C(q, q̇)q̇ + g(q),
//! `gravity` = g(q), `inverse_dynamics` = RNEA(q, qd, qdd) and `forward_dynamics` =
//! FD(q, qd, tau) (the paper's eq (1), `M q̈ + C q̇ + G = τ`, without the disturbance).
//!
//! Errors (unreadable files, bad JSON, a wrong vector length — naming the state index and the
//! field —, URDF errors, non-finite results) go to stderr with a non-zero exit status, and
//! nothing is written to stdout: the whole output is computed before it is printed.

use std::fmt;
use std::path::{Path, PathBuf};

use anyhow::Context;
use robot_model::{Data, LoadOptions, Model};
use serde::{Deserialize, Serialize};

/// The robot options `dynamics` and `bench-dynamics` share: which URDF, which joints to
/// lock, whether moving links must carry a positive definite inertia.
#[derive(clap::Args, Debug)]
pub struct UrdfArgs {
    /// The URDF file to load.
    #[arg(long, value_name = "FILE")]
    pub urdf: PathBuf,
    /// Lock a joint at a position (rad, or m for prismatic joints; default 0): it becomes a
    /// fixed joint and its links keep their mass. Repeat for several joints. Mimic joints must
    /// be locked.
    #[arg(long = "lock", value_name = "JOINT[=POS]", value_parser = parse_lock)]
    pub locks: Vec<(String, f64)>,
    /// Require every link on a moving joint to have an `<inertial>` with a positive mass and
    /// a positive definite tensor (robot-model's `LoadOptions::strict_inertia`). By default
    /// massless frames, zero-mass roots and point masses are accepted, as Pinocchio does.
    #[arg(long)]
    pub strict_inertia: bool,
}

impl UrdfArgs {
    /// Loads the model these options describe.
    pub fn load(&self) -> anyhow::Result<Model> {
        load_model(&self.urdf, &load_options(&self.locks, self.strict_inertia))
    }
}

/// Arguments of `cargo xtask dynamics`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The robot.
    #[command(flatten)]
    pub robot: UrdfArgs,
    /// JSON file with the array of states to evaluate.
    #[arg(long, value_name = "FILE.json")]
    pub states: PathBuf,
}

/// Parses a `--lock` value: `JOINT` (locked at 0) or `JOINT=POS`.
pub(crate) fn parse_lock(s: &str) -> Result<(String, f64), String> {
    let (name, pos) = match s.split_once('=') {
        Some((name, pos)) => {
            let pos: f64 = pos
                .trim()
                .parse()
                .map_err(|_| format!("lock position `{pos}` of joint `{name}` is not a number"))?;
            (name.trim(), pos)
        }
        None => (s.trim(), 0.0),
    };
    if name.is_empty() {
        return Err(format!(
            "`{s}`: missing joint name (expected JOINT or JOINT=POS)"
        ));
    }
    if !pos.is_finite() {
        return Err(format!(
            "lock position of joint `{name}` must be finite, got {pos}"
        ));
    }
    Ok((name.to_owned(), pos))
}

/// Load options from the command line's locks and `--strict-inertia` flag (gravity: the
/// default `[0, 0, −9.81]` m/s² along the URDF root's z axis).
pub(crate) fn load_options(locks: &[(String, f64)], strict_inertia: bool) -> LoadOptions {
    let mut opts = LoadOptions::default().strict_inertia(strict_inertia);
    for (joint, pos) in locks {
        opts = opts.lock(joint, *pos);
    }
    opts
}

/// Loads a URDF file with the given options and prints its load warnings
/// ([`print_load_warnings`]). `ModelError` already names the file.
pub(crate) fn load_model(path: &Path, opts: &LoadOptions) -> anyhow::Result<Model> {
    let model = Model::from_urdf_file(path, opts)?;
    print_load_warnings(path, &model);
    Ok(model)
}

/// Prints the load warnings of `model`, loaded from the URDF `path`
/// (physically suspect inertias, a singular M(0), …: `Model::warnings`), to
/// stderr, one line each, prefixed with the file.
pub(crate) fn print_load_warnings(path: &Path, model: &Model) {
    for w in model.warnings() {
        eprintln!("warning: {}: {w}", path.display());
    }
}

/// One input state, in the model's joint order.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct State {
    /// Joint positions (rad or m).
    pub q: Vec<f64>,
    /// Joint velocities (rad/s or m/s).
    pub qd: Vec<f64>,
    /// Joint accelerations for inverse dynamics (rad/s² or m/s²).
    pub qdd: Vec<f64>,
    /// Joint torques for forward dynamics (N·m or N).
    pub tau: Vec<f64>,
}

/// Why the states file was rejected.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum StateError {
    /// Not JSON, or not an array.
    Json(String),
    /// A state is not an object with exactly the four fields.
    Shape { index: usize, message: String },
    /// A vector has the wrong length.
    Length {
        index: usize,
        field: &'static str,
        got: usize,
        expected: usize,
    },
    /// A value is NaN or infinite.
    NonFinite {
        index: usize,
        field: &'static str,
        entry: usize,
    },
}

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StateError::Json(m) => write!(f, "states file: {m}"),
            StateError::Shape { index, message } => write!(f, "state {index}: {message}"),
            StateError::Length {
                index,
                field,
                got,
                expected,
            } => write!(
                f,
                "state {index}: field `{field}` has {got} values, the model has {expected} joints"
            ),
            StateError::NonFinite {
                index,
                field,
                entry,
            } => {
                write!(
                    f,
                    "state {index}: field `{field}`[{entry}] is not a finite number"
                )
            }
        }
    }
}

impl std::error::Error for StateError {}

/// Parses and validates the states file's text for a model with `nv` joints.
pub(crate) fn parse_states(text: &str, nv: usize) -> Result<Vec<State>, StateError> {
    let value: serde_json::Value =
        serde_json::from_str(text).map_err(|e| StateError::Json(e.to_string()))?;
    let serde_json::Value::Array(items) = value else {
        return Err(StateError::Json(
            "expected a JSON array of states {\"q\":[…],\"qd\":[…],\"qdd\":[…],\"tau\":[…]}".into(),
        ));
    };
    let mut states = Vec::with_capacity(items.len());
    for (index, item) in items.into_iter().enumerate() {
        let state: State = serde_json::from_value(item).map_err(|e| StateError::Shape {
            index,
            message: e.to_string(),
        })?;
        for (field, values) in [
            ("q", &state.q),
            ("qd", &state.qd),
            ("qdd", &state.qdd),
            ("tau", &state.tau),
        ] {
            if values.len() != nv {
                return Err(StateError::Length {
                    index,
                    field,
                    got: values.len(),
                    expected: nv,
                });
            }
            if let Some(entry) = values.iter().position(|x| !x.is_finite()) {
                return Err(StateError::NonFinite {
                    index,
                    field,
                    entry,
                });
            }
        }
        states.push(state);
    }
    Ok(states)
}

/// The dynamics of one state (see the module docs for the meaning of each field).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct StateOut {
    /// M(q), row-major (kg·m²).
    pub mass_matrix: Vec<Vec<f64>>,
    /// C(q, q̇)q̇ + g(q) (N·m).
    pub nonlinear_effects: Vec<f64>,
    /// g(q) (N·m).
    pub gravity: Vec<f64>,
    /// RNEA(q, qd, qdd) (N·m).
    pub inverse_dynamics: Vec<f64>,
    /// FD(q, qd, tau) (rad/s²).
    pub forward_dynamics: Vec<f64>,
}

/// The command's whole stdout document.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct Output {
    /// Moving joints in model order.
    pub joints: Vec<String>,
    /// One entry per input state, in input order.
    pub states: Vec<StateOut>,
}

/// Evaluates every state. Errors if any result is not finite (e.g. a singular mass matrix).
pub(crate) fn evaluate(model: &Model, states: &[State]) -> anyhow::Result<Output> {
    let mut data = Data::new(model);
    let mut out = Vec::with_capacity(states.len());
    for (index, s) in states.iter().enumerate() {
        let m = robot_model::crba(model, &mut data, &s.q);
        let mass_matrix: Vec<Vec<f64>> =
            m.row_iter().map(|r| r.iter().copied().collect()).collect();
        let nonlinear_effects = robot_model::nonlinear_effects(model, &mut data, &s.q, &s.qd)
            .as_slice()
            .to_vec();
        let gravity = robot_model::generalized_gravity(model, &mut data, &s.q)
            .as_slice()
            .to_vec();
        let inverse_dynamics = robot_model::rnea(model, &mut data, &s.q, &s.qd, &s.qdd)
            .as_slice()
            .to_vec();
        // The checked ABA: a singular M at this state is refused naming the joint.
        let forward_dynamics =
            robot_model::try_forward_dynamics(model, &mut data, &s.q, &s.qd, &s.tau)
                .map_err(|e| anyhow::anyhow!("state {index}: {e}"))?
                .as_slice()
                .to_vec();
        let result = StateOut {
            mass_matrix,
            nonlinear_effects,
            gravity,
            inverse_dynamics,
            forward_dynamics,
        };
        for (what, ok) in [
            (
                "mass_matrix",
                result.mass_matrix.iter().flatten().all(|x| x.is_finite()),
            ),
            (
                "nonlinear_effects",
                result.nonlinear_effects.iter().all(|x| x.is_finite()),
            ),
            ("gravity", result.gravity.iter().all(|x| x.is_finite())),
            (
                "inverse_dynamics",
                result.inverse_dynamics.iter().all(|x| x.is_finite()),
            ),
            (
                "forward_dynamics",
                result.forward_dynamics.iter().all(|x| x.is_finite()),
            ),
        ] {
            anyhow::ensure!(
                ok,
                "state {index}: {what} is not finite (is the mass matrix singular?)"
            );
        }
        out.push(result);
    }
    Ok(Output {
        joints: model.joint_names().map(str::to_owned).collect(),
        states: out,
    })
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let model = args.robot.load()?;
    let text = robot_model::input::read_to_string_limited(
        &args.states,
        robot_model::input::DEFAULT_MAX_INPUT_BYTES,
    )
    .with_context(|| format!("reading states file {}", args.states.display()))?;
    let states =
        parse_states(&text, model.nv()).with_context(|| format!("in {}", args.states.display()))?;
    let output = evaluate(&model, &states)?;
    let json = serde_json::to_string(&output).context("serialising the output")?;
    println!("{json}");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_link() -> Model {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../models/xia2019-2link/xia2019-2link.urdf");
        load_model(&path, &load_options(&[], false)).expect("the paper's 2-link URDF loads")
    }

    #[test]
    fn lock_parsing() {
        assert_eq!(
            parse_lock("panda_finger_joint1=0.02"),
            Ok(("panda_finger_joint1".into(), 0.02))
        );
        assert_eq!(parse_lock("j"), Ok(("j".into(), 0.0)));
        assert_eq!(parse_lock("j=-1.5e-1"), Ok(("j".into(), -0.15)));
        assert!(parse_lock("j=abc").unwrap_err().contains("not a number"));
        assert!(parse_lock("=1").unwrap_err().contains("missing joint name"));
        assert!(parse_lock("j=inf").unwrap_err().contains("finite"));
        assert!(parse_lock("j=NaN").unwrap_err().contains("finite"));
    }

    #[test]
    fn valid_states_parse() {
        let s = parse_states(r#"[{"q":[0,1],"qd":[2,3],"qdd":[4,5],"tau":[6,7.5]}]"#, 2).unwrap();
        assert_eq!(
            s,
            vec![State {
                q: vec![0.0, 1.0],
                qd: vec![2.0, 3.0],
                qdd: vec![4.0, 5.0],
                tau: vec![6.0, 7.5]
            }]
        );
        assert_eq!(parse_states("[]", 3).unwrap(), vec![]);
    }

    #[test]
    fn wrong_length_names_state_and_field() {
        let text = r#"[{"q":[0,1],"qd":[2,3],"qdd":[4,5],"tau":[6,7]},
                       {"q":[0,1],"qd":[2,3,9],"qdd":[4,5],"tau":[6,7]}]"#;
        let e = parse_states(text, 2).unwrap_err();
        assert_eq!(
            e,
            StateError::Length {
                index: 1,
                field: "qd",
                got: 3,
                expected: 2
            }
        );
        assert_eq!(
            e.to_string(),
            "state 1: field `qd` has 3 values, the model has 2 joints"
        );
    }

    #[test]
    fn bad_shapes_are_rejected() {
        // Not JSON, not an array, a missing field, an unknown field, a non-number.
        assert!(matches!(parse_states("[{", 2), Err(StateError::Json(_))));
        assert!(matches!(
            parse_states(r#"{"q":[]}"#, 2),
            Err(StateError::Json(_))
        ));
        let missing = parse_states(r#"[{"q":[0,1],"qd":[2,3],"qdd":[4,5]}]"#, 2).unwrap_err();
        assert!(
            matches!(&missing, StateError::Shape { index: 0, message } if message.contains("tau")),
            "{missing}"
        );
        let unknown = parse_states(
            r#"[{"q":[0,1],"qd":[2,3],"qdd":[4,5],"tau":[6,7],"v":[1,2]}]"#,
            2,
        )
        .unwrap_err();
        assert!(
            matches!(&unknown, StateError::Shape { index: 0, message } if message.contains("unknown field"))
        );
        let text = r#"[{"q":[0,"x"],"qd":[2,3],"qdd":[4,5],"tau":[6,7]}]"#;
        assert!(matches!(
            parse_states(text, 2),
            Err(StateError::Shape { index: 0, .. })
        ));
        // JSON has no NaN or infinity literals, and serde_json refuses out-of-range numbers.
        assert!(parse_states(r#"[{"q":[NaN,1],"qd":[2,3],"qdd":[4,5],"tau":[6,7]}]"#, 2).is_err());
        assert!(
            parse_states(r#"[{"q":[1e999,1],"qd":[2,3],"qdd":[4,5],"tau":[6,7]}]"#, 2).is_err()
        );
    }

    /// The 2-link arm against the paper's closed forms (eq (62) for M, eq (61) with erratum 1 and
    /// the missing `m2 l_k2 g cos(q1+q2)` term for g), and the round trip FD(RNEA(q̈)) = q̈.
    #[test]
    fn two_link_matches_closed_forms() {
        let model = two_link();
        let (m1, m2, l1, i1, i2, g) = (2.5, 1.2, 0.75, 0.35156, 0.06075, 9.81);
        let (lk1, lk2) = (0.375, 0.225);
        let (q, qd, qdd) = ([0.3, -0.7], [0.5, -1.1], [0.2, 0.4]);
        let mut states = vec![State {
            q: q.to_vec(),
            qd: qd.to_vec(),
            qdd: qdd.to_vec(),
            tau: vec![0.0; 2],
        }];
        let tau = evaluate(&model, &states).unwrap().states[0]
            .inverse_dynamics
            .clone();
        states[0].tau = tau;
        let out = evaluate(&model, &states).unwrap();
        assert_eq!(out.joints, ["joint1", "joint2"]);
        let s = &out.states[0];
        let c2 = q[1].cos();
        let m11 = m1 * lk1 * lk1 + i1 + i2 + m2 * (l1 * l1 + lk2 * lk2 + 2.0 * l1 * lk2 * c2);
        let m12 = m2 * (lk2 * lk2 + l1 * lk2 * c2) + i2;
        let m22 = m2 * lk2 * lk2 + i2;
        let expect_m = [[m11, m12], [m12, m22]];
        for (r, row) in expect_m.iter().enumerate() {
            for (c, x) in row.iter().enumerate() {
                assert!((s.mass_matrix[r][c] - x).abs() < 1e-12, "M[{r}][{c}]");
            }
        }
        let g2 = m2 * lk2 * g * (q[0] + q[1]).cos();
        let g1 = (m1 * lk1 + m2 * l1) * g * q[0].cos() + g2;
        assert!((s.gravity[0] - g1).abs() < 1e-12 && (s.gravity[1] - g2).abs() < 1e-12);
        for (a, b) in s.forward_dynamics.iter().zip(qdd) {
            assert!((a - b).abs() < 1e-10);
        }
    }

    #[test]
    fn output_has_the_documented_shape() {
        let model = two_link();
        let states = vec![
            State {
                q: vec![0.0; 2],
                qd: vec![0.0; 2],
                qdd: vec![0.0; 2],
                tau: vec![0.0; 2]
            };
            2
        ];
        let json: serde_json::Value =
            serde_json::to_value(evaluate(&model, &states).unwrap()).unwrap();
        let obj = json.as_object().unwrap();
        assert_eq!(obj.keys().collect::<Vec<_>>(), ["joints", "states"]);
        let s0 = json["states"][0].as_object().unwrap();
        let mut keys: Vec<_> = s0.keys().map(String::as_str).collect();
        keys.sort_unstable();
        assert_eq!(
            keys,
            [
                "forward_dynamics",
                "gravity",
                "inverse_dynamics",
                "mass_matrix",
                "nonlinear_effects"
            ]
        );
        assert_eq!(
            json["states"][1]["mass_matrix"].as_array().unwrap().len(),
            2
        );
    }
}
