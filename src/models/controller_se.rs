//! `HelicopterControllerSE.fmu` (FMI 3.0 only): the digital LQR controller of
//! `HelicopterController.fmu` as a Scheduled Execution partition
//! (`description::controller_se` says why it is an FMU of its own). The
//! simulation is the controller's (the plant outside, one sample of delay),
//! sampled at the clock's constant interval; the FMI layer
//! (`fmu::scheduled`) steps it to each activated tick.

use super::simulated::{Simulated, SimulationModel};
use crate::control::digital::ControlDelay;
use crate::description::{self, controller_se::SAMPLE_PERIOD, Description};
use crate::sim::{Config, ControllerType};

/// The kind of [`HelicopterControllerSE`].
pub struct ScheduledController;

impl Simulated for ScheduledController {
    fn description() -> &'static Description {
        description::controller_se()
    }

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

/// A running `HelicopterControllerSE.fmu`.
pub type HelicopterControllerSE = SimulationModel<ScheduledController>;
