//! The FMUs that run a [`Simulation`]: `Helicopter.fmu` (plant and controller),
//! `HelicopterPlant.fmu` (the plant alone) and `HelicopterController.fmu` (the
//! digital controller alone). One [`Model`] implementation maps any of their
//! variable tables onto the simulation; each FMU only says which table it has
//! and how its simulation is configured ([`Simulated`]).

use std::marker::PhantomData;

use super::staged::StagedModel;
use crate::control::digital::ControlDelay;
use crate::control::tracking::{self, References, TrackingLaw, N_REFERENCES};
use crate::description::{
    self, Binding, ModelInfo, Variable, CONTROLLER_TYPE, FLIGHT_CONDITION, MODEL_VARIANT, TRACKING_LAW, WEIGHT_SET,
};
use crate::model::layout::{N_INPUTS, N_STATES};
use crate::model::{FlightCondition, Variant};
use crate::sim::noise::Pcg32;
use crate::sim::snapshot::{self, DigitalState, DynamicState, Snapshot};
use crate::sim::{Config, ControllerType, Inputs, Simulation, WeightSet};
use fmukit::codec::{Reader, Writer};
use fmukit::{EventUpdate, ModelResult, Value};

/// What one simulation-backed FMU is.
pub trait Simulated: Send + Sync + 'static {
    /// Its table of variables.
    const INFO: &'static ModelInfo;
    /// The configuration its parameters start from (before the table's start values).
    fn base_config() -> Config {
        Config::default()
    }
}

/// A running simulation-backed FMU of kind `T`.
pub struct SimulationModel<T> {
    sim: Simulation,
    kind: PhantomData<fn() -> T>,
}

// By hand: a derive would require `T: Clone`.
impl<T> Clone for SimulationModel<T> {
    fn clone(&self) -> Self {
        SimulationModel { sim: self.sim.clone(), kind: PhantomData }
    }
}

impl<T> SimulationModel<T> {
    fn new(sim: Simulation) -> Self {
        SimulationModel { sim, kind: PhantomData }
    }

    /// The simulation behind the FMU.
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }
}

fn real(value: Value, variable: &Variable) -> ModelResult<f64> {
    match value {
        Value::Real(v) => Ok(v),
        _ => Err(format!("internal error: {} is not Real", variable.name)),
    }
}

fn integer(value: Value, variable: &Variable) -> ModelResult<i32> {
    match value {
        Value::Integer(v) => Ok(v),
        _ => Err(format!("internal error: {} is not Integer", variable.name)),
    }
}

fn boolean(value: Value, variable: &Variable) -> ModelResult<bool> {
    match value {
        Value::Boolean(v) => Ok(v),
        _ => Err(format!("internal error: {} is not Boolean", variable.name)),
    }
}

/// The item name of an enumeration value (checked legal by the FMI layer).
fn item_name(
    ty: &'static description::EnumerationType,
    value: Value,
    variable: &Variable,
) -> ModelResult<&'static str> {
    let v = integer(value, variable)?;
    ty.item(v).map(|item| item.name).ok_or_else(|| format!("{} = {v} is not a legal {}", variable.name, ty.name))
}

/// An uncertainty scale: finite and >= 0 (`model::scales::check` also keeps
/// the time constants' scales > 0, when the simulation starts).
fn scale(value: Value, variable: &Variable) -> ModelResult<f64> {
    let v = real(value, variable)?;
    // The physical variant divides the rotor and bar rows by the time
    // constants τf, τs (`model::scales::check`): theirs must stay > 0, and a
    // refused value is never stored (a stored one would make every saved
    // state unreadable).
    let time_constant = variable.name.ends_with("_tauf") || variable.name.ends_with("_taus");
    if time_constant && !(v.is_finite() && v > 0.0) {
        return Err(format!("{} = {v}: a scale must be finite and > 0 (a time constant)", variable.name));
    }
    if !(v.is_finite() && v >= 0.0) {
        return Err(format!("{} = {v}: a scale must be finite and >= 0", variable.name));
    }
    Ok(v)
}

fn unknown(variable: &Variable) -> String {
    format!("internal error: {} has no binding in this FMU", variable.name)
}

impl<T: Simulated> StagedModel for SimulationModel<T> {
    type Parameters = Config;
    type Inputs = Inputs;
    type Saved = Snapshot;

    const INFO: &'static ModelInfo = T::INFO;

    fn defaults() -> (Config, Inputs) {
        (T::base_config(), Inputs::default())
    }

    fn store_parameter(config: &mut Config, variable: &Variable, value: Value) -> ModelResult {
        let name = &variable.name;
        match variable.binding {
            Binding::FlightCondition => {
                let item = item_name(&FLIGHT_CONDITION, value, variable)?;
                config.flight = FlightCondition::from_name(item).ok_or_else(|| unknown(variable))?;
            }
            Binding::ModelVariant => {
                let item = item_name(&MODEL_VARIANT, value, variable)?;
                config.variant = Variant::from_name(item).ok_or_else(|| unknown(variable))?;
            }
            Binding::Tracking => {
                let item = item_name(&TRACKING_LAW, value, variable)?;
                config.tracking = TrackingLaw::from_name(item).ok_or_else(|| unknown(variable))?;
            }
            Binding::ControllerEnabled => config.controller_enabled = boolean(value, variable)?,
            Binding::Q(k) => config.q_diag[k] = real(value, variable)?,
            Binding::R(k) => {
                let v = real(value, variable)?;
                if v <= 0.0 {
                    return Err(format!("{name} = {v}: R must be positive definite (each entry > 0)"));
                }
                config.r_diag[k] = v
            }
            Binding::NoiseSeed => config.noise_seed = integer(value, variable)?,
            Binding::NoiseStd(k) => config.noise_std[k] = real(value, variable)?,
            Binding::NoisePeriod => {
                let v = real(value, variable)?;
                if v <= 0.0 {
                    return Err(format!("{name} = {v}: the noise period must be > 0"));
                }
                config.noise_period = v
            }
            Binding::Scale(k) => config.plant_scales[k] = scale(value, variable)?,
            Binding::DesignScale(k) => config.design_scales[k] = scale(value, variable)?,
            // The start value of a state output (initial = exact): the initial state.
            Binding::State(k) => config.initial_state[k] = real(value, variable)?,
            _ => return store_digital_parameter(config, variable, value),
        }
        Ok(())
    }

    fn store_input(inputs: &mut Inputs, variable: &Variable, value: Value) -> ModelResult {
        match variable.binding {
            Binding::Reference(k) => inputs.references[k] = real(value, variable)?,
            // The plant's control inputs drive the open loop as pilot inputs do.
            Binding::Pilot(k) | Binding::Control(k) => inputs.pilot[k] = real(value, variable)?,
            Binding::Gust(k) => inputs.gust[k] = real(value, variable)?,
            Binding::MeasuredState(k) => inputs.measured[k] = real(value, variable)?,
            _ => return Err(unknown(variable)),
        }
        Ok(())
    }

    fn load(c: &Config, inputs: &Inputs, variable: &Variable) -> ModelResult<Value<'static>> {
        Ok(match variable.binding {
            Binding::FlightCondition => Value::Integer(FLIGHT_CONDITION.value_of(c.flight.name())),
            Binding::ModelVariant => Value::Integer(MODEL_VARIANT.value_of(c.variant.name())),
            Binding::Tracking => Value::Integer(TRACKING_LAW.value_of(c.tracking.name())),
            Binding::ControllerEnabled => Value::Boolean(c.controller_enabled),
            Binding::Q(k) => Value::Real(c.q_diag[k]),
            Binding::R(k) => Value::Real(c.r_diag[k]),
            Binding::NoiseSeed => Value::Integer(c.noise_seed),
            Binding::NoiseStd(k) => Value::Real(c.noise_std[k]),
            Binding::NoisePeriod => Value::Real(c.noise_period),
            Binding::Reference(k) => Value::Real(inputs.references[k]),
            Binding::Pilot(k) | Binding::Control(k) => Value::Real(inputs.pilot[k]),
            Binding::Gust(k) => Value::Real(inputs.gust[k]),
            Binding::MeasuredState(k) => Value::Real(inputs.measured[k]),
            Binding::Scale(k) => Value::Real(c.plant_scales[k]),
            Binding::DesignScale(k) => Value::Real(c.design_scales[k]),
            Binding::State(k) => Value::Real(c.initial_state[k]),
            _ => return load_digital_parameter(c, variable),
        })
    }

    fn start(config: &Config, inputs: &Inputs, start_time: f64) -> ModelResult<Self> {
        Self::start_after(None, config, inputs, start_time)
    }

    /// Reuses `previous`'s designs when its design plant, weights and
    /// sampling are the same ([`Simulation::new_after`]).
    fn start_after(previous: Option<&Self>, config: &Config, inputs: &Inputs, start_time: f64) -> ModelResult<Self> {
        let previous = previous.map(|p| &p.sim);
        let mut sim = Simulation::new_after(previous, config.clone(), start_time).map_err(|e| e.to_string())?;
        sim.set_inputs(*inputs).map_err(|e| e.to_string())?;
        Ok(SimulationModel::new(sim))
    }

    fn summary(c: &Config) -> String {
        let controller = match (c.controller_enabled, c.controller_type) {
            (false, _) => "off".to_string(),
            (true, ControllerType::Continuous) => "continuous".to_string(),
            (true, ControllerType::Digital) => format!(
                "digital at {} Hz, delay {}, limits {}",
                1.0 / c.sample_period,
                c.control_delay.samples(),
                if c.actuator_limits { "on" } else { "off" }
            ),
        };
        format!(
            "flight condition {}, model {}, tracking {}, weights {}, controller {controller}",
            c.flight.name(),
            c.variant.name(),
            c.tracking.name(),
            c.weights.name()
        )
    }

    fn warnings(c: &Config) -> Vec<String> {
        c.paper_weights_digitised_with_limits()
            .then(|| {
                "the paper's weights (weights = custom with the start values of Q and R) digitised with \
                 actuator_limits on saturate every channel, and the helicopter diverges (REPORT.md scenario 5a, \
                 docs/CONTROLLER.md): set weights = bryson for a digital design that stays inside delta_max"
                    .to_string()
            })
            .into_iter()
            .collect()
    }

    fn set_inputs(&mut self, inputs: &Inputs) -> ModelResult {
        self.sim.set_inputs(*inputs).map_err(|e| e.to_string())
    }

    fn read(&mut self, variable: &Variable) -> ModelResult<Value<'static>> {
        let sim = &self.sim;
        let value = match variable.binding {
            Binding::State(k) => sim.state()[k],
            Binding::Control(k) if variable.causality == description::Causality::Output => sim.controls()[k],
            Binding::SaturatedChannels => return Ok(Value::Integer(sim.saturated_channels() as i32)),
            Binding::Gain(row, col) => sim.continuous_gain().map_err(|e| e.to_string())?[(row, col)],
            Binding::DigitalGain(row, col) => sim.digital().map_or(0.0, |d| d.gain_entry(row, col)),
            Binding::EigRe(k) => eigenvalue(sim, k)?.re,
            Binding::EigIm(k) => eigenvalue(sim, k)?.im,
            Binding::Derivative(k) => return self.read_derivative(k),
            _ => return Err(unknown(variable)),
        };
        Ok(Value::Real(value))
    }

    fn time(&self) -> f64 {
        self.sim.time()
    }

    #[inline]
    fn step_to(&mut self, end: f64) -> ModelResult {
        self.sim.step_to(end).map_err(|e| e.to_string())
    }

    /// The closed loop is linear: with `δ = e − K x` and
    /// `e = δ_pilot + δ_target(refs) + K (x_target(refs) − n)` (see `sim`),
    /// `∂δ/∂pilot = I`, `∂δ/∂refs` = the columns of the linear map
    /// `refs ↦ δ_target + K x_target`, and the states have no direct
    /// feedthrough: `∂x/∂inputs = 0`.
    ///
    /// Digital: `δ = sat(δ_pilot + c)` with `c` fixed between samples, so
    /// `∂δ/∂pilot = I` on the channels not at a limit and `∂δ/∂refs` is the
    /// continuous map's only at a sample instant without delay (there the
    /// command `c_k` is recomputed from the references set at `t_k`).
    fn partial(&self, unknown: &Variable, known: &Variable) -> f64 {
        let sim = &self.sim;
        let controller = sim.config().controller_enabled;
        if let Some(digital) = sim.digital() {
            let Binding::Control(i) = unknown.binding else { return 0.0 };
            let commanded = sim.commanded_controls()[i];
            if sim.config().actuator_limits && commanded.abs() >= sim.config().delta_max[i] {
                return 0.0;
            }
            return match known.binding {
                Binding::Pilot(j) => (i == j) as u8 as f64,
                Binding::Reference(k) if digital.responds_to_references_now() => {
                    let mut unit: References = [0.0; N_REFERENCES];
                    unit[k] = 1.0;
                    let target = tracking::target(sim.config().tracking, sim.steady_state_map(), &unit);
                    (target.delta + digital.design().kx * target.x)[i]
                }
                _ => 0.0,
            };
        }
        match (unknown.binding, known.binding) {
            (Binding::Control(i), Binding::Pilot(j)) => (i == j) as u8 as f64,
            (Binding::Control(i), Binding::Reference(k)) if controller => {
                // The target is linear in the commands: its response to a unit command.
                let mut unit: References = [0.0; N_REFERENCES];
                unit[k] = 1.0;
                let target = tracking::target(sim.config().tracking, sim.steady_state_map(), &unit);
                (target.delta + sim.feedback() * target.x)[i]
            }
            _ => 0.0,
        }
    }

    fn save(&self) -> Snapshot {
        self.sim.snapshot()
    }

    fn save_unstarted(config: &Config, inputs: &Inputs, start_time: f64) -> Snapshot {
        Snapshot {
            config: config.clone(),
            dynamic: DynamicState {
                time: start_time,
                // As a start would leave it (`Simulation::new`).
                x: if config.plant_outside { [0.0; 13] } else { config.initial_state },
                inputs: *inputs,
                noise_rng: Pcg32 { state: 0, increment: 1 },
                noise_sample_index: 0,
                noise_sample: [0.0; 13],
                noise_origin: start_time,
                cache: Default::default(),
                // As a start would leave it: sample 0 taken at the start time.
                digital: DigitalState { next_sample: 1, at_sample: true, ..DigitalState::default() },
                sample_origin: start_time,
            },
        }
    }

    fn saved_settings(saved: &Snapshot) -> (Config, Inputs) {
        (saved.config.clone(), saved.dynamic.inputs)
    }

    fn saved_start_time(saved: &Snapshot) -> f64 {
        // The sample schedule's origin is the start time (`save_unstarted` and `Simulation::new`).
        saved.dynamic.sample_origin
    }

    fn restore(current: Option<&Self>, saved: &Snapshot) -> ModelResult<Self> {
        let sim = match current {
            Some(current) => {
                let mut sim = current.sim.clone();
                sim.restore(saved).map_err(|e| e.to_string())?;
                sim
            }
            None => Simulation::from_snapshot(saved).map_err(|e| e.to_string())?,
        };
        Ok(SimulationModel::new(sim))
    }

    fn encode(saved: &Snapshot, w: &mut Writer) {
        snapshot::encode(saved, w)
    }

    fn decode(r: &mut Reader<'_>) -> ModelResult<Snapshot> {
        snapshot::decode(r).map_err(|e| e.to_string())
    }

    // ------------------------------------------------------------ Model Exchange
    // The simulation side is `sim::exchange`; the continuous states are `x` of
    // eq. (11), in the order of the `der()` variables (`description::plant`).

    fn continuous_states(&self, out: &mut [f64]) -> ModelResult {
        out.copy_from_slice(self.sim.state().as_slice());
        Ok(())
    }

    #[inline]
    fn set_continuous_states(&mut self, x: &[f64]) -> ModelResult {
        self.sim.set_exchange_states(x).map_err(|e| e.to_string())
    }

    #[inline]
    fn derivatives(&self, out: &mut [f64]) -> ModelResult {
        self.sim.exchange_derivatives(out);
        Ok(())
    }

    /// The states' `nominal` attributes: the allowable deviations of
    /// `control::weights::X_MAX` (8 ft/s for u and v, 1 rad/s for p and q,
    /// 0.25 rad for the attitude, …), one typical magnitude per unit, so that
    /// an integrator's absolute tolerance `rtol · nominal` means the same in
    /// ft/s as in rad.
    fn nominals(_parameters: &Config, out: &mut [f64]) -> ModelResult {
        let table = &fmukit::description::registered::<super::staged::Staged<Self>>()?.variables;
        let states = table.all().iter().filter_map(|v| v.derivative_of).map(|vr| table.by_value_reference(vr));
        for (slot, state) in out.iter_mut().zip(states) {
            *slot = state.and_then(|s| s.nominal).unwrap_or(1.0);
        }
        Ok(())
    }

    #[inline]
    fn set_time(&mut self, time: f64) -> ModelResult {
        self.sim.set_exchange_time(time).map_err(|e| e.to_string())
    }

    fn update_discrete_states(&mut self) -> ModelResult<EventUpdate> {
        let next_event_time = self.sim.exchange_event().map_err(|e| e.to_string())?;
        Ok(EventUpdate { next_event_time, ..EventUpdate::default() })
    }

    fn enter_continuous_time_mode(&mut self) -> ModelResult {
        self.sim.enter_continuous_time();
        Ok(())
    }

    fn next_event_time(&self) -> Option<f64> {
        self.sim.next_time_event()
    }

    fn check_savable(&self) -> ModelResult {
        self.sim.exchange_state_is_savable().map_err(|e| e.to_string())
    }

    fn sample_open(&self) -> bool {
        self.sim.digital().is_some_and(|d| d.state().at_sample)
    }

    fn close_sample(&mut self) {
        self.sim.close_sample();
    }

    /// The exact Jacobian of `x' = A x + B δ + E g` and of the outputs, with
    /// `δ` the applied control (`sim::exchange`): `∂x'/∂x = A − B K` for the
    /// continuous law, `A` for the digital law (its control is held between
    /// samples) and the open loop; `∂x'/∂input = B ∂δ/∂input` (+ `E` for the
    /// gusts); `∂(state output)/∂x = I`; `∂δ/∂x = −K` (continuous law, else 0);
    /// `∂δ/∂input` as in Co-Simulation ([`Model::partial`]).
    fn exchange_partial(&self, unknown: &Variable, known: &Variable) -> f64 {
        match unknown.binding {
            Binding::Derivative(row) => {
                let direct = match known.binding {
                    Binding::State(k) => return self.sim.state_jacobian()[(row, k)],
                    Binding::Gust(k) => self.sim.exogenous_jacobian()[(row, N_INPUTS + k)],
                    _ => 0.0,
                };
                let g = self.sim.exogenous_jacobian();
                direct + (0..N_INPUTS).map(|c| g[(row, c)] * self.control_sensitivity(c, known)).sum::<f64>()
            }
            Binding::State(i) => match known.binding {
                Binding::State(k) => (i == k) as u8 as f64,
                _ => 0.0,
            },
            Binding::Control(i) if unknown.causality == description::Causality::Output => {
                self.control_sensitivity(i, known)
            }
            _ => self.partial(unknown, known),
        }
    }
}

/// Model Exchange helpers of [`SimulationModel`].
impl<T: Simulated> SimulationModel<T> {
    /// `der(x_k)` as read by `fmi2GetReal`.
    fn read_derivative(&self, k: usize) -> ModelResult<Value<'static>> {
        let mut dx = [0.0; N_STATES];
        self.sim.exchange_derivatives(&mut dx);
        dx.get(k).map(|&v| Value::Real(v)).ok_or_else(|| format!("state index {k} out of range"))
    }

    /// `∂δ_c/∂known` of the applied control `c`, for a known that is a state or an input.
    fn control_sensitivity(&self, c: usize, known: &Variable) -> f64 {
        match known.binding {
            Binding::State(k) => -self.sim.feedback()[(c, k)],
            // The plant's control inputs are the applied controls (open loop).
            Binding::Control(j) => (c == j) as u8 as f64,
            Binding::Gust(_) => 0.0,
            _ => fmukit::description::registered::<super::staged::Staged<Self>>()
                .map(|d| d.variables.all())
                .unwrap_or_default()
                .iter()
                .find(|v| v.binding == Binding::Control(c) && v.causality == description::Causality::Output)
                .map_or(0.0, |output| self.partial(output, known)),
        }
    }
}

/// The parameters of the digital controller (shared with `HelicopterController.fmu`).
pub fn store_digital_parameter(config: &mut Config, variable: &Variable, value: Value) -> ModelResult {
    let name = &variable.name;
    match variable.binding {
        Binding::ControllerType => {
            let item = item_name(&CONTROLLER_TYPE, value, variable)?;
            config.controller_type = ControllerType::from_name(item).ok_or_else(|| unknown(variable))?;
        }
        Binding::SamplePeriod => {
            let v = real(value, variable)?;
            if !(v > 0.0 && v <= crate::control::digital::MAX_SAMPLE_PERIOD) {
                return Err(format!("{name} = {v}: the sample period must be > 0 and <= 1 s"));
            }
            config.sample_period = v;
        }
        Binding::ControlDelay => {
            let v = integer(value, variable)?;
            config.control_delay = usize::try_from(v)
                .ok()
                .and_then(ControlDelay::from_samples)
                .ok_or_else(|| format!("{name} = {v}: the delay must be 0 or 1 samples"))?;
        }
        Binding::ActuatorLimits => config.actuator_limits = boolean(value, variable)?,
        Binding::DeltaMax(k) => {
            let v = real(value, variable)?;
            if v <= 0.0 {
                return Err(format!("{name} = {v}: an actuator travel must be > 0 rad"));
            }
            config.delta_max[k] = v;
        }
        Binding::Weights => {
            let item = item_name(&WEIGHT_SET, value, variable)?;
            config.weights = WeightSet::from_name(item).ok_or_else(|| unknown(variable))?;
        }
        Binding::XMax(k) => {
            let v = real(value, variable)?;
            if v <= 0.0 {
                return Err(format!("{name} = {v}: an allowable deviation must be > 0"));
            }
            config.x_max[k] = v;
        }
        _ => return Err(unknown(variable)),
    }
    Ok(())
}

/// The inverse of [`store_digital_parameter`].
pub fn load_digital_parameter(c: &Config, variable: &Variable) -> ModelResult<Value<'static>> {
    Ok(match variable.binding {
        Binding::ControllerType => Value::Integer(CONTROLLER_TYPE.value_of(c.controller_type.name())),
        Binding::SamplePeriod => Value::Real(c.sample_period),
        Binding::ControlDelay => Value::Integer(c.control_delay.samples() as i32),
        Binding::ActuatorLimits => Value::Boolean(c.actuator_limits),
        Binding::DeltaMax(k) => Value::Real(c.delta_max[k]),
        Binding::Weights => Value::Integer(WEIGHT_SET.value_of(c.weights.name())),
        Binding::XMax(k) => Value::Real(c.x_max[k]),
        _ => return Err(unknown(variable)),
    })
}

fn eigenvalue(sim: &Simulation, k: usize) -> ModelResult<nalgebra::Complex<f64>> {
    sim.open_loop_eigenvalues().get(k).copied().ok_or_else(|| format!("eigenvalue index {k} out of range"))
}
