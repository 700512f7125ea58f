//! `HelicopterController.fmu`: the digital LQR controller alone — the
//! simulation's digital controller with the plant outside: the states are
//! the measured inputs, sampled at `t₀ + k·Ts` with the sensor noise added,
//! and the outputs are the commands in flight (one sample of delay).

use super::simulated::{Simulated, SimulationModel};
use super::staged::Staged;
use crate::control::digital::ControlDelay;
use crate::description::{self, ModelInfo};
use crate::sim::{Config, ControllerType};

/// The kind of [`HelicopterController`].
pub struct SplitController;

impl Simulated for SplitController {
    const INFO: &'static ModelInfo = &description::controller::INFO;

    fn base_config() -> Config {
        Config {
            controller_type: ControllerType::Digital,
            control_delay: ControlDelay::OneSample,
            plant_outside: true,
            ..Config::default()
        }
    }
}

/// A `HelicopterController.fmu`.
pub type HelicopterController = Staged<SimulationModel<SplitController>>;
