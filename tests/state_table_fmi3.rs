//! The FMI 3.0 state machines written out from the standard's text and checked
//! call by call (issue 17): every one of the 75 `fmi3*` functions of
//! `fmi3Functions.h`, on every FMU of the library, for each kind of instance it
//! offers — Co-Simulation without event mode, Co-Simulation with
//! `eventModeUsed` (and `earlyReturnAllowed`), Model Exchange where declared,
//! Scheduled Execution (HelicopterControllerSE) — in every state that kind
//! reaches: Instantiated, Initialization Mode, Event Mode (Model Exchange;
//! Co-Simulation with event mode), Continuous-Time Mode (Model Exchange), Step
//! Mode (Co-Simulation), Clock Activation Mode (Scheduled Execution, §5.2.1),
//! Terminated.
//!
//! The expected table is [`standard`], from FMI 3.0 §2.3 (the common states:
//! super state "FMU State Setable", Instantiated, Initialization Mode, super
//! state "Initialized", Event Mode, Terminated, each with its list "Allowed
//! Function Calls"), §3.2 (Model Exchange: Continuous-Time Mode) and §4.2
//! (Co-Simulation: Step Mode); a function a state does not list is an error
//! there ("When detecting illegal arguments or a function call not allowed in
//! the current state according to the respective state machine, the FMU must
//! return fmi3Error", §2.2.3). It does not use fmukit's table
//! (`crates/fmukit/src/instance/allowed.rs`).
//!
//! Where the FMU deliberately answers otherwise, the cell is listed in
//! [`DIFFERENCES`] with the standard's answer, the FMU's and why: the test
//! asserts the FMU's answer there (so a change shows), and the list is for the
//! lead to decide on. One difference is general and not in the list: after
//! fmi3Error the standard moves the instance to Terminated (§2.3, "FMU State
//! Setable": "If any function called in super state FMUStateSetable returns
//! fmi3Error, the FMU enters state Terminated"), while these FMUs stay in the
//! state they were in, unchanged (checked here: a refused call leaves the
//! serialised FMU state byte for byte and the state as it was). An importer
//! that follows the standard only calls fmi3SetFMUState, fmi3Reset or
//! fmi3FreeInstance after an error, which works either way.
//!
//! Each call gets arguments legal for the state it is made in (the lists say
//! which variables may be set where: parameters in Instantiated and
//! Initialization Mode, inputs from Initialization Mode on; arrays are set and
//! got whole, nValues = their element count). The state is observed by calls
//! that change nothing: `fmi3GetFloat64` and `fmi3SetFloat64` with no
//! variables, and a refused `fmi3EnterInitializationMode`, whose message names
//! the state.

#[path = "common/fmi3.rs"]
mod fmi3;

use fmi3::api::*;

use fmi3::{boolean_starts, integer_starts, pick, real_starts, Family, Fmi3, Kind};
use heli_fmu::description::{Causality, Description};
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

// ------------------------------------------------------------------ the standard's table

/// The FMI 3.0 states these FMUs reach (Configuration, Reconfiguration,
/// Intermediate Update, Clock Update and Step Discarded Mode need structural
/// parameters, intermediate update, output clocks or a discarded step, none
/// of which they have).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum S {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    ClockActivationMode,
    Terminated,
}

fn states(kind: Kind) -> &'static [S] {
    use S::*;
    match kind {
        Kind::CoSimulation => &[Instantiated, InitializationMode, StepMode, Terminated],
        Kind::CoSimulationWithEvents => &[Instantiated, InitializationMode, EventMode, StepMode, Terminated],
        Kind::ModelExchange => &[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, Terminated],
        Kind::ScheduledExecution => &[Instantiated, InitializationMode, ClockActivationMode, Terminated],
    }
}

macro_rules! functions {
    ($($name:ident,)*) => {
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        enum F {
            $($name,)*
        }
        const FUNCTIONS: [F; 75] = [$(F::$name,)*];
    };
}

// The 75 functions of `fmi3Functions.h`, in its order.
functions! {
    GetVersion,
    SetDebugLogging,
    InstantiateModelExchange,
    InstantiateCoSimulation,
    InstantiateScheduledExecution,
    FreeInstance,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterEventMode,
    Terminate,
    Reset,
    GetFloat32,
    GetFloat64,
    GetInt8,
    GetUInt8,
    GetInt16,
    GetUInt16,
    GetInt32,
    GetUInt32,
    GetInt64,
    GetUInt64,
    GetBoolean,
    GetString,
    GetBinary,
    GetClock,
    SetFloat32,
    SetFloat64,
    SetInt8,
    SetUInt8,
    SetInt16,
    SetUInt16,
    SetInt32,
    SetUInt32,
    SetInt64,
    SetUInt64,
    SetBoolean,
    SetString,
    SetBinary,
    SetClock,
    GetNumberOfVariableDependencies,
    GetVariableDependencies,
    GetFMUState,
    SetFMUState,
    FreeFMUState,
    SerializedFMUStateSize,
    SerializeFMUState,
    DeserializeFMUState,
    GetDirectionalDerivative,
    GetAdjointDerivative,
    EnterConfigurationMode,
    ExitConfigurationMode,
    GetIntervalDecimal,
    GetIntervalFraction,
    GetShiftDecimal,
    GetShiftFraction,
    SetIntervalDecimal,
    SetIntervalFraction,
    SetShiftDecimal,
    SetShiftFraction,
    EvaluateDiscreteStates,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetContinuousStateDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    GetNumberOfEventIndicators,
    GetNumberOfContinuousStates,
    EnterStepMode,
    GetOutputDerivatives,
    DoStep,
    ActivateModelPartition,
}

/// What a call must answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Expect {
    Ok,
    Error,
    /// No status (a string, an instance, void): checked separately.
    NoStatus,
}

fn is_get(f: F) -> bool {
    use F::*;
    matches!(
        f,
        GetFloat32
            | GetFloat64
            | GetInt8
            | GetUInt8
            | GetInt16
            | GetUInt16
            | GetInt32
            | GetUInt32
            | GetInt64
            | GetUInt64
            | GetBoolean
            | GetString
            | GetBinary
    )
}

fn is_set(f: F) -> bool {
    use F::*;
    matches!(
        f,
        SetFloat32
            | SetFloat64
            | SetInt8
            | SetUInt8
            | SetInt16
            | SetUInt16
            | SetInt32
            | SetUInt32
            | SetInt64
            | SetUInt64
            | SetBoolean
            | SetString
            | SetBinary
    )
}

/// FMI 3.0: which functions an instance of `kind` may call in state `s`. The
/// FMUs declare (read from the XML text, see the last test): no clocks, no
/// structural parameters, `hasEventMode = true`, no `<ScheduledExecution>`, no
/// `maxOutputDerivativeOrder`, no `providesEvaluateDiscreteStates`, no event
/// indicators, `canGetAndSetFMUState` and `canSerializeFMUState` = true;
/// clocks only where `<ScheduledExecution>` is declared, for it alone: one
/// time-based input clock of constant interval, no shift, no
/// `supportsFraction`, no output clocks (so no Clock Update Mode).
fn standard(f: F, kind: Kind, s: S) -> Expect {
    use Expect::*;
    use F::*;
    use S::*;
    let legal = |states: &[S]| if states.contains(&s) { Ok } else { Error };
    let me = kind == Kind::ModelExchange;
    let events = kind == Kind::CoSimulationWithEvents;
    let se = kind == Kind::ScheduledExecution;
    match f {
        GetVersion
        | InstantiateModelExchange
        | InstantiateCoSimulation
        | InstantiateScheduledExecution
        | FreeInstance => NoStatus,
        // Super state FMU State Setable (every state here): fmi3SetDebugLogging,
        // fmi3Reset, fmi3FreeInstance and the six FMU-state functions.
        SetDebugLogging | Reset => Ok,
        GetFMUState | SetFMUState | FreeFMUState | SerializedFMUStateSize | SerializeFMUState | DeserializeFMUState => {
            Ok
        }
        // Instantiated: "Function fmi3EnterInitializationMode".
        EnterInitializationMode => legal(&[Instantiated]),
        // Initialization Mode: "Function fmi3ExitInitializationMode".
        ExitInitializationMode => legal(&[InitializationMode]),
        // Super state Initialized (Event, Continuous-Time, Step and Clock
        // Activation Mode): fmi3Terminate.
        Terminate => legal(&[EventMode, ContinuousTimeMode, StepMode, ClockActivationMode]),
        // §3.2 Continuous-Time Mode lists fmi3EnterEventMode (Model Exchange);
        // §4.2 Step Mode lists it for Co-Simulation, "must not be called, if
        // fmi3InstantiateCoSimulation signaled eventModeUsed = fmi3False".
        EnterEventMode if me => legal(&[ContinuousTimeMode]),
        EnterEventMode if events => legal(&[StepMode]),
        EnterEventMode => Error,
        // fmi3Get{VariableType}: Initialization, Event, Continuous-Time, Step
        // Mode and Terminated list it; Instantiated does not (its table of
        // equations names "Get variable start values", but its allowed calls do not).
        // Clock Activation Mode (§5.2.1) lists fmi3Get{VariableTypeExclClock}.
        f if is_get(f) => {
            legal(&[InitializationMode, EventMode, ContinuousTimeMode, StepMode, ClockActivationMode, Terminated])
        }
        // fmi3Set{VariableType}: Instantiated (initial = exact or approx: the
        // parameters), Initialization Mode (initial = exact, inputs), Event and
        // Step Mode (inputs, tunable parameters), Continuous-Time Mode
        // (continuous inputs and states), Clock Activation Mode (inputs,
        // tunable parameters; §5.2.1); not Terminated.
        f if is_set(f) => {
            legal(&[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, StepMode, ClockActivationMode])
        }
        // The constant clock of Scheduled Execution: §2.2.8's "Overview of
        // Clock types" lists fmi3GetInterval and fmi3GetShift in
        // Initialization Mode for it (whose list of §2.3.3 has them); Clock
        // Activation Mode allows fmi3GetInterval* for tunable and changing
        // clocks only (§5.2.1). No supportsFraction: no *Fraction.
        GetIntervalDecimal | GetShiftDecimal if se => legal(&[InitializationMode]),
        // No Co-Simulation or Model Exchange instance of these FMUs has a
        // clock, and the calls name none (nValueReferences = 0): where the
        // states list them they are empty and succeed — fmi3GetClock in Event
        // Mode (§2.3.5), fmi3GetIntervalDecimal in Initialization and Event
        // Mode (§2.3.3, §2.3.5), fmi3GetShiftDecimal in Initialization Mode
        // (§2.3.3). fmi3SetClock acts on input clocks in Event Mode, which
        // none has; no clock supports fractions or a settable interval or
        // shift (fixed and tunable clocks): those are refused everywhere.
        GetClock => legal(&[EventMode]),
        GetIntervalDecimal => legal(&[InitializationMode, EventMode]),
        GetShiftDecimal => legal(&[InitializationMode]),
        SetClock | GetIntervalFraction | GetShiftFraction | SetIntervalDecimal | SetIntervalFraction
        | SetShiftDecimal | SetShiftFraction => Error,
        // "must not be called if the FMU contains no structural parameter".
        EnterConfigurationMode | ExitConfigurationMode => Error,
        // §3.2 Continuous-Time Mode and §4.2 Step Mode list them (§5.2.1
        // Clock Activation Mode does not).
        GetNumberOfVariableDependencies | GetVariableDependencies => legal(&[ContinuousTimeMode, StepMode]),
        // Initialization, Event, Continuous-Time, Step Mode, Terminated ("No
        // restrictions"); Clock Activation Mode (§5.2.1).
        GetDirectionalDerivative | GetAdjointDerivative => {
            legal(&[InitializationMode, EventMode, ContinuousTimeMode, StepMode, ClockActivationMode, Terminated])
        }
        // A capability: "The FMU signals the support of fmi3EvaluateDiscreteStates
        // via the capability flag providesEvaluateDiscreteStates", not declared,
        // and then f_disc "cannot be called explicitly" (§2.2.8.3). Only Event
        // Mode lists it (§2.3.5; see DIFFERENCES).
        EvaluateDiscreteStates => Error,
        // Event Mode (Model Exchange, and Co-Simulation with event mode).
        UpdateDiscreteStates if me || events => legal(&[EventMode]),
        UpdateDiscreteStates => Error,
        // Model Exchange only.
        _ if !me
            && matches!(
                f,
                EnterContinuousTimeMode
                    | CompletedIntegratorStep
                    | SetTime
                    | SetContinuousStates
                    | GetContinuousStateDerivatives
                    | GetEventIndicators
                    | GetContinuousStates
                    | GetNominalsOfContinuousStates
                    | GetNumberOfEventIndicators
                    | GetNumberOfContinuousStates
            ) =>
        {
            Error
        }
        EnterContinuousTimeMode => legal(&[EventMode]),
        CompletedIntegratorStep | SetTime | SetContinuousStates => legal(&[ContinuousTimeMode]),
        GetContinuousStateDerivatives | GetEventIndicators | GetContinuousStates => {
            legal(&[InitializationMode, EventMode, ContinuousTimeMode, Terminated])
        }
        // Initialization Mode, super state Initialized, Terminated.
        GetNominalsOfContinuousStates => legal(&[InitializationMode, EventMode, ContinuousTimeMode, Terminated]),
        // Instantiated and Event Mode list them.
        GetNumberOfEventIndicators | GetNumberOfContinuousStates => legal(&[Instantiated, EventMode]),
        // Co-Simulation only.
        EnterStepMode if events => legal(&[EventMode]),
        EnterStepMode => Error,
        DoStep if kind.is_co_simulation() => legal(&[StepMode]),
        DoStep => Error,
        // Step Mode and Terminated, only up to maxOutputDerivativeOrder (not declared: 0).
        GetOutputDerivatives => Error,
        // Scheduled Execution only (§5.2.1: Clock Activation Mode).
        ActivateModelPartition if se => legal(&[ClockActivationMode]),
        ActivateModelPartition => Error,
        _ => unreachable!("{f:?}"),
    }
}

/// A cell where the FMU deliberately answers otherwise than [`standard`]:
/// `(function, Model Exchange or Co-Simulation (None: both), state, the FMU's
/// answer, why)`. The lead decides on each.
type Difference = (F, Option<bool>, S, Expect, &'static str);

const DIFFERENCES: &[Difference] = &[
    // More lenient.
    (F::EvaluateDiscreteStates, None, S::EventMode, Expect::Ok,
        "§2.3.5 Event Mode lists it and says that without providesEvaluateDiscreteStates the \
         \"function is ignored\": the FMU accepts and ignores it there; every other state refuses it"),
    (F::GetNumberOfVariableDependencies, None, S::InitializationMode, Expect::Ok,
        "§3.2/§4.2 list the dependency functions in Continuous-Time and Step Mode; the FMU answers wherever fmi3Get* is legal"),
    (F::GetNumberOfVariableDependencies, None, S::EventMode, Expect::Ok, "as above"),
    (F::GetNumberOfVariableDependencies, None, S::Terminated, Expect::Ok, "as above"),
    (F::GetVariableDependencies, None, S::InitializationMode, Expect::Ok, "as above"),
    (F::GetVariableDependencies, None, S::EventMode, Expect::Ok, "as above"),
    (F::GetVariableDependencies, None, S::Terminated, Expect::Ok, "as above"),
];

/// The cells of Scheduled Execution where the FMU answers otherwise (the
/// second field is unused: these are for Scheduled Execution instances only).
const SE_DIFFERENCES: &[Difference] = &[
    (
        F::GetNumberOfVariableDependencies,
        None,
        S::InitializationMode,
        Expect::Ok,
        "SE: no state of §5.2 lists the dependency functions; the FMU answers wherever fmi3Get* is legal",
    ),
    (F::GetNumberOfVariableDependencies, None, S::ClockActivationMode, Expect::Ok, "as above"),
    (F::GetNumberOfVariableDependencies, None, S::Terminated, Expect::Ok, "as above"),
    (F::GetVariableDependencies, None, S::InitializationMode, Expect::Ok, "as above"),
    (F::GetVariableDependencies, None, S::ClockActivationMode, Expect::Ok, "as above"),
    (F::GetVariableDependencies, None, S::Terminated, Expect::Ok, "as above"),
];

/// The FMU's documented answer where it differs from the standard.
fn difference(f: F, kind: Kind, s: S) -> Option<&'static Difference> {
    if kind == Kind::ScheduledExecution {
        return SE_DIFFERENCES.iter().find(|d| d.0 == f && d.2 == s);
    }
    let me = kind == Kind::ModelExchange;
    DIFFERENCES.iter().find(|d| d.0 == f && d.1.is_none_or(|m| m == me) && d.2 == s)
}

/// What the test expects: the standard, or the documented difference.
fn expected(f: F, kind: Kind, s: S) -> Expect {
    match difference(f, kind, s) {
        Some(d) => {
            assert_ne!(d.3, standard(f, kind, s), "{f:?} {kind:?} {s:?}: a listed difference that is none");
            d.3
        }
        None => standard(f, kind, s),
    }
}

/// The state an accepted call leads to (FMI 3.0 §2.3, §3.2, §4.2).
fn after(f: F, kind: Kind, s: S) -> S {
    match f {
        F::EnterInitializationMode => S::InitializationMode,
        F::ExitInitializationMode if kind == Kind::CoSimulation => S::StepMode,
        F::ExitInitializationMode if kind == Kind::ScheduledExecution => S::ClockActivationMode,
        F::ExitInitializationMode => S::EventMode,
        F::EnterEventMode => S::EventMode,
        F::Terminate => S::Terminated,
        F::Reset => S::Instantiated,
        F::EnterStepMode => S::StepMode,
        F::EnterContinuousTimeMode => S::ContinuousTimeMode,
        // The states handed to fmi3SetFMUState below were saved in `s` itself.
        _ => s,
    }
}

// ------------------------------------------------------------------ driving an instance

/// A fresh instance of `kind` brought into `s` by the standard's calls.
fn reach(d: &'static Description, kind: Kind, s: S) -> Fmi3 {
    let mut fmu = Fmi3::new(d, kind);
    if s == S::Instantiated {
        return fmu;
    }
    assert_eq!(unsafe { fmi3EnterInitializationMode(fmu.instance, 0, 0.0, 0.0, 0, 0.0) }, Status::Ok);
    if s == S::InitializationMode {
        return fmu;
    }
    assert_eq!(unsafe { fmi3ExitInitializationMode(fmu.instance) }, Status::Ok, "{}: {}", fmu.id(), fmu.last_message());
    match kind {
        Kind::CoSimulation => {
            assert_eq!(fmu.step(0.01).0, Status::Ok, "{}: {}", fmu.id(), fmu.last_message());
        }
        Kind::CoSimulationWithEvents => {
            // Event Mode after initialization, then a step and back into Event Mode.
            assert_eq!(fmu.update_discrete_states().0, Status::Ok);
            assert_eq!(unsafe { fmi3EnterStepMode(fmu.instance) }, Status::Ok);
            assert_eq!(fmu.step(0.01).0, Status::Ok, "{}: {}", fmu.id(), fmu.last_message());
            if s == S::EventMode {
                assert_eq!(unsafe { fmi3EnterEventMode(fmu.instance) }, Status::Ok, "{}", fmu.last_message());
            }
        }
        Kind::ModelExchange => {
            assert_eq!(fmu.update_discrete_states().0, Status::Ok);
            assert_eq!(unsafe { fmi3EnterContinuousTimeMode(fmu.instance) }, Status::Ok, "{}", fmu.last_message());
            assert_eq!(unsafe { fmi3SetTime(fmu.instance, 1e-3) }, Status::Ok);
            fmu.time = 1e-3;
            if s == S::EventMode {
                assert_eq!(unsafe { fmi3EnterEventMode(fmu.instance) }, Status::Ok, "{}", fmu.last_message());
            }
        }
        Kind::ScheduledExecution => {
            // The ticks at the start time and one interval later.
            for t in [0.0, fmu.interval()] {
                assert_eq!(fmu.activate(t), Status::Ok, "{}: {}", fmu.id(), fmu.last_message());
            }
        }
    }
    if s == S::Terminated {
        assert_eq!(unsafe { fmi3Terminate(fmu.instance) }, Status::Ok);
    }
    fmu
}

/// The state of the instance, observed by calls that change nothing.
fn observe(fmu: &Fmi3) -> S {
    let get = unsafe { fmi3GetFloat64(fmu.instance, null(), 0, null_mut(), 0) };
    let set = unsafe { fmi3SetFloat64(fmu.instance, null(), 0, null(), 0) };
    if get == Status::Error {
        assert_eq!(set, Status::Ok, "{}: fmi3GetFloat64 refused, fmi3SetFloat64 too", fmu.id());
        return S::Instantiated;
    }
    fmu.clear_log();
    let status = unsafe { fmi3EnterInitializationMode(fmu.instance, 0, 0.0, 0.0, 0, 0.0) };
    assert_eq!(
        status,
        Status::Error,
        "{}: fmi3GetFloat64 answered, so fmi3EnterInitializationMode must be refused",
        fmu.id()
    );
    let message = fmu.last_message();
    let name = message.split("in state \"").nth(1).and_then(|rest| rest.split('"').next()).unwrap_or("");
    let state = match name {
        "initialization mode" => S::InitializationMode,
        "event mode" => S::EventMode,
        "continuous-time mode" => S::ContinuousTimeMode,
        "step mode" => S::StepMode,
        "clock activation mode" => S::ClockActivationMode,
        "terminated" => S::Terminated,
        other => panic!("{}: no state named \"{other}\" ({message})", fmu.id()),
    };
    assert_eq!(
        set == Status::Error,
        state == S::Terminated,
        "{}: fmi3SetFloat64 in {state:?} returned {set:?}",
        fmu.id()
    );
    state
}

/// Legal arguments for a set of `family` in state `s`: a parameter before
/// initialization ends (an array where there is one), an input after; an
/// empty list where there is no such variable.
fn settable(d: &Description, s: S, family: Family) -> Option<fmi3::Var> {
    match s {
        S::Instantiated | S::InitializationMode => pick(d, Causality::Parameter, family, true),
        _ => pick(d, Causality::Input, family, false),
    }
}

/// A variable to get: an output for Float64, else a parameter of the family.
fn gettable(d: &Description, family: Family) -> Option<fmi3::Var> {
    match family {
        Family::Float64 => pick(d, Causality::Output, family, false),
        _ => pick(d, Causality::Parameter, family, false),
    }
}

fn vr_list(v: &Option<fmi3::Var>) -> (Vec<u32>, usize) {
    match v {
        Some(v) => (vec![v.vr], v.n()),
        None => (vec![], 0),
    }
}

/// A pointer to `v`'s data, or NULL for an empty list.
fn ptr<T>(v: &[T]) -> *const T {
    if v.is_empty() {
        null()
    } else {
        v.as_ptr()
    }
}

fn ptr_mut<T>(v: &mut [T]) -> *mut T {
    if v.is_empty() {
        null_mut()
    } else {
        v.as_mut_ptr()
    }
}

/// The (unknown, known) pair of a derivative call legal in `s`: ME `der(x1)`
/// by `x1` (Initialization Mode: by an input, §2.4.8: `x1` is an initial
/// unknown there, not a known); CS an output by an input.
fn derivative_pair(fmu: &Fmi3, s: S) -> (Vec<u32>, Vec<u32>) {
    let d = fmu.d;
    let input = pick(d, Causality::Input, Family::Float64, false).filter(|v| v.n() == 1);
    if fmu.kind == Kind::ModelExchange {
        let state = d.variables.continuous_states()[0].value_reference;
        let der = d.variables.all().iter().find(|v| v.derivative_of == Some(state)).unwrap().value_reference;
        let known = if s == S::InitializationMode { input.expect("an input").vr } else { state };
        return (vec![der], vec![known]);
    }
    if fmu.kind == Kind::ScheduledExecution && s == S::InitializationMode {
        // No scalar floating-point initial unknown there (the clocked outputs
        // are none, §2.4.8; Kd is an array): an empty call.
        return (vec![], vec![]);
    }
    // An output that is an initial unknown (the state outputs' start values are exact, issue 24).
    let output = fmi3::vars(d, Causality::Output, Family::Float64).into_iter().find(|v| {
        v.n() == 1
            && d.variables.by_value_reference(v.vr).unwrap().initial != Some(heli_fmu::description::Initial::Exact)
    });
    match (output, input) {
        (Some(o), Some(i)) => (vec![o.vr], vec![i.vr]),
        _ => (vec![], vec![]),
    }
}

/// Calls `f` on `fmu` (in state `s`) with legal arguments; `None` for the calls without a status.
fn call(fmu: &mut Fmi3, f: F, s: S) -> Option<Status> {
    use F::*;
    let d = fmu.d;
    let i = fmu.instance;
    let nx = d.variables.n_continuous_states();
    let clock = d.fmi3.clock.as_ref().map(|c| c.value_reference);
    let name = CString::new("another").unwrap();
    let token = CString::new(d.fmi3.instantiation_token).unwrap();
    let status = unsafe {
        match f {
            GetVersion => {
                assert_eq!(CStr::from_ptr(fmi3GetVersion()).to_str().unwrap(), "3.0");
                return None;
            }
            InstantiateModelExchange | InstantiateCoSimulation | InstantiateScheduledExecution => {
                // Another instance: made (NULL for Scheduled Execution and for
                // Model Exchange where it is not offered), freed, this one untouched.
                let other = match f {
                    InstantiateModelExchange => {
                        fmi3InstantiateModelExchange(name.as_ptr(), token.as_ptr(), null(), 0, 0, null_mut(), None)
                    }
                    InstantiateCoSimulation => fmi3InstantiateCoSimulation(
                        name.as_ptr(),
                        token.as_ptr(),
                        null(),
                        0,
                        0,
                        0,
                        0,
                        null(),
                        0,
                        null_mut(),
                        None,
                        None,
                    ),
                    _ => fmi3InstantiateScheduledExecution(
                        name.as_ptr(),
                        token.as_ptr(),
                        null(),
                        0,
                        0,
                        null_mut(),
                        None,
                        None,
                        None,
                        None,
                    ),
                };
                let offered = match f {
                    InstantiateModelExchange => d.info().model_exchange,
                    InstantiateCoSimulation => d.info().co_simulation,
                    _ => d.fmi3.xml.contains("<ScheduledExecution"),
                };
                assert_eq!(!other.is_null(), offered, "{}: {f:?}", fmu.id());
                fmi3FreeInstance(other);
                return None;
            }
            FreeInstance => {
                fmi3FreeInstance(i);
                fmu.instance = null_mut();
                return None;
            }
            SetDebugLogging => fmi3SetDebugLogging(i, 1, 0, null()),
            EnterInitializationMode => fmi3EnterInitializationMode(i, 0, 0.0, 0.0, 0, 0.0),
            ExitInitializationMode => fmi3ExitInitializationMode(i),
            EnterEventMode => fmi3EnterEventMode(i),
            Terminate => fmi3Terminate(i),
            Reset => {
                let status = fmi3Reset(i);
                if status == Status::Ok {
                    fmu.time = 0.0;
                }
                status
            }
            GetFloat64 => {
                let (vrs, n) = vr_list(&gettable(d, Family::Float64));
                let mut out = vec![0.0; n];
                fmi3GetFloat64(i, ptr(&vrs), vrs.len(), ptr_mut(&mut out), n)
            }
            GetInt32 => {
                let (vrs, n) = vr_list(&gettable(d, Family::Int32));
                let mut out = vec![0; n];
                fmi3GetInt32(i, ptr(&vrs), vrs.len(), ptr_mut(&mut out), n)
            }
            GetInt64 => {
                let (vrs, n) = vr_list(&gettable(d, Family::Int64));
                let mut out = vec![0; n];
                fmi3GetInt64(i, ptr(&vrs), vrs.len(), ptr_mut(&mut out), n)
            }
            GetBoolean => {
                let (vrs, n) = vr_list(&gettable(d, Family::Boolean));
                let mut out = vec![0; n];
                fmi3GetBoolean(i, ptr(&vrs), vrs.len(), ptr_mut(&mut out), n)
            }
            // The types no variable has: an empty list.
            GetFloat32 => fmi3GetFloat32(i, null(), 0, null_mut(), 0),
            GetInt8 => fmi3GetInt8(i, null(), 0, null_mut(), 0),
            GetUInt8 => fmi3GetUInt8(i, null(), 0, null_mut(), 0),
            GetInt16 => fmi3GetInt16(i, null(), 0, null_mut(), 0),
            GetUInt16 => fmi3GetUInt16(i, null(), 0, null_mut(), 0),
            GetUInt32 => fmi3GetUInt32(i, null(), 0, null_mut(), 0),
            GetUInt64 => fmi3GetUInt64(i, null(), 0, null_mut(), 0),
            GetString => fmi3GetString(i, null(), 0, null_mut(), 0),
            GetBinary => fmi3GetBinary(i, null(), 0, null_mut(), null_mut(), 0),
            SetFloat64 => {
                let v = settable(d, s, Family::Float64);
                let (vrs, _) = vr_list(&v);
                let values = v.as_ref().map(real_starts).unwrap_or_default();
                fmi3SetFloat64(i, ptr(&vrs), vrs.len(), ptr(&values), values.len())
            }
            SetInt32 => {
                let v = settable(d, s, Family::Int32);
                let (vrs, _) = vr_list(&v);
                let values = v.as_ref().map(integer_starts).unwrap_or_default();
                fmi3SetInt32(i, ptr(&vrs), vrs.len(), ptr(&values), values.len())
            }
            SetInt64 => {
                let v = settable(d, s, Family::Int64);
                let (vrs, _) = vr_list(&v);
                let values: Vec<i64> =
                    v.as_ref().map(integer_starts).unwrap_or_default().into_iter().map(i64::from).collect();
                fmi3SetInt64(i, ptr(&vrs), vrs.len(), ptr(&values), values.len())
            }
            SetBoolean => {
                let v = settable(d, s, Family::Boolean);
                let (vrs, _) = vr_list(&v);
                let values = v.as_ref().map(boolean_starts).unwrap_or_default();
                fmi3SetBoolean(i, ptr(&vrs), vrs.len(), ptr(&values), values.len())
            }
            SetFloat32 => fmi3SetFloat32(i, null(), 0, null(), 0),
            SetInt8 => fmi3SetInt8(i, null(), 0, null(), 0),
            SetUInt8 => fmi3SetUInt8(i, null(), 0, null(), 0),
            SetInt16 => fmi3SetInt16(i, null(), 0, null(), 0),
            SetUInt16 => fmi3SetUInt16(i, null(), 0, null(), 0),
            SetUInt32 => fmi3SetUInt32(i, null(), 0, null(), 0),
            SetUInt64 => fmi3SetUInt64(i, null(), 0, null(), 0),
            SetString => fmi3SetString(i, null(), 0, null(), 0),
            SetBinary => fmi3SetBinary(i, null(), 0, null(), null(), 0),
            // The FMU's clock where it has one (so that a refusal is not for a wrong reference).
            GetClock => match clock {
                Some(vr) => fmi3GetClock(i, &vr, 1, &mut 9),
                None => fmi3GetClock(i, null(), 0, null_mut()),
            },
            SetClock => match clock {
                Some(vr) => fmi3SetClock(i, &vr, 1, &1),
                None => fmi3SetClock(i, null(), 0, null()),
            },
            GetIntervalDecimal => match clock {
                Some(vr) => {
                    let (mut interval, mut qualifier) = (f64::NAN, 9);
                    let status = fmi3GetIntervalDecimal(i, &vr, 1, &mut interval, &mut qualifier);
                    if status == Status::Ok {
                        // The declared intervalDecimal; the first report is fmi3IntervalChanged (2).
                        assert_eq!((interval, qualifier), (d.fmi3.clock.as_ref().unwrap().interval, 2), "{}", fmu.id());
                    }
                    status
                }
                None => fmi3GetIntervalDecimal(i, null(), 0, null_mut(), null_mut()),
            },
            GetIntervalFraction => fmi3GetIntervalFraction(i, null(), 0, null_mut(), null_mut(), null_mut()),
            GetShiftDecimal => match clock {
                Some(vr) => {
                    let mut shift = f64::NAN;
                    let status = fmi3GetShiftDecimal(i, &vr, 1, &mut shift);
                    if status == Status::Ok {
                        assert_eq!(shift, 0.0, "{}: no shift declared", fmu.id());
                    }
                    status
                }
                None => fmi3GetShiftDecimal(i, null(), 0, null_mut()),
            },
            GetShiftFraction => fmi3GetShiftFraction(i, null(), 0, null_mut(), null_mut()),
            SetIntervalDecimal => fmi3SetIntervalDecimal(i, null(), 0, null()),
            SetIntervalFraction => fmi3SetIntervalFraction(i, null(), 0, null(), null()),
            SetShiftDecimal => fmi3SetShiftDecimal(i, null(), 0, null()),
            SetShiftFraction => fmi3SetShiftFraction(i, null(), 0, null(), null()),
            EnterConfigurationMode => fmi3EnterConfigurationMode(i),
            ExitConfigurationMode => fmi3ExitConfigurationMode(i),
            GetNumberOfVariableDependencies | GetVariableDependencies => {
                let output = pick(d, Causality::Output, Family::Float64, false).expect("an output").vr;
                let mut n = usize::MAX;
                let counted = fmi3GetNumberOfVariableDependencies(i, output, &mut n);
                if f == GetNumberOfVariableDependencies {
                    counted
                } else {
                    let n = if counted == Status::Ok { n } else { 0 };
                    let (mut a, mut b, mut c, mut k) = (vec![0usize; n], vec![0u32; n], vec![0usize; n], vec![0i32; n]);
                    fmi3GetVariableDependencies(
                        i,
                        output,
                        ptr_mut(&mut a),
                        ptr_mut(&mut b),
                        ptr_mut(&mut c),
                        ptr_mut(&mut k),
                        n,
                    )
                }
            }
            GetFMUState | SetFMUState | FreeFMUState | SerializedFMUStateSize | SerializeFMUState => {
                let mut state: Fmi3FmuState = null_mut();
                let got = fmi3GetFMUState(i, &mut state);
                let status = match f {
                    GetFMUState => got,
                    SetFMUState => fmi3SetFMUState(i, state),
                    FreeFMUState => fmi3FreeFMUState(i, &mut state),
                    SerializedFMUStateSize => fmi3SerializedFMUStateSize(i, state, &mut 0),
                    _ => {
                        let mut size = 0;
                        fmi3SerializedFMUStateSize(i, state, &mut size);
                        let mut bytes = vec![0u8; size];
                        fmi3SerializeFMUState(i, state, bytes.as_mut_ptr(), size)
                    }
                };
                if !state.is_null() {
                    assert_eq!(fmi3FreeFMUState(i, &mut state), Status::Ok);
                }
                status
            }
            DeserializeFMUState => {
                let blob = fmu.blob();
                let mut state: Fmi3FmuState = null_mut();
                let status = fmi3DeserializeFMUState(i, blob.as_ptr(), blob.len(), &mut state);
                if !state.is_null() {
                    assert_eq!(fmi3FreeFMUState(i, &mut state), Status::Ok);
                }
                status
            }
            GetDirectionalDerivative | GetAdjointDerivative => {
                let (unknowns, knowns) = derivative_pair(fmu, s);
                let seed = vec![1.0; if f == GetDirectionalDerivative { knowns.len() } else { unknowns.len() }];
                let mut out = vec![0.0; if f == GetDirectionalDerivative { unknowns.len() } else { knowns.len() }];
                let call =
                    if f == GetDirectionalDerivative { fmi3GetDirectionalDerivative } else { fmi3GetAdjointDerivative };
                call(
                    i,
                    ptr(&unknowns),
                    unknowns.len(),
                    ptr(&knowns),
                    knowns.len(),
                    ptr(&seed),
                    seed.len(),
                    ptr_mut(&mut out),
                    out.len(),
                )
            }
            EvaluateDiscreteStates => fmi3EvaluateDiscreteStates(i),
            UpdateDiscreteStates => fmu.update_discrete_states().0,
            EnterContinuousTimeMode => fmi3EnterContinuousTimeMode(i),
            CompletedIntegratorStep => {
                let (mut event, mut terminate) = (9u8, 9u8);
                let status = fmi3CompletedIntegratorStep(i, 1, &mut event, &mut terminate);
                if status == Status::Ok {
                    assert_eq!((event, terminate), (0, 0), "{}: no step events, no termination", fmu.id());
                }
                status
            }
            SetTime => fmi3SetTime(i, fmu.time),
            SetContinuousStates => {
                let mut x = vec![0.0; nx];
                // The current states where the call is legal (elsewhere zeros:
                // reading them first would build the model, which changes the blob).
                if s == S::ContinuousTimeMode {
                    assert_eq!(fmi3GetContinuousStates(i, ptr_mut(&mut x), nx), Status::Ok);
                }
                fmi3SetContinuousStates(i, ptr(&x), nx)
            }
            GetContinuousStateDerivatives | GetContinuousStates | GetNominalsOfContinuousStates => {
                let mut x = vec![0.0; nx];
                let p = ptr_mut(&mut x);
                match f {
                    GetContinuousStateDerivatives => fmi3GetContinuousStateDerivatives(i, p, nx),
                    GetContinuousStates => fmi3GetContinuousStates(i, p, nx),
                    _ => fmi3GetNominalsOfContinuousStates(i, p, nx),
                }
            }
            GetEventIndicators => fmi3GetEventIndicators(i, null_mut(), 0),
            GetNumberOfEventIndicators | GetNumberOfContinuousStates => {
                let mut n = usize::MAX;
                let status = if f == GetNumberOfEventIndicators {
                    fmi3GetNumberOfEventIndicators(i, &mut n)
                } else {
                    fmi3GetNumberOfContinuousStates(i, &mut n)
                };
                if status == Status::Ok {
                    assert_eq!(n, if f == GetNumberOfEventIndicators { 0 } else { nx }, "{}: {f:?}", fmu.id());
                }
                status
            }
            EnterStepMode => fmi3EnterStepMode(i),
            GetOutputDerivatives => {
                let output = pick(d, Causality::Output, Family::Float64, false).expect("an output");
                let mut value = 0.0;
                fmi3GetOutputDerivatives(i, &output.vr, 1, &1, &mut value, 1)
            }
            DoStep => {
                let (status, early, _, last) = fmu.step(0.01);
                if status == Status::Ok && !early {
                    assert!((last - (fmu.time)).abs() < 1e-15);
                }
                status
            }
            // The next tick where the FMU has a clock (reach() activated the
            // start time and one interval later in Clock Activation Mode).
            ActivateModelPartition => match clock {
                Some(vr) => fmi3ActivateModelPartition(i, vr, fmu.time + fmu.interval()),
                None => fmi3ActivateModelPartition(i, 0, 0.0),
            },
        }
    };
    Some(status)
}

/// One cell of the table: `f` in state `s` on `fmu` (in `s`), status and
/// resulting state checked; a refused call must change nothing.
fn check(fmu: &mut Fmi3, f: F, s: S) {
    let kind = fmu.kind;
    let expect = expected(f, kind, s);
    let before = (expect == Expect::Error).then(|| fmu.blob());
    let what = format!("{}: fmi3{f:?} in {s:?}", fmu.id());
    fmu.clear_log();
    let Some(status) = call(fmu, f, s) else {
        assert_eq!(expect, Expect::NoStatus, "{what}");
        if !fmu.instance.is_null() {
            assert_eq!(observe(fmu), s, "{what}: the state changed");
        }
        return;
    };
    let message = fmu.last_message();
    let wanted = match expect {
        Expect::Ok => Status::Ok,
        Expect::Error => Status::Error,
        Expect::NoStatus => panic!("{what}: returned {status:?}, but has no status"),
    };
    let note = difference(f, kind, s).map_or(String::new(), |d| format!(" (a documented difference: {})", d.4));
    if status != wanted {
        // Collected, so that one run lists every cell that disagrees.
        MISMATCHES.with(|m| {
            m.borrow_mut()
                .push(format!("{what}: returned {status:?}, the table says {expect:?}{note} (last message: {message})"))
        });
        return;
    }
    if status == Status::Ok {
        assert_eq!(observe(fmu), after(f, kind, s), "{what}: accepted, but left the instance in the wrong state");
    } else {
        assert!(!message.is_empty(), "{what}: refused without a message");
        assert_eq!(observe(fmu), s, "{what}: refused, but the state changed");
        if let Some(before) = before {
            assert!(before == fmu.blob(), "{what}: refused, but the serialised FMU state changed");
        }
    }
}

thread_local! {
    static MISMATCHES: std::cell::RefCell<Vec<String>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Fails with every cell whose status disagreed with the table.
fn no_mismatches() {
    let all = MISMATCHES.with(|m| std::mem::take(&mut *m.borrow_mut()));
    assert!(all.is_empty(), "{} cells disagree with the table:\n{}", all.len(), all.join("\n"));
}

fn every_fmu() -> impl Iterator<Item = &'static Description> {
    fmi3::every_fmu()
}

/// Every function, each on a fresh instance prepared by `prepare` (in `s`).
fn row(s: S, prepare: impl Fn() -> Fmi3) {
    for f in FUNCTIONS {
        let mut fmu = prepare();
        assert_eq!(observe(&fmu), s, "{}: not in {s:?} before {f:?}", fmu.id());
        check(&mut fmu, f, s);
    }
}

#[test]
fn every_fmi3_function_in_every_state_answers_as_the_standard_says() {
    for d in every_fmu() {
        for kind in fmi3::kinds(d) {
            for &s in states(kind) {
                row(s, || reach(d, kind, s));
            }
        }
    }
    no_mismatches();
}

/// The same after a refused call (the FMU stays where it was, see the module comment).
#[test]
fn after_a_refused_call_the_same_fmi3_calls_are_legal() {
    for d in every_fmu() {
        for kind in fmi3::kinds(d) {
            for &s in states(kind) {
                row(s, || {
                    let mut fmu = reach(d, kind, s);
                    let refused =
                        if s == S::Instantiated { F::ExitInitializationMode } else { F::EnterInitializationMode };
                    assert_eq!(call(&mut fmu, refused, s), Some(Status::Error));
                    fmu
                });
            }
        }
    }
    no_mismatches();
}

/// `fmi3Reset` from every state: the row of Instantiated.
#[test]
fn after_fmi3_reset_from_every_state_the_instance_is_instantiated() {
    for d in every_fmu() {
        for kind in fmi3::kinds(d) {
            for &s in states(kind) {
                row(S::Instantiated, || {
                    let mut fmu = reach(d, kind, s);
                    assert_eq!(unsafe { fmi3Reset(fmu.instance) }, Status::Ok);
                    fmu.time = 0.0;
                    fmu
                });
            }
        }
    }
    no_mismatches();
}

/// The capability flags and structure the table relies on, read from the FMI 3.0 XML text.
#[test]
fn the_fmi3_capability_flags_are_as_the_table_assumes() {
    for d in every_fmu() {
        let xml = d.fmi3.xml;
        let id = d.model_identifier();
        for element in ["<CoSimulation", "<ModelExchange", "<ScheduledExecution"] {
            let Some(tag) = xml.split(element).nth(1) else {
                assert!(element != "<CoSimulation" || !d.info().co_simulation, "{id}: no <CoSimulation>");
                assert!(element != "<ModelExchange" || !d.info().model_exchange, "{id}");
                assert!(element != "<ScheduledExecution" || d.fmi3.clock.is_none(), "{id}");
                continue;
            };
            let tag = &tag[..tag.find('>').unwrap()];
            assert!(tag.contains("canGetAndSetFMUState=\"true\""), "{id} {element}");
            assert!(tag.contains("canSerializeFMUState=\"true\""), "{id} {element}");
            assert!(!tag.contains("providesEvaluateDiscreteStates=\"true\""), "{id} {element}");
            assert!(!tag.contains("maxOutputDerivativeOrder"), "{id} {element}");
            if element == "<CoSimulation" {
                assert!(tag.contains("hasEventMode=\"true\""), "{id}");
            }
        }
        // Clocks serve Scheduled Execution only (HelicopterController's sample).
        assert_eq!(xml.contains("<Clock"), xml.contains("<ScheduledExecution"), "{id}");
        assert!(!xml.contains("structuralParameter"), "{id}");
        assert!(!xml.contains("<EventIndicator"), "{id}");
    }
}

/// The list of differences names real cells (a typo would silently widen nothing).
#[test]
fn every_documented_difference_is_a_reachable_cell() {
    for &(f, _, s, answer, why) in SE_DIFFERENCES {
        assert!(states(Kind::ScheduledExecution).contains(&s), "{f:?} in {s:?}: not a state of Scheduled Execution");
        assert_ne!(standard(f, Kind::ScheduledExecution, s), answer, "{f:?} in {s:?}: {why}: no difference");
    }
    for &(f, me, s, answer, why) in DIFFERENCES {
        let kinds: Vec<Kind> = [Kind::CoSimulation, Kind::CoSimulationWithEvents, Kind::ModelExchange]
            .into_iter()
            .filter(|k| me.is_none_or(|m| m == (*k == Kind::ModelExchange)))
            .filter(|k| states(*k).contains(&s))
            .collect();
        assert!(!kinds.is_empty(), "{f:?} in {s:?}: no kind reaches it");
        assert!(kinds.iter().any(|&k| standard(f, k, s) != answer), "{f:?} in {s:?}: {why}: no difference");
    }
}
