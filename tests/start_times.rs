//! Start times from −DBL_MAX to DBL_MAX (issue 19): every FMU, in
//! Co-Simulation and Model Exchange, in every configuration that derives a
//! schedule from the start time (digital controller with and without delay,
//! measurement noise, turbulence) and in those without one. Each probe runs
//! under a time limit. A schedule double precision can resolve starts and
//! runs; one it cannot is refused at `fmi2ExitInitializationMode` with a
//! message, and the refused call changes nothing: the FMU state serialized
//! before and after is the same byte for byte, the instance is still in
//! initialization mode, and after `fmi2Reset` it starts at time 0.

mod common;

use common::Logger;
use heli_fmu::description::{Description, ValueType};
use heli_fmu::fmi2::exports::*;
use heli_fmu::models;
use std::ffi::c_int;
use std::ptr::null_mut;
use std::sync::mpsc;
use std::time::Duration;

const START_TIMES: [f64; 7] = [0.0, 1e6, 1e15, 1e17, 1e300, f64::MAX, -1e300];
/// No probe of a handful of calls may take longer (the hang took for ever).
const TIME_LIMIT: Duration = Duration::from_secs(20);

#[derive(Clone, Copy, Debug)]
enum Setting {
    Real(&'static str, f64),
    Integer(&'static str, c_int),
}

/// One configuration of one FMU, and whether it has a 0.01 s schedule.
struct Case {
    fmu: &'static str,
    label: &'static str,
    settings: Vec<Setting>,
    scheduled: bool,
}

fn noise_on() -> Vec<Setting> {
    vec![Setting::Real("noise_std[1]", 0.1), Setting::Real("noise_std[5]", 0.002)]
}

fn cases() -> Vec<Case> {
    use Setting::*;
    let digital = |delay| vec![Integer("controller_type", 2), Integer("control_delay", delay)];
    let with_noise = |mut s: Vec<Setting>| {
        s.extend(noise_on());
        s
    };
    vec![
        Case { fmu: "Helicopter", label: "continuous", settings: vec![], scheduled: false },
        Case { fmu: "Helicopter", label: "continuous, noise on", settings: noise_on(), scheduled: true },
        Case { fmu: "Helicopter", label: "digital, delay 0", settings: digital(0), scheduled: true },
        Case { fmu: "Helicopter", label: "digital, delay 1", settings: digital(1), scheduled: true },
        Case {
            fmu: "Helicopter",
            label: "digital, delay 0, noise on",
            settings: with_noise(digital(0)),
            scheduled: true,
        },
        Case {
            fmu: "Helicopter",
            label: "digital, delay 1, noise on",
            settings: with_noise(digital(1)),
            scheduled: true,
        },
        Case {
            fmu: "Helicopter",
            label: "controller off, noise on",
            settings: with_noise(vec![]).into_iter().chain([Integer("controller_enabled", 0)]).collect(),
            scheduled: false,
        },
        Case { fmu: "HelicopterPlant", label: "plant", settings: vec![], scheduled: false },
        Case { fmu: "HelicopterController", label: "defaults (digital, delay 1)", settings: vec![], scheduled: true },
        Case { fmu: "HelicopterController", label: "noise on", settings: noise_on(), scheduled: true },
        Case { fmu: "Turbulence", label: "defaults", settings: vec![], scheduled: true },
    ]
}

/// What a probe saw.
#[derive(Debug, PartialEq)]
enum Outcome {
    /// Initialized, and one step (CS) or event update (ME) answered this.
    Started { first_call: Status },
    /// Refused at initialization with this message; nothing changed.
    Refused(String),
}

fn set(c: Fmi2Component, description: &Description, setting: Setting) {
    let (name, status) = match setting {
        Setting::Real(name, value) => {
            let vr = description.variables.by_name(name).unwrap().value_reference;
            (name, unsafe { fmi2SetReal(c, &vr, 1, &value) })
        }
        Setting::Integer(name, value) => {
            let variable = description.variables.by_name(name).unwrap();
            let vr = variable.value_reference;
            let status = if matches!(variable.value_type, ValueType::Boolean) {
                unsafe { fmi2SetBoolean(c, &vr, 1, &value) }
            } else {
                unsafe { fmi2SetInteger(c, &vr, 1, &value) }
            };
            (name, status)
        }
    };
    assert_eq!(status, Status::Ok, "{}: set {name}", description.model_identifier());
}

/// The serialized FMU state (possible in initialization mode).
fn serialized(c: Fmi2Component) -> Vec<u8> {
    let mut state: Fmi2FmuState = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(c, &mut state) }, Status::Ok);
    let mut size = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(c, state, &mut size) }, Status::Ok);
    let mut bytes = vec![0u8; size];
    assert_eq!(unsafe { fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr().cast(), size) }, Status::Ok);
    assert_eq!(unsafe { fmi2FreeFMUstate(c, &mut state) }, Status::Ok);
    bytes
}

fn probe(description: &'static Description, settings: &[Setting], fmu_type: c_int, start: f64) -> Outcome {
    let logger = Logger::new();
    let c = logger.instantiate("start-time", fmu_type, description.guid, false);
    assert!(!c.is_null());
    for &setting in settings {
        set(c, description, setting);
    }
    assert_eq!(unsafe { fmi2SetupExperiment(c, 0, 0.0, start, 0, 0.0) }, Status::Ok, "startTime {start:e}");
    assert_eq!(unsafe { fmi2EnterInitializationMode(c) }, Status::Ok);
    let before = serialized(c);
    let outcome = match unsafe { fmi2ExitInitializationMode(c) } {
        Status::Ok => {
            let first_call = if fmu_type == FMI2_CO_SIMULATION {
                unsafe { fmi2DoStep(c, start, 0.01, FMI2_TRUE) }
            } else {
                let mut info = EventInfo {
                    new_discrete_states_needed: FMI2_TRUE,
                    terminate_simulation: FMI2_FALSE,
                    nominals_of_continuous_states_changed: FMI2_FALSE,
                    values_of_continuous_states_changed: FMI2_FALSE,
                    next_event_time_defined: FMI2_FALSE,
                    next_event_time: 0.0,
                };
                unsafe { fmi2NewDiscreteStates(c, &mut info) }
            };
            Outcome::Started { first_call }
        }
        Status::Error => {
            let (_, _, message) = logger.last().expect("a refusal without a message");
            assert_eq!(serialized(c), before, "the refused initialization changed the FMU state");
            // Still in initialization mode: the same refusal, not a state-machine error.
            assert_eq!(unsafe { fmi2ExitInitializationMode(c) }, Status::Error);
            assert_eq!(logger.last().unwrap().2, message, "a second exit answered differently");
            // Reset, and the same settings start at time 0.
            assert_eq!(unsafe { fmi2Reset(c) }, Status::Ok);
            for &setting in settings {
                set(c, description, setting);
            }
            assert_eq!(unsafe { fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) }, Status::Ok);
            assert_eq!(unsafe { fmi2EnterInitializationMode(c) }, Status::Ok);
            assert_eq!(unsafe { fmi2ExitInitializationMode(c) }, Status::Ok, "after the refusal and a reset");
            Outcome::Refused(message)
        }
        other => panic!("fmi2ExitInitializationMode answered {other:?}"),
    };
    unsafe { fmi2FreeInstance(c) };
    outcome
}

/// `probe` on its own thread, failing if it does not answer within [`TIME_LIMIT`].
fn probe_in_time(fmu: &'static str, settings: Vec<Setting>, fmu_type: c_int, start: f64) -> Outcome {
    let description = models::by_identifier(fmu).expect("an FMU of this library").description();
    let (send, receive) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = send.send(probe(description, &settings, fmu_type, start));
    });
    receive.recv_timeout(TIME_LIMIT).unwrap_or_else(|e| panic!("{fmu} at startTime {start:e}: no answer ({e})"))
}

fn sweep(fmu_type: c_int) {
    for case in cases() {
        let description = models::by_identifier(case.fmu).unwrap().description();
        if fmu_type == FMI2_MODEL_EXCHANGE && !description.info().model_exchange {
            continue;
        }
        for start in START_TIMES {
            let what = format!("{} ({}) at startTime {start:e}", case.fmu, case.label);
            let outcome = probe_in_time(case.fmu, case.settings.clone(), fmu_type, start);
            // A 0.01 s schedule resolves to 1/1024 of its period below 2^36 s.
            let resolvable = start.abs() < 6.8e10;
            match outcome {
                Outcome::Started { first_call } => {
                    assert!(resolvable || !case.scheduled, "{what}: started a schedule it cannot resolve");
                    if start.abs() <= 1e6 {
                        assert_eq!(first_call, Status::Ok, "{what}: the first step or event");
                    }
                }
                Outcome::Refused(message) => {
                    assert!(case.scheduled && !resolvable, "{what}: refused ({message})");
                    let period = if message.contains("noise_period") { "noise_period" } else { "sample_period" };
                    let expected = format!("{period} = 0.01 s cannot be scheduled from startTime = {start:e} s");
                    assert!(message.contains(&expected), "{what}: {message}");
                }
            }
        }
    }
}

#[test]
fn every_start_time_starts_or_is_refused_in_co_simulation() {
    sweep(FMI2_CO_SIMULATION);
}

#[test]
fn every_start_time_starts_or_is_refused_in_model_exchange() {
    sweep(FMI2_MODEL_EXCHANGE);
}
