//! heli-fmu: the Yamaha R-50 linear flight-dynamics model of Dharmayanda et al.
//! (Table 3), its stability analysis (Table 2), LQR controllers, and FMI 2.0
//! and FMI 3.0 FMUs around them.
//!
//! Layers, bottom up: [`model`] (Table 3 → A, B), [`analysis`] (eigenvalues,
//! controllability), [`control`] (CARE/DARE, LQR, tracking, discretisation),
//! [`sim`] (one simulated helicopter), [`turbulence`] (Dryden gusts),
//! [`description`] (one table of variables per FMU), [`models`] (each FMU as
//! a model for fmukit, the generic exporter, which provides the state
//! machines, both C ABIs and both editions' descriptions; this crate exports
//! them with one line, below), [`package`] (the `.fmu` archives, by
//! fmukit-build), [`ssp`] (SSP packages), [`system`] (the co-simulated system
//! of the split FMUs).

pub mod analysis;
pub mod codec;
pub mod control;
pub mod description;
pub mod model;
pub mod models;
pub mod package;
pub mod sim;
pub mod ssp;
pub mod system;
pub mod turbulence;

// The FMUs this library exports through both C APIs, in packaging order:
// the 44 fmi2* and 75 fmi3* functions (`exported::fmi2`, `exported::fmi3`),
// `FMUKIT_FMUS`, `FMUKIT_REGISTRY` and `FMUKIT`.
mod exported {
    fmukit::export_fmus!(
        crate::models::HELICOPTER,
        crate::models::PLANT,
        crate::models::CONTROLLER,
        crate::models::TURBULENCE,
        crate::models::CONTROLLER_SE,
    );
}

pub use exported::{FMUKIT, FMUKIT_FMUS, FMUKIT_REGISTRY};

/// The FMI 2.0 C API of this library: the exported functions and their C types.
pub mod fmi2 {
    pub use crate::exported::fmi2 as exports;
    pub use fmukit::abi::fmi2::types;
}

/// The FMI 3.0 C API of this library: the exported functions (all in one
/// module; the other names are the modules they used to be split into) and their C types.
pub mod fmi3 {
    pub use crate::exported::fmi3 as exports;
    pub use crate::exported::fmi3 as values;
    pub use crate::exported::fmi3 as stepping;
    pub use crate::exported::fmi3 as scheduled;
    pub use crate::exported::fmi3 as unsupported;
    pub use crate::exported::fmi3 as dependencies;
    pub use fmukit::abi::fmi3::types;
}
