//! Instruction counts per step under `valgrind --tool=callgrind` (repeatable on
//! a noisy machine): `step_cost fmu N` steps the FMU through the C ABI (the
//! continuous controller, noise off), `step_cost digital N` the same FMU with the
//! digital controller sampling every step (Bryson weights, one sample of delay,
//! every channel saturated), `step_cost core N` steps the simulation core
//! without the C ABI, `step_cost baseline N` runs the plain fixed-size loop on
//! the same data. `fmu3` and `digital3` are `fmu` and `digital` through the
//! FMI 3.0 ABI (`fmi3DoStep`, early return not allowed), for issue 17's
//! fmi3DoStep-beside-fmi2DoStep figure.

#[path = "../tests/common/callbacks.rs"]
mod callbacks;
use heli_fmu::control::discretize::Discretization;
use heli_fmu::description::helicopter;
use heli_fmu::fmi2::exports::*;
use heli_fmu::fmi3::exports::*;
use heli_fmu::fmi3::stepping::fmi3DoStep;
use heli_fmu::fmi3::types::Fmi3Instance;
use heli_fmu::fmi3::values::{fmi3GetInt32, fmi3SetFloat64, fmi3SetInt32, fmi3SetInt64};
use heli_fmu::sim::{Config, Simulation};
use nalgebra::SVector;
use std::ffi::CString;
use std::hint::black_box;
use std::ptr::null;

fn main() {
    let mode = std::env::args().nth(1).unwrap_or_else(|| "fmu".into());
    let steps: u64 = std::env::args().nth(2).and_then(|n| n.parse().ok()).unwrap_or(100_000);
    let h = 1e-3;
    match mode.as_str() {
        "fmu" => unsafe {
            let name = CString::new("cost").unwrap();
            let guid = CString::new(helicopter().guid).unwrap();
            let c = fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), callbacks::quiet(), 0, 0);
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(c);
            fmi2ExitInitializationMode(c);
            fmi2SetReal(c, &helicopter().variables.by_name("u_ref").unwrap().value_reference, 1, &10.0);
            for n in 0..steps {
                assert_eq!(fmi2DoStep(c, n as f64 * h, h, 1), Status::Ok);
            }
            fmi2FreeInstance(c);
        },
        "digital" => unsafe {
            let name = CString::new("cost").unwrap();
            let guid = CString::new(helicopter().guid).unwrap();
            let vr = |n: &str| helicopter().variables.by_name(n).unwrap().value_reference;
            let c = fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), callbacks::quiet(), 0, 0);
            assert_eq!(fmi2SetInteger(c, &vr("controller_type"), 1, &2), Status::Ok);
            assert_eq!(fmi2SetInteger(c, &vr("weights"), 1, &2), Status::Ok);
            assert_eq!(fmi2SetInteger(c, &vr("control_delay"), 1, &1), Status::Ok);
            assert_eq!(fmi2SetReal(c, &vr("sample_period"), 1, &h), Status::Ok);
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(c);
            fmi2ExitInitializationMode(c);
            // A command far beyond what the actuators can give: every channel saturates at every
            // sample. The saturated loop drifts away, so every 500 samples the run goes back to
            // the start (one fmi2SetFMUstate per 500 steps, ~1 ns per step).
            fmi2SetReal(c, &vr("u_ref"), 1, &1e3);
            fmi2SetReal(c, &vr("w_ref"), 1, &1e3);
            // The state after one step: its discretisation is cached, so a restore recomputes nothing.
            assert_eq!(fmi2DoStep(c, 0.0, h, 1), Status::Ok);
            let mut start = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut start), Status::Ok);
            for n in 0..steps {
                let k = n % 500;
                if k == 0 {
                    assert_eq!(fmi2SetFMUstate(c, start), Status::Ok);
                }
                assert_eq!(fmi2DoStep(c, (k + 1) as f64 * h, h, 1), Status::Ok);
            }
            let mut saturated = 0;
            fmi2GetInteger(c, &vr("saturated_channels"), 1, &mut saturated);
            assert!(steps < 10 || saturated > 0, "the digital benchmark must saturate");
            fmi2FreeInstance(c);
        },
        "fmu3" => unsafe {
            let c = fmi3_instance();
            fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0);
            fmi3ExitInitializationMode(c);
            fmi3SetFloat64(c, &vr("u_ref"), 1, &10.0, 1);
            for n in 0..steps {
                assert_eq!(fmi3_step(c, n as f64 * h, h), Status::Ok);
            }
            fmi3FreeInstance(c);
        },
        "digital3" => unsafe {
            let c = fmi3_instance();
            // Enumerations travel as Int64 in FMI 3.0, the delay is an Int32.
            for (name, value) in [("controller_type", 2i64), ("weights", 2)] {
                assert_eq!(fmi3SetInt64(c, &vr(name), 1, &value, 1), Status::Ok);
            }
            assert_eq!(fmi3SetInt32(c, &vr("control_delay"), 1, &1, 1), Status::Ok);
            assert_eq!(fmi3SetFloat64(c, &vr("sample_period"), 1, &h, 1), Status::Ok);
            fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0);
            fmi3ExitInitializationMode(c);
            fmi3SetFloat64(c, &vr("u_ref"), 1, &1e3, 1);
            fmi3SetFloat64(c, &vr("w_ref"), 1, &1e3, 1);
            // As in `digital`: saturated at every sample, back to the start every 500 steps.
            assert_eq!(fmi3_step(c, 0.0, h), Status::Ok);
            let mut start = std::ptr::null_mut();
            assert_eq!(fmi3GetFMUState(c, &mut start), Status::Ok);
            for n in 0..steps {
                let k = n % 500;
                if k == 0 {
                    assert_eq!(fmi3SetFMUState(c, start), Status::Ok);
                }
                assert_eq!(fmi3_step(c, (k + 1) as f64 * h, h), Status::Ok);
            }
            let mut saturated = 0;
            fmi3GetInt32(c, &vr("saturated_channels"), 1, &mut saturated, 1);
            assert!(steps < 10 || saturated > 0, "the digital benchmark must saturate");
            fmi3FreeInstance(c);
        },
        "core" => {
            let mut sim = Simulation::new(Config::default(), 0.0).unwrap();
            sim.set_reference(0, 10.0).unwrap();
            for n in 0..steps {
                sim.step_to((n + 1) as f64 * h).unwrap();
            }
            black_box(sim.state());
        }
        "baseline" => {
            let sim = Simulation::new(Config::default(), 0.0).unwrap();
            let step = Discretization::new(&sim.system_matrix(), &sim.plant().exogenous_matrix(), h).unwrap();
            let mut x = SVector::<f64, 13>::from_element(0.1);
            let e = SVector::<f64, 7>::from_element(0.01);
            for _ in 0..steps {
                x = black_box(&step.phi) * x + black_box(&step.gamma) * black_box(&e);
                black_box(&x);
            }
        }
        other => panic!("unknown mode {other}"),
    }
}

fn vr(name: &str) -> u32 {
    helicopter().variables.by_name(name).unwrap().value_reference
}

/// A Co-Simulation instance through the FMI 3.0 ABI (no logger: FMI 3.0 allows it).
fn fmi3_instance() -> Fmi3Instance {
    let name = CString::new("cost").unwrap();
    let token = CString::new(helicopter().fmi3.instantiation_token).unwrap();
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        )
    };
    assert!(!c.is_null());
    c
}

/// One `fmi3DoStep`, its out-arguments discarded.
unsafe fn fmi3_step(c: Fmi3Instance, t: f64, h: f64) -> Status {
    let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
    unsafe { fmi3DoStep(c, t, h, 1, &mut event, &mut terminate, &mut early, &mut last) }
}
