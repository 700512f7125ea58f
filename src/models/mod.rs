//! The FMUs this library serves, each a [`crate::fmu::model::Model`] behind
//! the C ABIs of [`crate::fmi2`] and [`crate::fmi3`]. One shared library
//! carries them all; each `.fmu` packs a copy of it with its own
//! `modelDescription.xml`, and the GUID (FMI 2.0) or instantiation token
//! (FMI 3.0) the importer passes picks the model.

pub mod controller;
pub mod controller_se;
pub mod helicopter;
pub mod plant;
pub mod simulated;
pub mod turbulence;

use crate::fmu::registry::{self, Entry, Registry};
use crate::fmu::Edition;

pub use controller::HelicopterController;
pub use controller_se::HelicopterControllerSE;
pub use helicopter::Helicopter;
pub use plant::HelicopterPlant;
pub use turbulence::TurbulenceModel;

/// The FMUs of both editions, FMI 2.0 and FMI 3.0, in packaging order.
pub static ALL: [Entry; 4] = [
    Entry::of::<Helicopter>(),
    Entry::of::<HelicopterPlant>(),
    Entry::of::<HelicopterController>(),
    Entry::of::<TurbulenceModel>(),
];

/// The FMUs of FMI 3.0 only: the controller as a Scheduled Execution partition.
pub static FMI3_ONLY: [Entry; 1] = [Entry::of::<HelicopterControllerSE>()];

/// Every FMU, in packaging order ([`ALL`], then [`FMI3_ONLY`]): the
/// product's registry, which `lib.rs` hands to the ABIs.
pub static EVERY: [Entry; 5] = [ALL[0], ALL[1], ALL[2], ALL[3], FMI3_ONLY[0]];

/// The registry of [`EVERY`].
pub const REGISTRY: Registry = &EVERY;

/// Every FMU of FMI 3.0 ([`EVERY`]), for the FMI 3.0 tests.
pub fn fmi3() -> impl Iterator<Item = Entry> {
    registry::in_edition(REGISTRY, Edition::Fmi3)
}

/// The FMU whose FMI 2.0 GUID is `guid`.
pub fn by_guid(guid: &str) -> Option<Entry> {
    registry::find(REGISTRY, Edition::Fmi2, guid)
}

/// The FMU called `model_identifier`.
pub fn by_identifier(model_identifier: &str) -> Option<Entry> {
    EVERY.into_iter().find(|entry| entry.description().model_identifier() == model_identifier)
}
