//! The cost of one Model Exchange right-hand-side round (issue 12: ≤ 2× a plain
//! 13×13 matrix–vector product plus the input term): `fmi2SetTime` +
//! `fmi2SetContinuousStates` + `fmi2GetDerivatives` of `Helicopter.fmu`
//! (forward flight, continuous LQR, `u_ref = 10`) through the C ABI.
//!
//! - `me_cost fmu N`: N rounds through the C ABI;
//! - `me_cost core N`: N rounds of the simulation's own calls, no C ABI;
//! - `me_cost baseline N`: N plain products `F x + G e` on the same data
//!   (F = A − B K 13×13, G 13×7, nalgebra static matrices): the least any
//!   right-hand side of this system costs;
//! - `me_cost wall N R`: R alternating rounds of N of each mode, the median
//!   wall clock per call of each, and the ratios.
//!
//! Instruction counts: `valgrind --tool=callgrind --callgrind-out-file=/dev/null
//! me_cost MODE N` for two N, divided by their difference (BENCHMARKS.md). The
//! `fmu` rounds run under a counting allocator and fail if they allocate.

#[path = "../tests/common/callbacks.rs"]
mod callbacks;
use heli_fmu::description::helicopter;
use heli_fmu::fmi2::exports::*;
use heli_fmu::sim::{Config, Simulation};
use nalgebra::SVector;
use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::CString;
use std::hint::black_box;
use std::ptr::null;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

/// The system allocator, counting allocations: the rounds must make none.
struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

const NX: usize = 13;
/// Time advance per round (s): an integrator's small steps, no event crossed.
const H: f64 = 1e-5;

/// A few state vectors to cycle through, so nothing is constant.
fn states() -> [[f64; NX]; 4] {
    let mut all = [[0.0; NX]; 4];
    for (j, x) in all.iter_mut().enumerate() {
        for (k, v) in x.iter_mut().enumerate() {
            *v = 0.01 * ((k * 3 + j * 5) % 7) as f64 - 0.03;
        }
    }
    all
}

fn fmu(rounds: u64) -> f64 {
    let xs = states();
    let mut dx = [0.0; NX];
    let mut checksum = 0.0;
    unsafe {
        let name = CString::new("me-cost").unwrap();
        let guid = CString::new(helicopter().guid).unwrap();
        let c = fmi2Instantiate(name.as_ptr(), FMI2_MODEL_EXCHANGE, guid.as_ptr(), null(), callbacks::quiet(), 0, 0);
        assert!(!c.is_null());
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(c);
        fmi2SetReal(c, &helicopter().variables.by_name("u_ref").unwrap().value_reference, 1, &10.0);
        fmi2ExitInitializationMode(c);
        let mut info = EventInfo {
            new_discrete_states_needed: 0,
            terminate_simulation: 0,
            nominals_of_continuous_states_changed: 0,
            values_of_continuous_states_changed: 0,
            next_event_time_defined: 0,
            next_event_time: 0.0,
        };
        assert_eq!(fmi2NewDiscreteStates(c, &mut info), Status::Ok);
        assert_eq!(fmi2EnterContinuousTimeMode(c), Status::Ok);
        let allocations = ALLOCATIONS.load(Ordering::Relaxed);
        let start = Instant::now();
        for n in 0..rounds {
            let x = &xs[(n % 4) as usize];
            assert_eq!(fmi2SetTime(c, black_box(n as f64 * H)), Status::Ok);
            assert_eq!(fmi2SetContinuousStates(c, black_box(x.as_ptr()), NX), Status::Ok);
            assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), NX), Status::Ok);
            checksum += black_box(&dx)[0];
        }
        let elapsed = start.elapsed().as_secs_f64();
        let made = ALLOCATIONS.load(Ordering::Relaxed) - allocations;
        assert_eq!(made, 0, "{made} allocations in {rounds} rounds: the hot path must not allocate");
        fmi2FreeInstance(c);
        black_box(checksum);
        elapsed
    }
}

fn simulation() -> Simulation {
    let mut sim = Simulation::new(Config::default(), 0.0).unwrap();
    sim.set_reference(0, 10.0).unwrap();
    sim
}

fn core(rounds: u64) -> f64 {
    let xs = states();
    let mut sim = simulation();
    let mut dx = [0.0; NX];
    let mut checksum = 0.0;
    let start = Instant::now();
    for n in 0..rounds {
        let x = &xs[(n % 4) as usize];
        sim.set_exchange_time(black_box(n as f64 * H)).unwrap();
        sim.set_exchange_states(black_box(x)).unwrap();
        sim.exchange_derivatives(&mut dx);
        checksum += black_box(&dx)[0];
    }
    let elapsed = start.elapsed().as_secs_f64();
    black_box(checksum);
    elapsed
}

fn baseline(rounds: u64) -> f64 {
    let sim = simulation();
    let (f, g) = sim.system();
    let e = *sim.held_input();
    let xs = states().map(SVector::<f64, NX>::from);
    let mut checksum = 0.0;
    let start = Instant::now();
    for n in 0..rounds {
        let x = black_box(&xs[(n % 4) as usize]);
        #[allow(clippy::op_ref)]
        let mut dx = black_box(&g) * black_box(&e);
        dx.gemv(1.0, black_box(&f), x, 1.0);
        checksum += black_box(&dx)[0];
    }
    let elapsed = start.elapsed().as_secs_f64();
    black_box(checksum);
    elapsed
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let mode = std::env::args().nth(1).unwrap_or_else(|| "fmu".into());
    let rounds: u64 = std::env::args().nth(2).and_then(|n| n.parse().ok()).unwrap_or(100_000);
    match mode.as_str() {
        "fmu" => {
            fmu(rounds);
        }
        "core" => {
            core(rounds);
        }
        "baseline" => {
            baseline(rounds);
        }
        "wall" => {
            let repeats: usize = std::env::args().nth(3).and_then(|n| n.parse().ok()).unwrap_or(7);
            let (mut f, mut c, mut b) = (Vec::new(), Vec::new(), Vec::new());
            for _ in 0..repeats {
                f.push(fmu(rounds) / rounds as f64 * 1e9);
                c.push(core(rounds) / rounds as f64 * 1e9);
                b.push(baseline(rounds) / rounds as f64 * 1e9);
            }
            let (f, c, b) = (median(f), median(c), median(b));
            println!("wall clock per round, median of {repeats} alternating runs of {rounds}:");
            println!("fmu      {f:8.1} ns  (fmi2SetTime + fmi2SetContinuousStates + fmi2GetDerivatives)");
            println!(
                "core     {c:8.1} ns  (Simulation::set_exchange_time + set_exchange_states + exchange_derivatives)"
            );
            println!("baseline {b:8.1} ns  (F x + G e)");
            println!("ratio fmu / baseline {:.2}, core / baseline {:.2}", f / b, c / b);
        }
        other => panic!("unknown mode {other}: fmu | core | baseline | wall"),
    }
}
