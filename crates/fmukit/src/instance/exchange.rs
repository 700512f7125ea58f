//! The Model Exchange calls (FMI 2.0 chapter 3, FMI 3.0 chapter 3) for any
//! model that offers them: the event and continuous-time modes around the
//! model's states, derivatives, event indicators and time events. Every call
//! checks the interface and the state first (the `allowed` table), then its
//! arguments; a refused call changes nothing.

use super::{allowed, values::extent_of, CallError, CallResult, Instance, Interface, Phase};
use crate::model::{EventUpdate, Model};
use crate::slots::{Capabilities, CoSimulationSlot, ModelExchangeSlot};
use crate::{Edition, Status};

/// What `fmi2NewDiscreteStates` / `fmi3UpdateDiscreteStates` report.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    pub next_event_time: Option<f64>,
}

impl From<EventUpdate> for EventInfo {
    fn from(u: EventUpdate) -> EventInfo {
        EventInfo {
            new_discrete_states_needed: u.discrete_states_need_update,
            terminate_simulation: u.terminate_simulation,
            nominals_of_continuous_states_changed: u.nominals_changed,
            values_of_continuous_states_changed: u.states_changed,
            next_event_time: u.next_event_time,
        }
    }
}

/// The message of a state vector with a non-finite entry.
#[cold]
#[inline(never)]
fn not_finite(x: &[f64]) -> CallError {
    match x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        Some((k, bad)) => CallError::error(format!("x[{k}] = {bad} is not finite")),
        None => CallError::error("the states are not finite"),
    }
}

impl<M: Model, C: Capabilities<M>> Instance<M, C> {
    /// Refuses `function` unless this is a Model Exchange instance in one of `phases`.
    #[inline]
    fn require_exchange(&self, function: &str, phases: &[Phase]) -> CallResult {
        self.require_interface(function, Interface::ModelExchange)?;
        self.require(function, phases)
    }

    /// The number of continuous states: every element of every `der()` variable.
    pub fn n_continuous_states(&mut self) -> CallResult<usize> {
        let description = self.description;
        let mut n = 0;
        for derivative in description.variables.derivatives() {
            n += if derivative.is_array() { extent_of(&mut self.model, description, derivative)? } else { 1 };
        }
        Ok(n)
    }

    /// The number of event indicators: every element of every event indicator.
    pub fn n_event_indicators(&mut self) -> CallResult<usize> {
        let description = self.description;
        let mut n = 0;
        for indicator in description.variables.event_indicators() {
            n += if indicator.is_array() { extent_of(&mut self.model, description, indicator)? } else { 1 };
        }
        Ok(n)
    }

    /// The solver's sizes (continuous states and event indicators).
    pub(crate) fn sizes(&mut self) -> CallResult<crate::solver::Sizes> {
        let step = self.description.interfaces.co_simulation.and_then(|cs| cs.fixed_internal_step).unwrap_or(0.0);
        Ok(crate::solver::Sizes { states: self.n_continuous_states()?, indicators: self.n_event_indicators()?, step })
    }

    /// Checks that an importer's array has exactly the model's `nx` entries.
    #[inline]
    fn require_states(&mut self, function: &str, nx: usize) -> CallResult {
        let expected = self.n_continuous_states()?;
        if nx != expected {
            let argument = match self.options.edition {
                Edition::Fmi2 => "nx",
                Edition::Fmi3 => "nContinuousStates",
            };
            return Err(CallError::error(format!(
                "{argument} = {nx}, but this FMU has {expected} continuous states ({})",
                self.options.edition.function(function)
            )));
        }
        Ok(())
    }

    /// Refuses an event-mode function unless this instance has an event mode:
    /// Model Exchange, or FMI 3.0 Co-Simulation instantiated with `eventModeUsed`.
    fn require_event_mode(&self, function: &str, exchange: &[Phase], co_simulation: &[Phase]) -> CallResult {
        match self.options.interface {
            Interface::ModelExchange => self.require(function, exchange),
            Interface::CoSimulation if self.options.event_mode_used => self.require(function, co_simulation),
            Interface::CoSimulation if self.options.edition == Edition::Fmi3 => Err(CallError::error(format!(
                "{} needs event mode, and this Co-Simulation instance was instantiated with eventModeUsed = false",
                self.options.edition.function(function)
            ))),
            Interface::CoSimulation | Interface::ScheduledExecution => {
                self.require_interface(function, Interface::ModelExchange)
            }
        }
    }

    /// Into event mode: from continuous-time mode (Model Exchange) or, for FMI
    /// 3.0 Co-Simulation with event mode, from step mode.
    pub fn enter_event_mode(&mut self) -> CallResult {
        let exchange = match self.options.edition {
            Edition::Fmi2 => allowed::ENTER_EVENT_MODE,
            Edition::Fmi3 => allowed::ENTER_EVENT_MODE_FMI3,
        };
        self.require_event_mode("EnterEventMode", exchange, allowed::ENTER_EVENT_MODE_CS)?;
        self.phase = Phase::EventMode;
        self.logger.log(Status::Ok, || format!("entered event mode at t = {}", self.time()));
        Ok(())
    }

    /// `fmi2NewDiscreteStates` / `fmi3UpdateDiscreteStates`.
    pub fn new_discrete_states(&mut self) -> CallResult<EventInfo> {
        self.require_event_mode("NewDiscreteStates", allowed::NEW_DISCRETE_STATES, allowed::UPDATE_DISCRETE_STATES)?;
        let update = match self.options.interface {
            Interface::ModelExchange => C::Me::update_discrete_states(&mut self.model)?,
            Interface::CoSimulation | Interface::ScheduledExecution => {
                C::Cs::update_discrete_states(&mut self.model, &mut self.solver)?
            }
        };
        Ok(update.into())
    }

    /// `fmi3EnterStepMode`: FMI 3.0 Co-Simulation with event mode, back to stepping.
    pub fn enter_step_mode(&mut self) -> CallResult {
        self.require_interface("EnterStepMode", Interface::CoSimulation)?;
        self.require_event_mode("EnterStepMode", &[], allowed::ENTER_STEP_MODE)?;
        self.phase = Phase::StepComplete;
        Ok(())
    }

    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.require_exchange("EnterContinuousTimeMode", allowed::ENTER_CONTINUOUS_TIME_MODE)?;
        C::Me::enter_continuous_time_mode(&mut self.model)?;
        self.phase = Phase::ContinuousTimeMode;
        Ok(())
    }

    /// `fmi2CompletedIntegratorStep`: no step events, never a request to stop.
    pub fn completed_integrator_step(&mut self) -> CallResult<(bool, bool)> {
        self.require_exchange("CompletedIntegratorStep", allowed::COMPLETED_INTEGRATOR_STEP)?;
        Ok((false, false))
    }

    #[inline]
    pub fn set_time(&mut self, time: f64) -> CallResult {
        let pure_discrete_time = self.description.variables.n_continuous_states() == 0;
        let phases = match self.options.edition {
            Edition::Fmi2 if pure_discrete_time => allowed::SET_TIME,
            _ => allowed::SET_TIME_CONTINUOUS,
        };
        self.require_exchange("SetTime", phases)?;
        if !time.is_finite() {
            return Err(CallError::error(format!("time = {time} is not finite")));
        }
        // FMI 3.0.2 §3.2.1: "time must be larger or equal to startTime" (and to the last event's time).
        if self.options.edition == Edition::Fmi3 && time < self.start_time {
            return Err(CallError::error(format!("time = {time} is before startTime = {}", self.start_time)));
        }
        C::Me::set_time(&mut self.model, time)?;
        self.time = time;
        Ok(())
    }

    #[inline]
    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        self.require_exchange("SetContinuousStates", allowed::SET_CONTINUOUS_STATES)?;
        self.require_states("SetContinuousStates", x.len())?;
        // `v · 0` is 0 for a finite v and NaN otherwise: one multiplication and one
        // addition per state, no branch; the message is built off the hot path.
        if x.iter().fold(0.0, |sum, v| sum + v * 0.0) != 0.0 {
            return Err(not_finite(x));
        }
        Ok(C::Me::set_continuous_states(&mut self.model, x)?)
    }

    #[inline]
    pub fn get_derivatives(&mut self, out: &mut [f64]) -> CallResult {
        let phases = match self.options.edition {
            Edition::Fmi2 => allowed::GET_DERIVATIVES,
            Edition::Fmi3 => allowed::GET_DERIVATIVES_FMI3,
        };
        self.require_exchange("GetDerivatives", phases)?;
        self.require_states("GetDerivatives", out.len())?;
        Ok(C::Me::derivatives(&mut self.model, out)?)
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> CallResult {
        self.require_exchange("GetContinuousStates", allowed::GET_CONTINUOUS_STATES)?;
        self.require_states("GetContinuousStates", out.len())?;
        Ok(C::Me::continuous_states(&mut self.model, out)?)
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> CallResult {
        let phases = match self.options.edition {
            Edition::Fmi2 => allowed::GET_NOMINALS,
            Edition::Fmi3 => allowed::GET_NOMINALS_FMI3,
        };
        self.require_exchange("GetNominalsOfContinuousStates", phases)?;
        self.require_states("GetNominalsOfContinuousStates", out.len())?;
        Ok(C::Me::nominals(&mut self.model, out)?)
    }

    /// `fmi2GetEventIndicators` / `fmi3GetEventIndicators`.
    pub fn get_event_indicators(&mut self, out: &mut [f64]) -> CallResult {
        self.require_exchange("GetEventIndicators", allowed::GET_EVENT_INDICATORS)?;
        let expected = self.n_event_indicators()?;
        if out.len() != expected {
            let argument = match self.options.edition {
                Edition::Fmi2 => "ni",
                Edition::Fmi3 => "nEventIndicators",
            };
            return Err(CallError::error(if expected == 0 {
                format!(
                    "{argument} = {}, but this FMU has no event indicators (numberOfEventIndicators = 0)",
                    out.len()
                )
            } else {
                format!("{argument} = {}, but this FMU has {expected} event indicators", out.len())
            }));
        }
        if expected == 0 {
            return Ok(());
        }
        Ok(C::Me::event_indicators(&mut self.model, out)?)
    }

    /// Whether an FMU state may be taken now (Model Exchange models may refuse).
    pub(crate) fn check_savable(&self) -> CallResult {
        if self.options.interface == Interface::ModelExchange && self.phase.is_running() {
            C::Me::check_savable(&self.model)?;
        }
        Ok(())
    }
}
