//! The factories of a batch group's lane types ([`group_plant`],
//! [`group_plant_at`], [`group_controller`]): the one place where
//! [`BatchSimulation`](super::BatchSimulation) chooses between the
//! lane-parallel implementations and the per-lane wrappers of the
//! single-run types (module doc of [`super::run`]).

use control::Controller;
use control::batch::{LANES, LaneController, PerLane};

use super::plant::{LanePlant, PerLanePlant};
use super::rigid_lanes::LaneRigidBodyPlant;
use crate::error::SimError;
use crate::measurement::NoisyLanes;
use crate::plant::Integrated;
use crate::rigid_body::RigidBodyPlant;
use crate::scenario::Scenario;

/// The plant of one group, from its [`LANES`] scenarios (the padding lanes
/// of a last group repeat one of its scenarios): the one place where the
/// batch's [`LanePlant`] is chosen. Lane `l` holds `scenarios[l]`'s plant
/// under RK4 at its `dt`; the states are set by the caller. The plant is
/// the lane-parallel [`LaneRigidBodyPlant`] (its states equal the
/// single-run plants' within the tolerance crates/sim/tests/batch.rs
/// states: the lane ABA's operation order differs from nalgebra's), or
/// [`PerLanePlant`] over the single-run plants when the four cannot share
/// it ([`LanePlantError`](super::LanePlantError): models of another
/// structure, mimic joints, disturbances on different links).
///
/// # Errors
/// [`SimError`] if a plant cannot be integrated at the scenario's `dt`.
pub fn group_plant(scenarios: [&Scenario; LANES]) -> Result<Box<dyn LanePlant + Send>, SimError> {
    let dt = scenarios[0].dt();
    if scenarios.iter().all(|s| s.dt() == dt) {
        group_plant_at(scenarios, dt)
    } else {
        per_lane_plant(scenarios.map(|s| (s, s.dt())))
    }
}

/// As [`group_plant`], every lane's plant integrated at the step `dt` (s)
/// whatever its scenario's (the plant scenarios of
/// [`BatchSimulation::with_plants`] run at their control scenarios' `dt`,
/// as `Integrated::new(plant.plant(), control.dt())` does for one run).
///
/// # Errors
/// [`SimError`] if a plant cannot be integrated at `dt`.
pub fn group_plant_at(
    scenarios: [&Scenario; LANES],
    dt: f64,
) -> Result<Box<dyn LanePlant + Send>, SimError> {
    group_plant_with(scenarios, dt, |_| {})
}

/// As [`group_plant_at`], with `prepare` applied to the lane-parallel
/// plant when the lanes have one (a batch shares its force tapes so).
pub(crate) fn group_plant_with(
    scenarios: [&Scenario; LANES],
    dt: f64,
    prepare: impl FnOnce(&mut LaneRigidBodyPlant),
) -> Result<Box<dyn LanePlant + Send>, SimError> {
    if let Ok(mut p) = LaneRigidBodyPlant::from_plants(scenarios.map(Scenario::plant), dt) {
        prepare(&mut p);
        return Ok(Box::new(p));
    }
    per_lane_plant(scenarios.map(|s| (s, dt)))
}

/// [`PerLanePlant`] over lane `l`'s `Integrated<RigidBodyPlant>` at its step.
fn per_lane_plant(
    scenarios: [(&Scenario, f64); LANES],
) -> Result<Box<dyn LanePlant + Send>, SimError> {
    let mut plants = Vec::with_capacity(LANES);
    for (s, dt) in scenarios {
        plants.push(Integrated::new(s.plant(), dt)?);
    }
    let plants: [Integrated<RigidBodyPlant>; LANES] = plants
        .try_into()
        .unwrap_or_else(|_| unreachable!("LANES plants were built"));
    Ok(Box::new(PerLanePlant::new(plants)))
}

/// The controller of one group, from its [`LANES`] scenarios (lane `l`'s
/// validated spec is `scenarios[l].controller_spec()`) and the controllers
/// the single-run engine builds for them (`ctrls[l]` for `scenarios[l]`,
/// [`Simulation`]'s own: the law of the spec, wrapped in the measurement
/// noise when the scenario has some): the one place where the batch's
/// [`LaneController`] is chosen. The iBLF and log-BLF laws with a network
/// or none run lane-parallel ([`control::batch::IblfLanes`], bit for bit
/// each lane's single-run controller), under [`NoisyLanes`] when a lane has
/// measurement noise (the same draws as the single run's
/// [`NoisyMeasurement`](crate::measurement::NoisyMeasurement)); every other
/// group (another law, or specs that do not share the structure
/// [`control::batch::LaneBuildError`] names) runs its four controllers
/// through [`PerLane`].
pub fn group_controller(
    scenarios: [&Scenario; LANES],
    ctrls: [Box<dyn Controller + Send>; LANES],
) -> Box<dyn LaneController + Send> {
    match control::batch::IblfLanes::new(scenarios.map(Scenario::controller_spec)) {
        Ok(lanes) => {
            let noise = scenarios.map(|s| {
                let d = &s.config().disturbance;
                (d.measurement_noise_x1, d.measurement_noise_x2, s.seed)
            });
            if noise.iter().any(|(a, b, _)| *a > 0.0 || *b > 0.0) {
                Box::new(NoisyLanes::new(Box::new(lanes), noise))
            } else {
                Box::new(lanes)
            }
        }
        Err(_) => Box::new(PerLane::new(ctrls)),
    }
}
