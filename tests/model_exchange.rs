//! Model Exchange through the exported C ABI (issue 12), for the two FMUs that
//! offer it (`Helicopter.fmu`, `HelicopterPlant.fmu`): every ME call in every
//! state against the standard's table (written out here, not imported), bad
//! arguments (NULL, nx ≠ 13, non-finite values) refused with a message and no
//! change, interface mix-ups, FMU states in event and continuous-time mode,
//! the derivatives and the exact Jacobian against the plant matrices, the
//! `ModelStructure` against that Jacobian, and the events against Co-Simulation.
// Matrix entries are compared by row and column index.
#![allow(clippy::needless_range_loop)]

mod common;

use common::Logger;
use heli_fmu::description::{helicopter, plant, Binding, Causality, Dependencies, Description, ValueType, Variable};
use heli_fmu::fmi2::exports::*;
use heli_fmu::model::layout::{GUST_STATE, N_STATES};
use heli_fmu::model::{FlightCondition, Plant, Variant};
use heli_fmu::sim::noise::TYPICAL_SENSOR_NOISE;
use std::collections::BTreeSet;
use std::ffi::{c_int, CString};
use std::ptr::{null, null_mut};
/// The FMUs with Model Exchange.
fn me_fmus() -> [&'static Description; 2] {
    [helicopter(), plant()]
}

/// One instance, of either interface.
struct Fmu {
    d: &'static Description,
    c: Fmi2Component,
    logger: Logger,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

impl Fmu {
    fn new(d: &'static Description, fmu_type: c_int) -> Fmu {
        let logger = Logger::new();
        let c = logger.instantiate("me", fmu_type, d.guid, false);
        assert!(!c.is_null(), "{}: instantiate", d.model_identifier());
        Fmu { d, c, logger }
    }

    fn me(d: &'static Description) -> Fmu {
        Fmu::new(d, FMI2_MODEL_EXCHANGE)
    }

    fn vr(&self, name: &str) -> u32 {
        self.d.variables.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
    }

    fn has(&self, name: &str) -> bool {
        self.d.variables.by_name(name).is_some()
    }

    fn set(&self, name: &str, value: f64) -> Status {
        unsafe { fmi2SetReal(self.c, &self.vr(name), 1, &value) }
    }

    fn set_int(&self, name: &str, value: i32) -> Status {
        unsafe { fmi2SetInteger(self.c, &self.vr(name), 1, &value) }
    }

    fn get(&self, name: &str) -> f64 {
        let mut value = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &self.vr(name), 1, &mut value) }, Status::Ok, "get {name}");
        value
    }

    fn states(&self) -> [f64; N_STATES] {
        let mut x = [f64::NAN; N_STATES];
        assert_eq!(unsafe { fmi2GetContinuousStates(self.c, x.as_mut_ptr(), N_STATES) }, Status::Ok);
        x
    }

    fn derivatives(&self) -> [f64; N_STATES] {
        let mut dx = [f64::NAN; N_STATES];
        assert_eq!(unsafe { fmi2GetDerivatives(self.c, dx.as_mut_ptr(), N_STATES) }, Status::Ok);
        dx
    }

    fn set_states(&self, x: &[f64]) -> Status {
        unsafe { fmi2SetContinuousStates(self.c, x.as_ptr(), x.len()) }
    }

    fn set_time(&self, t: f64) -> Status {
        unsafe { fmi2SetTime(self.c, t) }
    }

    fn time(&self) -> f64 {
        self.get("time")
    }

    /// `fmi2NewDiscreteStates`; the next event time.
    fn event(&self) -> Option<f64> {
        let mut info = EventInfo {
            new_discrete_states_needed: 7,
            terminate_simulation: 7,
            nominals_of_continuous_states_changed: 7,
            values_of_continuous_states_changed: 7,
            next_event_time_defined: 7,
            next_event_time: f64::NAN,
        };
        assert_eq!(unsafe { fmi2NewDiscreteStates(self.c, &mut info) }, Status::Ok);
        assert_eq!(info.new_discrete_states_needed, FMI2_FALSE, "one call settles an event");
        assert_eq!(info.terminate_simulation, FMI2_FALSE);
        assert_eq!(info.nominals_of_continuous_states_changed, FMI2_FALSE);
        assert_eq!(info.values_of_continuous_states_changed, FMI2_FALSE, "the states never jump");
        (info.next_event_time_defined == FMI2_TRUE).then_some(info.next_event_time)
    }

    fn continuous_time(&self) {
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(self.c) }, Status::Ok);
    }

    fn event_mode(&self) {
        assert_eq!(unsafe { fmi2EnterEventMode(self.c) }, Status::Ok);
    }

    /// Asserts fmi2Error with a logged error message containing `needle`.
    fn refused(&self, status: Status, needle: &str) {
        assert_eq!(status, Status::Error, "{}: expected a refusal mentioning {needle:?}", self.d.model_identifier());
        let (level, _, message) = self.logger.last().expect("a message was logged");
        assert_eq!(level, Status::Error as c_int);
        assert!(message.contains(needle), "message {message:?} does not mention {needle:?}");
    }

    /// Every Real output, as bits.
    fn output_bits(&self) -> Vec<u64> {
        let vrs = reals(self.d, Causality::Output);
        let mut values = vec![f64::NAN; vrs.len()];
        assert_eq!(unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) }, Status::Ok);
        values.iter().map(|v| v.to_bits()).collect()
    }

    /// Time, states, derivatives and outputs, as bits: what must not change.
    fn snapshot(&self) -> Vec<u64> {
        let mut all = vec![self.time().to_bits()];
        all.extend(self.states().iter().map(|v| v.to_bits()));
        all.extend(self.derivatives().iter().map(|v| v.to_bits()));
        all.extend(self.output_bits());
        all
    }

    /// `dvUnknown` of `fmi2GetDirectionalDerivative` for one known with seed 1.
    fn column(&self, unknowns: &[u32], known: u32) -> Vec<f64> {
        let mut out = vec![f64::NAN; unknowns.len()];
        let status = unsafe {
            fmi2GetDirectionalDerivative(self.c, unknowns.as_ptr(), unknowns.len(), &known, 1, &1.0, out.as_mut_ptr())
        };
        assert_eq!(status, Status::Ok, "directional derivative by {}", self.d.variables.all()[known as usize].name);
        out
    }
}

fn reals(d: &Description, causality: Causality) -> Vec<u32> {
    let all = d.variables.all().iter();
    all.filter(|v| v.causality == causality && v.value_type == ValueType::Real).map(|v| v.value_reference).collect()
}

fn derivative_vrs(d: &Description) -> Vec<u32> {
    d.variables.all().iter().filter(|v| v.derivative_of.is_some()).map(|v| v.value_reference).collect()
}

fn state_vrs(d: &Description) -> Vec<u32> {
    d.variables.all().iter().filter_map(|v| v.derivative_of).collect()
}

// ------------------------------------------------------------------ the state table

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    Instantiated,
    Initialization,
    Event,
    ContinuousTime,
    Terminated,
}
use State::*;

const ALL_STATES: [State; 5] = [Instantiated, Initialization, Event, ContinuousTime, Terminated];

/// A fresh Model Exchange instance driven into `state`.
fn instance_in(d: &'static Description, state: State) -> Fmu {
    let fmu = Fmu::me(d);
    unsafe {
        if state == Instantiated {
            return fmu;
        }
        assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), Status::Ok);
        if state == Initialization {
            return fmu;
        }
        assert_eq!(fmi2ExitInitializationMode(fmu.c), Status::Ok);
        match state {
            ContinuousTime => fmu.continuous_time(),
            Terminated => assert_eq!(fmi2Terminate(fmu.c), Status::Ok),
            _ => {}
        }
    }
    fmu
}

/// A call with legal arguments, and the states in which FMI 2.0 (section 3.2.3,
/// the table of the Model Exchange calling sequence) allows it.
struct Row {
    name: &'static str,
    legal_in: &'static [State],
    call: fn(&Fmu) -> Status,
    /// Whether the FMU has what the call needs (default: every FMU).
    applies: fn(&Description) -> bool,
}

fn any(_: &Description) -> bool {
    true
}

fn table() -> Vec<Row> {
    const GET: &[State] = &[Initialization, Event, ContinuousTime, Terminated];
    vec![
        Row {
            name: "fmi2EnterEventMode",
            legal_in: &[Event, ContinuousTime],
            call: |f| unsafe { fmi2EnterEventMode(f.c) },
            applies: any,
        },
        Row {
            name: "fmi2NewDiscreteStates",
            legal_in: &[Event],
            call: |f| {
                let mut info = EventInfo {
                    new_discrete_states_needed: 0,
                    terminate_simulation: 0,
                    nominals_of_continuous_states_changed: 0,
                    values_of_continuous_states_changed: 0,
                    next_event_time_defined: 0,
                    next_event_time: 0.0,
                };
                unsafe { fmi2NewDiscreteStates(f.c, &mut info) }
            },
            applies: any,
        },
        Row {
            name: "fmi2EnterContinuousTimeMode",
            legal_in: &[Event],
            call: |f| unsafe { fmi2EnterContinuousTimeMode(f.c) },
            applies: any,
        },
        Row {
            name: "fmi2CompletedIntegratorStep",
            legal_in: &[ContinuousTime],
            call: |f| {
                let (mut enter, mut stop) = (7, 7);
                let status = unsafe { fmi2CompletedIntegratorStep(f.c, 1, &mut enter, &mut stop) };
                if status == Status::Ok {
                    assert_eq!((enter, stop), (FMI2_FALSE, FMI2_FALSE), "no step events, no termination");
                }
                status
            },
            applies: any,
        },
        // FMI 2.0.5 §3.2.3: in Event Mode only for a pure discrete-time FMU
        // (condition 8); these FMUs have continuous states.
        Row { name: "fmi2SetTime", legal_in: &[ContinuousTime], call: |f| f.set_time(0.0), applies: any },
        Row {
            name: "fmi2SetContinuousStates",
            legal_in: &[ContinuousTime],
            call: |f| f.set_states(&[0.0; N_STATES]),
            applies: any,
        },
        Row {
            name: "fmi2GetDerivatives",
            // FMI 2.0.5 §3.2.3: Initialization Mode too.
            legal_in: &[Initialization, Event, ContinuousTime, Terminated],
            call: |f| unsafe { fmi2GetDerivatives(f.c, [0.0; N_STATES].as_mut_ptr(), N_STATES) },
            applies: any,
        },
        Row {
            name: "fmi2GetEventIndicators",
            legal_in: GET,
            call: |f| unsafe { fmi2GetEventIndicators(f.c, null_mut(), 0) },
            applies: any,
        },
        Row {
            name: "fmi2GetContinuousStates",
            legal_in: GET,
            call: |f| unsafe { fmi2GetContinuousStates(f.c, [0.0; N_STATES].as_mut_ptr(), N_STATES) },
            applies: any,
        },
        Row {
            name: "fmi2GetNominalsOfContinuousStates",
            // FMI 2.0.5 §3.2.3: every state after instantiation.
            legal_in: &[Instantiated, Initialization, Event, ContinuousTime, Terminated],
            call: |f| unsafe { fmi2GetNominalsOfContinuousStates(f.c, [0.0; N_STATES].as_mut_ptr(), N_STATES) },
            applies: any,
        },
        Row {
            name: "fmi2GetReal(u)",
            legal_in: GET,
            call: |f| unsafe { fmi2GetReal(f.c, &f.vr("u"), 1, &mut 0.0) },
            applies: any,
        },
        Row {
            name: "fmi2GetReal(der(u))",
            legal_in: GET,
            call: |f| unsafe { fmi2GetReal(f.c, &f.vr("der(u)"), 1, &mut 0.0) },
            applies: any,
        },
        Row {
            name: "fmi2SetReal(continuous input)",
            legal_in: &[Instantiated, Initialization, Event, ContinuousTime],
            call: |f| f.set("u_gust", 0.5),
            applies: any,
        },
        // Parameters (all fixed): only before fmi2ExitInitializationMode.
        Row {
            name: "fmi2SetReal(parameter)",
            legal_in: &[Instantiated, Initialization],
            call: |f| f.set("Q[1]", 1e9),
            applies: |d| d.variables.by_name("Q[1]").is_some(),
        },
        Row {
            name: "fmi2SetInteger(parameter)",
            legal_in: &[Instantiated, Initialization],
            call: |f| f.set_int("flight_condition", 2),
            applies: any,
        },
        Row {
            name: "fmi2GetDirectionalDerivative",
            legal_in: GET,
            call: |f| unsafe { fmi2GetDirectionalDerivative(f.c, &f.vr("der(q)"), 1, &f.vr("q"), 1, &1.0, &mut 0.0) },
            applies: any,
        },
        Row { name: "fmi2DoStep", legal_in: &[], call: |f| unsafe { fmi2DoStep(f.c, 0.0, 0.01, 1) }, applies: any },
        Row {
            name: "fmi2Terminate",
            legal_in: &[Event, ContinuousTime],
            call: |f| unsafe { fmi2Terminate(f.c) },
            applies: any,
        },
        Row {
            name: "fmi2SetupExperiment",
            legal_in: &[Instantiated],
            call: |f| unsafe { fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0) },
            applies: any,
        },
        Row {
            name: "fmi2EnterInitializationMode",
            legal_in: &[Instantiated],
            call: |f| unsafe { fmi2EnterInitializationMode(f.c) },
            applies: any,
        },
        Row {
            name: "fmi2ExitInitializationMode",
            legal_in: &[Initialization],
            call: |f| unsafe { fmi2ExitInitializationMode(f.c) },
            applies: any,
        },
        Row { name: "fmi2Reset", legal_in: &ALL_STATES, call: |f| unsafe { fmi2Reset(f.c) }, applies: any },
        Row {
            name: "fmi2GetFMUstate",
            legal_in: &ALL_STATES,
            call: |f| {
                let mut s: Fmi2FmuState = null_mut();
                let status = unsafe { fmi2GetFMUstate(f.c, &mut s) };
                unsafe { fmi2FreeFMUstate(f.c, &mut s) };
                status
            },
            applies: any,
        },
    ]
}

#[test]
fn every_call_in_every_state_follows_the_standard_table() {
    for d in me_fmus() {
        for row in table().into_iter().filter(|row| (row.applies)(d)) {
            for state in ALL_STATES {
                let fmu = instance_in(d, state);
                let before = fmu.logger.len();
                let status = (row.call)(&fmu);
                let legal = row.legal_in.contains(&state);
                let id = d.model_identifier();
                if legal {
                    assert_eq!(status, Status::Ok, "{id}: {} in {state:?} must be allowed", row.name);
                } else {
                    assert_eq!(status, Status::Error, "{id}: {} in {state:?} must be refused", row.name);
                    assert!(fmu.logger.len() > before, "{id}: {} in {state:?} refused without a message", row.name);
                }
            }
        }
    }
}

/// A refused call changes nothing: the instance stays in its state (the
/// calls legal there still work, with the same results).
#[test]
fn a_refused_call_changes_nothing() {
    for d in me_fmus() {
        let fmu = instance_in(d, ContinuousTime);
        fmu.set("u_gust", 1.0);
        assert_eq!(fmu.set_time(0.25), Status::Ok);
        let x: Vec<f64> = (0..N_STATES).map(|k| 0.01 * (k as f64 + 1.0)).collect();
        assert_eq!(fmu.set_states(&x), Status::Ok);
        let before = fmu.snapshot();
        for row in table().into_iter().filter(|row| (row.applies)(d)) {
            if row.legal_in.contains(&ContinuousTime) {
                continue;
            }
            assert_eq!((row.call)(&fmu), Status::Error, "{}", row.name);
            assert_eq!(fmu.snapshot(), before, "{}: {} changed something", d.model_identifier(), row.name);
        }
        // Still in continuous-time mode.
        assert_eq!(fmu.set_states(&x), Status::Ok);
        assert_eq!(unsafe { fmi2EnterEventMode(fmu.c) }, Status::Ok);
    }
}

#[test]
fn bad_arguments_are_refused_with_a_message_and_change_nothing() {
    for d in me_fmus() {
        let fmu = instance_in(d, ContinuousTime);
        assert_eq!(fmu.set_time(0.5), Status::Ok);
        let x: Vec<f64> = (0..N_STATES).map(|k| 0.1 - 0.01 * k as f64).collect();
        assert_eq!(fmu.set_states(&x), Status::Ok);
        let before = fmu.snapshot();
        let mut out = [0.0; N_STATES + 1];
        unsafe {
            fmu.refused(fmi2SetContinuousStates(fmu.c, null(), N_STATES), "x is NULL");
            fmu.refused(fmi2SetContinuousStates(fmu.c, x.as_ptr(), 12), "nx = 12");
            fmu.refused(fmi2SetContinuousStates(fmu.c, out.as_ptr(), 14), "nx = 14");
            fmu.refused(fmi2SetContinuousStates(fmu.c, x.as_ptr(), 0), "nx = 0");
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut y = x.clone();
                y[7] = bad;
                fmu.refused(fmu.set_states(&y), "x[7]");
                fmu.refused(fmu.set_time(bad), "not finite");
            }
            fmu.refused(fmi2GetDerivatives(fmu.c, null_mut(), N_STATES), "derivatives is NULL");
            fmu.refused(fmi2GetDerivatives(fmu.c, out.as_mut_ptr(), 12), "nx = 12");
            fmu.refused(fmi2GetDerivatives(fmu.c, out.as_mut_ptr(), 14), "nx = 14");
            fmu.refused(fmi2GetContinuousStates(fmu.c, null_mut(), N_STATES), "x is NULL");
            fmu.refused(fmi2GetContinuousStates(fmu.c, out.as_mut_ptr(), 1), "nx = 1");
            fmu.refused(fmi2GetNominalsOfContinuousStates(fmu.c, null_mut(), N_STATES), "x_nominal is NULL");
            fmu.refused(fmi2GetNominalsOfContinuousStates(fmu.c, out.as_mut_ptr(), 14), "nx = 14");
            fmu.refused(fmi2GetEventIndicators(fmu.c, out.as_mut_ptr(), 1), "no event indicators");
            fmu.refused(fmi2GetEventIndicators(fmu.c, null_mut(), 2), "NULL");
            let (mut a, mut b) = (0, 0);
            fmu.refused(fmi2CompletedIntegratorStep(fmu.c, 1, null_mut(), &mut b), "enterEventMode");
            fmu.refused(fmi2CompletedIntegratorStep(fmu.c, 1, &mut a, null_mut()), "terminateSimulation");
            // Before the start time.
            fmu.refused(fmu.set_time(-1.0), "precedes");
        }
        assert_eq!(fmu.snapshot(), before, "{}: a refused call changed something", d.model_identifier());
        // Event mode: a NULL event info.
        fmu.event_mode();
        fmu.refused(unsafe { fmi2NewDiscreteStates(fmu.c, null_mut()) }, "fmi2EventInfo");
        assert_eq!(fmu.snapshot(), before);
    }
}

#[test]
fn interfaces_do_not_mix() {
    for d in me_fmus() {
        // Co-Simulation calls on a Model Exchange instance.
        let me = instance_in(d, ContinuousTime);
        let before = me.snapshot();
        let mut value = 0.0;
        let mut status = Status::Ok;
        let mut flag = 0;
        unsafe {
            me.refused(fmi2DoStep(me.c, 0.0, 0.01, 1), "is a Co-Simulation function");
            me.refused(fmi2CancelStep(me.c), "is a Co-Simulation function");
            me.refused(fmi2GetStatus(me.c, 0, &mut status), "is a Co-Simulation function");
            me.refused(fmi2GetRealStatus(me.c, FMI2_LAST_SUCCESSFUL_TIME, &mut value), "is a Co-Simulation function");
            me.refused(fmi2GetBooleanStatus(me.c, FMI2_TERMINATED, &mut flag), "is a Co-Simulation function");
            me.refused(fmi2SetRealInputDerivatives(me.c, null(), 0, null(), null()), "is a Co-Simulation function");
            me.refused(
                fmi2GetRealOutputDerivatives(me.c, null(), 0, null(), null_mut()),
                "is a Co-Simulation function",
            );
        }
        assert_eq!(me.snapshot(), before);
        // Model Exchange calls on a Co-Simulation instance, in every state it can be in.
        for stage in 0..3 {
            let cs = Fmu::new(d, FMI2_CO_SIMULATION);
            if stage >= 1 {
                assert_eq!(unsafe { fmi2EnterInitializationMode(cs.c) }, Status::Ok);
            }
            if stage >= 2 {
                assert_eq!(unsafe { fmi2ExitInitializationMode(cs.c) }, Status::Ok);
            }
            let mut out = [0.0; N_STATES];
            let mut info = EventInfo {
                new_discrete_states_needed: 0,
                terminate_simulation: 0,
                nominals_of_continuous_states_changed: 0,
                values_of_continuous_states_changed: 0,
                next_event_time_defined: 0,
                next_event_time: 0.0,
            };
            let (mut a, mut b) = (0, 0);
            let needle = "is a Model Exchange function";
            unsafe {
                cs.refused(fmi2EnterEventMode(cs.c), needle);
                cs.refused(fmi2NewDiscreteStates(cs.c, &mut info), needle);
                cs.refused(fmi2EnterContinuousTimeMode(cs.c), needle);
                cs.refused(fmi2CompletedIntegratorStep(cs.c, 1, &mut a, &mut b), needle);
                cs.refused(fmi2SetTime(cs.c, 0.0), needle);
                cs.refused(fmi2SetContinuousStates(cs.c, out.as_ptr(), N_STATES), needle);
                cs.refused(fmi2GetDerivatives(cs.c, out.as_mut_ptr(), N_STATES), needle);
                cs.refused(fmi2GetEventIndicators(cs.c, null_mut(), 0), needle);
                cs.refused(fmi2GetContinuousStates(cs.c, out.as_mut_ptr(), N_STATES), needle);
                cs.refused(fmi2GetNominalsOfContinuousStates(cs.c, out.as_mut_ptr(), N_STATES), needle);
            }
            if stage == 2 {
                // Co-Simulation semantics are unchanged: states are not knowns there.
                let mut dv = 0.0;
                let status =
                    unsafe { fmi2GetDirectionalDerivative(cs.c, &cs.vr("der(q)"), 1, &cs.vr("q"), 1, &1.0, &mut dv) };
                cs.refused(status, "unknowns must be outputs");
                let status =
                    unsafe { fmi2GetDirectionalDerivative(cs.c, &cs.vr("u"), 1, &cs.vr("q"), 1, &1.0, &mut dv) };
                cs.refused(status, "knowns must be inputs");
                assert_eq!(unsafe { fmi2DoStep(cs.c, 0.0, 0.01, 1) }, Status::Ok);
            }
        }
    }
    // A Co-Simulation-only FMU refuses Model Exchange at instantiation.
    for d in [heli_fmu::description::controller(), heli_fmu::description::turbulence()] {
        let name = CString::new("me").unwrap();
        let guid = CString::new(d.guid).unwrap();
        let c = unsafe {
            fmi2Instantiate(name.as_ptr(), FMI2_MODEL_EXCHANGE, guid.as_ptr(), null(), common::callbacks::quiet(), 0, 0)
        };
        assert!(c.is_null(), "{} offers no Model Exchange", d.model_identifier());
    }
}

// ------------------------------------------------------------------ configurations

/// Parameter settings of `Helicopter.fmu` (the plant FMU has none of these).
#[derive(Debug, Clone, Copy)]
struct Setup {
    flight: i32,
    variant: i32,
    /// 0 open loop, 1 continuous, 2 digital.
    law: u8,
    delay: i32,
    noise: bool,
    bryson: bool,
    /// 1 feedforward, 2 state_error.
    tracking: i32,
}

const CONTINUOUS_NOISY: Setup =
    Setup { flight: 2, variant: 1, law: 1, delay: 0, noise: true, bryson: false, tracking: 1 };
const DIGITAL_DELAYED: Setup =
    Setup { flight: 2, variant: 1, law: 2, delay: 1, noise: true, bryson: true, tracking: 1 };

impl Setup {
    fn apply(&self, fmu: &Fmu) {
        assert_eq!(fmu.set_int("flight_condition", self.flight), Status::Ok);
        assert_eq!(fmu.set_int("model_variant", self.variant), Status::Ok);
        if !fmu.has("controller_type") {
            return;
        }
        let enabled = (self.law != 0) as i32;
        assert_eq!(unsafe { fmi2SetBoolean(fmu.c, &fmu.vr("controller_enabled"), 1, &enabled) }, Status::Ok);
        assert_eq!(fmu.set_int("controller_type", if self.law == 2 { 2 } else { 1 }), Status::Ok);
        assert_eq!(fmu.set_int("control_delay", self.delay), Status::Ok);
        assert_eq!(fmu.set_int("weights", if self.bryson { 2 } else { 1 }), Status::Ok);
        assert_eq!(fmu.set_int("tracking", self.tracking), Status::Ok);
        if self.noise {
            for (k, sigma) in TYPICAL_SENSOR_NOISE.iter().enumerate() {
                assert_eq!(fmu.set(&format!("noise_std[{}]", k + 1), *sigma), Status::Ok);
            }
        }
    }

    fn flight(&self) -> FlightCondition {
        if self.flight == 1 {
            FlightCondition::Axial
        } else {
            FlightCondition::Forward
        }
    }

    fn variant(&self) -> Variant {
        if self.variant == 1 {
            Variant::Paper
        } else {
            Variant::Physical
        }
    }
}

/// Every configuration whose union the `ModelStructure` must cover.
fn setups() -> Vec<Setup> {
    let mut all = Vec::new();
    for flight in [1, 2] {
        for variant in [1, 2] {
            for (law, delay) in [(0, 0), (1, 0), (2, 0), (2, 1)] {
                for (bryson, tracking) in [(false, 1), (true, 2)] {
                    all.push(Setup { flight, variant, law, delay, noise: false, bryson, tracking });
                }
            }
        }
    }
    all
}

/// A Model Exchange instance of `d` with `setup`, commands set, in event mode after initialization.
fn running(d: &'static Description, setup: Setup, interface: c_int) -> Fmu {
    let fmu = Fmu::new(d, interface);
    setup.apply(&fmu);
    assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
    for (name, value) in [("u_ref", 10.0), ("theta_ref", 0.05), ("phi_ref", 0.026), ("pilot_col", 0.01)] {
        if fmu.has(name) {
            assert_eq!(fmu.set(name, value), Status::Ok);
        }
    }
    for (name, value) in [("delta_col", 0.02), ("delta_lon", -0.01), ("u_gust", 1.0), ("w_gust", -0.5)] {
        if fmu.d.variables.by_name(name).is_some_and(|v| v.causality == Causality::Input) {
            assert_eq!(fmu.set(name, value), Status::Ok);
        }
    }
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::Ok);
    fmu
}

// ------------------------------------------------------------------ derivatives and Jacobian

/// The applied controls `δ` of the instance: its outputs, or the plant's inputs.
fn applied(fmu: &Fmu) -> [f64; 4] {
    ["delta_lat", "delta_lon", "delta_ped", "delta_col"].map(|n| fmu.get(n))
}

#[test]
fn derivatives_are_a_x_plus_b_delta_plus_e_gust() {
    for d in me_fmus() {
        for setup in setups().into_iter().chain([CONTINUOUS_NOISY, DIGITAL_DELAYED]) {
            let fmu = running(d, setup, FMI2_MODEL_EXCHANGE);
            fmu.event();
            fmu.continuous_time();
            assert_eq!(fmu.set_time(0.004), Status::Ok);
            let x: Vec<f64> = (0..N_STATES).map(|k| 0.3 * ((k * 7 % 5) as f64 - 2.0) / (k as f64 + 1.0)).collect();
            assert_eq!(fmu.set_states(&x), Status::Ok);
            assert_eq!(fmu.states().to_vec(), x, "states read back");
            let plant = Plant::new(setup.flight(), setup.variant());
            let delta = applied(&fmu);
            let gust = ["u_gust", "v_gust", "w_gust"].map(|n| fmu.get(n));
            let dx = fmu.derivatives();
            for i in 0..N_STATES {
                let mut expected = 0.0;
                for k in 0..N_STATES {
                    expected += plant.a[(i, k)] * x[k];
                }
                for j in 0..4 {
                    expected += plant.b[(i, j)] * delta[j];
                }
                for (k, &s) in GUST_STATE.iter().enumerate() {
                    expected -= plant.a[(i, s)] * gust[k];
                }
                let scale = 1e-12 * (1.0 + expected.abs() + dx[i].abs()) * 1e3;
                assert!(
                    (dx[i] - expected).abs() <= scale,
                    "{}: {setup:?} der[{i}] = {} vs {expected}",
                    d.model_identifier(),
                    dx[i]
                );
                // fmi2GetReal of der(x_i) is the same number.
                assert_eq!(
                    fmu.get(&format!("der({})", heli_fmu::model::layout::STATES[i].name)).to_bits(),
                    dx[i].to_bits()
                );
            }
            // Without change, the same bits again (no hidden state).
            assert_eq!(fmu.derivatives(), dx);
        }
    }
}

/// `∂x'/∂x` and `∂x'/∂u` by directional derivatives, against the plant matrices
/// (K read from the FMU's calculated parameters) and against finite
/// differences through fmi2SetContinuousStates / fmi2SetReal.
#[test]
fn the_jacobian_is_exact() {
    for d in me_fmus() {
        for setup in setups() {
            let fmu = running(d, setup, FMI2_MODEL_EXCHANGE);
            fmu.event();
            fmu.continuous_time();
            let x: Vec<f64> = (0..N_STATES).map(|k| 0.01 * (k as f64 - 6.0)).collect();
            assert_eq!(fmu.set_states(&x), Status::Ok);
            let plant = Plant::new(setup.flight(), setup.variant());
            let continuous = d.model_identifier() == "Helicopter" && setup.law == 1;
            let gain = |i: usize, j: usize| {
                if continuous {
                    fmu.get(&format!("K[{},{}]", i + 1, j + 1))
                } else {
                    0.0
                }
            };
            let ders = derivative_vrs(d);
            let states = state_vrs(d);
            let base = fmu.derivatives();
            for (k, &state) in states.iter().enumerate() {
                let column = fmu.column(&ders, state);
                // Finite difference (exact for a linear system up to rounding).
                let mut y = x.clone();
                let h = 1e-3;
                y[k] += h;
                assert_eq!(fmu.set_states(&y), Status::Ok);
                let moved = fmu.derivatives();
                assert_eq!(fmu.set_states(&x), Status::Ok);
                for i in 0..N_STATES {
                    let bk: f64 = (0..4).map(|j| plant.b[(i, j)] * gain(j, k)).sum();
                    let expected = plant.a[(i, k)] - bk;
                    let tolerance = 1e-9 * (1.0 + expected.abs());
                    assert!(
                        (column[i] - expected).abs() <= tolerance,
                        "{setup:?}: d der[{i}] / d x[{k}] = {} vs {expected}",
                        column[i]
                    );
                    let difference = (moved[i] - base[i]) / h;
                    assert!(
                        (difference - column[i]).abs() <= 1e-6 * (1.0 + column[i].abs()),
                        "{setup:?}: finite difference {difference} vs {}",
                        column[i]
                    );
                }
                // The outputs: a state is its own output; delta = -K x in the continuous law.
                let outputs = reals(d, Causality::Output);
                let dy = fmu.column(&outputs, state);
                for (o, &vr) in outputs.iter().enumerate() {
                    let v = &d.variables.all()[vr as usize];
                    let expected = match v.binding {
                        Binding::State(i) => (i == k) as u8 as f64,
                        Binding::Control(i) => -gain(i, k),
                        _ => unreachable!(),
                    };
                    assert!(
                        (dy[o] - expected).abs() <= 1e-12 * (1.0 + expected.abs()),
                        "{setup:?}: d {} / d x[{k}]",
                        v.name
                    );
                }
            }
            // Inputs: finite differences through fmi2SetReal in continuous-time mode.
            for &input in &reals(d, Causality::Input) {
                let name = d.variables.all()[input as usize].name.clone();
                let column = fmu.column(&ders, input);
                let value = fmu.get(&name);
                let h = 1e-3;
                assert_eq!(fmu.set(&name, value + h), Status::Ok);
                let moved = fmu.derivatives();
                assert_eq!(fmu.set(&name, value), Status::Ok);
                // Digital: the held command does not see references set between samples.
                for i in 0..N_STATES {
                    let difference = (moved[i] - base[i]) / h;
                    assert!(
                        (difference - column[i]).abs() <= 1e-6 * (1.0 + column[i].abs()),
                        "{} {setup:?}: d der[{i}] / d {name}: finite difference {difference} vs {}",
                        d.model_identifier(),
                        column[i]
                    );
                }
                let binding = d.variables.all()[input as usize].binding;
                if let Binding::Gust(k) = binding {
                    for i in 0..N_STATES {
                        assert_eq!(column[i], -plant.a[(i, GUST_STATE[k])], "E = -A[:, gust state]");
                    }
                }
                if let Binding::Pilot(j) | Binding::Control(j) = binding {
                    let saturated = setup.law == 2 && d.model_identifier() == "Helicopter" && {
                        let commanded = fmu.get(&format!("delta_{}", ["lat", "lon", "ped", "col"][j]));
                        commanded.abs() >= fmu.get(&format!("delta_max[{}]", j + 1))
                    };
                    for i in 0..N_STATES {
                        let expected = if saturated { 0.0 } else { plant.b[(i, j)] };
                        assert!((column[i] - expected).abs() <= 1e-12, "B[{i},{j}]: {} vs {expected}", column[i]);
                    }
                }
            }
        }
    }
}

/// `ModelStructure/Derivatives` and `Outputs` name exactly the knowns (states
/// and inputs) with a nonzero partial derivative in at least one configuration.
#[test]
fn model_structure_is_the_union_of_the_jacobians() {
    for d in me_fmus() {
        let vars = d.variables.all();
        let knowns: Vec<u32> = vars
            .iter()
            .filter(|v| v.causality == Causality::Input || v.binding_is_state())
            .map(|v| v.value_reference)
            .collect();
        let unknowns: Vec<&Variable> = vars
            .iter()
            .filter(|v| {
                v.derivative_of.is_some() || (v.causality == Causality::Output && v.value_type == ValueType::Real)
            })
            .collect();
        let mut found: Vec<BTreeSet<u32>> = vec![BTreeSet::new(); unknowns.len()];
        for setup in setups() {
            let fmu = running(d, setup, FMI2_MODEL_EXCHANGE);
            // Event mode at the first sample (digital, no delay: the references act).
            let unknown_vrs: Vec<u32> = unknowns.iter().map(|v| v.value_reference).collect();
            for pass in 0..2 {
                for &known in &knowns {
                    for (u, value) in fmu.column(&unknown_vrs, known).into_iter().enumerate() {
                        if value != 0.0 {
                            found[u].insert(known);
                        }
                    }
                }
                if pass == 0 {
                    fmu.event();
                    fmu.continuous_time();
                }
            }
        }
        for (u, v) in unknowns.iter().enumerate() {
            let declared = match (&v.derivative_dependencies, &v.output_dependencies) {
                (Some(Dependencies::Only(list)), _) | (None, Some(Dependencies::Only(list))) => {
                    list.iter().copied().collect::<BTreeSet<u32>>()
                }
                other => panic!("{}: dependencies {other:?}", v.name),
            };
            let name = |s: &BTreeSet<u32>| s.iter().map(|&vr| vars[vr as usize].name.clone()).collect::<Vec<_>>();
            assert_eq!(
                name(&found[u]),
                name(&declared),
                "{}: {} depends on (measured) vs (declared)",
                d.model_identifier(),
                v.name
            );
        }
    }
}

trait StateVariable {
    fn binding_is_state(&self) -> bool;
}

impl StateVariable for Variable {
    fn binding_is_state(&self) -> bool {
        matches!(self.binding, Binding::State(_))
    }
}

#[test]
fn continuous_states_are_the_13_states_in_order_with_nominals() {
    for d in me_fmus() {
        assert!(d.info().model_exchange);
        assert_eq!(d.variables.n_continuous_states(), N_STATES);
        let states = d.variables.continuous_states();
        for (k, state) in states.iter().enumerate() {
            assert_eq!(state.binding, Binding::State(k), "{}", state.name);
            assert_eq!(state.causality, Causality::Output);
            assert!(state.nominal.is_some_and(|n| n > 0.0), "{} has a positive nominal", state.name);
        }
        for v in d.variables.all().iter().filter(|v| v.derivative_of.is_some()) {
            let Binding::Derivative(k) = v.binding else { panic!("{}", v.name) };
            assert_eq!(v.name, format!("der({})", heli_fmu::model::layout::STATES[k].name));
            assert_eq!(v.causality, Causality::Local);
            let unit = heli_fmu::description::vocabulary::derivative_unit(heli_fmu::model::layout::STATES[k].unit);
            assert_eq!(v.unit, Some(unit));
            assert!(!v.description.is_empty());
        }
        // fmi2GetNominalsOfContinuousStates gives the same numbers, already when instantiated.
        let fmu = Fmu::me(d);
        let mut nominals = [0.0; N_STATES];
        assert_eq!(unsafe { fmi2GetNominalsOfContinuousStates(fmu.c, nominals.as_mut_ptr(), N_STATES) }, Status::Ok);
        let declared: Vec<f64> = states.iter().map(|s| s.nominal.unwrap()).collect();
        assert_eq!(nominals.to_vec(), declared);
        assert_eq!(declared, heli_fmu::control::weights::X_MAX.to_vec());
        // The XML carries ModelExchange, the nominal and derivative attributes.
        let element = d.xml.split("<ModelExchange").nth(1).expect("a ModelExchange element");
        let element = &element[..element.find("/>").unwrap()];
        assert!(element.contains(&format!("modelIdentifier=\"{}\"", d.model_identifier())), "{element}");
        assert!(element.contains("providesDirectionalDerivative=\"true\""), "{element}");
        assert!(d.xml.contains("nominal=\"8.0\""));
        assert_eq!(d.xml.matches("derivative=\"").count(), N_STATES);
        assert!(d.xml.contains("<Derivatives>"));
    }
}

// ------------------------------------------------------------------ time and events

#[test]
fn the_first_event_and_the_next_event_times() {
    // No events: continuous law without noise, the open loop, the plant.
    let fmu = running(helicopter(), Setup { noise: false, ..CONTINUOUS_NOISY }, FMI2_MODEL_EXCHANGE);
    assert_eq!(fmu.event(), None);
    let fmu = running(plant(), CONTINUOUS_NOISY, FMI2_MODEL_EXCHANGE);
    assert_eq!(fmu.event(), None);
    // Noise: its sample boundaries, every noise_period (0.01 s).
    let fmu = running(helicopter(), CONTINUOUS_NOISY, FMI2_MODEL_EXCHANGE);
    assert_eq!(fmu.event(), Some(0.01));
    assert_eq!(fmu.event(), Some(0.01), "a second call at the same instant changes nothing");
    // Digital: its sample instants.
    let fmu = running(helicopter(), Setup { noise: false, ..DIGITAL_DELAYED }, FMI2_MODEL_EXCHANGE);
    assert_eq!(fmu.event(), Some(0.01));
    fmu.continuous_time();
    for k in 1..=5 {
        let t = k as f64 * 0.01;
        assert_eq!(fmu.set_time(t), Status::Ok);
        fmu.event_mode();
        assert_eq!(fmu.event(), Some((k + 1) as f64 * 0.01));
        fmu.continuous_time();
    }
}

#[test]
fn time_may_go_back_within_an_interval_and_pass_an_event() {
    let fmu = running(helicopter(), CONTINUOUS_NOISY, FMI2_MODEL_EXCHANGE);
    let next = fmu.event().unwrap();
    fmu.continuous_time();
    // An integrator overshooting its output point (CVode's first step may be
    // long), then retrying a step: the derivatives are those of the interval.
    let x = [0.01; N_STATES];
    assert_eq!(fmu.set_states(&x), Status::Ok);
    let here = fmu.derivatives();
    assert_eq!(fmu.set_time(next + 0.005), Status::Ok);
    assert_eq!(fmu.set_time(1e300), Status::Ok);
    assert_eq!(fmu.derivatives(), here, "beyond the event: still the held inputs of the interval");
    assert_eq!(fmu.set_time(0.002), Status::Ok);
    assert_eq!(fmu.set_time(0.0), Status::Ok);
    fmu.refused(fmu.set_time(-0.001), "precedes");
    assert_eq!(fmu.time(), 0.0, "a refused time changes nothing");
    // Past the pending event by more than a period, no FMU state can be taken
    // (its noise index would not match its time) ...
    assert_eq!(fmu.set_time(next + 0.035), Status::Ok);
    let mut s: Fmi2FmuState = null_mut();
    fmu.refused(unsafe { fmi2GetFMUstate(fmu.c, &mut s) }, "past the pending time event");
    assert!(s.is_null());
    // ... and an event mode entered late handles the overdue events in order.
    fmu.event_mode();
    assert_eq!(fmu.event(), Some(0.05), "the events at 0.01 … 0.04 s handled");
    let saved = get_state(&fmu);
    // Far too many overdue events are refused, and nothing changes. (FMI
    // 2.0.5 §3.2.3 lets fmi2SetTime go to a later instant in Event Mode only
    // for a pure discrete-time FMU: the time moves in Continuous-Time Mode.)
    fmu.continuous_time();
    assert_eq!(fmu.set_time(1e300), Status::Ok);
    fmu.event_mode();
    let before = fmu.snapshot();
    let mut info = EventInfo {
        new_discrete_states_needed: 0,
        terminate_simulation: 0,
        nominals_of_continuous_states_changed: 0,
        values_of_continuous_states_changed: 0,
        next_event_time_defined: 0,
        next_event_time: 0.0,
    };
    fmu.refused(unsafe { fmi2NewDiscreteStates(fmu.c, &mut info) }, "overdue");
    assert_eq!(fmu.snapshot(), before, "nothing was handled by the refused call");
    fmu.refused(fmu.set_time(0.045), "event mode");
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, Status::Ok);
    assert_eq!(fmu.event(), Some(0.05), "the state saved after the late event");
    fmu.continuous_time();
    fmu.refused(fmu.set_time(0.035), "precedes");
    assert_eq!(fmu.set_time(0.042), Status::Ok);
    // The state saved after the late event restores its time.
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, Status::Ok);
    assert_eq!(fmu.time(), next + 0.035);
    let mut s = saved;
    unsafe { fmi2FreeFMUstate(fmu.c, &mut s) };
    // Without events only the start time bounds the time.
    let free = running(plant(), CONTINUOUS_NOISY, FMI2_MODEL_EXCHANGE);
    free.continuous_time();
    assert_eq!(free.set_time(1e6), Status::Ok);
    assert_eq!(free.set_time(3.0), Status::Ok);
    free.refused(free.set_time(-1.0), "precedes");
    assert!(!get_state(&free).is_null());
}

/// At every event the held inputs switch exactly as in Co-Simulation: a Model
/// Exchange instance given Co-Simulation's states at each event instant shows
/// the same applied controls and the same derivatives, bit for bit (noise
/// sequence, digital command, delay and saturation included).
#[test]
fn events_reproduce_co_simulation_bit_for_bit() {
    let digital_no_delay = Setup { delay: 0, ..DIGITAL_DELAYED };
    for setup in [CONTINUOUS_NOISY, DIGITAL_DELAYED, digital_no_delay] {
        let cs = running(helicopter(), setup, FMI2_CO_SIMULATION);
        let me = running(helicopter(), setup, FMI2_MODEL_EXCHANGE);
        let mut next = me.event().expect("events");
        me.continuous_time();
        let outputs = ["delta_lat", "delta_lon", "delta_ped", "delta_col"];
        let mut saturated = 0;
        for n in 0..300 {
            let t = n as f64 * 0.01;
            assert_eq!(unsafe { fmi2DoStep(cs.c, t, 0.01, 1) }, Status::Ok);
            let x = STATE_NAMES.map(|s| cs.get(s));
            assert_eq!(me.set_time(next), Status::Ok);
            assert_eq!(me.set_states(&x), Status::Ok);
            me.event_mode();
            next = me.event().expect("the next event");
            for name in outputs {
                assert_eq!(me.get(name).to_bits(), cs.get(name).to_bits(), "{setup:?}: {name} at event {n}");
            }
            if n == 99 {
                // A command change at an event instant: Co-Simulation sets it at the
                // communication point, Model Exchange in event mode; both count it
                // for the sample of that instant.
                assert_eq!(cs.set("u_ref", -20.0), Status::Ok);
                assert_eq!(me.set("u_ref", -20.0), Status::Ok);
                for name in outputs {
                    assert_eq!(me.get(name).to_bits(), cs.get(name).to_bits(), "{setup:?}: {name} after the change");
                }
            }
            saturated += cs.d.variables.by_name("saturated_channels").map_or(0, |v| {
                let mut s = 0;
                unsafe { fmi2GetInteger(cs.c, &v.value_reference, 1, &mut s) };
                s
            });
            me.continuous_time();
        }
        if setup.law == 2 {
            assert!(saturated > 0, "{setup:?}: the command change saturates some channel (limits exercised)");
        }
    }
}

const STATE_NAMES: [&str; N_STATES] = ["u", "v", "p", "q", "phi", "theta", "a", "b", "w", "r", "r_fb", "c", "d"];

// ------------------------------------------------------------------ FMU states

fn get_state(fmu: &Fmu) -> Fmi2FmuState {
    let mut s: Fmi2FmuState = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut s) }, Status::Ok);
    s
}

fn serialize(fmu: &Fmu, s: Fmi2FmuState) -> Vec<Fmi2Byte> {
    let mut size = 0;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(fmu.c, s, &mut size) }, Status::Ok);
    let mut blob = vec![0 as Fmi2Byte; size];
    assert_eq!(unsafe { fmi2SerializeFMUstate(fmu.c, s, blob.as_mut_ptr(), size) }, Status::Ok);
    blob
}

/// Runs `n` events of a crude integration (explicit steps between events; any
/// states will do), leaving the instance in continuous-time mode between events.
fn advance(fmu: &Fmu, events: usize) {
    for _ in 0..events {
        fmu.event_mode();
        let next = fmu.event().unwrap_or(fmu.time() + 0.01);
        fmu.continuous_time();
        let x = fmu.states();
        let dx = fmu.derivatives();
        let h = next - fmu.time();
        let y: Vec<f64> = x.iter().zip(dx).map(|(x, d)| x + 1e-4 * h * d).collect();
        assert_eq!(fmu.set_time(next), Status::Ok);
        assert_eq!(fmu.set_states(&y), Status::Ok);
    }
}

#[test]
fn fmu_states_round_trip_bit_exactly_in_event_and_continuous_time_mode() {
    for d in me_fmus() {
        for setup in [CONTINUOUS_NOISY, DIGITAL_DELAYED] {
            let fmu = running(d, setup, FMI2_MODEL_EXCHANGE);
            fmu.event();
            fmu.continuous_time();
            advance(&fmu, 7);
            for in_event_mode in [false, true] {
                if in_event_mode {
                    fmu.event_mode();
                }
                let before = fmu.snapshot();
                let saved = get_state(&fmu);
                let blob = serialize(&fmu, saved);
                // Move on: the states, time, events and mode all change.
                if in_event_mode {
                    fmu.continuous_time();
                }
                advance(&fmu, 5);
                assert_ne!(fmu.snapshot(), before);
                assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, Status::Ok);
                assert_eq!(fmu.snapshot(), before, "{}: restored state differs", d.model_identifier());
                // The restored mode: continuous-time mode allows fmi2SetContinuousStates, event mode not.
                let x = fmu.states();
                let status = fmu.set_states(&x);
                assert_eq!(status == Status::Ok, !in_event_mode, "restored into the saved mode");
                // The same continuation twice: bit for bit.
                let continue_from = |f: &Fmu| {
                    if in_event_mode {
                        f.continuous_time();
                    }
                    advance(f, 4);
                    f.snapshot()
                };
                let first = continue_from(&fmu);
                assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, Status::Ok);
                assert_eq!(continue_from(&fmu), first);
                // Deserialised into another instance.
                let other = Fmu::me(d);
                let mut copy: Fmi2FmuState = null_mut();
                assert_eq!(
                    unsafe { fmi2DeSerializeFMUstate(other.c, blob.as_ptr(), blob.len(), &mut copy) },
                    Status::Ok
                );
                assert_eq!(unsafe { fmi2SetFMUstate(other.c, copy) }, Status::Ok);
                assert_eq!(other.snapshot(), before);
                assert_eq!(continue_from(&other), first);
                // Neither a Co-Simulation instance nor its serialised form takes it.
                let cs = running(d, setup, FMI2_CO_SIMULATION);
                let mut foreign: Fmi2FmuState = null_mut();
                assert_eq!(
                    unsafe { fmi2DeSerializeFMUstate(cs.c, blob.as_ptr(), blob.len(), &mut foreign) },
                    Status::Ok
                );
                let cs_before = cs.output_bits();
                cs.refused(unsafe { fmi2SetFMUstate(cs.c, foreign) }, "which this Co-Simulation instance cannot be in");
                assert_eq!(cs.output_bits(), cs_before);
                assert_eq!(unsafe { fmi2DoStep(cs.c, 0.0, 0.01, 1) }, Status::Ok, "the CS instance still steps");
                // And the other way round: a state saved in step complete.
                let cs_state = get_state(&cs);
                let cs_blob = serialize(&cs, cs_state);
                let mut into_me: Fmi2FmuState = null_mut();
                assert_eq!(
                    unsafe { fmi2DeSerializeFMUstate(fmu.c, cs_blob.as_ptr(), cs_blob.len(), &mut into_me) },
                    Status::Ok
                );
                let me_before = fmu.snapshot();
                fmu.refused(
                    unsafe { fmi2SetFMUstate(fmu.c, into_me) },
                    "which this Model Exchange instance cannot be in",
                );
                assert_eq!(fmu.snapshot(), me_before);
                let mut s = saved;
                unsafe {
                    fmi2FreeFMUstate(fmu.c, &mut s);
                    fmi2FreeFMUstate(fmu.c, &mut into_me);
                    fmi2FreeFMUstate(other.c, &mut copy);
                }
                let mut f = foreign;
                let mut c = cs_state;
                unsafe {
                    fmi2FreeFMUstate(cs.c, &mut f);
                    fmi2FreeFMUstate(cs.c, &mut c);
                }
            }
        }
    }
}

/// A state saved mid-interval (time past the last event, before the next)
/// keeps the interval: going back before its start is refused after restoring too.
#[test]
fn a_restored_state_keeps_its_event_interval() {
    let fmu = running(helicopter(), CONTINUOUS_NOISY, FMI2_MODEL_EXCHANGE);
    fmu.event();
    fmu.continuous_time();
    advance(&fmu, 3);
    // Handle the event at 0.03 s: the interval [0.03, 0.04) begins.
    fmu.event_mode();
    assert_eq!(fmu.event(), Some(0.04));
    fmu.continuous_time();
    assert_eq!(fmu.set_time(0.035), Status::Ok);
    let saved = get_state(&fmu);
    advance(&fmu, 2);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, Status::Ok);
    assert_eq!(fmu.time(), 0.035);
    fmu.refused(fmu.set_time(0.025), "precedes");
    assert_eq!(fmu.set_time(0.03), Status::Ok);
    let mut s = saved;
    unsafe { fmi2FreeFMUstate(fmu.c, &mut s) };
}
