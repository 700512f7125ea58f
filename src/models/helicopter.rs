//! `Helicopter.fmu`: the plant of eq. (11) closed by the LQR controller
//! through a tracking law, with measurement noise and gusts — the paper's
//! configuration (and the digital controller), as one FMU.

use super::simulated::{Simulated, SimulationModel};
use super::staged::Staged;
use crate::description::{self, ModelInfo};

/// The kind of [`Helicopter`].
pub struct Monolith;

impl Simulated for Monolith {
    const INFO: &'static ModelInfo = &description::helicopter::INFO;
}

/// A `Helicopter.fmu`.
pub type Helicopter = Staged<SimulationModel<Monolith>>;
