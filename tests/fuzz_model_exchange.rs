//! Random Model Exchange call sequences through the C ABI (issue 12), for the
//! FMUs that offer it, against a model of the FMI 2.0 Model Exchange state
//! table (section 3.2.3) and of the time and event rules of `sim::exchange`: the test
//! fails when the FMU answers fmi2OK to a call the table forbids, or fmi2Error
//! to a legal call with legal arguments, or when its time differs from the
//! model's (a refused call must change nothing). proptest shrinks any failure.

#[path = "common/callbacks.rs"]
mod callbacks;
use heli_fmu::description::{helicopter, plant, Description};
use heli_fmu::fmi2::exports::*;
use heli_fmu::model::layout::N_STATES;
use proptest::prelude::*;
use std::ffi::CString;
use std::ptr::{null, null_mut};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    Event,
    ContinuousTime,
    Terminated,
}
use Phase::*;

#[derive(Debug, Clone, Copy)]
enum TimeArg {
    /// This fraction of the way from the current time to the next event (or 1 s on).
    Toward(f64),
    /// Exactly the next event time.
    AtNextEvent,
    /// Clearly before the current interval (or the start time).
    Before,
    /// Two event periods past the next event (legal: an integrator overshooting).
    Far,
    /// Far past every event (legal; an event update then refuses so many overdue events).
    Huge,
    NonFinite(f64),
}

#[derive(Debug, Clone)]
enum StatesArg {
    Finite(Vec<f64>),
    NonFinite(usize, f64),
    Length(usize),
}

#[derive(Debug, Clone)]
enum Call {
    SetupExperiment(f64),
    EnterInitialization,
    ExitInitialization,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime(TimeArg),
    SetStates(StatesArg),
    GetDerivatives(usize),
    GetStates(usize),
    GetNominals(usize),
    GetEventIndicators(usize),
    SetInput(f64),
    /// A parameter set to a legal value that changes no event (`true`), or an illegal one.
    SetParameter(bool),
    GetTime,
    DirectionalDerivative,
    DoStep,
    Terminate,
    Reset,
    GetState,
    SetState,
    FreeState,
    SerializeRoundTrip,
}

/// One fuzzed configuration: the FMU, parameters set when instantiated, and the
/// period of its time events.
#[derive(Debug, Clone, Copy)]
struct Config {
    fmu: fn() -> &'static Description,
    name: &'static str,
    /// `(name, value)` of Real, Integer (enumeration) parameters.
    reals: &'static [(&'static str, f64)],
    integers: &'static [(&'static str, i32)],
    period: Option<f64>,
}

const NOISE: [(&str, f64); 3] = [("noise_std[1]", 0.1), ("noise_std[3]", 0.005), ("noise_std[9]", 0.1)];

const CONFIGS: [Config; 5] = [
    Config { fmu: helicopter, name: "continuous, no noise", reals: &[], integers: &[], period: None },
    Config { fmu: helicopter, name: "continuous, noise", reals: &NOISE, integers: &[], period: Some(0.01) },
    Config {
        fmu: helicopter,
        name: "digital 50 Hz, delay 1, noise",
        reals: &[("noise_std[1]", 0.1), ("sample_period", 0.02)],
        integers: &[("controller_type", 2), ("control_delay", 1), ("weights", 2)],
        period: Some(0.02),
    },
    Config {
        fmu: helicopter,
        name: "digital 100 Hz, delay 0",
        reals: &[],
        integers: &[("controller_type", 2), ("weights", 2)],
        period: Some(0.01),
    },
    Config { fmu: plant, name: "plant", reals: &[], integers: &[("flight_condition", 1)], period: None },
];

/// What the standard (and the time rules) say the instance is in.
#[derive(Debug, Clone, Copy)]
struct Model {
    phase: Phase,
    start: f64,
    time: f64,
    /// The event period of the parameters in force (a reset restores the defaults: no events).
    period: Option<f64>,
    /// Index of the last event handled (event `k` at `start + k·period`).
    handled: u64,
}

impl Model {
    fn new(config: &Config) -> Model {
        Model { phase: Instantiated, start: 0.0, time: 0.0, period: config.period, handled: 0 }
    }

    fn event_time(&self, k: u64) -> f64 {
        // The FMU's own formula (origin + k·period), so that equal instants are equal bits.
        self.start + k as f64 * self.period.unwrap_or(f64::INFINITY)
    }

    fn next_event(&self) -> f64 {
        match self.period {
            Some(_) => self.event_time(self.handled + 1),
            None => f64::INFINITY,
        }
    }

    fn interval_start(&self) -> f64 {
        match self.period {
            Some(_) => self.event_time(self.handled),
            None => self.start,
        }
    }

    fn tolerance(&self, t: f64) -> f64 {
        self.period.map_or(0.0, |p| 1e-6 * p) + 4.0 * f64::EPSILON * t.abs()
    }

    /// The time a `SetTime` argument stands for.
    fn time_of(&self, arg: TimeArg) -> f64 {
        let next = self.next_event();
        match arg {
            TimeArg::Toward(f) if next.is_finite() => self.time + f * (next - self.time),
            TimeArg::Toward(f) => self.time + f,
            TimeArg::AtNextEvent if next.is_finite() => next,
            TimeArg::AtNextEvent => self.time + 0.5,
            TimeArg::Before => self.interval_start() - self.period.unwrap_or(1.0) * 0.5,
            TimeArg::Far if next.is_finite() => next + 2.0 * self.period.unwrap_or(1.0),
            TimeArg::Far => self.time + 1e6,
            TimeArg::Huge => 1e300,
            TimeArg::NonFinite(v) => v,
        }
    }

    fn time_is_legal(&self, t: f64) -> bool {
        t.is_finite() && t >= self.interval_start() - self.tolerance(t)
    }

    /// How many events are due at the current time.
    fn due(&self) -> f64 {
        let next = self.next_event();
        let tolerance = self.tolerance(self.time);
        match self.period {
            Some(p) if next <= self.time + tolerance => ((self.time + tolerance - next) / p).floor() + 1.0,
            _ => 0.0,
        }
    }

    /// Whether an FMU state can be taken: within one period of the pending event.
    fn savable(&self) -> bool {
        self.period.is_none_or(|p| self.time < self.next_event() + p)
    }

    /// `fmi2NewDiscreteStates`: the events due at the current time.
    fn handle_events(&mut self) {
        if self.period.is_some() {
            while self.next_event() <= self.time + self.tolerance(self.time) {
                self.handled += 1;
            }
        }
    }
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![4 => -10.0..10.0f64, 1 => Just(f64::NAN), 1 => Just(f64::INFINITY), 1 => Just(f64::NEG_INFINITY)]
}

fn time_arg() -> impl Strategy<Value = TimeArg> {
    prop_oneof![
        6 => (0.0..0.95f64).prop_map(TimeArg::Toward),
        4 => Just(TimeArg::AtNextEvent),
        1 => Just(TimeArg::Before),
        1 => Just(TimeArg::Far),
        1 => Just(TimeArg::Huge),
        1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)].prop_map(TimeArg::NonFinite),
    ]
}

fn states_arg() -> impl Strategy<Value = StatesArg> {
    prop_oneof![
        6 => proptest::collection::vec(-1.0..1.0f64, N_STATES).prop_map(StatesArg::Finite),
        1 => (0..N_STATES, prop_oneof![Just(f64::NAN), Just(f64::INFINITY)]).prop_map(|(k, v)| StatesArg::NonFinite(k, v)),
        1 => prop_oneof![Just(0usize), Just(12), Just(14)].prop_map(StatesArg::Length),
    ]
}

fn count() -> impl Strategy<Value = usize> {
    prop_oneof![4 => Just(N_STATES), 1 => Just(0usize), 1 => Just(12), 1 => Just(14)]
}

fn call() -> impl Strategy<Value = Call> {
    prop_oneof![
        1 => prop_oneof![Just(0.0), Just(1.5), Just(f64::NAN)].prop_map(Call::SetupExperiment),
        1 => Just(Call::EnterInitialization),
        1 => Just(Call::ExitInitialization),
        3 => Just(Call::EnterEventMode),
        3 => Just(Call::NewDiscreteStates),
        3 => Just(Call::EnterContinuousTimeMode),
        1 => Just(Call::CompletedIntegratorStep),
        6 => time_arg().prop_map(Call::SetTime),
        4 => states_arg().prop_map(Call::SetStates),
        2 => count().prop_map(Call::GetDerivatives),
        1 => count().prop_map(Call::GetStates),
        1 => count().prop_map(Call::GetNominals),
        1 => prop_oneof![Just(0usize), Just(1)].prop_map(Call::GetEventIndicators),
        2 => value().prop_map(Call::SetInput),
        1 => any::<bool>().prop_map(Call::SetParameter),
        1 => Just(Call::GetTime),
        1 => Just(Call::DirectionalDerivative),
        1 => Just(Call::DoStep),
        1 => Just(Call::Terminate),
        1 => Just(Call::Reset),
        1 => Just(Call::GetState),
        1 => Just(Call::SetState),
        1 => Just(Call::FreeState),
        1 => Just(Call::SerializeRoundTrip),
    ]
}

fn event_info() -> EventInfo {
    EventInfo {
        new_discrete_states_needed: 0,
        terminate_simulation: 0,
        nominals_of_continuous_states_changed: 0,
        values_of_continuous_states_changed: 0,
        next_event_time_defined: 0,
        next_event_time: 0.0,
    }
}

/// Runs `calls` on a fresh Model Exchange instance of `config`, checking each
/// status against the model.
fn run(config: &Config, calls: &[Call]) {
    let fmu = (config.fmu)();
    let vr = |name: &str| fmu.variables.by_name(name).unwrap_or_else(|| panic!("no {name}")).value_reference;
    let name = CString::new("fuzz-me").unwrap();
    let guid = CString::new(fmu.guid).unwrap();
    let c =
        unsafe { fmi2Instantiate(name.as_ptr(), FMI2_MODEL_EXCHANGE, guid.as_ptr(), null(), callbacks::quiet(), 0, 1) };
    assert!(!c.is_null());
    for &(n, v) in config.reals {
        assert_eq!(unsafe { fmi2SetReal(c, &vr(n), 1, &v) }, Status::Ok, "{n}");
    }
    for &(n, v) in config.integers {
        assert_eq!(unsafe { fmi2SetInteger(c, &vr(n), 1, &v) }, Status::Ok, "{n}");
    }
    let (time_vr, input_vr) = (vr("time"), vr("u_gust"));
    let (q, der_q) = (vr("q"), vr("der(q)"));
    // Helicopter: Q[1] (any value > 0 keeps the events); plant: model_variant.
    let real_parameter = fmu.variables.by_name("Q[1]").map(|v| v.value_reference);
    let integer_parameter = vr("model_variant");
    let mut model = Model::new(config);
    let mut saved: Option<Model> = None;
    let mut state: Fmi2FmuState = null_mut();
    let mut buffer = [0.0; N_STATES + 1];
    for (step, call) in calls.iter().enumerate() {
        let p = model.phase;
        let in_any = |phases: &[Phase]| phases.contains(&p);
        let (status, legal) = unsafe {
            match call {
                Call::SetupExperiment(start) => {
                    let legal = p == Instantiated && start.is_finite();
                    let s = fmi2SetupExperiment(c, 0, 0.0, *start, 0, 0.0);
                    if s == Status::Ok {
                        (model.start, model.time) = (*start, *start);
                    }
                    (s, legal)
                }
                Call::EnterInitialization => {
                    let s = fmi2EnterInitializationMode(c);
                    if s == Status::Ok {
                        model.phase = Initialization;
                    }
                    (s, p == Instantiated)
                }
                Call::ExitInitialization => {
                    let s = fmi2ExitInitializationMode(c);
                    if s == Status::Ok {
                        (model.phase, model.time, model.handled) = (Event, model.start, 0);
                    }
                    (s, p == Initialization)
                }
                Call::EnterEventMode => {
                    let s = fmi2EnterEventMode(c);
                    if s == Status::Ok {
                        model.phase = Event;
                    }
                    (s, in_any(&[Event, ContinuousTime]))
                }
                Call::NewDiscreteStates => {
                    let mut info = event_info();
                    // At most 2.5·10⁵ events at once (docs/IMPORTERS.md).
                    let legal = p == Event && model.due() <= 2.5e5;
                    let s = fmi2NewDiscreteStates(c, &mut info);
                    if s == Status::Ok {
                        model.handle_events();
                        let next = model.next_event();
                        assert_eq!(info.new_discrete_states_needed, FMI2_FALSE);
                        assert_eq!(
                            info.next_event_time_defined == FMI2_TRUE,
                            next.is_finite(),
                            "{}: event time",
                            config.name
                        );
                        if next.is_finite() {
                            assert_eq!(info.next_event_time.to_bits(), next.to_bits(), "{}: next event", config.name);
                        }
                    }
                    (s, legal)
                }
                Call::EnterContinuousTimeMode => {
                    let s = fmi2EnterContinuousTimeMode(c);
                    if s == Status::Ok {
                        model.phase = ContinuousTime;
                    }
                    (s, p == Event)
                }
                Call::CompletedIntegratorStep => {
                    let (mut a, mut b) = (0, 0);
                    (fmi2CompletedIntegratorStep(c, 0, &mut a, &mut b), p == ContinuousTime)
                }
                Call::SetTime(arg) => {
                    let t = model.time_of(*arg);
                    // FMI 2.0.5 §3.2.3: Event Mode only for a pure discrete-time
                    // FMU (condition 8); these have continuous states.
                    let legal = p == ContinuousTime && model.time_is_legal(t);
                    let s = fmi2SetTime(c, t);
                    if s == Status::Ok {
                        model.time = t;
                    }
                    (s, legal)
                }
                Call::SetStates(arg) => {
                    let (x, legal) = match arg {
                        StatesArg::Finite(x) => (x.clone(), true),
                        StatesArg::NonFinite(k, v) => {
                            let mut x = vec![0.0; N_STATES];
                            x[*k] = *v;
                            (x, false)
                        }
                        StatesArg::Length(n) => (vec![0.0; *n], false),
                    };
                    (fmi2SetContinuousStates(c, x.as_ptr(), x.len()), legal && p == ContinuousTime)
                }
                Call::GetDerivatives(n) => {
                    // FMI 2.0.5 §3.2.3: Initialization Mode too.
                    (
                        fmi2GetDerivatives(c, buffer.as_mut_ptr(), *n),
                        *n == N_STATES && in_any(&[Initialization, Event, ContinuousTime, Terminated]),
                    )
                }
                Call::GetStates(n) => (
                    fmi2GetContinuousStates(c, buffer.as_mut_ptr(), *n),
                    *n == N_STATES && in_any(&[Initialization, Event, ContinuousTime, Terminated]),
                ),
                Call::GetNominals(n) => (
                    fmi2GetNominalsOfContinuousStates(c, buffer.as_mut_ptr(), *n),
                    *n == N_STATES && in_any(&[Instantiated, Initialization, Event, ContinuousTime, Terminated]),
                ),
                Call::GetEventIndicators(n) => (
                    fmi2GetEventIndicators(c, buffer.as_mut_ptr(), *n),
                    *n == 0 && in_any(&[Initialization, Event, ContinuousTime, Terminated]),
                ),
                Call::SetInput(v) => (
                    fmi2SetReal(c, &input_vr, 1, v),
                    v.is_finite() && in_any(&[Instantiated, Initialization, Event, ContinuousTime]),
                ),
                Call::SetParameter(legal_value) => {
                    let before = in_any(&[Instantiated, Initialization]);
                    match (real_parameter, legal_value) {
                        (Some(vr), true) => (fmi2SetReal(c, &vr, 1, &9e8), before),
                        (Some(vr), false) => (fmi2SetReal(c, &vr, 1, &-1.0), false),
                        (None, true) => (fmi2SetInteger(c, &integer_parameter, 1, &2), before),
                        (None, false) => (fmi2SetInteger(c, &integer_parameter, 1, &9), false),
                    }
                }
                Call::GetTime => {
                    let mut t = f64::NAN;
                    let s = fmi2GetReal(c, &time_vr, 1, &mut t);
                    if s == Status::Ok {
                        assert_eq!(
                            t.to_bits(),
                            model.time.to_bits(),
                            "{}: time after {:?}",
                            config.name,
                            &calls[..step]
                        );
                    }
                    (s, in_any(&[Initialization, Event, ContinuousTime, Terminated]))
                }
                Call::DirectionalDerivative => (
                    fmi2GetDirectionalDerivative(c, &der_q, 1, &q, 1, &1.0, buffer.as_mut_ptr()),
                    in_any(&[Initialization, Event, ContinuousTime, Terminated]),
                ),
                Call::DoStep => (fmi2DoStep(c, model.time, 0.01, 1), false),
                Call::Terminate => {
                    let s = fmi2Terminate(c);
                    if s == Status::Ok {
                        model.phase = Terminated;
                    }
                    (s, in_any(&[Event, ContinuousTime]))
                }
                Call::Reset => {
                    let s = fmi2Reset(c);
                    if s == Status::Ok {
                        // Every parameter back at its start value: no events.
                        model = Model { phase: Instantiated, start: 0.0, time: 0.0, period: None, handled: 0 };
                    }
                    (s, true)
                }
                Call::GetState => {
                    let legal = model.savable();
                    let s = fmi2GetFMUstate(c, &mut state);
                    if s == Status::Ok {
                        saved = Some(model);
                    }
                    (s, legal)
                }
                Call::SetState => {
                    let s = fmi2SetFMUstate(c, state);
                    if s == Status::Ok {
                        model = saved.expect("a saved state");
                    }
                    (s, saved.is_some())
                }
                Call::FreeState => {
                    let s = fmi2FreeFMUstate(c, &mut state);
                    saved = None;
                    (s, true)
                }
                Call::SerializeRoundTrip => {
                    let mut size = 0;
                    let s = fmi2SerializedFMUstateSize(c, state, &mut size);
                    let s = if s == Status::Ok {
                        let mut blob = vec![0 as Fmi2Byte; size];
                        assert_eq!(fmi2SerializeFMUstate(c, state, blob.as_mut_ptr(), size), Status::Ok);
                        fmi2DeSerializeFMUstate(c, blob.as_ptr(), size, &mut state)
                    } else {
                        s
                    };
                    (s, saved.is_some())
                }
            }
        };
        let expected = if legal { Status::Ok } else { Status::Error };
        assert_eq!(
            status,
            expected,
            "{}: call {step} {call:?} in {p:?} (model {model:?}) after {:?}",
            config.name,
            &calls[..step]
        );
        // The time never moves but by a successful fmi2SetTime (or a restore).
        if matches!(model.phase, Initialization | Event | ContinuousTime | Terminated) {
            let mut t = f64::NAN;
            assert_eq!(unsafe { fmi2GetReal(c, &time_vr, 1, &mut t) }, Status::Ok);
            assert_eq!(t.to_bits(), model.time.to_bits(), "{}: time after {call:?}", config.name);
        }
    }
    unsafe {
        fmi2FreeFMUstate(c, &mut state);
        fmi2FreeInstance(c);
    }
}

/// Sequences that usually reach continuous-time mode first.
fn sequence() -> impl Strategy<Value = Vec<Call>> {
    proptest::collection::vec(call(), 1..50).prop_map(|mut calls| {
        let prefix = [
            Call::EnterInitialization,
            Call::ExitInitialization,
            Call::NewDiscreteStates,
            Call::EnterContinuousTimeMode,
        ];
        calls.splice(0..0, prefix);
        calls
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn model_exchange_sequences_follow_the_state_table(calls in sequence(), which in 0..CONFIGS.len()) {
        run(&CONFIGS[which], &calls);
    }

    #[test]
    fn sequences_from_instantiated_follow_the_state_table(
        calls in proptest::collection::vec(call(), 1..50),
        which in 0..CONFIGS.len(),
    ) {
        run(&CONFIGS[which], &calls);
    }
}

/// An integration-like sequence for every configuration: no legal call refused.
#[test]
fn an_integrator_run_is_accepted_in_every_configuration() {
    let mut calls = vec![Call::EnterInitialization, Call::ExitInitialization, Call::NewDiscreteStates];
    for k in 0..30 {
        calls.push(Call::EnterContinuousTimeMode);
        for f in [0.3, 0.7, 0.2] {
            calls.push(Call::SetTime(TimeArg::Toward(f)));
            calls.push(Call::SetStates(StatesArg::Finite(vec![0.01 * k as f64; N_STATES])));
            calls.push(Call::GetDerivatives(N_STATES));
        }
        calls.push(Call::SetTime(TimeArg::AtNextEvent));
        calls.push(Call::CompletedIntegratorStep);
        calls.push(Call::EnterEventMode);
        calls.push(Call::SetInput(0.5));
        calls.push(Call::NewDiscreteStates);
        if k == 10 {
            calls.extend([Call::GetState, Call::SerializeRoundTrip, Call::SetState]);
        }
    }
    calls.push(Call::Terminate);
    calls.push(Call::GetDerivatives(N_STATES));
    for config in &CONFIGS {
        run(config, &calls);
    }
}
