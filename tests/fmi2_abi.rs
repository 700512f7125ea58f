//! The exported C ABI, called as an importer would (through the rlib's symbols):
//! call order, NULL pointers, bad values, state save/restore, directional
//! derivatives, logging. Every refused call must return fmi2Error with a logged
//! message and leave the instance usable. The tests that hold for any FMU run
//! over every FMU of the library (`models::ALL`); the others are about
//! `Helicopter.fmu`'s own variables.

mod common;

use common::Logger;
use heli_fmu::description::{helicopter, Causality, Description, ValueType};
use heli_fmu::fmi2::exports::*;
use heli_fmu::models;
use std::ffi::{c_char, c_int, CString};
use std::ptr::{null, null_mut};

struct Fmu {
    description: &'static Description,
    c: Fmi2Component,
    logger: Logger,
}

/// Every FMU of the library.
fn every_fmu() -> impl Iterator<Item = &'static Description> {
    models::ALL.into_iter().map(|m| m.description())
}

impl Fmu {
    fn new() -> Fmu {
        Self::of(helicopter())
    }

    fn of(description: &'static Description) -> Fmu {
        let mut fmu = Self::with_guid(description.guid).expect("instantiate");
        fmu.description = description;
        fmu
    }

    fn with_guid(guid: &str) -> Result<Fmu, Logger> {
        let logger = Logger::new();
        let c = logger.instantiate("test", FMI2_CO_SIMULATION, guid, false);
        if c.is_null() {
            Err(logger)
        } else {
            Ok(Fmu { description: helicopter(), c, logger })
        }
    }

    fn initialized() -> Fmu {
        Self::initialized_of(helicopter())
    }

    fn initialized_of(description: &'static Description) -> Fmu {
        let fmu = Fmu::of(description);
        assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, Status::Ok);
        assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
        assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::Ok);
        fmu
    }

    fn vr(&self, name: &str) -> Fmi2ValueReference {
        let variable = self.description.variables.by_name(name);
        variable.unwrap_or_else(|| panic!("{} has no variable {name}", self.id())).value_reference
    }

    fn id(&self) -> &'static str {
        self.description.model_identifier()
    }

    /// The value references of the Real variables of `causality`.
    fn reals(&self, causality: Causality) -> Vec<Fmi2ValueReference> {
        let all = self.description.variables.all().iter();
        all.filter(|v| v.causality == causality && v.value_type == ValueType::Real).map(|v| v.value_reference).collect()
    }

    /// Every Real input set to `value`.
    fn set_inputs(&self, value: f64) -> Status {
        let inputs = self.reals(Causality::Input);
        let values = vec![value; inputs.len()];
        unsafe { fmi2SetReal(self.c, inputs.as_ptr(), inputs.len(), values.as_ptr()) }
    }

    /// Every Real output, as bits (for bit-exact comparisons).
    fn output_bits(&self) -> Vec<u64> {
        let outputs = self.reals(Causality::Output);
        let mut values = vec![f64::NAN; outputs.len()];
        let status = unsafe { fmi2GetReal(self.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()) };
        assert_eq!(status, Status::Ok, "{}: get the outputs", self.id());
        values.iter().map(|v| v.to_bits()).collect()
    }

    fn set(&self, name: &str, value: f64) -> Status {
        unsafe { fmi2SetReal(self.c, &self.vr(name), 1, &value) }
    }

    fn get(&self, name: &str) -> f64 {
        let mut value = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &self.vr(name), 1, &mut value) }, Status::Ok, "get {name}");
        value
    }

    fn step(&self, t: f64, h: f64) -> Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }

    /// The last error message logged (and asserts there is one).
    fn last_error(&self) -> String {
        let log = self.logger.log.lock().unwrap();
        let (status, category, message) = log.last().expect("a message was logged").clone();
        assert_eq!(status, Status::Error as c_int);
        assert_eq!(category, "logStatusError");
        message
    }

    /// Asserts `status` is fmi2Error with a logged message containing `needle`.
    fn refused(&self, status: Status, needle: &str) {
        assert_eq!(status, Status::Error);
        let message = self.last_error();
        assert!(message.contains(needle), "message {message:?} does not mention {needle:?}");
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

#[test]
fn wrong_guid_and_type_are_refused_with_a_message() {
    let logger = Fmu::with_guid("{00000000-0000-0000-0000-000000000000}").err().expect("wrong GUID accepted");
    assert!(logger.log.lock().unwrap().iter().any(|(_, _, m)| m.contains("GUID")));
    for fmu in every_fmu() {
        let name = CString::new("me").unwrap();
        let guid = CString::new(fmu.guid).unwrap();
        let c = unsafe {
            fmi2Instantiate(name.as_ptr(), FMI2_MODEL_EXCHANGE, guid.as_ptr(), null(), common::callbacks::quiet(), 0, 0)
        };
        assert_eq!(!c.is_null(), fmu.info().model_exchange, "{}: Model Exchange instantiation", fmu.model_identifier());
        unsafe { fmi2FreeInstance(c) };
        let c = unsafe { fmi2Instantiate(name.as_ptr(), 7, guid.as_ptr(), null(), common::callbacks::quiet(), 0, 0) };
        assert!(c.is_null(), "fmuType 7 accepted");
        let c = unsafe {
            fmi2Instantiate(null(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), common::callbacks::quiet(), 0, 0)
        };
        assert!(c.is_null(), "NULL instance name accepted");
        // A NULL resource location is legal (fmusim passes one).
        let c = unsafe {
            fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), common::callbacks::quiet(), 0, 0)
        };
        assert!(!c.is_null());
        unsafe { fmi2FreeInstance(c) };
    }
}

#[test]
fn only_a_missing_struct_or_logger_is_refused() {
    let name = CString::new("callbacks").unwrap();
    for fmu in every_fmu() {
        let guid = CString::new(fmu.guid).unwrap();
        let instantiate = |functions: *const CallbackFunctions| unsafe {
            fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), functions, 0, 1)
        };
        assert!(instantiate(null()).is_null(), "{}: functions = NULL accepted", fmu.model_identifier());
        let logger = Logger::new();
        let complete = &*logger.callbacks;
        let without_logger = CallbackFunctions { logger: None, ..*complete };
        assert!(instantiate(&without_logger).is_null(), "{}: logger = NULL accepted", fmu.model_identifier());
        assert_eq!(logger.len(), 0, "a message reached a logger that was not given");
        // FMI 2.0.5 section 2.1.5: with canNotUseMemoryManagementFunctions = true
        // (declared) allocateMemory and freeMemory are not used and may be NULL;
        // stepFinished may always be NULL (it is in `complete`).
        let cases = [
            ("complete", CallbackFunctions { ..*complete }),
            ("allocateMemory = NULL", CallbackFunctions { allocate_memory: None, ..*complete }),
            ("freeMemory = NULL", CallbackFunctions { free_memory: None, ..*complete }),
            ("both NULL", CallbackFunctions { allocate_memory: None, free_memory: None, ..*complete }),
        ];
        for (what, functions) in cases {
            let c = instantiate(&functions);
            assert!(!c.is_null(), "{}: {what} refused: {:?}", fmu.model_identifier(), logger.last());
            unsafe { fmi2FreeInstance(c) };
        }
    }
}

/// The callbacks fmusim 0.8 passes (issue 24): a logger, allocateMemory =
/// freeMemory = stepFinished = NULL, its own componentEnvironment, and
/// fmuResourceLocation = NULL. Every FMU runs a Co-Simulation (1 s at 10 ms)
/// and, where it offers one, a Model Exchange simulation (forward Euler, as
/// fmusim's Euler solver does) to fmi2Terminate and fmi2FreeInstance, every
/// call fmi2OK; the Model Exchange states end where Co-Simulation's do (the
/// FMU steps exactly), within Euler's error.
#[test]
fn fmusim_callbacks_run_every_fmu_to_the_end() {
    for description in every_fmu() {
        let cs = FmusimRun::new(description, FMI2_CO_SIMULATION);
        cs.start(1.0);
        for k in 0..100 {
            assert_eq!(unsafe { fmi2DoStep(cs.c, k as f64 * 0.01, 0.01, 1) }, Status::Ok, "{}", cs.id());
        }
        cs.finish();
        if !description.info().model_exchange {
            continue;
        }
        let me = FmusimRun::new(description, FMI2_MODEL_EXCHANGE);
        let end = 0.02;
        me.start(end);
        let states = me.euler(end, 1e-6);
        me.finish();
        let reference = FmusimRun::new(description, FMI2_CO_SIMULATION);
        reference.start(end);
        assert_eq!(unsafe { fmi2DoStep(reference.c, 0.0, end, 1) }, Status::Ok);
        let exact = reference.states();
        reference.finish();
        let scale = exact.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(scale > 0.0, "{}: the run moved nothing", me.id());
        for (k, (a, b)) in states.iter().zip(&exact).enumerate() {
            assert!((a - b).abs() <= 1e-3 * scale, "{}: state {k}: Euler {a}, exact {b}", me.id());
        }
    }
}

/// One instance made with fmusim's callbacks.
struct FmusimRun {
    description: &'static Description,
    c: Fmi2Component,
    logger: Logger,
}

impl FmusimRun {
    fn new(description: &'static Description, fmu_type: c_int) -> FmusimRun {
        let mut logger = Logger::new();
        // The logger records into its own environment, as fmusim's does.
        *logger.callbacks =
            CallbackFunctions { allocate_memory: None, free_memory: None, step_finished: None, ..*logger.callbacks };
        let name = CString::new(description.model_identifier()).unwrap();
        let guid = CString::new(description.guid).unwrap();
        let c = unsafe { fmi2Instantiate(name.as_ptr(), fmu_type, guid.as_ptr(), null(), &*logger.callbacks, 0, 0) };
        assert!(!c.is_null(), "{} ({fmu_type}): refused: {:?}", description.model_identifier(), logger.last());
        FmusimRun { description, c, logger }
    }

    fn id(&self) -> String {
        format!("{} {:?}", self.description.model_identifier(), self.logger.last())
    }

    /// SetupExperiment(0, stop), a command that moves the states, initialization.
    fn start(&self, stop: f64) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 1, stop), Status::Ok, "{}", self.id());
            assert_eq!(fmi2EnterInitializationMode(self.c), Status::Ok, "{}", self.id());
            let command = ["u_ref", "delta_col", "u", "altitude"]
                .into_iter()
                .find_map(|name| self.description.variables.by_name(name).filter(|v| v.causality == Causality::Input));
            if let Some(input) = command {
                assert_eq!(fmi2SetReal(self.c, &input.value_reference, 1, &0.05), Status::Ok, "{}", self.id());
            }
            assert_eq!(fmi2ExitInitializationMode(self.c), Status::Ok, "{}", self.id());
        }
    }

    fn states(&self) -> Vec<f64> {
        let names = ["u", "v", "p", "q", "phi", "theta", "a", "b", "w", "r", "r_fb", "c", "d"];
        let vrs: Vec<u32> =
            names.iter().map(|n| self.description.variables.by_name(n).unwrap().value_reference).collect();
        let mut x = vec![f64::NAN; vrs.len()];
        assert_eq!(unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr()) }, Status::Ok);
        x
    }

    /// The event iteration of fmusim's Model Exchange loop.
    fn event_iteration(&self) -> Option<f64> {
        let mut info = EventInfo {
            new_discrete_states_needed: FMI2_TRUE,
            terminate_simulation: FMI2_FALSE,
            nominals_of_continuous_states_changed: FMI2_FALSE,
            values_of_continuous_states_changed: FMI2_FALSE,
            next_event_time_defined: FMI2_FALSE,
            next_event_time: 0.0,
        };
        while info.new_discrete_states_needed != FMI2_FALSE {
            assert_eq!(unsafe { fmi2NewDiscreteStates(self.c, &mut info) }, Status::Ok, "{}", self.id());
            assert_eq!(info.terminate_simulation, FMI2_FALSE);
        }
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(self.c) }, Status::Ok, "{}", self.id());
        (info.next_event_time_defined != FMI2_FALSE).then_some(info.next_event_time)
    }

    /// Forward Euler from 0 to `end` with step `h`, entering event mode at each time event.
    fn euler(&self, end: f64, h: f64) -> Vec<f64> {
        let nx = self.description.variables.n_continuous_states();
        let (mut x, mut dx) = (vec![0.0; nx], vec![0.0; nx]);
        let mut next_event = self.event_iteration();
        let steps = (end / h).round() as usize;
        for k in 1..=steps {
            unsafe {
                assert_eq!(fmi2GetContinuousStates(self.c, x.as_mut_ptr(), nx), Status::Ok);
                assert_eq!(fmi2GetDerivatives(self.c, dx.as_mut_ptr(), nx), Status::Ok, "{}", self.id());
                let t = k as f64 * h;
                x.iter_mut().zip(&dx).for_each(|(x, dx)| *x += h * dx);
                assert_eq!(fmi2SetTime(self.c, t), Status::Ok, "{}", self.id());
                assert_eq!(fmi2SetContinuousStates(self.c, x.as_ptr(), nx), Status::Ok, "{}", self.id());
                let (mut enter, mut stop) = (FMI2_TRUE, FMI2_TRUE);
                assert_eq!(fmi2CompletedIntegratorStep(self.c, 1, &mut enter, &mut stop), Status::Ok);
                assert_eq!((enter, stop), (FMI2_FALSE, FMI2_FALSE));
                if next_event.is_some_and(|e| t >= e - 1e-12) {
                    assert_eq!(fmi2EnterEventMode(self.c), Status::Ok, "{}", self.id());
                    next_event = self.event_iteration();
                }
            }
        }
        self.states()
    }

    fn finish(&self) {
        assert_eq!(unsafe { fmi2Terminate(self.c) }, Status::Ok, "{}", self.id());
    }
}

impl Drop for FmusimRun {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

#[test]
fn calls_out_of_order_are_refused_and_the_instance_survives() {
    for description in every_fmu() {
        calls_out_of_order(Fmu::of(description));
    }
}

fn calls_out_of_order(fmu: Fmu) {
    let output = fmu.reals(Causality::Output)[0];
    fmu.refused(fmu.step(0.0, 0.01), "not allowed in state \"instantiated\"");
    let mut value = 0.0;
    fmu.refused(unsafe { fmi2GetReal(fmu.c, &output, 1, &mut value) }, "fmi2GetReal");
    fmu.refused(unsafe { fmi2ExitInitializationMode(fmu.c) }, "fmi2ExitInitializationMode");
    fmu.refused(unsafe { fmi2Terminate(fmu.c) }, "fmi2Terminate");
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
    fmu.refused(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, "fmi2SetupExperiment");
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::Ok);
    assert_eq!(fmu.step(0.0, 0.01), Status::Ok);
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, Status::Ok);
    fmu.refused(fmu.step(0.01, 0.01), "terminated");
    assert!(fmu.get("time") > 0.0);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::Ok);
    assert_eq!(fmu.get("time"), 0.0);
}

#[test]
fn null_pointers_and_unknown_references_are_refused() {
    for description in every_fmu() {
        null_pointers_and_unknown_references(Fmu::initialized_of(description));
    }
}

fn null_pointers_and_unknown_references(fmu: Fmu) {
    let u = fmu.reals(Causality::Output)[0];
    let mut value = 0.0;
    fmu.refused(unsafe { fmi2GetReal(fmu.c, null(), 1, &mut value) }, "vr is NULL");
    fmu.refused(unsafe { fmi2GetReal(fmu.c, &u, 1, null_mut()) }, "value is NULL");
    fmu.refused(unsafe { fmi2SetBoolean(fmu.c, null(), 2, null()) }, "NULL");
    fmu.refused(unsafe { fmi2GetInteger(fmu.c, &100_000, 1, &mut 0) }, "unknown value reference 100000");
    fmu.refused(unsafe { fmi2GetInteger(fmu.c, &u, 1, &mut 0) }, "not a Integer variable");
    fmu.refused(unsafe { fmi2GetString(fmu.c, &u, 1, &mut null()) }, "not a String variable");
    // nvr = 0 with NULL arrays is legal.
    assert_eq!(unsafe { fmi2GetReal(fmu.c, null(), 0, null_mut()) }, Status::Ok);
    assert_eq!(unsafe { fmi2SetString(fmu.c, null(), 0, null()) }, Status::Ok);
    let strings = [null::<c_char>()];
    fmu.refused(unsafe { fmi2SetString(fmu.c, &u, 1, strings.as_ptr()) }, "a string value is NULL");
    let text = c"x";
    fmu.refused(unsafe { fmi2SetString(fmu.c, &u, 1, [text.as_ptr()].as_ptr()) }, "not a String variable");
    fmu.refused(unsafe { fmi2GetFMUstate(fmu.c, null_mut()) }, "FMUstate");
    fmu.refused(unsafe { fmi2FreeFMUstate(fmu.c, null_mut()) }, "FMUstate");
    fmu.refused(unsafe { fmi2SerializedFMUstateSize(fmu.c, null_mut(), &mut 0) }, "FMU state");
    fmu.refused(unsafe { fmi2GetRealStatus(fmu.c, FMI2_LAST_SUCCESSFUL_TIME, null_mut()) }, "value");
    fmu.refused(unsafe { fmi2GetDirectionalDerivative(fmu.c, null(), 1, null(), 1, null(), null_mut()) }, "NULL");
    // NULL components are refused without a crash (nothing to log to).
    assert_eq!(unsafe { fmi2DoStep(null_mut(), 0.0, 0.01, 0) }, Status::Error);
    assert_eq!(unsafe { fmi2GetReal(null_mut(), &u, 1, &mut value) }, Status::Error);
    unsafe { fmi2FreeInstance(null_mut()) };
    assert_eq!(fmu.step(0.0, 0.01), Status::Ok, "the instance must stay usable");
}

#[test]
fn bad_values_are_refused_and_change_nothing() {
    let fmu = Fmu::new();
    fmu.refused(fmu.set("Q[3]", -1.0), "Q[3]");
    fmu.refused(fmu.set("R[2]", 0.0), "R[2]");
    fmu.refused(fmu.set("noise_period", 0.0), "noise_period");
    fmu.refused(fmu.set("noise_std[1]", f64::NAN), "finite");
    fmu.refused(unsafe { fmi2SetInteger(fmu.c, &fmu.vr("flight_condition"), 1, &7) }, "flight_condition = 7");
    // A refused batch applies nothing: Q[1] keeps its start value.
    let q1 = 9e8;
    let vrs = [fmu.vr("Q[1]"), fmu.vr("Q[2]")];
    fmu.refused(unsafe { fmi2SetReal(fmu.c, vrs.as_ptr(), 2, [1.0, -1.0].as_ptr()) }, "Q[2]");
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
    assert_eq!(fmu.get("Q[1]"), q1);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::Ok);
    fmu.refused(fmu.set("Q[1]", 1.0), "fixed parameter");
    fmu.refused(fmu.set("u", 1.0), "an output");
    fmu.refused(fmu.set("K[1,1]", 1.0), "calculated parameter");
    fmu.refused(fmu.set("u_ref", f64::INFINITY), "finite");
    for h in [0.0, -0.01, f64::NAN, f64::INFINITY, -f64::INFINITY] {
        fmu.refused(fmu.step(0.0, h), "communicationStepSize");
    }
    for t in [f64::NAN, f64::INFINITY, 0.5] {
        fmu.refused(fmu.step(t, 0.01), "currentCommunicationPoint");
    }
    // Rounded communication points are accepted.
    assert_eq!(fmu.step(0.0, 0.01), Status::Ok);
    assert_eq!(fmu.step(0.010000000000000002, 0.009999999999999998), Status::Ok);
    // A subnormal step that cannot advance the time in double precision.
    fmu.refused(fmu.step(0.02, 1e-320), "does not advance");
    assert_eq!(fmu.get("time"), 0.02);
    // A huge closed-loop step is exact too (the stable loop settles).
    assert_eq!(fmu.step(0.02, 1e6), Status::Ok);
}

#[test]
fn a_huge_open_loop_step_is_refused() {
    let fmu = Fmu::new();
    assert_eq!(unsafe { fmi2SetBoolean(fmu.c, &fmu.vr("controller_enabled"), 1, &FMI2_FALSE) }, Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
    assert_eq!(fmu.set("pilot_col", 0.05), Status::Ok);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::Ok);
    fmu.refused(fmu.step(0.0, 1e300), "overflow");
    assert_eq!(fmu.step(0.0, 0.01), Status::Ok);
}

#[test]
fn fmu_state_round_trips_and_foreign_bytes_are_refused() {
    for description in every_fmu() {
        fmu_state_round_trips(description);
    }
}

fn fmu_state_round_trips(description: &'static Description) {
    let fmu = Fmu::of(description);
    for k in 1..=13 {
        if description.variables.by_name(&format!("noise_std[{k}]")).is_some() {
            assert_eq!(fmu.set(&format!("noise_std[{k}]"), 0.01), Status::Ok);
        }
    }
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::Ok);
    assert_eq!(fmu.set_inputs(0.05), Status::Ok);
    let h = 0.01;
    for n in 0..50 {
        assert_eq!(fmu.step(n as f64 * h, h), Status::Ok);
    }
    let mut state: Fmi2FmuState = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, Status::Ok);
    let first_state_address = state;
    let run = |fmu: &Fmu| -> Vec<Vec<u64>> {
        (50..150)
            .map(|n| {
                assert_eq!(fmu.step(n as f64 * h, h), Status::Ok);
                fmu.output_bits()
            })
            .collect()
    };
    let first = run(&fmu);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, Status::Ok);
    assert_eq!(first, run(&fmu), "rollback is not bit-identical");

    let mut size = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(fmu.c, state, &mut size) }, Status::Ok);
    let mut blob = vec![0 as Fmi2Byte; size];
    fmu.refused(unsafe { fmi2SerializeFMUstate(fmu.c, state, blob.as_mut_ptr(), size - 1) }, "too small");
    assert_eq!(unsafe { fmi2SerializeFMUstate(fmu.c, state, blob.as_mut_ptr(), size) }, Status::Ok);

    // Into a fresh instance (default parameters, never initialized).
    let fresh = Fmu::of(description);
    let mut restored: Fmi2FmuState = null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(fresh.c, blob.as_ptr(), size, &mut restored) }, Status::Ok);
    assert_eq!(unsafe { fmi2SetFMUstate(fresh.c, restored) }, Status::Ok);
    assert_eq!(first, run(&fresh), "deserialized state does not continue bit for bit");

    // Random bytes of exactly the right size, truncated and corrupted blobs.
    let mut junk = vec![0 as Fmi2Byte; size];
    let mut seed = 0x1234_5678_u32;
    for byte in junk.iter_mut() {
        seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12_345);
        *byte = (seed >> 16) as Fmi2Byte;
    }
    let mut bad: Fmi2FmuState = null_mut();
    fresh.refused(
        unsafe { fmi2DeSerializeFMUstate(fresh.c, junk.as_ptr(), size, &mut bad) },
        "not a serialized state of this FMU",
    );
    assert!(bad.is_null());
    fresh.refused(unsafe { fmi2DeSerializeFMUstate(fresh.c, blob.as_ptr(), size - 3, &mut bad) }, "serialized state");
    let mut corrupt = blob.clone();
    corrupt[size / 2] ^= 1;
    fresh.refused(unsafe { fmi2DeSerializeFMUstate(fresh.c, corrupt.as_ptr(), size, &mut bad) }, "corrupt");
    fresh.refused(unsafe { fmi2SetFMUstate(fresh.c, null_mut()) }, "FMU state");

    // States belong to their instance: another one refuses them.
    fmu.refused(unsafe { fmi2SetFMUstate(fmu.c, restored) }, "not a live FMU state of this instance");
    fmu.refused(unsafe { fmi2FreeFMUstate(fmu.c, &mut restored) }, "not a live FMU state of this instance");
    // An uninitialised handle is never dereferenced.
    let mut garbage = 0xdead_beef_usize as Fmi2FmuState;
    fmu.refused(unsafe { fmi2GetFMUstate(fmu.c, &mut garbage) }, "must be NULL or a state of this instance");
    for (owner, s) in [(&fmu, &mut state), (&fresh, &mut restored)] {
        assert_eq!(unsafe { fmi2FreeFMUstate(owner.c, s) }, Status::Ok);
        assert!(s.is_null());
    }
    // A freed state is refused.
    fmu.refused(unsafe { fmi2SetFMUstate(fmu.c, first_state_address) }, "not a live FMU state");
    // Freeing a NULL state is a no-op.
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut state) }, Status::Ok);
}

#[test]
fn directional_derivatives_match_finite_differences() {
    let fmu = Fmu::initialized();
    assert_eq!(fmu.set("u_ref", 5.0), Status::Ok);
    assert_eq!(fmu.step(0.0, 0.5), Status::Ok);
    let unknowns: Vec<u32> =
        ["delta_lat", "delta_lon", "delta_ped", "delta_col", "u", "w"].iter().map(|n| fmu.vr(n)).collect();
    for known in ["u_ref", "v_ref", "w_ref", "r_ref", "theta_ref", "pilot_col"] {
        let mut derivative = vec![0.0; unknowns.len()];
        let status = unsafe {
            fmi2GetDirectionalDerivative(
                fmu.c,
                unknowns.as_ptr(),
                unknowns.len(),
                &fmu.vr(known),
                1,
                &1.0,
                derivative.as_mut_ptr(),
            )
        };
        assert_eq!(status, Status::Ok);
        // Central difference through the FMU: the outputs at the same time, the
        // known input moved by ±d.
        let base = fmu.get(known);
        let d = 1e-3;
        let outputs = |value: f64| -> Vec<f64> {
            assert_eq!(fmu.set(known, value), Status::Ok);
            let mut out = vec![0.0; unknowns.len()];
            assert_eq!(unsafe { fmi2GetReal(fmu.c, unknowns.as_ptr(), unknowns.len(), out.as_mut_ptr()) }, Status::Ok);
            out
        };
        let (plus, minus) = (outputs(base + d), outputs(base - d));
        assert_eq!(fmu.set(known, base), Status::Ok);
        for (k, &exact) in derivative.iter().enumerate() {
            let difference = (plus[k] - minus[k]) / (2.0 * d);
            let scale = exact.abs().max(1.0);
            assert!(
                (difference - exact).abs() < 1e-6 * scale,
                "d {} / d {known}: exact {exact}, finite difference {difference}",
                unknowns[k]
            );
        }
    }
    // Against the analytic matrices: under the feedforward law,
    // d delta / d u_ref = d_ss + K x_ss per unit command (independent of time).
    let mut derivative = [0.0];
    let status = unsafe {
        fmi2GetDirectionalDerivative(fmu.c, &fmu.vr("delta_col"), 1, &fmu.vr("u_ref"), 1, &1.0, derivative.as_mut_ptr())
    };
    assert_eq!(status, Status::Ok);
    let sim = heli_fmu::sim::Simulation::new(heli_fmu::sim::Config::default(), 0.0).unwrap();
    let unit = sim.steady_state_map().equilibrium(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let analytic = (unit.delta + sim.gain() * unit.x)[3];
    assert!((derivative[0] - analytic).abs() <= 1e-12 * analytic.abs().max(1.0), "{} vs {analytic}", derivative[0]);
    // States are outputs, not knowns.
    fmu.refused(
        unsafe {
            fmi2GetDirectionalDerivative(
                fmu.c,
                &fmu.vr("delta_lon"),
                1,
                &fmu.vr("theta"),
                1,
                &1.0,
                derivative.as_mut_ptr(),
            )
        },
        "knowns must be inputs",
    );
    fmu.refused(
        unsafe {
            fmi2GetDirectionalDerivative(fmu.c, &fmu.vr("u_ref"), 1, &fmu.vr("u"), 1, &1.0, derivative.as_mut_ptr())
        },
        "unknowns must be outputs",
    );
}

#[test]
fn debug_logging_honours_categories() {
    for description in every_fmu() {
        debug_logging(Fmu::of(description));
    }
}

fn debug_logging(fmu: Fmu) {
    let categories = [CString::new("logEvents").unwrap()];
    let pointers: Vec<*const c_char> = categories.iter().map(|c| c.as_ptr()).collect();
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, pointers.as_ptr()) }, Status::Ok);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
    assert!(
        fmu.logger.log.lock().unwrap().iter().any(|(s, c, _)| *s == 0 && c == "logEvents"),
        "logEvents not delivered"
    );
    // Switch everything off: even errors are not reported any more.
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, 0, 0, null()) }, Status::Ok);
    let before = fmu.logger.log.lock().unwrap().len();
    assert_eq!(fmu.step(0.0, 0.01), Status::Error);
    assert_eq!(fmu.logger.log.lock().unwrap().len(), before);
    // An unknown category is refused (and, errors being on again, reported).
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, 1, 0, null()) }, Status::Ok);
    let unknown = [CString::new("logNoSuchThing").unwrap()];
    let pointers: Vec<*const c_char> = unknown.iter().map(|c| c.as_ptr()).collect();
    fmu.refused(unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, pointers.as_ptr()) }, "logNoSuchThing");
}

#[test]
fn status_queries_answer_truthfully() {
    for description in every_fmu() {
        status_queries(Fmu::initialized_of(description));
    }
}

fn status_queries(fmu: Fmu) {
    assert_eq!(fmu.step(0.0, 0.25), Status::Ok);
    let mut time = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, FMI2_LAST_SUCCESSFUL_TIME, &mut time) }, Status::Ok);
    assert_eq!(time, 0.25);
    let mut terminated = FMI2_TRUE;
    assert_eq!(unsafe { fmi2GetBooleanStatus(fmu.c, FMI2_TERMINATED, &mut terminated) }, Status::Ok);
    assert_eq!(terminated, FMI2_FALSE);
    let mut status = Status::Ok;
    assert_eq!(unsafe { fmi2GetStatus(fmu.c, FMI2_DO_STEP_STATUS, &mut status) }, Status::Discard);
    fmu.refused(unsafe { fmi2CancelStep(fmu.c) }, "no step is in progress");
    fmu.refused(unsafe { fmi2GetDerivatives(fmu.c, null_mut(), 0) }, "Model Exchange");
}

#[test]
fn instances_on_threads_match_the_serial_run() {
    // Two instances of every FMU, each with its own inputs, on 8 threads.
    let runs: Vec<(&'static Description, f64)> = every_fmu().flat_map(|d| [(d, 0.01), (d, 0.02)]).collect();
    let run = |(description, input): (&'static Description, f64)| -> Vec<Vec<u64>> {
        let fmu = Fmu::initialized_of(description);
        assert_eq!(fmu.set_inputs(input), Status::Ok);
        (0..300)
            .map(|n| {
                assert_eq!(fmu.step(n as f64 * 0.01, 0.01), Status::Ok);
                fmu.output_bits()
            })
            .collect()
    };
    let serial: Vec<Vec<Vec<u64>>> = runs.iter().map(|&r| run(r)).collect();
    let threads: Vec<_> = runs.iter().map(|&r| std::thread::spawn(move || run(r))).collect();
    let parallel: Vec<Vec<Vec<u64>>> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    assert_eq!(serial, parallel);
}

#[test]
fn start_values_come_from_the_table() {
    for description in every_fmu() {
        let checked = start_values(Fmu::of(description));
        if description.model_identifier() == "Helicopter" {
            // 4 enumerations/boolean + 13 Q + 4 R + seed + 13 sigma + period + 10 inputs, then the digital
            // controller's 4 + 4 delta_max + weights + 13 x_max, and 3 gust inputs; then the 44 scales of
            // the flown plant and the 44 of the design model (issue 18); the 13 initial states (the state
            // outputs' start values, issue 24).
            assert_eq!(checked, 46 + 22 + 3 + 2 * 44 + 13);
        }
    }
}

/// Reads every start value back in initialization mode; returns how many.
fn start_values(fmu: Fmu) -> usize {
    use heli_fmu::description::Start;
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
    let mut checked = 0;
    for variable in fmu.description.variables.all() {
        let vr = variable.value_reference;
        match variable.start {
            Some(Start::Real(start)) => assert_eq!(fmu.get(&variable.name), start, "{}: {}", fmu.id(), variable.name),
            Some(Start::Integer(start)) => {
                let mut value = 0;
                assert_eq!(unsafe { fmi2GetInteger(fmu.c, &vr, 1, &mut value) }, Status::Ok);
                assert_eq!(value, start, "{}", variable.name);
            }
            Some(Start::Boolean(start)) => {
                let mut value = -1;
                assert_eq!(unsafe { fmi2GetBoolean(fmu.c, &vr, 1, &mut value) }, Status::Ok);
                assert_eq!(value != 0, start, "{}", variable.name);
            }
            None => continue,
            Some(other) => panic!("{}: these FMUs have no start {other:?}", variable.name),
        }
        checked += 1;
    }
    checked
}

/// Runs `f` on its own thread and fails the test if it takes longer than
/// `limit` (a hang must fail, not stall the test command).
fn within<T: Send + 'static>(limit: std::time::Duration, what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(limit).unwrap_or_else(|_| panic!("{what} did not return within {limit:?}"))
}

/// Issue 9: `fmi2DoStep` answers at once for any `h` — the exact result where
/// one exists (a stable loop settles), else fmi2Error with nothing changed.
#[test]
fn huge_steps_return_at_once_with_the_exact_result_or_an_error() {
    let outputs = ["u", "v", "w", "theta", "delta_lon"];
    for controller in [true, false] {
        for noisy in [false, true] {
            for start in [0.0, 0.094, 1.5] {
                for h in [f64::MAX, 1e300, 1e30] {
                    let what = format!("controller {controller}, noise {noisy}, t = {start}, h = {h:e}");
                    let case = what.clone();
                    let (status, before, after, message, next) =
                        within(std::time::Duration::from_secs(5), &what, move || {
                            let fmu = Fmu::new();
                            let on = if controller { FMI2_TRUE } else { FMI2_FALSE };
                            assert_eq!(
                                unsafe { fmi2SetBoolean(fmu.c, &fmu.vr("controller_enabled"), 1, &on) },
                                Status::Ok
                            );
                            if noisy {
                                assert_eq!(fmu.set("noise_std[1]", 0.1), Status::Ok);
                            }
                            assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, Status::Ok);
                            assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
                            assert_eq!(fmu.set("u_ref", 10.0), Status::Ok);
                            assert_eq!(fmu.set("pilot_col", if controller { 0.0 } else { 0.01 }), Status::Ok);
                            assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::Ok);
                            if start > 0.0 {
                                assert_eq!(fmu.step(0.0, start), Status::Ok, "{case}");
                            }
                            let read = |fmu: &Fmu| outputs.map(|name| fmu.get(name));
                            let before = (read(&fmu), fmu.get("time"));
                            let status = fmu.step(start, h);
                            let message = if status == Status::Ok { String::new() } else { fmu.last_error() };
                            let after = (read(&fmu), fmu.get("time"));
                            // A refused step leaves an instance that steps on normally (after an
                            // accepted one the time is ~1e308, where 0.01 no longer advances it).
                            let next = if status == Status::Ok { Status::Ok } else { fmu.step(after.1, 0.01) };
                            (status, before, after, message, next)
                        });
                    assert_eq!(next, Status::Ok, "{what}: the instance is unusable after the huge step ({message})");
                    match status {
                        Status::Ok => {
                            // Only the closed loop without noise has a finite exact answer:
                            // it has settled on the feedforward equilibrium, u = u_ref.
                            assert!(controller && !noisy, "{what}: a step that cannot be exact was accepted");
                            // (1e-6 ft/s: the rounding of −F⁻¹Γe for this stiff loop, as after a 60 s run.)
                            assert!((after.0[0] - 10.0).abs() < 1e-6, "{what}: u = {} after settling", after.0[0]);
                            assert!(after.0[1].abs() < 1e-6 && after.0[2].abs() < 1e-6, "{what}: {:?}", after.0);
                            assert_eq!(after.1, start + h, "{what}: time");
                        }
                        Status::Error => {
                            assert!(!controller || noisy, "{what}: refused: {message}");
                            assert_eq!(before.0.map(f64::to_bits), after.0.map(f64::to_bits), "{what}: changed");
                            assert_eq!(before.1, after.1, "{what}: time changed");
                            let expected = if noisy && controller { "noise samples" } else { "overflow" };
                            assert!(message.contains(expected), "{what}: message {message:?}");
                        }
                        other => panic!("{what}: status {other:?}"),
                    }
                }
            }
        }
    }
}

/// A step whose end `t + h` overflows to infinity is refused with a message.
#[test]
fn a_step_past_the_largest_time_is_refused() {
    let fmu = Fmu::initialized();
    assert_eq!(fmu.step(0.0, f64::MAX), Status::Ok);
    assert_eq!(fmu.get("time"), f64::MAX);
    fmu.refused(fmu.step(f64::MAX, f64::MAX), "not representable");
    assert_eq!(fmu.get("time"), f64::MAX);
}

/// With `stopTimeDefined`, a step may end at `stopTime` (also up to the rounding of
/// a sum of steps) but not after it; a refused step changes nothing (FMI 2.0 §2.1.6).
#[test]
fn steps_end_at_the_stop_time_and_not_after() {
    for description in every_fmu() {
        let fmu = Fmu::of(description);
        unsafe {
            assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 1, 0.3), Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(fmu.c), Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(fmu.c), Status::Ok);
        }
        // 0.1 + 0.1 + 0.1 = 0.30000000000000004: the same instant as stopTime.
        let mut t = 0.0;
        for _ in 0..3 {
            assert_eq!(fmu.step(t, 0.1), Status::Ok, "{}: step from {t}", fmu.id());
            t += 0.1;
        }
        let before = fmu.output_bits();
        fmu.refused(fmu.step(t, 0.01), "after stopTime");
        assert_eq!(fmu.output_bits(), before, "{}: a refused step changed the outputs", fmu.id());
        assert_eq!(fmu.get("time"), t, "{}", fmu.id());
        // A step that would end past stopTime from before it is refused too.
        let fmu = Fmu::of(description);
        unsafe {
            assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 1, 0.3), Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(fmu.c), Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(fmu.c), Status::Ok);
        }
        fmu.refused(fmu.step(0.0, 0.5), "after stopTime");
        assert_eq!(fmu.get("time"), 0.0, "{}", fmu.id());
    }
}

/// FMI 2.0 section 2.1.5: an instance name needs a character that is not white space.
#[test]
fn blank_instance_names_are_refused() {
    for (blank, fmu) in ["", " ", "   ", "\t\n"].into_iter().flat_map(|b| every_fmu().map(move |f| (b, f))) {
        let logger = Logger::new();
        let c = logger.instantiate(blank, FMI2_CO_SIMULATION, fmu.guid, false);
        assert!(c.is_null(), "instance name {blank:?} accepted");
        let log = logger.log.lock().unwrap();
        assert!(log.iter().any(|(s, _, m)| *s == Status::Error as c_int && m.contains("blank")), "{log:?}");
    }
}

/// A state saved before initialization (instantiated, and in initialization
/// mode) of every FMU serialises, restores in a fresh instance, and carries its
/// parameters: read back after the restore.
#[test]
fn states_saved_before_initialization_round_trip() {
    use heli_fmu::description::Start;
    for description in every_fmu() {
        for enter_initialization in [false, true] {
            let fmu = Fmu::of(description);
            // The first parameter moved off its start value, so the restore must carry it.
            let parameter = description.variables.all().iter().find(|v| v.causality == Causality::Parameter).unwrap();
            let vr = parameter.value_reference;
            let moved = match parameter.start {
                Some(Start::Real(x)) => Start::Real(if x == 0.0 { 0.5 } else { x * 0.5 }),
                Some(Start::Integer(n)) => Start::Integer(match parameter.value_type {
                    ValueType::Enumeration(ty) => ty.items.iter().map(|i| i.value).find(|&v| v != n).unwrap(),
                    _ if parameter.max == Some(f64::from(n)) => n - 1,
                    _ => n + 1,
                }),
                Some(Start::Boolean(b)) => Start::Boolean(!b),
                None => panic!("{} has no start", parameter.name),
                Some(other) => panic!("{}: these FMUs have no start {other:?}", parameter.name),
            };
            let status = match moved {
                Start::Real(x) => unsafe { fmi2SetReal(fmu.c, &vr, 1, &x) },
                Start::Integer(n) => unsafe { fmi2SetInteger(fmu.c, &vr, 1, &n) },
                Start::Boolean(b) => unsafe { fmi2SetBoolean(fmu.c, &vr, 1, &(b as i32)) },
                other => panic!("these FMUs have no start {other:?}"),
            };
            assert_eq!(status, Status::Ok, "{}: {}", fmu.id(), parameter.name);
            assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 1.5, 0, 0.0) }, Status::Ok);
            if enter_initialization {
                assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
            }
            let mut state: Fmi2FmuState = null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, Status::Ok);
            let mut size = 0;
            assert_eq!(unsafe { fmi2SerializedFMUstateSize(fmu.c, state, &mut size) }, Status::Ok);
            let mut blob = vec![0 as Fmi2Byte; size];
            assert_eq!(unsafe { fmi2SerializeFMUstate(fmu.c, state, blob.as_mut_ptr(), size) }, Status::Ok);
            let fresh = Fmu::of(description);
            let mut restored: Fmi2FmuState = null_mut();
            let status = unsafe { fmi2DeSerializeFMUstate(fresh.c, blob.as_ptr(), size, &mut restored) };
            assert_eq!(status, Status::Ok, "{}: {:?}", fresh.id(), fresh.logger.log.lock().unwrap().last());
            assert_eq!(unsafe { fmi2SetFMUstate(fresh.c, restored) }, Status::Ok);
            if !enter_initialization {
                assert_eq!(unsafe { fmi2EnterInitializationMode(fresh.c) }, Status::Ok);
            }
            let read = match moved {
                Start::Real(_) => Start::Real(fresh.get(&parameter.name)),
                Start::Integer(_) => {
                    let mut n = 0;
                    assert_eq!(unsafe { fmi2GetInteger(fresh.c, &vr, 1, &mut n) }, Status::Ok);
                    Start::Integer(n)
                }
                Start::Boolean(_) => {
                    let mut b = 0;
                    assert_eq!(unsafe { fmi2GetBoolean(fresh.c, &vr, 1, &mut b) }, Status::Ok);
                    Start::Boolean(b != 0)
                }
                other => panic!("these FMUs have no start {other:?}"),
            };
            assert_eq!(read, moved, "{}: {} after the restore", fresh.id(), parameter.name);
            assert_eq!(fresh.get("time"), 1.5, "{}: the start time travels with the state", fresh.id());
            assert_eq!(unsafe { fmi2ExitInitializationMode(fresh.c) }, Status::Ok);
            assert_eq!(fresh.step(1.5, 0.01), Status::Ok);
        }
    }
}

/// Issue 9 for every FMU: any step size gets an answer at once, and a refused
/// step changes nothing (the instance then steps on normally).
#[test]
fn every_fmu_answers_any_step_size_at_once() {
    for description in every_fmu() {
        for h in [f64::MAX, 1e300, 1e30, 1e6] {
            let what = format!("{}, h = {h:e}", description.model_identifier());
            let (status, before, after, next) = within(std::time::Duration::from_secs(5), &what.clone(), move || {
                let fmu = Fmu::initialized_of(description);
                assert_eq!(fmu.set_inputs(0.01), Status::Ok);
                assert_eq!(fmu.step(0.0, 0.05), Status::Ok);
                let before = fmu.output_bits();
                let status = fmu.step(0.05, h);
                let after = fmu.output_bits();
                let next = if status == Status::Ok { Status::Ok } else { fmu.step(0.05, 0.01) };
                (status, before, after, next)
            });
            match status {
                Status::Ok => {
                    let finite = after.iter().all(|&bits| f64::from_bits(bits).is_finite());
                    assert!(finite, "{what}: accepted with non-finite outputs");
                }
                Status::Error => {
                    assert_eq!(before, after, "{what}: a refused step changed the outputs");
                    assert_eq!(next, Status::Ok, "{what}: unusable after the refusal");
                }
                other => panic!("{what}: {other:?}"),
            }
        }
    }
}

/// Issue 10's bad input: each refused with a message naming the parameter,
/// nothing changed (read back), and a design without a stabilising solution
/// refused at initialization.
#[test]
fn bad_digital_controller_parameters_are_refused_by_name() {
    let fmu = Fmu::new();
    let real_cases: [(&str, f64); 10] = [
        ("sample_period", 0.0),
        ("sample_period", -0.01),
        ("sample_period", f64::NAN),
        ("sample_period", 1.5),
        ("delta_max[2]", 0.0),
        ("delta_max[3]", -0.1),
        ("delta_max[4]", f64::INFINITY),
        ("x_max[1]", 0.0),
        ("x_max[7]", -1.0),
        ("x_max[13]", f64::NAN),
    ];
    for (name, value) in real_cases {
        let before = {
            assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
            let v = fmu.get(name);
            assert_eq!(unsafe { fmi2Reset(fmu.c) }, Status::Ok);
            v
        };
        let status = fmu.set(name, value);
        let needle = if value.is_finite() { name } else { "finite" };
        fmu.refused(status, needle);
        assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
        assert_eq!(fmu.get(name), before, "{name} changed by a refused set");
        assert_eq!(unsafe { fmi2Reset(fmu.c) }, Status::Ok);
    }
    for delay in [-1, 2, 7] {
        fmu.refused(unsafe { fmi2SetInteger(fmu.c, &fmu.vr("control_delay"), 1, &delay) }, "control_delay");
    }
    for kind in [0, 3] {
        fmu.refused(unsafe { fmi2SetInteger(fmu.c, &fmu.vr("controller_type"), 1, &kind) }, "controller_type");
    }
    // Q = 0: the plant's two integrators (z = 1 in the sampled plant) are unweighted modes on the unit
    // circle, so the discrete Riccati equation has no stabilising solution; refused when the digital
    // design is made, at initialization, naming the design.
    assert_eq!(unsafe { fmi2SetInteger(fmu.c, &fmu.vr("controller_type"), 1, &2) }, Status::Ok);
    for k in 1..=13 {
        assert_eq!(fmu.set(&format!("Q[{k}]"), 0.0), Status::Ok);
    }
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::Ok);
    let status = unsafe { fmi2ExitInitializationMode(fmu.c) };
    fmu.refused(status, "design failed");
    let message = fmu.last_error();
    assert!(message.contains("Q") || message.contains("weight"), "{message}");
    // Still in initialization mode, and usable once the weights are fixed.
    assert_eq!(fmu.set("Q[1]", 1.0), Status::Ok);
    assert_eq!(fmu.set("Q[9]", 1.0), Status::Ok);
}

/// The caps on the work of one call (issue 24, docs/IMPORTERS.md "One call,
/// bounded work"), written out here: 2.5·10⁵ noise or controller samples per
/// step and per fmi2NewDiscreteStates, 10⁶ turbulence samples per step. At
/// each cap the largest accepted argument is accepted (a step over cap + ½
/// periods crosses `cap` samples), one more sample is refused with the
/// message that names the cap, and the refusal changes nothing (the accepted
/// call follows on the same instance). Not a timing test: the time these
/// calls take is in BENCHMARKS.md.
#[test]
fn every_call_s_work_is_capped() {
    const SAMPLES: f64 = 250_000.0;
    const TURBULENCE: f64 = 1_000_000.0;
    struct Case {
        what: &'static str,
        fmu: fn() -> &'static Description,
        setup: &'static [(&'static str, f64)],
        digital: bool,
        period: f64,
        cap: f64,
        message: &'static str,
    }
    let noise: &[(&str, f64)] = &[("noise_std[1]", 0.1), ("noise_std[5]", 0.01)];
    let fine: &[(&str, f64)] = &[("noise_std[1]", 0.1), ("noise_period", 1e-6)];
    let cases = [
        Case {
            what: "HelicopterController, noise on",
            fmu: heli_fmu::description::controller,
            setup: noise,
            digital: false,
            period: 0.01,
            cap: SAMPLES,
            message: "noise samples (noise_period = 0.01); at most 250000 per step",
        },
        Case {
            what: "Helicopter, continuous LQR, noise on",
            fmu: helicopter,
            setup: noise,
            digital: false,
            period: 0.01,
            cap: SAMPLES,
            message: "noise samples (noise_period = 0.01); at most 250000 per step",
        },
        Case {
            what: "Helicopter, digital",
            fmu: helicopter,
            setup: &[],
            digital: true,
            period: 0.01,
            cap: SAMPLES,
            message: "controller samples (sample_period = 0.01); at most 250000 per step",
        },
        Case {
            what: "Helicopter, digital, noise_period 1e-6 s",
            fmu: helicopter,
            setup: fine,
            digital: true,
            period: 1e-6,
            cap: SAMPLES,
            message: "noise samples (noise_period = 0.000001); at most 250000 per step",
        },
        Case {
            what: "Turbulence",
            fmu: heli_fmu::description::turbulence,
            setup: &[],
            digital: false,
            period: 0.01,
            cap: TURBULENCE,
            message: "noise samples (sample_period = 0.01 s); at most 1000000 per step",
        },
    ];
    for case in &cases {
        let fmu = Fmu::of((case.fmu)());
        for &(name, value) in case.setup {
            assert_eq!(fmu.set(name, value), Status::Ok, "{}: {name}", case.what);
        }
        if case.digital {
            assert_eq!(unsafe { fmi2SetInteger(fmu.c, &fmu.vr("controller_type"), 1, &2) }, Status::Ok);
        }
        unsafe {
            assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(fmu.c), Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(fmu.c), Status::Ok);
        }
        let before = fmu.output_bits();
        fmu.refused(fmu.step(0.0, (case.cap + 1.5) * case.period), case.message);
        assert_eq!(fmu.output_bits(), before, "{}: the refused step changed the outputs", case.what);
        assert_eq!(fmu.step(0.0, (case.cap + 0.5) * case.period), Status::Ok, "{}: {}", case.what, fmu.last_error());
    }

    // Model Exchange: the events and noise samples one fmi2NewDiscreteStates handles.
    for (what, setup, period, message) in [
        ("digital, overdue controller samples", &[][..], 0.01, "time events are overdue"),
        ("digital, noise_period 1e-6 s, overdue noise samples", fine, 1e-6, "noise samples (noise_period = 0.000001)"),
    ] {
        // An instance whose first event comes `samples` periods late:
        // fmi2NewDiscreteStates's status there, and the last message. (FMI
        // 2.0.5 §3.2.3 allows fmi2SetTime in Event Mode only for a pure
        // discrete-time FMU, so each case starts anew.)
        let late_event = |samples: f64| {
            let logger = Logger::new();
            let c = logger.instantiate("me", FMI2_MODEL_EXCHANGE, helicopter().guid, false);
            let vr = |name: &str| helicopter().variables.by_name(name).unwrap().value_reference;
            let mut info = EventInfo {
                new_discrete_states_needed: 0,
                terminate_simulation: 0,
                nominals_of_continuous_states_changed: 0,
                values_of_continuous_states_changed: 0,
                next_event_time_defined: 0,
                next_event_time: 0.0,
            };
            unsafe {
                assert_eq!(fmi2SetInteger(c, &vr("controller_type"), 1, &2), Status::Ok);
                for &(name, value) in setup {
                    assert_eq!(fmi2SetReal(c, &vr(name), 1, &value), Status::Ok);
                }
                assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
                assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
                assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
                assert_eq!(fmi2NewDiscreteStates(c, &mut info), Status::Ok);
                assert_eq!(fmi2EnterContinuousTimeMode(c), Status::Ok);
                assert_eq!(fmi2SetTime(c, samples * period), Status::Ok);
                assert_eq!(fmi2EnterEventMode(c), Status::Ok);
                let status = fmi2NewDiscreteStates(c, &mut info);
                fmi2FreeInstance(c);
                (status, logger.last().map(|(_, _, m)| m).unwrap_or_default())
            }
        };
        let (status, refusal) = late_event(SAMPLES + 1.5);
        assert_eq!(status, Status::Error, "{what}");
        assert!(refusal.contains(message) && refusal.contains("at most 250000"), "{what}: {refusal}");
        let (status, last) = late_event(SAMPLES + 0.5);
        assert_eq!(status, Status::Ok, "{what}: {last}");
    }
}
