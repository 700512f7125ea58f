//! One run of a campaign through the packaged FMUs' C API (the main job's
//! importer): sample the run's parameters from its own random stream, set them
//! on a fresh `Helicopter.fmu` instance (and a `Turbulence.fmu` one for
//! turbulence), step to the stop time, and reduce the outputs to metrics.

use super::metrics::{Accumulator, Metrics};
use super::random::RunRandom;
use super::spec::{Distribution, Seed, Spec};
use crate::main_job::importer::{Fmu, Instance, VarType};
use heli_fmu::model::layout::{GUSTS, INPUTS, N_STATES, REFERENCES, STATES};
use heli_fmu::model::table3::NAMES;
use heli_fmu::sim::noise::TYPICAL_SENSOR_NOISE;

/// What a run was given: drawn from `(master seed, run index)` only.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub index: u64,
    /// One value per varied quantity, in the order of `spec.scales`.
    pub scales: Vec<f64>,
    pub noise_seed: i32,
    pub turbulence_seed: i32,
}

/// Draws run `index`'s parameters. The order of draws is fixed (scales in
/// Table 3 order, then the noise seed, then the turbulence seed), and a
/// fixed quantity draws nothing, so the stream depends on the spec only.
pub fn sample(spec: &Spec, index: u64) -> Sample {
    let mut random = RunRandom::new(spec.master_seed, index);
    let scales = spec
        .scales
        .iter()
        .map(|(_, d)| match *d {
            Distribution::Fixed(x) => x,
            Distribution::Uniform { low, high } => low + (high - low) * random.uniform(),
            Distribution::Normal { mean, sigma } => (mean + sigma * random.normal()).max(0.0),
        })
        .collect();
    let mut seed = |s: Seed| match s {
        Seed::Fixed(v) => v,
        Seed::PerRun => random.seed(),
    };
    let noise_seed = seed(spec.noise_seed);
    let turbulence_seed = seed(spec.turbulence_seed);
    Sample { index, scales, noise_seed, turbulence_seed }
}

/// The FMUs a run needs, loaded once per process and shared by its threads
/// (instances are per run): `Helicopter.fmu` for the monolith, the plant and
/// the controller for the split system, `Turbulence.fmu` for turbulence.
pub struct Fmus {
    pub helicopter: Option<Fmu>,
    pub plant: Option<Fmu>,
    pub controller: Option<Fmu>,
    pub turbulence: Option<Fmu>,
}

/// Sets a choice by its item name, as an Enumeration (the monolith) or as
/// the Integer the split FMUs declare it as (libcosim ignores Enumerations).
pub fn set_choice(instance: &Instance<'_>, name: &str, item: &str) -> Result<(), String> {
    use heli_fmu::description::{CONTROLLER_TYPE, FLIGHT_CONDITION, MODEL_VARIANT, WEIGHT_SET};
    if instance.description().variable(name)?.var_type == VarType::Enumeration {
        return instance.set_enum(name, item);
    }
    let ty = match name {
        "flight_condition" => &FLIGHT_CONDITION,
        "model_variant" => &MODEL_VARIANT,
        "weights" => &WEIGHT_SET,
        "controller_type" => &CONTROLLER_TYPE,
        other => return Err(format!("{other} is not a choice")),
    };
    instance.set_integer(name, ty.value_of(item))
}

/// The commanded value of every reference input (0 unless the spec commands it).
pub fn references(spec: &Spec) -> [f64; 6] {
    let mut references = [0.0; 6];
    for (name, value) in &spec.scenario.commands {
        let k = REFERENCES.iter().position(|r| r.name == name).expect("the spec checked the name");
        references[k] = *value;
    }
    references
}

/// Adds the spec's 1-cosine gust at time `t` to `gust` (u, v, w).
pub fn gust_at(spec: &Spec, t: f64, gust: &mut [f64; 3]) {
    if let Some(g) = &spec.scenario.gust {
        let phase = (t - g.start) / g.length;
        if (0.0..=1.0).contains(&phase) {
            gust[g.axis] += 0.5 * g.amplitude * (1.0 - (std::f64::consts::TAU * phase).cos());
        }
    }
}

/// A `Turbulence.fmu` instance with the run's seed, if the scenario has turbulence.
pub fn turbulence_instance<'f>(fmus: &'f Fmus, spec: &Spec, sample: &Sample) -> Result<Option<Instance<'f>>, String> {
    let (Some(fmu), Some(t)) = (&fmus.turbulence, &spec.scenario.turbulence) else { return Ok(None) };
    let instance = fmu.instantiate(&format!("turbulence{}", sample.index), false)?;
    instance.set_integer("seed", sample.turbulence_seed)?;
    instance.set_real("wind_20ft", t.wind_20ft)?;
    instance.set_real("airspeed", t.airspeed)?;
    instance.set_real("altitude", t.altitude)?;
    Ok(Some(instance))
}

/// Value references of what a run exchanges at every step.
struct Wiring {
    gust_in: Vec<u32>,
    outputs: Vec<u32>,
    saturated: u32,
    gust_out: Vec<u32>,
}

/// Runs one sample; an error (a refused parameter, a failed design, a failed
/// step) is returned as text for the run's row.
pub fn run(fmus: &Fmus, spec: &Spec, sample: &Sample) -> Result<Metrics, String> {
    if spec.system == "split" {
        return super::split::run(fmus, spec, sample);
    }
    let s = &spec.scenario;
    let helicopter = fmus.helicopter.as_ref().ok_or("the monolith needs Helicopter.fmu")?;
    let heli = helicopter.instantiate(&format!("run{}", sample.index), false)?;
    heli.set_enum("flight_condition", &s.flight_condition)?;
    heli.set_enum("model_variant", &s.model_variant)?;
    heli.set_enum("controller_type", &s.controller)?;
    heli.set_enum("weights", &s.weights)?;
    if s.controller == "digital" {
        heli.set_real("sample_period", s.sample_period)?;
        heli.set_integer("control_delay", s.control_delay)?;
    }
    heli.set_integer("noise_seed", sample.noise_seed)?;
    if s.noise {
        for (k, sigma) in TYPICAL_SENSOR_NOISE.iter().enumerate() {
            heli.set_real(&format!("noise_std[{}]", k + 1), *sigma)?;
        }
    }
    for ((k, _), value) in spec.scales.iter().zip(&sample.scales) {
        heli.set_real(&format!("scale_{}", NAMES[*k]), *value)?;
    }
    let turbulence = turbulence_instance(fmus, spec, sample)?;
    let wiring = wiring(&heli, turbulence.as_ref())?;
    for instance in std::iter::once(&heli).chain(turbulence.as_ref()) {
        instance.setup_experiment(0.0, Some(s.stop_time))?;
        instance.enter_initialization_mode()?;
    }
    for (name, value) in &s.commands {
        heli.set_real(name, *value)?;
    }
    for instance in std::iter::once(&heli).chain(turbulence.as_ref()) {
        instance.exit_initialization_mode()?;
    }

    let mut metrics = Accumulator::new(references(spec), s.transient, s.state_bound, s.settle_band);
    let steps = (s.stop_time / s.step).round() as u64;
    for n in 0..steps {
        // t = n·h, not a running sum: no drift in the communication points.
        let t = n as f64 * s.step;
        let mut gust = [0.0; 3];
        if let Some(turbulence) = &turbulence {
            let g = turbulence.get_reals(&wiring.gust_out)?;
            gust.copy_from_slice(&g);
        }
        gust_at(spec, t, &mut gust);
        heli.set_reals(&wiring.gust_in, &gust)?;
        heli.do_step(t, s.step)?;
        if let Some(turbulence) = &turbulence {
            turbulence.do_step(t, s.step)?;
        }
        let y = heli.get_reals(&wiring.outputs)?;
        let saturated = heli.get_integers(&[wiring.saturated])?[0] != 0;
        if !metrics.record((n + 1) as f64 * s.step, &y[..N_STATES], &y[N_STATES..], saturated) {
            break;
        }
    }
    Ok(metrics.finish(s.stop_time))
}

fn wiring(heli: &Instance<'_>, turbulence: Option<&Instance<'_>>) -> Result<Wiring, String> {
    let real = |i: &Instance<'_>, name: &str| i.vr(name, VarType::Real);
    let gust_in = GUSTS.iter().map(|g| real(heli, g.name)).collect::<Result<_, _>>()?;
    let mut outputs: Vec<u32> = STATES.iter().map(|s| real(heli, s.name)).collect::<Result<_, _>>()?;
    for input in INPUTS {
        outputs.push(real(heli, &format!("delta_{}", input.name))?);
    }
    let saturated = heli.vr("saturated_channels", VarType::Integer)?;
    let gust_out = match turbulence {
        Some(t) => GUSTS.iter().map(|g| real(t, g.name)).collect::<Result<_, _>>()?,
        None => Vec::new(),
    };
    Ok(Wiring { gust_in, outputs, saturated, gust_out })
}
