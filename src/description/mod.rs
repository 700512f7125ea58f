//! The FMUs' descriptions: one table of variables per FMU, in fmukit's table
//! builder — the runtime dispatches on it, and fmukit generates both
//! editions' `modelDescription.xml` and fmukit-build the documentation from
//! the same table.
//!
//! `vocabulary.rs` holds this product's bindings, units, enumerations and
//! FMU-state format; `parts.rs` the groups of variables several FMUs share,
//! `scales.rs` the uncertainty scales, `clock.rs` the Scheduled Execution
//! clock; `helicopter.rs`, `plant.rs`, `controller.rs`, `controller_se.rs`,
//! `turbulence.rs` one table each; `pages.rs` the hand-written parts of the
//! FMUs' documentation pages.

pub mod clock;
pub mod controller;
pub mod controller_se;
pub mod helicopter;
pub mod pages;
pub mod parts;
pub mod plant;
pub mod scales;
pub mod turbulence;
pub mod vocabulary;

pub use fmukit::arrays::Fmi3Variable;
pub use fmukit::variables::{log_categories, LOG_CATEGORIES};
pub use fmukit::{
    Causality, Dependencies, Dimension, EnumerationItem, EnumerationType, Initial, Start, Unit, ValueType, Variability,
};
pub use vocabulary::{
    Binding, ModelInfo, Variable, Variables, CONTROLLER_TYPE, FLIGHT_CONDITION, MODEL_VARIANT, TRACKING_LAW, UNITS,
    WEIGHT_SET,
};

/// One of this product's FMUs as its table says: identity, units, the
/// product's authorship and state format, its documentation page.
pub const fn product_info(
    model_identifier: &'static str,
    description: &'static str,
    build: fn(&mut vocabulary::Table),
    structure: fn(&[Variable], &Variable) -> fmukit::Structure,
    page: (&'static str, &'static str),
) -> ModelInfo {
    ModelInfo::new(model_identifier, description, build)
        .with_structure(structure)
        .with_default_experiment(0.0, 20.0, 0.01)
        .with_units(&UNITS)
        .with_array_descriptions(&vocabulary::ARRAY_DESCRIPTIONS)
        .with_authorship(vocabulary::AUTHORSHIP)
        .with_state_format(vocabulary::STATE_MAGIC, vocabulary::STATE_VERSION)
        .with_documentation(fmukit::Documentation {
            title: page.0,
            introduction: page.1,
            fmi3_introduction: pages::FMI3,
        })
}

/// One FMU of this library: its table and its generated descriptions (a view
/// of fmukit's [`fmukit::Description`] with this product's names).
pub struct Description {
    pub variables: &'static Variables,
    /// The `guid` of its FMI 2.0 `modelDescription.xml` (a hash of it);
    /// empty for an FMU of FMI 3.0 only.
    pub guid: &'static str,
    /// The FMI 2.0 `modelDescription.xml`, as packed into the `.fmu`; empty
    /// for an FMU of FMI 3.0 only.
    pub xml: &'static str,
    /// The same FMU in FMI 3.0.
    pub fmi3: Fmi3Description,
    /// fmukit's description behind it.
    pub inner: &'static fmukit::Description<Binding>,
}

/// The FMI 3.0 edition of one FMU.
pub struct Fmi3Description {
    pub xml: &'static str,
    pub instantiation_token: &'static str,
    /// The FMI 3.0 variables in ascending value reference.
    pub variables: &'static [Fmi3Variable],
    /// The input clock of Scheduled Execution, where the FMU offers it.
    pub clock: Option<Fmi3Clock>,
}

/// The input clock of Scheduled Execution (`clock.rs`), as the tests ask it.
#[derive(Debug, Clone, PartialEq)]
pub struct Fmi3Clock {
    pub name: &'static str,
    pub value_reference: u32,
    /// `intervalDecimal` (s): the constant interval between ticks.
    pub interval: f64,
    pub priority: Option<u32>,
    pub description: &'static str,
}

impl Fmi3Clock {
    fn of(v: &'static Variable) -> Option<Fmi3Clock> {
        let attributes = v.clock?;
        Some(Fmi3Clock {
            name: &v.name,
            value_reference: v.value_reference,
            interval: attributes.interval?,
            priority: attributes.priority,
            description: &v.description,
        })
    }
}

/// What an FMU offers, as the tests and tools ask it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Offers {
    pub model_identifier: &'static str,
    pub co_simulation: bool,
    pub model_exchange: bool,
    pub scheduled_execution: bool,
}

impl Description {
    fn of(inner: &'static fmukit::Description<Binding>) -> Description {
        let fmi3 = inner.fmi3.as_ref().expect("this product's FMUs exist in FMI 3.0");
        Description {
            variables: &inner.variables,
            guid: inner.fmi2.as_ref().map_or("", |fmi2| fmi2.guid.as_str()),
            xml: inner.fmi2.as_ref().map_or("", |fmi2| fmi2.xml.as_str()),
            fmi3: Fmi3Description {
                xml: &fmi3.xml,
                instantiation_token: &fmi3.instantiation_token,
                variables: &inner.fmi3_variables,
                clock: inner.variables.clocks().next().and_then(Fmi3Clock::of),
            },
            inner,
        }
    }

    pub fn info(&self) -> Offers {
        Offers {
            model_identifier: self.model_identifier(),
            co_simulation: self.inner.interfaces.co_simulation.is_some(),
            model_exchange: self.inner.interfaces.model_exchange,
            scheduled_execution: self.inner.interfaces.scheduled_execution,
        }
    }

    pub fn model_identifier(&self) -> &'static str {
        self.inner.model_identifier()
    }

    /// Whether the FMU exists in FMI 2.0 (every FMU exists in FMI 3.0).
    pub fn has_fmi2(&self) -> bool {
        self.inner.fmi2.is_some()
    }

    /// The FMI 3.0 variable (scalar or whole array) whose `valueReference` is `vr`.
    pub fn fmi3_variable(&self, vr: u32) -> Option<&'static Fmi3Variable> {
        self.inner.fmi3_variable(vr)
    }
}

/// Declares the accessor of one FMU's description: fmukit builds it when the
/// FMU is first described, from the table of its model.
macro_rules! description {
    ($(#[$doc:meta])* $accessor:ident, $model:ty, $index:literal) => {
        $(#[$doc])*
        pub fn $accessor() -> &'static Description {
            static DESCRIPTION: std::sync::OnceLock<Description> = std::sync::OnceLock::new();
            DESCRIPTION.get_or_init(|| {
                crate::FMUKIT_FMUS[$index].description().unwrap_or_else(|e| panic!("{e}"));
                let inner = fmukit::description::registered::<$model>().unwrap_or_else(|e| panic!("{e}"));
                Description::of(inner)
            })
        }
    };
}

description!(
    /// `Helicopter.fmu`: plant and controller in one (the paper's configuration).
    helicopter,
    crate::models::Helicopter,
    0
);
description!(
    /// `HelicopterPlant.fmu`: the open-loop plant alone.
    plant,
    crate::models::HelicopterPlant,
    1
);
description!(
    /// `HelicopterController.fmu`: the digital controller alone.
    controller,
    crate::models::HelicopterController,
    2
);
description!(
    /// `Turbulence.fmu`: Dryden gusts.
    turbulence,
    crate::models::TurbulenceFmu,
    3
);
description!(
    /// `HelicopterControllerSE.fmu` (FMI 3.0 only): the digital controller as a
    /// Scheduled Execution partition.
    controller_se,
    crate::models::HelicopterControllerSE,
    4
);
