//! The FMUs this library serves, each a model behind fmukit's C ABIs of
//! both editions (registered in `lib.rs`). One shared library carries them
//! all; each `.fmu` packs a copy of it with its own `modelDescription.xml`,
//! and the GUID (FMI 2.0) or instantiation token (FMI 3.0) the importer
//! passes picks the model.
//!
//! Each model is a [`staged::StagedModel`] (parameters and inputs staged
//! until initialization builds the running model) behind [`staged::Staged`],
//! which implements fmukit's traits.

pub mod controller;
pub mod controller_se;
pub mod helicopter;
pub mod plant;
pub mod simulated;
pub mod staged;
pub mod turbulence;

use crate::description::{self, Description};

pub use controller::HelicopterController;
pub use controller_se::HelicopterControllerSE;
pub use helicopter::Helicopter;
pub use plant::HelicopterPlant;
pub use turbulence::TurbulenceModel;

/// `Turbulence.fmu`'s model behind fmukit.
pub type TurbulenceFmu = staged::Staged<TurbulenceModel>;

/// The registrations of this library's FMUs, in packaging order (`lib.rs`
/// exports them): what each offers, checked by the compiler against the
/// traits its model implements.
pub const HELICOPTER: fmukit::Fmu =
    fmukit::fmu::<Helicopter>().co_simulation().model_exchange().derivatives().fmu_states().build();
pub const PLANT: fmukit::Fmu =
    fmukit::fmu::<HelicopterPlant>().co_simulation().model_exchange().derivatives().fmu_states().build();
pub const CONTROLLER: fmukit::Fmu =
    fmukit::fmu::<HelicopterController>().co_simulation().derivatives().fmu_states().build();
/// FMI 3.0 only: Scheduled Execution is its one interface (`description::controller_se`).
pub const CONTROLLER_SE: fmukit::Fmu =
    fmukit::fmu::<HelicopterControllerSE>().scheduled_execution().derivatives().fmu_states().only_fmi3().build();
pub const TURBULENCE: fmukit::Fmu = fmukit::fmu::<TurbulenceFmu>().co_simulation().derivatives().fmu_states().build();

/// One FMU of the library, as the tests and tools list them.
#[derive(Clone, Copy)]
pub struct Entry {
    description: fn() -> &'static Description,
}

impl Entry {
    pub fn description(&self) -> &'static Description {
        (self.description)()
    }
}

/// The FMUs of both editions, FMI 2.0 and FMI 3.0, in packaging order.
pub static ALL: [Entry; 4] = [
    Entry { description: description::helicopter },
    Entry { description: description::plant },
    Entry { description: description::controller },
    Entry { description: description::turbulence },
];

/// The FMUs of FMI 3.0 only: the controller as a Scheduled Execution partition.
pub static FMI3_ONLY: [Entry; 1] = [Entry { description: description::controller_se }];

/// Every FMU, in packaging order ([`ALL`], then [`FMI3_ONLY`]), as `lib.rs` exports them.
pub static EVERY: [Entry; 5] = [ALL[0], ALL[1], ALL[2], ALL[3], FMI3_ONLY[0]];

/// Every FMU of FMI 3.0 ([`EVERY`]), for the FMI 3.0 tests.
pub fn fmi3() -> impl Iterator<Item = Entry> {
    EVERY.into_iter()
}

/// The FMU whose FMI 2.0 GUID is `guid`.
pub fn by_guid(guid: &str) -> Option<Entry> {
    ALL.into_iter().find(|entry| entry.description().guid == guid)
}

/// The FMU called `model_identifier`.
pub fn by_identifier(model_identifier: &str) -> Option<Entry> {
    EVERY.into_iter().find(|entry| entry.description().model_identifier() == model_identifier)
}
