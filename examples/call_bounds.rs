//! The wall time of the costliest call of each kind at its cap (issue 24: no
//! accepted call may take more than about a second), through the FMI 2.0 C
//! ABI as an importer calls it: `cargo run --release --example call_bounds`
//! prints one line per case (milliseconds, one run each; BENCHMARKS.md and
//! docs/IMPORTERS.md quote them with the load they were measured at).
//!
//! The caps are the crate's constants (`MAX_NOISE_SAMPLES_PER_STEP`,
//! `turbulence::MAX_SAMPLES_PER_STEP`); each case asks for exactly as much
//! work as the cap lets through: a step crossing `cap` samples, or `cap`
//! overdue Model Exchange time events handled by one fmi2NewDiscreteStates.

#[path = "../tests/common/callbacks.rs"]
mod callbacks;
use heli_fmu::description::{self, Description};
use heli_fmu::fmi2::exports::*;
use heli_fmu::sim::MAX_NOISE_SAMPLES_PER_STEP;
use heli_fmu::turbulence::MAX_SAMPLES_PER_STEP as MAX_TURBULENCE_SAMPLES;
use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::time::Instant;

struct Fmu {
    d: &'static Description,
    c: Fmi2Component,
}

impl Fmu {
    fn new(d: &'static Description, fmu_type: i32) -> Fmu {
        let name = CString::new("bounds").unwrap();
        let guid = CString::new(d.guid).unwrap();
        let c = unsafe { fmi2Instantiate(name.as_ptr(), fmu_type, guid.as_ptr(), null(), callbacks::quiet(), 0, 0) };
        assert!(!c.is_null());
        Fmu { d, c }
    }

    fn vr(&self, name: &str) -> u32 {
        self.d.variables.by_name(name).unwrap_or_else(|| panic!("no {name}")).value_reference
    }

    fn real(&self, name: &str, value: f64) {
        assert_eq!(unsafe { fmi2SetReal(self.c, &self.vr(name), 1, &value) }, Status::Ok, "{name}");
    }

    fn integer(&self, name: &str, value: i32) {
        assert_eq!(unsafe { fmi2SetInteger(self.c, &self.vr(name), 1, &value) }, Status::Ok, "{name}");
    }

    fn noise(&self, std: f64) {
        for k in 1..=13 {
            self.real(&format!("noise_std[{k}]"), std);
        }
    }

    fn init(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(self.c), Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(self.c), Status::Ok);
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

fn timed(what: &str, call: impl FnOnce() -> Status) {
    let start = Instant::now();
    let status = call();
    println!("{what}: {:.0} ms ({status:?})", start.elapsed().as_secs_f64() * 1e3);
}

fn main() {
    let cap = MAX_NOISE_SAMPLES_PER_STEP as f64;
    let period = 0.01;
    // One step of `cap` samples from t = 0 (the first sample after the start is at `period`).
    let h = cap * period;
    println!("caps: {MAX_NOISE_SAMPLES_PER_STEP} noise/controller samples per step, {MAX_TURBULENCE_SAMPLES} turbulence samples per step");

    let controller = Fmu::new(description::controller(), FMI2_CO_SIMULATION);
    controller.noise(0.1);
    controller.init();
    timed("HelicopterController fmi2DoStep, noise on, cap samples", || unsafe { fmi2DoStep(controller.c, 0.0, h, 1) });

    let continuous = Fmu::new(description::helicopter(), FMI2_CO_SIMULATION);
    continuous.noise(0.01);
    continuous.init();
    timed("Helicopter (continuous LQR) fmi2DoStep, noise on, cap noise samples", || unsafe {
        fmi2DoStep(continuous.c, 0.0, h, 1)
    });

    let digital = Fmu::new(description::helicopter(), FMI2_CO_SIMULATION);
    digital.integer("controller_type", 2);
    digital.integer("weights", 2);
    digital.integer("control_delay", 1);
    digital.noise(0.01);
    timed("Helicopter (digital, Bryson, delay 1) fmi2ExitInitializationMode (the DARE design)", || {
        digital.init();
        Status::Ok
    });
    timed("Helicopter (digital) fmi2DoStep, noise on, cap samples", || unsafe { fmi2DoStep(digital.c, 0.0, h, 1) });

    // The digital controller draws the noise samples between its own samples:
    // with noise_period = 1e-6 s a step crosses `cap` noise samples in cap µs.
    let fine = Fmu::new(description::helicopter(), FMI2_CO_SIMULATION);
    fine.integer("controller_type", 2);
    fine.noise(0.01);
    fine.real("noise_period", 1e-6);
    fine.init();
    timed("Helicopter (digital) fmi2DoStep, noise_period 1e-6 s, cap noise samples", || unsafe {
        fmi2DoStep(fine.c, 0.0, cap * 1e-6, 1)
    });

    let turbulence = Fmu::new(description::turbulence(), FMI2_CO_SIMULATION);
    turbulence.init();
    let h_turbulence = MAX_TURBULENCE_SAMPLES as f64 * period;
    timed("Turbulence fmi2DoStep, cap samples", || unsafe { fmi2DoStep(turbulence.c, 0.0, h_turbulence, 1) });

    // Model Exchange: the importer sets a time `cap` samples ahead and asks for the events at once.
    let exchange = Fmu::new(description::helicopter(), FMI2_MODEL_EXCHANGE);
    exchange.integer("controller_type", 2);
    exchange.noise(0.01);
    exchange.init();
    let mut info = EventInfo {
        new_discrete_states_needed: 1,
        terminate_simulation: 0,
        nominals_of_continuous_states_changed: 0,
        values_of_continuous_states_changed: 0,
        next_event_time_defined: 0,
        next_event_time: 0.0,
    };
    unsafe {
        assert_eq!(fmi2NewDiscreteStates(exchange.c, &mut info), Status::Ok);
        assert_eq!(fmi2EnterContinuousTimeMode(exchange.c), Status::Ok);
        assert_eq!(fmi2SetTime(exchange.c, (cap - 1.0) * period), Status::Ok);
        assert_eq!(fmi2EnterEventMode(exchange.c), Status::Ok);
    }
    timed("Helicopter ME (digital, noise) fmi2NewDiscreteStates, cap overdue events", || unsafe {
        fmi2NewDiscreteStates(exchange.c, &mut info)
    });

    // The same with noise_period = 1e-6 s: one fmi2NewDiscreteStates draws the noise up to the time.
    let exchange = Fmu::new(description::helicopter(), FMI2_MODEL_EXCHANGE);
    exchange.integer("controller_type", 2);
    exchange.noise(0.01);
    exchange.real("noise_period", 1e-6);
    exchange.init();
    unsafe {
        assert_eq!(fmi2NewDiscreteStates(exchange.c, &mut info), Status::Ok);
        assert_eq!(fmi2EnterContinuousTimeMode(exchange.c), Status::Ok);
        assert_eq!(fmi2SetTime(exchange.c, (cap - 1.0) * 1e-6), Status::Ok);
        assert_eq!(fmi2EnterEventMode(exchange.c), Status::Ok);
    }
    timed("Helicopter ME (digital, noise_period 1e-6 s) fmi2NewDiscreteStates, cap overdue noise samples", || unsafe {
        fmi2NewDiscreteStates(exchange.c, &mut info)
    });

    // A saved state whose discretisation cache is full: restoring rebuilds each step length.
    let saver = Fmu::new(description::helicopter(), FMI2_CO_SIMULATION);
    saver.init();
    let mut t = 0.0;
    for k in 0..16 {
        let step = 1e-3 * (1.0 + k as f64 * 0.37);
        assert_eq!(unsafe { fmi2DoStep(saver.c, t, step, 1) }, Status::Ok);
        t += step;
    }
    let mut state = null_mut();
    let mut size = 0;
    unsafe {
        assert_eq!(fmi2GetFMUstate(saver.c, &mut state), Status::Ok);
        assert_eq!(fmi2SerializedFMUstateSize(saver.c, state, &mut size), Status::Ok);
    }
    let mut blob = vec![0u8; size];
    unsafe { assert_eq!(fmi2SerializeFMUstate(saver.c, state, blob.as_mut_ptr().cast(), size), Status::Ok) };
    let fresh = Fmu::new(description::helicopter(), FMI2_CO_SIMULATION);
    let mut restored = null_mut();
    timed("Helicopter fmi2DeSerializeFMUstate + fmi2SetFMUstate, full step cache, fresh instance", || unsafe {
        let status = fmi2DeSerializeFMUstate(fresh.c, blob.as_ptr().cast(), size, &mut restored);
        if status != Status::Ok {
            return status;
        }
        fmi2SetFMUstate(fresh.c, restored)
    });
    unsafe {
        fmi2FreeFMUstate(fresh.c, &mut restored);
        fmi2FreeFMUstate(saver.c, &mut state);
    }
}
