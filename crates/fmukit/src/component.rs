//! The object-safe face of an [`Instance`]: what the ABIs call through
//! `Box<dyn AnyInstance>`, whichever model the importer instantiated (the
//! GUID or instantiation token picks it). Safe slices in, [`CallResult`]
//! out; one impl for every model and edition, with static dispatch inside.

use crate::instance::{
    allowed, CallError, CallResult, ElementRef, EventInfo, Instance, Interface, IntervalQualifier, Options, Phase,
    StateHandle, StepOutcome,
};
use crate::logging::Logger;
use crate::model::{Model, Value};
use crate::slots::Capabilities;
use crate::variables::{Causality, Dependencies, Variable};
use crate::{Edition, Family};

/// The dependencies of one FMI 3.0 variable, element by element:
/// `(element of the dependent, independent's FMI 3.0 value reference,
/// element of the independent)`; elements 1-based, 0 for a scalar.
pub type Dependency = (usize, u32, usize);

/// One typed pair of FMI 3.0 get/set functions.
macro_rules! typed_methods {
    ($($get:ident, $set:ident: $ty:ty;)*) => {
        $(
            fn $get(&mut self, function: &str, vrs: &[u32], out: &mut [$ty]) -> CallResult;
            fn $set(&mut self, function: &str, vrs: &[u32], values: &[$ty]) -> CallResult;
        )*
    };
}

macro_rules! typed_impls {
    ($($get:ident, $set:ident: $ty:ty;)*) => {
        $(
            fn $get(&mut self, function: &str, vrs: &[u32], out: &mut [$ty]) -> CallResult {
                match self.options.edition {
                    Edition::Fmi2 => self.get_fmi2(function, vrs, out),
                    Edition::Fmi3 => self.get_fmi3(function, vrs, out),
                }
            }
            fn $set(&mut self, function: &str, vrs: &[u32], values: &[$ty]) -> CallResult {
                match self.options.edition {
                    Edition::Fmi2 => self.set_fmi2(function, vrs, values),
                    Edition::Fmi3 => self.set_fmi3(function, vrs, values),
                }
            }
        )*
    };
}

/// One FMU instance, whatever its model.
pub trait AnyInstance: Send {
    fn options(&self) -> Options;
    fn logger(&self) -> &Logger;
    fn logger_mut(&mut self) -> &mut Logger;
    fn phase(&self) -> Phase;
    fn model_identifier(&self) -> &'static str;
    /// Refuses `function` outside `phases` (with the standard's message).
    fn require(&self, function: &str, phases: &[Phase]) -> CallResult;
    fn require_interface(&self, function: &str, interface: Interface) -> CallResult;
    /// The model time.
    fn time(&self) -> f64;
    /// Whether the last step ended because the model asked to end the simulation.
    fn simulation_ended(&self) -> bool;

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> CallResult;
    fn enter_initialization_mode(&mut self) -> CallResult;
    fn exit_initialization_mode(&mut self) -> CallResult;
    fn enter_configuration_mode(&mut self) -> CallResult;
    fn exit_configuration_mode(&mut self) -> CallResult;
    fn terminate(&mut self) -> CallResult;
    fn reset(&mut self) -> CallResult;

    typed_methods! {
        get_f64, set_f64: f64;
        get_f32, set_f32: f32;
        get_i8, set_i8: i8;
        get_u8, set_u8: u8;
        get_i16, set_i16: i16;
        get_u16, set_u16: u16;
        get_i32, set_i32: i32;
        get_u32, set_u32: u32;
        get_i64, set_i64: i64;
        get_u64, set_u64: u64;
        get_bool, set_bool: bool;
    }
    /// The strings (valid until the next string call on this instance).
    fn get_strings(&mut self, function: &str, vrs: &[u32], n_values: Option<usize>)
        -> CallResult<&[std::ffi::CString]>;
    fn set_strings(&mut self, function: &str, vrs: &[u32], values: &[&str]) -> CallResult;
    fn get_binaries(&mut self, vrs: &[u32], n_values: usize) -> CallResult<&[Vec<u8>]>;
    fn set_binaries(&mut self, vrs: &[u32], values: &[&[u8]]) -> CallResult;

    fn get_fmu_state(&mut self, slot: &mut StateHandle) -> CallResult;
    fn set_fmu_state(&mut self, handle: StateHandle) -> CallResult;
    fn free_fmu_state(&mut self, slot: &mut StateHandle) -> CallResult;
    fn serialize_fmu_state(&mut self, handle: StateHandle) -> CallResult<Vec<u8>>;
    fn deserialize_fmu_state(&mut self, bytes: &[u8], slot: &mut StateHandle) -> CallResult;
    /// How many FMU states are live (for tests and the leak check).
    fn live_fmu_states(&self) -> usize;

    /// `fmi*GetDirectionalDerivative`: in FMI 3.0 arrays count all their
    /// elements, and `dv_known` / `dv_unknown` are checked against them.
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> CallResult;
    /// `fmi3GetAdjointDerivative`.
    fn adjoint_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) -> CallResult;
    /// `fmi3GetVariableDependencies` of the FMI 3.0 variable `vr`.
    fn dependencies(&mut self, vr: u32) -> CallResult<Vec<Dependency>>;

    fn do_step(&mut self, current: f64, h: f64) -> CallResult;
    /// FMI 3.0: a step that may return early.
    fn do_step_until_event(&mut self, current: f64, h: f64) -> CallResult<StepOutcome>;
    fn enter_step_mode(&mut self) -> CallResult;
    fn activate_model_partition(&mut self, clock: u32, time: f64) -> CallResult;
    fn intervals(&mut self, vrs: &[u32]) -> CallResult<Vec<(f64, IntervalQualifier)>>;
    fn output_clocks(&mut self, vrs: &[u32]) -> CallResult<Vec<bool>>;
    /// `fmi3GetShiftDecimal`: the shifts of constant clocks.
    fn shifts(&mut self, vrs: &[u32]) -> CallResult<Vec<f64>>;
    /// Whether `vrs` are clocks of this FMU (the clock functions' first check).
    fn check_clocks(&self, vrs: &[u32]) -> CallResult;

    fn enter_event_mode(&mut self) -> CallResult;
    fn new_discrete_states(&mut self) -> CallResult<EventInfo>;
    fn enter_continuous_time_mode(&mut self) -> CallResult;
    /// `(enterEventMode, terminateSimulation)`.
    fn completed_integrator_step(&mut self) -> CallResult<(bool, bool)>;
    fn set_time(&mut self, time: f64) -> CallResult;
    fn set_continuous_states(&mut self, x: &[f64]) -> CallResult;
    fn get_derivatives(&mut self, out: &mut [f64]) -> CallResult;
    fn get_event_indicators(&mut self, out: &mut [f64]) -> CallResult;
    fn get_continuous_states(&mut self, out: &mut [f64]) -> CallResult;
    fn get_nominals(&mut self, out: &mut [f64]) -> CallResult;
    fn n_continuous_states(&mut self) -> CallResult<usize>;
    fn n_event_indicators(&mut self) -> CallResult<usize>;
}

impl<M: Model, C: Capabilities<M>> Instance<M, C> {
    /// The elements of derivative-call value references in this edition.
    fn derivative_refs(&mut self, vrs: &[u32], role: &str) -> CallResult<Vec<ElementRef<M::Binding>>> {
        match self.options.edition {
            Edition::Fmi2 => self.fmi2_refs(vrs, role),
            Edition::Fmi3 => self.fmi3_elements(vrs, None, None),
        }
    }

    /// The dependencies the FMU's `ModelStructure` declares for the FMI 3.0
    /// variable `vr` (`Output`, and in Model Exchange `ContinuousStateDerivative`).
    fn dependencies_of(&mut self, vr: u32) -> CallResult<Vec<Dependency>> {
        let description = self.description;
        let table = &description.variables;
        let variable =
            description.fmi3_variable(vr).ok_or_else(|| CallError::error(format!("unknown value reference {vr}")))?;
        let exchange = self.options.interface == Interface::ModelExchange;
        let is_known = |v: &Variable<M::Binding>| {
            v.causality == Causality::Input
                || (exchange && table.derivatives().any(|d| d.derivative_of == Some(v.value_reference)))
        };
        let position = |element_vr: u32| -> Option<(u32, usize)> {
            let owner = description.fmi3_variables.iter().find(|v| v.elements.contains(&element_vr))?;
            let index = if owner.is_run() { owner.elements.iter().position(|&e| e == element_vr)? + 1 } else { 0 };
            Some((owner.value_reference, index))
        };
        let mut result = Vec::new();
        for (k, &element) in variable.elements.iter().enumerate() {
            let v = table
                .by_value_reference(element)
                .ok_or_else(|| CallError::error(format!("internal error: no element {element}")))?;
            let declared =
                v.output_dependencies.as_ref().or(if exchange { v.derivative_dependencies.as_ref() } else { None });
            let Some(declared) = declared else {
                return Err(CallError::error(format!(
                    "{} (value reference {vr}) is not an output{}: it has no dependencies to report",
                    variable.name,
                    if exchange { " or a state derivative" } else { "" }
                )));
            };
            let independents: Vec<u32> = match declared {
                Dependencies::All => table.all().iter().filter(|v| is_known(v)).map(|v| v.value_reference).collect(),
                Dependencies::Only(list) => list.clone(),
            };
            let element_index = if variable.is_run() { k + 1 } else { 0 };
            for independent in independents {
                if let Some((owner, index)) = position(independent) {
                    result.push((element_index, owner, index));
                }
            }
        }
        Ok(result)
    }
}

fn check_length(what: &str, given: usize, wanted: usize, of: &str) -> CallResult {
    if given != wanted {
        return Err(CallError::error(format!("{what} = {given}, but the {of} have {wanted} elements")));
    }
    Ok(())
}

impl<M: Model, C: Capabilities<M>> AnyInstance for Instance<M, C> {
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
        self.phase
    }
    fn model_identifier(&self) -> &'static str {
        self.description.model_identifier()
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
    fn simulation_ended(&self) -> bool {
        Instance::simulation_ended(self)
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
    fn enter_configuration_mode(&mut self) -> CallResult {
        Instance::enter_configuration_mode(self)
    }
    fn exit_configuration_mode(&mut self) -> CallResult {
        Instance::exit_configuration_mode(self)
    }
    fn terminate(&mut self) -> CallResult {
        Instance::terminate(self)
    }
    fn reset(&mut self) -> CallResult {
        Instance::reset(self)
    }

    typed_impls! {
        get_f64, set_f64: f64;
        get_f32, set_f32: f32;
        get_i8, set_i8: i8;
        get_u8, set_u8: u8;
        get_i16, set_i16: i16;
        get_u16, set_u16: u16;
        get_i32, set_i32: i32;
        get_u32, set_u32: u32;
        get_i64, set_i64: i64;
        get_u64, set_u64: u64;
        get_bool, set_bool: bool;
    }

    fn get_strings(
        &mut self,
        function: &str,
        vrs: &[u32],
        n_values: Option<usize>,
    ) -> CallResult<&[std::ffi::CString]> {
        Instance::get_strings(self, function, vrs, n_values)
    }
    fn set_strings(&mut self, function: &str, vrs: &[u32], values: &[&str]) -> CallResult {
        let values: Vec<Value<'_>> = values.iter().map(|s| Value::String(s)).collect();
        self.set_texts(function, Family::String, vrs, &values)
    }
    fn get_binaries(&mut self, vrs: &[u32], n_values: usize) -> CallResult<&[Vec<u8>]> {
        Instance::get_binaries(self, vrs, n_values)
    }
    fn set_binaries(&mut self, vrs: &[u32], values: &[&[u8]]) -> CallResult {
        let values: Vec<Value<'_>> = values.iter().map(|b| Value::Binary(b)).collect();
        self.set_texts("SetBinary", Family::Binary, vrs, &values)
    }

    fn get_fmu_state(&mut self, slot: &mut StateHandle) -> CallResult {
        Instance::get_fmu_state(self, slot)
    }
    fn set_fmu_state(&mut self, handle: StateHandle) -> CallResult {
        Instance::set_fmu_state(self, handle)
    }
    fn free_fmu_state(&mut self, slot: &mut StateHandle) -> CallResult {
        Instance::free_fmu_state(self, slot)
    }
    fn serialize_fmu_state(&mut self, handle: StateHandle) -> CallResult<Vec<u8>> {
        Instance::serialize_fmu_state(self, handle)
    }
    fn deserialize_fmu_state(&mut self, bytes: &[u8], slot: &mut StateHandle) -> CallResult {
        Instance::deserialize_fmu_state(self, bytes, slot)
    }
    fn live_fmu_states(&self) -> usize {
        Instance::live_fmu_states(self)
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> CallResult {
        let rows = self.derivative_refs(unknowns, "vUnknown_ref")?;
        let columns = self.derivative_refs(knowns, "vKnown_ref")?;
        if self.options.edition == Edition::Fmi3 {
            check_length("nSeed", dv_known.len(), columns.len(), "knowns")?;
            check_length("nSensitivity", dv_unknown.len(), rows.len(), "unknowns")?;
        }
        Instance::directional_derivative(self, &rows, &columns, dv_known, dv_unknown)
    }
    fn adjoint_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) -> CallResult {
        let rows = self.derivative_refs(unknowns, "unknowns")?;
        let columns = self.derivative_refs(knowns, "knowns")?;
        check_length("nSeed", seed.len(), rows.len(), "unknowns")?;
        check_length("nSensitivity", out.len(), columns.len(), "knowns")?;
        Instance::adjoint_derivative(self, &rows, &columns, seed, out)
    }
    fn dependencies(&mut self, vr: u32) -> CallResult<Vec<Dependency>> {
        Instance::require(self, "GetVariableDependencies", allowed::GET)?;
        self.dependencies_of(vr)
    }

    #[inline]
    fn do_step(&mut self, current: f64, h: f64) -> CallResult {
        Instance::do_step(self, current, h)
    }
    #[inline]
    fn do_step_until_event(&mut self, current: f64, h: f64) -> CallResult<StepOutcome> {
        Instance::do_step_until_event(self, current, h)
    }
    fn enter_step_mode(&mut self) -> CallResult {
        Instance::enter_step_mode(self)
    }
    fn activate_model_partition(&mut self, clock: u32, time: f64) -> CallResult {
        Instance::activate_model_partition(self, clock, time)
    }
    fn intervals(&mut self, vrs: &[u32]) -> CallResult<Vec<(f64, IntervalQualifier)>> {
        Instance::intervals(self, vrs)
    }
    fn output_clocks(&mut self, vrs: &[u32]) -> CallResult<Vec<bool>> {
        Instance::output_clocks(self, vrs)
    }
    fn shifts(&mut self, vrs: &[u32]) -> CallResult<Vec<f64>> {
        Instance::shifts(self, vrs)
    }
    fn check_clocks(&self, vrs: &[u32]) -> CallResult {
        vrs.iter().try_for_each(|&vr| self.clock(vr).map(|_| ()))
    }

    fn enter_event_mode(&mut self) -> CallResult {
        Instance::enter_event_mode(self)
    }
    fn new_discrete_states(&mut self) -> CallResult<EventInfo> {
        Instance::new_discrete_states(self)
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
    fn get_event_indicators(&mut self, out: &mut [f64]) -> CallResult {
        Instance::get_event_indicators(self, out)
    }
    fn get_continuous_states(&mut self, out: &mut [f64]) -> CallResult {
        Instance::get_continuous_states(self, out)
    }
    fn get_nominals(&mut self, out: &mut [f64]) -> CallResult {
        Instance::get_nominals(self, out)
    }
    fn n_continuous_states(&mut self) -> CallResult<usize> {
        Instance::n_continuous_states(self)
    }
    fn n_event_indicators(&mut self) -> CallResult<usize> {
        Instance::n_event_indicators(self)
    }
}
