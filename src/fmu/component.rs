//! The object-safe face of an [`Instance`]: what the ABIs (`fmi2/exports.rs`,
//! `fmi3/exports.rs`) call through `Box<dyn AnyInstance>`, whichever model
//! the importer instantiated (the GUID or instantiation token picks it). Safe
//! slices in, [`CallResult`] out; one impl for every model and edition.
//! Functions are named by their FMI 2.0 name without the prefix, except the
//! typed get/set calls, which take the caller's name (`GetReal`, `GetFloat64`).

use super::instance::{allowed, CallError, CallResult, Instance, Interface, Options, Phase, StepOutcome};
use super::logging::Logger;
use super::model::{Model, Value};
use super::model_exchange::EventInfo;
use super::scheduled::IntervalQualifier;
use super::state::{self, StateHandle};
use super::values::{no_variables_of, Family};
use crate::description::Description;

/// One FMU instance, whatever its model.
pub trait AnyInstance: Send {
    /// The FMU's description (its variable tables).
    fn description(&self) -> &'static Description;
    fn options(&self) -> Options;
    fn logger(&self) -> &Logger;
    fn logger_mut(&mut self) -> &mut Logger;
    fn phase(&self) -> Phase;
    fn interface(&self) -> Interface;
    /// Refuses `function` outside `phases` (with the standard's message).
    fn require(&self, function: &str, phases: &[Phase]) -> CallResult;
    fn require_interface(&self, function: &str, interface: Interface) -> CallResult;
    /// The model time (the start time before it runs).
    fn time(&self) -> f64;

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> CallResult;
    fn enter_initialization_mode(&mut self) -> CallResult;
    fn exit_initialization_mode(&mut self) -> CallResult;
    fn terminate(&mut self) -> CallResult;
    fn reset(&mut self) -> CallResult;

    fn get_real(&mut self, function: &str, vrs: &[u32], out: &mut [f64]) -> CallResult;
    /// Integer and Enumeration variables.
    fn get_integer(&mut self, function: &str, vrs: &[u32], out: &mut [i32]) -> CallResult;
    fn get_boolean(&mut self, function: &str, vrs: &[u32], out: &mut [bool]) -> CallResult;
    /// There are no String variables: checks the references and the phase only.
    fn get_string(&mut self, function: &str, vrs: &[u32]) -> CallResult;
    fn set_real(&mut self, function: &str, vrs: &[u32], values: &[f64]) -> CallResult;
    fn set_integer(&mut self, function: &str, vrs: &[u32], values: &[i32]) -> CallResult;
    fn set_boolean(&mut self, function: &str, vrs: &[u32], values: &[bool]) -> CallResult;
    fn set_string(&mut self, function: &str, vrs: &[u32]) -> CallResult;

    fn get_fmu_state(&mut self, slot: &mut StateHandle) -> CallResult;
    fn set_fmu_state(&mut self, handle: StateHandle) -> CallResult;
    fn free_fmu_state(&mut self, slot: &mut StateHandle) -> CallResult;
    /// The serialised form of the state behind `handle`.
    fn serialize_fmu_state(&mut self, handle: StateHandle) -> CallResult<Vec<u8>>;
    fn deserialize_fmu_state(&mut self, bytes: &[u8], slot: &mut StateHandle) -> CallResult;
    /// How many FMU states are live (for tests and the leak check).
    fn live_fmu_states(&self) -> usize;

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> CallResult;
    fn adjoint_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) -> CallResult;

    fn do_step(&mut self, current: f64, h: f64) -> CallResult;
    /// FMI 3.0: a step that may return early at a sample.
    fn do_step_until_event(&mut self, current: f64, h: f64) -> CallResult<StepOutcome>;
    /// FMI 3.0 Co-Simulation with event mode: back to step mode.
    fn enter_step_mode(&mut self) -> CallResult;
    /// FMI 3.0 Scheduled Execution: one tick of the clock `clock` at `time`.
    fn activate_model_partition(&mut self, clock: u32, time: f64) -> CallResult;
    /// FMI 3.0 `fmi3GetIntervalDecimal` of the input clock.
    fn get_interval_decimal(
        &mut self,
        vrs: &[u32],
        intervals: &mut [f64],
        qualifiers: &mut [IntervalQualifier],
    ) -> CallResult;
    /// FMI 3.0 `fmi3GetShiftDecimal` of the input clock.
    fn get_shift_decimal(&mut self, vrs: &[u32], shifts: &mut [f64]) -> CallResult;
    /// Why `fmi3GetClock` / `fmi3SetClock` (`function` without the prefix) is refused.
    fn refuse_clock_access(&self, function: &str, vrs: &[u32]) -> CallError;

    fn enter_event_mode(&mut self) -> CallResult;
    fn new_discrete_states(&mut self) -> CallResult<EventInfo>;
    /// FMI 3.0: `fmi3EvaluateDiscreteStates` (Event Mode only).
    fn evaluate_discrete_states(&mut self) -> CallResult;
    fn enter_continuous_time_mode(&mut self) -> CallResult;
    /// `(enterEventMode, terminateSimulation)`.
    fn completed_integrator_step(&mut self) -> CallResult<(bool, bool)>;
    fn set_time(&mut self, time: f64) -> CallResult;
    fn set_continuous_states(&mut self, x: &[f64]) -> CallResult;
    fn get_derivatives(&mut self, out: &mut [f64]) -> CallResult;
    fn get_event_indicators(&mut self, ni: usize) -> CallResult;
    fn get_continuous_states(&mut self, out: &mut [f64]) -> CallResult;
    fn get_nominals(&mut self, out: &mut [f64]) -> CallResult;
}

impl<M: Model> AnyInstance for Instance<M> {
    fn description(&self) -> &'static Description {
        M::description()
    }
    fn options(&self) -> Options {
        self.options
    }
    fn logger(&self) -> &Logger {
        &self.logger
    }
    fn logger_mut(&mut self) -> &mut Logger {
        &mut self.logger
    }
    fn phase(&self) -> Phase {
        Instance::phase(self)
    }
    fn interface(&self) -> Interface {
        Instance::interface(self)
    }
    fn require(&self, function: &str, phases: &[Phase]) -> CallResult {
        Instance::require(self, function, phases)
    }
    fn require_interface(&self, function: &str, interface: Interface) -> CallResult {
        Instance::require_interface(self, function, interface)
    }
    fn time(&self) -> f64 {
        Instance::time(self)
    }

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> CallResult {
        Instance::setup_experiment(self, start_time, stop_time)
    }
    fn enter_initialization_mode(&mut self) -> CallResult {
        Instance::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> CallResult {
        Instance::exit_initialization_mode(self)
    }
    fn terminate(&mut self) -> CallResult {
        Instance::terminate(self)
    }
    fn reset(&mut self) -> CallResult {
        Instance::reset(self)
    }

    fn get_real(&mut self, function: &str, vrs: &[u32], out: &mut [f64]) -> CallResult {
        self.get(function, Family::Real, vrs, out, |v| match v {
            Value::Real(x) => Some(x),
            _ => None,
        })
    }
    fn get_integer(&mut self, function: &str, vrs: &[u32], out: &mut [i32]) -> CallResult {
        self.get(function, Family::Integer, vrs, out, |v| match v {
            Value::Integer(x) => Some(x),
            _ => None,
        })
    }
    fn get_boolean(&mut self, function: &str, vrs: &[u32], out: &mut [bool]) -> CallResult {
        self.get(function, Family::Boolean, vrs, out, |v| match v {
            Value::Boolean(x) => Some(x),
            _ => None,
        })
    }
    fn get_string(&mut self, function: &str, vrs: &[u32]) -> CallResult {
        Instance::require(self, function, allowed::GET)?;
        no_variables_of(&M::description().variables, Family::String, vrs)
    }
    fn set_real(&mut self, function: &str, vrs: &[u32], values: &[f64]) -> CallResult {
        self.set(function, Family::Real, vrs, values.iter().map(|&x| Value::Real(x)))
    }
    fn set_integer(&mut self, function: &str, vrs: &[u32], values: &[i32]) -> CallResult {
        self.set(function, Family::Integer, vrs, values.iter().map(|&x| Value::Integer(x)))
    }
    fn set_boolean(&mut self, function: &str, vrs: &[u32], values: &[bool]) -> CallResult {
        self.set(function, Family::Boolean, vrs, values.iter().map(|&x| Value::Boolean(x)))
    }
    fn set_string(&mut self, function: &str, vrs: &[u32]) -> CallResult {
        Instance::require(self, function, allowed::SET_DISCRETE)?;
        no_variables_of(&M::description().variables, Family::String, vrs)
    }

    fn get_fmu_state(&mut self, slot: &mut StateHandle) -> CallResult {
        Instance::require(self, "GetFMUstate", allowed::ANY)?;
        if let (Interface::ModelExchange, Some(model)) = (self.options.interface, &self.model) {
            model.check_savable()?;
        }
        let saved = self.save_state();
        self.states.store(slot, saved)
    }
    fn set_fmu_state(&mut self, handle: StateHandle) -> CallResult {
        Instance::require(self, "SetFMUstate", allowed::ANY)?;
        let saved = self.states.get(handle)?.clone();
        self.restore_state(&saved)
    }
    fn free_fmu_state(&mut self, slot: &mut StateHandle) -> CallResult {
        self.states.free(slot)
    }
    fn serialize_fmu_state(&mut self, handle: StateHandle) -> CallResult<Vec<u8>> {
        Ok(state::serialize(self.states.get(handle)?, self.options.edition))
    }
    fn deserialize_fmu_state(&mut self, bytes: &[u8], slot: &mut StateHandle) -> CallResult {
        let saved = state::deserialize::<M>(bytes, self.options.edition)?;
        self.states.store(slot, saved)
    }
    fn live_fmu_states(&self) -> usize {
        self.states.len()
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> CallResult {
        Instance::directional_derivative(self, unknowns, knowns, dv_known, dv_unknown)
    }
    fn adjoint_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) -> CallResult {
        Instance::adjoint_derivative(self, unknowns, knowns, seed, out)
    }

    fn do_step(&mut self, current: f64, h: f64) -> CallResult {
        Instance::do_step(self, current, h)
    }
    fn do_step_until_event(&mut self, current: f64, h: f64) -> CallResult<StepOutcome> {
        Instance::do_step_until_event(self, current, h)
    }
    fn enter_step_mode(&mut self) -> CallResult {
        Instance::enter_step_mode(self)
    }
    fn activate_model_partition(&mut self, clock: u32, time: f64) -> CallResult {
        Instance::activate_model_partition(self, clock, time)
    }
    fn get_interval_decimal(
        &mut self,
        vrs: &[u32],
        intervals: &mut [f64],
        qualifiers: &mut [IntervalQualifier],
    ) -> CallResult {
        Instance::get_interval_decimal(self, vrs, intervals, qualifiers)
    }
    fn get_shift_decimal(&mut self, vrs: &[u32], shifts: &mut [f64]) -> CallResult {
        Instance::get_shift_decimal(self, vrs, shifts)
    }
    fn refuse_clock_access(&self, function: &str, vrs: &[u32]) -> CallError {
        Instance::refuse_clock_access(self, function, vrs)
    }

    fn enter_event_mode(&mut self) -> CallResult {
        Instance::enter_event_mode(self)
    }
    fn new_discrete_states(&mut self) -> CallResult<EventInfo> {
        Instance::new_discrete_states(self)
    }
    fn evaluate_discrete_states(&mut self) -> CallResult {
        Instance::evaluate_discrete_states(self)
    }
    fn enter_continuous_time_mode(&mut self) -> CallResult {
        Instance::enter_continuous_time_mode(self)
    }
    fn completed_integrator_step(&mut self) -> CallResult<(bool, bool)> {
        Instance::completed_integrator_step(self)
    }
    fn set_time(&mut self, time: f64) -> CallResult {
        Instance::set_time(self, time)
    }
    fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        Instance::set_continuous_states(self, x)
    }
    fn get_derivatives(&mut self, out: &mut [f64]) -> CallResult {
        Instance::get_derivatives(self, out)
    }
    fn get_event_indicators(&mut self, ni: usize) -> CallResult {
        Instance::get_event_indicators(self, ni)
    }
    fn get_continuous_states(&mut self, out: &mut [f64]) -> CallResult {
        Instance::get_continuous_states(self, out)
    }
    fn get_nominals(&mut self, out: &mut [f64]) -> CallResult {
        Instance::get_nominals(self, out)
    }
}
