//! A run of the split system: `HelicopterPlant.fmu` (with the run's scales),
//! `HelicopterController.fmu` (designed on the nominal model) and, for
//! turbulence, `Turbulence.fmu`, wired as `HelicopterSystem.ssp` wires them and
//! stepped by a fixed-step Jacobi master: every output is read at t, then
//! every input set, then every FMU stepped. The controller's one sample of
//! delay makes its outputs independent of its inputs at the same instant, so
//! no iteration is needed.

use super::metrics::{Accumulator, Metrics};
use super::runner::{gust_at, references, set_choice, Fmus, Sample};
use super::spec::Spec;
use crate::main_job::importer::{Instance, VarType};
use heli_fmu::model::layout::{GUSTS, INPUTS, N_STATES, STATES};
use heli_fmu::model::table3::NAMES;
use heli_fmu::sim::noise::TYPICAL_SENSOR_NOISE;

fn vrs(i: &Instance<'_>, names: impl Iterator<Item = String>) -> Result<Vec<u32>, String> {
    names.map(|n| i.vr(&n, VarType::Real)).collect()
}

pub fn run(fmus: &Fmus, spec: &Spec, sample: &Sample) -> Result<Metrics, String> {
    let s = &spec.scenario;
    let (Some(plant_fmu), Some(controller_fmu)) = (&fmus.plant, &fmus.controller) else {
        return Err("the split system needs HelicopterPlant.fmu and HelicopterController.fmu".into());
    };
    let plant = plant_fmu.instantiate(&format!("plant{}", sample.index), false)?;
    let controller = controller_fmu.instantiate(&format!("controller{}", sample.index), false)?;
    for instance in [&plant, &controller] {
        set_choice(instance, "flight_condition", &s.flight_condition)?;
        set_choice(instance, "model_variant", &s.model_variant)?;
    }
    set_choice(&controller, "weights", &s.weights)?;
    controller.set_real("sample_period", s.sample_period)?;
    controller.set_integer("control_delay", s.control_delay)?;
    controller.set_integer("noise_seed", sample.noise_seed)?;
    if s.noise {
        for (k, sigma) in TYPICAL_SENSOR_NOISE.iter().enumerate() {
            controller.set_real(&format!("noise_std[{}]", k + 1), *sigma)?;
        }
    }
    for ((k, _), value) in spec.scales.iter().zip(&sample.scales) {
        plant.set_real(&format!("scale_{}", NAMES[*k]), *value)?;
    }
    let turbulence = super::runner::turbulence_instance(fmus, spec, sample)?;

    let states_out = vrs(&plant, STATES.iter().map(|x| x.name.to_string()))?;
    let states_in = vrs(&controller, STATES.iter().map(|x| x.name.to_string()))?;
    let deltas_out = vrs(&controller, INPUTS.iter().map(|i| format!("delta_{}", i.name)))?;
    let deltas_in = vrs(&plant, INPUTS.iter().map(|i| format!("delta_{}", i.name)))?;
    let gusts_in = vrs(&plant, GUSTS.iter().map(|g| g.name.to_string()))?;
    let gusts_out = match &turbulence {
        Some(t) => vrs(t, GUSTS.iter().map(|g| g.name.to_string()))?,
        None => Vec::new(),
    };
    let saturated = controller.vr("saturated_channels", VarType::Integer)?;

    let all: Vec<&Instance<'_>> = [&plant, &controller].into_iter().chain(turbulence.as_ref()).collect();
    for instance in &all {
        instance.setup_experiment(0.0, Some(s.stop_time))?;
        instance.enter_initialization_mode()?;
    }
    for (name, value) in &s.commands {
        controller.set_real(name, *value)?;
    }
    for instance in &all {
        instance.exit_initialization_mode()?;
    }
    let mut metrics = Accumulator::new(references(spec), s.transient, s.state_bound, s.settle_band);
    let steps = (s.stop_time / s.step).round() as u64;
    for n in 0..steps {
        let t = n as f64 * s.step;
        // Read every output at t ...
        let x = plant.get_reals(&states_out)?;
        let delta = controller.get_reals(&deltas_out)?;
        let mut gust = [0.0; 3];
        if let Some(turbulence) = &turbulence {
            gust.copy_from_slice(&turbulence.get_reals(&gusts_out)?);
        }
        gust_at(spec, t, &mut gust);
        // ... then set every input, then step every FMU.
        controller.set_reals(&states_in, &x)?;
        plant.set_reals(&deltas_in, &delta)?;
        plant.set_reals(&gusts_in, &gust)?;
        for instance in &all {
            instance.do_step(t, s.step)?;
        }
        // Recorded at t + h, as the monolith's outputs are: the states and
        // the controls that act from t + h on.
        let x = plant.get_reals(&states_out)?;
        let delta = controller.get_reals(&deltas_out)?;
        let sat = controller.get_integers(&[saturated])?[0] != 0;
        debug_assert_eq!(x.len(), N_STATES);
        if !metrics.record((n + 1) as f64 * s.step, &x, &delta, sat) {
            break;
        }
    }
    Ok(metrics.finish(s.stop_time))
}
