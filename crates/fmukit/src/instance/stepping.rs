//! Co-Simulation stepping (`fmi2DoStep`, `fmi3DoStep`): the checks every
//! step makes, then the FMU's way of stepping ([`crate::slots::CoSimulationSlot`]:
//! the model's own, or fmukit's solver).

use super::{allowed, CallError, CallResult, Instance, Interface};
use crate::model::Model;
use crate::slots::{Capabilities, CoSimulationSlot, StepOptions, TIME_TOLERANCE};
use crate::Edition;

/// What `fmi3DoStep` reports besides its status (FMI 3.0 §4.2.1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepOutcome {
    /// The step stopped before its end (`earlyReturn`) and, with event mode,
    /// an event waits (`eventHandlingNeeded`).
    pub early_return: bool,
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    /// The time the FMU reached.
    pub last_successful_time: f64,
}

#[cold]
fn bad_step_arguments(current: f64, h: f64) -> CallError {
    if !(h > 0.0 && h < f64::INFINITY) {
        CallError::error(format!("communicationStepSize = {h} must be finite and > 0"))
    } else {
        CallError::error(format!("currentCommunicationPoint = {current} is not finite"))
    }
}

#[cold]
fn unrepresentable_step_end(current: f64, h: f64) -> CallError {
    CallError::error(format!(
        "currentCommunicationPoint + communicationStepSize = {current:e} + {h:e} is not representable as a double"
    ))
}

#[cold]
fn after_stop_time(end: f64, stop: f64) -> CallError {
    CallError::error(format!("the step would end at {end}, after stopTime = {stop}"))
}

#[cold]
fn in_step_failed(time: f64) -> CallError {
    CallError::error(format!(
        "the last fmi2DoStep returned fmi2Discard: the model ended the simulation at t = {time}. The slave is in \
         stepFailed, where FMI 2.0.5 §4.2.4 allows only fmi2Terminate, fmi2Reset, fmi2Get*, the FMU-state and \
         status functions"
    ))
}

#[cold]
fn not_current_time(current: f64, now: f64, edition: Edition) -> CallError {
    CallError::error(format!(
        "currentCommunicationPoint = {current} is not the FMU's current time {now} (steps must be consecutive; use {} to go back)",
        edition.function("SetFMUstate")
    ))
}

impl<M: Model, C: Capabilities<M>> Instance<M, C> {
    /// `fmi2DoStep`: advances from `current` (equal to the FMU's time up to
    /// importer rounding) to `current + h`. Inlined into the ABI's wrapper.
    #[inline(always)]
    pub fn do_step(&mut self, current: f64, h: f64) -> CallResult {
        self.check_step(current, h)?;
        let options =
            StepOptions { early_return_allowed: false, event_mode_used: false, edition: self.options.edition };
        // Where the FMU's step begins: the importer's communication point (the
        // model's own stepping), or where the last communication step ended
        // (fmukit's solver, whose internal steps may be longer than a
        // communication step and not reach it).
        let now = C::Cs::step_start(&self.solver, self.time, current);
        let stepped = C::Cs::step(&mut self.model, &mut self.solver, now, h, options)?;
        self.time = stepped.time;
        self.simulation_ended = stepped.terminate_simulation;
        if stepped.terminate_simulation {
            return Err(CallError {
                status: crate::Status::Discard,
                message: format!("the model asked to end the simulation at t = {}", stepped.time),
            });
        }
        Ok(())
    }

    /// `fmi3DoStep`: as [`Instance::do_step`], and when the importer allowed
    /// early return the step may stop at an event inside it.
    #[inline(always)]
    pub fn do_step_until_event(&mut self, current: f64, h: f64) -> CallResult<StepOutcome> {
        self.check_step(current, h)?;
        let options = StepOptions {
            early_return_allowed: self.options.early_return_allowed,
            event_mode_used: self.options.event_mode_used,
            edition: self.options.edition,
        };
        // Where the FMU's step begins: the importer's communication point (the
        // model's own stepping), or where the last communication step ended
        // (fmukit's solver, whose internal steps may be longer than a
        // communication step and not reach it).
        let now = C::Cs::step_start(&self.solver, self.time, current);
        let stepped = C::Cs::step(&mut self.model, &mut self.solver, now, h, options)?;
        self.time = stepped.time;
        self.simulation_ended = stepped.terminate_simulation;
        Ok(StepOutcome {
            early_return: stepped.early_return,
            event_handling_needed: stepped.event_handling_needed,
            terminate_simulation: stepped.terminate_simulation,
            last_successful_time: stepped.time,
        })
    }

    /// FMI 2.0 Co-Simulation: after `fmi2DoStep` returned `fmi2Discard`
    /// because the model ended the simulation, the slave is in stepFailed
    /// (FMI 2.0.5 §4.2.4), whose column has neither `fmi2DoStep` nor
    /// `fmi2Set*`: those are refused until `fmi2SetFMUstate`, `fmi2Reset` or
    /// `fmi2Terminate` (FMI 3.0 has no such state: a request to end is the
    /// importer's to follow, §4.2.1).
    #[inline(always)]
    pub(crate) fn refuse_in_step_failed(&self) -> CallResult {
        if self.simulation_ended && self.options.edition == Edition::Fmi2 {
            return Err(in_step_failed(self.time));
        }
        Ok(())
    }

    /// Checks a step's arguments and the state. Always inlined: it is the hot
    /// path of both editions' step.
    #[inline(always)]
    fn check_step(&mut self, current: f64, h: f64) -> CallResult {
        self.require("DoStep", allowed::DO_STEP)?;
        self.refuse_in_step_failed()?;
        if self.options.interface != Interface::CoSimulation {
            return Err(self.wrong_interface("DoStep", Interface::CoSimulation));
        }
        // `h > 0.0` is false for NaN.
        if !(h > 0.0 && h < f64::INFINITY && current.is_finite()) {
            return Err(bad_step_arguments(current, h));
        }
        let now = C::Cs::current_time(&self.solver, self.time);
        if (current - now).abs() > TIME_TOLERANCE * (now.abs() + h) {
            return Err(not_current_time(current, now, self.options.edition));
        }
        let end = current + h;
        if end == f64::INFINITY {
            return Err(unrepresentable_step_end(current, h));
        }
        if let Some(stop) = self.stop_time {
            // Past stopTime by more than the importer's rounding (FMI 3.0.2
            // §2.3.2: "If the environment tries to compute past stopTime, the
            // FMU has to return fmi3Error"): the tolerance of
            // currentCommunicationPoint above, which holds at stopTime = 0 too
            // (a run from -1 to 0 by 0.01 ends 7.5e-16 after 0).
            if end > stop && end - stop > TIME_TOLERANCE * (stop.abs() + h) {
                return Err(after_stop_time(end, stop));
            }
        }
        Ok(())
    }
}
