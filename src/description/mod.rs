//! The FMUs' descriptions: one table of variables per FMU (the runtime
//! dispatches on it) and the `modelDescription.xml` that `build.rs` generates
//! from the same table.
//!
//! `variables.rs` holds the generic building blocks (a table of variables of
//! any binding type, nothing helicopter-specific); `vocabulary.rs` this
//! product's bindings, units and enumerations; `helicopter.rs`, … one table
//! each.
//! `xml.rs` beside this file renders the FMI 2.0 XML, `xml3.rs` the FMI 3.0
//! one. Only `build.rs` compiles them: quick-xml is a build-dependency, because
//! the runtime never writes XML. `arrays.rs` is the FMI 3.0 view of a table
//! (which scalars form one array), shared by the runtime and `xml3.rs`.

pub mod arrays;
pub mod clock;
pub mod controller;
pub mod controller_se;
pub mod helicopter;
pub mod parts;
pub mod plant;
pub mod scales;
pub mod turbulence;
pub mod variables;
pub mod vocabulary;

use std::sync::OnceLock;

pub use arrays::{fmi3_variables, Fmi3Variable};
pub use clock::{sample_clock, Fmi3Clock};
pub use variables::{
    log_categories, Causality, Dependencies, EnumerationItem, EnumerationType, Initial, Start, Unit, ValueType,
    Variability, LOG_CATEGORIES,
};
pub use vocabulary::{
    Binding, ModelInfo, Variable, Variables, CONTROLLER_TYPE, FLIGHT_CONDITION, MODEL_VARIANT, TRACKING_LAW, UNITS,
    WEIGHT_SET,
};

/// One FMU of this library: its table and its generated description.
pub struct Description {
    pub variables: Variables,
    /// The `guid` attribute: a hash of the description itself, so it changes
    /// exactly when the description does. `fmi2Instantiate` picks the model by
    /// it. Empty for an FMU that exists in FMI 3.0 only ([`ModelInfo::fmi2`]).
    pub guid: &'static str,
    /// The generated `modelDescription.xml`, as packed into the `.fmu`; empty
    /// for an FMU that exists in FMI 3.0 only.
    pub xml: &'static str,
    /// The same FMU in FMI 3.0.
    pub fmi3: Fmi3Description,
}

/// The FMI 3.0 edition of one FMU: same table, arrays where the FMI 2.0 names
/// have indices ([`arrays`]).
pub struct Fmi3Description {
    /// The generated FMI 3.0 `modelDescription.xml`, as packed into `fmi3/<id>.fmu`.
    pub xml: &'static str,
    /// The `instantiationToken` attribute: a hash of the FMI 3.0 description,
    /// as the GUID is of the FMI 2.0 one. `fmi3Instantiate*` picks the model by it.
    pub instantiation_token: &'static str,
    /// The FMI 3.0 variables in ascending value reference (the clock apart).
    pub variables: Vec<Fmi3Variable>,
    /// The input clock of Scheduled Execution, where the FMU offers it.
    pub clock: Option<Fmi3Clock>,
}

impl Fmi3Description {
    /// The FMI 3.0 variable (scalar or whole array) whose `valueReference` is
    /// `vr`; `None` for any other number, also for the FMI 2.0 value reference
    /// of an array element other than the first. O(log n): a binary search,
    /// the variables being in ascending value reference.
    pub fn fmi3_variable(&self, vr: u32) -> Option<&Fmi3Variable> {
        let index = self.variables.binary_search_by_key(&vr, |v| v.value_reference).ok()?;
        self.variables.get(index)
    }
}

impl Description {
    pub fn info(&self) -> &'static ModelInfo {
        self.variables.info
    }

    pub fn model_identifier(&self) -> &'static str {
        self.variables.info.model_identifier
    }

    /// Whether the FMU exists in FMI 2.0 (every FMU exists in FMI 3.0).
    pub fn has_fmi2(&self) -> bool {
        self.variables.info.fmi2
    }

    /// [`Fmi3Description::fmi3_variable`] of this FMU.
    pub fn fmi3_variable(&self, vr: u32) -> Option<&Fmi3Variable> {
        self.fmi3.fmi3_variable(vr)
    }
}

/// Declares the accessor of one FMU's description, reading what `build.rs`
/// wrote for it into `OUT_DIR`.
macro_rules! description {
    ($(#[$doc:meta])* $accessor:ident, $module:ident, $identifier:literal) => {
        $(#[$doc])*
        pub fn $accessor() -> &'static Description {
            static DESCRIPTION: OnceLock<Description> = OnceLock::new();
            DESCRIPTION.get_or_init(|| {
                let variables = Variables::new(&$module::INFO);
                let fmi3 = Fmi3Description {
                    xml: include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".fmi3.xml")),
                    instantiation_token: include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".fmi3.token")),
                    variables: fmi3_variables(&variables),
                    clock: sample_clock(&variables),
                };
                Description {
                    variables,
                    guid: include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".guid")),
                    xml: include_str!(concat!(env!("OUT_DIR"), "/", $identifier, ".xml")),
                    fmi3,
                }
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
    /// `HelicopterControllerSE.fmu` (FMI 3.0 only): the digital controller as a
    /// Scheduled Execution partition.
    controller_se,
    controller_se,
    "HelicopterControllerSE"
);
description!(
    /// `Turbulence.fmu`: Dryden gusts.
    turbulence,
    turbulence,
    "Turbulence"
);
