//! `HelicopterController.fmu` with every parameter at its start value flies
//! `HelicopterPlant.fmu` (issue 19): a Jacobi loop of the two FMUs through
//! their C ABI, as a user who drops the controller onto a vehicle would run
//! it, tracks a 10 ft/s command inside the actuator limits. The paper's
//! weights in the same loop, as docs/CONTROLLER.md says, do not.

mod common;

use common::Logger;
use heli_fmu::description::{controller, helicopter, plant, Description};
use heli_fmu::fmi2::exports::*;
use heli_fmu::model::layout::{INPUTS, STATES};
use std::ffi::c_int;

struct Instance {
    description: &'static Description,
    c: Fmi2Component,
    logger: Logger,
}

impl Instance {
    fn new(description: &'static Description) -> Instance {
        let logger = Logger::new();
        let c = logger.instantiate(description.model_identifier(), FMI2_CO_SIMULATION, description.guid, false);
        assert!(!c.is_null(), "{}: instantiation refused", description.model_identifier());
        Instance { description, c, logger }
    }

    fn vr(&self, name: &str) -> u32 {
        self.description.variables.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
    }

    fn real(&self, name: &str) -> f64 {
        let mut value = 0.0;
        assert_eq!(unsafe { fmi2GetReal(self.c, &self.vr(name), 1, &mut value) }, Status::Ok, "get {name}");
        value
    }

    fn get(&self, names: &[u32], out: &mut [f64]) {
        assert_eq!(unsafe { fmi2GetReal(self.c, names.as_ptr(), names.len(), out.as_mut_ptr()) }, Status::Ok);
    }

    fn set(&self, names: &[u32], values: &[f64]) {
        assert_eq!(unsafe { fmi2SetReal(self.c, names.as_ptr(), names.len(), values.as_ptr()) }, Status::Ok);
    }

    fn set_integer(&self, name: &str, value: c_int) {
        assert_eq!(unsafe { fmi2SetInteger(self.c, &self.vr(name), 1, &value) }, Status::Ok, "set {name}");
    }

    fn initialize(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(self.c), Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(self.c), Status::Ok);
        }
    }

    fn step(&self, t: f64, h: f64) {
        assert_eq!(unsafe { fmi2DoStep(self.c, t, h, FMI2_TRUE) }, Status::Ok, "step at {t}");
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// What a 20 s run of the loop showed.
struct Flight {
    /// Largest |u − 10| over the last 10 s (ft/s).
    u_error_late: f64,
    /// Largest |u| over the run (ft/s).
    u_peak: f64,
    /// Largest |θ| over the run (rad).
    theta_peak: f64,
    /// Largest |δ_j| / delta_max_j over the run.
    command_ratio: f64,
}

/// Plant and controller, the controller's parameters at their start values
/// except `weights` if given; u_ref = 10 ft/s; Jacobi at the controller's
/// sample period.
fn fly(weights: Option<c_int>) -> Flight {
    let plant_fmu = Instance::new(plant());
    let controller_fmu = Instance::new(controller());
    if let Some(w) = weights {
        controller_fmu.set_integer("weights", w);
    }
    plant_fmu.initialize();
    controller_fmu.initialize();
    let h = controller_fmu.real("sample_period");
    let delta_max: Vec<f64> = (1..=INPUTS.len()).map(|j| controller_fmu.real(&format!("delta_max[{j}]"))).collect();
    controller_fmu.set(&[controller_fmu.vr("u_ref")], &[10.0]);

    let plant_states: Vec<u32> = STATES.iter().map(|s| plant_fmu.vr(s.name)).collect();
    let measured: Vec<u32> = STATES.iter().map(|s| controller_fmu.vr(s.name)).collect();
    let commands: Vec<u32> = INPUTS.iter().map(|i| controller_fmu.vr(&format!("delta_{}", i.name))).collect();
    let controls: Vec<u32> = INPUTS.iter().map(|i| plant_fmu.vr(&format!("delta_{}", i.name))).collect();
    let (u, theta) =
        (STATES.iter().position(|s| s.name == "u").unwrap(), STATES.iter().position(|s| s.name == "theta").unwrap());

    let mut x = vec![0.0; STATES.len()];
    let mut delta = vec![0.0; INPUTS.len()];
    let mut flight = Flight { u_error_late: 0.0, u_peak: 0.0, theta_peak: 0.0, command_ratio: 0.0 };
    let steps = (20.0 / h).round() as usize;
    for k in 0..steps {
        let t = k as f64 * h;
        plant_fmu.get(&plant_states, &mut x);
        controller_fmu.get(&commands, &mut delta);
        controller_fmu.set(&measured, &x);
        plant_fmu.set(&controls, &delta);
        plant_fmu.step(t, h);
        controller_fmu.step(t, h);
        if !x.iter().all(|v| v.is_finite()) {
            flight.u_peak = f64::INFINITY;
            break;
        }
        flight.u_peak = flight.u_peak.max(x[u].abs());
        flight.theta_peak = flight.theta_peak.max(x[theta].abs());
        if t >= 10.0 {
            flight.u_error_late = flight.u_error_late.max((x[u] - 10.0).abs());
        }
        for (d, max) in delta.iter().zip(&delta_max) {
            flight.command_ratio = flight.command_ratio.max(d.abs() / max);
        }
    }
    flight
}

#[test]
fn the_controller_flies_the_plant_with_its_defaults() {
    let flight = fly(None);
    assert!(flight.u_error_late < 0.05, "u misses 10 ft/s by {} ft/s after 10 s", flight.u_error_late);
    assert!(flight.u_peak < 12.0, "u overshoots to {} ft/s", flight.u_peak);
    assert!(flight.theta_peak < 0.25, "theta reaches {} rad", flight.theta_peak);
    assert!(flight.command_ratio <= 1.0 + 1e-12, "a command exceeds delta_max ({}×)", flight.command_ratio);
}

#[test]
fn the_papers_weights_on_the_split_controller_diverge_as_documented() {
    // weights = 1 (custom) with the start values of Q and R: the paper's Section 4.
    let flight = fly(Some(1));
    assert!(flight.u_peak > 100.0, "u stayed within {} ft/s: docs/CONTROLLER.md says it diverges", flight.u_peak);
}

/// The warnings `Helicopter.fmu` logs at initialization with these integer settings.
fn warnings_of_helicopter(settings: &[(&str, c_int)]) -> Vec<String> {
    let fmu = Instance::new(helicopter());
    for &(name, value) in settings {
        fmu.set_integer(name, value);
    }
    fmu.initialize();
    let log = fmu.logger.log.lock().unwrap();
    log.iter().filter(|(status, _, _)| *status == Status::Warning as c_int).map(|(_, _, m)| m.clone()).collect()
}

#[test]
fn the_monolith_warns_when_its_digital_mode_keeps_the_papers_weights() {
    // controller_type 2 = digital; weights 1 = custom (the paper's Q, R), 2 = bryson.
    let warned = warnings_of_helicopter(&[("controller_type", 2)]);
    assert_eq!(warned.len(), 1, "{warned:?}");
    assert!(warned[0].contains("diverges") && warned[0].contains("weights = bryson"), "{}", warned[0]);
    // The paper's own configuration (continuous), Bryson's weights, or no limits: no warning.
    assert_eq!(warnings_of_helicopter(&[]), Vec::<String>::new());
    assert_eq!(warnings_of_helicopter(&[("controller_type", 2), ("weights", 2)]), Vec::<String>::new());
    let fmu = Instance::new(helicopter());
    fmu.set_integer("controller_type", 2);
    assert_eq!(unsafe { fmi2SetBoolean(fmu.c, &fmu.vr("actuator_limits"), 1, &FMI2_FALSE) }, Status::Ok);
    fmu.initialize();
    assert!(fmu.logger.log.lock().unwrap().iter().all(|(status, _, _)| *status != Status::Warning as c_int));
    // A Q changed from the paper's: the user's own design, no warning.
    let fmu = Instance::new(helicopter());
    fmu.set_integer("controller_type", 2);
    fmu.set(&[fmu.vr("Q[1]")], &[2.0]);
    fmu.initialize();
    assert!(fmu.logger.log.lock().unwrap().iter().all(|(status, _, _)| *status != Status::Warning as c_int));
}

#[test]
fn no_fmu_warns_with_its_start_values() {
    for entry in heli_fmu::models::ALL {
        let fmu = Instance::new(entry.description());
        fmu.initialize();
        let log = fmu.logger.log.lock().unwrap();
        let warnings: Vec<&String> =
            log.iter().filter(|(status, _, _)| *status == Status::Warning as c_int).map(|(_, _, m)| m).collect();
        assert!(warnings.is_empty(), "{}: {warnings:?}", entry.description().model_identifier());
    }
}
