//! The functions of the FMI 3.0 C API (`fmi3Functions.h`) for instantiation,
//! the life cycle, FMU states and derivatives, once for every model: the
//! instantiation token picks the model from the product's registry
//! (`crate::PRODUCT`), and every later call goes through [`AnyInstance`].
//! Stepping is in [`super::stepping`], dependencies in [`super::dependencies`],
//! the typed get/set functions in [`super::values`], Scheduled Execution in
//! [`super::scheduled`], the refused functions in [`super::unsupported`].
//!
//! Each entry point catches panics, checks every pointer and hands safe
//! slices to the instance, which checks the state machine; failures return
//! fmi3Error with a message through the logger.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::arrays::any_elements;
use super::logging::Fmi3Sink;
use super::types::*;
use crate::c_abi::{free_handle, input_slice, into_handle, out, output_slice, text};
use crate::fmu::component::AnyInstance;
use crate::fmu::instance::{allowed, CallError, CallResult, Interface, Options};
use crate::fmu::logging::{LogSink, Logger};
use crate::fmu::registry;
use crate::fmu::Edition;
use std::ffi::c_char;
use std::panic::catch_unwind;
use std::ptr;

/// Runs `body` on the FMI 3.0 instance behind `instance` ([`crate::c_abi::call`]).
pub(super) unsafe fn call(
    instance: Fmi3Instance,
    function: &str,
    body: impl FnOnce(&mut dyn AnyInstance) -> CallResult,
) -> Status {
    // SAFETY: as `crate::c_abi::call` requires: the importer's pointer.
    unsafe { crate::c_abi::call(instance, Edition::Fmi3, function, body) }
}

// ---------------------------------------------------------------- common

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: Fmi3Instance,
    logging_on: Fmi3Boolean,
    n_categories: usize,
    categories: *const Fmi3String,
) -> Status {
    unsafe {
        call(instance, "fmi3SetDebugLogging", |i| {
            i.require("SetDebugLogging", allowed::ANY)?;
            let pointers = input_slice(categories, n_categories, "categories")?;
            let names = pointers.iter().map(|&p| text(p, "a category name")).collect::<CallResult<Vec<_>>>()?;
            i.logger_mut().set_categories(boolean(logging_on), &names).map_err(CallError::error)
        })
    }
}

/// What every `fmi3Instantiate*` function does: checks the name and the
/// token, picks the model, and makes the instance (NULL on refusal, with the
/// reason logged when there is a logger; FMI 3.0 allows `logMessage` = NULL).
pub(super) unsafe fn instantiate(
    function: &str,
    instance_name: Fmi3String,
    token: Fmi3String,
    logging_on: Fmi3Boolean,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<LogMessageCallback>,
    options: Options,
) -> Fmi3Instance {
    let result = catch_unwind(|| {
        // SAFETY: a NULL name is refused below; otherwise NUL-terminated.
        let name = unsafe { text(instance_name, "instanceName") };
        let sink = log_message.map(|callback| Box::new(Fmi3Sink { callback, environment }) as Box<dyn LogSink>);
        let logger = Logger::new(sink, name.as_deref().unwrap_or(function), boolean(logging_on), Edition::Fmi3);
        let refuse = |message: String| {
            logger.log(Status::Error, || format!("{function}: {message}"));
            ptr::null_mut()
        };
        match name {
            Err(e) => return refuse(e.message),
            Ok(n) if n.trim().is_empty() => {
                return refuse(format!(
                    "instanceName \"{n}\" is blank: it must have at least one character that is not white space"
                ))
            }
            Ok(_) => {}
        }
        // SAFETY: as for the name.
        let token = match unsafe { text(token, "instantiationToken") } {
            Ok(token) => token,
            Err(e) => return refuse(e.message),
        };
        let Some(model) = registry::find(crate::PRODUCT, Edition::Fmi3, token) else {
            return refuse(format!(
                "instantiationToken {token} is none of this library's FMI 3.0 FMUs ({}): the modelDescription.xml belongs to another build or edition",
                registry::identities(crate::PRODUCT, Edition::Fmi3)
            ));
        };
        let description = model.description();
        if options.interface == Interface::ModelExchange && !description.info().model_exchange {
            return refuse(format!(
                "{} offers no Model Exchange (its modelDescription.xml has no <ModelExchange>)",
                description.model_identifier()
            ));
        }
        if options.interface == Interface::CoSimulation && !description.info().co_simulation {
            return refuse(format!(
                "{} offers no Co-Simulation (its modelDescription.xml has no <CoSimulation>)",
                description.model_identifier()
            ));
        }
        if options.interface == Interface::ScheduledExecution && description.fmi3.clock.is_none() {
            return refuse(format!(
                "{} offers no Scheduled Execution (its modelDescription.xml has no <ScheduledExecution>)",
                description.model_identifier()
            ));
        }
        let instance = model.instantiate(logger, options);
        instance.logger().log(Status::Ok, || {
            format!(
                "instantiated {} {} for {} (eventModeUsed = {}, earlyReturnAllowed = {})",
                description.model_identifier(),
                description.fmi3.instantiation_token,
                options.interface.name(),
                options.event_mode_used,
                options.early_return_allowed
            )
        });
        into_handle(instance)
    });
    result.unwrap_or(ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<LogMessageCallback>,
) -> Fmi3Instance {
    let options = Options {
        interface: Interface::ModelExchange,
        edition: Edition::Fmi3,
        event_mode_used: false,
        early_return_allowed: false,
    };
    unsafe {
        instantiate(
            "fmi3InstantiateModelExchange",
            instance_name,
            instantiation_token,
            logging_on,
            environment,
            log_message,
            options,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    early_return_allowed: Fmi3Boolean,
    _required_intermediate_variables: *const Fmi3ValueReference,
    n_required_intermediate_variables: usize,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<LogMessageCallback>,
    _intermediate_update: UnusedCallback,
) -> Fmi3Instance {
    let function = "fmi3InstantiateCoSimulation";
    if n_required_intermediate_variables > 0 {
        // providesIntermediateUpdate = false: no variable is ever updated
        // during a step, so a request for some cannot be honoured.
        if let Some(callback) = log_message {
            let sink = Some(Box::new(Fmi3Sink { callback, environment }) as Box<dyn LogSink>);
            let logger = Logger::new(sink, function, boolean(logging_on), Edition::Fmi3);
            logger.log(Status::Error, || {
                format!(
                    "{function}: {n_required_intermediate_variables} requiredIntermediateVariables were asked for, but this FMU provides no intermediate update (providesIntermediateUpdate = false)"
                )
            });
        }
        return ptr::null_mut();
    }
    let options = Options {
        interface: Interface::CoSimulation,
        edition: Edition::Fmi3,
        event_mode_used: boolean(event_mode_used),
        early_return_allowed: boolean(early_return_allowed),
    };
    unsafe { instantiate(function, instance_name, instantiation_token, logging_on, environment, log_message, options) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: Fmi3Instance) {
    // SAFETY: `instance` is what fmi3Instantiate* returned (or anything: left alone).
    unsafe { free_handle(instance, Edition::Fmi3) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: Fmi3Instance,
    _tolerance_defined: Fmi3Boolean,
    _tolerance: Fmi3Float64,
    start_time: Fmi3Float64,
    stop_time_defined: Fmi3Boolean,
    stop_time: Fmi3Float64,
) -> Status {
    unsafe {
        call(instance, "fmi3EnterInitializationMode", |i| {
            // FMI 3.0 merges fmi2SetupExperiment into this call; both need the
            // instantiated state, so a refused setup leaves it unchanged.
            i.require("EnterInitializationMode", allowed::ENTER_INITIALIZATION)?;
            i.setup_experiment(start_time, boolean(stop_time_defined).then_some(stop_time))?;
            i.enter_initialization_mode()
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3ExitInitializationMode", |i| i.exit_initialization_mode()) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3EnterEventMode", |i| i.enter_event_mode()) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3Terminate", |i| i.terminate()) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3Reset", |i| i.reset()) }
}

// ---------------------------------------------------------------- FMU state

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(instance: Fmi3Instance, state: *mut Fmi3FmuState) -> Status {
    unsafe { call(instance, "fmi3GetFMUState", |i| i.get_fmu_state(out(state, "FMUState")?)) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(instance: Fmi3Instance, state: Fmi3FmuState) -> Status {
    unsafe { call(instance, "fmi3SetFMUState", |i| i.set_fmu_state(state)) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: Fmi3Instance, state: *mut Fmi3FmuState) -> Status {
    unsafe { call(instance, "fmi3FreeFMUState", |i| i.free_fmu_state(out(state, "FMUState")?)) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: Fmi3Instance,
    state: Fmi3FmuState,
    size: *mut usize,
) -> Status {
    unsafe {
        call(instance, "fmi3SerializedFMUStateSize", |i| {
            let size = out(size, "size")?;
            *size = i.serialize_fmu_state(state)?.len();
            Ok(())
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: Fmi3Instance,
    state: Fmi3FmuState,
    bytes: *mut Fmi3Byte,
    size: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3SerializeFMUState", |i| {
            let blob = i.serialize_fmu_state(state)?;
            if size < blob.len() {
                return Err(CallError::error(format!(
                    "size = {size} is too small: the state needs {} bytes",
                    blob.len()
                )));
            }
            output_slice(bytes, blob.len(), "serializedState")?.copy_from_slice(&blob);
            Ok(())
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: Fmi3Instance,
    bytes: *const Fmi3Byte,
    size: usize,
    state: *mut Fmi3FmuState,
) -> Status {
    unsafe {
        call(instance, "fmi3DeserializeFMUState", |i| {
            let slot = out(state, "FMUState")?;
            i.deserialize_fmu_state(input_slice(bytes, size, "serializedState")?, slot)
        })
    }
}

// ---------------------------------------------------------------- derivatives

/// Value references of array elements, borrowed when no array needed expanding.
type Elements<'a> = std::borrow::Cow<'a, [u32]>;

/// The element lists of a derivative call, with the seed and sensitivity
/// lengths checked against them (`rows` per seed entry, `columns` per
/// sensitivity entry).
fn derivative_arguments<'a>(
    i: &dyn AnyInstance,
    unknowns: &'a [u32],
    knowns: &'a [u32],
) -> CallResult<(Elements<'a>, Elements<'a>)> {
    Ok((any_elements(i.description(), unknowns)?, any_elements(i.description(), knowns)?))
}

pub(super) fn check_length(what: &str, given: usize, wanted: usize, of: &str) -> CallResult {
    if given != wanted {
        return Err(CallError::error(format!("{what} = {given}, but the {of} have {wanted} elements")));
    }
    Ok(())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const Fmi3ValueReference,
    n_knowns: usize,
    seed: *const Fmi3Float64,
    n_seed: usize,
    sensitivity: *mut Fmi3Float64,
    n_sensitivity: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetDirectionalDerivative", |i| {
            let unknowns = input_slice(unknowns, n_unknowns, "unknowns")?;
            let knowns = input_slice(knowns, n_knowns, "knowns")?;
            let (rows, columns) = derivative_arguments(i, unknowns, knowns)?;
            check_length("nSeed", n_seed, columns.len(), "knowns")?;
            check_length("nSensitivity", n_sensitivity, rows.len(), "unknowns")?;
            let seed = input_slice(seed, n_seed, "seed")?;
            let sensitivity = output_slice(sensitivity, n_sensitivity, "sensitivity")?;
            i.directional_derivative(&rows, &columns, seed, sensitivity)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const Fmi3ValueReference,
    n_knowns: usize,
    seed: *const Fmi3Float64,
    n_seed: usize,
    sensitivity: *mut Fmi3Float64,
    n_sensitivity: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetAdjointDerivative", |i| {
            let unknowns = input_slice(unknowns, n_unknowns, "unknowns")?;
            let knowns = input_slice(knowns, n_knowns, "knowns")?;
            let (rows, columns) = derivative_arguments(i, unknowns, knowns)?;
            check_length("nSeed", n_seed, rows.len(), "unknowns")?;
            check_length("nSensitivity", n_sensitivity, columns.len(), "knowns")?;
            let seed = input_slice(seed, n_seed, "seed")?;
            let sensitivity = output_slice(sensitivity, n_sensitivity, "sensitivity")?;
            i.adjoint_derivative(&rows, &columns, seed, sensitivity)
        })
    }
}
