//! The 44 functions of the FMI 2.0 C API, once for every model: the GUID
//! given to `fmi2Instantiate` picks the model from the product's
//! [`Registry`], and every later call goes through [`AnyInstance`]. The
//! `#[no_mangle]` symbols are the model crate's, written by
//! [`crate::export_fmus!`]; each calls the function of the same name here.
//!
//! Each entry point catches panics, checks every pointer, and hands safe
//! slices to the instance, which checks the state machine; failures return
//! fmi2Error with a message through the logger.
// The C signatures are the standard's, however many arguments they take.
#![allow(clippy::too_many_arguments)]
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::logging::Fmi2Sink;
use super::types::*;
use crate::abi::c_abi::{free_handle, input_slice, into_handle, out, output_slice, resource_folder, text};

/// Runs `body` on the FMI 2.0 instance behind `c` ([`crate::abi::c_abi::call`]).
#[inline(always)]
unsafe fn call(c: Fmi2Component, function: &str, body: impl FnOnce(&mut dyn AnyInstance) -> CallResult) -> Status {
    // SAFETY: as `crate::abi::c_abi::call` requires: `c` is the importer's pointer.
    unsafe { crate::abi::c_abi::call(c, Edition::Fmi2, function, body) }
}
use crate::component::AnyInstance;
use crate::instance::{allowed, CallError, CallResult, Interface, Options};
use crate::logging::Logger;
use crate::registry::Registry;
use crate::Edition;
use std::ffi::{c_char, c_int};
use std::panic::catch_unwind;
use std::ptr;

fn boolean(b: Fmi2Boolean) -> bool {
    b != FMI2_FALSE
}

fn fmi2_boolean(b: bool) -> Fmi2Boolean {
    if b {
        FMI2_TRUE
    } else {
        FMI2_FALSE
    }
}

// ---------------------------------------------------------------- common

pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Status {
    unsafe {
        call(c, "fmi2SetDebugLogging", |instance| {
            instance.require("SetDebugLogging", allowed::ANY)?;
            let pointers = input_slice(categories, n, "categories")?;
            let names = pointers.iter().map(|&p| text(p, "a category name")).collect::<CallResult<Vec<_>>>()?;
            instance.logger_mut().set_categories(boolean(logging_on), &names).map_err(CallError::error)
        })
    }
}

/// `fmi2Instantiate` for the FMUs of `registry`.
pub unsafe fn fmi2Instantiate(
    registry: &Registry,
    instance_name: Fmi2String,
    fmu_type: c_int,
    fmu_guid: Fmi2String,
    fmu_resource_location: Fmi2String,
    functions: *const CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(|| {
        // Only what the FMU cannot work without is required: the callback
        // struct and, in it, the logger (without one a refusal could not be
        // reported: that refusal is silent, as in the Reference FMUs'
        // fmi2Functions.c). allocateMemory and freeMemory may be NULL: fmukit's
        // FMUs declare canNotUseMemoryManagementFunctions = true, for which
        // FMI 2.0.5 §2.1.5 says they are "not used in the FMU" and "a null
        // pointer can be provided" (fmusim passes NULL for both); stepFinished
        // "can" be NULL in any case (steps are synchronous).
        if functions.is_null() || !functions.is_aligned() {
            return ptr::null_mut();
        }
        // SAFETY: non-NULL and aligned; the importer passes its callbacks.
        let functions = unsafe { &*functions };
        let Some(callback) = functions.logger else {
            return ptr::null_mut();
        };
        // SAFETY: a NULL name is refused below; otherwise NUL-terminated.
        let name = unsafe { text(instance_name, "instanceName") };
        let logger = Logger::new(
            Some(Box::new(Fmi2Sink { callback, environment: functions.component_environment })),
            name.as_deref().unwrap_or("fmi2Instantiate"),
            boolean(logging_on),
        );
        let refuse = |logger: &Logger, message: String| {
            logger.log(Status::Error, || format!("fmi2Instantiate: {message}"));
            ptr::null_mut()
        };
        match name {
            Err(e) => return refuse(&logger, e.message),
            Ok(n) if n.trim().is_empty() => {
                return refuse(&logger, format!(
                    "instanceName \"{n}\" is blank: FMI 2.0 (section 2.1.5) requires at least one character that is not white space"
                ))
            }
            Ok(_) => {}
        }
        let interface = match fmu_type {
            FMI2_MODEL_EXCHANGE => Interface::ModelExchange,
            FMI2_CO_SIMULATION => Interface::CoSimulation,
            other => {
                return refuse(&logger, format!(
                    "fmuType = {other} is neither fmi2ModelExchange ({FMI2_MODEL_EXCHANGE}) nor fmi2CoSimulation ({FMI2_CO_SIMULATION})"
                ))
            }
        };
        // SAFETY: as for the name.
        let guid = match unsafe { text(fmu_guid, "fmuGUID") } {
            Ok(guid) => guid,
            Err(e) => return refuse(&logger, e.message),
        };
        let Some(fmu) = registry.find(Edition::Fmi2, guid) else {
            return refuse(
                &logger,
                format!(
                "fmuGUID {guid} is none of this library's FMUs ({}): the modelDescription.xml belongs to another build",
                registry.identities(Edition::Fmi2)
            ),
            );
        };
        let description = match fmu.description() {
            Ok(d) => d,
            Err(e) => return refuse(&logger, e),
        };
        let offered = match interface {
            Interface::ModelExchange => description.interfaces().model_exchange,
            _ => description.interfaces().co_simulation.is_some(),
        };
        if !offered {
            let (other, code) = match interface {
                Interface::ModelExchange => ("Co-Simulation (fmi2CoSimulation", FMI2_CO_SIMULATION),
                _ => ("Model Exchange (fmi2ModelExchange", FMI2_MODEL_EXCHANGE),
            };
            return refuse(
                &logger,
                format!(
                    "fmuType = {}: {} supports {other} = {code}) only",
                    if interface == Interface::ModelExchange { "fmi2ModelExchange" } else { "fmi2CoSimulation" },
                    description.model_identifier()
                ),
            );
        }
        // SAFETY: NULL is legal (no resources); otherwise NUL-terminated.
        let resources = if fmu_resource_location.is_null() {
            None
        } else {
            unsafe { text(fmu_resource_location, "fmuResourceLocation") }.ok().and_then(|l| resource_folder(l, true))
        };
        let instance_name = name.unwrap_or_default();
        match fmu.instantiate(logger, Options::fmi2(interface), resources, instance_name) {
            Ok(instance) => {
                instance.logger().log(Status::Ok, || {
                    format!(
                        "instantiated {} {} for {}",
                        description.model_identifier(),
                        description.guid(),
                        interface.name()
                    )
                });
                into_handle(instance)
            }
            Err((logger, e)) => refuse(&logger, e.message),
        }
    });
    result.unwrap_or(ptr::null_mut())
}

pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    // SAFETY: `c` is what fmi2Instantiate returned (or anything: refused).
    unsafe { free_handle(c, Edition::Fmi2) }
}

pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Status {
    unsafe {
        call(c, "fmi2SetupExperiment", |i| {
            i.setup_experiment(start_time, boolean(stop_time_defined).then_some(stop_time))
        })
    }
}

pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Status {
    unsafe { call(c, "fmi2EnterInitializationMode", |i| i.enter_initialization_mode()) }
}

pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Status {
    unsafe { call(c, "fmi2ExitInitializationMode", |i| i.exit_initialization_mode()) }
}

pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Status {
    unsafe { call(c, "fmi2Terminate", |i| i.terminate()) }
}

pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Status {
    unsafe { call(c, "fmi2Reset", |i| i.reset()) }
}

// ---------------------------------------------------------------- get / set

pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Status {
    unsafe {
        call(c, "fmi2GetReal", |i| {
            i.get_f64("GetReal", input_slice(vr, nvr, "vr")?, output_slice(value, nvr, "value")?)
        })
    }
}

pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Status {
    unsafe {
        call(c, "fmi2GetInteger", |i| {
            i.get_i32("GetInteger", input_slice(vr, nvr, "vr")?, output_slice(value, nvr, "value")?)
        })
    }
}

pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Status {
    unsafe {
        call(c, "fmi2GetBoolean", |i| {
            let (vrs, out) = (input_slice(vr, nvr, "vr")?, output_slice(value, nvr, "value")?);
            let mut values = vec![false; vrs.len()];
            i.get_bool("GetBoolean", vrs, &mut values)?;
            out.iter_mut().zip(values).for_each(|(o, v)| *o = fmi2_boolean(v));
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Status {
    unsafe {
        call(c, "fmi2GetString", |i| {
            i.require("GetString", allowed::GET)?;
            let (vrs, out) = (input_slice(vr, nvr, "vr")?, output_slice(value, nvr, "value")?);
            let strings = i.get_strings("GetString", vrs, None)?;
            out.iter_mut().zip(strings).for_each(|(o, s)| *o = s.as_ptr());
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Real,
) -> Status {
    unsafe {
        call(c, "fmi2SetReal", |i| i.set_f64("SetReal", input_slice(vr, nvr, "vr")?, input_slice(value, nvr, "value")?))
    }
}

pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Status {
    unsafe {
        call(c, "fmi2SetInteger", |i| {
            i.set_i32("SetInteger", input_slice(vr, nvr, "vr")?, input_slice(value, nvr, "value")?)
        })
    }
}

pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Status {
    unsafe {
        call(c, "fmi2SetBoolean", |i| {
            let values: Vec<bool> = input_slice(value, nvr, "value")?.iter().map(|&b| boolean(b)).collect();
            i.set_bool("SetBoolean", input_slice(vr, nvr, "vr")?, &values)
        })
    }
}

pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Status {
    unsafe {
        call(c, "fmi2SetString", |i| {
            i.require("SetString", allowed::SET_DISCRETE)?;
            let (vrs, pointers) = (input_slice(vr, nvr, "vr")?, input_slice(value, nvr, "value")?);
            let texts = pointers.iter().map(|&p| text(p, "a string value")).collect::<CallResult<Vec<_>>>()?;
            i.set_strings("SetString", vrs, &texts)
        })
    }
}

// ---------------------------------------------------------------- FMU state

pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, fmu_state: *mut Fmi2FmuState) -> Status {
    unsafe { call(c, "fmi2GetFMUstate", |i| i.get_fmu_state(out(fmu_state, "FMUstate")?)) }
}

pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, fmu_state: Fmi2FmuState) -> Status {
    unsafe { call(c, "fmi2SetFMUstate", |i| i.set_fmu_state(fmu_state)) }
}

pub unsafe extern "C" fn fmi2FreeFMUstate(c: Fmi2Component, fmu_state: *mut Fmi2FmuState) -> Status {
    unsafe { call(c, "fmi2FreeFMUstate", |i| i.free_fmu_state(out(fmu_state, "FMUstate")?)) }
}

pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    fmu_state: Fmi2FmuState,
    size: *mut usize,
) -> Status {
    unsafe {
        call(c, "fmi2SerializedFMUstateSize", |i| {
            let size = out(size, "size")?;
            *size = i.serialize_fmu_state(fmu_state)?.len();
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    fmu_state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Status {
    unsafe {
        call(c, "fmi2SerializeFMUstate", |i| {
            let blob = i.serialize_fmu_state(fmu_state)?;
            if size < blob.len() {
                return Err(CallError::error(format!(
                    "size = {size} is too small: the state needs {} bytes",
                    blob.len()
                )));
            }
            let target = output_slice(bytes.cast::<u8>(), blob.len(), "serializedState")?;
            target.copy_from_slice(&blob);
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    fmu_state: *mut Fmi2FmuState,
) -> Status {
    unsafe {
        call(c, "fmi2DeSerializeFMUstate", |i| {
            let slot = out(fmu_state, "FMUstate")?;
            let blob = input_slice(bytes.cast::<u8>(), size, "serializedState")?;
            i.deserialize_fmu_state(blob, slot)
        })
    }
}

pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    unknown_refs: *const Fmi2ValueReference,
    n_unknown: usize,
    known_refs: *const Fmi2ValueReference,
    n_known: usize,
    dv_known: *const Fmi2Real,
    dv_unknown: *mut Fmi2Real,
) -> Status {
    unsafe {
        call(c, "fmi2GetDirectionalDerivative", |i| {
            let unknowns = input_slice(unknown_refs, n_unknown, "vUnknown_ref")?;
            let knowns = input_slice(known_refs, n_known, "vKnown_ref")?;
            let seeds = input_slice(dv_known, n_known, "dvKnown")?;
            let result = output_slice(dv_unknown, n_unknown, "dvUnknown")?;
            i.directional_derivative(unknowns, knowns, seeds, result)
        })
    }
}

// ---------------------------------------------------------------- Co-Simulation

pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *const Fmi2Real,
) -> Status {
    unsafe {
        call(c, "fmi2SetRealInputDerivatives", |i| {
            i.require_interface("SetRealInputDerivatives", Interface::CoSimulation)?;
            i.require("SetRealInputDerivatives", allowed::INPUT_DERIVATIVES)?;
            Err(CallError::error("not supported: canInterpolateInputs is false, inputs are held constant over a step"))
        })
    }
}

pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Status {
    unsafe {
        call(c, "fmi2GetRealOutputDerivatives", |i| {
            i.require_interface("GetRealOutputDerivatives", Interface::CoSimulation)?;
            i.require("GetRealOutputDerivatives", allowed::OUTPUT_DERIVATIVES)?;
            Err(CallError::error("not supported: maxOutputDerivativeOrder is 0"))
        })
    }
}

pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Status {
    unsafe { call(c, "fmi2DoStep", |i| i.do_step(current_communication_point, communication_step_size)) }
}

pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Status {
    unsafe {
        call(c, "fmi2CancelStep", |i| {
            i.require_interface("CancelStep", Interface::CoSimulation)?;
            Err(CallError::error("no step is in progress: fmi2DoStep is synchronous and never returns fmi2Pending"))
        })
    }
}

/// Answers an `fmi2Get*Status` query that this synchronous FMU has no value for.
fn no_status(function: &str, kind: c_int) -> CallError {
    CallError {
        status: Status::Discard,
        message: format!("{function}: status kind {kind} has no value here (fmi2DoStep never returns fmi2Pending)"),
    }
}

/// The checks every `fmi2Get*Status` makes first.
fn status_query(i: &dyn AnyInstance, function: &str) -> CallResult {
    i.require_interface(function, Interface::CoSimulation)?;
    i.require(function, allowed::STATUS)
}

pub unsafe extern "C" fn fmi2GetStatus(c: Fmi2Component, kind: c_int, value: *mut Status) -> Status {
    unsafe {
        call(c, "fmi2GetStatus", |i| {
            status_query(i, "GetStatus")?;
            out(value, "value")?;
            Err(no_status("fmi2GetStatus", kind))
        })
    }
}

pub unsafe extern "C" fn fmi2GetRealStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2Real) -> Status {
    unsafe {
        call(c, "fmi2GetRealStatus", |i| {
            status_query(i, "GetRealStatus")?;
            let value = out(value, "value")?;
            if kind != FMI2_LAST_SUCCESSFUL_TIME {
                return Err(no_status("fmi2GetRealStatus", kind));
            }
            *value = i.time();
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi2GetIntegerStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2Integer) -> Status {
    unsafe {
        call(c, "fmi2GetIntegerStatus", |i| {
            status_query(i, "GetIntegerStatus")?;
            out(value, "value")?;
            Err(no_status("fmi2GetIntegerStatus", kind))
        })
    }
}

pub unsafe extern "C" fn fmi2GetBooleanStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2Boolean) -> Status {
    unsafe {
        call(c, "fmi2GetBooleanStatus", |i| {
            status_query(i, "GetBooleanStatus")?;
            let value = out(value, "value")?;
            if kind != FMI2_TERMINATED {
                return Err(no_status("fmi2GetBooleanStatus", kind));
            }
            // FMI 2.0.5 §4.2.3: true when the last fmi2DoStep returned fmi2Discard
            // because the model asked to end the simulation.
            *value = if i.simulation_ended() { FMI2_TRUE } else { FMI2_FALSE };
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi2GetStringStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2String) -> Status {
    unsafe {
        call(c, "fmi2GetStringStatus", |i| {
            status_query(i, "GetStringStatus")?;
            out(value, "value")?;
            Err(no_status("fmi2GetStringStatus", kind))
        })
    }
}

// ---------------------------------------------------------------- Model Exchange

pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Status {
    unsafe { call(c, "fmi2EnterEventMode", |i| i.enter_event_mode()) }
}

pub unsafe extern "C" fn fmi2NewDiscreteStates(c: Fmi2Component, event_info: *mut EventInfo) -> Status {
    unsafe {
        call(c, "fmi2NewDiscreteStates", |i| {
            let target = out(event_info, "fmi2EventInfo")?;
            let info = i.new_discrete_states()?;
            *target = EventInfo {
                new_discrete_states_needed: fmi2_boolean(info.new_discrete_states_needed),
                terminate_simulation: fmi2_boolean(info.terminate_simulation),
                nominals_of_continuous_states_changed: fmi2_boolean(info.nominals_of_continuous_states_changed),
                values_of_continuous_states_changed: fmi2_boolean(info.values_of_continuous_states_changed),
                next_event_time_defined: fmi2_boolean(info.next_event_time.is_some()),
                next_event_time: info.next_event_time.unwrap_or(0.0),
            };
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Status {
    unsafe { call(c, "fmi2EnterContinuousTimeMode", |i| i.enter_continuous_time_mode()) }
}

pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Fmi2Component,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Status {
    unsafe {
        call(c, "fmi2CompletedIntegratorStep", |i| {
            let enter = out(enter_event_mode, "enterEventMode")?;
            let terminate = out(terminate_simulation, "terminateSimulation")?;
            let (event, stop) = i.completed_integrator_step()?;
            (*enter, *terminate) = (fmi2_boolean(event), fmi2_boolean(stop));
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: Fmi2Real) -> Status {
    unsafe { call(c, "fmi2SetTime", |i| i.set_time(time)) }
}

pub unsafe extern "C" fn fmi2SetContinuousStates(c: Fmi2Component, x: *const Fmi2Real, nx: usize) -> Status {
    unsafe { call(c, "fmi2SetContinuousStates", |i| i.set_continuous_states(input_slice(x, nx, "x")?)) }
}

pub unsafe extern "C" fn fmi2GetDerivatives(c: Fmi2Component, derivatives: *mut Fmi2Real, nx: usize) -> Status {
    unsafe { call(c, "fmi2GetDerivatives", |i| i.get_derivatives(output_slice(derivatives, nx, "derivatives")?)) }
}

pub unsafe extern "C" fn fmi2GetEventIndicators(c: Fmi2Component, indicators: *mut Fmi2Real, ni: usize) -> Status {
    unsafe {
        call(c, "fmi2GetEventIndicators", |i| i.get_event_indicators(output_slice(indicators, ni, "eventIndicators")?))
    }
}

pub unsafe extern "C" fn fmi2GetContinuousStates(c: Fmi2Component, x: *mut Fmi2Real, nx: usize) -> Status {
    unsafe { call(c, "fmi2GetContinuousStates", |i| i.get_continuous_states(output_slice(x, nx, "x")?)) }
}

pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Fmi2Component,
    x_nominal: *mut Fmi2Real,
    nx: usize,
) -> Status {
    unsafe {
        call(c, "fmi2GetNominalsOfContinuousStates", |i| i.get_nominals(output_slice(x_nominal, nx, "x_nominal")?))
    }
}
