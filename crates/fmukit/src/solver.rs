//! Co-Simulation of a Model Exchange model by a fixed-step forward Euler
//! solver with events: how the Reference FMUs step their models, so that a
//! model written for Model Exchange gets Co-Simulation with one registration
//! (`fmu::<M>().co_simulation_by_solver(step)`).
//!
//! One internal step of `h = STEP` from `t_n = t_0 + n·h`:
//!
//! 1. `x ← x + h · f(t_n, x)` (the model's derivatives at the step's start);
//! 2. `t ← t_0 + (n + 1)·h` (counted from the start, so that time does not
//!    drift by rounding);
//! 3. a **state event** when an event indicator changed sign since the last
//!    step (`z ≤ 0` before and `z > 0` now, or `z > 0` before and `z ≤ 0`
//!    now); a **time event** when `t` reached the model's next event time;
//! 4. at an event: in FMI 2.0, and in FMI 3.0 without event mode, the model
//!    handles it at once ([`ModelExchange::update_discrete_states`]) — in FMI
//!    3.0 the indicators are then evaluated again, so a state the event moved
//!    does not count twice; in FMI 3.0 with event mode, the step reports
//!    `eventHandlingNeeded` and the importer updates the discrete states in
//!    Event Mode; with early return allowed, the step stops there.
//!
//! The model's request to end the simulation (`terminateSimulation` of an
//! event update, the solver's or the importer's in Event Mode) ends the
//! communication step after the internal step that handled it, and it stays
//! until an event update says otherwise: a step after it takes one internal
//! step and reports it again — as the Reference FMUs do, whose flag is the
//! instance's (an importer such as fmpy in event mode steps on after
//! `fmi3UpdateDiscreteStates` asked to end; the next step ends it). In FMI
//! 2.0 the `fmi2Discard` that reports it leaves the slave in stepFailed
//! (FMI 2.0.5 §4.2.4), which refuses further steps.
//!
//! A communication step takes internal steps while the next one ends no later
//! than the communication point (within 1e-5, absolute or relative, the
//! Reference FMUs' tolerance), so a communication step that is not a
//! multiple of `h` ends at the last internal step before its end.

use crate::codec::{Reader, Writer};
use crate::description::CoSimulationAttributes;
use crate::model::{EventUpdate, ModelExchange, ModelResult};
use crate::slots::{CoSimulationSlot, Solver, StepOptions, Stepped};
use crate::Edition;

/// Internal steps and communication points closer than this are the same instant.
const EPSILON: f64 = 1.0e-5;

/// The most internal steps one communication step may take: every accepted
/// call must return promptly (a step of 1e300 s would otherwise run for
/// ever); a longer step is refused with a message, changing nothing.
pub const MAX_INTERNAL_STEPS: f64 = 1.0e6;

/// Whether `a` and `b` are the same instant, absolutely or relatively within [`EPSILON`].
pub fn is_close(a: f64, b: f64) -> bool {
    (a - b).abs() <= EPSILON || (a - b).abs() <= EPSILON * a.abs().max(b.abs())
}

/// The solver's state, saved with FMU states.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SolverState {
    pub start_time: f64,
    /// Internal steps taken since the start.
    pub steps: u64,
    /// Where the next communication step must begin.
    pub next_communication_point: f64,
    /// The internal step (the model's `STEP`).
    pub step: f64,
    /// The event indicators after the last internal step.
    pub indicators: Vec<f64>,
    /// The last event update asked to end the simulation.
    pub terminated: bool,
    /// Continuous states and derivatives (scratch, sized at the start).
    pub(crate) x: Vec<f64>,
    pub(crate) dx: Vec<f64>,
    pub(crate) z: Vec<f64>,
}

impl SolverState {
    /// The time of the last internal step: t_0 + n·h (n·h, not a sum of h's).
    pub fn time(&self) -> f64 {
        self.start_time + self.steps as f64 * self.step
    }
}

/// How many continuous states and event indicators the solver integrates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sizes {
    pub states: usize,
    pub indicators: usize,
    /// The internal step (s): the registration's.
    pub step: f64,
}

impl<M: ModelExchange> CoSimulationSlot<M> for Solver {
    const ATTRIBUTES: Option<CoSimulationAttributes> = Some(CoSimulationAttributes {
        variable_step_size: true,
        has_event_mode: true,
        might_return_early: true,
        // The registration's step (`co_simulation_by_solver(step)`).
        fixed_internal_step: None,
    });
    type State = SolverState;

    fn initialize(model: &mut M, state: &mut SolverState, start_time: f64, sizes: Sizes) -> ModelResult {
        state.start_time = start_time;
        state.step = sizes.step;
        state.steps = 0;
        state.next_communication_point = start_time;
        state.terminated = false;
        state.x = vec![0.0; sizes.states];
        state.dx = vec![0.0; sizes.states];
        state.indicators = vec![0.0; sizes.indicators];
        state.z = vec![0.0; sizes.indicators];
        model.event_indicators(&mut state.indicators)
    }

    fn step(
        model: &mut M,
        state: &mut SolverState,
        current: f64,
        h: f64,
        options: StepOptions,
    ) -> ModelResult<Stepped> {
        if !is_close(current, state.next_communication_point) {
            return Err(format!(
                "currentCommunicationPoint = {current} is not where the last step ended ({}); steps must be consecutive",
                state.next_communication_point
            ));
        }
        let internal_steps = h / state.step;
        if internal_steps.is_nan() || internal_steps > MAX_INTERNAL_STEPS {
            return Err(format!(
                "communicationStepSize = {h} needs {internal_steps:e} internal steps of {} s; at most {MAX_INTERNAL_STEPS:e} per fmi*DoStep",
                state.step
            ));
        }
        let fmi3 = options.edition == Edition::Fmi3;
        let next_communication_point = current + h;
        // Far from t = 0 a step can be below the resolution of the time: it would never end.
        if next_communication_point <= current || state.time() + state.step <= state.time() {
            return Err(format!(
                "at t = {current:e} a step of {h:e} s (internal steps of {} s) is below the resolution of the time",
                state.step
            ));
        }
        let mut event_pending = false;
        let mut terminate = state.terminated;
        let mut reached;
        loop {
            let next_step_time = state.time() + state.step;
            reached = next_step_time > next_communication_point && !is_close(next_step_time, next_communication_point);
            if reached || (event_pending && options.early_return_allowed) {
                break;
            }
            if event_pending {
                terminate = model.update_discrete_states()?.terminate_simulation;
                event_pending = false;
            }
            let event = euler_step(model, state)?;
            if event {
                if fmi3 && options.event_mode_used {
                    event_pending = true;
                } else {
                    terminate = model.update_discrete_states()?.terminate_simulation;
                    if fmi3 {
                        model.event_indicators(&mut state.indicators)?;
                    }
                }
                if fmi3 && options.early_return_allowed {
                    break;
                }
            }
            if terminate {
                break;
            }
        }
        state.next_communication_point = if reached { next_communication_point } else { state.time() };
        state.terminated = terminate;
        Ok(Stepped {
            early_return: options.early_return_allowed && !reached,
            event_handling_needed: event_pending,
            terminate_simulation: terminate,
            time: state.time(),
        })
    }

    fn current_time(state: &SolverState, _: f64) -> f64 {
        state.next_communication_point
    }

    fn update_discrete_states(model: &mut M, state: &mut SolverState) -> ModelResult<EventUpdate> {
        let update = model.update_discrete_states()?;
        state.terminated = update.terminate_simulation;
        Ok(update)
    }

    /// Sizes the scratch vectors for the states and indicators there are now,
    /// and reads the indicators afresh (the parameters changed them), as the
    /// Reference FMUs do when a configuration mode ends. Nothing changes on error.
    fn reconfigured(model: &mut M, state: &mut SolverState, sizes: Sizes) -> ModelResult {
        let mut indicators = vec![0.0; sizes.indicators];
        model.event_indicators(&mut indicators)?;
        state.indicators = indicators;
        state.z = vec![0.0; sizes.indicators];
        state.x = vec![0.0; sizes.states];
        state.dx = vec![0.0; sizes.states];
        Ok(())
    }

    fn encode_state(state: &SolverState, w: &mut Writer) {
        w.f64(state.step);
        w.f64(state.start_time);
        w.u64(state.steps);
        w.f64(state.next_communication_point);
        w.u32(state.indicators.len() as u32);
        w.f64s(&state.indicators);
        w.u32(state.x.len() as u32);
        w.bool(state.terminated);
    }

    fn decode_state(r: &mut Reader<'_>) -> ModelResult<SolverState> {
        let step = r.finite("the solver's step")?;
        // 0 is the solver before initialization (an FMU state taken in
        // Instantiated or Initialization Mode, or of a Model Exchange instance).
        if step < 0.0 {
            return Err(format!("serialized state has a solver step of {step}"));
        }
        let start_time = r.finite("the solver's start time")?;
        let steps = r.u64()?;
        let next_communication_point = r.finite("the next communication point")?;
        let n = r.u32()? as usize;
        if n > 1 << 16 {
            return Err(format!("serialized state has {n} event indicators"));
        }
        let indicators = (0..n).map(|_| r.f64()).collect::<Result<Vec<_>, _>>()?;
        let states = r.u32()? as usize;
        if states > 1 << 20 {
            return Err(format!("serialized state has {states} continuous states"));
        }
        let terminated = r.bool("whether the model asked to end the simulation")?;
        Ok(SolverState {
            step,
            start_time,
            steps,
            next_communication_point,
            indicators,
            terminated,
            x: vec![0.0; states],
            dx: vec![0.0; states],
            z: vec![0.0; n],
        })
    }
}

/// One internal step; whether a state or time event occurred in it.
fn euler_step<M: ModelExchange>(model: &mut M, state: &mut SolverState) -> ModelResult<bool> {
    if !state.x.is_empty() {
        model.continuous_states(&mut state.x)?;
        model.derivatives(&mut state.dx)?;
        for (x, dx) in state.x.iter_mut().zip(&state.dx) {
            *x += state.step * dx;
        }
        model.set_continuous_states(&state.x)?;
    }
    state.steps += 1;
    let time = state.time();
    model.set_time(time)?;
    let mut state_event = false;
    if !state.indicators.is_empty() {
        model.event_indicators(&mut state.z)?;
        state_event = state
            .indicators
            .iter()
            .zip(&state.z)
            .any(|(&was, &is)| (was <= 0.0 && is > 0.0) || (was > 0.0 && is <= 0.0));
        state.indicators.copy_from_slice(&state.z);
    }
    let time_event = model.next_event_time().is_some_and(|t| time >= t);
    Ok(state_event || time_event)
}
