//! The batch's shared force tape (`ForceTape`, `LaneRigidBodyPlant::share_force`): a
//! plant that takes its deterministic force from the tape steps bit for bit as one that
//! evaluates it, the tape serves every stage evaluation of the lanes it covers, and a
//! lane whose force differs keeps evaluating its own. The paper's 2-link scenario (a
//! sinusoidal tip force with held noise), with the controller replaced by a PD torque of
//! the lanes' own states.

mod common;

use std::sync::Arc;

use control::batch::{LANES, Lanes};
use neurobarrier_sim::batch::{ForceTape, LanePlant, LaneRigidBodyPlant};

const PERIODS: usize = 400;

/// Four lanes of the paper's scenario (noise seeds 3 + l; lane 3's x-force offset
/// `x_offset`), and the scenario's period and step.
fn plant(x_offset: f64) -> (LaneRigidBodyPlant, f64, f64) {
    let s: Vec<_> = (0..LANES)
        .map(|l| {
            common::scenario("xia2019-2link", "paper-dcrbf.toml", 1.0, |t| {
                t.insert("seed".into(), (3 + l as i64).into());
                if l == 3 {
                    let d = common::table(t, "disturbance");
                    let f = d.get_mut("force").unwrap().as_array_mut().unwrap();
                    f[0].as_table_mut()
                        .unwrap()
                        .insert("offset".into(), x_offset.into());
                }
            })
        })
        .collect();
    let dt = s[0].dt();
    let period = s[0].controller_period();
    let mut p = LaneRigidBodyPlant::from_plants(std::array::from_fn(|l| s[l].plant()), dt).unwrap();
    for (l, sc) in s.iter().enumerate() {
        p.set_state(l, sc.x1_0(), sc.x2_0());
    }
    (p, period, dt)
}

/// Steps `p` for [`PERIODS`] periods under `τ = −20 (q − 0.3) − 5 q̇` per lane; the
/// states (bits) after every period.
fn run(p: &mut LaneRigidBodyPlant, period: f64) -> Vec<u64> {
    let n = p.dof();
    let mut out = Vec::new();
    let mut tau: Vec<Lanes> = vec![[0.0; LANES]; n];
    for k in 0..PERIODS {
        let t = k as f64 * period;
        p.sample([true; LANES], t);
        for (i, tau) in tau.iter_mut().enumerate() {
            let (q, v) = (p.x1()[i], p.x2()[i]);
            *tau = std::array::from_fn(|l| -20.0 * (q[l] - 0.3) - 5.0 * v[l]);
        }
        p.advance([true; LANES], t, period, &tau);
        for x in p.x1().iter().chain(p.x2()) {
            out.extend(x.iter().map(|x| x.to_bits()));
        }
    }
    out
}

#[test]
fn a_taped_force_steps_bit_for_bit_as_an_evaluated_one() {
    for x_offset in [0.5, 0.75] {
        let (mut own, period, dt) = plant(x_offset);
        let (mut taped, ..) = plant(x_offset);
        let tape = Arc::new(ForceTape::new(taped.force(0), period, PERIODS, dt));
        assert!(tape.serves(taped.force(1)));
        assert_eq!(tape.serves(taped.force(3)), x_offset == 0.5);
        taped.share_force(tape);
        let (a, b) = (run(&mut own, period), run(&mut taped, period));
        assert!(a.iter().all(|&x| f64::from_bits(x).is_finite()));
        assert_eq!(
            a, b,
            "x-offset {x_offset}: taped and evaluated states differ"
        );
        assert_eq!(own.force_tape_hits(), 0);
        // stage times t, t + dt/2, t + dt of every RK4 step (the repeated
        // mid-step time is the plant's own cache), when every lane is on the tape
        let steps = (period / dt).round() as u64;
        let hits = taped.force_tape_hits();
        if x_offset == 0.5 {
            assert_eq!(hits, 3 * steps * PERIODS as u64);
        } else {
            assert_eq!(hits, 0, "a lane off the tape: the lanes evaluate together");
        }
    }
}

#[test]
fn a_tape_of_another_run_length_serves_what_it_covers_and_no_more() {
    let (mut own, period, dt) = plant(0.5);
    let (mut taped, ..) = plant(0.5);
    let short = PERIODS / 4;
    taped.share_force(Arc::new(ForceTape::new(taped.force(0), period, short, dt)));
    assert_eq!(run(&mut own, period), run(&mut taped, period));
    let steps = (period / dt).round() as u64;
    assert_eq!(taped.force_tape_hits(), 3 * steps * short as u64);
}
