//! The FMUs of a product: each a [`Model`] with its description, found by the
//! identity the importer passes to `fmi2Instantiate` (GUID) or
//! `fmi3Instantiate*` (instantiation token). The product (`crate::models`)
//! builds one [`Registry`] and `lib.rs` hands it to both ABIs, so the ABIs
//! never name a model.

use super::component::AnyInstance;
use super::instance::{Instance, Options};
use super::logging::Logger;
use super::model::Model;
use super::Edition;
use crate::description::Description;

/// One FMU: its description and how to make an instance of it.
#[derive(Clone, Copy)]
pub struct Entry {
    description: fn() -> &'static Description,
    instantiate: fn(Logger, Options) -> Box<dyn AnyInstance>,
}

impl Entry {
    pub const fn of<M: Model>() -> Entry {
        Entry {
            description: M::description,
            instantiate: |logger, options| Box::new(Instance::<M>::new(logger, options)),
        }
    }

    pub fn description(&self) -> &'static Description {
        (self.description)()
    }

    pub fn instantiate(&self, logger: Logger, options: Options) -> Box<dyn AnyInstance> {
        (self.instantiate)(logger, options)
    }
}

/// Every FMU of a product, in packaging order.
pub type Registry = &'static [Entry];

/// The identity of `description` in `edition`: the GUID (FMI 2.0) or the
/// instantiation token (FMI 3.0) of its modelDescription.xml.
pub fn identity(description: &Description, edition: Edition) -> &'static str {
    match edition {
        Edition::Fmi2 => description.guid,
        Edition::Fmi3 => description.fmi3.instantiation_token,
    }
}

/// Whether `description`'s FMU exists in `edition` (some exist in FMI 3.0 only).
pub fn offers(description: &Description, edition: Edition) -> bool {
    edition == Edition::Fmi3 || description.has_fmi2()
}

/// The FMUs of `registry` that exist in `edition`.
pub fn in_edition(registry: Registry, edition: Edition) -> impl Iterator<Item = Entry> {
    registry.iter().copied().filter(move |entry| offers(entry.description(), edition))
}

/// The FMU whose identity in `edition` is `identity`.
pub fn find(registry: Registry, edition: Edition, wanted: &str) -> Option<Entry> {
    in_edition(registry, edition).find(|entry| identity(entry.description(), edition) == wanted)
}

/// `"Helicopter {…}, …"`: what a refused identity is compared with.
pub fn identities(registry: Registry, edition: Edition) -> String {
    let list: Vec<String> = in_edition(registry, edition)
        .map(|e| format!("{} {}", e.description().model_identifier(), identity(e.description(), edition)))
        .collect();
    list.join(", ")
}
