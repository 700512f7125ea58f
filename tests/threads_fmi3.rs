//! FMI 3.0 instances on several threads at once give the same numbers, bit for
//! bit, as the same runs one after another (issue 17; the FMI 2.0 test is
//! `instances_on_threads_match_the_serial_run` in `tests/fmi2_abi.rs`): every
//! FMU, as Co-Simulation (with measurement noise where the FMU has it),
//! Co-Simulation with event mode and early return (stopping at each sample,
//! through Event Mode), Model Exchange (time events, derivatives and
//! outputs at a spread of states) and Scheduled Execution (HelicopterControllerSE,
//! an activation per tick), each with two different inputs, all started
//! together on their own threads.

#[path = "common/fmi3.rs"]
mod fmi3;

use fmi3::api::*;

use fmi3::{real_outputs, Family, Fmi3, Kind};
use heli_fmu::description::{Causality, Description};
use std::sync::{Arc, Barrier};

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// One run: the outputs' bits after every exchange (and the derivatives' in Model Exchange).
fn run(d: &'static Description, kind: Kind, input: f64, start: Option<&Barrier>) -> Vec<Vec<u64>> {
    let mut fmu = Fmi3::new(d, kind);
    if let Some(noise) = d.variables.by_name("noise_std[1]") {
        // Noise on (the whole array noise_std): the random stream must not be shared between instances.
        let array = d.fmi3.variables.iter().find(|v| v.elements.contains(&noise.value_reference)).unwrap();
        let values: Vec<f64> = array.elements.iter().map(|_| 0.05).collect();
        assert_eq!(fmu.set_f64(&[array.value_reference], &values), Status::Ok, "{}", fmu.last_message());
    }
    if let Some(barrier) = start {
        barrier.wait();
    }
    fmu.init();
    let inputs: Vec<u32> =
        fmi3::vars(d, Causality::Input, Family::Float64).iter().filter(|v| v.n() == 1).map(|v| v.vr).collect();
    let (outputs, n_outputs) = real_outputs(d);
    let held = vec![input; inputs.len()];
    assert_eq!(fmu.set_f64(&inputs, &held), Status::Ok);
    let mut trace = Vec::new();
    match kind {
        Kind::ScheduledExecution => {
            for k in 0..200 {
                let t = k as f64 * fmu.interval();
                assert_eq!(fmu.activate(t), Status::Ok, "{}", fmu.last_message());
                trace.push(bits(&fmu.get_f64(&outputs, n_outputs).1));
            }
        }
        Kind::CoSimulation => {
            for _ in 0..200 {
                assert_eq!(fmu.step(0.01).0, Status::Ok, "{}", fmu.last_message());
                trace.push(bits(&fmu.get_f64(&outputs, n_outputs).1));
            }
        }
        Kind::CoSimulationWithEvents => {
            assert_eq!(fmu.update_discrete_states().0, Status::Ok);
            assert_eq!(unsafe { fmi3EnterStepMode(fmu.instance) }, Status::Ok);
            while fmu.time < 2.0 {
                let (status, early, _, last) = fmu.step(0.035);
                assert_eq!(status, Status::Ok, "{}", fmu.last_message());
                if early {
                    assert_eq!(unsafe { fmi3EnterEventMode(fmu.instance) }, Status::Ok);
                    assert_eq!(fmu.update_discrete_states().0, Status::Ok);
                    assert_eq!(unsafe { fmi3EnterStepMode(fmu.instance) }, Status::Ok);
                }
                let mut row = bits(&fmu.get_f64(&outputs, n_outputs).1);
                row.push(last.to_bits());
                trace.push(row);
            }
        }
        Kind::ModelExchange => {
            let nx = d.variables.n_continuous_states();
            let (status, mut next) = fmu.update_discrete_states();
            assert_eq!(status, Status::Ok);
            assert_eq!(unsafe { fmi3EnterContinuousTimeMode(fmu.instance) }, Status::Ok);
            let mut x = vec![0.0; nx];
            let mut dx = vec![0.0; nx];
            unsafe { assert_eq!(fmi3GetContinuousStates(fmu.instance, x.as_mut_ptr(), nx), Status::Ok) };
            for k in 1..=400 {
                let t = k as f64 * 1e-3;
                if next.is_some_and(|e| t >= e - 1e-12) {
                    unsafe {
                        assert_eq!(fmi3SetTime(fmu.instance, next.unwrap()), Status::Ok);
                        assert_eq!(fmi3EnterEventMode(fmu.instance), Status::Ok);
                    }
                    let (status, n) = fmu.update_discrete_states();
                    assert_eq!(status, Status::Ok, "{}", fmu.last_message());
                    next = n;
                    assert_eq!(unsafe { fmi3EnterContinuousTimeMode(fmu.instance) }, Status::Ok);
                }
                for (j, xj) in x.iter_mut().enumerate() {
                    *xj = 0.01 * ((k * (j + 1)) as f64).sin();
                }
                unsafe {
                    assert_eq!(fmi3SetTime(fmu.instance, t), Status::Ok);
                    assert_eq!(fmi3SetContinuousStates(fmu.instance, x.as_ptr(), nx), Status::Ok);
                    assert_eq!(fmi3GetContinuousStateDerivatives(fmu.instance, dx.as_mut_ptr(), nx), Status::Ok);
                }
                let mut row = bits(&dx);
                row.extend(bits(&fmu.get_f64(&outputs, n_outputs).1));
                trace.push(row);
            }
        }
    }
    trace
}

#[test]
fn fmi3_instances_on_threads_match_the_serial_run() {
    let runs: Vec<(&'static Description, Kind, f64)> = fmi3::every_fmu()
        .flat_map(|d| fmi3::kinds(d).into_iter().flat_map(move |k| [(d, k, 0.01), (d, k, 0.02)]))
        .collect();
    let serial: Vec<Vec<Vec<u64>>> = runs.iter().map(|&(d, k, u)| run(d, k, u, None)).collect();
    assert!(serial.iter().all(|trace| trace.len() >= 57), "every run exchanged values");
    // The two inputs give different numbers (so a mix-up between instances would show).
    for (pair, r) in serial.chunks(2).zip(runs.chunks(2)) {
        if !fmi3::vars(r[0].0, Causality::Input, Family::Float64).is_empty() {
            assert_ne!(pair[0], pair[1], "{} {:?}", r[0].0.model_identifier(), r[0].1);
        }
    }
    let barrier = Arc::new(Barrier::new(runs.len()));
    let threads: Vec<_> = runs
        .iter()
        .map(|&(d, k, u)| {
            let barrier = Arc::clone(&barrier);
            std::thread::spawn(move || run(d, k, u, Some(&barrier)))
        })
        .collect();
    let parallel: Vec<Vec<Vec<u64>>> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    for (k, (a, b)) in serial.iter().zip(&parallel).enumerate() {
        assert!(
            a == b,
            "{} {:?} input {}: the threaded run differs",
            runs[k].0.model_identifier(),
            runs[k].1,
            runs[k].2
        );
    }
}
