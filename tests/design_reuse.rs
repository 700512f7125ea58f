//! Issue 25: a simulation started after another reuses its designs when the
//! design inputs are the same (`Simulation::new_after`), and an instance
//! reset with `fmi2Reset` and started again (what a campaign does between
//! runs) behaves bit for bit as a fresh instance, whether or not the design
//! could be reused.

mod common;

use common::Logger;
use heli_fmu::description::helicopter;
use heli_fmu::fmi2::exports::*;
use heli_fmu::fmi2::types::*;
use heli_fmu::model::scales::index_of;
use heli_fmu::sim::{Config, ControllerType, Simulation, WeightSet};

fn digital_config() -> Config {
    Config {
        controller_type: ControllerType::Digital,
        weights: WeightSet::Bryson,
        noise_std: [0.01; 13],
        ..Config::default()
    }
}

/// The states after `steps` steps of 0.01 s with u_ref = 10, and the digital gain.
fn trace(mut sim: Simulation, steps: usize) -> (Vec<[f64; 13]>, Vec<f64>) {
    sim.set_reference(0, 10.0).unwrap();
    let states = (0..steps)
        .map(|_| {
            sim.step(0.01).unwrap();
            let x: [f64; 13] = (*sim.state()).into();
            x
        })
        .collect();
    let digital = sim.digital().expect("digital");
    let gain = (0..4).flat_map(|r| (0..17).map(move |c| (r, c))).map(|(r, c)| digital.gain_entry(r, c)).collect();
    (states, gain)
}

#[test]
fn a_simulation_after_another_is_the_same_as_a_new_one() {
    let previous = Simulation::new(digital_config(), 0.0).unwrap();
    // Another flown plant (a campaign's run): the design is reused.
    let mut flown = digital_config();
    flown.plant_scales[index_of("Ma").unwrap()] = 1.2;
    flown.plant_scales[index_of("Lb").unwrap()] = 0.8;
    flown.noise_seed = 7;
    let reused = Simulation::new_after(Some(&previous), flown.clone(), 0.0).unwrap();
    let fresh = Simulation::new(flown, 0.0).unwrap();
    assert_eq!(reused.snapshot(), fresh.snapshot());
    assert_eq!(trace(reused, 300), trace(fresh, 300));
    // Another design (sample period, design scale): designed anew, as a new one.
    for change in [0, 1] {
        let mut other = digital_config();
        if change == 0 {
            other.sample_period = 0.02;
        } else {
            other.design_scales[index_of("Xu").unwrap()] = 1.1;
        }
        let after = Simulation::new_after(Some(&previous), other.clone(), 0.0).unwrap();
        let (_, gain_after) = trace(after, 10);
        let (_, gain_fresh) = trace(Simulation::new(other, 0.0).unwrap(), 10);
        let (_, gain_previous) = trace(previous.clone(), 10);
        assert_eq!(gain_after, gain_fresh);
        assert_ne!(gain_after, gain_previous, "change {change} must change the design");
    }
}

struct Heli {
    c: Fmi2Component,
    _logger: Logger,
}

impl Drop for Heli {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

fn vr(name: &str) -> u32 {
    helicopter().variables.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
}

impl Heli {
    fn new() -> Heli {
        let logger = Logger::new();
        let c = logger.instantiate("reuse", 1, helicopter().guid, false);
        assert!(!c.is_null());
        Heli { c, _logger: logger }
    }

    fn set_real(&self, name: &str, value: f64) {
        assert_eq!(unsafe { fmi2SetReal(self.c, &vr(name), 1, &value) }, Status::Ok, "{name}");
    }

    fn set_integer(&self, name: &str, value: i32) {
        assert_eq!(unsafe { fmi2SetInteger(self.c, &vr(name), 1, &value) }, Status::Ok, "{name}");
    }

    /// One run: digital Bryson at `sample_period`, `scales` on the flown
    /// plant, 200 steps; the outputs after every step and the saved state.
    fn run(&self, sample_period: f64, scales: &[(&str, f64)]) -> (Vec<Vec<f64>>, Vec<u8>) {
        self.set_integer("controller_type", 2);
        self.set_integer("weights", 2);
        self.set_real("sample_period", sample_period);
        self.set_integer("noise_seed", 3);
        self.set_real("noise_std[1]", 0.1);
        for (name, value) in scales {
            self.set_real(&format!("scale_{name}"), *value);
        }
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 1, 2.0), Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(self.c), Status::Ok);
        }
        self.set_real("u_ref", 10.0);
        assert_eq!(unsafe { fmi2ExitInitializationMode(self.c) }, Status::Ok);
        let outputs: Vec<u32> = ["u", "v", "w", "q", "delta_lat", "delta_lon", "K[1,1]", "Kd[2,3]", "eig_re[1]"]
            .iter()
            .map(|n| vr(n))
            .collect();
        let mut trace = Vec::new();
        for n in 0..200 {
            assert_eq!(unsafe { fmi2DoStep(self.c, n as f64 * 0.01, 0.01, 1) }, Status::Ok);
            let mut y = vec![0.0; outputs.len()];
            assert_eq!(unsafe { fmi2GetReal(self.c, outputs.as_ptr(), outputs.len(), y.as_mut_ptr()) }, Status::Ok);
            trace.push(y);
        }
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        let mut size = 0usize;
        unsafe {
            assert_eq!(fmi2GetFMUstate(self.c, &mut state), Status::Ok);
            assert_eq!(fmi2SerializedFMUstateSize(self.c, state, &mut size), Status::Ok);
        }
        let mut bytes = vec![0u8; size];
        unsafe {
            assert_eq!(fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr().cast(), size), Status::Ok);
            assert_eq!(fmi2FreeFMUstate(self.c, &mut state), Status::Ok);
        }
        (trace, bytes)
    }
}

#[test]
fn an_instance_reset_and_run_again_is_a_fresh_instance() {
    let reused = Heli::new();
    reused.run(0.01, &[("Xu", 0.9)]);
    // The same design, another flown plant: the design is reused.
    assert_eq!(unsafe { fmi2Reset(reused.c) }, Status::Ok);
    let second = reused.run(0.01, &[("Ma", 1.25), ("Zw", 0.7)]);
    assert_eq!(second, Heli::new().run(0.01, &[("Ma", 1.25), ("Zw", 0.7)]));
    // Another sample period: designed anew, also the same as fresh.
    assert_eq!(unsafe { fmi2Reset(reused.c) }, Status::Ok);
    let third = reused.run(0.02, &[]);
    assert_eq!(third, Heli::new().run(0.02, &[]));
    assert_ne!(third.0.last().unwrap()[7], second.0.last().unwrap()[7], "Kd differs with the sample period");
}
