//! The runs of a campaign through the packaged FMUs' C API (the main job's
//! importer): sample a run's parameters from its own random stream, set them
//! on a `Helicopter.fmu` instance (and a `Turbulence.fmu` one for
//! turbulence), step to the stop time, and reduce the outputs to metrics.
//!
//! A run costs little more than its steps (issue 25): each thread keeps its
//! instances for all its runs and resets them (`fmi2Reset`, FMI 2.0.5 §2.1.6)
//! between runs instead of freeing and instantiating them, which lets the FMU
//! reuse its controller design when the design model is the same for every
//! run (a campaign varies the flown plant, never the design one); the value
//! references are resolved once per thread, every parameter of a type is set
//! in one call, and the outputs are read into buffers, so a step allocates
//! nothing. Instances are renamed per run, so a failed run's message names
//! it (`on instance run7`) as a fresh instance would.

use super::metrics::{Accumulator, Metrics};
use super::random::RunRandom;
use super::spec::{Distribution, Seed, Spec};
use crate::main_job::importer::{Fmu, Instance, VarType};
use heli_fmu::model::layout::{GUSTS, INPUTS, N_INPUTS, N_STATES, REFERENCES, STATES};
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
/// (instances are per thread): `Helicopter.fmu` for the monolith, the plant
/// and the controller for the split system, `Turbulence.fmu` for turbulence.
pub struct Fmus {
    pub helicopter: Option<Fmu>,
    pub plant: Option<Fmu>,
    pub controller: Option<Fmu>,
    pub turbulence: Option<Fmu>,
}

/// The value reference and the value of a choice by its item name, as an
/// Enumeration (the monolith) or as the Integer the split FMUs declare it
/// as (libcosim ignores Enumerations); both are set with `fmi2SetInteger`.
pub fn choice(fmu: &Fmu, name: &str, item: &str) -> Result<(u32, i32), String> {
    use heli_fmu::description::{CONTROLLER_TYPE, FLIGHT_CONDITION, MODEL_VARIANT, WEIGHT_SET};
    let variable = fmu.description.variable(name)?;
    if variable.var_type == VarType::Enumeration {
        return Ok((variable.value_reference, fmu.description.enum_value(name, item)?));
    }
    let ty = match name {
        "flight_condition" => &FLIGHT_CONDITION,
        "model_variant" => &MODEL_VARIANT,
        "weights" => &WEIGHT_SET,
        "controller_type" => &CONTROLLER_TYPE,
        other => return Err(format!("{other} is not a choice")),
    };
    Ok((fmu.vr(name, VarType::Integer)?, ty.value_of(item)))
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

/// Values set in one `fmi2Set*` call, in a fixed order.
#[derive(Default)]
pub(super) struct Batch<T> {
    pub vrs: Vec<u32>,
    pub values: Vec<T>,
}

impl<T: Copy> Batch<T> {
    pub fn push(&mut self, vr: u32, value: T) {
        self.vrs.push(vr);
        self.values.push(value);
    }

    pub fn len(&self) -> usize {
        self.vrs.len()
    }
}

/// Real value references of `names`.
pub(super) fn real_vrs<S: AsRef<str>>(fmu: &Fmu, names: impl IntoIterator<Item = S>) -> Result<Vec<u32>, String> {
    names.into_iter().map(|n| fmu.vr(n.as_ref(), VarType::Real)).collect()
}

/// The scale parameters' names, in the order of `spec.scales`.
pub(super) fn scale_names(spec: &Spec) -> impl Iterator<Item = String> + '_ {
    spec.scales.iter().map(|(k, _)| format!("scale_{}", NAMES[*k]))
}

/// `noise_std[1..13]`.
pub(super) fn noise_names() -> impl Iterator<Item = String> {
    (1..=TYPICAL_SENSOR_NOISE.len()).map(|k| format!("noise_std[{k}]"))
}

/// The instance of `slot` ready for the run named `name`: made at the first
/// run, reset (and renamed) before each later one; a reset that fails
/// frees it and makes a new one, as the first run did.
pub(super) fn ready<'a, 'f>(
    slot: &'a mut Option<Instance<'f>>,
    fmu: &'f Fmu,
    name: &str,
) -> Result<&'a mut Instance<'f>, String> {
    let reused = match slot.as_mut() {
        Some(instance) => {
            instance.rename(name);
            instance.reset().is_ok()
        }
        None => false,
    };
    if !reused {
        *slot = None;
        *slot = Some(fmu.instantiate(name, false)?);
    }
    Ok(slot.as_mut().expect("filled above"))
}

/// A thread's `Turbulence.fmu` instance, for scenarios with turbulence.
pub(super) struct TurbulenceRunner<'f> {
    fmu: &'f Fmu,
    instance: Option<Instance<'f>>,
    seed: u32,
    reals: Batch<f64>,
    pub gust_out: Vec<u32>,
}

impl<'f> TurbulenceRunner<'f> {
    pub fn new(fmus: &'f Fmus, spec: &Spec) -> Result<Option<Self>, String> {
        let (Some(fmu), Some(t)) = (&fmus.turbulence, &spec.scenario.turbulence) else { return Ok(None) };
        let mut reals = Batch::default();
        for (name, value) in [("wind_20ft", t.wind_20ft), ("airspeed", t.airspeed), ("altitude", t.altitude)] {
            reals.push(fmu.vr(name, VarType::Real)?, value);
        }
        Ok(Some(TurbulenceRunner {
            fmu,
            instance: None,
            seed: fmu.vr("seed", VarType::Integer)?,
            reals,
            gust_out: real_vrs(fmu, GUSTS.iter().map(|g| g.name))?,
        }))
    }

    /// The instance with the run's seed and the spec's turbulence parameters.
    pub fn prepare(&mut self, sample: &Sample) -> Result<&Instance<'f>, String> {
        let instance = ready(&mut self.instance, self.fmu, &format!("turbulence{}", sample.index))?;
        instance.set_integers(&[self.seed], &[sample.turbulence_seed])?;
        instance.set_reals(&self.reals.vrs, &self.reals.values)?;
        Ok(instance)
    }

    pub fn instance(&self) -> &Instance<'f> {
        self.instance.as_ref().expect("prepared")
    }
}

/// The end of a run's setup: every instance set up and initialised, the
/// commands set in initialization mode.
pub(super) fn initialise(
    instances: &[&Instance<'_>],
    commanded: &Instance<'_>,
    commands: &Batch<f64>,
    stop_time: Option<f64>,
) -> Result<(), String> {
    for instance in instances {
        instance.setup_experiment(0.0, stop_time)?;
        instance.enter_initialization_mode()?;
    }
    if commands.len() > 0 {
        commanded.set_reals(&commands.vrs, &commands.values)?;
    }
    for instance in instances {
        instance.exit_initialization_mode()?;
    }
    Ok(())
}

/// The commands of the spec as one batch on `fmu`'s reference inputs.
pub(super) fn commands(fmu: &Fmu, spec: &Spec) -> Result<Batch<f64>, String> {
    let mut batch = Batch::default();
    for (name, value) in &spec.scenario.commands {
        batch.push(fmu.vr(name, VarType::Real)?, *value);
    }
    Ok(batch)
}

/// `Helicopter.fmu` prepared for the runs of one thread.
struct Monolith<'f> {
    fmu: &'f Fmu,
    instance: Option<Instance<'f>>,
    /// The choices, the delay and the noise seed (the last entry), set first.
    integers: Batch<i32>,
    /// The sample period, the noise levels, then the scales (from `scales_at`).
    reals: Batch<f64>,
    scales_at: usize,
    commands: Batch<f64>,
    gust_in: Vec<u32>,
    /// The 13 states, then the 4 applied controls.
    outputs: Vec<u32>,
    saturated: [u32; 1],
    y: [f64; N_STATES + N_INPUTS],
    sat: [i32; 1],
}

impl<'f> Monolith<'f> {
    fn new(fmu: &'f Fmu, spec: &Spec) -> Result<Self, String> {
        let s = &spec.scenario;
        let mut integers = Batch::default();
        for (name, item) in [
            ("flight_condition", &s.flight_condition),
            ("model_variant", &s.model_variant),
            ("controller_type", &s.controller),
            ("weights", &s.weights),
        ] {
            let (vr, value) = choice(fmu, name, item)?;
            integers.push(vr, value);
        }
        let mut reals = Batch::default();
        if s.controller == "digital" {
            reals.push(fmu.vr("sample_period", VarType::Real)?, s.sample_period);
            integers.push(fmu.vr("control_delay", VarType::Integer)?, s.control_delay);
        }
        integers.push(fmu.vr("noise_seed", VarType::Integer)?, 0);
        if s.noise {
            for (vr, sigma) in real_vrs(fmu, noise_names())?.into_iter().zip(TYPICAL_SENSOR_NOISE) {
                reals.push(vr, sigma);
            }
        }
        let scales_at = reals.len();
        for vr in real_vrs(fmu, scale_names(spec))? {
            reals.push(vr, 1.0);
        }
        let mut outputs = real_vrs(fmu, STATES.iter().map(|x| x.name))?;
        outputs.extend(real_vrs(fmu, INPUTS.iter().map(|i| format!("delta_{}", i.name)))?);
        Ok(Monolith {
            fmu,
            instance: None,
            integers,
            reals,
            scales_at,
            commands: commands(fmu, spec)?,
            gust_in: real_vrs(fmu, GUSTS.iter().map(|g| g.name))?,
            outputs,
            saturated: [fmu.vr("saturated_channels", VarType::Integer)?],
            y: [0.0; N_STATES + N_INPUTS],
            sat: [0],
        })
    }

    /// Sets up and initialises the instance for `sample` (`stop_time`: the
    /// run's, or none for [`Worker::time_steps`]).
    fn start(
        &mut self,
        turbulence: Option<&mut TurbulenceRunner<'f>>,
        sample: &Sample,
        stop_time: Option<f64>,
    ) -> Result<(), String> {
        let instance = ready(&mut self.instance, self.fmu, &format!("run{}", sample.index))?;
        let last = self.integers.len() - 1;
        self.integers.values[last] = sample.noise_seed;
        instance.set_integers(&self.integers.vrs, &self.integers.values)?;
        self.reals.values[self.scales_at..].copy_from_slice(&sample.scales);
        instance.set_reals(&self.reals.vrs, &self.reals.values)?;
        let heli = self.instance.as_ref().expect("ready");
        match turbulence {
            Some(turbulence) => {
                let gusts = turbulence.prepare(sample)?;
                initialise(&[heli, gusts], heli, &self.commands, stop_time)
            }
            None => initialise(&[heli], heli, &self.commands, stop_time),
        }
    }

    /// Step `n` (from t = n·h to (n + 1)·h), recorded; false once the run diverged.
    #[inline]
    fn step(
        &mut self,
        turbulence: Option<&TurbulenceRunner<'f>>,
        spec: &Spec,
        n: u64,
        metrics: &mut Accumulator,
    ) -> Result<bool, String> {
        let h = spec.scenario.step;
        // t = n·h, not a running sum: no drift in the communication points.
        let t = n as f64 * h;
        let heli = self.instance.as_ref().expect("started");
        // Without turbulence and gust the gust inputs stay at their start value 0.
        if turbulence.is_some() || spec.scenario.gust.is_some() {
            let mut gust = [0.0; 3];
            if let Some(turbulence) = turbulence {
                turbulence.instance().get_reals_into(&turbulence.gust_out, &mut gust)?;
            }
            gust_at(spec, t, &mut gust);
            heli.set_reals(&self.gust_in, &gust)?;
        }
        heli.do_step(t, h)?;
        if let Some(turbulence) = turbulence {
            turbulence.instance().do_step(t, h)?;
        }
        heli.get_reals_into(&self.outputs, &mut self.y)?;
        heli.get_integers_into(&self.saturated, &mut self.sat)?;
        Ok(metrics.record((n + 1) as f64 * h, &self.y[..N_STATES], &self.y[N_STATES..], self.sat[0] != 0))
    }
}

/// The system a thread runs.
enum System<'f> {
    Monolith(Box<Monolith<'f>>),
    Split(Box<super::split::Split<'f>>),
}

/// The instances and buffers one thread runs its runs with.
pub struct Worker<'f> {
    spec: &'f Spec,
    fmus: &'f Fmus,
    /// Made at the first run (again after a run that panicked).
    prepared: Option<(System<'f>, Option<TurbulenceRunner<'f>>)>,
}

impl<'f> Worker<'f> {
    pub fn new(fmus: &'f Fmus, spec: &'f Spec) -> Self {
        Worker { spec, fmus, prepared: None }
    }

    fn prepare(&mut self) -> Result<&mut (System<'f>, Option<TurbulenceRunner<'f>>), String> {
        if self.prepared.is_none() {
            let system = if self.spec.system == "split" {
                System::Split(Box::new(super::split::Split::new(self.fmus, self.spec)?))
            } else {
                let fmu = self.fmus.helicopter.as_ref().ok_or("the monolith needs Helicopter.fmu")?;
                System::Monolith(Box::new(Monolith::new(fmu, self.spec)?))
            };
            self.prepared = Some((system, TurbulenceRunner::new(self.fmus, self.spec)?));
        }
        Ok(self.prepared.as_mut().expect("filled above"))
    }

    /// Runs one sample; an error (a refused parameter, a failed design, a
    /// failed step) is returned as text for the run's row. A panic is caught
    /// and reported as the run's error, and the instances are made anew.
    pub fn run(&mut self, sample: &Sample) -> Result<Metrics, String> {
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| self.run_unguarded(sample)));
        result.unwrap_or_else(|_| {
            self.prepared = None;
            Err("the run panicked".to_string())
        })
    }

    fn run_unguarded(&mut self, sample: &Sample) -> Result<Metrics, String> {
        let spec = self.spec;
        let s = &spec.scenario;
        let mut metrics = Accumulator::new(references(spec), s.transient, s.state_bound, s.settle_band);
        let steps = (s.stop_time / s.step).round() as u64;
        let (system, turbulence) = self.prepare()?;
        match system {
            System::Monolith(m) => {
                m.start(turbulence.as_mut(), sample, Some(s.stop_time))?;
                for n in 0..steps {
                    if !m.step(turbulence.as_ref(), spec, n, &mut metrics)? {
                        break;
                    }
                }
            }
            System::Split(split) => {
                split.start(turbulence.as_mut(), spec, sample, Some(s.stop_time))?;
                for n in 0..steps {
                    if !split.step(turbulence.as_ref(), spec, n, &mut metrics)? {
                        break;
                    }
                }
            }
        }
        Ok(metrics.finish(s.stop_time))
    }

    /// The cost of the steps alone (issue 25, BENCHMARKS.md): initialises
    /// the instances once as for run 0, without a stop time, then does
    /// `steps` of the same steps a run does, and returns the process's CPU
    /// seconds spent in them (None where the platform has no CPU clock).
    pub fn time_steps(&mut self, steps: u64) -> Result<Option<f64>, String> {
        let spec = self.spec;
        let s = &spec.scenario;
        let sample = sample(spec, 0);
        let mut metrics = Accumulator::new(references(spec), s.transient, s.state_bound, s.settle_band);
        let (system, turbulence) = self.prepare()?;
        let started = match system {
            System::Monolith(m) => {
                m.start(turbulence.as_mut(), &sample, None)?;
                let started = super::cpu::seconds();
                for n in 0..steps {
                    m.step(turbulence.as_ref(), spec, n, &mut metrics)?;
                }
                started
            }
            System::Split(split) => {
                split.start(turbulence.as_mut(), spec, &sample, None)?;
                let started = super::cpu::seconds();
                for n in 0..steps {
                    split.step(turbulence.as_ref(), spec, n, &mut metrics)?;
                }
                started
            }
        };
        Ok(super::cpu::seconds().zip(started).map(|(end, start)| end - start))
    }
}
