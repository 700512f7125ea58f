//! The uncertainty scales (issue 18) through the C ABI: a `scale_<name>`
//! reaches A and B of the flown plant (checked entry by entry against Table 3
//! as transcribed in `data/table3.csv`, times the factor, written out here), a
//! `design_scale_<name>` reaches only the design, and bad values are refused.

mod common;

use common::Logger;
use heli_fmu::description::{controller, helicopter, plant, Description};
use heli_fmu::fmi2::exports::*;
use heli_fmu::model::layout::{state, N_STATES};
use heli_fmu::model::scales::NOMINAL;
use heli_fmu::model::{FlightCondition, Plant, Variant};
use std::collections::HashMap;

struct Fmu {
    d: &'static Description,
    c: Fmi2Component,
    _logger: Logger,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

impl Fmu {
    fn new(d: &'static Description, fmu_type: std::ffi::c_int) -> Fmu {
        let logger = Logger::new();
        let c = logger.instantiate("scales", fmu_type, d.guid, false);
        assert!(!c.is_null(), "{}: instantiate", d.model_identifier());
        Fmu { d, c, _logger: logger }
    }

    fn vr(&self, name: &str) -> u32 {
        self.d.variables.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
    }

    fn set(&self, name: &str, value: f64) -> Status {
        unsafe { fmi2SetReal(self.c, &self.vr(name), 1, &value) }
    }

    fn get(&self, name: &str) -> f64 {
        let mut value = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &self.vr(name), 1, &mut value) }, Status::Ok, "get {name}");
        value
    }

    fn initialize(&self) -> Status {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(self.c), Status::Ok);
            fmi2ExitInitializationMode(self.c)
        }
    }
}

/// `data/table3.csv`, forward-flight column, by name.
fn table3_forward() -> HashMap<String, f64> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/table3.csv")).unwrap();
    text.lines()
        .skip(1)
        .map(|line| {
            let cells: Vec<&str> = line.split(',').collect();
            (cells[0].to_string(), cells[2].parse().unwrap())
        })
        .collect()
}

fn close(got: f64, want: f64) -> bool {
    (got - want).abs() <= 1e-12 * want.abs().max(1.0)
}

/// `der(x)` in Model Exchange at `x` with the collective at `col`, open loop,
/// forward flight, paper variant, the given scales.
fn derivatives(d: &'static Description, scales: &[(&str, f64)], x: &[f64; N_STATES], col: f64) -> [f64; N_STATES] {
    let fmu = Fmu::new(d, FMI2_MODEL_EXCHANGE);
    if let Some(v) = d.variables.by_name("controller_enabled") {
        assert_eq!(unsafe { fmi2SetBoolean(fmu.c, &v.value_reference, 1, &FMI2_FALSE) }, Status::Ok);
    }
    for (name, value) in scales {
        assert_eq!(fmu.set(name, *value), Status::Ok, "set {name}");
    }
    let col_input = if d.variables.by_name("pilot_col").is_some() { "pilot_col" } else { "delta_col" };
    assert_eq!(fmu.set(col_input, col), Status::Ok);
    assert_eq!(fmu.initialize(), Status::Ok);
    unsafe {
        assert_eq!(fmi2EnterContinuousTimeMode(fmu.c), Status::Ok);
        assert_eq!(fmi2SetContinuousStates(fmu.c, x.as_ptr(), N_STATES), Status::Ok);
        let mut dx = [f64::NAN; N_STATES];
        assert_eq!(fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), N_STATES), Status::Ok);
        dx
    }
}

#[test]
fn a_flown_scale_reaches_a_and_b_of_both_plant_fmus() {
    let t = table3_forward();
    let scales = [("scale_Xu", 1.5), ("scale_Ma", 0.5), ("scale_Zcol", 2.0), ("scale_Mcol", 0.25)];
    // x = e_u + e_a: der(u) = Xu u + Xa a (eq. 1), der(q) = Mu u + Ma a + Mcol col (eq. 5),
    // der(w) = Za a + Zcol col (eq. 3; forward flight, paper variant).
    let mut x = [0.0; N_STATES];
    x[state::U] = 1.0;
    x[state::A] = 1.0;
    let col = 0.1;
    for d in [helicopter(), plant()] {
        let dx = derivatives(d, &scales, &x, col);
        let want_u = 1.5 * t["Xu"] + t["Xa"];
        let want_q = t["Mu"] + 0.5 * t["Ma"] + 0.25 * t["Mcol"] * col;
        let want_w = t["Za"] + 2.0 * t["Zcol"] * col;
        assert!(close(dx[state::U], want_u), "{}: der(u) {} != {want_u}", d.model_identifier(), dx[state::U]);
        assert!(close(dx[state::Q], want_q), "{}: der(q) {} != {want_q}", d.model_identifier(), dx[state::Q]);
        assert!(close(dx[state::W], want_w), "{}: der(w) {} != {want_w}", d.model_identifier(), dx[state::W]);
        // And the unscaled FMU gives the unscaled entries (the scale is what moved them).
        let nominal = derivatives(d, &[], &x, col);
        assert!(close(nominal[state::U], t["Xu"] + t["Xa"]));
        assert!(close(nominal[state::Q], t["Mu"] + t["Ma"] + t["Mcol"] * col));
    }
}

#[test]
fn a_scale_of_a_time_constant_reaches_the_physical_rotor_row() {
    // Physical variant: τf a' = −a − τf q + …, divided by τf: der(a) at a = 1 is −1/τf.
    let t = table3_forward();
    let fmu = Fmu::new(plant(), FMI2_MODEL_EXCHANGE);
    let variant = plant().variables.by_name("model_variant").unwrap().value_reference;
    assert_eq!(unsafe { fmi2SetInteger(fmu.c, &variant, 1, &2) }, Status::Ok);
    assert_eq!(fmu.set("scale_tauf", 2.0), Status::Ok);
    assert_eq!(fmu.initialize(), Status::Ok);
    let mut x = [0.0; N_STATES];
    x[state::A] = 1.0;
    let mut dx = [f64::NAN; N_STATES];
    unsafe {
        assert_eq!(fmi2EnterContinuousTimeMode(fmu.c), Status::Ok);
        assert_eq!(fmi2SetContinuousStates(fmu.c, x.as_ptr(), N_STATES), Status::Ok);
        assert_eq!(fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), N_STATES), Status::Ok);
    }
    let want = -1.0 / (2.0 * t["tauf"]);
    assert!(close(dx[state::A], want), "der(a) {} != {want}", dx[state::A]);
}

/// `K[1..4, 1..13]` and the open-loop eigenvalues' real parts of a Helicopter.fmu
/// with these parameters, after initialization.
fn gain_and_eigenvalues(parameters: &[(&str, f64)]) -> (Vec<f64>, Vec<f64>) {
    let fmu = Fmu::new(helicopter(), FMI2_CO_SIMULATION);
    for (name, value) in parameters {
        assert_eq!(fmu.set(name, *value), Status::Ok, "set {name}");
    }
    assert_eq!(fmu.initialize(), Status::Ok);
    let k = (1..=4).flat_map(|i| (1..=13).map(move |j| format!("K[{i},{j}]"))).map(|n| fmu.get(&n)).collect();
    let eig = (1..=13).map(|i| fmu.get(&format!("eig_re[{i}]"))).collect();
    (k, eig)
}

#[test]
fn a_flown_scale_leaves_the_design_and_a_design_scale_leaves_the_plant() {
    let (k0, eig0) = gain_and_eigenvalues(&[]);
    let (k_flown, eig_flown) = gain_and_eigenvalues(&[("scale_Ma", 0.6)]);
    let (k_design, eig_design) = gain_and_eigenvalues(&[("design_scale_Ma", 0.6)]);
    assert_eq!(k_flown, k0, "scale_Ma must not reach the controller's design");
    assert_ne!(eig_flown, eig0, "scale_Ma must reach the flown plant's eigenvalues");
    assert_ne!(k_design, k0, "design_scale_Ma must reach the design");
    assert_eq!(eig_design, eig0, "design_scale_Ma must not reach the flown plant");
}

#[test]
fn nominal_scales_build_the_unscaled_plant_bit_for_bit() {
    for flight in FlightCondition::ALL {
        for variant in Variant::ALL {
            assert_eq!(Plant::scaled(flight, variant, &NOMINAL), Plant::new(flight, variant));
        }
    }
}

#[test]
fn every_fmu_with_a_plant_or_a_design_declares_its_scales() {
    // 46 rows of Table 3 less hcg and tauped (in no equation): 44 scales each.
    let count = |d: &Description, prefix: &str| {
        d.variables.all().iter().filter(|v| v.name.starts_with(prefix) && v.start.is_some()).count()
    };
    assert_eq!(count(helicopter(), "scale_"), 44);
    assert_eq!(count(helicopter(), "design_scale_"), 44);
    assert_eq!(count(plant(), "scale_"), 44);
    assert_eq!(count(plant(), "design_scale_"), 0);
    assert_eq!(count(controller(), "design_scale_"), 44);
    assert_eq!(count(controller(), "scale_X"), 0);
    assert!(helicopter().variables.by_name("scale_hcg").is_none());
}

#[test]
fn bad_scales_are_refused() {
    let fmu = Fmu::new(plant(), FMI2_CO_SIMULATION);
    assert_eq!(fmu.set("scale_Xu", -0.5), Status::Error);
    assert_eq!(fmu.set("scale_Xu", f64::NAN), Status::Error);
    assert_eq!(fmu.set("scale_Xu", 0.0), Status::Ok, "a derivative may be scaled to zero");
    // A time constant's scale of 0 is refused when it is set (stored, it would
    // make every state saved from then on unreadable), and changes nothing.
    assert_eq!(fmu.set("scale_taus", 0.0), Status::Error);
    assert_eq!(fmu.set("scale_tauf", -0.0), Status::Error);
    assert_eq!(fmu.initialize(), Status::Ok);
    assert_eq!(fmu.get("scale_taus"), 1.0);
    assert_eq!(fmu.get("scale_tauf"), 1.0);
}

/// Issue 25: a simulation started after another reuses its designs when the
/// design inputs are the same (`Simulation::new_after`), and an instance
/// reset with `fmi2Reset` and started again with other scales (what a
/// campaign does between runs) behaves bit for bit as a fresh instance,
/// whether or not the design could be reused.
mod design_reuse {
    use super::common::Logger;
    use heli_fmu::description::helicopter;
    use heli_fmu::fmi2::exports::*;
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
}
