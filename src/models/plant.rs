//! `HelicopterPlant.fmu`: the open-loop plant of eq. (11) alone. The controls
//! and gusts are held over each step and the plant is stepped by its exact
//! zero-order-hold discretisation, so it is exact for piecewise-constant inputs
//! at any step size: the simulation with the controller switched off and the
//! control inputs in the place of the pilot's.

use super::simulated::{Simulated, SimulationModel};
use super::staged::Staged;
use crate::description::{self, ModelInfo};
use crate::sim::Config;

/// The kind of [`HelicopterPlant`].
pub struct OpenLoopPlant;

impl Simulated for OpenLoopPlant {
    const INFO: &'static ModelInfo = &description::plant::INFO;

    fn base_config() -> Config {
        Config { controller_enabled: false, ..Config::default() }
    }
}

/// A `HelicopterPlant.fmu`.
pub type HelicopterPlant = Staged<SimulationModel<OpenLoopPlant>>;
