//! A run of the split system: `HelicopterPlant.fmu` (with the run's scales),
//! `HelicopterController.fmu` (designed on the nominal model) and, for
//! turbulence, `Turbulence.fmu`, wired as `HelicopterSystem.ssp` wires them and
//! stepped by a fixed-step Jacobi master: every output is read at t, then
//! every input set, then every FMU stepped. The controller's one sample of
//! delay makes its outputs independent of its inputs at the same instant, so
//! no iteration is needed. Instances are kept and reset between runs, as for
//! the monolith (`runner`).

use super::metrics::Accumulator;
use super::runner::{choice, commands, gust_at, initialise, noise_names, ready, real_vrs, scale_names};
use super::runner::{Batch, Fmus, Sample, TurbulenceRunner};
use super::spec::Spec;
use crate::main_job::importer::{Fmu, Instance, VarType};
use heli_fmu::model::layout::{GUSTS, INPUTS, N_INPUTS, N_STATES, STATES};
use heli_fmu::sim::noise::TYPICAL_SENSOR_NOISE;

/// The plant and the controller prepared for the runs of one thread.
pub(super) struct Split<'f> {
    plant_fmu: &'f Fmu,
    controller_fmu: &'f Fmu,
    plant: Option<Instance<'f>>,
    controller: Option<Instance<'f>>,
    /// The plant's choices; its scales.
    plant_integers: Batch<i32>,
    plant_reals: Batch<f64>,
    /// The controller's choices, delay and noise seed (the last entry); its
    /// sample period and noise levels.
    controller_integers: Batch<i32>,
    controller_reals: Batch<f64>,
    commands: Batch<f64>,
    states_out: Vec<u32>,
    states_in: Vec<u32>,
    deltas_out: Vec<u32>,
    deltas_in: Vec<u32>,
    gusts_in: Vec<u32>,
    saturated: [u32; 1],
    x: [f64; N_STATES],
    delta: [f64; N_INPUTS],
    sat: [i32; 1],
}

impl<'f> Split<'f> {
    pub(super) fn new(fmus: &'f Fmus, spec: &Spec) -> Result<Self, String> {
        let s = &spec.scenario;
        let (Some(plant_fmu), Some(controller_fmu)) = (&fmus.plant, &fmus.controller) else {
            return Err("the split system needs HelicopterPlant.fmu and HelicopterController.fmu".into());
        };
        let mut plant_integers = Batch::default();
        let mut controller_integers = Batch::default();
        for (fmu, batch) in [(plant_fmu, &mut plant_integers), (controller_fmu, &mut controller_integers)] {
            for (name, item) in [("flight_condition", &s.flight_condition), ("model_variant", &s.model_variant)] {
                let (vr, value) = choice(fmu, name, item)?;
                batch.push(vr, value);
            }
        }
        let (vr, value) = choice(controller_fmu, "weights", &s.weights)?;
        controller_integers.push(vr, value);
        let mut controller_reals = Batch::default();
        controller_reals.push(controller_fmu.vr("sample_period", VarType::Real)?, s.sample_period);
        controller_integers.push(controller_fmu.vr("control_delay", VarType::Integer)?, s.control_delay);
        controller_integers.push(controller_fmu.vr("noise_seed", VarType::Integer)?, 0);
        if s.noise {
            for (vr, sigma) in real_vrs(controller_fmu, noise_names())?.into_iter().zip(TYPICAL_SENSOR_NOISE) {
                controller_reals.push(vr, sigma);
            }
        }
        let mut plant_reals = Batch::default();
        for vr in real_vrs(plant_fmu, scale_names(spec))? {
            plant_reals.push(vr, 1.0);
        }
        let deltas = || INPUTS.iter().map(|i| format!("delta_{}", i.name));
        Ok(Split {
            plant_fmu,
            controller_fmu,
            plant: None,
            controller: None,
            plant_integers,
            plant_reals,
            controller_integers,
            controller_reals,
            commands: commands(controller_fmu, spec)?,
            states_out: real_vrs(plant_fmu, STATES.iter().map(|x| x.name))?,
            states_in: real_vrs(controller_fmu, STATES.iter().map(|x| x.name))?,
            deltas_out: real_vrs(controller_fmu, deltas())?,
            deltas_in: real_vrs(plant_fmu, deltas())?,
            gusts_in: real_vrs(plant_fmu, GUSTS.iter().map(|g| g.name))?,
            saturated: [controller_fmu.vr("saturated_channels", VarType::Integer)?],
            x: [0.0; N_STATES],
            delta: [0.0; N_INPUTS],
            sat: [0],
        })
    }

    /// Sets up and initialises the instances for `sample`, in the order of
    /// the calls of a fresh system: plant and controller made, their
    /// parameters set, the turbulence made, all initialised together.
    pub(super) fn start(
        &mut self,
        turbulence: Option<&mut TurbulenceRunner<'f>>,
        spec: &Spec,
        sample: &Sample,
        stop_time: Option<f64>,
    ) -> Result<(), String> {
        debug_assert_eq!(self.plant_reals.len(), spec.scales.len());
        let plant = ready(&mut self.plant, self.plant_fmu, &format!("plant{}", sample.index))?;
        let controller = ready(&mut self.controller, self.controller_fmu, &format!("controller{}", sample.index))?;
        plant.set_integers(&self.plant_integers.vrs, &self.plant_integers.values)?;
        let last = self.controller_integers.len() - 1;
        self.controller_integers.values[last] = sample.noise_seed;
        controller.set_integers(&self.controller_integers.vrs, &self.controller_integers.values)?;
        controller.set_reals(&self.controller_reals.vrs, &self.controller_reals.values)?;
        self.plant_reals.values.copy_from_slice(&sample.scales);
        plant.set_reals(&self.plant_reals.vrs, &self.plant_reals.values)?;
        let (plant, controller) = (self.plant.as_ref().expect("ready"), self.controller.as_ref().expect("ready"));
        match turbulence {
            Some(turbulence) => {
                let gusts = turbulence.prepare(sample)?;
                initialise(&[plant, controller, gusts], controller, &self.commands, stop_time)
            }
            None => initialise(&[plant, controller], controller, &self.commands, stop_time),
        }
    }

    /// Step `n` of the Jacobi master, recorded; false once the run diverged.
    #[inline]
    pub(super) fn step(
        &mut self,
        turbulence: Option<&TurbulenceRunner<'f>>,
        spec: &Spec,
        n: u64,
        metrics: &mut Accumulator,
    ) -> Result<bool, String> {
        let h = spec.scenario.step;
        let t = n as f64 * h;
        let (plant, controller) = (self.plant.as_ref().expect("started"), self.controller.as_ref().expect("started"));
        // Read every output at t ...
        plant.get_reals_into(&self.states_out, &mut self.x)?;
        controller.get_reals_into(&self.deltas_out, &mut self.delta)?;
        let mut gust = [0.0; 3];
        if let Some(turbulence) = turbulence {
            turbulence.instance().get_reals_into(&turbulence.gust_out, &mut gust)?;
        }
        gust_at(spec, t, &mut gust);
        // ... then set every input, then step every FMU.
        controller.set_reals(&self.states_in, &self.x)?;
        plant.set_reals(&self.deltas_in, &self.delta)?;
        plant.set_reals(&self.gusts_in, &gust)?;
        plant.do_step(t, h)?;
        controller.do_step(t, h)?;
        if let Some(turbulence) = turbulence {
            turbulence.instance().do_step(t, h)?;
        }
        // Recorded at t + h, as the monolith's outputs are: the states and
        // the controls that act from t + h on.
        plant.get_reals_into(&self.states_out, &mut self.x)?;
        controller.get_reals_into(&self.deltas_out, &mut self.delta)?;
        controller.get_integers_into(&self.saturated, &mut self.sat)?;
        Ok(metrics.record((n + 1) as f64 * h, &self.x, &self.delta, self.sat[0] != 0))
    }
}
