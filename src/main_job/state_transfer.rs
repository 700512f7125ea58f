//! One FMU state across platforms (issue 16): a state serialised by one binary
//! of `Helicopter.fmu` (say linux64) is restored by another (win64, under Wine)
//! in a fresh instance, which continues the run. The blob's layout is
//! platform-independent (`src/codec.rs`: little-endian, fixed widths, a format
//! version, the FMU's GUID), so the continuation matches the run that was never
//! interrupted; `tests/python/test_cross_platform.py` compares the two.
//!
//! Also [`bench_do_step`]: `fmi2DoStep` through the loaded library, the same
//! harness on every platform, for BENCHMARKS.md.

use std::fmt::Write as _;
use std::time::Instant;

use super::importer::{Fmu, Instance, VarType};
use super::scenarios::{set_param, Scenario, STEP};

/// The run whose state travels: scenario 5b (Bryson weights, digital 100 Hz,
/// one sample of delay, actuator limits, measurement noise), so that the blob
/// carries the plant, the controller's commands in flight, its sample clock and
/// the noise generator.
pub fn scenario() -> Scenario {
    super::digital::cases().swap_remove(1).scenario
}

/// Step index at which the state is serialised: half way.
pub fn split_step(scenario: &Scenario) -> usize {
    steps(scenario) / 2
}

fn steps(scenario: &Scenario) -> usize {
    (scenario.stop_time / STEP).round() as usize
}

/// Real then Integer outputs: value references and the CSV header.
fn outputs(fmu: &Fmu) -> (Vec<u32>, Vec<u32>, String) {
    let md = &fmu.description;
    let all = md.outputs();
    let reals: Vec<_> = all.iter().filter(|v| v.var_type == VarType::Real).collect();
    let integers: Vec<_> = all.iter().filter(|v| v.var_type == VarType::Integer).collect();
    let header = std::iter::once("time".to_string())
        .chain(reals.iter().chain(&integers).map(|v| v.name.clone()))
        .collect::<Vec<_>>()
        .join(",");
    (
        reals.iter().map(|v| v.value_reference).collect(),
        integers.iter().map(|v| v.value_reference).collect(),
        header + "\n",
    )
}

/// Instantiates, sets `parameters` (all of the scenario's, or none for an
/// instance whose state will be replaced) and initialises.
fn initialised<'f>(fmu: &'f Fmu, scenario: &Scenario, with_parameters: bool) -> Result<Instance<'f>, String> {
    let instance = fmu.instantiate(&scenario.id, false)?;
    if with_parameters {
        for (name, value) in &scenario.parameters {
            set_param(&instance, name, *value)?;
        }
    }
    instance.setup_experiment(0.0, Some(scenario.stop_time))?;
    instance.enter_initialization_mode()?;
    instance.exit_initialization_mode()?;
    Ok(instance)
}

/// Steps `from..to` with the scenario's inputs, one CSV row (round-trip exact) after each step.
fn continue_run(fmu: &Fmu, instance: &Instance, scenario: &Scenario, from: usize, to: usize) -> Result<String, String> {
    let (reals, integers, mut csv) = outputs(fmu);
    let input_vrs =
        scenario.inputs.iter().map(|(n, _)| instance.vr(n, VarType::Real)).collect::<Result<Vec<_>, _>>()?;
    for n in from..to {
        let t = n as f64 * STEP;
        let values: Vec<f64> = scenario.inputs.iter().map(|(_, input)| input.at(t)).collect();
        instance.set_reals(&input_vrs, &values)?;
        instance.do_step(t, STEP)?;
        let _ = write!(csv, "{}", (n + 1) as f64 * STEP);
        for v in instance.get_reals(&reals)? {
            let _ = write!(csv, ",{v}");
        }
        for v in instance.get_integers(&integers)? {
            let _ = write!(csv, ",{v}");
        }
        csv.push('\n');
    }
    Ok(csv)
}

/// Runs the scenario uninterrupted and serialises the state at the split:
/// (the blob, the CSV of every step after the split).
pub fn save(fmu: &Fmu) -> Result<(Vec<u8>, String), String> {
    let scenario = scenario();
    let instance = initialised(fmu, &scenario, true)?;
    let split = split_step(&scenario);
    continue_run(fmu, &instance, &scenario, 0, split)?;
    let blob = instance.serialize_state()?;
    let rest = continue_run(fmu, &instance, &scenario, split, steps(&scenario))?;
    Ok((blob, rest))
}

/// Restores `blob` into a fresh instance with default parameters and runs on
/// from the split: the CSV of every step after it.
pub fn resume(fmu: &Fmu, blob: &[u8]) -> Result<String, String> {
    let scenario = scenario();
    let instance = initialised(fmu, &scenario, false)?;
    instance.restore_state(blob)?;
    continue_run(fmu, &instance, &scenario, split_step(&scenario), steps(&scenario))
}

/// Median wall clock of `fmi2DoStep` (ns per step) over 7 rounds of `steps`
/// steps of h = 1 ms, after 1,000 steps of warm-up: with the default parameters
/// (the paper's continuous LQR, noise off), and with `scenario()`'s (digital,
/// noise on).
pub fn bench_do_step(fmu: &Fmu, steps: usize) -> Result<Vec<(&'static str, f64)>, String> {
    const H: f64 = 1e-3;
    let mut results = Vec::new();
    for (label, with_parameters) in [("default (continuous LQR, noise off)", false), ("digital 5b (noise on)", true)] {
        let mut scenario = scenario();
        scenario.stop_time = 1e9; // no stop time within the benchmark
        let instance = initialised(fmu, &scenario, with_parameters)?;
        let mut n = 0usize;
        let mut step = |count: usize| -> Result<(), String> {
            for _ in 0..count {
                instance.do_step(n as f64 * H, H)?;
                n += 1;
            }
            Ok(())
        };
        step(1_000)?;
        let mut rounds = Vec::new();
        for _ in 0..7 {
            let started = Instant::now();
            step(steps)?;
            rounds.push(started.elapsed().as_secs_f64() * 1e9 / steps as f64);
        }
        rounds.sort_by(f64::total_cmp);
        results.push((label, rounds[3]));
    }
    Ok(results)
}
