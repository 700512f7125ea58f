//! N Model Exchange cycles through the C ABI, for the leak check under valgrind
//! (issue 12; `scripts/leak_check.sh` runs it after `leak_cycles`): instantiate
//! for fmi2ModelExchange, initialize, the initial event, integrator calls
//! (fmi2SetTime / fmi2SetContinuousStates / fmi2GetDerivatives), a time event,
//! FMU state get / serialize / deserialize / set, the Jacobian, refused calls
//! (their messages are allocated), terminate, free; rotating through the FMUs
//! with Model Exchange and their three laws (continuous with noise, digital,
//! open-loop plant).
//! `valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect
//!  --error-exitcode=1 target/release/examples/leak_cycles_me 10000`.

#[path = "../tests/common/callbacks.rs"]
mod callbacks;
use heli_fmu::description::{Causality, Description, ValueType};
use heli_fmu::fmi2::exports::*;
use heli_fmu::models;
use std::ffi::CString;
use std::ptr::{null, null_mut};

const NX: usize = 13;

fn event_info() -> EventInfo {
    EventInfo {
        new_discrete_states_needed: 0,
        terminate_simulation: 0,
        nominals_of_continuous_states_changed: 0,
        values_of_continuous_states_changed: 0,
        next_event_time_defined: 0,
        next_event_time: 0.0,
    }
}

fn main() {
    let cycles: usize = std::env::args().nth(1).and_then(|n| n.parse().ok()).unwrap_or(10_000);
    let name = CString::new("leak-me").unwrap();
    let fmus: Vec<&'static Description> =
        models::ALL.iter().map(|m| m.description()).filter(|d| d.info().model_exchange).collect();
    assert!(!fmus.is_empty());
    let mut checksum = 0.0;
    for cycle in 0..cycles {
        let fmu = fmus[cycle % fmus.len()];
        let vr = |name: &str| fmu.variables.by_name(name).map(|v| v.value_reference);
        let guid = CString::new(fmu.guid).unwrap();
        let real = |causality: Causality| -> Vec<u32> {
            let all = fmu.variables.all().iter();
            all.filter(|v| v.causality == causality && v.value_type == ValueType::Real)
                .map(|v| v.value_reference)
                .collect()
        };
        let (inputs, outputs) = (real(Causality::Input), real(Causality::Output));
        let digital = (cycle / fmus.len()) % 2 == 1;
        unsafe {
            let c =
                fmi2Instantiate(name.as_ptr(), FMI2_MODEL_EXCHANGE, guid.as_ptr(), null(), callbacks::quiet(), 0, 0);
            assert!(!c.is_null());
            if let Some(noise) = vr("noise_std[1]") {
                assert_eq!(fmi2SetReal(c, &noise, 1, &0.01), Status::Ok);
            }
            if let (true, Some(controller_type)) = (digital, vr("controller_type")) {
                assert_eq!(fmi2SetInteger(c, &controller_type, 1, &2), Status::Ok);
            }
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
            let values = vec![0.01; inputs.len()];
            assert_eq!(fmi2SetReal(c, inputs.as_ptr(), inputs.len(), values.as_ptr()), Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
            let mut info = event_info();
            assert_eq!(fmi2NewDiscreteStates(c, &mut info), Status::Ok);
            let next = if info.next_event_time_defined == FMI2_TRUE { info.next_event_time } else { 0.01 };
            assert_eq!(fmi2EnterContinuousTimeMode(c), Status::Ok);
            let mut x = [0.0; NX];
            let mut dx = [0.0; NX];
            assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), NX), Status::Ok);
            for k in 1..=4 {
                assert_eq!(fmi2SetTime(c, next * k as f64 / 4.0), Status::Ok);
                assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), NX), Status::Ok);
                for (x, d) in x.iter_mut().zip(&dx) {
                    *x += 1e-6 * d;
                }
                assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), NX), Status::Ok);
            }
            let (mut enter, mut stop) = (0, 0);
            assert_eq!(fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut stop), Status::Ok);
            assert_eq!(fmi2EnterEventMode(c), Status::Ok);
            assert_eq!(fmi2NewDiscreteStates(c, &mut info), Status::Ok);
            assert_eq!(fmi2EnterContinuousTimeMode(c), Status::Ok);
            let mut state: Fmi2FmuState = null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut state), Status::Ok);
            let mut size = 0;
            assert_eq!(fmi2SerializedFMUstateSize(c, state, &mut size), Status::Ok);
            let mut blob = vec![0 as Fmi2Byte; size];
            assert_eq!(fmi2SerializeFMUstate(c, state, blob.as_mut_ptr(), size), Status::Ok);
            let mut copy: Fmi2FmuState = null_mut();
            assert_eq!(fmi2DeSerializeFMUstate(c, blob.as_ptr(), size, &mut copy), Status::Ok);
            assert_eq!(fmi2SetTime(c, next * 1.5), Status::Ok);
            assert_eq!(fmi2SetFMUstate(c, copy), Status::Ok);
            // Refused calls allocate their messages: they must be freed too.
            assert_eq!(fmi2DoStep(c, 0.0, 0.01, 0), Status::Error);
            assert_eq!(fmi2SetTime(c, f64::NAN), Status::Error);
            assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), NX - 1), Status::Error);
            let (der_q, q) = (vr("der(q)").unwrap(), vr("q").unwrap());
            let mut dv = 0.0;
            assert_eq!(fmi2GetDirectionalDerivative(c, &der_q, 1, &q, 1, &1.0, &mut dv), Status::Ok);
            let mut nominals = [0.0; NX];
            assert_eq!(fmi2GetNominalsOfContinuousStates(c, nominals.as_mut_ptr(), NX), Status::Ok);
            let mut values = vec![0.0; outputs.len()];
            assert_eq!(fmi2GetReal(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()), Status::Ok);
            checksum += values.iter().sum::<f64>() + dv + nominals[0];
            assert_eq!(fmi2FreeFMUstate(c, &mut state), Status::Ok);
            assert_eq!(fmi2FreeFMUstate(c, &mut copy), Status::Ok);
            assert_eq!(fmi2Terminate(c), Status::Ok);
            fmi2FreeInstance(c);
        }
        if cycles >= 10 && (cycle + 1) % (cycles / 10) == 0 {
            eprintln!("leak_cycles_me: {} / {cycles}", cycle + 1);
        }
    }
    println!("leak_cycles_me: {cycles} Model Exchange cycles done over {} FMUs (checksum {checksum:.6})", fmus.len());
}
