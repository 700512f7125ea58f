//! One simulated helicopter: the plant of eq. (11), a gust input, and the LQR
//! controller through a tracking law, continuous (the paper's) or digital,
//! with held measurement noise, stepped exactly.
//!
//! Over an interval where every exogenous input is constant (commands, pilot
//! inputs, gusts, the held noise sample and — digital — the held control), the
//! system is `x' = F x + G e` with `G = [B E]`, `E = −A[:, (u, v, w)]` the gust
//! matrix ([`Plant::gust_matrix`]), and `e = [δ_e; g]`:
//!
//! - **continuous** (the paper's Fig. 5 with the noise of Fig. 6): `F = A − B K`,
//!   `δ_e = δ_pilot + δ_target + K (x_target − n)`, applied `δ = δ_e − K x`;
//! - **digital** (`control::digital`): `F = A`, `δ_e` = the applied control,
//!   held between the controller's sample instants `t_k = t₀ + k·Ts`, where it
//!   changes (see [`DigitalController`]);
//! - **open loop**: `F = A`, `δ_e = δ_pilot`.
//!
//! Each interval is advanced with the exact zero-order-hold discretisation of
//! that system (`control::discretize`), so results do not depend on the step
//! size; a step is split at noise-sample instants (continuous) and at
//! controller sample instants (digital).

pub mod config;
mod digital;
mod exchange;
pub mod noise;
pub mod schedule;
pub mod snapshot;

pub use config::{Config, ControllerType, InvalidParameter, WeightSet};

use crate::analysis;
use crate::control::digital::{digital_lqr, DigitalDesign};
use crate::control::discretize::{Discretization, DiscretizationCache, STATE_FLUSH_BELOW};
use crate::control::lqr::lqr;
use crate::control::tracking::{self, References, SteadyStateMap, Target, N_REFERENCES};
use crate::control::{Gain, InputWeight, StateWeight};
use crate::model::layout::{N_EXOGENOUS, N_GUSTS, N_INPUTS, N_STATES};
use crate::model::{ExogenousMatrix, Plant, SystemMatrix};
pub use digital::DigitalController;
use nalgebra::{Complex, SVector};
use noise::MeasurementNoise;
use snapshot::{DigitalState, DynamicState, Snapshot};

/// State vector `x` of eq. (11).
pub type StateVector = SVector<f64, N_STATES>;
/// Control vector `δ = [lat lon ped col]`.
pub type ControlVector = SVector<f64, N_INPUTS>;
/// The exogenous inputs of an interval, `e = [δ_e; g]`.
pub type ExogenousVector = SVector<f64, N_EXOGENOUS>;

/// Why a simulation could not be built or stepped. Messages name the cause as
/// an FMU user can act on it.
#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    InvalidParameter(InvalidParameter),
    /// The LQR design failed (Q, R or the model).
    Design(String),
    /// The step was refused; the simulation is unchanged.
    InvalidStep(String),
    /// A schedule cannot start at this start time ([`schedule`]).
    StartTime(String),
}

impl std::fmt::Display for SimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SimError::InvalidParameter(p) => write!(f, "invalid parameter: {p}"),
            SimError::Design(msg) => write!(f, "controller design failed: {msg}"),
            SimError::InvalidStep(msg) => write!(f, "step refused: {msg}"),
            SimError::StartTime(msg) => write!(f, "{msg}"),
        }
    }
}

impl std::error::Error for SimError {}

/// The exogenous inputs: commands (`*_ref`), pilot inputs (`pilot_*`, or the
/// plant's control inputs), the gust (`*_gust`, body axes, ft/s) and, when the
/// plant is outside ([`Config::plant_outside`]), the measured states.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    pub references: References,
    pub pilot: [f64; N_INPUTS],
    pub gust: [f64; N_GUSTS],
    pub measured: [f64; N_STATES],
}

/// Most noise or controller samples one step may cross (and Model Exchange
/// time events or noise samples one `fmi2NewDiscreteStates` may handle)
/// before it is refused: each costs ~0.6–0.7 µs (thirteen normal draws and a
/// state advance, or a controller sample), so the longest accepted call takes
/// ~0.2 s on the test machine, ~0.4 s when it is loaded (issue 24: a call
/// returns within about a second; docs/IMPORTERS.md, `examples/call_bounds.rs`).
/// Was 10⁷ (5–7 s).
pub const MAX_NOISE_SAMPLES_PER_STEP: u64 = 250_000;

/// One simulated helicopter.
#[derive(Debug, Clone)]
pub struct Simulation {
    // Only what stepping needs is kept: A, B and the closed loop are rebuilt
    // from Table 3 and K when a new step size is discretised (rare), so that
    // 10,000 instances fit in 50 MB.
    config: Config,
    /// The continuous LQR gain `K` of the design (also when it does not act;
    /// zero when that design failed and does not act).
    gain: Gain,
    /// Why the continuous design failed, when it does not act.
    continuous_design_error: Option<String>,
    /// The digital controller, when it is the one that acts.
    digital: Option<Box<DigitalController>>,
    open_loop_eigenvalues: Vec<Complex<f64>>,
    steady_state: SteadyStateMap,
    cache: DiscretizationCache,
    time: f64,
    x: StateVector,
    inputs: Inputs,
    noise: MeasurementNoise,
    /// Whether noise boundaries split steps (continuous controller on, some σ > 0).
    noise_splits: bool,
    /// Whether some σ > 0 (the noise is drawn at all).
    noise_active: bool,
    /// The shortest period of the events that split steps (∞: none), for the event tolerance.
    event_period: f64,
    /// `e` of the current interval (see the module comment).
    held: ExogenousVector,
}

impl Simulation {
    /// Designs the controller for `config` and starts at `start_time` from
    /// its initial state (`Config::initial_state`; the measured inputs when
    /// the plant is outside).
    pub fn new(config: Config, start_time: f64) -> Result<Self, SimError> {
        Simulation::new_after(None, config, start_time)
    }

    /// As [`Simulation::new`], but the designs (continuous and digital LQR,
    /// feedforward) are taken from `previous` when they were computed from the
    /// same [`DesignInputs`]: the designs are deterministic functions of those,
    /// so the result is the same bit for bit, without the Riccati equations.
    /// An instance started again after `fmi2Reset` passes its last simulation
    /// (a campaign's runs differ in the flown plant, not in the design one).
    pub fn new_after(previous: Option<&Simulation>, config: Config, start_time: f64) -> Result<Self, SimError> {
        config.validate().map_err(SimError::InvalidParameter)?;
        if !start_time.is_finite() {
            return Err(SimError::InvalidStep(format!("start time {start_time} is not finite")));
        }
        schedule::check_config(&config, start_time).map_err(SimError::StartTime)?;
        let inputs = DesignInputs::of(&config);
        let designs = match previous {
            Some(previous) if DesignInputs::of(&previous.config) == inputs => previous.designs(),
            _ => Designs::compute(&config, &inputs)?,
        };
        let Designs { gain, continuous_design_error, steady_state, digital } = designs;
        let digital = digital.map(|design| {
            Box::new(DigitalController {
                design,
                origin: start_time,
                state: DigitalState::default(),
                bias: ControlVector::zeros(),
            })
        });
        let open_loop_eigenvalues = analysis::eigenvalues(&config.flown_plant().a);
        let noise = MeasurementNoise::new(config.noise_std, config.noise_period, config.noise_seed, start_time);
        let noise_active = noise.is_active();
        let noise_splits = config.controller_enabled && !config.is_digital() && noise_active;
        let x = if config.plant_outside { StateVector::zeros() } else { StateVector::from(config.initial_state) };
        let event_period = match (&digital, noise_splits) {
            (Some(_), _) => config.sample_period,
            (None, true) => config.noise_period,
            (None, false) => f64::INFINITY,
        };
        let mut sim = Simulation {
            config,
            gain,
            continuous_design_error,
            digital,
            open_loop_eigenvalues,
            steady_state,
            cache: DiscretizationCache::default(),
            time: start_time,
            x,
            inputs: Inputs::default(),
            noise,
            noise_splits,
            noise_active,
            event_period,
            held: ExogenousVector::zeros(),
        };
        sim.refresh_bias();
        if sim.digital.is_some() {
            // Sample 0 at the start time, with c_{-1} = 0.
            sim.take_sample(0.0);
        }
        sim.refresh_held_input();
        Ok(sim)
    }

    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The designs of this simulation, for a [`Simulation::new_after`] with the same inputs.
    fn designs(&self) -> Designs {
        Designs {
            gain: self.gain,
            continuous_design_error: self.continuous_design_error.clone(),
            steady_state: self.steady_state.clone(),
            digital: self.digital.as_ref().map(|d| d.design.clone()),
        }
    }

    /// The plant of the configured flight condition and variant (rebuilt from Table 3).
    pub fn plant(&self) -> Plant {
        self.config.flown_plant()
    }

    /// The continuous LQR gain `K` of the design (also when it does not act).
    pub fn gain(&self) -> &Gain {
        &self.gain
    }

    /// The continuous gain, or why its design failed (when it does not act).
    pub fn continuous_gain(&self) -> Result<&Gain, SimError> {
        match &self.continuous_design_error {
            None => Ok(&self.gain),
            Some(message) => Err(SimError::Design(message.clone())),
        }
    }

    /// The digital controller, when it is the one that acts.
    pub fn digital(&self) -> Option<&DigitalController> {
        self.digital.as_deref()
    }

    /// The continuous feedback actually applied: `K`, or zero (open loop or digital).
    pub fn feedback(&self) -> Gain {
        if self.config.controller_enabled && self.digital.is_none() {
            self.gain
        } else {
            Gain::zeros()
        }
    }

    /// The matrix the state evolves with between events: `A − B K` for the
    /// continuous loop, `A` otherwise.
    pub fn system_matrix(&self) -> SystemMatrix {
        self.system().0
    }

    /// `(F, G)` of `x' = F x + G e`.
    pub fn system(&self) -> (SystemMatrix, ExogenousMatrix) {
        system_of(&self.config, &self.gain, self.digital.is_some())
    }

    /// Eigenvalues of the open-loop `A` (Table 2 for forward flight, paper variant).
    pub fn open_loop_eigenvalues(&self) -> &[Complex<f64>] {
        &self.open_loop_eigenvalues
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn state(&self) -> &StateVector {
        &self.x
    }

    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    /// `e` of the current interval, `x' = F x + G e`.
    pub fn held_input(&self) -> &ExogenousVector {
        &self.held
    }

    /// The measurement noise currently held (zero where σ = 0).
    pub fn noise_sample(&self) -> &StateVector {
        &self.noise.sample
    }

    /// The control before the actuator limits: `δ_pilot` plus the controller's
    /// command (equal to [`Self::controls`] unless a digital channel saturates).
    pub fn commanded_controls(&self) -> ControlVector {
        let pilot = ControlVector::from(self.inputs.pilot);
        match (&self.digital, self.config.controller_enabled) {
            (Some(digital), _) => pilot + digital.acting(),
            (None, true) => self.held.fixed_rows::<N_INPUTS>(0) - self.gain * self.x,
            (None, false) => pilot,
        }
    }

    /// The applied control `δ` at the current time.
    pub fn controls(&self) -> ControlVector {
        let commanded = self.commanded_controls();
        if self.digital.is_some() && self.config.actuator_limits {
            let limits = ControlVector::from(self.config.delta_max);
            commanded.zip_map(&limits, |c, limit| c.clamp(-limit, limit))
        } else {
            commanded
        }
    }

    /// How many control channels are at their limit (digital with limits only).
    pub fn saturated_channels(&self) -> usize {
        if self.digital.is_none() || !self.config.actuator_limits {
            return 0;
        }
        let commanded = self.commanded_controls();
        commanded.iter().zip(&self.config.delta_max).filter(|(c, limit)| c.abs() >= **limit).count()
    }

    /// The regulation target of the current commands.
    pub fn target(&self) -> Target {
        tracking::target(self.config.tracking, &self.steady_state, &self.inputs.references)
    }

    /// The equilibrium map of the feedforward law.
    pub fn steady_state_map(&self) -> &SteadyStateMap {
        &self.steady_state
    }

    /// Sets the commands, pilot inputs and gusts held from now on (finite values only).
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), SimError> {
        let all = inputs.references.iter().chain(&inputs.pilot).chain(&inputs.gust);
        if let Some(bad) = all.copied().find(|v| !v.is_finite()) {
            return Err(SimError::InvalidStep(format!("input value {bad} is not finite")));
        }
        if let Some(bad) = inputs.measured.iter().find(|v| !v.is_finite()) {
            return Err(SimError::InvalidStep(format!("measured state {bad} is not finite")));
        }
        let references_changed = inputs.references != self.inputs.references;
        let measurement_changed = self.config.plant_outside && inputs.measured != self.inputs.measured;
        self.inputs = inputs;
        if self.config.plant_outside {
            self.x = StateVector::from(inputs.measured);
        }
        if references_changed {
            self.refresh_bias();
        }
        if references_changed || measurement_changed {
            self.retake_sample();
        }
        self.refresh_held_input();
        Ok(())
    }

    /// Sets one command (`index` into `layout::REFERENCES`).
    pub fn set_reference(&mut self, index: usize, value: f64) -> Result<(), SimError> {
        let mut inputs = self.inputs;
        *inputs.references.get_mut(index).ok_or_else(|| out_of_range("reference", index, N_REFERENCES))? = value;
        self.set_inputs(inputs)
    }

    /// Sets one pilot input (`index` into `layout::INPUTS`).
    pub fn set_pilot(&mut self, index: usize, value: f64) -> Result<(), SimError> {
        let mut inputs = self.inputs;
        *inputs.pilot.get_mut(index).ok_or_else(|| out_of_range("pilot input", index, N_INPUTS))? = value;
        self.set_inputs(inputs)
    }

    /// Advances the simulation by `h` seconds; on error nothing changes.
    pub fn step(&mut self, h: f64) -> Result<(), SimError> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(SimError::InvalidStep(format!("step size h = {h} must be finite and > 0")));
        }
        self.step_to(self.time + h)
    }

    /// Advances the simulation to the time `end` (> the current time); on error
    /// nothing changes.
    #[inline]
    pub fn step_to(&mut self, end: f64) -> Result<(), SimError> {
        // `end > time` is false for NaN.
        if !(end > self.time && end < f64::INFINITY) {
            return Err(bad_end_time(end, self.time));
        }
        if !self.noise_splits && self.digital.is_none() {
            // One exact interval; `advance_to` changes nothing on error.
            return self.advance_to(end);
        }
        let tolerance = self.step_tolerance(end);
        let event = self.next_event();
        if event >= end - tolerance {
            // No event inside the step (the usual case, h ≤ the sample period):
            // one atomic interval, then the events due at its end.
            self.advance_to(end)?;
            if event <= end + tolerance {
                self.handle_events(tolerance);
            }
            return Ok(());
        }
        self.check_sample_count(end)?;
        let saved = (self.time, self.x, self.noise.clone(), self.held, self.digital_state());
        let result = self.advance_through_events(end);
        if result.is_err() {
            let digital;
            (self.time, self.x, self.noise, self.held, digital) = saved;
            if let (Some(controller), Some(state)) = (self.digital.as_mut(), digital) {
                controller.state = state;
            }
        }
        result
    }

    fn digital_state(&self) -> Option<DigitalState> {
        self.digital.as_ref().map(|d| d.state)
    }

    /// Refuses a step that would cross more noise or controller samples than
    /// [`MAX_NOISE_SAMPLES_PER_STEP`].
    fn check_sample_count(&self, end: f64) -> Result<(), SimError> {
        let h = end - self.time;
        let noise_samples = if self.noise_active && self.config.controller_enabled {
            ((end - self.noise.next_boundary()) / self.noise.period).max(0.0)
        } else {
            0.0
        };
        if noise_samples > MAX_NOISE_SAMPLES_PER_STEP as f64 {
            return Err(SimError::InvalidStep(format!(
                "step size h = {h:e} crosses {noise_samples:.3e} noise samples (noise_period = {}); at most {MAX_NOISE_SAMPLES_PER_STEP} per step",
                self.noise.period
            )));
        }
        if let Some(digital) = &self.digital {
            let samples = ((end - digital.instant(digital.state.next_sample)) / digital.period()).max(0.0);
            if samples > MAX_NOISE_SAMPLES_PER_STEP as f64 {
                return Err(SimError::InvalidStep(format!(
                    "step size h = {h:e} crosses {samples:.3e} controller samples (sample_period = {}); at most {MAX_NOISE_SAMPLES_PER_STEP} per step",
                    digital.period()
                )));
            }
        }
        Ok(())
    }

    /// The next instant at which a held input changes: a noise boundary
    /// (continuous loop with noise) or a controller sample (digital).
    fn next_event(&self) -> f64 {
        let noise = if self.noise_splits { self.noise.next_boundary() } else { f64::INFINITY };
        let sample = self.digital.as_ref().map_or(f64::INFINITY, |d| d.instant(d.state.next_sample));
        noise.min(sample)
    }

    /// How close to the end of a step to `end` an event counts as at the end.
    ///
    /// Events within rounding of the step's end belong to the end: an importer
    /// that accumulates `t += h` drifts by many ulps, and a sliver of a sub-step
    /// would cost a new discretisation for nothing. Moving an event by a
    /// millionth of a step changes nothing measurable.
    #[inline]
    fn step_tolerance(&self, end: f64) -> f64 {
        1e-6 * (end - self.time).min(self.event_period) + 4.0 * f64::EPSILON * end.abs()
    }

    /// Advances to `end`, splitting the interval at every event.
    fn advance_through_events(&mut self, end: f64) -> Result<(), SimError> {
        let tolerance = self.step_tolerance(end);
        loop {
            let event = self.next_event();
            if event >= end - tolerance {
                break;
            }
            self.advance_to(event)?;
            self.handle_events(tolerance);
        }
        self.advance_to(end)?;
        if (self.next_event() - end).abs() <= tolerance {
            self.handle_events(tolerance);
        }
        Ok(())
    }

    /// Handles the events due at the current time (within `tolerance`): the
    /// noise sample first (a measurement at `t` sees the sample that starts at `t`).
    fn handle_events(&mut self, tolerance: f64) {
        if self.noise_splits && self.noise.next_boundary() <= self.time + tolerance {
            self.noise.advance_sample();
        }
        let sample_due = self.digital.as_ref().is_some_and(|d| d.instant(d.state.next_sample) <= self.time + tolerance);
        if sample_due {
            self.take_sample(tolerance);
        }
        self.refresh_held_input();
    }

    /// The digital controller samples at the current time: the noise moves to
    /// the sample covering it, the command of the previous sample goes in
    /// flight, and the new command is computed.
    fn take_sample(&mut self, tolerance: f64) {
        let y = if self.noise_active {
            while self.noise.next_boundary() <= self.time + tolerance {
                self.noise.advance_sample();
            }
            self.x + self.noise.sample
        } else {
            self.x
        };
        let limits = self.config.actuator_limits.then_some(&self.config.delta_max);
        let Some(digital) = self.digital.as_mut() else { return };
        digital.state.in_flight = digital.state.command;
        digital.state.command = digital.command(&y, limits).into();
        digital.state.next_sample += 1;
        digital.state.at_sample = true;
    }

    /// Recomputes the command of the sample at the current time after the
    /// references changed at that instant.
    fn retake_sample(&mut self) {
        let y = self.x + self.noise.sample;
        let limits = self.config.actuator_limits.then_some(&self.config.delta_max);
        if let Some(digital) = self.digital.as_mut().filter(|d| d.state.at_sample) {
            digital.state.command = digital.command(&y, limits).into();
        }
    }

    /// Ends the digital controller's sample at the current time: inputs set
    /// from now on no longer recompute its command, they are measured at the
    /// next sample (Scheduled Execution, after an activation).
    pub fn close_sample(&mut self) {
        if let Some(digital) = self.digital.as_mut() {
            digital.state.at_sample = false;
        }
    }

    /// `δ_t + Kx x_t + Ku δ_t` of the digital law, after the references changed.
    fn refresh_bias(&mut self) {
        let target = self.target();
        if let Some(digital) = self.digital.as_mut() {
            digital.bias = target.delta + digital.design.kx * target.x + digital.design.ku * target.delta;
        }
    }

    /// Advances to `t` with the inputs held: `x ← Φ x + Γ e`.
    #[inline]
    fn advance_to(&mut self, t: f64) -> Result<(), SimError> {
        let dt = t - self.time;
        if dt < 0.0 {
            return Err(SimError::InvalidStep(format!("time would run backwards ({} to {t})", self.time)));
        }
        if dt > 0.0 && self.config.plant_outside {
            // The states are measured inputs, held over the step.
            if let Some(digital) = self.digital.as_mut() {
                digital.state.at_sample = false;
            }
        } else if dt > 0.0 {
            let next = match self.cache.find(dt) {
                Some(step) => next_state(step, &self.x, &self.held, dt)?,
                None => {
                    let (f, g) = system_of(&self.config, &self.gain, self.digital.is_some());
                    let Some(fresh) = Discretization::new(&f, &g, dt) else {
                        return Err(overflow(format!("step size h = {dt:e} overflows the state transition matrix")));
                    };
                    // Held only once the step succeeded: the cache's layout is
                    // part of a saved state, which a refused step must not change.
                    let next = next_state(&fresh, &self.x, &self.held, dt)?;
                    self.cache.insert(fresh);
                    next
                }
            };
            self.x = next;
            if let Some(digital) = self.digital.as_mut() {
                digital.state.at_sample = false;
            }
        }
        self.time = t;
        Ok(())
    }

    /// Recomputes `e = [δ_e; g]` after the inputs, the noise sample or the
    /// digital command changed.
    fn refresh_held_input(&mut self) {
        let pilot = ControlVector::from(self.inputs.pilot);
        let control = if self.digital.is_some() {
            self.controls()
        } else if self.config.controller_enabled {
            let target = self.target();
            pilot + target.delta + self.gain * (target.x - self.noise.sample)
        } else {
            pilot
        };
        self.held.fixed_rows_mut::<N_INPUTS>(0).copy_from(&control);
        self.held.fixed_rows_mut::<N_GUSTS>(N_INPUTS).copy_from(&SVector::from(self.inputs.gust));
    }

    /// The whole state (configuration and dynamic state) as plain data.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            config: self.config.clone(),
            dynamic: DynamicState {
                time: self.time,
                x: self.x.into(),
                inputs: self.inputs,
                noise_rng: self.noise.rng,
                noise_sample_index: self.noise.sample_index,
                noise_sample: self.noise.sample.into(),
                noise_origin: self.noise.origin,
                cache: self.cache.layout(),
                digital: self.digital_state().unwrap_or_default(),
                sample_origin: self.digital.as_ref().map_or(self.noise.origin, |d| d.origin),
            },
        }
    }

    /// A simulation in the state of `snapshot` (redesigns only if the configuration differs).
    pub fn restore(&mut self, snapshot: &Snapshot) -> Result<(), SimError> {
        let d = &snapshot.dynamic;
        d.validate(&snapshot.config).map_err(|e| SimError::InvalidStep(e.to_string()))?;
        // A state saved before initialization may hold any start time; one that
        // runs must have schedules that can be stepped (a crafted blob could
        // hold an origin whose next sample instant never moves on).
        schedule::check_config(&snapshot.config, d.sample_origin).map_err(SimError::StartTime)?;
        schedule::check_config(&snapshot.config, d.noise_origin).map_err(SimError::StartTime)?;
        let mut sim = if snapshot.config != self.config {
            Simulation::new(snapshot.config.clone(), d.sample_origin)?
        } else {
            self.clone()
        };
        sim.inputs = d.inputs;
        sim.time = d.time;
        sim.x = StateVector::from(if sim.config.plant_outside { d.inputs.measured } else { d.x });
        sim.noise.rng = d.noise_rng;
        sim.noise.sample_index = d.noise_sample_index;
        sim.noise.sample = StateVector::from(d.noise_sample);
        sim.noise.origin = d.noise_origin;
        if let Some(digital) = sim.digital.as_mut() {
            digital.origin = d.sample_origin;
            digital.state = d.digital;
        }
        sim.refresh_bias();
        let system = sim.system();
        sim.cache.restore(&d.cache, || system);
        sim.refresh_held_input();
        *self = sim;
        Ok(())
    }

    /// Builds a simulation from a snapshot alone.
    pub fn from_snapshot(snapshot: &Snapshot) -> Result<Self, SimError> {
        let mut sim = Simulation::new(snapshot.config.clone(), snapshot.dynamic.sample_origin)?;
        sim.restore(snapshot)?;
        Ok(sim)
    }
}

/// Everything the designs of a configuration are computed from: the design
/// plant, the weights, which controller acts, and the sampling of the digital
/// one. Equal inputs give equal designs (the computations are deterministic).
#[derive(Debug, Clone, PartialEq)]
struct DesignInputs {
    plant: Plant,
    q_diag: [f64; N_STATES],
    r_diag: [f64; N_INPUTS],
    /// Names the weights in a design failure's message.
    weights: String,
    controller_enabled: bool,
    /// `(sample_period, control_delay)` when the digital controller acts.
    digital: Option<(f64, crate::control::digital::ControlDelay)>,
}

impl DesignInputs {
    fn of(config: &Config) -> Self {
        let (q_diag, r_diag) = config.weight_diagonals();
        DesignInputs {
            plant: config.design_plant(),
            q_diag,
            r_diag,
            weights: config.weights_description(),
            controller_enabled: config.controller_enabled,
            digital: config.is_digital().then_some((config.sample_period, config.control_delay)),
        }
    }
}

/// The designs of a simulation: the continuous LQR gain (or why it failed,
/// when it does not act), the feedforward's equilibrium map, and the digital
/// design when the digital controller acts.
struct Designs {
    gain: Gain,
    continuous_design_error: Option<String>,
    steady_state: SteadyStateMap,
    digital: Option<DigitalDesign>,
}

impl Designs {
    fn compute(config: &Config, inputs: &DesignInputs) -> Result<Self, SimError> {
        // The controller (gains, feedforward) knows the design plant; the
        // open-loop eigenvalues are those of the flown one.
        let plant = &inputs.plant;
        let q = StateWeight::from_diagonal(&SVector::from(inputs.q_diag));
        let r = InputWeight::from_diagonal(&SVector::from(inputs.r_diag));
        let weights = &inputs.weights;
        // The continuous design is needed only when it acts; otherwise a failure
        // is kept and reported when its gain is read.
        let (gain, continuous_design_error) = match lqr(&plant.a, &plant.b, &q, &r) {
            Ok(design) => (design.k, None),
            Err(e) => {
                let message = format!("the continuous LQR for {weights} has no solution: {e}");
                if config.controller_enabled && !config.is_digital() {
                    return Err(SimError::Design(message));
                }
                (Gain::zeros(), Some(message))
            }
        };
        let steady_state = SteadyStateMap::new(&plant.a, &plant.b).map_err(|e| SimError::Design(e.to_string()))?;
        let digital = match inputs.digital {
            Some((sample_period, control_delay)) => {
                Some(digital_lqr(&plant.a, &plant.b, &q, &r, sample_period, control_delay).map_err(|e| {
                    SimError::Design(format!(
                        "the digital LQR for {weights}, sample_period = {sample_period} s, control_delay = {}: {e}",
                        control_delay.samples()
                    ))
                })?)
            }
            None => None,
        };
        Ok(Designs { gain, continuous_design_error, steady_state, digital })
    }
}

/// `(F, G)` of `x' = F x + G e` for a configuration: `A − B K` for the acting
/// continuous loop, `A` for the digital loop and the open loop; `G = [B E]`.
fn system_of(config: &Config, gain: &Gain, digital: bool) -> (SystemMatrix, ExogenousMatrix) {
    let plant = config.flown_plant();
    let f = if config.controller_enabled && !digital { plant.a - plant.b * gain } else { plant.a };
    (f, plant.exogenous_matrix())
}

#[cold]
fn bad_end_time(end: f64, time: f64) -> SimError {
    if end.is_finite() {
        SimError::InvalidStep(format!(
            "end time {end:e} does not advance the time {time:e} (too small a step for double precision?)"
        ))
    } else {
        SimError::InvalidStep(format!("end time {end} is not finite"))
    }
}

#[cold]
/// `Φ x + Γ e` over one interval of length `dt`, refused when it is not finite.
#[inline(always)]
fn next_state(
    step: &Discretization,
    x: &StateVector,
    held: &ExogenousVector,
    dt: f64,
) -> Result<StateVector, SimError> {
    let mut next = step.advance(x, held);
    // A loop regulating to zero would decay into subnormals, which make
    // every later step ~10× slower on x86 (docs/IMPORTERS.md). Branch-free,
    // so that the compiler vectorises it.
    next.apply(|v| *v = if v.abs() < STATE_FLUSH_BELOW { 0.0 } else { *v });
    // NaN and ±Inf propagate into the sum (as does an overflow of it,
    // which only values near 1e308, useless anyway, can cause).
    if !next.sum().is_finite() {
        return Err(overflow(format!("the state overflows over h = {dt:e} (the open-loop model is unstable)")));
    }
    Ok(next)
}

fn overflow(message: String) -> SimError {
    SimError::InvalidStep(message)
}

fn out_of_range(what: &str, index: usize, len: usize) -> SimError {
    SimError::InvalidStep(format!("{what} index {index} out of range 0..{len}"))
}
