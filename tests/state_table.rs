//! The Co-Simulation state table of FMI 2.0 (section 4.2.4, "State Machine of
//! Calling Sequence from Master to Slave"), written out here from the
//! standard's text and checked call by call: every one of the 44 `fmi2*`
//! functions, on a Co-Simulation instance of every FMU of the library, in every
//! state a Co-Simulation instance of these FMUs can reach (instantiated,
//! initialization mode, step complete, terminated), also right after a refused
//! call and right after `fmi2Reset` from each of them.
//!
//! Each call gets legal arguments for the state it is made in (the footnotes of
//! the table say which variables are legal where); the status must be the one
//! the table gives, and afterwards the instance must be in the state the call
//! leads to — or, if it was refused, in the state it was in, with nothing
//! changed (its whole serialised FMU state bit for bit, and the same calls
//! legal next). The state is observed with three calls that change nothing:
//! `fmi2GetReal` with no variables (legal from initialization mode on),
//! `fmi2GetRealStatus(fmi2LastSuccessfulTime)` (legal after initialization) and
//! `fmi2SetReal` with no variables (legal until terminated).
//!
//! The expected table is independent of fmukit's
//! (`crates/fmukit/src/instance/allowed.rs` is not used). The standard's states `stepInProgress`, `stepFailed`,
//! `stepCanceled`, `error` and `fatal` are not reachable: `fmi2DoStep` is
//! synchronous (`canRunAsynchronuously` is not declared, so false) and never
//! returns fmi2Pending or fmi2Discard, and after fmi2Error these FMUs stay in the
//! state they were in (the standard leaves the instance to the master after an
//! error: "the simulation cannot be continued with this FMU instance" binds the
//! master, so refusing a call and staying usable is allowed; that is what the
//! "after a refused call" rows check).
//!
//! The last test checks `fmi2Reset`: from every state, after stepping with
//! changed parameters and inputs, every parameter and input reads back as the
//! start value in the FMU's `modelDescription.xml`, parsed here from the XML
//! text (not from the variable table it is generated from).

mod common;

use common::Logger;
use heli_fmu::description::{Causality, Description, ValueType, Variable};
use heli_fmu::fmi2::exports::*;
use heli_fmu::models;
use std::collections::HashMap;
use std::ffi::CStr;
use std::ptr::{null, null_mut};

// ------------------------------------------------------------------ the FMU under test

struct Fmu {
    d: &'static Description,
    c: Fmi2Component,
    logger: Logger,
    /// The model time as the test drove it.
    time: f64,
}

impl Fmu {
    fn new(d: &'static Description) -> Fmu {
        let logger = Logger::new();
        let c = logger.instantiate("table", FMI2_CO_SIMULATION, d.guid, true);
        assert!(!c.is_null(), "{}: fmi2Instantiate failed", d.model_identifier());
        Fmu { d, c, logger, time: 0.0 }
    }

    fn id(&self) -> &'static str {
        self.d.model_identifier()
    }

    fn last_message(&self) -> String {
        self.logger.last().map(|(_, _, message)| message).unwrap_or_default()
    }

    /// The whole instance as the FMU serialises it (a refused call must leave it bit for bit).
    fn blob(&self) -> Vec<u8> {
        let mut state: Fmi2FmuState = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut state) }, Status::Ok, "{}: fmi2GetFMUstate", self.id());
        let mut size = 0;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(self.c, state, &mut size) }, Status::Ok);
        let mut bytes = vec![0 as Fmi2Byte; size];
        assert_eq!(unsafe { fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr(), size) }, Status::Ok);
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut state) }, Status::Ok);
        bytes.into_iter().map(|b| b as u8).collect()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        if !self.c.is_null() {
            unsafe { fmi2FreeInstance(self.c) };
        }
    }
}

fn every_fmu() -> impl Iterator<Item = &'static Description> {
    models::ALL.into_iter().map(|m| m.description())
}

// ------------------------------------------------------------------ the standard's table

/// The Co-Simulation states of FMI 2.0 that these FMUs reach.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum S {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
}

const STATES: [S; 4] = [S::Instantiated, S::InitializationMode, S::StepComplete, S::Terminated];

/// Declares the enum `F` of the given functions and `FUNCTIONS`, all of them in order,
/// from one list.
macro_rules! functions {
    ($($name:ident,)*) => {
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        enum F {
            $($name,)*
        }
        const FUNCTIONS: [F; 44] = [$(F::$name,)*];
    };
}

// The 44 functions of the FMI 2.0 C API (`fmi2Functions.h`).
functions! {
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

/// What a call must answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Expect {
    Ok,
    Error,
    /// fmi2OK with the value, or fmi2Discard: "fmi2Discard is returned also if
    /// the slave is not able to return the required status information"
    /// (section 2.1.3, Co-Simulation).
    OkOrDiscard,
    /// fmi2Discard: status information that cannot exist here.
    Discard,
    /// No status (void, or a string): checked separately.
    NoStatus,
}

/// The capability flags of the `<CoSimulation>` element the table's
/// derivative functions depend on, read from the XML text.
struct Capabilities {
    can_interpolate_inputs: bool,
    max_output_derivative_order: u32,
    can_run_asynchronously: bool,
}

fn capabilities(d: &Description) -> Capabilities {
    let element = d.xml.split("<CoSimulation").nth(1).expect("a <CoSimulation> element");
    let element = &element[..element.find('>').expect("closed")];
    Capabilities {
        can_interpolate_inputs: attribute(element, "canInterpolateInputs").as_deref() == Some("true"),
        max_output_derivative_order: attribute(element, "maxOutputDerivativeOrder").map_or(0, |v| v.parse().unwrap()),
        can_run_asynchronously: attribute(element, "canRunAsynchronuously").as_deref() == Some("true"),
    }
}

/// FMI 2.0, section 4.2.4: which functions may be called in which state. An
/// "x" in the table is `Ok` here (with arguments the footnotes allow); an
/// empty cell is `Error`. Footnotes, as they restrict the variables:
/// 1 (SetXXX, instantiated): variables with variability ≠ constant and
///   initial = exact or approx — here the parameters;
/// 2 (GetXXX, initialization mode): outputs;
/// 3 (SetXXX, initialization mode): variables with initial = exact, or inputs;
/// 6 (SetXXX, step complete): inputs, or tunable parameters (none here);
/// 7, 8 (error, stepFailed, stepCanceled): unreachable here.
fn standard(f: F, s: S, caps: &Capabilities) -> Expect {
    use Expect::*;
    use S::*;
    let legal = |states: &[S]| if states.contains(&s) { Ok } else { Error };
    match f {
        // No instance argument: return their strings in every state.
        F::GetTypesPlatform | F::GetVersion => NoStatus,
        // Only in the state "start and end" (checked by the test of its own below).
        F::Instantiate => NoStatus,
        // Legal in every state but stepInProgress (void).
        F::FreeInstance => NoStatus,
        F::SetDebugLogging | F::Reset => Ok,
        F::SetupExperiment | F::EnterInitializationMode => legal(&[Instantiated]),
        F::ExitInitializationMode => legal(&[InitializationMode]),
        // stepComplete (and stepFailed, stepCanceled).
        F::Terminate => legal(&[StepComplete]),
        F::GetReal | F::GetInteger | F::GetBoolean | F::GetString => {
            legal(&[InitializationMode, StepComplete, Terminated])
        }
        F::SetReal | F::SetInteger | F::SetBoolean | F::SetString => {
            legal(&[Instantiated, InitializationMode, StepComplete])
        }
        // Every state but stepInProgress (canGetAndSetFMUstate, canSerializeFMUstate: checked below).
        F::GetFmuState
        | F::SetFmuState
        | F::FreeFmuState
        | F::SerializedFmuStateSize
        | F::SerializeFmuState
        | F::DeSerializeFmuState => Ok,
        F::GetDirectionalDerivative => legal(&[InitializationMode, StepComplete, Terminated]),
        // Only "if canInterpolateInputs = fmi2True" (section 4.2.2).
        F::SetRealInputDerivatives if !caps.can_interpolate_inputs => Error,
        F::SetRealInputDerivatives => legal(&[Instantiated, InitializationMode, StepComplete]),
        // Order 1 is legal only if maxOutputDerivativeOrder >= 1.
        F::GetRealOutputDerivatives if caps.max_output_derivative_order == 0 => Error,
        F::GetRealOutputDerivatives => legal(&[StepComplete, Terminated]),
        F::DoStep => legal(&[StepComplete]),
        // Only in stepInProgress, which exists only for asynchronous slaves.
        F::CancelStep if caps.can_run_asynchronously => unreachable!("an asynchronous FMU"),
        F::CancelStep => Error,
        // stepComplete, stepInProgress, stepFailed, terminated: the kinds with a
        // value (fmi2DoStepStatus, fmi2LastSuccessfulTime, fmi2Terminated,
        // fmi2PendingStatus) may be answered or discarded; FMI 2.0 defines no
        // Integer status kind, so fmi2GetIntegerStatus can only discard.
        F::GetStatus | F::GetRealStatus | F::GetBooleanStatus | F::GetStringStatus => {
            match legal(&[StepComplete, Terminated]) {
                Ok => OkOrDiscard,
                other => other,
            }
        }
        F::GetIntegerStatus => match legal(&[StepComplete, Terminated]) {
            Ok => Discard,
            other => other,
        },
        // Model Exchange functions (chapter 3) are no part of the Co-Simulation table.
        F::EnterEventMode
        | F::NewDiscreteStates
        | F::EnterContinuousTimeMode
        | F::CompletedIntegratorStep
        | F::SetTime
        | F::SetContinuousStates
        | F::GetDerivatives
        | F::GetEventIndicators
        | F::GetContinuousStates
        | F::GetNominalsOfContinuousStates => Error,
    }
}

/// The state an accepted call leads to (figure of section 4.2.4).
fn after(f: F, s: S) -> S {
    match f {
        F::EnterInitializationMode => S::InitializationMode,
        F::ExitInitializationMode => S::StepComplete,
        F::Terminate => S::Terminated,
        F::Reset => S::Instantiated,
        // The states handed to fmi2SetFMUstate below were saved in `s` itself.
        _ => s,
    }
}

// ------------------------------------------------------------------ driving an instance

/// Brings a fresh instance into `s` by the standard's calls.
fn reach(d: &'static Description, s: S) -> Fmu {
    let mut fmu = Fmu::new(d);
    if s == S::Instantiated {
        return fmu;
    }
    assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
    if s == S::InitializationMode {
        return fmu;
    }
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::Ok, "{}: {}", fmu.id(), fmu.last_message());
    assert_eq!(unsafe { fmi2DoStep(fmu.c, 0.0, 0.01, 1) }, Status::Ok, "{}: {}", fmu.id(), fmu.last_message());
    fmu.time = 0.01;
    if s == S::Terminated {
        assert_eq!(unsafe { fmi2Terminate(fmu.c) }, Status::Ok);
    }
    fmu
}

/// The state of the instance, observed by calls that change nothing.
fn observe(fmu: &Fmu) -> S {
    let get = unsafe { fmi2GetReal(fmu.c, null(), 0, null_mut()) };
    let mut t = f64::NAN;
    let status = unsafe { fmi2GetRealStatus(fmu.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) };
    let set = unsafe { fmi2SetReal(fmu.c, null(), 0, null()) };
    match (get, status, set) {
        (Status::Error, Status::Error, Status::Ok) => S::Instantiated,
        (Status::Ok, Status::Error, Status::Ok) => S::InitializationMode,
        (Status::Ok, Status::Ok, Status::Ok) => S::StepComplete,
        (Status::Ok, Status::Ok, Status::Error) => S::Terminated,
        other => panic!("{}: no FMI 2.0 Co-Simulation state answers {other:?}", fmu.id()),
    }
}

/// A variable of `d` with this causality and base type (Enumerations are Integer).
fn pick(d: &Description, causality: Causality, family: ValueType) -> Option<&Variable> {
    let same = |t: ValueType| match (t, family) {
        (ValueType::Enumeration(_), ValueType::Integer) => true,
        (a, b) => a == b,
    };
    d.variables.all().iter().find(|v| v.causality == causality && same(v.value_type))
}

fn start_of(v: &Variable) -> heli_fmu::description::Start {
    v.start.unwrap_or_else(|| panic!("{} has no start value", v.name))
}

/// A variable the footnotes allow `fmi2SetXXX` for in state `s` (a parameter
/// before initialization ends, an input after; in terminated, where no set is
/// legal, the arguments of step complete), with a legal value; `None`: no such
/// variable, the call is made with no variables.
fn settable(d: &Description, s: S, family: ValueType) -> Option<&Variable> {
    match s {
        S::Instantiated | S::InitializationMode => pick(d, Causality::Parameter, family),
        S::StepComplete | S::Terminated => pick(d, Causality::Input, family),
    }
}

/// Calls `f` on `fmu` (in state `s`) with legal arguments; `None` for the calls without a status.
fn call(fmu: &mut Fmu, f: F, s: S) -> Option<Status> {
    use heli_fmu::description::Start;
    let d = fmu.d;
    let c = fmu.c;
    let output = pick(d, Causality::Output, ValueType::Real).map(|v| v.value_reference);
    let input = pick(d, Causality::Input, ValueType::Real).map(|v| v.value_reference);
    let n_states = d.variables.all().iter().filter(|v| v.derivative_of.is_some()).count();
    // (pointer, length) of an optional single value reference.
    let one = |vr: &Option<u32>| -> (*const u32, usize) {
        match vr {
            Some(vr) => (vr as *const u32, 1),
            None => (null(), 0),
        }
    };
    let status = unsafe {
        match f {
            F::GetTypesPlatform => {
                assert_eq!(CStr::from_ptr(fmi2GetTypesPlatform()).to_str(), Ok("default"));
                return None;
            }
            F::GetVersion => {
                assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str(), Ok("2.0"));
                return None;
            }
            F::Instantiate => {
                // A second instance beside this one (instantiation is the state
                // "start and end" of a new instance): it must not affect this one.
                let other = Fmu::new(d);
                drop(other);
                return None;
            }
            F::FreeInstance => {
                fmi2FreeInstance(c);
                fmu.c = null_mut();
                return None;
            }
            F::SetDebugLogging => fmi2SetDebugLogging(c, 1, 0, null()),
            F::SetupExperiment => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            F::EnterInitializationMode => fmi2EnterInitializationMode(c),
            F::ExitInitializationMode => fmi2ExitInitializationMode(c),
            F::Terminate => fmi2Terminate(c),
            F::Reset => fmi2Reset(c),
            F::GetReal => {
                let (vr, n) = one(&output);
                fmi2GetReal(c, vr, n, &mut 0.0)
            }
            F::GetInteger => {
                let vr = pick(d, Causality::Output, ValueType::Integer).map(|v| v.value_reference);
                let (vr, n) = one(&vr);
                fmi2GetInteger(c, vr, n, &mut 0)
            }
            F::GetBoolean => {
                let vr = pick(d, Causality::Output, ValueType::Boolean).map(|v| v.value_reference);
                let (vr, n) = one(&vr);
                fmi2GetBoolean(c, vr, n, &mut 0)
            }
            // No String variables: the legal call names none.
            F::GetString => fmi2GetString(c, null(), 0, null_mut()),
            F::SetReal => match settable(d, s, ValueType::Real) {
                Some(v) => {
                    let value = match v.causality {
                        Causality::Parameter => match start_of(v) {
                            Start::Real(x) => x,
                            other => panic!("{}: {other:?}", v.name),
                        },
                        _ => 0.25,
                    };
                    fmi2SetReal(c, &v.value_reference, 1, &value)
                }
                None => fmi2SetReal(c, null(), 0, null()),
            },
            F::SetInteger => match settable(d, s, ValueType::Integer) {
                Some(v) => match start_of(v) {
                    Start::Integer(n) => fmi2SetInteger(c, &v.value_reference, 1, &n),
                    other => panic!("{}: {other:?}", v.name),
                },
                None => fmi2SetInteger(c, null(), 0, null()),
            },
            F::SetBoolean => match settable(d, s, ValueType::Boolean) {
                Some(v) => match start_of(v) {
                    Start::Boolean(b) => fmi2SetBoolean(c, &v.value_reference, 1, &(b as Fmi2Boolean)),
                    other => panic!("{}: {other:?}", v.name),
                },
                None => fmi2SetBoolean(c, null(), 0, null()),
            },
            F::SetString => fmi2SetString(c, null(), 0, null()),
            F::GetFmuState => {
                let mut state: Fmi2FmuState = null_mut();
                let status = fmi2GetFMUstate(c, &mut state);
                if status == Status::Ok {
                    assert!(!state.is_null());
                    assert_eq!(fmi2FreeFMUstate(c, &mut state), Status::Ok);
                }
                status
            }
            F::SetFmuState | F::FreeFmuState | F::SerializedFmuStateSize | F::SerializeFmuState => {
                // A state of this instance, saved in this state (GetFMUstate is legal everywhere).
                let mut state: Fmi2FmuState = null_mut();
                assert_eq!(fmi2GetFMUstate(c, &mut state), Status::Ok);
                let status = match f {
                    F::SetFmuState => fmi2SetFMUstate(c, state),
                    F::FreeFmuState => fmi2FreeFMUstate(c, &mut state),
                    F::SerializedFmuStateSize => {
                        let mut size = 0;
                        let status = fmi2SerializedFMUstateSize(c, state, &mut size);
                        assert!(status != Status::Ok || size > 0);
                        status
                    }
                    _ => {
                        let mut size = 0;
                        assert_eq!(fmi2SerializedFMUstateSize(c, state, &mut size), Status::Ok);
                        let mut bytes = vec![0 as Fmi2Byte; size];
                        fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size)
                    }
                };
                if !state.is_null() {
                    assert_eq!(fmi2FreeFMUstate(c, &mut state), Status::Ok);
                }
                status
            }
            F::DeSerializeFmuState => {
                let bytes = fmu.blob();
                let mut state: Fmi2FmuState = null_mut();
                let status = fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), bytes.len(), &mut state);
                if status == Status::Ok {
                    assert_eq!(fmi2FreeFMUstate(c, &mut state), Status::Ok);
                }
                status
            }
            F::GetDirectionalDerivative => {
                let (unknown, n_unknown) = one(&output);
                let (known, n_known) = one(&input);
                let mut result = f64::NAN;
                fmi2GetDirectionalDerivative(c, unknown, n_unknown, known, n_known, &1.5, &mut result)
            }
            F::EnterEventMode => fmi2EnterEventMode(c),
            F::NewDiscreteStates => {
                let mut info = EventInfo {
                    new_discrete_states_needed: 0,
                    terminate_simulation: 0,
                    nominals_of_continuous_states_changed: 0,
                    values_of_continuous_states_changed: 0,
                    next_event_time_defined: 0,
                    next_event_time: 0.0,
                };
                fmi2NewDiscreteStates(c, &mut info)
            }
            F::EnterContinuousTimeMode => fmi2EnterContinuousTimeMode(c),
            F::CompletedIntegratorStep => {
                let (mut event, mut terminate) = (0, 0);
                fmi2CompletedIntegratorStep(c, 1, &mut event, &mut terminate)
            }
            F::SetTime => fmi2SetTime(c, fmu.time),
            F::SetContinuousStates => {
                let x = vec![0.0; n_states];
                fmi2SetContinuousStates(c, if n_states == 0 { null() } else { x.as_ptr() }, n_states)
            }
            F::GetDerivatives | F::GetContinuousStates | F::GetNominalsOfContinuousStates => {
                let mut x = vec![0.0; n_states];
                let p = if n_states == 0 { null_mut() } else { x.as_mut_ptr() };
                match f {
                    F::GetDerivatives => fmi2GetDerivatives(c, p, n_states),
                    F::GetContinuousStates => fmi2GetContinuousStates(c, p, n_states),
                    _ => fmi2GetNominalsOfContinuousStates(c, p, n_states),
                }
            }
            F::GetEventIndicators => fmi2GetEventIndicators(c, null_mut(), 0),
            F::SetRealInputDerivatives => {
                let (vr, n) = one(&input);
                fmi2SetRealInputDerivatives(c, vr, n, &1, &0.0)
            }
            F::GetRealOutputDerivatives => {
                let (vr, n) = one(&output);
                fmi2GetRealOutputDerivatives(c, vr, n, &1, &mut 0.0)
            }
            F::DoStep => {
                let status = fmi2DoStep(c, fmu.time, 0.01, 1);
                if status == Status::Ok {
                    fmu.time += 0.01;
                }
                status
            }
            F::CancelStep => fmi2CancelStep(c),
            F::GetStatus => {
                let mut value = Status::Fatal;
                let status = fmi2GetStatus(c, FMI2_DO_STEP_STATUS, &mut value);
                if status == Status::Ok {
                    assert_eq!(value, Status::Ok, "{}: the last step succeeded", d.model_identifier());
                }
                status
            }
            F::GetRealStatus => {
                let mut value = f64::NAN;
                let status = fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut value);
                if status == Status::Ok {
                    assert_eq!(value, fmu.time, "{}: fmi2LastSuccessfulTime", d.model_identifier());
                }
                status
            }
            F::GetIntegerStatus => fmi2GetIntegerStatus(c, FMI2_DO_STEP_STATUS, &mut 0),
            F::GetBooleanStatus => {
                let mut value = -1;
                let status = fmi2GetBooleanStatus(c, FMI2_TERMINATED, &mut value);
                if status == Status::Ok {
                    assert_eq!(value, FMI2_FALSE, "{}: the slave never asks to terminate", d.model_identifier());
                }
                status
            }
            F::GetStringStatus => {
                let mut value: Fmi2String = null();
                fmi2GetStringStatus(c, FMI2_PENDING_STATUS, &mut value)
            }
        }
    };
    Some(status)
}

/// One call of the table: `f` in state `s` (the instance `fmu` is in it),
/// status and resulting state checked. `context` names the row for messages.
fn check(fmu: &mut Fmu, f: F, s: S, context: &str) {
    let caps = capabilities(fmu.d);
    let expected = standard(f, s, &caps);
    let before = if matches!(expected, Expect::Error | Expect::Discard) { Some(fmu.blob()) } else { None };
    let what = format!("{}: {f:?} in {s:?} ({context})", fmu.id());
    let status = call(fmu, f, s);
    let Some(status) = status else {
        assert_eq!(expected, Expect::NoStatus, "{what}");
        if !fmu.c.is_null() {
            assert_eq!(observe(fmu), s, "{what}: the state changed");
        }
        return;
    };
    let message = fmu.last_message();
    let accepted = match expected {
        Expect::Ok => status == Status::Ok,
        Expect::Error => status == Status::Error,
        Expect::OkOrDiscard => matches!(status, Status::Ok | Status::Discard),
        Expect::Discard => status == Status::Discard,
        Expect::NoStatus => false,
    };
    assert!(accepted, "{what}: returned {status:?}, the standard says {expected:?} (last message: {message})");
    if status == Status::Ok {
        assert_eq!(observe(fmu), after(f, s), "{what}: accepted, but left the instance in the wrong state");
    } else {
        assert_eq!(observe(fmu), s, "{what}: refused ({status:?}), but the state changed");
        if let Some(before) = before {
            assert!(before == fmu.blob(), "{what}: refused ({status:?}), but the instance changed");
        }
    }
}

/// Every function, each on a fresh instance prepared by `prepare`, which
/// leaves it in state `s`.
fn row(d: &'static Description, s: S, context: &str, prepare: impl Fn() -> Fmu) {
    for f in FUNCTIONS {
        let mut fmu = prepare();
        assert_eq!(observe(&fmu), s, "{}: {context}: not in {s:?} before {f:?}", d.model_identifier());
        check(&mut fmu, f, s, context);
    }
}

/// A call the table forbids in `s`.
fn forbidden(s: S) -> F {
    match s {
        S::StepComplete => F::SetupExperiment,
        _ => F::DoStep,
    }
}

#[test]
fn every_function_in_every_state_answers_as_the_standard_says() {
    for d in every_fmu() {
        for s in STATES {
            row(d, s, "reached directly", || reach(d, s));
        }
    }
}

#[test]
fn after_a_refused_call_the_same_calls_are_legal() {
    for d in every_fmu() {
        for s in STATES {
            row(d, s, "after a refused call", || {
                let mut fmu = reach(d, s);
                assert_eq!(call(&mut fmu, forbidden(s), s), Some(Status::Error));
                fmu
            });
        }
    }
}

#[test]
fn after_reset_from_every_state_the_instance_is_instantiated() {
    for d in every_fmu() {
        for s in STATES {
            let context = format!("after fmi2Reset in {s:?}");
            row(d, S::Instantiated, &context, || {
                let mut fmu = reach(d, s);
                assert_eq!(unsafe { fmi2Reset(fmu.c) }, Status::Ok);
                fmu.time = 0.0;
                fmu
            });
        }
    }
}

/// The declared capabilities the table above relies on.
#[test]
fn the_capability_flags_are_as_the_table_assumes() {
    for d in every_fmu() {
        let element = d.xml.split("<CoSimulation").nth(1).expect("<CoSimulation>");
        let element = &element[..element.find('>').unwrap()];
        assert_eq!(attribute(element, "canGetAndSetFMUstate").as_deref(), Some("true"), "{}", d.model_identifier());
        assert_eq!(attribute(element, "canSerializeFMUstate").as_deref(), Some("true"), "{}", d.model_identifier());
        assert_eq!(
            attribute(element, "providesDirectionalDerivative").as_deref(),
            Some("true"),
            "{}",
            d.model_identifier()
        );
        assert!(!capabilities(d).can_run_asynchronously, "{}", d.model_identifier());
    }
}

// ------------------------------------------------------------------ fmi2Reset restores every start value

/// `name="value"` of one XML start tag.
fn attribute(tag: &str, name: &str) -> Option<String> {
    let needle = format!(" {name}=\"");
    let start = tag.find(&needle)? + needle.len();
    let end = start + tag[start..].find('"')?;
    Some(tag[start..end].to_string())
}

/// One `ScalarVariable` of the XML text.
#[derive(Debug, Clone)]
struct XmlVariable {
    name: String,
    value_reference: u32,
    causality: String,
    /// `Real`, `Integer`, `Enumeration`, `Boolean`.
    kind: String,
    start: Option<String>,
}

/// The parameters and inputs of `modelDescription.xml`, scanned from its text
/// (attribute values are escaped: no `>` inside a tag).
fn xml_variables(xml: &str) -> Vec<XmlVariable> {
    let mut out = Vec::new();
    for chunk in xml.split("<ScalarVariable").skip(1) {
        let tag = &chunk[..chunk.find('>').expect("closed tag")];
        let body = &chunk[chunk.find('>').unwrap() + 1..chunk.find("</ScalarVariable>").expect("closed element")];
        let type_start = body.find('<').expect("a type element");
        let type_tag = &body[type_start + 1..];
        let kind: String = type_tag.chars().take_while(|c| c.is_ascii_alphabetic()).collect();
        let type_tag = &type_tag[..type_tag.find('>').unwrap()];
        out.push(XmlVariable {
            name: attribute(tag, "name").expect("name"),
            value_reference: attribute(tag, "valueReference").expect("valueReference").parse().unwrap(),
            causality: attribute(tag, "causality").unwrap_or_else(|| "local".into()),
            kind,
            start: attribute(type_tag, "start"),
        });
    }
    out
}

/// A legal value other than the start value (for the same type), so that a
/// reset that forgot the variable shows.
fn moved(v: &Variable) -> heli_fmu::description::Start {
    use heli_fmu::description::Start;
    match start_of(v) {
        Start::Real(x) => {
            let candidate = if x == 0.0 { 0.01 } else { x * 1.5 };
            let candidate = if v.max.is_some_and(|max| candidate > max) { x * 0.5 } else { candidate };
            assert!(v.min.is_none_or(|min| candidate >= min), "{}", v.name);
            Start::Real(candidate)
        }
        Start::Integer(n) => Start::Integer(match v.value_type {
            ValueType::Enumeration(ty) => ty.items.iter().map(|i| i.value).find(|&i| i != n).expect("two items"),
            // A single legal value (control_delay of HelicopterController.fmu: 1..1).
            _ if v.min.is_some() && v.min == v.max => n,
            _ if v.max.is_some_and(|max| f64::from(n) >= max) => n - 1,
            _ => n + 1,
        }),
        Start::Boolean(b) => Start::Boolean(!b),
        other => panic!("{}: these FMUs have no start {other:?}", v.name),
    }
}

fn set(fmu: &Fmu, v: &Variable, value: heli_fmu::description::Start) -> Status {
    use heli_fmu::description::Start;
    let vr = v.value_reference;
    unsafe {
        match value {
            Start::Real(x) => fmi2SetReal(fmu.c, &vr, 1, &x),
            Start::Integer(n) => fmi2SetInteger(fmu.c, &vr, 1, &n),
            Start::Boolean(b) => fmi2SetBoolean(fmu.c, &vr, 1, &(b as Fmi2Boolean)),
            other => panic!("{}: these FMUs have no start {other:?}", v.name),
        }
    }
}

/// The value of `v` (step complete: every variable may be read) as the XML spells it.
fn read_as_xml(fmu: &Fmu, v: &XmlVariable) -> String {
    let vr = v.value_reference;
    unsafe {
        match v.kind.as_str() {
            "Real" => {
                let mut x = f64::NAN;
                assert_eq!(fmi2GetReal(fmu.c, &vr, 1, &mut x), Status::Ok, "{}", v.name);
                format!("{x:?}")
            }
            "Integer" | "Enumeration" => {
                let mut n = 0;
                assert_eq!(fmi2GetInteger(fmu.c, &vr, 1, &mut n), Status::Ok, "{}", v.name);
                n.to_string()
            }
            "Boolean" => {
                let mut b = -1;
                assert_eq!(fmi2GetBoolean(fmu.c, &vr, 1, &mut b), Status::Ok, "{}", v.name);
                (if b == FMI2_FALSE { "false" } else { "true" }).to_string()
            }
            other => panic!("{}: type {other}", v.name),
        }
    }
}

/// Two spellings of the same start value (`1e-6` and `1e-06`, `0.0` and `0`).
fn same_value(kind: &str, a: &str, b: &str) -> bool {
    match kind {
        "Real" => a.parse::<f64>().ok() == b.parse::<f64>().ok() && a.parse::<f64>().is_ok(),
        _ => a == b,
    }
}

#[test]
fn reset_restores_every_start_value_from_every_state() {
    for d in every_fmu() {
        let xml = xml_variables(d.xml);
        let settable: Vec<&XmlVariable> =
            xml.iter().filter(|v| v.causality == "parameter" || v.causality == "input").collect();
        assert!(
            settable.iter().all(|v| v.start.is_some()),
            "{}: a parameter or input without start",
            d.model_identifier()
        );
        let by_name: HashMap<&str, &Variable> = d.variables.all().iter().map(|v| (v.name.as_str(), v)).collect();
        for s in STATES {
            let what = format!("{} reset in {s:?}", d.model_identifier());
            let fmu = Fmu::new(d);
            // Every parameter and input moved off its start value, and a start time.
            for v in &settable {
                let variable = by_name[v.name.as_str()];
                assert_eq!(
                    set(&fmu, variable, moved(variable)),
                    Status::Ok,
                    "{what}: {} ({})",
                    v.name,
                    fmu.last_message()
                );
            }
            assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 1.5, 1, 100.0) }, Status::Ok);
            if s != S::Instantiated {
                assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
            }
            if matches!(s, S::StepComplete | S::Terminated) {
                let status = unsafe { fmi2ExitInitializationMode(fmu.c) };
                assert_eq!(status, Status::Ok, "{what}: {}", fmu.last_message());
                for n in 0..5 {
                    assert_eq!(unsafe { fmi2DoStep(fmu.c, 1.5 + n as f64 * 0.01, 0.01, 1) }, Status::Ok, "{what}");
                }
                // The inputs moved once more while running.
                for v in settable.iter().filter(|v| v.causality == "input") {
                    let variable = by_name[v.name.as_str()];
                    if let heli_fmu::description::Start::Real(x) = moved(variable) {
                        assert_eq!(set(&fmu, variable, heli_fmu::description::Start::Real(2.0 * x)), Status::Ok);
                    }
                }
                assert_eq!(unsafe { fmi2DoStep(fmu.c, 1.55, 0.01, 1) }, Status::Ok, "{what}");
            }
            if s == S::Terminated {
                assert_eq!(unsafe { fmi2Terminate(fmu.c) }, Status::Ok);
            }
            assert_eq!(unsafe { fmi2Reset(fmu.c) }, Status::Ok, "{what}");
            // Read back where the table allows reading every variable: step complete.
            assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok, "{what}");
            assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::Ok, "{what}: {}", fmu.last_message());
            for v in &settable {
                let start = v.start.as_deref().unwrap();
                let read = read_as_xml(&fmu, v);
                assert!(
                    same_value(&v.kind, &read, start),
                    "{what}: {} reads {read}, its start value is {start}",
                    v.name
                );
            }
            let mut time = f64::NAN;
            assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, FMI2_LAST_SUCCESSFUL_TIME, &mut time) }, Status::Ok);
            assert_eq!(time, 0.0, "{what}: the start time of fmi2SetupExperiment survived the reset");
            // The stop time too: a step past the old stopTime = 100 s is legal again.
            assert_eq!(unsafe { fmi2DoStep(fmu.c, 0.0, 150.0, 1) }, Status::Ok, "{what}: {}", fmu.last_message());
        }
    }
}
