//! N instantiate / initialize / step / get-state / serialize / free cycles
//! through the C ABI, for the leak check under valgrind (issue 5, proof (b)),
//! rotating through every FMU of the library:
//! `valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect,possible
//!  --error-exitcode=1 target/release/examples/leak_cycles 10000`.

#[path = "../tests/common/callbacks.rs"]
mod callbacks;
use heli_fmu::description::{Causality, ValueType};
use heli_fmu::fmi2::exports::*;
use heli_fmu::models;
use std::ffi::CString;
use std::ptr::{null, null_mut};

fn main() {
    let cycles: usize = std::env::args().nth(1).and_then(|n| n.parse().ok()).unwrap_or(10_000);
    let name = CString::new("leak").unwrap();
    let mut checksum = 0.0;
    for cycle in 0..cycles {
        let fmu = models::ALL[cycle % models::ALL.len()].description();
        let guid = CString::new(fmu.guid).unwrap();
        let real = |causality: Causality| -> Vec<u32> {
            let all = fmu.variables.all().iter();
            all.filter(|v| v.causality == causality && v.value_type == ValueType::Real)
                .map(|v| v.value_reference)
                .collect()
        };
        let (inputs, outputs) = (real(Causality::Input), real(Causality::Output));
        let noise = fmu.variables.by_name("noise_std[1]").map(|v| v.value_reference);
        unsafe {
            let c = fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), callbacks::quiet(), 0, 0);
            assert!(!c.is_null());
            if let Some(noise) = noise {
                assert_eq!(fmi2SetReal(c, &noise, 1, &0.01), Status::Ok);
            }
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
            let values = vec![0.01; inputs.len()];
            assert_eq!(fmi2SetReal(c, inputs.as_ptr(), inputs.len(), values.as_ptr()), Status::Ok);
            assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), Status::Ok);
            let mut state: Fmi2FmuState = null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut state), Status::Ok);
            let mut size = 0;
            assert_eq!(fmi2SerializedFMUstateSize(c, state, &mut size), Status::Ok);
            let mut blob = vec![0 as Fmi2Byte; size];
            assert_eq!(fmi2SerializeFMUstate(c, state, blob.as_mut_ptr(), size), Status::Ok);
            let mut copy: Fmi2FmuState = null_mut();
            assert_eq!(fmi2DeSerializeFMUstate(c, blob.as_ptr(), size, &mut copy), Status::Ok);
            assert_eq!(fmi2DoStep(c, 0.01, 0.01, 0), Status::Ok);
            assert_eq!(fmi2SetFMUstate(c, copy), Status::Ok);
            // A refused call allocates its message: it must be freed too.
            assert_eq!(fmi2DoStep(c, 5.0, 0.01, 0), Status::Error);
            let mut values = vec![0.0; outputs.len()];
            assert_eq!(fmi2GetReal(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()), Status::Ok);
            checksum += values.iter().sum::<f64>();
            assert_eq!(fmi2FreeFMUstate(c, &mut state), Status::Ok);
            assert_eq!(fmi2FreeFMUstate(c, &mut copy), Status::Ok);
            assert_eq!(fmi2Terminate(c), Status::Ok);
            fmi2FreeInstance(c);
        }
        if cycles >= 10 && (cycle + 1) % (cycles / 10) == 0 {
            eprintln!("leak_cycles: {} / {cycles}", cycle + 1);
        }
    }
    println!("leak_cycles: {cycles} cycles done over {} FMUs (checksum {checksum:.6})", models::ALL.len());
}
