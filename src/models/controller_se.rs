//! `HelicopterControllerSE.fmu` (FMI 3.0 only): the digital LQR controller of
//! `HelicopterController.fmu` as a Scheduled Execution partition
//! (`description::controller_se` says why it is an FMU of its own). The
//! simulation is the controller's (the plant outside, one sample of delay),
//! sampled at the clock's constant interval; each activation steps it to its
//! tick ([`super::staged::Staged`]'s Scheduled Execution).

use super::simulated::{Simulated, SimulationModel};
use super::staged::Staged;
use crate::control::digital::ControlDelay;
use crate::description::{self, controller_se::SAMPLE_PERIOD, ModelInfo};
use crate::sim::{Config, ControllerType};

/// The kind of [`HelicopterControllerSE`].
pub struct ScheduledController;

impl Simulated for ScheduledController {
    const INFO: &'static ModelInfo = &description::controller_se::INFO;

    fn base_config() -> Config {
        Config {
            controller_type: ControllerType::Digital,
            control_delay: ControlDelay::OneSample,
            sample_period: SAMPLE_PERIOD,
            plant_outside: true,
            ..Config::default()
        }
    }
}

/// A `HelicopterControllerSE.fmu`.
pub type HelicopterControllerSE = Staged<SimulationModel<ScheduledController>>;
