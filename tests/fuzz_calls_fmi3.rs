//! Random FMI 3.0 call sequences through the C ABI (issue 17), for every FMU
//! of the library and each kind of instance it offers (Co-Simulation without
//! event mode, with event mode and early return, Model Exchange, Scheduled
//! Execution with activations on, off and beside the clock's ticks): every call
//! returns the status a reference model of the FMI 3.0 state machine predicts,
//! a refused call changes nothing (the serialised FMU state is byte for byte
//! the same before and after it, and the state too), and every case ends
//! within a time limit (a hang fails).
//!
//! The model (state, start and stop time, time, the saved FMU state) is kept
//! beside the instance and updated only when a call returns fmi3OK. Each call
//! is judged before it is made, as in `tests/fuzz_calls.rs`:
//!
//! - **forbidden**: the state machine does not allow it in the current state
//!   (FMI 3.0 §2.3, §3.2, §4.2, with the FMU's documented differences of
//!   `tests/state_table_fmi3.rs`), or its arguments are illegal in a way the
//!   standard names (a variable the state's list excludes, `nValues` that is
//!   not the element count, the value reference of an array element other
//!   than the first, a step not from the current time, a vector of the wrong
//!   length): it must return fmi3Error;
//! - **legal**: it must return fmi3OK, or fmi3Error only for one of the
//!   reasons the FMUs document for legal calls whose outcome depends on the
//!   model (see the constants below), recognised by its message;
//! - **unspecified**: arguments the standard does not make legal or illegal
//!   (a value outside the declared range, NaN, random bytes, a time before
//!   the last event): any of fmi3OK, fmi3Discard, fmi3Error.
//!
//! After every call the state is observed (`observe`: calls that change
//! nothing) and compared with the model; fmi3DoStep's `lastSuccessfulTime` is
//! compared with the model's time. proptest shrinks a failing sequence.

#[path = "common/fmi3.rs"]
mod fmi3;

use fmi3::api::*;

use fmi3::{Family, Fmi3, Kind, Var};
use heli_fmu::description::{Causality, Description, Initial, ValueType};
use proptest::prelude::*;
use std::ptr::{null, null_mut};
use std::time::Duration;

#[derive(Debug, Clone)]
enum Call {
    EnterInitialization(f64, Option<f64>),
    ExitInitialization,
    EnterEventMode,
    EnterStepMode,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    /// fmi3EvaluateDiscreteStates.
    EvaluateDiscreteStates,
    /// fmi3GetDirectionalDerivative (or, `true`, fmi3GetAdjointDerivative) of
    /// the Float64 variable `unknown % count` by `known % count`, seed 1.
    Derivative(usize, usize, bool),
    /// fmi3DoStep from the current time.
    Step(f64),
    /// fmi3DoStep from the current time plus an offset (not the current time).
    StepElsewhere(f64, f64),
    /// Model Exchange: fmi3SetTime(current + dt).
    SetTime(f64),
    /// fmi3SetContinuousStates with the current states scaled, nContinuousStates + delta.
    SetStates(f64, i8),
    /// fmi3GetContinuousStateDerivatives with nContinuousStates + delta.
    GetDerivatives(i8),
    CompletedIntegratorStep,
    /// fmi3SetFloat64 of the FMI 3.0 Float64 variable `index % count`, every
    /// element to `value`, nValues = element count + delta.
    SetFloat64(usize, f64, i8),
    GetFloat64(usize, i8),
    /// The value reference of element k (≥ 2nd) of array `index % count`: never an FMI 3.0 variable.
    SetElement(usize, usize),
    SetInt64(usize, i64),
    SetBoolean(usize, bool),
    /// fmi3ActivateModelPartition at the next tick plus this many ticks (0: the next tick).
    Activate(i8),
    /// fmi3ActivateModelPartition half a tick after the next tick.
    ActivateOffGrid,
    /// fmi3GetIntervalDecimal of the clock (or of nothing, where the FMU has none).
    GetInterval,
    /// fmi3GetClock / fmi3SetClock of the clock (or of nothing).
    ClockAccess(bool),
    GetState,
    SetState,
    FreeState,
    SerializeRoundTrip,
    DeserializeBytes(Vec<u8>),
    Terminate,
    Reset,
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e3..1e3f64,
        Just(0.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(1e300),
        Just(5e-324),
        Just(1e-3),
        Just(0.01),
        Just(0.035),
    ]
}

fn delta() -> impl Strategy<Value = i8> {
    prop_oneof![6 => Just(0i8), 1 => Just(-1i8), 1 => Just(1i8)]
}

fn call() -> impl Strategy<Value = Call> {
    prop_oneof![
        1 => (prop_oneof![Just(0.0), Just(1.5), Just(-2.0), Just(f64::NAN), Just(1e17)], proptest::option::of(value()))
            .prop_map(|(a, b)| Call::EnterInitialization(a, b)),
        1 => Just(Call::ExitInitialization),
        1 => Just(Call::EnterEventMode),
        1 => Just(Call::EnterStepMode),
        1 => Just(Call::UpdateDiscreteStates),
        1 => Just(Call::EnterContinuousTimeMode),
        1 => Just(Call::EvaluateDiscreteStates),
        2 => (any::<usize>(), any::<usize>(), any::<bool>()).prop_map(|(u, k, a)| Call::Derivative(u, k, a)),
        3 => value().prop_map(Call::Step),
        1 => (value(), prop_oneof![Just(0.5), Just(-0.5), Just(1.0)]).prop_map(|(h, o)| Call::StepElsewhere(h, o)),
        2 => prop_oneof![Just(0.0), Just(1e-4), Just(1e-3), Just(0.004), Just(-0.5)].prop_map(Call::SetTime),
        1 => (prop_oneof![Just(1.0), Just(0.9), Just(f64::NAN)], delta()).prop_map(|(s, d)| Call::SetStates(s, d)),
        1 => delta().prop_map(Call::GetDerivatives),
        1 => Just(Call::CompletedIntegratorStep),
        3 => (any::<usize>(), value(), delta()).prop_map(|(i, v, d)| Call::SetFloat64(i, v, d)),
        2 => (any::<usize>(), delta()).prop_map(|(i, d)| Call::GetFloat64(i, d)),
        1 => (any::<usize>(), 1..200usize).prop_map(|(i, k)| Call::SetElement(i, k)),
        1 => (any::<usize>(), -1..5i64).prop_map(|(i, v)| Call::SetInt64(i, v)),
        1 => (any::<usize>(), any::<bool>()).prop_map(|(i, v)| Call::SetBoolean(i, v)),
        3 => prop_oneof![6 => Just(0i8), 1 => Just(-1i8), 1 => Just(1i8), 1 => Just(-3i8)].prop_map(Call::Activate),
        1 => Just(Call::ActivateOffGrid),
        1 => Just(Call::GetInterval),
        1 => any::<bool>().prop_map(Call::ClockAccess),
        1 => Just(Call::GetState),
        1 => Just(Call::SetState),
        1 => Just(Call::FreeState),
        1 => Just(Call::SerializeRoundTrip),
        1 => proptest::collection::vec(any::<u8>(), 0..300).prop_map(Call::DeserializeBytes),
        1 => Just(Call::Terminate),
        1 => Just(Call::Reset),
    ]
}

// ------------------------------------------------------------------ the model of the state machine

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    ClockActivationMode,
    Terminated,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Model {
    phase: Phase,
    start: f64,
    stop: Option<f64>,
    time: f64,
    /// Scheduled Execution: how many ticks were activated (the next is `start + ticks·T`).
    ticks: u64,
}

impl Model {
    const NEW: Model = Model { phase: Phase::Instantiated, start: 0.0, stop: None, time: 0.0, ticks: 0 };

    /// The time of the next tick plus `offset` ticks.
    fn tick(&self, interval: f64, offset: f64) -> f64 {
        self.start + (self.ticks as f64 + offset) * interval
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Verdict {
    Forbidden(&'static str),
    Legal(&'static [&'static str]),
    Unspecified(&'static str),
}

/// Why building the model may fail for legal parameter values (as in `tests/fuzz_calls.rs`).
const BUILD_FAILURES: &[&str] =
    &["invalid parameter", "controller design failed", "cannot be scheduled from startTime"];
/// Why a legal step may fail: an unstable open loop overflows, or too many samples in one step.
const STEP_FAILURES: &[&str] = &["overflow", "noise samples", "controller samples"];
/// A parameter value inside its range that its documented constraint ("> 0") excludes.
const CONSTRAINT_FAILURES: &[&str] = &["must be"];
/// Model Exchange: too many time events overdue at once, or a state asked for far past the pending event.
const EVENT_FAILURES: &[&str] = &["overdue", "past the pending time event"];
const POSITIVE: &[&str] =
    &["R[", "sample_period", "delta_max[", "x_max[", "airspeed", "noise_period", "scale_tau", "design_scale_tau"];

fn in_range(d: &Description, v: &Var, value: f64) -> bool {
    value.is_finite()
        && v.elements.iter().all(|&e| {
            let x = d.variables.by_value_reference(e).unwrap();
            if let ValueType::Enumeration(ty) = x.value_type {
                if ty.item(value as i32).is_none() {
                    return false;
                }
            }
            x.min.is_none_or(|min| value >= min) && x.max.is_none_or(|max| value <= max)
        })
}

fn causality(d: &Description, v: &Var) -> Causality {
    d.variables.by_value_reference(v.vr).unwrap().causality
}

/// A set of `v` (every element to `value`, nValues off by `delta`) in `phase`.
fn judge_set(d: &Description, kind: Kind, phase: Phase, v: &Var, value: f64, delta: i8, discrete: bool) -> Verdict {
    use Phase::*;
    let phases: &[Phase] = if discrete {
        // The FMU refuses discrete types in Continuous-Time Mode (a documented difference).
        &[Instantiated, InitializationMode, EventMode, StepMode]
    } else {
        &[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, StepMode]
    };
    if !phases.contains(&phase) && phase != ClockActivationMode {
        return Verdict::Forbidden("no fmi3Set{VariableType} in this state");
    }
    if delta != 0 {
        return Verdict::Forbidden("nValues is not the element count");
    }
    let first = d.variables.by_value_reference(v.vr).unwrap();
    // A continuous-time state (the state outputs): settable in Continuous-Time
    // Mode of Model Exchange (§3.2.1) and in Event Mode (§2.3.5, reinit =
    // false, the default), which Co-Simulation with event mode has too.
    let is_state = d.variables.all().iter().any(|x| x.derivative_of == Some(v.vr));
    let state = match phase {
        ContinuousTimeMode => kind == Kind::ModelExchange && is_state,
        _ => is_state,
    };
    let allowed = match (causality(d, v), phase) {
        (Causality::Parameter, Instantiated | InitializationMode) => true,
        // initial = exact (the state outputs: the initial states, §2.3.2, §2.3.3).
        (Causality::Output, Instantiated | InitializationMode) => first.initial == Some(Initial::Exact),
        // Continuous-time states: Continuous-Time Mode (§3.2.1) and Event Mode
        // (§2.3.5, reinit = false, the default).
        (Causality::Output, ContinuousTimeMode | EventMode) => state,
        (Causality::Input, InitializationMode | EventMode | StepMode | ClockActivationMode) => true,
        // Continuous-Time Mode: continuous inputs (all Float64 inputs here are continuous).
        (Causality::Input, ContinuousTimeMode) => !discrete,
        // Instantiated lists initial = exact or approx, which inputs do not declare.
        (Causality::Input, Instantiated) => return Verdict::Unspecified("an input in Instantiated"),
        _ => false,
    };
    if !allowed {
        return Verdict::Forbidden("the state's list excludes this variable");
    }
    if !in_range(d, v, value) {
        return Verdict::Unspecified("outside the declared range");
    }
    // FMI 3.0 names arrays by their base ("R" for R[1..4]).
    let positive = |p: &&str| v.name.starts_with(p) || v.name == p.trim_end_matches('[');
    if value <= 0.0 && POSITIVE.iter().any(positive) {
        return Verdict::Legal(CONSTRAINT_FAILURES);
    }
    Verdict::Legal(&[])
}

/// Why the FMU refuses a derivative in Initialization Mode that the text lists
/// (docs/FMI3.md): a design result or initial value by a parameter.
const NOT_PROVIDED: &[&str] = &["is not provided", "invalid parameter", "controller design failed"];

/// A directional or adjoint derivative of `unknown` by `known` in `phase`
/// (FMI 3.0 §2.2.12 for the unknowns, §2.4.8 for the knowns).
fn judge_derivative(d: &Description, kind: Kind, phase: Phase, unknown: &Var, known: &Var) -> Verdict {
    use Phase::*;
    let element = |vr: u32| d.variables.by_value_reference(vr).unwrap();
    let (u, k) = (element(unknown.vr), element(known.vr));
    let modelled = u.causality == Causality::Output || u.derivative_of.is_some();
    match phase {
        Instantiated => Verdict::Forbidden("no derivatives in Instantiated"),
        InitializationMode => {
            if u.initial_dependencies.is_none() {
                return Verdict::Forbidden("Initialization Mode: the unknowns are the InitialUnknowns");
            }
            let known_here = matches!(k.causality, Causality::Input | Causality::Independent)
                || k.initial == Some(heli_fmu::description::Initial::Exact);
            if !known_here {
                return Verdict::Forbidden("Initialization Mode: the knowns are inputs and exact variables");
            }
            // Served: an output or state derivative by an input, and every entry
            // its InitialUnknown's dependencies leave out (zero). The rest, the
            // documented refusal.
            let declared = |ue: u32, ke: u32| match &element(ue).initial_dependencies {
                Some(heli_fmu::description::Dependencies::Only(list)) => list.contains(&ke),
                _ => true,
            };
            let refused = !(k.causality == Causality::Input && modelled)
                && unknown.elements.iter().any(|&ue| known.elements.iter().any(|&ke| declared(ue, ke)));
            if refused {
                Verdict::Legal(NOT_PROVIDED)
            } else {
                Verdict::Legal(BUILD_FAILURES)
            }
        }
        _ => {
            let me = kind == Kind::ModelExchange;
            let is_state = |v: &heli_fmu::description::Variable| {
                d.variables.all().iter().any(|x| x.derivative_of == Some(v.value_reference))
            };
            if !(u.causality == Causality::Output || u.derivative_of.is_some()) {
                return Verdict::Forbidden("the unknowns are outputs and state derivatives");
            }
            if k.causality == Causality::Input || (me && is_state(k)) {
                if u.derivative_of.is_some() && !me {
                    return Verdict::Unspecified("a state derivative in Co-Simulation (not served)");
                }
                return Verdict::Legal(&[]);
            }
            if k.causality == Causality::Parameter {
                return Verdict::Unspecified("a parameter as a known after initialization (not served)");
            }
            Verdict::Forbidden("the knowns are inputs, states and parameters")
        }
    }
}

fn judge_step(m: &Model, t: f64, h: f64) -> Verdict {
    if m.phase != Phase::StepMode {
        return Verdict::Forbidden("fmi3DoStep only in Step Mode");
    }
    if t != m.time {
        // The FMU accepts importer rounding (docs/IMPORTERS.md: relative to the
        // time and the step); far beyond it the step is refused.
        if (t - m.time).abs() > 1e-6 * (m.time.abs() + h.abs()) {
            return Verdict::Forbidden("not from the current time");
        }
        return Verdict::Unspecified("within rounding of the current time");
    }
    let end = t + h;
    let legal = h > 0.0 && h.is_finite() && end > t && end.is_finite() && m.stop.is_none_or(|stop| end <= stop);
    if legal {
        Verdict::Legal(STEP_FAILURES)
    } else if h.is_nan() || h <= 0.0 {
        Verdict::Forbidden("communicationStepSize must be > 0")
    } else {
        Verdict::Unspecified("a step past stopTime, not representable, or too small to advance")
    }
}

/// The Float64 variables, arrays, enumerations and Booleans of an FMU.
struct Vars {
    float64: Vec<Var>,
    arrays: Vec<Var>,
    int64: Vec<Var>,
    boolean: Vec<Var>,
}

impl Vars {
    fn of(d: &Description) -> Vars {
        let all = |family| -> Vec<Var> {
            [
                Causality::Parameter,
                Causality::Input,
                Causality::Output,
                Causality::CalculatedParameter,
                Causality::Local,
            ]
            .into_iter()
            .flat_map(|c| fmi3::vars(d, c, family))
            .collect()
        };
        let float64 = all(Family::Float64);
        let arrays = float64.iter().filter(|v| v.n() > 1).cloned().collect();
        Vars { float64, arrays, int64: all(Family::Int64), boolean: all(Family::Boolean) }
    }
}

fn nth<T>(list: &[T], i: usize) -> Option<&T> {
    (!list.is_empty()).then(|| &list[i % list.len()])
}

fn judge(d: &Description, kind: Kind, vars: &Vars, m: &Model, state_live: bool, call: &Call) -> Verdict {
    use Phase::*;
    let phase = m.phase;
    let me = kind == Kind::ModelExchange;
    let events = kind == Kind::CoSimulationWithEvents;
    let only = |phases: &[Phase], why: &'static str, legal: Verdict| {
        if phases.contains(&phase) {
            legal
        } else {
            Verdict::Forbidden(why)
        }
    };
    let nx = d.variables.n_continuous_states();
    let se = kind == Kind::ScheduledExecution;
    match call {
        // §5.2.1: strictly increasing activation times, once per tick, at the
        // clock's ticks (constant interval from the start time).
        Call::Activate(offset) if se => {
            let verdict = if *offset == 0 { Verdict::Legal(&[]) } else { Verdict::Forbidden("not the next tick") };
            only(&[ClockActivationMode], "Clock Activation Mode only", verdict)
        }
        Call::ActivateOffGrid if se => {
            only(&[ClockActivationMode], "Clock Activation Mode only", Verdict::Forbidden("off the clock's grid"))
        }
        Call::Activate(_) | Call::ActivateOffGrid => Verdict::Forbidden("Scheduled Execution only"),
        // The constant clock's interval: Initialization Mode only (§2.2.8, §5.2.1).
        Call::GetInterval if se => only(&[InitializationMode], "Initialization Mode only", Verdict::Legal(&[])),
        // No clock: the call names none (nValueReferences = 0), so where the
        // functions are allowed (§2.3.3, §2.3.5) there is nothing to refuse.
        Call::GetInterval => {
            only(&[InitializationMode, EventMode], "no clock", Verdict::Unspecified("no clock, none named"))
        }
        // Without clocks the call names none: nothing to refuse in Event Mode,
        // where fmi3GetClock / fmi3SetClock are allowed (§2.3.5).
        Call::ClockAccess(_) if d.fmi3.clock.is_none() => {
            only(&[EventMode], "Event Mode only", Verdict::Unspecified("no clock, none named"))
        }
        Call::ClockAccess(_) => Verdict::Forbidden("no clock that fmi3GetClock / fmi3SetClock act on"),
        Call::EnterInitialization(start, stop) => {
            if phase != Instantiated {
                return Verdict::Forbidden("only in Instantiated");
            }
            if !start.is_finite() || stop.is_some_and(|s| !s.is_finite() || s < *start) {
                return Verdict::Forbidden("startTime not finite, or stopTime before it");
            }
            Verdict::Legal(&[])
        }
        Call::ExitInitialization => {
            only(&[InitializationMode], "only in Initialization Mode", Verdict::Legal(BUILD_FAILURES))
        }
        // §3.2.1: Continuous-Time Mode lists fmi3EnterEventMode; Event Mode does not (§2.3.5).
        Call::EnterEventMode if me => only(&[ContinuousTimeMode], "ME: from Continuous-Time Mode", Verdict::Legal(&[])),
        Call::EnterEventMode if events => only(&[StepMode], "CS: from Step Mode", Verdict::Legal(&[])),
        Call::EnterEventMode => Verdict::Forbidden("eventModeUsed = false"),
        Call::EnterStepMode if events => only(&[EventMode], "from Event Mode", Verdict::Legal(&[])),
        Call::EnterStepMode => Verdict::Forbidden("Co-Simulation with event mode only"),
        Call::UpdateDiscreteStates if me || events => {
            only(&[EventMode], "Event Mode only", Verdict::Legal(EVENT_FAILURES))
        }
        Call::UpdateDiscreteStates => Verdict::Forbidden("no event mode"),
        Call::EnterContinuousTimeMode if me => only(&[EventMode], "from Event Mode", Verdict::Legal(&[])),
        // §2.3.5: Event Mode only, where without providesEvaluateDiscreteStates it
        // is ignored (the FMU's documented reading, tests/state_table_fmi3.rs).
        Call::EvaluateDiscreteStates if me || events => only(&[EventMode], "Event Mode only", Verdict::Legal(&[])),
        Call::EvaluateDiscreteStates => Verdict::Forbidden("no event mode"),
        Call::Derivative(u, k, _) => match (nth(&vars.float64, *u), nth(&vars.float64, *k)) {
            (Some(unknown), Some(known)) => judge_derivative(d, kind, phase, unknown, known),
            _ => Verdict::Unspecified("no Float64 variable"),
        },
        Call::Step(h) if !me => judge_step(m, m.time, *h),
        Call::StepElsewhere(h, offset) if !me => judge_step(m, m.time + offset, *h),
        Call::SetTime(dt) if me => {
            let verdict = if *dt >= 0.0 { Verdict::Legal(&[]) } else { Verdict::Unspecified("before the last event") };
            // §3.2.1: Continuous-Time Mode only.
            only(&[ContinuousTimeMode], "Continuous-Time Mode only", verdict)
        }
        Call::SetStates(scale, delta) if me => {
            if phase != ContinuousTimeMode {
                return Verdict::Forbidden("Continuous-Time Mode only");
            }
            if *delta != 0 {
                return Verdict::Forbidden("nContinuousStates is not the number of states");
            }
            if scale.is_nan() {
                return Verdict::Forbidden("a state that is not finite");
            }
            Verdict::Legal(&[])
        }
        Call::GetDerivatives(delta) if me => {
            // In Initialization Mode the call builds the model, as fmi3Get* does, and may fail as it does.
            let reasons = if phase == InitializationMode { BUILD_FAILURES } else { &[] };
            let legal =
                if *delta == 0 { Verdict::Legal(reasons) } else { Verdict::Forbidden("wrong nContinuousStates") };
            let _ = nx;
            // FMI 3.0 §3.2: Initialization Mode lists it too (FMI 2.0 did not).
            only(
                &[InitializationMode, EventMode, ContinuousTimeMode, Terminated],
                "not before Initialization Mode",
                legal,
            )
        }
        Call::CompletedIntegratorStep if me => {
            only(&[ContinuousTimeMode], "Continuous-Time Mode only", Verdict::Legal(&[]))
        }
        Call::EnterContinuousTimeMode
        | Call::Step(_)
        | Call::StepElsewhere(..)
        | Call::SetTime(_)
        | Call::SetStates(..)
        | Call::GetDerivatives(_)
        | Call::CompletedIntegratorStep => Verdict::Forbidden("a function of the other interface"),
        Call::SetFloat64(i, value, delta) => match nth(&vars.float64, *i) {
            Some(v) => judge_set(d, kind, phase, v, *value, *delta, false),
            None => Verdict::Unspecified("no Float64 variable"),
        },
        Call::GetFloat64(i, delta) => {
            if phase == Instantiated {
                return Verdict::Forbidden("no fmi3Get{VariableType} in Instantiated");
            }
            if nth(&vars.float64, *i).is_some() && *delta != 0 {
                return Verdict::Forbidden("nValues is not the element count");
            }
            Verdict::Legal(BUILD_FAILURES)
        }
        Call::SetElement(i, _) if !vars.arrays.is_empty() => {
            let _ = i;
            Verdict::Forbidden("an array element's own value reference")
        }
        Call::SetElement(..) => Verdict::Unspecified("no array"),
        Call::SetInt64(i, value) => match nth(&vars.int64, *i) {
            Some(v) => judge_set(d, kind, phase, v, *value as f64, 0, true),
            None => Verdict::Unspecified("no Int64 variable"),
        },
        Call::SetBoolean(i, _) => match nth(&vars.boolean, *i) {
            Some(v) => judge_set(d, kind, phase, v, 0.0, 0, true),
            None => Verdict::Unspecified("no Boolean variable"),
        },
        // Model Exchange: a state far past the pending event cannot be taken.
        Call::GetState => Verdict::Legal(EVENT_FAILURES),
        Call::FreeState => Verdict::Legal(&[]),
        Call::SetState | Call::SerializeRoundTrip if state_live => Verdict::Legal(&[]),
        Call::SetState | Call::SerializeRoundTrip => Verdict::Forbidden("no FMU state (NULL)"),
        Call::DeserializeBytes(_) => Verdict::Forbidden("random bytes"),
        Call::Terminate => only(
            &[EventMode, ContinuousTimeMode, StepMode, ClockActivationMode],
            "only in super state Initialized",
            Verdict::Legal(&[]),
        ),
        Call::Reset => Verdict::Legal(&[]),
    }
}

/// The model after `call` returned fmi3OK (`last`: fmi3DoStep's lastSuccessfulTime).
fn advance(kind: Kind, m: &Model, saved: &Option<Model>, call: &Call, last: f64) -> Model {
    let mut next = *m;
    match call {
        Call::EnterInitialization(start, stop) => {
            (next.start, next.stop, next.time, next.ticks) = (*start, *stop, *start, 0);
            next.phase = Phase::InitializationMode;
        }
        Call::ExitInitialization if kind == Kind::CoSimulation => next.phase = Phase::StepMode,
        Call::ExitInitialization if kind == Kind::ScheduledExecution => next.phase = Phase::ClockActivationMode,
        Call::Activate(_) => next.ticks += 1,
        Call::ExitInitialization => next.phase = Phase::EventMode,
        Call::EnterEventMode => next.phase = Phase::EventMode,
        Call::EnterStepMode => next.phase = Phase::StepMode,
        Call::EnterContinuousTimeMode => next.phase = Phase::ContinuousTimeMode,
        Call::Step(_) | Call::StepElsewhere(..) => next.time = last,
        Call::SetTime(dt) => next.time = m.time + dt,
        Call::SetState => next = saved.expect("an accepted fmi3SetFMUState had a state"),
        Call::Terminate => next.phase = Phase::Terminated,
        Call::Reset => next = Model::NEW,
        _ => {}
    }
    next
}

// ------------------------------------------------------------------ the FMU

/// The instance's state, observed by calls that change nothing (see `tests/state_table_fmi3.rs`).
fn observe(fmu: &Fmi3) -> Phase {
    let get = unsafe { fmi3GetFloat64(fmu.instance, null(), 0, null_mut(), 0) };
    if get == Status::Error {
        return Phase::Instantiated;
    }
    fmu.clear_log();
    let status = unsafe { fmi3EnterInitializationMode(fmu.instance, 0, 0.0, 0.0, 0, 0.0) };
    assert_eq!(status, Status::Error, "{}: fmi3GetFloat64 answered, so not Instantiated", fmu.id());
    let message = fmu.last_message();
    match message.split("in state \"").nth(1).and_then(|rest| rest.split('"').next()) {
        Some("initialization mode") => Phase::InitializationMode,
        Some("event mode") => Phase::EventMode,
        Some("continuous-time mode") => Phase::ContinuousTimeMode,
        Some("step mode") => Phase::StepMode,
        Some("clock activation mode") => Phase::ClockActivationMode,
        Some("terminated") => Phase::Terminated,
        _ => panic!("{}: no state in \"{message}\"", fmu.id()),
    }
}

/// The serialised FMU state, where one can be taken (Model Exchange refuses far past a pending event).
fn try_blob(fmu: &Fmi3) -> Option<Vec<u8>> {
    let mut state: Fmi3FmuState = null_mut();
    unsafe {
        if fmi3GetFMUState(fmu.instance, &mut state) != Status::Ok {
            return None;
        }
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(fmu.instance, state, &mut size), Status::Ok);
        let mut bytes = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(fmu.instance, state, bytes.as_mut_ptr(), size), Status::Ok);
        assert_eq!(fmi3FreeFMUState(fmu.instance, &mut state), Status::Ok);
        Some(bytes)
    }
}

/// Runs `calls` on a fresh instance of `d` of `kind`, judging each answer; returns the statuses.
fn run(d: &'static Description, kind: Kind, calls: &[Call]) -> Vec<Status> {
    let fmu = Fmi3::new(d, kind);
    let id = fmu.id();
    let vars = Vars::of(d);
    let nx = d.variables.n_continuous_states();
    let mut model = Model::NEW;
    let mut saved: Option<Model> = None;
    let mut state: Fmi3FmuState = null_mut();
    let mut statuses = Vec::new();
    for (n, call) in calls.iter().enumerate() {
        let verdict = judge(d, kind, &vars, &model, !state.is_null(), call);
        let before = try_blob(&fmu);
        let i = fmu.instance;
        fmu.clear_log();
        let mut last = f64::NAN;
        let status = unsafe {
            match call {
                Call::EnterInitialization(start, stop) => {
                    fmi3EnterInitializationMode(i, 0, 0.0, *start, stop.is_some() as u8, stop.unwrap_or(0.0))
                }
                Call::ExitInitialization => fmi3ExitInitializationMode(i),
                Call::EnterEventMode => fmi3EnterEventMode(i),
                Call::EnterStepMode => fmi3EnterStepMode(i),
                Call::UpdateDiscreteStates => fmu.update_discrete_states().0,
                Call::EnterContinuousTimeMode => fmi3EnterContinuousTimeMode(i),
                Call::Step(h) | Call::StepElsewhere(h, _) => {
                    let t = match call {
                        Call::StepElsewhere(_, offset) => model.time + offset,
                        _ => model.time,
                    };
                    let (mut event, mut terminate, mut returned) = (9u8, 9u8, 9u8);
                    let status = fmi3DoStep(i, t, *h, 0, &mut event, &mut terminate, &mut returned, &mut last);
                    if status == Status::Ok {
                        let early = returned == 1;
                        assert_eq!(terminate, 0, "{id}: never asks to terminate");
                        assert_eq!(
                            event == 1,
                            early && kind == Kind::CoSimulationWithEvents,
                            "{id}: eventHandlingNeeded"
                        );
                        if early {
                            assert_eq!(
                                kind,
                                Kind::CoSimulationWithEvents,
                                "{id}: early return without earlyReturnAllowed"
                            );
                            assert!(
                                last > model.time && last < t + h,
                                "{id}: early return at {last}, step from {} to {t} + {h}",
                                model.time
                            );
                        } else {
                            assert_eq!(last, t + h, "{id}: lastSuccessfulTime of a whole step");
                        }
                    } else if model.phase == Phase::StepMode {
                        assert_eq!(
                            last.to_bits(),
                            model.time.to_bits(),
                            "{id}: a refused step reports where the FMU is"
                        );
                    }
                    status
                }
                Call::SetTime(dt) => fmi3SetTime(i, model.time + dt),
                Call::EvaluateDiscreteStates => fmi3EvaluateDiscreteStates(i),
                Call::Derivative(u, k, adjoint) => match (nth(&vars.float64, *u), nth(&vars.float64, *k)) {
                    (Some(unknown), Some(known)) => {
                        let (rows, columns) = (unknown.n(), known.n());
                        let (n_seed, n_out) = if *adjoint { (rows, columns) } else { (columns, rows) };
                        let seed = vec![1.0; n_seed];
                        let mut out = vec![0.0; n_out];
                        let (u, k, seed, out) = (&unknown.vr, &known.vr, seed.as_ptr(), out.as_mut_ptr());
                        if *adjoint {
                            fmi3GetAdjointDerivative(i, u, 1, k, 1, seed, n_seed, out, n_out)
                        } else {
                            fmi3GetDirectionalDerivative(i, u, 1, k, 1, seed, n_seed, out, n_out)
                        }
                    }
                    _ => fmi3GetDirectionalDerivative(i, null(), 0, null(), 0, null(), 0, null_mut(), 0),
                },
                Call::SetStates(scale, delta) => {
                    let mut x = vec![0.0; nx];
                    if model.phase == Phase::ContinuousTimeMode {
                        assert_eq!(fmi3GetContinuousStates(i, x.as_mut_ptr(), nx), Status::Ok);
                    }
                    x.iter_mut().for_each(|v| *v *= scale);
                    let n = (nx as isize + *delta as isize).max(0) as usize;
                    x.resize(n.max(1), 0.0);
                    fmi3SetContinuousStates(i, x.as_ptr(), n)
                }
                Call::GetDerivatives(delta) => {
                    let n = (nx as isize + *delta as isize).max(0) as usize;
                    let mut dx = vec![0.0; n.max(1)];
                    fmi3GetContinuousStateDerivatives(i, dx.as_mut_ptr(), n)
                }
                Call::CompletedIntegratorStep => fmi3CompletedIntegratorStep(i, 0, &mut 9, &mut 9),
                Call::SetFloat64(k, value, delta) => match nth(&vars.float64, *k) {
                    Some(v) => {
                        let n = (v.n() as isize + *delta as isize).max(0) as usize;
                        let values = vec![*value; n.max(1)];
                        fmi3SetFloat64(i, &v.vr, 1, values.as_ptr(), n)
                    }
                    None => fmi3SetFloat64(i, null(), 0, null(), 0),
                },
                Call::GetFloat64(k, delta) => match nth(&vars.float64, *k) {
                    Some(v) => {
                        let n = (v.n() as isize + *delta as isize).max(0) as usize;
                        let mut out = vec![0.0; n.max(1)];
                        fmi3GetFloat64(i, &v.vr, 1, out.as_mut_ptr(), n)
                    }
                    None => fmi3GetFloat64(i, null(), 0, null_mut(), 0),
                },
                Call::SetElement(k, e) => match nth(&vars.arrays, *k) {
                    Some(v) => {
                        let element = v.elements[1 + e % (v.n() - 1)];
                        fmi3SetFloat64(i, &element, 1, &1.0, 1)
                    }
                    None => fmi3SetFloat64(i, null(), 0, null(), 0),
                },
                Call::SetInt64(k, value) => match nth(&vars.int64, *k) {
                    Some(v) => {
                        let values = vec![*value; v.n()];
                        fmi3SetInt64(i, &v.vr, 1, values.as_ptr(), v.n())
                    }
                    None => fmi3SetInt64(i, null(), 0, null(), 0),
                },
                Call::SetBoolean(k, value) => match nth(&vars.boolean, *k) {
                    Some(v) => {
                        let values = vec![*value as u8; v.n()];
                        fmi3SetBoolean(i, &v.vr, 1, values.as_ptr(), v.n())
                    }
                    None => fmi3SetBoolean(i, null(), 0, null(), 0),
                },
                Call::Activate(offset) => match &d.fmi3.clock {
                    Some(c) => fmi3ActivateModelPartition(i, c.value_reference, model.tick(c.interval, *offset as f64)),
                    None => fmi3ActivateModelPartition(i, 0, 0.0),
                },
                Call::ActivateOffGrid => match &d.fmi3.clock {
                    Some(c) => fmi3ActivateModelPartition(i, c.value_reference, model.tick(c.interval, 0.5)),
                    None => fmi3ActivateModelPartition(i, 0, 0.5),
                },
                Call::GetInterval => match &d.fmi3.clock {
                    Some(c) => {
                        let (mut interval, mut qualifier) = (f64::NAN, 0);
                        let status = fmi3GetIntervalDecimal(i, &c.value_reference, 1, &mut interval, &mut qualifier);
                        if status == Status::Ok {
                            assert_eq!(interval, c.interval, "{id}: the declared intervalDecimal");
                            assert!(qualifier == 1 || qualifier == 2, "{id}: qualifier {qualifier}");
                        }
                        status
                    }
                    None => fmi3GetIntervalDecimal(i, null(), 0, null_mut(), null_mut()),
                },
                Call::ClockAccess(get) => {
                    let vrs: Vec<u32> = d.fmi3.clock.iter().map(|c| c.value_reference).collect();
                    let (mut out, flags) = (vec![0u8; vrs.len().max(1)], vec![1u8; vrs.len().max(1)]);
                    if *get {
                        fmi3GetClock(i, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                    } else {
                        fmi3SetClock(i, vrs.as_ptr(), vrs.len(), flags.as_ptr())
                    }
                }
                Call::GetState => fmi3GetFMUState(i, &mut state),
                Call::SetState => fmi3SetFMUState(i, state),
                Call::FreeState => fmi3FreeFMUState(i, &mut state),
                Call::SerializeRoundTrip => {
                    let mut size = 0;
                    let s = fmi3SerializedFMUStateSize(i, state, &mut size);
                    if s == Status::Ok {
                        let mut blob = vec![0u8; size];
                        assert_eq!(fmi3SerializeFMUState(i, state, blob.as_mut_ptr(), size), Status::Ok);
                        // A buffer one byte short is refused.
                        assert_eq!(fmi3SerializeFMUState(i, state, blob.as_mut_ptr(), size - 1), Status::Error);
                        let mut copy: Fmi3FmuState = null_mut();
                        let status = fmi3DeserializeFMUState(i, blob.as_ptr(), size, &mut copy);
                        assert_eq!(
                            status,
                            Status::Ok,
                            "{id}: a blob this FMU wrote must read back: {}",
                            fmu.last_message()
                        );
                        assert_eq!(fmi3FreeFMUState(i, &mut state), Status::Ok);
                        state = copy;
                        status
                    } else {
                        s
                    }
                }
                Call::DeserializeBytes(bytes) => {
                    let mut slot: Fmi3FmuState = null_mut();
                    let status = fmi3DeserializeFMUState(i, bytes.as_ptr(), bytes.len(), &mut slot);
                    assert!(slot.is_null(), "{id}: refused bytes made a state");
                    status
                }
                Call::Terminate => fmi3Terminate(i),
                Call::Reset => fmi3Reset(i),
            }
        };
        let message = fmu.last_message();
        let what = format!("{id}, call {n} {call:?} in {model:?}");
        match &verdict {
            Verdict::Forbidden(why) => {
                assert_eq!(status, Status::Error, "{what}: forbidden ({why}), yet it returned {status:?}")
            }
            Verdict::Legal(reasons) => match status {
                Status::Ok => {}
                Status::Error => assert!(
                    reasons.iter().any(|r| message.contains(r)),
                    "{what}: a legal call was refused for no documented reason: {message}"
                ),
                other => panic!("{what}: a legal call returned {other:?} ({message})"),
            },
            Verdict::Unspecified(_) => {
                assert!(matches!(status, Status::Ok | Status::Discard | Status::Error), "{what}: returned {status:?}")
            }
        }
        if status == Status::Ok {
            let next = advance(kind, &model, &saved, call, last);
            match call {
                Call::GetState => saved = Some(model),
                Call::FreeState => saved = None,
                _ => {}
            }
            model = next;
        } else {
            assert!(!message.is_empty(), "{what}: refused without a message");
            // A refused call changes nothing: the whole serialised state, byte for byte.
            if let Some(before) = before {
                let after = try_blob(&fmu);
                assert!(after.as_ref() == Some(&before), "{what}: refused ({message}), but the FMU state changed");
            }
        }
        assert_eq!(state.is_null(), saved.is_none(), "{what}: the FMU state slot");
        let phase = observe(&fmu);
        assert_eq!(phase, model.phase, "{what} returned {status:?}: the instance is in another state than the model");
        statuses.push(status);
    }
    unsafe {
        fmi3FreeFMUState(fmu.instance, &mut state);
    }
    drop(fmu);
    statuses
}

/// Runs `calls` on every FMU and kind on a thread of its own; a case that
/// does not end within `limit` fails (a hang must not stall the suite).
fn run_all(calls: Vec<Call>) {
    let (tx, rx) = std::sync::mpsc::channel();
    let case = calls.clone();
    std::thread::spawn(move || {
        for d in fmi3::every_fmu() {
            for kind in fmi3::kinds(d) {
                let statuses = run(d, kind, &case);
                assert_eq!(statuses.len(), case.len());
            }
        }
        let _ = tx.send(());
    });
    match rx.recv_timeout(Duration::from_secs(20)) {
        Ok(()) => {}
        // The thread panicked: the channel closed; its message is printed above.
        Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => panic!("a case failed: {calls:?}"),
        Err(std::sync::mpsc::RecvTimeoutError::Timeout) => panic!("a case did not end within 20 s: {calls:?}"),
    }
}

/// Sequences that start with initialization (and, for event mode, leave it), so that running is fuzzed too.
fn sequence() -> impl Strategy<Value = Vec<Call>> {
    proptest::collection::vec(call(), 1..30).prop_map(|mut calls| {
        calls.splice(
            0..0,
            [
                Call::EnterInitialization(0.0, None),
                Call::ExitInitialization,
                Call::UpdateDiscreteStates,
                Call::EnterStepMode,
                Call::EnterContinuousTimeMode,
                Call::Activate(0),
            ],
        );
        calls
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn random_fmi3_sequences_follow_the_state_machine(calls in sequence()) {
        run_all(calls);
    }

    #[test]
    fn random_fmi3_sequences_from_instantiated_follow_the_state_machine(calls in proptest::collection::vec(call(), 1..30)) {
        run_all(calls);
    }
}

/// The judge on hand-made cases, so that a model that forbade or allowed everything would fail here.
#[test]
fn the_model_of_the_fmi3_state_machine_judges_known_calls() {
    let d = heli_fmu::description::helicopter();
    let vars = Vars::of(d);
    let at = |phase| Model { phase, ..Model::NEW };
    use Phase::*;
    let forbidden = |k: Kind, m: &Model, c: &Call| matches!(judge(d, k, &vars, m, false, c), Verdict::Forbidden(_));
    let legal = |k: Kind, m: &Model, c: &Call| matches!(judge(d, k, &vars, m, false, c), Verdict::Legal(_));
    let q = vars.float64.iter().position(|v| v.name == "Q").unwrap();
    let u_ref = vars.float64.iter().position(|v| v.name == "u_ref").unwrap();
    assert!(forbidden(Kind::CoSimulation, &at(Instantiated), &Call::Step(0.01)));
    assert!(legal(Kind::CoSimulation, &at(StepMode), &Call::Step(0.01)));
    assert!(forbidden(Kind::CoSimulation, &at(StepMode), &Call::StepElsewhere(0.01, 0.5)));
    assert!(forbidden(Kind::ModelExchange, &at(EventMode), &Call::Step(0.01)));
    assert!(forbidden(Kind::CoSimulation, &at(StepMode), &Call::EnterEventMode), "eventModeUsed = false");
    assert!(legal(Kind::CoSimulationWithEvents, &at(StepMode), &Call::EnterEventMode));
    assert!(legal(Kind::CoSimulationWithEvents, &at(EventMode), &Call::EnterStepMode));
    assert!(legal(Kind::CoSimulation, &at(InitializationMode), &Call::SetFloat64(q, 1.0, 0)));
    assert!(forbidden(Kind::CoSimulation, &at(InitializationMode), &Call::SetFloat64(q, 1.0, -1)), "nValues 12 for Q");
    assert!(forbidden(Kind::CoSimulation, &at(StepMode), &Call::SetFloat64(q, 1.0, 0)), "a fixed parameter");
    assert!(legal(Kind::ModelExchange, &at(ContinuousTimeMode), &Call::SetFloat64(u_ref, 1.0, 0)));
    assert!(forbidden(Kind::CoSimulation, &at(Terminated), &Call::SetFloat64(u_ref, 1.0, 0)));
    assert!(forbidden(Kind::CoSimulation, &at(InitializationMode), &Call::SetElement(0, 3)));
    assert!(forbidden(Kind::ModelExchange, &at(EventMode), &Call::SetStates(1.0, 0)));
    assert!(legal(Kind::ModelExchange, &at(ContinuousTimeMode), &Call::SetStates(1.0, 0)));
    assert!(forbidden(Kind::ModelExchange, &at(ContinuousTimeMode), &Call::SetStates(1.0, 1)));
    assert!(forbidden(Kind::CoSimulation, &at(Instantiated), &Call::GetFloat64(0, 0)));
    assert!(forbidden(Kind::CoSimulation, &at(Terminated), &Call::Terminate));
    assert!(legal(Kind::CoSimulation, &at(Terminated), &Call::Reset));
    // FMI 3.0 §3.2.1, §2.3.5 (issue 24).
    assert!(forbidden(Kind::ModelExchange, &at(EventMode), &Call::EnterEventMode), "already in Event Mode");
    assert!(legal(Kind::ModelExchange, &at(ContinuousTimeMode), &Call::EnterEventMode));
    assert!(forbidden(Kind::ModelExchange, &at(EventMode), &Call::SetTime(1e-3)), "Continuous-Time Mode only");
    assert!(forbidden(Kind::CoSimulationWithEvents, &at(StepMode), &Call::EvaluateDiscreteStates));
    assert!(forbidden(Kind::ModelExchange, &at(ContinuousTimeMode), &Call::EvaluateDiscreteStates));
    assert!(legal(Kind::ModelExchange, &at(EventMode), &Call::EvaluateDiscreteStates));
    let k = vars.float64.iter().position(|v| v.name == "K").unwrap();
    let delta = vars.float64.iter().position(|v| v.name == "delta_lat").unwrap();
    let judged = |m: &Model, c: &Call| judge(d, Kind::CoSimulation, &vars, m, false, c);
    assert_eq!(judged(&at(InitializationMode), &Call::Derivative(k, q, false)), Verdict::Legal(NOT_PROVIDED));
    assert_eq!(judged(&at(InitializationMode), &Call::Derivative(k, u_ref, true)), Verdict::Legal(BUILD_FAILURES));
    assert_eq!(judged(&at(InitializationMode), &Call::Derivative(delta, u_ref, false)), Verdict::Legal(BUILD_FAILURES));
    assert!(
        forbidden(Kind::CoSimulation, &at(InitializationMode), &Call::Derivative(q, u_ref, false)),
        "Q is no unknown"
    );
    assert!(forbidden(Kind::CoSimulation, &at(StepMode), &Call::Derivative(k, u_ref, false)), "K after initialization");
    assert!(forbidden(Kind::CoSimulation, &at(Instantiated), &Call::Derivative(delta, u_ref, false)));
    let stopped = Model { phase: StepMode, stop: Some(1.0), ..Model::NEW };
    assert!(!legal(Kind::CoSimulation, &stopped, &Call::Step(2.0)), "past stopTime");
    // The state outputs (issue 24): exact start values before initialization
    // ends; continuous states in Model Exchange's Continuous-Time and Event Mode.
    let theta = vars.float64.iter().position(|v| v.name == "theta").unwrap();
    assert!(legal(Kind::CoSimulation, &at(Instantiated), &Call::SetFloat64(theta, 0.1, 0)));
    assert!(legal(Kind::ModelExchange, &at(InitializationMode), &Call::SetFloat64(theta, 0.1, 0)));
    assert!(forbidden(Kind::CoSimulation, &at(StepMode), &Call::SetFloat64(theta, 0.1, 0)));
    assert!(legal(Kind::ModelExchange, &at(ContinuousTimeMode), &Call::SetFloat64(theta, 0.1, 0)));
    assert!(legal(Kind::ModelExchange, &at(EventMode), &Call::SetFloat64(theta, 0.1, 0)));
    assert!(forbidden(Kind::ModelExchange, &at(Terminated), &Call::SetFloat64(theta, 0.1, 0)));
    let delta_lat = vars.float64.iter().position(|v| v.name == "delta_lat").unwrap();
    assert!(forbidden(Kind::ModelExchange, &at(InitializationMode), &Call::SetFloat64(delta_lat, 0.1, 0)));
    // Scheduled Execution (HelicopterControllerSE): the next tick only, in Clock Activation Mode.
    let se = heli_fmu::description::controller_se();
    let se_vars = Vars::of(se);
    let judge_se = |m: &Model, c: &Call| judge(se, Kind::ScheduledExecution, &se_vars, m, false, c);
    let cam = at(ClockActivationMode);
    assert!(matches!(judge_se(&cam, &Call::Activate(0)), Verdict::Legal(_)));
    for wrong in [Call::Activate(-1), Call::Activate(1), Call::ActivateOffGrid, Call::Step(0.01), Call::EnterEventMode]
    {
        assert!(matches!(judge_se(&cam, &wrong), Verdict::Forbidden(_)), "{wrong:?}");
    }
    assert!(matches!(judge_se(&at(InitializationMode), &Call::Activate(0)), Verdict::Forbidden(_)));
    assert!(matches!(judge_se(&at(InitializationMode), &Call::GetInterval), Verdict::Legal(_)));
    assert!(matches!(judge_se(&cam, &Call::GetInterval), Verdict::Forbidden(_)));
    let u = se_vars.float64.iter().position(|v| v.name == "u").unwrap();
    assert!(matches!(judge_se(&cam, &Call::SetFloat64(u, 1.0, 0)), Verdict::Legal(_)), "a clocked input");
    assert!(matches!(judge_se(&at(Terminated), &Call::SetFloat64(u, 1.0, 0)), Verdict::Forbidden(_)));
}

/// A bug the fuzzer found: a parameter value the FMU accepts one by one
/// (airspeed = 5e-324 ft/s: > 0) went into an FMU state that serialised, but
/// the FMU refused to deserialise its own blob ("airspeed ... gives a
/// bandwidth V/L = 0e0 rad/s that cannot be represented"), a check of the
/// parameters' combination that belongs to initialization. A serialised
/// state must read back (FMI 3.0 §2.2.6.4); the combination is refused when
/// the instance starts.
#[test]
fn a_state_with_a_tiny_airspeed_reads_back() {
    let d = heli_fmu::description::turbulence();
    let fmu = Fmi3::new(d, Kind::CoSimulation);
    let airspeed = d.variables.by_name("airspeed").unwrap().value_reference;
    assert_eq!(fmu.set_f64(&[airspeed], &[5e-324]), Status::Ok);
    let blob = fmu.blob();
    // Read back by a fresh instance and set: the value is back, and starting refuses it.
    let fresh = Fmi3::new(d, Kind::CoSimulation);
    let mut state: Fmi3FmuState = null_mut();
    let status = unsafe { fmi3DeserializeFMUState(fresh.instance, blob.as_ptr(), blob.len(), &mut state) };
    assert_eq!(status, Status::Ok, "{}", fresh.last_message());
    assert_eq!(unsafe { fmi3SetFMUState(fresh.instance, state) }, Status::Ok, "{}", fresh.last_message());
    assert_eq!(
        unsafe { fmi3EnterInitializationMode(fresh.instance, 0, 0.0, 0.0, 0, 0.0) },
        Status::Ok,
        "{}",
        fresh.last_message()
    );
    assert_eq!(fresh.get_f64(&[airspeed], 1), (Status::Ok, vec![5e-324]));
    assert_eq!(unsafe { fmi3ExitInitializationMode(fresh.instance) }, Status::Error);
    assert!(fresh.last_message().contains("cannot be represented"), "{}", fresh.last_message());
    unsafe { fmi3FreeFMUState(fresh.instance, &mut state) };
}

/// A bug the fuzzer found: a step refused because the open-loop state
/// overflows (an input of 1e300 held over 707 s) left the discretisation of
/// its length in the FMU's cache, whose layout is part of a saved state (it
/// decides which exact length later steps share, docs/SAVED_STATE.md). The
/// length is now held only once a step over it succeeded.
#[test]
fn a_refused_overflowing_step_changes_nothing() {
    let d = heli_fmu::description::plant();
    let mut fmu = Fmi3::new(d, Kind::CoSimulation);
    fmu.init();
    let delta_lat = d.variables.by_name("delta_lat").unwrap().value_reference;
    assert_eq!(fmu.set_f64(&[delta_lat], &[1e300]), Status::Ok);
    let before = fmu.blob();
    let (status, _, _, last) = fmu.step(707.5284582497586);
    assert_eq!(status, Status::Error);
    assert!(fmu.last_message().contains("overflows"), "{}", fmu.last_message());
    assert_eq!(last, 0.0, "lastSuccessfulTime is where the FMU still is");
    assert!(fmu.blob() == before, "the refused step changed the FMU state");
    // A legal step afterwards still works (and is held).
    assert_eq!(fmu.set_f64(&[delta_lat], &[0.0]), Status::Ok);
    assert_eq!(fmu.step(0.01).0, Status::Ok, "{}", fmu.last_message());
}
