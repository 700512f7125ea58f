//! Saved FMU states (issue 13, item 4), through the C ABI, for every FMU:
//!
//! - after running with every parameter and input moved off its start value,
//!   a state serialised and deserialised into a fresh instance carries them
//!   all: each reads back as set (bit for bit), with the outputs and the time;
//! - a blob written by one process and restored in another continues bit for
//!   bit: the test runs its own executable a second time (the ignored test
//!   `child_writes_a_state_blob`, selected by name) to write the blob and the
//!   outputs of its continuation; this process restores the blob in a fresh
//!   instance and continues;
//! - rollback after the step-size cache has evicted the discretisations held
//!   when the state was saved: it holds `CACHE_SLOTS` (8); after saving, steps
//!   of 10+ distinct sizes (and ones equal to a saved size only up to the
//!   importer rounding that shares a slot) are made, the state restored, and
//!   the same steps replayed, bit for bit — in the same instance and in a fresh
//!   one.

#[path = "common/callbacks.rs"]
mod callbacks;
use heli_fmu::control::discretize::CACHE_SLOTS;
use heli_fmu::description::{Causality, Description, Start, ValueType, Variable};
use heli_fmu::fmi2::exports::*;
use heli_fmu::models;
use std::ffi::CString;
use std::ptr::{null, null_mut};

struct Fmu {
    d: &'static Description,
    c: Fmi2Component,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

impl Fmu {
    fn new(d: &'static Description) -> Fmu {
        let name = CString::new("saved").unwrap();
        let guid = CString::new(d.guid).unwrap();
        let c = unsafe {
            fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), callbacks::quiet(), 0, 0)
        };
        assert!(!c.is_null());
        Fmu { d, c }
    }

    fn id(&self) -> &'static str {
        self.d.model_identifier()
    }

    fn variable(&self, name: &str) -> &'static Variable {
        self.d.variables.by_name(name).unwrap_or_else(|| panic!("{} has no {name}", self.id()))
    }

    fn set(&self, v: &Variable, value: Start) {
        let vr = v.value_reference;
        let status = unsafe {
            match value {
                Start::Real(x) => fmi2SetReal(self.c, &vr, 1, &x),
                Start::Integer(n) => fmi2SetInteger(self.c, &vr, 1, &n),
                Start::Boolean(b) => fmi2SetBoolean(self.c, &vr, 1, &(b as Fmi2Boolean)),
                other => panic!("{}: these FMUs have no start {other:?}", v.name),
            }
        };
        assert_eq!(status, Status::Ok, "{}: set {} = {value:?}", self.id(), v.name);
    }

    fn set_named(&self, name: &str, value: Start) {
        self.set(self.variable(name), value);
    }

    /// `v` as the FMU gives it (step complete: every variable may be read).
    fn read(&self, v: &Variable) -> Start {
        let vr = v.value_reference;
        unsafe {
            match v.value_type {
                ValueType::Real => {
                    let mut x = f64::NAN;
                    assert_eq!(fmi2GetReal(self.c, &vr, 1, &mut x), Status::Ok, "{}", v.name);
                    Start::Real(x)
                }
                ValueType::Integer | ValueType::Enumeration(_) => {
                    let mut n = 0;
                    assert_eq!(fmi2GetInteger(self.c, &vr, 1, &mut n), Status::Ok, "{}", v.name);
                    Start::Integer(n)
                }
                ValueType::Boolean => {
                    let mut b = -1;
                    assert_eq!(fmi2GetBoolean(self.c, &vr, 1, &mut b), Status::Ok, "{}", v.name);
                    Start::Boolean(b != FMI2_FALSE)
                }
                other => panic!("{}: these FMUs have no {other:?} variables", v.name),
            }
        }
    }

    fn initialize(&self, start: f64) {
        assert_eq!(unsafe { fmi2SetupExperiment(self.c, 0, 0.0, start, 0, 0.0) }, Status::Ok);
        assert_eq!(unsafe { fmi2EnterInitializationMode(self.c) }, Status::Ok);
        assert_eq!(unsafe { fmi2ExitInitializationMode(self.c) }, Status::Ok, "{}: initialization", self.id());
    }

    fn time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(unsafe { fmi2GetRealStatus(self.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) }, Status::Ok);
        t
    }

    fn step(&self, h: f64) {
        let t = self.time();
        assert_eq!(unsafe { fmi2DoStep(self.c, t, h, 0) }, Status::Ok, "{}: step {h:e} at {t}", self.id());
    }

    /// Every Real output and the time, as bits.
    fn output_bits(&self) -> Vec<u64> {
        let outputs: Vec<u32> = self
            .d
            .variables
            .all()
            .iter()
            .filter(|v| v.causality == Causality::Output && v.value_type == ValueType::Real)
            .map(|v| v.value_reference)
            .collect();
        let mut values = vec![f64::NAN; outputs.len()];
        assert_eq!(unsafe { fmi2GetReal(self.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()) }, Status::Ok);
        values.push(self.time());
        values.iter().map(|v| v.to_bits()).collect()
    }

    fn save(&self) -> Fmi2FmuState {
        let mut state: Fmi2FmuState = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut state) }, Status::Ok);
        state
    }

    fn restore(&self, state: Fmi2FmuState) {
        assert_eq!(unsafe { fmi2SetFMUstate(self.c, state) }, Status::Ok, "{}: fmi2SetFMUstate", self.id());
    }

    fn serialize(&self, state: Fmi2FmuState) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(self.c, state, &mut size) }, Status::Ok);
        let mut bytes = vec![0 as Fmi2Byte; size];
        assert_eq!(unsafe { fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr(), size) }, Status::Ok);
        bytes.into_iter().map(|b| b as u8).collect()
    }

    fn deserialize(&self, bytes: &[u8]) -> Fmi2FmuState {
        let mut state: Fmi2FmuState = null_mut();
        let status = unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), &mut state) };
        assert_eq!(status, Status::Ok, "{}: fmi2DeSerializeFMUstate", self.id());
        state
    }

    fn free(&self, mut state: Fmi2FmuState) {
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut state) }, Status::Ok);
    }
}

fn every_fmu() -> impl Iterator<Item = &'static Description> {
    models::ALL.into_iter().map(|m| m.description())
}

fn settable(d: &'static Description) -> Vec<&'static Variable> {
    let all = d.variables.all().iter();
    all.filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input)).collect()
}

/// A legal value other than the start value.
fn moved(v: &Variable) -> Start {
    match v.start.unwrap_or_else(|| panic!("{} has no start", v.name)) {
        Start::Real(x) => {
            let candidate = if x == 0.0 { 0.01 } else { x * 1.5 };
            Start::Real(if v.max.is_some_and(|max| candidate > max) { x * 0.5 } else { candidate })
        }
        Start::Integer(n) => Start::Integer(match v.value_type {
            ValueType::Enumeration(ty) => ty.items.iter().map(|i| i.value).find(|&i| i != n).expect("two items"),
            _ if v.min.is_some() && v.min == v.max => n,
            _ if v.max.is_some_and(|max| f64::from(n) >= max) => n - 1,
            _ => n + 1,
        }),
        Start::Boolean(b) => Start::Boolean(!b),
        other => panic!("{}: these FMUs have no start {other:?}", v.name),
    }
}

fn same(a: Start, b: Start) -> bool {
    match (a, b) {
        (Start::Real(x), Start::Real(y)) => x.to_bits() == y.to_bits(),
        (a, b) => a == b,
    }
}

#[test]
fn parameters_read_back_after_deserialising_into_a_fresh_instance() {
    for d in every_fmu() {
        let fmu = Fmu::new(d);
        let variables = settable(d);
        let set: Vec<(&Variable, Start)> = variables.iter().map(|v| (*v, moved(v))).collect();
        for &(v, value) in &set {
            fmu.set(v, value);
        }
        fmu.initialize(0.75);
        for _ in 0..30 {
            fmu.step(0.01);
        }
        let state = fmu.save();
        let outputs = fmu.output_bits();
        let bytes = fmu.serialize(state);
        fmu.free(state);

        let fresh = Fmu::new(d);
        let restored = fresh.deserialize(&bytes);
        fresh.restore(restored);
        fresh.free(restored);
        for &(v, value) in &set {
            let read = fresh.read(v);
            assert!(
                same(read, value),
                "{}: {} reads {read:?} after the restore, was set to {value:?}",
                d.model_identifier(),
                v.name
            );
        }
        assert_eq!(fresh.output_bits(), outputs, "{}: outputs and time after the restore", d.model_identifier());
        // And it runs on, as step complete at the saved time.
        fresh.step(0.01);
    }
}

// ------------------------------------------------------------------ two processes

/// The configurations the two-process test runs: every FMU, with what makes
/// its state more than a matrix product (noise, digital controller, inputs).
fn configure(fmu: &Fmu) {
    let real = |name: &str, x: f64| fmu.set_named(name, Start::Real(x));
    let has = |name: &str| fmu.d.variables.by_name(name).is_some();
    match fmu.id() {
        "Helicopter" => {
            fmu.set_named("controller_type", Start::Integer(2));
            fmu.set_named("weights", Start::Integer(2));
            fmu.set_named("control_delay", Start::Integer(1));
            fmu.set_named("noise_seed", Start::Integer(77));
        }
        "Turbulence" => fmu.set_named("seed", Start::Integer(99)),
        _ => {}
    }
    for k in 1..=13 {
        if has(&format!("noise_std[{k}]")) {
            real(&format!("noise_std[{k}]"), 0.002 * k as f64);
        }
    }
}

/// Inputs of step `n` (piecewise constant, different on every step).
fn drive(fmu: &Fmu, n: usize) {
    for (k, v) in fmu.d.variables.all().iter().filter(|v| v.causality == Causality::Input).enumerate() {
        let value = 0.01 * ((n * 7 + k * 3) % 11) as f64 - 0.05;
        let value = if v.name == "u_ref" { 10.0 + value } else { value };
        fmu.set(v, Start::Real(value));
    }
}

/// Steps `from..to` of the shared scenario, outputs as bits after each.
fn continue_run(fmu: &Fmu, from: usize, to: usize) -> Vec<Vec<u64>> {
    (from..to)
        .map(|n| {
            drive(fmu, n);
            fmu.step(0.01);
            fmu.output_bits()
        })
        .collect()
}

const BLOB_FILE: &str = "HELI_STATE_BLOB_FILE";
const BLOB_FMU: &str = "HELI_STATE_BLOB_FMU";

fn write_words(path: &str, rows: &[Vec<u64>]) {
    let text: Vec<String> =
        rows.iter().map(|r| r.iter().map(|w| w.to_string()).collect::<Vec<_>>().join(" ")).collect();
    std::fs::write(path, text.join("\n")).unwrap();
}

fn read_words(path: &str) -> Vec<Vec<u64>> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines().map(|l| l.split(' ').map(|w| w.parse().unwrap()).collect()).collect()
}

/// The writing process of `a_blob_written_by_another_process_continues_bit_for_bit`:
/// runs the scenario of the FMU named in `HELI_STATE_BLOB_FMU` for 40 steps, writes
/// the serialised state to `HELI_STATE_BLOB_FILE` and the outputs of the next 60
/// steps beside it. Without those variables (a plain `cargo test -- --ignored`) it
/// has nothing to do.
#[test]
#[ignore = "run by a_blob_written_by_another_process_continues_bit_for_bit in a second process"]
fn child_writes_a_state_blob() {
    let (Ok(path), Ok(identifier)) = (std::env::var(BLOB_FILE), std::env::var(BLOB_FMU)) else {
        eprintln!("{BLOB_FILE} / {BLOB_FMU} not set: nothing to write");
        return;
    };
    let d = models::by_identifier(&identifier).expect("an FMU of the library").description();
    let fmu = Fmu::new(d);
    configure(&fmu);
    fmu.initialize(0.125);
    continue_run(&fmu, 0, 40);
    let state = fmu.save();
    std::fs::write(&path, fmu.serialize(state)).unwrap();
    fmu.free(state);
    write_words(&format!("{path}.expected"), &continue_run(&fmu, 40, 100));
    println!("pid {} wrote {path}", std::process::id());
}

#[test]
fn a_blob_written_by_another_process_continues_bit_for_bit() {
    let exe = std::env::current_exe().unwrap();
    let dir = std::env::temp_dir().join(format!("heli-state-blob-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for d in every_fmu() {
        let path = dir.join(format!("{}.blob", d.model_identifier()));
        let path = path.to_str().unwrap().to_string();
        let output = std::process::Command::new(&exe)
            .args(["--ignored", "--exact", "child_writes_a_state_blob", "--nocapture", "--test-threads=1"])
            .env(BLOB_FILE, &path)
            .env(BLOB_FMU, d.model_identifier())
            .output()
            .expect("run the writing process");
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert!(
            output.status.success(),
            "{}: the writing process failed:\n{stdout}\n{}",
            d.model_identifier(),
            String::from_utf8_lossy(&output.stderr)
        );
        assert!(stdout.contains("1 passed"), "{}: the writing test did not run:\n{stdout}", d.model_identifier());
        let child_pid = format!("pid {} wrote", std::process::id());
        assert!(!stdout.contains(&child_pid), "the blob must come from another process");
        let blob = std::fs::read(&path).unwrap();
        let expected = read_words(&format!("{path}.expected"));
        assert_eq!(expected.len(), 60);

        let fmu = Fmu::new(d);
        let state = fmu.deserialize(&blob);
        fmu.restore(state);
        fmu.free(state);
        let continued = continue_run(&fmu, 40, 100);
        for (n, (a, b)) in continued.iter().zip(&expected).enumerate() {
            assert_eq!(
                a,
                b,
                "{}: step {} after the restore differs from the writing process",
                d.model_identifier(),
                41 + n
            );
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

// ------------------------------------------------------------------ rollback after the cache evicted the saved sizes

/// The step sizes after the save: one equal to the running step only up to
/// importer rounding (it shares that step's slot while the slot exists), then
/// `CACHE_SLOTS + 4` distinct ones (every saved slot is evicted), then the
/// rounded one again (computed afresh now) and the running step.
fn eviction_steps(h: f64) -> Vec<f64> {
    let rounded = h * (1.0 + 3e-10);
    let mut steps = vec![rounded, h];
    steps.extend((0..CACHE_SLOTS + 4).map(|k| 0.0011 + 0.00037 * k as f64));
    steps.extend([rounded, h, 0.5 * h, rounded]);
    steps
}

fn replay(fmu: &Fmu, steps: &[f64]) -> Vec<Vec<u64>> {
    steps
        .iter()
        .enumerate()
        .map(|(n, &h)| {
            drive(fmu, n);
            fmu.step(h);
            fmu.output_bits()
        })
        .collect()
}

#[test]
fn rollback_after_the_step_size_cache_evicted_the_saved_sizes() {
    assert_eq!(CACHE_SLOTS, 8);
    type Setup = fn(&Fmu);
    let cases: [(&str, Setup); 4] = [
        ("Helicopter", |f| {
            // Continuous loop with noise: steps split at the noise boundaries (more lengths).
            f.set_named("noise_std[1]", Start::Real(0.1));
            f.set_named("noise_std[9]", Start::Real(0.05));
        }),
        ("Helicopter", |f| {
            f.set_named("controller_type", Start::Integer(2));
            f.set_named("weights", Start::Integer(2));
            f.set_named("noise_std[6]", Start::Real(0.002));
        }),
        ("HelicopterPlant", |_| {}),
        ("Turbulence", |_| {}),
    ];
    for (identifier, setup) in cases {
        let d = models::by_identifier(identifier).unwrap().description();
        let fmu = Fmu::new(d);
        setup(&fmu);
        fmu.initialize(0.0);
        for n in 0..25 {
            drive(&fmu, n);
            fmu.step(0.01);
        }
        let state = fmu.save();
        let steps = eviction_steps(0.01);
        assert!(steps.len() > CACHE_SLOTS + 2);
        let first = replay(&fmu, &steps);
        fmu.restore(state);
        let again = replay(&fmu, &steps);
        for (n, (a, b)) in first.iter().zip(&again).enumerate() {
            assert_eq!(a, b, "{identifier}: step {n} (h = {:e}) after the rollback differs", steps[n]);
        }
        // In a fresh instance, through the serialised form.
        let bytes = fmu.serialize(state);
        fmu.free(state);
        let fresh = Fmu::new(d);
        let restored = fresh.deserialize(&bytes);
        fresh.restore(restored);
        fresh.free(restored);
        let elsewhere = replay(&fresh, &steps);
        for (n, (a, b)) in first.iter().zip(&elsewhere).enumerate() {
            assert_eq!(a, b, "{identifier}: step {n} (h = {:e}) in a fresh instance differs", steps[n]);
        }
    }
}

/// The premise of the test above: a step size equal to the running one only up
/// to importer rounding shares its slot, yet computed afresh it is a different
/// discretisation, so a restore that lost the cache layout would not replay bit
/// for bit.
#[test]
fn a_rounded_step_size_shares_a_slot_but_is_a_different_discretisation() {
    use heli_fmu::control::discretize::{same_step, Discretization};
    use heli_fmu::model::{FlightCondition, Plant, Variant};
    let plant = Plant::new(FlightCondition::Forward, Variant::Paper);
    let g = plant.exogenous_matrix();
    let (h, rounded) = (0.01, 0.01 * (1.0 + 3e-10));
    assert!(same_step(h, rounded));
    let exact = Discretization::new(&plant.a, &g, h).unwrap();
    let other = Discretization::new(&plant.a, &g, rounded).unwrap();
    assert_ne!(exact.phi, other.phi);
}

/// The seed parameter of an FMU that draws random numbers.
fn seed_parameter(d: &Description) -> Option<&'static str> {
    ["noise_seed", "seed"].into_iter().find(|name| d.variables.by_name(name).is_some())
}

#[test]
fn a_state_restored_into_an_instance_with_another_seed_continues_with_the_saved_seed() {
    for d in every_fmu() {
        let Some(seed) = seed_parameter(d) else { continue };
        let instance = |value: i32| {
            let fmu = Fmu::new(d);
            configure(&fmu);
            fmu.set_named(seed, Start::Integer(value));
            fmu.initialize(0.0);
            fmu
        };
        // A: seed 5, 30 steps, saved, 30 more.
        let a = instance(5);
        let before_save = continue_run(&a, 0, 30);
        let saved = a.save();
        let blob = a.serialize(saved);
        let continued = continue_run(&a, 30, 60);
        // B: seed 6 runs differently (or the test would prove nothing) ...
        let b = instance(6);
        let own = continue_run(&b, 0, 30);
        assert_ne!(own, before_save, "{}: seeds 5 and 6 draw the same numbers", d.model_identifier());
        // ... until A's state is restored: then it is A, seed and all.
        let restored = b.deserialize(&blob);
        b.restore(restored);
        b.free(restored);
        assert_eq!(b.read(b.variable(seed)), Start::Integer(5), "{}: the seed read back", d.model_identifier());
        let again = b.save();
        assert_eq!(b.serialize(again), blob, "{}: saved again, the state is not A's", d.model_identifier());
        b.free(again);
        assert_eq!(continue_run(&b, 30, 60), continued, "{}: continued after the restore", d.model_identifier());
        // And in place: A itself rolled back continues the same way.
        a.restore(saved);
        a.free(saved);
        assert_eq!(continue_run(&a, 30, 60), continued, "{}: A rolled back", d.model_identifier());
    }
}
