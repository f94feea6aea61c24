//! `IblfController::dcrbf`, the one-call path for the paper's controller,
//! builds exactly the controller of the long construction (DCRBF with the
//! same grid, zero weights, `Q = q·I`, `θ`, τ2 of (15), Fig. 2 layout), and
//! reports a bad grid or gain as a typed error.

use neurobarrier_control::{
    Controller, DcrbfError, IblfController, IblfParams, InputLayout, NetworkPart, Reference,
    Tau2Form,
};
use nn::{Dcrbf, GridSpec, LearningGain, RbfNetwork, SigmaModification, Weights};

fn params() -> IblfParams {
    IblfParams {
        k1: vec![35.0, 6.0],
        k2: vec![65.0, 15.0],
        ka: vec![1.1, 2.1],
    }
}

#[test]
fn equals_the_long_construction_step_for_step() {
    let levels = [-1.0, 1.0];
    let width = 2f64.sqrt();
    let mut short = IblfController::dcrbf(params(), &levels, width, 10.0, 0.1).unwrap();
    let net = Dcrbf::new(2, &GridSpec::uniform(4, &levels, width), false).unwrap();
    let nodes = net.num_nodes();
    let part = NetworkPart {
        network: net,
        weights: Weights::zeros(nodes, 2),
        law: SigmaModification {
            q: vec![LearningGain::Scalar(10.0); 2],
            theta: vec![0.1; 2],
        },
    };
    let mut long =
        IblfController::new(params(), Some(part), Tau2Form::paper(), InputLayout::State).unwrap();
    assert_eq!(short.adaptive_len(), 2 * 2 * 16);
    // n·m^d nodes (eq. 36): n = 2 joints, m = 2 levels, d = INPUTS_PER_JOINT.
    assert_eq!(
        nodes,
        2 * 2usize.pow(neurobarrier_control::INPUTS_PER_JOINT as u32)
    );
    let (mut ta, mut tb) = ([0.0; 2], [0.0; 2]);
    for k in 0..50 {
        let t = k as f64 * 1e-3;
        let xd = [(0.5 * t).sin(), 2.0 * (0.5 * t).cos()];
        let xdd = [0.5 * (0.5 * t).cos(), -(0.5 * t).sin()];
        let xddd = [-0.25 * (0.5 * t).sin(), -0.5 * (0.5 * t).cos()];
        let r = Reference {
            xd: &xd,
            xd_dot: &xdd,
            xd_ddot: &xddd,
        };
        let (x1, x2) = ([0.1 + 0.01 * t, 1.9], [0.2, -0.1]);
        short.compute(&x1, &x2, &r, &mut ta).unwrap();
        long.compute(&x1, &x2, &r, &mut tb).unwrap();
        assert_eq!(ta, tb, "step {k}");
        short.adapt(1e-3);
        long.adapt(1e-3);
        assert_eq!(short.adaptive_state(), long.adaptive_state());
    }
    assert!(short.adaptive_state().iter().any(|w| *w != 0.0));
}

#[test]
fn bad_grid_and_bad_theta_are_typed_errors() {
    let e = IblfController::dcrbf(params(), &[], 1.0, 10.0, 0.1).unwrap_err();
    assert!(matches!(e, DcrbfError::Network(_)), "{e}");
    // θ ∉ (0, √2), condition (58).
    let e = IblfController::dcrbf(params(), &[-1.0, 1.0], 1.0, 10.0, 1.5).unwrap_err();
    assert!(
        matches!(
            e,
            DcrbfError::Config(neurobarrier_control::ConfigError::ThetaOutOfRange { .. })
        ),
        "{e}"
    );
}
