//! One FMU instance as safe Rust: the state machines of FMI 2.0 (Co-Simulation,
//! §4.2.4; Model Exchange, §3.2.3) and FMI 3.0 (§2.3, §3.2, §4.2, §5.2)
//! around a [`Model`], written once for every model and both editions. The C
//! ABIs ([`crate::abi`]) convert pointers and call these methods through
//! [`crate::component::AnyInstance`]; every method checks the state first,
//! and a refused call changes nothing.
//!
//! Functions are named by their FMI 2.0 name without the prefix
//! (`"DoStep"`); messages spell them in the instance's edition
//! ([`crate::Edition::function`]).

pub mod allowed;
mod derivatives;
mod exchange;
mod scheduled;
mod state;
mod stepping;
mod values;

pub use exchange::EventInfo;
pub use scheduled::{Activation, IntervalQualifier};
pub use state::{SavedState, StateHandle, StateStore};
pub use stepping::StepOutcome;
pub use values::{ElementRef, Family};

/// The number of elements of `variable` (1 for a scalar), its extents
/// from the current values of the structural parameters.
pub fn extent<M: Model>(
    model: &mut M,
    description: &Description<M::Binding>,
    variable: &Variable<M::Binding>,
) -> Result<usize, String> {
    if !variable.is_array() {
        return Ok(1);
    }
    values::extent_of(model, description, variable).map_err(|e| e.message)
}

use crate::description::Description;
use crate::logging::Logger;
use crate::model::{Context, Model, Value};
use crate::slots::{Capabilities, CoSimulationSlot};
use crate::variables::{Causality, Start, ValueType, Variable};
use crate::{Edition, Status};

/// Which interface an instance was instantiated for (`fmi2Type`; FMI 3.0's
/// three `fmi3Instantiate*` functions).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
    /// FMI 3.0 only: the importer activates model partitions at clock ticks.
    ScheduledExecution,
}

impl Interface {
    pub fn name(self) -> &'static str {
        match self {
            Interface::ModelExchange => "Model Exchange",
            Interface::CoSimulation => "Co-Simulation",
            Interface::ScheduledExecution => "Scheduled Execution",
        }
    }
}

/// How an importer instantiated an FMU: interface, edition and, for FMI 3.0
/// Co-Simulation, the modes it asked for (`fmi3InstantiateCoSimulation`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Options {
    pub interface: Interface,
    pub edition: Edition,
    /// FMI 3.0 Co-Simulation `eventModeUsed`: the instance passes through event
    /// mode after initialization and may be sent there between steps.
    pub event_mode_used: bool,
    /// FMI 3.0 Co-Simulation `earlyReturnAllowed`: `fmi3DoStep` may stop early.
    pub early_return_allowed: bool,
}

impl Options {
    /// An FMI 2.0 instance of `interface`.
    pub fn fmi2(interface: Interface) -> Options {
        Options { interface, edition: Edition::Fmi2, event_mode_used: false, early_return_allowed: false }
    }

    /// Whether an instance made this way can be in `phase`.
    pub fn can_be_in(&self, phase: Phase) -> bool {
        match phase {
            Phase::ContinuousTimeMode => self.interface == Interface::ModelExchange,
            // Scheduled Execution's Clock Activation Mode is the core's StepComplete.
            Phase::StepComplete => self.interface != Interface::ModelExchange,
            Phase::EventMode => self.interface == Interface::ModelExchange || self.event_mode_used,
            Phase::ConfigurationMode | Phase::ReconfigurationMode => self.edition == Edition::Fmi3,
            _ => true,
        }
    }

    /// The name of `phase` as this edition's standard spells it.
    pub fn phase_name(&self, phase: Phase) -> &'static str {
        match (phase, self.edition) {
            (Phase::StepComplete, _) if self.interface == Interface::ScheduledExecution => "clock activation mode",
            (Phase::StepComplete, Edition::Fmi3) => "step mode",
            _ => phase.name(),
        }
    }
}

/// The states an instance can be in (both editions). Co-Simulation uses
/// `StepComplete` (the standard's `stepInProgress`, `stepFailed` and
/// `stepCanceled` never occur: steps are synchronous and a refused step leaves
/// the instance in `stepComplete`); Model Exchange uses `EventMode` and
/// `ContinuousTimeMode`. FMI 3.0 calls `StepComplete` Step Mode (Clock
/// Activation Mode in Scheduled Execution), and its Co-Simulation uses
/// `EventMode` too when the importer asked for event mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    /// FMI 3.0: setting structural parameters before initialization.
    ConfigurationMode,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    /// FMI 3.0: setting tunable structural parameters after initialization.
    ReconfigurationMode,
    Terminated,
}

impl Phase {
    pub const ALL: [Phase; 8] = [
        Phase::Instantiated,
        Phase::ConfigurationMode,
        Phase::InitializationMode,
        Phase::EventMode,
        Phase::ContinuousTimeMode,
        Phase::StepComplete,
        Phase::ReconfigurationMode,
        Phase::Terminated,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Phase::Instantiated => "instantiated",
            Phase::ConfigurationMode => "configuration mode",
            Phase::InitializationMode => "initialization mode",
            Phase::EventMode => "event mode",
            Phase::ContinuousTimeMode => "continuous-time mode",
            Phase::StepComplete => "step complete",
            Phase::ReconfigurationMode => "reconfiguration mode",
            Phase::Terminated => "terminated",
        }
    }

    /// The code of the phase inside serialized FMU states.
    pub fn code(self) -> u8 {
        match self {
            Phase::Instantiated => 1,
            Phase::InitializationMode => 2,
            Phase::StepComplete => 3,
            Phase::Terminated => 4,
            Phase::EventMode => 5,
            Phase::ContinuousTimeMode => 6,
            Phase::ConfigurationMode => 7,
            Phase::ReconfigurationMode => 8,
        }
    }

    pub fn from_code(code: u8) -> Option<Phase> {
        Phase::ALL.into_iter().find(|p| p.code() == code)
    }

    /// Whether the model runs (after initialization).
    pub fn is_running(self) -> bool {
        matches!(
            self,
            Phase::EventMode
                | Phase::ContinuousTimeMode
                | Phase::StepComplete
                | Phase::ReconfigurationMode
                | Phase::Terminated
        )
    }
}

/// A refused or failed call: the status to return and the message to log.
#[derive(Debug, Clone, PartialEq)]
pub struct CallError {
    pub status: Status,
    pub message: String,
}

impl CallError {
    pub fn error(message: impl Into<String>) -> Self {
        CallError { status: Status::Error, message: message.into() }
    }
}

impl From<String> for CallError {
    fn from(message: String) -> Self {
        CallError::error(message)
    }
}

pub type CallResult<T = ()> = Result<T, CallError>;

/// One instance of the model `M` offering the capabilities `C`.
pub struct Instance<M: Model, C: Capabilities<M>> {
    pub logger: Logger,
    pub(crate) options: Options,
    pub(crate) phase: Phase,
    /// Where Reconfiguration Mode returns to.
    pub(crate) reconfigured_from: Phase,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    /// The model time: fmukit's (the start time, each step's end, the importer's `fmi*SetTime`).
    pub(crate) time: f64,
    pub(crate) description: &'static Description<M::Binding>,
    pub(crate) model: M,
    /// fmukit's own stepping state, when it steps the model (Co-Simulation by its solver).
    pub(crate) solver: <C::Cs as CoSimulationSlot<M>>::State,
    pub(crate) states: StateStore<SavedState<M, C>>,
    /// What the model needs to be made again (`fmi*Reset`).
    pub(crate) resources: Option<std::path::PathBuf>,
    pub(crate) instance_name: String,
    /// The strings and binaries the last `fmi*GetString` / `fmi3GetBinary` returned
    /// (valid until the next such call, as FMI 3.0 §2.2.6.1 allows).
    pub(crate) returned_strings: Vec<std::ffi::CString>,
    pub(crate) returned_binaries: Vec<Vec<u8>>,
    /// Scheduled Execution: the last activation of each clock.
    pub(crate) activations: Vec<scheduled::Activation>,
    /// The constant clocks whose interval `fmi3GetIntervalDecimal` reported
    /// (qualified Changed once, then Unchanged) since instantiation or reset.
    pub(crate) reported_intervals: Vec<u32>,
    /// The last step ended because the model asked to end the simulation
    /// (FMI 2.0 `fmi2GetBooleanStatus(fmi2Terminated)` after `fmi2Discard`).
    pub(crate) simulation_ended: bool,
}

impl<M: Model, C: Capabilities<M>> Instance<M, C> {
    /// A new instance at the table's start values, or why the model refused.
    pub fn new(
        logger: Logger,
        options: Options,
        description: &'static Description<M::Binding>,
        resources: Option<std::path::PathBuf>,
        instance_name: &str,
    ) -> Result<Self, (Logger, CallError)> {
        let model = match fresh_model::<M>(description, options, resources.as_deref(), instance_name) {
            Ok(model) => model,
            Err(e) => return Err((logger, e)),
        };
        Ok(Instance {
            logger,
            options,
            phase: Phase::Instantiated,
            reconfigured_from: Phase::Instantiated,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            description,
            model,
            solver: Default::default(),
            states: StateStore::default(),
            resources,
            instance_name: instance_name.to_string(),
            returned_strings: Vec::new(),
            returned_binaries: Vec::new(),
            activations: Vec::new(),
            reported_intervals: Vec::new(),
            simulation_ended: false,
        })
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    pub fn options(&self) -> Options {
        self.options
    }

    pub fn description(&self) -> &'static Description<M::Binding> {
        self.description
    }

    /// The model (for tests and tools in the same process).
    pub fn model(&self) -> &M {
        &self.model
    }

    /// Refuses `function` (its FMI 2.0 name without the prefix) outside `phases`.
    #[inline]
    pub fn require(&self, function: &str, phases: &[Phase]) -> CallResult {
        if phases.contains(&self.phase) {
            return Ok(());
        }
        Err(self.not_allowed(function, phases))
    }

    /// Refuses a function of `interface` on an instance of another one.
    #[inline]
    pub fn require_interface(&self, function: &str, interface: Interface) -> CallResult {
        if self.options.interface == interface {
            return Ok(());
        }
        Err(self.wrong_interface(function, interface))
    }

    #[cold]
    #[inline(never)]
    pub(crate) fn wrong_interface(&self, function: &str, interface: Interface) -> CallError {
        CallError::error(format!(
            "{} is a {} function; this instance was instantiated for {}",
            self.options.edition.function(function),
            interface.name(),
            self.options.interface.name()
        ))
    }

    /// The message of a call out of order (kept off the hot path).
    #[cold]
    #[inline(never)]
    fn not_allowed(&self, function: &str, phases: &[Phase]) -> CallError {
        let options = &self.options;
        let legal: Vec<&str> =
            phases.iter().filter(|&&p| options.can_be_in(p)).map(|&p| options.phase_name(p)).collect();
        if legal.is_empty() {
            // A function of another interface only (DoStep on a Model Exchange instance).
            let other = match self.options.interface {
                Interface::ModelExchange => Interface::CoSimulation,
                Interface::CoSimulation | Interface::ScheduledExecution => Interface::ModelExchange,
            };
            return self.wrong_interface(function, other);
        }
        CallError::error(format!(
            "{} is not allowed in state \"{}\" (allowed in: {})",
            options.edition.function(function),
            options.phase_name(self.phase),
            legal.join(", ")
        ))
    }

    /// `fmi2SetupExperiment` (FMI 3.0: the arguments of
    /// `fmi3EnterInitializationMode`).
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> CallResult {
        self.require("SetupExperiment", allowed::SETUP)?;
        if !start_time.is_finite() {
            return Err(CallError::error(format!("startTime = {start_time} is not finite")));
        }
        if let Some(stop) = stop_time {
            if !stop.is_finite() || stop < start_time {
                return Err(CallError::error(format!(
                    "stopTime = {stop} must be finite and >= startTime = {start_time}"
                )));
            }
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        self.logger.log(Status::Ok, || format!("startTime = {start_time}, stopTime = {stop_time:?}"));
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.require("EnterInitializationMode", allowed::ENTER_INITIALIZATION)?;
        self.model.enter_initialization_mode(self.start_time, self.stop_time)?;
        self.time = self.start_time;
        self.phase = Phase::InitializationMode;
        self.logger.log(Status::Ok, || "entered initialization mode".into());
        Ok(())
    }

    /// Ends initialization: Event Mode in Model Exchange (and Co-Simulation
    /// with event mode), Step Mode / Clock Activation Mode otherwise.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.require("ExitInitializationMode", allowed::EXIT_INITIALIZATION)?;
        self.model.exit_initialization_mode()?;
        if self.options.interface == Interface::CoSimulation {
            let sizes = self.sizes()?;
            C::Cs::initialize(&mut self.model, &mut self.solver, self.start_time, sizes)?;
        }
        self.phase = match self.options.interface {
            Interface::ModelExchange => Phase::EventMode,
            Interface::CoSimulation if self.options.event_mode_used => Phase::EventMode,
            Interface::CoSimulation | Interface::ScheduledExecution => Phase::StepComplete,
        };
        let summary = self.model.summary();
        self.logger.log(Status::Ok, || {
            if summary.is_empty() {
                "initialized".into()
            } else {
                format!("initialized: {summary}")
            }
        });
        for warning in self.model.warnings() {
            self.logger.log(Status::Warning, || {
                format!("{}: {warning}", self.options.edition.function("ExitInitializationMode"))
            });
        }
        Ok(())
    }

    pub fn terminate(&mut self) -> CallResult {
        self.require("Terminate", allowed::TERMINATE)?;
        self.phase = Phase::Terminated;
        self.logger.log(Status::Ok, || "terminated".into());
        Ok(())
    }

    /// `fmi2Reset` / `fmi3Reset`: back to `instantiated` with every start value.
    pub fn reset(&mut self) -> CallResult {
        self.require("Reset", allowed::ANY)?;
        let model = fresh_model::<M>(self.description, self.options, self.resources.as_deref(), &self.instance_name)?;
        let previous = std::mem::replace(&mut self.model, model);
        self.model.reset_from(previous);
        self.phase = Phase::Instantiated;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.solver = Default::default();
        self.activations.clear();
        self.reported_intervals.clear();
        self.simulation_ended = false;
        self.logger.log(Status::Ok, || "reset to the start values".into());
        Ok(())
    }

    /// The model time.
    #[inline]
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Whether the last step ended because the model asked to end the simulation.
    pub fn simulation_ended(&self) -> bool {
        self.simulation_ended
    }

    /// FMI 3.0 `fmi3EnterConfigurationMode`: from Instantiated into
    /// Configuration Mode, or (tunable structural parameters) from Step Mode,
    /// Event Mode or Clock Activation Mode into Reconfiguration Mode.
    pub fn enter_configuration_mode(&mut self) -> CallResult {
        let table = &self.description.variables;
        let structural: Vec<&Variable<M::Binding>> =
            table.all().iter().filter(|v| v.causality == Causality::StructuralParameter).collect();
        if structural.is_empty() {
            return Err(CallError::error(
                "fmi3EnterConfigurationMode: this FMU has no structural parameters (FMI 3.0 §2.3.4: it must not be called)",
            ));
        }
        match self.phase {
            Phase::Instantiated => {
                self.phase = Phase::ConfigurationMode;
                Ok(())
            }
            Phase::StepComplete | Phase::EventMode => {
                if !structural.iter().any(|v| v.variability == crate::Variability::Tunable) {
                    return Err(CallError::error(
                        "fmi3EnterConfigurationMode: no structural parameter is tunable, so there is no Reconfiguration Mode (FMI 3.0 §2.3.11)",
                    ));
                }
                self.reconfigured_from = self.phase;
                self.phase = Phase::ReconfigurationMode;
                Ok(())
            }
            _ => self.require("EnterConfigurationMode", &[Phase::Instantiated, Phase::StepComplete, Phase::EventMode]),
        }
    }

    /// FMI 3.0 `fmi3ExitConfigurationMode`.
    pub fn exit_configuration_mode(&mut self) -> CallResult {
        self.require("ExitConfigurationMode", &[Phase::ConfigurationMode, Phase::ReconfigurationMode])?;
        self.model.exit_configuration_mode()?;
        if self.phase == Phase::ReconfigurationMode && self.options.interface == Interface::CoSimulation {
            // The arrays resize as Reconfiguration Mode ends (FMI 3.0.2 §2.3.7): so do
            // the solver's states and event indicators, sized at initialization.
            let sizes = self.sizes()?;
            C::Cs::reconfigured(&mut self.model, &mut self.solver, sizes)?;
        }
        self.phase = match self.phase {
            Phase::ConfigurationMode => Phase::Instantiated,
            _ => self.reconfigured_from,
        };
        Ok(())
    }
}

/// A new model with every start value of the table applied.
fn fresh_model<M: Model>(
    description: &'static Description<M::Binding>,
    options: Options,
    resources: Option<&std::path::Path>,
    instance_name: &str,
) -> CallResult<M> {
    let context = Context { resources, instance_name, interface: options.interface, edition: options.edition };
    let mut model = M::default();
    model.instantiated(&context)?;
    apply_start_values(&mut model, description)?;
    Ok(model)
}

/// Applies the start value of every variable the model stores: parameters,
/// inputs, `initial = exact` / `approx` variables, constants; arrays element
/// by element (their extents from the structural parameters just applied).
pub(crate) fn apply_start_values<M: Model>(model: &mut M, description: &Description<M::Binding>) -> CallResult {
    let table = &description.variables;
    for variable in table.all() {
        if variable.causality == Causality::Independent || variable.value_type == ValueType::Clock {
            continue;
        }
        let starts: Vec<Start> =
            if variable.is_array() { variable.array_start.clone() } else { variable.start.into_iter().collect() };
        if starts.is_empty() {
            continue;
        }
        let elements = if variable.is_array() { values::extent_of(model, description, variable)? } else { 1 };
        for element in 0..elements {
            let start = if starts.len() == 1 { starts[0] } else { starts.get(element).copied().unwrap_or(starts[0]) };
            let value = start_to_value(variable.value_type, start);
            model.set(variable, element, value).map_err(|e| {
                CallError::error(format!(
                    "the model refuses the start value of {} from its own table: {e}",
                    variable.name
                ))
            })?;
        }
    }
    Ok(())
}

/// A start value as the value of its variable's type.
pub(crate) fn start_to_value(value_type: ValueType, start: Start) -> Value<'static> {
    let int = |n: i128| n;
    let integer = match start {
        Start::Integer(n) => Some(int(n.into())),
        Start::Int64(n) => Some(int(n.into())),
        Start::UInt64(n) => Some(int(n.into())),
        _ => None,
    };
    match (value_type, start) {
        (ValueType::Real, Start::Real(x)) => Value::Real(x),
        (ValueType::Float32, Start::Float32(x)) => Value::Float32(x),
        (ValueType::Float32, Start::Real(x)) => Value::Float32(x as f32),
        (ValueType::Boolean, Start::Boolean(b)) => Value::Boolean(b),
        (ValueType::String, Start::String(s)) => Value::String(s),
        (ValueType::Binary, Start::Binary(b)) => Value::Binary(b),
        (ty, _) => {
            // The checks made the integer fit its type.
            let n = integer.unwrap_or(0);
            match ty {
                ValueType::Int8 => Value::Int8(n as i8),
                ValueType::UInt8 => Value::UInt8(n as u8),
                ValueType::Int16 => Value::Int16(n as i16),
                ValueType::UInt16 => Value::UInt16(n as u16),
                ValueType::UInt32 => Value::UInt32(n as u32),
                ValueType::Int64 => Value::Int64(n as i64),
                ValueType::UInt64 => Value::UInt64(n as u64),
                _ => Value::Integer(n as i32),
            }
        }
    }
}
