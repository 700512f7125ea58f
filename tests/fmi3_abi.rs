//! The FMI 3.0 C ABI called in process, against the FMI 2.0 ABI of the same
//! library: the same numbers bit for bit (Co-Simulation and Model Exchange,
//! paper's and digital scenarios), arrays through their elements, the adjoint
//! as the transpose of the directional derivative, early return at the
//! controller's samples, the state machine's refusals with their messages,
//! and the editions kept apart (instances, serialised states).

mod common;

use common::Logger as Fmi2Logger;
use heli_fmu::description::{Causality, Description, Dimension, ValueType};
use heli_fmu::fmi2::exports::*;
use heli_fmu::fmi2::types::{Fmi2Component, FMI2_CO_SIMULATION, FMI2_MODEL_EXCHANGE};
use heli_fmu::fmi3::exports::*;
use heli_fmu::models;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

type Log = Mutex<Vec<(Status, String)>>;

unsafe extern "C" fn record(env: *mut c_void, status: Status, _category: *const c_char, message: *const c_char) {
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap().push((status, unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned()));
}

/// An FMI 3.0 instance with its log (loggingOn = true: FMI 3.0 §2.3.1 lets
/// loggingOn = false silence every message, errors too).
struct Fmi3 {
    instance: Fmi3Instance,
    log: Box<Log>,
}

impl Fmi3 {
    fn co_simulation(d: &'static Description, event_mode: bool, early_return: bool) -> Fmi3 {
        Fmi3::co_simulation_logging(d, event_mode, early_return, true)
    }

    /// As [`Fmi3::co_simulation`], with `loggingOn` chosen.
    fn co_simulation_logging(d: &'static Description, event_mode: bool, early_return: bool, logging_on: bool) -> Fmi3 {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let name = CString::new("fmi3 test").unwrap();
        let token = CString::new(d.fmi3.instantiation_token).unwrap();
        let env = &*log as *const Log as *mut c_void;
        let instance = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                0,
                u8::from(logging_on),
                event_mode as u8,
                early_return as u8,
                std::ptr::null(),
                0,
                env,
                Some(record),
                None,
            )
        };
        assert!(!instance.is_null(), "{}: fmi3InstantiateCoSimulation refused", d.model_identifier());
        Fmi3 { instance, log }
    }

    fn model_exchange(d: &'static Description) -> Fmi3 {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let name = CString::new("fmi3 me").unwrap();
        let token = CString::new(d.fmi3.instantiation_token).unwrap();
        let env = &*log as *const Log as *mut c_void;
        let instance = unsafe {
            fmi3InstantiateModelExchange(name.as_ptr(), token.as_ptr(), std::ptr::null(), 0, 1, env, Some(record))
        };
        assert!(!instance.is_null());
        Fmi3 { instance, log }
    }

    fn last_error(&self) -> String {
        let log = self.log.lock().unwrap();
        let (status, message) = log.last().cloned().expect("a message was logged");
        assert_eq!(status, Status::Error);
        message
    }

    fn init(&self) {
        unsafe {
            assert_eq!(fmi3EnterInitializationMode(self.instance, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
            assert_eq!(fmi3ExitInitializationMode(self.instance), Status::Ok, "{:?}", self.log.lock().unwrap().last());
        }
    }

    fn set_f64(&self, vrs: &[u32], values: &[f64]) -> Status {
        unsafe { fmi3SetFloat64(self.instance, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }

    fn get_f64(&self, vrs: &[u32], n: usize) -> Vec<f64> {
        let mut out = vec![f64::NAN; n];
        assert_eq!(unsafe { fmi3GetFloat64(self.instance, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) }, Status::Ok);
        out
    }

    fn step(&self, t: f64, h: f64) -> (bool, bool, f64) {
        let (mut event, mut terminate, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        let status = unsafe { fmi3DoStep(self.instance, t, h, 0, &mut event, &mut terminate, &mut early, &mut last) };
        assert_eq!(status, Status::Ok, "{:?}", self.log.lock().unwrap().last());
        assert_eq!(terminate, 0);
        (early == 1, event == 1, last)
    }
}

impl Drop for Fmi3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.instance) };
    }
}

fn real_vrs(d: &Description, causality: Causality) -> Vec<u32> {
    d.variables
        .all()
        .iter()
        .filter(|v| v.causality == causality && v.value_type == ValueType::Real)
        .map(|v| v.value_reference)
        .collect()
}

/// Sets `controller_type` = digital and the sensor noise on, in both editions
/// (Enumeration: Int64 in FMI 3.0, Integer in FMI 2.0).
fn digital(d: &Description, fmi3: Option<&Fmi3>, fmi2: Option<Fmi2Component>) {
    let Some(controller_type) = d.variables.by_name("controller_type") else { return };
    let vr = controller_type.value_reference;
    if let Some(i) = fmi3 {
        let value: i64 = 2;
        assert_eq!(unsafe { fmi3SetInt64(i.instance, &vr, 1, &value, 1) }, Status::Ok);
    }
    if let Some(c) = fmi2 {
        assert_eq!(unsafe { fmi2SetInteger(c, &vr, 1, &2) }, heli_fmu::fmi2::types::Status::Ok);
    }
}

/// Co-Simulation: 5 s in steps of 0.01 s, every Real output after every step,
/// FMI 3.0 against FMI 2.0, bit for bit, with the start values and digitally.
#[test]
fn co_simulation_matches_fmi2_bit_for_bit() {
    for entry in models::ALL {
        let d = entry.description();
        for scenario in ["start values", "digital"] {
            let fmi3 = Fmi3::co_simulation(d, false, false);
            let logger = Fmi2Logger::new();
            let c = logger.instantiate("fmi2", FMI2_CO_SIMULATION, d.guid, false);
            if scenario == "digital" {
                digital(d, Some(&fmi3), Some(c));
            }
            fmi3.init();
            unsafe {
                fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
                fmi2EnterInitializationMode(c);
                assert_eq!(fmi2ExitInitializationMode(c), heli_fmu::fmi2::types::Status::Ok);
            }
            let outputs = real_vrs(d, Causality::Output);
            // A pilot step on the first input, where there is one, so that something moves.
            let inputs = real_vrs(d, Causality::Input);
            for k in 0..500 {
                let t = k as f64 * 0.01;
                if let Some(&first) = inputs.first() {
                    let value = if k >= 10 { 0.01 } else { 0.0 };
                    assert_eq!(fmi3.set_f64(&[first], &[value]), Status::Ok);
                    unsafe { fmi2SetReal(c, &first, 1, &value) };
                }
                fmi3.step(t, 0.01);
                assert_eq!(unsafe { fmi2DoStep(c, t, 0.01, 1) }, heli_fmu::fmi2::types::Status::Ok);
                let three = fmi3.get_f64(&outputs, outputs.len());
                let mut two = vec![f64::NAN; outputs.len()];
                unsafe { fmi2GetReal(c, outputs.as_ptr(), outputs.len(), two.as_mut_ptr()) };
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&three), bits(&two), "{} {scenario} at t = {}", d.model_identifier(), t + 0.01);
            }
            unsafe { fmi2FreeInstance(c) };
        }
    }
}

/// Model Exchange: at the same times, states and inputs (up to the first
/// time event) both editions give the same derivatives and outputs, bit for bit.
#[test]
fn model_exchange_matches_fmi2_bit_for_bit() {
    for entry in models::ALL.into_iter().filter(|e| e.description().info().model_exchange) {
        let d = entry.description();
        let nx = d.variables.n_continuous_states();
        let fmi3 = Fmi3::model_exchange(d);
        let mut steps = 2000;
        let logger = Fmi2Logger::new();
        let c = logger.instantiate("fmi2", FMI2_MODEL_EXCHANGE, d.guid, false);
        fmi3.init();
        let mut n = 0usize;
        assert_eq!(unsafe { fmi3GetNumberOfContinuousStates(fmi3.instance, &mut n) }, Status::Ok);
        assert_eq!(n, nx);
        unsafe {
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(c);
            fmi2ExitInitializationMode(c);
            let mut flags = [0u8; 5];
            let mut next = 0.0;
            assert_eq!(
                fmi3UpdateDiscreteStates(
                    fmi3.instance,
                    &mut flags[0],
                    &mut flags[1],
                    &mut flags[2],
                    &mut flags[3],
                    &mut flags[4],
                    &mut next
                ),
                Status::Ok
            );
            // Up to the first time event (noise or controller sample), if any.
            if flags[4] == 1 {
                steps = steps.min((next / 1e-3).floor() as usize);
            }
            let mut info = std::mem::zeroed();
            fmi2NewDiscreteStates(c, &mut info);
            assert_eq!(fmi3EnterContinuousTimeMode(fmi3.instance), Status::Ok);
            fmi2EnterContinuousTimeMode(c);
        }
        // A held input on every Real input, so that the states move.
        let inputs = real_vrs(d, Causality::Input);
        let held = vec![0.01; inputs.len()];
        assert_eq!(fmi3.set_f64(&inputs, &held), Status::Ok);
        unsafe { fmi2SetReal(c, inputs.as_ptr(), inputs.len(), held.as_ptr()) };
        let (mut x3, mut dx3, mut x2, mut dx2) = (vec![0.0; nx], vec![0.0; nx], vec![0.0; nx], vec![0.0; nx]);
        unsafe {
            fmi3GetContinuousStates(fmi3.instance, x3.as_mut_ptr(), nx);
            fmi2GetContinuousStates(c, x2.as_mut_ptr(), nx);
        }
        assert!(steps >= 5, "{steps} points before the first event");
        let outputs = real_vrs(d, Causality::Output);
        let mut moved = false;
        for k in 1..=steps.min(200) {
            let t = k as f64 * 1e-3;
            // States on a deterministic spread of points (no integration: the
            // rotor modes would make an explicit loop diverge).
            for (j, xj) in x3.iter_mut().enumerate() {
                *xj = 0.01 * ((k * (j + 1)) as f64).sin();
            }
            x2.copy_from_slice(&x3);
            unsafe {
                assert_eq!(fmi3SetTime(fmi3.instance, t), Status::Ok);
                assert_eq!(fmi3SetContinuousStates(fmi3.instance, x3.as_ptr(), nx), Status::Ok);
                fmi2SetTime(c, t);
                fmi2SetContinuousStates(c, x2.as_ptr(), nx);
                assert_eq!(fmi3GetContinuousStateDerivatives(fmi3.instance, dx3.as_mut_ptr(), nx), Status::Ok);
                fmi2GetDerivatives(c, dx2.as_mut_ptr(), nx);
            }
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&dx3), bits(&dx2), "{} derivatives at t = {t}", d.model_identifier());
            let mut y2 = vec![0.0; outputs.len()];
            unsafe { fmi2GetReal(c, outputs.as_ptr(), outputs.len(), y2.as_mut_ptr()) };
            assert_eq!(bits(&fmi3.get_f64(&outputs, outputs.len())), bits(&y2), "{} outputs", d.model_identifier());
            moved |= dx3.iter().any(|&v| v != 0.0);
        }
        assert!(moved, "{}: the derivatives are not all zero", d.model_identifier());
        unsafe { fmi2FreeInstance(c) };
    }
}

/// `Q` is one FMI 3.0 array of 13: getting it gives the 13 FMI 2.0 scalars,
/// setting it changes the design exactly as setting the scalars does, and a
/// wrong `nValues` or an element's own value reference is refused and
/// changes nothing.
#[test]
fn arrays_are_their_elements() {
    let d = heli_fmu::description::helicopter();
    let q = d.fmi3_variable(d.variables.by_name("Q[1]").unwrap().value_reference).unwrap();
    assert_eq!((q.name.as_str(), q.dimensions.as_slice(), q.elements.len()), ("Q", &[Dimension::Fixed(13)][..], 13));
    let k = d.fmi3_variable(d.variables.by_name("K[1,1]").unwrap().value_reference).unwrap();
    assert_eq!(k.dimensions, vec![Dimension::Fixed(4), Dimension::Fixed(13)]);

    let fmi3 = Fmi3::co_simulation(d, false, false);
    let logger = Fmi2Logger::new();
    let c = logger.instantiate("fmi2", FMI2_CO_SIMULATION, d.guid, false);
    let weights: Vec<f64> = (1..=13).map(|i| 0.5 * i as f64).collect();
    unsafe { fmi3EnterInitializationMode(fmi3.instance, 0, 0.0, 0.0, 0, 0.0) };
    assert_eq!(fmi3.set_f64(&[q.value_reference], &weights), Status::Ok);
    assert_eq!(fmi3.get_f64(&[q.value_reference], 13), weights);
    // Refusals: nValues = 12; the value reference of Q[2].
    assert_eq!(fmi3.set_f64(&[q.value_reference], &weights[..12]), Status::Error);
    assert!(fmi3.last_error().contains("nValues = 12"), "{}", fmi3.last_error());
    assert_eq!(fmi3.set_f64(&[q.elements[1]], &[1.0]), Status::Error);
    assert!(fmi3.last_error().contains("array \"Q\""), "{}", fmi3.last_error());
    assert_eq!(fmi3.get_f64(&[q.value_reference], 13), weights, "a refused call changed nothing");
    unsafe { assert_eq!(fmi3ExitInitializationMode(fmi3.instance), Status::Ok) };

    unsafe {
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(c);
        fmi2SetReal(c, q.elements.as_ptr(), 13, weights.as_ptr());
        fmi2ExitInitializationMode(c);
    }
    let gain3 = fmi3.get_f64(&[k.value_reference], 52);
    let mut gain2 = vec![0.0; 52];
    unsafe { fmi2GetReal(c, k.elements.as_ptr(), 52, gain2.as_mut_ptr()) };
    assert_eq!(gain3, gain2);
    unsafe { fmi2FreeInstance(c) };
}

/// The adjoint derivative is the transpose of the directional derivative,
/// entry by entry, in Model Exchange (state derivatives and outputs by
/// states and inputs).
#[test]
// Indices name the Jacobian entries J[i][j] on both sides of the comparison.
#[allow(clippy::needless_range_loop)]
fn adjoint_is_the_transpose_of_the_directional_derivative() {
    for entry in models::ALL.into_iter().filter(|e| e.description().info().model_exchange) {
        let d = entry.description();
        let fmi3 = Fmi3::model_exchange(d);
        fmi3.init();
        let unknowns: Vec<u32> = d
            .variables
            .all()
            .iter()
            .filter(|v| {
                v.derivative_of.is_some() || (v.causality == Causality::Output && v.value_type == ValueType::Real)
            })
            .map(|v| v.value_reference)
            .collect();
        let states: Vec<u32> = d.variables.continuous_states().iter().map(|v| v.value_reference).collect();
        let knowns: Vec<u32> = states.iter().copied().chain(real_vrs(d, Causality::Input)).collect();
        let (m, n) = (unknowns.len(), knowns.len());
        let mut by_column = vec![vec![0.0; m]; n];
        for (j, column) in by_column.iter_mut().enumerate() {
            let seed: Vec<f64> = (0..n).map(|k| (k == j) as u8 as f64).collect();
            let status = unsafe {
                fmi3GetDirectionalDerivative(
                    fmi3.instance,
                    unknowns.as_ptr(),
                    m,
                    knowns.as_ptr(),
                    n,
                    seed.as_ptr(),
                    n,
                    column.as_mut_ptr(),
                    m,
                )
            };
            assert_eq!(status, Status::Ok, "{:?}", fmi3.log.lock().unwrap().last());
        }
        let mut nonzero = 0;
        for i in 0..m {
            let seed: Vec<f64> = (0..m).map(|k| (k == i) as u8 as f64).collect();
            let mut row = vec![f64::NAN; n];
            let status = unsafe {
                fmi3GetAdjointDerivative(
                    fmi3.instance,
                    unknowns.as_ptr(),
                    m,
                    knowns.as_ptr(),
                    n,
                    seed.as_ptr(),
                    m,
                    row.as_mut_ptr(),
                    n,
                )
            };
            assert_eq!(status, Status::Ok);
            for j in 0..n {
                assert_eq!(row[j].to_bits(), by_column[j][i].to_bits(), "{} J[{i}][{j}]", d.model_identifier());
                nonzero += (row[j] != 0.0) as usize;
            }
        }
        assert!(nonzero > 13, "{}: the Jacobian is not trivial ({nonzero} non-zero entries)", d.model_identifier());
    }
}

/// With early return allowed, a step across a controller sample stops there
/// (and asks for event mode when the importer uses it); without, it does not.
/// Stopping at every sample gives the same outputs as stepping to them.
#[test]
fn early_return_stops_at_the_controller_samples() {
    let d = heli_fmu::description::controller();
    let outputs = real_vrs(d, Causality::Output);
    let free = Fmi3::co_simulation(d, false, false);
    free.init();
    assert_eq!(free.step(0.0, 0.035), (false, false, 0.035));

    let early = Fmi3::co_simulation(d, true, true);
    early.init();
    let mut flags = [0u8; 5];
    let mut next = f64::NAN;
    let update = |i: &Fmi3, flags: &mut [u8; 5], next: &mut f64| unsafe {
        let [a, b, c, e, f] = flags;
        assert_eq!(fmi3UpdateDiscreteStates(i.instance, a, b, c, e, f, next), Status::Ok);
    };
    // eventModeUsed: initialization ends in event mode.
    update(&early, &mut flags, &mut next);
    assert_eq!(unsafe { fmi3EnterStepMode(early.instance) }, Status::Ok);
    let reference = Fmi3::co_simulation(d, false, false);
    reference.init();
    let mut t = 0.0;
    let mut samples = 0;
    while t < 1.0 - 1e-12 {
        let h = (0.035f64).min(1.0 - t);
        let (returned, event, last) = early.step(t, h);
        if returned {
            samples += 1;
            assert!(event, "event mode is used: the sample asks for it");
            assert!(last > t && last < t + h);
            assert_eq!(unsafe { fmi3EnterEventMode(early.instance) }, Status::Ok);
            update(&early, &mut flags, &mut next);
            assert_eq!(flags[4], 1, "the next sample is announced");
            assert!((next - last - 0.01).abs() < 1e-12, "next sample {next} after {last}");
            assert_eq!(unsafe { fmi3EnterStepMode(early.instance) }, Status::Ok);
        }
        reference.step(t, last - t);
        assert_eq!(early.get_f64(&outputs, outputs.len()), reference.get_f64(&outputs, outputs.len()), "t = {last}");
        t = last;
    }
    assert!(samples >= 70, "{samples} early returns in 1 s of 0.035-s steps at 100 Hz");
}

/// Misuse is refused with a message in the FMI 3.0 names: out-of-order
/// calls, the other edition's instance and state, a wrong token.
#[test]
fn refusals_speak_fmi3() {
    let d = heli_fmu::description::helicopter();
    let fmi3 = Fmi3::co_simulation(d, false, false);
    let (mut e, mut t, mut r, mut l) = (0u8, 0u8, 0u8, 0.0);
    assert_eq!(unsafe { fmi3DoStep(fmi3.instance, 0.0, 0.01, 0, &mut e, &mut t, &mut r, &mut l) }, Status::Error);
    let message = fmi3.last_error();
    assert!(
        message.contains("fmi3DoStep is not allowed in state \"instantiated\"") && message.contains("step mode"),
        "{message}"
    );
    assert_eq!(unsafe { fmi3EnterEventMode(fmi3.instance) }, Status::Error);
    assert!(fmi3.last_error().contains("eventModeUsed = false"), "{}", fmi3.last_error());
    assert_eq!(unsafe { fmi3ActivateModelPartition(fmi3.instance, 0, 0.0) }, Status::Error);
    assert!(fmi3.last_error().contains("Scheduled Execution"));
    // The other edition's functions refuse an FMI 3.0 instance.
    assert_eq!(unsafe { fmi2Terminate(fmi3.instance) }, heli_fmu::fmi2::types::Status::Error);
    assert!(fmi3.last_error().contains("made by an fmi3 function"), "{}", fmi3.last_error());
    // A state serialised by FMI 2.0 is refused by FMI 3.0.
    let logger = Fmi2Logger::new();
    let c = logger.instantiate("fmi2", FMI2_CO_SIMULATION, d.guid, false);
    let mut state = std::ptr::null_mut();
    let mut size = 0usize;
    unsafe {
        fmi2GetFMUstate(c, &mut state);
        fmi2SerializedFMUstateSize(c, state, &mut size);
        let mut blob = vec![0u8; size];
        fmi2SerializeFMUstate(c, state, blob.as_mut_ptr().cast(), size);
        let mut slot = std::ptr::null_mut();
        assert_eq!(fmi3DeserializeFMUState(fmi3.instance, blob.as_ptr(), size, &mut slot), Status::Error);
        assert!(slot.is_null());
        fmi2FreeInstance(c);
    }
    // A wrong token: NULL, with the token in the message (loggingOn = true;
    // with loggingOn = false, silently: FMI 3.0 §2.3.1).
    for logging_on in [1, 0] {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let instance = unsafe {
            fmi3InstantiateModelExchange(
                c"x".as_ptr(),
                c"{not-a-token}".as_ptr(),
                std::ptr::null(),
                0,
                logging_on,
                &*log as *const Log as *mut c_void,
                Some(record),
            )
        };
        assert!(instance.is_null());
        let log = log.lock().unwrap();
        match logging_on {
            1 => assert!(log.last().unwrap().1.contains("{not-a-token}")),
            _ => assert!(log.is_empty(), "loggingOn = false, yet {log:?}"),
        }
    }
    // Model Exchange is refused where only Co-Simulation is offered.
    let controller = heli_fmu::description::controller();
    let token = CString::new(controller.fmi3.instantiation_token).unwrap();
    let instance = unsafe {
        fmi3InstantiateModelExchange(c"x".as_ptr(), token.as_ptr(), std::ptr::null(), 0, 0, std::ptr::null_mut(), None)
    };
    assert!(instance.is_null(), "and without a logger nothing crashes");
}

/// FMU states round-trip through serialisation in FMI 3.0 and continue
/// identically.
#[test]
fn serialised_states_continue_identically() {
    let d = heli_fmu::description::helicopter();
    let outputs = real_vrs(d, Causality::Output);
    let a = Fmi3::co_simulation(d, false, false);
    a.init();
    a.step(0.0, 0.5);
    let mut state = std::ptr::null_mut();
    let mut size = 0;
    let blob = unsafe {
        assert_eq!(fmi3GetFMUState(a.instance, &mut state), Status::Ok);
        assert_eq!(fmi3SerializedFMUStateSize(a.instance, state, &mut size), Status::Ok);
        let mut blob = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(a.instance, state, blob.as_mut_ptr(), size), Status::Ok);
        assert_eq!(fmi3FreeFMUState(a.instance, &mut state), Status::Ok);
        blob
    };
    let b = Fmi3::co_simulation(d, false, false);
    let mut restored = std::ptr::null_mut();
    unsafe {
        assert_eq!(fmi3DeserializeFMUState(b.instance, blob.as_ptr(), blob.len(), &mut restored), Status::Ok);
        assert_eq!(fmi3SetFMUState(b.instance, restored), Status::Ok);
    }
    a.step(0.5, 0.5);
    b.step(0.5, 0.5);
    assert_eq!(a.get_f64(&outputs, outputs.len()), b.get_f64(&outputs, outputs.len()));
}

/// Scheduled Execution (HelicopterControllerSE) against the Co-Simulation
/// controller (HelicopterController): one `fmi3ActivateModelPartition` per
/// tick `t_k = k · interval`, after the measured inputs of `t_k` were set,
/// gives bit for bit the commands the Co-Simulation controller applies from
/// `t_k` on the same inputs (set at `t_k`, before its step to `t_{k+1}`): the
/// command computed at `t_{k−1}`. A tick off the grid, skipped or repeated is
/// refused and changes nothing (the next legal tick still matches).
#[test]
fn scheduled_execution_equals_co_simulation_sample_by_sample() {
    let d = heli_fmu::description::controller_se();
    let cs_d = heli_fmu::description::controller();
    let clock = d.fmi3.clock.as_ref().expect("HelicopterControllerSE declares its sample clock");
    let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
    let name = CString::new("fmi3 se").unwrap();
    let token = CString::new(d.fmi3.instantiation_token).unwrap();
    let env = &*log as *const Log as *mut c_void;
    let instance = unsafe {
        fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            1,
            env,
            Some(record),
            None,
            None,
            None,
        )
    };
    assert!(!instance.is_null(), "fmi3InstantiateScheduledExecution refused");
    let scheduled = Fmi3 { instance, log };
    let co_simulation = Fmi3::co_simulation(cs_d, false, false);
    scheduled.init();
    co_simulation.init();
    // The same names in both (measured states and references in, commands out).
    let names = |d: &Description, causality| -> Vec<String> {
        real_vrs(d, causality).iter().map(|&vr| d.variables.by_value_reference(vr).unwrap().name.clone()).collect()
    };
    assert_eq!(names(d, Causality::Input), names(cs_d, Causality::Input));
    assert_eq!(names(d, Causality::Output), names(cs_d, Causality::Output));
    let (inputs, outputs) = (real_vrs(d, Causality::Input), real_vrs(d, Causality::Output));
    let (cs_inputs, cs_outputs) = (real_vrs(cs_d, Causality::Input), real_vrs(cs_d, Causality::Output));
    let h = clock.interval;
    let activate = |t: f64| unsafe { fmi3ActivateModelPartition(scheduled.instance, clock.value_reference, t) };
    let mut moved = false;
    for k in 0..=60 {
        let measured: Vec<f64> = (0..inputs.len()).map(|j| 0.02 * ((k * (j + 3)) as f64).sin()).collect();
        assert_eq!(scheduled.set_f64(&inputs, &measured), Status::Ok);
        assert_eq!(co_simulation.set_f64(&cs_inputs, &measured), Status::Ok);
        let t = k as f64 * h;
        if k % 10 == 5 {
            let before = scheduled.get_f64(&outputs, outputs.len());
            // Off the grid, two ticks ahead, the tick just taken: refused, nothing changed.
            for wrong in [t - 0.3 * h, t + h, t - h] {
                assert_eq!(activate(wrong), Status::Error, "tick at {wrong} s when {t} s is due");
                assert!(!scheduled.last_error().is_empty());
                assert_eq!(scheduled.get_f64(&outputs, outputs.len()), before, "a refused tick changed the commands");
            }
        }
        assert_eq!(activate(t), Status::Ok, "{:?}", scheduled.log.lock().unwrap().last());
        let (a, b) = (scheduled.get_f64(&outputs, outputs.len()), co_simulation.get_f64(&cs_outputs, cs_outputs.len()));
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b), "sample {k} at t = {t} s");
        moved |= a.iter().any(|&c| c != 0.0);
        co_simulation.step(t, h);
    }
    assert!(moved, "the commands moved (the comparison is not between zeros)");
}

/// FMI 3.0 §2.3.1: "If loggingOn = fmi3False, then any logging is disabled
/// and the logMessage callback function must not be called by the FMU";
/// fmi3SetDebugLogging turns categories on again. FMI 2.0 keeps reporting
/// errors with loggingOn = fmi2False (FMI 2.0.5 §2.1.5 leaves the categories
/// of loggingOn to the FMU, and §2.1.3 expects the logger to have been called
/// before fmi2Error).
#[test]
fn logging_off_silences_fmi3_and_not_fmi2_errors() {
    for model in models::ALL {
        let d = model.description();
        let fmu = Fmi3::co_simulation_logging(d, false, false, false);
        let (mut e, mut t, mut r, mut l) = (0u8, 0u8, 0u8, 0.0);
        let mut refused_step = || unsafe { fmi3DoStep(fmu.instance, 0.0, 0.01, 0, &mut e, &mut t, &mut r, &mut l) };
        let logged = || fmu.log.lock().unwrap().clone();
        assert_eq!(refused_step(), Status::Error);
        assert_eq!(
            unsafe { fmi3SetDebugLogging(fmu.instance, 1, 1, [c"noSuchCategory".as_ptr()].as_ptr()) },
            Status::Error
        );
        fmu.init();
        assert_eq!(unsafe { fmi3Reset(fmu.instance) }, Status::Ok);
        assert_eq!(logged(), [], "{}: loggingOn = false, yet messages", d.model_identifier());
        // Errors only: one message per refused call, no events.
        let categories = [c"logStatusError".as_ptr()];
        assert_eq!(unsafe { fmi3SetDebugLogging(fmu.instance, 1, 1, categories.as_ptr()) }, Status::Ok);
        assert_eq!(refused_step(), Status::Error);
        fmu.init();
        let messages = logged();
        assert_eq!(messages.len(), 1, "{}: {messages:?}", d.model_identifier());
        assert_eq!(messages[0].0, Status::Error);
        assert!(messages[0].1.contains("fmi3DoStep"), "{messages:?}");
        // Everything off again (nCategories = 0).
        assert_eq!(unsafe { fmi3SetDebugLogging(fmu.instance, 0, 0, std::ptr::null()) }, Status::Ok);
        fmu.log.lock().unwrap().clear();
        assert_eq!(unsafe { fmi3ExitInitializationMode(fmu.instance) }, Status::Error);
        assert_eq!(logged(), []);

        // FMI 2.0, loggingOn = false: the error still reaches the logger, the events do not.
        let fmi2 = Fmi2Logger::new();
        let c = fmi2.instantiate("fmi2", FMI2_CO_SIMULATION, d.guid, false);
        assert!(!c.is_null());
        unsafe {
            assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), heli_fmu::fmi2::types::Status::Error);
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), heli_fmu::fmi2::types::Status::Ok);
        }
        assert_eq!(fmi2.len(), 1, "{}: {:?}", d.model_identifier(), fmi2.log);
        assert_eq!(fmi2.last().unwrap().1, "logStatusError");
        unsafe { fmi2FreeInstance(c) };
    }
}

/// The `InitialUnknown`s of `d`'s FMI 3.0 description, parsed from its XML
/// text: `(FMI 3.0 value reference, Some(dependencies) or None when the
/// attribute is absent)`.
fn initial_unknowns(d: &Description) -> Vec<(u32, Option<Vec<u32>>)> {
    d.fmi3
        .xml
        .split("<InitialUnknown ")
        .skip(1)
        .map(|element| {
            let element = &element[..element.find("/>").unwrap()];
            let attribute = |name: &str| {
                let start = element.find(&format!("{name}=\""))? + name.len() + 2;
                Some(&element[start..start + element[start..].find('"')?])
            };
            let vr = attribute("valueReference").unwrap().parse().unwrap();
            let dependencies = attribute("dependencies")
                .map(|list| list.split_whitespace().map(|v| v.parse().unwrap()).collect::<Vec<u32>>());
            (vr, dependencies)
        })
        .collect()
}

/// FMI 3.0 Initialization Mode (§2.2.12: the unknowns are the floating-point
/// `InitialUnknown`s; §2.4.8: the knowns are the inputs, the variables with
/// initial = exact and the independent variable), every FMU and interface,
/// every Float64 initial unknown by every known, directional and adjoint:
/// an entry the description declares no dependency for is zero; an output or
/// state derivative by an input is served and equals a central difference
/// through the FMU in Initialization Mode (the input moved, the unknown read
/// back); every other entry (by a parameter or the start time) is refused
/// with the documented message (docs/FMI3.md). A variable outside the lists
/// is refused as unknown or known.
#[test]
fn initialization_mode_derivatives_follow_the_initial_unknowns() {
    for model in models::ALL {
        let d = model.description();
        let interfaces: &[bool] = if d.info().model_exchange { &[false, true] } else { &[false] };
        for &exchange in interfaces {
            let fmu = if exchange { Fmi3::model_exchange(d) } else { Fmi3::co_simulation(d, false, false) };
            assert_eq!(unsafe { fmi3EnterInitializationMode(fmu.instance, 0, 0.0, 0.0, 0, 0.0) }, Status::Ok);
            initial_derivatives(d, &fmu);
        }
    }
}

fn initial_derivatives(d: &'static Description, fmu: &Fmi3) {
    let element = |vr: u32| d.variables.by_value_reference(vr).unwrap();
    let float = |v: &&heli_fmu::description::Fmi3Variable| element(v.value_reference).value_type == ValueType::Real;
    let listed = initial_unknowns(d);
    let unknowns: Vec<_> = d
        .fmi3
        .variables
        .iter()
        .filter(float)
        .filter(|v| listed.iter().any(|(vr, _)| *vr == v.value_reference))
        .collect();
    let knowns: Vec<_> = d
        .fmi3
        .variables
        .iter()
        .filter(float)
        .filter(|v| {
            let e = element(v.value_reference);
            matches!(e.causality, Causality::Input | Causality::Independent)
                || e.initial == Some(heli_fmu::description::Initial::Exact)
        })
        .collect();
    assert!(!unknowns.is_empty() && !knowns.is_empty(), "{}", d.model_identifier());
    let id = d.model_identifier();
    let derivative = |u: &heli_fmu::description::Fmi3Variable, k: &heli_fmu::description::Fmi3Variable| {
        let seed = vec![1.0; k.elements.len()];
        let mut out = vec![f64::NAN; u.elements.len()];
        let status = unsafe {
            fmi3GetDirectionalDerivative(
                fmu.instance,
                &u.value_reference,
                1,
                &k.value_reference,
                1,
                seed.as_ptr(),
                seed.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        let adjoint_seed = vec![1.0; u.elements.len()];
        let mut adjoint = vec![f64::NAN; k.elements.len()];
        let adjoint_status = unsafe {
            fmi3GetAdjointDerivative(
                fmu.instance,
                &u.value_reference,
                1,
                &k.value_reference,
                1,
                adjoint_seed.as_ptr(),
                adjoint_seed.len(),
                adjoint.as_mut_ptr(),
                adjoint.len(),
            )
        };
        assert_eq!(status, adjoint_status, "{id}: {} by {}", u.name, k.name);
        (status, out, adjoint)
    };
    let (mut zero, mut served, mut refused) = (0, 0, 0);
    for u in &unknowns {
        let declared = &listed.iter().find(|(vr, _)| *vr == u.value_reference).unwrap().1;
        let modelled = {
            let e = element(u.value_reference);
            e.causality == Causality::Output || e.derivative_of.is_some()
        };
        for k in &knowns {
            let what = format!("{id}: d {} / d {}", u.name, k.name);
            let (status, out, adjoint) = derivative(u, k);
            let by_input = element(k.value_reference).causality == Causality::Input;
            if declared.as_ref().is_some_and(|list| !list.contains(&k.value_reference)) {
                assert_eq!(status, Status::Ok, "{what}: {:?}", fmu.log.lock().unwrap().last());
                assert!(out.iter().chain(&adjoint).all(|&v| v == 0.0), "{what}: no dependency declared, yet {out:?}");
                zero += 1;
            } else if by_input && modelled {
                assert_eq!(status, Status::Ok, "{what}: {:?}", fmu.log.lock().unwrap().last());
                // A central difference through the FMU (linear: exact up to rounding).
                let step = 1e-2;
                let read = |value: f64| {
                    assert_eq!(fmu.set_f64(&[k.value_reference], &[value]), Status::Ok);
                    fmu.get_f64(&[u.value_reference], u.elements.len())
                };
                let (up, down) = (read(step), read(-step));
                read(0.0);
                for (j, (&a, (&p, &m))) in out.iter().zip(up.iter().zip(&down)).enumerate() {
                    let difference = (p - m) / (2.0 * step);
                    assert!((a - difference).abs() <= 1e-7 * (1.0 + a.abs()), "{what}[{j}]: {a} vs {difference}");
                }
                // The adjoint with seed 1 sums the same column.
                let sum: f64 = out.iter().sum();
                assert!((adjoint[0] - sum).abs() <= 1e-12 * (1.0 + sum.abs()), "{what}: adjoint {adjoint:?} vs {sum}");
                served += 1;
            } else {
                assert_eq!(status, Status::Error, "{what}: accepted");
                let message = fmu.last_error();
                assert!(message.contains("is not provided"), "{what}: {message}");
                refused += 1;
            }
        }
    }
    assert!(zero > 0 && refused > 0, "{id}: zero {zero}, served {served}, refused {refused}");
    // Outside the lists: a parameter as unknown, an output as known (one
    // whose start value is not exact: the state outputs' are, issue 24).
    let parameter = knowns.iter().find(|k| element(k.value_reference).causality == Causality::Parameter).unwrap();
    assert_eq!(derivative(parameter, knowns[0]).0, Status::Error, "{id}: a parameter as unknown");
    assert!(fmu.last_error().contains("InitialUnknowns"), "{}", fmu.last_error());
    // (HelicopterPlant's outputs are all states: it has none.)
    let output = d.fmi3.variables.iter().find(|v| {
        let e = element(v.value_reference);
        e.causality == Causality::Output && e.initial != Some(heli_fmu::description::Initial::Exact)
    });
    if let Some(output) = output {
        assert_eq!(derivative(unknowns[0], output).0, Status::Error, "{id}: an output as known");
        assert!(fmu.last_error().contains("initial = exact"), "{}", fmu.last_error());
    }
}
