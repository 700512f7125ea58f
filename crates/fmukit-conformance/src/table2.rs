//! The FMI 2.0 state tables, written out from FMI 2.0.5 §3.2.3 (Model
//! Exchange: the table of functions by state, with its numbered conditions)
//! and §4.2.4 (Co-Simulation: the same for `stepComplete` and the other
//! states; `stepInProgress`, `stepFailed` and `stepCanceled` need
//! asynchronous or failing steps, which the harness does not provoke).
//!
//! Checked as in [`crate::table3`]: each cell on a fresh instance, the status,
//! the state afterwards, a refused call logged and changing nothing, every
//! variable's `fmi2Set*` against the table's conditions 1-6, and the start
//! values after `fmi2Reset`.

use crate::describe::{EditionInfo, FmuInfo, Ty, Var};
use crate::ffi::{accepted, Instance2};
use crate::table3::{legal_values, other_values, Ctx, Expect};
use crate::{Kind, Options, Report, State};
use fmukit::abi::fmi2::types::EventInfo;
use fmukit::abi::fmi2::Api;
use fmukit::{Causality, Initial, Status, Variability};
use std::ptr::{null, null_mut};

macro_rules! functions {
    ($($name:ident,)*) => {
        /// The functions of `fmi2Functions.h` with a status and an instance
        /// (not `fmi2Instantiate`, `fmi2FreeInstance`, `fmi2GetTypesPlatform`, `fmi2GetVersion`).
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum F { $($name,)* }
        pub const FUNCTIONS: &[F] = &[$(F::$name,)*];
    };
}

functions! {
    SetDebugLogging, SetupExperiment, EnterInitializationMode, ExitInitializationMode, Terminate, Reset,
    GetReal, GetInteger, GetBoolean, GetString, SetReal, SetInteger, SetBoolean, SetString,
    GetFMUstate, SetFMUstate, FreeFMUstate, SerializedFMUstateSize, SerializeFMUstate, DeSerializeFMUstate,
    GetDirectionalDerivative, SetRealInputDerivatives, GetRealOutputDerivatives, DoStep, CancelStep,
    GetStatus, GetRealStatus, GetIntegerStatus, GetBooleanStatus, GetStringStatus,
    EnterEventMode, NewDiscreteStates, EnterContinuousTimeMode, CompletedIntegratorStep, SetTime,
    SetContinuousStates, GetDerivatives, GetEventIndicators, GetContinuousStates, GetNominalsOfContinuousStates,
}

impl F {
    pub fn name(self) -> String {
        format!("fmi2{self:?}")
    }
    pub fn value_type(self) -> Option<(Ty, bool)> {
        Some(match self {
            F::GetReal => (Ty::F64, false),
            F::GetInteger => (Ty::I32, false),
            F::GetBoolean => (Ty::Bool, false),
            F::GetString => (Ty::Str, false),
            F::SetReal => (Ty::F64, true),
            F::SetInteger => (Ty::I32, true),
            F::SetBoolean => (Ty::Bool, true),
            F::SetString => (Ty::Str, true),
            _ => return None,
        })
    }
}

pub fn states(kind: Kind) -> Vec<State> {
    use State::*;
    if kind == Kind::Fmi2ModelExchange {
        vec![Instantiated, InitializationMode, EventMode, ContinuousTimeMode, Terminated]
    } else {
        vec![Instantiated, InitializationMode, StepMode, Terminated]
    }
}

/// The table's answer for `f` in `s`, with the section.
pub fn standard(f: F, kind: Kind, s: State, e: &EditionInfo) -> (Expect, &'static str) {
    use Expect::*;
    use State::*;
    use F::*;
    let me = kind == Kind::Fmi2ModelExchange;
    let table: &'static str = if me {
        "FMI 2.0.5 §3.2.3 (the table of Model Exchange)"
    } else {
        "FMI 2.0.5 §4.2.4 (the table of Co-Simulation)"
    };
    let legal = |states: &[State]| (if states.contains(&s) { Ok } else { Error }, table);
    let interface = if me { e.model_exchange.as_ref() } else { e.co_simulation.as_ref() };
    if s == StepFailed {
        // The column stepFailed: fmi2Get* (condition 8), the FMU-state functions,
        // the derivatives (8), the status functions, fmi2Terminate and fmi2Reset.
        let listed = matches!(
            f,
            SetDebugLogging
                | Terminate
                | Reset
                | GetFMUstate
                | SetFMUstate
                | FreeFMUstate
                | SerializedFMUstateSize
                | SerializeFMUstate
                | DeSerializeFMUstate
                | GetDirectionalDerivative
                | GetRealOutputDerivatives
                | GetStatus
                | GetRealStatus
                | GetIntegerStatus
                | GetBooleanStatus
                | GetStringStatus
        ) || matches!(f.value_type(), Some((_, false)));
        if !listed {
            return (Error, "FMI 2.0.5 §4.2.4: not in the column stepFailed (fmi2DoStep returned fmi2Discard)");
        }
        return standard(f, kind, StepMode, e);
    }
    if let Some((ty, set)) = f.value_type() {
        return match (set, me) {
            (false, true) => legal(&[InitializationMode, EventMode, ContinuousTimeMode, Terminated]),
            (false, false) => legal(&[InitializationMode, StepMode, Terminated]),
            (true, true) if ty == Ty::F64 => legal(&[Instantiated, InitializationMode, EventMode, ContinuousTimeMode]),
            (true, true) => legal(&[Instantiated, InitializationMode, EventMode]),
            (true, false) => legal(&[Instantiated, InitializationMode, StepMode]),
        };
    }
    match f {
        SetDebugLogging | Reset => (Ok, table),
        SetupExperiment | EnterInitializationMode => legal(&[Instantiated]),
        ExitInitializationMode => legal(&[InitializationMode]),
        Terminate if me => legal(&[EventMode, ContinuousTimeMode]),
        Terminate => legal(&[StepMode]),
        // The harness frees what fmi2GetFMUstate gave: NULL when it was refused.
        FreeFMUstate if !e.fmu_states() => (
            Either,
            "FMI 2.0.5 §2.1.8: the FMU-state functions are \"only supported by the FMU\" with canGetAndSetFMUstate, but \"if a null pointer is provided, the call is ignored\": the answer to fmi2FreeFMUstate(NULL) is left open",
        ),
        GetFMUstate | SetFMUstate | FreeFMUstate | SerializedFMUstateSize | SerializeFMUstate | DeSerializeFMUstate => {
            if e.fmu_states() {
                (Ok, table)
            } else {
                (Error, "FMI 2.0.5 §2.1.8: canGetAndSetFMUstate / canSerializeFMUstate are false")
            }
        }
        GetDirectionalDerivative if !interface.is_some_and(|a| a.flag("providesDirectionalDerivative")) => {
            (Error, "FMI 2.0.5 §2.1.9: providesDirectionalDerivative is false")
        }
        GetDirectionalDerivative if me => legal(&[InitializationMode, EventMode, ContinuousTimeMode, Terminated]),
        GetDirectionalDerivative => legal(&[InitializationMode, StepMode, Terminated]),
        SetRealInputDerivatives | GetRealOutputDerivatives | DoStep | CancelStep | GetStatus | GetRealStatus
        | GetIntegerStatus | GetBooleanStatus | GetStringStatus
            if me =>
        {
            (Error, "FMI 2.0.5 §4.2: a Co-Simulation function")
        }
        SetRealInputDerivatives if !interface.is_some_and(|a| a.flag("canInterpolateInputs")) => {
            (Error, "FMI 2.0.5 §4.2.1: only if canInterpolateInputs = true")
        }
        SetRealInputDerivatives => legal(&[Instantiated, InitializationMode, StepMode]),
        GetRealOutputDerivatives if interface.and_then(|a| a.number("maxOutputDerivativeOrder")).unwrap_or(0.0) < 1.0 => {
            (Error, "FMI 2.0.5 §4.2.1: only up to maxOutputDerivativeOrder (0)")
        }
        GetRealOutputDerivatives => legal(&[StepMode, Terminated]),
        DoStep => legal(&[StepMode]),
        CancelStep => (Error, "FMI 2.0.5 §4.2.4: fmi2CancelStep only in stepInProgress (an asynchronous step)"),
        // The kinds may be answered or discarded (Discard is no error).
        GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => legal(&[StepMode, Terminated]),
        EnterEventMode | NewDiscreteStates | EnterContinuousTimeMode | CompletedIntegratorStep | SetTime
        | SetContinuousStates | GetDerivatives | GetEventIndicators | GetContinuousStates
        | GetNominalsOfContinuousStates
            if !me =>
        {
            (Error, "FMI 2.0.5 §3.2: a Model Exchange function")
        }
        EnterEventMode => legal(&[EventMode, ContinuousTimeMode]),
        NewDiscreteStates | EnterContinuousTimeMode => legal(&[EventMode]),
        CompletedIntegratorStep | SetContinuousStates => legal(&[ContinuousTimeMode]),
        SetTime if e.nx > 0 => (
            if s == ContinuousTimeMode { Ok } else { Error },
            "FMI 2.0.5 §3.2.3: fmi2SetTime in Event Mode only for a pure discrete-time FMU (condition 8), else in Continuous-Time Mode",
        ),
        SetTime => legal(&[EventMode, ContinuousTimeMode]),
        GetDerivatives | GetEventIndicators | GetContinuousStates => {
            legal(&[InitializationMode, EventMode, ContinuousTimeMode, Terminated])
        }
        GetNominalsOfContinuousStates => legal(&[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, Terminated]),
        _ => unreachable!("{f:?}"),
    }
}

/// The table's conditions 1-6 for setting `v` in `s`.
pub fn may_set(kind: Kind, s: State, v: &Var) -> Expect {
    use Expect::*;
    use State::*;
    if v.constant() || matches!(v.causality, Causality::Independent) {
        return Error;
    }
    let yes = |b: bool| if b { Ok } else { Error };
    let tunable_parameter = v.is_parameter() && v.tunable();
    match s {
        // Condition 1; §3.2.3 adds that inputs "do not have an initial attribute" and
        // are not included, but FMI 2.0 declares no error for them: not judged.
        Instantiated if v.input() => Either,
        Instantiated => yes(matches!(v.initial, Some(Initial::Exact | Initial::Approx))),
        // Condition 3.
        InitializationMode => yes(v.initial == Some(Initial::Exact) || v.input()),
        // Conditions 4 and 6.
        EventMode | StepMode => yes(v.input() || tunable_parameter),
        // Condition 5 (Real only: the other types are not settable there at all).
        ContinuousTimeMode if v.ty != Ty::F64 => Error,
        ContinuousTimeMode if kind == Kind::Fmi2ModelExchange => {
            yes((v.input() && v.variability == Variability::Continuous) || v.state)
        }
        _ => Error,
    }
}

pub fn reach(api: Api, fmu: &FmuInfo, kind: Kind, s: State) -> Result<(Instance2, Ctx, Vec<String>), String> {
    let e = fmu.fmi2.as_ref().ok_or("no FMI 2.0")?;
    let me = kind == Kind::Fmi2ModelExchange;
    let i = Instance2::new(api, e, me, "conformance")?;
    let c = crate::table3::ctx(fmu);
    let mut calls = vec![format!("fmi2Instantiate({})", if me { "fmi2ModelExchange" } else { "fmi2CoSimulation" })];
    let step = |calls: &mut Vec<String>, name: String, status: Status, i: &Instance2| {
        calls.push(name);
        if accepted(status) {
            Ok(())
        } else {
            Err(format!("{} → {status:?} ({})", calls.join(", "), i.last_message()))
        }
    };
    let a = &i.api;
    if s == State::Instantiated {
        return Ok((i, c, calls));
    }
    // SAFETY (every call): the instance's pointer, legal arguments.
    step(
        &mut calls,
        format!("fmi2SetupExperiment(startTime = {})", c.start),
        unsafe { (a.fmi2SetupExperiment)(i.c, 0, 0.0, c.start, 0, 0.0) },
        &i,
    )?;
    step(&mut calls, "fmi2EnterInitializationMode".into(), unsafe { (a.fmi2EnterInitializationMode)(i.c) }, &i)?;
    if s == State::InitializationMode {
        return Ok((i, c, calls));
    }
    step(&mut calls, "fmi2ExitInitializationMode".into(), unsafe { (a.fmi2ExitInitializationMode)(i.c) }, &i)?;
    if s == State::ContinuousTimeMode {
        settle(&i).map_err(|m| format!("{}, {m}", calls.join(", ")))?;
        calls.push("fmi2NewDiscreteStates".into());
        step(&mut calls, "fmi2EnterContinuousTimeMode".into(), unsafe { (a.fmi2EnterContinuousTimeMode)(i.c) }, &i)?;
    }
    if s == State::Terminated {
        step(&mut calls, "fmi2Terminate".into(), unsafe { (a.fmi2Terminate)(i.c) }, &i)?;
    }
    Ok((i, c, calls))
}

pub fn new_discrete_states(i: &Instance2) -> (Status, EventInfo) {
    let mut info = EventInfo {
        new_discrete_states_needed: 0,
        terminate_simulation: 0,
        nominals_of_continuous_states_changed: 0,
        values_of_continuous_states_changed: 0,
        next_event_time_defined: 0,
        next_event_time: 0.0,
    };
    // SAFETY: the instance's pointer and a local.
    let s = unsafe { (i.api.fmi2NewDiscreteStates)(i.c, &mut info) };
    (s, info)
}

fn settle(i: &Instance2) -> Result<(), String> {
    for _ in 0..100 {
        let (s, info) = new_discrete_states(i);
        if !accepted(s) {
            return Err(format!("fmi2NewDiscreteStates → {s:?} ({})", i.last_message()));
        }
        if info.new_discrete_states_needed == 0 {
            return Ok(());
        }
    }
    Err("fmi2NewDiscreteStates asked for more 100 times".into())
}

pub fn probe(i: &Instance2, s: State, c: &Ctx) -> bool {
    let a = &i.api;
    // SAFETY: the instance's pointer and legal arguments.
    unsafe {
        match s {
            State::Instantiated => {
                accepted((a.fmi2SetupExperiment)(i.c, 0, 0.0, c.start, 0, 0.0))
                    && accepted((a.fmi2EnterInitializationMode)(i.c))
            }
            State::InitializationMode => accepted((a.fmi2ExitInitializationMode)(i.c)),
            State::EventMode => accepted((a.fmi2EnterContinuousTimeMode)(i.c)),
            State::ContinuousTimeMode => {
                let (mut e, mut t) = (0, 0);
                accepted((a.fmi2CompletedIntegratorStep)(i.c, 1, &mut e, &mut t))
            }
            State::StepMode => accepted((a.fmi2DoStep)(i.c, c.time, c.step, 1)),
            State::Terminated => {
                accepted((a.fmi2GetReal)(i.c, null(), 0, null_mut()))
                    && !accepted((a.fmi2SetReal)(i.c, null(), 0, null()))
            }
            _ => false,
        }
    }
}

pub fn after(f: F, kind: Kind, s: State) -> State {
    match f {
        F::EnterInitializationMode => State::InitializationMode,
        F::ExitInitializationMode if kind == Kind::Fmi2ModelExchange => State::EventMode,
        F::ExitInitializationMode => State::StepMode,
        F::Terminate => State::Terminated,
        F::Reset => State::Instantiated,
        F::EnterEventMode => State::EventMode,
        F::EnterContinuousTimeMode => State::ContinuousTimeMode,
        _ => s,
    }
}

pub fn call(i: &Instance2, e: &EditionInfo, kind: Kind, f: F, s: State, c: &Ctx) -> Status {
    use F::*;
    let a = &i.api;
    let nx = e.nx;
    if let Some((ty, set)) = f.value_type() {
        let v = if set {
            e.vars.iter().find(|v| v.ty == ty && may_set(kind, s, v) == Expect::Ok)
        } else {
            // Initialization Mode: condition 2 (outputs).
            e.vars.iter().find(|v| v.ty == ty && (s != State::InitializationMode || v.causality == Causality::Output))
        };
        return match (v, set) {
            (Some(v), true) => i.set(ty, &[v.vr], &legal_values(v)),
            (None, true) => i.set(ty, &[], &[]),
            (Some(v), false) => i.get(ty, &[v.vr]).0,
            (None, false) => i.get(ty, &[]).0,
        };
    }
    let output = e.vars.iter().find(|v| v.causality == Causality::Output && v.ty == Ty::F64).map(|v| v.vr).unwrap_or(0);
    let input = e.vars.iter().find(|v| v.input() && v.ty == Ty::F64).map(|v| v.vr);
    // SAFETY (every call): the instance's pointer; arrays of the lengths passed.
    unsafe {
        match f {
            SetDebugLogging => (a.fmi2SetDebugLogging)(i.c, 1, 0, null()),
            SetupExperiment => (a.fmi2SetupExperiment)(i.c, 0, 0.0, c.start, 0, 0.0),
            EnterInitializationMode => {
                if s == State::Instantiated {
                    (a.fmi2SetupExperiment)(i.c, 0, 0.0, c.start, 0, 0.0);
                }
                (a.fmi2EnterInitializationMode)(i.c)
            }
            ExitInitializationMode => (a.fmi2ExitInitializationMode)(i.c),
            Terminate => (a.fmi2Terminate)(i.c),
            Reset => (a.fmi2Reset)(i.c),
            GetFMUstate | SetFMUstate | FreeFMUstate | SerializedFMUstateSize | SerializeFMUstate => {
                let mut state = null_mut();
                let got = (a.fmi2GetFMUstate)(i.c, &mut state);
                let status = match f {
                    GetFMUstate => got,
                    SetFMUstate => (a.fmi2SetFMUstate)(i.c, state),
                    FreeFMUstate => (a.fmi2FreeFMUstate)(i.c, &mut state),
                    SerializedFMUstateSize => (a.fmi2SerializedFMUstateSize)(i.c, state, &mut 0),
                    _ => {
                        let mut size = 0;
                        (a.fmi2SerializedFMUstateSize)(i.c, state, &mut size);
                        let mut bytes = vec![0; size.min(1 << 26)];
                        (a.fmi2SerializeFMUstate)(i.c, state, bytes.as_mut_ptr(), bytes.len())
                    }
                };
                if !state.is_null() {
                    (a.fmi2FreeFMUstate)(i.c, &mut state);
                }
                status
            }
            DeSerializeFMUstate => {
                let me = kind == Kind::Fmi2ModelExchange;
                let bytes = i.blob().or_else(|| Instance2::new(i.api, e, me, "donor").ok().and_then(|d| d.blob()));
                let bytes: Vec<std::ffi::c_char> =
                    bytes.unwrap_or_default().into_iter().map(|b| b as std::ffi::c_char).collect();
                let mut state = null_mut();
                let status = (a.fmi2DeSerializeFMUstate)(i.c, bytes.as_ptr(), bytes.len(), &mut state);
                if !state.is_null() {
                    (a.fmi2FreeFMUstate)(i.c, &mut state);
                }
                status
            }
            GetDirectionalDerivative => {
                let (unknown, known) = match (kind == Kind::Fmi2ModelExchange, e.vars.iter().find(|v| v.state), input) {
                    (true, Some(x), _) if s != State::InitializationMode => (vec![output], vec![x.vr]),
                    (_, _, Some(u)) => (vec![output], vec![u]),
                    _ => (vec![], vec![]),
                };
                let seed = vec![1.0; known.len()];
                let mut out = vec![0.0; unknown.len()];
                (a.fmi2GetDirectionalDerivative)(
                    i.c,
                    unknown.as_ptr(),
                    unknown.len(),
                    known.as_ptr(),
                    known.len(),
                    seed.as_ptr(),
                    out.as_mut_ptr(),
                )
            }
            SetRealInputDerivatives => match input {
                Some(u) => (a.fmi2SetRealInputDerivatives)(i.c, &u, 1, &1, &0.0),
                None => (a.fmi2SetRealInputDerivatives)(i.c, null(), 0, null(), null()),
            },
            GetRealOutputDerivatives => {
                let mut value = 0.0;
                (a.fmi2GetRealOutputDerivatives)(i.c, &output, 1, &1, &mut value)
            }
            DoStep => (a.fmi2DoStep)(i.c, c.time, c.step, 1),
            CancelStep => (a.fmi2CancelStep)(i.c),
            GetStatus => {
                let mut v = Status::Ok;
                (a.fmi2GetStatus)(i.c, fmukit::abi::fmi2::types::FMI2_DO_STEP_STATUS, &mut v)
            }
            GetRealStatus => (a.fmi2GetRealStatus)(i.c, fmukit::abi::fmi2::types::FMI2_LAST_SUCCESSFUL_TIME, &mut 0.0),
            GetIntegerStatus => (a.fmi2GetIntegerStatus)(i.c, fmukit::abi::fmi2::types::FMI2_DO_STEP_STATUS, &mut 0),
            GetBooleanStatus => (a.fmi2GetBooleanStatus)(i.c, fmukit::abi::fmi2::types::FMI2_TERMINATED, &mut 0),
            GetStringStatus => (a.fmi2GetStringStatus)(i.c, fmukit::abi::fmi2::types::FMI2_PENDING_STATUS, &mut null()),
            EnterEventMode => (a.fmi2EnterEventMode)(i.c),
            NewDiscreteStates => new_discrete_states(i).0,
            EnterContinuousTimeMode => (a.fmi2EnterContinuousTimeMode)(i.c),
            CompletedIntegratorStep => {
                let (mut ev, mut t) = (0, 0);
                (a.fmi2CompletedIntegratorStep)(i.c, 1, &mut ev, &mut t)
            }
            SetTime => (a.fmi2SetTime)(i.c, c.time),
            SetContinuousStates => {
                let mut x = vec![0.0; nx];
                if s == State::ContinuousTimeMode {
                    (a.fmi2GetContinuousStates)(i.c, x.as_mut_ptr(), nx);
                }
                (a.fmi2SetContinuousStates)(i.c, if nx == 0 { null() } else { x.as_ptr() }, nx)
            }
            GetDerivatives | GetContinuousStates | GetNominalsOfContinuousStates | GetEventIndicators => {
                let n = if f == GetEventIndicators { e.nz } else { nx };
                let mut x = vec![0.0; n];
                let p = if n == 0 { null_mut() } else { x.as_mut_ptr() };
                match f {
                    GetDerivatives => (a.fmi2GetDerivatives)(i.c, p, n),
                    GetContinuousStates => (a.fmi2GetContinuousStates)(i.c, p, n),
                    GetEventIndicators => (a.fmi2GetEventIndicators)(i.c, p, n),
                    _ => (a.fmi2GetNominalsOfContinuousStates)(i.c, p, n),
                }
            }
            _ => unreachable!("{f:?}"),
        }
    }
}

pub fn check(api: Api, fmu: &FmuInfo, kind: Kind, options: &Options) -> Report {
    let mut report = Report::default();
    let Some(e) = fmu.fmi2.as_ref() else { return report };
    let head = format!("[{}, {kind}]", fmu.name);
    for s in states(kind) {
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
                let _watch = crate::watchdog::watch(options.call_time_limit, || {
                    format!("{head} {}, {}", calls.join(", "), f.name())
                });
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
                    "{head} {sequence} → {status:?} (last message: \"{message}\"); {why} says it {} in {s:?}",
                    if expect == Expect::Ok { "is allowed" } else { "is not allowed" }
                ));
                continue;
            }
            if accepted(status) {
                let next = after(f, kind, s);
                let moved = if f == F::DoStep { Ctx { time: c.time + c.step, ..c } } else { c };
                if !probe(&i, next, &moved) {
                    report.fail(format!(
                        "{head} {sequence} → {status:?}, but the instance is not in {next:?} afterwards"
                    ));
                }
                continue;
            }
            if status == Status::Discard {
                continue;
            }
            if i.log.count() == 0 {
                report.fail(format!("{head} {sequence} → {status:?} without a logged message (FMI 2.0.5 §2.1.5: the FMU reports why through the logger)"));
            }
            if let Some(before) = before {
                if i.blob().as_ref() != Some(&before) {
                    report.fail(format!("{head} {sequence} → {status:?}, but the serialized FMU state changed (a refused call must change nothing)"));
                }
            }
            if !probe(&i, s, &c) {
                report.fail(format!(
                    "{head} {sequence} → {status:?}, and the instance left {s:?} (a refused call must change nothing)"
                ));
            }
        }
        variable_cells(api, fmu, kind, s, &head, &mut report);
        reset_cell(api, fmu, kind, s, &head, &mut report);
    }
    report
}

fn variable_cells(api: Api, fmu: &FmuInfo, kind: Kind, s: State, head: &str, report: &mut Report) {
    let e = fmu.fmi2.as_ref().expect("FMI 2.0");
    for v in &e.vars {
        let Ok((i, _, calls)) = reach(api, fmu, kind, s) else { return };
        report.cells += 1;
        let expect = may_set(kind, s, v);
        let before = if e.fmu_states() { i.blob() } else { None };
        let values = legal_values(v);
        let status = i.set(v.ty, &[v.vr], &values);
        let sequence = format!("{}, fmi2Set{}({} = {:?})", calls.join(", "), v.ty.fmi2_name(), v.name, values);
        let wrong = match expect {
            Expect::Ok => matches!(status, Status::Error | Status::Fatal),
            Expect::Error => accepted(status),
            Expect::Either => false,
        };
        if wrong {
            report.fail(format!(
                "{head} {sequence} → {status:?} (\"{}\"); FMI 2.0.5 §3.2.3/§4.2.4 conditions 1-6 {} {} ({:?}, {:?}, initial {:?}{}) in {s:?}",
                i.last_message(),
                if expect == Expect::Ok { "allow setting" } else { "do not allow setting" },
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
        let gettable = match s {
            State::InitializationMode => v.causality == Causality::Output,
            State::Instantiated => false,
            _ => true,
        };
        if gettable {
            report.cells += 1;
            let (status, _) = i.get(v.ty, &[v.vr]);
            if !accepted(status) {
                report.fail(format!(
                    "{head} {}, fmi2Get{}({}) → {status:?} (\"{}\"); the table allows it in {s:?}",
                    calls.join(", "),
                    v.ty.fmi2_name(),
                    v.name,
                    i.last_message()
                ));
            }
        }
    }
}

fn reset_cell(api: Api, fmu: &FmuInfo, kind: Kind, s: State, head: &str, report: &mut Report) {
    let e = fmu.fmi2.as_ref().expect("FMI 2.0");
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
    let statuses = unsafe {
        [
            (a.fmi2Reset)(i.c),
            (a.fmi2SetupExperiment)(i.c, 0, 0.0, c.start, 0, 0.0),
            (a.fmi2EnterInitializationMode)(i.c),
        ]
    };
    let sequence = format!(
        "{}, set {}, fmi2Reset, fmi2SetupExperiment, fmi2EnterInitializationMode",
        calls.join(", "),
        changed.join(", ")
    );
    if !statuses.iter().all(|s| accepted(*s)) {
        report.fail(format!(
            "{head} {sequence} → {statuses:?} (\"{}\"); fmi2Reset is legal in every state (§3.2.3, §4.2.4)",
            i.last_message()
        ));
        return;
    }
    for v in e.vars.iter().filter(|v| (v.is_parameter() || v.input()) && v.start.len() == 1) {
        let (status, got) = i.get(v.ty, &[v.vr]);
        if !accepted(status) || !got[0].same(&v.start[0]) {
            report.fail(format!(
                "{head} {sequence}, fmi2Get{}({}) → {status:?} {got:?}; after fmi2Reset it must read its start value {:?} (FMI 2.0.5 §2.1.6 fmi2Reset: \"the FMU goes into the same state as if fmi2Instantiate would have been called\")",
                v.ty.fmi2_name(),
                v.name,
                v.start
            ));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FMI 2.0.5 §4.2.4, the column stepFailed.
    #[test]
    fn step_failed_allows_its_column_only() {
        let mut e = EditionInfo {
            xml: String::new(),
            identity: String::new(),
            vars: vec![],
            co_simulation: None,
            model_exchange: None,
            scheduled_execution: None,
            nx: 0,
            nz: 0,
            resource_location: None,
        };
        let cs = Kind::Fmi2CoSimulation;
        let cell = |f: F, e: &EditionInfo| standard(f, cs, State::StepFailed, e).0;
        for f in [
            F::DoStep,
            F::SetReal,
            F::SetInteger,
            F::SetBoolean,
            F::SetString,
            F::SetRealInputDerivatives,
            F::CancelStep,
        ] {
            assert_eq!(cell(f, &e), Expect::Error, "{f:?}");
        }
        for f in [F::GetReal, F::GetString, F::Terminate, F::Reset, F::GetStatus, F::GetRealStatus, F::GetBooleanStatus]
        {
            assert_eq!(cell(f, &e), Expect::Ok, "{f:?}");
        }
        // The FMU-state functions follow the capability flags.
        assert_eq!(cell(F::GetFMUstate, &e), Expect::Error);
        assert_eq!(cell(F::FreeFMUstate, &e), Expect::Either, "fmi2FreeFMUstate(NULL) is ignored");
        e.co_simulation = Some(crate::describe::Attributes(
            [("canGetAndSetFMUstate", "true"), ("canSerializeFMUstate", "true")]
                .into_iter()
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect(),
        ));
        assert_eq!(cell(F::GetFMUstate, &e), Expect::Ok);
        assert_eq!(cell(F::FreeFMUstate, &e), Expect::Ok);
    }
}
