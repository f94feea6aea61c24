//! Issue 28 in sim: the `[barrier]` section. The shipped moving-barrier
//! scenarios keep every joint inside its moving bounds (0 violations, a
//! positive margin to the nearer bound at every sample; the
//! prescribed-performance run keeps `e` inside its funnel at every sample,
//! checked on the trace against the funnel evaluated independently here);
//! bad bounds are typed errors naming the joint (by URDF name), the time
//! and the key, before the run. Durations are shortened for the debug
//! build; `cargo xtask barriers` runs the files in full and fails on any
//! violation or early stop.

use std::path::{Path, PathBuf};

use neurobarrier_sim as sim;
use sim::{Scenario, ScenarioError, Signal};

fn models() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models")
}

fn load(rel: &str, duration: Option<f64>) -> Scenario {
    let path = models().join(rel);
    let s = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{rel}: {e}"));
    match duration {
        None => s,
        Some(d) => {
            let mut c = s.config().clone();
            c.duration = d;
            if c.output.metrics_window[1] > d {
                c.output.metrics_window = [0.0, d];
            }
            Scenario::from_config(c, path.parent().unwrap(), rel).unwrap()
        }
    }
}

fn text(rel: &str) -> String {
    std::fs::read_to_string(models().join(rel)).unwrap()
}

fn from_text(t: &str, dir: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_toml_str(t, &models().join(dir), "test.toml", None)
}

/// Runs `s`; asserts completion, 0 violations and a positive margin.
fn assert_inside(s: &Scenario) -> sim::RunOutput {
    let out = sim::run(s).unwrap();
    let m = &out.metrics;
    assert!(
        matches!(out.outcome, sim::Outcome::Completed),
        "{}: {:?}",
        s.name(),
        out.outcome
    );
    assert_eq!(m.violations, 0, "{}", s.name());
    let mb = m.moving_barrier.as_ref().expect("moving-barrier metrics");
    assert!(mb.samples_outside.iter().all(|&k| k == 0));
    assert!(
        m.min_barrier_margin.iter().all(|&x| x > 0.0),
        "{:?}",
        m.min_barrier_margin
    );
    assert!(mb.min_margin_ratio.iter().all(|&x| x > 0.0 && x <= 0.5));
    out
}

#[test]
fn asymmetric_narrowing_two_link_stays_inside_its_moving_bounds() {
    let s = load("xia2019-2link/asymmetric-narrowing.toml", Some(8.0));
    let out = assert_inside(&s);
    // the margin is measured against the moving bounds: at the end the
    // band is the reference's range + 0.05 rad, so the margin is below it
    let m = &out.metrics.min_barrier_margin;
    assert!(m[0] < 0.3 && m[1] < 0.3, "{m:?}");
}

#[test]
fn every_form_on_the_narrowing_scenario_stays_inside() {
    for form in ["log", "tan"] {
        let t = text("xia2019-2link/asymmetric-narrowing.toml")
            .replace("form = \"iblf\"", &format!("form = \"{form}\""));
        let s = from_text(&t, "xia2019-2link").unwrap();
        let mut c = s.config().clone();
        c.duration = 4.0;
        c.output.metrics_window = [0.0, 4.0];
        let s = Scenario::from_config(c, &models().join("xia2019-2link"), form).unwrap();
        assert_inside(&s);
    }
}

#[test]
fn prescribed_performance_keeps_e_inside_its_funnel_at_every_sample() {
    let s = load("xia2019-2link/prescribed-performance.toml", Some(6.0));
    let out = assert_inside(&s);
    // the funnel ρ(t) = (ρ0 − ρ∞) e^{−l t} + ρ∞ from the file's numbers,
    // evaluated here, against every traced e
    let b = &s.config().barrier.as_ref().unwrap().joints;
    let tr = &out.trace;
    for r in 0..tr.len() {
        let t = tr.t[r];
        let e = tr.row(Signal::E, r);
        for (i, jb) in b.iter().enumerate() {
            let rho = |c: &sim::barrier::CurveConfig| {
                let (r0, ri, l) = (c.start.unwrap(), c.end.unwrap(), c.rate.unwrap());
                (r0 - ri) * (-l * t).exp() + ri
            };
            let (lo, hi) = (rho(&jb.lower), rho(&jb.upper));
            assert!(
                lo < e[i] && e[i] < hi,
                "t = {t}: e{i} = {} outside ({lo}, {hi})",
                e[i]
            );
        }
    }
}

#[test]
fn panda_time_varying_band_stays_inside() {
    let s = load("panda/panda-workspace-band.toml", Some(3.0));
    assert_inside(&s);
}

fn narrowing_with(extra: &str, replace: (&str, &str)) -> Result<Scenario, ScenarioError> {
    let t = text("xia2019-2link/asymmetric-narrowing.toml").replace(replace.0, replace.1) + extra;
    from_text(&t, "xia2019-2link")
}

#[test]
fn bad_bounds_are_typed_errors_naming_joint_time_and_key() {
    // crossing: joint2's upper bound falls through its lower at t = ln 2 / 0.2 ≈ 3.47 s
    let e = narrowing_with(
        "",
        (
            "upper = { kind = \"funnel\", start = 2.3, end = 2.05, rate = 0.2 }",
            "upper = { kind = \"funnel\", start = 2.3, end = -6.7, rate = 0.2 }",
        ),
    )
    .unwrap_err();
    match &e {
        ScenarioError::Barrier {
            joint_name,
            error: control::BarrierError::Outside { what: "xd", t, .. },
            ..
        } => {
            // the reference leaves the band before the bounds cross
            assert_eq!(joint_name, "joint2");
            assert!(t > &0.0 && t < &4.0);
        }
        ScenarioError::Barrier {
            joint_name,
            error: control::BarrierError::Crossed { t, .. },
            ..
        } => {
            assert_eq!(joint_name, "joint2");
            assert!(t > &3.0 && t < &4.0);
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("joint2"), "{e}");
    // initial state outside: x1(0) = [0, 2] with joint1's lower bound at 0.1
    let e = narrowing_with(
        "",
        (
            "lower = { kind = \"funnel\", start = -1.6, end = -1.05, rate = 0.2 }",
            "lower = { kind = \"constant\", value = 0.1 }",
        ),
    )
    .unwrap_err();
    assert!(
        matches!(
            &e,
            ScenarioError::Barrier { joint_name, error: control::BarrierError::Outside { what: "x1", t, .. }, .. }
                if joint_name == "joint1" && t == &0.0
        ),
        "{e}"
    );
    // non-finite is refused by TOML's parser for literals; a curve key of
    // another kind, a missing key, an unknown kind, an unknown joint, an
    // unknown key in [barrier]: each named
    let e = narrowing_with(
        "",
        (
            "kind = \"funnel\", start = -1.6, end = -1.05, rate = 0.2",
            "kind = \"funnel\", start = -1.6, end = -1.05, rate = 0.2, omega = 1.0",
        ),
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("barrier.joints[0].lower.omega"),
        "{e}"
    );
    let e = narrowing_with(
        "",
        (
            "start = -1.6, end = -1.05, rate = 0.2",
            "start = -1.6, end = -1.05",
        ),
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("barrier.joints[0].lower.rate"),
        "{e}"
    );
    let e = narrowing_with(
        "",
        (
            "kind = \"funnel\", start = -1.6",
            "kind = \"ramp\", start = -1.6",
        ),
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("barrier.joints[0].lower.kind"),
        "{e}"
    );
    let e = narrowing_with("", ("joint = \"joint1\"", "joint = \"elbow\"")).unwrap_err();
    assert!(e.to_string().contains("elbow"), "{e}");
    let e = narrowing_with("", ("on = \"position\"", "on = \"position\"\nshape = 1")).unwrap_err();
    assert!(
        matches!(&e, ScenarioError::UnknownKey { key, .. } if key == "shape"),
        "{e}"
    );
    let e = narrowing_with("", ("form = \"iblf\"", "form = \"quadratic\"")).unwrap_err();
    assert!(e.to_string().contains("barrier.form"), "{e}");
    let e = narrowing_with("", ("kind = \"iblf\"", "kind = \"backstepping\"")).unwrap_err();
    assert!(e.to_string().contains("controller.kind"), "{e}");
    // a funnel rate ≤ 0 names the joint
    let e = narrowing_with("", ("end = -1.05, rate = 0.2", "end = -1.05, rate = 0.0")).unwrap_err();
    assert!(e.to_string().contains("rate"), "{e}");
}

/// `[barrier] velocity`: a bound above `sup|α|` (with margin) is accepted
/// and counted; one below it is `VelocityInfeasible` naming the joint and
/// both values, before the run.
#[test]
fn velocity_bounds_are_checked_for_feasibility_before_the_run() {
    let base = text("xia2019-2link/asymmetric-narrowing.toml");
    let with = |kc: &str| {
        let t = base.replace(
            "on = \"position\"               # the bounds are on q (rad)",
            &format!("on = \"position\"\nvelocity = {kc}"),
        );
        from_text(&t, "xia2019-2link")
    };
    // |ẋ_d| ≤ 0.5 and 1.0 rad/s; α adds k1·e over the band: joint1 k1 = 35
    // over a band up to 1.6 rad from x_d gives sup|α| of tens of rad/s
    let e = with("[1.0, 100.0]").unwrap_err();
    match &e {
        ScenarioError::Barrier {
            joint_name,
            error: control::BarrierError::VelocityInfeasible { alpha_sup, kc, .. },
            ..
        } => {
            assert_eq!(joint_name, "joint1");
            assert!(*alpha_sup >= *kc && *kc == 1.0, "{e}");
        }
        other => panic!("{other}"),
    }
    let s = with("[200.0, 200.0]").unwrap();
    let mut c = s.config().clone();
    c.duration = 2.0;
    c.output.metrics_window = [0.0, 2.0];
    let s = Scenario::from_config(c, &models().join("xia2019-2link"), "v").unwrap();
    let out = assert_inside(&s);
    let mb = out.metrics.moving_barrier.unwrap();
    assert_eq!(mb.velocity_samples_outside, Some(vec![0, 0]));
    let e = with("[1.0]").unwrap_err();
    assert!(e.to_string().contains("barrier.velocity"), "{e}");
}
