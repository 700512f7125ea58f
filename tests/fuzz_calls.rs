//! Random call sequences and values through the C ABI (issue 5, proof (a);
//! issue 13, item 2a), for every FMU of the library, as Co-Simulation
//! instances: whatever an importer or conformance tool sends, every call
//! returns a status, the process survives, and the answers follow the FMI 2.0
//! Co-Simulation state table (section 4.2.4).
//!
//! A model of the instance (its state in the table, start and stop time, time,
//! the saved FMU state) is kept beside it and updated only when a call returns
//! fmi2OK. Each call is judged against the model before it is made:
//!
//! - **forbidden**: the table has no "x" for it in the current state, or its
//!   footnote excludes the variable (setting an output, a calculated parameter
//!   or the time, or a fixed parameter after initialization): it must return
//!   fmi2Error;
//! - **legal** (the table allows it, the arguments are legal; see [`judge`]):
//!   it must return fmi2OK, or fmi2Error only for one of the reasons the FMUs
//!   document for legal calls whose outcome depends on the model — a design
//!   that has no solution for the parameters set, a parameter value inside its
//!   declared range that the documented constraint ("> 0") excludes, a step of
//!   the unstable open loop that overflows, a step that crosses more noise or
//!   controller samples than the documented 2.5·10⁵ per step, a start time too large
//!   to resolve the sample period, reading the gain of a continuous design that
//!   failed where it does not act. Each reason is recognised by its message;
//! - **unspecified**: arguments the standard does not make legal (a value
//!   reference of another type, NaN, a step not at the current time, …, or a
//!   case the table leaves open: an input set in state instantiated, a
//!   non-output read in initialization mode): any of fmi2OK, fmi2Discard,
//!   fmi2Error.
//!
//! After every call the instance's state is observed (by three calls that
//! change nothing, see `observe`) and compared with the model, and from step
//! complete on its time (fmi2LastSuccessfulTime) too. proptest shrinks any
//! failing sequence.

#[path = "common/callbacks.rs"]
mod callbacks;
use heli_fmu::description::{Causality, Description, Initial, ValueType, Variable};
use heli_fmu::fmi2::exports::*;
use heli_fmu::models;
use proptest::prelude::*;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

#[derive(Debug, Clone)]
enum Call {
    SetupExperiment(f64, Option<f64>),
    EnterInitialization,
    ExitInitialization,
    DoStep(f64, f64),
    StepAtCurrentTime(f64),
    SetReal(u32, f64),
    SetInteger(u32, i32),
    SetBoolean(u32, bool),
    GetReal(u32),
    GetInteger(u32),
    GetBoolean(u32),
    GetState,
    SetState,
    FreeState,
    SerializeRoundTrip,
    DeserializeBytes(Vec<u8>),
    DirectionalDerivative(u32, u32, f64),
    Terminate,
    Reset,
    DebugLogging(bool),
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e3..1e3f64,
        Just(0.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(-f64::INFINITY),
        Just(1e300),
        Just(-1e300),
        Just(5e-324),
        Just(1e-3),
        Just(0.01),
    ]
}

/// Value references of any of the FMUs, and some of none.
fn reference() -> impl Strategy<Value = u32> {
    let n = models::ALL.iter().map(|m| m.description().variables.len()).max().unwrap_or(1) as u32;
    prop_oneof![0..n, Just(n), Just(u32::MAX)]
}

fn call() -> impl Strategy<Value = Call> {
    prop_oneof![
        (value(), proptest::option::of(value())).prop_map(|(a, b)| Call::SetupExperiment(a, b)),
        Just(Call::EnterInitialization),
        Just(Call::ExitInitialization),
        (value(), value()).prop_map(|(t, h)| Call::DoStep(t, h)),
        value().prop_map(Call::StepAtCurrentTime),
        (reference(), value()).prop_map(|(r, v)| Call::SetReal(r, v)),
        (reference(), -3..5i32).prop_map(|(r, v)| Call::SetInteger(r, v)),
        (reference(), any::<bool>()).prop_map(|(r, v)| Call::SetBoolean(r, v)),
        reference().prop_map(Call::GetReal),
        reference().prop_map(Call::GetInteger),
        reference().prop_map(Call::GetBoolean),
        Just(Call::GetState),
        Just(Call::SetState),
        Just(Call::FreeState),
        Just(Call::SerializeRoundTrip),
        proptest::collection::vec(any::<u8>(), 0..700).prop_map(Call::DeserializeBytes),
        (reference(), reference(), value()).prop_map(|(u, k, s)| Call::DirectionalDerivative(u, k, s)),
        Just(Call::Terminate),
        Just(Call::Reset),
        any::<bool>().prop_map(Call::DebugLogging),
    ]
}

// ------------------------------------------------------------------ the model of the state table

/// The Co-Simulation states of FMI 2.0 these FMUs reach (stepInProgress,
/// stepFailed and stepCanceled need an asynchronous or discarding fmi2DoStep).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
}

/// What the instance should be: its state, experiment and time.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Model {
    phase: Phase,
    start: f64,
    stop: Option<f64>,
    time: f64,
}

impl Model {
    const NEW: Model = Model { phase: Phase::Instantiated, start: 0.0, stop: None, time: 0.0 };
}

/// How a call must be answered (module documentation).
#[derive(Debug, Clone, PartialEq)]
enum Verdict {
    Forbidden(&'static str),
    /// Legal; fmi2Error only with a message containing one of these.
    Legal(&'static [&'static str]),
    Unspecified(&'static str),
}

/// Why building the model may fail for legal parameter values (`fmi2ExitInitializationMode`,
/// or a read in initialization mode, which builds it): `sim::SimError`, `turbulence::TurbulenceError`.
const BUILD_FAILURES: &[&str] =
    &["invalid parameter", "controller design failed", "cannot be scheduled from startTime"];
/// Why a legal step may fail: the open loop is unstable (`overflow`), or the step crosses
/// more than `sim::MAX_NOISE_SAMPLES_PER_STEP` (turbulence: `MAX_SAMPLES_PER_STEP`) samples.
const STEP_FAILURES: &[&str] = &["overflow", "noise samples", "controller samples"];
/// Reading a calculated parameter of a continuous design that failed where it does not act
/// (`sim::Simulation::continuous_gain`), or building the model in initialization mode.
const READ_FAILURES: &[&str] = &["invalid parameter", "controller design failed", "cannot be scheduled from startTime"];
/// A parameter value inside its declared range that its documented constraint excludes.
const CONSTRAINT_FAILURES: &[&str] = &["must be"];
/// Parameters whose description demands `> 0` beyond the declared `min`/`max`.
const POSITIVE: &[&str] =
    &["R[", "sample_period", "delta_max[", "x_max[", "airspeed", "noise_period", "scale_tau", "design_scale_tau"];

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Family {
    Real,
    Integer,
    Boolean,
}

fn family(v: &Variable) -> Family {
    match v.value_type {
        ValueType::Real => Family::Real,
        ValueType::Integer | ValueType::Enumeration(_) => Family::Integer,
        ValueType::Boolean => Family::Boolean,
        other => panic!("these FMUs have no {other:?} variables"),
    }
}

/// The variable behind `vr` if it is of `wanted`'s base type.
fn typed(d: &Description, vr: u32, wanted: Family) -> Option<&Variable> {
    d.variables.by_value_reference(vr).filter(|v| family(v) == wanted)
}

/// Whether `value` is inside the declared range (and an item of an enumeration).
fn in_range(v: &Variable, value: f64) -> bool {
    if !value.is_finite() {
        return false;
    }
    if let ValueType::Enumeration(ty) = v.value_type {
        if ty.item(value as i32).is_none() {
            return false;
        }
    }
    v.min.is_none_or(|min| value >= min) && v.max.is_none_or(|max| value <= max)
}

/// `fmi2Set*` of `vr` to `value` in `phase`.
fn judge_set(d: &Description, phase: Phase, vr: u32, wanted: Family, value: f64) -> Verdict {
    if phase == Phase::Terminated {
        return Verdict::Forbidden("no fmi2SetXXX in terminated");
    }
    let Some(v) = typed(d, vr, wanted) else {
        return Verdict::Unspecified("not a variable of this type");
    };
    let allowed = match (v.causality, phase) {
        // Footnotes 1 and 3: initial = exact (the parameters, and the state outputs'
        // start values: the initial states) before initialization ends.
        (Causality::Parameter, Phase::Instantiated | Phase::InitializationMode) => true,
        (Causality::Output, Phase::Instantiated | Phase::InitializationMode) => v.initial == Some(Initial::Exact),
        // Footnote 3: inputs in initialization mode; footnote 6: inputs in step complete.
        (Causality::Input, Phase::InitializationMode | Phase::StepComplete) => true,
        // Footnote 1 names initial = exact/approx, which inputs do not declare.
        (Causality::Input, Phase::Instantiated) => return Verdict::Unspecified("an input in instantiated"),
        // Footnote 6: only tunable parameters (none here) after initialization; outputs,
        // calculated parameters, locals and the time never.
        _ => false,
    };
    if !allowed {
        return Verdict::Forbidden("the footnotes exclude this variable here");
    }
    if !in_range(v, value) {
        return Verdict::Unspecified("outside the declared range");
    }
    if value <= 0.0 && POSITIVE.iter().any(|p| v.name.starts_with(p)) {
        return Verdict::Legal(CONSTRAINT_FAILURES);
    }
    Verdict::Legal(&[])
}

/// `fmi2Get*` of `vr` in `phase`.
fn judge_get(d: &Description, phase: Phase, vr: u32, wanted: Family) -> Verdict {
    match phase {
        Phase::Instantiated => Verdict::Forbidden("no fmi2GetXXX in instantiated"),
        _ => match typed(d, vr, wanted) {
            None => Verdict::Unspecified("not a variable of this type"),
            // Footnote 2: outputs in initialization mode.
            Some(v) if phase == Phase::InitializationMode && v.causality != Causality::Output => {
                Verdict::Unspecified("footnote 2: outputs only")
            }
            Some(_) if phase == Phase::InitializationMode => Verdict::Legal(BUILD_FAILURES),
            Some(_) => Verdict::Legal(READ_FAILURES),
        },
    }
}

/// A step from `t` by `h` in the state `m`.
fn judge_step(m: &Model, t: f64, h: f64) -> Verdict {
    if m.phase != Phase::StepComplete {
        return Verdict::Forbidden("fmi2DoStep only in step complete");
    }
    let end = t + h;
    let legal =
        h > 0.0 && h.is_finite() && t == m.time && end > t && end.is_finite() && m.stop.is_none_or(|stop| end <= stop);
    if legal {
        Verdict::Legal(STEP_FAILURES)
    } else {
        Verdict::Unspecified("not a step from the current time, or past stopTime")
    }
}

fn judge(d: &Description, m: &Model, state_live: bool, call: &Call) -> Verdict {
    use Phase::*;
    let phase = m.phase;
    match *call {
        Call::SetupExperiment(start, stop) => match phase {
            Instantiated if start.is_finite() && stop.is_none_or(|s| s.is_finite() && s >= start) => {
                Verdict::Legal(&[])
            }
            Instantiated => Verdict::Unspecified("a start or stop time that is not legal"),
            _ => Verdict::Forbidden("fmi2SetupExperiment only in instantiated"),
        },
        Call::EnterInitialization if phase == Instantiated => Verdict::Legal(&[]),
        Call::EnterInitialization => Verdict::Forbidden("only in instantiated"),
        Call::ExitInitialization if phase == InitializationMode => Verdict::Legal(BUILD_FAILURES),
        Call::ExitInitialization => Verdict::Forbidden("only in initialization mode"),
        Call::DoStep(t, h) => judge_step(m, t, h),
        Call::StepAtCurrentTime(h) => judge_step(m, observed_time(m), h),
        Call::SetReal(vr, v) => judge_set(d, phase, vr, Family::Real, v),
        Call::SetInteger(vr, v) => judge_set(d, phase, vr, Family::Integer, f64::from(v)),
        Call::SetBoolean(vr, _) => judge_set(d, phase, vr, Family::Boolean, 0.0),
        Call::GetReal(vr) => judge_get(d, phase, vr, Family::Real),
        Call::GetInteger(vr) => judge_get(d, phase, vr, Family::Integer),
        Call::GetBoolean(vr) => judge_get(d, phase, vr, Family::Boolean),
        // Every reachable state (canGetAndSetFMUstate, canSerializeFMUstate).
        Call::GetState | Call::FreeState => Verdict::Legal(&[]),
        Call::SetState | Call::SerializeRoundTrip if state_live => Verdict::Legal(&[]),
        Call::SetState | Call::SerializeRoundTrip => Verdict::Unspecified("no FMU state to use (NULL)"),
        Call::DeserializeBytes(_) => Verdict::Unspecified("random bytes"),
        Call::DirectionalDerivative(u, k, seed) => {
            if phase == Instantiated {
                return Verdict::Forbidden("no fmi2GetDirectionalDerivative in instantiated");
            }
            let unknown = typed(d, u, Family::Real).is_some_and(|v| v.causality == Causality::Output);
            let known = typed(d, k, Family::Real).is_some_and(|v| v.causality == Causality::Input);
            match (unknown && known && seed.is_finite(), phase) {
                (true, InitializationMode) => Verdict::Legal(BUILD_FAILURES),
                (true, _) => Verdict::Legal(&[]),
                (false, _) => Verdict::Unspecified("unknown not an output, known not an input, or seed not finite"),
            }
        }
        Call::Terminate if phase == StepComplete => Verdict::Legal(&[]),
        Call::Terminate => Verdict::Forbidden("fmi2Terminate only in step complete"),
        Call::Reset | Call::DebugLogging(_) => Verdict::Legal(&[]),
    }
}

/// What `fmi2GetRealStatus(fmi2LastSuccessfulTime)` gives in state `m` (0 where it is refused).
fn observed_time(m: &Model) -> f64 {
    match m.phase {
        Phase::StepComplete | Phase::Terminated => m.time,
        _ => 0.0,
    }
}

/// The model after `call` returned fmi2OK.
fn advance(m: &Model, saved: &Option<Model>, call: &Call) -> Model {
    let mut next = *m;
    match *call {
        Call::SetupExperiment(start, stop) => {
            (next.start, next.stop, next.time) = (start, stop, start);
        }
        Call::EnterInitialization => next.phase = Phase::InitializationMode,
        Call::ExitInitialization => next.phase = Phase::StepComplete,
        Call::DoStep(t, h) => next.time = t + h,
        Call::StepAtCurrentTime(h) => next.time = observed_time(m) + h,
        Call::SetState => next = saved.expect("an accepted fmi2SetFMUstate had a state"),
        Call::Terminate => next.phase = Phase::Terminated,
        Call::Reset => next = Model::NEW,
        _ => {}
    }
    next
}

// ------------------------------------------------------------------ the FMU

type Log = Mutex<Vec<String>>;

/// The logger callback (non-variadic: see `tests/fmi2_abi.rs` for why this is sound on x86-64 and AArch64 Linux).
extern "C" fn record(
    env: *mut c_void,
    _name: *const c_char,
    _status: c_int,
    _category: *const c_char,
    _format: *const c_char,
    message: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap().push(unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned());
}

/// The instance's state, observed by calls that change nothing: `fmi2GetReal`
/// with no variables (refused only in instantiated), fmi2LastSuccessfulTime
/// (refused before step complete), `fmi2SetReal` with no variables (refused
/// only in terminated). Returns the time too, where it is defined.
fn observe(c: Fmi2Component, fmu: &str) -> (Phase, Option<f64>) {
    let get = unsafe { fmi2GetReal(c, null(), 0, null_mut()) };
    let mut t = f64::NAN;
    let status = unsafe { fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) };
    let set = unsafe { fmi2SetReal(c, null(), 0, null()) };
    let phase = match (get, status, set) {
        (Status::Error, Status::Error, Status::Ok) => Phase::Instantiated,
        (Status::Ok, Status::Error, Status::Ok) => Phase::InitializationMode,
        (Status::Ok, Status::Ok, Status::Ok) => Phase::StepComplete,
        (Status::Ok, Status::Ok, Status::Error) => Phase::Terminated,
        other => panic!("{fmu}: no FMI 2.0 Co-Simulation state answers {other:?}"),
    };
    (phase, (status == Status::Ok).then_some(t))
}

/// Runs `calls` on a fresh instance of every FMU.
fn run_all(calls: &[Call]) {
    for model in models::ALL {
        let statuses = run(model.description(), Schedules::AsStarted, calls);
        assert_eq!(statuses.len(), calls.len());
    }
}

/// Which schedules a fresh instance has before the calls.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Schedules {
    /// The start values (the controller FMU samples, the turbulence FMU draws samples).
    AsStarted,
    /// Every schedule the FMU can have: the digital controller (`controller_type` = 2)
    /// and measurement noise (`noise_std[1]` = 0.1), where the FMU has them.
    All,
}

/// Sets the parameters of `schedules` on a fresh instance.
fn configure(c: Fmi2Component, fmu: &Description, schedules: Schedules) {
    if schedules == Schedules::AsStarted {
        return;
    }
    if let Some(v) = fmu.variables.by_name("controller_type") {
        assert_eq!(unsafe { fmi2SetInteger(c, &v.value_reference, 1, &2) }, Status::Ok);
    }
    if let Some(v) = fmu.variables.by_name("noise_std[1]") {
        assert_eq!(unsafe { fmi2SetReal(c, &v.value_reference, 1, &0.1) }, Status::Ok);
    }
}

/// Runs `calls` on a fresh instance of `fmu` with `schedules`, checking each
/// answer against the model of the state table; returns the statuses.
fn run(fmu: &'static Description, schedules: Schedules, calls: &[Call]) -> Vec<Status> {
    let id = fmu.model_identifier();
    let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
    let logger: LoggerCallback = unsafe { std::mem::transmute(record as extern "C" fn(_, _, _, _, _, _)) };
    let callbacks = CallbackFunctions {
        logger: Some(logger),
        allocate_memory: Some(callbacks::allocate),
        free_memory: Some(callbacks::release),
        step_finished: None,
        component_environment: &*log as *const Log as *mut c_void,
    };
    let name = CString::new("fuzz").unwrap();
    let guid = CString::new(fmu.guid).unwrap();
    let c = unsafe { fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), &callbacks, 0, 1) };
    assert!(!c.is_null());
    configure(c, fmu, schedules);
    let mut model = Model::NEW;
    // The FMU state in `state` as the model knows it (None: `state` is NULL).
    let mut saved: Option<Model> = None;
    let mut state: Fmi2FmuState = null_mut();
    let mut statuses = Vec::new();
    // Whether the importer switched the log off (fmi2SetDebugLogging(false) silences even errors).
    let mut logging = true;
    for (n, call) in calls.iter().enumerate() {
        let verdict = judge(fmu, &model, !state.is_null(), call);
        if !logging {
            // The reason of a refusal is needed: switched on for this call only.
            assert_eq!(unsafe { fmi2SetDebugLogging(c, 1, 0, null()) }, Status::Ok);
        }
        log.lock().unwrap().clear();
        let status = unsafe {
            match call {
                Call::SetupExperiment(start, stop) => {
                    fmi2SetupExperiment(c, 0, 0.0, *start, stop.is_some() as i32, stop.unwrap_or(0.0))
                }
                Call::EnterInitialization => fmi2EnterInitializationMode(c),
                Call::ExitInitialization => fmi2ExitInitializationMode(c),
                Call::DoStep(t, h) => fmi2DoStep(c, *t, *h, 0),
                Call::StepAtCurrentTime(h) => {
                    let mut t = 0.0;
                    let s = fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t);
                    let legal = matches!(model.phase, Phase::StepComplete | Phase::Terminated);
                    assert_eq!(s == Status::Ok, legal, "{id}: fmi2GetRealStatus in {:?} returned {s:?}", model.phase);
                    log.lock().unwrap().clear();
                    fmi2DoStep(c, t, *h, 0)
                }
                Call::SetReal(r, v) => fmi2SetReal(c, r, 1, v),
                Call::SetInteger(r, v) => fmi2SetInteger(c, r, 1, v),
                Call::SetBoolean(r, v) => fmi2SetBoolean(c, r, 1, &(*v as i32)),
                Call::GetReal(r) => fmi2GetReal(c, r, 1, &mut 0.0),
                Call::GetInteger(r) => fmi2GetInteger(c, r, 1, &mut 0),
                Call::GetBoolean(r) => fmi2GetBoolean(c, r, 1, &mut 0),
                Call::GetState => fmi2GetFMUstate(c, &mut state),
                Call::SetState => fmi2SetFMUstate(c, state),
                Call::FreeState => fmi2FreeFMUstate(c, &mut state),
                Call::SerializeRoundTrip => {
                    let mut size = 0;
                    let s = fmi2SerializedFMUstateSize(c, state, &mut size);
                    if s == Status::Ok {
                        let mut blob = vec![0 as Fmi2Byte; size];
                        assert_eq!(fmi2SerializeFMUstate(c, state, blob.as_mut_ptr(), size), Status::Ok);
                        let status = fmi2DeSerializeFMUstate(c, blob.as_ptr(), size, &mut state);
                        assert_eq!(status, Status::Ok, "{id}: a blob this FMU wrote must read back");
                        status
                    } else {
                        s
                    }
                }
                Call::DeserializeBytes(bytes) => {
                    let status = fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), bytes.len(), &mut state);
                    assert_eq!(status, Status::Error, "random bytes must be refused");
                    status
                }
                Call::DirectionalDerivative(u, k, seed) => fmi2GetDirectionalDerivative(c, u, 1, k, 1, seed, &mut 0.0),
                Call::Terminate => fmi2Terminate(c),
                Call::Reset => fmi2Reset(c),
                Call::DebugLogging(on) => fmi2SetDebugLogging(c, *on as i32, 0, null()),
            }
        };
        let message = log.lock().unwrap().last().cloned().unwrap_or_default();
        if let (Call::DebugLogging(on), Status::Ok) = (call, status) {
            logging = *on;
        }
        if !logging {
            assert_eq!(unsafe { fmi2SetDebugLogging(c, 0, 0, null()) }, Status::Ok);
        }
        let what = format!("{id}, call {n} {call:?} in {model:?}");
        match &verdict {
            Verdict::Forbidden(why) => {
                assert_eq!(
                    status,
                    Status::Error,
                    "{what}: the state table forbids it ({why}), yet it returned {status:?}"
                )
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
            let next = advance(&model, &saved, call);
            match call {
                Call::GetState => saved = Some(model),
                Call::FreeState => saved = None,
                _ => {}
            }
            model = next;
        }
        assert_eq!(state.is_null(), saved.is_none(), "{what}: the FMU state slot");
        let (phase, time) = observe(c, id);
        assert_eq!(
            phase, model.phase,
            "{what} returned {status:?}: the instance is in another state than the table leads to"
        );
        if let Some(time) = time {
            assert_eq!(time.to_bits(), model.time.to_bits(), "{what}: time {time}, expected {}", model.time);
        }
        statuses.push(status);
    }
    unsafe {
        fmi2FreeFMUstate(c, &mut state);
        fmi2FreeInstance(c);
    }
    statuses
}

/// Sequences that get past initialization often, so stepping is fuzzed too.
fn sequence() -> impl Strategy<Value = Vec<Call>> {
    proptest::collection::vec(call(), 1..40).prop_map(|mut calls| {
        calls.insert(0, Call::EnterInitialization);
        calls.insert(1, Call::ExitInitialization);
        calls
    })
}

/// Start times from −DBL_MAX to DBL_MAX, the huge ones often.
fn start_time() -> impl Strategy<Value = f64> {
    prop_oneof![
        value(),
        Just(1e6),
        Just(6.9e10),
        Just(1e15),
        Just(1e17),
        Just(1e300),
        Just(f64::MAX),
        Just(-f64::MAX),
        Just(-1e300),
    ]
}

/// Two `fmi2SetupExperiment` calls with different start times (the second
/// counts), initialization, then random calls, which may set up again after
/// an `fmi2Reset`.
fn restarted_sequence() -> impl Strategy<Value = Vec<Call>> {
    (
        start_time(),
        start_time(),
        proptest::collection::vec(
            prop_oneof![4 => call(), 1 => start_time().prop_map(|t| Call::SetupExperiment(t, None))],
            1..25,
        ),
    )
        .prop_map(|(first, second, rest)| {
            let mut calls = vec![
                Call::SetupExperiment(first, None),
                Call::SetupExperiment(second, None),
                Call::EnterInitialization,
                Call::ExitInitialization,
            ];
            calls.extend(rest);
            calls
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn huge_and_changing_start_times_follow_the_state_table(calls in restarted_sequence()) {
        for model in models::ALL {
            for schedules in [Schedules::AsStarted, Schedules::All] {
                let statuses = run(model.description(), schedules, &calls);
                prop_assert_eq!(statuses.len(), calls.len());
            }
        }
    }

    #[test]
    fn random_call_sequences_follow_the_state_table(calls in sequence()) {
        run_all(&calls);
    }

    #[test]
    fn random_sequences_from_instantiated_follow_the_state_table(calls in proptest::collection::vec(call(), 1..40)) {
        run_all(&calls);
    }
}

/// The judge itself on hand-made cases, so that a model that forbade or
/// allowed everything would fail here.
#[test]
fn the_model_of_the_table_judges_known_calls() {
    let d = heli_fmu::description::helicopter();
    let vr = |name: &str| d.variables.by_name(name).unwrap().value_reference;
    let at = |phase| Model { phase, ..Model::NEW };
    use Phase::*;
    let forbidden = |m: &Model, c: &Call| matches!(judge(d, m, false, c), Verdict::Forbidden(_));
    let legal = |m: &Model, c: &Call| matches!(judge(d, m, false, c), Verdict::Legal(_));
    assert!(forbidden(&at(Instantiated), &Call::DoStep(0.0, 0.01)));
    assert!(legal(&at(StepComplete), &Call::DoStep(0.0, 0.01)));
    assert!(!legal(&at(StepComplete), &Call::DoStep(0.5, 0.01)), "not at the current time");
    assert!(forbidden(&at(StepComplete), &Call::SetReal(vr("Q[1]"), 1.0)), "a fixed parameter after initialization");
    assert!(legal(&at(InitializationMode), &Call::SetReal(vr("Q[1]"), 1.0)));
    assert!(forbidden(&at(Instantiated), &Call::SetReal(vr("delta_lat"), 1.0)), "a calculated output");
    // The state outputs' start values (initial = exact) are the initial states (issue 24).
    assert!(legal(&at(Instantiated), &Call::SetReal(vr("u"), 1.0)), "an exact output before initialization");
    assert!(legal(&at(InitializationMode), &Call::SetReal(vr("u"), 1.0)));
    assert!(forbidden(&at(StepComplete), &Call::SetReal(vr("u"), 1.0)), "a state after initialization");
    assert!(legal(&at(StepComplete), &Call::SetReal(vr("u_ref"), 1.0)));
    assert!(forbidden(&at(Terminated), &Call::SetReal(vr("u_ref"), 1.0)));
    assert!(forbidden(&at(Instantiated), &Call::GetReal(vr("u"))));
    assert!(legal(&at(Terminated), &Call::GetReal(vr("Q[1]"))));
    assert!(forbidden(&at(Terminated), &Call::Terminate));
    assert!(legal(&at(Terminated), &Call::Reset));
    assert_eq!(
        judge(d, &at(Instantiated), false, &Call::SetReal(vr("R[1]"), 0.0)),
        Verdict::Legal(CONSTRAINT_FAILURES)
    );
    let stopped = Model { phase: StepComplete, stop: Some(1.0), ..Model::NEW };
    assert!(!legal(&stopped, &Call::DoStep(0.0, 2.0)), "past stopTime");
}
