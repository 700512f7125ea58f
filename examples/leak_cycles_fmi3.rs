//! N FMI 3.0 cycles through the C ABI, for the leak check under valgrind
//! (issue 17; `scripts/leak_check.sh` runs it after the FMI 2.0 cycles),
//! rotating through every FMU and each kind of instance it offers:
//! Co-Simulation (a whole array set, noise on), Co-Simulation with event mode
//! and early return (Event Mode at each sample), Model Exchange (initial
//! event, integrator calls, a time event, the Jacobian and its adjoint),
//! Scheduled Execution (activations at the clock's ticks, refused ones and
//! refused clock functions); in
//! each, FMU states got, serialised, deserialised, set and freed, arrays read
//! whole, refused calls (their messages are allocated: a wrong nValues, an
//! array element's own value reference, a step not from the current time, a
//! buffer too small, random bytes), terminate, reset, free.
//! `valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect
//!  --error-exitcode=1 target/release/examples/leak_cycles_fmi3 10000`.

#[path = "../tests/common/fmi3.rs"]
mod fmi3;

use fmi3::api::*;

use fmi3::{real_outputs, Family, Fmi3, Kind};
use heli_fmu::description::{Causality, Description};
use std::ptr::null_mut;

/// FMU state round trip: get, serialise (and a refused short buffer), deserialise, set, free both.
fn states(fmu: &Fmi3, between: impl FnOnce()) {
    let i = fmu.instance;
    unsafe {
        let mut state: Fmi3FmuState = null_mut();
        assert_eq!(fmi3GetFMUState(i, &mut state), Status::Ok, "{}", fmu.last_message());
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(i, state, &mut size), Status::Ok);
        let mut blob = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(i, state, blob.as_mut_ptr(), size), Status::Ok);
        assert_eq!(fmi3SerializeFMUState(i, state, blob.as_mut_ptr(), size - 1), Status::Error);
        let mut copy: Fmi3FmuState = null_mut();
        assert_eq!(fmi3DeserializeFMUState(i, blob.as_ptr(), size, &mut copy), Status::Ok);
        let mut junk: Fmi3FmuState = null_mut();
        assert_eq!(fmi3DeserializeFMUState(i, blob.as_ptr(), size / 2, &mut junk), Status::Error);
        between();
        assert_eq!(fmi3SetFMUState(i, copy), Status::Ok, "{}", fmu.last_message());
        assert_eq!(fmi3FreeFMUState(i, &mut state), Status::Ok);
        assert_eq!(fmi3FreeFMUState(i, &mut copy), Status::Ok);
        // One left to the instance: fmi3FreeInstance must free it.
        let mut kept: Fmi3FmuState = null_mut();
        assert_eq!(fmi3GetFMUState(i, &mut kept), Status::Ok);
    }
}

/// Refused calls of any state: a wrong nValues on an array, an element's own value reference.
fn refusals(fmu: &Fmi3, d: &Description) {
    if let Some(array) = fmi3::vars(d, Causality::Parameter, Family::Float64).into_iter().find(|v| v.n() > 1) {
        let values = vec![1.0; array.n() - 1];
        assert_eq!(fmu.set_f64(&[array.vr], &values), Status::Error);
        assert_eq!(fmu.set_f64(&[array.elements[1]], &[1.0]), Status::Error);
    }
}

fn cycle(d: &'static Description, kind: Kind) -> f64 {
    let mut fmu = Fmi3::new(d, kind);
    let i = fmu.instance;
    let (outputs, n_outputs) = real_outputs(d);
    let inputs: Vec<u32> =
        fmi3::vars(d, Causality::Input, Family::Float64).iter().filter(|v| v.n() == 1).map(|v| v.vr).collect();
    // A whole array set to its start values, noise on where the FMU has it.
    if let Some(array) = fmi3::pick(d, Causality::Parameter, Family::Float64, true).filter(|v| v.n() > 1) {
        assert_eq!(fmu.set_f64(&[array.vr], &fmi3::real_starts(&array)), Status::Ok, "{}", fmu.last_message());
    }
    if let Some(noise) = d.variables.by_name("noise_std[1]") {
        let array = d.fmi3.variables.iter().find(|v| v.elements.contains(&noise.value_reference)).unwrap();
        assert_eq!(fmu.set_f64(&[array.value_reference], &vec![0.01; array.elements.len()]), Status::Ok);
    }
    refusals(&fmu, d);
    fmu.init();
    let held = vec![0.01; inputs.len()];
    assert_eq!(fmu.set_f64(&inputs, &held), Status::Ok);
    let mut checksum = 0.0;
    match kind {
        Kind::ScheduledExecution => {
            let (t, clock) = (fmu.interval(), d.fmi3.clock.as_ref().unwrap().value_reference);
            for k in 0..3 {
                assert_eq!(fmu.activate(k as f64 * t), Status::Ok, "{}", fmu.last_message());
            }
            states(&fmu, || unsafe {
                assert_eq!(fmi3ActivateModelPartition(i, clock, 3.0 * t), Status::Ok);
            });
            // Refused (each message allocated): a repeated tick, one off the grid, the clock functions.
            assert_eq!(fmu.activate(2.0 * t), Status::Error);
            assert_eq!(fmu.activate(3.5 * t), Status::Error);
            assert_eq!(unsafe { fmi3GetClock(i, &clock, 1, &mut 0) }, Status::Error);
            assert_eq!(unsafe { fmi3GetIntervalDecimal(i, &clock, 1, &mut 0.0, &mut 0) }, Status::Error);
            assert_eq!(fmu.activate(3.0 * t), Status::Ok, "{}", fmu.last_message());
        }
        Kind::CoSimulation => {
            assert_eq!(fmu.step(0.01).0, Status::Ok, "{}", fmu.last_message());
            states(&fmu, || unsafe {
                let (mut a, mut b, mut c, mut t) = (0u8, 0u8, 0u8, 0.0);
                assert_eq!(fmi3DoStep(i, 0.01, 0.01, 0, &mut a, &mut b, &mut c, &mut t), Status::Ok);
            });
            // Not from the current time: refused.
            let (mut a, mut b, mut c, mut t) = (0u8, 0u8, 0u8, 0.0);
            assert_eq!(unsafe { fmi3DoStep(i, 5.0, 0.01, 0, &mut a, &mut b, &mut c, &mut t) }, Status::Error);
            assert_eq!(fmu.step(0.02).0, Status::Ok);
        }
        Kind::CoSimulationWithEvents => {
            assert_eq!(fmu.update_discrete_states().0, Status::Ok);
            assert_eq!(unsafe { fmi3EnterStepMode(i) }, Status::Ok);
            for _ in 0..3 {
                let (status, early, _, _) = fmu.step(0.035);
                assert_eq!(status, Status::Ok, "{}", fmu.last_message());
                if early {
                    assert_eq!(unsafe { fmi3EnterEventMode(i) }, Status::Ok);
                    assert_eq!(fmu.update_discrete_states().0, Status::Ok);
                    assert_eq!(unsafe { fmi3EnterStepMode(i) }, Status::Ok);
                }
            }
            states(&fmu, || {});
            assert_eq!(unsafe { fmi3EnterContinuousTimeMode(i) }, Status::Error);
        }
        Kind::ModelExchange => {
            let nx = d.variables.n_continuous_states();
            let (status, next) = fmu.update_discrete_states();
            assert_eq!(status, Status::Ok);
            let next = next.unwrap_or(0.01);
            assert_eq!(unsafe { fmi3EnterContinuousTimeMode(i) }, Status::Ok);
            let (mut x, mut dx) = (vec![0.0; nx], vec![0.0; nx]);
            unsafe {
                assert_eq!(fmi3GetContinuousStates(i, x.as_mut_ptr(), nx), Status::Ok);
                for k in 1..=4 {
                    assert_eq!(fmi3SetTime(i, next * k as f64 / 4.0), Status::Ok);
                    assert_eq!(fmi3GetContinuousStateDerivatives(i, dx.as_mut_ptr(), nx), Status::Ok);
                    for (x, d) in x.iter_mut().zip(&dx) {
                        *x += 1e-6 * d;
                    }
                    assert_eq!(fmi3SetContinuousStates(i, x.as_ptr(), nx), Status::Ok);
                }
                let (mut enter, mut stop) = (0u8, 0u8);
                assert_eq!(fmi3CompletedIntegratorStep(i, 1, &mut enter, &mut stop), Status::Ok);
                assert_eq!(fmi3EnterEventMode(i), Status::Ok);
                assert_eq!(fmu.update_discrete_states().0, Status::Ok);
                assert_eq!(fmi3EnterContinuousTimeMode(i), Status::Ok);
                states(&fmu, || {
                    assert_eq!(fmi3SetTime(i, next * 1.5), Status::Ok);
                });
                assert_eq!(fmi3SetContinuousStates(i, x.as_ptr(), nx - 1), Status::Error);
                assert_eq!(fmi3SetTime(i, f64::NAN), Status::Error);
                let state = d.variables.continuous_states()[0].value_reference;
                let der = d.variables.all().iter().find(|v| v.derivative_of == Some(state)).unwrap().value_reference;
                let (mut forward, mut adjoint) = (0.0, 0.0);
                assert_eq!(fmi3GetDirectionalDerivative(i, &der, 1, &state, 1, &1.0, 1, &mut forward, 1), Status::Ok);
                assert_eq!(fmi3GetAdjointDerivative(i, &der, 1, &state, 1, &1.0, 1, &mut adjoint, 1), Status::Ok);
                let mut nominals = vec![0.0; nx];
                assert_eq!(fmi3GetNominalsOfContinuousStates(i, nominals.as_mut_ptr(), nx), Status::Ok);
                checksum += forward + adjoint + nominals[0];
            }
        }
    }
    // Every Float64 array read whole (the element list is built per call).
    for array in fmi3::vars(d, Causality::Parameter, Family::Float64).into_iter().filter(|v| v.n() > 1) {
        let (status, values) = fmu.get_f64(&[array.vr], array.n());
        assert_eq!(status, Status::Ok);
        checksum += values[0];
    }
    let (status, values) = fmu.get_f64(&outputs, n_outputs);
    assert_eq!(status, Status::Ok);
    checksum += values.iter().sum::<f64>();
    let mut bytes = [7u8; 64];
    bytes[0] = 0;
    let mut slot: Fmi3FmuState = null_mut();
    assert_eq!(unsafe { fmi3DeserializeFMUState(i, bytes.as_ptr(), bytes.len(), &mut slot) }, Status::Error);
    assert_eq!(unsafe { fmi3Terminate(i) }, Status::Ok);
    assert_eq!(unsafe { fmi3Reset(i) }, Status::Ok);
    fmu.clear_log();
    drop(fmu);
    checksum
}

fn main() {
    let cycles: usize = std::env::args().nth(1).and_then(|n| n.parse().ok()).unwrap_or(10_000);
    let plan: Vec<(&'static Description, Kind)> =
        fmi3::every_fmu().flat_map(|d| fmi3::kinds(d).into_iter().map(move |k| (d, k))).collect();
    let mut checksum = 0.0;
    for n in 0..cycles {
        let (d, kind) = plan[n % plan.len()];
        checksum += cycle(d, kind);
        if cycles >= 10 && (n + 1) % (cycles / 10) == 0 {
            eprintln!("leak_cycles_fmi3: {} / {cycles}", n + 1);
        }
    }
    println!(
        "leak_cycles_fmi3: {cycles} FMI 3.0 cycles done over {} FMU and interface pairs (checksum {checksum:.6})",
        plan.len()
    );
}
