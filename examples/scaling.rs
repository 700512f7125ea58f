//! Scaling figures for BENCHMARKS.md (issue 6): the cost of a 100 s run as the
//! step shrinks, and resident memory for 1, 100 and 10,000 live instances.
//! `cargo run --release --example scaling`

#[path = "../tests/common/callbacks.rs"]
mod callbacks;
use heli_fmu::control::discretize::Discretization;
use heli_fmu::description::helicopter;
use heli_fmu::fmi2::exports::*;
use heli_fmu::sim::{Config, Simulation};
use nalgebra::SVector;
use std::ffi::CString;
use std::hint::black_box;
use std::ptr::null;
use std::time::Instant;

fn instance() -> Fmi2Component {
    instance_with_u_ref(10.0)
}

fn instance_with_u_ref(u_ref_value: f64) -> Fmi2Component {
    let name = CString::new("scaling").unwrap();
    let guid = CString::new(helicopter().guid).unwrap();
    unsafe {
        let c = fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), callbacks::quiet(), 0, 0);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
        let u_ref = helicopter().variables.by_name("u_ref").unwrap().value_reference;
        assert_eq!(fmi2SetReal(c, &u_ref, 1, &u_ref_value), Status::Ok);
        c
    }
}

fn resident_kib() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap_or(0)
}

/// Per-step cost while the state decays towards zero: the FMU flushes
/// subnormals; a plain loop on subnormal data shows what that avoids.
fn subnormals() {
    println!("| regulating to zero after a 1 s lateral-cyclic pulse, h = 0.01 s (the first window includes the first discretisation) | per step | smallest nonzero |x_i| at the window's end |");
    println!("|---|---|---|");
    let c = instance_with_u_ref(0.0);
    let pilot_lat = helicopter().variables.by_name("pilot_lat").unwrap().value_reference;
    let u_vr = helicopter().variables.by_name("u").unwrap().value_reference;
    let h = 0.01;
    let mut n = 0u64;
    for (window_end, pulse) in
        [(1.0, 0.01), (500.0, 0.0), (1000.0, 0.0), (1500.0, 0.0), (2000.0, 0.0), (2500.0, 0.0), (3000.0, 0.0)]
    {
        unsafe { fmi2SetReal(c, &pilot_lat, 1, &pulse) };
        let start = Instant::now();
        let first = n;
        while (n as f64) * h < window_end - 1e-9 {
            assert_eq!(unsafe { fmi2DoStep(c, n as f64 * h, h, 1) }, Status::Ok);
            n += 1;
        }
        let per_step = start.elapsed().as_secs_f64() * 1e9 / (n - first) as f64;
        let mut states = [0.0; 13];
        let vrs: Vec<u32> = (u_vr..u_vr + 13).collect();
        unsafe { fmi2GetReal(c, vrs.as_ptr(), 13, states.as_mut_ptr()) };
        let smallest = states.iter().map(|v| v.abs()).filter(|&v| v > 0.0).fold(f64::INFINITY, f64::min);
        let smallest = if smallest.is_finite() { format!("{smallest:.3e}") } else { "all zero".into() };
        println!("| t up to {window_end} s | {per_step:.1} ns | {smallest} |");
    }
    unsafe { fmi2FreeInstance(c) };
    let sim = Simulation::new(Config::default(), 0.0).unwrap();
    let step = Discretization::new(&sim.system_matrix(), &sim.plant().exogenous_matrix(), 0.01).unwrap();
    let e = SVector::<f64, 7>::zeros();
    for (label, start_value) in [("normal numbers", 1e-3), ("subnormal numbers (no flush)", 1e-310)] {
        let mut x = SVector::<f64, 13>::from_element(start_value);
        let steps = 1_000_000;
        let start = Instant::now();
        for _ in 0..steps {
            x = black_box(&step.phi) * x + black_box(&step.gamma) * black_box(&e);
            // Keep the data in the chosen range (the loop would decay it).
            if x.amax() < start_value * 1e-3 || !x.amax().is_normal() {
                x = SVector::from_element(start_value);
            }
        }
        black_box(&x);
        println!("| plain loop on {label} | {:.1} ns | |", start.elapsed().as_secs_f64() * 1e9 / steps as f64);
    }
    println!();
}

fn main() {
    subnormals();
    println!("| h (s) | steps | wall time of a 100 s run | per step |");
    println!("|---|---|---|---|");
    for h in [0.1f64, 0.01, 1e-3, 1e-4] {
        let c = instance();
        let steps = (100.0 / h).round() as u64;
        let start = Instant::now();
        for n in 0..steps {
            assert_eq!(unsafe { fmi2DoStep(c, n as f64 * h, h, 1) }, Status::Ok);
        }
        let elapsed = start.elapsed();
        println!(
            "| {h} | {steps} | {:.3} ms | {:.1} ns |",
            elapsed.as_secs_f64() * 1e3,
            elapsed.as_secs_f64() * 1e9 / steps as f64
        );
        unsafe { fmi2FreeInstance(c) };
    }
    println!();
    println!("| live instances (initialized, stepped once) | RSS | RSS growth per instance |");
    println!("|---|---|---|");
    let base = resident_kib();
    for count in [1usize, 100, 10_000] {
        let instances: Vec<Fmi2Component> = (0..count)
            .map(|_| {
                let c = instance();
                assert_eq!(unsafe { fmi2DoStep(c, 0.0, 0.01, 1) }, Status::Ok);
                c
            })
            .collect();
        let rss = resident_kib();
        println!(
            "| {count} | {:.1} MiB | {:.2} KiB |",
            rss as f64 / 1024.0,
            (rss.saturating_sub(base)) as f64 / count as f64
        );
        for c in instances {
            unsafe { fmi2FreeInstance(c) };
        }
    }
}
