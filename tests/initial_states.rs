//! The initial states (issue 24): the 13 state outputs of `Helicopter` and
//! `HelicopterPlant` declare `initial = "exact"` with start 0, so that an
//! importer sets the state the plant starts from (FMI 2.0.5 §2.2.7: settable
//! before and during initialization; FMI 3.0.2 §2.3.2 and §2.3.3, Instantiated
//! and Initialization Mode: "continuous-time states x_c,initial=exact"), in
//! both editions, Co-Simulation and Model Exchange, through the C ABIs:
//!
//! - the split system (plant and controller, a Jacobi master) equals the
//!   monolith (digital, delay 1) from the same perturbed start, bit for bit;
//! - the value reads back in Initialization Mode, and the states start there;
//! - `fmi2Reset` / `fmi3Reset` restore the start values;
//! - an FMU state saved before initialization carries the initial state;
//! - after initialization a state output can be set only in Model Exchange:
//!   in Continuous-Time Mode (FMI 2.0.5 §3.2.3 note 5, FMI 3.0.2 §3.2.1) and,
//!   FMI 3.0, in Event Mode (§2.3.5, states with reinit = false), where it
//!   sets that continuous state as fmi{2,3}SetContinuousStates would;
//!   Co-Simulation refuses it with a message and changes nothing.
//!
//! The expected values are other FMUs' (the monolith), the value set, or the
//! other function that sets states; `tests/python/test_initial_states.py`
//! checks the free response from a perturbed start against scipy's matrix
//! exponential.

#[path = "common/callbacks.rs"]
mod callbacks;
#[path = "common/fmi3.rs"]
mod fmi3;

use fmi3::api::{
    fmi3EnterContinuousTimeMode, fmi3EnterEventMode, fmi3EnterInitializationMode, fmi3ExitInitializationMode,
    fmi3GetContinuousStateDerivatives, fmi3GetContinuousStates, fmi3Reset, fmi3SetContinuousStates, fmi3SetInt32,
    fmi3SetInt64, fmi3SetTime,
};
use fmi3::{Fmi3, Kind};
use heli_fmu::description::{self, Description};
use heli_fmu::fmi2::exports::*;
use heli_fmu::fmi2::types::{Fmi2Component, Status as Status2, FMI2_CO_SIMULATION, FMI2_MODEL_EXCHANGE};
use heli_fmu::fmi3::types::Status as Status3;
use heli_fmu::model::layout::{INPUTS, N_STATES, STATES};
use std::ffi::{c_int, CString};
use std::ptr::{null, null_mut};

const H: f64 = 0.01;

fn vr(d: &Description, name: &str) -> u32 {
    d.variables.by_name(name).unwrap_or_else(|| panic!("{}: no {name}", d.model_identifier())).value_reference
}

fn states(d: &Description) -> Vec<u32> {
    STATES.iter().map(|s| vr(d, s.name)).collect()
}

fn controls(d: &Description) -> Vec<u32> {
    INPUTS.iter().map(|i| vr(d, &format!("delta_{}", i.name))).collect()
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// A perturbed start: every state off trim.
fn perturbed() -> Vec<f64> {
    (0..N_STATES).map(|k| 0.02 * (k as f64 + 1.0) * if k % 2 == 0 { 1.0 } else { -1.0 }).collect()
}

// ------------------------------------------------------------------ FMI 2.0

struct Fmu2 {
    d: &'static Description,
    c: Fmi2Component,
}

impl Drop for Fmu2 {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

impl Fmu2 {
    fn new(d: &'static Description, kind: c_int) -> Fmu2 {
        let name = CString::new("initial states").unwrap();
        let guid = CString::new(d.guid).unwrap();
        let c = unsafe { fmi2Instantiate(name.as_ptr(), kind, guid.as_ptr(), null(), callbacks::quiet(), 0, 0) };
        assert!(!c.is_null(), "{}", d.model_identifier());
        Fmu2 { d, c }
    }

    fn set(&self, vrs: &[u32], values: &[f64]) -> Status2 {
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    fn set_int(&self, name: &str, value: i32) {
        let vr = vr(self.d, name);
        assert_eq!(unsafe { fmi2SetInteger(self.c, &vr, 1, &value) }, Status2::Ok, "{name}");
    }

    fn get(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![f64::NAN; vrs.len()];
        assert_eq!(unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }, Status2::Ok);
        out
    }

    fn enter(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), Status2::Ok);
            assert_eq!(fmi2EnterInitializationMode(self.c), Status2::Ok);
        }
    }

    fn exit(&self) {
        assert_eq!(unsafe { fmi2ExitInitializationMode(self.c) }, Status2::Ok, "{}", self.d.model_identifier());
    }

    fn step(&self, t: f64) {
        assert_eq!(unsafe { fmi2DoStep(self.c, t, H, 1) }, Status2::Ok, "{} at {t}", self.d.model_identifier());
    }

    fn blob(&self) -> Vec<u8> {
        let mut state = null_mut();
        let mut size = 0;
        unsafe {
            assert_eq!(fmi2GetFMUstate(self.c, &mut state), Status2::Ok);
            assert_eq!(fmi2SerializedFMUstateSize(self.c, state, &mut size), Status2::Ok);
            let mut bytes = vec![0 as std::ffi::c_char; size];
            assert_eq!(fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr(), size), Status2::Ok);
            assert_eq!(fmi2FreeFMUstate(self.c, &mut state), Status2::Ok);
            bytes.into_iter().map(|b| b as u8).collect()
        }
    }

    fn restore_blob(&self, blob: &[u8]) {
        let mut state = null_mut();
        unsafe {
            assert_eq!(fmi2DeSerializeFMUstate(self.c, blob.as_ptr().cast(), blob.len(), &mut state), Status2::Ok);
            assert_eq!(fmi2SetFMUstate(self.c, state), Status2::Ok);
            assert_eq!(fmi2FreeFMUstate(self.c, &mut state), Status2::Ok);
        }
    }
}

// ------------------------------------------------------------------ FMI 3.0 helpers

fn set3(fmu: &Fmi3, vrs: &[u32], values: &[f64]) {
    assert_eq!(fmu.set_f64(vrs, values), Status3::Ok, "{}: {}", fmu.id(), fmu.last_message());
}

fn get3(fmu: &Fmi3, vrs: &[u32]) -> Vec<f64> {
    let (status, values) = fmu.get_f64(vrs, vrs.len());
    assert_eq!(status, Status3::Ok, "{}: {}", fmu.id(), fmu.last_message());
    values
}

fn enter3(fmu: &Fmi3) {
    assert_eq!(unsafe { fmi3EnterInitializationMode(fmu.instance, 0, 0.0, 0.0, 0, 0.0) }, Status3::Ok);
}

fn exit3(fmu: &Fmi3) {
    assert_eq!(
        unsafe { fmi3ExitInitializationMode(fmu.instance) },
        Status3::Ok,
        "{}: {}",
        fmu.id(),
        fmu.last_message()
    );
}

/// The monolith's digital delay-1 design (the split controller's defaults) in FMI 3.0.
fn digital3(fmu: &Fmi3) {
    let (ct, w, delay) = (vr(fmu.d, "controller_type"), vr(fmu.d, "weights"), vr(fmu.d, "control_delay"));
    unsafe {
        assert_eq!(fmi3SetInt64(fmu.instance, &ct, 1, &2, 1), Status3::Ok);
        assert_eq!(fmi3SetInt64(fmu.instance, &w, 1, &2, 1), Status3::Ok);
        assert_eq!(fmi3SetInt32(fmu.instance, &delay, 1, &1, 1), Status3::Ok);
    }
}

// ------------------------------------------------------------------ split = monolith

/// The split system (plant, controller; a Jacobi master: every output read
/// at t_k, then every FMU steps) against the monolith, both from `x0`, with
/// u_ref = 10 ft/s: the states at every step, bit for bit. FMI 2.0.
#[test]
fn split_equals_monolith_from_a_perturbed_start_fmi2() {
    let (plant_d, controller_d, mono_d) = (description::plant(), description::controller(), description::helicopter());
    let plant = Fmu2::new(plant_d, FMI2_CO_SIMULATION);
    let controller = Fmu2::new(controller_d, FMI2_CO_SIMULATION);
    let mono = Fmu2::new(mono_d, FMI2_CO_SIMULATION);
    let x0 = perturbed();
    assert_eq!(plant.set(&states(plant_d), &x0), Status2::Ok, "set the initial states in Instantiated");
    mono.set_int("controller_type", 2);
    mono.set_int("weights", 2);
    mono.set_int("control_delay", 1);
    for fmu in [&plant, &controller, &mono] {
        fmu.enter();
    }
    // In Initialization Mode too (initial = exact); and it reads back.
    assert_eq!(mono.set(&states(mono_d), &x0), Status2::Ok, "set the initial states in Initialization Mode");
    assert_eq!(bits(&plant.get(&states(plant_d))), bits(&x0));
    let (u_ref, mono_u_ref) = (vr(controller_d, "u_ref"), vr(mono_d, "u_ref"));
    assert_eq!(controller.set(&[u_ref], &[10.0]), Status2::Ok);
    assert_eq!(mono.set(&[mono_u_ref], &[10.0]), Status2::Ok);
    // As libcosim does: the connections transferred in Initialization Mode.
    assert_eq!(controller.set(&states(controller_d), &plant.get(&states(plant_d))), Status2::Ok);
    for fmu in [&plant, &controller, &mono] {
        fmu.exit();
    }
    for k in 0..300 {
        let t = k as f64 * H;
        let x = plant.get(&states(plant_d));
        assert_eq!(bits(&x), bits(&mono.get(&states(mono_d))), "FMI 2.0: the states at t = {t}");
        let delta = controller.get(&controls(controller_d));
        assert_eq!(controller.set(&states(controller_d), &x), Status2::Ok);
        assert_eq!(plant.set(&controls(plant_d), &delta), Status2::Ok);
        for fmu in [&plant, &controller, &mono] {
            fmu.step(t);
        }
    }
    assert!(bits(&plant.get(&states(plant_d))) != bits(&x0), "the states moved");
}

/// The same in FMI 3.0 (Co-Simulation without event mode).
#[test]
fn split_equals_monolith_from_a_perturbed_start_fmi3() {
    let (plant_d, controller_d, mono_d) = (description::plant(), description::controller(), description::helicopter());
    let mut plant = Fmi3::new(plant_d, Kind::CoSimulation);
    let mut controller = Fmi3::new(controller_d, Kind::CoSimulation);
    let mut mono = Fmi3::new(mono_d, Kind::CoSimulation);
    let x0 = perturbed();
    set3(&plant, &states(plant_d), &x0);
    digital3(&mono);
    for fmu in [&plant, &controller, &mono] {
        enter3(fmu);
    }
    set3(&mono, &states(mono_d), &x0);
    assert_eq!(bits(&get3(&mono, &states(mono_d))), bits(&x0), "reads back in Initialization Mode");
    set3(&controller, &[vr(controller_d, "u_ref")], &[10.0]);
    set3(&mono, &[vr(mono_d, "u_ref")], &[10.0]);
    set3(&controller, &states(controller_d), &get3(&plant, &states(plant_d)));
    for fmu in [&plant, &controller, &mono] {
        exit3(fmu);
    }
    for k in 0..300 {
        let t = k as f64 * H;
        let x = get3(&plant, &states(plant_d));
        assert_eq!(bits(&x), bits(&get3(&mono, &states(mono_d))), "FMI 3.0: the states at t = {t}");
        let delta = get3(&controller, &controls(controller_d));
        set3(&controller, &states(controller_d), &x);
        set3(&plant, &controls(plant_d), &delta);
        for fmu in [&mut plant, &mut controller, &mut mono] {
            assert_eq!(fmu.step(H).0, Status3::Ok, "{}", fmu.last_message());
        }
    }
}

// ------------------------------------------------------------------ start values, reset, saved states

/// Both editions, both FMUs with states: the start value is 0; a set value
/// is where the states start; fmi2Reset / fmi3Reset restore the start value.
#[test]
fn the_states_start_at_the_set_values_and_reset_restores_zero() {
    let x0 = perturbed();
    for d in [description::plant(), description::helicopter()] {
        let id = d.model_identifier();
        for v in states(d) {
            let variable = d.variables.by_value_reference(v).unwrap();
            assert_eq!(variable.start, Some(heli_fmu::description::Start::Real(0.0)), "{id}: {}", variable.name);
        }
        let fmu = Fmu2::new(d, FMI2_CO_SIMULATION);
        assert_eq!(fmu.set(&states(d), &x0), Status2::Ok);
        fmu.enter();
        assert_eq!(fmu.get(&states(d)), x0, "{id}: FMI 2.0, Initialization Mode");
        fmu.exit();
        assert_eq!(fmu.get(&states(d)), x0, "{id}: FMI 2.0, at the start time");
        fmu.step(0.0);
        assert_ne!(fmu.get(&states(d)), x0, "{id}: the states evolve from there");
        assert_eq!(unsafe { fmi2Reset(fmu.c) }, Status2::Ok);
        fmu.enter();
        fmu.exit();
        assert_eq!(fmu.get(&states(d)), vec![0.0; N_STATES], "{id}: FMI 2.0, after fmi2Reset");

        let fmu = Fmi3::new(d, Kind::CoSimulation);
        set3(&fmu, &states(d), &x0);
        enter3(&fmu);
        exit3(&fmu);
        assert_eq!(get3(&fmu, &states(d)), x0, "{id}: FMI 3.0");
        assert_eq!(unsafe { fmi3Reset(fmu.instance) }, Status3::Ok);
        enter3(&fmu);
        exit3(&fmu);
        assert_eq!(get3(&fmu, &states(d)), vec![0.0; N_STATES], "{id}: FMI 3.0, after fmi3Reset");
    }
}

/// docs/SAVED_STATE.md: a state saved before initialization carries the
/// initial state: a fresh instance restoring it starts there and runs on bit
/// for bit as the saving one.
#[test]
fn a_state_saved_before_initialization_carries_the_initial_state() {
    let x0 = perturbed();
    for d in [description::plant(), description::helicopter()] {
        let id = d.model_identifier();
        let a = Fmu2::new(d, FMI2_CO_SIMULATION);
        assert_eq!(a.set(&states(d), &x0), Status2::Ok);
        let blob = a.blob();
        let b = Fmu2::new(d, FMI2_CO_SIMULATION);
        b.restore_blob(&blob);
        for fmu in [&a, &b] {
            fmu.enter();
            fmu.exit();
        }
        assert_eq!(b.get(&states(d)), x0, "{id}: restored before initialization");
        for k in 0..50 {
            a.step(k as f64 * H);
            b.step(k as f64 * H);
        }
        assert_eq!(bits(&a.get(&states(d))), bits(&b.get(&states(d))), "{id}: the same run");
    }
}

// ------------------------------------------------------------------ after initialization

/// Co-Simulation: after initialization a state is the FMU's; setting it is
/// refused with a message, and nothing changes (the serialised state).
#[test]
fn co_simulation_refuses_a_state_after_initialization() {
    let d = description::plant();
    let theta = vr(d, "theta");
    let fmu = Fmu2::new(d, FMI2_CO_SIMULATION);
    fmu.enter();
    fmu.exit();
    let before = fmu.blob();
    assert_eq!(fmu.set(&[theta], &[0.1]), Status2::Error);
    assert!(fmu.blob() == before, "FMI 2.0: the refusal changed the state");
    let fmu = Fmi3::new(d, Kind::CoSimulation);
    enter3(&fmu);
    exit3(&fmu);
    let before = fmu.blob();
    assert_eq!(fmu.set_f64(&[theta], &[0.1]), Status3::Error);
    let message = fmu.last_message();
    assert!(message.contains("theta") && message.contains("after initialization"), "{message}");
    assert!(fmu.blob() == before, "FMI 3.0: the refusal changed the state");
}

/// Model Exchange, Continuous-Time Mode: setting one state output sets that
/// continuous state, as fmi{2,3}SetContinuousStates with the other states
/// unchanged: the same states, derivatives and serialised FMU state, bit for
/// bit. FMI 3.0 also in Event Mode; FMI 2.0 refuses it there (its Event
/// Mode lists inputs and tunable parameters only, §3.2.3 note 4).
#[test]
fn model_exchange_sets_a_state_as_set_continuous_states_does() {
    for d in [description::plant(), description::helicopter()] {
        let id = d.model_identifier();
        let nx = d.variables.n_continuous_states();
        let theta = vr(d, "theta");
        let k = STATES.iter().position(|s| s.name == "theta").unwrap();
        let x0 = perturbed();
        // FMI 3.0: two instances, one set through fmi3SetFloat64, one through fmi3SetContinuousStates.
        let [a, b] = [(); 2].map(|_| {
            let fmu = Fmi3::new(d, Kind::ModelExchange);
            set3(&fmu, &states(d), &x0);
            enter3(&fmu);
            exit3(&fmu);
            assert_eq!(fmu.update_discrete_states().0, Status3::Ok);
            fmu
        });
        let mut x = vec![0.0; nx];
        unsafe { assert_eq!(fmi3GetContinuousStates(a.instance, x.as_mut_ptr(), nx), Status3::Ok) };
        assert_eq!(x, x0, "{id}: the continuous states start at the initial states");
        // Event Mode (FMI 3.0 §2.3.5), then Continuous-Time Mode (§3.2.1).
        for (phase, value) in [("event mode", 0.07), ("continuous-time mode", -0.03)] {
            if phase == "continuous-time mode" {
                for fmu in [&a, &b] {
                    unsafe {
                        assert_eq!(fmi3EnterContinuousTimeMode(fmu.instance), Status3::Ok);
                        assert_eq!(fmi3SetTime(fmu.instance, 0.004), Status3::Ok);
                    }
                }
            }
            assert_eq!(a.set_f64(&[theta], &[value]), Status3::Ok, "{id} {phase}: {}", a.last_message());
            x[k] = value;
            let status = unsafe { fmi3SetContinuousStates(b.instance, x.as_ptr(), nx) };
            if phase == "event mode" {
                // fmi3SetContinuousStates is a Continuous-Time Mode function: b gets the value by name too.
                assert_eq!(status, Status3::Error);
                set3(&b, &[theta], &[value]);
            } else {
                assert_eq!(status, Status3::Ok);
            }
            let (mut da, mut db) = (vec![0.0; nx], vec![0.0; nx]);
            unsafe {
                assert_eq!(fmi3GetContinuousStateDerivatives(a.instance, da.as_mut_ptr(), nx), Status3::Ok);
                assert_eq!(fmi3GetContinuousStateDerivatives(b.instance, db.as_mut_ptr(), nx), Status3::Ok);
            }
            assert_eq!(get3(&a, &states(d)), x, "{id} {phase}: the states");
            assert_eq!(bits(&da), bits(&db), "{id} {phase}: the derivatives");
            assert!(a.blob() == b.blob(), "{id} {phase}: the FMU states");
        }
        unsafe { assert_eq!(fmi3EnterEventMode(a.instance), Status3::Ok) };

        // FMI 2.0: Continuous-Time Mode only.
        let [a, b] = [(); 2].map(|_| {
            let fmu = Fmu2::new(d, FMI2_MODEL_EXCHANGE);
            assert_eq!(fmu.set(&states(d), &x0), Status2::Ok);
            fmu.enter();
            fmu.exit();
            fmu
        });
        let before = a.blob();
        assert_eq!(a.set(&[theta], &[0.07]), Status2::Error, "{id}: FMI 2.0 Event Mode");
        assert!(a.blob() == before, "{id}: the refusal changed the state");
        let mut info = heli_fmu::fmi2::types::EventInfo {
            new_discrete_states_needed: 0,
            terminate_simulation: 0,
            nominals_of_continuous_states_changed: 0,
            values_of_continuous_states_changed: 0,
            next_event_time_defined: 0,
            next_event_time: 0.0,
        };
        for fmu in [&a, &b] {
            unsafe {
                assert_eq!(fmi2NewDiscreteStates(fmu.c, &mut info), Status2::Ok);
                assert_eq!(fmi2EnterContinuousTimeMode(fmu.c), Status2::Ok);
            }
        }
        let mut x = x0.clone();
        x[k] = -0.03;
        assert_eq!(a.set(&[theta], &[-0.03]), Status2::Ok, "{id}: FMI 2.0 Continuous-Time Mode");
        assert_eq!(unsafe { fmi2SetContinuousStates(b.c, x.as_ptr(), nx) }, Status2::Ok);
        let (mut da, mut db) = (vec![0.0; nx], vec![0.0; nx]);
        unsafe {
            assert_eq!(fmi2GetDerivatives(a.c, da.as_mut_ptr(), nx), Status2::Ok);
            assert_eq!(fmi2GetDerivatives(b.c, db.as_mut_ptr(), nx), Status2::Ok);
        }
        assert_eq!(a.get(&states(d)), x, "{id}: FMI 2.0 states");
        assert_eq!(bits(&da), bits(&db), "{id}: FMI 2.0 derivatives");
        assert!(a.blob() == b.blob(), "{id}: FMI 2.0 FMU states");
    }
}
