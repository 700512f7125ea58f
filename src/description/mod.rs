//! The FMUs' descriptions: one table of variables per FMU (the runtime
//! dispatches on it) and the `modelDescription.xml` that `build.rs` generates
//! from the same table.
//!
//! `variables.rs` holds the building blocks; `helicopter.rs`, … one table each.
//! `xml.rs` beside this file renders the XML. Only `build.rs` compiles it:
//! quick-xml is a build-dependency, because the runtime never writes XML.

pub mod controller;
pub mod helicopter;
pub mod parts;
pub mod plant;
pub mod scales;
pub mod turbulence;
pub mod variables;

use std::sync::OnceLock;

pub use variables::{
    log_categories, Binding, Causality, Dependencies, EnumerationItem, EnumerationType, Initial, ModelInfo, Start,
    Unit, ValueType, Variability, Variable, Variables, CONTROLLER_TYPE, FLIGHT_CONDITION, LOG_CATEGORIES,
    MODEL_VARIANT, TRACKING_LAW, UNITS, WEIGHT_SET,
};

/// One FMU of this library: its table and its generated description.
pub struct Description {
    pub variables: Variables,
    /// The `guid` attribute: a hash of the description itself, so it changes
    /// exactly when the description does. `fmi2Instantiate` picks the model by it.
    pub guid: &'static str,
    /// The generated `modelDescription.xml`, as packed into the `.fmu`.
    pub xml: &'static str,
}

impl Description {
    pub fn info(&self) -> &'static ModelInfo {
        self.variables.info
    }

    pub fn model_identifier(&self) -> &'static str {
        self.variables.info.model_identifier
    }
}

/// Declares the accessor of one FMU's description, reading what `build.rs`
/// wrote for it into `OUT_DIR`.
macro_rules! description {
    ($(#[$doc:meta])* $accessor:ident, $module:ident, $identifier:literal) => {
        $(#[$doc])*
        pub fn $accessor() -> &'static Description {
            static DESCRIPTION: OnceLock<Description> = OnceLock::new();
            DESCRIPTION.get_or_init(|| Description {
                variables: Variables::new(&$module::INFO),
                guid: include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".guid")),
                xml: include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".xml")),
            })
        }
    };
}

description!(
    /// `Helicopter.fmu`: plant and controller in one (the paper's configuration).
    helicopter,
    helicopter,
    "Helicopter"
);
description!(
    /// `HelicopterPlant.fmu`: the open-loop plant alone.
    plant,
    plant,
    "HelicopterPlant"
);
description!(
    /// `HelicopterController.fmu`: the digital controller alone.
    controller,
    controller,
    "HelicopterController"
);
description!(
    /// `Turbulence.fmu`: Dryden gusts.
    turbulence,
    turbulence,
    "Turbulence"
);
