//! The Model Exchange calls (FMI 2.0, chapter 3; FMI 3.0, chapter 3) for any model: the event and
//! continuous-time modes around the model's states, derivatives and time events.
//!
//! The importer owns time and states: `fmi2SetTime` and
//! `fmi2SetContinuousStates` move them (`fmi2DoStep` is a Co-Simulation call
//! and refused). Time events are announced by `fmi2NewDiscreteStates`
//! (`nextEventTime`); these models have no state events (no event indicators)
//! and no step events (`completedIntegratorStepNotNeeded`). Every call checks
//! the interface and the state first (the `allowed` table of `instance.rs`),
//! then its arguments; a refused call changes nothing.

use super::instance::{allowed, CallError, CallResult, Instance, Interface, Phase};
use super::model::{EventUpdate, Model};
use super::Edition;

/// What `fmi2NewDiscreteStates` fills into `fmi2EventInfo`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    pub next_event_time: Option<f64>,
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

impl<M: Model> Instance<M> {
    /// Refuses `function` unless this is a Model Exchange instance in one of `phases`.
    #[inline]
    fn require_exchange(&self, function: &str, phases: &[Phase]) -> CallResult {
        self.require_interface(function, Interface::ModelExchange)?;
        self.require(function, phases)
    }

    /// Checks that an importer's array has exactly the model's `nx` entries.
    #[inline]
    fn require_states(&self, function: &str, nx: usize) -> CallResult {
        let expected = M::description().variables.n_continuous_states();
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
        self.logger.log(super::Status::Ok, || format!("entered event mode at t = {}", self.time()));
        Ok(())
    }

    /// `fmi2NewDiscreteStates` / `fmi3UpdateDiscreteStates`: the held inputs
    /// switch at this instant (noise sample, controller sample); the next time
    /// event is reported. One call settles the event: nothing depends on a
    /// discrete state of the same instant. In Co-Simulation the step that
    /// reached this instant has already taken its sample: nothing is left to
    /// update, and the next sample is reported.
    pub fn new_discrete_states(&mut self) -> CallResult<EventInfo> {
        self.require_event_mode("NewDiscreteStates", allowed::NEW_DISCRETE_STATES, allowed::UPDATE_DISCRETE_STATES)?;
        let update = match self.options.interface {
            Interface::ModelExchange => self.model()?.update_discrete_states()?,
            Interface::CoSimulation | Interface::ScheduledExecution => {
                let model = self.running_model()?;
                EventUpdate { states_changed: false, next_event_time: model.next_event_time() }
            }
        };
        Ok(EventInfo {
            values_of_continuous_states_changed: update.states_changed,
            next_event_time: update.next_event_time,
            ..EventInfo::default()
        })
    }

    /// `fmi3EvaluateDiscreteStates`: in Event Mode only (FMI 3.0 §2.3.5), of
    /// Model Exchange or Co-Simulation with event mode. Without
    /// `providesEvaluateDiscreteStates` the "function is ignored" there: the
    /// discrete states change only at time events, in fmi3UpdateDiscreteStates.
    pub fn evaluate_discrete_states(&mut self) -> CallResult {
        self.require_event_mode(
            "EvaluateDiscreteStates",
            allowed::EVALUATE_DISCRETE_STATES,
            allowed::EVALUATE_DISCRETE_STATES,
        )
    }

    /// `fmi3EnterStepMode`: FMI 3.0 Co-Simulation with event mode, back from
    /// event mode to stepping.
    pub fn enter_step_mode(&mut self) -> CallResult {
        self.require_interface("EnterStepMode", Interface::CoSimulation)?;
        self.require_event_mode("EnterStepMode", &[], allowed::ENTER_STEP_MODE)?;
        self.phase = Phase::StepComplete;
        Ok(())
    }

    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.require_exchange("EnterContinuousTimeMode", allowed::ENTER_CONTINUOUS_TIME_MODE)?;
        self.model()?.enter_continuous_time_mode()?;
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
        let phases = match self.options.edition {
            Edition::Fmi2 => allowed::SET_TIME,
            Edition::Fmi3 => allowed::SET_TIME_FMI3,
        };
        self.require_exchange("SetTime", phases)?;
        if !time.is_finite() {
            return Err(CallError::error(format!("time = {time} is not finite")));
        }
        Ok(self.running_model()?.set_time(time)?)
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
        Ok(self.running_model()?.set_continuous_states(x)?)
    }

    #[inline]
    pub fn get_derivatives(&mut self, out: &mut [f64]) -> CallResult {
        let phases = match self.options.edition {
            Edition::Fmi2 => allowed::GET_DERIVATIVES,
            Edition::Fmi3 => allowed::GET_DERIVATIVES_FMI3,
        };
        self.require_exchange("GetDerivatives", phases)?;
        self.require_states("GetDerivatives", out.len())?;
        Ok(self.running_model()?.derivatives(out)?)
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> CallResult {
        self.require_exchange("GetContinuousStates", allowed::GET_CONTINUOUS_STATES)?;
        self.require_states("GetContinuousStates", out.len())?;
        Ok(self.model()?.continuous_states(out)?)
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> CallResult {
        let phases = match self.options.edition {
            Edition::Fmi2 => allowed::GET_NOMINALS,
            Edition::Fmi3 => allowed::GET_NOMINALS_FMI3,
        };
        self.require_exchange("GetNominalsOfContinuousStates", phases)?;
        self.require_states("GetNominalsOfContinuousStates", out.len())?;
        Ok(M::nominals(&self.parameters, out)?)
    }

    /// `fmi2GetEventIndicators`: these models have none (`ni` must be 0).
    pub fn get_event_indicators(&mut self, ni: usize) -> CallResult {
        self.require_exchange("GetEventIndicators", allowed::GET_EVENT_INDICATORS)?;
        if ni != 0 {
            return Err(CallError::error(format!(
                "ni = {ni}, but this FMU has no event indicators (numberOfEventIndicators = 0)"
            )));
        }
        Ok(())
    }
}
