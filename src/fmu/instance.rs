//! One FMU instance as safe Rust: the state machines of FMI 2.0 (Co-Simulation,
//! section 4.2.4; Model Exchange, section 3.2.3) and FMI 3.0 (sections 3.2,
//! 4.2) around a [`Model`], written once for every model and both editions.
//! The C ABIs (`fmi2/exports.rs`, `fmi3/exports.rs`) convert pointers and call
//! these methods through [`super::component::AnyInstance`]; every method
//! checks the state first, and a refused call changes nothing.
//!
//! Functions are named by their FMI 2.0 name without the prefix
//! (`"DoStep"`); messages spell them in the instance's edition
//! ([`super::Edition::function`]).

use super::logging::Logger;
use super::model::{Model, Value};
use super::state::{SavedState, StateStore};
use super::{Edition, Status};
use crate::control::discretize::same_step;
use crate::description::{Causality, Initial};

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
    /// FMI 3.0 Co-Simulation `earlyReturnAllowed`: `fmi3DoStep` may stop at a
    /// controller or noise sample inside the step.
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
/// `ContinuousTimeMode`. FMI 3.0 calls `StepComplete` Step Mode, and its
/// Co-Simulation uses `EventMode` too when the importer asked for event mode.
/// After an error the instance stays usable (lenient, and allowed by the standard).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    Terminated,
}

impl Phase {
    pub const ALL: [Phase; 6] = [
        Phase::Instantiated,
        Phase::InitializationMode,
        Phase::EventMode,
        Phase::ContinuousTimeMode,
        Phase::StepComplete,
        Phase::Terminated,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Phase::Instantiated => "instantiated",
            Phase::InitializationMode => "initialization mode",
            Phase::EventMode => "event mode",
            Phase::ContinuousTimeMode => "continuous-time mode",
            Phase::StepComplete => "step complete",
            Phase::Terminated => "terminated",
        }
    }

    pub fn code(self) -> u8 {
        match self {
            Phase::Instantiated => 1,
            Phase::InitializationMode => 2,
            Phase::StepComplete => 3,
            Phase::Terminated => 4,
            Phase::EventMode => 5,
            Phase::ContinuousTimeMode => 6,
        }
    }

    pub fn from_code(code: u8) -> Option<Phase> {
        Phase::ALL.into_iter().find(|p| p.code() == code)
    }

    /// Whether the model runs (outputs and states exist): after initialization.
    pub fn is_running(self) -> bool {
        matches!(self, Phase::EventMode | Phase::ContinuousTimeMode | Phase::StepComplete | Phase::Terminated)
    }
}

/// The phases in which a call is legal: the state tables of FMI 2.0
/// (section 3.2.3 for Model Exchange, 4.2.4 for Co-Simulation) and FMI 3.0
/// (sections 3.2 and 4.2), as one declarative table. An instance never reaches
/// a phase its options exclude ([`Options::can_be_in`]: no `ContinuousTimeMode`
/// in Co-Simulation, no `StepComplete` in Model Exchange, `EventMode` in
/// Co-Simulation only for FMI 3.0 with event mode), so the union serves every
/// kind; functions of one interface only are also refused, with their own
/// message, on an instance of the other.
pub mod allowed {
    use super::Phase::{self, *};
    pub const ANY: &[Phase] =
        &[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, StepComplete, Terminated];
    pub const SETUP: &[Phase] = &[Instantiated];
    pub const ENTER_INITIALIZATION: &[Phase] = &[Instantiated];
    pub const EXIT_INITIALIZATION: &[Phase] = &[InitializationMode];
    pub const TERMINATE: &[Phase] = &[EventMode, ContinuousTimeMode, StepComplete];
    pub const GET: &[Phase] = &[InitializationMode, EventMode, ContinuousTimeMode, StepComplete, Terminated];
    pub const SET_REAL: &[Phase] = &[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, StepComplete];
    /// Integer and Boolean: not in continuous-time mode (no discrete inputs may change there).
    pub const SET_DISCRETE: &[Phase] = &[Instantiated, InitializationMode, EventMode, StepComplete];
    /// FMI 3.0, every type: continuous-time mode lists fmi3Set{VariableType}
    /// for continuous inputs and states, checked per variable (so a call with
    /// no variable is legal there whatever its type).
    pub const SET_FMI3: &[Phase] = SET_REAL;
    pub const DIRECTIONAL_DERIVATIVE: &[Phase] =
        &[InitializationMode, EventMode, ContinuousTimeMode, StepComplete, Terminated];
    // Co-Simulation.
    pub const DO_STEP: &[Phase] = &[StepComplete];
    pub const STATUS: &[Phase] = &[StepComplete, Terminated];
    pub const INPUT_DERIVATIVES: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
    pub const OUTPUT_DERIVATIVES: &[Phase] = &[StepComplete, Terminated];
    // Model Exchange (the table of FMI 2.0, section 3.2.3; the same masks as the
    // Reference FMUs' fmi2Functions.c). Which variables may be set where is
    // checked per variable (`values.rs`): parameters (all fixed) only before
    // fmi2ExitInitializationMode; in event and continuous-time mode inputs only,
    // and in continuous-time mode Real ones only (SET_DISCRETE has no
    // ContinuousTimeMode; every input of these FMUs is a continuous Real).
    pub const ENTER_EVENT_MODE: &[Phase] = &[EventMode, ContinuousTimeMode];
    /// FMI 3.0 Model Exchange: only Continuous-Time Mode lists fmi3EnterEventMode
    /// (§3.2.1); Event Mode does not (§2.3.5), unlike FMI 2.0's table.
    pub const ENTER_EVENT_MODE_FMI3: &[Phase] = &[ContinuousTimeMode];
    // FMI 3.0 Co-Simulation with event mode (section 4.2): from Step Mode into
    // Event Mode and back.
    pub const ENTER_EVENT_MODE_CS: &[Phase] = &[StepComplete];
    pub const ENTER_STEP_MODE: &[Phase] = &[EventMode];
    pub const UPDATE_DISCRETE_STATES: &[Phase] = &[EventMode];
    /// Scheduled Execution (FMI 3.0, section 5.2): in Clock Activation Mode.
    pub const ACTIVATE_MODEL_PARTITION: &[Phase] = &[StepComplete];
    /// `fmi3EvaluateDiscreteStates`: only Event Mode lists it (FMI 3.0 §2.3.5),
    /// where, without `providesEvaluateDiscreteStates`, the "function is ignored".
    pub const EVALUATE_DISCRETE_STATES: &[Phase] = &[EventMode];
    pub const NEW_DISCRETE_STATES: &[Phase] = &[EventMode];
    pub const ENTER_CONTINUOUS_TIME_MODE: &[Phase] = &[EventMode];
    pub const COMPLETED_INTEGRATOR_STEP: &[Phase] = &[ContinuousTimeMode];
    /// FMI 2.0 (section 3.2.3) lists fmi2SetTime in Event Mode too (condition
    /// 8), as the Reference FMUs' fmi2Functions.c accepts it.
    pub const SET_TIME: &[Phase] = &[EventMode, ContinuousTimeMode];
    /// FMI 3.0 (§3.2.1): Continuous-Time Mode only.
    pub const SET_TIME_FMI3: &[Phase] = &[ContinuousTimeMode];
    pub const SET_CONTINUOUS_STATES: &[Phase] = &[ContinuousTimeMode];
    pub const GET_CONTINUOUS_STATES: &[Phase] = &[InitializationMode, EventMode, ContinuousTimeMode, Terminated];
    pub const GET_EVENT_INDICATORS: &[Phase] = GET_CONTINUOUS_STATES;
    pub const GET_DERIVATIVES: &[Phase] = &[EventMode, ContinuousTimeMode, Terminated];
    /// FMI 3.0 (section 3.2) also lists Initialization Mode (the model starts there on demand).
    pub const GET_DERIVATIVES_FMI3: &[Phase] = GET_CONTINUOUS_STATES;
    pub const GET_NOMINALS: &[Phase] = &[Instantiated, EventMode, ContinuousTimeMode, Terminated];
    /// FMI 3.0 (section 3.2): Initialization Mode, super state Initialized, Terminated.
    pub const GET_NOMINALS_FMI3: &[Phase] = &[InitializationMode, EventMode, ContinuousTimeMode, Terminated];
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

/// Relative tolerance for `currentCommunicationPoint` against the FMU's time:
/// importers compute communication points as `n·h` (docs/IMPORTERS.md).
pub const TIME_TOLERANCE: f64 = 1e-9;

#[cold]
fn bad_step_arguments(current: f64, h: f64) -> CallError {
    if !(h > 0.0 && h < f64::INFINITY) {
        CallError::error(format!("communicationStepSize = {h} must be finite and > 0"))
    } else {
        CallError::error(format!("currentCommunicationPoint = {current} is not finite"))
    }
}

#[cold]
fn unrepresentable_step_end(current: f64, h: f64) -> CallError {
    CallError::error(format!(
        "currentCommunicationPoint + communicationStepSize = {current:e} + {h:e} is not representable as a double"
    ))
}

#[cold]
fn after_stop_time(end: f64, stop: f64) -> CallError {
    CallError::error(format!("the step would end at {end}, after stopTime = {stop}"))
}

#[cold]
fn not_current_time(current: f64, now: f64, edition: Edition) -> CallError {
    CallError::error(format!(
        "currentCommunicationPoint = {current} is not the FMU's current time {now} (steps must be consecutive; use {} to go back)",
        edition.function("SetFMUstate")
    ))
}

/// What `fmi3DoStep` reports besides its status (FMI 3.0, section 4.2.1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepOutcome {
    /// The step stopped at a sample (`earlyReturn`) and, with event mode, the
    /// importer may enter event mode there (`eventHandlingNeeded`).
    pub early_return: bool,
    pub event_handling_needed: bool,
    /// The time the FMU reached: the end of the step, or the sample it stopped at.
    pub last_successful_time: f64,
}

/// One instance of the model `M`.
pub struct Instance<M: Model> {
    pub logger: Logger,
    pub(super) options: Options,
    pub(super) phase: Phase,
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    /// Parameters as set so far (start values of the variable table at first).
    pub(super) parameters: M::Parameters,
    /// Inputs as set so far.
    pub(super) inputs: M::Inputs,
    /// Built at the first need in initialization mode; dropped when a parameter changes.
    pub(super) model: Option<M>,
    /// The model dropped last (by `fmi2Reset`, a new start time or a changed
    /// parameter), kept only for [`Model::start_after`] to reuse its designs:
    /// nothing of it is visible through the API.
    pub(super) retired: Option<M>,
    /// The FMU states handed out by `fmi2GetFMUstate` / `fmi2DeSerializeFMUstate`
    /// (FMI 3.0: `fmi3GetFMUState` / `fmi3DeserializeFMUState`).
    pub(super) states: StateStore<SavedState<M>>,
    /// Scheduled Execution: whether `fmi3GetIntervalDecimal` has reported the
    /// clock's interval (then qualified `fmi3IntervalChanged`) since the
    /// instance was made or reset.
    pub(super) interval_reported: bool,
}

/// The parameters and inputs as the variable table's start values give them.
pub fn start_values<M: Model>() -> (M::Parameters, M::Inputs) {
    let (mut parameters, mut inputs) = M::defaults();
    for variable in M::description().variables.all() {
        let value = match variable.start {
            Some(crate::description::Start::Real(v)) => Value::Real(v),
            Some(crate::description::Start::Integer(v)) => Value::Integer(v),
            Some(crate::description::Start::Boolean(v)) => Value::Boolean(v),
            None => continue,
        };
        // The table's own start values are legal; a failure here is a table bug
        // that `tests/fmi2_abi.rs` (`start_values_come_from_the_table`) would show.
        let _ = match variable.causality {
            Causality::Parameter => M::store_parameter(&mut parameters, variable, value),
            Causality::Input => M::store_input(&mut inputs, variable, value),
            // An output's exact start value (an initial state) is set as a parameter is.
            Causality::Output if variable.initial == Some(Initial::Exact) => {
                M::store_parameter(&mut parameters, variable, value)
            }
            _ => continue,
        };
    }
    (parameters, inputs)
}

impl<M: Model> Instance<M> {
    pub fn new(logger: Logger, options: Options) -> Self {
        let (parameters, inputs) = start_values::<M>();
        Instance {
            logger,
            options,
            phase: Phase::Instantiated,
            start_time: 0.0,
            stop_time: None,
            parameters,
            inputs,
            model: None,
            retired: None,
            states: StateStore::default(),
            interval_reported: false,
        }
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// Refuses `function` (its FMI 2.0 name without the prefix) outside `phases`.
    #[inline]
    pub fn require(&self, function: &str, phases: &[Phase]) -> CallResult {
        if phases.contains(&self.phase) {
            return Ok(());
        }
        Err(self.not_allowed(function, phases))
    }

    /// Refuses a function of `interface` on an instance of the other one.
    #[inline]
    pub fn require_interface(&self, function: &str, interface: Interface) -> CallResult {
        if self.options.interface == interface {
            return Ok(());
        }
        Err(self.wrong_interface(function, interface))
    }

    #[cold]
    #[inline(never)]
    fn wrong_interface(&self, function: &str, interface: Interface) -> CallError {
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
            // A function of the other interface only (DoStep on a Model Exchange instance).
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
    /// `fmi3EnterInitializationMode`). The tolerance is accepted and unused:
    /// stepping is exact.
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
        self.retire_model();
        self.logger.log(Status::Ok, || format!("startTime = {start_time}, stopTime = {stop_time:?}"));
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.require("EnterInitializationMode", allowed::ENTER_INITIALIZATION)?;
        self.phase = Phase::InitializationMode;
        self.logger.log(Status::Ok, || "entered initialization mode".into());
        Ok(())
    }

    /// Builds the model (if not yet done) and starts: event mode in Model
    /// Exchange, step complete in Co-Simulation.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.require("ExitInitializationMode", allowed::EXIT_INITIALIZATION)?;
        self.model()?;
        self.phase = match self.options.interface {
            Interface::ModelExchange => Phase::EventMode,
            Interface::CoSimulation if self.options.event_mode_used => Phase::EventMode,
            Interface::CoSimulation | Interface::ScheduledExecution => Phase::StepComplete,
        };
        self.logger.log(Status::Ok, || format!("initialized: {}", M::summary(&self.parameters)));
        for warning in M::warnings(&self.parameters) {
            self.logger.log(Status::Warning, || {
                format!("{}: {warning}", self.options.edition.function("ExitInitializationMode"))
            });
        }
        Ok(())
    }

    /// The running model, built from the current parameters if needed.
    pub fn model(&mut self) -> CallResult<&mut M> {
        if self.model.is_none() {
            self.model = Some(M::start_after(self.retired.as_ref(), &self.parameters, &self.inputs, self.start_time)?);
        }
        // The branch above filled it.
        self.model.as_mut().ok_or_else(|| CallError::error("internal error: no model"))
    }

    /// `fmi2DoStep`: advances from `current` (equal to the FMU's time up to
    /// importer rounding) to `current + h`.
    /// Inlined into the ABI's wrapper (the per-step path).
    #[inline(always)]
    pub fn do_step(&mut self, current: f64, h: f64) -> CallResult {
        let (model, end) = self.step_end(current, h)?;
        model.step_to(end)?;
        Ok(())
    }

    /// `fmi3DoStep`: as [`Instance::do_step`], but when the importer allowed
    /// early return the step stops at the first controller or noise sample
    /// strictly inside it (the model has handled the sample there: a master
    /// exchanges values at the sample, and with event mode may enter event
    /// mode, where nothing is left to update).
    #[inline(always)]
    pub fn do_step_until_event(&mut self, current: f64, h: f64) -> CallResult<StepOutcome> {
        let options = self.options;
        let (model, end) = self.step_end(current, h)?;
        let now = model.time();
        let sample = if options.early_return_allowed {
            model.next_event_time().filter(|&t| t > now && t < end && !same_step(t, end))
        } else {
            None
        };
        model.step_to(sample.unwrap_or(end))?;
        Ok(StepOutcome {
            early_return: sample.is_some(),
            event_handling_needed: sample.is_some() && options.event_mode_used,
            last_successful_time: model.time(),
        })
    }

    /// Checks a step's arguments and the state; the running model and the end
    /// of the step. Always inlined: it is the hot path of both editions' step
    /// (a call and a second model lookup cost ~45 instructions per step).
    #[inline(always)]
    fn step_end(&mut self, current: f64, h: f64) -> CallResult<(&mut M, f64)> {
        self.require("DoStep", allowed::DO_STEP)?;
        if self.options.interface == Interface::ScheduledExecution {
            return Err(self.wrong_interface("DoStep", Interface::CoSimulation));
        }
        // `h > 0.0` is false for NaN.
        if !(h > 0.0 && h < f64::INFINITY && current.is_finite()) {
            return Err(bad_step_arguments(current, h));
        }
        let stop_time = self.stop_time;
        let edition = self.options.edition;
        let model = self.running_model()?;
        let now = model.time();
        if (current - now).abs() > TIME_TOLERANCE * (now.abs() + h) {
            return Err(not_current_time(current, now, edition));
        }
        let end = current + h;
        if end == f64::INFINITY {
            return Err(unrepresentable_step_end(current, h));
        }
        if let Some(stop) = stop_time {
            if end > stop && !same_step(end, stop) {
                return Err(after_stop_time(end, stop));
            }
        }
        Ok((model, end))
    }

    /// The running model; after initialization it exists (built on leaving
    /// initialization mode), so the hot calls skip the building path.
    #[inline]
    pub(super) fn running_model(&mut self) -> CallResult<&mut M> {
        match self.model {
            Some(ref mut model) => Ok(model),
            None => self.model(),
        }
    }

    /// Drops the running model (the next need builds it anew), keeping it
    /// for [`Model::start_after`].
    pub(super) fn retire_model(&mut self) {
        if let Some(model) = self.model.take() {
            self.retired = Some(model);
        }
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
        self.phase = Phase::Instantiated;
        self.start_time = 0.0;
        self.stop_time = None;
        (self.parameters, self.inputs) = start_values::<M>();
        self.retire_model();
        self.interval_reported = false;
        self.logger.log(Status::Ok, || "reset to the start values".into());
        Ok(())
    }

    /// The time of the model (or the start time before it runs).
    pub fn time(&self) -> f64 {
        self.model.as_ref().map_or(self.start_time, M::time)
    }
}
