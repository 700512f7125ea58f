//! Criterion benchmarks of the FMU through its C ABI (issue 6), next to a plain
//! fixed-size baseline doing the same 13×13 + 13×4 product on the same data.
//!
//! Run: `cargo bench --bench fmu`; figures go to BENCHMARKS.md.

#[path = "../tests/common/callbacks.rs"]
mod callbacks;
use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use heli_fmu::control::digital::{digital_lqr, ControlDelay};
use heli_fmu::control::discretize::Discretization;
use heli_fmu::control::lqr::{lqr, paper_weights};
use heli_fmu::control::weights::{BRYSON_Q_DIAG, BRYSON_R_DIAG};
use heli_fmu::description::helicopter;
use heli_fmu::description::Causality;
use heli_fmu::fmi2::exports::*;
use heli_fmu::fmi3::exports::*;
use heli_fmu::fmi3::stepping::fmi3DoStep;
use heli_fmu::model::{FlightCondition, Plant, Variant};
use heli_fmu::sim::{Config, Simulation};
use nalgebra::{SMatrix, SVector};
use std::ffi::CString;
use std::hint::black_box;
use std::ptr::{null, null_mut};

fn vr(name: &str) -> u32 {
    helicopter().variables.by_name(name).unwrap().value_reference
}

/// An initialized instance with `u_ref = 10`, optionally with noise on every state.
fn instance(noise: bool) -> Fmi2Component {
    let name = CString::new("bench").unwrap();
    let guid = CString::new(helicopter().guid).unwrap();
    unsafe {
        let c = fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), callbacks::quiet(), 0, 0);
        assert!(!c.is_null());
        if noise {
            for k in 1..=13 {
                assert_eq!(fmi2SetReal(c, &vr(&format!("noise_std[{k}]")), 1, &0.01), Status::Ok);
            }
        }
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
        assert_eq!(fmi2SetReal(c, &vr("u_ref"), 1, &10.0), Status::Ok);
        c
    }
}

/// An initialized FMI 3.0 Co-Simulation instance with `u_ref = 10`, noise off.
fn fmi3_instance() -> heli_fmu::fmi3::types::Fmi3Instance {
    use heli_fmu::fmi3::values::fmi3SetFloat64;
    let name = CString::new("bench3").unwrap();
    let token = CString::new(helicopter().fmi3.instantiation_token).unwrap();
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
        assert_eq!(fmi3ExitInitializationMode(c), Status::Ok);
        assert_eq!(fmi3SetFloat64(c, &vr("u_ref"), 1, &10.0, 1), Status::Ok);
        c
    }
}

fn do_step(c: &mut Criterion) {
    let h = 1e-3;
    let mut group = c.benchmark_group("step");
    for (label, noise) in [("fmi2DoStep cached, noise off", false), ("fmi2DoStep cached, noise on", true)] {
        let fmu = instance(noise);
        // Communication points as n·h, as fmpy and fmusim compute them.
        let mut n = 0u64;
        group.bench_function(label, |b| {
            b.iter(|| {
                let status = unsafe { fmi2DoStep(fmu, n as f64 * h, h, 1) };
                n += 1;
                black_box(status)
            })
        });
        unsafe { fmi2FreeInstance(fmu) };
    }
    // The same through the FMI 3.0 ABI (issue 17), in the same group and run.
    let fmu = fmi3_instance();
    let mut n = 0u64;
    group.bench_function("fmi3DoStep cached, noise off", |b| {
        b.iter(|| {
            let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
            let status =
                unsafe { fmi3DoStep(fmu, n as f64 * h, h, 1, &mut event, &mut terminate, &mut early, &mut last) };
            n += 1;
            black_box(status)
        })
    });
    unsafe { fmi3FreeInstance(fmu) };
    // The core without the C ABI.
    let mut sim = Simulation::new(Config::default(), 0.0).unwrap();
    sim.set_reference(0, 10.0).unwrap();
    let mut n = 0u64;
    group.bench_function("Simulation::step_to (no C ABI), noise off", |b| {
        b.iter(|| {
            n += 1;
            black_box(sim.step_to(n as f64 * h)).unwrap();
        })
    });
    // The baseline: the same product on the same data, in a plain loop.
    let sim = Simulation::new(Config::default(), 0.0).unwrap();
    let step = Discretization::new(&sim.system_matrix(), &sim.plant().exogenous_matrix(), h).unwrap();
    let (phi, gamma): (SMatrix<f64, 13, 13>, SMatrix<f64, 13, 7>) = (step.phi, step.gamma);
    let mut x = SVector::<f64, 13>::from_element(0.1);
    let e = SVector::<f64, 7>::from_element(0.01);
    group.bench_function("baseline: x = Phi x + Gamma e", |b| {
        b.iter(|| {
            x = black_box(&phi) * x + black_box(&gamma) * black_box(&e);
            black_box(&x);
        })
    });
    group.finish();
}

fn setup_costs(c: &mut Criterion) {
    let mut group = c.benchmark_group("setup");
    let plant = Plant::new(FlightCondition::Forward, Variant::Paper);
    let (q, r) = paper_weights();
    group.bench_function("CARE/LQR solve (forward, paper)", |b| {
        b.iter(|| lqr(black_box(&plant.a), &plant.b, &q, &r).unwrap())
    });
    // Issue 10: the digital design at initialization (Van Loan's sampled cost + DARE), ≤ 1 ms.
    let bryson_q = SMatrix::<f64, 13, 13>::from_diagonal(&SVector::from(BRYSON_Q_DIAG));
    let bryson_r = SMatrix::<f64, 4, 4>::from_diagonal(&SVector::from(BRYSON_R_DIAG));
    for (label, delay) in [("delay 0", ControlDelay::None), ("delay 1", ControlDelay::OneSample)] {
        group.bench_function(format!("digital design (Van Loan + DARE), Bryson, 100 Hz, {label}"), |b| {
            b.iter(|| digital_lqr(black_box(&plant.a), &plant.b, &bryson_q, &bryson_r, 0.01, delay).unwrap())
        });
    }
    group.bench_function("digital design, the paper's Q and R, 100 Hz, delay 1", |b| {
        b.iter(|| digital_lqr(black_box(&plant.a), &plant.b, &q, &r, 0.01, ControlDelay::OneSample).unwrap())
    });
    let sim = Simulation::new(Config::default(), 0.0).unwrap();
    group.bench_function("expm discretisation (17x17, h = 1 ms)", |b| {
        b.iter(|| {
            Discretization::new(black_box(&sim.system_matrix()), &sim.plant().exogenous_matrix(), black_box(1e-3))
                .unwrap()
        })
    });
    group.bench_function("instantiate + setup + init (CARE) + free", |b| {
        b.iter(|| unsafe {
            let fmu = instance(false);
            fmi2FreeInstance(black_box(fmu));
        })
    });
    group.bench_function("instantiate + setup + init, digital (Bryson, 100 Hz, delay 1) + free", |b| {
        b.iter(|| unsafe {
            let name = CString::new("bench").unwrap();
            let guid = CString::new(helicopter().guid).unwrap();
            let c = fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), callbacks::quiet(), 0, 0);
            for (variable, value) in [("controller_type", 2), ("weights", 2), ("control_delay", 1)] {
                assert_eq!(fmi2SetInteger(c, &vr(variable), 1, &value), Status::Ok);
            }
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
            fmi2FreeInstance(black_box(c));
        })
    });
    group.bench_function("first fmi2DoStep with a new step size", |b| {
        b.iter_batched(
            || instance(false),
            |fmu| unsafe {
                assert_eq!(fmi2DoStep(fmu, 0.0, 1e-3, 1), Status::Ok);
                fmi2FreeInstance(fmu);
            },
            BatchSize::SmallInput,
        )
    });
    group.finish();
}

fn state_and_values(c: &mut Criterion) {
    let mut group = c.benchmark_group("state");
    let fmu = instance(true);
    unsafe { fmi2DoStep(fmu, 0.0, 1e-3, 1) };
    let mut state: Fmi2FmuState = null_mut();
    group.bench_function("fmi2GetFMUstate (reused)", |b| {
        b.iter(|| unsafe { black_box(fmi2GetFMUstate(fmu, &mut state)) })
    });
    group.bench_function("fmi2SetFMUstate", |b| b.iter(|| unsafe { black_box(fmi2SetFMUstate(fmu, state)) }));
    let mut size = 0;
    unsafe { fmi2SerializedFMUstateSize(fmu, state, &mut size) };
    let mut blob = vec![0 as Fmi2Byte; size];
    group.bench_function("fmi2SerializeFMUstate", |b| {
        b.iter(|| unsafe { black_box(fmi2SerializeFMUstate(fmu, state, blob.as_mut_ptr(), size)) })
    });
    let mut restored: Fmi2FmuState = null_mut();
    group.bench_function("fmi2DeSerializeFMUstate (reused)", |b| {
        b.iter(|| unsafe { black_box(fmi2DeSerializeFMUstate(fmu, blob.as_ptr(), size, &mut restored)) })
    });
    let outputs: Vec<u32> = helicopter()
        .variables
        .all()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.value_reference)
        .collect();
    let mut values = vec![0.0; outputs.len()];
    group.bench_function("fmi2GetReal of all 17 outputs", |b| {
        b.iter(|| unsafe { black_box(fmi2GetReal(fmu, outputs.as_ptr(), outputs.len(), values.as_mut_ptr())) })
    });
    unsafe {
        fmi2FreeFMUstate(fmu, &mut state);
        fmi2FreeFMUstate(fmu, &mut restored);
        fmi2FreeInstance(fmu);
    }
    group.finish();
}

criterion_group!(benches, do_step, setup_costs, state_and_values);
criterion_main!(benches);
