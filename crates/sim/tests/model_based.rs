//! The model-based references against closed forms: computed torque with
//! the plant's exact model turns the error dynamics into `ë + K_d ė + K_p e
//! = 0` (compared with its analytic solution), PD + gravity compensation
//! with the exact model settles on a constant reference with zero error,
//! and with the nominal model (`controller.model = "nominal"`, the payload
//! unknown) it does not; plus the scenario validation of the new keys.

use std::path::Path;

use neurobarrier_sim::{Scenario, ScenarioError, Signal};

fn dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/xia2019-2link")
}

/// The 2-link arm without any disturbance, controller section `controller`.
fn text(controller: &str, reference: &str, initial: &str, extra: &str) -> String {
    format!(
        r#"
name = "model-based"
duration = 3.0
seed = 1
[robot]
urdf = "xia2019-2link.urdf"
{extra}
{reference}
{initial}
[controller]
{controller}
k_a = [1.1, 2.1]
[network]
kind = "none"
[integrator]
dt = 0.001
[output]
trace_decimation = 1
metrics_window = [0.0, 3.0]
"#
    )
}

fn load(t: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_toml_str(t, &dir(), "model-based", None)
}

const PAPER_REFERENCE: &str = r#"
[[reference.joints]]
terms = [{ kind = "sin", amplitude = 1.0, omega = 0.5 }]
[[reference.joints]]
terms = [{ kind = "cos", amplitude = 2.0, omega = 0.5 }]
"#;

#[test]
fn computed_torque_with_the_exact_model_follows_the_linear_error_dynamics() {
    // x_d(0) = [0, 2], ẋ_d(0) = [0.5, 0]; start with e(0) = [0.1, −0.05], ė(0) = 0.
    let (e0, kp, kd) = ([0.1, -0.05], 25.0, 4.0);
    let initial = format!(
        "[initial]\nx1 = [{}, {}]\nx2 = [0.5, 0.0]",
        e0[0],
        2.0 + e0[1]
    );
    // At 10 kHz, so that the zero-order hold is negligible.
    let t = text(
        "kind = \"computed_torque\"\nkp = [25.0, 25.0]\nkd = [4.0, 4.0]",
        PAPER_REFERENCE,
        &initial,
        "",
    )
    .replace("dt = 0.001", "dt = 0.0001");
    let s = load(&t).unwrap();
    let out = neurobarrier_sim::run(&s).unwrap();
    assert!(out.outcome.is_completed(), "{:?}", out.outcome);
    // ë + 4ė + 25e = 0: e = e^{−2t}(e0 cos ω t + (2 e0/ω) sin ω t), ω = √21.
    let w = (kp - kd * kd / 4.0_f64).sqrt();
    let mut worst: f64 = 0.0;
    for (j, &e0) in e0.iter().enumerate() {
        let e = out.trace.series(Signal::E, j);
        for (t, e) in out.trace.t.iter().zip(&e) {
            let exact =
                (-kd / 2.0 * t).exp() * (e0 * (w * t).cos() + kd / 2.0 * e0 / w * (w * t).sin());
            worst = worst.max((e - exact).abs());
        }
    }
    // The 1 kHz zero-order hold lags the continuous law by about half a
    // period: |Δe| ≲ (T/2)·max|ė| ≈ 5e-4·0.3 rad.
    assert!(
        worst < 5e-4,
        "max deviation from the closed form: {worst} rad"
    );
}

fn constant_reference() -> &'static str {
    "[[reference.joints]]\noffset = 0.3\n[[reference.joints]]\noffset = 0.8\n"
}

fn pd_final_error(extra: &str, model: &str) -> f64 {
    let s = load(&text(
        &format!("kind = \"pd_gravity\"\nkp = [200.0, 100.0]\nkd = [40.0, 20.0]\n{model}"),
        constant_reference(),
        "[initial]\nx1 = [0.0, 0.5]",
        extra,
    ))
    .unwrap();
    let out = neurobarrier_sim::run(&s).unwrap();
    assert!(out.outcome.is_completed(), "{:?}", out.outcome);
    let last = out.trace.len() - 1;
    let e = out.trace.row(Signal::E, last);
    e.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
}

#[test]
fn pd_gravity_settles_exactly_with_the_plant_model_and_not_with_the_nominal_one() {
    let payload = "[[robot.payloads]]\nlink = \"tool\"\nmass = 2.0\n";
    // Exact gravity compensation: the equilibrium of −Kp e − Kd ė = M ë + C ė is e = 0.
    let exact = pd_final_error(payload, "");
    assert!(exact < 1e-6, "exact model: |e(T)| = {exact} rad");
    // The nominal model misses the 2 kg tip mass: e_ss = Kp⁻¹ ΔG(q) ≠ 0.
    let nominal = pd_final_error(payload, "model = \"nominal\"");
    assert!(nominal > 1e-2, "nominal model: |e(T)| = {nominal} rad");
}

#[test]
fn the_new_keys_are_validated() {
    let initial = "[initial]\nx1 = [0.0, 2.0]";
    let bad = |c: &str| load(&text(c, PAPER_REFERENCE, initial, "")).unwrap_err();
    assert!(matches!(
        bad("kind = \"computed_torque\"\nkp = [1.0, 1.0]"),
        ScenarioError::MissingField { ref key, .. } if key == "kd"
    ));
    let e = bad("kind = \"pd_gravity\"\nkp = [1.0, 1.0]\nkd = [1.0, 1.0]\nk1 = [1.0, 1.0]");
    assert!(matches!(e, ScenarioError::Invalid { ref field, .. } if field == "controller.k1"));
    let e = bad("kind = \"pd_gravity\"\nkp = [1.0, 0.0]\nkd = [1.0, 1.0]");
    assert!(matches!(e, ScenarioError::Invalid { ref field, .. } if field == "controller.kp[1]"));
    let e = bad("kind = \"iblf\"\nk1 = [1.0, 1.0]\nk2 = [2.0, 2.0]\nkp = [1.0, 1.0]");
    assert!(matches!(e, ScenarioError::Invalid { ref field, .. } if field == "controller.kp"));
    let e = bad("kind = \"iblf\"\nk2 = [2.0, 2.0]");
    assert!(matches!(e, ScenarioError::MissingField { ref key, .. } if key == "k1"));
}

#[test]
fn input_normalisation_scales_into_the_centres_box() {
    let base = std::fs::read_to_string(dir().join("paper-dcrbf.toml")).unwrap();
    let with = |extra: &str| {
        let t = base.replace("normalise = false", &format!("normalise = false\n{extra}"));
        Scenario::from_toml_str(&t, &dir(), "norm", None).unwrap()
    };
    // Default off: the paper's raw input.
    assert!(with("").controller_spec().input_scale.is_empty());
    // Explicit ranges r: scale = L / r with L = max|level| = 1.
    let s = with("input_normalisation = true\ninput_range = [2.0, 4.0, 5.0, 10.0]");
    assert_eq!(
        s.controller_spec().input_scale,
        vec![0.5, 0.25, 0.2, 0.1, 0.5, 0.25, 0.2, 0.1]
    );
    // Analytic ranges, joint 1 of the paper: k_a = 1.1, k1 = 35, x_d = sin(0.5t):
    // r_v = 0.5 + 35·1.1 = 39, r_α̇ = 0.25 + 35·39 = 1365.25.
    let s = with("input_normalisation = true");
    let c = &s.controller_spec().input_scale;
    let expect = [1.0 / 1.1, 1.0 / 39.0, 1.0 / 39.0, 1.0 / 1365.25];
    for (got, want) in c[..4].iter().zip(expect) {
        assert!((got - want).abs() < 1e-15 * want, "{got} vs {want}");
    }
    // The network sees the scaled input: Z_1 = x1_1 / 1.1 at t = 0 is 0.
    let mut simu = neurobarrier_sim::Simulation::new(&s).unwrap();
    assert!(simu.step());
    let z = &simu.controller().diagnostics().nn_input;
    assert!((z[4] - 2.0 / 2.1).abs() < 1e-12, "Z of x1_2 = {}", z[4]);
    // A range without normalisation, or of the wrong length, is refused.
    let bad = |extra: &str| {
        let t = base.replace("normalise = false", &format!("normalise = false\n{extra}"));
        Scenario::from_toml_str(&t, &dir(), "norm", None).unwrap_err()
    };
    assert!(matches!(
        bad("input_range = [1.0, 1.0, 1.0, 1.0]"),
        ScenarioError::Invalid { .. }
    ));
    assert!(matches!(
        bad("input_normalisation = true\ninput_range = [1.0, 1.0]"),
        ScenarioError::Dimension { .. }
    ));
}
