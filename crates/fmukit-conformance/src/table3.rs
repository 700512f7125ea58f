//! The FMI 3.0 state tables, written out from FMI 3.0.2 §2.3 (the common
//! states: super state FMU State Settable, Instantiated, Configuration Mode,
//! Initialization Mode, super state Initialized, Event Mode, Reconfiguration
//! Mode, Terminated, each with its "Allowed Function Calls"), §3.2 (Model
//! Exchange: Continuous-Time Mode), §4.2 (Co-Simulation: Step Mode) and §5.2
//! (Scheduled Execution: Clock Activation Mode). A function a state does not
//! list is an error there: "When detecting illegal arguments or a function
//! call not allowed in the current state according to the respective state
//! machine, the FMU must return fmi3Error" (§2.2.3).
//!
//! Each cell is checked on a fresh instance brought into the state by the
//! standard's calls: the status, the state afterwards (observed by a call
//! legal only in the expected state), that a refused call logged a message
//! and left the serialized FMU state byte for byte. The variable cells check
//! `fmi3Set{VariableType}` of every variable in every state against the
//! per-variable lists of the same sections; the reset cells check that after
//! `fmi3Reset` every parameter and input reads back its start value.

use crate::describe::{EditionInfo, FmuInfo, Ty, Val, Var};
use crate::ffi::{accepted, Instance3, Make3};
use crate::{Kind, Options, Report, State};
use fmukit::abi::fmi3::Api;
use fmukit::{Causality, Initial, IntervalVariability, Status, Variability};
use std::ptr::{null, null_mut};

macro_rules! functions {
    ($($name:ident,)*) => {
        /// The functions of `fmi3Functions.h` (but the instantiate functions,
        /// `fmi3GetVersion` and `fmi3FreeInstance`, which have no status).
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum F { $($name,)* }
        pub const FUNCTIONS: &[F] = &[$(F::$name,)*];
    };
}

functions! {
    SetDebugLogging, EnterInitializationMode, ExitInitializationMode, EnterEventMode, Terminate, Reset,
    GetFloat32, GetFloat64, GetInt8, GetUInt8, GetInt16, GetUInt16, GetInt32, GetUInt32, GetInt64, GetUInt64,
    GetBoolean, GetString, GetBinary, GetClock,
    SetFloat32, SetFloat64, SetInt8, SetUInt8, SetInt16, SetUInt16, SetInt32, SetUInt32, SetInt64, SetUInt64,
    SetBoolean, SetString, SetBinary, SetClock,
    GetNumberOfVariableDependencies, GetVariableDependencies,
    GetFMUState, SetFMUState, FreeFMUState, SerializedFMUStateSize, SerializeFMUState, DeserializeFMUState,
    GetDirectionalDerivative, GetAdjointDerivative, EnterConfigurationMode, ExitConfigurationMode,
    GetIntervalDecimal, GetIntervalFraction, GetShiftDecimal, GetShiftFraction,
    SetIntervalDecimal, SetIntervalFraction, SetShiftDecimal, SetShiftFraction,
    EvaluateDiscreteStates, UpdateDiscreteStates, EnterContinuousTimeMode, CompletedIntegratorStep, SetTime,
    SetContinuousStates, GetContinuousStateDerivatives, GetEventIndicators, GetContinuousStates,
    GetNominalsOfContinuousStates, GetNumberOfEventIndicators, GetNumberOfContinuousStates, EnterStepMode,
    GetOutputDerivatives, DoStep, ActivateModelPartition,
}

impl F {
    pub fn name(self) -> String {
        format!("fmi3{self:?}")
    }
    /// The type of a get or set function.
    pub fn value_type(self) -> Option<(Ty, bool)> {
        let name = format!("{self:?}");
        let (set, suffix) = match (name.strip_prefix("Get"), name.strip_prefix("Set")) {
            (Some(s), _) => (false, s.to_string()),
            (_, Some(s)) => (true, s.to_string()),
            _ => return None,
        };
        Ty::FMI3.iter().copied().chain([Ty::Clock]).find(|t| t.fmi3_name() == suffix).map(|t| (t, set))
    }
}

/// What a call must answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Expect {
    Ok,
    Error,
    /// The text leaves it open (named in the standard's reason).
    Either,
}

/// The states an instance of `kind` reaches.
pub fn states(kind: Kind, e: &EditionInfo) -> Vec<State> {
    use State::*;
    let mut s = vec![Instantiated];
    if e.has_structural_parameters() {
        s.push(ConfigurationMode);
    }
    s.push(InitializationMode);
    s.extend(match kind {
        Kind::Fmi3CoSimulation => vec![StepMode],
        Kind::Fmi3CoSimulationEventMode => vec![EventMode, StepMode],
        Kind::Fmi3ModelExchange => vec![EventMode, ContinuousTimeMode],
        _ => vec![ClockActivationMode],
    });
    if e.has_tunable_structural_parameters() {
        s.push(ReconfigurationMode);
    }
    s.push(Terminated);
    s
}

/// The standard's answer for `f` in `s` on an instance of `kind`, with the section that says so.
pub fn standard(f: F, kind: Kind, s: State, e: &EditionInfo) -> (Expect, &'static str) {
    use Expect::*;
    use State::*;
    use F::*;
    let me = kind == Kind::Fmi3ModelExchange;
    let cs = matches!(kind, Kind::Fmi3CoSimulation | Kind::Fmi3CoSimulationEventMode);
    let events = kind == Kind::Fmi3CoSimulationEventMode;
    let se = kind == Kind::Fmi3ScheduledExecution;
    let legal = |states: &[State], why: &'static str| (if states.contains(&s) { Ok } else { Error }, why);
    let interface = if me {
        e.model_exchange.as_ref()
    } else if se {
        e.scheduled_execution.as_ref()
    } else {
        e.co_simulation.as_ref()
    };
    let capability = |name: &str| interface.is_some_and(|a| a.flag(name));
    if let Some((ty, set)) = f.value_type() {
        if ty == Ty::Clock {
            // §2.3.5 Event Mode lists fmi3GetClock and fmi3SetClock (input clocks); §5.2.2
            // Clock Update Mode lists fmi3GetClock (output clocks; see `clock_rule` for
            // Clock Activation Mode).
            let listed: &[State] = if set { &[EventMode] } else { &[EventMode, ClockActivationMode] };
            return clock_cell(f, kind, s, e, legal(listed, "FMI 3.0.2 §2.3.5, §5.2.2: fmi3GetClock in Event Mode (and Clock Update Mode), fmi3SetClock in Event Mode"));
        }
        return if set {
            legal(
                &[Instantiated, ConfigurationMode, InitializationMode, EventMode, ContinuousTimeMode, StepMode, ClockActivationMode, ReconfigurationMode],
                "FMI 3.0.2 §2.3.2-§2.3.7, §3.2.1, §4.2.1, §5.2.1: fmi3Set{VariableType} is listed in every state but Terminated (for the variables each state names)",
            )
        } else {
            legal(
                &[InitializationMode, EventMode, ContinuousTimeMode, StepMode, ClockActivationMode, Terminated],
                "FMI 3.0.2 §2.3.3, §2.3.5, §2.3.8, §3.2.1, §4.2.1, §5.2.1: fmi3Get{VariableType} is listed in Initialization, Event, Continuous-Time, Step, Clock Activation Mode and Terminated; Instantiated and the configuration modes do not list it",
            )
        };
    }
    match f {
        SetDebugLogging | Reset => (Ok, "FMI 3.0.2 §2.3.1: super state FMU State Settable (every state) lists fmi3SetDebugLogging and fmi3Reset"),
        // The harness frees what fmi3GetFMUState gave: NULL when it was refused.
        FreeFMUState if !e.fmu_states() => {
            (Either, "FMI 3.0.2 §2.2.10: the FMU-state functions \"may be called only if canGetAndSetFMUState\", but \"if a NULL pointer is provided, the call is ignored\": the answer to fmi3FreeFMUState(NULL) is left open")
        }
        GetFMUState | SetFMUState | FreeFMUState | SerializedFMUStateSize | SerializeFMUState | DeserializeFMUState => {
            if !e.fmu_states() {
                (Error, "FMI 3.0.2 §2.2.10: canGetAndSetFMUState / canSerializeFMUState are false: the FMU offers no FMU states")
            } else if matches!(s, ConfigurationMode | ReconfigurationMode) {
                (Either, "FMI 3.0.2 §2.3.1: whether the configuration modes are inside FMU State Settable is not said in the text")
            } else {
                (Ok, "FMI 3.0.2 §2.3.1: super state FMU State Settable lists the six FMU-state functions")
            }
        }
        EnterInitializationMode => legal(&[Instantiated], "FMI 3.0.2 §2.3.2: only Instantiated lists fmi3EnterInitializationMode"),
        ExitInitializationMode => legal(&[InitializationMode], "FMI 3.0.2 §2.3.3: only Initialization Mode lists fmi3ExitInitializationMode"),
        Terminate if s == ReconfigurationMode => (Either, "FMI 3.0.2 §2.3.4/§2.3.7: whether Reconfiguration Mode is inside super state Initialized is not said"),
        Terminate => legal(&[EventMode, ContinuousTimeMode, StepMode, ClockActivationMode], "FMI 3.0.2 §2.3.4: super state Initialized lists fmi3Terminate"),
        EnterEventMode if me => legal(&[ContinuousTimeMode], "FMI 3.0.2 §3.2.1: Model Exchange enters Event Mode from Continuous-Time Mode only"),
        EnterEventMode if events => legal(&[StepMode], "FMI 3.0.2 §4.2.1: Step Mode lists fmi3EnterEventMode"),
        EnterEventMode => (Error, "FMI 3.0.2 §4.2.1: fmi3EnterEventMode must not be called if eventModeUsed = false; Scheduled Execution has no Event Mode (§2.3.5)"),
        GetIntervalDecimal | GetIntervalFraction => {
            clock_cell(f, kind, s, e, legal(&[InitializationMode, EventMode, ClockActivationMode], "FMI 3.0.2 §2.3.3, §2.3.5, §5.2.1 list fmi3GetInterval*"))
        }
        GetShiftDecimal | GetShiftFraction => clock_cell(f, kind, s, e, legal(&[InitializationMode], "FMI 3.0.2 §2.3.3 lists fmi3GetShift*")),
        // The table "Overview of Clock types" (§2.2.8) adds Event and Clock Activation
        // Mode for tunable clocks with intervalDecimal.
        SetIntervalDecimal | SetIntervalFraction
            if e.vars.iter().any(|v| v.clock.is_some_and(|c| c.interval_variability == IntervalVariability::Tunable && c.interval.is_some())) =>
        {
            clock_cell(f, kind, s, e, legal(&[InitializationMode, EventMode, ClockActivationMode], "FMI 3.0.2 §2.3.3 and §2.2.8 (tunable clocks) list fmi3SetInterval*"))
        }
        SetIntervalDecimal | SetIntervalFraction | SetShiftDecimal | SetShiftFraction => {
            clock_cell(f, kind, s, e, legal(&[InitializationMode], "FMI 3.0.2 §2.3.3 lists fmi3SetInterval* and fmi3SetShift*"))
        }
        EnterConfigurationMode if !e.has_structural_parameters() => {
            (Error, "FMI 3.0.2 §2.3.2: fmi3EnterConfigurationMode must not be called if the FMU contains no structural parameter")
        }
        EnterConfigurationMode if s == Instantiated => (Ok, "FMI 3.0.2 §2.3.2"),
        EnterConfigurationMode if e.has_tunable_structural_parameters() => {
            legal(&[EventMode, StepMode, ClockActivationMode], "FMI 3.0.2 §2.3.5, §4.2.1: into Reconfiguration Mode")
        }
        EnterConfigurationMode => (Error, "FMI 3.0.2 §2.3.5, §4.2.1: must not be called if the FMU contains no tunable structural parameters"),
        ExitConfigurationMode => legal(&[ConfigurationMode, ReconfigurationMode], "FMI 3.0.2 §2.3.6, §2.3.7"),
        GetNumberOfVariableDependencies | GetVariableDependencies => {
            (Either, "FMI 3.0.2 §2.2.10.4: no state's list of allowed calls names the dependency functions")
        }
        GetDirectionalDerivative | GetAdjointDerivative => {
            let flag = if f == GetDirectionalDerivative { "providesDirectionalDerivatives" } else { "providesAdjointDerivatives" };
            if !capability(flag) {
                (Error, "FMI 3.0.2 §2.2.12: the FMU does not provide these derivatives (capability flag false)")
            } else {
                legal(
                    &[InitializationMode, EventMode, ContinuousTimeMode, StepMode, ClockActivationMode, Terminated],
                    "FMI 3.0.2 §2.3.3, §2.3.5, §2.3.8, §3.2.1, §4.2.1, §5.2.1 list the derivative functions",
                )
            }
        }
        EvaluateDiscreteStates if me || events => {
            legal(&[EventMode], "FMI 3.0.2 §2.3.5: only Event Mode lists fmi3EvaluateDiscreteStates (ignored without providesEvaluateDiscreteStates)")
        }
        EvaluateDiscreteStates => (Error, "FMI 3.0.2 §2.3.5: only Event Mode lists fmi3EvaluateDiscreteStates; this instance has none"),
        UpdateDiscreteStates if me || events => legal(&[EventMode], "FMI 3.0.2 §2.3.5: Event Mode lists fmi3UpdateDiscreteStates"),
        UpdateDiscreteStates => (Error, "FMI 3.0.2 §2.3.5: only in Event Mode, which this instance does not have"),
        EnterContinuousTimeMode | CompletedIntegratorStep | SetTime | SetContinuousStates | GetContinuousStateDerivatives
        | GetEventIndicators | GetContinuousStates | GetNominalsOfContinuousStates | GetNumberOfEventIndicators
        | GetNumberOfContinuousStates
            if !me =>
        {
            (Error, "FMI 3.0.2 §2.3.5, §3.2: a Model Exchange function (\"not allowed in Co-Simulation and Scheduled Execution\")")
        }
        EnterContinuousTimeMode => legal(&[EventMode], "FMI 3.0.2 §2.3.5: fmi3EnterContinuousTimeMode in Event Mode"),
        CompletedIntegratorStep | SetContinuousStates => legal(&[ContinuousTimeMode], "FMI 3.0.2 §3.2.1: Continuous-Time Mode"),
        SetTime => legal(&[ContinuousTimeMode], "FMI 3.0.2 §3.2.1: only Continuous-Time Mode lists fmi3SetTime"),
        GetContinuousStateDerivatives | GetEventIndicators | GetContinuousStates => legal(
            &[InitializationMode, EventMode, ContinuousTimeMode, Terminated],
            "FMI 3.0.2 §2.3.3, §2.3.5, §2.3.8, §3.2.1",
        ),
        GetNominalsOfContinuousStates => legal(
            &[InitializationMode, EventMode, ContinuousTimeMode, Terminated],
            "FMI 3.0.2 §2.3.3, §2.3.4 (super state Initialized), §2.3.8",
        ),
        GetNumberOfEventIndicators | GetNumberOfContinuousStates => legal(
            &[Instantiated, EventMode],
            "FMI 3.0.2 §2.3.2 and §2.3.5: only Instantiated and Event Mode list fmi3GetNumberOf*",
        ),
        EnterStepMode if events => legal(&[EventMode], "FMI 3.0.2 §2.3.5: fmi3EnterStepMode from Event Mode in Co-Simulation"),
        EnterStepMode => (Error, "FMI 3.0.2 §2.3.5: a Co-Simulation function of Event Mode, which this instance does not have"),
        GetOutputDerivatives if cs && interface.and_then(|a| a.number("maxOutputDerivativeOrder")).unwrap_or(0.0) >= 1.0 => {
            legal(&[StepMode, Terminated], "FMI 3.0.2 §4.2.1, §2.3.8")
        }
        GetOutputDerivatives => (Error, "FMI 3.0.2 §4.1.2: only up to maxOutputDerivativeOrder (not declared: 0), Co-Simulation only"),
        DoStep if cs => legal(&[StepMode], "FMI 3.0.2 §4.2.1: only Step Mode lists fmi3DoStep"),
        DoStep => (Error, "FMI 3.0.2 §4.2: a Co-Simulation function"),
        ActivateModelPartition if se => legal(&[ClockActivationMode], "FMI 3.0.2 §5.2.1: in Clock Activation Mode"),
        ActivateModelPartition => (Error, "FMI 3.0.2 §5.2: a Scheduled Execution function"),
        _ => unreachable!("{f:?}"),
    }
}

/// A clock function's cell where the state lists it: legal if a clock of the
/// FMU is one it may be called for there ([`clock_rule`]; the call then uses
/// that clock), otherwise left open (a call without such a clock names none).
fn clock_cell(f: F, kind: Kind, s: State, e: &EditionInfo, cell: (Expect, &'static str)) -> (Expect, &'static str) {
    if cell.0 != Expect::Ok {
        return cell;
    }
    match clock_for(f, kind, s, e) {
        Some((_, Expect::Ok)) => cell,
        Some((_, _)) => (
            Expect::Either,
            "FMI 3.0.2 §2.2.8 (table \"Overview of Clock types\"), §5.2.2: for this FMU's clocks the text makes this call depend on what the harness does not follow (a clock's tick, Clock Update Mode)",
        ),
        None => (
            Expect::Either,
            "FMI 3.0.2 §2.2.8 (table \"Overview of Clock types\"): no clock of this FMU is one this function may be called for here",
        ),
    }
}

/// The clock `f` is called for in `s`: the first for which [`clock_rule`]
/// says Ok, else the first it leaves open; None if every clock is excluded.
pub fn clock_for(f: F, kind: Kind, s: State, e: &EditionInfo) -> Option<(&Var, Expect)> {
    let rules: Vec<(&Var, Expect)> =
        e.vars.iter().filter(|v| v.ty == Ty::Clock).map(|v| (v, clock_rule(f, kind, s, v))).collect();
    rules.iter().find(|(_, x)| *x == Expect::Ok).or_else(|| rules.iter().find(|(_, x)| *x == Expect::Either)).copied()
}

/// Whether the clock function `f` may be called for `clock` in `s`, by FMI
/// 3.0.2 §2.2.8 (table "Overview of Clock types": which calls each kind of
/// clock takes, and in which state), §2.4.4 (`supportsFraction`, which fmukit's
/// clocks never declare: no fraction function), §2.3.5 and §5.2.1/§5.2.2.
///
/// Left open (Either): a `changing` clock's interval in Event and Clock
/// Activation Mode ("if and only if this Clock ticked", which the harness does
/// not follow); in Scheduled Execution a countdown clock's interval and an
/// output clock's tick after an activation (§5.2.2 lists them in Clock Update
/// Mode, which an FMU enters by calling `fmi3ClockUpdateCallback`; the harness
/// passes none, and the text does not say how an FMU then reports them);
/// `fmi3SetShift*`, for which the table names no kind of clock.
pub fn clock_rule(f: F, kind: Kind, s: State, clock: &Var) -> Expect {
    use Expect::*;
    use IntervalVariability::*;
    use State::*;
    use F::*;
    let Some(a) = clock.clock else { return Error };
    let yes = |b: bool| if b { Ok } else { Error };
    let se = kind == Kind::Fmi3ScheduledExecution;
    let interval_defined = a.interval.is_some();
    match f {
        SetClock => yes(clock.input_clock && s == EventMode && !se),
        GetClock => match (clock.causality, s) {
            (Causality::Output | Causality::Local, EventMode) => Ok,
            (Causality::Output, ClockActivationMode) => Either,
            _ => Error,
        },
        GetIntervalFraction | GetShiftFraction | SetIntervalFraction | SetShiftFraction => Error,
        GetIntervalDecimal => match (a.interval_variability, s) {
            (Constant, InitializationMode) => Ok,
            (Fixed, InitializationMode) => yes(!interval_defined),
            (Tunable, InitializationMode | EventMode | ClockActivationMode) => yes(!interval_defined),
            (Changing, InitializationMode) => Ok,
            (Changing, EventMode | ClockActivationMode) => Either,
            (Countdown, InitializationMode | EventMode) => Ok,
            (Countdown, ClockActivationMode) => Either,
            _ => Error,
        },
        GetShiftDecimal => match (a.interval_variability, s) {
            (Constant, InitializationMode) => Ok,
            (Fixed | Tunable, InitializationMode) => yes(!interval_defined),
            _ => Error,
        },
        SetIntervalDecimal => match (a.interval_variability, s) {
            (Fixed, InitializationMode) => yes(interval_defined),
            (Tunable, InitializationMode | EventMode | ClockActivationMode) => yes(interval_defined),
            _ => Error,
        },
        SetShiftDecimal => Either,
        _ => Error,
    }
}

/// Whether `fmi3Set{VariableType}` may set `v` in `s` (the per-variable lists).
pub fn may_set(_kind: Kind, s: State, v: &Var) -> Expect {
    use Expect::*;
    use State::*;
    if v.constant() || matches!(v.causality, Causality::Independent) || v.ty == Ty::Clock {
        return Error;
    }
    let initial_exact = v.initial == Some(Initial::Exact);
    let initial_set = matches!(v.initial, Some(Initial::Exact | Initial::Approx));
    let structural = v.causality == Causality::StructuralParameter;
    let tunable_parameter = v.is_parameter() && v.tunable();
    let yes = |b: bool| if b { Ok } else { Error };
    match s {
        // §2.3.2: variability ≠ constant and initial = exact or approx ("inputs, parameters and states included").
        Instantiated => yes(initial_set || v.input()),
        // §2.3.6: only structural parameters (fixed or tunable).
        ConfigurationMode => yes(structural && matches!(v.variability, Variability::Fixed | Variability::Tunable)),
        // §2.3.3: variability ≠ constant and initial = exact (inputs included).
        InitializationMode => yes(initial_exact || v.input()),
        // §2.3.5: inputs, tunable parameters, and continuous-time states with reinit = false.
        EventMode if v.state && v.reinit => Either,
        EventMode => yes(v.input() || tunable_parameter || v.state),
        // §3.2.1: continuous inputs and continuous-time states.
        ContinuousTimeMode => yes((v.input() && v.variability == Variability::Continuous) || v.state),
        // §4.2.1: inputs, tunable parameters.
        StepMode => yes(v.input() || tunable_parameter),
        // §5.2.1 lists fmi3Set{VariableTypeExclClock} without naming the variables.
        ClockActivationMode if v.input() || tunable_parameter => Ok,
        ClockActivationMode if v.is_parameter() => Either,
        ClockActivationMode => Error,
        // §2.3.7: tunable structural parameters.
        ReconfigurationMode => yes(structural && v.tunable()),
        // Terminated; stepFailed is FMI 2.0's.
        Terminated | StepFailed => Error,
    }
}

/// The instance's time and the step the harness uses.
#[derive(Debug, Clone, Copy)]
pub struct Ctx {
    pub start: f64,
    pub time: f64,
    pub step: f64,
}

pub fn make(kind: Kind) -> Make3 {
    match kind {
        Kind::Fmi3ModelExchange => Make3::ModelExchange,
        Kind::Fmi3CoSimulation => Make3::CoSimulation { event_mode: false, early_return: false },
        Kind::Fmi3ScheduledExecution => Make3::ScheduledExecution,
        _ => Make3::CoSimulation { event_mode: true, early_return: true },
    }
}

pub fn ctx(fmu: &FmuInfo) -> Ctx {
    let (start, _, step) = fmu.experiment.unwrap_or((0.0, 1.0, 0.01));
    Ctx { start, time: start, step: if step > 0.0 { step } else { 0.01 } }
}

/// Event iteration: fmi3UpdateDiscreteStates until no further update is needed.
fn settle(i: &Instance3) -> Result<(), String> {
    for _ in 0..100 {
        let (s, need, _, _) = i.update_discrete_states();
        if !accepted(s) {
            return Err(format!("fmi3UpdateDiscreteStates → {s:?} ({})", i.last_message()));
        }
        if !need {
            return Ok(());
        }
    }
    Err("fmi3UpdateDiscreteStates asked for an update 100 times".into())
}

/// A fresh instance brought into `s` by the standard's calls, with the calls made.
pub fn reach(api: Api, fmu: &FmuInfo, kind: Kind, s: State) -> Result<(Instance3, Ctx, Vec<String>), String> {
    let e = fmu.fmi3.as_ref().ok_or("no FMI 3.0")?;
    let i = Instance3::new(api, e, make(kind), "conformance", true)?;
    let mut c = ctx(fmu);
    let mut calls = vec![format!(
        "fmi3Instantiate{}",
        match kind {
            Kind::Fmi3ModelExchange => "ModelExchange".to_string(),
            Kind::Fmi3ScheduledExecution => "ScheduledExecution".to_string(),
            Kind::Fmi3CoSimulation => "CoSimulation(eventModeUsed = false)".to_string(),
            _ => "CoSimulation(eventModeUsed = true, earlyReturnAllowed = true)".to_string(),
        }
    )];
    let step = |calls: &mut Vec<String>, name: String, status: Status, i: &Instance3| {
        calls.push(name.clone());
        if accepted(status) {
            Ok(())
        } else {
            Err(format!("{} → {status:?} ({})", calls.join(", "), i.last_message()))
        }
    };
    // SAFETY (every call below): the instance's own pointer, legal arguments.
    let a = &i.api;
    match s {
        State::Instantiated => return Ok((i, c, calls)),
        State::ConfigurationMode => {
            step(&mut calls, "fmi3EnterConfigurationMode".into(), unsafe { (a.fmi3EnterConfigurationMode)(i.c) }, &i)?;
            return Ok((i, c, calls));
        }
        _ => {}
    }
    step(
        &mut calls,
        format!("fmi3EnterInitializationMode(startTime = {})", c.start),
        unsafe { (a.fmi3EnterInitializationMode)(i.c, 0, 0.0, c.start, 0, 0.0) },
        &i,
    )?;
    if s == State::InitializationMode {
        return Ok((i, c, calls));
    }
    step(&mut calls, "fmi3ExitInitializationMode".into(), unsafe { (a.fmi3ExitInitializationMode)(i.c) }, &i)?;
    let running = match kind {
        Kind::Fmi3ModelExchange if s == State::ContinuousTimeMode => {
            settle(&i).map_err(|m| format!("{}, {m}", calls.join(", ")))?;
            calls.push("fmi3UpdateDiscreteStates".into());
            step(
                &mut calls,
                "fmi3EnterContinuousTimeMode".into(),
                unsafe { (a.fmi3EnterContinuousTimeMode)(i.c) },
                &i,
            )?;
            State::ContinuousTimeMode
        }
        Kind::Fmi3CoSimulationEventMode if s != State::EventMode => {
            settle(&i).map_err(|m| format!("{}, {m}", calls.join(", ")))?;
            calls.push("fmi3UpdateDiscreteStates".into());
            step(&mut calls, "fmi3EnterStepMode".into(), unsafe { (a.fmi3EnterStepMode)(i.c) }, &i)?;
            State::StepMode
        }
        Kind::Fmi3ModelExchange | Kind::Fmi3CoSimulationEventMode => State::EventMode,
        Kind::Fmi3CoSimulation => State::StepMode,
        _ => State::ClockActivationMode,
    };
    match s {
        State::Terminated => {
            step(&mut calls, "fmi3Terminate".into(), unsafe { (a.fmi3Terminate)(i.c) }, &i)?;
        }
        State::ReconfigurationMode => {
            step(&mut calls, "fmi3EnterConfigurationMode".into(), unsafe { (a.fmi3EnterConfigurationMode)(i.c) }, &i)?;
        }
        _ if s == running => {}
        _ => return Err(format!("{s:?} is not reached by {kind}")),
    }
    c.time = c.start;
    Ok((i, c, calls))
}

/// Whether the instance is in `s`: a call legal in `s` only (among the
/// states of its kind) is accepted. It may change the state (the instance is
/// not used after).
pub fn probe(i: &Instance3, kind: Kind, s: State, c: &Ctx) -> bool {
    let a = &i.api;
    // SAFETY: the instance's own pointer and legal arguments.
    unsafe {
        match s {
            State::Instantiated => accepted((a.fmi3EnterInitializationMode)(i.c, 0, 0.0, c.start, 0, 0.0)),
            State::ConfigurationMode => {
                accepted((a.fmi3ExitConfigurationMode)(i.c))
                    && accepted((a.fmi3EnterInitializationMode)(i.c, 0, 0.0, c.start, 0, 0.0))
            }
            State::ReconfigurationMode => {
                accepted((a.fmi3ExitConfigurationMode)(i.c)) && accepted((a.fmi3Terminate)(i.c))
            }
            State::InitializationMode => accepted((a.fmi3ExitInitializationMode)(i.c)),
            State::EventMode if kind == Kind::Fmi3ModelExchange => accepted((a.fmi3EnterContinuousTimeMode)(i.c)),
            State::EventMode => accepted((a.fmi3EnterStepMode)(i.c)),
            State::ContinuousTimeMode => {
                let (mut e, mut t) = (0u8, 0u8);
                accepted((a.fmi3CompletedIntegratorStep)(i.c, 1, &mut e, &mut t))
            }
            State::StepMode => accepted(i.do_step(c.time, c.step).0),
            State::ClockActivationMode => accepted((a.fmi3Terminate)(i.c)),
            State::Terminated => {
                accepted((a.fmi3GetFloat64)(i.c, null(), 0, null_mut(), 0))
                    && !accepted((a.fmi3SetFloat64)(i.c, null(), 0, null(), 0))
            }
            State::StepFailed => false,
        }
    }
}

/// The state an accepted call leads to.
pub fn after(f: F, kind: Kind, s: State) -> State {
    use State::*;
    match f {
        F::EnterInitializationMode => InitializationMode,
        F::ExitInitializationMode => match kind {
            Kind::Fmi3CoSimulation => StepMode,
            Kind::Fmi3ScheduledExecution => ClockActivationMode,
            _ => EventMode,
        },
        F::EnterEventMode => EventMode,
        F::Terminate => Terminated,
        F::Reset => Instantiated,
        F::EnterStepMode => StepMode,
        F::EnterContinuousTimeMode => ContinuousTimeMode,
        F::EnterConfigurationMode if s == Instantiated => ConfigurationMode,
        F::EnterConfigurationMode => ReconfigurationMode,
        F::ExitConfigurationMode if s == ConfigurationMode => Instantiated,
        // "fmi3ExitConfigurationMode returns back to Event Mode (ME), Step Mode (CS) or
        // Clock Activation Mode (SE)" (FMI 3.0.2 §2.3.7): where [`reach`] enters
        // Reconfiguration Mode from (the fuzzer follows where it entered).
        F::ExitConfigurationMode => match kind {
            Kind::Fmi3ModelExchange => EventMode,
            Kind::Fmi3CoSimulation | Kind::Fmi3CoSimulationEventMode => StepMode,
            _ => ClockActivationMode,
        },
        _ => s,
    }
}

/// A value legal for `v` (its start, or a neutral one of its type).
pub fn legal_values(v: &Var) -> Vec<Val> {
    if v.start.len() == v.n {
        return v.start.clone();
    }
    let one = match v.ty {
        Ty::F64 => Val::F64(v.min.unwrap_or(0.0).max(0.0).min(v.max.unwrap_or(f64::MAX))),
        Ty::F32 => Val::F32(0.0),
        Ty::Bool | Ty::Clock => Val::Bool(false),
        Ty::Str => Val::Str(String::new()),
        Ty::Bin => Val::Bin(vec![]),
        _ => Val::Int(v.min.map(|m| m.max(0.0) as i128).unwrap_or(0)),
    };
    vec![one; v.n]
}

/// A value other than the start, within the variable's range where one can be found.
pub fn other_values(v: &Var) -> Vec<Val> {
    legal_values(v)
        .into_iter()
        .map(|x| match x {
            Val::F64(y) => {
                let z = if y == 0.0 { 0.5 } else { y * 0.5 };
                Val::F64(if v.min.is_some_and(|m| z < m) || v.max.is_some_and(|m| z > m) { y } else { z })
            }
            Val::F32(y) => Val::F32(if y == 0.0 { 0.5 } else { y * 0.5 }),
            Val::Int(n) => {
                let (lo, hi) = v.ty.int_range().unwrap_or((i128::MIN, i128::MAX));
                let (up, down) = (n + 1, n - 1);
                let fits = |x: i128| {
                    (lo..=hi).contains(&x)
                        && v.min.is_none_or(|m| (x as f64) >= m)
                        && v.max.is_none_or(|m| (x as f64) <= m)
                };
                // Neither fits (a one-value range): the start itself.
                Val::Int(if fits(up) {
                    up
                } else if fits(down) {
                    down
                } else {
                    n
                })
            }
            Val::Bool(b) => Val::Bool(!b),
            Val::Str(s) => Val::Str(format!("{s}x")),
            Val::Bin(mut b) => {
                b.push(1);
                Val::Bin(b)
            }
        })
        .collect()
}

/// Calls `f` with arguments legal for `s` (as far as any exist).
pub fn call(i: &Instance3, e: &EditionInfo, kind: Kind, f: F, s: State, c: &Ctx) -> Status {
    use F::*;
    let a = &i.api;
    let nx = e.nx;
    if let Some((ty, set)) = f.value_type() {
        if ty == Ty::Clock {
            let vrs: Vec<u32> = clock_for(f, kind, s, e).map(|(v, _)| vec![v.vr]).unwrap_or_default();
            // Active: only a clock with canBeDeactivated may be set inactive (FMI 3.0.2 §2.3.5).
            return if set { i.set(ty, &vrs, &vec![Val::Bool(true); vrs.len()]) } else { i.get(ty, &vrs, vrs.len()).0 };
        }
        if set {
            let v = e.vars.iter().find(|v| v.ty == ty && may_set(kind, s, v) == Expect::Ok);
            return match v {
                Some(v) => i.set(ty, &[v.vr], &legal_values(v)),
                None => i.set(ty, &[], &[]),
            };
        }
        let v = e.vars.iter().find(|v| v.ty == ty);
        return match v {
            Some(v) => i.get(ty, &[v.vr], v.n).0,
            None => i.get(ty, &[], 0).0,
        };
    }
    let output = e.vars.iter().find(|v| v.causality == Causality::Output && v.ty == Ty::F64).map(|v| v.vr);
    let any_vr = output.or(e.vars.first().map(|v| v.vr)).unwrap_or(0);
    // SAFETY (every call): the instance's pointer; arrays of the lengths passed.
    unsafe {
        match f {
            SetDebugLogging => (a.fmi3SetDebugLogging)(i.c, 1, 0, null()),
            EnterInitializationMode => (a.fmi3EnterInitializationMode)(i.c, 0, 0.0, c.start, 0, 0.0),
            ExitInitializationMode => (a.fmi3ExitInitializationMode)(i.c),
            EnterEventMode => (a.fmi3EnterEventMode)(i.c),
            Terminate => (a.fmi3Terminate)(i.c),
            Reset => (a.fmi3Reset)(i.c),
            GetNumberOfVariableDependencies | GetVariableDependencies => {
                let mut n = 0usize;
                let counted = (a.fmi3GetNumberOfVariableDependencies)(i.c, any_vr, &mut n);
                if f == GetNumberOfVariableDependencies {
                    return counted;
                }
                let n = if accepted(counted) { n } else { 0 };
                let (mut d, mut v, mut x, mut k) = (vec![0usize; n], vec![0u32; n], vec![0usize; n], vec![0i32; n]);
                (a.fmi3GetVariableDependencies)(
                    i.c,
                    any_vr,
                    d.as_mut_ptr(),
                    v.as_mut_ptr(),
                    x.as_mut_ptr(),
                    k.as_mut_ptr(),
                    n,
                )
            }
            GetFMUState | SetFMUState | FreeFMUState | SerializedFMUStateSize | SerializeFMUState => {
                let mut state = null_mut();
                let got = (a.fmi3GetFMUState)(i.c, &mut state);
                let status = match f {
                    GetFMUState => got,
                    SetFMUState => (a.fmi3SetFMUState)(i.c, state),
                    FreeFMUState => (a.fmi3FreeFMUState)(i.c, &mut state),
                    SerializedFMUStateSize => (a.fmi3SerializedFMUStateSize)(i.c, state, &mut 0),
                    _ => {
                        let mut size = 0;
                        (a.fmi3SerializedFMUStateSize)(i.c, state, &mut size);
                        let mut bytes = vec![0u8; size.min(1 << 26)];
                        (a.fmi3SerializeFMUState)(i.c, state, bytes.as_mut_ptr(), bytes.len())
                    }
                };
                if !state.is_null() {
                    (a.fmi3FreeFMUState)(i.c, &mut state);
                }
                status
            }
            DeserializeFMUState => {
                // A blob of this same instance, taken where it can be (else of a fresh one).
                let bytes = i
                    .blob()
                    .or_else(|| Instance3::new(i.api, e, make(kind), "donor", false).ok().and_then(|d| d.blob()));
                let bytes = bytes.unwrap_or_default();
                let mut state = null_mut();
                let status = (a.fmi3DeserializeFMUState)(i.c, bytes.as_ptr(), bytes.len(), &mut state);
                if !state.is_null() {
                    (a.fmi3FreeFMUState)(i.c, &mut state);
                }
                status
            }
            GetDirectionalDerivative | GetAdjointDerivative => {
                let (unknowns, knowns) = derivative_pair(e, kind, s);
                let directional = f == GetDirectionalDerivative;
                let seed = vec![1.0; if directional { knowns.len() } else { unknowns.len() }];
                let mut out = vec![0.0; if directional { unknowns.len() } else { knowns.len() }];
                let function = if directional { a.fmi3GetDirectionalDerivative } else { a.fmi3GetAdjointDerivative };
                function(
                    i.c,
                    unknowns.as_ptr(),
                    unknowns.len(),
                    knowns.as_ptr(),
                    knowns.len(),
                    seed.as_ptr(),
                    seed.len(),
                    out.as_mut_ptr(),
                    out.len(),
                )
            }
            EnterConfigurationMode => (a.fmi3EnterConfigurationMode)(i.c),
            ExitConfigurationMode => (a.fmi3ExitConfigurationMode)(i.c),
            GetIntervalDecimal | GetIntervalFraction | GetShiftDecimal | GetShiftFraction | SetIntervalDecimal
            | SetIntervalFraction | SetShiftDecimal | SetShiftFraction => clock_call(i, e, kind, f, s),
            EvaluateDiscreteStates => (a.fmi3EvaluateDiscreteStates)(i.c),
            UpdateDiscreteStates => i.update_discrete_states().0,
            EnterContinuousTimeMode => (a.fmi3EnterContinuousTimeMode)(i.c),
            CompletedIntegratorStep => {
                let (mut ev, mut t) = (0u8, 0u8);
                (a.fmi3CompletedIntegratorStep)(i.c, 1, &mut ev, &mut t)
            }
            SetTime => (a.fmi3SetTime)(i.c, c.time),
            SetContinuousStates => {
                let mut x = vec![0.0; nx];
                if s == State::ContinuousTimeMode {
                    (a.fmi3GetContinuousStates)(i.c, x.as_mut_ptr(), nx);
                }
                (a.fmi3SetContinuousStates)(i.c, x.as_ptr(), nx)
            }
            GetContinuousStateDerivatives | GetContinuousStates | GetNominalsOfContinuousStates => {
                let mut x = vec![0.0; nx];
                let p = if nx == 0 { null_mut() } else { x.as_mut_ptr() };
                match f {
                    GetContinuousStateDerivatives => (a.fmi3GetContinuousStateDerivatives)(i.c, p, nx),
                    GetContinuousStates => (a.fmi3GetContinuousStates)(i.c, p, nx),
                    _ => (a.fmi3GetNominalsOfContinuousStates)(i.c, p, nx),
                }
            }
            GetEventIndicators => {
                let mut z = vec![0.0; e.nz];
                let p = if e.nz == 0 { null_mut() } else { z.as_mut_ptr() };
                (a.fmi3GetEventIndicators)(i.c, p, e.nz)
            }
            GetNumberOfEventIndicators => (a.fmi3GetNumberOfEventIndicators)(i.c, &mut 0),
            GetNumberOfContinuousStates => (a.fmi3GetNumberOfContinuousStates)(i.c, &mut 0),
            EnterStepMode => (a.fmi3EnterStepMode)(i.c),
            GetOutputDerivatives => {
                let mut value = 0.0;
                (a.fmi3GetOutputDerivatives)(i.c, &any_vr, 1, &1, &mut value, 1)
            }
            DoStep => i.do_step(c.time, c.step).0,
            ActivateModelPartition => {
                let clock = e.vars.iter().find(|v| v.input_clock).map(|v| v.vr).unwrap_or(0);
                (a.fmi3ActivateModelPartition)(i.c, clock, c.time)
            }
            _ => unreachable!("{f:?}"),
        }
    }
}

/// A clock function called for the clock [`clock_for`] picks (none: no value references).
fn clock_call(i: &Instance3, e: &EditionInfo, kind: Kind, f: F, s: State) -> Status {
    use F::*;
    let a = &i.api;
    let clock = clock_for(f, kind, s, e).map(|(v, _)| v);
    let vrs: Vec<u32> = clock.map(|v| vec![v.vr]).unwrap_or_default();
    let n = vrs.len();
    let (vr, interval) = (vrs.as_ptr(), clock.and_then(|v| v.clock).and_then(|c| c.interval).unwrap_or(1.0));
    let (mut reals, mut counters, mut resolutions, mut qualifiers) =
        (vec![0.0; n], vec![0u64; n], vec![1u64; n], vec![0i32; n]);
    let (intervals, shifts) = (vec![interval; n], vec![0.0; n]);
    // SAFETY: the instance's pointer; every array has `n` elements.
    unsafe {
        match f {
            GetIntervalDecimal => (a.fmi3GetIntervalDecimal)(i.c, vr, n, reals.as_mut_ptr(), qualifiers.as_mut_ptr()),
            GetIntervalFraction => (a.fmi3GetIntervalFraction)(
                i.c,
                vr,
                n,
                counters.as_mut_ptr(),
                resolutions.as_mut_ptr(),
                qualifiers.as_mut_ptr(),
            ),
            GetShiftDecimal => (a.fmi3GetShiftDecimal)(i.c, vr, n, reals.as_mut_ptr()),
            GetShiftFraction => (a.fmi3GetShiftFraction)(i.c, vr, n, counters.as_mut_ptr(), resolutions.as_mut_ptr()),
            SetIntervalDecimal => (a.fmi3SetIntervalDecimal)(i.c, vr, n, intervals.as_ptr()),
            SetIntervalFraction => (a.fmi3SetIntervalFraction)(i.c, vr, n, counters.as_ptr(), resolutions.as_ptr()),
            SetShiftDecimal => (a.fmi3SetShiftDecimal)(i.c, vr, n, shifts.as_ptr()),
            _ => (a.fmi3SetShiftFraction)(i.c, vr, n, counters.as_ptr(), resolutions.as_ptr()),
        }
    }
}

/// An (unknowns, knowns) pair for the derivative functions: in Initialization
/// Mode an `InitialUnknown` by an input (FMI 3.0.2 §2.2.12: there the unknowns
/// are the InitialUnknowns); ME `der(x)` by `x`; else an output by an input.
fn derivative_pair(e: &EditionInfo, kind: Kind, s: State) -> (Vec<u32>, Vec<u32>) {
    let input = e.vars.iter().find(|v| v.input() && v.ty == Ty::F64 && v.n == 1).map(|v| v.vr);
    let scalar_f64 = |v: &&Var| v.ty == Ty::F64 && v.n == 1;
    let output = if s == State::InitializationMode {
        e.vars.iter().filter(scalar_f64).find(|v| v.initial_unknown && v.causality == Causality::Output).map(|v| v.vr)
    } else {
        e.vars.iter().filter(scalar_f64).find(|v| v.causality == Causality::Output).map(|v| v.vr)
    };
    if kind == Kind::Fmi3ModelExchange && s != State::InitializationMode {
        if let Some(x) = e.vars.iter().find(|v| v.state && v.n == 1) {
            if let Some(o) = output {
                return (vec![o], vec![x.vr]);
            }
        }
    }
    match (output, input) {
        (Some(o), Some(i)) => (vec![o], vec![i]),
        _ => (vec![], vec![]),
    }
}

/// Checks every cell of `kind`'s table on `fmu`.
pub fn check(api: Api, fmu: &FmuInfo, kind: Kind, options: &Options) -> Report {
    let mut report = Report::default();
    let Some(e) = fmu.fmi3.as_ref() else { return report };
    let states = states(kind, e);
    let head = format!("[{}, {kind}]", fmu.name);
    let limit = options.call_time_limit;
    for &s in &states {
        for &f in FUNCTIONS {
            report.cells += 1;
            let (standard_expect, why) = standard(f, kind, s, e);
            let (expect, why) = match options.deviation(&fmu.name, kind, &f.name(), s) {
                Some(d) => (if d.accepts { Expect::Ok } else { Expect::Error }, d.section),
                None => (standard_expect, why),
            };
            let (i, c, calls) = match reach(api, fmu, kind, s) {
                Ok(r) => r,
                Err(m) => {
                    report.fail(format!("{head} cannot reach {s:?}: {m}"));
                    break;
                }
            };
            let before = if e.fmu_states() { i.blob() } else { None };
            i.log.clear();
            let status = {
                let _watch = crate::watchdog::watch(limit, || format!("{head} {}, {}", calls.join(", "), f.name()));
                call(&i, e, kind, f, s, &c)
            };
            let sequence = format!("{}, {}", calls.join(", "), f.name());
            let message = i.last_message();
            let wrong = match expect {
                Expect::Ok => matches!(status, Status::Error | Status::Fatal),
                Expect::Error => accepted(status),
                Expect::Either => false,
            };
            if wrong {
                report.fail(format!(
                    "{head} {sequence} → {status:?} (last message: \"{message}\"); the standard says {} here: {why}",
                    if expect == Expect::Ok {
                        "it is legal (must not return Error)"
                    } else {
                        "it is not allowed (must return Error)"
                    },
                ));
                continue;
            }
            if accepted(status) {
                let next = after(f, kind, s);
                let moved = if f == F::DoStep { Ctx { time: c.time + c.step, ..c } } else { c };
                if !probe(&i, kind, next, &moved) {
                    report.fail(format!(
                        "{head} {sequence} → {status:?}, but the instance is not in {next:?} afterwards"
                    ));
                }
                continue;
            }
            if message.is_empty() || i.log.count() == 0 {
                report.fail(format!("{head} {sequence} → {status:?} without a logged message (FMI 3.0.2 §2.3.1: \"If a function does not return fmi3OK, it must provide the reason by calling logMessage\")"));
            }
            if let Some(before) = before {
                match i.blob() {
                    Some(now) if now == before => {}
                    _ => report.fail(format!("{head} {sequence} → {status:?}, but the serialized FMU state changed (a refused call must change nothing)")),
                }
            }
            if !probe(&i, kind, s, &c) {
                report.fail(format!(
                    "{head} {sequence} → {status:?}, and the instance left {s:?} (a refused call must change nothing)"
                ));
            }
        }
        variable_cells(api, fmu, kind, s, &head, &mut report);
        reset_cell(api, fmu, kind, s, &head, &mut report);
    }
    logging_off(api, fmu, kind, &head, &mut report);
    report
}

/// `fmi3Set{VariableType}` of every variable in `s`, and `fmi3Get{VariableType}` where Get is listed.
fn variable_cells(api: Api, fmu: &FmuInfo, kind: Kind, s: State, head: &str, report: &mut Report) {
    let e = fmu.fmi3.as_ref().expect("FMI 3.0");
    for v in e.vars.iter().filter(|v| v.ty != Ty::Clock) {
        let Ok((i, _, calls)) = reach(api, fmu, kind, s) else { return };
        report.cells += 1;
        let expect = may_set(kind, s, v);
        let before = if e.fmu_states() { i.blob() } else { None };
        let values = legal_values(v);
        let status = i.set(v.ty, &[v.vr], &values);
        let sequence = format!("{}, fmi3Set{}({} = {:?})", calls.join(", "), v.ty.fmi3_name(), v.name, values);
        let wrong = match expect {
            Expect::Ok => matches!(status, Status::Error | Status::Fatal),
            Expect::Error => accepted(status),
            Expect::Either => false,
        };
        if wrong {
            report.fail(format!(
                "{head} {sequence} → {status:?} (\"{}\"); the standard {} {} ({:?}, {:?}, initial {:?}{}) in {s:?} (FMI 3.0.2 §2.3.2-§2.3.7, §3.2.1, §4.2.1: the variables each state lets fmi3Set{{VariableType}} set)",
                i.last_message(),
                if expect == Expect::Ok { "allows setting" } else { "does not allow setting" },
                v.name,
                v.causality,
                v.variability,
                v.initial,
                if v.state { ", a continuous state" } else { "" }
            ));
        } else if !accepted(status) {
            if let Some(before) = before {
                if i.blob().as_ref() != Some(&before) {
                    report.fail(format!("{head} {sequence} → {status:?}, but the serialized FMU state changed"));
                }
            }
        }
        if matches!(
            s,
            State::InitializationMode
                | State::EventMode
                | State::ContinuousTimeMode
                | State::StepMode
                | State::Terminated
        ) {
            report.cells += 1;
            let (status, _) = i.get(v.ty, &[v.vr], v.n);
            if !accepted(status) {
                report.fail(format!(
                    "{head} {}, fmi3Get{}({}) → {status:?} (\"{}\"); FMI 3.0.2 lists fmi3Get{{VariableType}} in {s:?} for every variable",
                    calls.join(", "),
                    v.ty.fmi3_name(),
                    v.name,
                    i.last_message()
                ));
            }
        }
    }
}

/// After `fmi3Reset` from `s`, every parameter and input reads back its start value
/// (FMI 3.0.2 §2.3.1: "The FMU goes into the same state as if fmi3Instantiate would have been called").
fn reset_cell(api: Api, fmu: &FmuInfo, kind: Kind, s: State, head: &str, report: &mut Report) {
    let e = fmu.fmi3.as_ref().expect("FMI 3.0");
    let Ok((i, c, calls)) = reach(api, fmu, kind, s) else { return };
    report.cells += 1;
    let mut changed = Vec::new();
    for v in e.vars.iter().filter(|v| may_set(kind, s, v) == Expect::Ok) {
        let values = other_values(v);
        if accepted(i.set(v.ty, &[v.vr], &values)) {
            changed.push(format!("{} = {values:?}", v.name));
        }
    }
    let a = &i.api;
    // SAFETY: the instance's pointer.
    let reset = unsafe { (a.fmi3Reset)(i.c) };
    let enter = unsafe { (a.fmi3EnterInitializationMode)(i.c, 0, 0.0, c.start, 0, 0.0) };
    let sequence = format!("{}, set {}, fmi3Reset, fmi3EnterInitializationMode", calls.join(", "), changed.join(", "));
    if !accepted(reset) || !accepted(enter) {
        report.fail(format!(
            "{head} {sequence} → {reset:?}, {enter:?} (\"{}\"): fmi3Reset is legal in every state (§2.3.1)",
            i.last_message()
        ));
        return;
    }
    for v in e.vars.iter().filter(|v| {
        (v.is_parameter() || v.input() || v.causality == Causality::StructuralParameter)
            && v.ty != Ty::Clock
            && v.start.len() == v.n
    }) {
        let (status, got) = i.get(v.ty, &[v.vr], v.n);
        if !accepted(status) || got.len() != v.start.len() || got.iter().zip(&v.start).any(|(a, b)| !a.same(b)) {
            report.fail(format!(
                "{head} {sequence}, fmi3Get{}({}) → {status:?} {got:?}; after fmi3Reset it must read its start value {:?} (FMI 3.0.2 §2.3.1, fmi3Reset: \"All variables have their default values\")",
                v.ty.fmi3_name(),
                v.name,
                v.start
            ));
        }
    }
}

/// With `loggingOn = false` a refused call must not call logMessage (FMI 3.0.2 §2.3.1, loggingOn).
fn logging_off(api: Api, fmu: &FmuInfo, kind: Kind, head: &str, report: &mut Report) {
    let e = fmu.fmi3.as_ref().expect("FMI 3.0");
    let Ok(i) = Instance3::new(api, e, make(kind), "quiet", false) else { return };
    report.cells += 1;
    // SAFETY: the instance's pointer.
    let status = unsafe { (i.api.fmi3ExitInitializationMode)(i.c) };
    if i.log.count() > 0 {
        report.fail(format!(
            "{head} fmi3Instantiate(loggingOn = false), fmi3ExitInitializationMode → {status:?} and logMessage was called (\"{}\"); FMI 3.0.2 §2.3.1: \"If loggingOn = fmi3False, then any logging is disabled and the logMessage callback function must not be called by the FMU\"",
            i.last_message()
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmukit::ClockAttributes;

    fn integer(start: i128, min: Option<f64>, max: Option<f64>) -> Var {
        Var {
            ty: Ty::I32,
            start: vec![Val::Int(start)],
            min,
            max,
            ..clock("n", Causality::Parameter, IntervalVariability::Constant, None)
        }
    }

    #[test]
    fn other_values_stay_inside_min_and_max() {
        // Up where it fits, else down, else the start (a one-value range).
        assert!(other_values(&integer(0, Some(0.0), Some(1.0)))[0].same(&Val::Int(1)));
        assert!(other_values(&integer(1, Some(0.0), Some(1.0)))[0].same(&Val::Int(0)));
        assert!(other_values(&integer(1, Some(1.0), Some(1.0)))[0].same(&Val::Int(1)));
        // An enumeration of items 1 and 2 starting at 2 (control_delay, flight_condition).
        assert!(other_values(&integer(2, Some(1.0), Some(2.0)))[0].same(&Val::Int(1)));
        assert!(other_values(&integer(5, None, None))[0].same(&Val::Int(6)));
    }

    fn clock(name: &str, causality: Causality, kind: IntervalVariability, interval: Option<f64>) -> Var {
        Var {
            name: name.into(),
            vr: 1,
            causality,
            variability: Variability::Discrete,
            initial: None,
            ty: Ty::Clock,
            start: vec![],
            n: 1,
            dims: vec![],
            dim_refs: vec![],
            element_vrs: vec![],
            min: None,
            max: None,
            initial_unknown: false,
            state: false,
            reinit: false,
            input_clock: causality == Causality::Input,
            clock: Some(ClockAttributes {
                interval_variability: kind,
                interval,
                shift: None,
                priority: None,
                can_be_deactivated: false,
            }),
        }
    }

    /// The table "Overview of Clock types" (FMI 3.0.2 §2.2.8), row by row.
    #[test]
    fn each_kind_of_clock_takes_the_calls_of_its_row() {
        use Expect::*;
        use IntervalVariability::*;
        use State::*;
        let se = Kind::Fmi3ScheduledExecution;
        let me = Kind::Fmi3ModelExchange;
        let constant = clock("c", Causality::Input, Constant, Some(1.0));
        assert_eq!(clock_rule(F::GetIntervalDecimal, se, InitializationMode, &constant), Ok);
        assert_eq!(clock_rule(F::GetShiftDecimal, se, InitializationMode, &constant), Ok);
        assert_eq!(clock_rule(F::GetIntervalDecimal, se, ClockActivationMode, &constant), Error);
        assert_eq!(clock_rule(F::SetIntervalDecimal, se, InitializationMode, &constant), Error);
        let fixed = clock("f", Causality::Input, Fixed, Some(1.0));
        assert_eq!(clock_rule(F::SetIntervalDecimal, se, InitializationMode, &fixed), Ok);
        assert_eq!(clock_rule(F::GetIntervalDecimal, se, InitializationMode, &fixed), Error);
        let tunable = clock("t", Causality::Input, Tunable, Some(1.0));
        assert_eq!(clock_rule(F::SetIntervalDecimal, se, ClockActivationMode, &tunable), Ok);
        let tunable_open = clock("t", Causality::Input, Tunable, None);
        assert_eq!(clock_rule(F::GetIntervalDecimal, me, EventMode, &tunable_open), Ok);
        assert_eq!(clock_rule(F::GetShiftDecimal, se, InitializationMode, &tunable_open), Ok);
        let changing = clock("ch", Causality::Input, Changing, None);
        assert_eq!(clock_rule(F::GetIntervalDecimal, me, InitializationMode, &changing), Ok);
        assert_eq!(clock_rule(F::GetIntervalDecimal, me, EventMode, &changing), Either, "only if it ticked");
        let countdown = clock("cd", Causality::Input, Countdown, None);
        assert_eq!(clock_rule(F::GetIntervalDecimal, me, EventMode, &countdown), Ok);
        assert_eq!(clock_rule(F::GetIntervalDecimal, se, ClockActivationMode, &countdown), Either, "Clock Update Mode");
        assert_eq!(clock_rule(F::GetShiftDecimal, se, InitializationMode, &countdown), Error);
        let triggered = clock("tr", Causality::Input, Triggered, None);
        assert_eq!(clock_rule(F::GetIntervalDecimal, se, InitializationMode, &triggered), Error);
        assert_eq!(clock_rule(F::SetClock, me, EventMode, &triggered), Ok);
        assert_eq!(clock_rule(F::SetClock, se, EventMode, &triggered), Error, "§2.2.8.4: not in Scheduled Execution");
        assert_eq!(clock_rule(F::GetClock, me, EventMode, &triggered), Error, "an input clock is not read");
        let output = clock("o", Causality::Output, Triggered, None);
        assert_eq!(clock_rule(F::GetClock, me, EventMode, &output), Ok);
        assert_eq!(clock_rule(F::GetClock, se, ClockActivationMode, &output), Either, "Clock Update Mode");
        // No fmukit clock declares supportsFraction; fmi3SetShift* names no kind.
        assert_eq!(clock_rule(F::GetIntervalFraction, se, InitializationMode, &constant), Error);
        assert_eq!(clock_rule(F::SetShiftDecimal, se, InitializationMode, &constant), Either);
    }

    #[test]
    fn reconfiguration_returns_where_the_interface_runs() {
        // FMI 3.0.2 §2.3.7: "back to Event Mode (ME), Step Mode (CS) or Clock Activation Mode (SE)".
        let exit = |kind| after(F::ExitConfigurationMode, kind, State::ReconfigurationMode);
        assert_eq!(exit(Kind::Fmi3ModelExchange), State::EventMode);
        assert_eq!(exit(Kind::Fmi3CoSimulation), State::StepMode);
        assert_eq!(exit(Kind::Fmi3CoSimulationEventMode), State::StepMode);
        assert_eq!(exit(Kind::Fmi3ScheduledExecution), State::ClockActivationMode);
        assert_eq!(
            after(F::ExitConfigurationMode, Kind::Fmi3ModelExchange, State::ConfigurationMode),
            State::Instantiated
        );
    }

    #[test]
    fn a_clock_function_is_judged_by_the_clocks_the_fmu_has() {
        let mut e = EditionInfo {
            xml: String::new(),
            identity: String::new(),
            vars: vec![clock("c", Causality::Input, IntervalVariability::Constant, Some(1.0))],
            co_simulation: None,
            model_exchange: None,
            scheduled_execution: None,
            nx: 0,
            nz: 0,
            resource_location: None,
        };
        let se = Kind::Fmi3ScheduledExecution;
        assert_eq!(standard(F::GetShiftDecimal, se, State::InitializationMode, &e).0, Expect::Ok);
        // Listed in the state, but for no clock of this FMU: left open.
        assert_eq!(standard(F::SetIntervalDecimal, se, State::InitializationMode, &e).0, Expect::Either);
        // Not listed in the state at all.
        assert_eq!(standard(F::GetShiftDecimal, se, State::ClockActivationMode, &e).0, Expect::Error);
        // FMU states not offered: fmi3FreeFMUState(NULL) is ignored or refused.
        assert_eq!(standard(F::FreeFMUState, se, State::InitializationMode, &e).0, Expect::Either);
        assert_eq!(standard(F::GetFMUState, se, State::InitializationMode, &e).0, Expect::Error);
        e.vars.clear();
        assert_eq!(standard(F::GetShiftDecimal, se, State::InitializationMode, &e).0, Expect::Either);
    }
}
