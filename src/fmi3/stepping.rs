//! Event mode (both interfaces), Co-Simulation (`fmi3EnterStepMode`,
//! `fmi3DoStep` with early return) and Model Exchange (continuous-time mode,
//! states, derivatives, the structural sizes) of FMI 3.0.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::exports::call;
use super::types::*;
use crate::c_abi::{input_slice, out, output_slice};
use crate::fmu::component::AnyInstance;
use crate::fmu::instance::{allowed, CallResult, Interface};

// ---------------------------------------------------------------- event mode (both interfaces)

#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: Fmi3Instance,
    discrete_states_need_update: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    nominals_changed: *mut Fmi3Boolean,
    values_changed: *mut Fmi3Boolean,
    next_event_time_defined: *mut Fmi3Boolean,
    next_event_time: *mut Fmi3Float64,
) -> Status {
    unsafe {
        call(instance, "fmi3UpdateDiscreteStates", |i| {
            let slots = (
                out(discrete_states_need_update, "discreteStatesNeedUpdate")?,
                out(terminate_simulation, "terminateSimulation")?,
                out(nominals_changed, "nominalsOfContinuousStatesChanged")?,
                out(values_changed, "valuesOfContinuousStatesChanged")?,
                out(next_event_time_defined, "nextEventTimeDefined")?,
                out(next_event_time, "nextEventTime")?,
            );
            let info = i.new_discrete_states()?;
            *slots.0 = fmi3_boolean(info.new_discrete_states_needed);
            *slots.1 = fmi3_boolean(info.terminate_simulation);
            *slots.2 = fmi3_boolean(info.nominals_of_continuous_states_changed);
            *slots.3 = fmi3_boolean(info.values_of_continuous_states_changed);
            *slots.4 = fmi3_boolean(info.next_event_time.is_some());
            *slots.5 = info.next_event_time.unwrap_or(0.0);
            Ok(())
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3EvaluateDiscreteStates", |i| i.evaluate_discrete_states()) }
}

// ---------------------------------------------------------------- Co-Simulation

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3EnterStepMode", |i| i.enter_step_mode()) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: Fmi3Instance,
    current_communication_point: Fmi3Float64,
    communication_step_size: Fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut Fmi3Float64,
) -> Status {
    unsafe {
        call(instance, "fmi3DoStep", |i| {
            let slots = (
                out(event_handling_needed, "eventHandlingNeeded")?,
                out(terminate_simulation, "terminateSimulation")?,
                out(early_return, "earlyReturn")?,
                out(last_successful_time, "lastSuccessfulTime")?,
            );
            let outcome = i.do_step_until_event(current_communication_point, communication_step_size);
            // lastSuccessfulTime is defined for a refused step too: where the FMU still is.
            *slots.3 = outcome.as_ref().map_or_else(|_| i.time(), |o| o.last_successful_time);
            let outcome = outcome?;
            *slots.0 = fmi3_boolean(outcome.event_handling_needed);
            *slots.1 = FMI3_FALSE;
            *slots.2 = fmi3_boolean(outcome.early_return);
            Ok(())
        })
    }
}

// ---------------------------------------------------------------- Model Exchange

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3EnterContinuousTimeMode", |i| i.enter_continuous_time_mode()) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: Fmi3Instance,
    _no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
    enter_event_mode: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
) -> Status {
    unsafe {
        call(instance, "fmi3CompletedIntegratorStep", |i| {
            let slots = (out(enter_event_mode, "enterEventMode")?, out(terminate_simulation, "terminateSimulation")?);
            let (event, terminate) = i.completed_integrator_step()?;
            *slots.0 = fmi3_boolean(event);
            *slots.1 = fmi3_boolean(terminate);
            Ok(())
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: Fmi3Instance, time: Fmi3Float64) -> Status {
    unsafe { call(instance, "fmi3SetTime", |i| i.set_time(time)) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(instance: Fmi3Instance, x: *const Fmi3Float64, nx: usize) -> Status {
    unsafe {
        call(instance, "fmi3SetContinuousStates", |i| i.set_continuous_states(input_slice(x, nx, "continuousStates")?))
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: Fmi3Instance,
    derivatives: *mut Fmi3Float64,
    nx: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetContinuousStateDerivatives", |i| {
            i.get_derivatives(output_slice(derivatives, nx, "derivatives")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: Fmi3Instance,
    _indicators: *mut Fmi3Float64,
    n: usize,
) -> Status {
    unsafe { call(instance, "fmi3GetEventIndicators", |i| i.get_event_indicators(n)) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(instance: Fmi3Instance, x: *mut Fmi3Float64, nx: usize) -> Status {
    unsafe {
        call(instance, "fmi3GetContinuousStates", |i| i.get_continuous_states(output_slice(x, nx, "continuousStates")?))
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: Fmi3Instance,
    nominals: *mut Fmi3Float64,
    nx: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetNominalsOfContinuousStates", |i| i.get_nominals(output_slice(nominals, nx, "nominals")?))
    }
}

/// `fmi3GetNumberOfContinuousStates` / `fmi3GetNumberOfEventIndicators`:
/// Model Exchange queries of structural sizes, legal in every state.
fn count(i: &dyn AnyInstance, function: &str, n: usize, slot: &mut usize) -> CallResult {
    i.require_interface(function, Interface::ModelExchange)?;
    i.require(function, allowed::ANY)?;
    *slot = n;
    Ok(())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(instance: Fmi3Instance, n: *mut usize) -> Status {
    unsafe {
        call(instance, "fmi3GetNumberOfContinuousStates", |i| {
            let states = i.description().variables.n_continuous_states();
            count(i, "GetNumberOfContinuousStates", states, out(n, "nContinuousStates")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(instance: Fmi3Instance, n: *mut usize) -> Status {
    unsafe {
        call(instance, "fmi3GetNumberOfEventIndicators", |i| {
            count(i, "GetNumberOfEventIndicators", 0, out(n, "nEventIndicators")?)
        })
    }
}
