//! The phases in which a call is legal: the state tables of FMI 2.0
//! (§3.2.3 for Model Exchange, §4.2.4 for Co-Simulation) and FMI 3.0 (§2.3,
//! §3.2, §4.2, §5.2), as one declarative table. An instance never reaches a
//! phase its options exclude ([`super::Options::can_be_in`]: no
//! `ContinuousTimeMode` in Co-Simulation, no `StepComplete` in Model
//! Exchange, `EventMode` in Co-Simulation only for FMI 3.0 with event mode),
//! so the union serves every kind; functions of one interface only are also
//! refused, with their own message, on an instance of another.

use super::Phase::{self, *};

pub const ANY: &[Phase] = &[
    Instantiated,
    ConfigurationMode,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    ReconfigurationMode,
    Terminated,
];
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
/// no variable is legal there whatever its type); the configuration modes
/// for structural parameters, checked per variable too.
pub const SET_FMI3: &[Phase] = &[
    Instantiated,
    ConfigurationMode,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    ReconfigurationMode,
];
pub const DIRECTIONAL_DERIVATIVE: &[Phase] =
    &[InitializationMode, EventMode, ContinuousTimeMode, StepComplete, Terminated];
// Co-Simulation.
pub const DO_STEP: &[Phase] = &[StepComplete];
pub const STATUS: &[Phase] = &[StepComplete, Terminated];
pub const INPUT_DERIVATIVES: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
pub const OUTPUT_DERIVATIVES: &[Phase] = &[StepComplete, Terminated];
// Model Exchange (the table of FMI 2.0, §3.2.3; the Reference FMUs'
// fmi2Functions.c has the same masks but for fmi2SetTime in Event Mode, which
// it allows for every FMU, and fmi2GetDerivatives and
// fmi2GetNominalsOfContinuousStates in Initialization Mode, which it refuses).
// Which variables may be set where is checked per variable (`values.rs`).
pub const ENTER_EVENT_MODE: &[Phase] = &[EventMode, ContinuousTimeMode];
/// FMI 3.0 Model Exchange (§3.2.1): into Event Mode from Continuous-Time Mode only.
pub const ENTER_EVENT_MODE_FMI3: &[Phase] = &[ContinuousTimeMode];
// FMI 3.0 Co-Simulation with event mode (§4.2): from Step Mode into Event Mode and back.
pub const ENTER_EVENT_MODE_CS: &[Phase] = &[StepComplete];
pub const ENTER_STEP_MODE: &[Phase] = &[EventMode];
pub const UPDATE_DISCRETE_STATES: &[Phase] = &[EventMode];
/// Scheduled Execution (FMI 3.0 §5.2): in Clock Activation Mode.
pub const ACTIVATE_MODEL_PARTITION: &[Phase] = &[StepComplete];
/// `fmi3EvaluateDiscreteStates`: only Event Mode lists it (FMI 3.0 §2.3.5),
/// where it is ignored without `providesEvaluateDiscreteStates`.
pub const EVALUATE_DISCRETE_STATES: &[Phase] = &[EventMode];
/// `fmi3GetNumberOfContinuousStates` / `fmi3GetNumberOfEventIndicators`: only
/// Instantiated (§2.3.2) and Event Mode (§2.3.5) list them.
pub const GET_NUMBER_OF: &[Phase] = &[Instantiated, EventMode];
/// `fmi3GetClock`: Event Mode (§2.3.5); Scheduled Execution: Clock Activation Mode (§5.2.1).
pub const GET_CLOCK: &[Phase] = &[EventMode];
pub const GET_CLOCK_SE: &[Phase] = &[StepComplete];
/// `fmi3GetInterval*`: Initialization and Event Mode (§2.3.3, §2.3.5), Clock Activation Mode (§5.2.1).
pub const GET_INTERVAL: &[Phase] = &[InitializationMode, EventMode];
pub const GET_INTERVAL_SE: &[Phase] = &[InitializationMode, StepComplete];
/// `fmi3GetShift*`: Initialization Mode (§2.3.3).
pub const GET_SHIFT: &[Phase] = &[InitializationMode];
pub const NEW_DISCRETE_STATES: &[Phase] = &[EventMode];
pub const ENTER_CONTINUOUS_TIME_MODE: &[Phase] = &[EventMode];
pub const COMPLETED_INTEGRATOR_STEP: &[Phase] = &[ContinuousTimeMode];
/// FMI 2.0 (§3.2.3): Event Mode only for a pure discrete-time FMU (condition 8).
pub const SET_TIME: &[Phase] = &[EventMode, ContinuousTimeMode];
/// FMI 2.0 with continuous states, and FMI 3.0 (§3.2.1): Continuous-Time Mode only.
pub const SET_TIME_CONTINUOUS: &[Phase] = &[ContinuousTimeMode];
pub const SET_CONTINUOUS_STATES: &[Phase] = &[ContinuousTimeMode];
pub const GET_CONTINUOUS_STATES: &[Phase] = &[InitializationMode, EventMode, ContinuousTimeMode, Terminated];
pub const GET_EVENT_INDICATORS: &[Phase] = GET_CONTINUOUS_STATES;
/// FMI 2.0.5 §3.2.3 (the 2.0.1 bugfix): Initialization Mode too.
pub const GET_DERIVATIVES: &[Phase] = &[InitializationMode, EventMode, ContinuousTimeMode, Terminated];
/// FMI 3.0 (§3.2) also lists Initialization Mode.
pub const GET_DERIVATIVES_FMI3: &[Phase] = GET_CONTINUOUS_STATES;
pub const GET_NOMINALS: &[Phase] = &[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, Terminated];
/// FMI 3.0 (§3.2): Initialization Mode, super state Initialized, Terminated.
pub const GET_NOMINALS_FMI3: &[Phase] = &[InitializationMode, EventMode, ContinuousTimeMode, Terminated];
/// FMU states: FMI 2.0 §2.1.8 and FMI 3.0 §2.2.7.4 allow them in every state
/// after instantiation; not inside the configuration modes.
pub const FMU_STATE: &[Phase] =
    &[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, StepComplete, Terminated];
