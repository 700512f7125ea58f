//! # fmukit: your Rust model as an FMU, FMI 2.0 and FMI 3.0
//!
//! fmukit turns a Rust model into Functional Mock-up Units (FMI 2.0 and FMI
//! 3.0; Co-Simulation, Model Exchange, Scheduled Execution) that importers
//! such as fmpy, fmusim, rust-fmi or libcosim load: you write the model —
//! its variables in one table, and the traits of what it offers — and fmukit
//! provides everything an FMU needs around it:
//!
//! - both C APIs, all 44 `fmi2*` and 75 `fmi3*` functions, with one line in
//!   your crate ([`export_fmus!`]); every pointer checked, panics caught at
//!   the boundary ([`abi::c_abi`]), a refused call changing nothing;
//! - the state machines of both editions as declarative tables
//!   ([`instance::allowed`]), checked before your model sees a call;
//! - both `modelDescription.xml` editions, their GUID and instantiation token
//!   ([`description`]), generated from the same table the runtime dispatches
//!   on, checked for consistency when the FMU is registered ([`checks`]);
//! - every FMI 3.0 type (Float32/64, Int8…UInt64, Boolean, String, Binary,
//!   Enumeration, Clock), arrays (fixed, or sized by structural parameters),
//!   units in SI base-unit exponents ([`variables`]);
//! - FMU states in a portable, versioned, checksummed layout ([`codec`]);
//! - Co-Simulation by your own stepping or by fmukit's fixed-step solver
//!   over your Model Exchange ([`solver`]), with state and time events;
//! - exact directional and adjoint derivatives from your Jacobian entries.
//!
//! Packaging into `.fmu` archives for every platform is `fmukit-build`'s;
//! the conformance harness your tests run on your FMUs is `fmukit-conformance`'s.
//!
//! Not offered: FMI 1.0; intermediate update (`providesIntermediateUpdate` is
//! false); output derivatives and input interpolation; the clock-update and
//! preemption callbacks of Scheduled Execution, clock shifts and fractional
//! intervals, clocks in Model Exchange and Co-Simulation; step events. The
//! guide *Export your own model* (`docs/EXPORTER.md` in fmukit's repository)
//! goes through the table, events, clocks, FMU states, derivatives, packaging
//! and conformance with the Reference FMUs' models written on fmukit.
//!
//! ## A model in a page
//!
//! The Dahlquist test equation `der(x) = -k x`, with Model Exchange,
//! Co-Simulation by forward Euler and FMU states (the Reference FMUs'
//! `Dahlquist`, as `reference/dahlquist` of fmukit's repository has it):
//!
//! ```
//! use fmukit::prelude::*;
//!
//! #[derive(Clone, Copy, PartialEq, Eq, Debug)]
//! pub enum V {
//!     Time,
//!     X,
//!     DerX,
//!     K,
//! }
//!
//! static INFO: ModelInfo<V> = ModelInfo::new("Dahlquist", "This model implements the Dahlquist test equation", |t| {
//!     t.time(V::Time);
//!     t.state_output("x", 1.0, V::X).with_description("the only state");
//!     t.derivative(1, "der(x)", V::DerX);
//!     t.parameter("k", ValueType::Real, Start::Real(1.0), V::K);
//! })
//! .with_default_experiment(0.0, 10.0, 0.1);
//!
//! #[derive(Clone, Debug, Default)]
//! pub struct Dahlquist {
//!     x: f64,
//!     k: f64,
//! }
//!
//! impl Model for Dahlquist {
//!     type Binding = V;
//!     const INFO: &'static ModelInfo<V> = &INFO;
//!     fn get(&mut self, v: &Variable<V>, _: usize) -> ModelResult<Value<'_>> {
//!         Ok(Value::Real(match v.binding {
//!             V::X => self.x,
//!             V::DerX => -self.k * self.x,
//!             V::K => self.k,
//!             V::Time => unreachable!("fmukit answers the time"),
//!         }))
//!     }
//!     fn set(&mut self, v: &Variable<V>, _: usize, value: Value<'_>) -> ModelResult {
//!         match (v.binding, value) {
//!             (V::X, Value::Real(x)) => self.x = x,
//!             (V::K, Value::Real(k)) => self.k = k,
//!             _ => return Err(format!("{} cannot be set", v.name)),
//!         }
//!         Ok(())
//!     }
//! }
//!
//! impl ModelExchange for Dahlquist {}
//!
//! fmukit::snapshot_fields!(Dahlquist { x, k });
//!
//! // In the model's cdylib crate, the one export line:
//! // fmukit::export_fmus!(fmu::<Dahlquist>().model_exchange().co_simulation_by_solver(0.1).fmu_states().build());
//! static DAHLQUIST: Fmu = fmu::<Dahlquist>().model_exchange().co_simulation_by_solver(0.1).fmu_states().build();
//! # let fmus: &'static [Fmu] = Box::leak(Box::new([DAHLQUIST]));
//! # Registry::new(fmus).check().unwrap();
//! ```

pub mod abi;
pub mod arrays;
pub mod checks;
pub mod codec;
pub mod component;
pub mod description;
mod export;
pub mod instance;
pub mod logging;
pub mod model;
pub mod registry;
pub mod slots;
pub mod solver;
pub mod variables;
pub mod xml2;
pub mod xml3;

pub use description::{CoSimulationAttributes, Description, Interfaces};
pub use export::Export;
pub use instance::{CallError, CallResult, Family, Interface, Options, Phase};
pub use model::{
    CoSimulation, Context, Derivatives, EventUpdate, Interval, Model, ModelExchange, ModelResult, ScheduledExecution,
    Snapshot, Value,
};
pub use registry::{fmu, DescriptionInfo, Fmu, FmuBuilder, Registry};
pub use variables::{
    Alias, Authorship, BaseUnit, Causality, ClockAttributes, DefaultExperiment, Dependencies, Dimension, DisplayUnit,
    Documentation, Editions, EnumerationItem, EnumerationType, Initial, IntervalVariability, ModelInfo, Start,
    Structure, Table, Unit, ValueType, Variability, Variable, Variables,
};

/// What a model file needs, in one `use fmukit::prelude::*;`.
pub mod prelude {
    pub use crate::codec::{Reader, Writer};
    pub use crate::model::{
        CoSimulation, Context, Derivatives, EventUpdate, Interval, Model, ModelExchange, ModelResult,
        ScheduledExecution, Snapshot, Value,
    };
    pub use crate::registry::{fmu, Fmu, Registry};
    pub use crate::variables::{
        item, Causality, ClockAttributes, Dependencies, Dimension, EnumerationItem, EnumerationType, Initial,
        IntervalVariability, ModelInfo, Start, Structure, Table, Unit, ValueType, Variability, Variable,
    };
}

/// The status every call returns; its values are those of `fmi2Status` and
/// `fmi3Status` (FMI 3.0 has no `Pending`; fmukit never returns it).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// The edition of FMI an instance was created through: it names the functions
/// in messages and picks the identity inside serialised FMU states.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Edition {
    Fmi2,
    Fmi3,
}

impl Edition {
    /// `"fmi2"` / `"fmi3"`: the prefix of the C functions.
    pub fn prefix(self) -> &'static str {
        match self {
            Edition::Fmi2 => "fmi2",
            Edition::Fmi3 => "fmi3",
        }
    }

    /// The C name of the function fmukit calls `base` (its FMI 2.0 name
    /// without the prefix), e.g. `NewDiscreteStates` → `fmi3UpdateDiscreteStates`.
    /// Only on error paths: it allocates.
    pub fn function(self, base: &str) -> String {
        let base = match (self, base) {
            (Edition::Fmi3, "NewDiscreteStates") => "UpdateDiscreteStates",
            (Edition::Fmi3, "GetDerivatives") => "GetContinuousStateDerivatives",
            (Edition::Fmi3, "GetFMUstate") => "GetFMUState",
            (Edition::Fmi3, "SetFMUstate") => "SetFMUState",
            (Edition::Fmi3, "SerializeFMUstate") => "SerializeFMUState",
            (Edition::Fmi3, "DeSerializeFMUstate") => "DeserializeFMUState",
            (Edition::Fmi3, "SetupExperiment") => "EnterInitializationMode",
            (_, base) => base,
        };
        format!("{}{base}", self.prefix())
    }
}
