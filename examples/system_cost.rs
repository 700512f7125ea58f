//! The FMUs' own time per communication step of `HelicopterSystem.ssp`: the
//! three FMUs of `heli_fmu::system` instantiated in this process through the C
//! ABI and stepped by a plain fixed-step Jacobi loop that makes exactly the
//! calls a co-simulation engine makes per step (set the connected inputs,
//! `fmi2DoStep`, get the connected outputs). `benches/libcosim_system.py`
//! compares it with libcosim's time per step of the same system.
//!
//! `cargo run --release --example system_cost -- 20000` prints ns per system step.

#[path = "../tests/common/callbacks.rs"]
mod callbacks;
use heli_fmu::description::{self, Description};
use heli_fmu::fmi2::exports::*;
use heli_fmu::ssp::Value;
use heli_fmu::system::{self, CONTROLLER, PLANT, STEP, TURBULENCE};
use std::ffi::CString;
use std::ptr::null;
use std::time::Instant;

struct Element {
    name: &'static str,
    description: &'static Description,
    c: Fmi2Component,
}

fn main() {
    let steps: usize = std::env::args().nth(1).and_then(|n| n.parse().ok()).unwrap_or(20_000);
    let elements: Vec<Element> = [
        (TURBULENCE, description::turbulence()),
        (PLANT, description::plant()),
        (CONTROLLER, description::controller()),
    ]
    .into_iter()
    .map(|(name, description)| {
        let instance = CString::new(name).unwrap();
        let guid = CString::new(description.guid).unwrap();
        let c = unsafe {
            fmi2Instantiate(instance.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), callbacks::quiet(), 0, 0)
        };
        assert!(!c.is_null(), "{name}");
        Element { name, description, c }
    })
    .collect();
    let find = |name: &str| elements.iter().position(|e| e.name == name).unwrap();
    let vr = |e: &Element, variable: &str| e.description.variables.by_name(variable).unwrap().value_reference;
    for p in system::parameters() {
        let e = &elements[find(&p.element)];
        let r = vr(e, &p.name);
        let status = unsafe {
            match p.value {
                Value::Real(x) => fmi2SetReal(e.c, &r, 1, &x),
                Value::Integer(n) => fmi2SetInteger(e.c, &r, 1, &n),
                Value::Boolean(b) => fmi2SetBoolean(e.c, &r, 1, &(b as i32)),
                Value::String(_) => panic!("no String parameters"),
            }
        };
        assert_eq!(status, Status::Ok, "{}.{}", p.element, p.name);
    }
    for e in &elements {
        unsafe {
            assert_eq!(fmi2SetupExperiment(e.c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(e.c), Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(e.c), Status::Ok);
        }
    }
    // Per element, as an engine batches them: one fmi2GetReal of the outputs that
    // feed someone, one fmi2SetReal of the connected inputs.
    let connections = system::connections();
    let mut reads: Vec<Vec<u32>> = vec![Vec::new(); elements.len()];
    let mut writes: Vec<Vec<u32>> = vec![Vec::new(); elements.len()];
    // For each connection: (reading element, slot in its read buffer, writing element, slot).
    let mut routes = Vec::new();
    for c in &connections {
        let (from, to) = (find(&c.start_element), find(&c.end_element));
        reads[from].push(vr(&elements[from], &c.start_connector));
        writes[to].push(vr(&elements[to], &c.end_connector));
        routes.push((from, reads[from].len() - 1, to, writes[to].len() - 1));
    }
    let mut read_values: Vec<Vec<f64>> = reads.iter().map(|r| vec![0.0; r.len()]).collect();
    let mut write_values: Vec<Vec<f64>> = writes.iter().map(|w| vec![0.0; w.len()]).collect();
    let start = Instant::now();
    let mut in_do_step = std::time::Duration::ZERO;
    let mut per_fmu = [std::time::Duration::ZERO; 3];
    for k in 0..steps {
        let t = k as f64 * STEP;
        for (e, (r, v)) in elements.iter().zip(reads.iter().zip(read_values.iter_mut())) {
            assert_eq!(unsafe { fmi2GetReal(e.c, r.as_ptr(), r.len(), v.as_mut_ptr()) }, Status::Ok);
        }
        for &(from, i, to, j) in &routes {
            write_values[to][j] = read_values[from][i];
        }
        for (e, (w, v)) in elements.iter().zip(writes.iter().zip(&write_values)) {
            assert_eq!(unsafe { fmi2SetReal(e.c, w.as_ptr(), w.len(), v.as_ptr()) }, Status::Ok);
        }
        let before = Instant::now();
        for (n, e) in elements.iter().enumerate() {
            let t0 = Instant::now();
            assert_eq!(unsafe { fmi2DoStep(e.c, t, STEP, 1) }, Status::Ok, "{} at {t}", e.name);
            per_fmu[n] += t0.elapsed();
        }
        in_do_step += before.elapsed();
    }
    let elapsed = start.elapsed();
    let mut u = 0.0;
    unsafe { fmi2GetReal(elements[find(PLANT)].c, &vr(&elements[find(PLANT)], "u"), 1, &mut u) };
    for e in &elements {
        unsafe { fmi2FreeInstance(e.c) };
    }
    let per_step = |d: std::time::Duration| d.as_secs_f64() * 1e9 / steps as f64;
    println!(
        "system_cost: {steps} steps, {:.0} ns per system step (3 fmi2GetReal, 3 fmi2SetReal, 3 fmi2DoStep carrying {} \
         connections; u = {u:.3} ft/s at the end)",
        per_step(elapsed),
        connections.len()
    );
    println!(
        "system_cost: fmi2DoStep {:.0} ns in all: {} {:.0} ns, {} {:.0} ns, {} {:.0} ns",
        per_step(in_do_step),
        elements[0].name,
        per_step(per_fmu[0]),
        elements[1].name,
        per_step(per_fmu[1]),
        elements[2].name,
        per_step(per_fmu[2])
    );
}
